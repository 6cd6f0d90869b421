//! Static validation: cantilever, pure-bending arc, hanging string (docs/architecture.md, "Where
//! the tests live").

mod common;
use common::*;
use drillstring::solver::solve_statics;
use drillstring::system::StringParams;
use drillstring::well::Vec3;

/// Cantilever 9.5 m, 149.2/127.4 mm, clamped at the top, tip load normal to the axis:
/// δ = F L³ / (3 E I) within 1 %, along a vertical, a 45° and a horizontal hole.
#[test]
fn cantilever_tip_deflection() {
    let (od, id, l) = (0.1492, 0.1274, 9.5);
    let ei = bending_stiffness(od, id);
    for (inc, azi) in [(0.0, 0.0), (45.0, 30.0), (90.0, 60.0)] {
        let path = straight_path(inc, azi);
        let frame = path.at(0.0);
        for force in [200.0, 1000.0, 5000.0] {
            let (mut model, mut q) = uniform_model(&path, tube(od, id, l, None), 2.5, weightless());
            let tip = model.string().nodes() - 1;
            let dir = frame.normal1 * 0.6 + frame.normal2 * 0.8;
            for k in 0..3 {
                model.nodal_loads_mut()[7 * tip + k] = force * dir[k];
            }
            let q0 = q.clone();
            let rest = vec![0.0; q.len()];
            solve_statics(&mut model, 0.0, &mut q, &rest, 1.0, &mut |_| {}).unwrap();
            let defl = (node_position(&q, tip) - node_position(&q0, tip)).dot(&dir);
            let exact = force * l.powi(3) / (3.0 * ei);
            let err = (defl - exact).abs() / exact;
            eprintln!(
                "cantilever inc {inc}° F {force} N: {defl:.6} m vs {exact:.6} m, rel err {err:.2e}"
            );
            assert!(
                err < 0.01,
                "inc {inc}, F {force}: {defl} vs {exact} ({err:.2e})"
            );
        }
    }
}

/// The paper's pure-bending test (§4.2): 570 m of 127/111.96 mm pipe, tip moment π E J/(3 L)
/// bends it into a 60° arc; the tip error shrinks with refinement and is < 0.1 % L at 12 elements.
#[test]
fn pure_bending_arc() {
    let (od, id, l) = (0.127, 0.11196, 570.0);
    let ej = bending_stiffness(od, id);
    let path = straight_path(0.0, 0.0);
    let f = path.at(0.0);
    let r = 3.0 * l / std::f64::consts::PI;
    let angle = std::f64::consts::PI / 3.0;
    let exact = f.tangent * (r * angle.sin()) + f.normal1 * (r * (1.0 - angle.cos()));
    let mut errors = Vec::new();
    for n_el in [4, 8, 12, 16] {
        let (model, mut q) =
            uniform_model(&path, tube(od, id, l, None), l / n_el as f64, weightless());
        let tip = model.string().nodes() - 1;
        let mut model =
            model.with_nodal_moment(tip, f.normal2 * (std::f64::consts::PI * ej / (3.0 * l)));
        let rest = vec![0.0; q.len()];
        solve_statics(&mut model, 0.0, &mut q, &rest, 0.1, &mut |_| {}).unwrap();
        errors.push((node_position(&q, tip) - exact).norm() / l);
    }
    eprintln!(
        "pure bending tip error / L for 4, 8, 12, 16 elements: {:?}",
        errors
            .iter()
            .map(|e| format!("{e:.2e}"))
            .collect::<Vec<_>>()
    );
    for w in errors.windows(2) {
        assert!(w[1] < w[0], "error must shrink with refinement: {errors:?}");
    }
    assert!(errors[2] < 1e-3, "12 elements: {:.3e} of L", errors[2]);
}

/// A 6 km uniform pipe hanging from the top: stretch ρ g L²/(2E) and top reaction = weight,
/// within 0.5 %.
#[test]
fn hanging_string_stretch_and_hook_load() {
    let (od, id, l, mass) = (0.1492, 0.1274, 6000.0, 36.9);
    let params = StringParams {
        rayleigh_alpha: 0.0,
        rayleigh_beta: 0.0,
        ..Default::default()
    };
    let path = straight_path(0.0, 0.0);
    let (mut model, mut q) = uniform_model(&path, tube(od, id, l, Some(mass)), 47.5, params);
    let tip = model.string().nodes() - 1;
    let q0 = q.clone();
    let rest = vec![0.0; q.len()];
    solve_statics(&mut model, 0.0, &mut q, &rest, 0.25, &mut |_| {}).unwrap();
    let area = std::f64::consts::PI / 4.0 * (od * od - id * id);
    let w = mass * params.gravity;
    let stretch = node_position(&q, tip).z - node_position(&q0, tip).z;
    let exact = w * l * l / (2.0 * 210e9 * area);
    eprintln!("hanging 6 km: stretch {stretch:.5} m vs {exact:.5} m");
    assert!(
        (stretch - exact).abs() / exact < 0.005,
        "stretch {stretch} vs {exact}"
    );
    let zero = vec![0.0; q.len()];
    let reaction = model.top_reaction(&q, &zero, &zero);
    let hook = -Vec3::new(reaction[0], reaction[1], reaction[2]).z;
    eprintln!(
        "hanging 6 km: hook load {hook:.1} N vs weight {:.1} N",
        w * l
    );
    assert!(
        (hook - w * l).abs() / (w * l) < 0.005,
        "hook load {hook} vs weight {}",
        w * l
    );
}
