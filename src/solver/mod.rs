//! Time integration (HHT-α with Newton), statics and the sparse linear solver (docs/numerics.md).
//!
//! The solver knows nothing of beams: a model is a [`Dynamics`], second-order equations
//! `I(q, q̇, q̈) + F(q, q̇, t) = 0` over coordinates whose first few are prescribed.

mod band;
mod hht;
mod linear;
mod statics;

pub use hht::{Hht, HhtParams, HhtState, IterationMatrix, StepMemory, StepStats};
use linear::ColumnRuns;
pub(crate) use linear::SparseLu;
pub use linear::SparsePattern;
pub use statics::{Refresh, solve_statics, solve_statics_with};

/// Where and how to add the iteration matrix
/// `c_acc ∂I/∂q̈ + c_vel ∂I/∂q̇ + c_pos ∂I/∂q + w (c_vel ∂F/∂q̇ + c_pos ∂F/∂q)` over the free rows and
/// columns, in the model's [`SparsePattern`] order.
pub struct Tangent<'a> {
    /// The matrix's values in the pattern's order, added to.
    pub values: &'a mut [f64],
    /// Weight of the acceleration derivatives.
    pub c_acc: f64,
    /// Weight of the velocity derivatives (γh in HHT).
    pub c_vel: f64,
    /// Weight of the position derivatives (βh² in HHT).
    pub c_pos: f64,
    /// Weight of the force part (1 + α in HHT).
    pub w: f64,
    /// Whether the elements' part (inertia, elastic and damping tangents) is added; the loads'
    /// part (imbalance, moments, contact, bit) always is.
    pub elements: bool,
}

/// A committed step: its end time and length, and the state and forces there.
pub struct StepEnd<'a> {
    /// Time at the end of the step (s).
    pub t: f64,
    /// The step's length (s).
    pub h: f64,
    /// Coordinates.
    pub q: &'a [f64],
    /// Velocities.
    pub v: &'a [f64],
    /// The inertia force I.
    pub inertia: &'a [f64],
    /// The other forces F (internal − external).
    pub forces: &'a [f64],
}

/// A mechanical model in the form the integrators need.
pub trait Dynamics {
    /// Number of coordinates, prescribed ones included.
    fn dofs(&self) -> usize;
    /// Coordinates `0..first_free()` are prescribed, the rest unknown.
    fn first_free(&self) -> usize;
    /// Pattern of the iteration matrix over the free coordinates.
    fn pattern(&self) -> &SparsePattern;
    /// Whether coordinate `i` is a rotation whose equation is nearly linear (a twist), which
    /// statics' damped Newton lets move freely: clamping a kilometre string's tens of radians
    /// of twist to the lateral motion's step would crawl.
    fn is_free_rotation(&self, _i: usize) -> bool {
        false
    }
    /// Writes the prescribed coordinates, velocities and accelerations at time `t + h`, given
    /// the state at `t` in the same slots.
    fn drive(&self, t: f64, h: f64, q: &mut [f64], v: &mut [f64], a: &mut [f64]);
    /// Inertia force I(q, q̇, q̈) and the other forces F = internal − external at time t, over
    /// all coordinates (the prescribed rows are the reactions); adds the iteration matrix if asked.
    #[allow(clippy::too_many_arguments)]
    fn evaluate(
        &mut self,
        t: f64,
        q: &[f64],
        v: &[f64],
        a: &[f64],
        inertia: &mut [f64],
        forces: &mut [f64],
        tangent: Option<Tangent<'_>>,
    );
    /// Called with the committed coordinates before each step (and each statics iteration):
    /// the model may update geometry it holds fixed during the step's iteration.
    fn begin_step(&mut self, q: &[f64]);
    /// Called after each committed step (internal steps included) with the committed state,
    /// e.g. to record maxima or advance state the model keeps outside q.
    fn end_step(&mut self, _step: &StepEnd<'_>) {}
    /// Called before a sequence of steps that is undone as a whole if one of them fails.
    fn checkpoint(&mut self) {}
    /// Undoes what `end_step` did since the last checkpoint.
    fn rollback(&mut self) {}
    /// Scales the external loads (statics load stepping); 1 is the full load.
    fn set_load_scale(&mut self, scale: f64);
}
