//! Rigid-body motion produces no elastic force; a rigid rotation of a bent configuration leaves
//! the strain energy unchanged (docs/architecture.md, "Where the tests live").

mod common;
use common::*;
use drillstring::beam::SectionProps;
use drillstring::string::{DrillString, Material, MeshRule};
use drillstring::system::Model;
use drillstring::well::Vec3;
use nalgebra::{Rotation3, Unit};

fn elastic(model: &Model, q: &[f64]) -> (f64, Vec<f64>) {
    let s = &model.string();
    let mut f = vec![0.0; q.len()];
    let mut energy = 0.0;
    for (e, el) in s.elements.iter().enumerate() {
        let (qe, rest) = (s.gather(e, q), [0.0; 14]);
        let (mut fi, mut fe) = ([0.0; 14], [0.0; 14]);
        el.add_forces(&qe, &rest, &rest, &mut fi, &mut fe);
        energy += el.strain_energy(&qe);
        s.scatter(e, &fe, &mut f);
    }
    (energy, f)
}

/// Translating and spinning a straight string as a whole: elastic force zero to round-off
/// (relative to EA), in three orientations.
#[test]
fn rigid_translation_and_spin_are_force_free() {
    for (inc, azi) in [(0.0, 0.0), (45.0, 30.0), (90.0, 60.0)] {
        let path = straight_path(inc, azi);
        let (model, mut q) =
            uniform_model(&path, tube(0.1492, 0.1274, 300.0, None), 30.0, weightless());
        let ea = model.string().elements[0].props.ea;
        for i in 0..model.string().nodes() {
            for (k, d) in [12.3, -4.5, 7.7].iter().enumerate() {
                q[7 * i + k] += d;
            }
            q[7 * i + 3] += 123.4;
        }
        let (energy, f) = elastic(&model, &q);
        let worst = f.iter().fold(0.0_f64, |a, x| a.max(x.abs()));
        assert!(worst <= 1e-9 * ea, "inc {inc}: |Q_e| {worst} N");
        assert!(energy.abs() <= 1e-12 * ea * 300.0, "inc {inc}: U {energy}");
    }
}

/// A bent, stretched, twisted configuration (nodes on a helix-like curve).
fn bent_configuration(n: usize, le: f64) -> Vec<f64> {
    let mut q = vec![0.0; 7 * (n + 1)];
    let curve = |s: f64| Vec3::new(3.0 * (s / 40.0).sin(), 0.02 * s * s / 40.0, 1.01 * s);
    let slope = |s: f64| Vec3::new(3.0 / 40.0 * (s / 40.0).cos(), 0.04 * s / 40.0, 1.01);
    for i in 0..=n {
        let s = i as f64 * le;
        q[7 * i..7 * i + 3].copy_from_slice(curve(s).as_slice());
        q[7 * i + 3] = 0.01 * s + 0.001 * s * s;
        q[7 * i + 4..7 * i + 7].copy_from_slice(slope(s).as_slice());
    }
    q
}

fn rotate(q: &[f64], r: &Rotation3<f64>) -> Vec<f64> {
    let mut out = q.to_vec();
    for i in 0..q.len() / 7 {
        for off in [0, 4] {
            let b = 7 * i + off;
            let v = r * Vec3::new(q[b], q[b + 1], q[b + 2]);
            out[b..b + 3].copy_from_slice(v.as_slice());
        }
    }
    out
}

/// Energy of a free-floating chain of elements in global coordinates (no top transform).
fn chain_energy(string: &DrillString, q: &[f64]) -> f64 {
    string
        .elements
        .iter()
        .enumerate()
        .map(|(e, el)| {
            let mut qe = [0.0; 14];
            qe.copy_from_slice(&q[7 * e..7 * e + 14]);
            el.strain_energy(&qe)
        })
        .sum()
}

#[test]
fn rigid_rotation_leaves_strain_energy_unchanged() {
    let path = straight_path(0.0, 0.0);
    let mesh = |gj_free: bool| {
        let mut s = DrillString::mesh(
            &[tube(0.127, 0.11196, 120.0, None)],
            &Material::default(),
            &path,
            120.0,
            &MeshRule::uniform(10.0),
        )
        .unwrap();
        if gj_free {
            for el in &mut s.elements {
                el.props = SectionProps {
                    gj: 0.0,
                    ..el.props
                };
            }
        }
        s
    };
    let q = bent_configuration(12, 10.0);
    // Bending and stretching are frame-free: any rotation.
    let string = mesh(true);
    let u0 = chain_energy(&string, &q);
    let axis = Unit::new_normalize(Vec3::new(0.3, -0.7, 0.2));
    for angle in [0.3, 1.7, -2.9] {
        let u = chain_energy(
            &string,
            &rotate(&q, &Rotation3::from_axis_angle(&axis, angle)),
        );
        assert!((u - u0).abs() <= 1e-10 * u0, "bending/axial: {u} vs {u0}");
    }
    // The twist is measured with Euler angles in the path frame (T = z, N1 = x, N2 = y here);
    // a rotation about N2 shifts the yaw by a constant and leaves the full energy unchanged.
    let string = mesh(false);
    let u0 = chain_energy(&string, &q);
    for angle in [0.2, -0.4] {
        let r = Rotation3::from_axis_angle(&Vec3::y_axis(), angle);
        let u = chain_energy(&string, &rotate(&q, &r));
        assert!((u - u0).abs() <= 1e-10 * u0, "with twist: {u} vs {u0}");
    }
}
