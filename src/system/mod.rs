//! The system: the meshed string with gravity, nodal loads, Rayleigh damping, wall contact, the
//! bit and the driven top node, as one [`Dynamics`](crate::solver::Dynamics) (docs/physics.md; the inputs: docs/fmi.md).
//!
//! - this file: [`Model`], its constructor, builders and accessors, and the operator's
//!   [`Inputs`];
//! - `loads`: the assembly of inertia, elastic, damping, external, contact and bit loads, the
//!   `Dynamics` implementation and the benchmark's [`ReferenceKernels`];
//! - `build`: a scenario → a model ([`Model::from_scenario`]);
//! - `start`: the start state, steady drilling or rest ([`Model::initial_state`]), and the
//!   [`Origin`] the bit is measured from.

#![deny(missing_docs)]

pub(crate) mod build;
mod loads;
mod start;
mod top;

pub use loads::ReferenceKernels;
pub use start::Origin;
pub use top::{MAX_PULL_UP, Top};

use crate::Error;
use crate::beam::{ElementMatrix, NODE_DOFS};
use crate::bit::{BitLaw, BitState};
use crate::contact::{ContactMemory, ContactParams, WallContact};
use crate::drilling::{Drilling, DrillingState};
use crate::feed::{Autodriller, Measured, Setpoints};
use crate::friction::Stick;
use crate::imbalance::Imbalance;
use crate::string::DrillString;
use crate::well::{Hole, Vec3, WellPath};

/// Standard gravity (m/s²).
pub const GRAVITY: f64 = 9.80665;

/// Model constants of the string itself (docs/physics.md, "Energies, mass and forces").
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StringParams {
    /// Gravitational acceleration along +z (m/s²); 0 switches gravity off.
    pub gravity: f64,
    /// Mud density (kg/m³) for buoyancy; 0 = no fluid.
    pub mud_density: f64,
    /// Rayleigh mass coefficient α_m (1/s).
    pub rayleigh_alpha: f64,
    /// Rayleigh stiffness coefficient β_k (s).
    pub rayleigh_beta: f64,
}

impl Default for StringParams {
    /// Standard gravity and the FMI parameters' defaults ([`crate::constants`]).
    fn default() -> Self {
        use crate::constants as c;
        StringParams {
            gravity: GRAVITY,
            mud_density: c::MUD_DENSITY.start,
            rayleigh_alpha: c::RAYLEIGH_ALPHA.start,
            rayleigh_beta: c::RAYLEIGH_BETA.start,
        }
    }
}

/// The operator's commands (docs/fmi.md, "Inputs").
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Inputs {
    /// Top-drive angular speed (rad/s).
    pub top_drive_speed: f64,
    /// Static weight on bit W0 (N).
    pub wob_setpoint: f64,
    /// Downward feed velocity of the string top (m/s).
    pub block_velocity: f64,
    /// Whether the autodriller feeds (else the block velocity does).
    pub autodriller: bool,
    /// The mud flow through the string (m³/s): what turns a mud motor.
    pub flow_rate: f64,
    /// The autodriller's mode and the setpoints of its modes other than WOB.
    pub setpoints: Setpoints,
}

impl Default for Inputs {
    /// 60 rpm, 100 kN, 3.5 mm/s: the FMI inputs' start values ([`crate::constants`]).
    fn default() -> Self {
        use crate::constants as c;
        Inputs {
            top_drive_speed: c::TOP_DRIVE_SPEED.start,
            wob_setpoint: c::WOB_SETPOINT.start,
            block_velocity: c::BLOCK_VELOCITY.start,
            autodriller: c::AUTODRILLER.start != 0.0,
            flow_rate: c::FLOW_RATE.start,
            setpoints: Setpoints::DEFAULT,
        }
    }
}

/// A mud motor's rotor speed (rad/s, relative to the housing), differential pressure (Pa) and
/// torque (N·m) (docs/physics.md, "The mud motor").
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct MotorState {
    /// Rotor speed relative to the housing (rad/s).
    pub speed: f64,
    /// Differential pressure across the motor (Pa).
    pub differential_pressure: f64,
    /// The motor's torque on the rotor (N·m).
    pub torque: f64,
}

/// What a step changes in the model: the feed, the hole axis at the bit, the contact's memory
/// and the drilling process. The model checkpoints it at the start of every communication step
/// and returns to it if the step fails (docs/guarantees.md).
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StepState {
    /// The top's feed velocity in effect (m/s).
    pub feed: f64,
    /// Hole axis at the bit, tracked each step.
    pub bit_axis: [f64; 3],
    /// The contact points' depths, states and maxima; None without contact.
    pub contact: Option<ContactMemory>,
    /// The cut, the bit's load, the autodriller and the speed window; None without a bit.
    pub drilling: Option<DrillingState>,
}

/// The model's state as one value: the inputs, where the run started, the configuration the
/// damping was frozen at, and what a step changes. [`Model::save`] and [`Model::restore`].
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModelState {
    /// The inputs the run was last stepped with.
    pub inputs: Inputs,
    /// The bit's rotation angle at the start (rad), the zero of `bit_rotation_angle`.
    pub bit_angle0: f64,
    /// The top and the bit node's positions at the start (m; north, east, true vertical depth).
    pub starts: [[f64; 3]; 2],
    /// Measured depth of the bit at the start (m).
    pub start_md: f64,
    /// The configuration the Rayleigh damping was frozen at (the model's coordinates).
    #[serde(with = "crate::packed_floats")]
    pub damping_q: Vec<f64>,
    /// What a step changes.
    pub step: StepState,
}

/// The string as a [`Dynamics`](crate::solver::Dynamics): elastic, inertia, damping, gravity and nodal loads, and, if
/// added, wall contact, the bit and mass imbalance.
pub struct Model {
    string: DrillString,
    params: StringParams,
    top: Top,
    /// Constant nodal loads over all coordinates (forces on r, torques on θ).
    nodal_loads: Vec<f64>,
    /// Moments (N·m, global vector) applied at nodes through their slope.
    nodal_moments: Vec<(usize, Vec3)>,
    /// Wall contact along the string, if there is a hole.
    contact: Option<WallContact>,
    /// The bit on bottom, the hole it cuts and the feed, if drilling.
    drilling: Option<Drilling>,
    /// Eccentric mass centres along the string, if any section has one.
    imbalance: Option<Imbalance>,
    /// The WOB setpoint (N): the autodriller's, and the prescribed law's W0.
    wob_setpoint: f64,
    /// The mud flow through the string (m³/s), through the motor if there is one.
    flow_rate: f64,
    /// The autodriller's mode and its other setpoints.
    setpoints: Setpoints,
    /// Statics balances the revolution-averaged loads: the start's steady bit load, a constant
    /// force, and no imbalance (its rotating load averages to zero).
    steady_bit_load: bool,
    /// Where the run started.
    origin: Origin,
    path: WellPath,
    weight: Vec<f64>,
    damping: Vec<ElementMatrix>,
    /// The configuration the damping was frozen at.
    damping_q: Vec<f64>,
    load_scale: f64,
    /// Hole axis at the bit, tracked each step.
    bit_axis: Vec3,
    /// What a step changes, as it was at the start of the communication step.
    backup: StepState,
}

impl Model {
    /// The string along `path` with gravity, buoyancy and Rayleigh damping as `params` say, at
    /// rest (no contact, no bit, no loads); the damping is frozen by [`Model::freeze_damping`].
    pub fn new(string: DrillString, path: &WellPath, params: StringParams) -> Self {
        let n = string.dofs();
        let mut weight = vec![0.0; n];
        for (e, el) in string.elements.iter().enumerate() {
            let w = loads::buoyed_weight(&string, e, &params);
            string.scatter(e, &el.distributed_load([0.0, 0.0, w]), &mut weight);
        }
        let t = path.at(string.node_md[0]).tangent;
        let bit_axis = path.at(*string.node_md.last().unwrap_or(&0.0)).tangent;
        Model {
            damping: vec![ElementMatrix::zeros(); string.elements.len()],
            damping_q: Vec::new(),
            nodal_loads: vec![0.0; n],
            nodal_moments: Vec::new(),
            contact: None,
            drilling: None,
            imbalance: None,
            wob_setpoint: 0.0,
            flow_rate: 0.0,
            setpoints: Setpoints::DEFAULT,
            steady_bit_load: false,
            origin: Origin::default(),
            path: path.clone(),
            weight,
            load_scale: 1.0,
            bit_axis,
            backup: StepState::default(),
            top: Top::new([t.x, t.y, t.z]),
            params,
            string,
        }
    }

    /// Adds wall contact with the hole.
    pub fn with_contact(mut self, hole: Hole, params: ContactParams) -> Self {
        self.contact = Some(WallContact::new(&self.string, hole, params));
        self
    }

    /// Puts the bit on bottom with a bit–rock law and a WOB setpoint; the block velocity input
    /// feeds the string.
    pub fn with_bit(mut self, law: Box<dyn BitLaw>, wob_setpoint: f64) -> Self {
        self.drilling = Some(Drilling::new(law, self.bit_radius()));
        self.wob_setpoint = wob_setpoint;
        self
    }

    /// Lets an autodriller feed the string to hold the WOB setpoint, its block velocity limited
    /// to `max_velocity` and its gains tuned to the string's axial stiffness.
    pub fn with_autodriller(mut self, max_velocity: f64) -> Self {
        let compliance: f64 = self.string.elements.iter().map(|e| e.le / e.props.ea).sum();
        if let Some(d) = self.drilling.as_mut() {
            d.state.autodriller = Some(Autodriller::tuned(1.0 / compliance, max_velocity));
        }
        self
    }

    /// Puts the wall contact and the bit under the stick law (docs/physics.md, "Static
    /// friction"), once both are added: the bit's stick distance and Karnopp band are the
    /// wall's over the bit radius. The memories start at [`Model::start_at`].
    pub fn with_stick(mut self, stick: Stick) -> Self {
        if let Some(c) = self.contact.as_mut() {
            c.use_stick(stick);
        }
        let radius = self.bit_radius();
        if let Some(d) = self.drilling.as_mut() {
            d.stick = Some(Stick {
                distance: stick.distance / radius,
                velocity: stick.velocity / radius,
                ..stick
            });
        }
        self
    }

    /// Gives section i's mass centre the offset `eccentricity(i)` from the axis (m): a mass
    /// imbalance, none if every offset is 0.
    pub fn with_imbalance(mut self, eccentricity: impl Fn(usize) -> f64) -> Self {
        self.imbalance = Imbalance::new(&self.string, &self.path, eccentricity);
        self
    }

    /// Adds a constant moment (N·m, global vector) on node `node`'s cross-section.
    pub fn with_nodal_moment(mut self, node: usize, moment: Vec3) -> Self {
        self.nodal_moments.push((node, moment));
        self
    }

    /// Takes the wall contact away: the string moves as if in open space.
    pub fn remove_contact(&mut self) {
        self.contact = None;
    }

    /// The meshed string.
    pub fn string(&self) -> &DrillString {
        &self.string
    }

    /// The planned well path the string was meshed along.
    pub fn path(&self) -> &WellPath {
        &self.path
    }

    /// The top of the string: its drive and its feed.
    pub fn top(&self) -> &Top {
        &self.top
    }

    /// Sets the top drive's speed (rad/s), leaving the feed and the WOB setpoint.
    pub fn set_top_speed(&mut self, speed: f64) {
        self.top.speed = speed;
    }

    /// The constant nodal loads over all coordinates (forces on r, torques on θ), to set.
    pub fn nodal_loads_mut(&mut self) -> &mut [f64] {
        &mut self.nodal_loads
    }

    /// The wall contact, if there is a hole.
    pub fn contact(&self) -> Option<&WallContact> {
        self.contact.as_ref()
    }

    /// The drilling process at the bit, if the bit is on bottom.
    pub fn drilling(&self) -> Option<&Drilling> {
        self.drilling.as_ref()
    }

    /// The mass imbalance, if a section has one.
    pub fn imbalance(&self) -> Option<&Imbalance> {
        self.imbalance.as_ref()
    }

    /// The configuration the damping was frozen at ([`Model::freeze_damping`]).
    pub fn damping_q(&self) -> &[f64] {
        &self.damping_q
    }

    /// The bit's radius: the last element's outer radius.
    pub fn bit_radius(&self) -> f64 {
        self.string
            .elements
            .last()
            .map_or(0.0, |e| e.props.outer_radius)
    }

    /// What the bit law sees at (q, q̇): the bit turns with the string's last node and, below
    /// a mud motor, with the rotor too.
    pub fn bit_state(&self, q: &[f64], v: &[f64]) -> BitState {
        let b = self.bit_node();
        let moved = Vec3::new(q[b], q[b + 1], q[b + 2]) - self.origin.positions[1];
        let (rotor_angle, rotor_speed) = self
            .string
            .motor()
            .map_or((0.0, 0.0), |(r, _)| (q[r], v[r]));
        BitState {
            angle: q[b + 3] - self.origin.bit_angle + rotor_angle,
            spin: v[b + 3] + rotor_speed,
            position: moved.dot(&self.bit_axis),
            wob_setpoint: self.wob_setpoint,
            stick: self
                .drilling
                .as_ref()
                .and_then(|d| d.stick.zip(d.state.stick)),
        }
    }

    /// Index of the first coordinate of the bit node.
    pub fn bit_node(&self) -> usize {
        NODE_DOFS * (self.string.nodes() - 1)
    }

    /// The axial force the hook carries: minus the top drive's reaction (row i of I + F) along
    /// the hole axis at the top.
    pub fn hook_load(&self, reaction: impl Fn(usize) -> f64) -> f64 {
        self.top.hook_load(reaction)
    }

    /// Hole axis at the top and at the bit.
    pub fn axes(&self) -> (Vec3, Vec3) {
        (Vec3::from(self.top.axis()), self.bit_axis)
    }

    /// The operator's commands in effect.
    pub fn inputs(&self) -> Inputs {
        Inputs {
            top_drive_speed: self.top.speed,
            wob_setpoint: self.wob_setpoint,
            block_velocity: self.top.block_velocity,
            autodriller: self.top.autodriller,
            flow_rate: self.flow_rate,
            setpoints: self.setpoints,
        }
    }

    /// Refuses inputs the model cannot follow: the differential-pressure mode without a motor.
    pub fn check_inputs(&self, inputs: &Inputs) -> Result<(), Error> {
        let pressure = inputs.setpoints.mode == crate::feed::Mode::DifferentialPressure;
        if pressure && self.string.motor().is_none() {
            return Err(Error::Scenario(
                "autodriller_mode 4 (differential_pressure) holds a mud motor's pressure, and \
                 the string has no motor (string[i].motor)"
                    .into(),
            ));
        }
        Ok(())
    }

    /// What the rig measures at the surface at a state whose top reactions (rows of I + F)
    /// are `reaction`, its rotor at speed `rotor` (rad/s).
    pub fn measured(&self, reaction: impl Fn(usize) -> f64, v: &[f64]) -> Measured {
        Measured {
            hook_load: self.hook_load(&reaction),
            surface_torque: reaction(3),
            differential_pressure: self.motor_state(v).map_or(0.0, |m| m.differential_pressure),
        }
    }

    /// The mud motor's state at (q, q̇), if the string has one: its rotor's speed relative to
    /// the housing, differential pressure and torque at the flow in effect.
    pub fn motor_state(&self, v: &[f64]) -> Option<MotorState> {
        let (r, motor) = self.string.motor()?;
        Some(MotorState {
            speed: v[r],
            differential_pressure: motor.differential_pressure(self.flow_rate, v[r]),
            torque: motor.torque(self.flow_rate, v[r]).torque,
        })
    }

    /// Applies the operator's commands; the block velocity feeds the string unless the
    /// autodriller does.
    pub fn set_inputs(&mut self, inputs: &Inputs) {
        self.top.speed = inputs.top_drive_speed;
        self.top.block_velocity = inputs.block_velocity;
        self.top.autodriller = inputs.autodriller;
        self.wob_setpoint = inputs.wob_setpoint;
        self.flow_rate = inputs.flow_rate;
        self.setpoints = inputs.setpoints;
        let autodriller = self
            .drilling
            .as_ref()
            .and_then(|d| d.state.autodriller.as_ref());
        self.top.follow(autodriller);
    }

    /// The model's state.
    pub fn save(&self) -> ModelState {
        let mut step = StepState::default();
        self.save_step(&mut step);
        ModelState {
            inputs: self.inputs(),
            bit_angle0: self.origin.bit_angle,
            starts: self.origin.positions.map(|v| [v.x, v.y, v.z]),
            start_md: self.origin.md,
            damping_q: self.damping_q.clone(),
            step,
        }
    }

    /// Whether a saved state fits this model: its coordinates, contact and drilling.
    pub fn check(&self, s: &ModelState) -> Result<(), Error> {
        if s.damping_q.len() != self.damping_q.len() {
            return Err(Error::State(format!(
                "saved state is of a model with {} coordinates, this one has {}",
                s.damping_q.len(),
                self.damping_q.len()
            )));
        }
        self.check_step(&s.step)
    }

    /// Restores a saved state of a model built the same way. Everything is checked first
    /// ([`Model::check`]): a state that is refused changes nothing.
    pub fn restore(&mut self, s: &ModelState) -> Result<(), Error> {
        self.check(s)?;
        if self.damping_q != s.damping_q {
            self.freeze_damping(&s.damping_q);
        }
        self.set_inputs(&s.inputs);
        self.origin = Origin {
            bit_angle: s.bit_angle0,
            positions: s.starts.map(Vec3::from),
            md: s.start_md,
        };
        self.restore_step(&s.step);
        Ok(())
    }

    /// What a step changes, into `s` (without allocating once `s` has this model's sizes).
    fn save_step(&self, s: &mut StepState) {
        s.feed = self.top.feed();
        s.bit_axis = [self.bit_axis.x, self.bit_axis.y, self.bit_axis.z];
        match (&self.contact, &mut s.contact) {
            (Some(c), Some(m)) => c.save_into(m),
            (c, m) => *m = c.as_ref().map(WallContact::save),
        }
        match (&self.drilling, &mut s.drilling) {
            (Some(d), Some(m)) => m.copy_from(&d.state),
            (d, m) => *m = d.as_ref().map(|d| d.state.clone()),
        }
    }

    /// Whether `s` fits this model: contact and drilling both there or both not, of the same
    /// sizes, with valid histories.
    fn check_step(&self, s: &StepState) -> Result<(), Error> {
        let finite = s.bit_axis.iter().chain([&s.feed]).all(|x| x.is_finite());
        if !finite {
            return Err(Error::State(
                "saved state: the feed or the bit axis is not finite".into(),
            ));
        }
        match (&self.contact, &s.contact) {
            (Some(c), Some(m)) => c.check(m)?,
            (None, None) => {}
            _ => {
                return Err(Error::State(
                    "saved state: models with and without wall contact differ".into(),
                ));
            }
        }
        match (&self.drilling, &s.drilling) {
            (Some(d), Some(m)) => d.state.check(m),
            (None, None) => Ok(()),
            _ => Err(Error::State(
                "saved state: drilling and not drilling models differ".into(),
            )),
        }
    }

    /// Returns to a checked [`StepState`].
    fn restore_step(&mut self, s: &StepState) {
        self.top.set_feed(s.feed);
        self.bit_axis = Vec3::from(s.bit_axis);
        if let (Some(c), Some(m)) = (self.contact.as_mut(), &s.contact) {
            c.restore(m, &self.path);
        }
        if let (Some(d), Some(m)) = (self.drilling.as_mut(), &s.drilling) {
            d.state.copy_from(m);
        }
    }
}
