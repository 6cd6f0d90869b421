//! Benchmark: the paper's full model, Case II by default (resources/case2.json: Table 1 string,
//! near-vertical well, casing, open hole with the elliptical bottom 150 m, wall contact, bit law)
//! started in steady drilling at 60 rpm and 100 kN. In one run: a fixed 0.05 ms reference, fixed
//! 0.1 ms steps (the paper's), and the scenario's step control (error-controlled steps when
//! `solver.step_tolerance` > 0). Prints for each the steps taken, steps/s, wall seconds per
//! simulated second, the share of time in residual, tangent, factorization and solve, and the
//! largest deviation of the bit outputs from the reference over their range.
//!
//! cargo run --release --example bench [simulated seconds, default 1] [--case FILE]
//!     [--no-contact] [--no-reference] [--tolerance TOL] [--max-step S[,S...]] [--compare]
//!
//! `--case resources/default_scenario.json` runs Case I (circular hole). `--tolerance` and
//! `--max-step` override the scenario's step control. `--compare` adds the unoptimised
//! reference kernels (dual-number element and contact forces) at fixed 0.1 ms.

use drillstring::config::Scenario;
use drillstring::simulation::{Outputs, Simulation};
use drillstring::system::Inputs;
use std::time::Instant;

/// Outputs are compared every millisecond (also the communication step).
const SAMPLE: f64 = 1e-3;

struct Run {
    label: String,
    wall: f64,
    samples: Vec<Outputs>,
}

fn run(label: &str, sc: &Scenario, horizon: f64, contact: bool, reference: bool) -> Run {
    let t0 = Instant::now();
    let mut sim = Simulation::from_scenario(sc, &Inputs::default()).expect("steady start");
    if !contact {
        sim.model_mut().remove_contact();
    }
    let start = t0.elapsed().as_secs_f64();
    let n = (horizon / SAMPLE).round() as usize;
    let mut samples = Vec::with_capacity(n);
    let t0 = Instant::now();
    for _ in 0..n {
        if reference {
            sim.step_reference(SAMPLE)
        } else {
            sim.step(SAMPLE)
        }
        .expect("step");
        samples.push(sim.outputs());
    }
    let wall = t0.elapsed().as_secs_f64();
    let st = sim.hht().stats;
    let s = sim.model().string();
    println!(
        "[{label}] {} elements, {} unknowns ({} matrix entries), contact {}; steady start {start:.2} s",
        s.elements.len(),
        s.pattern().n,
        s.pattern().nnz(),
        if contact { "on" } else { "off" }
    );
    println!(
        "[{label}] {} steps ({} rejected) over {horizon} s in {wall:.3} s: {:.0} steps/s, {:.3} wall s per simulated s",
        st.steps,
        st.rejected_steps,
        st.steps as f64 / wall,
        wall / horizon
    );
    let share = |x: f64| 100.0 * x / wall;
    let other = wall
        - st.residual_time
        - st.tangent_time
        - st.factor_time
        - st.solve_time
        - st.force_update_time;
    println!(
        "[{label}] time: residual {:.1} %, tangent {:.1} %, factorization {:.1} %, solve {:.1} %, \
         force update M Δa {:.1} %, other (predictor, updates, geometry, outputs) {:.1} %",
        share(st.residual_time),
        share(st.tangent_time),
        share(st.factor_time),
        share(st.solve_time),
        share(st.force_update_time),
        share(other)
    );
    println!(
        "[{label}] Newton iterations/step {:.3}, factorizations {}, failed steps {}",
        st.iterations as f64 / st.steps as f64,
        st.factorizations,
        st.failed_steps
    );
    Run {
        label: label.to_string(),
        wall,
        samples,
    }
}

type Pick = fn(&Outputs) -> f64;
const FIELDS: [(&str, Pick); 4] = [
    ("bit_axial_velocity", |o| o.bit_axial_velocity),
    ("bit_angular_velocity", |o| o.bit_angular_velocity),
    ("weight_on_bit", |o| o.weight_on_bit),
    ("surface_torque", |o| o.surface_torque),
];

/// The largest deviation of each bit output from the reference, over the reference's range.
fn deviations(run: &Run, reference: &Run) -> [f64; 4] {
    FIELDS.map(|(_, pick)| {
        let diff = run
            .samples
            .iter()
            .zip(&reference.samples)
            .map(|(a, b)| (pick(a) - pick(b)).abs())
            .fold(0.0_f64, f64::max);
        let values = || reference.samples.iter().map(pick);
        let range = values().fold(f64::MIN, f64::max) - values().fold(f64::MAX, f64::min);
        diff / range.max(f64::MIN_POSITIVE)
    })
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let horizon: f64 = args.iter().find_map(|a| a.parse().ok()).unwrap_or(1.0);
    let flag = |f: &str| args.iter().any(|a| a == f);
    let value = |f: &str| {
        args.iter()
            .position(|a| a == f)
            .map(|i| args[i + 1].clone())
    };
    let contact = !flag("--no-contact");
    let case = value("--case").map_or_else(
        || std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("resources/case2.json"),
        std::path::PathBuf::from,
    );
    let mut sc = Scenario::from_file(&case).expect("scenario");
    if let Some(t) = value("--tolerance") {
        sc.solver.step_tolerance = t.parse().expect("tolerance");
    }
    // Several largest steps, comma-separated, give one step-control run each.
    let max_steps: Vec<f64> = value("--max-step").map_or_else(
        || vec![sc.solver.internal_step],
        |v| v.split(',').map(|x| x.parse().expect("max step")).collect(),
    );
    sc.solver.internal_step = max_steps[0];
    println!(
        "scenario {}; step control: internal_step {} s, step_tolerance {}",
        case.display(),
        sc.solver.internal_step,
        sc.solver.step_tolerance
    );
    let fixed = |h: f64| {
        let mut f = sc.clone();
        f.solver.internal_step = h;
        f.solver.step_tolerance = 0.0;
        f
    };
    let mut runs = Vec::new();
    if !flag("--no-reference") {
        runs.push(run("fixed 0.05 ms", &fixed(5e-5), horizon, contact, false));
    }
    runs.push(run("fixed 0.1 ms", &fixed(1e-4), horizon, contact, false));
    for &h in &max_steps {
        let mut c = sc.clone();
        c.solver.internal_step = h;
        let label = format!("step control, max {h} s");
        runs.push(run(&label, &c, horizon, contact, false));
    }
    if flag("--compare") {
        runs.push(run(
            "fixed 0.1 ms, reference kernels",
            &fixed(1e-4),
            horizon,
            contact,
            true,
        ));
    }
    let base = runs
        .iter()
        .find(|r| r.label == "fixed 0.1 ms")
        .expect("run");
    for r in &runs {
        println!(
            "{:>32}: {:.3} wall s per simulated s, {:.2}x the fixed 0.1 ms run's speed",
            r.label,
            r.wall / horizon,
            base.wall / r.wall
        );
    }
    if flag("--no-reference") {
        return;
    }
    let reference = &runs[0];
    for r in &runs[1..] {
        let d = deviations(r, reference);
        let text: Vec<String> = FIELDS
            .iter()
            .zip(d)
            .map(|((name, _), x)| format!("{name} {:.2} %", 100.0 * x))
            .collect();
        println!(
            "{:>32}: largest deviation from fixed 0.05 ms over {horizon} s, of the range: {}",
            r.label,
            text.join(", ")
        );
    }
}
