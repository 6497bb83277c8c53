//! The paper's state vector: named fields over a fixed-size vector.
//!
//! The integrator sees `SVector<f64, 21>`; the model sees names. The ordering is fixed and
//! documented here because it is also the layout of a serialised FMU state.

use nalgebra::{SVector, Vector3};

use crate::frames::{AeroAngles, GeographicAngles, StartAngles};
use crate::vehicle::actuators::Deflections;

/// Number of integrated states.
pub const STATE_LEN: usize = 21;

/// The integrator's view of the state.
pub type StateVector = SVector<f64, STATE_LEN>;

/// The 6DOF state, integrated together as the paper does.
///
/// Translational (quasi-velocity frame and spherical coordinates, relations (1)-(4)),
/// rotational (body rates, relation (5)), both attitude-angle sets (13) and (19), the
/// aerodynamic angles (24) and the actuator deflections (36).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PaperState {
    /// Earth-relative speed V [m/s].
    pub speed_m_s: f64,
    /// Climb angle gamma above the local horizontal [rad].
    pub climb_gamma_rad: f64,
    /// Track angle chi, positive from north towards the west [rad].
    pub track_chi_rad: f64,
    /// Geocentric latitude phi [rad].
    pub latitude_rad: f64,
    /// Earth-fixed longitude lambda, positive east [rad].
    pub longitude_rad: f64,
    /// Distance from the Earth's centre R [m].
    pub radius_m: f64,
    /// Body rates relative to inertial space, in body axes: p, q, r [rad/s].
    pub body_rate_rad_s: Vector3<f64>,
    /// Start-frame 3-2-1 angles (relation 13).
    pub start: StartAngles,
    /// Geographic 2-3-1 angles (relation 19).
    pub geographic: GeographicAngles,
    /// Aerodynamic angles mu, beta*, alpha (relation 24).
    pub aero: AeroAngles,
    /// Actuator deflections delta_l, delta_m, delta_n (relation 36).
    pub deflections: Deflections,
}

impl PaperState {
    /// Packs the named state into the integrator's vector.
    pub fn to_vector(&self) -> StateVector {
        let mut x = StateVector::zeros();
        x[0] = self.speed_m_s;
        x[1] = self.climb_gamma_rad;
        x[2] = self.track_chi_rad;
        x[3] = self.latitude_rad;
        x[4] = self.longitude_rad;
        x[5] = self.radius_m;
        x[6] = self.body_rate_rad_s.x;
        x[7] = self.body_rate_rad_s.y;
        x[8] = self.body_rate_rad_s.z;
        x[9] = self.start.roll_phi_rad;
        x[10] = self.start.yaw_psi_rad;
        x[11] = self.start.pitch_theta_rad;
        x[12] = self.geographic.roll_phi_g_rad;
        x[13] = self.geographic.yaw_psi_g_rad;
        x[14] = self.geographic.pitch_theta_g_rad;
        x[15] = self.aero.bank_mu_rad;
        x[16] = self.aero.sideslip_beta_rad;
        x[17] = self.aero.incidence_alpha_rad;
        x[18] = self.deflections.roll;
        x[19] = self.deflections.yaw_m_rad;
        x[20] = self.deflections.pitch_n_rad;
        x
    }

    /// Unpacks the integrator's vector.
    pub fn from_vector(x: &StateVector) -> Self {
        PaperState {
            speed_m_s: x[0],
            climb_gamma_rad: x[1],
            track_chi_rad: x[2],
            latitude_rad: x[3],
            longitude_rad: x[4],
            radius_m: x[5],
            body_rate_rad_s: Vector3::new(x[6], x[7], x[8]),
            start: StartAngles { roll_phi_rad: x[9], yaw_psi_rad: x[10], pitch_theta_rad: x[11] },
            geographic: GeographicAngles { roll_phi_g_rad: x[12], yaw_psi_g_rad: x[13], pitch_theta_g_rad: x[14] },
            aero: AeroAngles { bank_mu_rad: x[15], sideslip_beta_rad: x[16], incidence_alpha_rad: x[17] },
            deflections: Deflections { roll: x[18], yaw_m_rad: x[19], pitch_n_rad: x[20] },
        }
    }

    /// Names of the vector components, in order (for logs and error messages).
    pub const NAMES: [&'static str; STATE_LEN] = [
        "speed",
        "climb_angle",
        "track_angle",
        "latitude",
        "longitude",
        "radius",
        "p",
        "q",
        "r",
        "start.roll",
        "start.yaw",
        "start.pitch",
        "geographic.roll",
        "geographic.yaw",
        "geographic.pitch",
        "bank",
        "sideslip",
        "incidence",
        "delta_l",
        "delta_m",
        "delta_n",
    ];
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn vector_round_trip_is_exact() {
        let mut x = StateVector::zeros();
        for i in 0..STATE_LEN {
            x[i] = (i as f64 + 1.0) * 0.37;
        }
        assert_eq!(PaperState::from_vector(&x).to_vector(), x);
    }
}
