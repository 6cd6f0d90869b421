//! The regimes users study (docs/numerics.md, "The regimes"; docs/convergence.md): each a
//! scenario, its inputs, an optional top drive turning the string, a horizon and a
//! communication step; a run of one records the outputs the studies read, and `Metrics` are the
//! numbers they compare (the stick-slip index, the bit speed's content above 20 Hz, spectral
//! peaks, the largest contact force, the mean surface torque).
//!
//! Shared by `examples/bench.rs` (each regime at fixed and controlled steps) and
//! `examples/convergence.rs` (each regime on several meshes).

#![allow(dead_code)] // each example uses its own part

use drillstring::config::{BitLawKind, MeshEntry, Scenario};
use drillstring::friction::FrictionLaw;
use drillstring::signal::{peak, rms_above, spectrum, stick_slip_index};
use drillstring::simulation::{Outputs, Simulation};
use drillstring::system::Inputs;
use std::path::{Path, PathBuf};
use std::time::Instant;
use topdrive::default_tuning;
use topdrive::drive::{Controller, TopDrive};

/// rpm → rad/s.
pub fn rpm(x: f64) -> f64 {
    x * std::f64::consts::PI / 30.0
}

/// One regime.
#[derive(Clone, Debug)]
pub struct Regime {
    /// Its name on the command line and in the tables.
    pub name: &'static str,
    /// What it is.
    pub what: &'static str,
    /// The scenario.
    pub scenario: Scenario,
    /// The Drillstring's inputs (with a drive: the drive's speed setpoint is `top_drive_speed`).
    pub inputs: Inputs,
    /// A top drive turning the string, coupled speed → string, surface torque → drive.
    pub drive: Option<Controller>,
    /// The inputs at time t, if they change during the run.
    pub schedule: Option<fn(f64, &Inputs) -> Inputs>,
    /// Simulated time (s).
    pub horizon: f64,
    /// Communication step (s).
    pub comm: f64,
    /// Whether its comparison is statistical (chaotic) or sample by sample (smooth).
    pub chaotic: bool,
    /// One of the benchmark's regimes (the others are run by name only).
    pub bench: bool,
}

fn scenario(root: &Path, file: &str) -> Scenario {
    Scenario::from_file(&root.join(file)).unwrap_or_else(|e| panic!("{file}: {e}"))
}

/// The five regimes of docs/numerics.md and the paper study's late state (Case II over 200 s,
/// read over its second half), their horizons scaled by `scale`.
pub fn all(scale: f64) -> Vec<Regime> {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let case1 = scenario(&root, "resources/default_scenario.json");
    let case2 = scenario(&root, "resources/case2.json");
    let mut bounce = scenario(&root, "tests/data/vertical_detournay.json");
    bounce.bit.law = BitLawKind::Detournay;
    let base = Inputs::default();
    let at = |speed: f64, wob: f64| Inputs {
        top_drive_speed: rpm(speed),
        wob_setpoint: wob,
        ..base
    };
    vec![
        Regime {
            name: "smooth",
            what: "Case II, 60 rpm, 100 kN, constant top speed",
            scenario: case2.clone(),
            inputs: base,
            drive: None,
            schedule: None,
            horizon: 10.0 * scale,
            comm: 1e-3,
            chaotic: false,
            bench: true,
        },
        Regime {
            name: "stick-slip",
            what: "Case I, 30 rpm, 100 kN, constant top speed",
            scenario: case1.clone(),
            inputs: at(30.0, 100e3),
            drive: None,
            schedule: None,
            horizon: 30.0 * scale,
            comm: 2e-3,
            chaotic: true,
            bench: true,
        },
        Regime {
            name: "ztorque",
            what: "Case I, the ZTorque top drive at 30 rpm, 100 kN",
            scenario: case1,
            inputs: at(30.0, 100e3),
            drive: Some(Controller::ZTorque),
            schedule: None,
            horizon: 30.0 * scale,
            comm: 2e-3,
            chaotic: true,
            bench: true,
        },
        Regime {
            name: "whirl",
            what: "Case II, 150 rpm, 100 kN, constant top speed (lateral motion, impacts)",
            scenario: case2.clone(),
            inputs: at(150.0, 100e3),
            drive: None,
            schedule: None,
            horizon: 10.0 * scale,
            comm: 1e-3,
            chaotic: true,
            bench: true,
        },
        Regime {
            name: "bounce",
            what: "1150 m vertical string, Detournay's law, 120 rpm, fed at 1 mm/s by the block; \
                   lifted 10 cm at 1 s and lowered at 3 s: the bit leaves the bottom and lands",
            scenario: bounce,
            inputs: Inputs {
                top_drive_speed: rpm(120.0),
                wob_setpoint: 0.0,
                block_velocity: 1e-3,
                autodriller: false,
                flow_rate: 0.0,
                setpoints: drillstring::feed::Setpoints::DEFAULT,
            },
            drive: None,
            schedule: Some(lift_and_land),
            horizon: 10.0 * scale,
            comm: 1e-3,
            chaotic: true,
            bench: true,
        },
        Regime {
            name: "case2-late",
            what: "Case II, 60 rpm, 100 kN, the paper study's 200 s (its late whirl)",
            scenario: case2,
            inputs: base,
            drive: None,
            schedule: None,
            horizon: 200.0 * scale,
            comm: 1e-3,
            chaotic: true,
            bench: false,
        },
    ]
}

/// The block lifts the string at 0.2 m/s over 1–1.5 s and lowers it so over 3–3.5 s; else
/// `base`'s feed.
fn lift_and_land(t: f64, base: &Inputs) -> Inputs {
    let block_velocity = match t {
        t if (1.0..1.5).contains(&t) => -0.2,
        t if (3.0..3.5).contains(&t) => 0.2,
        _ => base.block_velocity,
    };
    Inputs {
        block_velocity,
        ..*base
    }
}

/// The measured depth of the lateral sensor: 6175 m (the paper's BHA sensor) or, in a shorter
/// string, 95 m above the bit.
fn lateral_md(sc: &Scenario) -> f64 {
    if sc.bit_depth > 6175.0 + 50.0 {
        6175.0
    } else {
        sc.bit_depth - 95.0
    }
}

/// What a run recorded at every communication point, and what it cost.
pub struct Trace {
    /// Communication step (s).
    pub dt: f64,
    /// The outputs.
    pub outputs: Vec<Outputs>,
    /// The lateral velocity (along N1, N2) at the lateral sensor (m/s).
    pub lateral: Vec<[f64; 2]>,
    /// Wall seconds of the stepping (the start excluded).
    pub wall: f64,
    /// Wall seconds of the start.
    pub start: f64,
    /// Elements of the mesh.
    pub elements: usize,
    /// The integrator's counters.
    pub stats: drillstring::solver::StepStats,
    /// Set if a step failed: when and why.
    pub failed: Option<String>,
}

/// How a regime is run: the solver settings replacing the scenario's, the mesh (None: the
/// scenario's), the smallest step the error control asks for (None: the default) and whether
/// on the unoptimised dual-number element and contact forces.
#[derive(Clone, Copy, Debug)]
pub struct Settings {
    /// The fixed step, or the largest with error control (s).
    pub internal_step: f64,
    /// The step tolerance (0: fixed steps).
    pub step_tolerance: f64,
    /// The mesh.
    pub mesh: Option<MeshEntry>,
    /// `HhtParams::error_floor`.
    pub error_floor: Option<f64>,
    /// `HhtParams::first_grown_ratio`.
    pub first_grown_ratio: Option<f64>,
    /// The reference kernels.
    pub reference_kernels: bool,
    /// The wall's and the bit's friction law (`friction.law`).
    pub friction: FrictionLaw,
}

/// Runs a regime as `s` says.
pub fn run(r: &Regime, s: &Settings) -> Trace {
    let Settings {
        internal_step,
        step_tolerance,
        mesh,
        error_floor,
        first_grown_ratio,
        reference_kernels,
        friction,
    } = *s;
    let mut sc = r.scenario.clone();
    sc.friction.law = friction;
    sc.solver.internal_step = internal_step;
    sc.solver.step_tolerance = step_tolerance;
    if let Some(m) = mesh {
        sc.mesh = m;
    }
    let clock = Instant::now();
    let mut sim = Simulation::from_scenario(&sc, &r.inputs).expect("steady start");
    let mut p = sim.hht().params;
    p.error_floor = error_floor.unwrap_or(p.error_floor);
    p.first_grown_ratio = first_grown_ratio.unwrap_or(p.first_grown_ratio);
    sim.set_hht_params(p);
    let mut drive = r.drive.map(|c| {
        let tuning = drillstring_tuning(c);
        TopDrive::steady(
            tuning,
            r.inputs.top_drive_speed,
            sim.outputs().surface_torque,
        )
    });
    let probe = sim
        .probe(lateral_md(&sc))
        .expect("lateral sensor on the string");
    let start = clock.elapsed().as_secs_f64();
    let n = (r.horizon / r.comm).round() as usize;
    let mut trace = Trace {
        dt: r.comm,
        outputs: Vec::with_capacity(n),
        lateral: Vec::with_capacity(n),
        wall: 0.0,
        start,
        elements: sim.model().string().elements.len(),
        stats: Default::default(),
        failed: None,
    };
    let clock = Instant::now();
    for _ in 0..n {
        let mut inputs = r.schedule.map_or(r.inputs, |f| f(sim.time(), &r.inputs));
        if let Some(d) = &mut drive {
            // Both sides step from the values exchanged at the communication point.
            let torque = sim.outputs().surface_torque;
            inputs.top_drive_speed = d.state.speed;
            d.step(r.inputs.top_drive_speed, torque, r.comm);
        }
        if drive.is_some() || r.schedule.is_some() {
            sim.model_mut().set_inputs(&inputs);
        }
        let stepped = if reference_kernels {
            sim.step_reference(r.comm)
        } else {
            sim.step(r.comm)
        };
        if let Err(e) = stepped {
            trace.failed = Some(format!("at {:.4} s: {e}", sim.time()));
            break;
        }
        trace.outputs.push(sim.outputs());
        let v = sim.probe_velocities(&probe);
        trace.lateral.push([v[1], v[2]]);
    }
    trace.wall = clock.elapsed().as_secs_f64();
    trace.stats = sim.hht().stats;
    trace
}

/// TopDrive.fmu's defaults (derived for the paper's string) with the controller `c`.
fn drillstring_tuning(c: Controller) -> topdrive::drive::Tuning {
    topdrive::drive::Tuning {
        controller: c,
        ..default_tuning()
    }
}

/// The numbers the studies compare, each over the stated window of a run.
#[derive(Clone, Copy, Debug, Default)]
pub struct Metrics {
    /// (max − min)/(2 mean) of the bit speed over the last 20 s (or the run's second half).
    pub ssi: f64,
    /// The bit speed's rms above 20 Hz over the run's second half (rpm).
    pub rms_hf: f64,
    /// The bit speed's spectral peak above 20 Hz over the second half (Hz, rpm).
    pub peak_hf: (f64, f64),
    /// The bit axial velocity's spectral peak in 1–40 Hz over the second half (Hz, mm/s).
    pub peak_axial: (f64, f64),
    /// The lateral sensor's spectral peak in 1–20 Hz over the second half (Hz, mm/s).
    pub swing: (f64, f64),
    /// The largest contact force over the run (kN).
    pub max_contact: f64,
    /// The mean surface torque over the second half (kN·m).
    pub mean_torque: f64,
    /// The mean bit speed over the second half (rpm).
    pub mean_speed: f64,
    /// The share of the communication points with the bit off bottom (bit bounce).
    pub off_bottom: f64,
}

/// A trace's metrics.
pub fn metrics(t: &Trace) -> Metrics {
    let n = t.outputs.len();
    if n < 4 {
        return Metrics::default();
    }
    let half = &t.outputs[n / 2..];
    let window = ((20.0 / t.dt).round() as usize).min(n / 2);
    let speed: Vec<f64> = half
        .iter()
        .map(|o| o.bit_angular_velocity * 30.0 / std::f64::consts::PI)
        .collect();
    let last: Vec<f64> = t.outputs[n - window..]
        .iter()
        .map(|o| o.bit_angular_velocity)
        .collect();
    let axial: Vec<f64> = half.iter().map(|o| 1e3 * o.bit_axial_velocity).collect();
    let lat = &t.lateral[n / 2..];
    let s1 = spectrum(
        &lat.iter().map(|v| 1e3 * v[0]).collect::<Vec<_>>(),
        t.dt,
        1.0,
        20.0,
    );
    let s2 = spectrum(
        &lat.iter().map(|v| 1e3 * v[1]).collect::<Vec<_>>(),
        t.dt,
        1.0,
        20.0,
    );
    let swing: Vec<(f64, f64)> = s1
        .iter()
        .zip(&s2)
        .map(|(a, b)| (a.0, a.1.hypot(b.1)))
        .collect();
    let nyquist = 0.5 / t.dt;
    Metrics {
        ssi: stick_slip_index(&last),
        rms_hf: rms_above(&speed, t.dt, 20.0),
        peak_hf: peak(&spectrum(&speed, t.dt, 20.0, nyquist.min(200.0))),
        peak_axial: peak(&spectrum(&axial, t.dt, 1.0, 40.0)),
        swing: peak(&swing),
        max_contact: t
            .outputs
            .iter()
            .map(|o| o.max_contact_force)
            .fold(0.0, f64::max)
            / 1e3,
        mean_torque: half.iter().map(|o| o.surface_torque).sum::<f64>() / half.len() as f64 / 1e3,
        mean_speed: speed.iter().sum::<f64>() / speed.len() as f64,
        off_bottom: t.outputs.iter().filter(|o| !o.drilling.on_bottom).count() as f64 / n as f64,
    }
}

/// A mesh from `L` (equal elements of at most L m per section), `fF:N[:L]` (elements carrying
/// F Hz near the bit, growing with return decay N above, at most L m; 47.5 by default) or
/// `default` (None: the scenario's own).
pub fn parse_mesh(text: &str) -> Option<MeshEntry> {
    if text == "default" {
        return None;
    }
    let num = |s: &str| s.parse::<f64>().unwrap_or_else(|_| panic!("mesh '{text}'"));
    Some(match text.strip_prefix('f') {
        None => MeshEntry {
            max_element_length: num(text),
            max_frequency: 0.0,
            ..MeshEntry::default()
        },
        Some(rest) => {
            let p: Vec<f64> = rest.split(':').map(num).collect();
            MeshEntry {
                max_frequency: p[0],
                return_decay: p[1],
                max_element_length: p.get(2).copied().unwrap_or(47.5),
            }
        }
    })
}

/// A mesh's name in the tables.
pub fn label(m: &Option<MeshEntry>) -> String {
    let Some(m) = m else {
        return "default".into();
    };
    if m.max_frequency == 0.0 {
        format!("{} m", m.max_element_length)
    } else {
        format!(
            "{} Hz, N {:.2}, ≤ {} m",
            m.max_frequency, m.return_decay, m.max_element_length
        )
    }
}
