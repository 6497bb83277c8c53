//! The LauncherPlant FMU (6DOF micro-launcher plant): the whole cdylib is one macro call per
//! standard over the model type of `launcher-models`. `export_fmi2!` in its Model Exchange form
//! exports the FMI 2.0 Co-Simulation and Model Exchange functions (one modelDescription with
//! both `<CoSimulation>` and `<ModelExchange>`; docs/model-exchange.md); `export_fmi3!` the FMI
//! 3.0 Co-Simulation functions of `dist/fmi3/LauncherPlant.fmu` (docs/fmi3.md), which the same
//! library serves (the fmi2*/fmi3* names do not clash).
#![allow(unsafe_code)]
fmi2_export::export_fmi2!(launcher_models::launcher_plant::LauncherPlantFmu, model_exchange);
fmi3_export::export_fmi3!(launcher_models::launcher_plant::LauncherPlantFmu, model_exchange);
