"""The campaign tool (campaign/): a small dispersion campaign on a two-worker local dask
cluster equals the same campaign run serially (and in another order); failing runs (FMU
Discard and Error) are rows with their status and message, a worker that dies is retried and
the campaign completes (the test kills it: campaign files have no test hooks); the campaign
file is validated with clear errors; the rust engine
(mission-runner) gives the fmpy engine's rows, bit for bit, failing runs included.

Short missions (stop_time) keep this under a minute."""

import json
import math
import os
import subprocess
import sys
from pathlib import Path

import pytest

from campaign import config, engine_fmpy, engine_rust, plots, results, running, sampling

ROOT = Path(__file__).resolve().parents[2]

DEG = math.pi / 180


def dispersion(runs=24, stop_time=30.0, seed=7):
    def scale(pat, x, label):
        return {
            "pattern": pat,
            "kind": "scale",
            "distribution": "truncnormal",
            "std": x / 3,
            "low": 1 - x,
            "high": 1 + x,
            "label": label,
        }

    return {
        "campaign": {
            "name": "small",
            "runs": runs,
            "seed": seed,
            "stop_time": stop_time,
            "outputs": ["altitude", "stage"],
        },
        "parameter": [
            scale(["vehicle.stage[1].thrust_table[*].thrust_vac", "vehicle.stage[1].isp"], 0.01, "thrust1"),
            {"pattern": "vehicle.mass_table[1..3].mass", "kind": "offset", "distribution": "normal", "std": 3.0},
            {
                "pattern": "vehicle.mass_table[1..8].mass",
                "kind": "offset",
                "distribution": "uniform",
                "low": -2.4,
                "high": 2.4,
            },
            scale("vehicle.aero.a1[*]", 0.1, "axial"),
            {"name": "initial.azimuth", "distribution": "normal", "std": 0.05 * DEG},
            {"name": "guidance.theta1", "distribution": "uniform", "low": 1.0, "high": 1.02},
        ],
        "misalignment": {"angle": 0.1, "unit": "deg"},
    }


def strip(rows):
    """rows without their wall time, NaN (the quantities a run did not reach) made comparable."""

    def nan(v):
        return "NaN" if isinstance(v, float) and math.isnan(v) else v

    return [{k: nan(v) for k, v in r.items() if k != "wall_time"} for r in rows]


def assert_same_rows(a, b):
    a, b = strip(a), strip(b)
    assert len(a) == len(b)
    diff = [
        (x["index"], k, x.get(k), y.get(k))
        for x, y in zip(a, b, strict=True)
        for k in set(x) | set(y)
        if x.get(k) != y.get(k)
    ]
    assert not diff, diff[:10]


@pytest.fixture(scope="module")
def client(fmu_paths):
    cluster, client = running.local_cluster(2)
    yield client
    client.close()
    cluster.close()


def test_two_workers_equal_serial_in_any_order(client):
    camp = config.from_dict(dispersion())
    assert camp.runs == 24
    serial = running.run_serial(camp)
    backwards = running.run_serial(camp, indices=reversed(range(camp.runs)))
    distributed = running.run_dask(camp, client)
    assert len(client.scheduler_info()["workers"]) == 2
    assert [r["index"] for r in distributed] == list(range(24))
    assert all(r["status"] == "ok" and r["end"] == "stop_time" for r in serial), [r["message"] for r in serial]
    assert_same_rows(distributed, serial)
    assert_same_rows(backwards, serial)
    # the runs differ from each other (the dispersions are applied) ...
    assert len({r["out:altitude"] for r in serial}) == 24
    assert len({r["thrust1"] for r in serial}) == 24
    # ... and a run depends on (seed, index) only: a campaign of 30 runs starts with the same 24
    more = config.from_dict(dispersion(runs=30))
    assert [sampling.sample(more, i) for i in range(24)] == [sampling.sample(camp, i) for i in range(24)]
    other_seed = config.from_dict(dispersion(seed=8))
    assert sampling.sample(other_seed, 0)["inputs"] != sampling.sample(camp, 0)["inputs"]


def test_sampling_applies_groups_consistently(fmu_paths):
    camp = config.from_dict(dispersion())
    run = sampling.sample(camp, 3)
    p = run["values"]["LauncherPlant"]
    f = run["inputs"]["thrust1"]
    assert 0.99 <= f <= 1.01
    for i in range(1, 9):
        n = f"vehicle.stage[1].thrust_table[{i}].thrust_vac"
        assert p[n] == camp.models.nominal(n) * f
    assert p["vehicle.stage[1].isp"] == camp.models.nominal("vehicle.stage[1].isp") * f
    d1, d2 = (
        run["inputs"]["offset:vehicle.mass_table[1..3].mass"],
        run["inputs"]["offset:vehicle.mass_table[1..8].mass"],
    )
    for i in range(9, 17):
        assert f"vehicle.mass_table[{i}].mass" not in p  # untouched rows keep their start values
    for i in range(1, 9):
        want = camp.models.nominal(f"vehicle.mass_table[{i}].mass") + (d1 if i <= 3 else 0) + (d2 if i <= 8 else 0)
        assert p[f"vehicle.mass_table[{i}].mass"] == pytest.approx(want, abs=1e-9)
    a, d = run["inputs"]["misalignment.angle"], run["inputs"]["misalignment.direction"]
    assert a == pytest.approx(0.1 * DEG)
    assert run["bias"] == (a * math.cos(d), a * math.sin(d))
    assert "guidance.theta1" in run["values"]["AttitudeController"]


def _arm_crash(run_index, marker):
    """In a dask worker: its fmpy engine kills the worker process when it is given run
    `run_index`, the first time (the marker file says it happened), and flies as usual after."""
    fly = engine_fmpy.__dict__.setdefault("_fly_unarmed", engine_fmpy.fly)

    def crashing(job, t_wall=None):
        if job["run"]["index"] == run_index and not Path(marker).exists():
            Path(marker).write_text(f"crashed worker pid {os.getpid()} on run {run_index}\n")
            os._exit(13)  # the worker process dies: dask must retry the run elsewhere
        return fly(job, t_wall)

    engine_fmpy.fly = crashing


def test_failing_runs_are_rows_and_a_dead_worker_is_retried(client, tmp_path):
    marker = tmp_path / "crashed"
    client.run(_arm_crash, 3, str(marker))
    d = {
        "campaign": {"name": "failing", "seed": 1, "stop_time": 40.0},
        # (0, 0): the unstable vehicle tumbles, the plant returns Discard
        "sweep": [
            {"name": "control.ascent.k_pitch", "values": [0.0, 1.4]},
            {"name": "control.ascent.k_r", "values": [0.0, 1.05]},
            # a mass table whose mass increases: Error at the exit of initialization
            {"name": "vehicle.mass_table[2].mass", "values": [5556.236865899342, 7000.0]},
        ],
    }
    camp = config.from_dict(d)
    assert camp.runs == 8
    rows = running.run_dask(camp, client)
    assert marker.exists(), "the test run did not kill its worker"
    assert [r["index"] for r in rows] == list(range(8))
    by = {(r["control.ascent.k_pitch"], r["control.ascent.k_r"], r["vehicle.mass_table[2].mass"]): r for r in rows}
    bad_mass = [r for k, r in by.items() if k[2] == 7000.0]
    assert all(r["status"] == "error" for r in bad_mass), [(r["status"], r["message"]) for r in bad_mass]
    assert all("vehicle.mass_table" in r["message"] for r in bad_mass), [r["message"] for r in bad_mass]
    tumbling = by[(0.0, 0.0, 5556.236865899342)]
    assert tumbling["status"] == "discard", tumbling
    assert "tumbling" in tumbling["message"], tumbling["message"]
    assert 0 < tumbling["t_end"] < 40
    good = by[(1.4, 1.05, 5556.236865899342)]
    assert good["status"] == "ok" and good["end"] == "stop_time"
    assert rows[3]["status"] in ("ok", "discard", "error")  # the crashed run was flown again
    # after an Error or a Discard the worker's instances fly the next run correctly
    assert_same_rows(rows, running.run_serial(config.from_dict(d)))
    s = results.summary(rows)
    assert s["runs"] == 8 and s["failed"] == sum(r["status"] != "ok" for r in rows) >= 5
    assert s["failures"]["error"] == 4


def test_summary_table_and_plots(tmp_path, fmu_paths):
    camp = config.from_dict(dispersion(runs=6, stop_time=20.0))
    rows = running.run_serial(camp)
    rows[5] = {**rows[5], "status": "discard", "message": "made up"}
    path = results.write_table(camp, rows, tmp_path / "runs.csv")
    back = results.read_table(path)
    assert [r["index"] for r in back] == list(range(6))
    assert back[0]["orbit.apogee_altitude"] == rows[0]["orbit.apogee_altitude"]  # repr: exact floats
    assert back[5]["status"] == "discard" and back[5]["message"] == "made up"
    s = results.summary(rows)
    assert s["failure_rate"] == pytest.approx(1 / 6)
    q = s["quantities"]["apogee_km"]
    assert q["1sigma"][0] <= q["mean"] <= q["1sigma"][1] and q["3sigma"][0] <= q["2sigma"][0]
    assert "failure rate 16.67 %" in results.format_summary(s)
    pytest.importorskip("matplotlib")
    paths = plots.plot(rows, tmp_path, title="test")
    assert [p.name for p in paths] == ["perigee_apogee.png", "histograms.png"]
    assert all(p.stat().st_size > 10000 for p in paths)


def test_command_line(tmp_path, fmu_paths):
    f = tmp_path / "c.toml"
    f.write_text(
        '[campaign]\nruns = 2\nseed = 3\nstop_time = 5.0\n\n[[parameter]]\nname = "initial.azimuth"\n'
        'distribution = "normal"\nstd = 0.001\n'
    )
    tool = ROOT / "campaign" / "run_campaign.py"
    r = subprocess.run(
        [sys.executable, str(tool), str(f), "--serial", "--out", str(tmp_path / "o"), "--no-plots"],
        capture_output=True,
        text=True,
    )
    assert r.returncode == 0, r.stderr
    assert "runs 2, ok 2, failed 0" in r.stdout
    s = json.loads((tmp_path / "o" / "summary.json").read_text())
    assert s["runs"] == 2 and s["missions_per_s"] > 0
    assert len((tmp_path / "o" / "runs.csv").read_text().splitlines()) == 3
    f.write_text(
        '[campaign]\nruns = 2\nseed = 3\n\n[[parameter]]\nname = "initial.azimut"\ndistribution = "normal"\nstd = 1\n'
    )
    r = subprocess.run([sys.executable, str(tool), str(f), "--serial"], capture_output=True, text=True)
    assert r.returncode == 2
    assert "unknown parameter 'initial.azimut' (did you mean initial.azimuth" in r.stderr


def errors_of(d):
    with pytest.raises(config.CampaignError) as e:
        config.from_dict(d)
    return str(e.value)


@pytest.mark.parametrize(
    "change, message",
    [
        (
            lambda d: d["parameter"].append({"name": "guidance.k_3", "distribution": "normal", "std": 1}),
            "unknown parameter 'guidance.k_3' (did you mean guidance.k3",
        ),
        (
            lambda d: d["parameter"].append({"name": "altitude", "distribution": "normal", "std": 1}),
            "'altitude' is not a parameter of either FMU (it is an input or output)",
        ),
        (
            lambda d: d["parameter"].append(
                {
                    "pattern": "vehicle.stage[4].thrust_table[*].thrust_vac",
                    "kind": "scale",
                    "distribution": "normal",
                    "std": 0.1,
                }
            ),
            "matches no parameter",
        ),
        (
            lambda d: d["parameter"].append({"name": "guidance.k3", "distribution": "gauss", "std": 1}),
            "unknown distribution 'gauss' (known: normal, uniform, truncnormal)",
        ),
        (lambda d: d["parameter"].append({"name": "guidance.k3", "distribution": "normal"}), "missing field 'std'"),
        (
            lambda d: d["parameter"].append({"name": "guidance.k3", "distribution": "normal", "std": -1}),
            "std must be positive",
        ),
        (
            lambda d: d["parameter"].append({"name": "guidance.k3", "distribution": "uniform", "low": 2, "high": 1}),
            "low (2.0) must be below high (1.0)",
        ),
        (
            lambda d: d["parameter"].append(
                {"name": "guidance.k3", "distribution": "uniform", "low": 1, "high": 2, "std": 1}
            ),
            "distribution uniform takes high, low, not std",
        ),
        (
            lambda d: d["parameter"].append(
                {"name": "guidance.k3", "distribution": "truncnormal", "std": 1, "mean": 5, "low": 0, "high": 1}
            ),
            "the mean 5.0 is outside [low, high]",
        ),
        (lambda d: d["parameter"].append({"name": "guidance.k3", "std": 1}), "missing field 'distribution'"),
        (
            lambda d: d["parameter"].append({"pattern": "vehicle.aero.a1[*]", "distribution": "normal", "std": 1}),
            "kind 'value' needs one parameter, the pattern matches 12",
        ),
        (
            lambda d: d["parameter"].append(
                {"name": "guidance.k3", "kind": "multiply", "distribution": "normal", "std": 1}
            ),
            "kind must be one of offset, scale, value",
        ),
        (
            lambda d: d["parameter"].append({"name": "vehicle.mass_table.rows", "distribution": "normal", "std": 1}),
            "distributions apply to Real parameters only",
        ),
        (
            lambda d: d["parameter"].append({"name": "guidance.k3", "distribution": "normal", "sd": 1, "std": 1}),
            "unknown field 'sd'",
        ),
        (lambda d: d["campaign"].pop("runs"), "[campaign]: missing field 'runs'"),
        (lambda d: d["campaign"].pop("seed"), "[campaign]: missing field 'seed'"),
        (lambda d: d["campaign"].update(runs=0), "runs must be at least 1"),
        (lambda d: d["campaign"].update(runs=2.5), "runs must be an integer"),
        (lambda d: d["campaign"].update(outputs=["altitud"]), "unknown output 'altitud' (did you mean altitude"),
        (lambda d: d.update(sweeps=[]), "unknown section [sweeps]"),
        (lambda d: d.update(sweep=[{"name": "guidance.k3"}]), "give values = [...] or start, stop, num"),
        (lambda d: d.update(fixed={"guidance.k4": 1.0}), "[fixed]: unknown parameter 'guidance.k4'"),
        (lambda d: d.update(misalignment={"unit": "deg"}), "give angle"),
        (lambda d: d["campaign"].update(engine="julia"), "[campaign]: engine must be one of fmpy, rust, not 'julia'"),
    ],
)
def test_validation_errors(fmu_paths, change, message):
    d = dispersion()
    change(d)
    assert message in errors_of(d)


def test_validation_reports_every_error_and_files(fmu_paths, tmp_path):
    msg = errors_of({"campaign": {"runs": -1}, "parameter": [{"name": "nope", "distribution": "normal", "std": 1}]})
    assert "missing field 'seed'" in msg and "runs must be at least 1" in msg and "unknown parameter 'nope'" in msg
    assert "missing section [campaign]" in errors_of({"parameter": []})
    bad = tmp_path / "bad.toml"
    bad.write_text("[campaign\nruns = 1\n")
    with pytest.raises(config.CampaignError, match="not valid TOML"):
        config.load(bad)
    with pytest.raises(config.CampaignError, match="no such campaign file"):
        config.load(tmp_path / "missing.toml")
    # the shipped example is valid
    ex = config.load(ROOT / "campaign" / "examples" / "reference_dispersion.toml")
    assert ex.runs == 1000 and len(ex.specs) == 8 and ex.misalignment["angle"] == pytest.approx(0.1 * DEG)
    # a sweep grid: runs are runs per grid point
    sw = config.from_dict(
        {
            "campaign": {"seed": 1, "runs": 3},
            "sweep": [
                {"name": "guidance.k3", "start": 10, "stop": 30, "num": 3},
                {"name": "guidance.t1", "values": [1.5, 2.5]},
            ],
        }
    )
    assert sw.runs == 18
    assert [sampling.sample(sw, i)["inputs"]["guidance.k3"] for i in (0, 3, 6, 17)] == [10.0, 10.0, 20.0, 30.0]
    assert [sampling.sample(sw, i)["inputs"]["guidance.t1"] for i in (0, 3, 6, 17)] == [1.5, 2.5, 1.5, 2.5]


# --------------------------------------------------------------------------------------
# The rust engine (target/release/mission-runner)


@pytest.fixture(scope="module")
def runner(fmu_paths):
    exe = engine_rust.runner_path()
    if not exe.is_file():  # the FMU build does not build the runner
        subprocess.run(["cargo", "build", "--release", "-p", "mission-runner"], cwd=ROOT, check=True)
    return exe


def assert_same_result_columns(a, b):
    """Every column of the rows but the wall time, NaN equal to NaN, floats bit for bit."""
    assert_same_rows(a, b)
    for x, y in zip(a, b, strict=True):
        for k, v in x.items():
            if isinstance(v, float) and k != "wall_time":
                assert type(y[k]) is float and (v == y[k] or math.isnan(v) and math.isnan(y[k])), (x["index"], k)
            else:
                assert type(v) is type(y[k]), (x["index"], k, v, y[k])


def test_rust_engine_equals_fmpy_on_the_reference_dispersion(runner):
    # the shipped example: end of mission, misalignment bias, min_perigee, extra outputs
    camp = config.load(
        ROOT / "campaign" / "examples" / "reference_dispersion.toml", overrides={"campaign": {"runs": 4}}
    )
    rust = config.load(
        ROOT / "campaign" / "examples" / "reference_dispersion.toml",
        overrides={"campaign": {"runs": 4, "engine": "rust"}},
    )
    assert camp.engine == "fmpy" and rust.engine == "rust"
    a, b = running.run_serial(camp), running.run_serial(rust)
    assert all(r["end"] == "end_of_mission" for r in a), [(r["status"], r["message"]) for r in a]
    assert all(r["misalignment.angle"] > 0 for r in a)
    assert_same_result_columns(a, b)
    assert {"out:stage", "out:speed", "out:guidance.phase"} <= set(b[0])


def test_rust_engine_failing_runs_and_stop_time_equal_fmpy(runner):
    # Discard (tumbling), Error at the exit of initialization, stop_time; a misalignment
    # bias only in stage 1
    d = {
        "campaign": {"name": "failing", "seed": 1, "stop_time": 40.0, "outputs": ["altitude"]},
        "sweep": [
            {"name": "control.ascent.k_pitch", "values": [0.0, 1.4]},
            {"name": "control.ascent.k_r", "values": [0.0, 1.05]},
            {"name": "vehicle.mass_table[2].mass", "values": [5556.236865899342, 7000.0]},
        ],
        "misalignment": {"angle": 0.2, "unit": "deg", "stages": [1]},
    }
    a = running.run_serial(config.from_dict(d))
    d["campaign"]["engine"] = "rust"
    b = running.run_serial(config.from_dict(d))
    assert {r["status"] for r in a} == {"ok", "discard", "error"}
    assert_same_result_columns(a, b)
    # a zero bias changes nothing either (both engines add it at every step)
    d.pop("misalignment")
    a0 = running.run_serial(config.from_dict({**d, "campaign": {**d["campaign"], "engine": "fmpy"}}))
    assert_same_result_columns(a0, running.run_serial(config.from_dict(d)))
    assert a0[2]["orbit.perigee_altitude"] != a[2]["orbit.perigee_altitude"]  # the bias did act


def test_rust_engine_command_line_and_missing_binary(runner, tmp_path, monkeypatch):
    f = tmp_path / "c.toml"
    f.write_text(
        '[campaign]\nruns = 2\nseed = 3\nstop_time = 5.0\n\n[[parameter]]\nname = "initial.azimuth"\n'
        'distribution = "normal"\nstd = 0.001\n'
    )
    tool = ROOT / "campaign" / "run_campaign.py"
    r = subprocess.run(
        [sys.executable, str(tool), str(f), "--serial", "--engine", "rust", "--out", str(tmp_path / "o"), "--no-plots"],
        capture_output=True,
        text=True,
    )
    assert r.returncode == 0, r.stderr
    assert "runs 2, ok 2, failed 0" in r.stdout and "engine rust" in r.stdout
    assert json.loads((tmp_path / "o" / "summary.json").read_text())["engine"] == "rust"
    r = subprocess.run([sys.executable, str(tool), str(f), "--serial", "--engine", "c"], capture_output=True, text=True)
    assert r.returncode == 2 and "engine must be one of fmpy, rust, not 'c'" in r.stderr
    # without the binary a run is a row with a status, not an exception
    monkeypatch.setattr(engine_rust, "RUNNER", Path("no") / "such-runner")
    camp = config.from_dict({"campaign": {"runs": 1, "seed": 1, "stop_time": 1.0, "engine": "rust"}})
    row = running.run_serial(camp)[0]
    assert row["status"] == "exception" and "cargo build --release -p mission-runner" in row["message"]


def test_a_freed_campaign_instance_leaves_fmpys_logging_working(fmu_paths):
    """Regression: the campaign's instances used fmpy.logging.addLoggerProxy, whose native
    proxy keeps one Python logger per process in a global; once the instance was freed, the
    next FMU that logged through fmpy's default callbacks (here simulate_fmu of the plant
    alone, which tumbles and logs its Discard) called a dangling pointer and the process
    died with a segmentation fault. In a child process, so that a regression fails this
    test instead of killing the test run."""
    script = f"""
import gc
from campaign.engine_fmpy import Instance
from fmpy import simulate_fmu
inst = Instance({str(fmu_paths["LauncherPlant"])!r}, "plant")
inst.close()
del inst
gc.collect()
r = simulate_fmu({str(fmu_paths["LauncherPlant"])!r}, stop_time=20.0, step_size=0.01, output=["altitude"])
print("stopped at", r["time"][-1])
"""
    p = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, f"exit {p.returncode}: {p.stderr[-2000:]}"
    assert "stopped at" in p.stdout


def test_misalignment_acts_only_in_its_stages(runner):
    """The bias of [misalignment] stages = [...] is added while the plant's stage is one of them
    and only then: by t = 100 s (stage 2 flies from about 75 s, stage 3 is not reached) a bias of
    stage 3 leaves the flight bit for bit as a zero one, a bias of stage 2 changes it; the rust
    engine gives the same rows."""

    def fly(stages, angle, engine="fmpy"):
        d = {
            "campaign": {
                "name": "stages",
                "runs": 1,
                "seed": 5,
                "stop_time": 100.0,
                "engine": engine,
                "outputs": ["stage", "altitude"],
            },
            "misalignment": {"angle": angle, "unit": "deg", "stages": stages},
        }
        return running.run_serial(config.from_dict(d))

    result = [*RESULT_COLUMNS_COMPARED, "out:stage", "out:altitude"]
    s3, s3_zero = fly([3], 0.2), fly([3], 0.0)
    assert s3[0]["out:stage"] == 2 and s3[0]["status"] == "ok", s3[0]
    assert [s3[0][k] for k in result] == [s3_zero[0][k] for k in result]
    s2, s2_zero = fly([2], 0.2), fly([2], 0.0)
    assert s2[0]["orbit.perigee_altitude"] != s2_zero[0]["orbit.perigee_altitude"]
    assert s2[0]["max_abs_beta"] != s2_zero[0]["max_abs_beta"]
    assert_same_result_columns(s2, fly([2], 0.2, engine="rust"))


RESULT_COLUMNS_COMPARED = [
    "end",
    "t_end",
    "phase",
    "orbit.perigee_altitude",
    "orbit.apogee_altitude",
    "orbit.inclination",
    "orbit.eccentricity",
    "propellant_remaining",
    "mass",
    "max_dynamic_pressure",
    "max_abs_alpha",
    "max_abs_beta",
]
