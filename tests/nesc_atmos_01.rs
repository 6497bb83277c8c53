//! NASA's NESC check-case Atmos_01 (issue 17): a dragless sphere dropped from rest at
//! 30 000 ft over the equator, flown 30 s by the plant from a general initial state (at rest
//! relative to the Earth, so in the Cartesian formulation throughout: the horizontal speed
//! stays below 1 m/s) and compared with the six NESC simulations' time histories, read from
//! `../shared/reference/nesc/Atmos_01_DroppedSphere/` (the test is skipped with a message
//! naming that folder when it is absent).
//!
//! "Inside the NESC band" is the rule of that folder's README: at every reference time (a
//! 0.1 s grid) |ours - mid| <= max(width, floor), mid and width the centre and width of the
//! sims' values there, the floors 0.05 m (altitude), 0.005 m/s (NED velocity), 1e-6 deg
//! (latitude, longitude).
//!
//! The vehicle is the library's [`VehicleParams`] reduced to the case's sphere: one stage
//! whose thrust table is zero, one mass-table row (1 slug, 3.6 slug ft^2 on each axis), no
//! events, every aerodynamic coefficient zero (no addition to the vehicle model was needed).
//! The Earth is the case's: WGS-84, GM = 3.986004418e14 m^3/s^2, J2 = 1.08262982e-3,
//! Omega = 7.292115e-5 rad/s.

mod common;

use std::path::{Path, PathBuf};

use common::without_aerodynamics;
use microlauncher::plant::{GeneralInitialState, Plant, PlantConfig};
use microlauncher::vehicle::tables::{MassPoint, ThrustPoint};
use microlauncher::vehicle::VehicleParams;

const FT_M: f64 = 0.3048;
const SLUG_KG: f64 = 14.593_902_9;
const SLUG_FT2_KG_M2: f64 = 1.355_817_95;

/// One NESC CSV: its column names and rows.
struct Table {
    name: String,
    columns: Vec<String>,
    rows: Vec<Vec<f64>>,
}

impl Table {
    fn read(path: &Path) -> Table {
        let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let mut lines = text.lines();
        let columns: Vec<String> = lines.next().expect("a header").split(',').map(|c| c.trim().to_string()).collect();
        let rows = lines
            .filter(|l| !l.trim().is_empty())
            .map(|l| {
                l.split(',')
                    .map(|v| v.trim().parse::<f64>().unwrap_or_else(|e| panic!("{}: '{v}': {e}", path.display())))
                    .collect()
            })
            .collect();
        Table { name: path.file_name().unwrap().to_string_lossy().into_owned(), columns, rows }
    }

    /// The value of `column` at time `t_s` (a row within 1e-5 s), if the sim writes it there.
    fn at(&self, column: &str, t_s: f64) -> Option<f64> {
        let c = self.columns.iter().position(|n| n == column)?;
        let t = self.columns.iter().position(|n| n == "time")?;
        self.rows.iter().find(|r| (r[t] - t_s).abs() < 1e-5).and_then(|r| r.get(c).copied())
    }
}

fn case_folder() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/reference/nesc/Atmos_01_DroppedSphere")
}

/// The case's sphere as a vehicle of the library.
fn dropped_sphere() -> VehicleParams {
    let mut v = without_aerodynamics(VehicleParams::reference());
    let m = SLUG_KG;
    let i = 3.6 * SLUG_FT2_KG_M2;
    v.name = "NESC Atmos_01 sphere".into();
    v.payload_kg = m;
    v.mass_table = vec![MassPoint {
        t_s: 0.0,
        mass_kg: m,
        x_cg_from_nose_m: 0.0,
        roll_inertia_kg_m2: i,
        transverse_inertia_kg_m2: i,
    }];
    v.stages.truncate(1);
    v.stages[0].thrust_table = vec![ThrustPoint { t_s: 0.0, thrust_vac_n: 0.0 }];
    v.stages[0].propellant_kg = 0.0;
    v.events.clear();
    v
}

/// Worst deviation of one quantity from the band's centre, against the allowed one.
#[derive(Debug, Default, Clone, Copy)]
struct Worst {
    deviation: f64,
    allowed: f64,
    /// The largest deviation / allowed ratio, and where.
    ratio: f64,
    at_s: f64,
}

#[test]
fn atmos_01_dropped_sphere_lies_inside_the_nesc_band() {
    let folder = case_folder();
    if !folder.is_dir() {
        eprintln!("SKIPPED: the NESC reference folder {} is absent", folder.display());
        return;
    }
    let mut paths: Vec<PathBuf> = std::fs::read_dir(&folder)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "csv"))
        .collect();
    paths.sort();
    let sims: Vec<Table> = paths.iter().map(|p| Table::read(p)).collect();
    assert_eq!(sims.len(), 6, "six NESC simulations in {}", folder.display());

    let mut config =
        PlantConfig::reference().with_general_start(GeneralInitialState::at_rest(0.0, 0.0, 30_000.0 * FT_M, [0.0; 3]));
    config.vehicle = dropped_sphere();
    config.earth.j2 = 1.082_629_82e-3;
    config.max_step_s = 0.01;
    config.failure.tumbling_incidence_rad = std::f64::consts::PI; // no aerodynamics: the incidence means nothing
    let mut plant = Plant::new(config).expect("the sphere is a valid vehicle");

    // (column, our value, unit factor to SI, floor in SI)
    type Probe = fn(&Plant) -> f64;
    let quantities: [(&str, Probe, f64, f64); 6] = [
        ("altitudeMsl_ft", |p| p.outputs().altitude_m, FT_M, 0.05),
        ("latitude_deg", |p| p.outputs().geodetic_latitude_rad.to_degrees(), 1.0, 1e-6),
        ("longitude_deg", |p| p.outputs().state.longitude_rad.to_degrees(), 1.0, 1e-6),
        ("feVelocity_ft_s_X", |p| p.outputs().velocity_ned_m_s.x, FT_M, 0.005),
        ("feVelocity_ft_s_Y", |p| p.outputs().velocity_ned_m_s.y, FT_M, 0.005),
        ("feVelocity_ft_s_Z", |p| p.outputs().velocity_ned_m_s.z, FT_M, 0.005),
    ];
    let mut worst = [Worst::default(); 6];
    let mut compared = [0usize; 6];
    for k in 0..=300 {
        let t = k as f64 * 0.1;
        if k > 0 {
            plant.step(0.1).unwrap_or_else(|e| panic!("{e}"));
        }
        assert!((plant.time_s() - t).abs() < 1e-9);
        for (q, (column, ours, unit, floor)) in quantities.iter().enumerate() {
            let values: Vec<f64> = sims.iter().filter_map(|s| s.at(column, t)).map(|v| v * unit).collect();
            if values.len() < 2 {
                continue;
            }
            let (lo, hi) = values.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| (a.min(v), b.max(v)));
            let (mid, width) = (0.5 * (lo + hi), hi - lo);
            let allowed = width.max(*floor);
            let deviation = (ours(&plant) - mid).abs();
            compared[q] += 1;
            if deviation / allowed > worst[q].ratio || compared[q] == 1 {
                worst[q] = Worst { deviation, allowed, ratio: deviation / allowed, at_s: t };
            }
        }
    }
    let out = plant.outputs();
    println!(
        "at 30 s: altitude {:.4} m, NED velocity ({:.6}, {:.6}, {:.6}) m/s, latitude {:.3e} deg, longitude {:.3e} deg",
        out.altitude_m,
        out.velocity_ned_m_s.x,
        out.velocity_ned_m_s.y,
        out.velocity_ned_m_s.z,
        out.geodetic_latitude_rad.to_degrees(),
        out.state.longitude_rad.to_degrees()
    );
    for (q, (column, ..)) in quantities.iter().enumerate() {
        let w = worst[q];
        println!(
            "{column:<18} compared {:>3} times; worst |ours - mid| / allowed = {:.3} at {:.1} s ({:.3e} against {:.3e}, SI)",
            compared[q], w.ratio, w.at_s, w.deviation, w.allowed
        );
    }
    for (q, (column, ..)) in quantities.iter().enumerate() {
        assert!(compared[q] >= 300, "{column}: only {} reference times", compared[q]);
        assert!(worst[q].ratio <= 1.0, "{column}: outside the NESC band at {} s: {:?}", worst[q].at_s, worst[q]);
    }
    // The sims' names, for the record.
    println!("references: {}", sims.iter().map(|s| s.name.as_str()).collect::<Vec<_>>().join(", "));
}
