//! Instruction-count probe of single FMI calls through mission-runner's `Instance` (run
//! under callgrind): N fmi2SetBoolean with one value, N fmi2SetReal with 19 values,
//! N fmi2GetReal with 6 values, N fmi2GetInteger (the controller's 2 or the plant's 1), N
//! fmi2GetBoolean (the controller's cut-off), N fmi2GetInteger of no value (the fixed cost
//! of a call) or N fmi2DoStep of the controller (1 ms each) on the two FMUs of dist/
//! (`./build-fmu`): `cargo run --release -p mission-runner --example fmi_call_cost -- 100000 setreal`.
use mission_runner::fmu::Fmu;
use mission_runner::master::{Master, RunOptions};
use std::hint::black_box;

fn main() {
    let n: usize = std::env::args().nth(1).map_or(100_000, |a| a.parse().unwrap());
    let repo = std::path::Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."));
    let opts = RunOptions::default();
    let master = Master::new(
        vec![
            Fmu::open(&repo.join("dist/LauncherPlant.fmu")).unwrap(),
            Fmu::open(&repo.join("dist/AttitudeController.fmu")).unwrap(),
        ],
        &opts,
    )
    .unwrap();
    master.initialise(&opts).unwrap();
    let (plant, ctrl) = (&master.instances[0], &master.instances[1]);
    let what = std::env::args().nth(2).unwrap_or_default();
    let vr_in: Vec<u32> = (100..119).collect();
    let vals = vec![0.1; 19];
    let vr_out: Vec<u32> = (200..206).collect();
    let mut out = vec![0.0; 6];
    let mut ints = [0i32; 2];
    let mut bools = [0i32; 1];
    let mut t = 0.0;
    // The mode is chosen once: a `match` on the mode string inside the loop cost about 30
    // instructions per call, which the figures of this probe included before.
    let mut call: Box<dyn FnMut()> = match what.as_str() {
        "setbool" => Box::new(|| plant.set_boolean(black_box(&[203]), &[0]).unwrap()),
        "setreal" => Box::new(|| ctrl.set_real(black_box(&vr_in), &vals).unwrap()),
        "getreal" => Box::new(|| ctrl.get_real(black_box(&vr_out), &mut out).unwrap()),
        "getreal1" => Box::new(|| ctrl.get_real(black_box(&vr_out[..1]), &mut out[..1]).unwrap()),
        "getint" => Box::new(|| ctrl.get_integer(black_box(&[221, 222]), &mut ints).unwrap()),
        "getint1" => Box::new(|| plant.get_integer(black_box(&[190]), &mut ints[..1]).unwrap()),
        "getbool" => Box::new(|| ctrl.get_boolean(black_box(&[220]), &mut bools).unwrap()),
        "getint0" => Box::new(|| ctrl.get_integer(black_box(&[]), &mut ints[..0]).unwrap()),
        "dostep" => Box::new(|| {
            ctrl.do_step(t, 1e-3).unwrap();
            t += 1e-3;
        }),
        _ => Box::new(|| {}),
    };
    for _ in 0..n {
        call();
    }
    drop(call);
    black_box((out, ints, bools));
}
