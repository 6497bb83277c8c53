//! The environment of the launcher: Earth constants, J2 gravity, Earth rotation and
//! the atmosphere.
//!
//! # Frames and units
//!
//! All quantities are SI (m, kg, s, K, Pa, rad). Gravity and the rotation vector are
//! expressed in an Earth-centred frame whose z axis is the Earth's rotation axis
//! (towards the North pole): the Earth-fixed frame, or an inertial frame sharing its z
//! axis (J2 gravity is axisymmetric, so both see the same formulas). The spherical
//! gravity form uses the geocentric radius and the **geocentric** latitude; its
//! components are along the local outward radial and north directions. The atmosphere
//! takes the geometric altitude \[m\]; the plant gives it the height above the ellipsoid.
//!
//! # Contents
//!
//! - [`constants`]: WGS-84 Earth figures, J2, g0, the US-76 radius and air constants.
//! - [`earth`]: the Earth of a run as one validated value ([`EarthModel`]: GM, J2,
//!   equatorial radius, flattening, rotation rate; the reference mission's by default) and
//!   the geodetic conversions (Vermeille's closed form: latitude and height above the
//!   WGS-84 ellipsoid from a position, and back).
//! - [`atmosphere`]: US Standard Atmosphere 1976 to 86 km, extended above with
//!   Vallado's exponential density and the US-76 upper temperature profile
//!   ([`us76`], [`AtmosphereSample`]).
//! - [`gravity`]: J2 gravity in radial/north components ([`j2_gravity`]) and in
//!   Cartesian form ([`j2_gravity_cartesian`], the oracle's gravity), the J2 potential
//!   ([`j2_potential_m2_s2`], for energy checks) and the Earth's rotation vector
//!   ([`earth_rotation_vector_rad_s`]).

pub mod atmosphere;
pub mod constants;
pub mod earth;
pub mod gravity;

pub use atmosphere::{geometric_altitude_m, geopotential_altitude_m, us76, AtmosphereSample};
pub use constants::*;
pub use earth::{EarthModel, Geodetic};
pub use gravity::{
    earth_rotation_vector_rad_s, j2_gravity, j2_gravity_cartesian, j2_potential_m2_s2, GravityComponents,
};
