//! The LauncherPlant as an FMI 2.0 Model Exchange model: `fmi2_export::ModelExchange` over
//! the library's [`MeState`] (`microlauncher::plant::model_exchange`: the states, the
//! derivative, the event indicators, the modes and their re-initialisations).
//!
//! Variables: the 37 continuous states are locals `state.<name>` at value references
//! 500 + i (the paper's 21 in `PaperState` order, then the Cartesian formulation's 16), their
//! derivatives `state_derivative.<name>` at 600 + i (`derivative` attribute: the state's
//! value reference). The outputs keep their value references and meaning: they are computed
//! from the active representation at the time and states the master set, on the first read
//! after a change (`update_outputs`).
//!
//! The running plant ([`LauncherPlantFmu::plant`]) holds the configuration, tables, commands
//! and cut-off, and is the output view: [`MeState::sync_plant`] sets its time and state when
//! an output is read. `engine.cutoff` set in Event Mode takes effect at that event
//! (`new_discrete_states`). A flight failure (ground impact, tumbling, orbit decay, a
//! non-finite state) ends the simulation with `terminateSimulation` and the reason logged
//! under `logEvents`; the states stay the last finite ones.

use super::*;
use fmi2_export::{EventInfo, IntegratorStepEnd, ModelExchange};
use microlauncher::plant::model_exchange::{nominals, state_name, MeState, ME_EVENT_INDICATORS, ME_STATE_LEN};

/// Value reference of ME state 0 (`state.speed`); state i is `STATE + i`.
pub const STATE: u32 = 500;
/// Value reference of the derivative of ME state 0; that of state i is `DERIVATIVE + i`.
pub const DERIVATIVE: u32 = 600;

/// The unit of ME state `i` and of its derivative.
fn units(i: usize) -> (&'static str, &'static str) {
    match state_name(i) {
        "speed" => ("m/s", "m/s2"),
        "geocentric_altitude" => ("m", "m/s"),
        "p" | "q" | "r" | "cartesian.p" | "cartesian.q" | "cartesian.r" => ("rad/s", "rad/s2"),
        "delta_l" | "cartesian.delta_l" => ("1", "1/s"),
        n if n.starts_with("cartesian.position_eci") => ("m", "m/s"),
        n if n.starts_with("cartesian.velocity_eci") => ("m/s", "m/s2"),
        n if n.starts_with("cartesian.quaternion") => ("1", "1/s"),
        _ => ("rad", "rad/s"),
    }
}

/// The ME states and their derivatives as variables (in both interfaces: in Co-Simulation
/// they read the CS plant's state and right-hand side).
pub(super) fn variables() -> Vec<Variable> {
    let mut v = Vec::with_capacity(2 * ME_STATE_LEN);
    for i in 0..ME_STATE_LEN {
        let (unit, rate_unit) = units(i);
        let name = state_name(i);
        let held = if i < STATE_LEN {
            "the paper's formulation; held while the Cartesian one is active"
        } else {
            "the Cartesian formulation (below formulation.cartesian_below_horizontal_speed); held while the paper's is active"
        };
        let mut s = Variable::real(format!("state.{name}"), STATE + i as u32)
            .local()
            .description(format!("Model Exchange continuous state '{name}' ({held})"));
        let mut d = Variable::real(format!("state_derivative.{name}"), DERIVATIVE + i as u32)
            .local()
            .derivative_of(STATE + i as u32)
            .description(format!("Time derivative of state.{name}"));
        if unit != "1" {
            s = s.unit(unit);
        }
        d = d.unit(rate_unit);
        v.push(s);
        v.push(d);
    }
    v
}

impl LauncherPlantFmu {
    /// The ME state and the plant, after initialization.
    fn me_parts(&mut self) -> Result<(&mut MeState, &mut Plant), ModelError> {
        match (self.me.as_mut(), self.plant.as_mut()) {
            (Some(me), Some(plant)) => Ok((me, plant)),
            _ => Err(ModelError::NotReady("the plant is not initialised")),
        }
    }

    /// `fmi2GetReal` of ME state or derivative `vr` (None: not one of them). In Model
    /// Exchange the master's states; in Co-Simulation those of the CS plant's state; before
    /// the plant exists, those of the plant the parameters start (as the outputs: masters
    /// such as libcosim read every variable in Initialization Mode; NaN if the parameters
    /// make no plant). A derivative that is not finite is returned as it is (a getter is
    /// not the place to refuse it: `fmi2GetDerivatives` does).
    pub(super) fn me_real(&self, r: u32) -> Option<Result<f64, ModelError>> {
        let (base, derivative) = if (STATE..STATE + ME_STATE_LEN as u32).contains(&r) {
            (STATE, false)
        } else if (DERIVATIVE..DERIVATIVE + ME_STATE_LEN as u32).contains(&r) {
            (DERIVATIVE, true)
        } else {
            return None;
        };
        let i = (r - base) as usize;
        let provisional;
        let plant = match &self.plant {
            Some(p) => p,
            None => {
                let config = self.config();
                match config.vehicle.validate().ok().and_then(|()| Plant::new(config).ok()) {
                    Some(p) => {
                        provisional = p;
                        &provisional
                    }
                    None => return Some(Ok(f64::NAN)),
                }
            }
        };
        let me = match (&self.me, self.me_active, &self.plant) {
            (Some(me), true, Some(_)) => *me,
            _ => MeState::new(plant),
        };
        if !derivative {
            return Some(Ok(me.continuous_states()[i]));
        }
        let mut dx = [0.0; ME_STATE_LEN];
        // Err: a non-finite component; dx holds it.
        let _ = me.derivatives(plant, self.commands(), &mut dx);
        Some(Ok(dx[i]))
    }

    /// Brings the outputs up to date with the time and states the master set (the
    /// `update_outputs` of Model Exchange).
    pub(super) fn me_update_outputs(&mut self) {
        if self.me_outputs_stale {
            self.me_outputs_stale = false;
            if let (Some(me), Some(plant)) = (&self.me, self.plant.as_mut()) {
                me.sync_plant(plant);
            }
            self.refresh_out();
        }
    }

    /// Ends the flight: the reason kept and logged.
    fn me_fail(&mut self, failure: &microlauncher::plant::FlightFailure, log: &mut Logger) {
        let message = format!("flight failure: {failure}; terminating the simulation");
        log.log("logEvents", &message);
        self.failure = Some(message);
    }
}

impl ModelExchange for LauncherPlantFmu {
    const CONTINUOUS_STATES: usize = ME_STATE_LEN;
    const EVENT_INDICATORS: usize = ME_EVENT_INDICATORS;

    /// From here on the states, outputs and FMU states are the master's (`me`).
    fn instantiated_for_model_exchange(&mut self) {
        self.me_active = true;
    }

    #[inline]
    fn set_time(&mut self, t: f64) {
        if let Some(me) = self.me.as_mut() {
            me.set_time(t);
            self.time_s = t;
            self.me_active = true;
            self.me_outputs_stale = true;
        }
    }

    #[inline]
    fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), ModelError> {
        let (me, _) = self.me_parts()?;
        me.set_continuous_states(x);
        self.me_active = true;
        self.me_outputs_stale = true;
        Ok(())
    }

    fn get_continuous_states(&self, x: &mut [f64]) {
        match (&self.me, &self.plant) {
            (Some(me), _) if self.me_active => x.copy_from_slice(me.continuous_states().as_slice()),
            (_, Some(plant)) => x.copy_from_slice(MeState::new(plant).continuous_states().as_slice()),
            _ => x.fill(0.0),
        }
    }

    fn get_nominals_of_continuous_states(&self, nominal: &mut [f64]) {
        nominal.copy_from_slice(nominals().as_slice());
    }

    #[inline]
    fn get_derivatives(&mut self, dx: &mut [f64]) -> Result<(), ModelError> {
        let commands = self.commands();
        let (me, plant) = self.me_parts()?;
        me.derivatives(plant, commands, dx).map_err(|e| ModelError::Invalid {
            variable: format!("state_derivative.{}", e.name),
            reason: format!("not finite at t = {} s", me.time_s()),
        })
    }

    fn get_event_indicators(&mut self, z: &mut [f64]) -> Result<(), ModelError> {
        let (me, plant) = self.me_parts()?;
        me.event_indicators(plant, z);
        Ok(())
    }

    fn enter_event_mode(&mut self, _log: &mut Logger) -> Result<(), ModelError> {
        self.me_active = true;
        Ok(())
    }

    fn new_discrete_states(&mut self, log: &mut Logger) -> Result<EventInfo, ModelError> {
        self.me_active = true;
        self.me_outputs_stale = true;
        let cut_off_now = self.cutoff_input;
        let commands = self.commands();
        let (me, plant) = self.me_parts()?;
        plant.set_commands(commands);
        let stage_before = plant.outputs().stage;
        let t = me.time_s();
        if cut_off_now && plant.cut_off_time_s().is_none() {
            // The plant's clock is the output view's: brought to now before the cut-off.
            me.sync_plant(plant);
            plant.cut_off_engine();
            if log.enabled("logEvents") {
                log.log("logEvents", &format!("main-engine cut-off at t = {t:.3} s"));
            }
        }
        let outcome = me.handle_event(plant);
        let next_event_time = me.next_event_time(plant);
        let me = *me;
        me.sync_plant(plant);
        let stage = plant.outputs().stage;
        self.refresh_out();
        self.me_outputs_stale = false;
        match outcome {
            Ok(update) => {
                if stage != stage_before && log.enabled("logEvents") {
                    log.log("logEvents", &format!("t = {t:.3} s: now on stage {stage}"));
                }
                Ok(EventInfo {
                    new_discrete_states_needed: false,
                    terminate_simulation: false,
                    nominals_of_continuous_states_changed: false,
                    values_of_continuous_states_changed: update.states_changed,
                    next_event_time,
                })
            }
            Err(failure) => {
                self.me_fail(&failure, log);
                Ok(EventInfo { terminate_simulation: true, ..EventInfo::default() })
            }
        }
    }

    fn completed_integrator_step(
        &mut self,
        _no_set_fmu_state_prior: bool,
        log: &mut Logger,
    ) -> Result<IntegratorStepEnd, ModelError> {
        self.me_active = true;
        let (me, plant) = self.me_parts()?;
        match me.check_flight(plant) {
            Ok(()) => {
                // A climb angle past the vertical that the master's root finding did not stop at.
                let past_vertical =
                    !me.modes().cartesian && me.continuous_states()[1].abs() > std::f64::consts::FRAC_PI_2;
                Ok(IntegratorStepEnd { enter_event_mode: past_vertical, terminate_simulation: false })
            }
            Err(failure) => {
                self.me_fail(&failure, log);
                Ok(IntegratorStepEnd { enter_event_mode: false, terminate_simulation: true })
            }
        }
    }
}
