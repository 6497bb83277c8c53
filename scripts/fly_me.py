#!/usr/bin/env python3
"""The reference mission with the plant as Model Exchange: fmpy's CVODE integrates
LauncherPlant's continuous states between the communication points, the AttitudeController
is a Co-Simulation slave, coupled Gauss-Seidel at 20 ms as the main job couples them (at a
point the plant's outputs go to the controller, the controller's outputs, which depend on
them, to the plant; then the controller steps and the plant is integrated to the next point).

Between two points the commands are held (the zero-order hold of the CS plant) and the
solver is restarted at each point (the commands jump there). Inside an interval the plant's
time events (table breakpoints, stage events), state events (event indicators: the climb
angle's branch, the angle-set modes, ground, tumbling, decay) and step events are handled as
fmpy's own ME loop handles them; `engine.cutoff` is a discrete input, set in Event Mode at
the point where the controller commands it. The flight ends at the end of mission
(guidance.phase 8, the cut-off) and prints the plant's osculating orbit there, which the
main job gives as 498.746 x 502.278 km, i 79.9994 deg at 650.90 s.

Usage: scripts/fly_me.py [--plant dist/LauncherPlant.fmu] [--controller dist/AttitudeController.fmu]
                         [--rtol 1e-8] [--step 0.02] [--stop 900] [--json OUT]
"""

from __future__ import annotations

import argparse
import json
import shutil
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
END_OF_MISSION_PHASE = 8
ORBIT = ["orbit.perigee_altitude", "orbit.apogee_altitude", "orbit.inclination", "orbit.eccentricity"]


class _HeldInputs:
    """fmpy's CVodeSolver calls `input.apply(t)` in its root function: the inputs are held
    (set by the master at the points), so there is nothing to apply."""

    def apply(self, *_args, **_kwargs):
        pass


class MePlant:
    """LauncherPlant instantiated as Model Exchange, integrated by CVODE between points."""

    def __init__(self, path, rtol, max_step):
        from fmpy import extract, read_model_description
        from fmpy.fmi2 import FMU2Model

        self.md = read_model_description(str(path))
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.dir = extract(str(path), unzipdir=tempfile.mkdtemp(prefix="fly-me-plant-"))
        self.fmu = FMU2Model(
            guid=self.md.guid,
            unzipDirectory=self.dir,
            modelIdentifier=self.md.modelExchange.modelIdentifier,
            instanceName="plant",
        )
        self.rtol, self.max_step = rtol, max_step
        self.next_event = None
        self.events = {"time": 0, "state": 0, "step": 0, "input": 0}

    def initialize(self):
        f = self.fmu
        f.instantiate()
        f.setupExperiment(startTime=0.0)
        f.enterInitializationMode()
        f.exitInitializationMode()
        self._event_iteration()
        f.enterContinuousTimeMode()
        from fmpy.sundials import CVodeSolver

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
            startTime=0.0,
            maxStep=self.max_step,
            relativeTolerance=self.rtol,
            maxNumSteps=100000,
        )

    def _event_iteration(self):
        """fmi2NewDiscreteStates until done; False when the plant terminates the flight."""
        while True:
            needed, terminate, _nominals, _values, defined, t_next = self.fmu.newDiscreteStates()
            self.next_event = t_next if defined else None
            if terminate:
                return False
            if not needed:
                return True

    def refs(self, names):
        return [self.vars[n].valueReference for n in names]

    def set_inputs(self, t, reals, cutoff):
        """The commands (continuous inputs, Continuous-Time Mode) and, when it changes, the
        discrete `engine.cutoff` in Event Mode at `t`; the solver restarts at `t`."""
        f = self.fmu
        f.setReal(*reals)
        if cutoff is not None:
            f.enterEventMode()
            f.setBoolean(self.refs(["engine.cutoff"]), [cutoff])
            self.events["input"] += 1
            ok = self._event_iteration()
            f.enterContinuousTimeMode()
            if not ok:
                return False
        self.solver.reset(t)
        return True

    def integrate(self, t, t_end):
        """From `t` to `t_end` with the plant's events; the time reached (t_end, or the time
        the plant ended the flight, with `self.terminated` set)."""
        f = self.fmu
        self.terminated = False
        while t < t_end:
            target = t_end
            time_event = self.next_event is not None and self.next_event <= t_end
            if time_event:
                target = self.next_event
            state_event, _roots, t = self.solver.step(t, target)
            f.setTime(t)
            step_event, terminate = f.completedIntegratorStep()
            if terminate:
                self.terminated = True
                return t
            time_event = time_event and t >= target
            if time_event or state_event or step_event:
                self.events["time"] += int(time_event)
                self.events["state"] += int(bool(state_event))
                self.events["step"] += int(bool(step_event))
                f.enterEventMode()
                ok = self._event_iteration()
                f.enterContinuousTimeMode()
                if not ok:
                    self.terminated = True
                    return t
                self.solver.reset(t)
        return t

    def free(self):
        try:
            self.fmu.terminate()
            self.fmu.freeInstance()
        finally:
            shutil.rmtree(self.dir, ignore_errors=True)


def fly(plant_path, controller_path, rtol=1e-8, step=0.02, stop=900.0, log=print):
    """The mission; returns a dict: cut-off time, orbit there, counts, wall time."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    plant = MePlant(plant_path, rtol, max_step=step)
    cmd = read_model_description(str(controller_path))
    cvars = {v.name: v for v in cmd.modelVariables}
    cdir = extract(str(controller_path), unzipdir=tempfile.mkdtemp(prefix="fly-me-ctrl-"))
    ctrl = FMU2Slave(
        guid=cmd.guid, unzipDirectory=cdir, modelIdentifier=cmd.coSimulation.modelIdentifier, instanceName="ctrl"
    )
    wall = time.perf_counter()
    try:
        plant.initialize()
        ctrl.instantiate()
        ctrl.setupExperiment(startTime=0.0)
        ctrl.enterInitializationMode()
        ctrl.exitInitializationMode()
        # The coupling by name: every controller input from the plant's output of that name,
        # every plant input from the controller's output of that name.
        c_in = [v for v in cmd.modelVariables if v.causality == "input"]
        p_in = [v for v in plant.md.modelVariables if v.causality == "input"]
        to_ctrl = {
            ty: [(plant.vars[v.name].valueReference, v.valueReference) for v in c_in if v.type == ty]
            for ty in ("Real", "Integer", "Boolean")
        }
        p_real = [(cvars[v.name].valueReference, v.valueReference) for v in p_in if v.type == "Real"]
        cutoff_src = cvars["engine.cutoff"].valueReference
        phase = cvars["guidance.phase"].valueReference
        get = {"Real": "getReal", "Integer": "getInteger", "Boolean": "getBoolean"}
        put = {"Real": "setReal", "Integer": "setInteger", "Boolean": "setBoolean"}
        cut = False
        t, k = 0.0, 0
        while t < stop:
            for ty, pairs in to_ctrl.items():
                if pairs:
                    values = getattr(plant.fmu, get[ty])([s for s, _ in pairs])
                    getattr(ctrl, put[ty])([d for _, d in pairs], values)
            reals = ctrl.getReal([s for s, _ in p_real])
            if ctrl.getInteger([phase])[0] == END_OF_MISSION_PHASE:
                break
            cutoff = ctrl.getBoolean([cutoff_src])[0]
            if not plant.set_inputs(t, ([d for _, d in p_real], reals), cutoff if cutoff != cut else None):
                raise RuntimeError(f"the plant ended the flight at the cut-off, t = {t} s")
            cut = cutoff
            ctrl.doStep(currentCommunicationPoint=t, communicationStepSize=step)
            t_next = t + step
            t_reached = plant.integrate(t, t_next)
            if plant.terminated:
                raise RuntimeError(f"the plant ended the flight at t = {t_reached} s (see its log)")
            t, k = t_next, k + 1
            if k % 5000 == 0:
                log(f"t = {t:.1f} s, altitude {plant.fmu.getReal(plant.refs(['altitude']))[0] / 1e3:.1f} km")
        else:
            raise RuntimeError(f"no end of mission by t = {stop} s")
        orbit = dict(zip(ORBIT, plant.fmu.getReal(plant.refs(ORBIT)), strict=True))
        return {
            "cut_off_s": t,
            "perigee_km": orbit["orbit.perigee_altitude"] / 1e3,
            "apogee_km": orbit["orbit.apogee_altitude"] / 1e3,
            "inclination_deg": orbit["orbit.inclination"] * 180.0 / 3.141592653589793,
            "eccentricity": orbit["orbit.eccentricity"],
            "points": k,
            "events": plant.events,
            "rtol": rtol,
            "wall_s": time.perf_counter() - wall,
        }
    finally:
        plant.free()
        try:
            ctrl.terminate()
            ctrl.freeInstance()
        finally:
            shutil.rmtree(cdir, ignore_errors=True)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--plant", default=str(ROOT / "dist" / "LauncherPlant.fmu"))
    p.add_argument("--controller", default=str(ROOT / "dist" / "AttitudeController.fmu"))
    p.add_argument("--rtol", type=float, default=1e-8)
    p.add_argument("--step", type=float, default=0.02)
    p.add_argument("--stop", type=float, default=900.0)
    p.add_argument("--json", help="write the result here")
    a = p.parse_args(argv)
    r = fly(a.plant, a.controller, a.rtol, a.step, a.stop, log=lambda s: print(s, file=sys.stderr))
    print(
        f"cut-off t = {r['cut_off_s']:.2f} s: perigee {r['perigee_km']:.3f} km, apogee {r['apogee_km']:.3f} km, "
        f"i {r['inclination_deg']:.4f} deg; {r['points']} points, events {r['events']}, rtol {r['rtol']:g}, "
        f"{r['wall_s']:.0f} s wall"
    )
    if a.json:
        Path(a.json).write_text(json.dumps(r, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
