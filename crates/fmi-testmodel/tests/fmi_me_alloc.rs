//! The Model Exchange calls of an integrator's step allocate nothing: fmi2SetTime,
//! fmi2SetContinuousStates, fmi2GetDerivatives, fmi2GetEventIndicators and
//! fmi2CompletedIntegratorStep, counted by a global allocator of this test binary (one test
//! only, so that no other test allocates meanwhile).
#![allow(unsafe_code)] // FMI C ABI and a counting global allocator

mod common;
use common::*;
use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        // SAFETY: forwarded with the caller's layout.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: forwarded with the caller's pointer and layout.
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn an_integrator_step_allocates_nothing() {
    let f = Fmu::new_me();
    unsafe {
        assert_eq!(fmi2SetupExperiment(f.c, fmi2False, 0.0, 0.0, fmi2False, 0.0), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(f.c), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(f.c), fmi2OK);
        let mut info = fmi2EventInfo::default();
        assert_eq!(fmi2NewDiscreteStates(f.c, &mut info), fmi2OK);
        assert_eq!(fmi2EnterContinuousTimeMode(f.c), fmi2OK);
        let (mut x, mut dx, mut z) = ([0.0; 2], [0.0; 2], [0.0; 1]);
        assert_eq!(fmi2GetContinuousStates(f.c, x.as_mut_ptr(), 2), fmi2OK);
        let (mut enter, mut terminate) = (fmi2False, fmi2False);
        let before = ALLOCATIONS.load(Ordering::Relaxed);
        let h = 1e-3;
        for i in 0..1000 {
            assert_eq!(fmi2SetTime(f.c, i as f64 * h), fmi2OK);
            assert_eq!(fmi2SetContinuousStates(f.c, x.as_ptr(), 2), fmi2OK);
            assert_eq!(fmi2GetDerivatives(f.c, dx.as_mut_ptr(), 2), fmi2OK);
            assert_eq!(fmi2GetEventIndicators(f.c, z.as_mut_ptr(), 1), fmi2OK);
            x = [x[0] + h * dx[0], x[1] + h * dx[1]];
            assert_eq!(fmi2CompletedIntegratorStep(f.c, fmi2True, &mut enter, &mut terminate), fmi2OK);
        }
        let during = ALLOCATIONS.load(Ordering::Relaxed) - before;
        assert_eq!(during, 0, "{during} allocations in 1000 integrator steps");
        // The counter counts: a refused call allocates its log line.
        let nan = [f64::NAN, 0.0];
        assert_eq!(fmi2SetContinuousStates(f.c, nan.as_ptr(), 2), fmi2Error);
        assert!(ALLOCATIONS.load(Ordering::Relaxed) > before);
    }
}
