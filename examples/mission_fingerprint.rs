//! Flies the reference mission in-process to the cut-off (plus `T` seconds, first argument,
//! default 0) and prints a fingerprint of every recorded sample's bits and the final state
//! in hexadecimal: two builds that print the same lines fly bit-identical missions.
//! `cargo run --release --example mission_fingerprint [-- 7000]` (long enough for a
//! revolution after the cut-off, it also prints the orbit-averaged elements).
//! `STEP=0.02` flies it with another communication step than the reference 10 ms (a
//! step study: at 15 ms the orbit is 445 x 506 km, at 20 ms the ascent loop fails before
//! the cut-off; the controller's gains are tuned for 100 Hz).
use microlauncher::controller::ControllerParams;
use microlauncher::mission::{fly, Sample};
use microlauncher::plant::PlantConfig;

fn mix(h: &mut u64, x: u64) {
    // FNV-1a over the 8 bytes of x.
    for b in x.to_le_bytes() {
        *h ^= b as u64;
        *h = h.wrapping_mul(0x100000001b3);
    }
}

fn sample_bits(s: &Sample) -> Vec<u64> {
    let mut v = vec![
        s.time_s,
        s.altitude_m,
        s.speed_m_s,
        s.mach,
        s.dynamic_pressure_pa,
        s.mass_kg,
        s.thrust_n,
        s.propellant_kg,
        s.climb_angle_rad,
        s.pitch_rad,
        s.pitch_desired_rad,
        s.alpha_rad,
        s.yaw_rad,
        s.yaw_desired_rad,
        s.beta_rad,
        s.track_angle_rad,
        s.roll_rate_rad_s,
        s.roll_rad,
        s.delta_l,
        s.delta_m_rad,
        s.delta_n_rad,
        s.geographic_pitch_rad,
        s.geographic_yaw_rad,
        s.geographic_roll_rad,
        s.semi_major_axis_m,
        s.eccentricity,
        s.inclination_rad,
        s.perigee_altitude_m,
        s.apogee_altitude_m,
    ]
    .into_iter()
    .map(f64::to_bits)
    .collect::<Vec<_>>();
    v.extend(s.position_eci_m.iter().chain(&s.velocity_eci_m_s).map(|x| x.to_bits()));
    v.extend([s.phase as u64, s.stage as u64, s.angle_set as u64]);
    v
}

fn main() {
    let t_end: f64 = std::env::args().nth(1).map_or(680.0, |a| a.parse().expect("seconds"));
    let mut hash = 0xcbf29ce484222325u64;
    let mut n = 0usize;
    let h_step: f64 =
        std::env::var("STEP").map_or(microlauncher::mission::REFERENCE_STEP_S, |v| v.parse().expect("STEP in s"));
    let flight = fly(PlantConfig::reference(), ControllerParams::default(), h_step, t_end, |s| {
        for x in sample_bits(s) {
            mix(&mut hash, x);
        }
        n += 1;
    })
    .expect("valid configuration");
    let c = flight.summary.at_cut_off.expect("the mission reaches the cut-off");
    println!("samples {n}, fingerprint {hash:016x}");
    println!(
        "cut-off t = {:.2} s: perigee {:.6} km, apogee {:.6} km, e {:.9}, i {:.9} deg",
        c.time_s,
        c.perigee_altitude_m / 1e3,
        c.apogee_altitude_m / 1e3,
        c.eccentricity,
        c.inclination_rad.to_degrees()
    );
    if let Some(m) = flight.summary.mean_elements {
        println!("orbit averaged over the revolution after the cut-off: mean altitude {:.6} km, perigee {:.6} km, apogee {:.6} km, e {:.9}, i {:.9} deg",
            m.mean_altitude_m / 1e3, m.perigee_altitude_m / 1e3, m.apogee_altitude_m / 1e3, m.eccentricity, m.inclination_rad.to_degrees());
    }
    let x = flight.plant.state_vector();
    println!(
        "final state (t = {}): {}",
        flight.plant.time_s(),
        x.iter().map(|v| format!("{:016x}", v.to_bits())).collect::<Vec<_>>().join(" ")
    );
}
