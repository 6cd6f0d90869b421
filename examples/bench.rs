//! Benchmark: the paper's full string (DESIGN.md §3.2) in a near-vertical well, started at rest
//! in static equilibrium, rotated at 60 rpm and fed at 3.5 mm/s, integrated at 0.1 ms.
//! Prints steps/s and wall seconds per simulated second.
//!
//! cargo run --release --example bench [simulated seconds, default 0.5]

use drillstring::simulation::{Model, Simulation, StringParams};
use drillstring::solver::HhtParams;
use drillstring::string::{DrillString, Material, paper_string};
use drillstring::well::{Station, WellPath};
use std::time::Instant;

fn main() {
    let horizon: f64 = std::env::args()
        .nth(1)
        .map_or(0.5, |a| a.parse().expect("seconds"));
    let h = 1e-4;
    let path = WellPath::from_survey(&[
        Station::from_degrees(0.0, 0.0, 0.0),
        Station::from_degrees(6300.0, 0.8, 35.0),
    ])
    .unwrap();
    let string =
        DrillString::mesh(&paper_string(), &Material::default(), &path, 6270.0, 47.5).unwrap();
    let q = string.reference_coordinates(&path);
    println!(
        "paper string: {} elements, {} coordinates ({} unknown)",
        string.elements.len(),
        string.dofs(),
        string.pattern().n
    );
    let model = Model::new(string, &path, StringParams::default());
    let t0 = Instant::now();
    let mut sim = Simulation::at_rest(model, q, HhtParams::default(), h).expect("statics");
    println!(
        "static equilibrium and start: {:.3} s",
        t0.elapsed().as_secs_f64()
    );
    sim.model.top.speed = 2.0 * std::f64::consts::PI;
    sim.model.top.feed = 0.0035;
    let steps = (horizon / h).round() as usize;
    let t0 = Instant::now();
    for _ in 0..steps {
        sim.step(h).expect("step");
    }
    let wall = t0.elapsed().as_secs_f64();
    let s = sim.hht.stats;
    let tip = 7 * (sim.model.string.nodes() - 1);
    println!(
        "{steps} steps of {h} s in {wall:.3} s: {:.0} steps/s, {:.3} wall s per simulated s",
        steps as f64 / wall,
        wall / horizon
    );
    println!(
        "Newton iterations/step {:.2}, factorizations {} ({:.4}/step)",
        s.iterations as f64 / s.steps as f64,
        s.factorizations,
        s.factorizations as f64 / s.steps as f64
    );
    println!(
        "bit spin {:.3} rad/s, bit axial velocity {:.3e} m/s",
        sim.hht.v()[tip + 3],
        sim.hht.v()[tip + 2]
    );
}
