use microlauncher::controller::ControllerParams;
use microlauncher::mission::fly_with_command_bias;
use microlauncher::vehicle::actuators::Commands;
use microlauncher::plant::PlantConfig;
use microlauncher::vehicle::VehicleParams;
fn main() {
    let args: Vec<f64> = std::env::args().skip(1).map(|a| a.parse().unwrap()).collect();
    let (thrust, az, k3) = (args[0], args[1], args[2]);
    let p2 = args.get(3).copied().unwrap_or(1000.0);
    let mut pc = PlantConfig::reference();
    if p2 > 0.0 { pc.vehicle = VehicleParams::reference_family(p2, thrust); }
    pc.vehicle.validate().unwrap();
    pc.initial.azimuth_rad = az.to_radians();
    let mut cp = ControllerParams::default();
    cp.guidance.k3 = k3;
    if let Some(mp) = args.get(4) { cp.guidance.max_injection_pitch_rad = mp.to_radians(); }
    if let Some(c) = args.get(5) { cp.guidance.cutoff_eccentricity = *c; }
    let dump = std::env::var("DUMP").is_ok();
    let mut last_phase = 0;
    let (mut hmin, mut hmax, mut t8) = (f64::INFINITY, f64::NEG_INFINITY, f64::NAN);
    let h = args.get(6).copied().unwrap_or(0.01);
    let env = |k: &str| std::env::var(k).ok().map(|v| v.parse::<f64>().unwrap().to_radians()).unwrap_or(0.0);
    let bias = Commands { u_l: 0.0, u_m: env("BIAS_M"), u_n: env("BIAS_N") };
    let f = fly_with_command_bias(pc, cp, h, 6600.0, bias, |x| {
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
    let l = &s.last;
    let end = s.phase_changes.iter().find(|p| p.1 == 8).map(|p| p.0).unwrap_or(f64::NAN);
    if let Some(m) = f.summary.mean_elements { println!("  MEAN: alt {:.2} km, rp {:.2} ra {:.2} diff {:.2} km, e {:.6}, i {:.3}", m.mean_altitude_m/1e3, m.perigee_altitude_m/1e3, m.apogee_altitude_m/1e3, (m.apogee_altitude_m-m.perigee_altitude_m)/1e3, m.eccentricity, m.inclination_rad.to_degrees()); }
    println!("  revolution after cut-off: altitude {:.2} .. {:.2} km, mean {:.2} km, spread {:.2} km", hmin / 1e3, hmax / 1e3, 0.5 * (hmin + hmax) / 1e3, (hmax - hmin) / 1e3);
    println!("T3={thrust} az={az} k3={k3} p2={p2} maxp={:?}:", args.get(4)); println!(" end {end:.1} s perigee {:.1} apogee {:.1} mean {:.1} km e {:.5} i {:.3} prop {:.1} {}",
        l.perigee_altitude_m/1e3, l.apogee_altitude_m/1e3, s.mean_altitude_m()/1e3, l.eccentricity, l.inclination_rad.to_degrees(), l.propellant_kg, f.failure.unwrap_or_default());
}
