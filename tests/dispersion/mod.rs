//! A dispersion of the reference mission in-process (shared by `tests/injection_law.rs`
//! and `examples/injection_dispersion.rs`): perturbs what
//! `campaign/examples/reference_dispersion.toml` perturbs, each a normal distribution
//! truncated at its 3-sigma bound: thrust and Isp +-1 % per stage, dry masses +-2 % per
//! stage (offsets on the mass-table rows the stage is on), axial force +-10 %, launch
//! azimuth +-0.1 deg (the guidance keeps the nominal 8 deg: an alignment error), a 0.1 deg
//! thrust misalignment in a uniformly random direction (a constant bias on u_m, u_n over
//! the whole flight). Each run is flown to its cut-off (at most 900 s) and judged by the
//! osculating orbit there, as the campaign's summary does; a failure is a flight failure,
//! no cut-off by 900 s, or a perigee below 150 km.
#![allow(dead_code)]

use microlauncher::controller::ControllerParams;
use microlauncher::guidance::InjectionLaw;
use microlauncher::mission::{fly_with_command_bias, REFERENCE_STEP_S};
use microlauncher::plant::PlantConfig;
use microlauncher::vehicle::actuators::Commands;

/// xorshift64* with Box-Muller normals.
pub struct Rng(pub u64);

impl Rng {
    pub fn unit(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Normal of standard deviation `std`, truncated at +-3 std (redrawn outside).
    pub fn truncated_normal(&mut self, std: f64) -> f64 {
        loop {
            let (u1, u2) = (self.unit().max(1e-300), self.unit());
            let z = (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos();
            if z.abs() <= 3.0 {
                return z * std;
            }
        }
    }
}

/// The orbit at the cut-off of one run.
#[derive(Clone, Copy, Debug)]
pub struct Run {
    pub perigee_km: f64,
    pub apogee_km: f64,
    pub inclination_deg: f64,
    pub cut_off_s: f64,
    pub propellant_kg: f64,
    /// Start of the circularisation [s].
    pub circularisation_s: f64,
}

#[derive(Clone, Debug, Default)]
pub struct Dispersion {
    pub runs: Vec<Run>,
    pub failures: Vec<String>,
}

impl Dispersion {
    pub fn mean(&self, f: impl Fn(&Run) -> f64) -> f64 {
        self.runs.iter().map(&f).sum::<f64>() / self.runs.len() as f64
    }

    /// Sample standard deviation.
    pub fn std(&self, f: impl Fn(&Run) -> f64) -> f64 {
        let m = self.mean(&f);
        (self.runs.iter().map(|r| (f(r) - m).powi(2)).sum::<f64>() / (self.runs.len() as f64 - 1.0)).sqrt()
    }

    pub fn median(&self, f: impl Fn(&Run) -> f64) -> f64 {
        let mut v: Vec<f64> = self.runs.iter().map(f).collect();
        v.sort_by(f64::total_cmp);
        if v.is_empty() {
            f64::NAN
        } else if v.len() % 2 == 1 {
            v[v.len() / 2]
        } else {
            0.5 * (v[v.len() / 2 - 1] + v[v.len() / 2])
        }
    }
}

/// The dispersed vehicle, launch azimuth and thrust misalignment of one run.
pub fn dispersed_plant(rng: &mut Rng) -> (PlantConfig, Commands) {
    let mut c = PlantConfig::reference();
    let v = &mut c.vehicle;
    for stage in v.stages.iter_mut() {
        let k = 1.0 + rng.truncated_normal(0.01 / 3.0);
        for row in stage.thrust_table.iter_mut() {
            row.thrust_vac_n *= k;
        }
        stage.isp_vac_s *= k;
    }
    assert_eq!(v.mass_table.len(), 11, "the dry-mass dispersion is written for the reference mass table");
    // Rows (1-based) 1..3 carry stage 1, 1..8 stage 2, 1..11 stage 3 (the campaign's).
    for (last_row, three_sigma_kg) in [(3usize, 10.0), (8, 2.4), (11, 1.28)] {
        let dm = rng.truncated_normal(three_sigma_kg / 3.0);
        for row in v.mass_table.iter_mut().take(last_row) {
            row.mass_kg += dm;
        }
    }
    let k_axial = 1.0 + rng.truncated_normal(0.1 / 3.0);
    for a1 in v.aero.a1.iter_mut() {
        *a1 *= k_axial;
    }
    c.initial.azimuth_rad += rng.truncated_normal(0.1f64.to_radians() / 3.0);
    let direction = std::f64::consts::TAU * rng.unit();
    let misalignment = 0.1f64.to_radians();
    (c, Commands { u_l: 0.0, u_m: misalignment * direction.cos(), u_n: misalignment * direction.sin() })
}

/// `runs` dispersed flights with the given injection law (the same vehicles for the same
/// seed, whatever the law).
pub fn fly_dispersion(runs: usize, law: InjectionLaw, seed: u64) -> Dispersion {
    let mut rng = Rng(seed.max(1));
    let mut params = ControllerParams::default();
    params.guidance.injection_law = law;
    let mut d = Dispersion::default();
    for i in 0..runs {
        let (plant, bias) = dispersed_plant(&mut rng);
        let flight = match fly_with_command_bias(plant, params, REFERENCE_STEP_S, 900.0, bias, |_| {}) {
            Ok(f) => f,
            Err(e) => {
                d.failures.push(format!("run {i}: {e}"));
                continue;
            }
        };
        match (flight.failure, flight.summary.at_cut_off) {
            (Some(e), _) => d.failures.push(format!("run {i}: flight failure {e}")),
            (None, None) => d.failures.push(format!("run {i}: no end of mission by 900 s")),
            (None, Some(c)) if c.perigee_altitude_m < 150e3 => {
                d.failures.push(format!("run {i}: perigee {:.1} km", c.perigee_altitude_m / 1e3))
            }
            (None, Some(c)) => d.runs.push(Run {
                perigee_km: c.perigee_altitude_m / 1e3,
                apogee_km: c.apogee_altitude_m / 1e3,
                inclination_deg: c.inclination_rad.to_degrees(),
                cut_off_s: c.time_s,
                propellant_kg: c.propellant_kg,
                circularisation_s: flight.summary.phase_changes.iter().find(|x| x.1 == 7).map_or(f64::NAN, |x| x.0),
            }),
        }
    }
    d
}
