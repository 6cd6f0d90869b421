//! Minimum-curvature trajectory: each survey interval is a circular arc (or a straight line),
//! carried with a rotation-minimizing (Bishop) frame so that no direction of the hole is singular.

use super::{Station, Vec3, check_station_order, direction};
use crate::Error;

/// Position and frame of the planned path at one measured depth.
#[derive(Clone, Copy, Debug)]
pub struct PathPoint {
    /// Measured depth (m).
    pub md: f64,
    /// Position in the global frame (m).
    pub position: Vec3,
    /// Unit tangent T.
    pub tangent: Vec3,
    /// First normal N1 (north in a vertical hole).
    pub normal1: Vec3,
    /// Second normal N2 = T × N1 (east in a vertical hole).
    pub normal2: Vec3,
    /// Darboux vector Ω of the frame: dT/ds = Ω × T, dN_i/ds = Ω × N_i (Ω ⊥ T: no twist).
    pub darboux: Vec3,
}

/// One survey interval: an arc of curvature `kappa` in the plane (t0, n), or a line when kappa = 0.
#[derive(Clone, Copy, Debug)]
struct Segment {
    md0: f64,
    md1: f64,
    p0: Vec3,
    t0: Vec3,
    /// Unit normal in the arc's plane, towards the end tangent (zero on a straight segment).
    n: Vec3,
    kappa: f64,
    n1: Vec3,
    n2: Vec3,
}

impl Segment {
    fn angle(&self, md: f64) -> f64 {
        self.kappa * (md - self.md0)
    }

    fn binormal(&self) -> Vec3 {
        self.t0.cross(&self.n)
    }

    fn at(&self, md: f64) -> PathPoint {
        let ds = md - self.md0;
        if self.kappa == 0.0 {
            return PathPoint {
                md,
                position: self.p0 + self.t0 * ds,
                tangent: self.t0,
                normal1: self.n1,
                normal2: self.n2,
                darboux: Vec3::zeros(),
            };
        }
        let phi = self.angle(md);
        let (s, c) = phi.sin_cos();
        let r = 1.0 / self.kappa;
        let b = self.binormal();
        let rotate = |v: &Vec3| rotate_about(v, &b, s, c);
        PathPoint {
            md,
            position: self.p0 + (self.t0 * s + self.n * (1.0 - c)) * r,
            tangent: self.t0 * c + self.n * s,
            normal1: rotate(&self.n1),
            normal2: rotate(&self.n2),
            darboux: b * self.kappa,
        }
    }

    /// Nearest measured depth on this segment (clamped to its ends) to a point.
    fn closest_md(&self, x: &Vec3) -> f64 {
        let len = self.md1 - self.md0;
        if self.kappa == 0.0 {
            return self.md0 + (x - self.p0).dot(&self.t0).clamp(0.0, len);
        }
        let r = 1.0 / self.kappa;
        let d = x - (self.p0 + self.n * r);
        // Points on the circle are centre + r (sin φ t0 − cos φ n); the nearest one is at φ*.
        let phi_star = d.dot(&self.t0).atan2(-d.dot(&self.n));
        let beta = self.kappa * len;
        let candidates = [0.0, beta, phi_star.clamp(0.0, beta)];
        let dist2 = |phi: f64| (self.at(self.md0 + phi * r).position - x).norm_squared();
        let best = candidates
            .into_iter()
            .min_by(|a, b| dist2(*a).total_cmp(&dist2(*b)))
            .unwrap_or(0.0);
        self.md0 + best * r
    }
}

/// Rodrigues rotation of v about the unit axis b by the angle with sine s and cosine c.
fn rotate_about(v: &Vec3, b: &Vec3, s: f64, c: f64) -> Vec3 {
    v * c + b.cross(v) * s + b * (b.dot(v) * (1.0 - c))
}

/// The planned trajectory: minimum curvature between stations, straight beyond both ends
/// (above the first station the string stands in the derrick; below the last it is extrapolated).
#[derive(Clone, Debug)]
pub struct WellPath {
    segments: Vec<Segment>,
    head: PathPoint,
    tail: PathPoint,
}

impl WellPath {
    /// Builds the path from survey stations, the first at the origin (rig floor).
    pub fn from_survey(stations: &[Station]) -> Result<Self, Error> {
        let Some(first) = stations.first() else {
            return Err(Error::Well("survey: at least one station is needed".into()));
        };
        for (i, w) in stations.windows(2).enumerate() {
            check_station_order(i + 1, w[0].md, w[1].md)?;
        }
        let t0 = direction(first.inc, first.azi);
        let (n1, n2) = initial_normals(&t0);
        let mut head = Segment {
            md0: first.md,
            md1: first.md,
            p0: Vec3::zeros(),
            t0,
            n: Vec3::zeros(),
            kappa: 0.0,
            n1,
            n2,
        };
        let head_point = head.at(first.md);
        let mut segments = Vec::with_capacity(stations.len().saturating_sub(1));
        for w in stations.windows(2) {
            let t1 = direction(w[1].inc, w[1].azi);
            let len = w[1].md - w[0].md;
            let cross = head.t0.cross(&t1);
            let dogleg = cross.norm().atan2(head.t0.dot(&t1));
            let mut seg = Segment {
                md0: w[0].md,
                md1: w[1].md,
                ..head
            };
            if dogleg > 1e-12 {
                seg.n = (t1 - head.t0 * dogleg.cos()) / dogleg.sin();
                seg.n = (seg.n - head.t0 * seg.n.dot(&head.t0)).normalize();
                seg.kappa = dogleg / len;
            } else {
                seg.n = Vec3::zeros();
                seg.kappa = 0.0;
            }
            let end = seg.at(w[1].md);
            segments.push(seg);
            head = Segment {
                md0: w[1].md,
                md1: w[1].md,
                p0: end.position,
                t0: end.tangent,
                n: Vec3::zeros(),
                kappa: 0.0,
                n1: end.normal1,
                n2: end.normal2,
            };
        }
        let tail = head.at(head.md0);
        Ok(WellPath {
            segments,
            head: head_point,
            tail,
        })
    }

    /// Measured depth of the first and last stations.
    pub fn md_range(&self) -> (f64, f64) {
        (self.head.md, self.tail.md)
    }

    /// Position and frame at a measured depth (straight extrapolation beyond the stations).
    pub fn at(&self, md: f64) -> PathPoint {
        if md <= self.head.md {
            return straight_from(&self.head, md);
        }
        if md >= self.tail.md {
            return straight_from(&self.tail, md);
        }
        let i = self.segments.partition_point(|s| s.md1 < md);
        self.segments[i.min(self.segments.len() - 1)].at(md)
    }

    /// Measured depth of the path point nearest to `x`, by fixed-point steps from `hint`
    /// (md ← md + (x − p(md))·T(md)): for a point near the path and a hint within a few
    /// metres, as for contact points tracked from step to step. No allocation.
    pub fn project_near(&self, x: &Vec3, hint: f64) -> f64 {
        let mut md = hint;
        for _ in 0..8 {
            let p = self.at(md);
            let step = (x - p.position).dot(&p.tangent);
            md += step;
            if step.abs() < 1e-10 {
                break;
            }
        }
        md
    }

    /// Measured depth of the path point nearest to `x` (global minimum over the whole path).
    pub fn project(&self, x: &Vec3) -> f64 {
        let line = |p: &PathPoint, upward: bool| {
            let along = (x - p.position).dot(&p.tangent);
            p.md + if upward {
                along.min(0.0)
            } else {
                along.max(0.0)
            }
        };
        let mut candidates = vec![line(&self.head, true), line(&self.tail, false)];
        candidates.extend(self.segments.iter().map(|s| s.closest_md(x)));
        let dist2 = |md: f64| (self.at(md).position - x).norm_squared();
        candidates
            .into_iter()
            .min_by(|a, b| dist2(*a).total_cmp(&dist2(*b)))
            .unwrap_or(self.head.md)
    }
}

fn straight_from(p: &PathPoint, md: f64) -> PathPoint {
    PathPoint {
        md,
        position: p.position + p.tangent * (md - p.md),
        darboux: Vec3::zeros(),
        ..*p
    }
}

/// N1 is north projected normal to the tangent (east if the tangent points north).
fn initial_normals(t: &Vec3) -> (Vec3, Vec3) {
    let north = Vec3::x();
    let mut n1 = north - t * t.dot(&north);
    if n1.norm() < 1e-6 {
        let east = Vec3::y();
        n1 = east - t * t.dot(&east);
    }
    let n1 = n1.normalize();
    (n1, t.cross(&n1))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frame_stays_orthonormal_and_rotation_minimizing() {
        let path = WellPath::from_survey(&[
            Station::from_degrees(0.0, 0.0, 0.0),
            Station::from_degrees(500.0, 20.0, 40.0),
            Station::from_degrees(1200.0, 50.0, 100.0),
        ])
        .unwrap();
        for k in 0..=240 {
            let md = -100.0 + 6.0 * k as f64;
            let p = path.at(md);
            assert!((p.tangent.norm() - 1.0).abs() < 1e-12);
            assert!(p.tangent.dot(&p.normal1).abs() < 1e-12);
            assert!((p.tangent.cross(&p.normal1) - p.normal2).norm() < 1e-12);
            assert!(p.darboux.dot(&p.tangent).abs() < 1e-12);
            // dN1/ds = Ω × N1 by central differences.
            let h = 1e-3;
            let d = (path.at(md + h).normal1 - path.at(md - h).normal1) / (2.0 * h);
            if (md - 500.0).abs() > h && md.abs() > h {
                assert!((d - p.darboux.cross(&p.normal1)).norm() < 1e-7, "md {md}");
            }
        }
    }
}
