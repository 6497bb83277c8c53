"""A minimal Gauss-Seidel master over the raw ctypes binding (conftest.Raw): plant and
controller connected by matching names, as the main job couples them (plant outputs to the
controller's inputs, the controller's outputs, which depend on them, to the plant's inputs,
then both step). Used by the failing-flight, concurrency and determinism tests."""

import math
import struct
from ctypes import byref, c_double, c_int, c_size_t, c_uint, c_void_p, create_string_buffer

from conftest import OK, WARNING


class Links:
    """Value-reference arrays of the outputs of `src` feeding the inputs of `dst` (same names)."""

    def __init__(self, src, dst):
        outs = {v.name: v for v in src.md.modelVariables if v.causality == "output"}
        ins = [v for v in dst.md.modelVariables if v.causality == "input"]
        self.groups = []
        for t, ct in (("Real", c_double), ("Integer", c_int), ("Boolean", c_int)):
            pairs = [(outs[v.name].valueReference, v.valueReference) for v in ins if v.type == t]
            if pairs:
                n = len(pairs)
                self.groups.append((t, n, (c_uint * n)(*[a for a, _ in pairs]), (c_uint * n)(*[b for _, b in pairs]),
                                    (ct * n)()))

    def transfer(self, src, cs, dst, cd, override=None):
        for t, n, svr, dvr, buf in self.groups:
            assert getattr(src.lib, f"fmi2Get{t}")(cs, svr, n, buf) == OK
            if override and t in override:
                override[t](dvr, buf)
            assert getattr(dst.lib, f"fmi2Set{t}")(cd, dvr, n, buf) == OK


class Mission:
    """One plant instance and one controller instance stepped together from t = 0."""

    def __init__(self, raws, plant_params=None, ctrl_params=None, name="m", states=None):
        """Initialised with the parameters, or (states = (plant bytes, controller bytes, t))
        restored from serialized FMU states into freshly instantiated instances."""
        self.p, self.c = raws["LauncherPlant"], raws["AttitudeController"]
        self.pc = self.p.instantiate(name=f"{name}-plant".encode())
        self.cc = self.c.instantiate(name=f"{name}-ctrl".encode())
        assert self.pc and self.cc
        if states is None:
            self.p.initialize(self.pc, plant_params)
            self.c.initialize(self.cc, ctrl_params)
        else:
            for raw, comp, blob in ((self.p, self.pc, states[0]), (self.c, self.cc, states[1])):
                st = c_void_p(None)
                assert raw.lib.fmi2DeSerializeFMUstate(comp, blob, len(blob), byref(st)) == OK, raw.messages[-2:]
                assert raw.lib.fmi2SetFMUstate(comp, st) == OK, raw.messages[-2:]
                assert raw.lib.fmi2FreeFMUstate(comp, byref(st)) == OK
        self.p2c, self.c2p = Links(self.p, self.c), Links(self.c, self.p)
        self.t = 0.0 if states is None else states[2]
        self.force_cutoff = False
        cut_vr = self.p.vr("engine.cutoff")

        def cutoff(dvr, buf):
            for i in range(len(buf)):
                if dvr[i] == cut_vr and self.force_cutoff:
                    buf[i] = 1
        self._override = {"Boolean": cutoff}
        self._po, self._co = outputs(self.p, self.pc), outputs(self.c, self.cc)

    def step(self, h):
        """One Gauss-Seidel step; returns (plant status, controller status)."""
        self.p2c.transfer(self.p, self.pc, self.c, self.cc)
        self.c2p.transfer(self.c, self.cc, self.p, self.pc, self._override)
        sc = self.c.lib.fmi2DoStep(self.cc, self.t, h, 1)
        sp = self.p.lib.fmi2DoStep(self.pc, self.t, h, 1)
        if sp in (OK, WARNING) and sc in (OK, WARNING):
            self.t += h
        return sp, sc

    def serialize(self):
        """(plant bytes, controller bytes) of the current FMU states."""
        out = []
        for raw, comp in ((self.p, self.pc), (self.c, self.cc)):
            st, size = c_void_p(None), c_size_t()
            assert raw.lib.fmi2GetFMUstate(comp, byref(st)) == OK
            assert raw.lib.fmi2SerializedFMUstateSize(comp, st, byref(size)) == OK
            buf = create_string_buffer(size.value)
            assert raw.lib.fmi2SerializeFMUstate(comp, st, buf, size.value) == OK
            assert raw.lib.fmi2FreeFMUstate(comp, byref(st)) == OK
            out.append(buf.raw)
        return tuple(out)

    def snapshot(self):
        """Every Real output of both FMUs as bytes (bit-exact comparison)."""
        return struct.pack(f"{len(self._po) + len(self._co)}d", *outputs(self.p, self.pc), *outputs(self.c, self.cc))

    def free(self):
        self.p.lib.fmi2FreeInstance(self.pc)
        self.c.lib.fmi2FreeInstance(self.cc)


def outputs(raw, c):
    """Every Real output of the instance (a list of floats, bit-comparable)."""
    vs = [v.valueReference for v in raw.md.modelVariables if v.causality == "output" and v.type == "Real"]
    vr = (c_uint * len(vs))(*vs)
    out = (c_double * len(vs))()
    assert raw.lib.fmi2GetReal(c, vr, len(vs), out) == OK
    return list(out)


def all_finite(xs):
    return all(math.isfinite(x) for x in xs)
