//! Sines and cosines of the right-hand side's angles, sixteen at a time.
//!
//! One evaluation of [`super::rhs::evaluate`] needs the (sin, cos) pairs of fourteen
//! angles of the state (see [`super::rhs::SIN_COS_PER_EVALUATION`]). One call of glibc's
//! `sincos` costs about 105 instructions (it saves and restores the rounding mode and
//! dispatches on the size of its argument): with libm the pairs were a third of the whole
//! reference mission's instructions (issue 6's profile). All fourteen angles are known at
//! the top of the evaluation, so [`sin_cos_16`] computes them together in one branch-free
//! loop that the compiler turns into SIMD code: four lanes with fused multiply-adds on a
//! CPU with AVX2 and FMA (detected at run time, once), two lanes of plain multiplies and
//! adds with the x86-64 baseline SSE2 (and on other architectures, the compiler's own
//! vectorisation). The two paths round differently in the last bit now and then, so a
//! mission flown on a CPU without FMA is not bit-identical to one flown with it (both are
//! within an ulp of libm; the orbit agrees to the printed digits); on one machine every
//! run is bit-identical. Measured (README Performance, `examples/fly_ab.rs`): the batch
//! costs 55-68 ns against 120-230 ns for the libm calls, and the whole mission 4-11 % less
//! wall time, alternating in one process.
//!
//! Method, per lane: `q = round(x 2/pi)` (by adding and subtracting 1.5 * 2^52, whose low
//! mantissa bits then hold q mod 4), `r = x - q pi/2` with a three-part Cody-Waite split of
//! pi/2 (the first two parts have 33 significant bits, so `q * PIO2_k` is exact for
//! |q| < 2^20), the Taylor series of sin and cos on |r| <= pi/4 (to r^17 and r^18: the
//! truncation is below 1e-19), then the quadrant's swap and signs as bit masks. Arguments
//! of magnitude 8192 rad or more, zeros, NaN and infinities are redone with `f64::sin_cos`
//! (the state's angles stay far below: the longitude winds by 2 pi a revolution). The
//! result is within one unit in the last place of libm's for |x| <= 64 rad and within two
//! up to 8192 rad (tested on a million arguments); it is not bit-identical to libm:
//! README Performance gives what that changes in the reference mission.

/// How many angles one call takes (the right-hand side pads its fourteen with zeros).
pub const LANES: usize = 16;

/// pi/2 = PIO2_1 + PIO2_2 + PIO2_3 (see the module docs).
const PIO2_1: f64 = 1.5707963267341256;
const PIO2_2: f64 = 6.077100506303966e-11;
const PIO2_3: f64 = 2.0222662487959506e-21;

/// Arguments at or above this magnitude (and non-finite ones, and zeros) go to `f64::sin_cos`.
const FAST_LIMIT: f64 = 8192.0;

/// 1.5 * 2^52: adding and subtracting it rounds a double of magnitude below 2^51 to the
/// nearest integer (ties to even); the sum's low mantissa bits are that integer + 2^51.
const ROUND_MAGIC: f64 = 6755399441055744.0;

// Taylor coefficients (-1)^k / (2k + 1)! and (-1)^k / (2k)!.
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

/// `(sin x_i, cos x_i)` for the sixteen `x_i` (see the module docs for the method and its
/// accuracy).
#[inline]
pub fn sin_cos_16(x: &[f64; LANES]) -> ([f64; LANES], [f64; LANES]) {
    #[cfg(target_arch = "x86_64")]
    {
        if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma") {
            // SAFETY: the CPU has AVX2 and FMA (checked just above).
            return unsafe { sin_cos_16_avx2_fma(x) };
        }
    }
    sin_cos_16_portable(x)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn sin_cos_16_avx2_fma(x: &[f64; LANES]) -> ([f64; LANES], [f64; LANES]) {
    sin_cos_lanes::<true>(x)
}

/// The baseline path (no fused multiply-add).
#[inline(never)]
pub fn sin_cos_16_portable(x: &[f64; LANES]) -> ([f64; LANES], [f64; LANES]) {
    sin_cos_lanes::<false>(x)
}

/// `a b + c`, fused (one rounding) when `FMA`.
#[inline(always)]
fn madd<const FMA: bool>(a: f64, b: f64, c: f64) -> f64 {
    if FMA {
        a.mul_add(b, c)
    } else {
        a * b + c
    }
}

#[inline(always)]
fn sin_cos_lanes<const FMA: bool>(x: &[f64; LANES]) -> ([f64; LANES], [f64; LANES]) {
    let mut sin = [0.0; LANES];
    let mut cos = [0.0; LANES];
    let mut all_in_range = true;
    for i in 0..LANES {
        let xi = x[i];
        all_in_range &= xi.abs() < FAST_LIMIT && xi != 0.0;
        let shifted = xi * std::f64::consts::FRAC_2_PI + ROUND_MAGIC;
        let q = shifted - ROUND_MAGIC;
        let quadrant = shifted.to_bits(); // low two bits: q mod 4
        let r = ((xi - q * PIO2_1) - q * PIO2_2) - q * PIO2_3;
        let r2 = r * r;
        let mut p = madd::<FMA>(r2, S8, S7);
        for c in [S6, S5, S4, S3, S2, S1] {
            p = madd::<FMA>(r2, p, c);
        }
        let sin_r = madd::<FMA>(r * r2, p, r);
        // cos r = 1 - r^2/2 + r^4 (...): w = 1 - r^2/2 rounded, and its rounding error
        // ((1 - w) - r^2/2, exact) added back with the tail.
        let hz = 0.5 * r2;
        let w = 1.0 - hz;
        let mut t = madd::<FMA>(r2, C9, C8);
        for c in [C7, C6, C5, C4, C3, C2] {
            t = madd::<FMA>(r2, t, c);
        }
        let cos_r = w + madd::<FMA>(r2 * r2, t, (1.0 - w) - hz);
        // Quadrant q mod 4 = 0: (s, c); 1: (c, -s); 2: (-s, -c); 3: (-c, s).
        let swap = 0u64.wrapping_sub(quadrant & 1);
        let (sb, cb) = (sin_r.to_bits(), cos_r.to_bits());
        let first = (cb & swap) | (sb & !swap);
        let second = (sb & swap) | (cb & !swap);
        let sin_sign = (quadrant & 2) << 62;
        let cos_sign = (quadrant.wrapping_add(1) & 2) << 62;
        sin[i] = f64::from_bits(first ^ sin_sign);
        cos[i] = f64::from_bits(second ^ cos_sign);
    }
    if !all_in_range {
        for i in 0..LANES {
            // (x == 0: the series would give sin(-0) = +0.)
            if !(x[i].abs() < FAST_LIMIT) || x[i] == 0.0 {
                (sin[i], cos[i]) = x[i].sin_cos();
            }
        }
    }
    (sin, cos)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Distance in units in the last place of the reference value `b`.
    fn ulps(a: f64, b: f64) -> f64 {
        if a == b {
            return 0.0;
        }
        let ulp = f64::from_bits(b.abs().to_bits() + 1) - b.abs();
        ((a - b) / ulp).abs()
    }

    /// A deterministic spread over [-limit, limit], small arguments, the quadrant
    /// boundaries up to 40 rad and their neighbours, padded to whole batches.
    fn arguments(limit: f64, n: usize) -> Vec<f64> {
        let mut xs: Vec<f64> = (0..n).map(|i| limit * (2.0 * ((i as f64 * 0.618_033_988_749_894_9) % 1.0) - 1.0)).collect();
        xs.extend((0..2000).map(|i| (i as f64 - 1000.0) * 1e-6));
        for k in -51..=51 {
            let b = k as f64 * std::f64::consts::FRAC_PI_4;
            xs.extend([b, f64::from_bits(b.to_bits() + 1), f64::from_bits(b.to_bits().saturating_sub(1))]);
        }
        while xs.len() % LANES != 0 {
            xs.push(0.5);
        }
        xs
    }

    /// Worst distance from libm in ulps over `xs`, sin and cos (near a zero of either the
    /// error is judged against the ulp of 1e-3: the relative error of a tiny result is not
    /// what the reduction controls).
    fn worst_ulps(xs: &[f64]) -> (f64, f64) {
        let floor = f64::from_bits(1e-3f64.to_bits() + 1) - 1e-3;
        let (mut worst_s, mut worst_c) = (0.0f64, 0.0f64);
        for chunk in xs.chunks_exact(LANES) {
            let x: [f64; LANES] = chunk.try_into().unwrap();
            let (s, c) = sin_cos_16(&x);
            for i in 0..LANES {
                let (s0, c0) = x[i].sin_cos();
                worst_s = worst_s.max(if s0.abs() > 1e-3 { ulps(s[i], s0) } else { (s[i] - s0).abs() / floor });
                worst_c = worst_c.max(if c0.abs() > 1e-3 { ulps(c[i], c0) } else { (c[i] - c0).abs() / floor });
            }
        }
        (worst_s, worst_c)
    }

    #[test]
    fn within_an_ulp_of_libm_for_the_angles_of_a_flight() {
        // |x| <= 64 rad: every angle of the state in flight (the longitude winds by 2 pi a
        // revolution; the others stay within a turn or two).
        let (s, c) = worst_ulps(&arguments(64.0, 1_000_000));
        assert!(s <= 1.0 && c <= 1.0, "worst sin {s} ulp, cos {c} ulp");
    }

    #[test]
    fn within_two_ulps_of_libm_up_to_the_fast_limit() {
        // The reduced argument's last rounding grows relative to it with |q|.
        let (s, c) = worst_ulps(&arguments(FAST_LIMIT, 300_000));
        assert!(s <= 2.0 && c <= 2.0, "worst sin {s} ulp, cos {c} ulp");
    }

    #[test]
    fn portable_path_within_an_ulp_of_libm_too() {
        let floor = f64::from_bits(1e-3f64.to_bits() + 1) - 1e-3;
        let (mut worst_s, mut worst_c) = (0.0f64, 0.0f64);
        for chunk in arguments(64.0, 300_000).chunks_exact(LANES) {
            let x: [f64; LANES] = chunk.try_into().unwrap();
            let (s, c) = sin_cos_16_portable(&x);
            for i in 0..LANES {
                let (s0, c0) = x[i].sin_cos();
                worst_s = worst_s.max(if s0.abs() > 1e-3 { ulps(s[i], s0) } else { (s[i] - s0).abs() / floor });
                worst_c = worst_c.max(if c0.abs() > 1e-3 { ulps(c[i], c0) } else { (c[i] - c0).abs() / floor });
            }
        }
        assert!(worst_s <= 1.0 && worst_c <= 1.0, "worst sin {worst_s} ulp, cos {worst_c} ulp");
    }

    #[test]
    fn exact_at_zero_libm_outside_the_fast_range_nan_for_non_finite() {
        let mut x = [0.0; LANES];
        x[1] = 1e6;
        x[2] = -3e7;
        x[3] = f64::NAN;
        x[4] = f64::INFINITY;
        x[5] = f64::NEG_INFINITY;
        x[6] = -0.0;
        let (s, c) = sin_cos_16(&x);
        assert_eq!((s[0], c[0]), (0.0, 1.0));
        assert_eq!((s[1], c[1]), 1e6f64.sin_cos());
        assert_eq!((s[2], c[2]), (-3e7f64).sin_cos());
        for i in 3..6 {
            assert!(s[i].is_nan() && c[i].is_nan(), "lane {i}");
        }
        assert_eq!(s[6].to_bits(), (-0.0f64).to_bits(), "sin(-0) keeps its sign");
        assert_eq!(c[6], 1.0);
    }
}
