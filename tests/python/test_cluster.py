"""Campaigns on a real dask cluster whose workers share nothing with the client (issue 20).

A `dask scheduler --host 127.0.0.1` and `dask worker tcp://127.0.0.1:PORT --nworkers 2`
processes on the loopback address, the scheduler and the workers run as another user (a
system user, created when missing) from a directory of their own, in a venv of their own (the pinned fmpy, numpy
and dask/distributed of pyproject.toml and nothing of the project, on the system interpreter,
cached under /var/tmp by the pins' hash), while the project's folder is made unreadable to
them (checked; its mode restored after). Then:

- the reference dispersion, 16 runs, with each engine through `run_campaign.py --scheduler`,
  gives the rows of a `--serial` run bit for bit (wall time aside): the code, the FMUs and the
  mission-runner binary reached the workers as data (each file once per worker process);
- a worker process killed in the middle of a run is replaced by its nanny and the run flown
  again: the same row; a run that kills every worker that tries it (4 times, the scheduler's
  allowed-failures + 1) is a row of status exception (KilledWorker) and the campaign goes on;
- a runner the workers cannot execute is refused before any run is submitted, with an error
  that names the worker, its platform and what the runner was built for.

Every process the test starts is in its own process group, stopped by the fixtures'
finalizers (SIGTERM, then SIGKILL), also when a test fails. Needs root (useradd, chmod, the
workers' user); `CLUSTER_RUNS=48 pytest -s tests/python/test_cluster.py` measures the
cluster's throughput (campaign/README.md)."""

import hashlib
import json
import math
import os
import pwd
import shutil
import signal
import stat
import subprocess
import sys
import tempfile
import time
import tomllib
import zipfile
from pathlib import Path

import cloudpickle
import pytest
from distributed.diagnostics.plugin import WorkerPlugin

from campaign import config, engine_rust, running, shipping

ROOT = Path(__file__).resolve().parents[2]
USER = "microlauncher-worker"
VENVS = Path("/var/tmp/microlauncher-cluster-venv")
RUNS = int(os.environ.get("CLUSTER_RUNS", "16"))
EXAMPLE = ROOT / "campaign" / "examples" / "reference_dispersion.toml"

pytestmark = pytest.mark.skipif(
    not hasattr(os, "geteuid") or os.geteuid() != 0, reason="needs root: it creates the workers' user and venv"
)
# the functions run in the workers (client.run) travel by value: the workers cannot import this file
cloudpickle.register_pickle_by_value(sys.modules[__name__])


def _as_worker(pw, cmd, **kw):
    return subprocess.run(
        cmd, user=pw.pw_uid, group=pw.pw_gid, extra_groups=[], capture_output=True, text=True, cwd="/", **kw
    )


@pytest.fixture(scope="module")
def worker_user():
    try:
        return pwd.getpwnam(USER)
    except KeyError:
        subprocess.run(
            ["useradd", "--system", "--no-create-home", "--home-dir", "/nonexistent", "--shell", "/usr/sbin/nologin"]
            + [USER],
            check=True,
        )
        return pwd.getpwnam(USER)


def _interpreter(pw):
    """A Python of the client's minor version (functions travel pickled by value) with venv
    and ensurepip outside /root (the project's pyenv interpreter is not readable by others);
    Debian's python3-venv is installed when it is missing."""
    minor = f"{sys.version_info[0]}.{sys.version_info[1]}"
    check = f"import sys, venv, ensurepip; print('%d.%d' % sys.version_info[:2] == {minor!r})"
    for attempt in range(2):
        for exe in (f"/usr/bin/python{minor}", "/usr/bin/python3"):
            if os.access(exe, os.X_OK):
                p = _as_worker(pw, [exe, "-c", check])
                if p.returncode == 0 and p.stdout.strip() == "True":
                    return exe
        if attempt == 0 and shutil.which("apt-get"):
            subprocess.run(["apt-get", "update", "-q"], check=False)
            subprocess.run(["apt-get", "install", "-y", "-q", "python3-venv"], check=False)
    pytest.fail(f"no /usr/bin/python{minor} with venv and ensurepip that the workers' user can run")


@pytest.fixture(scope="module")
def worker_venv(worker_user):
    """The workers' venv: pyproject.toml's dependencies and its campaign extra, pinned, not the
    project; made once per (pins, interpreter) and reused."""
    exe = _interpreter(worker_user)
    py = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    pins = sorted(set(py["dependencies"] + py["optional-dependencies"]["campaign"]))
    version = subprocess.run([exe, "--version"], capture_output=True, text=True, check=True).stdout.strip()
    key = hashlib.sha256("\n".join([exe, version, *pins]).encode()).hexdigest()[:16]
    venv = VENVS / key
    stamp = venv / ".complete"
    t0 = time.perf_counter()
    if not stamp.is_file():
        shutil.rmtree(venv, ignore_errors=True)
        VENVS.mkdir(parents=True, exist_ok=True)
        VENVS.chmod(0o755)
        subprocess.run([exe, "-m", "venv", str(venv)], check=True)
        subprocess.run(
            [str(venv / "bin/python"), "-m", "pip", "install", "--disable-pip-version-check", "-q", *pins], check=True
        )
        subprocess.run(["chmod", "-R", "a+rX", str(venv)], check=True)
        stamp.write_text("\n".join(pins) + "\n")
    print(f"\nworkers' venv {venv} ({version}): {time.perf_counter() - t0:.1f} s", file=sys.stderr)
    return venv


@pytest.fixture(scope="module")
def private_project(worker_user):
    """The project's folder unreadable to the workers' user for the module (mode restored)."""
    mode = stat.S_IMODE(ROOT.stat().st_mode)
    ROOT.chmod(0o700)
    try:
        for path in (ROOT, ROOT / "dist" / "LauncherPlant.fmu", engine_rust.runner_path(), ROOT / "campaign"):
            p = _as_worker(worker_user, ["/bin/ls", "-l", str(path)])
            assert p.returncode != 0 and "Permission denied" in p.stderr, (path, p.stdout, p.stderr)
        yield ROOT
    finally:
        ROOT.chmod(mode)


def _stop(proc, name):
    if proc.poll() is None:
        for sig, wait in ((signal.SIGTERM, 15), (signal.SIGKILL, 5)):
            try:
                os.killpg(proc.pid, sig)
            except ProcessLookupError:
                break
            try:
                proc.wait(wait)
                break
            except subprocess.TimeoutExpired:
                continue
    else:  # the leader is gone: its group (the nanny's workers) may not be
        try:
            os.killpg(proc.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass


@pytest.fixture(scope="module")
def cluster(request, worker_user, worker_venv, private_project):
    """(scheduler address, the workers' directory): a scheduler and two worker processes under
    one nanny each, all in the workers' venv, as the workers' user."""
    logs = Path(tempfile.mkdtemp(prefix="microlauncher-cluster-logs-"))
    wdir = Path(tempfile.mkdtemp(prefix="microlauncher-worker-"))
    os.chown(wdir, worker_user.pw_uid, worker_user.pw_gid)
    request.addfinalizer(lambda: shutil.rmtree(wdir, ignore_errors=True))
    sched_file = wdir / "scheduler.json"
    env = {
        "PATH": f"{worker_venv}/bin:/usr/bin:/bin",
        "HOME": str(wdir),
        "TMPDIR": str(wdir),
        "LANG": "C.UTF-8",
        "DASK_DISTRIBUTED__WORKER__PROFILE__ENABLED": "False",
    }
    # the scheduler too runs in the workers' venv, as their user: it needs distributed only
    sched = subprocess.Popen(
        [worker_venv / "bin/dask", "scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard"]
        + ["--scheduler-file", str(sched_file)],
        stdout=open(logs / "scheduler.log", "w"),
        stderr=subprocess.STDOUT,
        user=worker_user.pw_uid,
        group=worker_user.pw_gid,
        extra_groups=[],
        cwd=wdir,
        env=env,
        start_new_session=True,
    )
    request.addfinalizer(lambda: _stop(sched, "scheduler"))
    t0 = time.perf_counter()
    while not sched_file.is_file():
        assert sched.poll() is None, (logs / "scheduler.log").read_text()
        assert time.perf_counter() - t0 < 60, "no scheduler after 60 s"
        time.sleep(0.2)
    time.sleep(0.2)
    address = json.loads(sched_file.read_text())["address"]
    assert address.startswith("tcp://127.0.0.1:"), address
    workers = subprocess.Popen(
        [worker_venv / "bin/dask", "worker", address, "--nworkers", "2", "--nthreads", "1", "--host", "127.0.0.1"]
        + ["--no-dashboard", "--local-directory", str(wdir)],
        stdout=open(logs / "workers.log", "w"),
        stderr=subprocess.STDOUT,
        user=worker_user.pw_uid,
        group=worker_user.pw_gid,
        extra_groups=[],
        cwd=wdir,
        env=env,
        start_new_session=True,
    )
    request.addfinalizer(lambda: _stop(workers, "workers"))
    from distributed import Client

    with Client(address, timeout=60) as c:
        try:
            c.wait_for_workers(2, timeout=90)
        except TimeoutError:
            pytest.fail("2 workers did not join in 90 s: " + (logs / "workers.log").read_text()[-3000:])
    print(f"cluster {address} up in {time.perf_counter() - t0:.1f} s", file=sys.stderr)
    yield address, wdir
    shutil.rmtree(logs, ignore_errors=True)


def _campaign(out, *args):
    p = subprocess.run(
        [sys.executable, ROOT / "campaign/run_campaign.py", EXAMPLE, "--runs", str(RUNS), "--out", out]
        + ["--no-plots", "--no-progress", *args],
        capture_output=True,
        text=True,
        cwd=ROOT,
    )
    assert p.returncode == 0, p.stderr[-3000:]
    rows = [json.loads(x) for x in (Path(out) / "runs.partial.jsonl").read_text().splitlines()]
    summary = json.loads((Path(out) / "summary.json").read_text())
    return sorted(rows, key=lambda r: r["index"]), summary


def _bits(rows):
    """The rows as JSON without their wall time: floats by repr, so equal text is equal bits."""
    return [json.dumps({k: v for k, v in r.items() if k != "wall_time"}, sort_keys=True) for r in rows]


@pytest.mark.parametrize("engine", ["fmpy", "rust"])
def test_cluster_rows_equal_serial(cluster, engine, tmp_path):
    address, wdir = cluster
    rows, s = _campaign(tmp_path / "cluster", "--engine", engine, "--scheduler", address)
    serial, s_serial = _campaign(tmp_path / "serial", "--engine", engine, "--serial")
    assert [r["index"] for r in rows] == list(range(RUNS))
    assert all(r["status"] == "ok" for r in rows), [(r["status"], r["message"]) for r in rows]
    assert s["workers"] == 2 and s["engine"] == engine
    assert _bits(rows) == _bits(serial)
    assert len({r["orbit.perigee_altitude"] for r in rows}) == RUNS  # the dispersions are applied
    # the files arrived as data, each written once into each worker process's local directory
    # (2 processes, none restarted yet), named after its hash
    sent = [p.name.split("-", 1)[1] for p in wdir.glob("dask-scratch-space/worker-*/*-*") if p.is_file()]
    want = ["AttitudeController.fmu", "LauncherPlant.fmu"] + (["mission-runner"] if engine == "rust" else [])
    assert sorted(n for n in sent if not n.startswith("microlauncher")) == sorted(want * 2), sent
    print(
        f"\n{engine}: {RUNS} runs, cluster of 2 workers {s['missions_per_s']:.3f} missions/s "
        f"(wall {s['wall_time_s']:.1f} s, mean run {s['mean_run_time_s']:.3f} s), serial "
        f"{s_serial['missions_per_s']:.3f} missions/s",
        file=sys.stderr,
    )


class _KillOnRun(WorkerPlugin):
    """In every worker, also the ones that join later: the worker process dies (os._exit) when
    it starts executing run `index`, every time, or only the first time with a marker file
    (written by the process that dies). No campaign code knows of it: the campaign has no
    test hooks."""

    name = "kill-on-run"

    def __init__(self, always, once, marker):
        self.always, self.once, self.marker = always, once, marker

    def transition(self, key, start, finish, **kwargs):
        if finish != "executing" or not str(key).startswith("run-"):
            return
        index = int(str(key).rsplit("-", 1)[1])
        if index == self.once and not Path(self.marker).exists():
            Path(self.marker).write_text(f"killed worker pid {os.getpid()} on run {index}\n")
            os._exit(13)
        if index == self.always:
            with open(f"{self.marker}.always", "a") as f:
                f.write(f"{os.getpid()}\n")
            os._exit(13)


def test_workers_killed_mid_run_are_replaced_their_runs_flown_again_or_rows(cluster):
    from distributed import Client

    address, wdir = cluster
    camp = config.load(EXAMPLE, overrides={"campaign": {"runs": RUNS, "engine": "rust"}})
    marker = wdir / "killed"
    t0 = time.perf_counter()
    with Client(address, timeout=60) as client:
        shipped = shipping.ship(client, camp)
        before = set(client.run(os.getpid).values())
        client.register_plugin(_KillOnRun(always=9, once=5, marker=str(marker)))
        try:
            rows = running.run_dask(camp, client, shipped=shipped)
        finally:
            client.unregister_worker_plugin(_KillOnRun.name)
        client.wait_for_workers(2, timeout=60)
        after = set(client.run(os.getpid).values())
    wall = time.perf_counter() - t0
    deaths = Path(f"{marker}.always").read_text().split()
    assert marker.is_file(), "run 5 did not kill its worker"
    # run 9 killed every worker that tried it: the scheduler's allowed-failures (3) + 1
    assert len(deaths) == 4 and len(set(deaths)) == 4, deaths
    assert len(before) == len(after) == 2 and not before & after, (before, after)  # all replaced
    assert [r["index"] for r in rows] == list(range(RUNS))
    serial = running.run_serial(camp)
    # run 5 was flown again: its row as the serial one; run 9 is a row of status exception
    assert _bits(rows[:9] + rows[10:]) == _bits(serial[:9] + serial[10:])
    r9 = rows[9]
    assert r9["status"] == "exception" and r9["message"].startswith("KilledWorker: "), r9
    assert "all those workers died" in r9["message"], r9["message"]
    assert {k: r9[k] for k in ("index", "point", "misalignment.angle")} == {
        k: serial[9][k] for k in ("index", "point", "misalignment.angle")
    }
    assert math.isnan(r9["wall_time"]) and math.isnan(r9["orbit.perigee_altitude"])
    print(f"\n{RUNS} runs with 5 worker deaths: {wall:.1f} s", file=sys.stderr)


def _run_keys(dask_scheduler):
    return [str(k) for k in dask_scheduler.tasks if str(k).startswith("run-")]


def test_a_runner_the_workers_cannot_execute_is_refused_before_any_run(cluster, tmp_path):
    from distributed import Client

    address, _ = cluster
    # the header of an aarch64 executable: this x86_64 worker cannot execute it
    fake = tmp_path / "mission-runner"
    fake.write_bytes(b"\x7fELF\x02\x01\x01" + bytes(9) + (2).to_bytes(2, "little") + (0xB7).to_bytes(2, "little"))
    camp = config.load(EXAMPLE, overrides={"campaign": {"runs": 4, "engine": "rust"}})
    with Client(address, timeout=60) as client:
        workers = list(client.scheduler_info()["workers"])
        with pytest.raises(shipping.ClusterError) as e:
            shipping.ship(client, camp, runner=fake)
        assert client.run_on_scheduler(_run_keys) == []
    msg = str(e.value)
    assert "nothing was submitted" in msg
    for w in workers:
        assert f"worker {w} (" in msg, msg
    assert msg.count("lacks a platform that runs mission-runner (OSError: [Errno 8] Exec format error") == 2, msg
    assert "the runner was built for ELF 64-bit aarch64" in msg, msg


def test_fmus_without_binaries_for_the_workers_platform_are_refused_before_any_run(cluster, tmp_path):
    from distributed import Client

    address, _ = cluster
    camp = config.load(EXAMPLE, overrides={"campaign": {"runs": 4}})
    # the plant with its binaries under darwin64 only: these linux64 workers cannot load it
    fake = tmp_path / "LauncherPlant.fmu"
    with zipfile.ZipFile(camp.fmus["LauncherPlant"]) as src, zipfile.ZipFile(fake, "w") as dst:
        for item in src.infolist():
            dst.writestr(item.filename.replace("binaries/linux64/", "binaries/darwin64/"), src.read(item))
    camp.fmus["LauncherPlant"] = fake
    with Client(address, timeout=60) as client:
        with pytest.raises(shipping.ClusterError) as e:
            shipping.ship(client, camp)
        assert client.run_on_scheduler(_run_keys) == []
    msg = str(e.value)
    assert msg.count("lacks FMU binaries for its platform linux64 (LauncherPlant has darwin64)") == 2, msg
    assert "AttitudeController" not in msg, msg


def _code_in_worker():
    """(campaign._stamp.TOKEN or None, the zip campaign.shipping was imported from)."""
    import importlib

    code = importlib.import_module("campaign.shipping")
    try:
        token = importlib.import_module("campaign._stamp").TOKEN
    except ImportError:
        token = None
    return token, Path(code.__file__).parent.parent.name


def test_changed_campaign_code_replaces_the_code_the_workers_imported(cluster, monkeypatch):
    from distributed import Client

    address, _ = cluster
    real = shipping.package_zip
    token = f"{time.time_ns()}"

    def changed(d):  # the packages and one more module: other code, another zip
        z = real(d)
        with zipfile.ZipFile(z, "a") as f:
            f.writestr("campaign/_stamp.py", f"TOKEN = {token!r}\n")
        return z.rename(z.with_name(f"microlauncher_campaign_{token}.zip"))

    with Client(address, timeout=60) as client:
        shipping.upload_packages(client)
        with tempfile.TemporaryDirectory() as d:
            today = real(d).name
        assert set(client.run(_code_in_worker).values()) == {(None, today)}  # imported, this code
        monkeypatch.setattr(shipping, "package_zip", changed)
        shipping.upload_packages(client)
        assert set(client.run(_code_in_worker).values()) == {(token, f"microlauncher_campaign_{token}.zip")}
