//! Injection law 2 (closed loop on the target orbit) against the paper's law 1 on the
//! same 50 dispersed vehicles (the perturbations of the reference dispersion campaign,
//! see `dispersion/mod.rs`), in-process: no run fails with either law, and law 2's
//! perigee at the cut-off scatters less.

mod dispersion;

use microlauncher::guidance::InjectionLaw;

#[test]
fn law_2_narrows_the_perigee_scatter_of_the_dispersion() {
    let (runs, seed) = (50, 20261213);
    let law_1 = dispersion::fly_dispersion(runs, InjectionLaw::TimedRaise, seed);
    let law_2 = dispersion::fly_dispersion(runs, InjectionLaw::ClosedLoop, seed);
    let spread = |r: &dispersion::Run| r.apogee_km - r.perigee_km;
    for (name, d) in [("law 1", &law_1), ("law 2", &law_2)] {
        println!(
            "{name}: perigee {:.2} +- {:.2} km (1 sigma), apogee {:.2} +- {:.2} km, median apogee - perigee {:.2} km, {} failed",
            d.mean(|r| r.perigee_km),
            d.std(|r| r.perigee_km),
            d.mean(|r| r.apogee_km),
            d.std(|r| r.apogee_km),
            d.median(spread),
            d.failures.len()
        );
        assert!(d.failures.is_empty(), "{name}: {:?}", d.failures);
    }
    // Measured (50 runs): law 1 perigee sigma 26.7 km, apogee sigma 18.9 km, median
    // apogee - perigee 26.1 km; law 2 16.3, 9.9 and 19.5 km. (200 runs of the example:
    // law 1 24.6 / 27.5 / 24.0 km, law 2 15.1 / 8.4 / 15.3 km; the campaign's 1000 FMU
    // runs of law 1: perigee sigma 23.9 km, median 19 km.)
    let (p1, p2) = (law_1.std(|r| r.perigee_km), law_2.std(|r| r.perigee_km));
    let (a1, a2) = (law_1.std(|r| r.apogee_km), law_2.std(|r| r.apogee_km));
    assert!(p2 < 0.75 * p1, "perigee sigma {p2} (law 2) vs {p1} (law 1)");
    assert!(a2 < 0.65 * a1, "apogee sigma {a2} (law 2) vs {a1} (law 1)");
    assert!(law_2.median(spread) < law_1.median(spread));
    assert!(p2 < 25.0 && a2 < 15.0, "law 2: perigee sigma {p2}, apogee sigma {a2} km");
}
