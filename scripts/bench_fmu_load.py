#!/usr/bin/env python3
"""What loading an FMU costs a master that extracts the archive at every load, as fmpy's
simulate_fmu does: fmpy.extract (unzip to a temporary directory), read_model_description,
and fmi2Instantiate + fmi2SetupExperiment + fmi2Enter/ExitInitializationMode through
fmpy's FMU2Slave; then fmi2Terminate, fmi2FreeInstance and the directory removed.

  .venv/bin/python scripts/bench_fmu_load.py                     # dist/'s two FMUs
  .venv/bin/python scripts/bench_fmu_load.py --compare DIR       # and DIR's, alternating

Prints per FMU the archive size, the library's size and the best and median of each part
over --reps loads, the FMUs loaded in alternation (side by side on a noisy machine). To
compare with libraries that keep their debug information:
  ./build-fmu --keep-debug-info --out /tmp/dist-debug && ./build-fmu
  .venv/bin/python scripts/bench_fmu_load.py --compare /tmp/dist-debug
(the second ./build-fmu restores dist/; modelDescription/ and docs/ are the same either way).
"""

import argparse
import shutil
import statistics
import sys
import time
import zipfile
from pathlib import Path

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

ROOT = Path(__file__).resolve().parent.parent
NAMES = ("LauncherPlant", "AttitudeController")


def load_once(path):
    t0 = time.perf_counter()
    d = extract(str(path))
    t1 = time.perf_counter()
    md = read_model_description(d)
    t2 = time.perf_counter()
    s = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier, instanceName="load")
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    t3 = time.perf_counter()
    s.terminate()
    s.freeInstance()
    shutil.rmtree(d, ignore_errors=True)
    return t1 - t0, t2 - t1, t3 - t2


def library_size(path):
    with zipfile.ZipFile(path) as z:
        return sum(i.file_size for i in z.infolist() if i.filename.startswith("binaries/"))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--dist", default=str(ROOT / "dist"), help="directory of the FMUs (default dist/)")
    ap.add_argument("--compare", help="another directory with the same two FMUs, loaded in alternation")
    ap.add_argument("--reps", type=int, default=15, help="loads of each FMU (default 15)")
    a = ap.parse_args()
    dirs = [Path(a.dist)] + ([Path(a.compare)] if a.compare else [])
    paths = [d / f"{n}.fmu" for d in dirs for n in NAMES]
    for p in paths:
        if not p.is_file():
            sys.exit(f"bench_fmu_load: {p} not found (./build-fmu makes dist/)")
    times = {p: [] for p in paths}
    for p in paths:  # one untimed load each: the page cache and fmpy's imports
        load_once(p)
    for _ in range(a.reps):
        for p in paths:
            times[p].append(load_once(p))
    print(f"FMU load through fmpy, {a.reps} loads each in alternation [ms: best / median]")
    print(
        f"{'FMU':<52} {'archive':>9} {'library':>9}  {'extract':>13}  {'model descr.':>13}  {'inst.+init':>13}  {'total':>13}"
    )
    for p in paths:
        v = times[p]
        cols = []
        for k in range(3):
            xs = [x[k] * 1e3 for x in v]
            cols.append(f"{min(xs):5.1f} / {statistics.median(xs):5.1f}")
        tot = [sum(x) * 1e3 for x in v]
        cols.append(f"{min(tot):5.1f} / {statistics.median(tot):5.1f}")
        print(f"{str(p):<52} {p.stat().st_size / 1e6:7.2f}MB {library_size(p) / 1e6:7.2f}MB  " + "  ".join(cols))


if __name__ == "__main__":
    main()
