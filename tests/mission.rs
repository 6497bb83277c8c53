//! The reference mission (paper section VI) flown in-process with the project's default
//! vehicle, guidance and gains, with exactly the coupling of the FMU run (the runner's
//! test shows the two are bit-identical): the final orbit, the paper's observations of
//! figures 5-7, the step-size sensitivity and the inclination target.

use microlauncher::controller::ControllerParams;
use microlauncher::guidance::Phase;
use microlauncher::mission::{fly, Flight, Sample, REFERENCE_STEP_S};
use microlauncher::plant::PlantConfig;

fn reference_flight(h: f64, t_end: f64, samples: Option<&mut Vec<Sample>>) -> Flight {
    let mut store = samples;
    fly(PlantConfig::reference(), ControllerParams::default(), h, t_end, |s| {
        if let Some(v) = store.as_mut() {
            v.push(*s);
        }
    })
    .expect("valid configuration")
}

#[test]
fn reference_mission_reaches_the_papers_orbit_and_halving_the_step_changes_it_by_less_than_0_6_km() {
    let flight = reference_flight(REFERENCE_STEP_S, 6500.0, None);
    assert!(flight.failure.is_none(), "{:?}", flight.failure);
    let s = &flight.summary;
    println!("{}", s.report());
    // The paper's timeline is kept (with the Gauss-Seidel coupling a phase's first command
    // is that of the point where the guidance enters it).
    let phase_start = |p: Phase| s.phase_changes.iter().find(|c| c.1 == p.index()).map(|c| c.0).unwrap();
    // The plant's clock is accumulated as t + h; the phase times fall on the point of
    // their time all the same (guidance::switch_reached), not a step late.
    let on_time = |p: Phase, t: f64| {
        let at = phase_start(p);
        assert!((at - t).abs() < 1e-9, "{p:?} starts at {at} s, not at {t} s");
    };
    on_time(Phase::PitchOver, 2.0);
    on_time(Phase::ConstantPitch, 7.0);
    on_time(Phase::GravityTurn, 17.0);
    let inj = phase_start(Phase::RaiseSemiMajorAxis);
    assert!((phase_start(Phase::Circularisation) - inj - 172.9).abs() < 1e-9);
    // Osculating orbit at the cut-off: the osculating eccentricity of a circular orbit
    // oscillates by about 7e-4 under J2 (radius +-5 km), so the apogee-perigee requirement
    // is checked on the averaged elements below; here the cut-off is near-circular.
    // Each bound is 1.3-3x what the flight measures against the paper's 496 km circular
    // orbit at 80 deg (measured at the cut-off: 498.746 x 502.278 km, mean 500.512 km,
    // e 2.57e-4, i 79.9994 deg, 13.58 kg of propellant left; averaged over the next
    // revolution: 494.980 km, apogee - perigee 3.704 km, i 79.9953 deg).
    let c = s.at_cut_off.expect("the mission ended with a cut-off");
    let mean_osc = 0.5 * (c.perigee_altitude_m + c.apogee_altitude_m);
    assert!((mean_osc - 496e3).abs() <= 6e3, "mean altitude {mean_osc}");
    assert!(c.eccentricity < 7.5e-4, "{}", c.eccentricity);
    assert!((c.inclination_rad.to_degrees() - 80.0).abs() <= 0.002, "{}", c.inclination_rad.to_degrees());
    // The final orbit: averaged over the following revolution.
    let m = s.mean_elements.expect("a revolution was flown after the cut-off");
    assert!((m.mean_altitude_m - 496e3).abs() <= 2.5e3, "{m:?}");
    assert!(m.apogee_altitude_m - m.perigee_altitude_m <= 10e3, "{m:?}");
    assert!((m.inclination_rad.to_degrees() - 80.0).abs() <= 0.015, "{m:?}");
    assert!(c.propellant_kg > 5.0 && c.propellant_kg < 40.0, "{}", c.propellant_kg);

    let half = reference_flight(REFERENCE_STEP_S / 2.0, 6500.0, None);
    let mh = half.summary.mean_elements.expect("a revolution after the cut-off");
    let shift = (mh.mean_altitude_m - m.mean_altitude_m).abs();
    println!(
        "10 ms step: mean altitude {:.3} km (20 ms: {:.3} km), shift {:.3} km",
        mh.mean_altitude_m / 1e3,
        m.mean_altitude_m / 1e3,
        shift / 1e3
    );
    // Measured 0.297 km (the mean altitude's RK4 step error at 20 ms).
    assert!(shift < 0.6e3, "halving the step moved the mean altitude by {shift} m");
}

#[test]
fn the_papers_observations_of_figures_5_to_7() {
    let mut samples = Vec::new();
    let flight = reference_flight(REFERENCE_STEP_S, 700.0, Some(&mut samples));
    assert!(flight.failure.is_none());
    let limit = PlantConfig::reference().vehicle.actuators.pitch_limit_rad;
    // Phase start times.
    let mut starts: Vec<(i32, f64)> = Vec::new();
    for s in &samples {
        if starts.last().is_none_or(|l| l.0 != s.phase) {
            starts.push((s.phase, s.time_s));
        }
    }
    let since_phase_start = |s: &Sample| {
        let start = starts
            .iter()
            .filter(|(p, t)| *p == s.phase && *t <= s.time_s)
            .map(|x| x.1)
            .fold(f64::NEG_INFINITY, f64::max);
        s.time_s - start
    };
    let mut worst_pitch = [0.0f64; 9];
    let (mut worst_alpha_gt, mut worst_alpha_entry, mut worst_roll_ascent, mut worst_roll_injection) =
        (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    let (mut worst_beta_ascent, mut beta_injection_sum, mut n_injection) = (0.0f64, 0.0f64, 0usize);
    let (mut worst_tvc, mut settled_tvc, mut gt_tvc_sum, mut n_gt) = (0.0f64, 0.0f64, 0.0f64, 0usize);
    for s in &samples {
        let powered_ascent = (1..=4).contains(&s.phase);
        if powered_ascent && since_phase_start(s) >= 3.0 {
            let e = (s.pitch_rad - s.pitch_desired_rad).abs().to_degrees();
            worst_pitch[s.phase as usize] = worst_pitch[s.phase as usize].max(e);
            if s.phase != 2 {
                settled_tvc = settled_tvc.max(s.delta_n_rad.abs().max(s.delta_m_rad.abs()).to_degrees());
            }
        }
        if s.phase == 4 {
            gt_tvc_sum += s.delta_n_rad.abs().max(s.delta_m_rad.abs()).to_degrees();
            n_gt += 1;
        }
        if s.phase == 4 && s.dynamic_pressure_pa > 1e3 {
            worst_alpha_gt = worst_alpha_gt.max(s.alpha_rad.abs().to_degrees());
            if since_phase_start(s) < 0.5 {
                worst_alpha_entry = worst_alpha_entry.max(s.alpha_rad.abs().to_degrees());
            }
        }
        if s.phase <= 5 {
            worst_roll_ascent = worst_roll_ascent.max(s.roll_rad.abs().to_degrees());
            worst_beta_ascent = worst_beta_ascent.max(s.beta_rad.abs().to_degrees());
        }
        if s.phase == 6 || s.phase == 7 {
            worst_roll_injection = worst_roll_injection.max(s.geographic_roll_rad.abs().to_degrees());
            beta_injection_sum += s.beta_rad.abs().to_degrees();
            n_injection += 1;
        }
        if s.phase <= 7 {
            worst_tvc = worst_tvc.max(s.delta_n_rad.abs().max(s.delta_m_rad.abs()));
        }
    }
    let mean_beta_injection = beta_injection_sum / n_injection as f64;
    println!("pitch error after 3 s per phase {worst_pitch:?} deg; incidence in the gravity turn (q > 1 kPa) {worst_alpha_gt:.3} deg; roll ascent {worst_roll_ascent:.4} deg, injection {worst_roll_injection:.3} deg; sideslip ascent max {worst_beta_ascent:.3} deg, injection mean {mean_beta_injection:.3} deg; TVC max {:.3} deg, settled {settled_tvc:.3} deg", worst_tvc.to_degrees());
    // Pitch follows the desired pitch within 1 deg once each ascending phase has settled
    // (3 s), the pitch-over ramp included (rate feed-forward).
    assert!(
        worst_pitch[1] < 0.01 && worst_pitch[2] < 1.0 && worst_pitch[3] < 1.0 && worst_pitch[4] < 1.0,
        "{worst_pitch:?}"
    );
    // Incidence below 2 deg in the gravity turn while the dynamic pressure exceeds 1 kPa,
    // its entry included (the constant-pitch phase hands over about 1.7 deg, which the
    // gravity-turn law removes within 0.3 s).
    println!("incidence in the first 0.5 s of the gravity turn {worst_alpha_entry:.3} deg");
    assert!(worst_alpha_gt < 2.0, "{worst_alpha_gt}");
    // TVC within its limits, and small once a constant-attitude phase has settled (the
    // pitch-over ramp needs a steady deflection).
    assert!(worst_tvc <= limit + 1e-12);
    // (The largest settled value, about 1.5 deg, is the aerodynamic trim of the incidence
    // the pitch-over leaves at the start of the constant-pitch phase.)
    let gt_tvc_mean = gt_tvc_sum / n_gt as f64;
    println!("mean |TVC| in the gravity turn {gt_tvc_mean:.3} deg");
    assert!(settled_tvc < 2.5, "{settled_tvc}");
    assert!(gt_tvc_mean < 0.5, "{gt_tvc_mean}");
    // Roll within +-5 deg throughout the powered flight (start-frame roll in the ascent,
    // geographic roll in the injection).
    assert!(worst_roll_ascent < 5.0, "{worst_roll_ascent}");
    assert!(worst_roll_injection < 5.0, "{worst_roll_injection}");
    // Sideslip significant only in the injection phases.
    assert!(worst_beta_ascent < 0.5, "{worst_beta_ascent}");
    assert!(mean_beta_injection > 1.0, "{mean_beta_injection}");
}

/// The final inclination (averaged over the revolution after the cut-off, as the summary
/// reports it) on its target: 80 deg from the reference azimuth (measured -0.0047 deg) and
/// 85 deg from an azimuth of 3 deg (-0.0024 deg). Before the yaw of (34) headed along the
/// inertial track angle and without the sideslip feedback in vacuum, both were +0.23 deg.
#[test]
fn the_final_inclination_is_on_its_target_at_80_and_85_deg() {
    for (target_deg, azimuth_deg, bound_deg) in [(80.0, 8.0, 0.015), (85.0, 3.0, 0.008)] {
        let mut plant = PlantConfig::reference();
        plant.initial.azimuth_rad = f64::to_radians(azimuth_deg);
        let mut params = ControllerParams::default();
        params.guidance.target_inclination_rad = f64::to_radians(target_deg);
        params.guidance.launch_azimuth_rad = plant.initial.azimuth_rad;
        let flight = fly(plant, params, REFERENCE_STEP_S, 6500.0, |_| {}).unwrap();
        assert!(flight.failure.is_none(), "{:?}", flight.failure);
        let c = flight.summary.at_cut_off.expect("a cut-off");
        let m = flight.summary.mean_elements.expect("a revolution after the cut-off");
        let error = m.inclination_rad.to_degrees() - target_deg;
        println!(
            "target {target_deg} deg (azimuth {azimuth_deg} deg): mean inclination {:.4} deg (error {error:+.4}), at the cut-off {:.4} deg; {:.1} x {:.1} km",
            m.inclination_rad.to_degrees(),
            c.inclination_rad.to_degrees(),
            m.perigee_altitude_m / 1e3,
            m.apogee_altitude_m / 1e3
        );
        assert!(error.abs() < bound_deg, "target {target_deg}: error {error} deg");
    }
}

#[test]
fn without_its_attitude_loop_the_unstable_vehicle_diverges_in_the_pitch_over() {
    // The same flight with the nozzle gains zeroed: the aerodynamically unstable vehicle
    // is no longer held (the closed loop above is what keeps it flying).
    let mut params = ControllerParams::default();
    for g in [&mut params.ascent_gains, &mut params.injection_gains] {
        g.k_pitch = 0.0;
        g.k_yaw = 0.0;
        g.k_q = 0.0;
        g.k_r = 0.0;
        g.k_alpha = 0.0;
        g.k_beta = 0.0;
    }
    let (mut worst_alpha, mut worst_alpha_vertical, mut last_t) = (0.0f64, 0.0f64, 0.0f64);
    let flight = fly(PlantConfig::reference(), params, REFERENCE_STEP_S, 60.0, |s| {
        worst_alpha = worst_alpha.max(s.alpha_rad.abs().to_degrees());
        if s.time_s < 2.0 {
            worst_alpha_vertical = worst_alpha_vertical.max(s.alpha_rad.abs().to_degrees());
        }
        last_t = s.time_s;
    })
    .unwrap();
    println!(
        "open attitude loop: max incidence {worst_alpha:.1} deg ({worst_alpha_vertical:.2e} deg before the pitch-over), last point {last_t:.2} s, failure {:?}",
        flight.failure
    );
    // Measured: the plant stops for tumbling at 12.16 s (the last point 12.14 s), the
    // incidence reaching 38 deg, while before the pitch-over (no attitude command yet) it
    // stays at 1.3e-3 deg: the divergence starts with the pitch-over. The closed loop
    // flies the same vehicle to orbit (the reference mission above).
    let failure = flight.failure.expect("the open loop must fail");
    assert!(failure.starts_with("tumbling at t = "), "{failure}");
    assert!((10.0..=14.5).contains(&last_t), "tumbling at {last_t} s, measured 12.16 s");
    assert!(worst_alpha > 20.0, "{worst_alpha}");
    assert!(worst_alpha_vertical < 4e-3, "{worst_alpha_vertical}");
}

/// A 0.1 deg thrust misalignment (a constant nozzle offset the controller does not know,
/// as the dispersion campaign models it) in either channel and either sign: the mission
/// still reaches a near-circular orbit close to the nominal one. Before the plant kept the
/// climb angle on its principal branch, a positive pitch-channel offset tipped the
/// velocity backwards through the vertical at lift-off, the state went on with
/// gamma > 90 deg and chi 180 deg off the direction of flight, and the injection steering
/// (34), which heads along chi, burned stage 3 backwards (a third of the campaign's runs).
///
/// Measured (2026-12-20, against the unbiased flight's 498.7 x 502.3 km, i 79.9994 deg):
/// the pitch channel (u_n, in the trajectory's plane) moves the orbit by up to 31 km
/// (+0.1 deg: 511.7 x 533.6 km; -0.1 deg: 475.5 x 499.9 km), the yaw channel (u_m, across
/// it) by up to 3.1 km (498.4 x 502.1 and 499.8 x 505.4 km); the inclination moves by
/// 0.0002 deg in the pitch channel and 0.0036 deg in the yaw channel. The bounds: the
/// pitch channel's orbit within 460-540 km (its worst perigee and apogee are 24.5 and
/// 33.6 km from 500 km: margins 1.6x and 1.2x), the yaw channel's within 9 km of the
/// unbiased orbit (3x); the inclination within 0.0006 deg (pitch) and 0.011 deg (yaw) of
/// the unbiased one (3x). (Before: 460-540 km and 80 +- 0.5 deg for all four.)
#[test]
fn a_thrust_misalignment_in_either_channel_still_reaches_orbit() {
    use microlauncher::mission::fly_with_command_bias;
    use microlauncher::vehicle::actuators::Commands;
    let b = 0.1f64.to_radians();
    let mut nominal = None;
    for (u_m, u_n) in [(0.0, 0.0), (0.0, b), (0.0, -b), (b, 0.0), (-b, 0.0)] {
        let mut max_climb = f64::NEG_INFINITY;
        let bias = Commands { u_l: 0.0, u_m, u_n };
        let flight = fly_with_command_bias(
            PlantConfig::reference(),
            ControllerParams::default(),
            REFERENCE_STEP_S,
            700.0,
            bias,
            |s| {
                max_climb = max_climb.max(s.climb_angle_rad.abs());
            },
        )
        .unwrap();
        assert!(flight.failure.is_none(), "{bias:?}: {:?}", flight.failure);
        let c = flight.summary.at_cut_off.expect("a cut-off");
        let (perigee_km, apogee_km, i_deg) =
            (c.perigee_altitude_m / 1e3, c.apogee_altitude_m / 1e3, c.inclination_rad.to_degrees());
        let (p0, a0, i0) = *nominal.get_or_insert((perigee_km, apogee_km, i_deg));
        println!(
            "bias u_m {:+.2} u_n {:+.2} deg: {perigee_km:.1} x {apogee_km:.1} km, i {i_deg:.4} deg (change {:+.1} x {:+.1} km, {:+.4} deg), max |gamma| {:.3} deg",
            u_m.to_degrees(),
            u_n.to_degrees(),
            perigee_km - p0,
            apogee_km - a0,
            i_deg - i0,
            max_climb.to_degrees()
        );
        assert!(max_climb <= std::f64::consts::FRAC_PI_2, "{bias:?}: climb angle {max_climb}");
        if u_n != 0.0 {
            assert!(perigee_km > 460.0 && apogee_km < 540.0, "{bias:?}: {c:?}");
        } else {
            assert!((perigee_km - p0).abs() <= 9.0 && (apogee_km - a0).abs() <= 9.0, "{bias:?}: {c:?}");
        }
        let i_bound_deg = if u_n != 0.0 { 0.0006 } else { 0.011 };
        assert!((i_deg - i0).abs() <= i_bound_deg, "{bias:?}: i {i_deg} deg against {i0}");
    }
}

/// The trajectory CSV's rows (`Sample::csv_row`, through `decimal::push_fixed`) are the
/// characters the standard formatter writes for the same fixed precisions, on every sample
/// of the reference flight and on samples with non-finite and negative-zero values and an
/// open orbit (apogee at the 1e12 cap).
#[test]
fn the_csv_rows_are_the_standard_formatters_text() {
    fn by_format(s: &Sample) -> String {
        let d = f64::to_degrees;
        format!(
            "{:.3},{},{},{:.3},{:.4},{:.5},{:.3},{:.4},{:.2},{:.4},{:.5},{:.5},{:.5},{:.5},{:.5},{:.5},{:.5},{:.5},{:.5},{:.5},{:.6},{:.5},{:.5},{:.5},{:.5},{:.5},{},{:.3},{:.7},{:.6},{:.3},{:.3}",
            s.time_s, s.phase, s.stage, s.altitude_m, s.speed_m_s, s.mach, s.dynamic_pressure_pa,
            s.mass_kg, s.thrust_n, s.propellant_kg, d(s.climb_angle_rad), d(s.pitch_rad),
            d(s.pitch_desired_rad), d(s.alpha_rad), d(s.yaw_rad), d(s.yaw_desired_rad), d(s.beta_rad),
            d(s.track_angle_rad), d(s.roll_rate_rad_s), d(s.roll_rad), s.delta_l, d(s.delta_m_rad),
            d(s.delta_n_rad), d(s.geographic_pitch_rad), d(s.geographic_yaw_rad), d(s.geographic_roll_rad),
            s.angle_set, s.semi_major_axis_m, s.eccentricity, d(s.inclination_rad), s.perigee_altitude_m,
            s.apogee_altitude_m.min(1e12),
        )
    }
    let mut samples = Vec::new();
    reference_flight(REFERENCE_STEP_S, 700.0, Some(&mut samples));
    let odd = Sample {
        altitude_m: f64::NAN,
        speed_m_s: f64::INFINITY,
        mach: -0.0,
        thrust_n: f64::NEG_INFINITY,
        eccentricity: -1e-9,
        ..samples[100]
    };
    let open_orbit = Sample { apogee_altitude_m: f64::INFINITY, ..samples[200] };
    samples.extend([odd, open_orbit]);
    for s in &samples {
        assert_eq!(s.csv_row(), by_format(s), "t = {}", s.time_s);
    }
}
