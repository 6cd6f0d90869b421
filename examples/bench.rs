//! Benchmark: the paper's full model, Case II by default (resources/case2.json: Table 1 string,
//! near-vertical well, casing, open hole with the elliptical bottom 150 m, wall contact, bit law)
//! started in steady drilling at 60 rpm, 100 kN, 3.5 mm/s, integrated at the scenario's internal
//! step (0.1 ms). Prints steps/s, wall seconds per simulated second and the share of time in
//! residual, tangent, factorization and solve.
//!
//! cargo run --release --example bench [simulated seconds, default 1] [--case FILE]
//!     [--no-contact] [--compare]
//!
//! `--case resources/default_scenario.json` runs Case I (circular hole).
//!
//! --compare also runs the unoptimised reference kernels (dual-number element and contact
//! forces, sections looked up every step) over the same horizon and reports the speed-up and
//! the largest difference of the bit outputs between the two runs.

use drillstring::config::Scenario;
use drillstring::simulation::{Inputs, Outputs, Simulation};
use std::time::Instant;

struct Run {
    wall: f64,
    samples: Vec<Outputs>,
}

fn run(sc: &Scenario, horizon: f64, contact: bool, reference: bool) -> Run {
    let t0 = Instant::now();
    let mut sim = Simulation::from_scenario(sc, &Inputs::default()).expect("steady start");
    if !contact {
        sim.model.contact = None;
    }
    if reference {
        sim.model.use_reference_kernels();
    }
    let start = t0.elapsed().as_secs_f64();
    let h = sim.internal_step;
    let every = (1e-3 / h).round().max(1.0) as usize;
    let steps = (horizon / h).round() as usize;
    let mut samples = Vec::with_capacity(steps / every + 1);
    let t0 = Instant::now();
    for k in 1..=steps {
        sim.step(h).expect("step");
        if k % every == 0 {
            samples.push(sim.outputs());
        }
    }
    let wall = t0.elapsed().as_secs_f64();
    let st = sim.hht.stats;
    let label = if reference {
        "reference kernels"
    } else {
        "optimised"
    };
    let s = &sim.model.string;
    println!(
        "[{label}] {} elements, {} unknowns ({} matrix entries), contact {}; steady start {start:.2} s",
        s.elements.len(),
        s.pattern().n,
        s.pattern().nnz(),
        if contact { "on" } else { "off" }
    );
    println!(
        "[{label}] {steps} steps of {h} s in {wall:.3} s: {:.0} steps/s, {:.3} wall s per simulated s",
        steps as f64 / wall,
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
    Run { wall, samples }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let horizon: f64 = args.iter().find_map(|a| a.parse().ok()).unwrap_or(1.0);
    let contact = !args.iter().any(|a| a == "--no-contact");
    let compare = args.iter().any(|a| a == "--compare");
    let case = match args.iter().position(|a| a == "--case") {
        Some(i) => std::path::PathBuf::from(&args[i + 1]),
        None => std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("resources/case2.json"),
    };
    let sc = Scenario::from_file(&case).expect("scenario");
    println!("scenario {}", case.display());
    let fast = run(&sc, horizon, contact, false);
    if !compare {
        return;
    }
    let slow = run(&sc, horizon, contact, true);
    println!(
        "speed-up of the optimised code: {:.2}x (same run)",
        slow.wall / fast.wall
    );
    type Pick = fn(&Outputs) -> f64;
    let fields: [(&str, Pick, &str); 5] = [
        ("bit_axial_velocity", |o| o.bit_axial_velocity, "m/s"),
        ("bit_angular_velocity", |o| o.bit_angular_velocity, "rad/s"),
        ("weight_on_bit", |o| o.weight_on_bit, "N"),
        ("torque_on_bit", |o| o.torque_on_bit, "N·m"),
        ("bit_depth", |o| o.bit_depth, "m"),
    ];
    for (name, pick, unit) in fields {
        let diff = fast
            .samples
            .iter()
            .zip(&slow.samples)
            .map(|(a, b)| (pick(a) - pick(b)).abs())
            .fold(0.0_f64, f64::max);
        let range = slow.samples.iter().map(pick).fold(f64::MIN, f64::max)
            - slow.samples.iter().map(pick).fold(f64::MAX, f64::min);
        println!(
            "max |Δ {name}| over {horizon} s: {diff:.3e} {unit} ({:.2e} of its range)",
            diff / range.max(f64::MIN_POSITIVE)
        );
    }
}
