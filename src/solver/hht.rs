//! HHT-α integration with modified Newton (docs/numerics.md).
//!
//! Unknown per step: the free accelerations a_{n+1}; the Newmark relations give q and q̇. The
//! residual is I(q, q̇, q̈)_{n+1} + (1 + α) F_{n+1} − α F_n. The iteration matrix is factored only
//! when Newton slows down (or the step size changes): the factorization is reused across
//! iterations and steps.
//!
//! The committed F_{n+1}, which the next step weighs by α, is carried to the state after the
//! last correction to first order (see [`Hht::step`]): the forces evaluated before that
//! correction are off by K Δq, and fed back through α that error kept the stiffest mode (the
//! bit's axial stretch, kHz) ringing at the tolerance, which cost a second iteration in a
//! third of the steps.
//!
//! Error control (docs/numerics.md, "Step control"): with `step_tolerance` > 0 the step is
//! h_max/2^k down to the error floor (h_max/10), the level k chosen by the local velocity error
//! estimate e = h |γ − ½| (q̈_{n+1} − q̈_n): the velocity the Newmark update with γ > ½ adds
//! against the trapezoidal rule, i.e. the step's share of HHT's numerical dissipation, which is
//! what separates a large-step run from a fine one in the torsional and axial modes. (The
//! displacement estimate of Zienkiewicz & Xie, h² |β − 1/6| Δq̈, let 1 ms steps through at 1.5 %
//! of the bit speed's range on a short string.) Steps are powers-of-two fractions of h_max and
//! the floor, so that the factored matrix changes only when the level does, and communication
//! points fall on step ends.

use super::{ColumnRuns, Dynamics, SparseLu, StepEnd, Tangent};
use crate::error::StepError;

/// Integrator settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HhtParams {
    /// α ∈ [−1/3, 0]; 0 gives the trapezoidal rule (no numerical damping).
    pub alpha: f64,
    /// Newmark β.
    pub beta: f64,
    /// Newmark γ.
    pub gamma: f64,
    /// Newton converges when the last correction of the coordinates, β h² ‖Δq̈‖∞, is at most
    /// tol times the step's own change ‖q_{n+1} − q_n‖∞ (with a floor of 1e-9 m or rad).
    pub tol: f64,
    /// Newton iterations before a step counts as failed.
    pub max_iterations: usize,
    /// A contraction ‖Δ_k‖/‖Δ_{k−1}‖ above this triggers a fresh tangent and factorization.
    pub refactor_rate: f64,
    /// How many times a failing step is halved before the step is reported failed.
    pub max_halvings: u32,
    /// Local velocity error tolerance (m/s or rad/s per step) of error-controlled steps;
    /// 0: fixed steps.
    pub step_tolerance: f64,
    /// The smallest step the error estimate asks for, as a fraction of h_max (1/10 by default:
    /// 0.1 ms at the default 1 ms), in [2^−12, 1] (clamped to it). The levels above it are
    /// h_max/2^k.
    pub error_floor: f64,
    /// The error ratio the first step after a growth may have (1.25 by default; 1: as any other
    /// step).
    pub first_grown_ratio: f64,
}

impl HhtParams {
    /// The standard parameter family: β = (1 − α)²/4, γ = ½ − α.
    pub fn with_alpha(alpha: f64) -> Self {
        HhtParams {
            alpha,
            beta: (1.0 - alpha).powi(2) / 4.0,
            gamma: 0.5 - alpha,
            tol: 1e-5,
            max_iterations: 30,
            refactor_rate: 0.25,
            max_halvings: 5,
            step_tolerance: 0.0,
            error_floor: ERROR_FLOOR,
            first_grown_ratio: FIRST_GROWN_RATIO,
        }
    }

    /// The error estimate's deepest level: the first whose power-of-two step h_max/2^k is at
    /// most the floor; its step is the floor.
    pub fn error_level(&self) -> u32 {
        let floor = self.floor();
        (0..MAX_LEVEL)
            .find(|&k| 0.5_f64.powi(k as i32) <= floor * (1.0 + 1e-9))
            .unwrap_or(MAX_LEVEL)
    }

    /// The error floor within [2^−12, 1] (NaN: 2^−12), so that no level's step is zero.
    fn floor(&self) -> f64 {
        let smallest = 0.5_f64.powi(MAX_LEVEL as i32);
        if self.error_floor >= smallest {
            self.error_floor.min(1.0)
        } else {
            smallest
        }
    }

    /// A level's step as a fraction of h_max: 2^−k above the error level, the floor at it, and
    /// halves of the floor below it (where only Newton's failures lead).
    pub fn level_fraction(&self, level: u32) -> f64 {
        let k = self.error_level();
        if level < k {
            0.5_f64.powi(level as i32)
        } else {
            self.floor() * 0.5_f64.powi((level - k) as i32)
        }
    }
}

impl Default for HhtParams {
    fn default() -> Self {
        HhtParams::with_alpha(crate::constants::HHT_ALPHA.start)
    }
}

/// Deepest step level, for steps whose Newton iteration fails (the default floor / 2^8).
const MAX_LEVEL: u32 = 12;
/// The smallest step the error estimate asks for by default: h_max/10, the paper's converged
/// 0.1 ms at the default 1 ms. A step there is accepted whatever its estimate: at a contact or
/// the bit's landing the estimate resolves the ringing up to the mesh's cut-off, which no
/// statistic reads (docs/numerics.md, "Step control").
const ERROR_FLOOR: f64 = 0.1;
/// A level is left upwards after this many steps (times 2^backoff) whose error would stay below
/// the tolerance at the level above's step.
const CALM_STEPS: u32 = 8;
/// Growing the step by g multiplies the error estimate by g² (it is second order in h); a step
/// grows only if g² times its error ratio is below this margin.
const GROWTH_MARGIN: f64 = 0.5;
/// The first step after a growth may have this error ratio (smooth Case II's first steps at
/// 1 ms after 0.5 ms: 1.00–1.05; docs/numerics.md, "Step control").
const FIRST_GROWN_RATIO: f64 = 1.25;
/// Largest backoff: a growth that failed this often waits 8 · 2^10 steps before the next try.
const MAX_BACKOFF: u32 = 10;

/// The step controller's memory (part of the saved state).
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StepMemory {
    /// The step is h_max/2^level above the error level ([`HhtParams::level_fraction`]).
    pub level: u32,
    /// Consecutive steps that could have been the level above's.
    pub calm: u32,
    /// Growths that were followed by a rejection at the grown step: each doubles the calm
    /// steps needed before the next growth, so that a level the error estimate does not
    /// predict well is not tried over and over.
    pub backoff: u32,
    /// The last level change was a growth, not yet confirmed by CALM_STEPS accepted steps.
    pub grown: bool,
    /// Steps committed since the start.
    pub steps_taken: u64,
}

impl StepMemory {
    /// A full step of the level accepted with this error ratio, `grown_ratio` at the next level
    /// up: count it towards a growth (below the error level, where only Newton's failures lead,
    /// whatever the ratio).
    fn accept(&mut self, grown_ratio: f64, error_level: u32) {
        let needed = CALM_STEPS << self.backoff;
        if self.grown && self.calm + 1 >= CALM_STEPS {
            // The grown level held: forget one failed growth.
            self.grown = false;
            self.backoff = self.backoff.saturating_sub(1);
        }
        if self.level > 0 && (grown_ratio < GROWTH_MARGIN || self.level > error_level) {
            self.calm += 1;
            if self.calm >= needed {
                self.level -= 1;
                self.calm = 0;
                self.grown = true;
            }
        } else {
            self.calm = 0;
        }
    }

    /// The error ratio a step of the level may have: `first_grown` (1.25 by default) for the
    /// first step after a growth, whose estimate also holds the accelerations the shorter steps
    /// carried above the longer step's reach, which its numerical dissipation takes out at once
    /// (docs/numerics.md, "Step control").
    fn allowed_ratio(&self, first_grown: f64) -> f64 {
        if self.grown && self.calm == 0 {
            first_grown
        } else {
            1.0
        }
    }

    /// A step refused (error too large or Newton failed): go to the next level's step.
    fn reject(&mut self) {
        if self.grown {
            self.backoff = (self.backoff + 1).min(MAX_BACKOFF);
            self.grown = false;
        }
        self.level += 1;
        self.calm = 0;
    }
}

/// Work counters and wall time (s) by phase since the integrator was made.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StepStats {
    /// Committed steps.
    pub steps: u64,
    /// Converged steps refused by the error control.
    pub rejected_steps: u64,
    /// Newton iterations.
    pub iterations: u64,
    /// Numeric factorizations of the iteration matrix.
    pub factorizations: u64,
    /// Steps whose Newton iteration failed.
    pub failed_steps: u64,
    /// Residual evaluations without the iteration matrix.
    pub residual_time: f64,
    /// Residual evaluations with the iteration matrix.
    pub tangent_time: f64,
    /// Numeric factorizations.
    pub factor_time: f64,
    /// Triangular solves.
    pub solve_time: f64,
    /// Carrying the committed forces to the corrected state (the product M Δa).
    pub force_update_time: f64,
}

/// A committed state: time, coordinates, velocities, accelerations and the forces F at that time.
#[derive(Clone, Debug, PartialEq)]
struct Committed {
    t: f64,
    q: Vec<f64>,
    v: Vec<f64>,
    a: Vec<f64>,
    inertia: Vec<f64>,
    forces: Vec<f64>,
}

impl Committed {
    /// The model's I and F at this state's (q, q̇, q̈) and time t, and the matrix if asked.
    fn evaluate(&mut self, model: &mut dyn Dynamics, t: f64, tangent: Option<Tangent<'_>>) {
        let s = self;
        model.evaluate(t, &s.q, &s.v, &s.a, &mut s.inertia, &mut s.forces, tangent);
    }

    /// Copies another state of the same size without allocating.
    fn copy_from(&mut self, o: &Committed) {
        self.assign(o.t, [&o.q, &o.v, &o.a, &o.inertia, &o.forces]);
    }

    /// Sets time, q, q̇, q̈, inertia and forces from slices of the same size.
    fn assign(&mut self, t: f64, [q, v, a, inertia, forces]: [&[f64]; 5]) {
        self.t = t;
        self.q.copy_from_slice(q);
        self.v.copy_from_slice(v);
        self.a.copy_from_slice(a);
        self.inertia.copy_from_slice(inertia);
        self.forces.copy_from_slice(forces);
    }
}

/// Everything that determines the integrator's future: the committed state and the iteration
/// matrix its factorization was computed from (modified Newton reuses it, so restoring it is
/// what makes a restored run repeat the original bit for bit).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HhtState {
    /// Time (s).
    pub t: f64,
    /// Coordinates.
    #[serde(with = "crate::packed_floats")]
    pub q: Vec<f64>,
    /// Velocities.
    #[serde(with = "crate::packed_floats")]
    pub v: Vec<f64>,
    /// Accelerations.
    #[serde(with = "crate::packed_floats")]
    pub a: Vec<f64>,
    /// The inertia force I at the state.
    #[serde(with = "crate::packed_floats")]
    pub inertia: Vec<f64>,
    /// The forces F at the state.
    #[serde(with = "crate::packed_floats")]
    pub forces: Vec<f64>,
    /// The factored iteration matrix, if any.
    pub matrix: Option<IterationMatrix>,
    /// The step controller's memory.
    pub control: StepMemory,
}

/// The iteration matrix S = ∂I/∂q̈ + γh ∂I/∂q̇ + βh² ∂I/∂q + (1 + α)(γh ∂F/∂q̇ + βh² ∂F/∂q) at
/// the state it was assembled at, and the mass matrix M = ∂I/∂q̈ there.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct IterationMatrix {
    /// The step size it was assembled for (s).
    pub h: f64,
    /// S's values in the pattern's order.
    #[serde(with = "crate::packed_floats")]
    pub values: Vec<f64>,
    /// M's values in the pattern's order.
    #[serde(with = "crate::packed_floats")]
    pub mass: Vec<f64>,
}

/// HHT-α integrator holding the state of one model.
pub struct Hht {
    /// The integrator's settings.
    pub params: HhtParams,
    state: Committed,
    snapshot: Committed,
    trial: Committed,
    rhs: Vec<f64>,
    /// The residual the last correction solved for, and M Δa of that correction.
    residual: Vec<f64>,
    inertia_change: Vec<f64>,
    values: Vec<f64>,
    mass: Vec<f64>,
    runs: ColumnRuns,
    lu: SparseLu,
    /// Step size of the current factorization (NaN: none).
    lu_h: f64,
    control: StepMemory,
    /// The controller's memory at the start of the current communication step.
    control_snapshot: StepMemory,
    /// Work counters and timings.
    pub stats: StepStats,
}

impl Hht {
    /// Starts at (q0, q̇0) at time t0 with the accelerations that satisfy the equations of motion.
    pub fn new(
        model: &mut dyn Dynamics,
        t0: f64,
        q0: &[f64],
        v0: &[f64],
        params: HhtParams,
    ) -> Result<Self, StepError> {
        let n = model.dofs();
        let ff = model.first_free();
        let pattern = model.pattern().clone();
        let zeros = vec![0.0; n];
        let state = Committed {
            t: t0,
            q: q0.to_vec(),
            v: v0.to_vec(),
            a: zeros.clone(),
            inertia: zeros.clone(),
            forces: zeros,
        };
        let mut hht = Hht {
            params,
            snapshot: state.clone(),
            trial: state.clone(),
            state,
            rhs: vec![0.0; n - ff],
            residual: vec![0.0; n - ff],
            inertia_change: vec![0.0; n - ff],
            values: vec![0.0; pattern.nnz()],
            mass: vec![0.0; pattern.nnz()],
            runs: ColumnRuns::new(&pattern),
            lu: SparseLu::new(&pattern).map_err(StepError::Linear)?,
            lu_h: f64::NAN,
            control: StepMemory::default(),
            control_snapshot: StepMemory::default(),
            stats: StepStats::default(),
        };
        model.begin_step(&hht.state.q);
        // I is linear in q̈: one solve with the mass matrix gives the consistent accelerations.
        hht.values.fill(0.0);
        let s = &mut hht.state;
        s.evaluate(
            model,
            t0,
            Some(Tangent {
                values: &mut hht.values,
                c_acc: 1.0,
                c_vel: 0.0,
                c_pos: 0.0,
                w: 0.0,
                elements: true,
            }),
        );
        for (k, r) in hht.rhs.iter_mut().enumerate() {
            *r = -(s.inertia[ff + k] + s.forces[ff + k]);
        }
        hht.lu.factor(&hht.values).map_err(StepError::Linear)?;
        hht.lu.solve(&mut hht.rhs);
        s.a[ff..].copy_from_slice(&hht.rhs);
        if s.a.iter().any(|x| !x.is_finite()) {
            return Err(StepError::NonFinite { t: t0 });
        }
        // The inertia force with these accelerations, for the reactions at t0.
        s.evaluate(model, t0, None);
        Ok(hht)
    }

    /// Time of the committed state (s).
    pub fn time(&self) -> f64 {
        self.state.t
    }
    /// Committed coordinates.
    pub fn q(&self) -> &[f64] {
        &self.state.q
    }
    /// Committed velocities.
    pub fn v(&self) -> &[f64] {
        &self.state.v
    }
    /// Committed accelerations.
    pub fn a(&self) -> &[f64] {
        &self.state.a
    }
    /// The forces F at the committed time.
    pub fn forces(&self) -> &[f64] {
        &self.state.forces
    }
    /// I + F in row i at the committed time: for a prescribed row, the reaction the drive exerts.
    pub fn reaction(&self, i: usize) -> f64 {
        self.state.inertia[i] + self.state.forces[i]
    }

    /// The integrator's state, for saving.
    pub fn save(&self) -> HhtState {
        let s = &self.state;
        HhtState {
            t: s.t,
            q: s.q.clone(),
            v: s.v.clone(),
            a: s.a.clone(),
            inertia: s.inertia.clone(),
            forces: s.forces.clone(),
            matrix: (self.lu.is_factored() && self.lu_h.is_finite()).then(|| IterationMatrix {
                h: self.lu_h,
                values: self.values.clone(),
                mass: self.mass.clone(),
            }),
            control: self.control,
        }
    }

    /// Steps committed since the start (internal steps of every communication step).
    pub fn steps_taken(&self) -> u64 {
        self.control.steps_taken
    }

    /// The step the controller would take next for a largest step h_max.
    pub fn next_step(&self, h_max: f64) -> f64 {
        h_max * self.params.level_fraction(self.control.level)
    }

    /// Whether a saved state fits this integrator: its vectors and matrix of this model's sizes.
    pub fn check(&self, saved: &HhtState) -> Result<(), StepError> {
        let n = self.state.q.len();
        let sizes = [&saved.q, &saved.v, &saved.a, &saved.inertia, &saved.forces];
        if sizes.iter().any(|x| x.len() != n) {
            return Err(StepError::Linear(format!(
                "saved state has {} coordinates, the model {n}",
                saved.q.len()
            )));
        }
        if let Some(m) = &saved.matrix
            && (m.values.len() != self.values.len() || m.mass.len() != self.values.len())
        {
            return Err(StepError::Linear("saved matrix has the wrong size".into()));
        }
        Ok(())
    }

    /// Restores a saved state (of a model of the same size, [`Hht::check`]), refactoring its
    /// matrix. The saved matrix is factored before anything changes: if that fails, the current
    /// matrix is factored again and the integrator stays as it was.
    pub fn restore(&mut self, saved: &HhtState) -> Result<(), StepError> {
        self.check(saved)?;
        if let Some(m) = &saved.matrix {
            let was_factored = self.lu.is_factored();
            if let Err(e) = self.lu.factor(&m.values) {
                if !(was_factored && self.lu.factor(&self.values).is_ok()) {
                    self.lu_h = f64::NAN;
                }
                return Err(StepError::Linear(e));
            }
            self.values.copy_from_slice(&m.values);
            self.mass.copy_from_slice(&m.mass);
        }
        let sizes: [&[f64]; 5] = [&saved.q, &saved.v, &saved.a, &saved.inertia, &saved.forces];
        self.state.assign(saved.t, sizes);
        self.control = saved.control;
        self.lu_h = saved.matrix.as_ref().map_or(f64::NAN, |m| m.h);
        Ok(())
    }

    /// Advances by `h`: with error control in steps h_max/2^k (down to the error floor) chosen by
    /// the local error, else in equal internal steps no longer than `h_max`, a failing one
    /// retried as two halves, up to `max_halvings` deep. On failure the state is the one before
    /// the call.
    pub fn advance(
        &mut self,
        model: &mut dyn Dynamics,
        h: f64,
        h_max: f64,
    ) -> Result<(), StepError> {
        let t_end = self.state.t + h;
        self.snapshot.copy_from(&self.state);
        self.control_snapshot = self.control;
        model.checkpoint();
        let done = if self.params.step_tolerance > 0.0 {
            self.advance_controlled(model, t_end, h, h_max)
        } else {
            let n = ((h / h_max) - 1e-9).ceil().max(1.0) as usize;
            (0..n).try_for_each(|_| self.step_halving(model, h / n as f64, 0))
        };
        if let Err(e) = done {
            self.state.copy_from(&self.snapshot);
            self.control = self.control_snapshot;
            model.rollback();
            return Err(e);
        }
        self.state.t = t_end;
        Ok(())
    }

    /// Error-controlled steps up to t_end: a step whose error estimate exceeds the tolerance
    /// (down to the error floor), or whose Newton iteration fails (down to level
    /// [`MAX_LEVEL`]), is retried at the next level's step; after [`CALM_STEPS`] steps that
    /// could have been the previous level's, the step grows to it (up to h_max).
    fn advance_controlled(
        &mut self,
        model: &mut dyn Dynamics,
        t_end: f64,
        interval: f64,
        h_max: f64,
    ) -> Result<(), StepError> {
        loop {
            let remaining = t_end - self.state.t;
            if remaining <= 1e-12 * t_end.abs().max(1.0) {
                return Ok(());
            }
            let p = self.params;
            let mut c = self.control;
            let level_h = h_max * p.level_fraction(c.level);
            let deeper_h = h_max * p.level_fraction(c.level + 1);
            let (h, counts) = interval_step(remaining, level_h, deeper_h, interval);
            let solved = self.solve(model, h).map(|()| self.error_ratio(h));
            let error_level = p.error_level();
            match solved {
                Ok(ratio)
                    if ratio <= c.allowed_ratio(p.first_grown_ratio) || c.level >= error_level =>
                {
                    if let Some(scale) = counts {
                        let up =
                            p.level_fraction(c.level.saturating_sub(1)) / p.level_fraction(c.level);
                        c.accept(ratio * scale * up * up, error_level);
                    }
                    self.control = c;
                    self.commit(model, h);
                }
                Err(e) if c.level >= MAX_LEVEL => return Err(e),
                rejected => {
                    if rejected.is_ok() {
                        self.stats.rejected_steps += 1;
                    }
                    c.reject();
                    self.control = c;
                }
            }
        }
    }

    /// The converged trial's local error estimate h |γ − ½| |q̈_{n+1} − q̈_n| (m/s or rad/s),
    /// largest over the free coordinates, over the tolerance.
    fn error_ratio(&self, h: f64) -> f64 {
        let scale = h * (self.params.gamma - 0.5).abs() / self.params.step_tolerance;
        let (a1, a0) = (&self.trial.a, &self.state.a);
        a1.iter()
            .zip(a0)
            .fold(0.0_f64, |m, (x, y)| m.max((x - y).abs()))
            * scale
    }

    fn step_halving(
        &mut self,
        model: &mut dyn Dynamics,
        h: f64,
        depth: u32,
    ) -> Result<(), StepError> {
        match self.step(model, h) {
            Err(_) if depth < self.params.max_halvings => {
                self.step_halving(model, h / 2.0, depth + 1)?;
                self.step_halving(model, h / 2.0, depth + 1)
            }
            r => r,
        }
    }

    /// One HHT step of size h; commits only on convergence.
    pub fn step(&mut self, model: &mut dyn Dynamics, h: f64) -> Result<(), StepError> {
        self.solve(model, h)?;
        self.commit(model, h);
        Ok(())
    }

    /// Makes the converged trial state the committed one.
    fn commit(&mut self, model: &mut dyn Dynamics, h: f64) {
        std::mem::swap(&mut self.state, &mut self.trial);
        self.stats.steps += 1;
        self.control.steps_taken += 1;
        let s = &self.state;
        model.end_step(&StepEnd {
            t: s.t,
            h,
            q: &s.q,
            v: &s.v,
            inertia: &s.inertia,
            forces: &s.forces,
        });
    }

    /// Solves one HHT step of size h into the trial state, leaving the committed one as it is.
    fn solve(&mut self, model: &mut dyn Dynamics, h: f64) -> Result<(), StepError> {
        let p = self.params;
        let ff = model.first_free();
        let (t0, t1) = (self.state.t, self.state.t + h);
        let (bh2, gh) = (p.beta * h * h, p.gamma * h);
        model.begin_step(&self.state.q);
        // Predictor: a_{n+1} = a_n, q and q̇ from the Newmark relations.
        {
            let (s, tr) = (&self.state, &mut self.trial);
            tr.a.copy_from_slice(&s.a);
            tr.q[..ff].copy_from_slice(&s.q[..ff]);
            tr.v[..ff].copy_from_slice(&s.v[..ff]);
            for i in ff..s.q.len() {
                tr.q[i] = s.q[i] + h * s.v[i] + h * h * 0.5 * s.a[i];
                tr.v[i] = s.v[i] + h * s.a[i];
            }
            model.drive(t0, h, &mut tr.q, &mut tr.v, &mut tr.a);
            let prescribed = tr.q[..ff].iter().chain(&tr.v[..ff]).chain(&tr.a[..ff]);
            if prescribed.into_iter().any(|x| !x.is_finite()) {
                return Err(StepError::NonFinite { t: t1 });
            }
        }
        let mut fresh = false;
        let mut last = f64::INFINITY;
        for _ in 0..p.max_iterations {
            self.stats.iterations += 1;
            // Communication steps t_{k+1} − t_k from an importer differ in the last bits; a
            // matrix for a step size within 1e-6 of this one is as good for modified Newton.
            let same_h = (self.lu_h - h).abs() <= 1e-6 * h;
            let refactor = !self.lu.is_factored() || !same_h;
            let tr = &mut self.trial;
            let tangent = if refactor {
                self.values.fill(0.0);
                Some(Tangent {
                    values: &mut self.values,
                    c_acc: 1.0,
                    c_vel: gh,
                    c_pos: bh2,
                    w: 1.0 + p.alpha,
                    elements: true,
                })
            } else {
                None
            };
            let clock = std::time::Instant::now();
            tr.evaluate(model, t1, tangent);
            if refactor {
                // The same evaluation again for the mass matrix alone.
                self.mass.fill(0.0);
                tr.evaluate(
                    model,
                    t1,
                    Some(Tangent {
                        values: &mut self.mass,
                        c_acc: 1.0,
                        c_vel: 0.0,
                        c_pos: 0.0,
                        w: 0.0,
                        elements: true,
                    }),
                );
            }
            let spent = clock.elapsed().as_secs_f64();
            if refactor {
                self.stats.tangent_time += spent;
            } else {
                self.stats.residual_time += spent;
            }
            let mut finite = true;
            for (k, (r, kept)) in self.rhs.iter_mut().zip(&mut self.residual).enumerate() {
                let i = ff + k;
                *r = -(tr.inertia[i] + (1.0 + p.alpha) * tr.forces[i]
                    - p.alpha * self.state.forces[i]);
                *kept = *r;
                finite &= r.is_finite();
            }
            if !finite {
                self.fail();
                return Err(StepError::NonFinite { t: t1 });
            }
            if refactor {
                self.stats.factorizations += 1;
                fresh = true;
                let clock = std::time::Instant::now();
                let factored = self.lu.factor(&self.values);
                self.stats.factor_time += clock.elapsed().as_secs_f64();
                if let Err(e) = factored {
                    self.fail();
                    return Err(StepError::Linear(e));
                }
                self.lu_h = h;
            }
            let clock = std::time::Instant::now();
            self.lu.solve(&mut self.rhs);
            self.stats.solve_time += clock.elapsed().as_secs_f64();
            let mut norm: f64 = 0.0;
            let mut scale: f64 = 1e-9;
            for (k, &da) in self.rhs.iter().enumerate() {
                let i = ff + k;
                tr.a[i] += da;
                tr.q[i] += bh2 * da;
                tr.v[i] += gh * da;
                norm = norm.max(bh2 * da.abs());
                scale = scale.max((tr.q[i] - self.state.q[i]).abs());
            }
            if !norm.is_finite() {
                self.fail();
                return Err(StepError::NonFinite { t: t1 });
            }
            if norm <= p.tol * scale {
                // S Δa = r splits into the inertia change M Δa and (1 + α) ΔF: carry I and F
                // (free rows) to the corrected state to first order. I's velocity and position
                // terms (γh, βh² times the gyroscopic ones) are left in ΔF: O(h) of M Δa.
                let clock = std::time::Instant::now();
                // M is symmetric, so the gather-form Mᵀ Δa is M Δa.
                self.runs
                    .mul_vec_transposed(&self.mass, &self.rhs, &mut self.inertia_change);
                self.stats.force_update_time += clock.elapsed().as_secs_f64();
                for (k, (r, di)) in self.residual.iter().zip(&self.inertia_change).enumerate() {
                    tr.inertia[ff + k] += di;
                    tr.forces[ff + k] += (r - di) / (1.0 + p.alpha);
                }
                tr.t = t1;
                return Ok(());
            }
            // Slow contraction with an old matrix: refresh it. With a fresh one, keep iterating.
            if norm > p.refactor_rate * last && !fresh {
                self.lu_h = f64::NAN;
            }
            if norm > 1e6 * last {
                break;
            }
            fresh = false;
            last = norm;
        }
        self.fail();
        Err(StepError::NoConvergence { t: t0, h })
    }

    fn fail(&mut self) {
        self.stats.failed_steps += 1;
        self.lu_h = f64::NAN;
    }
}

/// The next step of a communication interval of length `interval` with `remaining` left, at a
/// level of step `level_h`, and whether it counts as one of the level's steps (with the factor
/// that scales its error estimate, second order in h, to the level's step). Where the level's
/// step divides the interval (to round-off), the level's steps and, after a level change within
/// the interval, a remainder that does not count. Else what remains split into equal steps no
/// longer than the level's: an interval of 2.5 ms at 1 ms takes 3 × 0.833 ms, whose one
/// factorization serves every such interval, instead of a remainder step that changes the
/// matrix twice per interval; such a step counts if it is longer than the next level's,
/// `deeper_h`.
fn interval_step(remaining: f64, level_h: f64, deeper_h: f64, interval: f64) -> (f64, Option<f64>) {
    let whole = |r: f64| (r - r.round()).abs() <= 1e-6 * r.round().max(1.0);
    if whole(interval / level_h) {
        let h = if remaining <= level_h * (1.0 + 1e-6) {
            remaining
        } else {
            level_h
        };
        return (h, (h >= level_h * (1.0 - 1e-6)).then_some(1.0));
    }
    let n = (remaining / level_h - 1e-6).ceil().max(1.0);
    let h = remaining / n;
    (
        h,
        (h > deeper_h * (1.0 + 1e-6)).then(|| (level_h / h).powi(2)),
    )
}
