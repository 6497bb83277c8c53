//! Relation (10)'s Mach tables prepared once for the right-hand side.
//!
//! [`AeroModel::coefficients`] interpolates each of its 17 coefficient vectors separately:
//! 17 searches of the Mach breakpoints and, per vector, the two Fritsch-Butland end slopes
//! of the Hermite piece (five divisions each), at every evaluation. The profile of issue 6
//! put that at about 60 % of the in-process mission's instructions. [`AeroTables`] holds
//! the same table with every slope computed once (the same expression, so the same bits),
//! finds the Mach interval once per evaluation and forms the four Hermite basis weights
//! once for all 17 vectors. [`AeroTables::coefficients`] returns exactly (bit for bit) what
//! [`AeroModel::coefficients`] returns; the tests of [`crate::dynamics::loads`] check it on
//! a grid that includes the breakpoints, both ends and NaN. The model itself (the table,
//! its interpolation and the polynomial) stays defined in [`crate::vehicle::aerodynamics`].

use crate::vehicle::aerodynamics::{AeroCoefficients, AeroModel};

/// Number of Mach-dependent coefficient vectors of relation (10).
pub const AERO_VECTORS: usize = 17;

// Index of each vector in a node's row.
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

/// The vectors of `m` in row order.
fn vectors(m: &AeroModel) -> [&[f64]; AERO_VECTORS] {
    [
        &m.a1, &m.a2, &m.a3, &m.a4, &m.a13, &m.b1, &m.b2, &m.b3, &m.b4, &m.c1, &m.c2, &m.c3, &m.c5, &m.d1, &m.d2,
        &m.d3, &m.d4,
    ]
}

/// An [`AeroModel`]'s Mach tables with the Hermite slopes precomputed, node-major (one row
/// of 17 values and one of 17 slopes per Mach breakpoint).
#[derive(Clone, Debug, PartialEq)]
pub struct AeroTables {
    mach: Vec<f64>,
    values: Vec<[f64; AERO_VECTORS]>,
    slopes: Vec<[f64; AERO_VECTORS]>,
}

impl AeroTables {
    /// Prepares the tables of `model` (a validated model: every vector as long as the Mach
    /// vector, breakpoints strictly increasing).
    pub fn new(model: &AeroModel) -> Self {
        let m = &model.mach;
        let n = m.len();
        let vs = vectors(model);
        let mut values = vec![[0.0; AERO_VECTORS]; n];
        let mut slopes = vec![[0.0; AERO_VECTORS]; n];
        for (c, v) in vs.iter().enumerate() {
            for j in 0..n {
                values[j][c] = v.get(j).copied().unwrap_or(f64::NAN);
                slopes[j][c] = if v.len() == n { hermite_slope(m, v, j) } else { f64::NAN };
            }
        }
        AeroTables { mach: m.clone(), values, slopes }
    }

    /// Interval and weight at `mach` (constant beyond the ends), as `AeroModel` finds them.
    #[inline]
    fn mach_weight(&self, mach: f64) -> (usize, usize, f64) {
        crate::vehicle::aerodynamics::mach_interval(&self.mach, mach)
    }

    /// The 17 vectors interpolated at `mach` (monotone piecewise-cubic Hermite, as
    /// `AeroModel::interpolate`, with the same operations in the same order).
    #[inline]
    pub fn interpolate_all(&self, mach: f64) -> [f64; AERO_VECTORS] {
        let (i, k, w) = self.mach_weight(mach);
        if i == k {
            return self.values[i];
        }
        let h = self.mach[k] - self.mach[i];
        let (t2, t3) = (w * w, w * w * w);
        let b0 = 2.0 * t3 - 3.0 * t2 + 1.0;
        let b1 = (t3 - 2.0 * t2 + w) * h;
        let b2 = -2.0 * t3 + 3.0 * t2;
        let b3 = (t3 - t2) * h;
        let (vi, vk, si, sk) = (&self.values[i], &self.values[k], &self.slopes[i], &self.slopes[k]);
        let mut out = [0.0; AERO_VECTORS];
        for c in 0..AERO_VECTORS {
            out[c] = b0 * vi[c] + b1 * si[c] + b2 * vk[c] + b3 * sk[c];
        }
        out
    }

    /// Relation (10), exactly as [`AeroModel::coefficients`] (same arguments, same result).
    #[allow(clippy::too_many_arguments)]
    #[inline]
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
        let f = self.interpolate_all(mach);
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
}

/// The Fritsch-Butland slope of `values` at node `j` (zero at the end points and at local
/// extrema): the expression of `AeroModel::interpolate`.
fn hermite_slope(m: &[f64], values: &[f64], j: usize) -> f64 {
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

#[cfg(test)]
mod tests {
    use super::*;

    fn same(a: &AeroCoefficients, b: &AeroCoefficients) -> bool {
        [(a.cx, b.cx), (a.cy, b.cy), (a.cz, b.cz), (a.cl, b.cl), (a.cm, b.cm), (a.cn, b.cn)]
            .iter()
            .all(|(x, y)| x.to_bits() == y.to_bits())
    }

    /// A model with local extrema in its tables (zero slopes inside) besides the reference one.
    fn bumpy(mut m: AeroModel) -> AeroModel {
        for (k, v) in [&mut m.a1, &mut m.b1, &mut m.c3, &mut m.d4].into_iter().enumerate() {
            for (j, x) in v.iter_mut().enumerate() {
                *x += if (j + k) % 2 == 0 { 0.05 } else { -0.05 } * (1.0 + x.abs());
            }
        }
        m
    }

    #[test]
    fn tables_give_the_models_coefficients_bit_for_bit() {
        for model in [AeroModel::reference(), bumpy(AeroModel::reference())] {
            let tables = AeroTables::new(&model);
            let mut machs: Vec<f64> = model.mach.clone();
            machs.extend(model.mach.windows(2).flat_map(|w| [0.5 * (w[0] + w[1]), w[0] + 1e-9, w[1] - 1e-12]));
            machs.extend([-1.0, 0.0, 1e-300, 30.0, f64::INFINITY, f64::NAN]);
            for &mach in &machs {
                for (a, b) in [(0.0, 0.0), (0.05, -0.02), (-0.3, 0.2), (0.1, 0.1)] {
                    for burning in [false, true] {
                        let (p, q, r) = (0.01, -0.002, 0.003);
                        let want = model.coefficients(mach, a, b, p, q, r, burning);
                        let got = tables.coefficients(mach, a, b, p, q, r, burning);
                        assert!(same(&want, &got), "Mach {mach}, alpha {a}, beta {b}: {want:?} vs {got:?}");
                    }
                }
            }
        }
    }

    #[test]
    fn a_single_breakpoint_table_is_constant() {
        let mut m = AeroModel::reference();
        for v in [
            &mut m.mach, &mut m.a1, &mut m.a2, &mut m.a3, &mut m.a4, &mut m.a13, &mut m.b1, &mut m.b2, &mut m.b3, &mut m.b4,
            &mut m.c1, &mut m.c2, &mut m.c3, &mut m.c5, &mut m.d1, &mut m.d2, &mut m.d3, &mut m.d4,
        ] {
            v.truncate(1);
        }
        let t = AeroTables::new(&m);
        for mach in [-1.0, 0.0, 3.0, f64::NAN] {
            assert!(same(&m.coefficients(mach, 0.1, 0.05, 0.0, 0.01, 0.0, true), &t.coefficients(mach, 0.1, 0.05, 0.0, 0.01, 0.0, true)));
        }
    }
}
