//! The LauncherPlant's Model Exchange evaluation, `set_time` + `set_continuous_states` +
//! `get_derivatives` (what `fmi2SetTime`, `fmi2SetContinuousStates` and
//! `fmi2GetDerivatives` call), allocates nothing on the heap: a counting global allocator
//! counts every allocation on this thread over 800 evaluations along the first 4 s of the
//! open-loop lift-off (geographic angles slaved), and over the event indicators
//! and the integrator-step check.
#![allow(unsafe_code)] // a counting global allocator

#[path = "../../../tests/common/counting_alloc.rs"]
mod counting_alloc;

use counting_alloc::allocations_in;
use fmi2_export::logging::LogSink;
use fmi2_export::{FmiModel, InstantiateContext, Logger, ModelExchange};
use launcher_models::launcher_plant::LauncherPlantFmu;
use microlauncher::plant::model_exchange::{ME_EVENT_INDICATORS, ME_STATE_LEN};

#[test]
fn a_model_exchange_evaluation_allocates_nothing() {
    let sink = LogSink::without_logger("me-alloc", LauncherPlantFmu::log_categories());
    let mut log = Logger::new(&sink);
    let ctx =
        InstantiateContext { instance_name: "me".into(), resource_location: None, visible: false, logging_on: false };
    let mut m = LauncherPlantFmu::instantiate(&ctx).unwrap();
    m.instantiated_for_model_exchange();
    m.enter_initialization(0.0, None, &mut log).unwrap();
    m.exit_initialization(&mut log).unwrap();
    m.new_discrete_states(&mut log).unwrap();
    m.enter_continuous_time_mode(&mut log).unwrap();
    let mut x = [0.0; ME_STATE_LEN];
    let mut dx = [0.0; ME_STATE_LEN];
    let mut z = [0.0; ME_EVENT_INDICATORS];
    m.get_continuous_states(&mut x);

    // Explicit Euler at 5 ms: the states move as in flight (the evaluation's cost and path
    // are what is counted, not the accuracy).
    let h = 0.005;
    let (allocations, ()) = allocations_in(|| {
        for k in 0..800 {
            let t = k as f64 * h;
            m.set_time(t);
            m.set_continuous_states(&x).unwrap();
            m.get_derivatives(&mut dx).unwrap();
            for i in 0..ME_STATE_LEN {
                x[i] += h * dx[i];
            }
            if k % 10 == 0 {
                m.get_event_indicators(&mut z).unwrap();
                let end = m.completed_integrator_step(true, &mut log).unwrap();
                assert!(!end.terminate_simulation);
            }
        }
    });
    println!("4 s of ME evaluations: speed {:.1} m/s, {allocations} allocations", x[0]);
    assert!(x[0] > 50.0, "the vehicle flew: {}", x[0]);
    assert_eq!(allocations, 0);
}
