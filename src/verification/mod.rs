//! Independent formulations used as oracles in the tests.
//!
//! - [`cartesian`]: the same vehicle integrated in ECI Cartesian coordinates with a
//!   quaternion attitude, its own gravitation, geodetic height, local frames, angle
//!   read-outs and RK4; it shares the vehicle's loads, tables and actuator lag, the
//!   atmosphere and the Earth's numbers with the paper's formulation (see its docs).

pub mod cartesian;
