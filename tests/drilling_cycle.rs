//! The drilling cycle off bottom (docs/drilling.md, "Off bottom and back"): the bit picked up
//! off bottom and lowered back onto the bottom it cut, the hook load rotating off bottom, the
//! drill-off test against its closed form, and the block's travel limit.

mod common;
use common::steps_of_2ms;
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

/// The short string without the bottom's undulation, to be fed by the block
/// ([`on_the_block`]).
fn short_string_on_the_block() -> Scenario {
    let mut sc = Scenario::from_file(Path::new(SHORT)).unwrap();
    sc.bit.x0 = 0.0;
    sc
}

/// The default inputs with the autodriller released: the block velocity feeds.
fn on_the_block() -> Inputs {
    Inputs {
        autodriller: false,
        ..Inputs::default()
    }
}

/// Steps of 2 ms for `seconds` at block velocity `block`, the outputs after each.
fn run(sim: &mut Simulation, block: f64, seconds: f64) -> Vec<Outputs> {
    let inputs = Inputs {
        block_velocity: block,
        ..sim.model().inputs()
    };
    sim.model_mut().set_inputs(&inputs);
    steps_of_2ms(sim, seconds)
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
    let mut sim = Simulation::from_scenario(&sc, &on_the_block()).unwrap();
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
    let mut sim = Simulation::from_scenario(&sc, &on_the_block()).unwrap();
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
        ..on_the_block()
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

/// The soft-string hook load (N) of a string moving along the J-well of `resources/j_well.json`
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
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/resources/j_well.json");
    let mut sc = Scenario::from_file(Path::new(path)).unwrap();
    sc.bit.x0 = 0.0;
    let still = Inputs {
        top_drive_speed: 0.0,
        block_velocity: 0.0,
        ..on_the_block()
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

/// Steps of 2 ms for `seconds` with the top-drive speed ramped linearly from its value to
/// `speed` (rad/s), the block held; the outputs after each.
fn ramp_top(sim: &mut Simulation, speed: f64, seconds: f64) -> Vec<Outputs> {
    let from = sim.model().inputs().top_drive_speed;
    let n = (seconds / 2e-3).round() as usize;
    (1..=n)
        .map(|k| {
            let inputs = Inputs {
                top_drive_speed: from + (speed - from) * k as f64 / n as f64,
                block_velocity: 0.0,
                ..sim.model().inputs()
            };
            sim.model_mut().set_inputs(&inputs);
            sim.step(2e-3).unwrap();
            sim.outputs()
        })
        .collect()
}

/// The short string on the block under `law` ("tanh" or "stick"), drilling 1 s at 60 rpm, then
/// the top drive ramped to 0 over 2 s and held 12 s, the block held: the outputs at rest.
fn stopped(law: &str) -> (Simulation, Vec<Outputs>) {
    let mut sc = short_string_on_the_block();
    sc.friction.law = serde_json::from_str(&format!("\"{law}\"")).unwrap();
    let mut sim = Simulation::from_scenario(&sc, &on_the_block()).unwrap();
    let w0 = sim.model().inputs().top_drive_speed;
    ramp_top(&mut sim, w0, 1.0);
    ramp_top(&mut sim, 0.0, 2.0);
    let rest = ramp_top(&mut sim, 0.0, 12.0);
    (sim, rest)
}

/// The stick law starts from the steady start of the tanh law (the start's statics balances
/// the tanh friction; the stick memories begin with its slip): drilling at 60 rpm, the first
/// 0.5 s agree with the tanh law's to 1 % of the bit speed and the WOB.
#[test]
fn the_stick_law_starts_where_the_tanh_law_does() {
    let first = |law: &str| {
        let mut sc = short_string_on_the_block();
        sc.friction.law = serde_json::from_str(&format!("\"{law}\"")).unwrap();
        let mut sim = Simulation::from_scenario(&sc, &on_the_block()).unwrap();
        let w0 = sim.model().inputs().top_drive_speed;
        ramp_top(&mut sim, w0, 0.5)
    };
    let (tanh, stick) = (first("tanh"), first("stick"));
    let (w0, wob0) = (tanh[0].bit_angular_velocity, tanh[0].weight_on_bit);
    let worst = tanh
        .iter()
        .zip(&stick)
        .fold((0.0_f64, 0.0_f64), |(a, b), (x, y)| {
            (
                a.max((x.bit_angular_velocity - y.bit_angular_velocity).abs() / w0),
                b.max((x.weight_on_bit - y.weight_on_bit).abs() / wob0),
            )
        });
    println!(
        "stick against tanh over the first 0.5 s: bit speed {:.2e}, WOB {:.2e}",
        worst.0, worst.1
    );
    assert!(worst.0 < 0.01 && worst.1 < 0.01, "{worst:?}");
}

/// Under the stick law a stopped string comes to rest and holds its trapped torque, where the
/// tanh law creeps; restarted, the bit breaks away when its torque reaches the static limit
/// μ_s/μ_k μ W (docs/physics.md, "Static friction").
#[test]
fn stopped_rotation_holds_its_torque_and_breaks_away() {
    let rpm = 60.0 / TAU;
    let (_, creeping) = stopped("tanh");
    let (mut sim, rest) = stopped("stick");
    let at = |r: &[Outputs], t: f64| r[(t / 2e-3) as usize - 1];
    for t in [1.0, 3.0, 6.0, 9.0, 12.0] {
        let (c, s) = (at(&creeping, t), at(&rest, t));
        println!(
            "{t:>4} s after the stop: tanh {:.0} N·m at {:.3} rpm, stick {:.0} N·m at {:.4} rpm",
            c.surface_torque,
            c.bit_angular_velocity * rpm,
            s.surface_torque,
            s.bit_angular_velocity * rpm
        );
    }
    let late = &rest[(9.0 / 2e-3) as usize..];
    let still = late
        .iter()
        .map(|o| o.bit_angular_velocity.abs() * rpm)
        .fold(0.0, f64::max);
    let (lo, hi) = late.iter().fold((f64::MAX, f64::MIN), |(lo, hi), o| {
        (lo.min(o.surface_torque), hi.max(o.surface_torque))
    });
    let end = *rest.last().unwrap();
    println!(
        "stick law 9–12 s after the stop: bit at most {still:.4} rpm, surface torque {lo:.0}–{hi:.0} N·m"
    );
    assert!(
        still < 0.05,
        "the bit at rest 7 s after the stop: {still} rpm"
    );
    assert!(
        (hi - lo) < 0.01 * hi,
        "the trapped torque held: {lo}–{hi} N·m"
    );
    let crept = creeping.last().unwrap();
    println!(
        "internal steps over the 15 s: tanh {}, stick {}",
        crept.steps_taken, end.steps_taken
    );
    // The stick law must not force small steps: at most twice the tanh law's (1.49× measured).
    assert!(end.steps_taken <= 2.0 * crept.steps_taken);
    assert!(
        crept.surface_torque < 0.5 * end.surface_torque,
        "the tanh law creeps the torque away: {} against {} N·m",
        crept.surface_torque,
        end.surface_torque
    );
    // At rest the bit's torque is within its static limit: |T| ≤ μ_s/μ_k μ W.
    let sc = short_string_on_the_block();
    let ratio = sc.friction.static_ratio;
    let limit = |o: &Outputs| sc.bit.mu * o.weight_on_bit;
    assert!(end.torque_on_bit <= ratio * limit(&end) && end.torque_on_bit > 0.5 * limit(&end));

    let w0 = Inputs::default().top_drive_speed;
    let restart = ramp_top(&mut sim, w0, 2.0);
    let band = sc.friction.stick_velocity / sim.model().bit_radius();
    let broke = restart
        .iter()
        .position(|o| o.bit_angular_velocity.abs() > band)
        .expect("the bit turns again");
    let held = restart[..broke]
        .iter()
        .map(|o| o.torque_on_bit / limit(o))
        .fold(0.0, f64::max);
    let peak = restart
        .iter()
        .map(|o| o.surface_torque)
        .fold(f64::MIN, f64::max);
    println!(
        "restart: the bit breaks away {:.3} s into the ramp at T/(μW) = {held:.4} (μ_s/μ_k {ratio}); \
         surface torque peak {peak:.0} N·m, {:.0} N·m held at rest",
        broke as f64 * 2e-3,
        end.surface_torque
    );
    assert!(
        (held - ratio).abs() < 0.02 * ratio,
        "breakaway at the static limit: {held} vs {ratio}"
    );
    assert!(peak > end.surface_torque);
}

/// Engaged with the bit off bottom, the autodriller lowers the string at its largest velocity
/// until the bit tags, then holds its setpoint against the zero it took off bottom; released,
/// the block velocity feeds again.
#[test]
fn the_autodriller_engages_off_bottom_tags_and_holds() {
    let sc = short_string_on_the_block();
    let mut sim = Simulation::from_scenario(&sc, &Inputs::default()).unwrap();
    let drilled = run(&mut sim, 0.0, 2.0);
    assert!(drilled.iter().all(|o| o.drilling.on_bottom));
    // Released: the block velocity feeds, the autodriller's command ignored.
    let released = Inputs {
        autodriller: false,
        ..sim.model().inputs()
    };
    sim.model_mut().set_inputs(&released);
    let up = run(&mut sim, -0.05, 3.0);
    assert!(up.iter().all(|o| o.feed_velocity == -0.05));
    let rotating = run(&mut sim, 0.0, 4.0);
    let off_bottom = rotating[rotating.len() / 2..]
        .iter()
        .map(|o| o.hook_load)
        .sum::<f64>()
        / (rotating.len() - rotating.len() / 2) as f64;
    assert!(rotating.iter().all(|o| !o.drilling.on_bottom));
    let gap = rotating.last().unwrap().hole_depth - rotating.last().unwrap().bit_depth;

    let engaged = Inputs {
        autodriller: true,
        ..sim.model().inputs()
    };
    sim.model_mut().set_inputs(&engaged);
    let vmax = sc.feed.max_block_velocity;
    let down = run(&mut sim, 0.0, 60.0);
    let tag = down
        .iter()
        .position(|o| o.drilling.on_bottom)
        .expect("the bit tags");
    let lowering = &down[(0.5 / 2e-3) as usize..tag];
    assert!(
        lowering
            .iter()
            .all(|o| (o.feed_velocity - vmax).abs() < 1e-12),
        "off bottom the autodriller lowers at max_block_velocity: {:?}",
        lowering
            .iter()
            .map(|o| o.feed_velocity)
            .step_by(250)
            .collect::<Vec<_>>()
    );
    let expected = gap / vmax;
    let tagged = tag as f64 * 2e-3;
    let zero = sim
        .model()
        .drilling()
        .and_then(|d| d.state.autodriller)
        .unwrap()
        .off_bottom_hook_load;
    let last = &down[down.len() - 2500..];
    let wob = last.iter().map(|o| o.weight_on_bit).sum::<f64>() / last.len() as f64;
    let setpoint = Inputs::default().wob_setpoint;
    println!(
        "engaged {gap:.3} m off bottom: tags after {tagged:.2} s (gap/max_block_velocity \
         {expected:.2} s); zero {:.1} kN against {:.1} kN rotating off bottom; WOB over the \
         last 5 s {:.1} kN (setpoint {:.0})",
        zero / 1e3,
        off_bottom / 1e3,
        wob / 1e3,
        setpoint / 1e3
    );
    assert!((tagged - expected).abs() < 0.1 * expected + 1.0);
    assert!((zero - off_bottom).abs() < 0.005 * off_bottom);
    assert!((wob - setpoint).abs() < 0.05 * setpoint, "WOB {wob} N");
}
