//! The heading of the injection, measured: flies the reference mission in-process (20 ms)
//! and prints every 10 s of phases 6 and 7 the Earth-relative track angle (the plant's
//! `track_angle`), the inertial one (from the ECI velocity), the guidance's estimate of
//! the inertial one (from the inclination and the latitude of the attitudes), the yaw
//! of (34) relative to the inertial track (delta_2 cos chi) and the inclination; then the
//! final orbit. `AZIMUTH_DEG=3 TARGET_DEG=85` flies the 85 deg case,
//! `SIDESLIP_SCALE=1` keeps the paper's sideslip feedback in the injection law.
//! `cargo run --release --example injection_heading`
use microlauncher::controller::{Controller, ControllerParams};
use microlauncher::guidance::{inertial_track_angle, latitude_from_attitudes, Phase};
use microlauncher::mission::{controller_inputs, Sample, Summary, REFERENCE_STEP_S};
use microlauncher::plant::{Plant, PlantConfig};

fn env_f64(name: &str) -> Option<f64> {
    std::env::var(name).ok().map(|v| v.parse::<f64>().unwrap_or_else(|e| panic!("{name}: not a number ({e})")))
}

fn main() {
    let mut plant_config = PlantConfig::reference();
    let mut params = ControllerParams::default();
    if let Some(az) = env_f64("AZIMUTH_DEG") {
        plant_config.initial.azimuth_rad = az.to_radians();
        params.guidance.launch_azimuth_rad = az.to_radians();
    }
    if let Some(i) = env_f64("TARGET_DEG") {
        params.guidance.target_inclination_rad = i.to_radians();
    }
    if let Some(k) = env_f64("SIDESLIP_SCALE") {
        params.guidance.injection_sideslip_gain_scale = k;
    }
    let g = params.guidance;
    let mut plant = Plant::new(plant_config).expect("valid plant");
    let mut controller = Controller::new(params);
    let mut summary = Summary::default();
    let h = REFERENCE_STEP_S;
    println!("    t [s] phase  chi_rel  chi_inertial  estimate-inertial  yaw_d-chi_inertial  inclination [deg]");
    for k in 0..=(6500.0 / h) as usize {
        let o = *plant.outputs();
        let out = controller.sample(&controller_inputs(&o));
        summary.push(&Sample::from_parts(&o, plant.propellant_remaining_kg(), &out));
        if matches!(out.phase, Phase::RaiseSemiMajorAxis | Phase::Circularisation) && k % 500 == 0 {
            let v_g = plant.frames().geographic_from_eci(o.state.latitude_rad, o.state.longitude_rad, o.time_s)
                * o.velocity_eci_m_s;
            let chi_inertial = (-v_g.z).atan2(v_g.x);
            let latitude =
                latitude_from_attitudes(&o.state.start, &o.state.geographic, g.site_latitude_rad, g.launch_azimuth_rad);
            let estimate = inertial_track_angle(o.orbit.inclination_rad, latitude, o.state.track_chi_rad);
            println!(
                "{:9.2} {:5} {:8.4} {:13.4} {:18.2e} {:19.4} {:18.4}",
                o.time_s,
                out.phase.index(),
                o.state.track_chi_rad.to_degrees(),
                chi_inertial.to_degrees(),
                (estimate - chi_inertial).to_degrees(),
                (out.desired.yaw_rad - chi_inertial).to_degrees(),
                o.orbit.inclination_rad.to_degrees()
            );
        }
        plant.set_commands(out.commands);
        if out.cut_off {
            plant.cut_off_engine();
        }
        if let Err(e) = plant.step(h) {
            println!("flight failure: {e}");
            break;
        }
    }
    println!("{}", summary.report());
}
