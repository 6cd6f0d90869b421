//! The system: the meshed string with gravity, nodal loads, Rayleigh damping, wall contact, the
//! bit and the driven top node; its static equilibrium, `step(h)` with internal sub-steps, and
//! the outputs (docs/physics.md; the inputs and outputs: docs/fmi.md).

use crate::beam::{ELEMENT_DOFS, ElementMatrix, MaterialPoint, NODE_DOFS};
use crate::bit::{BitLaw, BitLoad, BitState, DetournayBit, FormationBit, PaperBit};
use crate::config::{BitLawKind, Scenario, StartKind};
use crate::contact::{ContactParams, WallContact};
use crate::drilling::{Drilling, DrillingOutputs, DrillingState};
use crate::feed::Autodriller;
use crate::imbalance::Imbalance;
use crate::solver::{self, Dynamics, Hht, HhtParams, SparsePattern, StepEnd, StepError, Tangent};
use crate::string::{DrillString, FIRST_FREE, Material, SectionSpec};
use crate::well::{EllipseSearch, Hole, HoleSection, Shape, Station, Vec3, WellPath};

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

/// The top drive: spin rate and axial feed of the top node along the hole axis.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TopDrive {
    /// Angular speed (rad/s).
    pub speed: f64,
    /// Feed velocity along the top tangent, positive down the hole (m/s).
    pub feed: f64,
}

/// The string as a [`Dynamics`]: elastic, inertia, damping, gravity and nodal loads.
pub struct Model {
    pub string: DrillString,
    pub params: StringParams,
    pub top: TopDrive,
    /// Constant nodal loads over all coordinates (forces on r, torques on θ).
    pub nodal_loads: Vec<f64>,
    /// Moments (N·m, global vector) applied at nodes through their slope.
    pub nodal_moments: Vec<(usize, Vec3)>,
    /// Wall contact along the string, if there is a hole.
    pub contact: Option<WallContact>,
    /// The bit on bottom, the hole it cuts and the feed, if drilling.
    pub drilling: Option<Drilling>,
    /// Eccentric mass centres along the string, if any section has one.
    pub imbalance: Option<Imbalance>,
    /// The WOB setpoint (N): the autodriller's, and the prescribed law's W0.
    pub wob_setpoint: f64,
    /// The block velocity input (m/s): the feed unless the autodriller feeds.
    block_velocity: f64,
    /// Statics balances the revolution-averaged loads: the start's steady bit load, a constant
    /// force, and no imbalance (its rotating load averages to zero).
    steady_bit_load: bool,
    /// Bit rotation angle at the start: the bit law sees the rotation since the start.
    pub bit_angle0: f64,
    /// Top and bit positions at the start: the bit's axial position is measured from there.
    pub starts: [Vec3; 2],
    /// Measured depth of the bit at the start (m).
    pub start_md: f64,
    path: WellPath,
    weight: Vec<f64>,
    damping: Vec<ElementMatrix>,
    /// The configuration the damping was frozen at.
    damping_q: Vec<f64>,
    load_scale: f64,
    top_axis: [f64; 3],
    /// Hole axis at the bit, tracked each step.
    bit_axis: Vec3,
}

impl Model {
    pub fn new(string: DrillString, path: &WellPath, params: StringParams) -> Self {
        let n = string.dofs();
        let mut weight = vec![0.0; n];
        for (e, el) in string.elements.iter().enumerate() {
            let w = buoyed_weight(&string, e, &params);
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
            block_velocity: 0.0,
            steady_bit_load: false,
            bit_angle0: 0.0,
            starts: [Vec3::zeros(); 2],
            start_md: 0.0,
            path: path.clone(),
            weight,
            load_scale: 1.0,
            top_axis: [t.x, t.y, t.z],
            bit_axis,
            top: TopDrive {
                speed: 0.0,
                feed: 0.0,
            },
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
            d.autodriller = Some(Autodriller::tuned(1.0 / compliance, max_velocity));
        }
        self
    }

    /// The bit's radius: the last element's outer radius.
    pub fn bit_radius(&self) -> f64 {
        self.string
            .elements
            .last()
            .map_or(0.0, |e| e.props.outer_radius)
    }

    /// What the bit law sees at (q, q̇).
    pub fn bit_state(&self, q: &[f64], v: &[f64]) -> BitState {
        let b = self.bit_node();
        let moved = Vec3::new(q[b], q[b + 1], q[b + 2]) - self.starts[1];
        BitState {
            angle: q[b + 3] - self.bit_angle0,
            spin: v[b + 3],
            position: moved.dot(&self.bit_axis),
            wob_setpoint: self.wob_setpoint,
        }
    }

    /// Steady drilling at the inputs (the autodriller's setpoint, or the block velocity): the
    /// string is fed at its ROP and statics balances its load.
    pub fn steady_drilling(&mut self) -> Result<(), String> {
        let (spin, w0, vb) = (self.top.speed, self.wob_setpoint, self.block_velocity);
        if let Some(d) = self.drilling.as_mut() {
            self.top.feed = d.steady_at(spin, w0, vb)?.rop;
        }
        Ok(())
    }

    pub fn path(&self) -> &WellPath {
        &self.path
    }

    /// Index of the first coordinate of the bit node.
    pub fn bit_node(&self) -> usize {
        NODE_DOFS * (self.string.nodes() - 1)
    }

    /// The axial force the hook carries: minus the top drive's reaction (row i of I + F) along
    /// the hole axis at the top.
    pub fn hook_load(&self, reaction: impl Fn(usize) -> f64) -> f64 {
        -(0..3).map(|i| reaction(i) * self.top_axis[i]).sum::<f64>()
    }

    /// Hole axis at the top and at the bit.
    pub fn axes(&self) -> (Vec3, Vec3) {
        (Vec3::from(self.top_axis), self.bit_axis)
    }

    /// The bit's load at (q, q̇), adding it as an external force and its Jacobian if asked.
    fn add_bit_load(
        &mut self,
        q: &[f64],
        v: &[f64],
        forces: &mut [f64],
        tangent: Option<&mut Tangent<'_>>,
    ) {
        let state = self.bit_state(q, v);
        let Some(d) = self.drilling.as_mut() else {
            return;
        };
        let full = match (self.steady_bit_load, d.steady) {
            (true, Some(s)) => BitLoad::constant(s.wob, s.tob),
            _ => d.law.load(&d.cut, &state),
        };
        // Statics ramps every external load together, the bit's with the weight.
        let load = full.scaled(self.load_scale);
        d.load = load;
        let b = self.bit_node();
        // The rock pushes up the hole axis and resists the rotation: external −F_WOB T, −T_TOB.
        for i in 0..3 {
            forces[b + i] += load.wob * self.bit_axis[i];
        }
        forces[b + 3] += load.tob;
        let Some(t) = tangent else { return };
        let ff = FIRST_FREE;
        let pattern = self.string.pattern();
        for i in 0..3 {
            if let Some(p) = pattern.position(b + i - ff, b + 3 - ff) {
                t.values[p] += t.w * t.c_pos * load.dwob_dangle * self.bit_axis[i];
            }
        }
        if let Some(p) = pattern.position(b + 3 - ff, b + 3 - ff) {
            t.values[p] += t.w * (t.c_pos * load.dtob_dangle + t.c_vel * load.dtob_dspin);
        }
        // position = (r_bit − r_bit0)·T, so ∂position/∂r_bit = T.
        let axis = self.bit_axis;
        for j in 0..3 {
            for i in 0..3 {
                if let Some(p) = pattern.position(b + i - ff, b + j - ff) {
                    t.values[p] += t.w * t.c_pos * load.dwob_dposition * axis[i] * axis[j];
                }
            }
            if let Some(p) = pattern.position(b + 3 - ff, b + j - ff) {
                t.values[p] += t.w * t.c_pos * load.dtob_dposition * axis[j];
            }
        }
    }

    /// Freezes the Rayleigh damping C_e = α_m M_e + β_k K_e (Eq. 13) at configuration q, so that
    /// the damping force C q̇ and its Jacobian are exact and cheap. Call it at the start state
    /// (static equilibrium); rigid translation and rigid spin stay undamped by K.
    pub fn freeze_damping(&mut self, q: &[f64]) {
        let zero = [0.0; ELEMENT_DOFS];
        for (e, el) in self.string.elements.iter().enumerate() {
            let qe = self.string.gather(e, q);
            let (mut m, mut k) = (ElementMatrix::zeros(), ElementMatrix::zeros());
            let mut scratch = zero;
            el.add_inertia_tangent(&qe, &zero, &zero, [1.0, 0.0, 0.0], &mut scratch, &mut m);
            el.add_elastic_tangent(&qe, 1.0, &mut scratch, &mut k);
            self.damping[e] = m * self.params.rayleigh_alpha + k * self.params.rayleigh_beta;
        }
        self.damping_q = q.to_vec();
    }

    /// The force and torque the top drive exerts on the top node (r: 3, θ: 1, slope: 3), from
    /// the top node's rows of M q̈ + F = R at (q, q̇, q̈).
    pub fn top_reaction(&mut self, q: &[f64], v: &[f64], a: &[f64]) -> [f64; NODE_DOFS] {
        let n = self.dofs();
        let (mut inertia, mut forces) = (vec![0.0; n], vec![0.0; n]);
        self.evaluate(0.0, q, v, a, &mut inertia, &mut forces, None);
        std::array::from_fn(|i| inertia[i] + forces[i])
    }

    /// Kinetic, strain and gravitational potential energy at (q, q̇).
    pub fn energies(&self, q: &[f64], v: &[f64]) -> (f64, f64, f64) {
        let s = &self.string;
        let (mut kin, mut strain) = (0.0, 0.0);
        for (e, el) in s.elements.iter().enumerate() {
            let qe = s.gather(e, q);
            kin += el.kinetic_energy(&qe, &s.gather(e, v));
            strain += el.strain_energy(&qe);
        }
        let potential = -self.weight.iter().zip(q).map(|(w, x)| w * x).sum::<f64>();
        (kin, strain, potential)
    }
}

/// Where the hole the bit cuts begins (docs/drilling.md, "The hole the bit cuts"): below the
/// scenario's deepest section, or `gauge_length` above the bit for a gauge section.
fn cut_hole_top(hole: &Hole, sc: &Scenario) -> f64 {
    if sc.gauge_length > 0.0 {
        sc.bit_depth - sc.gauge_length
    } else {
        hole.sections()
            .iter()
            .map(|s| s.bottom)
            .fold(f64::NEG_INFINITY, f64::max)
    }
}

/// Buoyed weight per length of element e, a pipe filled with and immersed in mud (docs/physics.md,
/// "Energies, mass and forces").
fn buoyed_weight(string: &DrillString, e: usize, params: &StringParams) -> f64 {
    let el = &string.elements[e];
    let id = string.sections[string.element_section[e]].id;
    let steel = std::f64::consts::PI * (el.props.outer_radius.powi(2) - id * id / 4.0);
    (el.props.mass - params.mud_density * steel) * params.gravity
}

impl Model {
    /// [`Dynamics::evaluate`] with the closed-form residual kernels, or with `DUAL` the
    /// dual-number element and contact forces of [`ReferenceKernels`].
    fn assemble<const DUAL: bool>(
        &mut self,
        q: &[f64],
        v: &[f64],
        a: &[f64],
        inertia: &mut [f64],
        forces: &mut [f64],
        mut tangent: Option<Tangent<'_>>,
    ) {
        inertia.fill(0.0);
        // External weight and nodal loads first, the element forces are added to them.
        let scale = self.load_scale;
        for ((f, w), l) in forces.iter_mut().zip(&self.weight).zip(&self.nodal_loads) {
            *f = -scale * (w + l);
        }
        let s = &self.string;
        for (e, el) in s.elements.iter().enumerate() {
            let (qe, ve, ae) = (s.gather(e, q), s.gather(e, v), s.gather(e, a));
            let mut fi = [0.0; ELEMENT_DOFS];
            let mut fe = [0.0; ELEMENT_DOFS];
            let c = &self.damping[e];
            if let Some(t) = tangent.as_mut() {
                let mut k = ElementMatrix::zeros();
                el.add_inertia_tangent(&qe, &ve, &ae, [t.c_acc, t.c_vel, t.c_pos], &mut fi, &mut k);
                el.add_elastic_tangent(&qe, t.w * t.c_pos, &mut fe, &mut k);
                k += c * (t.w * t.c_vel);
                s.scatter_matrix(e, &k, t.values);
            } else if DUAL {
                el.add_inertia_force_dual(&qe, &ve, &ae, &mut fi);
                el.add_elastic_force_dual(&qe, &mut fe);
            } else {
                el.add_forces(&qe, &ve, &ae, &mut fi, &mut fe);
            }
            let damping = c * nalgebra::SVector::<f64, ELEMENT_DOFS>::from(ve);
            for (f, d) in fe.iter_mut().zip(damping.iter()) {
                *f += d;
            }
            s.scatter(e, &fi, inertia);
            s.scatter(e, &fe, forces);
        }
        if let Some(imbalance) = self.imbalance.as_ref().filter(|_| !self.steady_bit_load) {
            let jac = tangent
                .as_mut()
                .map(|t| (&mut *t.values, [t.c_acc, t.c_vel, t.c_pos]));
            imbalance.add_inertia(&self.string, (q, v, a), inertia, jac);
        }
        for &(node, moment) in &self.nodal_moments {
            add_moment(
                node,
                &(moment * scale),
                q,
                forces,
                tangent.as_mut(),
                self.pattern(),
            );
        }
        if let Some(contact) = &mut self.contact {
            let jac = tangent
                .as_mut()
                .map(|t| (&mut *t.values, t.w * t.c_vel, t.w * t.c_pos));
            contact.add_loads::<DUAL>(&self.string, q, v, forces, jac);
        }
        self.add_bit_load(q, v, forces, tangent.as_mut());
    }
}

impl Dynamics for Model {
    fn dofs(&self) -> usize {
        self.string.dofs()
    }

    fn first_free(&self) -> usize {
        FIRST_FREE
    }

    fn pattern(&self) -> &SparsePattern {
        self.string.pattern()
    }

    fn drive(&self, _t: f64, h: f64, q: &mut [f64], v: &mut [f64], a: &mut [f64]) {
        for i in 0..3 {
            q[i] += self.top.feed * h * self.top_axis[i];
            v[i] = self.top.feed * self.top_axis[i];
        }
        q[3] += self.top.speed * h;
        v[3] = self.top.speed;
        v[4..FIRST_FREE].fill(0.0);
        a[..FIRST_FREE].fill(0.0);
    }

    fn evaluate(
        &mut self,
        _t: f64,
        q: &[f64],
        v: &[f64],
        a: &[f64],
        inertia: &mut [f64],
        forces: &mut [f64],
        tangent: Option<Tangent<'_>>,
    ) {
        self.assemble::<false>(q, v, a, inertia, forces, tangent);
    }

    fn begin_step(&mut self, q: &[f64]) {
        if let Some(contact) = &mut self.contact {
            contact.update_geometry(&self.string, &self.path, q);
        }
        let b = self.bit_node();
        let md = self.path.project_near(
            &Vec3::new(q[b], q[b + 1], q[b + 2]),
            *self.string.node_md.last().unwrap_or(&0.0),
        );
        self.bit_axis = self.path.at(md).tangent;
    }

    fn end_step(&mut self, step: &StepEnd<'_>) {
        if let Some(c) = self.contact.as_mut() {
            c.record_maxima();
        }
        let state = self.bit_state(step.q, step.v);
        let hook_load = self.hook_load(|i| step.inertia[i] + step.forces[i]);
        if let Some(d) = self.drilling.as_mut()
            && let Some(feed) = d.end_step(step.t, step.h, &state, hook_load)
        {
            self.top.feed = feed;
        }
    }

    fn checkpoint(&mut self) {
        if let Some(d) = self.drilling.as_mut() {
            d.checkpoint();
        }
    }

    fn rollback(&mut self) {
        if let Some(d) = self.drilling.as_mut() {
            d.rollback();
            if let Some(a) = d.autodriller {
                self.top.feed = a.velocity;
            }
        }
    }

    fn set_load_scale(&mut self, scale: f64) {
        self.load_scale = scale;
    }
}

/// The model evaluated as before the closed-form kernels and the geometry caching: element and
/// contact forces by dual numbers, every contact point's section looked up at every step. The
/// benchmark's unoptimised reference (`bench --compare`); the solver drives it like the model.
pub struct ReferenceKernels<'a>(&'a mut Model);

impl<'a> ReferenceKernels<'a> {
    /// The model with its contact's sections no longer kept between steps.
    pub fn new(model: &'a mut Model) -> Self {
        if let Some(c) = model.contact.as_mut() {
            c.slack = 0.0;
        }
        ReferenceKernels(model)
    }
}

impl Dynamics for ReferenceKernels<'_> {
    fn dofs(&self) -> usize {
        self.0.dofs()
    }

    fn first_free(&self) -> usize {
        self.0.first_free()
    }

    fn pattern(&self) -> &SparsePattern {
        self.0.pattern()
    }

    fn drive(&self, t: f64, h: f64, q: &mut [f64], v: &mut [f64], a: &mut [f64]) {
        self.0.drive(t, h, q, v, a);
    }

    fn evaluate(
        &mut self,
        _t: f64,
        q: &[f64],
        v: &[f64],
        a: &[f64],
        inertia: &mut [f64],
        forces: &mut [f64],
        tangent: Option<Tangent<'_>>,
    ) {
        self.0.assemble::<true>(q, v, a, inertia, forces, tangent);
    }

    fn begin_step(&mut self, q: &[f64]) {
        self.0.begin_step(q);
    }

    fn end_step(&mut self, step: &StepEnd<'_>) {
        self.0.end_step(step);
    }

    fn checkpoint(&mut self) {
        self.0.checkpoint();
    }

    fn rollback(&mut self) {
        self.0.rollback();
    }

    fn set_load_scale(&mut self, scale: f64) {
        self.0.set_load_scale(scale);
    }
}

/// A moment M on a node's cross-section does virtual work M·δφ with δφ = t × δt, so its
/// generalized force on the slope a = r' is Q = M × a/|a|² (docs/physics.md, "Energies, mass and
/// forces"; part of the paper's external load Q_o).
/// The top node is clamped, so a moment there goes straight into the support and is skipped.
fn add_moment(
    node: usize,
    m: &Vec3,
    q: &[f64],
    forces: &mut [f64],
    tangent: Option<&mut Tangent<'_>>,
    pattern: &SparsePattern,
) {
    if node == 0 {
        return;
    }
    let base = NODE_DOFS * node + 4;
    let a = Vec3::new(q[base], q[base + 1], q[base + 2]);
    let aa = a.norm_squared();
    let mxa = m.cross(&a);
    for i in 0..3 {
        forces[base + i] -= mxa[i] / aa;
    }
    let Some(t) = tangent else { return };
    // ∂Q/∂a = [M]× / |a|² − 2 (M × a) aᵀ / |a|⁴
    let dq = m.cross_matrix() / aa - mxa * a.transpose() * (2.0 / (aa * aa));
    for j in 0..3 {
        for i in 0..3 {
            if let Some(p) = pattern.position(base + i - FIRST_FREE, base + j - FIRST_FREE) {
                t.values[p] -= t.w * t.c_pos * dq[(i, j)];
            }
        }
    }
}

/// The operator's commands (docs/fmi.md, "Inputs").
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Inputs {
    /// Top-drive angular speed (rad/s).
    pub top_drive_speed: f64,
    /// Static weight on bit W0 (N).
    pub wob_setpoint: f64,
    /// Downward feed velocity of the string top (m/s).
    pub block_velocity: f64,
}

impl Default for Inputs {
    /// 60 rpm, 100 kN, 3.5 mm/s: the FMI inputs' start values ([`crate::constants`]).
    fn default() -> Self {
        use crate::constants as c;
        Inputs {
            top_drive_speed: c::TOP_DRIVE_SPEED.start,
            wob_setpoint: c::WOB_SETPOINT.start,
            block_velocity: c::BLOCK_VELOCITY.start,
        }
    }
}

/// The observable state (docs/fmi.md, "Outputs"), SI.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Outputs {
    pub bit_depth: f64,
    pub bit_axial_velocity: f64,
    pub bit_rotation_angle: f64,
    pub bit_angular_velocity: f64,
    pub bit_north: f64,
    pub bit_east: f64,
    pub bit_tvd: f64,
    pub weight_on_bit: f64,
    pub torque_on_bit: f64,
    pub surface_torque: f64,
    pub hook_load: f64,
    pub max_contact_force: f64,
    pub max_friction_force: f64,
    pub max_penetration: f64,
    /// Measured depth of the hole bottom (m).
    pub hole_depth: f64,
    /// The top of the string's feed velocity: the autodriller's or the block velocity (m/s).
    pub feed_velocity: f64,
    /// Internal integrator steps since the start.
    pub steps_taken: f64,
    pub drilling: DrillingOutputs,
}

impl Model {
    /// The model of a scenario (string along the well, hole, contact, bit) and its stress-free
    /// reference coordinates.
    pub fn from_scenario(sc: &Scenario) -> Result<(Model, Vec<f64>), String> {
        let stations: Vec<Station> = sc
            .stations()
            .iter()
            .map(|s| Station::from_degrees(s.md, s.inc_deg, s.azi_deg))
            .collect();
        let path = WellPath::from_survey(&stations).map_err(|e| e.to_string())?;
        let sections: Vec<SectionSpec> = sc
            .string
            .iter()
            .map(|s| SectionSpec {
                name: s.name.clone(),
                od: s.od,
                id: s.id,
                length: s.length,
                mass_per_length: s.mass_per_length,
                inertia_per_length: s.inertia_per_length,
            })
            .collect();
        let material = Material {
            youngs_modulus: sc.material.youngs_modulus,
            poisson_ratio: sc.material.poisson_ratio,
            density: sc.material.density,
        };
        let string = DrillString::mesh(
            &sections,
            &material,
            &path,
            sc.bit_depth,
            sc.mesh.max_element_length,
        )?;
        let q = string.reference_coordinates(&path);
        let hole = Hole::new(
            sc.hole
                .iter()
                .map(|h| HoleSection {
                    top: h.top,
                    bottom: h.bottom,
                    shape: match (h.diameter, h.major, h.minor) {
                        (Some(d), _, _) => Shape::Circle { radius: d / 2.0 },
                        (_, Some(a), Some(b)) => Shape::Ellipse {
                            a: a / 2.0,
                            b: b / 2.0,
                            orientation: h.orientation_deg.unwrap_or(0.0).to_radians(),
                        },
                        _ => unreachable!("validated: a hole section is a circle or an ellipse"),
                    },
                })
                .collect(),
        )?;
        let cut_top = cut_hole_top(&hole, sc);
        let hole = hole.with_gauge(cut_top, sc.string.last().map_or(0.0, |s| s.od) / 2.0)?;
        let params = StringParams {
            gravity: GRAVITY,
            mud_density: sc.mud.density,
            rayleigh_alpha: sc.damping.rayleigh_alpha,
            rayleigh_beta: sc.damping.rayleigh_beta,
        };
        let contact = ContactParams {
            stiffness: sc.contact.stiffness,
            exponent: sc.contact.exponent,
            damping: sc.contact.damping,
            hc_damping: sc.contact.hc_damping,
            friction: sc.friction.coefficient,
            slip_velocity: sc.friction.slip_velocity,
            points_per_element: sc.contact.points_per_element,
            ellipse_search: sc.contact.ellipse_search,
        };
        let b = &sc.bit;
        let paper = PaperBit {
            kf: b.kf,
            x0: b.x0,
            mu: b.mu,
            alpha1: b.alpha1,
            alpha2: b.alpha2,
        };
        let mut model = Model::new(string, &path, params).with_contact(hole, contact);
        model.imbalance = Imbalance::new(&model.string, &path, |i| sc.string[i].eccentricity);
        let law: Box<dyn BitLaw> = match b.law {
            BitLawKind::Prescribed => Box::new(paper),
            BitLawKind::Formation => Box::new(FormationBit {
                paper,
                drillability: b.drillability,
            }),
            BitLawKind::Detournay => Box::new(DetournayBit {
                radius: model.bit_radius(),
                specific_energy: b.rock_specific_energy,
                cutting_force_ratio: b.cutting_force_ratio,
                contact_stress: b.contact_stress,
                wear_length: b.wear_length,
                wear_friction: b.wear_friction,
                geometry: b.bit_geometry,
                blades: b.blades,
            }),
        };
        model = model.with_bit(law, 0.0);
        if sc.feed.autodriller {
            model = model.with_autodriller(sc.feed.max_block_velocity);
        }
        if let Some(d) = model.drilling.as_mut() {
            d.ssi_window = sc.feed.ssi_window;
        }
        Ok((model, q))
    }

    /// The operator's commands in effect.
    pub fn inputs(&self) -> Inputs {
        Inputs {
            top_drive_speed: self.top.speed,
            wob_setpoint: self.wob_setpoint,
            block_velocity: self.block_velocity,
        }
    }

    /// Applies the operator's commands; the block velocity feeds the string unless the
    /// autodriller does.
    pub fn set_inputs(&mut self, inputs: &Inputs) {
        self.top.speed = inputs.top_drive_speed;
        self.block_velocity = inputs.block_velocity;
        self.wob_setpoint = inputs.wob_setpoint;
        match self.drilling.as_ref().and_then(|d| d.autodriller) {
            Some(a) => self.top.feed = a.velocity,
            None => self.top.feed = inputs.block_velocity,
        }
    }

    /// The soft-string guess for statics at the velocities v: the string stretched along its
    /// path by the tension N(s) = (buoyed weight below s along the hole axis) − WOB, and twisted
    /// by the bit torque. From the stress-free state a 6 km string has almost no lateral
    /// stiffness, and the first Newton step would throw the bit kilometres sideways.
    pub fn soft_string_guess(&self, q: &mut [f64]) {
        let s = &self.string;
        let n = s.nodes();
        let mean = self.drilling.as_ref().and_then(|d| d.steady);
        let wob = mean.map_or(0.0, |m| m.wob);
        // Axial force at each node from the bottom up.
        let mut tension = vec![0.0; n];
        tension[n - 1] = -wob;
        for e in (0..n - 1).rev() {
            let el = &s.elements[e];
            let t = self.path.at(s.node_md[e] + el.le / 2.0).tangent;
            let w = buoyed_weight(s, e, &self.params);
            tension[e] = tension[e + 1] + w * el.le * t.z;
        }
        let strain = |i: usize| {
            let e = i.min(n - 2);
            tension[i] / s.elements[e].props.ea
        };
        // Stretched length of each element, and how far the stretch moves the bit.
        let stretched: Vec<f64> = (0..n - 1)
            .map(|e| s.elements[e].le * (1.0 + 0.5 * (strain(e) + strain(e + 1))))
            .collect();
        let total: f64 = stretched.iter().sum();
        let (length, _) = s.length_and_mass();
        // With the bit on bottom the top drive holds the string so that the stretched string
        // ends at the bit depth; hanging free, the top stays where it is.
        let mut md = if self.drilling.is_some() {
            s.node_md[0] - (total - length)
        } else {
            s.node_md[0]
        };
        for i in 0..n {
            if i > 0 {
                md += stretched[i - 1];
            }
            let p = self.path.at(md);
            for k in 0..3 {
                q[NODE_DOFS * i + k] = p.position[k];
                if i > 0 {
                    q[NODE_DOFS * i + 4 + k] = p.tangent[k] * (1.0 + strain(i));
                }
            }
        }
        q[6] = 1.0 + strain(0);
        if let Some(m) = mean {
            let torque = m.tob;
            for i in 1..n {
                let el = &s.elements[i - 1];
                q[NODE_DOFS * i + 3] = q[NODE_DOFS * (i - 1) + 3] - torque * el.le / el.props.gj;
            }
        }
    }

    /// The velocity field of steady drilling: every node spinning at the top-drive speed and
    /// moving down its path tangent at the feed velocity.
    pub fn steady_velocity(&self) -> Vec<f64> {
        let mut v = vec![0.0; self.dofs()];
        for (i, &md) in self.string.node_md.iter().enumerate() {
            let t = self.path.at(md).tangent;
            for k in 0..3 {
                v[NODE_DOFS * i + k] = self.top.feed * t[k];
            }
            v[NODE_DOFS * i + 3] = self.top.speed;
        }
        v
    }
}

/// Everything a run's future depends on, for FMU state save/restore and serialization.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SavedState {
    pub hht: solver::HhtState,
    pub inputs: Inputs,
    pub bit_angle0: f64,
    pub starts: [[f64; 3]; 2],
    pub start_md: f64,
    pub drilling: Option<DrillingState>,
    #[serde(with = "crate::packed_floats")]
    pub damping_q: Vec<f64>,
    #[serde(with = "crate::packed_floats")]
    pub contact_md: Vec<f64>,
    pub contact: Vec<crate::contact::ContactState>,
    #[serde(with = "crate::packed_floats::arrays")]
    pub contact_maxima: Vec<[f64; 3]>,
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
    pub model: Model,
    pub hht: Hht,
    /// Largest internal step (s).
    pub internal_step: f64,
}

impl Simulation {
    /// Starts at (q0, q̇0), damping frozen at q0.
    pub fn new(
        mut model: Model,
        q0: &[f64],
        v0: &[f64],
        params: HhtParams,
        internal_step: f64,
    ) -> Result<Self, StepError> {
        model.freeze_damping(q0);
        let b = model.bit_node();
        model.bit_angle0 = q0[b + 3];
        let bit = Vec3::new(q0[b], q0[b + 1], q0[b + 2]);
        model.starts = [Vec3::new(q0[0], q0[1], q0[2]), bit];
        let md_hint = *model.string.node_md.last().unwrap_or(&0.0);
        model.start_md = model.path.project_near(&bit, md_hint);
        model.begin_step(q0);
        let state = model.bit_state(q0, v0);
        if let Some(d) = model.drilling.as_mut() {
            d.start(0.0, &state);
        }
        let hht = Hht::new(&mut model, 0.0, q0, v0, params)?;
        let hook_load = model.hook_load(|i| hht.reaction(i));
        if let Some(d) = model.drilling.as_mut() {
            let steady = d.steady.unwrap_or_default();
            if let Some(a) = d.autodriller.as_mut() {
                a.start(hook_load, steady.wob, steady.rop);
            }
            d.checkpoint();
        }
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
    ) -> Result<Self, String> {
        Simulation::start(StartKind::Steady, model, q, params, internal_step)
    }

    /// Starts as `how` says: [`Simulation::steady`], or released at rest (docs/physics.md, "The
    /// start at rest"): the string on the well's centre line, stretched by the soft-string
    /// tension of steady drilling so that the bit rests on bottom with the steady WOB, untwisted,
    /// every velocity zero; from t = 0 the top drive turns at its speed and the feed runs at the
    /// steady ROP; damping is frozen at the start.
    pub fn start(
        how: StartKind,
        mut model: Model,
        mut q: Vec<f64>,
        params: HhtParams,
        internal_step: f64,
    ) -> Result<Self, String> {
        model.steady_drilling()?;
        let untwisted: Vec<f64> = q.iter().skip(3).step_by(NODE_DOFS).copied().collect();
        model.soft_string_guess(&mut q);
        let v = match how {
            StartKind::Steady => {
                let v = model.steady_velocity();
                model.freeze_damping(&q);
                model.steady_bit_load = true;
                // The paper's ellipse search jumps between walls, which Newton cannot follow
                // through the load steps: the equilibrium is found with the nearest wall, the
                // run goes on with the search asked for.
                let search = model.contact.as_mut().map(|c| {
                    std::mem::replace(&mut c.params.ellipse_search, EllipseSearch::Nearest)
                });
                let statics = solver::solve_statics(&mut model, 0.0, &mut q, &v, 1.0);
                if let (Some(c), Some(search)) = (model.contact.as_mut(), search) {
                    c.params.ellipse_search = search;
                }
                model.steady_bit_load = false;
                statics.map_err(|e| e.to_string())?;
                v
            }
            StartKind::Rest => {
                for (theta, &t0) in q.iter_mut().skip(3).step_by(NODE_DOFS).zip(&untwisted) {
                    *theta = t0;
                }
                vec![0.0; model.dofs()]
            }
        };
        Simulation::new(model, &q, &v, params, internal_step).map_err(|e| e.to_string())
    }

    /// A scenario's run at the given inputs, started as the scenario's `start` says.
    pub fn from_scenario(sc: &Scenario, inputs: &Inputs) -> Result<Self, String> {
        let (mut model, q) = Model::from_scenario(sc)?;
        model.set_inputs(inputs);
        let params = HhtParams {
            tol: sc.solver.tolerance,
            step_tolerance: sc.solver.step_tolerance,
            ..HhtParams::with_alpha(sc.solver.hht_alpha)
        };
        Simulation::start(sc.start, model, q, params, sc.solver.internal_step)
    }

    /// The run's state.
    pub fn save(&self) -> SavedState {
        let m = &self.model;
        let (contact_md, contact, contact_maxima) =
            m.contact.as_ref().map(|c| c.save()).unwrap_or_default();
        SavedState {
            hht: self.hht.save(),
            inputs: m.inputs(),
            bit_angle0: m.bit_angle0,
            starts: m.starts.map(|v| [v.x, v.y, v.z]),
            start_md: m.start_md,
            drilling: m.drilling.as_ref().map(Drilling::save),
            damping_q: m.damping_q.clone(),
            contact_md,
            contact,
            contact_maxima,
        }
    }

    /// Restores a saved run of the same model: stepping on repeats the original bit for bit.
    pub fn restore(&mut self, s: &SavedState) -> Result<(), String> {
        let m = &mut self.model;
        if s.damping_q.len() != m.dofs() {
            return Err(format!(
                "saved state is of a model with {} coordinates, this one has {}",
                s.damping_q.len(),
                m.dofs()
            ));
        }
        if let Some(c) = m.contact.as_mut() {
            c.restore(&s.contact_md, &s.contact, &s.contact_maxima)?;
            c.relocate(&m.path);
        }
        if m.damping_q != s.damping_q {
            m.freeze_damping(&s.damping_q);
        }
        match (m.drilling.as_mut(), &s.drilling) {
            (Some(d), Some(saved)) => d.restore(saved)?,
            (None, None) => {}
            _ => return Err("saved state: drilling and not drilling models differ".into()),
        }
        m.set_inputs(&s.inputs);
        m.bit_angle0 = s.bit_angle0;
        m.starts = s.starts.map(Vec3::from);
        m.start_md = s.start_md;
        self.hht.restore(&s.hht).map_err(|e| e.to_string())
    }

    /// Advances by h with internal steps no longer than `internal_step`.
    pub fn step(&mut self, h: f64) -> Result<(), StepError> {
        self.hht.advance(&mut self.model, h, self.internal_step)
    }

    /// A probe on the material point of the string at measured depth `md` at the start.
    pub fn probe(&self, md: f64) -> Option<Probe> {
        let s = &self.model.string;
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
        let ve = self.model.string.gather(p.element, self.hht.v());
        let v = Vec3::from(p.at.centre(&ve));
        let spin = p.at.angle(&ve);
        [
            v.dot(&p.axes[0]),
            v.dot(&p.axes[1]),
            v.dot(&p.axes[2]),
            spin,
        ]
    }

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
        let md_hint = *m.string.node_md.last().unwrap_or(&0.0);
        let states = m.contact.as_ref().map_or(&[][..], |c| c.states());
        let max_of = |f: fn(&crate::contact::ContactState) -> f64| {
            states.iter().map(f).fold(0.0_f64, f64::max)
        };
        let bit = m.bit_state(q, v);
        let (load, drilling) = m
            .drilling
            .as_ref()
            .map_or_else(Default::default, |d| (d.load, d.outputs(&bit)));
        Outputs {
            bit_depth: m.path().project_near(&pos, md_hint),
            bit_axial_velocity: vel.dot(&bit_axis),
            bit_rotation_angle: q[b + 3] - m.bit_angle0,
            bit_angular_velocity: v[b + 3],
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
            hole_depth: m.start_md + drilling.bottom,
            feed_velocity: m.top.feed,
            steps_taken: self.hht.steps_taken() as f64,
            drilling,
        }
    }
}
