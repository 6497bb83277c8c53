//! The AttitudeController FMU (guidance and control): the whole cdylib is one macro call over
//! the model type of `launcher-models`. The macro generates the 34 `extern "C"` entry points.
#![allow(unsafe_code)]
fmi2_export::export_fmi2!(launcher_models::attitude_controller::AttitudeControllerFmu);
fmi3_export::export_fmi3!(launcher_models::attitude_controller::AttitudeControllerFmu);
