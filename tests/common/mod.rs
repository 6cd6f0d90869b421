//! Builders shared by the validation tests.
#![allow(dead_code)]

use drillstring::simulation::{Outputs, Simulation};
use drillstring::solver::{Dynamics, SparsePattern, Tangent};
use drillstring::string::FIRST_FREE;
use drillstring::string::{DrillString, Material, MeshRule, SectionSpec};
use drillstring::system::{Model, StringParams};
use drillstring::well::{Station, Vec3, WellPath};

/// A straight hole from the rig floor at inclination `inc_deg` and azimuth `azi_deg`.
pub fn straight_path(inc_deg: f64, azi_deg: f64) -> WellPath {
    WellPath::from_survey(&[
        Station::from_degrees(0.0, inc_deg, azi_deg),
        Station::from_degrees(10_000.0, inc_deg, azi_deg),
    ])
    .unwrap()
}

/// A uniform tube; mass and polar inertia from the steel density when not given.
pub fn tube(od: f64, id: f64, length: f64, mass: Option<f64>) -> SectionSpec {
    SectionSpec {
        name: "pipe".into(),
        od,
        id,
        length,
        mass_per_length: mass,
        inertia_per_length: None,
        motor: None,
    }
}

/// A model of one section hanging from the rig floor (top node at md 0), and its reference q.
pub fn uniform_model(
    path: &WellPath,
    section: SectionSpec,
    max_element_length: f64,
    params: StringParams,
) -> (Model, Vec<f64>) {
    let length = section.length;
    let string = DrillString::mesh(
        &[section],
        &Material::default(),
        path,
        length,
        &MeshRule::uniform(max_element_length),
    )
    .unwrap();
    let q = string.reference_coordinates(path);
    (Model::new(string, path, params), q)
}

/// No gravity, no damping.
pub fn weightless() -> StringParams {
    StringParams {
        gravity: 0.0,
        mud_density: 0.0,
        rayleigh_alpha: 0.0,
        rayleigh_beta: 0.0,
    }
}

/// Position of node i.
pub fn node_position(q: &[f64], i: usize) -> Vec3 {
    Vec3::new(q[7 * i], q[7 * i + 1], q[7 * i + 2])
}

/// E J of a tube with E = 210 GPa.
pub fn bending_stiffness(od: f64, id: f64) -> f64 {
    210e9 * std::f64::consts::PI / 64.0 * (od.powi(4) - id.powi(4))
}

/// The free rows of I + w F at (q, q̇, q̈): the residual whose Jacobian the iteration matrix is.
pub fn residual(model: &mut Model, q: &[f64], v: &[f64], a: &[f64], w: f64) -> Vec<f64> {
    let n = q.len();
    let (mut i, mut f) = (vec![0.0; n], vec![0.0; n]);
    model.evaluate(0.0, q, v, a, &mut i, &mut f, None);
    (FIRST_FREE..n).map(|k| i[k] + w * f[k]).collect()
}

/// A sparse matrix's values as a dense row-major matrix.
pub fn dense(pattern: &SparsePattern, values: &[f64]) -> Vec<f64> {
    let m = pattern.n;
    let mut d = vec![0.0; m * m];
    for c in 0..m {
        for p in pattern.col_ptr[c]..pattern.col_ptr[c + 1] {
            d[pattern.row_idx[p] * m + c] += values[p];
        }
    }
    d
}

/// The whole iteration matrix c_acc ∂I/∂q̈ + c_vel ∂I/∂q̇ + c_pos ∂I/∂q + w (…∂F…) into `values`,
/// `c` = [c_acc, c_vel, c_pos].
pub fn tangent(values: &mut [f64], c: [f64; 3], w: f64) -> Tangent<'_> {
    Tangent {
        values,
        c_acc: c[0],
        c_vel: c[1],
        c_pos: c[2],
        w,
        elements: true,
    }
}

/// Steps of 2 ms for `seconds` at the inputs in effect, the outputs after each.
pub fn steps_of_2ms(sim: &mut Simulation, seconds: f64) -> Vec<Outputs> {
    let n = (seconds / 2e-3).round() as usize;
    (0..n)
        .map(|_| {
            sim.step(2e-3).unwrap();
            sim.outputs()
        })
        .collect()
}
