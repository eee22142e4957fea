//! Ground contact laws (SPEC 2.4): the Hunt-Crossley normal force and its damping derived
//! from a coefficient of restitution, and the elasto-plastic (stick-slip anchor) friction.

/// Dimensionless Hunt-Crossley damping `γ = c·v` that makes a point mass striking the ground at
/// speed `v` rebound with restitution `e`, for `F_n = max(0, k·δⁿ·(1 + c·δ̇))` (any exponent n).
///
/// With `u = δⁿ⁺¹/(n+1)` the impact obeys `m·v·dv = −k·δⁿ·(1 + c·v)·dδ`, i.e.
/// `du/dv ∝ −v/(1 + c·v)`, which integrates in closed form over compression (v from v₀ to 0)
/// and restitution (0 to −e·v₀). Equating the two gives, with `γ = c·v₀`,
///
/// `γ − ln(1 + γ) = −γ·e − ln(1 − γ·e)`,
///
/// independent of k, m and n (cf. Gonthier et al. 2004, Multibody Syst. Dyn. 11:209). Its root
/// lies in (0, 1/e) because the clamped force cannot push the point out faster than `1/c`;
/// for small e, γ ≈ 1/e (e = 0.1 gives γ = 9.998). Solved by bisection (≈ 60 iterations of
/// pure arithmetic, microseconds). `e = 1` gives 0 (no damping).
pub fn hunt_crossley_gamma(restitution: f64) -> f64 {
    let e = restitution.clamp(f64::MIN_POSITIVE, 1.0);
    if e >= 1.0 {
        return 0.0;
    }
    // residual(γ) = compression integral − restitution integral: ≈ γ²(1 − e²)/2 > 0 for small
    // γ (too little damping), → −∞ as γ → 1/e.
    let residual = |g: f64| (g - g.ln_1p()) - (-g * e - (-g * e).ln_1p());
    let (mut lo, mut hi) = (0.0_f64, 1.0 / e);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if residual(mid) > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// Hunt-Crossley damping `c` (s/m) for restitution `e` at impact speed `reference_velocity`.
pub fn hunt_crossley_damping(restitution: f64, reference_velocity: f64) -> f64 {
    hunt_crossley_gamma(restitution) / reference_velocity
}

/// Normal force (N) of one contact point: `max(0, k·δ³·(1 + c·δ̇))` for depth `δ > 0`, else 0.
#[inline(always)]
pub fn normal_force(stiffness: f64, damping: f64, depth: f64, depth_rate: f64) -> f64 {
    // Both sides computed, then chosen: a select, not a branch (see `friction_force`).
    let elastic = stiffness * depth * depth * depth;
    let pressed = (elastic * (1.0 + damping * depth_rate)).max(0.0);
    if depth <= 0.0 {
        0.0
    } else {
        pressed
    }
}

/// Friction force (N) of the bristle tying a point at `x` (velocity `vx`) to its `anchor`,
/// limited to `±limit = ±μ·F_n`. The limit is applied as `clamp` does it, by two
/// comparisons, but without `clamp`'s panic on a NaN limit (a diverging state is caught by
/// the step instead) and so without a branch: the dynamics evaluate the four contact points
/// side by side.
#[inline(always)]
pub fn friction_force(
    stiffness: f64,
    damping: f64,
    x: f64,
    vx: f64,
    anchor: f64,
    limit: f64,
) -> f64 {
    let spring = -stiffness * (x - anchor) - damping * vx;
    let spring = if spring < -limit { -limit } else { spring };
    if spring > limit {
        limit
    } else {
        spring
    }
}

/// Slides the `anchor` so that the bristle spring alone does not exceed `limit` (the
/// plastic "return mapping" of the elasto-plastic friction model). With no normal force the
/// limit is 0 and the anchor follows the point, so a new contact starts unstretched.
#[inline(always)]
pub fn slide_anchor(stiffness: f64, x: f64, anchor: f64, limit: f64) -> f64 {
    let stretch = x - anchor;
    // Both sides computed, then chosen (see `friction_force`).
    let slid = if stiffness > 0.0 { x - stretch.signum() * limit / stiffness } else { x };
    if stiffness * stretch.abs() <= limit {
        anchor
    } else {
        slid
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Integrates the dimensionless point-mass impact `s'' = −max(0, s³(1 + γ s'))` and returns
    /// the exit speed: an independent check of the closed form.
    fn simulated_restitution(gamma: f64) -> f64 {
        let f = |s: f64, v: f64| {
            if s > 0.0 {
                -(s * s * s * (1.0 + gamma * v)).max(0.0)
            } else {
                0.0
            }
        };
        let (mut s, mut v, h) = (0.0_f64, 1.0_f64, 1e-4);
        for _ in 0..2_000_000 {
            let (k1s, k1v) = (v, f(s, v));
            let (k2s, k2v) = (v + 0.5 * h * k1v, f(s + 0.5 * h * k1s, v + 0.5 * h * k1v));
            let (k3s, k3v) = (v + 0.5 * h * k2v, f(s + 0.5 * h * k2s, v + 0.5 * h * k2v));
            let (k4s, k4v) = (v + h * k3v, f(s + h * k3s, v + h * k3v));
            s += h / 6.0 * (k1s + 2.0 * k2s + 2.0 * k3s + k4s);
            v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
            if s < 0.0 {
                return -v;
            }
        }
        f64::NAN
    }

    #[test]
    fn closed_form_restitution_matches_simulated_impact() {
        for e in [0.1, 0.3, 0.6, 0.9] {
            let gamma = hunt_crossley_gamma(e);
            let simulated = simulated_restitution(gamma);
            assert!(
                (simulated - e).abs() < 1e-3,
                "e = {e}: γ = {gamma}, simulated {simulated}"
            );
        }
        assert_eq!(hunt_crossley_gamma(1.0), 0.0);
        assert!((hunt_crossley_gamma(0.1) - 9.998).abs() < 0.01);
    }

    #[test]
    fn normal_force_never_pulls_and_is_continuous() {
        assert_eq!(normal_force(5e7, 5.0, -0.01, 1.0), 0.0);
        assert_eq!(normal_force(5e7, 5.0, 0.01, -1.0), 0.0);
        assert!(normal_force(5e7, 5.0, 1e-9, 1.0) < 1e-12);
        assert!((normal_force(5e7, 0.0, 0.01, 0.0) - 50.0).abs() < 1e-9);
    }

    #[test]
    fn anchor_sticks_below_the_limit_and_slides_at_it() {
        assert_eq!(slide_anchor(1e4, 0.001, 0.0, 20.0), 0.0);
        let a = slide_anchor(1e4, 0.01, 0.0, 20.0);
        assert!((1e4 * (0.01 - a) - 20.0).abs() < 1e-9);
        assert_eq!(slide_anchor(1e4, 0.3, 0.0, 0.0), 0.3);
        assert_eq!(friction_force(1e4, 0.0, 0.01, 0.0, 0.0, 20.0), -20.0);
    }
}
