//! The generic bodies of the FMI 3.0 Model Exchange functions, called by the wrappers that
//! `export_fmi3!(M, model_exchange)` generates for a model `M` that is also an
//! [`fmi2_export::ModelExchange`].
//!
//! As the Co-Simulation bodies drive an FMI 2.0 Co-Simulation instance, these drive an FMI 2.0
//! Model Exchange instance (made with `fmi2ModelExchange`) through `fmi2_export::export_me`:
//! its checks of `nx`/`nEventIndicators` (against `numberOfContinuousStates` and
//! `numberOfEventIndicators`), of non-finite times and states (`fmi3Error`, naming the state
//! variable), its `fmi3Discard` of a non-finite derivative or indicator, its event iteration,
//! are the FMI 2.0 layer's, their log lines rewritten to the FMI 3.0 function names. This
//! layer adds the FMI 3.0 state machine ([`Func3::mask_me`]: Instantiated,
//! ConfigurationMode, InitializationMode, EventMode, ContinuousTimeMode, Terminated, Error),
//! `fmi3UpdateDiscreteStates`' six results (FMI 2.0's `fmi2EventInfo`), and the two counts,
//! which FMI 2.0 had only in the XML. NULL result pointers are refused before any call.

use fmi2_export::export_me as me2;
use fmi2_export::types::{fmi2EventInfo, fmi2False};
use fmi2_export::ModelExchange;

use super::export::{from2, guarded, instantiate, ok2};
use super::instance::{Func3, Interface3, State3};
use super::types::fmi3Status::*;
use super::types::*;
use super::Fmi3Model;

/// `fmi3InstantiateModelExchange`: the shared instantiation over an FMI 2.0 Model Exchange
/// instance. NULL on any refusal (logged when the master gave a callback).
///
/// # Safety
/// Pointer arguments must be NULL or valid per the FMI 3.0 standard.
pub unsafe fn fmi3_instantiate_model_exchange<M: Fmi3Model + ModelExchange>(
    instance_name: fmi3String,
    instantiation_token: fmi3String,
    resource_path: fmi3String,
    visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    instance_environment: fmi3InstanceEnvironment,
    log_message: Option<fmi3LogMessageCallback>,
) -> fmi3Instance {
    // SAFETY: per the contract.
    unsafe {
        instantiate::<M>(
            Interface3::ModelExchange,
            instance_name,
            instantiation_token,
            resource_path,
            visible,
            logging_on,
            instance_environment,
            log_message,
            || None,
            Some(me2::fmi2_get_event_indicators::<M>),
            fmi2_export::export::fmi2_instantiate_me::<M>,
        )
    }
}

/// A mode change: the FMI 2.0 call, then `next` when it succeeded.
///
/// # Safety
/// `c` NULL or a live instance.
unsafe fn mode<M: Fmi3Model + ModelExchange>(
    c: fmi3Instance,
    f: Func3,
    call: unsafe fn(fmi2_export::types::fmi2Component) -> fmi2_export::types::fmi2Status,
    next: State3,
) -> fmi3Status {
    // SAFETY: per the contract.
    unsafe {
        guarded::<M>(c, f, |inst| {
            let s = call(inst.inner);
            if ok2(s) {
                inst.layer.state = next;
            }
            from2(s)
        })
    }
}

/// `fmi3EnterEventMode` (EventMode, ContinuousTimeMode): `fmi2EnterEventMode`.
///
/// # Safety
/// `c` NULL or a live instance.
pub unsafe fn fmi3_enter_event_mode<M: Fmi3Model + ModelExchange>(c: fmi3Instance) -> fmi3Status {
    // SAFETY: per the contract.
    unsafe { mode::<M>(c, Func3::EnterEventMode, me2::fmi2_enter_event_mode::<M>, State3::EventMode) }
}

/// `fmi3EnterContinuousTimeMode` (EventMode): `fmi2EnterContinuousTimeMode`.
///
/// # Safety
/// `c` NULL or a live instance.
pub unsafe fn fmi3_enter_continuous_time_mode<M: Fmi3Model + ModelExchange>(c: fmi3Instance) -> fmi3Status {
    // SAFETY: per the contract.
    unsafe {
        mode::<M>(
            c,
            Func3::EnterContinuousTimeMode,
            me2::fmi2_enter_continuous_time_mode::<M>,
            State3::ContinuousTimeMode,
        )
    }
}

/// `fmi3UpdateDiscreteStates` (EventMode): one pass of `fmi2NewDiscreteStates`, its
/// `fmi2EventInfo` written to the six results (`discreteStatesNeedUpdate` is FMI 2.0's
/// `newDiscreteStatesNeeded`; `nextEventTime` is 0 when none is defined).
///
/// # Safety
/// `c` NULL or a live instance; the pointers NULL (refused) or writable.
#[allow(clippy::too_many_arguments)]
pub unsafe fn fmi3_update_discrete_states<M: Fmi3Model + ModelExchange>(
    c: fmi3Instance,
    discrete_states_need_update: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    nominals_of_continuous_states_changed: *mut fmi3Boolean,
    values_of_continuous_states_changed: *mut fmi3Boolean,
    next_event_time_defined: *mut fmi3Boolean,
    next_event_time: *mut fmi3Float64,
) -> fmi3Status {
    // SAFETY: per the contract.
    unsafe {
        guarded::<M>(c, Func3::UpdateDiscreteStates, |inst| {
            let need = discrete_states_need_update.as_mut().ok_or("discreteStatesNeedUpdate is NULL")?;
            let term = terminate_simulation.as_mut().ok_or("terminateSimulation is NULL")?;
            let nominals =
                nominals_of_continuous_states_changed.as_mut().ok_or("nominalsOfContinuousStatesChanged is NULL")?;
            let values =
                values_of_continuous_states_changed.as_mut().ok_or("valuesOfContinuousStatesChanged is NULL")?;
            let defined = next_event_time_defined.as_mut().ok_or("nextEventTimeDefined is NULL")?;
            let t_next = next_event_time.as_mut().ok_or("nextEventTime is NULL")?;
            let mut info = fmi2EventInfo {
                newDiscreteStatesNeeded: fmi2False,
                terminateSimulation: fmi2False,
                nominalsOfContinuousStatesChanged: fmi2False,
                valuesOfContinuousStatesChanged: fmi2False,
                nextEventTimeDefined: fmi2False,
                nextEventTime: 0.0,
            };
            let s = me2::fmi2_new_discrete_states::<M>(inst.inner, &mut info);
            if ok2(s) {
                *need = u8::from(info.newDiscreteStatesNeeded != 0);
                *term = u8::from(info.terminateSimulation != 0);
                *nominals = u8::from(info.nominalsOfContinuousStatesChanged != 0);
                *values = u8::from(info.valuesOfContinuousStatesChanged != 0);
                *defined = u8::from(info.nextEventTimeDefined != 0);
                *t_next = info.nextEventTime;
            }
            from2(s)
        })
    }
}

/// `fmi3CompletedIntegratorStep` (ContinuousTimeMode).
///
/// # Safety
/// `c` NULL or a live instance; the pointers NULL (refused) or writable.
pub unsafe fn fmi3_completed_integrator_step<M: Fmi3Model + ModelExchange>(
    c: fmi3Instance,
    no_set_fmu_state_prior: fmi3Boolean,
    enter_event_mode: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
) -> fmi3Status {
    // SAFETY: per the contract.
    unsafe {
        guarded::<M>(c, Func3::CompletedIntegratorStep, |inst| {
            let enter = enter_event_mode.as_mut().ok_or("enterEventMode is NULL")?;
            let term = terminate_simulation.as_mut().ok_or("terminateSimulation is NULL")?;
            let (mut e, mut t) = (0i32, 0i32);
            let s = me2::fmi2_completed_integrator_step::<M>(
                inst.inner,
                i32::from(no_set_fmu_state_prior != 0),
                &mut e,
                &mut t,
            );
            if ok2(s) {
                *enter = u8::from(e != 0);
                *term = u8::from(t != 0);
            }
            from2(s)
        })
    }
}

/// `fmi3SetTime` (EventMode, ContinuousTimeMode): a finite time.
///
/// # Safety
/// `c` NULL or a live instance.
#[inline]
pub unsafe fn fmi3_set_time<M: Fmi3Model + ModelExchange>(c: fmi3Instance, time: fmi3Float64) -> fmi3Status {
    // SAFETY: per the contract.
    unsafe { guarded::<M>(c, Func3::SetTime, |inst| from2(me2::fmi2_set_time::<M>(inst.inner, time))) }
}

/// `fmi3SetContinuousStates` (ContinuousTimeMode): `nContinuousStates` finite states.
///
/// # Safety
/// `c` NULL or a live instance; `x` NULL (refused) or `nx` readable values.
#[inline]
pub unsafe fn fmi3_set_continuous_states<M: Fmi3Model + ModelExchange>(
    c: fmi3Instance,
    x: *const fmi3Float64,
    nx: usize,
) -> fmi3Status {
    // SAFETY: per the contract.
    unsafe {
        guarded::<M>(c, Func3::SetContinuousStates, |inst| {
            from2(me2::fmi2_set_continuous_states::<M>(inst.inner, x, nx))
        })
    }
}

/// `fmi3GetContinuousStateDerivatives` (EventMode, ContinuousTimeMode, Terminated): FMI
/// 2.0's `fmi2GetDerivatives`.
///
/// # Safety
/// `c` NULL or a live instance; `dx` NULL (refused) or `nx` writable values.
#[inline]
pub unsafe fn fmi3_get_continuous_state_derivatives<M: Fmi3Model + ModelExchange>(
    c: fmi3Instance,
    dx: *mut fmi3Float64,
    nx: usize,
) -> fmi3Status {
    // SAFETY: per the contract.
    unsafe {
        guarded::<M>(c, Func3::GetContinuousStateDerivatives, |inst| {
            from2(me2::fmi2_get_derivatives::<M>(inst.inner, dx, nx))
        })
    }
}

/// `fmi3GetEventIndicators`.
///
/// # Safety
/// `c` NULL or a live instance; `z` NULL (refused) or `ni` writable values.
#[inline]
pub unsafe fn fmi3_get_event_indicators<M: Fmi3Model + ModelExchange>(
    c: fmi3Instance,
    z: *mut fmi3Float64,
    ni: usize,
) -> fmi3Status {
    // SAFETY: per the contract.
    unsafe {
        guarded::<M>(c, Func3::GetEventIndicators, |inst| from2(me2::fmi2_get_event_indicators::<M>(inst.inner, z, ni)))
    }
}

/// `fmi3GetContinuousStates`.
///
/// # Safety
/// `c` NULL or a live instance; `x` NULL (refused) or `nx` writable values.
pub unsafe fn fmi3_get_continuous_states<M: Fmi3Model + ModelExchange>(
    c: fmi3Instance,
    x: *mut fmi3Float64,
    nx: usize,
) -> fmi3Status {
    // SAFETY: per the contract.
    unsafe {
        guarded::<M>(c, Func3::GetContinuousStates, |inst| {
            from2(me2::fmi2_get_continuous_states::<M>(inst.inner, x, nx))
        })
    }
}

/// `fmi3GetNominalsOfContinuousStates`.
///
/// # Safety
/// `c` NULL or a live instance; `nominals` NULL (refused) or `nx` writable values.
pub unsafe fn fmi3_get_nominals_of_continuous_states<M: Fmi3Model + ModelExchange>(
    c: fmi3Instance,
    nominals: *mut fmi3Float64,
    nx: usize,
) -> fmi3Status {
    // SAFETY: per the contract.
    unsafe {
        guarded::<M>(c, Func3::GetNominalsOfContinuousStates, |inst| {
            from2(me2::fmi2_get_nominals_of_continuous_states::<M>(inst.inner, nominals, nx))
        })
    }
}

/// `fmi3GetNumberOfEventIndicators`: the model's `EVENT_INDICATORS` (no structural
/// parameter changes it).
///
/// # Safety
/// `c` NULL or a live instance; `n` NULL (refused) or writable.
pub unsafe fn fmi3_get_number_of_event_indicators<M: Fmi3Model + ModelExchange>(
    c: fmi3Instance,
    n: *mut usize,
) -> fmi3Status {
    // SAFETY: per the contract.
    unsafe {
        guarded::<M>(c, Func3::GetNumberOfEventIndicators, |_| {
            *n.as_mut().ok_or("nEventIndicators is NULL")? = M::EVENT_INDICATORS;
            Ok(fmi3OK)
        })
    }
}

/// `fmi3GetNumberOfContinuousStates`: the model's `CONTINUOUS_STATES`.
///
/// # Safety
/// `c` NULL or a live instance; `n` NULL (refused) or writable.
pub unsafe fn fmi3_get_number_of_continuous_states<M: Fmi3Model + ModelExchange>(
    c: fmi3Instance,
    n: *mut usize,
) -> fmi3Status {
    // SAFETY: per the contract.
    unsafe {
        guarded::<M>(c, Func3::GetNumberOfContinuousStates, |_| {
            *n.as_mut().ok_or("nContinuousStates is NULL")? = M::CONTINUOUS_STATES;
            Ok(fmi3OK)
        })
    }
}
