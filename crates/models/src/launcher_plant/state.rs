//! The LauncherPlant's FMU state: what it holds ([`Snapshot`], serialised as JSON) and how
//! the model takes and restores it.

use super::*;
use microlauncher::plant::model_exchange::MeState;

/// What a plant FMU state holds (serialised as JSON).
#[derive(Clone, Serialize, Deserialize)]
pub struct Snapshot {
    vehicle: VehicleParams,
    real_params: Vec<f64>,
    gravity_model: i32,
    /// `initial.mode` (states written before it existed: the paper's, 1).
    #[serde(default = "paper_initial_mode")]
    initial_mode: i32,
    vehicle_file: String,
    commands: [f64; 3],
    cutoff_input: bool,
    time_s: f64,
    plant: Option<PlantSnapshot>,
    failure: Option<String>,
    /// The Model Exchange state, when the instance runs as Model Exchange (states written
    /// before it existed, and Co-Simulation ones: none).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    me: Option<microlauncher::plant::model_exchange::MeSnapshot>,
    /// The plant it was taken from; not serialised (0 after a deserialisation).
    #[serde(skip)]
    plant_generation: u64,
}

fn paper_initial_mode() -> i32 {
    INITIAL_MODE_PAPER
}

#[derive(Clone, Serialize, Deserialize)]
pub(super) struct PlantSnapshot {
    time_s: f64,
    state: Vec<f64>,
    commands: [f64; 3],
    cut_off_at_s: Option<f64>,
}

impl LauncherPlantFmu {
    pub(super) fn snapshot(&self) -> Snapshot {
        let c = |u: &Commands| [u.u_l, u.u_m, u.u_n];
        Snapshot {
            vehicle: self.buffer.to_params(),
            real_params: REAL_PARAM_ROWS.iter().map(|r| (r.get)(self)).collect(),
            gravity_model: self.gravity_model,
            initial_mode: self.initial_mode,
            vehicle_file: self.vehicle_file.clone(),
            commands: self.commands,
            cutoff_input: self.cutoff_input,
            time_s: self.time_s,
            plant: self.plant.as_ref().map(|p| PlantSnapshot {
                time_s: p.time_s(),
                state: p.state_vector().iter().copied().collect(),
                commands: c(&p.commands()),
                cut_off_at_s: p.cut_off_time_s(),
            }),
            failure: self.failure.clone(),
            me: self.me.as_ref().filter(|_| self.me_active).map(|m| m.snapshot()),
            plant_generation: self.plant_generation,
        }
    }

    /// [`FmiModel::load_state`] before the outputs are refreshed.
    pub(super) fn restore_state(&mut self, s: &Snapshot) -> Result<(), String> {
        if s.real_params.len() != REAL_PARAM_ROWS.len() {
            return Err("LauncherPlant state of another version".into());
        }
        // Every field named (a field added later must say what a restore does with it); no
        // `..Self::fresh()`, which would build the reference vehicle twice for nothing.
        let mut model = LauncherPlantFmu {
            resources: self.resources.clone(),
            buffer: VehicleBuffer::from_params(&s.vehicle).map_err(|e| e.to_string())?,
            scalars: self.scalars,
            gravity_model: s.gravity_model,
            initial_mode: s.initial_mode,
            vehicle_file: s.vehicle_file.clone(),
            commands: s.commands,
            cutoff_input: s.cutoff_input,
            plant: None,
            out: None,
            discrete_out: [1, fmi2False],
            lazy_out: std::cell::OnceCell::new(),
            time_s: s.time_s,
            failure: s.failure.clone(),
            plant_generation: 0,
            me: None,
            // The interface the instance was made for stays.
            me_active: self.me_active,
            me_outputs_stale: false,
        };
        for (row, v) in REAL_PARAM_ROWS.iter().zip(&s.real_params) {
            (row.set)(&mut model, *v);
        }
        if let Some(p) = &s.plant {
            if p.state.len() != STATE_LEN {
                return Err("LauncherPlant state of another version".into());
            }
            // A plant is its configuration plus time, state, commands and cut-off (its
            // frames, tables and pieces are made from the configuration alone, which does
            // not change once it runs): a state taken from the running plant itself (a
            // master rolling its instance back) keeps it and restores only those four, the
            // same plant bit for bit as a new one; any other state (deserialised, or from
            // before a reset) gets a new plant (`Plant::new` costs about 45 us;
            // tests/python/test_fmu_state.py compares the two).
            let keep = s.plant_generation != 0 && s.plant_generation == self.plant_generation && self.plant.is_some();
            let mut plant = if keep {
                debug_assert!(self.plant.as_ref().is_some_and(|running| running.config() == &model.config()));
                model.plant_generation = self.plant_generation;
                self.plant.take().expect("checked above")
            } else {
                model.plant_generation = next_plant_generation();
                Plant::new(model.config())?
            };
            let state = StateVector::from_iterator(p.state.iter().copied());
            plant.restore(
                p.time_s,
                state,
                Commands { u_l: p.commands[0], u_m: p.commands[1], u_n: p.commands[2] },
                p.cut_off_at_s,
            );
            // Model Exchange: the master's states, modes and piece (the plant is then the
            // output view of them); otherwise the ME state of the restored plant.
            model.me = Some(match &s.me {
                Some(me) => {
                    model.me_outputs_stale = true;
                    MeState::from_snapshot(me, &plant)?
                }
                None => MeState::new(&plant),
            });
            model.plant = Some(plant);
        }
        *self = model;
        Ok(())
    }
}
