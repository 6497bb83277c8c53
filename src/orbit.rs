//! Osculating (two-body) orbital elements from an inertial position and velocity.
//!
//! Inertial frame: ECI with z along the Earth's axis. The elements use the point-mass GM
//! only (J2 is not in the osculating conversion), which is the usual convention for an
//! injection target. Altitudes are above the equatorial radius.

use nalgebra::Vector3;

use crate::environment::constants::{EARTH_EQUATORIAL_RADIUS_M, EARTH_GM_M3_S2};

/// Osculating elements.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct OrbitalElements {
    /// Semi-major axis a [m]; negative for a hyperbola.
    pub semi_major_axis_m: f64,
    /// Eccentricity e.
    pub eccentricity: f64,
    /// Inclination i [rad], from the polar component of the angular momentum.
    pub inclination_rad: f64,
    /// Perigee altitude a(1 - e) - R_e [m].
    pub perigee_altitude_m: f64,
    /// Apogee altitude a(1 + e) - R_e [m]; infinite for an open orbit.
    pub apogee_altitude_m: f64,
    /// Eccentric anomaly E [rad] (relations (31)-(32) call it psi), in (-pi, pi].
    pub eccentric_anomaly_rad: f64,
    /// Specific orbital energy v^2/2 - mu/r [J/kg].
    pub specific_energy_j_kg: f64,
}

/// Elements of the osculating orbit through `r_eci_m`, `v_eci_m_s` on the reference Earth.
pub fn elements_from_state(r_eci_m: &Vector3<f64>, v_eci_m_s: &Vector3<f64>) -> OrbitalElements {
    elements_from_state_on(EARTH_GM_M3_S2, EARTH_EQUATORIAL_RADIUS_M, r_eci_m, v_eci_m_s)
}

/// Elements of the osculating orbit through `r_eci_m`, `v_eci_m_s` for the gravitational
/// parameter `gm_m3_s2` [m^3/s^2], the altitudes above `equatorial_radius_m` [m].
pub fn elements_from_state_on(
    gm_m3_s2: f64,
    equatorial_radius_m: f64,
    r_eci_m: &Vector3<f64>,
    v_eci_m_s: &Vector3<f64>,
) -> OrbitalElements {
    let mu = gm_m3_s2;
    let r = r_eci_m.norm();
    let v2 = v_eci_m_s.norm_squared();
    let energy = 0.5 * v2 - mu / r;
    let h = r_eci_m.cross(v_eci_m_s);
    let e_vec = v_eci_m_s.cross(&h) / mu - r_eci_m / r;
    let e = e_vec.norm();
    let a = -mu / (2.0 * energy);
    let inclination_rad = (h.z / h.norm()).clamp(-1.0, 1.0).acos();
    let (perigee, apogee) = if e < 1.0 {
        (a * (1.0 - e) - equatorial_radius_m, a * (1.0 + e) - equatorial_radius_m)
    } else {
        let p = h.norm_squared() / mu;
        (p / (1.0 + e) - equatorial_radius_m, f64::INFINITY)
    };
    // Eccentric anomaly: e cos E = 1 - r/a, e sin E = r.v / sqrt(mu a).
    let eccentric_anomaly_rad = if e < 1.0 && a > 0.0 {
        let rv = r_eci_m.dot(v_eci_m_s);
        (rv / (mu * a).sqrt()).atan2(1.0 - r / a)
    } else {
        0.0
    };
    OrbitalElements {
        semi_major_axis_m: a,
        eccentricity: e,
        inclination_rad,
        perigee_altitude_m: perigee,
        apogee_altitude_m: apogee,
        eccentric_anomaly_rad,
        specific_energy_j_kg: energy,
    }
}

/// Period of a closed orbit of semi-major axis `a` [s].
pub fn period_s(semi_major_axis_m: f64) -> f64 {
    2.0 * std::f64::consts::PI * (semi_major_axis_m.powi(3) / EARTH_GM_M3_S2).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn circular_orbit_at_496_km() {
        let r = EARTH_EQUATORIAL_RADIUS_M + 496e3;
        let v = (EARTH_GM_M3_S2 / r).sqrt();
        assert!((v - 7614.8).abs() < 0.5, "{v}");
        assert!((period_s(r) - 5672.0).abs() < 2.0);
        // Polar-ish orbit inclined 80 deg.
        let i = 80f64.to_radians();
        let el = elements_from_state(&Vector3::new(r, 0.0, 0.0), &Vector3::new(0.0, v * i.cos(), v * i.sin()));
        assert!(el.eccentricity < 1e-12);
        assert!((el.inclination_rad - i).abs() < 1e-12);
        assert!((el.perigee_altitude_m - 496e3).abs() < 1e-3);
        assert!((el.apogee_altitude_m - 496e3).abs() < 1e-3);
    }

    #[test]
    fn elliptic_orbit_perigee_apogee_and_anomaly() {
        let (rp, ra) = (EARTH_EQUATORIAL_RADIUS_M + 200e3, EARTH_EQUATORIAL_RADIUS_M + 800e3);
        let a = 0.5 * (rp + ra);
        let vp = (EARTH_GM_M3_S2 * (2.0 / rp - 1.0 / a)).sqrt();
        let el = elements_from_state(&Vector3::new(rp, 0.0, 0.0), &Vector3::new(0.0, vp, 0.0));
        assert!((el.semi_major_axis_m - a).abs() < 1e-6 * a);
        assert!((el.eccentricity - (ra - rp) / (ra + rp)).abs() < 1e-12);
        assert!((el.perigee_altitude_m - 200e3).abs() < 1e-3);
        assert!((el.apogee_altitude_m - 800e3).abs() < 1e-2);
        assert!(el.eccentric_anomaly_rad.abs() < 1e-9);
        assert!(el.inclination_rad.abs() < 1e-12);
        // At apogee, E = pi.
        let va = (EARTH_GM_M3_S2 * (2.0 / ra - 1.0 / a)).sqrt();
        let el = elements_from_state(&Vector3::new(-ra, 0.0, 0.0), &Vector3::new(0.0, -va, 0.0));
        assert!((el.eccentric_anomaly_rad.abs() - std::f64::consts::PI).abs() < 1e-9);
    }
}
