//! Attitude control: the command signals of relation (26) and the command laws (27)
//! (start-frame angles, ascending phases) and (29) (geographic angles, injection phases).
//!
//! Channels (see `vehicle::propulsion`): u_l drives the roll RCS deflection delta_l, u_m the
//! yaw-channel nozzle deflection delta_m (moment M about body y, rate q), u_n the
//! pitch-channel deflection delta_n (moment N about body z, rate r). The printed yaw law
//! ends in `- u_delta_n`; by symmetry with the pitch law the yaw channel's own deflection
//! signal `u_delta_m` is meant, and that is what is used.
//!
//! Units: angles in rad, rates in rad/s, commands in the units of the deflections they
//! drive (rad for the nozzle, the dimensionless RCS level for roll). The gains are in
//! rad/rad and rad/(rad/s).

use crate::frames::{GeographicAngles, StartAngles};
use crate::guidance::{wrap_pi, DesiredAngles};
use crate::vehicle::actuators::{Commands, Deflections};

/// The gains k_u of relation (26).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gains {
    pub k_roll: f64,
    pub k_pitch: f64,
    pub k_yaw: f64,
    pub k_p: f64,
    pub k_q: f64,
    pub k_r: f64,
    pub k_alpha: f64,
    pub k_beta: f64,
    /// Deflection feedback of the pitch channel, k_u^{delta n}.
    pub k_delta_n: f64,
    /// Deflection feedback of the yaw channel, k_u^{delta m}.
    pub k_delta_m: f64,
}

impl Gains {
    /// Validation: every gain finite and non-negative (a negative gain would turn a
    /// feedback into a positive one). The error names the FMU variable.
    pub fn validate(&self) -> Result<(), String> {
        for (name, v) in self.named() {
            if !v.is_finite() || v < 0.0 {
                return Err(format!("{name}: must be finite and non-negative (got {v})"));
            }
        }
        Ok(())
    }

    /// The gains with their FMU variable names.
    pub fn named(&self) -> [(&'static str, f64); 10] {
        [
            ("control.k_roll", self.k_roll),
            ("control.k_pitch", self.k_pitch),
            ("control.k_yaw", self.k_yaw),
            ("control.k_p", self.k_p),
            ("control.k_q", self.k_q),
            ("control.k_r", self.k_r),
            ("control.k_alpha", self.k_alpha),
            ("control.k_beta", self.k_beta),
            ("control.k_delta_n", self.k_delta_n),
            ("control.k_delta_m", self.k_delta_m),
        ]
    }
}

/// What the laws read besides the attitude: rates, aerodynamic angles, deflections.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LoopInputs {
    /// p, q, r [rad/s].
    pub p_rad_s: f64,
    pub q_rad_s: f64,
    pub r_rad_s: f64,
    pub alpha_rad: f64,
    pub beta_rad: f64,
    pub deflections: Deflections,
}

/// The command signals of relation (26) for given angle errors.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Signals {
    pub u_roll: f64,
    pub u_pitch: f64,
    pub u_yaw: f64,
    pub u_p: f64,
    pub u_q: f64,
    pub u_r: f64,
    pub u_alpha: f64,
    pub u_beta: f64,
    pub u_delta_n: f64,
    pub u_delta_m: f64,
}

/// Relation (26) with the errors of relation (28)/(30): `angle - desired`, wrapped to
/// (-pi, pi].
pub fn signals(g: &Gains, roll_err: f64, pitch_err: f64, yaw_err: f64, l: &LoopInputs) -> Signals {
    Signals {
        u_roll: g.k_roll * wrap_pi(roll_err),
        u_pitch: g.k_pitch * wrap_pi(pitch_err),
        u_yaw: g.k_yaw * wrap_pi(yaw_err),
        u_p: g.k_p * l.p_rad_s,
        u_q: g.k_q * l.q_rad_s,
        u_r: g.k_r * l.r_rad_s,
        u_alpha: g.k_alpha * l.alpha_rad,
        u_beta: g.k_beta * l.beta_rad,
        u_delta_n: g.k_delta_n * l.deflections.pitch_n_rad,
        u_delta_m: g.k_delta_m * l.deflections.yaw_m_rad,
    }
}

/// Relation (27): ascending phases, start-frame 3-2-1 angles.
pub fn ascending_law(g: &Gains, a: &StartAngles, d: &DesiredAngles, l: &LoopInputs) -> Commands {
    let s = signals(g, a.roll_phi_rad - d.roll_rad, a.pitch_theta_rad - d.pitch_rad, a.yaw_psi_rad - d.yaw_rad, l);
    let (sphi, cphi) = a.roll_phi_rad.sin_cos();
    let (spsi, cpsi) = a.yaw_psi_rad.sin_cos();
    Commands {
        u_l: -s.u_roll - s.u_p + s.u_pitch * spsi,
        u_m: -s.u_yaw * cphi - s.u_pitch * sphi * cpsi - s.u_q - s.u_beta - s.u_delta_m,
        u_n: s.u_yaw * sphi - s.u_pitch * cphi * cpsi - s.u_r - s.u_alpha - s.u_delta_n,
    }
}

/// Relation (29): injection phases, geographic 2-3-1 angles.
pub fn injection_law(g: &Gains, a: &GeographicAngles, d: &DesiredAngles, l: &LoopInputs) -> Commands {
    let s = signals(g, a.roll_phi_g_rad - d.roll_rad, a.pitch_theta_g_rad - d.pitch_rad, a.yaw_psi_g_rad - d.yaw_rad, l);
    let (sphi, cphi) = a.roll_phi_g_rad.sin_cos();
    let (sth, cth) = a.pitch_theta_g_rad.sin_cos();
    Commands {
        u_l: -s.u_roll - s.u_p + s.u_yaw * sth,
        u_m: -s.u_yaw * cphi * cth - s.u_pitch * sphi - s.u_q - s.u_beta - s.u_delta_m,
        u_n: s.u_yaw * sphi * cth - s.u_pitch * cphi - s.u_r - s.u_alpha - s.u_delta_n,
    }
}

/// Roll channel alone (coasts): u_l = -u_phi - u_p, no nozzle command.
pub fn roll_only_law(g: &Gains, roll_rad: f64, desired_roll_rad: f64, p_rad_s: f64) -> Commands {
    Commands { u_l: -g.k_roll * wrap_pi(roll_rad - desired_roll_rad) - g.k_p * p_rad_s, u_m: 0.0, u_n: 0.0 }
}
