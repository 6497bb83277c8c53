//! The AttitudeController FMU's direct feedthrough (`models::attitude_controller`, module
//! doc): a getter after inputs were set in the step mode returns the sample of that point,
//! `fmi2DoStep` commits it, a sample whose inputs changed before the step is dropped, a
//! master that sets and steps without reading (Jacobi) gets the sample of t after the step,
//! and an FMU state taken between the getter and the step restores the same point.
//!
//! The FMU is driven through the layer's C-ABI entry points and compared with
//! [`Controller`] sampled in-process on the same inputs, bit for bit.
#![allow(unsafe_code)] // FMI C ABI: calls the layer's extern "C" entry points

use std::ffi::{c_char, c_void};

mod common;
use common::fmi::{callbacks, instantiate};
use fmi2_export::export as e;
use fmi2_export::types::fmi2Status::*;
use fmi2_export::types::*;
use launcher_models::attitude_controller::{vr, AttitudeControllerFmu as Ctrl};
use microlauncher::controller::{Controller, ControllerInputs, ControllerParams};
use microlauncher::frames::{GeographicAngles, StartAngles};

extern "C" fn quiet(
    _env: *mut c_void,
    _name: *const c_char,
    _status: i32,
    _cat: *const c_char,
    _fmt: *const c_char,
    _msg: *const c_char,
) {
}

const H: f64 = 0.02;

/// Inputs of a vehicle off its desired attitude, so that every command is non-zero;
/// `k` varies them.
fn inputs(k: f64, stage: i32) -> ControllerInputs {
    ControllerInputs {
        time_s: 0.0,
        start: StartAngles { roll_phi_rad: 0.01 * k, yaw_psi_rad: -0.02 + 0.001 * k, pitch_theta_rad: 1.45 - 0.01 * k },
        geographic: GeographicAngles { roll_phi_g_rad: 0.0, yaw_psi_g_rad: 0.1, pitch_theta_g_rad: 0.2 },
        p_rad_s: 0.003 * k,
        q_rad_s: -0.01,
        r_rad_s: 0.02 * k,
        alpha_rad: 0.004,
        beta_rad: -0.002 * k,
        eccentricity: 0.9,
        thrust_n: 2.0e5,
        stage,
        ..Default::default()
    }
}

/// The Real input values of `m` in value-reference order (100 ..= 118).
fn real_inputs(m: &ControllerInputs) -> [f64; 19] {
    [
        m.start.roll_phi_rad,
        m.start.yaw_psi_rad,
        m.start.pitch_theta_rad,
        m.geographic.roll_phi_g_rad,
        m.geographic.yaw_psi_g_rad,
        m.geographic.pitch_theta_g_rad,
        m.p_rad_s,
        m.q_rad_s,
        m.r_rad_s,
        m.alpha_rad,
        m.beta_rad,
        m.deflections.roll,
        m.deflections.yaw_m_rad,
        m.deflections.pitch_n_rad,
        m.eccentricity,
        m.inclination_rad,
        m.eccentric_anomaly_rad,
        m.track_chi_rad,
        m.thrust_n,
    ]
}

fn set_inputs(c: fmi2Component, m: &ControllerInputs) {
    let vals = real_inputs(m);
    let vrs: Vec<u32> = (0..vals.len() as u32).map(|i| vr::INPUT + i).collect();
    let stage = [m.stage];
    // SAFETY: arrays of the given lengths.
    unsafe {
        assert_eq!(e::fmi2_set_real::<Ctrl>(c, vrs.as_ptr(), vrs.len(), vals.as_ptr()), fmi2OK);
        assert_eq!(e::fmi2_set_integer::<Ctrl>(c, &vr::STAGE, 1, stage.as_ptr()), fmi2OK);
    }
}

/// The six Real outputs and the phase.
fn outputs(c: fmi2Component) -> ([f64; 6], i32) {
    let vrs: Vec<u32> = (0..6).map(|i| vr::OUTPUT + i).collect();
    let mut out = [f64::NAN; 6];
    let mut phase = -1;
    // SAFETY: arrays of the given lengths.
    unsafe {
        assert_eq!(e::fmi2_get_real::<Ctrl>(c, vrs.as_ptr(), 6, out.as_mut_ptr()), fmi2OK);
        assert_eq!(e::fmi2_get_integer::<Ctrl>(c, &vr::PHASE, 1, &mut phase), fmi2OK);
    }
    (out, phase)
}

fn step(c: fmi2Component, t: f64) {
    // SAFETY: a live instance.
    assert_eq!(unsafe { e::fmi2_do_step::<Ctrl>(c, t, H, 1) }, fmi2OK);
}

/// What the FMU's outputs must be after `reference` sampled `m` at `t`.
fn sampled(reference: &mut Controller, m: &ControllerInputs, t: f64) -> ([f64; 6], i32) {
    let o = reference.sample(&ControllerInputs { time_s: t, ..*m });
    let c = o.commands;
    let d = o.desired;
    ([c.u_l, c.u_m, c.u_n, d.roll_rad, d.yaw_rad, d.pitch_rad], o.phase.index())
}

fn bits(o: ([f64; 6], i32)) -> ([u64; 6], i32) {
    (o.0.map(f64::to_bits), o.1)
}

fn free(c: fmi2Component) {
    // SAFETY: a live instance, freed once.
    unsafe { e::fmi2_free_instance::<Ctrl>(c) }
}

#[test]
fn a_getter_after_the_inputs_gives_the_sample_of_the_same_point_and_the_step_commits_it() {
    let cb = callbacks(quiet);
    let c = instantiate::<Ctrl>(&cb);
    let mut reference = Controller::new(ControllerParams::default());
    let mut t = 0.0;
    for k in 0..150 {
        // Past 2 s the guidance is in the pitch-over: the phase machine advances too.
        let m = inputs(k as f64, 1);
        set_inputs(c, &m);
        let want = sampled(&mut reference, &m, t);
        assert_ne!(want.0[2], 0.0);
        assert_eq!(bits(outputs(c)), bits(want), "the getter at t = {t}");
        assert_eq!(bits(outputs(c)), bits(want), "a second getter at t = {t} takes no second sample");
        step(c, t);
        assert_eq!(bits(outputs(c)), bits(want), "after the step from t = {t}");
        t += H;
    }
    assert_eq!(outputs(c).1, 2, "the pitch-over was reached");
    free(c);
}

#[test]
fn a_sample_whose_inputs_change_before_the_step_is_dropped() {
    let cb = callbacks(quiet);
    let c = instantiate::<Ctrl>(&cb);
    let mut reference = Controller::new(ControllerParams::default());
    let mut t = 0.0;
    // The dropped samples see the stage 2 burning, the committed ones the stage 2 not
    // burning: had the guidance kept what the dropped ones saw, it would take the burnout
    // for seen and start the injection 91.7 s later (phase 6); it must stay in the coast.
    for k in 0..5000 {
        let first = inputs(k as f64 * 1e-2, 2);
        let second = ControllerInputs { thrust_n: 0.0, ..inputs(k as f64 * 1e-2 + 0.5, 2) };
        set_inputs(c, &first);
        let _ = outputs(c);
        // The master changes its mind (an iteration, a second try): the step commits the
        // sample of the last inputs, and the guidance state carries nothing of the first.
        set_inputs(c, &second);
        let want = sampled(&mut reference, &second, t);
        step(c, t);
        assert_eq!(bits(outputs(c)), bits(want), "t = {t}");
        t += H;
    }
    assert_eq!(outputs(c).1, 5, "still in the coast");
    free(c);
}

#[test]
fn a_master_that_sets_and_steps_without_reading_gets_the_sample_of_t_after_the_step() {
    let cb = callbacks(quiet);
    let c = instantiate::<Ctrl>(&cb);
    // After the initialisation (start values written by the layer, inputs set in the
    // Initialization mode by no one here): the lift-off outputs.
    let (out, phase) = outputs(c);
    assert_eq!((out, phase), ([0.0, 0.0, 0.0, 0.0, 0.0, 90f64.to_radians()], 1));
    let mut reference = Controller::new(ControllerParams::default());
    let mut t = 0.0;
    for k in 0..20 {
        let m = inputs(k as f64, 1);
        set_inputs(c, &m);
        step(c, t);
        let want = sampled(&mut reference, &m, t);
        // Read after the step, before the next inputs: the sample of t (Jacobi's one-step
        // delay), not a new sample at t + h.
        assert_eq!(bits(outputs(c)), bits(want), "t = {t}");
        t += H;
    }
    // An Integer input alone is an input too: the stage changes the gain scale.
    let before = outputs(c);
    let m = inputs(19.0, 2);
    // SAFETY: one value.
    assert_eq!(unsafe { e::fmi2_set_integer::<Ctrl>(c, &vr::STAGE, 1, &2) }, fmi2OK);
    let want = sampled(&mut reference, &m, t);
    let after = outputs(c);
    assert_eq!(bits(after), bits(want));
    assert_ne!(after.0[2], before.0[2]);
    free(c);
}

#[test]
fn an_fmu_state_taken_between_the_getter_and_the_step_restores_the_same_point() {
    let cb = callbacks(quiet);
    let c = instantiate::<Ctrl>(&cb);
    let mut reference = Controller::new(ControllerParams::default());
    let mut t = 0.0;
    for k in 0..100 {
        let m = inputs(k as f64, 1);
        set_inputs(c, &m);
        sampled(&mut reference, &m, t);
        let _ = outputs(c);
        step(c, t);
        t += H;
    }
    let m = inputs(100.0, 1);
    set_inputs(c, &m);
    let at_point = outputs(c);
    let mut state: fmi2FMUstate = std::ptr::null_mut();
    // SAFETY: a live instance and a slot for the state.
    assert_eq!(unsafe { e::fmi2_get_fmu_state::<Ctrl>(c, &mut state) }, fmi2OK);
    // Fly on with other inputs, then go back.
    step(c, t);
    set_inputs(c, &inputs(200.0, 2));
    let _ = outputs(c);
    step(c, t + H);
    // SAFETY: the state taken above.
    assert_eq!(unsafe { e::fmi2_set_fmu_state::<Ctrl>(c, state) }, fmi2OK);
    assert_eq!(bits(outputs(c)), bits(at_point), "the restored point's outputs");
    let want = sampled(&mut reference, &m, t);
    assert_eq!(bits(at_point), bits(want));
    step(c, t);
    let next = inputs(101.0, 1);
    set_inputs(c, &next);
    assert_eq!(bits(outputs(c)), bits(sampled(&mut reference, &next, t + H)), "the point after the restored one");
    // SAFETY: the state taken above, freed once.
    assert_eq!(unsafe { e::fmi2_free_fmu_state::<Ctrl>(c, &mut state) }, fmi2OK);
    free(c);
}
