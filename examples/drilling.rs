//! The drilling process, measured (docs/drilling.md, "Evidence"): prints the figures behind the
//! default bit law, the autodriller's WOB step response and the depth-of-cut law's steady state.
//!
//! cargo run --release --example drilling -- laws [seconds, default 10]
//!     the paper's well (Case I) at 60 rpm, 100 kN with each bit law: the bit's axial velocity
//!     amplitude, mean WOB and ROP
//! cargo run --release --example drilling -- step [seconds after the step, default 60]
//!     the paper's well with the formation law and the autodriller: WOB setpoint 100 → 150 kN
//!     at 5 s; mean WOB and ROP per 5 s window against the setpoint and the drillability law
//! cargo run --release --example drilling -- detournay [rpm 120] [WOB N 40e3] [seconds 20]
//!     a short vertical string with the depth-of-cut law at a WOB held by the autodriller:
//!     mean ROP and TOB over the second half against Detournay's steady state, and the SSI

use drillstring::config::{BitLawKind, Scenario};
use drillstring::simulation::{Outputs, Simulation};
use drillstring::system::Inputs;
use std::time::Instant;

/// Runs for `horizon` seconds in communication steps of `dt`, with the inputs `at(t)`.
fn run(
    sim: &mut Simulation,
    horizon: f64,
    dt: f64,
    at: &dyn Fn(f64) -> Inputs,
) -> Vec<(f64, Outputs)> {
    let mut out = Vec::new();
    for k in 1..=(horizon / dt).round() as usize {
        let t = sim.time();
        sim.model_mut().set_inputs(&at(t));
        sim.step(dt).expect("step");
        out.push((k as f64 * dt, sim.outputs()));
    }
    out
}

fn amplitude(samples: &[(f64, Outputs)], f: fn(&Outputs) -> f64) -> f64 {
    let lo = samples.iter().map(|(_, o)| f(o)).fold(f64::MAX, f64::min);
    let hi = samples.iter().map(|(_, o)| f(o)).fold(f64::MIN, f64::max);
    (hi - lo) / 2.0
}

fn mean(samples: &[(f64, Outputs)], f: fn(&Outputs) -> f64) -> f64 {
    samples.iter().map(|(_, o)| f(o)).sum::<f64>() / samples.len() as f64
}

fn laws(horizon: f64) {
    for law in [
        BitLawKind::Prescribed,
        BitLawKind::Formation,
        BitLawKind::Detournay,
    ] {
        let mut sc = Scenario::paper();
        sc.bit.law = law;
        let clock = Instant::now();
        let mut sim = Simulation::from_scenario(&sc, &Inputs::default()).expect("start");
        let r = run(&mut sim, horizon, 1e-2, &|_| Inputs::default());
        println!(
            "{:>10}: bit axial velocity amplitude {:6.2} mm/s, mean WOB {:6.1} kN (ripple ±{:5.1}), mean ROP {:5.2} mm/s, SSI {:.2} ({:.0} s wall)",
            law.name(),
            1e3 * amplitude(&r, |o| o.bit_axial_velocity),
            1e-3 * mean(&r, |o| o.weight_on_bit),
            1e-3 * amplitude(&r, |o| o.weight_on_bit),
            1e3 * mean(&r, |o| o.drilling.rop),
            r.last().unwrap().1.drilling.stick_slip_index,
            clock.elapsed().as_secs_f64(),
        );
    }
}

fn step(after: f64) {
    let sc = Scenario::paper();
    let mut sim = Simulation::from_scenario(&sc, &Inputs::default()).expect("start");
    let (t_step, high) = (5.0, 150e3);
    let inputs = move |t: f64| Inputs {
        wob_setpoint: if t >= t_step - 1e-9 { high } else { 100e3 },
        ..Inputs::default()
    };
    let r = run(&mut sim, t_step + after, 1e-2, &inputs);
    let c = sc.bit.drillability;
    println!("WOB setpoint 100 → 150 kN at {t_step} s (formation law, autodriller, 60 rpm)");
    println!(
        "  window (s)   WOB (kN)  surface feed (mm/s)  ROP (mm/s)  drillability ROP at mean WOB (mm/s)"
    );
    for w in r.chunks(500) {
        let (t0, t1) = (w[0].0 - 1e-2, w.last().unwrap().0);
        let wob = mean(w, |o| o.weight_on_bit);
        let rop = mean(w, |o| o.drilling.rop);
        let spin = mean(w, |o| o.bit_angular_velocity);
        println!(
            "  {t0:5.1}–{t1:5.1}  {:8.2}  {:19.3}  {:10.3}  {:10.3}",
            1e-3 * wob,
            1e3 * mean(w, |o| o.feed_velocity),
            1e3 * rop,
            1e3 * c * wob * spin / std::f64::consts::TAU
        );
    }
}

fn detournay(rpm: f64, wob: f64, horizon: f64) {
    let text = include_str!("../tests/data/vertical_detournay.json");
    let mut sc = Scenario::from_json(text, None).expect("scenario");
    sc.bit.law = BitLawKind::Detournay;
    let inputs = Inputs {
        top_drive_speed: rpm * std::f64::consts::PI / 30.0,
        wob_setpoint: wob,
        block_velocity: 0.0,
        autodriller: true,
        flow_rate: 0.0,
        setpoints: drillstring::feed::Setpoints::DEFAULT,
    };
    let mut sim = Simulation::from_scenario(&sc, &inputs).expect("start");
    let r = run(&mut sim, horizon, 1e-2, &|_| inputs);
    let late = &r[r.len() / 2..];
    let b = &sc.bit;
    let a = sc.string.last().unwrap().od / 2.0;
    let w = mean(late, |o| o.weight_on_bit);
    let wf = a * b.wear_length * b.contact_stress;
    let d = (w - wf) / (a * b.cutting_force_ratio * b.rock_specific_energy);
    let rop = d * inputs.top_drive_speed / std::f64::consts::TAU;
    let tob =
        0.5 * a * a * b.rock_specific_energy * d + 0.5 * b.wear_friction * b.bit_geometry * a * wf;
    println!(
        "depth-of-cut law, {rpm} rpm, WOB setpoint {:.0} kN, held (autodriller) at {:.1} kN:",
        1e-3 * wob,
        1e-3 * w
    );
    println!(
        "  ROP {:.3} mm/s (Detournay {:.3}), TOB {:.0} N·m (Detournay {:.0}), depth of cut {:.3} mm (Detournay {:.3}), SSI {:.3}",
        1e3 * mean(late, |o| o.drilling.rop),
        1e3 * rop,
        mean(late, |o| o.torque_on_bit),
        tob,
        1e3 * mean(late, |o| o.drilling.depth_of_cut),
        1e3 * d,
        late.last().unwrap().1.drilling.stick_slip_index
    );
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let num = |i: usize, d: f64| args.get(i).and_then(|s| s.parse().ok()).unwrap_or(d);
    match args.first().map(String::as_str) {
        Some("laws") => laws(num(1, 10.0)),
        Some("step") => step(num(1, 60.0)),
        Some("detournay") => detournay(num(1, 120.0), num(2, 40e3), num(3, 20.0)),
        _ => eprintln!("usage: drilling laws [s] | step [s] | detournay"),
    }
}
