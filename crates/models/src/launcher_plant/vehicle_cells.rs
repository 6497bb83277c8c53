//! The LauncherPlant's vehicle-table parameters: the cells of the mass, thrust, Mach and
//! coefficient tables and the stage scalars ([`Cell`]: value reference, name, range, the
//! field in the [`crate::vehicle_buffer::VehicleBuffer`]), and the FMI name of a vehicle
//! validation path.

use super::*;
use crate::vehicle_buffer::StageBuffer;
use microlauncher::vehicle::tables::{MassPoint, ThrustPoint};

/// One column of a vehicle table: its name, unit, description, range and the field of the
/// row it reads and writes.
pub(super) struct Column<T> {
    pub(super) name: &'static str,
    pub(super) unit: &'static str,
    pub(super) what: &'static str,
    pub(super) min: f64,
    pub(super) max: f64,
    pub(super) get: fn(&T) -> f64,
    pub(super) set: fn(&mut T, f64),
}

/// Columns of the mass table (value reference `MASS_TABLE + 5 row + column`).
pub(super) const MASS_COLUMNS: [Column<MassPoint>; 5] = [
    Column {
        name: "time",
        unit: "s",
        what: "time since lift-off",
        min: -1e9,
        max: 1e9,
        get: |m| m.t_s,
        set: |m, v| m.t_s = v,
    },
    Column {
        name: "mass",
        unit: "kg",
        what: "mass",
        min: -1e9,
        max: 1e9,
        get: |m| m.mass_kg,
        set: |m, v| m.mass_kg = v,
    },
    Column {
        name: "x_cg",
        unit: "m",
        what: "centre of mass, distance from the nose",
        min: -1e9,
        max: 1e9,
        get: |m| m.x_cg_from_nose_m,
        set: |m, v| m.x_cg_from_nose_m = v,
    },
    Column {
        name: "roll_inertia",
        unit: "kg.m2",
        what: "roll moment of inertia A",
        min: -1e9,
        max: 1e9,
        get: |m| m.roll_inertia_kg_m2,
        set: |m, v| m.roll_inertia_kg_m2 = v,
    },
    Column {
        name: "transverse_inertia",
        unit: "kg.m2",
        what: "transverse moment of inertia B = C",
        min: -1e9,
        max: 1e9,
        get: |m| m.transverse_inertia_kg_m2,
        set: |m, v| m.transverse_inertia_kg_m2 = v,
    },
];

/// Columns of each stage's thrust table (value reference `+ 2 row + column`).
pub(super) const THRUST_COLUMNS: [Column<ThrustPoint>; 2] = [
    Column {
        name: "time",
        unit: "s",
        what: "time since lift-off",
        min: -1e9,
        max: 1e9,
        get: |p| p.t_s,
        set: |p, v| p.t_s = v,
    },
    Column {
        name: "thrust_vac",
        unit: "N",
        what: "vacuum thrust (Fig. 3)",
        min: -1e9,
        max: 1e9,
        get: |p| p.thrust_vac_n,
        set: |p, v| p.thrust_vac_n = v,
    },
];

/// Scalars of each stage (value reference `+ STAGE_SCALARS + j`).
pub(super) const STAGE_SCALARS: [Column<StageBuffer>; 4] = [
    Column {
        name: "nozzle_exit_area",
        unit: "m2",
        what: "nozzle exit area A_e (thrust loss p_a A_e)",
        min: 0.0,
        max: 100.0,
        get: |s| s.nozzle_exit_area_m2,
        set: |s, v| s.nozzle_exit_area_m2 = v,
    },
    Column {
        name: "nozzle_exit_x",
        unit: "m",
        what: "nozzle exit, distance from the nose (thrust arm)",
        min: -1e3,
        max: 1e3,
        get: |s| s.nozzle_exit_from_nose_m,
        set: |s, v| s.nozzle_exit_from_nose_m = v,
    },
    Column {
        name: "propellant",
        unit: "kg",
        what: "loaded propellant",
        min: 0.0,
        max: 1e7,
        get: |s| s.propellant_kg,
        set: |s, v| s.propellant_kg = v,
    },
    Column {
        name: "isp",
        unit: "s",
        what: "vacuum specific impulse",
        min: 1.0,
        max: 1e4,
        get: |s| s.isp_vac_s,
        set: |s, v| s.isp_vac_s = v,
    },
];

/// A cell of the vehicle tables (0-based indices).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Cell {
    Mass { row: usize, col: usize },
    Thrust { stage: usize, row: usize, col: usize },
    StageScalar { stage: usize, j: usize },
    Mach { row: usize },
    Coefficient { c: usize, row: usize },
}

impl Cell {
    /// The cell behind a value reference, if it is one.
    pub(super) fn from_vr(r: u32) -> Option<Cell> {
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

    pub(super) fn vr(self) -> u32 {
        match self {
            Cell::Mass { row, col } => vr::MASS_TABLE + (5 * row + col) as u32,
            Cell::Thrust { stage, row, col } => vr::STAGE_BASE + (100 * stage + 2 * row + col) as u32,
            Cell::StageScalar { stage, j } => vr::STAGE_BASE + (100 * stage) as u32 + vr::STAGE_SCALARS + j as u32,
            Cell::Mach { row } => vr::AERO_MACH + row as u32,
            Cell::Coefficient { c, row } => vr::AERO_COEF + (16 * c + row) as u32,
        }
    }

    /// Every cell, in value-reference order.
    pub(super) fn all() -> impl Iterator<Item = Cell> {
        let mass = (0..MAX_MASS_ROWS).flat_map(|row| (0..5).map(move |col| Cell::Mass { row, col }));
        let stages = (0..MAX_STAGES).flat_map(|stage| {
            (0..MAX_THRUST_ROWS)
                .flat_map(move |row| (0..2).map(move |col| Cell::Thrust { stage, row, col }))
                .chain((0..STAGE_SCALARS.len()).map(move |j| Cell::StageScalar { stage, j }))
        });
        let mach = (0..MAX_MACH_ROWS).map(|row| Cell::Mach { row });
        let coef =
            (0..AERO_COEFFICIENTS.len()).flat_map(|c| (0..MAX_MACH_ROWS).map(move |row| Cell::Coefficient { c, row }));
        mass.chain(stages).chain(mach).chain(coef)
    }

    /// Name, unit, description and range.
    pub(super) fn meta(self) -> (String, &'static str, String, f64, f64) {
        match self {
            Cell::Mass { row, col } => {
                let c = &MASS_COLUMNS[col];
                (
                    format!("vehicle.mass_table[{}].{}", row + 1, c.name),
                    c.unit,
                    format!("Mass table row {}: {} (Fig. 2)", row + 1, c.what),
                    c.min,
                    c.max,
                )
            }
            Cell::Thrust { stage, row, col } => {
                let c = &THRUST_COLUMNS[col];
                (
                    format!("vehicle.stage[{}].thrust_table[{}].{}", stage + 1, row + 1, c.name),
                    c.unit,
                    format!("Stage {} thrust table row {}: {}", stage + 1, row + 1, c.what),
                    c.min,
                    c.max,
                )
            }
            Cell::StageScalar { stage, j } => {
                let c = &STAGE_SCALARS[j];
                (
                    format!("vehicle.stage[{}].{}", stage + 1, c.name),
                    c.unit,
                    format!("Stage {}: {}", stage + 1, c.what),
                    c.min,
                    c.max,
                )
            }
            Cell::Mach { row } => (
                format!("vehicle.aero.mach[{}]", row + 1),
                "1",
                format!("Aerodynamic tables: Mach breakpoint {}", row + 1),
                0.0,
                1e3,
            ),
            Cell::Coefficient { c, row } => (
                format!("vehicle.aero.{}[{}]", AERO_COEFFICIENTS[c], row + 1),
                "1",
                format!(
                    "Relation (10) coefficient {} at Mach breakpoint {} (body axes, about the moment reference point)",
                    AERO_COEFFICIENTS[c],
                    row + 1
                ),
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
                return Some(format!(
                    "vehicle.stage[{}].thrust_table[{}].{}",
                    k + 1,
                    i + 1,
                    field(f.strip_prefix('.')?)?
                ));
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
    /// The value of a table cell.
    pub(super) fn cell_value(&self, c: Cell) -> f64 {
        let b = &self.buffer;
        match c {
            Cell::Mass { row, col } => (MASS_COLUMNS[col].get)(&b.mass[row]),
            Cell::Thrust { stage, row, col } => (THRUST_COLUMNS[col].get)(&b.stages[stage].thrust[row]),
            Cell::StageScalar { stage, j } => (STAGE_SCALARS[j].get)(&b.stages[stage]),
            Cell::Mach { row } => b.mach[row],
            Cell::Coefficient { c, row } => b.coefficients[c][row],
        }
    }

    /// Writes a table cell (the value already checked against the cell's range).
    pub(super) fn set_cell(&mut self, c: Cell, v: f64) {
        let b = &mut self.buffer;
        match c {
            Cell::Mass { row, col } => (MASS_COLUMNS[col].set)(&mut b.mass[row], v),
            Cell::Thrust { stage, row, col } => (THRUST_COLUMNS[col].set)(&mut b.stages[stage].thrust[row], v),
            Cell::StageScalar { stage, j } => (STAGE_SCALARS[j].set)(&mut b.stages[stage], v),
            Cell::Mach { row } => b.mach[row] = v,
            Cell::Coefficient { c, row } => b.coefficients[c][row] = v,
        }
    }
}
