//! The timing both sides of the coupling share: the reference communication step, which
//! the in-process mission ([`crate::mission`]) flies and both FMU models declare as their
//! `<DefaultExperiment stepSize>`, without the models importing the mission.

/// The communication step of the reference mission [s]: the controller samples at 50 Hz.
///
/// With the Gauss-Seidel coupling the loop's delay is the zero-order hold's h/2 = 10 ms; the
/// final orbit and the figures' quantities agree with those at 10, 5 and 2.5 ms to within
/// what the injection itself varies (README, "Sampling rate"). With the Jacobi coupling
/// the command is one step late (a delay of 1.5 h): that loop needs h = 10 ms (at 20 ms the
/// vehicle tumbles at the end of the stage-1 burn).
pub const REFERENCE_STEP_S: f64 = 0.02;
