//! The LauncherPlant FMU (6DOF micro-launcher plant): the whole cdylib is one macro call over
//! the model type of `launcher-models`. The macro generates the 34 `extern "C"` entry points.
#![allow(unsafe_code)]
fmi2_export::export_fmi2!(launcher_models::launcher_plant::LauncherPlantFmu);
fmi3_export::export_fmi3!(launcher_models::launcher_plant::LauncherPlantFmu);
