//! After initialisation, `fmi2DoStep`, the getters and the setters of both FMUs allocate
//! nothing on the heap (issue 6): a counting global allocator counts every allocation made
//! on this test's thread while the reference mission is flown through the FMI functions.
//!
//! The two FMUs are driven through the layer's C-ABI entry points
//! (`fmi2_export::export::fmi2_*::<Model>`): the `#[no_mangle] extern "C"`
//! functions of the cdylibs (`export_fmi2!`) are one-line calls of exactly these, with the
//! model type filled in. (Linking both `launcher_plant` and `attitude_controller` rlibs into
//! one binary is not possible: both define the unmangled `fmi2DoStep` & co.; and a
//! `dlopen`ed cdylib has its own allocator, which a `#[global_allocator]` here would not see.)
//!
//! The coupling is the main job's: every controller input from the plant output of the same
//! name and the other way round (Jacobi, 10 ms), with the plant's and the controller's
//! values read and written by value reference in one call per type, as masters do. The
//! count runs from step 300 (3 s, after the warm-up) to the end of the mission (phase 8,
//! about 673 s) and 1 s after it: pitch-over, gravity turn, both stage events, the coasts, the injection
//! phases in geographic angles and the cut-off. Debug logging is on for the standard
//! categories only (the model's event categories off), with a logger installed: the
//! common case of a master that logs errors.
#![allow(unsafe_code)] // FMI C ABI: calls the layer's extern "C" entry points

use std::ffi::{c_char, c_void};

mod common;
#[path = "../../../tests/common/counting_alloc.rs"]
mod counting_alloc;
use common::fmi::{callbacks, instantiate};
use counting_alloc::allocations_in;
use fmi2_export::export as e;
use fmi2_export::types::fmi2Status::*;
use fmi2_export::types::*;
use fmi2_export::variables::{Causality, VarKind};
use fmi2_export::FmiModel;
use launcher_models::attitude_controller::AttitudeControllerFmu as Ctrl;
use launcher_models::launcher_plant::LauncherPlantFmu as Plant;

extern "C" fn logger(
    _env: *mut c_void,
    _name: *const c_char,
    status: i32,
    _cat: *const c_char,
    _fmt: *const c_char,
    msg: *const c_char,
) {
    // Only error/discard/warning messages get here (debug logging is off for OK messages);
    // none is expected.
    let text = unsafe { std::ffi::CStr::from_ptr(msg) }.to_string_lossy();
    panic!("unexpected log message (status {status}): {text}");
}

/// One direction of the coupling, per type: (output vrs of `from`, input vrs of `to`).
#[derive(Default)]
struct Links {
    real: (Vec<u32>, Vec<u32>),
    int: (Vec<u32>, Vec<u32>),
    boolean: (Vec<u32>, Vec<u32>),
}

fn links<From: FmiModel, To: FmiModel>() -> Links {
    let from = From::variables();
    let mut l = Links::default();
    for input in To::variables().into_iter().filter(|v| v.causality == Causality::Input) {
        let out = from
            .iter()
            .find(|v| v.name == input.name && v.causality == Causality::Output)
            .unwrap_or_else(|| panic!("no output for the input {}", input.name));
        assert_eq!(out.kind, input.kind);
        let pair = match input.kind {
            VarKind::Real => &mut l.real,
            VarKind::Integer => &mut l.int,
            VarKind::Boolean => &mut l.boolean,
            VarKind::String => panic!("no String coupling expected"),
        };
        pair.0.push(out.value_reference);
        pair.1.push(input.value_reference);
    }
    l
}

fn outputs<M: FmiModel>(kind: VarKind) -> Vec<u32> {
    M::variables()
        .into_iter()
        .filter(|v| v.causality == Causality::Output && v.kind == kind)
        .map(|v| v.value_reference)
        .collect()
}

/// Buffers sized once; the transfer itself only reads and writes them.
struct Transfer {
    real: Vec<f64>,
    int: Vec<i32>,
    boolean: Vec<fmi2Boolean>,
}

impl Transfer {
    fn new(l: &Links) -> Transfer {
        Transfer { real: vec![0.0; l.real.0.len()], int: vec![0; l.int.0.len()], boolean: vec![0; l.boolean.0.len()] }
    }

    /// Reads the outputs of `a` and sets them as the inputs of `b`.
    unsafe fn run<A: FmiModel, B: FmiModel>(&mut self, l: &Links, a: fmi2Component, b: fmi2Component) {
        unsafe {
            if !l.real.0.is_empty() {
                assert_eq!(e::fmi2_get_real::<A>(a, l.real.0.as_ptr(), l.real.0.len(), self.real.as_mut_ptr()), fmi2OK);
                assert_eq!(e::fmi2_set_real::<B>(b, l.real.1.as_ptr(), l.real.1.len(), self.real.as_ptr()), fmi2OK);
            }
            if !l.int.0.is_empty() {
                assert_eq!(e::fmi2_get_integer::<A>(a, l.int.0.as_ptr(), l.int.0.len(), self.int.as_mut_ptr()), fmi2OK);
                assert_eq!(e::fmi2_set_integer::<B>(b, l.int.1.as_ptr(), l.int.1.len(), self.int.as_ptr()), fmi2OK);
            }
            if !l.boolean.0.is_empty() {
                assert_eq!(
                    e::fmi2_get_boolean::<A>(a, l.boolean.0.as_ptr(), l.boolean.0.len(), self.boolean.as_mut_ptr()),
                    fmi2OK
                );
                assert_eq!(
                    e::fmi2_set_boolean::<B>(b, l.boolean.1.as_ptr(), l.boolean.1.len(), self.boolean.as_ptr()),
                    fmi2OK
                );
            }
        }
    }
}

#[test]
fn stepping_getting_and_setting_allocate_nothing_after_initialisation() {
    let cb = callbacks(logger);
    let plant = instantiate::<Plant>(&cb);
    let ctrl = instantiate::<Ctrl>(&cb);
    let to_ctrl = links::<Plant, Ctrl>();
    let to_plant = links::<Ctrl, Plant>();
    assert!(!to_ctrl.real.0.is_empty() && !to_ctrl.int.0.is_empty(), "plant -> controller carries Reals and the stage");
    assert!(
        !to_plant.real.0.is_empty() && !to_plant.boolean.0.is_empty(),
        "controller -> plant carries the commands and the cut-off"
    );
    let (mut a, mut b) = (Transfer::new(&to_ctrl), Transfer::new(&to_plant));
    // Every output of both FMUs, read each step as a recording master does.
    let plant_real = outputs::<Plant>(VarKind::Real);
    let plant_int = outputs::<Plant>(VarKind::Integer);
    let plant_bool = outputs::<Plant>(VarKind::Boolean);
    let ctrl_real = outputs::<Ctrl>(VarKind::Real);
    let ctrl_int = outputs::<Ctrl>(VarKind::Integer);
    let (mut pr, mut pi, mut pb) = (vec![0.0; plant_real.len()], vec![0; plant_int.len()], vec![0; plant_bool.len()]);
    let (mut cr, mut ci) = (vec![0.0; ctrl_real.len()], vec![0; ctrl_int.len()]);
    let phase_index = ctrl_int
        .iter()
        .position(|&r| Ctrl::variables().iter().any(|v| v.value_reference == r && v.name == "guidance.phase"))
        .unwrap();
    let stage_index = plant_int
        .iter()
        .position(|&r| Plant::variables().iter().any(|v| v.value_reference == r && v.name == "stage"))
        .unwrap();

    let h = 0.01;
    let mut t = 0.0;
    // One coupled step: (allocations, phase, stage after it).
    let mut step = || -> (usize, i32, i32) {
        let (n, ()) = allocations_in(|| unsafe {
            a.run::<Plant, Ctrl>(&to_ctrl, plant, ctrl);
            b.run::<Ctrl, Plant>(&to_plant, ctrl, plant);
            assert_eq!(e::fmi2_do_step::<Plant>(plant, t, h, 1), fmi2OK);
            assert_eq!(e::fmi2_do_step::<Ctrl>(ctrl, t, h, 1), fmi2OK);
            assert_eq!(
                e::fmi2_get_real::<Plant>(plant, plant_real.as_ptr(), plant_real.len(), pr.as_mut_ptr()),
                fmi2OK
            );
            assert_eq!(
                e::fmi2_get_integer::<Plant>(plant, plant_int.as_ptr(), plant_int.len(), pi.as_mut_ptr()),
                fmi2OK
            );
            assert_eq!(
                e::fmi2_get_boolean::<Plant>(plant, plant_bool.as_ptr(), plant_bool.len(), pb.as_mut_ptr()),
                fmi2OK
            );
            assert_eq!(e::fmi2_get_real::<Ctrl>(ctrl, ctrl_real.as_ptr(), ctrl_real.len(), cr.as_mut_ptr()), fmi2OK);
            assert_eq!(e::fmi2_get_integer::<Ctrl>(ctrl, ctrl_int.as_ptr(), ctrl_int.len(), ci.as_mut_ptr()), fmi2OK);
        });
        t += h;
        (n, ci[phase_index], pi[stage_index])
    };
    let mut phases = vec![1];
    let mut stages = vec![1];
    let mut note_change = |phase: i32, stage: i32| {
        if phases.last() != Some(&phase) {
            phases.push(phase);
        }
        if stages.last() != Some(&stage) {
            stages.push(stage);
        }
        phase
    };
    // Warm-up: 3 s.
    for _ in 0..300 {
        let (_, p, s) = step();
        note_change(p, s);
    }
    let (mut total, mut counted, mut first_at) = (0usize, 0usize, None);
    let mut last_phase = 0;
    // To the end of mission and 1 s beyond it (the plant applies the cut-off there).
    let mut after_end = 0;
    while counted < 80_000 && after_end < 100 {
        if last_phase == 8 {
            after_end += 1;
        }
        let (n, p, s) = step();
        counted += 1;
        if n > 0 && first_at.is_none() {
            first_at = Some(300 + counted);
        }
        total += n;
        last_phase = note_change(p, s);
    }
    let t_end = 0.01 * (300 + counted) as f64;
    println!("{counted} coupled steps counted (t = 3 .. {t_end:.2} s), phases {phases:?}, stages {stages:?}: {total} allocations");
    assert_eq!(last_phase, 8, "the mission reaches the end of mission");
    assert_eq!(phases, vec![1, 2, 3, 4, 5, 4, 5, 6, 7, 8], "every guidance phase was flown");
    assert_eq!(stages, vec![1, 2, 3]);
    assert_eq!(pb, vec![fmi2True], "engine.is_cut_off: the plant applied the cut-off");
    assert_eq!(total, 0, "allocations after initialisation (the first in coupled step {first_at:?})");
    unsafe {
        e::fmi2_terminate::<Plant>(plant);
        e::fmi2_terminate::<Ctrl>(ctrl);
        e::fmi2_free_instance::<Plant>(plant);
        e::fmi2_free_instance::<Ctrl>(ctrl);
    }
}
