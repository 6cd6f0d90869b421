//! Pipe–wall contact at points along the elements: Hertz force with damping, tanh-smoothed
//! Coulomb friction or the stick law's static and kinetic friction, and its torque about the
//! pipe axis (docs/physics.md, "Contact with the wall" and "Static friction"; the paper's
//! Eqs. 16–18, 29–35).
//!
//! The hole cross-section under each contact point (its measured depth, path frame and shape) is
//! tracked at the start of every step and held during the step's Newton iteration, so the force
//! is a smooth function of the element coordinates whose exact Jacobian is taken with dual numbers.

#![deny(missing_docs)]

use crate::Error;
use crate::autodiff::{Dual, Real, dot};
use crate::beam::{ELEMENT_DOFS, ElementMatrix, ElementVector, MaterialPoint};
use crate::friction::Stick;
use crate::string::DrillString;
use crate::well::{EllipseSearch, Hole, Shape, Vec3, WellPath};

/// Contact and friction constants (paper values as defaults).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactParams {
    /// Hertz stiffness k (N/m^e).
    pub stiffness: f64,
    /// Hertz exponent e.
    pub exponent: f64,
    /// Contact damping c (N·s/m).
    pub damping: f64,
    /// Hunt–Crossley damping c_HC (N·s/m^(e+1)), the damping that grows with the indentation.
    pub hc_damping: f64,
    /// Coulomb friction coefficient μ.
    pub friction: f64,
    /// Slip velocity v_s of the tanh regularization (m/s).
    pub slip_velocity: f64,
    /// Contact points per element, evenly spaced, the element's lower node included.
    pub points_per_element: usize,
    /// How an elliptical wall's nearest point is found (a scenario key, `contact.ellipse_search`).
    pub ellipse_search: EllipseSearch,
}

impl ContactParams {
    /// The default slip velocity v_s (m/s), a scenario key (`friction.slip_velocity`).
    pub const DEFAULT_SLIP_VELOCITY: f64 = 0.01;
    /// The default number of contact points per element, a scenario key
    /// (`contact.points_per_element`).
    pub const DEFAULT_POINTS_PER_ELEMENT: usize = 4;
}

impl Default for ContactParams {
    /// The paper's constants (the FMI parameters' defaults, [`crate::constants`]).
    fn default() -> Self {
        use crate::constants as c;
        ContactParams {
            stiffness: c::CONTACT_STIFFNESS.start,
            exponent: c::CONTACT_EXPONENT.start,
            damping: c::CONTACT_DAMPING.start,
            hc_damping: c::CONTACT_HC_DAMPING.start,
            friction: c::FRICTION_COEFFICIENT.start,
            slip_velocity: Self::DEFAULT_SLIP_VELOCITY,
            points_per_element: Self::DEFAULT_POINTS_PER_ELEMENT,
            ellipse_search: EllipseSearch::Nearest,
        }
    }
}

/// What one contact point carried in the last evaluation.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ContactState {
    /// The point's tracked measured depth (m).
    pub md: f64,
    /// Penetration δ into the nearest wall (m); negative: the gap.
    pub penetration: f64,
    /// Normal force F_n (N), summed over the walls the point touches.
    pub normal_force: f64,
    /// Friction force |F_f| (N), summed over the walls the point touches.
    pub friction_force: f64,
}

/// What a step changes in the contact: each point's tracked measured depth (m), its last state
/// ([`ContactState`]'s four values in order) and its maxima so far (normal force, friction
/// force, penetration), for the FMU state and for undoing a failed step.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ContactMemory {
    /// Each point's tracked measured depth (m).
    #[serde(with = "crate::packed_floats")]
    pub md: Vec<f64>,
    /// Each point's md, penetration, normal force and friction force.
    #[serde(with = "crate::packed_floats::arrays")]
    pub states: Vec<[f64; 4]>,
    /// Each point's largest normal force (N), friction force (N) and penetration (m).
    #[serde(with = "crate::packed_floats::arrays")]
    pub maxima: Vec<[f64; 3]>,
    /// Under the stick law, each point's stick memory as 12 numbers (centre, angle, the slip at
    /// each of two walls, the two stuck flags); else empty.
    #[serde(with = "crate::packed_floats::arrays")]
    pub stick: Vec<[f64; 12]>,
}

/// A contact point's memory under the stick law: its centre and angle at the last committed
/// step, and per wall it touches its elastic slip ζ (units of the stick distance) and whether it
/// sticks.
#[derive(Clone, Copy, Debug, PartialEq)]
struct StickPoint {
    centre: [f64; 3],
    angle: f64,
    slip: [[f64; 3]; 2],
    stuck: [bool; 2],
}

impl Default for StickPoint {
    /// Out of contact: no slip, and a new contact starts stuck.
    fn default() -> Self {
        StickPoint {
            centre: [0.0; 3],
            angle: 0.0,
            slip: [[0.0; 3]; 2],
            stuck: [true; 2],
        }
    }
}

impl StickPoint {
    fn to_array(self) -> [f64; 12] {
        let [a, b] = self.slip;
        let flag = |s: bool| if s { 1.0 } else { 0.0 };
        let c = self.centre;
        [
            c[0],
            c[1],
            c[2],
            self.angle,
            a[0],
            a[1],
            a[2],
            b[0],
            b[1],
            b[2],
            flag(self.stuck[0]),
            flag(self.stuck[1]),
        ]
    }

    fn from_array(x: &[f64; 12]) -> Self {
        StickPoint {
            centre: [x[0], x[1], x[2]],
            angle: x[3],
            slip: [[x[4], x[5], x[6]], [x[7], x[8], x[9]]],
            stuck: [x[10] != 0.0, x[11] != 0.0],
        }
    }

    /// The trial elastic slip at wall `w` for the centre and angle moved by `d_centre` and
    /// `d_angle` since the last step: ζ_n + (Δr + r_p Δθ T × n)/s_e, in the plane normal to n;
    /// `frame` is (n, T × n).
    fn trial<S: Real>(
        &self,
        w: usize,
        d_centre: [S; 3],
        d_angle: S,
        (n, txn): (&[S; 3], &[S; 3]),
        rp: f64,
        distance: f64,
    ) -> [S; 3] {
        let inv = S::cst(1.0 / distance);
        let z: [S; 3] = std::array::from_fn(|i| {
            S::cst(self.slip[w][i]) + (d_centre[i] + txn[i] * d_angle * S::cst(rp)) * inv
        });
        let zn = dot(&z, n);
        std::array::from_fn(|i| z[i] - n[i] * zn)
    }
}

/// What the stick memory needs of one wall a point touches: the slip velocity, the motion
/// since the last step, the wall's normal n and T × n, the pipe radius and the last memory.
struct StickFrame {
    slip: [f64; 3],
    d_centre: [f64; 3],
    d_angle: f64,
    n: [f64; 3],
    txn: [f64; 3],
    rp: f64,
    last: StickPoint,
}

/// A contact point: where on its element, and the hole geometry under it for this step.
#[derive(Clone, Debug)]
struct Point {
    at: MaterialPoint,
    md: f64,
    /// The path point at `md` and whether it has been computed.
    origin: Vec3,
    axis: Vec3,
    tracked: bool,
    section: Option<Section>,
}

/// The hole cross-section frozen for one step.
#[derive(Clone, Copy, Debug)]
struct Section {
    shape: Shape,
    origin: Vec3,
    e1: Vec3,
    e2: Vec3,
    axis: Vec3,
}

impl Section {
    /// The walls a pipe of radius `rp` centred at `centre` touches, as `search` finds them.
    fn gaps(
        &self,
        search: EllipseSearch,
        centre: [f64; 3],
        rp: f64,
    ) -> (crate::well::WallGap, Option<crate::well::WallGap>) {
        let d = Vec3::from(centre) - self.origin;
        self.shape
            .gaps_by(search, [d.dot(&self.e1), d.dot(&self.e2)], rp)
    }

    /// A wall's outward normal in global axes.
    fn normal(&self, gap: &crate::well::WallGap) -> Vec3 {
        self.e1 * gap.normal[0] + self.e2 * gap.normal[1]
    }
}

/// All contact points of a string in a hole.
#[derive(Clone, Debug)]
pub struct WallContact {
    /// The contact and friction constants.
    pub params: ContactParams,
    /// How far (m) a point may move along the hole before its cross-section is looked up again;
    /// the section's plane and frame change by κ·slack, the wall's offset by κ·slack²/2.
    pub slack: f64,
    hole: Hole,
    points: Vec<Point>,
    /// The points of each element, a range of `points`.
    element_points: Vec<std::ops::Range<usize>>,
    states: Vec<ContactState>,
    /// Per point, the largest normal force, friction force and penetration recorded so far.
    maxima: Vec<[f64; 3]>,
    /// The stick law's constants and each point's memory; None: the tanh-smoothed law.
    stick: Option<(Stick, Vec<StickPoint>)>,
}

impl WallContact {
    /// Contact points along every element of `string` (`params.points_per_element` each, the
    /// first element's top node included) in `hole`; their sections are looked up at the first
    /// [`WallContact::update_geometry`].
    pub fn new(string: &DrillString, hole: Hole, params: ContactParams) -> Self {
        let n = params.points_per_element.max(1);
        let mut points = Vec::new();
        let mut element_points = Vec::with_capacity(string.elements.len());
        for (e, el) in string.elements.iter().enumerate() {
            let start = points.len();
            let first = if e == 0 { 0 } else { 1 };
            for k in first..=n {
                let xi = -1.0 + 2.0 * k as f64 / n as f64;
                points.push(Point {
                    at: MaterialPoint::new(xi, el.le),
                    md: string.node_md[e] + (1.0 + xi) * el.le / 2.0,
                    origin: Vec3::zeros(),
                    axis: Vec3::zeros(),
                    tracked: false,
                    section: None,
                });
            }
            element_points.push(start..points.len());
        }
        let states = vec![ContactState::default(); points.len()];
        let maxima = vec![[0.0, 0.0, f64::MIN]; points.len()];
        WallContact {
            maxima,
            params,
            slack: 1e-3,
            hole,
            points,
            element_points,
            states,
            stick: None,
        }
    }

    /// Puts the contact under the stick law instead of the tanh-smoothed one from
    /// [`WallContact::start_stick`] on; until then (the start's statics) the tanh law holds.
    pub fn use_stick(&mut self, stick: Stick) {
        self.stick = Some((stick, Vec::new()));
    }

    /// Starts the stick law's memory at the start state (q, q̇), its geometry tracked: each
    /// touching point with the slip the tanh-smoothed law had there, so that the friction at
    /// the start is the one the start's statics balanced; sliding where the point slides
    /// faster than the slip velocity v_ε.
    pub fn start_stick(&mut self, string: &DrillString, q: &[f64], v: &[f64]) {
        let eps = self.params.slip_velocity;
        let n = self.points.len();
        let Some((stick, memory)) = self.stick.as_mut() else {
            return;
        };
        let stick = *stick;
        memory.resize(n, StickPoint::default());
        self.visit_sticks(string, q, v, |m, w, f| {
            m.slip[w] = tanh_sign(f.slip, eps);
            m.stuck[w] = stick.holds(false, dot(&f.slip, &f.slip).sqrt());
        });
    }

    /// Advances the stick law's memory to the committed state (q, q̇) (after a step).
    pub fn commit_stick(&mut self, string: &DrillString, q: &[f64], v: &[f64]) {
        let Some(stick) = self.stick.as_ref().map(|s| s.0) else {
            return;
        };
        self.visit_sticks(string, q, v, |m, w, f| {
            let trial = f.last.trial(
                w,
                f.d_centre,
                f.d_angle,
                (&f.n, &f.txn),
                f.rp,
                stick.distance,
            );
            let speed = dot(&f.slip, &f.slip).sqrt();
            let (sign, stuck) = stick.sign(trial, stick.holds(f.last.stuck[w], speed));
            m.slip[w] = sign;
            m.stuck[w] = stuck;
        });
    }

    /// Calls `f` for every wall each point touches at (q, q̇) with what the stick memory needs,
    /// the point's new memory (centre and angle set, no slip, stuck) to fill.
    fn visit_sticks(
        &mut self,
        string: &DrillString,
        q: &[f64],
        v: &[f64],
        mut f: impl FnMut(&mut StickPoint, usize, &StickFrame),
    ) {
        let Some((_, memory)) = self.stick.as_mut().filter(|(_, m)| !m.is_empty()) else {
            return;
        };
        let search = self.params.ellipse_search;
        for (e, range) in self.element_points.iter().enumerate() {
            let rp = string.elements[e].props.outer_radius;
            let qe = string.gather(e, q);
            let ve = string.gather(e, v);
            for (p, m) in self.points[range.clone()]
                .iter()
                .zip(&mut memory[range.clone()])
            {
                let last = *m;
                let centre = p.at.centre(&qe);
                let angle = p.at.angle(&qe);
                *m = StickPoint {
                    centre,
                    angle,
                    ..StickPoint::default()
                };
                let Some(sec) = &p.section else { continue };
                let (gap, second) = sec.gaps(search, centre, rp);
                for (w, g) in std::iter::once(gap).chain(second).enumerate() {
                    if g.penetration <= 0.0 {
                        continue;
                    }
                    let n3 = sec.normal(&g);
                    let n = [n3.x, n3.y, n3.z];
                    let axis = [sec.axis.x, sec.axis.y, sec.axis.z];
                    let txn = cross(&axis, &n);
                    let frame = StickFrame {
                        slip: slip_velocity(&n, &p.at.centre(&ve), p.at.angle(&ve), &txn, rp),
                        d_centre: std::array::from_fn(|i| centre[i] - last.centre[i]),
                        d_angle: angle - last.angle,
                        n,
                        txn,
                        rp,
                        last,
                    };
                    f(m, w, &frame);
                }
            }
        }
    }

    /// The hole the string is in.
    pub fn hole(&self) -> &Hole {
        &self.hole
    }

    /// Per contact point, what it carried in the last evaluation.
    pub fn states(&self) -> &[ContactState] {
        &self.states
    }

    /// Folds the last evaluation's states into the running maxima (after a committed step).
    pub fn record_maxima(&mut self) {
        for (m, s) in self.maxima.iter_mut().zip(&self.states) {
            m[0] = m[0].max(s.normal_force);
            m[1] = m[1].max(s.friction_force);
            m[2] = m[2].max(s.penetration);
        }
    }

    /// Per point: md, and the largest normal force, friction force and penetration so far.
    pub fn maxima(&self) -> impl Iterator<Item = (f64, [f64; 3])> + '_ {
        self.points
            .iter()
            .map(|p| p.md)
            .zip(self.maxima.iter().copied())
    }

    /// Each point's tracked measured depth, last state and maxima (a saved run or a checkpoint).
    pub fn save(&self) -> ContactMemory {
        let mut m = ContactMemory::default();
        self.save_into(&mut m);
        m
    }

    /// [`WallContact::save`] into `m`, without allocating once `m` has this contact's size.
    pub fn save_into(&self, m: &mut ContactMemory) {
        m.md.clear();
        m.md.extend(self.points.iter().map(|p| p.md));
        m.states.clear();
        m.states.extend(
            self.states
                .iter()
                .map(|s| [s.md, s.penetration, s.normal_force, s.friction_force]),
        );
        m.maxima.clear();
        m.maxima.extend_from_slice(&self.maxima);
        m.stick.clear();
        if let Some((_, memory)) = &self.stick {
            m.stick.extend(memory.iter().map(|p| p.to_array()));
        }
    }

    /// Whether `m` is a memory of this contact's points.
    pub fn check(&self, m: &ContactMemory) -> Result<(), Error> {
        let n = self.points.len();
        if m.md.len() != n || m.states.len() != n || m.maxima.len() != n {
            return Err(Error::State(format!(
                "saved contact has {} points, the model {n}",
                m.md.len()
            )));
        }
        let sticks = self.stick.as_ref().map_or(0, |s| s.1.len());
        if m.stick.len() != sticks {
            return Err(Error::State(format!(
                "saved contact has stick memory for {} points, the model {sticks} (friction.law)",
                m.stick.len()
            )));
        }
        if !m.md.iter().all(|x| x.is_finite()) {
            return Err(Error::State(
                "saved contact: a point's measured depth is not finite".into(),
            ));
        }
        Ok(())
    }

    /// Restores a checked [`ContactMemory`]; the sections of the points whose depth changed are
    /// looked up again, exactly as the saved run had them (a section is a function of the md
    /// it was looked up at).
    pub fn restore(&mut self, m: &ContactMemory, path: &WellPath) {
        for (p, &md) in self.points.iter_mut().zip(&m.md) {
            if p.md.to_bits() != md.to_bits() || !p.tracked {
                p.md = md;
                locate(p, &self.hole, path);
            }
        }
        for (s, a) in self.states.iter_mut().zip(&m.states) {
            *s = ContactState {
                md: a[0],
                penetration: a[1],
                normal_force: a[2],
                friction_force: a[3],
            };
        }
        self.maxima.copy_from_slice(&m.maxima);
        if let Some((_, memory)) = self.stick.as_mut() {
            for (p, a) in memory.iter_mut().zip(&m.stick) {
                *p = StickPoint::from_array(a);
            }
        }
    }

    /// Tracks each point's measured depth and the hole section under it (start of a step): a
    /// point that moved less than `slack` along the hole keeps its section.
    pub fn update_geometry(&mut self, string: &DrillString, path: &WellPath, q: &[f64]) {
        for (e, range) in self.element_points.iter().enumerate() {
            let qe = string.gather(e, q);
            for p in &mut self.points[range.clone()] {
                let r = Vec3::from(p.at.centre(&qe));
                if p.tracked && (r - p.origin).dot(&p.axis).abs() < self.slack {
                    continue;
                }
                p.md = path.project_near(&r, p.md);
                locate(p, &self.hole, path);
            }
        }
    }

    /// Adds the contact loads as external forces (subtracted from `forces`) and, if asked, their
    /// Jacobian −w (c_vel ∂Q/∂q̇ + c_pos ∂Q/∂q) to the iteration matrix. `DUAL` evaluates the
    /// forces by dual numbers even without a Jacobian, as before the closed form: the benchmark's
    /// unoptimised reference.
    pub fn add_loads<const DUAL: bool>(
        &mut self,
        string: &DrillString,
        q: &[f64],
        v: &[f64],
        forces: &mut [f64],
        mut tangent: Option<(&mut [f64], f64, f64)>,
    ) {
        let par = self.params;
        let mut k = tangent.as_ref().map(|_| ElementMatrix::zeros());
        // Points come element by element: gather and scatter once per element.
        for (e, range) in self.element_points.iter().enumerate() {
            let points = &self.points[range.clone()];
            let states = &mut self.states[range.clone()];
            // The stick law from its start on; the start's statics balances the tanh law.
            let sticks = self
                .stick
                .as_ref()
                .filter(|(_, memory)| !memory.is_empty())
                .map(|(law, memory)| (law, &memory[range.clone()]));
            let rp = string.elements[e].props.outer_radius;
            let qe = string.gather(e, q);
            let mut ve = None;
            let mut fe = [0.0; ELEMENT_DOFS];
            for (i, (p, state)) in points.iter().zip(states).enumerate() {
                *state = ContactState {
                    md: p.md,
                    ..ContactState::default()
                };
                let Some(sec) = &p.section else { continue };
                let (gap, second) = sec.gaps(par.ellipse_search, p.at.centre(&qe), rp);
                state.penetration = gap.penetration;
                if gap.penetration <= 0.0 {
                    continue;
                }
                let ve = ve.get_or_insert_with(|| string.gather(e, v));
                for (w, g) in std::iter::once(gap).chain(second).enumerate() {
                    let jac = tangent
                        .as_ref()
                        .zip(k.as_mut())
                        .map(|((_, c_vel, c_pos), k)| (*c_vel, *c_pos, k));
                    let at = PointAt {
                        p,
                        sec,
                        gap: &g,
                        qe: &qe,
                        ve,
                        rp,
                        stick: sticks.map(|(law, memory)| (law, &memory[i], w)),
                    };
                    let Some(PointLoad {
                        force,
                        torque,
                        normal,
                        friction,
                    }) = wall_load::<DUAL>(&at, &par, jac)
                    else {
                        continue;
                    };
                    state.normal_force += normal;
                    state.friction_force += friction;
                    p.at.add_load(&force.map(|f| -f), -torque, &mut fe);
                    if let (Some((values, _, _)), Some(k)) = (tangent.as_mut(), k.as_ref()) {
                        string.scatter_matrix(e, k, values);
                    }
                }
            }
            if ve.is_some() {
                string.scatter(e, &fe, forces);
            }
        }
    }
}

/// One wall contact's load on a contact point.
struct PointLoad {
    force: [f64; 3],
    torque: f64,
    /// The magnitudes F_n and |F_f|.
    normal: f64,
    friction: f64,
}

/// A contact point touching one wall: its section and gap, its element's coordinates and
/// velocities, the pipe radius and, under the stick law, the law, the point's memory and which
/// wall.
struct PointAt<'a> {
    p: &'a Point,
    sec: &'a Section,
    gap: &'a crate::well::WallGap,
    qe: &'a ElementVector,
    ve: &'a ElementVector,
    rp: f64,
    stick: Option<(&'a Stick, &'a StickPoint, usize)>,
}

/// The load of one wall contact on a point; −(c_pos ∂Q/∂q + c_vel ∂Q/∂q̇) into the matrix if
/// `jacobian` gives (c_vel, c_pos, matrix). Dual numbers only when a Jacobian (or `DUAL`) is
/// asked; the matrix is kept out of the returned load, which is copied per contact.
fn wall_load<const DUAL: bool>(
    at: &PointAt<'_>,
    par: &ContactParams,
    jacobian: Option<(f64, f64, &mut ElementMatrix)>,
) -> Option<PointLoad> {
    let (p, sec, gap, rp) = (at.p, at.sec, at.gap, at.rp);
    let n3 = sec.normal(gap);
    let t3 = sec.e2 * gap.normal[0] - sec.e1 * gap.normal[1];
    let vel = p.at.centre(at.ve);
    let spin = p.at.angle(at.ve);
    let axis = [sec.axis.x, sec.axis.y, sec.axis.z];
    let n = [n3.x, n3.y, n3.z];
    // Under the stick law: the point's motion since the last step (the centre's and the
    // angle's), T × n, and whether the point holds up to the static force.
    let motion = at.stick.map(|(law, m, w)| {
        let txn = cross(&axis, &n);
        let slip = slip_velocity(&n, &vel, spin, &txn, rp);
        let c = p.at.centre(at.qe);
        let moved: [f64; 3] = std::array::from_fn(|i| c[i] - m.centre[i]);
        let holds = law.holds(m.stuck[w], dot(&slip, &slip).sqrt());
        (moved, p.at.angle(at.qe) - m.angle, txn, holds)
    });
    if jacobian.is_none() && !DUAL {
        let stick = at
            .stick
            .zip(motion)
            .map(|((law, m, w), (moved, turned, txn, holds))| {
                let trial = m.trial(w, moved, turned, (&n, &txn), rp, law.distance);
                (law, trial, holds)
            });
        let (force, torque, [normal, friction]) =
            contact_load(gap.penetration, &n, &vel, spin, &axis, rp, par, stick)?;
        return Some(PointLoad {
            force,
            torque,
            normal,
            friction,
        });
    }
    // Inputs (r, ṙ, θ̇, θ) as duals: δ and n carry their first derivatives in r.
    let x: [Dual<f64, 8>; 8] =
        crate::autodiff::seed1(&[0.0, 0.0, 0.0, vel[0], vel[1], vel[2], spin, 0.0]);
    let du = [x[0], x[1], x[2]];
    let delta = Dual::cst(gap.penetration) + lin3(&du, &n3);
    let normal: [Dual<f64, 8>; 3] = std::array::from_fn(|i| {
        Dual::cst(n3[i]) + lin3(&du, &(t3 * (gap.curvature_factor * t3[i])))
    });
    let stick = at
        .stick
        .zip(motion)
        .map(|((law, m, w), (moved, turned, _, holds))| {
            let txn = cross(&axis.map(Dual::cst), &normal);
            let d_centre = std::array::from_fn(|i| Dual::cst(moved[i]) + du[i]);
            let trial = m.trial(
                w,
                d_centre,
                Dual::cst(turned) + x[7],
                (&normal, &txn),
                rp,
                law.distance,
            );
            (law, trial, holds)
        });
    let (force, torque, [normal_size, friction]) = contact_load(
        delta,
        &normal,
        &[x[3], x[4], x[5]],
        x[6],
        &axis,
        rp,
        par,
        stick,
    )?;
    if let Some((c_vel, c_pos, k)) = jacobian {
        load_jacobian(p, &force, &torque, c_vel, c_pos, k);
    }
    Some(PointLoad {
        force: force.map(|f| f.re),
        torque: torque.re,
        normal: normal_size,
        friction,
    })
}

/// Looks up the path frame and the hole section at the point's measured depth.
fn locate(p: &mut Point, hole: &Hole, path: &WellPath) {
    let frame = path.at(p.md);
    p.origin = frame.position;
    p.axis = frame.tangent;
    p.tracked = true;
    p.section = hole.section_at(p.md).map(|sec| {
        let (e1, e2) = sec.shape.axes(&frame);
        Section {
            shape: sec.shape,
            origin: frame.position,
            e1,
            e2,
            axis: frame.tangent,
        }
    });
}

/// −(c_pos ∂Q/∂q + c_vel ∂Q/∂q̇) for Q = Sᵀ F + S_θᵀ T_c from the dual force (inputs r, ṙ, θ̇,
/// θ), written over `k`.
fn load_jacobian(
    p: &Point,
    force: &[Dual<f64, 8>; 3],
    torque: &Dual<f64, 8>,
    c_vel: f64,
    c_pos: f64,
    k: &mut ElementMatrix,
) {
    // Rows: the 3 force components and the torque; columns: ∂/∂(r, ṙ, θ̇, θ).
    let row = |i: usize| if i < 3 { force[i].eps } else { torque.eps };
    k.fill(0.0);
    for a in 0..ELEMENT_DOFS {
        let Some((i, wa)) = p.at.weight(a) else {
            continue;
        };
        let g = row(i);
        for b in 0..ELEMENT_DOFS {
            let Some((j, wb)) = p.at.weight(b) else {
                continue;
            };
            // Column b is a position slot (j < 3) feeding r and ṙ, or a θ slot feeding θ̇ and θ.
            let d = if j < 3 {
                c_pos * g[j] + c_vel * g[3 + j]
            } else {
                c_vel * g[6] + c_pos * g[7]
            };
            k[(a, b)] = -wa * wb * d;
        }
    }
}

/// Σ du_i c_i: a linear form in the position duals.
fn lin3(du: &[Dual<f64, 8>; 3], c: &Vec3) -> Dual<f64, 8> {
    du[0] * Dual::cst(c.x) + du[1] * Dual::cst(c.y) + du[2] * Dual::cst(c.z)
}

/// a × b.
fn cross<S: Real>(a: &[S; 3], b: &[S; 3]) -> [S; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// The contact point's slip v_s = ṙ − n (n·ṙ) + θ̇ r_p (T × n) (docs/physics.md, "Contact with
/// the wall").
fn slip_velocity<S: Real>(n: &[S; 3], vel: &[S; 3], spin: S, txn: &[S; 3], rp: f64) -> [S; 3] {
    let ddot = dot(n, vel);
    std::array::from_fn(|i| vel[i] - n[i] * ddot + txn[i] * spin * S::cst(rp))
}

/// The tanh law's friction direction and size, tanh(|v_s|/v_ε) v_s/|v_s| (docs/physics.md, P22).
fn tanh_sign<S: Real>(slip: [S; 3], eps: f64) -> [S; 3] {
    let x2 = dot(&slip, &slip);
    // tanh(x/ε)/x, by its series near 0 where the quotient is 0/0.
    let g = if x2.value() < (1e-4 * eps).powi(2) {
        (S::cst(1.0) - x2 / S::cst(3.0 * eps * eps)) / S::cst(eps)
    } else {
        let x = x2.sqrt();
        (x / S::cst(eps)).tanh() / x
    };
    slip.map(|v| v * g)
}

/// The wall's force on the pipe centre and its torque about the pipe axis (docs/physics.md,
/// "Contact with the wall" and "Static friction"):
/// F_n = k δ^e + (c + c_HC δ^e) δ̇ (none if ≤ 0) along −n; friction −μ F_n tanh(|v_s|/v_ε)
/// v_s/|v_s| with the contact point's slip v_s (docs/physics.md, P21), or under the stick law
/// −μ F_n ζ with ζ the return-mapped trial slip `stick` gives (law, trial, holds); torque
/// r_p (n × F_f)·T. Also the magnitudes F_n and |F_f|.
#[allow(clippy::too_many_arguments)]
pub fn contact_load<S: Real>(
    delta: S,
    n: &[S; 3],
    vel: &[S; 3],
    spin: S,
    axis: &[f64; 3],
    rp: f64,
    p: &ContactParams,
    stick: Option<(&Stick, [S; 3], bool)>,
) -> Option<([S; 3], S, [f64; 2])> {
    let ddot = dot(n, vel);
    let normal = normal_force(delta, ddot, p);
    if normal.value() <= 0.0 {
        return None;
    }
    let txn = cross(&axis.map(S::cst), n);
    let scale = -S::cst(p.friction) * normal;
    let sign: [S; 3] = match stick {
        Some((law, trial, holds)) => law.sign(trial, holds).0,
        None => tanh_sign(slip_velocity(n, vel, spin, &txn, rp), p.slip_velocity),
    };
    let friction: [S; 3] = sign.map(|z| z * scale);
    let force = std::array::from_fn(|i| friction[i] - n[i] * normal);
    let torque = S::cst(rp) * dot(&friction, &txn);
    let size = sign.iter().map(|z| z.value().powi(2)).sum::<f64>().sqrt();
    let sizes = [normal.value(), p.friction * normal.value() * size];
    Some((force, torque, sizes))
}

/// F_n = k δ^e + (c + c_HC δ^e) δ̇ (docs/physics.md [P20]): the paper's Eq. 17 with c_HC = 0,
/// Hunt and Crossley's (1975) law with c = 0, whose force rises from zero at first touch.
fn normal_force<S: Real>(delta: S, ddot: S, p: &ContactParams) -> S {
    let elastic = delta.powf(p.exponent);
    S::cst(p.stiffness) * elastic + (S::cst(p.damping) + S::cst(p.hc_damping) * elastic) * ddot
}
