"""Concurrency and determinism of the real libraries through ctypes (the GIL is released
during every foreign call, so the FMU code runs truly in parallel on the threads).

- Sixteen coupled missions (16 plant and 16 controller instances, four parameter variants)
  stepped on eight threads, 2000 steps of 10 ms each (20 s of flight): every snapshot
  (all Real outputs of both FMUs after every 100th step and at the end) is bit-identical to
  the same variant run alone, before, on the main thread.
- A mission serialised at t = 30 s (fmi2GetFMUstate + fmi2SerializeFMUstate of both FMUs,
  written to files) and restored in a NEW Python process (which extracts and loads the FMUs
  itself, instantiates, fmi2DeSerializeFMUstate + fmi2SetFMUstate) continues for 300 steps
  bit-identically with this process continuing from the same point."""

import os
import subprocess
import sys
import threading

from conftest import DIST, OK
from coupling import Mission

H, N, EVERY = 0.01, 2000, 100
VARIANTS = [
    ({}, {}),
    ({"initial.azimuth": 0.3}, {}),
    ({}, {"guidance.theta1": 1.2}),
    ({"initial.azimuth": -0.2}, {"control.ascent.k_pitch": 3.0}),
]


def fly(raws, variant, name):
    pp, cp = VARIANTS[variant]
    m = Mission(raws, plant_params=pp, ctrl_params=cp, name=name)
    snaps = []
    try:
        for k in range(1, N + 1):
            st = m.step(H)
            assert st == (OK, OK), (name, k, st)
            if k % EVERY == 0:
                snaps.append(m.snapshot())
    finally:
        m.free()
    return snaps


def test_sixteen_coupled_missions_on_eight_threads_equal_one_alone(raws):
    alone = [fly(raws, v, f"alone{v}") for v in range(len(VARIANTS))]
    assert len({a[-1] for a in alone}) == len(VARIANTS), "the variants must differ"
    results, errors = {}, []
    barrier = threading.Barrier(8)

    def worker(w):
        try:
            barrier.wait()
            # Two missions per thread, interleaved step by step (two live instances of each FMU).
            ids = [2 * w, 2 * w + 1]
            ms = {i: Mission(raws, *VARIANTS[i % len(VARIANTS)], name=f"t{w}m{i}") for i in ids}
            snaps = {i: [] for i in ids}
            for k in range(1, N + 1):
                for i in ids:
                    assert ms[i].step(H) == (OK, OK), (i, k)
                    if k % EVERY == 0:
                        snaps[i].append(ms[i].snapshot())
            for i in ids:
                ms[i].free()
                results[i] = snaps[i]
        except BaseException as e:  # pragma: no cover - reported below
            errors.append(repr(e))

    threads = [threading.Thread(target=worker, args=(w,)) for w in range(8)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors, errors
    assert sorted(results) == list(range(16))
    for i, snaps in results.items():
        assert snaps == alone[i % len(VARIANTS)], (
            f"mission {i} (variant {i % len(VARIANTS)}) differs from the run alone"
        )


def test_state_restored_in_a_new_process_continues_bit_identically(raws, tmp_path):
    t_save, n_more = 30.0, 300
    m = Mission(raws, name="parent")
    try:
        while m.t < t_save - 1e-9:
            assert m.step(H) == (OK, OK)
        t0 = m.t
        ps, cs = m.serialize()
        (tmp_path / "plant.state").write_bytes(ps)
        (tmp_path / "ctrl.state").write_bytes(cs)
        here = []
        for _ in range(n_more):
            assert m.step(H) == (OK, OK)
            here.append(m.snapshot().hex())
    finally:
        m.free()
    child = subprocess.run(
        [
            sys.executable,
            os.path.join(os.path.dirname(__file__), "restore_child.py"),
            str(DIST),
            str(tmp_path / "plant.state"),
            str(tmp_path / "ctrl.state"),
            t0.hex(),
            repr(H),
            str(n_more),
        ],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert child.returncode == 0, child.stderr[-2000:]
    there = child.stdout.split()
    assert len(there) == n_more
    first_diff = next((k for k in range(n_more) if here[k] != there[k]), None)
    assert first_diff is None, f"the restored run differs from step {first_diff} on"
