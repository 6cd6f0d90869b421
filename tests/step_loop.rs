//! The step loop: no heap allocation once running, sub-step halving on Newton failure, and a
//! clean failure that keeps the last good state.

mod common;
use common::*;
use drillstring::Error;
use drillstring::bit::PaperBit;
use drillstring::contact::ContactParams;
use drillstring::error::StepError;
use drillstring::simulation::Simulation;
use drillstring::solver::HhtParams;
use drillstring::system::{Inputs, StringParams};
use drillstring::well::{Hole, HoleSection, Shape};
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::atomic::{AtomicUsize, Ordering};

struct Counting;
static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);
thread_local! {
    static COUNTING: Cell<bool> = const { Cell::new(false) };
}

// SAFETY: forwards to the system allocator unchanged; only counts calls.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if COUNTING.with(Cell::get) {
            ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        }
        // SAFETY: same contract as the caller's.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: same contract as the caller's.
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// A 1 km string on bottom in a 30° hole with an elliptical bottom section, lying on the wall,
/// drilling at 6 rad/s and 1 cm/s.
fn running_simulation(params: HhtParams, internal_step: f64) -> Simulation {
    let path = straight_path(30.0, 10.0);
    let section = tube(0.1492, 0.1274, 1000.0, Some(36.9));
    let (model, q) = uniform_model(&path, section, 47.5, StringParams::default());
    let hole = Hole::new(vec![
        HoleSection {
            top: -10.0,
            bottom: 900.0,
            shape: Shape::Circle { radius: 0.11 },
        },
        HoleSection {
            top: 900.0,
            bottom: 1100.0,
            shape: Shape::Ellipse {
                a: 0.13,
                b: 0.1,
                orientation: 0.3,
            },
        },
    ])
    .unwrap();
    let mut model = model
        .with_contact(hole, ContactParams::default())
        .with_bit(Box::new(PaperBit::default()), 2e4);
    model.set_inputs(&Inputs {
        top_drive_speed: 6.0,
        wob_setpoint: 2e4,
        block_velocity: 0.01,
        autodriller: false,
        flow_rate: 0.0,
        setpoints: drillstring::feed::Setpoints::DEFAULT,
    });
    Simulation::steady(model, q, params, internal_step).unwrap()
}

#[test]
fn step_loop_does_not_allocate() {
    step_loop_allocates_nothing(HhtParams::default(), 1e-4);
}

/// The same with error control: the steps change level (a refactorization) and are rejected
/// now and then, still without allocating.
#[test]
fn error_controlled_step_loop_does_not_allocate() {
    let params = HhtParams {
        step_tolerance: 1e-9,
        ..HhtParams::default()
    };
    step_loop_allocates_nothing(params, 1e-3);
}

fn step_loop_allocates_nothing(params: HhtParams, internal_step: f64) {
    let mut sim = running_simulation(params, internal_step);
    // Warm up: the first factorizations size faer's numeric storage.
    for _ in 0..50 {
        sim.step(1e-4).unwrap();
    }
    let before = sim.hht().stats;
    COUNTING.with(|c| c.set(true));
    for k in 0..500 {
        // Three internal steps of 1e-4, or one of 5e-5 now and then (a new matrix).
        sim.step(if k % 100 == 99 { 5e-5 } else { 3e-4 }).unwrap();
    }
    COUNTING.with(|c| c.set(false));
    let after = sim.hht().stats;
    assert!(
        after.factorizations > before.factorizations,
        "a refactorization happened in the loop"
    );
    assert_eq!(
        ALLOCATIONS.load(Ordering::Relaxed),
        0,
        "heap allocations in the step loop"
    );
}

#[test]
fn failing_step_is_halved_then_reported_with_state_kept() {
    // Newton allowed two iterations and internal steps up to 50 ms: a 50 ms step fails, its
    // halves (or quarters) succeed.
    // Released from the unloaded reference, the inclined string sags: large, nonlinear motion.
    let mut params = HhtParams {
        max_iterations: 2,
        ..HhtParams::default()
    };
    let path = straight_path(30.0, 10.0);
    let (model, q) = uniform_model(
        &path,
        tube(0.1492, 0.1274, 1000.0, Some(36.9)),
        47.5,
        StringParams::default(),
    );
    let v = vec![0.0; q.len()];
    let mut sim = Simulation::new(model, &q, &v, params, 0.05).unwrap();
    let t0 = sim.time();
    sim.step(0.05).unwrap();
    eprintln!("{:?}", sim.hht().stats);
    assert!(
        sim.hht().stats.failed_steps > 0,
        "the full step should have failed first"
    );
    assert!((sim.time() - (t0 + 0.05)).abs() < 1e-15);

    // No halving allowed and one iteration: the step fails and nothing changes.
    params.max_iterations = 1;
    params.max_halvings = 0;
    sim.set_hht_params(params);
    let (t, q, v) = (sim.time(), sim.hht().q().to_vec(), sim.hht().v().to_vec());
    match sim.step(0.05) {
        Err(Error::Step(StepError::NoConvergence { .. })) => {}
        other => panic!("expected a Newton failure, got {other:?}"),
    }
    assert_eq!(sim.time(), t);
    assert_eq!(sim.hht().q(), &q[..]);
    assert_eq!(sim.hht().v(), &v[..]);
}

/// The forces the integrator commits, which the next step weighs by α, are the forces of the
/// committed state: a fresh evaluation there agrees to 1e-6 of the largest force (measured
/// 5e-8). Those of the state before the last Newton correction, committed as they were, are off
/// by K Δq (3e-5 here), which kept the stiffest mode ringing at the tolerance.
#[test]
fn committed_forces_are_those_of_the_committed_state() {
    use drillstring::solver::Dynamics;
    let mut sim = running_simulation(HhtParams::default(), 1e-4);
    for _ in 0..300 {
        sim.step(1e-4).unwrap();
    }
    let (q, v, a) = (
        sim.hht().q().to_vec(),
        sim.hht().v().to_vec(),
        sim.hht().a().to_vec(),
    );
    let n = q.len();
    let (mut inertia, mut forces) = (vec![0.0; n], vec![0.0; n]);
    let t = sim.time();
    sim.model_mut()
        .evaluate(t, &q, &v, &a, &mut inertia, &mut forces, None);
    let ff = sim.model().first_free();
    let committed = sim.hht().forces();
    let largest = forces[ff..].iter().fold(0.0_f64, |m, f| m.max(f.abs()));
    let err = (ff..n)
        .map(|i| (forces[i] - committed[i]).abs())
        .fold(0.0_f64, f64::max);
    println!("committed forces vs the committed state: {err:.3e} of {largest:.3e} N");
    assert!(err <= 1e-6 * largest, "{err:e} vs {largest:e}");
}

/// Communication steps that an importer computes as t_{k+1} − t_k differ in their last bits; the
/// iteration matrix is kept across them (a refactorization per fmi2DoStep made the FMU three
/// times slower than the integrator), and refreshed when the step really changes.
#[test]
fn step_sizes_differing_by_round_off_keep_the_factorization() {
    let mut sim = running_simulation(HhtParams::default(), 1e-4);
    sim.step(2e-3).unwrap();
    let before = sim.hht().stats.factorizations;
    let mut t = 2e-3_f64;
    for k in 2..=50 {
        let next = k as f64 * 2e-3;
        sim.step(next - t).unwrap();
        t = next;
    }
    assert_eq!(
        sim.hht().stats.factorizations,
        before,
        "refactored on round-off"
    );
    sim.step(5e-5).unwrap(); // an internal step of 5e-5 instead of 1e-4: a new matrix
    assert!(sim.hht().stats.factorizations > before);
}
