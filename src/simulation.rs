//! The run: a [`Model`] with its HHT-α integrator, advanced by `step(h)` in internal sub-steps;
//! its outputs, probes and saved state (docs/physics.md; the outputs: docs/fmi.md).

#![deny(missing_docs)]

use crate::Error;
use crate::beam::MaterialPoint;
use crate::budget;
use crate::config::{Scenario, StartKind};
use crate::drilling::DrillingOutputs;
use crate::solver::{self, Hht, HhtParams};
use crate::system::{Inputs, MAX_PULL_UP, Model, ModelState, MotorState, ReferenceKernels};
use crate::well::Vec3;

/// The observable state (docs/fmi.md, "Outputs"), SI: the FMI outputs of the same names.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Outputs {
    /// Measured depth of the bit (m): its centre projected on the planned path.
    pub bit_depth: f64,
    /// Bit velocity along the hole axis, positive down (m/s).
    pub bit_axial_velocity: f64,
    /// Bit rotation about its axis since the start (rad).
    pub bit_rotation_angle: f64,
    /// Bit spin rate (rad/s).
    pub bit_angular_velocity: f64,
    /// Bit centre position north of the rig floor (m).
    pub bit_north: f64,
    /// Bit centre position east of the rig floor (m).
    pub bit_east: f64,
    /// Bit centre true vertical depth below the rig floor (m).
    pub bit_tvd: f64,
    /// Bit–rock axial force, the weight on bit (N; 0 off bottom).
    pub weight_on_bit: f64,
    /// Bit–rock torque (N·m; 0 off bottom).
    pub torque_on_bit: f64,
    /// Torque the top drive applies: the reaction of the prescribed top spin (N·m).
    pub surface_torque: f64,
    /// Axial force the hook carries (N).
    pub hook_load: f64,
    /// Largest wall contact force along the string at the committed state (N).
    pub max_contact_force: f64,
    /// Largest wall friction force along the string at the committed state (N).
    pub max_friction_force: f64,
    /// Largest penetration of the pipe into the wall along the string at the committed state (m).
    pub max_penetration: f64,
    /// Measured depth of the hole bottom (m).
    pub hole_depth: f64,
    /// The top of the string's feed velocity: the autodriller's or the block velocity (m/s).
    pub feed_velocity: f64,
    /// The travelling block's travel from the start, positive down (m).
    pub block_position: f64,
    /// Internal integrator steps since the start.
    pub steps_taken: f64,
    /// The drilling indicators: ROP, depth of cut, MSE, stick-slip index, bit on bottom
    /// (docs/drilling.md).
    pub drilling: DrillingOutputs,
    /// The mud motor's rotor speed, differential pressure and torque (zero without a motor).
    pub motor: MotorState,
}

/// Everything a run's future depends on, for FMU state save/restore and serialization: the
/// integrator's state and the model's.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SavedState {
    /// The integrator's committed state: time, coordinates, velocities, accelerations, inertia
    /// and forces, the iteration matrix and the step controller's memory.
    pub hht: solver::HhtState,
    /// The model's: inputs, origin, damping configuration, contact and drilling.
    pub model: ModelState,
}

/// Where on the string a sensor sits: an element, its shape values there, and the path frame
/// (T, N1, N2) its velocities are resolved in.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Probe {
    element: usize,
    at: MaterialPoint,
    axes: [Vec3; 3],
}

/// The model with its integrator: the state advanced by `step(h)`.
pub struct Simulation {
    model: Model,
    hht: Hht,
    /// Largest internal step (s).
    internal_step: f64,
}

impl Simulation {
    /// Starts at (q0, q̇0), damping frozen at q0.
    pub fn new(
        mut model: Model,
        q0: &[f64],
        v0: &[f64],
        params: HhtParams,
        internal_step: f64,
    ) -> Result<Self, Error> {
        model.start_at(q0, v0);
        let hht = Hht::new(&mut model, 0.0, q0, v0, params)?;
        model.start_feed(&model.measured(|i| hht.reaction(i), v0));
        Ok(Simulation {
            model,
            hht,
            internal_step,
        })
    }

    /// Starts in steady drilling at the model's inputs (docs/drilling.md, "The steady start"):
    /// the string spinning at the top-drive speed and fed at the steady ROP, in equilibrium with
    /// gravity, wall contact and the bit's steady load, from the configuration q; damping is
    /// frozen there, and the cut and the feed start as if drilling had gone on forever.
    pub fn steady(
        model: Model,
        q: Vec<f64>,
        params: HhtParams,
        internal_step: f64,
    ) -> Result<Self, Error> {
        Simulation::start(
            StartKind::Steady,
            model,
            q,
            params,
            internal_step,
            &mut |_| {},
        )
    }

    /// Starts as `how` says ([`Model::initial_state`]): [`Simulation::steady`], or released at
    /// rest (docs/physics.md, "The start at rest"); the statics' progress goes to `report`.
    pub fn start(
        how: StartKind,
        mut model: Model,
        mut q: Vec<f64>,
        params: HhtParams,
        internal_step: f64,
        report: &mut dyn FnMut(&str),
    ) -> Result<Self, Error> {
        let v = model.initial_state(how, &mut q, report)?;
        Simulation::new(model, &q, &v, params, internal_step)
    }

    /// A scenario's run at the given inputs, started as the scenario's `start` says.
    pub fn from_scenario(sc: &Scenario, inputs: &Inputs) -> Result<Self, Error> {
        Simulation::from_scenario_reporting(sc, inputs, &mut |_| {})
    }

    /// [`Simulation::from_scenario`], its stages reported to `report` as they pass: the size
    /// budget's check, the mesh, each load increment of the statics, the start. A scenario
    /// above its size budget is refused before anything large is allocated
    /// ([`budget::check`]).
    pub fn from_scenario_reporting(
        sc: &Scenario,
        inputs: &Inputs,
        report: &mut dyn FnMut(&str),
    ) -> Result<Self, Error> {
        let size = budget::check(sc)?;
        report(&format!(
            "size: {} elements, {} unknowns, {} contact points, an estimated {} (budget {})",
            size.elements,
            size.unknowns,
            size.contact_points,
            budget::bytes(size.bytes),
            budget::bytes(sc.limits.memory_budget)
        ));
        let (mut model, q) = Model::from_scenario(sc)?;
        report("mesh, well path and hole built; steady drilling: statics");
        model.set_inputs(inputs);
        let params = HhtParams {
            tol: sc.solver.tolerance,
            step_tolerance: sc.solver.step_tolerance,
            ..HhtParams::with_alpha(sc.solver.hht_alpha)
        };
        let sim = Simulation::start(sc.start, model, q, params, sc.solver.internal_step, report)?;
        report("started: the integrator's first factorization, the cut history and the feed set");
        Ok(sim)
    }

    /// The run's state.
    pub fn save(&self) -> SavedState {
        SavedState {
            hht: self.hht.save(),
            model: self.model.save(),
        }
    }

    /// Restores a saved run of the same model: stepping on repeats the original bit for bit. A
    /// state that is refused leaves the run as it was.
    pub fn restore(&mut self, s: &SavedState) -> Result<(), Error> {
        // Each part checks the whole of its state before it changes any of it; the model's part
        // cannot fail once checked.
        self.model.check(&s.model)?;
        self.hht.restore(&s.hht).map_err(Error::Step)?;
        self.model.restore(&s.model)
    }

    /// The travelling block's travel from the start, positive down (m).
    pub fn block_position(&self) -> f64 {
        let q = self.hht.q();
        let start = self.model.origin().positions[0];
        self.model
            .top()
            .position([q[0], q[1], q[2]], [start.x, start.y, start.z])
    }

    /// Advances by h with internal steps no longer than `internal_step`. A step that would pull
    /// the block more than [`MAX_PULL_UP`] above its start is refused before it is taken.
    pub fn step(&mut self, h: f64) -> Result<(), Error> {
        let end = self.block_position() + self.model.top().feed() * h;
        if end < -MAX_PULL_UP {
            return Err(Error::Rig(format!(
                "the block would be {:.2} m above its start after this step, beyond the rig's \
                 {MAX_PULL_UP} m (one stand)",
                -end
            )));
        }
        self.hht
            .advance(&mut self.model, h, self.internal_step)
            .map_err(Error::Step)
    }

    /// Advances by h as [`Simulation::step`] does, with the model's unoptimised reference
    /// kernels ([`ReferenceKernels`]): the benchmark's comparison.
    pub fn step_reference(&mut self, h: f64) -> Result<(), Error> {
        let mut model = ReferenceKernels::new(&mut self.model);
        self.hht
            .advance(&mut model, h, self.internal_step)
            .map_err(Error::Step)
    }

    /// The model.
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// The model, to change between steps (its inputs, or its contact taken away) or to evaluate
    /// as a [`Dynamics`](solver::Dynamics) at the committed state; the integrator's state stays as it is.
    pub fn model_mut(&mut self) -> &mut Model {
        &mut self.model
    }

    /// The integrator: the committed state, its statistics and its parameters.
    pub fn hht(&self) -> &Hht {
        &self.hht
    }

    /// The largest internal step (s).
    pub fn internal_step(&self) -> f64 {
        self.internal_step
    }

    /// Sets the integrator's parameters for the steps from now on.
    pub fn set_hht_params(&mut self, params: HhtParams) {
        self.hht.params = params;
    }

    /// A probe on the material point of the string at measured depth `md` at the start.
    pub fn probe(&self, md: f64) -> Option<Probe> {
        let s = &self.model.string();
        let e = s
            .node_md
            .windows(2)
            .position(|w| md >= w[0] && md <= w[1])?;
        let le = s.elements[e].le;
        let xi = 2.0 * (md - s.node_md[e]) / le - 1.0;
        let frame = self.model.path().at(md);
        Some(Probe {
            element: e,
            at: MaterialPoint::new(xi, le),
            axes: [frame.tangent, frame.normal1, frame.normal2],
        })
    }

    /// A probe's velocity along the hole axis, along the two path normals, and its spin rate.
    pub fn probe_velocities(&self, p: &Probe) -> [f64; 4] {
        let ve = self.model.string().gather(p.element, self.hht.v());
        let v = Vec3::from(p.at.centre(&ve));
        let spin = p.at.angle(&ve);
        [
            v.dot(&p.axes[0]),
            v.dot(&p.axes[1]),
            v.dot(&p.axes[2]),
            spin,
        ]
    }

    /// The time of the committed state (s).
    pub fn time(&self) -> f64 {
        self.hht.time()
    }

    /// The outputs at the committed state.
    pub fn outputs(&self) -> Outputs {
        let m = &self.model;
        let (q, v) = (self.hht.q(), self.hht.v());
        let b = m.bit_node();
        let pos = Vec3::new(q[b], q[b + 1], q[b + 2]);
        let vel = Vec3::new(v[b], v[b + 1], v[b + 2]);
        let (_, bit_axis) = m.axes();
        let md_hint = *m.string().node_md.last().unwrap_or(&0.0);
        let states = m.contact().map_or(&[][..], |c| c.states());
        let max_of = |f: fn(&crate::contact::ContactState) -> f64| {
            states.iter().map(f).fold(0.0_f64, f64::max)
        };
        let bit = m.bit_state(q, v);
        let (load, drilling) = m
            .drilling()
            .map_or_else(Default::default, |d| (d.state.load, d.outputs(&bit)));
        Outputs {
            bit_depth: m.path().project_near(&pos, md_hint),
            bit_axial_velocity: vel.dot(&bit_axis),
            bit_rotation_angle: bit.angle,
            bit_angular_velocity: bit.spin,
            bit_north: pos.x,
            bit_east: pos.y,
            bit_tvd: pos.z,
            weight_on_bit: load.wob,
            torque_on_bit: load.tob,
            surface_torque: self.hht.reaction(3),
            hook_load: m.hook_load(|i| self.hht.reaction(i)),
            max_contact_force: max_of(|s| s.normal_force),
            max_friction_force: max_of(|s| s.friction_force),
            max_penetration: max_of(|s| s.penetration),
            hole_depth: m.origin().md + drilling.bottom,
            feed_velocity: m.top().feed(),
            block_position: self.block_position(),
            steps_taken: self.hht.steps_taken() as f64,
            drilling,
            motor: m.motor_state(v).unwrap_or_default(),
        }
    }
}
