//! Benchmark over the regimes users study (docs/numerics.md, "Benchmark"): smooth Case II
//! drilling, stick-slip at 30 rpm with a constant top speed, the ZTorque rig at 30 rpm, Case II
//! at 150 rpm (whirl, wall impacts) and Detournay bit bounce. For each, in one run: a fixed
//! 0.05 ms reference, fixed 0.1 ms steps (the paper's) and the step control; printed for each
//! run: wall seconds per simulated second, steps/s, steps, rejections, factorizations, Newton
//! iterations per step, and its deviation from the reference — for smooth drilling the largest
//! deviation of the bit outputs over their range, for the others the statistics the studies
//! read (stick-slip index, the bit speed's rms above 20 Hz, spectral peaks, the largest contact
//! force, the mean surface torque).
//!
//! cargo run --release --example bench [--regimes smooth,stick-slip,ztorque,whirl,bounce]
//!     [--scale X] [--meshes 47.5,default] [--tolerance TOL] [--max-step S] [--no-reference]
//!     [--comm S] [--error-floor F] [--compare] [--before] [--stick] [--startup-only]
//!
//! First printed: the start-up of the default scenario (resources/default_scenario.json at the
//! FMI inputs' start values), wall seconds from `Simulation::from_scenario` to the first step,
//! the best of three; `--startup-only` stops there.
//!
//! `--scale` multiplies every regime's horizon (10–30 s). `--tolerance` and `--max-step`
//! override the step control's, `--error-floor` the smallest step the error estimate asks for
//! (a fraction of h_max, `HhtParams::error_floor`), `--comm` every regime's communication step.
//! `--compare` adds the unoptimised reference kernels (dual-number element and contact forces)
//! at fixed 0.1 ms. `--before` adds the previous rounds, in the same run: the step control with
//! the error floor at h_max/16 (62.5 µs), without the first grown step's allowance
//! (`first_grown_ratio` 1), and the 47.5 m mesh at fixed 0.1 ms and with the step control as it
//! was (the error estimate down to h_max/4096); their statistics are compared with this round's reference. `--stick` adds
//! the step control under the stick law (`friction.law = "stick"`), whose deviation from the tanh
//! reference is a difference of laws.

#[path = "regimes/mod.rs"]
mod regimes;

use drillstring::config::MeshEntry;
use drillstring::friction::FrictionLaw;
use regimes::{Metrics, Regime, Trace};

/// One run's settings: label, internal step and step tolerance (None: the scenario's), mesh
/// (None: the `--meshes` one) and error floor (None: the default).
#[derive(Default)]
struct Setting {
    label: &'static str,
    internal_step: Option<f64>,
    tolerance: Option<f64>,
    mesh: Option<MeshEntry>,
    error_floor: Option<f64>,
    /// `HhtParams::first_grown_ratio` (None: the default).
    first_grown_ratio: Option<f64>,
    reference_kernels: bool,
    /// The friction law (`--stick` adds the step control under the stick law).
    friction: FrictionLaw,
}

/// The mesh of the previous round: equal elements of at most 47.5 m per part.
const BEFORE_MESH: MeshEntry = MeshEntry {
    max_element_length: 47.5,
    max_frequency: 0.0,
    return_decay: 0.0,
};

fn describe(r: &Regime, s: &Setting, t: &Trace) {
    let st = &t.stats;
    let steps_per_s = st.steps as f64 / t.wall;
    println!(
        "  {:<24} {:>7.3} {:>8.0} {:>9} {:>8} {:>8} {:>6.2}{}",
        s.label,
        t.wall / r.horizon,
        steps_per_s,
        st.steps,
        st.rejected_steps,
        st.factorizations,
        st.iterations as f64 / st.steps.max(1) as f64,
        t.failed
            .as_ref()
            .map_or(String::new(), |f| format!("  FAILED {f}"))
    );
}

type Pick = fn(&drillstring::simulation::Outputs) -> f64;
const FIELDS: [(&str, Pick); 4] = [
    ("bit axial v", |o| o.bit_axial_velocity),
    ("bit ω", |o| o.bit_angular_velocity),
    ("WOB", |o| o.weight_on_bit),
    ("surface torque", |o| o.surface_torque),
];

/// The largest deviation of each bit output from the reference, over the reference's range (%).
fn deviations(run: &Trace, reference: &Trace) -> [f64; 4] {
    FIELDS.map(|(_, pick)| {
        let diff = run
            .outputs
            .iter()
            .zip(&reference.outputs)
            .map(|(a, b)| (pick(a) - pick(b)).abs())
            .fold(0.0_f64, f64::max);
        let values = || reference.outputs.iter().map(pick);
        let range = values().fold(f64::MIN, f64::max) - values().fold(f64::MAX, f64::min);
        100.0 * diff / range.max(f64::MIN_POSITIVE)
    })
}

fn statistics_row(label: &str, m: &Metrics, reference: Option<&Metrics>) {
    let values = [
        m.ssi,
        m.rms_hf,
        m.peak_hf.0,
        m.peak_axial.0,
        m.peak_axial.1,
        m.swing.0,
        m.max_contact,
        m.mean_torque,
    ];
    let text: Vec<String> = match reference {
        None => values.iter().map(|v| format!("{v:>9.3}")).collect(),
        Some(r) => {
            let base = [
                r.ssi,
                r.rms_hf,
                r.peak_hf.0,
                r.peak_axial.0,
                r.peak_axial.1,
                r.swing.0,
                r.max_contact,
                r.mean_torque,
            ];
            values
                .iter()
                .zip(base)
                .map(|(v, b)| format!("{:>+8.1}%", 100.0 * (v - b) / b.abs().max(1e-12)))
                .collect()
        }
    };
    println!("  {label:<24} {}", text.join(" "));
}

/// Wall seconds from `Simulation::from_scenario` to the first step of the default scenario at
/// the default inputs, the best of three runs.
fn startup() -> f64 {
    let file =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("resources/default_scenario.json");
    let sc = drillstring::config::Scenario::from_file(&file).expect("default scenario");
    let inputs = drillstring::system::Inputs::default();
    (0..3)
        .map(|_| {
            let clock = std::time::Instant::now();
            let sim = drillstring::simulation::Simulation::from_scenario(&sc, &inputs);
            let wall = clock.elapsed().as_secs_f64();
            sim.expect("default scenario's steady start");
            wall
        })
        .fold(f64::INFINITY, f64::min)
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let flag = |f: &str| args.iter().any(|a| a == f);
    println!(
        "start-up of the default scenario (from_scenario to the first step, best of 3): {:.3} s",
        startup()
    );
    if flag("--startup-only") {
        return;
    }
    let value = |f: &str| {
        args.iter()
            .position(|a| a == f)
            .and_then(|i| args.get(i + 1).cloned())
    };
    let scale: f64 = value("--scale").map_or(1.0, |v| v.parse().expect("--scale"));
    let chosen: Option<Vec<String>> =
        value("--regimes").map(|v| v.split(',').map(str::to_string).collect());
    let number = |f: &str| value(f).map(|v| v.parse::<f64>().expect(f));
    let mut settings = Vec::new();
    if !flag("--no-reference") {
        settings.push(Setting {
            label: "fixed 0.05 ms",
            internal_step: Some(5e-5),
            tolerance: Some(0.0),
            ..Setting::default()
        });
    }
    settings.push(Setting {
        label: "fixed 0.1 ms",
        internal_step: Some(1e-4),
        tolerance: Some(0.0),
        ..Setting::default()
    });
    settings.push(Setting {
        label: "step control",
        internal_step: number("--max-step"),
        tolerance: number("--tolerance"),
        error_floor: number("--error-floor"),
        ..Setting::default()
    });
    if flag("--compare") {
        settings.push(Setting {
            label: "fixed 0.1 ms, ref. kernels",
            internal_step: Some(1e-4),
            tolerance: Some(0.0),
            reference_kernels: true,
            ..Setting::default()
        });
    }
    if flag("--stick") {
        // The stick law as a step-control candidate (issue 20): other physics, so its deviation
        // from the tanh reference is a difference of laws, not an error.
        settings.push(Setting {
            label: "step control, stick law",
            internal_step: number("--max-step"),
            tolerance: number("--tolerance"),
            friction: FrictionLaw::Stick,
            ..Setting::default()
        });
    }
    if flag("--before") {
        // The previous rounds in the same run: the step control with the floor at h_max/16 and
        // without the first grown step's allowance, and the 47.5 m mesh at fixed 0.1 ms and with
        // its step control (the error estimate down to h_max/4096).
        settings.push(Setting {
            label: "before: floor h_max/16",
            error_floor: Some(1.0 / 16.0),
            ..Setting::default()
        });
        settings.push(Setting {
            label: "before: no allowance",
            first_grown_ratio: Some(1.0),
            ..Setting::default()
        });
        settings.push(Setting {
            label: "before: 47.5 m, fixed 0.1 ms",
            internal_step: Some(1e-4),
            tolerance: Some(0.0),
            mesh: Some(BEFORE_MESH),
            ..Setting::default()
        });
        settings.push(Setting {
            label: "before: 47.5 m, control",
            mesh: Some(BEFORE_MESH),
            error_floor: Some(1.0 / 4096.0),
            ..Setting::default()
        });
    }
    // Each regime on each mesh (`--meshes`, as in examples/convergence.rs; the scenario's own
    // by default), so that a table before and after a mesh change comes from one run.
    let meshes: Vec<_> = value("--meshes").map_or_else(
        || vec![None],
        |v| v.split(',').map(regimes::parse_mesh).collect(),
    );
    let comm = number("--comm");
    for (mut r, mesh) in regimes::all(scale)
        .into_iter()
        .flat_map(|r| meshes.iter().map(move |m| (r.clone(), *m)))
    {
        r.comm = comm.unwrap_or(r.comm);
        let wanted = chosen
            .as_ref()
            .map_or(r.bench, |c| c.iter().any(|n| n == r.name));
        if !wanted {
            continue;
        }
        let sv = &r.scenario.solver;
        let traces: Vec<Trace> = settings
            .iter()
            .map(|s| {
                let h = s.internal_step.unwrap_or(sv.internal_step);
                let tol = s.tolerance.unwrap_or(sv.step_tolerance);
                regimes::run(
                    &r,
                    &regimes::Settings {
                        internal_step: h,
                        step_tolerance: tol,
                        mesh: s.mesh.or(mesh),
                        error_floor: s.error_floor,
                        first_grown_ratio: s.first_grown_ratio,
                        reference_kernels: s.reference_kernels,
                        friction: s.friction,
                    },
                )
            })
            .collect();
        let t0 = &traces[0];
        println!(
            "== {}: {} — {} s, {} ms communication steps, mesh {} ({} elements), start {:.2} s",
            r.name,
            r.what,
            r.horizon,
            1e3 * r.comm,
            regimes::label(&mesh),
            t0.elements,
            t0.start
        );
        println!(
            "  {:<24} {:>7} {:>8} {:>9} {:>8} {:>8} {:>6}",
            "run", "wall s/s", "steps/s", "steps", "rejected", "factors", "it/step"
        );
        for (s, t) in settings.iter().zip(&traces) {
            describe(&r, s, t);
        }
        let fixed = &traces[settings
            .iter()
            .position(|s| s.label == "fixed 0.1 ms")
            .unwrap()];
        let control = &traces[settings
            .iter()
            .position(|s| s.label == "step control")
            .unwrap()];
        println!(
            "  step control: {:.2}x the fixed 0.1 ms run's speed",
            fixed.wall / control.wall
        );
        if let Some(b) = settings
            .iter()
            .position(|s| s.label == "before: 47.5 m, control")
        {
            println!(
                "  before (47.5 m, its control) to after (the default mesh and control): {:.2}x \
                 the speed",
                traces[b].wall / control.wall
            );
        }
        if flag("--no-reference") {
            continue;
        }
        let reference = &traces[0];
        if r.chaotic {
            println!(
                "  {:<24} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9}",
                "statistics",
                "SSI",
                "rms>20Hz",
                "hf peak",
                "ax. peak",
                "ax. mm/s",
                "swing Hz",
                "max Fc kN",
                "T kN·m"
            );
            let m0 = regimes::metrics(reference);
            statistics_row(settings[0].label, &m0, None);
            for (s, t) in settings.iter().zip(&traces).skip(1) {
                statistics_row(s.label, &regimes::metrics(t), Some(&m0));
            }
        } else {
            for (s, t) in settings.iter().zip(&traces).skip(1) {
                let d = deviations(t, reference);
                let text: Vec<String> = FIELDS
                    .iter()
                    .zip(d)
                    .map(|((name, _), x)| format!("{name} {x:.2} %"))
                    .collect();
                println!(
                    "  {:<24} largest deviation from fixed 0.05 ms, of the range: {}",
                    s.label,
                    text.join(", ")
                );
            }
        }
    }
}
