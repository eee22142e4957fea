//! Ground contact laws (SPEC 2.4): the Hunt-Crossley normal force and its damping derived
//! from a coefficient of restitution, and the elasto-plastic (stick-slip anchor) friction;
//! and the ground's geometry ([`Ground`]): slope, step and friction patch.

use serde::{Deserialize, Serialize};

use crate::params::BodyParams;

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

/// Most straight pieces a ground profile has: two rays, the slope's segment between its start
/// and the step, and the riser.
const MAX_PIECES: usize = 4;

/// Where along a [`GroundPiece`]'s line its points lie: `u` from `origin` along `tangent`.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub enum PieceExtent {
    /// The whole line (a ground with no corner).
    #[default]
    Line,
    /// `u ≤ 0`: from the left end of the profile to its first corner.
    LeftRay,
    /// `0 ≤ u ≤ length`.
    Segment(f64),
    /// `u ≥ 0`: from the last corner on.
    RightRay,
}

/// One straight piece of the ground's profile, traversed forward (left to right, up or down
/// a riser), so that the solid lies on its right and `normal` (the tangent turned by +90°)
/// points out of it.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct GroundPiece {
    pub origin: [f64; 2],
    /// Unit tangent, forward along the profile.
    pub tangent: [f64; 2],
    pub extent: PieceExtent,
    /// Surface coordinate (m) of `origin`: distance along the profile, equal to x left of
    /// every corner.
    pub coordinate: f64,
}

impl GroundPiece {
    fn normal(&self) -> [f64; 2] {
        [-self.tangent[1], self.tangent[0]]
    }
}

/// A contact point against the ground ([`Ground::locate`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurfacePoint {
    /// Penetration (m): the distance to the nearest point of the surface, positive inside the
    /// ground, negative above it.
    pub depth: f64,
    /// Unit normal out of the ground at the nearest point (toward a point above the ground,
    /// away from one inside it).
    pub normal: [f64; 2],
    /// Unit tangent, `normal` turned by −90° (forward along the surface).
    pub tangent: [f64; 2],
    /// Surface coordinate of the nearest point (m): where a friction anchor sits.
    pub coordinate: f64,
    /// Coulomb coefficient μ at the point.
    pub friction: f64,
}

/// The ground's geometry, derived from [`BodyParams::ground_height`] and
/// [`BodyParams::ground`] (see [`crate::params::GroundParams`]): the surface height
/// `h(x)` and the profile as straight pieces, so that a point's penetration is its distance to
/// the nearest piece. At the step's upper edge that is the shallower of the way up through the
/// top and the way sideways through the riser, with the normal along it: a toe that reaches the
/// riser is pushed back. Friction anchors live in surface coordinates (distance along the
/// profile), so a point that stays put on a slope keeps its anchor.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Ground {
    /// No slope, no step, no patch: the contact takes the flat ground's own code, whose
    /// trajectories are those from before the geometry existed, bit for bit.
    pub flat: bool,
    height: f64,
    tan_slope: f64,
    slope_x: f64,
    step_x: f64,
    step_height: f64,
    /// `[patch_x0, patch_x1)`, μ there and μ elsewhere.
    patch: [f64; 2],
    patch_friction: f64,
    friction: f64,
    pieces: [GroundPiece; MAX_PIECES],
    count: usize,
}

impl Ground {
    /// The geometry of validated parameters.
    pub fn new(params: &BodyParams) -> Ground {
        let g = &params.ground;
        let mut ground = Ground {
            flat: g.is_flat(),
            height: params.ground_height,
            tan_slope: g.slope.tan(),
            slope_x: g.slope_x,
            step_x: g.step_x,
            step_height: g.step_height,
            patch: [g.patch_x0, g.patch_x1],
            patch_friction: g.patch_friction,
            friction: params.contact.friction,
            pieces: [GroundPiece::default(); MAX_PIECES],
            count: 0,
        };
        // The corners, left to right: the slope's start and both ends of the riser (one
        // x when they coincide). Left of all of them the ground is flat at H.
        let mut corners: Vec<[f64; 2]> = Vec::with_capacity(3);
        let mut breaks: Vec<f64> = Vec::with_capacity(2);
        if g.slope != 0.0 {
            breaks.push(g.slope_x);
        }
        if g.step_height != 0.0 {
            breaks.push(g.step_x);
        }
        breaks.sort_by(f64::total_cmp);
        breaks.dedup();
        for x in breaks {
            let below = ground.height_at(x);
            corners.push([x, below]);
            if g.step_height != 0.0 && x == g.step_x {
                corners.push([x, below + g.step_height]);
            }
        }
        let forward = [1.0, 0.0];
        let Some((&first, &last)) = corners.first().zip(corners.last()) else {
            // No corner (only a patch): one line, whose coordinate is x itself.
            ground.pieces[0] = GroundPiece {
                origin: [0.0, ground.height],
                tangent: forward,
                extent: PieceExtent::Line,
                coordinate: 0.0,
            };
            ground.count = 1;
            return ground;
        };
        let push = |ground: &mut Ground, piece: GroundPiece| {
            ground.pieces[ground.count] = piece;
            ground.count += 1;
        };
        push(&mut ground, GroundPiece { origin: first, tangent: forward, extent: PieceExtent::LeftRay, coordinate: first[0] });
        let mut coordinate = first[0];
        for pair in corners.windows(2) {
            let (a, b) = (pair[0], pair[1]);
            let length = (b[0] - a[0]).hypot(b[1] - a[1]);
            if length > 0.0 {
                let tangent = [(b[0] - a[0]) / length, (b[1] - a[1]) / length];
                push(&mut ground, GroundPiece { origin: a, tangent, extent: PieceExtent::Segment(length), coordinate });
                coordinate += length;
            }
        }
        // Right of the last corner: the slope if there is one (it runs from slope_x on).
        let right = if g.slope != 0.0 { [g.slope.cos(), g.slope.sin()] } else { forward };
        push(&mut ground, GroundPiece { origin: last, tangent: right, extent: PieceExtent::RightRay, coordinate });
        ground
    }

    /// Surface height `h(x)` (m).
    pub fn height_at(&self, x: f64) -> f64 {
        let step = if x > self.step_x { self.step_height } else { 0.0 };
        self.height + self.tan_slope * (x - self.slope_x).max(0.0) + step
    }

    /// Coulomb coefficient at `x`: the patch's inside `[patch_x0, patch_x1)`.
    pub fn friction_at(&self, x: f64) -> f64 {
        if x >= self.patch[0] && x < self.patch[1] {
            self.patch_friction
        } else {
            self.friction
        }
    }

    /// Penetration, normal, tangent and surface coordinate of the point `p` (m): against the
    /// nearest piece of the profile, inside the ground where `p` is below `h(x)`.
    pub fn locate(&self, p: [f64; 2]) -> SurfacePoint {
        // Nearest piece: its distance, the nearest point's parameter, and whether that point is
        // the piece's perpendicular foot (else an end, a corner).
        let mut best = (f64::INFINITY, 0usize, 0.0, true);
        for (index, piece) in self.pieces[..self.count].iter().enumerate() {
            let d = [p[0] - piece.origin[0], p[1] - piece.origin[1]];
            let u = d[0] * piece.tangent[0] + d[1] * piece.tangent[1];
            let (lo, hi) = match piece.extent {
                PieceExtent::Line => (f64::NEG_INFINITY, f64::INFINITY),
                PieceExtent::LeftRay => (f64::NEG_INFINITY, 0.0),
                PieceExtent::Segment(length) => (0.0, length),
                PieceExtent::RightRay => (0.0, f64::INFINITY),
            };
            let clamped = u.max(lo).min(hi);
            let distance = if clamped == u {
                let n = piece.normal();
                (d[0] * n[0] + d[1] * n[1]).abs()
            } else {
                let (ex, ey) = (d[0] - clamped * piece.tangent[0], d[1] - clamped * piece.tangent[1]);
                ex.hypot(ey)
            };
            // A NaN position gives a NaN depth, which the step refuses.
            if distance < best.0 || distance.is_nan() {
                best = (distance, index, clamped, clamped == u);
            }
        }
        let (distance, index, u, foot) = best;
        let piece = &self.pieces[index];
        let inside = p[1] < self.height_at(p[0]);
        let normal = if foot || distance.is_nan() || distance == 0.0 {
            piece.normal()
        } else {
            // From a corner: along the line to it, out of the ground.
            let corner = [piece.origin[0] + u * piece.tangent[0], piece.origin[1] + u * piece.tangent[1]];
            let away = [(p[0] - corner[0]) / distance, (p[1] - corner[1]) / distance];
            if inside {
                [-away[0], -away[1]]
            } else {
                away
            }
        };
        SurfacePoint {
            // A NaN position stays NaN (the step refuses it), as on the flat ground.
            depth: if inside || distance.is_nan() { distance } else { -distance },
            normal,
            tangent: [normal[1], -normal[0]],
            coordinate: piece.coordinate + u,
            friction: self.friction_at(p[0]),
        }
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
