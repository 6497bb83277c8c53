//! The right-hand side of the paper's 6DOF model.
//!
//! ## Translational dynamics in the quasi-velocity frame (derived; the paper cites [1])
//!
//! Relation (1) is Newton's law for the Earth-relative velocity **V** written in the
//! quasi-velocity frame V, which turns relative to the Earth with relation (3)'s
//! `Omega_V* = (w_l, w_m, w_n)`:
//!
//! ```text
//! dV/dt|_V + Omega_V* x V = N/m + g + a_c,    a_c = -2 Omega x V - Omega x (Omega x r)
//! ```
//!
//! With `V = (V, 0, 0)` in V, `Omega_V* x V = (0, w_n V, -w_m V)`, so with `a` the right-hand
//! side in V components:
//!
//! ```text
//! dV/dt     = a_x
//! dgamma/dt = a_y / V + dphi/dt cos chi - dlambda/dt cos phi sin chi
//! dchi/dt   = [ -a_z / V - dlambda/dt (sin phi cos gamma - cos phi cos chi sin gamma)
//!               + dphi/dt sin chi sin gamma ] / cos gamma
//! ```
//!
//! (the gamma' and chi' terms of (3) moved to the left). Over a non-rotating sphere the
//! transport terms reduce to the textbook `V cos(gamma)/R` and `V/R cos(gamma) sin(chi) tan(phi)`.
//! Gravity is J2 with radial and northward components; `a_c` holds Coriolis and
//! centrifugal terms (the paper's `a_c`; the centrifugal part is included because `g` here
//! is gravitation, not apparent gravity). Everything is formed in the geographic frame
//! G (north, up, east) and rotated into V with `A_VG = R_z(gamma) R_y(chi)`; the aerodynamic
//! and thrust force comes from body axes with `A_BV^T` (relation (22)'s matrix).
//! The derivation is checked against an independent inertial Cartesian integration in
//! `crate::verification` and in the tests.
//!
//! ## Singular configurations
//!
//! - At V = 0 and along the vertical the plant can integrate the Cartesian formulation of
//!   [`super::cartesian`] instead (below
//!   [`FormulationSettings::cartesian_below_horizontal_speed_m_s`]: a start from rest, a
//!   vertical rise due north); the items below are how the paper's variables are kept
//!   finite when it is off (the paper's initial conditions, the reference mission).
//! - chi is undefined for a vertical velocity: at lift-off (gamma = 90 deg) `1 / cos gamma`
//!   blows up. The chi rate is multiplied by `v_h^2 / (v_h^2 + eps^2)` with the horizontal
//!   speed `v_h = V cos gamma` and `eps` =
//!   [`FormulationSettings::track_regularisation_speed_m_s`] (0.01 m/s by default):
//!   exact once the horizontal speed is well above eps, smooth (so RK4 keeps its order)
//!   and finite at the vertical. What it neglects is a cross-track horizontal velocity of
//!   the order of eps during the vertical rise (the Coriolis drift there is a few mm/s);
//!   the oracle comparison bounds the effect (about 0.5 m over a 50 s open-loop flight
//!   with lateral thrust; the error scales with eps).
//! - The geographic 2-3-1 angles are singular at theta_g = +-90 deg, i.e. in the vertical
//!   flight. While |theta_g| is above [`FormulationSettings::geographic_sync_above_pitch_rad`]
//!   their rates are set to zero and the plant re-initialises them after each step from the
//!   attitude matrix (`A_BG = A_BS A_SI A_IG`); below it relation (19) is integrated as the
//!   paper does. They are used only in the injection phases, far from the singularity.
//! - The start-frame angles are singular at psi = +-90 deg and the aerodynamic angles at
//!   beta* = +-90 deg; neither is reached in powered flight, but a tumbling coast can
//!   reach both. The plant re-initialises the start-frame angles from the geographic ones
//!   past [`FormulationSettings::start_resync_above_yaw_rad`] and the aerodynamic angles
//!   from the attitude and velocity past [`FormulationSettings::aero_resync_above_sideslip_rad`].
//!
//! ## Earth rotation in body axes
//!
//! The start frame is frozen in inertial space at lift-off, so (13) takes the inertial
//! rates p, q, r directly, and the Earth's axis has constant start-frame components.
//! Relation (23), `Omega_p A_I [cos phi, sin phi, 0]`, is this vector for a launch towards
//! the north at latitude phi; here it is `Omega A_BS (A_SI e_z)` for any azimuth.

use nalgebra::{Matrix3, Vector3};

use super::loads::{body_loads_tabulated, body_rate_derivative, AeroTables, BodyLoads, LoadsInput};
use super::state::{PaperState, StateVector};
use crate::environment::constants::EARTH_ROTATION_RATE_RAD_S;
use crate::environment::earth::{EarthModel, EllipsoidPoint};
use crate::frames::{
    body_from_geographic_sc, body_from_start, body_from_start_sc, body_from_velocity_sc, geographic_angles_from_matrix,
    geographic_from_ecef, geographic_from_ecef_sc, start_from_geographic, velocity_from_geographic_sc,
    GeographicAngles,
};
use crate::vehicle::actuators::{Commands, Deflections};
use crate::vehicle::{VehicleParams, VehicleSegment};

/// Where and in which direction the vehicle is launched; fixes the start frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LaunchSite {
    /// Geocentric latitude of the pad [rad].
    pub latitude_rad: f64,
    /// Longitude of the pad [rad].
    pub longitude_rad: f64,
    /// Launch azimuth, from north towards east [rad]: the start frame's x axis.
    pub azimuth_rad: f64,
}

/// Matrices derived once from the launch site.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LaunchFrames {
    pub site: LaunchSite,
    /// `A_SI`: ECI to the (inertially frozen) start frame. ECI = ECEF at t = 0.
    pub start_from_eci: Matrix3<f64>,
    /// The Earth's rotation vector in start-frame components [rad/s].
    pub earth_rate_start_rad_s: Vector3<f64>,
    /// The Earth's rotation rate Omega relative to inertial space [rad/s] (ECEF turns by
    /// `Omega t` about the ECI z axis).
    pub earth_rotation_rate_rad_s: f64,
}

impl LaunchFrames {
    /// The frames of `site` on the reference Earth (its rotation rate).
    pub fn new(site: LaunchSite) -> Self {
        LaunchFrames::with_rotation_rate(site, EARTH_ROTATION_RATE_RAD_S)
    }

    /// The frames of `site` on an Earth turning at `earth_rotation_rate_rad_s` [rad/s].
    pub fn with_rotation_rate(site: LaunchSite, earth_rotation_rate_rad_s: f64) -> Self {
        let start_from_eci =
            start_from_geographic(site.azimuth_rad) * geographic_from_ecef(site.latitude_rad, site.longitude_rad);
        let earth_rate_start_rad_s = start_from_eci * Vector3::new(0.0, 0.0, earth_rotation_rate_rad_s);
        LaunchFrames { site, start_from_eci, earth_rate_start_rad_s, earth_rotation_rate_rad_s }
    }

    /// `A_GI`: ECI to the geographic frame at latitude `lat`, Earth-fixed longitude `lon`,
    /// mission time `t`.
    pub fn geographic_from_eci(&self, lat_rad: f64, lon_rad: f64, t_s: f64) -> Matrix3<f64> {
        self.geographic_from_eci_sc(lat_rad.sin_cos(), lon_rad, t_s)
    }

    /// [`LaunchFrames::geographic_from_eci`] from the sine and cosine of the latitude.
    #[inline]
    pub fn geographic_from_eci_sc(&self, sin_cos_lat: (f64, f64), lon_rad: f64, t_s: f64) -> Matrix3<f64> {
        geographic_from_ecef_sc(sin_cos_lat, (lon_rad + self.earth_rotation_rate_rad_s * t_s).sin_cos())
    }

    /// The geographic angles implied by the start-frame attitude at a given position.
    pub fn geographic_angles_from_start(&self, state: &PaperState, t_s: f64) -> GeographicAngles {
        let a_bg = body_from_start(&state.start)
            * self.start_from_eci
            * self.geographic_from_eci(state.latitude_rad, state.longitude_rad, t_s).transpose();
        geographic_angles_from_matrix(&a_bg)
    }
}

/// Which gravitational field the equations use.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum GravityModel {
    /// No gravitation (closed-form checks such as Tsiolkovsky's burn).
    None,
    /// Point mass, mu / r^2 (two-body checks).
    PointMass,
    /// Point mass plus J2, radial and polar components (the paper's model).
    #[default]
    J2,
}

impl GravityModel {
    /// Radial (outward) and northward components [m/s^2] on `earth` at radius `r`,
    /// geocentric latitude `lat`.
    pub fn radial_north_m_s2(self, earth: &EarthModel, radius_m: f64, latitude_rad: f64) -> (f64, f64) {
        let (s, c) = latitude_rad.sin_cos();
        self.radial_north_sc_m_s2(earth, radius_m, s, c)
    }

    /// [`GravityModel::radial_north_m_s2`] from the sine and cosine of the latitude.
    #[inline]
    pub fn radial_north_sc_m_s2(
        self,
        earth: &EarthModel,
        radius_m: f64,
        sin_latitude: f64,
        cos_latitude: f64,
    ) -> (f64, f64) {
        match self {
            GravityModel::None => (0.0, 0.0),
            GravityModel::PointMass => (-earth.gm_m3_s2 / (radius_m * radius_m), 0.0),
            GravityModel::J2 => {
                let g = earth.j2_gravity_sc(radius_m, sin_latitude, cos_latitude);
                (g.radial_m_s2, g.north_m_s2)
            }
        }
    }
}

/// Numerical choices of the formulation (see the module docs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FormulationSettings {
    /// The gravitational field (J2 by default).
    pub gravity: GravityModel,
    /// Horizontal speed scale eps of the chi-rate regularisation near the vertical [m/s].
    pub track_regularisation_speed_m_s: f64,
    /// Slave the geographic angles to the start-frame attitude while |theta_g| exceeds this [rad].
    pub geographic_sync_above_pitch_rad: f64,
    /// Re-initialise the start-frame angles from the geographic ones when |psi| exceeds this [rad].
    pub start_resync_above_yaw_rad: f64,
    /// Re-initialise the aerodynamic angles from the attitude when |beta*| exceeds this [rad].
    pub aero_resync_above_sideslip_rad: f64,
    /// Integrate a sub-step in the Cartesian formulation ([`super::cartesian`]) when the
    /// horizontal Earth-relative speed `|V cos gamma|` at its start is below this [m/s];
    /// 0 (the default, the reference mission's) keeps the paper's variables throughout.
    /// A start from rest or along the vertical needs it ([`CARTESIAN_BELOW_HORIZONTAL_SPEED_M_S`]).
    pub cartesian_below_horizontal_speed_m_s: f64,
}

/// The threshold of [`FormulationSettings::cartesian_below_horizontal_speed_m_s`] that a
/// general start sets when none is given [m/s]: 100 times the track-angle regularisation's
/// eps, so that the regularised chi rate is exact to 1e-4 where the paper's variables take
/// over, and low enough that the vertical rise of a launcher leaves it within seconds of
/// its pitch-over.
pub const CARTESIAN_BELOW_HORIZONTAL_SPEED_M_S: f64 = 1.0;

impl Default for FormulationSettings {
    fn default() -> Self {
        FormulationSettings {
            gravity: GravityModel::J2,
            track_regularisation_speed_m_s: 0.01,
            geographic_sync_above_pitch_rad: 80f64.to_radians(),
            start_resync_above_yaw_rad: 80f64.to_radians(),
            aero_resync_above_sideslip_rad: 80f64.to_radians(),
            cartesian_below_horizontal_speed_m_s: 0.0,
        }
    }
}

/// Everything the right-hand side needs besides time and state.
#[derive(Clone, Copy)]
pub struct RhsContext<'a> {
    pub vehicle: &'a VehicleParams,
    /// `vehicle.aero` prepared for evaluation ([`AeroTables::new`]).
    pub aero: &'a AeroTables,
    /// The vehicle's tables on the current sub-step (frozen after a cut-off).
    pub segment: &'a VehicleSegment,
    pub frames: &'a LaunchFrames,
    /// Gravitation constants, ellipsoid and rotation rate (the same rate as `frames`').
    pub earth: &'a EarthModel,
    pub settings: &'a FormulationSettings,
    /// Commands u_l, u_m, u_n held over the communication step.
    pub commands: Commands,
}

/// The derivative and the intermediate quantities the outputs need.
#[derive(Clone, Copy, Debug)]
pub struct Evaluation {
    pub derivative: StateVector,
    pub loads: BodyLoads,
    /// Relation (3) components of Omega_V* [rad/s].
    pub omega_v_star_rad_s: Vector3<f64>,
    /// Latitude and longitude rates (relation 4) [rad/s].
    pub latitude_rate_rad_s: f64,
    pub longitude_rate_rad_s: f64,
    /// Body rates relative to the Earth, relation (25) [rad/s].
    pub body_rate_rel_earth_rad_s: Vector3<f64>,
    /// Sine and cosine of the state's climb angle gamma, track angle chi and geocentric
    /// latitude phi, as the equations used them (the outputs reuse them, bit for bit
    /// `x.sin_cos()` of the state's angles).
    pub sin_cos_climb: (f64, f64),
    pub sin_cos_track: (f64, f64),
    pub sin_cos_latitude: (f64, f64),
    /// The position on the ellipsoid whose height is `loads.altitude_m`; its geodetic
    /// latitude is [`EllipsoidPoint::latitude_rad`] without solving again.
    pub ellipsoid: EllipsoidPoint,
}

/// Transcendental calls of one [`evaluate`] (counted in the code, reported by
/// `cargo bench -p mission-runner --bench plant`; every `sin_cos` is one call of libm's `sincos`):
/// 9 `sin_cos` here (gamma, chi, latitude; phi, psi, theta; alpha, beta*, mu), 3 more
/// (phi_g, theta_g, psi_g) when the geographic angles are integrated (below
/// |theta_g| = 80 deg, i.e. everywhere but the vertical rise), 2 in the thrust loads
/// (delta_m, delta_n); the atmosphere adds one `powf` (or `exp` in its isothermal
/// layers; `exp` and `powf` above 86 km) and one `sqrt`. Every matrix is built from these
/// pairs (`frames::*_sc`): none re-evaluates a sine (before issue 6 the matrices
/// recomputed 9 of them, and the J2 gravity the latitude's).
pub const SIN_COS_PER_EVALUATION: usize = 9 + 3 + 2;

/// The paper's right-hand side at mission time `t_s`.
#[inline(never)]
pub fn evaluate(t_s: f64, x: &StateVector, ctx: &RhsContext) -> Evaluation {
    evaluate_inline(t_s, x, ctx)
}

/// [`evaluate`]'s body, inlined into [`evaluate`] and [`derivative`]: the integrator's
/// three other RK4 stages need only the derivative, and with the body inlined the compiler
/// drops the rest of the [`Evaluation`] (its stores and the copy of the whole value, about
/// 70 instructions of some 3 300 per evaluation); the same operations, so the same bits.
#[inline(always)]
fn evaluate_inline(t_s: f64, x: &StateVector, ctx: &RhsContext) -> Evaluation {
    let s = PaperState::from_vector(x);
    let v = s.speed_m_s;
    let (sg, cg) = s.climb_gamma_rad.sin_cos();
    let (sc, cc) = s.track_chi_rad.sin_cos();
    let (sp, cp) = s.latitude_rad.sin_cos();
    let r = s.radius_m;
    let w = s.body_rate_rad_s;
    let omega = ctx.earth.rotation_rate_rad_s;

    // Loads in body axes (relations 10-12), the air at the height above the ellipsoid.
    let ellipsoid = ctx.earth.ellipsoid_point(r * cp, r * sp);
    let altitude_m = ellipsoid.height_m();
    let loads = body_loads_tabulated(
        ctx.vehicle,
        ctx.aero,
        ctx.segment,
        &LoadsInput {
            table_time_s: t_s,
            altitude_m,
            airspeed_m_s: v,
            alpha_rad: s.aero.incidence_alpha_rad,
            beta_rad: s.aero.sideslip_beta_rad,
            body_rate_rad_s: w,
            deflections: s.deflections,
        },
    );
    let m = loads.mass.mass_kg;

    // Kinematics, relation (4).
    let lat_rate = v * cc * cg / r;
    let lon_rate = -v * sc * cg / (r * cp);
    let radius_rate = v * sg;

    // Accelerations in the geographic frame G = (north, up, east).
    let (g_radial, g_north) = ctx.settings.gravity.radial_north_sc_m_s2(ctx.earth, r, sp, cp);
    let g_g = Vector3::new(g_north, g_radial, 0.0);
    let centrifugal_g = Vector3::new(-sp, cp, 0.0) * (omega * omega * r * cp);
    let v_g = Vector3::new(v * cg * cc, v * sg, -v * cg * sc);
    let coriolis_g =
        Vector3::new(-2.0 * omega * sp * v_g.z, 2.0 * omega * cp * v_g.z, -2.0 * omega * (cp * v_g.y - sp * v_g.x));
    let a_vg = velocity_from_geographic_sc((sg, cg), (sc, cc));
    let (s_mu, c_mu) = s.aero.bank_mu_rad.sin_cos();
    let (s_b, c_b) = s.aero.sideslip_beta_rad.sin_cos();
    let (s_a, c_a) = s.aero.incidence_alpha_rad.sin_cos();
    let a_bv = body_from_velocity_sc((s_a, c_a), (s_b, c_b), (s_mu, c_mu));
    let a_v = a_bv.transpose() * (loads.force_body_n / m) + a_vg * (g_g + centrifugal_g + coriolis_g);

    // Relation (1) projected on the quasi-velocity frame.
    let speed_rate = a_v.x;
    let climb_rate = a_v.y / v + lat_rate * cc - lon_rate * cp * sc;
    // d(chi)/dt = N / cos(gamma), regularised near the vertical (see the module docs):
    // multiplied by v_h^2 / (v_h^2 + eps^2), v_h = V cos(gamma), which keeps it smooth and
    // finite at cos(gamma) = 0.
    let track_numerator = -a_v.z / v - lon_rate * (sp * cg - cp * cc * sg) + lat_rate * sc * sg;
    let eps = ctx.settings.track_regularisation_speed_m_s;
    let track_rate = track_numerator * v * v * cg / (v * v * cg * cg + eps * eps);

    // Relation (3): Omega_V* in quasi-velocity components.
    let w_l = lon_rate * (cp * cc * cg + sp * sg) + lat_rate * sc * cg + track_rate * sg;
    let w_m = lon_rate * (-cp * cc * sg + sp * cg) - lat_rate * sc * sg + track_rate * cg;
    let w_n = lon_rate * cp * sc - lat_rate * cc + climb_rate;

    // Rotational dynamics, relation (9).
    let rate_dot = body_rate_derivative(&loads.mass, &loads.moment_body_n_m, &w);

    // Start-frame 3-2-1 angles, relations (13)-(14).
    let (s_phi, c_phi) = s.start.roll_phi_rad.sin_cos();
    let (s_psi, c_psi) = s.start.yaw_psi_rad.sin_cos();
    let t_psi = s_psi / c_psi;
    let roll_rate = w.x + s_phi * t_psi * w.y + c_phi * t_psi * w.z;
    let yaw_rate = c_phi * w.y - s_phi * w.z;
    let pitch_rate = (s_phi * w.y + c_phi * w.z) / c_psi;

    // Geographic 2-3-1 angles, relations (15)-(20).
    let (g_roll_rate, g_yaw_rate, g_pitch_rate) =
        if s.geographic.pitch_theta_g_rad.abs() > ctx.settings.geographic_sync_above_pitch_rad {
            (0.0, 0.0, 0.0)
        } else {
            let (s_phig, c_phig) = s.geographic.roll_phi_g_rad.sin_cos();
            let (s_thg, c_thg) = s.geographic.pitch_theta_g_rad.sin_cos();
            let psi_g = s.geographic.yaw_psi_g_rad.sin_cos();
            let lon_rate_inertial = lon_rate + omega; // relation (18)
            let omega_gi_g = Vector3::new(lon_rate_inertial * cp, lon_rate_inertial * sp, -lat_rate); // (17)
            let wb = w - body_from_geographic_sc((s_phig, c_phig), (s_thg, c_thg), psi_g) * omega_gi_g; // (16)
            let t_thg = s_thg / c_thg;
            (
                wb.x - c_phig * t_thg * wb.y + s_phig * t_thg * wb.z,
                (c_phig * wb.y - s_phig * wb.z) / c_thg,
                s_phig * wb.y + c_phig * wb.z,
            )
        };

    // Aerodynamic angles, relations (23)-(25).
    let a_bs = body_from_start_sc((s_phi, c_phi), (s_psi, c_psi), s.start.pitch_theta_rad.sin_cos());
    let earth_rate_body = a_bs * ctx.frames.earth_rate_start_rad_s;
    let w_rel = w - earth_rate_body;
    // The inertia-rate moment a vehicle may ask for (`VehicleParams::inertia_rate_moment_factor`,
    // 0 by default: relation (9) as the paper writes it).
    let k_inertia_rate = ctx.vehicle.inertia_rate_moment_factor;
    let rate_dot = if k_inertia_rate == 0.0 {
        rate_dot
    } else {
        let extra = ctx.segment.inertia_rate_moment_n_m(k_inertia_rate, &w_rel);
        body_rate_derivative(&loads.mass, &(loads.moment_body_n_m + extra), &w)
    };
    let t_b = s_b / c_b;
    let mu_rate = w_rel.x * c_a / c_b - w_rel.y * s_a / c_b - w_l - (w_m * s_mu - w_n * c_mu) * t_b;
    let beta_rate = w_rel.x * s_a + w_rel.y * c_a - w_m * c_mu - w_n * s_mu;
    let alpha_rate = -w_rel.x * c_a * t_b + w_rel.y * s_a * t_b + w_rel.z + w_m * s_mu / c_b - w_n * c_mu / c_b;

    // Actuators, relation (36).
    let d_rate: Deflections = ctx.vehicle.actuators.rates(&s.deflections, &ctx.commands);

    let derivative = PaperState {
        speed_m_s: speed_rate,
        climb_gamma_rad: climb_rate,
        track_chi_rad: track_rate,
        latitude_rad: lat_rate,
        longitude_rad: lon_rate,
        radius_m: radius_rate,
        body_rate_rad_s: rate_dot,
        start: crate::frames::StartAngles {
            roll_phi_rad: roll_rate,
            yaw_psi_rad: yaw_rate,
            pitch_theta_rad: pitch_rate,
        },
        geographic: GeographicAngles {
            roll_phi_g_rad: g_roll_rate,
            yaw_psi_g_rad: g_yaw_rate,
            pitch_theta_g_rad: g_pitch_rate,
        },
        aero: crate::frames::AeroAngles {
            bank_mu_rad: mu_rate,
            sideslip_beta_rad: beta_rate,
            incidence_alpha_rad: alpha_rate,
        },
        deflections: d_rate,
    }
    .to_vector();

    Evaluation {
        derivative,
        loads,
        omega_v_star_rad_s: Vector3::new(w_l, w_m, w_n),
        latitude_rate_rad_s: lat_rate,
        longitude_rate_rad_s: lon_rate,
        body_rate_rel_earth_rad_s: w_rel,
        sin_cos_climb: (sg, cg),
        sin_cos_track: (sc, cc),
        sin_cos_latitude: (sp, cp),
        ellipsoid,
    }
}

/// The derivative alone (the integrator's view): [`evaluate`]'s derivative, bit for bit.
#[inline(never)]
pub fn derivative(t_s: f64, x: &StateVector, ctx: &RhsContext) -> StateVector {
    evaluate_inline(t_s, x, ctx).derivative
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::controller::ControllerParams;
    use crate::mission::{fly, REFERENCE_STEP_S};
    use crate::plant::PlantConfig;

    /// `derivative` is compiled from the same body as `evaluate` but separately (it drops the
    /// rest of the evaluation): the two must agree bit for bit, and the evaluation's sine
    /// and cosine pairs and ellipsoid point must be those of the state. Checked along the
    /// reference flight (lift-off, max q, stage 2, the injection) and around each state.
    #[test]
    fn the_derivative_is_the_evaluations_bit_for_bit() {
        for t_end in [0.0, 40.0, 180.0, 520.0] {
            let plant = fly(PlantConfig::reference(), ControllerParams::default(), REFERENCE_STEP_S, t_end, |_| {})
                .unwrap()
                .plant;
            let segment = plant.config().vehicle.segment(plant.time_s());
            let ctx = RhsContext {
                vehicle: &plant.config().vehicle,
                aero: plant.aero_tables(),
                segment: &segment,
                frames: plant.frames(),
                earth: &plant.config().earth,
                settings: &plant.config().formulation,
                commands: Commands { u_l: 0.3, u_m: -0.01, u_n: 0.02 },
            };
            for k in 0..50 {
                let mut x = *plant.state_vector();
                for (i, v) in x.iter_mut().enumerate() {
                    *v *= 1.0 + 1e-3 * (((k * 7 + i * 3) % 11) as f64 - 5.0) * (k > 0) as u8 as f64;
                }
                let t = plant.time_s() + 1e-3 * k as f64;
                let e = evaluate(t, &x, &ctx);
                let d = derivative(t, &x, &ctx);
                assert_eq!(e.derivative.map(f64::to_bits), d.map(f64::to_bits), "t_end {t_end}, k {k}");
                let s = PaperState::from_vector(&x);
                assert_eq!(e.sin_cos_climb, s.climb_gamma_rad.sin_cos());
                assert_eq!(e.sin_cos_track, s.track_chi_rad.sin_cos());
                assert_eq!(e.sin_cos_latitude, s.latitude_rad.sin_cos());
                let (sp, cp) = s.latitude_rad.sin_cos();
                let g = ctx.earth.geodetic_from_axial(s.radius_m * cp, s.radius_m * sp);
                assert_eq!((e.ellipsoid.latitude_rad(), e.loads.altitude_m), (g.latitude_rad, g.height_m));
            }
        }
    }

    /// The gravitation models in radial (outward) and north components, against the Earth
    /// model's Cartesian J2 field (a separate formula: `a = -mu r/|r|^3 [...]` per axis)
    /// projected by hand on r/|r| and on north = (-sin phi, 0, cos phi) at geocentric
    /// latitudes from -69 to 80 deg; the point mass is -mu / r^2, radial; `None` is zero.
    #[test]
    fn the_gravity_components_are_the_cartesian_fields_projections() {
        let earth = EarthModel::reference();
        for radius_m in [6.36e6, 7.0e6, 4.2e7] {
            for lat in [-1.2f64, -0.3, 0.0, 0.5, 1.4] {
                let (s, c) = lat.sin_cos();
                let g = earth.j2_gravity_cartesian(&Vector3::new(radius_m * c, 0.0, radius_m * s));
                let want = (g.x * c + g.z * s, -g.x * s + g.z * c);
                let got = GravityModel::J2.radial_north_m_s2(&earth, radius_m, lat);
                let scale = earth.gm_m3_s2 / (radius_m * radius_m);
                let d = (got.0 - want.0).abs().max((got.1 - want.1).abs()) / scale;
                // Measured 4.4e-16 of mu / r^2 at worst (2 ulps); allowed 8.9e-16 (4 ulps).
                assert!(d <= 4.0 * f64::EPSILON, "r {radius_m}, latitude {lat}: {got:?} against {want:?}");
                assert_eq!(GravityModel::PointMass.radial_north_m_s2(&earth, radius_m, lat), (-scale, 0.0));
                assert_eq!(GravityModel::None.radial_north_m_s2(&earth, radius_m, lat), (0.0, 0.0));
            }
        }
    }

    /// The inertia-rate moment (`VehicleParams::inertia_rate_moment_factor`, k = 1/2) adds
    /// M = -k (A' w_rel,x, B' w_rel,y, B' w_rel,z) to relation (9), on the body rates
    /// relative to the Earth w_rel = w - A_BS Omega_S (A_BS = 1 with the start angles at
    /// zero): since (9) is linear in the moment, the body-rate derivatives with k = 1/2 exceed
    /// those with k = 0 by (M_x / A, M_y / B, M_z / B), at the lift-off state of the
    /// reference mission with w = (0.1, -0.05, 0.02) rad/s.
    #[test]
    fn the_inertia_rate_moment_enters_relation_9_on_the_earth_relative_rates() {
        let plant = crate::plant::Plant::new(PlantConfig::reference()).unwrap();
        let config = plant.config();
        let segment = config.vehicle.segment(0.0);
        let mut with_moment = config.vehicle.clone();
        with_moment.inertia_rate_moment_factor = 0.5;
        let mut x = *plant.state_vector();
        let w = Vector3::new(0.1, -0.05, 0.02);
        x.fixed_rows_mut::<3>(6).copy_from(&w);
        x.fixed_rows_mut::<3>(9).fill(0.0);
        let rates = |vehicle: &VehicleParams| {
            let ctx = RhsContext {
                vehicle,
                aero: plant.aero_tables(),
                segment: &segment,
                frames: plant.frames(),
                earth: &config.earth,
                settings: &config.formulation,
                commands: Commands::default(),
            };
            derivative(0.0, &x, &ctx).fixed_rows::<3>(6).into_owned()
        };
        let (without, with) = (rates(&config.vehicle), rates(&with_moment));
        let m = segment.mass_properties(0.0);
        let moment = segment.inertia_rate_moment_n_m(0.5, &(w - plant.frames().earth_rate_start_rad_s));
        let want = Vector3::new(
            moment.x / m.roll_inertia_kg_m2,
            moment.y / m.transverse_inertia_kg_m2,
            moment.z / m.transverse_inertia_kg_m2,
        );
        let got = with - without;
        assert!(want.iter().all(|v| v.abs() > 1e-6), "a moment on each axis: {want}");
        // Measured 9.6e-16 relative at worst; allowed 3e-15.
        for i in 0..3 {
            assert!((got[i] - want[i]).abs() <= 3e-15 * want[i].abs(), "{got} against {want}");
        }
    }

    /// `SIN_COS_PER_EVALUATION` (the benchmark's floor) is the number of `sin_cos` calls in
    /// the code, counted in the source: those of `evaluate_inline`'s body (the 9 state
    /// angles and the 3 geographic ones) and of `vehicle::propulsion::thrust_loads` (2).
    #[test]
    fn the_documented_sin_cos_count_is_the_codes() {
        fn calls_in(source: &str, from: &str, to: &str) -> usize {
            let start = source.find(from).expect(from);
            let body = &source[start..];
            body[..body.find(to).expect(to)].matches(".sin_cos()").count()
        }
        let rhs = calls_in(include_str!("rhs.rs"), "\nfn evaluate_inline(", "\npub fn derivative(");
        let thrust = calls_in(include_str!("../vehicle/propulsion.rs"), "\npub fn thrust_loads(", "\n}\n");
        assert_eq!((rhs, thrust), (12, 2));
        assert_eq!(SIN_COS_PER_EVALUATION, rhs + thrust);
    }

    /// Above `geographic_sync_above_pitch_rad` (|theta_g| > 80 deg, the vertical rise) the
    /// geographic angles' rates are zero (the plant re-initialises the angles from the
    /// attitude after each step); at and below it relation (19) is integrated (non-zero
    /// rates with body rates w = (0.1, -0.05, 0.02) rad/s).
    #[test]
    fn the_geographic_rates_are_held_above_the_sync_pitch() {
        let plant = crate::plant::Plant::new(PlantConfig::reference()).unwrap();
        let config = plant.config();
        let segment = config.vehicle.segment(0.0);
        let ctx = RhsContext {
            vehicle: &config.vehicle,
            aero: plant.aero_tables(),
            segment: &segment,
            frames: plant.frames(),
            earth: &config.earth,
            settings: &config.formulation,
            commands: Commands::default(),
        };
        let limit = config.formulation.geographic_sync_above_pitch_rad;
        for (theta_g, held) in
            [(limit + 1e-9, true), (-limit - 0.05, true), (limit, false), (-limit, false), (1.0, false)]
        {
            let mut x = *plant.state_vector();
            x.fixed_rows_mut::<3>(6).copy_from(&Vector3::new(0.1, -0.05, 0.02));
            x[14] = theta_g;
            let rates = derivative(0.0, &x, &ctx).fixed_rows::<3>(12).into_owned();
            if held {
                assert_eq!(rates, Vector3::zeros(), "theta_g {theta_g}");
            } else {
                assert!(rates.iter().all(|r| r.abs() > 1e-3), "theta_g {theta_g}: {rates}");
            }
        }
    }
}
