//! The guidance-and-control unit: guidance ([`crate::guidance`]) picks the phase and the
//! desired angles, control ([`crate::control`]) turns the attitude errors into the actuator
//! commands with the law of the phase. It is sampled: at each sample it reads the
//! measurements and produces commands that are held until the next sample.
//!
//! Gains: one set of relation (26) gains for the ascending law (27) and one for the
//! injection law (29), each scaled per stage on the nozzle channels (a gain schedule: the
//! vehicle's thrust-vector authority T l / B changes by a factor of about 15 between the
//! stages, see the README's tuning notes); the roll channel is not scaled (the RCS does not
//! change).

use crate::control::{ascending_law, injection_law, roll_only_law, Gains, LoopInputs};
use nalgebra::Vector3;

use crate::frames::{GeographicAngles, StartAngles};
use crate::guidance::closed_loop::Navigation;
use crate::guidance::{
    DesiredAngles, Guidance, GuidanceInputs, GuidanceOutput, GuidanceParams, InjectionLaw, LawKind, Phase,
};
use crate::validation::InvalidParameter;
use crate::vehicle::actuators::{Commands, Deflections};

/// All controller parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ControllerParams {
    pub guidance: GuidanceParams,
    /// Gains of the ascending law (27).
    pub ascent_gains: Gains,
    /// Gains of the injection law (29).
    pub injection_gains: Gains,
    /// Per-stage factors on the nozzle-channel gains (k_pitch, k_yaw, k_q, k_r, k_alpha,
    /// k_beta), stages 1, 2, 3.
    pub stage_gain_scale: [f64; 3],
    /// Feed the desired pitch rate of the pitch-over forward into the rate signals
    /// (`control::LoopInputs`): without it the PD law (27) lags the 6.4 deg/s ramp by
    /// k_r / k_theta seconds (several degrees).
    pub pitch_rate_feed_forward: bool,
}

impl Default for ControllerParams {
    fn default() -> Self {
        ControllerParams {
            guidance: GuidanceParams::default(),
            ascent_gains: Gains { k_pitch: 3.0, k_yaw: 3.0, k_q: 0.6, k_r: 0.6, ..default_gains() },
            injection_gains: default_gains(),
            stage_gain_scale: [1.0, 0.15, 1.0],
            pitch_rate_feed_forward: true,
        }
    }
}

/// The project's default injection gains (rad/rad, rad/(rad/s)); the ascent gains are these
/// with a stiffer attitude loop (k_theta = k_psi = 3, k_q = k_r = 0.6). See the README for
/// how they were obtained from the printed ones.
pub fn default_gains() -> Gains {
    Gains {
        k_roll: 8.0,
        k_pitch: 1.4,
        k_yaw: 1.4,
        k_p: 4.0,
        k_q: 1.05,
        k_r: 1.05,
        k_alpha: 0.35,
        k_beta: 0.35,
        k_delta_n: 0.0,
        k_delta_m: 0.0,
    }
}

impl ControllerParams {
    /// Checks every parameter; the error names it as its FMU variable.
    pub fn validate(&self) -> Result<(), InvalidParameter> {
        self.guidance.validate()?;
        self.ascent_gains.validate().map_err(|e| e.renamed("control.", "control.ascent."))?;
        self.injection_gains.validate().map_err(|e| e.renamed("control.", "control.injection."))?;
        for (i, s) in self.stage_gain_scale.iter().enumerate() {
            if !s.is_finite() || *s < 0.0 {
                return Err(InvalidParameter::new(
                    format!("control.stage_gain_scale[{}]", i + 1),
                    format!("must be finite and non-negative (got {s})"),
                ));
            }
        }
        Ok(())
    }
}

/// What the controller reads at a sample (the plant's outputs of the same names).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ControllerInputs {
    pub time_s: f64,
    pub start: StartAngles,
    pub geographic: GeographicAngles,
    pub p_rad_s: f64,
    pub q_rad_s: f64,
    pub r_rad_s: f64,
    pub alpha_rad: f64,
    pub beta_rad: f64,
    pub deflections: Deflections,
    pub eccentricity: f64,
    pub inclination_rad: f64,
    pub eccentric_anomaly_rad: f64,
    pub track_chi_rad: f64,
    pub thrust_n: f64,
    pub stage: i32,
    /// Injection law 2's inputs (plant outputs `axial_acceleration`, `position_eci.*`,
    /// `velocity_eci.*`; law 1 does not read them).
    pub axial_acceleration_m_s2: f64,
    pub position_eci_m: Vector3<f64>,
    pub velocity_eci_m_s: Vector3<f64>,
}

/// The smallest inertial radius injection law 2 takes as a position [m]: half the Earth's
/// polar radius (an unconnected input reads 0).
pub const MIN_NAVIGATION_RADIUS_M: f64 = 3.0e6;

/// What the controller produces at a sample.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ControllerOutputs {
    pub commands: Commands,
    pub cut_off: bool,
    pub phase: Phase,
    pub law: LawKind,
    pub desired: DesiredAngles,
}

impl Default for ControllerOutputs {
    fn default() -> Self {
        ControllerOutputs {
            commands: Commands::default(),
            cut_off: false,
            phase: Phase::Vertical,
            law: LawKind::Ascending,
            desired: DesiredAngles { roll_rad: 0.0, yaw_rad: 0.0, pitch_rad: 90f64.to_radians() },
        }
    }
}

/// The sampled controller.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Controller {
    pub params: ControllerParams,
    pub guidance: Guidance,
    pub outputs: ControllerOutputs,
}

impl Controller {
    pub fn new(params: ControllerParams) -> Self {
        Controller { params, guidance: Guidance::default(), outputs: ControllerOutputs::default() }
    }

    /// [`Controller::try_sample`], the outputs in force unchanged when it is refused.
    pub fn sample(&mut self, m: &ControllerInputs) -> ControllerOutputs {
        self.try_sample(m).unwrap_or(self.outputs)
    }

    /// One sample: guidance, then the phase's command law. Injection law 2 refuses an
    /// inertial position below [`MIN_NAVIGATION_RADIUS_M`] (an unconnected input) or a
    /// non-finite navigation input, naming it; no sample is taken then.
    pub fn try_sample(&mut self, m: &ControllerInputs) -> Result<ControllerOutputs, InvalidParameter> {
        let navigation = match self.params.guidance.injection_law {
            InjectionLaw::TimedRaise => None,
            InjectionLaw::ClosedLoop => Some(navigation(m)?),
        };
        let p = &self.params;
        let g: GuidanceOutput = self.guidance.update(
            &p.guidance,
            &GuidanceInputs {
                time_s: m.time_s,
                start: m.start,
                geographic: m.geographic,
                alpha_rad: m.alpha_rad,
                beta_rad: m.beta_rad,
                track_chi_rad: m.track_chi_rad,
                eccentricity: m.eccentricity,
                inclination_rad: m.inclination_rad,
                eccentric_anomaly_rad: m.eccentric_anomaly_rad,
                thrust_n: m.thrust_n,
                stage: m.stage,
                previous_desired: self.outputs.desired,
                navigation,
            },
        );
        // Stages after the third fly with the third's factor (the FMU parameter
        // control.stage_gain_scale[3] says so); a stage below 1 is read as stage 1.
        let scale = p.stage_gain_scale[(m.stage.clamp(1, 3) - 1) as usize];
        // The body rates that turn the start-frame pitch at the desired rate (relation (13)
        // for the pitch alone: theta' = (sin(phi) q + cos(phi) r) / cos(psi)).
        let (sphi, cphi) = m.start.roll_phi_rad.sin_cos();
        let cpsi = m.start.yaw_psi_rad.cos();
        let feed_forward = if p.pitch_rate_feed_forward { g.desired_pitch_rate_rad_s } else { 0.0 };
        let loop_inputs = LoopInputs {
            p_rad_s: m.p_rad_s,
            q_rad_s: m.q_rad_s,
            r_rad_s: m.r_rad_s,
            alpha_rad: m.alpha_rad,
            beta_rad: m.beta_rad,
            deflections: m.deflections,
            desired_q_rad_s: feed_forward * cpsi * sphi,
            desired_r_rad_s: feed_forward * cpsi * cphi,
        };
        let commands = match g.law {
            LawKind::Ascending => {
                // The phase's weight on the incidence feedback (the pitch-over's own factor).
                let a = &p.ascent_gains;
                let k = g.incidence_gain_scale;
                let gains = Gains { k_alpha: a.k_alpha * k, k_beta: a.k_beta * k, ..*a };
                ascending_law(&scaled(&gains, scale), &m.start, &g.desired, &loop_inputs)
            }
            LawKind::Injection => {
                // The guidance's weights on the sideslip (and, law 2, incidence) feedback in
                // vacuum.
                let a = &p.injection_gains;
                let gains = Gains {
                    k_alpha: a.k_alpha * g.incidence_gain_scale,
                    k_beta: a.k_beta * g.sideslip_gain_scale,
                    ..*a
                };
                injection_law(&scaled(&gains, scale), &m.geographic, &g.desired, &loop_inputs)
            }
            LawKind::RollOnlyStart => {
                roll_only_law(&p.ascent_gains, m.start.roll_phi_rad, g.desired.roll_rad, m.p_rad_s)
            }
            // After the cut-off the orbit is reached: the RCS only damps the roll rate (the
            // geographic roll is not held, since the uncontrolled vehicle turns through the
            // vertical where the geographic angles are degenerate): a zero roll error, so
            // only k_p acts.
            LawKind::RollOnlyGeographic => roll_only_law(&p.injection_gains, 0.0, 0.0, m.p_rad_s),
        };
        self.outputs =
            ControllerOutputs { commands, cut_off: g.cut_off, phase: g.phase, law: g.law, desired: g.desired };
        Ok(self.outputs)
    }
}

/// Injection law 2's inputs, checked: each finite, the position at least
/// [`MIN_NAVIGATION_RADIUS_M`] from the Earth's centre; the error names the input.
fn navigation(m: &ControllerInputs) -> Result<Navigation, InvalidParameter> {
    let need = "injection law 2 (guidance.injection_law = 2) needs it";
    let named = [
        ("axial_acceleration", m.axial_acceleration_m_s2),
        ("position_eci.x", m.position_eci_m.x),
        ("position_eci.y", m.position_eci_m.y),
        ("position_eci.z", m.position_eci_m.z),
        ("velocity_eci.x", m.velocity_eci_m_s.x),
        ("velocity_eci.y", m.velocity_eci_m_s.y),
        ("velocity_eci.z", m.velocity_eci_m_s.z),
    ];
    for (name, v) in named {
        if !v.is_finite() {
            return Err(InvalidParameter::new(name, format!("must be finite (got {v}); {need}")));
        }
    }
    let r = m.position_eci_m.norm();
    if r < MIN_NAVIGATION_RADIUS_M {
        return Err(InvalidParameter::new(
            "position_eci",
            format!(
                "the inertial position is {:.0} km from the Earth's centre (below {:.0} km: not connected?); {need}",
                r / 1e3,
                MIN_NAVIGATION_RADIUS_M / 1e3
            ),
        ));
    }
    Ok(Navigation {
        position_eci_m: m.position_eci_m,
        velocity_eci_m_s: m.velocity_eci_m_s,
        axial_acceleration_m_s2: m.axial_acceleration_m_s2,
    })
}

/// The gains with the nozzle channels multiplied by `scale`.
fn scaled(g: &Gains, scale: f64) -> Gains {
    Gains {
        k_pitch: g.k_pitch * scale,
        k_yaw: g.k_yaw * scale,
        k_q: g.k_q * scale,
        k_r: g.k_r * scale,
        k_alpha: g.k_alpha * scale,
        k_beta: g.k_beta * scale,
        ..*g
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pitch_over_inputs() -> ControllerInputs {
        ControllerInputs {
            time_s: 4.0,
            start: StartAngles { roll_phi_rad: 0.001, yaw_psi_rad: 0.002, pitch_theta_rad: 78f64.to_radians() },
            alpha_rad: -8f64.to_radians(),
            beta_rad: 0.3f64.to_radians(),
            q_rad_s: 0.01,
            r_rad_s: -0.1,
            thrust_n: 2e5,
            stage: 1,
            ..Default::default()
        }
    }

    /// Validation names the offending parameter as its FMU variable: the gains of each law
    /// under their law's prefix, the stage factors 1-based; zero is a valid factor.
    #[test]
    fn validate_names_the_bad_parameter() {
        let p = ControllerParams::default();
        assert_eq!(p.validate(), Ok(()));
        assert_eq!(ControllerParams { stage_gain_scale: [0.0; 3], ..p }.validate(), Ok(()));
        let name = |q: ControllerParams| q.validate().expect_err("must be refused").variable;
        for bad in [-0.5, f64::NAN, f64::NEG_INFINITY, f64::INFINITY] {
            for i in 0..3 {
                let mut q = p;
                q.stage_gain_scale[i] = bad;
                assert_eq!(name(q), format!("control.stage_gain_scale[{}]", i + 1), "{bad}");
            }
            let mut q = p;
            q.ascent_gains.k_q = bad;
            assert_eq!(name(q), "control.ascent.k_q");
            let mut q = p;
            q.injection_gains.k_beta = bad;
            assert_eq!(name(q), "control.injection.k_beta");
        }
    }

    /// The pitch-over's factor on k_alpha, k_beta is the same as those gains multiplied by
    /// it, and leaves the other phases alone.
    #[test]
    fn the_pitch_over_incidence_factor_scales_k_alpha_and_k_beta() {
        let mut scaled_params = ControllerParams::default();
        scaled_params.guidance.pitch_over_incidence_gain_scale = 0.3;
        let mut by_gains = ControllerParams::default();
        by_gains.guidance.pitch_over_incidence_gain_scale = 1.0;
        by_gains.ascent_gains.k_alpha *= 0.3;
        by_gains.ascent_gains.k_beta *= 0.3;
        let m = pitch_over_inputs();
        let a = Controller::new(scaled_params).sample(&m);
        let b = Controller::new(by_gains).sample(&m);
        assert_eq!(a.phase, Phase::PitchOver);
        assert!((a.commands.u_n - b.commands.u_n).abs() < 1e-15 && (a.commands.u_m - b.commands.u_m).abs() < 1e-15);
        let full = Controller::new(ControllerParams {
            guidance: GuidanceParams { pitch_over_incidence_gain_scale: 1.0, ..scaled_params.guidance },
            ..scaled_params
        })
        .sample(&m);
        assert!((full.commands.u_n - a.commands.u_n).abs() > 1e-3, "the factor changes the pitch command");
        // In the constant-pitch phase the factor has no effect.
        let m = ControllerInputs { time_s: 10.0, ..m };
        let a = Controller::new(scaled_params).sample(&m);
        let c = Controller::new(ControllerParams::default()).sample(&m);
        assert_eq!(a.phase, Phase::ConstantPitch);
        assert_eq!(a.commands, c.commands);
    }

    /// The pitch-over's rate feed-forward: body rates q, r equal to the ones that turn the
    /// start-frame pitch at the desired rate by relation (13) (theta' = (sin(phi) q +
    /// cos(phi) r) / cos(psi), with psi' = 0: q = theta'_d cos(psi) sin(phi), r = theta'_d
    /// cos(psi) cos(phi)) give the same commands as zero rates without the feed-forward.
    #[test]
    fn the_feed_forward_rates_turn_the_pitch_at_the_desired_rate() {
        let p = ControllerParams::default();
        let rate = (p.guidance.theta1_rad - p.guidance.theta0_rad) / (p.guidance.t2_s - p.guidance.t1_s);
        assert!(rate < -0.05, "the pitch-over turns the pitch down ({rate} rad/s)");
        let (phi, psi) = (0.3f64, 0.4f64);
        let m = ControllerInputs {
            start: StartAngles { roll_phi_rad: phi, yaw_psi_rad: psi, pitch_theta_rad: 78f64.to_radians() },
            q_rad_s: rate * psi.cos() * phi.sin(),
            r_rad_s: rate * psi.cos() * phi.cos(),
            ..pitch_over_inputs()
        };
        let with = Controller::new(p).sample(&m);
        let without = Controller::new(ControllerParams { pitch_rate_feed_forward: false, ..p })
            .sample(&ControllerInputs { q_rad_s: 0.0, r_rad_s: 0.0, ..m });
        assert_eq!(with.phase, Phase::PitchOver);
        for (a, b) in [(with.commands.u_m, without.commands.u_m), (with.commands.u_n, without.commands.u_n)] {
            assert!((a - b).abs() < 1e-15, "{a} vs {b}");
        }
        // And the feed-forward matters: the same rates without it command otherwise.
        let lagging = Controller::new(ControllerParams { pitch_rate_feed_forward: false, ..p }).sample(&m);
        assert!((lagging.commands.u_n - with.commands.u_n).abs() > 1e-3);
    }

    /// In the injection (law 1) the sideslip feedback carries
    /// guidance.injection_sideslip_gain_scale: the same as k_beta multiplied by it.
    #[test]
    fn the_injection_sideslip_factor_scales_k_beta() {
        let injection = |params: ControllerParams| {
            let mut c = Controller::new(params);
            c.guidance.phase = Phase::RaiseSemiMajorAxis;
            c.guidance.injection_start_s = Some(300.0);
            c.guidance.stage2_burning_seen = true;
            c.guidance.stage2_burnout_s = Some(129.0);
            c.sample(&ControllerInputs {
                time_s: 301.0,
                geographic: GeographicAngles { roll_phi_g_rad: 0.01, yaw_psi_g_rad: 0.2, pitch_theta_g_rad: 0.1 },
                alpha_rad: 0.02,
                beta_rad: -0.03,
                q_rad_s: 0.001,
                r_rad_s: 0.002,
                thrust_n: 1600.0,
                stage: 3,
                ..Default::default()
            })
        };
        let mut scaled_params = ControllerParams::default();
        scaled_params.guidance.injection_sideslip_gain_scale = 0.5;
        let mut by_gains = ControllerParams::default();
        by_gains.guidance.injection_sideslip_gain_scale = 1.0;
        by_gains.injection_gains.k_beta *= 0.5;
        let (a, b) = (injection(scaled_params), injection(by_gains));
        assert_eq!((a.phase, a.law), (Phase::RaiseSemiMajorAxis, LawKind::Injection));
        assert!((a.commands.u_m - b.commands.u_m).abs() < 1e-15 && (a.commands.u_n - b.commands.u_n).abs() < 1e-15);
        let unscaled = injection(ControllerParams {
            guidance: GuidanceParams { injection_sideslip_gain_scale: 1.0, ..scaled_params.guidance },
            ..scaled_params
        });
        assert!((unscaled.commands.u_m - a.commands.u_m).abs() > 1e-3, "the factor changes the yaw command");
    }

    /// control.stage_gain_scale[2] on stage 2 is the same as the six nozzle-channel gains
    /// (k_pitch, k_yaw, k_q, k_r, k_alpha, k_beta) multiplied by it; the roll channel's
    /// (k_roll, k_p) and the deflection feedback are not scaled.
    #[test]
    fn the_stage_factor_scales_the_nozzle_channel_gains_only() {
        let m = ControllerInputs {
            start: StartAngles { roll_phi_rad: 0.02, yaw_psi_rad: -0.03, pitch_theta_rad: 80f64.to_radians() },
            p_rad_s: 0.004,
            deflections: Deflections { roll: 0.2, yaw_m_rad: 0.001, pitch_n_rad: -0.002 },
            stage: 2,
            ..pitch_over_inputs()
        };
        let mut scaled_params = ControllerParams { stage_gain_scale: [1.0, 0.3, 1.0], ..Default::default() };
        scaled_params.ascent_gains.k_delta_n = 0.2;
        scaled_params.ascent_gains.k_delta_m = 0.25;
        let mut by_gains = scaled_params;
        by_gains.stage_gain_scale = [1.0, 1.0, 1.0];
        let g = &mut by_gains.ascent_gains;
        for k in [&mut g.k_pitch, &mut g.k_yaw, &mut g.k_q, &mut g.k_r, &mut g.k_alpha, &mut g.k_beta] {
            *k *= 0.3;
        }
        let a = Controller::new(scaled_params).sample(&m);
        let b = Controller::new(by_gains).sample(&m);
        assert_eq!(a.phase, Phase::PitchOver);
        for (x, y) in
            [(a.commands.u_l, b.commands.u_l), (a.commands.u_m, b.commands.u_m), (a.commands.u_n, b.commands.u_n)]
        {
            assert!((x - y).abs() < 1e-15, "{x} vs {y}");
        }
        let unscaled = Controller::new(ControllerParams { stage_gain_scale: [1.0; 3], ..scaled_params }).sample(&m);
        assert!(
            (unscaled.commands.u_m - a.commands.u_m).abs() > 1e-3
                && (unscaled.commands.u_n - a.commands.u_n).abs() > 1e-3
        );
    }

    /// Injection law 2 needs its inputs: an unconnected position (0) or a non-finite input
    /// is refused by name and no sample is taken; law 1 does not read them.
    #[test]
    fn law_2_refuses_to_sample_without_its_inputs() {
        let mut params = ControllerParams::default();
        params.guidance.injection_law = InjectionLaw::ClosedLoop;
        let m = pitch_over_inputs();
        let mut c = Controller::new(params);
        let before = c;
        let err = c.try_sample(&m).unwrap_err().to_string();
        assert!(err.starts_with("position_eci: the inertial position is 0 km from the Earth's centre"), "{err}");
        assert_eq!(c.sample(&m), before.outputs);
        assert_eq!(c, before, "no sample taken");
        let placed = ControllerInputs { position_eci_m: Vector3::new(6.4e6, 0.0, 0.0), ..m };
        let nan = ControllerInputs { velocity_eci_m_s: Vector3::new(0.0, f64::NAN, 0.0), ..placed };
        assert_eq!(
            c.try_sample(&nan).unwrap_err().to_string(),
            "velocity_eci.y: must be finite (got NaN); injection law 2 (guidance.injection_law = 2) needs it"
        );
        assert_eq!(c.try_sample(&placed).unwrap().phase, Phase::PitchOver);
        // The smallest radius taken is MIN_NAVIGATION_RADIUS_M itself.
        let at_min = ControllerInputs { position_eci_m: Vector3::new(0.0, 0.0, -MIN_NAVIGATION_RADIUS_M), ..m };
        assert_eq!(c.try_sample(&at_min).unwrap().phase, Phase::PitchOver);
        let below =
            ControllerInputs { position_eci_m: Vector3::new(0.0, 0.0, -MIN_NAVIGATION_RADIUS_M.next_down()), ..m };
        assert!(c.try_sample(&below).is_err());
        // Law 1: the same sample whatever the navigation inputs.
        let mut a = Controller::new(ControllerParams::default());
        let mut b = a;
        assert_eq!(a.sample(&m), b.try_sample(&nan).unwrap());
    }
}
