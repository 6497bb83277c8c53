//! Actuators, relation (36): first-order lags with a saturated command.
//!
//! `d(delta)/dt = (sat(u) - delta) / tau` per channel, where `sat` clamps the **command**
//! to `+-limit`. The limit is the deflection limit: a deflection that starts within the
//! limits moves towards a point within them and never leaves them.
//!
//! Channels (see conventions.md): roll `l` (RCS equivalent deflection, dimensionless),
//! yaw `m` (TVC deflection delta_m about body y, moment M), pitch `n` (TVC deflection
//! delta_n about body z, moment N).

use serde::{Deserialize, Serialize};

/// Actuator time constants and limits.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Actuators {
    /// Roll (RCS) time constant tau_dl \[s\].
    pub tau_roll_s: f64,
    /// Yaw TVC time constant tau_dm \[s\].
    pub tau_yaw_s: f64,
    /// Pitch TVC time constant tau_dn \[s\].
    pub tau_pitch_s: f64,
    /// Limit of the equivalent roll deflection delta_l (dimensionless; the full RCS moment
    /// T_r d at 1).
    pub roll_limit: f64,
    /// Yaw TVC deflection limit \[rad\].
    pub yaw_limit_rad: f64,
    /// Pitch TVC deflection limit \[rad\].
    pub pitch_limit_rad: f64,
}

/// Default TVC deflection limit: 6 deg \[rad\] (a typical solid-motor flexible-joint range).
pub const DEFAULT_TVC_LIMIT_RAD: f64 = 0.10472;

impl Actuators {
    /// Defaults: the paper's `tau = 0.1 s` on every channel (section V), TVC limits 6 deg
    /// (0.10472 rad), roll limit 1 (full RCS moment).
    pub fn reference() -> Self {
        Self {
            tau_roll_s: 0.1,
            tau_yaw_s: 0.1,
            tau_pitch_s: 0.1,
            roll_limit: 1.0,
            yaw_limit_rad: DEFAULT_TVC_LIMIT_RAD,
            pitch_limit_rad: DEFAULT_TVC_LIMIT_RAD,
        }
    }

    /// Relation (36): the deflection rates for deflections `d` and commands `u`
    /// (each command clamped to its channel's limit first).
    pub fn rates(&self, d: &Deflections, u: &Commands) -> Deflections {
        let sat = |x: f64, lim: f64| x.clamp(-lim, lim);
        Deflections {
            roll: (sat(u.u_l, self.roll_limit) - d.roll) / self.tau_roll_s,
            yaw_m_rad: (sat(u.u_m, self.yaw_limit_rad) - d.yaw_m_rad) / self.tau_yaw_s,
            pitch_n_rad: (sat(u.u_n, self.pitch_limit_rad) - d.pitch_n_rad) / self.tau_pitch_s,
        }
    }
}

impl Default for Actuators {
    fn default() -> Self {
        Self::reference()
    }
}

/// Actuator states (or their rates, as returned by [`Actuators::rates`]).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Deflections {
    /// Equivalent roll deflection delta_l (dimensionless).
    pub roll: f64,
    /// Yaw TVC deflection delta_m \[rad\].
    pub yaw_m_rad: f64,
    /// Pitch TVC deflection delta_n \[rad\].
    pub pitch_n_rad: f64,
}

/// Actuator commands u_l, u_m, u_n (relation 26), same units as [`Deflections`].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Commands {
    pub u_l: f64,
    pub u_m: f64,
    pub u_n: f64,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn linear_rates_within_limits() {
        let a = Actuators::reference();
        let d = Deflections { roll: 0.1, yaw_m_rad: 0.01, pitch_n_rad: -0.02 };
        let u = Commands { u_l: 0.5, u_m: 0.05, u_n: 0.03 };
        let r = a.rates(&d, &u);
        assert!((r.roll - 4.0).abs() < 1e-12);
        assert!((r.yaw_m_rad - 0.4).abs() < 1e-12);
        assert!((r.pitch_n_rad - 0.5).abs() < 1e-12);
    }

    #[test]
    fn saturated_command() {
        let a = Actuators { tau_roll_s: 0.2, tau_yaw_s: 0.1, tau_pitch_s: 0.05, ..Actuators::reference() };
        let d = Deflections { roll: 0.2, yaw_m_rad: 0.05, pitch_n_rad: -0.03 };
        let u = Commands { u_l: 10.0 * a.roll_limit, u_m: 10.0 * a.yaw_limit_rad, u_n: -10.0 * a.pitch_limit_rad };
        let r = a.rates(&d, &u);
        assert!((r.roll - (1.0 - 0.2) / 0.2).abs() < 1e-12);
        assert!((r.yaw_m_rad - (0.10472 - 0.05) / 0.1).abs() < 1e-12);
        assert!((r.pitch_n_rad - (-0.10472 + 0.03) / 0.05).abs() < 1e-12);
        // At the limit with a saturated command the deflection stays put.
        let at = Deflections { roll: 1.0, yaw_m_rad: 0.10472, pitch_n_rad: -0.10472 };
        assert_eq!(a.rates(&at, &u), Deflections { roll: 0.0, yaw_m_rad: 0.0, pitch_n_rad: 0.0 });
    }
}
