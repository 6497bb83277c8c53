"""Running a campaign: its runs serially in this process or on dask.distributed (a local
cluster or any scheduler), with a progress bar (tqdm); rows come back in index order. Each
worker process keeps one pair of FMU instances (the fmpy engine) and resets them between runs."""

from __future__ import annotations

import hashlib
import os
import sys
import tempfile
import time
from pathlib import Path

from campaign.engines import fly, job_of

PACKAGES = ("campaign", "cosim")  # what a remote worker needs besides fmpy and numpy


class Progress:
    """A tqdm bar over the runs, with the count of failed runs; `failed` counts even when
    the bar is disabled."""

    def __init__(self, total, enabled=True, stream=None):
        from tqdm import tqdm

        self.failed = 0
        self.bar = tqdm(total=total, disable=not enabled, unit="run", file=stream or sys.stderr, dynamic_ncols=True)

    def update(self, row):
        self.failed += row["status"] != "ok"
        self.bar.set_postfix(failed=self.failed, refresh=False)
        self.bar.update(1)

    def close(self):
        self.bar.close()


def run_serial(camp, indices=None, progress=False, on_row=None):
    indices = list(range(camp.runs)) if indices is None else list(indices)
    bar = Progress(len(indices), progress)
    rows = []
    try:
        for i in indices:
            rows.append(fly(job_of(camp, i)))
            bar.update(rows[-1])
            if on_row:
                on_row(rows[-1])
    finally:
        bar.close()
    return sorted(rows, key=lambda r: r["index"])


def _fly_with_fmus(job, blobs):
    """Worker side for a remote scheduler: the FMU archives arrive as bytes (no shared disk)."""
    d = Path(tempfile.gettempdir()) / "microlauncher-campaign-fmus"
    d.mkdir(exist_ok=True)
    fmus = {}
    for ident, data in blobs.items():
        p = d / f"{ident}-{hashlib.sha256(data).hexdigest()[:16]}.fmu"
        if not p.exists():
            tmp = p.with_suffix(f".{os.getpid()}.part")
            tmp.write_bytes(data)
            tmp.replace(p)
        fmus[ident] = str(p)
    return fly({**job, "fmus": fmus})


def run_dask(camp, client, indices=None, progress=False, retries=2, ship_fmus=False, on_row=None):
    """Submits every run to a dask client; rows come back in index order."""
    from distributed import as_completed

    indices = list(range(camp.runs)) if indices is None else list(indices)
    token = hashlib.sha256(f"{camp.source}:{camp.seed}:{time.time_ns()}".encode()).hexdigest()[:10]
    if ship_fmus:
        blobs = client.scatter({k: Path(v).read_bytes() for k, v in camp.fmus.items()}, broadcast=True)
        blob_arg = {k: blobs[k] for k in camp.fmus}
        futs = [
            client.submit(
                _fly_with_fmus, job_of(camp, i), blob_arg, key=f"run-{token}-{i}", retries=retries, pure=False
            )
            for i in indices
        ]
    else:
        futs = [
            client.submit(fly, job_of(camp, i), key=f"run-{token}-{i}", retries=retries, pure=False) for i in indices
        ]
    bar = Progress(len(futs), progress)
    rows = []
    try:
        for fut in as_completed(futs):
            row = fut.result()
            rows.append(row)
            bar.update(row)
            if on_row:
                on_row(row)
    finally:
        bar.close()
    return sorted(rows, key=lambda r: r["index"])


def local_cluster(workers=2):
    """A local cluster of `workers` single-threaded worker processes (they import campaign
    and cosim from the project's venv). On a machine with as many cores as workers, whatever
    else runs takes CPU from a mission, so the cluster runs lean: no dashboard, and no
    statistical profiler in the workers (a thread that samples every worker's stack every
    10 ms under the GIL)."""
    import dask
    from distributed import Client, LocalCluster

    with dask.config.set({"distributed.worker.profile.enabled": False}):
        cluster = LocalCluster(
            n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None, silence_logs=40
        )
    return cluster, Client(cluster)


def upload_packages(client):
    """Remote workers unpickle campaign.engines.fly by reference: the campaign and cosim
    packages are uploaded to them as a zip (they need fmpy and numpy installed)."""
    import zipfile

    root = Path(__file__).resolve().parents[1]
    z = Path(tempfile.mkdtemp(prefix="campaign-pkg-")) / "microlauncher_campaign.zip"
    with zipfile.ZipFile(z, "w") as f:
        for pkg in PACKAGES:
            for py in (root / pkg).glob("*.py"):
                f.write(py, f"{pkg}/{py.name}")
    client.upload_file(str(z))
