//! Integration tests of the vehicle module: reference data, validation, JSON, segments.

use std::path::PathBuf;

use microlauncher::vehicle::*;

const G0: f64 = 9.80665;
const DEG: f64 = std::f64::consts::PI / 180.0;

fn reference() -> VehicleParams {
    VehicleParams::reference()
}

fn err(v: &VehicleParams) -> (String, String) {
    let e = v.validate().expect_err("validation must fail");
    (e.path, e.reason)
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

// --- the reference vehicle's documented construction ----------------------------------

// The numbers in the comments and the literal expected values below are those of the
// current tuning, REFERENCE_STAGE2_BURN_S = 53 s and REFERENCE_STAGE3_THRUST_N = 1600 N.

/// Stage-2 ignition (75 s stage-1 burnout + 1 s separation coast), burnout after the
/// REFERENCE_STAGE2_BURN_S burn (129 s, fairing jettison), separation 1 s later (130 s);
/// stage-3 ignition after the 91.7 s coast (220.7 s) [s].
const T_IGN2: f64 = 76.0;
const T_BO2: f64 = T_IGN2 + REFERENCE_STAGE2_BURN_S;
const T_SEP2: f64 = T_BO2 + 1.0;
const T_IGN3: f64 = T_BO2 + 91.7;

/// Stage-2 propellant burned: 51.7 kN at Isp 290 s for REFERENCE_STAGE2_BURN_S
/// (963.49 kg) [kg].
fn stage2_burned() -> f64 {
    51_700.0 / (290.0 * G0) * REFERENCE_STAGE2_BURN_S
}

/// The stage-2 propellant added over the 1000 kg of reference-vehicle.md (-36.51 kg:
/// negative, i.e. removed, with the 53 s burn).
fn stage2_extra() -> f64 {
    stage2_burned() - 1000.0
}

/// Stage-3 propellant flow: REFERENCE_STAGE3_THRUST_N (1.6 kN) at Isp 310 s
/// (0.5263 kg/s) [kg/s].
fn stage3_mdot() -> f64 {
    REFERENCE_STAGE3_THRUST_N / (310.0 * G0)
}

/// Stage-3 burn time until 236 kg are burned (448.4 s) [s].
fn stage3_burn() -> f64 {
    236.0 / stage3_mdot()
}

/// Stage-3 burnout (669.1 s) [s].
fn t_bo3() -> f64 {
    T_IGN3 + stage3_burn()
}

fn props(mass_kg: f64, x_cg: f64, a: f64, b: f64) -> MassProperties {
    MassProperties { mass_kg, x_cg_from_nose_m: x_cg, roll_inertia_kg_m2: a, transverse_inertia_kg_m2: b }
}

/// A row of the original (reference-vehicle.md) table with the extra stage-2 propellant
/// (negative with the current tuning) added as a solid cylinder centred 4.85 m from the nose, 2.9 m long, 0.35 m radius
/// (parallel-axis theorem), as the reference vehicle's docs describe.
fn with_stage2_extra(row: MassProperties) -> MassProperties {
    let (dm, xp, l, r) = (stage2_extra(), 4.85, 2.9, 0.35);
    let m = row.mass_kg + dm;
    let x = (row.mass_kg * row.x_cg_from_nose_m + dm * xp) / m;
    let own = dm * (l * l / 12.0 + r * r / 4.0);
    let b =
        row.transverse_inertia_kg_m2 + row.mass_kg * (row.x_cg_from_nose_m - x).powi(2) + own + dm * (xp - x).powi(2);
    props(m, x, row.roll_inertia_kg_m2 + 0.5 * dm * r * r, b)
}

/// Lift-off row: 6195 kg, 7.50 m, 526, 43295 plus the extra stage-2 propellant.
fn lift_off() -> MassProperties {
    with_stage2_extra(props(6195.0, 7.50, 526.0, 43295.0))
}

/// Stage-1 burnout row (before the separation jump): 1995 kg, 4.97 m, 202, 13664 plus the
/// extra stage-2 propellant.
fn stage1_burnout() -> MassProperties {
    with_stage2_extra(props(1995.0, 4.97, 202.0, 13664.0))
}

/// After the stage-1 separation: 1495 kg, 3.63 m, 122, 1205 plus the extra propellant.
fn stage1_separated() -> MassProperties {
    with_stage2_extra(props(1495.0, 3.63, 122.0, 1205.0))
}

// --- reference data -------------------------------------------------------------------

#[test]
fn reference_validates() {
    let v = reference();
    assert_eq!(v.validate(), Ok(()));
    assert_eq!(v.stages.len(), 3);
    assert_eq!(v.mass_table.len(), 11);
    assert_eq!(v.payload_kg, 50.0);
    // Lift-off mass 6195 - 36.51 kg.
    let l = lift_off();
    assert!(close(l.mass_kg, 6158.491, 0.001), "{}", l.mass_kg);
    assert_eq!(v.mass_table[0].mass_kg, 6195.0 + stage2_extra());
    // The 10 s row: lift-off minus 10 s of the stage-1 thrust/Isp flow; x_cg, A, B
    // linear in mass between lift-off and the stage-1 burnout.
    let b = stage1_burnout();
    let m10 = l.mass_kg - 10.0 * 223_700.0 / (275.0 * G0);
    let f = (l.mass_kg - m10) / (l.mass_kg - b.mass_kg);
    let lerp = |p: f64, q: f64| p + f * (q - p);
    assert!(close(m10, 5328.998, 0.001), "{m10}");
    assert_eq!(v.mass_table[1].t_s, 10.0);
    assert_eq!(v.mass_table[1].mass_kg, m10);
    assert_eq!(v.mass_table[1].x_cg_from_nose_m, lerp(l.x_cg_from_nose_m, b.x_cg_from_nose_m));
    assert_eq!(v.mass_table[1].roll_inertia_kg_m2, lerp(l.roll_inertia_kg_m2, b.roll_inertia_kg_m2));
    assert_eq!(v.mass_table[1].transverse_inertia_kg_m2, lerp(l.transverse_inertia_kg_m2, b.transverse_inertia_kg_m2));
}

#[test]
fn reference_vehicle_json_is_current() {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("resources/reference_vehicle.json");
    let json = reference().to_json_pretty() + "\n";
    if std::env::var("UPDATE_GOLDEN").as_deref() == Ok("1") {
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(&path, &json).unwrap();
    }
    let stored =
        std::fs::read_to_string(&path).expect("resources/reference_vehicle.json (UPDATE_GOLDEN=1 regenerates)");
    assert!(stored == json, "resources/reference_vehicle.json is stale: rerun with UPDATE_GOLDEN=1");
    assert_eq!(VehicleParams::from_json_file(&path).unwrap(), reference());
}

#[test]
fn json_round_trip_equals() {
    let v = reference();
    let back = VehicleParams::from_json_str(&v.to_json_pretty()).unwrap();
    assert_eq!(back, v);
    assert_eq!(back.to_json_pretty(), v.to_json_pretty());
}

#[test]
fn json_unknown_field_is_rejected() {
    let json = reference().to_json_pretty().replacen("\"payload_kg\"", "\"payload_mass\": 1.0, \"payload_kg\"", 1);
    let e = VehicleParams::from_json_str(&json).unwrap_err();
    assert_eq!(e.path, "json");
    assert!(e.reason.contains("unknown field `payload_mass`"), "{}", e.reason);
}

#[test]
fn json_invalid_values_are_rejected() {
    let json = reference().to_json_pretty().replacen("\"payload_kg\": 50.0", "\"payload_kg\": -50.0", 1);
    let e = VehicleParams::from_json_str(&json).unwrap_err();
    assert_eq!(e.to_string(), "payload_kg: must be positive (got -50.0)");
    let e = VehicleParams::from_json_file(std::path::Path::new("/nonexistent/vehicle.json")).unwrap_err();
    assert_eq!(e.path, "/nonexistent/vehicle.json");
}

/// Regression of the API fuzzer's findings (tests/python/test_fuzz_api.py): a device was
/// read until the process ran out of memory, opening a FIFO blocked forever.
#[test]
fn json_file_refuses_devices_fifos_directories_and_huge_files() {
    use std::path::Path;
    for p in ["/dev/zero", "/dev/urandom", "/tmp"] {
        let e = VehicleParams::from_json_file(Path::new(p)).unwrap_err();
        assert_eq!(e.to_string(), format!("{p}: not a regular file"));
    }
    let dir = std::env::temp_dir().join(format!("vehicle_fifo_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let fifo = dir.join("fifo");
    let _ = std::fs::remove_file(&fifo);
    let made = std::process::Command::new("mkfifo").arg(&fifo).status().map(|s| s.success()).unwrap_or(false);
    if made {
        let e = VehicleParams::from_json_file(&fifo).unwrap_err();
        assert!(e.reason.contains("not a regular file"), "{e}");
    }
    let big = dir.join("big.json");
    let f = std::fs::File::create(&big).unwrap();
    f.set_len(microlauncher::vehicle::MAX_VEHICLE_FILE_BYTES + 1).unwrap();
    let e = VehicleParams::from_json_file(&big).unwrap_err();
    assert!(e.reason.contains("larger than 16777216 bytes"), "{e}");
    std::fs::remove_dir_all(&dir).unwrap();
}

// --- validation: one test per error class ---------------------------------------------

#[test]
fn error_non_finite() {
    let mut v = reference();
    v.aero.d4[3] = f64::NAN;
    assert_eq!(err(&v), ("aero.d4[3]".into(), "must be finite (got NaN)".into()));
    let mut v = reference();
    v.mass_table[2].x_cg_from_nose_m = f64::INFINITY;
    assert_eq!(err(&v), ("mass_table[2].x_cg_from_nose_m".into(), "must be finite (got inf)".into()));
    let mut v = reference();
    v.stages[2].thrust_table[1].t_s = f64::NAN;
    assert_eq!(err(&v), ("stages[2].thrust_table[1].t_s".into(), "must be finite (got NaN)".into()));
    let mut v = reference();
    v.events[5].t_s = f64::NEG_INFINITY;
    assert_eq!(err(&v), ("events[5].t_s".into(), "must be finite (got -inf)".into()));
    let mut v = reference();
    v.aero.mach[0] = f64::NAN;
    assert_eq!(err(&v), ("aero.mach[0]".into(), "must be finite (got NaN)".into()));
    let mut v = reference();
    v.rcs.arm_m = f64::NAN;
    assert_eq!(err(&v), ("rcs.arm_m".into(), "must be finite (got NaN)".into()));
}

#[test]
fn error_non_positive_mass_or_inertia() {
    let mut v = reference();
    v.mass_table[0].mass_kg = 0.0;
    assert_eq!(err(&v), ("mass_table[0].mass_kg".into(), "must be positive (got 0.0)".into()));
    let mut v = reference();
    v.mass_table[6].roll_inertia_kg_m2 = -1.0;
    assert_eq!(err(&v), ("mass_table[6].roll_inertia_kg_m2".into(), "must be positive (got -1.0)".into()));
    let mut v = reference();
    v.mass_table[10].transverse_inertia_kg_m2 = 0.0;
    assert_eq!(err(&v), ("mass_table[10].transverse_inertia_kg_m2".into(), "must be positive (got 0.0)".into()));
}

#[test]
fn error_times_decreasing() {
    let mut v = reference();
    v.mass_table[3].t_s = 74.0;
    let e = v.validate().unwrap_err();
    assert_eq!(e.to_string(), "mass_table[3].t_s: times must not decrease (74.0 after 75.0)");
    let mut v = reference();
    v.stages[0].thrust_table[2].t_s = 9.5;
    assert_eq!(err(&v), ("stages[0].thrust_table[2].t_s".into(), "times must not decrease (9.5 after 10.0)".into()));
}

#[test]
fn error_three_equal_times() {
    let mut v = reference();
    v.mass_table[4].t_s = 75.0;
    assert_eq!(
        err(&v),
        ("mass_table[4].t_s".into(), "at most two rows may share a time (a jump); three rows at 75.0".into())
    );
}

#[test]
fn error_empty_tables() {
    let mut v = reference();
    v.mass_table.clear();
    assert_eq!(err(&v), ("mass_table".into(), "must not be empty".into()));
    let mut v = reference();
    v.stages[1].thrust_table.clear();
    assert_eq!(err(&v), ("stages[1].thrust_table".into(), "must not be empty".into()));
    let mut v = reference();
    v.stages.clear();
    v.events.clear();
    assert_eq!(err(&v), ("stages".into(), "must not be empty".into()));
    let mut v = reference();
    v.aero.mach.clear();
    assert_eq!(err(&v), ("aero.mach".into(), "must not be empty".into()));
}

#[test]
fn error_aero_vector_length() {
    let mut v = reference();
    v.aero.b3.pop();
    assert_eq!(err(&v), ("aero.b3".into(), "length 8 differs from the Mach vector's length 9".into()));
}

#[test]
fn error_mach_not_strictly_increasing() {
    let mut v = reference();
    v.aero.mach[3] = 1.0;
    assert_eq!(err(&v), ("aero.mach[3]".into(), "Mach breakpoints must increase strictly (1.0 after 1.0)".into()));
}

#[test]
fn error_negative_thrust() {
    let mut v = reference();
    v.stages[0].thrust_table[1].thrust_vac_n = -1.0;
    assert_eq!(err(&v), ("stages[0].thrust_table[1].thrust_vac_n".into(), "must not be negative (got -1.0)".into()));
}

#[test]
fn error_negative_exit_area() {
    let mut v = reference();
    v.stages[2].nozzle_exit_area_m2 = -0.02;
    assert_eq!(err(&v), ("stages[2].nozzle_exit_area_m2".into(), "must not be negative (got -0.02)".into()));
}

#[test]
fn error_non_positive_time_constant() {
    let mut v = reference();
    v.actuators.tau_yaw_s = 0.0;
    assert_eq!(err(&v), ("actuators.tau_yaw_s".into(), "must be positive (got 0.0)".into()));
}

#[test]
fn error_non_positive_limit() {
    let mut v = reference();
    v.actuators.pitch_limit_rad = -0.1;
    assert_eq!(err(&v), ("actuators.pitch_limit_rad".into(), "must be positive (got -0.1)".into()));
    let mut v = reference();
    v.actuators.roll_limit = 0.0;
    assert_eq!(err(&v), ("actuators.roll_limit".into(), "must be positive (got 0.0)".into()));
}

#[test]
fn error_propellant_overburn() {
    let mut v = reference();
    v.stages[1].propellant_kg = 840.0;
    assert_eq!(
        err(&v),
        (
            "stages[1].propellant_kg".into(),
            "stage 'stage 2 (solid)' burns 963.49 kg over its thrust table but holds 840.00 kg (more than 0.5 % over)"
                .into()
        )
    );
    // 958 kg is just outside the 0.5 % tolerance (958 * 1.005 = 962.79 < 963.49) ...
    v.stages[1].propellant_kg = 958.0;
    assert_eq!(err(&v).0, "stages[1].propellant_kg");
    // ... 959 kg within it (963.80 kg).
    v.stages[1].propellant_kg = 959.0;
    assert_eq!(v.validate(), Ok(()));
}

#[test]
fn error_mass_increasing() {
    let mut v = reference();
    v.mass_table[4].mass_kg = 1700.0;
    let after = stage1_separated().mass_kg;
    assert!(close(after, 1458.491, 0.001), "{after}");
    assert_eq!(err(&v), ("mass_table[4].mass_kg".into(), format!("mass must never increase (1700.0 after {after:?})")));
}

#[test]
fn error_payload_non_positive() {
    let mut v = reference();
    v.payload_kg = 0.0;
    assert_eq!(err(&v), ("payload_kg".into(), "must be positive (got 0.0)".into()));
}

#[test]
fn error_reference_area_or_length() {
    let mut v = reference();
    v.aero.reference_area_m2 = 0.0;
    assert_eq!(err(&v), ("aero.reference_area_m2".into(), "must be positive (got 0.0)".into()));
    let mut v = reference();
    v.aero.reference_length_m = -0.8;
    assert_eq!(err(&v), ("aero.reference_length_m".into(), "must be positive (got -0.8)".into()));
}

#[test]
fn error_event_stage_does_not_exist() {
    let mut v = reference();
    v.events[3].kind = EventKind::Ignition { stage: 4 };
    assert_eq!(err(&v), ("events[3].kind".into(), "stage 4 does not exist (stages are numbered 1 to 3)".into()));
    let mut v = reference();
    v.events[6].kind = EventKind::Separation { stage: 0 };
    assert_eq!(err(&v), ("events[6].kind".into(), "stage 0 does not exist (stages are numbered 1 to 3)".into()));
}

#[test]
fn error_overlapping_burns() {
    let mut v = reference();
    v.stages[1].thrust_table.insert(0, ThrustPoint { t_s: T_IGN2, thrust_vac_n: 0.0 });
    v.stages[1].thrust_table.insert(0, ThrustPoint { t_s: 70.0, thrust_vac_n: 0.0 });
    assert_eq!(
        err(&v),
        ("stages[1].thrust_table".into(), format!("burn 70.0..{T_BO2:?} s overlaps stages[0] (0.0..75.0 s)"))
    );
}

// --- tables, segments, events ---------------------------------------------------------

#[test]
fn breakpoints() {
    assert_eq!((T_IGN2, T_BO2, T_SEP2, T_IGN3), (76.0, 129.0, 130.0, 220.7));
    assert!(close(t_bo3(), 669.11, 0.01), "{}", t_bo3());
    assert_eq!(reference().breakpoint_times(), vec![0.0, 10.0, 75.0, T_IGN2, T_BO2, T_SEP2, T_IGN3, t_bo3()]);
}

#[test]
fn segments_at_jumps_give_left_and_right_values() {
    let v = reference();
    // Stage-1 separation at 75 s: 1958.49 kg at the end of the previous segment, 1458.49
    // after (1995 and 1495 plus the (negative) extra stage-2 propellant).
    let before = v.segment(60.0);
    assert_eq!(before.t_end_s, 75.0);
    let left = before.mass_properties(75.0);
    let expected = stage1_burnout();
    assert!(close(expected.mass_kg, 1958.491, 0.001), "{}", expected.mass_kg);
    assert!(close(left.mass_kg, expected.mass_kg, 1e-9));
    assert!(close(left.x_cg_from_nose_m, expected.x_cg_from_nose_m, 1e-12));
    assert!(close(left.roll_inertia_kg_m2, expected.roll_inertia_kg_m2, 1e-9));
    assert!(close(left.transverse_inertia_kg_m2, expected.transverse_inertia_kg_m2, 1e-8));
    assert!(close(before.thrust_vac_n(75.0), 139_800.0, 1e-9));
    let after = v.segment(75.0);
    assert_eq!(after.mass_start, stage1_separated());
    assert_eq!(after.mass_rate, MassProperties::default());
    assert_eq!(after.thrust_vac_n(75.5), 0.0);
    assert_eq!(after.burning_stage(), None);
    assert_eq!(after.t_end_s, T_IGN2);
    // Thrust step at 10 s.
    assert_eq!(v.segment(5.0).thrust_vac_n(10.0), 223_700.0);
    assert_eq!(v.segment(10.0).thrust_vac_n(10.0), 139_800.0);
    // Fairing jettison at 129 s and stage-2 separation at 130 s (120 s: during the
    // stage-2 burn).
    const { assert!(T_IGN2 < 120.0 && 120.0 < T_BO2) };
    let s = v.segment(120.0);
    assert!(close(s.mass_properties(T_BO2).mass_kg, 495.0, 1e-9));
    assert_eq!(s.thrust_vac_n(T_BO2), 51_700.0);
    let s = v.segment(T_BO2);
    assert_eq!(s.mass_start.mass_kg, 470.0);
    assert_eq!(s.thrust_vac_n(T_BO2), 0.0);
    assert_eq!(s.mass_properties(T_SEP2).mass_kg, 470.0);
    assert_eq!(v.segment(T_SEP2).mass_start.mass_kg, 350.0);
    // Stage-3 burnout.
    let t3 = t_bo3();
    assert!(T_IGN3 < 500.0 && 500.0 < t3);
    let s = v.segment(500.0);
    assert!(close(s.mass_properties(t3).mass_kg, 114.0, 1e-9));
    assert_eq!(s.thrust_vac_n(t3), REFERENCE_STAGE3_THRUST_N);
    assert_eq!(v.segment(t3).thrust_vac_n(t3), 0.0);
    assert_eq!(v.segment(t3).t_end_s, f64::INFINITY);
}

#[test]
fn mass_properties_at_a_few_times() {
    let v = reference();
    let mdot1 = 223_700.0 / (275.0 * G0);
    let l = lift_off();
    let m10 = l.mass_kg - 10.0 * 223_700.0 / (275.0 * G0);
    let m = v.mass_properties(5.0);
    assert!(close(m.mass_kg, l.mass_kg - 0.5 * (l.mass_kg - m10), 1e-9));
    assert!(close(m.mass_kg, l.mass_kg - 5.0 * mdot1, 0.01));
    // Linear in mass between lift-off and burnout (4200 kg apart): x_cg at 5 s.
    let b = stage1_burnout();
    let f = (l.mass_kg - m.mass_kg) / 4200.0;
    assert!(close(m.x_cg_from_nose_m, l.x_cg_from_nose_m - f * (l.x_cg_from_nose_m - b.x_cg_from_nose_m), 1e-4));
    // Half-way through the stage-2 burn (76 s to 129 s).
    let sep = stage1_separated();
    let m = v.mass_properties(0.5 * (T_IGN2 + T_BO2));
    assert!(close(m.mass_kg, (sep.mass_kg + 495.0) / 2.0, 1e-9));
    assert!(close(m.x_cg_from_nose_m, (sep.x_cg_from_nose_m + 2.861) / 2.0, 1e-12));
    assert!(close(m.roll_inertia_kg_m2, (sep.roll_inertia_kg_m2 + 46.0) / 2.0, 1e-9));
    assert!(close(m.transverse_inertia_kg_m2, (sep.transverse_inertia_kg_m2 + 632.0) / 2.0, 1e-9));
    // In the coast after the stage-2 separation (130 s to 220.7 s).
    const { assert!(T_SEP2 < 200.0 && 200.0 < T_IGN3) };
    let m = v.mass_properties(200.0);
    assert_eq!((m.mass_kg, m.x_cg_from_nose_m), (350.0, 2.45));
    let m = v.mass_properties(300.0);
    assert!(close(m.mass_kg, 350.0 - 236.0 * (300.0 - T_IGN3) / stage3_burn(), 1e-9));
    assert!(close(m.mass_kg, 350.0 - (300.0 - T_IGN3) * stage3_mdot(), 1e-9));
    assert!(close(m.mass_kg, 308.26, 0.01));
    assert!(800.0 > t_bo3());
    let m = v.mass_properties(800.0);
    assert_eq!(
        m,
        MassProperties {
            mass_kg: 114.0,
            x_cg_from_nose_m: 2.11,
            roll_inertia_kg_m2: 9.0,
            transverse_inertia_kg_m2: 59.0
        }
    );
    let m = v.mass_properties(-1.0);
    assert_eq!(m.mass_kg, l.mass_kg);
    // Slope during the stage-1 second phase equals the propellant flow within 0.05 %.
    let s = v.segment(40.0);
    let mdot = 139_800.0 / (275.0 * G0);
    assert!((s.mass_rate.mass_kg + mdot).abs() / mdot < 5e-4, "{}", s.mass_rate.mass_kg);
}

#[test]
fn thrust_at_a_few_times() {
    let v = reference();
    let cases = [
        (5.0, 223_700.0, Some(0), 12.1, 0.20),
        (50.0, 139_800.0, Some(0), 12.1, 0.20),
        (100.0, 51_700.0, Some(1), 6.5, 0.12),
        (300.0, REFERENCE_STAGE3_THRUST_N, Some(2), 3.2, 0.02),
        (800.0, 0.0, None, 3.2, 0.02),
    ];
    for (t, thrust, stage, x_noz, area) in cases {
        let s = v.segment(t);
        assert_eq!(s.thrust_vac_n(t), thrust, "t = {t}");
        assert_eq!(v.thrust_vac_n(t), thrust, "t = {t}");
        assert_eq!(s.burning_stage(), stage, "t = {t}");
        assert_eq!(s.nozzle_exit_from_nose_m(), x_noz, "t = {t}");
        assert_eq!(s.nozzle_exit_area_m2(), area, "t = {t}");
    }
    assert_eq!(v.thrust_vac_n(75.5), 0.0);
    assert!(T_IGN2 < 100.0 && 100.0 < T_BO2 && T_IGN3 < 300.0 && 300.0 < t_bo3() && 800.0 > t_bo3());
    const { assert!(T_SEP2 < 180.0 && 180.0 < T_IGN3) };
    assert_eq!(v.thrust_vac_n(180.0), 0.0);
}

#[test]
fn sea_level_thrust_at_lift_off() {
    let v = reference();
    let s = v.segment(0.0);
    let t = thrust_n(s.thrust_vac_n(0.0), 101_325.0, s.nozzle_exit_area_m2());
    assert!(close(t, 203_435.0, 1e-6));
    // Thrust-to-weight 3.704 in vacuum, 3.704 * (203435 / 223700) = 3.368 at sea level
    // (lift-off mass 6158.49 kg).
    let tw = t / (s.mass_start.mass_kg * G0);
    assert!(close(tw, 3.368, 0.001), "{tw}");
}

#[test]
fn burned_propellant_matches_mass_table() {
    let v = reference();
    let drops = [(0.0, 75.0), (T_IGN2, T_BO2), (T_IGN3, t_bo3())];
    let expected_burn = [4199.01, 963.49, 236.00];
    assert!(close(stage2_burned(), 963.491, 0.001));
    for (i, ((t0, t1), eb)) in drops.iter().zip(expected_burn).enumerate() {
        let burned = v.stages[i].burned_propellant_kg();
        assert!(close(burned, eb, 0.01), "stage {}: {burned}", i + 1);
        let m0 = v.segment(*t0).mass_start.mass_kg;
        let m1 = v.segment(t1 - 1.0).mass_properties(*t1).mass_kg;
        let drop = m0 - m1;
        assert!((burned - drop).abs() / drop < 0.005, "stage {}: burned {burned}, table drop {drop}", i + 1);
        assert!(burned <= v.stages[i].propellant_kg * 1.005);
    }
    // Stage 2 holds (963.49 + 1.5).round() = 965 kg (1.51 kg unburned); stage 3 keeps
    // 240 - 236 = 4 kg (the 4 kg unusable residual).
    assert_eq!(v.stages[1].propellant_kg, (stage2_burned() + 1.5).round());
    assert_eq!(v.stages[1].propellant_kg, 965.0);
    assert!(close(v.stages[2].propellant_kg - v.stages[2].burned_propellant_kg(), 4.0, 0.01));
}

#[test]
fn stage_number_follows_separations() {
    let v = reference();
    assert_eq!(v.stage_number(-1.0), 1);
    assert_eq!(v.stage_number(0.0), 1);
    assert_eq!(v.stage_number(74.99), 1);
    assert_eq!(v.stage_number(75.0), 2);
    assert_eq!(v.stage_number(T_SEP2 - 0.01), 2);
    assert_eq!(v.stage_number(T_SEP2), 3);
    assert_eq!(v.stage_number(1e4), 3);
    // In the coast after separation the nozzle data are those of the current stage.
    assert_eq!(v.segment(75.5).nozzle_exit_from_nose_m(), 6.5);
    const { assert!(T_SEP2 < 180.0 && 180.0 < T_IGN3) };
    assert_eq!(v.segment(180.0).nozzle_exit_from_nose_m(), 3.2);
}

#[test]
fn frozen_segment_after_cut_off() {
    let v = reference();
    // Cut-off at 400 s, inside the stage-3 burn (220.7 s to 669.1 s).
    assert!(T_IGN3 < 300.0 && 400.0 < t_bo3());
    let s = v.segment(300.0);
    let fz = s.frozen(400.0);
    let m = s.mass_properties(400.0);
    assert_eq!(fz.t_start_s, 400.0);
    assert_eq!(fz.mass_properties(400.0), m);
    assert_eq!(fz.mass_properties(500.0), m);
    assert_eq!(fz.thrust_vac_n(450.0), 0.0);
    assert_eq!(fz.burning_stage(), None);
    assert_eq!(fz.nozzle_exit_from_nose_m(), 3.2);
    assert!(close(m.mass_kg, 350.0 - 236.0 * (400.0 - T_IGN3) / stage3_burn(), 1e-9));
}

#[test]
fn mass_is_monotone_and_inertia_positive_over_the_flight() {
    let v = reference();
    let mut last = f64::INFINITY;
    let bps = v.breakpoint_times();
    let mut t = 0.0;
    while t < 700.0 {
        let s = v.segment(t);
        let t_end = s.t_end_s.min(700.0);
        for k in 0..=10 {
            let tk = t + (t_end - t) * k as f64 / 10.0;
            let m = s.mass_properties(tk);
            assert!(m.mass_kg <= last + 1e-9, "t = {tk}");
            assert!(m.roll_inertia_kg_m2 > 0.0 && m.transverse_inertia_kg_m2 > 0.0);
            last = m.mass_kg;
        }
        assert!(t_end == 700.0 || bps.contains(&t_end));
        t = t_end;
    }
}

// --- aerodynamics and thrust on the reference vehicle ---------------------------------

#[test]
fn aero_signs_and_static_margin_at_lift_off() {
    let v = reference();
    let x_cg = v.mass_properties(0.0).x_cg_from_nose_m;
    assert_eq!(x_cg, lift_off().x_cg_from_nose_m);
    assert!(close(x_cg, 7.5157, 1e-4), "{x_cg}");
    let a = &v.aero;
    let q = 50_000.0;
    let f0 = q * a.reference_area_m2;
    let h0 = f0 * a.reference_length_m;
    let c = a.coefficients(0.9, 3.0 * DEG, 0.0, 0.0, 0.0, 0.0, true);
    let (f, m) = a.loads_about_cg(&c, q, x_cg);
    assert!(f.y > 0.0, "positive alpha gives +y force");
    assert!(m.z / h0 > 0.0, "positive alpha pitches up about the CG");
    assert!(close(-(m.z / h0) / (f.y / f0), (3.5 - x_cg) / 0.8, 1e-6), "static margin in calibres");
    assert!(close(-(m.z / h0) / (f.y / f0), -5.020, 1e-3));
    assert!(close(f.x / f0, -0.39, 1e-12)); // C_A(0.9) = 0.39 (monotone cubic between 0.30 at M 0.8 and 0.50 at M 1.0)
    let c = a.coefficients(0.9, 0.0, 3.0 * DEG, 0.0, 0.0, 0.0, true);
    let (f, m) = a.loads_about_cg(&c, q, x_cg);
    assert!(f.z < 0.0, "positive beta gives -z force");
    assert!(m.y / h0 > 0.0, "positive beta gives positive C_m");
    assert!(close((m.y / h0) / (f.z / f0), (3.5 - x_cg) / 0.8, 1e-6));
    // The margin shrinks as the CG moves forward: at stage-1 burnout x_cg = 4.97 m.
    let x_bo = v.segment(60.0).mass_properties(75.0).x_cg_from_nose_m;
    assert!(close(x_bo, stage1_burnout().x_cg_from_nose_m, 1e-12));
    assert!(close(x_bo, 4.9722, 1e-4), "{x_bo}");
    let c = a.coefficients(0.9, 3.0 * DEG, 0.0, 0.0, 0.0, 0.0, true);
    let (f, m) = a.loads_about_cg(&c, q, x_bo);
    assert!(close(-(m.z / h0) / (f.y / f0), (3.5 - x_bo) / 0.8, 1e-6));
}

#[test]
fn thrust_loads_on_the_reference_vehicle() {
    let v = reference();
    let s = v.segment(0.0);
    let x_t = s.mass_start.x_cg_from_nose_m - s.nozzle_exit_from_nose_m();
    assert!(close(x_t, lift_off().x_cg_from_nose_m - 12.1, 1e-12));
    assert!(close(x_t, -4.5843, 1e-4), "{x_t}");
    let t = 200_000.0;
    let d = 3.0 * DEG;
    let (f, m) = thrust_loads(t, 0.0, d, x_t, &v.rcs, 0.0);
    assert!(close(f.y, -t * d.sin(), 1e-9));
    assert!(m.z > 0.0 && close(m.z, -x_t * t * d.sin(), 1e-6));
    let (f, m) = thrust_loads(t, d, 0.0, x_t, &v.rcs, 0.0);
    assert!(close(f.z, t * d.sin(), 1e-9));
    // M = -x_T Z: with the nozzle behind the CG (x_T < 0) a positive delta_m gives M > 0.
    assert!(m.y > 0.0 && close(m.y, -x_t * t * d.sin(), 1e-6));
    let (_, m) = thrust_loads(0.0, 0.0, 0.0, x_t, &v.rcs, -1.0);
    assert_eq!(m.x, -8.0);
}

#[test]
fn actuator_saturation_on_the_reference_vehicle() {
    let a = reference().actuators;
    let d = Deflections { roll: -0.5, yaw_m_rad: 0.02, pitch_n_rad: 0.0 };
    let u = Commands { u_l: 10.0 * a.roll_limit, u_m: -10.0 * a.yaw_limit_rad, u_n: 10.0 * a.pitch_limit_rad };
    let r = a.rates(&d, &u);
    assert!(close(r.roll, (1.0 + 0.5) / 0.1, 1e-12));
    assert!(close(r.yaw_m_rad, (-0.10472 - 0.02) / 0.1, 1e-12));
    assert!(close(r.pitch_n_rad, 0.10472 / 0.1, 1e-12));
}

// --- the staged form (vehicle::staging) -------------------------------------------------

/// A four-stage vehicle in the staged form: stage 1 two thrust steps, stage 2 after a coast,
/// stage 3 for a fixed time with a drop 2 s after its burnout, stage 4 at a fixed time; the
/// mass properties of stage 1 by three rows of propellant consumed.
fn four_stage_json() -> String {
    let base: serde_json::Value = serde_json::to_value(reference()).unwrap();
    let stage = |name: &str, dry: f64, prop: f64, engine: serde_json::Value, ignition: serde_json::Value| {
        serde_json::json!({
            "name": name, "dry_mass_kg": dry, "propellant_kg": prop, "engine": engine, "ignition": ignition,
            "mass_properties": [
                {"propellant_consumed_kg": 0.0, "x_cg_from_nose_m": 5.0, "roll_inertia_kg_m2": 100.0, "transverse_inertia_kg_m2": 5000.0},
                {"propellant_consumed_kg": prop, "x_cg_from_nose_m": 4.0, "roll_inertia_kg_m2": 60.0, "transverse_inertia_kg_m2": 3000.0}
            ]
        })
    };
    let mut s1 = stage(
        "booster",
        500.0,
        4000.0,
        serde_json::json!({"thrust_steps": [{"duration_s": 10.0, "thrust_vac_n": 200000.0}, {"thrust_vac_n": 120000.0}],
                           "isp_vac_s": 275.0, "nozzle_exit_area_m2": 0.2, "nozzle_exit_from_nose_m": 12.0}),
        serde_json::json!({"at_s": 0.0}),
    );
    s1["mass_properties"] = serde_json::json!([
        {"propellant_consumed_kg": 0.0, "x_cg_from_nose_m": 7.5, "roll_inertia_kg_m2": 500.0, "transverse_inertia_kg_m2": 40000.0},
        {"propellant_consumed_kg": 1000.0, "x_cg_from_nose_m": 7.0, "roll_inertia_kg_m2": 420.0, "transverse_inertia_kg_m2": 33000.0},
        {"propellant_consumed_kg": 4000.0, "x_cg_from_nose_m": 5.0, "roll_inertia_kg_m2": 200.0, "transverse_inertia_kg_m2": 14000.0}
    ]);
    let s2 = stage(
        "second",
        120.0,
        900.0,
        serde_json::json!({"thrust_vac_n": 50000.0, "isp_vac_s": 290.0, "nozzle_exit_from_nose_m": 6.5}),
        serde_json::json!({"after_previous_burnout_s": 1.5}),
    );
    let mut s3 = stage(
        "third",
        60.0,
        240.0,
        serde_json::json!({"thrust_vac_n": 1600.0, "isp_vac_s": 310.0, "isp_g0_m_s2": 9.81, "nozzle_exit_from_nose_m": 3.2}),
        serde_json::json!({"after_previous_burnout_s": 0.0}),
    );
    s3["burn"] = serde_json::json!({"for_s": 400.0});
    s3["separation_after_burnout_s"] = serde_json::json!(2.0);
    let s4 = stage(
        "kick",
        10.0,
        20.0,
        serde_json::json!({"thrust_vac_n": 500.0, "isp_vac_s": 300.0, "nozzle_exit_from_nose_m": 2.0}),
        serde_json::json!({"at_s": 700.0}),
    );
    serde_json::json!({
        "name": "four stages", "payload_kg": 30.0,
        "staging": {"stages": [s1, s2, s3, s4]},
        "aero": base["aero"], "actuators": base["actuators"], "rcs": base["rcs"]
    })
    .to_string()
}

/// The expansion against the closed forms: depletion times (steps, then the rest at the last
/// thrust), the fixed burn, the coasts, the masses of the stack at every event, the mass flow
/// as the slope of the mass table, the properties at the row of 1000 kg consumed, Tsiolkovsky's
/// speed change per burn from the tables, and the stage number after each drop.
#[test]
fn a_staged_vehicle_expands_to_the_closed_forms() {
    let v = VehicleParams::from_json_str(&four_stage_json()).expect("a valid staged vehicle");
    assert_eq!(v.stages.len(), 4);
    let mdot = |t: f64, isp: f64, g0: f64| t / (isp * g0);
    // Stage 1: 10 s at 200 kN, then 120 kN until the 4000 kg are burned.
    let burned_10 = 10.0 * mdot(200e3, 275.0, G0);
    let t_bo1 = 10.0 + (4000.0 - burned_10) * 275.0 * G0 / 120e3;
    let t_ign2 = t_bo1 + 1.5;
    let t_bo2 = t_ign2 + 900.0 * 290.0 * G0 / 50e3;
    let (t_ign3, t_bo3) = (t_bo2, t_bo2 + 400.0);
    let t_sep3 = t_bo3 + 2.0;
    let t_bo4 = 700.0 + 20.0 * 300.0 * G0 / 500.0;
    let at = |kind: EventKind| v.events.iter().find(|e| e.kind == kind).map(|e| e.t_s).unwrap();
    for (kind, t) in [
        (EventKind::Burnout { stage: 1 }, t_bo1),
        (EventKind::Separation { stage: 1 }, t_ign2),
        (EventKind::Ignition { stage: 2 }, t_ign2),
        (EventKind::Burnout { stage: 2 }, t_bo2),
        (EventKind::Separation { stage: 2 }, t_ign3),
        (EventKind::Burnout { stage: 3 }, t_bo3),
        (EventKind::Separation { stage: 3 }, t_sep3),
        (EventKind::Ignition { stage: 4 }, 700.0),
        (EventKind::Burnout { stage: 4 }, t_bo4),
    ] {
        assert!(close(at(kind), t, 1e-9 * t), "{kind:?}: {} against {t}", at(kind));
    }
    assert!(!v.events.iter().any(|e| e.kind == EventKind::Separation { stage: 4 }), "the top stage stays");
    // From here on the tables' own event times (the closed forms above agree to rounding).
    let (t_bo1, t_ign2, t_bo2) = (
        at(EventKind::Burnout { stage: 1 }),
        at(EventKind::Ignition { stage: 2 }),
        at(EventKind::Burnout { stage: 2 }),
    );
    let (t_ign3, t_bo3, t_sep3) = (
        at(EventKind::Ignition { stage: 3 }),
        at(EventKind::Burnout { stage: 3 }),
        at(EventKind::Separation { stage: 3 }),
    );
    let t_bo4 = at(EventKind::Burnout { stage: 4 });
    // Masses: the whole stack, then each drop takes the stage's dry mass and what is left.
    let full = [30.0 + 4500.0 + 1020.0 + 300.0 + 30.0, 30.0 + 1020.0 + 300.0 + 30.0, 30.0 + 300.0 + 30.0, 30.0 + 30.0];
    assert_eq!(v.mass_properties(0.0).mass_kg, full[0]);
    assert!(close(v.segment(t_bo1 - 1.0).mass_properties(t_bo1).mass_kg, full[0] - 4000.0, 1e-9));
    assert_eq!(v.mass_properties(t_ign2).mass_kg, full[1]);
    let burned3 = 400.0 * mdot(1600.0, 310.0, 9.81);
    assert!(close(v.mass_properties(t_bo3 + 1.0).mass_kg, full[2] - burned3, 1e-9));
    assert_eq!(v.mass_properties(t_sep3).mass_kg, full[3]);
    assert!(close(v.mass_properties(900.0).mass_kg, 40.0, 1e-9));
    // The mass table's slopes are the mass flows of the thrust steps.
    assert!(close(v.segment(5.0).mass_rate.mass_kg, -mdot(200e3, 275.0, G0), 1e-9));
    assert!(close(v.segment(20.0).mass_rate.mass_kg, -mdot(120e3, 275.0, G0), 1e-9));
    assert!(close(v.segment(t_ign3 + 1.0).mass_rate.mass_kg, -mdot(1600.0, 310.0, 9.81), 1e-12));
    // Stage 1's properties: 7.0 m, 420, 33000 at the time 1000 kg are burned (in the second
    // step), 460 kg m^2 of roll inertia at 500 kg (in the first).
    let t_1000 = 10.0 + (1000.0 - burned_10) / mdot(120e3, 275.0, G0);
    let t_500 = 500.0 / mdot(200e3, 275.0, G0);
    let p = v.mass_properties(t_1000);
    assert!(close(p.x_cg_from_nose_m, 7.0, 1e-12) && close(p.transverse_inertia_kg_m2, 33000.0, 1e-9), "{p:?}");
    assert!(close(v.mass_properties(t_500).roll_inertia_kg_m2, 460.0, 1e-9));
    // The expanded Isp is the same exhaust velocity over the standard g0 (stage 3's 9.81).
    assert!(close(v.stages[2].isp_vac_s * G0, 310.0 * 9.81, 1e-9));
    // Tsiolkovsky per burn: the integral of T_vac / m over the tables' pieces (Simpson, 200
    // intervals per piece) is Isp g0 ln(m0 / m1).
    let breakpoints = v.breakpoint_times();
    let dv = |t0: f64, t1: f64| -> f64 {
        let mut sum = 0.0;
        for w in breakpoints.windows(2).filter(|w| w[0] >= t0 && w[1] <= t1 && w[1] > w[0]) {
            let seg = v.segment(w[0]);
            let f = |t: f64| seg.thrust_vac_n(t) / seg.mass_properties(t).mass_kg;
            let n = 200;
            let h = (w[1] - w[0]) / n as f64;
            let mut s = f(w[0]) + f(w[1]);
            for i in 1..n {
                s += f(w[0] + i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 };
            }
            sum += s * h / 3.0;
        }
        sum
    };
    let ln = |a: f64, b: f64| (a / b).ln();
    for (t0, t1, ve, m0, m1) in [
        (0.0, t_bo1, 275.0 * G0, full[0], full[0] - 4000.0),
        (t_ign2, t_bo2, 290.0 * G0, full[1], full[1] - 900.0),
        (t_ign3, t_bo3, 310.0 * 9.81, full[2], full[2] - burned3),
        (700.0, t_bo4, 300.0 * G0, full[3], full[3] - 20.0),
    ] {
        let expected = ve * ln(m0, m1);
        assert!(close(dv(t0, t1), expected, 1e-9 * expected), "{t0} s: {} against {expected}", dv(t0, t1));
    }
    for (t, stage) in [(0.0, 1), (t_ign2.next_down(), 1), (t_ign2, 2), (t_sep3.next_down(), 3), (t_sep3, 4)] {
        assert_eq!(v.stage_number(t), stage, "t = {t}");
    }
    // The drop: centre of mass and inertia jump to the next stage's full row.
    assert_eq!(v.mass_properties(t_ign2).x_cg_from_nose_m, 5.0);
    assert_eq!(v.segment(t_bo1 - 1.0).mass_properties(t_bo1).x_cg_from_nose_m, 5.0);
    assert_eq!(v.mass_properties(t_ign2).transverse_inertia_kg_m2, 5000.0);
    // One stage, to depletion: the shortest form.
    let one: serde_json::Value = serde_json::from_str(&four_stage_json()).unwrap();
    let mut one = one;
    one["staging"]["stages"] = serde_json::json!([one["staging"]["stages"][1].clone()]);
    one["staging"]["stages"][0]["ignition"] = serde_json::json!({"at_s": 0.0});
    let v1 = VehicleParams::from_json_str(&one.to_string()).expect("one stage");
    assert_eq!(v1.events.len(), 2);
    assert!(close(v1.thrust_vac_n(1.0), 50e3, 0.0));
}

/// A staged file names the offending key.
#[test]
fn staged_form_errors_name_the_path() {
    let good: serde_json::Value = serde_json::from_str(&four_stage_json()).unwrap();
    let fails = |f: &dyn Fn(&mut serde_json::Value)| {
        let mut v = good.clone();
        f(&mut v);
        let e = VehicleParams::from_json_str(&v.to_string()).expect_err("must fail");
        (e.path, e.reason)
    };
    let (p, r) = fails(&|v| v["mass_table"] = serde_json::json!([]));
    assert_eq!(p, "mass_table");
    assert!(r.contains("either `staging`"), "{r}");
    let (p, _) =
        fails(&|v| v["staging"]["stages"][0]["ignition"] = serde_json::json!({"after_previous_burnout_s": 1.0}));
    assert_eq!(p, "staging.stages[0].ignition");
    let (p, r) = fails(&|v| v["staging"]["stages"][3]["ignition"] = serde_json::json!({"at_s": 100.0}));
    assert_eq!(p, "staging.stages[3].ignition");
    assert!(r.contains("before stages[2]'s separation"), "{r}");
    let (p, _) = fails(&|v| v["staging"]["stages"][3]["separation_after_burnout_s"] = serde_json::json!(1.0));
    assert_eq!(p, "staging.stages[3].separation_after_burnout_s");
    let (p, r) = fails(&|v| v["staging"]["stages"][2]["burn"] = serde_json::json!({"for_s": 500.0}));
    assert_eq!(p, "staging.stages[2].burn.for_s");
    assert!(r.contains("consumes"), "{r}");
    let (p, r) =
        fails(&|v| v["staging"]["stages"][0]["engine"]["thrust_steps"][1]["duration_s"] = serde_json::json!(5.0));
    assert_eq!(p, "staging.stages[0].engine.thrust_steps");
    assert!(r.contains("burn to depletion"), "{r}");
    let (p, _) = fails(&|v| v["staging"]["stages"][1]["engine"]["thrust_steps"] = serde_json::json!([]));
    assert_eq!(p, "staging.stages[1].engine");
    let (p, _) = fails(&|v| v["staging"]["stages"][1]["engine"]["isp_vac_s"] = serde_json::json!(0.0));
    assert_eq!(p, "staging.stages[1].engine.isp_vac_s");
    let (p, _) = fails(&|v| v["staging"]["stages"][1]["propellant_kg"] = serde_json::json!(-1.0));
    assert_eq!(p, "staging.stages[1].propellant_kg");
    let (p, r) = fails(&|v| {
        v["staging"]["stages"][0]["mass_properties"][2]["propellant_consumed_kg"] = serde_json::json!(3000.0)
    });
    assert_eq!(p, "staging.stages[0].mass_properties");
    assert!(r.contains("the burn consumes"), "{r}");
    let (p, _) =
        fails(&|v| v["staging"]["stages"][0]["mass_properties"][0]["propellant_consumed_kg"] = serde_json::json!(10.0));
    assert_eq!(p, "staging.stages[0].mass_properties[0].propellant_consumed_kg");
    for (row, consumed) in [(1, 0.0), (2, 999.0)] {
        let (p, r) = fails(&|v| {
            v["staging"]["stages"][0]["mass_properties"][row]["propellant_consumed_kg"] = serde_json::json!(consumed)
        });
        assert_eq!(p, format!("staging.stages[0].mass_properties[{row}].propellant_consumed_kg"));
        assert_eq!(r, "must increase strictly");
    }
    let (p, _) = fails(&|v| {
        v["staging"]["stages"][0]["mass_properties"][1]["transverse_inertia_kg_m2"] = serde_json::json!(0.0)
    });
    assert_eq!(p, "staging.stages[0].mass_properties[1].transverse_inertia_kg_m2");
    let (p, _) = fails(&|v| v["staging"]["stages"] = serde_json::json!([]));
    assert_eq!(p, "staging.stages");
    let (p, r) = fails(&|v| v["staging"]["stages"][1]["engine"]["thrust"] = serde_json::json!(1.0));
    assert_eq!(p, "json");
    assert!(r.contains("unknown field `thrust`") && r.contains("line"), "{r}");
    let (p, _) = fails(&|v| v["inertia_rate_moment_factor"] = serde_json::json!(2.0));
    assert_eq!(p, "inertia_rate_moment_factor");
}

// --- a segment's linear pieces, by hand (independent of the tables) -------------------

fn hand_segment() -> VehicleSegment {
    VehicleSegment {
        t_start_s: 10.0,
        t_end_s: 20.0,
        mass_start: MassProperties {
            mass_kg: 900.0,
            x_cg_from_nose_m: 4.0,
            roll_inertia_kg_m2: 50.0,
            transverse_inertia_kg_m2: 3000.0,
        },
        mass_rate: MassProperties {
            mass_kg: -3.0,
            x_cg_from_nose_m: 0.01,
            roll_inertia_kg_m2: -0.2,
            transverse_inertia_kg_m2: -7.0,
        },
        thrust_vac_start_n: 20_000.0,
        thrust_vac_rate_n_per_s: -500.0,
        burning_stage: Some(1),
        nozzle_exit_area_m2: 0.05,
        nozzle_exit_from_nose_m: 8.0,
    }
}

#[test]
fn segment_thrust_follows_its_slope_from_its_start_and_never_goes_negative() {
    let s = hand_segment();
    // 20 kN - 500 N/s (t - 10 s): 17.5 kN at 15 s, zero from 50 s on (clamped, not negative).
    assert_eq!(s.thrust_vac_n(10.0), 20_000.0);
    assert_eq!(s.thrust_vac_n(15.0), 17_500.0);
    assert_eq!(s.thrust_vac_n(50.0), 0.0);
    assert_eq!(s.thrust_vac_n(60.0), 0.0);
}

#[test]
fn inertia_rate_moment_by_hand() {
    // -k (dA/dt w_x, dB/dt w_y, dB/dt w_z) with k = 1/2, dA/dt = -0.2, dB/dt = -7 kg m^2/s.
    let s = hand_segment();
    let w = nalgebra::Vector3::new(0.3, -0.02, 0.05);
    let m = s.inertia_rate_moment_n_m(0.5, &w);
    let want = [0.5 * 0.2 * 0.3, 0.5 * 7.0 * -0.02, 0.5 * 7.0 * 0.05];
    for i in 0..3 {
        assert!((m[i] - want[i]).abs() < 1e-15, "component {i}: {} vs {}", m[i], want[i]);
    }
    assert_eq!(s.frozen(12.0).inertia_rate_moment_n_m(0.5, &w), nalgebra::Vector3::zeros());
}

#[test]
fn json_keeps_a_nonzero_inertia_rate_moment_factor_and_leaves_out_a_zero_one() {
    let v = VehicleParams { inertia_rate_moment_factor: 0.5, ..reference() };
    let text = v.to_json_pretty();
    assert!(text.contains("\"inertia_rate_moment_factor\": 0.5"), "{text}");
    assert_eq!(VehicleParams::from_json_str(&text).unwrap(), v);
    assert!(!reference().to_json_pretty().contains("inertia_rate_moment_factor"));
}

#[test]
fn propellant_exactly_at_the_tolerance_is_accepted() {
    // The refusal is for *more than* 0.5 % over: a stage whose burn equals its propellant
    // times 1.005 to the last bit validates.
    let mut v = reference();
    let burned = v.stages[1].burned_propellant_kg();
    let mut p = burned / (1.0 + PROPELLANT_TOLERANCE);
    let mut found = false;
    for _ in 0..16 {
        if p * (1.0 + PROPELLANT_TOLERANCE) == burned {
            found = true;
            break;
        }
        p = if p * (1.0 + PROPELLANT_TOLERANCE) < burned { p.next_up() } else { p.next_down() };
    }
    assert!(found, "a propellant whose 1.005 multiple is exactly {burned} kg");
    v.stages[1].propellant_kg = p;
    assert_eq!(v.validate(), Ok(()));
    v.stages[1].propellant_kg = p.next_down();
    assert_eq!(err(&v).0, "stages[1].propellant_kg");
}

#[test]
fn json_file_of_exactly_the_size_limit_is_read_and_one_byte_more_refused() {
    // Leading whitespace pads the reference vehicle's JSON to MAX_VEHICLE_FILE_BYTES: it is
    // read whole (a read cut short would cut the closing brace); one more byte is refused
    // before parsing, by its size.
    let json = reference().to_json_pretty();
    let dir = std::env::temp_dir().join(format!("vehicle_size_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let limit = MAX_VEHICLE_FILE_BYTES as usize;
    let mut text = " ".repeat(limit - json.len());
    text.push_str(&json);
    assert_eq!(text.len(), limit);
    let at_limit = dir.join("at_limit.json");
    std::fs::write(&at_limit, &text).unwrap();
    assert_eq!(VehicleParams::from_json_file(&at_limit), Ok(reference()));
    text.insert(0, ' ');
    let over = dir.join("over.json");
    std::fs::write(&over, &text).unwrap();
    let e = VehicleParams::from_json_file(&over).unwrap_err();
    assert_eq!(e.reason, "larger than 16777216 bytes, not a vehicle file");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_thrust_ramp_from_zero_is_a_burning_segment_with_its_slope() {
    // Stage 2 ignites with a 2 s ramp from 0 to its full thrust: the segment at ignition has
    // zero thrust but is burning (its slope is positive), and the thrust rises along the ramp.
    let mut v = reference();
    let full = v.stages[1].thrust_table[0].thrust_vac_n;
    let t_bo2 = v.stages[1].thrust_table[1].t_s;
    v.stages[1].thrust_table = vec![
        ThrustPoint { t_s: T_IGN2, thrust_vac_n: 0.0 },
        ThrustPoint { t_s: T_IGN2 + 2.0, thrust_vac_n: full },
        ThrustPoint { t_s: t_bo2, thrust_vac_n: full },
        ThrustPoint { t_s: t_bo2, thrust_vac_n: 0.0 },
    ];
    assert_eq!(v.validate(), Ok(()));
    let s = v.segment(T_IGN2);
    assert_eq!(s.burning_stage(), Some(1));
    assert_eq!(s.thrust_vac_start_n, 0.0);
    assert!(close(s.thrust_vac_rate_n_per_s, full / 2.0, 1e-9), "{}", s.thrust_vac_rate_n_per_s);
    assert!(close(s.thrust_vac_n(T_IGN2 + 0.5), full / 4.0, 1e-6));
    assert_eq!(s.nozzle_exit_area_m2(), v.stages[1].nozzle_exit_area_m2);
}

/// four_stage_json's booster with 1000 kg of propellant and a flow of exactly 1 kg/s
/// (1 kN at c = 100 s x 10 m/s^2), its kick stage ignited late enough for a 1000 s burn.
fn one_kg_per_s_booster(v: &mut serde_json::Value) {
    let s1 = &mut v["staging"]["stages"][0];
    s1["propellant_kg"] = serde_json::json!(1000.0);
    s1["engine"] = serde_json::json!({"thrust_vac_n": 1000.0, "isp_vac_s": 100.0, "isp_g0_m_s2": 10.0,
                                      "nozzle_exit_area_m2": 0.2, "nozzle_exit_from_nose_m": 12.0});
    v["staging"]["stages"][3]["ignition"] = serde_json::json!({"at_s": 3000.0});
}

/// A fixed burn may consume its stage's propellant to within 1e-12 of it, and no more: with
/// c = 100 s x 10 m/s^2 and 1 kN the flow is exactly 1 kg/s, so a burn of B s from 0 s
/// consumes exactly B kg; B = 1000 (1 + 1e-12) kg is accepted, the next float refused, and
/// so is 0.5 kg over (an absolute tolerance would take it).
#[test]
fn a_fixed_burn_may_consume_its_propellant_to_within_1e_12_and_no_more() {
    let good: serde_json::Value = serde_json::from_str(&four_stage_json()).unwrap();
    let limit = 1000.0 * (1.0 + 1e-12);
    let with_burn = |for_s: f64| {
        let mut v = good.clone();
        one_kg_per_s_booster(&mut v);
        let s1 = &mut v["staging"]["stages"][0];
        s1["burn"] = serde_json::json!({ "for_s": for_s });
        assert_eq!(v["staging"]["stages"][0]["burn"]["for_s"].as_f64(), Some(for_s));
        VehicleParams::from_json_str(&v.to_string())
    };
    let v = with_burn(limit).expect("a burn consuming exactly the limit");
    assert!(close(v.stages[0].burned_propellant_kg(), 1000.0, 1e-9), "{}", v.stages[0].burned_propellant_kg());
    for over in [limit.next_up(), 1000.5] {
        let e = with_burn(over).expect_err("more than the propellant");
        assert_eq!(e.path, "staging.stages[0].burn.for_s", "{over}: {e}");
        assert!(e.reason.contains("consumes"), "{e}");
    }
}

/// The mass-property rows must reach the consumption to within 1e-12 of it: a stage burning
/// its 1000 kg to depletion takes a last row at exactly 1000 (1 - 1e-12) kg, not one float
/// below.
#[test]
fn the_mass_property_rows_must_reach_the_consumption_to_within_1e_12() {
    let good: serde_json::Value = serde_json::from_str(&four_stage_json()).unwrap();
    let bound = 1000.0 * (1.0 - 1e-12);
    let with_last_row = |last: f64| {
        let mut v = good.clone();
        one_kg_per_s_booster(&mut v);
        let s1 = &mut v["staging"]["stages"][0];
        s1["mass_properties"][1]["propellant_consumed_kg"] = serde_json::json!(500.0);
        s1["mass_properties"][2]["propellant_consumed_kg"] = serde_json::json!(last);
        assert_eq!(v["staging"]["stages"][0]["mass_properties"][2]["propellant_consumed_kg"].as_f64(), Some(last));
        VehicleParams::from_json_str(&v.to_string())
    };
    with_last_row(bound).expect("rows reaching the bound");
    let e = with_last_row(bound.next_down()).expect_err("rows short of the consumption");
    assert_eq!(e.path, "staging.stages[0].mass_properties");
    assert!(e.reason.contains("the burn consumes 1000.0 kg"), "{e}");
}

/// A later stage of three thrust steps (5 s at 50 kN, 5 s at 40 kN, then 30 kN) with a
/// mass-property row inside its third: the expansion puts mass-table rows at the step
/// ends, at the stack's mass less 5 s x mdot_1 and less 5 s x (mdot_1 + mdot_2), and where
/// the consumption reaches the row, t_ign + 10 s + (400 kg - 5 s x (mdot_1 + mdot_2)) /
/// mdot_3, with mdot = T / (Isp g0), at the stack's mass less 400 kg.
#[test]
fn a_later_stages_steps_and_a_mass_property_row_land_at_their_consumption_times() {
    let mut v: serde_json::Value = serde_json::from_str(&four_stage_json()).unwrap();
    let s2 = &mut v["staging"]["stages"][1];
    s2["engine"].as_object_mut().unwrap().remove("thrust_vac_n");
    s2["engine"]["thrust_steps"] = serde_json::json!([
        {"duration_s": 5.0, "thrust_vac_n": 50000.0},
        {"duration_s": 5.0, "thrust_vac_n": 40000.0},
        {"thrust_vac_n": 30000.0}
    ]);
    s2["mass_properties"] = serde_json::json!([
        {"propellant_consumed_kg": 0.0, "x_cg_from_nose_m": 5.0, "roll_inertia_kg_m2": 100.0, "transverse_inertia_kg_m2": 5000.0},
        {"propellant_consumed_kg": 400.0, "x_cg_from_nose_m": 4.6, "roll_inertia_kg_m2": 80.0, "transverse_inertia_kg_m2": 4000.0},
        {"propellant_consumed_kg": 900.0, "x_cg_from_nose_m": 4.0, "roll_inertia_kg_m2": 60.0, "transverse_inertia_kg_m2": 3000.0}
    ]);
    let v = VehicleParams::from_json_str(&v.to_string()).expect("a valid staged vehicle");
    let t_ign2 = v.events.iter().find(|e| e.kind == EventKind::Ignition { stage: 2 }).unwrap().t_s;
    assert!(t_ign2 > 10.0);
    let c = 290.0 * G0;
    let (m1, m2, m3) = (50000.0 / c, 40000.0 / c, 30000.0 / c);
    // The stack while stage 2 is the bottom one: stages 2-4 full and the payload.
    let full = 30.0 + (120.0 + 900.0) + (60.0 + 240.0) + (10.0 + 20.0);
    let row_at = |t: f64| v.mass_table.iter().find(|r| (r.t_s - t).abs() < 1e-9);
    for (t, consumed) in [(t_ign2 + 5.0, 5.0 * m1), (t_ign2 + 10.0, 5.0 * (m1 + m2))] {
        let row = row_at(t).expect("a row at a step's end");
        assert!(close(row.mass_kg, full - consumed, 1e-9), "{t}: {} vs {}", row.mass_kg, full - consumed);
    }
    let row = row_at(t_ign2 + 10.0 + (400.0 - 5.0 * (m1 + m2)) / m3).expect("a row at the consumption of 400 kg");
    assert!(close(row.mass_kg, full - 400.0, 1e-9), "{}", row.mass_kg);
    assert_eq!(row.x_cg_from_nose_m, 4.6);
}

/// A later stage that runs dry inside a step with a duration: its burn to depletion ends at
/// t_ign + m_p Isp g0 / T (100 kg at 50 kN and 290 s: 5.69 s, inside the 10 s step), not at
/// the step's end; and only the last step may leave its duration out.
#[test]
fn a_stage_runs_dry_inside_a_timed_step_and_only_the_last_step_is_open() {
    let good: serde_json::Value = serde_json::from_str(&four_stage_json()).unwrap();
    let mut v = good.clone();
    let s2 = &mut v["staging"]["stages"][1];
    s2["propellant_kg"] = serde_json::json!(100.0);
    s2["mass_properties"][1]["propellant_consumed_kg"] = serde_json::json!(100.0);
    s2["engine"].as_object_mut().unwrap().remove("thrust_vac_n");
    s2["engine"]["thrust_steps"] =
        serde_json::json!([{"duration_s": 10.0, "thrust_vac_n": 50000.0}, {"thrust_vac_n": 30000.0}]);
    let v = VehicleParams::from_json_str(&v.to_string()).expect("a valid staged vehicle");
    let at = |kind: EventKind| v.events.iter().find(|e| e.kind == kind).unwrap().t_s;
    let burn = at(EventKind::Burnout { stage: 2 }) - at(EventKind::Ignition { stage: 2 });
    let want = 100.0 * 290.0 * G0 / 50000.0;
    assert!(close(burn, want, 1e-9), "{burn} vs {want}");
    assert!(close(v.stages[1].burned_propellant_kg(), 100.0, 1e-9));
    let mut open_first = good.clone();
    open_first["staging"]["stages"][0]["engine"]["thrust_steps"] =
        serde_json::json!([{"thrust_vac_n": 200000.0}, {"thrust_vac_n": 120000.0}]);
    let e = VehicleParams::from_json_str(&open_first.to_string()).unwrap_err();
    assert_eq!(e.path, "staging.stages[0].engine.thrust_steps[0].duration_s");
    assert_eq!(e.reason, "only the last step may run until the burn ends");
}

/// A thrust step of zero duration burns nothing: the staged vehicle expands to the same
/// tables and events as without it.
#[test]
fn a_zero_duration_thrust_step_changes_nothing() {
    let good: serde_json::Value = serde_json::from_str(&four_stage_json()).unwrap();
    let mut with_empty = good.clone();
    with_empty["staging"]["stages"][0]["engine"]["thrust_steps"] = serde_json::json!([
        {"duration_s": 0.0, "thrust_vac_n": 99000.0},
        {"duration_s": 10.0, "thrust_vac_n": 200000.0},
        {"thrust_vac_n": 120000.0}
    ]);
    let plain = VehicleParams::from_json_str(&good.to_string()).unwrap();
    let v = VehicleParams::from_json_str(&with_empty.to_string()).expect("a zero-duration step is valid");
    assert_eq!(v.mass_table, plain.mass_table);
    assert_eq!(v.stages[0].thrust_table, plain.stages[0].thrust_table);
    assert_eq!(v.events, plain.events);
}
