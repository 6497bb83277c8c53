"""Monte Carlo dispersion and parameter-sweep campaigns of the reference mission.

Every run flies the two FMUs (LauncherPlant, AttitudeController) with fmpy exactly as
tests/python/test_mission_fmpy.py does (one FMU2Slave per FMU, variables connected by name,
fixed-step Gauss-Seidel coupling: the controller's command of a point drives the plant from
it) until the controller's end of mission (guidance.phase == 8) or
the campaign's stop_time. Runs go serially in this process or on dask.distributed (a local
cluster or any scheduler); each worker process keeps one pair of FMU instances and resets
them between runs.

Reproducibility: the parameters of run i are drawn from numpy.random.default_rng([seed, i])
alone, in the order the campaign file lists them, so a run's row does not depend on which
process flies it or when.

The campaign file (TOML) is described in campaign/README.md."""

from __future__ import annotations

import ctypes
import difflib
import hashlib
import itertools
import math
import os
import re
import shutil
import sys
import tempfile
import time
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
PLANT, CONTROLLER = "LauncherPlant", "AttitudeController"
STATUS_LABELS = ["ok", "warning", "discard", "error", "fatal", "pending"]
# Master-side pseudo-parameters: constant biases the campaign master adds to the nozzle
# commands it passes from the controller to the plant (a thrust misalignment).
BIAS_NAMES = ("master.bias.u_m", "master.bias.u_n")

TOP_KEYS = {"campaign", "fmus", "fixed", "parameter", "sweep", "misalignment", "test"}
CAMPAIGN_KEYS = {"name", "runs", "seed", "step", "stop_time", "max_time", "outputs", "description",
                 "min_perigee_altitude", "engine"}
# How a run is flown: "fmpy" (fly(): the Python loop over fmpy) or "rust" (fly_rust(): the
# mission-runner binary, target/release/mission-runner, about 10x faster, same rows).
ENGINES = ("fmpy", "rust")
RUNNER = Path("target") / "release" / "mission-runner"   # relative to the project root
DISTS = {
    "normal": ({"std"}, {"mean"}),
    "uniform": ({"low", "high"}, set()),
    "truncnormal": ({"std", "low", "high"}, {"mean"}),
}
KINDS = {"value", "scale", "offset"}


class CampaignError(ValueError):
    """The campaign file is invalid; the message lists every problem found."""


# --------------------------------------------------------------------------------------
# Model descriptions and parameter patterns


class Models:
    """The parameters and outputs of both FMUs, by name."""

    def __init__(self, plant_path, controller_path):
        from fmpy import read_model_description

        self.paths = {PLANT: str(plant_path), CONTROLLER: str(controller_path)}
        self.md = {k: read_model_description(p) for k, p in self.paths.items()}
        self.vars = {k: {v.name: v for v in md.modelVariables} for k, md in self.md.items()}
        # parameter name -> (fmu, variable)
        self.params = {}
        for k in (PLANT, CONTROLLER):
            for n, v in self.vars[k].items():
                if v.causality == "parameter":
                    self.params[n] = (k, v)
        self.outputs = {}
        for k in (PLANT, CONTROLLER):
            for n, v in self.vars[k].items():
                if v.causality == "output":
                    self.outputs.setdefault(n, (k, v))

    def nominal(self, name):
        _, v = self.params[name]
        return convert(v.type, v.start if v.start is not None else 0)

    def match(self, pattern):
        """Parameter names matching a pattern, in table order. Subscripts: [*] any index,
        [a..b] an inclusive range, [n] one index; everything else is literal."""
        rx = pattern_regex(pattern)
        if rx is None:
            return [pattern] if pattern in self.params else []
        out = []
        for n in self.params:
            m = rx[0].fullmatch(n)
            if m and all(lo <= int(g) <= hi for g, (lo, hi) in zip(m.groups(), rx[1])):
                out.append(n)
        return sorted(out, key=natural_key)


def natural_key(s):
    return [int(t) if t.isdigit() else t for t in re.split(r"(\d+)", s)]


def pattern_regex(pattern):
    parts = re.split(r"\[([^\]]*)\]", pattern)
    if len(parts) == 1:
        return None
    rx, ranges, wild = "", [], False
    for i, p in enumerate(parts):
        if i % 2 == 0:
            rx += re.escape(p)
            continue
        p = p.strip()
        if p == "*":
            rx += r"\[(\d+)\]"
            ranges.append((-math.inf, math.inf))
            wild = True
        elif re.fullmatch(r"\d+\s*\.\.\s*\d+", p):
            lo, hi = (int(x) for x in p.split(".."))
            rx += r"\[(\d+)\]"
            ranges.append((lo, hi))
            wild = True
        elif re.fullmatch(r"\d+", p):
            rx += re.escape(f"[{p}]")
        else:
            raise CampaignError(f"pattern {pattern!r}: subscript [{p}] is not *, a..b or an index")
    return (re.compile(rx), ranges) if wild else None


def convert(ty, x):
    if ty == "Real":
        return float(x)
    if ty in ("Integer", "Enumeration"):
        return int(x)
    if ty == "Boolean":
        return x if isinstance(x, bool) else str(x).lower() in ("true", "1")
    return str(x)


# --------------------------------------------------------------------------------------
# The campaign file


@dataclass
class Spec:
    """One [[parameter]] entry: a distribution applied to one parameter or a group."""

    label: str
    kind: str          # value | scale | offset
    names: list        # the parameters it touches
    dist: str
    args: dict         # mean/std/low/high


@dataclass
class Campaign:
    name: str
    runs: int                 # total runs (grid points x runs per point with a sweep)
    seed: int
    step: float
    stop_time: float | None
    max_time: float
    min_perigee: float | None
    outputs: list
    fmus: dict
    fixed: dict
    specs: list
    sweeps: list              # [(name, [values])]
    misalignment: dict | None
    test: dict
    engine: str = "fmpy"
    runs_per_point: int = 1
    source: str = ""
    models: Models = field(default=None, repr=False)

    @property
    def grid(self):
        return list(itertools.product(*[vals for _, vals in self.sweeps])) if self.sweeps else [()]

    def input_columns(self):
        cols = [n for n, _ in self.sweeps] + [s.label for s in self.specs]
        if self.misalignment:
            cols += ["misalignment.angle", "misalignment.direction", *BIAS_NAMES]
        return cols


def load(path, root=None, overrides=None):
    """Reads and validates a campaign file; `overrides` ({"campaign": {...}}) patch it."""
    path = Path(path)
    try:
        data = tomllib.loads(path.read_text())
    except FileNotFoundError:
        raise CampaignError(f"{path}: no such campaign file") from None
    except tomllib.TOMLDecodeError as e:
        raise CampaignError(f"{path}: not valid TOML: {e}") from None
    for sec, vals in (overrides or {}).items():
        data.setdefault(sec, {}).update(vals)
    return from_dict(data, root=root or ROOT, source=str(path), base=path.parent)


def from_dict(data, root=ROOT, source="<dict>", base=None):
    errors = []
    err = errors.append
    for k in data:
        if k not in TOP_KEYS:
            err(f"unknown section [{k}] (known: {', '.join(sorted(TOP_KEYS))})")
    c = data.get("campaign")
    if not isinstance(c, dict):
        raise CampaignError(f"{source}: missing section [campaign] (with runs and seed)")
    for k in c:
        if k not in CAMPAIGN_KEYS:
            err(f"[campaign]: unknown field {k!r} (known: {', '.join(sorted(CAMPAIGN_KEYS))})")

    def need_int(d, key, where, minimum=None, required=True):
        if key not in d:
            if required:
                err(f"{where}: missing field {key!r}")
            return None
        x = d[key]
        if isinstance(x, bool) or not isinstance(x, int):
            err(f"{where}: {key} must be an integer, not {x!r}")
            return None
        if minimum is not None and x < minimum:
            err(f"{where}: {key} must be at least {minimum}, not {x}")
            return None
        return x

    def need_num(d, key, where, required=True, positive=False):
        if key not in d:
            if required:
                err(f"{where}: missing field {key!r}")
            return None
        x = d[key]
        if isinstance(x, bool) or not isinstance(x, (int, float)) or not math.isfinite(x):
            err(f"{where}: {key} must be a finite number, not {x!r}")
            return None
        if positive and x <= 0:
            err(f"{where}: {key} must be positive, not {x}")
            return None
        return float(x)

    sweeps_raw = data.get("sweep", [])
    runs = need_int(c, "runs", "[campaign]", minimum=1, required=not sweeps_raw)
    seed = need_int(c, "seed", "[campaign]", minimum=0)
    step = need_num(c, "step", "[campaign]", required=False, positive=True) or 0.02
    stop_time = need_num(c, "stop_time", "[campaign]", required=False, positive=True)
    max_time = need_num(c, "max_time", "[campaign]", required=False, positive=True) or 900.0
    outputs = c.get("outputs", [])
    min_perigee = need_num(c, "min_perigee_altitude", "[campaign]", required=False)
    engine = c.get("engine", "fmpy")
    if engine not in ENGINES:
        err(f"[campaign]: engine must be one of {', '.join(ENGINES)}, not {engine!r}")
        engine = "fmpy"

    # The FMUs: relative paths are relative to the project root.
    f = data.get("fmus", {})
    fmus = {}
    for key, ident in (("plant", PLANT), ("controller", CONTROLLER)):
        p = Path(f.get(key, f"dist/{ident}.fmu"))
        if not p.is_absolute():
            p = Path(root) / p
        fmus[ident] = p
    missing = [str(p) for p in fmus.values() if not p.is_file()]
    if missing:
        raise CampaignError(f"{source}: FMUs not found (run ./build-fmu): {missing}")
    models = Models(fmus[PLANT], fmus[CONTROLLER])

    def check_name(name, where):
        if name in models.params:
            return True
        if name in models.outputs or any(name in v for v in models.vars.values()):
            err(f"{where}: {name!r} is not a parameter of either FMU (it is an input or output)")
        else:
            close = difflib.get_close_matches(name, models.params, n=3)
            hint = f" (did you mean {', '.join(close)}?)" if close else ""
            err(f"{where}: unknown parameter {name!r}{hint}")
        return False

    if not isinstance(outputs, list) or not all(isinstance(o, str) for o in outputs):
        err("[campaign]: outputs must be a list of output names")
        outputs = []
    for o in outputs:
        if o not in models.outputs:
            close = difflib.get_close_matches(o, models.outputs, n=3)
            err(f"[campaign] outputs: unknown output {o!r}" + (f" (did you mean {', '.join(close)}?)" if close else ""))

    fixed = {}
    for n, x in data.get("fixed", {}).items():
        if check_name(n, "[fixed]"):
            try:
                fixed[n] = convert(models.params[n][1].type, x)
            except (TypeError, ValueError):
                err(f"[fixed]: {n} = {x!r} is not a {models.params[n][1].type}")

    specs = []
    for i, p in enumerate(data.get("parameter", []), 1):
        where = f"[[parameter]] #{i}"
        if not isinstance(p, dict):
            err(f"{where}: must be a table")
            continue
        known = {"name", "pattern", "kind", "distribution", "mean", "std", "low", "high", "label"}
        for k in p:
            if k not in known:
                err(f"{where}: unknown field {k!r} (known: {', '.join(sorted(known))})")
        kind = p.get("kind", "value")
        if kind not in KINDS:
            err(f"{where}: kind must be one of {', '.join(sorted(KINDS))}, not {kind!r}")
            continue
        target = p.get("name", p.get("pattern"))
        if target is None:
            err(f"{where}: missing field 'name' (or 'pattern' for a group)")
            continue
        targets = target if isinstance(target, list) else [target]
        target = " + ".join(map(str, targets))
        where = f"{where} ({target})"
        names, bad_target = [], False
        for tg in targets:
            try:
                got = models.match(str(tg))
            except CampaignError as e:
                err(f"{where}: {e}")
                bad_target = True
                continue
            if not got:
                if pattern_regex(str(tg)) is None:
                    check_name(str(tg), where)
                else:
                    err(f"{where}: pattern {tg!r} matches no parameter")
                bad_target = True
            names += [n for n in got if n not in names]
        if bad_target:
            continue
        if kind == "value" and len(names) > 1:
            err(f"{where}: kind 'value' needs one parameter, the pattern matches {len(names)} (use scale or offset)")
            continue
        bad = [n for n in names if models.params[n][1].type != "Real"]
        if bad:
            err(f"{where}: distributions apply to Real parameters only, not {bad[:3]}")
            continue
        dist = p.get("distribution")
        if dist is None:
            err(f"{where}: missing field 'distribution' ({', '.join(DISTS)})")
            continue
        if dist not in DISTS:
            err(f"{where}: unknown distribution {dist!r} (known: {', '.join(DISTS)})")
            continue
        req, opt = DISTS[dist]
        args = {}
        for k in sorted(req | opt):
            v = need_num(p, k, where, required=k in req)
            if v is not None:
                args[k] = v
        extra = {"mean", "std", "low", "high"} & set(p) - req - opt
        if extra:
            err(f"{where}: distribution {dist} takes {', '.join(sorted(req | opt))}, not {', '.join(sorted(extra))}")
        if "mean" not in args and dist != "uniform":
            args["mean"] = {"scale": 1.0, "offset": 0.0}.get(kind) if kind != "value" else models.nominal(names[0])
        if "std" in args and args["std"] <= 0:
            err(f"{where}: std must be positive, not {args['std']}")
        if "low" in args and "high" in args and not args["low"] < args["high"]:
            err(f"{where}: low ({args['low']}) must be below high ({args['high']})")
        if dist == "truncnormal" and {"low", "high", "mean"} <= set(args) and not args["low"] <= args["mean"] <= args["high"]:
            err(f"{where}: the mean {args['mean']} is outside [low, high]")
        label = p.get("label") or (names[0] if kind == "value" else f"{kind}:{target}")
        specs.append(Spec(label, kind, names, dist, args))

    sweeps = []
    for i, s in enumerate(sweeps_raw, 1):
        where = f"[[sweep]] #{i}"
        n = s.get("name")
        if n is None:
            err(f"{where}: missing field 'name'")
            continue
        if not check_name(n, f"{where} ({n})"):
            continue
        ty = models.params[n][1].type
        if "values" in s:
            vals = s["values"]
            if not isinstance(vals, list) or not vals:
                err(f"{where} ({n}): values must be a non-empty list")
                continue
        elif {"start", "stop", "num"} <= set(s):
            num = need_int(s, "num", where, minimum=1)
            a, b = need_num(s, "start", where), need_num(s, "stop", where)
            if None in (num, a, b):
                continue
            vals = list(np.linspace(a, b, num))
        else:
            err(f"{where} ({n}): give values = [...] or start, stop, num")
            continue
        try:
            sweeps.append((n, [convert(ty, v) for v in vals]))
        except (TypeError, ValueError):
            err(f"{where} ({n}): values must be {ty}")

    mis = data.get("misalignment")
    if mis is not None:
        where = "[misalignment]"
        for k in mis:
            if k not in {"angle", "angle_std", "unit", "stages"}:
                err(f"{where}: unknown field {k!r} (known: angle, angle_std, unit, stages)")
        stages = mis.get("stages", [1, 2, 3])
        if not isinstance(stages, list) or not all(isinstance(x, int) and 1 <= x <= 3 for x in stages):
            err(f"{where}: stages must be a list of stage numbers 1..3")
            stages = [1, 2, 3]
        unit = mis.get("unit", "deg")
        if unit not in ("deg", "rad"):
            err(f"{where}: unit must be deg or rad")
        a = need_num(mis, "angle", where, required=False)
        sd = need_num(mis, "angle_std", where, required=False, positive=True)
        if a is None and sd is None:
            err(f"{where}: give angle (a fixed magnitude) or angle_std (a Rayleigh magnitude)")
        k = math.pi / 180 if unit == "deg" else 1.0
        mis = {"angle": a * k if a is not None else None, "angle_std": sd * k if sd is not None else None,
               "stages": stages}

    test = data.get("test", {})
    for k in test:
        if k not in {"crash_run", "crash_marker"}:
            err(f"[test]: unknown field {k!r}")

    if errors:
        raise CampaignError(f"{source}: invalid campaign:\n  - " + "\n  - ".join(errors))

    grid = len(list(itertools.product(*[v for _, v in sweeps]))) if sweeps else 1
    per_point = runs if (sweeps and runs) else 1
    total = grid * per_point if sweeps else runs
    return Campaign(name=c.get("name", Path(source).stem), runs=total, seed=seed, step=step,
                    stop_time=stop_time, max_time=max_time, min_perigee=min_perigee, outputs=outputs, fmus=fmus, fixed=fixed,
                    specs=specs, sweeps=sweeps, misalignment=mis, test=test, engine=engine, runs_per_point=per_point,
                    source=source, models=models)


# --------------------------------------------------------------------------------------
# Sampling: run index -> parameter values


def draw(rng, dist, a):
    if dist == "normal":
        return float(rng.normal(a["mean"], a["std"]))
    if dist == "uniform":
        return float(rng.uniform(a["low"], a["high"]))
    if dist == "truncnormal":
        for _ in range(10000):   # rejection: exact, deterministic per stream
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
    for (n, _), x in zip(camp.sweeps, camp.grid[point]):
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
        angle = m["angle"] if m["angle"] is not None else float(m["angle_std"] * math.sqrt(-2 * math.log1p(-rng.uniform())))
        direction = float(rng.uniform(0.0, 2 * math.pi))
        bias = (angle * math.cos(direction), angle * math.sin(direction))
        inputs.update({"misalignment.angle": angle, "misalignment.direction": direction,
                       BIAS_NAMES[0]: bias[0], BIAS_NAMES[1]: bias[1]})
    by_fmu = {PLANT: {}, CONTROLLER: {}}
    for n, x in values.items():
        by_fmu[camp.models.params[n][0]][n] = x
    stages = camp.misalignment["stages"] if camp.misalignment else [1, 2, 3]
    return {"index": index, "point": point, "inputs": inputs, "values": by_fmu, "bias": bias,
            "bias_stages": stages}


# --------------------------------------------------------------------------------------
# Flying one mission (runs in the worker process)


class Instance:
    """One FMU2Slave with a log recorder, reset between runs."""

    def __init__(self, path, name):
        from fmpy import extract, read_model_description
        from fmpy.fmi2 import (FMU2Slave, fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                               fmi2CallbackFunctions, fmi2CallbackLoggerTYPE)
        from fmpy.fmi1 import calloc, free

        self.md = read_model_description(str(path))
        self.dir = extract(str(path), unzipdir=tempfile.mkdtemp(prefix=f"camp-{name}-"))
        self.slave = FMU2Slave(guid=self.md.guid, unzipDirectory=self.dir,
                               modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=name)
        # The logger as a six-argument function (env, name, status, category, format, text):
        # this project's FMUs always log as logger(..., "%s", text), and on x86-64 and AArch64
        # Linux the one variadic pointer arrives where a sixth fixed argument is read. Not
        # fmpy.logging.addLoggerProxy: its native proxy keeps ONE Python logger per process in
        # a global, so an Instance's logger would stay installed for every FMU the process
        # loads afterwards (fmpy's own defaults included) and dangle once the Instance is
        # freed: a later simulate_fmu in the same process then crashed in fmpy's logMessage.
        self._logger6 = _LOGGER6_TYPE(self._log6)
        cb = fmi2CallbackFunctions()
        cb.logger = ctypes.cast(self._logger6, fmi2CallbackLoggerTYPE)
        cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        self.callbacks = cb
        self.slave.instantiate(callbacks=cb, loggingOn=False)
        self.fresh = True
        self.vars = {v.name: v for v in self.md.modelVariables}

    @staticmethod
    def _log6(env, name, status, category, fmt, text):
        # Every instance's messages arrive here, named by instance (one recorder per worker
        # process, cleared at the start of each run).
        message = text if fmt == b"%s" else fmt
        _LOG.append(((name or b"").decode("utf-8", "replace"), status,
                     (message or b"").decode("utf-8", "replace")))

    def prepare(self, values):
        s = self.slave
        if not self.fresh:
            s.reset()
        self.fresh = False
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        for n, x in values.items():
            v = self.vars[n]
            getattr(s, {"Real": "setReal", "Integer": "setInteger", "Boolean": "setBoolean",
                        "String": "setString"}[v.type])([v.valueReference], [x])
        s.exitInitializationMode()

    def close(self):
        try:
            self.slave.terminate()
        except Exception:
            pass
        try:
            self.slave.freeInstance()
        except Exception:
            pass
        shutil.rmtree(self.dir, ignore_errors=True)


_LOG = []     # per process: (instance name, status, message) of the run being flown
# fmi2CallbackLogger read as six fixed arguments (see Instance.__init__).
_LOGGER6_TYPE = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p,
                                 ctypes.c_char_p, ctypes.c_char_p)
_CACHE = {}   # per process: (plant path, controller path) -> (plant Instance, controller Instance)


def _instances(fmus):
    key = (str(fmus[PLANT]), str(fmus[CONTROLLER]))
    if key not in _CACHE:
        _CACHE[key] = (Instance(fmus[PLANT], "plant"), Instance(fmus[CONTROLLER], "controller"))
    return _CACHE[key]


def _drop(fmus):
    pair = _CACHE.pop((str(fmus[PLANT]), str(fmus[CONTROLLER])), None)
    for inst in pair or ():
        inst.close()


def _by_type(vars_, names):
    out = {}
    for n in names:
        v = vars_[n]
        out.setdefault(v.type, ([], []))
        out[v.type][0].append(n)
        out[v.type][1].append(v.valueReference)
    return out


# The incidence maxima are taken over the powered flight where the aerodynamic angles mean
# something: thrust on and dynamic pressure at least this (the plant's default
# failure.tumbling_min_dynamic_pressure); near lift-off, at 1 m/s, they do not.
QMIN_INCIDENCE = 1000.0

RESULT_COLUMNS = ["status", "message", "end", "t_end", "t_cutoff", "phase", "orbit.perigee_altitude",
                  "orbit.apogee_altitude", "orbit.inclination", "orbit.eccentricity",
                  "orbit.semi_major_axis", "propellant_remaining", "mass", "max_dynamic_pressure",
                  "max_abs_alpha", "max_abs_beta", "wall_time"]
ORBIT = ["orbit.perigee_altitude", "orbit.apogee_altitude", "orbit.inclination", "orbit.eccentricity",
         "orbit.semi_major_axis", "propellant_remaining", "mass"]


def _new_row(run):
    """A run's row before it is flown: its inputs, every result NaN, status ok (both engines)."""
    row = {"index": run["index"], "point": run["point"], **run["inputs"]}
    row.update({k: math.nan for k in RESULT_COLUMNS})
    row.update(status="ok", message="", end="", phase=0)
    return row


def _check_min_perigee(row, job):
    """An end of mission below the campaign's min_perigee_altitude is a low_perigee row."""
    mp = job.get("min_perigee")
    if mp is not None and row["end"] == "end_of_mission" and not row["orbit.perigee_altitude"] >= mp:
        row.update(status="low_perigee", message=f"end of mission with the perigee at "
                   f"{row['orbit.perigee_altitude'] / 1e3:.1f} km, below {mp / 1e3:g} km")


def fly(job):
    """Flies one run; returns its row. `job` = {'run': sample(...), 'fmus', 'step', 'stop_time',
    'max_time', 'outputs', 'test'}. Never raises for a failing run: the status says it."""
    t_wall = time.perf_counter()
    run, fmus = job["run"], job["fmus"]
    test = job.get("test") or {}
    if test.get("crash_run") == run["index"]:
        marker = Path(test["crash_marker"])
        if not marker.exists():
            marker.write_text(f"crashed worker pid {os.getpid()} on run {run['index']}\n")
            os._exit(13)   # the worker process dies: dask must retry the run elsewhere
    if job.get("engine", "fmpy") == "rust":
        return fly_rust(job, t_wall)
    row = _new_row(run)
    plant = ctrl = None
    t = 0.0
    _LOG.clear()
    try:
        plant, ctrl = _instances(fmus)
        pv, cv = plant.vars, ctrl.vars
        p2c = [n for n, v in cv.items() if v.causality == "input"]
        c2p = [n for n, v in pv.items() if v.causality == "input"]
        # plant Reals read every step: the controller's inputs + the maxima's signals
        p_real = [n for n in p2c if pv[n].type == "Real"]
        watch = ["dynamic_pressure", "aero.alpha", "aero.beta", "thrust"]
        p_read = p_real + [n for n in watch if n not in p_real]
        i_q, i_a, i_b, i_T = (p_read.index(n) for n in watch)
        p_read_vr = [pv[n].valueReference for n in p_read]
        c_real_in_vr = [cv[n].valueReference for n in p_real]
        p_other = {ty: g for ty, g in _by_type(pv, [n for n in p2c if pv[n].type != "Real"]).items()}
        c_other_in = {ty: [cv[n].valueReference for n in g[0]] for ty, g in p_other.items()}
        c_out = _by_type(cv, c2p)
        p_in = {ty: [pv[n].valueReference for n in g[0]] for ty, g in c_out.items()}
        bias = run["bias"]
        phase_vr = [cv["guidance.phase"].valueReference]
        extra = list(job.get("outputs", []))

        plant.prepare(run["values"][PLANT])
        ctrl.prepare(run["values"][CONTROLLER])
        P, C = plant.slave, ctrl.slave
        get = {"Integer": "getInteger", "Boolean": "getBoolean", "Real": "getReal"}
        # The coupling through preallocated ctypes buffers: the plant's outputs land in one
        # buffer that is passed on to the controller as is (and likewise back), which
        # saves most of the Python work per step. fmpy's wrappers still check every status
        # (and raise FMICallException above Warning).
        U, I = ctypes.c_uint, ctypes.c_int
        D = ctypes.c_double

        def vrs(xs):
            return (U * len(xs))(*xs)

        n_pr, n_cr = len(p_read), len(p_real)
        p_read_a, c_real_in_a, ybuf = vrs(p_read_vr), vrs(c_real_in_vr), (D * n_pr)()
        links_int = []   # (getter, src comp, src vrs, setter, dst comp, dst vrs, buffer, n)
        for ty, (_, vr_src) in p_other.items():
            fget = getattr(P, "fmi2Get" + ty)
            fset = getattr(C, "fmi2Set" + ty)
            links_int.append((fget, P.component, vrs(vr_src), fset, C.component, vrs(c_other_in[ty]),
                              (I * len(vr_src))(), len(vr_src)))
        c_real_names, c_real_vr = c_out["Real"]
        i_um, i_un = c_real_names.index("command.u_m"), c_real_names.index("command.u_n")
        n_u = len(c_real_vr)
        c_real_a, p_real_in_a, ubuf = vrs(c_real_vr), vrs(p_in["Real"]), (D * n_u)()
        for ty, (_, vr_src) in c_out.items():
            if ty != "Real":
                links_int.append((getattr(C, "fmi2Get" + ty), C.component, vrs(vr_src),
                                  getattr(P, "fmi2Set" + ty), P.component, vrs(p_in[ty]),
                                  (I * len(vr_src))(), len(vr_src)))
        phase_a, phase_buf = vrs(phase_vr), (I * 1)()
        pget, cset, cget, pset = P.fmi2GetReal, C.fmi2SetReal, C.fmi2GetReal, P.fmi2SetReal
        cgeti, pstep, cstep, pc, cc = C.fmi2GetInteger, P.fmi2DoStep, C.fmi2DoStep, P.component, C.component
        b_m, b_n = bias
        bias_stages = set(run.get("bias_stages", (1, 2, 3)))
        stage_buf = None   # the plant's stage output, read for the controller anyway
        for fget, sc, sv, fset, dc, dv, buf, n in links_int:
            if sc == P.component and "stage" in p_other.get("Integer", ((), ()))[0]:
                stage_buf = buf
                i_stage = p_other["Integer"][0].index("stage")
                break
        step, stop = job["step"], job["stop_time"]
        tmax = stop if stop is not None else job["max_time"]
        qmax = amax = bmax = 0.0
        k = 0
        while True:
            pget(pc, p_read_a, n_pr, ybuf)
            cset(cc, c_real_in_a, n_cr, ybuf)
            for fget, sc, sv, fset, dc, dv, buf, n in links_int:
                fget(sc, sv, n, buf)
                fset(dc, dv, n, buf)
            q = ybuf[i_q]
            if q > qmax:
                qmax = q
            if ybuf[i_T] > 0.0 and q >= QMIN_INCIDENCE:
                a, b = abs(ybuf[i_a]), abs(ybuf[i_b])
                if a > amax:
                    amax = a
                if b > bmax:
                    bmax = b
            cget(cc, c_real_a, n_u, ubuf)
            if stage_buf is None or stage_buf[i_stage] in bias_stages:
                ubuf[i_um] += b_m
                ubuf[i_un] += b_n
            pset(pc, p_real_in_a, n_u, ubuf)
            cgeti(cc, phase_a, 1, phase_buf)
            phase = phase_buf[0]
            if phase == 8:
                row["end"], row["t_cutoff"] = "end_of_mission", t
                break
            if t >= tmax - 1e-9:
                if stop is not None:
                    row["end"] = "stop_time"
                else:
                    row.update(status="no_end_of_mission", end="max_time",
                               message=f"no end of mission (guidance.phase 8) by t = {tmax:g} s")
                break
            pstep(pc, t, step, 1)   # raises FMICallException unless OK/Warning
            cstep(cc, t, step, 1)
            k += 1
            t = k * step
        row["phase"] = phase
        row["t_end"] = t
        for n, x in zip(ORBIT, P.getReal([pv[n].valueReference for n in ORBIT])):
            row[n] = x
        for n in extra:
            inst = plant if n in pv and pv[n].causality == "output" else ctrl
            v = inst.vars[n]
            row[f"out:{n}"] = getattr(inst.slave, get.get(v.type, "getReal"))([v.valueReference])[0]
        row.update(max_dynamic_pressure=qmax, max_abs_alpha=amax, max_abs_beta=bmax)
        _check_min_perigee(row, job)
    except Exception as e:   # a failing run is data
        from fmpy.fmi1 import FMICallException

        row["t_end"] = t
        if isinstance(e, FMICallException):
            row["status"] = STATUS_LABELS[e.status] if 0 <= e.status < 6 else f"status{e.status}"
            msgs = [f"{n}: {m}" for n, st, m in _LOG if st >= 2]
            row["message"] = f"{e.function}: " + (" | ".join(msgs) if msgs else str(e))
        else:
            row["status"] = "exception"
            row["message"] = f"{type(e).__name__}: {e}"
        for inst in (plant, ctrl):
            if inst is not None:
                inst.fresh = False
        if row["status"] != "discard":
            _drop(fmus)   # after Error/Fatal/exceptions: new instances for the next run
        else:
            try:
                for n, x in zip(ORBIT, plant.slave.getReal([plant.vars[n].valueReference for n in ORBIT])):
                    row[n] = x
            except Exception:
                pass
    row["wall_time"] = time.perf_counter() - t_wall
    return row


# The runner names its instances by model identifier; fly() names them plant and controller.
_INSTANCE = {PLANT: "plant", CONTROLLER: "controller"}
_FMI_STATUS = {f"fmi2{s.capitalize()}": s for s in STATUS_LABELS}


def _text(x):
    """A parameter value as mission-runner's --set reads it (floats: repr, exact)."""
    if isinstance(x, bool):
        return "true" if x else "false"
    if isinstance(x, float):
        return repr(x)
    return str(x)


def _failure_message(call, log):
    """fly()'s message for a failed FMI call: "<function>: <instance>: <message> | ..." over
    the log lines of status Discard or worse (the runner's `call` is "<instance>: <function>")."""
    fn = re.sub(r"\(.*\)$", "", call.split(": ", 1)[-1])   # "fmi2DoStep(t = .., h = ..)" -> fmi2DoStep
    msgs = [f"{_INSTANCE.get(l['instance'], l['instance'])}: {l['message']}" for l in log
            if l["status"] in ("fmi2Discard", "fmi2Error", "fmi2Fatal")]
    return f"{fn}: " + (" | ".join(msgs) if msgs else f"{call} returned a failure")


def _failure_from_stderr(text):
    """(status, message) from the runner's stderr when it stopped before flying (a failed
    initialisation: no summary.json). The error is "mission-runner: <inst>: <fn> returned
    <status>" and its instance's log lines "    [<inst>] <status> <category>: <message>"."""
    lines = text.strip().splitlines()
    for i, ln in enumerate(lines):
        m = re.match(r"mission-runner: (?:.*?: )?(\w+): (fmi2\w+) returned (fmi2\w+)\s*$", ln)
        if m:
            log = []
            for l2 in lines[i + 1:]:
                g = re.match(r"\s+\[([^\]]*)\] (fmi2\w+) (\S*): (.*)$", l2)
                if g:
                    log.append({"instance": g[1], "status": g[2], "message": g[4]})
                elif log:
                    log[-1]["message"] += "\n" + l2
            return _FMI_STATUS.get(m[3], m[3]), _failure_message(f"{m[1]}: {m[2]}", log)
    return "error", "mission-runner: " + " | ".join(lines)[-2000:]


def runner_path():
    return ROOT / RUNNER


_UNZIPPED = {}   # per process: (FMU path, size, mtime) -> its extracted directory


def _unzipped(path):
    """The FMU extracted once per process (mission-runner takes a directory as well as an
    archive; extracting the two archives at every run costs about a third of a run)."""
    import zipfile

    st = os.stat(path)
    key = (str(path), st.st_size, st.st_mtime_ns)
    d = _UNZIPPED.get(key)
    if d is None or not Path(d).is_dir():
        if not _UNZIPPED:
            import atexit

            atexit.register(lambda: [shutil.rmtree(x, ignore_errors=True) for x in _UNZIPPED.values()])
        d = tempfile.mkdtemp(prefix="camp-rust-fmu-")
        with zipfile.ZipFile(path) as z:
            z.extractall(d)
        _UNZIPPED[key] = d
    return d


def fly_rust(job, t_wall=None):
    """Flies one run with the mission-runner binary (the "rust" engine); returns the same
    row as fly(). Never raises for a failing run: the status says it."""
    import json
    import subprocess

    t_wall = time.perf_counter() if t_wall is None else t_wall
    run, fmus = job["run"], job["fmus"]
    row = _new_row(run)
    exe = runner_path()
    if not exe.is_file():
        row.update(status="exception", message=f"the rust engine needs {exe}: build it with "
                   "cargo build --release -p mission-runner")
        row["wall_time"] = time.perf_counter() - t_wall
        return row
    step, stop = job["step"], job["stop_time"]
    tmax = stop if stop is not None else job["max_time"]
    b_m, b_n = run["bias"]
    stages = run.get("bias_stages", (1, 2, 3))
    out = tempfile.mkdtemp(prefix="camp-rust-")
    try:
        dirs = {k: _unzipped(fmus[k]) if Path(fmus[k]).is_file() else str(fmus[k]) for k in (PLANT, CONTROLLER)}
    except Exception as e:
        row.update(status="exception", message=f"{type(e).__name__}: {e}", wall_time=time.perf_counter() - t_wall)
        return row
    cmd = [str(exe), "--plant", dirs[PLANT], "--controller", dirs[CONTROLLER],
           "--step", repr(float(step)), "--stop", repr(float(tmax)), "--coast", "0",
           "--index-time",   # fly()'s communication points t = k * step
           # the fmpy loop adds the bias at every step, zero or not (x + 0.0: -0.0 -> +0.0)
           "--bias-u-m", repr(float(b_m)), "--bias-u-n", repr(float(b_n)),
           "--bias-stages", ",".join(str(int(x)) for x in stages),
           "--no-csv", "--quiet", "--out", out]
    for fmu in (PLANT, CONTROLLER):
        for n, x in run["values"].get(fmu, {}).items():
            cmd += ["--set", f"{n}={_text(x)}"]
    extra = list(job.get("outputs", []))
    for n in extra:
        cmd += ["--final-output", n]
    try:
        p = subprocess.run(cmd, capture_output=True, text=True)
        sj = Path(out) / "summary.json"
        if not sj.is_file():   # it stopped before flying (initialisation, a bad --set)
            row["t_end"] = 0.0
            row["status"], row["message"] = _failure_from_stderr(p.stderr)
            return row
        s = json.loads(sj.read_text())
        k = s["steps"]
        t = k * step   # fly()'s clock (the runner's accumulates t + h)
        row["t_end"] = t
        fin = {n: (math.nan if v is None else v) for n, v in s["final_outputs"].items()}
        if s["failure"] is not None:
            d = s["failure_detail"]
            row["status"] = _FMI_STATUS.get(d["status"], d["status"])
            row["message"] = _failure_message(d["call"], d["log"])
            if row["status"] == "discard":   # fly() reads the orbit after a Discard only
                for n in ORBIT:
                    row[n] = fin[n]
            return row
        if p.returncode != 0:
            row.update(status="error", message="mission-runner: " + " | ".join(p.stderr.strip().splitlines()))
            return row
        if s["stop_reason"] == "end_of_mission_coast" or s["final_phase"] == 8:
            row["end"], row["t_cutoff"] = "end_of_mission", t
        elif stop is not None:
            row["end"] = "stop_time"
        else:
            row.update(status="no_end_of_mission", end="max_time",
                       message=f"no end of mission (guidance.phase 8) by t = {tmax:g} s")
        row["phase"] = s["final_phase"]
        for n in ORBIT:
            row[n] = fin[n]
        for n in extra:
            row[f"out:{n}"] = fin[n]
        row.update(max_dynamic_pressure=s["max_dynamic_pressure"]["pa"], max_abs_alpha=s["max_abs_alpha"],
                   max_abs_beta=s["max_abs_beta"])
        _check_min_perigee(row, job)
    except Exception as e:   # a failing run is data
        row["status"] = "exception"
        row["message"] = f"{type(e).__name__}: {e}"
    finally:
        shutil.rmtree(out, ignore_errors=True)
        row["wall_time"] = time.perf_counter() - t_wall
    return row


def job_of(camp: Campaign, index: int):
    return {"run": sample(camp, index), "fmus": {k: str(v) for k, v in camp.fmus.items()},
            "step": camp.step, "stop_time": camp.stop_time, "max_time": camp.max_time,
            "outputs": camp.outputs, "test": camp.test, "min_perigee": camp.min_perigee,
            "engine": camp.engine}


# --------------------------------------------------------------------------------------
# Running a campaign


class Progress:
    def __init__(self, total, enabled=True, stream=sys.stderr):
        self.total, self.done, self.failed, self.enabled, self.stream = total, 0, 0, enabled, stream
        self.t0 = time.perf_counter()

    def update(self, row):
        self.done += 1
        self.failed += row["status"] != "ok"
        if not self.enabled:
            return
        dt = time.perf_counter() - self.t0
        w = 30
        fill = int(w * self.done / self.total)
        eta = dt / self.done * (self.total - self.done)
        self.stream.write(f"\r[{'#' * fill}{'.' * (w - fill)}] {self.done}/{self.total} runs, "
                          f"{self.failed} failed, {self.done / dt:.2f} runs/s, eta {eta:.0f} s ")
        if self.done == self.total:
            self.stream.write("\n")
        self.stream.flush()


def run_serial(camp, indices=None, progress=False, on_row=None):
    indices = list(range(camp.runs)) if indices is None else list(indices)
    bar = Progress(len(indices), progress)
    rows = []
    for i in indices:
        rows.append(fly(job_of(camp, i)))
        bar.update(rows[-1])
        if on_row:
            on_row(rows[-1])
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
        futs = [client.submit(_fly_with_fmus, job_of(camp, i), blob_arg, key=f"run-{token}-{i}",
                              retries=retries, pure=False) for i in indices]
    else:
        futs = [client.submit(fly, job_of(camp, i), key=f"run-{token}-{i}", retries=retries, pure=False)
                for i in indices]
    bar = Progress(len(futs), progress)
    rows = []
    for fut in as_completed(futs):
        row = fut.result()
        rows.append(row)
        bar.update(row)
        if on_row:
            on_row(row)
    return sorted(rows, key=lambda r: r["index"])


def local_cluster(workers=2):
    """A local cluster of `workers` single-threaded worker processes. On a machine with as
    many cores as workers, whatever else runs takes CPU from a mission, so the cluster runs
    lean: no dashboard, and no statistical profiler in the workers (a thread that samples
    every worker's stack every 10 ms under the GIL)."""
    import dask
    from distributed import Client, LocalCluster

    with dask.config.set({"distributed.worker.profile.enabled": False}):
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                               dashboard_address=None, silence_logs=40)
    client = Client(cluster)
    add_to_worker_path(client)
    return cluster, client


def add_to_worker_path(client, upload=False):
    """The workers unpickle campaign.lib.fly by reference: the project root must be on
    their sys.path (local workers), or the package is uploaded as a zip (remote workers)."""
    if upload:
        import zipfile

        z = Path(tempfile.mkdtemp(prefix="campaign-pkg-")) / "microlauncher_campaign.zip"
        with zipfile.ZipFile(z, "w") as f:
            for py in Path(__file__).resolve().parent.glob("*.py"):
                f.write(py, f"campaign/{py.name}")
        client.upload_file(str(z))
    else:
        client.run(_add_path, str(ROOT))


def _add_path(p):
    if p not in sys.path:
        sys.path.insert(0, p)


# --------------------------------------------------------------------------------------
# Results: table, summary, plots

SIGMA_P = {1: 0.682689492, 2: 0.954499736, 3: 0.997300204}


def columns(camp, rows):
    cols = ["index", "point", *camp.input_columns(), *RESULT_COLUMNS]
    for r in rows:
        for k in r:
            if k not in cols:
                cols.append(k)
    return cols


def write_table(camp, rows, path):
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    cols = columns(camp, rows)
    if path.suffix == ".parquet":
        import pyarrow as pa
        import pyarrow.parquet as pq

        pq.write_table(pa.table({c: [r.get(c) for r in rows] for c in cols}), path)
        return path
    import csv

    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(cols)
        for r in rows:
            w.writerow([repr(r[c]) if isinstance(r.get(c), float) else r.get(c, "") for c in cols])
    return path


def read_table(path):
    import csv

    def val(s):
        try:
            return int(s)
        except ValueError:
            pass
        try:
            return float(s)
        except ValueError:
            return s

    with open(path, newline="") as f:
        return [{k: val(v) for k, v in r.items()} for r in csv.DictReader(f)]


def summary(rows):
    ok = [r for r in rows if r["status"] == "ok"]
    out = {"runs": len(rows), "ok": len(ok), "failed": len(rows) - len(ok),
           "failure_rate": (len(rows) - len(ok)) / len(rows) if rows else math.nan,
           "failures": {}, "quantities": {}}
    for r in rows:
        if r["status"] != "ok":
            out["failures"][r["status"]] = out["failures"].get(r["status"], 0) + 1
    q = {"perigee_km": ("orbit.perigee_altitude", 1e-3), "apogee_km": ("orbit.apogee_altitude", 1e-3),
         "inclination_deg": ("orbit.inclination", 180 / math.pi),
         "max_dynamic_pressure_kPa": ("max_dynamic_pressure", 1e-3),
         "max_abs_alpha_deg": ("max_abs_alpha", 180 / math.pi),
         "propellant_remaining_kg": ("propellant_remaining", 1.0), "t_cutoff_s": ("t_cutoff", 1.0)}
    for label, (col, k) in q.items():
        x = np.array([r[col] * k for r in ok if isinstance(r.get(col), (int, float)) and math.isfinite(r[col])])
        if len(x) == 0:
            continue
        d = {"mean": float(x.mean()), "std": float(x.std(ddof=1)) if len(x) > 1 else 0.0,
             "min": float(x.min()), "max": float(x.max())}
        for s, p in SIGMA_P.items():
            d[f"{s}sigma"] = [float(np.quantile(x, (1 - p) / 2)), float(np.quantile(x, (1 + p) / 2))]
        out["quantities"][label] = d
    return out


def format_summary(s):
    lines = [f"runs {s['runs']}, ok {s['ok']}, failed {s['failed']} (failure rate {100 * s['failure_rate']:.2f} %)"
             + (f": {s['failures']}" if s["failures"] else "")]
    lines.append(f"{'quantity':<26}{'mean':>11}{'std':>10}{'1-sigma (68.3 %)':>24}{'2-sigma (95.4 %)':>24}{'3-sigma (99.7 %)':>24}")
    for k, d in s["quantities"].items():
        band = lambda b: f"[{b[0]:.3f}, {b[1]:.3f}]"
        lines.append(f"{k:<26}{d['mean']:>11.3f}{d['std']:>10.3f}{band(d['1sigma']):>24}"
                     f"{band(d['2sigma']):>24}{band(d['3sigma']):>24}")
    return "\n".join(lines)


def plot(rows, outdir, title=""):
    """perigee-apogee scatter with 1/2/3-sigma covariance ellipses, and histograms."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    outdir = Path(outdir)
    outdir.mkdir(parents=True, exist_ok=True)
    ok = [r for r in rows if r["status"] == "ok" and math.isfinite(r["orbit.perigee_altitude"])]
    paths = []
    if len(ok) >= 3:
        per = np.array([r["orbit.perigee_altitude"] for r in ok]) / 1e3
        apo = np.array([r["orbit.apogee_altitude"] for r in ok]) / 1e3
        fig, ax = plt.subplots(figsize=(6.5, 5.5))
        ax.scatter(per, apo, s=6, alpha=0.6, label=f"{len(ok)} runs")
        mu = np.array([per.mean(), apo.mean()])
        cov = np.cov(np.vstack([per, apo]))
        w, v = np.linalg.eigh(cov)
        th = np.linspace(0, 2 * np.pi, 200)
        circle = np.vstack([np.cos(th), np.sin(th)])
        for k, ls in ((1, "-"), (2, "--"), (3, ":")):
            e = mu[:, None] + v @ (k * np.sqrt(np.maximum(w, 0))[:, None] * circle)
            ax.plot(e[0], e[1], "k", ls=ls, lw=1, label=f"{k}-sigma ellipse")
        ax.plot(*mu, "r+", ms=12, label="mean")
        ax.set_xlabel("perigee altitude [km]")
        ax.set_ylabel("apogee altitude [km]")
        ax.set_title(f"{title} perigee-apogee dispersion".strip())
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
        fig.tight_layout()
        paths.append(outdir / "perigee_apogee.png")
        fig.savefig(paths[-1], dpi=110)
        plt.close(fig)

        hist = [("orbit.perigee_altitude", 1e-3, "perigee altitude [km]"),
                ("orbit.apogee_altitude", 1e-3, "apogee altitude [km]"),
                ("orbit.inclination", 180 / math.pi, "inclination [deg]"),
                ("max_dynamic_pressure", 1e-3, "max dynamic pressure [kPa]"),
                ("max_abs_alpha", 180 / math.pi, "max |alpha| powered [deg]"),
                ("propellant_remaining", 1.0, "stage-3 propellant left [kg]")]
        fig, axes = plt.subplots(2, 3, figsize=(12, 6.5))
        for ax, (col, k, lab) in zip(axes.flat, hist):
            x = np.array([r[col] * k for r in ok])
            try:
                ax.hist(x, bins=min(40, max(5, len(x) // 10)), color="C0", alpha=0.8)
            except ValueError:   # (nearly) constant data
                ax.hist(x, bins=1, color="C0", alpha=0.8)
            m, s = x.mean(), x.std(ddof=1)
            for j in (-3, -1, 0, 1, 3):
                ax.axvline(m + j * s, color="k" if j == 0 else "gray", ls="-" if j == 0 else "--", lw=0.8)
            ax.set_xlabel(lab)
            ax.set_title(f"mean {m:.3f}, std {s:.3f}", fontsize=9)
        fig.suptitle(f"{title} ({len(ok)} successful of {len(rows)} runs)".strip())
        fig.tight_layout()
        paths.append(outdir / "histograms.png")
        fig.savefig(paths[-1], dpi=110)
        plt.close(fig)
    return paths
