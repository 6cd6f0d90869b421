//! The mesh and the step control where the string vibrates (docs/convergence.md): on a short
//! soft string in stick-slip, the mesh rule at 75 Hz gives the stick-slip index and the bit
//! speed's content above 20 Hz of a mesh with twice its cut-off (the default's 150 Hz); and the step control
//! gets a fixed 0.05 ms run's statistics in no more steps and Newton work than fixed 0.1 ms.

use drillstring::config::Scenario;
use drillstring::signal::{rms_above, stick_slip_index};
use drillstring::simulation::Simulation;
use drillstring::system::Inputs;

const INPUTS: Inputs = Inputs {
    top_drive_speed: std::f64::consts::PI,
    wob_setpoint: 50e3,
    block_velocity: 0.0,
    autodriller: true,
    flow_rate: 0.0,
    setpoints: drillstring::feed::Setpoints::DEFAULT,
};
/// Communication step and horizon (s); the statistics are over the last half.
const DT: f64 = 2e-3;
const HORIZON: f64 = 20.0;

fn soft() -> Scenario {
    Scenario::from_json(include_str!("data/soft_string.json"), None).unwrap()
}

/// The bit speed over the horizon's second half and the integrator's work.
fn run(sc: &Scenario) -> (Vec<f64>, drillstring::solver::StepStats, usize) {
    let mut sim = Simulation::from_scenario(sc, &INPUTS).unwrap();
    let n = (HORIZON / DT).round() as usize;
    let mut speed = Vec::with_capacity(n / 2);
    for k in 0..n {
        sim.step(DT).unwrap();
        if k >= n / 2 {
            speed.push(sim.outputs().bit_angular_velocity);
        }
    }
    (speed, sim.hht().stats, sim.model().string().elements.len())
}

/// SSI and rms above 20 Hz (rad/s) of a bit-speed record.
fn statistics(speed: &[f64]) -> (f64, f64) {
    (stick_slip_index(speed), rms_above(speed, DT, 20.0))
}

#[test]
fn a_mesh_agrees_with_a_mesh_of_twice_its_cut_off() {
    let coarse = soft();
    let mut fine = soft();
    fine.mesh.max_frequency *= 2.0;
    let (a, _, na) = run(&coarse);
    let (b, _, nb) = run(&fine);
    let ((ssi_a, hf_a), (ssi_b, hf_b)) = (statistics(&a), statistics(&b));
    eprintln!(
        "75 Hz ({na} elements): SSI {ssi_a:.4}, rms above 20 Hz {hf_a:.2e} rad/s; \
         finer ({nb}): SSI {ssi_b:.4}, {hf_b:.2e}"
    );
    assert!(
        nb > na + na / 2,
        "the finer mesh has more elements: {na} vs {nb}"
    );
    assert!(ssi_b > 0.5, "the string sticks and slips: SSI {ssi_b}");
    assert!(
        (ssi_a - ssi_b).abs() < 0.05 * ssi_b,
        "SSI {ssi_a} vs {ssi_b}"
    );
    // The slips' own content above 20 Hz, the same within 10 %.
    assert!((hf_a - hf_b).abs() < 0.1 * hf_b, "{hf_a} vs {hf_b}");
}

#[test]
fn step_control_in_stick_slip_costs_no_more_than_fixed_steps_of_its_accuracy() {
    let fixed = |h: f64| {
        let mut sc = soft();
        sc.solver.internal_step = h;
        sc.solver.step_tolerance = 0.0;
        sc
    };
    let (reference, _, _) = run(&fixed(5e-5));
    let (f, fs, _) = run(&fixed(1e-4));
    let (c, cs, _) = run(&soft());
    let ssi = stick_slip_index(&reference);
    let (ssi_f, ssi_c) = (stick_slip_index(&f), stick_slip_index(&c));
    let work = |s: &drillstring::solver::StepStats| s.iterations + s.factorizations;
    eprintln!(
        "SSI: 0.05 ms {ssi:.4}, 0.1 ms {ssi_f:.4}, control {ssi_c:.4}; steps {} vs {}, \
         iterations + factorizations {} vs {}",
        cs.steps,
        fs.steps,
        work(&cs),
        work(&fs)
    );
    assert!(ssi > 0.5, "stick-slip: SSI {ssi}");
    assert!(
        (ssi_f - ssi).abs() < 0.05 * ssi,
        "fixed 0.1 ms: {ssi_f} vs {ssi}"
    );
    assert!(
        (ssi_c - ssi).abs() < 0.05 * ssi,
        "step control: {ssi_c} vs {ssi}"
    );
    assert!(cs.steps <= fs.steps, "{} > {}", cs.steps, fs.steps);
    assert!(work(&cs) <= work(&fs), "{} > {}", work(&cs), work(&fs));
}
