"""The reference pair over the raw ctypes binding (conftest.Raw), coupled by cosim's
Gauss-Seidel master: plant and controller connected by matching names, as the main job
couples them (plant outputs to the controller's inputs, the controller's outputs, which depend
on them, to the plant's inputs, then both step). Used by the failing-flight, concurrency and
determinism tests, which step it one step at a time and read the statuses."""

import math
import struct
from ctypes import byref, c_double, c_size_t, c_uint, c_void_p, create_string_buffer

from conftest import OK
from cosim.mission import CONTROLLER, PLANT, pair


class RawSlave:
    """One instance of a conftest.Raw library as a cosim slave (its functions return the status)."""

    def __init__(self, raw, component, name):
        self.raw, self.component, self.name = raw, component, name
        self.variables = raw.vars

    def function(self, fmi2_name):
        return getattr(self.raw.lib, fmi2_name)


class Mission:
    """One plant instance and one controller instance stepped together from t = 0."""

    def __init__(self, raws, plant_params=None, ctrl_params=None, name="m", states=None):
        """Initialised with the parameters, or (states = (plant bytes, controller bytes, t))
        restored from serialized FMU states into freshly instantiated instances."""
        self.p, self.c = raws[PLANT], raws[CONTROLLER]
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
        plant, ctrl = RawSlave(self.p, self.pc, "plant"), RawSlave(self.c, self.cc, "controller")
        # every fmi2Get/fmi2Set of the coupling must return OK
        self.master = pair(plant, ctrl, t0=0.0 if states is None else states[2], transfer_ok=OK)
        self.force_cutoff = False
        cutoff = self.master.transfer(ctrl, plant, "Boolean")
        i_cutoff = cutoff.index("engine.cutoff")

        def force(tr):
            if self.force_cutoff:
                tr.buf[i_cutoff] = 1

        cutoff.hooks.append(force)
        self._po, self._co = outputs(self.p, self.pc), outputs(self.c, self.cc)

    @property
    def t(self):
        return self.master.t

    def step(self, h):
        """One Gauss-Seidel step; returns (plant status, controller status). The time
        advances when both are OK or Warning."""
        self.master.communicate()
        return self.master.step(h)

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
