//! Every element tangent against central finite differences, and the inertia force against
//! the power balance dT/dt = q̇ᵀ f_inertia of Lagrangian mechanics.

use drillstring::beam::{
    ELEMENT_DOFS, Element, ElementMatrix, ElementVector, GaussFrame, SectionProps,
};
use drillstring::well::{Station, WellPath};

/// A 9.5 m drill-pipe element on a curved, inclined stretch of path, in a deformed, twisted,
/// stretched and moving state.
fn setup() -> (Element, ElementVector, ElementVector, ElementVector) {
    let path = WellPath::from_survey(&[
        Station::from_degrees(0.0, 10.0, 20.0),
        Station::from_degrees(300.0, 50.0, 80.0),
    ])
    .unwrap();
    let props = SectionProps::tube(0.1492, 0.1274, 210e9, 0.3, 7850.0, Some(36.9), Some(0.178));
    let md0 = 120.0;
    let el = Element::new(9.5, props, |s| GaussFrame::from_path(&path.at(md0 + s)));
    let (pa, pb) = (path.at(md0), path.at(md0 + 9.5));
    let mut q = [0.0; ELEMENT_DOFS];
    q[0..3].copy_from_slice(pa.position.as_slice());
    q[4..7].copy_from_slice(pa.tangent.as_slice());
    q[7..10].copy_from_slice(pb.position.as_slice());
    q[11..14].copy_from_slice(pb.tangent.as_slice());
    let bump = [
        0.01, -0.02, 0.015, 0.3, 0.002, -0.003, 0.001, -0.012, 0.02, 0.01, 0.9, 0.004, 0.001,
        -0.002,
    ];
    for (x, b) in q.iter_mut().zip(bump) {
        *x += b;
    }
    let qd: ElementVector = std::array::from_fn(|i| {
        0.3 * ((i as f64) * 1.7).sin() + if i == 3 || i == 10 { 6.0 } else { 0.0 }
    });
    let qdd: ElementVector = std::array::from_fn(|i| 2.0 * ((i as f64) * 0.9).cos());
    (el, q, qd, qdd)
}

fn max_abs(m: &ElementMatrix) -> f64 {
    m.iter().fold(0.0, |a, x| a.max(x.abs()))
}

/// Central-difference Jacobian of `f` at x.
fn fd_jacobian(
    x: &ElementVector,
    h: f64,
    f: impl Fn(&ElementVector) -> ElementVector,
) -> ElementMatrix {
    let mut j = ElementMatrix::zeros();
    for c in 0..ELEMENT_DOFS {
        let (mut xp, mut xm) = (*x, *x);
        xp[c] += h;
        xm[c] -= h;
        let (fp, fm) = (f(&xp), f(&xm));
        for r in 0..ELEMENT_DOFS {
            j[(r, c)] = (fp[r] - fm[r]) / (2.0 * h);
        }
    }
    j
}

fn assert_close(name: &str, exact: &ElementMatrix, fd: &ElementMatrix, rel: f64) {
    let scale = max_abs(exact).max(max_abs(fd));
    let err = max_abs(&(exact - fd));
    assert!(scale > 0.0, "{name}: zero matrix");
    assert!(
        err <= rel * scale,
        "{name}: max error {err:e} vs scale {scale:e}"
    );
}

/// The closed-form elastic force alone: `add_forces` at rest.
fn elastic(el: &Element, q: &ElementVector) -> ElementVector {
    let (mut fi, mut fe) = ([0.0; ELEMENT_DOFS], [0.0; ELEMENT_DOFS]);
    let rest = [0.0; ELEMENT_DOFS];
    el.add_forces(q, &rest, &rest, &mut fi, &mut fe);
    fe
}

#[test]
fn elastic_force_is_gradient_of_strain_energy() {
    let (el, q, _, _) = setup();
    let f = elastic(&el, &q);
    let h = 1e-7;
    let scale = f.iter().fold(0.0_f64, |a, x| a.max(x.abs()));
    for c in 0..ELEMENT_DOFS {
        let (mut qp, mut qm) = (q, q);
        qp[c] += h;
        qm[c] -= h;
        let fd = (el.strain_energy(&qp) - el.strain_energy(&qm)) / (2.0 * h);
        assert!(
            (fd - f[c]).abs() <= 1e-6 * scale,
            "dof {c}: {fd} vs {}",
            f[c]
        );
    }
}

#[test]
fn elastic_stiffness_matches_finite_differences() {
    let (el, q, _, _) = setup();
    let mut k = ElementMatrix::zeros();
    let mut f = [0.0; ELEMENT_DOFS];
    el.add_elastic_tangent(&q, 1.0, &mut f, &mut k);
    let f2 = elastic(&el, &q);
    for i in 0..ELEMENT_DOFS {
        assert!((f[i] - f2[i]).abs() <= 1e-9 * f2[i].abs().max(1.0));
    }
    let fd = fd_jacobian(&q, 1e-7, |x| elastic(&el, x));
    assert_close("K", &k, &fd, 1e-6);
    assert!(
        max_abs(&(k - k.transpose())) <= 1e-9 * max_abs(&k),
        "K symmetric"
    );
}

fn inertia(
    el: &Element,
    q: &ElementVector,
    qd: &ElementVector,
    qdd: &ElementVector,
) -> ElementVector {
    let (mut fi, mut fe) = ([0.0; ELEMENT_DOFS], [0.0; ELEMENT_DOFS]);
    el.add_forces(q, qd, qdd, &mut fi, &mut fe);
    fi
}

fn inertia_jacobian(
    el: &Element,
    q: &ElementVector,
    qd: &ElementVector,
    qdd: &ElementVector,
    c: [f64; 3],
) -> ElementMatrix {
    let mut k = ElementMatrix::zeros();
    let mut f = [0.0; ELEMENT_DOFS];
    el.add_inertia_tangent(q, qd, qdd, c, &mut f, &mut k);
    let f2 = inertia(el, q, qd, qdd);
    for i in 0..ELEMENT_DOFS {
        assert!(
            (f[i] - f2[i]).abs() <= 1e-9 * f2[i].abs().max(1.0),
            "force {i}"
        );
    }
    k
}

#[test]
fn inertia_jacobians_match_finite_differences() {
    let (el, q, qd, qdd) = setup();
    let m = inertia_jacobian(&el, &q, &qd, &qdd, [1.0, 0.0, 0.0]);
    let fd = fd_jacobian(&qdd, 1e-3, |x| inertia(&el, &q, &qd, x));
    assert_close("mass", &m, &fd, 1e-8);
    let g = inertia_jacobian(&el, &q, &qd, &qdd, [0.0, 1.0, 0.0]);
    let fd = fd_jacobian(&qd, 1e-5, |x| inertia(&el, &q, x, &qdd));
    assert_close("gyroscopic", &g, &fd, 1e-6);
    let kq = inertia_jacobian(&el, &q, &qd, &qdd, [0.0, 0.0, 1.0]);
    let fd = fd_jacobian(&q, 1e-6, |x| inertia(&el, x, &qd, &qdd));
    assert_close("inertia stiffness", &kq, &fd, 1e-5);
}

#[test]
fn inertia_force_satisfies_power_balance() {
    // Along q(t) = q0 + t q̇0 + t²/2 q̈, Lagrange's equations give dT/dt = q̇ᵀ f_inertia.
    let (el, q0, qd0, qdd) = setup();
    let at = |t: f64| -> (ElementVector, ElementVector) {
        (
            std::array::from_fn(|i| q0[i] + t * qd0[i] + 0.5 * t * t * qdd[i]),
            std::array::from_fn(|i| qd0[i] + t * qdd[i]),
        )
    };
    let h = 1e-5;
    let (qp, vp) = at(h);
    let (qm, vm) = at(-h);
    let dtdt = (el.kinetic_energy(&qp, &vp) - el.kinetic_energy(&qm, &vm)) / (2.0 * h);
    let f = inertia(&el, &q0, &qd0, &qdd);
    let power: f64 = f.iter().zip(qd0).map(|(a, b)| a * b).sum();
    assert!(
        (dtdt - power).abs() <= 1e-6 * power.abs().max(1.0),
        "dT/dt {dtdt} vs q̇·f {power}"
    );
}

/// The closed-form residual kernel (inertia and elastic forces in one pass) equals the
/// dual-number forces to round-off (1e-12 of the largest entry).
#[test]
fn closed_form_forces_equal_the_dual_number_forces() {
    let (el, q, qd, qdd) = setup();
    let (mut elastic, mut inertia) = ([0.0; ELEMENT_DOFS], [0.0; ELEMENT_DOFS]);
    el.add_elastic_force_dual(&q, &mut elastic);
    el.add_inertia_force_dual(&q, &qd, &qdd, &mut inertia);
    let close = |name: &str, a: &ElementVector, b: &ElementVector| {
        let scale = b.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
        let err = a
            .iter()
            .zip(b)
            .fold(0.0_f64, |m, (x, y)| m.max((x - y).abs()));
        assert!(err <= 1e-12 * scale, "{name}: {err:e} of {scale:e}");
    };
    let (mut fi, mut fe) = ([0.0; ELEMENT_DOFS], [0.0; ELEMENT_DOFS]);
    el.add_forces(&q, &qd, &qdd, &mut fi, &mut fe);
    close("inertia", &fi, &inertia);
    close("elastic", &fe, &elastic);
}
