//! The vehicle data as fixed-size FMI parameter tables.
//!
//! FMI parameters are scalars; the vehicle's tables are exposed as fixed-size arrays with a
//! row count (`vehicle.mass_table.rows` and `vehicle.mass_table[i].mass`, ...). Every cell
//! is always settable, in any order; the first `rows` rows make the table when the model
//! leaves initialization mode, and only then is the whole vehicle validated (so a table can
//! be rewritten cell by cell without passing through invalid intermediate states).

use microlauncher::vehicle::aerodynamics::AeroModel;
use microlauncher::vehicle::propulsion::Stage;
use microlauncher::vehicle::tables::{MassPoint, ThrustPoint};
use microlauncher::vehicle::{VehicleError, VehicleParams};

/// Rows of the mass/centre-of-mass/inertia table.
pub const MAX_MASS_ROWS: usize = 16;
/// Rows of each stage's thrust table.
pub const MAX_THRUST_ROWS: usize = 8;
/// Stages.
pub const MAX_STAGES: usize = 3;
/// Mach breakpoints of the aerodynamic tables.
pub const MAX_MACH_ROWS: usize = 12;
/// Aerodynamic coefficient vectors of relation (10), in this order.
pub const AERO_COEFFICIENTS: [&str; 17] =
    ["a1", "a2", "a3", "a4", "a13", "b1", "b2", "b3", "b4", "c1", "c2", "c3", "c5", "d1", "d2", "d3", "d4"];

/// One stage's editable data.
#[derive(Clone, Debug, PartialEq)]
pub struct StageBuffer {
    pub name: String,
    pub thrust: [ThrustPoint; MAX_THRUST_ROWS],
    pub thrust_rows: usize,
    pub nozzle_exit_area_m2: f64,
    pub nozzle_exit_from_nose_m: f64,
    pub propellant_kg: f64,
    pub isp_vac_s: f64,
}

/// The editable vehicle.
#[derive(Clone, Debug, PartialEq)]
pub struct VehicleBuffer {
    /// Everything not exposed cell by cell (name, payload, events, actuators, RCS) lives here;
    /// its tables are replaced by the buffer's on [`VehicleBuffer::to_params`].
    pub base: VehicleParams,
    pub mass: [MassPoint; MAX_MASS_ROWS],
    pub mass_rows: usize,
    pub stages: [StageBuffer; MAX_STAGES],
    pub stage_count: usize,
    pub mach: [f64; MAX_MACH_ROWS],
    pub coefficients: [[f64; MAX_MACH_ROWS]; 17],
    pub mach_rows: usize,
}

const ZERO_MASS: MassPoint =
    MassPoint { t_s: 0.0, mass_kg: 0.0, x_cg_from_nose_m: 0.0, roll_inertia_kg_m2: 0.0, transverse_inertia_kg_m2: 0.0 };
const ZERO_THRUST: ThrustPoint = ThrustPoint { t_s: 0.0, thrust_vac_n: 0.0 };

fn aero_vectors(a: &AeroModel) -> [&Vec<f64>; 17] {
    [
        &a.a1, &a.a2, &a.a3, &a.a4, &a.a13, &a.b1, &a.b2, &a.b3, &a.b4, &a.c1, &a.c2, &a.c3, &a.c5, &a.d1, &a.d2,
        &a.d3, &a.d4,
    ]
}

fn aero_vectors_mut(a: &mut AeroModel) -> [&mut Vec<f64>; 17] {
    [
        &mut a.a1, &mut a.a2, &mut a.a3, &mut a.a4, &mut a.a13, &mut a.b1, &mut a.b2, &mut a.b3, &mut a.b4, &mut a.c1,
        &mut a.c2, &mut a.c3, &mut a.c5, &mut a.d1, &mut a.d2, &mut a.d3, &mut a.d4,
    ]
}

impl VehicleBuffer {
    /// Fills the buffer from a parameter set; fails (naming the table) when a table does
    /// not fit.
    pub fn from_params(v: &VehicleParams) -> Result<Self, VehicleError> {
        if v.mass_table.len() > MAX_MASS_ROWS {
            return Err(VehicleError::new(
                "mass_table",
                format!("{} rows, the FMU holds at most {MAX_MASS_ROWS}", v.mass_table.len()),
            ));
        }
        if v.stages.len() > MAX_STAGES {
            return Err(VehicleError::new(
                "stages",
                format!("{} stages, the FMU holds at most {MAX_STAGES}", v.stages.len()),
            ));
        }
        if v.aero.mach.len() > MAX_MACH_ROWS {
            return Err(VehicleError::new(
                "aero.mach",
                format!("{} Mach rows, the FMU holds at most {MAX_MACH_ROWS}", v.aero.mach.len()),
            ));
        }
        let mut mass = [ZERO_MASS; MAX_MASS_ROWS];
        mass[..v.mass_table.len()].clone_from_slice(&v.mass_table);
        let empty_stage = StageBuffer {
            name: String::new(),
            thrust: [ZERO_THRUST; MAX_THRUST_ROWS],
            thrust_rows: 0,
            nozzle_exit_area_m2: 0.0,
            nozzle_exit_from_nose_m: 0.0,
            propellant_kg: 0.0,
            isp_vac_s: 300.0,
        };
        let mut stages = [empty_stage.clone(), empty_stage.clone(), empty_stage];
        for (i, s) in v.stages.iter().enumerate() {
            if s.thrust_table.len() > MAX_THRUST_ROWS {
                return Err(VehicleError::new(
                    format!("stages[{i}].thrust_table"),
                    format!("{} rows, the FMU holds at most {MAX_THRUST_ROWS}", s.thrust_table.len()),
                ));
            }
            let b = &mut stages[i];
            b.name = s.name.clone();
            b.thrust[..s.thrust_table.len()].clone_from_slice(&s.thrust_table);
            b.thrust_rows = s.thrust_table.len();
            b.nozzle_exit_area_m2 = s.nozzle_exit_area_m2;
            b.nozzle_exit_from_nose_m = s.nozzle_exit_from_nose_m;
            b.propellant_kg = s.propellant_kg;
            b.isp_vac_s = s.isp_vac_s;
        }
        let mut mach = [0.0; MAX_MACH_ROWS];
        mach[..v.aero.mach.len()].copy_from_slice(&v.aero.mach);
        let mut coefficients = [[0.0; MAX_MACH_ROWS]; 17];
        for (k, vec) in aero_vectors(&v.aero).iter().enumerate() {
            if vec.len() > MAX_MACH_ROWS {
                return Err(VehicleError::new(
                    format!("aero.{}", AERO_COEFFICIENTS[k]),
                    "more values than Mach rows the FMU holds",
                ));
            }
            coefficients[k][..vec.len()].copy_from_slice(vec);
        }
        Ok(VehicleBuffer {
            base: v.clone(),
            mass,
            mass_rows: v.mass_table.len(),
            stages,
            stage_count: v.stages.len(),
            mach,
            coefficients,
            mach_rows: v.aero.mach.len(),
        })
    }

    /// The parameter set made of the first `rows` rows of every table (not validated).
    pub fn to_params(&self) -> VehicleParams {
        let mut v = self.base.clone();
        v.mass_table = self.mass[..self.mass_rows.min(MAX_MASS_ROWS)].to_vec();
        v.stages = self.stages[..self.stage_count.min(MAX_STAGES)]
            .iter()
            .map(|b| Stage {
                name: b.name.clone(),
                thrust_table: b.thrust[..b.thrust_rows.min(MAX_THRUST_ROWS)].to_vec(),
                nozzle_exit_area_m2: b.nozzle_exit_area_m2,
                nozzle_exit_from_nose_m: b.nozzle_exit_from_nose_m,
                propellant_kg: b.propellant_kg,
                isp_vac_s: b.isp_vac_s,
            })
            .collect();
        let n = self.mach_rows.min(MAX_MACH_ROWS);
        v.aero.mach = self.mach[..n].to_vec();
        let coefficients = self.coefficients;
        for (k, vec) in aero_vectors_mut(&mut v.aero).into_iter().enumerate() {
            *vec = coefficients[k][..n].to_vec();
        }
        v
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reference_vehicle_round_trips_through_the_buffer() {
        let v = VehicleParams::reference();
        let b = VehicleBuffer::from_params(&v).unwrap();
        assert_eq!(b.to_params(), v);
    }
}
