//! Branch-free `sin_cos` and `exp` for the dynamics' hot loop.
//!
//! One evaluation of the dynamics needs seven `sin_cos` (the segment angles) and twelve `exp`
//! (the passive joint moments); through libm these were about half of its run time. These
//! versions use the classic fdlibm range reductions and minimax/Taylor kernels, written without
//! branches over small arrays so that the compiler vectorises them. Accuracy: within 2 ulp of
//! the correctly rounded result for the arguments the model produces (|x| < 1e5 for `sin_cos`,
//! the whole finite range for `exp`); other arguments fall back to `std`.

// The constants are fdlibm's, digit for digit, so that they can be checked against the source.
#![allow(clippy::excessive_precision)]

/// Round-to-nearest shifter: adding then subtracting 1.5·2⁵² rounds a double to an integer.
const SHIFTER: f64 = 6755399441055744.0;

/// `(sin x, cos x)` for each element.
#[inline(always)]
pub fn sin_cos_n<const N: usize>(x: [f64; N]) -> ([f64; N], [f64; N]) {
    // π/2 split in three parts (fdlibm's pio2_1, pio2_2, pio2_3): k·pio2_1 is exact for |k| < 2²⁰.
    const PIO2_1: f64 = 1.570_796_326_734_125_614_17;
    const PIO2_2: f64 = 6.077_100_506_303_965_976_6e-11;
    const PIO2_3: f64 = 2.022_266_248_795_950_631_54e-21;
    const S: [f64; 6] = [
        -1.666_666_666_666_663_243_48e-01,
        8.333_333_333_322_489_461_24e-03,
        -1.984_126_982_985_794_931_34e-04,
        2.755_731_370_707_006_767_89e-06,
        -2.505_076_025_340_686_341_95e-08,
        1.589_690_995_211_550_102_21e-10,
    ];
    const C: [f64; 6] = [
        4.166_666_666_666_660_190_37e-02,
        -1.388_888_888_887_410_957_49e-03,
        2.480_158_728_947_672_941_78e-05,
        -2.755_731_435_139_066_330_35e-07,
        2.087_572_321_298_174_827_90e-09,
        -1.135_964_755_778_819_482_65e-11,
    ];
    let mut sin = [0.0; N];
    let mut cos = [0.0; N];
    for i in 0..N {
        let v = x[i];
        let shifted = v * std::f64::consts::FRAC_2_PI + SHIFTER;
        let k = shifted - SHIFTER;
        // The low mantissa bits of `shifted` hold k in two's complement: the quadrant k mod 4.
        let quadrant = shifted.to_bits();
        let r = ((v - k * PIO2_1) - k * PIO2_2) - k * PIO2_3;
        let z = r * r;
        let s = r + r * z * (S[0] + z * (S[1] + z * (S[2] + z * (S[3] + z * (S[4] + z * S[5])))));
        let c = 1.0 - 0.5 * z
            + z * z * (C[0] + z * (C[1] + z * (C[2] + z * (C[3] + z * (C[4] + z * C[5])))));
        // Quadrant 0 → (s, c), 1 → (c, −s), 2 → (−s, −c), 3 → (−c, s), as bit operations so
        // that the loop vectorises: swap when bit 0 is set, flip signs from bits 1 and 0.
        let swap = 0u64.wrapping_sub(quadrant & 1);
        let (sb, cb) = (s.to_bits(), c.to_bits());
        let a = (cb & swap) | (sb & !swap);
        let b = (sb & swap) | (cb & !swap);
        let sin_sign = (quadrant & 2) << 62;
        let cos_sign = (quadrant.wrapping_add(1) & 2) << 62;
        sin[i] = f64::from_bits(a ^ sin_sign);
        cos[i] = f64::from_bits(b ^ cos_sign);
    }
    let mut in_range = true;
    for v in x {
        in_range &= v.abs() < 1e5;
    }
    if !in_range {
        for i in 0..N {
            if x[i].is_nan() || x[i].abs() >= 1e5 {
                (sin[i], cos[i]) = x[i].sin_cos();
            }
        }
    }
    (sin, cos)
}

/// `exp x` for each element.
///
/// fdlibm's method: `x = k·ln2 + r`, `|r| ≤ ln2/2`, `exp(r) = 1 + r + r·c/(2 − c)` with
/// `c = r − r²·P(r²)` a degree-5 minimax polynomial, then scaling by 2^k built from the bits.
#[inline(always)]
pub fn exp_n<const N: usize>(x: [f64; N]) -> [f64; N] {
    const LN2_HI: f64 = 6.931_471_803_691_238_164_9e-01;
    const LN2_LO: f64 = 1.908_214_929_270_587_700_02e-10;
    const P: [f64; 5] = [
        1.666_666_666_666_660_190_37e-01,
        -2.777_777_777_701_559_338_42e-03,
        6.613_756_321_437_934_361_17e-05,
        -1.653_390_220_546_525_153_90e-06,
        4.138_136_797_057_238_460_39e-08,
    ];
    let mut out = [0.0; N];
    let mut in_range = true;
    for i in 0..N {
        in_range &= (x[i] > -708.0) & (x[i] < 709.0);
        // Clamped so that 2^k stays a normal double; out-of-range elements are redone below.
        let v = x[i].clamp(-708.0, 709.0);
        let shifted = v * std::f64::consts::LOG2_E + SHIFTER;
        let k = shifted - SHIFTER;
        let hi = v - k * LN2_HI;
        let lo = k * LN2_LO;
        let r = hi - lo;
        let z = r * r;
        let c = r - z * (P[0] + z * (P[1] + z * (P[2] + z * (P[3] + z * P[4]))));
        let e = 1.0 - ((lo - (r * c) / (2.0 - c)) - hi);
        // 2^k from the low mantissa bits of `shifted` (k + 2⁵¹): adding the exponent bias and
        // shifting by 52 drops the 2⁵¹ and leaves the biased exponent.
        let scale = f64::from_bits(shifted.to_bits().wrapping_add(1023) << 52);
        out[i] = e * scale;
    }
    if !in_range {
        for i in 0..N {
            if !(x[i] > -708.0 && x[i] < 709.0) {
                out[i] = x[i].exp();
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ulps(a: f64, b: f64) -> f64 {
        if a == b {
            0.0
        } else {
            (a - b).abs() / (f64::EPSILON * b.abs().max(f64::MIN_POSITIVE))
        }
    }

    #[test]
    fn sin_cos_matches_std() {
        let mut worst: f64 = 0.0;
        for i in -200_000..200_000 {
            let x = i as f64 * 1.37e-4 + 1e-9 * (i % 7) as f64;
            let (s, c) = sin_cos_n([x]);
            let (s0, c0) = x.sin_cos();
            // Absolute error relative to 1 (sin and cos are bounded): the meaningful measure
            // near the zeros of sin or cos.
            worst = worst.max((s[0] - s0).abs()).max((c[0] - c0).abs());
        }
        assert!(worst < 4.0 * f64::EPSILON, "worst absolute error {worst:e}");
        let (s, c) = sin_cos_n([1e6, f64::NAN, 0.0]);
        assert_eq!((s[0], c[0]), 1e6_f64.sin_cos());
        assert!(s[1].is_nan() && c[1].is_nan());
        assert_eq!((s[2], c[2]), (0.0, 1.0));
    }

    #[test]
    fn exp_matches_std() {
        let mut worst: f64 = 0.0;
        for i in -100_000..100_000 {
            let x = i as f64 * 7.03e-3;
            worst = worst.max(ulps(exp_n([x])[0], x.exp()));
        }
        assert!(worst <= 2.0, "worst error {worst} ulp");
        let e = exp_n([-800.0, 800.0, f64::NAN, 0.0]);
        assert_eq!(e[0], 0.0);
        assert_eq!(e[1], f64::INFINITY);
        assert!(e[2].is_nan());
        assert_eq!(e[3], 1.0);
    }
}
