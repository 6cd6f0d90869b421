//! Hole sections along measured depth (casing and open hole, circular or elliptical) and the
//! gap between a pipe and the wall in a cross-section (docs/physics.md, "Contact with the wall").

use super::{PathPoint, Vec3};
use crate::Error;

/// Cross-section shape of a hole section.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Shape {
    /// A circle.
    Circle {
        /// Radius r_w (m).
        radius: f64,
    },
    /// Semi-axes a ≥ b; the major axis at `orientation` (rad) from the path frame's N1 towards N2.
    Ellipse {
        /// Major semi-axis (m).
        a: f64,
        /// Minor semi-axis (m).
        b: f64,
        /// Angle of the major axis from N1 towards N2 (rad).
        orientation: f64,
    },
}

/// How the nearest wall point of an elliptical section is found (docs/physics.md, "Contact with
/// the wall"). A circle's is exact either way.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum EllipseSearch {
    /// The global minimum of the distance, and the far wall as a second contact ([`Shape::gaps`]).
    #[default]
    Nearest,
    /// The paper's Newton on the angle from atan2 (its Eqs. 21–24), one wall only: it can stop on
    /// a distance maximum and miss the minor-axis wall. For comparison with the paper only.
    Paper,
}

/// Where a gauge section ends ([`Hole::with_gauge`]): the deepest measured depth a scenario has.
const GAUGE_BOTTOM: f64 = 50_000.0;

/// How far two hole sections may overlap (m): round-off in a scenario's depths, not a section.
const OVERLAP_TOLERANCE: f64 = 1e-6;

/// Checks that the section [top, bottom] `lower`, the one with the deeper top, does not overlap
/// `upper` (by more than round-off).
pub fn check_apart(upper: [f64; 2], lower: [f64; 2]) -> Result<(), Error> {
    if lower[0] < upper[1] - OVERLAP_TOLERANCE {
        return Err(Error::Well(format!(
            "hole: sections [{}, {}] and [{}, {}] overlap",
            upper[0], upper[1], lower[0], lower[1]
        )));
    }
    Ok(())
}

/// One hole section between two measured depths.
#[derive(Clone, Debug, PartialEq)]
pub struct HoleSection {
    /// Measured depth of the section's top (m).
    pub top: f64,
    /// Measured depth of the section's bottom (m).
    pub bottom: f64,
    /// The cross-section.
    pub shape: Shape,
}

/// The hole: sections sorted by depth.
#[derive(Clone, Debug, PartialEq)]
pub struct Hole {
    sections: Vec<HoleSection>,
}

impl Hole {
    /// Sections must be non-overlapping; they are sorted by their top.
    pub fn new(mut sections: Vec<HoleSection>) -> Result<Self, Error> {
        sections.sort_by(|a, b| a.top.total_cmp(&b.top));
        for (i, s) in sections.iter().enumerate() {
            if s.bottom.is_nan() || s.bottom <= s.top {
                return Err(Error::Well(format!(
                    "hole[{i}]: bottom {} must be below top {}",
                    s.bottom, s.top
                )));
            }
        }
        for w in sections.windows(2) {
            check_apart([w[0].top, w[0].bottom], [w[1].top, w[1].bottom])?;
        }
        Ok(Hole { sections })
    }

    /// The sections, sorted by depth.
    pub fn sections(&self) -> &[HoleSection] {
        &self.sections
    }

    /// The hole with a gauge section: from `top` down, circular of `radius` (the bit's: the hole
    /// it has just cut and keeps cutting), the sections above clipped at `top`.
    pub fn with_gauge(self, top: f64, radius: f64) -> Result<Self, Error> {
        let mut sections: Vec<HoleSection> = self
            .sections
            .into_iter()
            .filter(|s| s.top < top)
            .map(|s| HoleSection {
                bottom: s.bottom.min(top),
                ..s
            })
            .collect();
        sections.push(HoleSection {
            top,
            bottom: GAUGE_BOTTOM,
            shape: Shape::Circle { radius },
        });
        Hole::new(sections)
    }

    /// The section containing `md` (None above the hole, e.g. in the derrick, or in a gap).
    pub fn section_at(&self, md: f64) -> Option<&HoleSection> {
        let i = self.sections.partition_point(|s| s.bottom < md);
        self.sections.get(i).filter(|s| s.top <= md)
    }
}

/// The gap between a pipe of radius r_p centred at c and the wall, in the section's axes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WallGap {
    /// δ = r_p − (signed distance from c to the wall); positive means contact.
    pub penetration: f64,
    /// Outward unit normal of the wall at the closest point (∂δ/∂c).
    pub normal: [f64; 2],
    /// ρ with ∂n/∂c = ρ t tᵀ, t the wall tangent: κ/(1 − κ d) for wall curvature κ.
    pub curvature_factor: f64,
}

impl Shape {
    /// The gap for a centre offset `c` in the shape's own axes (major axis first).
    #[inline]
    pub fn gap(&self, c: [f64; 2], pipe_radius: f64) -> WallGap {
        match *self {
            Shape::Circle { radius } => {
                let d = norm2(c[0], c[1]);
                let (normal, curvature_factor) = if d > 0.0 {
                    let inv = 1.0 / d;
                    ([c[0] * inv, c[1] * inv], inv)
                } else {
                    ([1.0, 0.0], 0.0)
                };
                WallGap {
                    penetration: pipe_radius + d - radius,
                    normal,
                    curvature_factor,
                }
            }
            Shape::Ellipse { a, b, .. } => {
                let p = closest_point_on_ellipse(a, b, c);
                let inside = (c[0] / a).powi(2) + (c[1] / b).powi(2) <= 1.0;
                ellipse_wall_gap(a, b, c, p, inside, pipe_radius)
            }
        }
    }

    /// The walls the pipe touches: the nearest (always returned, for its gap) and, in an
    /// ellipse, a second local minimum of the distance on the other side of the major axis when
    /// the pipe reaches that wall too. A pipe nearly as wide as the minor axis, centred near
    /// the major axis, presses on both sides: one contact per section would flip between them.
    #[inline]
    pub fn gaps(&self, c: [f64; 2], pipe_radius: f64) -> (WallGap, Option<WallGap>) {
        let first = self.gap(c, pipe_radius);
        let Shape::Ellipse { a, b, .. } = *self else {
            return (first, None);
        };
        // The other half lies outside the inscribed circle |p| = b and beyond the major axis,
        // so no point of it is nearer than the nearest of that region: most calls stop here.
        let (cx, cy) = (c[0].abs(), c[1].abs());
        let nearest_possible = if cx >= b { cy } else { norm2(b - cx, cy) };
        if nearest_possible >= pipe_radius {
            return (first, None);
        }
        let Some([x, y]) = far_side_foot_point(a, b, cx, cy) else {
            return (first, None);
        };
        // The nearest point keeps the signs of c (c_y = 0 counts as above); the far side's y
        // has the other sign.
        let sx = if c[0] < 0.0 { -1.0 } else { 1.0 };
        let sy = if c[1] < 0.0 { 1.0 } else { -1.0 };
        let p = [sx * x, sy * y];
        let d = norm2(p[0] - c[0], p[1] - c[1]);
        if d >= pipe_radius {
            return (first, None);
        }
        (first, Some(ellipse_wall_gap(a, b, c, p, true, pipe_radius)))
    }

    /// The walls the pipe touches as `search` finds them: [`Shape::gaps`], or the paper's one
    /// wall from its Newton iteration ([`paper_closest_point`]).
    #[inline]
    pub fn gaps_by(
        &self,
        search: EllipseSearch,
        c: [f64; 2],
        pipe_radius: f64,
    ) -> (WallGap, Option<WallGap>) {
        match (search, *self) {
            (EllipseSearch::Paper, Shape::Ellipse { a, b, .. }) => {
                let p = paper_closest_point(a, b, c);
                let inside = (c[0] / a).powi(2) + (c[1] / b).powi(2) <= 1.0;
                (ellipse_wall_gap(a, b, c, p, inside, pipe_radius), None)
            }
            _ => self.gaps(c, pipe_radius),
        }
    }

    /// Unit vectors of the shape's axes in the global frame, from the path frame.
    pub fn axes(&self, frame: &PathPoint) -> (Vec3, Vec3) {
        let phi = match *self {
            Shape::Circle { .. } => 0.0,
            Shape::Ellipse { orientation, .. } => orientation,
        };
        let (s, c) = phi.sin_cos();
        (
            frame.normal1 * c + frame.normal2 * s,
            frame.normal2 * c - frame.normal1 * s,
        )
    }
}

/// |(x, y)| without hypot's care for overflow (lengths here are metres), several times cheaper.
fn norm2(x: f64, y: f64) -> f64 {
    (x * x + y * y).sqrt()
}

/// The gap to the ellipse wall at its point p (docs/physics.md, "Contact with the wall"), seen from
/// a pipe centred at c: the distance, the outward normal ∇(x²/a² + y²/b²)/|∇| and the curvature
/// κ = ab/(a²y²/b² + b²x²/a²)^{3/2}.
fn ellipse_wall_gap(a: f64, b: f64, c: [f64; 2], p: [f64; 2], inside: bool, rp: f64) -> WallGap {
    let d = norm2(p[0] - c[0], p[1] - c[1]) * if inside { 1.0 } else { -1.0 };
    let (gx, gy) = (p[0] / (a * a), p[1] / (b * b));
    let g = norm2(gx, gy);
    let q = (a * p[1] / b).powi(2) + (b * p[0] / a).powi(2);
    let kappa = a * b / (q * q.sqrt());
    WallGap {
        penetration: rp - d,
        normal: [gx / g, gy / g],
        curvature_factor: kappa / (1.0 - kappa * d),
    }
}

/// For c = (x, y) with x, y ≥ 0, the local minimum of the distance to the ellipse's lower
/// half, as (x, |y|) of the wall point, or None when there is none inside the half. The foot
/// points of the normals from c are (a² x/(t + a²), b² y/(t + b²)); those below the axis and
/// right of the minor axis have t ∈ (−a², −b²), where F(t) = (ax/(t+a²))² + (by/(t+b²))² − 1
/// is convex with two roots exactly when c lies inside the evolute,
/// (ax)^{2/3} + (by)^{2/3} < (a² − b²)^{2/3}. Walking the half from the vertex (a, 0) the
/// distance first grows (c is above the axis), so the root nearer t = −b² is the minimum.
/// With v = −b² − t it is found by Newton from v = b y, where F ≥ 0: F is convex and
/// decreasing there, so the iterates rise monotonically to the root.
fn far_side_foot_point(a: f64, b: f64, x: f64, y: f64) -> Option<[f64; 2]> {
    let e2 = a * a - b * b;
    let (ax, by) = (a * x, b * y);
    if ax.cbrt().powi(2) + by.cbrt().powi(2) >= e2.cbrt().powi(2) {
        return None;
    }
    if y == 0.0 {
        // On the axis the two foot points are mirror images: t = −b², |y| from the curve.
        let u = ax / e2;
        return Some([a * u, b * (1.0 - u * u).sqrt()]);
    }
    let mut v = by;
    for _ in 0..100 {
        let (s, r) = (ax / (e2 - v), by / v);
        let f = s * s + r * r - 1.0;
        let df = 2.0 * (s * s / (e2 - v) - r * r / v);
        let step = -f / df;
        v += step;
        if step.abs() <= 1e-15 * v {
            break;
        }
    }
    let p = [a * a * x / (e2 - v), b * b * y / v];
    // Put the point back on the curve against round-off near a double root.
    let k = ((p[0] / a).powi(2) + (p[1] / b).powi(2)).sqrt();
    Some([p[0] / k, p[1] / k])
}

/// The paper's wall point (its Eqs. 21–24): Newton on f(φ) = ∂d²/∂φ/2 for the point
/// (a cos φ, b sin φ), from φ0 = atan2(c_y, c_x). It converges to the stationary point of the
/// distance in whose basin φ0 lies, which need not be the minimum (docs/physics.md, "Contact with
/// the wall"). The paper stops at a step below 0.01°; here the iteration goes on to round-off
/// from the same start (the same stationary point) so that the gap's normal is exact for the
/// Jacobian.
pub fn paper_closest_point(a: f64, b: f64, c: [f64; 2]) -> [f64; 2] {
    let mut phi = c[1].atan2(c[0]);
    for _ in 0..100 {
        let (s, co) = phi.sin_cos();
        let f = (b * b - a * a) * s * co + a * c[0] * s - b * c[1] * co;
        let df = (b * b - a * a) * (co * co - s * s) + a * c[0] * co + b * c[1] * s;
        if df == 0.0 {
            break;
        }
        let step = f / df;
        phi -= step;
        if step.abs() < 1e-14 {
            break;
        }
    }
    [a * phi.cos(), b * phi.sin()]
}

/// The point of the ellipse x²/a² + y²/b² = 1 (a ≥ b) nearest to `c` — the global minimum for
/// every c. The paper's Newton iteration on the angle from atan2(y, x) can stall on a distance
/// maximum (docs/physics.md, "Contact with the wall"); here the nearest point is
/// x = (a² c_x/(t + a²), b² c_y/(t + b²)) with t the unique root of
/// F(t) = (a c_x/(t + a²))² + (b c_y/(t + b²))² − 1 on (−b², ∞) for c in the first quadrant
/// (symmetry gives the others), found by safeguarded Newton.
pub fn closest_point_on_ellipse(a: f64, b: f64, c: [f64; 2]) -> [f64; 2] {
    let (x, y) = (c[0].abs(), c[1].abs());
    let (sx, sy) = (c[0].signum(), if c[1] < 0.0 { -1.0 } else { 1.0 });
    let e2 = a * a - b * b;
    let p = if y == 0.0 {
        // On the major axis: an off-axis foot point exists while a x < a² − b².
        if a * x < e2 {
            let u = a * x / e2;
            [a * u, b * (1.0 - u * u).sqrt()]
        } else {
            [a, 0.0]
        }
    } else if x == 0.0 {
        [0.0, b]
    } else {
        let s = ellipse_root(a, b, x, y);
        let p = [a * a * x / (s + e2), b * b * y / s];
        // Against round-off where the root is ill-conditioned (c near the evolute's cusps).
        let k = ((p[0] / a).powi(2) + (p[1] / b).powi(2)).sqrt();
        [p[0] / k, p[1] / k]
    };
    [sx * p[0], sy * p[1]]
}

/// The root s = t + b² of F for x, y > 0, in (b y, |(a x, b y)|) where F goes from ≥ 0 to ≤ 0.
/// Newton runs on G = (F + 1)^{-1/2} − 1, which has the same root but no pole: near s = 0,
/// where centres close to the major axis put the root, G ≈ s/(b y) − 1 is nearly linear, while
/// F's pole makes Newton creep. The variable s keeps that small root to full relative precision.
/// The start is the better of s = b² (the centre on the wall) and the near-axis asymptote
/// s = b y/√(1 − (a x/(a² − b²))²); steps that leave the bracket are replaced by bisection.
fn ellipse_root(a: f64, b: f64, x: f64, y: f64) -> f64 {
    let e2 = a * a - b * b;
    let g = |s: f64| {
        let (u, v) = (a * x / (s + e2), b * y / s);
        let w = u * u + v * v;
        let dw = -2.0 * (u * u / (s + e2) + v * v / s);
        let r = w.sqrt();
        (1.0 / r - 1.0, -0.5 * dw / (w * r))
    };
    let mut lo = b * y;
    // max: with a x ≪ b y the root rounds to one ulp below b y, and clamp would panic.
    let mut hi = (a * a * x * x + b * b * y * y).sqrt().max(lo);
    let mut s = (b * b).clamp(lo, hi);
    let mut gs = g(s);
    let axis = (a * x / e2).powi(2);
    if axis < 1.0 {
        let near_axis = (b * y / (1.0 - axis).sqrt()).clamp(lo, hi);
        let g_axis = g(near_axis);
        if g_axis.0.abs() < gs.0.abs() {
            (s, gs) = (near_axis, g_axis);
        }
    }
    for _ in 0..200 {
        let (gv, dg) = gs;
        if gv == 0.0 {
            return s;
        }
        if gv < 0.0 {
            lo = s
        } else {
            hi = s
        }
        let step = -gv / dg;
        if step.abs() <= 1e-15 * s {
            return s + step;
        }
        let newton = s + step;
        s = if newton > lo && newton < hi {
            newton
        } else {
            0.5 * (lo + hi)
        };
        if hi - lo <= 1e-15 * s {
            return s;
        }
        gs = g(s);
    }
    s
}
