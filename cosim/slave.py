"""An FMU 2.0 Co-Simulation instance through fmpy, as the master (cosim.master) sees a slave:
`name`, `variables` by name, `component` and `function(fmi2_name)` (fmpy's wrapper of that C
function: it returns the status and raises fmpy's FMICallException above Warning)."""

from __future__ import annotations

import shutil
import tempfile
from pathlib import Path

SETTERS = {"Real": "setReal", "Integer": "setInteger", "Boolean": "setBoolean", "String": "setString"}
GETTERS = {"Real": "getReal", "Integer": "getInteger", "Boolean": "getBoolean", "String": "getString"}


class FmpySlave:
    """One instance of the FMU at `path` (an archive, extracted to a temporary directory, or an
    extracted directory, used as is), instantiated as `name`.

    `callbacks`: an fmi2CallbackFunctions for fmi2Instantiate (default: fmpy's, which prints);
    `validate`: fmpy's model-description validation (pythonfmu's FMUs fail it)."""

    def __init__(self, path, name, callbacks=None, validate=True, logging_on=False):
        from fmpy import extract, read_model_description
        from fmpy.fmi2 import FMU2Slave

        self.name, self.path = name, Path(path)
        self.md = read_model_description(str(path), validate=validate)
        self.variables = {v.name: v for v in self.md.modelVariables}
        if self.path.is_dir():
            self.unzipdir, self._owns_dir = str(self.path), False
        else:
            self.unzipdir = extract(str(path), unzipdir=tempfile.mkdtemp(prefix=f"cosim-{name}-"))
            self._owns_dir = True
        self.fmu = FMU2Slave(
            guid=self.md.guid,
            unzipDirectory=self.unzipdir,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=name,
        )
        self.callbacks = callbacks
        if callbacks is None:
            self.fmu.instantiate(loggingOn=logging_on)
        else:
            self.fmu.instantiate(callbacks=callbacks, loggingOn=logging_on)

    @property
    def component(self):
        return self.fmu.component

    def function(self, fmi2_name):
        return getattr(self.fmu, fmi2_name)

    def initialize(self, values=None, start_time=0.0):
        """fmi2SetupExperiment at `start_time`, Initialization Mode with `values` {name: value}
        set there, exit."""
        f = self.fmu
        f.setupExperiment(startTime=start_time)
        f.enterInitializationMode()
        self.set(values or {})
        f.exitInitializationMode()

    def reset(self):
        self.fmu.reset()

    def set(self, values):
        """Sets {name: value}, one call per variable, in the order given."""
        for n, x in values.items():
            v = self.variables[n]
            getattr(self.fmu, SETTERS[v.type])([v.valueReference], [x])

    def get(self, names):
        """The values of `names`, in that order."""
        return [
            getattr(self.fmu, GETTERS[self.variables[n].type])([self.variables[n].valueReference])[0] for n in names
        ]

    def free(self):
        """fmi2Terminate and fmi2FreeInstance (each attempted even if the other fails), and the
        extracted directory removed when this slave extracted it."""
        try:
            try:
                self.fmu.terminate()
            finally:
                self.fmu.freeInstance()
        finally:
            if self._owns_dir:
                shutil.rmtree(self.unzipdir, ignore_errors=True)
