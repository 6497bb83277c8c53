//! `LauncherPlant`: the 6DOF plant ([`microlauncher::plant::Plant`]) with its actuators as an FMI
//! 2.0 Co-Simulation model.
//!
//! Inputs: the actuator commands `command.u_l`, `command.u_m`, `command.u_n` (relation 36)
//! and the main-engine cut-off `engine.cutoff`. Outputs: the quantities of the paper's
//! figures 5-7, flight data, the osculating orbit. Parameters: the vehicle (tables with a
//! row count, stage data, aerodynamic coefficients against Mach), actuators, RCS, initial
//! conditions and integration settings, or a vehicle file (`vehicle.file`, JSON, resolved
//! against the FMU's `resources/` when relative).
//!
//! Every output is a function of the state alone (`dependencies=""`): the commands act
//! through the actuator lags and a cut-off set at a communication point takes effect in the
//! step that starts there.
//!
//! Value references: time 0; Real outputs 100 + i (see [`OUTPUTS`]); `stage` 190,
//! `engine.is_cut_off` 191; inputs 200-203; Real parameters 300 + i ([`params::REAL_PARAM_ROWS`]); Integer
//! parameters 400-405; `vehicle.file` 450; mass table 1000 + 5 row + column; stage k
//! (0-based) 2000 + 100 k: thrust table + 2 row + column, scalars + 90 + j; aerodynamic
//! Mach breakpoints 3000 + row, coefficient c at 3100 + 16 c + row.
//!
//! Split by concern: this file holds the value references, the model struct, the
//! `FmiModel` impl (variables, get/set dispatch, stepping) and the configuration;
//! [`params`] the scalar parameter rows, `outputs` the output table and values,
//! `vehicle_cells` the vehicle-table parameters and the validation path names, `state` the
//! FMU state.

mod lazy_outputs;
pub mod model_exchange;
mod outputs;
pub mod params;
mod state;
mod vehicle_cells;

pub use lazy_outputs::LAZY_OUTPUTS;
pub use outputs::OUTPUTS;
pub use state::Snapshot;
pub use vehicle_cells::fmi_name_of_vehicle_path;
use vehicle_cells::*;

use fmi2_export::params::check_range;
use params::{ScalarParams, INTEGER_PARAM_ROWS, REAL_PARAM_ROWS};
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use super::vehicle_buffer::{
    VehicleBuffer, AERO_COEFFICIENTS, MAX_MACH_ROWS, MAX_MASS_ROWS, MAX_STAGES, MAX_THRUST_ROWS,
};
use fmi2_export::types::{fmi2False, fmi2True};
use fmi2_export::{
    DefaultExperiment, FileError, FmiModel, InstantiateContext, Logger, ModelError, StepOutcome, VarKind, Variable,
};
use microlauncher::dynamics::{GravityModel, StateVector, STATE_LEN};
use microlauncher::plant::{Plant, PlantConfig};
use microlauncher::vehicle::actuators::Commands;
use microlauncher::vehicle::VehicleParams;

/// Value references.
pub mod vr {
    pub const TIME: u32 = 0;
    pub const OUTPUT: u32 = 100;
    pub const STAGE: u32 = 190;
    pub const IS_CUT_OFF: u32 = 191;
    pub const U_L: u32 = 200;
    pub const U_M: u32 = 201;
    pub const U_N: u32 = 202;
    pub const CUTOFF: u32 = 203;
    pub const REAL_PARAM: u32 = 300;
    pub const MASS_ROWS: u32 = 400;
    pub const THRUST_ROWS: u32 = 401; // + stage (0-based), three stages
    pub const MACH_ROWS: u32 = 404;
    pub const GRAVITY_MODEL: u32 = 405;
    pub const INITIAL_MODE: u32 = 406;
    /// The check-case outputs (`lazy_outputs::LAZY_OUTPUTS`, evaluated on the first read
    /// after a step): 140 + i (139 is left free for the main block to grow into).
    pub const LAZY_OUTPUT: u32 = 140;
    pub const VEHICLE_FILE: u32 = 450;
    pub const MASS_TABLE: u32 = 1000;
    pub const STAGE_BASE: u32 = 2000;
    pub const STAGE_SCALARS: u32 = 90;
    pub const AERO_MACH: u32 = 3000;
    pub const AERO_COEF: u32 = 3100;
}

/// The plant FMU model.
#[derive(Clone, Debug)]
pub struct LauncherPlantFmu {
    resources: Option<PathBuf>,
    buffer: VehicleBuffer,
    /// The scalar Real parameters (value references 300-324, [`params::REAL_PARAM_ROWS`]).
    scalars: ScalarParams,
    gravity_model: i32,
    /// `initial.mode` (vr 406): 1 the paper's `initial.*`, 2 the general `initial.general.*`.
    initial_mode: i32,
    vehicle_file: String,
    /// The command inputs u_l, u_m, u_n (value references 200-202, in that order).
    commands: [f64; 3],
    cutoff_input: bool,
    plant: Option<Plant>,
    /// The Real outputs of the running plant ([`OUTPUTS`] order), refreshed whenever the
    /// plant changes (initialization, every step, a restored state): `fmi2GetReal` of an
    /// output is one array load. `None` before the plant exists.
    out: Option<[f64; OUTPUTS.len()]>,
    /// `stage` (vr 190) and `engine.is_cut_off` (191, `fmi2True`/`fmi2False`) as the layer's
    /// Integer and Boolean output blocks serve them, refreshed with `out` and served while
    /// `out` is (without a plant the getters answer).
    discrete_out: [i32; 2],
    /// The check-case outputs ([`LAZY_OUTPUTS`]) of the plant's current state, made by the
    /// first read after a change of the plant and emptied by every change (`refresh_out`):
    /// a master that never reads them never pays for them.
    lazy_out: std::cell::OnceCell<[f64; LAZY_OUTPUTS.len()]>,
    /// Start time of the experiment (the plant's mission time is relative to lift-off at 0).
    time_s: f64,
    failure: Option<String>,
    /// Which plant `plant` is ([`next_plant_generation`], 0 while there is none): a restored
    /// state taken from this very plant keeps it (see `restore_state`).
    plant_generation: u64,
    /// The Model Exchange state (`model_exchange`), made with the plant at initialization;
    /// `me_active` for an instance made as Model Exchange (or once an ME function was called: then the states, the outputs
    /// and the FMU state are those of `me`), `me_outputs_stale` when the master changed the
    /// time or states since the outputs were last made.
    me: Option<microlauncher::plant::model_exchange::MeState>,
    me_active: bool,
    me_outputs_stale: bool,
}

/// A number no other plant of this process has had (from 1).
fn next_plant_generation() -> u64 {
    static NEXT: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(1);
    NEXT.fetch_add(1, std::sync::atomic::Ordering::Relaxed)
}

/// `initial.mode` of the paper's initial conditions (`initial.*`, the reference mission).
pub const INITIAL_MODE_PAPER: i32 = 1;
/// `initial.mode` of the general initial state (`initial.general.*`).
pub const INITIAL_MODE_GENERAL: i32 = 2;

fn gravity_from_index(i: i32) -> Option<GravityModel> {
    match i {
        0 => Some(GravityModel::None),
        1 => Some(GravityModel::PointMass),
        2 => Some(GravityModel::J2),
        _ => None,
    }
}

impl LauncherPlantFmu {
    /// The configuration the parameters describe (not validated).
    pub fn config(&self) -> PlantConfig {
        let p = &self.scalars;
        let vehicle = self.buffer.to_params();
        let mut formulation = p.formulation;
        formulation.gravity = gravity_from_index(self.gravity_model).unwrap_or_default();
        let config = PlantConfig {
            vehicle,
            initial: p.initial,
            max_step_s: p.max_step_s,
            formulation,
            failure: p.failure,
            earth: p.earth,
            general_initial: None,
        };
        match self.initial_mode {
            INITIAL_MODE_GENERAL => config.with_general_start(p.general),
            _ => config,
        }
    }

    /// The running plant (after initialization).
    pub fn plant(&self) -> Option<&Plant> {
        self.plant.as_ref()
    }

    fn load_vehicle_file(&mut self, file: &str) -> Result<(), ModelError> {
        let path = Path::new(file);
        let resolved = if path.is_absolute() {
            path.to_path_buf()
        } else {
            match &self.resources {
                Some(r) if r.join(path).exists() => r.join(path),
                _ => path.to_path_buf(),
            }
        };
        let refused = |e: microlauncher::vehicle::VehicleError| FileError {
            variable: "vehicle.file".into(),
            file: resolved.display().to_string(),
            key: e.path,
            reason: e.reason,
        };
        let v = VehicleParams::from_json_file(&resolved).map_err(refused)?;
        // A table larger than its cells is flown from the file whole (its cells read-only,
        // `vehicle_buffer::WholeTables`); the others are held in the cells, tunable.
        self.buffer = VehicleBuffer::from_params(&v).map_err(refused)?;
        Ok(())
    }

    /// The command inputs.
    fn commands(&self) -> Commands {
        Commands { u_l: self.commands[0], u_m: self.commands[1], u_n: self.commands[2] }
    }
}

impl FmiModel for LauncherPlantFmu {
    const MODEL_NAME: &'static str = "LauncherPlant";
    const MODEL_IDENTIFIER: &'static str = "LauncherPlant";
    const GUID: &'static str = "{5f1d3c8e-7a2b-4c61-9e0d-1b7f4a2c9d11}";
    /// Also a Model Exchange FMU (`model_exchange`).
    const MODEL_EXCHANGE: Option<fmi2_export::ModelExchangeInfo> =
        Some(fmi2_export::ModelExchangeInfo::of::<LauncherPlantFmu>());
    const DESCRIPTION: &'static str = "6DOF three-stage micro-launcher plant (translational dynamics in the quasi-velocity frame over a rotating J2 Earth, body-frame rotation, start-frame and geographic Euler angles, aerodynamic angles, polynomial aerodynamics, TVC and roll RCS with first-order actuators)";

    fn variables() -> Vec<Variable> {
        let reference = VehicleParams::reference();
        let buffer = VehicleBuffer::from_params(&reference).expect("the reference vehicle fits the FMU tables");
        let defaults = Self::fresh(None);
        let mut v = Vec::with_capacity(700);
        v.push(Variable::real("time", vr::TIME).independent().unit("s").description("Mission time since lift-off"));
        // The Real outputs are functions of the continuous states alone (no input reaches them
        // at the same instant: the plant has no direct feedthrough); for Model Exchange their
        // knowns are those states (`ModelStructure/Outputs`, FMI 2.0.5 section 2.2.8).
        let states: Vec<u32> =
            (0..microlauncher::plant::model_exchange::ME_STATE_LEN as u32).map(|i| model_exchange::STATE + i).collect();
        for (i, row) in OUTPUTS.iter().enumerate() {
            let mut var = Variable::real(row.name, vr::OUTPUT + i as u32).output(&states).description(row.description);
            if row.unit != "1" {
                var = var.unit(row.unit);
            }
            v.push(var);
        }
        for (i, row) in LAZY_OUTPUTS.iter().enumerate() {
            let mut var =
                Variable::real(row.name, vr::LAZY_OUTPUT + i as u32).output(&states).description(row.description);
            if row.unit != "1" {
                var = var.unit(row.unit);
            }
            v.push(var);
        }
        v.push(
            Variable::integer("stage", vr::STAGE)
                .output(&[])
                .description("Stage the vehicle is on (1, 2, ... up to the vehicle's stage count)"),
        );
        v.push(
            Variable::boolean("engine.is_cut_off", vr::IS_CUT_OFF)
                .output(&[])
                .description("The main engine has been cut off"),
        );
        v.push(
            Variable::real("command.u_l", vr::U_L)
                .input()
                .start_real(0.0)
                .description("Roll command u_l, relation (27)/(29)"),
        );
        v.push(
            Variable::real("command.u_m", vr::U_M)
                .input()
                .start_real(0.0)
                .unit("rad")
                .description("Yaw-channel command u_m (drives delta_m)"),
        );
        v.push(
            Variable::real("command.u_n", vr::U_N)
                .input()
                .start_real(0.0)
                .unit("rad")
                .description("Pitch-channel command u_n (drives delta_n)"),
        );
        v.push(
            Variable::boolean("engine.cutoff", vr::CUTOFF)
                .input()
                .start_boolean(false)
                .description("Cut the main engine off (irreversible) at the start of the next step"),
        );
        v.extend(REAL_PARAM_ROWS.iter().map(|r| r.variable(&defaults)));
        v.extend(INTEGER_PARAM_ROWS.iter().map(|r| r.variable(&defaults)));
        v.push(
            Variable::string("vehicle.file", vr::VEHICLE_FILE)
                .parameter()
                .start_string("")
                .description("Vehicle JSON file (relative paths are looked up in the FMU's resources/ first); applied when set, cells set afterwards override it; empty: the built-in reference vehicle (resources/reference_vehicle.json)"),
        );
        let mut probe = LauncherPlantFmu::fresh(None);
        probe.buffer = buffer;
        for c in Cell::all() {
            let (name, unit, desc, min, max) = c.meta();
            let mut var = Variable::real(name, c.vr())
                .parameter()
                .start_real(probe.cell_value(c))
                .min(min)
                .max(max)
                .description(desc);
            if unit != "1" {
                var = var.unit(unit);
            }
            v.push(var);
        }
        v.extend(model_exchange::variables());
        v
    }

    fn default_experiment() -> DefaultExperiment {
        DefaultExperiment {
            start_time: 0.0,
            stop_time: 700.0,
            step_size: microlauncher::timing::REFERENCE_STEP_S,
            tolerance: None,
        }
    }

    fn log_categories() -> &'static [(&'static str, &'static str)] {
        &[("logEvents", "Stage events, cut-off and flight failures"), ("logStep", "Every communication step (verbose)")]
    }

    fn instantiate(ctx: &InstantiateContext) -> Result<Self, ModelError> {
        Ok(LauncherPlantFmu::fresh(ctx.resource_location.clone()))
    }

    const REAL_OUTPUT_BLOCK_FIRST: u32 = vr::OUTPUT;
    const REAL_OUTPUT_BLOCK_LEN: usize = OUTPUTS.len();
    #[inline]
    fn real_output_block(&self) -> Option<&[f64]> {
        self.out.as_ref().map(|o| o.as_slice())
    }
    const INTEGER_OUTPUT_BLOCK_FIRST: u32 = vr::STAGE;
    const INTEGER_OUTPUT_BLOCK_LEN: usize = 1;
    #[inline]
    fn integer_output_block(&self) -> &[i32] {
        if self.out.is_some() {
            &self.discrete_out[..1]
        } else {
            &[]
        }
    }
    const BOOLEAN_OUTPUT_BLOCK_FIRST: u32 = vr::IS_CUT_OFF;
    const BOOLEAN_OUTPUT_BLOCK_LEN: usize = 1;
    #[inline]
    fn boolean_output_block(&self) -> &[i32] {
        if self.out.is_some() {
            &self.discrete_out[1..]
        } else {
            &[]
        }
    }
    const REAL_INPUT_BLOCK_FIRST: u32 = vr::U_L;
    const REAL_INPUT_BLOCK_LEN: usize = 3;
    #[inline]
    fn real_input_block(&mut self) -> &mut [f64] {
        &mut self.commands
    }

    /// Model Exchange: the outputs of the time and states the master set, made on the first
    /// read after it set them (nothing in Co-Simulation, whose outputs are made by each step).
    #[inline]
    fn update_outputs(&mut self) {
        if self.me_outputs_stale {
            self.me_update_outputs();
        }
    }

    #[inline]
    fn get_real(&self, r: u32) -> Result<f64, ModelError> {
        // The coupling path: an output of the running plant.
        if let Some(out) = &self.out {
            if let Some(v) = out.get(r.wrapping_sub(vr::OUTPUT) as usize) {
                return Ok(*v);
            }
        }
        self.get_real_other(r)
    }

    #[inline]
    fn set_real(&mut self, r: u32, value: f64) -> Result<(), ModelError> {
        // The coupling path: the commands (the layer has refused non-finite values).
        match r {
            vr::U_L => self.commands[0] = check_range("command.u_l", value, f64::MIN, f64::MAX)?,
            vr::U_M => self.commands[1] = check_range("command.u_m", value, f64::MIN, f64::MAX)?,
            vr::U_N => self.commands[2] = check_range("command.u_n", value, f64::MIN, f64::MAX)?,
            _ => return self.set_real_other(r, value),
        }
        Ok(())
    }

    #[inline]
    fn get_integer(&self, r: u32) -> Result<i32, ModelError> {
        match r {
            vr::STAGE => Ok(self.plant.as_ref().map_or(1, |p| p.outputs().stage as i32)),
            _ => self.get_integer_other(r),
        }
    }

    fn set_integer(&mut self, r: u32, value: i32) -> Result<(), ModelError> {
        match params::integer_row(r) {
            Some(row) => {
                if let Some(e) = self.refused_row_count(r, row.name) {
                    return Err(e);
                }
                Ok(row.set_checked(self, value)?)
            }
            None => Err(ModelError::NotSettable { kind: VarKind::Integer, vr: r }),
        }
    }

    #[inline]
    fn get_boolean(&self, r: u32) -> Result<bool, ModelError> {
        match r {
            vr::CUTOFF => Ok(self.cutoff_input),
            vr::IS_CUT_OFF => Ok(self.plant.as_ref().is_some_and(|p| p.cut_off_time_s().is_some())),
            _ => Err(ModelError::NoVariable { kind: VarKind::Boolean, vr: r }),
        }
    }

    #[inline]
    fn set_boolean(&mut self, r: u32, value: bool) -> Result<(), ModelError> {
        match r {
            vr::CUTOFF => {
                self.cutoff_input = value;
                Ok(())
            }
            _ => Err(ModelError::NotSettable { kind: VarKind::Boolean, vr: r }),
        }
    }

    fn get_string(&self, r: u32) -> Result<&str, ModelError> {
        match r {
            vr::VEHICLE_FILE => Ok(&self.vehicle_file),
            _ => Err(ModelError::NoVariable { kind: VarKind::String, vr: r }),
        }
    }

    fn set_string(&mut self, r: u32, value: &str) -> Result<(), ModelError> {
        match r {
            vr::VEHICLE_FILE => {
                if !value.is_empty() {
                    self.load_vehicle_file(value)?;
                }
                self.vehicle_file = value.to_string();
                Ok(())
            }
            _ => Err(ModelError::NotSettable { kind: VarKind::String, vr: r }),
        }
    }

    // fmi2EnterInitializationMode: the trait's default (the start time must be lift-off,
    // then the clock starts there).
    const FIXED_START_TIME: Option<(f64, &'static str)> = Some((0.0, "lift-off"));
    fn clock_mut(&mut self) -> Option<&mut f64> {
        Some(&mut self.time_s)
    }

    fn exit_initialization(&mut self, log: &mut Logger) -> Result<(), ModelError> {
        let config = self.config();
        config
            .vehicle
            .validate()
            .map_err(|e| ModelError::Invalid { variable: fmi_name_of_vehicle_path(&e.path), reason: e.reason })?;
        let mut plant = Plant::new(config).map_err(crate::invalid)?;
        plant.set_commands(self.commands());
        log.log(
            "logEvents",
            &format!("lift-off: mass {:.1} kg, thrust {:.0} N", plant.outputs().mass_kg, plant.outputs().thrust_n),
        );
        self.me = Some(microlauncher::plant::model_exchange::MeState::new(&plant));
        self.me_outputs_stale = false;
        self.plant = Some(plant);
        self.plant_generation = next_plant_generation();
        self.refresh_out();
        self.failure = None;
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64, log: &mut Logger) -> StepOutcome {
        let outcome = self.step_plant(t, h, log);
        self.refresh_out();
        outcome
    }

    // Kept as the struct in memory (fmi2GetFMUstate/fmi2SetFMUstate cost a copy of it,
    // not a JSON round trip); JSON when serialized, the same bytes as before.
    crate::fmi_state_as_json!(Snapshot, "a LauncherPlant");

    fn load_state(&mut self, state: &Snapshot) -> Result<(), ModelError> {
        self.restore_state(state).map_err(ModelError::State)?;
        self.refresh_out();
        Ok(())
    }
}

impl LauncherPlantFmu {
    /// [`FmiModel::do_step`] before the outputs are refreshed.
    fn step_plant(&mut self, t: f64, h: f64, log: &mut Logger) -> StepOutcome {
        let commands = self.commands();
        let Some(plant) = self.plant.as_mut() else {
            return StepOutcome::Error("the plant is not initialised".into());
        };
        if self.cutoff_input && plant.cut_off_time_s().is_none() {
            plant.cut_off_engine();
            // Formatted only when delivered: stepping allocates nothing (crates/models/tests/alloc_free_stepping.rs).
            if log.enabled("logEvents") {
                log.log("logEvents", &format!("main-engine cut-off at t = {t:.3} s"));
            }
        }
        plant.set_commands(commands);
        let stage_before = plant.outputs().stage;
        match plant.step(h) {
            Ok(()) => {
                self.time_s = t + h;
                let stage = plant.outputs().stage;
                if stage != stage_before && log.enabled("logEvents") {
                    log.log("logEvents", &format!("t = {:.3} s: now on stage {stage}", self.time_s));
                }
                if log.enabled("logStep") {
                    let o = plant.outputs();
                    log.log(
                        "logStep",
                        &format!(
                            "t = {:.3} s, altitude {:.1} m, speed {:.2} m/s",
                            self.time_s, o.altitude_m, o.state.speed_m_s
                        ),
                    );
                }
                StepOutcome::Ok
            }
            Err(failure) => {
                let message = format!("flight failure: {failure} (step from t = {t} s; outputs stay at t = {t} s)");
                self.failure = Some(message.clone());
                StepOutcome::Discard(message)
            }
        }
    }
}

impl LauncherPlantFmu {
    fn fresh(resources: Option<PathBuf>) -> Self {
        LauncherPlantFmu {
            resources,
            buffer: VehicleBuffer::from_params(&VehicleParams::reference()).expect("reference vehicle fits"),
            scalars: ScalarParams::of(&PlantConfig::reference()),
            gravity_model: 2,
            initial_mode: INITIAL_MODE_PAPER,
            vehicle_file: String::new(),
            commands: [0.0; 3],
            cutoff_input: false,
            plant: None,
            out: None,
            discrete_out: [1, fmi2False],
            lazy_out: std::cell::OnceCell::new(),
            time_s: 0.0,
            failure: None,
            plant_generation: 0,
            me: None,
            me_active: false,
            me_outputs_stale: false,
        }
    }
}

impl LauncherPlantFmu {
    /// `fmi2GetReal` of everything but a running plant's outputs.
    #[inline(never)]
    fn get_real_other(&self, r: u32) -> Result<f64, ModelError> {
        if r == vr::TIME {
            return Ok(self.time_s);
        }
        if (vr::OUTPUT..vr::OUTPUT + OUTPUTS.len() as u32).contains(&r) {
            return Ok(self.output((r - vr::OUTPUT) as usize));
        }
        if (vr::LAZY_OUTPUT..vr::LAZY_OUTPUT + LAZY_OUTPUTS.len() as u32).contains(&r) {
            return Ok(self.lazy_output((r - vr::LAZY_OUTPUT) as usize));
        }
        if let Some(v) = self.me_real(r) {
            return v;
        }

        match r {
            vr::U_L => return Ok(self.commands[0]),
            vr::U_M => return Ok(self.commands[1]),
            vr::U_N => return Ok(self.commands[2]),
            _ => {}
        }
        if let Some(row) = params::row(r) {
            return Ok((row.get)(self));
        }
        Cell::from_vr(r).map(|c| self.cell_value(c)).ok_or(ModelError::NoVariable { kind: VarKind::Real, vr: r })
    }

    /// `fmi2SetReal` of everything but the commands.
    #[inline(never)]
    fn set_real_other(&mut self, r: u32, value: f64) -> Result<(), ModelError> {
        if let Some(row) = params::row(r) {
            return Ok(row.set_checked(self, value)?);
        }
        match Cell::from_vr(r) {
            Some(c) => {
                let (name, _, _, min, max) = c.meta();
                if let Some(e) = self.refused_cell(c, &name) {
                    return Err(e);
                }
                let v = check_range(&name, value, min, max)?;
                self.set_cell(c, v);
                Ok(())
            }
            None => Err(ModelError::NotSettable { kind: VarKind::Real, vr: r }),
        }
    }

    #[inline(never)]
    fn get_integer_other(&self, r: u32) -> Result<i32, ModelError> {
        match params::integer_row(r) {
            Some(row) => Ok((row.get)(self)),
            None => Err(ModelError::NoVariable { kind: VarKind::Integer, vr: r }),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::fmi_name_of_vehicle_path as name;

    use fmi2_export::logging::LogSink;
    use fmi2_export::{FmiModel, Logger, StepOutcome};

    /// A log sink without a master callback, for a [`Logger`] of the model's calls.
    fn quiet_sink() -> LogSink {
        LogSink::without_logger("test", &[])
    }

    /// The model of a fresh instance taken through initialization (start time 0).
    fn initialised_model(log: &mut Logger) -> super::LauncherPlantFmu {
        let mut m = super::LauncherPlantFmu::fresh(None);
        m.enter_initialization(0.0, None, log).unwrap();
        m.exit_initialization(log).unwrap();
        m
    }

    /// Every Real output's value is the plant quantity its name says: the block
    /// (`write_outputs`, by index) against a lookup by name written separately here, after
    /// 4 s of commanded flight (the table's order is the value references' order, and the
    /// block was reordered once).
    #[test]
    fn every_real_output_carries_the_quantity_of_its_name() {
        let sink = quiet_sink();
        let mut log = Logger::new(&sink);
        let mut m = initialised_model(&mut log);
        // Open loop: these commands tumble the vehicle at 4.6 s.
        m.commands = [0.01, -0.002, 0.003];
        for k in 0..200 {
            let o = m.do_step(k as f64 * 0.02, 0.02, &mut log);
            assert!(matches!(o, StepOutcome::Ok), "step {k}: {:?}", m.failure);
        }
        let plant = m.plant.as_ref().unwrap();
        let o = plant.outputs();
        let s = &o.state;
        let by_name = |name: &str| -> f64 {
            match name {
                "altitude" => o.altitude_m,
                "speed" => s.speed_m_s,
                "mach" => o.mach,
                "dynamic_pressure" => o.dynamic_pressure_pa,
                "mass" => o.mass_kg,
                "thrust" => o.thrust_n,
                "climb_angle" => s.climb_gamma_rad,
                "track_angle" => s.track_chi_rad,
                "attitude.start.roll" => s.start.roll_phi_rad,
                "attitude.start.yaw" => s.start.yaw_psi_rad,
                "attitude.start.pitch" => s.start.pitch_theta_rad,
                "attitude.geographic.roll" => s.geographic.roll_phi_g_rad,
                "attitude.geographic.yaw" => s.geographic.yaw_psi_g_rad,
                "attitude.geographic.pitch" => s.geographic.pitch_theta_g_rad,
                "aero.alpha" => super::outputs::wrapped(s.aero.incidence_alpha_rad),
                "aero.beta" => super::outputs::wrapped(s.aero.sideslip_beta_rad),
                "aero.bank" => super::outputs::wrapped(s.aero.bank_mu_rad),
                "rates.p" => s.body_rate_rad_s.x,
                "rates.q" => s.body_rate_rad_s.y,
                "rates.r" => s.body_rate_rad_s.z,
                "actuator.delta_l" => s.deflections.roll,
                "actuator.delta_m" => s.deflections.yaw_m_rad,
                "actuator.delta_n" => s.deflections.pitch_n_rad,
                "orbit.semi_major_axis" => o.orbit.semi_major_axis_m,
                "orbit.eccentricity" => o.orbit.eccentricity,
                "orbit.inclination" => o.orbit.inclination_rad,
                "orbit.perigee_altitude" => o.orbit.perigee_altitude_m,
                "orbit.apogee_altitude" => o.orbit.apogee_altitude_m.min(1e30),
                "orbit.eccentric_anomaly" => o.orbit.eccentric_anomaly_rad,
                "latitude" => s.latitude_rad,
                "longitude" => s.longitude_rad,
                "propellant_remaining" => plant.propellant_remaining_kg(),
                "axial_acceleration" => o.axial_acceleration_m_s2,
                "position_eci.x" => o.position_eci_m.x,
                "position_eci.y" => o.position_eci_m.y,
                "position_eci.z" => o.position_eci_m.z,
                "velocity_eci.x" => o.velocity_eci_m_s.x,
                "velocity_eci.y" => o.velocity_eci_m_s.y,
                "velocity_eci.z" => o.velocity_eci_m_s.z,
                other => panic!("no quantity for the output {other}"),
            }
        };
        let block = m.out.unwrap();
        let mut distinct = std::collections::BTreeSet::new();
        for (i, name) in super::OUTPUTS.iter().map(|row| row.name).enumerate() {
            assert_eq!(block[i].to_bits(), by_name(name).to_bits(), "output {i} {name}");
            assert_eq!(m.get_real(super::vr::OUTPUT + i as u32).unwrap().to_bits(), block[i].to_bits(), "{name}");
            distinct.insert(block[i].to_bits());
        }
        assert!(distinct.len() >= 36, "the values tell the outputs apart ({} distinct)", distinct.len());
    }

    /// fmi2SetFMUstate of a state taken from the running plant keeps that plant (the same
    /// tables in memory); a deserialised state gets a new plant; both continue bit for bit.
    #[test]
    fn a_state_of_the_running_plant_keeps_it_and_a_deserialised_one_gets_a_new_one() {
        let sink = quiet_sink();
        let mut log = Logger::new(&sink);
        let mut m = initialised_model(&mut log);
        let step = |m: &mut super::LauncherPlantFmu, log: &mut Logger, k: usize| {
            assert!(matches!(m.do_step(k as f64 * 0.01, 0.01, log), StepOutcome::Ok));
        };
        for k in 0..50 {
            step(&mut m, &mut log, k);
        }
        let tables = |m: &super::LauncherPlantFmu| m.plant.as_ref().unwrap().config().vehicle.mass_table.as_ptr();
        let (first_tables, first_generation) = (tables(&m), m.plant_generation);
        let saved = m.save_state();
        for k in 50..80 {
            step(&mut m, &mut log, k);
        }
        let after = m.out.unwrap();

        m.load_state(&saved).unwrap();
        assert_eq!(
            (tables(&m), m.plant_generation),
            (first_tables, first_generation),
            "the running plant was not kept"
        );
        for k in 50..80 {
            step(&mut m, &mut log, k);
        }
        assert_eq!(m.out.unwrap().map(f64::to_bits), after.map(f64::to_bits));

        let mut bytes = Vec::new();
        super::LauncherPlantFmu::encode_state(&saved, &mut bytes);
        let decoded = super::LauncherPlantFmu::decode_state(&bytes).unwrap();
        m.load_state(&decoded).unwrap();
        assert_ne!(m.plant_generation, first_generation, "a deserialised state must not keep the plant");
        for k in 50..80 {
            step(&mut m, &mut log, k);
        }
        assert_eq!(m.out.unwrap().map(f64::to_bits), after.map(f64::to_bits));
    }

    #[test]
    fn vehicle_error_paths_become_fmi_variable_names() {
        assert_eq!(name("mass_table[1].t_s"), "vehicle.mass_table[2].time");
        assert_eq!(name("mass_table[0].transverse_inertia_kg_m2"), "vehicle.mass_table[1].transverse_inertia");
        assert_eq!(name("stages[2].thrust_table[1].thrust_vac_n"), "vehicle.stage[3].thrust_table[2].thrust_vac");
        assert_eq!(name("stages[1].thrust_table"), "vehicle.stage[2].thrust_table.rows");
        assert_eq!(name("stages[1].propellant_kg"), "vehicle.stage[2].propellant");
        assert_eq!(name("aero.b1[3]"), "vehicle.aero.b1[4]");
        assert_eq!(name("aero.mach[0]"), "vehicle.aero.mach[1]");
        assert_eq!(name("actuators.tau_pitch_s"), "actuator.tau_pitch");
        assert_eq!(name("events[2].kind"), "vehicle file field 'events[2].kind'");
    }

    /// The hand-written map stays in step with the vehicle's fields and the FMU's variable
    /// table: every leaf of the reference vehicle's JSON (and every table's row count) maps
    /// to a declared FMI variable, except the fields that have none (names, events, the
    /// payload mass, which the mass table already contains), which are reported as fields of
    /// the vehicle file. A renamed field or variable fails here.
    #[test]
    fn every_vehicle_field_maps_to_a_declared_variable_or_to_the_file() {
        use fmi2_export::FmiModel;
        fn leaves(v: &serde_json::Value, path: String, out: &mut Vec<String>) {
            match v {
                serde_json::Value::Object(m) => {
                    for (k, x) in m {
                        leaves(x, if path.is_empty() { k.clone() } else { format!("{path}.{k}") }, out);
                    }
                }
                serde_json::Value::Array(a) => {
                    for (i, x) in a.iter().enumerate() {
                        leaves(x, format!("{path}[{i}]"), out);
                    }
                }
                _ => out.push(path),
            }
        }
        let json = serde_json::to_value(microlauncher::vehicle::VehicleParams::reference()).unwrap();
        let mut paths = Vec::new();
        leaves(&json, String::new(), &mut paths);
        paths.extend(["mass_table".to_string(), "aero.mach".to_string(), "stages[0].thrust_table".to_string()]);
        assert!(paths.len() > 250, "{} paths", paths.len());
        let declared: std::collections::HashSet<String> =
            super::LauncherPlantFmu::variables().into_iter().map(|v| v.name.to_string()).collect();
        let file_only = |p: &str| p == "name" || p == "payload_kg" || p.starts_with("events[") || p.ends_with(".name");
        for p in &paths {
            let n = name(p);
            if file_only(p) {
                assert_eq!(n, format!("vehicle file field '{p}'"), "{p}");
            } else {
                assert!(declared.contains(&n), "{p} maps to {n}, which the FMU does not declare");
            }
        }
    }

    /// The value reference of the scalar Real parameter `name`.
    fn param_vr(name: &str) -> u32 {
        super::params::REAL_PARAM_ROWS
            .iter()
            .find(|r| r.name == name)
            .unwrap_or_else(|| panic!("{name}"))
            .value_reference
    }

    /// `initial.mode` = 2 with the `initial.general.*` and `earth.*` parameters flies the
    /// library's plant from that general state bit for bit, and the check-case outputs at
    /// the start give back the state set (NED velocity, NED attitude, geodetic latitude).
    #[test]
    fn the_general_start_parameters_fly_the_librarys_general_start() {
        use microlauncher::plant::{GeneralInitialState, Plant, PlantConfig};
        let sink = quiet_sink();
        let mut log = Logger::new(&sink);
        let mut m = super::LauncherPlantFmu::fresh(None);
        let start = GeneralInitialState {
            geodetic_latitude_rad: 62f64.to_radians(),
            longitude_rad: 0.3,
            altitude_m: 120.0,
            velocity_ned_m_s: [3.0, -40.0, -25.0],
            attitude_ypr_rad: [2.5, 1.2, -0.4],
            body_rate_wrt_earth_rad_s: [0.01, -0.02, 0.03],
        };
        let g = start;
        for (name, v) in [
            ("earth.j2", 1.082_629_82e-3),
            // The reference vehicle thrown sideways: no tumbling check.
            ("failure.tumbling_incidence", std::f64::consts::PI),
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
        ] {
            m.set_real(param_vr(name), v).unwrap();
        }
        m.set_integer(super::vr::INITIAL_MODE, super::INITIAL_MODE_GENERAL).unwrap();
        m.enter_initialization(0.0, None, &mut log).unwrap();
        m.exit_initialization(&mut log).unwrap();

        let lazy = |m: &super::LauncherPlantFmu, name: &str| {
            let i = super::LAZY_OUTPUTS.iter().position(|r| r.name == name).unwrap();
            m.get_real(super::vr::LAZY_OUTPUT + i as u32).unwrap()
        };
        let close = |a: f64, b: f64, tol: f64, what: &str| assert!((a - b).abs() <= tol, "{what}: {a} against {b}");
        close(lazy(&m, "geodetic_latitude"), g.geodetic_latitude_rad, 1e-14, "geodetic latitude");
        for (k, axis) in ["north", "east", "down"].iter().enumerate() {
            close(lazy(&m, &format!("velocity_ned.{axis}")), g.velocity_ned_m_s[k], 1e-11, axis);
        }
        for (k, angle) in ["yaw", "pitch", "roll"].iter().enumerate() {
            close(lazy(&m, &format!("attitude_ned.{angle}")), g.attitude_ypr_rad[k], 1e-12, angle);
        }

        let mut config = PlantConfig::reference().with_general_start(start);
        config.earth.j2 = 1.082_629_82e-3;
        config.failure.tumbling_incidence_rad = std::f64::consts::PI;
        assert_eq!(m.config(), config);
        let mut plant = Plant::new(config).unwrap();
        for k in 0..50 {
            assert!(matches!(m.do_step(k as f64 * 0.02, 0.02, &mut log), StepOutcome::Ok), "{:?}", m.failure);
            plant.step(0.02).unwrap();
        }
        let ours = m.plant.as_ref().unwrap();
        assert_eq!(ours.state_vector(), plant.state_vector());
        // The kept check-case values are the ones of the plant's state after the last step.
        assert!(m.lazy_out.get().is_none(), "a step must empty the check-case outputs");
        let expected = super::lazy_outputs::lazy_outputs_of(&plant);
        for (i, row) in super::LAZY_OUTPUTS.iter().enumerate() {
            assert_eq!(
                m.get_real(super::vr::LAZY_OUTPUT + i as u32).unwrap().to_bits(),
                expected[i].to_bits(),
                "{}",
                row.name
            );
        }
        assert!(m.lazy_out.get().is_some());
        println!("after 1 s: attitude_ned yaw/pitch/roll {:?} rad, gravity {} m/s2", &expected[4..7], expected[9]);
        close(lazy(&m, "gravity"), 9.82, 0.01, "gravity at 62 deg");
    }

    /// A bad `initial.mode` or Earth constant is refused by its name; the default mode
    /// flies the paper's initial conditions (the reference mission).
    #[test]
    fn bad_earth_and_mode_values_are_refused_by_name() {
        let mut m = super::LauncherPlantFmu::fresh(None);
        assert_eq!(m.get_integer(super::vr::INITIAL_MODE).unwrap(), super::INITIAL_MODE_PAPER);
        assert_eq!(m.config(), microlauncher::plant::PlantConfig::reference());
        let e = m.set_integer(super::vr::INITIAL_MODE, 3).unwrap_err().to_string();
        assert!(e.contains("initial.mode: 3 is outside its range [1, 2]"), "{e}");
        for (name, bad) in
            [("earth.gm", -1.0), ("earth.j2", 0.5), ("earth.flattening", -0.1), ("earth.rotation_rate", 1.0)]
        {
            let e = m.set_real(param_vr(name), bad).unwrap_err().to_string();
            assert!(e.starts_with(&format!("{name}: ")) && e.contains("outside its range"), "{e}");
        }
        let e = m.set_real(param_vr("initial.general.attitude_ned.pitch"), 2.0).unwrap_err().to_string();
        assert!(e.starts_with("initial.general.attitude_ned.pitch: "), "{e}");
    }

    /// The aerodynamic angles' outputs are in (-pi, pi]: one inside is the state's bit for
    /// bit, one outside is the same direction (a post-cut-off tumble).
    #[test]
    fn the_aerodynamic_angle_outputs_are_wrapped_into_the_half_open_circle() {
        use super::outputs::wrapped;
        use std::f64::consts::PI;
        for a in [0.0, 1e-3, -0.7, -PI + 1e-15, 3.0] {
            assert_eq!(wrapped(a).to_bits(), a.to_bits(), "{a}");
        }
        for a in [1.66e4f64.to_radians(), -PI, -7.5, 4.0, 1e3, PI] {
            let w = wrapped(a);
            assert!(w > -PI && w <= PI, "{a} -> {w}");
            assert!((w.sin() - a.sin()).abs() < 1e-12 && (w.cos() - a.cos()).abs() < 1e-12, "{a} -> {w}");
        }
        assert_eq!((wrapped(-PI), wrapped(PI)), (PI, PI));
    }
}
