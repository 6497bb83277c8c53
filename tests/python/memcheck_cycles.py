"""Run under valgrind memcheck by test_memcheck.py: CYCLES cycles of dlopen / instantiate /
initialise / step / FMU state get-serialize-deserialize-set-free / an error and reset /
terminate / free / dlclose of each FMU library given, through plain ctypes (no fmpy or
numpy, to keep the interpreter small under valgrind). For an FMU whose modelDescription
declares <ModelExchange> each cycle also runs a Model Exchange instance: initialization,
event iteration, Continuous-Time Mode, explicit Euler steps through fmi2SetTime /
fmi2SetContinuousStates / fmi2GetDerivatives / fmi2GetEventIndicators /
fmi2CompletedIntegratorStep, an event, an FMU-state round trip, two logged errors (a NaN
state, a wrong nx) and a reset.

Usage: memcheck_cycles.py UNZIPDIR... [CYCLES]"""

import _ctypes
import ctypes
import pathlib
import sys
import xml.etree.ElementTree as ET
from ctypes import CFUNCTYPE, POINTER, Structure, byref, c_char_p, c_double, c_int, c_size_t, c_uint, c_void_p

LOGGER = CFUNCTYPE(None, c_void_p, c_char_p, c_int, c_char_p, c_char_p, c_char_p)
LOGGED = []


class Callbacks(Structure):
    _fields_ = [
        ("logger", LOGGER),
        ("allocateMemory", c_void_p),
        ("freeMemory", c_void_p),
        ("stepFinished", c_void_p),
        ("componentEnvironment", c_void_p),
    ]


def log(env, name, status, category, fmt, msg):
    LOGGED.append(status)


CB = Callbacks(logger=LOGGER(log))


class EventInfo(Structure):
    _fields_ = [
        ("newDiscreteStatesNeeded", c_int),
        ("terminateSimulation", c_int),
        ("nominalsOfContinuousStatesChanged", c_int),
        ("valuesOfContinuousStatesChanged", c_int),
        ("nextEventTimeDefined", c_int),
        ("nextEventTime", c_double),
    ]


def me_cycle(lib, root, unzipdir):
    """The Model Exchange part of a cycle (see the module documentation); returns the number
    of errors it logged on purpose."""
    P = c_void_p
    D = POINTER(c_double)
    for f, args in [
        ("fmi2EnterEventMode", [P]),
        ("fmi2NewDiscreteStates", [P, POINTER(EventInfo)]),
        ("fmi2EnterContinuousTimeMode", [P]),
        ("fmi2CompletedIntegratorStep", [P, c_int, POINTER(c_int), POINTER(c_int)]),
        ("fmi2SetTime", [P, c_double]),
        ("fmi2SetContinuousStates", [P, D, c_size_t]),
        ("fmi2GetDerivatives", [P, D, c_size_t]),
        ("fmi2GetEventIndicators", [P, D, c_size_t]),
        ("fmi2GetContinuousStates", [P, D, c_size_t]),
        ("fmi2GetNominalsOfContinuousStates", [P, D, c_size_t]),
    ]:
        getattr(lib, f).restype, getattr(lib, f).argtypes = c_int, args
    nx = len(root.find("ModelStructure").find("Derivatives").findall("Unknown"))
    ni = int(root.get("numberOfEventIndicators"))
    c = lib.fmi2Instantiate(
        b"memcheck-me", 0, root.get("guid").encode(), (unzipdir / "resources").as_uri().encode(), byref(CB), 0, 1
    )
    assert c
    assert lib.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) == 0
    assert lib.fmi2EnterInitializationMode(c) == 0
    assert lib.fmi2ExitInitializationMode(c) == 0
    info = EventInfo()

    def iterate():
        for _ in range(10):
            assert lib.fmi2NewDiscreteStates(c, byref(info)) == 0
            if not info.newDiscreteStatesNeeded:
                break
        assert lib.fmi2EnterContinuousTimeMode(c) == 0

    iterate()
    x, dx, z = (c_double * nx)(), (c_double * nx)(), (c_double * max(ni, 1))()
    nominal = (c_double * nx)()
    assert lib.fmi2GetNominalsOfContinuousStates(c, nominal, nx) == 0
    assert lib.fmi2GetContinuousStates(c, x, nx) == 0
    enter, term = c_int(0), c_int(0)
    t, h = 0.0, 1e-3
    for _ in range(5):
        assert lib.fmi2SetTime(c, t) == 0
        assert lib.fmi2SetContinuousStates(c, x, nx) == 0
        assert lib.fmi2GetDerivatives(c, dx, nx) == 0
        assert lib.fmi2GetEventIndicators(c, z, ni) == 0
        for i in range(nx):
            x[i] += h * dx[i]
        t += h
        assert lib.fmi2CompletedIntegratorStep(c, 1, byref(enter), byref(term)) == 0
    assert lib.fmi2EnterEventMode(c) == 0
    iterate()
    st, size = c_void_p(None), c_size_t()
    assert lib.fmi2GetFMUstate(c, byref(st)) == 0
    assert lib.fmi2SerializedFMUstateSize(c, st, byref(size)) == 0
    buf = ctypes.create_string_buffer(size.value)
    assert lib.fmi2SerializeFMUstate(c, st, buf, size.value) == 0
    st2 = c_void_p(None)
    assert lib.fmi2DeSerializeFMUstate(c, buf, size.value, byref(st2)) == 0
    assert lib.fmi2SetFMUstate(c, st2) == 0
    assert lib.fmi2FreeFMUstate(c, byref(st)) == 0
    x[0] = float("nan")
    assert lib.fmi2SetContinuousStates(c, x, nx) == 3  # logged, naming the state
    assert lib.fmi2SetFMUstate(c, st2) == 0  # out of Error
    assert lib.fmi2GetDerivatives(c, dx, nx + 1) == 3  # a wrong nx, logged
    assert lib.fmi2Reset(c) == 0
    lib.fmi2FreeInstance(c)  # frees st2 too
    return 2


def cycle(unzipdir):
    """One cycle of an FMU; returns the number of errors it logged on purpose."""
    root = ET.parse(unzipdir / "modelDescription.xml").getroot()
    ident = root.find("CoSimulation").get("modelIdentifier")
    vrs = {sv.get("name"): int(sv.get("valueReference")) for sv in root.iter("ScalarVariable")}
    lib = ctypes.CDLL(str(unzipdir / "binaries" / "linux64" / f"{ident}.so"))
    P = c_void_p
    lib.fmi2Instantiate.restype = P
    lib.fmi2Instantiate.argtypes = [c_char_p, c_int, c_char_p, c_char_p, POINTER(Callbacks), c_int, c_int]
    for f in [
        "fmi2SetupExperiment",
        "fmi2EnterInitializationMode",
        "fmi2ExitInitializationMode",
        "fmi2DoStep",
        "fmi2Terminate",
        "fmi2Reset",
        "fmi2GetReal",
        "fmi2SetReal",
        "fmi2SetString",
        "fmi2GetFMUstate",
        "fmi2SetFMUstate",
        "fmi2FreeFMUstate",
        "fmi2SerializedFMUstateSize",
        "fmi2SerializeFMUstate",
        "fmi2DeSerializeFMUstate",
        "fmi2GetString",
    ]:
        getattr(lib, f).restype = c_int
    lib.fmi2SetupExperiment.argtypes = [P, c_int, c_double, c_double, c_int, c_double]
    lib.fmi2DoStep.argtypes = [P, c_double, c_double, c_int]
    lib.fmi2FreeInstance.argtypes = [P]
    for f in ["fmi2EnterInitializationMode", "fmi2ExitInitializationMode", "fmi2Terminate", "fmi2Reset"]:
        getattr(lib, f).argtypes = [P]
    lib.fmi2GetReal.argtypes = lib.fmi2SetReal.argtypes = [P, POINTER(c_uint), c_size_t, POINTER(c_double)]
    lib.fmi2SetString.argtypes = lib.fmi2GetString.argtypes = [P, POINTER(c_uint), c_size_t, POINTER(c_char_p)]
    lib.fmi2GetFMUstate.argtypes = lib.fmi2FreeFMUstate.argtypes = [P, POINTER(c_void_p)]
    lib.fmi2SetFMUstate.argtypes = [P, c_void_p]
    lib.fmi2SerializedFMUstateSize.argtypes = [P, c_void_p, POINTER(c_size_t)]
    lib.fmi2SerializeFMUstate.argtypes = [P, c_void_p, c_char_p, c_size_t]
    lib.fmi2DeSerializeFMUstate.argtypes = [P, c_char_p, c_size_t, POINTER(c_void_p)]

    c = lib.fmi2Instantiate(
        b"memcheck", 1, root.get("guid").encode(), (unzipdir / "resources").as_uri().encode(), byref(CB), 0, 1
    )
    assert c
    assert lib.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) == 0
    assert lib.fmi2EnterInitializationMode(c) == 0
    if ident == "LauncherPlant":
        vr = (c_uint * 1)(vrs["vehicle.file"])
        assert lib.fmi2SetString(c, vr, 1, (c_char_p * 1)(b"reference_vehicle.json")) == 0
        assert lib.fmi2SetString(c, vr, 1, (c_char_p * 1)(b"/nonexistent.json")) == 3  # logged error
        assert lib.fmi2Reset(c) == 0
        assert lib.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) == 0
        assert lib.fmi2EnterInitializationMode(c) == 0
        out = (c_char_p * 1)()
    assert lib.fmi2ExitInitializationMode(c) == 0
    t = 0.0
    for _ in range(3):
        assert lib.fmi2DoStep(c, t, 0.01, 1) == 0
        t += 0.01
    st, size = c_void_p(None), c_size_t()
    assert lib.fmi2GetFMUstate(c, byref(st)) == 0
    assert lib.fmi2SerializedFMUstateSize(c, st, byref(size)) == 0
    buf = ctypes.create_string_buffer(size.value)
    assert lib.fmi2SerializeFMUstate(c, st, buf, size.value) == 0
    st2 = c_void_p(None)
    assert lib.fmi2DeSerializeFMUstate(c, buf, size.value, byref(st2)) == 0
    assert lib.fmi2DoStep(c, t, 0.01, 1) == 0
    assert lib.fmi2SetFMUstate(c, st2) == 0
    assert lib.fmi2FreeFMUstate(c, byref(st)) == 0
    # st2 is left for fmi2FreeInstance to free.
    if ident == "LauncherPlant":
        assert lib.fmi2GetString(c, (c_uint * 1)(vrs["vehicle.file"]), 1, out) == 0
    vals = (c_double * 1)()
    assert lib.fmi2GetReal(c, (c_uint * 1)(vrs["time"]), 1, vals) == 0
    assert lib.fmi2DoStep(c, t, -1.0, 1) == 3  # an error path, logged
    assert lib.fmi2Reset(c) == 0
    assert lib.fmi2Terminate(c) == 3  # illegal in Instantiated: logged
    lib.fmi2FreeInstance(c)
    errors = 3 if ident == "LauncherPlant" else 2
    if root.find("ModelExchange") is not None:
        errors += me_cycle(lib, root, unzipdir)
    handle = lib._handle
    del lib
    _ctypes.dlclose(handle)
    return errors


def main():
    args = sys.argv[1:]
    n = int(args.pop()) if args and args[-1].isdigit() else 100
    dirs = [pathlib.Path(a) for a in args]
    expected = 0
    for _ in range(n):
        for d in dirs:
            expected += cycle(d)
    assert LOGGED.count(3) == expected, (LOGGED.count(3), expected)
    maps = open("/proc/self/maps").read()
    for d in dirs:
        assert str(d) not in maps, f"{d} still mapped after dlclose"
    me = sum(ET.parse(d / "modelDescription.xml").getroot().find("ModelExchange") is not None for d in dirs)
    print(f"memcheck_cycles: {n} cycles of {len(dirs)} FMUs ({me} also as Model Exchange) done")


if __name__ == "__main__":
    main()
