"""FMU state save/restore against a step, through fmpy (what a master that rolls back pays):
per FMU, after 1 s of flight, the mean time of fmi2GetFMUstate into an existing state,
fmi2SetFMUstate, fmi2DoStep of 10 ms and fmi2SerializeFMUstate; best of --reps rounds of
--n calls each. Run with the test venv: .venv/bin/python scripts/bench_fmu_state.py
(after ./build-fmu)."""

import argparse
import ctypes
import shutil
import time
from pathlib import Path

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

ROOT = Path(__file__).resolve().parents[1]


def timed(f, n):
    t0 = time.perf_counter()
    for _ in range(n):
        f()
    return (time.perf_counter() - t0) / n


def bench(path, n, reps):
    """{get, set, step, ser: best mean seconds per call}, and the serialized state's size, of
    the FMU at `path`. (One function per FMU: the closures below are called only while it
    runs and bind this FMU's instance and state, not a loop's last ones.)"""
    md = read_model_description(str(path))
    d = extract(str(path))
    f = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier, instanceName="bench")
    f.instantiate()
    f.setupExperiment(startTime=0.0)
    f.enterInitializationMode()
    f.exitInitializationMode()
    t = [0.0]
    for _ in range(100):
        f.doStep(t[0], 0.01)
        t[0] += 0.01
    state = f.getFMUstate()
    t_saved = t[0]

    def get():
        f.fmi2GetFMUstate(f.component, ctypes.byref(state))

    def step():
        f.doStep(t[0], 0.01)
        t[0] += 0.01

    def set_():
        f.setFMUstate(state)
        t[0] = t_saved

    def serialize():
        f.serializeFMUstate(state)

    best = {"get": 1e9, "set": 1e9, "step": 1e9, "ser": 1e9}
    for _ in range(reps):
        best["get"] = min(best["get"], timed(get, n))
        best["set"] = min(best["set"], timed(set_, n))
        set_()
        best["step"] = min(best["step"], timed(step, n))
        set_()
        best["ser"] = min(best["ser"], timed(serialize, n))
    size = len(f.serializeFMUstate(state))
    f.freeFMUstate(state)
    f.terminate()
    f.freeInstance()
    shutil.rmtree(d, ignore_errors=True)
    return best, size


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=500)
    ap.add_argument("--reps", type=int, default=5)
    ap.add_argument("--dist", default=str(ROOT / "dist"), help="directory with the two FMUs [dist]")
    a = ap.parse_args()
    print(
        f"{'FMU':20} {'GetFMUstate':>12} {'SetFMUstate':>12} {'DoStep':>9} {'Serialize':>10} {'bytes':>7}   "
        f"(us per call, best of {a.reps} x {a.n})"
    )
    for name in ["LauncherPlant", "AttitudeController"]:
        best, size = bench(Path(a.dist) / f"{name}.fmu", a.n, a.reps)
        print(
            f"{name:20} {best['get'] * 1e6:12.1f} {best['set'] * 1e6:12.1f} {best['step'] * 1e6:9.1f} "
            f"{best['ser'] * 1e6:10.1f} {size:7d}"
        )


if __name__ == "__main__":
    main()
