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
//! | 6 | semi-major-axis raise, Delta3 (law 2: the steered burn) | geographic (2-3-1) | theta_d = delta_1 of (31) (law 2: (L6)), psi_d of (34)-(35) |
//! | 7 | circularisation (law 2: the terminal hold) | geographic | theta_d = delta_1 of (32) (held near the cut-off; law 2: (L7)), psi_d of (34)-(35) |
//! | 8 | end of mission (cut-off) | geographic, roll rate only | roll-rate damping by the RCS |
//!
//! The injection, relation by relation (phases 6-7, angle set 2, law (29)):
//!
//! - (31) raise: delta_1 = atan(e sin E / zeta), zeta = sqrt(1 - e^2): the thrust along
//!   the direction that raises the semi-major axis fastest (the inertial flight-path
//!   angle), bounded by `max_injection_pitch`.
//! - (32) circularisation: delta_1 = atan(e zeta sin E / (zeta^2 - f^2)), f = 1 - e cos E,
//!   the direction that lowers the eccentricity fastest, taken forwards
//!   (|delta_1| <= 90 deg); held at its last value once e < `terminal_eccentricity`
//!   (terminal guidance, below).
//! - (33)-(34) the desired geographic angles: theta_d = delta_1,
//!   psi_d = chi_i + delta_2 cos chi_i, with chi_i the inertial track angle (below).
//! - (35) delta_2 = -k3 (i - i_d), the out-of-plane angle from the inclination error.
//! - End of the raise: after Delta3 (open loop in time: every ascent-energy error reaches
//!   the orbit).
//! - Cut-off: e < `cutoff_eccentricity`, or e rising again after its minimum, or stage 3
//!   out.
//!
//! That is `injection_law` 1 ([`InjectionLaw`]), the paper's and the default. Law 2, the
//! project's closed loop ([`closed_loop`]), replaces (31), (32), Delta3 and the cut-off
//! in phases 6-7: the elevation of (L5)-(L6) brings the radius to R_e + `target_altitude`
//! with no radial speed when the time to go runs out, the last `terminal_time_to_go` holds
//! it (phase 7), and the cut-off comes on the target orbit's energy; (33)-(35) stay, with
//! the inertial track angle from the inertial state.
//!
//! The paper's own phase index `ic` counts the coast inside the gravity turn, so its phases
//! 5 and 6 are phases 6 and 7 here.
//!
//! Switching: the ascending phases switch on time (at the first communication point at
//! or after the phase time, whatever the master's rounding of its time: [`switch_reached`]); a coast is any time without thrust in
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
//! geographic frame"); here `psi_d = chi_i + delta_2 cos chi_i`: the thrust heads along the
//! track, turned out of the plane by delta_2 (whose effect on the inclination changes sign
//! between a north-going and a south-going track, hence cos chi).
//!
//! The track angle of (34) is that of the *inertial* velocity, chi_i, the direction of the
//! orbital plane whose inclination (35) steers ([`inertial_track_angle`], from the
//! inclination and the latitude, [`latitude_from_attitudes`]). The plant's `track_angle`
//! is that of the Earth-relative velocity, 3.4 to 5.8 deg east of chi_i during the
//! injection of the reference mission (the Earth's rotation, 465 cos(latitude) m/s to the
//! east, against 7-7.6 km/s): heading along it puts part of the thrust out of the orbital
//! plane, and the proportional (35) settles where its delta_2 cancels that, at an
//! inclination error of about 4.6 deg / k3 = +0.19 deg; the sideslip feedback of (29) (the
//! angle to the Earth-relative velocity, in vacuum) added +0.04 deg (see
//! [`GuidanceParams::injection_sideslip_gain_scale`]). Together they were the +0.23 deg of
//! the final inclination; with chi_i and no sideslip feedback in vacuum it is within
//! 0.005 deg of the target at 80 and 85 deg.
//!
//! Terminal guidance: near a circular orbit the perigee, and with it the eccentric anomaly
//! of (32), turns quickly (the osculating e falls by 3.3e-3 per second at the end of the
//! stage-3 burn), and in the last second (32) ran from 0.04 to 12 deg: the stage left the
//! burn pitching at 13 deg/s with 3.7 deg of nozzle and tumbled for the whole coast. Once
//! the eccentricity has fallen below `terminal_eccentricity` the desired pitch is held
//! (the thrust direction stays fixed in the local horizontal frame, which moves the
//! eccentricity vector along a straight line towards zero, as (32) aimed it at the
//! hold); the yaw of (34)-(35) goes on. The held value is the previous sample's desired
//! pitch, the controller's output in force (part of its state, also in a saved FMU state).
//! At the cut-off the stage turns with the local horizontal at the orbital rate
//! (0.063 deg/s), its nozzle centred, and coasts so.
//!
//! Bumpless transfer: when the angle set or the law changes, the error of each angle at
//! the switch is carried as an offset on the desired angle that fades linearly to zero
//! over `blend_time_s`, so that the command signals do not jump.

pub mod closed_loop;

use nalgebra::Vector3;

use crate::frames::{
    body_from_geographic, body_from_start, start_from_geographic, wrap_pi, GeographicAngles, StartAngles,
};
use crate::validation::InvalidParameter;
use closed_loop::{Navigation, RadialState};

/// The end-of-mission test arms once the eccentricity is below this in the circularisation.
pub const CUTOFF_WINDOW_ECCENTRICITY: f64 = 0.05;
/// Rise of the eccentricity above its minimum that ends the circularisation.
pub const CUTOFF_RISE_ECCENTRICITY: f64 = 2e-5;

/// Relative tolerance of the phase times (see [`switch_reached`]).
pub const SWITCH_TIME_TOLERANCE: f64 = 1e-9;

/// Whether a switch due at `due_s` is reached at the communication point `t_s`: the
/// first point with t >= t_k - eps, eps = [`SWITCH_TIME_TOLERANCE`] max(|t_k|, 1 s).
///
/// Masters make the communication points differently: fmpy and fmusim compute t0 + n h,
/// others add h at every step (the FMU Compliance Checker passes 6.99999999999990 for 7
/// at h = 0.01), and the plant itself accumulates its time. The n additions of the
/// second kind are off by at most n ulp(t)/2, about n t 1.1e-16: eps covers 9 million
/// steps, and is far below any communication step, so a switch never moves by a whole
/// step (unless h < 1e-9 t_k) and falls on the same point for both kinds of time.
pub fn switch_reached(t_s: f64, due_s: f64) -> bool {
    t_s >= due_s - SWITCH_TIME_TOLERANCE * due_s.abs().max(1.0)
}

/// Range of [`GuidanceParams::target_altitude_m`] \[m\]: above the sensible atmosphere, and
/// below what the vehicle's stage 3 can reach.
pub const MIN_TARGET_ALTITUDE_M: f64 = 150e3;
pub const MAX_TARGET_ALTITUDE_M: f64 = 2000e3;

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

/// How the injection decides when the semi-major-axis raise ends (the controller's
/// Integer parameter `guidance.injection_law`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(i32)]
pub enum InjectionLaw {
    /// 1: the paper's, open loop in time: the raise (31) lasts Delta3, then (32)
    /// circularises until the eccentricity cut-off. The reference mission.
    TimedRaise = 1,
    /// 2: closed loop on the target orbit ([`closed_loop`]): the stage-3 burn steers its
    /// elevation so that the radius reaches R_e + `target_altitude` with no radial speed
    /// when the time to go runs out (phase 6), holds it over the last
    /// `terminal_time_to_go` (phase 7), and cuts off when the orbit's energy is the target
    /// orbit's. It reads the inertial position and velocity and the thrust acceleration
    /// (the plant's `position_eci`, `velocity_eci`, `axial_acceleration`).
    ClosedLoop = 2,
}

impl InjectionLaw {
    pub fn index(self) -> i32 {
        self as i32
    }

    /// The law of an FMU Integer value; the error names the parameter.
    pub fn from_index(i: i32) -> Result<InjectionLaw, InvalidParameter> {
        match i {
            1 => Ok(InjectionLaw::TimedRaise),
            2 => Ok(InjectionLaw::ClosedLoop),
            _ => Err(InvalidParameter::new(
                "guidance.injection_law",
                format!("must be 1 (the paper's timed raise) or 2 (closed loop on the target orbit) (got {i})"),
            )),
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
    /// Duration of the semi-major-axis raise Delta3 \[s\] (injection law 1).
    pub delta3_s: f64,
    /// The injection law (1 the paper's timed raise, 2 closed loop on the target orbit).
    pub injection_law: InjectionLaw,
    /// Target altitude of the circular orbit, above the equatorial radius \[m\]
    /// (injection law 2).
    pub target_altitude_m: f64,
    /// Injection law 2: the time to go below which the elevation is held (phase 7) \[s\].
    pub terminal_time_to_go_s: f64,
    /// Desired start-frame yaw in the ascending phases psi_d [rad].
    pub yaw_ascent_rad: f64,
    /// Desired roll (both angle sets) phi_d [rad].
    pub roll_rad: f64,
    /// Inclination feedback gain k3 of relation (35) [rad/rad].
    pub k3: f64,
    /// Target inclination i_d [rad].
    pub target_inclination_rad: f64,
    /// Geocentric latitude of the launch site \[rad\] and launch azimuth (from north towards
    /// east) \[rad\]: the alignment of the start frame, which the guidance needs to know
    /// where the Earth's axis is (see [`latitude_from_attitudes`]). They must be the
    /// plant's `initial.latitude` and `initial.azimuth` (an error in them is an
    /// alignment error of the inertial reference).
    pub site_latitude_rad: f64,
    pub launch_azimuth_rad: f64,
    /// Cut-off when the eccentricity falls below this.
    pub cutoff_eccentricity: f64,
    /// Terminal guidance: once the eccentricity of the circularisation has fallen below
    /// this, the desired pitch is held ([`Guidance::terminal`]).
    pub terminal_eccentricity: f64,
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
    /// Factor on the sideslip gain k_beta of the injection law (29) (phases 6 and 7). Above
    /// 200 km there is no air: beta* is the angle to the Earth-relative velocity, which
    /// heads 3.4 to 5.8 deg away from the inertial one, and its feedback holds the yaw
    /// k_beta beta / k_psi (0.9 deg with the default gains) off the heading of (34), which
    /// left the inclination 0.04 deg above its target. 0 by default; 1 is the paper's (29).
    /// With injection law 2 it weights the incidence gain k_alpha of (29) too ((L9) of
    /// [`closed_loop`]).
    pub injection_sideslip_gain_scale: f64,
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
            injection_law: InjectionLaw::TimedRaise,
            target_altitude_m: 496e3,
            terminal_time_to_go_s: 3.0,
            yaw_ascent_rad: 0.0,
            roll_rad: 0.0,
            k3: 20.0,
            target_inclination_rad: 80f64.to_radians(),
            site_latitude_rad: 0.0,
            launch_azimuth_rad: 8f64.to_radians(),
            cutoff_eccentricity: 3e-4,
            terminal_eccentricity: 0.01,
            coast_thrust_threshold_n: 1.0,
            blend_time_s: 5.0,
            max_injection_pitch_rad: 90f64.to_radians(),
            pitch_over_incidence_gain_scale: 0.6,
            injection_sideslip_gain_scale: 0.0,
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
            ("guidance.target_altitude", self.target_altitude_m),
            ("guidance.terminal_time_to_go", self.terminal_time_to_go_s),
            ("guidance.yaw_ascent", self.yaw_ascent_rad),
            ("guidance.roll", self.roll_rad),
            ("guidance.k3", self.k3),
            ("guidance.target_inclination", self.target_inclination_rad),
            ("guidance.site_latitude", self.site_latitude_rad),
            ("guidance.launch_azimuth", self.launch_azimuth_rad),
            ("guidance.cutoff_eccentricity", self.cutoff_eccentricity),
            ("guidance.terminal_eccentricity", self.terminal_eccentricity),
            ("guidance.coast_thrust_threshold", self.coast_thrust_threshold_n),
            ("guidance.blend_time", self.blend_time_s),
            ("guidance.max_injection_pitch", self.max_injection_pitch_rad),
            ("guidance.pitch_over_incidence_gain_scale", self.pitch_over_incidence_gain_scale),
            ("guidance.injection_sideslip_gain_scale", self.injection_sideslip_gain_scale),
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
            return Err(InvalidParameter::new(
                "guidance.t2",
                format!("must be after guidance.t1 = {} s (got {})", self.t1_s, self.t2_s),
            ));
        }
        for (name, v) in
            [("guidance.delta1", self.delta1_s), ("guidance.delta2", self.delta2_s), ("guidance.delta3", self.delta3_s)]
        {
            if v < 0.0 {
                return Err(InvalidParameter::new(name, format!("must not be negative (got {v})")));
            }
        }
        for (name, v) in [("guidance.theta0", self.theta0_rad), ("guidance.theta1", self.theta1_rad)] {
            if !(0.0..=std::f64::consts::FRAC_PI_2 + 1e-12).contains(&v) {
                return Err(InvalidParameter::new(
                    name,
                    format!("must be within [0, 90] deg (got {} deg)", v.to_degrees()),
                ));
            }
        }
        if !(0.0..=std::f64::consts::PI).contains(&self.target_inclination_rad) {
            return Err(InvalidParameter::new(
                "guidance.target_inclination",
                format!("must be within [0, 180] deg (got {} deg)", self.target_inclination_rad.to_degrees()),
            ));
        }
        if self.site_latitude_rad.abs() >= 89f64.to_radians() {
            return Err(InvalidParameter::new(
                "guidance.site_latitude",
                format!("must be within +-89 deg (got {} deg)", self.site_latitude_rad.to_degrees()),
            ));
        }
        if self.launch_azimuth_rad.abs() > std::f64::consts::PI {
            return Err(InvalidParameter::new(
                "guidance.launch_azimuth",
                format!("must be within +-180 deg (got {} deg)", self.launch_azimuth_rad.to_degrees()),
            ));
        }
        if !(MIN_TARGET_ALTITUDE_M..=MAX_TARGET_ALTITUDE_M).contains(&self.target_altitude_m) {
            return Err(InvalidParameter::new(
                "guidance.target_altitude",
                format!(
                    "must be within [{}, {}] km (got {} km)",
                    MIN_TARGET_ALTITUDE_M / 1e3,
                    MAX_TARGET_ALTITUDE_M / 1e3,
                    self.target_altitude_m / 1e3
                ),
            ));
        }
        if self.terminal_time_to_go_s <= 0.0 {
            return Err(InvalidParameter::new(
                "guidance.terminal_time_to_go",
                format!("must be positive (got {})", self.terminal_time_to_go_s),
            ));
        }
        if self.k3 < 0.0 {
            return Err(InvalidParameter::new("guidance.k3", format!("must not be negative (got {})", self.k3)));
        }
        if !(self.cutoff_eccentricity > 0.0 && self.cutoff_eccentricity < 1.0) {
            return Err(InvalidParameter::new(
                "guidance.cutoff_eccentricity",
                format!("must be in (0, 1) (got {})", self.cutoff_eccentricity),
            ));
        }
        if !(self.terminal_eccentricity > self.cutoff_eccentricity && self.terminal_eccentricity < 1.0) {
            return Err(InvalidParameter::new(
                "guidance.terminal_eccentricity",
                format!(
                    "must be in (guidance.cutoff_eccentricity = {}, 1) (got {})",
                    self.cutoff_eccentricity, self.terminal_eccentricity
                ),
            ));
        }
        if self.coast_thrust_threshold_n < 0.0 {
            return Err(InvalidParameter::new(
                "guidance.coast_thrust_threshold",
                format!("must not be negative (got {})", self.coast_thrust_threshold_n),
            ));
        }
        if !(self.max_injection_pitch_rad > 0.0 && self.max_injection_pitch_rad <= std::f64::consts::FRAC_PI_2) {
            return Err(InvalidParameter::new(
                "guidance.max_injection_pitch",
                format!("must be in (0, 90] deg (got {} deg)", self.max_injection_pitch_rad.to_degrees()),
            ));
        }
        if self.pitch_over_incidence_gain_scale < 0.0 {
            return Err(InvalidParameter::new(
                "guidance.pitch_over_incidence_gain_scale",
                format!("must not be negative (got {})", self.pitch_over_incidence_gain_scale),
            ));
        }
        if self.injection_sideslip_gain_scale < 0.0 {
            return Err(InvalidParameter::new(
                "guidance.injection_sideslip_gain_scale",
                format!("must not be negative (got {})", self.injection_sideslip_gain_scale),
            ));
        }
        if self.blend_time_s < 0.0 {
            return Err(InvalidParameter::new(
                "guidance.blend_time",
                format!("must not be negative (got {})", self.blend_time_s),
            ));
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
    /// The desired angles of the previous sample (the controller's output in force), which
    /// the terminal guidance holds.
    pub previous_desired: DesiredAngles,
    /// The inertial state and thrust acceleration, when the controller has them (injection
    /// law 2 needs them).
    pub navigation: Option<Navigation>,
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
    /// ([`GuidanceParams::pitch_over_incidence_gain_scale`] in the pitch-over,
    /// [`GuidanceParams::injection_sideslip_gain_scale`] in phases 6 and 7 of injection law
    /// 2, else 1).
    pub incidence_gain_scale: f64,
    /// Factor on the sideslip gain of the injection law
    /// ([`GuidanceParams::injection_sideslip_gain_scale`] in phases 6 and 7, else 1).
    pub sideslip_gain_scale: f64,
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

/// The geocentric latitude of the vehicle from its two attitudes: `A_GS = A_BG^T A_BS`
/// turns the (inertially fixed) start frame into the local geographic frame (north, up,
/// east), and the Earth's axis, which is fixed in the start frame, is
/// `z_S = A_SG0 (cos phi_0, sin phi_0, 0)` there (`A_SG0` the rotation by the launch azimuth
/// of [`start_from_geographic`], phi_0 the site latitude); its up component in the local
/// frame is the sine of the latitude.
pub fn latitude_from_attitudes(
    start: &StartAngles,
    geographic: &GeographicAngles,
    site_latitude_rad: f64,
    launch_azimuth_rad: f64,
) -> f64 {
    let a_gs = body_from_geographic(geographic).transpose() * body_from_start(start);
    let (s0, c0) = site_latitude_rad.sin_cos();
    let axis_s = start_from_geographic(launch_azimuth_rad) * Vector3::new(c0, s0, 0.0);
    let axis_g = a_gs * axis_s;
    axis_g.y.clamp(-1.0, 1.0).asin()
}

/// The track angle of the inertial velocity (positive from north towards west, as chi) on
/// an orbit of inclination `i` at geocentric latitude `lat`: the orbital plane crosses the
/// parallel of latitude at the heading Az (from north towards east) of
/// cos(i) = cos(lat) sin(Az) (the inertial velocity's horizontal part lies in the plane).
/// The Earth's rotation adds only an eastward part to the inertial velocity, so the
/// northward parts of the inertial and Earth-relative velocities have the same sign: the
/// Earth-relative track angle `track_chi_rad` picks the north- or the southbound crossing.
/// At the orbit's most northern or southern point (|cos i| = cos lat) the heading is east
/// or west; the quotient is held in [-1, 1] against rounding there.
pub fn inertial_track_angle(inclination_rad: f64, latitude_rad: f64, track_chi_rad: f64) -> f64 {
    let sin_az = (inclination_rad.cos() / latitude_rad.cos()).clamp(-1.0, 1.0);
    let north = (1.0 - sin_az * sin_az).sqrt() * track_chi_rad.cos().signum();
    // chi = -Az: north = cos(Az), east = sin(Az) = -sin(chi).
    (-sin_az).atan2(north)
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
    /// Injection law 2: the first powered sample of the injection, (t_0 [s], 1 / a_T(t_0)
    /// [s^2/m]), from which the exhaust velocity is measured ([`closed_loop`], (L4)).
    pub burn_start: Option<(f64, f64)>,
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
            burn_start: None,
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
        // Injection law 2's steering of this sample, from the coast before the injection on.
        let steering = match (p.injection_law, m.navigation) {
            (InjectionLaw::ClosedLoop, Some(n)) if self.phase >= Phase::Coast => {
                Some(self.closed_loop_steering(p, t, &n, powered))
            }
            _ => None,
        };
        self.phase = self.next_phase(p, m, powered, steering.as_ref());

        let (law, target) = match self.phase {
            Phase::Vertical => (
                LawKind::Ascending,
                DesiredAngles { roll_rad: p.roll_rad, yaw_rad: p.yaw_ascent_rad, pitch_rad: p.theta0_rad },
            ),
            Phase::PitchOver => {
                let f = ((t - p.t1_s) / (p.t2_s - p.t1_s)).clamp(0.0, 1.0);
                let pitch = p.theta0_rad + f * (p.theta1_rad - p.theta0_rad);
                (
                    LawKind::Ascending,
                    DesiredAngles { roll_rad: p.roll_rad, yaw_rad: p.yaw_ascent_rad, pitch_rad: pitch },
                )
            }
            Phase::ConstantPitch => (
                LawKind::Ascending,
                DesiredAngles { roll_rad: p.roll_rad, yaw_rad: p.yaw_ascent_rad, pitch_rad: p.theta1_rad },
            ),
            Phase::GravityTurn => (
                LawKind::Ascending,
                DesiredAngles {
                    roll_rad: p.roll_rad,
                    yaw_rad: p.yaw_ascent_rad,
                    pitch_rad: m.start.pitch_theta_rad - m.alpha_rad,
                },
            ),
            // Roll only: the pitch and yaw are not controlled; their "desired" values are the
            // measured ones (no error), which is also what the outputs then show.
            Phase::Coast => (
                LawKind::RollOnlyStart,
                DesiredAngles {
                    roll_rad: p.roll_rad,
                    yaw_rad: m.start.yaw_psi_rad,
                    pitch_rad: m.start.pitch_theta_rad,
                },
            ),
            Phase::RaiseSemiMajorAxis | Phase::Circularisation if steering.is_some() => {
                let st = steering.expect("matched");
                let d2 = delta2_inclination(p.k3, m.inclination_rad, p.target_inclination_rad);
                let mut target = injection_desired_angles(st.elevation_rad, d2, st.inertial_track_rad, p.roll_rad);
                if !powered {
                    // Before the ignition: no elevation to steer, the attitude is held.
                    target.pitch_rad = m.geographic.pitch_theta_g_rad;
                } else if self.phase == Phase::Circularisation && self.last_law == Some(LawKind::Injection) {
                    // (L7): the elevation of the previous sample is held.
                    target.pitch_rad =
                        m.previous_desired.pitch_rad - self.blend_fade(p, t) * self.blend_offset.pitch_rad;
                }
                (LawKind::Injection, target)
            }
            Phase::RaiseSemiMajorAxis | Phase::Circularisation => {
                let d1 = if self.phase == Phase::RaiseSemiMajorAxis {
                    delta1_raise_semi_major_axis(m.eccentricity, m.eccentric_anomaly_rad)
                } else {
                    delta1_decrease_eccentricity(m.eccentricity, m.eccentric_anomaly_rad)
                };
                let d1 = d1.clamp(-p.max_injection_pitch_rad, p.max_injection_pitch_rad);
                let d2 = delta2_inclination(p.k3, m.inclination_rad, p.target_inclination_rad);
                let latitude =
                    latitude_from_attitudes(&m.start, &m.geographic, p.site_latitude_rad, p.launch_azimuth_rad);
                let chi_inertial = inertial_track_angle(m.inclination_rad, latitude, m.track_chi_rad);
                let mut target = injection_desired_angles(d1, d2, chi_inertial, p.roll_rad);
                if self.terminal(p) {
                    // Terminal guidance: the in-plane direction is held at the desired pitch
                    // of the previous sample (the value of (32) when the eccentricity fell
                    // below `terminal_eccentricity`); the yaw of (34)-(35) goes on.
                    target.pitch_rad =
                        m.previous_desired.pitch_rad - self.blend_fade(p, t) * self.blend_offset.pitch_rad;
                }
                (LawKind::Injection, target)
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
        let fade = self.blend_fade(p, t);
        let desired = DesiredAngles {
            roll_rad: target.roll_rad + fade * self.blend_offset.roll_rad,
            yaw_rad: target.yaw_rad + fade * self.blend_offset.yaw_rad,
            pitch_rad: target.pitch_rad + fade * self.blend_offset.pitch_rad,
        };
        let desired_pitch_rate_rad_s =
            if self.phase == Phase::PitchOver { (p.theta1_rad - p.theta0_rad) / (p.t2_s - p.t1_s) } else { 0.0 };
        let incidence_gain_scale = if self.phase == Phase::PitchOver {
            p.pitch_over_incidence_gain_scale
        } else if law == LawKind::Injection && p.injection_law == InjectionLaw::ClosedLoop {
            // Law 2 steers the thrust's inertial elevation: in vacuum the incidence is the
            // angle to the Earth-relative velocity, and its feedback held the pitch 0.8 deg
            // off the held elevation of (L7).
            p.injection_sideslip_gain_scale
        } else {
            1.0
        };
        let sideslip_gain_scale = if law == LawKind::Injection { p.injection_sideslip_gain_scale } else { 1.0 };
        GuidanceOutput {
            phase: self.phase,
            law,
            desired,
            desired_pitch_rate_rad_s,
            incidence_gain_scale,
            sideslip_gain_scale,
            cut_off: self.phase == Phase::EndOfMission,
        }
    }

    /// The weight of the bumpless-transfer offsets at `t`: 1 at the switch, 0 after
    /// `blend_time_s`.
    fn blend_fade(&self, p: &GuidanceParams, t: f64) -> f64 {
        if p.blend_time_s > 0.0 {
            (1.0 - (t - self.blend_start_s) / p.blend_time_s).clamp(0.0, 1.0)
        } else {
            0.0
        }
    }

    /// Whether the circularisation is in its terminal part: the eccentricity has been below
    /// [`GuidanceParams::terminal_eccentricity`] (its smallest value so far, so that the
    /// decision does not flip back) and the previous sample already used the injection law
    /// (its desired pitch is the geographic pitch to hold).
    /// (Law 1; law 2's terminal part is its phase 7, (L7) of [`closed_loop`].)
    pub fn terminal(&self, p: &GuidanceParams) -> bool {
        self.phase == Phase::Circularisation
            && self.min_eccentricity < p.terminal_eccentricity
            && self.last_law == Some(LawKind::Injection)
    }

    /// Injection law 2 at time `t` ((L1)-(L6), (L8) of [`closed_loop`]); records the first
    /// powered sample of the injection for the exhaust velocity of (L4).
    fn closed_loop_steering(&mut self, p: &GuidanceParams, t: f64, n: &Navigation, powered: bool) -> Steering {
        let s = RadialState::of(n);
        let r_t = closed_loop::target_radius_m(p.target_altitude_m);
        let a_t = n.axial_acceleration_m_s2;
        let thrusting = powered && a_t > 0.0;
        if thrusting && self.injection_start_s.is_some() && self.burn_start.is_none() {
            self.burn_start = Some((t, 1.0 / a_t));
        }
        let (time_to_go_s, elevation_rad) = if thrusting {
            let c = self.burn_start.and_then(|start| closed_loop::exhaust_velocity_m_s(start, t, a_t));
            let t_go = closed_loop::time_to_go_s(&s, r_t, a_t, c);
            (t_go, closed_loop::elevation_rad(&s, r_t, a_t, t_go, p.max_injection_pitch_rad))
        } else {
            (f64::INFINITY, 0.0)
        };
        Steering {
            time_to_go_s,
            elevation_rad,
            energy_reached: closed_loop::energy_reached(&s, r_t),
            inertial_track_rad: closed_loop::inertial_track_angle_eci(&n.position_eci_m, &n.velocity_eci_m_s),
        }
    }

    fn next_phase(&mut self, p: &GuidanceParams, m: &GuidanceInputs, powered: bool, law_2: Option<&Steering>) -> Phase {
        let t = m.time_s;
        match self.phase {
            Phase::EndOfMission => Phase::EndOfMission,
            // Law 2: (L7) below the terminal time to go, (L8) the cut-off on the energy, or
            // stage 3 out (after its ignition).
            Phase::RaiseSemiMajorAxis | Phase::Circularisation if law_2.is_some() => {
                let st = law_2.expect("matched");
                if st.energy_reached || (!powered && self.burn_start.is_some()) {
                    Phase::EndOfMission
                } else if self.phase == Phase::Circularisation || st.time_to_go_s < p.terminal_time_to_go_s {
                    Phase::Circularisation
                } else {
                    Phase::RaiseSemiMajorAxis
                }
            }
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
                // Law 1 (law 2 without its inputs cannot get here: the controller refuses
                // the sample).
                let start = self.injection_start_s.unwrap_or(t);
                if switch_reached(t, start + p.delta3_s) {
                    Phase::Circularisation
                } else {
                    Phase::RaiseSemiMajorAxis
                }
            }
            _ => {
                if let Some(b2) = self.stage2_burnout_s {
                    if switch_reached(t, b2 + p.delta2_s) {
                        self.injection_start_s = Some(t);
                        return Phase::RaiseSemiMajorAxis;
                    }
                }
                if !switch_reached(t, p.t1_s) {
                    Phase::Vertical
                } else if !switch_reached(t, p.t2_s) {
                    Phase::PitchOver
                } else if !powered {
                    Phase::Coast
                } else if !switch_reached(t, p.t2_s + p.delta1_s) {
                    Phase::ConstantPitch
                } else {
                    Phase::GravityTurn
                }
            }
        }
    }
}

/// Injection law 2's decision at a sample ([`closed_loop`]).
#[derive(Clone, Copy, Debug, PartialEq)]
struct Steering {
    /// (L3)-(L4) [s]; infinite without thrust.
    time_to_go_s: f64,
    /// (L5)-(L6) [rad].
    elevation_rad: f64,
    /// (L8).
    energy_reached: bool,
    /// The inertial track angle of (34) from the inertial velocity [rad].
    inertial_track_rad: f64,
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
        GuidanceInputs {
            time_s: t,
            thrust_n: thrust,
            stage,
            start: StartAngles { pitch_theta_rad: deg(90.0), ..Default::default() },
            ..Default::default()
        }
    }

    /// The guidance in `phase` of the injection: stage 2 burnt out at 129 s, the injection
    /// begun at 233.2 s under the injection law (no law switch at the next sample).
    fn injecting(phase: Phase) -> Guidance {
        Guidance {
            phase,
            stage2_burnout_s: Some(129.0),
            injection_start_s: Some(233.2),
            stage2_burning_seen: true,
            last_law: Some(LawKind::Injection),
            ..Guidance::default()
        }
    }

    /// The desired pitch of a circularisation sample at 601 s while a blend offset of
    /// 0.1 rad set at 600 s fades, the previous sample's desired pitch 0.3 rad.
    fn pitch_held_during_a_blend(p: &GuidanceParams, g: Guidance, mut m: GuidanceInputs) -> f64 {
        let mut g = Guidance {
            blend_offset: DesiredAngles { roll_rad: 0.0, yaw_rad: 0.0, pitch_rad: 0.1 },
            blend_start_s: 600.0,
            ..g
        };
        m.time_s = 601.0;
        m.previous_desired = DesiredAngles { roll_rad: 0.0, yaw_rad: 0.0, pitch_rad: 0.3 };
        let out = g.update(p, &m);
        assert_eq!((out.phase, out.law), (Phase::Circularisation, LawKind::Injection));
        out.desired.pitch_rad
    }

    /// The `guidance.phase` output's indices 1-8 (paper order) and back; no phase outside.
    #[test]
    fn phase_indices_round_trip_and_nothing_else_is_a_phase() {
        use Phase::*;
        let all =
            [Vertical, PitchOver, ConstantPitch, GravityTurn, Coast, RaiseSemiMajorAxis, Circularisation, EndOfMission];
        for (k, p) in all.into_iter().enumerate() {
            assert_eq!(p.index(), k as i32 + 1);
            assert_eq!(Phase::from_index(k as i32 + 1), Some(p));
        }
        for i in [i32::MIN, -1, 0, 9, 100] {
            assert_eq!(Phase::from_index(i), None, "{i}");
        }
        // The names the mission report prints, one per phase.
        let names = all.map(Phase::name);
        assert_eq!(names[0], "vertical flight");
        assert_eq!(names[5], "semi-major-axis raise");
        assert_eq!(names[7], "end of mission");
        for (k, n) in names.iter().enumerate() {
            assert!(n.len() > 3 && !names[..k].contains(n), "{names:?}");
        }
    }

    /// The `guidance.injection_law` Integer: 1 and 2 and back; the angle sets of the laws.
    #[test]
    fn injection_law_indices_round_trip_and_the_law_kinds_angle_sets() {
        for law in [InjectionLaw::TimedRaise, InjectionLaw::ClosedLoop] {
            assert_eq!(InjectionLaw::from_index(law.index()), Ok(law));
        }
        assert_eq!(InjectionLaw::TimedRaise.index(), 1);
        assert_eq!(InjectionLaw::ClosedLoop.index(), 2);
        assert_eq!(InjectionLaw::from_index(0).unwrap_err().variable, "guidance.injection_law");
        assert_eq!(LawKind::Ascending.angle_set(), 1);
        assert_eq!(LawKind::RollOnlyStart.angle_set(), 1);
        assert_eq!(LawKind::Injection.angle_set(), 2);
        assert_eq!(LawKind::RollOnlyGeographic.angle_set(), 2);
    }

    #[test]
    fn the_incidence_gain_factor_applies_in_the_pitch_over_only() {
        let p = GuidanceParams { pitch_over_incidence_gain_scale: 0.25, ..GuidanceParams::default() };
        let mut g = Guidance::default();
        for (t, want) in [(1.0, 1.0), (2.5, 0.25), (6.99, 0.25), (7.0, 1.0), (30.0, 1.0)] {
            assert_eq!(g.update(&p, &inputs(t, 2e5, 1)).incidence_gain_scale, want, "t = {t}");
        }
        let bad = GuidanceParams { pitch_over_incidence_gain_scale: -0.1, ..GuidanceParams::default() };
        assert_eq!(
            bad.validate().unwrap_err().to_string(),
            "guidance.pitch_over_incidence_gain_scale: must not be negative (got -0.1)"
        );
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

    /// The phase changes of a flight sampled at step h with the time of each point from
    /// `time(n)`: the stage-2 burn ends at point `burnout_n`, stage 3 burns from the
    /// injection on. Returns (point index, new phase) at every change.
    fn phase_changes(
        p: &GuidanceParams,
        n_end: usize,
        burnout_n: usize,
        time: impl Fn(usize) -> f64,
    ) -> Vec<(usize, Phase)> {
        let mut g = Guidance::default();
        let mut changes = Vec::new();
        let mut last = None;
        for n in 0..=n_end {
            let (thrust, stage) = if n < burnout_n {
                (5e4, 2)
            } else if g.phase >= Phase::RaiseSemiMajorAxis {
                (1500.0, 3)
            } else {
                (0.0, 3)
            };
            let mut m = inputs(time(n), thrust, stage);
            m.eccentricity = 0.5;
            let phase = g.update(p, &m).phase;
            if last != Some(phase) {
                changes.push((n, phase));
                last = Some(phase);
            }
        }
        changes
    }

    /// A switch due at t_k happens at the first point t >= t_k, the same point for a
    /// master that computes t0 + n h (fmpy, fmusim) and one that adds h at every step
    /// (the Compliance Checker, the plant's own clock), at steps of 0.1 s to 1 ms.
    #[test]
    fn phase_switches_fall_on_the_same_point_with_indexed_and_accumulated_time() {
        let p = GuidanceParams::default();
        for h in [0.1, 0.02, 0.01, 0.005, 0.001] {
            let steps = |t: f64| (t / h).round() as usize;
            let (n_end, burnout_n) = (steps(420.0), steps(141.5));
            let indexed = phase_changes(&p, n_end, burnout_n, |n| n as f64 * h);
            let mut accumulated_times = vec![0.0f64; n_end + 1];
            for n in 1..=n_end {
                accumulated_times[n] = accumulated_times[n - 1] + h;
            }
            let accumulated = phase_changes(&p, n_end, burnout_n, |n| accumulated_times[n]);
            let expected = vec![
                (0, Phase::Vertical),
                (steps(p.t1_s), Phase::PitchOver),
                (steps(p.t2_s), Phase::ConstantPitch),
                (steps(p.t2_s + p.delta1_s), Phase::GravityTurn),
                (burnout_n, Phase::Coast),
                (burnout_n + steps(p.delta2_s), Phase::RaiseSemiMajorAxis),
                (burnout_n + steps(p.delta2_s) + steps(p.delta3_s), Phase::Circularisation),
            ];
            assert_eq!(indexed, expected, "indexed time, h = {h}");
            assert_eq!(accumulated, expected, "accumulated time, h = {h}");
        }
        // The Compliance Checker's 7 at h = 0.01 is 6.99999999999990: the pitch-over ends
        // there, not a step later; a step earlier it goes on.
        let mut g = Guidance::default();
        assert_eq!(g.update(&p, &inputs(6.99, 2e5, 1)).phase, Phase::PitchOver);
        assert_eq!(g.update(&p, &inputs(6.99999999999990, 2e5, 1)).phase, Phase::ConstantPitch);
        assert!(switch_reached(7.0 - 6e-9, 7.0) && !switch_reached(7.0 - 8e-9, 7.0));
        assert!(switch_reached(1e-9, 0.0) && !switch_reached(-2e-9, 0.0));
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
        // A zero denominator (e = 0: zeta = f = 1) gives atan's limit, +-90 deg with the sign
        // of the numerator (a signed zero here).
        assert_eq!(delta1_decrease_eccentricity(0.0, 1.0), std::f64::consts::FRAC_PI_2);
        assert_eq!(delta1_decrease_eccentricity(0.0, -1.0), -std::f64::consts::FRAC_PI_2);
        // (35): k3 = 20, i = 81 deg, i_d = 80 deg: delta_2 = -20 deg.
        assert!((delta2_inclination(20.0, deg(81.0), deg(80.0)).to_degrees() + 20.0).abs() < 1e-12);
        // (34) as read here: psi_d = chi + delta_2 cos(chi).
        let d = injection_desired_angles(deg(3.0), deg(-2.0), deg(-7.0), 0.0);
        assert!((d.pitch_rad.to_degrees() - 3.0).abs() < 1e-12);
        assert!((d.yaw_rad - (deg(-7.0) + deg(-2.0) * deg(-7.0).cos())).abs() < 1e-15);
    }

    /// Guidance that saw the stage-2 burn (to 141.5 s) and the inputs of its first
    /// injection sample at 233.2 s: the switch to relation (29)'s angles, the vehicle at
    /// geographic roll 2, yaw -9, pitch 12 deg, e = 0.6 at E = 150 deg.
    fn before_the_switch_to_injection(p: &GuidanceParams) -> (Guidance, GuidanceInputs) {
        let mut g = Guidance::default();
        g.update(p, &inputs(100.0, 5e4, 2));
        g.update(p, &inputs(141.5, 0.0, 2));
        let mut m = inputs(233.2, 1500.0, 3);
        m.geographic =
            GeographicAngles { roll_phi_g_rad: deg(2.0), yaw_psi_g_rad: deg(-9.0), pitch_theta_g_rad: deg(12.0) };
        m.eccentricity = 0.6;
        m.eccentric_anomaly_rad = deg(150.0);
        (g, m)
    }

    #[test]
    fn the_switch_of_angle_sets_is_bumpless() {
        // A desired roll (guidance.roll) other than zero, so that the roll offset is the
        // measured roll minus it.
        let p = GuidanceParams { roll_rad: deg(3.0), ..GuidanceParams::default() };
        let (mut g, mut m) = before_the_switch_to_injection(&p);
        m.track_chi_rad = deg(-6.0);
        m.inclination_rad = deg(80.4);
        let out = g.update(&p, &m);
        assert_eq!(out.law, LawKind::Injection);
        // At the switch the desired angles equal the measured ones: no error, no jump.
        assert!(wrap_pi(out.desired.pitch_rad - m.geographic.pitch_theta_g_rad).abs() < 1e-12);
        assert!(wrap_pi(out.desired.yaw_rad - m.geographic.yaw_psi_g_rad).abs() < 1e-12);
        assert!(wrap_pi(out.desired.roll_rad - m.geographic.roll_phi_g_rad).abs() < 1e-12);
        // The offset fades out linearly over the blend time: half of it is left half-way.
        let target = delta1_raise_semi_major_axis(0.6, deg(150.0));
        let switch_s = m.time_s;
        m.time_s = switch_s + 0.5 * p.blend_time_s;
        let out = g.update(&p, &m);
        let half = target + 0.5 * wrap_pi(deg(12.0) - target);
        assert!((out.desired.pitch_rad - half).abs() < 1e-12, "{} vs {half}", out.desired.pitch_rad);
        m.time_s = switch_s + p.blend_time_s;
        let out = g.update(&p, &m);
        assert!((out.desired.pitch_rad - target).abs() < 1e-12);
        assert!((out.desired.roll_rad - deg(3.0)).abs() < 1e-15);
    }

    /// Without a blend time (guidance.blend_time = 0) the switch carries no offset: the
    /// desired angles at the switch are the new law's own.
    #[test]
    fn without_a_blend_time_the_switch_takes_the_new_laws_angles_at_once() {
        let p = GuidanceParams { blend_time_s: 0.0, ..GuidanceParams::default() };
        let (mut g, m) = before_the_switch_to_injection(&p);
        let out = g.update(&p, &m);
        assert_eq!(out.law, LawKind::Injection);
        assert_eq!(g.blend_start_s, 233.2, "the switch is this sample");
        assert_eq!(out.desired.pitch_rad, delta1_raise_semi_major_axis(0.6, deg(150.0)));
        assert_eq!(out.desired.roll_rad, 0.0);
    }

    /// Every parameter check at its boundaries: the limit itself taken or refused as the
    /// check says (closed or open interval), a value just outside refused naming the FMU
    /// variable, and NaN refused for each.
    #[test]
    fn validate_checks_every_parameter_at_its_boundaries() {
        use std::f64::consts::{FRAC_PI_2, PI};
        type Set = fn(&mut GuidanceParams, f64);
        let eps = 1e-9;
        let d = GuidanceParams::default();
        let lat89 = 89f64.to_radians();
        let cases: [(&str, Set, Vec<f64>, Vec<f64>); 22] = [
            ("guidance.t1", |p, v| p.t1_s = v, vec![0.0], vec![-eps]),
            ("guidance.t2", |p, v| p.t2_s = v, vec![d.t1_s + eps], vec![d.t1_s]),
            ("guidance.theta0", |p, v| p.theta0_rad = v, vec![0.0, FRAC_PI_2], vec![-eps, FRAC_PI_2 + eps]),
            ("guidance.theta1", |p, v| p.theta1_rad = v, vec![0.0, FRAC_PI_2], vec![-eps, FRAC_PI_2 + eps]),
            ("guidance.delta1", |p, v| p.delta1_s = v, vec![0.0], vec![-eps]),
            ("guidance.delta2", |p, v| p.delta2_s = v, vec![0.0], vec![-eps]),
            ("guidance.delta3", |p, v| p.delta3_s = v, vec![0.0], vec![-eps]),
            (
                "guidance.target_altitude",
                |p, v| p.target_altitude_m = v,
                vec![MIN_TARGET_ALTITUDE_M, MAX_TARGET_ALTITUDE_M],
                vec![MIN_TARGET_ALTITUDE_M - 1.0, MAX_TARGET_ALTITUDE_M + 1.0],
            ),
            ("guidance.terminal_time_to_go", |p, v| p.terminal_time_to_go_s = v, vec![eps], vec![0.0]),
            ("guidance.yaw_ascent", |p, v| p.yaw_ascent_rad = v, vec![-1.0, 1.0], vec![]),
            ("guidance.roll", |p, v| p.roll_rad = v, vec![-1.0, 1.0], vec![]),
            ("guidance.k3", |p, v| p.k3 = v, vec![0.0], vec![-eps]),
            ("guidance.target_inclination", |p, v| p.target_inclination_rad = v, vec![0.0, PI], vec![-eps, PI + eps]),
            (
                "guidance.site_latitude",
                |p, v| p.site_latitude_rad = v,
                vec![lat89.next_down(), -lat89.next_down()],
                vec![lat89, -lat89],
            ),
            ("guidance.launch_azimuth", |p, v| p.launch_azimuth_rad = v, vec![PI, -PI], vec![PI + eps, -PI - eps]),
            ("guidance.cutoff_eccentricity", |p, v| p.cutoff_eccentricity = v, vec![eps], vec![0.0, 1.0]),
            (
                "guidance.terminal_eccentricity",
                |p, v| p.terminal_eccentricity = v,
                vec![d.cutoff_eccentricity.next_up(), 1.0 - eps],
                vec![d.cutoff_eccentricity, 1.0],
            ),
            ("guidance.coast_thrust_threshold", |p, v| p.coast_thrust_threshold_n = v, vec![0.0], vec![-eps]),
            ("guidance.blend_time", |p, v| p.blend_time_s = v, vec![0.0], vec![-eps]),
            (
                "guidance.max_injection_pitch",
                |p, v| p.max_injection_pitch_rad = v,
                vec![eps, FRAC_PI_2],
                vec![0.0, FRAC_PI_2 + eps],
            ),
            (
                "guidance.pitch_over_incidence_gain_scale",
                |p, v| p.pitch_over_incidence_gain_scale = v,
                vec![0.0],
                vec![-eps],
            ),
            (
                "guidance.injection_sideslip_gain_scale",
                |p, v| p.injection_sideslip_gain_scale = v,
                vec![0.0],
                vec![-eps],
            ),
        ];
        assert_eq!(d.validate(), Ok(()));
        for (name, set, taken, refused) in &cases {
            let with = |v: f64| {
                let mut p = d;
                set(&mut p, v);
                p.validate()
            };
            for &v in taken {
                assert_eq!(with(v), Ok(()), "{name} = {v}");
            }
            for &v in refused.iter().chain(&[f64::NAN]) {
                assert_eq!(with(v).map_err(|e| e.variable), Err(name.to_string()), "{name} = {v}");
            }
        }
    }

    /// Injection law 2 records the burn's start (for the exhaust velocity of (L4)) at the
    /// first sample that is both powered (thrust above the coast threshold) and has a
    /// positive thrust acceleration, not before.
    #[test]
    fn law_2_records_the_burn_start_at_the_first_powered_sample_with_acceleration() {
        use closed_loop::{target_radius_m, Navigation};
        let p =
            GuidanceParams { injection_law: InjectionLaw::ClosedLoop, blend_time_s: 0.0, ..GuidanceParams::default() };
        let r = target_radius_m(p.target_altitude_m);
        let mut g = injecting(Phase::RaiseSemiMajorAxis);
        let sample = |g: &mut Guidance, t: f64, thrust: f64, accel: f64| {
            let mut m = inputs(t, thrust, 3);
            m.navigation = Some(Navigation {
                position_eci_m: Vector3::new(r - 20e3, 0.0, 0.0),
                velocity_eci_m_s: Vector3::new(30.0, 0.0, 7000.0),
                axial_acceleration_m_s2: accel,
            });
            g.update(&p, &m);
        };
        sample(&mut g, 233.1, 0.0, 5.0);
        assert_eq!(g.burn_start, None, "not powered");
        sample(&mut g, 233.2, 1500.0, 0.0);
        assert_eq!(g.burn_start, None, "no thrust acceleration");
        sample(&mut g, 233.3, 1500.0, 4.0);
        assert_eq!(g.burn_start, Some((233.3, 0.25)));
        assert_eq!(g.phase, Phase::RaiseSemiMajorAxis);
    }

    /// The circularisation's cut-off at its boundaries (law 1): e at the cut-off eccentricity
    /// is not yet below it; the minimum has passed only once it was below the window and e
    /// rose by more than the tolerance.
    #[test]
    fn the_circularisation_cut_off_at_its_boundaries() {
        let p = GuidanceParams::default();
        let phase_after = |min_e: f64, e: f64| {
            let mut g = Guidance { min_eccentricity: min_e, ..injecting(Phase::Circularisation) };
            let mut m = inputs(600.0, 1500.0, 3);
            m.eccentricity = e;
            g.update(&p, &m).phase
        };
        let c = p.cutoff_eccentricity;
        assert_eq!(phase_after(0.01, c), Phase::Circularisation);
        assert_eq!(phase_after(0.01, c.next_down()), Phase::EndOfMission);
        // The rise after the minimum: min below the window, e more than the tolerance above it.
        let w = CUTOFF_WINDOW_ECCENTRICITY;
        let below = w.next_down();
        let at_tolerance = below + CUTOFF_RISE_ECCENTRICITY;
        assert!(at_tolerance > c);
        assert_eq!(phase_after(below, at_tolerance), Phase::Circularisation);
        assert_eq!(phase_after(below, at_tolerance.next_up()), Phase::EndOfMission);
        let at_window_rise = w + CUTOFF_RISE_ECCENTRICITY;
        assert_eq!(
            phase_after(w, at_window_rise.next_up()),
            Phase::Circularisation,
            "the minimum not below the window"
        );
    }

    /// Law 2's hold of (L7) while a bumpless-transfer offset still fades: the desired pitch
    /// is the previous sample's, as in law 1's terminal hold.
    #[test]
    fn law_2_holds_the_previous_desired_pitch_during_a_blend() {
        use closed_loop::{target_radius_m, Navigation};
        let p = GuidanceParams { injection_law: InjectionLaw::ClosedLoop, ..GuidanceParams::default() };
        assert!(p.blend_time_s > 1.0);
        let r = target_radius_m(p.target_altitude_m);
        let g = Guidance { burn_start: Some((300.0, 0.2)), ..injecting(Phase::Circularisation) };
        let mut m = inputs(601.0, 1500.0, 3);
        m.navigation = Some(Navigation {
            position_eci_m: Vector3::new(r - 2e3, 0.0, 0.0),
            velocity_eci_m_s: Vector3::new(5.0, 0.0, 7500.0),
            axial_acceleration_m_s2: 5.0,
        });
        let pitch = pitch_held_during_a_blend(&p, g, m);
        assert!((pitch - 0.3).abs() < 1e-15, "{pitch}");
    }

    /// Powered means a thrust above guidance.coast_thrust_threshold: at exactly the
    /// threshold the stage-2 burn is not yet seen, one newton more it is.
    #[test]
    fn powered_is_a_thrust_above_the_coast_threshold() {
        let p = GuidanceParams::default();
        let mut g = Guidance::default();
        g.update(&p, &inputs(80.0, p.coast_thrust_threshold_n, 2));
        assert!(!g.stage2_burning_seen);
        g.update(&p, &inputs(80.1, p.coast_thrust_threshold_n + 1.0, 2));
        assert!(g.stage2_burning_seen);
    }

    /// The terminal hold while a bumpless-transfer offset still fades: the desired pitch is
    /// the previous sample's (which already carries the offset), not the offset added again.
    #[test]
    fn the_terminal_hold_keeps_the_previous_desired_pitch_during_a_blend() {
        let p = GuidanceParams::default();
        assert!(p.blend_time_s > 1.0);
        let g = Guidance { min_eccentricity: 0.001, ..injecting(Phase::Circularisation) };
        assert!(g.terminal(&p));
        // Terminal only once the eccentricity has been below terminal_eccentricity.
        assert!(!Guidance { min_eccentricity: p.terminal_eccentricity, ..g }.terminal(&p));
        let mut m = inputs(601.0, 1500.0, 3);
        m.eccentricity = 0.001;
        let pitch = pitch_held_during_a_blend(&p, g, m);
        assert!((pitch - 0.3).abs() < 1e-15, "{pitch}");
    }

    /// The latitude from the two attitudes of one body, for sites and attitudes away from
    /// the reference: the start frame of a site at (lat0, lon0) with azimuth A, the local
    /// frame at (lat, lon) at mission time t, any body attitude.
    #[test]
    fn the_latitude_follows_from_the_start_and_geographic_attitudes() {
        use crate::frames::{
            geographic_angles_from_matrix, geographic_from_ecef, rot_x, rot_y, rot_z, start_angles_from_matrix,
        };
        let omega = 7.292115e-5;
        for (lat0, lon0, az, lat, lon, t) in [
            (0.0, -52.8, 8.0, 17.3, -49.0, 420.0),
            (5.2, -52.8, 3.0, -12.0, 10.0, 6000.0),
            (-30.0, 140.0, 170.0, -55.0, 160.0, 900.0),
        ] {
            let a_si = start_from_geographic(deg(az)) * geographic_from_ecef(deg(lat0), deg(lon0));
            let a_gi = geographic_from_ecef(deg(lat), deg(lon) + omega * t);
            let a_bi = rot_x(0.3) * rot_z(0.4) * rot_y(-0.7);
            let start = start_angles_from_matrix(&(a_bi * a_si.transpose()));
            let geographic = geographic_angles_from_matrix(&(a_bi * a_gi.transpose()));
            let got = latitude_from_attitudes(&start, &geographic, deg(lat0), deg(az));
            assert!((got.to_degrees() - lat).abs() < 1e-10, "site ({lat0}, {az}): {} for {lat}", got.to_degrees());
        }
    }

    /// The inertial track angle of a circular orbit of inclination i at a point of argument
    /// of latitude u, from the ECI state, against (i, latitude, the sign of the northward
    /// velocity).
    #[test]
    fn the_inertial_track_angle_follows_from_the_inclination_and_the_latitude() {
        use crate::frames::geographic_from_ecef;
        for (i, u) in [(80.0f64, 10.0f64), (80.0, 150.0), (85.0, 60.0), (97.5, 30.0), (97.5, 200.0), (51.6, -40.0)] {
            let (i, u) = (deg(i), deg(u));
            // Position and velocity directions in the orbital plane (node on the x axis).
            let r = Vector3::new(u.cos(), u.sin() * i.cos(), u.sin() * i.sin());
            let v = Vector3::new(-u.sin(), u.cos() * i.cos(), u.cos() * i.sin());
            let lat = r.z.asin();
            let lon = r.y.atan2(r.x);
            let vg = geographic_from_ecef(lat, lon) * v; // north, up, east
            let chi_i = (-vg.z).atan2(vg.x);
            // An Earth-relative track angle: the inertial one with some eastward speed removed.
            let chi_rel = (-(vg.z - 0.06)).atan2(vg.x);
            let got = inertial_track_angle(i, lat, chi_rel);
            assert!(
                wrap_pi(got - chi_i).abs() < 1e-9,
                "i {} u {}: {} for {}",
                i.to_degrees(),
                u.to_degrees(),
                got.to_degrees(),
                chi_i.to_degrees()
            );
        }
    }

    /// The yaw of (34) heads along the inertial track angle from the attitudes, not along
    /// the Earth-relative track angle of the input.
    #[test]
    fn the_injection_yaw_heads_along_the_inertial_track() {
        let p = GuidanceParams { blend_time_s: 0.0, ..GuidanceParams::default() };
        let mut g = into_circularisation(&p);
        let mut m = inputs(500.0, 1500.0, 3);
        m.eccentricity = 0.01;
        m.inclination_rad = p.target_inclination_rad; // delta_2 = 0
        m.track_chi_rad = deg(-6.0);
        // Start and geographic frames as at lift-off (the azimuth apart): the vehicle is at
        // the site's latitude (0).
        m.start = StartAngles { roll_phi_rad: 0.01, yaw_psi_rad: 0.02, pitch_theta_rad: deg(10.0) };
        let a_bs = crate::frames::body_from_start(&m.start);
        let a_bg = a_bs * start_from_geographic(p.launch_azimuth_rad);
        m.geographic = crate::frames::geographic_angles_from_matrix(&a_bg);
        let out = g.update(&p, &m);
        assert_eq!(out.phase, Phase::Circularisation);
        // At the equator sin(Az) = cos(i): Az = 10 deg for i = 80 deg, chi_i = -10 deg.
        assert!((out.desired.yaw_rad.to_degrees() + 10.0).abs() < 1e-9, "{}", out.desired.yaw_rad.to_degrees());
        assert_eq!(out.sideslip_gain_scale, 0.0);
    }

    /// Terminal guidance: (32) steers the pitch until the eccentricity falls below the
    /// terminal eccentricity; from then on the desired pitch is the previous sample's, held
    /// whatever (32) says, and a rise of e within the tolerance does not release it; the
    /// yaw of (34)-(35) goes on.
    #[test]
    fn the_terminal_guidance_holds_the_desired_pitch() {
        let p = GuidanceParams { blend_time_s: 0.0, ..GuidanceParams::default() };
        let mut g = into_circularisation(&p);
        let mut m = inputs(600.0, 1500.0, 3);
        m.inclination_rad = p.target_inclination_rad;
        let step = |g: &mut Guidance, m: &mut GuidanceInputs, e: f64, big_e_deg: f64| {
            m.eccentricity = e;
            m.eccentric_anomaly_rad = deg(big_e_deg);
            m.time_s += 0.02;
            let out = g.update(&p, m);
            assert_eq!(out.phase, Phase::Circularisation, "e = {e}");
            m.previous_desired = out.desired;
            out
        };
        let e_t = p.terminal_eccentricity;
        for (e, big_e) in [(0.2, -170.0), (0.04, -175.0), (1.01 * e_t, -176.0)] {
            let out = step(&mut g, &mut m, e, big_e);
            assert!(!g.terminal(&p));
            assert!((out.desired.pitch_rad - delta1_decrease_eccentricity(e, deg(big_e))).abs() < 1e-15, "e = {e}");
        }
        let held = delta1_decrease_eccentricity(1.01 * e_t, deg(-176.0));
        // Below the terminal eccentricity the pitch of the last sample stays, while E
        // swings (as it does near a circular orbit) and e rises within the tolerance.
        for (e, big_e) in [(0.7 * e_t, -170.0), (0.004, -150.0), (0.004 + 1e-5, -120.0)] {
            let out = step(&mut g, &mut m, e, big_e);
            assert!(g.terminal(&p));
            assert_eq!(out.desired.pitch_rad, held, "e = {e}");
        }
        // The yaw is still (34)-(35): a change of the inclination moves it.
        m.inclination_rad += deg(0.01);
        let out = step(&mut g, &mut m, 0.004, -120.0);
        let chi = inertial_track_angle(
            m.inclination_rad,
            latitude_from_attitudes(&m.start, &m.geographic, 0.0, p.launch_azimuth_rad),
            0.0,
        );
        let expected = chi + delta2_inclination(p.k3, m.inclination_rad, p.target_inclination_rad) * chi.cos();
        assert!(
            (out.desired.yaw_rad - expected).abs() < 1e-12
                && delta2_inclination(p.k3, m.inclination_rad, p.target_inclination_rad) != 0.0
        );
        assert_eq!(out.desired.pitch_rad, held);
        // A terminal eccentricity not above the cut-off one is refused, by name.
        let bad = GuidanceParams { terminal_eccentricity: 3e-4, ..GuidanceParams::default() };
        assert!(bad
            .validate()
            .unwrap_err()
            .to_string()
            .starts_with("guidance.terminal_eccentricity: must be in (guidance.cutoff_eccentricity"));
    }

    /// Injection law 2's phases: the steering of (L5)-(L6) while the time to go is above
    /// the terminal one (phase 6, whatever Delta3), its elevation held below it (phase 7),
    /// the cut-off when the energy is the target orbit's; law 1 ignores the navigation.
    #[test]
    fn law_2_steers_on_the_time_to_go_and_cuts_off_on_the_energy() {
        use closed_loop::{target_radius_m, Navigation};
        let p = GuidanceParams {
            injection_law: InjectionLaw::ClosedLoop,
            target_altitude_m: 500e3,
            terminal_time_to_go_s: 10.0,
            blend_time_s: 0.0,
            ..GuidanceParams::default()
        };
        let r_t = target_radius_m(500e3);
        let v_t = (crate::environment::constants::EARTH_GM_M3_S2 / r_t).sqrt();
        // On the target radius, climbing at 5 m/s, `missing` m/s below the circular speed,
        // heading north-west (east component negative) at the equator.
        let nav = |missing: f64| Navigation {
            position_eci_m: Vector3::new(r_t, 0.0, 0.0),
            velocity_eci_m_s: Vector3::new(5.0, -(v_t - missing) * 0.2, (v_t - missing) * 0.96f64.sqrt()),
            axial_acceleration_m_s2: 10.0,
        };
        let mut g = Guidance::default();
        g.update(&p, &inputs(100.0, 5e4, 2));
        g.update(&p, &inputs(141.5, 0.0, 2));
        let t = std::cell::Cell::new(233.2);
        let previous = std::cell::Cell::new(DesiredAngles::default());
        let at = |g: &mut Guidance, missing: f64| {
            let mut m = inputs(t.get(), 1500.0, 3);
            m.navigation = Some(nav(missing));
            m.inclination_rad = p.target_inclination_rad;
            m.previous_desired = previous.get();
            t.set(t.get() + 0.02);
            let out = g.update(&p, &m);
            previous.set(out.desired);
            out
        };
        // 1 km/s to go (about 100 s at 10 m/s^2): phase 6, the elevation of (L6), the yaw
        // along the inertial velocity (11.5 deg west of north).
        assert_eq!(at(&mut g, 1000.0).phase, Phase::RaiseSemiMajorAxis);
        let out = at(&mut g, 1000.0);
        assert_eq!((out.phase, out.law), (Phase::RaiseSemiMajorAxis, LawKind::Injection));
        let s = RadialState::of(&nav(1000.0));
        let c = closed_loop::exhaust_velocity_m_s(g.burn_start.unwrap(), t.get() - 0.02, 10.0);
        assert_eq!(c, None, "no mass flow seen");
        let t_go = closed_loop::time_to_go_s(&s, r_t, 10.0, None);
        assert!((95.0..110.0).contains(&t_go), "{t_go}");
        assert_eq!(out.desired.pitch_rad, closed_loop::elevation_rad(&s, r_t, 10.0, t_go, p.max_injection_pitch_rad));
        assert!((out.desired.yaw_rad.to_degrees() - 0.2f64.asin().to_degrees()).abs() < 1e-9);
        // Delta3 is not what ends the raise: 200 s later, still 1 km/s to go.
        t.set(t.get() + 200.0);
        assert_eq!(at(&mut g, 1000.0).phase, Phase::RaiseSemiMajorAxis);
        // 50 m/s to go (5 s below the terminal 10 s): phase 7, the elevation held.
        let before = at(&mut g, 100.0);
        assert_eq!(before.phase, Phase::RaiseSemiMajorAxis);
        let held = at(&mut g, 50.0);
        assert_eq!((held.phase, held.desired.pitch_rad), (Phase::Circularisation, before.desired.pitch_rad));
        assert!(before.desired.pitch_rad.abs() > 1e-3);
        let next = at(&mut g, 40.0);
        assert_eq!((next.phase, next.desired.pitch_rad), (Phase::Circularisation, held.desired.pitch_rad));
        // The energy of the target orbit: cut-off (v = v_T and r = r_T, with 5 m/s of
        // radial speed the energy is a little above the target's).
        let out = at(&mut g, 0.0);
        assert!(out.cut_off && out.phase == Phase::EndOfMission);
        // Law 1 ends the raise on time whatever the navigation says.
        let p1 = GuidanceParams { injection_law: InjectionLaw::TimedRaise, ..p };
        let mut g = Guidance::default();
        g.update(&p1, &inputs(100.0, 5e4, 2));
        g.update(&p1, &inputs(141.5, 0.0, 2));
        let mut m = inputs(233.2, 1500.0, 3);
        m.navigation = Some(nav(0.0));
        m.eccentricity = 0.5;
        assert_eq!(g.update(&p1, &m).phase, Phase::RaiseSemiMajorAxis);
        m.time_s = 233.2 + p1.delta3_s;
        assert_eq!(g.update(&p1, &m).phase, Phase::Circularisation);
        // A negative t1 is refused by name, t1 = 0 (pitch-over from lift-off) taken.
        let early = GuidanceParams { t1_s: -0.5, ..p };
        assert_eq!(early.validate().unwrap_err().variable, "guidance.t1");
        assert_eq!(GuidanceParams { t1_s: 0.0, ..p }.validate(), Ok(()));
        // The Integer parameter and the target altitude are checked by name.
        assert_eq!(InjectionLaw::from_index(2), Ok(InjectionLaw::ClosedLoop));
        assert_eq!(
            InjectionLaw::from_index(3).unwrap_err().to_string(),
            "guidance.injection_law: must be 1 (the paper's timed raise) or 2 (closed loop on the target orbit) (got 3)"
        );
        let bad = GuidanceParams { target_altitude_m: 100e3, ..p };
        assert_eq!(
            bad.validate().unwrap_err().to_string(),
            "guidance.target_altitude: must be within [150, 2000] km (got 100 km)"
        );
        let bad = GuidanceParams { target_altitude_m: f64::NAN, ..p };
        assert!(bad.validate().unwrap_err().to_string().starts_with("guidance.target_altitude: must be finite"));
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
