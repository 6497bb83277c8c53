#!/usr/bin/env python3
"""Runs a Monte Carlo / sweep campaign of the reference mission (see campaign/README.md).

.venv/bin/python campaign/run_campaign.py campaign/examples/reference_dispersion.toml
... --workers 2                      a local dask cluster of 2 worker processes (default)
... --scheduler tcp://host:8786      any running dask scheduler (code, FMUs and runner are sent as data)
... --serial                         in this process, no dask
... --runs 20 --out out/campaign/x   override the run count; where the table, summary and plots go
... --engine rust                    fly the runs with target/release/mission-runner (~10x faster)
"""

import argparse
import json
import math
import statistics
import sys
import time
from pathlib import Path

from campaign import config, engine_rust, plots, provenance, results, running, shipping


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("campaign", help="campaign file (TOML)")
    g = ap.add_mutually_exclusive_group()
    g.add_argument("--serial", action="store_true", help="run in this process without dask")
    g.add_argument("--scheduler", help="address of a running dask scheduler (default: a local cluster)")
    ap.add_argument("--workers", type=int, default=2, help="worker processes of the local cluster (default 2)")
    ap.add_argument("--runs", type=int, help="override [campaign] runs")
    ap.add_argument("--seed", type=int, help="override [campaign] seed")
    ap.add_argument("--stop-time", type=float, help="override [campaign] stop_time (s)")
    ap.add_argument(
        "--engine",
        help="override [campaign] engine: fmpy (default) or rust "
        "(target/release/mission-runner; build it with cargo build --release -p mission-runner)",
    )
    ap.add_argument("--out", help="output directory (default out/campaign/<name>)")
    ap.add_argument("--format", choices=["csv", "parquet"], default="csv", help="table format (parquet needs pyarrow)")
    ap.add_argument("--retries", type=int, default=2, help="dask retries of a run whose task raised")
    ap.add_argument("--no-plots", action="store_true")
    ap.add_argument("--no-progress", action="store_true")
    a = ap.parse_args(argv)

    over = {
        k: v
        for k, v in (("runs", a.runs), ("seed", a.seed), ("stop_time", a.stop_time), ("engine", a.engine))
        if v is not None
    }
    try:
        camp = config.load(a.campaign, overrides={"campaign": over} if over else None)
    except config.CampaignError as e:
        print(f"run_campaign: {e}", file=sys.stderr)
        return 2
    out = Path(a.out) if a.out else config.ROOT / "out" / "campaign" / camp.name
    out.mkdir(parents=True, exist_ok=True)
    mode = (
        "serial" if a.serial else (f"scheduler {a.scheduler}" if a.scheduler else f"local cluster, {a.workers} workers")
    )
    if camp.engine == "rust" and not engine_rust.runner_path().is_file():
        print(
            f"run_campaign: the rust engine needs {engine_rust.runner_path()}: build it with "
            "cargo build --release -p mission-runner",
            file=sys.stderr,
        )
        return 2
    print(f"campaign {camp.name}: {camp.runs} runs, seed {camp.seed}, {mode}, engine {camp.engine}", file=sys.stderr)

    made_by = provenance.record(camp, over)  # before flying: the code and files the runs use
    t0 = time.perf_counter()
    progress = not a.no_progress
    # every finished row goes to runs.partial.jsonl at once (a long campaign cut short keeps them)
    partial = open(out / "runs.partial.jsonl", "w")

    def on_row(r):
        partial.write(json.dumps(r) + "\n")
        partial.flush()

    if a.serial:
        rows = running.run_serial(camp, progress=progress, on_row=on_row)
        workers = 1
    else:
        from distributed import Client

        cluster, shipped = None, None
        if a.scheduler:
            try:
                client = Client(a.scheduler)
            except (OSError, TimeoutError) as e:
                partial.close()
                print(f"run_campaign: --scheduler {a.scheduler}: cannot connect ({e})", file=sys.stderr)
                return 2
            try:  # the code, the FMUs and the runner go to the workers as data; every worker checked
                shipped = shipping.ship(client, camp)
            except (shipping.ClusterError, OSError, TimeoutError) as e:
                client.close()
                partial.close()
                print(f"run_campaign: {e}", file=sys.stderr)
                return 2
        else:
            cluster, client = running.local_cluster(a.workers)
        try:
            workers = len(client.scheduler_info()["workers"])
            rows = running.run_dask(camp, client, progress=progress, retries=a.retries, shipped=shipped, on_row=on_row)
        finally:
            client.close()
            if cluster is not None:
                cluster.close()
    wall = time.perf_counter() - t0
    partial.close()

    table = results.write_table(camp, rows, out / f"runs.{a.format}")
    s = results.summary(rows)
    timed = [r["wall_time"] for r in rows if not math.isnan(r["wall_time"])]  # a run whose workers died: NaN
    s.update(
        campaign=camp.name,
        source=camp.source,
        seed=camp.seed,
        mode=mode,
        workers=workers,
        engine=camp.engine,
        wall_time_s=wall,
        missions_per_s=len(rows) / wall,
        mean_run_time_s=statistics.fmean(timed) if timed else math.nan,
        provenance=made_by,
    )
    (out / "summary.json").write_text(json.dumps(s, indent=2) + "\n")
    text = results.format_summary(s)
    text += f"\nwall time {wall:.1f} s, {s['missions_per_s']:.3f} missions/s ({mode}, engine {camp.engine}), mean run {s['mean_run_time_s']:.2f} s"
    (out / "summary.txt").write_text(text + "\n")
    print(text)
    print(f"table: {table}", file=sys.stderr)
    if not a.no_plots:
        try:
            for p in plots.plot(rows, out, title=camp.name):
                print(f"plot: {p}", file=sys.stderr)
        except ImportError as e:
            print(f"run_campaign: no plots ({e})", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
