//! The reference mission in-process with the right-hand side's (sin, cos) pairs from the
//! SIMD batch (the default) and from libm, alternating in one process (so both see the
//! same machine load): `cargo run --release --example fly_ab -- 15` prints the best and
//! the median wall time of each (15 missions each).
use microlauncher::controller::ControllerParams;
use microlauncher::dynamics::SinCosMethod;
use microlauncher::mission::fly;
use microlauncher::plant::PlantConfig;
use std::hint::black_box;

fn main() {
    let n: usize = std::env::args().nth(1).and_then(|s| s.parse().ok()).unwrap_or(15);
    let methods = [SinCosMethod::Libm, SinCosMethod::Batch];
    let mut times = [Vec::new(), Vec::new()];
    for k in 0..2 * n {
        let mut config = PlantConfig::reference();
        config.formulation.sin_cos = methods[k % 2];
        let t = std::time::Instant::now();
        let flight = fly(config, ControllerParams::default(), 0.01, 650.87, |s| {
            black_box(s);
        })
        .expect("the reference mission flies");
        times[k % 2].push(t.elapsed().as_secs_f64() * 1e3);
        black_box(flight);
    }
    for (m, t) in methods.iter().zip(times.iter_mut()) {
        t.sort_by(f64::total_cmp);
        println!("{m:?}: best {:.1} ms, median {:.1} ms", t[0], t[n / 2]);
    }
    println!("batch / libm: best {:.3}, median {:.3}", times[1][0] / times[0][0], times[1][n / 2] / times[0][n / 2]);
}
