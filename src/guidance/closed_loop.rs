//! Injection law 2: the stage-3 burn steered on its target orbit (explicit guidance of the
//! radial channel, cut-off on the orbit's energy), from the inertial position and velocity.
//!
//! The paper's injection (31)-(35) is open loop in time: (31) raises the semi-major axis for
//! Delta3, (32) then lowers the eccentricity until it is below the cut-off value, and the
//! orbit is circular at whatever radius the vehicle has reached then. Every error of the
//! ascent's energy (thrust, Isp, masses, drag: the state at the stage-3 ignition) and of the
//! stage-3 motor itself so reaches the orbit: 1000 dispersed runs gave a perigee 1-sigma of
//! 25 km. Law 2 replaces Delta3, (31) and (32) by a guidance that aims at the circular orbit
//! of radius r_T = R_e + `target_altitude` directly; the yaw stays (34)-(35).
//!
//! Relation by relation (r, v: the inertial position and velocity, the plant's
//! `position_eci`, `velocity_eci`; a_T the thrust acceleration, its `axial_acceleration`):
//!
//! - (L1) state of the radial channel: r = |r|, v_r = v . r / r, the angular momentum
//!   h = |r x v|, the horizontal speed v_h = h / r, and the net downward acceleration
//!   g_n = mu / r^2 - v_h^2 / r (gravity less the centrifugal term of the horizontal motion).
//! - (L2) target: r_T, v_r = 0, h_T = sqrt(mu r_T) (the circular speed v_T = sqrt(mu / r_T)).
//! - (L3) velocity to be gained: horizontal dv_h = (h_T - h) / ((r + r_T) / 2), radial
//!   dv_r = -v_r + g_n t_go / 2 (what the thrust must add to cancel v_r and to carry the
//!   net weight, which falls from g_n to 0 at the circular speed, over the time to go),
//!   dv = sqrt(dv_h^2 + dv_r^2).
//! - (L4) time to go from the rocket equation: t_go = tau (1 - exp(-dv / c)), tau = c / a_T,
//!   with the exhaust velocity c measured in flight: for a constant thrust and mass flow
//!   1 / a_T = m / F falls linearly at the rate 1 / c, so c = (t - t_0) / (1/a_T(t_0) - 1/a_T(t))
//!   from the first powered sample t_0 of the law on (until 1 s of burn: t_go = dv / a_T).
//!   (L3) and (L4) are solved together by [`TIME_TO_GO_ITERATIONS`] fixed-point passes.
//! - (L5) radial acceleration to command (the radial state (r, v_r) reaches (r_T, 0) at t_go
//!   with an acceleration linear in time, the solution of least integral square):
//!   A = 6 (r_T - r) / t_go^2 - 4 v_r / t_go.
//! - (L6) the thrust's elevation above the local horizontal (the geographic pitch of (33)):
//!   sin(delta_1) = (A + g_n) / a_T, bounded by `max_injection_pitch`.
//! - (L7) terminal part: once t_go < `terminal_time_to_go` (3 s) the elevation of the
//!   previous sample is held (the 1/t_go terms of (L5) grow without bound at the cut-off;
//!   the guidance's phase 7 in this law). Over the last 1 s instead of 3 s the stage still
//!   turned at 0.5 deg/s at the cut-off; over 10 s the radial speed drifted to -2.8 m/s
//!   (a 5 km apogee - perigee).
//! - (L9) attitude loop: in phases 6 and 7 the incidence and sideslip feedback of (29) is
//!   weighted by `injection_sideslip_gain_scale` (0): in vacuum alpha and beta* are the
//!   angles to the Earth-relative velocity, and the incidence term held the pitch 0.8 deg
//!   off the elevation of (L6)-(L7) (law 1 keeps its incidence feedback).
//! - (L8) cut-off when the specific orbital energy v^2/2 - mu/r reaches the target's
//!   -mu / (2 r_T) (the semi-major axis reaches r_T), or when stage 3 is out.
//!
//! The yaw of (34)-(35) heads along the inertial track angle, computed here from r and v
//! ([`inertial_track_angle_eci`]): law 2 needs no launch site or azimuth parameters.

use nalgebra::Vector3;

use crate::environment::constants::{EARTH_EQUATORIAL_RADIUS_M, EARTH_GM_M3_S2};

/// Fixed-point passes of (L3)-(L4): each one's t_go feeds the next one's gravity term; the
/// third changes t_go by less than 0.1 s in the reference mission.
pub const TIME_TO_GO_ITERATIONS: usize = 3;

/// Burn time after which the exhaust velocity of (L4) is taken from the measured
/// acceleration [s] (before: constant acceleration).
pub const EXHAUST_VELOCITY_BASELINE_S: f64 = 1.0;

/// What law 2 reads at a sample (the plant's outputs of the same names).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Navigation {
    /// Inertial position [m] (`position_eci.*`; z the Earth's axis).
    pub position_eci_m: Vector3<f64>,
    /// Inertial velocity [m/s] (`velocity_eci.*`).
    pub velocity_eci_m_s: Vector3<f64>,
    /// Non-gravitational acceleration along the body axis [m/s^2] (`axial_acceleration`):
    /// the thrust acceleration in vacuum.
    pub axial_acceleration_m_s2: f64,
}

/// The radial-channel state (L1) and the target (L2) of one sample.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RadialState {
    pub radius_m: f64,
    pub radial_velocity_m_s: f64,
    pub angular_momentum_m2_s: f64,
    /// g_n = mu / r^2 - v_h^2 / r [m/s^2].
    pub net_gravity_m_s2: f64,
    /// Specific orbital energy v^2 / 2 - mu / r [J/kg].
    pub energy_j_kg: f64,
}

impl RadialState {
    /// (L1) from the inertial position and velocity.
    pub fn of(n: &Navigation) -> RadialState {
        let mu = EARTH_GM_M3_S2;
        let (r_vec, v_vec) = (n.position_eci_m, n.velocity_eci_m_s);
        let r = r_vec.norm();
        let h = r_vec.cross(&v_vec).norm();
        let v_h = h / r;
        RadialState {
            radius_m: r,
            radial_velocity_m_s: v_vec.dot(&r_vec) / r,
            angular_momentum_m2_s: h,
            net_gravity_m_s2: mu / (r * r) - v_h * v_h / r,
            energy_j_kg: 0.5 * v_vec.norm_squared() - mu / r,
        }
    }
}

/// The target circular orbit's radius r_T = R_e + `target_altitude` [m].
pub fn target_radius_m(target_altitude_m: f64) -> f64 {
    EARTH_EQUATORIAL_RADIUS_M + target_altitude_m
}

/// (L8): whether the energy has reached that of the target orbit (semi-major axis r_T).
pub fn energy_reached(s: &RadialState, target_radius_m: f64) -> bool {
    s.energy_j_kg >= -EARTH_GM_M3_S2 / (2.0 * target_radius_m)
}

/// (L3)-(L4): the time to go [s] to the target orbit, for a thrust acceleration `a_t` and,
/// when measured, the exhaust velocity `c` [m/s].
pub fn time_to_go_s(s: &RadialState, target_radius_m: f64, a_t: f64, c: Option<f64>) -> f64 {
    let h_t = (EARTH_GM_M3_S2 * target_radius_m).sqrt();
    let dv_h = (h_t - s.angular_momentum_m2_s) / (0.5 * (s.radius_m + target_radius_m));
    let burn = |dv: f64| match c {
        Some(c) => c / a_t * (1.0 - (-dv / c).exp()),
        None => dv / a_t,
    };
    let mut t_go = burn(dv_h.abs());
    for _ in 0..TIME_TO_GO_ITERATIONS {
        let dv_r = -s.radial_velocity_m_s + 0.5 * s.net_gravity_m_s2 * t_go;
        t_go = burn(dv_h.hypot(dv_r));
    }
    t_go
}

/// (L5)-(L6): the thrust's elevation above the local horizontal [rad] that brings
/// (r, v_r) to (r_T, 0) in `t_go_s`, bounded by +-`max_pitch_rad`.
pub fn elevation_rad(s: &RadialState, target_radius_m: f64, a_t: f64, t_go_s: f64, max_pitch_rad: f64) -> f64 {
    let t = t_go_s;
    let a_cmd = 6.0 * (target_radius_m - s.radius_m) / (t * t) - 4.0 * s.radial_velocity_m_s / t;
    let sin = ((a_cmd + s.net_gravity_m_s2) / a_t).clamp(-1.0, 1.0);
    sin.asin().clamp(-max_pitch_rad, max_pitch_rad)
}

/// The exhaust velocity of (L4) from the burn's first powered sample `(t_0, 1 / a_T(t_0))`
/// and the present one; `None` before [`EXHAUST_VELOCITY_BASELINE_S`] of burn or when the
/// acceleration did not grow (no mass flow seen).
pub fn exhaust_velocity_m_s(start: (f64, f64), t_s: f64, a_t: f64) -> Option<f64> {
    let (t0, inv_a0) = start;
    let dt = t_s - t0;
    let d_inv = inv_a0 - 1.0 / a_t;
    (dt >= EXHAUST_VELOCITY_BASELINE_S && d_inv > 0.0).then(|| dt / d_inv)
}

/// The track angle of the inertial velocity (positive from north towards west, as chi) at
/// the position r: the heading of v's horizontal part in the local north and east
/// directions (east = z x r / |z x r|, north = r/|r| x east; z the Earth's axis).
pub fn inertial_track_angle_eci(position_eci_m: &Vector3<f64>, velocity_eci_m_s: &Vector3<f64>) -> f64 {
    let up = position_eci_m.normalize();
    let east = Vector3::z().cross(&up).normalize();
    let north = up.cross(&east);
    (-velocity_eci_m_s.dot(&east)).atan2(velocity_eci_m_s.dot(&north))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn circular(radius_m: f64, speed_factor: f64, radial_m_s: f64) -> Navigation {
        let v = (EARTH_GM_M3_S2 / radius_m).sqrt() * speed_factor;
        Navigation {
            position_eci_m: Vector3::new(radius_m, 0.0, 0.0),
            velocity_eci_m_s: Vector3::new(radial_m_s, v * 0.2, v * (1.0f64 - 0.04).sqrt()),
            axial_acceleration_m_s2: 10.0,
        }
    }

    /// (L1), (L2), (L8) on a circular orbit: no net weight, the target's energy exactly.
    #[test]
    fn a_circular_orbit_at_the_target_radius_is_the_target() {
        let r_t = target_radius_m(500e3);
        let s = RadialState::of(&circular(r_t, 1.0, 0.0));
        assert!(s.net_gravity_m_s2.abs() < 1e-12, "{}", s.net_gravity_m_s2);
        assert!(s.radial_velocity_m_s.abs() < 1e-9);
        assert!(energy_reached(&s, r_t * (1.0 - 1e-12)) && !energy_reached(&s, r_t * (1.0 + 1e-9)));
        // No velocity to gain: no time to go, whatever the acceleration.
        assert!(time_to_go_s(&s, r_t, 10.0, Some(3000.0)).abs() < 1e-6);
    }

    /// (L3)-(L4): on the target radius with 100 m/s of horizontal speed missing and no
    /// radial motion or net weight to speak of, t_go is the rocket equation's burn time of
    /// 100 m/s (constant acceleration without c).
    #[test]
    fn the_time_to_go_is_the_rocket_equations_burn_time() {
        let r_t = target_radius_m(500e3);
        let v_t = (EARTH_GM_M3_S2 / r_t).sqrt();
        let s = RadialState::of(&circular(r_t, 1.0 - 100.0 / v_t, 0.0));
        let (a_t, c) = (10.0, 3000.0);
        // The net weight of the missing speed: g_n = (v_T^2 - v_h^2) / r, 0.22 m/s^2.
        let g_n = s.net_gravity_m_s2;
        assert!((g_n - (v_t * v_t - (v_t - 100.0).powi(2)) / r_t).abs() < 1e-9);
        let t_go = time_to_go_s(&s, r_t, a_t, Some(c));
        let dv = 100f64.hypot(0.5 * g_n * t_go);
        assert!((t_go - c / a_t * (1.0 - (-dv / c).exp())).abs() < 0.01, "{t_go}");
        assert!((time_to_go_s(&s, r_t, a_t, None) - 100f64.hypot(0.5 * g_n * 10.0) / a_t).abs() < 0.01);
    }

    /// (L3)-(L4) with a climb: the radial speed to cancel is -v_r plus the net weight's
    /// 0.5 g_n t_go, and t_go is the fixed point of t = burn(hypot(dv_h, -v_r + 0.5 g_n t)),
    /// here found by bisection (the fixed-point passes converge by a factor of about
    /// 0.5 g_n / a_T per pass).
    #[test]
    fn the_time_to_go_cancels_the_climb_and_the_net_weight() {
        let r_t = target_radius_m(500e3);
        let v_t = (EARTH_GM_M3_S2 / r_t).sqrt();
        let s = RadialState::of(&circular(r_t, 1.0 - 100.0 / v_t, 30.0));
        assert!((s.radial_velocity_m_s - 30.0).abs() < 1e-9);
        let g_n = (v_t * v_t - (v_t - 100.0).powi(2)) / r_t;
        assert!((s.net_gravity_m_s2 - g_n).abs() < 1e-9);
        let a_t = 10.0;
        for c in [None, Some(3000.0)] {
            let burn = |dv: f64| c.map_or(dv / a_t, |c| c / a_t * (1.0 - (-dv / c).exp()));
            let f = |t: f64| t - burn(100f64.hypot(-30.0 + 0.5 * g_n * t));
            let (mut lo, mut hi) = (0.0, 100.0);
            for _ in 0..200 {
                let mid = 0.5 * (lo + hi);
                if f(mid) > 0.0 {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            let got = time_to_go_s(&s, r_t, a_t, c);
            assert!((got - lo).abs() < 1e-6, "{c:?}: {got} vs {lo}");
        }
    }

    /// (L5)-(L6) against hand values: 1 km below the target, no radial speed, t_go 100 s:
    /// A = 6000 / 1e4 = 0.6 m/s^2; with the net weight sin(delta_1) = (0.6 + g_n) / a_T.
    /// A climb of 20 m/s instead: A = -0.8 m/s^2. The bound holds the elevation.
    #[test]
    fn the_elevation_follows_the_radial_command() {
        let r_t = target_radius_m(500e3);
        let s = RadialState::of(&circular(r_t - 1000.0, 1.0, 0.0));
        let g = s.net_gravity_m_s2;
        let got = elevation_rad(&s, r_t, 10.0, 100.0, 1.5);
        assert!((got.sin() - (0.6 + g) / 10.0).abs() < 1e-12, "{got}");
        let s = RadialState::of(&circular(r_t, 1.0, 20.0));
        let got = elevation_rad(&s, r_t, 10.0, 100.0, 1.5);
        assert!((got.sin() - (-0.8 + s.net_gravity_m_s2) / 10.0).abs() < 1e-12, "{got}");
        assert_eq!(elevation_rad(&s, r_t, 0.1, 1.0, 0.3), -0.3);
    }

    /// The exhaust velocity from two accelerations of a constant-thrust burn: F = 1600 N,
    /// c = 3040 m/s, 350 kg at t = 0: a(t) = F / (350 - F t / c).
    #[test]
    fn the_exhaust_velocity_is_measured_from_the_acceleration() {
        let (f, c, m0) = (1600.0, 3040.0, 350.0);
        let a = |t: f64| f / (m0 - f * t / c);
        let start = (10.0, 1.0 / a(0.0));
        assert_eq!(exhaust_velocity_m_s(start, 10.5, a(0.5)), None, "below the baseline");
        let got = exhaust_velocity_m_s(start, 110.0, a(100.0)).unwrap();
        assert!((got - c).abs() < 1e-6, "{got}");
        assert_eq!(exhaust_velocity_m_s(start, 110.0, a(0.0)), None, "no mass flow");
    }

    /// The inertial track angle of a velocity due north, due west and north-east, at a few
    /// positions.
    #[test]
    fn the_inertial_track_angle_is_the_heading_of_the_horizontal_velocity() {
        for (lat, lon) in [(0.0f64, 0.0f64), (30.0, 100.0), (-60.0, -20.0)] {
            let (lat, lon) = (lat.to_radians(), lon.to_radians());
            let up = Vector3::new(lat.cos() * lon.cos(), lat.cos() * lon.sin(), lat.sin());
            let east = Vector3::new(-lon.sin(), lon.cos(), 0.0);
            let north = up.cross(&east);
            let r = up * 6.9e6;
            let chi = |v: Vector3<f64>| inertial_track_angle_eci(&r, &(v + up * 300.0)).to_degrees();
            assert!(chi(north * 7e3).abs() < 1e-9);
            assert!((chi(-east * 7e3) - 90.0).abs() < 1e-9);
            assert!((chi((north + east) * 5e3) + 45.0).abs() < 1e-9);
        }
    }
}
