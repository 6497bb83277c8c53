#!/usr/bin/env python3
"""Issue 6 benchmarks on the Python side, measured side by side in one run:

3. the reference mission driven from fmpy by cosim's Gauss-Seidel master (as
   tests/python/test_mission_fmpy.py flies it; the timed loop is the master itself, so its
   figures are the master's overhead as the campaign and the tests have it):
   the share of wall time spent inside the FMUs (every FMI C function call timed by a wrapper
   around fmpy's ctypes function pointers; the rest is the master: fmpy's Python wrappers,
   ctypes marshalling, the loop), and the same loop, same calls and same array lengths, over
   a do-nothing FMU built on the same FMI layer (crates/null-fmu): the floor any FMU has in fmpy;
4. the real-time factor of the whole mission (fmpy loop, and the main job: the Rust master
   target/release/mission-runner on the same FMUs) and the same figure for RocketPy
   (PyPI, pinned in pyproject.toml's bench extra) flying its example rocket (Calisto:
   thrust curve and drag given inline) on the same machine in the same script.

Usage: .venv/bin/python scripts/bench_fmpy.py [--reps N]
Needs the project venv with the bench extra (installed into it when RocketPy is missing:
pip install -e '.[bench]', about a minute, once), dist/*.fmu (./build-fmu is run when they
are missing), and builds crates/null-fmu.
Prints figures and ratios; asserts no timing.
"""

import argparse
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from cosim import FmpySlave, Link
from cosim.mission import REFERENCE_STEP_S, EndOfMission, pair

ROOT = Path(__file__).resolve().parents[1]
STEP = REFERENCE_STEP_S


def ensure_rocketpy():
    """RocketPy in this interpreter: installed from pyproject.toml's bench extra when missing."""
    try:
        import rocketpy  # noqa: F401
    except ImportError:
        if Path(sys.prefix).resolve() != (ROOT / ".venv").resolve():
            sys.exit(
                f"bench_fmpy: RocketPy is missing; run it with the project venv: {ROOT / '.venv/bin/python'} {__file__}"
            )
        print("installing pyproject.toml's bench extra (rocketpy) into .venv", file=sys.stderr)
        subprocess.run(
            [sys.executable, "-m", "pip", "install", "-q", "--disable-pip-version-check", "-e", f"{ROOT}[bench]"],
            check=True,
        )


def ensure_fmus():
    plant, ctrl = ROOT / "dist" / "LauncherPlant.fmu", ROOT / "dist" / "AttitudeController.fmu"
    if not (plant.exists() and ctrl.exists()):
        subprocess.run([str(ROOT / "build-fmu")], check=True)
    subprocess.run(
        ["cargo", "build", "--release", "-q", "-p", "null-fmu", "-p", "mission-runner"], cwd=ROOT, check=True
    )
    null_dir = Path(tempfile.mkdtemp(prefix="nullfmu-"))
    subprocess.run([str(ROOT / "target" / "release" / "null-fmu-dir"), str(null_dir)], check=True, capture_output=True)
    return plant, ctrl, null_dir


class Timed:
    """Stands in for one of fmpy's ctypes function pointers and accumulates the time spent
    in the C function (the FMU's code, plus the ctypes call itself)."""

    __slots__ = ("f", "argnames", "argtypes", "restype", "clock")

    def __init__(self, f, clock):
        self.f, self.argnames, self.argtypes, self.restype, self.clock = f, f.argnames, f.argtypes, f.restype, clock

    def __call__(self, *args):
        t0 = time.perf_counter_ns()
        r = self.f(*args)
        self.clock[0] += time.perf_counter_ns() - t0
        return r


def slave(path, name, clock=None):
    """An initialised FmpySlave; with `clock`, every FMI call from now on is timed into it."""
    s = FmpySlave(path, name)
    if clock is not None:
        s.fmu._functions = {k: Timed(f, clock) for k, f in s.fmu._functions.items()}
    s.initialize()
    return s


def fly_mission(plant_fmu, ctrl_fmu, timed, h=STEP):
    clock = [0]
    plant = slave(plant_fmu, "plant", clock if timed else None)
    ctrl = slave(ctrl_fmu, "controller", clock if timed else None)
    master = pair(plant, ctrl)
    until = EndOfMission(master, ctrl)
    clock[0] = 0
    w0, c0 = time.perf_counter(), time.process_time()
    end = master.run(h, max_steps=10**7, until=until)
    wall, cpu = time.perf_counter() - w0, time.process_time() - c0
    inside = clock[0] * 1e-9
    # the transfers' shape, for the same loop over the do-nothing FMU
    shape = [(tr.src is plant, tr.type, tr.n) for tr in master.transfers]
    for s in (plant, ctrl):
        s.free()
    return dict(t=end.t, steps=end.steps, wall=wall, cpu=cpu, inside=inside, shape=shape)


def fly_null(null_dir, shape, steps, timed, h=STEP):
    """The same master, the same transfers (same types and lengths), the same probe and the
    same number of steps, over two NullFmu instances (out.<type>[i] -> in.<type>[i])."""
    clock = [0]
    a = slave(null_dir, "null-plant", clock if timed else None)
    b = slave(null_dir, "null-controller", clock if timed else None)
    prefix = {"Real": "real", "Integer": "int", "Boolean": "bool"}
    links = []
    for from_plant, ty, n in shape:
        src, dst = (a, b) if from_plant else (b, a)
        links += [
            Link(src, src.variables[f"out.{prefix[ty]}[{i + 1}]"], dst, dst.variables[f"in.{prefix[ty]}[{i + 1}]"])
            for i in range(n)
        ]
    master = pair(a, b, links=links)
    until = EndOfMission(master, b, variable="out.int[4]")
    clock[0] = 0
    w0 = time.perf_counter()
    end = master.run(h, max_steps=steps, until=until)
    wall = time.perf_counter() - w0
    inside = clock[0] * 1e-9
    for s in (a, b):
        s.free()
    return dict(t=end.t, steps=end.steps, wall=wall, inside=inside)


def main_job(plant_fmu, ctrl_fmu):
    """The Rust master (the main job) on the same FMUs: its own stepping-loop wall time."""
    import resource

    out = Path(tempfile.mkdtemp(prefix="bench-runner-"))
    ru0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    r = subprocess.run(
        [
            str(ROOT / "target" / "release" / "mission-runner"),
            "--plant",
            str(plant_fmu),
            "--controller",
            str(ctrl_fmu),
            "--coast",
            "0",
            "--quiet",
            "--out",
            str(out),
        ],
        check=True,
        capture_output=True,
        text=True,
    )
    ru1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    process_cpu = (ru1.ru_utime - ru0.ru_utime) + (ru1.ru_stime - ru0.ru_stime)
    line = next(ln for ln in r.stdout.splitlines() if ln.startswith("Wall time"))
    wall = float(line.split()[2])
    shutil.rmtree(out, ignore_errors=True)
    return wall, process_cpu


def rocketpy_flight():
    """RocketPy's example rocket (Calisto with a Cesaroni M1670-like motor; thrust curve and drag
    inline, standard atmosphere, no download), flown from the rail to the ground (no parachutes).
    Returns (wall seconds of the simulation, simulated seconds)."""
    from rocketpy import Environment, Flight, Rocket, SolidMotor

    env = Environment(latitude=32.990254, longitude=-106.974998, elevation=1400)
    env.set_atmospheric_model(type="standard_atmosphere")
    thrust = [
        [0.0, 0.0],
        [0.055, 100.0],
        [0.092, 1500.0],
        [0.1, 2000.0],
        [0.15, 2200.0],
        [0.2, 1800.0],
        [0.5, 1950.0],
        [1.0, 2034.0],
        [1.5, 2000.0],
        [2.0, 1900.0],
        [2.5, 1760.0],
        [2.9, 1700.0],
        [3.0, 1650.0],
        [3.3, 530.0],
        [3.4, 350.0],
        [3.9, 0.0],
    ]
    motor = SolidMotor(
        thrust_source=thrust,
        dry_mass=1.815,
        dry_inertia=(0.125, 0.125, 0.002),
        nozzle_radius=33 / 1000,
        grain_number=5,
        grain_density=1815,
        grain_outer_radius=33 / 1000,
        grain_initial_inner_radius=15 / 1000,
        grain_initial_height=120 / 1000,
        grain_separation=5 / 1000,
        grains_center_of_mass_position=0.397,
        center_of_dry_mass_position=0.317,
        nozzle_position=0,
        burn_time=3.9,
        throat_radius=11 / 1000,
        coordinate_system_orientation="nozzle_to_combustion_chamber",
    )
    drag = [[0.0, 0.45], [0.3, 0.43], [0.6, 0.45], [0.9, 0.55], [1.1, 0.6], [1.5, 0.5], [2.0, 0.42]]
    calisto = Rocket(
        radius=127 / 2000,
        mass=14.426,
        inertia=(6.321, 6.321, 0.034),
        power_off_drag=drag,
        power_on_drag=drag,
        center_of_mass_without_motor=0,
        coordinate_system_orientation="tail_to_nose",
    )
    calisto.add_motor(motor, position=-1.255)
    calisto.add_nose(length=0.55829, kind="von karman", position=1.278)
    calisto.add_trapezoidal_fins(n=4, root_chord=0.120, tip_chord=0.060, span=0.110, position=-1.04956, cant_angle=0.5)
    calisto.add_tail(top_radius=0.0635, bottom_radius=0.0435, length=0.060, position=-1.194656)
    w0, c0 = time.perf_counter(), time.process_time()
    flight = Flight(rocket=calisto, environment=env, rail_length=5.2, inclination=85, heading=0)
    wall, cpu = time.perf_counter() - w0, time.process_time() - c0
    return wall, float(flight.t_final), cpu


def best(runs, key):
    return min(runs, key=lambda r: r[key])


def main():
    ensure_rocketpy()
    ap = argparse.ArgumentParser()
    ap.add_argument("--reps", type=int, default=3)
    args = ap.parse_args()
    plant_fmu, ctrl_fmu, null_dir = ensure_fmus()

    # Side by side, alternating: mission untimed, mission timed per call, null loop untimed and timed, runner, RocketPy.
    plain, timed, null_plain, null_timed, runner, rocket = [], [], [], [], [], []
    for _ in range(args.reps):
        plain.append(fly_mission(plant_fmu, ctrl_fmu, timed=False))
        timed.append(fly_mission(plant_fmu, ctrl_fmu, timed=True))
        shape, steps = timed[-1]["shape"], timed[-1]["steps"]
        null_plain.append(fly_null(null_dir, shape, steps, timed=False))
        null_timed.append(fly_null(null_dir, shape, steps, timed=True))
        runner.append(main_job(plant_fmu, ctrl_fmu))
        rocket.append(rocketpy_flight())
    shutil.rmtree(null_dir, ignore_errors=True)

    m, mt, n, nt = best(plain, "wall"), best(timed, "wall"), best(null_plain, "wall"), best(null_timed, "wall")
    t_sim, steps = m["t"], m["steps"]
    share = mt["inside"] / mt["wall"]
    null_share = nt["inside"] / nt["wall"]
    runner_wall = min(r[0] for r in runner)
    runner_cpu = min(r[1] for r in runner)  # the whole process: extraction, CSV, everything
    rp_wall, rp_sim, _ = min(rocket)
    rp_cpu = min(r[2] for r in rocket)
    rp_cost = rp_wall / rp_sim
    fmpy_cost = m["wall"] / t_sim
    runner_cost = runner_wall / t_sim

    with open("/proc/cpuinfo") as f:
        cpu = next((ln.split(":", 1)[1].strip() for ln in f if ln.startswith("model name")), "?")
    print(
        f"machine: {cpu}, {os.cpu_count()} cores; Python {sys.version.split()[0]}; best of {args.reps} alternating runs"
    )
    print(f"reference mission to the cut-off: {t_sim:.2f} s simulated, {steps} Gauss-Seidel steps of {STEP * 1e3:g} ms")
    print()
    print("3. fmpy master loop (cosim's Gauss-Seidel master, as tests/python/test_mission_fmpy.py flies it)")
    print(
        f"   wall time, the two mission FMUs          {m['wall']:8.3f} s  ({m['wall'] / steps * 1e6:6.1f} us per step)"
    )
    print(
        f"   with every FMI call timed                {mt['wall']:8.3f} s, of which inside the FMUs {mt['inside']:.3f} s"
    )
    print(f"   share of wall time inside the FMUs       {share * 100:8.1f} %   (goal < 20 %)")
    print(
        f"   same loop over the do-nothing FMU        {n['wall']:8.3f} s  ({n['wall'] / steps * 1e6:6.1f} us per step) = {n['wall'] / m['wall'] * 100:.1f} % of the mission loop"
    )
    print(
        f"     of which inside the do-nothing FMU     {nt['inside']:8.3f} s  ({null_share * 100:.1f} % of its timed loop: ctypes and the FMI layer)"
    )
    print(
        f"   the FMUs' own work (inside, minus null)  {mt['inside'] - nt['inside']:8.3f} s  = {(mt['inside'] - nt['inside']) / mt['wall'] * 100:.1f} % of the timed loop"
    )
    print(
        f"   cross-check: main job's loop / fmpy loop {runner_wall / m['wall'] * 100:8.1f} %   (the same FMU work under a thin master, an upper bound of the FMUs' share)"
    )
    print()
    print("4. Real-time factor (simulated s per wall s) and cost per simulated second")
    rows = [
        ("main job: Rust master on the FMUs (mission-runner)", runner_wall, t_sim),
        ("fmpy master on the same FMUs", m["wall"], t_sim),
        (f"RocketPy {rocketpy_version()} (Calisto, rail to ground)", rp_wall, rp_sim),
    ]
    for name, wall, sim in rows:
        print(f"   {name:52s} {sim / wall:9.1f} x real time  {wall / sim * 1e6:10.1f} us per simulated s")
    print(f"   RocketPy cost / main-job cost             {rp_cost / runner_cost:9.0f}   (goal >= 100; wall clock)")
    print(
        f"   same by CPU time                          {(rp_cpu / rp_sim) / (runner_cpu / t_sim):9.0f}   (RocketPy {rp_cpu:.3f} s CPU; main-job process {runner_cpu:.3f} s CPU, extraction and CSV included)"
    )
    print(f"   RocketPy cost / fmpy-driven cost          {rp_cost / fmpy_cost:9.0f}")
    print(
        f"   (RocketPy flew {rp_sim:.1f} s in {rp_wall:.3f} s; the main job's time is its stepping loop, CSV recording included)"
    )


def rocketpy_version():
    try:
        from importlib.metadata import version

        return version("rocketpy")
    except Exception:
        return "?"


if __name__ == "__main__":
    main()
