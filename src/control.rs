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

use crate::frames::wrap_pi;
use crate::frames::{GeographicAngles, StartAngles};
use crate::guidance::DesiredAngles;
use crate::validation::InvalidParameter;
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
    pub fn validate(&self) -> Result<(), InvalidParameter> {
        for (name, v) in self.named() {
            if !v.is_finite() || v < 0.0 {
                return Err(InvalidParameter::new(name, format!("must be finite and non-negative (got {v})")));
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
    /// Body rates q_d, r_d that realise the rate of the desired angles (the pitch-over
    /// ramp), subtracted in the rate signals: u_q = k_q (q - q_d), u_r = k_r (r - r_d).
    /// Zero in every phase whose desired angles are constant, where the signals are exactly
    /// the paper's (26).
    pub desired_q_rad_s: f64,
    pub desired_r_rad_s: f64,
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
        u_q: g.k_q * (l.q_rad_s - l.desired_q_rad_s),
        u_r: g.k_r * (l.r_rad_s - l.desired_r_rad_s),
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
    let s =
        signals(g, a.roll_phi_g_rad - d.roll_rad, a.pitch_theta_g_rad - d.pitch_rad, a.yaw_psi_g_rad - d.yaw_rad, l);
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

#[cfg(test)]
mod tests {
    use super::*;

    fn gains() -> Gains {
        Gains {
            k_roll: 2.0,
            k_pitch: 3.0,
            k_yaw: 5.0,
            k_p: 7.0,
            k_q: 11.0,
            k_r: 13.0,
            k_alpha: 17.0,
            k_beta: 19.0,
            k_delta_n: 23.0,
            k_delta_m: 29.0,
        }
    }

    fn loop_inputs() -> LoopInputs {
        LoopInputs {
            p_rad_s: 0.01,
            q_rad_s: -0.02,
            r_rad_s: 0.03,
            alpha_rad: 0.004,
            beta_rad: -0.005,
            deflections: Deflections { roll: 0.1, yaw_m_rad: 0.002, pitch_n_rad: -0.003 },
            desired_q_rad_s: 0.0,
            desired_r_rad_s: 0.0,
        }
    }

    #[test]
    fn named_lists_every_gain_under_its_fmu_variable() {
        let want = [
            ("control.k_roll", 2.0),
            ("control.k_pitch", 3.0),
            ("control.k_yaw", 5.0),
            ("control.k_p", 7.0),
            ("control.k_q", 11.0),
            ("control.k_r", 13.0),
            ("control.k_alpha", 17.0),
            ("control.k_beta", 19.0),
            ("control.k_delta_n", 23.0),
            ("control.k_delta_m", 29.0),
        ];
        assert_eq!(gains().named(), want);
    }

    #[test]
    fn validate_refuses_a_negative_or_non_finite_gain_by_name_and_accepts_zero() {
        assert_eq!(gains().validate(), Ok(()));
        let zero = Gains {
            k_roll: 0.0,
            k_pitch: 0.0,
            k_yaw: 0.0,
            k_p: 0.0,
            k_q: 0.0,
            k_r: 0.0,
            k_alpha: 0.0,
            k_beta: 0.0,
            k_delta_n: 0.0,
            k_delta_m: 0.0,
        };
        assert_eq!(zero.validate(), Ok(()));
        let setters: [fn(&mut Gains, f64); 10] = [
            |g, v| g.k_roll = v,
            |g, v| g.k_pitch = v,
            |g, v| g.k_yaw = v,
            |g, v| g.k_p = v,
            |g, v| g.k_q = v,
            |g, v| g.k_r = v,
            |g, v| g.k_alpha = v,
            |g, v| g.k_beta = v,
            |g, v| g.k_delta_n = v,
            |g, v| g.k_delta_m = v,
        ];
        for (i, set) in setters.iter().enumerate() {
            for bad in [-1e-9, f64::NAN, f64::INFINITY] {
                let mut g = gains();
                set(&mut g, bad);
                let e = g.validate().expect_err("a bad gain must be refused");
                assert_eq!(e.variable, gains().named()[i].0, "gain {i} = {bad}: {e:?}");
            }
        }
    }

    #[test]
    fn relation_27_by_hand_with_zero_roll_and_yaw() {
        let g = gains();
        let l = loop_inputs();
        let a = StartAngles { roll_phi_rad: 0.0, yaw_psi_rad: 0.0, pitch_theta_rad: 1.0 };
        let d = DesiredAngles { roll_rad: 0.0, yaw_rad: 0.0, pitch_rad: 0.9 };
        let u = ascending_law(&g, &a, &d, &l);
        // u_l = -k_phi*0 - k_p p + u_theta sin(0)
        assert!((u.u_l - (-7.0 * 0.01)).abs() < 1e-15);
        // u_m = -u_psi - 0 - k_q q - k_beta beta - k_dm delta_m
        assert!((u.u_m - (-11.0 * -0.02 - 19.0 * -0.005 - 29.0 * 0.002)).abs() < 1e-15);
        // u_n = 0 - k_theta (theta - theta_d) - k_r r - k_alpha alpha - k_dn delta_n
        assert!((u.u_n - (-3.0 * 0.1 - 13.0 * 0.03 - 17.0 * 0.004 - 23.0 * -0.003)).abs() < 1e-14);
    }

    #[test]
    fn relation_27_by_hand_with_roll_and_yaw() {
        let g = gains();
        let l = LoopInputs { deflections: Deflections::default(), ..loop_inputs() };
        let (phi, psi, theta) = (0.3f64, -0.2f64, 0.7f64);
        let a = StartAngles { roll_phi_rad: phi, yaw_psi_rad: psi, pitch_theta_rad: theta };
        let d = DesiredAngles { roll_rad: 0.1, yaw_rad: 0.05, pitch_rad: 0.6 };
        let (ur, up, uy) = (2.0 * (phi - 0.1), 3.0 * (theta - 0.6), 5.0 * (psi - 0.05));
        let u = ascending_law(&g, &a, &d, &l);
        let ul = -ur - 7.0 * 0.01 + up * psi.sin();
        let um = -uy * phi.cos() - up * phi.sin() * psi.cos() - 11.0 * -0.02 - 19.0 * -0.005;
        let un = uy * phi.sin() - up * phi.cos() * psi.cos() - 13.0 * 0.03 - 17.0 * 0.004;
        assert!((u.u_l - ul).abs() < 1e-14 && (u.u_m - um).abs() < 1e-14 && (u.u_n - un).abs() < 1e-14, "{u:?}");
    }

    #[test]
    fn relation_29_by_hand() {
        let g = gains();
        // With the deflection feedback (k_dm delta_m = 29 * 0.002, k_dn delta_n = 23 * -0.003)
        // and a desired roll.
        let l = loop_inputs();
        let (phi, psi, theta) = (-0.1f64, 0.4f64, 0.2f64);
        let a = GeographicAngles { roll_phi_g_rad: phi, yaw_psi_g_rad: psi, pitch_theta_g_rad: theta };
        let d = DesiredAngles { roll_rad: 0.05, yaw_rad: 0.3, pitch_rad: 0.25 };
        let (ur, up, uy) = (2.0 * (phi - 0.05), 3.0 * (theta - 0.25), 5.0 * (psi - 0.3));
        let u = injection_law(&g, &a, &d, &l);
        let ul = -ur - 7.0 * 0.01 + uy * theta.sin();
        let um = -uy * phi.cos() * theta.cos() - up * phi.sin() - 11.0 * -0.02 - 19.0 * -0.005 - 29.0 * 0.002;
        let un = uy * phi.sin() * theta.cos() - up * phi.cos() - 13.0 * 0.03 - 17.0 * 0.004 - 23.0 * -0.003;
        assert!((u.u_l - ul).abs() < 1e-14 && (u.u_m - um).abs() < 1e-14 && (u.u_n - un).abs() < 1e-14, "{u:?}");
    }

    #[test]
    fn the_rate_feed_forward_subtracts_the_desired_rates() {
        let g = gains();
        let l = LoopInputs { desired_q_rad_s: 0.005, desired_r_rad_s: -0.11, ..loop_inputs() };
        let s = signals(&g, 0.0, 0.0, 0.0, &l);
        assert!((s.u_q - 11.0 * (-0.02 - 0.005)).abs() < 1e-15);
        assert!((s.u_r - 13.0 * (0.03 + 0.11)).abs() < 1e-15);
    }

    #[test]
    fn signs_drive_the_errors_to_zero() {
        // Pitch too high -> negative u_n (negative delta_n gives a negative pitch moment).
        let g = gains();
        let zero = LoopInputs::default();
        let a = StartAngles { pitch_theta_rad: 1.0, ..Default::default() };
        let d = DesiredAngles { pitch_rad: 0.9, ..Default::default() };
        assert!(ascending_law(&g, &a, &d, &zero).u_n < 0.0);
        // Yaw too large -> negative u_m (negative delta_m gives a negative yaw moment M).
        let a = StartAngles { yaw_psi_rad: 0.1, ..Default::default() };
        assert!(ascending_law(&g, &a, &DesiredAngles::default(), &zero).u_m < 0.0);
        // Roll only: u_l = -k_phi (phi - phi_d) - k_p p, no nozzle command.
        let u = roll_only_law(&g, 0.2, 0.05, -0.01);
        assert!((u.u_l - (-2.0 * 0.15 + 7.0 * 0.01)).abs() < 1e-15);
        assert_eq!((u.u_m, u.u_n), (0.0, 0.0));
        // Angle errors are wrapped: 359 deg of roll is -1 deg.
        let u = roll_only_law(&g, 359f64.to_radians(), 0.0, 0.0);
        assert!((u.u_l - 2.0 * 1f64.to_radians()).abs() < 1e-12);
    }
}
