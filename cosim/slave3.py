"""An FMU 3.0 Co-Simulation instance through fmpy (FMU3Slave), as the master (cosim.master)
sees a slave: the same interface as cosim.slave.FmpySlave, so the one Gauss-Seidel master
couples FMI 3.0 FMUs unchanged.

- `variables`: {name: Var3} with `type` in the master's FMI 2.0 terms (Float64 -> "Real",
  Int32 -> "Integer", Boolean), `fmi3` the fmpy variable (its FMI 3.0 type, dimensions);
- `function(fmi2_name)`: the FMI 3.0 function with that FMI 2.0 function's signature
  (fmi2GetReal(c, vr, n, buf) is fmi3GetFloat64(c, vr, n, buf, n); fmi2Boolean buffers of
  c_int are copied to and from fmi3Boolean's c_bool; fmi2DoStep(c, t, h, noPrior) is
  fmi3DoStep with its four results kept in `last_step`). The statuses are FMI 3.0's, which
  have the FMI 2.0 numbers (fmpy raises its FMICallException above Warning, as for FMI 2.0).
- `configure(values)`: Configuration Mode with the structural parameters set (the tables'
  row counts, a vehicle file), before `set` of the arrays they size.
"""

from __future__ import annotations

import ctypes
import shutil
import tempfile
from dataclasses import dataclass
from pathlib import Path

# The FMI 3.0 types the master transfers, by the FMI 2.0 names it uses.
AS_FMI2 = {"Float64": "Real", "Int32": "Integer", "Boolean": "Boolean", "String": "String", "UInt64": "UInt64"}
SETTERS = {
    "Float64": "setFloat64",
    "Int32": "setInt32",
    "UInt64": "setUInt64",
    "Boolean": "setBoolean",
    "String": "setString",
}
GETTERS = {
    "Float64": "getFloat64",
    "Int32": "getInt32",
    "UInt64": "getUInt64",
    "Boolean": "getBoolean",
    "String": "getString",
}


@dataclass(frozen=True)
class Var3:
    """A variable as the master reads it (FMI 2.0 type names), with fmpy's FMI 3.0 one."""

    name: str
    valueReference: int
    causality: str
    variability: str
    type: str
    fmi3: object


@dataclass
class StepResult:
    """fmi3DoStep's results of the last step."""

    event_handling_needed: bool = False
    terminate_simulation: bool = False
    early_return: bool = False
    last_successful_time: float = 0.0


class Fmpy3Slave:
    """One instance of the FMI 3.0 FMU at `path` (an archive or an extracted directory),
    instantiated as `name` (fmpy's FMU3Slave; `log_message` an fmi3LogMessageCallback body
    taking (env, status, category, message), default fmpy's printer)."""

    def __init__(self, path, name, log_message=None, logging_on=False):
        from fmpy import extract, read_model_description
        from fmpy.fmi3 import FMU3Slave

        self.name, self.path = name, Path(path)
        self.md = read_model_description(str(path))
        if not self.md.fmiVersion.startswith("3."):
            raise ValueError(f"{path}: FMI {self.md.fmiVersion}, not 3.0")
        self.variables = {
            v.name: Var3(v.name, v.valueReference, v.causality, v.variability, AS_FMI2.get(v.type, v.type), v)
            for v in self.md.modelVariables
        }
        if self.path.is_dir():
            self.unzipdir, self._owns_dir = str(self.path), False
        else:
            self.unzipdir = extract(str(path), unzipdir=tempfile.mkdtemp(prefix=f"cosim3-{name}-"))
            self._owns_dir = True
        self.fmu = FMU3Slave(
            guid=self.md.guid,
            unzipDirectory=self.unzipdir,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=name,
        )
        self.fmu.instantiate(loggingOn=logging_on, logMessage=log_message)
        self.last_step = StepResult()
        self._functions = self._adapters()

    @property
    def component(self):
        return self.fmu.component

    def _adapters(self):
        f = self.fmu
        out = {
            "fmi2GetReal": lambda c, vr, n, buf: f.fmi3GetFloat64(c, vr, n, buf, n),
            "fmi2SetReal": lambda c, vr, n, buf: f.fmi3SetFloat64(c, vr, n, buf, n),
            "fmi2GetInteger": lambda c, vr, n, buf: f.fmi3GetInt32(c, vr, n, buf, n),
            "fmi2SetInteger": lambda c, vr, n, buf: f.fmi3SetInt32(c, vr, n, buf, n),
            "fmi2GetBoolean": self._get_boolean,
            "fmi2SetBoolean": self._set_boolean,
            "fmi2DoStep": self._do_step,
        }
        return out

    def _get_boolean(self, c, vr, n, buf):
        tmp = (ctypes.c_bool * n)()
        st = self.fmu.fmi3GetBoolean(c, vr, n, tmp, n)
        for i in range(n):
            buf[i] = 1 if tmp[i] else 0
        return st

    def _set_boolean(self, c, vr, n, buf):
        tmp = (ctypes.c_bool * n)(*[bool(buf[i]) for i in range(n)])
        return self.fmu.fmi3SetBoolean(c, vr, n, tmp, n)

    def _do_step(self, c, t, h, no_prior):
        event, terminate, early, last = ctypes.c_bool(), ctypes.c_bool(), ctypes.c_bool(), ctypes.c_double()
        try:
            return self.fmu.fmi3DoStep(
                c,
                t,
                h,
                bool(no_prior),
                ctypes.byref(event),
                ctypes.byref(terminate),
                ctypes.byref(early),
                ctypes.byref(last),
            )
        finally:
            # Also when fmpy raised for the status (a discarded step's results are the point).
            self.last_step = StepResult(event.value, terminate.value, early.value, last.value)

    def function(self, fmi2_name):
        return self._functions[fmi2_name]

    def configure(self, values):
        """Configuration Mode with the structural parameters `values` {name: value} set, in order."""
        self.fmu.enterConfigurationMode()
        self.set(values)
        self.fmu.exitConfigurationMode()

    def initialize(self, values=None, start_time=0.0):
        """Initialization Mode at `start_time` with `values` {name: value} set there, exit."""
        self.fmu.enterInitializationMode(startTime=start_time)
        self.set(values or {})
        self.fmu.exitInitializationMode()

    def reset(self):
        self.fmu.reset()

    def set(self, values):
        """Sets {name: value} (an array as a flat row-major sequence), one call per variable."""
        for n, x in values.items():
            v = self.variables[n].fmi3
            xs = list(x) if isinstance(x, list | tuple) else [x]
            getattr(self.fmu, SETTERS[v.type])([v.valueReference], xs)

    def get(self, names):
        """The values of scalar `names`, in that order."""
        out = []
        for n in names:
            v = self.variables[n].fmi3
            out.append(getattr(self.fmu, GETTERS[v.type])([v.valueReference])[0])
        return out

    def get_array(self, name, n_values):
        """The `n_values` values of array `name`, row-major."""
        v = self.variables[name].fmi3
        return getattr(self.fmu, GETTERS[v.type])([v.valueReference], nValues=n_values)

    def free(self):
        """fmi3Terminate and fmi3FreeInstance (each attempted even if the other fails), and
        the extracted directory removed when this slave extracted it."""
        try:
            try:
                self.fmu.terminate()
            finally:
                self.fmu.freeInstance()
        finally:
            if self._owns_dir:
                shutil.rmtree(self.unzipdir, ignore_errors=True)
