"""Get/Set FMU state and serialize/deserialize through fmpy: restoring a state and stepping
again reproduces the numbers bit for bit, also in a new instance."""

import pytest

from conftest import IDS
from slave_helpers import default_inputs, initialize, make_slave, run_steps

H, N0, K = 0.05, 60, 40


def start(unzipdirs, mds, fmu_id, name):
    md = mds[fmu_id]
    s = make_slave(unzipdirs[fmu_id], md, name)
    s.instantiate()
    initialize(s, md, inputs=default_inputs(fmu_id))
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
