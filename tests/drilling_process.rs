//! The drilling process at the bit (docs/drilling.md): the bit cuts its own hole at the rate its
//! law gives, the autodriller holds the WOB setpoint, and the drilling outputs (ROP, depth of
//! cut, MSE, stick-slip index, bit on bottom) agree with independent numbers.

use drillstring::config::{BitLawKind, Scenario};
use drillstring::simulation::{Outputs, Simulation};
use drillstring::system::Inputs;
use std::f64::consts::{PI, TAU};

/// A short vertical string (1150 m) with the depth-of-cut law: tests/data/vertical_detournay.json,
/// in equal elements of at most 30 m (the tests are of the bit law and the drilling process;
/// the frequency rule's finer mesh would only triple their cost).
fn vertical() -> Scenario {
    let mut sc = Scenario::from_json(include_str!("data/vertical_detournay.json"), None).unwrap();
    sc.bit.law = BitLawKind::Detournay;
    sc.mesh.max_frequency = 0.0;
    sc
}

/// The paper's well on the paper's mesh (elements of at most 47.5 m): these tests are of the
/// drilling process, which the mesh does not change in smooth drilling, at a quarter of the
/// default mesh's cost.
fn paper_on_its_own_mesh() -> Scenario {
    let mut sc = Scenario::paper();
    sc.mesh.max_frequency = 0.0;
    sc
}

fn rpm(r: f64) -> f64 {
    r * PI / 30.0
}

/// Runs for `horizon` s in communication steps of 10 ms with the inputs `at(t)`; the outputs at
/// the end of each step.
fn run(sim: &mut Simulation, horizon: f64, at: &dyn Fn(f64) -> Inputs) -> Vec<(f64, Outputs)> {
    run_every(sim, horizon, 1e-2, at)
}

fn run_every(
    sim: &mut Simulation,
    horizon: f64,
    dt: f64,
    at: &dyn Fn(f64) -> Inputs,
) -> Vec<(f64, Outputs)> {
    (1..=(horizon / dt).round() as usize)
        .map(|k| {
            let inputs = at(sim.time());
            sim.model_mut().set_inputs(&inputs);
            sim.step(dt).unwrap();
            (k as f64 * dt, sim.outputs())
        })
        .collect()
}

fn mean(s: &[(f64, Outputs)], f: impl Fn(&Outputs) -> f64) -> f64 {
    s.iter().map(|(_, o)| f(o)).sum::<f64>() / s.len() as f64
}

/// Detournay's steady state at a WOB the autodriller holds above the wearflat limit a l σ:
/// d = (W − a l σ)/(a ζ ε), ROP = d ω/2π, TOB = ½ a² ε d + ½ μ γ a (a l σ), MSE = W/A + 2π
/// TOB/(A d). Mean ROP, TOB and MSE over the last 10 s of 20 s at 120 rpm within 3 %; the bit
/// keeps turning (stick-slip index < 0.3).
#[test]
fn detournay_steady_state_matches_the_analytic_values() {
    let sc = vertical();
    let inputs = Inputs {
        top_drive_speed: rpm(120.0),
        wob_setpoint: 40e3,
        block_velocity: 0.0,
        autodriller: true,
        flow_rate: 0.0,
        setpoints: drillstring::feed::Setpoints::DEFAULT,
    };
    let mut sim = Simulation::from_scenario(&sc, &inputs).unwrap();
    let r = run(&mut sim, 20.0, &|_| inputs);
    let late = &r[r.len() / 2..];
    let b = &sc.bit;
    let a = sc.string.last().unwrap().od / 2.0;
    let w = mean(late, |o| o.weight_on_bit);
    let wf = a * b.wear_length * b.contact_stress;
    let d = (w - wf) / (a * b.cutting_force_ratio * b.rock_specific_energy);
    let rop = d * inputs.top_drive_speed / TAU;
    let tob =
        0.5 * a * a * b.rock_specific_energy * d + 0.5 * b.wear_friction * b.bit_geometry * a * wf;
    let area = PI * a * a;
    let mse = w / area + TAU * tob / (area * d);
    let got = [
        mean(late, |o| o.drilling.rop),
        mean(late, |o| o.torque_on_bit),
        mean(late, |o| o.drilling.mse),
    ];
    let ssi = late.last().unwrap().1.drilling.stick_slip_index;
    eprintln!(
        "WOB {w:.0} N: ROP {:.5} m/s vs {rop:.5}, TOB {:.1} N·m vs {tob:.1}, MSE {:.4e} Pa vs {mse:.4e}, SSI {ssi:.4}",
        got[0], got[1], got[2]
    );
    assert!(
        (w - inputs.wob_setpoint).abs() < 0.03 * inputs.wob_setpoint,
        "WOB held: {w}"
    );
    for (x, want) in got.iter().zip([rop, tob, mse]) {
        assert!((x - want).abs() < 0.03 * want, "{x} vs {want}");
    }
    assert!(ssi < 0.3, "120 rpm: stick-slip index {ssi}");
}

/// Stick-slip with the depth-of-cut law: at 30 rpm and 100 kN on the short string the bit
/// stops (stick-slip index > 1). The index agrees within 5 % with a hand computation of
/// (ω_max − ω_min)/(2 ω_mean) from the bit-speed output sampled every 1 ms over the window.
/// Every sample also satisfies Teale's MSE = W/A + ω T/(A ROP) from the other outputs.
#[test]
fn detournay_stick_slip_at_low_speed_and_the_index_by_hand() {
    // Fixed 0.1 ms steps: the bit's impacts in violent stick-slip would drive error-controlled
    // steps deep, and this test is about the law.
    let mut sc = vertical();
    sc.solver.step_tolerance = 0.0;
    sc.solver.internal_step = 1e-4;
    let inputs = Inputs {
        top_drive_speed: rpm(30.0),
        wob_setpoint: 100e3,
        block_velocity: 0.0,
        autodriller: true,
        flow_rate: 0.0,
        setpoints: drillstring::feed::Setpoints::DEFAULT,
    };
    let mut sim = Simulation::from_scenario(&sc, &inputs).unwrap();
    let mut r = run(&mut sim, 20.0, &|_| inputs);
    let dt = 1e-3;
    r.extend(run_every(&mut sim, sc.feed.ssi_window, dt, &|_| inputs));
    let window = &r[r.len() - (sc.feed.ssi_window / dt) as usize..];
    let speeds: Vec<f64> = window.iter().map(|(_, o)| o.bit_angular_velocity).collect();
    let hi = speeds.iter().cloned().fold(f64::MIN, f64::max);
    let lo = speeds.iter().cloned().fold(f64::MAX, f64::min);
    let by_hand = (hi - lo) / (2.0 * speeds.iter().sum::<f64>() / speeds.len() as f64);
    let ssi = r.last().unwrap().1.drilling.stick_slip_index;
    eprintln!(
        "30 rpm, 100 kN: stick-slip index {ssi:.3}, by hand {by_hand:.3}, bit speed {lo:.3} to {hi:.3} rad/s"
    );
    assert!(
        ssi > 1.0 && lo < 0.05 * inputs.top_drive_speed,
        "{ssi}, {lo}"
    );
    assert!((ssi - by_hand).abs() < 0.05 * by_hand);
    let area = PI * (sc.string.last().unwrap().od / 2.0).powi(2);
    for (_, o) in &r {
        let rop = o.drilling.rop.max(drillstring::indicators::MSE_MIN_ROP);
        let teale =
            o.weight_on_bit / area + o.bit_angular_velocity * o.torque_on_bit / (area * rop);
        assert!((o.drilling.mse - teale).abs() <= 1e-9 * teale.abs().max(1.0));
    }
}

/// The autodriller in the paper's well (formation law, 60 rpm): a WOB setpoint step 100 → 150 kN
/// moves the mean WOB within 3 % of the setpoint after 30 s of settling, and the mean ROP rises to
/// what the drillability law gives from the mean of WOB × bit speed, within 5 %.
#[test]
fn autodriller_follows_a_wob_step_in_the_papers_well() {
    let sc = paper_on_its_own_mesh();
    let mut sim = Simulation::from_scenario(&sc, &Inputs::default()).unwrap();
    let step = |t: f64| Inputs {
        wob_setpoint: if t < 5.0 { 100e3 } else { 150e3 },
        ..Inputs::default()
    };
    let r = run(&mut sim, 65.0, &step);
    let before = &r[..500];
    let settled = &r[3500..];
    let law = |s: &[(f64, Outputs)]| {
        sc.bit.drillability * mean(s, |o| o.weight_on_bit * o.bit_angular_velocity.max(0.0)) / TAU
    };
    let (w0, w1) = (
        mean(before, |o| o.weight_on_bit),
        mean(settled, |o| o.weight_on_bit),
    );
    let (rop0, rop1) = (
        mean(before, |o| o.drilling.rop),
        mean(settled, |o| o.drilling.rop),
    );
    eprintln!(
        "WOB {w0:.0} → {w1:.0} N; ROP {rop0:.5} → {rop1:.5} m/s, drillability law {:.5} → {:.5}",
        law(before),
        law(settled)
    );
    assert!((w0 - 100e3).abs() < 0.03 * 100e3 && (w1 - 150e3).abs() < 0.03 * 150e3);
    assert!((rop0 - law(before)).abs() < 0.05 * law(before));
    assert!((rop1 - law(settled)).abs() < 0.05 * law(settled));
    // The calibration: 100 kN at 60 rpm drills the paper's 3.5 mm/s.
    assert!((rop0 - 3.5e-3).abs() < 0.05 * 3.5e-3);
}

/// The default paper run (formation law) keeps the bit's axial velocity of the paper's order:
/// amplitude (max − min)/2 below 30 mm/s over the first 10 s; the prescribed force, for
/// contrast, drives it far beyond (the measured evidence, docs/drilling.md).
#[test]
fn default_paper_run_keeps_the_bit_axial_velocity_of_the_papers_order() {
    let mut amplitudes = Vec::new();
    for law in [BitLawKind::Formation, BitLawKind::Prescribed] {
        let mut sc = paper_on_its_own_mesh();
        sc.bit.law = law;
        let mut sim = Simulation::from_scenario(&sc, &Inputs::default()).unwrap();
        let r = run(&mut sim, 10.0, &|_| Inputs::default());
        let v: Vec<f64> = r.iter().map(|(_, o)| o.bit_axial_velocity).collect();
        let hi = v.iter().cloned().fold(f64::MIN, f64::max);
        let lo = v.iter().cloned().fold(f64::MAX, f64::min);
        amplitudes.push((hi - lo) / 2.0);
    }
    eprintln!(
        "bit axial velocity amplitude over 10 s: formation {:.4} m/s, prescribed {:.4} m/s",
        amplitudes[0], amplitudes[1]
    );
    assert!(amplitudes[0] < 0.030, "{}", amplitudes[0]);
    assert!(amplitudes[1] > 3.0 * amplitudes[0]);
}

/// Bit bounce: with the block velocity as the feed (1 mm/s: about 29 kN, 4 cm of the string's
/// compression), the block lifts the string by 10 cm and lowers it again. While the bit is off
/// bottom the rock carries nothing (WOB = TOB = 0, never a pull), the hole does not deepen and
/// `bit_on_bottom` is false; fed down again, the bit returns to bottom (and bounces on it: the
/// string's axial mode, barely damped, keeps lifting it off).
#[test]
fn bit_bounce_gives_no_load_and_no_cutting() {
    let mut sc = vertical();
    sc.bit.law = BitLawKind::Formation;
    let drilling = Inputs {
        top_drive_speed: rpm(60.0),
        wob_setpoint: 0.0,
        block_velocity: 0.001,
        autodriller: false,
        flow_rate: 0.0,
        setpoints: drillstring::feed::Setpoints::DEFAULT,
    };
    let mut sim = Simulation::from_scenario(&sc, &drilling).unwrap();
    let lift = move |t: f64| Inputs {
        block_velocity: match t {
            t if (1.0..1.5).contains(&t) => -0.2,
            t if (3.0..3.5).contains(&t) => 0.2,
            _ => drilling.block_velocity,
        },
        ..drilling
    };
    let r = run(&mut sim, 8.0, &lift);
    let off: Vec<&Outputs> = r
        .iter()
        .map(|(_, o)| o)
        .filter(|o| !o.drilling.on_bottom)
        .collect();
    eprintln!(
        "{} of {} samples off bottom; WOB at the end {:.0} N",
        off.len(),
        r.len(),
        r.last().unwrap().1.weight_on_bit
    );
    assert!(off.len() > 10, "the bit should leave the bottom");
    for o in &off {
        assert_eq!((o.weight_on_bit, o.torque_on_bit), (0.0, 0.0));
    }
    assert!(r.iter().all(|(_, o)| o.weight_on_bit >= 0.0));
    // No cutting off bottom: the hole depth is constant over every off-bottom stretch.
    for w in r.windows(2) {
        if !w[0].1.drilling.on_bottom && !w[1].1.drilling.on_bottom {
            assert_eq!(w[0].1.hole_depth, w[1].1.hole_depth);
        }
    }
    let back = r
        .iter()
        .filter(|(t, o)| *t > 3.5 && o.drilling.on_bottom)
        .count();
    assert!(back > 10, "back on bottom: {back} samples");
}

/// Saving and restoring a run with the depth-of-cut law (its delay buffer, the autodriller and
/// the speed window included), also through the serialized form, repeats it bit for bit.
#[test]
fn restore_repeats_a_detournay_run_bit_for_bit() {
    let sc = vertical();
    let inputs = Inputs {
        top_drive_speed: rpm(60.0),
        wob_setpoint: 50e3,
        block_velocity: 0.0,
        autodriller: true,
        flow_rate: 0.0,
        setpoints: drillstring::feed::Setpoints::DEFAULT,
    };
    let mut sim = Simulation::from_scenario(&sc, &inputs).unwrap();
    run(&mut sim, 1.0, &|_| inputs);
    let saved = sim.save();
    let json = serde_json::to_string(&saved).unwrap();
    let first = run(&mut sim, 0.5, &|_| inputs);
    sim.restore(&serde_json::from_str(&json).unwrap()).unwrap();
    let again = run(&mut sim, 0.5, &|_| inputs);
    for ((_, a), (_, b)) in first.iter().zip(&again) {
        assert_eq!(format!("{a:?}"), format!("{b:?}"));
    }
}
