"""A run's row, as both engines fill it: the run's inputs, then its results (RESULT_COLUMNS),
status "ok" unless the run failed (an FMI status, exception, no_end_of_mission, low_perigee)."""

from __future__ import annotations

import math

STATUS_LABELS = ["ok", "warning", "discard", "error", "fatal", "pending"]
RESULT_COLUMNS = [
    "status",
    "message",
    "end",
    "t_end",
    "t_cutoff",
    "phase",
    "orbit.perigee_altitude",
    "orbit.apogee_altitude",
    "orbit.inclination",
    "orbit.eccentricity",
    "orbit.semi_major_axis",
    "propellant_remaining",
    "mass",
    "max_dynamic_pressure",
    "max_abs_alpha",
    "max_abs_beta",
    "wall_time",
]
# The plant outputs a row records at the end of a run.
ORBIT = [
    "orbit.perigee_altitude",
    "orbit.apogee_altitude",
    "orbit.inclination",
    "orbit.eccentricity",
    "orbit.semi_major_axis",
    "propellant_remaining",
    "mass",
]


def new_row(run):
    """A run's row before it is flown: its inputs, every result NaN, status ok (both engines)."""
    row = {"index": run["index"], "point": run["point"], **run["inputs"]}
    row.update({k: math.nan for k in RESULT_COLUMNS})
    row.update(status="ok", message="", end="", phase=0)
    return row


def check_min_perigee(row, job):
    """An end of mission below the campaign's min_perigee_altitude is a low_perigee row."""
    mp = job.get("min_perigee")
    if mp is not None and row["end"] == "end_of_mission" and not row["orbit.perigee_altitude"] >= mp:
        row.update(
            status="low_perigee",
            message=f"end of mission with the perigee at "
            f"{row['orbit.perigee_altitude'] / 1e3:.1f} km, below {mp / 1e3:g} km",
        )
