//! The two FMU models over the generic FMI layer: [`launcher_plant::LauncherPlantFmu`]
//! (modelIdentifier `LauncherPlant`) and [`attitude_controller::AttitudeControllerFmu`]
//! (modelIdentifier `AttitudeController`). Each FMU crate under `crates/` is one
//! `export_fmi2!` call over one of them.

pub mod attitude_controller;
pub mod launcher_plant;
pub mod vehicle_buffer;
