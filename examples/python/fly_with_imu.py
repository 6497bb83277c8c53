#!/usr/bin/env python3
"""The reference mission with a third-party model in the loop: an inertial measurement unit
(tests/python/imu/IMU.py, built here into an FMU by pythonfmu, another exporter) between the
LauncherPlant and the AttitudeController, flown from fmpy by name.

    .venv/bin/python examples/python/fly_with_imu.py [--angle-noise-deg 0.01] [--rate-noise-deg-s 0.01]
                                                    [--seed 1] [--tau 0.005] [--no-imu]

(needs dist/*.fmu from ./build-fmu and the project venv: fmpy, numpy, pythonfmu.)

How a model is coupled by name (the rule `links` implements):
- an input named X is fed by the output named X of another slave; when more than one slave
  has an output X (the plant and the IMU both output `attitude.start.pitch`), the slave
  inserted last wins, so inserting a model that outputs some of the controller's input
  names reroutes exactly those inputs through it;
- an input named `true.X` is fed by the output X of the slaves before it (the IMU reads
  the plant's `attitude.start.pitch` as `true.attitude.start.pitch`).
Your own model needs nothing else: name its outputs after the inputs it replaces and its
inputs `true.<output it reads>`, and add it to the list of slaves.

The master is the main job's fixed-step Gauss-Seidel loop at 20 ms: at each point t the
inputs of a slave are set just before its outputs are read, in the order inserted models
(the IMU, whose outputs depend on its inputs), then the controller (likewise), then the
plant (whose outputs depend on none of its inputs); then every slave steps from t to t + h.
So the controller reads the IMU's measurement of t and its command of t drives the plant
from t. The mission ends when the controller's guidance.phase is 8; the script prints the
plant's orbit then.
"""

import argparse
import math
import pathlib
import shutil
import subprocess
import sys
import tempfile

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

ROOT = pathlib.Path(__file__).resolve().parents[2]
IMU_SOURCE = ROOT / "tests" / "python" / "imu" / "IMU.py"
TRUE_PREFIX = "true."
ORBIT = ["orbit.perigee_altitude", "orbit.apogee_altitude", "orbit.inclination", "orbit.eccentricity",
         "orbit.semi_major_axis"]
GET = {"Real": "getReal", "Integer": "getInteger", "Boolean": "getBoolean"}
SET = {"Real": "setReal", "Integer": "setInteger", "Boolean": "setBoolean"}


def build_imu(dest):
    """Builds IMU.fmu into `dest` with pythonfmu (the venv's); returns its path."""
    dest = pathlib.Path(dest)
    dest.mkdir(parents=True, exist_ok=True)
    exe = pathlib.Path(sys.executable).with_name("pythonfmu")
    cmd = [str(exe)] if exe.exists() else [sys.executable, "-m", "pythonfmu"]
    subprocess.run(cmd + ["build", "-f", str(IMU_SOURCE), "-d", str(dest)], check=True, capture_output=True)
    return dest / "IMU.fmu"


class Slave:
    """One FMU instance: model description, variables by name, FMU2Slave."""

    def __init__(self, path, name, parameters=None):
        self.name = name
        self.md = read_model_description(str(path), validate=False)  # pythonfmu FMUs fail fmpy's validation
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.unzipdir = extract(str(path))
        self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=self.unzipdir,
                             modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=name)
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        for n, value in (parameters or {}).items():
            v = self.vars[n]
            getattr(self.fmu, SET[v.type])([v.valueReference], [value])
        self.fmu.exitInitializationMode()

    def outputs(self):
        return {n: v for n, v in self.vars.items() if v.causality == "output"}

    def inputs(self):
        return {n: v for n, v in self.vars.items() if v.causality == "input"}

    def get(self, names):
        return [getattr(self.fmu, GET[self.vars[n].type])([self.vars[n].valueReference])[0] for n in names]

    def free(self):
        self.fmu.terminate()
        self.fmu.freeInstance()
        shutil.rmtree(self.unzipdir, ignore_errors=True)


def links(slaves):
    """The coupling by name: [(source slave, output variable, destination slave, input variable)].
    Raises if an input has no source."""
    out, missing = [], []
    for dst in slaves:
        for n, i in dst.inputs().items():
            wanted = n[len(TRUE_PREFIX):] if n.startswith(TRUE_PREFIX) else n
            before = slaves[:slaves.index(dst)] if n.startswith(TRUE_PREFIX) else slaves
            sources = [s for s in before if s is not dst and wanted in s.outputs()]
            if not sources:
                missing.append(f"{dst.name}.{n}")
                continue
            src = sources[-1]  # the slave inserted last wins
            out.append((src, src.vars[wanted], dst, i))
    if missing:
        raise ValueError(f"unconnected inputs: {missing}")
    return out


def fly(slaves, step=0.02, stop=900.0):
    """Gauss-Seidel loop until the controller's guidance.phase is 8. Returns (t, orbit dict)."""
    plant = next(s for s in slaves if "orbit.eccentricity" in s.outputs())
    ctrl = next(s for s in slaves if "guidance.phase" in s.outputs())
    coupling = links(slaves)
    # The transfers grouped by destination slave in the evaluation order (module doc), one
    # vectorised get/set per source and type.
    order = [s for s in slaves if s is not plant and s is not ctrl] + [ctrl, plant]
    plan = []
    for dst in order:
        for src in slaves:
            for ty in ("Real", "Integer", "Boolean"):
                pairs = [(o.valueReference, i.valueReference) for s, o, d, i in coupling
                         if s is src and d is dst and o.type == ty]
                if pairs:
                    plan.append((getattr(src.fmu, GET[ty]), getattr(dst.fmu, SET[ty]),
                                 [p[0] for p in pairs], [p[1] for p in pairs]))
    phase_vr = [ctrl.vars["guidance.phase"].valueReference]
    t = 0.0
    while t < stop:
        for get, put, ovrs, ivrs in plan:
            put(ivrs, get(ovrs))
        if ctrl.fmu.getInteger(phase_vr)[0] == 8:
            return t, dict(zip(ORBIT, plant.get(ORBIT)))
        for s in slaves:
            s.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=step)
        t += step
    raise RuntimeError(f"no end of mission by t = {stop} s")


def fly_mission(dist, imu_fmu=None, imu_parameters=None, step=0.02):
    """Plant + controller (+ the IMU when given); returns (t_end, orbit, links as text)."""
    dist = pathlib.Path(dist)
    slaves = [Slave(dist / "LauncherPlant.fmu", "plant"), Slave(dist / "AttitudeController.fmu", "controller")]
    if imu_fmu is not None:
        slaves.append(Slave(imu_fmu, "imu", imu_parameters))
    try:
        table = [f"{s.name}.{o.name} -> {d.name}.{i.name}" for s, o, d, i in links(slaves)]
        t, orbit = fly(slaves, step=step)
        return t, orbit, table
    finally:
        for s in slaves:
            s.free()


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--dist", default=str(ROOT / "dist"), help="directory with the two FMUs [dist]")
    ap.add_argument("--angle-noise-deg", type=float, default=0.01)
    ap.add_argument("--rate-noise-deg-s", type=float, default=0.01)
    ap.add_argument("--angle-bias-deg", type=float, default=0.005)
    ap.add_argument("--rate-bias-deg-s", type=float, default=0.005)
    ap.add_argument("--tau", type=float, default=0.005, help="IMU lag time constant [s]")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--no-imu", action="store_true", help="fly without the IMU (the main job's loop)")
    ap.add_argument("--verbose", action="store_true", help="print the connection table")
    a = ap.parse_args()
    d = math.pi / 180.0
    with tempfile.TemporaryDirectory() as tmp:
        imu = None if a.no_imu else build_imu(tmp)
        params = {"angle_noise": a.angle_noise_deg * d, "rate_noise": a.rate_noise_deg_s * d,
                  "angle_bias": a.angle_bias_deg * d, "rate_bias": a.rate_bias_deg_s * d,
                  "tau": a.tau, "seed": a.seed}
        t, orbit, table = fly_mission(a.dist, imu, params)
    if a.verbose:
        print("\n".join(table))
    print(f"{len(table)} connections; end of mission at t = {t:.2f} s")
    print(f"  perigee altitude {orbit['orbit.perigee_altitude'] / 1e3:10.3f} km")
    print(f"  apogee altitude  {orbit['orbit.apogee_altitude'] / 1e3:10.3f} km")
    print(f"  eccentricity     {orbit['orbit.eccentricity']:10.6f}")
    print(f"  inclination      {math.degrees(orbit['orbit.inclination']):10.4f} deg")


if __name__ == "__main__":
    main()
