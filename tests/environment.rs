//! Integration checks of the public `environment` API (paths, re-exports, headline values).

use microlauncher::environment::{
    self, earth_rotation_vector_rad_s, geometric_altitude_m, geopotential_altitude_m, j2_gravity, j2_gravity_cartesian,
    j2_potential_m2_s2, us76, AtmosphereSample, GravityComponents,
};
use nalgebra::Vector3;

#[test]
fn public_api_headline_values() {
    for (label, z) in [
        ("0 m", 0.0),
        ("11 km'", geometric_altitude_m(11_000.0)),
        ("32 km'", geometric_altitude_m(32_000.0)),
        ("86 km", 86_000.0),
        ("100 km", 100_000.0),
        ("200 km", 200_000.0),
        ("500 km", 500_000.0),
    ] {
        let s: AtmosphereSample = us76(z);
        println!(
            "{label:>7}: T {:.4} K  p {:.6e} Pa  rho {:.6e} kg/m^3  a {:.3} m/s",
            s.temperature_k, s.pressure_pa, s.density_kg_m3, s.speed_of_sound_m_s
        );
    }
    let s = us76(86_000.0);
    assert!((s.temperature_k - 186.87).abs() < 0.01);
    assert!((geopotential_altitude_m(geometric_altitude_m(32_000.0)) - 32_000.0).abs() < 1e-8);

    let g: GravityComponents = j2_gravity(environment::EARTH_EQUATORIAL_RADIUS_M, 0.0);
    let omega = earth_rotation_vector_rad_s();
    let r = Vector3::new(environment::EARTH_EQUATORIAL_RADIUS_M, 0.0, 0.0);
    let centrifugal = -omega.cross(&omega.cross(&r));
    let effective = (j2_gravity_cartesian(&r) + centrifugal).norm();
    println!("g(R, equator) = {:.6} m/s^2, effective {:.6} m/s^2", -g.radial_m_s2, effective);
    assert!((-g.radial_m_s2 - 9.8142).abs() < 1e-4);
    assert!((effective - 9.7803).abs() < 1e-4);
    assert!(j2_potential_m2_s2(&r) > 0.0);
}
