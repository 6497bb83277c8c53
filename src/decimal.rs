//! Fixed-precision decimal text of `f64` values, the same characters as `format!("{x:.p}")`,
//! for the trajectory CSV (`mission::Sample::write_csv_row`): the standard formatter's exact
//! rounding costs about as much as a quarter of a mission's stepping for a row every 0.1 s.
//!
//! The value is scaled by 10^p and rounded to an integer, which equals the standard
//! library's result (the exact decimal expansion of `x` rounded half to even) whenever the
//! scaled value is far enough from a rounding boundary for the scaling's rounding error not
//! to matter; values near a boundary, large values and non-finite ones go to the standard
//! formatter. The test compares both on millions of values, the boundaries included.

use std::fmt::Write as _;

/// 10^p for p = 0..=9.
const POW10: [f64; 10] = [1.0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9];

/// Largest scaled magnitude handled by the integer path (below 2^53, so that the scaled
/// value's integer part is exact).
const MAX_SCALED: f64 = 4.0e15;

/// Appends `x` with `decimals` digits after the point (at most 9), as `{:.decimals}` writes it.
pub fn push_fixed(out: &mut String, x: f64, decimals: usize) {
    debug_assert!(decimals < POW10.len());
    let scaled = x.abs() * POW10[decimals];
    // x * 10^p is one correctly rounded product (10^p is exact for p <= 9), and rounding is
    // monotonic: the computed value lies on the same side of a tie k + 1/2 (a double) as the
    // exact one, or on it. So only the ties need the exact formatter; the guard widens that
    // to a few ulps as a margin.
    let floor = scaled.floor();
    let frac = scaled - floor;
    let guard = scaled * 4.0 * f64::EPSILON + 1e-300;
    // (Near an integer the scaled value may fall on either side of it, but both round to it.)
    // `!(scaled < MAX_SCALED)` on purpose: NaN fails the comparison and goes to the standard
    // formatter with the infinities and the large values.
    #[allow(clippy::neg_cmp_op_on_partial_ord)]
    let exact_needed = !(scaled < MAX_SCALED) || (frac - 0.5).abs() <= guard;
    if exact_needed {
        let _ = write!(out, "{x:.decimals$}");
        return;
    }
    let n = if frac > 0.5 { floor as u64 + 1 } else { floor as u64 };
    if x.is_sign_negative() {
        out.push('-');
    }
    let unit = 10u64.pow(decimals as u32);
    let (int_part, frac_part) = (n / unit, n % unit);
    push_u64(out, int_part);
    if decimals > 0 {
        out.push('.');
        let mut digits = [b'0'; 9];
        let mut f = frac_part;
        for d in digits[..decimals].iter_mut().rev() {
            *d = b'0' + (f % 10) as u8;
            f /= 10;
        }
        out.push_str(std::str::from_utf8(&digits[..decimals]).expect("ASCII digits"));
    }
}

/// Appends the decimal digits of `n`.
fn push_u64(out: &mut String, mut n: u64) {
    let mut digits = [0u8; 20];
    let mut i = digits.len();
    loop {
        i -= 1;
        digits[i] = b'0' + (n % 10) as u8;
        n /= 10;
        if n == 0 {
            break;
        }
    }
    out.push_str(std::str::from_utf8(&digits[i..]).expect("ASCII digits"));
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_rng::Rng;

    fn check(x: f64, p: usize) {
        let mut ours = String::new();
        push_fixed(&mut ours, x, p);
        let std = format!("{x:.p$}");
        assert_eq!(ours, std, "x = {x:e} ({:#x}), {p} decimals", x.to_bits());
    }

    #[test]
    fn equals_the_standard_formatter_on_random_values_of_every_magnitude() {
        let mut r = Rng(0x9e37_79b9_7f4a_7c15);
        for _ in 0..2_000_000 {
            let exponent = (r.unit() * 40.0 - 20.0).round() as i32;
            let x = (r.unit() * 2.0 - 1.0) * 10f64.powi(exponent);
            check(x, (r.next_u64() % 10) as usize);
        }
    }

    #[test]
    fn equals_the_standard_formatter_at_and_next_to_rounding_boundaries() {
        let mut r = Rng(42);
        for _ in 0..300_000 {
            let p = (r.next_u64() % 8) as usize;
            // k + 1/2 in units of the last digit, and its neighbours a few ulps away.
            let k = (r.next_u64() % 10_000_000) as f64;
            let x = (k + 0.5) / POW10[p];
            let mut y = x;
            for _ in 0..4 {
                y = f64::from_bits(y.to_bits() - 1);
            }
            for _ in 0..9 {
                check(y, p);
                check(-y, p);
                y = f64::from_bits(y.to_bits() + 1);
            }
        }
    }

    #[test]
    fn equals_the_standard_formatter_on_special_values() {
        for x in [
            0.0,
            -0.0,
            1e-300,
            -1e-300,
            0.5,
            1.5,
            2.5,
            -0.5,
            0.05,
            0.15,
            0.25,
            0.35,
            9.9995,
            99.5,
            1e12,
            -1e12,
            4e15,
            9.5e15,
            1e16,
            1e300,
            f64::MAX,
            f64::MIN_POSITIVE,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            650.88,
            6_871_000.123_456_7,
        ] {
            for p in 0..10 {
                check(x, p);
            }
        }
    }
}
