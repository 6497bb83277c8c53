//! The C types of `fmi3PlatformTypes.h` and `fmi3FunctionTypes.h` (FMI 3.0), spelled as in
//! the standard so the signatures read like the header.
//!
//! As in `fmi2_export::types`: values that arrive from the master are plain integer aliases
//! (an out-of-range value in a Rust enum would be undefined behaviour); `fmi3Boolean` is C's
//! `bool` (one byte), read as `u8` so that any byte a master passes is defined (non-zero is
//! true). `fmi3Status` is produced by this layer only (returns, the logger's argument).
#![allow(non_camel_case_types, non_upper_case_globals, non_snake_case)]

use std::ffi::{c_char, c_void};

/// `fmi3Instance`: the opaque instance handle (a `Box<Instance3<M>>` turned raw).
pub type fmi3Instance = *mut c_void;
/// `fmi3InstanceEnvironment`: the master's pointer, handed back to its logger unchanged.
pub type fmi3InstanceEnvironment = *mut c_void;
/// `fmi3FMUState`: the opaque FMU-state handle.
pub type fmi3FMUState = *mut c_void;
pub type fmi3ValueReference = u32;
pub type fmi3Float32 = f32;
pub type fmi3Float64 = f64;
pub type fmi3Int8 = i8;
pub type fmi3UInt8 = u8;
pub type fmi3Int16 = i16;
pub type fmi3UInt16 = u16;
pub type fmi3Int32 = i32;
pub type fmi3UInt32 = u32;
pub type fmi3Int64 = i64;
pub type fmi3UInt64 = u64;
/// C99 `bool`: read as a byte (0 false, anything else true), written as 0 or 1.
pub type fmi3Boolean = u8;
pub type fmi3Char = c_char;
pub type fmi3String = *const c_char;
pub type fmi3Byte = u8;
pub type fmi3Binary = *const fmi3Byte;
pub type fmi3Clock = u8;

pub const fmi3True: fmi3Boolean = 1;
pub const fmi3False: fmi3Boolean = 0;

/// `fmi3Status`, in the standard's order; the numeric values are part of the ABI.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum fmi3Status {
    fmi3OK = 0,
    fmi3Warning = 1,
    fmi3Discard = 2,
    fmi3Error = 3,
    fmi3Fatal = 4,
}

/// `fmi3DependencyKind` (written by `fmi3GetVariableDependencies`, which this layer does not
/// serve).
pub type fmi3DependencyKind = i32;
/// `fmi3IntervalQualifier`.
pub type fmi3IntervalQualifier = i32;

/// `fmi3LogMessageCallback`: `void logMessage(env, status, category, message)` (not
/// variadic: the message is text, never a format).
pub type fmi3LogMessageCallback = unsafe extern "C" fn(fmi3InstanceEnvironment, fmi3Status, fmi3String, fmi3String);
/// `fmi3IntermediateUpdateCallback` (accepted and never called: no intermediate updates).
pub type fmi3IntermediateUpdateCallback = unsafe extern "C" fn(
    fmi3InstanceEnvironment,
    fmi3Float64,
    fmi3Boolean,
    fmi3Boolean,
    fmi3Boolean,
    fmi3Boolean,
    *mut fmi3Boolean,
    *mut fmi3Float64,
);
/// `fmi3ClockUpdateCallback` (Scheduled Execution, not supported).
pub type fmi3ClockUpdateCallback = unsafe extern "C" fn(fmi3InstanceEnvironment);
/// `fmi3LockPreemptionCallback` / `fmi3UnlockPreemptionCallback` (Scheduled Execution).
pub type fmi3PreemptionCallback = unsafe extern "C" fn();

/// The status the FMI 2.0 layer returned, as FMI 3.0's (`fmi2Pending` never occurs: no
/// asynchronous step; it would be an error).
pub fn status_of_fmi2(s: fmi2_export::types::fmi2Status) -> fmi3Status {
    use fmi2_export::types::fmi2Status as S;
    match s {
        S::fmi2OK => fmi3Status::fmi3OK,
        S::fmi2Warning => fmi3Status::fmi3Warning,
        S::fmi2Discard => fmi3Status::fmi3Discard,
        S::fmi2Error | S::fmi2Pending => fmi3Status::fmi3Error,
        S::fmi2Fatal => fmi3Status::fmi3Fatal,
    }
}
