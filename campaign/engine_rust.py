"""The "rust" engine: a run flown by the mission-runner binary (target/release/mission-runner,
about 10x faster than the fmpy engine) with the fmpy engine's clock (--index-time) and bias, its
summary.json turned into the fmpy engine's row, failing runs included, bit for bit."""

from __future__ import annotations

import atexit
import json
import math
import os
import re
import shutil
import subprocess
import tempfile
import time
import zipfile
from pathlib import Path

from campaign.config import CONTROLLER, PLANT, ROOT
from campaign.rows import ORBIT, STATUS_LABELS, check_min_perigee, new_row

RUNNER = Path("target") / "release" / "mission-runner"  # relative to the project root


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
    """The fmpy engine's message for a failed FMI call: "<function>: <instance>: <message> | ..." over
    the log lines of status Discard or worse (the runner's `call` is "<instance>: <function>")."""
    fn = re.sub(r"\(.*\)$", "", call.split(": ", 1)[-1])  # "fmi2DoStep(t = .., h = ..)" -> fmi2DoStep
    msgs = [
        f"{_INSTANCE.get(e['instance'], e['instance'])}: {e['message']}"
        for e in log
        if e["status"] in ("fmi2Discard", "fmi2Error", "fmi2Fatal")
    ]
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
            for l2 in lines[i + 1 :]:
                g = re.match(r"\s+\[([^\]]*)\] (fmi2\w+) (\S*): (.*)$", l2)
                if g:
                    log.append({"instance": g[1], "status": g[2], "message": g[4]})
                elif log:
                    log[-1]["message"] += "\n" + l2
            return _FMI_STATUS.get(m[3], m[3]), _failure_message(f"{m[1]}: {m[2]}", log)
    return "error", "mission-runner: " + " | ".join(lines)[-2000:]


def runner_path():
    return ROOT / RUNNER


_UNZIPPED = {}  # per process: (FMU path, size, mtime) -> its extracted directory


def _unzipped(path):
    """The FMU extracted once per process (mission-runner takes a directory as well as an
    archive; extracting the two archives at every run costs about a third of a run)."""
    st = os.stat(path)
    key = (str(path), st.st_size, st.st_mtime_ns)
    d = _UNZIPPED.get(key)
    if d is None or not Path(d).is_dir():
        if not _UNZIPPED:
            atexit.register(lambda: [shutil.rmtree(x, ignore_errors=True) for x in _UNZIPPED.values()])
        d = tempfile.mkdtemp(prefix="camp-rust-fmu-")
        with zipfile.ZipFile(path) as z:
            z.extractall(d)
        _UNZIPPED[key] = d
    return d


def fly(job, t_wall=None):
    """Flies one run with the mission-runner binary; returns the same row as the fmpy engine.
    Never raises for a failing run: the status says it."""
    t_wall = time.perf_counter() if t_wall is None else t_wall
    run, fmus = job["run"], job["fmus"]
    row = new_row(run)
    exe = Path(job["runner"]) if job.get("runner") else runner_path()  # a remote worker: the sent one
    if not exe.is_file():
        row.update(
            status="exception",
            message=f"the rust engine needs {exe}: build it with cargo build --release -p mission-runner",
        )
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
    cmd = [
        str(exe),
        "--plant",
        dirs[PLANT],
        "--controller",
        dirs[CONTROLLER],
        "--step",
        repr(float(step)),
        "--stop",
        repr(float(tmax)),
        "--coast",
        "0",
        "--index-time",  # the fmpy engine's communication points t = k * step
        # the fmpy engine adds the bias at every step, zero or not (x + 0.0: -0.0 -> +0.0)
        "--bias-u-m",
        repr(float(b_m)),
        "--bias-u-n",
        repr(float(b_n)),
        "--bias-stages",
        ",".join(str(int(x)) for x in stages),
        "--no-csv",
        "--quiet",
        "--out",
        out,
    ]
    for fmu in (PLANT, CONTROLLER):
        for n, x in run["values"].get(fmu, {}).items():
            cmd += ["--set", f"{n}={_text(x)}"]
    extra = list(job.get("outputs", []))
    for n in extra:
        cmd += ["--final-output", n]
    try:
        p = subprocess.run(cmd, capture_output=True, text=True)
        sj = Path(out) / "summary.json"
        if not sj.is_file():  # it stopped before flying (initialisation, a bad --set)
            row["t_end"] = 0.0
            row["status"], row["message"] = _failure_from_stderr(p.stderr)
            return row
        s = json.loads(sj.read_text())
        k = s["steps"]
        t = k * step  # the fmpy engine's clock (the runner's accumulates t + h)
        row["t_end"] = t
        fin = {n: (math.nan if v is None else v) for n, v in s["final_outputs"].items()}
        if s["failure"] is not None:
            d = s["failure_detail"]
            row["status"] = _FMI_STATUS.get(d["status"], d["status"])
            row["message"] = _failure_message(d["call"], d["log"])
            if row["status"] == "discard":  # the fmpy engine reads the orbit after a Discard only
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
            row.update(
                status="no_end_of_mission",
                end="max_time",
                message=f"no end of mission (guidance.phase 8) by t = {tmax:g} s",
            )
        row["phase"] = s["final_phase"]
        for n in ORBIT:
            row[n] = fin[n]
        for n in extra:
            row[f"out:{n}"] = fin[n]
        row.update(
            max_dynamic_pressure=s["max_dynamic_pressure"]["pa"],
            max_abs_alpha=s["max_abs_alpha"],
            max_abs_beta=s["max_abs_beta"],
        )
        check_min_perigee(row, job)
    except Exception as e:  # a failing run is data
        row["status"] = "exception"
        row["message"] = f"{type(e).__name__}: {e}"
    finally:
        shutil.rmtree(out, ignore_errors=True)
        row["wall_time"] = time.perf_counter() - t_wall
    return row
