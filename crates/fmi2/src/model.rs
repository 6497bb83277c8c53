//! The trait a model implements to become an FMI 2.0 Co-Simulation slave.
//!
//! The model side is safe Rust: it sees value references, numbers and strings, never a
//! pointer. The layer ([`crate::export`]) checks states, NULLs and value references
//! before calling in, so a model only validates values (ranges, NaN) and computes.

use std::path::PathBuf;

pub use super::logging::Logger;
use super::variables::Variable;

/// `<DefaultExperiment>` (checklist 14). Units: seconds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DefaultExperiment {
    pub start_time: f64,
    pub stop_time: f64,
    pub step_size: f64,
    pub tolerance: Option<f64>,
}

/// What `fmi2Instantiate` hands the model.
#[derive(Debug, Clone, PartialEq)]
pub struct InstantiateContext {
    /// The instance name (copied; non-empty).
    pub instance_name: String,
    /// The FMU's `resources/` directory, decoded from a `file:` URI, if the master gave one.
    pub resource_location: Option<PathBuf>,
    pub visible: bool,
    pub logging_on: bool,
}

/// The result of one communication step.
#[derive(Debug, Clone, PartialEq)]
pub enum StepOutcome {
    /// Integrated exactly to `t + h`.
    Ok,
    /// The step could not be completed but the instance is consistent (the model must leave
    /// its state at `t`): `fmi2DoStep` returns `fmi2Discard`, the layer enters StepFailed and
    /// reports `fmi2LastSuccessfulTime = t` and `fmi2Terminated = true`.
    Discard(String),
    /// The model cannot continue: `fmi2DoStep` returns `fmi2Error`.
    Error(String),
}

/// The error a model returns to the layer, which logs it (with the variable's name and
/// value reference for a getter or setter) and returns `fmi2Error`. Typed, so that a caller
/// or a test can tell the kinds apart; each variant's text is the log message.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ModelError {
    /// A refused Real or Integer value (out of range, not finite): see
    /// [`crate::params::ParamError`].
    #[error(transparent)]
    Param(#[from] crate::params::ParamError),
    /// NaN or an infinity given to `fmi2SetReal` (the layer refuses them for every Real
    /// variable before the model sees them).
    #[error("value {0} is not finite")]
    NotFinite(f64),
    /// A value reference the model has no variable of this type for (the layer checks value
    /// references against the table first: this is a table that disagrees with the model).
    #[error("no {kind:?} variable {vr}")]
    NoVariable { kind: crate::VarKind, vr: u32 },
    /// A variable of this type that the model does not let be set (see [`ModelError::NoVariable`]).
    #[error("{kind:?} variable {vr} cannot be set")]
    NotSettable { kind: crate::VarKind, vr: u32 },
    /// `fmi2SetupExperiment`'s start time is not the one the model's clock starts from
    /// ([`FmiModel::FIXED_START_TIME`]).
    #[error("start time must be {required} ({meaning}), got {got} s")]
    StartTime { required: f64, meaning: &'static str, got: f64 },
    /// A parameter set refused when initialization ends: the variable (its FMI name) and why.
    #[error("{variable}: {reason}")]
    Invalid { variable: String, reason: String },
    /// A file parameter whose file cannot be used (boxed: the error stays as small as a
    /// [`crate::params::ParamError`] on the getters' and setters' path).
    #[error(transparent)]
    File(Box<FileError>),
    /// An FMU state this model cannot restore (of another model version, unknown codes).
    #[error("{0}")]
    State(String),
    /// A call the model cannot serve in its present condition (e.g. stepping before
    /// initialization).
    #[error("{0}")]
    NotReady(&'static str),
    /// Any other error, as text that names the variable concerned (for models without a
    /// variant of their own; the project's models use the typed ones).
    #[error("{0}")]
    Other(String),
}

/// A file parameter (`variable`, e.g. `vehicle.file`) whose file cannot be used: the file as
/// resolved, the key where its content is wrong (a JSON path such as `mass_table[3].t_s`, or
/// the file itself when it cannot be read) and why.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{variable}: cannot use '{file}': {key}: {reason}")]
pub struct FileError {
    pub variable: String,
    pub file: String,
    pub key: String,
    pub reason: String,
}

impl From<FileError> for ModelError {
    fn from(e: FileError) -> Self {
        ModelError::File(Box::new(e))
    }
}

impl From<String> for ModelError {
    fn from(s: String) -> Self {
        ModelError::Other(s)
    }
}

impl From<&str> for ModelError {
    fn from(s: &str) -> Self {
        ModelError::Other(s.to_string())
    }
}

/// A model behind the generic FMI layer.
///
/// Value references passed to the getters and setters are always ones of
/// [`FmiModel::variables`] with the matching type; setters are only called in states where
/// the table allows it. Errors are [`ModelError`]s naming the variable; the layer logs them
/// and returns `fmi2Error`.
pub trait FmiModel: Sized + Send + 'static {
    /// `modelName`.
    const MODEL_NAME: &'static str;
    /// `modelIdentifier`: a C identifier, the library's file stem.
    const MODEL_IDENTIFIER: &'static str;
    /// `guid`, checked by `fmi2Instantiate`.
    const GUID: &'static str;
    /// `description`.
    const DESCRIPTION: &'static str;
    /// `generationTool`.
    const GENERATION_TOOL: &'static str = concat!("microlauncher ", env!("CARGO_PKG_VERSION"));
    /// Whether the model is also a Model Exchange FMU, as the packer (`<ModelExchange>`,
    /// `numberOfEventIndicators`) sees it without a [`ModelExchange`] bound: `None` (the
    /// default) for a Co-Simulation-only model; a model that implements [`ModelExchange`]
    /// writes `const MODEL_EXCHANGE: Option<ModelExchangeInfo> = Some(ModelExchangeInfo::of::<Self>());`.
    /// The export macro checks at compile time that this agrees with the form it was called
    /// with (`export_fmi2!(M)` requires `None`, `export_fmi2!(M, model_exchange)` `Some`).
    const MODEL_EXCHANGE: Option<ModelExchangeInfo> = None;

    /// The interface table (see [`crate::variables`] for the ownership decision). Must
    /// be deterministic; it is called once per instance and once per XML generation.
    fn variables() -> Vec<Variable>;
    fn default_experiment() -> DefaultExperiment;
    /// The model's own log categories (name, description), after the standard ones.
    fn log_categories() -> &'static [(&'static str, &'static str)];

    /// A fresh instance. The layer then writes every start value of the table that may be
    /// set before initialization through the setters below.
    fn instantiate(ctx: &InstantiateContext) -> Result<Self, ModelError>;

    /// The coupling fast path of `fmi2GetReal`: value references
    /// `REAL_OUTPUT_BLOCK_FIRST + k` for `k < REAL_OUTPUT_BLOCK_LEN` are served from
    /// `real_output_block()[k]` when it returns a slice (the model keeps those values in an
    /// array, e.g. its outputs refreshed after each step), without a call of
    /// [`FmiModel::get_real`], which must return the same values. The layer checks at
    /// instantiation that every value reference of the block is a Real variable of the table.
    const REAL_OUTPUT_BLOCK_FIRST: u32 = 0;
    const REAL_OUTPUT_BLOCK_LEN: usize = 0;
    /// See [`FmiModel::REAL_OUTPUT_BLOCK_FIRST`]; `None` (the default): no fast path now.
    fn real_output_block(&self) -> Option<&[f64]> {
        None
    }
    /// The coupling fast path of `fmi2SetReal`: value references `REAL_INPUT_BLOCK_FIRST + k`
    /// for `k < REAL_INPUT_BLOCK_LEN` are inputs that accept any finite value, stored in
    /// `real_input_block()[k]` (a slice of at least that length); the layer writes a finite
    /// value there directly and hands every other value to [`FmiModel::set_real`] (which must
    /// behave the same, and refuses the non-finite ones with its message). The layer checks at
    /// instantiation that every value reference of the block is a Real input of the table
    /// (settable in every state where `fmi2SetReal` is allowed).
    const REAL_INPUT_BLOCK_FIRST: u32 = 0;
    const REAL_INPUT_BLOCK_LEN: usize = 0;
    /// See [`FmiModel::REAL_INPUT_BLOCK_FIRST`].
    fn real_input_block(&mut self) -> &mut [f64] {
        &mut []
    }

    /// The same fast path for `fmi2GetInteger` and `fmi2GetBoolean`: value references
    /// `INTEGER_OUTPUT_BLOCK_FIRST + k` for `k < INTEGER_OUTPUT_BLOCK_LEN` are served from
    /// `integer_output_block()[k]` (and the Boolean ones from `boolean_output_block()`, as
    /// `fmi2True`/`fmi2False`) without a call of [`FmiModel::get_integer`] /
    /// [`FmiModel::get_boolean`], which must return the same values. A call with a value
    /// reference outside the block goes through those. The layer checks at instantiation
    /// that every value reference of a block is a variable of that type.
    const INTEGER_OUTPUT_BLOCK_FIRST: u32 = 0;
    const INTEGER_OUTPUT_BLOCK_LEN: usize = 0;
    /// See [`FmiModel::INTEGER_OUTPUT_BLOCK_FIRST`]; empty (the default): no fast path.
    #[inline(always)]
    fn integer_output_block(&self) -> &[i32] {
        &[]
    }
    /// See [`FmiModel::INTEGER_OUTPUT_BLOCK_FIRST`].
    const BOOLEAN_OUTPUT_BLOCK_FIRST: u32 = 0;
    const BOOLEAN_OUTPUT_BLOCK_LEN: usize = 0;
    /// See [`FmiModel::INTEGER_OUTPUT_BLOCK_FIRST`]: `fmi2True` (1) or `fmi2False` (0) each.
    #[inline(always)]
    fn boolean_output_block(&self) -> &[i32] {
        &[]
    }

    /// Direct feedthrough: called by the layer at the start of every `fmi2GetReal`,
    /// `fmi2GetInteger`, `fmi2GetBoolean` and `fmi2GetString` (after the state check), so that
    /// a model whose outputs depend on its inputs at the same communication point can bring
    /// them up to date with the inputs set since it last did (nothing by default: outputs
    /// that depend on no input are up to date after each step). The getters then read.
    #[inline(always)]
    fn update_outputs(&mut self) {}
    /// Called by the layer after it wrote finite values into [`FmiModel::real_input_block`]
    /// (the inputs' fast path); the model's own setters see every other write. Nothing by
    /// default.
    #[inline(always)]
    fn input_block_written(&mut self) {}

    fn get_real(&self, vr: u32) -> Result<f64, ModelError>;
    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), ModelError>;
    fn get_integer(&self, vr: u32) -> Result<i32, ModelError>;
    fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), ModelError>;
    fn get_boolean(&self, vr: u32) -> Result<bool, ModelError>;
    fn set_boolean(&mut self, vr: u32, value: bool) -> Result<(), ModelError>;
    /// The string is copied by the layer into memory it owns until the next `fmi2GetString`.
    fn get_string(&self, vr: u32) -> Result<&str, ModelError>;
    fn set_string(&mut self, vr: u32, value: &str) -> Result<(), ModelError>;

    /// The only start time the model runs from, with what it means (e.g. `(0.0, "lift-off")`);
    /// `None` (the default): any. The default [`FmiModel::enter_initialization`] refuses another
    /// with [`ModelError::StartTime`].
    const FIXED_START_TIME: Option<(f64, &'static str)> = None;
    /// The model's clock, if it keeps one (the time its getters report): the default
    /// [`FmiModel::enter_initialization`] sets it to the start time. `None` by default.
    fn clock_mut(&mut self) -> Option<&mut f64> {
        None
    }
    /// `fmi2EnterInitializationMode`, after `fmi2SetupExperiment` (stop time if defined). By
    /// default: the start time checked against [`FmiModel::FIXED_START_TIME`], then written to
    /// [`FmiModel::clock_mut`].
    fn enter_initialization(
        &mut self,
        start_time: f64,
        _stop_time: Option<f64>,
        _log: &mut Logger,
    ) -> Result<(), ModelError> {
        if let Some((required, meaning)) = Self::FIXED_START_TIME {
            if start_time != required {
                return Err(ModelError::StartTime { required, meaning, got: start_time });
            }
        }
        if let Some(clock) = self.clock_mut() {
            *clock = start_time;
        }
        Ok(())
    }
    /// `fmi2ExitInitializationMode`: validate the parameters (the error names the variable)
    /// and compute the outputs at the start time.
    fn exit_initialization(&mut self, log: &mut Logger) -> Result<(), ModelError>;
    /// Advance from `t` to exactly `t + h` (`h > 0`; the layer has checked `t`).
    fn do_step(&mut self, t: f64, h: f64, log: &mut Logger) -> StepOutcome;
    /// `fmi2Terminate` (nothing by default).
    fn terminate(&mut self, _log: &mut Logger) -> Result<(), ModelError> {
        Ok(())
    }

    /// What an FMU state holds of the model: everything that influences later outputs.
    /// `fmi2GetFMUstate`/`fmi2SetFMUstate` keep it in memory as it is
    /// ([`FmiModel::save_state`], [`FmiModel::load_state`]); only `fmi2SerializeFMUstate`
    /// and `fmi2DeSerializeFMUstate` turn it into bytes and back. (A model whose state is
    /// naturally bytes uses `Vec<u8>`.)
    type State: Clone;
    /// The model's state now (`fmi2GetFMUstate`).
    fn save_state(&self) -> Self::State;
    /// Restores a state made by [`FmiModel::save_state`] or [`FmiModel::decode_state`] of
    /// this model (`fmi2SetFMUstate`).
    fn load_state(&mut self, state: &Self::State) -> Result<(), ModelError>;
    /// Appends the bytes of a state (`fmi2SerializeFMUstate`).
    fn encode_state(state: &Self::State, out: &mut Vec<u8>);
    /// The state of bytes written by [`FmiModel::encode_state`] of the same model
    /// (`fmi2DeSerializeFMUstate`); may refuse bytes it cannot read.
    fn decode_state(bytes: &[u8]) -> Result<Self::State, ModelError>;
}

/// The [`FmiModel`] state items of a model whose state is plain bytes, written and read by
/// its own `fn write_state(&self, out: &mut Vec<u8>)` and
/// `fn read_state(&mut self, bytes: &[u8]) -> Result<(), String>`: the layer keeps the bytes
/// as they are. Use inside `impl FmiModel for ...`.
#[macro_export]
macro_rules! fmi_state_as_bytes {
    () => {
        type State = Vec<u8>;
        fn save_state(&self) -> Vec<u8> {
            let mut out = Vec::new();
            self.write_state(&mut out);
            out
        }
        fn load_state(&mut self, state: &Vec<u8>) -> Result<(), $crate::ModelError> {
            self.read_state(state).map_err($crate::ModelError::State)
        }
        fn encode_state(state: &Vec<u8>, out: &mut Vec<u8>) {
            out.extend_from_slice(state);
        }
        fn decode_state(bytes: &[u8]) -> Result<Vec<u8>, $crate::ModelError> {
            Ok(bytes.to_vec())
        }
    };
}

/// What `fmi2NewDiscreteStates` reports after one pass of event iteration (the fields of
/// `fmi2EventInfo`; the layer writes them into the master's struct). Times in seconds.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct EventInfo {
    /// Another pass is needed: the master calls `fmi2NewDiscreteStates` again.
    pub new_discrete_states_needed: bool,
    /// The model cannot go on (a flight failure): the master stops; the reason was logged.
    pub terminate_simulation: bool,
    /// The nominals of the continuous states changed at this event.
    pub nominals_of_continuous_states_changed: bool,
    /// The continuous states were changed at this event (a re-initialisation): the master
    /// reads them again with `fmi2GetContinuousStates` and restarts its integrator.
    pub values_of_continuous_states_changed: bool,
    /// The next time event, if one is known (`nextEventTimeDefined`, `nextEventTime`).
    pub next_event_time: Option<f64>,
}

/// What `fmi2CompletedIntegratorStep` reports.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct IntegratorStepEnd {
    /// The model asks for event mode now (a step event: e.g. a state it keeps on a branch).
    pub enter_event_mode: bool,
    /// The model cannot go on (a flight failure): the master stops; the reason was logged.
    pub terminate_simulation: bool,
}

/// The facts of a [`ModelExchange`] model that the packer and the export macro read through
/// [`FmiModel::MODEL_EXCHANGE`] (made by [`ModelExchangeInfo::of`], never by hand).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ModelExchangeInfo {
    /// `numberOfContinuousStates` ([`ModelExchange::CONTINUOUS_STATES`]).
    pub continuous_states: usize,
    /// `numberOfEventIndicators` ([`ModelExchange::EVENT_INDICATORS`]).
    pub event_indicators: usize,
    /// `completedIntegratorStepNotNeeded="false"` when true
    /// ([`ModelExchange::COMPLETED_INTEGRATOR_STEP_NEEDED`]).
    pub completed_integrator_step_needed: bool,
}

impl ModelExchangeInfo {
    /// The info of `M`, from its [`ModelExchange`] constants.
    pub const fn of<M: ModelExchange>() -> Self {
        ModelExchangeInfo {
            continuous_states: M::CONTINUOUS_STATES,
            event_indicators: M::EVENT_INDICATORS,
            completed_integrator_step_needed: M::COMPLETED_INTEGRATOR_STEP_NEEDED,
        }
    }

    /// Whether `M`'s [`FmiModel::MODEL_EXCHANGE`] is `Some` of its own constants (the check
    /// `export_fmi2!(M, model_exchange)` makes at compile time).
    pub const fn declared_by<M: ModelExchange>() -> bool {
        match M::MODEL_EXCHANGE {
            Some(i) => {
                i.continuous_states == M::CONTINUOUS_STATES
                    && i.event_indicators == M::EVENT_INDICATORS
                    && i.completed_integrator_step_needed == M::COMPLETED_INTEGRATOR_STEP_NEEDED
            }
            None => false,
        }
    }
}

/// A model that is also an FMI 2.0 Model Exchange FMU (the master's solver integrates its
/// continuous states). The layer keeps the ME state machine (FMI 2.0.5 section 3.2.3:
/// Instantiated, InitializationMode, EventMode, ContinuousTimeMode, Terminated), checks
/// NULLs, array lengths (`nx`, `ni` must equal the constants below) and states before calling
/// in, exactly as for the Co-Simulation functions; a model only computes.
///
/// The continuous states are variables of [`FmiModel::variables`] whose derivatives are Real
/// variables declared with [`Variable::derivative_of`]; their order in
/// `<ModelStructure><Derivatives>` (the order of those derivative variables in the table) is
/// the order of the state vector of `fmi2GetContinuousStates`/`fmi2SetContinuousStates`/
/// `fmi2GetDerivatives`.
pub trait ModelExchange: FmiModel {
    /// `numberOfContinuousStates` (nx).
    const CONTINUOUS_STATES: usize;
    /// `numberOfEventIndicators` (ni).
    const EVENT_INDICATORS: usize;
    /// Whether the model needs `fmi2CompletedIntegratorStep` after every accepted integrator
    /// step (`completedIntegratorStepNotNeeded` is its negation); true by default.
    const COMPLETED_INTEGRATOR_STEP_NEEDED: bool = true;

    /// Called by the layer right after [`FmiModel::instantiate`] (and after each `fmi2Reset`,
    /// once the start values are written) when the instance was made with fmuType
    /// `fmi2ModelExchange`: a model whose Co-Simulation step does more than the master's
    /// integration will (its own integrator's bookkeeping) can switch that off here. Nothing
    /// by default.
    fn instantiated_for_model_exchange(&mut self) {}

    /// `fmi2SetTime` (continuous-time or event mode; the layer checks the time is finite).
    fn set_time(&mut self, t: f64);
    /// `fmi2SetContinuousStates`: `x.len() == CONTINUOUS_STATES`, all finite (the layer
    /// refuses a non-finite value, naming the state).
    fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), ModelError>;
    /// `fmi2GetContinuousStates` into `x` (`x.len() == CONTINUOUS_STATES`).
    fn get_continuous_states(&self, x: &mut [f64]);
    /// `fmi2GetNominalsOfContinuousStates` into `nominal` (positive; 1 by default).
    fn get_nominals_of_continuous_states(&self, nominal: &mut [f64]) {
        nominal.fill(1.0);
    }
    /// `fmi2GetDerivatives` at the time, states and inputs set (`dx.len() == CONTINUOUS_STATES`).
    /// A state where the model has no derivative (a non-finite result) is an error naming it.
    fn get_derivatives(&mut self, dx: &mut [f64]) -> Result<(), ModelError>;
    /// `fmi2GetEventIndicators` into `z` (`z.len() == EVENT_INDICATORS`): an event happens
    /// where one changes sign.
    fn get_event_indicators(&mut self, z: &mut [f64]) -> Result<(), ModelError>;
    /// `fmi2EnterEventMode` (nothing by default).
    fn enter_event_mode(&mut self, _log: &mut Logger) -> Result<(), ModelError> {
        Ok(())
    }
    /// One pass of `fmi2NewDiscreteStates`: handle the events due now (time events, state
    /// events whose indicators changed sign, discrete inputs set in event mode), change the
    /// discrete and, if needed, the continuous states. Also called once right after
    /// `fmi2ExitInitializationMode` by the master's event iteration.
    fn new_discrete_states(&mut self, log: &mut Logger) -> Result<EventInfo, ModelError>;
    /// `fmi2EnterContinuousTimeMode` (nothing by default).
    fn enter_continuous_time_mode(&mut self, _log: &mut Logger) -> Result<(), ModelError> {
        Ok(())
    }
    /// `fmi2CompletedIntegratorStep` after an accepted integrator step.
    /// `no_set_fmu_state_prior` is the master's promise not to restore an earlier FMU state.
    fn completed_integrator_step(
        &mut self,
        no_set_fmu_state_prior: bool,
        log: &mut Logger,
    ) -> Result<IntegratorStepEnd, ModelError>;
}
