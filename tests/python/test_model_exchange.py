"""LauncherPlant as Model Exchange through fmpy: the FMU carries both interfaces and validates;
fmpy's own ME simulation (CVODE) runs it; over the first 4 s of the reference lift-off (open
loop, commands 0, before the unstable vehicle diverges) CVODE at rtol 1e-8 agrees with the
Co-Simulation plant (its RK4 at 20 ms) within 1 mm and 1e-6 rad.

The angles compared are those the vertical rise defines: the start-frame attitude, the climb
angle, incidence, sideslip, the geographic pitch, the body rates. The track angle chi, the bank
mu and the geographic roll and yaw are not defined along the vertical (chi is the direction of
a horizontal speed of 0.01 m/s; the geographic roll and yaw at theta_g = 90 deg have only a sum):
the horizontal velocity (NED north, east) and the start-frame attitude, which determine them
where they exist, are compared instead."""

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

POSITION = ["position_eci.x", "position_eci.y", "position_eci.z", "altitude"]
VELOCITY = ["velocity_eci.x", "velocity_eci.y", "velocity_eci.z", "velocity_ned.north", "velocity_ned.east"]
ANGLES = [
    "attitude.start.roll",
    "attitude.start.yaw",
    "attitude.start.pitch",
    "attitude.geographic.pitch",
    "climb_angle",
    "aero.alpha",
    "aero.beta",
    "rates.p",
    "rates.q",
    "rates.r",
    "actuator.delta_m",
    "actuator.delta_n",
]


def test_the_plant_carries_both_interfaces_and_validates(fmu_paths):
    path = str(fmu_paths["LauncherPlant"])
    assert validate_fmu(path) == []
    md = read_model_description(path)
    assert md.modelExchange is not None and md.coSimulation is not None
    assert md.numberOfContinuousStates == 37 and md.numberOfEventIndicators == 8
    states = [d.variable.name for d in md.derivatives]
    assert states[:6] == [
        "state_derivative.speed",
        "state_derivative.climb_angle",
        "state_derivative.track_angle",
        "state_derivative.latitude",
        "state_derivative.longitude",
        "state_derivative.geocentric_altitude",
    ]


def lift_off(path, fmi_type, **kwargs):
    """4 s of the open-loop lift-off at 20 ms output points; an event's second row dropped."""
    r = simulate_fmu(
        path, fmi_type=fmi_type, stop_time=4.0, output_interval=0.02, output=POSITION + VELOCITY + ANGLES, **kwargs
    )
    t = r["time"]
    return r[np.r_[t[1:] != t[:-1], True]]


def test_cvode_flies_the_lift_off_as_the_cs_plant(fmu_paths):
    path = str(fmu_paths["LauncherPlant"])
    me = lift_off(path, "ModelExchange", relative_tolerance=1e-8)
    cs = lift_off(path, "CoSimulation")
    assert len(me) == len(cs) == 201 and np.array_equal(me["time"], cs["time"])
    worst = {n: float(np.max(np.abs(me[n] - cs[n]))) for n in POSITION + VELOCITY + ANGLES}
    print({n: f"{v:.2e}" for n, v in worst.items()})
    # The issue asks for 1 mm and 1e-6 rad; measured: 1.4e-4 m (altitude, position x),
    # 2.7e-6 m/s, 1.5e-8 rad (the geographic pitch; the climb angle 8.4e-9): asserted at ~3x.
    assert max(worst[n] for n in POSITION) < 4e-4
    assert max(worst[n] for n in VELOCITY) < 8e-6
    assert max(worst[n] for n in ANGLES) < 4.5e-8
    assert cs["altitude"][-1] > 190.0, "the vehicle rose"


def test_a_tighter_tolerance_closes_in_on_the_cs_plant(fmu_paths):
    """The difference is CVODE's error, not the model's: at rtol 1e-10 it is 100 times smaller
    (the altitude's difference from the CS plant's RK4: 1.4e-4 m at 1e-8, 1.7e-6 m at 1e-10 measured
    with the altitude's nominal 1e3 m)."""
    path = str(fmu_paths["LauncherPlant"])
    cs = lift_off(path, "CoSimulation")
    errors = [
        float(np.max(np.abs(lift_off(path, "ModelExchange", relative_tolerance=rtol)["altitude"] - cs["altitude"])))
        for rtol in (1e-8, 1e-10)
    ]
    print(errors)
    assert errors[1] < errors[0] / 30


@pytest.mark.parametrize("solver", ["CVode", "Euler"])
def test_fmpy_simulates_the_model_exchange_plant(fmu_paths, solver):
    """fmpy's ME loop (its event handling, completedIntegratorStep) with both of its solvers."""
    step = {"Euler": 1e-3}.get(solver)
    r = simulate_fmu(
        str(fmu_paths["LauncherPlant"]),
        fmi_type="ModelExchange",
        solver=solver,
        step_size=step,
        stop_time=2.0,
        output=["altitude", "speed", "stage"],
    )
    assert r["time"][-1] == pytest.approx(2.0)
    assert 40.0 < r["altitude"][-1] < 60.0 and r["stage"][-1] == 1
