//! A dispersion of the reference mission in-process for either injection law (the
//! perturbations of `campaign/examples/reference_dispersion.toml`, see
//! `tests/dispersion/mod.rs`); prints the osculating orbit at the cut-off: perigee mean and
//! 1-sigma, median apogee - perigee, and the failures. `EACH=1` prints every run.
//!
//! `cargo run --release --example injection_dispersion -- RUNS LAW [SEED]`
//! (LAW 1: the paper's timed raise, 2: closed loop on the target orbit).
#[path = "../tests/dispersion/mod.rs"]
mod dispersion;

use microlauncher::guidance::InjectionLaw;

fn main() {
    let mut args = std::env::args().skip(1);
    let runs: usize = args.next().map_or(100, |a| a.parse().expect("RUNS: a count"));
    let law = InjectionLaw::from_index(args.next().map_or(2, |a| a.parse().expect("LAW: 1 or 2")))
        .unwrap_or_else(|e| panic!("{e}"));
    let seed: u64 = args.next().map_or(20261213, |a| a.parse().expect("SEED: an integer"));
    let d = dispersion::fly_dispersion(runs, law, seed);
    if std::env::var_os("EACH").is_some() {
        for (i, r) in d.runs.iter().enumerate() {
            println!(
                "run {i:3}: circularisation from {:.2} s, cut-off {:.2} s: {:.2} x {:.2} km, i {:.4} deg, propellant left {:.1} kg",
                r.circularisation_s, r.cut_off_s, r.perigee_km, r.apogee_km, r.inclination_deg, r.propellant_kg
            );
        }
    }
    let spread = |r: &dispersion::Run| r.apogee_km - r.perigee_km;
    println!(
        "injection law {} ({law:?}), {runs} runs, seed {seed}: {} at a cut-off, {} failed",
        law.index(),
        d.runs.len(),
        d.failures.len()
    );
    println!(
        "  perigee at the cut-off   {:8.2} +- {:6.2} km (1 sigma)",
        d.mean(|r| r.perigee_km),
        d.std(|r| r.perigee_km)
    );
    println!("  apogee at the cut-off    {:8.2} +- {:6.2} km", d.mean(|r| r.apogee_km), d.std(|r| r.apogee_km));
    println!(
        "  apogee - perigee         median {:.2} km, largest {:.2} km",
        d.median(spread),
        d.runs.iter().map(spread).fold(f64::NAN, f64::max)
    );
    println!(
        "  inclination              {:8.4} +- {:6.4} deg",
        d.mean(|r| r.inclination_deg),
        d.std(|r| r.inclination_deg)
    );
    println!(
        "  cut-off time             {:8.2} +- {:6.2} s; least propellant left {:.2} kg",
        d.mean(|r| r.cut_off_s),
        d.std(|r| r.cut_off_s),
        d.runs.iter().map(|r| r.propellant_kg).fold(f64::INFINITY, f64::min)
    );
    for f in &d.failures {
        println!("  FAILED {f}");
    }
}
