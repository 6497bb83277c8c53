"""Bad parameters are rejected with a log line naming the variable."""

import math
from ctypes import c_double, c_uint

import pytest

from conftest import ERROR, OK


def test_mass_table_time_not_increasing_rejected_at_exit_initialization(raws):
    raw = raws["LauncherPlant"]
    raw.messages.clear()
    c = raw.instantiate()
    t1 = float(raw.vars["vehicle.mass_table[1].time"].start)
    t2 = float(raw.vars["vehicle.mass_table[2].time"].start)
    assert t2 > t1
    assert raw.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) == OK
    assert raw.fmi2EnterInitializationMode(c) == OK
    assert raw.set(c, "vehicle.mass_table[1].time", 5.0) == OK
    assert raw.set(c, "vehicle.mass_table[2].time", 1.0) == OK  # below row 1's time
    assert raw.fmi2ExitInitializationMode(c) == ERROR
    (e,) = raw.errors()
    assert e["status"] == ERROR and "fmi2ExitInitializationMode" in e["msg"]
    assert "vehicle.mass_table[2].time: times must not decrease (1.0 after 5.0)" in e["msg"], e["msg"]
    raw.fmi2FreeInstance(c)


@pytest.mark.parametrize(
    "fmu_id,name",
    [
        ("LauncherPlant", "initial.azimuth"),
        ("LauncherPlant", "vehicle.mass_table[2].mass"),
        ("AttitudeController", "guidance.theta1"),
        ("AttitudeController", "control.ascent.k_pitch"),
    ],
)
@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_non_finite_real_parameter_rejected_by_the_setter(raws, fmu_id, name, bad):
    raw = raws[fmu_id]
    raw.messages.clear()
    c = raw.instantiate()
    assert raw.fmi2SetReal(c, (c_uint * 1)(raw.vr(name)), 1, (c_double * 1)(bad)) == ERROR
    (e,) = raw.errors()
    assert name in e["msg"] and "finite" in e["msg"], e["msg"]
    raw.fmi2FreeInstance(c)


@pytest.mark.parametrize(
    "fmu_id,name,value", [("LauncherPlant", "initial.pitch", 2.0), ("AttitudeController", "guidance.theta1", -0.1)]
)
def test_out_of_range_parameter_rejected(raws, fmu_id, name, value):
    raw = raws[fmu_id]
    raw.messages.clear()
    c = raw.instantiate()
    assert raw.set(c, name, value) == ERROR
    assert name in raw.errors()[-1]["msg"] and "range" in raw.errors()[-1]["msg"]
    raw.fmi2FreeInstance(c)


def test_controller_t2_before_t1_rejected_at_exit_initialization(raws):
    raw = raws["AttitudeController"]
    raw.messages.clear()
    c = raw.instantiate()
    assert raw.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) == OK
    assert raw.fmi2EnterInitializationMode(c) == OK
    assert raw.set(c, "guidance.t2", 1.0) == OK  # before guidance.t1 = 2 s
    assert raw.fmi2ExitInitializationMode(c) == ERROR
    assert "guidance.t2" in raw.errors()[-1]["msg"]
    raw.fmi2FreeInstance(c)


# ---- The table of every class of bad parameter (docs/robustness.md "Bad parameters") ---------------------

from bad_parameter_cases import CASES  # noqa: E402


def _case_id(case):
    fmu, sets, call, _ = case
    ((name, value),) = sets.items()
    return f"{fmu[0]}-{name}={value}"


@pytest.mark.parametrize("case", CASES, ids=[_case_id(c) for c in CASES])
def test_bad_parameter_table(raws, case):
    """The value is set in Initialization Mode; the expected call returns fmi2Error with
    exactly one fmi2Error log line, the exact message of the table; every earlier call
    returned OK. The instance is then in Error: fmi2Reset brings it back and the reference
    parameters initialise again."""
    fmu, sets, call, message = case
    raw = raws[fmu]
    raw.messages.clear()
    c = raw.instantiate()
    assert c
    assert raw.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) == OK
    assert raw.fmi2EnterInitializationMode(c) == OK
    rejected_at = None
    for name, value in sets.items():
        st = raw.set(c, name, value)
        if st != OK:
            assert st == ERROR
            rejected_at = {
                "Real": "fmi2SetReal",
                "Integer": "fmi2SetInteger",
                "Boolean": "fmi2SetBoolean",
                "String": "fmi2SetString",
            }[raw.vars[name].type]
            break
    if rejected_at is None:
        assert raw.fmi2ExitInitializationMode(c) == ERROR
        rejected_at = "fmi2ExitInitializationMode"
    assert rejected_at == call
    errors = raw.errors()
    assert [e["msg"] for e in errors] == [message]
    assert errors[0]["status"] == ERROR and errors[0]["category"] == "logStatusError"
    # Error state: a getter is refused; Reset recovers and the defaults are valid.
    assert raw.fmi2Reset(c) == OK
    raw.initialize(c)
    raw.fmi2FreeInstance(c)


def test_bad_parameter_table_is_in_the_robustness_doc():
    """Every message of the table appears verbatim in docs/robustness.md's table."""
    import pathlib

    doc = (pathlib.Path(__file__).resolve().parents[2] / "docs" / "robustness.md").read_text()
    missing = [m for *_, m in CASES if m.replace("|", "\\|") not in doc]
    assert not missing, missing
