//! `NullFmu`: an FMI 2.0 Co-Simulation FMU on the project's FMI layer whose step does
//! nothing and whose getters return what was set. It has as many Real, Integer and Boolean
//! inputs and outputs as both mission FMUs need, so that a master loop can make exactly
//! the calls it makes on `LauncherPlant` and `AttitudeController`: the cost left is the
//! master's and the FMI layer's, the floor any FMU has in that master
//! (`scripts/bench_fmpy.py`). Inputs `in.real[i]` (vr 1000 + i), outputs `out.real[i]`
//! (vr 2000 + i), likewise `in.int`/`out.int` (3000/4000) and `in.bool`/`out.bool`
//! (5000/6000); an output reads the input of the same index.
#![allow(unsafe_code)] // export_fmi2! generates the extern "C" entry points

use fmi2_export::{DefaultExperiment, FmiModel, InstantiateContext, Logger, ModelError, StepOutcome, Variable};

pub const N_REAL: u32 = 64;
pub const N_INT: u32 = 4;
pub const N_BOOL: u32 = 4;
const IN_REAL: u32 = 1000;
const OUT_REAL: u32 = 2000;
const IN_INT: u32 = 3000;
const OUT_INT: u32 = 4000;
const IN_BOOL: u32 = 5000;
const OUT_BOOL: u32 = 6000;

#[derive(Debug, Clone)]
pub struct NullFmu {
    real: [f64; N_REAL as usize],
    int: [i32; N_INT as usize],
    boolean: [bool; N_BOOL as usize],
}

fn index(r: u32, base: u32, n: u32) -> Option<usize> {
    (base..base + n).contains(&r).then(|| (r - base) as usize)
}

impl FmiModel for NullFmu {
    const MODEL_NAME: &'static str = "NullFmu";
    const MODEL_IDENTIFIER: &'static str = "NullFmu";
    const GUID: &'static str = "{0d5c3f4e-8a51-4b8e-9e27-6c0f1e2b7a90}";
    const DESCRIPTION: &'static str = "Does nothing: the floor of a master loop over an FMU of this FMI layer";

    fn variables() -> Vec<Variable> {
        let mut v = vec![Variable::real("time", 0).independent().description("Simulation time")];
        for i in 0..N_REAL {
            v.push(Variable::real(format!("in.real[{}]", i + 1), IN_REAL + i).input().start_real(0.0));
            v.push(Variable::real(format!("out.real[{}]", i + 1), OUT_REAL + i).output(&[]));
        }
        for i in 0..N_INT {
            v.push(Variable::integer(format!("in.int[{}]", i + 1), IN_INT + i).input().start_integer(0));
            v.push(Variable::integer(format!("out.int[{}]", i + 1), OUT_INT + i).output(&[]));
        }
        for i in 0..N_BOOL {
            v.push(Variable::boolean(format!("in.bool[{}]", i + 1), IN_BOOL + i).input().start_boolean(false));
            v.push(Variable::boolean(format!("out.bool[{}]", i + 1), OUT_BOOL + i).output(&[]));
        }
        v
    }

    fn default_experiment() -> DefaultExperiment {
        DefaultExperiment { start_time: 0.0, stop_time: 10.0, step_size: 0.01, tolerance: None }
    }

    fn log_categories() -> &'static [(&'static str, &'static str)] {
        &[]
    }

    fn instantiate(_ctx: &InstantiateContext) -> Result<Self, ModelError> {
        Ok(NullFmu { real: [0.0; N_REAL as usize], int: [0; N_INT as usize], boolean: [false; N_BOOL as usize] })
    }

    fn get_real(&self, r: u32) -> Result<f64, ModelError> {
        index(r, OUT_REAL, N_REAL)
            .or(index(r, IN_REAL, N_REAL))
            .map(|i| self.real[i])
            .ok_or_else(|| format!("no Real {r}").into())
    }
    fn set_real(&mut self, r: u32, value: f64) -> Result<(), ModelError> {
        let i = index(r, IN_REAL, N_REAL).ok_or_else(|| format!("Real {r} cannot be set"))?;
        self.real[i] = value;
        Ok(())
    }
    fn get_integer(&self, r: u32) -> Result<i32, ModelError> {
        index(r, OUT_INT, N_INT)
            .or(index(r, IN_INT, N_INT))
            .map(|i| self.int[i])
            .ok_or_else(|| format!("no Integer {r}").into())
    }
    fn set_integer(&mut self, r: u32, value: i32) -> Result<(), ModelError> {
        let i = index(r, IN_INT, N_INT).ok_or_else(|| format!("Integer {r} cannot be set"))?;
        self.int[i] = value;
        Ok(())
    }
    fn get_boolean(&self, r: u32) -> Result<bool, ModelError> {
        index(r, OUT_BOOL, N_BOOL)
            .or(index(r, IN_BOOL, N_BOOL))
            .map(|i| self.boolean[i])
            .ok_or_else(|| format!("no Boolean {r}").into())
    }
    fn set_boolean(&mut self, r: u32, value: bool) -> Result<(), ModelError> {
        let i = index(r, IN_BOOL, N_BOOL).ok_or_else(|| format!("Boolean {r} cannot be set"))?;
        self.boolean[i] = value;
        Ok(())
    }
    fn get_string(&self, r: u32) -> Result<&str, ModelError> {
        Err(format!("no String {r}").into())
    }
    fn set_string(&mut self, r: u32, _value: &str) -> Result<(), ModelError> {
        Err(format!("no String {r}").into())
    }
    fn enter_initialization(
        &mut self,
        _start_time: f64,
        _stop_time: Option<f64>,
        _log: &mut Logger,
    ) -> Result<(), ModelError> {
        Ok(())
    }
    fn exit_initialization(&mut self, _log: &mut Logger) -> Result<(), ModelError> {
        Ok(())
    }
    fn do_step(&mut self, _t: f64, _h: f64, _log: &mut Logger) -> StepOutcome {
        StepOutcome::Ok
    }
    fmi2_export::fmi_state_as_bytes!();
}

impl NullFmu {
    fn write_state(&self, out: &mut Vec<u8>) {
        for x in &self.real {
            out.extend_from_slice(&x.to_le_bytes());
        }
    }
    fn read_state(&mut self, bytes: &[u8]) -> Result<(), String> {
        if bytes.len() != 8 * N_REAL as usize {
            return Err("not a NullFmu state".into());
        }
        for (x, c) in self.real.iter_mut().zip(bytes.chunks_exact(8)) {
            *x = f64::from_le_bytes(c.try_into().unwrap());
        }
        Ok(())
    }
}

fmi2_export::export_fmi2!(NullFmu);
