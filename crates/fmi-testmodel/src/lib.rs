//! A small model for testing the generic FMI 2.0 Co-Simulation layer of `microlauncher`:
//! a damped spring-mass `m x'' + c x' + k x = F`, integrated with fixed-step RK4
//! (internal step at most 1 ms, shortened so that each communication step ends exactly on
//! `t + h`). SI units throughout.
//!
//! Beyond the physics it carries what the layer tests need: a String parameter, an Integer
//! output (steps taken), a tunable parameter, a calculated parameter, and two Boolean test
//! switches: `test.panicOnStep` makes `do_step` panic on purpose and `test.discardOnStep`
//! makes it return a discard.
#![allow(unsafe_code)] // export_fmi2! generates the extern "C" entry points

use fmi2_export::{DefaultExperiment, FmiModel, InstantiateContext, Logger, ModelError, StepOutcome, Variable};

/// Value references (unique across all types).
pub mod vr {
    pub const TIME: u32 = 0;
    pub const K: u32 = 1;
    pub const C: u32 = 2;
    pub const M: u32 = 3;
    pub const X0: u32 = 4;
    pub const V0: u32 = 5;
    pub const F: u32 = 6;
    pub const X: u32 = 7;
    pub const V: u32 = 8;
    pub const A: u32 = 9;
    pub const STEPS: u32 = 10;
    pub const LABEL: u32 = 11;
    pub const PANIC: u32 = 12;
    pub const DISCARD: u32 = 13;
    pub const OMEGA: u32 = 14;
    pub const MAX_STEPS: u32 = 15;
}

/// Internal integration step bound, s.
const DT_MAX_S: f64 = 1e-3;

/// The damped spring-mass model.
#[derive(Debug, Clone, PartialEq)]
pub struct TestModel {
    t_s: f64,
    k_n_m: f64,
    c_n_s_m: f64,
    m_kg: f64,
    x0_m: f64,
    v0_m_s: f64,
    f_n: f64,
    x_m: f64,
    v_m_s: f64,
    steps: i32,
    max_steps: i32,
    label: String,
    panic_on_step: bool,
    discard_on_step: bool,
}

impl TestModel {
    fn accel(&self, x: f64, v: f64) -> f64 {
        (self.f_n - self.c_n_s_m * v - self.k_n_m * x) / self.m_kg
    }

    fn rk4(&mut self, dt: f64) {
        let (x, v) = (self.x_m, self.v_m_s);
        let (k1x, k1v) = (v, self.accel(x, v));
        let (k2x, k2v) = (v + 0.5 * dt * k1v, self.accel(x + 0.5 * dt * k1x, v + 0.5 * dt * k1v));
        let (k3x, k3v) = (v + 0.5 * dt * k2v, self.accel(x + 0.5 * dt * k2x, v + 0.5 * dt * k2v));
        let (k4x, k4v) = (v + dt * k3v, self.accel(x + dt * k3x, v + dt * k3v));
        self.x_m = x + dt / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
        self.v_m_s = v + dt / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    }

    fn finite(name: &str, v: f64) -> Result<f64, String> {
        if v.is_finite() {
            Ok(v)
        } else {
            Err(format!("{name} must be finite, got {v}"))
        }
    }
}

impl FmiModel for TestModel {
    const MODEL_NAME: &'static str = "TestModel";
    const MODEL_IDENTIFIER: &'static str = "fmi_testmodel";
    const GUID: &'static str = "{6c1b0a52-3f0e-4d0b-9a57-3a2f3b1c0d01}";
    const DESCRIPTION: &'static str = "Damped spring-mass test model of the microlauncher FMI layer";

    fn variables() -> Vec<Variable> {
        use vr::*;
        vec![
            Variable::real("time", TIME).independent().unit("s").description("Simulation time"),
            Variable::real("k", K)
                .parameter()
                .start_real(4.0)
                .unit("N/m")
                .min(1e-6)
                .max(1e6)
                .description("Spring stiffness"),
            Variable::real("c", C)
                .tunable_parameter()
                .start_real(0.4)
                .unit("N.s/m")
                .min(0.0)
                .max(1e6)
                .description("Damping"),
            Variable::real("m", M).parameter().start_real(1.0).unit("kg").min(1e-6).max(1e6).description("Mass"),
            Variable::real("x0", X0).parameter().start_real(1.0).unit("m").description("Initial position"),
            Variable::real("v0", V0).parameter().start_real(0.0).unit("m/s").description("Initial velocity"),
            Variable::real("F", F).input().start_real(0.0).unit("N").description("External force, 100% along x"),
            Variable::real("x", X).output(&[]).unit("m").description("Position (a state)"),
            Variable::real("v", V).output(&[]).unit("m/s").description("Velocity (a state)"),
            Variable::real("a", A).output(&[F]).unit("m/s2").description("Acceleration (feed-through of F)"),
            Variable::integer("steps", STEPS).output(&[]).description("Communication steps taken"),
            Variable::string("label", LABEL).parameter().start_string("spring").description("A free text"),
            Variable::boolean("test.panicOnStep", PANIC)
                .parameter()
                .start_boolean(false)
                .description("Panic in do_step (test)"),
            Variable::boolean("test.discardOnStep", DISCARD)
                .parameter()
                .start_boolean(false)
                .description("Discard do_step (test)"),
            Variable::real("omega", OMEGA)
                .calculated_parameter()
                .unit("rad/s")
                .description("Undamped natural frequency"),
            Variable::integer("maxSteps", MAX_STEPS).parameter().start_integer(1_000_000).min(1.0).max(2_000_000_000.0),
        ]
    }

    fn default_experiment() -> DefaultExperiment {
        DefaultExperiment { start_time: 0.0, stop_time: 10.0, step_size: 0.01, tolerance: None }
    }

    fn log_categories() -> &'static [(&'static str, &'static str)] {
        &[("logModel", "Messages of the spring-mass model")]
    }

    fn instantiate(_ctx: &InstantiateContext) -> Result<Self, ModelError> {
        // Placeholders only: the layer writes the table's start values next.
        Ok(TestModel {
            t_s: 0.0,
            k_n_m: f64::NAN,
            c_n_s_m: f64::NAN,
            m_kg: f64::NAN,
            x0_m: f64::NAN,
            v0_m_s: f64::NAN,
            f_n: f64::NAN,
            x_m: 0.0,
            v_m_s: 0.0,
            steps: 0,
            max_steps: 0,
            label: String::new(),
            panic_on_step: false,
            discard_on_step: false,
        })
    }

    fn get_real(&self, r: u32) -> Result<f64, ModelError> {
        Ok(match r {
            vr::TIME => self.t_s,
            vr::K => self.k_n_m,
            vr::C => self.c_n_s_m,
            vr::M => self.m_kg,
            vr::X0 => self.x0_m,
            vr::V0 => self.v0_m_s,
            vr::F => self.f_n,
            vr::X => self.x_m,
            vr::V => self.v_m_s,
            vr::A => self.accel(self.x_m, self.v_m_s),
            vr::OMEGA => (self.k_n_m / self.m_kg).sqrt(),
            _ => return Err(format!("no Real variable {r}").into()),
        })
    }

    fn set_real(&mut self, r: u32, v: f64) -> Result<(), ModelError> {
        match r {
            vr::K => self.k_n_m = Self::finite("k", v)?,
            vr::C => self.c_n_s_m = Self::finite("c", v)?,
            vr::M => self.m_kg = Self::finite("m", v)?,
            vr::X0 => self.x0_m = Self::finite("x0", v)?,
            vr::V0 => self.v0_m_s = Self::finite("v0", v)?,
            vr::F => self.f_n = Self::finite("F", v)?,
            _ => return Err(format!("Real variable {r} cannot be set").into()),
        }
        Ok(())
    }

    fn get_integer(&self, r: u32) -> Result<i32, ModelError> {
        match r {
            vr::STEPS => Ok(self.steps),
            vr::MAX_STEPS => Ok(self.max_steps),
            _ => Err(format!("no Integer variable {r}").into()),
        }
    }

    fn set_integer(&mut self, r: u32, v: i32) -> Result<(), ModelError> {
        match r {
            vr::MAX_STEPS => self.max_steps = v,
            _ => return Err(format!("Integer variable {r} cannot be set").into()),
        }
        Ok(())
    }

    fn get_boolean(&self, r: u32) -> Result<bool, ModelError> {
        match r {
            vr::PANIC => Ok(self.panic_on_step),
            vr::DISCARD => Ok(self.discard_on_step),
            _ => Err(format!("no Boolean variable {r}").into()),
        }
    }

    fn set_boolean(&mut self, r: u32, v: bool) -> Result<(), ModelError> {
        match r {
            vr::PANIC => self.panic_on_step = v,
            vr::DISCARD => self.discard_on_step = v,
            _ => return Err(format!("Boolean variable {r} cannot be set").into()),
        }
        Ok(())
    }

    fn get_string(&self, r: u32) -> Result<&str, ModelError> {
        match r {
            vr::LABEL => Ok(&self.label),
            _ => Err(format!("no String variable {r}").into()),
        }
    }

    fn set_string(&mut self, r: u32, v: &str) -> Result<(), ModelError> {
        match r {
            vr::LABEL => self.label = v.to_string(),
            _ => return Err(format!("String variable {r} cannot be set").into()),
        }
        Ok(())
    }

    fn enter_initialization(
        &mut self,
        start_time: f64,
        _stop: Option<f64>,
        log: &mut Logger,
    ) -> Result<(), ModelError> {
        self.t_s = start_time;
        log.log("logModel", &format!("entering initialization at t = {start_time} s; 100% ready"));
        Ok(())
    }

    fn exit_initialization(&mut self, log: &mut Logger) -> Result<(), ModelError> {
        let check = |name: &str, v: f64, lo: f64, hi: f64| {
            if v.is_finite() && (lo..=hi).contains(&v) {
                Ok::<(), ModelError>(())
            } else {
                Err(format!("parameter {name} = {v} outside [{lo}, {hi}]").into())
            }
        };
        check("k", self.k_n_m, 1e-6, 1e6)?;
        check("c", self.c_n_s_m, 0.0, 1e6)?;
        check("m", self.m_kg, 1e-6, 1e6)?;
        if self.max_steps < 1 {
            return Err(format!("parameter maxSteps = {} must be >= 1", self.max_steps).into());
        }
        self.x_m = self.x0_m;
        self.v_m_s = self.v0_m_s;
        self.steps = 0;
        log.log("logModel", "initialized");
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64, log: &mut Logger) -> StepOutcome {
        if self.panic_on_step {
            panic!("test.panicOnStep is set (100% intended)");
        }
        if self.discard_on_step {
            return StepOutcome::Discard("test.discardOnStep is set".into());
        }
        if self.steps >= self.max_steps {
            return StepOutcome::Error(format!("maxSteps = {} reached", self.max_steps));
        }
        let n = (h / DT_MAX_S).ceil().max(1.0) as u64;
        let dt = h / n as f64;
        for _ in 0..n {
            self.rk4(dt);
        }
        self.t_s = t + h;
        self.steps += 1;
        if log.enabled("logModel") {
            log.log("logModel", &format!("t = {} s, x = {} m", self.t_s, self.x_m));
        }
        StepOutcome::Ok
    }

    fmi2_export::fmi_state_as_bytes!();
}

impl TestModel {
    fn write_state(&self, out: &mut Vec<u8>) {
        for x in [self.t_s, self.k_n_m, self.c_n_s_m, self.m_kg, self.x0_m, self.v0_m_s, self.f_n, self.x_m, self.v_m_s]
        {
            out.extend_from_slice(&x.to_le_bytes());
        }
        out.extend_from_slice(&self.steps.to_le_bytes());
        out.extend_from_slice(&self.max_steps.to_le_bytes());
        out.push(self.panic_on_step as u8);
        out.push(self.discard_on_step as u8);
        out.extend_from_slice(&(self.label.len() as u64).to_le_bytes());
        out.extend_from_slice(self.label.as_bytes());
    }

    fn read_state(&mut self, b: &[u8]) -> Result<(), String> {
        const FIXED: usize = 9 * 8 + 4 + 4 + 2 + 8;
        if b.len() < FIXED {
            return Err(format!("state of {} bytes, at least {FIXED} expected", b.len()));
        }
        let f = |i: usize| f64::from_le_bytes(b[8 * i..8 * i + 8].try_into().expect("8 bytes"));
        let i32_at = |o: usize| i32::from_le_bytes(b[o..o + 4].try_into().expect("4 bytes"));
        let len = u64::from_le_bytes(b[FIXED - 8..FIXED].try_into().expect("8 bytes")) as usize;
        if b.len() != FIXED + len {
            return Err("state length does not match its label length".into());
        }
        let label = std::str::from_utf8(&b[FIXED..]).map_err(|_| "label is not UTF-8")?.to_string();
        *self = TestModel {
            t_s: f(0),
            k_n_m: f(1),
            c_n_s_m: f(2),
            m_kg: f(3),
            x0_m: f(4),
            v0_m_s: f(5),
            f_n: f(6),
            x_m: f(7),
            v_m_s: f(8),
            steps: i32_at(72),
            max_steps: i32_at(76),
            panic_on_step: b[80] != 0,
            discard_on_step: b[81] != 0,
            label,
        };
        Ok(())
    }
}

fmi2_export::export_fmi2!(TestModel);
