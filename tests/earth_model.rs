//! The WGS-84 Earth model (issue 17, item 1): the geodetic conversion against closed forms
//! and against points built forward from (latitude, height), the configuration's
//! validation, and the plant's use of it (the atmosphere at the height above the
//! ellipsoid; the geodetic and geocentric outputs).

use microlauncher::dynamics::PaperState;
use microlauncher::environment::atmosphere::us76;
use microlauncher::environment::earth::EarthModel;
use microlauncher::plant::{Plant, PlantConfig};
use microlauncher::verification::cartesian::oracle_geodetic;
use nalgebra::Vector3;

const HEIGHTS_M: [f64; 9] = [-100e3, -5e3, -1.0, 0.0, 1.0, 9144.0, 100e3, 500e3, 1000e3];

fn latitudes_deg() -> Vec<f64> {
    let mut v: Vec<f64> = (-90..=90).map(|k| k as f64).collect();
    v.extend([-89.999_999, -45.123_456, 1e-9, 58.5, 69.3, 89.999_999_9]);
    v
}

/// Round trip from (latitude, height) to the position (the closed-form forward direction)
/// and back, everywhere from the south to the north pole, 100 km below to 1000 km above
/// the ellipsoid: the worst errors are 2.7e-9 m and 3.3e-16 rad (measured; printed), the
/// brief's bound is 1 mm and 1e-10 rad, asserted at 1e-8 m and 1e-15 rad.
#[test]
fn geodetic_round_trip_from_pole_to_pole_and_100_km_below_to_1000_km_above() {
    let earth = EarthModel::reference();
    let (mut worst_h, mut worst_lat) = (0.0f64, 0.0f64);
    for lat_deg in latitudes_deg() {
        for &h in &HEIGHTS_M {
            for lon_deg in [0.0, 37.0, -120.0] {
                let lat = f64::to_radians(lat_deg);
                let p = earth.position_from_geodetic(lat, f64::to_radians(lon_deg), h);
                let g = earth.geodetic_from_position(&p);
                worst_h = worst_h.max((g.height_m - h).abs());
                worst_lat = worst_lat.max((g.latitude_rad - lat).abs());
                let h_only = earth.height_above_ellipsoid_m(p.x.hypot(p.y), p.z);
                assert_eq!(h_only.to_bits(), g.height_m.to_bits(), "the height alone is the same number");
            }
        }
    }
    println!("round trip: worst height error {worst_h:.3e} m, worst latitude error {worst_lat:.3e} rad");
    assert!(worst_h < 1e-8, "{worst_h}");
    assert!(worst_lat < 1e-15, "{worst_lat}");
}

#[test]
fn closed_forms_on_the_equator_and_at_the_poles() {
    let earth = EarthModel::reference();
    let a = earth.equatorial_radius_m;
    let b = earth.polar_radius_m();
    for &h in &HEIGHTS_M {
        // Equator: h = rho - a, latitude 0 exactly.
        let g = earth.geodetic_from_position(&Vector3::new(0.6 * (a + h), 0.8 * (a + h), 0.0));
        assert!((g.height_m - h).abs() < 1e-8, "equator {h}: {}", g.height_m);
        assert_eq!(g.latitude_rad, 0.0);
        // Poles: h = |z| - b, latitude +-90 deg.
        for sign in [1.0, -1.0] {
            let g = earth.geodetic_from_position(&Vector3::new(0.0, 0.0, sign * (b + h)));
            assert!((g.height_m - h).abs() < 1e-8, "pole {sign} {h}: {}", g.height_m);
            assert!((g.latitude_rad - sign * std::f64::consts::FRAC_PI_2).abs() < 1e-15);
        }
    }
    // WGS-84's polar radius.
    assert!((b - 6_356_752.314_245).abs() < 1e-6);
}

/// On a sphere (f = 0) the geodetic and geocentric quantities coincide: h = r - a and the
/// latitude is the angle of the position vector.
#[test]
fn a_flattening_of_zero_is_a_sphere() {
    let earth = EarthModel { flattening: 0.0, ..EarthModel::reference() };
    for lat_deg in latitudes_deg() {
        for &h in &HEIGHTS_M {
            let lat = f64::to_radians(lat_deg);
            let r = earth.equatorial_radius_m + h;
            let g = earth.geodetic_from_axial(r * lat.cos(), r * lat.sin());
            assert!((g.height_m - h).abs() < 1e-8, "{lat_deg} {h}: {}", g.height_m);
            assert!((g.latitude_rad - lat).abs() < 1e-15, "{lat_deg} {h}");
        }
    }
}

/// Vermeille's closed form against the oracle's own fixed-point iteration, over random
/// positions from 200 km below to 2000 km above the ellipsoid: within 1e-8 m and 1e-15 rad
/// (measured 3.7e-9 m, 2.2e-16 rad).
/// And the height above the ellipsoid is never below `r - a` (the plant's failure checks
/// skip the conversion when `r - a` is above their limit).
#[test]
fn the_closed_form_agrees_with_the_oracles_iteration_and_is_never_below_r_minus_a() {
    let earth = EarthModel::reference();
    let mut seed = 0x2545_F491_4F6C_DD1Du64;
    let mut unit = || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    let (mut worst_h, mut worst_lat) = (0.0f64, 0.0f64);
    for _ in 0..2000 {
        let lat = (unit() - 0.5) * std::f64::consts::PI;
        let lon = (unit() - 0.5) * 2.0 * std::f64::consts::PI;
        let h = -200e3 + 2200e3 * unit();
        let p = earth.position_from_geodetic(lat, lon, h);
        let g = earth.geodetic_from_position(&p);
        let (lat_o, h_o) = oracle_geodetic(&earth, &p);
        worst_h = worst_h.max((g.height_m - h_o).abs());
        worst_lat = worst_lat.max((g.latitude_rad - lat_o).abs());
        assert!(g.height_m >= p.norm() - earth.equatorial_radius_m - 1e-9, "h below r - a at {p:?}");
    }
    println!("closed form against the iteration: {worst_h:.3e} m, {worst_lat:.3e} rad");
    assert!(worst_h < 1e-8 && worst_lat < 1e-15, "{worst_h} {worst_lat}");
}

/// The plant's outputs at a geocentric latitude of 60 deg, 200 m above the equatorial
/// radius (16.06 km below it is the ellipsoid there): the altitude is the height above the
/// ellipsoid, the dynamic pressure is made with the density there, and the geocentric
/// quantities are under their own names.
#[test]
fn the_plant_flies_in_the_air_above_the_ellipsoid() {
    let config = PlantConfig::reference();
    let earth = config.earth;
    let lat = 60f64.to_radians();
    let mut s = Plant::new(config.clone()).unwrap().state();
    s.latitude_rad = lat;
    s.radius_m = earth.equatorial_radius_m + 200.0;
    s.speed_m_s = 300.0;
    let plant = Plant::with_state(config, 10.0, s).unwrap();
    let o = plant.outputs();
    let g = earth.geodetic_from_axial(s.radius_m * lat.cos(), s.radius_m * lat.sin());
    println!(
        "altitude above the ellipsoid {:.3} m, geodetic latitude {:.6} deg",
        o.altitude_m,
        o.geodetic_latitude_rad.to_degrees()
    );
    assert_eq!(o.altitude_m, g.height_m);
    // r - r_ellipsoid(60 deg geocentric) = 200 + 16 058.6 m; along the normal the height is 0.07 m less.
    assert!((o.altitude_m - 16_258.6).abs() < 0.1, "{}", o.altitude_m);
    assert_eq!(o.geodetic_latitude_rad, g.latitude_rad);
    assert!((o.geodetic_latitude_rad.to_degrees() - 60.166).abs() < 0.01, "{}", o.geodetic_latitude_rad.to_degrees());
    assert_eq!(o.geocentric_altitude_m, 200.0);
    assert_eq!(o.state.latitude_rad, lat);
    let q = 0.5 * us76(g.height_m).density_kg_m3 * 300.0 * 300.0;
    assert!((o.dynamic_pressure_pa - q).abs() <= 1e-12 * q, "{} against {q}", o.dynamic_pressure_pa);
}

/// Every Earth constant is the configuration's: a plant on an Earth whose fields are
/// spoiled one at a time is refused with the field's name.
#[test]
fn a_bad_earth_constant_is_refused_by_name() {
    /// A variable's name and a change that makes it invalid.
    type Spoil = (&'static str, fn(&mut EarthModel));
    let spoil: [Spoil; 5] = [
        ("earth.gm", |e| e.gm_m3_s2 = -1.0),
        ("earth.j2", |e| e.j2 = f64::NAN),
        ("earth.equatorial_radius", |e| e.equatorial_radius_m = 0.0),
        ("earth.flattening", |e| e.flattening = 1.0),
        ("earth.rotation_rate", |e| e.rotation_rate_rad_s = f64::INFINITY),
    ];
    for (name, f) in spoil {
        let mut config = PlantConfig::reference();
        f(&mut config.earth);
        let err = Plant::new(config).unwrap_err();
        assert!(err.to_string().starts_with(name), "{err}");
    }
}

/// The constants really enter the dynamics: a non-rotating Earth takes the Coriolis and
/// centrifugal terms away (the climb rate at lift-off differs), a doubled GM doubles the
/// radial gravity the plant integrates (the speed rate of a body at rest in vacuum).
#[test]
fn the_earth_constants_enter_the_right_hand_side() {
    let reference = Plant::new(PlantConfig::reference()).unwrap();
    let mut config = PlantConfig::reference();
    config.earth.rotation_rate_rad_s = 0.0;
    let still = Plant::new(config).unwrap();
    let (d_ref, d_still) = (reference.evaluate_now().derivative, still.evaluate_now().derivative);
    assert_ne!(d_ref[0], d_still[0], "the centrifugal term changes dV/dt at lift-off");
    // 1e-3 relative: the centrifugal acceleration at the equator is 0.034 of 9.8 m/s^2.
    let rel = (d_ref[0] - d_still[0]).abs() / d_still[0].abs();
    assert!(rel > 1e-3, "{rel}");

    // A body at 300 km, radial velocity of 1 m/s, no thrust: dV/dt is the radial gravity.
    let mut config = PlantConfig::reference();
    config.earth.rotation_rate_rad_s = 0.0;
    config.formulation.gravity = microlauncher::dynamics::GravityModel::PointMass;
    let mut state: PaperState = Plant::new(config.clone()).unwrap().state();
    state.radius_m = config.earth.equatorial_radius_m + 300e3;
    let t = 1e4; // long after burnout: no thrust
    let dv = |c: &PlantConfig| Plant::with_state(c.clone(), t, state).unwrap().evaluate_now().derivative[0];
    let g1 = dv(&config);
    config.earth.gm_m3_s2 *= 2.0;
    let g2 = dv(&config);
    let r = state.radius_m;
    println!("dV/dt at 300 km: {g1:.6} m/s^2, doubled GM {g2:.6} m/s^2");
    assert!((g1 + 3.986004418e14 / (r * r)).abs() < 1e-9 * g1.abs(), "{g1}");
    assert!((g2 - 2.0 * g1).abs() < 1e-12 * g1.abs(), "{g2}");
}
