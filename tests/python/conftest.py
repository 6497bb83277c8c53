"""Shared fixtures of the FMU tests: the packed archives under dist/ (built by ./build-fmu),
their extraction, their model descriptions, and a raw ctypes binding of the 34 fmi2
functions with a Python logger that records every message."""

import ctypes
import os
import pathlib
import shutil
import xml.etree.ElementTree as ET
from ctypes import CFUNCTYPE, POINTER, Structure, byref, c_char_p, c_double, c_int, c_size_t, c_uint, c_void_p

import pytest
from fmpy import extract, read_model_description

ROOT = pathlib.Path(__file__).resolve().parents[2]
DIST = pathlib.Path(os.environ.get("FMU_DIST", ROOT / "dist"))
IDS = ["LauncherPlant", "AttitudeController"]

# fmi2Status
OK, WARNING, DISCARD, ERROR, FATAL, PENDING = range(6)
# fmi2StatusKind
DO_STEP_STATUS, PENDING_STATUS, LAST_SUCCESSFUL_TIME, TERMINATED = range(4)

# The layer always calls the (variadic) logger as logger(env, name, status, category, "%s", msg).
LOGGER = CFUNCTYPE(None, c_void_p, c_char_p, c_int, c_char_p, c_char_p, c_char_p)
ALLOCATE = CFUNCTYPE(c_void_p, c_size_t, c_size_t)
FREE = CFUNCTYPE(None, c_void_p)
STEP_FINISHED = CFUNCTYPE(None, c_void_p, c_int)


class CallbackFunctions(Structure):
    _fields_ = [
        ("logger", LOGGER),
        ("allocateMemory", ALLOCATE),
        ("freeMemory", FREE),
        ("stepFinished", STEP_FINISHED),
        ("componentEnvironment", c_void_p),
    ]


FMI2_FUNCTIONS = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
]
assert len(FMI2_FUNCTIONS) == 34

P = c_void_p
_SIGNATURES = {
    "fmi2GetTypesPlatform": (c_char_p, []),
    "fmi2GetVersion": (c_char_p, []),
    "fmi2SetDebugLogging": (c_int, [P, c_int, c_size_t, POINTER(c_char_p)]),
    "fmi2Instantiate": (P, [c_char_p, c_int, c_char_p, c_char_p, POINTER(CallbackFunctions), c_int, c_int]),
    "fmi2FreeInstance": (None, [P]),
    "fmi2SetupExperiment": (c_int, [P, c_int, c_double, c_double, c_int, c_double]),
    "fmi2EnterInitializationMode": (c_int, [P]),
    "fmi2ExitInitializationMode": (c_int, [P]),
    "fmi2Terminate": (c_int, [P]),
    "fmi2Reset": (c_int, [P]),
    "fmi2GetReal": (c_int, [P, POINTER(c_uint), c_size_t, POINTER(c_double)]),
    "fmi2GetInteger": (c_int, [P, POINTER(c_uint), c_size_t, POINTER(c_int)]),
    "fmi2GetBoolean": (c_int, [P, POINTER(c_uint), c_size_t, POINTER(c_int)]),
    "fmi2GetString": (c_int, [P, POINTER(c_uint), c_size_t, POINTER(c_char_p)]),
    "fmi2SetReal": (c_int, [P, POINTER(c_uint), c_size_t, POINTER(c_double)]),
    "fmi2SetInteger": (c_int, [P, POINTER(c_uint), c_size_t, POINTER(c_int)]),
    "fmi2SetBoolean": (c_int, [P, POINTER(c_uint), c_size_t, POINTER(c_int)]),
    "fmi2SetString": (c_int, [P, POINTER(c_uint), c_size_t, POINTER(c_char_p)]),
    "fmi2GetFMUstate": (c_int, [P, POINTER(c_void_p)]),
    "fmi2SetFMUstate": (c_int, [P, c_void_p]),
    "fmi2FreeFMUstate": (c_int, [P, POINTER(c_void_p)]),
    "fmi2SerializedFMUstateSize": (c_int, [P, c_void_p, POINTER(c_size_t)]),
    "fmi2SerializeFMUstate": (c_int, [P, c_void_p, c_char_p, c_size_t]),
    "fmi2DeSerializeFMUstate": (c_int, [P, c_char_p, c_size_t, POINTER(c_void_p)]),
    "fmi2GetDirectionalDerivative": (
        c_int,
        [P, POINTER(c_uint), c_size_t, POINTER(c_uint), c_size_t, POINTER(c_double), POINTER(c_double)],
    ),
    "fmi2SetRealInputDerivatives": (c_int, [P, POINTER(c_uint), c_size_t, POINTER(c_int), POINTER(c_double)]),
    "fmi2GetRealOutputDerivatives": (c_int, [P, POINTER(c_uint), c_size_t, POINTER(c_int), POINTER(c_double)]),
    "fmi2DoStep": (c_int, [P, c_double, c_double, c_int]),
    "fmi2CancelStep": (c_int, [P]),
    "fmi2GetStatus": (c_int, [P, c_int, POINTER(c_int)]),
    "fmi2GetRealStatus": (c_int, [P, c_int, POINTER(c_double)]),
    "fmi2GetIntegerStatus": (c_int, [P, c_int, POINTER(c_int)]),
    "fmi2GetBooleanStatus": (c_int, [P, c_int, POINTER(c_int)]),
    "fmi2GetStringStatus": (c_int, [P, c_int, POINTER(c_char_p)]),
}

ENV_SENTINEL = 0x5EED1234


class Raw:
    """The FMU's library through ctypes, with a recording logger.

    `messages` holds dicts (env, name, status, category, fmt, msg) of every logger call."""

    def __init__(self, fmu_id, unzipdir, md):
        self.id = fmu_id
        self.unzipdir = pathlib.Path(unzipdir)
        self.md = md
        self.guid = md.guid
        self.lib_path = self.unzipdir / "binaries" / "linux64" / f"{fmu_id}.so"
        self.lib = ctypes.CDLL(str(self.lib_path))
        for name, (res, args) in _SIGNATURES.items():
            f = getattr(self.lib, name)
            f.restype, f.argtypes = res, args
        self.messages = []
        self._logger = LOGGER(self._log)
        self.callbacks = CallbackFunctions(logger=self._logger, componentEnvironment=ENV_SENTINEL)
        self.vars = {v.name: v for v in md.modelVariables}

    def _log(self, env, name, status, category, fmt, msg):
        self.messages.append(
            dict(
                env=env,
                name=name.decode() if name is not None else None,
                status=status,
                category=category.decode() if category is not None else None,
                fmt=fmt,
                msg=msg.decode() if msg is not None else None,
            )
        )

    def __getattr__(self, name):
        if name.startswith("fmi2"):
            return getattr(self.lib, name)
        raise AttributeError(name)

    @property
    def resource_uri(self):
        return (self.unzipdir / "resources").as_uri()

    def instantiate(self, name=b"inst", guid=None, resources="default", logging_on=False, fmu_type=1, callbacks=None):
        if resources == "default":
            resources = self.resource_uri.encode()
        g = self.guid.encode() if guid is None else guid
        cb = self.callbacks if callbacks is None else callbacks
        return self.lib.fmi2Instantiate(name, fmu_type, g, resources, byref(cb), 0, 1 if logging_on else 0)

    def vr(self, name):
        return self.vars[name].valueReference

    def initialize(self, c, params=None, stop=None):
        """Setup, Initialization Mode (setting `params` {name: value} there), exit."""
        assert self.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0 if stop is None else 1, stop or 0.0) == OK
        assert self.fmi2EnterInitializationMode(c) == OK
        for n, v in (params or {}).items():
            assert self.set(c, n, v) == OK, self.messages[-3:]
        st = self.fmi2ExitInitializationMode(c)
        assert st == OK, self.messages[-3:]

    def set(self, c, name, value):
        v = self.vars[name]
        vr = (c_uint * 1)(v.valueReference)
        if v.type == "Real":
            return self.fmi2SetReal(c, vr, 1, (c_double * 1)(value))
        if v.type == "Integer":
            return self.fmi2SetInteger(c, vr, 1, (c_int * 1)(value))
        if v.type == "Boolean":
            return self.fmi2SetBoolean(c, vr, 1, (c_int * 1)(1 if value else 0))
        return self.fmi2SetString(c, vr, 1, (c_char_p * 1)(value.encode()))

    def get(self, c, name):
        v = self.vars[name]
        vr = (c_uint * 1)(v.valueReference)
        if v.type == "Real":
            out = (c_double * 1)()
            st = self.fmi2GetReal(c, vr, 1, out)
        elif v.type in ("Integer", "Boolean"):
            out = (c_int * 1)()
            st = (self.fmi2GetInteger if v.type == "Integer" else self.fmi2GetBoolean)(c, vr, 1, out)
        else:
            out = (c_char_p * 1)()
            st = self.fmi2GetString(c, vr, 1, out)
        assert st == OK, (name, st, self.messages[-3:])
        return out[0]

    def reals(self, c, names):
        vrs = (c_uint * len(names))(*[self.vr(n) for n in names])
        out = (c_double * len(names))()
        assert self.fmi2GetReal(c, vrs, len(names), out) == OK, self.messages[-3:]
        return list(out)

    def errors(self):
        return [m for m in self.messages if m["status"] != OK]


def real_outputs(md):
    return [v for v in md.modelVariables if v.causality == "output" and v.type == "Real"]


@pytest.fixture(scope="session")
def fmu_paths():
    paths = {i: DIST / f"{i}.fmu" for i in IDS}
    missing = [str(p) for p in paths.values() if not p.is_file()]
    if missing:
        pytest.fail(f"FMUs missing (run ./build-fmu first): {missing}")
    return paths


@pytest.fixture(scope="session")
def unzipdirs(fmu_paths, tmp_path_factory):
    out = {}
    for i, p in fmu_paths.items():
        d = tmp_path_factory.mktemp(f"{i}_unzipped")
        out[i] = extract(str(p), unzipdir=str(d))
    yield out
    for d in out.values():
        shutil.rmtree(d, ignore_errors=True)


@pytest.fixture(scope="session")
def mds(fmu_paths):
    return {i: read_model_description(str(p)) for i, p in fmu_paths.items()}


@pytest.fixture(scope="session")
def xml_roots(fmu_paths):
    import zipfile

    out = {}
    for i, p in fmu_paths.items():
        with zipfile.ZipFile(p) as z:
            out[i] = ET.fromstring(z.read("modelDescription.xml"))
    return out


@pytest.fixture(scope="session")
def raws(unzipdirs, mds):
    return {i: Raw(i, unzipdirs[i], mds[i]) for i in IDS}


@pytest.fixture(params=IDS)
def fmu_id(request):
    return request.param


@pytest.fixture
def raw(raws, fmu_id):
    r = raws[fmu_id]
    r.messages.clear()
    return r


def plant_start_value(fmu_path, name):
    """The start value of a plant variable in its modelDescription.xml."""
    from fmpy import read_model_description

    md = read_model_description(str(fmu_path))
    return float(next(v for v in md.modelVariables if v.name == name).start)


def stable_plant_params():
    """Zero commands leave the reference vehicle vertical only briefly: it is statically
    unstable and tumbles at about 11 s. With the normal-force and moment coefficients
    zeroed it rises vertically for the whole of a 20 s run. The launch azimuth is set to
    0 (due north from the equator): then the Earth's rotation, which the vehicle carries
    from the pad, is along the start frame's x axis and does not turn the pitch."""
    sv = {"initial.azimuth": 0.0}
    for c in ["b1", "b2", "b3", "b4", "c1", "c2", "c3", "c5", "d1", "d2", "d3", "d4"]:
        for k in range(1, 10):
            sv[f"vehicle.aero.{c}[{k}]"] = 0.0
    return sv


# Inputs for the controller run alone: a vertical vehicle with thrust.
CONTROLLER_INPUTS = {
    "thrust": 1.0e5,
    "attitude.start.pitch": 1.5707963267948966,
    "attitude.geographic.pitch": 1.5707963267948966,
}
