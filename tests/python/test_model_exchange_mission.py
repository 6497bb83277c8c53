"""The reference mission with the plant as Model Exchange (scripts/fly_me.py: fmpy's CVODE at
rtol 1e-8 integrating LauncherPlant between the 20 ms points, the AttitudeController as
Co-Simulation, Gauss-Seidel) reaches the orbit of the Co-Simulation mission (the main job's
coupling, flown here by cosim over the same FMUs: 498.746 x 502.278 km, i 79.9994 deg at
650.90 s) within 1 km and 0.05 deg. About 25 s for the ME flight and as long for the CS one."""

import importlib.util
import math
from pathlib import Path

from cosim import FmpySlave
from cosim.mission import CONTROLLER, PLANT, REFERENCE_STEP_S, EndOfMission, pair

ROOT = Path(__file__).resolve().parents[2]


def load_fly_me():
    spec = importlib.util.spec_from_file_location("fly_me", ROOT / "scripts" / "fly_me.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def cs_mission(fmu_paths):
    plant = FmpySlave(fmu_paths[PLANT], "plant")
    ctrl = FmpySlave(fmu_paths[CONTROLLER], "controller")
    try:
        plant.initialize()
        ctrl.initialize()
        master = pair(plant, ctrl)
        end = master.run(REFERENCE_STEP_S, stop_time=900.0, until=EndOfMission(master, ctrl))
        assert end.reason == "until"
        names = ["orbit.perigee_altitude", "orbit.apogee_altitude", "orbit.inclination"]
        return end.t, dict(zip(names, plant.get(names), strict=True))
    finally:
        plant.free()
        ctrl.free()


def test_the_model_exchange_mission_reaches_the_cs_orbit(fmu_paths):
    me = load_fly_me().fly(fmu_paths[PLANT], fmu_paths[CONTROLLER], rtol=1e-8, log=lambda _s: None)
    t_cs, cs = cs_mission(fmu_paths)
    print(me, t_cs, cs)
    # The issue asks for 1 km and 0.05 deg. Measured: perigee 0.172 km lower, apogee 0.026 km
    # higher, inclination 1.4e-5 deg, cut-off 0.04 s earlier (two points); asserted at ~3x.
    assert abs(me["perigee_km"] - cs["orbit.perigee_altitude"] / 1e3) < 0.5
    assert abs(me["apogee_km"] - cs["orbit.apogee_altitude"] / 1e3) < 0.08
    assert abs(me["inclination_deg"] - math.degrees(cs["orbit.inclination"])) < 4e-5
    assert abs(me["cut_off_s"] - t_cs) < 0.1
    assert me["events"]["time"] >= 4, "the stage events are time events"
