//! Mass imbalance: string sections whose mass centre sits a distance e off the pipe axis (a bent
//! or worn collar, an eccentric stabilizer), carried as the inertia force of the eccentric mass
//! (docs/physics.md, "Mass imbalance").

#![deny(missing_docs)]

use crate::beam::{ELEMENT_DOFS, ElementMatrix, ElementVector, GAUSS, SLOTS, THETA, hermite};
use crate::string::DrillString;
use crate::well::{Vec3, WellPath};

/// A Gauss point of an eccentric element: shape values, quadrature weight times ds/dξ, and the
/// path normals the mass centre's angle θ is measured from.
#[derive(Clone, Copy, Debug)]
struct GaussPoint {
    s: [f64; 4],
    lin: [f64; 2],
    weight: f64,
    n1: Vec3,
    n2: Vec3,
}

/// One eccentric element: its index, m e per unit length (kg) and its Gauss points.
#[derive(Clone, Debug)]
struct Eccentric {
    element: usize,
    me: f64,
    points: [GaussPoint; 4],
}

/// The eccentric elements of a string.
#[derive(Clone, Debug)]
pub struct Imbalance {
    elements: Vec<Eccentric>,
}

impl Imbalance {
    /// The elements whose section has a nonzero `eccentricity(section)` (m); None if there are
    /// none. The mass centre lies at e (N1 cos θ + N2 sin θ) from the axis, N1 and N2 the path
    /// normals at the element's Gauss points in the reference, θ the axial rotation coordinate.
    pub fn new(
        string: &DrillString,
        path: &WellPath,
        eccentricity: impl Fn(usize) -> f64,
    ) -> Option<Self> {
        let elements: Vec<Eccentric> = string
            .elements
            .iter()
            .enumerate()
            .filter_map(|(e, el)| {
                let ecc = eccentricity(string.element_section[e]);
                (ecc != 0.0).then(|| Eccentric {
                    element: e,
                    me: el.props.mass * ecc,
                    points: GAUSS.map(|(xi, w)| {
                        let frame = path.at(string.node_md[e] + (1.0 + xi) * el.le / 2.0);
                        GaussPoint {
                            s: hermite(xi, el.le).0,
                            lin: [(1.0 - xi) / 2.0, (1.0 + xi) / 2.0],
                            weight: w * el.le / 2.0,
                            n1: frame.normal1,
                            n2: frame.normal2,
                        }
                    }),
                })
            })
            .collect();
        (!elements.is_empty()).then_some(Imbalance { elements })
    }

    /// Adds the eccentric masses' inertia force to `inertia` (the part the centre line's mass does
    /// not carry), and its Jacobian c_acc ∂/∂q̈ + c_vel ∂/∂q̇ + c_pos ∂/∂q if `tangent` gives the
    /// matrix and (c_acc, c_vel, c_pos).
    pub fn add_inertia(
        &self,
        string: &DrillString,
        (q, v, a): (&[f64], &[f64], &[f64]),
        inertia: &mut [f64],
        mut tangent: Option<(&mut [f64], [f64; 3])>,
    ) {
        for ecc in &self.elements {
            let e = ecc.element;
            let (qe, ve, ae) = (
                string.gather(e, q),
                string.gather(e, v),
                string.gather(e, a),
            );
            let mut fe: ElementVector = [0.0; ELEMENT_DOFS];
            let mut k = ElementMatrix::zeros();
            for p in &ecc.points {
                let at = |x: &ElementVector| p.lin[0] * x[THETA[0]] + p.lin[1] * x[THETA[1]];
                let [g, dg_dangle, dg_dspin, dg_dacc] =
                    eccentric_inertia(ecc.me, p, at(&qe), at(&ve), at(&ae));
                let coefficients = tangent.as_ref().map(|t| t.1);
                for (kk, &slot) in SLOTS.iter().enumerate() {
                    let ws = p.s[kk] * p.weight;
                    for i in 0..3 {
                        fe[slot + i] += ws * g[i];
                    }
                    let Some([c_acc, c_vel, c_pos]) = coefficients else {
                        continue;
                    };
                    for (m, &col) in THETA.iter().enumerate() {
                        for i in 0..3 {
                            let d = c_pos * dg_dangle[i] + c_vel * dg_dspin[i] + c_acc * dg_dacc[i];
                            k[(slot + i, col)] += ws * p.lin[m] * d;
                        }
                    }
                }
            }
            string.scatter(e, &fe, inertia);
            if let Some((values, _)) = tangent.as_mut() {
                string.scatter_matrix(e, &k, values);
            }
        }
    }
}

/// The eccentric mass's inertia force per length beyond the centre line's, g = m e (θ̈ d′ − θ̇² d)
/// with d = N1 cos θ + N2 sin θ and d′ = ∂d/∂θ (docs/physics.md [P30]): minus the centrifugal
/// force m e θ̇² d and the tangential m e θ̈ d′. Returns g and its derivatives in θ, θ̇ and θ̈.
fn eccentric_inertia(me: f64, p: &GaussPoint, angle: f64, spin: f64, acc: f64) -> [Vec3; 4] {
    let (s, c) = angle.sin_cos();
    let d = p.n1 * c + p.n2 * s;
    let dp = p.n2 * c - p.n1 * s;
    [
        (dp * acc - d * (spin * spin)) * me,
        (-d * acc - dp * (spin * spin)) * me,
        d * (-2.0 * me * spin),
        dp * me,
    ]
}
