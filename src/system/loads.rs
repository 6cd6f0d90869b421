//! The model's loads (docs/physics.md, "Energies, mass and forces"): inertia, elastic and frozen
//! Rayleigh damping forces per element, the buoyed weight, nodal loads and moments, wall contact,
//! mass imbalance and the bit, assembled with their exact Jacobian into [`Dynamics::evaluate`];
//! the model's energies and the top drive's reaction.

use super::{Model, StringParams};
use crate::beam::{ELEMENT_DOFS, ElementMatrix, NODE_DOFS, THETA};
use crate::bit::BitLoad;
use crate::solver::{Dynamics, SparsePattern, StepEnd, Tangent};
use crate::string::{DrillString, FIRST_FREE};
use crate::well::Vec3;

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
        pulp::Arch::new().dispatch(ElementLoads::<DUAL> {
            string: &self.string,
            damping: &self.damping,
            rates: [q, v, a],
            inertia,
            forces,
            tangent: tangent.as_mut(),
        });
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
        self.add_motor_load(q, v, a, inertia, forces, tangent.as_mut());
    }

    /// The bit's load at (q, q̇), adding it as an external force and its Jacobian if asked.
    /// Below a mud motor the bit turns with the housing and the rotor: its torque acts on both
    /// angles, and its load depends on both.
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
            _ => d.law.load(&d.state.cut, &state),
        };
        // Statics ramps every external load together, the bit's with the weight.
        let load = full.scaled(self.load_scale);
        d.state.load = load;
        let b = self.bit_node();
        let both = [b + 3, self.string.motor().map_or(0, |(r, _)| r)];
        let turns = &both[..1 + usize::from(self.string.motor().is_some())];
        // The rock pushes up the hole axis and resists the rotation: external −F_WOB T, −T_TOB.
        for i in 0..3 {
            forces[b + i] += load.wob * self.bit_axis[i];
        }
        for &k in turns {
            forces[k] += load.tob;
        }
        let Some(t) = tangent else { return };
        let ff = FIRST_FREE;
        let pattern = self.string.pattern();
        let mut add = |row: usize, col: usize, x: f64| {
            if let Some(p) = pattern.position(row - ff, col - ff) {
                t.values[p] += t.w * x;
            }
        };
        let axis = self.bit_axis;
        for &col in turns {
            for i in 0..3 {
                add(b + i, col, t.c_pos * load.dwob_dangle * axis[i]);
            }
            for &row in turns {
                add(
                    row,
                    col,
                    t.c_pos * load.dtob_dangle + t.c_vel * load.dtob_dspin,
                );
            }
        }
        // position = (r_bit − r_bit0)·T, so ∂position/∂r_bit = T.
        for j in 0..3 {
            for i in 0..3 {
                add(
                    b + i,
                    b + j,
                    t.c_pos * load.dwob_dposition * axis[i] * axis[j],
                );
            }
            for &row in turns {
                add(row, b + j, t.c_pos * load.dtob_dposition * axis[j]);
            }
        }
    }

    /// The mud motor's rotor (docs/physics.md, "The mud motor", \[M1\]–\[M3\]): its inertia, on the
    /// housing's and its own angle alike since it turns with both, and the motor's torque T on
    /// its own angle (the torque and its reaction on the housing do no work on the housing's
    /// angle). Statics holds the rotor angle, which has no stiffness, where it is: its steady
    /// state is a speed.
    fn add_motor_load(
        &self,
        q: &[f64],
        v: &[f64],
        a: &[f64],
        inertia: &mut [f64],
        forces: &mut [f64],
        tangent: Option<&mut Tangent<'_>>,
    ) {
        let Some((r, motor)) = self.string.motor() else {
            return;
        };
        let b = self.bit_node() + 3;
        let j = motor.rotor_inertia;
        let spin = j * (a[b] + a[r]);
        inertia[b] += spin;
        inertia[r] += spin;
        let torque = motor.torque(self.flow_rate, v[r]);
        forces[r] -= torque.torque;
        let hold = self.rotor_hold();
        forces[r] += hold * q[r];
        let Some(t) = tangent else { return };
        let ff = FIRST_FREE;
        let pattern = self.string.pattern();
        for (row, col) in [(b, b), (b, r), (r, b), (r, r)] {
            if let Some(p) = pattern.position(row - ff, col - ff) {
                t.values[p] += t.c_acc * j;
            }
        }
        if let Some(p) = pattern.position(r - ff, r - ff) {
            t.values[p] += t.w * (t.c_pos * hold - t.c_vel * torque.d_speed);
        }
    }

    /// The stiffness (N·m/rad) with which statics holds a motor's rotor angle: the last
    /// element's torsional stiffness, on the matrix's scale; 0 in the dynamics.
    fn rotor_hold(&self) -> f64 {
        match (self.steady_bit_load, self.string.elements.last()) {
            (true, Some(el)) => el.props.gj / el.le,
            _ => 0.0,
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
        if let Some((r, motor)) = s.motor() {
            let spin = v[self.bit_node() + 3] + v[r];
            kin += 0.5 * motor.rotor_inertia * spin * spin;
        }
        let potential = -self.weight.iter().zip(q).map(|(w, x)| w * x).sum::<f64>();
        (kin, strain, potential)
    }
}

/// Buoyed weight per length of element e, a pipe filled with and immersed in mud (docs/physics.md,
/// "Energies, mass and forces").
pub(super) fn buoyed_weight(string: &DrillString, e: usize, params: &StringParams) -> f64 {
    let el = &string.elements[e];
    let id = string.sections[string.element_section[e]].id;
    let steel = std::f64::consts::PI * (el.props.outer_radius.powi(2) - id * id / 4.0);
    (el.props.mass - params.mud_density * steel) * params.gravity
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

    fn is_free_rotation(&self, i: usize) -> bool {
        i % NODE_DOFS == THETA[0]
    }

    fn drive(&self, _t: f64, h: f64, q: &mut [f64], v: &mut [f64], a: &mut [f64]) {
        self.top.drive(h, q, v, a, FIRST_FREE);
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
            c.commit_stick(&self.string, step.q, step.v);
            c.record_maxima();
        }
        let state = self.bit_state(step.q, step.v);
        let measured = self.measured(|i| step.inertia[i] + step.forces[i], step.v);
        let target = (self.wob_setpoint, &self.setpoints);
        if let Some(d) = self.drilling.as_mut() {
            let released = (!self.top.autodriller).then_some(self.top.feed());
            d.end_step(step.t, step.h, &state, &measured, target, released);
            // The autodriller's new command is the feed if it is engaged; a block-velocity
            // feed changes only with the inputs.
            self.top.follow(d.state.autodriller.as_ref());
        }
    }

    fn checkpoint(&mut self) {
        let mut backup = std::mem::take(&mut self.backup);
        self.save_step(&mut backup);
        self.backup = backup;
    }

    fn rollback(&mut self) {
        let backup = std::mem::take(&mut self.backup);
        self.restore_step(&backup);
        self.backup = backup;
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

/// The elements' inertia, elastic and damping forces (and their tangent if asked), added into
/// the global vectors; a `pulp` operation, so that the closed-form kernels, written on `F4`
/// lanes, run in one 256-bit instruction per lane operation where the CPU has AVX2 (measured:
/// 1.2 times the steps per second of the baseline x86-64 build on the default mesh,
/// docs/numerics.md) and in two SSE2 ones elsewhere, with the same results to the bit: lane
/// operations are IEEE operations, and the compiler fuses none of them.
struct ElementLoads<'a, 't, const DUAL: bool> {
    string: &'a DrillString,
    damping: &'a [ElementMatrix],
    rates: [&'a [f64]; 3],
    inertia: &'a mut [f64],
    forces: &'a mut [f64],
    tangent: Option<&'a mut Tangent<'t>>,
}

impl<const DUAL: bool> pulp::WithSimd for ElementLoads<'_, '_, DUAL> {
    type Output = ();
    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, _simd: S) {
        let s = self.string;
        let [q, v, a] = self.rates;
        let mut tangent = self.tangent.filter(|t| t.elements);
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
            s.scatter(e, &fi, self.inertia);
            s.scatter(e, &fe, self.forces);
        }
    }
}
