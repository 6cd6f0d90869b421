//! Drilling physics end to end: torque and drag against the soft-string model, stick-slip with
//! the paper's bit law, and the paper's scenario starting in steady drilling (docs/physics.md,
//! "The steady start").

mod common;
use common::*;
use drillstring::bit::PaperBit;
use drillstring::contact::ContactParams;
use drillstring::simulation::Simulation;
use drillstring::solver::HhtParams;
use drillstring::system::{Inputs, Model, StringParams};
use drillstring::well::{Hole, HoleSection, Shape};

/// A uniform 5" string on bottom in a straight 8½" hole, rotating and fed steadily.
fn rotating_in_hole(inc: f64, length: f64, inputs: &Inputs, bit: PaperBit, h: f64) -> Simulation {
    let path = straight_path(inc, 0.0);
    let (model, q) = uniform_model(
        &path,
        tube(0.127, 0.1086, length, None),
        47.5,
        StringParams::default(),
    );
    let hole = Hole::new(vec![HoleSection {
        top: -100.0,
        bottom: length + 100.0,
        shape: Shape::Circle {
            radius: 0.2159 / 2.0,
        },
    }])
    .unwrap();
    let mut model: Model = model
        .with_contact(hole, ContactParams::default())
        .with_bit(Box::new(bit), inputs.wob_setpoint);
    model.set_inputs(inputs);
    Simulation::steady(model, q, HhtParams::default(), h).unwrap()
}

/// Steady rotation in a straight hole inclined 30° and 60°: surface torque and hook load within
/// 3 % of the soft-string model Σ μ r_p w sin(inc) Δs + TOB and W cos(inc) − WOB − drag, and
/// within 1 % once the pipe's climb up the wall (normal force reduced by 1/√(1 + μ²)) is allowed.
#[test]
fn torque_and_drag_match_the_soft_string_model() {
    let (length, od, id) = (3000.0, 0.127, 0.1086);
    let inputs = Inputs {
        top_drive_speed: 2.0 * std::f64::consts::PI,
        wob_setpoint: 50e3,
        block_velocity: 0.0035,
        autodriller: false,
        flow_rate: 0.0,
        setpoints: drillstring::feed::Setpoints::DEFAULT,
    };
    let bit = PaperBit {
        kf: 0.0,
        ..PaperBit::default()
    };
    let mu = ContactParams::default().friction;
    for inc in [30.0_f64, 60.0] {
        let mut sim = rotating_in_hole(inc, length, &inputs, bit, 1e-4);
        let (mut torque, mut hook, mut n) = (0.0, 0.0, 0);
        for k in 0..4000 {
            sim.step(1e-4).unwrap();
            if k >= 2000 {
                let o = sim.outputs();
                torque += o.surface_torque;
                hook += o.hook_load;
                n += 1;
            }
        }
        let (torque, hook) = (torque / n as f64, hook / n as f64);
        // The reference, computed here from the data.
        let w = 7850.0 * std::f64::consts::PI / 4.0 * (od * od - id * id) * 9.80665;
        let (rp, omega, feed) = (od / 2.0, inputs.top_drive_speed, inputs.block_velocity);
        let slip = (omega * omega * rp * rp + feed * feed).sqrt();
        let normal = w * inc.to_radians().sin() * length;
        let spin = omega;
        let tob = bit.mu
            * (spin.tanh() + bit.alpha1 * spin / (1.0 + bit.alpha2 * spin * spin))
            * inputs.wob_setpoint;
        let torque_ref = mu * rp * normal * (omega * rp / slip) + tob;
        let hook_ref =
            w * length * inc.to_radians().cos() - inputs.wob_setpoint - mu * normal * feed / slip;
        let climb = 1.0 / (1.0 + (mu * omega * rp / slip).powi(2)).sqrt();
        let torque_climb = mu * rp * normal * climb * (omega * rp / slip) + tob;
        let e_t = (torque - torque_ref) / torque_ref;
        let e_h = (hook - hook_ref) / hook_ref;
        let e_c = (torque - torque_climb) / torque_climb;
        eprintln!(
            "inc {inc}°: surface torque {torque:.1} N·m vs soft string {torque_ref:.1} ({e_t:+.2e}), with climb {torque_climb:.1} ({e_c:+.2e}); hook {hook:.0} N vs {hook_ref:.0} ({e_h:+.2e})"
        );
        assert!(e_t.abs() < 0.03 && e_h.abs() < 0.03);
        assert!(e_c.abs() < 0.01, "with the climb: {e_c}");
    }
}

/// Stick-slip index (max − min)/(2 mean) of the bit speed.
fn stick_slip_index(speeds: &[f64]) -> (f64, f64, f64) {
    let max = speeds.iter().cloned().fold(f64::MIN, f64::max);
    let min = speeds.iter().cloned().fold(f64::MAX, f64::min);
    let mean = speeds.iter().sum::<f64>() / speeds.len() as f64;
    ((max - min) / (2.0 * mean), min, max)
}

/// A torsionally soft string (2000 m of 5" pipe over 200 m of 8" collars, vertical) with the
/// paper's TOB law, whose torque falls with speed: at 30 rpm the bit speed falls to near zero
/// periodically (stick-slip), at 150 rpm it stays near the mean.
#[test]
fn stick_slip_at_low_speed_and_not_at_high_speed() {
    let path = straight_path(0.0, 0.0);
    let sections = [
        tube(0.127, 0.1086, 2000.0, None),
        tube(0.2032, 0.0714, 200.0, None),
    ];
    let mesh = || {
        drillstring::string::DrillString::mesh(
            &sections,
            &drillstring::string::Material::default(),
            &path,
            2200.0,
            &drillstring::string::MeshRule::uniform(47.5),
        )
        .unwrap()
    };
    let hole = Hole::new(vec![HoleSection {
        top: -10.0,
        bottom: 2300.0,
        shape: Shape::Circle {
            radius: 0.3112 / 2.0,
        },
    }])
    .unwrap();
    let h = 5e-4;
    let mut report = Vec::new();
    for rpm in [30.0, 150.0] {
        let inputs = Inputs {
            top_drive_speed: rpm * std::f64::consts::PI / 30.0,
            wob_setpoint: 50e3,
            block_velocity: 0.0,
            autodriller: true,
            flow_rate: 0.0,
            setpoints: drillstring::feed::Setpoints::DEFAULT,
        };
        let string = mesh();
        let q = string.reference_coordinates(&path);
        let mut model = Model::new(string, &path, StringParams::default())
            .with_contact(hole.clone(), ContactParams::default())
            .with_bit(Box::new(PaperBit::default()), inputs.wob_setpoint);
        model.set_inputs(&inputs);
        let mut sim = Simulation::steady(model, q, HhtParams::default(), h).unwrap();
        let mut speeds = Vec::new();
        let horizon = 40.0;
        for k in 0..(horizon / h) as usize {
            sim.step(h).unwrap();
            if k as f64 * h > 20.0 {
                speeds.push(sim.outputs().bit_angular_velocity);
            }
        }
        let (index, min, max) = stick_slip_index(&speeds);
        eprintln!(
            "{rpm} rpm: bit speed {min:.3} to {max:.3} rad/s (top {:.3}), stick-slip index {index:.2}",
            inputs.top_drive_speed
        );
        report.push((rpm, index, min, inputs.top_drive_speed));
    }
    let (_, low_index, low_min, low_speed) = report[0];
    let (_, high_index, high_min, high_speed) = report[1];
    assert!(
        low_min < 0.1 * low_speed,
        "30 rpm: the bit should nearly stop, min {low_min}"
    );
    assert!(low_index > 0.8, "30 rpm: index {low_index}");
    assert!(
        high_min > 0.5 * high_speed,
        "150 rpm: the bit should keep turning, min {high_min}"
    );
    assert!(high_index < 0.5, "150 rpm: index {high_index}");
}

/// The paper's scenario starts in steady drilling: the bit axial velocity in the first second
/// departs from the feed by no more than it does in the steady vibration that follows.
#[test]
fn paper_scenario_starts_without_a_transient() {
    let sc = drillstring::config::Scenario::paper();
    let inputs = Inputs::default();
    let mut sim = Simulation::from_scenario(&sc, &inputs).unwrap();
    let o = sim.outputs();
    assert!(
        (o.bit_depth - sc.bit_depth).abs() < 0.05,
        "bit on bottom: md {}",
        o.bit_depth
    );
    assert!((o.bit_axial_velocity - inputs.block_velocity).abs() < 1e-6);
    let (mut first, mut steady) = (0.0_f64, 0.0_f64);
    let dt = 2e-3;
    for k in 1..=(3.0 / dt) as usize {
        sim.step(dt).unwrap();
        let dev = (sim.outputs().bit_axial_velocity - inputs.block_velocity).abs();
        if k as f64 * dt <= 1.0 {
            first = first.max(dev)
        } else {
            steady = steady.max(dev)
        }
    }
    eprintln!(
        "bit axial velocity − feed: first second {first:.4} m/s, seconds 1–3 {steady:.4} m/s"
    );
    assert!(
        first <= 1.1 * steady,
        "start transient {first} vs steady vibration {steady}"
    );
}

/// With Khulief's form of the bit law (the formation a spring k_f on the bit's depth), the rock
/// restrains the bit: in the paper's scenario its axial velocity stays within 3 x0 ω of the feed
/// (a bit riding a surface x0 sin θ moves at x0 ω), where the prescribed-force law drives the
/// string's axial resonance.
#[test]
fn formation_bit_law_keeps_the_bit_riding_the_bottom() {
    let mut sc = drillstring::config::Scenario::paper();
    sc.bit.law = drillstring::config::BitLawKind::Formation;
    let inputs = Inputs::default();
    let mut sim = Simulation::from_scenario(&sc, &inputs).unwrap();
    let bound = 3.0 * sc.bit.x0 * inputs.top_drive_speed;
    let mut worst = 0.0_f64;
    for _ in 0..1000 {
        sim.step(2e-3).unwrap();
        worst = worst.max((sim.outputs().bit_axial_velocity - inputs.block_velocity).abs());
    }
    eprintln!(
        "formation law: bit axial velocity within {worst:.4} m/s of the feed (bound {bound:.4})"
    );
    assert!(worst < bound, "{worst} vs {bound}");
}

/// The default scenario's steady start with the elements' tangent kept through the load
/// increment (the default, docs/numerics.md, "The steady start's solver") is plain Newton's
/// equilibrium: the coordinates agree within 1e-6 m or rad, and the first 100 ms of the
/// outputs within 1e-5 of their size.
#[test]
fn steady_start_with_the_elements_tangent_kept_is_plain_newtons() {
    use drillstring::config::{Scenario, StartKind};
    use drillstring::solver::Refresh;
    let file =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("resources/default_scenario.json");
    let sc = Scenario::from_file(&file).unwrap();
    let start = |refresh: Refresh| {
        let (mut model, mut q) = Model::from_scenario(&sc).unwrap();
        model.set_inputs(&Inputs::default());
        let clock = std::time::Instant::now();
        let v = model
            .initial_state_with(StartKind::Steady, &mut q, refresh, &mut |_| {})
            .unwrap();
        eprintln!(
            "{refresh:?}: statics {:.3} s",
            clock.elapsed().as_secs_f64()
        );
        (model, q, v)
    };
    let (kept, plain) = (start(Refresh::Loads), start(Refresh::Every));
    let dq = kept
        .1
        .iter()
        .zip(&plain.1)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    eprintln!("largest coordinate difference {dq:.3e}");
    assert!(dq < 1e-6, "coordinates differ by {dq:.3e}");
    let run = |(model, q, v): (Model, Vec<f64>, Vec<f64>)| {
        let params = HhtParams {
            tol: sc.solver.tolerance,
            step_tolerance: sc.solver.step_tolerance,
            ..HhtParams::with_alpha(sc.solver.hht_alpha)
        };
        let mut sim = Simulation::new(model, &q, &v, params, sc.solver.internal_step).unwrap();
        (0..100)
            .map(|_| {
                sim.step(1e-3).unwrap();
                let o = sim.outputs();
                [
                    o.bit_axial_velocity,
                    o.bit_angular_velocity,
                    o.weight_on_bit,
                    o.surface_torque,
                    o.hook_load,
                ]
            })
            .collect::<Vec<_>>()
    };
    let (a, b) = (run(kept), run(plain));
    for k in 0..5 {
        let size = b.iter().map(|o| o[k].abs()).fold(0.0, f64::max);
        let diff = a
            .iter()
            .zip(&b)
            .map(|(x, y)| (x[k] - y[k]).abs())
            .fold(0.0, f64::max);
        eprintln!("output {k}: largest difference {diff:.3e} of {size:.3e}");
        assert!(diff <= 1e-5 * size, "output {k}: {diff:.3e} of {size:.3e}");
    }
}
