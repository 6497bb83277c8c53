//! Earth gravity with the J2 zonal harmonic, and the Earth's rotation vector.
//!
//! # Frames, units
//!
//! - Cartesian forms: any Earth-centred frame whose **z axis is the Earth's rotation
//!   axis** (towards the North pole); x and y in the equatorial plane. Gravity from J2 is
//!   axisymmetric, so the same formulas hold in the Earth-fixed frame and in an
//!   Earth-centred inertial frame sharing its z axis. Positions in m, accelerations in
//!   m/s^2, potential in m^2/s^2 (J/kg).
//! - Spherical form: geocentric radius `r` \[m\] and geocentric latitude `phi` \[rad\]
//!   (angle between the position vector and the equatorial plane, **not** the geodetic
//!   latitude); components along the local radial (outward) and north unit vectors.
//!
//! Constants: `mu` = [`EARTH_GM_M3_S2`], `R` = [`EARTH_EQUATORIAL_RADIUS_M`],
//! `J2` = [`EARTH_J2`], `Omega` = [`EARTH_ROTATION_RATE_RAD_S`].
//!
//! The potential is `U = mu/r [1 - J2 (R/r)^2 P2(sin phi)]`, `P2(x) = (3x^2 - 1)/2`,
//! with the sign convention `g = grad U` (U positive, gravity pointing down the
//! gradient of `-U`). [`j2_gravity`] and [`j2_gravity_cartesian`] are written
//! independently from their own textbook formulas (the Cartesian one is the oracle's
//! gravity) and are cross-checked in the tests, as is `grad U`.

use nalgebra::Vector3;

use super::constants::{EARTH_EQUATORIAL_RADIUS_M, EARTH_GM_M3_S2, EARTH_J2, EARTH_ROTATION_RATE_RAD_S};
use super::earth::EarthModel;

/// Gravity components in the local radial/north directions \[m/s^2\].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GravityComponents {
    /// Component along the outward radial unit vector (negative: gravity pulls in).
    pub radial_m_s2: f64,
    /// Component along the local north unit vector (tangent to the meridian, positive
    /// towards the North pole). With J2 it is negative in the northern hemisphere and
    /// positive in the southern one: the equatorial bulge pulls towards the equator.
    pub north_m_s2: f64,
}

/// J2 gravity in radial and north components at geocentric radius `radius_m` \[m\] and
/// geocentric latitude `geocentric_latitude_rad` \[rad\]:
///
/// `g_r = -mu/r^2 [1 - 1.5 J2 (R/r)^2 (3 sin^2 phi - 1)]`,
/// `g_north = -3 mu J2 R^2 sin phi cos phi / r^4`.
pub fn j2_gravity(radius_m: f64, geocentric_latitude_rad: f64) -> GravityComponents {
    let (s, c) = geocentric_latitude_rad.sin_cos();
    j2_gravity_sc(radius_m, s, c)
}

/// [`j2_gravity`] from the sine and cosine of the geocentric latitude (the reference
/// Earth's [`EarthModel::j2_gravity_sc`]).
#[inline]
pub fn j2_gravity_sc(radius_m: f64, s: f64, c: f64) -> GravityComponents {
    EarthModel::reference().j2_gravity_sc(radius_m, s, c)
}

/// J2 gravitational acceleration \[m/s^2\] at `position_m` \[m\] in an Earth-centred frame
/// with z along the rotation axis:
///
/// `a_x = -mu x/r^3 [1 + 1.5 J2 (R/r)^2 (1 - 5 z^2/r^2)]`, `a_y` likewise with y,
/// `a_z = -mu z/r^3 [1 + 1.5 J2 (R/r)^2 (3 - 5 z^2/r^2)]`.
///
/// Singular at the origin (returns non-finite values there).
pub fn j2_gravity_cartesian(position_m: &Vector3<f64>) -> Vector3<f64> {
    EarthModel::reference().j2_gravity_cartesian(position_m)
}

/// J2 gravitational potential `U = mu/r [1 - J2 (R/r)^2 P2(z/r)]` \[m^2/s^2\] at
/// `position_m` \[m\] (z along the rotation axis), with `P2(x) = (3 x^2 - 1) / 2` and the
/// sign such that the acceleration is `+grad U`. The specific mechanical energy of a
/// coasting body in the inertial frame is then `v^2/2 - U` (conserved).
pub fn j2_potential_m2_s2(position_m: &Vector3<f64>) -> f64 {
    let re = EARTH_EQUATORIAL_RADIUS_M;
    let r2 = position_m.norm_squared();
    let r = r2.sqrt();
    let sin_phi = position_m.z / r;
    let p2 = 0.5 * (3.0 * sin_phi * sin_phi - 1.0);
    EARTH_GM_M3_S2 / r * (1.0 - EARTH_J2 * re * re / r2 * p2)
}

/// The Earth's rotation vector relative to inertial space, `[0, 0, Omega]` \[rad/s\], in
/// any Earth-centred frame whose z axis is the rotation axis.
pub fn earth_rotation_vector_rad_s() -> Vector3<f64> {
    Vector3::new(0.0, 0.0, EARTH_ROTATION_RATE_RAD_S)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_rng::Rng;

    /// 20 positions from the surface to 3000 km, all latitudes and longitudes:
    /// (r, geocentric latitude, longitude).
    fn positions() -> Vec<(f64, f64, f64)> {
        let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
        (0..20)
            .map(|_| {
                let r = EARTH_EQUATORIAL_RADIUS_M - 30_000.0 + 3.0e6 * rng.unit();
                let lat = (rng.unit() - 0.5) * std::f64::consts::PI;
                let lon = (rng.unit() - 0.5) * 2.0 * std::f64::consts::PI;
                (r, lat, lon)
            })
            .collect()
    }

    #[test]
    fn equatorial_surface_values() {
        let g = j2_gravity(EARTH_EQUATORIAL_RADIUS_M, 0.0);
        assert!((g.radial_m_s2.abs() - 9.8142).abs() < 1e-4, "{}", g.radial_m_s2);
        assert!(g.radial_m_s2 < 0.0);
        assert_eq!(g.north_m_s2, 0.0);
        let omega = EARTH_ROTATION_RATE_RAD_S;
        let effective = g.radial_m_s2.abs() - omega * omega * EARTH_EQUATORIAL_RADIUS_M;
        assert!((effective - 9.7803).abs() < 1e-4, "{effective}");
        let a = j2_gravity_cartesian(&Vector3::new(EARTH_EQUATORIAL_RADIUS_M, 0.0, 0.0));
        assert!((a.norm() - 9.8142).abs() < 1e-4);
    }

    #[test]
    fn north_component_points_to_the_equator() {
        let r = EARTH_EQUATORIAL_RADIUS_M + 500e3;
        assert!(j2_gravity(r, 0.7).north_m_s2 < 0.0);
        assert!(j2_gravity(r, -0.7).north_m_s2 > 0.0);
        assert!(j2_gravity(r, std::f64::consts::FRAC_PI_2).north_m_s2.abs() < 1e-15);
    }

    #[test]
    fn spherical_and_cartesian_forms_agree() {
        for (r, lat, lon) in positions() {
            let (sp, cp) = lat.sin_cos();
            let (sl, cl) = lon.sin_cos();
            let up = Vector3::new(cp * cl, cp * sl, sp);
            let north = Vector3::new(-sp * cl, -sp * sl, cp);
            let g = j2_gravity(r, lat);
            let from_spherical = up * g.radial_m_s2 + north * g.north_m_s2;
            let cartesian = j2_gravity_cartesian(&(up * r));
            let err = (from_spherical - cartesian).norm() / cartesian.norm();
            assert!(err < 1e-12, "r {r} lat {lat} lon {lon}: {err:e}");
        }
    }

    #[test]
    fn cartesian_is_the_gradient_of_the_potential() {
        let h = 10.0;
        for (r, lat, lon) in positions() {
            let (sp, cp) = lat.sin_cos();
            let (sl, cl) = lon.sin_cos();
            let p = Vector3::new(cp * cl, cp * sl, sp) * r;
            let mut grad = Vector3::zeros();
            for i in 0..3 {
                let mut e = Vector3::zeros();
                e[i] = h;
                grad[i] = (j2_potential_m2_s2(&(p + e)) - j2_potential_m2_s2(&(p - e))) / (2.0 * h);
            }
            let a = j2_gravity_cartesian(&p);
            let err = (grad - a).norm() / a.norm();
            assert!(err < 1e-7, "r {r} lat {lat} lon {lon}: {err:e}");
        }
    }

    #[test]
    fn potential_reduces_to_point_mass_far_away() {
        let p = Vector3::new(1e9, 2e9, -3e9);
        let u = j2_potential_m2_s2(&p);
        let point = EARTH_GM_M3_S2 / p.norm();
        assert!(((u - point) / point).abs() < 1e-8);
    }

    #[test]
    fn rotation_vector() {
        let w = earth_rotation_vector_rad_s();
        assert_eq!(w, Vector3::new(0.0, 0.0, 7.292115e-5));
        // Sidereal day 86164.1 s.
        assert!((2.0 * std::f64::consts::PI / w.z - 86_164.1).abs() < 0.1);
    }
}
