//! Aerodynamic coefficients, relation (10), and the loads about the centre of mass.
//!
//! ## Relation (10), implemented literally
//!
//! ```text
//! C_x = a1 + a2 (alpha^2 + beta^2) + a3 (alpha^4 + beta^4) + a4 alpha^2 beta^2 + a13 s_base
//! C_y = -b1 alpha - b2 alpha^3 - b3 beta^2 alpha - b4 r_hat
//! C_z =  b1 beta  + b2 beta^3  + b3 alpha^2 beta + b4 q_hat
//! C_l = c1 + c2 (alpha^2 + beta^2) alpha beta + c3 p_hat + c5 (alpha q_hat - beta r_hat)
//! C_m = d1 beta  + d2 beta^3  + d3 beta alpha^2  + d4 q_hat
//! C_n = d1 alpha + d2 alpha^3 + d3 alpha beta^2  + d4 r_hat
//! ```
//!
//! `s_base` is our reading of the paper's `(y0_hat - y_oc_hat)` term (the engine operating
//! parameter "itr" of Figs. 2-3): the power-off base-drag switch, `s_base = 1` when the
//! engine is **not** burning and `0` when it burns (the jet fills the base).
//!
//! Every coefficient is a function of Mach: one breakpoint vector [`AeroModel::mach`] and,
//! per coefficient, a vector of values, monotone piecewise-cubic in Mach (C1, see [`AeroModel::interpolate`]) and constant beyond the
//! ends.
//!
//! Non-dimensional rates (computed by the caller): `p_hat = p L_ref / V`,
//! `q_hat = q L_ref / V`, `r_hat = r L_ref / V`, with `V` the air-relative speed.
//!
//! ## Axes and signs
//!
//! Body x towards the nose; the velocity in body axes is
//! `V [cos(alpha) cos(beta), -sin(alpha) cos(beta), sin(beta)]`. The air therefore flows
//! past the body with a `+y` cross-flow at positive alpha and a `-z` cross-flow at positive
//! beta, and the normal force follows the cross-flow. The coefficients of (10) are
//! body-axis force coefficients, hence `a1 = -C_A` (negative) and `b1 = -C_N_alpha`
//! (negative), so that `C_y = -b1 alpha > 0` for `alpha > 0` and `C_z = b1 beta < 0` for
//! `beta > 0`.
//!
//! Forces are `q_dyn S_ref C` and moments `q_dyn S_ref L_ref C`, in body axes, **about the
//! moment reference point** [`AeroModel::moment_reference_from_nose_m`]. A normal force
//! acting at the centre of pressure `x_cp` (from the nose) has, about the reference point
//! `x_ref`, the lever `x_ref - x_cp` (body x of the centre of pressure relative to the
//! reference point), so `N = (x_ref - x_cp) Y` and `M = -(x_ref - x_cp) Z`, i.e.
//! `d1 = b1 (x_cp - x_ref) / L_ref` (same for the cubic terms). [`AeroModel::loads_about_cg`]
//! transfers the moment to the centre of mass: `moment_cg = moment_ref + r x F` with
//! `r = [x_cg - x_ref, 0, 0]`, i.e. `N_cg = N_ref + (x_cg - x_ref) Y`,
//! `M_cg = M_ref - (x_cg - x_ref) Z`. With `x_cp` ahead of `x_cg` this gives `C_n > 0` for
//! `alpha > 0` and `C_m > 0` for `beta > 0` about the centre of mass: statically unstable.

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

/// Polynomial aerodynamic model (10) with Mach-dependent coefficients.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AeroModel {
    /// Reference area S_ref [m^2] (force scale F_0 = q_dyn S_ref).
    pub reference_area_m2: f64,
    /// Reference length L_ref \[m\] (moment scale H_0 = q_dyn S_ref L_ref; also the length in
    /// the non-dimensional rates).
    pub reference_length_m: f64,
    /// Moment reference point, distance from the nose \[m\].
    pub moment_reference_from_nose_m: f64,
    /// Mach breakpoints, strictly increasing.
    pub mach: Vec<f64>,
    /// C_x constant term (= -C_A).
    pub a1: Vec<f64>,
    /// C_x: (alpha^2 + beta^2).
    pub a2: Vec<f64>,
    /// C_x: (alpha^4 + beta^4).
    pub a3: Vec<f64>,
    /// C_x: alpha^2 beta^2.
    pub a4: Vec<f64>,
    /// C_x: power-off base-drag switch s_base (1 when the engine does not burn).
    pub a13: Vec<f64>,
    /// C_y, C_z linear term (= -C_N_alpha, negative).
    pub b1: Vec<f64>,
    /// C_y, C_z cubic term.
    pub b2: Vec<f64>,
    /// C_y, C_z cross term.
    pub b3: Vec<f64>,
    /// C_y, C_z rate term (r_hat, q_hat).
    pub b4: Vec<f64>,
    /// C_l constant.
    pub c1: Vec<f64>,
    /// C_l: (alpha^2 + beta^2) alpha beta.
    pub c2: Vec<f64>,
    /// C_l roll damping (p_hat).
    pub c3: Vec<f64>,
    /// C_l: (alpha q_hat - beta r_hat).
    pub c5: Vec<f64>,
    /// C_m, C_n linear term (about the reference point).
    pub d1: Vec<f64>,
    /// C_m, C_n cubic term.
    pub d2: Vec<f64>,
    /// C_m, C_n cross term.
    pub d3: Vec<f64>,
    /// C_m, C_n damping (q_hat, r_hat).
    pub d4: Vec<f64>,
}

/// Body-axis aerodynamic coefficients; moments about the moment reference point.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct AeroCoefficients {
    pub cx: f64,
    pub cy: f64,
    pub cz: f64,
    pub cl: f64,
    pub cm: f64,
    pub cn: f64,
}

/// Mach breakpoints of the default axial-force table (reference-vehicle.md).
pub const DEFAULT_MACH: [f64; 9] = [0.0, 0.8, 1.0, 1.2, 1.5, 2.0, 3.0, 5.0, 10.0];
/// Default axial-force coefficient C_A at [`DEFAULT_MACH`].
pub const DEFAULT_CA: [f64; 9] = [0.30, 0.30, 0.50, 0.55, 0.48, 0.40, 0.32, 0.26, 0.24];
/// Slender-body normal-force slope of the default C_N (per rad).
pub const DEFAULT_CN_SLOPE: f64 = 2.0;
/// Cross-flow drag coefficient K of the default C_N.
pub const DEFAULT_CROSSFLOW_K: f64 = 1.1;
/// Planform-to-reference area ratio A_p / S_ref of the default C_N.
pub const DEFAULT_PLANFORM_RATIO: f64 = 16.1;
/// Factor on the whole default normal force (and so on its moment): a tuning of the
/// stand-in vehicle, not a result of the formula above (see [`AeroModel::reference`]).
pub const DEFAULT_NORMAL_FORCE_FACTOR: f64 = 0.4;
/// Incidence range of the cubic fit of the cross-flow term \[rad\] (10 deg).
pub const DEFAULT_FIT_RANGE_RAD: f64 = 10.0 * std::f64::consts::PI / 180.0;
/// Default centre of pressure, from the nose \[m\] (-5 calibres static margin at lift-off,
/// x_cg = 7.50 m, L_ref = 0.8 m).
pub const DEFAULT_X_CP_FROM_NOSE_M: f64 = 3.5;
/// Default pitch/yaw damping d4.
pub const DEFAULT_D4: f64 = -20.0;
/// Default roll damping c3.
pub const DEFAULT_C3: f64 = -5.0;

/// Least-squares fit `alpha |alpha| ~ k1 alpha + k3 alpha^3` over `|alpha| <= range`
/// (continuous L2 norm). Returns `(k1, k3)`.
///
/// With `alpha = range s` the normal equations are
/// `[1/3 1/5; 1/5 1/7] [k1/range; k3 range] = [1/4; 1/6]`, whose solution is
/// `k1 = (5/16) range`, `k3 = (35/48) / range`. For 10 deg: `k1 = 0.0545415`,
/// `k3 = 4.177817`; the RMS residual is `5.68e-4` rad^2 (1.9 % of the peak
/// `alpha |alpha| = 0.03046`), the largest `1.27e-3` at 10 deg (4.2 %).
pub fn crossflow_cubic_fit(range_rad: f64) -> (f64, f64) {
    (5.0 / 16.0 * range_rad, 35.0 / 48.0 / range_rad)
}

/// The interval `(i, k)` of the increasing breakpoints `m` that holds `mach` and the weight
/// of `m[k]` in it; `i == k` (weight 0) below the first and above the last breakpoint,
/// where the tables are held constant, and for NaN.
#[inline]
pub(crate) fn mach_interval(m: &[f64], mach: f64) -> (usize, usize, f64) {
    let n = m.len();
    if n <= 1 || mach.is_nan() || mach <= m[0] {
        return (0, 0, 0.0);
    }
    if mach >= m[n - 1] {
        return (n - 1, n - 1, 0.0);
    }
    let k = m.partition_point(|&x| x <= mach); // 1..n-1
    let i = k - 1;
    (i, k, (mach - m[i]) / (m[k] - m[i]))
}

/// Number of Mach-dependent coefficient vectors of relation (10).
pub const AERO_VECTORS: usize = 17;

// Index of each coefficient in the order of [`AeroModel::coefficient_vectors`].
const A1: usize = 0;
const A2: usize = 1;
const A3: usize = 2;
const A4: usize = 3;
const A13: usize = 4;
const B1: usize = 5;
const B2: usize = 6;
const B3: usize = 7;
const B4: usize = 8;
const C1: usize = 9;
const C2: usize = 10;
const C3: usize = 11;
const C5: usize = 12;
const D1: usize = 13;
const D2: usize = 14;
const D3: usize = 15;
const D4: usize = 16;

/// Relation (10) with the 17 coefficients already interpolated at the Mach number, in the
/// order of [`AeroModel::coefficient_vectors`] (shared by [`AeroModel::coefficients`] and
/// the right-hand side's prepared tables, `dynamics::aero_tables`).
#[allow(clippy::too_many_arguments)]
#[inline]
pub(crate) fn relation_10(
    f: &[f64; AERO_VECTORS],
    alpha_rad: f64,
    beta_rad: f64,
    p_hat: f64,
    q_hat: f64,
    r_hat: f64,
    engine_burning: bool,
) -> AeroCoefficients {
    let (a, b) = (alpha_rad, beta_rad);
    let (a2, b2) = (a * a, b * b);
    let s_base = if engine_burning { 0.0 } else { 1.0 };
    let (cb1, cb2, cb3, cb4) = (f[B1], f[B2], f[B3], f[B4]);
    let (cd1, cd2, cd3, cd4) = (f[D1], f[D2], f[D3], f[D4]);
    AeroCoefficients {
        cx: f[A1] + f[A2] * (a2 + b2) + f[A3] * (a2 * a2 + b2 * b2) + f[A4] * a2 * b2 + f[A13] * s_base,
        cy: -cb1 * a - cb2 * a2 * a - cb3 * b2 * a - cb4 * r_hat,
        cz: cb1 * b + cb2 * b2 * b + cb3 * a2 * b + cb4 * q_hat,
        cl: f[C1] + f[C2] * (a2 + b2) * a * b + f[C3] * p_hat + f[C5] * (a * q_hat - b * r_hat),
        cm: cd1 * b + cd2 * b2 * b + cd3 * b * a2 + cd4 * q_hat,
        cn: cd1 * a + cd2 * a2 * a + cd3 * a * b2 + cd4 * r_hat,
    }
}

/// The Fritsch-Butland slope of `values` over the breakpoints `m` at node `j`: zero at the
/// end points (where the table is held constant) and at local extrema, else the weighted
/// harmonic mean of the two neighbouring secants (monotone, no overshoot).
pub(crate) fn hermite_slope(m: &[f64], values: &[f64], j: usize) -> f64 {
    if j == 0 || j + 1 >= m.len() {
        return 0.0;
    }
    let (h0, h1) = (m[j] - m[j - 1], m[j + 1] - m[j]);
    let (d0, d1) = ((values[j] - values[j - 1]) / h0, (values[j + 1] - values[j]) / h1);
    if d0 * d1 <= 0.0 {
        return 0.0;
    }
    let (w0, w1) = (2.0 * h1 + h0, h1 + 2.0 * h0);
    (w0 + w1) / (w0 / d0 + w1 / d1)
}

fn round_to(x: f64, decimals: i32) -> f64 {
    let s = 10f64.powi(decimals);
    (x * s).round() / s
}

impl AeroModel {
    /// The reference vehicle's aerodynamics (reference-vehicle.md mapped onto (10)).
    ///
    /// - `a1 = -C_A(M)` from the table of reference-vehicle.md.
    /// - Normal force `C_N = f (2 alpha + K (A_p/S) alpha |alpha|)`, `K = 1.1`, `A_p/S = 16.1`
    ///   (reference-vehicle.md), times the tuning factor `f = 0.4`
    ///   ([`DEFAULT_NORMAL_FORCE_FACTOR`]). The cross-flow term is fitted by
    ///   [`crossflow_cubic_fit`] over `|alpha| <= 10 deg`:
    ///   `C_N ~ f (2 + 17.71 k1) alpha + f 17.71 k3 alpha^3 = 1.186372 alpha + 29.595657 alpha^3`,
    ///   so `b1 = -1.186372`, `b2 = -29.595657` (RMS error in C_N 0.004, largest 0.009 at
    ///   10 deg where C_N = 0.356). Mach independent.
    ///
    ///   Why the factor: the paper's timeline holds the pitch at theta_1 = 58 deg for
    ///   Delta1 = 10 s after the pitch-over, and its Fig. 5 shows the incidence small from
    ///   then on. With the formula's full normal force the body lift turns the velocity
    ///   onto the body axis within 6.5 s of the pitch-over and gravity then bends it 2.6 deg
    ///   below the held pitch by the start of the gravity turn (issue 4 asks below 2 deg).
    ///   With 0.4 of it the velocity reaches the body axis later and the constant-pitch
    ///   phase hands over 1.6 deg. The centre of pressure (and so the static margin, -5
    ///   calibres at lift-off) is unchanged; the destabilising moment scales with the
    ///   force. This is a tuning of the stand-in vehicle to the paper's timeline (as the
    ///   stage-2 burn and the stage-3 thrust of [`crate::vehicle::VehicleParams::reference`]
    ///   are), not an aerodynamic result.
    /// - Cross terms: for an axisymmetric body C_N depends on the total incidence
    ///   `sigma = sqrt(alpha^2 + beta^2)` only and acts in the plane of incidence, so
    ///   `C_y = -(b1 + b2 sigma^2) alpha = -b1 alpha - b2 alpha^3 - b2 beta^2 alpha`:
    ///   the cubic polynomial makes `b3 = b2` and `d3 = d2` exact.
    /// - Moment reference point at the nose, centre of pressure 3.5 m from the nose, so
    ///   `d1 = b1 x_cp / L_ref = -5.190378`, `d2 = b2 x_cp / L_ref = -129.480999`. At
    ///   lift-off (`x_cg = 7.50 m`) the static margin `(x_cp - x_cg)/L_ref` is -5 calibres.
    /// - `d4 = -20`: quasi-steady damping of the body lift: a pitch rate changes the local
    ///   incidence at a lever `l` by `r_hat l / L_ref`, giving
    ///   `Delta C_n ~ -C_N_alpha (l / L_ref)^2 r_hat`; with `C_N_alpha ~ 1.2` (the factored
    ///   slope) and a lever of about 4 calibres (the 12.1 m body is 15 calibres long)
    ///   `d4 ~ -19`, rounded to -20.
    ///   It is taken as a pure couple (`b4 = 0`), so the transfer to the centre of mass
    ///   does not change it.
    /// - `c3 = -5`: small roll damping (a finless body; the RCS dominates roll).
    /// - `a2 = a3 = a4 = a13 = b4 = c1 = c2 = c5 = 0`: no data to justify other values
    ///   (no induced axial force, no base-drag increment, no roll asymmetry).
    pub fn reference() -> Self {
        let n = DEFAULT_MACH.len();
        let (k1, k3) = crossflow_cubic_fit(DEFAULT_FIT_RANGE_RAD);
        let kc = DEFAULT_CROSSFLOW_K * DEFAULT_PLANFORM_RATIO;
        let f = DEFAULT_NORMAL_FORCE_FACTOR;
        let b1 = round_to(-f * (DEFAULT_CN_SLOPE + kc * k1), 6);
        let b2 = round_to(-f * kc * k3, 6);
        let l_ref = 0.8;
        let x_ref = 0.0;
        let arm = (DEFAULT_X_CP_FROM_NOSE_M - x_ref) / l_ref;
        let d1 = round_to(b1 * arm, 6);
        let d2 = round_to(b2 * arm, 6);
        let c = |v: f64| vec![v; n];
        Self {
            reference_area_m2: 0.5027,
            reference_length_m: l_ref,
            moment_reference_from_nose_m: x_ref,
            mach: DEFAULT_MACH.to_vec(),
            a1: DEFAULT_CA.iter().map(|&ca| -ca).collect(),
            a2: c(0.0),
            a3: c(0.0),
            a4: c(0.0),
            a13: c(0.0),
            b1: c(b1),
            b2: c(b2),
            b3: c(b2),
            b4: c(0.0),
            c1: c(0.0),
            c2: c(0.0),
            c3: c(DEFAULT_C3),
            c5: c(0.0),
            d1: c(d1),
            d2: c(d2),
            d3: c(d2),
            d4: c(DEFAULT_D4),
        }
    }

    /// The coefficient vectors with their field names, in declaration order.
    pub fn coefficient_vectors(&self) -> [(&'static str, &Vec<f64>); 17] {
        [
            ("a1", &self.a1),
            ("a2", &self.a2),
            ("a3", &self.a3),
            ("a4", &self.a4),
            ("a13", &self.a13),
            ("b1", &self.b1),
            ("b2", &self.b2),
            ("b3", &self.b3),
            ("b4", &self.b4),
            ("c1", &self.c1),
            ("c2", &self.c2),
            ("c3", &self.c3),
            ("c5", &self.c5),
            ("d1", &self.d1),
            ("d2", &self.d2),
            ("d3", &self.d3),
            ("d4", &self.d4),
        ]
    }

    /// Interpolation index and weight at `mach` (constant beyond the ends).
    fn mach_weight(&self, mach: f64) -> (usize, usize, f64) {
        mach_interval(&self.mach, mach)
    }

    /// One coefficient vector interpolated at `mach`.
    pub fn interpolate(&self, values: &[f64], mach: f64) -> f64 {
        let (i, k, w) = self.mach_weight(mach);
        if i == k {
            return values[i];
        }
        // Monotone piecewise-cubic Hermite (Fritsch-Butland slopes, zero slope at the end
        // points where the table is held constant): C1 in Mach, so that the right-hand side
        // has no kinks at the breakpoints (a piecewise-linear table costs RK4 its fourth
        // order at every breakpoint crossing), and no overshoot between the points.
        let m = &self.mach;
        let h = m[k] - m[i];
        let slope = |j: usize| hermite_slope(m, values, j);
        let (t2, t3) = (w * w, w * w * w);
        (2.0 * t3 - 3.0 * t2 + 1.0) * values[i]
            + (t3 - 2.0 * t2 + w) * h * slope(i)
            + (-2.0 * t3 + 3.0 * t2) * values[k]
            + (t3 - t2) * h * slope(k)
    }

    /// Relation (10): coefficients at Mach `mach`, incidence `alpha_rad`, sideslip
    /// `beta_rad` and the non-dimensional rates `p_hat = p L_ref / V` (etc.).
    /// `engine_burning` sets the base-drag switch `s_base = 0` (burning) or 1 (not burning).
    /// The moments are about the moment reference point.
    #[allow(clippy::too_many_arguments)]
    pub fn coefficients(
        &self,
        mach: f64,
        alpha_rad: f64,
        beta_rad: f64,
        p_hat: f64,
        q_hat: f64,
        r_hat: f64,
        engine_burning: bool,
    ) -> AeroCoefficients {
        let f = self.coefficient_vectors().map(|(_, v)| self.interpolate(v, mach));
        relation_10(&f, alpha_rad, beta_rad, p_hat, q_hat, r_hat, engine_burning)
    }

    /// Force and moment in body axes, the moment about the centre of mass at
    /// `x_cg_from_nose_m`: `F = q S_ref [cx, cy, cz]`,
    /// `M = q S_ref L_ref [cl, cm, cn] + r x F`, `r = [x_cg - x_ref, 0, 0]`.
    /// Returns `(force_body_n, moment_body_n_m)`.
    pub fn loads_about_cg(
        &self,
        c: &AeroCoefficients,
        dynamic_pressure_pa: f64,
        x_cg_from_nose_m: f64,
    ) -> (Vector3<f64>, Vector3<f64>) {
        let f0 = dynamic_pressure_pa * self.reference_area_m2;
        let h0 = f0 * self.reference_length_m;
        let force = Vector3::new(f0 * c.cx, f0 * c.cy, f0 * c.cz);
        let r = Vector3::new(x_cg_from_nose_m - self.moment_reference_from_nose_m, 0.0, 0.0);
        let moment = Vector3::new(h0 * c.cl, h0 * c.cm, h0 * c.cn) + r.cross(&force);
        (force, moment)
    }

    /// Centre of pressure of the linear normal force at `mach`, from the nose:
    /// `x_ref + L_ref d1 / b1`.
    pub fn centre_of_pressure_from_nose_m(&self, mach: f64) -> f64 {
        self.moment_reference_from_nose_m
            + self.reference_length_m * self.interpolate(&self.d1, mach) / self.interpolate(&self.b1, mach)
    }
}

impl Default for AeroModel {
    fn default() -> Self {
        Self::reference()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const DEG: f64 = std::f64::consts::PI / 180.0;

    /// The Fritsch-Butland slope (MATLAB's pchip interior slope) by hand on unequal
    /// intervals: h0 = 1, h1 = 2, secants 2 and 0.5, weights 2 h1 + h0 = 5 (on the left
    /// secant) and h1 + 2 h0 = 4: (5 + 4) / (5 / 2 + 4 / 0.5) = 6/7; zero at the ends and
    /// at an extremum.
    #[test]
    fn hermite_slope_by_hand_on_unequal_intervals() {
        let (m, v) = ([0.0, 1.0, 3.0], [0.0, 2.0, 3.0]);
        assert!((hermite_slope(&m, &v, 1) - 6.0 / 7.0).abs() < 1e-15, "{}", hermite_slope(&m, &v, 1));
        assert_eq!(hermite_slope(&m, &v, 0), 0.0);
        assert_eq!(hermite_slope(&m, &v, 2), 0.0);
        assert_eq!(hermite_slope(&m, &[0.0, 2.0, 1.0], 1), 0.0);
    }

    #[test]
    fn fit_numbers() {
        let (k1, k3) = crossflow_cubic_fit(DEFAULT_FIT_RANGE_RAD);
        assert!((k1 - 0.054_541_539).abs() < 1e-8);
        assert!((k3 - 4.177_817_256).abs() < 1e-8);
        // Discrete check of the residual on a fine grid.
        let n = 20001;
        let (mut s, mut mx) = (0.0f64, 0.0f64);
        for j in 0..n {
            let a = -DEFAULT_FIT_RANGE_RAD + 2.0 * DEFAULT_FIT_RANGE_RAD * j as f64 / (n - 1) as f64;
            let r = a * a.abs() - (k1 * a + k3 * a * a * a);
            s += r * r;
            mx = mx.max(r.abs());
        }
        let rms = (s / n as f64).sqrt();
        assert!((rms - 5.68e-4).abs() < 1e-5, "rms {rms}");
        assert!((mx - 1.269e-3).abs() < 1e-5, "max {mx}");
        // Least squares: perturbing either coefficient increases the residual.
        let res = |c1: f64, c3: f64| {
            (0..n)
                .map(|j| {
                    let a = -DEFAULT_FIT_RANGE_RAD + 2.0 * DEFAULT_FIT_RANGE_RAD * j as f64 / (n - 1) as f64;
                    (a * a.abs() - c1 * a - c3 * a * a * a).powi(2)
                })
                .sum::<f64>()
        };
        let r0 = res(k1, k3);
        assert!(res(k1 * 1.01, k3) > r0 && res(k1 * 0.99, k3) > r0);
        assert!(res(k1, k3 * 1.01) > r0 && res(k1, k3 * 0.99) > r0);
    }

    #[test]
    fn reference_numbers() {
        let m = AeroModel::reference();
        assert_eq!(m.b1[0], -1.186372);
        assert_eq!(m.b2[0], -29.595657);
        assert_eq!(m.b3, m.b2);
        assert!((m.d1[0] + 5.190378).abs() < 1e-6, "{}", m.d1[0]);
        assert!((m.d2[0] + 129.480999).abs() < 1e-6, "{}", m.d2[0]);
        assert_eq!(m.d3, m.d2);
        assert!((m.centre_of_pressure_from_nose_m(0.5) - 3.5).abs() < 1e-6);
        assert_eq!(m.a1[2], -0.50);
        // C_N at 10 deg against the exact cross-flow formula (times the factor 0.4).
        let c = m.coefficients(0.5, 10.0 * DEG, 0.0, 0.0, 0.0, 0.0, true);
        let a = 10.0 * DEG;
        let cn_exact = 0.4 * (2.0 * a + 1.1 * 16.1 * a * a);
        assert!((c.cy - cn_exact).abs() < 0.4 * 0.023, "{} vs {}", c.cy, cn_exact);
    }

    #[test]
    fn mach_interpolation() {
        let m = AeroModel::reference();
        let cx = |mach: f64| m.coefficients(mach, 0.0, 0.0, 0.0, 0.0, 0.0, true).cx;
        assert_eq!(cx(0.5), -0.30);
        // The table points themselves.
        for (mach, ca) in [(0.8, 0.30), (1.0, 0.50), (1.2, 0.55), (2.0, 0.40), (5.0, 0.26)] {
            assert!((cx(mach) + ca).abs() < 1e-12, "M {mach}");
        }
        // Between them, the monotone cubic by hand at M = 0.9: slopes 0 at M = 0.8 (flat on
        // its left) and (w0 + w1) / (w0 / 1.0 + w1 / 0.25) = 0.4 at M = 1.0 (w0 = w1 = 0.6),
        // so C_A = 0.5 (0.30) + 0.5 (0.50) - 0.125 (0.2) (0.4) = 0.39.
        assert!((cx(0.9) + 0.39).abs() < 1e-12, "{}", cx(0.9));
        // No overshoot: within the neighbouring values.
        for mach in [1.1, 1.3, 2.5, 4.0, 7.0] {
            let v = -cx(mach);
            assert!(v > 0.24 - 1e-12 && v < 0.55 + 1e-12, "M {mach}: {v}");
        }
        // C1 at a breakpoint: the one-sided slopes agree.
        let e = 1e-6;
        let (left, right) = ((cx(1.0) - cx(1.0 - e)) / e, (cx(1.0 + e) - cx(1.0)) / e);
        assert!((left - right).abs() < 1e-4, "{left} vs {right}");
        assert_eq!(cx(25.0), -0.24);
        assert_eq!(cx(-1.0), -0.30);
    }

    #[test]
    fn literal_polynomials() {
        // Distinct values for every coefficient to check each term of (10).
        let one = |v: f64| vec![v, v];
        let m = AeroModel {
            reference_area_m2: 2.0,
            reference_length_m: 0.5,
            moment_reference_from_nose_m: 1.0,
            mach: vec![0.0, 1.0],
            a1: one(-0.3),
            a2: one(1.0),
            a3: one(2.0),
            a4: one(3.0),
            a13: one(-0.1),
            b1: one(-3.0),
            b2: one(-4.0),
            b3: one(-5.0),
            b4: one(-6.0),
            c1: one(0.01),
            c2: one(0.5),
            c3: one(-2.0),
            c5: one(0.7),
            d1: one(-7.0),
            d2: one(-8.0),
            d3: one(-9.0),
            d4: one(-10.0),
        };
        let (a, b, p, q, r) = (0.1, 0.2, 0.03, 0.04, 0.05);
        let off = m.coefficients(0.5, a, b, p, q, r, false);
        let on = m.coefficients(0.5, a, b, p, q, r, true);
        let cx_on = -0.3 + (a * a + b * b) + 2.0 * (a.powi(4) + b.powi(4)) + 3.0 * a * a * b * b;
        assert!((on.cx - cx_on).abs() < 1e-15);
        assert!((off.cx - (cx_on - 0.1)).abs() < 1e-15);
        assert!((on.cy - (3.0 * a + 4.0 * a.powi(3) + 5.0 * b * b * a + 6.0 * r)).abs() < 1e-15);
        assert!((on.cz - (-3.0 * b - 4.0 * b.powi(3) - 5.0 * a * a * b - 6.0 * q)).abs() < 1e-15);
        assert!((on.cl - (0.01 + 0.5 * (a * a + b * b) * a * b - 2.0 * p + 0.7 * (a * q - b * r))).abs() < 1e-15);
        assert!((on.cm - (-7.0 * b - 8.0 * b.powi(3) - 9.0 * b * a * a - 10.0 * q)).abs() < 1e-15);
        assert!((on.cn - (-7.0 * a - 8.0 * a.powi(3) - 9.0 * a * b * b - 10.0 * r)).abs() < 1e-15);
        // Loads: q = 1000 Pa, CG 3 m from the nose, reference point 1 m: lever x_cg - x_ref = 2.
        let (f, mo) = m.loads_about_cg(&on, 1000.0, 3.0);
        assert!((f.x - 2000.0 * on.cx).abs() < 1e-9);
        assert!((f.y - 2000.0 * on.cy).abs() < 1e-9);
        assert!((f.z - 2000.0 * on.cz).abs() < 1e-9);
        assert!((mo.x - 1000.0 * on.cl).abs() < 1e-9);
        assert!((mo.y - (1000.0 * on.cm - 2.0 * f.z)).abs() < 1e-9);
        assert!((mo.z - (1000.0 * on.cn + 2.0 * f.y)).abs() < 1e-9);
    }

    #[test]
    fn force_signs() {
        let m = AeroModel::reference();
        let ca = m.coefficients(0.5, 2.0 * DEG, 0.0, 0.0, 0.0, 0.0, true);
        let (f, _) = m.loads_about_cg(&ca, 10_000.0, 7.5);
        assert!(f.y > 0.0 && f.z == 0.0 && f.x < 0.0);
        assert!((f.y - 10_000.0 * 0.5027 * (1.186372 * 2.0 * DEG + 29.595657 * (2.0 * DEG).powi(3))).abs() < 1e-6);
        let cb = m.coefficients(0.5, 0.0, 2.0 * DEG, 0.0, 0.0, 0.0, true);
        let (f, _) = m.loads_about_cg(&cb, 10_000.0, 7.5);
        assert!(f.z < 0.0 && f.y == 0.0);
        assert!((f.z + 10_000.0 * 0.5027 * (1.186372 * 2.0 * DEG + 29.595657 * (2.0 * DEG).powi(3))).abs() < 1e-6);
    }

    #[test]
    fn unstable_at_lift_off_with_minus_five_calibres() {
        let m = AeroModel::reference();
        let (q, x_cg) = (10_000.0, 7.5);
        let h0 = q * m.reference_area_m2 * m.reference_length_m;
        let f0 = q * m.reference_area_m2;
        for &angle in &[1.0 * DEG, 5.0 * DEG] {
            let ca = m.coefficients(0.5, angle, 0.0, 0.0, 0.0, 0.0, true);
            let (f, mo) = m.loads_about_cg(&ca, q, x_cg);
            let cn_cg = mo.z / h0;
            let cy = f.y / f0;
            assert!(cn_cg > 0.0, "pitch-up expected");
            let margin = -cn_cg / cy; // (x_cp - x_cg) / L_ref
            assert!((margin + 5.0).abs() < 1e-6, "margin {margin}");
            let cb = m.coefficients(0.5, 0.0, angle, 0.0, 0.0, 0.0, true);
            let (f, mo) = m.loads_about_cg(&cb, q, x_cg);
            let cm_cg = mo.y / h0;
            assert!(cm_cg > 0.0);
            assert!((cm_cg / (f.z / f0) + 5.0).abs() < 1e-6); // M_cg = -(x_cg - x_cp) Z
        }
        // Damping opposes the rate.
        let c = m.coefficients(0.5, 0.0, 0.0, 0.1, 0.1, 0.1, true);
        assert_eq!((c.cl, c.cm, c.cn), (-0.5, -2.0, -2.0));
    }
    /// b1, b2, d1, d2 of the reference model from a second formulation, independent of
    /// [`crossflow_cubic_fit`] and of the rounding in [`AeroModel::reference`]: the
    /// discrete least-squares fit of the exact normal force of reference-vehicle.md,
    /// `C_N = 0.4 (2 alpha + 1.1 * 16.1 alpha |alpha|)`, by `c1 alpha + c3 alpha^3` on 4001
    /// points of |alpha| <= 10 deg (Simpson weights, the 2x2 normal equations solved by
    /// Cramer's rule), then `b = -c`; and the moments from the static margin of the
    /// reference vehicle's data, -5 calibres at lift-off with the centre of mass 7.50 m
    /// from the nose and L_ref = 0.8 m: the centre of pressure 7.50 - 5 * 0.8 = 3.5 m from
    /// the nose, the moment reference, so `d = b * 3.5 / 0.8`. The quadrature's error
    /// is about 1e-12; the model's values are rounded to 6 decimals: measured b1 - 2.6e-7,
    /// b2 - 4.4e-7, and d = round(round(b) * 4.375) is 6.5e-7 (d1) and 2.3e-6 (d2) off the
    /// exact product.
    #[test]
    fn b1_d1_from_an_independent_least_squares_fit_and_the_static_margin() {
        let range = 10.0 * DEG;
        let cn = |a: f64| 0.4 * (2.0 * a + 1.1 * 16.1 * a * a.abs());
        let n = 4000; // even: Simpson
        let (mut s11, mut s13, mut s33, mut r1, mut r3) = (0.0, 0.0, 0.0, 0.0, 0.0);
        for j in 0..=n {
            let a = -range + 2.0 * range * j as f64 / n as f64;
            let w = if j == 0 || j == n {
                1.0
            } else if j % 2 == 1 {
                4.0
            } else {
                2.0
            };
            let (p1, p3) = (a, a * a * a);
            s11 += w * p1 * p1;
            s13 += w * p1 * p3;
            s33 += w * p3 * p3;
            r1 += w * p1 * cn(a);
            r3 += w * p3 * cn(a);
        }
        let det = s11 * s33 - s13 * s13;
        let c1 = (r1 * s33 - r3 * s13) / det;
        let c3 = (s11 * r3 - s13 * r1) / det;
        let (b1, b2) = (-c1, -c3);
        let x_cp_from_nose_m = 7.50 - 5.0 * 0.8;
        let (d1, d2) = (b1 * x_cp_from_nose_m / 0.8, b2 * x_cp_from_nose_m / 0.8);
        let m = AeroModel::reference();
        for (name, model, derived, tol) in [
            ("b1", m.b1[0], b1, 5.1e-7),
            ("b2", m.b2[0], b2, 5.1e-7),
            ("d1", m.d1[0], d1, 1.5e-6),
            ("d2", m.d2[0], d2, 3.0e-6),
        ] {
            assert!((model - derived).abs() <= tol, "{name}: model {model}, derived {derived}");
        }
        for (k, v) in [&m.b1, &m.b2, &m.b3, &m.d1, &m.d2, &m.d3].into_iter().enumerate() {
            assert!(v.iter().all(|&x| x == v[0]), "coefficient vector {k} is not Mach independent");
        }
    }
}
