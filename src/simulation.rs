//! The system: the meshed string with gravity, nodal loads, Rayleigh damping, wall contact, the
//! bit and the driven top node; its static equilibrium, `step(h)` with internal sub-steps, and
//! the outputs (DESIGN.md §2, §3).

use crate::beam::{ELEMENT_DOFS, ElementMatrix, NODE_DOFS};
use crate::bit::{BitLaw, BitLoad, BitState};
use crate::contact::{ContactParams, WallContact};
use crate::solver::{self, Dynamics, Hht, HhtParams, SparsePattern, StepError, Tangent};
use crate::string::{DrillString, FIRST_FREE};
use crate::well::Hole;
use crate::well::{Vec3, WellPath};

/// Standard gravity (m/s²).
pub const GRAVITY: f64 = 9.80665;

/// Model constants of the string itself (DESIGN.md §2 parameter table).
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
    fn default() -> Self {
        StringParams {
            gravity: GRAVITY,
            mud_density: 0.0,
            rayleigh_alpha: 0.017,
            rayleigh_beta: 5e-5,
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
    /// The bit–rock law acting on the last node, if drilling.
    pub bit: Option<Box<dyn BitLaw>>,
    /// Static weight on bit W0 (N) for the bit law.
    pub wob_setpoint: f64,
    /// The bit's last load.
    pub bit_load: BitLoad,
    path: WellPath,
    weight: Vec<f64>,
    damping: Vec<ElementMatrix>,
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
            // Buoyed weight per length of a pipe filled with and immersed in mud (DESIGN.md §3.2).
            let steel =
                std::f64::consts::PI * el.props.outer_radius.powi(2) - inner_area(&string, e);
            let w = (el.props.mass - params.mud_density * steel) * params.gravity;
            string.scatter(e, &el.distributed_load([0.0, 0.0, w]), &mut weight);
        }
        let t = path.at(string.node_md[0]).tangent;
        let bit_axis = path.at(*string.node_md.last().unwrap_or(&0.0)).tangent;
        Model {
            damping: vec![ElementMatrix::zeros(); string.elements.len()],
            nodal_loads: vec![0.0; n],
            nodal_moments: Vec::new(),
            contact: None,
            bit: None,
            wob_setpoint: 0.0,
            bit_load: BitLoad {
                wob: 0.0,
                tob: 0.0,
                dwob_dangle: 0.0,
                dtob_dangle: 0.0,
                dtob_dspin: 0.0,
            },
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

    /// Puts the bit on bottom with a bit–rock law and a WOB setpoint W0.
    pub fn with_bit(mut self, law: Box<dyn BitLaw>, wob_setpoint: f64) -> Self {
        self.bit = Some(law);
        self.wob_setpoint = wob_setpoint;
        self
    }

    pub fn path(&self) -> &WellPath {
        &self.path
    }

    /// Index of the first coordinate of the bit node.
    pub fn bit_node(&self) -> usize {
        NODE_DOFS * (self.string.nodes() - 1)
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
        let Some(law) = &self.bit else { return };
        let b = self.bit_node();
        let load = law.load(&BitState {
            angle: q[b + 3],
            spin: v[b + 3],
            wob_setpoint: self.wob_setpoint * self.load_scale,
        });
        self.bit_load = load;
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

fn inner_area(string: &DrillString, e: usize) -> f64 {
    let id = string.sections[string.element_section[e]].id;
    std::f64::consts::PI * id * id / 4.0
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
        mut tangent: Option<Tangent<'_>>,
    ) {
        inertia.fill(0.0);
        forces.fill(0.0);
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
            } else {
                el.add_inertia_force(&qe, &ve, &ae, &mut fi);
                el.add_elastic_force(&qe, &mut fe);
            }
            for i in 0..ELEMENT_DOFS {
                fe[i] += (0..ELEMENT_DOFS).map(|j| c[(i, j)] * ve[j]).sum::<f64>();
            }
            s.scatter(e, &fi, inertia);
            s.scatter(e, &fe, forces);
        }
        let scale = self.load_scale;
        for ((f, w), l) in forces.iter_mut().zip(&self.weight).zip(&self.nodal_loads) {
            *f -= scale * (w + l);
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
            contact.add_loads(&self.string, q, v, forces, jac);
        }
        self.add_bit_load(q, v, forces, tangent.as_mut());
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

    fn set_load_scale(&mut self, scale: f64) {
        self.load_scale = scale;
    }
}

/// A moment M on a node's cross-section does virtual work M·δφ with δφ = t × δt, so its
/// generalized force on the slope a = r' is Q = M × a/|a|² (DESIGN.md §3.2, external load Q_o).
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
        let hht = Hht::new(&mut model, 0.0, q0, v0, params)?;
        Ok(Simulation {
            model,
            hht,
            internal_step,
        })
    }

    /// Starts at rest in static equilibrium under the model's loads, from the configuration q.
    pub fn at_rest(
        model: Model,
        q: Vec<f64>,
        params: HhtParams,
        internal_step: f64,
    ) -> Result<Self, String> {
        let v = vec![0.0; q.len()];
        Simulation::steady(model, q, v, params, internal_step)
    }

    /// Starts in the equilibrium of motion with the velocity field `v` (e.g. steady rotation at
    /// the top-drive speed and feed), from the configuration q; damping is frozen there.
    pub fn steady(
        mut model: Model,
        mut q: Vec<f64>,
        v: Vec<f64>,
        params: HhtParams,
        internal_step: f64,
    ) -> Result<Self, String> {
        model.freeze_damping(&q);
        solver::solve_statics(&mut model, 0.0, &mut q, &v, 0.25).map_err(|e| e.to_string())?;
        Simulation::new(model, &q, &v, params, internal_step).map_err(|e| e.to_string())
    }

    /// Advances by h with internal steps no longer than `internal_step`.
    pub fn step(&mut self, h: f64) -> Result<(), StepError> {
        self.hht.advance(&mut self.model, h, self.internal_step)
    }

    pub fn time(&self) -> f64 {
        self.hht.time()
    }
}
