"""The replay experiment behind README's "How the RocketPy goal was reached" (issue 6) is kept
as a patch, benches/replay-experiment.patch, so that its figures can be reproduced: it must
still apply to the tree (when the RHS, the loads or the thrust code change, refresh it from
branch experiment/replay)."""
import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
PATCH = ROOT / "benches" / "replay-experiment.patch"


def test_replay_patch_applies_to_the_tree():
    if shutil.which("git") is None or not (ROOT / ".git").exists():
        pytest.skip("not a git checkout")
    r = subprocess.run(["git", "apply", "--check", str(PATCH)], cwd=ROOT, capture_output=True, text=True)
    assert r.returncode == 0, f"benches/replay-experiment.patch no longer applies:\n{r.stderr}"


def test_replay_patch_touches_only_what_it_says():
    files = [l.split(" b/")[-1] for l in PATCH.read_text().splitlines() if l.startswith("diff --git ")]
    assert sorted(files) == sorted([
        "examples/fly_replay.rs", "src/dynamics/loads.rs", "src/dynamics/rhs.rs", "src/lib.rs",
        "src/replay.rs", "src/vehicle/propulsion.rs"])
