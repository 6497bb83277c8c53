"""LauncherPlant as FMI 3.0 Model Exchange (dist/fmi3/LauncherPlant.fmu, issue 22) through fmpy:
the description declares <ModelExchange>, the 37 states by their derivatives
(<ContinuousStateDerivative>, derivative=) and the 8 event indicators (one array variable,
`event_indicators`, which the FMI 3.0 layer adds: the model's FMI 2.0 table has no variable
per indicator); fmpy's own ME loop runs it with both of its solvers; and over the first 4 s of
the open-loop lift-off (tests/python/test_model_exchange.py) CVODE at rtol 1e-8 through FMI 3.0
gives the FMI 2.0 Model Exchange run bit for bit, because the FMI 3.0 instance drives an FMI 2.0
Model Exchange instance call for call."""

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

from test_fmi3 import PLANT3
from test_model_exchange import ANGLES, POSITION, VELOCITY, lift_off


def test_the_fmi3_plant_declares_model_exchange_and_validates():
    assert validate_fmu(str(PLANT3)) == []
    md = read_model_description(str(PLANT3))
    assert md.modelExchange is not None and md.coSimulation is not None
    assert md.numberOfContinuousStates == 37 and md.numberOfEventIndicators == 8
    by_vr = {v.valueReference: v for v in md.modelVariables}
    derivatives = [d.variable for d in md.derivatives]
    assert [d.name for d in derivatives[:3]] == [
        "state_derivative.speed",
        "state_derivative.climb_angle",
        "state_derivative.track_angle",
    ]
    # Each derivative names its state (a continuous Float64), each state once.
    states = [d.derivative for d in derivatives]
    assert len({id(s) for s in states}) == 37
    assert all(s.type == "Float64" and s.variability == "continuous" for s in states)
    (indicators,) = md.eventIndicators
    assert indicators.variable.name == "event_indicators" and indicators.variable.dimensions[0].start == 8
    assert by_vr[indicators.variable.valueReference].causality == "local"
    # The one after the table's highest (docs/fmi3.md); a new variable above it would move it.
    assert indicators.variable.valueReference == 3357


@pytest.mark.parametrize("solver", ["CVode", "Euler"])
def test_fmpy_simulates_the_fmi3_model_exchange_plant(solver):
    step = {"Euler": 1e-3}.get(solver)
    r = simulate_fmu(
        str(PLANT3),
        fmi_type="ModelExchange",
        solver=solver,
        step_size=step,
        stop_time=2.0,
        output=["altitude", "speed", "stage"],
    )
    assert r["time"][-1] == pytest.approx(2.0)
    assert 40.0 < r["altitude"][-1] < 60.0 and r["stage"][-1] == 1


def test_cvode_through_fmi3_flies_the_lift_off_as_fmi2_model_exchange(fmu_paths):
    """Measured: every compared variable identical at all 201 points (difference 0.0)."""
    me3 = lift_off(str(PLANT3), "ModelExchange", relative_tolerance=1e-8)
    me2 = lift_off(str(fmu_paths["LauncherPlant"]), "ModelExchange", relative_tolerance=1e-8)
    assert len(me3) == len(me2) == 201 and np.array_equal(me3["time"], me2["time"])
    for n in POSITION + VELOCITY + ANGLES:
        assert np.array_equal(me3[n], me2[n]), (n, float(np.max(np.abs(me3[n] - me2[n]))))
    assert me3["altitude"][-1] > 190.0, "the vehicle rose"
