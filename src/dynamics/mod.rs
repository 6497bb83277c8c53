//! The paper's 6DOF equations of motion.
//!
//! - [`state`]: the named state vector (translational states in the quasi-velocity frame
//!   and spherical coordinates, body rates, both Euler-angle sets, aerodynamic angles,
//!   actuator deflections).
//! - [`aero_tables`]: relation (10)'s Mach tables with the Hermite slopes computed once
//!   (the right-hand side's path; the same numbers as the vehicle's own interpolation).
//! - [`loads`]: forces and moments in body axes (relations (10)-(12)) and rotational
//!   dynamics (9), shared with the independent oracle.
//! - [`rhs`]: the right-hand side: the derived translational equations, kinematics (4),
//!   Euler kinematics (13)-(20), aerodynamic angles (21)-(25), actuators (36).
//! - [`cartesian`]: the formulation the plant integrates at rest and along the vertical
//!   (ECI position and velocity, quaternion), with the conversions to and from the paper's
//!   state.
//!
//! Units are SI throughout; angles in radians.

pub mod aero_tables;
pub mod cartesian;
pub mod loads;
pub mod rhs;
pub mod state;

pub use rhs::{evaluate, Evaluation, FormulationSettings, GravityModel, LaunchFrames, LaunchSite, RhsContext};
pub use state::{PaperState, StateVector, STATE_LEN};
