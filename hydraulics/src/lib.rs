//! Hydraulics.fmu: the rig's mud circuit for co-simulation with Drillstring.fmu and
//! TopDrive.fmu. Kaasa et al. (2012)'s three-state model ([`circuit`]): pump flow, choke
//! opening, ROP and a mud motor's pressure drop in; standpipe and bottom-hole pressure, ECD and
//! the flows out. Its geometry comes from the drillstring's own scenario file ([`geometry`]),
//! so string and mud share one well. The FMI layer is the workspace's `fmi2` crate; this file
//! is the [`fmi2::Model`] over the circuit. docs/hydraulics.md has the equations and defaults.

pub mod circuit;
pub mod geometry;

use circuit::{Circuit, Inputs, Parameters, State};
use drillstring::adapter::scenario_hash;
use drillstring::config::Scenario;
use fmi2::{Causality, Error, Phase, Variable};
use geometry::Geometry;
use std::path::{Path, PathBuf};

mod generated {
    include!(concat!(env!("OUT_DIR"), "/model_description.rs"));
}
pub use generated::{GUID, MODEL_IDENTIFIER, VARIABLES, vr};

fmi2::export_fmi2!(HydraulicsModel);

fn start(r: u32) -> f64 {
    fmi2::start_value(VARIABLES, r)
}

/// The parameters at modelDescription.xml's start values.
pub fn default_parameters() -> Parameters {
    Parameters {
        mud_density: start(vr::MUD_DENSITY),
        mud_viscosity: start(vr::MUD_VISCOSITY),
        string_bulk_modulus: start(vr::STRING_BULK_MODULUS),
        annulus_bulk_modulus: start(vr::ANNULUS_BULK_MODULUS),
        string_friction_factor: start(vr::STRING_FRICTION_FACTOR),
        annulus_friction_factor: start(vr::ANNULUS_FRICTION_FACTOR),
        bit_nozzle_area: start(vr::BIT_NOZZLE_AREA),
        choke_constant: start(vr::CHOKE_CONSTANT),
        solid_section_bore: start(vr::SOLID_SECTION_BORE),
        full_gauge_clearance: start(vr::FULL_GAUGE_CLEARANCE),
    }
}

/// The inputs at modelDescription.xml's start values.
pub fn default_inputs() -> Inputs {
    Inputs {
        pump_flow_rate: start(vr::PUMP_FLOW_RATE),
        choke_opening: start(vr::CHOKE_OPENING),
        rop: start(vr::ROP),
        motor_differential_pressure: start(vr::MOTOR_DIFFERENTIAL_PRESSURE),
    }
}

/// A run: the geometry and circuit built from the scenario and parameters, and the state.
struct Run {
    geometry: Geometry,
    circuit: Circuit,
    state: State,
}

/// The mud circuit of one FMU instance.
pub struct HydraulicsModel {
    resources: Option<PathBuf>,
    /// The scenario from the resources (or the embedded default).
    base: Scenario,
    /// The scenario read from `config_file`, if one is set.
    file: Option<Scenario>,
    config_file: String,
    parameters: Parameters,
    inputs: Inputs,
    /// Built at initialization, or when a calculated value is read before.
    run: Option<Run>,
}

/// Hydraulics' FMU state.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HydraulicsState {
    parameters: Parameters,
    inputs: Inputs,
    config_file: String,
    /// The content hash of the scenario the run was built from, with its state.
    run: Option<(u32, State)>,
}

impl HydraulicsModel {
    /// The scenario `name` names (relative paths: the working directory, then the
    /// resources), as the Drillstring FMU reads its `config_file`; empty: None, the default.
    fn read_config(&self, name: &str) -> Result<Option<Scenario>, Error> {
        if name.is_empty() {
            return Ok(None);
        }
        let given = Path::new(name);
        let in_resources = self.resources.as_ref().map(|r| r.join(given));
        let path = match in_resources {
            _ if given.is_absolute() || given.exists() => given.to_path_buf(),
            Some(r) if r.exists() => r,
            _ => return Err(Error::new(format!("config_file {name}: no such file"))),
        };
        let sc = Scenario::from_file(&path).map_err(|e| Error::new(format!("config_file: {e}")))?;
        Ok(Some(sc))
    }

    fn scenario(&self) -> &Scenario {
        self.file.as_ref().unwrap_or(&self.base)
    }

    /// The run at the steady state of the current inputs, built now if there is none.
    fn prepare(&mut self) -> Result<&mut Run, Error> {
        let run = match self.run.take() {
            Some(run) => run,
            None => {
                let geometry =
                    Geometry::from_scenario(self.scenario(), &self.parameters.assumptions())?;
                let circuit = Circuit::new(&geometry, &self.parameters);
                let state = circuit.steady(&self.inputs);
                Run {
                    geometry,
                    circuit,
                    state,
                }
            }
        };
        Ok(self.run.insert(run))
    }

    fn parameter_slot(&mut self, r: u32) -> Option<&mut f64> {
        let p = &mut self.parameters;
        Some(match r {
            vr::MUD_DENSITY => &mut p.mud_density,
            vr::MUD_VISCOSITY => &mut p.mud_viscosity,
            vr::STRING_BULK_MODULUS => &mut p.string_bulk_modulus,
            vr::ANNULUS_BULK_MODULUS => &mut p.annulus_bulk_modulus,
            vr::STRING_FRICTION_FACTOR => &mut p.string_friction_factor,
            vr::ANNULUS_FRICTION_FACTOR => &mut p.annulus_friction_factor,
            vr::BIT_NOZZLE_AREA => &mut p.bit_nozzle_area,
            vr::CHOKE_CONSTANT => &mut p.choke_constant,
            vr::SOLID_SECTION_BORE => &mut p.solid_section_bore,
            vr::FULL_GAUGE_CLEARANCE => &mut p.full_gauge_clearance,
            _ => return None,
        })
    }

    fn input_slot(&mut self, r: u32) -> Option<&mut f64> {
        let u = &mut self.inputs;
        Some(match r {
            vr::PUMP_FLOW_RATE => &mut u.pump_flow_rate,
            vr::CHOKE_OPENING => &mut u.choke_opening,
            vr::ROP => &mut u.rop,
            vr::MOTOR_DIFFERENTIAL_PRESSURE => &mut u.motor_differential_pressure,
            _ => return None,
        })
    }

    /// An output or calculated parameter of the run.
    fn calculated(&mut self, r: u32) -> Result<f64, Error> {
        let inputs = self.inputs;
        let run = self.prepare()?;
        let y = run.circuit.outputs(&run.state, &inputs);
        Ok(match r {
            vr::STANDPIPE_PRESSURE => y.standpipe_pressure,
            vr::BOTTOMHOLE_PRESSURE => y.bottomhole_pressure,
            vr::ECD => y.ecd,
            vr::BIT_FLOW_RATE => y.bit_flow_rate,
            vr::FLOW_OUT => y.flow_out,
            vr::BIT_PRESSURE_DROP => y.bit_pressure_drop,
            vr::CHOKE_PRESSURE => y.choke_pressure,
            vr::STRING_VOLUME => run.geometry.string_volume(),
            vr::ANNULUS_VOLUME => run.geometry.annulus_volume(),
            vr::BIT_TVD => run.geometry.bit_tvd,
            _ => f64::NAN,
        })
    }
}

impl fmi2::Model for HydraulicsModel {
    const NAME: &'static str = MODEL_IDENTIFIER;
    const GUID: &'static str = GUID;
    const VARIABLES: &'static [Variable] = VARIABLES;
    type State = HydraulicsState;

    fn instantiate(resources: Option<&Path>) -> Result<HydraulicsModel, Error> {
        let default_file = resources.map(|r| r.join("default_scenario.json"));
        let base = match default_file.as_ref().filter(|f| f.exists()) {
            Some(f) => Scenario::from_file(f)?,
            None => Scenario::paper(),
        };
        Ok(HydraulicsModel {
            resources: resources.map(Path::to_path_buf),
            base,
            file: None,
            config_file: String::new(),
            parameters: default_parameters(),
            inputs: default_inputs(),
            run: None,
        })
    }

    fn number(&mut self, v: &Variable) -> Result<f64, Error> {
        match v.causality {
            Causality::Output | Causality::CalculatedParameter => self.calculated(v.vr),
            _ => Ok(self
                .input_slot(v.vr)
                .copied()
                .or_else(|| self.parameter_slot(v.vr).copied())
                .unwrap_or(f64::NAN)),
        }
    }

    fn set_number(&mut self, v: &Variable, x: f64, phase: Phase) -> Result<(), Error> {
        if let Some(slot) = self.input_slot(v.vr) {
            *slot = x;
            // Before the run starts, the inputs set its steady start.
            if matches!(phase, Phase::Instantiated | Phase::Initialization) {
                self.run = None;
            }
            return Ok(());
        }
        let slot = self
            .parameter_slot(v.vr)
            .ok_or_else(|| Error::new(format!("{} cannot be set", v.name)))?;
        *slot = x;
        self.run = None;
        Ok(())
    }

    fn string(&mut self, _: &Variable) -> Result<String, Error> {
        Ok(self.config_file.clone())
    }

    fn set_string(&mut self, _: &Variable, text: &str) -> Result<(), Error> {
        // Read it and derive the geometry now, so that a missing file or a circuit the mud
        // cannot pass is reported at this call; the scenario in effect stays otherwise.
        let file = self.read_config(text)?;
        let sc = file.as_ref().unwrap_or(&self.base);
        Geometry::from_scenario(sc, &self.parameters.assumptions())?;
        self.file = file;
        self.config_file = text.to_string();
        self.run = None;
        Ok(())
    }

    fn calculate_values(&mut self, _progress: &mut dyn FnMut(&str)) -> Result<(), Error> {
        self.prepare().map(drop)
    }

    fn initialize(&mut self, _progress: &mut dyn FnMut(&str)) -> Result<(), Error> {
        self.prepare().map(drop)
    }

    fn do_step(&mut self, _t: f64, h: f64) -> Result<(), Error> {
        let inputs = self.inputs;
        let run = self
            .run
            .as_mut()
            .ok_or_else(|| Error::new("not initialized"))?;
        run.circuit
            .step(&mut run.state, &inputs, h)
            .map_err(Error::discard)
    }

    fn reset(&mut self) {
        self.file = None;
        self.config_file.clear();
        self.parameters = default_parameters();
        self.inputs = default_inputs();
        self.run = None;
    }

    fn save(&self) -> HydraulicsState {
        HydraulicsState {
            parameters: self.parameters,
            inputs: self.inputs,
            config_file: self.config_file.clone(),
            run: self
                .run
                .as_ref()
                .map(|r| (scenario_hash(self.scenario()), r.state)),
        }
    }

    /// Rebuilds the run from the state's scenario and parameters; refused, changing nothing,
    /// when the scenario file now holds another scenario than the state was computed with.
    fn restore(&mut self, s: &HydraulicsState) -> Result<(), Error> {
        let file = if s.config_file == self.config_file {
            self.file.clone()
        } else {
            self.read_config(&s.config_file)?
        };
        let sc = file.as_ref().unwrap_or(&self.base);
        let run = match s.run {
            None => None,
            Some((hash, state)) => {
                if scenario_hash(sc) != hash {
                    return Err(Error::new(format!(
                        "the state was computed with another scenario than config_file {:?} \
                         holds now",
                        s.config_file
                    )));
                }
                let geometry = Geometry::from_scenario(sc, &s.parameters.assumptions())?;
                let circuit = Circuit::new(&geometry, &s.parameters);
                Some(Run {
                    geometry,
                    circuit,
                    state,
                })
            }
        };
        self.file = file;
        self.config_file = s.config_file.clone();
        self.parameters = s.parameters;
        self.inputs = s.inputs;
        self.run = run;
        Ok(())
    }

    fn range_note(&self, v: &Variable, _x: f64) -> &'static str {
        match v.vr {
            vr::PUMP_FLOW_RATE => {
                " (the pumps push mud into the string; they do not run backwards)"
            }
            vr::CHOKE_OPENING => " (0 is the choke closed, 1 fully open)",
            vr::ROP => " (the hole does not get shallower)",
            _ => "",
        }
    }
}
