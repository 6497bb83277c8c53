"""The campaign file (TOML): loading and validation into a Campaign, and the parameters of both
FMUs by name (patterns, start values). The keys are described in campaign/README.md; an invalid
file raises CampaignError listing every problem found."""

from __future__ import annotations

import difflib
import itertools
import math
import re
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from cosim.mission import CONTROLLER, PLANT

ROOT = Path(__file__).resolve().parents[1]
# Master-side pseudo-parameters: constant biases the campaign master adds to the nozzle
# commands it passes from the controller to the plant (a thrust misalignment).
BIAS_NAMES = ("master.bias.u_m", "master.bias.u_n")

TOP_KEYS = {"campaign", "fmus", "fixed", "parameter", "sweep", "misalignment"}
CAMPAIGN_KEYS = {
    "name",
    "runs",
    "seed",
    "step",
    "stop_time",
    "max_time",
    "outputs",
    "description",
    "min_perigee_altitude",
    "engine",
}
# How a run is flown: "fmpy" (campaign.engine_fmpy: cosim's master over fmpy) or "rust"
# (campaign.engine_rust: the mission-runner binary, about 10x faster, same rows).
ENGINES = ("fmpy", "rust")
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
            if m and all(lo <= int(g) <= hi for g, (lo, hi) in zip(m.groups(), rx[1], strict=True)):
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
    kind: str  # value | scale | offset
    names: list  # the parameters it touches
    dist: str
    args: dict  # mean/std/low/high


@dataclass
class Campaign:
    name: str
    runs: int  # total runs (grid points x runs per point with a sweep)
    seed: int
    step: float
    stop_time: float | None
    max_time: float
    min_perigee: float | None
    outputs: list
    fmus: dict
    fixed: dict
    specs: list
    sweeps: list  # [(name, [values])]
    misalignment: dict | None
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
        if (
            dist == "truncnormal"
            and {"low", "high", "mean"} <= set(args)
            and not args["low"] <= args["mean"] <= args["high"]
        ):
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
        mis = {
            "angle": a * k if a is not None else None,
            "angle_std": sd * k if sd is not None else None,
            "stages": stages,
        }

    if errors:
        raise CampaignError(f"{source}: invalid campaign:\n  - " + "\n  - ".join(errors))

    grid = len(list(itertools.product(*[v for _, v in sweeps]))) if sweeps else 1
    per_point = runs if (sweeps and runs) else 1
    total = grid * per_point if sweeps else runs
    return Campaign(
        name=c.get("name", Path(source).stem),
        runs=total,
        seed=seed,
        step=step,
        stop_time=stop_time,
        max_time=max_time,
        min_perigee=min_perigee,
        outputs=outputs,
        fmus=fmus,
        fixed=fixed,
        specs=specs,
        sweeps=sweeps,
        misalignment=mis,
        engine=engine,
        runs_per_point=per_point,
        source=source,
        models=models,
    )
