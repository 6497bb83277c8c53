//! The co-simulation master: connects FMU instances by name and flies them with a fixed
//! communication step and one of two algorithms ([`Coupling`]), the couplings of
//! [`microlauncher::mission::fly_coupled`]:
//!
//! - Gauss-Seidel (the default): at each communication point t, read the outputs (the
//!   connected or recorded ones) of every FMU without direct feedthrough (the plant); then,
//!   for each FMU whose outputs depend on its inputs (`ModelStructure`; the controller), in
//!   the order of their connections, set its inputs and read its outputs; then set the
//!   inputs of the others; then `fmi2DoStep` every FMU from t to t + h. The controller's
//!   command of point t so drives the plant from t.
//! - Jacobi: read the outputs of every FMU, set the inputs of every FMU, step every FMU:
//!   an FMU's inputs over [t, t + h] are the outputs the others had at t before their own
//!   inputs of t were set (for the controller, the command of t - h).
//!
//! Integer and Boolean inputs are set only when their value changed.
//!
//! Errors: [`ConnectError`] for FMUs that cannot be connected, [`AlgebraicLoop`] for a
//! Gauss-Seidel order that does not exist, [`MasterError`] for everything else (a failed FMI
//! call keeps its [`CallError`]: call, status and log).

use std::collections::HashMap;
use std::fmt::Write as _;

use fmi2_export::types::*;
pub use microlauncher::mission::{Coupling, REFERENCE_STEP_S};
use microlauncher::mission::{Sample, Summary};

use crate::fmu::{Api, CallError, Causality, Fmi2, Fmu, FmuError, Instance, ModelDescription, VarType};

/// Why an input cannot be connected.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ConnectionProblem {
    #[error("input {fmu}.{input} ({ty}) is not connected: no other FMU has an output of that name")]
    NotConnected { fmu: String, input: String, ty: VarType },
    #[error("input {fmu}.{input} is {ty} but output {from}.{input} is {from_ty}")]
    TypeMismatch { fmu: String, input: String, ty: VarType, from: String, from_ty: VarType },
    #[error("input {fmu}.{input} has {} candidate outputs ({})", candidates.len(), candidates.join(", "))]
    Ambiguous { fmu: String, input: String, candidates: Vec<String> },
    #[error("input {fmu}.{input} is {what}, which the runner does not connect")]
    Unsupported { fmu: String, input: String, what: &'static str },
}

/// Every input that [`connect`] could not connect, one line each.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{}", problems.iter().map(ToString::to_string).collect::<Vec<_>>().join("\n"))]
pub struct ConnectError {
    pub problems: Vec<ConnectionProblem>,
}

/// The FMUs with direct feedthrough feed each other: no Gauss-Seidel order exists.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error(
    "the outputs of {} depend on their inputs and feed each other (an algebraic loop): the Gauss-Seidel coupling cannot order them; use the Jacobi coupling",
    fmus.join(", ")
)]
pub struct AlgebraicLoop {
    /// The model identifiers of the FMUs in the loop.
    pub fmus: Vec<String>,
}

/// Why the master could not be built, initialised or run. The `Display` text is this
/// error's own part; a cause is its [`std::error::Error::source`].
#[derive(Debug, thiserror::Error)]
pub enum MasterError {
    #[error(transparent)]
    Connect(#[from] ConnectError),
    #[error(transparent)]
    AlgebraicLoop(#[from] AlgebraicLoop),
    #[error(transparent)]
    Fmu(#[from] FmuError),
    /// An FMI call that did not succeed (initialisation, reading or setting values).
    #[error(transparent)]
    Call(#[from] Box<CallError>),
    #[error("no FMU has a {ty} output {name:?} (needed for the trajectory record)")]
    MissingRecordOutput { name: &'static str, ty: VarType },
    #[error("several FMUs have an output {name:?}")]
    AmbiguousRecordOutput { name: &'static str },
    #[error("a command bias needs the connected Real inputs command.u_m and command.u_n")]
    BiasWithoutInputs,
    #[error("command.u_m and command.u_n are inputs of different FMUs")]
    BiasInputsSplit,
    #[error("a command bias needs the Integer output stage of the FMU with command.u_m")]
    BiasWithoutStage,
    #[error("internal error: an index of the connection or sample tables is out of range")]
    IndexOutOfRange,
    #[error("--set {name}: {instance}.{name} is an {causality} variable, not a parameter")]
    SetNotParameter { name: String, instance: String, causality: &'static str },
    #[error("--set {name}={value}")]
    SetFailed { name: String, value: String, source: Box<FmuError> },
    #[error("--set {name}: no FMU has a parameter of that name{}", if similar.is_empty() { String::new() } else { format!(" (similar: {})", similar.join(", ")) })]
    UnknownParameter { name: String, similar: Vec<String> },
    #[error("the communication step must be positive (got {0})")]
    BadStep(f64),
}

/// One connection: an output of one FMU feeds the input of the same name of another.
#[derive(Clone, Debug, PartialEq)]
pub struct Connection {
    pub name: String,
    pub ty: VarType,
    /// Index of the FMU that owns the output, and its value reference.
    pub from: usize,
    pub from_vr: fmi2ValueReference,
    /// Index of the FMU that owns the input, and its value reference.
    pub to: usize,
    pub to_vr: fmi2ValueReference,
}

/// Connects every input of every FMU to the output of the same name of another FMU.
/// Fails when an input has no such output, when two FMUs offer it, or when the types differ.
pub fn connect(mds: &[&ModelDescription]) -> Result<Vec<Connection>, ConnectError> {
    let mut connections = Vec::new();
    let mut problems = Vec::new();
    for (to, md) in mds.iter().enumerate() {
        for input in md.with_causality(Causality::Input) {
            if !input.is_scalar_value() {
                let what = if input.dimensions > 0 { "an array" } else { "a UInt64" };
                problems.push(ConnectionProblem::Unsupported {
                    fmu: md.model_identifier.clone(),
                    input: input.name.clone(),
                    what,
                });
                continue;
            }
            let sources: Vec<(usize, &crate::fmu::ScalarVariable)> = mds
                .iter()
                .enumerate()
                .filter(|(from, _)| *from != to)
                .filter_map(|(from, m)| {
                    m.variable(&input.name)
                        .filter(|v| v.causality == Causality::Output && v.is_scalar_value())
                        .map(|v| (from, v))
                })
                .collect();
            match sources.as_slice() {
                [] => problems.push(ConnectionProblem::NotConnected {
                    fmu: md.model_identifier.clone(),
                    input: input.name.clone(),
                    ty: input.ty,
                }),
                [(from, out)] if out.ty != input.ty => problems.push(ConnectionProblem::TypeMismatch {
                    fmu: md.model_identifier.clone(),
                    input: input.name.clone(),
                    ty: input.ty,
                    from: mds[*from].model_identifier.clone(),
                    from_ty: out.ty,
                }),
                [(from, out)] => connections.push(Connection {
                    name: input.name.clone(),
                    ty: input.ty,
                    from: *from,
                    from_vr: out.value_reference,
                    to,
                    to_vr: input.value_reference,
                }),
                many => problems.push(ConnectionProblem::Ambiguous {
                    fmu: md.model_identifier.clone(),
                    input: input.name.clone(),
                    candidates: many.iter().map(|(f, _)| mds[*f].model_identifier.clone()).collect(),
                }),
            }
        }
    }
    if problems.is_empty() {
        Ok(connections)
    } else {
        Err(ConnectError { problems })
    }
}

/// The connection table, one line per connection.
pub fn connection_table(mds: &[&ModelDescription], connections: &[Connection]) -> String {
    let mut out = String::new();
    let width = connections.iter().map(|c| c.name.len()).max().unwrap_or(0);
    let _ = writeln!(out, "{} connections:", connections.len());
    for c in connections {
        let _ = writeln!(
            out,
            "  {:<18} {:<w$} (vr {:>4}) -> {:<18} {:<w$} (vr {:>4})  {}",
            mds[c.from].model_identifier,
            c.name,
            c.from_vr,
            mds[c.to].model_identifier,
            c.name,
            c.to_vr,
            c.ty,
            w = width
        );
    }
    out
}

/// The output values of one FMU that the run uses (connected to an input or recorded in the
/// [`Sample`]), read in one call per type.
#[derive(Default)]
struct Outputs {
    real_vrs: Vec<fmi2ValueReference>,
    int_vrs: Vec<fmi2ValueReference>,
    bool_vrs: Vec<fmi2ValueReference>,
    string_vrs: Vec<fmi2ValueReference>,
    string: Vec<String>,
    /// Where this FMU's values start in [`Values`] (Real, Integer, Boolean).
    at: (usize, usize, usize),
    /// value reference and type -> index in [`Values`] (strings: in `string`)
    index: HashMap<(VarType, fmi2ValueReference), usize>,
    by_name: HashMap<String, (VarType, usize)>,
}

/// The values of every FMU's [`Outputs`], one flat slice per type (FMU after FMU), so that
/// a connection or a sample field is one index. Boxed slices: their lengths, which
/// [`Master::new`] checks every index table against (see [`at`]), cannot change.
struct Values {
    real: Box<[f64]>,
    int: Box<[i32]>,
    boolean: Box<[fmi2Boolean]>,
}

/// The number of values of each type of [`Values`], counted while the [`Outputs`] are laid out.
#[derive(Clone, Copy, Default)]
struct ValueCounts {
    real: usize,
    int: usize,
    boolean: usize,
}

impl Values {
    fn zeroed(n: ValueCounts) -> Values {
        Values { real: vec![0.0; n.real].into(), int: vec![0; n.int].into(), boolean: vec![0; n.boolean].into() }
    }
}

impl Outputs {
    /// The outputs of `md` that `used` accepts, placed in [`Values`] after the `counts`
    /// already there (`counts` then includes them).
    ///
    /// The Real ones are read in value-reference order, and a gap of at most
    /// [`MAX_READ_GAP`] value references between two of them is read too when every one of
    /// them is a Real variable of `md` (the values are not used): an FMU can serve a call
    /// with consecutive value references as one copy (this project's FMUs do, see
    /// `fmi::export`), which costs less than skipping the few outputs the run does not use.
    fn new(md: &ModelDescription, used: impl Fn(&str) -> bool, counts: &mut ValueCounts) -> Outputs {
        let mut o = Outputs { at: (counts.real, counts.int, counts.boolean), ..Default::default() };
        let mut real: Vec<&crate::fmu::ScalarVariable> = Vec::new();
        for v in md.with_causality(Causality::Output).filter(|v| v.is_scalar_value() && used(&v.name)) {
            let ty = if v.ty == VarType::Enumeration { VarType::Integer } else { v.ty };
            let (vrs, at) = match ty {
                VarType::Real => {
                    real.push(v);
                    continue;
                }
                VarType::Integer | VarType::Enumeration => (&mut o.int_vrs, o.at.1),
                VarType::Boolean => (&mut o.bool_vrs, o.at.2),
                VarType::String => (&mut o.string_vrs, 0),
                // Not a scalar value (filtered out above).
                VarType::UInt64 => continue,
            };
            let i = at + vrs.len();
            vrs.push(v.value_reference);
            o.index.insert((ty, v.value_reference), i);
            o.by_name.insert(v.name.clone(), (ty, i));
        }
        real.sort_by_key(|v| v.value_reference);
        let is_real =
            |vr: fmi2ValueReference| md.variables.iter().any(|v| v.value_reference == vr && v.ty == VarType::Real);
        for v in real {
            let r = v.value_reference;
            if let Some(&last) = o.real_vrs.last() {
                if r == last {
                    // The same value reference under a second name (an alias).
                    o.by_name.insert(v.name.clone(), (VarType::Real, o.at.0 + o.real_vrs.len() - 1));
                    continue;
                }
                let gap = last + 1..r;
                if gap.len() <= MAX_READ_GAP && gap.clone().all(is_real) {
                    o.real_vrs.extend(gap);
                }
            }
            let i = o.at.0 + o.real_vrs.len();
            o.real_vrs.push(r);
            o.index.insert((VarType::Real, r), i);
            o.by_name.insert(v.name.clone(), (VarType::Real, i));
        }
        *counts = ValueCounts {
            real: o.at.0 + o.real_vrs.len(),
            int: o.at.1 + o.int_vrs.len(),
            boolean: o.at.2 + o.bool_vrs.len(),
        };
        o
    }

    #[inline(always)]
    fn read<A: Api>(&mut self, inst: &Instance<A>, values: &mut Values) -> Result<(), Box<CallError>> {
        if !self.real_vrs.is_empty() {
            inst.get_real(&self.real_vrs, &mut values.real[self.at.0..self.at.0 + self.real_vrs.len()])?;
        }
        if !self.int_vrs.is_empty() {
            inst.get_integer(&self.int_vrs, &mut values.int[self.at.1..self.at.1 + self.int_vrs.len()])?;
        }
        if !self.bool_vrs.is_empty() {
            inst.get_boolean(&self.bool_vrs, &mut values.boolean[self.at.2..self.at.2 + self.bool_vrs.len()])?;
        }
        if !self.string_vrs.is_empty() {
            self.string = inst.get_string(&self.string_vrs)?;
        }
        Ok(())
    }
}

/// The largest run of unused Real value references [`Outputs::new`] reads to keep a read
/// in one run of consecutive value references.
pub const MAX_READ_GAP: usize = 4;

/// The inputs of one FMU with the output each one reads (FMU index, index in its vector).
#[derive(Default)]
struct Inputs {
    real_vrs: Vec<fmi2ValueReference>,
    real_src: Vec<usize>,
    real: Vec<f64>,
    int_vrs: Vec<fmi2ValueReference>,
    int_src: Vec<usize>,
    int: Vec<i32>,
    bool_vrs: Vec<fmi2ValueReference>,
    bool_src: Vec<usize>,
    boolean: Vec<fmi2Boolean>,
    string_vrs: Vec<fmi2ValueReference>,
    string_src: Vec<(usize, usize)>,
    /// The FMU holds `int` / `boolean` (set successfully since they last changed).
    int_sent: bool,
    bool_sent: bool,
    /// (index in `real`, bias) added to those Real inputs after the gather while
    /// `bias_on` ([`CommandBias`]; empty without one).
    bias: Vec<(usize, f64)>,
    bias_on: bool,
    /// `Some(k)` when the Real inputs' sources are the consecutive values `k ..` of
    /// [`Values::real`] (in the inputs' value-reference order): they are set from there,
    /// without the gather into `real` (see [`Inputs::write`]).
    real_run: Option<usize>,
}

impl Inputs {
    fn new(to: usize, connections: &[Connection], outputs: &[Outputs]) -> Inputs {
        let mut i = Inputs::default();
        for c in connections.iter().filter(|c| c.to == to) {
            let ty = if c.ty == VarType::Enumeration { VarType::Integer } else { c.ty };
            let src = outputs[c.from].index[&(ty, c.from_vr)];
            match ty {
                VarType::Real => {
                    i.real_vrs.push(c.to_vr);
                    i.real_src.push(src);
                }
                VarType::Integer | VarType::Enumeration => {
                    i.int_vrs.push(c.to_vr);
                    i.int_src.push(src);
                }
                VarType::Boolean => {
                    i.bool_vrs.push(c.to_vr);
                    i.bool_src.push(src);
                }
                VarType::String => {
                    i.string_vrs.push(c.to_vr);
                    i.string_src.push((c.from, src));
                }
                // `connect` connects no UInt64.
                VarType::UInt64 => {}
            }
        }
        // Set in value-reference order (an FMU can take consecutive ones as one copy).
        let mut real: Vec<(fmi2ValueReference, usize)> =
            i.real_vrs.iter().copied().zip(i.real_src.iter().copied()).collect();
        real.sort_by_key(|&(vr, _)| vr);
        (i.real_vrs, i.real_src) = real.into_iter().unzip();
        i.real = vec![0.0; i.real_vrs.len()];
        i.real_run = consecutive_run(&i.real_src);
        i.int = vec![0; i.int_vrs.len()];
        i.boolean = vec![0; i.bool_vrs.len()];
        i
    }

    /// Sets the inputs of `inst` from `values` (and the strings of `outputs`).
    ///
    /// # Safety
    /// Every index of `real_src`, `int_src` and `bool_src` is less than the length of
    /// `values.real`, `values.int` and `values.boolean` ([`Master::new`] checks it).
    #[inline(always)]
    unsafe fn write<A: Api>(
        &mut self,
        inst: &Instance<A>,
        outputs: &[Outputs],
        values: &Values,
    ) -> Result<(), Box<CallError>> {
        if let (Some(k), false) = (self.real_run, self.bias_on) {
            // The sources are one run of the values read: set from there (the FMUs' own
            // layout: the plant reads the controller's commands this way; the controller's
            // 26 inputs are two runs of the plant's outputs, 106-124 and 132-138, and take
            // the gather below).
            inst.set_real(&self.real_vrs, &values.real[k..k + self.real_vrs.len()])?;
        } else if !self.real_vrs.is_empty() {
            for (v, &k) in self.real.iter_mut().zip(&self.real_src) {
                // SAFETY: k < values.real.len() (this function's contract).
                *v = unsafe { at(&values.real, k) };
            }
            if self.bias_on {
                for &(i, b) in &self.bias {
                    self.real[i] += b;
                }
            }
            inst.set_real(&self.real_vrs, &self.real)?;
        }
        // Integer and Boolean inputs (the stage, the cut-off) change a few times per flight:
        // they are set at the first step and then only when a value changed (an FMU keeps
        // an input's value until it is set again), one C call saved per type and step.
        let int_vrs = &self.int_vrs;
        // SAFETY (both): every index of int_src and bool_src is inside its slice (this
        // function's contract).
        unsafe {
            send_if_changed(&mut self.int, &self.int_src, &values.int, &mut self.int_sent, |v| {
                inst.set_integer(int_vrs, v)
            })?
        };
        let bool_vrs = &self.bool_vrs;
        unsafe {
            send_if_changed(&mut self.boolean, &self.bool_src, &values.boolean, &mut self.bool_sent, |v| {
                inst.set_boolean(bool_vrs, v)
            })?
        };
        if !self.string_vrs.is_empty() {
            let s: Vec<&str> = self.string_src.iter().map(|&(f, k)| outputs[f].string[k].as_str()).collect();
            inst.set_string(&self.string_vrs, &s)?;
        }
        Ok(())
    }
}

/// `Some(src[0])` when `src` is a non-empty run of consecutive indices `src[0], src[0] + 1, ..`.
fn consecutive_run(src: &[usize]) -> Option<usize> {
    let &k = src.first()?;
    src.iter().enumerate().all(|(i, &s)| s == k + i).then_some(k)
}

/// `values[k]` without a bounds check, for the indices of the run's index tables
/// ([`Inputs`]' `*_src`, [`Master`]'s `real_src`, `int_src`): the gathers of every step
/// (about 60 values) cost half as many instructions so.
///
/// # Safety
/// `k < values.len()`. What proves it for the tables: [`Master::new`] checks every index
/// of every table against the length of its slice of [`Values`] before it returns the
/// master (and fails otherwise); the slices are boxed (their lengths cannot change) and
/// the tables are private to this module and never written after `Master::new`.
#[inline(always)]
unsafe fn at<T: Copy>(values: &[T], k: usize) -> T {
    debug_assert!(k < values.len());
    // SAFETY: k < values.len() (the caller's contract).
    unsafe { *values.get_unchecked(k) }
}

/// Gathers `buf[i] = values[src[i]]` and passes `buf` to `set` when a value changed or it was
/// never sent (`sent` stays false if `set` fails, so the next step retries): the Integer and
/// Boolean inputs, which an FMU keeps until they are set again.
///
/// # Safety
/// Every index of `src` is less than `values.len()`.
unsafe fn send_if_changed<T: Copy + PartialEq>(
    buf: &mut [T],
    src: &[usize],
    values: &[T],
    sent: &mut bool,
    set: impl FnOnce(&[T]) -> Result<(), Box<CallError>>,
) -> Result<(), Box<CallError>> {
    if buf.is_empty() {
        return Ok(());
    }
    let mut changed = !*sent;
    for (v, &k) in buf.iter_mut().zip(src) {
        // SAFETY: k < values.len() (this function's contract).
        let x = unsafe { at(values, k) };
        changed |= *v != x;
        *v = x;
    }
    if changed {
        *sent = false;
        set(buf)?;
        *sent = true;
    }
    Ok(())
}

/// The FMU output behind each Real field of [`Sample`], in [`fill_sample`]'s order (the
/// time is the master's).
pub const SAMPLE_REALS: [&str; 34] = [
    "altitude",
    "speed",
    "mach",
    "dynamic_pressure",
    "mass",
    "thrust",
    "propellant_remaining",
    "climb_angle",
    "attitude.start.pitch",
    "guidance.desired.pitch",
    "aero.alpha",
    "attitude.start.yaw",
    "guidance.desired.yaw",
    "aero.beta",
    "track_angle",
    "rates.p",
    "attitude.start.roll",
    "actuator.delta_l",
    "actuator.delta_m",
    "actuator.delta_n",
    "attitude.geographic.pitch",
    "attitude.geographic.yaw",
    "attitude.geographic.roll",
    "orbit.semi_major_axis",
    "orbit.eccentricity",
    "orbit.inclination",
    "orbit.perigee_altitude",
    "orbit.apogee_altitude",
    "position_eci.x",
    "position_eci.y",
    "position_eci.z",
    "velocity_eci.x",
    "velocity_eci.y",
    "velocity_eci.z",
];

/// The FMU output behind each Integer field of [`Sample`], in [`fill_sample`]'s order.
pub const SAMPLE_INTEGERS: [&str; 3] = ["guidance.phase", "stage", "guidance.angle_set"];

/// Writes the sample at time `t` from the values of [`SAMPLE_REALS`] and
/// [`SAMPLE_INTEGERS`] (`r(k)`, `i(k)`: the value of entry k) into `s`, field by field:
/// each value goes from the read values to its field with no copy in between (a `Sample {
/// .. }` literal of 37 gathered values has the compiler keep them on the stack first).
#[inline(always)]
fn fill_sample(s: &mut Sample, t: f64, r: impl Fn(usize) -> f64, i: impl Fn(usize) -> i32) {
    s.time_s = t;
    s.phase = i(0);
    s.stage = i(1);
    s.altitude_m = r(0);
    s.speed_m_s = r(1);
    s.mach = r(2);
    s.dynamic_pressure_pa = r(3);
    s.mass_kg = r(4);
    s.thrust_n = r(5);
    s.propellant_kg = r(6);
    s.climb_angle_rad = r(7);
    s.pitch_rad = r(8);
    s.pitch_desired_rad = r(9);
    s.alpha_rad = r(10);
    s.yaw_rad = r(11);
    s.yaw_desired_rad = r(12);
    s.beta_rad = r(13);
    s.track_angle_rad = r(14);
    s.roll_rate_rad_s = r(15);
    s.roll_rad = r(16);
    s.delta_l = r(17);
    s.delta_m_rad = r(18);
    s.delta_n_rad = r(19);
    s.geographic_pitch_rad = r(20);
    s.geographic_yaw_rad = r(21);
    s.geographic_roll_rad = r(22);
    s.angle_set = i(2);
    s.semi_major_axis_m = r(23);
    s.eccentricity = r(24);
    s.inclination_rad = r(25);
    s.perigee_altitude_m = r(26);
    s.apogee_altitude_m = r(27);
    s.position_eci_m[0] = r(28);
    s.position_eci_m[1] = r(29);
    s.position_eci_m[2] = r(30);
    s.velocity_eci_m_s[0] = r(31);
    s.velocity_eci_m_s[1] = r(32);
    s.velocity_eci_m_s[2] = r(33);
    // Every field of Sample is named here (no `..`): a field added to Sample fails to
    // compile until it is filled above.
    let Sample {
        time_s: _,
        phase: _,
        stage: _,
        altitude_m: _,
        speed_m_s: _,
        mach: _,
        dynamic_pressure_pa: _,
        mass_kg: _,
        thrust_n: _,
        propellant_kg: _,
        climb_angle_rad: _,
        pitch_rad: _,
        pitch_desired_rad: _,
        alpha_rad: _,
        yaw_rad: _,
        yaw_desired_rad: _,
        beta_rad: _,
        track_angle_rad: _,
        roll_rate_rad_s: _,
        roll_rad: _,
        delta_l: _,
        delta_m_rad: _,
        delta_n_rad: _,
        geographic_pitch_rad: _,
        geographic_yaw_rad: _,
        geographic_roll_rad: _,
        angle_set: _,
        semi_major_axis_m: _,
        eccentricity: _,
        inclination_rad: _,
        perigee_altitude_m: _,
        apogee_altitude_m: _,
        position_eci_m: _,
        velocity_eci_m_s: _,
    } = s;
}

/// The guidance phase of the end of the mission (cut-off).
pub const END_OF_MISSION_PHASE: i32 = 8;

/// `orbit.apogee_altitude` of the plant FMU for an open orbit.
pub const OPEN_ORBIT_APOGEE_M: f64 = 1e30;

/// What the run is asked to do.
#[derive(Clone, Debug)]
pub struct RunOptions {
    /// Communication step h [s].
    pub step: f64,
    /// The algorithm (module doc).
    pub coupling: Coupling,
    /// Stop time [s].
    pub stop: f64,
    /// Coast after the end of mission (phase 8) [s].
    pub coast: f64,
    /// Parameters to set before the initialisation: (name, value as text).
    pub sets: Vec<(String, String)>,
    /// Enable the models' event log categories (stage events, phase changes) and echo
    /// every FMU message to stderr as it arrives.
    pub echo_events: bool,
    /// A constant bias on the nozzle commands on their way to the plant (none by default).
    pub bias: Option<CommandBias>,
    /// Communication points t_k = k h (as campaign/lib.py's fmpy loop computes them)
    /// instead of the default t accumulated as t + h (the plant's and the in-process
    /// mission's clock). The FMUs take the time they are given: the two clocks differ by
    /// rounding errors (75.00000000000146 s against 75 s at step 7500 of 10 ms), enough to move an
    /// event by a step.
    pub index_time: bool,
}

impl Default for RunOptions {
    fn default() -> Self {
        RunOptions {
            step: REFERENCE_STEP_S,
            coupling: Coupling::GaussSeidel,
            stop: 7000.0,
            coast: 5700.0,
            sets: Vec::new(),
            echo_events: false,
            bias: None,
            index_time: false,
        }
    }
}

/// A constant bias the master adds to the `command.u_m` / `command.u_n` inputs (of the FMU
/// that has them, the plant) after copying them from the controller's outputs, at every
/// communication point where the `stage` output (the plant's) read at that point is in
/// `stages` (any stage if `None`): a thrust misalignment, as campaign/lib.py's fmpy loop applies it. With a bias
/// the addition is done even when it is zero (x + 0.0 turns -0.0 into +0.0, as the fmpy
/// loop does); without one ([`RunOptions::bias`] `None`) the inputs are copied untouched.
#[derive(Clone, Debug, PartialEq)]
pub struct CommandBias {
    pub u_m: f64,
    pub u_n: f64,
    /// The stages during which it applies; `None`: every stage.
    pub stages: Option<Vec<i32>>,
}

/// The dynamic pressure from which the incidence maxima of the [`Summary`] are taken [Pa].
pub use microlauncher::mission::QMIN_INCIDENCE_PA;

/// Why the run ended.
#[derive(Clone, Debug, PartialEq)]
pub enum StopReason {
    /// End of mission (phase 8) at `at` plus the coast.
    EndOfMissionCoast { end_of_mission_s: f64 },
    /// The stop time.
    StopTime,
    /// A DoStep did not return fmi2OK.
    StepFailed,
}

/// The altitude extremes of the coast after the end of mission.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Extremes {
    pub from_s: f64,
    pub to_s: f64,
    pub min_altitude_m: f64,
    pub min_time_s: f64,
    pub max_altitude_m: f64,
    pub max_time_s: f64,
}

impl Extremes {
    pub fn mean_m(&self) -> f64 {
        0.5 * (self.min_altitude_m + self.max_altitude_m)
    }
    pub fn spread_m(&self) -> f64 {
        self.max_altitude_m - self.min_altitude_m
    }
}

/// What the run produced.
#[derive(Clone, Debug)]
pub struct RunResult {
    pub summary: Summary,
    pub stop_reason: StopReason,
    /// The failing DoStep and its log, when the run stopped on one.
    pub failure: Option<CallError>,
    /// Samples from the first one with phase 8 to the end.
    pub extremes: Option<Extremes>,
    /// The sample at the end of mission (first one with phase 8).
    pub at_end_of_mission: Option<Sample>,
    pub steps: usize,
    pub wall_s: f64,
}

/// The two instances, their connections and the per-step buffers; `A` the FMI version of
/// the FMUs ([`crate::fmu::Api`]: a type, so the loop is compiled for each version).
pub struct Master<A: Api = Fmi2> {
    pub instances: Vec<Instance<A>>,
    pub connections: Vec<Connection>,
    outputs: Vec<Outputs>,
    values: Values,
    inputs: Vec<Inputs>,
    /// Index in [`Values`] of each [`SAMPLE_REALS`] and [`SAMPLE_INTEGERS`] entry.
    real_src: [usize; 34],
    int_src: [usize; 3],
    phase_src: usize,
    /// With a [`CommandBias`]: (FMU index whose inputs it biases, index of the `stage`
    /// output in [`Values`], the stages).
    bias: Option<(usize, usize, Option<Vec<i32>>)>,
    /// The Gauss-Seidel order: the FMUs without direct feedthrough, and those with it in
    /// the order of their connections (an FMU after the ones its inputs come from); `Err`
    /// when the feedthrough FMUs' connections form a loop (an algebraic loop).
    order: Result<(Vec<usize>, Vec<usize>), AlgebraicLoop>,
}

/// The Gauss-Seidel order of [`Master::order`].
fn gauss_seidel_order(
    mds: &[&ModelDescription],
    connections: &[Connection],
) -> Result<(Vec<usize>, Vec<usize>), AlgebraicLoop> {
    let direct: Vec<usize> = (0..mds.len()).filter(|&i| !mds[i].feedthrough).collect();
    let mut left: Vec<usize> = (0..mds.len()).filter(|&i| mds[i].feedthrough).collect();
    let mut ordered = Vec::new();
    while !left.is_empty() {
        // The next one: no input from a feedthrough FMU not yet ordered.
        let ready =
            left.iter().position(|&f| !connections.iter().any(|c| c.to == f && c.from != f && left.contains(&c.from)));
        let Some(k) = ready else {
            return Err(AlgebraicLoop { fmus: left.iter().map(|&i| mds[i].model_identifier.clone()).collect() });
        };
        ordered.push(left.remove(k));
    }
    Ok((direct, ordered))
}

impl<A: Api> Master<A> {
    /// Instantiates the FMUs (instance name = model identifier), connects them, and maps
    /// the [`Sample`] fields to their outputs.
    pub fn new(fmus: Vec<Fmu<A>>, opts: &RunOptions) -> Result<Master<A>, MasterError> {
        let mds: Vec<ModelDescription> = fmus.iter().map(|f| f.md.clone()).collect();
        let refs: Vec<&ModelDescription> = mds.iter().collect();
        let connections = connect(&refs)?;
        let mut instances = Vec::new();
        for f in fmus {
            let name = f.md.model_identifier.clone();
            instances.push(Instance::instantiate(f, &name, false, opts.echo_events)?);
        }
        // Only the outputs the run uses are read at each step: the connected ones and the
        // ones the trajectory record holds.
        let mut counts = ValueCounts::default();
        let outputs: Vec<Outputs> = mds
            .iter()
            .enumerate()
            .map(|(f, md)| {
                let used = |name: &str| {
                    SAMPLE_REALS.contains(&name)
                        || SAMPLE_INTEGERS.contains(&name)
                        || connections.iter().any(|c| c.from == f && c.name == name)
                };
                Outputs::new(md, used, &mut counts)
            })
            .collect();
        let values = Values::zeroed(counts);
        let inputs: Vec<Inputs> = (0..mds.len()).map(|to| Inputs::new(to, &connections, &outputs)).collect();
        let find = |name: &'static str, want: VarType| -> Result<usize, MasterError> {
            let hits: Vec<usize> = outputs
                .iter()
                .filter_map(|o| o.by_name.get(name).filter(|(t, _)| *t == want).map(|(_, i)| *i))
                .collect();
            match hits.as_slice() {
                [one] => Ok(*one),
                [] => Err(MasterError::MissingRecordOutput { name, ty: want }),
                _ => Err(MasterError::AmbiguousRecordOutput { name }),
            }
        };
        let mut real_src = [0; 34];
        for (slot, name) in real_src.iter_mut().zip(SAMPLE_REALS) {
            *slot = find(name, VarType::Real)?;
        }
        let mut int_src = [0; 3];
        for (slot, name) in int_src.iter_mut().zip(SAMPLE_INTEGERS) {
            *slot = find(name, VarType::Integer)?;
        }
        let phase_src = find("guidance.phase", VarType::Integer)?;
        let mut inputs = inputs;
        let mut bias = None;
        if let Some(b) = &opts.bias {
            let to_of = |name: &str| {
                connections.iter().find(|c| c.name == name && c.ty == VarType::Real).map(|c| (c.to, c.to_vr))
            };
            let (Some((to, vr_m)), Some((to_n, vr_n))) = (to_of("command.u_m"), to_of("command.u_n")) else {
                return Err(MasterError::BiasWithoutInputs);
            };
            if to != to_n {
                return Err(MasterError::BiasInputsSplit);
            }
            let slot = |vr| inputs[to].real_vrs.iter().position(|&v| v == vr).expect("a connected input");
            let (i_m, i_n) = (slot(vr_m), slot(vr_n));
            let stage_src = outputs[to]
                .by_name
                .get("stage")
                .filter(|(t, _)| *t == VarType::Integer)
                .map(|(_, i)| *i)
                .ok_or(MasterError::BiasWithoutStage)?;
            inputs[to].bias = vec![(i_m, b.u_m), (i_n, b.u_n)];
            bias = Some((to, stage_src, b.stages.clone()));
        }
        // What makes `at` sound (its safety contract): every index of the tables is inside
        // its slice of `values` (boxed: its length is fixed from here on).
        let (nr, ni, nb) = (values.real.len(), values.int.len(), values.boolean.len());
        let inputs_ok = inputs.iter().all(|i| {
            i.real_src.iter().all(|&k| k < nr)
                && i.int_src.iter().all(|&k| k < ni)
                && i.bool_src.iter().all(|&k| k < nb)
        });
        let bias_ok = bias.as_ref().is_none_or(|(_, k, _)| *k < ni);
        if !(inputs_ok
            && bias_ok
            && real_src.iter().all(|&k| k < nr)
            && int_src.iter().all(|&k| k < ni)
            && phase_src < ni)
        {
            return Err(MasterError::IndexOutOfRange);
        }
        let order = gauss_seidel_order(&refs, &connections);
        Ok(Master { instances, connections, outputs, values, inputs, real_src, int_src, phase_src, bias, order })
    }

    pub fn connection_table(&self) -> String {
        let mds: Vec<&ModelDescription> = self.instances.iter().map(|i| i.md()).collect();
        connection_table(&mds, &self.connections)
    }

    /// Sets the `--set` parameters (each in every FMU that has a parameter of that name).
    fn apply_sets(&self, sets: &[(String, String)]) -> Result<(), MasterError> {
        for (name, value) in sets {
            let mut found = false;
            for inst in &self.instances {
                let Some(v) = inst.md().variable(name) else { continue };
                if v.causality != Causality::Parameter {
                    return Err(MasterError::SetNotParameter {
                        name: name.clone(),
                        instance: inst.name.clone(),
                        causality: v.causality.name(),
                    });
                }
                inst.set_from_text(name, value).map_err(|e| MasterError::SetFailed {
                    name: name.clone(),
                    value: value.clone(),
                    source: Box::new(e),
                })?;
                found = true;
            }
            if !found {
                let similar: Vec<String> = self
                    .instances
                    .iter()
                    .flat_map(|i| i.md().with_causality(Causality::Parameter))
                    .map(|v| v.name.as_str())
                    .filter(|n| n.contains(name.as_str()) || name.contains(*n))
                    .take(8)
                    .map(str::to_string)
                    .collect();
                return Err(MasterError::UnknownParameter { name: name.clone(), similar });
            }
        }
        Ok(())
    }

    /// Initialises both FMUs (parameters set in the Instantiated state, start time 0).
    pub fn initialise(&self, opts: &RunOptions) -> Result<(), MasterError> {
        for inst in &self.instances {
            if opts.echo_events {
                let cats: Vec<&str> = inst
                    .md()
                    .log_categories
                    .iter()
                    .map(String::as_str)
                    .filter(|c| matches!(*c, "logEvents" | "logPhases"))
                    .collect();
                if !cats.is_empty() {
                    inst.set_debug_logging(true, &cats)?;
                }
            }
        }
        self.apply_sets(&opts.sets)?;
        for inst in &self.instances {
            inst.setup_experiment(0.0, None)?;
            inst.enter_initialization_mode()?;
        }
        for inst in &self.instances {
            inst.exit_initialization_mode()?;
        }
        Ok(())
    }

    /// Sets the inputs of FMU `to` from the values read.
    #[inline(always)]
    fn write_inputs(&mut self, to: usize) -> Result<(), Box<CallError>> {
        // SAFETY: `Master::new` checked every index of the inputs' tables against `values`
        // (see `at`).
        unsafe { self.inputs[to].write(&self.instances[to], &self.outputs, &self.values) }
    }

    /// Writes the sample of the values read at `t` into `s`.
    #[inline(always)]
    fn sample(&self, s: &mut Sample, t: f64) {
        let (real, int) = (&self.values.real[..], &self.values.int[..]);
        // SAFETY (both): `Master::new` checked every index of real_src and int_src against
        // `values` (see `at`).
        fill_sample(s, t, |k| unsafe { at(real, self.real_src[k]) }, |k| unsafe { at(int, self.int_src[k]) });
        // The plant FMU reports the apogee of an open orbit as 1e30 (its documented
        // stand-in for infinity); the in-process record has +inf there.
        if s.apogee_altitude_m >= OPEN_ORBIT_APOGEE_M {
            s.apogee_altitude_m = f64::INFINITY;
        }
    }

    /// Flies from t = 0 (after [`Master::initialise`]): steps of `opts.step` with
    /// `opts.coupling` until the end of mission plus the coast, the stop time or a failed
    /// DoStep. Calls `record` with every sample (index k, t = k h accumulated as t + h like
    /// the plant's clock), which holds the outputs of every FMU at t as the algorithm reads
    /// them (with Gauss-Seidel the controller's command of t).
    pub fn run(&mut self, opts: &RunOptions, mut record: impl FnMut(usize, &Sample)) -> Result<RunResult, MasterError> {
        let h = opts.step;
        if !(h > 0.0 && h.is_finite()) {
            return Err(MasterError::BadStep(h));
        }
        // (FMUs read first and set last, FMUs set then read in order.)
        let (direct, fed) = match opts.coupling {
            Coupling::GaussSeidel => self.order.clone()?,
            Coupling::Jacobi => ((0..self.instances.len()).collect(), Vec::new()),
        };
        let wall = std::time::Instant::now();
        let n_stop = (opts.stop / h).round() as usize;
        let n_coast = (opts.coast.max(0.0) / h).round() as usize;
        let mut end_k = n_stop;
        let mut summary = Summary::default();
        let mut stop_reason = StopReason::StopTime;
        let mut failure = None;
        let mut extremes: Option<Extremes> = None;
        let mut at_end: Option<Sample> = None;
        let mut t = 0.0_f64;
        let mut k = 0usize;
        let mut s = Sample::default();
        loop {
            for &f in &direct {
                self.outputs[f].read(&self.instances[f], &mut self.values)?;
            }
            for &f in &fed {
                self.write_inputs(f)?;
                self.outputs[f].read(&self.instances[f], &mut self.values)?;
            }
            self.sample(&mut s, t);
            let phase = self.values.int[self.phase_src];
            if phase == END_OF_MISSION_PHASE && at_end.is_none() {
                at_end = Some(s);
                if k + n_coast < end_k {
                    end_k = k + n_coast;
                    stop_reason = StopReason::EndOfMissionCoast { end_of_mission_s: t };
                }
            }
            if at_end.is_some() {
                let e = extremes.get_or_insert(Extremes {
                    from_s: t,
                    to_s: t,
                    min_altitude_m: f64::INFINITY,
                    min_time_s: t,
                    max_altitude_m: f64::NEG_INFINITY,
                    max_time_s: t,
                });
                e.to_s = t;
                if s.altitude_m < e.min_altitude_m {
                    e.min_altitude_m = s.altitude_m;
                    e.min_time_s = t;
                }
                if s.altitude_m > e.max_altitude_m {
                    e.max_altitude_m = s.altitude_m;
                    e.max_time_s = t;
                }
            }
            summary.push(&s);
            record(k, &s);
            if k >= end_k {
                break;
            }
            // The inputs not set yet, from the outputs read at t, then every FMU steps.
            if let Some((to, stage_src, stages)) = &self.bias {
                self.inputs[*to].bias_on = stages.as_ref().is_none_or(|s| s.contains(&self.values.int[*stage_src]));
            }
            for &to in &direct {
                self.write_inputs(to)?;
            }
            let mut failed = None;
            for inst in &self.instances {
                if let Err(e) = inst.do_step(t, h) {
                    failed = Some(e);
                    break;
                }
            }
            if let Some(e) = failed {
                stop_reason = StopReason::StepFailed;
                failure = Some(*e);
                break;
            }
            if opts.index_time {
                k += 1;
                t = k as f64 * h;
            } else {
                t += h;
                k += 1;
            }
        }
        Ok(RunResult {
            summary,
            stop_reason,
            failure,
            extremes,
            at_end_of_mission: at_end,
            steps: k,
            wall_s: wall.elapsed().as_secs_f64(),
        })
    }

    /// `fmi2Terminate` on every instance (they are freed when the master is dropped).
    pub fn terminate(&self) -> Vec<CallError> {
        self.instances.iter().filter_map(|i| i.terminate().err().map(|e| *e)).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A model description with Real inputs `ins`, Real outputs `outs` and, per output, its
    /// `dependencies` attribute (`None`: absent).
    fn md(id: &str, ins: &[&str], outs: &[(&str, Option<&str>)]) -> ModelDescription {
        let mut vars = String::new();
        let mut index = 0;
        let mut unknowns = String::new();
        for (k, n) in ins.iter().enumerate() {
            vars += &format!(
                r#"<ScalarVariable name="{n}" valueReference="{k}" causality="input"><Real start="0"/></ScalarVariable>"#
            );
            index += 1;
        }
        for (k, (n, deps)) in outs.iter().enumerate() {
            vars += &format!(
                r#"<ScalarVariable name="{n}" valueReference="{}" causality="output"><Real/></ScalarVariable>"#,
                100 + k
            );
            index += 1;
            unknowns += &match deps {
                Some(d) => format!(r#"<Unknown index="{index}" dependencies="{d}"/>"#),
                None => format!(r#"<Unknown index="{index}"/>"#),
            };
        }
        let xml = format!(
            r#"<?xml version="1.0"?><fmiModelDescription fmiVersion="2.0" modelName="{id}" guid="g"><CoSimulation modelIdentifier="{id}"/><ModelVariables>{vars}</ModelVariables><ModelStructure><Outputs>{unknowns}</Outputs></ModelStructure></fmiModelDescription>"#
        );
        ModelDescription::parse(&xml).unwrap()
    }

    #[test]
    fn an_fmi3_array_or_uint64_input_is_refused_by_name_and_never_a_source() {
        let a = ModelDescription::parse3(
            r#"<?xml version="1.0"?><fmiModelDescription fmiVersion="3.0" modelName="A" instantiationToken="t"><CoSimulation modelIdentifier="A"/><ModelVariables><Float64 name="x" valueReference="1" causality="input" start="0 0"><Dimension start="2"/></Float64><UInt64 name="n" valueReference="2" causality="input" start="1"/><Float64 name="y" valueReference="3" causality="input" start="0"/></ModelVariables><ModelStructure/></fmiModelDescription>"#,
        )
        .unwrap();
        let b = ModelDescription::parse3(
            r#"<?xml version="1.0"?><fmiModelDescription fmiVersion="3.0" modelName="B" instantiationToken="t"><CoSimulation modelIdentifier="B"/><ModelVariables><Float64 name="y" valueReference="1" causality="output"><Dimension start="2"/></Float64></ModelVariables><ModelStructure><Output valueReference="1"/></ModelStructure></fmiModelDescription>"#,
        )
        .unwrap();
        let e = connect(&[&a, &b]).unwrap_err();
        assert_eq!(
            e.to_string(),
            "input A.x is an array, which the runner does not connect\n\
             input A.n is a UInt64, which the runner does not connect\n\
             input A.y (Real) is not connected: no other FMU has an output of that name"
        );
    }

    #[test]
    fn a_consecutive_run_of_sources_is_recognised_and_nothing_else() {
        assert_eq!(consecutive_run(&[5, 6, 7]), Some(5));
        assert_eq!(consecutive_run(&[0]), Some(0));
        assert_eq!(consecutive_run(&[]), None);
        assert_eq!(consecutive_run(&[5, 7, 8]), None, "a gap");
        assert_eq!(consecutive_run(&[6, 5]), None, "reversed");
        assert_eq!(consecutive_run(&[5, 5]), None, "a repeat");
    }

    #[test]
    fn feedthrough_is_read_from_the_output_dependencies() {
        assert!(!md("P", &["u"], &[("y", Some(""))]).feedthrough, "depends on no input");
        assert!(md("C", &["y"], &[("u", Some("1"))]).feedthrough, "lists the input");
        assert!(md("C", &["y"], &[("u", None)]).feedthrough, "no attribute: depends on every known");
        assert!(!md("S", &[], &[("u", None)]).feedthrough, "no attribute but no input");
        // A dependency on another output (index 3 is the second output) is not feedthrough.
        assert!(!md("Q", &["a"], &[("x", Some("")), ("z", Some("2"))]).feedthrough);
    }

    #[test]
    fn the_gauss_seidel_order_puts_feedthrough_fmus_after_their_sources_and_refuses_a_loop() {
        let plant = md("P", &["u"], &[("y", Some(""))]);
        let ctrl = md("C", &["w"], &[("u", Some("1"))]);
        let filter = md("F", &["y"], &[("w", Some("1"))]);
        // plant y -> filter -> w -> controller -> u -> plant: the filter before the controller,
        // whatever their places in the list.
        let mds = [&plant, &ctrl, &filter];
        let connections = connect(&mds).unwrap();
        assert_eq!(gauss_seidel_order(&mds, &connections).unwrap(), (vec![0], vec![2, 1]));
        // Two feedthrough FMUs feeding each other: an algebraic loop.
        let a = md("A", &["x"], &[("y", Some("1"))]);
        let b = md("B", &["y"], &[("x", Some("1"))]);
        let mds = [&a, &b];
        let connections = connect(&mds).unwrap();
        let e = gauss_seidel_order(&mds, &connections).unwrap_err();
        assert_eq!(e.fmus, ["A", "B"]);
        let text = e.to_string();
        assert!(text.contains("algebraic loop") && text.contains("A, B"), "{text}");
    }
}
