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
