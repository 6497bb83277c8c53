"""What made a campaign's results, recorded in its summary.json: the commit of the project
(and whether the work tree had changes), the campaign file's SHA-256, the options in force,
the FMUs' GUIDs and a SHA-256 of their parameters' defaults. `stale_reasons` compares a
recorded summary with the current files (tests/python/test_campaign_docs.py keeps
docs/campaign honest with it)."""

from __future__ import annotations

import hashlib
import json
import subprocess
from pathlib import Path

from campaign.config import CONTROLLER, PLANT, ROOT


def sha256_file(path):
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def defaults_sha256(models):
    """SHA-256 of every parameter of both FMUs: model, name, type and start value, in
    name order (a change of a default, or a parameter added or removed, changes it)."""
    rows = sorted((fmu, n, v.type, str(v.start)) for n, (fmu, v) in models.params.items())
    return hashlib.sha256(json.dumps(rows).encode()).hexdigest()


def git_commit(root=ROOT):
    """(HEAD's hash, True when tracked files differ from it); (None, None) outside git."""
    try:
        head = subprocess.run(["git", "rev-parse", "HEAD"], cwd=root, capture_output=True, text=True, check=True)
        dirty = subprocess.run(
            ["git", "status", "--porcelain", "--untracked-files=no"],
            cwd=root,
            capture_output=True,
            text=True,
            check=True,
        )
    except (OSError, subprocess.CalledProcessError):
        return None, None
    return head.stdout.strip(), bool(dirty.stdout.strip())


def record(camp, overrides):
    """The provenance block of a campaign's summary.json."""
    commit, dirty = git_commit()
    src = Path(camp.source).resolve()
    try:
        shown = str(src.relative_to(ROOT))
    except ValueError:
        shown = str(src)
    return {
        "commit": commit,
        "work_tree_changed": dirty,
        "campaign_file": shown,
        "campaign_sha256": sha256_file(src),
        "overrides": dict(overrides),
        "options": {
            "runs": camp.runs,
            "seed": camp.seed,
            "step": camp.step,
            "stop_time": camp.stop_time,
            "max_time": camp.max_time,
            "min_perigee_altitude": camp.min_perigee,
            "engine": camp.engine,
            "outputs": list(camp.outputs),
        },
        "fmu_guids": {k: camp.models.md[k].guid for k in (PLANT, CONTROLLER)},
        "defaults_sha256": defaults_sha256(camp.models),
    }


def stale_reasons(recorded, camp):
    """Why results recorded with `recorded` (a provenance block) are not those of `camp` as the
    files are now: [] when they are current."""
    out = []
    if recorded.get("campaign_sha256") != sha256_file(camp.source):
        out.append(f"the campaign file {camp.source} changed (SHA-256 {recorded.get('campaign_sha256')} recorded)")
    if recorded.get("defaults_sha256") != defaults_sha256(camp.models):
        out.append("the FMUs' parameter defaults changed")
    # the engine gives the same rows either way (tests/python/test_campaign.py): any other
    # override made other runs than the file's
    other = {k: v for k, v in recorded.get("overrides", {}).items() if k != "engine"}
    if other:
        out.append(f"the results were made with overrides of the campaign file: {other}")
    return out
