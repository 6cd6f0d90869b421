//! The model's state as one value (docs/guarantees.md, "FMU state"): a failed step undoes
//! everything it changed, wall contact included; a refused fmi2SetFMUstate changes nothing; a
//! state is bound to the scenario it was computed with; unknown fields are refused and the
//! format version follows the state's layout; one serialization serves the size query and the
//! copy.

use drillstring::adapter::{Drillstring, GUID, MODEL_IDENTIFIER, VARIABLES, vr};
use drillstring::config::{Scenario, StartKind};
use drillstring::solver::{Dynamics, Hht, HhtParams, SparsePattern, StepEnd, Tangent};
use drillstring::system::{Inputs, Model};
use fmi2::state_format::{self, VERSION, crc32};
use fmi2::{Call, Kind, Model as _, Status};
use serde_json::Value;
use std::cell::RefCell;
use std::path::{Path, PathBuf};
use std::rc::Rc;

type Instance = fmi2::Instance<Drillstring>;

const SHORT: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/tests/python/data/short_string.json"
);

/// The model, failing every evaluation once `commits` more steps have been committed: a
/// communication step that breaks down after some of its internal steps.
struct FailAfter<'a> {
    model: &'a mut Model,
    commits: usize,
}

impl Dynamics for FailAfter<'_> {
    fn dofs(&self) -> usize {
        self.model.dofs()
    }
    fn first_free(&self) -> usize {
        self.model.first_free()
    }
    fn pattern(&self) -> &SparsePattern {
        self.model.pattern()
    }
    fn drive(&self, t: f64, h: f64, q: &mut [f64], v: &mut [f64], a: &mut [f64]) {
        self.model.drive(t, h, q, v, a);
    }
    fn evaluate(
        &mut self,
        t: f64,
        q: &[f64],
        v: &[f64],
        a: &[f64],
        inertia: &mut [f64],
        forces: &mut [f64],
        tangent: Option<Tangent<'_>>,
    ) {
        self.model.evaluate(t, q, v, a, inertia, forces, tangent);
        if self.commits == 0 {
            forces.fill(f64::NAN);
        }
    }
    fn begin_step(&mut self, q: &[f64]) {
        self.model.begin_step(q);
    }
    fn end_step(&mut self, step: &StepEnd<'_>) {
        self.model.end_step(step);
        self.commits = self.commits.saturating_sub(1);
    }
    fn checkpoint(&mut self) {
        self.model.checkpoint();
    }
    fn rollback(&mut self) {
        self.model.rollback();
    }
    fn set_load_scale(&mut self, scale: f64) {
        self.model.set_load_scale(scale);
    }
}

/// The short string in steady drilling, with its integrator at fixed 0.1 ms steps.
fn short_string() -> (Model, Hht) {
    let sc = Scenario::from_file(Path::new(SHORT)).unwrap();
    let (mut model, mut q) = Model::from_scenario(&sc).unwrap();
    model.set_inputs(&Inputs::default());
    let v = model
        .initial_state(StartKind::Steady, &mut q, &mut |_| {})
        .unwrap();
    model.start_at(&q, &v);
    let params = HhtParams {
        step_tolerance: 0.0,
        ..HhtParams::with_alpha(sc.solver.hht_alpha)
    };
    let hht = Hht::new(&mut model, 0.0, &q, &v, params).unwrap();
    model.start_feed(&model.measured(|i| hht.reaction(i), &v));
    (model, hht)
}

/// A communication step of 2 ms that fails after 5 of its 20 internal steps leaves the model's
/// whole state, wall contact's maxima, tracked depths and states included, and the
/// integrator's as they were; the same 5 steps committed do change them.
#[test]
fn a_failed_step_undoes_everything_it_changed() {
    let (mut model, mut hht) = short_string();
    let (model_before, hht_before) = (model.save(), hht.save());
    let contact = model_before.step.contact.as_ref().unwrap();
    assert!(contact.maxima.iter().all(|m| m[2] == f64::MIN));
    let mut failing = FailAfter {
        model: &mut model,
        commits: 5,
    };
    assert!(hht.advance(&mut failing, 2e-3, 1e-4).is_err());
    assert_eq!(failing.commits, 0, "the step failed after its 5 commits");
    assert!(
        model.save() == model_before,
        "the model kept the undone steps"
    );
    assert!(hht.save() == hht_before);

    // What the undone steps had changed: the same 5 steps, committed.
    hht.advance(&mut model, 5e-4, 1e-4).unwrap();
    let after = model.save();
    let (c0, c1) = (
        model_before.step.contact.as_ref().unwrap(),
        after.step.contact.as_ref().unwrap(),
    );
    assert!(c1.maxima != c0.maxima, "the maxima changed");
    assert!(c1.states != c0.states, "the contact states changed");
    assert!(
        c1.maxima.iter().any(|m| m[0] > 0.0),
        "the string touches the wall"
    );
    assert!(after.step.drilling != model_before.step.drilling);
}

/// An instance of the FMU with `config` as its scenario, initialized and stepped `steps`
/// times by 2 ms; its log goes to `log`.
fn instance(config: &Path, steps: usize, log: &Rc<RefCell<Vec<String>>>) -> Instance {
    let sink = Rc::clone(log);
    let sink = Box::new(move |_: Status, _: &str, msg: &str| sink.borrow_mut().push(msg.into()));
    let mut inst = Instance::new("state", GUID, None, false, sink).unwrap();
    assert_eq!(inst.setup_experiment(None, 0.0, None), Status::Ok);
    let name = config.to_string_lossy().into_owned();
    assert_eq!(
        inst.set_strings(&[vr::CONFIG_FILE], &[Some(name)]),
        Status::Ok
    );
    assert_eq!(inst.enter_initialization(), Status::Ok);
    assert_eq!(inst.exit_initialization(), Status::Ok);
    for k in 0..steps {
        assert_eq!(inst.do_step(k as f64 * 2e-3, 2e-3), Status::Ok);
    }
    inst
}

/// Every Real variable (parameters, inputs, outputs) and every String one.
fn everything(inst: &mut Instance) -> (Vec<u64>, Vec<String>) {
    let reals: Vec<u32> = VARIABLES
        .iter()
        .filter(|v| v.kind == Kind::Real)
        .map(|v| v.vr)
        .collect();
    let mut values = vec![0.0; reals.len()];
    assert_eq!(
        inst.get_numbers(Call::GetReal, Kind::Real, &reals, &mut values),
        Status::Ok
    );
    let texts = VARIABLES
        .iter()
        .filter(|v| v.kind == Kind::String)
        .map(|v| inst.model.string(v).unwrap())
        .collect();
    (values.iter().map(|x| x.to_bits()).collect(), texts)
}

/// A copy of the short string's scenario in the test's own directory.
fn scenario_copy(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("fmu_state_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::copy(SHORT, &path).unwrap();
    path
}

/// A state restored under a scenario whose content changed since is refused with a message
/// that says so, and the refusal changes nothing: the instance's values and its next steps are
/// bit for bit those of an instance that never tried.
#[test]
fn a_refused_state_changes_nothing() {
    let (own, other) = (scenario_copy("own.json"), scenario_copy("other.json"));
    let log = Rc::new(RefCell::new(Vec::new()));
    let mut tried = instance(&own, 5, &log);
    let mut never = instance(&own, 5, &log);
    let mut donor = instance(&other, 8, &log);
    let state = donor.get_state().unwrap();
    // The donor's scenario file changes after its state was taken.
    let text = std::fs::read_to_string(&other).unwrap();
    std::fs::write(
        &other,
        text.replace("\"bit_depth\": 752.3", "\"bit_depth\": 752.2"),
    )
    .unwrap();
    assert_eq!(
        tried.set_numbers(Call::SetReal, Kind::Real, &[vr::TOP_DRIVE_SPEED], &[4.0]),
        Status::Ok
    );
    assert_eq!(
        never.set_numbers(Call::SetReal, Kind::Real, &[vr::TOP_DRIVE_SPEED], &[4.0]),
        Status::Ok
    );
    log.borrow_mut().clear();
    assert_eq!(tried.set_state(&state), Status::Error);
    let said = log.borrow().join("\n");
    assert!(
        said.contains("computed with another scenario") && said.contains("other.json"),
        "{said}"
    );
    assert_eq!(everything(&mut tried), everything(&mut never));
    for k in 5..15 {
        let t = k as f64 * 2e-3;
        assert_eq!(tried.do_step(t, 2e-3), Status::Ok);
        assert_eq!(never.do_step(t, 2e-3), Status::Ok);
        assert_eq!(everything(&mut tried), everything(&mut never), "step {k}");
    }
    // Under the scenario it was computed with, the same state is taken.
    std::fs::write(&other, text).unwrap();
    assert_eq!(tried.set_state(&state), Status::Ok);
    let _ = std::fs::remove_dir_all(own.parent().unwrap());
}

/// The shape of a JSON value: object keys with their values' shapes, an array's first
/// element's, and the kind of a scalar.
fn shape(v: &Value) -> String {
    match v {
        Value::Null => "null".into(),
        Value::Bool(_) => "bool".into(),
        Value::Number(_) => "number".into(),
        Value::String(_) => "string".into(),
        Value::Array(a) => format!("[{}]", a.first().map(shape).unwrap_or_default()),
        Value::Object(m) => {
            let fields: Vec<String> = m.iter().map(|(k, v)| format!("{k}:{}", shape(v))).collect();
            format!("{{{}}}", fields.join(","))
        }
    }
}

/// The serialized state's layout, recorded with the format version it is written under. A
/// change of the state's types changes the layout's hash: bump `state_format::VERSION` and
/// record both here.
const LAYOUT: (u32, u32) = (6, 0x0300_aed4);

#[test]
fn the_format_version_follows_the_layout_and_unknown_fields_are_refused() {
    let log = Rc::new(RefCell::new(Vec::new()));
    let mut inst = instance(Path::new(SHORT), 3, &log);
    let state = inst.get_state().unwrap();
    let bytes = Instance::serialize(&state);
    // One serialization serves the size query and the copy.
    assert!(std::ptr::eq(bytes, Instance::serialize(&state)));
    let payload = state_format::decode(MODEL_IDENTIFIER, GUID, bytes).unwrap();
    let json: Value = serde_json::from_slice(payload).unwrap();
    let layout = shape(&json);
    assert_eq!(
        (VERSION, crc32(layout.as_bytes())),
        LAYOUT,
        "the state's layout is now {layout}: bump the format version if it changed"
    );
    // A field that this FMU does not write, at the top and deep inside, is refused.
    for path in [&["extra"][..], &["model", "run", "model", "step", "extra"]] {
        let mut changed = json.clone();
        let mut at = &mut changed;
        for key in &path[..path.len() - 1] {
            at = at.get_mut(*key).unwrap();
        }
        at.as_object_mut()
            .unwrap()
            .insert(path[path.len() - 1].into(), Value::from(1.0));
        let forged =
            state_format::encode(GUID, |out| serde_json::to_writer(out, &changed).unwrap());
        log.borrow_mut().clear();
        assert_eq!(inst.deserialize(&forged).unwrap_err(), Status::Error);
        let said = log.borrow().join("\n");
        assert!(said.contains("unknown field `extra`"), "{path:?}: {said}");
    }
}
