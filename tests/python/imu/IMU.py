"""An inertial measurement unit as an FMI 2.0 Co-Simulation FMU built by another exporter
(pythonfmu): `pythonfmu build -f IMU.py` writes IMU.fmu.

It sits between the LauncherPlant and the AttitudeController and corrupts the angles and
rates the controller reads:

    measured = lag(true) + bias + noise

with a first-order lag of time constant `tau` (exact discretisation over each
communication step, the angle difference wrapped to [-pi, pi)), a constant bias and
Gaussian white noise drawn from numpy's default_rng(`seed`) once per step (the same seed
gives the same run).

Naming (coupling by name): every output carries the name of the controller input it feeds
(`attitude.start.pitch`, `rates.q`, ...); every input carries the name of the plant output
it reads, prefixed with `true.` (`true.attitude.start.pitch`, ...). A master couples
    plant X         -> IMU true.X          (the prefix rule)
    IMU X           -> controller X        (equal names; these replace plant X -> controller X)
    everything else as without the IMU     (plant X -> controller X, controller Y -> plant Y).

Timing: the outputs have direct feedthrough (as a real sensor's samples have no extra
communication-step delay): at a communication point t_k they are the lag state advanced
from t_(k-1) with the input of t_k, plus bias and the noise sample of t_k; do_step commits
that state and draws the next noise. So a master must set the IMU's inputs before it reads
its outputs (the example's exchange runs in slave order: plant -> IMU -> controller).
Before the first step the outputs are the inputs plus the bias (no noise).

Needs the Python environment that built it (numpy, pythonfmu) at run time."""

import math

import numpy as np
from pythonfmu import Fmi2Causality, Fmi2Slave, Fmi2Variability, Integer, Real

ANGLES = [
    "attitude.start.roll",
    "attitude.start.yaw",
    "attitude.start.pitch",
    "attitude.geographic.roll",
    "attitude.geographic.yaw",
    "attitude.geographic.pitch",
    "aero.alpha",
    "aero.beta",
]
RATES = ["rates.p", "rates.q", "rates.r"]
PREFIX = "true."
DEG = math.pi / 180.0


def _wrap(x):
    """x wrapped to [-pi, pi)."""
    return (x + math.pi) % (2.0 * math.pi) - math.pi


class IMU(Fmi2Slave):
    author = "microlauncher example"
    description = (
        "Inertial measurement unit: first-order lag, constant bias and seeded Gaussian noise on the "
        "attitude angles, aerodynamic angles and body rates (inputs true.<name>, outputs <name>)"
    )

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.seed = 1
        self.angle_noise = 0.01 * DEG  # standard deviation [rad]
        self.rate_noise = 0.01 * DEG  # [rad/s]
        self.angle_bias = 0.005 * DEG  # [rad]
        self.rate_bias = 0.005 * DEG  # [rad/s]
        self.tau = 0.005  # lag time constant [s] (a 30 Hz sensor bandwidth)
        self._true = {n: 0.0 for n in ANGLES + RATES}
        self._lagged = None  # lag states, set on the first step
        self._rng = None
        self._a = 1.0
        self._noise = {n: 0.0 for n in ANGLES + RATES}

        for n, desc, unit in [
            ("angle_noise", "Noise standard deviation on every angle", "rad"),
            ("rate_noise", "Noise standard deviation on every rate", "rad/s"),
            ("angle_bias", "Constant bias added to every angle", "rad"),
            ("rate_bias", "Constant bias added to every rate", "rad/s"),
            ("tau", "Time constant of the first-order lag (0: none)", "s"),
        ]:
            self.register_variable(
                Real(
                    n,
                    causality=Fmi2Causality.parameter,
                    variability=Fmi2Variability.tunable,
                    description=f"{desc} [{unit}]",
                )
            )
        self.register_variable(
            Integer(
                "seed",
                causality=Fmi2Causality.parameter,
                variability=Fmi2Variability.fixed,
                description="Seed of the noise generator (numpy default_rng)",
            )
        )
        for n in ANGLES + RATES:
            self.register_variable(
                Real(
                    PREFIX + n,
                    causality=Fmi2Causality.input,
                    start=0.0,
                    description=f"True {n} from the plant",
                    getter=lambda n=n: self._true[n],
                    setter=lambda v, n=n: self._true.__setitem__(n, v),
                )
            )
        for n in ANGLES + RATES:
            self.register_variable(
                Real(
                    n,
                    causality=Fmi2Causality.output,
                    description=f"Measured {n} for the controller",
                    getter=lambda n=n: self._output(n),
                )
            )

    def _bias(self, n):
        return self.rate_bias if n in RATES else self.angle_bias

    def _noise_std(self, n):
        return self.rate_noise if n in RATES else self.angle_noise

    def _gain(self, h):
        return 1.0 - math.exp(-h / self.tau) if self.tau > 0.0 else 1.0

    def _lag(self, n):
        """The lag state advanced over the last step with the current input held."""
        x, y = self._true[n], self._lagged[n]
        if n in RATES:
            return y + self._a * (x - y)
        return _wrap(y + self._a * _wrap(x - y))

    def _output(self, n):
        if self._lagged is None:  # before the first step: pass-through plus bias
            return self._true[n] + self._bias(n)
        y = self._lag(n) + self._bias(n) + self._noise_std(n) * self._noise[n]
        return y if n in RATES else _wrap(y)

    def do_step(self, current_time, step_size):
        if self._rng is None:
            self._rng = np.random.default_rng(int(self.seed))
        if self._lagged is None:
            self._lagged = dict(self._true)
            self._a = self._gain(step_size)
        # Commit the lag over [t - h, t] with the inputs of t (what the outputs showed at t),
        # then draw the noise of the next communication point.
        self._lagged = {n: self._lag(n) for n in ANGLES + RATES}
        self._a = self._gain(step_size)
        self._noise = dict(zip(ANGLES + RATES, self._rng.standard_normal(len(ANGLES) + len(RATES)), strict=True))
        return True
