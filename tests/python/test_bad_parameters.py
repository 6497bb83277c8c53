"""Bad parameters are rejected with a log line naming the variable."""

import math
from ctypes import c_double, c_uint

import pytest

from conftest import ERROR, IDS, OK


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
    assert raw.set(c, "vehicle.mass_table[2].time", 1.0) == OK     # below row 1's time
    assert raw.fmi2ExitInitializationMode(c) == ERROR
    (e,) = raw.errors()
    assert e["status"] == ERROR and "fmi2ExitInitializationMode" in e["msg"]
    assert "vehicle.mass_table[2].time: times must not decrease (1.0 after 5.0)" in e["msg"], e["msg"]
    raw.fmi2FreeInstance(c)


@pytest.mark.parametrize("fmu_id,name", [("LauncherPlant", "initial.azimuth"), ("LauncherPlant", "vehicle.mass_table[2].mass"),
                                         ("AttitudeController", "guidance.theta1"), ("AttitudeController", "control.ascent.k_pitch")])
@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_non_finite_real_parameter_rejected_by_the_setter(raws, fmu_id, name, bad):
    raw = raws[fmu_id]
    raw.messages.clear()
    c = raw.instantiate()
    assert raw.fmi2SetReal(c, (c_uint * 1)(raw.vr(name)), 1, (c_double * 1)(bad)) == ERROR
    (e,) = raw.errors()
    assert name in e["msg"] and "finite" in e["msg"], e["msg"]
    raw.fmi2FreeInstance(c)


@pytest.mark.parametrize("fmu_id,name,value", [("LauncherPlant", "initial.pitch", 2.0), ("AttitudeController", "guidance.theta1", -0.1)])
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
    assert raw.set(c, "guidance.t2", 1.0) == OK   # before guidance.t1 = 2 s
    assert raw.fmi2ExitInitializationMode(c) == ERROR
    assert "guidance.t2" in raw.errors()[-1]["msg"]
    raw.fmi2FreeInstance(c)
