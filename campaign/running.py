"""Running a campaign: its runs serially in this process or on dask.distributed (a local
cluster or any scheduler), with a progress bar (tqdm); rows come back in index order. Each
worker process keeps one pair of FMU instances (the fmpy engine) and resets them between runs.
On a remote scheduler the runs use what campaign.shipping sent to the workers."""

from __future__ import annotations

import hashlib
import sys
import time

from campaign import shipping
from campaign.engines import fly, job_of
from campaign.rows import new_row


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


def run_dask(camp, client, indices=None, progress=False, retries=2, shipped=None, on_row=None):
    """Submits every run to a dask client; rows come back in index order. `shipped`: the files
    campaign.shipping.ship sent to the workers of a remote scheduler (the runs then use those,
    not the client's paths); None: the workers read the campaign's paths (a local cluster).

    A worker process that dies while flying a run is replaced by its nanny and the scheduler
    gives the run to another worker; a run whose workers all died (the scheduler's
    `distributed.scheduler.allowed-failures`, 3 by default: 4 attempts) is a row of status
    `exception` (message `KilledWorker: ...`, wall_time NaN) and the campaign goes on. A run
    that raises is retried `retries` times, then the campaign stops with that exception (fly
    never raises for a failing flight: that is a broken worker environment)."""
    from distributed import KilledWorker, as_completed

    indices = list(range(camp.runs)) if indices is None else list(indices)
    token = hashlib.sha256(f"{camp.source}:{camp.seed}:{time.time_ns()}".encode()).hexdigest()[:10]
    jobs = {f"run-{token}-{i}": job_of(camp, i) for i in indices}
    if shipped is not None:
        futs = [
            client.submit(shipping.fly_shipped, job, shipped, key=key, retries=retries, pure=False)
            for key, job in jobs.items()
        ]
    else:
        futs = [client.submit(fly, job, key=key, retries=retries, pure=False) for key, job in jobs.items()]
    bar = Progress(len(futs), progress)
    rows = []
    try:
        for fut in as_completed(futs):
            try:
                row = fut.result()
            except KilledWorker as e:  # the run killed every worker that tried it
                row = new_row(jobs[fut.key]["run"])
                row.update(status="exception", message=f"KilledWorker: {e}")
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
