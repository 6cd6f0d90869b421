//! Benchmark: the paper's full model (embedded scenario: Table 1 string, near-vertical well,
//! casing and open hole, wall contact, bit law) started in steady drilling at 60 rpm, 100 kN,
//! 3.5 mm/s, integrated at the scenario's internal step (0.1 ms).
//! Prints steps/s and wall seconds per simulated second.
//!
//! cargo run --release --example bench [simulated seconds, default 1] [--no-contact]

use drillstring::config::Scenario;
use drillstring::simulation::{Inputs, Simulation};
use std::time::Instant;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let horizon: f64 = args.iter().find_map(|a| a.parse().ok()).unwrap_or(1.0);
    let contact = !args.iter().any(|a| a == "--no-contact");
    let sc = Scenario::paper();
    let t0 = Instant::now();
    let mut sim = Simulation::from_scenario(&sc, &Inputs::default()).expect("steady start");
    if !contact {
        sim.model.contact = None;
    }
    let start = t0.elapsed().as_secs_f64();
    let s = &sim.model.string;
    println!(
        "paper model: {} elements, {} coordinates ({} unknown), contact {}",
        s.elements.len(),
        s.dofs(),
        s.pattern().n,
        if contact { "on" } else { "off" }
    );
    println!("steady start (statics in the hole): {start:.3} s");
    let h = sim.internal_step;
    let steps = (horizon / h).round() as usize;
    let t0 = Instant::now();
    for _ in 0..steps {
        sim.step(h).expect("step");
    }
    let wall = t0.elapsed().as_secs_f64();
    let st = sim.hht.stats;
    println!(
        "{steps} steps of {h} s in {wall:.3} s: {:.0} steps/s, {:.3} wall s per simulated s",
        steps as f64 / wall,
        wall / horizon
    );
    println!(
        "Newton iterations/step {:.3}, factorizations {} ({:.5}/step), failed steps {}",
        st.iterations as f64 / st.steps as f64,
        st.factorizations,
        st.factorizations as f64 / st.steps as f64,
        st.failed_steps
    );
    println!("outputs at {:.3} s: {:?}", sim.time(), sim.outputs());
}
