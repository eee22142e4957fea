//! The checks and copies of the get/set hot path, for the short runs a master asks for at
//! every communication step (6 torques, 12 joint states, 12 controller inputs).
//!
//! Each is a handful of values, so a loop's set-up and tail cost as much as its body; and
//! the compiler, left to itself, vectorised these loops eight references wide with a scalar
//! tail of up to seven, and packed pairs of references into 64-bit words. Here they are
//! written with SSE2, which every x86-64 CPU has (no run-time detection): two or four values
//! per instruction, in chunks at fixed places for up to 16 values (the first ones and the
//! last ones, overlapping where the length is not a multiple of the chunk), so that a run
//! of 6 or 12 costs a few straight-line instructions with no loop and no scalar tail. Other
//! architectures use the plain loops, which give the same answers.

/// Whether `vrs` is `vrs[0]`, `vrs[0] + 1`, … (wrapping; true for an empty slice).
#[inline(always)]
pub fn is_consecutive(vrs: &[u32]) -> bool {
    #[cfg(all(target_arch = "x86_64", target_feature = "sse2"))]
    if vrs.len() >= 4 {
        // SAFETY: at least four elements, as the SSE2 version needs.
        return unsafe { sse2::is_consecutive(vrs) };
    }
    is_consecutive_plain(vrs)
}

#[inline(always)]
fn is_consecutive_plain(vrs: &[u32]) -> bool {
    let first = vrs.first().copied().unwrap_or(0);
    vrs.iter().enumerate().fold(true, |ok, (k, &vr)| ok & (vr == first.wrapping_add(k as u32)))
}

/// Whether every value lies in `[lo, hi]` (a NaN does not; true for an empty slice).
#[inline(always)]
pub fn all_in_range(values: &[f64], lo: f64, hi: f64) -> bool {
    #[cfg(all(target_arch = "x86_64", target_feature = "sse2"))]
    if values.len() >= 2 {
        // SAFETY: at least two elements, as the SSE2 version needs.
        return unsafe { sse2::all_in_range(values, lo, hi) };
    }
    all_in_range_plain(values, lo, hi)
}

#[inline(always)]
fn all_in_range_plain(values: &[f64], lo: f64, hi: f64) -> bool {
    values.iter().fold(true, |ok, &value| ok & (value >= lo) & (value <= hi))
}

/// `target.copy_from_slice(source)` for runs of up to 16 values as straight-line SSE2 loads
/// and stores at fixed places (overlapping where the length is odd or not a multiple of the
/// chunk), without the call into `memcpy`, whose size dispatch costs more than such a copy.
/// (A copy loop would not do: the compiler turns it back into a `memcpy` call.) Longer runs,
/// and other architectures, use `copy_from_slice`. Panics if the lengths differ.
#[inline(always)]
pub fn copy(target: &mut [f64], source: &[f64]) {
    assert_eq!(target.len(), source.len(), "runs::copy: lengths differ");
    #[cfg(all(target_arch = "x86_64", target_feature = "sse2"))]
    if (2..=16).contains(&source.len()) {
        // SAFETY: equal lengths in 2..=16 (checked above); a `&mut` and a `&` slice do not
        // overlap.
        unsafe { sse2::copy(target, source) };
        return;
    }
    target.copy_from_slice(source);
}

#[cfg(all(target_arch = "x86_64", target_feature = "sse2"))]
mod sse2 {
    use std::arch::x86_64::*;

    /// # Safety
    /// `vrs.len() >= 4`.
    #[inline(always)]
    pub unsafe fn is_consecutive(vrs: &[u32]) -> bool {
        let n = vrs.len();
        debug_assert!(n >= 4);
        let p = vrs.as_ptr();
        unsafe {
            let first = _mm_set1_epi32(vrs[0] as i32);
            let iota = _mm_add_epi32(first, _mm_setr_epi32(0, 1, 2, 3));
            // The four references from `k` XOR their expected values: zero where they match.
            let wrong = |k: usize| _mm_xor_si128(_mm_loadu_si128(p.add(k).cast()), _mm_add_epi32(iota, _mm_set1_epi32(k as i32)));
            let wrong = if n <= 8 {
                _mm_or_si128(wrong(0), wrong(n - 4))
            } else if n <= 16 {
                _mm_or_si128(_mm_or_si128(wrong(0), wrong(4)), _mm_or_si128(wrong(n - 8), wrong(n - 4)))
            } else {
                let mut all = wrong(n - 4);
                let mut k = 0;
                while k + 4 <= n {
                    all = _mm_or_si128(all, wrong(k));
                    k += 4;
                }
                all
            };
            _mm_movemask_epi8(_mm_cmpeq_epi32(wrong, _mm_setzero_si128())) == 0xffff
        }
    }

    /// # Safety
    /// `target.len() == source.len()`, in `2..=16`; the two do not overlap.
    #[inline(always)]
    pub unsafe fn copy(target: &mut [f64], source: &[f64]) {
        let n = source.len();
        debug_assert!((2..=16).contains(&n) && target.len() == n);
        let (to, from) = (target.as_mut_ptr(), source.as_ptr());
        unsafe {
            // The pairs at `at`, all loaded before any is stored.
            macro_rules! pairs {
                ($($at:expr),*) => {{
                    let loaded = [$(_mm_loadu_pd(from.add($at))),*];
                    for (k, pair) in [$($at),*].into_iter().zip(loaded) {
                        _mm_storeu_pd(to.add(k), pair);
                    }
                }};
            }
            if n <= 4 {
                pairs!(0, n - 2)
            } else if n <= 8 {
                pairs!(0, 2, n - 4, n - 2)
            } else {
                pairs!(0, 2, 4, 6, n - 8, n - 6, n - 4, n - 2)
            }
        }
    }

    /// # Safety
    /// `values.len() >= 2`.
    #[inline(always)]
    pub unsafe fn all_in_range(values: &[f64], lo: f64, hi: f64) -> bool {
        let n = values.len();
        debug_assert!(n >= 2);
        let p = values.as_ptr();
        unsafe {
            let (lo, hi) = (_mm_set1_pd(lo), _mm_set1_pd(hi));
            // The pair from `k`, all ones where inside (ordered comparisons: a NaN is not).
            let inside = |k: usize| {
                let v = _mm_loadu_pd(p.add(k));
                _mm_and_pd(_mm_cmpge_pd(v, lo), _mm_cmple_pd(v, hi))
            };
            let and = |a, b| _mm_and_pd(a, b);
            let ok = if n <= 4 {
                and(inside(0), inside(n - 2))
            } else if n <= 8 {
                and(and(inside(0), inside(2)), and(inside(n - 4), inside(n - 2)))
            } else if n <= 16 {
                let head = and(and(inside(0), inside(2)), and(inside(4), inside(6)));
                let tail = and(and(inside(n - 8), inside(n - 6)), and(inside(n - 4), inside(n - 2)));
                and(head, tail)
            } else {
                let mut all = inside(n - 2);
                let mut k = 0;
                while k + 2 <= n {
                    all = and(all, inside(k));
                    k += 2;
                }
                all
            };
            _mm_movemask_pd(ok) == 0b11
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every length 0..=40 and every position of one wrong reference or one bad value: the
    /// SSE2 versions agree with the plain loops.
    #[test]
    fn vector_checks_agree_with_the_plain_loops() {
        for n in 0..=40usize {
            let run: Vec<u32> = (0..n as u32).map(|k| 7u32.wrapping_add(k)).collect();
            assert!(is_consecutive(&run), "n = {n}");
            let wrapping: Vec<u32> = (0..n as u32).map(|k| (u32::MAX - 2).wrapping_add(k)).collect();
            assert!(is_consecutive(&wrapping), "n = {n}, wrapping");
            for bad in 1..n {
                let mut broken = run.clone();
                broken[bad] ^= 1 << (bad % 32);
                assert_eq!(is_consecutive(&broken), is_consecutive_plain(&broken), "n = {n}, bad at {bad}");
                assert!(!is_consecutive(&broken));
            }
            if n > 4 {
                let mut broken = wrapping.clone();
                broken[n - 1] = broken[n - 1].wrapping_add(1);
                assert!(!is_consecutive(&broken), "n = {n}, wrapping, broken at the end");
            }
            let values: Vec<f64> = (0..n).map(|k| k as f64 - 3.0).collect();
            assert!(all_in_range(&values, -3.0, 40.0), "n = {n}");
            // Both bounds are inside.
            if n > 0 {
                assert!(all_in_range(&values, -3.0, n as f64 - 4.0), "n = {n}, the last value at the upper bound");
            }
            let mut copied = vec![f64::NAN; n + 2];
            copy(&mut copied[1..n + 1], &values);
            assert_eq!(copied[1..n + 1], values[..], "n = {n}");
            assert!(copied[0].is_nan() && copied[n + 1].is_nan(), "n = {n}: wrote outside the target");
            for bad in 0..n {
                for wrong in [f64::NAN, -3.5, 40.5, f64::INFINITY, f64::NEG_INFINITY] {
                    let mut broken = values.clone();
                    broken[bad] = wrong;
                    assert!(!all_in_range(&broken, -3.0, 40.0), "n = {n}, {wrong} at {bad}");
                    assert_eq!(all_in_range(&broken, -3.0, 40.0), all_in_range_plain(&broken, -3.0, 40.0));
                }
            }
        }
    }
}
