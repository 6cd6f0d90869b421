//! Closest point on the elliptical wall: the global minimum for every centre inside the hole,
//! against dense sampling of the boundary (docs/physics.md, "Contact with the wall"), and the gap
//! derivatives against finite differences.

use drillstring::well::{Shape, closest_point_on_ellipse, paper_closest_point};

/// Minimum distance from c to the ellipse by sampling: `samples` points around the whole
/// boundary, then as many again within ±2 spacings of the best one.
fn dense_distance(a: f64, b: f64, c: [f64; 2], samples: usize) -> f64 {
    let dist = |phi: f64| ((a * phi.cos() - c[0]).powi(2) + (b * phi.sin() - c[1]).powi(2)).sqrt();
    let step = 2.0 * std::f64::consts::PI / samples as f64;
    let best = (0..samples)
        .map(|k| k as f64 * step)
        .min_by(|x, y| dist(*x).total_cmp(&dist(*y)))
        .unwrap();
    (0..=samples)
        .map(|k| dist(best - 2.0 * step + 4.0 * step * k as f64 / samples as f64))
        .fold(f64::INFINITY, f64::min)
}

#[test]
fn nearest_point_is_global_minimum_over_the_whole_interior() {
    let b = 0.33736 / 2.0;
    for ratio in [1.0, 1.34, 2.0, 3.0] {
        let a = b * ratio;
        let n = 30; // grid −n..=n in each axis: includes both axes and the origin
        let mut checked = 0;
        for i in -n..=n {
            for j in -n..=n {
                let c = [a * i as f64 / n as f64, b * j as f64 / n as f64];
                if (c[0] / a).powi(2) + (c[1] / b).powi(2) >= 1.0 {
                    continue;
                }
                let p = closest_point_on_ellipse(a, b, c);
                let on = (p[0] / a).powi(2) + (p[1] / b).powi(2) - 1.0;
                assert!(
                    on.abs() < 1e-12,
                    "a/b {ratio}, c {c:?}: off the ellipse by {on}"
                );
                let d = ((p[0] - c[0]).powi(2) + (p[1] - c[1]).powi(2)).sqrt();
                // Refined sample spacing ≈ 1e-7 m of arc bounds the sampling error.
                let dense = dense_distance(a, b, c, 8000);
                assert!(
                    d <= dense + 1e-12,
                    "a/b {ratio}, c {c:?}: {d} > dense {dense}"
                );
                assert!(
                    dense - d < 1e-7,
                    "a/b {ratio}, c {c:?}: {d} vs dense {dense}"
                );
                checked += 1;
            }
        }
        assert!(checked > 2000);
    }
}

/// A 333.4 mm stabilizer in the paper's 453 × 337.36 mm hole, centre at (50, 2) mm: it presses
/// into the wall along the minor axis by 9.4 mm, which the paper's start misses.
#[test]
fn stabilizer_in_the_paper_ellipse_touches_the_minor_axis_wall() {
    let (a, b, rp) = (0.453 / 2.0, 0.33736 / 2.0, 0.3334 / 2.0);
    let c = [0.050, 0.002];
    let shape = Shape::Ellipse {
        a,
        b,
        orientation: 0.0,
    };
    let gap = shape.gap(c, rp);
    let dense = rp - dense_distance(a, b, c, 200_000);
    assert!(
        (gap.penetration - dense).abs() < 1e-7,
        "{} vs dense {dense}",
        gap.penetration
    );
    assert!(
        (gap.penetration - 0.0094).abs() < 5e-5,
        "penetration {}",
        gap.penetration
    );
    let p = paper_closest_point(a, b, c);
    let paper = rp - ((p[0] - c[0]).powi(2) + (p[1] - c[1]).powi(2)).sqrt();
    assert!(
        paper < -0.009,
        "the paper's iteration reports a gap of {} m",
        -paper
    );
}

#[test]
fn gap_derivatives_match_finite_differences() {
    let rp = 0.1;
    let shapes = [
        Shape::Circle { radius: 0.17 },
        Shape::Ellipse {
            a: 0.2265,
            b: 0.16868,
            orientation: 0.0,
        },
        Shape::Ellipse {
            a: 0.3,
            b: 0.1,
            orientation: 0.0,
        },
    ];
    for shape in shapes {
        for c in [[0.05, 0.03], [-0.1, 0.06], [0.02, -0.09], [0.12, 0.01]] {
            let g = shape.gap(c, rp);
            let h = 1e-7;
            for k in 0..2 {
                let (mut cp, mut cm) = (c, c);
                cp[k] += h;
                cm[k] -= h;
                let (gp, gm) = (shape.gap(cp, rp), shape.gap(cm, rp));
                let dd = (gp.penetration - gm.penetration) / (2.0 * h);
                assert!(
                    (dd - g.normal[k]).abs() < 1e-6,
                    "{shape:?} {c:?}: ∂δ/∂c{k} {dd} vs {}",
                    g.normal[k]
                );
                // ∂n/∂c = ρ t tᵀ with t = (−n_y, n_x)
                let t = [-g.normal[1], g.normal[0]];
                for i in 0..2 {
                    let dn = (gp.normal[i] - gm.normal[i]) / (2.0 * h);
                    let exact = g.curvature_factor * t[i] * t[k];
                    assert!(
                        (dn - exact).abs() < 1e-5 * (1.0 + exact.abs()),
                        "{shape:?} {c:?}: ∂n{i}/∂c{k} {dn} vs {exact}"
                    );
                }
            }
        }
    }
}

/// A stabilizer centred near the major axis of the paper's ellipse reaches both minor-axis
/// walls: two contacts, with opposite normals, each the nearest wall point on its side of the
/// axis (against dense sampling of that half), so the section's forces do not flip sides.
#[test]
fn both_walls_touched_across_the_major_axis() {
    let (a, b, rp) = (0.453 / 2.0, 0.33736 / 2.0, 0.3334 / 2.0 + 0.003);
    let shape = Shape::Ellipse {
        a,
        b,
        orientation: 0.0,
    };
    for c in [[0.0, 0.0005], [0.02, -0.0003], [-0.015, 0.0]] {
        let (g1, g2) = shape.gaps(c, rp);
        let g2 = g2.unwrap_or_else(|| panic!("{c:?}: only one contact"));
        assert!(g1.penetration > 0.0 && g2.penetration > 0.0);
        assert!(
            g1.normal[1] * g2.normal[1] < 0.0,
            "{c:?}: normals on opposite sides"
        );
        // The second one is the nearest point of the other half.
        let (lo, hi) = if g1.normal[1] >= 0.0 {
            (std::f64::consts::PI, 2.0 * std::f64::consts::PI)
        } else {
            (0.0, std::f64::consts::PI)
        };
        let dense = (0..=200_000)
            .map(|k| {
                let phi = lo + (hi - lo) * k as f64 / 200_000.0;
                ((a * phi.cos() - c[0]).powi(2) + (b * phi.sin() - c[1]).powi(2)).sqrt()
            })
            .fold(f64::INFINITY, f64::min);
        assert!(
            (rp - g2.penetration - dense).abs() < 1e-8,
            "{c:?}: {} vs dense {dense}",
            rp - g2.penetration
        );
    }
    // Well off the axis only the near wall is reached.
    assert!(shape.gaps([0.0, 0.01], 0.3334 / 2.0).1.is_none());
}

/// The far-side contact over the whole interior of ellipses a/b = 1.34 and 2: for every centre
/// on a grid, the interior local minima of the distance to the other half by dense sampling
/// (200 000 points); `gaps` with a pipe wide enough to reach everything must return the nearest
/// of them within 1e-8 m, or none when there is none (the distance along that half then only
/// rises from the major-axis vertices).
#[test]
fn far_side_contact_is_the_other_halfs_interior_minimum() {
    let b = 0.33736 / 2.0;
    for ratio in [1.34, 2.0] {
        let a = b * ratio;
        let shape = Shape::Ellipse {
            a,
            b,
            orientation: 0.0,
        };
        let (mut found, mut none) = (0, 0);
        for i in -12..=12 {
            for j in -12..=12 {
                let c = [0.95 * a * i as f64 / 12.0, 0.95 * b * j as f64 / 12.0];
                if (c[0] / a).powi(2) + (c[1] / b).powi(2) >= 0.95 {
                    continue;
                }
                let (first, second) = shape.gaps(c, 10.0);
                let (lo, hi) = if first.normal[1] >= 0.0 {
                    (std::f64::consts::PI, 2.0 * std::f64::consts::PI)
                } else {
                    (0.0, std::f64::consts::PI)
                };
                let n = 200_000;
                let d: Vec<f64> = (0..=n)
                    .map(|k| {
                        let phi = lo + (hi - lo) * k as f64 / n as f64;
                        ((a * phi.cos() - c[0]).powi(2) + (b * phi.sin() - c[1]).powi(2)).sqrt()
                    })
                    .collect();
                let dense = (1..n)
                    .filter(|&k| d[k] <= d[k - 1] && d[k] <= d[k + 1] && k > 2 && k < n - 2)
                    .map(|k| d[k])
                    .fold(f64::INFINITY, f64::min);
                match second {
                    Some(g) => {
                        found += 1;
                        let ours = 10.0 - g.penetration;
                        assert!(
                            (ours - dense).abs() < 1e-8,
                            "a/b {ratio}, c {c:?}: {ours} vs dense {dense}"
                        );
                    }
                    None => {
                        none += 1;
                        assert!(dense.is_infinite(), "a/b {ratio}, c {c:?}: missed {dense}");
                    }
                }
            }
        }
        println!("a/b {ratio}: {found} centres with a far-side minimum, {none} without");
        assert!(found > 20 && none > 20);
    }
}

#[test]
fn centres_a_hair_off_the_minor_axis() {
    // There √(a²x² + b²y²), the root's upper bound, rounds to below its lower bound b y; the
    // 750 m test string's open hole met one after 20 minutes of simulated stick-slip.
    let (a, b) = (0.12, 0.10795);
    for (x, y) in [
        (1e-12, 0.014302060167127723),
        (1e-20, 0.021785525830776236),
        (1e-17, 0.07285940754320501),
        (-1e-20, -0.022947474961030473),
    ] {
        let p = closest_point_on_ellipse(a, b, [x, y]);
        // The nearest wall point of a centre on the minor axis is the axis' end (0, ±b).
        let end = [0.0, b.copysign(y)];
        let d = ((p[0] - end[0]).powi(2) + (p[1] - end[1]).powi(2)).sqrt();
        assert!(d < 1e-9, "c ({x:e}, {y}): {p:?}, {d:e} from {end:?}");
    }
}
