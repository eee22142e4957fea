//! Periodic, shape-preserving piecewise cubic Hermite interpolation (the report's "pchip").
//!
//! A [`PeriodicPchip`] is a C1 curve `y(φ)` of period `P` through knots `(φ_j, y_j)` that never
//! overshoots: on every interval between two neighbouring knots it stays within the range of
//! those two knots' values and is monotone. That is what keeps the controller's stiffness and
//! damping curves non-negative whenever their knots are (SPEC 3.2); the report's own
//! implementation lacked it and produced negative stiffness.
//!
//! # Algorithm
//!
//! 1. **Wrap and sort.** Every phase is wrapped into `[0, P)` and the knots are sorted by phase.
//! 2. **Merge near-coincident knots.** A curve cannot take two values at one phase, and two knots
//!    a hair apart would give an arbitrarily steep (in the limit infinite, or NaN) slope. Knots
//!    whose phase gap to their neighbour, measured around the circle (so the gap from the last
//!    knot to `P + φ_first` counts too), is at most `min_gap` are merged into one knot at the mean
//!    phase with the mean value (the least-squares compromise between them). Gaps chain: a run of
//!    knots each closer than `min_gap` to the next becomes one knot. After merging, every gap,
//!    the wrap gap included, exceeds `min_gap`, so every slope is bounded by
//!    `3·(y_max − y_min)/min_gap`. If all knots merge into one, the curve is that constant.
//! 3. **Slopes** (Fritsch & Carlson 1980, with the weighted harmonic mean of Fritsch & Butland
//!    1984 / Brodlie, as in MATLAB's and SciPy's `pchip`). With interval widths `h_k` and secants
//!    `δ_k = (y_{k+1} − y_k)/h_k`, the slope at knot `k` is zero when `δ_{k−1}` and `δ_k` differ
//!    in sign or either is zero (knot `k` is a local extremum or borders a flat interval), and
//!    otherwise
//!    `d_k = (w₁ + w₂) / (w₁/δ_{k−1} + w₂/δ_k)` with `w₁ = 2h_k + h_{k−1}`, `w₂ = h_k + 2h_{k−1}`.
//!    This gives `0 ≤ d_k/δ ≤ 3` for both neighbouring secants, inside Fritsch and Carlson's
//!    square `[0, 3]²` that guarantees a monotone cubic on each interval. The curve is periodic
//!    because the neighbours of the first and last knot are taken across the wrap: knot `n−1`
//!    is followed by knot `0` at phase `φ_0 + P`. The same Hermite polynomial therefore
//!    describes the curve just before and just after `φ = 0`, which makes value and slope
//!    continuous there.
//! 4. **Coefficients.** Each interval stores `y_k`, `d_k` and the two higher cubic
//!    coefficients once, so evaluation is a wrap, a short search and two Horner polynomials.
//!
//! Evaluation finally clamps the value into the interval's two knot values. Mathematically
//! the cubic already lies there; the clamp only removes rounding residue of about one ulp, so
//! that non-negative knots give a curve that is non-negative to the last bit.

use serde::{Deserialize, Serialize};

/// Why a curve could not be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PchipError {
    /// No knots at all.
    #[error("a periodic pchip curve needs at least one knot")]
    NoKnots,
    /// The period must be finite and positive.
    #[error("period must be finite and positive, got {0}")]
    InvalidPeriod(f64),
    /// The merge tolerance must be finite, non-negative and below the period.
    #[error("minimum knot gap must be finite, ≥ 0 and smaller than the period, got {0}")]
    InvalidMinGap(f64),
    /// A knot phase or value is NaN or infinite.
    #[error("knot {index} is not finite (phase {phase}, value {value})")]
    NonFiniteKnot {
        index: usize,
        phase: f64,
        value: f64,
    },
}

/// One window of a curve as numbers (see [`PeriodicPchip::window`]).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WindowCoefficients {
    pub from: f64,
    pub end: f64,
    pub origin: f64,
    pub value: f64,
    pub slope: f64,
    pub c2: f64,
    pub c3: f64,
    pub lower: f64,
    pub upper: f64,
}

/// One interval `[phase, phase + width]` of the curve: `y(phase + t) = value + t·(slope + t·(c2 + t·c3))`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
struct Segment {
    /// Phase of the interval's left knot, in `[0, P)`.
    phase: f64,
    /// Interval width (the last interval reaches across the wrap to `P + φ_0`).
    width: f64,
    /// Value at the left knot.
    value: f64,
    /// Slope dy/dφ at the left knot.
    slope: f64,
    /// Quadratic coefficient.
    c2: f64,
    /// Cubic coefficient.
    c3: f64,
    /// Smaller of the two knot values bounding the interval (for the rounding clamp).
    lower: f64,
    /// Larger of the two knot values bounding the interval.
    upper: f64,
}

impl Segment {
    /// The cubic and its derivative at offset `t` into the interval, before the rounding clamp.
    #[inline]
    fn raw(&self, t: f64) -> (f64, f64) {
        let value = self.value + t * (self.slope + t * (self.c2 + t * self.c3));
        let derivative = self.slope + t * (2.0 * self.c2 + 3.0 * t * self.c3);
        (value, derivative)
    }

    /// [`Self::raw`] with the value clamped into the interval's knot range (see the module
    /// documentation).
    #[inline(always)]
    fn evaluate(&self, t: f64) -> (f64, f64) {
        let (value, derivative) = self.raw(t);
        (value.clamp(self.lower, self.upper), derivative)
    }
}

/// A periodic monotone piecewise cubic Hermite curve, coefficients precomputed.
///
/// Read back from a serialized state (an FMU state) through [`PchipFields`]: the segments
/// are checked and the windows rebuilt from them, so that an edited state cannot make a
/// lookup index past the windows or a clamp panic.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "PchipFields")]
pub struct PeriodicPchip {
    period: f64,
    /// Sorted by phase, at least one; `segments[k]` runs from knot `k` to knot `k + 1`
    /// (the last to knot 0 of the next period).
    segments: Vec<Segment>,
    /// The stretches of `[0, P)` a phase is looked up in: `windows[k]` is interval `k` for
    /// `k < n`, and `windows[n]` the part of the last interval before the first knot, past
    /// the wrap. Their indices are the hints of [`Self::value_and_derivative_near`].
    windows: Vec<Window>,
}

/// A stretch `from ≤ x < end` of wrapped phases that interval `cubic` covers, at offset
/// `x − origin` into it. The window holds its own copy of the interval, so that an
/// evaluation reads one place.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
struct Window {
    from: f64,
    end: f64,
    /// The interval's left knot phase, one period lower for the stretch past the wrap.
    origin: f64,
    cubic: Segment,
}

/// The fields of a serialized [`PeriodicPchip`]; its windows are rebuilt, not read.
#[derive(Deserialize)]
struct PchipFields {
    period: f64,
    segments: Vec<Segment>,
}

impl TryFrom<PchipFields> for PeriodicPchip {
    type Error = String;

    /// Checks what every evaluation relies on: a finite positive period, at least one
    /// segment, finite coefficients, knot phases rising in `[0, P)`, and clamp bounds in order.
    fn try_from(f: PchipFields) -> Result<Self, String> {
        if !(f.period.is_finite() && f.period > 0.0) {
            return Err(format!("curve period {} is not finite and positive", f.period));
        }
        if f.segments.is_empty() {
            return Err("a curve needs at least one segment".into());
        }
        for (k, s) in f.segments.iter().enumerate() {
            let numbers = [s.phase, s.width, s.value, s.slope, s.c2, s.c3, s.lower, s.upper];
            if !numbers.iter().all(|x| x.is_finite()) {
                return Err(format!("curve segment {k} has a value that is not finite"));
            }
            if !(0.0..f.period).contains(&s.phase) || (k > 0 && s.phase <= f.segments[k - 1].phase) {
                return Err(format!("curve segment {k}: phase {} is not rising in [0, {})", s.phase, f.period));
            }
            if s.lower > s.upper {
                return Err(format!("curve segment {k}: clamp bounds {} > {}", s.lower, s.upper));
            }
        }
        let windows = build_windows(&f.segments, f.period);
        Ok(PeriodicPchip { period: f.period, segments: f.segments, windows })
    }
}

/// The windows of `segments` (see [`PeriodicPchip::windows`]).
fn build_windows(segments: &[Segment], period: f64) -> Vec<Window> {
    let n = segments.len();
    let mut windows: Vec<Window> = (0..n)
        .map(|k| Window {
            from: segments[k].phase,
            end: if k + 1 < n {
                segments[k + 1].phase
            } else {
                period
            },
            origin: segments[k].phase,
            cubic: segments[k],
        })
        .collect();
    windows.push(Window {
        from: 0.0,
        end: segments[0].phase,
        origin: segments[n - 1].phase - period,
        cubic: segments[n - 1],
    });
    windows
}

/// Wraps `x` into `[0, period)`, also when rounding of a tiny negative `x` would give `period`.
#[inline]
pub fn wrap_phase(x: f64, period: f64) -> f64 {
    if (0.0..period).contains(&x) {
        // The common case in the hot loop: already wrapped, skip the costly `fmod`.
        return x;
    }
    // Within one period of the range (a phase difference, a phase that just crossed the
    // period): what `rem_euclid` computes, without its `fmod`. For x in (−P, 0) the remainder
    // is x itself and `rem_euclid` adds P; for x in [P, 2P) the remainder x − P is exact
    // (Sterbenz), so the subtraction gives it bit for bit. x = −P is left to `rem_euclid`,
    // which gives −0.
    if x < 0.0 && x > -period {
        let wrapped = x + period;
        return if wrapped >= period { 0.0 } else { wrapped };
    }
    if x >= period && x < 2.0 * period {
        return x - period;
    }
    let wrapped = x.rem_euclid(period);
    if wrapped >= period {
        0.0
    } else {
        wrapped
    }
}

impl PeriodicPchip {
    /// Builds the curve through `knots` (phase, value) of period `period`, merging knots closer
    /// than `min_gap` (see the module documentation). Phases may lie outside `[0, period)`.
    pub fn new(knots: &[(f64, f64)], period: f64, min_gap: f64) -> Result<Self, PchipError> {
        if !(period.is_finite() && period > 0.0) {
            return Err(PchipError::InvalidPeriod(period));
        }
        if !(min_gap.is_finite() && min_gap >= 0.0 && min_gap < period) {
            return Err(PchipError::InvalidMinGap(min_gap));
        }
        if knots.is_empty() {
            return Err(PchipError::NoKnots);
        }
        if let Some((index, &(phase, value))) = knots
            .iter()
            .enumerate()
            .find(|(_, (p, v))| !(p.is_finite() && v.is_finite()))
        {
            return Err(PchipError::NonFiniteKnot {
                index,
                phase,
                value,
            });
        }

        let mut sorted: Vec<(f64, f64)> = knots
            .iter()
            .map(|&(p, v)| (wrap_phase(p, period), v))
            .collect();
        sorted.sort_by(|a, b| a.0.total_cmp(&b.0));
        let merged = merge_close_knots(&sorted, period, min_gap);
        let segments = build_segments(&merged, period);
        Ok(Self {
            period,
            windows: build_windows(&segments, period),
            segments,
        })
    }

    /// The period `P` of the curve.
    pub fn period(&self) -> f64 {
        self.period
    }

    /// The knots actually interpolated, after wrapping, sorting and merging: (phase in `[0, P)`, value).
    pub fn knots(&self) -> impl Iterator<Item = (f64, f64)> + '_ {
        self.segments.iter().map(|s| (s.phase, s.value))
    }

    /// The slope dy/dφ the curve takes at each of [`Self::knots`].
    pub fn knot_slopes(&self) -> impl Iterator<Item = f64> + '_ {
        self.segments.iter().map(|s| s.slope)
    }

    /// Smallest and largest knot value: the curve never leaves this range.
    pub fn value_range(&self) -> (f64, f64) {
        self.segments
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), s| {
                (lo.min(s.value), hi.max(s.value))
            })
    }

    /// Finds the window holding `phase` (any real number): its index and the offset into
    /// its interval.
    #[inline]
    fn locate(&self, phase: f64) -> (usize, f64) {
        let x = wrap_phase(phase, self.period);
        let last = self.segments.len() - 1;
        if x < self.segments[0].phase {
            // Before the first knot: the last interval, reaching across the wrap.
            let window = last + 1;
            return (window, x - self.windows[window].origin);
        }
        // Knot counts are small (4 in the controller): a linear scan beats a binary search.
        let mut k = 0;
        while k < last && self.segments[k + 1].phase <= x {
            k += 1;
        }
        (k, x - self.segments[k].phase)
    }

    /// The index of the window holding `phase` (any real number): the window
    /// [`Self::value_and_derivative_near`] moves its hint to, for a caller that keeps that
    /// window's coefficients ([`Self::window`]) and evaluates them itself.
    #[inline]
    pub fn window_at(&self, phase: f64) -> usize {
        self.locate(phase).0
    }

    /// Value `y(φ)` at any phase (wrapped into the period).
    #[inline]
    pub fn value(&self, phase: f64) -> f64 {
        self.value_and_derivative(phase).0
    }

    /// Value `y(φ)` and phase derivative `dy/dφ` at any phase.
    #[inline]
    pub fn value_and_derivative(&self, phase: f64) -> (f64, f64) {
        let (window, t) = self.locate(phase);
        self.windows[window].cubic.evaluate(t)
    }

    /// The window `hint` (see [`Self::value_and_derivative_near`]) as plain numbers, for
    /// callers that evaluate many curves in one vectorised loop: within `from ≤ φ < end`,
    /// with `t = φ − origin`, the curve is
    /// `clamp(value + t·(slope + t·(c2 + t·c3)), lower, upper)` and its derivative
    /// `slope + t·(2·c2 + 3·t·c3)`, exactly what [`Self::value_and_derivative_near`] computes.
    pub fn window(&self, hint: usize) -> Option<WindowCoefficients> {
        self.windows.get(hint).map(|w| WindowCoefficients {
            from: w.from,
            end: w.end,
            origin: w.origin,
            value: w.cubic.value,
            slope: w.cubic.slope,
            c2: w.cubic.c2,
            c3: w.cubic.c3,
            lower: w.cubic.lower,
            upper: w.cubic.upper,
        })
    }

    /// As [`Self::value_and_derivative`], bit for bit, but first tries interval `hint` and
    /// leaves in it the interval used: a caller that follows a slowly moving phase (the CPG,
    /// a few mrad per step) then pays two comparisons instead of a search. Any `hint` is
    /// accepted; one out of range just means a search.
    #[inline(always)]
    pub fn value_and_derivative_near(&self, phase: f64, hint: &mut usize) -> (f64, f64) {
        if let Some(window) = self.windows.get(*hint) {
            // Also rejects phases outside [0, P), which the search wraps.
            if window.from <= phase && phase < window.end {
                return window.cubic.evaluate(phase - window.origin);
            }
        }
        self.value_and_derivative_relocating(phase, hint)
    }

    /// The rest of [`Self::value_and_derivative_near`], kept out of line: a search.
    #[inline(never)]
    fn value_and_derivative_relocating(&self, phase: f64, hint: &mut usize) -> (f64, f64) {
        let (window, t) = self.locate(phase);
        *hint = window;
        self.windows[window].cubic.evaluate(t)
    }

    /// The cubic without the rounding clamp, so tests can check the interpolant itself.
    #[cfg(test)]
    fn raw_value_and_derivative(&self, phase: f64) -> (f64, f64) {
        let (window, t) = self.locate(phase);
        self.windows[window].cubic.raw(t)
    }
}

/// Merges runs of sorted knots (phases in `[0, P)`) whose circular gaps are at most `min_gap`.
/// Returns sorted knots whose circular gaps are all larger than `min_gap` (so also with
/// `min_gap = 0` exact duplicates are merged and every interval has a positive width).
fn merge_close_knots(sorted: &[(f64, f64)], period: f64, min_gap: f64) -> Vec<(f64, f64)> {
    let n = sorted.len();
    let gap_after = |i: usize| {
        if i + 1 < n {
            sorted[i + 1].0 - sorted[i].0
        } else {
            sorted[0].0 + period - sorted[i].0
        }
    };
    // Walk the circle starting just after a gap wide enough to separate clusters, so that no
    // cluster straddles the start of the walk. Without such a gap all knots chain together
    // around the whole circle and become one constant.
    let Some(boundary) = (0..n).find(|&i| gap_after(i) > min_gap) else {
        let mean_value = sorted.iter().map(|k| k.1).sum::<f64>() / n as f64;
        return vec![(sorted[0].0, mean_value)];
    };
    let start = boundary + 1;
    let mut merged: Vec<(f64, f64)> = Vec::with_capacity(n);
    // Members of the current cluster: (phase unwrapped along the walk, value).
    let mut cluster: Vec<(f64, f64)> = Vec::with_capacity(n);
    for position in start..start + n {
        let i = position % n;
        let (phase, value) = sorted[i];
        if cluster.is_empty() && gap_after(i) > min_gap {
            // A lone knot is kept bit for bit, so the curve is exact at it.
            merged.push((phase, value));
            continue;
        }
        // Knots reached after passing φ = P on this walk lie one period further on.
        let turns = (position / n - start / n) as f64;
        cluster.push((phase + turns * period, value));
        if gap_after(i) > min_gap {
            let count = cluster.len() as f64;
            let mean_phase = cluster.iter().map(|k| k.0).sum::<f64>() / count;
            let mean_value = cluster.iter().map(|k| k.1).sum::<f64>() / count;
            // Rounding of the mean must not move it outside its cluster.
            let (first, last) = (cluster[0].0, cluster[cluster.len() - 1].0);
            merged.push((
                wrap_phase(mean_phase.clamp(first, last), period),
                mean_value,
            ));
            cluster.clear();
        }
    }
    merged.sort_by(|a, b| a.0.total_cmp(&b.0));
    merged
}

/// Slopes and cubic coefficients of the periodic curve through `knots` (sorted, gaps > 0).
fn build_segments(knots: &[(f64, f64)], period: f64) -> Vec<Segment> {
    let n = knots.len();
    if n == 1 {
        let value = knots[0].1;
        return vec![Segment {
            phase: knots[0].0,
            width: period,
            value,
            slope: 0.0,
            c2: 0.0,
            c3: 0.0,
            lower: value,
            upper: value,
        }];
    }
    let width: Vec<f64> = (0..n)
        .map(|k| {
            if k + 1 < n {
                knots[k + 1].0 - knots[k].0
            } else {
                knots[0].0 + period - knots[k].0
            }
        })
        .collect();
    let secant: Vec<f64> = (0..n)
        .map(|k| (knots[(k + 1) % n].1 - knots[k].1) / width[k])
        .collect();
    let slope: Vec<f64> = (0..n)
        .map(|k| {
            let before = (k + n - 1) % n;
            let (d_left, d_right) = (secant[before], secant[k]);
            if d_left * d_right <= 0.0 {
                // Local extremum or a flat neighbour: a zero slope keeps both intervals monotone.
                0.0
            } else {
                let (h_left, h_right) = (width[before], width[k]);
                let w1 = 2.0 * h_right + h_left;
                let w2 = h_right + 2.0 * h_left;
                (w1 + w2) / (w1 / d_left + w2 / d_right)
            }
        })
        .collect();
    (0..n)
        .map(|k| {
            let next = (k + 1) % n;
            let (h, delta) = (width[k], secant[k]);
            let (d0, d1) = (slope[k], slope[next]);
            let (y0, y1) = (knots[k].1, knots[next].1);
            Segment {
                phase: knots[k].0,
                width: h,
                value: y0,
                slope: d0,
                c2: (3.0 * delta - 2.0 * d0 - d1) / h,
                c3: (d0 + d1 - 2.0 * delta) / (h * h),
                lower: y0.min(y1),
                upper: y0.max(y1),
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;
    use std::f64::consts::{PI, TAU};

    const P: f64 = TAU;

    fn curve(knots: &[(f64, f64)]) -> PeriodicPchip {
        PeriodicPchip::new(knots, P, 1e-3).unwrap()
    }

    /// `rem_euclid` with the tiny-negative rule: what `wrap_phase` computed before its fast
    /// paths for one period either side of the range.
    fn wrap_by_rem_euclid(x: f64, period: f64) -> f64 {
        let wrapped = x.rem_euclid(period);
        if wrapped >= period {
            0.0
        } else {
            wrapped
        }
    }

    #[test]
    fn wrapping_within_a_period_of_the_range_is_rem_euclid_bit_for_bit() {
        let tiny = f64::MIN_POSITIVE * f64::EPSILON;
        let edges = [0.0, -0.0, tiny, -tiny, -1e-17, P, -P, 2.0 * P, -2.0 * P, P * (1.0 - f64::EPSILON), 3.0 * P];
        let edges = edges.into_iter().flat_map(|x| [x, x.next_up(), x.next_down()]);
        for period in [P, 1.0, 0.3] {
            for x in edges.clone().chain((-4000..4000).map(|k| k as f64 * 1.37e-3 * period)) {
                let (fast, slow) = (wrap_phase(x, period), wrap_by_rem_euclid(x, period));
                assert_eq!(fast.to_bits(), slow.to_bits(), "x = {x:e}, period {period}");
                assert!((0.0..period).contains(&fast), "x = {x:e}");
            }
        }
    }

    proptest! {
        #[test]
        fn wrapping_any_phase_is_rem_euclid_bit_for_bit(x in -20.0..20.0f64) {
            prop_assert_eq!(wrap_phase(x, P).to_bits(), wrap_by_rem_euclid(x, P).to_bits());
        }
    }

    /// A curve read back from JSON is the curve; one whose segments were edited into what
    /// an evaluation cannot run on is refused, and its windows are rebuilt, not read.
    #[test]
    fn curves_read_back_checked_with_their_windows_rebuilt() {
        let c = curve(&[(0.3, 0.2), (1.8, -0.4), (3.5, 0.6), (5.0, 0.1)]);
        let json = serde_json::to_value(&c).unwrap();
        assert_eq!(serde_json::from_value::<PeriodicPchip>(json.clone()).unwrap(), c);
        let read = |edit: &dyn Fn(&mut serde_json::Value)| {
            let mut edited = json.clone();
            edit(&mut edited);
            serde_json::from_value::<PeriodicPchip>(edited)
        };
        let without_windows = read(&|v| {
            v.as_object_mut().unwrap().remove("windows");
        });
        assert_eq!(without_windows.unwrap(), c);
        for (what, edit) in [
            ("no segment", &(|v: &mut serde_json::Value| v["segments"] = serde_json::json!([]))
                as &dyn Fn(&mut serde_json::Value)),
            ("clamp bounds", &|v| v["segments"][1]["lower"] = 9.0.into()),
            ("not rising", &|v| v["segments"][2]["phase"] = 0.1.into()),
            ("period", &|v| v["period"] = 0.0.into()),
        ] {
            let error = read(edit).unwrap_err().to_string();
            let expected = match what {
                "no segment" => "at least one segment",
                "clamp bounds" => "clamp bounds",
                "not rising" => "is not rising",
                _ => "period",
            };
            assert!(error.contains(expected), "{what}: {error}");
        }
    }

    #[test]
    fn alternating_knots_are_extrema_with_zero_slope() {
        let c = curve(&[(0.0, 0.0), (0.5 * PI, 1.0), (PI, 0.0), (1.5 * PI, 1.0)]);
        assert!(c.knot_slopes().all(|d| d == 0.0));
        // Symmetric cubic between two extrema: the midpoint is the mean.
        assert!((c.value(0.25 * PI) - 0.5).abs() < 1e-15);
        assert!((c.value(-0.25 * PI) - 0.5).abs() < 1e-15);
    }

    #[test]
    fn slope_is_the_weighted_harmonic_mean_of_the_neighbouring_secants() {
        // Knots 0 → 1 → 3 at phases 0, 1, 1.5 then back down to 0 across the wrap.
        let c = curve(&[(0.0, 0.0), (1.0, 1.0), (1.5, 3.0)]);
        let slopes: Vec<f64> = c.knot_slopes().collect();
        let (h0, h1) = (1.0, 0.5);
        let (d0, d1) = (1.0, 4.0);
        let (w1, w2) = (2.0 * h1 + h0, h1 + 2.0 * h0);
        assert!((slopes[1] - (w1 + w2) / (w1 / d0 + w2 / d1)).abs() < 1e-15);
        // Knots 0 and 2 are the minimum and maximum of the cycle.
        assert_eq!(slopes[0], 0.0);
        assert_eq!(slopes[2], 0.0);
    }

    #[test]
    fn constant_knots_give_a_constant_curve() {
        let c = curve(&[(0.1, 7.5), (2.0, 7.5), (4.0, 7.5), (6.2, 7.5)]);
        for i in 0..100 {
            assert_eq!(c.value_and_derivative(i as f64 * 0.07), (7.5, 0.0));
        }
    }

    #[test]
    fn single_knot_and_fully_chained_knots_are_constants() {
        let one = curve(&[(1.0, 3.0)]);
        assert_eq!(one.value_and_derivative(4.0), (3.0, 0.0));
        // 10 knots each 0.5e-3 apart all chain into one cluster (the wrap gap is large, so
        // this is one cluster, not the whole circle) at their mean value.
        let knots: Vec<(f64, f64)> = (0..10)
            .map(|i| (1.0 + i as f64 * 0.5e-3, i as f64))
            .collect();
        let chained = curve(&knots);
        assert_eq!(chained.knots().count(), 1);
        assert!((chained.value(0.0) - 4.5).abs() < 1e-15);
        // With a tolerance wider than every gap on the circle, everything merges too.
        let spread: Vec<(f64, f64)> = (0..4).map(|i| (i as f64 * 1.5, i as f64)).collect();
        let all = PeriodicPchip::new(&spread, P, 3.0).unwrap();
        assert_eq!(all.knots().count(), 1);
        assert_eq!(all.value(2.0), 1.5);
    }

    #[test]
    fn duplicate_and_wrapped_near_coincident_knots_are_merged_to_their_mean() {
        let c = curve(&[(1.0, 10.0), (1.0, 20.0), (3.0, 0.0)]);
        let knots: Vec<(f64, f64)> = c.knots().collect();
        assert_eq!(knots, vec![(1.0, 15.0), (3.0, 0.0)]);
        // Either side of φ = 0: merged at phase 0 (the mean of −1e-4 and +1e-4).
        let c = curve(&[(P - 1e-4, 2.0), (1e-4, 4.0), (3.0, 0.0)]);
        let knots: Vec<(f64, f64)> = c.knots().collect();
        assert_eq!(knots.len(), 2);
        assert!(
            knots[0].0.abs() < 1e-12 || (P - knots[0].0) < 1e-12,
            "{knots:?}"
        );
        assert_eq!(c.value(knots[0].0), 3.0);
        // Exact duplicates merge even with a zero tolerance: no zero-width interval, no NaN.
        let c = PeriodicPchip::new(&[(2.0, 1.0), (2.0, 3.0), (5.0, 0.0)], P, 0.0).unwrap();
        assert_eq!(c.knots().count(), 2);
        assert!((0..200).all(|i| c.value_and_derivative(i as f64 * 0.0314).0.is_finite()));
    }

    #[test]
    fn invalid_input_is_rejected() {
        assert_eq!(PeriodicPchip::new(&[], P, 1e-3), Err(PchipError::NoKnots));
        assert_eq!(
            PeriodicPchip::new(&[(0.0, 1.0)], 0.0, 1e-3),
            Err(PchipError::InvalidPeriod(0.0))
        );
        assert_eq!(
            PeriodicPchip::new(&[(0.0, 1.0)], P, 7.0),
            Err(PchipError::InvalidMinGap(7.0))
        );
        let err = PeriodicPchip::new(&[(0.0, 1.0), (1.0, f64::NAN)], P, 1e-3).unwrap_err();
        assert!(matches!(err, PchipError::NonFiniteKnot { index: 1, .. }));
        let err = PeriodicPchip::new(&[(f64::INFINITY, 1.0)], P, 1e-3).unwrap_err();
        assert!(matches!(err, PchipError::NonFiniteKnot { index: 0, .. }));
    }

    /// Random knot sets that stress the merging: any phases (also outside [0, P)), exact
    /// duplicates, near-coincident phases down to 1e-15 apart, knots either side of the wrap,
    /// and values that are independent, constant, two-level or small integers (flat runs).
    fn knot_sets() -> impl Strategy<Value = Vec<(f64, f64)>> {
        (2usize..=8)
            .prop_flat_map(|n| {
                let values = prop_oneof![
                    prop::collection::vec(-500.0..500.0f64, n),
                    (-500.0..500.0f64).prop_map(move |v| vec![v; n]),
                    (
                        -500.0..500.0f64,
                        -500.0..500.0f64,
                        prop::collection::vec(any::<bool>(), n)
                    )
                        .prop_map(|(a, b, pick)| pick
                            .into_iter()
                            .map(|p| if p { a } else { b })
                            .collect()),
                    prop::collection::vec((0i32..3).prop_map(f64::from), n),
                ];
                (
                    prop::collection::vec(-P..2.0 * P, n),
                    prop::collection::vec((0usize..8, 0u8..6, -15.0..-1.0f64, any::<bool>()), n),
                    values,
                )
            })
            .prop_map(|(mut phases, edits, values)| {
                let n = phases.len();
                for (j, (source, kind, log_offset, positive)) in edits.into_iter().enumerate() {
                    let offset = 10f64.powf(log_offset) * if positive { 1.0 } else { -1.0 };
                    match kind {
                        2 => phases[j] = phases[source % n],
                        3 => phases[j] = phases[source % n] + offset,
                        4 => {
                            phases[j] = if positive {
                                offset.abs()
                            } else {
                                P - offset.abs()
                            }
                        }
                        _ => {}
                    }
                }
                phases.into_iter().zip(values).collect()
            })
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 10_000, ..ProptestConfig::default() })]

        /// The hinted evaluation the CPG uses agrees bit for bit with the plain one, whatever
        /// the hint and wherever the phase (outside [0, P) too), and leaves a hint that holds.
        #[test]
        fn hinted_evaluation_equals_the_plain_one(
            knots in knot_sets(),
            start in -10.0..20.0f64,
            step in prop_oneof![Just(0.00628), -0.5..0.5f64],
            hint in 0usize..10,
        ) {
            let c = PeriodicPchip::new(&knots, P, 1e-3).unwrap();
            let mut hint = hint;
            for i in 0..40 {
                let phase = start + step * i as f64;
                let hinted = c.value_and_derivative_near(phase, &mut hint);
                let plain = c.value_and_derivative(phase);
                prop_assert_eq!(hinted.0.to_bits(), plain.0.to_bits(), "value at {}", phase);
                prop_assert_eq!(hinted.1.to_bits(), plain.1.to_bits(), "slope at {}", phase);
                prop_assert!(hint < c.windows.len());
            }
        }

        #[test]
        fn periodic_pchip_is_exact_bounded_monotone_and_c1(
            knots in knot_sets(),
            min_gap in prop_oneof![Just(1e-3), Just(1e-6)],
        ) {
            let c = PeriodicPchip::new(&knots, P, min_gap).unwrap();
            let merged: Vec<(f64, f64)> = c.knots().collect();
            let slopes: Vec<f64> = c.knot_slopes().collect();
            let n = merged.len();
            let (input_min, input_max) = knots.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), k| (lo.min(k.1), hi.max(k.1)));
            let value_scale = 1.0 + input_max.abs().max(input_min.abs());

            // Merged knots: sorted in [0, P), separated by more than min_gap (also across the
            // wrap), values within the input range.
            for (k, &(phase, value)) in merged.iter().enumerate() {
                prop_assert!((0.0..P).contains(&phase));
                prop_assert!(value >= input_min - 1e-12 * value_scale && value <= input_max + 1e-12 * value_scale);
                if n > 1 {
                    let next = if k + 1 < n { merged[k + 1].0 } else { merged[0].0 + P };
                    prop_assert!(next - phase > min_gap * (1.0 - 1e-9), "gap {} at {}", next - phase, k);
                }
            }

            // Exact at the knots: at every merged knot, and at every input knot that had no
            // neighbour within min_gap (evaluated at its raw, unwrapped phase).
            for &(phase, value) in &merged {
                prop_assert_eq!(c.value(phase), value);
            }
            let wrapped: Vec<f64> = knots.iter().map(|k| wrap_phase(k.0, P)).collect();
            for (i, &(phase, value)) in knots.iter().enumerate() {
                let lone = wrapped.iter().enumerate().all(|(j, &other)| {
                    let d = (other - wrapped[i]).abs();
                    j == i || d.min(P - d) > min_gap
                });
                if lone {
                    prop_assert_eq!(c.value(phase), value, "input knot {} at {}", i, phase);
                }
            }

            let slope_scale = 1.0 + (0..n).map(|k| {
                let (phase, value) = merged[k];
                let (next_phase, next_value) = if k + 1 < n { merged[k + 1] } else { (merged[0].0 + P, merged[0].1) };
                slopes[k].abs().max(((next_value - value) / (next_phase - phase)).abs())
            }).fold(0.0, f64::max);

            for k in 0..n {
                let (phase, value) = merged[k];
                let (next_phase, next_value) = if k + 1 < n { merged[k + 1] } else { (merged[0].0 + P, merged[0].1) };
                let width = if n == 1 { P } else { next_phase - phase };
                let (lo, hi) = (value.min(next_value), value.max(next_value));
                let direction = (next_value - value).signum();
                let tolerance = 1e-12 * value_scale;

                // No overshoot, monotone, derivative of the right sign, on 64 interior points.
                let mut previous = value;
                for s in 1..64 {
                    let x = phase + width * s as f64 / 64.0;
                    let (raw, raw_slope) = c.raw_value_and_derivative(x);
                    let (public, _) = c.value_and_derivative(x);
                    prop_assert!(raw >= lo - tolerance && raw <= hi + tolerance, "overshoot {} not in [{}, {}]", raw, lo, hi);
                    prop_assert!(public >= lo && public <= hi);
                    if next_value == value {
                        prop_assert_eq!(public, value);
                    } else {
                        prop_assert!((raw - previous) * direction >= -tolerance, "not monotone at {}", x);
                        prop_assert!(raw_slope * direction >= -1e-12 * slope_scale, "slope {} against the data", raw_slope);
                    }
                    previous = raw;
                }

                // C1 at the interval's right end (for the last interval: across φ = 0).
                let seg = &c.segments[k];
                let (end_value, end_slope) = seg.raw(seg.width);
                let next_slope = slopes[(k + 1) % n];
                prop_assert!((end_value - next_value).abs() <= 1e-12 * value_scale, "value jump {}", end_value - next_value);
                prop_assert!((end_slope - next_slope).abs() <= 1e-12 * slope_scale, "slope jump {}", end_slope - next_slope);

                // Derivative against finite differences. The five-point stencil is exact for
                // cubics, so with points inside one interval only rounding remains, and the
                // step can be a sizeable part of the interval.
                let h = 0.05 * width;
                for s in 1..5 {
                    let x = phase + width * s as f64 / 5.0;
                    let v = |offset: f64| c.value(x + offset * h);
                    let fd = (8.0 * (v(1.0) - v(-1.0)) - (v(2.0) - v(-2.0))) / (12.0 * h);
                    let (_, slope) = c.value_and_derivative(x);
                    let fd_tolerance = 1e-7 * (slope_scale + value_scale / width);
                    prop_assert!((fd - slope).abs() <= fd_tolerance, "slope {} vs finite difference {}", slope, fd);
                }
            }

            // Straddling φ = 0 and φ = P directly: continuous value and slope, up to what
            // the (bounded) second derivative changes over the 2e-13 rad between the points.
            let curvature_scale = c.segments.iter().map(|s| 2.0 * s.c2.abs() + 6.0 * s.c3.abs() * s.width).fold(0.0, f64::max);
            for edge in [0.0, P] {
                let (left, left_slope) = c.value_and_derivative(edge - 1e-13);
                let (right, right_slope) = c.value_and_derivative(edge + 1e-13);
                prop_assert!((left - right).abs() <= 1e-12 * (value_scale + slope_scale));
                prop_assert!((left_slope - right_slope).abs() <= 1e-12 * slope_scale + 2e-13 * curvature_scale);
            }
            // Phases that wrap onto the first knot exactly.
            prop_assert_eq!(c.value(P), c.value(0.0));
            prop_assert_eq!(c.value(-1e-300), c.value(0.0));
        }
    }
}
