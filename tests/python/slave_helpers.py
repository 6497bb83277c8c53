"""fmpy FMU2Slave helpers shared by the state, variation, thread and cycle tests."""

from fmpy.fmi2 import FMU2Slave

from conftest import CONTROLLER_INPUTS, real_outputs


def make_slave(unzipdir, md, name="inst"):
    return FMU2Slave(
        guid=md.guid, unzipDirectory=unzipdir, modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name
    )


def vr_map(md):
    return {v.name: v.valueReference for v in md.modelVariables}


def output_vrs(md):
    return [v.valueReference for v in real_outputs(md)]


def set_values(slave, md, values):
    m = {v.name: v for v in md.modelVariables}
    for n, x in values.items():
        v = m[n]
        if v.type == "Real":
            slave.setReal([v.valueReference], [x])
        elif v.type == "Integer":
            slave.setInteger([v.valueReference], [x])
        elif v.type == "Boolean":
            slave.setBoolean([v.valueReference], [x])
        else:
            slave.setString([v.valueReference], [x])


def default_inputs(fmu_id):
    return dict(CONTROLLER_INPUTS) if fmu_id == "AttitudeController" else {}


def initialize(slave, md, params=None, inputs=None):
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    set_values(slave, md, params or {})
    set_values(slave, md, inputs or {})
    slave.exitInitializationMode()


def run_steps(slave, md, n, h, t0=0.0, outputs=None):
    """n steps of h from t0; returns the list of output vectors after each step."""
    vrs = outputs or output_vrs(md)
    rows = []
    t = t0
    for _ in range(n):
        slave.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        t += h
        rows.append(slave.getReal(vrs))
    return rows, t


# ---- Model Exchange (the ten ME functions, the test model of the layer) -----------------

from ctypes import POINTER, Structure, c_double, c_int, c_size_t, c_void_p  # noqa: E402


class EventInfo(Structure):
    """fmi2EventInfo."""

    _fields_ = [
        ("newDiscreteStatesNeeded", c_int),
        ("terminateSimulation", c_int),
        ("nominalsOfContinuousStatesChanged", c_int),
        ("valuesOfContinuousStatesChanged", c_int),
        ("nextEventTimeDefined", c_int),
        ("nextEventTime", c_double),
    ]


ME_SIGNATURES = {
    "fmi2EnterEventMode": (c_int, [c_void_p]),
    "fmi2NewDiscreteStates": (c_int, [c_void_p, POINTER(EventInfo)]),
    "fmi2EnterContinuousTimeMode": (c_int, [c_void_p]),
    "fmi2CompletedIntegratorStep": (c_int, [c_void_p, c_int, POINTER(c_int), POINTER(c_int)]),
    "fmi2SetTime": (c_int, [c_void_p, c_double]),
    "fmi2SetContinuousStates": (c_int, [c_void_p, POINTER(c_double), c_size_t]),
    "fmi2GetDerivatives": (c_int, [c_void_p, POINTER(c_double), c_size_t]),
    "fmi2GetEventIndicators": (c_int, [c_void_p, POINTER(c_double), c_size_t]),
    "fmi2GetContinuousStates": (c_int, [c_void_p, POINTER(c_double), c_size_t]),
    "fmi2GetNominalsOfContinuousStates": (c_int, [c_void_p, POINTER(c_double), c_size_t]),
}
ME_FUNCTIONS = tuple(ME_SIGNATURES)


def has_model_exchange(root):
    """Whether a parsed modelDescription.xml (ElementTree root) declares <ModelExchange>."""
    return root.find("ModelExchange") is not None


def bind_model_exchange(lib):
    """Sets the ctypes signatures of the ME functions on `lib` (a CDLL); False when the
    library does not export them all."""
    if not all(hasattr(lib, n) for n in ME_FUNCTIONS):
        return False
    for n, (res, args) in ME_SIGNATURES.items():
        f = getattr(lib, n)
        f.restype, f.argtypes = res, args
    return True


def build_testmodel_dir(out_dir):
    """Builds the layer's test model (crates/fmi-testmodel: a spring-mass with a wall, CS
    and ME) and writes its extracted FMU into `out_dir`; returns the directory."""
    import subprocess

    from conftest import ROOT

    subprocess.run(["cargo", "build", "--release", "-q", "-p", "fmi-testmodel"], cwd=ROOT, check=True)
    subprocess.run(
        [str(ROOT / "target" / "release" / "fmi-testmodel-dir"), str(out_dir)], check=True, capture_output=True
    )
    return out_dir
