//! The LauncherPlant FMU (6DOF micro-launcher plant): the whole cdylib is one macro call over the model type of the core library.
microlauncher::export_fmi2!(microlauncher::models::launcher_plant::LauncherPlantFmu);
