"""Run under valgrind memcheck by test_memcheck.py: CYCLES cycles of dlopen / instantiate /
initialise / step / FMU state get-serialize-deserialize-set-free / an error and reset /
terminate / free / dlclose of both FMU libraries, through plain ctypes (no fmpy or numpy,
to keep the interpreter small under valgrind).

Usage: memcheck_cycles.py UNZIPDIR_PLANT UNZIPDIR_CONTROLLER [CYCLES]"""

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


def cycle(unzipdir):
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
    handle = lib._handle
    del lib
    _ctypes.dlclose(handle)


def main():
    dirs = [pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])]
    n = int(sys.argv[3]) if len(sys.argv) > 3 else 100
    for _ in range(n):
        for d in dirs:
            cycle(d)
    assert LOGGED.count(3) == 5 * n, LOGGED.count(3)  # 3 logged errors of the plant, 2 of the controller
    maps = open("/proc/self/maps").read()
    for d in dirs:
        assert str(d) not in maps, f"{d} still mapped after dlclose"
    print(f"memcheck_cycles: {n} cycles of both FMUs done")


if __name__ == "__main__":
    main()
