//! Mesh convergence over the regimes users study (docs/convergence.md): each regime on each mesh
//! at the default step control; printed per run: elements, wall seconds per simulated second,
//! steps, and the statistics the studies read (stick-slip index, the bit speed's rms and peak
//! above 20 Hz, the bit axial velocity's and the BHA's lateral spectral peaks, the largest
//! contact force, the mean surface torque and bit speed), and each statistic's change from the
//! next finer mesh in the list.
//!
//! cargo run --release --example convergence [--regimes stick-slip,ztorque,...] [--scale X]
//!     [--meshes 47.5,24,12,6,f60:1000:1.25,...] [--step S] [--tolerance T]
//!
//! A mesh is `L` (equal elements of at most L m per section) or `fF:G:R[:L]` (elements
//! carrying F Hz within G m of the bit, growing by R per element above, at most L m, 47.5 by
//! default). Without `--meshes`: 47.5, 24, 12, 6 and the default.

#[path = "regimes/mod.rs"]
mod regimes;

use drillstring::config::MeshEntry;
use regimes::{label, parse_mesh};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let value = |f: &str| {
        args.iter()
            .position(|a| a == f)
            .and_then(|i| args.get(i + 1).cloned())
    };
    let scale: f64 = value("--scale").map_or(1.0, |v| v.parse().expect("--scale"));
    let chosen: Vec<String> = value("--regimes")
        .unwrap_or_else(|| "stick-slip,ztorque,whirl".into())
        .split(',')
        .map(str::to_string)
        .collect();
    let meshes: Vec<Option<MeshEntry>> = value("--meshes").map_or_else(
        || {
            ["47.5", "24", "12", "6", "default"]
                .iter()
                .map(|l| parse_mesh(l))
                .collect()
        },
        |v| v.split(',').map(parse_mesh).collect(),
    );
    for r in regimes::all(scale) {
        if !chosen.iter().any(|n| n == r.name) {
            continue;
        }
        let step = value("--step").map_or(r.scenario.solver.internal_step, |v| v.parse().unwrap());
        let tol =
            value("--tolerance").map_or(r.scenario.solver.step_tolerance, |v| v.parse().unwrap());
        println!(
            "== {}: {} — {} s, {} ms communication steps; internal step {step} s, tolerance {tol}",
            r.name,
            r.what,
            r.horizon,
            1e3 * r.comm
        );
        println!(
            "  {:<28} {:>5} {:>7} {:>8} {:>7} {:>8} {:>14} {:>16} {:>14} {:>8} {:>7} {:>7}",
            "mesh",
            "elems",
            "wall/s",
            "steps",
            "SSI",
            "rms>20Hz",
            "hf peak Hz/rpm",
            "axial Hz/mm/s",
            "swing Hz/mm/s",
            "Fc kN",
            "T kN·m",
            "rpm"
        );
        for m in &meshes {
            let t = regimes::run(&r, step, tol, *m, false);
            let x = regimes::metrics(&t);
            println!(
                "  {:<28} {:>5} {:>7.3} {:>8} {:>7.3} {:>8.3} {:>6.1}/{:<7.3} {:>7.2}/{:<8.2} {:>6.2}/{:<7.2} {:>8.1} {:>7.2} {:>7.2}{}",
                label(m),
                t.elements,
                t.wall / r.horizon,
                t.stats.steps,
                x.ssi,
                x.rms_hf,
                x.peak_hf.0,
                x.peak_hf.1,
                x.peak_axial.0,
                x.peak_axial.1,
                x.swing.0,
                x.swing.1,
                x.max_contact,
                x.mean_torque,
                x.mean_speed,
                t.failed.map_or(String::new(), |f| format!("  FAILED {f}"))
            );
        }
    }
}
