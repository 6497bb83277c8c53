//! What one Model Exchange evaluation of the LauncherPlant costs against one right-hand-side
//! evaluation inside the Co-Simulation plant (issue 21: within 2x).
//!
//! - `me`: N times `fmi2SetTime` + `fmi2SetContinuousStates` + `fmi2GetDerivatives` through
//!   the layer's C-ABI entry points (`fmi2_export::export_me::fmi2_*::<LauncherPlantFmu>`,
//!   which the cdylib's exported symbols are one-line calls of), on an instance made with
//!   fmuType `fmi2ModelExchange`;
//! - `rhs`: N times `dynamics::rhs::derivative`, what each of the CS plant's RK4 stages calls
//!   (`Plant::step`), with the context the plant builds for a sub-step.
//!
//! Both at the state of the reference mission at 40 s (max q: the geographic angles
//! integrated, the full right-hand side), the time moved by 1e-9 s per call and the state
//! varied by rounding so that nothing is hoisted. Instruction counts (repeatable) from
//! callgrind, as the difference of N = 20 000 and N = 10 000 per call:
//!
//! ```sh
//! cargo bench -p launcher-models --bench me_evaluation --no-run
//! for m in me rhs; do for n in 10000 20000; do
//!   ME_BENCH_MODE=$m ME_BENCH_N=$n valgrind --tool=callgrind --callgrind-out-file=/tmp/cg.$m.$n target/release/deps/me_evaluation-*[!.d]
//! done; done   # the "Collected" totals; (total(20000) - total(10000)) / 10000 per call
//! ```
//!
//! Without valgrind it prints the wall time per call (best of 5 runs of N).
#![allow(unsafe_code)] // FMI C ABI: calls the layer's extern "C" entry points

use std::ffi::{c_char, c_void, CString};
use std::hint::black_box;

use fmi2_export::export as e;
use fmi2_export::export_me as me;
use fmi2_export::types::fmi2Status::*;
use fmi2_export::types::*;
use fmi2_export::{FmiModel, ModelExchange};
use launcher_models::launcher_plant::LauncherPlantFmu as Fmu;
use microlauncher::controller::ControllerParams;
use microlauncher::dynamics::rhs::derivative;
use microlauncher::mission::{fly, REFERENCE_STEP_S};
use microlauncher::plant::PlantConfig;

const NX: usize = <Fmu as ModelExchange>::CONTINUOUS_STATES;

type LogFn = extern "C" fn(*mut c_void, *const c_char, i32, *const c_char, *const c_char, *const c_char);

extern "C" fn logger(
    _: *mut c_void,
    _: *const c_char,
    status: i32,
    _: *const c_char,
    _: *const c_char,
    msg: *const c_char,
) {
    // SAFETY: the layer passes a NUL-terminated message.
    let text = unsafe { std::ffi::CStr::from_ptr(msg) }.to_string_lossy();
    eprintln!("LauncherPlant (status {status}): {text}");
}

fn main() {
    let n: usize = std::env::var("ME_BENCH_N").ok().map_or(100_000, |v| v.parse().expect("ME_BENCH_N"));
    let mode = std::env::var("ME_BENCH_MODE").unwrap_or_default();
    let plant =
        fly(PlantConfig::reference(), ControllerParams::default(), REFERENCE_STEP_S, 40.0, |_| {}).unwrap().plant;
    let t0 = plant.time_s();
    let mut paper = *plant.state_vector();
    let commands = microlauncher::vehicle::actuators::Commands { u_l: 1e-3, u_m: -2e-4, u_n: 3e-4 };

    // The ME instance at that state, its modes updated by an event there.
    let cb = fmi2CallbackFunctions {
        // SAFETY: the layer calls the logger as (env, name, status, category, "%s", msg); on
        // x86_64 System V and AArch64 Linux a fixed six-argument function reads them there.
        logger: Some(unsafe { std::mem::transmute::<LogFn, fmi2CallbackLogger>(logger) }),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    };
    let name = CString::new(Fmu::MODEL_IDENTIFIER).unwrap();
    let guid = CString::new(Fmu::GUID).unwrap();
    // SAFETY: valid strings and callbacks that outlive the instance; arrays of NX values.
    let c = unsafe {
        e::fmi2_instantiate_me::<Fmu>(name.as_ptr(), fmi2ModelExchange, guid.as_ptr(), std::ptr::null(), &cb, 0, 0)
    };
    assert!(!c.is_null());
    let mut x = [0.0; NX];
    unsafe {
        assert_eq!(e::fmi2_setup_experiment::<Fmu>(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(e::fmi2_enter_initialization_mode::<Fmu>(c), fmi2OK);
        let vr = [200u32, 201, 202];
        let u = [commands.u_l, commands.u_m, commands.u_n];
        assert_eq!(e::fmi2_set_real::<Fmu>(c, vr.as_ptr(), 3, u.as_ptr()), fmi2OK);
        assert_eq!(e::fmi2_exit_initialization_mode::<Fmu>(c), fmi2OK);
        let mut info = fmi2EventInfo::default();
        assert_eq!(me::fmi2_new_discrete_states::<Fmu>(c, &mut info), fmi2OK);
        assert_eq!(me::fmi2_enter_continuous_time_mode::<Fmu>(c), fmi2OK);
        assert_eq!(me::fmi2_get_continuous_states::<Fmu>(c, x.as_mut_ptr(), NX), fmi2OK);
        x[..21].copy_from_slice(paper.as_slice());
        x[5] -= plant.config().earth.equatorial_radius_m; // ME state 5 is R - a
        assert_eq!(me::fmi2_set_time::<Fmu>(c, t0), fmi2OK);
        assert_eq!(me::fmi2_set_continuous_states::<Fmu>(c, x.as_ptr(), NX), fmi2OK);
        assert_eq!(me::fmi2_enter_event_mode::<Fmu>(c), fmi2OK);
        assert_eq!(me::fmi2_new_discrete_states::<Fmu>(c, &mut info), fmi2OK);
        assert_eq!(me::fmi2_enter_continuous_time_mode::<Fmu>(c), fmi2OK);
        assert_eq!(me::fmi2_get_continuous_states::<Fmu>(c, x.as_mut_ptr(), NX), fmi2OK);
    }
    // The event re-set the geographic angles from the attitude (their mode ended): the
    // right-hand side is evaluated at the ME instance's states.
    paper.copy_from_slice(&x[..21]);
    paper[5] += plant.config().earth.equatorial_radius_m;
    let paper = paper;

    let segment = plant.segment_at(t0);
    let mut ctx = microlauncher::dynamics::RhsContext {
        vehicle: &plant.config().vehicle,
        aero: plant.aero_tables(),
        segment: &segment,
        frames: plant.frames(),
        earth: &plant.config().earth,
        settings: &plant.config().formulation,
        commands,
    };
    ctx.commands = commands;

    // The two evaluate the same derivative (the paper part; ME state 5 is R - a, whose
    // derivative is dR/dt).
    let mut dx = [0.0; NX];
    unsafe {
        assert_eq!(me::fmi2_get_derivatives::<Fmu>(c, dx.as_mut_ptr(), NX), fmi2OK);
    }
    let d = derivative(t0, &paper, &ctx);
    assert_eq!(
        dx[..21].iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
        d.iter().map(|v| v.to_bits()).collect::<Vec<_>>()
    );

    let mut run_me = |n: usize, x: &mut [f64; NX]| {
        let mut acc = 0.0;
        for k in 0..n {
            let t = t0 + 1e-9 * k as f64;
            x[0] += 1e-12; // a change by rounding, so that every call sees new states
            unsafe {
                me::fmi2_set_time::<Fmu>(c, t);
                me::fmi2_set_continuous_states::<Fmu>(c, x.as_ptr(), NX);
                me::fmi2_get_derivatives::<Fmu>(c, dx.as_mut_ptr(), NX);
            }
            acc += black_box(dx[0]);
        }
        acc
    };
    let run_rhs = |n: usize| {
        let mut acc = 0.0;
        let mut state = paper;
        for k in 0..n {
            let t = t0 + 1e-9 * k as f64;
            state[0] += 1e-12;
            acc += black_box(derivative(t, black_box(&state), &ctx))[0];
        }
        acc
    };
    match mode.as_str() {
        "me" => println!("{}", run_me(n, &mut x)),
        "rhs" => println!("{}", run_rhs(n)),
        _ => {
            let best = |f: &mut dyn FnMut() -> f64| {
                (0..5)
                    .map(|_| {
                        let start = std::time::Instant::now();
                        black_box(f());
                        start.elapsed().as_secs_f64() / n as f64
                    })
                    .fold(f64::INFINITY, f64::min)
            };
            let mut xm = x;
            let t_me = best(&mut || run_me(n, &mut xm));
            let t_rhs = best(&mut || run_rhs(n));
            println!(
                "ME evaluation (SetTime + SetContinuousStates + GetDerivatives): {:.0} ns; CS right-hand side: {:.0} ns; ratio {:.2}",
                t_me * 1e9,
                t_rhs * 1e9,
                t_me / t_rhs
            );
        }
    }
    unsafe { e::fmi2_free_instance::<Fmu>(c) };
}
