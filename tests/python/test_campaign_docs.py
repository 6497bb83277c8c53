"""docs/campaign/ holds the 1000-run reference dispersion (campaign/examples/reference_dispersion.toml)
on the current defaults: its summary.json records what made it (campaign/provenance.py). This
fast check (no re-run) fails when the campaign file or the FMUs' parameter defaults changed
since: regenerate it as campaign/README.md says ("The reference dispersion in docs/campaign")."""

import json
import shutil
from pathlib import Path

import pytest

from campaign import config, provenance, results

ROOT = Path(__file__).resolve().parents[2]
DOCS = ROOT / "docs" / "campaign"


@pytest.fixture(scope="module")
def recorded():
    return json.loads((DOCS / "summary.json").read_text())


@pytest.fixture(scope="module")
def reference(fmu_paths, recorded):
    return config.load(ROOT / recorded["provenance"]["campaign_file"])


def test_docs_campaign_is_current(recorded, reference):
    p = recorded["provenance"]
    assert p["campaign_file"] == "campaign/examples/reference_dispersion.toml"
    reasons = provenance.stale_reasons(p, reference)
    assert not reasons, "docs/campaign is stale (regenerate it, campaign/README.md): " + "; ".join(reasons)
    assert len(p["commit"]) == 40 and p["work_tree_changed"] is False, p
    assert p["options"]["runs"] == reference.runs == recorded["runs"]
    assert p["options"]["seed"] == reference.seed


def test_docs_campaign_summary_is_that_of_its_table(recorded, reference):
    rows = results.read_table(DOCS / "runs_1000.csv")
    assert [r["index"] for r in rows] == list(range(reference.runs))
    again = results.summary(rows)
    for k in ("runs", "ok", "failed", "failures"):
        assert again[k] == recorded[k], k
    for q, d in again["quantities"].items():
        for k, v in d.items():
            assert recorded["quantities"][q][k] == v, (q, k)  # CSV floats are repr: exact
    assert (DOCS / "summary.txt").read_text().startswith(results.format_summary(recorded))
    assert all((DOCS / n).stat().st_size > 10000 for n in ("perigee_apogee.png", "histograms.png"))


def test_stale_reasons_notice_each_change(recorded, reference, tmp_path):
    p = recorded["provenance"]
    changed = tmp_path / "reference_dispersion.toml"
    shutil.copy(ROOT / p["campaign_file"], changed)
    changed.write_text(changed.read_text().replace("seed = 20261213", "seed = 20261214"))
    edited = config.load(changed)
    assert any("campaign file" in r for r in provenance.stale_reasons(p, edited))
    other_defaults = {**p, "defaults_sha256": "0" * 64}
    assert provenance.stale_reasons(other_defaults, reference) == ["the FMUs' parameter defaults changed"]
    assert provenance.stale_reasons({**p, "overrides": {"engine": "rust"}}, reference) == []
    assert "overrides" in provenance.stale_reasons({**p, "overrides": {"runs": 10}}, reference)[0]


def test_defaults_hash_follows_a_start_value(reference):
    h = provenance.defaults_sha256(reference.models)
    fmu, v = reference.models.params["guidance.k3"]
    start = v.start
    try:
        v.start = f"{start}1"
        assert provenance.defaults_sha256(reference.models) != h
    finally:
        v.start = start
    assert provenance.defaults_sha256(reference.models) == h
