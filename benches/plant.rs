//! `cargo bench --bench plant`: the cost of one right-hand-side evaluation of the paper's
//! 6DOF model, of one RK4 step, and of one simulated second of the reference mission
//! (plant and controller in-process, 10 ms communication step). Prints the figures; the
//! machines are shared, so each figure is the best of several repetitions.

use std::hint::black_box;
use std::time::Instant;

use microlauncher::controller::ControllerParams;
use microlauncher::dynamics::rhs::derivative;
use microlauncher::dynamics::RhsContext;
use microlauncher::integration::rk4_step;
use microlauncher::mission::fly;
use microlauncher::plant::{Plant, PlantConfig};

fn best_of<F: FnMut() -> f64>(reps: usize, mut f: F) -> f64 {
    (0..reps).map(|_| f()).fold(f64::INFINITY, f64::min)
}

fn main() {
    // A representative state: 40 s into the reference ascent (near maximum dynamic pressure).
    let flight = fly(PlantConfig::reference(), ControllerParams::default(), 0.01, 40.0, |_| {}).unwrap();
    let plant: Plant = flight.plant;
    let x = *plant.state_vector();
    let t = plant.time_s();
    let vehicle = plant.config().vehicle.clone();
    let segment = vehicle.segment(t);
    let ctx = RhsContext {
        vehicle: &vehicle,
        segment: &segment,
        frames: plant.frames(),
        settings: &plant.config().formulation,
        commands: plant.commands(),
    };
    let n = 200_000;
    let rhs_ns = best_of(5, || {
        let t0 = Instant::now();
        let mut acc = 0.0;
        for i in 0..n {
            let d = derivative(black_box(t + i as f64 * 1e-9), black_box(&x), &ctx);
            acc += d[0];
        }
        black_box(acc);
        t0.elapsed().as_secs_f64() * 1e9 / n as f64
    });
    let step_ns = best_of(5, || {
        let t0 = Instant::now();
        let mut y = x;
        let mut f = |tt: f64, s: &microlauncher::dynamics::StateVector| derivative(tt, s, &ctx);
        for _ in 0..n / 4 {
            y = rk4_step(&mut f, t, black_box(&y), 1e-6);
        }
        black_box(y);
        t0.elapsed().as_secs_f64() * 1e9 / (n / 4) as f64
    });
    // One simulated second of the whole reference mission to the cut-off (plant + controller).
    let mission_s = 680.0;
    let per_sim_s_us = best_of(3, || {
        let t0 = Instant::now();
        let f = fly(PlantConfig::reference(), ControllerParams::default(), 0.01, mission_s, |_| {}).unwrap();
        black_box(f.summary.samples);
        t0.elapsed().as_secs_f64() * 1e6 / mission_s
    });
    println!("plant right-hand side          {rhs_ns:10.1} ns per evaluation");
    println!("RK4 step (4 evaluations)       {step_ns:10.1} ns");
    println!("reference mission, in-process  {per_sim_s_us:10.1} us per simulated second (10 ms step, RK4 at 10 ms)");
    println!("                               {:10.0} x real time", 1e6 / per_sim_s_us);
}
