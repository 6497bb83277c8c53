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

use crate::vehicle::aerodynamics::{
    hermite_slope, mach_interval, relation_10, AeroCoefficients, AeroModel, AERO_VECTORS,
};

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
        let vs = model.coefficient_vectors().map(|(_, v)| v);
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
        mach_interval(&self.mach, mach)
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

    /// Relation (10), exactly as [`AeroModel::coefficients`] (same arguments, same result,
    /// the same polynomial: `vehicle::aerodynamics::relation_10`).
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
        relation_10(&self.interpolate_all(mach), alpha_rad, beta_rad, p_hat, q_hat, r_hat, engine_burning)
    }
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
            &mut m.mach,
            &mut m.a1,
            &mut m.a2,
            &mut m.a3,
            &mut m.a4,
            &mut m.a13,
            &mut m.b1,
            &mut m.b2,
            &mut m.b3,
            &mut m.b4,
            &mut m.c1,
            &mut m.c2,
            &mut m.c3,
            &mut m.c5,
            &mut m.d1,
            &mut m.d2,
            &mut m.d3,
            &mut m.d4,
        ] {
            v.truncate(1);
        }
        let t = AeroTables::new(&m);
        for mach in [-1.0, 0.0, 3.0, f64::NAN] {
            assert!(same(
                &m.coefficients(mach, 0.1, 0.05, 0.0, 0.01, 0.0, true),
                &t.coefficients(mach, 0.1, 0.05, 0.0, 0.01, 0.0, true)
            ));
        }
    }
}
