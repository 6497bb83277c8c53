#!/usr/bin/env python3
"""Summary and plots of campaign rows already flown: a runs.csv, or the runs.partial.jsonl
that run_campaign.py appends as runs finish (a campaign cut short).

  .venv/bin/python campaign/summarize.py out/campaign/reference_dispersion/runs.partial.jsonl --out docs/campaign
"""

import argparse
import json
import sys
from pathlib import Path

from campaign import plots, results


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("rows", help="runs.csv or runs.partial.jsonl")
    ap.add_argument("--out", required=True, help="directory for summary.txt/json and the plots")
    ap.add_argument("--title", default="")
    a = ap.parse_args(argv)
    p = Path(a.rows)
    if p.suffix == ".jsonl":
        rows = [json.loads(line) for line in p.read_text().splitlines() if line.strip()]
    else:
        rows = results.read_table(p)
    rows.sort(key=lambda r: r["index"])
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    s = results.summary(rows)
    s["indices"] = f"{len(rows)} runs, index {rows[0]['index']}..{rows[-1]['index']}" if rows else "none"
    (out / "summary.json").write_text(json.dumps(s, indent=2) + "\n")
    text = results.format_summary(s)
    (out / "summary.txt").write_text(text + "\n")
    print(text)
    for q in plots.plot(rows, out, title=a.title):
        print(f"plot: {q}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
