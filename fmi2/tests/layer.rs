//! The layer over a tiny mock model: every state transition against the FMI 2.0
//! Co-Simulation state machine, the value checks, Reset, and Discard →
//! fmi2GetRealStatus(fmi2LastSuccessfulTime) → fmi2SetFMUstate rollback.
//!
//! The mock is a first-order lag y' = u − k y, stepped exactly:
//! y(t + h) = u/k + (y − u/k) e^(−k h). A step whose result would exceed `limit` is discarded.

use fmi2::{Call, Causality, Error, Instance, Kind, Model, Phase, Status, Variability, Variable};
use std::cell::RefCell;
use std::path::Path;
use std::rc::Rc;

const fn var(
    name: &'static str,
    vr: u32,
    kind: Kind,
    causality: Causality,
    variability: Variability,
    (start, min, max): (f64, f64, f64),
) -> Variable {
    Variable {
        name,
        vr,
        kind,
        causality,
        variability,
        start,
        start_string: "lag",
        min,
        max,
    }
}

const INF: f64 = f64::INFINITY;
const U: u32 = 1;
const K: u32 = 2;
const Y: u32 = 3;
const LIMIT: u32 = 4;
const ORDER: u32 = 5;
const EXACT: u32 = 6;
const LABEL: u32 = 7;

const VARIABLES: &[Variable] = &[
    var(
        "u",
        U,
        Kind::Real,
        Causality::Input,
        Variability::Continuous,
        (0.0, -10.0, 10.0),
    ),
    var(
        "k",
        K,
        Kind::Real,
        Causality::Parameter,
        Variability::Fixed,
        (1.0, 0.1, 100.0),
    ),
    var(
        "y",
        Y,
        Kind::Real,
        Causality::Output,
        Variability::Continuous,
        (f64::NAN, -INF, INF),
    ),
    var(
        "limit",
        LIMIT,
        Kind::Real,
        Causality::Parameter,
        Variability::Tunable,
        (5.0, 0.0, INF),
    ),
    var(
        "order",
        ORDER,
        Kind::Integer,
        Causality::Parameter,
        Variability::Fixed,
        (1.0, 1.0, 3.0),
    ),
    var(
        "exact",
        EXACT,
        Kind::Boolean,
        Causality::Parameter,
        Variability::Fixed,
        (1.0, 0.0, 1.0),
    ),
    var(
        "label",
        LABEL,
        Kind::String,
        Causality::Parameter,
        Variability::Fixed,
        (f64::NAN, -INF, INF),
    ),
];

#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
struct Lag {
    u: f64,
    k: f64,
    y: f64,
    limit: f64,
    order: f64,
    exact: f64,
    label: String,
}

impl Lag {
    fn slot(&mut self, r: u32) -> &mut f64 {
        match r {
            U => &mut self.u,
            K => &mut self.k,
            Y => &mut self.y,
            LIMIT => &mut self.limit,
            ORDER => &mut self.order,
            _ => &mut self.exact,
        }
    }
}

impl Model for Lag {
    const NAME: &'static str = "Lag";
    const GUID: &'static str = "{lag-0001}";
    const VARIABLES: &'static [Variable] = VARIABLES;
    type State = Lag;

    fn instantiate(_: Option<&Path>) -> Result<Lag, Error> {
        Ok(Lag {
            u: 0.0,
            k: 1.0,
            y: 0.0,
            limit: 5.0,
            order: 1.0,
            exact: 1.0,
            label: "lag".into(),
        })
    }
    fn number(&mut self, v: &Variable) -> Result<f64, Error> {
        Ok(*self.slot(v.vr))
    }
    fn set_number(&mut self, v: &Variable, x: f64, _: Phase) -> Result<(), Error> {
        *self.slot(v.vr) = x;
        Ok(())
    }
    fn string(&mut self, _: &Variable) -> Result<String, Error> {
        Ok(self.label.clone())
    }
    fn set_string(&mut self, _: &Variable, text: &str) -> Result<(), Error> {
        self.label = text.to_string();
        Ok(())
    }
    fn initialize(&mut self, _progress: &mut dyn FnMut(&str)) -> Result<(), Error> {
        Ok(())
    }
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), Error> {
        let target = self.u / self.k;
        let y = target + (self.y - target) * (-self.k * h).exp();
        if y.abs() > self.limit {
            return Err(Error::discard(format!("y would reach {y} after {t} s")));
        }
        self.y = y;
        Ok(())
    }
    fn reset(&mut self) {
        *self = Lag::instantiate(None).unwrap();
    }
    fn save(&self) -> Lag {
        self.clone()
    }
    fn restore(&mut self, s: &Lag) -> Result<(), Error> {
        *self = s.clone();
        Ok(())
    }
}

type Log = Rc<RefCell<Vec<(Status, String, String)>>>;

fn instance() -> (Instance<Lag>, Log) {
    let log: Log = Rc::default();
    let sink = log.clone();
    let inst = Instance::new(
        "lag",
        Lag::GUID,
        None,
        true,
        Box::new(move |s, c: &str, m: &str| sink.borrow_mut().push((s, c.into(), m.into()))),
    )
    .expect("instantiate");
    (inst, log)
}

fn last(log: &Log) -> String {
    log.borrow().last().map(|m| m.2.clone()).unwrap_or_default()
}

fn y(inst: &mut Instance<Lag>) -> f64 {
    let mut out = [0.0];
    assert_eq!(
        inst.get_numbers(Call::GetReal, Kind::Real, &[Y], &mut out),
        Status::Ok
    );
    out[0]
}

/// An instance in `phase`, reached by FMI calls (Error: after an internal failure).
fn in_phase(phase: Phase) -> (Instance<Lag>, Log) {
    let (mut inst, log) = instance();
    let ok = |s: Status| assert_eq!(s, Status::Ok);
    if phase != Phase::Instantiated {
        ok(inst.enter_initialization());
    }
    if matches!(
        phase,
        Phase::StepComplete | Phase::StepFailed | Phase::Terminated
    ) {
        ok(inst.exit_initialization());
    }
    match phase {
        Phase::StepFailed => {
            ok(inst.set_numbers(Call::SetReal, Kind::Real, &[U], &[10.0]));
            assert_eq!(inst.do_step(0.0, 1.0), Status::Discard);
        }
        Phase::Terminated => ok(inst.terminate()),
        Phase::Error => {
            inst.fail("internal error");
        }
        _ => {}
    }
    assert_eq!(inst.phase, phase);
    (inst, log)
}

const PHASES: [Phase; 6] = [
    Phase::Instantiated,
    Phase::Initialization,
    Phase::StepComplete,
    Phase::StepFailed,
    Phase::Terminated,
    Phase::Error,
];

/// Makes the call with valid arguments; returns its status.
fn call(inst: &mut Instance<Lag>, c: Call) -> Status {
    let mut out = [0.0];
    match c {
        Call::SetDebugLogging => inst.set_debug_logging(true, &[]),
        Call::SetupExperiment => inst.setup_experiment(None, 0.0, None),
        Call::EnterInitializationMode => inst.enter_initialization(),
        Call::ExitInitializationMode => inst.exit_initialization(),
        Call::Terminate => inst.terminate(),
        Call::Reset => inst.reset(),
        Call::GetReal => inst.get_numbers(c, Kind::Real, &[U], &mut out),
        Call::GetInteger => inst.get_numbers(c, Kind::Integer, &[ORDER], &mut out),
        Call::GetBoolean => inst.get_numbers(c, Kind::Boolean, &[EXACT], &mut out),
        Call::GetString => inst
            .get_strings(&[LABEL])
            .map_or_else(|s| s, |_| Status::Ok),
        Call::SetReal => inst.set_numbers(c, Kind::Real, &[U], &[1.0]),
        // Tunable and input variables may be set in every phase the call is allowed in.
        Call::SetInteger => inst.set_numbers(c, Kind::Integer, &[], &[]),
        Call::SetBoolean => inst.set_numbers(c, Kind::Boolean, &[], &[]),
        Call::SetString => inst.set_strings(&[], &[]),
        Call::GetFMUstate => inst.get_state().map_or_else(|s| s, |_| Status::Ok),
        Call::SetFMUstate => {
            let (mut other, _) = in_phase(Phase::StepComplete);
            let s = other.get_state().unwrap();
            inst.set_state(&s)
        }
        Call::DeSerializeFMUstate => {
            let (mut other, _) = in_phase(Phase::StepComplete);
            let state = other.get_state().unwrap();
            let bytes = Instance::<Lag>::serialize(&state);
            inst.deserialize(bytes).map_or_else(|s| s, |_| Status::Ok)
        }
        Call::DoStep => inst.do_step(0.0, 0.1),
    }
}

const CALLS: [Call; 18] = [
    Call::SetDebugLogging,
    Call::SetupExperiment,
    Call::EnterInitializationMode,
    Call::ExitInitializationMode,
    Call::Terminate,
    Call::Reset,
    Call::GetReal,
    Call::GetInteger,
    Call::GetBoolean,
    Call::GetString,
    Call::SetReal,
    Call::SetInteger,
    Call::SetBoolean,
    Call::SetString,
    Call::GetFMUstate,
    Call::SetFMUstate,
    Call::DeSerializeFMUstate,
    Call::DoStep,
];

/// The FMI 2.0 standard's table (section 4.2.4, Co-Simulation), written out here
/// independently of the layer's masks, with the layer's two documented extensions.
fn standard_allows(c: Call, p: Phase) -> bool {
    use Phase::*;
    let every = true;
    match c {
        Call::SetDebugLogging | Call::Reset | Call::SetFMUstate => every,
        Call::DeSerializeFMUstate => every,
        Call::GetFMUstate => p != Error,
        Call::SetupExperiment | Call::EnterInitializationMode => p == Instantiated,
        Call::ExitInitializationMode => p == Initialization,
        Call::Terminate => matches!(p, StepComplete | StepFailed),
        Call::GetReal | Call::GetInteger | Call::GetBoolean => p != Instantiated,
        // Extension: strings (file names, law names) are readable right after instantiation.
        Call::GetString => every,
        // Extension: StepFailed, so inputs can be corrected before a restore.
        Call::SetReal | Call::SetInteger | Call::SetBoolean | Call::SetString => {
            matches!(p, Instantiated | Initialization | StepComplete | StepFailed)
        }
        Call::DoStep => p == StepComplete,
    }
}

#[test]
fn every_call_in_every_phase_follows_the_state_machine() {
    for phase in PHASES {
        for c in CALLS {
            let (mut inst, log) = in_phase(phase);
            let status = call(&mut inst, c);
            let refused = last(&log).contains(": not allowed in ");
            assert_eq!(
                !refused,
                standard_allows(c, phase),
                "{c:?} in {phase:?}: {status:?}, {:?}",
                last(&log)
            );
            if refused {
                assert_eq!(status, Status::Error);
                assert_eq!(inst.phase, phase, "a refused {c:?} changed the phase");
                assert_eq!(last(&log), format!("{}: not allowed in {phase}", c.name()));
            } else {
                assert_eq!(status, Status::Ok, "{c:?} in {phase:?}: {:?}", last(&log));
            }
        }
    }
}

#[test]
fn transitions_lead_where_the_standard_says() {
    let after = |from: Phase, c: Call| {
        let (mut inst, _) = in_phase(from);
        call(&mut inst, c);
        inst.phase
    };
    use Phase::*;
    assert_eq!(
        after(Instantiated, Call::EnterInitializationMode),
        Initialization
    );
    assert_eq!(
        after(Initialization, Call::ExitInitializationMode),
        StepComplete
    );
    assert_eq!(after(StepComplete, Call::DoStep), StepComplete);
    assert_eq!(after(StepComplete, Call::Terminate), Terminated);
    assert_eq!(after(StepFailed, Call::Terminate), Terminated);
    // fmi2Terminate is not a way out of initialization.
    assert_eq!(after(Initialization, Call::Terminate), Initialization);
    for p in PHASES {
        assert_eq!(after(p, Call::Reset), Instantiated, "reset from {p:?}");
        // A state saved in StepComplete restores that phase from anywhere.
        assert_eq!(
            after(p, Call::SetFMUstate),
            StepComplete,
            "restore in {p:?}"
        );
    }
}

#[test]
fn every_value_is_checked_before_any_is_applied() {
    let (mut inst, log) = in_phase(Phase::Initialization);
    let set = |inst: &mut Instance<Lag>, vrs: &[u32], xs: &[f64]| {
        inst.set_numbers(Call::SetReal, Kind::Real, vrs, xs)
    };
    assert_eq!(set(&mut inst, &[U, K], &[2.0, 1000.0]), Status::Error);
    assert_eq!(last(&log), "fmi2SetReal: k = 1000 is outside [0.1, 100]");
    let mut u = [0.0];
    inst.get_numbers(Call::GetReal, Kind::Real, &[U], &mut u);
    assert_eq!(u[0], 0.0, "the valid first value was applied");
    assert_eq!(set(&mut inst, &[U], &[f64::NAN]), Status::Error);
    assert_eq!(last(&log), "fmi2SetReal: u = NaN is not a finite number");
    assert_eq!(set(&mut inst, &[Y], &[1.0]), Status::Error);
    assert_eq!(last(&log), "fmi2SetReal: y is an output and cannot be set");
    assert_eq!(set(&mut inst, &[99], &[1.0]), Status::Error);
    assert_eq!(last(&log), "fmi2SetReal: unknown value reference 99");
    assert_eq!(set(&mut inst, &[ORDER], &[2.0]), Status::Error);
    assert_eq!(
        last(&log),
        "fmi2SetReal: value reference 5 is order of type fmi2Integer, not fmi2Real"
    );
    assert_eq!(inst.set_strings(&[LABEL], &[None]), Status::Error);
    assert_eq!(last(&log), "fmi2SetString: NULL string");
    assert_eq!(inst.exit_initialization(), Status::Ok);
    assert_eq!(set(&mut inst, &[K], &[2.0]), Status::Error);
    assert_eq!(
        last(&log),
        "fmi2SetReal: k is a fixed parameter: set it before fmi2ExitInitializationMode, not in \
         the state stepComplete"
    );
    // A tunable parameter and an input may be set while stepping.
    assert_eq!(set(&mut inst, &[LIMIT, U], &[6.0, 1.0]), Status::Ok);
}

#[test]
fn steps_follow_the_exact_solution_and_the_time() {
    let (mut inst, log) = in_phase(Phase::Initialization);
    inst.set_numbers(Call::SetReal, Kind::Real, &[U, K], &[2.0, 4.0]);
    inst.exit_initialization();
    let mut t = 0.0;
    for h in [0.1, 0.25, 0.05] {
        assert_eq!(inst.do_step(t, h), Status::Ok);
        t += h;
    }
    assert_eq!(inst.last_successful_time(), t);
    let exact = 0.5 * (1.0 - (-4.0 * t).exp());
    assert!(
        (y(&mut inst) - exact).abs() < 1e-15,
        "{} vs {exact}",
        y(&mut inst)
    );
    assert_eq!(inst.do_step(0.2, 0.1), Status::Error);
    assert_eq!(
        last(&log),
        format!("fmi2DoStep: communication point 0.2 does not match the FMU time {t}")
    );
    assert_eq!(inst.do_step(t, 0.0), Status::Error);
    assert_eq!(
        last(&log),
        "fmi2DoStep: communication step 0 must be positive"
    );
}

#[test]
fn discard_then_last_successful_time_then_rollback() {
    let (mut inst, log) = in_phase(Phase::StepComplete);
    inst.set_numbers(Call::SetReal, Kind::Real, &[U], &[4.0]);
    let mut t = 0.0;
    for _ in 0..3 {
        assert_eq!(inst.do_step(t, 0.5), Status::Ok);
        t += 0.5;
    }
    let saved = inst.get_state().unwrap();
    let y_saved = y(&mut inst);
    // u = 10 drives y past the limit 5 within the step: discarded, the state at t kept.
    inst.set_numbers(Call::SetReal, Kind::Real, &[U], &[10.0]);
    assert_eq!(inst.do_step(t, 2.0), Status::Discard);
    assert_eq!(log.borrow().last().unwrap().1, "logStatusDiscard");
    assert!(
        last(&log).starts_with("fmi2DoStep: y would reach"),
        "{}",
        last(&log)
    );
    assert_eq!(inst.phase, Phase::StepFailed);
    assert_eq!(inst.last_successful_time(), t);
    assert_eq!(y(&mut inst), y_saved);
    assert_eq!(
        inst.do_step(t, 0.5),
        Status::Error,
        "stepping on after a Discard"
    );
    // Rollback, then a smaller input: the run goes on from t as a fresh one would.
    assert_eq!(inst.set_state(&saved), Status::Ok);
    assert_eq!(inst.phase, Phase::StepComplete);
    inst.set_numbers(Call::SetReal, Kind::Real, &[U], &[2.0]);
    assert_eq!(inst.do_step(t, 1.0), Status::Ok);
    let expected = 2.0 + (y_saved - 2.0) * (-1.0f64).exp();
    assert!((y(&mut inst) - expected).abs() < 1e-15);
    assert_eq!(inst.last_successful_time(), t + 1.0);
}

#[test]
fn reset_returns_to_the_start_values_and_a_fresh_run() {
    let run = |inst: &mut Instance<Lag>| {
        assert_eq!(inst.setup_experiment(None, 1.0, None), Status::Ok);
        inst.enter_initialization();
        inst.set_numbers(Call::SetReal, Kind::Real, &[U], &[3.0]);
        inst.exit_initialization();
        assert_eq!(inst.do_step(1.0, 0.3), Status::Ok);
        y(inst)
    };
    let (mut fresh, _) = instance();
    let expected = run(&mut fresh);
    let (mut inst, _) = instance();
    inst.enter_initialization();
    inst.set_numbers(Call::SetReal, Kind::Real, &[K], &[7.0]);
    inst.set_strings(&[LABEL], &[Some("changed".into())]);
    inst.exit_initialization();
    inst.do_step(0.0, 0.5);
    assert_eq!(inst.reset(), Status::Ok);
    assert_eq!(inst.phase, Phase::Instantiated);
    assert_eq!(inst.model, Lag::instantiate(None).unwrap());
    assert_eq!(inst.last_successful_time(), 0.0);
    assert_eq!(run(&mut inst).to_bits(), expected.to_bits());
}

#[test]
fn serialized_states_round_trip_and_name_what_does_not_match() {
    let (mut inst, log) = in_phase(Phase::StepComplete);
    inst.do_step(0.0, 0.25);
    let state = inst.get_state().unwrap();
    let bytes = Instance::<Lag>::serialize(&state);
    assert_eq!(inst.deserialize(bytes).unwrap(), state);
    let other = fmi2::state_format::encode("{another}", |o| o.extend_from_slice(b"{}"));
    assert_eq!(inst.deserialize(&other), Err(Status::Error));
    assert!(
        last(&log).starts_with("fmi2DeSerializeFMUstate: GUID mismatch"),
        "{}",
        last(&log)
    );
    assert_eq!(inst.deserialize(b"nothing at all"), Err(Status::Error));
    assert_eq!(
        last(&log),
        "fmi2DeSerializeFMUstate: not a serialized Lag state"
    );
}

#[test]
fn instantiate_checks_the_guid_and_the_resource_uri() {
    let log: Log = Rc::default();
    let sink = log.clone();
    let sink = Box::new(move |s, c: &str, m: &str| sink.borrow_mut().push((s, c.into(), m.into())));
    let made = Instance::<Lag>::new("lag", "{wrong}", None, false, sink);
    assert_eq!(
        made.err().unwrap(),
        "fmi2Instantiate: GUID {wrong} does not match this FMU's {lag-0001}"
    );
    assert_eq!(
        log.borrow().len(),
        1,
        "the refusal is logged even with logging off"
    );
    let sink = Box::new(|_, _: &str, _: &str| {});
    let made = Instance::<Lag>::new("lag", Lag::GUID, Some("http://host/r"), false, sink);
    assert!(made.err().unwrap().contains("only file URIs are supported"));
}

/// fmi2SetupExperiment refuses a stop time before the start and a non-finite start, each with a
/// message in the importer's terms (seconds, not the layer's types).
#[test]
fn setup_experiment_names_the_bad_time() {
    let (mut inst, log) = instance();
    assert_eq!(inst.setup_experiment(None, 0.0, Some(-1.0)), Status::Error);
    assert_eq!(
        last(&log),
        "fmi2SetupExperiment: invalid stop time -1 s: it must be finite and not before the start \
         time 0 s"
    );
    let (mut inst, log) = instance();
    assert_eq!(inst.setup_experiment(None, f64::NAN, None), Status::Error);
    assert_eq!(
        last(&log),
        "fmi2SetupExperiment: invalid start time NaN s: it must be finite"
    );
}
