//! Guidance: the flight phases of the paper's section III and Fig. 4 as a state machine,
//! and the desired attitude angles of each phase.
//!
//! | index | phase | angle set | desired angles |
//! | --- | --- | --- | --- |
//! | 1 | vertical flight, to t1 | start (3-2-1) | theta_d = theta_0, psi_d = phi_d = 0 |
//! | 2 | pitch-over, t1 to t2 | start | theta_d linear from theta_0 to theta_1 |
//! | 3 | constant pitch, Delta1 | start | theta_d = theta_1 |
//! | 4 | gravity turn | start | theta_d = theta - alpha (zero incidence), psi_d = 0 |
//! | 5 | coast (no thrust) | start, roll only | roll channel only, by the RCS |
//! | 6 | semi-major-axis raise, Delta3 | geographic (2-3-1) | theta_d = delta_1 of (31), psi_d of (34)-(35) |
//! | 7 | circularisation | geographic | theta_d = delta_1 of (32), psi_d of (34)-(35) |
//! | 8 | end of mission (cut-off) | geographic, roll rate only | roll-rate damping by the RCS |
//!
//! The paper's own phase index `ic` counts the coast inside the gravity turn, so its phases
//! 5 and 6 are phases 6 and 7 here.
//!
//! Switching: the ascending phases switch on time; a coast is any time without thrust in
//! the ascent; the injection starts Delta2 after the end of the stage-2 burn (which must
//! match the vehicle's stage-3 ignition); circularisation follows Delta3 later; the
//! mission ends when the eccentricity falls below the cut-off value, when it starts to
//! grow again (by [`CUTOFF_RISE_ECCENTRICITY`]) after having fallen below
//! [`CUTOFF_WINDOW_ECCENTRICITY`] (the minimum was passed: near a circular orbit the
//! optimal direction of (32) turns quickly with the eccentric anomaly and the burn would
//! only pump the eccentricity up again), or when stage 3 runs out.
//!
//! Relation (34) as printed, `psi_d = delta_2 cos chi`, leaves out the rotation by the
//! track angle chi that the text just before it describes ("through a simple rotation
//! along y_g with the track angle chi we can overlap the orbital frame with the
//! geographic frame"); here `psi_d = chi + delta_2 cos chi`: the thrust heads along the
//! track, turned out of the plane by delta_2 (whose effect on the inclination changes sign
//! between a north-going and a south-going track, hence cos chi).
//!
//! Bumpless transfer: when the angle set or the law changes, the error of each angle at
//! the switch is carried as an offset on the desired angle that fades linearly to zero
//! over `blend_time_s`, so that the command signals do not jump.

use crate::frames::{wrap_pi, GeographicAngles, StartAngles};
use crate::validation::InvalidParameter;

/// The end-of-mission test arms once the eccentricity is below this in the circularisation.
pub const CUTOFF_WINDOW_ECCENTRICITY: f64 = 0.05;
/// Rise of the eccentricity above its minimum that ends the circularisation.
pub const CUTOFF_RISE_ECCENTRICITY: f64 = 2e-5;

/// Guidance phase index (the `guidance.phase` output).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
#[repr(i32)]
pub enum Phase {
    Vertical = 1,
    PitchOver = 2,
    ConstantPitch = 3,
    GravityTurn = 4,
    Coast = 5,
    RaiseSemiMajorAxis = 6,
    Circularisation = 7,
    EndOfMission = 8,
}

impl Phase {
    pub fn index(self) -> i32 {
        self as i32
    }
    pub fn from_index(i: i32) -> Option<Phase> {
        use Phase::*;
        [Vertical, PitchOver, ConstantPitch, GravityTurn, Coast, RaiseSemiMajorAxis, Circularisation, EndOfMission]
            .into_iter()
            .find(|p| p.index() == i)
    }
    pub fn name(self) -> &'static str {
        match self {
            Phase::Vertical => "vertical flight",
            Phase::PitchOver => "pitch-over",
            Phase::ConstantPitch => "constant pitch",
            Phase::GravityTurn => "gravity turn",
            Phase::Coast => "coast",
            Phase::RaiseSemiMajorAxis => "semi-major-axis raise",
            Phase::Circularisation => "circularisation",
            Phase::EndOfMission => "end of mission",
        }
    }
}

/// Which attitude angles the command law of the phase uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LawKind {
    /// Relation (27) on the start-frame angles.
    Ascending,
    /// Relation (29) on the geographic angles.
    Injection,
    /// Roll channel only (coasts, after cut-off), on the start-frame roll in the ascent and
    /// the geographic roll after the injection began.
    RollOnlyStart,
    RollOnlyGeographic,
}

impl LawKind {
    /// The angle set the law's desired angles are in: 1 start frame (27), 2 geographic (29)
    /// (the controller FMU's `guidance.angle_set`, the record's `angle_set`).
    pub fn angle_set(self) -> i32 {
        match self {
            LawKind::Injection | LawKind::RollOnlyGeographic => 2,
            LawKind::Ascending | LawKind::RollOnlyStart => 1,
        }
    }
}

/// Phase times, angles and switching criteria (all FMU parameters).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GuidanceParams {
    /// End of the vertical flight t1 [s].
    pub t1_s: f64,
    /// End of the pitch-over t2 [s].
    pub t2_s: f64,
    /// Start-frame pitch at lift-off theta_0 [rad].
    pub theta0_rad: f64,
    /// Pitch reached at the end of the pitch-over theta_1 [rad].
    pub theta1_rad: f64,
    /// Duration of the constant-pitch flight Delta1 [s].
    pub delta1_s: f64,
    /// Coast between the end of the stage-2 burn and the injection Delta2 [s].
    pub delta2_s: f64,
    /// Duration of the semi-major-axis raise Delta3 [s].
    pub delta3_s: f64,
    /// Desired start-frame yaw in the ascending phases psi_d [rad].
    pub yaw_ascent_rad: f64,
    /// Desired roll (both angle sets) phi_d [rad].
    pub roll_rad: f64,
    /// Inclination feedback gain k3 of relation (35) [rad/rad].
    pub k3: f64,
    /// Target inclination i_d [rad].
    pub target_inclination_rad: f64,
    /// Cut-off when the eccentricity falls below this.
    pub cutoff_eccentricity: f64,
    /// Thrust below which the vehicle is taken to coast [N].
    pub coast_thrust_threshold_n: f64,
    /// Fade time of the bumpless-transfer offsets [s].
    pub blend_time_s: f64,
    /// Bound on the in-plane injection angle delta_1 of (31)-(32) [rad] (see the module docs).
    pub max_injection_pitch_rad: f64,
    /// Factor on the incidence and sideslip gains k_alpha, k_beta of the command law during
    /// the pitch-over. The manoeuvre itself creates the incidence (the velocity lags the
    /// turning body by 10-14 deg), and the full incidence feedback would hold the pitch
    /// back from its ramp by about k_alpha alpha / k_theta; the other phases use 1.
    pub pitch_over_incidence_gain_scale: f64,
}

impl Default for GuidanceParams {
    fn default() -> Self {
        GuidanceParams {
            t1_s: 2.0,
            t2_s: 7.0,
            theta0_rad: 90f64.to_radians(),
            theta1_rad: 58f64.to_radians(),
            delta1_s: 10.0,
            delta2_s: 91.7,
            delta3_s: 172.9,
            yaw_ascent_rad: 0.0,
            roll_rad: 0.0,
            k3: 20.0,
            target_inclination_rad: 80f64.to_radians(),
            cutoff_eccentricity: 3e-4,
            coast_thrust_threshold_n: 1.0,
            blend_time_s: 5.0,
            max_injection_pitch_rad: 90f64.to_radians(),
            pitch_over_incidence_gain_scale: 0.6,
        }
    }
}

impl GuidanceParams {
    /// Checks the parameters; the error names the parameter (as its FMU variable).
    pub fn validate(&self) -> Result<(), InvalidParameter> {
        let all = [
            ("guidance.t1", self.t1_s),
            ("guidance.t2", self.t2_s),
            ("guidance.theta0", self.theta0_rad),
            ("guidance.theta1", self.theta1_rad),
            ("guidance.delta1", self.delta1_s),
            ("guidance.delta2", self.delta2_s),
            ("guidance.delta3", self.delta3_s),
            ("guidance.yaw_ascent", self.yaw_ascent_rad),
            ("guidance.roll", self.roll_rad),
            ("guidance.k3", self.k3),
            ("guidance.target_inclination", self.target_inclination_rad),
            ("guidance.cutoff_eccentricity", self.cutoff_eccentricity),
            ("guidance.coast_thrust_threshold", self.coast_thrust_threshold_n),
            ("guidance.blend_time", self.blend_time_s),
            ("guidance.max_injection_pitch", self.max_injection_pitch_rad),
            ("guidance.pitch_over_incidence_gain_scale", self.pitch_over_incidence_gain_scale),
        ];
        for (name, v) in all {
            if !v.is_finite() {
                return Err(InvalidParameter::new(name, format!("must be finite (got {v})")));
            }
        }
        if self.t1_s < 0.0 {
            return Err(InvalidParameter::new("guidance.t1", format!("must not be negative (got {})", self.t1_s)));
        }
        if self.t2_s <= self.t1_s {
            return Err(InvalidParameter::new("guidance.t2", format!("must be after guidance.t1 = {} s (got {})", self.t1_s, self.t2_s)));
        }
        for (name, v) in [("guidance.delta1", self.delta1_s), ("guidance.delta2", self.delta2_s), ("guidance.delta3", self.delta3_s)] {
            if v < 0.0 {
                return Err(InvalidParameter::new(name, format!("must not be negative (got {v})")));
            }
        }
        for (name, v) in [("guidance.theta0", self.theta0_rad), ("guidance.theta1", self.theta1_rad)] {
            if !(0.0..=std::f64::consts::FRAC_PI_2 + 1e-12).contains(&v) {
                return Err(InvalidParameter::new(name, format!("must be within [0, 90] deg (got {} deg)", v.to_degrees())));
            }
        }
        if !(0.0..=std::f64::consts::PI).contains(&self.target_inclination_rad) {
            return Err(InvalidParameter::new("guidance.target_inclination", format!(
                "must be within [0, 180] deg (got {} deg)",
                self.target_inclination_rad.to_degrees()
            )));
        }
        if self.k3 < 0.0 {
            return Err(InvalidParameter::new("guidance.k3", format!("must not be negative (got {})", self.k3)));
        }
        if !(self.cutoff_eccentricity > 0.0 && self.cutoff_eccentricity < 1.0) {
            return Err(InvalidParameter::new("guidance.cutoff_eccentricity", format!("must be in (0, 1) (got {})", self.cutoff_eccentricity)));
        }
        if self.coast_thrust_threshold_n < 0.0 {
            return Err(InvalidParameter::new("guidance.coast_thrust_threshold", format!("must not be negative (got {})", self.coast_thrust_threshold_n)));
        }
        if !(self.max_injection_pitch_rad > 0.0 && self.max_injection_pitch_rad <= std::f64::consts::FRAC_PI_2) {
            return Err(InvalidParameter::new("guidance.max_injection_pitch", format!(
                "must be in (0, 90] deg (got {} deg)",
                self.max_injection_pitch_rad.to_degrees()
            )));
        }
        if self.pitch_over_incidence_gain_scale < 0.0 {
            return Err(InvalidParameter::new("guidance.pitch_over_incidence_gain_scale", format!(
                "must not be negative (got {})",
                self.pitch_over_incidence_gain_scale
            )));
        }
        if self.blend_time_s < 0.0 {
            return Err(InvalidParameter::new("guidance.blend_time", format!("must not be negative (got {})", self.blend_time_s)));
        }
        Ok(())
    }
}

/// What guidance reads at a sample (the controller FMU's inputs).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct GuidanceInputs {
    pub time_s: f64,
    pub start: StartAngles,
    pub geographic: GeographicAngles,
    pub alpha_rad: f64,
    pub beta_rad: f64,
    /// Track angle chi [rad].
    pub track_chi_rad: f64,
    pub eccentricity: f64,
    pub inclination_rad: f64,
    /// Eccentric anomaly [rad] (the psi of relations (31)-(32)).
    pub eccentric_anomaly_rad: f64,
    pub thrust_n: f64,
    pub stage: i32,
}

/// The desired angles of one angle set: roll, yaw, pitch [rad].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DesiredAngles {
    pub roll_rad: f64,
    pub yaw_rad: f64,
    pub pitch_rad: f64,
}

/// What guidance decides at a sample.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GuidanceOutput {
    pub phase: Phase,
    pub law: LawKind,
    /// Desired angles in the law's angle set, bumpless offsets included.
    pub desired: DesiredAngles,
    /// Rate of the desired start-frame pitch [rad/s]: the slope of the pitch-over ramp in
    /// phase 2, zero in every other phase.
    pub desired_pitch_rate_rad_s: f64,
    /// Factor on the incidence and sideslip gains in this phase
    /// ([`GuidanceParams::pitch_over_incidence_gain_scale`] in the pitch-over, else 1).
    pub incidence_gain_scale: f64,
    /// Command the main-engine cut-off.
    pub cut_off: bool,
}

/// Relation (31): optimal in-plane thrust direction to raise the semi-major axis, as the
/// angle above the local horizontal: delta_1 = atan(e sin E / zeta), zeta = sqrt(1 - e^2).
pub fn delta1_raise_semi_major_axis(eccentricity: f64, eccentric_anomaly_rad: f64) -> f64 {
    let zeta = (1.0 - eccentricity * eccentricity).max(0.0).sqrt();
    (eccentricity * eccentric_anomaly_rad.sin()).atan2(zeta)
}

/// Relation (32): optimal in-plane thrust direction to decrease the eccentricity:
/// delta_1 = atan(e zeta sin E / (zeta^2 - f^2)), f = 1 - e cos E. The quadrant is chosen so
/// that the thrust points forwards (|delta_1| <= 90 deg), as the paper's arctan does.
pub fn delta1_decrease_eccentricity(eccentricity: f64, eccentric_anomaly_rad: f64) -> f64 {
    let e = eccentricity;
    let zeta2 = 1.0 - e * e;
    let f = 1.0 - e * eccentric_anomaly_rad.cos();
    let den = zeta2 - f * f;
    let num = e * zeta2.max(0.0).sqrt() * eccentric_anomaly_rad.sin();
    if den == 0.0 {
        return num.signum() * std::f64::consts::FRAC_PI_2;
    }
    (num / den).atan()
}

/// Relation (35): out-of-plane thrust angle from the inclination error.
pub fn delta2_inclination(k3: f64, inclination_rad: f64, target_inclination_rad: f64) -> f64 {
    -k3 * (inclination_rad - target_inclination_rad)
}

/// Relation (34) (read as described in the module docs): desired geographic pitch and yaw.
pub fn injection_desired_angles(delta1_rad: f64, delta2_rad: f64, track_chi_rad: f64, roll_rad: f64) -> DesiredAngles {
    DesiredAngles { roll_rad, yaw_rad: track_chi_rad + delta2_rad * track_chi_rad.cos(), pitch_rad: delta1_rad }
}

/// The guidance state machine.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Guidance {
    pub phase: Phase,
    /// End of the stage-2 burn, once seen [s].
    pub stage2_burnout_s: Option<f64>,
    /// Start of the injection (phase 6) [s].
    pub injection_start_s: Option<f64>,
    /// Whether stage-2 thrust has been seen.
    pub stage2_burning_seen: bool,
    /// Smallest eccentricity seen in the circularisation.
    pub min_eccentricity: f64,
    /// Bumpless-transfer offsets (roll, yaw, pitch) and when they were set.
    pub blend_offset: DesiredAngles,
    pub blend_start_s: f64,
    pub last_law: Option<LawKind>,
}

impl Default for Guidance {
    fn default() -> Self {
        Guidance {
            phase: Phase::Vertical,
            stage2_burnout_s: None,
            injection_start_s: None,
            stage2_burning_seen: false,
            min_eccentricity: f64::INFINITY,
            blend_offset: DesiredAngles::default(),
            blend_start_s: 0.0,
            last_law: None,
        }
    }
}

impl Guidance {
    /// Advances the phase machine with the inputs of one sample and returns the decision.
    pub fn update(&mut self, p: &GuidanceParams, m: &GuidanceInputs) -> GuidanceOutput {
        let t = m.time_s;
        let powered = m.thrust_n > p.coast_thrust_threshold_n;
        if m.stage == 2 && powered {
            self.stage2_burning_seen = true;
        }
        if self.stage2_burning_seen && self.stage2_burnout_s.is_none() && !powered {
            self.stage2_burnout_s = Some(t);
        }
        self.phase = self.next_phase(p, m, powered);

        let (law, target) = match self.phase {
            Phase::Vertical => (LawKind::Ascending, DesiredAngles { roll_rad: p.roll_rad, yaw_rad: p.yaw_ascent_rad, pitch_rad: p.theta0_rad }),
            Phase::PitchOver => {
                let f = ((t - p.t1_s) / (p.t2_s - p.t1_s)).clamp(0.0, 1.0);
                let pitch = p.theta0_rad + f * (p.theta1_rad - p.theta0_rad);
                (LawKind::Ascending, DesiredAngles { roll_rad: p.roll_rad, yaw_rad: p.yaw_ascent_rad, pitch_rad: pitch })
            }
            Phase::ConstantPitch => (LawKind::Ascending, DesiredAngles { roll_rad: p.roll_rad, yaw_rad: p.yaw_ascent_rad, pitch_rad: p.theta1_rad }),
            Phase::GravityTurn => (
                LawKind::Ascending,
                DesiredAngles { roll_rad: p.roll_rad, yaw_rad: p.yaw_ascent_rad, pitch_rad: m.start.pitch_theta_rad - m.alpha_rad },
            ),
            // Roll only: the pitch and yaw are not controlled; their "desired" values are the
            // measured ones (no error), which is also what the outputs then show.
            Phase::Coast => (
                LawKind::RollOnlyStart,
                DesiredAngles { roll_rad: p.roll_rad, yaw_rad: m.start.yaw_psi_rad, pitch_rad: m.start.pitch_theta_rad },
            ),
            Phase::RaiseSemiMajorAxis | Phase::Circularisation => {
                let d1 = if self.phase == Phase::RaiseSemiMajorAxis {
                    delta1_raise_semi_major_axis(m.eccentricity, m.eccentric_anomaly_rad)
                } else {
                    delta1_decrease_eccentricity(m.eccentricity, m.eccentric_anomaly_rad)
                };
                let d1 = d1.clamp(-p.max_injection_pitch_rad, p.max_injection_pitch_rad);
                let d2 = delta2_inclination(p.k3, m.inclination_rad, p.target_inclination_rad);
                (LawKind::Injection, injection_desired_angles(d1, d2, m.track_chi_rad, p.roll_rad))
            }
            Phase::EndOfMission => (
                LawKind::RollOnlyGeographic,
                DesiredAngles {
                    roll_rad: m.geographic.roll_phi_g_rad,
                    yaw_rad: m.geographic.yaw_psi_g_rad,
                    pitch_rad: m.geographic.pitch_theta_g_rad,
                },
            ),
        };

        // Bumpless transfer when the law changes: carry the error at the switch.
        if self.last_law != Some(law) {
            if self.last_law.is_some() {
                let actual = measured_angles(law, m);
                self.blend_offset = DesiredAngles {
                    roll_rad: wrap_pi(actual.roll_rad - target.roll_rad),
                    yaw_rad: wrap_pi(actual.yaw_rad - target.yaw_rad),
                    pitch_rad: wrap_pi(actual.pitch_rad - target.pitch_rad),
                };
                self.blend_start_s = t;
            }
            self.last_law = Some(law);
        }
        let fade = if p.blend_time_s > 0.0 { (1.0 - (t - self.blend_start_s) / p.blend_time_s).clamp(0.0, 1.0) } else { 0.0 };
        let desired = DesiredAngles {
            roll_rad: target.roll_rad + fade * self.blend_offset.roll_rad,
            yaw_rad: target.yaw_rad + fade * self.blend_offset.yaw_rad,
            pitch_rad: target.pitch_rad + fade * self.blend_offset.pitch_rad,
        };
        let desired_pitch_rate_rad_s =
            if self.phase == Phase::PitchOver { (p.theta1_rad - p.theta0_rad) / (p.t2_s - p.t1_s) } else { 0.0 };
        let incidence_gain_scale = if self.phase == Phase::PitchOver { p.pitch_over_incidence_gain_scale } else { 1.0 };
        GuidanceOutput {
            phase: self.phase,
            law,
            desired,
            desired_pitch_rate_rad_s,
            incidence_gain_scale,
            cut_off: self.phase == Phase::EndOfMission,
        }
    }

    fn next_phase(&mut self, p: &GuidanceParams, m: &GuidanceInputs, powered: bool) -> Phase {
        let t = m.time_s;
        match self.phase {
            Phase::EndOfMission => Phase::EndOfMission,
            Phase::Circularisation => {
                let e = m.eccentricity;
                let stage3_out = !powered;
                // The minimum has passed: e grew again after the burn brought it below the
                // window (the osculating e changes by ~3e-5 per 10 ms sample at the end of
                // the burn, far more than J2 moves it in that time).
                let rising = self.min_eccentricity < CUTOFF_WINDOW_ECCENTRICITY
                    && e > self.min_eccentricity + CUTOFF_RISE_ECCENTRICITY;
                self.min_eccentricity = self.min_eccentricity.min(e);
                if e < p.cutoff_eccentricity || stage3_out || rising {
                    Phase::EndOfMission
                } else {
                    Phase::Circularisation
                }
            }
            Phase::RaiseSemiMajorAxis => {
                let start = self.injection_start_s.unwrap_or(t);
                if t >= start + p.delta3_s {
                    Phase::Circularisation
                } else {
                    Phase::RaiseSemiMajorAxis
                }
            }
            _ => {
                if let Some(b2) = self.stage2_burnout_s {
                    if t >= b2 + p.delta2_s {
                        self.injection_start_s = Some(t);
                        return Phase::RaiseSemiMajorAxis;
                    }
                }
                if t < p.t1_s {
                    Phase::Vertical
                } else if t < p.t2_s {
                    Phase::PitchOver
                } else if !powered {
                    Phase::Coast
                } else if t < p.t2_s + p.delta1_s {
                    Phase::ConstantPitch
                } else {
                    Phase::GravityTurn
                }
            }
        }
    }
}

/// The measured angles of the law's angle set.
fn measured_angles(law: LawKind, m: &GuidanceInputs) -> DesiredAngles {
    match law {
        LawKind::Ascending | LawKind::RollOnlyStart => DesiredAngles {
            roll_rad: m.start.roll_phi_rad,
            yaw_rad: m.start.yaw_psi_rad,
            pitch_rad: m.start.pitch_theta_rad,
        },
        LawKind::Injection | LawKind::RollOnlyGeographic => DesiredAngles {
            roll_rad: m.geographic.roll_phi_g_rad,
            yaw_rad: m.geographic.yaw_psi_g_rad,
            pitch_rad: m.geographic.pitch_theta_g_rad,
        },
    }
}


#[cfg(test)]
mod tests {
    use super::*;

    fn deg(x: f64) -> f64 {
        x.to_radians()
    }

    fn inputs(t: f64, thrust: f64, stage: i32) -> GuidanceInputs {
        GuidanceInputs { time_s: t, thrust_n: thrust, stage, start: StartAngles { pitch_theta_rad: deg(90.0), ..Default::default() }, ..Default::default() }
    }

    #[test]
    fn the_incidence_gain_factor_applies_in_the_pitch_over_only() {
        let p = GuidanceParams { pitch_over_incidence_gain_scale: 0.25, ..GuidanceParams::default() };
        let mut g = Guidance::default();
        for (t, want) in [(1.0, 1.0), (2.5, 0.25), (6.99, 0.25), (7.0, 1.0), (30.0, 1.0)] {
            assert_eq!(g.update(&p, &inputs(t, 2e5, 1)).incidence_gain_scale, want, "t = {t}");
        }
        let bad = GuidanceParams { pitch_over_incidence_gain_scale: -0.1, ..GuidanceParams::default() };
        assert_eq!(bad.validate().unwrap_err().to_string(), "guidance.pitch_over_incidence_gain_scale: must not be negative (got -0.1)");
    }

    #[test]
    fn ascending_phases_switch_on_time_and_coast_without_thrust() {
        let p = GuidanceParams::default();
        let mut g = Guidance::default();
        let mut phase_at = |t: f64, thrust: f64, stage: i32| g.update(&p, &inputs(t, thrust, stage)).phase;
        assert_eq!(phase_at(0.0, 2e5, 1), Phase::Vertical);
        assert_eq!(phase_at(1.99, 2e5, 1), Phase::Vertical);
        assert_eq!(phase_at(2.0, 2e5, 1), Phase::PitchOver);
        assert_eq!(phase_at(6.99, 2e5, 1), Phase::PitchOver);
        assert_eq!(phase_at(7.0, 2e5, 1), Phase::ConstantPitch);
        assert_eq!(phase_at(16.99, 2e5, 1), Phase::ConstantPitch);
        assert_eq!(phase_at(17.0, 2e5, 1), Phase::GravityTurn);
        assert_eq!(phase_at(75.5, 0.0, 2), Phase::Coast);
        assert_eq!(phase_at(76.0, 5e4, 2), Phase::GravityTurn);
        assert_eq!(phase_at(141.5, 0.0, 2), Phase::Coast);
        assert_eq!(phase_at(200.0, 0.0, 3), Phase::Coast);
        // Injection Delta2 after the end of the stage-2 burn, raise for Delta3.
        assert_eq!(phase_at(141.5 + 91.69, 0.0, 3), Phase::Coast);
        assert_eq!(phase_at(141.5 + 91.7, 0.0, 3), Phase::RaiseSemiMajorAxis);
        assert_eq!(phase_at(300.0, 1500.0, 3), Phase::RaiseSemiMajorAxis);
        assert_eq!(phase_at(141.5 + 91.7 + 172.9, 1500.0, 3), Phase::Circularisation);
    }

    fn into_circularisation(p: &GuidanceParams) -> Guidance {
        let mut g = Guidance::default();
        g.update(p, &inputs(100.0, 5e4, 2));
        g.update(p, &inputs(141.5, 0.0, 2));
        g.update(p, &inputs(233.2, 1500.0, 3));
        assert_eq!(g.update(p, &inputs(406.1, 1500.0, 3)).phase, Phase::Circularisation);
        g
    }

    #[test]
    fn circularisation_ends_below_the_cutoff_eccentricity() {
        let p = GuidanceParams::default();
        let mut g = into_circularisation(&p);
        let mut m = inputs(500.0, 1500.0, 3);
        m.eccentricity = 0.01;
        assert_eq!(g.update(&p, &m).phase, Phase::Circularisation);
        m.eccentricity = 2.9e-4;
        let out = g.update(&p, &m);
        assert_eq!(out.phase, Phase::EndOfMission);
        assert!(out.cut_off);
        assert_eq!(out.law, LawKind::RollOnlyGeographic);
        // End of mission is final.
        m.eccentricity = 0.5;
        assert_eq!(g.update(&p, &m).phase, Phase::EndOfMission);
    }

    #[test]
    fn circularisation_ends_when_the_eccentricity_passes_its_minimum() {
        let p = GuidanceParams::default();
        let mut g = into_circularisation(&p);
        let mut m = inputs(500.0, 1500.0, 3);
        for e in [0.2, 0.06, 0.01, 0.004, 0.003] {
            m.eccentricity = e;
            assert_eq!(g.update(&p, &m).phase, Phase::Circularisation, "e = {e}");
        }
        m.eccentricity = 0.003 + 1e-5; // within the rise tolerance
        assert_eq!(g.update(&p, &m).phase, Phase::Circularisation);
        m.eccentricity = 0.003 + 3e-5;
        assert_eq!(g.update(&p, &m).phase, Phase::EndOfMission);
    }

    #[test]
    fn circularisation_ends_when_stage_3_runs_out() {
        let p = GuidanceParams::default();
        let mut g = into_circularisation(&p);
        let mut m = inputs(711.5, 0.0, 3);
        m.eccentricity = 0.02;
        assert_eq!(g.update(&p, &m).phase, Phase::EndOfMission);
    }

    #[test]
    fn desired_pitch_ramps_linearly_in_the_pitch_over() {
        let p = GuidanceParams::default();
        let mut g = Guidance::default();
        g.update(&p, &inputs(0.0, 2e5, 1));
        let out = g.update(&p, &inputs(4.5, 2e5, 1));
        // Halfway from 90 to 58 deg (the bumpless offset is zero within one law), at -6.4 deg/s.
        assert!((out.desired.pitch_rad.to_degrees() - 74.0).abs() < 1e-12);
        assert!((out.desired_pitch_rate_rad_s.to_degrees() + 6.4).abs() < 1e-12);
        let out = g.update(&p, &inputs(10.0, 2e5, 1));
        assert!((out.desired.pitch_rad.to_degrees() - 58.0).abs() < 1e-12);
        // Gravity turn: zero incidence, theta_d = theta - alpha.
        let mut m = inputs(30.0, 2e5, 1);
        m.start.pitch_theta_rad = deg(45.0);
        m.alpha_rad = deg(1.5);
        assert!((g.update(&p, &m).desired.pitch_rad.to_degrees() - 43.5).abs() < 1e-12);
    }

    #[test]
    fn relations_31_32_35_against_hand_values() {
        // (31): e = 0.5, E = 90 deg: atan(0.5 / sqrt(0.75)) = 30 deg (the flight-path angle).
        assert!((delta1_raise_semi_major_axis(0.5, deg(90.0)).to_degrees() - 30.0).abs() < 1e-12);
        assert_eq!(delta1_raise_semi_major_axis(0.3, 0.0), 0.0);
        // (32): e = 0.4, E = 90 deg: f = 1, zeta^2 - f^2 = -e^2, delta = atan(-zeta / e).
        let zeta = (1.0f64 - 0.16).sqrt();
        assert!((delta1_decrease_eccentricity(0.4, deg(90.0)) - (-zeta / 0.4).atan()).abs() < 1e-12);
        // Same as the Gauss-equation form tan(delta) = sin(nu) / (cos(nu) + cos(E)).
        for (e, big_e) in [(0.3f64, 2.5f64), (0.1, 2.9), (0.6, 1.9)] {
            let f = 1.0 - e * big_e.cos();
            let (sin_nu, cos_nu) = ((1.0 - e * e).sqrt() * big_e.sin() / f, (big_e.cos() - e) / f);
            let expected = (sin_nu / (cos_nu + big_e.cos())).atan();
            assert!((delta1_decrease_eccentricity(e, big_e) - expected).abs() < 1e-12, "e {e} E {big_e}");
        }
        // At apogee the circularisation thrust is horizontal.
        assert!(delta1_decrease_eccentricity(0.2, std::f64::consts::PI).abs() < 1e-12);
        // (35): k3 = 20, i = 81 deg, i_d = 80 deg: delta_2 = -20 deg.
        assert!((delta2_inclination(20.0, deg(81.0), deg(80.0)).to_degrees() + 20.0).abs() < 1e-12);
        // (34) as read here: psi_d = chi + delta_2 cos(chi).
        let d = injection_desired_angles(deg(3.0), deg(-2.0), deg(-7.0), 0.0);
        assert!((d.pitch_rad.to_degrees() - 3.0).abs() < 1e-12);
        assert!((d.yaw_rad - (deg(-7.0) + deg(-2.0) * deg(-7.0).cos())).abs() < 1e-15);
    }

    #[test]
    fn the_switch_of_angle_sets_is_bumpless() {
        let p = GuidanceParams::default();
        let mut g = Guidance::default();
        g.update(&p, &inputs(100.0, 5e4, 2));
        g.update(&p, &inputs(141.5, 0.0, 2));
        let mut m = inputs(233.2, 1500.0, 3);
        m.geographic = GeographicAngles { roll_phi_g_rad: deg(2.0), yaw_psi_g_rad: deg(-9.0), pitch_theta_g_rad: deg(12.0) };
        m.eccentricity = 0.6;
        m.eccentric_anomaly_rad = deg(150.0);
        m.track_chi_rad = deg(-6.0);
        m.inclination_rad = deg(80.4);
        let out = g.update(&p, &m);
        assert_eq!(out.law, LawKind::Injection);
        // At the switch the desired angles equal the measured ones: no error, no jump.
        assert!(wrap_pi(out.desired.pitch_rad - m.geographic.pitch_theta_g_rad).abs() < 1e-12);
        assert!(wrap_pi(out.desired.yaw_rad - m.geographic.yaw_psi_g_rad).abs() < 1e-12);
        assert!(wrap_pi(out.desired.roll_rad - m.geographic.roll_phi_g_rad).abs() < 1e-12);
        // The offset fades out over the blend time.
        m.time_s += p.blend_time_s;
        let out = g.update(&p, &m);
        let target = delta1_raise_semi_major_axis(0.6, deg(150.0));
        assert!((out.desired.pitch_rad - target).abs() < 1e-12);
    }

    #[test]
    fn parameters_are_validated_with_their_names() {
        let p = GuidanceParams { t2_s: 1.0, ..GuidanceParams::default() };
        assert!(p.validate().unwrap_err().to_string().starts_with("guidance.t2:"));
        let p = GuidanceParams { k3: f64::NAN, ..GuidanceParams::default() };
        assert!(p.validate().unwrap_err().to_string().starts_with("guidance.k3: must be finite"));
        let p = GuidanceParams { cutoff_eccentricity: 0.0, ..GuidanceParams::default() };
        assert!(p.validate().unwrap_err().to_string().starts_with("guidance.cutoff_eccentricity"));
        assert!(GuidanceParams::default().validate().is_ok());
    }
}
