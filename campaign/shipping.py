"""What a campaign on a remote scheduler sends to its workers, as data: nothing a worker uses
is a path on the client, so the workers need no shared disk and no copy of the project, only
the pinned Python packages (fmpy, numpy, dask/distributed; campaign/README.md "On a cluster").

Every file goes as a `distributed.diagnostics.plugin.UploadFile` worker plugin, registered on
the scheduler under a name that carries the file's SHA-256: every worker writes it once into
its local directory, and so does every worker that joins later or that its nanny restarts
after a crash (a `client.scatter`ed copy would be lost with the last worker holding it). A
file already registered under its hash is not sent again. The files:

- the `campaign` and `cosim` packages: one zip, imported by the workers (on their sys.path),
  and sent to the scheduler as well (a SchedulerUploadFile plugin: the scheduler unpickles
  the tasks, whose functions are campaign.shipping's);
- the two FMU archives and, for the rust engine, the mission-runner binary (made executable
  by the worker at its first run).

Before any run is submitted, `ship` probes every worker (a task pinned to it): fmpy
and numpy importable, the FMUs have binaries for its platform (fmpy.platform), the files are
there and the binary runs (`mission-runner --help`); a worker
that lacks something makes `ClusterError` name the worker, its platform and what it lacks.
"""

from __future__ import annotations

import hashlib
import importlib
import os
import platform
import socket
import stat
import subprocess
import tempfile
import zipfile
from pathlib import Path

PACKAGES = ("campaign", "cosim")  # the project's Python code a worker imports
NEEDED = ("fmpy", "numpy")  # the Python packages a worker must have besides distributed
RUNNER_KEY = "mission-runner"  # the key of the rust engine's binary among the files (the FMUs: their identifiers)

_ELF_MACHINES = {0x03: "x86", 0x28: "arm", 0x3E: "x86_64", 0xB7: "aarch64", 0xF3: "riscv", 0x15: "ppc64"}


class ClusterError(RuntimeError):
    """A worker cannot fly the campaign's runs (found before any run is submitted)."""


def binary_platform(data: bytes) -> str:
    """What an executable was built for, from its header: "ELF 64-bit x86_64", or what it is not."""
    if data[:4] != b"\x7fELF":
        return "not an ELF executable (first bytes " + data[:4].hex() + ")"
    bits = {1: "32-bit", 2: "64-bit"}.get(data[4], f"class {data[4]}")
    order = "little" if data[5] == 1 else "big"
    machine = int.from_bytes(data[18:20], order)
    return f"ELF {bits} {_ELF_MACHINES.get(machine, f'machine 0x{machine:x}')}"


def fmu_binaries(path) -> set:
    """The FMI platforms an FMU archive has binaries for ({"linux64"})."""
    with zipfile.ZipFile(path) as z:
        return {n.split("/")[1] for n in z.namelist() if n.startswith("binaries/") and n.count("/") >= 2}


def package_zip(dest_dir) -> Path:
    """The campaign and cosim packages (their .py files) as one zip in dest_dir, named after
    its content (microlauncher_campaign_<sha256 prefix>.zip): changed code is another file
    and another plugin, never a rewrite of a zip a worker has on its sys.path."""
    root = Path(__file__).resolve().parents[1]
    files = [(py, f"{pkg}/{py.name}") for pkg in PACKAGES for py in sorted((root / pkg).glob("*.py"))]
    h = hashlib.sha256()
    for py, arc in files:
        h.update(arc.encode() + b"\0" + py.read_bytes() + b"\0")
    z = Path(dest_dir) / f"microlauncher_campaign_{h.hexdigest()[:12]}.zip"
    with zipfile.ZipFile(z, "w", zipfile.ZIP_DEFLATED) as f:
        for py, arc in files:
            f.write(py, arc)
    return z


def upload(client, path, name):
    """Sends the file `path` to every worker (now and later) as `name` in its local directory,
    unless a plugin of that name (the content's hash is in it) is already registered; True
    when it was sent."""
    from distributed.diagnostics.plugin import SchedulerUploadFile, UploadFile

    plugin = f"microlauncher-upload-{name}"
    # a lambda travels by value (the scheduler may not have this package yet)
    if plugin in client.run_on_scheduler(lambda dask_scheduler: list(dask_scheduler.worker_plugins)):
        return False
    code = name.endswith(".zip")
    with tempfile.TemporaryDirectory(prefix="campaign-upload-") as d:
        link = Path(d) / name  # UploadFile names the file after the path's basename
        link.symlink_to(Path(path).resolve())
        if code:  # the scheduler unpickles the tasks: it imports campaign.shipping too
            client.register_plugin(SchedulerUploadFile(str(link), load=True), name=plugin)
        client.register_plugin(UploadFile(str(link), load=code), name=plugin)
    return True


def _forgetter():
    """A function that drops the campaign and cosim modules from a worker's sys.modules (the
    next run imports them from the newest zip, first on sys.path). Made here as a closure so
    that it travels by value: the worker's own copy of this module may be the old one."""

    def forget(packages=PACKAGES):
        import sys

        gone = [m for m in sys.modules if m.split(".")[0] in packages]
        for m in gone:
            del sys.modules[m]
        return len(gone)

    return forget


def upload_packages(client):
    """Sends the campaign and cosim packages to every worker (they import them from the zip).
    When this code is new to the scheduler, the workers forget the modules they imported
    before (an older campaign's code), so that every run and the probe use this one."""
    with tempfile.TemporaryDirectory(prefix="campaign-pkg-") as d:
        z = package_zip(d)
        if upload(client, z, z.name):
            client.run(_forgetter())
            client.run_on_scheduler(_forgetter())


def local_paths(names: dict) -> dict:
    """In a worker: {key: file name} -> {key: path in the worker's local directory}; the runner
    made executable (UploadFile writes plain files)."""
    from distributed import get_worker

    d = Path(get_worker().local_directory)
    paths = {k: d / n for k, n in names.items()}
    exe = paths.get(RUNNER_KEY)
    if exe is not None and exe.is_file() and not os.access(exe, os.X_OK):
        exe.chmod(exe.stat().st_mode | stat.S_IXUSR | stat.S_IXGRP | stat.S_IXOTH)
    return {k: str(p) for k, p in paths.items()}


def fly_shipped(job, names):
    """Worker side of a run on a remote scheduler: the job with the sent files' local paths."""
    from campaign.engines import fly

    paths = local_paths(names)
    job = {**job, "fmus": {k: paths[k] for k in job["fmus"]}}
    if RUNNER_KEY in paths:
        job["runner"] = paths[RUNNER_KEY]
    return fly(job)


def probe(names):
    """On one worker: its platform, whether it imports fmpy and numpy, has the sent files and
    runs the sent runner (if any); never raises (a dict of what it found)."""
    found = {
        "host": socket.gethostname(),
        "platform": f"{platform.system()} {platform.machine()}",
        "libc": " ".join(platform.libc_ver()).strip() or "unknown libc",
        "python": platform.python_version(),
        "versions": {},
        "lacks": [],
    }
    for mod in NEEDED:
        try:
            found["versions"][mod] = importlib.import_module(mod).__version__
        except Exception as e:
            found["lacks"].append(f"the Python package {mod} ({type(e).__name__}: {e})")
    found["fmi_platform"] = importlib.import_module("fmpy").platform if "fmpy" in found["versions"] else None
    try:
        paths = local_paths(names)
    except Exception as e:
        found["lacks"].append(f"its local directory ({type(e).__name__}: {e})")
        return found
    missing = [p for p in paths.values() if not Path(p).is_file()]
    if missing:
        found["lacks"].append("the sent files " + ", ".join(missing))
        return found
    exe = paths.get(RUNNER_KEY)
    if exe is not None:
        try:
            p = subprocess.run([exe, "--help"], capture_output=True, text=True, timeout=60)
            if p.returncode != 0:
                err = " | ".join(p.stderr.strip().splitlines())[-600:]
                found["lacks"].append(f"what mission-runner needs to start: it exited with {p.returncode}: {err}")
        except (OSError, subprocess.SubprocessError) as e:
            found["lacks"].append(f"a platform that runs mission-runner ({type(e).__name__}: {e})")
    return found


def ship(client, camp, runner=None, timeout=120):
    """Sends a campaign's code and files to the workers of `client` and checks every worker
    can fly it; returns the {key: file name} to pass to fly_shipped. `runner`: the binary for
    the rust engine (default engine_rust.runner_path()). Raises ClusterError before any run is
    submitted when a worker lacks something (or no worker joins within `timeout` s)."""
    from campaign import engine_rust

    try:
        client.wait_for_workers(1, timeout=timeout)
    except TimeoutError as e:
        raise ClusterError(f"no worker joined the scheduler in {timeout} s (nothing was submitted)") from e
    workers = list(client.scheduler_info()["workers"])
    upload_packages(client)
    paths = {k: Path(v) for k, v in camp.fmus.items()}
    built_for = None
    if camp.engine == "rust":
        paths[RUNNER_KEY] = Path(runner) if runner is not None else engine_rust.runner_path()
        with open(paths[RUNNER_KEY], "rb") as f:
            built_for = binary_platform(f.read(64))
    fmu_platforms = {k: sorted(fmu_binaries(p)) for k, p in paths.items() if k != RUNNER_KEY}
    names = {}
    for k, p in paths.items():
        sha = hashlib.sha256(p.read_bytes()).hexdigest()[:16]
        names[k] = f"{sha}-{p.name}"
        upload(client, p, names[k])
    probes = [client.submit(probe, names, workers=[w], allow_other_workers=False, pure=False) for w in workers]
    problems = []
    for w, res in zip(workers, client.gather(probes), strict=True):
        lacks = list(res["lacks"])
        for k, have in fmu_platforms.items():
            if res["fmi_platform"] is not None and res["fmi_platform"] not in have:
                lacks.append(
                    f"FMU binaries for its platform {res['fmi_platform']} ({k} has {', '.join(have) or 'none'})"
                )
        for lack in lacks:
            what = f"worker {w} ({res['host']}, {res['platform']}, {res['libc']}, Python {res['python']})"
            built = f"; the runner was built for {built_for}" if built_for and "mission-runner" in lack else ""
            problems.append(f"{what} lacks {lack}{built}")
    if problems:
        raise ClusterError(
            "the campaign cannot run on this cluster (nothing was submitted):\n  " + "\n  ".join(problems)
        )
    return names
