//! Flies the in-process reference mission to 650.87 s N times and prints the best wall
//! time (a profiling aid: `perf record -e cpu-clock ./target/release/examples/fly_repeat 20`).
use microlauncher::controller::ControllerParams;
use microlauncher::mission::fly;
use microlauncher::plant::PlantConfig;
use std::hint::black_box;

fn main() {
    let n: usize = std::env::args().nth(1).and_then(|s| s.parse().ok()).unwrap_or(10);
    let mut best = f64::INFINITY;
    for _ in 0..n {
        let t = std::time::Instant::now();
        let f = fly(PlantConfig::reference(), ControllerParams::default(), 0.01, 650.87, |s| {
            black_box(s);
        })
        .unwrap();
        best = best.min(t.elapsed().as_secs_f64());
        black_box(f);
    }
    println!("best of {n}: {:.1} ms", best * 1e3);
}
