"""The reference mission driven from Python with fmpy: one FMU2Slave per FMU, variables
connected by matching names, a fixed-step Gauss-Seidel loop at 20 ms (the coupling of the
main job: the plant's outputs to the controller, the controller's outputs, which depend on
them, to the plant, then both step). The orbit at the cut-off must equal the main job's
(the Rust runner on the same FMUs) within 1 km and 0.05 deg."""

import json
import shutil
import subprocess
from pathlib import Path

import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

ROOT = Path(__file__).resolve().parents[2]


def _slave(path, name):
    md = read_model_description(str(path))
    unzipdir = extract(str(path))
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier=md.coSimulation.modelIdentifier,
                    instanceName=name)
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    return md, unzipdir, fmu


def _by_type(md, names, causality):
    """value references of the named variables, grouped by type, in the order given."""
    out = {"Real": ([], []), "Integer": ([], []), "Boolean": ([], [])}
    by_name = {v.name: v for v in md.modelVariables}
    for n in names:
        v = by_name[n]
        assert v.causality == causality, (n, v.causality)
        out[v.type][0].append(n)
        out[v.type][1].append(v.valueReference)
    return out


def _connections(src_md, dst_md):
    """Every input of dst that has an output of the same name in src."""
    outputs = {v.name for v in src_md.modelVariables if v.causality == "output"}
    inputs = [v.name for v in dst_md.modelVariables if v.causality == "input"]
    missing = [n for n in inputs if n not in outputs]
    assert not missing, f"unconnected inputs: {missing}"
    return inputs


def fly_with_fmpy(fmu_paths, step=0.02, stop=900.0):
    pmd, pdir, plant = _slave(fmu_paths["LauncherPlant"], "plant")
    cmd, cdir, ctrl = _slave(fmu_paths["AttitudeController"], "controller")
    try:
        p2c = _connections(pmd, cmd)
        c2p = _connections(cmd, pmd)
        p_out = _by_type(pmd, p2c, "output")
        c_in = _by_type(cmd, p2c, "input")
        c_out = _by_type(cmd, c2p, "output")
        p_in = _by_type(pmd, c2p, "input")
        phase_vr = next(v.valueReference for v in cmd.modelVariables if v.name == "guidance.phase")
        orbit_names = ["orbit.perigee_altitude", "orbit.apogee_altitude", "orbit.inclination", "orbit.eccentricity"]
        orbit_vrs = [next(v.valueReference for v in pmd.modelVariables if v.name == n) for n in orbit_names]
        get = {"Real": "getReal", "Integer": "getInteger", "Boolean": "getBoolean"}
        put = {"Real": "setReal", "Integer": "setInteger", "Boolean": "setBoolean"}
        t, k = 0.0, 0
        while t < stop:
            # Gauss-Seidel: plant outputs -> controller inputs, controller outputs (the
            # command of this point) -> plant inputs, then step both.
            for ty, (names, vrs) in p_out.items():
                if vrs:
                    getattr(ctrl, put[ty])(c_in[ty][1], getattr(plant, get[ty])(vrs))
            for ty, (names, vrs) in c_out.items():
                if vrs:
                    getattr(plant, put[ty])(p_in[ty][1], getattr(ctrl, get[ty])(vrs))
            if ctrl.getInteger([phase_vr])[0] == 8:
                return t, dict(zip(orbit_names, plant.getReal(orbit_vrs)))
            plant.doStep(currentCommunicationPoint=t, communicationStepSize=step)  # raises unless OK
            ctrl.doStep(currentCommunicationPoint=t, communicationStepSize=step)
            t += step
            k += 1
        raise AssertionError(f"no end of mission by t = {stop} s")
    finally:
        for fmu, d in ((plant, pdir), (ctrl, cdir)):
            fmu.terminate()
            fmu.freeInstance()
            shutil.rmtree(d, ignore_errors=True)


def main_job_orbit(fmu_paths, tmp_path):
    runner = ROOT / "target" / "release" / "mission-runner"
    if not runner.exists():
        pytest.fail(f"{runner} is missing: ./run-tests builds it with cargo test --workspace --release")
    subprocess.run([str(runner), "--plant", str(fmu_paths["LauncherPlant"]), "--controller",
                    str(fmu_paths["AttitudeController"]), "--coast", "0", "--quiet", "--out", str(tmp_path)],
                   check=True, capture_output=True)
    summary = json.loads((tmp_path / "summary.json").read_text())
    return summary["end_of_mission_s"], summary["orbit_at_end_of_mission"]


def test_fmpy_mission_reaches_the_main_jobs_orbit(fmu_paths, tmp_path):
    t_end, orbit = fly_with_fmpy(fmu_paths)
    t_ref, ref = main_job_orbit(fmu_paths, tmp_path)
    print(f"fmpy: cut-off at {t_end:.2f} s, {orbit}; main job: {t_ref:.2f} s, {ref}")
    assert abs(t_end - t_ref) < 0.05
    assert abs(orbit["orbit.perigee_altitude"] - ref["perigee_altitude_m"]) < 1e3
    assert abs(orbit["orbit.apogee_altitude"] - ref["apogee_altitude_m"]) < 1e3
    assert abs(orbit["orbit.inclination"] * 180.0 / 3.141592653589793 - ref["inclination_deg"]) < 0.05
    # And it is the paper's orbit.
    mean = 0.5 * (orbit["orbit.perigee_altitude"] + orbit["orbit.apogee_altitude"])
    assert abs(mean - 496e3) < 10e3
    assert orbit["orbit.apogee_altitude"] - orbit["orbit.perigee_altitude"] < 10e3
