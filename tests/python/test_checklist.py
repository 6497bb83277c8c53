"""One test per line of /work/shared/reference/fmi2-checklist.md (reference/fmi2-checklist.md),
asserted on the real archives under dist/ and on their libraries through ctypes, for both
FMUs (the `raw`/`fmu_id` fixtures are parametrized over LauncherPlant and
AttitudeController) unless the line is about one model only.

Lines 28 (no panic crosses the C ABI: catch_unwind around every body, panic = "unwind" in
the release profile) and 29's "no global mutable state" part are covered by the Rust tests
of the layer (crates/fmi-testmodel: panicking model, dlopen/dlclose cycles, nm export
count); 29's independence and unload behaviour on the real FMUs is also checked in
test_threads_and_cycles.py.
"""

import ctypes
import math
import re
import subprocess
import zipfile
from ctypes import byref, c_char_p, c_double, c_int, c_size_t, c_uint, c_void_p

import pytest

from conftest import (
    DISCARD,
    ENV_SENTINEL,
    ERROR,
    FMI2_FUNCTIONS,
    IDS,
    LAST_SUCCESSFUL_TIME,
    OK,
    TERMINATED,
    CallbackFunctions,
)
from slave_helpers import ME_FUNCTIONS, EventInfo, bind_model_exchange, build_testmodel_dir, has_model_exchange

NULL = None


def ids_param():
    return pytest.mark.parametrize("fmu_id", IDS)


# ---- Archive ---------------------------------------------------------------------------


@ids_param()
def test_01_archive_layout(fmu_paths, fmu_id):
    names = zipfile.ZipFile(fmu_paths[fmu_id]).namelist()
    assert "modelDescription.xml" in names
    assert f"binaries/linux64/{fmu_id}.so" in names
    assert not any(n.startswith("binaries/") and "/lib" in n for n in names), "no lib prefix"
    assert "documentation/index.html" in names
    assert any(n.startswith("resources/") for n in names)
    if fmu_id == "LauncherPlant":
        assert "resources/reference_vehicle.json" in names
    for n in names:
        assert n == "modelDescription.xml" or n.split("/")[0] in ("binaries", "resources", "documentation"), n
    doc = zipfile.ZipFile(fmu_paths[fmu_id]).read("documentation/index.html").decode()
    assert "<table>" in doc and fmu_id in doc


@ids_param()
def test_02_zip_entry_names_deflate_no_zip64_no_links(fmu_paths, fmu_id):
    data = fmu_paths[fmu_id].read_bytes()
    assert b"PK\x06\x06" not in data and b"PK\x06\x07" not in data, "ZIP64 end records"
    with zipfile.ZipFile(fmu_paths[fmu_id]) as z:
        assert z.testzip() is None
        for info in z.infolist():
            n = info.filename
            assert "\\" not in n and not n.startswith("/") and not n.startswith("."), n
            assert all(p not in ("", ".", "..") for p in n.split("/")), n
            assert info.compress_type in (zipfile.ZIP_DEFLATED, zipfile.ZIP_STORED), n
            assert info.compress_type == zipfile.ZIP_DEFLATED, n
            assert info.file_size < 0xFFFFFFFF and info.compress_size < 0xFFFFFFFF
            extra, ids = info.extra, []
            while len(extra) >= 4:
                hid, size = int.from_bytes(extra[:2], "little"), int.from_bytes(extra[2:4], "little")
                ids.append(hid)
                extra = extra[4 + size :]
            assert 0x0001 not in ids, f"{n}: ZIP64 extra field"
            mode = info.external_attr >> 16
            assert (mode & 0o170000) in (0, 0o100000), f"{n}: not a regular file (mode {mode:o})"


@ids_param()
def test_03_all_34_functions_exported_and_no_other_fmi2_names(raw, xml_roots, fmu_id):
    """The 34 common and Co-Simulation functions, and the 10 Model Exchange ones exactly when
    the modelDescription declares <ModelExchange>."""
    expected = set(FMI2_FUNCTIONS) | (set(ME_FUNCTIONS) if has_model_exchange(xml_roots[fmu_id]) else set())
    for name in expected:
        assert hasattr(raw.lib, name), name
    out = subprocess.run(["nm", "-D", "--defined-only", str(raw.lib_path)], capture_output=True, text=True, check=True)
    exported = {
        line.split()[-1] for line in out.stdout.splitlines() if line.split() and line.split()[-1].startswith("fmi2")
    }
    assert exported == expected


# ---- modelDescription.xml --------------------------------------------------------------


@ids_param()
def test_04_fmi_version_and_guid(raw, xml_roots, fmu_id):
    root = xml_roots[fmu_id]
    assert root.get("fmiVersion") == "2.0"
    c = raw.instantiate(guid=root.get("guid").encode())
    assert c, raw.messages
    raw.fmi2FreeInstance(c)
    raw.messages.clear()
    bad = raw.instantiate(guid=b"{00000000-0000-0000-0000-000000000000}")
    assert bad is None
    errs = raw.errors()
    assert errs and errs[-1]["status"] == ERROR and "fmuGUID" in errs[-1]["msg"], raw.messages


@ids_param()
def test_05_model_identifier_is_c_identifier_and_library_stem(xml_roots, fmu_paths, fmu_id):
    cs = xml_roots[fmu_id].find("CoSimulation")
    mid = cs.get("modelIdentifier")
    assert mid == fmu_id
    assert re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*", mid)
    assert f"binaries/linux64/{mid}.so" in zipfile.ZipFile(fmu_paths[fmu_id]).namelist()


# FMI 2.0 section 2.2.7: legal (causality, variability) pairs and the initial values allowed.
LEGAL = {
    ("parameter", "fixed"): {"exact"},
    ("parameter", "tunable"): {"exact"},
    ("calculatedParameter", "fixed"): {"approx", "calculated"},
    ("calculatedParameter", "tunable"): {"approx", "calculated"},
    ("input", "discrete"): {None},
    ("input", "continuous"): {None},
    ("output", "constant"): {"exact"},
    ("output", "discrete"): {"exact", "approx", "calculated"},
    ("output", "continuous"): {"exact", "approx", "calculated"},
    ("local", "constant"): {"exact"},
    ("local", "fixed"): {"approx", "calculated"},
    ("local", "tunable"): {"approx", "calculated"},
    ("local", "discrete"): {"exact", "approx", "calculated"},
    ("local", "continuous"): {"exact", "approx", "calculated"},
    ("independent", "continuous"): {None},
}
DEFAULT_INITIAL = {
    "parameter": "exact",
    "calculatedParameter": "calculated",
    "output": "calculated",
    "local": "calculated",
}
TYPES = ("Real", "Integer", "Boolean", "String", "Enumeration")


def scalar_variables(root):
    out = []
    for sv in root.find("ModelVariables").findall("ScalarVariable"):
        (t,) = [c for c in sv if c.tag in TYPES]
        out.append((sv, t))
    return out


def effective_initial(sv):
    c, v, i = sv.get("causality", "local"), sv.get("variability"), sv.get("initial")
    if i is not None or c in ("input", "independent"):
        return i
    return "exact" if v == "constant" else DEFAULT_INITIAL[c]


@ids_param()
def test_06_variability_causality_initial_legal(xml_roots, fmu_id):
    for sv, t in scalar_variables(xml_roots[fmu_id]):
        name, c, v = sv.get("name"), sv.get("causality"), sv.get("variability")
        assert v is not None, f"{name}: variability missing"
        assert c is not None, f"{name}: causality written explicitly"
        if t.tag in ("Integer", "Boolean", "String"):
            assert v != "continuous", name
        assert (c, v) in LEGAL, (name, c, v)
        assert effective_initial(sv) in LEGAL[(c, v)], (name, c, v, sv.get("initial"))
        if c == "parameter":
            assert v in ("fixed", "tunable"), name
        if c == "input":
            assert sv.get("initial") is None, name


@ids_param()
def test_07_start_rules(xml_roots, fmu_id):
    for sv, t in scalar_variables(xml_roots[fmu_id]):
        name, c, ini = sv.get("name"), sv.get("causality"), effective_initial(sv)
        has = t.get("start") is not None
        if c in ("input", "parameter") or ini in ("exact", "approx"):
            assert has, f"{name}: start required"
        if ini == "calculated" or c == "independent":
            assert not has, f"{name}: start forbidden"


@ids_param()
def test_08_model_structure_outputs_and_initial_unknowns(xml_roots, fmu_id):
    root = xml_roots[fmu_id]
    svs = scalar_variables(root)
    ms = root.find("ModelStructure")
    outs = [int(u.get("index")) for u in ms.find("Outputs").findall("Unknown")]
    want = [i + 1 for i, (sv, _) in enumerate(svs) if sv.get("causality") == "output"]
    assert outs == want and len(want) > 0
    iu_el = ms.find("InitialUnknowns")
    iu = [int(u.get("index")) for u in iu_el.findall("Unknown")] if iu_el is not None else []
    want_iu = [
        i + 1
        for i, (sv, _) in enumerate(svs)
        if (sv.get("causality") == "output" and effective_initial(sv) in ("approx", "calculated"))
        or sv.get("causality") == "calculatedParameter"
    ]
    derivatives = [
        i + 1 for i, (sv, _) in enumerate(svs) if sv.find("Real") is not None and sv.find("Real").get("derivative")
    ]
    if has_model_exchange(root):
        # Model Exchange adds the continuous states (the `derivative` attributes' targets, all
        # calculated here) and every state derivative (FMI 2.0.5 section 2.2.8).
        states = {int(svs[i - 1][0].find("Real").get("derivative")) for i in derivatives}
        want_iu = sorted(
            set(want_iu)
            | set(derivatives)
            | {k for k in states if effective_initial(svs[k - 1][0]) in ("approx", "calculated")}
        )
        assert [int(u.get("index")) for u in ms.find("Derivatives").findall("Unknown")] == derivatives
        assert len(derivatives) == len(states) > 0
    else:
        assert ms.find("Derivatives") is None and not derivatives
    assert iu == sorted(set(iu)) == want_iu


@ids_param()
def test_09_dependencies_written_on_purpose(xml_roots, fmu_id):
    """Every output declares its dependencies: the plant's outputs come from its state alone
    (`dependencies=""`); the controller's are the sample of the current point, so each lists
    every input (direct feedthrough, its module doc). With only one side fed through, the
    plant-controller loop is not algebraic (test_09_no_algebraic_loop)."""
    root = xml_roots[fmu_id]
    svs = root.find("ModelVariables").findall("ScalarVariable")
    inputs = [i + 1 for i, sv in enumerate(svs) if sv.get("causality") == "input"]
    # The continuous states: the indices the `derivative` attributes name.
    states = sorted(
        int(sv.find("Real").get("derivative"))
        for sv in svs
        if sv.find("Real") is not None and sv.find("Real").get("derivative")
    )
    ms = root.find("ModelStructure")
    unknowns = ms.find("Outputs").findall("Unknown")
    assert unknowns
    for u in unknowns:
        deps = u.get("dependencies")
        assert deps is not None, f"output index {u.get('index')}: no dependencies attribute"
        if fmu_id == "LauncherPlant":
            # No input: the plant's outputs depend on its state alone; with <ModelExchange> the
            # Real ones list exactly its continuous states (the knowns of Continuous-Time Mode).
            real = svs[int(u.get("index")) - 1].find("Real") is not None
            want = " ".join(map(str, states)) if real and states else ""
        else:
            want = " ".join(map(str, inputs))
        assert deps == want, f"output index {u.get('index')}"
        assert u.get("dependenciesKind") is None or fmu_id != "LauncherPlant"


def test_09_no_algebraic_loop(xml_roots):
    """Connected by name, an output of one FMU that depends on an input fed by the other's
    output that depends on an input fed back would be an algebraic loop: the plant's
    outputs depend on none of its inputs, so there is none."""
    fed_through = {}
    for fmu_id, root in xml_roots.items():
        svs = root.find("ModelVariables").findall("ScalarVariable")
        inputs = {str(i + 1) for i, sv in enumerate(svs) if sv.get("causality") == "input"}
        deps = [u.get("dependencies") for u in root.find("ModelStructure").find("Outputs").findall("Unknown")]
        fed_through[fmu_id] = any(d is None or inputs & set(d.split()) for d in deps)
    assert fed_through == {"LauncherPlant": False, "AttitudeController": True}


NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*(\[[0-9]+(,[0-9]+)*\])?(\.[A-Za-z_][A-Za-z0-9_]*(\[[0-9]+(,[0-9]+)*\])?)*")


@ids_param()
def test_10_structured_names(xml_roots, fmu_id):
    root = xml_roots[fmu_id]
    assert root.get("variableNamingConvention") == "structured"
    names = [sv.get("name") for sv, _ in scalar_variables(root)]
    assert len(names) == len(set(names))
    for n in names:
        assert NAME.fullmatch(n), n


@ids_param()
def test_11_units_declared_and_referenced(xml_roots, fmu_id):
    root = xml_roots[fmu_id]
    declared = {u.get("name"): u for u in root.find("UnitDefinitions").findall("Unit")}
    used = {t.get("unit") for _, t in scalar_variables(root) if t.get("unit")}
    assert used and used <= set(declared), used - set(declared)
    assert set(declared) <= used, "every declared unit is used"
    for must in ("rad", "s") + (("m", "m/s", "kg", "rad/s", "N") if fmu_id == "LauncherPlant" else ("rad/s", "N")):
        assert must in used, must
    assert declared["rad"].find("BaseUnit").get("rad") == "1"
    assert declared["s"].find("BaseUnit").get("s") == "1"


@ids_param()
def test_12_capability_flags_only_where_true(raw, xml_roots, fmu_id):
    cs = xml_roots[fmu_id].find("CoSimulation")
    assert cs.get("canHandleVariableCommunicationStepSize") == "true"
    assert cs.get("canGetAndSetFMUstate") == "true"
    assert cs.get("canSerializeFMUstate") == "true"
    assert cs.get("canNotUseMemoryManagementFunctions") == "true"
    for flag in (
        "needsExecutionTool",
        "canInterpolateInputs",
        "canRunAsynchronuously",
        "providesDirectionalDerivative",
        "canBeInstantiatedOnlyOncePerProcess",
    ):
        assert cs.get(flag) in (None, "false"), flag
    assert cs.get("maxOutputDerivativeOrder") in (None, "0")
    # They are true: variable steps, no memory callbacks (NULL in our struct), FMU states.
    c = raw.instantiate()
    raw.initialize(c)
    t = 0.0
    for h in (0.01, 0.1, 0.037, 0.25):
        assert raw.fmi2DoStep(c, t, h, 1) == OK
        t += h
    s = c_void_p()
    assert raw.fmi2GetFMUstate(c, byref(s)) == OK
    size = c_size_t()
    assert raw.fmi2SerializedFMUstateSize(c, s, byref(size)) == OK and size.value > 0
    assert raw.fmi2FreeFMUstate(c, byref(s)) == OK
    raw.fmi2FreeInstance(c)


@ids_param()
def test_13_log_categories_declared_and_never_null(raw, xml_roots, fmu_id):
    cats = [c.get("name") for c in xml_roots[fmu_id].find("LogCategories").findall("Category")]
    assert {"logStatusError", "logStatusDiscard", "logStatusWarning", "logAll"} <= set(cats)
    c = raw.instantiate(logging_on=True)
    raw.initialize(c)
    for k in range(20):
        raw.fmi2DoStep(c, 0.05 * k, 0.05, 1)
    raw.fmi2DoStep(c, 99.0, 0.05, 1)  # an error
    raw.fmi2FreeInstance(c)
    assert raw.messages
    for m in raw.messages:
        assert m["category"] is not None and m["category"] in cats, m


@ids_param()
def test_14_default_experiment_covers_the_reference_mission(xml_roots, fmu_id):
    de = xml_roots[fmu_id].find("DefaultExperiment")
    assert de is not None
    assert float(de.get("startTime")) == 0.0
    assert float(de.get("stopTime")) >= 500.0
    assert 0.0 < float(de.get("stepSize")) <= 0.1


# ---- Lifecycle -------------------------------------------------------------------------


@ids_param()
def test_15_state_machine_errors_logged(raw):
    def fresh():
        c = raw.instantiate()
        assert c
        raw.messages.clear()
        return c

    # fmi2DoStep before initialization.
    c = fresh()
    assert raw.fmi2DoStep(c, 0.0, 0.1, 1) == ERROR
    assert (
        raw.errors() and "fmi2DoStep" in raw.errors()[-1]["msg"] and "illegal call sequence" in raw.errors()[-1]["msg"]
    )
    raw.fmi2FreeInstance(c)
    # ExitInitializationMode without Enter; GetReal in Instantiated; Terminate in Instantiated.
    for call in (
        lambda c: raw.fmi2ExitInitializationMode(c),
        lambda c: raw.fmi2GetReal(c, (c_uint * 1)(0), 1, (c_double * 1)()),
        lambda c: raw.fmi2Terminate(c),
    ):
        c = fresh()
        assert call(c) == ERROR
        assert raw.errors() and "illegal call sequence" in raw.errors()[-1]["msg"]
        raw.fmi2FreeInstance(c)
    # SetupExperiment / EnterInitializationMode after initialization.
    for call in (
        lambda c: raw.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0),
        lambda c: raw.fmi2EnterInitializationMode(c),
    ):
        c = fresh()
        raw.initialize(c)
        raw.messages.clear()
        assert call(c) == ERROR and raw.errors()
        raw.fmi2FreeInstance(c)
    # After an error only Reset, SetFMUstate, FreeInstance: a getter is refused.
    c = fresh()
    raw.initialize(c)
    assert raw.fmi2DoStep(c, 0.0, -1.0, 1) == ERROR
    raw.messages.clear()
    assert raw.fmi2GetReal(c, (c_uint * 1)(0), 1, (c_double * 1)()) == ERROR
    assert raw.fmi2DoStep(c, 0.0, 0.1, 1) == ERROR
    assert len(raw.errors()) == 2
    assert raw.fmi2Reset(c) == OK
    raw.fmi2FreeInstance(c)


@ids_param()
def test_16_reset_from_every_state(raw, fmu_id):
    pname = "initial.azimuth" if fmu_id == "LauncherPlant" else "guidance.theta1"
    out = "altitude" if fmu_id == "LauncherPlant" else "guidance.desired.pitch"
    start = float(raw.vars[pname].start)

    def reference():
        c = raw.instantiate()
        raw.initialize(c)
        for k in range(40):
            assert raw.fmi2DoStep(c, 0.05 * k, 0.05, 1) == OK
        v = raw.reals(c, [out, "time"])
        raw.fmi2FreeInstance(c)
        return v

    want = reference()
    assert want[1] == pytest.approx(2.0)

    def to_state(c, state):
        assert raw.set(c, pname, start * 0.9) == OK  # a non-start value
        if state == "Instantiated":
            return
        assert raw.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) == OK
        assert raw.fmi2EnterInitializationMode(c) == OK
        if state == "InitializationMode":
            return
        assert raw.fmi2ExitInitializationMode(c) == OK
        assert raw.fmi2DoStep(c, 0.0, 0.5, 1) == OK
        if state == "StepComplete":
            return
        if state == "Terminated":
            assert raw.fmi2Terminate(c) == OK
            return
        assert state == "Error"
        assert raw.fmi2DoStep(c, 0.0, 0.0, 1) == ERROR

    for state in ("Instantiated", "InitializationMode", "StepComplete", "Terminated", "Error"):
        c = raw.instantiate()
        to_state(c, state)
        assert raw.fmi2Reset(c) == OK, (state, raw.messages[-2:])
        # Just instantiated: DoStep is illegal, start values are back, time is 0.
        assert raw.fmi2DoStep(c, 0.0, 0.1, 1) == ERROR
        assert raw.fmi2Reset(c) == OK
        raw.initialize(c)
        assert raw.get(c, pname) == start, state
        assert raw.get(c, "time") == 0.0
        for k in range(40):
            assert raw.fmi2DoStep(c, 0.05 * k, 0.05, 1) == OK
        assert raw.reals(c, [out, "time"]) == want, state
        raw.fmi2FreeInstance(c)


@ids_param()
def test_17_setting_rules(raw, fmu_id, xml_roots):
    fixed = "initial.azimuth" if fmu_id == "LauncherPlant" else "guidance.theta1"
    an_input = "command.u_n" if fmu_id == "LauncherPlant" else "thrust"
    an_output = "altitude" if fmu_id == "LauncherPlant" else "command.u_n"
    c = raw.instantiate()
    # Before Initialization Mode: exact parameters and inputs.
    assert raw.set(c, fixed, 0.5) == OK
    assert raw.set(c, an_input, 0.01) == OK
    raw.initialize(c, params={fixed: 0.6, an_input: 0.0})
    # At StepComplete: inputs yes, fixed parameters no (there are no tunable ones).
    assert raw.set(c, an_input, 0.02) == OK
    raw.messages.clear()
    assert raw.set(c, fixed, 0.7) == ERROR
    (e,) = raw.errors()
    assert fixed in e["msg"] and "may not be set" in e["msg"] and "StepComplete" in e["msg"], e
    raw.fmi2FreeInstance(c)
    assert not any(sv.get("variability") == "tunable" for sv, _ in scalar_variables(xml_roots[fmu_id]))
    # An output, and an unknown value reference, are never settable.
    for what in ("output", "unknown"):
        c = raw.instantiate()
        raw.messages.clear()
        if what == "output":
            st = raw.set(c, an_output, 1.0)
            needle = an_output
        else:
            st = raw.fmi2SetReal(c, (c_uint * 1)(987654), 1, (c_double * 1)(1.0))
            needle = "unknown value reference 987654"
        assert st == ERROR
        assert raw.errors() and needle in raw.errors()[-1]["msg"], raw.messages
        raw.fmi2FreeInstance(c)
    # A Real setter on an Integer variable is refused (type check).
    c = raw.instantiate()
    int_var = next(n for n, v in raw.vars.items() if v.type == "Integer" and v.causality in ("parameter", "input"))
    raw.messages.clear()
    assert raw.fmi2SetReal(c, (c_uint * 1)(raw.vr(int_var)), 1, (c_double * 1)(1.0)) == ERROR
    assert "Integer" in raw.errors()[-1]["msg"]
    raw.fmi2FreeInstance(c)


@ids_param()
def test_18_null_handling(raw, xml_roots, fmu_id):
    vr = (c_uint * 1)(0)
    val = (c_double * 1)()
    # NULL instance: error (nothing to log through), FreeInstance(NULL) does nothing.
    assert raw.fmi2DoStep(NULL, 0.0, 0.1, 1) == ERROR
    assert raw.fmi2GetReal(NULL, vr, 1, val) == ERROR
    assert raw.fmi2SetupExperiment(NULL, 0, 0.0, 0.0, 0, 0.0) == ERROR
    assert raw.fmi2Reset(NULL) == ERROR
    raw.fmi2FreeInstance(NULL)
    # Instantiate: NULL or empty name, NULL GUID, NULL callbacks -> NULL.
    assert (
        raw.fmi2Instantiate(NULL, 1, raw.guid.encode(), raw.resource_uri.encode(), byref(raw.callbacks), 0, 0) is None
    )
    assert raw.instantiate(name=b"") is None
    assert raw.fmi2Instantiate(b"x", 1, NULL, raw.resource_uri.encode(), byref(raw.callbacks), 0, 0) is None
    assert raw.fmi2Instantiate(b"x", 1, raw.guid.encode(), NULL, NULL, 0, 0) is None
    # Model Exchange is offered only by an FMU that declares it (the plant).
    me = raw.instantiate(fmu_type=0)
    assert (me is not None) == has_model_exchange(xml_roots[fmu_id])
    if me is not None:
        raw.fmi2FreeInstance(me)
    # nvr == 0 with NULL arrays is OK; NULL arrays with nvr > 0 are an error.
    c = raw.instantiate()
    raw.initialize(c)
    for f in (
        raw.fmi2GetReal,
        raw.fmi2GetInteger,
        raw.fmi2GetBoolean,
        raw.fmi2GetString,
        raw.fmi2SetReal,
        raw.fmi2SetInteger,
        raw.fmi2SetBoolean,
        raw.fmi2SetString,
    ):
        assert f(c, NULL, 0, NULL) == OK
    raw.messages.clear()
    assert raw.fmi2GetReal(c, NULL, 1, val) == ERROR
    assert "NULL" in raw.errors()[-1]["msg"]
    assert raw.fmi2Reset(c) == OK
    raw.initialize(c)
    assert raw.fmi2GetReal(c, vr, 1, NULL) == ERROR
    raw.fmi2FreeInstance(c)


def test_19_resource_uri_forms_name_copy_and_environment(raws):
    raw = raws["LauncherPlant"]
    res = raw.unzipdir / "resources"
    assert (res / "reference_vehicle.json").is_file()
    path = str(res)
    forms = ["file://" + path, "file:" + path, "file://localhost" + path]
    assert forms[0].startswith("file:///") and forms[1].startswith("file:/") and not forms[1].startswith("file://")
    for uri in forms:
        raw.messages.clear()
        c = raw.instantiate(resources=uri.encode())
        assert c
        assert not raw.errors(), (uri, raw.messages)
        # A relative vehicle file is found only through the decoded resources directory.
        assert raw.set(c, "vehicle.file", "reference_vehicle.json") == OK, (uri, raw.messages)
        raw.fmi2FreeInstance(c)
    # An unusable URI: a warning, the instance is created, relative files are not found there.
    raw.messages.clear()
    c = raw.instantiate(resources=b"http://example.invalid/resources")
    assert c
    assert raw.messages and raw.messages[-1]["status"] == 1 and "not a file" in raw.messages[-1]["msg"]
    raw.fmi2FreeInstance(c)
    # The instance name and callbacks are copied; componentEnvironment is passed back unchanged.
    name = ctypes.create_string_buffer(b"original-name")
    cb = CallbackFunctions(logger=raw._logger, componentEnvironment=ENV_SENTINEL)
    c = raw.fmi2Instantiate(name, 1, raw.guid.encode(), raw.resource_uri.encode(), byref(cb), 0, 0)
    assert c
    name.value = b"CLOBBERED"
    cb.componentEnvironment = 0
    raw.messages.clear()
    assert raw.fmi2DoStep(c, 0.0, 0.1, 1) == ERROR
    m = raw.messages[-1]
    assert m["name"] == "original-name" and m["env"] == ENV_SENTINEL, m
    raw.fmi2FreeInstance(c)


def test_20_get_string_pointers_owned_by_the_instance(raws):
    raw = raws["LauncherPlant"]
    c = raw.instantiate()
    raw.initialize(c, params={"vehicle.file": "reference_vehicle.json"})
    vrs = (c_uint * 2)(raw.vr("vehicle.file"), raw.vr("vehicle.file"))
    out = (c_char_p * 2)()
    assert raw.fmi2GetString(c, vrs, 2, out) == OK
    assert out[0] == out[1] == b"reference_vehicle.json"
    p0 = ctypes.cast(out, ctypes.POINTER(c_void_p))[0]
    # Valid (and unchanged) until the next call on the instance: read it after other calls.
    assert raw.fmi2DoStep(c, 0.0, 0.1, 1) == OK
    assert ctypes.string_at(p0) == b"reference_vehicle.json"
    raw.fmi2FreeInstance(c)
    # The controller has no String variables: an empty request is OK, any vr an error.
    ctl = raws["AttitudeController"]
    c = ctl.instantiate()
    ctl.initialize(c)
    assert ctl.fmi2GetString(c, NULL, 0, NULL) == OK
    assert ctl.fmi2GetString(c, (c_uint * 1)(0), 1, (c_char_p * 1)()) == ERROR
    ctl.fmi2FreeInstance(c)


@ids_param()
def test_21_types_platform_and_version(raw):
    assert raw.fmi2GetTypesPlatform() == b"default"
    assert raw.fmi2GetVersion() == b"2.0"


@ids_param()
def test_22_do_step_size_exact_arrival_and_stop_time(raw, fmu_id):
    for h in (0.0, -0.1, float("nan"), float("inf")):
        c = raw.instantiate()
        raw.initialize(c)
        raw.messages.clear()
        assert raw.fmi2DoStep(c, 0.0, h, 1) == ERROR, h
        assert "communicationStepSize" in raw.errors()[-1]["msg"]
        raw.fmi2FreeInstance(c)
    c = raw.instantiate()
    raw.initialize(c, stop=1.0)
    t = 0.0
    for h in (0.0123, 0.3, 0.0077, 0.25):  # not multiples of the internal step
        assert raw.fmi2DoStep(c, t, h, 1) == OK
        t += h
        assert raw.get(c, "time") == t  # arrives exactly at tc + h
    # Rounding drift in tc is tolerated.
    assert raw.fmi2DoStep(c, t + 1e-13, 0.1, 1) == OK
    t += 0.1
    # A step past the declared stop time is an error.
    raw.messages.clear()
    assert raw.fmi2DoStep(c, t, 1.0, 1) == ERROR
    assert "stop time" in raw.errors()[-1]["msg"]
    raw.fmi2FreeInstance(c)
    # A wrong communication point is an error.
    c = raw.instantiate()
    raw.initialize(c)
    assert raw.fmi2DoStep(c, 0.5, 0.1, 1) == ERROR
    raw.fmi2FreeInstance(c)
    if fmu_id == "LauncherPlant":
        # One long step equals many short ones to integration accuracy.
        def alt(steps):
            c = raw.instantiate()
            raw.initialize(c)
            t = 0.0
            for h in steps:
                assert raw.fmi2DoStep(c, t, h, 1) == OK
                t += h
            a = raw.reals(c, ["altitude", "speed"])
            raw.fmi2FreeInstance(c)
            return a

        one, many = alt([1.0]), alt([0.1] * 10)
        assert one == pytest.approx(many, rel=1e-9)


def test_23_status_after_discard_plant_horizontal_lift_off(raws):
    """The plant made to fail on purpose: initial.pitch = 0 (horizontal at lift-off, 1 m
    up) hits the ground. Measured with 0.1 s steps: the step from t = 0.4 s returns
    fmi2Discard ("ground impact at t = 0.4.. s", the altitude is checked after every
    internal sub-step); fmi2Terminated is true, fmi2LastSuccessfulTime is 0.4 (the start of
    the discarded step), the outputs stay readable at t = 0.4 (still above the ground),
    further steps are refused, Terminate is OK."""
    raw = raws["LauncherPlant"]
    raw.messages.clear()
    c = raw.instantiate()
    # Normal operation: every setup/get/set call returns OK (not Warning).
    assert raw.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) == OK
    assert raw.fmi2EnterInitializationMode(c) == OK
    assert raw.set(c, "initial.pitch", 0.0) == OK
    assert raw.fmi2ExitInitializationMode(c) == OK
    assert raw.fmi2SetReal(c, (c_uint * 1)(raw.vr("command.u_n")), 1, (c_double * 1)(0.0)) == OK
    assert not raw.messages
    t, h, st = 0.0, 0.1, OK
    for _ in range(200):
        st = raw.fmi2DoStep(c, t, h, 1)
        if st != OK:
            break
        t += h
    assert st == DISCARD, (st, raw.messages[-2:])
    assert t == pytest.approx(0.4)
    assert 0.0 <= raw.get(c, "altitude") < 1.0  # the last good outputs, just above the ground
    m = raw.messages[-1]
    assert m["status"] == DISCARD and m["category"] == "logStatusDiscard" and "flight failure" in m["msg"], m
    term = c_int(0)
    assert raw.fmi2GetBooleanStatus(c, TERMINATED, byref(term)) == OK and term.value == 1
    last = c_double(-1.0)
    assert raw.fmi2GetRealStatus(c, LAST_SUCCESSFUL_TIME, byref(last)) == OK and last.value == t
    assert raw.get(c, "time") == t
    assert math.isfinite(raw.get(c, "altitude"))
    assert raw.fmi2DoStep(c, t, h, 1) == ERROR  # StepFailed: no more steps
    raw.fmi2FreeInstance(c)
    c = raw.instantiate()
    raw.initialize(c, params={"initial.pitch": 0.0})
    tt = 0.0
    while raw.fmi2DoStep(c, tt, h, 1) == OK:
        tt += h
    assert tt == t
    assert raw.fmi2Terminate(c) == OK
    raw.fmi2FreeInstance(c)
    # In normal operation, fmi2Terminated is false and the other status kinds are Discard.
    c = raw.instantiate()
    raw.initialize(c)
    assert raw.fmi2DoStep(c, 0.0, 0.1, 1) == OK
    assert raw.fmi2GetBooleanStatus(c, TERMINATED, byref(term)) == OK and term.value == 0
    assert raw.fmi2GetRealStatus(c, LAST_SUCCESSFUL_TIME, byref(last)) == OK and last.value == 0.1
    s = c_int()
    assert raw.fmi2GetStatus(c, 0, byref(s)) == DISCARD
    raw.fmi2FreeInstance(c)


@ids_param()
def test_24_unsupported_functions_return_error(raw):
    c = raw.instantiate()
    raw.initialize(c)
    calls = {
        "fmi2GetDirectionalDerivative": lambda: raw.fmi2GetDirectionalDerivative(c, NULL, 0, NULL, 0, NULL, NULL),
        "fmi2SetRealInputDerivatives": lambda: raw.fmi2SetRealInputDerivatives(c, NULL, 0, NULL, NULL),
        "fmi2GetRealOutputDerivatives": lambda: raw.fmi2GetRealOutputDerivatives(c, NULL, 0, NULL, NULL),
        "fmi2CancelStep": lambda: raw.fmi2CancelStep(c),
    }
    for name, call in calls.items():
        raw.messages.clear()
        assert call() == ERROR, name
        assert raw.errors() and name in raw.errors()[-1]["msg"] and "not supported" in raw.errors()[-1]["msg"]
        assert raw.fmi2Reset(c) == OK
        raw.initialize(c)
    raw.fmi2FreeInstance(c)


@ids_param()
def test_25_fmu_state_allocation_reuse_free_serialize(raw):
    c = raw.instantiate()
    raw.initialize(c)
    for k in range(10):
        assert raw.fmi2DoStep(c, 0.05 * k, 0.05, 1) == OK
    s = c_void_p()
    assert raw.fmi2GetFMUstate(c, byref(s)) == OK and s.value  # allocates
    p = s.value
    assert raw.fmi2DoStep(c, 0.5, 0.05, 1) == OK
    assert raw.fmi2GetFMUstate(c, byref(s)) == OK and s.value == p  # reuses
    assert raw.fmi2FreeFMUstate(c, NULL) == OK
    empty = c_void_p()
    assert raw.fmi2FreeFMUstate(c, byref(empty)) == OK
    size = c_size_t()
    assert raw.fmi2SerializedFMUstateSize(c, s, byref(size)) == OK
    buf = ctypes.create_string_buffer(size.value)
    assert raw.fmi2SerializeFMUstate(c, s, buf, size.value) == OK
    assert buf.raw[:8] == b"MLFMI2ST"
    small = ctypes.create_string_buffer(size.value - 1)
    assert raw.fmi2SerializeFMUstate(c, s, small, size.value - 1) == ERROR
    assert raw.fmi2Reset(c) == OK
    # Deserialize into a new state, restore, step: same numbers as from the original.
    d = c_void_p()
    assert raw.fmi2DeSerializeFMUstate(c, buf, size.value, byref(d)) == OK and d.value and d.value != p
    outs = [n for n, v in raw.vars.items() if v.causality == "output" and v.type == "Real"]

    def step_from(state):
        assert raw.fmi2SetFMUstate(c, state) == OK
        assert raw.get(c, "time") == pytest.approx(0.55)
        for _ in range(10):
            assert raw.fmi2DoStep(c, raw.get(c, "time"), 0.05, 1) == OK
        return raw.reals(c, outs)

    assert step_from(s) == step_from(d) == step_from(s)
    # Corrupted bytes are refused.
    bad = ctypes.create_string_buffer(b"XXXXXXXX" + buf.raw[8:])
    raw.messages.clear()
    e = c_void_p()
    assert raw.fmi2DeSerializeFMUstate(c, bad, size.value, byref(e)) == ERROR
    assert "magic" in raw.errors()[-1]["msg"]
    assert raw.fmi2Reset(c) == OK
    assert raw.fmi2FreeFMUstate(c, byref(s)) == OK and s.value is None
    assert raw.fmi2FreeFMUstate(c, byref(d)) == OK
    raw.fmi2FreeInstance(c)


# ---- Logging ---------------------------------------------------------------------------


@ids_param()
def test_26_logger_called_with_percent_s_and_message_with_percent(raw):
    c = raw.instantiate(name=b"inst-100%")
    cats = (c_char_p * 1)(b"100%s%n%d")
    raw.messages.clear()
    assert raw.fmi2SetDebugLogging(c, 1, 1, cats) == ERROR
    m = raw.errors()[-1]
    assert m["fmt"] == b"%s"
    assert "100%s%n%d" in m["msg"] and "unknown log category" in m["msg"]
    assert m["name"] == "inst-100%"
    raw.fmi2FreeInstance(c)
    assert raw.messages and all(m["fmt"] == b"%s" for m in raw.messages)


@ids_param()
def test_27_logging_on_and_set_debug_logging_honoured(raw, fmu_id):
    # loggingOn = false: no OK-level message at all, but errors still arrive.
    raw.messages.clear()
    c = raw.instantiate(logging_on=False)
    raw.initialize(c)
    for k in range(60):
        raw.fmi2DoStep(c, 0.05 * k, 0.05, 1)
    assert not [m for m in raw.messages if m["status"] == OK]
    assert raw.fmi2DoStep(c, 0.0, 0.05, 1) == ERROR
    assert raw.errors()
    raw.fmi2FreeInstance(c)
    # loggingOn = true: informational messages arrive ("instantiated").
    raw.messages.clear()
    c = raw.instantiate(logging_on=True)
    assert any(m["status"] == OK and "instantiated" in m["msg"] for m in raw.messages)
    # fmi2SetDebugLogging(false) for all categories silences them ...
    assert raw.fmi2SetDebugLogging(c, 0, 0, NULL) == OK
    raw.messages.clear()
    raw.initialize(c)
    for k in range(60):
        assert raw.fmi2DoStep(c, 0.05 * k, 0.05, 1) == OK
    assert not raw.messages
    # ... and switching one model category on brings exactly that category.
    cat = b"logStep" if fmu_id == "LauncherPlant" else b"logPhases"
    assert raw.fmi2SetDebugLogging(c, 1, 1, (c_char_p * 1)(cat)) == OK
    for k in range(60, 160):  # to 8 s: uncontrolled, the plant tumbles (Discard) at about 10 s
        assert raw.fmi2DoStep(c, 0.05 * k, 0.05, 1) == OK
    assert raw.messages and {m["category"] for m in raw.messages} == {cat.decode()}
    raw.fmi2FreeInstance(c)


# ---- Model Exchange ----------------------------------------------------------------------
# The layer's ME functions through fmpy's own ME master, on the layer's test model (a
# spring-mass with a wall, crates/fmi-testmodel), against the closed form; and on the dist
# FMUs that declare <ModelExchange> (skipped with a message for those that do not).


@pytest.fixture(scope="module")
def testmodel(tmp_path_factory):
    return str(build_testmodel_dir(tmp_path_factory.mktemp("fmi_testmodel")))


def damped(k, c, m, force, x0, v0, t):
    """The closed form of m x'' + c x' + k x = force from (x0, v0), after t (numpy or float)."""
    import numpy as np

    w0 = math.sqrt(k / m)
    zeta = c / (2.0 * math.sqrt(k * m))
    wd = w0 * math.sqrt(1.0 - zeta * zeta)
    xe = force / k
    a = x0 - xe
    b = (v0 + zeta * w0 * a) / wd
    e, s, co = np.exp(-zeta * w0 * t), np.sin(wd * t), np.cos(wd * t)
    return xe + e * (a * co + b * s), e * ((-zeta * w0 * a + wd * b) * co + (-zeta * w0 * b - wd * a) * s)


def test_me_testmodel_validates_for_both_interfaces(testmodel):
    from fmpy import read_model_description
    from fmpy.validation import validate_fmu

    assert validate_fmu(testmodel) == []
    md = read_model_description(testmodel)
    assert md.modelExchange is not None and md.coSimulation is not None
    assert md.numberOfEventIndicators == 1 and md.numberOfContinuousStates == 2
    assert [d.variable.name for d in md.derivatives] == ["v", "a"]
    assert [d.variable.derivative.name for d in md.derivatives] == ["x", "v"]


def test_me_testmodel_cvode_and_euler_match_the_closed_form(testmodel):
    """CVODE (rtol 1e-10): 7.7e-9 m over 10 s; explicit Euler, first order: 0.0387 m at
    10 ms, 0.0189 at 5 ms, 0.0093 at 2.5 ms (the error halves with the step)."""
    import numpy as np
    from fmpy import simulate_fmu

    r = simulate_fmu(
        testmodel, fmi_type="ModelExchange", solver="CVode", stop_time=10.0, output_interval=0.01,
        output=["x", "v"], relative_tolerance=1e-10,
    )  # fmt: skip
    x, v = damped(4.0, 0.4, 1.0, 0.0, 1.0, 0.0, r["time"])
    err = float(np.max(np.abs(r["x"] - x)))
    print(f"\nfmpy ME CVode: worst |x error| {err:.2e} m")
    assert len(r) == 1001 and err < 2e-8
    errors = []
    for h in (0.01, 0.005, 0.0025):
        r = simulate_fmu(
            testmodel, fmi_type="ModelExchange", solver="Euler", stop_time=10.0, step_size=h, output_interval=h,
            output=["x"],
        )  # fmt: skip
        x, _ = damped(4.0, 0.4, 1.0, 0.0, 1.0, 0.0, r["time"])
        errors.append(float(np.max(np.abs(r["x"] - x))))
    print(f"fmpy ME Euler: worst |x error| {errors} m at 10, 5, 2.5 ms")
    assert 0.03 < errors[0] < 0.05
    assert all(1.9 < a / b < 2.1 for a, b in zip(errors, errors[1:], strict=False)), errors


def test_me_testmodel_state_and_time_events_under_cvode(testmodel):
    """The wall (a state event, CVODE's root finding on the event indicator) and the step
    force (a time event, nextEventTime): 5.4e-9 m and 3.6e-9 m from the closed form."""
    from fmpy import simulate_fmu

    common = dict(fmi_type="ModelExchange", solver="CVode", output_interval=0.01, relative_tolerance=1e-10)
    r = simulate_fmu(
        testmodel, stop_time=3.0, output=["x", "v", "bounces"], start_values={"c": 0.0, "wall.x": -0.5}, **common
    )
    t_bounce = math.pi / 3.0  # x = cos 2t reaches -0.5
    x, v = damped(4.0, 0.0, 1.0, 0.0, -0.5, 0.8 * 2.0 * math.sin(2.0 * t_bounce), 3.0 - t_bounce)
    print(f"\nfmpy ME CVode bounce: x error {r['x'][-1] - x:.2e} m, v error {r['v'][-1] - v:.2e} m/s")
    assert r["bounces"][-1] == 1
    assert abs(r["x"][-1] - x) < 1.5e-8 and abs(r["v"][-1] - v) < 6e-8
    r = simulate_fmu(
        testmodel, stop_time=4.0, output=["x", "v"], start_values={"force.stepTime": 1.5, "force.step": 2.0}, **common
    )
    x1, v1 = damped(4.0, 0.4, 1.0, 0.0, 1.0, 0.0, 1.5)
    x, v = damped(4.0, 0.4, 1.0, 2.0, x1, v1, 2.5)
    print(f"fmpy ME CVode time event: x error {r['x'][-1] - x:.2e} m, v error {r['v'][-1] - v:.2e} m/s")
    assert abs(r["x"][-1] - x) < 1e-8 and abs(r["v"][-1] - v) < 4e-8


def test_me_testmodel_euler_finds_the_bounce_after_the_step(testmodel):
    """Euler has no root finding: the event indicator's sign change is seen at the end of a
    step (fmi2CompletedIntegratorStep asks for the event there), so x(3 s) is off by
    1.9 mm at 1 ms and 1.2 mm at 0.5 ms."""
    from fmpy import simulate_fmu

    t_bounce = math.pi / 3.0
    x, _ = damped(4.0, 0.0, 1.0, 0.0, -0.5, 0.8 * 2.0 * math.sin(2.0 * t_bounce), 3.0 - t_bounce)
    errs = []
    for h in (1e-3, 5e-4):
        r = simulate_fmu(
            testmodel, fmi_type="ModelExchange", solver="Euler", stop_time=3.0, step_size=h, output_interval=h,
            output=["x", "bounces"], start_values={"c": 0.0, "wall.x": -0.5},
        )  # fmt: skip
        assert r["bounces"][-1] == 1
        errs.append(abs(r["x"][-1] - x))
    assert 1.5e-3 < errs[0] < 2.5e-3 and 0.9e-3 < errs[1] < 1.5e-3, errs


@ids_param()
def test_me_dist_fmus_through_the_model_exchange_functions(raw, xml_roots, fmu_id):
    """For an FMU that declares <ModelExchange>: instantiated as fmi2ModelExchange it goes
    through initialization, the event iteration and Continuous-Time Mode, with nx states
    and derivatives that are finite; instantiated as fmi2CoSimulation it refuses the ME
    functions."""
    if not has_model_exchange(xml_roots[fmu_id]):
        pytest.skip(f"{fmu_id}.fmu declares no <ModelExchange> (Co-Simulation only)")
    assert bind_model_exchange(raw.lib), "ME functions missing"
    root = xml_roots[fmu_id]
    nx = len(root.find("ModelStructure").find("Derivatives").findall("Unknown"))
    ni = int(root.get("numberOfEventIndicators"))
    c = raw.instantiate(fmu_type=0)
    assert c, raw.messages[-3:]
    raw.initialize(c)
    info = EventInfo()
    for _ in range(10):
        assert raw.fmi2NewDiscreteStates(c, byref(info)) == OK, raw.messages[-3:]
        if not info.newDiscreteStatesNeeded:
            break
    assert not info.newDiscreteStatesNeeded and not info.terminateSimulation
    assert raw.fmi2EnterContinuousTimeMode(c) == OK
    x, dx, z = (c_double * nx)(), (c_double * nx)(), (c_double * max(ni, 1))()
    assert raw.fmi2GetContinuousStates(c, x, nx) == OK
    assert raw.fmi2SetTime(c, 0.0) == OK
    assert raw.fmi2SetContinuousStates(c, x, nx) == OK
    assert raw.fmi2GetDerivatives(c, dx, nx) == OK
    assert raw.fmi2GetEventIndicators(c, z, ni) == OK
    assert all(math.isfinite(v) for v in list(x) + list(dx) + list(z)[:ni])
    assert raw.fmi2GetDerivatives(c, dx, nx + 1) == ERROR
    assert any(f"nx = {nx + 1} given, {nx} expected" in m["msg"] for m in raw.messages), raw.messages[-2:]
    raw.fmi2FreeInstance(c)
    # A Co-Simulation instance refuses the ME functions: in Initialization Mode, a state both
    # interfaces share, for being of the other interface; in Step Complete, a CS-only state,
    # already for the state.
    c = raw.instantiate(fmu_type=1)
    assert raw.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) == OK
    assert raw.fmi2EnterInitializationMode(c) == OK
    raw.messages.clear()
    assert raw.fmi2GetContinuousStates(c, x, nx) == ERROR
    assert any("a function of fmi2ModelExchange only" in m["msg"] for m in raw.messages), raw.messages[-2:]
    raw.fmi2FreeInstance(c)
    c = raw.instantiate(fmu_type=1)
    raw.initialize(c)
    raw.messages.clear()
    assert raw.fmi2GetContinuousStates(c, x, nx) == ERROR
    assert any("state StepComplete" in m["msg"] for m in raw.messages), raw.messages[-2:]
    raw.fmi2FreeInstance(c)


@ids_param()
def test_me_dist_fmus_refuse_model_exchange_when_co_simulation_only(raw, xml_roots, fmu_id):
    if has_model_exchange(xml_roots[fmu_id]):
        pytest.skip(f"{fmu_id}.fmu declares <ModelExchange>")
    raw.messages.clear()
    assert not raw.instantiate(fmu_type=0)
    assert any(
        m["status"] == ERROR and "fmuType 0 requested" in m["msg"] and "only fmi2CoSimulation" in m["msg"]
        for m in raw.messages
    ), raw.messages
