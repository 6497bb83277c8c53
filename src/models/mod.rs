//! The two FMU models over the generic FMI layer: [`launcher_plant::LauncherPlantFmu`]
//! (modelIdentifier `LauncherPlant`) and [`attitude_controller::AttitudeControllerFmu`]
//! (modelIdentifier `AttitudeController`). Each FMU crate under `crates/` is one
//! `export_fmi2!` call over one of them.

pub mod attitude_controller;
pub mod launcher_plant;
pub mod vehicle_buffer;

/// The message of a refused Real value, shared by both models' setters (off their fast
/// path: built only when a value is refused).
#[cold]
#[inline(never)]
pub(crate) fn range_message(name: &str, v: f64, min: f64, max: f64) -> String {
    if !v.is_finite() {
        format!("{name}: must be finite (got {v})")
    } else {
        format!("{name}: {v} is outside its range [{min}, {max}]")
    }
}
