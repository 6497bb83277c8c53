//! The paper's formulation against the independent inertial Cartesian/quaternion oracle
//! (plant verification items 2-4).
//!
//! Both integrate the same loads; the paper's formulation uses the derived quasi-velocity
//! translational equations, (13)-(25), and the oracle ECI vectors and a quaternion.

mod common;

use common::{test_autopilot, without_aerodynamics, Measured};
use microlauncher::dynamics::{GravityModel, PaperState};
use microlauncher::frames::{
    body_from_start, geographic_angles_from_matrix, rotation_angle_between, start_angles_from_matrix,
};
use microlauncher::plant::{inertial_state, Plant, PlantConfig};
use microlauncher::vehicle::actuators::Commands;
use microlauncher::vehicle::VehicleParams;
use microlauncher::verification::cartesian::{Oracle, OracleState};

/// Worst disagreements over a run.
#[derive(Debug, Default)]
struct Disagreement {
    path_km: f64,
    position_m: f64,
    speed_rel: f64,
    attitude_deg: f64,
    start_angles_deg: f64,
    geographic_angles_deg: f64,
    geographic_samples: usize,
}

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
    let mut oracle = Oracle::new(vehicle, GravityModel::J2, h, t, OracleState::from_paper(&plant.state(), &frames, t));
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
        compare(&mut d, &plant.state(), &oracle.state(), &plant, t);
    }
    (d, plant)
}

fn compare(d: &mut Disagreement, s: &PaperState, o: &OracleState, plant: &Plant, t: f64) {
    let frames = plant.frames();
    let (r, _) = inertial_state(s, frames, t);
    d.position_m = d.position_m.max((r - o.position_eci_m).norm());
    let v_o = o.velocity_rel_earth_eci_m_s().norm();
    d.speed_rel = d.speed_rel.max((s.speed_m_s - v_o).abs() / v_o);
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
}

fn assert_agree(what: &str, d: &Disagreement) {
    println!("{what}: {d:?}");
    assert!(d.position_m <= 1.0 * d.path_km, "{what}: position {} m over {} km", d.position_m, d.path_km);
    assert!(d.speed_rel <= 1e-4, "{what}: speed {}", d.speed_rel);
    assert!(d.attitude_deg <= 0.01, "{what}: attitude {} deg", d.attitude_deg);
    assert!(d.start_angles_deg <= 0.01, "{what}: start angles {} deg", d.start_angles_deg);
    assert!(d.geographic_angles_deg <= 0.01, "{what}: geographic angles {} deg", d.geographic_angles_deg);
}

#[test]
fn open_loop_60_s_with_prescribed_deflections() {
    // Without aerodynamics the open-loop vehicle does not tumble, so the comparison
    // exercises thrust vectoring, RCS, rotation and kinematics over the whole 60 s.
    // A pitch-over doublet between 2 and 4 s, then small zero-mean oscillations in all
    // three channels (the vehicle turns by about 1 rad/s^2 per 0.05 rad of deflection).
    let law = |m: &Measured| {
        let doublet = if (2.0..3.0).contains(&m.t_s) { -0.005 } else if (3.0..4.0).contains(&m.t_s) { 0.005 } else { 0.0 };
        Commands {
            u_l: 0.5 * (0.5 * m.t_s).cos(),
            u_m: 0.001 * (0.7 * m.t_s).cos(),
            u_n: doublet + 0.001 * (0.9 * m.t_s).cos(),
        }
    };
    let (d, plant) = fly_both(without_aerodynamics(VehicleParams::reference()), 60.0, 0.01, &law);
    assert_agree("open loop, 60 s", &d);
    assert!(d.path_km > 10.0, "the vehicle flew {} km", d.path_km);
    // The flight really left the vertical and turned in all three axes.
    let s = plant.state();
    assert!((s.start.pitch_theta_rad.to_degrees() - 90.0).abs() > 5.0, "pitch {}", s.start.pitch_theta_rad.to_degrees());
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
    assert_agree("open loop with aerodynamics, 30-31 s", &d);
    // The incidence grew (the vehicle is unstable), so the aerodynamic loads mattered.
    let s = plant.state();
    let dalpha = (s.aero.incidence_alpha_rad - alpha0).to_degrees();
    println!("incidence moved by {dalpha:.3} deg in 1 s, dynamic pressure {:.1} kPa", plant.outputs().dynamic_pressure_pa / 1e3);
    assert!(dalpha.abs() > 0.5, "{:?}", s.aero);
}

#[test]
fn closed_loop_powered_ascent() {
    // Lift-off through stage 1, the separation coast, stage 2 and into the long coast,
    // each formulation flown by the same simple autopilot on its own measurements.
    let (d, plant) = fly_both(VehicleParams::reference(), 200.0, 0.01, &test_autopilot);
    assert_agree("closed-loop ascent, 200 s", &d);
    let out = plant.outputs();
    println!("at 200 s: altitude {:.1} km, speed {:.1} m/s", out.altitude_m / 1e3, out.state.speed_m_s);
    assert!(out.altitude_m > 100e3, "the ascent reached {} km", out.altitude_m / 1e3);
    assert!(d.path_km > 150.0);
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
/// then joins the oracle; it never tilts more than the oracle does.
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
        let mut oracle = Oracle::new(vehicle, GravityModel::J2, h, 0.0, OracleState::from_paper(&plant.state(), &frames, 0.0));
        for k in 1..=3500 {
            plant.step(h).unwrap();
            oracle.step(h);
            if k % 500 != 0 {
                continue;
            }
            let t = k as f64 * h;
            let o = oracle.state();
            let v = o.velocity_rel_earth_eci_m_s();
            let tilt_oracle = std::f64::consts::FRAC_PI_2 - (o.position_eci_m.dot(&v) / (o.position_eci_m.norm() * v.norm())).asin();
            let tilt_plant = std::f64::consts::FRAC_PI_2 - plant.state().climb_gamma_rad;
            let d = (tilt_plant - tilt_oracle).abs();
            println!("azimuth {azimuth_deg} deg, t = {t:.0} s: tilt {tilt_plant:.3e} rad, oracle {tilt_oracle:.3e} rad");
            assert!(tilt_oracle > 5e-4, "the oracle's tilt at {t} s: {tilt_oracle}");
            assert!(tilt_plant <= tilt_oracle + 1e-4, "azimuth {azimuth_deg}: the plant tilts more than the oracle at {t} s");
            if azimuth_deg != 0.0 {
                assert!(d <= 2e-4, "azimuth {azimuth_deg} deg at {t} s: {tilt_plant} against {tilt_oracle}");
                if k == 3500 {
                    assert!(d <= 5e-5, "azimuth {azimuth_deg} deg at 70 s: {tilt_plant} against {tilt_oracle}");
                }
            }
        }
    }
}
