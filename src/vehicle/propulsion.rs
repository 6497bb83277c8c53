//! Main-engine thrust, TVC and roll RCS: relations (11)-(12).
//!
//! A stage's vacuum thrust comes from its [`ThrustPoint`] table (piecewise linear in time,
//! jumps allowed, see [`super::tables`]). The thrust of a stage is **zero before its first
//! row and from its last row's time on** ([`Outside::Zero`]); a table may also end with an
//! explicit row of zero thrust at burnout, which changes nothing. The delivered thrust is
//! `T = T_vac - p_ambient A_exit` while the stage burns, and never negative
//! ([`thrust_n`]).

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use super::tables::{piece, LinearPiece, Outside, ThrustPoint};

/// Standard gravity for the specific impulse [m/s^2].
pub const G0_M_S2: f64 = 9.80665;

/// One stage's engine.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Stage {
    /// Name, used in messages.
    pub name: String,
    /// Vacuum thrust against time since lift-off (zero outside the table's span).
    pub thrust_table: Vec<ThrustPoint>,
    /// Nozzle exit area A_e [m^2] (ambient-pressure thrust loss p_a A_e).
    pub nozzle_exit_area_m2: f64,
    /// Nozzle exit (thrust application point), distance from the nose \[m\].
    pub nozzle_exit_from_nose_m: f64,
    /// Loaded (usable plus residual) propellant \[kg\].
    pub propellant_kg: f64,
    /// Vacuum specific impulse \[s\] (mass flow = T_vac / (Isp g0)).
    pub isp_vac_s: f64,
}

impl Stage {
    fn times(&self) -> Vec<f64> {
        self.thrust_table.iter().map(|p| p.t_s).collect()
    }

    /// The vacuum thrust piece valid from the segment start `t_seg` (see [`super::tables`]).
    pub fn thrust_piece(&self, t_seg: f64) -> LinearPiece {
        let v: Vec<f64> = self.thrust_table.iter().map(|p| p.thrust_vac_n).collect();
        piece(&self.times(), &v, t_seg, Outside::Zero)
    }

    /// Right-continuous vacuum thrust at `t_s` \[N\].
    pub fn thrust_vac_n(&self, t_s: f64) -> f64 {
        self.thrust_piece(t_s).value
    }

    /// Time span `[first row, last row]` of the thrust table (None if empty).
    pub fn burn_span_s(&self) -> Option<(f64, f64)> {
        Some((self.thrust_table.first()?.t_s, self.thrust_table.last()?.t_s))
    }

    /// Propellant burned over the whole table, `integral T_vac / (Isp g0) dt` \[kg\]; the
    /// trapezoid rule is exact for the linear segments (jumps have zero width).
    pub fn burned_propellant_kg(&self) -> f64 {
        let impulse: f64 = self
            .thrust_table
            .windows(2)
            .map(|w| 0.5 * (w[0].thrust_vac_n + w[1].thrust_vac_n) * (w[1].t_s - w[0].t_s))
            .sum();
        impulse / (self.isp_vac_s * G0_M_S2)
    }
}

impl Stage {
    /// Propellant burned from the start of the table up to `t_s`,
    /// `integral T_vac / (Isp g0) dt` \[kg\] (exact for the linear segments).
    pub fn burned_propellant_until_kg(&self, t_s: f64) -> f64 {
        let mut impulse = 0.0;
        for w in self.thrust_table.windows(2) {
            let (a, b) = (&w[0], &w[1]);
            if t_s <= a.t_s || b.t_s <= a.t_s {
                if t_s <= a.t_s {
                    break;
                }
                continue;
            }
            let tb = t_s.min(b.t_s);
            let slope = (b.thrust_vac_n - a.thrust_vac_n) / (b.t_s - a.t_s);
            let fb = a.thrust_vac_n + slope * (tb - a.t_s);
            impulse += 0.5 * (a.thrust_vac_n + fb) * (tb - a.t_s);
        }
        impulse / (self.isp_vac_s * G0_M_S2)
    }
}

/// Delivered main-engine thrust `T = T_vac - p_ambient A_exit` \[N\] while the stage burns
/// (`thrust_vac_n > 0`), else 0. If the ambient pressure would make it negative (an
/// over-expanded nozzle at very low vacuum thrust) it returns 0: the engine does not pull
/// the vehicle backwards.
pub fn thrust_n(thrust_vac_n: f64, ambient_pressure_pa: f64, exit_area_m2: f64) -> f64 {
    if thrust_vac_n > 0.0 {
        (thrust_vac_n - ambient_pressure_pa * exit_area_m2).max(0.0)
    } else {
        0.0
    }
}

/// Roll reaction control system: the roll moment is `L = thrust_n arm_m delta_l`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RollRcs {
    /// RCS thrust T_r \[N\].
    pub thrust_n: f64,
    /// Moment arm d \[m\].
    pub arm_m: f64,
}

impl RollRcs {
    /// Default: 20 N at a 0.4 m arm (the body radius), i.e. at most 8 N m with
    /// `|delta_l| <= 1`. Assumed (the paper gives no RCS data): it spins up stage 3
    /// (A = 9-24 kg m^2) at 0.3-0.9 rad/s^2 and the full stack (A = 526) at 0.015 rad/s^2.
    pub fn reference() -> Self {
        Self { thrust_n: 20.0, arm_m: 0.4 }
    }
}

impl Default for RollRcs {
    fn default() -> Self {
        Self::reference()
    }
}

/// Thrust force and moment in body axes, relations (11)-(12) exactly (no small angles):
///
/// ```text
/// X = T cos(dm) cos(dn),  Y = -T cos(dm) sin(dn),  Z = T sin(dm)
/// L = T_r d dl,           M = -x_T Z,              N = x_T Y
/// ```
///
/// `x_thrust_body_m` is the body x-coordinate of the nozzle relative to the centre of mass
/// (`x_cg - x_nozzle_from_nose`, negative); `M` and `N` are then exactly the components of
/// `r x F` with `r = [x_T, 0, 0]`. `delta_l` is the equivalent roll deflection
/// (dimensionless, already limited by the actuator). The RCS moment does not depend on
/// the main-engine thrust. Returns `(force_body_n, moment_body_n_m)`.
pub fn thrust_loads(
    thrust_n: f64,
    delta_m_rad: f64,
    delta_n_rad: f64,
    x_thrust_body_m: f64,
    rcs: &RollRcs,
    delta_l: f64,
) -> (Vector3<f64>, Vector3<f64>) {
    let (sm, cm) = delta_m_rad.sin_cos();
    let (sn, cn) = delta_n_rad.sin_cos();
    let x = thrust_n * cm * cn;
    let y = -thrust_n * cm * sn;
    let z = thrust_n * sm;
    let force = Vector3::new(x, y, z);
    let moment = Vector3::new(rcs.thrust_n * rcs.arm_m * delta_l, -x_thrust_body_m * z, x_thrust_body_m * y);
    (force, moment)
}

#[cfg(test)]
mod tests {
    use super::*;

    const DEG: f64 = std::f64::consts::PI / 180.0;

    #[test]
    fn thrust_with_ambient_pressure() {
        // Stage 1 at sea level: 223.7 kN - 101325 Pa * 0.20 m^2 = 203 435 N.
        assert!((thrust_n(223_700.0, 101_325.0, 0.20) - 203_435.0).abs() < 1e-6);
        assert_eq!(thrust_n(223_700.0, 0.0, 0.20), 223_700.0);
        assert_eq!(thrust_n(0.0, 101_325.0, 0.20), 0.0);
        assert_eq!(thrust_n(1_000.0, 101_325.0, 0.20), 0.0); // would be negative
    }

    #[test]
    fn exact_thrust_loads_at_three_degrees() {
        let rcs = RollRcs::reference();
        let (t, xt) = (100_000.0, -4.6);
        let d = 3.0 * DEG;
        // Pitch: positive delta_n, nozzle behind the CG -> -Y force, positive N.
        let (f, m) = thrust_loads(t, 0.0, d, xt, &rcs, 0.0);
        assert!((f.x - t * d.cos()).abs() < 1e-9);
        assert!((f.y + t * d.sin()).abs() < 1e-9);
        assert_eq!(f.z, 0.0);
        assert!((m.z - xt * (-t * d.sin())).abs() < 1e-9);
        assert!(m.z > 0.0 && (m.z - 24_074.54).abs() < 0.01, "N = {}", m.z);
        assert_eq!((m.x, m.y), (0.0, 0.0));
        // Yaw: positive delta_m -> +Z force; M = -x_T Z, positive with the nozzle behind.
        let (f, m) = thrust_loads(t, d, 0.0, xt, &rcs, 0.0);
        assert!((f.z - t * d.sin()).abs() < 1e-9);
        assert!((m.y + xt * t * d.sin()).abs() < 1e-9);
        assert!(m.y > 0.0);
        // Both deflections: exact products, not small angles.
        let (f, m) = thrust_loads(t, d, 2.0 * d, xt, &rcs, 0.5);
        assert!((f.x - t * d.cos() * (2.0 * d).cos()).abs() < 1e-9);
        assert!((f.y + t * d.cos() * (2.0 * d).sin()).abs() < 1e-9);
        assert!((m.z - xt * f.y).abs() < 1e-9 && (m.y + xt * f.z).abs() < 1e-9);
        assert!((m.x - 4.0).abs() < 1e-12); // 20 N * 0.4 m * 0.5
                                            // r x F identity.
        let r = Vector3::new(xt, 0.0, 0.0);
        let rf = r.cross(&f);
        assert!((rf.y - m.y).abs() < 1e-9 && (rf.z - m.z).abs() < 1e-9);
    }

    #[test]
    fn burned_propellant_trapezoid() {
        let s = Stage {
            name: "s".into(),
            thrust_table: vec![
                ThrustPoint { t_s: 0.0, thrust_vac_n: 0.0 },
                ThrustPoint { t_s: 10.0, thrust_vac_n: 1000.0 },
                ThrustPoint { t_s: 10.0, thrust_vac_n: 500.0 },
                ThrustPoint { t_s: 20.0, thrust_vac_n: 500.0 },
            ],
            nozzle_exit_area_m2: 0.0,
            nozzle_exit_from_nose_m: 1.0,
            propellant_kg: 10.0,
            isp_vac_s: 100.0,
        };
        let expected = (5_000.0 + 5_000.0) / (100.0 * G0_M_S2);
        assert!((s.burned_propellant_kg() - expected).abs() < 1e-12);
        assert_eq!(s.thrust_vac_n(-1.0), 0.0);
        assert_eq!(s.thrust_vac_n(5.0), 500.0);
        assert_eq!(s.thrust_vac_n(10.0), 500.0);
        assert_eq!(s.thrust_piece(5.0).at(10.0), 1000.0);
        assert_eq!(s.thrust_piece(15.0).at(20.0), 500.0);
        assert_eq!(s.thrust_vac_n(20.0), 0.0);
        assert_eq!(s.burn_span_s(), Some((0.0, 20.0)));
    }

    /// The propellant burned up to t, by hand on a table that ramps 0 -> 1000 N over
    /// 0-10 s, jumps to 500 N at 10 s, holds 500 N to 20 s and ramps down to 300 N at 30 s
    /// (with a zero-width row pair at -2 s before the start, so that windows are skipped):
    /// impulse(5 s) = 250 N * 5 s = 1250 N s (the mean of 0 and 500 N), impulse(10 s) =
    /// 5000 N s, impulse(15 s) = 5000 + 500 * 5 = 7500 N s, impulse(20 s) = 10 000 N s,
    /// impulse(25 s) = 10 000 + (500 + 400) / 2 * 5 = 12 250 N s, impulse(t >= 30 s) =
    /// 14 000 N s; 0 before the table. Mass = impulse / (Isp g0), Isp = 100 s.
    #[test]
    fn burned_propellant_until_t_by_hand() {
        let s = Stage {
            name: "s".into(),
            thrust_table: vec![
                ThrustPoint { t_s: -2.0, thrust_vac_n: 0.0 },
                ThrustPoint { t_s: -2.0, thrust_vac_n: 0.0 },
                ThrustPoint { t_s: 0.0, thrust_vac_n: 0.0 },
                ThrustPoint { t_s: 10.0, thrust_vac_n: 1000.0 },
                ThrustPoint { t_s: 10.0, thrust_vac_n: 500.0 },
                ThrustPoint { t_s: 20.0, thrust_vac_n: 500.0 },
                ThrustPoint { t_s: 30.0, thrust_vac_n: 300.0 },
            ],
            nozzle_exit_area_m2: 0.0,
            nozzle_exit_from_nose_m: 1.0,
            propellant_kg: 10.0,
            isp_vac_s: 100.0,
        };
        let per_n_s = 1.0 / (100.0 * G0_M_S2);
        for (t, impulse_n_s) in [
            (-5.0, 0.0),
            (-2.0, 0.0),
            (0.0, 0.0),
            (5.0, 1250.0),
            (10.0, 5000.0),
            (15.0, 7500.0),
            (20.0, 10_000.0),
            (25.0, 12_250.0),
            (30.0, 14_000.0),
            (99.0, 14_000.0),
        ] {
            let got = s.burned_propellant_until_kg(t);
            // The impulses are sums of integers (exact); the division by Isp g0 rounds: 2 ulps.
            assert!((got - impulse_n_s * per_n_s).abs() <= 2.0 * f64::EPSILON * impulse_n_s * per_n_s, "t {t}: {got}");
        }
        assert_eq!(s.burned_propellant_until_kg(99.0), s.burned_propellant_kg());
    }
}
