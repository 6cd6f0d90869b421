//! Mesh convergence over the regimes users study (docs/convergence.md): each regime on each mesh
//! at the default step control; printed per run: elements, wall seconds per simulated second,
//! steps, and the statistics the studies read (stick-slip index, the bit speed's rms and peak
//! above 20 Hz, the bit axial velocity's and the BHA's lateral spectral peaks, the largest
//! contact force, the mean surface torque and bit speed), and each statistic's change from the
//! next finer mesh in the list.
//!
//! cargo run --release --example convergence [--regimes stick-slip,ztorque,...] [--scale X]
//!     [--meshes 47.5,24,12,6,f60:3.14,...] [--step S] [--tolerance T] [--rpm R] [--wob N]
//!     [--error-floor F]
//!
//! A mesh is `L` (equal elements of at most L m per section), `fF:N[:L]` (elements carrying
//! F Hz near the bit, growing above with return decay N, at most L m, 47.5 by default) or
//! `default` (the scenario's). Without `--meshes`: 47.5, 24, 12, 6 and the default.
//! `--print-mesh MESH` prints Case I's element lengths on that mesh instead (one a line, top to
//! bit; python/mesh_modes.py reads them with `--lengths`).

#[path = "regimes/mod.rs"]
mod regimes;

use drillstring::config::MeshEntry;
use regimes::{label, parse_mesh};

/// The element lengths (m, top to bit, one a line) of Case I's string on a mesh: the input of
/// python/mesh_modes.py's `--lengths`.
fn print_mesh(mesh: Option<MeshEntry>) {
    let r = &regimes::all(1.0)[1];
    let mut sc = r.scenario.clone();
    if let Some(m) = mesh {
        sc.mesh = m;
    }
    let (model, _) = drillstring::system::Model::from_scenario(&sc).expect("scenario");
    for e in &model.string().elements {
        println!("{}", e.le);
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let value = |f: &str| {
        args.iter()
            .position(|a| a == f)
            .and_then(|i| args.get(i + 1).cloned())
    };
    if let Some(m) = value("--print-mesh") {
        print_mesh(parse_mesh(&m));
        return;
    }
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
    for mut r in regimes::all(scale) {
        if !chosen.iter().any(|n| n == r.name) {
            continue;
        }
        if let Some(v) = value("--rpm") {
            r.inputs.top_drive_speed = regimes::rpm(v.parse().expect("--rpm"));
        }
        if let Some(v) = value("--wob") {
            r.inputs.wob_setpoint = v.parse().expect("--wob");
        }
        let step = value("--step").map_or(r.scenario.solver.internal_step, |v| v.parse().unwrap());
        let tol =
            value("--tolerance").map_or(r.scenario.solver.step_tolerance, |v| v.parse().unwrap());
        println!(
            "== {}: {} — {:.1} rpm, {:.0} kN, {} s, {} ms communication steps; internal step {step} s, tolerance {tol}",
            r.name,
            r.what,
            r.inputs.top_drive_speed * 30.0 / std::f64::consts::PI,
            r.inputs.wob_setpoint / 1e3,
            r.horizon,
            1e3 * r.comm
        );
        println!(
            "  {:<28} {:>5} {:>7} {:>8} {:>7} {:>8} {:>14} {:>16} {:>14} {:>8} {:>7} {:>7} {:>5}",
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
            "rpm",
            "off"
        );
        for m in &meshes {
            let t = regimes::run(
                &r,
                &regimes::Settings {
                    friction: Default::default(),
                    internal_step: step,
                    step_tolerance: tol,
                    mesh: *m,
                    error_floor: value("--error-floor").map(|v| v.parse().expect("--error-floor")),
                    first_grown_ratio: None,
                    reference_kernels: false,
                },
            );
            let x = regimes::metrics(&t);
            println!(
                "  {:<28} {:>5} {:>7.3} {:>8} {:>7.3} {:>8.3} {:>6.1}/{:<7.3} {:>7.2}/{:<8.2} {:>6.2}/{:<7.2} {:>8.1} {:>7.2} {:>7.2} {:>5.3}{}",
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
                x.off_bottom,
                t.failed.map_or(String::new(), |f| format!("  FAILED {f}"))
            );
        }
    }
}
