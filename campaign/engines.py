"""Flying one run (in the worker process): the job of a run, and the engine that flies it.

A job is {'run': campaign.sampling.sample(...), 'fmus' {model identifier: path}, 'step',
'stop_time', 'max_time', 'outputs', 'min_perigee', 'engine'}; fly(job) returns the run's row
(campaign.rows) and never raises for a failing run: the status says it."""

from __future__ import annotations

import time

from campaign import engine_fmpy, engine_rust
from campaign.config import Campaign
from campaign.sampling import sample


def job_of(camp: Campaign, index: int):
    return {
        "run": sample(camp, index),
        "fmus": {k: str(v) for k, v in camp.fmus.items()},
        "step": camp.step,
        "stop_time": camp.stop_time,
        "max_time": camp.max_time,
        "outputs": camp.outputs,
        "min_perigee": camp.min_perigee,
        "engine": camp.engine,
    }


def fly(job):
    """Flies one run with its engine ("fmpy": engine_fmpy, "rust": engine_rust); its row."""
    t_wall = time.perf_counter()
    if job.get("engine", "fmpy") == "rust":
        return engine_rust.fly(job, t_wall)
    return engine_fmpy.fly(job, t_wall)
