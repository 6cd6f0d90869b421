//! Error-controlled HHT-α steps (docs/numerics.md, "Step control"): agreement with fine fixed
//! steps, communication points hit exactly, the step shrinking at a contact impact, and a
//! restore that repeats the run bit for bit with the controller's memory.

use drillstring::config::{BitLawKind, Scenario};
use drillstring::simulation::{Outputs, Simulation};
use drillstring::system::Inputs;

/// The short vertical string (tests/data/vertical_detournay.json) with the formation law and
/// the block velocity as the feed, at the default step control (1 ms, 1e-7).
fn short() -> Scenario {
    let mut sc = Scenario::from_json(include_str!("data/vertical_detournay.json"), None).unwrap();
    sc.bit.law = BitLawKind::Formation;
    sc
}

const DRILLING: Inputs = Inputs {
    top_drive_speed: 2.0 * std::f64::consts::PI,
    wob_setpoint: 0.0,
    block_velocity: 0.001,
    autodriller: false,
    flow_rate: 0.0,
    setpoints: drillstring::feed::Setpoints::DEFAULT,
};

/// The block lifts the string by 10 cm at 1 s and lowers it again at 3 s: the bit leaves the
/// bottom and lands on it again (an impact of several hundred kN).
fn bounce(t: f64) -> Inputs {
    let block_velocity = match t {
        t if (1.0..1.5).contains(&t) => -0.2,
        t if (3.0..3.5).contains(&t) => 0.2,
        _ => DRILLING.block_velocity,
    };
    Inputs {
        block_velocity,
        ..DRILLING
    }
}

fn run(sim: &mut Simulation, horizon: f64, dt: f64, at: fn(f64) -> Inputs) -> Vec<Outputs> {
    (0..(horizon / dt).round() as usize)
        .map(|_| {
            let inputs = at(sim.time());
            sim.model_mut().set_inputs(&inputs);
            sim.step(dt).unwrap();
            sim.outputs()
        })
        .collect()
}

/// Over 3 s of drilling, the default step control keeps the bit's axial and angular velocity,
/// the WOB and the surface torque within 1 % of their range of a fixed 0.05 ms run, in fewer
/// than a fifth of the steps.
#[test]
fn error_control_agrees_with_fine_fixed_steps() {
    let sc = short();
    let mut fine = sc.clone();
    fine.solver.internal_step = 5e-5;
    fine.solver.step_tolerance = 0.0;
    let mut a = Simulation::from_scenario(&sc, &DRILLING).unwrap();
    let mut b = Simulation::from_scenario(&fine, &DRILLING).unwrap();
    let (ra, rb) = (
        run(&mut a, 3.0, 1e-2, |_| DRILLING),
        run(&mut b, 3.0, 1e-2, |_| DRILLING),
    );
    type Pick = fn(&Outputs) -> f64;
    let fields: [(&str, Pick); 4] = [
        ("bit_axial_velocity", |o| o.bit_axial_velocity),
        ("bit_angular_velocity", |o| o.bit_angular_velocity),
        ("weight_on_bit", |o| o.weight_on_bit),
        ("surface_torque", |o| o.surface_torque),
    ];
    for (name, pick) in fields {
        let diff = ra
            .iter()
            .zip(&rb)
            .map(|(x, y)| (pick(x) - pick(y)).abs())
            .fold(0.0, f64::max);
        let hi = rb.iter().map(pick).fold(f64::MIN, f64::max);
        let lo = rb.iter().map(pick).fold(f64::MAX, f64::min);
        eprintln!(
            "{name}: largest deviation {:.3} % of the range {:.3e}",
            100.0 * diff / (hi - lo),
            hi - lo
        );
        assert!(diff <= 0.01 * (hi - lo), "{name}: {diff} of {}", hi - lo);
    }
    let (na, nb) = (a.hht().steps_taken(), b.hht().steps_taken());
    eprintln!("steps: {na} error-controlled, {nb} fixed");
    assert!(na * 5 < nb);
}

/// The step levels: powers of two of the largest step down to the floor, which is a level of
/// its own (a tenth by default), then halves of it for Newton's failures; a floor that is a
/// power of two gives exactly the powers of two, and one outside [2^−12, 1] is clamped to it.
#[test]
fn the_levels_are_powers_of_two_down_to_the_floor() {
    let mut p = drillstring::solver::HhtParams::default();
    let steps = |p: &drillstring::solver::HhtParams| -> Vec<f64> {
        (0..=12).map(|k| p.level_fraction(k)).collect()
    };
    assert_eq!(p.error_level(), 4);
    let expected = [1.0, 0.5, 0.25, 0.125, 0.1, 0.05, 0.025];
    assert_eq!(steps(&p)[..7], expected);
    p.error_floor = 1.0 / 16.0;
    let powers: Vec<f64> = (0..=12).map(|k| 0.5_f64.powi(k)).collect();
    assert_eq!((p.error_level(), steps(&p)), (4, powers.clone()));
    for (floor, level) in [(1.0, 0), (0.3, 2), (0.0, 12), (f64::NAN, 12), (-1.0, 12)] {
        p.error_floor = floor;
        assert_eq!(p.error_level(), level, "floor {floor}");
        let s = steps(&p);
        assert!(
            s.iter().all(|&h| h > 0.0 && h <= 1.0),
            "floor {floor}: {s:?}"
        );
        assert!(s.windows(2).all(|w| w[1] < w[0]), "floor {floor}: {s:?}");
    }
    p.error_floor = 0.0;
    assert_eq!(steps(&p), powers);
}

/// Communication steps that are not multiples of the internal step end exactly where asked, in
/// equal internal steps no longer than the level's.
#[test]
fn communication_points_are_hit_exactly() {
    let mut sim = Simulation::from_scenario(&short(), &DRILLING).unwrap();
    let h = 3.7e-3;
    for _ in 0..50 {
        let (t, steps) = (sim.time(), sim.hht().steps_taken());
        sim.step(h).unwrap();
        assert_eq!(sim.time(), t + h);
        // Four steps of 0.925 ms while the level stays at 1 ms.
        if sim.hht().next_step(1e-3) == 1e-3 {
            assert_eq!(sim.hht().steps_taken() - steps, 4);
        }
    }
}

/// A communication step that is no multiple of the level's step (2.2 ms at the short string's
/// 0.5 ms) is split into equal steps, whose matrix serves every interval: over 1 s of drilling
/// the controller factors no more often than with 2 ms communication steps (plus two), where a
/// remainder step would change the matrix twice per interval (900 factorizations a second).
#[test]
fn an_uneven_communication_step_keeps_its_factorization() {
    let factorizations = |dt: f64| {
        let mut sim = Simulation::from_scenario(&short(), &DRILLING).unwrap();
        run(&mut sim, 1.0, dt, |_| DRILLING);
        let st = sim.hht().stats;
        eprintln!(
            "{dt} s: {} steps, {} factorizations",
            st.steps, st.factorizations
        );
        (st.steps, st.factorizations)
    };
    let (even_steps, even) = factorizations(2e-3);
    let (uneven_steps, uneven) = factorizations(2.2e-3);
    assert!(uneven <= even + 2, "{uneven} against {even}");
    // Equal steps of 0.44 ms: 0.5/0.44 of the even run's steps, within a fifth.
    assert!(
        uneven_steps as f64 <= 1.2 * even_steps as f64,
        "{uneven_steps} against {even_steps}"
    );
}

/// The step shrinks where the bit lands on bottom: after the landing it reaches the error floor
/// (a tenth of the largest step), at most half the smallest step of the drilling before the
/// lift, and more steps are spent per second of bouncing than of drilling.
#[test]
fn step_shrinks_at_a_contact_impact() {
    let mut sim = Simulation::from_scenario(&short(), &DRILLING).unwrap();
    let mut smallest_before = f64::MAX;
    let mut smallest_after = f64::MAX;
    let mut steps_drilling = 0;
    let dt = 1e-2;
    for k in 0..500 {
        let t = k as f64 * dt;
        let before = sim.hht().steps_taken();
        sim.model_mut().set_inputs(&bounce(t));
        sim.step(dt).unwrap();
        let h = sim.hht().next_step(sim.internal_step());
        if t < 1.0 {
            smallest_before = smallest_before.min(h);
            steps_drilling += sim.hht().steps_taken() - before;
        } else if t > 3.5 {
            smallest_after = smallest_after.min(h);
        }
    }
    let steps_bouncing = sim.hht().steps_taken() as f64 - 0.0;
    eprintln!(
        "smallest step drilling {smallest_before:e} s, after the landing {smallest_after:e} s; {steps_drilling} steps in the first second, {steps_bouncing} in all"
    );
    assert!(
        smallest_after <= sim.internal_step() / 10.0 * (1.0 + 1e-9),
        "{smallest_after}"
    );
    assert!(smallest_before >= 2.0 * smallest_after);
    assert!(steps_bouncing > 5.0 * steps_drilling as f64);
}

/// Save, run, restore, run again: the same outputs bit for bit, through the serialized state,
/// while the controller is changing its step (around the landing).
#[test]
fn restore_with_error_control_repeats_the_run_bit_for_bit() {
    let mut sim = Simulation::from_scenario(&short(), &DRILLING).unwrap();
    run(&mut sim, 3.4, 1e-2, bounce);
    let json = serde_json::to_string(&sim.save()).unwrap();
    let first = run(&mut sim, 0.6, 1e-2, bounce);
    sim.restore(&serde_json::from_str(&json).unwrap()).unwrap();
    let again = run(&mut sim, 0.6, 1e-2, bounce);
    assert_eq!(format!("{first:?}"), format!("{again:?}"));
    assert!(first.iter().any(|o| o.steps_taken > 0.0));
}

/// The step control's estimate h |γ − ½| |q̈_{n+1} − q̈_n| of fixed steps of h, largest over the
/// free coordinates and the steps from t0 to t1, over the tolerance (docs/numerics.md).
fn fixed_step_error_ratio(sc: &Scenario, inputs: &Inputs, h: f64, t0: f64, t1: f64) -> f64 {
    let mut fixed = sc.clone();
    fixed.solver.internal_step = h;
    fixed.solver.step_tolerance = 0.0;
    let mut sim = Simulation::from_scenario(&fixed, inputs).unwrap();
    let ff = drillstring::solver::Dynamics::first_free(sim.model());
    let gamma = sim.hht().params.gamma;
    let mut prev = sim.hht().a().to_vec();
    let mut largest: f64 = 0.0;
    while sim.time() < t1 - 1e-9 {
        sim.step(h).unwrap();
        let a = sim.hht().a();
        if sim.time() > t0 {
            let jump = a[ff..]
                .iter()
                .zip(&prev[ff..])
                .fold(0.0_f64, |m, (x, y)| m.max((x - y).abs()));
            largest = largest.max(h * (gamma - 0.5).abs() * jump);
        }
        prev.copy_from_slice(a);
    }
    largest / sc.solver.step_tolerance
}

/// Where fixed steps of the largest size keep the error estimate within half the tolerance,
/// the step control runs at that size once the start's transient has died out. Smooth Case II
/// (the paper's well on the default mesh, 60 rpm, 100 kN): before, each growth to 1 ms was
/// refused on its first step, whose estimate still holds the accelerations the 0.5 ms steps
/// left above the 1 ms steps' reach, and every refusal doubled the wait for the next growth,
/// so the run stayed at 0.5 ms (docs/numerics.md, "Step control").
#[test]
fn the_step_grows_to_the_largest_where_its_error_allows() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let sc = Scenario::from_file(&root.join("resources/case2.json")).unwrap();
    let inputs = Inputs::default();
    let h_max = sc.solver.internal_step;
    let (t0, t1) = (5.0, 10.0);
    let ratio = fixed_step_error_ratio(&sc, &inputs, h_max, t0, t1);
    let mut sim = Simulation::from_scenario(&sc, &inputs).unwrap();
    let steps_to = |sim: &mut Simulation, t: f64| {
        while sim.time() < t - 1e-9 {
            sim.step(1e-3).unwrap();
        }
        sim.hht().steps_taken()
    };
    let before = steps_to(&mut sim, t0);
    let steps = steps_to(&mut sim, t1) - before;
    let largest = ((t1 - t0) / h_max).round() as u64;
    eprintln!(
        "fixed {h_max} s steps: largest error ratio {ratio:.3} over {t0}–{t1} s; \
         the step control took {steps} steps there ({largest} at {h_max} s)"
    );
    assert!(
        ratio < 0.5,
        "the premise: fixed steps within half the tolerance"
    );
    assert!(steps <= largest + largest / 50, "{steps} steps");
}
