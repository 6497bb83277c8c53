//! The plant's Model Exchange form (`plant::model_exchange`) against the Co-Simulation
//! plant: the derivative is the CS right-hand side bit for bit, the time events are the
//! breakpoints, the modes follow the CS plant's resyncs, a failure is reported.

use microlauncher::controller::ControllerParams;
use microlauncher::dynamics::rhs::derivative;
use microlauncher::dynamics::{RhsContext, STATE_LEN};
use microlauncher::mission::{fly, REFERENCE_STEP_S};
use microlauncher::plant::model_exchange::{MeState, ME_EVENT_INDICATORS, ME_STATE_LEN};
use microlauncher::plant::{Plant, PlantConfig};
use microlauncher::vehicle::actuators::Commands;

/// At lift-off (geographic angles slaved), max q, stage 2 and the injection (integrated),
/// and around each of those states, the ME derivative's paper part is
/// `dynamics::rhs::derivative` bit for bit, with the same commands, and its Cartesian part 0.
#[test]
fn the_derivative_is_the_cs_right_hand_side_bit_for_bit() {
    let commands = Commands { u_l: 0.3, u_m: -0.01, u_n: 0.02 };
    for t_end in [0.0, 40.0, 180.0, 520.0] {
        let plant =
            fly(PlantConfig::reference(), ControllerParams::default(), REFERENCE_STEP_S, t_end, |_| {}).unwrap().plant;
        let me0 = MeState::new(&plant);
        assert_eq!(me0.modes().geographic_slaved, t_end == 0.0, "t_end {t_end}");
        let segment = plant.segment_at(plant.time_s());
        let ctx = RhsContext {
            vehicle: &plant.config().vehicle,
            aero: plant.aero_tables(),
            segment: &segment,
            frames: plant.frames(),
            earth: &plant.config().earth,
            settings: &plant.config().formulation,
            commands,
        };
        for k in 0..20 {
            let mut me = me0;
            let mut x = *me.continuous_states();
            for i in [0usize, 1, 2, 3, 5, 6, 7, 8, 9, 11, 15, 17, 18, 19, 20] {
                x[i] *= 1.0 + 1e-4 * (((k * 7 + i * 3) % 11) as f64 - 5.0) * (k > 0) as u8 as f64;
            }
            me.set_continuous_states(x.as_slice());
            me.set_time(plant.time_s() + 1e-4 * k as f64);
            let mut dx = [0.0; ME_STATE_LEN];
            me.derivatives(&plant, commands, &mut dx).unwrap();
            let mut paper = x.fixed_rows::<STATE_LEN>(0).into_owned();
            paper[5] += plant.config().earth.equatorial_radius_m; // ME state 5 is R - a
            let expected = derivative(me.time_s(), &paper, &ctx);
            for i in 0..STATE_LEN {
                assert_eq!(dx[i].to_bits(), expected[i].to_bits(), "t_end {t_end}, k {k}, component {i}");
            }
            assert!(dx[STATE_LEN..].iter().all(|&d| d == 0.0), "the Cartesian states are held");
        }
    }
}

/// The time events are the vehicle's breakpoints, in order, each after the present time;
/// an event at a breakpoint moves to the piece after it.
#[test]
fn the_time_events_are_the_breakpoints() {
    let plant = Plant::new(PlantConfig::reference()).unwrap();
    let mut me = MeState::new(&plant);
    let breakpoints = plant.config().vehicle.breakpoint_times();
    assert!(breakpoints.len() >= 4, "{breakpoints:?}");
    let mut seen = Vec::new();
    let mut pieces = vec![me.piece_index()];
    while let Some(t) = me.next_event_time(&plant) {
        seen.push(t);
        me.set_time(t);
        let u = me.handle_event(&plant).unwrap();
        assert!(u.piece_changed, "t = {t}");
        pieces.push(me.piece_index());
    }
    let after_start: Vec<f64> = breakpoints.iter().copied().filter(|&b| b > 0.0).collect();
    assert_eq!(seen, after_start);
    assert!(pieces.windows(2).all(|w| w[1] == w[0] + 1), "{pieces:?}");
}

/// Below the ground the indicator of ground impact is negative and the event reports the
/// failure; the state stays finite.
#[test]
fn an_event_below_the_ground_is_a_ground_impact() {
    let plant = Plant::new(PlantConfig::reference()).unwrap();
    let mut me = MeState::new(&plant);
    let mut z = [0.0; ME_EVENT_INDICATORS];
    me.event_indicators(&plant, &mut z);
    assert!((z[5] - 1.0).abs() < 1e-6, "altitude 1 m at lift-off: {}", z[5]);
    let mut x = *me.continuous_states();
    x[5] -= 3.0;
    me.set_continuous_states(x.as_slice());
    me.set_time(0.5);
    me.event_indicators(&plant, &mut z);
    assert!(z[5] < 0.0);
    let e = me.handle_event(&plant).unwrap_err();
    assert_eq!(e.to_string(), "ground impact at t = 0.500 s");
    assert!(me.continuous_states().iter().all(|v| v.is_finite()));
}

/// The failure indicators change sign where the CS plant's criteria do: tumbling (incidence
/// past 45 deg above 1 kPa of dynamic pressure) at 40 s of the reference flight, ground
/// impact below 0 m, orbit decay after a cut-off below 100 km; each event reports the
/// CS plant's failure.
#[test]
fn the_failure_indicators_change_sign_at_the_cs_criteria() {
    let plant =
        fly(PlantConfig::reference(), ControllerParams::default(), REFERENCE_STEP_S, 40.0, |_| {}).unwrap().plant;
    let me0 = MeState::new(&plant);
    let mut z = [0.0; ME_EVENT_INDICATORS];
    let with_incidence = |alpha_deg: f64| {
        let mut me = me0;
        let mut x = *me.continuous_states();
        x[17] = alpha_deg.to_radians();
        me.set_continuous_states(x.as_slice());
        me
    };
    let q = plant.outputs().dynamic_pressure_pa;
    assert!(q > 1e4, "max q: {q}");
    for (alpha_deg, tumbling) in [(44.0, false), (46.0, true), (-46.0, true)] {
        let mut me = with_incidence(alpha_deg);
        me.event_indicators(&plant, &mut z);
        assert_eq!(z[6] < 0.0, tumbling, "alpha {alpha_deg} deg: z = {}", z[6]);
        let outcome = me.handle_event(&plant);
        assert_eq!(outcome.is_err(), tumbling, "{outcome:?}");
        if tumbling {
            assert!(outcome.unwrap_err().to_string().starts_with("tumbling at t = 40.000 s"));
        }
    }
    // Orbit decay: after a cut-off, below failure.reentry_altitude (100 km) at 40 s.
    let mut cut = plant.clone();
    cut.cut_off_engine();
    let me = MeState::new(&cut);
    me.event_indicators(&cut, &mut z);
    assert!(z[7] < 0.0 && (z[7] + 100e3 - cut.outputs().altitude_m).abs() < 1e-6, "{}", z[7]);
    let mut me = me;
    assert!(me.handle_event(&cut).unwrap_err().to_string().starts_with("orbit decayed into the atmosphere"));
    // Without a cut-off the decay indicator cannot change sign.
    MeState::new(&plant).event_indicators(&plant, &mut z);
    assert_eq!(z[7], 1.0);
}

/// While an angle set is slaved, its three states are held: their derivatives are 0 (the
/// right-hand side and the outputs take the angles from the other representation).
#[test]
fn the_slaved_angle_sets_are_held() {
    let plant = Plant::new(PlantConfig::reference()).unwrap();
    let mut state = plant.state();
    state.aero.sideslip_beta_rad = 85f64.to_radians();
    state.start.yaw_psi_rad = 85f64.to_radians();
    state.geographic.pitch_theta_g_rad = 10f64.to_radians();
    let plant = Plant::with_state(PlantConfig::reference(), 10.0, state).unwrap();
    let me = MeState::new(&plant);
    let m = me.modes();
    assert!(m.aero_slaved && m.start_slaved && !m.geographic_slaved && !m.cartesian, "{m:?}");
    let mut dx = [1.0; ME_STATE_LEN];
    me.derivatives(&plant, Commands::default(), &mut dx).unwrap();
    assert!(dx[9..12].iter().chain(&dx[15..18]).all(|&d| d == 0.0), "{dx:?}");
    assert!(dx[12..15].iter().any(|&d| d != 0.0), "the geographic angles are integrated");
}
