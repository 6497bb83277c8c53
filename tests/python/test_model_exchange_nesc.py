"""scripts/nesc_check.py --interface model-exchange: NASA's NESC check-cases flown by fmpy's
CVODE (rtol 1e-8) over the LauncherPlant's Model Exchange interface lie inside the same
tolerances as through its Co-Simulation interface (Atmos_01 and Atmos_09 inside the band of
the six NESC simulations, Atmos_17 about its one reference), with per-quantity worst ratios to
the allowed deviation close to the CS plant's. Atmos_01 (a sphere dropped from rest) is flown
in the Cartesian formulation throughout, Atmos_09 and 17 in the paper's. Skipped when
../shared/reference/nesc is absent."""

import json
import os
import pathlib
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
NESC = ROOT / ".." / "shared" / "reference" / "nesc"
CASES = ROOT / "verification" / "nesc"
SCRIPT = ROOT / "scripts" / "nesc_check.py"
FMU = pathlib.Path(os.environ.get("FMU_DIST", ROOT / "dist")) / "LauncherPlant.fmu"

pytestmark = pytest.mark.skipif(not NESC.is_dir(), reason=f"the NESC reference folder {NESC.resolve()} is absent")


def check(case, interface):
    p = subprocess.run(
        [sys.executable, str(SCRIPT), str(CASES / case), "--fmu", str(FMU), "--interface", interface, "--json"],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert p.returncode == 0, p.stdout + p.stderr
    return json.loads(p.stdout)


@pytest.mark.parametrize(("case", "duration_s"), [("atmos_01", 30.0), ("atmos_09", 30.0), ("atmos_17", 200.0)])
def test_the_model_exchange_plant_flies_the_case_as_the_cs_plant(case, duration_s):
    me, cs = check(case, "model-exchange"), check(case, "co-simulation")
    assert me["interface"] == "model-exchange" and cs["interface"] == "co-simulation"
    assert me["inside"] and me["failure"] is None and me["flown_to_s"] == pytest.approx(duration_s)
    ours = {q["key"]: q for q in me["quantities"]}
    theirs = {q["key"]: q for q in cs["quantities"]}
    compared = [k for k, q in theirs.items() if q.get("worst_ratio") is not None]
    assert compared and sorted(compared) == sorted(k for k, q in ours.items() if q.get("worst_ratio") is not None)
    gaps = {k: abs(ours[k]["worst_ratio"] - theirs[k]["worst_ratio"]) for k in compared}
    print(case, {k: f"{ours[k]['worst_ratio']:.4f}/{theirs[k]['worst_ratio']:.4f}" for k in compared})
    # Measured: the largest gap 0.028 (Atmos_17's down velocity, 0.207 against 0.179; its
    # altitude 63.8 m against 54.9 m at 200 s), Atmos_01's altitude 0.015 against 0.004
    # (7.6e-4 m against 1.8e-4 m), every other below 0.002.
    assert max(gaps.values()) < 0.08, gaps
