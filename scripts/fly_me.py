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
sys.path.insert(0, str(ROOT))

from cosim.model_exchange import MeInstance, PlantTerminated  # noqa: E402

END_OF_MISSION_PHASE = 8
ORBIT = ["orbit.perigee_altitude", "orbit.apogee_altitude", "orbit.inclination", "orbit.eccentricity"]


def fly(plant_path, controller_path, rtol=1e-8, step=0.02, stop=900.0, log=print):
    """The mission; returns a dict: cut-off time, orbit there, counts, wall time."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    plant = MeInstance(plant_path, "plant", rtol=rtol, max_step=step)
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
            ty: [(plant.variables[v.name].valueReference, v.valueReference) for v in c_in if v.type == ty]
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
            discrete = {"engine.cutoff": cutoff} if cutoff != cut else None
            cut = cutoff
            try:
                plant.set_inputs(t, ([d for _, d in p_real], reals), discrete)
                ctrl.doStep(currentCommunicationPoint=t, communicationStepSize=step)
                t_next = t + step
                plant.integrate(t, t_next)
            except PlantTerminated as e:
                raise RuntimeError(f"the plant ended the flight: {e} (see its log)") from None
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
