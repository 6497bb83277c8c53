"""cosim: the one fixed-step Gauss-Seidel master of the project's Python side.

The campaign's fmpy engine (campaign/engine_fmpy.py), the Python tests
(tests/python/test_mission_fmpy.py, tests/python/coupling.py), the third-party-FMU example
(examples/python/fly_with_imu.py) and the fmpy benchmark (scripts/bench_fmpy.py) all couple the
FMUs through this package:

- cosim.connection: the coupling by name (an input X is fed by the output X of another slave;
  an input `true.X` by the output X of the slaves before it) and the vectorised transfers
  grouped by destination, source and type;
- cosim.slave: an FMU instance through fmpy (FmpySlave); the master needs only its variables,
  its component and its FMI functions, so the tests' raw ctypes binding fits as well;
- cosim.master: the Gauss-Seidel step (at a communication point the inputs of a slave are set
  just before its outputs are read, in the evaluation order: the controller's command of a
  point drives the plant from that point), the stop conditions, hooks on a transfer (the
  campaign's thrust-misalignment bias), probes read at every point (recording);
- cosim.mission: the reference pair (LauncherPlant, AttitudeController), its end of mission
  (guidance.phase 8) and its orbit outputs.
"""

from cosim.connection import Link, Transfer, connect_by_name
from cosim.master import CLOCKS, GaussSeidel, Outcome, Probe, StatusError
from cosim.slave import FmpySlave

__all__ = [
    "CLOCKS",
    "FmpySlave",
    "GaussSeidel",
    "Link",
    "Outcome",
    "Probe",
    "StatusError",
    "Transfer",
    "connect_by_name",
]
