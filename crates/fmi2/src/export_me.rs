//! The generic bodies of the ten FMI 2.0 Model Exchange functions, called by the wrappers that
//! `export_fmi2!(M, model_exchange)` generates for a model `M: ModelExchange`.
//!
//! Each goes through the same [`guarded`] as the Co-Simulation functions (NULL instance,
//! `catch_unwind`, the state mask of [`Func::mask`] and the interface check: on an instance
//! made with `fmi2CoSimulation` every one of them is `fmi2Error`). The array lengths are
//! checked against the model's constants (`nx` against `numberOfContinuousStates`, `ni`
//! against `numberOfEventIndicators`) before any slice is made; a wrong length is
//! `fmi2Error` with a line naming the function, the length given and the one expected.
//!
//! Values are checked where the master or the model could hand over a non-number:
//! `fmi2SetTime` refuses a non-finite time and `fmi2SetContinuousStates` a non-finite state
//! (naming the state variable), both `fmi2Error`; a non-finite derivative or event indicator
//! from the model is `fmi2Discard` naming the derivative variable or the indicator (FMI 2.0
//! section 2.1.3: the master may retry with a smaller step), the instance keeps its state;
//! a nominal that is not positive and finite, or a non-finite `nextEventTime`, is `fmi2Error`
//! (a model bug). The calls that succeed allocate nothing.

use super::export::{all_finite, guarded, slice_in, slice_out, status_of, Fail};
use super::instance::{Func, Instance, State};
use super::logging::Logger;
use super::model::ModelExchange;
use super::types::fmi2Status::*;
use super::types::*;

/// `fmi2True`/`fmi2False` of a Rust bool.
fn fmi_bool(b: bool) -> fmi2Boolean {
    if b {
        fmi2True
    } else {
        fmi2False
    }
}

/// The length check of an `nx` or `ni` argument.
fn check_len(given: usize, expected: usize, what: &str, attribute: &str) -> Result<(), Fail> {
    if given == expected {
        Ok(())
    } else {
        Err(Fail::Error(format!("{what} = {given} given, {expected} expected ({attribute})")))
    }
}

/// The name and value reference of the table variable at `index` (for messages).
fn var_label<M: ModelExchange>(inst: &Instance<M>, index: Option<usize>) -> String {
    match index.map(|i| &inst.vars[i]) {
        Some(v) => format!("{} (vr {})", v.name, v.value_reference),
        None => "?".to_string(),
    }
}

/// The state variable of state-vector element `k`.
#[cold]
fn state_label<M: ModelExchange>(inst: &Instance<M>, k: usize) -> String {
    var_label(inst, inst.me.as_ref().and_then(|t| t.states.get(k).copied()))
}

/// The derivative variable of state-vector element `k`.
#[cold]
fn derivative_label<M: ModelExchange>(inst: &Instance<M>, k: usize) -> String {
    var_label(inst, inst.me.as_ref().and_then(|t| t.derivatives.get(k).copied()))
}

/// The first element that is not finite.
fn first_non_finite(v: &[f64]) -> Option<(usize, f64)> {
    v.iter().copied().enumerate().find(|(_, x)| !x.is_finite())
}

/// Runs a model call that takes the logger and returns the worst status it logged.
fn with_log<M: ModelExchange, T>(
    inst: &mut Instance<M>,
    f: impl FnOnce(&mut M, &mut Logger) -> Result<T, crate::ModelError>,
) -> Result<(T, fmi2Status), Fail> {
    let Instance { model, sink, .. } = inst;
    let mut log = Logger::new(sink);
    let r = f(model, &mut log)?;
    Ok((r, log.worst()))
}

// ---- Modes ---------------------------------------------------------------------------------

/// `fmi2EnterEventMode`: ContinuousTimeMode (or EventMode) to EventMode.
///
/// # Safety
/// `c` NULL or a live instance.
pub unsafe fn fmi2_enter_event_mode<M: ModelExchange>(c: fmi2Component) -> fmi2Status {
    // SAFETY: per the contract.
    unsafe {
        guarded::<M>(c, Func::EnterEventMode, |inst| {
            let ((), worst) = with_log(inst, |m, log| m.enter_event_mode(log))?;
            inst.set_state(State::EventMode);
            status_of(worst)
        })
    }
}

/// `fmi2NewDiscreteStates`: one pass of the event iteration; fills `*eventInfo`.
///
/// # Safety
/// `c` NULL or a live instance; `event_info` NULL (refused) or writable.
pub unsafe fn fmi2_new_discrete_states<M: ModelExchange>(
    c: fmi2Component,
    event_info: *mut fmi2EventInfo,
) -> fmi2Status {
    // SAFETY: per the contract.
    unsafe {
        guarded::<M>(c, Func::NewDiscreteStates, |inst| {
            let out = event_info.as_mut().ok_or("eventInfo is NULL")?;
            let (info, worst) = with_log(inst, |m, log| m.new_discrete_states(log))?;
            if let Some(t) = info.next_event_time {
                if !t.is_finite() {
                    return Err(format!("the model reported nextEventTime {t}, not a finite time").into());
                }
            }
            *out = fmi2EventInfo {
                newDiscreteStatesNeeded: fmi_bool(info.new_discrete_states_needed),
                terminateSimulation: fmi_bool(info.terminate_simulation),
                nominalsOfContinuousStatesChanged: fmi_bool(info.nominals_of_continuous_states_changed),
                valuesOfContinuousStatesChanged: fmi_bool(info.values_of_continuous_states_changed),
                nextEventTimeDefined: fmi_bool(info.next_event_time.is_some()),
                nextEventTime: info.next_event_time.unwrap_or(0.0),
            };
            status_of(worst)
        })
    }
}

/// `fmi2EnterContinuousTimeMode`: EventMode to ContinuousTimeMode.
///
/// # Safety
/// `c` NULL or a live instance.
pub unsafe fn fmi2_enter_continuous_time_mode<M: ModelExchange>(c: fmi2Component) -> fmi2Status {
    // SAFETY: per the contract.
    unsafe {
        guarded::<M>(c, Func::EnterContinuousTimeMode, |inst| {
            let ((), worst) = with_log(inst, |m, log| m.enter_continuous_time_mode(log))?;
            inst.set_state(State::ContinuousTimeMode);
            status_of(worst)
        })
    }
}

/// `fmi2CompletedIntegratorStep`: writes `*enterEventMode` and `*terminateSimulation`.
///
/// # Safety
/// `c` NULL or a live instance; the pointers NULL (refused) or writable.
pub unsafe fn fmi2_completed_integrator_step<M: ModelExchange>(
    c: fmi2Component,
    no_set_fmu_state_prior: fmi2Boolean,
    enter_event_mode: *mut fmi2Boolean,
    terminate_simulation: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: per the contract.
    unsafe {
        guarded::<M>(c, Func::CompletedIntegratorStep, |inst| {
            let enter = enter_event_mode.as_mut().ok_or("enterEventMode is NULL")?;
            let terminate = terminate_simulation.as_mut().ok_or("terminateSimulation is NULL")?;
            let (end, worst) = with_log(inst, |m, log| m.completed_integrator_step(no_set_fmu_state_prior != 0, log))?;
            *enter = fmi_bool(end.enter_event_mode);
            *terminate = fmi_bool(end.terminate_simulation);
            status_of(worst)
        })
    }
}

// ---- Time, states, derivatives, event indicators -------------------------------------------

/// `fmi2SetTime` (EventMode, ContinuousTimeMode): a finite time.
///
/// # Safety
/// `c` NULL or a live instance.
#[inline]
pub unsafe fn fmi2_set_time<M: ModelExchange>(c: fmi2Component, time: fmi2Real) -> fmi2Status {
    // SAFETY: per the contract.
    unsafe {
        guarded::<M>(c, Func::SetTime, |inst| {
            if !time.is_finite() {
                return Err(format!("time {time} is not finite").into());
            }
            inst.layer.time = time;
            inst.model.set_time(time);
            status_of(fmi2OK)
        })
    }
}

/// `fmi2SetContinuousStates` (ContinuousTimeMode): `nx` finite states.
///
/// # Safety
/// `c` NULL or a live instance; `x` NULL (refused) or `nx` readable values.
#[inline]
pub unsafe fn fmi2_set_continuous_states<M: ModelExchange>(
    c: fmi2Component,
    x: *const fmi2Real,
    nx: usize,
) -> fmi2Status {
    // SAFETY: per the contract.
    unsafe {
        guarded::<M>(c, Func::SetContinuousStates, |inst| {
            check_len(nx, M::CONTINUOUS_STATES, "nx", "numberOfContinuousStates")?;
            let x = slice_in(x, nx, "x[]")?;
            if !all_finite(x) {
                return Err(non_finite_state(inst, x));
            }
            inst.model.set_continuous_states(x)?;
            status_of(fmi2OK)
        })
    }
}

/// The refusal of a non-finite state (off the path of the calls that succeed).
#[cold]
#[inline(never)]
fn non_finite_state<M: ModelExchange>(inst: &Instance<M>, x: &[f64]) -> Fail {
    let (k, v) = first_non_finite(x).unwrap_or((0, f64::NAN));
    Fail::Error(format!("x[{k}] = {v} for the state {} is not finite", state_label(inst, k)))
}

/// `fmi2GetContinuousStates`.
///
/// # Safety
/// `c` NULL or a live instance; `x` NULL (refused) or `nx` writable values.
pub unsafe fn fmi2_get_continuous_states<M: ModelExchange>(
    c: fmi2Component,
    x: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    // SAFETY: per the contract.
    unsafe {
        guarded::<M>(c, Func::GetContinuousStates, |inst| {
            check_len(nx, M::CONTINUOUS_STATES, "nx", "numberOfContinuousStates")?;
            let x = slice_out(x, nx, "x[]")?;
            inst.model.get_continuous_states(x);
            status_of(fmi2OK)
        })
    }
}

/// `fmi2GetNominalsOfContinuousStates`: each positive and finite (else `fmi2Error`).
///
/// # Safety
/// `c` NULL or a live instance; `x_nominal` NULL (refused) or `nx` writable values.
pub unsafe fn fmi2_get_nominals_of_continuous_states<M: ModelExchange>(
    c: fmi2Component,
    x_nominal: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    // SAFETY: per the contract.
    unsafe {
        guarded::<M>(c, Func::GetNominalsOfContinuousStates, |inst| {
            check_len(nx, M::CONTINUOUS_STATES, "nx", "numberOfContinuousStates")?;
            let out = slice_out(x_nominal, nx, "x_nominal[]")?;
            inst.model.get_nominals_of_continuous_states(out);
            if let Some(k) = out.iter().position(|&v| !(v.is_finite() && v > 0.0)) {
                return Err(format!(
                    "the model's nominal {} of the state {} is not positive and finite",
                    out[k],
                    state_label(inst, k)
                )
                .into());
            }
            status_of(fmi2OK)
        })
    }
}

/// `fmi2GetDerivatives` at the time, states and inputs set. A non-finite derivative is
/// `fmi2Discard` naming the derivative variable (the instance keeps its state).
///
/// # Safety
/// `c` NULL or a live instance; `derivatives` NULL (refused) or `nx` writable values.
#[inline]
pub unsafe fn fmi2_get_derivatives<M: ModelExchange>(
    c: fmi2Component,
    derivatives: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    // SAFETY: per the contract.
    unsafe {
        guarded::<M>(c, Func::GetDerivatives, |inst| {
            check_len(nx, M::CONTINUOUS_STATES, "nx", "numberOfContinuousStates")?;
            let dx = slice_out(derivatives, nx, "derivatives[]")?;
            inst.model.get_derivatives(dx)?;
            if !all_finite(dx) {
                return Err(non_finite_derivative(inst, dx));
            }
            status_of(fmi2OK)
        })
    }
}

/// The discard of a non-finite derivative (off the path of the calls that succeed).
#[cold]
#[inline(never)]
fn non_finite_derivative<M: ModelExchange>(inst: &Instance<M>, dx: &[f64]) -> Fail {
    let (k, v) = first_non_finite(dx).unwrap_or((0, f64::NAN));
    Fail::Discard(format!(
        "the derivative {} is {v} at t = {} s; the model has no derivative there",
        derivative_label(inst, k),
        inst.layer.time
    ))
}

/// `fmi2GetEventIndicators`. A non-finite indicator is `fmi2Discard` naming it.
///
/// # Safety
/// `c` NULL or a live instance; `event_indicators` NULL (refused) or `ni` writable values.
#[inline]
pub unsafe fn fmi2_get_event_indicators<M: ModelExchange>(
    c: fmi2Component,
    event_indicators: *mut fmi2Real,
    ni: usize,
) -> fmi2Status {
    // SAFETY: per the contract.
    unsafe {
        guarded::<M>(c, Func::GetEventIndicators, |inst| {
            check_len(ni, M::EVENT_INDICATORS, "ni", "numberOfEventIndicators")?;
            let z = slice_out(event_indicators, ni, "eventIndicators[]")?;
            inst.model.get_event_indicators(z)?;
            if !all_finite(z) {
                let (k, v) = first_non_finite(z).unwrap_or((0, f64::NAN));
                return Err(Fail::Discard(format!(
                    "event indicator {k} is {v} at t = {} s; the model has no indicator there",
                    inst.layer.time
                )));
            }
            status_of(fmi2OK)
        })
    }
}
