//! The two FMU models over the generic FMI layer (`fmi2-export`):
//! [`launcher_plant::LauncherPlantFmu`] (modelIdentifier `LauncherPlant`) and
//! [`attitude_controller::AttitudeControllerFmu`] (modelIdentifier `AttitudeController`).
//! Each FMU crate under `crates/` (`launcher-plant`, `attitude-controller`) is one
//! `fmi2_export::export_fmi2!` call over one of them. The physics, guidance and control
//! come from the `microlauncher` crate; this crate only maps them onto FMI variables.

pub mod attitude_controller;
pub mod fmi3_arrays;
pub mod launcher_plant;
pub mod vehicle_buffer;

/// The [`fmi2_export::FmiModel`] state items of a model whose state is a serde struct
/// `$snapshot` made by its own `fn snapshot(&self) -> $snapshot`: kept as the struct in
/// memory, JSON when serialized; `$what` names the model in the message of unreadable bytes.
/// The model writes `load_state` itself. Use inside `impl FmiModel for ...`.
macro_rules! fmi_state_as_json {
    ($snapshot:ty, $what:literal) => {
        type State = $snapshot;
        fn save_state(&self) -> $snapshot {
            self.snapshot()
        }
        fn encode_state(state: &$snapshot, out: &mut Vec<u8>) {
            serde_json::to_writer(out, state).expect("serialisable snapshot");
        }
        fn decode_state(bytes: &[u8]) -> Result<$snapshot, fmi2_export::ModelError> {
            serde_json::from_slice(bytes)
                .map_err(|e| fmi2_export::ModelError::State(format!(concat!("not ", $what, " state: {}"), e)))
        }
    };
}
pub(crate) use fmi_state_as_json;

/// A parameter set refused by the `microlauncher` crate's validation, as the layer's error
/// (the variable's FMI name and the reason).
pub(crate) fn invalid(e: microlauncher::validation::InvalidParameter) -> fmi2_export::ModelError {
    fmi2_export::ModelError::Invalid { variable: e.variable, reason: e.reason }
}
