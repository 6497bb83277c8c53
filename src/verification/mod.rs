//! Independent formulations used as oracles in the tests.
//!
//! - [`cartesian`]: the same forces and moments integrated in ECI Cartesian coordinates
//!   with a quaternion attitude; it shares only the loads and the actuator lag with the
//!   paper's formulation.

pub mod cartesian;
