//! The oracle: the same forces and moments integrated in an inertial Cartesian frame with a
//! quaternion attitude.
//!
//! Nothing here uses the paper's kinematics: position and velocity are ECI vectors,
//! gravity is the Cartesian J2 formula, the attitude is a unit quaternion `q_IB` (body to
//! ECI), the rates obey the full Euler equation `J dw/dt = M - w x J w`, and the
//! aerodynamic angles are read off the body-axis air velocity. Only the loads function
//! ([`crate::dynamics::loads::body_loads`]) and the actuator lag are shared with the paper's
//! formulation, so a disagreement between the two points at the translational equations,
//! relations (3)-(4), (13)-(25) or the frame conventions.

use nalgebra::{Matrix3, SVector, UnitQuaternion, Vector3, Quaternion};

use crate::dynamics::loads::{body_loads, BodyLoads, LoadsInput};
use crate::dynamics::{GravityModel, LaunchFrames, PaperState};
use crate::environment::constants::{EARTH_GM_M3_S2, EARTH_ROTATION_RATE_RAD_S};
use crate::environment::gravity::j2_gravity_cartesian;
use crate::frames::body_from_start;
use crate::integration::{rk4_step, substeps};
use crate::plant::inertial_state;
use crate::vehicle::actuators::{Commands, Deflections};
use crate::vehicle::{VehicleParams, VehicleSegment};

/// Oracle state length: r (3), v (3), q_IB (4: w, i, j, k), omega (3), deflections (3).
pub const ORACLE_LEN: usize = 16;
pub type OracleVector = SVector<f64, ORACLE_LEN>;

/// The oracle's state, named.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OracleState {
    pub position_eci_m: Vector3<f64>,
    pub velocity_eci_m_s: Vector3<f64>,
    /// Body-to-ECI rotation.
    pub attitude_ib: UnitQuaternion<f64>,
    /// Body rates relative to inertial space, body axes [rad/s].
    pub body_rate_rad_s: Vector3<f64>,
    pub deflections: Deflections,
}

impl OracleState {
    pub fn to_vector(&self) -> OracleVector {
        let q = self.attitude_ib.quaternion();
        let mut x = OracleVector::zeros();
        x.fixed_rows_mut::<3>(0).copy_from(&self.position_eci_m);
        x.fixed_rows_mut::<3>(3).copy_from(&self.velocity_eci_m_s);
        x[6] = q.w;
        x[7] = q.i;
        x[8] = q.j;
        x[9] = q.k;
        x.fixed_rows_mut::<3>(10).copy_from(&self.body_rate_rad_s);
        x[13] = self.deflections.roll;
        x[14] = self.deflections.yaw_m_rad;
        x[15] = self.deflections.pitch_n_rad;
        x
    }

    pub fn from_vector(x: &OracleVector) -> Self {
        OracleState {
            position_eci_m: x.fixed_rows::<3>(0).into_owned(),
            velocity_eci_m_s: x.fixed_rows::<3>(3).into_owned(),
            attitude_ib: UnitQuaternion::from_quaternion(Quaternion::new(x[6], x[7], x[8], x[9])),
            body_rate_rad_s: x.fixed_rows::<3>(10).into_owned(),
            deflections: Deflections { roll: x[13], yaw_m_rad: x[14], pitch_n_rad: x[15] },
        }
    }

    /// The oracle state equal to a paper state at mission time `t_s`.
    pub fn from_paper(s: &PaperState, frames: &LaunchFrames, t_s: f64) -> Self {
        let (r, v) = inertial_state(s, frames, t_s);
        let a_bi = body_from_start(&s.start) * frames.start_from_eci;
        OracleState {
            position_eci_m: r,
            velocity_eci_m_s: v,
            attitude_ib: UnitQuaternion::from_matrix(&a_bi.transpose()),
            body_rate_rad_s: s.body_rate_rad_s,
            deflections: s.deflections,
        }
    }

    /// `A_BI`: ECI to body.
    pub fn body_from_eci(&self) -> Matrix3<f64> {
        self.attitude_ib.to_rotation_matrix().matrix().transpose()
    }

    /// Earth-relative velocity in ECI components [m/s].
    pub fn velocity_rel_earth_eci_m_s(&self) -> Vector3<f64> {
        self.velocity_eci_m_s - Vector3::new(0.0, 0.0, EARTH_ROTATION_RATE_RAD_S).cross(&self.position_eci_m)
    }

    /// Incidence and sideslip read off the body-axis air velocity
    /// (V_body = V [c_a c_b, -s_a c_b, s_b]).
    pub fn alpha_beta_rad(&self) -> (f64, f64) {
        let vb = self.body_from_eci() * self.velocity_rel_earth_eci_m_s();
        let v = vb.norm();
        ((-vb.y).atan2(vb.x), (vb.z / v).clamp(-1.0, 1.0).asin())
    }
}

/// The oracle's right-hand side; returns the derivative and the loads.
pub fn oracle_evaluate(
    t_s: f64,
    x: &OracleVector,
    vehicle: &VehicleParams,
    segment: &VehicleSegment,
    commands: &Commands,
    gravity_model: GravityModel,
) -> (OracleVector, BodyLoads) {
    let s = OracleState::from_vector(x);
    let a_bi = s.body_from_eci();
    let v_rel = s.velocity_rel_earth_eci_m_s();
    let (alpha, beta) = s.alpha_beta_rad();
    let loads = body_loads(
        vehicle,
        segment,
        &LoadsInput {
            table_time_s: t_s,
            radius_m: s.position_eci_m.norm(),
            airspeed_m_s: v_rel.norm(),
            alpha_rad: alpha,
            beta_rad: beta,
            body_rate_rad_s: s.body_rate_rad_s,
            deflections: s.deflections,
        },
    );
    let r = s.position_eci_m;
    let gravity = match gravity_model {
        GravityModel::None => Vector3::zeros(),
        GravityModel::PointMass => -r * (EARTH_GM_M3_S2 / r.norm().powi(3)),
        GravityModel::J2 => j2_gravity_cartesian(&r),
    };
    let accel = a_bi.transpose() * loads.force_body_n / loads.mass.mass_kg + gravity;
    // Full Euler equation with J = diag(A, B, B).
    let j = Vector3::new(loads.mass.roll_inertia_kg_m2, loads.mass.transverse_inertia_kg_m2, loads.mass.transverse_inertia_kg_m2);
    let w = s.body_rate_rad_s;
    let jw = w.component_mul(&j);
    let w_dot = (loads.moment_body_n_m - w.cross(&jw)).component_div(&j);
    // Quaternion kinematics: dq/dt = 1/2 q (x) (0, w).
    let q = s.attitude_ib.quaternion();
    let q_dot = q * Quaternion::new(0.0, w.x, w.y, w.z) * 0.5;
    let d = vehicle.actuators.rates(&s.deflections, commands);
    let mut dx = OracleVector::zeros();
    dx.fixed_rows_mut::<3>(0).copy_from(&s.velocity_eci_m_s);
    dx.fixed_rows_mut::<3>(3).copy_from(&accel);
    dx[6] = q_dot.w;
    dx[7] = q_dot.i;
    dx[8] = q_dot.j;
    dx[9] = q_dot.k;
    dx.fixed_rows_mut::<3>(10).copy_from(&w_dot);
    dx[13] = d.roll;
    dx[14] = d.yaw_m_rad;
    dx[15] = d.pitch_n_rad;
    (dx, loads)
}

/// A stepping oracle, with the same sub-stepping at breakpoints as the plant.
#[derive(Clone, Debug)]
pub struct Oracle {
    pub vehicle: VehicleParams,
    pub breakpoints: Vec<f64>,
    pub max_step_s: f64,
    pub time_s: f64,
    pub state: OracleVector,
    pub commands: Commands,
    pub gravity: GravityModel,
}

impl Oracle {
    pub fn new(vehicle: VehicleParams, gravity: GravityModel, max_step_s: f64, time_s: f64, state: OracleState) -> Self {
        let breakpoints = vehicle.breakpoint_times();
        Oracle { vehicle, breakpoints, max_step_s, time_s, state: state.to_vector(), commands: Commands::default(), gravity }
    }

    pub fn state(&self) -> OracleState {
        OracleState::from_vector(&self.state)
    }

    /// Integrates to `time + h` with the commands held.
    pub fn step(&mut self, h: f64) {
        let t1 = self.time_s + h;
        let mut x = self.state;
        for (ta, tb) in substeps(self.time_s, t1, self.max_step_s, &self.breakpoints) {
            let segment = self.vehicle.segment(0.5 * (ta + tb));
            let (vehicle, commands, gravity) = (&self.vehicle, self.commands, self.gravity);
            let mut f = |t: f64, x: &OracleVector| oracle_evaluate(t, x, vehicle, &segment, &commands, gravity).0;
            x = rk4_step(&mut f, ta, &x, tb - ta);
            // Re-normalise the quaternion (RK4 does not keep the unit norm).
            let n = (x[6] * x[6] + x[7] * x[7] + x[8] * x[8] + x[9] * x[9]).sqrt();
            for i in 6..10 {
                x[i] /= n;
            }
        }
        self.state = x;
        self.time_s = t1;
    }
}
