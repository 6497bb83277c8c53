//! The tuning study of the reference vehicle and guidance (README, "Tuning"): flies the
//! mission in-process with a variant of the defaults and prints the phase changes of the
//! injection, the incidence at the entry of the gravity turn, the settled pitch errors and
//! the final orbit (osculating at the cut-off and averaged over the next revolution).
//!
//! `cargo run --release --example tune -- T3 AZ K3 [STAGE2_BURN [MAX_PITCH [CUTOFF_E [STEP]]]]`
//! (stage-3 thrust N, launch azimuth deg, k3, stage-2 burn s, injection pitch bound deg,
//! cut-off eccentricity, step s). The defaults are `1600 8 20 53`.
//!
//! Variants by environment variable (all optional): `BIAS_M`, `BIAS_N` nozzle command
//! offsets [deg] (the campaign's misalignment); `CN_SCALE` a factor on the normal force
//! and its moment; `ETA` a factor on the cross-flow part of the normal force only;
//! `BOOST_S`, `BOOST_N` a stage-1 boost of that length and thrust with the sustain thrust
//! set to burn the same propellant by 75 s (the 10 s mass row moves to the end of the boost
//! with its mass; its centre of mass and inertias are left as they were: a study
//! approximation, not a vehicle to ship); `KA`, `KP`, `KQ` the ascent k_alpha = k_beta,
//! k_theta = k_psi, k_q = k_r; `S2` the stage-2 gain scale; `DUMP` prints the injection
//! every 5 s.

use microlauncher::controller::ControllerParams;
use microlauncher::mission::fly_with_command_bias;
use microlauncher::plant::PlantConfig;
use microlauncher::vehicle::actuators::Commands;
use microlauncher::vehicle::VehicleParams;
fn main() {
    let args: Vec<f64> = std::env::args().skip(1).map(|a| a.parse().unwrap()).collect();
    let (thrust, az, k3) = (args[0], args[1], args[2]);
    let p2 = args.get(3).copied().unwrap_or(1000.0);
    let mut pc = PlantConfig::reference();
    if p2 > 0.0 {
        pc.vehicle = VehicleParams::reference_family(p2, thrust);
    }
    if let Ok(tb) = std::env::var("BOOST_S") {
        // scratch: stage-1 boost of tb s at the boost thrust, sustain thrust so that the
        // same propellant burns by 75 s
        let tb: f64 = tb.parse().unwrap();
        let ta = std::env::var("BOOST_N").map(|v| v.parse::<f64>().unwrap()).unwrap_or(223_700.0);
        let total = 223_700.0 * 10.0 + 139_800.0 * 65.0;
        let tsus = (total - ta * tb) / (75.0 - tb);
        let st = &mut pc.vehicle.stages[0];
        st.thrust_table[0].thrust_vac_n = ta;
        st.thrust_table[1].thrust_vac_n = ta;
        st.thrust_table[1].t_s = tb;
        st.thrust_table[2].t_s = tb;
        st.thrust_table[2].thrust_vac_n = tsus;
        st.thrust_table[3].thrust_vac_n = tsus;
        let m0 = pc.vehicle.mass_table[0].mass_kg;
        let m75 = pc.vehicle.mass_table[2].mass_kg;
        let flow = ta / (275.0 * 9.80665);
        let r = &mut pc.vehicle.mass_table[1];
        r.t_s = tb;
        r.mass_kg = m0 - tb * flow;
        let _ = m75;
        eprintln!("boost {tb} s at {ta} N, sustain {tsus:.0} N");
    }
    if let Ok(k) = std::env::var("CN_SCALE") {
        let k: f64 = k.parse().unwrap();
        let a = &mut pc.vehicle.aero;
        for v in [&mut a.b1, &mut a.b2, &mut a.b3, &mut a.d1, &mut a.d2, &mut a.d3] {
            for x in v.iter_mut() {
                *x *= k;
            }
        }
    }
    if let Ok(k) = std::env::var("ETA") {
        let k: f64 = k.parse().unwrap();
        let a = &mut pc.vehicle.aero;
        for i in 0..a.b1.len() {
            let arm = a.d1[i] / a.b1[i];
            a.b1[i] = -(2.0 + k * (-a.b1[i] - 2.0));
            a.b2[i] *= k;
            a.b3[i] *= k;
            a.d1[i] = a.b1[i] * arm;
            a.d2[i] = a.b2[i] * arm;
            a.d3[i] = a.b3[i] * arm;
        }
    }
    pc.vehicle.validate().unwrap();
    pc.initial.azimuth_rad = az.to_radians();
    let mut cp = ControllerParams::default();
    cp.guidance.k3 = k3;
    let envf = |k: &str| std::env::var(k).ok().map(|v| v.parse::<f64>().unwrap());
    if let Some(v) = envf("KA") {
        cp.ascent_gains.k_alpha = v;
        cp.ascent_gains.k_beta = v;
    }
    if let Some(v) = envf("KP") {
        cp.ascent_gains.k_pitch = v;
        cp.ascent_gains.k_yaw = v;
    }
    if let Some(v) = envf("KQ") {
        cp.ascent_gains.k_q = v;
        cp.ascent_gains.k_r = v;
    }
    if let Some(v) = envf("S2") {
        cp.stage_gain_scale[1] = v;
    }
    if let Some(mp) = args.get(4) {
        cp.guidance.max_injection_pitch_rad = mp.to_radians();
    }
    if let Some(c) = args.get(5) {
        cp.guidance.cutoff_eccentricity = *c;
    }
    let dump = std::env::var("DUMP").is_ok();
    let mut last_phase = 0;
    let (mut hmin, mut hmax, mut t8) = (f64::INFINITY, f64::NEG_INFINITY, f64::NAN);
    let h = args.get(6).copied().unwrap_or(0.01);
    let env = |k: &str| std::env::var(k).ok().map(|v| v.parse::<f64>().unwrap().to_radians()).unwrap_or(0.0);
    let bias = Commands { u_l: 0.0, u_m: env("BIAS_M"), u_n: env("BIAS_N") };
    let (mut amax, mut amax_t, mut a17) = (0.0f64, 0.0, 0.0);
    let mut pe = [0.0f64; 5];
    let mut starts = [f64::NAN; 5];
    let mut tvc = 0.0f64;
    let f = fly_with_command_bias(pc, cp, h, 6600.0, bias, |x| {
        if x.phase == 4 && x.dynamic_pressure_pa > 1e3 && x.alpha_rad.abs() > amax { amax = x.alpha_rad.abs(); amax_t = x.time_s; }
        if (x.time_s - 17.0).abs() < 1e-6 { a17 = x.alpha_rad; }
        if (1..=4).contains(&x.phase) {
            let i = x.phase as usize;
            if starts[i].is_nan() || (i == 4 && x.time_s > 75.0 && x.time_s < 76.5) { starts[i] = x.time_s; }
            if x.time_s - starts[i] >= 3.0 { pe[i] = pe[i].max((x.pitch_rad - x.pitch_desired_rad).abs().to_degrees()); }
        }
        if x.phase <= 7 { tvc = tvc.max(x.delta_n_rad.abs().max(x.delta_m_rad.abs()).to_degrees()); }
        if x.phase == 8 {
            if t8.is_nan() { t8 = x.time_s; }
            if x.time_s > t8 + 10.0 && x.time_s < t8 + 5800.0 { hmin = hmin.min(x.altitude_m); hmax = hmax.max(x.altitude_m); }
        }
        if x.phase != last_phase && x.phase >= 6 {
            println!("  phase {} at t {:.1}: h {:.1} km V {:.1} gam {:.2} apogee {:.1} perigee {:.1} e {:.4} m {:.1}", x.phase, x.time_s, x.altitude_m/1e3, x.speed_m_s, x.climb_angle_rad.to_degrees(), x.apogee_altitude_m/1e3, x.perigee_altitude_m/1e3, x.eccentricity, x.mass_kg);
        }
        last_phase = x.phase;
        if dump && x.phase >= 6 && (x.time_s * 100.0).round() as i64 % 500 == 0 {
            println!("t {:6.1} ph {} h {:6.1} gam {:6.2} thg {:7.2} thd {:7.2} alpha {:6.2} beta {:6.2} psig {:6.2} psid {:6.2} chi {:6.2} e {:.4} rp {:7.1} ra {:7.1} i {:.3} m {:.1}",
              x.time_s, x.phase, x.altitude_m/1e3, x.climb_angle_rad.to_degrees(), x.geographic_pitch_rad.to_degrees(), x.pitch_desired_rad.to_degrees(), x.alpha_rad.to_degrees(), x.beta_rad.to_degrees(), x.geographic_yaw_rad.to_degrees(), x.yaw_desired_rad.to_degrees(), x.track_angle_rad.to_degrees(), x.eccentricity, x.perigee_altitude_m/1e3, x.apogee_altitude_m/1e3, x.inclination_rad.to_degrees(), x.mass_kg);
        }
    }).unwrap();
    let s = &f.summary;
    println!("  ALPHA: at 17 s {:.3} deg, max in the gravity turn above 1 kPa {:.3} deg at {:.2} s; pitch errors after 3 s {:.3} {:.3} {:.3}; TVC max {:.2}", a17.to_degrees(), amax.to_degrees(), amax_t, pe[2], pe[3], pe[4], tvc);
    let l = &s.last;
    let end = s.phase_changes.iter().find(|p| p.1 == 8).map(|p| p.0).unwrap_or(f64::NAN);
    if let Some(m) = f.summary.mean_elements {
        println!(
            "  MEAN: alt {:.2} km, rp {:.2} ra {:.2} diff {:.2} km, e {:.6}, i {:.3}",
            m.mean_altitude_m / 1e3,
            m.perigee_altitude_m / 1e3,
            m.apogee_altitude_m / 1e3,
            (m.apogee_altitude_m - m.perigee_altitude_m) / 1e3,
            m.eccentricity,
            m.inclination_rad.to_degrees()
        );
    }
    println!(
        "  revolution after cut-off: altitude {:.2} .. {:.2} km, mean {:.2} km, spread {:.2} km",
        hmin / 1e3,
        hmax / 1e3,
        0.5 * (hmin + hmax) / 1e3,
        (hmax - hmin) / 1e3
    );
    println!("T3={thrust} az={az} k3={k3} p2={p2} maxp={:?}:", args.get(4));
    println!(
        " end {end:.1} s perigee {:.1} apogee {:.1} mean {:.1} km e {:.5} i {:.3} prop {:.1} {}",
        l.perigee_altitude_m / 1e3,
        l.apogee_altitude_m / 1e3,
        s.mean_altitude_m() / 1e3,
        l.eccentricity,
        l.inclination_rad.to_degrees(),
        l.propellant_kg,
        f.failure.unwrap_or_default()
    );
}
