//! The assembled iteration matrix of the string model (elements, top-frame transform, frozen
//! Rayleigh damping, nodal moment) against finite differences of the assembled residual, and
//! buoyancy in the hook load.

mod common;
use common::*;
use drillstring::solver::{Dynamics, solve_statics};
use drillstring::string::{DrillString, FIRST_FREE, Material, MeshRule};
use drillstring::system::{Model, StringParams};
use drillstring::well::{Station, Vec3, WellPath};

fn curved_model() -> (Model, Vec<f64>) {
    let path = WellPath::from_survey(&[
        Station::from_degrees(0.0, 20.0, 30.0),
        Station::from_degrees(200.0, 35.0, 50.0),
    ])
    .unwrap();
    let sections = [
        tube(0.1492, 0.1274, 40.0, Some(36.9)),
        tube(0.2032, 0.0714, 20.0, None),
    ];
    let string = DrillString::mesh(
        &sections,
        &Material::default(),
        &path,
        100.0,
        &MeshRule::uniform(12.0),
    )
    .unwrap();
    let q = string.reference_coordinates(&path);
    let model = Model::new(string, &path, StringParams::default());
    let tip = model.string().nodes() - 1;
    (
        model.with_nodal_moment(tip, Vec3::new(300.0, -200.0, 100.0)),
        q,
    )
}

#[test]
fn assembled_iteration_matrix_matches_finite_differences() {
    let (mut model, q0) = curved_model();
    let n = q0.len();
    let perturb = |scale: f64, seed: f64| -> Vec<f64> {
        (0..n)
            .map(|k| scale * ((k as f64 + 1.0) * seed).sin())
            .collect()
    };
    let q: Vec<f64> = q0
        .iter()
        .zip(perturb(0.01, 0.77))
        .map(|(a, b)| a + b)
        .collect();
    model.freeze_damping(&q);
    let mut v = perturb(0.3, 1.31);
    for k in 0..model.string().nodes() {
        v[7 * k + 3] += 5.0;
    }
    let a = perturb(2.0, 0.53);
    let w = 1.3;
    let pattern = model.pattern().clone();
    let m = pattern.n;
    for (name, scales, h) in [
        ("∂/∂a", [1.0, 0.0, 0.0], 1e-3),
        ("∂/∂v", [0.0, 1.0, 0.0], 1e-5),
        ("∂/∂q", [0.0, 0.0, 1.0], 1e-7),
    ] {
        let mut values = vec![0.0; pattern.nnz()];
        let n_all = q.len();
        let (mut i, mut f) = (vec![0.0; n_all], vec![0.0; n_all]);
        model.evaluate(
            0.0,
            &q,
            &v,
            &a,
            &mut i,
            &mut f,
            Some(tangent(&mut values, scales, w)),
        );
        let dense = dense(&pattern, &values);
        let (mut worst, mut scale) = (0.0_f64, 0.0_f64);
        for c in 0..m {
            let shifted = |d: f64| {
                let (mut qq, mut vv, mut aa) = (q.clone(), v.clone(), a.clone());
                let target = match scales {
                    [1.0, _, _] => &mut aa,
                    [_, 1.0, _] => &mut vv,
                    _ => &mut qq,
                };
                target[FIRST_FREE + c] += d;
                (qq, vv, aa)
            };
            let (qp, vp, ap) = shifted(h);
            let (qm, vm, am) = shifted(-h);
            let rp = residual(&mut model, &qp, &vp, &ap, w);
            let rm = residual(&mut model, &qm, &vm, &am, w);
            for r in 0..m {
                let fd = (rp[r] - rm[r]) / (2.0 * h);
                worst = worst.max((fd - dense[r * m + c]).abs());
                scale = scale.max(fd.abs());
            }
        }
        assert!(
            worst <= 1e-5 * scale,
            "{name}: error {worst:e} vs scale {scale:e}"
        );
    }
}

/// Hook load of a hanging pipe in mud: the buoyed weight (m − ρ_mud A_steel) g L within 0.5 %.
#[test]
fn buoyancy_reduces_the_hook_load() {
    let (od, id, l, mass, mud) = (0.1492, 0.1274, 3000.0, 36.9, 1200.0);
    let params = StringParams {
        mud_density: mud,
        ..Default::default()
    };
    let path = straight_path(0.0, 0.0);
    let (mut model, mut q) = uniform_model(&path, tube(od, id, l, Some(mass)), 47.5, params);
    let rest = vec![0.0; q.len()];
    solve_statics(&mut model, 0.0, &mut q, &rest, 0.25, &mut |_| {}).unwrap();
    let zero = vec![0.0; q.len()];
    let hook = -model.top_reaction(&q, &zero, &zero)[2];
    let steel = std::f64::consts::PI / 4.0 * (od * od - id * id);
    let exact = (mass - mud * steel) * params.gravity * l;
    assert!(
        (hook - exact).abs() / exact < 0.005,
        "hook {hook} vs buoyed weight {exact}"
    );
}
