//! Physical constants of the Earth and of the air, in SI units (m, kg, s, K, rad).
//!
//! The Earth figures are WGS-84 (radius, GM, rotation rate, flattening) with the EGM
//! value of J2 used by the reference vehicle (see `reference-vehicle.md`); the air
//! figures are those of the U.S. Standard Atmosphere 1976 (US-76). The Earth-fixed
//! frame these constants refer to has its z axis along the Earth's rotation axis
//! (towards the North pole).

/// WGS-84 equatorial radius `a` \[m\]; also the reference radius `R` of the J2 term.
pub const EARTH_EQUATORIAL_RADIUS_M: f64 = 6_378_137.0;

/// WGS-84 gravitational parameter `mu = G M` of the Earth, atmosphere included \[m^3/s^2\].
pub const EARTH_GM_M3_S2: f64 = 3.986004418e14;

/// Rotation rate of the Earth relative to inertial space `Omega` \[rad/s\]
/// (the rotation vector is `+Omega` along the Earth-fixed z axis).
pub const EARTH_ROTATION_RATE_RAD_S: f64 = 7.292115e-5;

/// Second zonal harmonic `J2` of the Earth's gravity field (unnormalised, dimensionless).
pub const EARTH_J2: f64 = 1.08263e-3;

/// Standard acceleration of gravity `g0` \[m/s^2\]: used for the geopotential metre of
/// US-76 and to convert specific impulse (s) into effective exhaust velocity.
pub const STANDARD_GRAVITY_M_S2: f64 = 9.80665;

/// WGS-84 flattening `f = 1 / 298.257223563` of the reference ellipsoid (dimensionless).
pub const WGS84_FLATTENING: f64 = 1.0 / 298.257223563;

/// Effective Earth radius `r0` of US-76 \[m\], used in the geopotential conversion
/// `H = r0 Z / (r0 + Z)` (H geopotential, Z geometric altitude).
pub const US76_GEOPOTENTIAL_RADIUS_M: f64 = 6_356_766.0;

/// Specific gas constant of sea-level air `R = R* / M0` of US-76 \[J/(kg K)\]
/// (R* = 8314.32 J/(kmol K), M0 = 28.96442 kg/kmol).
pub const AIR_GAS_CONSTANT_J_KG_K: f64 = 287.05287;

/// Ratio of specific heats `gamma = cp / cv` of air (dimensionless), as in US-76 eq. (50).
pub const AIR_HEAT_CAPACITY_RATIO: f64 = 1.4;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn derived_values_are_consistent() {
        // R = R*/M0 as US-76 defines it.
        let r = 8314.32 / 28.96442;
        assert!((AIR_GAS_CONSTANT_J_KG_K - r).abs() / r < 1e-7);
        // Inverse flattening.
        assert!((1.0 / WGS84_FLATTENING - 298.257223563).abs() < 1e-9);
        // WGS-84 polar radius b = a (1 - f) = 6 356 752.3142 m.
        let b = EARTH_EQUATORIAL_RADIUS_M * (1.0 - WGS84_FLATTENING);
        assert!((b - 6_356_752.314_2).abs() < 1e-3);
    }
}
