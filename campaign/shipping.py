"""What a campaign on a remote scheduler sends to its workers, as data: nothing a worker uses
is a path on the client, so the workers need no shared disk and no copy of the project, only
the pinned Python packages (fmpy, numpy, dask/distributed; campaign/README.md "On a cluster").

- the `campaign` and `cosim` packages: one zip, `client.upload_file` (distributed registers it
  as a worker plugin: a worker that joins later, or that its nanny restarts, gets it too);
- the two FMU archives and, for the rust engine, the mission-runner binary:
  `client.scatter(..., broadcast=True)` once per campaign, passed to every run as futures; a
  worker process writes each file once into its local directory under the file's SHA-256
  (`materialize`), so every later run of that process finds it there;
- before any run is submitted, `check_workers` probes every worker (a task pinned to it):
  fmpy and numpy importable, and the binary runs there (`mission-runner --help`); a worker that
  lacks something makes `ClusterError` name the worker, its platform and what it lacks.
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
RUNNER_KEY = "mission-runner"  # the blob of the rust engine's binary (the FMUs: their model identifiers)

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


def package_zip(dest_dir) -> Path:
    """The campaign and cosim packages (their .py files) as one zip in dest_dir, named after
    its content (microlauncher_campaign_<sha256 prefix>.zip: a worker process restarted with
    an older zip on its path still finds the new one under another name)."""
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


def upload_packages(client):
    """Uploads the campaign and cosim packages to every worker (and to later ones)."""
    with tempfile.TemporaryDirectory(prefix="campaign-pkg-") as d:
        client.upload_file(str(package_zip(d)), load=True)


def cache_dir() -> Path:
    """Where a worker process keeps the files it was sent: its dask local directory (a plain
    process: a per-user temporary directory)."""
    try:
        from distributed import get_worker

        base = Path(get_worker().local_directory)
    except (ImportError, ValueError):
        base = Path(tempfile.gettempdir()) / f"microlauncher-campaign-{os.getuid()}"
    d = base / "microlauncher-files"
    d.mkdir(parents=True, exist_ok=True)
    return d


def materialize(blobs: dict) -> dict:
    """{key: (file name, bytes)} -> {key: path}: each file written once into cache_dir() under
    its content hash (the runner made executable); a file already there is not written again."""
    d = cache_dir()
    paths = {}
    for key, (name, data) in blobs.items():
        p = d / hashlib.sha256(data).hexdigest()[:16] / name
        if not p.is_file():
            p.parent.mkdir(exist_ok=True)
            tmp = p.with_name(f".{name}.{os.getpid()}.part")
            tmp.write_bytes(data)
            if key == RUNNER_KEY:
                tmp.chmod(tmp.stat().st_mode | stat.S_IXUSR | stat.S_IXGRP | stat.S_IXOTH)
            tmp.replace(p)
        paths[key] = str(p)
    return paths


def fly_shipped(job, blobs):
    """Worker side of a run on a remote scheduler: the job with the sent files' local paths."""
    from campaign.engines import fly

    paths = materialize(blobs)
    job = {**job, "fmus": {k: paths[k] for k in job["fmus"]}}
    if RUNNER_KEY in paths:
        job["runner"] = paths[RUNNER_KEY]
    return fly(job)


def probe(blobs):
    """On one worker: its platform, whether it imports fmpy and numpy, and whether the sent
    runner (if any) runs there; never raises (a dict of what it found)."""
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
    try:
        paths = materialize(blobs)
    except Exception as e:
        found["lacks"].append(f"a writable local directory for the sent files ({type(e).__name__}: {e})")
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
    can fly it; returns the blobs (futures) to pass to fly_shipped. `runner`: the binary for
    the rust engine (default engine_rust.runner_path()). Raises ClusterError before any run is
    submitted when a worker lacks something (or there is no worker)."""
    from campaign import engine_rust

    workers = list(client.scheduler_info()["workers"])
    if not workers:
        client.wait_for_workers(1, timeout=timeout)
        workers = list(client.scheduler_info()["workers"])
    upload_packages(client)
    files = {k: (Path(v).name, Path(v).read_bytes()) for k, v in camp.fmus.items()}
    built_for = None
    if camp.engine == "rust":
        exe = Path(runner) if runner is not None else engine_rust.runner_path()
        data = exe.read_bytes()
        built_for = binary_platform(data)
        files[RUNNER_KEY] = (exe.name, data)
    # the data's keys carry its hash: a cluster that holds an older FMU under its identifier
    # still gets this one
    keyed = {f"{k}-{hashlib.sha256(v[1]).hexdigest()[:16]}": v for k, v in files.items()}
    futs = client.scatter(keyed, broadcast=True)
    blobs = {k: futs[key] for k, key in zip(files, keyed, strict=True)}
    probes = [client.submit(probe, blobs, workers=[w], allow_other_workers=False, pure=False) for w in workers]
    problems = []
    for w, res in zip(workers, client.gather(probes), strict=True):
        for lack in res["lacks"]:
            what = f"worker {w} ({res['host']}, {res['platform']}, {res['libc']}, Python {res['python']})"
            built = f"; the runner was built for {built_for}" if built_for and "mission-runner" in lack else ""
            problems.append(f"{what} lacks {lack}{built}")
    if problems:
        raise ClusterError(
            "the campaign cannot run on this cluster (nothing was submitted):\n  " + "\n  ".join(problems)
        )
    return blobs
