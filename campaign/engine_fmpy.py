"""The "fmpy" engine: a run flown in this process by cosim's Gauss-Seidel master over fmpy, one
pair of FMU instances per worker process, reset between runs.

The coupling is the main job's (cosim.mission.pair: variables connected by name, the
controller's command of a point drives the plant from it) with the communication points
t = k * step (clock "index", mission-runner's --index-time), until the controller's end of
mission (guidance.phase 8) or the campaign's stop_time / max_time. The master's hook on the
controller -> plant Real transfer adds the run's misalignment bias to command.u_m and
command.u_n while the plant's stage is one of the bias stages; a probe of the plant records
the maxima of the dynamic pressure and of |alpha|, |beta| over the powered flight."""

from __future__ import annotations

import ctypes
import time

from campaign.config import CONTROLLER, PLANT
from campaign.rows import ORBIT, STATUS_LABELS, check_min_perigee, new_row
from cosim import FmpySlave, StatusError
from cosim.mission import EndOfMission, pair

# The incidence maxima are taken over the powered flight where the aerodynamic angles mean
# something: thrust on and dynamic pressure at least this (the plant's default
# failure.tumbling_min_dynamic_pressure); near lift-off, at 1 m/s, they do not.
QMIN_INCIDENCE = 1000.0
# The plant outputs of the maxima, read at every point.
WATCH = ["dynamic_pressure", "aero.alpha", "aero.beta", "thrust"]


class Instance:
    """One FmpySlave whose log goes to the process's recorder, reset between runs."""

    def __init__(self, path, name):
        from fmpy.fmi1 import calloc, free
        from fmpy.fmi2 import (
            fmi2CallbackAllocateMemoryTYPE,
            fmi2CallbackFreeMemoryTYPE,
            fmi2CallbackFunctions,
            fmi2CallbackLoggerTYPE,
        )

        # The logger as a six-argument function (env, name, status, category, format, text):
        # this project's FMUs always log as logger(..., "%s", text), and on x86-64 and AArch64
        # Linux the one variadic pointer arrives where a sixth fixed argument is read. Not
        # fmpy.logging.addLoggerProxy: its native proxy keeps ONE Python logger per process in
        # a global, so an Instance's logger would stay installed for every FMU the process
        # loads afterwards (fmpy's own defaults included) and dangle once the Instance is
        # freed: a later simulate_fmu in the same process then crashed in fmpy's logMessage.
        self._logger6 = _LOGGER6_TYPE(self._log6)
        cb = fmi2CallbackFunctions()
        cb.logger = ctypes.cast(self._logger6, fmi2CallbackLoggerTYPE)
        cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        self.slave = FmpySlave(path, name, callbacks=cb)
        self.fresh = True
        self.vars = self.slave.variables

    @staticmethod
    def _log6(env, name, status, category, fmt, text):
        # Every instance's messages arrive here, named by instance (one recorder per worker
        # process, cleared at the start of each run).
        message = text if fmt == b"%s" else fmt
        _LOG.append(((name or b"").decode("utf-8", "replace"), status, (message or b"").decode("utf-8", "replace")))

    def prepare(self, values):
        """fmi2Reset unless fresh, then initialised with `values` {name: value}."""
        if not self.fresh:
            self.slave.reset()
        self.fresh = False
        self.slave.initialize(values)

    def close(self):
        try:
            self.slave.free()  # removes the extracted FMU whatever fails
        except Exception:  # an instance after an Error or Fatal: terminating is best effort
            pass


_LOG = []  # per process: (instance name, status, message) of the run being flown
# fmi2CallbackLogger read as six fixed arguments (see Instance.__init__).
_LOGGER6_TYPE = ctypes.CFUNCTYPE(
    None, ctypes.c_void_p, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_char_p, ctypes.c_char_p
)
_CACHE = {}  # per process: (plant path, controller path) -> (plant Instance, controller Instance)


def _instances(fmus):
    key = (str(fmus[PLANT]), str(fmus[CONTROLLER]))
    if key not in _CACHE:
        _CACHE[key] = (Instance(fmus[PLANT], "plant"), Instance(fmus[CONTROLLER], "controller"))
    return _CACHE[key]


def _drop(fmus):
    pair_ = _CACHE.pop((str(fmus[PLANT]), str(fmus[CONTROLLER])), None)
    for inst in pair_ or ():
        inst.close()


class Maxima:
    """on_point recorder: the maximum dynamic pressure, and the maxima of |alpha| and |beta|
    while the thrust is on and the dynamic pressure at least QMIN_INCIDENCE."""

    def __init__(self, probe):
        (self.buf, self.i_q), (_, self.i_a), (_, self.i_b), (_, self.i_T) = (probe.index(n) for n in WATCH)
        self.q = self.alpha = self.beta = 0.0

    def __call__(self, _master):
        y = self.buf
        q = y[self.i_q]
        if q > self.q:
            self.q = q
        if y[self.i_T] > 0.0 and q >= QMIN_INCIDENCE:
            a, b = abs(y[self.i_a]), abs(y[self.i_b])
            if a > self.alpha:
                self.alpha = a
            if b > self.beta:
                self.beta = b


def bias_hook(master, plant, ctrl, bias, stages):
    """Adds `bias` (u_m, u_n) to the controller's command.u_m, command.u_n on their way to
    the plant while the plant's stage (as transferred to the controller at the point) is one of
    `stages`; at every point, zero or not (x + 0.0 turns -0.0 into +0.0, as the rust engine)."""
    cmd = master.transfer(ctrl, plant, "Real")
    i_um, i_un = cmd.index("command.u_m"), cmd.index("command.u_n")
    b_m, b_n = bias
    stage = None
    try:
        stage = master.transfer(plant, ctrl, "Integer")
        i_stage = stage.index("stage")
    except KeyError:  # no stage input: the bias acts in every stage
        stage = None

    def add(tr):
        if stage is None or stage.buf[i_stage] in stages:
            tr.buf[i_um] += b_m
            tr.buf[i_un] += b_n

    cmd.hooks.append(add)


def fly(job, t_wall=None):
    """Flies one run; returns its row. Never raises for a failing run: the status says it."""
    t_wall = time.perf_counter() if t_wall is None else t_wall
    run, fmus = job["run"], job["fmus"]
    row = new_row(run)
    plant = ctrl = master = None
    _LOG.clear()
    try:
        plant, ctrl = _instances(fmus)
        plant.prepare(run["values"][PLANT])
        ctrl.prepare(run["values"][CONTROLLER])
        master = pair(plant.slave, ctrl.slave, clock="index")
        bias_hook(master, plant.slave, ctrl.slave, run["bias"], set(run.get("bias_stages", (1, 2, 3))))
        maxima = Maxima(master.probe(plant.slave, WATCH))
        end_of_mission = EndOfMission(master, ctrl.slave)
        step, stop = job["step"], job["stop_time"]
        tmax = stop if stop is not None else job["max_time"]
        # raises fmpy's FMICallException unless a step is OK or Warning
        end = master.run(step, stop_time=tmax, until=end_of_mission, on_point=maxima)
        if end.reason == "until":
            row["end"], row["t_cutoff"] = "end_of_mission", end.t
        elif stop is not None:
            row["end"] = "stop_time"
        else:
            row.update(
                status="no_end_of_mission",
                end="max_time",
                message=f"no end of mission (guidance.phase 8) by t = {tmax:g} s",
            )
        row["phase"] = end_of_mission.phase
        row["t_end"] = end.t
        for n, x in zip(ORBIT, plant.slave.get(ORBIT), strict=True):
            row[n] = x
        for n in job.get("outputs", []):
            inst = plant if n in plant.vars and plant.vars[n].causality == "output" else ctrl
            row[f"out:{n}"] = inst.slave.get([n])[0]
        row.update(max_dynamic_pressure=maxima.q, max_abs_alpha=maxima.alpha, max_abs_beta=maxima.beta)
        check_min_perigee(row, job)
    except Exception as e:  # a failing run is data
        from fmpy.fmi1 import FMICallException

        row["t_end"] = master.t if master is not None else 0.0
        if isinstance(e, (FMICallException, StatusError)):
            row["status"] = STATUS_LABELS[e.status] if 0 <= e.status < 6 else f"status{e.status}"
            msgs = [f"{n}: {m}" for n, st, m in _LOG if st >= 2]
            row["message"] = f"{e.function}: " + (" | ".join(msgs) if msgs else str(e))
        else:
            row["status"] = "exception"
            row["message"] = f"{type(e).__name__}: {e}"
        for inst in (plant, ctrl):
            if inst is not None:
                inst.fresh = False
        if row["status"] != "discard":
            _drop(fmus)  # after Error/Fatal/exceptions: new instances for the next run
        else:
            try:
                for n, x in zip(ORBIT, plant.slave.get(ORBIT), strict=True):
                    row[n] = x
            except Exception:
                pass
    row["wall_time"] = time.perf_counter() - t_wall
    return row
