//! The size budget (docs/guarantees.md, "The size budget"): the estimate against the heap a run
//! really takes (a counting allocator), the refusal of a scenario above it before anything large
//! is allocated, and allocation failures as errors.

use drillstring::Error;
use drillstring::budget::{self, Size};
use drillstring::config::Scenario;
use drillstring::simulation::Simulation;
use drillstring::string::{MAX_ELEMENTS, reserve};
use drillstring::system::Inputs;
use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

struct Peak;
static NOW: AtomicUsize = AtomicUsize::new(0);
static PEAK: AtomicUsize = AtomicUsize::new(0);

// SAFETY: forwards to the system allocator unchanged; only tracks the bytes in use.
unsafe impl GlobalAlloc for Peak {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let now = NOW.fetch_add(layout.size(), Ordering::Relaxed) + layout.size();
        PEAK.fetch_max(now, Ordering::Relaxed);
        // SAFETY: same contract as the caller's.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        NOW.fetch_sub(layout.size(), Ordering::Relaxed);
        // SAFETY: same contract as the caller's.
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Peak = Peak;

/// The tests take turns: the counters see every thread's allocations.
static SERIAL: Mutex<()> = Mutex::new(());

fn inputs() -> Inputs {
    Inputs {
        top_drive_speed: 2.0 * std::f64::consts::PI,
        wob_setpoint: 100e3,
        block_velocity: 0.0,
        autodriller: true,
        flow_rate: 0.0,
        setpoints: drillstring::feed::Setpoints::DEFAULT,
    }
}

/// The paper's string with equal elements of at most `le` and `points` contact points each.
fn paper(le: f64, points: usize) -> Scenario {
    let mut sc = Scenario::paper();
    sc.mesh.max_element_length = le;
    sc.mesh.max_frequency = 0.0;
    sc.contact.points_per_element = points;
    sc
}

/// The largest heap a run of `sc` takes (its start, 20 steps) plus one saved state and its JSON,
/// over what was in use before.
fn measured_bytes(sc: &Scenario) -> f64 {
    let base = NOW.load(Ordering::SeqCst);
    PEAK.store(base, Ordering::SeqCst);
    let mut sim = Simulation::from_scenario(sc, &inputs()).expect("within the budget");
    for _ in 0..20 {
        sim.step(1e-3).expect("a step");
    }
    let saved = sim.save();
    let text = serde_json::to_vec(&saved).expect("a state serializes");
    let peak = PEAK.load(Ordering::SeqCst) - base;
    drop((text, saved, sim));
    peak as f64
}

/// The estimate is the heap a run takes within 10 %, over meshes 1 to 7.5 times the paper's
/// element count and 2 to 16 contact points per element.
#[test]
fn the_estimate_is_the_heap_a_run_takes() {
    let _turn = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    for (le, points) in [(47.5, 4), (12.0, 16), (6.0, 2)] {
        let sc = paper(le, points);
        let size = Size::of(&sc, sc.limits.memory_budget);
        let measured = measured_bytes(&sc);
        let ratio = size.bytes / measured;
        println!(
            "{le} m, {points} points: {} elements, estimate {:.0}, measured {measured:.0}, \
             ratio {ratio:.3}",
            size.elements, size.bytes
        );
        assert!(
            (0.9..=1.1).contains(&ratio),
            "{le} m, {points} points per element: estimated {} B against {measured} B measured",
            size.bytes
        );
    }
}

/// 1 cm elements on the paper's string (627 000) are refused in well under a second, naming
/// the key, the count, the estimate and the limit, with nothing large allocated.
#[test]
fn centimetre_elements_are_refused_before_anything_is_allocated() {
    let _turn = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let sc = paper(0.01, 4);
    let before = NOW.load(Ordering::SeqCst);
    PEAK.store(before, Ordering::SeqCst);
    let t = Instant::now();
    let refused = Simulation::from_scenario(&sc, &inputs()).map(drop);
    let (took, peak) = (
        t.elapsed().as_secs_f64(),
        PEAK.load(Ordering::SeqCst) - before,
    );
    let Err(Error::Memory(message)) = refused else {
        panic!("not refused by the budget: {refused:?}");
    };
    println!("{message} ({took:.3} s, {peak} B)");
    // Equal elements per section: ⌈L/0.01 m⌉ in each.
    let count: usize = sc
        .string
        .iter()
        .map(|s| (s.length / 0.01 - 1e-9).ceil() as usize)
        .sum();
    // The estimate from the counts: per element, per contact point (4 per element and the top
    // node's) and fixed.
    let estimate = count as f64 * budget::BYTES_PER_ELEMENT
        + (4 * count + 1) as f64 * budget::BYTES_PER_CONTACT_POINT
        + budget::BYTES_FIXED;
    let estimate = format!("an estimated {}", budget::bytes(estimate));
    let count = format!("gives {count} elements");
    for part in [
        "mesh.max_element_length 0.01 m",
        count.as_str(),
        "contact.points_per_element 4",
        estimate.as_str(),
        "memory_budget = 4.0 GB",
    ] {
        assert!(message.contains(part), "'{part}' not in: {message}");
    }
    assert!(took < 1.0, "refused after {took} s");
    assert!(peak < 1 << 20, "{peak} bytes allocated before the refusal");
}

/// A budget just above a scenario's estimate builds it; just below refuses it.
#[test]
fn the_budget_is_a_sharp_line() {
    let _turn = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let mut sc = paper(24.0, 4);
    let need = Size::of(&sc, sc.limits.memory_budget).bytes;
    sc.limits.memory_budget = need * 1.001;
    assert!(Simulation::from_scenario(&sc, &inputs()).is_ok());
    sc.limits.memory_budget = need * 0.999;
    let refused = Simulation::from_scenario(&sc, &inputs()).map(drop);
    assert!(
        matches!(&refused, Err(Error::Memory(m)) if m.contains(&budget::bytes(need))),
        "{refused:?}"
    );
}

/// Elements shorter than a micrometre are counted only up to the cap: the check answers at
/// once, whatever the budget.
#[test]
fn absurd_meshes_are_not_laid_out_to_be_counted() {
    let _turn = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let mut sc = paper(1e-9, 4);
    sc.limits.memory_budget = 1e15;
    let t = Instant::now();
    let refused = budget::check(&sc);
    assert!(
        matches!(&refused, Err(Error::Memory(m)) if m.contains("a mesh may have")),
        "{refused:?}"
    );
    assert_eq!(Size::of(&sc, 1e15).elements, MAX_ELEMENTS + 1);
    assert!(t.elapsed().as_secs_f64() < 5.0, "{:?}", t.elapsed());
}

/// A buffer the allocator cannot give is an error naming it, not an abort.
#[test]
fn an_allocation_that_fails_is_an_error() {
    let _turn = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let mut v: Vec<[u8; 4096]> = Vec::new();
    let e = reserve(&mut v, usize::MAX / 4096, "the test buffer").unwrap_err();
    assert!(
        matches!(&e, Error::Memory(m) if m.contains("the test buffer") && m.contains("4096 bytes")),
        "{e:?}"
    );
}
