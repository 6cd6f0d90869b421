//! Inertia of the element: constant translational mass plus the rotary (spin and diametral)
//! inertia of the cross-section with its quadratic-velocity terms (docs/physics.md, "Energies,
//! mass and forces"; the paper's Eqs. 9, 11).
//!
//! The rotary kinetic energy density is ½ vᵀ m(r') v with v = (ṙ', θ̇); Lagrange's equations give
//! the generalized force f = m v̇ + (∂m/∂r'·ṙ') v − ½ vᵀ (∂m/∂r') v, whose derivatives need
//! only the first and second derivatives of m, taken exactly with dual numbers.

use super::{
    ELEMENT_DOFS, Element, ElementMatrix, ElementVector, GaussFrame, GaussPoint, SLOTS,
    SectionProps, Slope, THETA,
};
use crate::autodiff::{Real, dot, dotc};
use crate::lanes::{F4, Lane};

/// Rotary kinetic metric m(r') (4×4) of T_rot = ½ ρJ |ṫ|² + ½ ρJ_p ω_t² (Eq. 9 integrated over
/// the circular section, ρJ = ρJ_p/2), with ω_t = θ̇ − ψ̇ sin θ₂ = θ̇ + g·ṙ' in the path frame.
pub fn rotary_metric<S: Real>(a: &[S; 3], fr: &GaussFrame, p: &SectionProps) -> [[S; 4]; 4] {
    let aa = dot(a, a);
    let n = aa.sqrt();
    let x = dotc(a, &fr.t);
    let y = dotc(a, &fr.n1);
    let z = dotc(a, &fr.n2);
    let c = z / (n * (x * x + y * y));
    let g: [S; 3] = std::array::from_fn(|i| c * (x * S::cst(fr.n1[i]) - y * S::cst(fr.t[i])));
    let ip = S::cst(p.polar_inertia);
    let id = S::cst(0.5 * p.polar_inertia);
    let mut m = [[S::cst(0.0); 4]; 4];
    for i in 0..3 {
        for j in 0..3 {
            let delta = S::cst(if i == j { 1.0 } else { 0.0 });
            m[i][j] = id * (delta - a[i] * a[j] / aa) / aa + ip * g[i] * g[j];
        }
        m[i][3] = ip * g[i];
        m[3][i] = m[i][3];
    }
    m[3][3] = ip;
    m
}

type Metric<S> = [[S; 4]; 4];

impl<S: Lane> GaussPoint<S> {
    /// (r', θ) of a rate (q̇ or q̈) at this point.
    #[inline(always)]
    pub(super) fn with_spin(&self, x: &ElementVector) -> [S; 4] {
        let [a, b, c] = self.at.slope(x);
        [a, b, c, self.at.angle(x)]
    }

    /// Adds scale · Bvᵀ f with Bv = ∂v/∂q̇_e (summed over the lanes).
    #[inline(always)]
    pub(super) fn scatter_rotary(&self, f: &[S; 4], scale: S, out: &mut ElementVector) {
        for (k, &slot) in SLOTS.iter().enumerate() {
            let a = scale * self.at.ds[k];
            for i in 0..3 {
                out[slot + i] += (a * f[i]).sum();
            }
        }
        for m in 0..2 {
            out[THETA[m]] += (scale * self.at.lin[m] * f[3]).sum();
        }
    }
}

impl GaussPoint {
    /// (r', ṙ' and θ̇, r̈' and θ̈) at this point.
    fn rotary_state(
        &self,
        q: &ElementVector,
        qd: &ElementVector,
        qdd: &ElementVector,
    ) -> ([f64; 3], [f64; 4], [f64; 4]) {
        (self.at.slope(q), self.with_spin(qd), self.with_spin(qdd))
    }

    /// Bv = ∂v/∂q̇_e (4×14); its first three rows are also ∂r'/∂q_e.
    fn rotary_map(&self) -> nalgebra::SMatrix<f64, 4, ELEMENT_DOFS> {
        let mut b = nalgebra::SMatrix::<f64, 4, ELEMENT_DOFS>::zeros();
        for (k, &slot) in SLOTS.iter().enumerate() {
            for i in 0..3 {
                b[(i, slot + i)] = self.at.ds[k];
            }
        }
        b[(3, THETA[0])] = self.at.lin[0];
        b[(3, THETA[1])] = self.at.lin[1];
        b
    }
}

/// f = m v̇ + Σ_k ṙ'_k ∂_k m v − ½ [i < 3] vᵀ ∂_i m v, from m and its first derivatives dm[k].
fn rotary_force_from_metric(
    m: &Metric<f64>,
    dm: &[Metric<f64>; 3],
    v: &[f64; 4],
    vd: &[f64; 4],
) -> [f64; 4] {
    std::array::from_fn(|i| {
        let mut f = 0.0;
        for j in 0..4 {
            f += m[i][j] * vd[j];
            for (k, dmk) in dm.iter().enumerate() {
                f += v[k] * dmk[i][j] * v[j];
            }
        }
        if i < 3 {
            f -= 0.5 * quad(&dm[i], v);
        }
        f
    })
}

fn quad(m: &Metric<f64>, v: &[f64; 4]) -> f64 {
    (0..4)
        .map(|p| (0..4).map(|r| v[p] * m[p][r] * v[r]).sum::<f64>())
        .sum()
}

/// The rotary inertia force per length at a Gauss point in closed form (Eqs. 9, 11), with
/// v = (ṙ', θ̇) and v̇ = (r̈', θ̈): for the diametral part f = ρJ [P r̈'/A − 2D P ṙ'/A²]
/// (A = |r'|², D = r'·ṙ', P = I − r'r'ᵀ/A); for the spin part f_θ = ρJ_p ω̇ and
/// f = ρJ_p [ω̇ g + ω (F4 − Gᵀ) ṙ'] with ω = θ̇ + g·ṙ', F4 = ∂g/∂r'. The dual-number force of
/// [`Element::add_inertia_force_dual`] is the reference.
#[inline(always)]
pub(super) fn rotary_force(
    s: &Slope,
    v: &[F4; 4],
    vd: &[F4; 4],
    fr: &GaussFrame<F4>,
    p: &SectionProps,
) -> [F4; 4] {
    use crate::lanes::dot;
    let ip = p.polar_inertia;
    let id = 0.5 * ip;
    let (a, inv_aa, c, h, grad_c) = (&s.a, s.inv_aa, s.c, &s.h, &s.grad_c);
    let u = [v[0], v[1], v[2]];
    let acc = [vd[0], vd[1], vd[2]];
    let d = dot(a, &u);
    let aacc = dot(a, &acc);
    let hu = dot(h, &u);
    let omega = v[3] + c * hu;
    let cu = dot(grad_c, &u);
    let (tu, n1u) = (dot(&fr.t, &u), dot(&fr.n1, &u));
    let omega_dot = vd[3] + c * dot(h, &acc) + hu * cu;
    let mut out = [F4::default(); 4];
    for i in 0..3 {
        let diametral = id
            * inv_aa
            * ((acc[i] - a[i] * aacc * inv_aa) - 2.0 * d * (u[i] - a[i] * d * inv_aa) * inv_aa);
        let skew = h[i] * cu - grad_c[i] * hu + 2.0 * c * (fr.n1[i] * tu - fr.t[i] * n1u);
        out[i] = diametral + ip * (omega_dot * c * h[i] + omega * skew);
    }
    out[3] = ip * omega_dot;
    out
}

impl Element {
    /// The inertia force with the metric's derivatives by first-order dual numbers: the
    /// reference the closed form is checked and benchmarked against.
    pub fn add_inertia_force_dual(
        &self,
        q: &ElementVector,
        qd: &ElementVector,
        qdd: &ElementVector,
        f: &mut ElementVector,
    ) {
        self.add_translational_inertia(qdd, f);
        for g in &self.gauss {
            let (a, v, vd) = g.rotary_state(q, qd, qdd);
            let md = rotary_metric(&crate::autodiff::seed1(&a), &g.frame, &self.props);
            let m = md.map(|r| r.map(|x: crate::autodiff::Dual<f64, 3>| x.re));
            let dm: [Metric<f64>; 3] = std::array::from_fn(|k| md.map(|r| r.map(|x| x.eps[k])));
            g.scatter_rotary(&rotary_force_from_metric(&m, &dm, &v, &vd), g.w, f);
        }
    }

    /// Adds the inertia force to `f` and its exact Jacobian
    /// c_acc ∂f/∂q̈ + c_vel ∂f/∂q̇ + c_pos ∂f/∂q to `k`.
    pub fn add_inertia_tangent(
        &self,
        q: &ElementVector,
        qd: &ElementVector,
        qdd: &ElementVector,
        [c_acc, c_vel, c_pos]: [f64; 3],
        f: &mut ElementVector,
        k: &mut ElementMatrix,
    ) {
        self.add_translational_inertia(qdd, f);
        for (i, &si) in SLOTS.iter().enumerate() {
            for (j, &sj) in SLOTS.iter().enumerate() {
                for d in 0..3 {
                    k[(si + d, sj + d)] += c_acc * self.mass[i][j];
                }
            }
        }
        for g in &self.gauss {
            let (a, v, vd) = g.rotary_state(q, qd, qdd);
            let md = rotary_metric(&crate::autodiff::seed2(&a), &g.frame, &self.props);
            let m = md.map(|r| r.map(|x| x.re.re));
            let dm: [Metric<f64>; 3] = std::array::from_fn(|l| md.map(|r| r.map(|x| x.re.eps[l])));
            let ddm: [[Metric<f64>; 3]; 3] = std::array::from_fn(|l| {
                std::array::from_fn(|kk| md.map(|r| r.map(|x| x.eps[l].eps[kk])))
            });
            g.scatter_rotary(&rotary_force_from_metric(&m, &dm, &v, &vd), g.w, f);
            // ∂f/∂v
            let gyro = nalgebra::SMatrix::<f64, 4, 4>::from_fn(|i, l| {
                let mut s = 0.0;
                for kk in 0..3 {
                    s += v[kk] * dm[kk][i][l];
                }
                if l < 3 {
                    s += (0..4).map(|j| dm[l][i][j] * v[j]).sum::<f64>();
                }
                if i < 3 {
                    s -= (0..4).map(|r| dm[i][l][r] * v[r]).sum::<f64>();
                }
                s
            });
            // ∂f/∂r'
            let kpos = nalgebra::SMatrix::<f64, 4, 3>::from_fn(|i, l| {
                let mut s = 0.0;
                for j in 0..4 {
                    s += dm[l][i][j] * vd[j];
                    for kk in 0..3 {
                        s += v[kk] * ddm[l][kk][i][j] * v[j];
                    }
                }
                if i < 3 {
                    s -= 0.5 * quad(&ddm[l][i], &v);
                }
                s
            });
            let mass = nalgebra::SMatrix::<f64, 4, 4>::from_fn(|i, j| m[i][j]);
            let bv = g.rotary_map();
            let ba = bv.fixed_rows::<3>(0);
            let bvt = bv.transpose();
            *k += bvt * (mass * (c_acc * g.w) + gyro * (c_vel * g.w)) * bv
                + bvt * (kpos * (c_pos * g.w)) * ba;
        }
    }

    /// Kinetic energy T_e (Eq. 9).
    pub fn kinetic_energy(&self, q: &ElementVector, qd: &ElementVector) -> f64 {
        let mut t = 0.0;
        for (i, &si) in SLOTS.iter().enumerate() {
            for (j, &sj) in SLOTS.iter().enumerate() {
                for d in 0..3 {
                    t += 0.5 * self.mass[i][j] * qd[si + d] * qd[sj + d];
                }
            }
        }
        for g in &self.gauss {
            let (a, v, _) = g.rotary_state(q, qd, qd);
            t += 0.5 * g.w * quad(&rotary_metric(&a, &g.frame, &self.props), &v);
        }
        t
    }

    pub(super) fn add_translational_inertia(&self, qdd: &ElementVector, f: &mut ElementVector) {
        for (i, &si) in SLOTS.iter().enumerate() {
            for (j, &sj) in SLOTS.iter().enumerate() {
                for d in 0..3 {
                    f[si + d] += self.mass[i][j] * qdd[sj + d];
                }
            }
        }
    }
}
