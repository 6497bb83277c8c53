//! The AttitudeController FMU (guidance and control): the whole cdylib is one macro call per
//! standard over the model type of `launcher-models`: `export_fmi2!` the 34 FMI 2.0
//! Co-Simulation entry points, `export_fmi3!` the FMI 3.0 ones of
//! `dist/fmi3/AttitudeController.fmu` (docs/fmi3.md), served by the same library.
#![allow(unsafe_code)]
fmi2_export::export_fmi2!(launcher_models::attitude_controller::AttitudeControllerFmu);
fmi3_export::export_fmi3!(launcher_models::attitude_controller::AttitudeControllerFmu);
