"""The fixed-step Gauss-Seidel master.

At a communication point t the master makes the transfers of cosim.connection in the
evaluation order (a slave's inputs are set just before its outputs are read: for the reference
pair the controller first, whose command depends on the plant's outputs of t, then the plant,
whose outputs depend on none of its inputs), reads its probes, and then steps every slave from t
to t + h. So the controller's command of a point drives the plant from that point, as in the
main job (crates/mission-runner).

The clock: "sum" accumulates t = t + h, as the main job does by default; "index" takes
t = t0 + k h at step k, as mission-runner's --index-time and the campaign do (the two differ in
the last bits after a few thousand steps, and the FMUs see t).

Statuses: fmpy's wrappers raise fmpy's FMICallException for any status above Warning; a slave
whose functions return the status (the tests' raw binding) makes the master raise StatusError
in run() and in transfers (above `transfer_ok`); step() returns the statuses instead.
"""

from __future__ import annotations

import ctypes
from dataclasses import dataclass

from cosim.connection import TYPES, connect_by_name, transfers

OK, WARNING, DISCARD, ERROR, FATAL, PENDING = range(6)
STATUS_NAMES = ("fmi2OK", "fmi2Warning", "fmi2Discard", "fmi2Error", "fmi2Fatal", "fmi2Pending")
CLOCKS = ("sum", "index")
# A stop time is reached at t >= stop_time - STOP_EPS_S (t is a sum or a product of steps).
STOP_EPS_S = 1e-9


class StatusError(RuntimeError):
    """An FMI call of a slave returned a status the master does not accept."""

    def __init__(self, slave, function, status):
        name = STATUS_NAMES[status] if 0 <= status < len(STATUS_NAMES) else str(status)
        super().__init__(f"{slave.name}: {function} returned {name}")
        self.slave, self.function, self.status = slave, function, status


@dataclass
class Outcome:
    """How run() ended: at time `t` after `steps` steps, `reason` "until" (the stop condition
    held at t) or "stop_time" (t reached the stop time or the step limit)."""

    t: float
    steps: int
    reason: str


class Probe:
    """Outputs of one slave read at every communication point, after the transfers (one
    fmi2Get call per type). `values()` gives them by name; `buf[ty]` the raw buffers and
    `index(name)` a name's (type, position) for the lean loops."""

    def __init__(self, slave, names):
        self.slave, self.names = slave, list(names)
        self.calls, self._where = [], {}
        for ty, ct in TYPES.items():
            group = [n for n in self.names if slave.variables[n].type == ty]
            if group:
                vr = (ctypes.c_uint * len(group))(*[slave.variables[n].valueReference for n in group])
                buf = (ct * len(group))()
                self.calls.append((slave.function(f"fmi2Get{ty}"), vr, len(group), buf))
                for i, n in enumerate(group):
                    self._where[n] = (buf, i)
        other = [n for n in self.names if n not in self._where]
        if other:
            raise ValueError(f"{slave.name}: cannot probe {other} (only {', '.join(TYPES)} variables)")

    def read(self):
        comp = self.slave.component
        for get, vr, n, buf in self.calls:
            st = get(comp, vr, n, buf)
            if st is not None and st > WARNING:
                raise StatusError(self.slave, "fmi2Get", st)

    def index(self, name):
        return self._where[name]

    def value(self, name):
        buf, i = self._where[name]
        return buf[i]

    def values(self):
        return {n: self.value(n) for n in self.names}


class GaussSeidel:
    """The master over `slaves` (stepped in this order), coupled by `links` (default:
    connect_by_name(slaves)), transfers made in `order` (default: the slaves' order)."""

    def __init__(self, slaves, links=None, order=None, clock="sum", t0=0.0, transfer_ok=WARNING):
        if clock not in CLOCKS:
            raise ValueError(f"clock must be one of {', '.join(CLOCKS)}, not {clock!r}")
        self.slaves = list(slaves)
        self.links = connect_by_name(self.slaves) if links is None else list(links)
        self.order = self.slaves if order is None else list(order)
        if sorted(map(id, self.order)) != sorted(map(id, self.slaves)):
            raise ValueError("order must list every slave once")
        self.transfers = transfers(self.slaves, self.links, self.order)
        self.clock, self.t0, self.t, self.k = clock, t0, t0, 0
        self.transfer_ok = transfer_ok
        self.probes = []
        self._steps = [(s, s.function("fmi2DoStep")) for s in self.slaves]

    def transfer(self, src, dst, ty):
        """The transfer of type `ty` from slave `src` to slave `dst`."""
        for tr in self.transfers:
            if tr.src is src and tr.dst is dst and tr.type == ty:
                return tr
        raise KeyError(f"no {ty} transfer from {src.name} to {dst.name}")

    def hook(self, src, dst, ty, fn):
        """`fn(transfer)` runs between that transfer's get and set at every point."""
        self.transfer(src, dst, ty).hooks.append(fn)

    def probe(self, slave, names):
        """A Probe of `names` of `slave`, read at every communication point from now on."""
        p = Probe(slave, names)
        self.probes.append(p)
        return p

    def communicate(self):
        """The transfers of the current point, then the probes."""
        ok = self.transfer_ok
        for tr in self.transfers:
            st = tr.get(tr.src.component, tr.src_vr, tr.n, tr.buf)
            if st is not None and st > ok:
                raise StatusError(tr.src, f"fmi2Get{tr.type}", st)
            for fn in tr.hooks:
                fn(tr)
            st = tr.set(tr.dst.component, tr.dst_vr, tr.n, tr.buf)
            if st is not None and st > ok:
                raise StatusError(tr.dst, f"fmi2Set{tr.type}", st)
        for p in self.probes:
            p.read()

    def step(self, h):
        """Every slave steps from t to t + h (fmi2DoStep, noSetFMUStatePriorToCurrentPoint);
        returns their statuses in slave order. The clock advances when none is above Warning."""
        statuses = tuple(do_step(s.component, self.t, h, 1) for s, do_step in self._steps)
        if all(st is None or st <= WARNING for st in statuses):
            self.k += 1
            self.t = self.t + h if self.clock == "sum" else self.t0 + self.k * h
        return statuses

    def run(self, h, stop_time=None, until=None, on_point=None, max_steps=None):
        """Communicates and steps until `until(master)` holds at a point (Outcome "until") or
        t reaches `stop_time` / the master has made `max_steps` steps (Outcome "stop_time").
        `on_point(master)` runs at every point after the communication (recording). A step
        whose status is above Warning raises (StatusError, or fmpy's FMICallException)."""
        if stop_time is None and max_steps is None and until is None:
            raise ValueError("run needs stop_time, max_steps or until")
        steps0 = self.k
        while True:
            self.communicate()
            if on_point is not None:
                on_point(self)
            if until is not None and until(self):
                return Outcome(self.t, self.k - steps0, "until")
            if (stop_time is not None and self.t >= stop_time - STOP_EPS_S) or (
                max_steps is not None and self.k - steps0 >= max_steps
            ):
                return Outcome(self.t, self.k - steps0, "stop_time")
            for (s, _), st in zip(self._steps, self.step(h), strict=True):
                if st is not None and st > WARNING:
                    raise StatusError(s, "fmi2DoStep", st)
