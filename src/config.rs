//! The scenario file (docs/scenario.md): serde schema with binding key names, unknown keys
//! rejected with the key named, every value range-checked with a message naming the field.
//! SI units, angles in degrees where the key says `_deg`.
//!
//! A scenario file describes the well, the string and the mesh. The model constants that are FMI
//! parameters ([`MODEL_CONSTANTS`]) are not scenario keys: the file is refused if it sets one, so
//! that an importer writing every parameter's start value cannot silently replace a file's value
//! (docs/fmi.md, "Parameters and the scenario file"). They stay fields of [`Scenario`] for the
//! Rust API, with the parameters' defaults and ranges ([`crate::constants`]).

#![deny(missing_docs)]

use crate::Error;
use crate::constants::{self as c, Constant};
use crate::contact::ContactParams;
use crate::friction::{FrictionLaw, Stick};
use crate::motor::Motor;
use crate::solver::HhtParams;
use crate::string::Material;
use crate::well::{EllipseSearch, check_apart, check_station_order};
use serde::Deserialize;
use std::path::Path;

/// The paper's scenario (Case I; docs/physics.md, "The default scenario"), embedded as the default.
pub const DEFAULT_SCENARIO: &str = include_str!("../resources/default_scenario.json");

/// A scenario: the string, the well, the hole, the material and the mesh; and, for the Rust API,
/// the model constants, with the FMI parameters' defaults (the FMU sets them from the parameters).
///
/// Each field is the scenario key of its name (docs/scenario.md). The range of a scenario key
/// is checked by [`Scenario::validate`] and tabled in docs/scenario.md; the default and range of
/// a model constant are its FMI parameter's ([`crate::constants`], named on each field).
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    /// Free text: what the scenario is and what it assumes.
    #[serde(default)]
    pub description: String,
    /// The string sections, top to bit (the bit is the last); at least one.
    pub string: Vec<StringEntry>,
    /// The survey stations, joined by minimum curvature; this or `survey_csv`, not both.
    #[serde(default)]
    pub survey: Option<Vec<SurveyEntry>>,
    /// A CSV file of stations (md, inc, azi in degrees), relative to the scenario file;
    /// [`Scenario::from_json`] reads it into `survey`.
    #[serde(default)]
    pub survey_csv: Option<String>,
    /// The hole sections: not overlapping, covering the string from its top (or the rig floor)
    /// to the bit; at least one.
    pub hole: Vec<HoleEntry>,
    /// Measured depth of the bit (m); the string hangs above it.
    pub bit_depth: f64,
    /// The bottom `gauge_length` metres above the bit, and the hole below it, are circular at
    /// the bit's diameter: the hole the bit has just cut (m; 0: the sections as given; at most
    /// `bit_depth`).
    #[serde(default)]
    pub gauge_length: f64,
    /// How the run starts: in steady drilling, or released at rest.
    #[serde(default)]
    pub start: StartKind,
    /// The pipe material.
    #[serde(default)]
    pub material: MaterialEntry,
    /// Wall contact: the Hertz law's constants and the contact points.
    #[serde(default)]
    pub contact: ContactEntry,
    /// Wall friction.
    #[serde(default)]
    pub friction: FrictionEntry,
    /// Rayleigh damping of the string.
    #[serde(default)]
    pub damping: DampingEntry,
    /// The bit–rock law and its constants.
    #[serde(default)]
    pub bit: BitEntry,
    /// The feed at the top of the string and the stick-slip window.
    #[serde(default)]
    pub feed: FeedEntry,
    /// The HHT-α integrator's step and tolerances.
    #[serde(default)]
    pub solver: SolverEntry,
    /// The mesh of the string.
    #[serde(default)]
    pub mesh: MeshEntry,
    /// The drilling fluid.
    #[serde(default)]
    pub mud: MudEntry,
    /// The size budget (the FMI parameter `memory_budget`; not a key of a scenario file).
    #[serde(default)]
    pub limits: LimitsEntry,
}

/// One string section, top to bit: the key `string[i]`. The stiffnesses always come from `od`,
/// `id` and the material; the mass and inertia per length may be given separately.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct StringEntry {
    /// A label.
    #[serde(default)]
    pub name: String,
    /// Outer diameter (m).
    pub od: f64,
    /// Inner diameter (m; 0: a solid part; less than `od`).
    #[serde(default)]
    pub id: f64,
    /// Length (m).
    pub length: f64,
    /// Mass per length ρA (kg/m); `None`: from `od`, `id` and `material.density`.
    #[serde(default)]
    pub mass_per_length: Option<f64>,
    /// Polar mass moment of inertia per length ρJ_p (kg·m); `None`: from `od`, `id` and
    /// `material.density`.
    #[serde(default)]
    pub inertia_per_length: Option<f64>,
    /// Distance of the section's mass centre from its axis (m): a mass imbalance (at most
    /// `od`/2; docs/physics.md, "Mass imbalance").
    #[serde(default)]
    pub eccentricity: f64,
    /// A mud motor's data: the section is a positive-displacement motor whose rotor turns the
    /// bit (the last section, or the one above the bit's; docs/physics.md, "The mud motor").
    #[serde(default)]
    pub motor: Option<Motor>,
}

/// A survey station: the key `survey[i]`, or a line of `survey_csv`.
#[derive(Clone, Copy, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct SurveyEntry {
    /// Measured depth (m): 0 (the rig floor) at the first station, then strictly increasing.
    pub md: f64,
    /// Inclination from vertical (°).
    pub inc_deg: f64,
    /// Azimuth from north towards east (°).
    pub azi_deg: f64,
}

/// A hole section: a circle (`diameter`) or an ellipse (`major`, `minor`, `orientation_deg`),
/// the key `hole[i]`.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct HoleEntry {
    /// A label.
    #[serde(default)]
    pub name: String,
    /// Measured depth of the section's upper end (m).
    pub top: f64,
    /// Measured depth of the section's lower end (m; below `top`).
    pub bottom: f64,
    /// A circular section's diameter (m); give it, or `major` and `minor`.
    #[serde(default)]
    pub diameter: Option<f64>,
    /// An elliptical section's major diameter (m; at least `minor`).
    #[serde(default)]
    pub major: Option<f64>,
    /// An elliptical section's minor diameter (m).
    #[serde(default)]
    pub minor: Option<f64>,
    /// The ellipse's major axis, from the path frame's first normal N1 towards N2 (°; `None`:
    /// 0); ellipses only.
    #[serde(default)]
    pub orientation_deg: Option<f64>,
}

macro_rules! block {
    ($(#[$doc:meta])* $name:ident { $($(#[$fdoc:meta])* $field:ident: $ty:ty = $default:expr),* $(,)? }) => {
        $(#[$doc])*
        #[derive(Clone, Copy, Debug, Deserialize, PartialEq)]
        #[serde(deny_unknown_fields, default)]
        pub struct $name { $($(#[$fdoc])* pub $field: $ty),* }
        impl Default for $name {
            fn default() -> Self { $name { $($field: $default),* } }
        }
    };
}

block!(
    /// Pipe material (steel as in the paper): the key `material`.
    MaterialEntry {
        /// Young's modulus E (Pa).
        youngs_modulus: f64 = Material::default().youngs_modulus,
        /// Poisson's ratio ν (1); the shear modulus is G = E/(2(1 + ν)).
        poisson_ratio: f64 = Material::default().poisson_ratio,
        /// Density ρ (kg/m³), for the mass and inertia of sections that do not give theirs.
        density: f64 = Material::default().density,
    }
);
block!(
    /// Hertz contact with the wall, F = k δ^e + (c + c_HC δ^e) δ̇ (docs/physics.md, "Contact with
    /// the wall"): the key `contact`.
    ContactEntry {
        /// Contact stiffness k (N/m^e); the parameter [`contact_stiffness`](c::CONTACT_STIFFNESS).
        stiffness: f64 = c::CONTACT_STIFFNESS.start,
        /// Contact exponent e (1); the parameter [`contact_exponent`](c::CONTACT_EXPONENT).
        exponent: f64 = c::CONTACT_EXPONENT.start,
        /// Contact damping c (N·s/m); the parameter [`contact_damping`](c::CONTACT_DAMPING).
        damping: f64 = c::CONTACT_DAMPING.start,
        /// Hunt–Crossley damping c_HC (N·s/m^(e+1); 0: the paper's law); the parameter
        /// [`contact_hc_damping`](c::CONTACT_HC_DAMPING).
        hc_damping: f64 = c::CONTACT_HC_DAMPING.start,
        /// Contact points per element (evenly spaced, lower node included; a scenario key).
        points_per_element: usize = ContactParams::DEFAULT_POINTS_PER_ELEMENT,
        /// How an elliptical wall's nearest point is found: ours, or the paper's (comparison).
        ellipse_search: EllipseSearch = EllipseSearch::Nearest,
    }
);
block!(
    /// Coulomb friction, smoothed with tanh(|v|/slip_velocity) or static and kinetic under the
    /// stick law (docs/physics.md, "Static friction"): the key `friction`.
    FrictionEntry {
        /// Coulomb coefficient μ between pipe and wall (1); the parameter
        /// [`friction_coefficient`](c::FRICTION_COEFFICIENT).
        coefficient: f64 = c::FRICTION_COEFFICIENT.start,
        /// Slip velocity v_ε of the tanh regularization (m/s; a scenario key).
        slip_velocity: f64 = ContactParams::DEFAULT_SLIP_VELOCITY,
        /// `"tanh"` (the paper's) or `"stick"` (static and kinetic friction) at wall and bit.
        law: FrictionLaw = FrictionLaw::Tanh,
        /// Under the stick law, μ_s/μ_k (1), at the wall and the bit.
        static_ratio: f64 = Stick::DEFAULT_STATIC_RATIO,
        /// Under the stick law, the elastic slip s_e (m) at which a stuck contact carries its
        /// kinetic force; the bit's is s_e over its radius, in radians.
        stick_distance: f64 = Stick::DEFAULT_DISTANCE,
        /// Under the stick law, Karnopp's band (m/s): a contact sliding slower holds up to the
        /// static force; the bit's is the band over its radius, in rad/s.
        stick_velocity: f64 = Stick::DEFAULT_VELOCITY,
    }
);
block!(
    /// Rayleigh damping α_m M + β_k K (Eq. 13): the key `damping`.
    DampingEntry {
        /// Mass-proportional α_m (1/s); the parameter [`rayleigh_alpha`](c::RAYLEIGH_ALPHA).
        rayleigh_alpha: f64 = c::RAYLEIGH_ALPHA.start,
        /// Stiffness-proportional β_k (s); the parameter [`rayleigh_beta`](c::RAYLEIGH_BETA).
        rayleigh_beta: f64 = c::RAYLEIGH_BETA.start,
    }
);
/// How a run starts (docs/physics.md, "The steady start" and "The start at rest").
#[derive(Clone, Copy, Debug, Default, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub enum StartKind {
    /// In the equilibrium of steady drilling.
    #[default]
    Steady,
    /// Released at rest from the string along the well's centre line, stretched by its weight.
    Rest,
}

/// Which bit–rock law (docs/drilling.md): Khulief's formation spring with a drillability law,
/// the depth-of-cut law, or the paper's formula read literally as a prescribed force.
#[derive(Clone, Copy, Debug, Default, Deserialize, serde::Serialize, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub enum BitLawKind {
    /// Khulief's formation spring, the hole bottom advanced by a drillability law.
    #[default]
    Formation,
    /// Detournay's depth-of-cut law with the delay of one blade pass.
    Detournay,
    /// The paper's formula read literally as a prescribed force (for comparison).
    Prescribed,
}

impl BitLawKind {
    /// The names, as the scenario key and the FMI parameter `bit_law` spell them.
    pub const NAMES: [&'static str; 3] = ["formation", "detournay", "prescribed"];

    /// The law of a name, or a message listing the names.
    pub fn parse(name: &str) -> Result<Self, Error> {
        match name {
            "formation" => Ok(BitLawKind::Formation),
            "detournay" => Ok(BitLawKind::Detournay),
            "prescribed" => Ok(BitLawKind::Prescribed),
            _ => Err(Error::Scenario(format!(
                "bit_law '{name}' is not one of {}",
                Self::NAMES.join(", ")
            ))),
        }
    }

    /// The law's name, one of [`BitLawKind::NAMES`].
    pub fn name(self) -> &'static str {
        Self::NAMES[self as usize]
    }
}

block!(
    /// The bit law and its constants (docs/drilling.md): the key `bit`.
    BitEntry {
        /// Which bit–rock law; the parameter `bit_law`.
        law: BitLawKind = BitLawKind::Formation,
        /// Formation contact stiffness k_f (N/m); the parameter [`bit_kf`](c::BIT_KF).
        kf: f64 = c::BIT_KF.start,
        /// Formation undulation amplitude x0 (m); the parameter [`bit_x0`](c::BIT_X0).
        x0: f64 = c::BIT_X0.start,
        /// Torque coefficient μ_k (m); the parameter [`bit_mu`](c::BIT_MU).
        mu: f64 = c::BIT_MU.start,
        /// α1 of the bit torque law (s/rad); the parameter [`bit_alpha1`](c::BIT_ALPHA1).
        alpha1: f64 = c::BIT_ALPHA1.start,
        /// α2 of the bit torque law (s²/rad²); the parameter [`bit_alpha2`](c::BIT_ALPHA2).
        alpha2: f64 = c::BIT_ALPHA2.start,
        /// Formation law: depth cut per revolution per newton of WOB (m/N); the parameter
        /// [`formation_drillability`](c::FORMATION_DRILLABILITY).
        drillability: f64 = c::FORMATION_DRILLABILITY.start,
        /// Detournay: intrinsic specific energy of the rock ε (Pa); the parameter
        /// [`rock_specific_energy`](c::ROCK_SPECIFIC_ENERGY).
        rock_specific_energy: f64 = c::ROCK_SPECIFIC_ENERGY.start,
        /// Detournay: ratio ζ of the cutting force's axial to tangential component (1); the
        /// parameter [`cutting_force_ratio`](c::CUTTING_FORCE_RATIO).
        cutting_force_ratio: f64 = c::CUTTING_FORCE_RATIO.start,
        /// Detournay: contact stress σ at the cutters' wearflats (Pa); the parameter
        /// [`contact_stress`](c::CONTACT_STRESS).
        contact_stress: f64 = c::CONTACT_STRESS.start,
        /// Detournay: total wearflat length l (m); the parameter [`wear_length`](c::WEAR_LENGTH).
        wear_length: f64 = c::WEAR_LENGTH.start,
        /// Detournay: friction coefficient μ at the wearflats (1); the parameter
        /// [`wear_friction`](c::WEAR_FRICTION).
        wear_friction: f64 = c::WEAR_FRICTION.start,
        /// Detournay: bit geometry factor γ (1); the parameter [`bit_geometry`](c::BIT_GEOMETRY).
        bit_geometry: f64 = c::BIT_GEOMETRY.start,
        /// Detournay: number of blades n, the delay being one blade pass (2π/n of rotation);
        /// the parameter [`blades`](c::BLADES).
        blades: u32 = c::BLADES.start as u32,
    }
);
block!(
    /// The feed at the top of the string and the stick-slip window (docs/drilling.md): the key
    /// `feed`.
    FeedEntry {
        /// The autodriller's largest block velocity (m/s); the parameter
        /// [`max_block_velocity`](c::MAX_BLOCK_VELOCITY).
        max_block_velocity: f64 = c::MAX_BLOCK_VELOCITY.start,
        /// Length of the window the stick-slip index is taken over (s); the parameter
        /// [`ssi_window`](c::SSI_WINDOW).
        ssi_window: f64 = c::SSI_WINDOW.start,
    }
);
block!(
    /// HHT-α integration: `internal_step` is the fixed step, or the largest one when
    /// `step_tolerance` > 0 switches on error control (docs/numerics.md).
    SolverEntry {
        /// The fixed step, or the largest with error control (s); the parameter
        /// [`internal_step`](c::INTERNAL_STEP).
        internal_step: f64 = c::INTERNAL_STEP.start,
        /// HHT-α's numerical damping α (1); the parameter [`hht_alpha`](c::HHT_ALPHA).
        hht_alpha: f64 = c::HHT_ALPHA.start,
        /// Newton tolerance, relative to the step's change of the coordinates (1; a scenario
        /// key).
        tolerance: f64 = HhtParams::default().tol,
        /// Local velocity error tolerance per step (m/s or rad/s; 0: fixed steps); the
        /// parameter [`step_tolerance`](c::STEP_TOLERANCE).
        step_tolerance: f64 = c::STEP_TOLERANCE.start,
    }
);
block!(
    /// Meshing: the key `mesh`.
    MeshEntry {
        /// Longest element (m); every section boundary is also an element boundary.
        max_element_length: f64 = 47.5,
        /// The elements' torsional cut-off (Hz; 0: equal elements of `max_element_length` per
        /// section): every element at most √3 c/(π f) long
        /// ([`MeshRule`](crate::string::MeshRule)).
        max_frequency: f64 = 150.0,
        /// With N > 0, the elements grow with the distance from the bit so far that a wave the
        /// grading reflects loses N e-folds to the damping before it is back (1; 0: no grading).
        return_decay: f64 = 0.0,
    }
);
block!(
    /// The size budget (docs/guarantees.md, "The size budget"): set by the FMI parameter only.
    LimitsEntry {
        /// Estimated memory above which a scenario is refused before it is built (bytes); the
        /// parameter [`memory_budget`](c::MEMORY_BUDGET).
        memory_budget: f64 = c::MEMORY_BUDGET.start,
    }
);
block!(
    /// Drilling fluid (0: none, as in the paper): the key `mud`.
    MudEntry {
        /// Fluid density for buoyancy (kg/m³; 0: none); the parameter
        /// [`mud_density`](c::MUD_DENSITY).
        density: f64 = c::MUD_DENSITY.start,
    }
);

/// A model constant that is an FMI parameter: its scenario key, its parameter's name and, if
/// it is a number, its constant (default, range) and its field in a [`Scenario`]. A scenario
/// file that sets the key is refused ([`Scenario::from_json`]); the FMU sets the field from the
/// parameter; [`Scenario::validate`] checks it against the constant's range.
#[derive(Clone, Copy, Debug)]
pub struct ModelConstant {
    /// The scenario key, `block.field`.
    pub key: &'static str,
    /// The FMI parameter's name.
    pub parameter: &'static str,
    /// The number's constant and field; None for the bit law (a String parameter).
    pub number: Option<NumberField>,
}

/// A numeric model constant's range and its field in a scenario (integers and booleans as
/// f64, as the FMI layer passes them).
#[derive(Clone, Copy, Debug)]
pub struct NumberField {
    /// Name, default and valid range.
    pub constant: &'static Constant,
    /// The field's value.
    pub get: fn(&Scenario) -> f64,
    /// Sets the field (the value checked against the range before).
    pub set: fn(&mut Scenario, f64),
}

/// A scenario field's type as an FMI number.
trait AsNumber {
    fn to_number(&self) -> f64;
    fn from_number(x: f64) -> Self;
}

impl AsNumber for f64 {
    fn to_number(&self) -> f64 {
        *self
    }
    fn from_number(x: f64) -> Self {
        x
    }
}

impl AsNumber for u32 {
    fn to_number(&self) -> f64 {
        f64::from(*self)
    }
    fn from_number(x: f64) -> Self {
        x as u32
    }
}

impl AsNumber for bool {
    fn to_number(&self) -> f64 {
        f64::from(u8::from(*self))
    }
    fn from_number(x: f64) -> Self {
        x != 0.0
    }
}

/// The table: each numeric constant's key, its constant and its field, written once.
macro_rules! model_constants {
    ($($key:literal => $constant:ident : $($field:ident).+;)*) => {
        /// Every model constant that is an FMI parameter (docs/fmi.md, "Parameters and the
        /// scenario file").
        pub const MODEL_CONSTANTS: &[ModelConstant] = &[
            ModelConstant {
                key: "bit.law",
                parameter: "bit_law",
                number: None,
            },
            $(ModelConstant {
                key: $key,
                parameter: c::$constant.name,
                number: Some(NumberField {
                    constant: &c::$constant,
                    get: |s| AsNumber::to_number(&s.$($field).+),
                    set: |s, x| s.$($field).+ = AsNumber::from_number(x),
                }),
            },)*
        ];
    };
}

model_constants! {
    "contact.stiffness" => CONTACT_STIFFNESS: contact.stiffness;
    "contact.exponent" => CONTACT_EXPONENT: contact.exponent;
    "contact.damping" => CONTACT_DAMPING: contact.damping;
    "contact.hc_damping" => CONTACT_HC_DAMPING: contact.hc_damping;
    "friction.coefficient" => FRICTION_COEFFICIENT: friction.coefficient;
    "damping.rayleigh_alpha" => RAYLEIGH_ALPHA: damping.rayleigh_alpha;
    "damping.rayleigh_beta" => RAYLEIGH_BETA: damping.rayleigh_beta;
    "bit.kf" => BIT_KF: bit.kf;
    "bit.x0" => BIT_X0: bit.x0;
    "bit.mu" => BIT_MU: bit.mu;
    "bit.alpha1" => BIT_ALPHA1: bit.alpha1;
    "bit.alpha2" => BIT_ALPHA2: bit.alpha2;
    "bit.drillability" => FORMATION_DRILLABILITY: bit.drillability;
    "bit.rock_specific_energy" => ROCK_SPECIFIC_ENERGY: bit.rock_specific_energy;
    "bit.cutting_force_ratio" => CUTTING_FORCE_RATIO: bit.cutting_force_ratio;
    "bit.contact_stress" => CONTACT_STRESS: bit.contact_stress;
    "bit.wear_length" => WEAR_LENGTH: bit.wear_length;
    "bit.wear_friction" => WEAR_FRICTION: bit.wear_friction;
    "bit.bit_geometry" => BIT_GEOMETRY: bit.bit_geometry;
    "bit.blades" => BLADES: bit.blades;
    "feed.max_block_velocity" => MAX_BLOCK_VELOCITY: feed.max_block_velocity;
    "feed.ssi_window" => SSI_WINDOW: feed.ssi_window;
    "solver.internal_step" => INTERNAL_STEP: solver.internal_step;
    "solver.step_tolerance" => STEP_TOLERANCE: solver.step_tolerance;
    "solver.hht_alpha" => HHT_ALPHA: solver.hht_alpha;
    "mud.density" => MUD_DENSITY: mud.density;
    "limits.memory_budget" => MEMORY_BUDGET: limits.memory_budget;
}

/// Scenario keys of earlier versions that are FMI inputs now, and the input: refused by name.
const INPUT_KEYS: &[(&str, &str)] = &[("feed.autodriller", "autodriller")];

/// The model constant an FMI parameter of this name sets, if it is one.
pub fn model_constant(parameter: &str) -> Option<&'static ModelConstant> {
    MODEL_CONSTANTS.iter().find(|m| m.parameter == parameter)
}

/// Refuses a scenario text that sets a model constant of [`MODEL_CONSTANTS`], naming the key and
/// the parameter. Text that is not a JSON object is left to the typed parse to report.
fn refuse_parameter_keys(text: &str) -> Result<(), Error> {
    let Ok(serde_json::Value::Object(top)) = serde_json::from_str(text) else {
        return Ok(());
    };
    let parameters = MODEL_CONSTANTS
        .iter()
        .map(|m| (m.key, "parameter", m.parameter));
    let inputs = INPUT_KEYS.iter().map(|&(key, input)| (key, "input", input));
    for (key, kind, name) in parameters.chain(inputs) {
        let (block, field) = key.split_once('.').expect("keys are block.field");
        if top.get(block).and_then(|b| b.get(field)).is_some() {
            return err(format!(
                "scenario: {key} is not a scenario key: it is the FMI {kind} {name} \
                 (a scenario describes the well, the string and the mesh; docs/scenario.md)"
            ));
        }
    }
    Ok(())
}

/// An invalid scenario, with a message naming the file, key or field.
fn err<T>(msg: String) -> Result<T, Error> {
    Err(Error::Scenario(msg))
}

/// Checks `lo < x` (or `lo ≤ x` when `closed`) and `x ≤ hi`, naming the field.
fn check(field: &str, x: f64, lo: f64, closed: bool, hi: f64) -> Result<(), Error> {
    let above = if closed { x >= lo } else { x > lo };
    if x.is_finite() && above && x <= hi {
        return Ok(());
    }
    let lower = if closed { "≥" } else { ">" };
    let upper = if hi.is_finite() {
        format!(" and ≤ {hi}")
    } else {
        String::new()
    };
    err(format!("{field} must be {lower} {lo}{upper}, got {x}"))
}

/// Checks a model constant against its parameter's range [min, max] ([`crate::constants`]),
/// naming the scenario field.
fn check_constant(field: &str, x: f64, k: &Constant) -> Result<(), Error> {
    check(field, x, k.min, true, k.max)
}

impl Scenario {
    /// Parses and validates a scenario from JSON text; `base` resolves `survey_csv`.
    pub fn from_json(text: &str, base: Option<&Path>) -> Result<Self, Error> {
        refuse_parameter_keys(text)?;
        let mut s: Scenario =
            serde_json::from_str(text).map_err(|e| Error::Scenario(format!("scenario: {e}")))?;
        if let Some(csv) = &s.survey_csv {
            if s.survey.is_some() {
                return err("scenario: give either survey or survey_csv, not both".into());
            }
            let path = base.map_or_else(|| Path::new(csv).to_path_buf(), |b| b.join(csv));
            let text = std::fs::read_to_string(&path).map_err(|e| {
                Error::Scenario(format!("survey_csv: cannot read {}: {e}", path.display()))
            })?;
            s.survey = Some(parse_survey_csv(&text)?);
        }
        s.validate()?;
        Ok(s)
    }

    /// Reads and validates a scenario file.
    pub fn from_file(path: &Path) -> Result<Self, Error> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| Error::Scenario(format!("scenario file {}: {e}", path.display())))?;
        Scenario::from_json(&text, path.parent())
            .map_err(|e| Error::Scenario(format!("{}: {e}", path.display())))
    }

    /// The embedded default (the paper's scenario).
    pub fn paper() -> Self {
        Scenario::from_json(DEFAULT_SCENARIO, None).expect("the embedded scenario is valid")
    }

    /// The stations of the survey (validated).
    pub fn stations(&self) -> &[SurveyEntry] {
        self.survey.as_deref().unwrap_or(&[])
    }

    /// Total string length (m).
    pub fn string_length(&self) -> f64 {
        self.string.iter().map(|s| s.length).sum()
    }

    /// Checks every value, naming the field of the first that is out of range.
    pub fn validate(&self) -> Result<(), Error> {
        if self.string.is_empty() {
            return err("string: at least one section is needed".into());
        }
        for (i, s) in self.string.iter().enumerate() {
            let f = |k: &str| format!("string[{i}].{k}");
            check(&f("od"), s.od, 0.0, false, 2.0)?;
            check(&f("id"), s.id, 0.0, true, s.od)?;
            if s.id >= s.od {
                return err(format!("{} must be < od {}, got {}", f("id"), s.od, s.id));
            }
            check(&f("length"), s.length, 0.0, false, 20_000.0)?;
            if let Some(m) = s.mass_per_length {
                check(&f("mass_per_length"), m, 0.0, false, 1e5)?;
            }
            if let Some(j) = s.inertia_per_length {
                check(&f("inertia_per_length"), j, 0.0, false, 1e4)?;
            }
            check(&f("eccentricity"), s.eccentricity, 0.0, true, s.od / 2.0)?;
            if let Some(m) = &s.motor {
                if i + 2 < self.string.len() {
                    return err(format!(
                        "{}: a mud motor must be directly above the bit (the last section or \
                         the one above it)",
                        f("motor")
                    ));
                }
                if self.string[i + 1..].iter().any(|s| s.motor.is_some()) {
                    return err("string: one mud motor at most".into());
                }
                m.check()
                    .map_err(|e| Error::Scenario(format!("string[{i}].{e}")))?;
            }
        }
        let survey = match &self.survey {
            Some(v) if !v.is_empty() => v,
            _ => return err("survey: give survey stations or survey_csv".into()),
        };
        for (i, st) in survey.iter().enumerate() {
            let f = |k: &str| format!("survey[{i}].{k}");
            check(&f("md"), st.md, 0.0, true, 50_000.0)?;
            check(&f("inc_deg"), st.inc_deg, 0.0, true, 180.0)?;
            check(&f("azi_deg"), st.azi_deg, -360.0, true, 360.0)?;
            if i == 0 && st.md != 0.0 {
                return err(format!(
                    "survey[0].md must be 0 (the rig floor), got {}",
                    st.md
                ));
            }
            if i > 0 {
                check_station_order(i, survey[i - 1].md, st.md)?;
            }
        }
        check("bit_depth", self.bit_depth, 0.0, false, 50_000.0)?;
        check("gauge_length", self.gauge_length, 0.0, true, self.bit_depth)?;
        if self.hole.is_empty() {
            return err("hole: at least one section is needed".into());
        }
        for (i, h) in self.hole.iter().enumerate() {
            let f = |k: &str| format!("hole[{i}].{k}");
            check(&f("top"), h.top, -1000.0, true, 50_000.0)?;
            check(&f("bottom"), h.bottom, h.top, false, 50_000.0)?;
            match (h.diameter, h.major, h.minor) {
                (Some(d), None, None) => {
                    check(&f("diameter"), d, 0.0, false, 5.0)?;
                    if h.orientation_deg.is_some() {
                        return err(format!("{} applies to ellipses only", f("orientation_deg")));
                    }
                }
                (None, Some(a), Some(b)) => {
                    check(&f("minor"), b, 0.0, false, 5.0)?;
                    check(&f("major"), a, b, true, 5.0)?;
                    check(
                        &f("orientation_deg"),
                        h.orientation_deg.unwrap_or(0.0),
                        -360.0,
                        true,
                        360.0,
                    )?;
                }
                _ => {
                    return err(format!(
                        "hole[{i}]: give either diameter, or major and minor (with orientation_deg)"
                    ));
                }
            }
        }
        let mut sorted: Vec<&HoleEntry> = self.hole.iter().collect();
        sorted.sort_by(|a, b| a.top.total_cmp(&b.top));
        for w in sorted.windows(2) {
            check_apart([w[0].top, w[0].bottom], [w[1].top, w[1].bottom])?;
        }
        let top_md = (self.bit_depth - self.string_length()).max(0.0);
        let mut covered = top_md;
        for h in &sorted {
            if h.bottom <= covered {
                continue;
            }
            if h.top > covered + 1e-6 {
                return err(format!(
                    "hole: no section covers md {covered} to {} (the string spans md {top_md} to {})",
                    h.top, self.bit_depth
                ));
            }
            covered = h.bottom;
        }
        if covered < self.bit_depth - 1e-6 {
            return err(format!(
                "hole: sections end at md {covered}, above the bit at {}",
                self.bit_depth
            ));
        }
        let m = &self.material;
        check(
            "material.youngs_modulus",
            m.youngs_modulus,
            0.0,
            false,
            1e13,
        )?;
        check("material.poisson_ratio", m.poisson_ratio, -1.0, false, 0.5)?;
        check("material.density", m.density, 0.0, false, 1e5)?;
        let k = &self.contact;
        if k.points_per_element == 0 || k.points_per_element > 50 {
            return err(format!(
                "contact.points_per_element must be 1 to 50, got {}",
                k.points_per_element
            ));
        }
        check(
            "friction.slip_velocity",
            self.friction.slip_velocity,
            0.0,
            false,
            10.0,
        )?;
        check(
            "friction.static_ratio",
            self.friction.static_ratio,
            1.0,
            true,
            10.0,
        )?;
        check(
            "friction.stick_distance",
            self.friction.stick_distance,
            0.0,
            false,
            1.0,
        )?;
        check(
            "friction.stick_velocity",
            self.friction.stick_velocity,
            0.0,
            true,
            1.0,
        )?;
        check("solver.tolerance", self.solver.tolerance, 0.0, false, 1e-1)?;
        let m = &self.mesh;
        check(
            "mesh.max_element_length",
            m.max_element_length,
            0.0,
            false,
            1000.0,
        )?;
        check("mesh.max_frequency", m.max_frequency, 0.0, true, 10_000.0)?;
        check("mesh.return_decay", m.return_decay, 0.0, true, 100.0)?;
        for m in MODEL_CONSTANTS {
            if let Some(n) = m.number {
                check_constant(m.key, (n.get)(self), n.constant)?;
            }
        }
        Ok(())
    }
}

/// Stations from CSV text: `md,inc,azi` per line (degrees), an optional header line, `#` comments.
pub fn parse_survey_csv(text: &str) -> Result<Vec<SurveyEntry>, Error> {
    let mut out = Vec::new();
    for (n, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let cells: Vec<&str> = line.split(',').map(str::trim).collect();
        let nums: Result<Vec<f64>, _> = cells.iter().map(|c| c.parse::<f64>()).collect();
        match nums {
            Ok(v) if v.len() == 3 => out.push(SurveyEntry {
                md: v[0],
                inc_deg: v[1],
                azi_deg: v[2],
            }),
            _ if out.is_empty() && n == 0 => continue, // header
            _ => {
                return err(format!(
                    "survey_csv line {}: expected md,inc,azi numbers, got '{line}'",
                    n + 1
                ));
            }
        }
    }
    Ok(out)
}
