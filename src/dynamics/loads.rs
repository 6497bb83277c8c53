//! Forces and moments on the vehicle in body axes, about the current centre of mass.
//!
//! One function, [`body_loads`], shared by the paper's formulation ([`super::rhs`]) and by
//! the independent inertial oracle ([`crate::verification`]): both integrate the same
//! forces, so any disagreement between them is in the equations of motion or the
//! kinematics, which is what the oracle is there to check.
//!
//! Aerodynamics: the vehicle's [`VehicleParams::aero_model`]: relation (10) about the
//! model's moment reference point, transferred to the centre of mass (the default), or the
//! table model of [`crate::vehicle::table_aero`] (coefficients at alpha, beta, alphaT and
//! Mach, its moment reference centre of the current stage). Thrust and RCS: relations (11)-(12), with the ambient-pressure
//! correction `T = T_vac - p_a A_e`.

use nalgebra::Vector3;

use crate::environment::atmosphere::{us76, AtmosphereSample};
use crate::vehicle::actuators::Deflections;
use crate::vehicle::aerodynamics::AeroCoefficients;
use crate::vehicle::propulsion::{thrust_loads, thrust_n};
use crate::vehicle::{AeroModelChoice, MassProperties, VehicleParams, VehicleSegment};

pub use super::aero_tables::AeroTables;

/// Below this Earth-relative speed the non-dimensional rates p_hat = p L / V are computed
/// with this speed instead, so that they stay finite at lift-off (where q_dyn is ~0 anyway).
pub const MIN_SPEED_FOR_RATES_M_S: f64 = 1.0;

/// Relation (10) is a small-angle polynomial: its alpha^3, alpha^4 terms grow without
/// bound, so at the large angles of a tumbling coast (where the dynamic pressure is tiny
/// but not zero) it would produce forces no body has. The angles entering the polynomial
/// are held at +-this value \[rad\]; the loads are unchanged below it (the powered flight
/// stays below 15 deg of incidence).
pub const AERO_POLYNOMIAL_ANGLE_LIMIT_RAD: f64 = 0.3490658503988659; // 20 deg

/// What the loads depend on.
#[derive(Clone, Copy, Debug)]
pub struct LoadsInput {
    /// Time on the vehicle's tables \[s\] (the mission time until an engine cut-off).
    pub table_time_s: f64,
    /// Geometric height above the reference ellipsoid \[m\] (the atmosphere's altitude;
    /// `environment::earth::EarthModel::height_above_ellipsoid_m`).
    pub altitude_m: f64,
    /// Speed relative to the air (Earth-relative, no wind) \[m/s\].
    pub airspeed_m_s: f64,
    /// Incidence alpha \[rad\] (velocity in body axes is V [c_a c_b, -s_a c_b, s_b]).
    pub alpha_rad: f64,
    /// Sideslip beta* \[rad\].
    pub beta_rad: f64,
    /// Body rates p, q, r relative to inertial space, body axes \[rad/s\].
    pub body_rate_rad_s: Vector3<f64>,
    /// Actuator deflections.
    pub deflections: Deflections,
}

/// The loads and the quantities computed on the way.
#[derive(Clone, Copy, Debug)]
pub struct BodyLoads {
    /// Total force (aerodynamic + thrust), body axes \[N\].
    pub force_body_n: Vector3<f64>,
    /// Total moment about the centre of mass, body axes \[N m\].
    pub moment_body_n_m: Vector3<f64>,
    /// Aerodynamic force alone, body axes \[N\].
    pub aero_force_body_n: Vector3<f64>,
    pub mass: MassProperties,
    /// Main-engine thrust after the ambient-pressure correction \[N\].
    pub thrust_n: f64,
    pub atmosphere: AtmosphereSample,
    pub mach: f64,
    pub dynamic_pressure_pa: f64,
    pub altitude_m: f64,
}

/// Forces and moments in body axes about the current centre of mass.
pub fn body_loads(vehicle: &VehicleParams, segment: &VehicleSegment, input: &LoadsInput) -> BodyLoads {
    body_loads_with(vehicle, segment, input, |mach, a, b, p, q, r, burning| {
        vehicle.aero.coefficients(mach, a, b, p, q, r, burning)
    })
}

/// [`body_loads`] with relation (10) from tables prepared once ([`AeroTables`], made from
/// `vehicle.aero`): the same result, bit for bit, at a fraction of the cost (the plant's path).
pub fn body_loads_tabulated(
    vehicle: &VehicleParams,
    aero: &AeroTables,
    segment: &VehicleSegment,
    input: &LoadsInput,
) -> BodyLoads {
    body_loads_with(vehicle, segment, input, |mach, a, b, p, q, r, burning| {
        aero.coefficients(mach, a, b, p, q, r, burning)
    })
}

#[inline(always)]
fn body_loads_with<F>(
    vehicle: &VehicleParams,
    segment: &VehicleSegment,
    input: &LoadsInput,
    coefficients_at: F,
) -> BodyLoads
where
    F: Fn(f64, f64, f64, f64, f64, f64, bool) -> AeroCoefficients,
{
    let t = input.table_time_s;
    let mass = segment.mass_properties(t);
    let altitude_m = input.altitude_m;
    let atmosphere = us76(altitude_m);
    let v = input.airspeed_m_s;
    let mach = v / atmosphere.speed_of_sound_m_s;
    let dynamic_pressure_pa = 0.5 * atmosphere.density_kg_m3 * v * v;

    let thrust_vac = segment.thrust_vac_n(t);
    let burning = thrust_vac > 0.0;
    let (aero_force_body_n, aero_moment) = match &vehicle.aero_model {
        AeroModelChoice::Relation10 => {
            let aero_model = &vehicle.aero;
            let rate_scale = aero_model.reference_length_m / v.max(MIN_SPEED_FOR_RATES_M_S);
            let w = input.body_rate_rad_s * rate_scale;
            let lim = AERO_POLYNOMIAL_ANGLE_LIMIT_RAD;
            let coefficients = coefficients_at(
                mach,
                input.alpha_rad.clamp(-lim, lim),
                input.beta_rad.clamp(-lim, lim),
                w.x,
                w.y,
                w.z,
                burning,
            );
            aero_model.loads_about_cg(&coefficients, dynamic_pressure_pa, mass.x_cg_from_nose_m)
        }
        // The table model: no angle limit (its tables hold their end values), the stage
        // configuration of the table piece (constant on it, as the plant's stage output).
        AeroModelChoice::Tables(tables) => tables.loads_about_cg(
            input.alpha_rad,
            input.beta_rad,
            mach,
            dynamic_pressure_pa,
            vehicle.stage_number(segment.t_start_s),
            mass.x_cg_from_nose_m,
        ),
    };

    let thrust =
        if burning { thrust_n(thrust_vac, atmosphere.pressure_pa, segment.nozzle_exit_area_m2()) } else { 0.0 };
    // x_T: body x-coordinate of the nozzle exit relative to the centre of mass (negative).
    let x_thrust_body_m = mass.x_cg_from_nose_m - segment.nozzle_exit_from_nose_m();
    let d = input.deflections;
    let (thrust_force, thrust_moment) =
        thrust_loads(thrust, d.yaw_m_rad, d.pitch_n_rad, x_thrust_body_m, &vehicle.rcs, d.roll);

    BodyLoads {
        force_body_n: aero_force_body_n + thrust_force,
        moment_body_n_m: aero_moment + thrust_moment,
        aero_force_body_n,
        mass,
        thrust_n: thrust,
        atmosphere,
        mach,
        dynamic_pressure_pa,
        altitude_m,
    }
}

/// Relation (9): rigid-body rotation with A the roll inertia and B = C the transverse one,
/// body axes. Returns d(p, q, r)/dt \[rad/s^2\]. (The variable-mass terms are neglected, as in
/// the paper.)
pub fn body_rate_derivative(mass: &MassProperties, moment_body_n_m: &Vector3<f64>, w: &Vector3<f64>) -> Vector3<f64> {
    let a = mass.roll_inertia_kg_m2;
    let b = mass.transverse_inertia_kg_m2;
    let k = 1.0 - a / b;
    Vector3::new(moment_body_n_m.x / a, moment_body_n_m.y / b + k * w.z * w.x, moment_body_n_m.z / b - k * w.x * w.y)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vehicle::table_aero::{
        Coefficient, ForceCoefficients, MomentCoefficients, MomentReference, SideForceAxes, TableAeroModel,
    };

    fn input(alpha_rad: f64, beta_rad: f64) -> LoadsInput {
        LoadsInput {
            table_time_s: 0.0,
            altitude_m: 2000.0,
            airspeed_m_s: 300.0,
            alpha_rad,
            beta_rad,
            body_rate_rad_s: Vector3::new(0.01, -0.02, 0.03),
            deflections: Deflections::default(),
        }
    }

    /// The reference vehicle with a table sphere (CD = 0.1 in wind axes) and no thrust.
    fn sphere_vehicle() -> VehicleParams {
        let mut v = VehicleParams::reference();
        for s in &mut v.stages {
            s.thrust_table.iter_mut().for_each(|p| p.thrust_vac_n = 0.0);
        }
        v.aero_model = AeroModelChoice::Tables(Box::new(TableAeroModel {
            reference_area_m2: 0.5,
            reference_length_m: 1.0,
            reference_span_m: 1.0,
            moment_reference: vec![MomentReference { from_stage: 1, x_from_nose_m: 0.0 }],
            forces: ForceCoefficients::Wind {
                cd: Coefficient::Constant(0.1),
                cy: Coefficient::default(),
                cl: Coefficient::default(),
                cy_axes: SideForceAxes::Wind,
            },
            moments: MomentCoefficients::default(),
        }));
        v.validate().unwrap();
        v
    }

    #[test]
    fn the_table_sphere_pulls_against_the_air_relative_velocity() {
        let v = sphere_vehicle();
        let segment = v.segment(0.0);
        let air = us76(2000.0);
        for &(a, b) in &[(0.0, 0.0), (0.7, 0.0), (0.0, -0.4), (0.785, 0.3)] {
            let l = body_loads(&v, &segment, &input(a, b));
            let v_hat = Vector3::new(a.cos() * b.cos(), -a.sin() * b.cos(), b.sin());
            let drag = 0.5 * air.density_kg_m3 * 300.0 * 300.0 * 0.5 * 0.1;
            assert!((l.aero_force_body_n + v_hat * drag).norm() <= 1e-12 * drag, "{}", l.aero_force_body_n);
            // No thrust: the force is the drag. It acts at the reference centre (the nose),
            // which lies x_cg ahead of the centre of mass: the moment is r x F, r = (x_cg, 0, 0).
            assert_eq!(l.force_body_n, l.aero_force_body_n);
            let r = Vector3::new(l.mass.x_cg_from_nose_m, 0.0, 0.0);
            assert!((l.moment_body_n_m - r.cross(&l.aero_force_body_n)).norm() <= 1e-12 * drag * r.norm());
        }
    }

    #[test]
    fn relation_10_stays_the_default_model() {
        let v = VehicleParams::reference();
        assert!(v.aero_model.is_relation_10());
        let segment = v.segment(0.0);
        let tables = AeroTables::new(&v.aero);
        let direct = body_loads(&v, &segment, &input(0.05, -0.03));
        let tabulated = body_loads_tabulated(&v, &tables, &segment, &input(0.05, -0.03));
        assert_eq!(direct.aero_force_body_n, tabulated.aero_force_body_n);
        // Relation (10)'s normal force at positive alpha is along +y (the cross-flow).
        assert!(direct.aero_force_body_n.y > 0.0);
        // The same vehicle with the table sphere: different loads (the choice is honoured).
        let s = sphere_vehicle();
        let with_tables = body_loads_tabulated(&s, &tables, &s.segment(0.0), &input(0.05, -0.03));
        let (a, b) = (0.05f64, -0.03f64);
        let v_hat = Vector3::new(a.cos() * b.cos(), -a.sin() * b.cos(), b.sin());
        let along = |f: Vector3<f64>| f.cross(&v_hat).norm() / f.norm();
        assert!(along(with_tables.aero_force_body_n) < 1e-15 && with_tables.aero_force_body_n.dot(&v_hat) < 0.0);
        assert!(along(direct.aero_force_body_n) > 0.1, "relation (10) has a normal force");
    }

    /// Relation (10)'s base-drag switch follows the engine: a13 s_base with s_base = 1 when
    /// the vacuum thrust is zero (a coast) and 0 while it burns. Hand value: alpha = beta = 0,
    /// no rates, Mach-constant a1 = -0.3 and a13 = -0.1 (every other term of C_x vanishes at
    /// zero incidence): F_x = q S (a1 + a13) coasting, q S a1 burning, q = rho V^2 / 2 of
    /// US-76 at 2 km, S = the reference area. Measured: equal to the last bit; allowed: 4 ulps.
    #[test]
    fn the_base_drag_acts_only_when_the_engine_does_not_burn() {
        let mut burning = VehicleParams::reference();
        let n = burning.aero.mach.len();
        burning.aero.a1 = vec![-0.3; n];
        burning.aero.a13 = vec![-0.1; n];
        let mut coasting = burning.clone();
        for s in &mut coasting.stages {
            s.thrust_table.iter_mut().for_each(|p| p.thrust_vac_n = 0.0);
        }
        let still = LoadsInput { body_rate_rad_s: Vector3::zeros(), ..input(0.0, 0.0) };
        let air = us76(2000.0);
        let q_s = 0.5 * air.density_kg_m3 * 300.0 * 300.0 * burning.aero.reference_area_m2;
        let tables = AeroTables::new(&burning.aero);
        for (v, want_cx) in [(&burning, -0.3), (&coasting, -0.3 - 0.1)] {
            let segment = v.segment(0.0);
            assert_eq!(segment.thrust_vac_n(0.0) > 0.0, std::ptr::eq(v, &burning));
            for l in [body_loads(v, &segment, &still), body_loads_tabulated(v, &tables, &segment, &still)] {
                let want = q_s * want_cx;
                assert!(
                    (l.aero_force_body_n.x - want).abs() <= 4.0 * f64::EPSILON * want.abs(),
                    "{} vs {want}",
                    l.aero_force_body_n.x
                );
                assert_eq!((l.aero_force_body_n.y, l.aero_force_body_n.z), (0.0, 0.0));
            }
        }
    }
}
