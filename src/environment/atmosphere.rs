//! The U.S. Standard Atmosphere 1976 (US-76) below 86 km, extended above 86 km by
//! Vallado's piecewise-exponential density and the US-76 upper temperature profile.
//!
//! # Input, units
//!
//! The input is the **geometric altitude** `Z` \[m\] above the reference surface (the
//! caller decides which surface: the vehicle model uses its own altitude definition).
//! Every output is SI: temperature \[K\], pressure \[Pa\], density \[kg/m^3\], speed of
//! sound \[m/s\]. Geopotential altitude `H` is in geopotential metres, `H = r0 Z / (r0 + Z)`
//! with `r0` = [`US76_GEOPOTENTIAL_RADIUS_M`].
//!
//! # Below 86 km: US-76, exactly
//!
//! Seven layers of linear *molecular-scale* temperature `T_M` in geopotential altitude,
//! bases 0, 11, 20, 32, 47, 51, 71 km' (the last layer ends at 84.852 km', i.e. Z = 86 km),
//! lapse rates -6.5, 0, +1.0, +2.8, 0, -2.8, -2.0 K/km'. Base temperatures and pressures
//! follow from 288.15 K and 101 325 Pa with the hydrostatic formulas (US-76 eqs. 33a/33b,
//! `g0` = 9.80665 m/s^2, `R` = 287.05287 J/(kg K)). Then, as in US-76:
//!
//! - pressure `p` from the layer formula, density `rho = p / (R T_M)` (eq. 42),
//!   speed of sound `a = sqrt(gamma R T_M)` (eq. 50, gamma = 1.4);
//! - the reported (kinetic) temperature is `T = T_M (M / M0)` (eq. 22): `M = M0` up to
//!   80 km, and from 80 to 86 km `M / M0` is US-76 Table 8 (0.5 km nodes, 1.000000 down
//!   to 0.999579), interpolated linearly in Z. This is why `T(86 km) = 186.87 K` while
//!   `T_M(86 km) = 186.946 K`. The last node is taken as `T7 / T_M(86 km)` (0.99957943
//!   instead of the printed, rounded 0.999579) so that the temperature meets the upper
//!   profile's 186.8673 K exactly.
//!
//! Below sea level the first layer is simply extended (US-76 tabulates it down to
//! -5 km). Below -5 km the same formula is still returned, never clamped: the caller
//! detects ground impact. Only below `Z = -r0 / 2` (half-way to the Earth's centre,
//! where `H` would run to minus infinity) is the argument of the geopotential conversion
//! held at `-r0 / 2`, so that the values stay finite.
//!
//! # Above 86 km: an engineering extension (not US-76's species model)
//!
//! - **Temperature**: the US-76 upper profile in geometric altitude: isothermal
//!   186.8673 K from 86 to 91 km; the elliptical segment from 91 to 110 km (its constants
//!   derived from the defining conditions, printed as Tc = 263.1905 K, A = -76.3232 K,
//!   a = -19.9429 km); linear +12 K/km from 240 K at 110 km to 360 K at 120 km; above
//!   120 km `T = T_inf - (T_inf - 360) exp(-lambda xi)`, `T_inf` = 1000 K,
//!   `lambda = 12 / 640 = 0.01875 /km`, `xi = (Z - 120)(r0 + 120) / (r0 + Z)` \[km\]. The
//!   same formula is continued above 1000 km (it tends to 1000 K).
//! - **Density**: Vallado, *Fundamentals of Astrodynamics and Applications*, table 8-4
//!   (exponential atmosphere: base altitudes, base densities, scale heights). Between
//!   86 km and Vallado's 90 km base the density is interpolated log-linearly from the
//!   US-76 value at 86 km to Vallado's 90 km value, so it is continuous at 86 km. From
//!   90 to 1000 km it is log-linear between Vallado's consecutive base densities, i.e.
//!   each segment is an exponential whose scale height is derived from the two base
//!   densities: that makes the density exactly continuous at every base (Vallado's own
//!   segments, with the tabulated scale heights, jump by up to 1e-4 relative at the
//!   bases); the derived scale heights agree with the tabulated ones to better than
//!   1e-4 relative from 80 km up (tested), so this is the same model within its
//!   printing. Above 1000 km the last segment (3.019e-15 kg/m^3, H = 268 km) continues.
//!   The density stays positive up to roughly 2e5 km, where it underflows.
//! - **Pressure**: `p = rho R86 T` and **speed of sound** `a = sqrt(gamma R86 T)`, with
//!   `R86 = R / (M86 / M0)` the specific gas constant at the 86 km mean molecular mass.
//!   This is an *approximation*: above 86 km the mean molecular mass falls (to about
//!   16 kg/kmol at 500 km) and the gas is not a single ideal gas with constant
//!   `gamma = 1.4`; US-76 itself defines no speed of sound above 86 km. Using the 86 km
//!   value keeps pressure and speed of sound continuous at 86 km (below 86 km US-76 has
//!   `p = rho R T_M = rho (R / (M/M0)) T` and `a = sqrt(gamma R T_M)`); with the plain `R`
//!   they would jump by 4.2e-4 and 2.1e-4 relative there. Both are only used for the
//!   (negligible) aerodynamic and nozzle back-pressure terms at those altitudes.
//!
//! Every output is continuous in altitude (checked numerically at every boundary in
//! the tests) and finite and positive for any finite altitude up to at least 5000 km.

use std::sync::OnceLock;

use super::constants::{
    AIR_GAS_CONSTANT_J_KG_K, AIR_HEAT_CAPACITY_RATIO, STANDARD_GRAVITY_M_S2, US76_GEOPOTENTIAL_RADIUS_M,
};

/// US-76 sea-level temperature `T0` \[K\].
pub const US76_SEA_LEVEL_TEMPERATURE_K: f64 = 288.15;

/// US-76 sea-level pressure `P0` \[Pa\].
pub const US76_SEA_LEVEL_PRESSURE_PA: f64 = 101_325.0;

/// Geometric altitude `Z7` \[m\] where the hydrostatic US-76 formulation ends and the
/// upper-atmosphere extension of this module takes over.
pub const US76_UPPER_BASE_ALTITUDE_M: f64 = 86_000.0;

/// The state of the air at one altitude (all SI).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AtmosphereSample {
    /// Kinetic temperature `T` \[K\] (US-76's tabulated temperature).
    pub temperature_k: f64,
    /// Static pressure `p` \[Pa\].
    pub pressure_pa: f64,
    /// Mass density `rho` \[kg/m^3\].
    pub density_kg_m3: f64,
    /// Speed of sound `a = sqrt(gamma R T_M)` \[m/s\] (see the module docs above 86 km).
    pub speed_of_sound_m_s: f64,
}

/// Geopotential altitude `H = r0 Z / (r0 + Z)` \[m'\] of the geometric altitude `Z` \[m\]
/// (US-76 eq. 18, `r0` = [`US76_GEOPOTENTIAL_RADIUS_M`]). Defined for `Z > -r0`.
pub fn geopotential_altitude_m(geometric_m: f64) -> f64 {
    let r0 = US76_GEOPOTENTIAL_RADIUS_M;
    r0 * geometric_m / (r0 + geometric_m)
}

/// Geometric altitude `Z = r0 H / (r0 - H)` \[m\] of the geopotential altitude `H` \[m'\]
/// (US-76 eq. 19, the inverse of [`geopotential_altitude_m`]). Defined for `H < r0`.
pub fn geometric_altitude_m(geopotential_m: f64) -> f64 {
    let r0 = US76_GEOPOTENTIAL_RADIUS_M;
    r0 * geopotential_m / (r0 - geopotential_m)
}

/// The atmosphere at geometric altitude `geometric_altitude_m` \[m\]: US-76 up to 86 km,
/// the Vallado / US-76-temperature extension above (see the module docs). Never clamps:
/// below sea level the first US-76 layer is extended. A NaN altitude gives NaN values.
pub fn us76(geometric_altitude_m: f64) -> AtmosphereSample {
    let z = geometric_altitude_m;
    if z < US76_UPPER_BASE_ALTITUDE_M {
        lower(z)
    } else {
        upper(z)
    }
}

// ---------------------------------------------------------------------------------
// Tables
// ---------------------------------------------------------------------------------

/// US-76 Table 4: base geopotential altitudes \[m'\] of the seven layers.
const LAYER_BASES_M: [f64; 7] = [0.0, 11_000.0, 20_000.0, 32_000.0, 47_000.0, 51_000.0, 71_000.0];

/// US-76 Table 4: molecular-scale temperature gradients \[K/m'\] of the seven layers.
const LAPSE_RATES_K_M: [f64; 7] = [-6.5e-3, 0.0, 1.0e-3, 2.8e-3, 0.0, -2.8e-3, -2.0e-3];

/// US-76 Table 8: `M / M0` at geometric 80.0, 80.5, ..., 86.0 km. The last node is
/// replaced at run time by `T7 / T_M(86 km)` (see the module docs).
const MOLECULAR_WEIGHT_RATIO: [f64; 13] = [
    1.000000, 0.999996, 0.999989, 0.999971, 0.999941, 0.999909, 0.999870, 0.999829, 0.999786, 0.999741, 0.999694,
    0.999641, 0.999579,
];

/// Start \[m\] and spacing \[m\] of the Table 8 nodes.
const MW_RATIO_START_M: f64 = 80_000.0;
const MW_RATIO_STEP_M: f64 = 500.0;

/// US-76 upper temperature profile, geometric km.
const T7_K: f64 = 186.8673;
const Z8_KM: f64 = 91.0;
const Z9_KM: f64 = 110.0;
const T9_K: f64 = 240.0;
const LK9_K_KM: f64 = 12.0;
const Z10_KM: f64 = 120.0;
const T10_K: f64 = 360.0;
const T_INF_K: f64 = 1000.0;

/// One row of Vallado's table 8-4: base altitude \[km\], base density \[kg/m^3\], scale
/// height \[km\].
#[derive(Debug, Clone, Copy)]
struct ExponentialBand {
    base_km: f64,
    density_kg_m3: f64,
    scale_height_km: f64,
}

const fn band(base_km: f64, density_kg_m3: f64, scale_height_km: f64) -> ExponentialBand {
    ExponentialBand { base_km, density_kg_m3, scale_height_km }
}

/// Vallado, *Fundamentals of Astrodynamics and Applications*, table 8-4 ("exponential
/// atmospheric model", from US-76 and CIRA-72), transcribed in full. Only the rows
/// from 90 km up are used by [`us76`].
const VALLADO_TABLE: [ExponentialBand; 28] = [
    band(0.0, 1.225, 7.249),
    band(25.0, 3.899e-2, 6.349),
    band(30.0, 1.774e-2, 6.682),
    band(40.0, 3.972e-3, 7.554),
    band(50.0, 1.057e-3, 8.382),
    band(60.0, 3.206e-4, 7.714),
    band(70.0, 8.770e-5, 6.549),
    band(80.0, 1.905e-5, 5.799),
    band(90.0, 3.396e-6, 5.382),
    band(100.0, 5.297e-7, 5.877),
    band(110.0, 9.661e-8, 7.263),
    band(120.0, 2.438e-8, 9.473),
    band(130.0, 8.484e-9, 12.636),
    band(140.0, 3.845e-9, 16.149),
    band(150.0, 2.070e-9, 22.523),
    band(180.0, 5.464e-10, 29.740),
    band(200.0, 2.789e-10, 37.105),
    band(250.0, 7.248e-11, 45.546),
    band(300.0, 2.418e-11, 53.628),
    band(350.0, 9.518e-12, 53.298),
    band(400.0, 3.725e-12, 58.515),
    band(450.0, 1.585e-12, 60.828),
    band(500.0, 6.967e-13, 63.822),
    band(600.0, 1.454e-13, 71.835),
    band(700.0, 3.614e-14, 88.667),
    band(800.0, 1.170e-14, 124.64),
    band(900.0, 5.245e-15, 181.05),
    band(1000.0, 3.019e-15, 268.00),
];

/// Index of Vallado's 90 km row, the first one used.
const VALLADO_FIRST_USED: usize = 8;

// ---------------------------------------------------------------------------------
// Derived constants (computed once)
// ---------------------------------------------------------------------------------

/// Base of one US-76 layer: geopotential altitude \[m'\], molecular-scale temperature
/// \[K\], pressure \[Pa\], gradient \[K/m'\].
#[derive(Debug, Clone, Copy)]
struct LayerBase {
    height_m: f64,
    temperature_k: f64,
    pressure_pa: f64,
    lapse_k_m: f64,
}

#[derive(Debug, Clone, Copy)]
struct Derived {
    layers: [LayerBase; 7],
    /// `M / M0` at 86 km, chosen so that `T_M(86 km) * ratio = T7` exactly.
    ratio_86: f64,
    /// US-76 density at 86 km \[kg/m^3\].
    density_86: f64,
    /// `R / ratio_86` \[J/(kg K)\].
    gas_constant_upper: f64,
    /// Elliptical segment 91-110 km: centre temperature Tc \[K\], amplitude A \[K\],
    /// semi-axis a \[km\].
    ellipse_tc_k: f64,
    ellipse_amplitude_k: f64,
    ellipse_axis_km: f64,
    /// `ln(rho_90 / rho_86)`: the 86-90 km density is `rho_86 exp(f ln(rho_90 / rho_86))`.
    ln_ratio_86_90: f64,
    /// `ln(rho_{i+1} / rho_i)` of each used Vallado segment (index of its lower row).
    ln_ratio: [f64; VALLADO_TABLE.len()],
}

fn derived() -> &'static Derived {
    static DERIVED: OnceLock<Derived> = OnceLock::new();
    DERIVED.get_or_init(|| {
        let mut layers = [LayerBase { height_m: 0.0, temperature_k: 0.0, pressure_pa: 0.0, lapse_k_m: 0.0 }; 7];
        let (mut t, mut p) = (US76_SEA_LEVEL_TEMPERATURE_K, US76_SEA_LEVEL_PRESSURE_PA);
        for i in 0..7 {
            layers[i] = LayerBase {
                height_m: LAYER_BASES_M[i],
                temperature_k: t,
                pressure_pa: p,
                lapse_k_m: LAPSE_RATES_K_M[i],
            };
            if i + 1 < 7 {
                let dh = LAYER_BASES_M[i + 1] - LAYER_BASES_M[i];
                p = layer_pressure(&layers[i], dh);
                t += LAPSE_RATES_K_M[i] * dh;
            }
        }
        let (tm_86, p_86) = hydrostatic(&layers, geopotential_altitude_m(US76_UPPER_BASE_ALTITUDE_M));
        let ratio_86 = T7_K / tm_86;
        let density_86 = p_86 / (AIR_GAS_CONSTANT_J_KG_K * tm_86);

        // Ellipse through (Z8, T7) with zero slope and through (Z9, T9) with slope LK9:
        // with d = Z9 - Z8, dT = T9 - T7 and s = sqrt(1 - (d/a)^2): A (s - 1) = dT and
        // -A d / (a^2 s) = LK9, whence s = dT / (LK9 d - dT).
        let d = Z9_KM - Z8_KM;
        let dt = T9_K - T7_K;
        let s = dt / (LK9_K_KM * d - dt);
        let amplitude = dt / (s - 1.0);
        let axis = -d / (1.0 - s * s).sqrt(); // negative, as printed
        let mut ln_ratio = [0.0; VALLADO_TABLE.len()];
        for i in 0..VALLADO_TABLE.len() - 1 {
            ln_ratio[i] = (VALLADO_TABLE[i + 1].density_kg_m3 / VALLADO_TABLE[i].density_kg_m3).ln();
        }
        Derived {
            ln_ratio_86_90: (VALLADO_TABLE[VALLADO_FIRST_USED].density_kg_m3 / density_86).ln(),
            ln_ratio,
            layers,
            ratio_86,
            density_86,
            gas_constant_upper: AIR_GAS_CONSTANT_J_KG_K / ratio_86,
            ellipse_tc_k: T7_K - amplitude,
            ellipse_amplitude_k: amplitude,
            ellipse_axis_km: axis,
        }
    })
}

// ---------------------------------------------------------------------------------
// Below 86 km
// ---------------------------------------------------------------------------------

/// Pressure at `dh` \[m'\] above the base of `layer` (US-76 eqs. 33a, 33b).
fn layer_pressure(layer: &LayerBase, dh: f64) -> f64 {
    let g_over_r = STANDARD_GRAVITY_M_S2 / AIR_GAS_CONSTANT_J_KG_K;
    if layer.lapse_k_m == 0.0 {
        layer.pressure_pa * (-g_over_r * dh / layer.temperature_k).exp()
    } else {
        let t = layer.temperature_k + layer.lapse_k_m * dh;
        layer.pressure_pa * (layer.temperature_k / t).powf(g_over_r / layer.lapse_k_m)
    }
}

/// Molecular-scale temperature \[K\] and pressure \[Pa\] at geopotential altitude `h` \[m'\].
/// Below 0 the first layer is extended, above 84.852 km' the last one.
fn hydrostatic(layers: &[LayerBase; 7], h: f64) -> (f64, f64) {
    let index = layers.iter().rposition(|l| h >= l.height_m).unwrap_or(0);
    let layer = &layers[index];
    let dh = h - layer.height_m;
    (layer.temperature_k + layer.lapse_k_m * dh, layer_pressure(layer, dh))
}

/// `M / M0` (US-76 Table 8) at geometric altitude `z` \[m\] < 86 km.
fn molecular_weight_ratio(z: f64, ratio_86: f64) -> f64 {
    if z <= MW_RATIO_START_M {
        return 1.0;
    }
    let x = (z - MW_RATIO_START_M) / MW_RATIO_STEP_M;
    let i = (x.floor() as usize).min(11);
    let f = x - i as f64;
    let r0 = MOLECULAR_WEIGHT_RATIO[i];
    let r1 = if i + 1 == 12 { ratio_86 } else { MOLECULAR_WEIGHT_RATIO[i + 1] };
    r0 + (r1 - r0) * f
}

fn lower(z: f64) -> AtmosphereSample {
    let d = derived();
    // Guard only against the unphysical Z <= -r0 pole of the conversion.
    let h = geopotential_altitude_m(z.max(-0.5 * US76_GEOPOTENTIAL_RADIUS_M));
    let (tm, p) = hydrostatic(&d.layers, h);
    let ratio = molecular_weight_ratio(z, d.ratio_86);
    AtmosphereSample {
        temperature_k: tm * ratio,
        pressure_pa: p,
        density_kg_m3: p / (AIR_GAS_CONSTANT_J_KG_K * tm),
        speed_of_sound_m_s: (AIR_HEAT_CAPACITY_RATIO * AIR_GAS_CONSTANT_J_KG_K * tm).sqrt(),
    }
}

// ---------------------------------------------------------------------------------
// Above 86 km
// ---------------------------------------------------------------------------------

/// US-76 upper temperature profile \[K\] at geometric altitude `z_km` >= 86 km.
fn upper_temperature_k(z_km: f64, d: &Derived) -> f64 {
    if z_km < Z8_KM {
        T7_K
    } else if z_km < Z9_KM {
        let x = (z_km - Z8_KM) / d.ellipse_axis_km;
        d.ellipse_tc_k + d.ellipse_amplitude_k * (1.0 - x * x).max(0.0).sqrt()
    } else if z_km < Z10_KM {
        T9_K + LK9_K_KM * (z_km - Z9_KM)
    } else {
        let r0_km = US76_GEOPOTENTIAL_RADIUS_M / 1000.0;
        let lambda = LK9_K_KM / (T_INF_K - T10_K);
        // Written so that no intermediate overflows for huge z.
        let xi = (z_km - Z10_KM) * ((r0_km + Z10_KM) / (r0_km + z_km));
        T_INF_K - (T_INF_K - T10_K) * (-lambda * xi).exp()
    }
}

/// Density \[kg/m^3\] at geometric altitude `z_km` >= 86 km (see the module docs).
// `!(z >= base)` rather than `z < base`: a NaN altitude takes the first branch.
#[allow(clippy::neg_cmp_op_on_partial_ord)]
fn upper_density_kg_m3(z_km: f64, d: &Derived) -> f64 {
    // Log-linear between the bases: rho_lo (rho_hi / rho_lo)^f, written as
    // rho_lo exp(f ln(rho_hi / rho_lo)) with the logarithm computed once per segment
    // (an exp instead of a pow per evaluation; the same function to rounding).
    let first = VALLADO_TABLE[VALLADO_FIRST_USED];
    if !(z_km >= first.base_km) {
        let f = (z_km - 86.0) / (first.base_km - 86.0);
        return d.density_86 * (f * d.ln_ratio_86_90).exp();
    }
    let last = VALLADO_TABLE[VALLADO_TABLE.len() - 1];
    if z_km >= last.base_km {
        return last.density_kg_m3 * (-(z_km - last.base_km) / last.scale_height_km).exp();
    }
    // The segment containing z (bases increase): a bisection over the used rows.
    let i = VALLADO_FIRST_USED + VALLADO_TABLE[VALLADO_FIRST_USED..].partition_point(|b| b.base_km <= z_km) - 1;
    let (lo, hi) = (VALLADO_TABLE[i], VALLADO_TABLE[i + 1]);
    let f = (z_km - lo.base_km) / (hi.base_km - lo.base_km);
    lo.density_kg_m3 * (f * d.ln_ratio[i]).exp()
}

fn upper(z: f64) -> AtmosphereSample {
    let d = derived();
    let z_km = z / 1000.0;
    let t = upper_temperature_k(z_km, d);
    let rho = upper_density_kg_m3(z_km, d);
    AtmosphereSample {
        temperature_k: t,
        pressure_pa: rho * d.gas_constant_upper * t,
        density_kg_m3: rho,
        speed_of_sound_m_s: (AIR_HEAT_CAPACITY_RATIO * d.gas_constant_upper * t).sqrt(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rel(a: f64, b: f64) -> f64 {
        ((a - b) / b).abs()
    }

    /// Largest relative change of the four outputs across `z` (from `z - dz` to `z + dz`).
    fn jump(z: f64, dz: f64) -> [f64; 4] {
        let (a, b) = (us76(z - dz), us76(z + dz));
        [
            rel(b.temperature_k, a.temperature_k),
            rel(b.pressure_pa, a.pressure_pa),
            rel(b.density_kg_m3, a.density_kg_m3),
            rel(b.speed_of_sound_m_s, a.speed_of_sound_m_s),
        ]
    }

    #[test]
    fn sea_level() {
        let s = us76(0.0);
        assert!((s.temperature_k - 288.15).abs() < 1e-9);
        assert!((s.pressure_pa - 101_325.0).abs() < 1e-6);
        assert!(rel(s.density_kg_m3, 1.225) < 1e-4);
        assert!((s.speed_of_sound_m_s - 340.29).abs() < 0.01);
    }

    #[test]
    fn tropopause_11_km_geopotential() {
        let z = geometric_altitude_m(11_000.0);
        assert!((geopotential_altitude_m(z) - 11_000.0).abs() < 1e-8);
        let s = us76(z);
        assert!((s.temperature_k - 216.65).abs() < 1e-9);
        assert!(rel(s.pressure_pa, 22_632.0) < 1e-4, "{}", s.pressure_pa);
        assert!(rel(s.density_kg_m3, 0.36392) < 1e-4, "{}", s.density_kg_m3);
        // US-76 Table I: 295.07 m/s at the tropopause.
        assert!((s.speed_of_sound_m_s - 295.07).abs() < 0.01);
    }

    #[test]
    fn stratopause_32_km_geopotential() {
        let s = us76(geometric_altitude_m(32_000.0));
        assert!((s.temperature_k - 228.65).abs() < 1e-9);
        assert!(rel(s.pressure_pa, 868.02) < 1e-3, "{}", s.pressure_pa);
        assert!(rel(s.density_kg_m3, 0.013225) < 1e-3, "{}", s.density_kg_m3);
    }

    #[test]
    fn top_of_us76_86_km_geometric() {
        let s = us76(86_000.0);
        assert!((s.temperature_k - 186.87).abs() < 0.01, "{}", s.temperature_k);
        assert!(rel(s.pressure_pa, 0.37338) < 1e-3, "{}", s.pressure_pa);
        assert!(rel(s.density_kg_m3, 6.958e-6) < 1e-3, "{}", s.density_kg_m3);
        // The same values just below, from the hydrostatic branch.
        let b = us76(86_000.0 - 1e-7);
        assert!((b.temperature_k - 186.87).abs() < 0.01);
        assert!(rel(b.pressure_pa, 0.37338) < 1e-3);
        // The molecular weight ratio node used at 86 km is Table 8's 0.999579 to
        // within its rounding.
        assert!((derived().ratio_86 - 0.999579).abs() < 1e-6);
        // US-76 Table I prints 84 852 m' for Z = 86 km.
        assert!((geopotential_altitude_m(86_000.0) - 84_852.0).abs() < 0.1);
    }

    #[test]
    fn table_8_transition_80_to_86_km() {
        // Below 80 km T = T_M; at the Table 8 nodes T = T_M M/M0 (US-76 eq. 22); the
        // pressure, density and speed of sound are unaffected by the ratio.
        for (k, ratio) in MOLECULAR_WEIGHT_RATIO.iter().enumerate().take(12) {
            let z = MW_RATIO_START_M + MW_RATIO_STEP_M * k as f64;
            let s = us76(z);
            let (tm, p) = hydrostatic(&derived().layers, geopotential_altitude_m(z));
            assert!(rel(s.temperature_k, tm * ratio) < 1e-14);
            assert!(rel(s.pressure_pa, p) < 1e-14);
            assert!(rel(s.density_kg_m3, p / (AIR_GAS_CONSTANT_J_KG_K * tm)) < 1e-14);
        }
        let s = us76(50_000.0);
        let (tm, _) = hydrostatic(&derived().layers, geopotential_altitude_m(50_000.0));
        assert_eq!(s.temperature_k, tm);
    }

    #[test]
    fn upper_temperature_profile() {
        let t = |z_km: f64| us76(z_km * 1000.0).temperature_k;
        assert!((t(90.0) - 186.87).abs() < 0.005);
        // US-76 Table I values (printed to 0.01 K).
        assert!((t(95.0) - 188.42).abs() < 0.005, "{}", t(95.0));
        assert!((t(100.0) - 195.08).abs() < 0.005, "{}", t(100.0));
        assert!((t(110.0) - 240.00).abs() < 0.005);
        assert!((t(120.0) - 360.00).abs() < 0.005);
        assert!((t(150.0) - 634.39).abs() < 0.005, "{}", t(150.0));
        assert!((t(200.0) - 854.56).abs() < 0.005, "{}", t(200.0));
        assert!((t(500.0) - 999.24).abs() < 0.005, "{}", t(500.0));
        assert!((t(1000.0) - 1000.00).abs() < 0.005);
        assert!(t(5000.0) <= 1000.0 && t(5000.0) > 999.99);
        // The derived ellipse constants are the printed ones.
        let d = derived();
        assert!((d.ellipse_tc_k - 263.1905).abs() < 5e-5, "{}", d.ellipse_tc_k);
        assert!((d.ellipse_amplitude_k + 76.3232).abs() < 5e-5, "{}", d.ellipse_amplitude_k);
        assert!((d.ellipse_axis_km + 19.9429).abs() < 5e-5, "{}", d.ellipse_axis_km);
        // lambda = 0.01875 /km.
        assert!((LK9_K_KM / (T_INF_K - T10_K) - 0.01875).abs() < 1e-15);
        // Slopes match at 110 km (12 K/km on both sides) and are zero at 91 km.
        let slope = |z: f64| (t(z + 1e-6) - t(z - 1e-6)) / 2e-6;
        assert!((slope(110.0 - 1e-5) - 12.0).abs() < 1e-3);
        assert!(slope(91.0 + 1e-5).abs() < 1e-3);
    }

    #[test]
    fn vallado_check_points() {
        for (z_km, rho) in [(100.0, 5.297e-7), (200.0, 2.789e-10), (500.0, 6.967e-13)] {
            let s = us76(z_km * 1000.0);
            assert!(rel(s.density_kg_m3, rho) < 0.01, "{z_km} km: {}", s.density_kg_m3);
        }
    }

    #[test]
    fn vallado_table_is_self_consistent() {
        // A transcription error in a base density or a scale height would show here:
        // the scale height derived from two consecutive base densities agrees with the
        // tabulated one to < 1e-4 relative from 80 km up (< 4e-4 below).
        for w in VALLADO_TABLE.windows(2) {
            let derived_h = (w[1].base_km - w[0].base_km) / (w[0].density_kg_m3 / w[1].density_kg_m3).ln();
            let tol = if w[0].base_km >= 80.0 { 1e-4 } else { 5e-4 };
            assert!(rel(derived_h, w[0].scale_height_km) < tol, "{} km: {derived_h}", w[0].base_km);
        }
        // Within each used segment the model is Vallado's exponential with the
        // tabulated scale height to < 1e-4 relative.
        for w in VALLADO_TABLE[VALLADO_FIRST_USED..].windows(2) {
            for f in [0.25, 0.5, 0.75] {
                let z_km = w[0].base_km + f * (w[1].base_km - w[0].base_km);
                let vallado = w[0].density_kg_m3 * (-(z_km - w[0].base_km) / w[0].scale_height_km).exp();
                let s = us76(z_km * 1000.0);
                assert!(rel(s.density_kg_m3, vallado) < 1e-4, "{z_km} km");
            }
        }
        // Beyond 1000 km: the last segment.
        let s = us76(1_268_000.0);
        assert!(rel(s.density_kg_m3, 3.019e-15 * (-1.0f64).exp()) < 1e-12);
    }

    #[test]
    fn continuous_below_86_km() {
        let mut boundaries: Vec<f64> = LAYER_BASES_M.iter().map(|&h| geometric_altitude_m(h)).collect();
        boundaries.push(geometric_altitude_m(84_852.0));
        for k in 0..13 {
            boundaries.push(MW_RATIO_START_M + MW_RATIO_STEP_M * k as f64);
        }
        for z in boundaries {
            let z = z.min(86_000.0 - 2e-6);
            for (q, j) in jump(z, 1e-6).iter().enumerate() {
                assert!(*j < 1e-6, "quantity {q} jumps by {j} at {z} m");
            }
        }
    }

    #[test]
    fn continuous_at_86_km() {
        let (a, b) = (us76(86_000.0 - 1e-7), us76(86_000.0));
        assert!(rel(b.density_kg_m3, a.density_kg_m3) < 1e-9);
        assert!(rel(b.temperature_k, a.temperature_k) < 1e-9);
        assert!(rel(b.pressure_pa, a.pressure_pa) < 1e-9);
        assert!(rel(b.speed_of_sound_m_s, a.speed_of_sound_m_s) < 1e-9);
    }

    #[test]
    fn continuous_above_86_km() {
        let mut boundaries = vec![90.0, 91.0, 110.0, 120.0];
        boundaries.extend(VALLADO_TABLE[VALLADO_FIRST_USED..].iter().map(|b| b.base_km));
        for z_km in boundaries {
            for (q, j) in jump(z_km * 1000.0, 1e-6).iter().enumerate() {
                assert!(*j < 1e-6, "quantity {q} jumps by {j} at {z_km} km");
            }
        }
    }

    #[test]
    fn density_strictly_decreasing_to_1000_km() {
        let mut previous = us76(0.0).density_kg_m3;
        for k in 1..=10_000u32 {
            let z = k as f64 * 100.0;
            let rho = us76(z).density_kg_m3;
            assert!(rho < previous, "not decreasing at {z} m");
            previous = rho;
        }
    }

    #[test]
    fn finite_and_positive_everywhere() {
        let mut altitudes = vec![-1e300, -1e7, -6.4e6, -5e6, -1e5, -5_001.0, -5_000.0, -1.0];
        altitudes.extend((0..=5_000).map(|k| k as f64 * 1000.0));
        for z in altitudes {
            let s = us76(z);
            for v in [s.temperature_k, s.pressure_pa, s.density_kg_m3, s.speed_of_sound_m_s] {
                assert!(v.is_finite() && v > 0.0, "{z} m: {s:?}");
            }
        }
        // Below sea level: the first layer, extended, never clamped.
        let s = us76(-10_000.0);
        let h = geopotential_altitude_m(-10_000.0);
        assert!((s.temperature_k - (288.15 - 6.5e-3 * h)).abs() < 1e-9);
        assert!(us76(-10_000.0).pressure_pa > us76(-5_000.0).pressure_pa);
    }
}
