//! Hydraulics.fmu through the FMI layer against numbers computed here by hand from the
//! scenario's geometry and the textbook formulas (docs/hydraulics.md): the static bottom-hole
//! pressure ρ g TVD (TVD by minimum curvature by hand), the ECD at zero flow, the steady
//! standpipe pressure as the sum of the drops, the pump pressure's time constant against
//! V/β, the refusals of bad input, and the state's round trip.

use fmi2::{Call, Instance, Kind, Model, Status};
use hydraulics::{HydraulicsModel, vr};
use std::cell::RefCell;
use std::f64::consts::PI;
use std::rc::Rc;

const G: f64 = 9.80665;
/// 2000 L/min in m³/s.
const RATED: f64 = 2000.0 / 60_000.0;

fn data(name: &str) -> String {
    format!("{}/tests/data/{name}", env!("CARGO_MANIFEST_DIR"))
}

fn resources(name: &str) -> String {
    format!("{}/../resources/{name}", env!("CARGO_MANIFEST_DIR"))
}

/// An instance and the messages it logs.
fn instance() -> (Instance<HydraulicsModel>, Rc<RefCell<Vec<String>>>) {
    let log = Rc::new(RefCell::new(Vec::new()));
    let sink = log.clone();
    let logger = Box::new(move |_: Status, _: &str, m: &str| sink.borrow_mut().push(m.into()));
    let inst =
        Instance::new("mud", HydraulicsModel::GUID, None, false, logger).expect("instantiate");
    (inst, log)
}

fn set(inst: &mut Instance<HydraulicsModel>, pairs: &[(u32, f64)]) -> Status {
    let (vrs, xs): (Vec<u32>, Vec<f64>) = pairs.iter().copied().unzip();
    inst.set_numbers(Call::SetReal, Kind::Real, &vrs, &xs)
}

fn get(inst: &mut Instance<HydraulicsModel>, r: u32) -> f64 {
    let mut out = [0.0];
    assert_eq!(
        inst.get_numbers(Call::GetReal, Kind::Real, &[r], &mut out),
        Status::Ok
    );
    out[0]
}

/// An initialized instance on scenario `file` with parameters and inputs `values`.
fn started(file: &str, values: &[(u32, f64)]) -> Instance<HydraulicsModel> {
    let (mut inst, log) = instance();
    assert_eq!(
        inst.set_strings(&[vr::CONFIG_FILE], &[Some(file.into())]),
        Status::Ok,
        "{:?}",
        log.borrow()
    );
    inst.enter_initialization();
    assert_eq!(set(&mut inst, values), Status::Ok);
    assert_eq!(inst.exit_initialization(), Status::Ok, "{:?}", log.borrow());
    inst
}

fn close(what: &str, got: f64, want: f64, rel: f64) {
    let err = (got - want).abs() / want.abs();
    println!(
        "{what}: {got:.6e} against {want:.6e} (relative error {err:.1e}, tolerance {rel:.0e})"
    );
    assert!(err <= rel, "{what}: {got} vs {want}");
}

/// Reads output or parameter `r` and compares it with `want` (see [`close`]).
fn reads(inst: &mut Instance<HydraulicsModel>, r: u32, what: &str, want: f64, rel: f64) {
    close(what, get(inst, r), want, rel);
}

// ---- tests/data/vertical.json by hand ----------------------------------------------------

/// A stretch of the circuit: length, outer diameter (the bore's, or the hole's) and inner
/// diameter (0 in a bore, the pipe's OD in an annulus).
struct Stretch {
    length: f64,
    outer: f64,
    inner: f64,
}

impl Stretch {
    fn area(&self) -> f64 {
        PI / 4.0 * (self.outer.powi(2) - self.inner.powi(2))
    }
}

/// vertical.json's string bore: 900 m of 108.6 mm, 100 m of 71.4 mm (the bit is a point).
const BORE: [Stretch; 2] = [
    Stretch {
        length: 900.0,
        outer: 0.1086,
        inner: 0.0,
    },
    Stretch {
        length: 100.0,
        outer: 0.0714,
        inner: 0.0,
    },
];
/// Its annulus: drill pipe in the 224.4 mm casing to 600 m and in the 215.9 mm open hole to
/// 900 m, the 165.1 mm collars in the open hole to 1000 m.
const ANNULUS: [Stretch; 3] = [
    Stretch {
        length: 600.0,
        outer: 0.2244,
        inner: 0.127,
    },
    Stretch {
        length: 300.0,
        outer: 0.2159,
        inner: 0.127,
    },
    Stretch {
        length: 100.0,
        outer: 0.2159,
        inner: 0.1651,
    },
];
/// The vertical well's bit: TVD = md.
const VERTICAL_TVD: f64 = 1000.3;

/// The model description's defaults, as written there.
const RHO: f64 = 1200.0;
const MU: f64 = 0.02;
const BETA: f64 = 1.5e9;
const F_STRING: f64 = 0.0067;
const F_ANNULUS: f64 = 0.0093;
const NOZZLES: f64 = 2.1377e-4;
const CHOKE: f64 = 2.582e-3;

/// Fanning friction 2 f ρ v² L / D_h, f = max(k/Re, f_turbulent), Re = ρ v D_h / μ.
fn fanning(s: &Stretch, laminar: f64, turbulent: f64, q: f64) -> f64 {
    let v = q / s.area();
    let dh = s.outer - s.inner;
    let re = RHO * v * dh / MU;
    let f = (laminar / re).max(turbulent);
    2.0 * f * RHO * v * v * s.length / dh
}

fn string_friction(q: f64) -> f64 {
    BORE.iter().map(|s| fanning(s, 16.0, F_STRING, q)).sum()
}

fn annulus_friction(q: f64) -> f64 {
    ANNULUS.iter().map(|s| fanning(s, 24.0, F_ANNULUS, q)).sum()
}

/// Bourgoyne et al.'s nozzle equation: Δp = ρ q² / (2 C_d² A²), C_d = 0.95.
fn bit_drop(q: f64, area: f64) -> f64 {
    RHO * q * q / (2.0 * (0.95 * area).powi(2))
}

/// The open choke's back pressure: q = K z √(2 p / ρ).
fn choke_back_pressure(q: f64, k: f64) -> f64 {
    RHO / 2.0 * (q / k).powi(2)
}

#[test]
fn geometry_is_the_scenarios() {
    let mut inst = started(&data("vertical.json"), &[]);
    let volume = |s: &[Stretch]| s.iter().map(|s| s.length * s.area()).sum::<f64>();
    reads(
        &mut inst,
        vr::STRING_VOLUME,
        "string volume (m³)",
        volume(&BORE),
        1e-12,
    );
    reads(
        &mut inst,
        vr::ANNULUS_VOLUME,
        "annulus volume (m³)",
        volume(&ANNULUS),
        1e-12,
    );
    reads(&mut inst, vr::BIT_TVD, "bit TVD (m)", VERTICAL_TVD, 1e-12);
}

#[test]
fn a_full_gauge_stabilizer_is_taken_as_its_body() {
    // resources/j_well.json: 5 in drill pipe (127 mm) in the 224.4 mm casing to 500 m and in the
    // 215.9 mm open hole to 600 m, then 152 m of 203.2 mm collars and two 1.5 m stabilizers of
    // 212.7 mm (3.2 mm under the hole: full-gauge, so taken as the 203.2 mm collar body).
    let ring = |outer: f64, inner: f64| PI / 4.0 * (outer * outer - inner * inner);
    let pipe = 500.0 * ring(0.2244, 0.127) + 100.0 * ring(0.2159, 0.127);
    let bodies = pipe + 152.0 * ring(0.2159, 0.2032);
    let blades = pipe + 149.0 * ring(0.2159, 0.2032) + 3.0 * ring(0.2159, 0.2127);
    let mut inst = started(&resources("j_well.json"), &[]);
    reads(
        &mut inst,
        vr::ANNULUS_VOLUME,
        "j_well annulus, stabilizers as bodies (m³)",
        bodies,
        1e-12,
    );
    let as_given = [(vr::FULL_GAUGE_CLEARANCE, 0.0)];
    let mut inst = started(&resources("j_well.json"), &as_given);
    reads(
        &mut inst,
        vr::ANNULUS_VOLUME,
        "j_well annulus, stabilizers as given (m³)",
        blades,
        1e-12,
    );
}

#[test]
fn static_bottomhole_pressure_is_rho_g_tvd() {
    // resources/j_well.json: vertical to 200 m, a build from 0 to 45° over 200–500 m (an arc
    // of radius 300 m / (π/4)), held at 45° to the bit at 752.3 m: by minimum curvature,
    // TVD = 200 + R sin 45° + 252.3 cos 45°.
    let radius = 300.0 / (PI / 4.0);
    let tvd = 200.0 + radius * (PI / 4.0).sin() + 252.3 * (PI / 4.0).cos();
    let rho = 1350.0;
    let mut inst = started(&resources("j_well.json"), &[(vr::MUD_DENSITY, rho)]);
    reads(&mut inst, vr::BIT_TVD, "j_well bit TVD (m)", tvd, 1e-9);
    let want = rho * G * tvd;
    reads(
        &mut inst,
        vr::BOTTOMHOLE_PRESSURE,
        "static bottom-hole pressure (Pa)",
        want,
        1e-9,
    );
    // It stays there: nothing flows.
    assert_eq!(inst.do_step(0.0, 10.0), Status::Ok);
    reads(
        &mut inst,
        vr::BOTTOMHOLE_PRESSURE,
        "after 10 s (Pa)",
        want,
        1e-9,
    );
    assert_eq!(get(&mut inst, vr::STANDPIPE_PRESSURE), 0.0);
}

#[test]
fn ecd_is_the_mud_density_at_zero_flow() {
    for (file, rho) in [
        (data("vertical.json"), 1200.0),
        (resources("j_well.json"), 1800.0),
    ] {
        let mut inst = started(&file, &[(vr::MUD_DENSITY, rho)]);
        reads(&mut inst, vr::ECD, "ECD at zero flow (kg/m³)", rho, 1e-12);
    }
}

#[test]
fn steady_standpipe_pressure_is_the_sum_of_the_drops() {
    let motor = 3.0e6;
    let by_hand = choke_back_pressure(RATED, CHOKE)
        + string_friction(RATED)
        + annulus_friction(RATED)
        + bit_drop(RATED, NOZZLES)
        + motor;
    println!(
        "by hand at 2000 L/min: string {:.4} MPa, annulus {:.4} MPa, bit {:.4} MPa, motor {:.1} \
         MPa, choke {:.4} MPa",
        string_friction(RATED) / 1e6,
        annulus_friction(RATED) / 1e6,
        bit_drop(RATED, NOZZLES) / 1e6,
        motor / 1e6,
        choke_back_pressure(RATED, CHOKE) / 1e6
    );
    // The steady start at these inputs.
    let inputs = [
        (vr::PUMP_FLOW_RATE, RATED),
        (vr::MOTOR_DIFFERENTIAL_PRESSURE, motor),
    ];
    let mut inst = started(&data("vertical.json"), &inputs);
    reads(
        &mut inst,
        vr::STANDPIPE_PRESSURE,
        "steady start (Pa)",
        by_hand,
        1e-12,
    );
    reads(
        &mut inst,
        vr::BIT_PRESSURE_DROP,
        "bit drop (Pa)",
        bit_drop(RATED, NOZZLES),
        1e-12,
    );
    let bhp = choke_back_pressure(RATED, CHOKE) + annulus_friction(RATED) + RHO * G * VERTICAL_TVD;
    reads(
        &mut inst,
        vr::BOTTOMHOLE_PRESSURE,
        "circulating bottom-hole pressure (Pa)",
        bhp,
        1e-12,
    );
    // Constant inputs: it stays.
    assert_eq!(inst.do_step(0.0, 100.0), Status::Ok);
    reads(
        &mut inst,
        vr::STANDPIPE_PRESSURE,
        "after 100 s (Pa)",
        by_hand,
        1e-9,
    );
    // And a pump start from rest settles there (the slow time constant is ~7 s: 200 s).
    let mut inst = started(&data("vertical.json"), &[]);
    assert_eq!(set(&mut inst, &inputs), Status::Ok);
    for k in 0..200 {
        assert_eq!(inst.do_step(f64::from(k), 1.0), Status::Ok);
    }
    reads(
        &mut inst,
        vr::STANDPIPE_PRESSURE,
        "after a pump start, 200 s (Pa)",
        by_hand,
        1e-9,
    );
    reads(&mut inst, vr::FLOW_OUT, "flow out (m³/s)", RATED, 1e-9);
}

/// The slowest root of the linearized circuit's characteristic polynomial
/// s (s + G/C_a)(s + R/M) + s/(C_a M) + (s + G/C_a)/(C_d M) = 0, by Newton from `guess`.
fn slowest_root(cd: f64, ca: f64, m: f64, r: f64, g: f64, guess: f64) -> f64 {
    let (a, b) = (g / ca, r / m);
    let p = |s: f64| s * (s + a) * (s + b) + s / (ca * m) + (s + a) / (cd * m);
    let dp =
        |s: f64| (s + a) * (s + b) + s * (s + b) + s * (s + a) + 1.0 / (ca * m) + 1.0 / (cd * m);
    let mut s = guess;
    for _ in 0..50 {
        s -= p(s) / dp(s);
    }
    s
}

#[test]
fn pump_pressure_time_constant_is_v_over_beta_times_the_resistance() {
    // Three 9/32 in nozzles and a wide choke: the string's compressibility against the
    // circuit's resistance (C_d R, ~19 s) is then much slower than the flow's inertia (M/R,
    // ~0.06 s) and the annulus behind the choke (C_a/G, ~0.01 s), so the pump pressure answers
    // a small pump step as one first-order lag.
    let nozzles = 3.0 * PI / 4.0 * (9.0 / 32.0 * 0.0254_f64).powi(2);
    let choke = 0.01;
    let (q0, q1) = (RATED, RATED * 1.001);
    let params = [
        (vr::BIT_NOZZLE_AREA, nozzles),
        (vr::CHOKE_CONSTANT, choke),
        (vr::PUMP_FLOW_RATE, q0),
    ];
    let mut inst = started(&data("vertical.json"), &params);
    assert_eq!(set(&mut inst, &[(vr::PUMP_FLOW_RATE, q1)]), Status::Ok);
    let h = 0.05;
    let mut p = Vec::new();
    for k in 0..1200 {
        assert_eq!(inst.do_step(f64::from(k) * h, h), Status::Ok);
        p.push(get(&mut inst, vr::STANDPIPE_PRESSURE));
    }
    // ṗ ∝ e^(−t/τ) once the fast modes are gone: fit ln(p(t + h) − p(t)) over 5–60 s.
    let (mut n, mut st, mut sy, mut stt, mut sty) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for k in 100..1199 {
        let (t, y) = (k as f64 * h, (p[k + 1] - p[k]).ln());
        n += 1.0;
        st += t;
        sy += y;
        stt += t * t;
        sty += t * y;
    }
    let fitted = -(n * stt - st * st) / (n * sty - st * sy);
    // By hand, linearized at q1: R = dF/dq (a central difference), the choke's conductance
    // G = dq/dp_c = q/(2 p_c), C = V/β, M = ρ ∫dx/A.
    let friction = |q: f64| string_friction(q) + annulus_friction(q) + bit_drop(q, nozzles);
    let dq = 1e-6 * q1;
    let r = (friction(q1 + dq) - friction(q1 - dq)) / (2.0 * dq);
    let g = q1 / (2.0 * choke_back_pressure(q1, choke));
    let volume = |s: &[Stretch]| s.iter().map(|s| s.length * s.area()).sum::<f64>();
    let (cd, ca) = (volume(&BORE) / BETA, volume(&ANNULUS) / BETA);
    let m = RHO
        * BORE
            .iter()
            .chain(&ANNULUS)
            .map(|s| s.length / s.area())
            .sum::<f64>();
    let first_order = cd * (r + 1.0 / g);
    println!(
        "C_d = {cd:.4e} m³/Pa, R = {r:.4e} Pa·s/m³, M/R = {:.4} s, C_a/G = {:.4} s",
        m / r,
        ca / g
    );
    let exact = -1.0 / slowest_root(cd, ca, m, r, g, -1.0 / first_order);
    close(
        "time constant against the linearized circuit's slowest mode (s)",
        fitted,
        exact,
        2e-3,
    );
    close(
        "time constant against V_d/β_d · (R + 1/G) (s)",
        fitted,
        first_order,
        1e-2,
    );
}

// ---- bad input ---------------------------------------------------------------------------

/// The call was refused (fmi2Error) with a message naming `name`.
fn refused(log: &RefCell<Vec<String>>, status: Status, name: &str) {
    assert_eq!(status, Status::Error);
    let last = log.borrow().last().cloned().unwrap_or_default();
    println!("refused: {last}");
    assert!(last.contains(name), "{last} does not name {name}");
}

#[test]
fn bad_inputs_are_refused_by_name_and_the_instance_runs_on() {
    let (mut inst, log) = instance();
    let file = Some(data("vertical.json"));
    assert_eq!(inst.set_strings(&[vr::CONFIG_FILE], &[file]), Status::Ok);
    inst.enter_initialization();
    assert_eq!(set(&mut inst, &[(vr::PUMP_FLOW_RATE, RATED)]), Status::Ok);
    assert_eq!(inst.exit_initialization(), Status::Ok);
    let before = get(&mut inst, vr::STANDPIPE_PRESSURE);
    for (r, x, name) in [
        (vr::PUMP_FLOW_RATE, -0.01, "pump_flow_rate"),
        (vr::CHOKE_OPENING, 1.5, "choke_opening"),
        (vr::CHOKE_OPENING, -0.1, "choke_opening"),
        (vr::ROP, f64::NAN, "rop"),
        (
            vr::MOTOR_DIFFERENTIAL_PRESSURE,
            f64::INFINITY,
            "motor_differential_pressure",
        ),
        (vr::PUMP_FLOW_RATE, f64::NAN, "pump_flow_rate"),
    ] {
        let status = set(&mut inst, &[(r, x)]);
        refused(&log, status, name);
    }
    // Nothing was applied: the run goes on steady.
    assert_eq!(inst.do_step(0.0, 1.0), Status::Ok);
    reads(
        &mut inst,
        vr::STANDPIPE_PRESSURE,
        "standpipe after the refusals (Pa)",
        before,
        1e-9,
    );
}

#[test]
fn a_circuit_the_mud_cannot_pass_is_refused_by_name() {
    // The collars as wide as the open hole: no annulus around them.
    let text = std::fs::read_to_string(data("vertical.json")).unwrap();
    let blocked = text.replace(r#""od": 0.1651"#, r#""od": 0.2159"#);
    let dir = std::env::temp_dir().join(format!("hydraulics-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("blocked.json");
    std::fs::write(&path, blocked).unwrap();
    let (mut inst, log) = instance();
    let status = inst.set_strings(&[vr::CONFIG_FILE], &[Some(path.display().to_string())]);
    refused(
        &log,
        status,
        "annulus volume around string[1] (drill collar",
    );
    // The scenario in effect is still the default; it runs.
    assert_eq!(inst.get_strings(&[vr::CONFIG_FILE]).map(|p| p.len()), Ok(1));
    inst.enter_initialization();
    assert_eq!(inst.exit_initialization(), Status::Ok);
    assert_eq!(inst.do_step(0.0, 1.0), Status::Ok);

    // The default scenario's solid jar (id 0) with no bore to take for it.
    let (mut inst, log) = instance();
    inst.enter_initialization();
    assert_eq!(set(&mut inst, &[(vr::SOLID_SECTION_BORE, 0.0)]), Status::Ok);
    let status = inst.exit_initialization();
    refused(&log, status, "string[4] (drilling jar");
    // Given a bore, the same instance starts and runs.
    assert_eq!(
        set(&mut inst, &[(vr::SOLID_SECTION_BORE, 0.07)]),
        Status::Ok
    );
    assert_eq!(inst.exit_initialization(), Status::Ok);
    assert_eq!(inst.do_step(0.0, 1.0), Status::Ok);
    assert!(get(&mut inst, vr::ECD).is_finite());
    std::fs::remove_dir_all(dir).unwrap();
}

// ---- state, steps --------------------------------------------------------------------------

#[test]
fn state_round_trip_continues_bit_for_bit() {
    let mut inst = started(&data("vertical.json"), &[]);
    set(
        &mut inst,
        &[
            (vr::PUMP_FLOW_RATE, RATED),
            (vr::ROP, 0.005),
            (vr::CHOKE_OPENING, 0.6),
        ],
    );
    assert_eq!(inst.do_step(0.0, 2.5), Status::Ok);
    let state = inst.get_state().unwrap();
    let bytes = Instance::<HydraulicsModel>::serialize(&state).to_vec();
    let outputs = [
        vr::STANDPIPE_PRESSURE,
        vr::BOTTOMHOLE_PRESSURE,
        vr::BIT_FLOW_RATE,
        vr::FLOW_OUT,
    ];
    let read = |inst: &mut Instance<HydraulicsModel>| outputs.map(|r| get(inst, r).to_bits());
    assert_eq!(inst.do_step(2.5, 2.5), Status::Ok);
    let after = read(&mut inst);
    // Another instance takes the serialized state and goes on identically.
    let (mut other, _) = instance();
    let restored = other.deserialize(&bytes).unwrap();
    assert_eq!(other.set_state(&restored), Status::Ok);
    assert_eq!(other.do_step(2.5, 2.5), Status::Ok);
    assert_eq!(read(&mut other), after);
    // And so does the first one, set back.
    assert_eq!(inst.set_state(&state), Status::Ok);
    assert_eq!(inst.do_step(2.5, 2.5), Status::Ok);
    assert_eq!(read(&mut inst), after);
    assert_eq!(inst.reset(), Status::Ok);
    assert_eq!(inst.model.save(), instance().0.model.save());
}

#[test]
fn the_communication_step_does_not_change_the_result() {
    // Substeps of 1 ms either way: one 1 s step or a thousand of 1 ms reach the same state.
    let run = |h: f64| {
        let mut inst = started(&data("vertical.json"), &[]);
        set(&mut inst, &[(vr::PUMP_FLOW_RATE, RATED)]);
        let n = (5.0 / h).round() as u32;
        for k in 0..n {
            assert_eq!(inst.do_step(f64::from(k) * h, h), Status::Ok);
        }
        get(&mut inst, vr::STANDPIPE_PRESSURE)
    };
    let (coarse, fine) = (run(1.0), run(1e-3));
    close(
        "standpipe at 5 s, 1 s steps against 1 ms steps (Pa)",
        coarse,
        fine,
        1e-9,
    );
}
