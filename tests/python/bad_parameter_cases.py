"""The table of bad parameters: every class, the FMI call that rejects it and the exact
message logged (docs/robustness.md "Bad parameters"; tests/python/test_bad_parameters.py checks each).

Each case: (FMU, settings {name: value} applied in order in Initialization Mode, the call
that returns fmi2Error, the exact message of the fmi2Error log line)."""

import math

NAN = math.nan
P, C = "LauncherPlant", "AttitudeController"
EXIT = "fmi2ExitInitializationMode"

CASES = [
    # --- plant: vehicle tables (checked as a whole when leaving Initialization Mode) ---
    (
        P,
        {"vehicle.mass_table[1].mass": 0.0},
        EXIT,
        "fmi2ExitInitializationMode: vehicle.mass_table[1].mass: must be positive (got 0.0) (state InitializationMode)",
    ),
    (
        P,
        {"vehicle.mass_table[2].mass": -100.0},
        EXIT,
        "fmi2ExitInitializationMode: vehicle.mass_table[2].mass: must be positive (got -100.0) (state InitializationMode)",
    ),
    (
        P,
        {"vehicle.mass_table[1].roll_inertia": 0.0},
        EXIT,
        "fmi2ExitInitializationMode: vehicle.mass_table[1].roll_inertia: must be positive (got 0.0) (state InitializationMode)",
    ),
    (
        P,
        {"vehicle.mass_table[4].transverse_inertia": -5.0},
        EXIT,
        "fmi2ExitInitializationMode: vehicle.mass_table[4].transverse_inertia: must be positive (got -5.0) (state InitializationMode)",
    ),
    (
        P,
        {"vehicle.mass_table[3].time": 5.0},
        EXIT,
        "fmi2ExitInitializationMode: vehicle.mass_table[3].time: times must not decrease (5.0 after 10.0) (state InitializationMode)",
    ),
    (
        P,
        {"vehicle.mass_table[5].time": 75.0},
        EXIT,
        "fmi2ExitInitializationMode: vehicle.mass_table[5].time: at most two rows may share a time (a jump); three rows at 75.0 (state InitializationMode)",
    ),
    (
        P,
        {"vehicle.mass_table[3].mass": 1e6},
        EXIT,
        "fmi2ExitInitializationMode: vehicle.mass_table[3].mass: mass must never increase (1000000.0 after 5328.998382231417) (state InitializationMode)",
    ),
    (
        P,
        {"vehicle.mass_table.rows": 0},
        "fmi2SetInteger",
        "fmi2SetInteger: vehicle.mass_table.rows (vr 400): 0 is outside its range [1, 16] (state InitializationMode)",
    ),
    (
        P,
        {"vehicle.mass_table.rows": 17},
        "fmi2SetInteger",
        "fmi2SetInteger: vehicle.mass_table.rows (vr 400): 17 is outside its range [1, 16] (state InitializationMode)",
    ),
    (
        P,
        {"vehicle.stage[2].thrust_table.rows": 9},
        "fmi2SetInteger",
        "fmi2SetInteger: vehicle.stage[2].thrust_table.rows (vr 402): 9 is outside its range [0, 8] (state InitializationMode)",
    ),
    (
        P,
        {"vehicle.stage[2].thrust_table.rows": -1},
        "fmi2SetInteger",
        "fmi2SetInteger: vehicle.stage[2].thrust_table.rows (vr 402): -1 is outside its range [0, 8] (state InitializationMode)",
    ),
    (
        P,
        {"vehicle.stage[2].thrust_table.rows": 0},
        EXIT,
        "fmi2ExitInitializationMode: vehicle.stage[2].thrust_table.rows: must not be empty (state InitializationMode)",
    ),
    (
        P,
        {"vehicle.stage[2].thrust_table[2].time": 70.0},
        EXIT,
        "fmi2ExitInitializationMode: vehicle.stage[2].thrust_table[2].time: times must not decrease (70.0 after 76.0) (state InitializationMode)",
    ),
    (
        P,
        {"vehicle.stage[2].thrust_table[1].thrust_vac": -1.0},
        EXIT,
        "fmi2ExitInitializationMode: vehicle.stage[2].thrust_table[1].thrust_vac: must not be negative (got -1.0) (state InitializationMode)",
    ),
    (
        P,
        {"vehicle.stage[2].propellant": 500.0},
        EXIT,
        "fmi2ExitInitializationMode: vehicle.stage[2].propellant: stage 'stage 2 (solid)' burns 963.49 kg over its thrust table but holds 500.00 kg (more than 0.5 % over) (state InitializationMode)",
    ),
    (
        P,
        {"vehicle.stage[2].isp": 0.0},
        "fmi2SetReal",
        "fmi2SetReal: vehicle.stage[2].isp (vr 2193): 0 is outside its range [1, 10000] (state InitializationMode)",
    ),
    (
        P,
        {"vehicle.aero.mach[2]": 0.0},
        EXIT,
        "fmi2ExitInitializationMode: vehicle.aero.mach[2]: Mach breakpoints must increase strictly (0.0 after 0.0) (state InitializationMode)",
    ),
    (
        P,
        {"vehicle.aero.mach_rows": 0},
        "fmi2SetInteger",
        "fmi2SetInteger: vehicle.aero.mach_rows (vr 404): 0 is outside its range [1, 12] (state InitializationMode)",
    ),
    (
        P,
        {"vehicle.aero.reference_area": 0.0},
        "fmi2SetReal",
        "fmi2SetReal: vehicle.aero.reference_area (vr 309): 0 is outside its range [0.000001, 1000] (state InitializationMode)",
    ),
    # --- plant: actuators, initial conditions, integration, failure limits (setters) ---
    (
        P,
        {"actuator.tau_pitch": 0.0},
        "fmi2SetReal",
        "fmi2SetReal: actuator.tau_pitch (vr 314): 0 is outside its range [0.0001, 100] (state InitializationMode)",
    ),
    (
        P,
        {"actuator.tau_roll": -0.1},
        "fmi2SetReal",
        "fmi2SetReal: actuator.tau_roll (vr 312): -0.1 is outside its range [0.0001, 100] (state InitializationMode)",
    ),
    (
        P,
        {"actuator.pitch_limit": 0.0},
        "fmi2SetReal",
        "fmi2SetReal: actuator.pitch_limit (vr 317): 0 is outside its range [0.000000001, 1.5] (state InitializationMode)",
    ),
    (
        P,
        {"actuator.yaw_limit": 2.0},
        "fmi2SetReal",
        "fmi2SetReal: actuator.yaw_limit (vr 316): 2 is outside its range [0.000000001, 1.5] (state InitializationMode)",
    ),
    (
        P,
        {"initial.pitch": 2.0},
        "fmi2SetReal",
        "fmi2SetReal: initial.pitch (vr 305): 2 is outside its range [-1.5707963267948966, 1.5707963267948966] (state InitializationMode)",
    ),
    (
        P,
        {"initial.speed": 0.0},
        "fmi2SetReal",
        "fmi2SetReal: initial.speed (vr 304): 0 is outside its range [0.000001, 10000] (state InitializationMode)",
    ),
    (
        P,
        {"integration.max_step": 0.0},
        "fmi2SetReal",
        "fmi2SetReal: integration.max_step (vr 306): 0 is outside its range [0.00001, 1] (state InitializationMode)",
    ),
    (
        P,
        {"integration.gravity_model": 3},
        "fmi2SetInteger",
        "fmi2SetInteger: integration.gravity_model (vr 405): 3 is outside its range [0, 2] (state InitializationMode)",
    ),
    (
        P,
        {"failure.tumbling_incidence": -1.0},
        "fmi2SetReal",
        "fmi2SetReal: failure.tumbling_incidence (vr 322): -1 is outside its range [0, 3.141592653589793] (state InitializationMode)",
    ),
    (
        P,
        {"initial.azimuth": NAN},
        "fmi2SetReal",
        "fmi2SetReal: initial.azimuth (vr 302): value NaN is not finite (state InitializationMode)",
    ),
    (
        P,
        {"vehicle.mass_table[2].mass": math.inf},
        "fmi2SetReal",
        "fmi2SetReal: vehicle.mass_table[2].mass (vr 1006): value inf is not finite (state InitializationMode)",
    ),
    (
        P,
        {"vehicle.file": "/nonexistent/vehicle.json"},
        "fmi2SetString",
        "fmi2SetString: vehicle.file (vr 450): cannot use '/nonexistent/vehicle.json': /nonexistent/vehicle.json: No such file or directory (os error 2) (state InitializationMode)",
    ),
    (
        P,
        {"vehicle.file": "/dev/zero"},
        "fmi2SetString",
        "fmi2SetString: vehicle.file (vr 450): cannot use '/dev/zero': /dev/zero: not a regular file (state InitializationMode)",
    ),
    # --- controller ---
    (
        C,
        {"control.ascent.k_pitch": -1.0},
        "fmi2SetReal",
        "fmi2SetReal: control.ascent.k_pitch (vr 401): -1 is outside its range [0, 10000] (state InitializationMode)",
    ),
    (
        C,
        {"control.injection.k_r": NAN},
        "fmi2SetReal",
        "fmi2SetReal: control.injection.k_r (vr 425): value NaN is not finite (state InitializationMode)",
    ),
    (
        C,
        {"control.ascent.k_q": 1e5},
        "fmi2SetReal",
        "fmi2SetReal: control.ascent.k_q (vr 404): 100000 is outside its range [0, 10000] (state InitializationMode)",
    ),
    (
        C,
        {"control.stage_gain_scale[2]": -0.5},
        "fmi2SetReal",
        "fmi2SetReal: control.stage_gain_scale[2] (vr 441): -0.5 is outside its range [0, 1000] (state InitializationMode)",
    ),
    (
        C,
        {"guidance.t2": 1.0},
        EXIT,
        "fmi2ExitInitializationMode: guidance.t2: must be after guidance.t1 = 2 s (got 1) (state InitializationMode)",
    ),
    (
        C,
        {"guidance.theta1": -0.1},
        "fmi2SetReal",
        "fmi2SetReal: guidance.theta1 (vr 303): -0.1 is outside its range [0, 1.5707963267948966] (state InitializationMode)",
    ),
    (
        C,
        {"guidance.cutoff_eccentricity": 0.0},
        "fmi2SetReal",
        "fmi2SetReal: guidance.cutoff_eccentricity (vr 311): 0 is outside its range [0.000000001, 0.5] (state InitializationMode)",
    ),
    (
        C,
        {"guidance.k3": math.inf},
        "fmi2SetReal",
        "fmi2SetReal: guidance.k3 (vr 309): value inf is not finite (state InitializationMode)",
    ),
]
