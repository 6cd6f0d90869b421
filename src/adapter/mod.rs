//! The drillstring behind the FMI layer: the [`fmi2::Model`] that turns values by value
//! reference into a scenario and inputs, runs one [`Simulation`], and reads its outputs and
//! sensors. The layer (the `fmi2` crate) owns the state machine, the checks, logging and the
//! serialized state; this room knows the drillstring and no C.
//!
//! - `parameters`: the value-reference → scenario map of the model constants;
//! - `outputs`: the output table, the sensors and the contact profile file.

mod outputs;
mod parameters;

use crate::config::{BitLawKind, Scenario};
use crate::feed::{Mode, Setpoints};
use crate::simulation::{Outputs, SavedState, Simulation};
use crate::system::Inputs;
use fmi2::{Causality, Error, Phase, Variable};
use std::path::{Path, PathBuf};

// Generated from modelDescription.xml: start values are the XML's literals (one is 2π).
#[allow(clippy::approx_constant)]
mod generated {
    include!(concat!(env!("OUT_DIR"), "/model_description.rs"));
}
pub use generated::{GUID, MODEL_IDENTIFIER, VARIABLES, vr};

fmi2::export_fmi2!(Drillstring);

/// A model error reaches the importer as an fmi2Error with the model's message.
impl From<crate::Error> for Error {
    fn from(e: crate::Error) -> Self {
        Error::new(e.to_string())
    }
}

/// The variable with value reference `vr`.
pub fn variable(vr: u32) -> Option<&'static Variable> {
    VARIABLES.iter().find(|v| v.vr == vr)
}

/// Index of a known value reference in [`VARIABLES`].
fn index(r: u32) -> usize {
    VARIABLES
        .iter()
        .position(|v| v.vr == r)
        .expect("a known value reference")
}

/// A variable's start value.
fn start(r: u32) -> f64 {
    variable(r).map_or(f64::NAN, |v| v.start)
}

/// The drillstring model of one FMU instance.
pub struct Drillstring {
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
    sensors: outputs::Sensors,
    profile_file: String,
    /// [`scenario_hash`] of the scenario the run was built from.
    built_from: u32,
}

/// The drillstring's part of an FMU state (the layer adds phase and times, and the
/// serialized form the GUID).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DrillstringState {
    inputs: Inputs,
    config_file: String,
    overrides: Vec<Option<f64>>,
    bit_law: Option<BitLawKind>,
    /// [`scenario_hash`] of the scenario the run was built from; None before initialization.
    scenario: Option<u32>,
    run: Option<SavedState>,
}

/// CRC-32 of a scenario's content (every value, the survey read from its CSV included): a
/// state is restored only under the scenario it was computed with.
pub fn scenario_hash(sc: &Scenario) -> u32 {
    fmi2::state_format::crc32(format!("{sc:?}").as_bytes())
}

/// Refuses a state whose scenario (`config_file` `name`) had content hash `saved` when the
/// scenario it names now has `hash`.
fn same_scenario(name: &str, hash: u32, saved: u32) -> Result<(), Error> {
    if hash == saved {
        return Ok(());
    }
    let name = if name.is_empty() {
        "the embedded default"
    } else {
        name
    };
    Err(Error::new(format!(
        "the state was computed with another scenario: {name} (with the state's parameters) now \
         has content hash {hash:08x}, the state's is {saved:08x}"
    )))
}

/// The scenario `file` with the importer's parameters and bit law applied, validated.
fn effective_scenario(
    file: &Scenario,
    overrides: &[Option<f64>],
    bit_law: Option<BitLawKind>,
) -> Result<Scenario, crate::Error> {
    let mut sc = file.clone();
    for (v, value) in VARIABLES.iter().zip(overrides) {
        if let Some(x) = *value {
            parameters::set(&mut sc, v.vr, x);
        }
    }
    if let Some(law) = bit_law {
        sc.bit.law = law;
    }
    sc.validate()?;
    Ok(sc)
}

impl Drillstring {
    fn start_inputs() -> Inputs {
        Inputs {
            top_drive_speed: start(vr::TOP_DRIVE_SPEED),
            wob_setpoint: start(vr::WOB_SETPOINT),
            block_velocity: start(vr::BLOCK_VELOCITY),
            autodriller: start(vr::AUTODRILLER) != 0.0,
            flow_rate: start(vr::FLOW_RATE),
            setpoints: Setpoints {
                mode: Mode::from_input(start(vr::AUTODRILLER_MODE)).unwrap_or_default(),
                rop: start(vr::ROP_SETPOINT),
                torque: start(vr::TORQUE_SETPOINT),
                differential_pressure: start(vr::DIFFERENTIAL_PRESSURE_SETPOINT),
            },
        }
    }

    /// The scenario named by `config_file` (relative paths: the working directory, then the
    /// resources); an empty name is the resources' default (None).
    fn read_config(&self, name: &str) -> Result<Option<Scenario>, Error> {
        if name.is_empty() {
            return Ok(None);
        }
        let given = Path::new(name);
        let path = if given.is_absolute() || given.exists() {
            given.to_path_buf()
        } else if let Some(r) = self.resources.as_ref().filter(|r| r.join(given).exists()) {
            r.join(given)
        } else {
            return Err(Error::new(format!("config_file {name}: no such file")));
        };
        let sc = Scenario::from_file(&path).map_err(|e| Error::new(format!("config_file: {e}")))?;
        Ok(Some(sc))
    }

    /// The scenario file `name` names: this instance's if it is its `config_file`, else read.
    fn scenario_file(&self, name: &str) -> Result<Option<Scenario>, Error> {
        if name == self.config_file {
            Ok(self.file.clone())
        } else {
            self.read_config(name)
        }
    }

    /// Reads `config_file` and makes it the scenario.
    fn load_config(&mut self, name: &str) -> Result<(), Error> {
        self.file = self.read_config(name)?;
        self.config_file = name.to_string();
        Ok(())
    }

    /// The scenario in effect: config_file's (or the resources' default) with the parameters set.
    fn scenario(&self) -> Result<Scenario, crate::Error> {
        let file = self.file.as_ref().unwrap_or(&self.base);
        effective_scenario(file, &self.overrides, self.bit_law)
    }

    /// Builds the run (steady-drilling equilibrium) if it is not there yet, its stages
    /// reported to `progress`.
    fn build(&mut self, progress: &mut dyn FnMut(&str)) -> Result<(), Error> {
        if self.sim.is_some() {
            return Ok(());
        }
        let (sim, sc) = self
            .scenario()
            .and_then(|sc| {
                let sim = Simulation::from_scenario_reporting(&sc, &self.inputs, progress)?;
                sim.model().check_inputs(&self.inputs)?;
                Ok((sim, sc))
            })
            .map_err(|e| Error::new(format!("initialization: {e}")))?;
        self.built_from = scenario_hash(&sc);
        self.sensors = outputs::Sensors::at(&sim, |r| self.overrides[index(r)].unwrap_or(start(r)));
        self.sim = Some(sim);
        self.refresh_outputs();
        Ok(())
    }

    /// Outputs and sensor readings from the simulation's state.
    fn refresh_outputs(&mut self) {
        let Some(sim) = self.sim.as_ref() else { return };
        self.outputs = sim.outputs();
        self.sensors.read(sim);
    }
}

impl fmi2::Model for Drillstring {
    const NAME: &'static str = MODEL_IDENTIFIER;
    const GUID: &'static str = GUID;
    const VARIABLES: &'static [Variable] = VARIABLES;
    type State = DrillstringState;

    fn instantiate(resources: Option<&Path>) -> Result<Drillstring, Error> {
        let default_file = resources.map(|r| r.join("default_scenario.json"));
        let base = match default_file.as_ref().filter(|f| f.exists()) {
            Some(f) => Scenario::from_file(f)?,
            None => Scenario::paper(),
        };
        Ok(Drillstring {
            resources: resources.map(Path::to_path_buf),
            base,
            file: None,
            config_file: String::new(),
            overrides: vec![None; VARIABLES.len()],
            bit_law: None,
            inputs: Drillstring::start_inputs(),
            sim: None,
            outputs: Outputs::default(),
            sensors: outputs::Sensors::default(),
            profile_file: String::new(),
            built_from: 0,
        })
    }

    fn number(&mut self, v: &Variable) -> Result<f64, Error> {
        Ok(match v.causality {
            Causality::Input => match v.vr {
                vr::TOP_DRIVE_SPEED => self.inputs.top_drive_speed,
                vr::WOB_SETPOINT => self.inputs.wob_setpoint,
                vr::AUTODRILLER => f64::from(u8::from(self.inputs.autodriller)),
                vr::FLOW_RATE => self.inputs.flow_rate,
                vr::AUTODRILLER_MODE => self.inputs.setpoints.mode.input(),
                vr::ROP_SETPOINT => self.inputs.setpoints.rop,
                vr::TORQUE_SETPOINT => self.inputs.setpoints.torque,
                vr::DIFFERENTIAL_PRESSURE_SETPOINT => self.inputs.setpoints.differential_pressure,
                _ => self.inputs.block_velocity,
            },
            Causality::Output => outputs::value(&self.outputs, &self.sensors, v.vr),
            _ => match self.overrides[index(v.vr)] {
                Some(x) => x,
                None => {
                    let sc = self.scenario()?;
                    parameters::get(&sc, v.vr).unwrap_or(v.start)
                }
            },
        })
    }

    fn set_number(&mut self, v: &Variable, x: f64, phase: Phase) -> Result<(), Error> {
        let before = self.inputs;
        match v.vr {
            vr::TOP_DRIVE_SPEED => self.inputs.top_drive_speed = x,
            vr::WOB_SETPOINT => self.inputs.wob_setpoint = x,
            vr::BLOCK_VELOCITY => self.inputs.block_velocity = x,
            vr::AUTODRILLER => self.inputs.autodriller = x != 0.0,
            vr::FLOW_RATE => self.inputs.flow_rate = x,
            vr::AUTODRILLER_MODE => self.inputs.setpoints.mode = Mode::from_input(x)?,
            vr::ROP_SETPOINT => self.inputs.setpoints.rop = x,
            vr::TORQUE_SETPOINT => self.inputs.setpoints.torque = x,
            vr::DIFFERENTIAL_PRESSURE_SETPOINT => self.inputs.setpoints.differential_pressure = x,
            r => {
                self.overrides[index(r)] = Some(x);
                self.sim = None;
            }
        }
        if phase == Phase::Initialization {
            // Inputs change the steady start: build it again when asked.
            self.sim = None;
        } else if let Some(sim) = self.sim.as_mut() {
            if let Err(e) = sim.model().check_inputs(&self.inputs) {
                self.inputs = before;
                return Err(e.into());
            }
            sim.model_mut().set_inputs(&self.inputs);
        }
        Ok(())
    }

    fn string(&mut self, v: &Variable) -> Result<String, Error> {
        Ok(match v.vr {
            vr::PROFILE_FILE => self.profile_file.clone(),
            vr::BIT_LAW => {
                let given = self.file.as_ref().unwrap_or(&self.base).bit.law;
                self.bit_law.unwrap_or(given).name().to_string()
            }
            _ => self.config_file.clone(),
        })
    }

    fn set_string(&mut self, v: &Variable, text: &str) -> Result<(), Error> {
        match v.vr {
            vr::PROFILE_FILE => self.profile_file = text.to_string(),
            vr::BIT_LAW => {
                self.bit_law = Some(BitLawKind::parse(text)?);
                self.sim = None;
            }
            _ => {
                // Read it now, so that a missing or invalid file is reported at this call.
                if let Err(e) = self
                    .load_config(text)
                    .and_then(|()| self.scenario().map(drop).map_err(Error::from))
                {
                    let _ = self.load_config("");
                    return Err(e);
                }
                self.sim = None;
            }
        }
        Ok(())
    }

    fn calculate_values(&mut self, progress: &mut dyn FnMut(&str)) -> Result<(), Error> {
        self.build(progress)
    }

    fn initialize(&mut self, progress: &mut dyn FnMut(&str)) -> Result<(), Error> {
        self.build(progress)
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<(), Error> {
        let sim = self
            .sim
            .as_mut()
            .ok_or_else(|| Error::new("no simulation (initialization failed)"))?;
        sim.model_mut().set_inputs(&self.inputs);
        sim.step(h).map_err(|e| {
            Error::discard(format!(
                "step from {t} s by {h} s failed ({e}); the state at {t} s is kept"
            ))
        })?;
        self.refresh_outputs();
        Ok(())
    }

    fn terminate(&mut self) -> Result<(), Error> {
        if self.profile_file.is_empty() {
            return Ok(());
        }
        let contact = self.sim.as_ref().and_then(|s| s.model().contact());
        outputs::write_profile(&self.profile_file, contact)
            .map_err(|e| Error::new(format!("profile_file {}: {e}", self.profile_file)))
    }

    fn reset(&mut self) {
        self.sim = None;
        self.config_file.clear();
        self.file = None;
        self.profile_file.clear();
        self.overrides.iter_mut().for_each(|o| *o = None);
        self.bit_law = None;
        self.inputs = Drillstring::start_inputs();
        self.outputs = Outputs::default();
    }

    fn save(&self) -> DrillstringState {
        DrillstringState {
            inputs: self.inputs,
            config_file: self.config_file.clone(),
            overrides: self.overrides.clone(),
            bit_law: self.bit_law,
            scenario: self.sim.as_ref().map(|_| self.built_from),
            run: self.sim.as_ref().map(Simulation::save),
        }
    }

    /// Everything is checked, and a run to restore into built, before anything of the instance
    /// changes: a refused state leaves it as it was.
    fn restore(&mut self, s: &DrillstringState) -> Result<(), Error> {
        if s.overrides.len() != self.overrides.len() {
            return Err(Error::new("the state is of another FMU version"));
        }
        let same_setup = self.config_file == s.config_file
            && self.overrides == s.overrides
            && self.bit_law == s.bit_law;
        let (Some(run), Some(saved_hash)) = (&s.run, s.scenario) else {
            self.file = self.scenario_file(&s.config_file)?;
            self.config_file = s.config_file.clone();
            self.overrides = s.overrides.clone();
            self.bit_law = s.bit_law;
            self.inputs = s.inputs;
            self.sim = None;
            return Ok(());
        };
        // The live run of the same setup was built from the scenario hashed in `built_from`;
        // any other run is built aside from the state's scenario and taken only on success.
        if same_setup && self.sim.is_some() {
            same_scenario(&s.config_file, self.built_from, saved_hash)?;
        }
        match self.sim.as_mut().filter(|_| same_setup) {
            Some(sim) => sim.restore(run)?,
            None => {
                let file = self.scenario_file(&s.config_file)?;
                let sc = effective_scenario(
                    file.as_ref().unwrap_or(&self.base),
                    &s.overrides,
                    s.bit_law,
                )?;
                let hash = scenario_hash(&sc);
                same_scenario(&s.config_file, hash, saved_hash)?;
                let mut sim = Simulation::from_scenario(&sc, &s.inputs)
                    .map_err(|e| Error::new(format!("restoring the state: {e}")))?;
                sim.restore(run)?;
                self.sensors =
                    outputs::Sensors::at(&sim, |r| s.overrides[index(r)].unwrap_or(start(r)));
                self.file = file;
                self.config_file = s.config_file.clone();
                self.overrides = s.overrides.clone();
                self.bit_law = s.bit_law;
                self.sim = Some(sim);
                self.built_from = hash;
            }
        }
        self.inputs = s.inputs;
        self.refresh_outputs();
        Ok(())
    }

    fn range_note(&self, v: &Variable, x: f64) -> &'static str {
        if v.vr == vr::TOP_DRIVE_SPEED && x < 0.0 {
            " (the top drive turns the string forwards only)"
        } else {
            ""
        }
    }
}
