"""A case flown through the packed LauncherPlant FMU in fmpy: no controller, the commands at
their start value zero, one ``fmi2DoStep`` per output interval, every output the comparison
uses read after each step (the check-case outputs 140+ are evaluated by the FMU only when read).

With ``interface="model-exchange"`` the same FMU is instantiated as Model Exchange and fmpy's
CVODE (rtol ``ME_RTOL`` = 1e-8, cosim.model_exchange) integrates it from output time to output
time, through its time and state events; the outputs are read at each output time.
"""

from __future__ import annotations

import ctypes
from dataclasses import dataclass

from .case import Case, CaseError

INTERFACES = ("co-simulation", "model-exchange")
# The relative tolerance of CVODE for the Model Exchange interface (the issue's).
ME_RTOL = 1e-8

# fmi2CallbackLogger read as six fixed arguments (the project's FMUs always log "%s", text;
# see campaign/engine_fmpy.py for why not fmpy's logger proxy).
_LOGGER6 = ctypes.CFUNCTYPE(
    None, ctypes.c_void_p, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_char_p, ctypes.c_char_p
)


@dataclass
class Flight:
    times: list
    outputs: dict  # {FMU output name: [values]}
    failure: str | None  # the FMU's message when a step was refused (Discard/Error)


def fly(case: Case, fmu_path, outputs, interface="co-simulation") -> Flight:
    """Flies ``case`` through the FMU at ``fmu_path`` (as Co-Simulation or Model Exchange,
    ``interface``) and returns ``outputs`` at every output time from 0 to the duration.
    CaseError (naming the key) for a parameter or vehicle file the FMU refuses."""
    from fmpy.fmi1 import calloc, free
    from fmpy.fmi2 import (
        fmi2CallbackAllocateMemoryTYPE,
        fmi2CallbackFreeMemoryTYPE,
        fmi2CallbackFunctions,
        fmi2CallbackLoggerTYPE,
    )

    from cosim.model_exchange import MeInstance, PlantTerminated
    from cosim.slave import FmpySlave

    log = []

    def logger(_env, _name, status, _category, fmt, text):
        message = text if fmt == b"%s" else fmt
        log.append((status, (message or b"").decode("utf-8", "replace")))

    keep = _LOGGER6(logger)
    cb = fmi2CallbackFunctions()
    cb.logger = ctypes.cast(keep, fmi2CallbackLoggerTYPE)
    cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
    cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    if not fmu_path.is_file():
        raise CaseError(f"--fmu: {fmu_path} does not exist (./build-fmu packs it)")
    if interface not in INTERFACES:
        raise CaseError(f"--interface: {interface!r} is not one of {', '.join(INTERFACES)}")
    me = interface == "model-exchange"
    if me:
        slave = MeInstance(str(fmu_path), "nesc-plant", rtol=ME_RTOL, callbacks=cb)
    else:
        slave = FmpySlave(str(fmu_path), "nesc-plant", callbacks=cb)
    try:

        def last_message():
            return log[-1][1] if log else "(no message)"

        f = slave.fmu
        missing = [n for n in outputs if n not in slave.variables]
        if missing:
            raise CaseError(f"--fmu: {fmu_path} has no output {', '.join(missing)} (an FMU older than the runner?)")
        f.setupExperiment(startTime=0.0)
        f.enterInitializationMode()
        values = {
            "vehicle.file": (str(case.vehicle_file), "case.vehicle_file"),
            **case.start_values(),
            **{n: (x, f"parameters.{n}") for n, x in case.parameters.items()},
        }
        for name, (x, where) in values.items():
            if name not in slave.variables:
                raise CaseError(f"{where}: the plant has no parameter '{name}'")
            v = slave.variables[name]
            if v.causality != "parameter":
                raise CaseError(f"{where}: '{name}' is not a parameter of the plant ({v.causality})")
            try:
                x = {"Real": float, "Integer": int, "Boolean": bool, "String": str}[v.type](x)
                slave.set({name: x})
            except Exception as e:  # fmpy raises on a refused value; the FMU's log says why
                raise CaseError(f"{where}: {last_message() if log else e}") from None
        try:
            f.exitInitializationMode()
            if me:
                slave.start(0.0)
        except Exception:
            raise CaseError(f"the plant refused the case's parameters: {last_message()}") from None

        vrs = [slave.variables[n].valueReference for n in outputs]
        n_steps = round(case.duration_s / case.output_interval_s)
        times, rows, failure = [0.0], [f.getReal(vrs)], None
        for k in range(n_steps):
            t = k * case.output_interval_s
            try:
                if me:
                    slave.integrate(t, (k + 1) * case.output_interval_s)
                else:
                    f.doStep(currentCommunicationPoint=t, communicationStepSize=case.output_interval_s)
            except (PlantTerminated, Exception):
                failure = f"at t = {t:.3f} s: {last_message()}"
                break
            times.append((k + 1) * case.output_interval_s)
            rows.append(f.getReal(vrs))
        return Flight(times, {n: [r[i] for r in rows] for i, n in enumerate(outputs)}, failure)
    finally:
        try:
            slave.free()  # frees the instance and removes the extracted FMU whatever fails
        except Exception:  # fmi2Terminate is refused in Initialization Mode (a refused value)
            pass
        del keep
