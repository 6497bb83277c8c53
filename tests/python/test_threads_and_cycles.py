"""Instances are independent (checklist 29): two instances on two threads give the same
numbers as one after the other; a thousand load/instantiate/step/free/unload cycles leave
the resident memory flat. fmpy 0.3.32's FMU2Slave.freeInstance() calls fmi2FreeInstance
and then self.freeLibrary(), i.e. dlclose of the handle its constructor dlopen'ed."""

import threading
import time

import psutil
import pytest
from fmpy import extract

from conftest import IDS
from slave_helpers import default_inputs, initialize, make_slave, run_steps

N, H = 150, 0.05  # 7.5 s: the uncontrolled plant is still vertical, the controller in phase 3


def full_run(unzipdir, md, fmu_id, name, params):
    s = make_slave(unzipdir, md, name)
    s.instantiate()
    initialize(s, md, params=params, inputs=default_inputs(fmu_id))
    rows, _ = run_steps(s, md, N, H)
    s.terminate()
    s.freeInstance()
    return rows


PARAMS = {
    "LauncherPlant": [{"initial.azimuth": 0.3}, {"initial.azimuth": 1.1}],
    "AttitudeController": [{"guidance.theta1": 1.0}, {"guidance.theta1": 1.1}],
}


@pytest.mark.parametrize("fmu_id", IDS)
def test_two_threads_equal_sequential(unzipdirs, mds, fmu_id):
    md, d = mds[fmu_id], unzipdirs[fmu_id]
    sequential = [full_run(d, md, fmu_id, f"seq{i}", p) for i, p in enumerate(PARAMS[fmu_id])]
    results = [None, None]
    errors = []
    barrier = threading.Barrier(2)

    def work(i):
        try:
            barrier.wait()
            results[i] = full_run(d, md, fmu_id, f"thr{i}", PARAMS[fmu_id][i])
        except Exception as e:  # pragma: no cover - reported below
            errors.append(e)

    threads = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors, errors
    assert results[0] == sequential[0]
    assert results[1] == sequential[1]
    assert sequential[0] != sequential[1]


def one_cycle(d, md, fmu_id):
    s = make_slave(d, md, "cycle")  # dlopen
    s.instantiate()
    initialize(s, md, inputs=default_inputs(fmu_id))
    s.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.05)
    s.doStep(currentCommunicationPoint=0.05, communicationStepSize=0.05)
    s.terminate()
    s.freeInstance()  # fmi2FreeInstance, then dlclose


def test_thousand_load_step_unload_cycles_leave_rss_flat(fmu_paths, mds, tmp_path):
    """RSS after cycle 1000 minus RSS after cycle 100 < 2 MB (a leak of 1 kB per cycle of
    each FMU would add 1.8 MB; the libraries themselves are 8 MB each). The FMUs are
    extracted to a directory of their own, so that no other test's handle keeps these
    library files loaded, and afterwards neither file may still be mapped."""
    unzipdirs = {i: extract(str(fmu_paths[i]), unzipdir=str(tmp_path / i)) for i in IDS}
    proc = psutil.Process()
    t0 = time.monotonic()
    rss = {}
    for k in range(1, 1001):
        for fmu_id in IDS:
            one_cycle(unzipdirs[fmu_id], mds[fmu_id], fmu_id)
        if k in (100, 1000):
            rss[k] = proc.memory_info().rss
    elapsed = time.monotonic() - t0
    growth = rss[1000] - rss[100]
    print(
        f"1000 cycles of both FMUs: {elapsed:.1f} s; RSS {rss[100] / 2**20:.1f} MB at 100, "
        f"{rss[1000] / 2**20:.1f} MB at 1000, growth {growth / 1024:.0f} kB"
    )
    maps = open("/proc/self/maps").read()
    for fmu_id in IDS:
        assert str(tmp_path / fmu_id) not in maps, f"{fmu_id}.so is still mapped: dlclose did not unload it"
    assert growth < 2 * 2**20, f"RSS grew by {growth / 1024:.0f} kB between cycle 100 and 1000"
    assert elapsed < 120
