//! Flies the reference mission in-process (library linked in, no FMU) and prints the
//! summary; writes the trajectory to the CSV file given as the first argument.
use microlauncher::controller::ControllerParams;
use microlauncher::mission::{fly, Sample};
use microlauncher::plant::PlantConfig;
use std::io::Write;

fn main() {
    let out = std::env::args().nth(1);
    let mut csv = out.as_ref().map(|p| std::io::BufWriter::new(std::fs::File::create(p).expect("csv file")));
    if let Some(f) = csv.as_mut() {
        writeln!(f, "{}", Sample::CSV_HEADER).unwrap();
    }
    let mut plant = PlantConfig::reference();
    if let Ok(az) = std::env::var("AZIMUTH_DEG") {
        plant.initial.azimuth_rad = az.parse::<f64>().unwrap().to_radians();
    }
    let params = ControllerParams::default();
    let t0 = std::time::Instant::now();
    let flight = fly(plant, params, 0.01, 6600.0, |s| {
        if let Some(f) = csv.as_mut() {
            if (s.time_s * 100.0).round() as i64 % 10 == 0 {
                writeln!(f, "{}", s.csv_row()).unwrap();
            }
        }
    })
    .expect("valid configuration");
    println!("{}", flight.summary.report());
    if let Some(e) = flight.failure {
        println!("FAILURE: {e}");
    }
    println!("wall time {:.3} s", t0.elapsed().as_secs_f64());
}
