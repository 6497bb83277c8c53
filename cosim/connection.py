"""The coupling of slaves by variable name, and the vectorised transfers it turns into.

A slave here is anything with `name`, `variables` ({name: fmpy ModelVariable}), `component`
and `function(fmi2_name)` (a callable taking the component first and returning the fmi2Status),
e.g. cosim.slave.FmpySlave or the tests' raw ctypes binding (tests/python/coupling.py).

The rule of connect_by_name:
- an input named X is fed by the output named X of another slave; when more than one slave has
  an output X, the slave listed last wins, so inserting a model that outputs some of the
  controller's input names reroutes exactly those inputs through it;
- an input named `true.X` is fed by the output X of the slaves listed before it (an IMU reads
  the plant's `attitude.start.pitch` as `true.attitude.start.pitch`).
"""

from __future__ import annotations

import ctypes
from dataclasses import dataclass

TRUE_PREFIX = "true."
# The FMI 2.0 types a transfer carries, in the order a destination's transfers are made, and
# the C type of each one's buffer (fmi2Boolean is an int).
TYPES = {"Real": ctypes.c_double, "Integer": ctypes.c_int, "Boolean": ctypes.c_int}


@dataclass(frozen=True)
class Link:
    """One connection: output `src_var` of slave `src` feeds input `dst_var` of slave `dst`."""

    src: object
    src_var: object
    dst: object
    dst_var: object

    def __str__(self):
        return f"{self.src.name}.{self.src_var.name} -> {self.dst.name}.{self.dst_var.name}"


def outputs(slave):
    return {n: v for n, v in slave.variables.items() if v.causality == "output"}


def inputs(slave):
    return {n: v for n, v in slave.variables.items() if v.causality == "input"}


def connect_by_name(slaves, true_prefix=TRUE_PREFIX):
    """Every input of every slave connected by the module's rule, in slave order and each
    slave's variable order. Raises ValueError naming every input without a source."""
    links, missing = [], []
    for k, dst in enumerate(slaves):
        for n, var in inputs(dst).items():
            true = n.startswith(true_prefix)
            wanted = n[len(true_prefix) :] if true else n
            candidates = slaves[:k] if true else slaves
            sources = [s for s in candidates if s is not dst and wanted in outputs(s)]
            if not sources:
                missing.append(f"{dst.name}.{n}")
                continue
            src = sources[-1]  # the slave listed last wins
            links.append(Link(src, src.variables[wanted], dst, var))
    if missing:
        raise ValueError(f"unconnected inputs: {missing}")
    return links


class Transfer:
    """The outputs of one type of `src` copied to inputs of `dst` in one fmi2Get/fmi2Set pair
    through a preallocated buffer. `hooks` (callables taking the transfer) run between the get
    and the set and may change `buf` (the campaign's misalignment bias)."""

    __slots__ = ("src", "dst", "type", "names", "n", "src_vr", "dst_vr", "buf", "get", "set", "hooks")

    def __init__(self, src, dst, ty, links):
        self.src, self.dst, self.type = src, dst, ty
        self.names = [lk.dst_var.name for lk in links]
        self.n = len(links)
        self.src_vr = (ctypes.c_uint * self.n)(*[lk.src_var.valueReference for lk in links])
        self.dst_vr = (ctypes.c_uint * self.n)(*[lk.dst_var.valueReference for lk in links])
        self.buf = (TYPES[ty] * self.n)()
        self.get = src.function(f"fmi2Get{ty}")
        self.set = dst.function(f"fmi2Set{ty}")
        self.hooks = []

    def index(self, name):
        """Position of the destination input `name` in `buf`."""
        try:
            return self.names.index(name)
        except ValueError:
            raise KeyError(f"{self.src.name} -> {self.dst.name} ({self.type}) carries no input {name!r}") from None

    def value(self, name):
        """The value of input `name` as last transferred."""
        return self.buf[self.index(name)]


def transfers(slaves, links, order):
    """The transfers of `links` in the evaluation order: for each destination in `order`, one
    transfer per source (in slave order) and type (Real, Integer, Boolean)."""
    out = []
    for dst in order:
        for src in slaves:
            for ty in TYPES:
                group = [lk for lk in links if lk.src is src and lk.dst is dst and lk.src_var.type == ty]
                if group:
                    out.append(Transfer(src, dst, ty, group))
    unsupported = [str(lk) for lk in links if lk.src_var.type not in TYPES]
    if unsupported:
        raise ValueError(f"links of a type the master does not transfer (only {', '.join(TYPES)}): {unsupported}")
    return out
