//! Runs the embedded paper scenario for a few seconds and prints the outputs every 0.1 s.
//!
//! cargo run --release --example paper_run [simulated seconds, default 2]

use drillstring::config::Scenario;
use drillstring::simulation::{Inputs, Simulation};
use std::time::Instant;

fn main() {
    let horizon: f64 = std::env::args()
        .nth(1)
        .map_or(2.0, |a| a.parse().expect("seconds"));
    let sc = Scenario::paper();
    let t0 = Instant::now();
    let mut sim = Simulation::from_scenario(&sc, &Inputs::default()).expect("start");
    println!("steady start in {:.2} s", t0.elapsed().as_secs_f64());
    let t0 = Instant::now();
    let dt = 0.1;
    let mut t = 0.0;
    println!("{:?}", sim.outputs());
    while t < horizon - 1e-9 {
        sim.step(dt).expect("step");
        t += dt;
        let o = sim.outputs();
        println!(
            "t {:.1}: bit md {:.4} v_ax {:+.5} ω {:.3} WOB {:.1} kN TOB {:.2} kN·m surf {:.2} kN·m hook {:.1} kN maxFc {:.0} N {:?}",
            t,
            o.bit_depth,
            o.bit_axial_velocity,
            o.bit_angular_velocity,
            o.weight_on_bit / 1e3,
            o.torque_on_bit / 1e3,
            o.surface_torque / 1e3,
            o.hook_load / 1e3,
            o.max_contact_force,
            sim.hht.stats
        );
    }
    let wall = t0.elapsed().as_secs_f64();
    println!(
        "{:.2} wall s per simulated s; {:?}",
        wall / horizon,
        sim.hht.stats
    );
}
