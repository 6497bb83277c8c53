"""The fmpy-side benchmark scripts still run on the packed FMUs and print their tables (their
figures are measurements, not asserted; bench_fmpy.py needs RocketPy and minutes, so it is
not run here)."""

import re
import subprocess
import sys

from conftest import DIST, ROOT


def run(script, *args):
    p = subprocess.run(
        [sys.executable, str(ROOT / "scripts" / script), "--dist", str(DIST), *args],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert p.returncode == 0, p.stderr
    return p.stdout


def test_bench_fmu_load_prints_every_part_for_both_fmus():
    out = run("bench_fmu_load.py", "--reps", "2")
    for fmu in ("LauncherPlant", "AttitudeController"):
        line = next(ln for ln in out.splitlines() if f"{fmu}.fmu" in ln)
        sizes = re.findall(r"(\d+\.\d+)MB", line)
        times = re.findall(r"(\d+\.\d+) / +(\d+\.\d+)", line)
        assert len(sizes) == 2 and len(times) == 4, line
        assert 0 < float(sizes[0]) < float(sizes[1]), "the archive is compressed"
        assert all(0 < float(b) <= float(m) for b, m in times), line


def test_bench_fmu_state_prints_both_fmus():
    out = run("bench_fmu_state.py", "--n", "20", "--reps", "1")
    for fmu in ("LauncherPlant", "AttitudeController"):
        line = next(ln for ln in out.splitlines() if ln.startswith(fmu))
        values = [float(x) for x in line.split()[1:]]
        assert len(values) == 5 and all(v > 0 for v in values), line
