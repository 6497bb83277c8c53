"""The load / instantiate / initialise / step / FMU state / error / reset / free / unload
cycle of both FMUs under valgrind memcheck (Debian package `valgrind`; ./run-tests installs
it when missing). The cycles run in tests/python/memcheck_cycles.py through plain ctypes
(PYTHONMALLOC=malloc, so that Python's allocator does not hide or fake errors), and
valgrind writes an XML report (--keep-debuginfo=yes keeps the frames of the libraries
after dlclose). Asserted on the report:
- no invalid read, invalid write, invalid or mismatched free, overlapping copy or jump to
  an invalid address anywhere in the process;
- no error of any other kind (uninitialised values, definite leaks) whose stack has a frame
  in one of our libraries (LauncherPlant.so, AttitudeController.so). The interpreter's own
  noise (uninitialised values inside libpython, its leaks at exit) is not ours and is
  counted, not asserted.
The layer's test model (crates/fmi-testmodel, built here) runs the same cycle beside them,
and its Model Exchange cycle (memcheck_cycles.me_cycle), as does every dist FMU that
declares <ModelExchange>.
MEMCHECK_CYCLES sets the number of cycles: 50 by default (about 80 s of CPU: valgrind
retranslates the libraries after every dlopen, about 1.4 s a cycle), 100 for the full run."""

import os
import shutil
import subprocess
import sys
import time
import xml.etree.ElementTree as ET

import pytest
from fmpy import extract

from conftest import IDS
from slave_helpers import build_testmodel_dir

CYCLES = int(os.environ.get("MEMCHECK_CYCLES", "50"))
ANYWHERE = {
    "InvalidRead",
    "InvalidWrite",
    "InvalidFree",
    "MismatchedFree",
    "Overlap",
    "InvalidJump",
    "InvalidMemPool",
    "FishyValue",
}
OURS = (
    "LauncherPlant.so",
    "AttitudeController.so",
    "fmi_testmodel.so",
    "liblauncher_plant",
    "libattitude_controller",
    "libfmi_testmodel",
    "fmi2_export",
)


def frames_of(err):
    out = []
    for stack in err.findall("stack"):
        for f in stack.findall("frame"):
            out.append(((f.findtext("obj") or "?"), (f.findtext("fn") or "?"), (f.findtext("file") or "")))
    return out


@pytest.mark.skipif(
    shutil.which("valgrind") is None, reason="valgrind not installed (apt-get install -y valgrind; ./run-tests does it)"
)
def test_cycles_under_memcheck(fmu_paths, tmp_path):
    dirs = [extract(str(fmu_paths[i]), unzipdir=str(tmp_path / i)) for i in IDS]
    dirs.append(str(build_testmodel_dir(tmp_path / "fmi_testmodel")))
    report = tmp_path / "memcheck.xml"
    env = dict(os.environ, PYTHONMALLOC="malloc")
    cmd = [
        "valgrind",
        "--tool=memcheck",
        "--leak-check=full",
        "--errors-for-leak-kinds=definite",
        "--show-leak-kinds=definite",
        "--keep-debuginfo=yes",
        "--num-callers=30",
        "--xml=yes",
        f"--xml-file={report}",
        sys.executable,
        os.path.join(os.path.dirname(__file__), "memcheck_cycles.py"),
        *dirs,
        str(CYCLES),
    ]
    t0 = time.monotonic()
    run = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=600)
    elapsed = time.monotonic() - t0
    assert run.returncode == 0, run.stdout[-2000:] + run.stderr[-2000:]
    assert f"{CYCLES} cycles of 3 FMUs" in run.stdout, run.stdout[-500:]
    root = ET.parse(report).getroot()
    errors = root.findall("error")
    kinds = {}
    bad = []
    for e in errors:
        kind = e.findtext("kind")
        kinds[kind] = kinds.get(kind, 0) + 1
        frames = frames_of(e)
        ours = any(any(o in obj or o in fl for o in OURS) for obj, _, fl in frames)
        if kind in ANYWHERE or ours:
            bad.append((kind, e.findtext("what") or e.findtext("xwhat/text"), frames[:8]))
    summary = run.stdout.strip().splitlines()[-1]
    print(f"\nmemcheck: {summary} in {elapsed:.0f} s; report error kinds {kinds}; ours: {len(bad)}")
    assert not bad, bad[:3]
