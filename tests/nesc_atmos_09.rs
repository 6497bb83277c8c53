//! NASA's NESC check-case Atmos_09 (issue 17): the eastward cannonball. The sphere of
//! Atmos_01 with a constant drag coefficient CD = 0.1 along the air-relative velocity (no
//! lift, side force or moments; S = 0.1963495 ft^2, m = 1 slug, I = 3.6 slug ft^2), fired
//! from the ellipsoid (lat 0, lon 0, 0 ft) with the Earth-relative NED velocity
//! (0, 1000, -1000) ft/s, yaw 90 deg, flown 30 s by the plant from a general initial state
//! with the vehicle's table aerodynamics (`vehicle::table_aero`, a constant CD in wind
//! axes), compared with the six NESC simulations' time histories read from
//! `../shared/reference/nesc/Atmos_09_EastwardCannonball/` (the test is skipped with a
//! message naming that folder when it is absent).
//!
//! "Inside the NESC band" is the rule of the NESC folder's README: at every reference time
//! (a 0.1 s grid) |ours - mid| <= max(width, floor), mid and width the centre and width of
//! the sims' values there, the floors 0.05 m (altitude), 0.005 m/s (NED velocity), 1e-6 deg
//! (latitude, longitude). The README gives no floor for Mach and dynamic pressure; the test
//! uses the ones the velocity floor implies at the start (0.005 m/s over the sea-level speed
//! of sound 340.294 m/s: 1.5e-5; rho V 0.005 m/s = 1.225 * 431 * 0.005: 2.6 Pa), and for
//! the aerodynamic body force 2.6 Pa S CD = 4.7e-3 N.
//!
//! The Earth is the case's: WGS-84, GM = 3.986004418e14 m^3/s^2, J2 = 1.08262982e-3,
//! Omega = 7.292115e-5 rad/s; the atmosphere US 1976 at the height above the ellipsoid.
#![allow(unsafe_code)] // a counting global allocator: the stepping must allocate nothing

mod common;
#[path = "common/counting_alloc.rs"]
mod counting_alloc;
use counting_alloc::allocations_in;

use std::path::Path;

use common::nesc::{fly_inside_the_band, references, sphere, Quantity, FT_M, LBF_N, POSITION_AND_VELOCITY};
use microlauncher::plant::{GeneralInitialState, Plant, PlantConfig};
use microlauncher::vehicle::table_aero::{
    AeroInput, Coefficient, ForceCoefficients, MomentCoefficients, MomentReference, SideForceAxes, Table1, Table2,
    TableAeroModel,
};
use microlauncher::vehicle::{AeroModelChoice, VehicleParams};

const LBF_FT2_PA: f64 = LBF_N / (FT_M * FT_M);
/// The dynamic-pressure floor (2.6 Pa) times S CD: the body-force floor [N].
const AERO_FORCE_FLOOR_N: f64 = 2.6 * 0.196_349_5 * FT_M * FT_M * 0.1;

/// The case's cannonball as a vehicle of the library: one stage whose thrust table is
/// zero, one mass-table row, no events, the table model with CD = 0.1 in wind axes
/// (`cannonball_aero.dml`: SWING = 0.1963495 ft^2, CL = CY = 0, CD = 0.1, no moments).
fn cannonball() -> VehicleParams {
    let mut v = sphere("NESC Atmos_09 cannonball");
    let s_m2 = 0.196_349_5 * FT_M * FT_M;
    // No chord in the file: the diameter of the reference area (6 in), as the converter does.
    let d_m = (4.0 * s_m2 / std::f64::consts::PI).sqrt();
    v.aero_model = AeroModelChoice::Tables(Box::new(TableAeroModel {
        reference_area_m2: s_m2,
        reference_length_m: d_m,
        reference_span_m: d_m,
        moment_reference: vec![MomentReference { from_stage: 1, x_from_nose_m: 0.0 }],
        // The file's CY is aeroBodyForceCoefficient_Y, a body-axis side force (zero here).
        forces: ForceCoefficients::Wind {
            cd: Coefficient::Constant(0.1),
            cy: Coefficient::Constant(0.0),
            cl: Coefficient::Constant(0.0),
            cy_axes: SideForceAxes::Body,
        },
        moments: MomentCoefficients {
            cl: Coefficient::Constant(0.0),
            cm: Coefficient::Constant(0.0),
            cn: Coefficient::Constant(0.0),
        },
    }));
    v
}

/// `scripts/dml_to_vehicle.py` converts `cannonball_aero.dml` into exactly the model flown
/// here, and the vehicle file it writes (the reference vehicle as the base) passes
/// validation. Skipped with a message when python3 or the NESC models are absent.
#[test]
fn the_converted_cannonball_is_the_model_flown() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let dml = root.join("../shared/reference/nesc/models/cannonball_aero.dml");
    if !dml.is_file() {
        eprintln!("SKIPPED: {} is absent", dml.display());
        return;
    }
    let out = match std::process::Command::new("python3")
        .arg(root.join("scripts/dml_to_vehicle.py"))
        .arg(&dml)
        .arg("--base")
        .arg(root.join("resources/reference_vehicle.json"))
        .output()
    {
        Ok(o) => o,
        Err(e) => {
            eprintln!("SKIPPED: python3 not runnable: {e}");
            return;
        }
    };
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let vehicle = VehicleParams::from_json_str(&String::from_utf8(out.stdout).unwrap()).expect("a valid vehicle");
    assert_eq!(vehicle.aero_model, cannonball().aero_model);
}

#[test]
fn atmos_09_eastward_cannonball_lies_inside_the_nesc_band() {
    let Some(sims) = references("Atmos_09_EastwardCannonball") else { return };

    let start = GeneralInitialState {
        geodetic_latitude_rad: 0.0,
        longitude_rad: 0.0,
        altitude_m: 0.0,
        velocity_ned_m_s: [0.0, 1000.0 * FT_M, -1000.0 * FT_M],
        attitude_ypr_rad: [90f64.to_radians(), 0.0, 0.0],
        body_rate_wrt_earth_rad_s: [0.0; 3],
    };
    let mut config = PlantConfig::reference().with_general_start(start);
    config.vehicle = cannonball();
    config.earth.j2 = 1.082_629_82e-3;
    config.max_step_s = 0.01;
    config.failure.tumbling_incidence_rad = std::f64::consts::PI; // a sphere: the incidence means nothing
    let mut plant = Plant::new(config).expect("the cannonball is a valid vehicle");

    let quantities: Vec<Quantity> = POSITION_AND_VELOCITY
        .into_iter()
        .chain([
            Quantity { column: "mach", ours: |p| p.outputs().mach, unit: 1.0, floor: 1.5e-5 },
            Quantity {
                column: "dynamicPressure_lbf_ft2",
                ours: |p| p.outputs().dynamic_pressure_pa,
                unit: LBF_FT2_PA,
                floor: 2.6,
            },
            // The drag in body axes (x nose, y right, z down): checks the axes of the table
            // model, which the NED quantities above cannot see (the drag along the velocity
            // gives them in any axes).
            Quantity {
                column: "aero_bodyForce_lbf_X",
                ours: |p| p.evaluate_now().loads.aero_force_body_n.x,
                unit: LBF_N,
                floor: AERO_FORCE_FLOOR_N,
            },
            Quantity {
                column: "aero_bodyForce_lbf_Y",
                ours: |p| p.evaluate_now().loads.aero_force_body_n.y,
                unit: LBF_N,
                floor: AERO_FORCE_FLOOR_N,
            },
            Quantity {
                column: "aero_bodyForce_lbf_Z",
                ours: |p| p.evaluate_now().loads.aero_force_body_n.z,
                unit: LBF_N,
                floor: AERO_FORCE_FLOOR_N,
            },
        ])
        .collect();
    fly_inside_the_band(&mut plant, &sims, &quantities);
    let out = plant.outputs();
    println!(
        "at 30 s: altitude {:.4} m, NED velocity ({:.6}, {:.6}, {:.6}) m/s, latitude {:.6e} deg, longitude {:.6e} deg, Mach {:.6}, q {:.3} Pa",
        out.altitude_m,
        out.velocity_ned_m_s.x,
        out.velocity_ned_m_s.y,
        out.velocity_ned_m_s.z,
        out.geodetic_latitude_rad.to_degrees(),
        out.state.longitude_rad.to_degrees(),
        out.mach,
        out.dynamic_pressure_pa,
    );
}

#[test]
fn stepping_with_table_aerodynamics_allocates_nothing() {
    // The cannonball with every kind of coefficient: a 1-D CD in alphaT, a 2-D CL in Mach
    // and alpha, a body-axis side force in beta, 2-D moments.
    let mut v = cannonball();
    let t2 = |scale: f64| {
        Coefficient::Table2(Table2 {
            inputs: [AeroInput::Mach, AeroInput::AlphaDeg],
            breakpoints: [vec![0.3, 0.8, 1.2, 2.0], vec![-20.0, 0.0, 20.0]],
            values: vec![vec![-scale, 0.0, scale]; 4],
        })
    };
    if let AeroModelChoice::Tables(t) = &mut v.aero_model {
        t.forces = ForceCoefficients::Wind {
            cd: Coefficient::Table1(Table1 {
                input: AeroInput::AlphaTotalDeg,
                breakpoints: vec![0.0, 10.0, 60.0],
                values: vec![0.1, 0.2, 0.6],
            }),
            cy: Coefficient::Table1(Table1 {
                input: AeroInput::BetaDeg,
                breakpoints: vec![-10.0, 10.0],
                values: vec![0.05, -0.05],
            }),
            cl: t2(0.3),
            cy_axes: SideForceAxes::Body,
        };
        t.moments =
            MomentCoefficients { cl: Coefficient::Constant(0.0), cm: t2(-0.01), cn: Coefficient::Constant(0.0) };
    }
    let start = GeneralInitialState {
        geodetic_latitude_rad: 0.0,
        longitude_rad: 0.0,
        altitude_m: 0.0,
        velocity_ned_m_s: [0.0, 1000.0 * FT_M, -1000.0 * FT_M],
        attitude_ypr_rad: [90f64.to_radians(), 0.0, 0.0],
        body_rate_wrt_earth_rad_s: [0.0; 3],
    };
    let mut config = PlantConfig::reference().with_general_start(start);
    config.vehicle = v;
    config.max_step_s = 0.01;
    config.failure.tumbling_incidence_rad = std::f64::consts::PI;
    let mut plant = Plant::new(config).expect("a valid vehicle");
    plant.step(0.1).unwrap();
    // The stepping with table aerodynamics must make no allocation, like relation (10)'s
    // (crates/models/tests/alloc_free_stepping.rs).
    let (allocations, result) = allocations_in(|| {
        let mut result = Ok(());
        for _ in 0..100 {
            result = result.and(plant.step(0.1).map(|_| ()));
        }
        result
    });
    result.unwrap();
    let out = plant.outputs();
    println!(
        "after 10.1 s with tables: Mach {:.4}, NED velocity {:?}, {allocations} allocations",
        out.mach, out.velocity_ned_m_s
    );
    assert_eq!(allocations, 0, "allocations in 100 steps with table aerodynamics");
}
