//! The LauncherPlant's Real outputs (value references 100 + i, [`OUTPUTS`]): the table of
//! names, units and descriptions, and their values from the running plant, kept in the
//! array the layer's output block serves.

use super::*;

/// Real outputs: name, unit, description. Value reference 100 + index.
pub const OUTPUTS: [(&str, &str, &str); 39] = [
    ("altitude", "m", "Altitude above the equatorial radius"),
    ("speed", "m/s", "Earth-relative speed V"),
    ("mach", "1", "Mach number"),
    ("dynamic_pressure", "Pa", "Dynamic pressure"),
    ("mass", "kg", "Vehicle mass"),
    ("climb_angle", "rad", "Climb angle gamma (Fig. 5 'ga')"),
    // The 19 values the AttitudeController reads, in the order of its inputs (vr 106-124):
    // a master passes them to the controller as one consecutive block, as read.
    ("attitude.start.roll", "rad", "Start-frame roll phi, relation (13) (Fig. 7 'fi')"),
    ("attitude.start.yaw", "rad", "Start-frame yaw psi, relation (13) (Fig. 6 'ps')"),
    ("attitude.start.pitch", "rad", "Start-frame pitch theta, relation (13) (Fig. 5 'Te')"),
    ("attitude.geographic.roll", "rad", "Geographic roll phi_g, relation (19)"),
    ("attitude.geographic.yaw", "rad", "Geographic yaw (heading) psi_g, positive towards west, relation (19)"),
    ("attitude.geographic.pitch", "rad", "Geographic pitch theta_g above the horizon, relation (19)"),
    ("rates.p", "rad/s", "Roll rate p (inertial, body axes) (Fig. 7 'p')"),
    ("rates.q", "rad/s", "Body rate q about y (yaw channel)"),
    ("rates.r", "rad/s", "Body rate r about z (pitch channel)"),
    ("aero.alpha", "rad", "Incidence alpha, relation (24) (Fig. 5 'alfa')"),
    ("aero.beta", "rad", "Sideslip beta*, relation (24) (Fig. 6 'beta')"),
    ("actuator.delta_l", "1", "Equivalent roll RCS deflection delta_l (Fig. 7 'dl')"),
    ("actuator.delta_m", "rad", "Yaw-channel thrust deflection delta_m (Fig. 6 'dm')"),
    ("actuator.delta_n", "rad", "Pitch-channel thrust deflection delta_n (Fig. 5 'dn')"),
    ("orbit.eccentricity", "1", "Osculating eccentricity"),
    ("orbit.inclination", "rad", "Osculating inclination"),
    ("orbit.eccentric_anomaly", "rad", "Osculating eccentric anomaly (psi of relations 31-32)"),
    ("track_angle", "rad", "Track angle chi, positive from north towards west (Fig. 6 'hi')"),
    ("thrust", "N", "Main-engine thrust after the ambient-pressure correction"),
    // The others.
    ("aero.bank", "rad", "Aerodynamic bank angle mu, relation (24)"),
    ("orbit.semi_major_axis", "m", "Osculating semi-major axis"),
    ("orbit.perigee_altitude", "m", "Osculating perigee altitude above the equatorial radius"),
    ("orbit.apogee_altitude", "m", "Osculating apogee altitude above the equatorial radius (1e30 for an open orbit)"),
    ("latitude", "rad", "Geocentric latitude"),
    ("longitude", "rad", "Earth-fixed longitude"),
    ("propellant_remaining", "kg", "Propellant left in the stage the vehicle is on"),
    ("axial_acceleration", "m/s2", "Non-gravitational acceleration along the body axis"),
    ("position_eci.x", "m", "Inertial position, x"),
    ("position_eci.y", "m", "Inertial position, y"),
    ("position_eci.z", "m", "Inertial position, z (Earth's axis)"),
    ("velocity_eci.x", "m/s", "Inertial velocity, x"),
    ("velocity_eci.y", "m/s", "Inertial velocity, y"),
    ("velocity_eci.z", "m/s", "Inertial velocity, z"),
];

impl LauncherPlantFmu {
    pub(super) fn output(&self, i: usize) -> f64 {
        // Before the plant exists (Initialization Mode: every output is an InitialUnknown,
        // and masters such as libcosim read them there to initialise the controller's
        // inputs) the outputs are those of the plant the current parameters start at
        // lift-off; NaN only if the parameters do not make a valid plant.
        let provisional;
        let plant = match &self.plant {
            Some(p) => p,
            None => {
                let config = self.config();
                if config.vehicle.validate().is_err() {
                    return f64::NAN;
                }
                match Plant::new(config) {
                    Ok(p) => {
                        provisional = p;
                        &provisional
                    }
                    Err(_) => return f64::NAN,
                }
            }
        };
        output_of(plant, i)
    }

    /// Recomputes [`LauncherPlantFmu::out`] from the plant (after every change of it).
    pub(super) fn refresh_out(&mut self) {
        // In place, value by value (building the array and moving it in costs a copy).
        match &self.plant {
            Some(plant) => {
                write_outputs(plant, self.out.get_or_insert([0.0; OUTPUTS.len()]));
                self.discrete_out =
                    [plant.outputs().stage as i32, if plant.cut_off_time_s().is_some() { fmi2True } else { fmi2False }];
            }
            None => self.out = None,
        }
    }
}

/// The Real outputs of a plant in [`OUTPUTS`] order.
pub(super) fn outputs_of(plant: &Plant) -> [f64; OUTPUTS.len()] {
    let mut out = [0.0; OUTPUTS.len()];
    write_outputs(plant, &mut out);
    out
}

/// Writes the Real outputs of a plant into `out` in [`OUTPUTS`] order.
#[inline]
pub(super) fn write_outputs(plant: &Plant, out: &mut [f64; OUTPUTS.len()]) {
    let o = plant.outputs();
    let s = &o.state;
    out[0] = o.altitude_m;
    out[1] = s.speed_m_s;
    out[2] = o.mach;
    out[3] = o.dynamic_pressure_pa;
    out[4] = o.mass_kg;
    out[5] = s.climb_gamma_rad;
    out[6] = s.start.roll_phi_rad;
    out[7] = s.start.yaw_psi_rad;
    out[8] = s.start.pitch_theta_rad;
    out[9] = s.geographic.roll_phi_g_rad;
    out[10] = s.geographic.yaw_psi_g_rad;
    out[11] = s.geographic.pitch_theta_g_rad;
    out[12] = s.body_rate_rad_s.x;
    out[13] = s.body_rate_rad_s.y;
    out[14] = s.body_rate_rad_s.z;
    out[15] = s.aero.incidence_alpha_rad;
    out[16] = s.aero.sideslip_beta_rad;
    out[17] = s.deflections.roll;
    out[18] = s.deflections.yaw_m_rad;
    out[19] = s.deflections.pitch_n_rad;
    out[20] = o.orbit.eccentricity;
    out[21] = o.orbit.inclination_rad;
    out[22] = o.orbit.eccentric_anomaly_rad;
    out[23] = s.track_chi_rad;
    out[24] = o.thrust_n;
    out[25] = s.aero.bank_mu_rad;
    out[26] = o.orbit.semi_major_axis_m;
    out[27] = o.orbit.perigee_altitude_m;
    out[28] = o.orbit.apogee_altitude_m.min(1e30);
    out[29] = s.latitude_rad;
    out[30] = s.longitude_rad;
    out[31] = plant.propellant_remaining_kg();
    out[32] = o.axial_acceleration_m_s2;
    out[33] = o.position_eci_m.x;
    out[34] = o.position_eci_m.y;
    out[35] = o.position_eci_m.z;
    out[36] = o.velocity_eci_m_s.x;
    out[37] = o.velocity_eci_m_s.y;
    out[38] = o.velocity_eci_m_s.z;
}

/// Real output `i` ([`OUTPUTS`] order) of a plant (NaN beyond the table).
pub(super) fn output_of(plant: &Plant, i: usize) -> f64 {
    outputs_of(plant).get(i).copied().unwrap_or(f64::NAN)
}
