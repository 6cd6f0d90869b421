//! The scenario options for the study of the paper's findings (docs/paper_cases.md), each against
//! an independent reference: the paper's ellipse search against dense sampling, the gauge
//! section's contact against the circle's exact gap, the start at rest against free fall, the
//! mass imbalance against m e ω², the Hunt–Crossley law against its closed form
//! (docs/physics.md, docs/scenario.md).

mod common;
use common::*;
use drillstring::config::Scenario;
use drillstring::contact::{ContactParams, contact_load};
use drillstring::imbalance::Imbalance;
use drillstring::simulation::Simulation;
use drillstring::solver::Dynamics;
use drillstring::string::{DrillString, FIRST_FREE, Material, MeshRule};
use drillstring::system::{GRAVITY, Inputs, Model};
use drillstring::well::{EllipseSearch, Shape, Vec3, paper_closest_point};

/// The paper's hole and a stabilizer: 453 × 337.36 mm, 333.4 mm.
const A: f64 = 0.453 / 2.0;
const B: f64 = 0.33736 / 2.0;
const STABILIZER: f64 = 0.3334 / 2.0;

/// The smallest distance from c to the ellipse, by 20 000 samples refined around the best.
fn dense_distance(a: f64, b: f64, c: [f64; 2]) -> f64 {
    let dist = |phi: f64| ((a * phi.cos() - c[0]).powi(2) + (b * phi.sin() - c[1]).powi(2)).sqrt();
    let n = 20_000;
    let step = std::f64::consts::TAU / n as f64;
    let best = (0..n)
        .map(|k| k as f64 * step)
        .min_by(|x, y| dist(*x).total_cmp(&dist(*y)))
        .unwrap();
    (0..=n)
        .map(|k| dist(best - step + 2.0 * step * k as f64 / n as f64))
        .fold(f64::INFINITY, f64::min)
}

#[test]
fn paper_search_misses_the_minor_axis_wall_that_dense_sampling_finds() {
    let shape = Shape::Ellipse {
        a: A,
        b: B,
        orientation: 0.0,
    };
    let (mut touching, mut missed, mut off_axis_misses, mut far_wall) = (0, 0, 0, 0);
    let n = 30;
    for i in -n..=n {
        for j in -n..=n {
            // Centres within 4 mm of the major axis, where the minor-axis walls are within a
            // stabilizer's reach, on a grid of 7.6 × 0.13 mm.
            let c = [A * i as f64 / n as f64, 0.004 * j as f64 / n as f64];
            if (c[0] / A).powi(2) + (c[1] / B).powi(2) >= 1.0 {
                continue;
            }
            let dense = STABILIZER - dense_distance(A, B, c);
            let (paper, second) = shape.gaps_by(EllipseSearch::Paper, c, STABILIZER);
            assert!(second.is_none(), "the paper's search finds one wall");
            // Its point is a stationary point of the distance: never nearer than the nearest.
            assert!(
                paper.penetration <= dense + 1e-9,
                "c {c:?}: paper {} > dense {dense}",
                paper.penetration
            );
            let p = paper_closest_point(A, B, c);
            assert!(((p[0] / A).powi(2) + (p[1] / B).powi(2) - 1.0).abs() < 1e-12);
            // Ours agrees with dense sampling everywhere.
            let (ours, _) = shape.gaps_by(EllipseSearch::Nearest, c, STABILIZER);
            assert!(
                (ours.penetration - dense).abs() < 1e-8,
                "c {c:?}: ours {} vs dense {dense}",
                ours.penetration
            );
            if dense > 0.0 {
                touching += 1;
                if paper.penetration <= 0.0 {
                    missed += 1;
                    off_axis_misses += usize::from(c[1].abs() > 0.002);
                } else if (paper.penetration - dense).abs() > 1e-8 {
                    // Converged on the other minor-axis wall, a local minimum farther away.
                    far_wall += 1;
                }
            }
        }
    }
    eprintln!(
        "{touching} centres touch the wall, the paper's search misses {missed}, \
         finds the farther wall for {far_wall}"
    );
    // The misses are the centres near the major axis, where atan2 starts on the vertex (a
    // distance maximum from there) and Newton stays: the stabilizer's minor-axis contact.
    assert!(touching > 1000, "{touching}");
    assert!(missed * 10 > touching, "{missed} of {touching}");
    assert!(off_axis_misses > 0, "misses also off the axis");
}

/// Case II's scenario with `gauge_length` metres of gauge above the bit.
fn case2(gauge_length: f64) -> Scenario {
    let mut sc =
        Scenario::from_file(std::path::Path::new("resources/case2.json")).expect("case2.json");
    sc.gauge_length = gauge_length;
    sc
}

/// The bit element moved sideways by `offset` along N1, at rest: each of its contact points'
/// penetration and normal force.
fn bit_contact_with_offset(sc: &Scenario, offset: f64) -> Vec<(f64, f64)> {
    let (mut model, mut q) = Model::from_scenario(sc).unwrap();
    let nodes = model.string().nodes();
    for node in [nodes - 2, nodes - 1] {
        let n1 = model.path().at(model.string().node_md[node]).normal1;
        for k in 0..3 {
            q[7 * node + k] += offset * n1[k];
        }
    }
    model.begin_step(&q);
    let n = q.len();
    let zeros = vec![0.0; n];
    let (mut i, mut f) = (vec![0.0; n], vec![0.0; n]);
    model.evaluate(0.0, &q, &zeros, &zeros, &mut i, &mut f, None);
    let contact = model.contact().unwrap();
    let states = contact.states();
    states[states.len() - 4..]
        .iter()
        .map(|s| (s.penetration, s.normal_force))
        .collect()
}

#[test]
fn gauge_section_holds_the_bit_in_its_own_hole() {
    let sc = case2(5.0);
    let (model, _) = Model::from_scenario(&sc).unwrap();
    let hole = model.contact().unwrap().hole();
    let bit_radius = 0.3334 / 2.0;
    for md in [6265.01, 6269.0, 6270.0, 6271.5] {
        assert_eq!(
            hole.section_at(md).unwrap().shape,
            Shape::Circle { radius: bit_radius },
            "md {md}"
        );
    }
    assert!(matches!(
        hole.section_at(6264.9).unwrap().shape,
        Shape::Ellipse { .. }
    ));
    // The bit 1 mm off centre in the gauge presses 1 mm into its wall: F = k δ^e.
    let k = sc.contact.stiffness;
    for (delta, force) in bit_contact_with_offset(&sc, 1e-3) {
        assert!((delta - 1e-3).abs() < 1e-7, "penetration {delta}");
        let hertz = k * delta.powf(sc.contact.exponent);
        assert!((force - hertz).abs() < 1e-9 * hertz, "{force} vs {hertz}");
    }
    // Without the gauge the same bit sits in the ellipse with the minor axis' clearance
    // b − r_bit less the offset's cosine share (none: the offset is along the major axis).
    let clearance = 0.33736 / 2.0 - bit_radius;
    for (delta, force) in bit_contact_with_offset(&case2(0.0), 1e-3) {
        assert!((delta + clearance).abs() < 2e-5, "gap {delta}");
        assert_eq!(force, 0.0);
    }
}

/// A straight string inclined 30° from the rig floor, 800 m of 5 in pipe in a 1 m hole (no
/// wall within reach), drilling on bottom.
const INCLINED: &str = r#"{
  "string": [{"od": 0.127, "id": 0.1086, "length": 800.0}],
  "survey": [{"md": 0.0, "inc_deg": 30.0, "azi_deg": 20.0}, {"md": 2000.0, "inc_deg": 30.0, "azi_deg": 20.0}],
  "hole": [{"top": 0.0, "bottom": 900.0, "diameter": 1.0}],
  "bit_depth": 800.0,
  "mesh": {"max_element_length": 20.0},
  "start": "rest"
}"#;

#[test]
fn released_at_rest_the_string_falls_freely_sideways_in_axial_equilibrium() {
    let sc = Scenario::from_json(INCLINED, None).unwrap();
    let mut sim = Simulation::from_scenario(&sc, &Inputs::default()).unwrap();
    let m = sim.model();
    let nodes = m.string().nodes();
    let g_axis = Vec3::new(0.0, 0.0, GRAVITY);
    // Mid-string nodes, far from the clamp and the bit: the transverse part of gravity.
    let mid: Vec<usize> = (nodes / 4..3 * nodes / 4).collect();
    let frames: Vec<_> = mid
        .iter()
        .map(|&i| m.path().at(m.string().node_md[i]))
        .collect();
    let lateral = |t: Vec3| g_axis - t * t.dot(&g_axis);
    let (q0, v0, a0) = (sim.hht().q().to_vec(), sim.hht().v(), sim.hht().a());
    assert!(v0[FIRST_FREE..].iter().all(|&x| x == 0.0), "at rest");
    for (&i, f) in mid.iter().zip(&frames) {
        let a = node_position(a0, i);
        let expected = lateral(f.tangent);
        assert!(
            (a - expected).norm() < 1e-3 * expected.norm(),
            "node {i}: acceleration {a:?}, free fall {expected:?}"
        );
    }
    // 0.08 s on: the feed's axial wave has passed (the top moves at the ROP), lateral waves from the clamp (string ~80 m/s, flexural ~15 m/s^½) and the
    // torsional wave from the top drive (3.2 km/s, 0.125 s to mid-string) have not arrived.
    let t = 0.08;
    for _ in 0..8 {
        sim.step(t / 8.0).unwrap();
    }
    let q = sim.hht().q();
    let feed = sim.model().top().feed();
    for (&i, f) in mid.iter().zip(&frames) {
        let moved = node_position(q, i) - node_position(&q0, i);
        let along = moved.dot(&f.tangent);
        let sideways = moved - f.tangent * along;
        let expected = lateral(f.tangent) * (0.5 * t * t);
        assert!(
            (sideways - expected).norm() < 2e-3 * expected.norm(),
            "node {i}: moved sideways {sideways:?}, free fall {expected:?}"
        );
        assert!(
            along > -1e-6 && along < feed * t,
            "node {i}: axial {along}, the feed {}",
            feed * t
        );
    }
}

#[test]
fn imbalance_load_is_m_e_omega_squared_along_the_rotating_mass_centre() {
    let path = straight_path(0.0, 0.0);
    let section = tube(0.2032, 0.0714, 60.0, None);
    let string = DrillString::mesh(
        &[section],
        &Material::default(),
        &path,
        60.0,
        &MeshRule::uniform(10.0),
    )
    .unwrap();
    let mass = string.elements[0].props.mass;
    let ecc = 2e-3;
    let imbalance = Imbalance::new(&string, &path, |_| ecc).unwrap();
    let q0 = string.reference_coordinates(&path);
    let n = q0.len();
    let frame = path.at(30.0);
    let (omega, alpha) = (2.0 * std::f64::consts::PI, 0.8);
    for angle in [0.0, 0.7, 2.9] {
        let mut q = q0.clone();
        let (mut v, mut a) = (vec![0.0; n], vec![0.0; n]);
        for i in 0..string.nodes() {
            q[7 * i + 3] = angle;
            v[7 * i + 3] = omega;
            a[7 * i + 3] = alpha;
        }
        let mut inertia = vec![0.0; n];
        imbalance.add_inertia(&string, (&q, &v, &a), &mut inertia, None);
        // The position rows' sum is the total force (Σ S_position = 1), the wall-free string's
        // reaction to the eccentric mass: −m e L (θ̈ d′ − ω² d).
        let total = (0..string.nodes()).fold(Vec3::zeros(), |s, i| s + node_position(&inertia, i));
        let d = frame.normal1 * angle.cos() + frame.normal2 * angle.sin();
        let dp = frame.normal2 * angle.cos() - frame.normal1 * angle.sin();
        let centrifugal = (d * (omega * omega) - dp * alpha) * (mass * ecc * 60.0);
        assert!(
            (total + centrifugal).norm() < 1e-10 * centrifugal.norm(),
            "angle {angle}: {total:?} vs −{centrifugal:?}"
        );
    }
}

#[test]
fn imbalance_jacobian_matches_finite_differences() {
    let path = straight_path(20.0, 10.0);
    let section = tube(0.2032, 0.0714, 30.0, None);
    let mesh = || {
        DrillString::mesh(
            std::slice::from_ref(&section),
            &Material::default(),
            &path,
            30.0,
            &MeshRule::uniform(10.0),
        )
    };
    let mut model = Model::new(mesh().unwrap(), &path, weightless()).with_imbalance(|_| 3e-3);
    let mut bare = Model::new(mesh().unwrap(), &path, weightless());
    let mut q = model.string().reference_coordinates(&path);
    let n = q.len();
    let (mut v, mut a) = (vec![0.0; n], vec![0.0; n]);
    for i in 0..model.string().nodes() {
        q[7 * i + 3] = 0.4 * i as f64;
        v[7 * i + 3] = 5.0 + i as f64;
        a[7 * i + 3] = 2.0 - i as f64;
    }
    let pattern = model.pattern().clone();
    let m = pattern.n;
    let w = 0.7;
    let part = |model: &mut Model, bare: &mut Model, q: &[f64], v: &[f64], a: &[f64]| {
        let (x, y) = (residual(model, q, v, a, w), residual(bare, q, v, a, w));
        x.iter().zip(y).map(|(x, y)| x - y).collect::<Vec<f64>>()
    };
    for which in 0..3 {
        let mut c = [0.0; 3];
        c[which] = 1.0;
        let mut matrix = vec![0.0; m * m];
        for (mdl, sign) in [(&mut model, 1.0), (&mut bare, -1.0)] {
            let mut values = vec![0.0; pattern.nnz()];
            let (mut i, mut f) = (vec![0.0; n], vec![0.0; n]);
            let t = tangent(&mut values, c, w);
            mdl.evaluate(0.0, &q, &v, &a, &mut i, &mut f, Some(t));
            for (x, d) in matrix.iter_mut().zip(dense(&pattern, &values)) {
                *x += sign * d;
            }
        }
        let (mut worst, mut scale) = (0.0_f64, 0.0_f64);
        let h = 1e-6;
        for col in 0..m {
            let shifted = |d: f64| {
                let (mut x, mut y, mut z) = (q.clone(), v.clone(), a.clone());
                [&mut z, &mut y, &mut x][which][FIRST_FREE + col] += d;
                (x, y, z)
            };
            let (qp, vp, ap) = shifted(h);
            let (qm, vm, am) = shifted(-h);
            let rp = part(&mut model, &mut bare, &qp, &vp, &ap);
            let rm = part(&mut model, &mut bare, &qm, &vm, &am);
            for r in 0..m {
                let fd = (rp[r] - rm[r]) / (2.0 * h);
                worst = worst.max((fd - matrix[r * m + col]).abs());
                scale = scale.max(fd.abs());
            }
        }
        eprintln!(
            "∂/∂{}: max error {worst:.3e} of {scale:.3e}",
            ["a", "v", "q"][which]
        );
        assert!(scale > 1.0, "the imbalance must load the string");
        assert!(worst <= 1e-6 * scale, "error {worst:e} vs scale {scale:e}");
    }
}

#[test]
fn eccentric_collars_in_the_papers_scenario_carry_m_e_omega_squared() {
    let sc = Scenario::paper();
    let mut with = sc.clone();
    let ecc = 1.5e-3;
    let mut expected = 0.0;
    for s in with.string.iter_mut().filter(|s| s.name == "drill collar") {
        s.eccentricity = ecc;
        expected += s.mass_per_length.unwrap() * s.length * ecc;
    }
    let (mut plain, q) = Model::from_scenario(&sc).unwrap();
    let (mut model, _) = Model::from_scenario(&with).unwrap();
    assert!(plain.imbalance().is_none() && model.imbalance().is_some());
    let n = q.len();
    let omega = 6.0;
    let v: Vec<f64> = (0..n)
        .map(|k| if k % 7 == 3 { omega } else { 0.0 })
        .collect();
    let a = vec![0.0; n];
    let (x, y) = (
        residual(&mut model, &q, &v, &a, 1.0),
        residual(&mut plain, &q, &v, &a, 1.0),
    );
    // Free rows start at node 1's position; sum the position rows of the difference.
    let mut total = Vec3::zeros();
    for node in 1..model.string().nodes() {
        let r = 7 * node - FIRST_FREE;
        total += Vec3::new(x[r] - y[r], x[r + 1] - y[r + 1], x[r + 2] - y[r + 2]);
    }
    // The collars lie within 0.8° of vertical: the centrifugal forces are parallel to 1e-4.
    let size = expected * omega * omega;
    assert!(
        (total.norm() - size).abs() < 1e-4 * size,
        "{} vs m e ω² = {size}",
        total.norm()
    );
}

#[test]
fn hunt_crossley_force_rises_from_zero_at_first_touch() {
    let params = ContactParams {
        stiffness: 1e9,
        damping: 0.0,
        hc_damping: 5e9,
        ..ContactParams::default()
    };
    let paper = ContactParams::default();
    let n = [1.0, 0.0, 0.0];
    let axis = [0.0, 0.0, 1.0];
    let closing = 0.2; // m/s into the wall
    let force = |p: &ContactParams, delta: f64| {
        contact_load(delta, &n, &[closing, 0.0, 0.0], 0.0, &axis, 0.1, p, None)
            .map_or(0.0, |l| l.2[0])
    };
    // The paper's law jumps by c δ̇ at touch; Hunt–Crossley's is k δ^e (1 + (c_HC/k) δ̇).
    assert!((force(&paper, 1e-12) - paper.damping * closing).abs() < 1e-3);
    for delta in [1e-12, 1e-9, 1e-6, 1e-3] {
        let f = force(&params, delta);
        let exact = delta.powf(1.5) * (params.stiffness + params.hc_damping * closing);
        assert!(
            (f - exact).abs() < 1e-12 * exact,
            "δ {delta}: {f} vs {exact}"
        );
    }
    assert!(force(&params, 1e-12) < 1e-6);
}

#[test]
fn paper_search_runs_from_the_nearest_walls_equilibrium() {
    let mut sc = case2(0.0);
    sc.contact.ellipse_search = EllipseSearch::Paper;
    let mut sim = Simulation::from_scenario(&sc, &Inputs::default()).unwrap();
    let search = |sim: &Simulation| sim.model().contact().unwrap().params.ellipse_search;
    assert_eq!(search(&sim), EllipseSearch::Paper);
    sim.step(0.05).unwrap();
    // The same start as the nearest search's: the statics are the same problem.
    let mut nearest = Simulation::from_scenario(&case2(0.0), &Inputs::default()).unwrap();
    assert_eq!(sim.model().origin().md, nearest.model().origin().md);
    nearest.step(0.05).unwrap();
    assert_eq!(search(&nearest), EllipseSearch::Nearest);
}
