"""The reference pair: LauncherPlant and AttitudeController coupled by name, as the main job
(crates/mission-runner) couples them, and its end of mission.

The evaluation order at a point is controller, then plant (the controller's outputs depend
on its inputs, the plant's on none of its inputs); both then step, plant first."""

from __future__ import annotations

from cosim.master import GaussSeidel

PLANT, CONTROLLER = "LauncherPlant", "AttitudeController"
# The main job's communication step [s] (microlauncher's REFERENCE_STEP_S).
REFERENCE_STEP_S = 0.02
# The controller's guidance.phase at the end of mission (the cut-off of the last stage).
END_OF_MISSION_PHASE = 8
ORBIT = [
    "orbit.perigee_altitude",
    "orbit.apogee_altitude",
    "orbit.inclination",
    "orbit.eccentricity",
    "orbit.semi_major_axis",
]


def pair(plant, controller, clock="sum", **kwargs):
    """The GaussSeidel master of the two slaves (stepped plant first), evaluated controller
    first."""
    return GaussSeidel([plant, controller], order=[controller, plant], clock=clock, **kwargs)


class EndOfMission:
    """A stop condition: the controller's guidance.phase (or another Integer output
    `variable`) is END_OF_MISSION_PHASE at the point, read by a probe of the master, so at
    every point after the transfers. `phase` is the last value read."""

    def __init__(self, master, controller, variable="guidance.phase"):
        self.probe = master.probe(controller, [variable])
        self.buf, self.i = self.probe.index(variable)
        self.phase = None

    def __call__(self, _master):
        self.phase = self.buf[self.i]
        return self.phase == END_OF_MISSION_PHASE
