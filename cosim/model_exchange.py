"""An FMU 2.0 Model Exchange instance through fmpy, integrated by fmpy's CVODE between the
points a master chooses (scripts/fly_me.py's mission, nesc/flight.py's check-cases with
``--interface model-exchange``).

The instance is driven as fmpy's own ME loop (fmpy.simulation.simulateME) drives one: the
solver stops at the model's next time event, at its state events (its event indicators'
roots) and after every step asks ``fmi2CompletedIntegratorStep``; at each event the event
iteration (``fmi2NewDiscreteStates`` until done) runs in Event Mode and the solver restarts
(the states may have been re-initialised). A master that changes the inputs between points
calls ``set_inputs``: the continuous inputs are set in Continuous-Time Mode, a discrete one
in Event Mode with its event iteration, and the solver restarts at that point (the inputs
jump there: a zero-order hold, as a Co-Simulation slave holds them over its step).
"""

from __future__ import annotations

import shutil
import tempfile
from pathlib import Path

from cosim.slave import GETTERS, SETTERS


class PlantTerminated(RuntimeError):
    """The model set terminateSimulation (its log says why)."""


class _HeldInputs:
    """fmpy's CVodeSolver calls ``input.apply(t)`` in its root function; the inputs here are
    held between the master's points, so there is nothing to apply."""

    def apply(self, *_args, **_kwargs):
        pass


class MeInstance:
    """One Model Exchange instance of the FMU at ``path`` (an archive, extracted to a temporary
    directory) named ``name``; CVODE (BDF, dense Newton, fmpy's) at ``rtol`` with the absolute
    tolerances rtol x the model's nominals, steps at most ``max_step`` long.

    The FMI functions are those of ``self.fmu`` (fmpy's FMU2Model); ``variables`` by name and
    ``set``/``get`` as cosim.slave.FmpySlave has them."""

    def __init__(self, path, name, rtol=1e-8, max_step=float("inf"), callbacks=None, logging_on=False):
        from fmpy import extract, read_model_description
        from fmpy.fmi2 import FMU2Model

        self.name, self.path = name, Path(path)
        self.md = read_model_description(str(path))
        if self.md.modelExchange is None:
            raise ValueError(f"{path}: the FMU has no Model Exchange interface")
        self.variables = {v.name: v for v in self.md.modelVariables}
        self.unzipdir = extract(str(path), unzipdir=tempfile.mkdtemp(prefix=f"cosim-me-{name}-"))
        self.fmu = FMU2Model(
            guid=self.md.guid,
            unzipDirectory=self.unzipdir,
            modelIdentifier=self.md.modelExchange.modelIdentifier,
            instanceName=name,
        )
        if callbacks is None:
            self.fmu.instantiate(loggingOn=logging_on)
        else:
            self.fmu.instantiate(callbacks=callbacks, loggingOn=logging_on)
        self.rtol, self.max_step = rtol, max_step
        self.solver = None
        self.next_event = None
        self.events = {"time": 0, "state": 0, "step": 0, "input": 0}

    def set(self, values):
        """Sets {name: value}, one call per variable, in the order given."""
        for n, x in values.items():
            v = self.variables[n]
            getattr(self.fmu, SETTERS[v.type])([v.valueReference], [x])

    def get(self, names):
        """The values of ``names``, in that order."""
        return [
            getattr(self.fmu, GETTERS[self.variables[n].type])([self.variables[n].valueReference])[0] for n in names
        ]

    def refs(self, names):
        return [self.variables[n].valueReference for n in names]

    def initialize(self, values=None, start_time=0.0):
        """fmi2SetupExperiment, Initialization Mode with ``values`` set, exit, then ``start``."""
        f = self.fmu
        f.setupExperiment(startTime=start_time)
        f.enterInitializationMode()
        self.set(values or {})
        f.exitInitializationMode()
        self.start(start_time)

    def start(self, start_time=0.0):
        """After fmi2ExitInitializationMode: the initial event iteration, Continuous-Time Mode,
        the solver at ``start_time``."""
        from fmpy.sundials import CVodeSolver

        f = self.fmu
        if not self._event_iteration():
            raise PlantTerminated(f"{self.name} terminated in its initial event iteration")
        f.enterContinuousTimeMode()
        self.solver = CVodeSolver(
            nx=self.md.numberOfContinuousStates,
            nz=self.md.numberOfEventIndicators,
            get_x=f.getContinuousStates,
            set_x=f.setContinuousStates,
            get_dx=f.getDerivatives,
            get_z=f.getEventIndicators,
            get_nominals=f.getNominalsOfContinuousStates,
            set_time=f.setTime,
            input=_HeldInputs(),
            startTime=start_time,
            maxStep=self.max_step,
            relativeTolerance=self.rtol,
            maxNumSteps=100000,
        )

    def _event_iteration(self):
        """fmi2NewDiscreteStates until done; False when the model terminates."""
        while True:
            needed, terminate, _nominals, _values, defined, t_next = self.fmu.newDiscreteStates()
            self.next_event = t_next if defined else None
            if terminate:
                return False
            if not needed:
                return True

    def set_inputs(self, t, reals=None, discrete=None):
        """At point ``t``: ``reals`` (value references, values) in Continuous-Time Mode, then
        ``discrete`` {name: value} (Boolean/Integer inputs) in Event Mode with the event
        iteration; the solver restarts at ``t``. PlantTerminated if the event ends the run."""
        f = self.fmu
        if reals is not None:
            f.setReal(*reals)
        if discrete:
            f.enterEventMode()
            self.set(discrete)
            self.events["input"] += 1
            ok = self._event_iteration()
            f.enterContinuousTimeMode()
            if not ok:
                raise PlantTerminated(f"{self.name} terminated at t = {t} s")
        self.solver.reset(t)

    def integrate(self, t, t_end):
        """From ``t`` to ``t_end`` through the model's events; PlantTerminated (with the time)
        when the model ends the run."""
        f = self.fmu
        while t < t_end:
            target = t_end
            time_event = self.next_event is not None and self.next_event <= t_end
            if time_event:
                target = self.next_event
            state_event, _roots, t = self.solver.step(t, target)
            f.setTime(t)
            step_event, terminate = f.completedIntegratorStep()
            if terminate:
                raise PlantTerminated(f"{self.name} terminated at t = {t} s")
            time_event = time_event and t >= target
            if time_event or state_event or step_event:
                self.events["time"] += int(time_event)
                self.events["state"] += int(bool(state_event))
                self.events["step"] += int(bool(step_event))
                f.enterEventMode()
                ok = self._event_iteration()
                f.enterContinuousTimeMode()
                if not ok:
                    raise PlantTerminated(f"{self.name} terminated at t = {t} s")
                self.solver.reset(t)
        return t

    def free(self):
        """fmi2Terminate and fmi2FreeInstance (each attempted), the extracted directory removed."""
        try:
            try:
                self.fmu.terminate()
            finally:
                self.fmu.freeInstance()
        finally:
            self.solver = None
            shutil.rmtree(self.unzipdir, ignore_errors=True)
