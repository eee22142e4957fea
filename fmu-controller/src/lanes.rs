//! Every curve of one leg evaluated at the leg's phase, as a structure of arrays ("lanes"),
//! and the exact flow's update of all of them in one pass.
//!
//! The CPG's exact step moves each leg's phase a little; most steps the phase stays inside
//! the window (the interval between two knots) that every curve found it in last time, so
//! each curve is the same cubic as before and the step is one branch-free loop over the
//! lanes. When the phase leaves a window (it crosses a knot: a few per cent of steps) the
//! leg goes through the per-curve search of [`PeriodicPchip::value_and_derivative_near`]
//! instead ([`CurveLanes::update`]). Both give the same numbers, bit for bit: the loop does
//! the same IEEE operations in the same order as the curve's own evaluation.
//!
//! On x86-64 CPUs with AVX2 the window check and the update run as one function over four
//! lanes per instruction, the last (partial) group of lanes with masked loads and stores
//! ([`avx2::advance_if_inside`]); elsewhere the plain loops of [`advance_lanes`] run. No FMA:
//! a fused multiply-add would round differently from the plain build.

use serde::{Deserialize, Serialize};

use crate::pchip::{PeriodicPchip, WindowCoefficients};

/// One leg's curves at its present phase: value and slope, the window the phase was found
/// in, and a copy of that window's coefficients. All vectors have one entry per curve.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub(crate) struct CurveLanes {
    /// Curve values.
    pub value: Vec<f64>,
    /// Phase derivatives of the curves.
    pub slope: Vec<f64>,
    /// The window of each curve the phase was found in (see
    /// [`PeriodicPchip::value_and_derivative_near`]).
    pub hint: Vec<usize>,
    /// The coefficients of window `hint` of each curve ([`PeriodicPchip::window`]).
    from: Vec<f64>,
    end: Vec<f64>,
    origin: Vec<f64>,
    c0: Vec<f64>,
    c1: Vec<f64>,
    c2: Vec<f64>,
    c3: Vec<f64>,
    lower: Vec<f64>,
    upper: Vec<f64>,
}

impl CurveLanes {
    pub fn new(n: usize) -> Self {
        let zeros = vec![0.0; n];
        CurveLanes {
            value: zeros.clone(),
            slope: zeros.clone(),
            hint: vec![0; n],
            from: zeros.clone(),
            end: zeros.clone(),
            origin: zeros.clone(),
            c0: zeros.clone(),
            c1: zeros.clone(),
            c2: zeros.clone(),
            c3: zeros.clone(),
            lower: zeros.clone(),
            upper: zeros,
        }
    }

    /// Re-evaluates lane `c` (curve `curve`) at `phase`, starting from its last window, and
    /// copies in the coefficients of the window it is found in.
    pub fn update(&mut self, c: usize, curve: &PeriodicPchip, phase: f64) {
        (self.value[c], self.slope[c]) = curve.value_and_derivative_near(phase, &mut self.hint[c]);
        let w: WindowCoefficients = curve.window(self.hint[c]).unwrap_or_default();
        self.from[c] = w.from;
        self.end[c] = w.end;
        self.origin[c] = w.origin;
        self.c0[c] = w.value;
        self.c1[c] = w.slope;
        self.c2[c] = w.c2;
        self.c3[c] = w.c3;
        self.lower[c] = w.lower;
        self.upper[c] = w.upper;
    }

    /// The exact flow's update of every lane, if `phase` lies in every lane's window: each
    /// curve at `phase` as [`PeriodicPchip::value_and_derivative_near`] computes it (same
    /// operations, same order; the clamp written as two selects), and each signal
    /// `y ← curve(φ') + (y − curve(φ))·decay`. Returns false, changing nothing, if the phase
    /// left any window (the caller then updates the lanes one by one).
    ///
    /// `signals` has (at least) one entry per lane.
    #[inline]
    pub fn advance_if_inside(&mut self, phase: f64, signals: &mut [f64], decay: f64) -> bool {
        let n = self.value.len();
        let signals = &mut signals[..n];
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU supports AVX2, checked just above.
            return unsafe { avx2::advance_if_inside(self, phase, signals, decay) };
        }
        if !self.all_inside(phase) {
            return false;
        }
        let l = self;
        advance_lanes(
            phase,
            decay,
            &mut l.value,
            &mut l.slope,
            signals,
            [&l.origin, &l.c0, &l.c1, &l.c2, &l.c3, &l.lower, &l.upper],
        );
        true
    }

    /// Whether `phase` lies in every lane's window.
    #[inline(always)]
    fn all_inside(&self, phase: f64) -> bool {
        let n = self.from.len();
        let (from, end) = (&self.from[..n], &self.end[..n]);
        from.iter().zip(end).fold(true, |inside, (&f, &e)| inside & (f <= phase) & (phase < e))
    }
}

/// The lane update of [`CurveLanes::advance_if_inside`] over slices of one length, written
/// as the plain loop that the AVX2 version must match bit for bit. `window` is
/// `[origin, c0, c1, c2, c3, lower, upper]`.
#[inline(always)]
fn advance_lanes(phase: f64, decay: f64, value: &mut [f64], slope: &mut [f64], signals: &mut [f64], window: [&[f64]; 7]) {
    let n = value.len();
    let [origin, c0, c1, c2, c3, lower, upper] = window.map(|lane| &lane[..n]);
    let (slope, signals) = (&mut slope[..n], &mut signals[..n]);
    for c in 0..n {
        let t = phase - origin[c];
        let raw = c0[c] + t * (c1[c] + t * (c2[c] + t * c3[c]));
        let clamped = if raw < lower[c] { lower[c] } else { raw };
        let clamped = if clamped > upper[c] { upper[c] } else { clamped };
        let offset = signals[c] - value[c];
        value[c] = clamped;
        slope[c] = c1[c] + t * (2.0 * c2[c] + 3.0 * t * c3[c]);
        signals[c] = clamped + offset * decay;
    }
}

#[cfg(target_arch = "x86_64")]
mod avx2 {
    use std::arch::x86_64::*;

    use super::CurveLanes;

    /// [`CurveLanes::advance_if_inside`] with AVX2: lanes in groups of four, the `n % 4` left
    /// at the end with masked loads and stores (which touch nothing past the end).
    ///
    /// # Safety
    /// The CPU supports AVX2; `signals.len()` is the number of lanes.
    #[target_feature(enable = "avx2")]
    pub(super) unsafe fn advance_if_inside(l: &mut CurveLanes, phase: f64, signals: &mut [f64], decay: f64) -> bool {
        let n = l.value.len();
        // Every lane vector has n entries (built so by `CurveLanes::new`); checked once here
        // so that the loads below stay inside them.
        let lanes = [&l.slope, &l.from, &l.end, &l.origin, &l.c0, &l.c1, &l.c2, &l.c3, &l.lower, &l.upper];
        assert!(signals.len() == n && lanes.iter().all(|lane| lane.len() == n), "curve lanes of unequal length");
        let whole = n - n % 4;
        // Lanes 0..n % 4 of the last group.
        let tail = _mm256_cmpgt_epi64(_mm256_set1_epi64x((n % 4) as i64), _mm256_setr_epi64x(0, 1, 2, 3));
        let all = _mm256_castsi256_pd(_mm256_set1_epi64x(-1));
        let phase_v = _mm256_set1_pd(phase);

        // SAFETY (both macros): `k` is a group start below `whole` (four lanes inside the
        // vectors) or `whole` itself under the tail mask.
        macro_rules! load {
            (whole, $lane:expr, $k:expr) => { unsafe { _mm256_loadu_pd($lane.as_ptr().add($k)) } };
            (tail, $lane:expr, $k:expr) => { unsafe { _mm256_maskload_pd($lane.as_ptr().add($k), tail) } };
        }
        macro_rules! store {
            (whole, $lane:expr, $k:expr, $v:expr) => { unsafe { _mm256_storeu_pd($lane.as_mut_ptr().add($k), $v) } };
            (tail, $lane:expr, $k:expr, $v:expr) => { unsafe { _mm256_maskstore_pd($lane.as_mut_ptr().add($k), tail, $v) } };
        }

        // The window check first: all lanes are updated, or none.
        macro_rules! inside {
            ($kind:ident, $k:expr) => {{
                let (from, end) = (load!($kind, l.from, $k), load!($kind, l.end, $k));
                _mm256_and_pd(_mm256_cmp_pd::<_CMP_LE_OQ>(from, phase_v), _mm256_cmp_pd::<_CMP_LT_OQ>(phase_v, end))
            }};
        }
        let mut inside = all;
        let mut k = 0;
        while k < whole {
            inside = _mm256_and_pd(inside, inside!(whole, k));
            k += 4;
        }
        if whole < n {
            // Lanes past the end (masked off, loaded as 0) count as inside.
            let past_end = _mm256_xor_pd(_mm256_castsi256_pd(tail), all);
            inside = _mm256_and_pd(inside, _mm256_or_pd(inside!(tail, whole), past_end));
        }
        if _mm256_movemask_pd(inside) != 0b1111 {
            return false;
        }

        let (two, three, decay_v) = (_mm256_set1_pd(2.0), _mm256_set1_pd(3.0), _mm256_set1_pd(decay));
        macro_rules! advance {
            ($kind:ident, $k:expr) => {{
                let k = $k;
                let t = _mm256_sub_pd(phase_v, load!($kind, l.origin, k));
                let (c0, c1, c2, c3) = (load!($kind, l.c0, k), load!($kind, l.c1, k), load!($kind, l.c2, k), load!($kind, l.c3, k));
                // c0 + t·(c1 + t·(c2 + t·c3)), grouped as the plain loop groups it.
                let raw = _mm256_add_pd(c0, _mm256_mul_pd(t, _mm256_add_pd(c1, _mm256_mul_pd(t, _mm256_add_pd(c2, _mm256_mul_pd(t, c3))))));
                let lower = load!($kind, l.lower, k);
                let clamped = _mm256_blendv_pd(raw, lower, _mm256_cmp_pd::<_CMP_LT_OQ>(raw, lower));
                let upper = load!($kind, l.upper, k);
                let clamped = _mm256_blendv_pd(clamped, upper, _mm256_cmp_pd::<_CMP_GT_OQ>(clamped, upper));
                let offset = _mm256_sub_pd(load!($kind, signals, k), load!($kind, l.value, k));
                store!($kind, l.value, k, clamped);
                // c1 + t·(2·c2 + (3·t)·c3)
                let slope = _mm256_add_pd(c1, _mm256_mul_pd(t, _mm256_add_pd(_mm256_mul_pd(two, c2), _mm256_mul_pd(_mm256_mul_pd(three, t), c3))));
                store!($kind, l.slope, k, slope);
                store!($kind, signals, k, _mm256_add_pd(clamped, _mm256_mul_pd(offset, decay_v)));
            }};
        }
        let mut k = 0;
        while k < whole {
            advance!(whole, k);
            k += 4;
        }
        if whole < n {
            advance!(tail, whole);
        }
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Random lanes of `n` curves (narrow clamp ranges, so that both selects are taken) and
    /// windows around 0.3, some of them left out when `outside` is set.
    fn lanes(n: usize, next: &mut impl FnMut() -> f64, outside: Option<usize>) -> CurveLanes {
        let mut l = CurveLanes::new(n);
        for c in 0..n {
            l.value[c] = next();
            l.slope[c] = next();
            l.origin[c] = next();
            l.c0[c] = next();
            l.c1[c] = next();
            l.c2[c] = next();
            l.c3[c] = next();
            l.lower[c] = -0.05;
            l.upper[c] = 0.05 + next().abs();
            l.from[c] = 0.3 - next().abs();
            l.end[c] = 0.3 + 1e-9 + next().abs();
        }
        if let Some(c) = outside {
            // Each side of the window in turn, and the half-open end exactly.
            match c % 3 {
                0 => l.from[c] = 0.3 + 1e-12,
                1 => l.end[c] = 0.3,
                _ => l.end[c] = 0.2,
            }
        }
        l
    }

    /// The AVX2 and the plain builds give the same bits (no FMA: the same IEEE operations in
    /// the same order), over awkward lane counts, clamped values and every lane that can put
    /// the phase outside its window, including masked tails.
    #[test]
    fn lane_update_is_the_same_on_every_instruction_set() {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            let mut seed = 0x9e37_79b9_7f4a_7c15_u64;
            let mut next = move || {
                seed ^= seed << 13;
                seed ^= seed >> 7;
                seed ^= seed << 17;
                (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
            };
            let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            for n in [0, 1, 2, 3, 4, 5, 7, 8, 9, 13, 18] {
                for outside in std::iter::once(None).chain((0..n).map(Some)) {
                    let base = lanes(n, &mut next, outside);
                    let signals0: Vec<f64> = (0..n).map(|_| next()).collect();
                    let (mut a, mut y_a) = (base.clone(), signals0.clone());
                    // SAFETY: the CPU supports AVX2, checked above.
                    let moved_a = unsafe { avx2::advance_if_inside(&mut a, 0.3, &mut y_a, 0.97) };
                    let (mut b, mut y_b) = (base.clone(), signals0.clone());
                    let moved_b = b.all_inside(0.3);
                    if moved_b {
                        let l = &mut b;
                        advance_lanes(0.3, 0.97, &mut l.value, &mut l.slope, &mut y_b, [&l.origin, &l.c0, &l.c1, &l.c2, &l.c3, &l.lower, &l.upper]);
                    }
                    assert_eq!(moved_a, outside.is_none(), "n = {n}, outside {outside:?}");
                    assert_eq!(moved_a, moved_b, "n = {n}, outside {outside:?}");
                    assert_eq!(bits(&a.value), bits(&b.value), "values, n = {n}");
                    assert_eq!(bits(&a.slope), bits(&b.slope), "slopes, n = {n}");
                    assert_eq!(bits(&y_a), bits(&y_b), "signals, n = {n}");
                    if !moved_a {
                        assert_eq!(a, base, "a refused update changes nothing");
                        assert_eq!(y_a, signals0);
                    }
                }
            }
        }
    }
}
