//! Contact validation: Hertz penetration under a known load, friction torque of a spinning
//! pipe on the wall, and the contact/bit Jacobian of the assembled model (docs/physics.md, "Contact
//! with the wall").

mod common;
use common::*;
use drillstring::bit::{BitLaw, BitStick, Cut, DetournayBit, FormationBit, PaperBit};
use drillstring::contact::ContactParams;
use drillstring::friction::Stick;
use drillstring::solver::{Dynamics, Tangent, solve_statics};
use drillstring::string::{DrillString, FIRST_FREE, Material, MeshRule};
use drillstring::system::{Model, StringParams};
use drillstring::well::{EllipseSearch, Hole, HoleSection, Shape, Vec3, WellPath};

fn circle(top: f64, bottom: f64, diameter: f64) -> HoleSection {
    HoleSection {
        top,
        bottom,
        shape: Shape::Circle {
            radius: diameter / 2.0,
        },
    }
}

/// A 100 m single-element pipe whose tip touches a circular wall (zero gap), with a contact
/// point only at the tip, pushed into the wall by a lateral tip load F.
fn pressed_pipe(path: &WellPath, force: f64, params: StringParams) -> (Model, Vec<f64>, f64) {
    let (od, l) = (0.127, 100.0);
    let (model, q) = uniform_model(path, tube(od, 0.1086, l, None), l, params);
    let hole = Hole::new(vec![circle(-10.0, 200.0, od)]).unwrap();
    let contact = ContactParams {
        points_per_element: 1,
        ..ContactParams::default()
    };
    let mut model = model.with_contact(hole, contact);
    let tip = model.string().nodes() - 1;
    let n1 = path.at(l).normal1;
    for k in 0..3 {
        model.nodal_loads_mut()[7 * tip + k] = force * n1[k];
    }
    let beam_stiffness = 3.0 * bending_stiffness(od, 0.1086) / l.powi(3);
    (model, q, beam_stiffness)
}

/// The contact state of the last contact point (the tip).
fn tip_contact(model: &Model) -> drillstring::contact::ContactState {
    *model.contact().unwrap().states().last().unwrap()
}

/// Penetration under the part of the load the wall carries: δ = (F_c/k)^(1/e) within 1 %,
/// with F_c = F − (3EI/L³) δ the load not carried by the (soft) cantilever.
#[test]
fn hertz_penetration_under_a_lateral_load() {
    for inc in [0.0, 60.0] {
        let path = straight_path(inc, 20.0);
        for force in [500.0, 5000.0] {
            let (mut model, mut q, kb) = pressed_pipe(&path, force, weightless());
            let rest = vec![0.0; q.len()];
            solve_statics(&mut model, 0.0, &mut q, &rest, 0.25, &mut |_| {}).unwrap();
            let state = tip_contact(&model);
            let delta = state.penetration;
            let p = ContactParams::default();
            let exact = ((force - kb * delta) / p.stiffness).powf(1.0 / p.exponent);
            let err = (delta - exact).abs() / exact;
            eprintln!(
                "inc {inc}°, F {force} N: δ {delta:.6e} m vs {exact:.6e} m ({err:.1e}), tip at md {:.3}",
                state.md
            );
            assert!(err < 0.01, "inc {inc}, F {force}: δ {delta} vs {exact}");
        }
    }
}

/// The same pipe spinning at ω: it climbs the wall until the wall's force (normal plus
/// friction) balances the load, so F_c = F/√(1 + μ²), and the surface torque is μ F_c r_p
/// within 1 %.
#[test]
fn friction_torque_of_a_spinning_pipe() {
    let path = straight_path(30.0, 0.0);
    let force = 4000.0;
    let (mut model, mut q, _) = pressed_pipe(&path, force, weightless());
    let omega = 6.0;
    model.set_top_speed(omega);
    let mut v = vec![0.0; q.len()];
    for i in 0..model.string().nodes() {
        v[7 * i + 3] = omega;
    }
    solve_statics(&mut model, 0.0, &mut q, &v, 0.25, &mut |_| {}).unwrap();
    let state = tip_contact(&model);
    let mu = ContactParams::default().friction;
    let rp = 0.127 / 2.0;
    let fc = force / (1.0 + mu * mu).sqrt();
    let zero = vec![0.0; q.len()];
    let torque = model.top_reaction(&q, &v, &zero)[3];
    eprintln!(
        "normal {:.1} N (expected {fc:.1}), friction {:.1} N, surface torque {torque:.3} N·m vs μ F_c r_p {:.3}",
        state.normal_force,
        state.friction_force,
        mu * fc * rp
    );
    assert!((state.normal_force - fc).abs() / fc < 0.01);
    assert!(
        (torque - mu * fc * rp).abs() / (mu * fc * rp) < 0.01,
        "torque {torque}"
    );
}

/// With wall contact in a circular and an elliptical section and the bit on bottom, the contact
/// and bit part of the assembled iteration matrix (the model's minus the same model's without
/// them) matches finite differences of the same part of the residual.
#[test]
fn contact_and_paper_bit_jacobian_matches_finite_differences() {
    contact_and_bit_jacobian(Box::new(PaperBit::default()), ContactParams::default());
}

#[test]
fn contact_and_formation_bit_jacobian_matches_finite_differences() {
    contact_and_bit_jacobian(
        Box::new(FormationBit::new(PaperBit::default())),
        ContactParams::default(),
    );
}

#[test]
fn contact_and_detournay_bit_jacobian_matches_finite_differences() {
    contact_and_bit_jacobian(
        Box::new(DetournayBit::with_radius(0.1016)),
        ContactParams::default(),
    );
}

#[test]
fn stiff_hunt_crossley_contact_jacobian_matches_finite_differences() {
    let stiff = ContactParams {
        stiffness: 1e8,
        damping: 0.0,
        hc_damping: 5e8,
        ..ContactParams::default()
    };
    contact_and_bit_jacobian(Box::new(FormationBit::new(PaperBit::default())), stiff);
}

#[test]
fn paper_ellipse_search_jacobian_matches_finite_differences() {
    let paper = ContactParams {
        ellipse_search: EllipseSearch::Paper,
        ..ContactParams::default()
    };
    contact_and_bit_jacobian(Box::new(FormationBit::new(PaperBit::default())), paper);
}

/// Under the stick law, with the memories a step back: some wall points and the bit stuck in
/// their elastic range (the slip's slope 1/s_e), the others sliding.
#[test]
fn stick_law_jacobian_matches_finite_differences() {
    let stick = Stick {
        static_ratio: 1.3,
        distance: 1e-3,
        velocity: 5e-3,
    };
    contact_and_bit_jacobian_with(
        Box::new(FormationBit::new(PaperBit::default())),
        ContactParams::default(),
        Some(stick),
    );
}

fn contact_and_bit_jacobian(law: Box<dyn BitLaw>, contact: ContactParams) {
    contact_and_bit_jacobian_with(law, contact, None);
}

fn contact_and_bit_jacobian_with(
    law: Box<dyn BitLaw>,
    contact: ContactParams,
    stick: Option<Stick>,
) {
    let path = straight_path(10.0, 40.0);
    let sections = [
        tube(0.1492, 0.1274, 40.0, Some(36.9)),
        tube(0.2032, 0.0714, 20.0, None),
    ];
    let mesh = || {
        DrillString::mesh(
            &sections,
            &Material::default(),
            &path,
            60.0,
            &MeshRule::uniform(10.0),
        )
        .unwrap()
    };
    let hole = Hole::new(vec![
        circle(-1.0, 35.0, 0.16),
        HoleSection {
            top: 35.0,
            bottom: 70.0,
            shape: Shape::Ellipse {
                a: 0.13,
                b: 0.105,
                orientation: 0.4,
            },
        },
    ])
    .unwrap();
    let mut bare = Model::new(mesh(), &path, StringParams::default());
    let mut full = Model::new(mesh(), &path, StringParams::default())
        .with_contact(hole, contact)
        .with_bit(law, 1e5);
    if let Some(stick) = stick {
        full = full.with_stick(stick);
    }
    let mut q = mesh().reference_coordinates(&path);
    let n = q.len();
    for i in 1..full.string().nodes() {
        let f = path.at(full.string().node_md[i]);
        let off =
            f.normal1 * (0.02 * (i as f64).sin()) + f.normal2 * (0.015 * (i as f64 * 0.7).cos());
        for k in 0..3 {
            q[7 * i + k] += off[k];
        }
        q[7 * i + 3] = 0.3 * i as f64;
    }
    // The hole bottom 2 mm above the bit, sloping as a helix of 5 mm per revolution: the
    // formation law is in its spring range, the depth-of-cut law cutting.
    let b = full.bit_node();
    let bit = Vec3::new(q[b], q[b + 1], q[b + 2]);
    let v: Vec<f64> = (0..n)
        .map(|k| {
            if k % 7 == 3 {
                5.0
            } else {
                0.05 * (k as f64 * 1.3).sin()
            }
        })
        .collect();
    if stick.is_some() {
        // The memories at a state a step back: the points moved 0.2–0.9 mm since.
        let back: Vec<f64> = (0..n)
            .map(|k| match k % 7 {
                3 => q[k] - 0.004 * (k % 5) as f64,
                0..3 => q[k] - 2e-4 * (k as f64 * 0.9).cos(),
                _ => q[k],
            })
            .collect();
        full.start_at(&back, &v);
    }
    let mut state = full.save();
    state.bit_angle0 = q[b + 3];
    state.starts = [[q[0], q[1], q[2]], [bit.x, bit.y, bit.z]];
    state.start_md = 0.0;
    let drilling = state.step.drilling.as_mut().unwrap();
    drilling.cut = Cut::steady(0.0, 0.0, -0.002, 0.005, 5.0);
    if let Some(s) = drilling.stick.as_mut() {
        // The bit stuck, 0.3 of its stick angle from the anchor.
        *s = BitStick {
            angle: -0.3 * stick.map_or(0.0, |s| s.distance) / full.bit_radius(),
            slip: 0.0,
            stuck: true,
        };
    }
    full.restore(&state).unwrap();
    full.begin_step(&q);
    bare.begin_step(&q);
    let a = vec![0.0; n];
    let w = 0.7;
    let pattern = full.pattern().clone();
    let m = pattern.n;
    let part = |full: &mut Model, bare: &mut Model, q: &[f64], v: &[f64]| -> Vec<f64> {
        let (rf, rb) = (residual(full, q, v, &a, w), residual(bare, q, v, &a, w));
        rf.iter().zip(rb).map(|(x, y)| x - y).collect()
    };
    for (name, by_velocity, h) in [("∂/∂v", true, 1e-6), ("∂/∂q", false, 1e-8)] {
        let (c_vel, c_pos) = if by_velocity { (1.0, 0.0) } else { (0.0, 1.0) };
        let mut matrix = vec![0.0; m * m];
        for (model, sign) in [(&mut full, 1.0), (&mut bare, -1.0)] {
            let mut values = vec![0.0; pattern.nnz()];
            let (mut i, mut f) = (vec![0.0; n], vec![0.0; n]);
            let t = Tangent {
                values: &mut values,
                c_acc: 0.0,
                c_vel,
                c_pos,
                w,
                elements: true,
            };
            model.evaluate(0.0, &q, &v, &a, &mut i, &mut f, Some(t));
            for (x, d) in matrix.iter_mut().zip(dense(&pattern, &values)) {
                *x += sign * d;
            }
        }
        let in_contact = full
            .contact()
            .unwrap()
            .states()
            .iter()
            .filter(|s| s.normal_force > 0.0)
            .count();
        let (mut worst, mut scale) = (0.0_f64, 0.0_f64);
        for c in 0..m {
            let shifted = |d: f64| {
                let (mut qq, mut vv) = (q.clone(), v.clone());
                if by_velocity {
                    vv[FIRST_FREE + c] += d
                } else {
                    qq[FIRST_FREE + c] += d
                }
                (qq, vv)
            };
            let (qp, vp) = shifted(h);
            let (qm, vm) = shifted(-h);
            let rp = part(&mut full, &mut bare, &qp, &vp);
            let rm = part(&mut full, &mut bare, &qm, &vm);
            for r in 0..m {
                let fd = (rp[r] - rm[r]) / (2.0 * h);
                worst = worst.max((fd - matrix[r * m + c]).abs());
                scale = scale.max(fd.abs());
            }
        }
        eprintln!("{name}: max error {worst:.3e} of {scale:.3e}, {in_contact} points in contact");
        assert!(
            in_contact >= 5,
            "the test needs contact: {in_contact} points"
        );
        assert!(
            worst <= 1e-5 * scale,
            "{name}: error {worst:e} vs scale {scale:e}"
        );
    }
}
