//! Cubic Hermite shape functions of the ANCF element (docs/physics.md, "Element kinematics") and
//! the quadrature.

use super::{ElementVector, SLOTS, THETA};
use crate::lanes::{F4, Lane, transpose};

/// Four-point Gauss–Legendre rule on [−1, 1]: (ξ, weight). Exact for the constant mass matrix
/// (degree 6) and for the bending and twist densities of a mildly stretched element.
pub const GAUSS: [(f64, f64); 4] = [
    (-0.861_136_311_594_052_6, 0.347_854_845_137_453_8),
    (-0.339_981_043_584_856_3, 0.652_145_154_862_546_1),
    (0.339_981_043_584_856_3, 0.652_145_154_862_546_1),
    (0.861_136_311_594_052_6, 0.347_854_845_137_453_8),
];

/// S_1..S_4 at ξ (docs/physics.md, "Element kinematics") and their first and second derivatives
/// along s = (1 + ξ) l_e/2.
pub fn hermite(xi: f64, le: f64) -> ([f64; 4], [f64; 4], [f64; 4]) {
    let (x2, x3) = (xi * xi, xi * xi * xi);
    let h = le / 8.0;
    let s = [
        0.5 - 0.75 * xi + 0.25 * x3,
        h * (1.0 - xi - x2 + x3),
        0.5 + 0.75 * xi - 0.25 * x3,
        h * (-1.0 - xi + x2 + x3),
    ];
    let d = 2.0 / le;
    let ds = [
        d * (-0.75 + 0.75 * x2),
        d * h * (-1.0 - 2.0 * xi + 3.0 * x2),
        d * (0.75 - 0.75 * x2),
        d * h * (-1.0 + 2.0 * xi + 3.0 * x2),
    ];
    let dd = d * d;
    let dds = [
        dd * 1.5 * xi,
        dd * h * (-2.0 + 6.0 * xi),
        dd * -1.5 * xi,
        dd * h * (2.0 + 6.0 * xi),
    ];
    (s, ds, dds)
}

/// A material point of an element at ξ ∈ [−1, 1] (s = (1 + ξ) l_e/2): the Hermite shape values
/// S_k and their s-derivatives for the four vector slots and the linear weights of θ_α, θ_β
/// (docs/physics.md, "Element kinematics"). Gauss points, contact points and probes are all one;
/// `MaterialPoint<F4>` holds four points side by side, one lane each.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MaterialPoint<S = f64> {
    /// S_k(ξ).
    pub s: [S; 4],
    /// ∂S_k/∂s.
    pub ds: [S; 4],
    /// ∂²S_k/∂s².
    pub dds: [S; 4],
    /// (1 − ξ)/2, (1 + ξ)/2: the weights of θ_α and θ_β.
    pub lin: [S; 2],
}

impl MaterialPoint {
    /// The point at ξ of an element of length `le`.
    pub fn new(xi: f64, le: f64) -> Self {
        let (s, ds, dds) = hermite(xi, le);
        MaterialPoint {
            s,
            ds,
            dds,
            lin: [(1.0 - xi) / 2.0, (1.0 + xi) / 2.0],
        }
    }

    /// Adds the generalized forces of a force on the centre and a torque about the pipe axis
    /// here: the transpose of [`MaterialPoint::centre`] and [`MaterialPoint::angle`].
    #[inline(always)]
    pub fn add_load(&self, force: &[f64; 3], torque: f64, f: &mut ElementVector) {
        for (k, &slot) in SLOTS.iter().enumerate() {
            for i in 0..3 {
                f[slot + i] += self.s[k] * force[i];
            }
        }
        for m in 0..2 {
            f[THETA[m]] += self.lin[m] * torque;
        }
    }

    /// Which interpolated quantity element coordinate `dof` feeds here, and its weight:
    /// (i, S_k) for component i of a vector slot k, (3, weight) for θ_α, θ_β.
    pub fn weight(&self, dof: usize) -> Option<(usize, f64)> {
        if let Some(k) = SLOTS.iter().position(|&s| dof >= s && dof < s + 3) {
            return Some((dof - SLOTS[k], self.s[k]));
        }
        THETA
            .iter()
            .position(|&t| t == dof)
            .map(|m| (3, self.lin[m]))
    }
}

impl MaterialPoint<F4> {
    /// Four points side by side.
    pub fn lanes(points: &[MaterialPoint; 4]) -> Self {
        MaterialPoint {
            s: transpose(points.map(|p| p.s)),
            ds: transpose(points.map(|p| p.ds)),
            dds: transpose(points.map(|p| p.dds)),
            lin: transpose(points.map(|p| p.lin)),
        }
    }
}

impl<S: Lane> MaterialPoint<S> {
    /// The centre line r = Σ S_k r_k here (ṙ from q̇).
    #[inline(always)]
    pub fn centre(&self, x: &ElementVector) -> [S; 3] {
        interpolate(&self.s, x)
    }

    /// The slope r' = Σ S'_k r_k here.
    #[inline(always)]
    pub fn slope(&self, x: &ElementVector) -> [S; 3] {
        interpolate(&self.ds, x)
    }

    /// r'' = Σ S''_k r_k here.
    #[inline(always)]
    pub fn slope_derivative(&self, x: &ElementVector) -> [S; 3] {
        interpolate(&self.dds, x)
    }

    /// The axial rotation θ here (θ̇ from q̇).
    #[inline(always)]
    pub fn angle(&self, x: &ElementVector) -> S {
        self.lin[0] * x[THETA[0]] + self.lin[1] * x[THETA[1]]
    }
}

/// Σ_k c_k x[slot_k..slot_k+3]: a vector field interpolated from the element coordinates.
#[inline(always)]
fn interpolate<S: Lane>(c: &[S; 4], x: &ElementVector) -> [S; 3] {
    [component(c, x, 0), component(c, x, 1), component(c, x, 2)]
}

/// Component i of [`interpolate`] (a function, not a closure, so that it is always inlined).
#[inline(always)]
fn component<S: Lane>(c: &[S; 4], x: &ElementVector, i: usize) -> S {
    let [a, b, d, e] = SLOTS;
    c[0] * x[a + i] + c[1] * x[b + i] + c[2] * x[d + i] + c[3] * x[e + i]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hermite_interpolates_nodes_and_slopes() {
        let le = 3.7;
        let (s, ds, _) = hermite(-1.0, le);
        assert_eq!(s.map(|v| (v * 1e12).round()), [1e12, 0.0, 0.0, 0.0]);
        assert!((ds[1] - 1.0).abs() < 1e-14 && ds[0].abs() < 1e-14);
        let (s, ds, _) = hermite(1.0, le);
        assert!((s[2] - 1.0).abs() < 1e-14 && (ds[3] - 1.0).abs() < 1e-14);
        // Derivatives against central differences in s.
        let (xi, h) = (0.3, 1e-5);
        let (_, ds, dds) = hermite(xi, le);
        let (sp, dsp, _) = hermite(xi + 2.0 * h / le, le);
        let (sm, dsm, _) = hermite(xi - 2.0 * h / le, le);
        for k in 0..4 {
            assert!(((sp[k] - sm[k]) / (2.0 * h) - ds[k]).abs() < 1e-8);
            assert!(((dsp[k] - dsm[k]) / (2.0 * h) - dds[k]).abs() < 1e-8);
        }
    }
}
