"""Each FMU validated by fmpy and simulated alone with fmpy's simulate_fmu (explicit
output_interval and step_size: checklist 14)."""

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.validation import validate_fmu

from conftest import CONTROLLER_INPUTS, IDS, plant_start_value, stable_plant_params


@pytest.mark.parametrize("fmu_id", IDS)
def test_validate_fmu_reports_no_problem(fmu_paths, fmu_id):
    problems = validate_fmu(str(fmu_paths[fmu_id]))
    assert problems == [], problems


def test_plant_alone_rises_vertically_for_20s(fmu_paths):
    """Zero commands, normal-force/moment coefficients zeroed (see stable_plant_params):
    altitude strictly increasing, mass strictly decreasing, no NaN; the body stays vertical
    in the inertial start frame, and the velocity within the Earth-rotation tilt of the
    local vertical. (That tilt is 1.6 mrad at 20 s in the independent oracle,
    tests/oracle_comparison.rs; launched due north from the equator the plant holds the
    exact vertical until rounding errors tip it, after 15-20 s, then follows the oracle.)"""
    r = simulate_fmu(
        str(fmu_paths["LauncherPlant"]),
        stop_time=20.0,
        step_size=0.01,
        output_interval=0.05,
        start_values=stable_plant_params(),
        output=["altitude", "mass", "speed", "attitude.start.pitch", "climb_angle", "stage"],
    )
    assert len(r) == 401 and r["time"][-1] == pytest.approx(20.0)
    for name in r.dtype.names:
        assert np.all(np.isfinite(r[name])), name
    assert np.all(np.diff(r["altitude"]) > 0)
    assert np.all(np.diff(r["mass"]) < 0)
    assert r["altitude"][-1] > 4000.0
    lift_off_mass = plant_start_value(fmu_paths["LauncherPlant"], "vehicle.mass_table[1].mass")
    assert r["mass"][0] == pytest.approx(lift_off_mass, rel=1e-12) and r["mass"][-1] < lift_off_mass - 1200.0
    assert np.all(np.abs(r["attitude.start.pitch"] - np.pi / 2) < 1e-9)
    assert np.all(np.abs(r["climb_angle"] - np.pi / 2) < 2e-3)
    assert np.all(r["stage"] == 1)


def test_plant_alone_reference_vehicle_vertical_until_8s(fmu_paths):
    """The reference vehicle with zero commands, launched due north (azimuth 0, see
    stable_plant_params): vertical, rising and burning for 8 s."""
    r = simulate_fmu(
        str(fmu_paths["LauncherPlant"]),
        stop_time=8.0,
        step_size=0.01,
        output_interval=0.05,
        start_values={"initial.azimuth": 0.0},
        output=["altitude", "mass", "attitude.start.pitch", "rates.q"],
    )
    assert len(r) == 161
    for name in r.dtype.names:
        assert np.all(np.isfinite(r[name])), name
    assert np.all(np.diff(r["altitude"]) > 0)
    assert np.all(np.diff(r["mass"]) < 0)
    assert np.all(np.abs(r["attitude.start.pitch"] - np.pi / 2) < 1e-6)


def test_plant_alone_reference_vehicle_tumbles_and_discards(fmu_paths):
    """Uncontrolled, the statically unstable reference vehicle diverges; the plant declares
    the loss of control (incidence beyond failure.tumbling_incidence under dynamic pressure)
    with a Discard, and fmpy's simulate_fmu stops there (terminate=True), before 20 s."""
    r = simulate_fmu(
        str(fmu_paths["LauncherPlant"]),
        stop_time=20.0,
        step_size=0.01,
        output_interval=0.05,
        output=["altitude", "rates.q", "aero.alpha", "aero.beta"],
    )
    for name in r.dtype.names:
        assert np.all(np.isfinite(r[name])), name
    assert 8.0 < r["time"][-1] < 13.0, r["time"][-1]
    assert np.degrees(max(np.max(np.abs(r["aero.alpha"])), np.max(np.abs(r["aero.beta"])))) > 20.0


def test_controller_alone_phases_1_2_3(fmu_paths):
    r = simulate_fmu(
        str(fmu_paths["AttitudeController"]),
        stop_time=20.0,
        step_size=0.01,
        output_interval=0.05,
        start_values=CONTROLLER_INPUTS,
        output=[
            "command.u_l",
            "command.u_m",
            "command.u_n",
            "guidance.phase",
            "guidance.desired.pitch",
            "engine.cutoff",
        ],
    )
    assert len(r) == 401
    for n in ["command.u_l", "command.u_m", "command.u_n", "guidance.desired.pitch"]:
        assert np.all(np.isfinite(r[n])), n
    t, ph = r["time"], r["guidance.phase"]
    assert ph[0] == 1
    assert np.all(np.diff(ph) >= 0), "phases only advance"
    first = {p: t[ph == p][0] for p in (1, 2, 3)}
    assert first[1] == 0.0
    assert 2.0 <= first[2] <= 2.2  # guidance.t1 = 2 s
    assert 7.0 <= first[3] <= 7.2  # guidance.t2 = 7 s
    assert np.all(ph[t <= 7.0] <= 2) and np.all(ph[(t > 7.2) & (t < 17.0)] == 3)
    # The pitch-over commands a pitch below the vertical, down to theta1 = 58 deg.
    dp = r["guidance.desired.pitch"]
    assert dp[0] == pytest.approx(np.pi / 2)
    assert dp[(t > 7.2) & (t < 17.0)] == pytest.approx(np.radians(58.0), abs=1e-3)
    assert np.all(np.abs(r["command.u_n"]) < 10.0)
    assert not np.any(r["engine.cutoff"])
