//! Closed-form checks of the paper's formulation (issue: plant verification, item 1):
//! an unpowered vacuum coast with J2 conserves the inertial energy and the polar angular
//! momentum; a two-body orbit closes after its period; a burn in vacuum without gravity
//! gives Tsiolkovsky's speed change; a torque-free body keeps its angular momentum.

mod common;

use common::{without_aerodynamics, without_thrust};
use microlauncher::dynamics::{GravityModel, LaunchFrames, LaunchSite};
use microlauncher::environment::constants::{EARTH_EQUATORIAL_RADIUS_M, EARTH_GM_M3_S2, EARTH_ROTATION_RATE_RAD_S};
use microlauncher::environment::gravity::j2_potential_m2_s2;
use microlauncher::frames::{body_from_start, rot_x};
use microlauncher::orbit::period_s;
use microlauncher::plant::{inertial_state, paper_state_from_inertial, Plant, PlantConfig};
use microlauncher::vehicle::VehicleParams;
use nalgebra::{Matrix3, Vector3};

fn launch_frames() -> LaunchFrames {
    LaunchFrames::new(LaunchSite { latitude_rad: 0.0, longitude_rad: 0.0, azimuth_rad: 0.0 })
}

/// A circular orbit through the equator at altitude `h`, inclination `i`, at mission time
/// `t0`, with the body along the inertial velocity and turning with the orbital rate.
fn orbit_plant(
    vehicle: VehicleParams,
    gravity: GravityModel,
    h_m: f64,
    incl_rad: f64,
    t0: f64,
    max_step: f64,
) -> Plant {
    let mut config = PlantConfig::reference();
    config.vehicle = vehicle;
    config.formulation.gravity = gravity;
    config.max_step_s = max_step;
    let frames = LaunchFrames::new(LaunchSite {
        latitude_rad: config.initial.latitude_rad,
        longitude_rad: config.initial.longitude_rad,
        azimuth_rad: config.initial.azimuth_rad,
    });
    let r = EARTH_EQUATORIAL_RADIUS_M + h_m;
    let v = (EARTH_GM_M3_S2 / r).sqrt();
    let lon_inertial = EARTH_ROTATION_RATE_RAD_S * t0; // over the launch meridian at t0
    let up = Vector3::new(lon_inertial.cos(), lon_inertial.sin(), 0.0);
    let east = Vector3::new(-lon_inertial.sin(), lon_inertial.cos(), 0.0);
    let north = Vector3::z();
    let r_eci = up * r;
    let v_eci = (north * incl_rad.sin() + east * incl_rad.cos()) * v;
    // Body x along v, y along r (up), z = x cross y: turns about -z with rate v / r.
    let x_b = v_eci.normalize();
    let y_b = up;
    let z_b = x_b.cross(&y_b);
    let a_bi = Matrix3::from_rows(&[x_b.transpose(), y_b.transpose(), z_b.transpose()]);
    let w = Vector3::new(0.0, 0.0, -v / r);
    let s = paper_state_from_inertial(&r_eci, &v_eci, &a_bi, &w, &frames, t0);
    Plant::with_state(config, t0, s).unwrap()
}

fn inertial_energy_and_hz(p: &Plant) -> (f64, f64) {
    let (r, v) = inertial_state(&p.state(), p.frames(), p.time_s());
    (0.5 * v.norm_squared() - j2_potential_m2_s2(&r), r.cross(&v).z)
}

#[test]
fn vacuum_coast_with_j2_conserves_energy_and_polar_angular_momentum() {
    let vehicle = without_thrust(without_aerodynamics(VehicleParams::reference()));
    let mut p = orbit_plant(vehicle, GravityModel::J2, 496e3, 80f64.to_radians(), 600.0, 1.0);
    let (e0, hz0) = inertial_energy_and_hz(&p);
    let period = period_s(EARTH_EQUATORIAL_RADIUS_M + 496e3);
    let n = period.ceil() as usize;
    let (mut worst_e, mut worst_h) = (0.0f64, 0.0f64);
    for _ in 0..n {
        p.step(1.0).unwrap();
        let (e, hz) = inertial_energy_and_hz(&p);
        worst_e = worst_e.max(((e - e0) / e0).abs());
        worst_h = worst_h.max(((hz - hz0) / hz0).abs());
    }
    println!("one orbit, 1 s steps: max relative energy error {worst_e:.3e}, polar momentum {worst_h:.3e}");
    assert!(worst_e < 1e-9, "energy drift {worst_e}");
    assert!(worst_h < 1e-9, "h_z drift {worst_h}");
    // The latitude went to about +-80 deg and back: the orbit really went around.
    assert!(p.time_s() - 600.0 >= period);
}

#[test]
fn two_body_orbit_closes_after_its_period() {
    let vehicle = without_thrust(without_aerodynamics(VehicleParams::reference()));
    let h = 700e3;
    let mut p = orbit_plant(vehicle, GravityModel::PointMass, h, 51.6f64.to_radians(), 600.0, 0.5);
    let (r0, v0) = inertial_state(&p.state(), p.frames(), p.time_s());
    let period = period_s(EARTH_EQUATORIAL_RADIUS_M + h);
    let n = 4000;
    for _ in 0..n {
        p.step(period / n as f64).unwrap();
    }
    let (r1, v1) = inertial_state(&p.state(), p.frames(), p.time_s());
    let dr = (r1 - r0).norm() / r0.norm();
    let dv = (v1 - v0).norm() / v0.norm();
    println!("after one period {period:.3} s: |dr|/r = {dr:.3e}, |dv|/v = {dv:.3e}");
    assert!(dr < 1e-8 && dv < 1e-8, "orbit did not close: {dr} {dv}");
    // Half a period later the vehicle is on the opposite side.
    for _ in 0..n / 2 {
        p.step(period / n as f64).unwrap();
    }
    let (r2, _) = inertial_state(&p.state(), p.frames(), p.time_s());
    assert!((r2 + r0).norm() / r0.norm() < 1e-8);
}

#[test]
fn vacuum_burn_without_gravity_gives_tsiolkovsky_speed() {
    // During the stage-3 burn; start high up, body along the inertial velocity and not
    // rotating, so that the thrust stays along the velocity.
    let vehicle = without_aerodynamics(VehicleParams::reference());
    let ignition = vehicle.stages[2].thrust_table[0].t_s;
    let (t0, t1) = (ignition + 5.0, ignition + 270.0);
    let seg0 = vehicle.segment(t0);
    let m0 = seg0.mass_properties(t0).mass_kg;
    let m1 = vehicle.segment(t1).mass_properties(t1).mass_kg;
    let thrust = seg0.thrust_vac_n(t0);
    let mdot = (m0 - m1) / (t1 - t0);
    let expected_dv = thrust / mdot * (m0 / m1).ln();
    let mut p = orbit_plant(vehicle, GravityModel::None, 2000e3, 80f64.to_radians(), t0, 0.05);
    // Stop the rotation so that the body stays along the (straight-line) velocity.
    let mut s = p.state();
    s.body_rate_rad_s = Vector3::zeros();
    let config = p.config().clone();
    p = Plant::with_state(config, t0, s).unwrap();
    let (_, v0) = inertial_state(&p.state(), p.frames(), p.time_s());
    while p.time_s() < t1 - 1e-9 {
        p.step(0.1).unwrap();
    }
    let (_, v1) = inertial_state(&p.state(), p.frames(), p.time_s());
    let dv = v1.norm() - v0.norm();
    println!("Tsiolkovsky: expected {expected_dv:.6} m/s, got {dv:.6} m/s");
    assert!((dv - expected_dv).abs() < 1e-6 * expected_dv, "{dv} vs {expected_dv}");
    // The thrust was along the velocity: its direction did not change.
    assert!(v1.normalize().dot(&v0.normalize()) > 1.0 - 1e-12);
}

#[test]
fn torque_free_body_keeps_its_angular_momentum() {
    // Constant mass properties, no loads: J w in inertial axes is constant.
    let mut vehicle = without_thrust(without_aerodynamics(VehicleParams::reference()));
    let first = vehicle.mass_table[0];
    for row in &mut vehicle.mass_table {
        let t = row.t_s;
        *row = first;
        row.t_s = t;
    }
    let mut config = PlantConfig::reference();
    config.vehicle = vehicle;
    config.formulation.gravity = GravityModel::None;
    config.max_step_s = 1e-3;
    let frames = launch_frames();
    let mut s = microlauncher::plant::initial_state(&config.initial, &frames, &config.earth);
    s.start.pitch_theta_rad = 0.3;
    s.start.yaw_psi_rad = 0.1;
    s.start.roll_phi_rad = -0.2;
    s.body_rate_rad_s = Vector3::new(1.5, 0.08, -0.05);
    let mut p = Plant::with_state(config, 1.0, s).unwrap();
    let momentum = |p: &Plant| {
        let m = &p.outputs().state;
        let mp = p.config().vehicle.segment(p.time_s()).mass_properties(p.time_s());
        let j = Vector3::new(mp.roll_inertia_kg_m2, mp.transverse_inertia_kg_m2, mp.transverse_inertia_kg_m2);
        let a_bs = body_from_start(&m.start);
        a_bs.transpose() * m.body_rate_rad_s.component_mul(&j)
    };
    let h0 = momentum(&p);
    let mut worst = 0.0f64;
    for _ in 0..2000 {
        p.step(0.01).unwrap();
        worst = worst.max((momentum(&p) - h0).norm() / h0.norm());
    }
    println!("torque-free 20 s: max relative change of inertial angular momentum {worst:.3e}");
    assert!(worst < 1e-9, "{worst}");
    // The transverse rate precesses at (1 - A/B) p: check p stayed constant.
    assert!((p.state().body_rate_rad_s.x - 1.5).abs() < 1e-12);
    let _ = rot_x(0.0);
}
