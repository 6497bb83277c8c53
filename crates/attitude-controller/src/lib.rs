//! The AttitudeController FMU (guidance and control): the whole cdylib is one macro call over the model type of the core library.
microlauncher::export_fmi2!(microlauncher::models::attitude_controller::AttitudeControllerFmu);
