"""The main job's recording (mission-runner writes mission.csv on a writer thread, issue 6):
every row is there, in order, at the --csv-every interval, ending with the last step; the
summary agrees with the last row; and a failing disk is an error naming the file, not a
truncated file and a zero exit status."""

import csv
import itertools
import json
import os
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
RUNNER = ROOT / "target" / "release" / "mission-runner"


def run_main_job(fmu_paths, out, *extra):
    if not RUNNER.exists():
        pytest.fail(f"{RUNNER} is missing: ./run-tests builds it with cargo test --workspace --release")
    return subprocess.run(
        [
            str(RUNNER),
            "--plant",
            str(fmu_paths["LauncherPlant"]),
            "--controller",
            str(fmu_paths["AttitudeController"]),
            "--quiet",
            "--out",
            str(out),
            *extra,
        ],
        capture_output=True,
        text=True,
    )


def test_csv_has_every_row_in_order_and_ends_with_the_last_step(fmu_paths, tmp_path):
    r = run_main_job(fmu_paths, tmp_path, "--stop", "30", "--csv-every", "0.04")
    assert r.returncode == 0, r.stdout + r.stderr
    with open(tmp_path / "mission.csv") as f:
        rows = list(csv.DictReader(f))
    times = [float(row["time_s"]) for row in rows]
    # 0, 0.04, ..., 30 (every second 20 ms step): 751 rows, none lost or repeated by the
    # writer thread.
    assert len(times) == 751, len(times)
    assert times[0] == 0.0 and abs(times[-1] - 30.0) < 1e-9
    assert all(abs((b - a) - 0.04) < 1e-9 for a, b in itertools.pairwise(times))
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["steps"] == 1500 and abs(summary["end_time_s"] - 30.0) < 1e-9
    assert abs(float(rows[-1]["mass_kg"]) - summary["final_mass_kg"]) < 1e-4
    assert int(rows[-1]["stage"]) == summary["final_stage"]
    wall = next(line for line in r.stdout.splitlines() if line.startswith("Wall time"))
    assert "CPU time" in wall, wall


@pytest.mark.skipif(not os.path.exists("/dev/full"), reason="needs /dev/full")
def test_a_failing_csv_write_is_an_error_naming_the_file(fmu_paths, tmp_path):
    (tmp_path / "mission.csv").symlink_to("/dev/full")
    r = run_main_job(fmu_paths, tmp_path, "--stop", "30")
    assert r.returncode != 0, r.stdout
    assert "mission.csv" in r.stderr + r.stdout and "No space left on device" in r.stderr + r.stdout, r.stderr
