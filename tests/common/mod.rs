//! Shared helpers of the Rust integration tests: modified vehicles and a simple attitude
//! loop that is independent of the project's guidance (so that the plant's verification
//! does not depend on the controller under test).
#![allow(dead_code)]

pub mod nesc;

use microlauncher::dynamics::PaperState;
use microlauncher::frames::start_angles_from_matrix;
use microlauncher::vehicle::actuators::Commands;
use microlauncher::vehicle::VehicleParams;
use microlauncher::verification::cartesian::OracleState;
use nalgebra::Vector3;

/// The reference vehicle with every aerodynamic coefficient set to zero.
pub fn without_aerodynamics(mut v: VehicleParams) -> VehicleParams {
    let a = &mut v.aero;
    for c in [
        &mut a.a1, &mut a.a2, &mut a.a3, &mut a.a4, &mut a.a13, &mut a.b1, &mut a.b2, &mut a.b3, &mut a.b4, &mut a.c1,
        &mut a.c2, &mut a.c3, &mut a.c5, &mut a.d1, &mut a.d2, &mut a.d3, &mut a.d4,
    ] {
        c.iter_mut().for_each(|x| *x = 0.0);
    }
    v
}

/// The reference vehicle with no main-engine thrust at all.
pub fn without_thrust(mut v: VehicleParams) -> VehicleParams {
    for s in &mut v.stages {
        s.thrust_table.iter_mut().for_each(|p| p.thrust_vac_n = 0.0);
    }
    v
}

/// What the test attitude loop reads, from either formulation.
#[derive(Clone, Copy, Debug)]
pub struct Measured {
    pub t_s: f64,
    pub roll_rad: f64,
    pub yaw_rad: f64,
    pub pitch_rad: f64,
    pub rates: Vector3<f64>,
    pub alpha_rad: f64,
    pub beta_rad: f64,
}

impl Measured {
    pub fn from_paper(t_s: f64, s: &PaperState) -> Self {
        Measured {
            t_s,
            roll_rad: s.start.roll_phi_rad,
            yaw_rad: s.start.yaw_psi_rad,
            pitch_rad: s.start.pitch_theta_rad,
            rates: s.body_rate_rad_s,
            alpha_rad: s.aero.incidence_alpha_rad,
            beta_rad: s.aero.sideslip_beta_rad,
        }
    }

    /// From the oracle: start-frame angles and aerodynamic angles extracted from its own
    /// rotation matrix and velocity.
    pub fn from_oracle(t_s: f64, o: &OracleState, start_from_eci: &nalgebra::Matrix3<f64>) -> Self {
        let a_bs = o.body_from_eci() * start_from_eci.transpose();
        let e = start_angles_from_matrix(&a_bs);
        let (alpha, beta) = o.alpha_beta_rad();
        Measured {
            t_s,
            roll_rad: e.roll_phi_rad,
            yaw_rad: e.yaw_psi_rad,
            pitch_rad: e.pitch_theta_rad,
            rates: o.body_rate_rad_s,
            alpha_rad: alpha,
            beta_rad: beta,
        }
    }
}

/// A plain PD attitude loop: the paper's timeline (vertical to 2 s, pitch-over to 58 deg by
/// 7 s, constant pitch for 10 s) and then zero incidence and sideslip (gravity turn). The
/// nozzle commands are scaled by the vehicle's control authority B / (T l) from the
/// reference tables, so that the loop has the same bandwidth (6 rad/s) on every stage.
pub fn test_autopilot(m: &Measured) -> Commands {
    let (t1, t2, hold_end) = (2.0, 7.0, 17.0);
    let theta1 = 58f64.to_radians();
    let vertical = 90f64.to_radians();
    let (pitch_err, yaw_err) = if m.t_s < t1 {
        (m.pitch_rad - vertical, m.yaw_rad)
    } else if m.t_s < t2 {
        let f = (m.t_s - t1) / (t2 - t1);
        (m.pitch_rad - (vertical + f * (theta1 - vertical)), m.yaw_rad)
    } else if m.t_s < hold_end {
        (m.pitch_rad - theta1, m.yaw_rad)
    } else {
        (m.alpha_rad, m.beta_rad)
    };
    let vehicle = reference_vehicle();
    let seg = vehicle.segment(m.t_s);
    let mp = seg.mass_properties(m.t_s);
    let arm = seg.nozzle_exit_from_nose_m() - mp.x_cg_from_nose_m;
    let authority = seg.thrust_vac_n(m.t_s) * arm / mp.transverse_inertia_kg_m2; // rad/s^2 per rad
    let (wn, zeta) = (6.0, 0.7);
    let (k_att, k_rate) = if authority > 1.0 { (wn * wn / authority, 2.0 * zeta * wn / authority) } else { (0.0, 0.0) };
    let (k_roll, k_p) = (2.0, 4.0);
    Commands {
        u_l: -k_roll * m.roll_rad - k_p * m.rates.x,
        u_m: -k_att * yaw_err - k_rate * m.rates.y,
        u_n: -k_att * pitch_err - k_rate * m.rates.z,
    }
}

fn reference_vehicle() -> &'static VehicleParams {
    static V: std::sync::OnceLock<VehicleParams> = std::sync::OnceLock::new();
    V.get_or_init(VehicleParams::reference)
}
