//! The mud motor (docs/physics.md, "The mud motor"): its rotor's exact tangent, the no-load
//! speed off bottom, the torque balance on bottom, the stall, and the autodriller's torque and
//! differential-pressure modes holding their setpoints. Print the figures with
//! `cargo test --release --test mud_motor -- --nocapture`.

mod common;
use common::{steps_of_2ms, tangent};
use drillstring::config::Scenario;
use drillstring::feed::{Mode, Setpoints};
use drillstring::motor::Motor;
use drillstring::simulation::{Outputs, Simulation};
use drillstring::solver::Dynamics;
use drillstring::string::FIRST_FREE;
use drillstring::system::{Inputs, Model};
use std::f64::consts::TAU;
use std::path::Path;

const SHORT: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/tests/python/data/short_string.json"
);

/// Of the order of a 6¾-in. 7/8-lobe PDM: 14.6 L/rev, 5 MPa stall at 1900 L/min.
const MOTOR: Motor = Motor {
    displacement: 0.0146,
    volumetric_efficiency: 0.9,
    torque_efficiency: 0.8,
    stall_pressure: 5e6,
    rated_flow: 0.0315,
    rotor_inertia: 0.5,
};

/// The short string with a motor in place of the near-bit stabilizer, the bottom flat.
fn motor_string() -> Scenario {
    let mut sc = Scenario::from_file(Path::new(SHORT)).unwrap();
    sc.bit.x0 = 0.0;
    let n = sc.string.len();
    sc.string[n - 2].name = "mud motor".into();
    sc.string[n - 2].motor = Some(MOTOR);
    sc.validate().unwrap();
    sc
}

/// The default inputs at the rated flow, the autodriller released (the block feeds).
fn pumping() -> Inputs {
    Inputs {
        autodriller: false,
        flow_rate: MOTOR.rated_flow,
        ..Inputs::default()
    }
}

/// Steps of 2 ms for `seconds` with `inputs`, the outputs after each.
fn run(sim: &mut Simulation, inputs: Inputs, seconds: f64) -> Vec<Outputs> {
    sim.model_mut().set_inputs(&inputs);
    steps_of_2ms(sim, seconds)
}

fn mean(xs: impl Iterator<Item = f64>) -> f64 {
    let (s, n) = xs.fold((0.0, 0), |(s, n), x| (s + x, n + 1));
    s / n as f64
}

/// The iteration matrix's rotor row and the bit's rotation row, and every row's rotor column,
/// against central differences of the residual I + w F in accelerations, velocities and
/// coordinates, each entry relative to its row's largest.
#[test]
fn the_rotor_tangent_matches_finite_differences() {
    let sc = motor_string();
    let mut sim = Simulation::from_scenario(&sc, &pumping()).unwrap();
    let (q0, v0) = (sim.hht().q().to_vec(), sim.hht().v().to_vec());
    let model = sim.model_mut();
    let n = q0.len();
    let (r, _) = model.string().motor().unwrap();
    let b = model.bit_node() + 3;
    // A state off the steady one: the rotor and the bit turning at other speeds, accelerating.
    let (mut q, mut v) = (q0, v0);
    q[r] += 0.3;
    v[r] *= 0.8;
    v[b] += 0.4;
    let a: Vec<f64> = (0..n).map(|k| 0.1 * (k as f64 * 0.37).sin()).collect();
    model.begin_step(&q);
    let w = 0.9;
    let pattern = model.pattern().clone();
    let residual = |model: &mut Model, q: &[f64], v: &[f64], a: &[f64]| -> Vec<f64> {
        let (mut i, mut f) = (vec![0.0; n], vec![0.0; n]);
        model.evaluate(0.0, q, v, a, &mut i, &mut f, None);
        (FIRST_FREE..n).map(|k| i[k] + w * f[k]).collect()
    };
    for (name, c, h) in [
        ("∂/∂a", [1.0, 0.0, 0.0], 1e-4),
        ("∂/∂v", [0.0, 1.0, 0.0], 1e-6),
        ("∂/∂q", [0.0, 0.0, 1.0], 1e-8),
    ] {
        let mut values = vec![0.0; pattern.nnz()];
        let (mut i, mut f) = (vec![0.0; n], vec![0.0; n]);
        model.evaluate(
            0.0,
            &q,
            &v,
            &a,
            &mut i,
            &mut f,
            Some(tangent(&mut values, c, w)),
        );
        let entry = |row: usize, col: usize| {
            pattern
                .position(row - FIRST_FREE, col - FIRST_FREE)
                .map_or(0.0, |p| values[p])
        };
        let shifted = |col: usize, d: f64| {
            let (mut qq, mut vv, mut aa) = (q.clone(), v.clone(), a.clone());
            let x = match c {
                [1.0, _, _] => &mut aa,
                [_, 1.0, _] => &mut vv,
                _ => &mut qq,
            };
            x[col] += d;
            (qq, vv, aa)
        };
        let mut fd = vec![vec![0.0; n]; n];
        let columns: Vec<usize> = (b - 3..n).collect();
        for &col in &columns {
            let (qp, vp, ap) = shifted(col, h);
            let (qm, vm, am) = shifted(col, -h);
            let (rp, rm) = (
                residual(model, &qp, &vp, &ap),
                residual(model, &qm, &vm, &am),
            );
            for row in FIRST_FREE..n {
                fd[row][col] = (rp[row - FIRST_FREE] - rm[row - FIRST_FREE]) / (2.0 * h);
            }
        }
        for row in [b, r] {
            let scale = columns
                .iter()
                .fold(0.0_f64, |s, &c| s.max(fd[row][c].abs()));
            for &col in &columns {
                let (exact, diff) = (entry(row, col), fd[row][col]);
                assert!(
                    (exact - diff).abs() <= 1e-5 * scale + 1e-9,
                    "{name} row {row} col {col}: exact {exact:e}, finite difference {diff:e} (row scale {scale:e})"
                );
            }
            eprintln!("{name}, row {row}: within 1e-5 of {scale:.3e}");
        }
    }
}

/// Picked up off bottom at the rated flow, the rotor carries no load and turns at the no-load
/// speed 2π η_v q/V [M1], its differential pressure zero; the bit turns at the string's speed
/// plus the rotor's.
#[test]
fn off_bottom_the_rotor_turns_at_its_no_load_speed() {
    let mut sim = Simulation::from_scenario(&motor_string(), &pumping()).unwrap();
    let lifting = Inputs {
        block_velocity: -0.05,
        ..pumping()
    };
    let up = run(&mut sim, lifting, 3.0);
    assert!(!up.last().unwrap().drilling.on_bottom);
    let held = Inputs {
        block_velocity: 0.0,
        ..pumping()
    };
    let off = run(&mut sim, held, 2.0);
    let last = &off[off.len() / 2..];
    let free = TAU * MOTOR.volumetric_efficiency * MOTOR.rated_flow / MOTOR.displacement;
    let speed = mean(last.iter().map(|o| o.motor.speed));
    let dp = mean(last.iter().map(|o| o.motor.differential_pressure));
    eprintln!("off bottom: rotor {speed:.4} rad/s vs η_v q/V {free:.4} rad/s, Δp {dp:.1} Pa");
    assert!(
        (speed - free).abs() < 1e-3 * free,
        "rotor {speed} vs {free}"
    );
    assert!(dp.abs() < 1e-3 * MOTOR.stall_pressure, "Δp {dp}");
}

/// Drilling at the rated flow on the autodriller, the motor carries the bit's torque: T = TOB,
/// Δp = 2π TOB/(η_t V) [M2], the rotor at the speed [M1] gives at that pressure; the housing
/// passes the reaction to the string, so the surface torque is the TOB plus the motorless
/// string's wall friction at the same WOB (the bit's torque itself differs: it turns faster).
#[test]
fn on_bottom_the_motor_carries_the_bit_torque() {
    let sc = motor_string();
    let holding = Inputs {
        autodriller: true,
        ..pumping()
    };
    let mut sim = Simulation::from_scenario(&sc, &holding).unwrap();
    let on = run(&mut sim, holding, 2.0);
    let last = &on[on.len() / 2..];
    let tob = mean(last.iter().map(|o| o.torque_on_bit));
    let torque = mean(last.iter().map(|o| o.motor.torque));
    let dp = mean(last.iter().map(|o| o.motor.differential_pressure));
    let speed = mean(last.iter().map(|o| o.motor.speed));
    let by_hand = TAU * tob / (MOTOR.torque_efficiency * MOTOR.displacement);
    let speed_by_hand = TAU / MOTOR.displacement
        * (MOTOR.volumetric_efficiency * MOTOR.rated_flow - MOTOR.leakage() * by_hand);
    let surface = mean(last.iter().map(|o| o.surface_torque));
    let mut bare = sc.clone();
    let n = bare.string.len();
    bare.string[n - 2].motor = None;
    let mut plain = Simulation::from_scenario(&bare, &holding).unwrap();
    let rotary = run(&mut plain, holding, 2.0);
    let rotary = &rotary[rotary.len() / 2..];
    let surface_rotary = mean(rotary.iter().map(|o| o.surface_torque));
    let wob = mean(last.iter().map(|o| o.weight_on_bit));
    let wob_rotary = mean(rotary.iter().map(|o| o.weight_on_bit));
    let tob_rotary = mean(rotary.iter().map(|o| o.torque_on_bit));
    let (wall, wall_rotary) = (surface - tob, surface_rotary - tob_rotary);
    eprintln!(
        "on bottom: TOB {tob:.1} N·m, motor {torque:.1} N·m; Δp {dp:.0} Pa vs 2π TOB/(η_t V) \
         {by_hand:.0} Pa; rotor {speed:.4} vs {speed_by_hand:.4} rad/s; surface torque \
         {surface:.1} N·m (WOB {wob:.0} N), the wall's {wall:.1} N·m; without the motor \
         {surface_rotary:.1} N·m, TOB {tob_rotary:.1} N·m (WOB {wob_rotary:.0} N), the wall's \
         {wall_rotary:.1} N·m"
    );
    assert!(tob > 1000.0, "the bit must cut: TOB {tob}");
    assert!((torque - tob).abs() < 0.01 * tob);
    assert!((dp - by_hand).abs() < 0.01 * by_hand);
    assert!((speed - speed_by_hand).abs() < 0.01 * speed_by_hand);
    assert!(
        (wall - wall_rotary).abs() < 0.02 * surface,
        "{wall} vs {wall_rotary}"
    );
}

/// Fed faster than it drills, the bit's torque rises until the rotor stops: there the bit's
/// torque is the motor's stall torque η_t V p_stall/2π at the rated flow [M1]–[M2], and the
/// differential pressure the stall pressure; the bit turns at the string's speed from then on.
#[test]
fn the_rotor_stalls_at_the_stall_pressure() {
    let mut sim = Simulation::from_scenario(&motor_string(), &pumping()).unwrap();
    let feeding = Inputs {
        block_velocity: 0.05,
        ..pumping()
    };
    let out = run(&mut sim, feeding, 8.0);
    let k = out
        .iter()
        .position(|o| o.motor.speed <= 0.0)
        .unwrap_or_else(|| {
            let o = out.last().unwrap();
            panic!(
                "no stall: TOB {} N·m, WOB {} N, rotor {} rad/s at the end",
                o.torque_on_bit, o.weight_on_bit, o.motor.speed
            )
        });
    let stall = MOTOR.torque_efficiency * MOTOR.displacement * MOTOR.stall_pressure / TAU;
    let (o, before) = (&out[k], &out[k - 1]);
    eprintln!(
        "stall after {:.3} s: TOB {:.0} N·m vs stall torque {stall:.0} N·m, Δp {:.0} Pa (a step \
         before: {:.0} Pa, rotor {:.3} rad/s) vs {:.0} Pa, WOB {:.0} N",
        (k + 1) as f64 * 2e-3,
        o.torque_on_bit,
        o.motor.differential_pressure,
        before.motor.differential_pressure,
        before.motor.speed,
        MOTOR.stall_pressure,
        o.weight_on_bit
    );
    assert!((o.torque_on_bit - stall).abs() < 0.03 * stall);
    assert!(
        (o.motor.differential_pressure - MOTOR.stall_pressure).abs() < 0.02 * MOTOR.stall_pressure
    );
}

/// The autodriller in its torque and differential-pressure modes, switched to from the WOB
/// mode after 2 s, holds its setpoint within 3 % on average over the last 10 s of 60 s (it holds
/// the measurement filtered over 1 s, as a rig's does). The setpoints ask for 5–7 % more WOB
/// than the start's 100 kN: above about 112 kN this string's torsion grows into stick-slip.
#[test]
fn the_torque_and_pressure_modes_hold_their_setpoints() {
    let holding = Inputs {
        autodriller: true,
        ..pumping()
    };
    for (mode, setpoint) in [(Mode::Torque, 5000.0), (Mode::DifferentialPressure, 2.7e6)] {
        let mut sim = Simulation::from_scenario(&motor_string(), &holding).unwrap();
        run(&mut sim, holding, 2.0);
        let setpoints = Setpoints {
            mode,
            torque: 5000.0,
            differential_pressure: 2.7e6,
            ..Setpoints::DEFAULT
        };
        let out = run(
            &mut sim,
            Inputs {
                setpoints,
                ..holding
            },
            60.0,
        );
        let held = |o: &Outputs| match mode {
            Mode::Torque => o.surface_torque,
            _ => o.motor.differential_pressure,
        };
        let last = &out[out.len() - 5000..];
        let value = mean(last.iter().map(held));
        let spread = mean(last.iter().map(|o| (held(o) - value).powi(2))).sqrt();
        eprintln!(
            "{mode:?}: mean {value:.0} vs setpoint {setpoint:.0} ({:+.2} %), rms about it \
             {spread:.0}, WOB {:.0} N at the end",
            100.0 * (value - setpoint) / setpoint,
            out.last().unwrap().weight_on_bit
        );
        assert!(
            (value - setpoint).abs() < 0.03 * setpoint,
            "{mode:?}: {value} vs {setpoint}"
        );
    }
}
