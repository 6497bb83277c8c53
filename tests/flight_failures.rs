//! The plant's flight-failure checks (`Plant::step` -> `FlightFailure`) on hand-made states:
//! the non-finite state, which the FMU API reaches only through an absurd step size (the
//! tumbling and ground checks catch everything else first, tests/python/test_failing_flights.py),
//! and the other three kinds with their messages. On failure the plant keeps its last good
//! time and state.

use microlauncher::plant::{FlightFailure, Plant, PlantConfig};

fn lift_off() -> Plant {
    Plant::new(PlantConfig::reference()).unwrap()
}

#[test]
fn nan_in_the_state_is_a_non_finite_state_failure() {
    let p0 = lift_off();
    let pokes: [fn(&mut microlauncher::dynamics::PaperState); 3] =
        [|s| s.speed_m_s = f64::NAN, |s| s.body_rate_rad_s.x = f64::INFINITY, |s| s.deflections.pitch_n_rad = f64::NAN];
    for poke in pokes {
        let mut s = p0.state();
        poke(&mut s);
        let mut p = Plant::with_state(PlantConfig::reference(), 3.0, s).unwrap();
        let before = *p.state_vector();
        let e = p.step(0.1).unwrap_err();
        match &e {
            FlightFailure::NonFiniteState { time_s, component } => {
                assert!((3.0..=3.1).contains(time_s), "{e}");
                assert!(!component.is_empty());
            }
            other => panic!("expected a non-finite state, got {other:?}"),
        }
        assert!(e.to_string().starts_with("state '") && e.to_string().contains("became non-finite at t = 3.0"), "{e}");
        // The last good time and state are kept (NaN compares unequal: compare the bits).
        assert_eq!(p.time_s(), 3.0);
        assert!(p.state_vector().iter().zip(before.iter()).all(|(a, b)| a.to_bits() == b.to_bits()));
    }
}

#[test]
fn ground_tumbling_and_decay_messages() {
    let p0 = lift_off();
    // Below the ground.
    let mut s = p0.state();
    s.radius_m -= 10.0;
    s.climb_gamma_rad = -0.5;
    let e = Plant::with_state(PlantConfig::reference(), 1.0, s).unwrap().step(0.01).unwrap_err();
    assert!(matches!(e, FlightFailure::GroundImpact { .. }), "{e:?}");
    let FlightFailure::GroundImpact { time_s } = e else { unreachable!() };
    assert!(time_s > 1.0 && time_s <= 1.01, "{time_s}");
    assert_eq!(e.to_string(), format!("ground impact at t = {time_s:.3} s"));
    // Displays of the other kinds.
    let t = FlightFailure::Tumbling {
        time_s: 10.275,
        incidence_rad: -0.8,
        sideslip_rad: 0.1,
        dynamic_pressure_pa: 31430.0,
    };
    assert_eq!(
        t.to_string(),
        "tumbling at t = 10.275 s: incidence -45.8 deg, sideslip 5.7 deg at a dynamic pressure of 31.43 kPa"
    );
    let d = FlightFailure::OrbitDecay { time_s: 843.04, altitude_m: 99_990.0 };
    assert_eq!(
        d.to_string(),
        "orbit decayed into the atmosphere: altitude 100.0 km at t = 843.040 s after the cut-off"
    );
}
