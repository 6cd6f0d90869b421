//! Strain energy, elastic force and stiffness of the element (docs/physics.md, "Strains" and
//! "Energies, mass and forces"; the paper's Eqs. 10, 12).

use super::{
    ELEMENT_DOFS, Element, ElementMatrix, ElementVector, GaussFrame, GaussPoint, SLOTS,
    SectionProps, Slope, THETA,
};
use crate::autodiff::{Real, dot, dotc, hessian_parts, seed1, seed2};
use crate::lanes::{F4, Lane};

/// Strain-energy density ½(EA ε² + E J κ² + F4 J_t κ_t²) at a point (docs/physics.md, "Strains"),
/// as a function of u = (r', r'', θ').
///
/// ε = |r'| − 1; κ² = |r' × r''|²/|r'|⁶ (frame-free); the twist κ_t = θ' − ψ' sin θ₂ + Ω·t uses
/// the 3-2-1 angles of t in the local path frame (T, N1, N2): yaw ψ = atan2(t·N1, t·T),
/// sin θ₂ = −t·N2, whose only singular direction (t ∥ N2) the string never approaches.
pub fn strain_energy_density<S: Real>(u: &[S; 7], fr: &GaussFrame, p: &SectionProps) -> S {
    let a = [u[0], u[1], u[2]];
    let b = [u[3], u[4], u[5]];
    let aa = dot(&a, &a);
    let n = aa.sqrt();
    let eps = n - S::cst(1.0);
    let ab = dot(&a, &b);
    let kappa2 = (aa * dot(&b, &b) - ab * ab) / (aa * aa * aa);
    // Components of r' in the path frame and their s-derivatives (the frame turns with s).
    let x = dotc(&a, &fr.t);
    let y = dotc(&a, &fr.n1);
    let z = dotc(&a, &fr.n2);
    let xs = dotc(&b, &fr.t) + dotc(&a, &fr.dt);
    let ys = dotc(&b, &fr.n1) + dotc(&a, &fr.dn1);
    let yaw_rate = (x * ys - y * xs) / (x * x + y * y);
    let twist = u[6] + yaw_rate * z / n + dotc(&a, &fr.omega) / n;
    S::cst(0.5) * (S::cst(p.ea) * eps * eps + S::cst(p.ej) * kappa2 + S::cst(p.gj) * twist * twist)
}

/// The gradient of [`strain_energy_density`] in u = (r', r'', θ') (the density's part of Eq. 12)
/// in closed form, at a slope whose geometry is known, with b = r'' and θ': ∂ε/∂r' = r'/|r'|;
/// κ² = (A B − D²)/A³ with A = r'·r', B = r''·r'', D = r'·r''; κ_t = θ' + c q + w/n with
/// c = z/(n ρ²), q = x y_s − y x_s, w = r'·Ω. The dual-number gradient is the reference.
#[inline(always)]
pub(super) fn gradient(
    s: &Slope,
    b: &[F4; 3],
    twist_rate: f64,
    fr: &GaussFrame<F4>,
    p: &SectionProps,
) -> [F4; 7] {
    use crate::lanes::dot;
    let (a, aa, inv_aa, inv_n) = (&s.a, s.aa, s.inv_aa, s.inv_n);
    let (x, y, c) = (s.x, s.y, s.c);
    let eps = s.n - 1.0;
    let bb = dot(b, b);
    let ab = dot(a, b);
    let k = aa * bb - ab * ab;
    let inv_a3 = inv_aa * inv_aa * inv_aa;
    let xs = dot(b, &fr.t) + dot(a, &fr.dt);
    let ys = dot(b, &fr.n1) + dot(a, &fr.dn1);
    let w = dot(a, &fr.omega);
    let qv = x * ys - y * xs;
    let twist = twist_rate + c * qv + w * inv_n;
    let mut g = [F4::default(); 7];
    for i in 0..3 {
        let d_eps = a[i] * inv_n;
        let d_k2_a =
            (2.0 * bb * a[i] - 2.0 * ab * b[i]) * inv_a3 - 6.0 * k * a[i] * inv_a3 * inv_aa;
        let d_k2_b = (2.0 * aa * b[i] - 2.0 * ab * a[i]) * inv_a3;
        let dq_a = ys * fr.t[i] + x * fr.dn1[i] - xs * fr.n1[i] - y * fr.dt[i];
        let dt_a = qv * s.grad_c[i] + c * dq_a + (fr.omega[i] - w * a[i] * inv_aa) * inv_n;
        let dt_b = c * s.h[i];
        g[i] = p.ea * eps * d_eps + 0.5 * p.ej * d_k2_a + p.gj * twist * dt_a;
        g[3 + i] = 0.5 * p.ej * d_k2_b + p.gj * twist * dt_b;
    }
    g[6] = p.gj * twist;
    g
}

impl<S: Lane> GaussPoint<S> {
    /// Adds scale · Bᵀ g, with B = ∂u/∂q_e (summed over the lanes).
    #[inline(always)]
    pub(super) fn scatter_strain(&self, g: &[S; 7], scale: S, le: f64, f: &mut ElementVector) {
        // r' and r'' terms of each slot in one pass over f.
        for (k, &slot) in SLOTS.iter().enumerate() {
            let (a, b) = (scale * self.at.ds[k], scale * self.at.dds[k]);
            for i in 0..3 {
                f[slot + i] += (a * g[i] + b * g[3 + i]).sum();
            }
        }
        let t = (scale * g[6]).sum() / le;
        f[THETA[0]] -= t;
        f[THETA[1]] += t;
    }
}

impl GaussPoint {
    /// u = (r', r'', θ') at this point.
    fn strain_state(&self, q: &ElementVector, le: f64) -> [f64; 7] {
        let a = self.at.slope(q);
        let b = self.at.slope_derivative(q);
        let th = (q[THETA[1]] - q[THETA[0]]) / le;
        [a[0], a[1], a[2], b[0], b[1], b[2], th]
    }

    /// B = ∂u/∂q_e (7×14).
    fn strain_map(&self, le: f64) -> nalgebra::SMatrix<f64, 7, ELEMENT_DOFS> {
        let mut b = nalgebra::SMatrix::<f64, 7, ELEMENT_DOFS>::zeros();
        for (k, &slot) in super::SLOTS.iter().enumerate() {
            for i in 0..3 {
                b[(i, slot + i)] = self.at.ds[k];
                b[(3 + i, slot + i)] = self.at.dds[k];
            }
        }
        b[(6, THETA[0])] = -1.0 / le;
        b[(6, THETA[1])] = 1.0 / le;
        b
    }
}

impl Element {
    /// Strain energy U_e (Eq. 10) of the element at coordinates q.
    pub fn strain_energy(&self, q: &ElementVector) -> f64 {
        self.gauss
            .iter()
            .map(|g| {
                g.w * strain_energy_density(&g.strain_state(q, self.le), &g.frame, &self.props)
            })
            .sum()
    }

    /// The elastic force by first-order dual numbers: the reference the closed form is checked
    /// and benchmarked against.
    pub fn add_elastic_force_dual(&self, q: &ElementVector, f: &mut ElementVector) {
        for g in &self.gauss {
            let u = g.strain_state(q, self.le);
            let w = strain_energy_density(&seed1(&u), &g.frame, &self.props);
            g.scatter_strain(&w.eps, g.w, self.le, f);
        }
    }

    /// Adds Q_e to `f` and `scale` · K_e (K_e = ∂Q_e/∂q, exact) to `k`.
    pub fn add_elastic_tangent(
        &self,
        q: &ElementVector,
        scale: f64,
        f: &mut ElementVector,
        k: &mut ElementMatrix,
    ) {
        for g in &self.gauss {
            let u = g.strain_state(q, self.le);
            let (_, grad, hess) =
                hessian_parts(&strain_energy_density(&seed2(&u), &g.frame, &self.props));
            g.scatter_strain(&grad, g.w, self.le, f);
            let b = g.strain_map(self.le);
            let h = nalgebra::SMatrix::<f64, 7, 7>::from_fn(|i, j| hess[i][j]);
            *k += (b.transpose() * h * b) * (scale * g.w);
        }
    }
}
