//! One FMU instance: the FMI 2.0 Co-Simulation state machine over a simulation, in safe Rust.
//! The exports translate C arguments into these calls.

use super::{Causality, Kind, VARIABLES, Variability, state_format, variable, vr};
use crate::config::{BitLawKind, Scenario};
use crate::simulation::{Inputs, Outputs, Probe, SavedState, Simulation};
use std::ffi::CString;
use std::path::{Path, PathBuf};

/// fmi2Status, in Rust.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Status {
    Ok,
    Warning,
    Discard,
    Error,
    Fatal,
}

/// The states of the FMI 2.0 Co-Simulation state machine.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Phase {
    Instantiated,
    Initialization,
    StepComplete,
    /// The last fmi2DoStep returned fmi2Discard.
    StepFailed,
    Terminated,
    Error,
}

/// Every phase: for the calls allowed at any time after fmi2Instantiate.
const EVERY_PHASE: &[Phase] = &[
    Phase::Instantiated,
    Phase::Initialization,
    Phase::StepComplete,
    Phase::StepFailed,
    Phase::Terminated,
    Phase::Error,
];

/// Log categories of modelDescription.xml, in its order.
pub const CATEGORIES: [&str; 5] = [
    "logStatusError",
    "logStatusWarning",
    "logStatusDiscard",
    "logEvents",
    "logAll",
];

/// Where log messages go: (status, category, message).
pub type LogSink = Box<dyn FnMut(Status, &str, &str)>;

/// A saved FMU state: the instance's own fields and the run.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct FmuState {
    phase: Phase,
    time: f64,
    last_successful: f64,
    inputs: Inputs,
    config_file: String,
    overrides: Vec<Option<f64>>,
    bit_law: Option<BitLawKind>,
    run: Option<SavedState>,
}

/// One instance.
pub struct Instance {
    pub name: String,
    log: LogSink,
    enabled: [bool; CATEGORIES.len()],
    pub phase: Phase,
    resources: Option<PathBuf>,
    /// The scenario from the resources (or the embedded default).
    base: Scenario,
    /// The scenario read from `config_file`, if one is set.
    file: Option<Scenario>,
    config_file: String,
    /// Parameter values set by the importer, by index in [`VARIABLES`] (integers and booleans
    /// as f64).
    overrides: Vec<Option<f64>>,
    /// The bit law set by the importer.
    bit_law: Option<BitLawKind>,
    inputs: Inputs,
    sim: Option<Simulation>,
    outputs: Outputs,
    /// Sensors at sensor_depth_1..4 and their last velocities (axial, N1, N2, spin).
    probes: [Option<Probe>; 4],
    sensors: [[f64; 4]; 4],
    profile_file: String,
    start_time: f64,
    time: f64,
    last_successful: f64,
    strings: Vec<CString>,
}

impl Instance {
    /// fmi2Instantiate, after the C strings are read.
    pub fn new(
        name: &str,
        guid: &str,
        resource_location: Option<&str>,
        logging_on: bool,
        mut log: LogSink,
    ) -> Result<Instance, String> {
        let fail = |log: &mut LogSink, msg: String| {
            log(Status::Error, "logStatusError", &msg);
            Err(msg)
        };
        if guid != super::GUID {
            return fail(
                &mut log,
                format!(
                    "fmi2Instantiate: GUID {guid} does not match this FMU's {}",
                    super::GUID
                ),
            );
        }
        let resources = match resource_location.filter(|s| !s.is_empty()) {
            Some(uri) => match resource_path(uri) {
                Ok(p) => Some(p),
                Err(e) => return fail(&mut log, format!("fmi2Instantiate: {e}")),
            },
            None => None,
        };
        let default_file = resources.as_ref().map(|r| r.join("default_scenario.json"));
        let base = match default_file.as_ref().filter(|f| f.exists()) {
            Some(f) => match Scenario::from_file(f) {
                Ok(s) => s,
                Err(e) => return fail(&mut log, format!("fmi2Instantiate: {e}")),
            },
            None => Scenario::paper(),
        };
        let mut enabled = [logging_on; CATEGORIES.len()];
        enabled[0] = true;
        let mut inst = Instance {
            name: name.to_string(),
            log,
            enabled,
            phase: Phase::Instantiated,
            resources,
            base,
            file: None,
            config_file: String::new(),
            overrides: vec![None; VARIABLES.len()],
            bit_law: None,
            inputs: Inputs::default(),
            sim: None,
            outputs: Outputs::default(),
            probes: [None; 4],
            sensors: [[0.0; 4]; 4],
            profile_file: String::new(),
            start_time: 0.0,
            time: 0.0,
            last_successful: 0.0,
            strings: Vec::new(),
        };
        inst.reset_inputs();
        inst.event(&format!("instantiated; resources {:?}", inst.resources));
        Ok(inst)
    }

    fn reset_inputs(&mut self) {
        self.inputs = Inputs {
            top_drive_speed: start(vr::TOP_DRIVE_SPEED),
            wob_setpoint: start(vr::WOB_SETPOINT),
            block_velocity: start(vr::BLOCK_VELOCITY),
        };
    }

    fn log(&mut self, status: Status, category: &str, msg: &str) {
        let i = CATEGORIES.iter().position(|c| *c == category).unwrap_or(4);
        if self.enabled[i] || self.enabled[4] {
            (self.log)(status, category, msg);
        }
    }

    /// Logs an error and returns fmi2Error.
    pub fn error(&mut self, msg: &str) -> Status {
        self.log(Status::Error, "logStatusError", msg);
        Status::Error
    }

    fn event(&mut self, msg: &str) {
        self.log(Status::Ok, "logEvents", msg);
    }

    /// Checks the phase for a call; logs and returns Error if not allowed.
    fn allow(&mut self, call: &str, phases: &[Phase]) -> Result<(), Status> {
        if phases.contains(&self.phase) {
            Ok(())
        } else {
            Err(self.error(&format!("{call}: not allowed in state {:?}", self.phase)))
        }
    }

    pub fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> Status {
        if categories.is_empty() {
            // Errors stay on unless logStatusError is switched off by name.
            self.enabled = [on; CATEGORIES.len()];
            self.enabled[0] = true;
            return Status::Ok;
        }
        for c in categories {
            match CATEGORIES.iter().position(|k| k == c) {
                Some(i) => self.enabled[i] = on,
                None => return self.error(&format!("fmi2SetDebugLogging: unknown category {c}")),
            }
        }
        Status::Ok
    }

    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Status {
        if let Err(s) = self.allow("fmi2SetupExperiment", &[Phase::Instantiated]) {
            return s;
        }
        if !start.is_finite() || stop.is_some_and(|t| !t.is_finite() || t < start) {
            return self.error(&format!(
                "fmi2SetupExperiment: invalid start time {start} or stop time {stop:?}"
            ));
        }
        if let Some(tol) = tolerance {
            self.event(&format!(
                "tolerance {tol} noted; the Newton tolerance is the scenario's"
            ));
        }
        self.start_time = start;
        self.time = start;
        self.last_successful = start;
        Status::Ok
    }

    pub fn enter_initialization(&mut self) -> Status {
        if let Err(s) = self.allow("fmi2EnterInitializationMode", &[Phase::Instantiated]) {
            return s;
        }
        self.phase = Phase::Initialization;
        Status::Ok
    }

    /// Reads the scenario named by `config_file` (relative paths: the working directory, then
    /// the resources); an empty name is the resources' default.
    fn load_config(&mut self, name: &str) -> Result<(), String> {
        if name.is_empty() {
            self.file = None;
        } else {
            let given = Path::new(name);
            let path = if given.is_absolute() || given.exists() {
                given.to_path_buf()
            } else if let Some(r) = self.resources.as_ref().filter(|r| r.join(given).exists()) {
                r.join(given)
            } else {
                return Err(format!("config_file {name}: no such file"));
            };
            let sc = Scenario::from_file(&path).map_err(|e| format!("config_file: {e}"))?;
            self.file = Some(sc);
        }
        self.config_file = name.to_string();
        Ok(())
    }

    /// The scenario in effect: config_file's (or the resources' default) with the parameters set.
    fn scenario(&self) -> Result<Scenario, String> {
        let mut sc = self.file.as_ref().unwrap_or(&self.base).clone();
        for (v, value) in VARIABLES.iter().zip(&self.overrides) {
            if let Some(x) = *value {
                set_parameter(&mut sc, v.vr, x);
            }
        }
        if let Some(law) = self.bit_law {
            sc.bit.law = law;
        }
        sc.validate().map_err(|e| e.0)?;
        Ok(sc)
    }

    /// Builds the run (steady-drilling equilibrium) if it is not there yet.
    fn initialize(&mut self) -> Status {
        if self.sim.is_some() {
            return Status::Ok;
        }
        let sc = match self.scenario() {
            Ok(sc) => sc,
            Err(e) => return self.error(&format!("initialization: {e}")),
        };
        match Simulation::from_scenario(&sc, &self.inputs) {
            Ok(sim) => {
                for (k, depth) in SENSOR_DEPTHS.iter().enumerate() {
                    let md = self.overrides[index(*depth)].unwrap_or(start(*depth));
                    self.probes[k] = sim.probe(md);
                }
                self.sim = Some(sim);
                self.refresh_outputs();
                self.event("initialized in steady drilling");
                Status::Ok
            }
            Err(e) => self.error(&format!("initialization: {e}")),
        }
    }

    /// Outputs and sensor readings from the simulation's state.
    fn refresh_outputs(&mut self) {
        let Some(sim) = self.sim.as_ref() else { return };
        self.outputs = sim.outputs();
        for (value, probe) in self.sensors.iter_mut().zip(&self.probes) {
            *value = probe
                .as_ref()
                .map_or([f64::NAN; 4], |p| sim.probe_velocities(p));
        }
    }

    pub fn exit_initialization(&mut self) -> Status {
        if let Err(s) = self.allow("fmi2ExitInitializationMode", &[Phase::Initialization]) {
            return s;
        }
        let s = self.initialize();
        if s == Status::Ok {
            self.phase = Phase::StepComplete;
        }
        s
    }

    pub fn terminate(&mut self) -> Status {
        if let Err(s) = self.allow(
            "fmi2Terminate",
            &[
                Phase::StepComplete,
                Phase::StepFailed,
                Phase::Initialization,
            ],
        ) {
            return s;
        }
        self.phase = Phase::Terminated;
        if !self.profile_file.is_empty()
            && let Err(e) = self.write_profile()
        {
            let msg = format!("fmi2Terminate: profile_file {}: {e}", self.profile_file);
            return self.error(&msg);
        }
        Status::Ok
    }

    /// The contact profile along the string: per contact point, its md and maxima over the run.
    fn write_profile(&self) -> std::io::Result<()> {
        use std::io::Write;
        let mut out = std::io::BufWriter::new(std::fs::File::create(&self.profile_file)?);
        writeln!(
            out,
            "md,max_contact_force,max_friction_force,max_penetration"
        )?;
        if let Some(c) = self.sim.as_ref().and_then(|s| s.model.contact.as_ref()) {
            for (md, m) in c.maxima() {
                writeln!(out, "{md},{},{},{}", m[0], m[1], m[2])?;
            }
        }
        out.flush()
    }

    pub fn reset(&mut self) -> Status {
        self.phase = Phase::Instantiated;
        self.sim = None;
        self.config_file.clear();
        self.file = None;
        self.profile_file.clear();
        self.overrides.iter_mut().for_each(|o| *o = None);
        self.bit_law = None;
        self.reset_inputs();
        self.outputs = Outputs::default();
        self.time = self.start_time;
        self.last_successful = self.start_time;
        Status::Ok
    }

    /// Checks a value reference's variable against the expected kind.
    fn lookup(
        &mut self,
        call: &str,
        r: u32,
        kind: Kind,
    ) -> Result<&'static super::Variable, Status> {
        match variable(r) {
            Some(v) if v.kind == kind => Ok(v),
            Some(v) => Err(self.error(&format!(
                "{call}: value reference {r} is {} of type {:?}, not {kind:?}",
                v.name, v.kind
            ))),
            None => Err(self.error(&format!("{call}: unknown value reference {r}"))),
        }
    }

    /// fmi2GetReal, fmi2GetInteger and fmi2GetBoolean, with every value as f64 (booleans 1/0).
    pub fn get_numbers(
        &mut self,
        call: &str,
        kind: Kind,
        vrs: &[u32],
        values: &mut [f64],
    ) -> Status {
        if let Err(s) = self.allow(
            call,
            &[
                Phase::Initialization,
                Phase::StepComplete,
                Phase::StepFailed,
                Phase::Terminated,
                Phase::Error,
            ],
        ) {
            return s;
        }
        for (&r, out) in vrs.iter().zip(values.iter_mut()) {
            let v = match self.lookup(call, r, kind) {
                Ok(v) => v,
                Err(s) => return s,
            };
            *out = match v.causality {
                Causality::Input => match r {
                    vr::TOP_DRIVE_SPEED => self.inputs.top_drive_speed,
                    vr::WOB_SETPOINT => self.inputs.wob_setpoint,
                    _ => self.inputs.block_velocity,
                },
                Causality::Output => {
                    if self.phase == Phase::Initialization {
                        let s = self.initialize();
                        if s != Status::Ok {
                            return s;
                        }
                    }
                    output(&self.outputs, &self.sensors, r)
                }
                _ => match self.overrides[index(r)] {
                    Some(x) => x,
                    None => match self.scenario() {
                        Ok(mut sc) => parameter_value(&mut sc, r).unwrap_or(v.start),
                        Err(e) => return self.error(&format!("{call}: {e}")),
                    },
                },
            };
        }
        Status::Ok
    }

    /// fmi2SetReal, fmi2SetInteger and fmi2SetBoolean, with every value as f64 (booleans 1/0).
    pub fn set_numbers(&mut self, call: &str, kind: Kind, vrs: &[u32], values: &[f64]) -> Status {
        if let Err(s) = self.allow(
            call,
            &[
                Phase::Instantiated,
                Phase::Initialization,
                Phase::StepComplete,
                Phase::StepFailed,
            ],
        ) {
            return s;
        }
        // Check everything first, so that a rejected call changes nothing.
        for (&r, &x) in vrs.iter().zip(values) {
            let v = match self.lookup(call, r, kind) {
                Ok(v) => v,
                Err(s) => return s,
            };
            if let Err(msg) = self.settable(v) {
                return self.error(&format!("{call}: {msg}"));
            }
            if !x.is_finite() {
                return self.error(&format!("{call}: {} = {x} is not a finite number", v.name));
            }
            if x < v.min || x > v.max {
                return self.error(&format!(
                    "{call}: {} = {x} is outside [{}, {}]{}",
                    v.name,
                    v.min,
                    v.max,
                    if v.causality == Causality::Input && x < 0.0 {
                        " (the model keeps the bit on bottom and turning forwards)"
                    } else {
                        ""
                    }
                ));
            }
        }
        for (&r, &x) in vrs.iter().zip(values) {
            match r {
                vr::TOP_DRIVE_SPEED => self.inputs.top_drive_speed = x,
                vr::WOB_SETPOINT => self.inputs.wob_setpoint = x,
                vr::BLOCK_VELOCITY => self.inputs.block_velocity = x,
                _ => {
                    self.overrides[index(r)] = Some(x);
                    self.sim = None;
                }
            }
        }
        if let Some(sim) = self
            .sim
            .as_mut()
            .filter(|_| self.phase != Phase::Initialization)
        {
            sim.model.set_inputs(&self.inputs);
        } else if self.phase == Phase::Initialization {
            // Inputs change the steady start: build it again when asked.
            self.sim = None;
        }
        Status::Ok
    }

    /// Whether a variable may be set in the current phase.
    fn settable(&self, v: &super::Variable) -> Result<(), String> {
        match (v.causality, v.variability, self.phase) {
            (Causality::Input, _, _) => Ok(()),
            (
                Causality::Parameter,
                Variability::Fixed,
                Phase::Instantiated | Phase::Initialization,
            ) => Ok(()),
            (Causality::Parameter, _, p) => Err(format!(
                "{} is a fixed parameter: set it before fmi2ExitInitializationMode, not in {p:?}",
                v.name
            )),
            _ => Err(format!("{} is an output and cannot be set", v.name)),
        }
    }

    pub fn get_string(&mut self, vrs: &[u32]) -> Result<Vec<*const std::ffi::c_char>, Status> {
        self.allow("fmi2GetString", EVERY_PHASE)?;
        self.strings.clear();
        for &r in vrs {
            self.lookup("fmi2GetString", r, Kind::String)?;
            let text = match r {
                vr::PROFILE_FILE => self.profile_file.clone(),
                vr::BIT_LAW => {
                    let given = self.file.as_ref().unwrap_or(&self.base).bit.law;
                    self.bit_law.unwrap_or(given).name().to_string()
                }
                _ => self.config_file.clone(),
            };
            self.strings.push(CString::new(text).unwrap_or_default());
        }
        Ok(self.strings.iter().map(|s| s.as_ptr()).collect())
    }

    pub fn set_string(&mut self, vrs: &[u32], values: &[Option<String>]) -> Status {
        if let Err(s) = self.allow(
            "fmi2SetString",
            &[Phase::Instantiated, Phase::Initialization],
        ) {
            return s;
        }
        for (&r, x) in vrs.iter().zip(values) {
            if let Err(s) = self.lookup("fmi2SetString", r, Kind::String) {
                return s;
            }
            let Some(text) = x else {
                return self.error("fmi2SetString: NULL string");
            };
            if r == vr::PROFILE_FILE {
                self.profile_file = text.clone();
                continue;
            }
            if r == vr::BIT_LAW {
                match BitLawKind::parse(text) {
                    Ok(law) => self.bit_law = Some(law),
                    Err(e) => return self.error(&format!("fmi2SetString: {e}")),
                }
                self.sim = None;
                continue;
            }
            // Read it now, so that a missing or invalid file is reported at this call.
            if let Err(e) = self
                .load_config(text)
                .and_then(|()| self.scenario().map(drop))
            {
                let _ = self.load_config("");
                return self.error(&format!("fmi2SetString: {e}"));
            }
            self.sim = None;
        }
        Status::Ok
    }

    pub fn do_step(&mut self, t: f64, h: f64) -> Status {
        if let Err(s) = self.allow("fmi2DoStep", &[Phase::StepComplete]) {
            return s;
        }
        if !h.is_finite() || h <= 0.0 {
            return self.error(&format!(
                "fmi2DoStep: communication step {h} must be positive"
            ));
        }
        let tol = 1e-9 * self.time.abs().max(1.0);
        if !t.is_finite() || (t - self.time).abs() > tol {
            return self.error(&format!(
                "fmi2DoStep: communication point {t} does not match the FMU time {}",
                self.time
            ));
        }
        let Some(sim) = self.sim.as_mut() else {
            return self.error("fmi2DoStep: no simulation (initialization failed)");
        };
        sim.model.set_inputs(&self.inputs);
        match sim.step(h) {
            Ok(()) => {
                self.time = t + h;
                self.last_successful = self.time;
                self.refresh_outputs();
                Status::Ok
            }
            Err(e) => {
                self.phase = Phase::StepFailed;
                self.last_successful = self.time;
                let msg = format!(
                    "fmi2DoStep: step from {t} s by {h} s failed ({e}); the state at {} s is kept",
                    self.time
                );
                self.log(Status::Discard, "logStatusDiscard", &msg);
                Status::Discard
            }
        }
    }

    pub fn last_successful_time(&self) -> f64 {
        self.last_successful
    }

    pub fn get_state(&mut self) -> Result<FmuState, Status> {
        self.allow(
            "fmi2GetFMUstate",
            &[
                Phase::Instantiated,
                Phase::Initialization,
                Phase::StepComplete,
                Phase::StepFailed,
                Phase::Terminated,
            ],
        )?;
        Ok(FmuState {
            phase: self.phase,
            time: self.time,
            last_successful: self.last_successful,
            inputs: self.inputs,
            config_file: self.config_file.clone(),
            overrides: self.overrides.clone(),
            bit_law: self.bit_law,
            run: self.sim.as_ref().map(Simulation::save),
        })
    }

    pub fn set_state(&mut self, s: &FmuState) -> Status {
        if let Err(st) = self.allow("fmi2SetFMUstate", EVERY_PHASE) {
            return st;
        }
        if s.overrides.len() != self.overrides.len() {
            return self.error("fmi2SetFMUstate: the state is of another FMU version");
        }
        let rebuild = self.config_file != s.config_file
            || self.overrides != s.overrides
            || self.bit_law != s.bit_law;
        if self.config_file != s.config_file
            && let Err(e) = self.load_config(&s.config_file)
        {
            return self.error(&format!("fmi2SetFMUstate: {e}"));
        }
        self.overrides = s.overrides.clone();
        self.bit_law = s.bit_law;
        self.inputs = s.inputs;
        if rebuild {
            self.sim = None;
        }
        if let Some(run) = &s.run {
            if self.sim.is_none() {
                let st = self.initialize();
                if st != Status::Ok {
                    return st;
                }
            }
            if let Some(Err(e)) = self.sim.as_mut().map(|sim| sim.restore(run)) {
                return self.error(&format!("fmi2SetFMUstate: {e}"));
            }
            self.refresh_outputs();
        } else {
            self.sim = None;
        }
        self.phase = s.phase;
        self.time = s.time;
        self.last_successful = s.last_successful;
        Status::Ok
    }

    /// The serialized form: the header of `fmi2::state_format` (magic, format version, this FMU's
    /// GUID, payload length and CRC-32), then the state as JSON (floats round-trip exactly).
    pub fn serialize(state: &FmuState) -> Vec<u8> {
        state_format::encode(super::GUID, |out| {
            serde_json::to_writer(out, state).expect("FMU state serializes")
        })
    }

    /// A state from its serialized form. Refused (fmi2Error, a message saying what did not
    /// match) unless header and checksum are this FMU's and the payload parses; the instance is
    /// left as it was.
    pub fn deserialize(&mut self, bytes: &[u8]) -> Result<FmuState, Status> {
        let payload = state_format::decode(super::GUID, bytes)
            .map_err(|e| self.error(&format!("fmi2DeSerializeFMUstate: {e}")))?;
        serde_json::from_slice(payload).map_err(|e| {
            self.error(&format!(
                "fmi2DeSerializeFMUstate: the payload does not parse as a state: {e}"
            ))
        })
    }

    /// Marks the instance failed after an internal error (a caught panic).
    pub fn fail(&mut self, msg: &str) -> Status {
        self.phase = Phase::Error;
        self.error(msg)
    }
}

/// A parameter's value in the scenario, integers and booleans as f64.
fn parameter_value(sc: &mut Scenario, r: u32) -> Option<f64> {
    match r {
        vr::BLADES => Some(sc.bit.blades as f64),
        vr::AUTODRILLER => Some(f64::from(u8::from(sc.feed.autodriller))),
        _ => parameter_slot(sc, r).map(|x| *x),
    }
}

/// Sets a parameter's value in the scenario (checked against the variable's range before).
fn set_parameter(sc: &mut Scenario, r: u32, x: f64) {
    match r {
        vr::BLADES => sc.bit.blades = x as u32,
        vr::AUTODRILLER => sc.feed.autodriller = x != 0.0,
        _ => {
            if let Some(slot) = parameter_slot(sc, r) {
                *slot = x;
            }
        }
    }
}

/// The scenario field a real model-constant parameter overrides.
fn parameter_slot(sc: &mut Scenario, r: u32) -> Option<&mut f64> {
    Some(match r {
        vr::INTERNAL_STEP => &mut sc.solver.internal_step,
        vr::STEP_TOLERANCE => &mut sc.solver.step_tolerance,
        vr::CONTACT_STIFFNESS => &mut sc.contact.stiffness,
        vr::CONTACT_EXPONENT => &mut sc.contact.exponent,
        vr::CONTACT_DAMPING => &mut sc.contact.damping,
        vr::CONTACT_HC_DAMPING => &mut sc.contact.hc_damping,
        vr::FRICTION_COEFFICIENT => &mut sc.friction.coefficient,
        vr::RAYLEIGH_ALPHA => &mut sc.damping.rayleigh_alpha,
        vr::RAYLEIGH_BETA => &mut sc.damping.rayleigh_beta,
        vr::HHT_ALPHA => &mut sc.solver.hht_alpha,
        vr::BIT_KF => &mut sc.bit.kf,
        vr::BIT_X0 => &mut sc.bit.x0,
        vr::BIT_MU => &mut sc.bit.mu,
        vr::BIT_ALPHA1 => &mut sc.bit.alpha1,
        vr::BIT_ALPHA2 => &mut sc.bit.alpha2,
        vr::MUD_DENSITY => &mut sc.mud.density,
        vr::MAX_BLOCK_VELOCITY => &mut sc.feed.max_block_velocity,
        vr::SSI_WINDOW => &mut sc.feed.ssi_window,
        vr::FORMATION_DRILLABILITY => &mut sc.bit.drillability,
        vr::ROCK_SPECIFIC_ENERGY => &mut sc.bit.rock_specific_energy,
        vr::CUTTING_FORCE_RATIO => &mut sc.bit.cutting_force_ratio,
        vr::CONTACT_STRESS => &mut sc.bit.contact_stress,
        vr::WEAR_LENGTH => &mut sc.bit.wear_length,
        vr::WEAR_FRICTION => &mut sc.bit.wear_friction,
        vr::BIT_GEOMETRY => &mut sc.bit.bit_geometry,
        _ => return None,
    })
}

fn index(r: u32) -> usize {
    VARIABLES
        .iter()
        .position(|v| v.vr == r)
        .expect("a known value reference")
}

fn start(r: u32) -> f64 {
    variable(r).map_or(f64::NAN, |v| v.start)
}

/// The sensor-depth parameters, in sensor order.
const SENSOR_DEPTHS: [u32; 4] = [
    vr::SENSOR_DEPTH_1,
    vr::SENSOR_DEPTH_2,
    vr::SENSOR_DEPTH_3,
    vr::SENSOR_DEPTH_4,
];

fn output(o: &Outputs, sensors: &[[f64; 4]; 4], r: u32) -> f64 {
    if (vr::SENSOR1_AXIAL_VELOCITY..=vr::SENSOR4_ANGULAR_VELOCITY).contains(&r) {
        let k = (r - vr::SENSOR1_AXIAL_VELOCITY) as usize;
        return sensors[k / 4][k % 4];
    }
    match r {
        vr::BIT_DEPTH => o.bit_depth,
        vr::BIT_AXIAL_VELOCITY => o.bit_axial_velocity,
        vr::BIT_ROTATION_ANGLE => o.bit_rotation_angle,
        vr::BIT_ANGULAR_VELOCITY => o.bit_angular_velocity,
        vr::BIT_NORTH => o.bit_north,
        vr::BIT_EAST => o.bit_east,
        vr::BIT_TVD => o.bit_tvd,
        vr::WEIGHT_ON_BIT => o.weight_on_bit,
        vr::TORQUE_ON_BIT => o.torque_on_bit,
        vr::SURFACE_TORQUE => o.surface_torque,
        vr::HOOK_LOAD => o.hook_load,
        vr::MAX_CONTACT_FORCE => o.max_contact_force,
        vr::MAX_FRICTION_FORCE => o.max_friction_force,
        vr::MAX_PENETRATION => o.max_penetration,
        vr::ROP => o.drilling.rop,
        vr::HOLE_DEPTH => o.hole_depth,
        vr::DEPTH_OF_CUT => o.drilling.depth_of_cut,
        vr::MSE => o.drilling.mse,
        vr::STICK_SLIP_INDEX => o.drilling.stick_slip_index,
        vr::FEED_VELOCITY => o.feed_velocity,
        vr::STEPS_TAKEN => o.steps_taken,
        vr::BIT_ON_BOTTOM => f64::from(u8::from(o.drilling.on_bottom)),
        _ => f64::NAN,
    }
}

/// The directory of a resource-location URI: file:///abs, file:/abs, file://host/abs,
/// percent-encoded; a plain path is taken as is.
pub fn resource_path(uri: &str) -> Result<PathBuf, String> {
    let rest = if let Some(r) = uri.strip_prefix("file://") {
        // file:///abs or file://localhost/abs
        match r.find('/') {
            Some(0) => r,
            Some(i) if &r[..i] == "localhost" => &r[i..],
            _ => {
                return Err(format!(
                    "resource location {uri}: only local file URIs are supported"
                ));
            }
        }
    } else if let Some(r) = uri.strip_prefix("file:") {
        r
    } else if uri.contains("://") {
        return Err(format!(
            "resource location {uri}: only file URIs are supported"
        ));
    } else {
        uri
    };
    let bytes = rest.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = rest
                .get(i + 1..i + 3)
                .and_then(|h| u8::from_str_radix(h, 16).ok())
                .ok_or_else(|| format!("resource location {uri}: bad percent-encoding"))?;
            out.push(hex);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    let path = String::from_utf8(out).map_err(|_| format!("resource location {uri}: not UTF-8"))?;
    Ok(PathBuf::from(path))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn resource_uris() {
        assert_eq!(
            resource_path("file:///tmp/a%20b/resources").unwrap(),
            PathBuf::from("/tmp/a b/resources")
        );
        assert_eq!(
            resource_path("file:/tmp/x").unwrap(),
            PathBuf::from("/tmp/x")
        );
        assert_eq!(
            resource_path("file://localhost/tmp/x/").unwrap(),
            PathBuf::from("/tmp/x/")
        );
        assert!(resource_path("http://example.com/x").is_err());
        assert!(resource_path("file:///tmp/%zz").is_err());
    }
}
