"""Sampling: a run index -> its parameter values. The parameters of run i are drawn from
numpy.random.default_rng([seed, i]) alone, in the order the campaign file lists them, so a
run's row does not depend on which process flies it or when."""

from __future__ import annotations

import math

import numpy as np

from campaign.config import BIAS_NAMES, CONTROLLER, PLANT, Campaign, CampaignError


def draw(rng, dist, a):
    if dist == "normal":
        return float(rng.normal(a["mean"], a["std"]))
    if dist == "uniform":
        return float(rng.uniform(a["low"], a["high"]))
    if dist == "truncnormal":
        for _ in range(10000):  # rejection: exact, deterministic per stream
            x = float(rng.normal(a["mean"], a["std"]))
            if a["low"] <= x <= a["high"]:
                return x
        raise CampaignError(f"truncnormal {a}: bounds too narrow to sample")
    raise AssertionError(dist)


def sample(camp: Campaign, index: int):
    """The run: {'index', 'point', 'inputs' {column: value}, 'values' {fmu: {name: value}},
    'bias' (u_m, u_n)}; a function of (seed, index) only."""
    rng = np.random.default_rng([camp.seed, index])
    point = index // camp.runs_per_point if camp.sweeps else 0
    inputs = {}
    values = dict(camp.fixed)
    for (n, _), x in zip(camp.sweeps, camp.grid[point], strict=True):
        inputs[n] = x
        values[n] = x
    for s in camp.specs:
        x = draw(rng, s.dist, s.args)
        inputs[s.label] = x
        for n in s.names:
            base = values.get(n, camp.models.nominal(n))
            values[n] = x if s.kind == "value" else base * x if s.kind == "scale" else base + x
    bias = (0.0, 0.0)
    if camp.misalignment:
        m = camp.misalignment
        angle = (
            m["angle"] if m["angle"] is not None else float(m["angle_std"] * math.sqrt(-2 * math.log1p(-rng.uniform())))
        )
        direction = float(rng.uniform(0.0, 2 * math.pi))
        bias = (angle * math.cos(direction), angle * math.sin(direction))
        inputs.update(
            {
                "misalignment.angle": angle,
                "misalignment.direction": direction,
                BIAS_NAMES[0]: bias[0],
                BIAS_NAMES[1]: bias[1],
            }
        )
    by_fmu = {PLANT: {}, CONTROLLER: {}}
    for n, x in values.items():
        by_fmu[camp.models.params[n][0]][n] = x
    stages = camp.misalignment["stages"] if camp.misalignment else [1, 2, 3]
    return {"index": index, "point": point, "inputs": inputs, "values": by_fmu, "bias": bias, "bias_stages": stages}
