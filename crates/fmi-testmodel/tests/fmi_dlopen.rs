//! The cdylib as a master sees it: dlopen, dlsym, instantiate, step, free, dlclose, a
//! thousand times, with the resident set checked for growth (checklist 29).
#![allow(unsafe_code)] // FMI C ABI: calls the layer's extern "C" entry points

mod common;
use common::{callbacks, cs, Recorder, GUID};
use fmi2_export::types::*;
use std::ffi::{c_void, CString};

type Instantiate = unsafe extern "C" fn(
    fmi2String,
    fmi2Type,
    fmi2String,
    fmi2String,
    *const fmi2CallbackFunctions,
    fmi2Boolean,
    fmi2Boolean,
) -> fmi2Component;
type Setup = unsafe extern "C" fn(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real) -> fmi2Status;
type NoArg = unsafe extern "C" fn(fmi2Component) -> fmi2Status;
type DoStep = unsafe extern "C" fn(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean) -> fmi2Status;
type Free = unsafe extern "C" fn(fmi2Component);

fn rss_pages() -> usize {
    let s = std::fs::read_to_string("/proc/self/statm").unwrap_or_default();
    s.split_whitespace().nth(1).and_then(|x| x.parse().ok()).unwrap_or(0)
}

unsafe fn sym<T: Copy>(h: *mut c_void, name: &str) -> T {
    let n = CString::new(name).unwrap();
    let p = unsafe { libc::dlsym(h, n.as_ptr()) };
    assert!(!p.is_null(), "{name} not found");
    unsafe { std::mem::transmute_copy(&p) }
}

fn cycle(lib: &CString, rec: &Recorder) {
    unsafe {
        let h = libc::dlopen(lib.as_ptr(), libc::RTLD_NOW | libc::RTLD_LOCAL);
        assert!(!h.is_null());
        let inst: Instantiate = sym(h, "fmi2Instantiate");
        let setup: Setup = sym(h, "fmi2SetupExperiment");
        let enter: NoArg = sym(h, "fmi2EnterInitializationMode");
        let exit: NoArg = sym(h, "fmi2ExitInitializationMode");
        let step: DoStep = sym(h, "fmi2DoStep");
        let terminate: NoArg = sym(h, "fmi2Terminate");
        let free: Free = sym(h, "fmi2FreeInstance");
        let cb = callbacks(rec);
        let (n, g) = (cs("dl"), cs(GUID));
        let c = inst(n.as_ptr(), fmi2CoSimulation, g.as_ptr(), std::ptr::null(), &cb, 0, 0);
        assert!(!c.is_null());
        assert_eq!(setup(c, 0, 0.0, 0.0, 1, 1.0), fmi2Status::fmi2OK);
        assert_eq!(enter(c), fmi2Status::fmi2OK);
        assert_eq!(exit(c), fmi2Status::fmi2OK);
        for i in 0..10 {
            assert_eq!(step(c, i as f64 * 0.1, 0.1, 0), fmi2Status::fmi2OK);
        }
        // One logged error per cycle exercises the variadic logger across the C ABI.
        assert_eq!(step(c, 0.0, 0.1, 0), fmi2Status::fmi2Error);
        // And fmi2Terminate is now illegal (state Error): a second line.
        assert_eq!(terminate(c), fmi2Status::fmi2Error);
        free(c);
        assert_eq!(libc::dlclose(h), 0);
    }
}

#[test]
fn thousand_load_step_free_unload_cycles_do_not_grow() {
    let exe = std::env::current_exe().unwrap();
    let so = exe.parent().unwrap().parent().unwrap().join("libfmi_testmodel.so");
    if !so.exists() {
        eprintln!("skipped: {} not found", so.display());
        return;
    }
    let lib = CString::new(so.to_str().unwrap()).unwrap();
    let rec = Recorder::default();
    for _ in 0..50 {
        cycle(&lib, &rec);
    }
    let before = rss_pages();
    for _ in 0..1000 {
        cycle(&lib, &rec);
    }
    let after = rss_pages();
    let lines = rec.lines.lock().unwrap();
    assert_eq!(lines.len(), 2 * 1050);
    assert!(lines
        .iter()
        .all(|l| l.fmt == "%s" && l.name == "dl" && (l.msg.contains("fmi2DoStep") || l.msg.contains("fmi2Terminate"))));
    // 1000 leaked instances would be far above this (several hundred kB at least).
    assert!(after.saturating_sub(before) < 256, "RSS grew by {} pages", after - before);
}
