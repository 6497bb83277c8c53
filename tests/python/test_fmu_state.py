"""Get/Set FMU state and serialize/deserialize through fmpy: restoring a state and stepping
again reproduces the numbers bit for bit, also in a new instance and in one initialised
with other parameters.

The plant keeps its running plant when a restored state was taken from it (the usual
rollback) and builds a new one for any other (deserialised) state: the three tests here go
through both paths (same instance; through bytes, into a fresh instance and into one with
other parameters) and compare the results."""

import pytest

from conftest import IDS
from slave_helpers import default_inputs, initialize, make_slave, output_vrs, run_steps

H, N0, K = 0.05, 60, 40


# A parameter of each FMU that changes the flight, and another value for it.
OTHER_PARAMS = {"LauncherPlant": {"initial.azimuth": 0.3}, "AttitudeController": {"guidance.theta1": 1.2}}


def start(unzipdirs, mds, fmu_id, name, params=None):
    md = mds[fmu_id]
    s = make_slave(unzipdirs[fmu_id], md, name)
    s.instantiate()
    initialize(s, md, params=params, inputs=default_inputs(fmu_id))
    return s, md


@pytest.mark.parametrize("fmu_id", IDS)
def test_get_set_state_reproduces_steps(unzipdirs, mds, fmu_id):
    s, md = start(unzipdirs, mds, fmu_id, "a")
    _, t = run_steps(s, md, N0, H)
    state = s.getFMUState()
    first, t_end = run_steps(s, md, K, H, t0=t)
    s.setFMUState(state)
    again, t_end2 = run_steps(s, md, K, H, t0=t)
    assert again == first and t_end2 == t_end
    # The same state restored twice more: still identical.
    s.setFMUState(state)
    assert run_steps(s, md, K, H, t0=t)[0] == first
    s.freeFMUState(state)
    s.terminate()
    s.freeInstance()


@pytest.mark.parametrize("fmu_id", IDS)
def test_serialize_deserialize_into_new_instance(unzipdirs, mds, fmu_id):
    s, md = start(unzipdirs, mds, fmu_id, "a")
    _, t = run_steps(s, md, N0, H)
    state = s.getFMUState()
    blob = s.serializeFMUState(state)
    assert isinstance(blob, bytes) and len(blob) > 28
    first, _ = run_steps(s, md, K, H, t0=t)

    # Same instance, through the bytes.
    restored = s.deSerializeFMUstate(blob)
    s.setFMUState(restored)
    assert run_steps(s, md, K, H, t0=t)[0] == first
    s.freeFMUState(restored)
    s.freeFMUState(state)

    # A new instance, freshly instantiated (not initialized) in another slave.
    other = make_slave(unzipdirs[fmu_id], md, "b")
    other.instantiate()
    st2 = other.deSerializeFMUstate(blob)
    other.setFMUState(st2)
    assert run_steps(other, md, K, H, t0=t)[0] == first
    # Serializing the restored state gives the same bytes.
    again = other.getFMUState()
    other.setFMUState(st2)
    assert other.serializeFMUState(st2) == blob
    other.freeFMUState(again)
    other.freeFMUState(st2)
    for x in (s, other):
        x.terminate()
        x.freeInstance()


@pytest.mark.parametrize("fmu_id", IDS)
def test_a_state_restored_into_an_instance_with_other_parameters_brings_its_own(unzipdirs, mds, fmu_id):
    s, md = start(unzipdirs, mds, fmu_id, "a")
    base, t = run_steps(s, md, N0, H)
    at_save = s.getReal(output_vrs(md))
    state = s.getFMUState()
    blob = s.serializeFMUState(state)
    first, _ = run_steps(s, md, K, H, t0=t)

    other, _ = start(unzipdirs, mds, fmu_id, "b", params=OTHER_PARAMS[fmu_id])
    own, _ = run_steps(other, md, N0, H)
    assert own[-1] != base[-1]  # the parameter does change the flight
    st = other.deSerializeFMUstate(blob)
    other.setFMUState(st)
    assert other.getReal(output_vrs(md)) == at_save
    assert run_steps(other, md, K, H, t0=t)[0] == first
    # Its own configuration is gone with the state: a state of it now holds the restored one.
    other.setFMUState(st)
    mine = other.getFMUState()
    assert other.serializeFMUState(mine) == blob
    assert run_steps(other, md, K, H, t0=t)[0] == first
    for x, states in ((s, [state]), (other, [st, mine])):
        for y in states:
            x.freeFMUState(y)
        x.terminate()
        x.freeInstance()
