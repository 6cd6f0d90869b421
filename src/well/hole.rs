//! Hole sections along measured depth (casing and open hole, circular or elliptical) and the
//! gap between a pipe and the wall in a cross-section (DESIGN.md §3.3).

use super::{PathPoint, Vec3};

/// Cross-section shape of a hole section.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Shape {
    Circle {
        radius: f64,
    },
    /// Semi-axes a ≥ b; the major axis at `orientation` (rad) from the path frame's N1 towards N2.
    Ellipse {
        a: f64,
        b: f64,
        orientation: f64,
    },
}

/// One hole section between two measured depths.
#[derive(Clone, Debug, PartialEq)]
pub struct HoleSection {
    pub top: f64,
    pub bottom: f64,
    pub shape: Shape,
}

/// The hole: sections sorted by depth.
#[derive(Clone, Debug, PartialEq)]
pub struct Hole {
    sections: Vec<HoleSection>,
}

impl Hole {
    /// Sections must be non-overlapping; they are sorted by their top.
    pub fn new(mut sections: Vec<HoleSection>) -> Result<Self, String> {
        sections.sort_by(|a, b| a.top.total_cmp(&b.top));
        for (i, s) in sections.iter().enumerate() {
            if s.bottom.is_nan() || s.bottom <= s.top {
                return Err(format!(
                    "hole[{i}]: bottom {} must be below top {}",
                    s.bottom, s.top
                ));
            }
        }
        for w in sections.windows(2) {
            if w[1].top < w[0].bottom - 1e-9 {
                return Err(format!(
                    "hole: sections [{}, {}] and [{}, {}] overlap",
                    w[0].top, w[0].bottom, w[1].top, w[1].bottom
                ));
            }
        }
        Ok(Hole { sections })
    }

    pub fn sections(&self) -> &[HoleSection] {
        &self.sections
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
    pub fn gap(&self, c: [f64; 2], pipe_radius: f64) -> WallGap {
        match *self {
            Shape::Circle { radius } => {
                let d = (c[0] * c[0] + c[1] * c[1]).sqrt();
                let normal = if d > 0.0 {
                    [c[0] / d, c[1] / d]
                } else {
                    [1.0, 0.0]
                };
                WallGap {
                    penetration: pipe_radius + d - radius,
                    normal,
                    curvature_factor: if d > 0.0 { 1.0 / d } else { 0.0 },
                }
            }
            Shape::Ellipse { a, b, .. } => {
                let p = closest_point_on_ellipse(a, b, c);
                let (dx, dy) = (p[0] - c[0], p[1] - c[1]);
                let inside = (c[0] / a).powi(2) + (c[1] / b).powi(2) <= 1.0;
                let d = (dx * dx + dy * dy).sqrt() * if inside { 1.0 } else { -1.0 };
                let (gx, gy) = (p[0] / (a * a), p[1] / (b * b));
                let g = (gx * gx + gy * gy).sqrt();
                let q = (a * p[1] / b).powi(2) + (b * p[0] / a).powi(2);
                let kappa = a * b / q.powf(1.5);
                WallGap {
                    penetration: pipe_radius - d,
                    normal: [gx / g, gy / g],
                    curvature_factor: kappa / (1.0 - kappa * d),
                }
            }
        }
    }

    /// The walls the pipe touches: the nearest (always returned, for its gap) and, in an
    /// ellipse, a second local minimum of the distance on the other side of the major axis when
    /// the pipe reaches that wall too. A pipe nearly as wide as the minor axis, centred near
    /// the major axis, presses on both sides: one contact per section would flip between them.
    pub fn gaps(&self, c: [f64; 2], pipe_radius: f64) -> (WallGap, Option<WallGap>) {
        let first = self.gap(c, pipe_radius);
        let Shape::Ellipse { a, b, .. } = *self else {
            return (first, None);
        };
        // The other half: below the major axis if the nearest point is above it, and so on.
        let above = first.normal[1] >= 0.0;
        let (lo, hi) = if above {
            (std::f64::consts::PI, 2.0 * std::f64::consts::PI)
        } else {
            (0.0, std::f64::consts::PI)
        };
        let d2 = |phi: f64| (a * phi.cos() - c[0]).powi(2) + (b * phi.sin() - c[1]).powi(2);
        let n = 48;
        let step = (hi - lo) / n as f64;
        let (k, _) = (1..n)
            .map(|k| (k, d2(lo + k as f64 * step)))
            .min_by(|x, y| x.1.total_cmp(&y.1))
            .expect("samples");
        let kphi = lo + k as f64 * step;
        // A local minimum strictly inside the half (not a major-axis vertex shared with the other).
        if !(d2(kphi) <= d2(kphi - step) && d2(kphi) <= d2(kphi + step)) {
            return (first, None);
        }
        let phi = golden_minimum(&d2, kphi - step, kphi + step);
        if phi <= lo + 1e-9 || phi >= hi - 1e-9 {
            return (first, None);
        }
        let p = [a * phi.cos(), b * phi.sin()];
        let d = d2(phi).sqrt();
        if d >= pipe_radius {
            return (first, None);
        }
        let (gx, gy) = (p[0] / (a * a), p[1] / (b * b));
        let g = (gx * gx + gy * gy).sqrt();
        let q = (a * p[1] / b).powi(2) + (b * p[0] / a).powi(2);
        let kappa = a * b / q.powf(1.5);
        let second = WallGap {
            penetration: pipe_radius - d,
            normal: [gx / g, gy / g],
            curvature_factor: kappa / (1.0 - kappa * d),
        };
        (first, Some(second))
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

/// The minimum of a unimodal f on [lo, hi] by golden-section search, to round-off.
fn golden_minimum(f: &impl Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> f64 {
    let r = 0.5 * (5f64.sqrt() - 1.0);
    let (mut x1, mut x2) = (hi - r * (hi - lo), lo + r * (hi - lo));
    let (mut f1, mut f2) = (f(x1), f(x2));
    for _ in 0..80 {
        if f1 < f2 {
            hi = x2;
            x2 = x1;
            f2 = f1;
            x1 = hi - r * (hi - lo);
            f1 = f(x1);
        } else {
            lo = x1;
            x1 = x2;
            f1 = f2;
            x2 = lo + r * (hi - lo);
            f2 = f(x2);
        }
        if hi - lo < 1e-13 {
            break;
        }
    }
    0.5 * (lo + hi)
}

/// The point of the ellipse x²/a² + y²/b² = 1 (a ≥ b) nearest to `c` — the global minimum for
/// every c. The paper's Newton iteration on the angle from atan2(y, x) can stall on a distance
/// maximum (DESIGN.md §3.3); here the nearest point is x = (a² c_x/(t + a²), b² c_y/(t + b²))
/// with t the unique root of F(t) = (a c_x/(t + a²))² + (b c_y/(t + b²))² − 1 on (−b², ∞) for
/// c in the first quadrant (symmetry gives the others), found by safeguarded Newton.
pub fn closest_point_on_ellipse(a: f64, b: f64, c: [f64; 2]) -> [f64; 2] {
    let (x, y) = (c[0].abs(), c[1].abs());
    let (sx, sy) = (c[0].signum(), if c[1] < 0.0 { -1.0 } else { 1.0 });
    let p = if y == 0.0 {
        // On the major axis: an off-axis foot point exists while a x < a² − b².
        let denom = a * a - b * b;
        if a * x < denom {
            let u = a * x / denom;
            [a * u, b * (1.0 - u * u).sqrt()]
        } else {
            [a, 0.0]
        }
    } else if x == 0.0 {
        [0.0, b]
    } else {
        let t = ellipse_root(a, b, x, y);
        let p = [a * a * x / (t + a * a), b * b * y / (t + b * b)];
        // Near the pole t → −b² round-off in t moves p off the curve; put it back.
        let k = ((p[0] / a).powi(2) + (p[1] / b).powi(2)).sqrt();
        [p[0] / k, p[1] / k]
    };
    [sx * p[0], sy * p[1]]
}

/// Root of F(t) for x, y > 0: F is convex and decreasing on (−b², ∞), bracketed by
/// t_lo = −b² + b y (F ≥ 0) and t_hi = −b² + |(a x, b y)| (F ≤ 0).
fn ellipse_root(a: f64, b: f64, x: f64, y: f64) -> f64 {
    let f = |t: f64| {
        let (u, v) = (a * x / (t + a * a), b * y / (t + b * b));
        (
            u * u + v * v - 1.0,
            -2.0 * (u * u / (t + a * a) + v * v / (t + b * b)),
        )
    };
    let mut lo = -b * b + b * y;
    let mut hi = -b * b + (a * a * x * x + b * b * y * y).sqrt();
    let mut t = lo;
    for _ in 0..200 {
        let (ft, dft) = f(t);
        if ft == 0.0 {
            return t;
        }
        if ft > 0.0 {
            lo = t
        } else {
            hi = t
        }
        let newton = t - ft / dft;
        let next = if newton > lo && newton < hi {
            newton
        } else {
            0.5 * (lo + hi)
        };
        if (next - t).abs() <= 1e-15 * (1.0 + t.abs()) || hi - lo <= 1e-15 * (1.0 + t.abs()) {
            return next;
        }
        t = next;
    }
    t
}
