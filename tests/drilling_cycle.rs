//! The drilling cycle off bottom (docs/drilling.md, "Off bottom and back"): the bit picked up
//! off bottom and lowered back onto the bottom it cut, the hook load rotating off bottom, the
//! drill-off test against its closed form, and the block's travel limit.

use drillstring::adapter::{Drillstring, GUID, vr};
use drillstring::config::Scenario;
use drillstring::simulation::{Outputs, Simulation};
use drillstring::system::{GRAVITY, Inputs};
use fmi2::{Call, Kind, Status};
use std::f64::consts::{PI, TAU};
use std::path::Path;

const SHORT: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/tests/python/data/short_string.json"
);

/// The short string fed by the block (no autodriller), without the bottom's undulation.
fn short_string_on_the_block() -> Scenario {
    let mut sc = Scenario::from_file(Path::new(SHORT)).unwrap();
    sc.feed.autodriller = false;
    sc.bit.x0 = 0.0;
    sc
}

/// Steps of 2 ms for `seconds` at block velocity `block`, the outputs after each.
fn run(sim: &mut Simulation, block: f64, seconds: f64) -> Vec<Outputs> {
    let inputs = Inputs {
        block_velocity: block,
        ..sim.model().inputs()
    };
    sim.model_mut().set_inputs(&inputs);
    let n = (seconds / 2e-3).round() as usize;
    (0..n)
        .map(|_| {
            sim.step(2e-3).unwrap();
            sim.outputs()
        })
        .collect()
}

/// The string's axial compliance top to bit, Σ L/(EA) over its sections (m/N).
fn axial_compliance(sc: &Scenario) -> f64 {
    let e = sc.material.youngs_modulus;
    sc.string
        .iter()
        .map(|s| s.length / (e * PI / 4.0 * (s.od * s.od - s.id * s.id)))
        .sum()
}

/// Picked up at 5 cm/s, the bit leaves the bottom, carries nothing and cuts nothing; rotating
/// off bottom with the block stopped, the hook load is the string's free weight; lowered again,
/// the bit tags the bottom where it left it.
#[test]
fn off_bottom_and_back() {
    let sc = short_string_on_the_block();
    let mut sim = Simulation::from_scenario(&sc, &Inputs::default()).unwrap();
    let drilling = run(&mut sim, Inputs::default().block_velocity, 1.0);
    assert!(
        drilling
            .iter()
            .all(|o| o.drilling.on_bottom && o.weight_on_bit > 50e3)
    );

    let up = run(&mut sim, -0.05, 4.0);
    let left = up.iter().position(|o| !o.drilling.on_bottom).unwrap();
    let cut = up[left].hole_depth;
    for o in &up[left..] {
        assert!(
            !o.drilling.on_bottom,
            "off bottom from {} s on",
            left as f64 * 2e-3
        );
        assert_eq!((o.weight_on_bit, o.torque_on_bit), (0.0, 0.0));
        assert_eq!(o.hole_depth, cut, "no cutting off bottom");
    }
    let last = up.last().unwrap();
    assert!((last.block_position - (1.0 * 0.0035 - 4.0 * 0.05)).abs() < 1e-9);
    assert!(cut - last.bit_depth > 0.05, "the bit well above the bottom");

    // Rotating off bottom, the block stopped: the hook load is the free weight, the buoyed
    // weight along the axis (the survey builds 2° over 1000 m, so cos(inc) ≥ 0.9995).
    let hold = run(&mut sim, 0.0, 3.0);
    let buoyancy = 1.0 - sc.mud.density / sc.material.density;
    let weight: f64 = sc
        .string
        .iter()
        .map(|s| sc.material.density * PI / 4.0 * (s.od * s.od - s.id * s.id) * s.length)
        .sum::<f64>()
        * GRAVITY
        * buoyancy;
    let late = &hold[hold.len() / 3..];
    let hook = late.iter().map(|o| o.hook_load).sum::<f64>() / late.len() as f64;
    assert!(
        (hook / weight - 1.0).abs() < 5e-3,
        "hook load {hook:.0} N, free weight {weight:.0} N"
    );
    assert!(late.iter().all(|o| o.hole_depth == cut));
    let mean = |o: &[Outputs]| o.iter().map(|o| o.hook_load).sum::<f64>() / o.len() as f64;
    let picking_up = mean(&up[up.len() / 2..]);

    // Lowered at 5 cm/s: the bit tags the bottom it left, within 1 cm.
    let down = run(&mut sim, 0.05, 5.0);
    let tag = down.iter().position(|o| o.drilling.on_bottom).unwrap();
    println!(
        "off bottom: hook load picking up at 5 cm/s {:.1} kN, rotating {:.1} kN (free weight \
         {:.1} kN), slacking off at 5 cm/s {:.1} kN",
        picking_up / 1e3,
        hook / 1e3,
        weight / 1e3,
        mean(&down[tag / 2..tag]) / 1e3
    );
    assert!(down[..tag].iter().all(|o| o.hole_depth == cut));
    // Within the communication step it tags in, the bit cuts for less than 2 ms.
    assert!((down[tag].hole_depth - cut).abs() < 1e-6);
    assert!(
        (down[tag].bit_depth - cut).abs() < 0.01,
        "tagged at {:.4} m, the bottom at {cut:.4} m",
        down[tag].bit_depth
    );
}

/// The drill-off test: the block stopped with the bit on bottom, the WOB decays as the bit drills
/// off. With the drillability law ROP = c_d W ω/2π and the string (compliance 1/k_s) in series
/// with the formation spring k_f, W(t) = W₀ exp(−t/τ), τ = 2π (1/k_s + 1/k_f)/(c_d ω).
#[test]
fn drill_off_decays_as_the_closed_form() {
    let sc = short_string_on_the_block();
    let mut sim = Simulation::from_scenario(&sc, &Inputs::default()).unwrap();
    run(&mut sim, Inputs::default().block_velocity, 0.5);
    let off = run(&mut sim, 0.0, 8.0);
    let window = &off[1000..];
    let omega = window.iter().map(|o| o.bit_angular_velocity).sum::<f64>() / window.len() as f64;
    // Least squares of ln W against t over 2–8 s.
    let (t, w): (Vec<f64>, Vec<f64>) = window
        .iter()
        .enumerate()
        .map(|(k, o)| ((k as f64 + 1000.0) * 2e-3, o.weight_on_bit.ln()))
        .unzip();
    let n = t.len() as f64;
    let (tm, wm) = (t.iter().sum::<f64>() / n, w.iter().sum::<f64>() / n);
    let slope = t
        .iter()
        .zip(&w)
        .map(|(a, b)| (a - tm) * (b - wm))
        .sum::<f64>()
        / t.iter().map(|a| (a - tm).powi(2)).sum::<f64>();
    let tau = -1.0 / slope;
    let expected = TAU * (axial_compliance(&sc) + 1.0 / sc.bit.kf) / (sc.bit.drillability * omega);
    assert!(
        (tau / expected - 1.0).abs() < 0.03,
        "drill-off τ {tau:.3} s, closed form {expected:.3} s"
    );
    println!("drill-off: τ {tau:.3} s (FMU), {expected:.3} s (closed form)");
}

/// Through the FMI layer: a block velocity beyond ±1 m/s is refused; a step that would pull the
/// block more than 30 m above its start is discarded, the state kept.
#[test]
fn the_block_stays_within_the_rig() {
    let log = Box::new(|_: Status, _: &str, _: &str| {});
    let mut inst = fmi2::Instance::<Drillstring>::new("cycle", GUID, None, false, log).unwrap();
    assert_eq!(inst.setup_experiment(None, 0.0, None), Status::Ok);
    let real = |inst: &mut fmi2::Instance<Drillstring>, r: u32, x: f64| {
        inst.set_numbers(Call::SetReal, Kind::Real, &[r], &[x])
    };
    assert_eq!(
        inst.set_strings(&[vr::CONFIG_FILE], &[Some(SHORT.into())]),
        Status::Ok
    );
    assert_eq!(
        inst.set_numbers(Call::SetBoolean, Kind::Boolean, &[vr::AUTODRILLER], &[0.0]),
        Status::Ok
    );
    assert_eq!(inst.enter_initialization(), Status::Ok);
    assert_eq!(inst.exit_initialization(), Status::Ok);
    assert_eq!(real(&mut inst, vr::BLOCK_VELOCITY, -1.5), Status::Error);
    assert_eq!(real(&mut inst, vr::BLOCK_VELOCITY, 1.5), Status::Error);
    assert_eq!(real(&mut inst, vr::BLOCK_VELOCITY, -1.0), Status::Ok);
    assert_eq!(inst.do_step(0.0, 0.01), Status::Ok);
    assert_eq!(inst.do_step(0.01, 31.0), Status::Discard);
    assert_eq!(inst.last_successful_time(), 0.01);
    let mut block = [0.0];
    assert_eq!(
        inst.get_numbers(Call::GetReal, Kind::Real, &[vr::BLOCK_POSITION], &mut block),
        Status::Ok
    );
    assert!((block[0] + 0.01).abs() < 1e-9, "{}", block[0]);
}

/// A steady start needs the bit fed down: a negative block velocity at the start is refused
/// with a message that says so.
#[test]
fn a_steady_start_picking_up_is_refused() {
    let sc = short_string_on_the_block();
    let inputs = Inputs {
        block_velocity: -0.01,
        ..Inputs::default()
    };
    let e = Simulation::from_scenario(&sc, &inputs)
        .err()
        .unwrap()
        .to_string();
    assert!(
        e.contains("block_velocity -0.01 m/s") && e.contains("feed down"),
        "{e}"
    );
}

/// The soft-string hook load (N) of a string moving along the J-well of `tests/data/j_well.json`
/// with the bit off bottom: from the bit up, dT/ds = w cos θ + f μ |w sin θ − T dθ/ds|, f = +1
/// picking up (friction adds to the tension), −1 slacking off; θ from the survey (vertical to
/// 200 m, an arc to 45° at 500 m, then straight), w the buoyed weight per length of each section.
fn soft_string_hook_load(sc: &Scenario, mu: f64, f: f64) -> f64 {
    let buoyancy = 1.0 - sc.mud.density / sc.material.density;
    let mut tops = Vec::new();
    let mut md = 0.0;
    for s in &sc.string {
        let w = sc.material.density * PI / 4.0 * (s.od * s.od - s.id * s.id) * GRAVITY;
        tops.push((md, w * buoyancy));
        md += s.length;
    }
    let weight = |md: f64| tops.iter().rev().find(|(top, _)| md >= *top).unwrap().1;
    let build = (45f64.to_radians(), 200.0, 500.0);
    let inclination = |md: f64| build.0 * ((md - build.1) / (build.2 - build.1)).clamp(0.0, 1.0);
    let curvature = |md: f64| {
        if md > build.1 && md < build.2 {
            build.0 / (build.2 - build.1)
        } else {
            0.0
        }
    };
    let ds = 1e-3;
    let mut tension = 0.0;
    let mut md = sc.bit_depth;
    while md > 0.0 {
        let m = (md - ds / 2.0).max(0.0);
        let (w, theta) = (weight(m), inclination(m));
        let normal = (w * theta.sin() - tension * curvature(m)).abs();
        tension += (w * theta.cos() + f * mu * normal) * ds;
        md -= ds;
    }
    tension
}

/// Pick-up and slack-off in a J-well, the string not turning: the hook loads against the
/// soft-string model with axial friction, within 5 %; picking up is heavier than slacking off.
#[test]
fn pick_up_and_slack_off_in_a_j_well() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/j_well.json");
    let mut sc = Scenario::from_file(Path::new(path)).unwrap();
    sc.feed.autodriller = false;
    sc.bit.x0 = 0.0;
    let still = Inputs {
        top_drive_speed: 0.0,
        block_velocity: 0.0,
        ..Inputs::default()
    };
    let mut sim = Simulation::from_scenario(&sc, &still).unwrap();
    let mean = |o: &[Outputs]| o.iter().map(|o| o.hook_load).sum::<f64>() / o.len() as f64;
    let up = run(&mut sim, -0.05, 8.0);
    let picking_up = mean(&up[up.len() * 5 / 8..]);
    assert!(up[up.len() / 2..].iter().all(|o| !o.drilling.on_bottom));
    let down = run(&mut sim, 0.05, 6.0);
    let slacking_off = mean(&down[down.len() * 2 / 3..]);
    assert!(down.iter().all(|o| !o.drilling.on_bottom));
    let mu = sc.friction.coefficient;
    let (pu, so) = (
        soft_string_hook_load(&sc, mu, 1.0),
        soft_string_hook_load(&sc, mu, -1.0),
    );
    println!(
        "J-well, μ {mu}: pick-up {:.1} kN (soft string {:.1}), slack-off {:.1} kN (soft string \
         {:.1}), free {:.1} kN",
        picking_up / 1e3,
        pu / 1e3,
        slacking_off / 1e3,
        so / 1e3,
        soft_string_hook_load(&sc, 0.0, 1.0) / 1e3
    );
    assert!((picking_up / pu - 1.0).abs() < 0.05);
    assert!((slacking_off / so - 1.0).abs() < 0.05);
    assert!(picking_up > slacking_off);
}
