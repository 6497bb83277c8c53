"""The reference mission in libcosim (the Open Simulation Platform's co-simulation library,
libcosimpy 0.0.6 from PyPI): once from dist/LauncherSystem.ssp (CosimExecution.from_ssp_file)
and once from a script that adds the two FMUs and connects them by name. Both must reach the
main job's orbit (target/release/mission-runner on the same FMUs) within 1 km and 0.05 deg.

libcosimpy 0.0.6 notes: slave_variables() gives causality and type as ints (input 0,
parameter 1, output 2; Real 0, Integer 1, String 2, Boolean 3); connect_integer_variables
fails with AttributeError (it calls a private attribute that is spelled
__connect_int_variables), so `connect_by_name` aliases it; Booleans connect with
connect_boolean_variables (the controller's engine.cutoff drives the plant's)."""

import math

import pytest

from conftest import DIST
from test_mission_fmpy import main_job_orbit

ORBIT = ["orbit.perigee_altitude", "orbit.apogee_altitude", "orbit.inclination", "orbit.eccentricity"]
STEP_NS = 10_000_000  # 10 ms: libcosim times are integer nanoseconds


def _quiet():
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level

    log_output_level(CosimLogLevel.FATAL)


# Loads both FMUs into one execution with libcosim logging at WARNING and above (its FMI
# Library parses each modelDescription.xml), in a child process: libcosim's log goes to the
# process's own stderr, not through Python.
_LOAD_BOTH = """
import sys
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimSlave import CosimLocalSlave
log_output_level(CosimLogLevel.WARNING)
ex = CosimExecution.from_step_size(step_size=10_000_000)
for i, path in enumerate(sys.argv[1:]):
    assert ex.add_local_slave(CosimLocalSlave(fmu_path=path, instance_name=f"s{i}")) == i
print("loaded", len(sys.argv) - 1)
"""


def test_libcosim_loads_both_fmus_without_an_error_line(fmu_paths):
    """FMI Library 2.0.3 (inside libcosim) logged "Start attribute is required for this
    causality, variability and initial combination" at error level for the explicit
    independent variable `time` (modelon-community/fmi-library#21): it gives an independent
    variable no default initial, so it wants the start value the standard forbids. The
    packer writes the model's time as a continuous local (fmu_pack::model_description),
    which FMIL and fmpy both accept; no warning or error line is left."""
    import subprocess
    import sys

    paths = [str(fmu_paths[i]) for i in ("LauncherPlant", "AttitudeController")]
    run = subprocess.run([sys.executable, "-c", _LOAD_BOTH, *paths], capture_output=True, text=True, timeout=120)
    out = run.stdout + run.stderr
    assert run.returncode == 0 and "loaded 2" in run.stdout, out[-2000:]
    bad = [line for line in out.splitlines() if "[error]" in line or "[warning]" in line or "[fatal]" in line]
    assert not bad, bad


def variables(execution, index):
    return {v.name.decode(): v for v in execution.slave_variables(index)}


def connect_by_name(execution, src, dst):
    """Connects every input of slave `dst` to the output of the same name of slave `src`;
    returns the number of connections."""
    from libcosimpy.CosimEnums import CosimVariableCausality, CosimVariableType

    if not hasattr(execution, "_CosimExecution__connect_integer_variables"):  # libcosimpy 0.0.6 bug
        execution._CosimExecution__connect_integer_variables = execution._CosimExecution__connect_int_variables
    connect = {
        CosimVariableType.REAL.value: execution.connect_real_variables,
        CosimVariableType.INTEGER.value: execution.connect_integer_variables,
        CosimVariableType.BOOLEAN.value: execution.connect_boolean_variables,
    }
    sv, dv = variables(execution, src), variables(execution, dst)
    n = 0
    for name, i in dv.items():
        if i.causality != CosimVariableCausality.INPUT.value:
            continue
        o = sv[name]
        assert o.causality == CosimVariableCausality.OUTPUT.value and o.type == i.type, name
        assert connect[i.type](src, o.reference, dst, i.reference) == 0, name
        n += 1
    return n


def fly(execution, plant, ctrl, max_steps=75_000):
    """Steps until the controller's guidance.phase is 8 (observed with a last-value
    observer); returns (time [s], orbit dict)."""
    from libcosimpy.CosimObserver import CosimObserver

    obs = CosimObserver.create_last_value()
    assert execution.add_observer(obs)
    phase = [variables(execution, ctrl)["guidance.phase"].reference]
    pv = variables(execution, plant)
    orbit = [pv[n].reference for n in ORBIT]
    for _ in range(max_steps):
        if obs.last_integer_values(ctrl, phase)[0] == 8:
            t = execution.status().current_time * 1e-9
            return t, dict(zip(ORBIT, obs.last_real_values(plant, orbit), strict=True))
        assert execution.step(1)
    raise AssertionError("no end of mission")


@pytest.fixture(scope="module")
def main_job(fmu_paths, tmp_path_factory):
    return main_job_orbit(fmu_paths, tmp_path_factory.mktemp("main_job"))


def _compare(label, t, orbit, main_job):
    t_ref, ref = main_job
    d_per = orbit["orbit.perigee_altitude"] - ref["perigee_altitude_m"]
    d_apo = orbit["orbit.apogee_altitude"] - ref["apogee_altitude_m"]
    d_inc = math.degrees(orbit["orbit.inclination"]) - ref["inclination_deg"]
    print(
        f"{label}: end of mission at {t:.2f} s (main job {t_ref:.2f} s); perigee {orbit['orbit.perigee_altitude']:.1f} m "
        f"({d_per:+.1f}), apogee {orbit['orbit.apogee_altitude']:.1f} m ({d_apo:+.1f}), inclination "
        f"{math.degrees(orbit['orbit.inclination']):.5f} deg ({d_inc:+.5f}), e {orbit['orbit.eccentricity']:.6f}"
    )
    assert abs(t - t_ref) < 0.05
    assert abs(d_per) < 1e3 and abs(d_apo) < 1e3 and abs(d_inc) < 0.05


def test_libcosim_from_the_ssp_package(main_job):
    from libcosimpy.CosimExecution import CosimExecution

    _quiet()
    ex = CosimExecution.from_ssp_file(str(DIST / "LauncherSystem.ssp"))  # step size from the OSP annotation
    idx = {s.name.decode(): s.index for s in ex.slave_infos()}
    assert sorted(idx) == ["AttitudeController", "LauncherPlant"]
    t, orbit = fly(ex, idx["LauncherPlant"], idx["AttitudeController"])
    _compare("libcosim from_ssp_file", t, orbit, main_job)


def test_libcosim_from_a_script_connected_by_name(fmu_paths, main_job):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimSlave import CosimLocalSlave

    _quiet()
    ex = CosimExecution.from_step_size(step_size=STEP_NS)
    plant = ex.add_local_slave(CosimLocalSlave(fmu_path=str(fmu_paths["LauncherPlant"]), instance_name="plant"))
    ctrl = ex.add_local_slave(
        CosimLocalSlave(fmu_path=str(fmu_paths["AttitudeController"]), instance_name="controller")
    )
    assert connect_by_name(ex, plant, ctrl) + connect_by_name(ex, ctrl, plant) == 31  # law 2's 7 inputs included
    t, orbit = fly(ex, plant, ctrl)
    _compare("libcosim script", t, orbit, main_job)


def test_plant_outputs_are_the_lift_off_state_in_initialization_mode(fmu_paths):
    """libcosim reads every output in Initialization Mode (all are InitialUnknowns) and sets
    the connected inputs from them: the plant must give finite values there, those of the
    lift-off state its parameters define (the controller rejects NaN inputs)."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    md = read_model_description(str(fmu_paths["LauncherPlant"]))
    d = extract(str(fmu_paths["LauncherPlant"]))
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier="LauncherPlant", instanceName="p")
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    outs = [v for v in md.modelVariables if v.causality == "output" and v.type == "Real"]
    vr = {v.name: v.valueReference for v in md.modelVariables}
    during = fmu.getReal([v.valueReference for v in outs])
    assert all(math.isfinite(x) for x in during)
    assert abs(fmu.getReal([vr["attitude.start.pitch"]])[0] - math.pi / 2) < 1e-12
    fmu.exitInitializationMode()
    after = fmu.getReal([v.valueReference for v in outs])
    assert during == after
    fmu.terminate()
    fmu.freeInstance()
