//! The oracle: the same vehicle integrated in an inertial Cartesian frame with a quaternion
//! attitude, written to share as little as possible with the paper's formulation.
//!
//! # What is its own
//!
//! - State: ECI position and velocity, the unit quaternion `q_IB` (body to ECI), body rates
//!   relative to inertial space, the actuator deflections ([`OracleState`]).
//! - Translational law: `dv/dt = F/m + g(r)` in ECI, no rotating-frame terms at all (the
//!   Earth's rotation enters only through the air-relative velocity `v - Omega x r`).
//! - Gravitation: its own Cartesian gradient of the J2 potential ([`oracle_gravity`]),
//!   from the [`EarthModel`]'s numbers (not `environment::gravity`, not the radial/north
//!   form of the paper's right-hand side).
//! - Attitude: quaternion kinematics `dq/dt = q (x) (0, w) / 2` and the full Euler equation
//!   `J dw/dt = M - w x J w` (not relation (9)'s expanded form).
//! - Height above the ellipsoid: its own fixed-point iteration on the geodetic latitude
//!   ([`oracle_geodetic`]), not `EarthModel`'s closed form.
//! - Local frames and angles: north/east/down axes built from the position by cross
//!   products, and gamma, chi, alpha, beta*, mu read off vectors by its own formulas
//!   ([`OracleState::flight_angles`]), not `crate::frames`' matrices and extractions.
//! - RK4 and the sub-steps that land on the vehicle's breakpoints (its own few lines).
//!
//! # What it still shares with the plant
//!
//! The vehicle model: the loads of [`crate::dynamics::loads::body_loads`] (relation (10)
//! evaluated directly, not through the plant's prepared `AeroTables`; thrust and RCS
//! (11)-(12); the mass, centre-of-mass and inertia tables), the US-76 atmosphere, and the
//! actuator lag (36); the numbers of the [`EarthModel`]. And, to start from a plant's state,
//! the conversion [`crate::plant::inertial_state`] (its inverse is tested in
//! `tests/plant_closed_forms.rs`). A disagreement between the two therefore points at the
//! translational equations (1)-(4), the Euler kinematics (13)-(20), the aerodynamic-angle
//! equations (21)-(25), the gravity components or the frame conventions.

use nalgebra::{Matrix3, Quaternion, SVector, UnitQuaternion, Vector3};

use crate::dynamics::loads::{body_loads, BodyLoads, LoadsInput};
use crate::dynamics::{GravityModel, LaunchFrames, PaperState};
use crate::environment::earth::EarthModel;
use crate::frames::body_from_start;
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

/// The paper's flight-path and aerodynamic angles, as the oracle reads them off its vectors.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OracleAngles {
    /// Climb angle gamma: the Earth-relative velocity above the local horizontal (the plane
    /// normal to the geocentric radius, as the paper's G frame) [rad].
    pub climb_gamma_rad: f64,
    /// Track angle chi, from north towards the west [rad].
    pub track_chi_rad: f64,
    /// Incidence alpha [rad].
    pub alpha_rad: f64,
    /// Sideslip beta* [rad].
    pub beta_rad: f64,
    /// Bank mu about the velocity [rad].
    pub mu_rad: f64,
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

    /// Earth-relative velocity in ECI components on the reference Earth [m/s].
    pub fn velocity_rel_earth_eci_m_s(&self) -> Vector3<f64> {
        self.velocity_rel_earth_on(&EarthModel::reference())
    }

    /// Earth-relative velocity `v - Omega x r` in ECI components [m/s].
    pub fn velocity_rel_earth_on(&self, earth: &EarthModel) -> Vector3<f64> {
        self.velocity_eci_m_s - earth.rotation_vector_rad_s().cross(&self.position_eci_m)
    }

    /// Incidence and sideslip on the reference Earth (see [`OracleState::alpha_beta_on`]).
    pub fn alpha_beta_rad(&self) -> (f64, f64) {
        self.alpha_beta_on(&EarthModel::reference())
    }

    /// Incidence and sideslip read off the body-axis air velocity
    /// (V_body = V [c_a c_b, -s_a c_b, s_b]).
    pub fn alpha_beta_on(&self, earth: &EarthModel) -> (f64, f64) {
        let vb = self.body_from_eci() * self.velocity_rel_earth_on(earth);
        let v = vb.norm();
        ((-vb.y).atan2(vb.x), (vb.z / v).clamp(-1.0, 1.0).asin())
    }

    /// Local north, east and down unit vectors of the geocentric (spherical) local frame,
    /// ECI components: down along `-r`, east along `z x r`, north completing the triad.
    /// Undefined on the polar axis.
    pub fn local_north_east_down(&self) -> (Vector3<f64>, Vector3<f64>, Vector3<f64>) {
        let down = -self.position_eci_m.normalize();
        let east = Vector3::z().cross(&self.position_eci_m).normalize();
        let north = east.cross(&down);
        (north, east, down)
    }

    /// The Earth-relative velocity in the local north, east, down axes [m/s].
    pub fn velocity_ned_m_s(&self, earth: &EarthModel) -> Vector3<f64> {
        let (n, e, d) = self.local_north_east_down();
        let v = self.velocity_rel_earth_on(earth);
        Vector3::new(v.dot(&n), v.dot(&e), v.dot(&d))
    }

    /// gamma, chi, alpha, beta*, mu read off the oracle's vectors. The quasi-velocity axes:
    /// x along the Earth-relative velocity, z horizontal to its right (`x_V x up`), y
    /// completing the triad (upwards); mu is then the angle of the body z axis about x_V,
    /// from `z_B . y_V = -cos(beta*) sin(mu)` and `z_B . z_V = cos(beta*) cos(mu)`.
    /// Undefined for a vertical (chi, mu) or zero (all) velocity.
    pub fn flight_angles(&self, earth: &EarthModel) -> OracleAngles {
        let (n, e, d) = self.local_north_east_down();
        let v = self.velocity_rel_earth_on(earth);
        let speed = v.norm();
        let up = -d;
        let climb_gamma_rad = (v.dot(&up) / speed).clamp(-1.0, 1.0).asin();
        let track_chi_rad = (-v.dot(&e)).atan2(v.dot(&n));
        let x_v = v / speed;
        let z_v = x_v.cross(&up).normalize();
        let y_v = z_v.cross(&x_v);
        let (alpha_rad, beta_rad) = self.alpha_beta_on(earth);
        let z_b = self.attitude_ib * Vector3::z();
        let mu_rad = (-z_b.dot(&y_v)).atan2(z_b.dot(&z_v));
        OracleAngles { climb_gamma_rad, track_chi_rad, alpha_rad, beta_rad, mu_rad }
    }
}

/// The oracle's gravitation [m/s^2] at `r` (ECI, z along the axis): the gradient of
/// `U = mu/r - mu J2 a^2 (3 z^2 - r^2) / (2 r^5)`, written out as
/// `g = -mu r_vec / r^3 + (3/2) mu J2 a^2 / r^5 [ (5 z^2/r^2 - 1) x, (5 z^2/r^2 - 1) y, (5 z^2/r^2 - 3) z ]`.
pub fn oracle_gravity(model: GravityModel, earth: &EarthModel, r: &Vector3<f64>) -> Vector3<f64> {
    let rn = r.norm();
    let point = -r * (earth.gm_m3_s2 / (rn * rn * rn));
    match model {
        GravityModel::None => Vector3::zeros(),
        GravityModel::PointMass => point,
        GravityModel::J2 => {
            let k = 1.5 * earth.gm_m3_s2 * earth.j2 * earth.equatorial_radius_m.powi(2) / rn.powi(5);
            let w = 5.0 * r.z * r.z / (rn * rn);
            point + Vector3::new((w - 1.0) * r.x, (w - 1.0) * r.y, (w - 3.0) * r.z) * k
        }
    }
}

/// Geodetic latitude [rad] and height above `earth`'s ellipsoid [m] of an Earth-centred
/// position, by the fixed-point iteration `lat <- atan2(z + e^2 N(lat) sin(lat), rho)`,
/// `N = a / sqrt(1 - e^2 sin^2 lat)`, from the geocentric latitude, until the latitude
/// moves by less than 1e-15 rad (it contracts by about e^2 per pass: 6 passes near the
/// surface); then `h = rho cos(lat) + z sin(lat) - a^2 / N` (exact for any latitude).
pub fn oracle_geodetic(earth: &EarthModel, r: &Vector3<f64>) -> (f64, f64) {
    let a = earth.equatorial_radius_m;
    let e2 = earth.flattening * (2.0 - earth.flattening);
    let rho = r.x.hypot(r.y);
    let mut lat = r.z.atan2(rho);
    for _ in 0..50 {
        let s = lat.sin();
        let n = a / (1.0 - e2 * s * s).sqrt();
        let next = (r.z + e2 * n * s).atan2(rho);
        let done = (next - lat).abs() < 1e-15;
        lat = next;
        if done {
            break;
        }
    }
    let s = lat.sin();
    let n = a / (1.0 - e2 * s * s).sqrt();
    (lat, rho * lat.cos() + r.z * s - a * a / n)
}

/// The oracle's right-hand side; returns the derivative and the loads.
pub fn oracle_evaluate(
    t_s: f64,
    x: &OracleVector,
    vehicle: &VehicleParams,
    segment: &VehicleSegment,
    commands: &Commands,
    gravity_model: GravityModel,
    earth: &EarthModel,
) -> (OracleVector, BodyLoads) {
    let s = OracleState::from_vector(x);
    let a_bi = s.body_from_eci();
    let v_rel = s.velocity_rel_earth_on(earth);
    let (alpha, beta) = if v_rel.norm() > 0.0 { s.alpha_beta_on(earth) } else { (0.0, 0.0) };
    let (_, altitude_m) = oracle_geodetic(earth, &s.position_eci_m);
    let loads = body_loads(
        vehicle,
        segment,
        &LoadsInput {
            table_time_s: t_s,
            altitude_m,
            airspeed_m_s: v_rel.norm(),
            alpha_rad: alpha,
            beta_rad: beta,
            body_rate_rad_s: s.body_rate_rad_s,
            deflections: s.deflections,
        },
    );
    let gravity = oracle_gravity(gravity_model, earth, &s.position_eci_m);
    let accel = a_bi.transpose() * loads.force_body_n / loads.mass.mass_kg + gravity;
    // Full Euler equation with J = diag(A, B, B).
    let j = Vector3::new(
        loads.mass.roll_inertia_kg_m2,
        loads.mass.transverse_inertia_kg_m2,
        loads.mass.transverse_inertia_kg_m2,
    );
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

/// A stepping oracle, sub-stepping so that no RK4 step crosses a vehicle breakpoint.
#[derive(Clone, Debug)]
pub struct Oracle {
    pub vehicle: VehicleParams,
    pub breakpoints: Vec<f64>,
    pub max_step_s: f64,
    pub time_s: f64,
    pub state: OracleVector,
    pub commands: Commands,
    pub gravity: GravityModel,
    pub earth: EarthModel,
}

impl Oracle {
    /// An oracle on the reference Earth.
    pub fn new(
        vehicle: VehicleParams,
        gravity: GravityModel,
        max_step_s: f64,
        time_s: f64,
        state: OracleState,
    ) -> Self {
        Oracle::on(EarthModel::reference(), vehicle, gravity, max_step_s, time_s, state)
    }

    /// An oracle on `earth`.
    pub fn on(
        earth: EarthModel,
        vehicle: VehicleParams,
        gravity: GravityModel,
        max_step_s: f64,
        time_s: f64,
        state: OracleState,
    ) -> Self {
        let breakpoints = vehicle.breakpoint_times();
        Oracle {
            vehicle,
            breakpoints,
            max_step_s,
            time_s,
            state: state.to_vector(),
            commands: Commands::default(),
            gravity,
            earth,
        }
    }

    pub fn state(&self) -> OracleState {
        OracleState::from_vector(&self.state)
    }

    /// Integrates to `time + h` with the commands held: `[t, t + h]` is cut at every
    /// breakpoint inside it, and each piece into equal RK4 steps no longer than `max_step_s`.
    pub fn step(&mut self, h: f64) {
        let (t0, t1) = (self.time_s, self.time_s + h);
        let mut cuts: Vec<f64> = vec![t0];
        cuts.extend(self.breakpoints.iter().copied().filter(|&b| b > t0 && b < t1));
        cuts.push(t1);
        let mut x = self.state;
        for w in cuts.windows(2) {
            let n = ((w[1] - w[0]) / self.max_step_s).ceil().max(1.0) as usize;
            let dt = (w[1] - w[0]) / n as f64;
            let segment = self.vehicle.segment(0.5 * (w[0] + w[1]));
            let f = |t: f64, x: &OracleVector| {
                oracle_evaluate(t, x, &self.vehicle, &segment, &self.commands, self.gravity, &self.earth).0
            };
            for i in 0..n {
                let ta = w[0] + dt * i as f64;
                let tb = if i + 1 == n { w[1] } else { ta + dt };
                let hh = tb - ta;
                let k1 = f(ta, &x);
                let k2 = f(ta + 0.5 * hh, &(x + k1 * (0.5 * hh)));
                let k3 = f(ta + 0.5 * hh, &(x + k2 * (0.5 * hh)));
                let k4 = f(tb, &(x + k3 * hh));
                x += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (hh / 6.0);
                // Re-normalise the quaternion (RK4 does not keep the unit norm).
                let qn = (x[6] * x[6] + x[7] * x[7] + x[8] * x[8] + x[9] * x[9]).sqrt();
                for k in 6..10 {
                    x[k] /= qn;
                }
            }
        }
        self.state = x;
        self.time_s = t1;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::environment::gravity::j2_gravity_cartesian;

    #[test]
    fn the_oracles_gravity_is_the_environments_cartesian_j2() {
        let earth = EarthModel::reference();
        for r in [Vector3::new(6.4e6, 1e5, 2e6), Vector3::new(-3e6, 4e6, -5e6), Vector3::new(1e3, -2e3, 6.9e6)] {
            let d = (oracle_gravity(GravityModel::J2, &earth, &r) - j2_gravity_cartesian(&r)).norm();
            assert!(d < 1e-13 * j2_gravity_cartesian(&r).norm(), "{r:?}: {d:e}");
        }
    }
}
