//! Benchmark of the serialized FMU state: its size, and the time of get + size query +
//! serialize (the size query alone is the one serialization) and of deserialize + set, through
//! the same `Instance` calls the FMI exports make. The paper's string
//! (the embedded default scenario) and the 750 m short string of the FMU tests, each after a few
//! communication steps (so that the iteration matrix is in the state).
//!
//! cargo run --release --example state_bench [repetitions, default 50]

use drillstring::adapter::{Drillstring, GUID, vr};
use fmi2::Status;
use std::time::Instant;

type Instance = fmi2::Instance<Drillstring>;

fn instance(config: Option<&str>) -> Instance {
    let log = Box::new(|_: Status, _: &str, msg: &str| eprintln!("{msg}"));
    let mut inst = Instance::new("bench", GUID, None, false, log).expect("instantiate");
    assert_eq!(inst.setup_experiment(None, 0.0, None), Status::Ok);
    if let Some(file) = config {
        assert_eq!(
            inst.set_strings(&[vr::CONFIG_FILE], &[Some(file.to_string())]),
            Status::Ok
        );
    }
    assert_eq!(inst.enter_initialization(), Status::Ok);
    assert_eq!(inst.exit_initialization(), Status::Ok);
    let mut t = 0.0;
    for _ in 0..5 {
        assert_eq!(inst.do_step(t, 0.002), Status::Ok);
        t += 0.002;
    }
    inst
}

fn main() {
    let reps: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(50);
    let short = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/python/data/short_string.json"
    );
    for (label, config) in [
        ("paper's string", None),
        ("short string (750 m)", Some(short)),
    ] {
        let mut inst = instance(config);
        // Warm up once, then the median of `reps` of each (the machine may be shared).
        let bytes = Instance::serialize(&inst.get_state().expect("state")).to_vec();
        let mut save = Vec::with_capacity(reps);
        let mut restore = Vec::with_capacity(reps);
        let (mut serialize, mut deserialize) = (Vec::new(), Vec::new());
        let mut size_query = Vec::with_capacity(reps);
        for _ in 0..reps {
            let t0 = Instant::now();
            let state = inst.get_state().expect("state");
            let t1 = Instant::now();
            // As an importer does: the size query, then the serialization into its buffer.
            let size = Instance::serialize(&state).len();
            size_query.push(t1.elapsed().as_secs_f64());
            let mut buffer = vec![0u8; size];
            buffer.copy_from_slice(Instance::serialize(&state));
            save.push(t0.elapsed().as_secs_f64());
            serialize.push(t1.elapsed().as_secs_f64());
            assert_eq!(size, bytes.len());
            let t0 = Instant::now();
            let state = inst.deserialize(&bytes).expect("deserialize");
            deserialize.push(t0.elapsed().as_secs_f64());
            assert_eq!(inst.set_state(&state), Status::Ok);
            restore.push(t0.elapsed().as_secs_f64());
        }
        let ms = |x: &mut Vec<f64>| median(x) * 1e3;
        println!(
            "{label}: {} bytes; get+size+serialize {:.2} ms (size+serialize {:.2}, of which the size \
             query, the one serialization, {:.2}), deserialize+set {:.2} ms (deserialize {:.2}); \
             medians of {reps}",
            bytes.len(),
            ms(&mut save),
            ms(&mut serialize),
            ms(&mut size_query),
            ms(&mut restore),
            ms(&mut deserialize),
        );
    }
}

fn median(x: &mut [f64]) -> f64 {
    x.sort_by(f64::total_cmp);
    x[x.len() / 2]
}
