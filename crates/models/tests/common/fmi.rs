//! Driving the two models through the layer's C-ABI entry points
//! (`fmi2_export::export::fmi2_*::<Model>`), as the cdylibs' exported symbols do.

use std::ffi::{c_char, c_void, CString};

use fmi2_export::export as e;
use fmi2_export::types::fmi2Status::*;
use fmi2_export::types::*;
use fmi2_export::FmiModel;

/// The logger's shape as the layer calls it: (env, name, status, category, "%s", msg).
pub type LogFn = extern "C" fn(*mut c_void, *const c_char, i32, *const c_char, *const c_char, *const c_char);

/// Callbacks with `logger` and no memory functions.
pub fn callbacks(logger: LogFn) -> fmi2CallbackFunctions {
    fmi2CallbackFunctions {
        // SAFETY: the layer always calls the logger as (env, name, status, category, "%s", msg);
        // on x86_64 System V and AArch64 Linux this fixed-shape variadic call puts the
        // arguments where a six-argument function reads them (as in the layer's own tests).
        logger: Some(unsafe { std::mem::transmute::<LogFn, fmi2CallbackLogger>(logger) }),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    }
}

/// An instance of `M` taken through initialisation (in Step Complete), logging off.
pub fn instantiate<M: FmiModel>(cb: &fmi2CallbackFunctions) -> fmi2Component {
    let name = CString::new(M::MODEL_IDENTIFIER).unwrap();
    let guid = CString::new(M::GUID).unwrap();
    let res = CString::new(format!("file://{}/../../resources", env!("CARGO_MANIFEST_DIR"))).unwrap();
    // SAFETY: valid strings and callbacks that outlive the instance.
    let c = unsafe { e::fmi2_instantiate::<M>(name.as_ptr(), fmi2CoSimulation, guid.as_ptr(), res.as_ptr(), cb, 0, 0) };
    assert!(!c.is_null());
    unsafe {
        assert_eq!(e::fmi2_setup_experiment::<M>(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(e::fmi2_enter_initialization_mode::<M>(c), fmi2OK);
        assert_eq!(e::fmi2_exit_initialization_mode::<M>(c), fmi2OK);
    }
    c
}
