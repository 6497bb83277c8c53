//! The LauncherPlant FMU (6DOF micro-launcher plant): the whole cdylib is one macro call over
//! the model type of `launcher-models`, in its Model Exchange form: the library exports the
//! Co-Simulation and the Model Exchange functions (one modelDescription with both
//! `<CoSimulation>` and `<ModelExchange>`; docs/model-exchange.md).
#![allow(unsafe_code)]
fmi2_export::export_fmi2!(launcher_models::launcher_plant::LauncherPlantFmu, model_exchange);
