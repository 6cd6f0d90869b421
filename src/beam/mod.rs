//! One ANCF beam element with an axial rotation coordinate (docs/physics.md, "Element
//! kinematics", "Strains", "Energies, mass and forces").
//!
//! Element coordinates `q_e = [r_α, θ_α, r'_α, r_β, θ_β, r'_β]` (14). The translational mass is
//! constant. The rotary (spin and diametral) inertia force and the elastic force are computed in
//! closed form ([`Element::add_forces`]); their tangents come from the kinetic metric and the
//! strain-energy density, written once and differentiated exactly with [`crate::autodiff`].

#![deny(missing_docs)]

mod elastic;
mod inertia;
mod shape;

pub use shape::{GAUSS, MaterialPoint, hermite};

use crate::lanes::{F4, array3, dot, transpose};
use crate::well::PathPoint;

/// Coordinates per node: position (3), axial rotation (1), slope (3).
pub const NODE_DOFS: usize = 7;
/// Coordinates per element.
pub const ELEMENT_DOFS: usize = 2 * NODE_DOFS;
/// Offsets of the four vector slots r_α, r'_α, r_β, r'_β in `q_e`; the Hermite shape function
/// S_k multiplies slot k.
pub const SLOTS: [usize; 4] = [0, 4, 7, 11];
/// Offsets of θ_α and θ_β in `q_e`.
pub const THETA: [usize; 2] = [3, 10];

/// 14×14 element matrix.
pub type ElementMatrix = nalgebra::SMatrix<f64, ELEMENT_DOFS, ELEMENT_DOFS>;
/// 14-vector of element coordinates or forces.
pub type ElementVector = [f64; ELEMENT_DOFS];

/// Cross-section properties per unit length (SI).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SectionProps {
    /// Axial stiffness EA (N).
    pub ea: f64,
    /// Bending stiffness EJ (N·m²), equal about both axes (circular section).
    pub ej: f64,
    /// Torsional stiffness GJ_t (N·m²).
    pub gj: f64,
    /// Mass per length ρA (kg/m).
    pub mass: f64,
    /// Polar mass moment of inertia per length ρJ_p (kg·m).
    pub polar_inertia: f64,
    /// Outer radius (m).
    pub outer_radius: f64,
}

impl SectionProps {
    /// Properties of a tube od/id (id = 0: solid) of a material E, ν; mass and polar inertia
    /// per length default to the tube's own from `density` when not given.
    pub fn tube(
        od: f64,
        id: f64,
        e: f64,
        nu: f64,
        density: f64,
        mass_per_length: Option<f64>,
        inertia_per_length: Option<f64>,
    ) -> Self {
        let area = std::f64::consts::PI / 4.0 * (od * od - id * id);
        let j = std::f64::consts::PI / 64.0 * (od.powi(4) - id.powi(4));
        let g = e / (2.0 * (1.0 + nu));
        SectionProps {
            ea: e * area,
            ej: e * j,
            gj: g * 2.0 * j,
            mass: mass_per_length.unwrap_or(density * area),
            polar_inertia: inertia_per_length.unwrap_or(density * 2.0 * j),
            outer_radius: od / 2.0,
        }
    }
}

/// The planned path's frame at a Gauss point, fixed to the material point (Lagrangian): T, N1,
/// N2, their derivatives along s, and the Darboux vector; `GaussFrame<F4>` holds the frames of
/// an element's Gauss points side by side.
#[derive(Clone, Copy, Debug)]
pub struct GaussFrame<S = f64> {
    /// Tangent T.
    pub t: [S; 3],
    /// First normal N1.
    pub n1: [S; 3],
    /// Second normal N2 = T × N1.
    pub n2: [S; 3],
    /// dT/ds = Ω × T.
    pub dt: [S; 3],
    /// dN1/ds = Ω × N1.
    pub dn1: [S; 3],
    /// The Darboux vector Ω.
    pub omega: [S; 3],
}

impl GaussFrame {
    /// The frame of the planned path at a path point.
    pub fn from_path(p: &PathPoint) -> Self {
        let arr = |v: nalgebra::Vector3<f64>| [v.x, v.y, v.z];
        GaussFrame {
            t: arr(p.tangent),
            n1: arr(p.normal1),
            n2: arr(p.normal2),
            dt: arr(p.darboux.cross(&p.tangent)),
            dn1: arr(p.darboux.cross(&p.normal1)),
            omega: arr(p.darboux),
        }
    }
}

/// Shape data and frame at one quadrature point; `GaussPoint<F4>` holds an element's four side
/// by side, one lane each, for the residual kernel.
#[derive(Clone, Copy, Debug)]
struct GaussPoint<S = f64> {
    /// Quadrature weight times the Jacobian l_e/2.
    w: S,
    at: MaterialPoint<S>,
    frame: GaussFrame<S>,
}

impl GaussPoint<F4> {
    fn lanes(gauss: &[GaussPoint; 4]) -> Self {
        let vec3 = |f: fn(&GaussFrame) -> [f64; 3]| transpose(gauss.map(|g| f(&g.frame)));
        GaussPoint {
            w: F4(gauss.map(|g| g.w)),
            at: MaterialPoint::lanes(&gauss.map(|g| g.at)),
            frame: GaussFrame {
                t: vec3(|f| f.t),
                n1: vec3(|f| f.n1),
                n2: vec3(|f| f.n2),
                dt: vec3(|f| f.dt),
                dn1: vec3(|f| f.dn1),
                omega: vec3(|f| f.omega),
            },
        }
    }
}

/// One beam element of reference length `le`, straight in its stress-free state.
#[derive(Clone, Debug)]
pub struct Element {
    /// Reference length l_e (m).
    pub le: f64,
    /// Cross-section properties.
    pub props: SectionProps,
    gauss: [GaussPoint; GAUSS.len()],
    /// The same four side by side.
    lanes: GaussPoint<F4>,
    /// ρA ∫ S_i S_j ds: the constant translational mass, per slot pair (times I₃).
    mass: [[f64; 4]; 4],
    /// ∫ S_k ds: the consistent load of a uniform distributed force.
    load: [f64; 4],
}

impl Element {
    /// An element whose Gauss points carry the path frames `frame_at(s)` at arc length s ∈ [0, le].
    pub fn new(le: f64, props: SectionProps, frame_at: impl Fn(f64) -> GaussFrame) -> Self {
        let gauss = GAUSS.map(|(xi, wq)| GaussPoint {
            w: wq * le / 2.0,
            at: MaterialPoint::new(xi, le),
            frame: frame_at((1.0 + xi) * le / 2.0),
        });
        let mut mass = [[0.0; 4]; 4];
        let mut load = [0.0; 4];
        for g in &gauss {
            for (i, row) in mass.iter_mut().enumerate() {
                load[i] += g.w * g.at.s[i];
                for (m, sj) in row.iter_mut().zip(g.at.s) {
                    *m += g.w * props.mass * g.at.s[i] * sj;
                }
            }
        }
        Element {
            le,
            props,
            lanes: GaussPoint::lanes(&gauss),
            gauss,
            mass,
            load,
        }
    }

    /// Consistent nodal forces of a uniform force per length `w` (e.g. weight).
    pub fn distributed_load(&self, w: [f64; 3]) -> ElementVector {
        let mut f = [0.0; ELEMENT_DOFS];
        for (k, &slot) in SLOTS.iter().enumerate() {
            for i in 0..3 {
                f[slot + i] = self.load[k] * w[i];
            }
        }
        f
    }
}

/// What the elastic and the inertia kernel both need of the slope a = r' at a Gauss point: its
/// components (x, y, z) in the path frame, |a|, and the twist coefficient c = z/(|a| ρ²) of
/// ω_t = θ̇ + c h·ṙ' (ρ² = x² + y², h = x N1 − y T) with its gradient ∇c (docs/physics.md,
/// "Strains" and "Energies, mass and forces").
/// One lane per Gauss point.
struct Slope {
    a: [F4; 3],
    aa: F4,
    n: F4,
    inv_n: F4,
    inv_aa: F4,
    x: F4,
    y: F4,
    c: F4,
    h: [F4; 3],
    grad_c: [F4; 3],
}

impl Slope {
    #[inline(always)]
    fn new(a: [F4; 3], fr: &GaussFrame<F4>) -> Self {
        let aa = dot(&a, &a);
        let n = aa.sqrt();
        let (x, y, z) = (dot(&a, &fr.t), dot(&a, &fr.n1), dot(&a, &fr.n2));
        // Reciprocals once instead of a division per term.
        let (inv_n, inv_aa, inv_rho2) = (1.0 / n, 1.0 / aa, 1.0 / (x * x + y * y));
        let inv_n_rho2 = inv_n * inv_rho2;
        // ∇c = N2/(n ρ²) − z a/(n³ ρ²) − 2 z (x T + y N1)/(n ρ⁴)
        let grad_c = array3(|i| {
            inv_n_rho2
                * (fr.n2[i] - z * a[i] * inv_aa - 2.0 * z * (x * fr.t[i] + y * fr.n1[i]) * inv_rho2)
        });
        Slope {
            a,
            aa,
            n,
            inv_n,
            inv_aa,
            x,
            y,
            c: z * inv_n_rho2,
            h: array3(|i| x * fr.n1[i] - y * fr.t[i]),
            grad_c,
        }
    }
}

impl Element {
    /// Adds the inertia force M(q) q̈ + (quadratic-velocity terms) (Eqs. 9, 11) to `fi` and the
    /// elastic force Q_e = ∂U_e/∂q (Eq. 12) to `fe`, in closed form, the Gauss points in lanes
    /// sharing the slope's geometry. With q̇ = q̈ = 0, `fe` alone is the elastic force; with
    /// any rates `fi` alone is the inertia force. The dual-number forces are the reference.
    #[inline(always)]
    pub fn add_forces(
        &self,
        q: &ElementVector,
        qd: &ElementVector,
        qdd: &ElementVector,
        fi: &mut ElementVector,
        fe: &mut ElementVector,
    ) {
        self.add_translational_inertia(qdd, fi);
        let twist_rate = (q[THETA[1]] - q[THETA[0]]) / self.le;
        let g = &self.lanes;
        let slope = Slope::new(g.at.slope(q), &g.frame);
        let b = g.at.slope_derivative(q);
        let grad = elastic::gradient(&slope, &b, twist_rate, &g.frame, &self.props);
        g.scatter_strain(&grad, g.w, self.le, fe);
        let (v, vd) = (g.with_spin(qd), g.with_spin(qdd));
        let f = inertia::rotary_force(&slope, &v, &vd, &g.frame, &self.props);
        g.scatter_rotary(&f, g.w, fi);
    }
}
