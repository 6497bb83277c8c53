//! `cargo bench -p mission-runner --bench plant` (run `./build-fmu` first for item 2): the cost figures of
//! issue 6, each measured side by side with its reference in the same run. The machines
//! are shared and noisy: every figure is the best of several repetitions, the two sides of
//! a ratio are measured alternately, and nothing here asserts a time.
//!
//! 1. one right-hand-side evaluation of the plant and one RK4 step, next to the arithmetic
//!    floor: the same number of libm calls (sincos, pow, sqrt) and of floating-point
//!    operations, timed in a loop of their own;
//! 2. the reference mission to the cut-off through the two FMUs' C API (the main job's
//!    master, `mission_runner::master::Master`, on `dist/*.fmu`) against the same mission
//!    with the library called in-process (`microlauncher::mission::fly`): the FMI
//!    boundary's overhead, and the real-time factor of both.

use std::hint::black_box;
use std::path::Path;
use std::time::Instant;

use microlauncher::controller::ControllerParams;
use microlauncher::dynamics::rhs::{derivative, SIN_COS_PER_EVALUATION};
use microlauncher::dynamics::RhsContext;
use microlauncher::integration::rk4_step;
use microlauncher::mission::fly;
use microlauncher::plant::{Plant, PlantConfig};
use mission_runner::fmu::Fmu;
use mission_runner::master::{Master, RunOptions};

fn best_of<F: FnMut() -> f64>(reps: usize, mut f: F) -> f64 {
    (0..reps).map(|_| f()).fold(f64::INFINITY, f64::min)
}

/// Floating-point operations of one right-hand-side evaluation besides the libm calls,
/// counted in the source (loads: mass properties 8, atmosphere 20, Mach/q/rates 11,
/// 17 Mach interpolations 51, polynomial (10) 53, loads about the centre of mass 15,
/// thrust 17; translational equations 115, relation (9) 10, the three angle sets' rates
/// 75, the five rotation matrices built as products of elementary rotations and their
/// products with vectors 115, actuators 9), of which about 25 are divisions.
const FLOPS_PER_EVALUATION: usize = 500;
const DIVISIONS_PER_EVALUATION: usize = 25;
/// libm calls besides the sin_cos: the atmosphere's pow (or exp) and its sqrt.
const POW_PER_EVALUATION: usize = 1;
const SQRT_PER_EVALUATION: usize = 1;

/// The arithmetic floor of one evaluation: `SIN_COS_PER_EVALUATION` sincos, one powf, one
/// sqrt, the divisions and the other flops, on values the compiler cannot precompute.
/// The flops run as 8 independent dependency chains (the right-hand side has at least that
/// much instruction-level parallelism), so this is a floor, not a model of the RHS.
#[inline(never)]
fn arithmetic_floor(x: f64) -> f64 {
    let mut acc = 0.0;
    for k in 0..SIN_COS_PER_EVALUATION {
        let (s, c) = (x + k as f64 * 0.1).sin_cos();
        acc += s * c;
    }
    for _ in 0..POW_PER_EVALUATION {
        acc += (1.0 + x * 1e-3).powf(5.2559);
    }
    for _ in 0..SQRT_PER_EVALUATION {
        acc += (401.874 * (288.0 + x)).sqrt();
    }
    let mut d = [0.0; 8];
    for (j, v) in d.iter_mut().enumerate() {
        *v = x + j as f64;
    }
    for i in 0..DIVISIONS_PER_EVALUATION {
        d[i % 8] = 1.0 / (d[i % 8] + 1.5);
    }
    let mut a = [0.0; 8];
    for (j, v) in a.iter_mut().enumerate() {
        *v = x + 0.125 * j as f64;
    }
    let flops = FLOPS_PER_EVALUATION - DIVISIONS_PER_EVALUATION;
    for i in 0..flops / 2 {
        // One multiply and one add per iteration.
        a[i % 8] = a[i % 8] * 0.999 + d[i % 8];
    }
    acc + a.iter().sum::<f64>()
}

fn main() {
    // PLANT_BENCH_REPS=1 for a single pass (e.g. under callgrind, whose instruction counts
    // give the ratios without the noise: valgrind --tool=callgrind target/release/deps/plant-*,
    // the binary `cargo bench -p mission-runner --bench plant --no-run` names).
    let reps: usize = std::env::var("PLANT_BENCH_REPS").ok().and_then(|v| v.parse().ok()).unwrap_or(7);
    // PLANT_BENCH_PART=1 or 2 runs only that part (callgrind: PLANT_BENCH_PART=2 and
    // --toggle-collect='*Master*run*' or '*mission*fly*' gives each side's instructions).
    let part = std::env::var("PLANT_BENCH_PART").unwrap_or_default();
    if part != "2" {
        part_one(reps);
    }
    if part != "1" {
        part_two(reps);
    }
}

fn part_one(reps: usize) {
    // ---- 1. right-hand side, RK4 step, arithmetic floor --------------------------------
    // A representative state: 40 s into the reference ascent (near maximum dynamic pressure).
    let flight = fly(
        PlantConfig::reference(),
        ControllerParams::default(),
        microlauncher::mission::REFERENCE_STEP_S,
        40.0,
        |_| {},
    )
    .unwrap();
    let plant: Plant = flight.plant;
    let x = *plant.state_vector();
    let t = plant.time_s();
    let vehicle = plant.config().vehicle.clone();
    let segment = vehicle.segment(t);
    let ctx = RhsContext {
        vehicle: &vehicle,
        aero: plant.aero_tables(),
        segment: &segment,
        frames: plant.frames(),
        earth: &plant.config().earth,
        settings: &plant.config().formulation,
        commands: plant.commands(),
    };
    let n = 200_000;
    let (mut rhs_ns, mut floor_ns) = (f64::INFINITY, f64::INFINITY);
    for _ in 0..reps {
        let t0 = Instant::now();
        let mut acc = 0.0;
        for i in 0..n {
            let d = derivative(black_box(t + i as f64 * 1e-9), black_box(&x), &ctx);
            acc += d[0];
        }
        black_box(acc);
        rhs_ns = rhs_ns.min(t0.elapsed().as_secs_f64() * 1e9 / n as f64);
        let t0 = Instant::now();
        let mut acc = 0.0;
        for i in 0..n {
            acc += arithmetic_floor(black_box(0.3 + i as f64 * 1e-9));
        }
        black_box(acc);
        floor_ns = floor_ns.min(t0.elapsed().as_secs_f64() * 1e9 / n as f64);
    }
    let step_ns = best_of(reps.min(5), || {
        let t0 = Instant::now();
        let mut y = x;
        let mut f = |tt: f64, s: &microlauncher::dynamics::StateVector| derivative(tt, s, &ctx);
        for _ in 0..n / 4 {
            y = rk4_step(&mut f, t, black_box(&y), 1e-6);
        }
        black_box(y);
        t0.elapsed().as_secs_f64() * 1e9 / (n / 4) as f64
    });
    let sincos_ns = best_of(reps.min(5), || {
        let t0 = Instant::now();
        let mut acc = 0.0;
        for i in 0..n {
            let (s, c) = black_box(0.3 + i as f64 * 1e-9).sin_cos();
            acc += s + c;
        }
        black_box(acc);
        t0.elapsed().as_secs_f64() * 1e9 / n as f64
    });
    println!("1. Right-hand side (state 40 s into the ascent)");
    println!("   libm calls per evaluation      {SIN_COS_PER_EVALUATION} sin_cos, {POW_PER_EVALUATION} powf, {SQRT_PER_EVALUATION} sqrt; about {FLOPS_PER_EVALUATION} other flops ({DIVISIONS_PER_EVALUATION} divisions)");
    println!("   one sin_cos                    {sincos_ns:10.1} ns");
    println!("   arithmetic floor               {floor_ns:10.1} ns (those calls and flops alone)");
    println!("   one right-hand-side evaluation {rhs_ns:10.1} ns   = {:.2} x the floor (goal <= 3)", rhs_ns / floor_ns);
    println!("   one RK4 step (4 evaluations)   {step_ns:10.1} ns   = {:.2} x one evaluation", step_ns / rhs_ns);
}

fn part_two(reps: usize) {
    // ---- 2. the mission through the FMUs' C API vs in-process ---------------------------
    // The FMUs ./build-fmu packs into the repository's dist/.
    let repo = Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."));
    let (plant_fmu, ctrl_fmu) = (repo.join("dist/LauncherPlant.fmu"), repo.join("dist/AttitudeController.fmu"));
    if !plant_fmu.exists() || !ctrl_fmu.exists() {
        println!("2. skipped: dist/*.fmu not found (run ./build-fmu first)");
        return;
    }
    let opts = RunOptions { coast: 0.0, ..RunOptions::default() };
    let run_fmus = || -> (f64, f64, usize) {
        // Extraction, dlopen, instantiation and initialisation are not timed: only the
        // stepping loop (Master::run), as for the in-process side.
        let mut master =
            Master::new(vec![Fmu::open(&plant_fmu).unwrap(), Fmu::open(&ctrl_fmu).unwrap()], &opts).unwrap();
        master.initialise(&opts).unwrap();
        let t0 = Instant::now();
        let r = master.run(&opts, |_, s| {
            black_box(s);
        });
        let wall = t0.elapsed().as_secs_f64();
        let r = r.unwrap();
        assert!(r.failure.is_none());
        (wall, r.summary.last.time_s, r.steps)
    };
    let (_, t_cut, steps) = run_fmus();
    let run_in_process = || -> f64 {
        let t0 = Instant::now();
        let f = fly(PlantConfig::reference(), ControllerParams::default(), opts.step, t_cut, |s| {
            black_box(s);
        })
        .unwrap();
        let wall = t0.elapsed().as_secs_f64();
        assert_eq!(f.summary.samples, steps + 1);
        wall
    };
    let (mut fmu_s, mut in_s) = (f64::INFINITY, f64::INFINITY);
    let mut ratios = Vec::new();
    for _ in 0..reps {
        let a = run_in_process();
        let (b, _, _) = run_fmus();
        ratios.push(b / a);
        in_s = in_s.min(a);
        fmu_s = fmu_s.min(b);
    }
    ratios.sort_by(f64::total_cmp);
    println!(
        "2. Reference mission to the cut-off ({t_cut:.2} s simulated, {steps} communication steps of {:.0} ms)",
        opts.step * 1e3
    );
    println!(
        "   in-process (mission::fly)      {:10.1} ms   {:8.0} x real time   {:6.1} us per simulated second",
        in_s * 1e3,
        t_cut / in_s,
        in_s * 1e6 / t_cut
    );
    println!(
        "   two FMUs through the C API     {:10.1} ms   {:8.0} x real time   {:6.1} us per simulated second",
        fmu_s * 1e3,
        t_cut / fmu_s,
        fmu_s * 1e6 / t_cut
    );
    println!(
        "   FMI boundary overhead          {:+9.1} % (best against best; median of the {reps} paired runs {:+.1} %; goal <= +10 %)",
        (fmu_s / in_s - 1.0) * 100.0,
        (ratios[ratios.len() / 2] - 1.0) * 100.0
    );
    println!(
        "   per communication step         {:10.2} us in-process, {:.2} us through the FMUs",
        in_s * 1e6 / steps as f64,
        fmu_s * 1e6 / steps as f64
    );
}
