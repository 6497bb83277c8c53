"""The reference mission driven from Python with fmpy: one FMU2Slave per FMU, variables
connected by matching names, the fixed-step Gauss-Seidel master of cosim at 20 ms (the coupling
of the main job: the plant's outputs to the controller, the controller's outputs, which depend
on them, to the plant, then both step). The orbit at the cut-off must equal the main job's
(the Rust runner on the same FMUs) within 1 km and 0.05 deg."""

import json
import subprocess
from pathlib import Path

import pytest

from cosim import FmpySlave
from cosim.mission import CONTROLLER, PLANT, REFERENCE_STEP_S, EndOfMission, pair

ROOT = Path(__file__).resolve().parents[2]
ORBIT = ["orbit.perigee_altitude", "orbit.apogee_altitude", "orbit.inclination", "orbit.eccentricity"]


def fly_with_fmpy(fmu_paths, step=REFERENCE_STEP_S, stop=900.0):
    """(t at the end of mission, the plant's orbit then); the clock sums the steps, as the main job's."""
    plant = FmpySlave(fmu_paths[PLANT], "plant")
    ctrl = FmpySlave(fmu_paths[CONTROLLER], "controller")
    try:
        plant.initialize()
        ctrl.initialize()
        master = pair(plant, ctrl)
        end = master.run(step, stop_time=stop, until=EndOfMission(master, ctrl))
        assert end.reason == "until", f"no end of mission by t = {stop} s"
        return end.t, dict(zip(ORBIT, plant.get(ORBIT), strict=True))
    finally:
        plant.free()
        ctrl.free()


def main_job_orbit(fmu_paths, tmp_path):
    runner = ROOT / "target" / "release" / "mission-runner"
    if not runner.exists():
        pytest.fail(f"{runner} is missing: ./run-tests builds it with cargo test --workspace --release")
    subprocess.run(
        [
            str(runner),
            "--plant",
            str(fmu_paths["LauncherPlant"]),
            "--controller",
            str(fmu_paths["AttitudeController"]),
            "--coast",
            "0",
            "--quiet",
            "--out",
            str(tmp_path),
        ],
        check=True,
        capture_output=True,
    )
    summary = json.loads((tmp_path / "summary.json").read_text())
    return summary["end_of_mission_s"], summary["orbit_at_end_of_mission"]


def test_fmpy_mission_reaches_the_main_jobs_orbit(fmu_paths, tmp_path):
    t_end, orbit = fly_with_fmpy(fmu_paths)
    t_ref, ref = main_job_orbit(fmu_paths, tmp_path)
    print(f"fmpy: cut-off at {t_end:.2f} s, {orbit}; main job: {t_ref:.2f} s, {ref}")
    assert abs(t_end - t_ref) < 0.05
    assert abs(orbit["orbit.perigee_altitude"] - ref["perigee_altitude_m"]) < 1e3
    assert abs(orbit["orbit.apogee_altitude"] - ref["apogee_altitude_m"]) < 1e3
    assert abs(orbit["orbit.inclination"] * 180.0 / 3.141592653589793 - ref["inclination_deg"]) < 0.05
    # And it is the paper's orbit.
    mean = 0.5 * (orbit["orbit.perigee_altitude"] + orbit["orbit.apogee_altitude"])
    assert abs(mean - 496e3) < 10e3
    assert orbit["orbit.apogee_altitude"] - orbit["orbit.perigee_altitude"] < 10e3
