//! The paper's formulation against the independent inertial Cartesian/quaternion oracle
//! (plant verification items 2-4; issue 17, "What it must show", third bullet).
//!
//! Both integrate the same vehicle loads; the paper's formulation uses the derived
//! quasi-velocity translational equations, (13)-(25), and the oracle ECI vectors, a
//! quaternion, its own gravitation, geodetic height, local frames and angle read-outs (see
//! `verification::cartesian` for what it still shares). Every test compares position,
//! speed, attitude, both angle sets and directly gamma, chi, alpha, beta*, mu, each against
//! a bound at most 3x what the test measures (`Bounds`; the figures are printed).
//!
//! Mutations of `src/dynamics/rhs.rs` tried by hand (2026-12-19), and the tests that fail:
//!
//! | mutation | failing tests (first figure) |
//! | --- | --- |
//! | the northward J2 term deleted (`g_g = (0, g_radial, 0)`) | `a_revolution_on_an_80_deg_orbit_past_60_deg_of_latitude` (position 91 km against 2e-4 m), `open_loop_with_aerodynamics_from_flight` (speed 3.0e-8 against 4e-9) |
//! | Coriolis, north component, sign flipped | the orbit (2 966 km), the aerodynamic open loop, `closed_loop_powered_ascent` (speed 1.6e-4 against 8e-5) |
//! | Coriolis, up component, sign flipped | the orbit (2 856 km), `open_loop_60_s_with_prescribed_deflections` (24 m against 1.5 m), the aerodynamic open loop, the ascent (2.4 km against 120 m) |
//! | Coriolis, east component, its up-velocity term's sign flipped | the orbit (7.1 km), the 60 s open loop (223 m), the aerodynamic open loop, the ascent (13.7 km), `step_halving_converges_at_fourth_order` |
//! | Coriolis, east component, its north-velocity term's sign flipped | the orbit (ground impact at 2876 s), the aerodynamic open loop, the ascent (281 m against 120 m) |
//!
//! Before issue 17 the first mutation passed every test of this file (45 m -> 43 m of
//! position against 604 m allowed): the runs ended below 4.5 deg of latitude.
//!
//! Mutations of the plant's Cartesian formulation (`src/dynamics/cartesian.rs`, the start
//! from rest): its J2 gravitation replaced by a point mass fails `tests/nesc_atmos_01.rs`
//! (altitude 7.1 m off the band's centre at 30 s, 142x the allowed); the quaternion product
//! in the wrong order (`(0, w) (x) q`) fails
//! `a_vertical_rise_due_north_from_rest_tilts_with_the_earths_rotation_as_in_the_oracle`
//! (its paper-start case: tilt 1.32e-3 against the oracle's 7.05e-4 rad at 10 s; from rest
//! the body's Earth rate is along its z axis and the ECI z axis at once, where both orders agree).

mod common;

use common::{test_autopilot, without_aerodynamics, without_thrust, Measured};
use microlauncher::dynamics::{GravityModel, PaperState};
use microlauncher::frames::{
    body_from_start, geographic_angles_from_matrix, rotation_angle_between, start_angles_from_matrix,
};
use microlauncher::frames::{rot_x, rot_y, rot_z};
use microlauncher::plant::{inertial_state, paper_state_from_inertial, Plant, PlantConfig};
use microlauncher::vehicle::actuators::Commands;
use microlauncher::vehicle::VehicleParams;
use microlauncher::verification::cartesian::{Oracle, OracleState};
use nalgebra::{Matrix3, Vector3};

/// Worst disagreements over a run (the angles in degrees, wrapped differences).
#[derive(Debug, Default)]
struct Disagreement {
    path_km: f64,
    position_m: f64,
    speed_rel: f64,
    attitude_deg: f64,
    start_angles_deg: f64,
    geographic_angles_deg: f64,
    geographic_samples: usize,
    /// Climb angle gamma (every sample).
    gamma_deg: f64,
    /// Track angle chi and bank mu: where the velocity is at least 1 deg off the vertical
    /// (both are undefined on it).
    chi_deg: f64,
    mu_deg: f64,
    heading_samples: usize,
    /// Incidence alpha and sideslip beta* (every sample).
    alpha_deg: f64,
    beta_deg: f64,
    /// The largest |geocentric latitude| flown [deg].
    max_latitude_deg: f64,
}

/// The largest disagreement each quantity may show in one test: set at most 3x what the
/// test measures (the measured figures are in each test's doc comment and printed).
#[derive(Debug, Clone, Copy)]
struct Bounds {
    position_m: f64,
    speed_rel: f64,
    attitude_deg: f64,
    start_angles_deg: f64,
    geographic_angles_deg: f64,
    gamma_deg: f64,
    chi_deg: f64,
    mu_deg: f64,
    alpha_deg: f64,
    beta_deg: f64,
}

/// [`a_vertical_rise_due_north_from_rest_tilts_with_the_earths_rotation_as_in_the_oracle`]:
/// the tilt differences at 10, 20, ..., 70 s, 2.5-3x the measured 6.3e-13, 6.8e-13, 6.1e-13,
/// 3.4e-13, 1.2e-13, 1.4e-14, 2.9e-14 rad from rest (the tilt itself: 7.03e-4, 1.62e-3,
/// 2.32e-3, 2.89e-3, 3.39e-3, 3.82e-3, 4.17e-3 rad) and 6.3e-13, 1.1e-12, 1.1e-12, 7.6e-13,
/// 5.6e-13, 4.5e-13, 3.2e-13 rad from the paper's start.
const TILT_BOUNDS_FROM_REST_RAD: [f64; 7] = [1.8e-12, 2e-12, 1.8e-12, 1e-12, 3.5e-13, 4e-14, 8e-14];
const TILT_BOUNDS_PAPER_START_RAD: [f64; 7] = [1.8e-12, 3e-12, 3e-12, 2e-12, 1.6e-12, 1.3e-12, 9e-13];
/// [`a_vertical_shot_flies_through_rest_as_in_the_oracle`]: measured 1.37e-7 m, 1.83e-8 m/s.
const SHOT_BOUND_POSITION_M: f64 = 4e-7;
const SHOT_BOUND_VELOCITY_M_S: f64 = 5e-8;

/// [`open_loop_60_s_with_prescribed_deflections`]: measured 0.56 m, 5.4e-6, 2.1e-8 deg,
/// 1.9e-8 deg, 1.1e-5 deg; gamma 0.014, chi 0.55, mu 0.55, alpha 0.0034, beta* 0.033 deg.
const OPEN_LOOP_BOUNDS: Bounds = Bounds {
    position_m: 1.5,
    speed_rel: 1.5e-5,
    attitude_deg: 6e-8,
    start_angles_deg: 6e-8,
    geographic_angles_deg: 3e-5,
    gamma_deg: 0.04,
    chi_deg: 1.5,
    mu_deg: 1.5,
    alpha_deg: 0.01,
    beta_deg: 0.09,
};
/// [`open_loop_with_aerodynamics_from_flight`]: measured 4.5e-5 m, 1.4e-9, 3.3e-4 deg,
/// 2.8e-4 deg, 4.0e-4 deg; gamma 6.8e-6, chi 1.5e-5, mu 8.6e-5, alpha 2.2e-4, beta* 3.4e-4 deg.
const AERO_BOUNDS: Bounds = Bounds {
    position_m: 1.2e-4,
    speed_rel: 4e-9,
    attitude_deg: 9e-4,
    start_angles_deg: 8e-4,
    geographic_angles_deg: 1.1e-3,
    gamma_deg: 2e-5,
    chi_deg: 4e-5,
    mu_deg: 2.5e-4,
    alpha_deg: 6e-4,
    beta_deg: 9e-4,
};
/// [`closed_loop_powered_ascent`]: measured 45 m (over 604 km), 3.0e-5, 4.4e-3 deg, 4.4e-3 deg,
/// 5.3e-3 deg; gamma 0.018, chi 1.19, mu 1.19 (both while the velocity is a few degrees off
/// the vertical: see the regularisation in `dynamics::rhs`), alpha 0.014, beta* 0.025 deg.
const ASCENT_BOUNDS: Bounds = Bounds {
    position_m: 120.0,
    speed_rel: 8e-5,
    attitude_deg: 0.012,
    start_angles_deg: 0.012,
    geographic_angles_deg: 0.015,
    gamma_deg: 0.05,
    chi_deg: 3.0,
    mu_deg: 3.0,
    alpha_deg: 0.04,
    beta_deg: 0.07,
};
/// [`a_revolution_on_an_80_deg_orbit_past_60_deg_of_latitude`]: measured 6.6e-5 m (over
/// 45 200 km), 7.1e-14, 1.5e-12 deg, 1.3e-12 deg, 5.5e-10 deg; gamma 2.9e-12, chi 3.7e-10,
/// mu 5.5e-10, alpha 3.1e-10, beta* 3.8e-10 deg.
const ORBIT_BOUNDS: Bounds = Bounds {
    position_m: 2e-4,
    speed_rel: 2e-13,
    attitude_deg: 4.5e-12,
    start_angles_deg: 4e-12,
    geographic_angles_deg: 1.6e-9,
    gamma_deg: 9e-12,
    chi_deg: 1.1e-9,
    mu_deg: 1.6e-9,
    alpha_deg: 9e-10,
    beta_deg: 1.1e-9,
};

fn wrap(a: f64) -> f64 {
    microlauncher::frames::wrap_pi(a)
}

/// Flies both formulations side by side with a communication step `h` and the commands
/// from `law` (applied to each formulation's own measurements) until `t_end`.
fn fly_both(vehicle: VehicleParams, t_end: f64, h: f64, law: &dyn Fn(&Measured) -> Commands) -> (Disagreement, Plant) {
    let mut config = PlantConfig::reference();
    config.vehicle = vehicle;
    config.max_step_s = h;
    fly_both_from(Plant::new(config).unwrap(), t_end, h, law)
}

/// As [`fly_both`], from a plant already in flight (the oracle starts from its state).
fn fly_both_from(mut plant: Plant, t_end: f64, h: f64, law: &dyn Fn(&Measured) -> Commands) -> (Disagreement, Plant) {
    let frames = *plant.frames();
    let mut t = plant.time_s();
    let vehicle = plant.config().vehicle.clone();
    let gravity = plant.config().formulation.gravity;
    let mut oracle = Oracle::on(
        plant.config().earth,
        vehicle,
        gravity,
        plant.config().max_step_s,
        t,
        OracleState::from_paper(&plant.state(), &frames, t),
    );
    let mut d = Disagreement::default();
    let n = ((t_end - t) / h).round() as usize;
    for _ in 0..n {
        let s = plant.state();
        let o = oracle.state();
        plant.set_commands(law(&Measured::from_paper(t, &s)));
        oracle.commands = law(&Measured::from_oracle(t, &o, &frames.start_from_eci));
        d.path_km += s.speed_m_s * h / 1000.0;
        plant.step(h).unwrap();
        oracle.step(h);
        t = plant.time_s();
        compare(&mut d, &plant.state(), &oracle, &plant, t);
    }
    (d, plant)
}

fn compare(d: &mut Disagreement, s: &PaperState, oracle: &Oracle, plant: &Plant, t: f64) {
    let o = oracle.state();
    let earth = &oracle.earth;
    let frames = plant.frames();
    let (r, _) = inertial_state(s, frames, t);
    d.position_m = d.position_m.max((r - o.position_eci_m).norm());
    let v_o = o.velocity_rel_earth_on(earth).norm();
    d.speed_rel = d.speed_rel.max((s.speed_m_s - v_o).abs() / v_o);
    d.max_latitude_deg = d.max_latitude_deg.max(s.latitude_rad.abs().to_degrees());
    let a_bi_paper = body_from_start(&s.start) * frames.start_from_eci;
    let a_bi_oracle = o.body_from_eci();
    d.attitude_deg = d.attitude_deg.max(rotation_angle_between(&a_bi_paper, &a_bi_oracle).to_degrees());
    // Item 3: angles integrated from (13) and (19) against angles extracted from the
    // oracle's rotation matrix.
    let e = start_angles_from_matrix(&(a_bi_oracle * frames.start_from_eci.transpose()));
    let de = [
        wrap(s.start.roll_phi_rad - e.roll_phi_rad),
        wrap(s.start.yaw_psi_rad - e.yaw_psi_rad),
        wrap(s.start.pitch_theta_rad - e.pitch_theta_rad),
    ];
    d.start_angles_deg = de.iter().fold(d.start_angles_deg, |m, x| m.max(x.abs().to_degrees()));
    if s.geographic.pitch_theta_g_rad.abs() < plant.config().formulation.geographic_sync_above_pitch_rad {
        // Geographic frame from the oracle's own position.
        let r = o.position_eci_m.norm();
        let lat = (o.position_eci_m.z / r).asin();
        let lon_i = o.position_eci_m.y.atan2(o.position_eci_m.x);
        let a_gi = microlauncher::frames::geographic_from_ecef(lat, lon_i);
        let g = geographic_angles_from_matrix(&(a_bi_oracle * a_gi.transpose()));
        let dg = [
            wrap(s.geographic.roll_phi_g_rad - g.roll_phi_g_rad),
            wrap(s.geographic.yaw_psi_g_rad - g.yaw_psi_g_rad),
            wrap(s.geographic.pitch_theta_g_rad - g.pitch_theta_g_rad),
        ];
        d.geographic_angles_deg = dg.iter().fold(d.geographic_angles_deg, |m, x| m.max(x.abs().to_degrees()));
        d.geographic_samples += 1;
    }
    // The flight-path and aerodynamic angles, read off the oracle's own vectors.
    let a = o.flight_angles(earth);
    let deg = |x: f64| wrap(x).abs().to_degrees();
    d.gamma_deg = d.gamma_deg.max(deg(s.climb_gamma_rad - a.climb_gamma_rad));
    d.alpha_deg = d.alpha_deg.max(deg(s.aero.incidence_alpha_rad - a.alpha_rad));
    d.beta_deg = d.beta_deg.max(deg(s.aero.sideslip_beta_rad - a.beta_rad));
    if a.climb_gamma_rad.abs() < 89f64.to_radians() {
        d.chi_deg = d.chi_deg.max(deg(s.track_chi_rad - a.track_chi_rad));
        d.mu_deg = d.mu_deg.max(deg(s.aero.bank_mu_rad - a.mu_rad));
        d.heading_samples += 1;
    }
}

fn assert_within(what: &str, d: &Disagreement, b: &Bounds) {
    println!("{what}: {d:?}");
    let rows = [
        ("position [m]", d.position_m, b.position_m),
        ("speed [relative]", d.speed_rel, b.speed_rel),
        ("attitude [deg]", d.attitude_deg, b.attitude_deg),
        ("start angles [deg]", d.start_angles_deg, b.start_angles_deg),
        ("geographic angles [deg]", d.geographic_angles_deg, b.geographic_angles_deg),
        ("gamma [deg]", d.gamma_deg, b.gamma_deg),
        ("chi [deg]", d.chi_deg, b.chi_deg),
        ("mu [deg]", d.mu_deg, b.mu_deg),
        ("alpha [deg]", d.alpha_deg, b.alpha_deg),
        ("beta* [deg]", d.beta_deg, b.beta_deg),
    ];
    for (name, measured, bound) in rows {
        println!("  {name:<24} measured {measured:.3e}  bound {bound:.3e}  (bound / measured {:.2})", bound / measured);
    }
    for (name, measured, bound) in rows {
        assert!(measured <= bound, "{what}: {name} {measured:e} above {bound:e}");
    }
}

#[test]
fn open_loop_60_s_with_prescribed_deflections() {
    // Without aerodynamics the open-loop vehicle does not tumble, so the comparison
    // exercises thrust vectoring, RCS, rotation and kinematics over the whole 60 s.
    // A pitch-over doublet between 2 and 4 s, then small zero-mean oscillations in all
    // three channels (the vehicle turns by about 1 rad/s^2 per 0.05 rad of deflection).
    let law = |m: &Measured| {
        let doublet = if (2.0..3.0).contains(&m.t_s) {
            -0.005
        } else if (3.0..4.0).contains(&m.t_s) {
            0.005
        } else {
            0.0
        };
        Commands {
            u_l: 0.5 * (0.5 * m.t_s).cos(),
            u_m: 0.001 * (0.7 * m.t_s).cos(),
            u_n: doublet + 0.001 * (0.9 * m.t_s).cos(),
        }
    };
    let (d, plant) = fly_both(without_aerodynamics(VehicleParams::reference()), 60.0, 0.01, &law);
    assert_within("open loop, 60 s", &d, &OPEN_LOOP_BOUNDS);
    assert!(d.path_km > 10.0, "the vehicle flew {} km", d.path_km);
    // The flight really left the vertical and turned in all three axes.
    let s = plant.state();
    assert!(
        (s.start.pitch_theta_rad.to_degrees() - 90.0).abs() > 5.0,
        "pitch {}",
        s.start.pitch_theta_rad.to_degrees()
    );
    assert!(s.start.roll_phi_rad.abs().to_degrees() > 1.0, "roll {}", s.start.roll_phi_rad.to_degrees());
    assert!((s.climb_gamma_rad.to_degrees() - 90.0).abs() > 5.0, "climb angle {}", s.climb_gamma_rad.to_degrees());
    assert!(d.geographic_samples > 100, "geographic angles compared {} times", d.geographic_samples);
}

#[test]
fn open_loop_with_aerodynamics_from_flight() {
    // The aerodynamically unstable vehicle, released from the autopilot at 30 s (Mach
    // about 1.5, high dynamic pressure) and flown open loop for 1 s, by which time its
    // incidence has diverged: the aerodynamic angles (21)-(25) and relation (10) enter the
    // comparison. (From lift-off the open-loop divergence amplifies the millimetre-per-
    // second differences of the vertical rise, so the comparison starts in flight.)
    let mut config = PlantConfig::reference();
    config.max_step_s = 0.01;
    let mut plant = Plant::new(config).unwrap();
    while plant.time_s() < 30.0 - 1e-9 {
        plant.set_commands(test_autopilot(&Measured::from_paper(plant.time_s(), &plant.state())));
        plant.step(0.01).unwrap();
    }
    let law = |m: &Measured| Commands { u_l: 0.2, u_m: 0.0005 * (m.t_s).cos(), u_n: 0.0005 * (1.3 * m.t_s).cos() };
    let alpha0 = plant.state().aero.incidence_alpha_rad;
    let (d, plant) = fly_both_from(plant, 31.0, 0.01, &law);
    assert_within("open loop with aerodynamics, 30-31 s", &d, &AERO_BOUNDS);
    // The incidence grew (the vehicle is unstable), so the aerodynamic loads mattered.
    let s = plant.state();
    let dalpha = (s.aero.incidence_alpha_rad - alpha0).to_degrees();
    println!(
        "incidence moved by {dalpha:.3} deg in 1 s, dynamic pressure {:.1} kPa",
        plant.outputs().dynamic_pressure_pa / 1e3
    );
    assert!(dalpha.abs() > 0.5, "{:?}", s.aero);
}

#[test]
fn closed_loop_powered_ascent() {
    // Lift-off through stage 1, the separation coast, stage 2 and into the long coast,
    // each formulation flown by the same simple autopilot on its own measurements.
    let (d, plant) = fly_both(VehicleParams::reference(), 200.0, 0.01, &test_autopilot);
    assert_within("closed-loop ascent, 200 s", &d, &ASCENT_BOUNDS);
    let out = plant.outputs();
    println!("at 200 s: altitude {:.1} km, speed {:.1} m/s", out.altitude_m / 1e3, out.state.speed_m_s);
    assert!(out.altitude_m > 100e3, "the ascent reached {} km", out.altitude_m / 1e3);
    assert!(d.path_km > 150.0);
}

/// A coast of 6000 s (more than one revolution: the period is 5677 s) on a 500 km orbit of
/// 80 deg inclination from the equator, flying up to 80 deg of latitude both north and
/// south, without thrust or aerodynamics: the body starts 2 deg off the velocity in yaw,
/// 1 deg in pitch, rolled by 30 deg, and turns with the orbital rate. Over the revolution
/// the J2 northward gravity (its largest at 45 deg of latitude) and every Coriolis and
/// Earth-turn term of the translational equations act at full size (7.6 km/s), and the
/// geographic angles (19) are integrated up to 80 deg of latitude.
#[test]
fn a_revolution_on_an_80_deg_orbit_past_60_deg_of_latitude() {
    let mut config = PlantConfig::reference();
    config.vehicle = without_thrust(without_aerodynamics(VehicleParams::reference()));
    config.max_step_s = 0.5;
    let earth = config.earth;
    let frames = *Plant::new(config.clone()).unwrap().frames();
    let (h_m, incl, t0) = (500e3, 80f64.to_radians(), 600.0);
    let r = earth.equatorial_radius_m + h_m;
    let v = (earth.gm_m3_s2 / r).sqrt();
    let lon_inertial = earth.rotation_rate_rad_s * t0;
    let up = Vector3::new(lon_inertial.cos(), lon_inertial.sin(), 0.0);
    let east = Vector3::new(-lon_inertial.sin(), lon_inertial.cos(), 0.0);
    let r_eci = up * r;
    let v_eci = (Vector3::z() * incl.sin() + east * incl.cos()) * v;
    // The velocity-aligned body (x along v, y up, z = x cross y), then yawed, pitched, rolled.
    let x0 = v_eci.normalize();
    let z0 = x0.cross(&up);
    let a_b0i = Matrix3::from_rows(&[x0.transpose(), up.transpose(), z0.transpose()]);
    let a_bi = rot_x(30f64.to_radians()) * rot_z(1f64.to_radians()) * rot_y(2f64.to_radians()) * a_b0i;
    let w_body = a_bi * (z0 * (-v / r));
    let state = paper_state_from_inertial(&r_eci, &v_eci, &a_bi, &w_body, &frames, t0);
    let plant = Plant::with_state(config, t0, state).unwrap();
    let (d, plant) = fly_both_from(plant, t0 + 6000.0, 1.0, &|_| Commands::default());
    assert_within("80 deg orbit, 6000 s", &d, &ORBIT_BOUNDS);
    assert!(d.max_latitude_deg > 79.0, "flew to {} deg of latitude", d.max_latitude_deg);
    assert!(d.path_km > 45_000.0, "{} km", d.path_km);
    assert!(d.geographic_samples == 6000 && d.heading_samples == 6000, "{d:?}");
    let s = plant.state();
    assert!(
        s.aero.incidence_alpha_rad.abs() > 0.5f64.to_radians() && s.aero.bank_mu_rad.abs() > 10f64.to_radians(),
        "{:?}",
        s.aero
    );
}

#[test]
fn step_halving_converges_at_fourth_order() {
    // A 200 s ascent from 3 s (after the horizontal velocity has left the chi
    // regularisation of the vertical rise, whose millisecond transient no practical step
    // resolves) through the thrust change at 10 s, burnout, separation and ignition at
    // 75 s and 78 s, burnout and separation at 133 s and 134 s. Commands are sampled every
    // 20 ms (the same sampled loop for every run); internal steps of 10, 5 and 2.5 ms for
    // the order (the changes from 10 to 5 and from 5 to 2.5 ms: 2.8e-5 and 1.7e-6 m), and
    // 20 ms, the reference's step, against 10 ms: 0.14 mm after 200 s and 600 km, a fifth of
    // the change from 10 to 5 ms rather than a sixteenth, so 20 ms is at the edge of the
    // asymptotic range (below 2.5 ms the changes stop shrinking, at about 1e-6 m).
    let mut config = PlantConfig::reference();
    config.max_step_s = 0.001;
    let mut start = Plant::new(config).unwrap();
    let h = 0.02;
    while start.time_s() < 3.0 - 1e-9 {
        start.set_commands(test_autopilot(&Measured::from_paper(start.time_s(), &start.state())));
        start.step(h).unwrap();
    }
    let run = |max_step: f64| {
        let mut config = start.config().clone();
        config.max_step_s = max_step;
        let mut plant = Plant::with_state(config, start.time_s(), start.state()).unwrap();
        for _ in 0..(200.0 / h).round() as usize {
            let m = Measured::from_paper(plant.time_s(), &plant.state());
            plant.set_commands(test_autopilot(&m));
            plant.step(h).unwrap();
        }
        inertial_state(&plant.state(), plant.frames(), plant.time_s())
    };
    let (r0, v0) = run(0.02);
    let (r1, v1) = run(0.01);
    let (r2, v2) = run(0.005);
    let (r3, v3) = run(0.0025);
    let doubling = ((r1 - r2).norm(), (v1 - v2).norm());
    let halving = ((r3 - r2).norm(), (v3 - v2).norm());
    println!(
        "position change: doubling {:.3e} m, halving {:.3e} m (ratio {:.4}); velocity: {:.3e}, {:.3e} m/s (ratio {:.4})",
        doubling.0, halving.0, halving.0 / doubling.0, doubling.1, halving.1, halving.1 / doubling.1
    );
    assert!(halving.0 < doubling.0 / 10.0, "position: {halving:?} vs {doubling:?}");
    assert!(halving.1 < doubling.1 / 10.0, "velocity: {halving:?} vs {doubling:?}");
    let reference_step = ((r0 - r1).norm(), (v0 - v1).norm());
    println!("20 ms against 10 ms: {:.3e} m, {:.3e} m/s", reference_step.0, reference_step.1);
    assert!(reference_step.0 < 1e-3 && reference_step.1 < 1e-5, "{reference_step:?}");
}

/// A sustained vertical rise (no aerodynamics, zero commands: the body stays fixed in the
/// inertial start frame) tilts away from the local vertical as the Earth turns under it:
/// the climb angle's departure from 90 deg (Earth-relative) is 0.7 mrad at 10 s and 4.2 mrad
/// at 70 s in the oracle. The paper's formulation follows it at 20 ms steps for launch
/// azimuths that are not due north (1, 8, 45 deg): within 0.2 mrad from 10 s on (the
/// regularised track-angle rate of `dynamics::rhs` lags while the horizontal speed is a few
/// eps) and within 0.05 mrad at 70 s. Due north from the equator is degenerate: the Coriolis
/// and Earth-turn accelerations are exactly across the track angle, whose rate the
/// regularisation holds at zero while the horizontal speed is exactly zero, so the plant
/// stays on the vertical until rounding errors tip it (after 15-20 s at 10-20 ms steps) and
/// then joins the oracle; it never tilts more than the oracle does. (With the Cartesian
/// formulation at rest and on the vertical the due-north rise tilts as the oracle's:
/// [`a_vertical_rise_due_north_from_rest_tilts_with_the_earths_rotation_as_in_the_oracle`].)
#[test]
fn a_vertical_rise_tilts_with_the_earths_rotation_as_in_the_oracle() {
    let h = 0.02;
    for azimuth_deg in [1.0, 8.0, 45.0, 0.0] {
        let mut config = PlantConfig::reference();
        config.vehicle = without_aerodynamics(VehicleParams::reference());
        config.initial.azimuth_rad = f64::to_radians(azimuth_deg);
        config.max_step_s = h;
        let mut plant = Plant::new(config).unwrap();
        let frames = *plant.frames();
        let vehicle = plant.config().vehicle.clone();
        let mut oracle =
            Oracle::new(vehicle, GravityModel::J2, h, 0.0, OracleState::from_paper(&plant.state(), &frames, 0.0));
        for k in 1..=3500 {
            plant.step(h).unwrap();
            oracle.step(h);
            if k % 500 != 0 {
                continue;
            }
            let t = k as f64 * h;
            let o = oracle.state();
            let v = o.velocity_rel_earth_eci_m_s();
            let tilt_oracle =
                std::f64::consts::FRAC_PI_2 - (o.position_eci_m.dot(&v) / (o.position_eci_m.norm() * v.norm())).asin();
            let tilt_plant = std::f64::consts::FRAC_PI_2 - plant.state().climb_gamma_rad;
            let d = (tilt_plant - tilt_oracle).abs();
            println!(
                "azimuth {azimuth_deg} deg, t = {t:.0} s: tilt {tilt_plant:.3e} rad, oracle {tilt_oracle:.3e} rad"
            );
            assert!(tilt_oracle > 5e-4, "the oracle's tilt at {t} s: {tilt_oracle}");
            assert!(
                tilt_plant <= tilt_oracle + 1e-4,
                "azimuth {azimuth_deg}: the plant tilts more than the oracle at {t} s"
            );
            if azimuth_deg != 0.0 {
                assert!(d <= 2e-4, "azimuth {azimuth_deg} deg at {t} s: {tilt_plant} against {tilt_oracle}");
                if k == 3500 {
                    assert!(d <= 5e-5, "azimuth {azimuth_deg} deg at 70 s: {tilt_plant} against {tilt_oracle}");
                }
            }
        }
    }
}

/// A start from rest (issue 17 item 2), due north from the equator: the general initial
/// state at geodetic (0, 0), 1 m above the ellipsoid, nose up with yaw 0 (north), at rest on
/// the rotating Earth; the reference vehicle without aerodynamics, zero commands. The plant
/// integrates its Cartesian formulation while the horizontal speed is below 1 m/s and the
/// paper's variables after (the switch is checked: Cartesian at 10 s, the paper's at 70 s);
/// the oracle integrates its own Cartesian form throughout. The Coriolis tilt of the
/// velocity from the vertical, towards the west (chi = +90 deg), is asserted against the
/// oracle's at every 10 s (`TILT_BOUNDS_RAD`: at most 3x the measured differences).
/// Also with the paper's initial conditions (V = 1 m/s along the axis, azimuth 0) when the
/// Cartesian threshold is set: the degenerate case of
/// [`a_vertical_rise_tilts_with_the_earths_rotation_as_in_the_oracle`] then tilts too.
#[test]
fn a_vertical_rise_due_north_from_rest_tilts_with_the_earths_rotation_as_in_the_oracle() {
    use microlauncher::plant::GeneralInitialState;
    let h = 0.02;
    let from_rest = PlantConfig::reference().with_general_start(GeneralInitialState::at_rest(
        0.0,
        0.0,
        1.0,
        [0.0, 90f64.to_radians(), 0.0],
    ));
    let mut paper_start = PlantConfig::reference();
    paper_start.initial.azimuth_rad = 0.0;
    paper_start.formulation.cartesian_below_horizontal_speed_m_s = 1.0;
    for (label, mut config, bounds) in [
        ("from rest", from_rest, TILT_BOUNDS_FROM_REST_RAD),
        ("paper start, azimuth 0", paper_start, TILT_BOUNDS_PAPER_START_RAD),
    ] {
        config.vehicle = without_aerodynamics(VehicleParams::reference());
        config.max_step_s = h;
        let mut plant = Plant::new(config).unwrap();
        let frames = *plant.frames();
        let c = plant.config().clone();
        let mut oracle = Oracle::on(
            c.earth,
            c.vehicle.clone(),
            GravityModel::J2,
            h,
            0.0,
            OracleState::from_paper(&plant.state(), &frames, 0.0),
        );
        let mut measured = Vec::new();
        for k in 1..=3500 {
            plant.step(h).unwrap();
            oracle.step(h);
            if k % 500 != 0 {
                continue;
            }
            let t = k as f64 * h;
            let o = oracle.state();
            let v = o.velocity_rel_earth_on(&c.earth);
            let tilt_oracle =
                std::f64::consts::FRAC_PI_2 - (o.position_eci_m.dot(&v) / (o.position_eci_m.norm() * v.norm())).asin();
            let s = plant.state();
            let tilt_plant = std::f64::consts::FRAC_PI_2 - s.climb_gamma_rad;
            let d = (tilt_plant - tilt_oracle).abs();
            let v_h = s.speed_m_s * s.climb_gamma_rad.cos();
            println!("{label}, t = {t:.0} s: tilt {tilt_plant:.6e} rad, oracle {tilt_oracle:.6e} rad, difference {d:.2e}; horizontal speed {v_h:.3} m/s, track {:.3} deg", s.track_chi_rad.to_degrees());
            measured.push(d);
            assert!(tilt_oracle > 5e-4, "the oracle's tilt at {t} s: {tilt_oracle}");
            assert!(d <= bounds[k / 500 - 1], "{label} at {t} s: tilt {tilt_plant} against the oracle's {tilt_oracle}");
            if k == 500 {
                assert!(v_h < 1.0, "{label}: the Cartesian formulation at 10 s ({v_h} m/s)");
            }
            if k == 3500 {
                assert!(v_h > 1.0, "{label}: the paper's variables at 70 s ({v_h} m/s)");
                assert!(
                    (s.track_chi_rad.to_degrees() - 90.0).abs() < 0.5,
                    "{label}: westward, chi {}",
                    s.track_chi_rad.to_degrees()
                );
            }
        }
        println!("{label}: tilt differences {:?}", measured.iter().map(|d| format!("{d:.2e}")).collect::<Vec<_>>());
    }
}

/// A vertical shot from the equator at 100 m/s (no thrust, no aerodynamics, nose up) rises
/// for 10.2 s, stops and falls back, in the Cartesian formulation throughout: 25 s against
/// the oracle, position and inertial velocity within `SHOT_BOUND_*`. At the apex the vertical
/// velocity passes through 0; what is left of the Earth-relative speed there, 0.075 m/s, is
/// the westward Coriolis drift (the same in the oracle).
#[test]
fn a_vertical_shot_flies_through_rest_as_in_the_oracle() {
    use microlauncher::plant::GeneralInitialState;
    let h = 0.01;
    let mut start = GeneralInitialState::at_rest(0.0, 0.0, 1000.0, [30f64.to_radians(), 90f64.to_radians(), 0.0]);
    start.velocity_ned_m_s = [0.0, 0.0, -100.0];
    let mut config = PlantConfig::reference().with_general_start(start);
    config.vehicle = without_thrust(without_aerodynamics(VehicleParams::reference()));
    config.max_step_s = h;
    config.failure.tumbling_incidence_rad = std::f64::consts::PI;
    let mut plant = Plant::new(config).unwrap();
    let frames = *plant.frames();
    let c = plant.config().clone();
    let mut oracle = Oracle::on(
        c.earth,
        c.vehicle.clone(),
        GravityModel::J2,
        h,
        0.0,
        OracleState::from_paper(&plant.state(), &frames, 0.0),
    );
    let (mut worst_r, mut worst_v, mut slowest) = (0.0f64, 0.0f64, f64::INFINITY);
    let mut rising = true;
    let mut apex_s = 0.0;
    for _ in 0..2500 {
        plant.step(h).unwrap();
        oracle.step(h);
        let o = oracle.state();
        let (r, v) = inertial_state(&plant.state(), plant.frames(), plant.time_s());
        worst_r = worst_r.max((r - o.position_eci_m).norm());
        worst_v = worst_v.max((v - o.velocity_eci_m_s).norm());
        slowest = slowest.min(plant.state().speed_m_s);
        if rising && plant.state().climb_gamma_rad < 0.0 {
            rising = false;
            apex_s = plant.time_s();
        }
    }
    let s = plant.state();
    println!("vertical shot: worst position {worst_r:.3e} m, velocity {worst_v:.3e} m/s; slowest {slowest:.3e} m/s; at 25 s V = {:.3} m/s, gamma {:.3} deg", s.speed_m_s, s.climb_gamma_rad.to_degrees());
    println!("apex at {apex_s:.2} s");
    assert!(!rising && (apex_s - 10.2).abs() < 0.1, "the apex at {apex_s} s");
    assert!(slowest < 0.08, "the slowest Earth-relative speed {slowest} m/s");
    assert!(s.climb_gamma_rad.to_degrees() < -89.0, "falling: gamma {}", s.climb_gamma_rad.to_degrees());
    assert!(worst_r <= SHOT_BOUND_POSITION_M && worst_v <= SHOT_BOUND_VELOCITY_M_S, "{worst_r} m, {worst_v} m/s");
}
