//! `LauncherPlant`: the 6DOF plant ([`microlauncher::plant::Plant`]) with its actuators as an FMI
//! 2.0 Co-Simulation model.
//!
//! Inputs: the actuator commands `command.u_l`, `command.u_m`, `command.u_n` (relation 36)
//! and the main-engine cut-off `engine.cutoff`. Outputs: the quantities of the paper's
//! figures 5-7, flight data, the osculating orbit. Parameters: the vehicle (tables with a
//! row count, stage data, aerodynamic coefficients against Mach), actuators, RCS, initial
//! conditions and integration settings, or a vehicle file (`vehicle.file`, JSON, resolved
//! against the FMU's `resources/` when relative).
//!
//! Every output is a function of the state alone (`dependencies=""`): the commands act
//! through the actuator lags and a cut-off set at a communication point takes effect in the
//! step that starts there.
//!
//! Value references: time 0; Real outputs 100 + i (see [`OUTPUTS`]); `stage` 190,
//! `engine.is_cut_off` 191; inputs 200-203; Real parameters 300 + i ([`params::REAL_PARAM_ROWS`]); Integer
//! parameters 400-405; `vehicle.file` 450; mass table 1000 + 5 row + column; stage k
//! (0-based) 2000 + 100 k: thrust table + 2 row + column, scalars + 90 + j; aerodynamic
//! Mach breakpoints 3000 + row, coefficient c at 3100 + 16 c + row.

pub mod params;

use fmi2_export::params::check_range;
use params::{ScalarParams, VehicleScalars, REAL_PARAM_ROWS};
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use super::vehicle_buffer::{VehicleBuffer, AERO_COEFFICIENTS, MAX_MACH_ROWS, MAX_MASS_ROWS, MAX_STAGES, MAX_THRUST_ROWS};
use microlauncher::dynamics::{GravityModel, StateVector, STATE_LEN};
use fmi2_export::types::{fmi2False, fmi2True};
use fmi2_export::{DefaultExperiment, FmiModel, InstantiateContext, Logger, ModelError, StepOutcome, Variable};
use microlauncher::environment::earth::EarthModel;
use microlauncher::plant::{Plant, PlantConfig};
use microlauncher::vehicle::actuators::Commands;
use microlauncher::vehicle::VehicleParams;

/// Value references.
pub mod vr {
    pub const TIME: u32 = 0;
    pub const OUTPUT: u32 = 100;
    pub const STAGE: u32 = 190;
    pub const IS_CUT_OFF: u32 = 191;
    pub const U_L: u32 = 200;
    pub const U_M: u32 = 201;
    pub const U_N: u32 = 202;
    pub const CUTOFF: u32 = 203;
    pub const REAL_PARAM: u32 = 300;
    pub const MASS_ROWS: u32 = 400;
    pub const THRUST_ROWS: u32 = 401; // + stage (0-based), three stages
    pub const MACH_ROWS: u32 = 404;
    pub const GRAVITY_MODEL: u32 = 405;
    pub const VEHICLE_FILE: u32 = 450;
    pub const MASS_TABLE: u32 = 1000;
    pub const STAGE_BASE: u32 = 2000;
    pub const STAGE_SCALARS: u32 = 90;
    pub const AERO_MACH: u32 = 3000;
    pub const AERO_COEF: u32 = 3100;
}

/// Real outputs: name, unit, description. Value reference 100 + index.
pub const OUTPUTS: [(&str, &str, &str); 39] = [
    ("altitude", "m", "Altitude above the equatorial radius"),
    ("speed", "m/s", "Earth-relative speed V"),
    ("mach", "1", "Mach number"),
    ("dynamic_pressure", "Pa", "Dynamic pressure"),
    ("mass", "kg", "Vehicle mass"),
    ("climb_angle", "rad", "Climb angle gamma (Fig. 5 'ga')"),
    // The 19 values the AttitudeController reads, in the order of its inputs (vr 106-124):
    // a master passes them to the controller as one consecutive block, as read.
    ("attitude.start.roll", "rad", "Start-frame roll phi, relation (13) (Fig. 7 'fi')"),
    ("attitude.start.yaw", "rad", "Start-frame yaw psi, relation (13) (Fig. 6 'ps')"),
    ("attitude.start.pitch", "rad", "Start-frame pitch theta, relation (13) (Fig. 5 'Te')"),
    ("attitude.geographic.roll", "rad", "Geographic roll phi_g, relation (19)"),
    ("attitude.geographic.yaw", "rad", "Geographic yaw (heading) psi_g, positive towards west, relation (19)"),
    ("attitude.geographic.pitch", "rad", "Geographic pitch theta_g above the horizon, relation (19)"),
    ("rates.p", "rad/s", "Roll rate p (inertial, body axes) (Fig. 7 'p')"),
    ("rates.q", "rad/s", "Body rate q about y (yaw channel)"),
    ("rates.r", "rad/s", "Body rate r about z (pitch channel)"),
    ("aero.alpha", "rad", "Incidence alpha, relation (24) (Fig. 5 'alfa')"),
    ("aero.beta", "rad", "Sideslip beta*, relation (24) (Fig. 6 'beta')"),
    ("actuator.delta_l", "1", "Equivalent roll RCS deflection delta_l (Fig. 7 'dl')"),
    ("actuator.delta_m", "rad", "Yaw-channel thrust deflection delta_m (Fig. 6 'dm')"),
    ("actuator.delta_n", "rad", "Pitch-channel thrust deflection delta_n (Fig. 5 'dn')"),
    ("orbit.eccentricity", "1", "Osculating eccentricity"),
    ("orbit.inclination", "rad", "Osculating inclination"),
    ("orbit.eccentric_anomaly", "rad", "Osculating eccentric anomaly (psi of relations 31-32)"),
    ("track_angle", "rad", "Track angle chi, positive from north towards west (Fig. 6 'hi')"),
    ("thrust", "N", "Main-engine thrust after the ambient-pressure correction"),
    // The others.
    ("aero.bank", "rad", "Aerodynamic bank angle mu, relation (24)"),
    ("orbit.semi_major_axis", "m", "Osculating semi-major axis"),
    ("orbit.perigee_altitude", "m", "Osculating perigee altitude above the equatorial radius"),
    ("orbit.apogee_altitude", "m", "Osculating apogee altitude above the equatorial radius (1e30 for an open orbit)"),
    ("latitude", "rad", "Geocentric latitude"),
    ("longitude", "rad", "Earth-fixed longitude"),
    ("propellant_remaining", "kg", "Propellant left in the stage the vehicle is on"),
    ("axial_acceleration", "m/s2", "Non-gravitational acceleration along the body axis"),
    ("position_eci.x", "m", "Inertial position, x"),
    ("position_eci.y", "m", "Inertial position, y"),
    ("position_eci.z", "m", "Inertial position, z (Earth's axis)"),
    ("velocity_eci.x", "m/s", "Inertial velocity, x"),
    ("velocity_eci.y", "m/s", "Inertial velocity, y"),
    ("velocity_eci.z", "m/s", "Inertial velocity, z"),
];

/// Columns of the mass table.
const MASS_COLUMNS: [(&str, &str, &str); 5] = [
    ("time", "s", "time since lift-off"),
    ("mass", "kg", "mass"),
    ("x_cg", "m", "centre of mass, distance from the nose"),
    ("roll_inertia", "kg.m2", "roll moment of inertia A"),
    ("transverse_inertia", "kg.m2", "transverse moment of inertia B = C"),
];

/// Scalars of each stage.
const STAGE_SCALARS: [(&str, &str, &str, f64, f64); 4] = [
    ("nozzle_exit_area", "m2", "nozzle exit area A_e (thrust loss p_a A_e)", 0.0, 100.0),
    ("nozzle_exit_x", "m", "nozzle exit, distance from the nose (thrust arm)", -1e3, 1e3),
    ("propellant", "kg", "loaded propellant", 0.0, 1e7),
    ("isp", "s", "vacuum specific impulse", 1.0, 1e4),
];

/// The plant FMU model.
#[derive(Clone, Debug)]
pub struct LauncherPlantFmu {
    resources: Option<PathBuf>,
    buffer: VehicleBuffer,
    /// The scalar Real parameters (value references 300-324, [`params::REAL_PARAM_ROWS`]).
    scalars: ScalarParams,
    gravity_model: i32,
    vehicle_file: String,
    /// The command inputs u_l, u_m, u_n (value references 200-202, in that order).
    commands: [f64; 3],
    cutoff_input: bool,
    plant: Option<Plant>,
    /// The Real outputs of the running plant ([`OUTPUTS`] order), refreshed whenever the
    /// plant changes (initialization, every step, a restored state): `fmi2GetReal` of an
    /// output is one array load. `None` before the plant exists.
    out: Option<[f64; OUTPUTS.len()]>,
    /// `stage` (vr 190) and `engine.is_cut_off` (191, `fmi2True`/`fmi2False`) as the layer's
    /// Integer and Boolean output blocks serve them, refreshed with `out` and served while
    /// `out` is (without a plant the getters answer).
    discrete_out: [i32; 2],
    /// Start time of the experiment (the plant's mission time is relative to lift-off at 0).
    time_s: f64,
    failure: Option<String>,
    /// Which plant `plant` is ([`next_plant_generation`], 0 while there is none): a restored
    /// state taken from this very plant keeps it (see `restore_state`).
    plant_generation: u64,
}

/// A number no other plant of this process has had (from 1).
fn next_plant_generation() -> u64 {
    static NEXT: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(1);
    NEXT.fetch_add(1, std::sync::atomic::Ordering::Relaxed)
}

/// What a plant FMU state holds (serialised as JSON).
#[derive(Clone, Serialize, Deserialize)]
pub struct Snapshot {
    vehicle: VehicleParams,
    real_params: Vec<f64>,
    gravity_model: i32,
    vehicle_file: String,
    commands: [f64; 3],
    cutoff_input: bool,
    time_s: f64,
    plant: Option<PlantSnapshot>,
    failure: Option<String>,
    /// The plant it was taken from; not serialised (0 after a deserialisation).
    #[serde(skip)]
    plant_generation: u64,
}

#[derive(Clone, Serialize, Deserialize)]
struct PlantSnapshot {
    time_s: f64,
    state: Vec<f64>,
    commands: [f64; 3],
    cut_off_at_s: Option<f64>,
}

fn gravity_from_index(i: i32) -> Option<GravityModel> {
    match i {
        0 => Some(GravityModel::None),
        1 => Some(GravityModel::PointMass),
        2 => Some(GravityModel::J2),
        _ => None,
    }
}




/// A cell of the vehicle tables (0-based indices).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Cell {
    Mass { row: usize, col: usize },
    Thrust { stage: usize, row: usize, col: usize },
    StageScalar { stage: usize, j: usize },
    Mach { row: usize },
    Coefficient { c: usize, row: usize },
}

impl Cell {
    /// The cell behind a value reference, if it is one.
    fn from_vr(r: u32) -> Option<Cell> {
        if (vr::MASS_TABLE..vr::MASS_TABLE + 5 * MAX_MASS_ROWS as u32).contains(&r) {
            let k = (r - vr::MASS_TABLE) as usize;
            return Some(Cell::Mass { row: k / 5, col: k % 5 });
        }
        if (vr::STAGE_BASE..vr::STAGE_BASE + 100 * MAX_STAGES as u32).contains(&r) {
            let k = (r - vr::STAGE_BASE) as usize;
            let (stage, j) = (k / 100, k % 100);
            if j < 2 * MAX_THRUST_ROWS {
                return Some(Cell::Thrust { stage, row: j / 2, col: j % 2 });
            }
            let j = j.checked_sub(vr::STAGE_SCALARS as usize)?;
            return (j < STAGE_SCALARS.len()).then_some(Cell::StageScalar { stage, j });
        }
        if (vr::AERO_MACH..vr::AERO_MACH + MAX_MACH_ROWS as u32).contains(&r) {
            return Some(Cell::Mach { row: (r - vr::AERO_MACH) as usize });
        }
        if (vr::AERO_COEF..vr::AERO_COEF + 16 * AERO_COEFFICIENTS.len() as u32).contains(&r) {
            let k = (r - vr::AERO_COEF) as usize;
            let (c, row) = (k / 16, k % 16);
            return (row < MAX_MACH_ROWS).then_some(Cell::Coefficient { c, row });
        }
        None
    }

    fn vr(self) -> u32 {
        match self {
            Cell::Mass { row, col } => vr::MASS_TABLE + (5 * row + col) as u32,
            Cell::Thrust { stage, row, col } => vr::STAGE_BASE + (100 * stage + 2 * row + col) as u32,
            Cell::StageScalar { stage, j } => vr::STAGE_BASE + (100 * stage) as u32 + vr::STAGE_SCALARS + j as u32,
            Cell::Mach { row } => vr::AERO_MACH + row as u32,
            Cell::Coefficient { c, row } => vr::AERO_COEF + (16 * c + row) as u32,
        }
    }

    /// Every cell, in value-reference order.
    fn all() -> impl Iterator<Item = Cell> {
        let mass = (0..MAX_MASS_ROWS).flat_map(|row| (0..5).map(move |col| Cell::Mass { row, col }));
        let stages = (0..MAX_STAGES).flat_map(|stage| {
            (0..MAX_THRUST_ROWS)
                .flat_map(move |row| (0..2).map(move |col| Cell::Thrust { stage, row, col }))
                .chain((0..STAGE_SCALARS.len()).map(move |j| Cell::StageScalar { stage, j }))
        });
        let mach = (0..MAX_MACH_ROWS).map(|row| Cell::Mach { row });
        let coef = (0..AERO_COEFFICIENTS.len()).flat_map(|c| (0..MAX_MACH_ROWS).map(move |row| Cell::Coefficient { c, row }));
        mass.chain(stages).chain(mach).chain(coef)
    }

    /// Name, unit, description and range.
    fn meta(self) -> (String, &'static str, String, f64, f64) {
        match self {
            Cell::Mass { row, col } => {
                let (n, unit, what) = MASS_COLUMNS[col];
                (format!("vehicle.mass_table[{}].{n}", row + 1), unit, format!("Mass table row {}: {what} (Fig. 2)", row + 1), -1e9, 1e9)
            }
            Cell::Thrust { stage, row, col } => {
                let (n, unit, what) = if col == 0 { ("time", "s", "time since lift-off") } else { ("thrust_vac", "N", "vacuum thrust (Fig. 3)") };
                (
                    format!("vehicle.stage[{}].thrust_table[{}].{n}", stage + 1, row + 1),
                    unit,
                    format!("Stage {} thrust table row {}: {what}", stage + 1, row + 1),
                    -1e9,
                    1e9,
                )
            }
            Cell::StageScalar { stage, j } => {
                let (n, unit, what, min, max) = STAGE_SCALARS[j];
                (format!("vehicle.stage[{}].{n}", stage + 1), unit, format!("Stage {}: {what}", stage + 1), min, max)
            }
            Cell::Mach { row } => {
                (format!("vehicle.aero.mach[{}]", row + 1), "1", format!("Aerodynamic tables: Mach breakpoint {}", row + 1), 0.0, 1e3)
            }
            Cell::Coefficient { c, row } => (
                format!("vehicle.aero.{}[{}]", AERO_COEFFICIENTS[c], row + 1),
                "1",
                format!("Relation (10) coefficient {} at Mach breakpoint {} (body axes, about the moment reference point)", AERO_COEFFICIENTS[c], row + 1),
                -1e9,
                1e9,
            ),
        }
    }
}

/// The FMI variable name for a path of [`VehicleParams::validate`]'s errors (0-based JSON
/// indices and field names) so that a rejected parameter is reported by the name the user
/// set it with. Paths without an FMI variable (stage names, events) are reported as fields
/// of the vehicle file.
pub fn fmi_name_of_vehicle_path(path: &str) -> String {
    fn split_index(s: &str) -> Option<(&str, usize, &str)> {
        let open = s.find('[')?;
        let close = s[open..].find(']')? + open;
        let i = s[open + 1..close].parse().ok()?;
        Some((&s[..open], i, &s[close + 1..]))
    }
    let field = |f: &str| -> Option<&'static str> {
        Some(match f {
            "t_s" => "time",
            "mass_kg" => "mass",
            "x_cg_from_nose_m" => "x_cg",
            "roll_inertia_kg_m2" => "roll_inertia",
            "transverse_inertia_kg_m2" => "transverse_inertia",
            "thrust_vac_n" => "thrust_vac",
            "nozzle_exit_area_m2" => "nozzle_exit_area",
            "nozzle_exit_from_nose_m" => "nozzle_exit_x",
            "propellant_kg" => "propellant",
            "isp_vac_s" => "isp",
            _ => return None,
        })
    };
    let mapped = (|| -> Option<String> {
        match path {
            "actuators.tau_roll_s" => return Some("actuator.tau_roll".into()),
            "actuators.tau_yaw_s" => return Some("actuator.tau_yaw".into()),
            "actuators.tau_pitch_s" => return Some("actuator.tau_pitch".into()),
            "actuators.roll_limit" => return Some("actuator.roll_limit".into()),
            "actuators.yaw_limit_rad" => return Some("actuator.yaw_limit".into()),
            "actuators.pitch_limit_rad" => return Some("actuator.pitch_limit".into()),
            "rcs.thrust_n" => return Some("rcs.thrust".into()),
            "rcs.arm_m" => return Some("rcs.arm".into()),
            "aero.reference_area_m2" => return Some("vehicle.aero.reference_area".into()),
            "aero.reference_length_m" => return Some("vehicle.aero.reference_length".into()),
            "aero.moment_reference_from_nose_m" => return Some("vehicle.aero.moment_reference_x".into()),
            "mass_table" => return Some("vehicle.mass_table.rows".into()),
            "aero.mach" => return Some("vehicle.aero.mach_rows".into()),
            _ => {}
        }
        if let Some(rest) = path.strip_prefix("mass_table") {
            let (_, i, f) = split_index(rest)?;
            return Some(format!("vehicle.mass_table[{}].{}", i + 1, field(f.strip_prefix('.')?)?));
        }
        if let Some(rest) = path.strip_prefix("stages") {
            let (_, k, tail) = split_index(rest)?;
            let tail = tail.strip_prefix('.')?;
            if let Some(t) = tail.strip_prefix("thrust_table") {
                if t.is_empty() {
                    return Some(format!("vehicle.stage[{}].thrust_table.rows", k + 1));
                }
                let (_, i, f) = split_index(t)?;
                return Some(format!("vehicle.stage[{}].thrust_table[{}].{}", k + 1, i + 1, field(f.strip_prefix('.')?)?));
            }
            return Some(format!("vehicle.stage[{}].{}", k + 1, field(tail)?));
        }
        if let Some(rest) = path.strip_prefix("aero.") {
            let (name, i, _) = split_index(rest)?;
            return Some(format!("vehicle.aero.{name}[{}]", i + 1));
        }
        None
    })();
    mapped.unwrap_or_else(|| format!("vehicle file field '{path}'"))
}

impl LauncherPlantFmu {
    /// The configuration the parameters describe (not validated).
    pub fn config(&self) -> PlantConfig {
        let p = &self.scalars;
        let mut vehicle = self.buffer.to_params();
        p.vehicle.apply(&mut vehicle);
        let mut formulation = p.formulation;
        formulation.gravity = gravity_from_index(self.gravity_model).unwrap_or_default();
        PlantConfig {
            vehicle,
            initial: p.initial,
            max_step_s: p.max_step_s,
            formulation,
            failure: p.failure,
            earth: EarthModel::reference(),
            general_initial: None,
        }
    }

    /// The running plant (after initialization).
    pub fn plant(&self) -> Option<&Plant> {
        self.plant.as_ref()
    }

    fn load_vehicle_file(&mut self, file: &str) -> Result<(), String> {
        let path = Path::new(file);
        let resolved = if path.is_absolute() {
            path.to_path_buf()
        } else {
            match &self.resources {
                Some(r) if r.join(path).exists() => r.join(path),
                _ => path.to_path_buf(),
            }
        };
        let v = VehicleParams::from_json_file(&resolved)
            .map_err(|e| format!("vehicle.file: cannot use '{}': {e}", resolved.display()))?;
        let buffer = VehicleBuffer::from_params(&v).map_err(|e| format!("vehicle.file: '{}': {e}", resolved.display()))?;
        self.buffer = buffer;
        self.scalars.vehicle = VehicleScalars::of(&v);
        Ok(())
    }

    fn output(&self, i: usize) -> f64 {
        // Before the plant exists (Initialization Mode: every output is an InitialUnknown,
        // and masters such as libcosim read them there to initialise the controller's
        // inputs) the outputs are those of the plant the current parameters start at
        // lift-off; NaN only if the parameters do not make a valid plant.
        let provisional;
        let plant = match &self.plant {
            Some(p) => p,
            None => {
                let config = self.config();
                if config.vehicle.validate().is_err() {
                    return f64::NAN;
                }
                match Plant::new(config) {
                    Ok(p) => {
                        provisional = p;
                        &provisional
                    }
                    Err(_) => return f64::NAN,
                }
            }
        };
        output_of(plant, i)
    }

    /// The command inputs.
    fn commands(&self) -> Commands {
        Commands { u_l: self.commands[0], u_m: self.commands[1], u_n: self.commands[2] }
    }

    /// Recomputes [`LauncherPlantFmu::out`] from the plant (after every change of it).
    fn refresh_out(&mut self) {
        // In place, value by value (building the array and moving it in costs a copy).
        match &self.plant {
            Some(plant) => {
                write_outputs(plant, self.out.get_or_insert([0.0; OUTPUTS.len()]));
                self.discrete_out = [plant.outputs().stage as i32, if plant.cut_off_time_s().is_some() { fmi2True } else { fmi2False }];
            }
            None => self.out = None,
        }
    }
}

/// The Real outputs of a plant in [`OUTPUTS`] order.
fn outputs_of(plant: &Plant) -> [f64; OUTPUTS.len()] {
    let mut out = [0.0; OUTPUTS.len()];
    write_outputs(plant, &mut out);
    out
}

/// Writes the Real outputs of a plant into `out` in [`OUTPUTS`] order.
#[inline]
fn write_outputs(plant: &Plant, out: &mut [f64; OUTPUTS.len()]) {
    let o = plant.outputs();
    let s = &o.state;
    out[0] = o.altitude_m;
    out[1] = s.speed_m_s;
    out[2] = o.mach;
    out[3] = o.dynamic_pressure_pa;
    out[4] = o.mass_kg;
    out[5] = s.climb_gamma_rad;
    out[6] = s.start.roll_phi_rad;
    out[7] = s.start.yaw_psi_rad;
    out[8] = s.start.pitch_theta_rad;
    out[9] = s.geographic.roll_phi_g_rad;
    out[10] = s.geographic.yaw_psi_g_rad;
    out[11] = s.geographic.pitch_theta_g_rad;
    out[12] = s.body_rate_rad_s.x;
    out[13] = s.body_rate_rad_s.y;
    out[14] = s.body_rate_rad_s.z;
    out[15] = s.aero.incidence_alpha_rad;
    out[16] = s.aero.sideslip_beta_rad;
    out[17] = s.deflections.roll;
    out[18] = s.deflections.yaw_m_rad;
    out[19] = s.deflections.pitch_n_rad;
    out[20] = o.orbit.eccentricity;
    out[21] = o.orbit.inclination_rad;
    out[22] = o.orbit.eccentric_anomaly_rad;
    out[23] = s.track_chi_rad;
    out[24] = o.thrust_n;
    out[25] = s.aero.bank_mu_rad;
    out[26] = o.orbit.semi_major_axis_m;
    out[27] = o.orbit.perigee_altitude_m;
    out[28] = o.orbit.apogee_altitude_m.min(1e30);
    out[29] = s.latitude_rad;
    out[30] = s.longitude_rad;
    out[31] = plant.propellant_remaining_kg();
    out[32] = o.axial_acceleration_m_s2;
    out[33] = o.position_eci_m.x;
    out[34] = o.position_eci_m.y;
    out[35] = o.position_eci_m.z;
    out[36] = o.velocity_eci_m_s.x;
    out[37] = o.velocity_eci_m_s.y;
    out[38] = o.velocity_eci_m_s.z;
}

/// Real output `i` ([`OUTPUTS`] order) of a plant (NaN beyond the table).
fn output_of(plant: &Plant, i: usize) -> f64 {
    outputs_of(plant).get(i).copied().unwrap_or(f64::NAN)
}

impl LauncherPlantFmu {
    /// The value of a table cell.
    fn cell_value(&self, c: Cell) -> f64 {
        let b = &self.buffer;
        match c {
            Cell::Mass { row, col } => {
                let m = &b.mass[row];
                [m.t_s, m.mass_kg, m.x_cg_from_nose_m, m.roll_inertia_kg_m2, m.transverse_inertia_kg_m2][col]
            }
            Cell::Thrust { stage, row, col } => {
                let p = &b.stages[stage].thrust[row];
                if col == 0 { p.t_s } else { p.thrust_vac_n }
            }
            Cell::StageScalar { stage, j } => {
                let s = &b.stages[stage];
                [s.nozzle_exit_area_m2, s.nozzle_exit_from_nose_m, s.propellant_kg, s.isp_vac_s][j]
            }
            Cell::Mach { row } => b.mach[row],
            Cell::Coefficient { c, row } => b.coefficients[c][row],
        }
    }

    /// The storage of a table cell.
    fn cell_mut(&mut self, c: Cell) -> &mut f64 {
        let b = &mut self.buffer;
        match c {
            Cell::Mass { row, col } => {
                let m = &mut b.mass[row];
                match col {
                    0 => &mut m.t_s,
                    1 => &mut m.mass_kg,
                    2 => &mut m.x_cg_from_nose_m,
                    3 => &mut m.roll_inertia_kg_m2,
                    _ => &mut m.transverse_inertia_kg_m2,
                }
            }
            Cell::Thrust { stage, row, col } => {
                let p = &mut b.stages[stage].thrust[row];
                if col == 0 { &mut p.t_s } else { &mut p.thrust_vac_n }
            }
            Cell::StageScalar { stage, j } => {
                let s = &mut b.stages[stage];
                match j {
                    0 => &mut s.nozzle_exit_area_m2,
                    1 => &mut s.nozzle_exit_from_nose_m,
                    2 => &mut s.propellant_kg,
                    _ => &mut s.isp_vac_s,
                }
            }
            Cell::Mach { row } => &mut b.mach[row],
            Cell::Coefficient { c, row } => &mut b.coefficients[c][row],
        }
    }

    fn snapshot(&self) -> Snapshot {
        let c = |u: &Commands| [u.u_l, u.u_m, u.u_n];
        Snapshot {
            vehicle: self.buffer.to_params(),
            real_params: REAL_PARAM_ROWS.iter().map(|r| (r.get)(self)).collect(),
            gravity_model: self.gravity_model,
            vehicle_file: self.vehicle_file.clone(),
            commands: self.commands,
            cutoff_input: self.cutoff_input,
            time_s: self.time_s,
            plant: self.plant.as_ref().map(|p| PlantSnapshot {
                time_s: p.time_s(),
                state: p.state_vector().iter().copied().collect(),
                commands: c(&p.commands()),
                cut_off_at_s: p.cut_off_time_s(),
            }),
            failure: self.failure.clone(),
            plant_generation: self.plant_generation,
        }
    }
}

impl FmiModel for LauncherPlantFmu {
    const MODEL_NAME: &'static str = "LauncherPlant";
    const MODEL_IDENTIFIER: &'static str = "LauncherPlant";
    const GUID: &'static str = "{5f1d3c8e-7a2b-4c61-9e0d-1b7f4a2c9d11}";
    const DESCRIPTION: &'static str = "6DOF three-stage micro-launcher plant (translational dynamics in the quasi-velocity frame over a rotating J2 Earth, body-frame rotation, start-frame and geographic Euler angles, aerodynamic angles, polynomial aerodynamics, TVC and roll RCS with first-order actuators)";

    fn variables() -> Vec<Variable> {
        let reference = VehicleParams::reference();
        let buffer = VehicleBuffer::from_params(&reference).expect("the reference vehicle fits the FMU tables");
        let defaults = Self::fresh(None);
        let mut v = Vec::with_capacity(700);
        v.push(Variable::real("time", vr::TIME).independent().unit("s").description("Mission time since lift-off"));
        for (i, (name, unit, desc)) in OUTPUTS.iter().enumerate() {
            let mut var = Variable::real(*name, vr::OUTPUT + i as u32).output(&[]).description(*desc);
            if *unit != "1" {
                var = var.unit(unit);
            }
            v.push(var);
        }
        v.push(Variable::integer("stage", vr::STAGE).output(&[]).description("Stage the vehicle is on (1, 2, 3)"));
        v.push(Variable::boolean("engine.is_cut_off", vr::IS_CUT_OFF).output(&[]).description("The main engine has been cut off"));
        v.push(Variable::real("command.u_l", vr::U_L).input().start_real(0.0).description("Roll command u_l, relation (27)/(29)"));
        v.push(Variable::real("command.u_m", vr::U_M).input().start_real(0.0).unit("rad").description("Yaw-channel command u_m (drives delta_m)"));
        v.push(Variable::real("command.u_n", vr::U_N).input().start_real(0.0).unit("rad").description("Pitch-channel command u_n (drives delta_n)"));
        v.push(Variable::boolean("engine.cutoff", vr::CUTOFF).input().start_boolean(false).description("Cut the main engine off (irreversible) at the start of the next step"));
        v.extend(REAL_PARAM_ROWS.iter().map(|r| r.variable(&defaults)));
        v.push(
            Variable::integer("vehicle.mass_table.rows", vr::MASS_ROWS)
                .parameter()
                .start_integer(buffer.mass_rows as i32)
                .min(1.0)
                .max(MAX_MASS_ROWS as f64)
                .description("Rows of the mass table in use"),
        );
        for k in 0..MAX_STAGES {
            v.push(
                Variable::integer(format!("vehicle.stage[{}].thrust_table.rows", k + 1), vr::THRUST_ROWS + k as u32)
                    .parameter()
                    .start_integer(buffer.stages[k].thrust_rows as i32)
                    .min(0.0)
                    .max(MAX_THRUST_ROWS as f64)
                    .description(format!("Rows of the stage-{} vacuum thrust table in use", k + 1)),
            );
        }
        v.push(
            Variable::integer("vehicle.aero.mach_rows", vr::MACH_ROWS)
                .parameter()
                .start_integer(buffer.mach_rows as i32)
                .min(1.0)
                .max(MAX_MACH_ROWS as f64)
                .description("Mach breakpoints of the aerodynamic tables in use"),
        );
        v.push(
            Variable::integer("integration.gravity_model", vr::GRAVITY_MODEL)
                .parameter()
                .start_integer(2)
                .min(0.0)
                .max(2.0)
                .description("Gravitation: 0 none, 1 point mass, 2 point mass + J2 (the paper's)"),
        );
        v.push(
            Variable::string("vehicle.file", vr::VEHICLE_FILE)
                .parameter()
                .start_string("")
                .description("Vehicle JSON file (relative paths are looked up in the FMU's resources/ first); applied when set, cells set afterwards override it; empty: the built-in reference vehicle (resources/reference_vehicle.json)"),
        );
        let mut probe = LauncherPlantFmu::fresh(None);
        probe.buffer = buffer;
        for c in Cell::all() {
            let (name, unit, desc, min, max) = c.meta();
            let mut var = Variable::real(name, c.vr()).parameter().start_real(probe.cell_value(c)).min(min).max(max).description(desc);
            if unit != "1" {
                var = var.unit(unit);
            }
            v.push(var);
        }
        v
    }

    fn default_experiment() -> DefaultExperiment {
        DefaultExperiment { start_time: 0.0, stop_time: 700.0, step_size: microlauncher::timing::REFERENCE_STEP_S, tolerance: None }
    }

    fn log_categories() -> &'static [(&'static str, &'static str)] {
        &[("logEvents", "Stage events, cut-off and flight failures"), ("logStep", "Every communication step (verbose)")]
    }

    fn instantiate(ctx: &InstantiateContext) -> Result<Self, ModelError> {
        Ok(LauncherPlantFmu::fresh(ctx.resource_location.clone()))
    }

    const REAL_OUTPUT_BLOCK_FIRST: u32 = vr::OUTPUT;
    const REAL_OUTPUT_BLOCK_LEN: usize = OUTPUTS.len();
    #[inline]
    fn real_output_block(&self) -> Option<&[f64]> {
        self.out.as_ref().map(|o| o.as_slice())
    }
    const INTEGER_OUTPUT_BLOCK_FIRST: u32 = vr::STAGE;
    const INTEGER_OUTPUT_BLOCK_LEN: usize = 1;
    #[inline]
    fn integer_output_block(&self) -> &[i32] {
        if self.out.is_some() { &self.discrete_out[..1] } else { &[] }
    }
    const BOOLEAN_OUTPUT_BLOCK_FIRST: u32 = vr::IS_CUT_OFF;
    const BOOLEAN_OUTPUT_BLOCK_LEN: usize = 1;
    #[inline]
    fn boolean_output_block(&self) -> &[i32] {
        if self.out.is_some() { &self.discrete_out[1..] } else { &[] }
    }
    const REAL_INPUT_BLOCK_FIRST: u32 = vr::U_L;
    const REAL_INPUT_BLOCK_LEN: usize = 3;
    #[inline]
    fn real_input_block(&mut self) -> &mut [f64] {
        &mut self.commands
    }

    #[inline]
    fn get_real(&self, r: u32) -> Result<f64, ModelError> {
        // The coupling path: an output of the running plant.
        if let Some(out) = &self.out {
            if let Some(v) = out.get(r.wrapping_sub(vr::OUTPUT) as usize) {
                return Ok(*v);
            }
        }
        self.get_real_other(r)
    }

    #[inline]
    fn set_real(&mut self, r: u32, value: f64) -> Result<(), ModelError> {
        // The coupling path: the commands (the layer has refused non-finite values).
        match r {
            vr::U_L => self.commands[0] = check_range("command.u_l", value, f64::MIN, f64::MAX)?,
            vr::U_M => self.commands[1] = check_range("command.u_m", value, f64::MIN, f64::MAX)?,
            vr::U_N => self.commands[2] = check_range("command.u_n", value, f64::MIN, f64::MAX)?,
            _ => return self.set_real_other(r, value),
        }
        Ok(())
    }

    #[inline]
    fn get_integer(&self, r: u32) -> Result<i32, ModelError> {
        match r {
            vr::STAGE => Ok(self.plant.as_ref().map_or(1, |p| p.outputs().stage as i32)),
            _ => self.get_integer_other(r),
        }
    }

    fn set_integer(&mut self, r: u32, value: i32) -> Result<(), ModelError> {
        let in_range = |name: &str, v: i32, lo: i32, hi: i32| {
            if (lo..=hi).contains(&v) {
                Ok::<usize, String>(v as usize)
            } else {
                Err(format!("{name}: {v} is outside its range [{lo}, {hi}]"))
            }
        };
        match r {
            vr::MASS_ROWS => self.buffer.mass_rows = in_range("vehicle.mass_table.rows", value, 1, MAX_MASS_ROWS as i32)?,
            vr::MACH_ROWS => self.buffer.mach_rows = in_range("vehicle.aero.mach_rows", value, 1, MAX_MACH_ROWS as i32)?,
            vr::GRAVITY_MODEL => self.gravity_model = in_range("integration.gravity_model", value, 0, 2)? as i32,
            _ if (vr::THRUST_ROWS..vr::THRUST_ROWS + MAX_STAGES as u32).contains(&r) => {
                let k = (r - vr::THRUST_ROWS) as usize;
                self.buffer.stages[k].thrust_rows =
                    in_range(&format!("vehicle.stage[{}].thrust_table.rows", k + 1), value, 0, MAX_THRUST_ROWS as i32)?;
            }
            _ => return Err(format!("Integer variable {r} cannot be set").into()),
        }
        Ok(())
    }

    #[inline]
    fn get_boolean(&self, r: u32) -> Result<bool, ModelError> {
        match r {
            vr::CUTOFF => Ok(self.cutoff_input),
            vr::IS_CUT_OFF => Ok(self.plant.as_ref().is_some_and(|p| p.cut_off_time_s().is_some())),
            _ => Err(format!("no Boolean variable {r}").into()),
        }
    }

    #[inline]
    fn set_boolean(&mut self, r: u32, value: bool) -> Result<(), ModelError> {
        match r {
            vr::CUTOFF => {
                self.cutoff_input = value;
                Ok(())
            }
            _ => Err(format!("Boolean variable {r} cannot be set").into()),
        }
    }

    fn get_string(&self, r: u32) -> Result<&str, ModelError> {
        match r {
            vr::VEHICLE_FILE => Ok(&self.vehicle_file),
            _ => Err(format!("no String variable {r}").into()),
        }
    }

    fn set_string(&mut self, r: u32, value: &str) -> Result<(), ModelError> {
        match r {
            vr::VEHICLE_FILE => {
                if !value.is_empty() {
                    self.load_vehicle_file(value)?;
                }
                self.vehicle_file = value.to_string();
                Ok(())
            }
            _ => Err(format!("String variable {r} cannot be set").into()),
        }
    }

    fn enter_initialization(&mut self, start_time: f64, _stop_time: Option<f64>, _log: &mut Logger) -> Result<(), ModelError> {
        if start_time != 0.0 {
            return Err(format!("start time must be 0 (lift-off), got {start_time} s").into());
        }
        self.time_s = start_time;
        Ok(())
    }

    fn exit_initialization(&mut self, log: &mut Logger) -> Result<(), ModelError> {
        let config = self.config();
        config.vehicle.validate().map_err(|e| format!("{}: {}", fmi_name_of_vehicle_path(&e.path), e.reason))?;
        let mut plant = Plant::new(config)?;
        plant.set_commands(self.commands());
        log.log("logEvents", &format!("lift-off: mass {:.1} kg, thrust {:.0} N", plant.outputs().mass_kg, plant.outputs().thrust_n));
        self.plant = Some(plant);
        self.plant_generation = next_plant_generation();
        self.refresh_out();
        self.failure = None;
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64, log: &mut Logger) -> StepOutcome {
        let outcome = self.step_plant(t, h, log);
        self.refresh_out();
        outcome
    }

    // Kept as the struct in memory (fmi2GetFMUstate/fmi2SetFMUstate cost a copy of it,
    // not a JSON round trip); JSON when serialized, the same bytes as before.
    crate::fmi_state_as_json!(Snapshot, "a LauncherPlant");

    fn load_state(&mut self, state: &Snapshot) -> Result<(), ModelError> {
        self.restore_state(state)?;
        self.refresh_out();
        Ok(())
    }
}

impl LauncherPlantFmu {
    /// [`FmiModel::do_step`] before the outputs are refreshed.
    fn step_plant(&mut self, t: f64, h: f64, log: &mut Logger) -> StepOutcome {
        let commands = self.commands();
        let Some(plant) = self.plant.as_mut() else {
            return StepOutcome::Error("the plant is not initialised".into());
        };
        if self.cutoff_input && plant.cut_off_time_s().is_none() {
            plant.cut_off_engine();
            // Formatted only when delivered: stepping allocates nothing (tests/alloc_free_stepping.rs).
            if log.enabled("logEvents") {
                log.log("logEvents", &format!("main-engine cut-off at t = {t:.3} s"));
            }
        }
        plant.set_commands(commands);
        let stage_before = plant.outputs().stage;
        match plant.step(h) {
            Ok(()) => {
                self.time_s = t + h;
                let stage = plant.outputs().stage;
                if stage != stage_before && log.enabled("logEvents") {
                    log.log("logEvents", &format!("t = {:.3} s: now on stage {stage}", self.time_s));
                }
                if log.enabled("logStep") {
                    let o = plant.outputs();
                    log.log("logStep", &format!("t = {:.3} s, altitude {:.1} m, speed {:.2} m/s", self.time_s, o.altitude_m, o.state.speed_m_s));
                }
                StepOutcome::Ok
            }
            Err(failure) => {
                let message = format!("flight failure: {failure} (step from t = {t} s; outputs stay at t = {t} s)");
                self.failure = Some(message.clone());
                StepOutcome::Discard(message)
            }
        }
    }

    /// [`FmiModel::load_state`] before the outputs are refreshed.
    fn restore_state(&mut self, s: &Snapshot) -> Result<(), String> {
        if s.real_params.len() != REAL_PARAM_ROWS.len() {
            return Err("LauncherPlant state of another version".into());
        }
        // Every field named (a field added later must say what a restore does with it); no
        // `..Self::fresh()`, which would build the reference vehicle twice for nothing.
        let mut model = LauncherPlantFmu {
            resources: self.resources.clone(),
            buffer: VehicleBuffer::from_params(&s.vehicle).map_err(|e| e.to_string())?,
            scalars: self.scalars,
            gravity_model: s.gravity_model,
            vehicle_file: s.vehicle_file.clone(),
            commands: s.commands,
            cutoff_input: s.cutoff_input,
            plant: None,
            out: None,
            discrete_out: [1, fmi2False],
            time_s: s.time_s,
            failure: s.failure.clone(),
            plant_generation: 0,
        };
        for (row, v) in REAL_PARAM_ROWS.iter().zip(&s.real_params) {
            (row.set)(&mut model, *v);
        }
        if let Some(p) = &s.plant {
            if p.state.len() != STATE_LEN {
                return Err("LauncherPlant state of another version".into());
            }
            // A plant is its configuration plus time, state, commands and cut-off (its
            // frames, tables and pieces are made from the configuration alone, which does
            // not change once it runs): a state taken from the running plant itself (a
            // master rolling its instance back) keeps it and restores only those four, the
            // same plant bit for bit as a new one; any other state (deserialised, or from
            // before a reset) gets a new plant (`Plant::new` costs about 45 us;
            // tests/python/test_fmu_state.py compares the two).
            let keep = s.plant_generation != 0 && s.plant_generation == self.plant_generation && self.plant.is_some();
            let mut plant = if keep {
                debug_assert!(self.plant.as_ref().is_some_and(|running| running.config() == &model.config()));
                model.plant_generation = self.plant_generation;
                self.plant.take().expect("checked above")
            } else {
                model.plant_generation = next_plant_generation();
                Plant::new(model.config())?
            };
            let state = StateVector::from_iterator(p.state.iter().copied());
            plant.restore(p.time_s, state, Commands { u_l: p.commands[0], u_m: p.commands[1], u_n: p.commands[2] }, p.cut_off_at_s);
            model.plant = Some(plant);
        }
        *self = model;
        Ok(())
    }
}

impl LauncherPlantFmu {
    fn fresh(resources: Option<PathBuf>) -> Self {
        LauncherPlantFmu {
            resources,
            buffer: VehicleBuffer::from_params(&VehicleParams::reference()).expect("reference vehicle fits"),
            scalars: ScalarParams::of(&PlantConfig::reference()),
            gravity_model: 2,
            vehicle_file: String::new(),
            commands: [0.0; 3],
            cutoff_input: false,
            plant: None,
            out: None,
            discrete_out: [1, fmi2False],
            time_s: 0.0,
            failure: None,
            plant_generation: 0,
        }
    }
}

impl LauncherPlantFmu {
    /// `fmi2GetReal` of everything but a running plant's outputs.
    #[inline(never)]
    fn get_real_other(&self, r: u32) -> Result<f64, ModelError> {
        if r == vr::TIME {
            return Ok(self.time_s);
        }
        if (vr::OUTPUT..vr::OUTPUT + OUTPUTS.len() as u32).contains(&r) {
            return Ok(self.output((r - vr::OUTPUT) as usize));
        }

        match r {
            vr::U_L => return Ok(self.commands[0]),
            vr::U_M => return Ok(self.commands[1]),
            vr::U_N => return Ok(self.commands[2]),
            _ => {}
        }
        if let Some(row) = params::row(r) {
            return Ok((row.get)(self));
        }
        Cell::from_vr(r).map(|c| self.cell_value(c)).ok_or_else(|| format!("no Real variable {r}").into())
    }

    /// `fmi2SetReal` of everything but the commands.
    #[inline(never)]
    fn set_real_other(&mut self, r: u32, value: f64) -> Result<(), ModelError> {
        if let Some(row) = params::row(r) {
            return Ok(row.set_checked(self, value)?);
        }
        match Cell::from_vr(r) {
            Some(c) => {
                let (name, _, _, min, max) = c.meta();
                *self.cell_mut(c) = check_range(&name, value, min, max)?;
                Ok(())
            }
            None => Err(format!("Real variable {r} cannot be set").into()),
        }
    }

    #[inline(never)]
    fn get_integer_other(&self, r: u32) -> Result<i32, ModelError> {
        match r {
            vr::STAGE => Ok(self.plant.as_ref().map_or(1, |p| p.outputs().stage as i32)),
            vr::MASS_ROWS => Ok(self.buffer.mass_rows as i32),
            vr::MACH_ROWS => Ok(self.buffer.mach_rows as i32),
            vr::GRAVITY_MODEL => Ok(self.gravity_model),
            _ if (vr::THRUST_ROWS..vr::THRUST_ROWS + MAX_STAGES as u32).contains(&r) => {
                Ok(self.buffer.stages[(r - vr::THRUST_ROWS) as usize].thrust_rows as i32)
            }
            _ => Err(format!("no Integer variable {r}").into()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::fmi_name_of_vehicle_path as name;

    use fmi2_export::logging::LogSink;
    use fmi2_export::{FmiModel, Logger, StepOutcome};

    /// A log sink without a master callback, for a [`Logger`] of the model's calls.
    fn quiet_sink() -> LogSink {
        LogSink::without_logger("test", &[])
    }

    /// The model of a fresh instance taken through initialization (start time 0).
    fn initialised_model(log: &mut Logger) -> super::LauncherPlantFmu {
        let mut m = super::LauncherPlantFmu::fresh(None);
        m.enter_initialization(0.0, None, log).unwrap();
        m.exit_initialization(log).unwrap();
        m
    }

    /// Every Real output's value is the plant quantity its name says: the block
    /// (`write_outputs`, by index) against a lookup by name written separately here, after
    /// 4 s of commanded flight (the table's order is the value references' order, and the
    /// block was reordered once).
    #[test]
    fn every_real_output_carries_the_quantity_of_its_name() {
        let sink = quiet_sink();
        let mut log = Logger::new(&sink);
        let mut m = initialised_model(&mut log);
        // Open loop: these commands tumble the vehicle at 4.6 s.
        m.commands = [0.01, -0.002, 0.003];
        for k in 0..200 {
            let o = m.do_step(k as f64 * 0.02, 0.02, &mut log);
            assert!(matches!(o, StepOutcome::Ok), "step {k}: {:?}", m.failure);
        }
        let plant = m.plant.as_ref().unwrap();
        let o = plant.outputs();
        let s = &o.state;
        let by_name = |name: &str| -> f64 {
            match name {
                "altitude" => o.altitude_m,
                "speed" => s.speed_m_s,
                "mach" => o.mach,
                "dynamic_pressure" => o.dynamic_pressure_pa,
                "mass" => o.mass_kg,
                "thrust" => o.thrust_n,
                "climb_angle" => s.climb_gamma_rad,
                "track_angle" => s.track_chi_rad,
                "attitude.start.roll" => s.start.roll_phi_rad,
                "attitude.start.yaw" => s.start.yaw_psi_rad,
                "attitude.start.pitch" => s.start.pitch_theta_rad,
                "attitude.geographic.roll" => s.geographic.roll_phi_g_rad,
                "attitude.geographic.yaw" => s.geographic.yaw_psi_g_rad,
                "attitude.geographic.pitch" => s.geographic.pitch_theta_g_rad,
                "aero.alpha" => s.aero.incidence_alpha_rad,
                "aero.beta" => s.aero.sideslip_beta_rad,
                "aero.bank" => s.aero.bank_mu_rad,
                "rates.p" => s.body_rate_rad_s.x,
                "rates.q" => s.body_rate_rad_s.y,
                "rates.r" => s.body_rate_rad_s.z,
                "actuator.delta_l" => s.deflections.roll,
                "actuator.delta_m" => s.deflections.yaw_m_rad,
                "actuator.delta_n" => s.deflections.pitch_n_rad,
                "orbit.semi_major_axis" => o.orbit.semi_major_axis_m,
                "orbit.eccentricity" => o.orbit.eccentricity,
                "orbit.inclination" => o.orbit.inclination_rad,
                "orbit.perigee_altitude" => o.orbit.perigee_altitude_m,
                "orbit.apogee_altitude" => o.orbit.apogee_altitude_m.min(1e30),
                "orbit.eccentric_anomaly" => o.orbit.eccentric_anomaly_rad,
                "latitude" => s.latitude_rad,
                "longitude" => s.longitude_rad,
                "propellant_remaining" => plant.propellant_remaining_kg(),
                "axial_acceleration" => o.axial_acceleration_m_s2,
                "position_eci.x" => o.position_eci_m.x,
                "position_eci.y" => o.position_eci_m.y,
                "position_eci.z" => o.position_eci_m.z,
                "velocity_eci.x" => o.velocity_eci_m_s.x,
                "velocity_eci.y" => o.velocity_eci_m_s.y,
                "velocity_eci.z" => o.velocity_eci_m_s.z,
                other => panic!("no quantity for the output {other}"),
            }
        };
        let block = m.out.unwrap();
        let mut distinct = std::collections::BTreeSet::new();
        for (i, (name, _, _)) in super::OUTPUTS.iter().enumerate() {
            assert_eq!(block[i].to_bits(), by_name(name).to_bits(), "output {i} {name}");
            assert_eq!(m.get_real(super::vr::OUTPUT + i as u32).unwrap().to_bits(), block[i].to_bits(), "{name}");
            distinct.insert(block[i].to_bits());
        }
        assert!(distinct.len() >= 36, "the values tell the outputs apart ({} distinct)", distinct.len());
    }

    /// fmi2SetFMUstate of a state taken from the running plant keeps that plant (the same
    /// tables in memory); a deserialised state gets a new plant; both continue bit for bit.
    #[test]
    fn a_state_of_the_running_plant_keeps_it_and_a_deserialised_one_gets_a_new_one() {
        let sink = quiet_sink();
        let mut log = Logger::new(&sink);
        let mut m = initialised_model(&mut log);
        let step = |m: &mut super::LauncherPlantFmu, log: &mut Logger, k: usize| {
            assert!(matches!(m.do_step(k as f64 * 0.01, 0.01, log), StepOutcome::Ok));
        };
        for k in 0..50 {
            step(&mut m, &mut log, k);
        }
        let tables = |m: &super::LauncherPlantFmu| m.plant.as_ref().unwrap().config().vehicle.mass_table.as_ptr();
        let (first_tables, first_generation) = (tables(&m), m.plant_generation);
        let saved = m.save_state();
        for k in 50..80 {
            step(&mut m, &mut log, k);
        }
        let after = m.out.unwrap();

        m.load_state(&saved).unwrap();
        assert_eq!((tables(&m), m.plant_generation), (first_tables, first_generation), "the running plant was not kept");
        for k in 50..80 {
            step(&mut m, &mut log, k);
        }
        assert_eq!(m.out.unwrap().map(f64::to_bits), after.map(f64::to_bits));

        let mut bytes = Vec::new();
        super::LauncherPlantFmu::encode_state(&saved, &mut bytes);
        let decoded = super::LauncherPlantFmu::decode_state(&bytes).unwrap();
        m.load_state(&decoded).unwrap();
        assert_ne!(m.plant_generation, first_generation, "a deserialised state must not keep the plant");
        for k in 50..80 {
            step(&mut m, &mut log, k);
        }
        assert_eq!(m.out.unwrap().map(f64::to_bits), after.map(f64::to_bits));
    }

    #[test]
    fn vehicle_error_paths_become_fmi_variable_names() {
        assert_eq!(name("mass_table[1].t_s"), "vehicle.mass_table[2].time");
        assert_eq!(name("mass_table[0].transverse_inertia_kg_m2"), "vehicle.mass_table[1].transverse_inertia");
        assert_eq!(name("stages[2].thrust_table[1].thrust_vac_n"), "vehicle.stage[3].thrust_table[2].thrust_vac");
        assert_eq!(name("stages[1].thrust_table"), "vehicle.stage[2].thrust_table.rows");
        assert_eq!(name("stages[1].propellant_kg"), "vehicle.stage[2].propellant");
        assert_eq!(name("aero.b1[3]"), "vehicle.aero.b1[4]");
        assert_eq!(name("aero.mach[0]"), "vehicle.aero.mach[1]");
        assert_eq!(name("actuators.tau_pitch_s"), "actuator.tau_pitch");
        assert_eq!(name("events[2].kind"), "vehicle file field 'events[2].kind'");
    }

    /// The hand-written map stays in step with the vehicle's fields and the FMU's variable
    /// table: every leaf of the reference vehicle's JSON (and every table's row count) maps
    /// to a declared FMI variable, except the fields that have none (names, events, the
    /// payload mass, which the mass table already contains), which are reported as fields of
    /// the vehicle file. A renamed field or variable fails here.
    #[test]
    fn every_vehicle_field_maps_to_a_declared_variable_or_to_the_file() {
        use fmi2_export::FmiModel;
        fn leaves(v: &serde_json::Value, path: String, out: &mut Vec<String>) {
            match v {
                serde_json::Value::Object(m) => {
                    for (k, x) in m {
                        leaves(x, if path.is_empty() { k.clone() } else { format!("{path}.{k}") }, out);
                    }
                }
                serde_json::Value::Array(a) => {
                    for (i, x) in a.iter().enumerate() {
                        leaves(x, format!("{path}[{i}]"), out);
                    }
                }
                _ => out.push(path),
            }
        }
        let json = serde_json::to_value(microlauncher::vehicle::VehicleParams::reference()).unwrap();
        let mut paths = Vec::new();
        leaves(&json, String::new(), &mut paths);
        paths.extend(["mass_table".to_string(), "aero.mach".to_string(), "stages[0].thrust_table".to_string()]);
        assert!(paths.len() > 250, "{} paths", paths.len());
        let declared: std::collections::HashSet<String> =
            super::LauncherPlantFmu::variables().into_iter().map(|v| v.name.to_string()).collect();
        let file_only = |p: &str| p == "name" || p == "payload_kg" || p.starts_with("events[") || p.ends_with(".name");
        for p in &paths {
            let n = name(p);
            if file_only(p) {
                assert_eq!(n, format!("vehicle file field '{p}'"), "{p}");
            } else {
                assert!(declared.contains(&n), "{p} maps to {n}, which the FMU does not declare");
            }
        }
    }
}
