#!/usr/bin/env python3
"""Issue 6 benchmarks on the Python side, measured side by side in one run:

3. the reference mission driven from fmpy (the Gauss-Seidel loop of tests/python/test_mission_fmpy.py):
   the share of wall time spent inside the FMUs (every FMI C function call timed by a wrapper
   around fmpy's ctypes function pointers; the rest is the master: fmpy's Python wrappers,
   ctypes marshalling, the loop), and the same loop, same calls and same array lengths, over
   a do-nothing FMU built on the same FMI layer (crates/null-fmu): the floor any FMU has in fmpy;
4. the real-time factor of the whole mission (fmpy loop, and the main job: the Rust master
   target/release/mission-runner on the same FMUs) and the same figure for RocketPy
   (PyPI, pinned in tests/python/requirements-bench.txt) flying its example rocket (Calisto:
   thrust curve and drag given inline) on the same machine in the same script.

Usage: python3 scripts/bench_fmpy.py [--reps N]
Creates .venv-bench (fmpy, numpy, rocketpy; about a minute, once) and re-runs itself in it;
needs dist/*.fmu (./build-fmu is run when they are missing) and builds crates/null-fmu.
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

ROOT = Path(__file__).resolve().parents[1]
VENV = ROOT / ".venv-bench"
REQS = ROOT / "tests" / "python" / "requirements-bench.txt"


def ensure_venv():
    py = VENV / "bin" / "python"
    if Path(sys.prefix).resolve() == VENV.resolve():
        return
    if not py.exists():
        print(f"creating {VENV} (fmpy, numpy, rocketpy from {REQS.relative_to(ROOT)})", file=sys.stderr)
        subprocess.run([sys.executable, "-m", "venv", str(VENV)], check=True)
        subprocess.run([str(py), "-m", "pip", "install", "-q", "-r", str(REQS)], check=True)
    os.execv(str(py), [str(py), __file__, *sys.argv[1:]])


def ensure_fmus():
    plant, ctrl = ROOT / "dist" / "LauncherPlant.fmu", ROOT / "dist" / "AttitudeController.fmu"
    if not (plant.exists() and ctrl.exists()):
        subprocess.run([str(ROOT / "build-fmu")], check=True)
    subprocess.run(["cargo", "build", "--release", "-q", "-p", "null-fmu", "-p", "mission-runner"], cwd=ROOT, check=True)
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
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    md = read_model_description(str(path))
    unzipdir = extract(str(path)) if Path(path).is_file() else str(path)
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
    if clock is not None:
        fmu._functions = {k: Timed(f, clock) for k, f in fmu._functions.items()}
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    return md, unzipdir, fmu


def by_type(md, names):
    out = {"Real": [], "Integer": [], "Boolean": []}
    v = {x.name: x for x in md.modelVariables}
    for n in names:
        out[v[n].type].append(v[n].valueReference)
    return out


def coupling(pmd, cmd):
    """(plant outputs, controller inputs, controller outputs, plant inputs) by type, as the test's loop."""
    def links(src, dst):
        outputs = {v.name for v in src.modelVariables if v.causality == "output"}
        names = [v.name for v in dst.modelVariables if v.causality == "input"]
        assert all(n in outputs for n in names)
        return names
    p2c, c2p = links(pmd, cmd), links(cmd, pmd)
    return by_type(pmd, p2c), by_type(cmd, p2c), by_type(cmd, c2p), by_type(pmd, c2p)


# The main job's communication step [s] (microlauncher::mission::REFERENCE_STEP_S).
STEP = 0.02

GET = {"Real": "getReal", "Integer": "getInteger", "Boolean": "getBoolean"}
PUT = {"Real": "setReal", "Integer": "setInteger", "Boolean": "setBoolean"}


def gauss_seidel(plant, ctrl, p_out, c_in, c_out, p_in, phase_vr, h, n_max):
    """The loop of tests/python/test_mission_fmpy.py; stops at guidance phase 8 (or after n_max steps)."""
    t, k = 0.0, 0
    while k < n_max:
        for ty, vrs in p_out.items():
            if vrs:
                getattr(ctrl, PUT[ty])(c_in[ty], getattr(plant, GET[ty])(vrs))
        for ty, vrs in c_out.items():
            if vrs:
                getattr(plant, PUT[ty])(p_in[ty], getattr(ctrl, GET[ty])(vrs))
        if ctrl.getInteger([phase_vr])[0] == 8:
            break
        plant.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        ctrl.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        t += h
        k += 1
    return t, k


def fly_mission(plant_fmu, ctrl_fmu, timed, h=STEP):
    clock = [0]
    pmd, pdir, plant = slave(plant_fmu, "plant", clock if timed else None)
    cmd, cdir, ctrl = slave(ctrl_fmu, "controller", clock if timed else None)
    p_out, c_in, c_out, p_in = coupling(pmd, cmd)
    phase_vr = next(v.valueReference for v in cmd.modelVariables if v.name == "guidance.phase")
    clock[0] = 0
    w0, c0 = time.perf_counter(), time.process_time()
    t, k = gauss_seidel(plant, ctrl, p_out, c_in, c_out, p_in, phase_vr, h, 10**7)
    wall, cpu = time.perf_counter() - w0, time.process_time() - c0
    inside = clock[0] * 1e-9
    for f, d in ((plant, pdir), (ctrl, cdir)):
        f.terminate()
        f.freeInstance()
        shutil.rmtree(d, ignore_errors=True)
    shape = {name: {ty: len(v) for ty, v in m.items()} for name, m in (("p_out", p_out), ("c_out", c_out))}
    return dict(t=t, steps=k, wall=wall, cpu=cpu, inside=inside, shape=shape)


def fly_null(null_dir, shape, steps, timed, h=STEP):
    """The same calls, same array lengths and the same number of steps, over two NullFmu instances."""
    clock = [0]
    md, _, a = slave(null_dir, "null-plant", clock if timed else None)
    _, _, b = slave(null_dir, "null-controller", clock if timed else None)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    prefix = {"Real": "real", "Integer": "int", "Boolean": "bool"}
    outs = lambda m: {ty: [vr[f"out.{prefix[ty]}[{i + 1}]"] for i in range(n)] for ty, n in m.items()}
    ins = lambda m: {ty: [vr[f"in.{prefix[ty]}[{i + 1}]"] for i in range(n)] for ty, n in m.items()}
    p_out, c_in, c_out, p_in = outs(shape["p_out"]), ins(shape["p_out"]), outs(shape["c_out"]), ins(shape["c_out"])
    phase_vr = vr["out.int[4]"]
    clock[0] = 0
    w0 = time.perf_counter()
    t, k = gauss_seidel(a, b, p_out, c_in, c_out, p_in, phase_vr, h, steps)
    wall = time.perf_counter() - w0
    inside = clock[0] * 1e-9
    for f in (a, b):
        f.terminate()
        f.freeInstance()
    return dict(t=t, steps=k, wall=wall, inside=inside)


def main_job(plant_fmu, ctrl_fmu):
    """The Rust master (the main job) on the same FMUs: its own stepping-loop wall time."""
    import resource
    out = Path(tempfile.mkdtemp(prefix="bench-runner-"))
    ru0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    w0 = time.perf_counter()
    r = subprocess.run([str(ROOT / "target" / "release" / "mission-runner"), "--plant", str(plant_fmu), "--controller", str(ctrl_fmu),
                        "--coast", "0", "--quiet", "--out", str(out)], check=True, capture_output=True, text=True)
    ru1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    process_cpu = (ru1.ru_utime - ru0.ru_utime) + (ru1.ru_stime - ru0.ru_stime)
    line = next(l for l in r.stdout.splitlines() if l.startswith("Wall time"))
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
    thrust = [[0.0, 0.0], [0.055, 100.0], [0.092, 1500.0], [0.1, 2000.0], [0.15, 2200.0], [0.2, 1800.0], [0.5, 1950.0],
              [1.0, 2034.0], [1.5, 2000.0], [2.0, 1900.0], [2.5, 1760.0], [2.9, 1700.0], [3.0, 1650.0], [3.3, 530.0],
              [3.4, 350.0], [3.9, 0.0]]
    motor = SolidMotor(thrust_source=thrust, dry_mass=1.815, dry_inertia=(0.125, 0.125, 0.002), nozzle_radius=33 / 1000,
                       grain_number=5, grain_density=1815, grain_outer_radius=33 / 1000, grain_initial_inner_radius=15 / 1000,
                       grain_initial_height=120 / 1000, grain_separation=5 / 1000, grains_center_of_mass_position=0.397,
                       center_of_dry_mass_position=0.317, nozzle_position=0, burn_time=3.9, throat_radius=11 / 1000,
                       coordinate_system_orientation="nozzle_to_combustion_chamber")
    drag = [[0.0, 0.45], [0.3, 0.43], [0.6, 0.45], [0.9, 0.55], [1.1, 0.6], [1.5, 0.5], [2.0, 0.42]]
    calisto = Rocket(radius=127 / 2000, mass=14.426, inertia=(6.321, 6.321, 0.034), power_off_drag=drag,
                     power_on_drag=drag, center_of_mass_without_motor=0, coordinate_system_orientation="tail_to_nose")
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
    ensure_venv()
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

    cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), "?")
    print(f"machine: {cpu}, {os.cpu_count()} cores; Python {sys.version.split()[0]}; best of {args.reps} alternating runs")
    print(f"reference mission to the cut-off: {t_sim:.2f} s simulated, {steps} Gauss-Seidel steps of {STEP * 1e3:g} ms")
    print()
    print("3. fmpy master loop (tests/python/test_mission_fmpy.py's coupling)")
    print(f"   wall time, the two mission FMUs          {m['wall']:8.3f} s  ({m['wall'] / steps * 1e6:6.1f} us per step)")
    print(f"   with every FMI call timed                {mt['wall']:8.3f} s, of which inside the FMUs {mt['inside']:.3f} s")
    print(f"   share of wall time inside the FMUs       {share * 100:8.1f} %   (goal < 20 %)")
    print(f"   same loop over the do-nothing FMU        {n['wall']:8.3f} s  ({n['wall'] / steps * 1e6:6.1f} us per step) = {n['wall'] / m['wall'] * 100:.1f} % of the mission loop")
    print(f"     of which inside the do-nothing FMU     {nt['inside']:8.3f} s  ({null_share * 100:.1f} % of its timed loop: ctypes and the FMI layer)")
    print(f"   the FMUs' own work (inside, minus null)  {mt['inside'] - nt['inside']:8.3f} s  = {(mt['inside'] - nt['inside']) / mt['wall'] * 100:.1f} % of the timed loop")
    print(f"   cross-check: main job's loop / fmpy loop {runner_wall / m['wall'] * 100:8.1f} %   (the same FMU work under a thin master, an upper bound of the FMUs' share)")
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
    print(f"   same by CPU time                          {(rp_cpu / rp_sim) / (runner_cpu / t_sim):9.0f}   (RocketPy {rp_cpu:.3f} s CPU; main-job process {runner_cpu:.3f} s CPU, extraction and CSV included)")
    print(f"   RocketPy cost / fmpy-driven cost          {rp_cost / fmpy_cost:9.0f}")
    print(f"   (RocketPy flew {rp_sim:.1f} s in {rp_wall:.3f} s; the main job's time is its stepping loop, CSV recording included)")


def rocketpy_version():
    try:
        from importlib.metadata import version
        return version("rocketpy")
    except Exception:
        return "?"


if __name__ == "__main__":
    main()
