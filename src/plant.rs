//! The launcher plant as a stepping simulation: the paper's state, the vehicle, the launch
//! frames and the actuator commands, advanced by RK4 sub-steps that land on every table
//! breakpoint and stage event. This is what the `LauncherPlant` FMU wraps.
//!
//! Initial state: the paper's [`InitialConditions`] (the reference mission), or a
//! [`GeneralInitialState`] (geodetic position, NED velocity including zero, attitude relative
//! to NED, body rates relative to the Earth; `PlantConfig::with_general_start`), with which
//! the plant integrates the Cartesian formulation of `dynamics::cartesian` at rest and along
//! the vertical. The Earth is `PlantConfig::earth`; the air is at the height above its
//! ellipsoid.
//!
//! Time: mission time t [s] from lift-off. The vehicle's tables run on mission time until
//! an engine cut-off is commanded; from then on the mass properties are frozen and the
//! main engine gives no thrust.

pub mod model_exchange;

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use crate::dynamics::cartesian::cartesian_rk4_step;
use crate::dynamics::loads::AeroTables;
use crate::dynamics::rhs::{derivative, evaluate, Evaluation};
use crate::dynamics::{FormulationSettings, LaunchFrames, LaunchSite, PaperState, RhsContext, StateVector};
use crate::environment::earth::EarthModel;
use crate::frames::{
    aero_angles_from_matrix, body_from_geographic, body_from_start, start_angles_from_matrix, velocity_from_geographic,
    StartAngles,
};
use crate::integration::{rk4_step_from_first_stage, substeps};
use crate::orbit::{elements_from_state_on, OrbitalElements};
use crate::validation::InvalidParameter;
use crate::vehicle::actuators::{Commands, Deflections};
use crate::vehicle::{VehicleParams, VehicleSegment};

/// Initial conditions at lift-off (the paper's section VI).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InitialConditions {
    /// Geocentric latitude of the pad [rad] (paper: 0). (These initial conditions keep the
    /// paper's sphere: the geodetic pad of a general start is another initial state.)
    pub latitude_rad: f64,
    /// Longitude of the pad [rad].
    pub longitude_rad: f64,
    /// Launch azimuth from north towards east [rad]: the start frame's x axis and the
    /// plane of the pitch-over. The default, 8 deg, gives an 80.4 deg orbit at the end of
    /// the ascent (a due-north launch from the rotating equator gives about 86 deg); the
    /// injection's inclination feedback (35) trims the rest.
    pub azimuth_rad: f64,
    /// Height above the equatorial radius `earth.equatorial_radius_m`, `r - a` [m]
    /// (paper: 1 m); equal to the height above the ellipsoid on the equator only.
    pub altitude_m: f64,
    /// Earth-relative speed along the vehicle axis [m/s] (paper: 1 m/s).
    pub speed_m_s: f64,
    /// Start-frame pitch theta_0 [rad] (paper: 90 deg, vertical).
    pub pitch_rad: f64,
}

impl Default for InitialConditions {
    fn default() -> Self {
        InitialConditions {
            latitude_rad: 0.0,
            longitude_rad: 0.0,
            azimuth_rad: 8f64.to_radians(),
            altitude_m: 1.0,
            speed_m_s: 1.0,
            pitch_rad: 90f64.to_radians(),
        }
    }
}

/// A general initial state (issue 17 item 2): anywhere over the ellipsoid, any
/// Earth-relative velocity (zero included), any attitude, any body rates. When
/// [`PlantConfig::general_initial`] holds one, it replaces [`InitialConditions`]: the start
/// frame is then set up at its position with its yaw as the azimuth.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GeneralInitialState {
    /// Geodetic latitude [rad], within +-89 deg (the paper's spherical coordinates are
    /// singular at the poles).
    pub geodetic_latitude_rad: f64,
    /// Longitude, positive east [rad].
    pub longitude_rad: f64,
    /// Height above the ellipsoid [m], not negative.
    pub altitude_m: f64,
    /// Earth-relative velocity in the local (geodetic) north, east, down axes [m/s].
    pub velocity_ned_m_s: [f64; 3],
    /// Attitude of the body relative to the local north-east-down frame, 3-2-1 Euler
    /// angles yaw, pitch, roll [rad] (`A_B,NED = R_x(roll) R_y(pitch) R_z(yaw)`):
    /// (0, 0, 0) is the body x axis north, z down; pitch 90 deg is nose up.
    pub attitude_ypr_rad: [f64; 3],
    /// Body rates relative to the Earth, body axes [rad/s] (0: at rest on the rotating Earth).
    pub body_rate_wrt_earth_rad_s: [f64; 3],
}

impl GeneralInitialState {
    /// At rest on the ellipsoid at `geodetic_latitude_rad`, `longitude_rad`, `altitude_m`
    /// with the attitude `attitude_ypr_rad`.
    pub fn at_rest(
        geodetic_latitude_rad: f64,
        longitude_rad: f64,
        altitude_m: f64,
        attitude_ypr_rad: [f64; 3],
    ) -> Self {
        GeneralInitialState {
            geodetic_latitude_rad,
            longitude_rad,
            altitude_m,
            velocity_ned_m_s: [0.0; 3],
            attitude_ypr_rad,
            body_rate_wrt_earth_rad_s: [0.0; 3],
        }
    }
}

/// When a flight is declared failed (besides a non-finite state and ground impact).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FailureLimits {
    /// Tumbling: |alpha| or |beta*| above this while the dynamic pressure exceeds
    /// `tumbling_min_dynamic_pressure_pa` [rad].
    pub tumbling_incidence_rad: f64,
    /// Dynamic pressure above which a large incidence is a loss of control [Pa].
    pub tumbling_min_dynamic_pressure_pa: f64,
    /// After the engine cut-off, an altitude below this is an orbit decayed into the
    /// atmosphere [m] (0 disables the check).
    pub reentry_altitude_m: f64,
}

impl Default for FailureLimits {
    fn default() -> Self {
        FailureLimits {
            tumbling_incidence_rad: 45f64.to_radians(),
            tumbling_min_dynamic_pressure_pa: 1000.0,
            reentry_altitude_m: 100e3,
        }
    }
}

/// Everything that defines a plant run.
#[derive(Clone, Debug, PartialEq)]
pub struct PlantConfig {
    pub vehicle: VehicleParams,
    pub initial: InitialConditions,
    /// Largest internal RK4 step [s]; a communication step is cut into equal sub-steps no
    /// longer than this, and at every breakpoint.
    pub max_step_s: f64,
    pub formulation: FormulationSettings,
    pub failure: FailureLimits,
    /// Gravitation constants, ellipsoid and rotation rate (the reference mission's by default).
    pub earth: EarthModel,
    /// A general initial state replacing `initial` (None: `initial`, the paper's).
    pub general_initial: Option<GeneralInitialState>,
}

impl PlantConfig {
    /// The reference vehicle and the paper's initial conditions.
    pub fn reference() -> Self {
        PlantConfig {
            vehicle: VehicleParams::reference(),
            initial: InitialConditions::default(),
            max_step_s: 0.02,
            formulation: FormulationSettings::default(),
            failure: FailureLimits::default(),
            earth: EarthModel::reference(),
            general_initial: None,
        }
    }

    /// This configuration started from `start` instead of `initial`; the Cartesian
    /// formulation's threshold is set to [`crate::dynamics::rhs::CARTESIAN_BELOW_HORIZONTAL_SPEED_M_S`]
    /// unless one is set already.
    pub fn with_general_start(mut self, start: GeneralInitialState) -> Self {
        self.general_initial = Some(start);
        if self.formulation.cartesian_below_horizontal_speed_m_s == 0.0 {
            self.formulation.cartesian_below_horizontal_speed_m_s =
                crate::dynamics::rhs::CARTESIAN_BELOW_HORIZONTAL_SPEED_M_S;
        }
        self
    }

    /// Checks the configuration; the error names the offending field.
    pub fn validate(&self) -> Result<(), InvalidParameter> {
        self.vehicle.validate().map_err(|e| InvalidParameter::new(format!("vehicle.{}", e.path), e.reason))?;
        self.earth.validate()?;
        let ic = &self.initial;
        let finite = [
            ("initial.latitude", ic.latitude_rad),
            ("initial.longitude", ic.longitude_rad),
            ("initial.azimuth", ic.azimuth_rad),
            ("initial.altitude", ic.altitude_m),
            ("initial.speed", ic.speed_m_s),
            ("initial.pitch", ic.pitch_rad),
            ("integration.max_step", self.max_step_s),
        ];
        for (name, v) in finite {
            if !v.is_finite() {
                return Err(InvalidParameter::new(name, format!("must be finite (got {v})")));
            }
        }
        if ic.latitude_rad.abs() >= 89f64.to_radians() {
            return Err(InvalidParameter::new(
                "initial.latitude",
                format!("must be within +-89 deg (got {} deg)", ic.latitude_rad.to_degrees()),
            ));
        }
        if ic.speed_m_s <= 0.0 {
            return Err(InvalidParameter::new(
                "initial.speed",
                format!("must be positive, the quasi-velocity frame needs a velocity (got {})", ic.speed_m_s),
            ));
        }
        if ic.altitude_m < 0.0 {
            return Err(InvalidParameter::new(
                "initial.altitude",
                format!("must not be negative (got {})", ic.altitude_m),
            ));
        }
        if ic.pitch_rad.abs() > 90f64.to_radians() + 1e-12 {
            return Err(InvalidParameter::new(
                "initial.pitch",
                format!("must be within +-90 deg (got {} deg)", ic.pitch_rad.to_degrees()),
            ));
        }
        let threshold = self.formulation.cartesian_below_horizontal_speed_m_s;
        if !(threshold.is_finite() && threshold >= 0.0) {
            return Err(InvalidParameter::new(
                "formulation.cartesian_below_horizontal_speed",
                format!("must be finite and non-negative (got {threshold})"),
            ));
        }
        if let Some(g) = &self.general_initial {
            let named = [
                ("initial.general.geodetic_latitude", g.geodetic_latitude_rad),
                ("initial.general.longitude", g.longitude_rad),
                ("initial.general.altitude", g.altitude_m),
                ("initial.general.velocity_ned.north", g.velocity_ned_m_s[0]),
                ("initial.general.velocity_ned.east", g.velocity_ned_m_s[1]),
                ("initial.general.velocity_ned.down", g.velocity_ned_m_s[2]),
                ("initial.general.attitude_ned.yaw", g.attitude_ypr_rad[0]),
                ("initial.general.attitude_ned.pitch", g.attitude_ypr_rad[1]),
                ("initial.general.attitude_ned.roll", g.attitude_ypr_rad[2]),
                ("initial.general.body_rate_wrt_earth.p", g.body_rate_wrt_earth_rad_s[0]),
                ("initial.general.body_rate_wrt_earth.q", g.body_rate_wrt_earth_rad_s[1]),
                ("initial.general.body_rate_wrt_earth.r", g.body_rate_wrt_earth_rad_s[2]),
            ];
            for (name, v) in named {
                if !v.is_finite() {
                    return Err(InvalidParameter::new(name, format!("must be finite (got {v})")));
                }
            }
            if g.geodetic_latitude_rad.abs() > 89f64.to_radians() {
                return Err(InvalidParameter::new(
                    "initial.general.geodetic_latitude",
                    format!("must be within +-89 deg (got {} deg)", g.geodetic_latitude_rad.to_degrees()),
                ));
            }
            if g.altitude_m < 0.0 {
                return Err(InvalidParameter::new(
                    "initial.general.altitude",
                    format!("must not be negative (got {})", g.altitude_m),
                ));
            }
            if g.attitude_ypr_rad[1].abs() > 90f64.to_radians() + 1e-12 {
                return Err(InvalidParameter::new(
                    "initial.general.attitude_ned.pitch",
                    format!("the pitch must be within +-90 deg (got {} deg)", g.attitude_ypr_rad[1].to_degrees()),
                ));
            }
            let horizontal = g.velocity_ned_m_s[0].hypot(g.velocity_ned_m_s[1]);
            if horizontal <= threshold && threshold == 0.0 {
                return Err(InvalidParameter::new("formulation.cartesian_below_horizontal_speed", format!(
                    "must be positive for a general start without horizontal velocity (the paper's variables have no track angle there; got {threshold})"
                )));
            }
        }
        let f = &self.failure;
        for (name, v) in [
            ("failure.tumbling_incidence", f.tumbling_incidence_rad),
            ("failure.tumbling_min_dynamic_pressure", f.tumbling_min_dynamic_pressure_pa),
            ("failure.reentry_altitude", f.reentry_altitude_m),
        ] {
            if !v.is_finite() || v < 0.0 {
                return Err(InvalidParameter::new(name, format!("must be finite and non-negative (got {v})")));
            }
        }
        if !(self.max_step_s > 0.0 && self.max_step_s <= 1.0) {
            return Err(InvalidParameter::new(
                "integration.max_step",
                format!("must be in (0, 1] s (got {})", self.max_step_s),
            ));
        }
        Ok(())
    }
}

/// Why a flight stopped being a flight.
#[derive(Clone, Debug, PartialEq)]
pub enum FlightFailure {
    /// The altitude went below zero after lift-off.
    GroundImpact { time_s: f64 },
    /// A state became NaN or infinite.
    NonFiniteState { time_s: f64, component: &'static str },
    /// The incidence or sideslip exceeded the tumbling limit under dynamic pressure.
    Tumbling { time_s: f64, incidence_rad: f64, sideslip_rad: f64, dynamic_pressure_pa: f64 },
    /// After the cut-off the vehicle came down into the atmosphere.
    OrbitDecay { time_s: f64, altitude_m: f64 },
}

impl std::fmt::Display for FlightFailure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            FlightFailure::GroundImpact { time_s } => write!(f, "ground impact at t = {time_s:.3} s"),
            FlightFailure::NonFiniteState { time_s, component } => {
                write!(f, "state '{component}' became non-finite at t = {time_s:.3} s")
            }
            FlightFailure::Tumbling { time_s, incidence_rad, sideslip_rad, dynamic_pressure_pa } => write!(
                f,
                "tumbling at t = {time_s:.3} s: incidence {:.1} deg, sideslip {:.1} deg at a dynamic pressure of {:.2} kPa",
                incidence_rad.to_degrees(),
                sideslip_rad.to_degrees(),
                dynamic_pressure_pa / 1e3
            ),
            FlightFailure::OrbitDecay { time_s, altitude_m } => {
                write!(f, "orbit decayed into the atmosphere: altitude {:.1} km at t = {time_s:.3} s after the cut-off", altitude_m / 1e3)
            }
        }
    }
}

/// Everything a user of the plant reads after a step (the figures 5-7 quantities and more).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PlantOutputs {
    pub time_s: f64,
    pub state: PaperState,
    /// Geometric height above the reference ellipsoid [m] (the atmosphere's altitude; the
    /// ground is at 0).
    pub altitude_m: f64,
    /// Geodetic latitude [rad] (of the ellipsoid's normal; `state.latitude_rad` is the
    /// geocentric one).
    pub geodetic_latitude_rad: f64,
    /// Geocentric height `r - a` above the equatorial radius [m] (`state.radius_m - a`).
    pub geocentric_altitude_m: f64,
    /// Earth-relative velocity in the local geodetic north, east, down axes [m/s].
    pub velocity_ned_m_s: Vector3<f64>,
    pub mach: f64,
    pub dynamic_pressure_pa: f64,
    pub mass_kg: f64,
    pub thrust_n: f64,
    pub stage: u32,
    pub engine_cut_off: bool,
    pub orbit: OrbitalElements,
    pub position_eci_m: Vector3<f64>,
    pub velocity_eci_m_s: Vector3<f64>,
    /// Axial load factor (non-gravitational acceleration along body x) [m/s^2].
    pub axial_acceleration_m_s2: f64,
}

/// The quantities NASA's NESC check-cases compare that the stepping does not keep
/// ([`Plant::check_case_outputs`]): computed on request from the current state, so they cost
/// nothing on the stepping path (the FMU evaluates them on the first read after a step).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct CheckCaseOutputs {
    /// Attitude of the body relative to the local geodetic north-east-down frame, 3-2-1
    /// Euler angles yaw, pitch, roll [rad] (`A_B,NED = R_x(roll) R_y(pitch) R_z(yaw)`, the
    /// convention of [`GeneralInitialState::attitude_ypr_rad`]); yaw and roll in (-pi, pi],
    /// pitch in [-pi/2, pi/2].
    pub attitude_ned_ypr_rad: [f64; 3],
    /// Air density of US-76 at the height above the ellipsoid [kg/m^3].
    pub air_density_kg_m3: f64,
    /// Speed of sound there [m/s].
    pub speed_of_sound_m_s: f64,
    /// Magnitude of the gravitation of the run's model (`formulation.gravity`: none, point
    /// mass or J2) at the vehicle [m/s^2], without the centrifugal term (NESC's
    /// `localGravity`).
    pub gravitation_m_s2: f64,
    /// Aerodynamic force alone, body axes (x nose, y, z) [N].
    pub aero_force_body_n: Vector3<f64>,
}

/// The stepping plant.
#[derive(Clone, Debug)]
pub struct Plant {
    config: PlantConfig,
    frames: LaunchFrames,
    /// `config.vehicle.aero` prepared once for the right-hand side.
    aero: AeroTables,
    breakpoints: Vec<f64>,
    /// The vehicle's table pieces between consecutive breakpoints (index i covers
    /// `[breakpoints[i-1], breakpoints[i]]`; 0 is before the first, the last after the last).
    segments: Vec<VehicleSegment>,
    /// [`VehicleParams::stage_number`] on each of those pieces (separations are
    /// breakpoints, so it is constant on a piece): looked up instead of walking the events.
    piece_stages: Vec<u32>,
    time_s: f64,
    state: StateVector,
    commands: Commands,
    cut_off_at_s: Option<f64>,
    outputs: PlantOutputs,
    /// The right-hand side at the current time and state, made with the outputs (which
    /// need its loads anyway): the next step's first RK4 stage when its first sub-step uses
    /// the same table piece ([`FirstStage`]).
    first_stage: Option<FirstStage>,
}

/// A right-hand-side evaluation kept for the next step's first stage, with what it was
/// made on besides the time and state (both of which only change through
/// [`Plant::accept`] and the other callers of [`Plant::refresh_outputs`], which replace it):
/// the table piece. The commands enter only the actuator rates, which are recomputed.
#[derive(Clone, Copy, Debug)]
struct FirstStage {
    piece: PieceKey,
    derivative: StateVector,
}

/// Which table piece [`Plant::segment_at`] gives: the index of the piece and the cut-off
/// time that freezes it.
#[derive(Clone, Copy, Debug, PartialEq)]
struct PieceKey {
    index: usize,
    cut_off_at_s: Option<f64>,
}

impl Plant {
    /// Builds the plant at lift-off. Fails with the field's name when the configuration is
    /// invalid.
    pub fn new(config: PlantConfig) -> Result<Self, InvalidParameter> {
        config.validate()?;
        let ic = config.initial;
        let site = match &config.general_initial {
            None => LaunchSite {
                latitude_rad: ic.latitude_rad,
                longitude_rad: ic.longitude_rad,
                azimuth_rad: ic.azimuth_rad,
            },
            Some(g) => {
                let p = config.earth.position_from_geodetic(g.geodetic_latitude_rad, g.longitude_rad, g.altitude_m);
                LaunchSite {
                    latitude_rad: p.z.atan2(p.x.hypot(p.y)),
                    longitude_rad: g.longitude_rad,
                    azimuth_rad: g.attitude_ypr_rad[0],
                }
            }
        };
        let frames = LaunchFrames::with_rotation_rate(site, config.earth.rotation_rate_rad_s);
        let breakpoints = config.vehicle.breakpoint_times();
        let segments = piece_table(&config.vehicle, &breakpoints);
        // The stage is right-continuous, so a piece's is the one at the breakpoint it starts at.
        let piece_stages = std::iter::once(f64::NEG_INFINITY)
            .chain(breakpoints.iter().copied())
            .map(|t| config.vehicle.stage_number(t))
            .collect();
        let aero = AeroTables::new(&config.vehicle.aero);
        let state = match &config.general_initial {
            None => initial_state(&ic, &frames, &config.earth).to_vector(),
            Some(g) => general_initial_state(g, &frames, &config.earth).to_vector(),
        };
        let mut plant = Plant {
            config,
            frames,
            aero,
            breakpoints,
            segments,
            piece_stages,
            time_s: 0.0,
            state,
            commands: Commands::default(),
            cut_off_at_s: None,
            outputs: PlantOutputs::default(),
            first_stage: None,
        };
        plant.refresh_outputs();
        Ok(plant)
    }

    /// Builds the plant at an arbitrary time and state (for verification runs that start
    /// in flight or in orbit). The launch site of `config.initial` still fixes the start frame.
    pub fn with_state(config: PlantConfig, time_s: f64, state: PaperState) -> Result<Self, InvalidParameter> {
        let mut plant = Plant::new(config)?;
        plant.time_s = time_s;
        plant.state = state.to_vector();
        plant.refresh_outputs();
        Ok(plant)
    }

    pub fn config(&self) -> &PlantConfig {
        &self.config
    }
    pub fn frames(&self) -> &LaunchFrames {
        &self.frames
    }
    /// The vehicle's aerodynamic tables as the right-hand side evaluates them.
    pub fn aero_tables(&self) -> &AeroTables {
        &self.aero
    }
    pub fn time_s(&self) -> f64 {
        self.time_s
    }
    pub fn state_vector(&self) -> &StateVector {
        &self.state
    }
    pub fn state(&self) -> PaperState {
        PaperState::from_vector(&self.state)
    }
    pub fn outputs(&self) -> &PlantOutputs {
        &self.outputs
    }
    pub fn commands(&self) -> Commands {
        self.commands
    }
    pub fn cut_off_time_s(&self) -> Option<f64> {
        self.cut_off_at_s
    }

    /// Sets the actuator commands u_l, u_m, u_n held over the next step.
    pub fn set_commands(&mut self, commands: Commands) {
        self.commands = commands;
    }

    /// Commands the main-engine cut-off now (irreversible).
    pub fn cut_off_engine(&mut self) {
        if self.cut_off_at_s.is_none() {
            self.cut_off_at_s = Some(self.time_s);
            self.refresh_outputs();
        }
    }

    /// Restores a plant from its raw parts (used by FMU state restore).
    pub fn restore(&mut self, time_s: f64, state: StateVector, commands: Commands, cut_off_at_s: Option<f64>) {
        self.time_s = time_s;
        self.state = state;
        self.commands = commands;
        self.cut_off_at_s = cut_off_at_s;
        self.refresh_outputs();
    }

    /// The vehicle's table piece in force at `t_s` (frozen after a cut-off). At a
    /// breakpoint this is the piece after it. [`Plant::step`] takes a sub-step's at its
    /// midpoint; public for the Model Exchange form's tests (the same piece, bit for bit).
    pub fn segment_at(&self, t_s: f64) -> VehicleSegment {
        match self.cut_off_at_s {
            Some(tc) => self.piece(tc).frozen(tc),
            None => self.piece(t_s),
        }
    }

    fn piece(&self, t_s: f64) -> VehicleSegment {
        self.segments[self.piece_index(t_s)]
    }

    fn piece_index(&self, t_s: f64) -> usize {
        self.breakpoints.partition_point(|&b| b <= t_s)
    }

    /// The stage the vehicle is on now ([`VehicleParams::stage_number`] of the current
    /// time; not frozen by a cut-off).
    fn stage(&self) -> u32 {
        self.stage_at(self.time_s)
    }

    fn stage_at(&self, t_s: f64) -> u32 {
        self.piece_stages[self.piece_index(t_s)]
    }

    /// The key of [`Plant::segment_at`]`(t_s)`.
    fn piece_key(&self, t_s: f64) -> PieceKey {
        PieceKey { index: self.piece_index(self.cut_off_at_s.unwrap_or(t_s)), cut_off_at_s: self.cut_off_at_s }
    }

    /// The NESC check-cases' quantities at the current time and state (one right-hand-side
    /// evaluation for the loads; not used by the stepping).
    pub fn check_case_outputs(&self) -> CheckCaseOutputs {
        use crate::dynamics::GravityModel;
        let loads = self.evaluate_now().loads;
        let s = PaperState::from_vector(&self.state);
        let earth = &self.config.earth;
        let r_eci = self.outputs.position_eci_m;
        // A_BI = A_BS A_SI; the local geodetic NED frame at the inertial longitude.
        let a_bi = body_from_start(&s.start) * self.frames.start_from_eci;
        let (sl, cl) = self.outputs.geodetic_latitude_rad.sin_cos();
        let (so, co) = r_eci.y.atan2(r_eci.x).sin_cos();
        let a_ned_i = nalgebra::Matrix3::new(-sl * co, -sl * so, cl, -so, co, 0.0, -cl * co, -cl * so, -sl);
        let a = a_bi * a_ned_i.transpose();
        let attitude_ned_ypr_rad =
            [a[(0, 1)].atan2(a[(0, 0)]), (-a[(0, 2)]).clamp(-1.0, 1.0).asin(), a[(1, 2)].atan2(a[(2, 2)])];
        let r = r_eci.norm();
        let gravitation_m_s2 = match self.config.formulation.gravity {
            GravityModel::None => 0.0,
            GravityModel::PointMass => earth.gm_m3_s2 / (r * r),
            GravityModel::J2 => earth.j2_gravity_cartesian(&r_eci).norm(),
        };
        CheckCaseOutputs {
            attitude_ned_ypr_rad,
            air_density_kg_m3: loads.atmosphere.density_kg_m3,
            speed_of_sound_m_s: loads.atmosphere.speed_of_sound_m_s,
            gravitation_m_s2,
            aero_force_body_n: loads.aero_force_body_n,
        }
    }

    /// Propellant left in the stage the vehicle is on [kg] (loaded minus burned, from the
    /// thrust table and the specific impulse, up to the cut-off if one was commanded).
    pub fn propellant_remaining_kg(&self) -> f64 {
        let stage = self.stage() as usize;
        let t_table = self.cut_off_at_s.unwrap_or(self.time_s);
        self.config
            .vehicle
            .stages
            .get(stage.wrapping_sub(1))
            .map_or(0.0, |s| s.propellant_kg - s.burned_propellant_until_kg(t_table))
    }

    /// Integrates exactly to `time + h` with the commands held. On failure the plant keeps
    /// the state and time it had before the step (the last good ones) and returns what
    /// happened and when.
    pub fn step(&mut self, h: f64) -> Result<(), FlightFailure> {
        let t0 = self.time_s;
        let t1 = t0 + h;
        let mut x = self.state;
        let mut kept = self.first_stage.take();
        for (ta, tb) in substeps(t0, t1, self.config.max_step_s, &self.breakpoints) {
            // The table piece of a sub-step is the one containing its midpoint: sub-steps
            // never cross a breakpoint, but one may start a rounding error before it.
            let t_mid = 0.5 * (ta + tb);
            let segment = self.segment_at(t_mid);
            let ctx = self.rhs_context(&segment);
            let threshold = self.config.formulation.cartesian_below_horizontal_speed_m_s;
            if threshold > 0.0 && (x[0] * x[1].cos()).abs() < threshold {
                // At rest or along the vertical: the Cartesian formulation for the whole sub-step.
                kept = None;
                let x_new = cartesian_rk4_step(ta, &x, tb - ta, &ctx);
                if let Some(i) = x_new.iter().position(|v| !v.is_finite()) {
                    return Err(FlightFailure::NonFiniteState { time_s: tb, component: PaperState::NAMES[i] });
                }
                x = x_new;
                self.sync_angle_sets(&mut x, tb);
                self.check_flight(&x, tb)?;
                continue;
            }
            let mut f = |t: f64, x: &StateVector| derivative(t, x, &ctx);
            // The first stage of the first sub-step is the evaluation made with the outputs
            // at (t0, state) when it was made on this sub-step's table piece (all but a
            // sub-step that starts a rounding error before a breakpoint); only its actuator
            // rates depend on the commands set since.
            let k1 = match kept.take() {
                Some(k) if k.piece == self.piece_key(t_mid) => with_actuator_rates(k.derivative, &x, &ctx),
                _ => f(ta, &x),
            };
            let x_new = rk4_step_from_first_stage(&mut f, ta, &x, tb - ta, k1);
            if let Some(i) = x_new.iter().position(|v| !v.is_finite()) {
                return Err(FlightFailure::NonFiniteState { time_s: tb, component: PaperState::NAMES[i] });
            }
            x = x_new;
            self.sync_angle_sets(&mut x, tb);
            self.check_flight(&x, tb)?;
        }
        self.accept(t1, x);
        Ok(())
    }

    /// The failure criteria after a sub-step ending at `t_s` in state `x`.
    fn check_flight(&self, x: &StateVector, t_s: f64) -> Result<(), FlightFailure> {
        // The height above the ellipsoid is never below the height above the equatorial
        // radius (the ellipsoid lies inside that sphere): the conversion is only needed
        // when the latter is below a limit.
        let earth = &self.config.earth;
        let above_sphere_m = x[5] - earth.equatorial_radius_m;
        let needs_height = above_sphere_m < 0.0
            || (self.cut_off_at_s.is_some() && above_sphere_m < self.config.failure.reentry_altitude_m)
            || x[17].abs().max(x[16].abs()) >= self.config.failure.tumbling_incidence_rad - 1e-9;
        let altitude_m = if needs_height {
            let (s, c) = x[3].sin_cos();
            earth.height_above_ellipsoid_m(x[5] * c, x[5] * s)
        } else {
            above_sphere_m
        };
        if altitude_m < 0.0 {
            return Err(FlightFailure::GroundImpact { time_s: t_s });
        }
        let lim = &self.config.failure;
        // Wrapping the angles (two fmod calls) cannot make them exceed the limit when they are
        // already inside it by more than the wrap's rounding (the usual case: skip it).
        let margin = 1e-9;
        if x[17].abs().max(x[16].abs()) < lim.tumbling_incidence_rad - margin
            && lim.tumbling_incidence_rad < std::f64::consts::PI
        {
            return self.check_decay(altitude_m, t_s);
        }
        let (alpha, beta) = (crate::frames::wrap_pi(x[17]), crate::frames::wrap_pi(x[16]));
        if alpha.abs().max(beta.abs()) > lim.tumbling_incidence_rad {
            let q = 0.5 * crate::environment::atmosphere::us76(altitude_m).density_kg_m3 * x[0] * x[0];
            if q > lim.tumbling_min_dynamic_pressure_pa {
                return Err(FlightFailure::Tumbling {
                    time_s: t_s,
                    incidence_rad: alpha,
                    sideslip_rad: beta,
                    dynamic_pressure_pa: q,
                });
            }
        }
        self.check_decay(altitude_m, t_s)
    }

    fn check_decay(&self, altitude_m: f64, t_s: f64) -> Result<(), FlightFailure> {
        if self.cut_off_at_s.is_some() && altitude_m < self.config.failure.reentry_altitude_m {
            return Err(FlightFailure::OrbitDecay { time_s: t_s, altitude_m });
        }
        Ok(())
    }

    fn accept(&mut self, t: f64, x: StateVector) {
        self.time_s = t;
        self.state = x;
        self.refresh_outputs();
    }

    /// Keeps the three angle sets away from their singularities (see
    /// [`crate::dynamics::rhs`]): the geographic angles are slaved to the start-frame
    /// attitude near theta_g = +-90 deg; the start-frame angles are re-initialised from the
    /// geographic ones near psi = +-90 deg (in a tumbling coast; the two singularities are
    /// never reached together on a near-polar orbit, whose start-frame z axis stays
    /// horizontal); the aerodynamic angles are re-initialised from the attitude and the
    /// velocity near beta* = +-90 deg (in a coast the body does not follow the velocity).
    fn sync_angle_sets(&self, x: &mut StateVector, t_s: f64) {
        keep_climb_angle_on_principal_branch(x);
        let f = &self.config.formulation;
        let geographic_slaved = x[14].abs() > f.geographic_sync_above_pitch_rad;
        let start_singular = x[10].abs() > f.start_resync_above_yaw_rad;
        let aero_singular = x[16].abs() > f.aero_resync_above_sideslip_rad;
        if !(geographic_slaved || start_singular || aero_singular) {
            return;
        }
        let mut s = PaperState::from_vector(x);
        if geographic_slaved {
            s.geographic = self.frames.geographic_angles_from_start(&s, t_s);
        } else if start_singular {
            let a_bi = body_from_geographic(&s.geographic)
                * self.frames.geographic_from_eci(s.latitude_rad, s.longitude_rad, t_s);
            s.start = start_angles_from_matrix(&(a_bi * self.frames.start_from_eci.transpose()));
        }
        if aero_singular {
            let a_bi = body_from_start(&s.start) * self.frames.start_from_eci;
            let a_bg = a_bi * self.frames.geographic_from_eci(s.latitude_rad, s.longitude_rad, t_s).transpose();
            s.aero = aero_angles_from_matrix(
                &(a_bg * velocity_from_geographic(s.climb_gamma_rad, s.track_chi_rad).transpose()),
            );
        }
        *x = s.to_vector();
    }

    /// What the right-hand side needs besides time and state, on a given table piece.
    fn rhs_context<'a>(&'a self, segment: &'a VehicleSegment) -> RhsContext<'a> {
        RhsContext {
            vehicle: &self.config.vehicle,
            aero: &self.aero,
            segment,
            frames: &self.frames,
            earth: &self.config.earth,
            settings: &self.config.formulation,
            commands: self.commands,
        }
    }

    /// One evaluation of the right-hand side at the current state (for outputs and tests).
    pub fn evaluate_now(&self) -> Evaluation {
        let segment = self.segment_at(self.time_s);
        evaluate(self.time_s, &self.state, &self.rhs_context(&segment))
    }

    fn refresh_outputs(&mut self) {
        // The outputs need the loads; the whole evaluation they come from is kept as the
        // next step's first RK4 stage (see `FirstStage`), so a step costs four
        // right-hand-side evaluations in all.
        let segment = self.segment_at(self.time_s);
        let evaluation = evaluate(self.time_s, &self.state, &self.rhs_context(&segment));
        self.first_stage = Some(FirstStage { piece: self.piece_key(self.time_s), derivative: evaluation.derivative });
        let loads = evaluation.loads;
        let s = PaperState::from_vector(&self.state);
        // The evaluation's sines and cosines of the state's angles and its point on the
        // ellipsoid (the same bits as computing them again here).
        let (sin_cos_climb, sin_cos_track) = (evaluation.sin_cos_climb, evaluation.sin_cos_track);
        let (position_eci_m, velocity_eci_m_s) =
            inertial_state_sc(&s, &self.frames, self.time_s, sin_cos_climb, sin_cos_track, evaluation.sin_cos_latitude);
        let earth = &self.config.earth;
        let geodetic_latitude_rad = evaluation.ellipsoid.latitude_rad();
        // The geocentric G frame (north, up, east) turned about east by the geodetic minus the
        // geocentric latitude gives the geodetic north and up.
        let ((sg, cg), (sc, cc)) = (sin_cos_climb, sin_cos_track);
        let (v_north_c, v_up_c, v_east) = (s.speed_m_s * cg * cc, s.speed_m_s * sg, -s.speed_m_s * cg * sc);
        let (sd, cd) = (geodetic_latitude_rad - s.latitude_rad).sin_cos();
        let velocity_ned_m_s = Vector3::new(cd * v_north_c - sd * v_up_c, v_east, -(cd * v_up_c + sd * v_north_c));
        self.outputs = PlantOutputs {
            time_s: self.time_s,
            state: s,
            altitude_m: loads.altitude_m,
            geodetic_latitude_rad,
            geocentric_altitude_m: s.radius_m - earth.equatorial_radius_m,
            velocity_ned_m_s,
            mach: loads.mach,
            dynamic_pressure_pa: loads.dynamic_pressure_pa,
            mass_kg: loads.mass.mass_kg,
            thrust_n: loads.thrust_n,
            stage: self.stage(),
            engine_cut_off: self.cut_off_at_s.is_some(),
            orbit: elements_from_state_on(
                earth.gm_m3_s2,
                earth.equatorial_radius_m,
                &position_eci_m,
                &velocity_eci_m_s,
            ),
            position_eci_m,
            velocity_eci_m_s,
            axial_acceleration_m_s2: loads.force_body_n.x / loads.mass.mass_kg,
        };
    }
}

/// `derivative` (made at state `x` with other commands) with the actuator rates of
/// relation (36) for `ctx`'s commands: the only part of the right-hand side that depends
/// on them.
fn with_actuator_rates(derivative: StateVector, x: &StateVector, ctx: &RhsContext) -> StateVector {
    let mut d = PaperState::from_vector(&derivative);
    d.deflections = ctx.vehicle.actuators.rates(&PaperState::from_vector(x).deflections, &ctx.commands);
    d.to_vector()
}

/// The table pieces for every interval between breakpoints (see [`Plant::segment_at`]).
fn piece_table(vehicle: &VehicleParams, breakpoints: &[f64]) -> Vec<VehicleSegment> {
    let mut probes = Vec::with_capacity(breakpoints.len() + 1);
    match breakpoints.first() {
        Some(&b) => probes.push(b - 1.0),
        None => probes.push(0.0),
    }
    // Each interior piece at its midpoint, or at its start when the midpoint rounds to its
    // end (breakpoints one ulp apart); `segment` takes the piece after a breakpoint.
    probes.extend(breakpoints.windows(2).map(|w| {
        let mid = 0.5 * (w[0] + w[1]);
        if mid < w[1] {
            mid
        } else {
            w[0]
        }
    }));
    if let Some(&b) = breakpoints.last() {
        probes.push(b + 1.0);
    }
    probes.into_iter().map(|t| vehicle.segment(t)).collect()
}

/// The paper's state at lift-off from the initial conditions: start-frame attitude
/// (phi, psi, theta) = (0, 0, theta_0), velocity along the body axis, body rates equal to
/// the Earth's rotation (the vehicle stands on the rotating pad), geographic and
/// aerodynamic angles computed from the attitude matrices. The pad is at `earth`'s
/// equatorial radius plus `ic.altitude_m`.
pub fn initial_state(ic: &InitialConditions, frames: &LaunchFrames, earth: &EarthModel) -> PaperState {
    let start = StartAngles { roll_phi_rad: 0.0, yaw_psi_rad: 0.0, pitch_theta_rad: ic.pitch_rad };
    let a_bs = body_from_start(&start);
    let mut s = PaperState {
        speed_m_s: ic.speed_m_s,
        climb_gamma_rad: ic.pitch_rad,
        track_chi_rad: -ic.azimuth_rad,
        latitude_rad: ic.latitude_rad,
        longitude_rad: ic.longitude_rad,
        radius_m: earth.equatorial_radius_m + ic.altitude_m,
        body_rate_rad_s: a_bs * frames.earth_rate_start_rad_s,
        start,
        deflections: Deflections::default(),
        ..Default::default()
    };
    s.geographic = frames.geographic_angles_from_start(&s, 0.0);
    // The aerodynamic angles come from the attitude matrix itself: at exactly vertical
    // flight the geographic angles are degenerate and would lose the roll/heading split.
    let a_bg =
        a_bs * frames.start_from_eci * frames.geographic_from_eci(s.latitude_rad, s.longitude_rad, 0.0).transpose();
    s.aero =
        aero_angles_from_matrix(&(a_bg * velocity_from_geographic(s.climb_gamma_rad, s.track_chi_rad).transpose()));
    s
}

/// The paper's state of a general initial state (at mission time 0, where ECI = ECEF):
/// position from the geodetic coordinates, Earth-relative velocity from its NED components,
/// attitude `A_BI = R_x(roll) R_y(pitch) R_z(yaw) A_NED,I`, inertial body rates = the rates
/// relative to the Earth + the Earth's rate in body axes; then
/// [`paper_state_from_inertial`] (which gives a velocity of 0 the body x direction).
pub fn general_initial_state(g: &GeneralInitialState, frames: &LaunchFrames, earth: &EarthModel) -> PaperState {
    use crate::frames::{rot_x, rot_y, rot_z};
    let r = earth.position_from_geodetic(g.geodetic_latitude_rad, g.longitude_rad, g.altitude_m);
    let (sl, cl) = g.geodetic_latitude_rad.sin_cos();
    let (so, co) = g.longitude_rad.sin_cos();
    let a_ned_i = nalgebra::Matrix3::new(
        -sl * co,
        -sl * so,
        cl, // north
        -so,
        co,
        0.0, // east
        -cl * co,
        -cl * so,
        -sl, // down
    );
    let [vn, ve, vd] = g.velocity_ned_m_s;
    let omega = earth.rotation_vector_rad_s();
    let v_eci = a_ned_i.transpose() * Vector3::new(vn, ve, vd) + omega.cross(&r);
    let [yaw, pitch, roll] = g.attitude_ypr_rad;
    let a_bi = rot_x(roll) * rot_y(pitch) * rot_z(yaw) * a_ned_i;
    let w = Vector3::from(g.body_rate_wrt_earth_rad_s) + a_bi * omega;
    paper_state_from_inertial(&r, &v_eci, &a_bi, &w, frames, 0.0)
}

/// Inertial (ECI) position and velocity of the paper's state at mission time `t_s`.
pub fn inertial_state(s: &PaperState, frames: &LaunchFrames, t_s: f64) -> (Vector3<f64>, Vector3<f64>) {
    inertial_state_sc(s, frames, t_s, s.climb_gamma_rad.sin_cos(), s.track_chi_rad.sin_cos(), s.latitude_rad.sin_cos())
}

/// [`inertial_state`] from the sines and cosines of the state's climb angle, track angle
/// and latitude (the output refresh has them from its evaluation).
#[inline]
fn inertial_state_sc(
    s: &PaperState,
    frames: &LaunchFrames,
    t_s: f64,
    (sg, cg): (f64, f64),
    (sc, cc): (f64, f64),
    (sp, cp): (f64, f64),
) -> (Vector3<f64>, Vector3<f64>) {
    let a_gi = frames.geographic_from_eci_sc((sp, cp), s.longitude_rad, t_s);
    let v = s.speed_m_s;
    let r = s.radius_m;
    let v_rel_g = Vector3::new(v * cg * cc, v * sg, -v * cg * sc);
    let transport_g = Vector3::new(0.0, 0.0, frames.earth_rotation_rate_rad_s * r * cp);
    let a_ig = a_gi.transpose();
    (a_ig * Vector3::new(0.0, r, 0.0), a_ig * (v_rel_g + transport_g))
}

/// The inverse of [`inertial_state`]: the paper's state for an inertial position,
/// velocity, attitude `A_BI` (ECI to body) and body rates at mission time `t_s`.
/// The actuator deflections are zero. Used to start verification runs anywhere, and by
/// the Cartesian formulation after each of its sub-steps. A zero Earth-relative velocity
/// has no direction: gamma and chi are then those of the body x axis (so alpha = beta* = 0).
/// The latitude is geocentric, the longitude `atan2(y, x) - Omega t` (not wrapped).
pub fn paper_state_from_inertial(
    position_eci_m: &Vector3<f64>,
    velocity_eci_m_s: &Vector3<f64>,
    body_from_eci: &nalgebra::Matrix3<f64>,
    body_rate_rad_s: &Vector3<f64>,
    frames: &LaunchFrames,
    t_s: f64,
) -> PaperState {
    use crate::frames::{geographic_angles_from_matrix, start_angles_from_matrix};
    let r = position_eci_m.norm();
    let latitude_rad = (position_eci_m.z / r).asin();
    let inertial_longitude = position_eci_m.y.atan2(position_eci_m.x);
    let longitude_rad = inertial_longitude - frames.earth_rotation_rate_rad_s * t_s;
    let a_gi = frames.geographic_from_eci(latitude_rad, longitude_rad, t_s);
    let omega = Vector3::new(0.0, 0.0, frames.earth_rotation_rate_rad_s);
    let v_rel_g = a_gi * (velocity_eci_m_s - omega.cross(position_eci_m));
    let speed_m_s = v_rel_g.norm();
    let a_bg = body_from_eci * a_gi.transpose();
    let (climb_gamma_rad, track_chi_rad) = if speed_m_s > 0.0 {
        ((v_rel_g.y / speed_m_s).clamp(-1.0, 1.0).asin(), (-v_rel_g.z).atan2(v_rel_g.x))
    } else {
        let x_body_g = a_bg.row(0).transpose();
        (x_body_g.y.clamp(-1.0, 1.0).asin(), (-x_body_g.z).atan2(x_body_g.x))
    };
    let a_bs = body_from_eci * frames.start_from_eci.transpose();
    let a_bv = a_bg * velocity_from_geographic(climb_gamma_rad, track_chi_rad).transpose();
    PaperState {
        speed_m_s,
        climb_gamma_rad,
        track_chi_rad,
        latitude_rad,
        longitude_rad,
        radius_m: r,
        body_rate_rad_s: *body_rate_rad_s,
        start: start_angles_from_matrix(&a_bs),
        geographic: geographic_angles_from_matrix(&a_bg),
        aero: aero_angles_from_matrix(&a_bv),
        deflections: Deflections::default(),
    }
}

/// Keeps the climb angle within [-90, 90] deg, where chi is the track angle the guidance
/// reads. When the velocity passes through the vertical (a lateral push in the vertical
/// rise, a velocity tipped backwards by a nozzle bias), relation (1)'s gamma equation
/// integrates straight through 90 deg with chi held by the regularisation near the
/// vertical: the state then describes the same velocity on the mirrored branch
/// (gamma > 90 deg, chi 180 deg away from the direction of flight). The same velocity on
/// the principal branch is gamma' = +-180 deg - gamma, chi' = chi + 180 deg; with
/// `A_VG = R_z(gamma) R_y(chi)` that turns the quasi-velocity frame by 180 deg about the
/// velocity, `A_V'G = R_x(pi) A_VG`, so `A_BV' = R_z(alpha) R_y(beta*) R_x(mu - pi)`:
/// alpha and beta* are unchanged and the bank mu moves by 180 deg. Nothing physical changes.
pub(crate) fn keep_climb_angle_on_principal_branch(x: &mut StateVector) {
    use std::f64::consts::{FRAC_PI_2, PI};
    let gamma = x[1];
    if gamma.abs() <= FRAC_PI_2 || !gamma.is_finite() {
        return;
    }
    let gamma = crate::frames::wrap_pi(gamma);
    if gamma.abs() > FRAC_PI_2 {
        x[1] = PI.copysign(gamma) - gamma;
        x[2] = crate::frames::wrap_pi(x[2] + PI);
        x[15] = crate::frames::wrap_pi(x[15] - PI);
    } else {
        x[1] = gamma;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::frames::{body_from_velocity, velocity_from_geographic, AeroAngles};

    /// The per-piece stage table gives `VehicleParams::stage_number` at every time: on and
    /// one ulp either side of every breakpoint (separations among them), between them, and
    /// before the first and after the last; for the reference vehicle and for two whose
    /// stage-1 events are moved: the separation 0.37 s after the burnout, and the burnout
    /// one ulp after 75 s with the separation one ulp after it (three breakpoints one ulp
    /// apart: the midpoint of the piece between the last two rounds to its end, so a
    /// stage probed there would be the upper one). And every piece's tables end at the
    /// piece's end (`piece_table` probes such a piece at its start).
    #[test]
    fn the_stage_looked_up_per_piece_is_stage_number() {
        use crate::vehicle::EventKind;
        let moved = |burnout: fn(f64) -> f64, separation: fn(f64) -> f64| {
            let mut c = PlantConfig::reference();
            for e in c.vehicle.events.iter_mut() {
                match e.kind {
                    EventKind::Burnout { stage: 1 } => e.t_s = burnout(e.t_s),
                    EventKind::Separation { stage: 1 } => e.t_s = separation(e.t_s),
                    _ => {}
                }
            }
            c
        };
        let one_ulp = moved(f64::next_up, |t| t.next_up().next_up());
        let b = one_ulp.vehicle.breakpoint_times();
        assert!(b.contains(&75.0) && b.contains(&75f64.next_up()) && b.contains(&75f64.next_up().next_up()));
        assert_eq!(0.5 * (75f64.next_up() + 75f64.next_up().next_up()), 75f64.next_up().next_up());
        for config in [PlantConfig::reference(), moved(|t| t, |t| t + 0.37), one_ulp] {
            let plant = Plant::new(config).expect("valid configuration");
            let v = &plant.config.vehicle;
            let mut times = vec![-1.0, 0.0, 1e9];
            for w in plant.breakpoints.windows(2) {
                times.push(0.5 * (w[0] + w[1]));
            }
            for &b in &plant.breakpoints {
                times.extend([b, b.next_down(), b.next_up()]);
            }
            assert!(v.events.iter().any(|e| matches!(e.kind, EventKind::Separation { .. })));
            for t in times {
                assert_eq!(plant.stage_at(t), v.stage_number(t), "t = {t:e}");
            }
            // And every interior piece's tables are the ones that end at the piece's end.
            for (i, &b) in plant.breakpoints.iter().enumerate() {
                assert_eq!(plant.segments[i].t_end_s, b, "piece {i}");
            }
        }
    }

    /// Reusing the outputs' evaluation as the next step's first stage changes no bit: a
    /// plant that re-evaluates every first stage flies the same states, under the reference
    /// controller with a wobble added (commands that change every step), through both
    /// stage events of the first 140 s (sub-steps that end on a breakpoint, communication
    /// times a rounding error off it), a commanded cut-off at 90 s, with steps of two
    /// sizes. And the kept evaluation is there before every step.
    #[test]
    fn the_kept_first_stage_gives_the_same_bits_as_a_fresh_one() {
        let mut config = PlantConfig::reference();
        config.failure.reentry_altitude_m = 0.0; // the early cut-off would end the flight
        let mut kept = Plant::new(config).unwrap();
        let mut fresh = kept.clone();
        let mut controller = crate::controller::Controller::new(crate::controller::ControllerParams::default());
        let mut t = 0.0;
        let mut k = 0usize;
        while t < 140.0 {
            // The reference controller's commands plus a wobble, so that they change every step.
            let c = controller.sample(&crate::mission::controller_inputs(kept.outputs())).commands;
            let u = 1e-4 * (k as f64 * 0.37).sin();
            let commands = Commands { u_l: c.u_l + u, u_m: c.u_m + u, u_n: c.u_n - u };
            for p in [&mut kept, &mut fresh] {
                p.set_commands(commands);
            }
            if k == 9000 {
                kept.cut_off_engine();
                fresh.cut_off_engine();
            }
            assert!(kept.first_stage.is_some(), "no kept first stage at step {k}");
            fresh.first_stage = None;
            let h = if k % 7 == 3 { 0.013 } else { 0.01 };
            kept.step(h).unwrap();
            fresh.step(h).unwrap();
            assert_eq!(kept.time_s().to_bits(), fresh.time_s().to_bits());
            for i in 0..crate::dynamics::STATE_LEN {
                assert_eq!(
                    kept.state_vector()[i].to_bits(),
                    fresh.state_vector()[i].to_bits(),
                    "component {i} at step {k}"
                );
            }
            t = kept.time_s();
            k += 1;
        }
        assert!(kept.cut_off_time_s().is_some());

        // A plant a rounding error before a breakpoint: the kept evaluation was made on the
        // piece before it, the step's first sub-step is on the piece after it, so the
        // evaluation must not be used (and the step equals a fresh one).
        let b = kept.breakpoints[0];
        let state = PaperState::from_vector(fresh.state_vector());
        let mut kept = Plant::with_state(PlantConfig::reference(), b - 1e-13, state).unwrap();
        assert_ne!(kept.first_stage.unwrap().piece, kept.piece_key(b + 0.005), "the test needs two pieces");
        let mut fresh = kept.clone();
        fresh.first_stage = None;
        kept.step(0.01).unwrap();
        fresh.step(0.01).unwrap();
        assert_eq!(kept.state_vector().map(f64::to_bits), fresh.state_vector().map(f64::to_bits));
    }

    /// The velocity in geographic axes and the body attitude relative to the geographic
    /// frame, as the state (V, gamma, chi, mu, beta*, alpha) describes them.
    fn velocity_and_attitude(x: &StateVector) -> (Vector3<f64>, nalgebra::Matrix3<f64>) {
        let a_vg = velocity_from_geographic(x[1], x[2]);
        let a_bv = body_from_velocity(&AeroAngles {
            bank_mu_rad: x[15],
            sideslip_beta_rad: x[16],
            incidence_alpha_rad: x[17],
        });
        (a_vg.transpose() * Vector3::new(x[0], 0.0, 0.0), a_bv * a_vg)
    }

    #[test]
    fn a_climb_angle_past_the_vertical_is_mapped_to_the_same_velocity_and_attitude() {
        for (gamma_deg, chi_deg, mu_deg) in [
            (90.5, 8.0, 0.0),
            (120.0, -30.0, 170.0),
            (179.0, 175.0, -100.0),
            (-95.0, 60.0, 45.0),
            (-170.0, -179.0, 3.0),
            (270.5, 8.0, 0.0),
        ] {
            let mut x = StateVector::zeros();
            x[0] = 123.4;
            x[1] = f64::to_radians(gamma_deg);
            x[2] = f64::to_radians(chi_deg);
            x[15] = f64::to_radians(mu_deg);
            x[16] = 0.02;
            x[17] = -0.03;
            let (v_before, a_before) = velocity_and_attitude(&x);
            let mut y = x;
            keep_climb_angle_on_principal_branch(&mut y);
            let (v_after, a_after) = velocity_and_attitude(&y);
            assert!(y[1].abs() <= std::f64::consts::FRAC_PI_2, "gamma {gamma_deg} -> {}", y[1].to_degrees());
            assert!((v_after - v_before).norm() < 1e-12 * x[0], "velocity moved for gamma {gamma_deg}");
            assert!((a_after - a_before).norm() < 1e-14, "attitude moved for gamma {gamma_deg}");
            assert_eq!((y[16], y[17]), (x[16], x[17]), "alpha and beta* are unchanged");
        }
        // On the principal branch nothing is touched.
        let mut x = StateVector::zeros();
        x[1] = 1.2;
        x[2] = 0.3;
        let y = {
            let mut y = x;
            keep_climb_angle_on_principal_branch(&mut y);
            y
        };
        assert_eq!(x, y);
    }
}
