//! The C types of `fmi2TypesPlatform.h` and `fmi2FunctionTypes.h` (FMI 2.0.x, platform
//! "default"), spelled as in the standard so the signatures read like the header.
//!
//! Values that arrive *from* the master (`fmi2Type`, `fmi2StatusKind`, `fmi2Boolean`) are
//! plain `i32` aliases with named constants, never Rust enums: an out-of-range integer in a
//! Rust enum would be undefined behaviour. `fmi2Status` is only ever produced by this layer
//! (return values, logger argument, `fmi2GetStatus` output), so it is a `#[repr(C)]` enum.
#![allow(non_camel_case_types, non_upper_case_globals, non_snake_case)]

use std::ffi::{c_char, c_void};

/// `fmi2Component`: the opaque instance handle (a `Box<Instance<M>>` turned raw).
pub type fmi2Component = *mut c_void;
/// `fmi2ComponentEnvironment`: the master's pointer, handed back to the logger unchanged.
pub type fmi2ComponentEnvironment = *mut c_void;
/// `fmi2FMUstate`: the opaque FMU-state handle (a `Box<Snapshot>` turned raw).
pub type fmi2FMUstate = *mut c_void;
pub type fmi2ValueReference = u32;
pub type fmi2Real = f64;
pub type fmi2Integer = i32;
/// `fmi2Boolean` is an `int`: [`fmi2True`] = 1, [`fmi2False`] = 0 (any non-zero reads as true).
pub type fmi2Boolean = i32;
pub type fmi2Char = c_char;
pub type fmi2String = *const c_char;
pub type fmi2Byte = c_char;

pub const fmi2True: fmi2Boolean = 1;
pub const fmi2False: fmi2Boolean = 0;

/// `fmi2Status`, in the standard's order; the numeric values are part of the ABI.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum fmi2Status {
    fmi2OK = 0,
    fmi2Warning = 1,
    fmi2Discard = 2,
    fmi2Error = 3,
    fmi2Fatal = 4,
    fmi2Pending = 5,
}

/// `fmi2Type` (an `int` from the master).
pub type fmi2Type = i32;
pub const fmi2ModelExchange: fmi2Type = 0;
pub const fmi2CoSimulation: fmi2Type = 1;

/// `fmi2StatusKind` (an `int` from the master).
pub type fmi2StatusKind = i32;
pub const fmi2DoStepStatus: fmi2StatusKind = 0;
pub const fmi2PendingStatus: fmi2StatusKind = 1;
pub const fmi2LastSuccessfulTime: fmi2StatusKind = 2;
pub const fmi2Terminated: fmi2StatusKind = 3;

/// `fmi2CallbackLogger`: a C variadic function
/// `void logger(env, instanceName, status, category, message, ...)`.
///
/// This layer always calls it with exactly one variadic argument, as
/// `logger(env, name, status, category, "%s", text)`, so the text is never read as a printf
/// format (checklist 26). A logger written in stable Rust cannot be variadic; a Rust test
/// logger may be a non-variadic `extern "C" fn(env, name, status, category, fmt, text)` cast
/// to this type: on x86_64 System V (and AArch64 Linux) a variadic call with this fixed
/// argument shape passes the same registers as the non-variadic one.
pub type fmi2CallbackLogger =
    unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...);
pub type fmi2CallbackAllocateMemory = unsafe extern "C" fn(usize, usize) -> *mut c_void;
pub type fmi2CallbackFreeMemory = unsafe extern "C" fn(*mut c_void);
pub type fmi2StepFinished = unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2Status);

/// `fmi2CallbackFunctions`. Function pointers are `Option` so that a NULL from C is
/// representable; this layer never allocates through the master
/// (`canNotUseMemoryManagementFunctions="true"`) and never calls `stepFinished`
/// (no asynchronous `fmi2DoStep`).
#[repr(C)]
#[derive(Clone, Copy)]
pub struct fmi2CallbackFunctions {
    pub logger: Option<fmi2CallbackLogger>,
    pub allocateMemory: Option<fmi2CallbackAllocateMemory>,
    pub freeMemory: Option<fmi2CallbackFreeMemory>,
    pub stepFinished: Option<fmi2StepFinished>,
    pub componentEnvironment: fmi2ComponentEnvironment,
}

/// `fmi2EventInfo` (Model Exchange), filled by `fmi2NewDiscreteStates`.
#[repr(C)]
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct fmi2EventInfo {
    pub newDiscreteStatesNeeded: fmi2Boolean,
    pub terminateSimulation: fmi2Boolean,
    pub nominalsOfContinuousStatesChanged: fmi2Boolean,
    pub valuesOfContinuousStatesChanged: fmi2Boolean,
    pub nextEventTimeDefined: fmi2Boolean,
    pub nextEventTime: fmi2Real,
}
