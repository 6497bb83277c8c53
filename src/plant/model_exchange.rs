//! The plant as a Model Exchange model: its continuous states, their derivative, the event
//! indicators and the discrete modes a master's own solver (CVODE, DASSL, ...) integrates
//! between events. No FMI here: `launcher_models::launcher_plant::model_exchange` maps this
//! onto `fmi2_export::ModelExchange`.
//!
//! # What [`Plant::step`] does, and what stands for it here
//!
//! The Co-Simulation plant integrates RK4 sub-steps that land on every breakpoint, and after
//! each sub-step keeps its angle sets off their singularities (`Plant::sync_angle_sets`),
//! checks the flight (`Plant::check_flight`) and, below
//! `formulation.cartesian_below_horizontal_speed_m_s`, integrates a sub-step in the
//! Cartesian formulation of [`crate::dynamics::cartesian`]. A master integrating the plant
//! itself needs each of these as an event:
//!
//! | CS plant | here |
//! | --- | --- |
//! | sub-steps landing on breakpoints, the table piece of a sub-step | a time event at every breakpoint ([`MeState::next_event_time`]); between two events the piece of that interval ([`MeState::piece_index`], changed only at the event) |
//! | climb angle kept on its principal branch | indicator 0, `pi/2 - abs(gamma)`; the event maps gamma (`keep_climb_angle_on_principal_branch`) |
//! | geographic angles slaved to the start-frame attitude while abs(theta_g) > 80 deg | mode [`Modes::geographic_slaved`]: their derivatives 0 (the right-hand side's own switch), the outputs read them off the attitude; indicator 1; re-initialised when the mode ends |
//! | start-frame angles re-initialised while abs(psi) > 80 deg | mode [`Modes::start_slaved`]: their derivatives 0, the right-hand side and the outputs take them from the geographic angles; indicator 2 |
//! | aerodynamic angles re-initialised while abs(beta*) > 80 deg | mode [`Modes::aero_slaved`]: the same from the attitude and the velocity; indicator 3 |
//! | the Cartesian formulation below a horizontal speed | mode [`Modes::cartesian`]: the 16 Cartesian states (r, v, q, w, delta) are integrated, the paper's held; indicator 4 |
//! | ground impact, tumbling, orbit decay | indicators 5, 6, 7; the event ends the flight with the [`FlightFailure`] |
//!
//! A mode ends `ANGLE_MODE_HYSTERESIS_RAD` inside the threshold it started at (the
//! Cartesian one at `CARTESIAN_EXIT_FACTOR` times its threshold), so that the event that
//! ends it does not start it again at once.
//!
//! # The continuous states
//!
//! [`ME_STATE_LEN`] = 37: the paper's 21 ([`PaperState`] order, the radius R as the height
//! above the equatorial radius `R - a`, [`GEOCENTRIC_ALTITUDE`]) then the 16 of the
//! Cartesian formulation ([`crate::dynamics::cartesian::CartesianVector`] order, the ECI
//! position from the point where the formulation last began, a discrete state). Each
//! keeps one meaning: in the paper's formulation the Cartesian states are held (derivative
//! 0) at the values of the last switch, in the Cartesian one the paper's are. While a
//! slaving mode is on, its three angles are held at the values they had when it began; the
//! quantities the plant reports ([`MeState::effective_paper_state`], the outputs) are
//! always those of the active representation.

use nalgebra::SVector;
use serde::{Deserialize, Serialize};

use super::{keep_climb_angle_on_principal_branch, FlightFailure, Plant};
use crate::dynamics::cartesian::{
    cartesian_from_paper, evaluate_cartesian, paper_from_cartesian, CartesianVector, CARTESIAN_LEN,
};
use crate::dynamics::rhs::derivative;
use crate::dynamics::{FormulationSettings, PaperState, StateVector, STATE_LEN};
use crate::frames::{
    aero_angles_from_matrix, body_from_geographic, body_from_start, start_angles_from_matrix, velocity_from_geographic,
};
use crate::vehicle::actuators::Commands;
use crate::vehicle::VehicleSegment;

/// Number of continuous states: the paper's 21 and the Cartesian formulation's 16.
pub const ME_STATE_LEN: usize = STATE_LEN + CARTESIAN_LEN;

/// The Model Exchange state vector (see the module docs).
pub type MeVector = SVector<f64, ME_STATE_LEN>;

/// Number of event indicators (see the module docs for their order).
pub const ME_EVENT_INDICATORS: usize = 8;

/// Names of the event indicators, in order (docs, logs).
pub const EVENT_INDICATOR_NAMES: [&str; ME_EVENT_INDICATORS] = [
    "climb angle at +-90 deg",
    "geographic pitch at its slaving threshold",
    "start-frame yaw at its re-initialisation threshold",
    "sideslip at its re-initialisation threshold",
    "horizontal speed at the Cartesian threshold",
    "altitude 0 (ground impact)",
    "tumbling",
    "orbit decay after the cut-off",
];

/// Names of the Cartesian states (after the paper's [`PaperState::NAMES`]).
pub const CARTESIAN_NAMES: [&str; CARTESIAN_LEN] = [
    "cartesian.position_eci_from_entry.x",
    "cartesian.position_eci_from_entry.y",
    "cartesian.position_eci_from_entry.z",
    "cartesian.velocity_eci.x",
    "cartesian.velocity_eci.y",
    "cartesian.velocity_eci.z",
    "cartesian.quaternion.w",
    "cartesian.quaternion.x",
    "cartesian.quaternion.y",
    "cartesian.quaternion.z",
    "cartesian.p",
    "cartesian.q",
    "cartesian.r",
    "cartesian.delta_l",
    "cartesian.delta_m",
    "cartesian.delta_n",
];

/// ME state 5: the paper's radius R as the height above the equatorial radius, `R - a` [m]
/// (its derivative is the paper's dR/dt). A master's relative tolerance then applies to
/// the altitude: on R itself, 1e-8 of 6.4e6 m let CVODE's Newton iteration leave 3.6 mm
/// over the first 4 s of the lift-off (38 um at 1e-10); see docs/model-exchange.md.
pub const GEOCENTRIC_ALTITUDE: &str = "geocentric_altitude";

/// The name of ME state `i` (the paper's names, with [`GEOCENTRIC_ALTITUDE`] for the
/// radius, then [`CARTESIAN_NAMES`]).
pub fn state_name(i: usize) -> &'static str {
    if i == 5 {
        GEOCENTRIC_ALTITUDE
    } else if i < STATE_LEN {
        PaperState::NAMES[i]
    } else {
        CARTESIAN_NAMES[i - STATE_LEN]
    }
}

/// The nominal magnitude of each state (the master's error scaling; fmpy's absolute
/// tolerance is rtol x nominal): the height above the equatorial radius and the Cartesian
/// position from its entry point 1e3 m, speeds 1e3 m/s, everything else (angles, rates, the quaternion,
/// deflections) 1.
pub fn nominals() -> MeVector {
    let mut n = MeVector::repeat(1.0);
    n[0] = 1e3;
    n[5] = 1e3;
    for i in 0..3 {
        n[STATE_LEN + i] = 1e3;
        n[STATE_LEN + 3 + i] = 1e3;
    }
    n
}

/// How far inside its threshold an angle-slaving mode ends [rad] (0.5 deg).
pub const ANGLE_MODE_HYSTERESIS_RAD: f64 = 0.5 * std::f64::consts::PI / 180.0;

/// The Cartesian mode ends above this times its threshold.
pub const CARTESIAN_EXIT_FACTOR: f64 = 1.1;

/// The discrete modes (see the module docs).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Modes {
    pub geographic_slaved: bool,
    pub start_slaved: bool,
    pub aero_slaved: bool,
    pub cartesian: bool,
}

/// What an event changed ([`MeState::handle_event`]).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EventUpdate {
    /// The continuous states were re-initialised (the master reads them again).
    pub states_changed: bool,
    /// The table piece changed (a breakpoint was passed).
    pub piece_changed: bool,
}

/// A non-finite derivative: the state's index and name.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct NonFiniteDerivative {
    pub index: usize,
    pub name: &'static str,
}

/// The plant's Model Exchange state: time, continuous states, modes and the table piece.
/// The configuration, frames, tables, commands and cut-off are the [`Plant`]'s, which every
/// method takes (and which serves as the output view: [`MeState::sync_plant`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MeState {
    time_s: f64,
    x: MeVector,
    modes: Modes,
    /// The table piece in force since the last time event (index into the plant's pieces).
    piece_index: usize,
    /// The Earth's equatorial radius a [m]: ME state 5 is `R - a` (see [`state_name`]).
    radius_offset_m: f64,
    /// The ECI position where the Cartesian formulation last began [m] (a discrete state):
    /// the Cartesian position states are the position from it, so that a master's relative
    /// tolerance applies to the distance flown, not to 6.4e6 m (fmpy's CVODE at rtol 1e-8
    /// left NESC Atmos_01's dropped sphere 5.9 cm low after 30 s on the ECI position itself).
    cartesian_origin_m: [f64; 3],
}

/// What an FMU state keeps of an [`MeState`] (serialisable).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct MeSnapshot {
    pub time_s: f64,
    pub x: Vec<f64>,
    pub cartesian_origin_m: [f64; 3],
    pub modes: Modes,
    pub piece_index: usize,
}

impl MeState {
    /// The ME state of the plant at its time and state: the paper's states, the Cartesian
    /// ones converted from them, the modes the state is in, the piece of its time.
    pub fn new(plant: &Plant) -> Self {
        let t = plant.time_s;
        let paper = plant.state;
        let mut x = MeVector::zeros();
        let radius_offset_m = plant.config.earth.equatorial_radius_m;
        set_paper(&mut x, &paper, radius_offset_m);
        let mut me = MeState {
            time_s: t,
            x,
            modes: Modes::default(),
            piece_index: piece_index_at(plant, t),
            radius_offset_m,
            cartesian_origin_m: [0.0; 3],
        };
        me.set_cartesian(&cartesian_from_paper(&paper, &plant.frames, t));
        let x = me.x;
        let f = &plant.config.formulation;
        let geographic_slaved = paper[14].abs() > f.geographic_sync_above_pitch_rad;
        let modes = Modes {
            geographic_slaved,
            start_slaved: !geographic_slaved && paper[10].abs() > f.start_resync_above_yaw_rad,
            aero_slaved: paper[16].abs() > f.aero_resync_above_sideslip_rad,
            cartesian: f.cartesian_below_horizontal_speed_m_s > 0.0
                && (paper[0] * paper[1].cos()).abs() < f.cartesian_below_horizontal_speed_m_s,
        };
        MeState { x, modes, ..me }
    }

    pub fn time_s(&self) -> f64 {
        self.time_s
    }
    pub fn modes(&self) -> Modes {
        self.modes
    }
    pub fn piece_index(&self) -> usize {
        self.piece_index
    }
    pub fn continuous_states(&self) -> &MeVector {
        &self.x
    }

    /// `fmi2SetTime`.
    pub fn set_time(&mut self, t_s: f64) {
        self.time_s = t_s;
    }

    /// `fmi2SetContinuousStates` (`x.len() == ME_STATE_LEN`).
    pub fn set_continuous_states(&mut self, x: &[f64]) {
        self.x.as_mut_slice().copy_from_slice(x);
    }

    /// The paper's state of the ME states (the radius from the height above the equatorial
    /// radius).
    fn paper(&self) -> StateVector {
        let mut p = self.x.fixed_rows::<STATE_LEN>(0).into_owned();
        p[5] += self.radius_offset_m;
        p
    }
    fn set_paper(&mut self, paper: &StateVector) {
        set_paper(&mut self.x, paper, self.radius_offset_m);
    }
    /// The Cartesian state of the ME states (the position from its entry point plus that point).
    fn cartesian(&self) -> CartesianVector {
        let mut c = self.x.fixed_rows::<CARTESIAN_LEN>(STATE_LEN).into_owned();
        for i in 0..3 {
            c[i] += self.cartesian_origin_m[i];
        }
        c
    }
    /// The Cartesian formulation begins at `c`: its position is the new entry point, the
    /// position states 0.
    fn set_cartesian(&mut self, c: &CartesianVector) {
        self.x.fixed_rows_mut::<CARTESIAN_LEN>(STATE_LEN).copy_from(c);
        for i in 0..3 {
            self.cartesian_origin_m[i] = c[i];
            self.x[STATE_LEN + i] = 0.0;
        }
    }

    /// The table piece the right-hand side uses now: the interval's, or frozen at the
    /// cut-off (as `Plant::segment_at`).
    fn segment(&self, plant: &Plant) -> VehicleSegment {
        match plant.cut_off_at_s {
            Some(tc) => plant.piece(tc).frozen(tc),
            None => plant.segments[self.piece_index],
        }
    }

    /// The formulation settings with the geographic slaving decided by the mode, not by the
    /// held angle (the right-hand side zeroes the geographic rates above the threshold).
    fn settings(&self, plant: &Plant) -> FormulationSettings {
        let mut s = plant.config.formulation;
        s.geographic_sync_above_pitch_rad = if self.modes.geographic_slaved { -1.0 } else { f64::INFINITY };
        s
    }

    /// The paper's state the right-hand side sees (`outputs == false`: the slaved start
    /// and aerodynamic angles replaced) or the plant reports (`outputs == true`: the
    /// slaved geographic angles too); in the Cartesian mode, the Cartesian state converted.
    pub fn effective_paper_state(&self, plant: &Plant, outputs: bool) -> StateVector {
        if self.modes.cartesian {
            let mut x = paper_from_cartesian(&self.cartesian(), &plant.frames, self.time_s);
            keep_climb_angle_on_principal_branch(&mut x);
            return x;
        }
        let x = self.paper();
        let m = self.modes;
        if !(m.start_slaved || m.aero_slaved || (outputs && m.geographic_slaved)) {
            return x;
        }
        let (frames, t) = (&plant.frames, self.time_s);
        let mut s = PaperState::from_vector(&x);
        if m.geographic_slaved {
            if outputs {
                s.geographic = frames.geographic_angles_from_start(&s, t);
            }
        } else if m.start_slaved {
            let a_bi =
                body_from_geographic(&s.geographic) * frames.geographic_from_eci(s.latitude_rad, s.longitude_rad, t);
            s.start = start_angles_from_matrix(&(a_bi * frames.start_from_eci.transpose()));
        }
        if m.aero_slaved {
            let a_bi = body_from_start(&s.start) * frames.start_from_eci;
            let a_bg = a_bi * frames.geographic_from_eci(s.latitude_rad, s.longitude_rad, t).transpose();
            s.aero = aero_angles_from_matrix(
                &(a_bg * velocity_from_geographic(s.climb_gamma_rad, s.track_chi_rad).transpose()),
            );
        }
        s.to_vector()
    }

    /// `fmi2GetDerivatives` into `dx` (`dx.len() == ME_STATE_LEN`) with the actuator
    /// commands `commands`: in the paper's formulation `dynamics::rhs::derivative` (the CS plant's
    /// right-hand side, bit for bit at a state whose modes agree with its angles) with the
    /// slaved angles' rates 0; in the Cartesian one `evaluate_cartesian`. The held states'
    /// derivatives are 0.
    pub fn derivatives(&self, plant: &Plant, commands: Commands, dx: &mut [f64]) -> Result<(), NonFiniteDerivative> {
        let segment = self.segment(plant);
        let settings = self.settings(plant);
        let mut ctx = plant.rhs_context(&segment);
        ctx.settings = &settings;
        ctx.commands = commands;
        dx.fill(0.0);
        if self.modes.cartesian {
            let (dc, _) = evaluate_cartesian(self.time_s, &self.cartesian(), &ctx);
            dx[STATE_LEN..].copy_from_slice(dc.as_slice());
        } else {
            let d = derivative(self.time_s, &self.effective_paper_state(plant, false), &ctx);
            dx[..STATE_LEN].copy_from_slice(d.as_slice());
            if self.modes.start_slaved {
                dx[9..12].fill(0.0);
            }
            if self.modes.aero_slaved {
                dx[15..18].fill(0.0);
            }
        }
        match dx.iter().position(|v| !v.is_finite()) {
            Some(index) => Err(NonFiniteDerivative { index, name: state_name(index) }),
            None => Ok(()),
        }
    }

    /// `fmi2GetEventIndicators` into `z` (`z.len() == ME_EVENT_INDICATORS`; the module docs
    /// list them). An indicator that cannot change sign in the present mode is 1.
    pub fn event_indicators(&self, plant: &Plant, z: &mut [f64]) {
        use std::f64::consts::{FRAC_PI_2, PI};
        let f = &plant.config.formulation;
        let lim = &plant.config.failure;
        let xe = self.effective_paper_state(plant, true);
        let m = self.modes;
        z.fill(1.0);
        if !m.cartesian {
            let x = self.paper();
            z[0] = FRAC_PI_2 - x[1].abs();
            z[1] = if m.geographic_slaved {
                xe[14].abs() - (f.geographic_sync_above_pitch_rad - ANGLE_MODE_HYSTERESIS_RAD)
            } else {
                f.geographic_sync_above_pitch_rad - x[14].abs()
            };
            if !m.geographic_slaved {
                z[2] = if m.start_slaved {
                    xe[10].abs() - (f.start_resync_above_yaw_rad - ANGLE_MODE_HYSTERESIS_RAD)
                } else {
                    f.start_resync_above_yaw_rad - x[10].abs()
                };
            }
            z[3] = if m.aero_slaved {
                xe[16].abs() - (f.aero_resync_above_sideslip_rad - ANGLE_MODE_HYSTERESIS_RAD)
            } else {
                f.aero_resync_above_sideslip_rad - x[16].abs()
            };
        }
        let threshold = f.cartesian_below_horizontal_speed_m_s;
        if threshold > 0.0 {
            let horizontal = (xe[0] * xe[1].cos()).abs();
            z[4] = if m.cartesian { CARTESIAN_EXIT_FACTOR * threshold - horizontal } else { horizontal - threshold };
        }
        let (s, c) = xe[3].sin_cos();
        let altitude_m = plant.config.earth.height_above_ellipsoid_m(xe[5] * c, xe[5] * s);
        z[5] = altitude_m;
        if lim.tumbling_incidence_rad < PI {
            let incidence = crate::frames::wrap_pi(xe[17]).abs().max(crate::frames::wrap_pi(xe[16]).abs());
            let q = 0.5 * crate::environment::atmosphere::us76(altitude_m.max(0.0)).density_kg_m3 * xe[0] * xe[0];
            z[6] = (lim.tumbling_incidence_rad - incidence).max(lim.tumbling_min_dynamic_pressure_pa - q);
        }
        if plant.cut_off_at_s.is_some() && lim.reentry_altitude_m > 0.0 {
            z[7] = altitude_m - lim.reentry_altitude_m;
        }
    }

    /// The next time event after now: the first breakpoint after the present time (one a
    /// clock's rounding after it counts as now, as `integration::substeps` has it).
    pub fn next_event_time(&self, plant: &Plant) -> Option<f64> {
        let eps = crate::integration::TIME_EPSILON_REL * self.time_s.abs().max(1.0);
        plant.breakpoints.iter().copied().find(|&b| b > self.time_s + eps)
    }

    /// The failure criteria of the CS plant (`Plant::check_flight`) at the present time
    /// and state, and a non-finite state.
    pub fn check_flight(&self, plant: &Plant) -> Result<(), FlightFailure> {
        let xe = self.effective_paper_state(plant, false);
        if let Some(i) = xe.iter().position(|v| !v.is_finite()) {
            return Err(FlightFailure::NonFiniteState { time_s: self.time_s, component: PaperState::NAMES[i] });
        }
        plant.check_flight(&xe, self.time_s)
    }

    /// One pass of event handling at the present time (after the plant's cut-off, if one
    /// was commanded at this event): the table piece of the interval that starts now, the
    /// climb angle's branch, the modes that start or end (the states they re-initialise),
    /// then the flight checks.
    pub fn handle_event(&mut self, plant: &Plant) -> Result<EventUpdate, FlightFailure> {
        let mut update = EventUpdate::default();
        let eps = crate::integration::TIME_EPSILON_REL * self.time_s.abs().max(1.0);
        let piece = piece_index_at(plant, self.time_s + eps);
        if piece != self.piece_index {
            self.piece_index = piece;
            update.piece_changed = true;
        }
        let f = plant.config.formulation;
        let (frames, t) = (&plant.frames, self.time_s);
        let threshold = f.cartesian_below_horizontal_speed_m_s;
        if self.modes.cartesian {
            let xe = self.effective_paper_state(plant, false);
            if (xe[0] * xe[1].cos()).abs() > CARTESIAN_EXIT_FACTOR * threshold {
                // Back to the paper's variables, in the modes their angles are in.
                self.set_paper(&xe);
                self.modes = Modes {
                    cartesian: false,
                    geographic_slaved: xe[14].abs() > f.geographic_sync_above_pitch_rad,
                    start_slaved: false,
                    aero_slaved: false,
                };
                update.states_changed = true;
            }
        } else if threshold > 0.0 && {
            let x = self.paper();
            (x[0] * x[1].cos()).abs() < threshold
        } {
            let xe = self.effective_paper_state(plant, false);
            self.set_cartesian(&cartesian_from_paper(&xe, frames, t));
            self.modes = Modes { cartesian: true, ..Modes::default() };
            update.states_changed = true;
        }
        if !self.modes.cartesian {
            let mut x = self.paper();
            let before = x;
            keep_climb_angle_on_principal_branch(&mut x);
            let xe = {
                self.set_paper(&x);
                self.effective_paper_state(plant, true)
            };
            let hysteresis = ANGLE_MODE_HYSTERESIS_RAD;
            let m = &mut self.modes;
            if m.geographic_slaved {
                if xe[14].abs() < f.geographic_sync_above_pitch_rad - hysteresis {
                    m.geographic_slaved = false;
                    x.fixed_rows_mut::<3>(12).copy_from(&xe.fixed_rows::<3>(12));
                }
            } else if x[14].abs() > f.geographic_sync_above_pitch_rad {
                if m.start_slaved {
                    // The start-frame angles leave their slaving first (the geographic
                    // ones cannot be slaved to slaved angles).
                    m.start_slaved = false;
                    x.fixed_rows_mut::<3>(9).copy_from(&xe.fixed_rows::<3>(9));
                }
                m.geographic_slaved = true;
            }
            if !m.geographic_slaved {
                if m.start_slaved {
                    if xe[10].abs() < f.start_resync_above_yaw_rad - hysteresis {
                        m.start_slaved = false;
                        x.fixed_rows_mut::<3>(9).copy_from(&xe.fixed_rows::<3>(9));
                    }
                } else if x[10].abs() > f.start_resync_above_yaw_rad {
                    m.start_slaved = true;
                }
            }
            if m.aero_slaved {
                if xe[16].abs() < f.aero_resync_above_sideslip_rad - hysteresis {
                    m.aero_slaved = false;
                    x.fixed_rows_mut::<3>(15).copy_from(&xe.fixed_rows::<3>(15));
                }
            } else if x[16].abs() > f.aero_resync_above_sideslip_rad {
                m.aero_slaved = true;
            }
            if x != before {
                update.states_changed = true;
            }
            self.set_paper(&x);
        }
        self.check_flight(plant)?;
        Ok(update)
    }

    /// Makes `plant` the output view of this state: its time and state the present ones
    /// (the effective paper state, [`MeState::effective_paper_state`]), its outputs
    /// refreshed (one right-hand-side evaluation and the osculating elements).
    pub fn sync_plant(&self, plant: &mut Plant) {
        let xe = self.effective_paper_state(plant, true);
        let (commands, cut_off) = (plant.commands, plant.cut_off_at_s);
        plant.restore(self.time_s, xe, commands, cut_off);
    }

    pub fn snapshot(&self) -> MeSnapshot {
        MeSnapshot {
            time_s: self.time_s,
            x: self.x.iter().copied().collect(),
            cartesian_origin_m: self.cartesian_origin_m,
            modes: self.modes,
            piece_index: self.piece_index,
        }
    }

    /// The state of a snapshot for `plant` (refused: another length, a piece it has not).
    pub fn from_snapshot(s: &MeSnapshot, plant: &Plant) -> Result<Self, String> {
        if s.x.len() != ME_STATE_LEN || s.piece_index >= plant.segments.len() {
            return Err("LauncherPlant Model Exchange state of another version".into());
        }
        Ok(MeState {
            time_s: s.time_s,
            x: MeVector::from_column_slice(&s.x),
            modes: s.modes,
            piece_index: s.piece_index,
            radius_offset_m: plant.config.earth.equatorial_radius_m,
            cartesian_origin_m: s.cartesian_origin_m,
        })
    }
}

/// Writes the paper's state into the first 21 ME states (the radius as `R - a`).
fn set_paper(x: &mut MeVector, paper: &StateVector, radius_offset_m: f64) {
    x.fixed_rows_mut::<STATE_LEN>(0).copy_from(paper);
    x[5] = paper[5] - radius_offset_m;
}

/// The index of the table piece in force at `t_s` (the one after a breakpoint at `t_s`).
fn piece_index_at(plant: &Plant, t_s: f64) -> usize {
    plant.piece_index(t_s)
}
