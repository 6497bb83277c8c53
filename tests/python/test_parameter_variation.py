"""fmpy's parameter-variation pattern: one instance, reset between runs without
terminating, parameters set in Initialization Mode; each run equals (bit for bit) a run
of a fresh instance with the same parameters."""

import pytest

from conftest import IDS
from slave_helpers import default_inputs, initialize, make_slave, run_steps

CASES = {
    "LauncherPlant": ("initial.azimuth", [0.0, 0.5, 1.2, 2.0, 0.5]),
    "AttitudeController": ("guidance.theta1", [1.0, 0.9, 1.2, 1.0]),
}
N, H = 150, 0.05  # 7.5 s (the controller passes phases 1, 2, 3)


def one_run(slave, md, fmu_id, name, value):
    initialize(slave, md, params={name: value}, inputs=default_inputs(fmu_id))
    rows, _ = run_steps(slave, md, N, H)
    return rows


@pytest.mark.parametrize("fmu_id", IDS)
def test_reset_and_rerun_equals_fresh_instances(unzipdirs, mds, fmu_id):
    md = mds[fmu_id]
    name, values = CASES[fmu_id]
    reused = make_slave(unzipdirs[fmu_id], md, "reused")
    reused.instantiate()
    results = []
    for i, x in enumerate(values):
        if i > 0:
            reused.reset()
        results.append(one_run(reused, md, fmu_id, name, x))
    reused.terminate()
    reused.freeInstance()

    for x, got in zip(values, results, strict=True):
        fresh = make_slave(unzipdirs[fmu_id], md, "fresh")
        fresh.instantiate()
        want = one_run(fresh, md, fmu_id, name, x)
        fresh.terminate()
        fresh.freeInstance()
        assert got == want, f"{name} = {x}: reset run differs from a fresh instance"
    # The parameter matters: different values give different results, equal values equal ones.
    assert results[0] != results[1]
    assert results[1] == results[-1] if values[1] == values[-1] else results[0] == results[-1]
