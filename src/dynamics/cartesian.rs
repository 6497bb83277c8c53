//! The plant's Cartesian formulation: the one it integrates where the paper's variables are
//! singular, i.e. at rest relative to the Earth and along the vertical (a launcher on its
//! pad, a vertical rise in any azimuth, due north included, the apex of a vertical shot).
//!
//! # Why
//!
//! The paper's translational state (V, gamma, chi) in the quasi-velocity frame has no
//! direction at V = 0 (relation (1) divides by V) and no track angle chi on the vertical
//! (relation (3) divides by cos gamma; the plant regularises that rate, which zeroes the
//! cross-track Coriolis acceleration while the horizontal speed is exactly zero). Below a
//! horizontal Earth-relative speed of
//! [`FormulationSettings::cartesian_below_horizontal_speed_m_s`](super::FormulationSettings)
//! the plant integrates instead, for the whole sub-step:
//!
//! - the ECI position `r` and velocity `v` with `dv/dt = A_IB F/m + g(r)` (Newton's law in
//!   the inertial frame: the Earth's rotation is in `v = v_rel + Omega x r`, nothing is
//!   lost at V = 0),
//! - the attitude as the unit quaternion `q_IB` (body to ECI) with `dq/dt = q (x) (0, w) / 2`,
//! - the body rates with relation (9) and the deflections with (36), as the paper does.
//!
//! The loads are the paper's ([`super::loads::body_loads_tabulated`], with alpha and beta*
//! read off the body-axis air velocity, 0 at V = 0), the gravitation is the J2 field of
//! the configuration's [`EarthModel`] in Cartesian form, the air is at the height above
//! the ellipsoid.
//!
//! # The state stays the paper's
//!
//! The plant stores the paper's 21 states throughout (the FMU state, the outputs and the
//! controller's inputs do not change): a Cartesian sub-step converts the paper state to
//! (r, v, q, w, deflections) at its start ([`cartesian_from_paper`]: position and
//! velocity from (R, phi, lambda, V, gamma, chi), attitude from the start-frame angles),
//! takes one RK4 step and converts back ([`paper_from_cartesian`]: every angle set from
//! the attitude matrix, gamma and chi from the velocity). At V = 0 the velocity has no
//! direction: the conversion then gives the quasi-velocity frame the direction of the body
//! x axis (alpha = beta* = 0, gamma the body's elevation, chi its heading); the
//! round trip is exact whatever the convention, because the velocity it multiplies is 0.
//! The choice of the formulation is made per sub-step from the state at its start, so it
//! is a function of the state alone (a restored FMU state flies on exactly as before); a
//! sub-step is integrated whole in one formulation, so there is no chattering inside RK4,
//! and near the threshold both describe the same motion (they differ by their truncation
//! errors only), so no hysteresis is needed.

use nalgebra::{Matrix3, Quaternion, SVector, UnitQuaternion, Vector3};

use super::loads::{body_loads_tabulated, body_rate_derivative, BodyLoads, LoadsInput};
use super::rhs::{GravityModel, LaunchFrames, RhsContext};
use super::state::{PaperState, StateVector};
use crate::environment::earth::EarthModel;
use crate::frames::body_from_start;
use crate::vehicle::actuators::Deflections;

/// Length of the Cartesian state: r (3), v (3), q_IB (4: w, i, j, k), body rates (3),
/// deflections (3).
pub const CARTESIAN_LEN: usize = 16;

/// The Cartesian state vector (ECI position \[m\] and velocity \[m/s\], the quaternion body to
/// ECI, body rates relative to inertial space [rad/s], deflections).
pub type CartesianVector = SVector<f64, CARTESIAN_LEN>;

/// The Cartesian state of the paper's state `x` at mission time `t_s`.
pub fn cartesian_from_paper(x: &StateVector, frames: &LaunchFrames, t_s: f64) -> CartesianVector {
    let s = PaperState::from_vector(x);
    let (r, v) = crate::plant::inertial_state(&s, frames, t_s);
    let a_bi = body_from_start(&s.start) * frames.start_from_eci;
    let q = UnitQuaternion::from_matrix(&a_bi.transpose());
    let mut c = CartesianVector::zeros();
    c.fixed_rows_mut::<3>(0).copy_from(&r);
    c.fixed_rows_mut::<3>(3).copy_from(&v);
    let q = q.quaternion();
    c[6] = q.w;
    c[7] = q.i;
    c[8] = q.j;
    c[9] = q.k;
    c.fixed_rows_mut::<3>(10).copy_from(&s.body_rate_rad_s);
    c[13] = s.deflections.roll;
    c[14] = s.deflections.yaw_m_rad;
    c[15] = s.deflections.pitch_n_rad;
    c
}

/// `A_BI` (ECI to body) of the quaternion in `c`, normalised.
pub fn body_from_eci(c: &CartesianVector) -> Matrix3<f64> {
    let q = UnitQuaternion::from_quaternion(Quaternion::new(c[6], c[7], c[8], c[9]));
    q.to_rotation_matrix().matrix().transpose()
}

/// The paper's state of the Cartesian state `c` at mission time `t_s` (see the module docs
/// for V = 0).
pub fn paper_from_cartesian(c: &CartesianVector, frames: &LaunchFrames, t_s: f64) -> StateVector {
    let r = c.fixed_rows::<3>(0).into_owned();
    let v = c.fixed_rows::<3>(3).into_owned();
    let w = c.fixed_rows::<3>(10).into_owned();
    let mut s = crate::plant::paper_state_from_inertial(&r, &v, &body_from_eci(c), &w, frames, t_s);
    s.deflections = Deflections { roll: c[13], yaw_m_rad: c[14], pitch_n_rad: c[15] };
    s.to_vector()
}

/// Gravitation [m/s^2] at the ECI position `r` (z along the Earth's axis) of `model` on `earth`.
#[inline]
pub fn gravitation_eci(model: GravityModel, earth: &EarthModel, r: &Vector3<f64>) -> Vector3<f64> {
    match model {
        GravityModel::None => Vector3::zeros(),
        GravityModel::PointMass => -r * (earth.gm_m3_s2 / r.norm().powi(3)),
        GravityModel::J2 => earth.j2_gravity_cartesian(r),
    }
}

/// The Cartesian right-hand side at mission time `t_s` and the loads it used.
pub fn evaluate_cartesian(t_s: f64, c: &CartesianVector, ctx: &RhsContext) -> (CartesianVector, BodyLoads) {
    let earth = ctx.earth;
    let r = c.fixed_rows::<3>(0).into_owned();
    let v = c.fixed_rows::<3>(3).into_owned();
    let w = c.fixed_rows::<3>(10).into_owned();
    let deflections = Deflections { roll: c[13], yaw_m_rad: c[14], pitch_n_rad: c[15] };
    let a_bi = body_from_eci(c);
    let v_rel = v - earth.rotation_vector_rad_s().cross(&r);
    let v_body = a_bi * v_rel;
    let airspeed = v_body.norm();
    // Relation (21): V_body = V [c_a c_b, -s_a c_b, s_b].
    let (alpha, beta) = if airspeed > 0.0 {
        ((-v_body.y).atan2(v_body.x), (v_body.z / airspeed).clamp(-1.0, 1.0).asin())
    } else {
        (0.0, 0.0)
    };
    let loads = body_loads_tabulated(
        ctx.vehicle,
        ctx.aero,
        ctx.segment,
        &LoadsInput {
            table_time_s: t_s,
            altitude_m: earth.height_above_ellipsoid_m(r.x.hypot(r.y), r.z),
            airspeed_m_s: airspeed,
            alpha_rad: alpha,
            beta_rad: beta,
            body_rate_rad_s: w,
            deflections,
        },
    );
    let accel =
        a_bi.transpose() * (loads.force_body_n / loads.mass.mass_kg) + gravitation_eci(ctx.settings.gravity, earth, &r);
    let k_inertia_rate = ctx.vehicle.inertia_rate_moment_factor;
    let w_dot = if k_inertia_rate == 0.0 {
        body_rate_derivative(&loads.mass, &loads.moment_body_n_m, &w)
    } else {
        // The inertia-rate moment on the body rates relative to the Earth (as in `super::rhs`).
        let w_rel = w - a_bi * earth.rotation_vector_rad_s();
        let extra = ctx.segment.inertia_rate_moment_n_m(k_inertia_rate, &w_rel);
        body_rate_derivative(&loads.mass, &(loads.moment_body_n_m + extra), &w)
    };
    let q = Quaternion::new(c[6], c[7], c[8], c[9]);
    let q_dot = q * Quaternion::new(0.0, w.x, w.y, w.z) * 0.5;
    let d = ctx.vehicle.actuators.rates(&deflections, &ctx.commands);
    let mut dc = CartesianVector::zeros();
    dc.fixed_rows_mut::<3>(0).copy_from(&v);
    dc.fixed_rows_mut::<3>(3).copy_from(&accel);
    dc[6] = q_dot.w;
    dc[7] = q_dot.i;
    dc[8] = q_dot.j;
    dc[9] = q_dot.k;
    dc.fixed_rows_mut::<3>(10).copy_from(&w_dot);
    dc[13] = d.roll;
    dc[14] = d.yaw_m_rad;
    dc[15] = d.pitch_n_rad;
    (dc, loads)
}

/// One RK4 step of the Cartesian formulation from the paper state `x` at `t_s` over `h_s`,
/// returned as the paper state (the quaternion re-normalised before the conversion).
pub fn cartesian_rk4_step(t_s: f64, x: &StateVector, h_s: f64, ctx: &RhsContext) -> StateVector {
    let c0 = cartesian_from_paper(x, ctx.frames, t_s);
    let f = |t: f64, c: &CartesianVector| evaluate_cartesian(t, c, ctx).0;
    let k1 = f(t_s, &c0);
    let k2 = f(t_s + 0.5 * h_s, &(c0 + k1 * (0.5 * h_s)));
    let k3 = f(t_s + 0.5 * h_s, &(c0 + k2 * (0.5 * h_s)));
    let k4 = f(t_s + h_s, &(c0 + k3 * h_s));
    let mut c1 = c0 + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h_s / 6.0);
    let n = (c1[6] * c1[6] + c1[7] * c1[7] + c1[8] * c1[8] + c1[9] * c1[9]).sqrt();
    for i in 6..10 {
        c1[i] /= n;
    }
    paper_from_cartesian(&c1, ctx.frames, t_s + h_s)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::aero_tables::AeroTables;
    use crate::dynamics::rhs::{FormulationSettings, LaunchSite};
    use crate::environment::atmosphere::us76;
    use crate::vehicle::actuators::Commands;
    use crate::vehicle::table_aero::{
        Coefficient, ForceCoefficients, MomentCoefficients, MomentReference, SideForceAxes, TableAeroModel,
    };
    use crate::vehicle::{AeroModelChoice, VehicleParams};

    /// The Cartesian right-hand side of `vehicle` at mission time 0 in the state `c`.
    fn rhs_of(vehicle: &VehicleParams, earth: &EarthModel, c: &CartesianVector) -> (CartesianVector, BodyLoads) {
        let aero = AeroTables::new(&vehicle.aero);
        let segment = vehicle.segment(0.0);
        let frames = LaunchFrames::new(LaunchSite { latitude_rad: 0.0, longitude_rad: 0.0, azimuth_rad: 0.0 });
        let settings = FormulationSettings::default();
        let ctx = RhsContext {
            vehicle,
            aero: &aero,
            segment: &segment,
            frames: &frames,
            earth,
            settings: &settings,
            commands: Commands::default(),
        };
        evaluate_cartesian(0.0, c, &ctx)
    }

    fn state(r: Vector3<f64>, v: Vector3<f64>, q_ib: UnitQuaternion<f64>, w: Vector3<f64>) -> CartesianVector {
        let mut c = CartesianVector::zeros();
        c.fixed_rows_mut::<3>(0).copy_from(&r);
        c.fixed_rows_mut::<3>(3).copy_from(&v);
        let q = q_ib.quaternion();
        (c[6], c[7], c[8], c[9]) = (q.w, q.i, q.j, q.k);
        c.fixed_rows_mut::<3>(10).copy_from(&w);
        c
    }

    /// Newton's point mass, by hand: at r = (3, 4, 12) 1e6 m, |r| = 13e6 m, the field is
    /// -mu / |r|^2 along r / |r|. No field for `None`; J2 is the Earth model's field.
    #[test]
    fn the_gravitation_models_in_eci() {
        let earth = EarthModel::reference();
        let r = Vector3::new(3e6, 4e6, 12e6);
        let want = -Vector3::new(3.0, 4.0, 12.0) / 13.0 * (earth.gm_m3_s2 / (13e6 * 13e6));
        let got = gravitation_eci(GravityModel::PointMass, &earth, &r);
        // Measured 1.9e-16 relative (under an ulp); allowed 3 ulps (6.7e-16).
        assert!((got - want).norm() <= 3.0 * f64::EPSILON * want.norm(), "{got} against {want}");
        assert_eq!(gravitation_eci(GravityModel::None, &earth, &r), Vector3::zeros());
        assert_eq!(gravitation_eci(GravityModel::J2, &earth, &r), earth.j2_gravity_cartesian(&r));
    }

    /// A table sphere (C_D = 0.1 in wind axes, S = 0.5 m^2, no thrust) 2 km above the equator
    /// at (a + 2 km, 0, 0) ECI, moving 30 m/s east and 100 m/s north relative to the Earth,
    /// in an attitude far from the velocity's: its acceleration is the drag along minus the
    /// air-relative velocity v - Omega x r (not the inertial v), |D| = rho V^2 S C_D / 2 with
    /// US-76 at 2 km, plus the J2 field; the position's rate is the inertial velocity. This
    /// needs alpha and beta* read off the body-axis air velocity as relation (21) defines them.
    #[test]
    fn a_table_sphere_is_braked_along_its_air_relative_velocity() {
        let earth = EarthModel::reference();
        let mut vehicle = VehicleParams::reference();
        for s in &mut vehicle.stages {
            s.thrust_table.iter_mut().for_each(|p| p.thrust_vac_n = 0.0);
        }
        vehicle.aero_model = AeroModelChoice::Tables(Box::new(TableAeroModel {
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
        vehicle.validate().unwrap();
        let r = Vector3::new(earth.equatorial_radius_m + 2000.0, 0.0, 0.0);
        let v_rel = Vector3::new(0.0, 30.0, 100.0);
        let v = v_rel + Vector3::new(0.0, earth.rotation_rate_rad_s * r.x, 0.0);
        for q_ib in
            [UnitQuaternion::from_euler_angles(0.3, -0.5, 1.1), UnitQuaternion::from_euler_angles(-2.0, 0.4, -0.7)]
        {
            let (dc, loads) = rhs_of(&vehicle, &earth, &state(r, v, q_ib, Vector3::zeros()));
            let speed = v_rel.norm();
            let drag_n = 0.5 * us76(2000.0).density_kg_m3 * speed * speed * 0.5 * 0.1;
            let mass_kg = vehicle.segment(0.0).mass_properties(0.0).mass_kg;
            let want = -v_rel / speed * (drag_n / mass_kg) + earth.j2_gravity_cartesian(&r);
            let accel = dc.fixed_rows::<3>(3).into_owned();
            // Measured 2.1e-15 m/s^2 (of 9.8; the drag is 0.045 and the density at the height
            // the ellipsoid solve returns differs from 2 km's by 5e-14); allowed 6e-15.
            assert!((accel - want).norm() <= 6e-15, "{accel} against {want}");
            assert_eq!(dc.fixed_rows::<3>(0).into_owned(), v);
            // Measured 4.8e-14 relative; allowed 1.5e-13.
            assert!((loads.aero_force_body_n.norm() - drag_n).abs() <= 1.5e-13 * drag_n);
        }
    }

    /// The inertia-rate moment (`VehicleParams::inertia_rate_moment_factor`, k = 1/2) acts on
    /// the body rates relative to the Earth. At rest on the pad's equator (no air speed, so no
    /// aerodynamic load; the thrust undeflected, so no thrust moment) with the body axes on the
    /// ECI axes, w_rel = w - (0, 0, Omega), and relation (9) with the moment
    /// M = -k (A' w_rel,x, B' w_rel,y, B' w_rel,z) is written out below.
    #[test]
    fn the_inertia_rate_moment_uses_the_earth_relative_rates() {
        let earth = EarthModel::reference();
        let mut vehicle = VehicleParams::reference();
        vehicle.inertia_rate_moment_factor = 0.5;
        let r = Vector3::new(earth.equatorial_radius_m + 10.0, 0.0, 0.0);
        let v = earth.rotation_vector_rad_s().cross(&r);
        let w = Vector3::new(0.1, -0.05, 0.02);
        let (dc, loads) = rhs_of(&vehicle, &earth, &state(r, v, UnitQuaternion::identity(), w));
        assert_eq!(loads.aero_force_body_n, Vector3::zeros());
        assert!(loads.thrust_n > 0.0);
        let segment = vehicle.segment(0.0);
        let m = segment.mass_properties(0.0);
        let (a, b) = (m.roll_inertia_kg_m2, m.transverse_inertia_kg_m2);
        let w_rel = w - Vector3::new(0.0, 0.0, earth.rotation_rate_rad_s);
        let moment = segment.inertia_rate_moment_n_m(0.5, &w_rel);
        assert!(moment.norm() > 0.0);
        let k = 1.0 - a / b;
        let want = Vector3::new(moment.x / a, moment.y / b + k * w.z * w.x, moment.z / b - k * w.x * w.y);
        let w_dot = dc.fixed_rows::<3>(10).into_owned();
        // Measured equal to the last bit; allowed 4 ulps of each component.
        for i in 0..3 {
            assert!((w_dot[i] - want[i]).abs() <= 4.0 * f64::EPSILON * want[i].abs(), "{w_dot} against {want}");
        }
        // The quaternion's rate q (x) (0, w) / 2 at q = 1.
        assert_eq!((dc[6], dc[7], dc[8], dc[9]), (0.0, 0.5 * w.x, 0.5 * w.y, 0.5 * w.z));
    }

    /// The reference vehicle without thrust and with a table model of zero coefficients: no
    /// load but gravitation.
    fn without_loads() -> VehicleParams {
        let mut vehicle = VehicleParams::reference();
        for s in &mut vehicle.stages {
            s.thrust_table.iter_mut().for_each(|p| p.thrust_vac_n = 0.0);
        }
        vehicle.aero_model = AeroModelChoice::Tables(Box::new(TableAeroModel {
            reference_area_m2: 0.5,
            reference_length_m: 1.0,
            reference_span_m: 1.0,
            moment_reference: vec![MomentReference { from_stage: 1, x_from_nose_m: 0.0 }],
            forces: ForceCoefficients::Wind {
                cd: Coefficient::default(),
                cy: Coefficient::default(),
                cl: Coefficient::default(),
                cy_axes: SideForceAxes::Wind,
            },
            moments: MomentCoefficients::default(),
        }));
        vehicle.validate().unwrap();
        vehicle
    }

    /// One Cartesian RK4 step of a vehicle without loads (no thrust, zero aerodynamic
    /// coefficients) from rest on the equator with zero body rates: no moment acts, so
    /// the attitude stays fixed in inertial space and the start-frame angles (the start frame
    /// is inertially frozen) come back as they went in. Over a grid of attitudes on the
    /// equatorial site's start frame, with quaternion components below -0.41, and on a start
    /// frame along the ECI axes with rotations about one or two axes, whose quaternions have
    /// exact zero components (the step re-normalises the quaternion from its four squares).
    #[test]
    fn a_step_without_rates_keeps_the_attitude() {
        use crate::dynamics::state::PaperState;
        use crate::frames::StartAngles;
        let earth = EarthModel::reference();
        let vehicle = without_loads();
        let aero = AeroTables::new(&vehicle.aero);
        let segment = vehicle.segment(0.0);
        let site = LaunchFrames::new(LaunchSite { latitude_rad: 0.0, longitude_rad: 0.0, azimuth_rad: 0.0 });
        let eci_axes = LaunchFrames { start_from_eci: Matrix3::identity(), ..site };
        let settings = FormulationSettings::default();
        let grid = [-2.5, -1.2, 0.0, 0.7, 3.0];
        let mut on_site = Vec::new();
        for &roll in &grid {
            for &yaw in &[-1.2, 0.0, 0.7] {
                for &pitch in &grid {
                    on_site.push((roll, yaw, pitch));
                }
            }
        }
        let on_axes = [(0.0, 0.0, 0.0), (0.7, 0.0, 0.0), (0.0, -1.2, 0.0), (0.0, 0.0, 2.5), (0.4, 0.0, -2.0)];
        let (mut worst, mut zero_component, mut below) = (0.0f64, false, false);
        for (frames, attitudes) in [(&site, &on_site[..]), (&eci_axes, &on_axes[..])] {
            let ctx = RhsContext {
                vehicle: &vehicle,
                aero: &aero,
                segment: &segment,
                frames,
                earth: &earth,
                settings: &settings,
                commands: Commands::default(),
            };
            for &(roll, yaw, pitch) in attitudes {
                let start = StartAngles { roll_phi_rad: roll, yaw_psi_rad: yaw, pitch_theta_rad: pitch };
                let s0 = PaperState {
                    speed_m_s: 0.0,
                    climb_gamma_rad: std::f64::consts::FRAC_PI_2,
                    radius_m: earth.equatorial_radius_m + 10.0,
                    start,
                    ..PaperState::default()
                };
                let c0 = cartesian_from_paper(&s0.to_vector(), frames, 0.0);
                zero_component |= (6..10).any(|i| c0[i] == 0.0);
                below |= (6..10).any(|i| c0[i] < -0.41);
                let s1 = PaperState::from_vector(&cartesian_rk4_step(0.0, &s0.to_vector(), 0.1, &ctx));
                let d = (body_from_start(&s1.start) - body_from_start(&start)).abs().max();
                // Measured 1.1e-15 at worst (of the matrix elements); allowed 3e-15.
                assert!(d <= 3e-15, "start angles {start:?}: {:?} after the step ({d:e})", s1.start);
                worst = worst.max(d);
            }
        }
        assert!(zero_component && below, "the grid holds both kinds of quaternion");
    }
}
