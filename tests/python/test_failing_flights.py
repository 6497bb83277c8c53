"""Flights that go wrong on purpose. In each, fmi2DoStep of the plant returns fmi2Discard
with one logStatusDiscard line saying what happened and when; fmi2GetBooleanStatus
(fmi2Terminated) answers true, fmi2GetRealStatus(fmi2LastSuccessfulTime) answers the start
of the discarded step, which is also the FMU's time; the outputs stay readable and finite
at that time; further steps are refused (state StepFailed); fmi2Terminate is OK."""

import math
import re
from ctypes import byref, c_double, c_int

import pytest

from conftest import DISCARD, ERROR, LAST_SUCCESSFUL_TIME, OK, TERMINATED, stable_plant_params
from coupling import Mission, all_finite, outputs

GAINS = ["k_roll", "k_pitch", "k_yaw", "k_p", "k_q", "k_r", "k_alpha", "k_beta", "k_delta_n", "k_delta_m"]
ZERO_GAINS = {f"control.{s}.{k}": 0.0 for s in ("ascent", "injection") for k in GAINS}
NUM = r"-?\d+(?:\.\d+)?"


def discard_line(raw, tc, h):
    """The one Discard line of the failed step, with its common frame checked; returns the
    failure text between 'flight failure: ' and the closing ' (step from ...)'."""
    lines = [m for m in raw.messages if m["status"] != OK]
    assert len(lines) == 1, lines
    m = lines[0]
    assert m["status"] == DISCARD and m["category"] == "logStatusDiscard", m
    g = re.fullmatch(
        r"fmi2DoStep: step from (\S+) by (\S+) discarded: flight failure: (.*) "
        r"\(step from t = (\S+) s; outputs stay at t = (\S+) s\)",
        m["msg"],
    )
    assert g, m["msg"]
    assert float(g.group(1)) == tc and float(g.group(2)) == h, m["msg"]
    assert float(g.group(4)) == tc and float(g.group(5)) == tc, m["msg"]
    return g.group(3)


def assert_failed_state(raw, c, tc, h):
    term = c_int(0)
    assert raw.fmi2GetBooleanStatus(c, TERMINATED, byref(term)) == OK and term.value == 1
    last = c_double(-1.0)
    assert raw.fmi2GetRealStatus(c, LAST_SUCCESSFUL_TIME, byref(last)) == OK and last.value == tc
    assert raw.get(c, "time") == tc
    outs = outputs(raw, c)
    assert all_finite(outs), outs
    assert raw.get(c, "altitude") >= 0.0
    raw.messages.clear()
    assert raw.fmi2DoStep(c, tc, h, 1) == ERROR  # StepFailed: no more steps
    assert "illegal call sequence" in raw.errors()[-1]["msg"]
    return outs


def test_zero_controller_gains_tumbling(raws):
    """The controller's 20 gains zeroed: the statically unstable vehicle leaves the vertical
    and the plant reports tumbling (incidence or sideslip past 45 deg above 1 kPa) at about
    10 s. With the reference gains the same coupling flies past 20 s."""
    p = raws["LauncherPlant"]
    m = Mission(raws, ctrl_params=ZERO_GAINS, name="zero")
    h = 0.05
    try:
        p.messages.clear()
        for _ in range(1000):
            sp, sc = m.step(h)
            if sp != OK:
                break
        assert sp == DISCARD and sc == OK
        text = discard_line(p, m.t, h)
        g = re.fullmatch(
            rf"tumbling at t = ({NUM}) s: incidence ({NUM}) deg, sideslip ({NUM}) deg at a dynamic pressure of ({NUM}) kPa",
            text,
        )
        assert g, text
        t_fail, alpha, beta, q = map(float, g.groups())
        assert m.t < t_fail <= m.t + h + 1e-3 and 5.0 < t_fail < 20.0
        # (the message gives 0.1 deg: a value just past 45 deg prints as 45.0)
        assert max(abs(alpha), abs(beta)) >= 45.0 and q > 1.0
        # The last good outputs: still below the limit at the last good time.
        assert max(abs(p.get(m.pc, "aero.alpha")), abs(p.get(m.pc, "aero.beta"))) <= math.radians(45.0)
        before = outputs(p, m.pc)
        outs = assert_failed_state(p, m.pc, m.t, h)
        assert outs == before
    finally:
        m.free()
    ok = Mission(raws, name="reference")
    try:
        for _ in range(2000):
            assert ok.step(0.01) == (OK, OK), p.messages[-2:]
    finally:
        ok.free()


def test_horizontal_lift_off_ground_impact(raws):
    """initial.pitch = 0: horizontal 1 m above the pad, the plant hits the ground."""
    p = raws["LauncherPlant"]
    p.messages.clear()
    c = p.instantiate()
    p.initialize(c, {"initial.pitch": 0.0})
    t, h = 0.0, 0.1
    for _ in range(100):
        st = p.fmi2DoStep(c, t, h, 1)
        if st != OK:
            break
        t += h
    assert st == DISCARD
    text = discard_line(p, t, h)
    g = re.fullmatch(rf"ground impact at t = ({NUM}) s", text)
    assert g, text
    assert t < float(g.group(1)) <= t + h
    assert_failed_state(p, c, t, h)
    p.fmi2FreeInstance(c)


def test_early_cut_off_orbit_decays(raws):
    """The coupled flight with the engine cut off at 150 s (137 km, far below orbital speed):
    the plant coasts up and back down and reports the orbit decayed into the atmosphere
    when it falls below failure.reentry_altitude = 100 km, at about 843 s."""
    p = raws["LauncherPlant"]
    m = Mission(raws, name="cutoff")
    try:
        while m.t < 150.0 - 1e-9:
            assert m.step(0.01) == (OK, OK), p.messages[-2:]
        assert p.get(m.pc, "altitude") > 100e3 and not p.get(m.pc, "engine.is_cut_off")
        m.force_cutoff = True
        p.messages.clear()
        h = 0.5
        for _ in range(4000):
            sp, sc = m.step(h)
            if sp != OK:
                break
        assert sp == DISCARD
        text = discard_line(p, m.t, h)
        g = re.fullmatch(
            rf"orbit decayed into the atmosphere: altitude ({NUM}) km at t = ({NUM}) s after the cut-off", text
        )
        assert g, text
        alt_km, t_fail = map(float, g.groups())
        assert 99.0 < alt_km <= 100.0 and m.t < t_fail <= m.t + h and t_fail > 300.0
        assert p.get(m.pc, "engine.is_cut_off") and p.get(m.pc, "thrust") == 0.0
        assert p.get(m.pc, "altitude") >= 100e3  # the last good outputs, above the limit
        assert_failed_state(p, m.pc, m.t, h)
    finally:
        m.free()


def test_non_finite_state_from_a_1e300_s_step(raws):
    """The only way found to make the state non-finite through the API (the tumbling and
    ground checks come first otherwise): a 1e300 s step on the vertically rising plant. Its
    sub-steps are 5e280 s long, the first RK4 sub-step overflows, and the plant reports the
    component and the time (Rust unit: tests/flight_failures.rs builds a NaN state)."""
    p = raws["LauncherPlant"]
    p.messages.clear()
    c = p.instantiate()
    p.initialize(c, stable_plant_params())
    before = outputs(p, c)
    assert p.fmi2DoStep(c, 0.0, 1e300, 1) == DISCARD
    text = discard_line(p, 0.0, 1e300)
    assert re.fullmatch(r"state '\w+' became non-finite at t = \d+\.\d{3} s", text), text
    assert outputs(p, c) == before
    assert_failed_state(p, c, 0.0, 1e300)
    p.fmi2FreeInstance(c)


@pytest.mark.parametrize("case", ["zero gains", "ground"])
def test_terminate_and_reset_after_a_failed_flight(raws, case):
    """After the Discard the master may terminate (OK) and reset the instance; it flies again."""
    p = raws["LauncherPlant"]
    if case == "ground":
        c = p.instantiate()
        p.initialize(c, {"initial.pitch": 0.0})
        t = 0.0
        while p.fmi2DoStep(c, t, 0.1, 1) == OK:
            t += 0.1
        assert p.fmi2Terminate(c) == OK
        assert all_finite(outputs(p, c))
        assert p.fmi2Reset(c) == OK
        p.initialize(c)
        assert p.fmi2DoStep(c, 0.0, 1.0, 1) == OK
        p.fmi2FreeInstance(c)
    else:
        m = Mission(raws, ctrl_params=ZERO_GAINS, name="zt")
        while m.step(0.05)[0] == OK:
            pass
        assert p.fmi2Terminate(m.pc) == OK and raws["AttitudeController"].fmi2Terminate(m.cc) == OK
        m.free()
