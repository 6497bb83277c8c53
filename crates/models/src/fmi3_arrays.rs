//! The FMI 3.0 views of the two models ([`fmi3_export::Fmi3Model`]): which FMI 2.0 tables
//! of the LauncherPlant are FMI 3.0 arrays, and that `vehicle.file` is a structural
//! parameter (it sets the tables' sizes). The AttitudeController has no tables: every
//! variable stays a scalar.
//!
//! The arrays (each over the FMI 2.0 cells of the same prefix, see `fmi3_export::view`):
//!
//! | FMI 3.0 array | dimensions | FMI 2.0 cells |
//! |---|---|---|
//! | `vehicle.mass_table` | `vehicle.mass_table_rows` x 5 | `vehicle.mass_table[i].{time, mass, x_cg, roll_inertia, transverse_inertia}` |
//! | `vehicle.stage[k].thrust_table` (k = 1..3) | `vehicle.stage[k].thrust_table_rows` x 2 | `vehicle.stage[k].thrust_table[i].{time, thrust_vac}` |
//! | `vehicle.aero.mach` | `vehicle.aero.mach_rows` | `vehicle.aero.mach[i]` |
//! | `vehicle.aero.<c>` (the 17 coefficients of relation (10)) | `vehicle.aero.mach_rows` | `vehicle.aero.<c>[i]` |
//!
//! The row counts (FMI 2.0 Integers `vehicle.mass_table.rows`,
//! `vehicle.stage[k].thrust_table.rows`, `vehicle.aero.mach_rows`) are the `UInt64`
//! structural parameters of the same value references; `vehicle.mass_table.rows` is renamed
//! `vehicle.mass_table_rows` (and the thrust tables' alike) because the array
//! `vehicle.mass_table` cannot also be a record with a member `rows`.

use fmi3_export::{ArraySpec, Fmi3Model, Shape};

use crate::attitude_controller::AttitudeControllerFmu;
use crate::launcher_plant::LauncherPlantFmu;

const fn vector(name: &'static str) -> ArraySpec {
    ArraySpec { name, shape: Shape::Vector, rows: "vehicle.aero.mach_rows", rows_name: "vehicle.aero.mach_rows" }
}

const fn thrust(name: &'static str, rows: &'static str, rows_name: &'static str) -> ArraySpec {
    ArraySpec { name, shape: Shape::Table, rows, rows_name }
}

/// The plant's arrays (see the module documentation).
pub const PLANT_ARRAYS: [ArraySpec; 22] = [
    ArraySpec {
        name: "vehicle.mass_table",
        shape: Shape::Table,
        rows: "vehicle.mass_table.rows",
        rows_name: "vehicle.mass_table_rows",
    },
    thrust("vehicle.stage[1].thrust_table", "vehicle.stage[1].thrust_table.rows", "vehicle.stage[1].thrust_table_rows"),
    thrust("vehicle.stage[2].thrust_table", "vehicle.stage[2].thrust_table.rows", "vehicle.stage[2].thrust_table_rows"),
    thrust("vehicle.stage[3].thrust_table", "vehicle.stage[3].thrust_table.rows", "vehicle.stage[3].thrust_table_rows"),
    vector("vehicle.aero.mach"),
    vector("vehicle.aero.a1"),
    vector("vehicle.aero.a2"),
    vector("vehicle.aero.a3"),
    vector("vehicle.aero.a4"),
    vector("vehicle.aero.a13"),
    vector("vehicle.aero.b1"),
    vector("vehicle.aero.b2"),
    vector("vehicle.aero.b3"),
    vector("vehicle.aero.b4"),
    vector("vehicle.aero.c1"),
    vector("vehicle.aero.c2"),
    vector("vehicle.aero.c3"),
    vector("vehicle.aero.c5"),
    vector("vehicle.aero.d1"),
    vector("vehicle.aero.d2"),
    vector("vehicle.aero.d3"),
    vector("vehicle.aero.d4"),
];

impl Fmi3Model for LauncherPlantFmu {
    const ARRAYS: &'static [ArraySpec] = &PLANT_ARRAYS;
    const STRUCTURAL: &'static [&'static str] = &["vehicle.file"];
}

impl Fmi3Model for AttitudeControllerFmu {}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vehicle_buffer::{AERO_COEFFICIENTS, MAX_MACH_ROWS, MAX_MASS_ROWS, MAX_STAGES, MAX_THRUST_ROWS};
    use fmi2_export::FmiModel;
    use fmi3_export::view::{build, Backing, Kind3};

    /// Every table of the plant is an array of the FMU's full size, the coefficient list is
    /// the buffer's, and the FMI 3.0 table is the FMI 2.0 one less the cells plus the arrays.
    #[test]
    fn the_plants_arrays_cover_every_table_cell() {
        assert_eq!(PLANT_ARRAYS.len(), 2 + MAX_STAGES + AERO_COEFFICIENTS.len());
        for (spec, c) in PLANT_ARRAYS[2 + MAX_STAGES..].iter().zip(AERO_COEFFICIENTS) {
            assert_eq!(spec.name, format!("vehicle.aero.{c}"));
        }
        let vars = LauncherPlantFmu::variables();
        let v3 = build(&vars, LauncherPlantFmu::ARRAYS, LauncherPlantFmu::STRUCTURAL).unwrap();
        let mut cells = 0;
        for v in &v3 {
            if let Backing::Array { max_rows, columns, cells: c, .. } = &v.backing {
                let expected = match v.name.as_ref() {
                    "vehicle.mass_table" => (MAX_MASS_ROWS, 5),
                    n if n.ends_with("thrust_table") => (MAX_THRUST_ROWS, 2),
                    _ => (MAX_MACH_ROWS, 1),
                };
                assert_eq!((*max_rows, *columns), expected, "{}", v.name);
                cells += c.len();
            }
        }
        let n_cells =
            MAX_MASS_ROWS * 5 + MAX_STAGES * MAX_THRUST_ROWS * 2 + MAX_MACH_ROWS * (1 + AERO_COEFFICIENTS.len());
        assert_eq!(cells, n_cells);
        assert_eq!(v3.len(), vars.len() - n_cells + PLANT_ARRAYS.len());
        let dims: Vec<_> = v3.iter().filter(|v| v.kind == Kind3::UInt64).map(|v| v.name.to_string()).collect();
        assert_eq!(
            dims,
            [
                "vehicle.mass_table_rows",
                "vehicle.stage[1].thrust_table_rows",
                "vehicle.stage[2].thrust_table_rows",
                "vehicle.stage[3].thrust_table_rows",
                "vehicle.aero.mach_rows"
            ]
        );
    }

    #[test]
    fn the_controller_is_all_scalars() {
        let vars = AttitudeControllerFmu::variables();
        let v3 = build(&vars, AttitudeControllerFmu::ARRAYS, AttitudeControllerFmu::STRUCTURAL).unwrap();
        assert_eq!(v3.len(), vars.len());
        assert!(v3.iter().all(|v| v.backing == Backing::Scalar && v.dims.is_empty()));
    }
}
