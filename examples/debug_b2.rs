use microlauncher::controller::ControllerParams;
use microlauncher::mission::fly;
use microlauncher::plant::PlantConfig;
use microlauncher::vehicle::VehicleParams;
fn main() {
    let b2: f64 = std::env::args().nth(1).unwrap().parse().unwrap();
    let mut pc = PlantConfig::reference();
    pc.vehicle = VehicleParams::reference_family(b2, 1500.0);
    pc.initial.azimuth_rad = 8f64.to_radians();
    let f = fly(pc, ControllerParams::default(), 0.01, 80.0, |x| {
        if x.time_s > 74.0 && (x.time_s * 100.0).round() as i64 % 10 == 0 {
            println!("t {:6.2} ph {} th {:7.2} thd {:7.2} a {:7.2} b {:7.2} dn {:7.3} dm {:7.3} q {:8.1} mass {:.1}", x.time_s, x.phase, x.pitch_rad.to_degrees(), x.pitch_desired_rad.to_degrees(), x.alpha_rad.to_degrees(), x.beta_rad.to_degrees(), x.delta_n_rad.to_degrees(), x.delta_m_rad.to_degrees(), x.dynamic_pressure_pa, x.mass_kg);
        }
    }).unwrap();
    println!("{:?}", f.failure);
}
