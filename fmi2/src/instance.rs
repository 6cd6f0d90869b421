//! One FMU instance: the FMI 2.0 Co-Simulation state machine over a [`Model`], in safe Rust.
//! The exports translate C arguments into these calls; every refusal and every model error is
//! logged here, prefixed with the call's name.

use crate::{Causality, Error, Kind, Model, Phase, Status, Variability, Variable, state_format};
use std::ffi::CString;

/// Log categories (both FMUs' modelDescription.xml declare these), in their order.
pub const CATEGORIES: [&str; 5] = [
    "logStatusError",
    "logStatusWarning",
    "logStatusDiscard",
    "logEvents",
    "logAll",
];

/// Where log messages go: (status, category, message).
pub type LogSink = Box<dyn FnMut(Status, &str, &str)>;

/// Sends a message to the importer's logger if its category is switched on (or logAll is).
fn emit(log: &mut LogSink, enabled: &[bool], status: Status, category: &str, msg: &str) {
    let i = CATEGORIES.iter().position(|c| *c == category).unwrap_or(4);
    if enabled[i] || enabled[4] {
        log(status, category, msg);
    }
}

/// The FMI calls whose phase the layer checks.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[allow(missing_docs)] // the variants are the FMI functions of the same name
pub enum Call {
    SetDebugLogging,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetFMUstate,
    SetFMUstate,
    DeSerializeFMUstate,
    DoStep,
}

const INSTANTIATED: u8 = 1 << Phase::Instantiated as u8;
const INITIALIZATION: u8 = 1 << Phase::Initialization as u8;
const STEP_COMPLETE: u8 = 1 << Phase::StepComplete as u8;
const STEP_FAILED: u8 = 1 << Phase::StepFailed as u8;
const TERMINATED: u8 = 1 << Phase::Terminated as u8;
const ERROR: u8 = 1 << Phase::Error as u8;
const ANY: u8 = INSTANTIATED | INITIALIZATION | STEP_COMPLETE | STEP_FAILED | TERMINATED | ERROR;

impl Call {
    /// The phases in which the call is allowed: the state machine, as one table (the FMI 2.0
    /// Co-Simulation table, the Reference FMUs' `MASK_fmi2…`). Which variable may be set in
    /// which phase is the variable's causality and variability ([`Instance::set_numbers`]).
    /// Two entries allow more than the standard: strings may be read right after
    /// instantiation, and values set after a Discard, before the importer restores a state.
    /// The calls that only read or free (fmi2GetTypesPlatform, fmi2GetVersion,
    /// fmi2FreeFMUstate, fmi2SerializedFMUstateSize, fmi2SerializeFMUstate,
    /// fmi2Get*Status) are allowed in every phase and not listed.
    pub const fn mask(self) -> u8 {
        match self {
            Call::SetDebugLogging | Call::Reset => ANY,
            Call::SetFMUstate | Call::DeSerializeFMUstate | Call::GetString => ANY,
            Call::SetupExperiment | Call::EnterInitializationMode => INSTANTIATED,
            Call::ExitInitializationMode => INITIALIZATION,
            Call::Terminate => STEP_COMPLETE | STEP_FAILED,
            Call::GetReal | Call::GetInteger | Call::GetBoolean => {
                INITIALIZATION | STEP_COMPLETE | STEP_FAILED | TERMINATED | ERROR
            }
            Call::SetReal | Call::SetInteger | Call::SetBoolean | Call::SetString => {
                INSTANTIATED | INITIALIZATION | STEP_COMPLETE | STEP_FAILED
            }
            Call::GetFMUstate => ANY & !ERROR,
            Call::DoStep => STEP_COMPLETE,
        }
    }

    /// Whether the call is allowed in `phase`.
    pub const fn allowed(self, phase: Phase) -> bool {
        self.mask() & (1 << phase as u8) != 0
    }

    /// The C function's name.
    pub fn name(self) -> String {
        format!("fmi2{self:?}")
    }
}

/// A saved FMU state: the layer's phase and times, and the model's state. An unknown field
/// anywhere is refused, so a layout change that forgot the format version is not misread.
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
#[serde(
    bound = "S: serde::Serialize + serde::de::DeserializeOwned",
    deny_unknown_fields
)]
pub struct FmuState<S> {
    phase: Phase,
    time: f64,
    last_successful: f64,
    model: S,
    /// The serialized form, made at the first fmi2SerializedFMUstateSize or
    /// fmi2SerializeFMUstate and shared by both (a state object does not change after
    /// fmi2GetFMUstate fills it).
    #[serde(skip)]
    serialized: std::cell::OnceCell<Vec<u8>>,
}

/// Two states are equal when what they hold is, serialized or not.
impl<S: PartialEq> PartialEq for FmuState<S> {
    fn eq(&self, o: &Self) -> bool {
        (self.phase, self.time, self.last_successful) == (o.phase, o.time, o.last_successful)
            && self.model == o.model
    }
}

/// One instance of model `M`.
pub struct Instance<M: Model> {
    /// The instance name given to fmi2Instantiate.
    pub name: String,
    log: LogSink,
    enabled: [bool; CATEGORIES.len()],
    /// The state machine's phase.
    pub phase: Phase,
    start_time: f64,
    time: f64,
    last_successful: f64,
    /// The strings of the last fmi2GetString, alive until the next call.
    strings: Vec<CString>,
    /// The model.
    pub model: M,
}

impl<M: Model> Instance<M> {
    /// fmi2Instantiate, after the C strings are read: checks the GUID and the resource
    /// location and builds the model; a refusal is logged and returned.
    pub fn new(
        name: &str,
        guid: &str,
        resource_location: Option<&str>,
        logging_on: bool,
        mut log: LogSink,
    ) -> Result<Instance<M>, String> {
        let made = (|| {
            if guid != M::GUID {
                return Err(format!("GUID {guid} does not match this FMU's {}", M::GUID));
            }
            let resources = resource_location
                .filter(|s| !s.is_empty())
                .map(crate::resource_path)
                .transpose()?;
            let model = M::instantiate(resources.as_deref()).map_err(|e| e.message)?;
            Ok((model, resources))
        })();
        let (model, resources) = match made {
            Ok(m) => m,
            Err(e) => {
                let msg = format!("fmi2Instantiate: {e}");
                log(Status::Error, "logStatusError", &msg);
                return Err(msg);
            }
        };
        let mut enabled = [logging_on; CATEGORIES.len()];
        enabled[0] = true;
        let mut inst = Instance {
            name: name.to_string(),
            log,
            enabled,
            phase: Phase::Instantiated,
            start_time: 0.0,
            time: 0.0,
            last_successful: 0.0,
            strings: Vec::new(),
            model,
        };
        inst.event(&format!("instantiated; resources {resources:?}"));
        Ok(inst)
    }

    fn log(&mut self, status: Status, category: &str, msg: &str) {
        emit(&mut self.log, &self.enabled, status, category, msg);
    }

    /// The model, and where its progress messages go (category logEvents) while it works.
    fn model_and_progress(&mut self) -> (&mut M, impl FnMut(&str) + '_) {
        let (log, enabled) = (&mut self.log, &self.enabled);
        let progress = move |msg: &str| emit(log, enabled, Status::Ok, "logEvents", msg);
        (&mut self.model, progress)
    }

    /// Logs an error (category logStatusError) and returns fmi2Error.
    pub fn error(&mut self, msg: &str) -> Status {
        self.log(Status::Error, "logStatusError", msg);
        Status::Error
    }

    fn event(&mut self, msg: &str) {
        self.log(Status::Ok, "logEvents", msg);
    }

    /// Logs a model error prefixed with the call, in its status's category; returns its status.
    fn report(&mut self, call: Call, e: Error) -> Status {
        let category = match e.status {
            Status::Discard => "logStatusDiscard",
            Status::Warning => "logStatusWarning",
            _ => "logStatusError",
        };
        self.log(
            e.status,
            category,
            &format!("{}: {}", call.name(), e.message),
        );
        e.status
    }

    /// Runs `f` if `call` is allowed in the current phase; logs any refusal or error.
    fn run(&mut self, call: Call, f: impl FnOnce(&mut Self) -> Result<(), Error>) -> Status {
        match self.check(call).and_then(|()| f(self)) {
            Ok(()) => Status::Ok,
            Err(e) => self.report(call, e),
        }
    }

    fn check(&self, call: Call) -> Result<(), Error> {
        if call.allowed(self.phase) {
            Ok(())
        } else {
            Err(Error::new(format!("not allowed in {}", self.phase)))
        }
    }

    /// fmi2SetDebugLogging: no categories switches all (errors stay on unless
    /// logStatusError is switched off by name).
    pub fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> Status {
        self.run(Call::SetDebugLogging, |inst| {
            if categories.is_empty() {
                inst.enabled = [on; CATEGORIES.len()];
                inst.enabled[0] = true;
            }
            for c in categories {
                match CATEGORIES.iter().position(|k| k == c) {
                    Some(i) => inst.enabled[i] = on,
                    None => return Err(Error::new(format!("unknown category {c}"))),
                }
            }
            Ok(())
        })
    }

    /// fmi2SetupExperiment: the start time (the tolerance is noted, not used).
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Status {
        self.run(Call::SetupExperiment, |inst| {
            if !start.is_finite() {
                return Err(Error::new(format!(
                    "invalid start time {start} s: it must be finite"
                )));
            }
            if let Some(t) = stop.filter(|t| !t.is_finite() || *t < start) {
                return Err(Error::new(format!(
                    "invalid stop time {t} s: it must be finite and not before the start time \
                     {start} s"
                )));
            }
            if let Some(tol) = tolerance {
                inst.event(&format!(
                    "tolerance {tol} noted and not used: the model's own tolerances apply"
                ));
            }
            inst.start_time = start;
            inst.time = start;
            inst.last_successful = start;
            Ok(())
        })
    }

    /// fmi2EnterInitializationMode.
    pub fn enter_initialization(&mut self) -> Status {
        self.run(Call::EnterInitializationMode, |inst| {
            inst.phase = Phase::Initialization;
            Ok(())
        })
    }

    /// fmi2ExitInitializationMode: the model's start state.
    pub fn exit_initialization(&mut self) -> Status {
        self.run(Call::ExitInitializationMode, |inst| {
            {
                let (model, mut progress) = inst.model_and_progress();
                model.initialize(&mut progress)?;
            }
            inst.phase = Phase::StepComplete;
            inst.event("initialized");
            Ok(())
        })
    }

    /// fmi2Terminate.
    pub fn terminate(&mut self) -> Status {
        self.run(Call::Terminate, |inst| {
            inst.phase = Phase::Terminated;
            inst.model.terminate()
        })
    }

    /// fmi2Reset: the model at its start values, the time at the start time.
    pub fn reset(&mut self) -> Status {
        self.run(Call::Reset, |inst| {
            inst.phase = Phase::Instantiated;
            inst.model.reset();
            inst.time = inst.start_time;
            inst.last_successful = inst.start_time;
            Ok(())
        })
    }

    /// The variable with value reference `r`, checked against the call's kind.
    fn lookup(r: u32, kind: Kind) -> Result<&'static Variable, Error> {
        match M::VARIABLES.iter().find(|v| v.vr == r) {
            Some(v) if v.kind == kind => Ok(v),
            Some(v) => Err(Error::new(format!(
                "value reference {r} is {} of type {}, not {kind}",
                v.name, v.kind
            ))),
            None => Err(Error::new(format!("unknown value reference {r}"))),
        }
    }

    /// Whether a variable may be set in the current phase.
    fn settable(&self, v: &Variable) -> Result<(), Error> {
        match (v.causality, v.variability, self.phase) {
            (Causality::Input, _, _) | (Causality::Parameter, Variability::Tunable, _) => Ok(()),
            (
                Causality::Parameter,
                Variability::Fixed,
                Phase::Instantiated | Phase::Initialization,
            ) => Ok(()),
            (Causality::Parameter, _, p) => Err(Error::new(format!(
                "{} is a fixed parameter: set it before fmi2ExitInitializationMode, not in {p}",
                v.name
            ))),
            (Causality::Output, _, _) => Err(Error::new(format!(
                "{} is an output and cannot be set",
                v.name
            ))),
            (c, _, _) => Err(Error::new(format!("{} ({c}) cannot be set", v.name))),
        }
    }

    /// fmi2GetReal, fmi2GetInteger and fmi2GetBoolean, with every value as f64 (booleans 1/0).
    pub fn get_numbers(
        &mut self,
        call: Call,
        kind: Kind,
        vrs: &[u32],
        values: &mut [f64],
    ) -> Status {
        self.run(call, |inst| {
            for (&r, out) in vrs.iter().zip(values.iter_mut()) {
                let v = Self::lookup(r, kind)?;
                if v.causality == Causality::Output && inst.phase == Phase::Initialization {
                    let (model, mut progress) = inst.model_and_progress();
                    model.calculate_values(&mut progress)?;
                }
                *out = inst.model.number(v)?;
            }
            Ok(())
        })
    }

    /// fmi2SetReal, fmi2SetInteger and fmi2SetBoolean, with every value as f64 (booleans 1/0).
    /// All values are checked before any is applied, so a refused call changes nothing.
    pub fn set_numbers(&mut self, call: Call, kind: Kind, vrs: &[u32], values: &[f64]) -> Status {
        self.run(call, |inst| {
            let mut checked = Vec::with_capacity(vrs.len());
            for (&r, &x) in vrs.iter().zip(values) {
                let v = Self::lookup(r, kind)?;
                inst.settable(v)?;
                if !x.is_finite() {
                    return Err(Error::new(format!(
                        "{} = {x} is not a finite number",
                        v.name
                    )));
                }
                if x < v.min || x > v.max {
                    return Err(Error::new(format!(
                        "{} = {x} is outside [{}, {}]{}",
                        v.name,
                        v.min,
                        v.max,
                        inst.model.range_note(v, x)
                    )));
                }
                checked.push((v, x));
            }
            for (v, x) in checked {
                inst.model.set_number(v, x, inst.phase)?;
            }
            Ok(())
        })
    }

    /// fmi2GetString: pointers into strings the instance keeps until its next fmi2GetString.
    pub fn get_strings(&mut self, vrs: &[u32]) -> Result<Vec<*const std::ffi::c_char>, Status> {
        let mut texts = Vec::with_capacity(vrs.len());
        let status = self.run(Call::GetString, |inst| {
            for &r in vrs {
                let v = Self::lookup(r, Kind::String)?;
                texts.push(inst.model.string(v)?);
            }
            Ok(())
        });
        if status != Status::Ok {
            return Err(status);
        }
        self.strings = texts
            .into_iter()
            .map(|t| CString::new(t.replace('\0', " ")).unwrap_or_default())
            .collect();
        Ok(self.strings.iter().map(|s| s.as_ptr()).collect())
    }

    /// fmi2SetString; a NULL string (None) is refused.
    pub fn set_strings(&mut self, vrs: &[u32], values: &[Option<String>]) -> Status {
        self.run(Call::SetString, |inst| {
            for (&r, x) in vrs.iter().zip(values) {
                let v = Self::lookup(r, Kind::String)?;
                inst.settable(v)?;
                let text = x.as_deref().ok_or_else(|| Error::new("NULL string"))?;
                inst.model.set_string(v, text)?;
            }
            Ok(())
        })
    }

    /// fmi2DoStep: `t` must be the instance's time (within 1e-9 relative), `h` positive. A
    /// Discard from the model puts the instance in StepFailed with its state at `t`.
    pub fn do_step(&mut self, t: f64, h: f64) -> Status {
        self.run(Call::DoStep, |inst| {
            if !h.is_finite() || h <= 0.0 {
                return Err(Error::new(format!(
                    "communication step {h} must be positive"
                )));
            }
            let tol = 1e-9 * inst.time.abs().max(1.0);
            if !t.is_finite() || (t - inst.time).abs() > tol {
                return Err(Error::new(format!(
                    "communication point {t} does not match the FMU time {}",
                    inst.time
                )));
            }
            match inst.model.do_step(t, h) {
                Ok(()) => {
                    inst.time = t + h;
                    inst.last_successful = inst.time;
                    Ok(())
                }
                Err(e) => {
                    if e.status == Status::Discard {
                        inst.phase = Phase::StepFailed;
                        inst.last_successful = inst.time;
                    }
                    Err(e)
                }
            }
        })
    }

    /// fmi2GetRealStatus(fmi2LastSuccessfulTime).
    pub fn last_successful_time(&self) -> f64 {
        self.last_successful
    }

    /// fmi2GetFMUstate.
    pub fn get_state(&mut self) -> Result<FmuState<M::State>, Status> {
        if let Err(e) = self.check(Call::GetFMUstate) {
            return Err(self.report(Call::GetFMUstate, e));
        }
        Ok(FmuState {
            phase: self.phase,
            time: self.time,
            last_successful: self.last_successful,
            model: self.model.save(),
            serialized: Default::default(),
        })
    }

    /// fmi2SetFMUstate: the model's state first; a refusal changes nothing of the layer's.
    pub fn set_state(&mut self, s: &FmuState<M::State>) -> Status {
        self.run(Call::SetFMUstate, |inst| {
            inst.model.restore(&s.model)?;
            inst.phase = s.phase;
            inst.time = s.time;
            inst.last_successful = s.last_successful;
            Ok(())
        })
    }

    /// The serialized form: the header of [`state_format`] (magic, format version, this FMU's
    /// GUID, payload length and CRC-32), then the state as JSON (floats round-trip exactly;
    /// the large arrays packed as binary). Made once per state object.
    pub fn serialize(state: &FmuState<M::State>) -> &[u8] {
        state.serialized.get_or_init(|| {
            state_format::encode(M::GUID, |out| {
                serde_json::to_writer(out, state).expect("FMU state serializes")
            })
        })
    }

    /// A state from its serialized form. Refused (fmi2Error, a message saying what did not
    /// match) unless header and checksum are this FMU's and the payload parses; the instance is
    /// left as it was.
    pub fn deserialize(&mut self, bytes: &[u8]) -> Result<FmuState<M::State>, Status> {
        let parsed = self
            .check(Call::DeSerializeFMUstate)
            .and_then(|()| {
                state_format::decode(M::NAME, M::GUID, bytes).map_err(|e| Error::new(e.to_string()))
            })
            .and_then(|payload| {
                serde_json::from_slice(payload)
                    .map_err(|e| Error::new(format!("the payload does not parse as a state: {e}")))
            });
        parsed.map_err(|e| self.report(Call::DeSerializeFMUstate, e))
    }

    /// Marks the instance failed after an internal error (a caught panic).
    pub fn fail(&mut self, msg: &str) -> Status {
        self.phase = Phase::Error;
        self.error(msg)
    }
}
