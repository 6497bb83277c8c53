"""The FMI 3.0 Co-Simulation FMUs (dist/fmi3/*.fmu, issue 22) through fmpy: validation, each
run alone with fmpy.simulate_fmu, the reference mission coupled by name over FMU3Slave
(cosim.slave3 under the same Gauss-Seidel master) reaching the FMI 2.0 main job's orbit bit
for bit, tables set as arrays after their row count changed in Configuration Mode flying as
the FMI 2.0 cells do, and the refusals (wrong size, NaN, times going backwards, a structural
parameter outside Configuration Mode) with a log line naming the variable and element.

fmusim (the Reference FMUs' master) is not used: it is on neither PyPI nor Debian, and
nothing fetched from a repository may be built here."""

import math

import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.validation import validate_fmu

from conftest import DIST, IDS
from cosim import FmpySlave
from cosim.mission import REFERENCE_STEP_S, EndOfMission, pair
from cosim.slave3 import Fmpy3Slave
from test_mission_fmpy import ORBIT, main_job_orbit

DIST3 = DIST / "fmi3"
PLANT3, CONTROLLER3 = DIST3 / "LauncherPlant.fmu", DIST3 / "AttitudeController.fmu"
FMI3_ERROR, FMI3_DISCARD = 3, 2


@pytest.fixture(scope="module", autouse=True)
def fmi3_fmus():
    missing = [str(p) for p in (PLANT3, CONTROLLER3) if not p.is_file()]
    if missing:
        pytest.fail(f"FMI 3.0 FMUs missing (run ./build-fmu first): {missing}")


class Log:
    """An fmi3LogMessageCallback body recording (status, category, message)."""

    def __init__(self):
        self.lines = []

    def __call__(self, env, status, category, message):
        self.lines.append((status, category.decode(), message.decode()))

    def errors(self):
        return [m for s, _, m in self.lines if s >= FMI3_ERROR]


@pytest.mark.parametrize("fmu_id", IDS)
def test_fmpy_validates_the_fmi3_fmus(fmu_id):
    problems = validate_fmu(str(DIST3 / f"{fmu_id}.fmu"))
    assert problems == []
    md = read_model_description(str(DIST3 / f"{fmu_id}.fmu"))
    assert md.fmiVersion == "3.0" and md.coSimulation is not None
    # The plant is also Model Exchange (export_fmi3!(M, model_exchange)), the controller not.
    assert (md.modelExchange is not None) == (fmu_id == "LauncherPlant")
    # The communication step both models were made for (the controller samples once per step).
    assert float(md.defaultExperiment.stepSize) == REFERENCE_STEP_S


def test_each_fmi3_fmu_runs_alone_with_simulate_fmu():
    # The plant with zero commands: statically unstable, it rises for some seconds.
    r = simulate_fmu(str(PLANT3), stop_time=5.0, output_interval=0.02, output=["altitude", "speed", "mass"])
    assert len(r) == 251 and r["time"][-1] == 5.0
    # Measured: 306.045 m, 122.915 m/s, 5743.74 kg after 5 s (the FMI 2.0 FMU gives the same).
    assert 250.0 < r["altitude"][-1] < 360.0 and 100.0 < r["speed"][-1] < 145.0
    r2 = simulate_fmu(
        str(DIST / "LauncherPlant.fmu"), stop_time=5.0, output_interval=0.02, output=["altitude", "speed"]
    )
    assert r["altitude"][-1] == r2["altitude"][-1] and r["speed"][-1] == r2["speed"][-1]
    # The controller alone (its inputs at their start values): it samples and holds.
    c = simulate_fmu(str(CONTROLLER3), stop_time=1.0, output_interval=0.02)
    assert len(c) == 51 and all(math.isfinite(x) for x in c["command.u_n"])


def fly(plant, ctrl, stop=900.0, until_end=True):
    """The reference pair's Gauss-Seidel flight to the end of mission (or to `stop`)."""
    master = pair(plant, ctrl)
    until = EndOfMission(master, ctrl) if until_end else None
    return master.run(REFERENCE_STEP_S, stop_time=stop, until=until)


def test_the_fmi3_mission_reaches_the_main_jobs_orbit_bit_for_bit(fmu_paths, tmp_path):
    plant, ctrl = Fmpy3Slave(PLANT3, "plant"), Fmpy3Slave(CONTROLLER3, "controller")
    try:
        plant.initialize()
        ctrl.initialize()
        end = fly(plant, ctrl)
        assert end.reason == "until"
        orbit = dict(zip(ORBIT, plant.get(ORBIT), strict=True))
    finally:
        plant.free()
        ctrl.free()
    t_ref, ref = main_job_orbit(fmu_paths, tmp_path)
    print(f"FMI 3.0 over fmpy: cut-off at {end.t!r} s, {orbit}; FMI 2.0 main job: {t_ref!r} s, {ref}")
    assert end.t == t_ref
    assert orbit["orbit.perigee_altitude"] == ref["perigee_altitude_m"]
    assert orbit["orbit.apogee_altitude"] == ref["apogee_altitude_m"]
    assert orbit["orbit.eccentricity"] == ref["eccentricity"]
    assert orbit["orbit.inclination"] * (180.0 / math.pi) == ref["inclination_deg"]


def start_list(fmu, name):
    v = next(v for v in read_model_description(str(fmu)).modelVariables if v.name == name)
    return [float(x) for x in v.start.split()]


def changed_tables():
    """The reference stage-1 thrust table with a row inserted (its first interval halved:
    6 rows instead of 5, the same curve), the mass table with row 1's transverse inertia
    1 % higher and the normal-force coefficient b1 1 % higher at every Mach breakpoint: as
    FMI 3.0 arrays (flat, row-major) and as FMI 2.0 cells."""
    thrust = start_list(PLANT3, "vehicle.stage[1].thrust_table")
    rows = [thrust[i : i + 2] for i in range(0, len(thrust), 2)]
    mid = [(rows[0][0] + rows[1][0]) / 2, (rows[0][1] + rows[1][1]) / 2]
    rows.insert(1, mid)
    mass = start_list(PLANT3, "vehicle.mass_table")
    mass[4] *= 1.01
    b1 = [x * 1.01 for x in start_list(PLANT3, "vehicle.aero.b1")]
    fmi3 = {
        "vehicle.stage[1].thrust_table": [x for r in rows for x in r],
        "vehicle.mass_table": mass,
        "vehicle.aero.b1": b1,
    }
    fmi2 = {"vehicle.stage[1].thrust_table.rows": len(rows), "vehicle.mass_table[1].transverse_inertia": mass[4]}
    fmi2.update({f"vehicle.aero.b1[{i}]": x for i, x in enumerate(b1, start=1)})
    for i, (t, f) in enumerate(rows, start=1):
        fmi2[f"vehicle.stage[1].thrust_table[{i}].time"] = t
        fmi2[f"vehicle.stage[1].thrust_table[{i}].thrust_vac"] = f
    return len(rows), fmi3, fmi2


SAMPLE = ["altitude", "speed", "mass", "attitude.start.pitch", "rates.q", "position_eci.x", "velocity_eci.z"]


def test_tables_set_as_arrays_fly_as_the_fmi2_cells(fmu_paths):
    n_rows, arrays, cells = changed_tables()
    log = Log()
    plant3, ctrl3 = Fmpy3Slave(PLANT3, "plant3", log_message=log), Fmpy3Slave(CONTROLLER3, "ctrl3")
    plant2, ctrl2 = FmpySlave(fmu_paths["LauncherPlant"], "plant2"), FmpySlave(fmu_paths["AttitudeController"], "ctrl2")
    plain, plain_ctrl = Fmpy3Slave(PLANT3, "plain"), Fmpy3Slave(CONTROLLER3, "plain_ctrl")
    try:
        plant3.configure({"vehicle.stage[1].thrust_table_rows": n_rows})
        plant3.set(arrays)
        plant3.initialize()
        ctrl3.initialize()
        assert plant3.get(["vehicle.stage[1].thrust_table_rows"]) == [n_rows]
        assert plant3.get_array("vehicle.stage[1].thrust_table", 2 * n_rows) == arrays["vehicle.stage[1].thrust_table"]
        plant2.initialize(cells)
        ctrl2.initialize()
        plain.initialize()
        plain_ctrl.initialize()
        for p, c in [(plant3, ctrl3), (plant2, ctrl2), (plain, plain_ctrl)]:
            fly(p, c, stop=60.0, until_end=False)
        a, b, ref = plant3.get(SAMPLE), plant2.get(SAMPLE), plain.get(SAMPLE)
    finally:
        for s in (plant3, ctrl3, plant2, ctrl2, plain, plain_ctrl):
            s.free()
    print(f"after 60 s: arrays {a}\n             cells  {b}\n       unchanged  {ref}")
    assert [x.hex() for x in a] == [x.hex() for x in b], "the arrays fly as the cells, bit for bit"
    assert a != ref, "the changed tables change the flight"
    assert log.errors() == []


def refusal(slave, log, call):
    """Runs `call`, which must fail with fmi3Error; returns the error lines logged."""
    log.lines.clear()
    with pytest.raises(FMICallException) as e:
        call()
    assert e.value.status == FMI3_ERROR
    errors = log.errors()
    assert errors, "a non-OK status without a log line"
    return errors


def test_bad_arrays_and_structural_parameters_are_refused_naming_the_variable():
    cases = []
    # A wrong size: the mass table has 11 rows x 5 = 55 values.
    log = Log()
    s = Fmpy3Slave(PLANT3, "bad", log_message=log)
    mass = start_list(PLANT3, "vehicle.mass_table")
    try:
        vr = s.variables["vehicle.mass_table"].valueReference
        lines = refusal(s, log, lambda: s.fmu.setFloat64([vr], mass[:-5]))
        cases.append(lines[-1])
        assert "nValues is 50, the 1 variables have 55 values (vehicle.mass_table has 55)" in lines[-1]
        s.reset()
        # A NaN in row 3, column 2 (the mass): named by its element.
        bad = list(mass)
        bad[2 * 5 + 1] = math.nan
        lines = refusal(s, log, lambda: s.fmu.setFloat64([vr], bad))
        cases.append(lines[-1])
        assert "vehicle.mass_table[3,2] (vr 1000, element 12 of 55): value NaN is not finite" in lines[-1]
        s.reset()
        # A value outside the cell's range: the FMI 2.0 layer's check, by the FMI 3.0 element name.
        bad = list(mass)
        bad[5 * 5 + 1] = 2e9
        lines = refusal(s, log, lambda: s.fmu.setFloat64([vr], bad))
        cases.append(lines[-1])
        assert (
            lines[-1].startswith("fmi3SetFloat64: vehicle.mass_table[6,2] (vr 1000, element 27): ")
            and "outside" in lines[-1]
        )
        s.reset()
        # Times going backwards (row 4 before row 3): refused when initialization ends, by element.
        bad = list(mass)
        bad[3 * 5] = bad[2 * 5] - 1.0
        s.set({"vehicle.mass_table": bad})
        s.fmu.enterInitializationMode()
        lines = refusal(s, log, s.fmu.exitInitializationMode)
        cases.append(lines[-1])
        assert "vehicle.mass_table[4,1]" in lines[-1] and lines[-1].startswith("fmi3ExitInitializationMode: "), lines
        s.reset()
        # A row count outside its range, in Configuration Mode: the FMI 3.0 name.
        s.fmu.enterConfigurationMode()
        rows_vr = s.variables["vehicle.mass_table_rows"].valueReference
        lines = refusal(s, log, lambda: s.fmu.setUInt64([rows_vr], [17]))
        cases.append(lines[-1])
        assert (
            "vehicle.mass_table_rows (vr 400): 17 is outside its range [1, 16] (state ConfigurationMode)" in lines[-1]
        )
        s.reset()
        # A structural parameter outside Configuration Mode.
        lines = refusal(s, log, lambda: s.fmu.setUInt64([rows_vr], [10]))
        cases.append(lines[-1])
        assert "vehicle.mass_table_rows (vr 400, causality structuralParameter" in lines[-1]
        assert "may not be set in state Instantiated" in lines[-1]
        s.reset()
        # After the row count changed, the old size is wrong.
        s.configure({"vehicle.mass_table_rows": 10})
        lines = refusal(s, log, lambda: s.fmu.setFloat64([vr], mass))
        cases.append(lines[-1])
        assert "nValues is 55, the 1 variables have 50 values" in lines[-1]
        s.reset()
    finally:
        s.fmu.freeInstance()
    print("\n".join(cases))


def test_a_vehicle_file_in_configuration_mode_sizes_the_arrays(tmp_path):
    """vehicle.file is a structural parameter: the file's table sizes become the dimensions."""
    import json

    from conftest import ROOT

    v = json.loads((ROOT / "resources" / "reference_vehicle.json").read_text())
    v["mass_table"] = v["mass_table"][:9] + [v["mass_table"][-1]]
    f = tmp_path / "ten_rows.json"
    f.write_text(json.dumps(v))
    log = Log()
    s = Fmpy3Slave(PLANT3, "file", log_message=log)
    try:
        s.configure({"vehicle.file": str(f)})
        s.initialize()
        assert s.get(["vehicle.mass_table_rows"]) == [10]
        got = s.get_array("vehicle.mass_table", 50)
        assert got[:5] == start_list(PLANT3, "vehicle.mass_table")[:5]
        assert got[45] == v["mass_table"][-1]["t_s"]
    finally:
        s.free()
    assert log.errors() == []


def test_a_flight_failure_ends_the_step_with_terminate_simulation():
    """Open loop the reference vehicle tumbles: fmi3DoStep returns fmi3Discard with
    terminateSimulation and lastSuccessfulTime at the step's start; the getters still answer,
    fmi3DoStep is refused, fmi3Terminate is accepted."""
    log = Log()
    s = Fmpy3Slave(PLANT3, "tumble", log_message=log)
    try:
        s.initialize()
        t, st, do_step = 0.0, 0, s.function("fmi2DoStep")
        while t < 60.0:
            try:
                do_step(s.component, t, 0.02, 1)
            except FMICallException as e:
                st = e.status
                break
            t += 0.02
        assert st == FMI3_DISCARD, f"no flight failure by t = {t}"
        r = s.last_step
        assert r.terminate_simulation and not r.early_return and not r.event_handling_needed
        assert r.last_successful_time == t
        assert any(s_ == FMI3_DISCARD and "flight failure" in m for s_, _, m in log.lines), log.lines[-3:]
        assert s.get(["time"]) == [t]
        failure = next(m for s_, _, m in log.lines if s_ == FMI3_DISCARD)
        with pytest.raises(FMICallException):
            do_step(s.component, t, 0.02, 1)
        assert log.errors()[-1] == "fmi3DoStep: illegal call sequence (state StepDiscarded)"
        s.fmu.reset()
        print(f"flight failure at t = {t:.2f} s: {failure}")
    finally:
        s.fmu.freeInstance()


def test_an_fmu_state_of_the_fmi3_plant_continues_bit_for_bit():
    """fmi3GetFMUState mid-flight, serialized and deserialized into the same instance after
    the flight went on: the restored flight repeats the first continuation bit for bit."""
    plant, ctrl = Fmpy3Slave(PLANT3, "plant"), Fmpy3Slave(CONTROLLER3, "controller")
    try:
        plant.initialize()
        ctrl.initialize()
        master = pair(plant, ctrl)
        master.run(REFERENCE_STEP_S, max_steps=250)
        states = [s.fmu.getFMUState() for s in (plant, ctrl)]
        blobs = [s.fmu.serializeFMUState(st) for s, st in zip((plant, ctrl), states, strict=True)]
        t = master.t
        master.run(REFERENCE_STEP_S, max_steps=250)
        first = plant.get(SAMPLE)
        for s, b in zip((plant, ctrl), blobs, strict=True):
            s.fmu.setFMUState(s.fmu.deserializeFMUState(b))
        master.t = t
        master.run(REFERENCE_STEP_S, max_steps=250)
        again = plant.get(SAMPLE)
        assert [x.hex() for x in again] == [x.hex() for x in first]
        assert len(blobs[0]) > 1000 and blobs[0][:8] == b"MLFMI3ST"
        for s, st in zip((plant, ctrl), states, strict=True):
            s.fmu.freeFMUState(st)
    finally:
        plant.free()
        ctrl.free()
