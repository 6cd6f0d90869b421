//! The minimum-curvature path against exact geometry: a constant-radius arc, a straight
//! inclined line, and the textbook ratio-factor formula at stations.

use drillstring::well::{Station, Vec3, WellPath, direction};

#[test]
fn constant_radius_arc_is_an_exact_circle() {
    let l = 1000.0;
    let path = WellPath::from_survey(&[
        Station::from_degrees(0.0, 0.0, 0.0),
        Station::from_degrees(l, 90.0, 0.0),
    ])
    .unwrap();
    let r = l / std::f64::consts::FRAC_PI_2;
    for k in 0..=200 {
        let s = l * k as f64 / 200.0;
        let phi = s / r;
        let exact = Vec3::new(r * (1.0 - phi.cos()), 0.0, r * phi.sin());
        let p = path.at(s);
        assert!(
            (p.position - exact).norm() < 1e-9,
            "md {s}: {:?} vs {exact:?}",
            p.position
        );
        assert!((p.tangent - Vec3::new(phi.sin(), 0.0, phi.cos())).norm() < 1e-12);
        // Points off the arc in its plane and out of it project back onto md s.
        let inward = Vec3::new(phi.cos(), 0.0, -phi.sin());
        for (d_in, d_out) in [(-2.0, 0.0), (0.5, 1.0), (3.0, -0.7)] {
            let x = exact + inward * d_in + Vec3::y() * d_out;
            if s > 0.0 && s < l {
                assert!(
                    (path.project(&x) - s).abs() < 1e-9,
                    "md {s}: projected {}",
                    path.project(&x)
                );
            }
        }
    }
}

#[test]
fn straight_inclined_line() {
    let t = direction(30f64.to_radians(), 45f64.to_radians());
    let path = WellPath::from_survey(&[
        Station::from_degrees(0.0, 30.0, 45.0),
        Station::from_degrees(2000.0, 30.0, 45.0),
    ])
    .unwrap();
    let normal = t.cross(&Vec3::z()).normalize();
    for k in 0..=100 {
        let s = -100.0 + 23.0 * k as f64;
        assert!((path.at(s).position - t * s).norm() < 1e-9);
        let x = t * s + normal * 0.37 + t.cross(&normal) * -0.11;
        assert!((path.project(&x) - s).abs() < 1e-9, "md {s}");
    }
}

#[test]
fn stations_match_the_ratio_factor_formula() {
    let stations = [
        Station::from_degrees(0.0, 0.0, 0.0),
        Station::from_degrees(800.0, 3.0, 35.0),
        Station::from_degrees(2100.0, 15.0, 60.0),
        Station::from_degrees(3000.0, 14.0, 300.0),
        Station::from_degrees(3500.0, 40.0, 280.0),
    ];
    let path = WellPath::from_survey(&stations).unwrap();
    let mut p = Vec3::zeros();
    for w in stations.windows(2) {
        let (t1, t2) = (direction(w[0].inc, w[0].azi), direction(w[1].inc, w[1].azi));
        let beta = (w[0].inc.cos() * w[1].inc.cos()
            + w[0].inc.sin() * w[1].inc.sin() * (w[1].azi - w[0].azi).cos())
        .acos();
        let rf = if beta > 1e-12 {
            2.0 / beta * (beta / 2.0).tan()
        } else {
            1.0
        };
        p += (t1 + t2) * ((w[1].md - w[0].md) / 2.0 * rf);
        let q = path.at(w[1].md);
        assert!(
            (q.position - p).norm() < 1e-9,
            "station md {}: {:?} vs {p:?}",
            w[1].md,
            q.position
        );
        assert!((q.tangent - t2).norm() < 1e-12);
    }
}

#[test]
fn local_projection_agrees_with_the_global_one() {
    let path = WellPath::from_survey(&[
        Station::from_degrees(0.0, 0.0, 0.0),
        Station::from_degrees(900.0, 12.0, 35.0),
        Station::from_degrees(2000.0, 40.0, 80.0),
    ])
    .unwrap();
    for k in 0..50 {
        let md = 40.0 * k as f64;
        let p = path.at(md);
        let x = p.position + p.normal1 * 0.08 - p.normal2 * 0.05;
        let near = path.project_near(&x, md + 3.0);
        assert!(
            (near - path.project(&x)).abs() < 1e-8,
            "md {md}: {near} vs {}",
            path.project(&x)
        );
    }
}
