//! The LauncherPlant through the `fmi2_export::ModelExchange` trait, driven as a master
//! would (set time and states, get derivatives and event indicators, event iteration):
//! a fixed-step RK4 loop over the trait flies the first seconds of the reference lift-off
//! as the Co-Simulation plant does; a flight failure ends the simulation with
//! `terminateSimulation` and finite states; the FMU state covers the ME instance.

use fmi2_export::logging::LogSink;
use fmi2_export::{FmiModel, InstantiateContext, Logger, ModelExchange};
use launcher_models::launcher_plant::{vr, LauncherPlantFmu, OUTPUTS};
use microlauncher::plant::model_exchange::{ME_EVENT_INDICATORS, ME_STATE_LEN};
use microlauncher::plant::{Plant, PlantConfig};
use microlauncher::vehicle::actuators::Commands;
use nalgebra::SVector;

type X = SVector<f64, ME_STATE_LEN>;

fn sink() -> LogSink {
    LogSink::without_logger("me-test", LauncherPlantFmu::log_categories())
}

/// An ME instance after initialization and the initial event iteration, in continuous time.
fn initialised(log: &mut Logger, commands: [f64; 3]) -> LauncherPlantFmu {
    let ctx =
        InstantiateContext { instance_name: "me".into(), resource_location: None, visible: false, logging_on: false };
    let mut m = LauncherPlantFmu::instantiate(&ctx).unwrap();
    for (k, u) in commands.iter().enumerate() {
        m.set_real(vr::U_L + k as u32, *u).unwrap();
    }
    m.enter_initialization(0.0, None, log).unwrap();
    m.exit_initialization(log).unwrap();
    let info = m.new_discrete_states(log).unwrap();
    assert!(!info.terminate_simulation && !info.new_discrete_states_needed);
    m.enter_continuous_time_mode(log).unwrap();
    m
}

/// A fixed-step RK4 master over the trait: steps of `h`, stopped at every time event, with
/// the event indicators checked after each step (an event at the step's end when one
/// changed sign) and the event iteration there. Returns `Err(time)` when the model asks to
/// terminate.
struct Rk4Master {
    x: X,
    t: f64,
    z: [f64; ME_EVENT_INDICATORS],
    next_event: Option<f64>,
    events: usize,
}

impl Rk4Master {
    fn new(m: &mut LauncherPlantFmu) -> Self {
        let mut x = X::zeros();
        m.get_continuous_states(x.as_mut_slice());
        let mut z = [0.0; ME_EVENT_INDICATORS];
        m.get_event_indicators(&mut z).unwrap();
        let mut master = Rk4Master { x, t: 0.0, z, next_event: None, events: 0 };
        master.next_event = m.plant().unwrap().config().vehicle.breakpoint_times().into_iter().find(|&b| b > 0.0);
        master
    }

    fn f(m: &mut LauncherPlantFmu, t: f64, x: &X) -> X {
        m.set_time(t);
        m.set_continuous_states(x.as_slice()).unwrap();
        let mut dx = X::zeros();
        m.get_derivatives(dx.as_mut_slice()).unwrap();
        dx
    }

    /// One step to `t + h` (the CS plant's RK4 with its operations in its order: the
    /// step's length is the difference of its end times, as `integration::substeps` has it).
    fn step(&mut self, m: &mut LauncherPlantFmu, log: &mut Logger, h: f64) -> Result<(), f64> {
        let (t, x) = (self.t, self.x);
        let t1 = t + h;
        let h = t1 - t;
        let half = 0.5 * h;
        let k1 = Self::f(m, t, &x);
        let k2 = Self::f(m, t + half, &(x + k1 * half));
        let k3 = Self::f(m, t + half, &(x + k2 * half));
        let k4 = Self::f(m, t + h, &(x + k3 * h));
        self.x = x + (k1 + (k2 + k3) * 2.0 + k4) * (h / 6.0);
        self.t = t1;
        m.set_time(self.t);
        m.set_continuous_states(self.x.as_slice()).unwrap();
        let end = m.completed_integrator_step(true, log).unwrap();
        if end.terminate_simulation {
            return Err(self.t);
        }
        let mut z = [0.0; ME_EVENT_INDICATORS];
        m.get_event_indicators(&mut z).unwrap();
        let state_event = z.iter().zip(&self.z).any(|(a, b)| (*a > 0.0) != (*b > 0.0));
        let time_event = self.next_event.is_some_and(|te| self.t >= te - 1e-12);
        if state_event || time_event || end.enter_event_mode {
            self.events += 1;
            m.enter_event_mode(log).unwrap();
            let info = m.new_discrete_states(log).unwrap();
            if info.terminate_simulation {
                return Err(self.t);
            }
            self.next_event = info.next_event_time;
            if info.values_of_continuous_states_changed {
                m.get_continuous_states(self.x.as_mut_slice());
            }
            m.enter_continuous_time_mode(log).unwrap();
            m.get_event_indicators(&mut z).unwrap();
        }
        self.z = z;
        Ok(())
    }
}

/// The outputs of the ME instance at its present time and states (through the getters'
/// `update_outputs`).
fn outputs(m: &mut LauncherPlantFmu) -> Vec<f64> {
    m.update_outputs();
    (0..OUTPUTS.len()).map(|i| m.get_real(vr::OUTPUT + i as u32).unwrap()).collect()
}

/// Open loop (commands 0), 4 s of the reference lift-off in 200 steps of 20 ms: the RK4
/// loop over the ME trait gives the CS plant's paper state and outputs to rounding errors
/// (bit for bit before ME state 5 became R - a, which rounds differently from R), except
/// the geographic angles (held in the ME state while slaved, re-set by the CS plant after
/// each step), whose outputs agree.
#[test]
fn an_rk4_loop_over_the_trait_flies_the_cs_lift_off() {
    let s = sink();
    let mut log = Logger::new(&s);
    let mut m = initialised(&mut log, [0.0; 3]);
    let mut master = Rk4Master::new(&mut m);
    let mut cs = Plant::new(PlantConfig::reference()).unwrap();
    cs.set_commands(Commands::default());
    let mut worst_name = "";
    let (mut worst_geographic, mut worst_radius, mut worst_relative, mut worst_output) =
        (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    for _ in 0..200 {
        master.step(&mut m, &mut log, 0.02).unwrap();
        cs.step(0.02).unwrap();
        assert_eq!(master.t.to_bits(), cs.time_s().to_bits());
        // ME state 5 is R - a: the radius's rounding differs (an ulp of R is 0.9 nm), and
        // with it the states it feeds, by rounding errors.
        let a = cs.config().earth.equatorial_radius_m;
        worst_radius = worst_radius.max((master.x[5] + a - cs.state_vector()[5]).abs());
        for i in (0..21).filter(|i| !(12..15).contains(i) && *i != 5) {
            let scale = cs.state_vector()[i].abs().max(1.0);
            worst_relative = worst_relative.max((master.x[i] - cs.state_vector()[i]).abs() / scale);
        }
        let ours = outputs(&mut m);
        let theirs = microlauncher_outputs(&cs);
        for (i, row) in OUTPUTS.iter().enumerate() {
            let d = (ours[i] - theirs[i]).abs();
            if row.name.starts_with("attitude.geographic") {
                worst_geographic = worst_geographic.max(d);
            } else if d / theirs[i].abs().max(1.0) > worst_output {
                worst_output = d / theirs[i].abs().max(1.0);
                worst_name = row.name;
            }
        }
    }
    assert!(m.get_real(vr::OUTPUT).unwrap() > 100.0, "the vehicle climbed");
    println!(
        "4 s open loop: {} events; radius within {worst_radius:e} m, the other states within {worst_relative:e} (relative), the outputs {worst_output:e} ({worst_name}), the geographic angles {worst_geographic:e} rad",
        master.events
    );
    // Measured: 2.8e-9 m, 8.6e-15, 1.3e-9 (the altitude; the osculating inclination of the
    // lift-off, e = 1 - 1e-3, as much), 5.4e-14 rad.
    assert!(worst_radius < 8e-9, "{worst_radius:e}");
    assert!(worst_relative < 3e-14, "{worst_relative:e}");
    assert!(worst_output < 4e-9, "{worst_output:e} ({worst_name})");
    assert!(worst_geographic < 2e-13, "{worst_geographic:e}");
}

/// The CS plant's outputs through a CS instance of the same model would need the whole
/// FMU; the plant's own outputs in the FMU's order are those of a plant restored to its
/// state (the block `write_outputs` writes): read through a second model instance.
fn microlauncher_outputs(cs: &Plant) -> Vec<f64> {
    let s = sink();
    let mut log = Logger::new(&s);
    let mut m = initialised(&mut log, [0.0; 3]);
    // The CS plant's state as the ME states (its modes are those of the state).
    let mut x = X::zeros();
    m.get_continuous_states(x.as_mut_slice());
    x.fixed_rows_mut::<21>(0).copy_from(cs.state_vector());
    x[5] -= cs.config().earth.equatorial_radius_m; // ME state 5 is R - a
    m.set_time(cs.time_s());
    m.set_continuous_states(x.as_slice()).unwrap();
    m.enter_event_mode(&mut log).unwrap();
    m.new_discrete_states(&mut log).unwrap();
    outputs(&mut m)
}

/// Open loop with the commands that tumble the vehicle (the CS plant discards the step
/// that ends at 4.60 s): the ME instance terminates at the same step with the reason
/// logged, its states finite.
#[test]
fn a_tumble_terminates_the_simulation() {
    let commands = [0.01, -0.002, 0.003];
    let mut cs = Plant::new(PlantConfig::reference()).unwrap();
    cs.set_commands(Commands { u_l: commands[0], u_m: commands[1], u_n: commands[2] });
    let cs_failure = loop {
        if let Err(f) = cs.step(0.02) {
            break f;
        }
    };
    let s = sink();
    let mut log = Logger::new(&s);
    let mut m = initialised(&mut log, commands);
    let mut master = Rk4Master::new(&mut m);
    let t_end = loop {
        if let Err(t) = master.step(&mut m, &mut log, 0.02) {
            break t;
        }
        assert!(master.t < 10.0, "no failure");
    };
    println!("CS: {cs_failure}; ME terminated at t = {t_end} s");
    let microlauncher::plant::FlightFailure::Tumbling { time_s, .. } = cs_failure else {
        panic!("the CS plant did not tumble: {cs_failure}")
    };
    assert_eq!(t_end.to_bits(), time_s.to_bits());
    assert!(master.x.iter().all(|v| v.is_finite()));
    let mut x = X::zeros();
    m.get_continuous_states(x.as_mut_slice());
    assert!(x.iter().all(|v| v.is_finite()));
}

/// An FMU state of the ME instance (taken mid-flight, serialised and back) restores the
/// time, states and modes: the same derivative bit for bit.
#[test]
fn the_fmu_state_covers_the_model_exchange_instance() {
    let s = sink();
    let mut log = Logger::new(&s);
    let mut m = initialised(&mut log, [0.001, 0.0, 0.0]);
    let mut master = Rk4Master::new(&mut m);
    for _ in 0..50 {
        master.step(&mut m, &mut log, 0.02).unwrap();
    }
    let mut dx = X::zeros();
    m.get_derivatives(dx.as_mut_slice()).unwrap();
    let t_saved = m.get_real(vr::TIME).unwrap();
    let saved = m.save_state();
    let mut bytes = Vec::new();
    LauncherPlantFmu::encode_state(&saved, &mut bytes);
    for _ in 0..20 {
        master.step(&mut m, &mut log, 0.02).unwrap();
    }
    for state in [saved.clone(), LauncherPlantFmu::decode_state(&bytes).unwrap()] {
        m.load_state(&state).unwrap();
        assert_eq!(m.get_real(vr::TIME).unwrap().to_bits(), t_saved.to_bits());
        let mut again = X::zeros();
        m.get_derivatives(again.as_mut_slice()).unwrap();
        assert_eq!(again.map(f64::to_bits), dx.map(f64::to_bits));
    }
}

/// The value reference of the plant's scalar Real parameter `name`.
fn param(name: &str) -> u32 {
    launcher_models::launcher_plant::params::REAL_PARAM_ROWS
        .iter()
        .find(|r| r.name == name)
        .unwrap_or_else(|| panic!("{name}"))
        .value_reference
}

/// A tumbling coast in orbit (a general start at 300 km, 7.6 km/s east, rolled by 83 deg, the
/// engine cut off at the start, a body rate of 0.8 rad/s about y; no tumbling or decay check): the start-frame yaw
/// and the sideslip pass 80 deg again and again, so the ME instance goes through its *start
/// slaved* and *aero slaved* modes (events that re-initialise the angles) where the CS plant
/// re-initialises after each sub-step. The RK4 loop over the trait at 20 ms stays with the CS
/// plant: the inertial position and the NED attitude (both defined whatever the angle sets).
#[test]
fn a_tumbling_coast_goes_through_the_angle_modes_as_the_cs_plant() {
    let s = sink();
    let mut log = Logger::new(&s);
    let setup = |m: &mut LauncherPlantFmu| {
        for (name, v) in [
            ("failure.tumbling_incidence", std::f64::consts::PI),
            ("failure.reentry_altitude", 0.0),
            ("initial.general.geodetic_latitude", 0.3),
            ("initial.general.longitude", 0.1),
            ("initial.general.altitude", 300e3),
            ("initial.general.velocity_ned.north", 100.0),
            ("initial.general.velocity_ned.east", 7600.0),
            ("initial.general.velocity_ned.down", 0.0),
            ("initial.general.attitude_ned.yaw", 1.5),
            ("initial.general.attitude_ned.pitch", 0.02),
            ("initial.general.attitude_ned.roll", -1.45),
            ("initial.general.body_rate_wrt_earth.p", 0.0),
            ("initial.general.body_rate_wrt_earth.q", 0.8),
            ("initial.general.body_rate_wrt_earth.r", 0.0),
        ] {
            m.set_real(param(name), v).unwrap();
        }
        m.set_integer(vr::INITIAL_MODE, launcher_models::launcher_plant::INITIAL_MODE_GENERAL).unwrap();
        m.set_boolean(vr::CUTOFF, true).unwrap();
    };
    let ctx =
        InstantiateContext { instance_name: "me".into(), resource_location: None, visible: false, logging_on: false };
    let mut m = LauncherPlantFmu::instantiate(&ctx).unwrap();
    m.instantiated_for_model_exchange();
    setup(&mut m);
    m.enter_initialization(0.0, None, &mut log).unwrap();
    m.exit_initialization(&mut log).unwrap();
    assert!(!m.new_discrete_states(&mut log).unwrap().terminate_simulation);
    m.enter_continuous_time_mode(&mut log).unwrap();
    let mut cs = LauncherPlantFmu::instantiate(&ctx).unwrap();
    setup(&mut cs);
    cs.enter_initialization(0.0, None, &mut log).unwrap();
    cs.exit_initialization(&mut log).unwrap();

    let names = [
        "position_eci.x",
        "position_eci.y",
        "position_eci.z",
        "attitude_ned.yaw",
        "attitude_ned.pitch",
        "attitude_ned.roll",
    ];
    let vrs: Vec<u32> = names
        .iter()
        .map(|n| LauncherPlantFmu::variables().into_iter().find(|v| v.name == *n).unwrap().value_reference)
        .collect();
    let mut master = Rk4Master::new(&mut m);
    let (mut worst_m, mut worst_rad, mut modes_seen) = (0.0f64, 0.0f64, [false; 2]);
    for k in 0..1500 {
        master.step(&mut m, &mut log, 0.02).unwrap();
        assert!(matches!(cs.do_step(k as f64 * 0.02, 0.02, &mut log), fmi2_export::StepOutcome::Ok));
        m.update_outputs();
        for (i, &r) in vrs.iter().enumerate() {
            let (a, b) = (m.get_real(r).unwrap(), cs.get_real(r).unwrap());
            if i < 3 {
                worst_m = worst_m.max((a - b).abs());
            } else {
                // Angles in (-pi, pi]: compared on the circle.
                worst_rad = worst_rad.max(microlauncher::frames::wrap_pi(a - b).abs());
            }
        }
        let yaw = cs.plant().unwrap().state_vector()[10].abs();
        let sideslip = cs.plant().unwrap().state_vector()[16].abs();
        modes_seen[0] |= yaw > 80f64.to_radians();
        modes_seen[1] |= sideslip > 80f64.to_radians();
    }
    println!(
        "30 s tumbling coast: {} events; position within {worst_m:e} m, NED attitude within {worst_rad:e} rad; psi/beta* past 80 deg: {modes_seen:?}",
        master.events
    );
    assert!(modes_seen[0] && modes_seen[1], "the coast must pass both thresholds: {modes_seen:?}");
    assert!(master.events >= 4, "{} events", master.events);
    // Measured: 32 events, 9.3e-9 m, 3.0e-8 rad (the CS plant's re-initialisation after each
    // sub-step against the ME modes' exact angles).
    assert!(worst_m < 3e-8 && worst_rad < 1e-7, "{worst_m:e} m, {worst_rad:e} rad");
}

/// Every ME state and derivative variable reads as a number in every state a master reads
/// variables (libcosim's observers read all of them in Initialization Mode; an error there
/// aborted its execution): before the plant exists, those of the plant the parameters start;
/// in Co-Simulation, those of the CS plant's state and right-hand side.
#[test]
fn the_state_variables_read_in_initialization_and_co_simulation() {
    let s = sink();
    let mut log = Logger::new(&s);
    let ctx =
        InstantiateContext { instance_name: "cs".into(), resource_location: None, visible: false, logging_on: false };
    let mut m = LauncherPlantFmu::instantiate(&ctx).unwrap();
    m.enter_initialization(0.0, None, &mut log).unwrap();
    let read = |m: &LauncherPlantFmu| -> Vec<f64> {
        (0..ME_STATE_LEN as u32)
            .flat_map(|i| {
                [
                    launcher_models::launcher_plant::model_exchange::STATE + i,
                    launcher_models::launcher_plant::model_exchange::DERIVATIVE + i,
                ]
            })
            .map(|r| m.get_real(r).unwrap())
            .collect()
    };
    let before = read(&m);
    assert!(before.iter().all(|v| v.is_finite()), "{before:?}");
    m.exit_initialization(&mut log).unwrap();
    assert_eq!(read(&m), before, "the plant the parameters start is the one initialised");
    assert!(matches!(m.do_step(0.0, 0.02, &mut log), fmi2_export::StepOutcome::Ok));
    let after = read(&m);
    assert_ne!(after, before);
    // State 0 is the CS plant's speed, state 5 its R - a.
    let plant = m.plant().unwrap();
    assert_eq!(after[0], plant.state_vector()[0]);
    assert_eq!(after[10], plant.state_vector()[5] - plant.config().earth.equatorial_radius_m);
}
