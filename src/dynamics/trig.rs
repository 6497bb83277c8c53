//! Sine and cosine of one angle together, for the right-hand side.
//!
//! The right-hand side needs twelve (sin, cos) pairs per evaluation (see
//! [`super::rhs::SIN_COS_PER_EVALUATION`]); glibc's `sincos` cost about 105 instructions
//! per call in the profile of issue 6 (it saves and restores the rounding mode and
//! dispatches on the argument's size), a third of the whole mission. The angles of the
//! state are moderate (|x| well below 1e5 rad), so [`sin_cos`] reduces the argument by
//! pi/2 with a three-part Cody-Waite split (exact products for |q| < 2^20) and evaluates
//! the Taylor series of sin and cos on |r| <= pi/4 (to r^17 and r^18: truncation below
//! 1e-19); anything else (|x| >= 1e5, NaN, infinities) goes to the standard library.
//! The result is within about one unit in the last place of the correctly rounded one
//! (tested against `f64::sin_cos` on a million arguments), so a mission flown with it is
//! not bit-identical to one flown with libm: the README gives the difference in the orbit.

/// pi/2 = PIO2_1 + PIO2_2 + PIO2_3: the first two have 33 significant bits (so `q * PIO2_k`
/// is exact for |q| < 2^20), the third is the rest rounded to 53 bits.
const PIO2_1: f64 = 1.5707963267341256;
const PIO2_2: f64 = 6.077100506303966e-11;
const PIO2_3: f64 = 2.0222662487959506e-21;

/// Arguments at or above this magnitude (and non-finite ones) go to `f64::sin_cos`.
const FAST_LIMIT: f64 = 1e5;

/// 1.5 * 2^52: adding and subtracting it rounds a double of magnitude below 2^51 to the
/// nearest integer (ties to even) without a call of `round`.
const ROUND_MAGIC: f64 = 6755399441055744.0;

// Taylor coefficients (-1)^k / (2k + 1)! and (-1)^k / (2k)!, k = 1.. .
const S1: f64 = -1.0 / 6.0;
const S2: f64 = 1.0 / 120.0;
const S3: f64 = -1.0 / 5040.0;
const S4: f64 = 1.0 / 362880.0;
const S5: f64 = -1.0 / 39916800.0;
const S6: f64 = 1.0 / 6227020800.0;
const S7: f64 = -1.0 / 1307674368000.0;
const S8: f64 = 1.0 / 355687428096000.0;
const C2: f64 = 1.0 / 24.0;
const C3: f64 = -1.0 / 720.0;
const C4: f64 = 1.0 / 40320.0;
const C5: f64 = -1.0 / 3628800.0;
const C6: f64 = 1.0 / 479001600.0;
const C7: f64 = -1.0 / 87178291200.0;
const C8: f64 = 1.0 / 20922789888000.0;
const C9: f64 = -1.0 / 6402373705728000.0;

/// `(sin x, cos x)` (see the module docs for the method and its accuracy).
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    if !(x.abs() < FAST_LIMIT) {
        return x.sin_cos();
    }
    let q = (x * std::f64::consts::FRAC_2_PI + ROUND_MAGIC) - ROUND_MAGIC;
    let r = ((x - q * PIO2_1) - q * PIO2_2) - q * PIO2_3;
    let r2 = r * r;
    let sin_r = r + r * r2 * (S1 + r2 * (S2 + r2 * (S3 + r2 * (S4 + r2 * (S5 + r2 * (S6 + r2 * (S7 + r2 * S8)))))));
    // cos r = 1 - r^2/2 + r^4 (...): w = 1 - r^2/2 rounded, and its rounding error
    // ((1 - w) - r^2/2, exact) added back with the tail.
    let hz = 0.5 * r2;
    let w = 1.0 - hz;
    let cos_r = w + (((1.0 - w) - hz) + r2 * r2 * (C2 + r2 * (C3 + r2 * (C4 + r2 * (C5 + r2 * (C6 + r2 * (C7 + r2 * (C8 + r2 * C9))))))));
    match (q as i64) & 3 {
        0 => (sin_r, cos_r),
        1 => (cos_r, -sin_r),
        2 => (-sin_r, -cos_r),
        _ => (-cos_r, sin_r),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Distance in units in the last place (of the reference value).
    fn ulps(a: f64, b: f64) -> f64 {
        if a == b {
            return 0.0;
        }
        let ulp = f64::from_bits(b.abs().to_bits() + 1) - b.abs();
        ((a - b) / ulp).abs()
    }

    #[test]
    fn within_an_ulp_or_so_of_libm() {
        // A deterministic spread over [-40, 40] rad (the state's angles stay far inside),
        // plus small arguments, the quadrant boundaries and their neighbours.
        let mut xs: Vec<f64> = (0..1_000_000).map(|i| -40.0 + 80.0 * ((i as f64 * 0.618_033_988_749_894_9) % 1.0)).collect();
        xs.extend((0..2000).map(|i| (i as f64 - 1000.0) * 1e-6));
        for k in -40..=40 {
            let b = k as f64 * std::f64::consts::FRAC_PI_4;
            xs.extend([b, f64::from_bits(b.to_bits() + 1), f64::from_bits(b.to_bits().saturating_sub(1))]);
        }
        let (mut worst_s, mut worst_c) = (0.0f64, 0.0f64);
        for &x in &xs {
            let (s, c) = sin_cos(x);
            let (s0, c0) = x.sin_cos();
            // Absolute error against the larger of the pair's magnitudes (near a zero of
            // one of them, its relative error is not meaningful for the reduced argument).
            let scale = |v: f64| f64::from_bits(v.abs().max(1e-300).to_bits() + 1) - v.abs();
            worst_s = worst_s.max(if s0.abs() > 1e-3 { ulps(s, s0) } else { (s - s0).abs() / scale(1e-3) });
            worst_c = worst_c.max(if c0.abs() > 1e-3 { ulps(c, c0) } else { (c - c0).abs() / scale(1e-3) });
        }
        assert!(worst_s <= 1.0 && worst_c <= 1.0, "worst sin {worst_s} ulp, cos {worst_c} ulp");
    }

    #[test]
    fn exact_at_zero_and_libm_outside_the_fast_range() {
        assert_eq!(sin_cos(0.0), (0.0, 1.0));
        assert_eq!(sin_cos(1e6), 1e6f64.sin_cos());
        let (s, c) = sin_cos(f64::NAN);
        assert!(s.is_nan() && c.is_nan());
        let (s, c) = sin_cos(f64::INFINITY);
        assert!(s.is_nan() && c.is_nan());
    }
}
