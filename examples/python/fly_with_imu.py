#!/usr/bin/env python3
"""The reference mission with a third-party model in the loop: an inertial measurement unit
(tests/python/imu/IMU.py, built here into an FMU by pythonfmu, another exporter) between the
LauncherPlant and the AttitudeController, flown from fmpy by name.

    .venv/bin/python examples/python/fly_with_imu.py [--angle-noise-deg 0.01] [--rate-noise-deg-s 0.01]
                                                    [--seed 1] [--tau 0.005] [--no-imu]

(needs dist/*.fmu from ./build-fmu and the project venv: fmpy, numpy, pythonfmu.)

How a model is coupled by name (the rule of cosim.connection.connect_by_name):
- an input named X is fed by the output named X of another slave; when more than one slave
  has an output X (the plant and the IMU both output `attitude.start.pitch`), the slave
  inserted last wins, so inserting a model that outputs some of the controller's input
  names reroutes exactly those inputs through it;
- an input named `true.X` is fed by the output X of the slaves before it (the IMU reads
  the plant's `attitude.start.pitch` as `true.attitude.start.pitch`).
Your own model needs nothing else: name its outputs after the inputs it replaces and its
inputs `true.<output it reads>`, and add it to the list of slaves.

The master is cosim's fixed-step Gauss-Seidel master at 20 ms (the main job's): at each point t the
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
import subprocess
import sys
import tempfile

from cosim import FmpySlave, GaussSeidel, connect_by_name
from cosim.mission import END_OF_MISSION_PHASE, ORBIT, REFERENCE_STEP_S, EndOfMission

ROOT = pathlib.Path(__file__).resolve().parents[2]
IMU_SOURCE = ROOT / "tests" / "python" / "imu" / "IMU.py"


def build_imu(dest):
    """Builds IMU.fmu into `dest` with pythonfmu (the venv's); returns its path."""
    dest = pathlib.Path(dest)
    dest.mkdir(parents=True, exist_ok=True)
    exe = pathlib.Path(sys.executable).with_name("pythonfmu")
    cmd = [str(exe)] if exe.exists() else [sys.executable, "-m", "pythonfmu"]
    subprocess.run(cmd + ["build", "-f", str(IMU_SOURCE), "-d", str(dest)], check=True, capture_output=True)
    return dest / "IMU.fmu"


def slave(path, name, parameters=None):
    """One initialised instance (pythonfmu's FMUs fail fmpy's validation: not validated)."""
    s = FmpySlave(path, name, validate=False)
    s.initialize(parameters)
    return s


def fly(slaves, step=REFERENCE_STEP_S, stop=900.0):
    """Gauss-Seidel until the controller's guidance.phase is 8. Returns (t, orbit dict)."""
    plant = next(s for s in slaves if "orbit.eccentricity" in s.variables)
    ctrl = next(s for s in slaves if "guidance.phase" in s.variables)
    # the evaluation order of the module doc: inserted models, the controller, the plant
    order = [s for s in slaves if s is not plant and s is not ctrl] + [ctrl, plant]
    master = GaussSeidel(slaves, order=order)
    end = master.run(step, stop_time=stop, until=EndOfMission(master, ctrl))
    if end.reason != "until":
        raise RuntimeError(f"no end of mission (guidance.phase {END_OF_MISSION_PHASE}) by t = {stop} s")
    return end.t, dict(zip(ORBIT, plant.get(ORBIT), strict=True))


def fly_mission(dist, imu_fmu=None, imu_parameters=None, step=REFERENCE_STEP_S):
    """Plant + controller (+ the IMU when given); returns (t_end, orbit, links as text)."""
    dist = pathlib.Path(dist)
    slaves = [slave(dist / "LauncherPlant.fmu", "plant"), slave(dist / "AttitudeController.fmu", "controller")]
    try:
        if imu_fmu is not None:
            slaves.append(slave(imu_fmu, "imu", imu_parameters))
        table = [str(link) for link in connect_by_name(slaves)]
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
        params = {
            "angle_noise": a.angle_noise_deg * d,
            "rate_noise": a.rate_noise_deg_s * d,
            "angle_bias": a.angle_bias_deg * d,
            "rate_bias": a.rate_bias_deg_s * d,
            "tau": a.tau,
            "seed": a.seed,
        }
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
