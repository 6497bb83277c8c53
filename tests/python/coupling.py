"""A minimal Jacobi master over the raw ctypes binding (conftest.Raw): plant and controller
connected by matching names, as the main job couples them. Used by the failing-flight,
concurrency and determinism tests."""

import math
from ctypes import c_double, c_int, c_uint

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

    def __init__(self, raws, plant_params=None, ctrl_params=None, name="m"):
        self.p, self.c = raws["LauncherPlant"], raws["AttitudeController"]
        self.pc = self.p.instantiate(name=f"{name}-plant".encode())
        self.cc = self.c.instantiate(name=f"{name}-ctrl".encode())
        assert self.pc and self.cc
        self.p.initialize(self.pc, plant_params)
        self.c.initialize(self.cc, ctrl_params)
        self.p2c, self.c2p = Links(self.p, self.c), Links(self.c, self.p)
        self.t = 0.0
        self.force_cutoff = False
        cut_vr = self.p.vr("engine.cutoff")

        def cutoff(dvr, buf):
            for i in range(len(buf)):
                if dvr[i] == cut_vr and self.force_cutoff:
                    buf[i] = 1
        self._override = {"Boolean": cutoff}

    def step(self, h):
        """One Jacobi step; returns (plant status, controller status)."""
        self.p2c.transfer(self.p, self.pc, self.c, self.cc)
        self.c2p.transfer(self.c, self.cc, self.p, self.pc, self._override)
        sc = self.c.lib.fmi2DoStep(self.cc, self.t, h, 1)
        sp = self.p.lib.fmi2DoStep(self.pc, self.t, h, 1)
        if sp in (OK, WARNING) and sc in (OK, WARNING):
            self.t += h
        return sp, sc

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
