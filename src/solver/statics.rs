//! Static (or steady-motion) equilibrium I(q, q̇, 0) + F(q, q̇) = 0 for a given velocity field, by
//! damped Newton with adaptive load stepping (docs/physics.md, "The steady start"; the iteration
//! matrix's refresh in docs/numerics.md, "The steady start's solver"). With q̇ = 0 it is the
//! static equilibrium; with the velocity of steady rotation and feed it is the steady drilling
//! state.

use super::{Dynamics, SparseLu, Tangent};
use crate::Error;

/// Largest change of any coordinate in one Newton iteration (m or rad).
const MAX_STEP: f64 = 0.5;
/// Newton iterations between two progress reports within a load increment.
const REPORT_EVERY: usize = 25;
/// Newton iterations before a load increment counts as failed.
const MAX_ITERATIONS: usize = 100;
/// A correction with the last factorization is taken if it is at most this fraction of the
/// previous correction; else the loads' part is refreshed and the iteration done again.
const CONTRACTION: f64 = 0.5;

/// Which parts of the iteration matrix statics computes anew in each Newton iteration.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Refresh {
    /// The elements' part (the costly inertia and elastic tangents) once per load increment,
    /// the loads' part (contact, bit, moments) each iteration, and a correction with the last
    /// factorization kept when it contracts. An increment this fails is tried again with
    /// [`Refresh::Every`] before it is cut.
    Loads,
    /// The whole matrix every iteration, each factored: plain Newton.
    Every,
}

/// Which part of the iteration matrix an evaluation computes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Part {
    /// None: the residual only, the last factorization reused.
    Residual,
    /// The loads' part, added to the kept elements' part.
    Loads,
    /// The whole matrix (with [`Refresh::Loads`], its elements' part kept).
    All,
}

/// How one load increment's Newton iteration ended.
struct Outcome {
    converged: bool,
    iterations: usize,
    /// Largest residual force at the last iteration (N or N·m).
    residual: f64,
}

/// Solves the equilibrium of `model` at time t moving with velocities `v` (no acceleration),
/// starting from (and writing to) `q`, with the default [`Refresh::Loads`]
/// ([`solve_statics_with`]). Returns the number of Newton iterations.
pub fn solve_statics(
    model: &mut dyn Dynamics,
    t: f64,
    q: &mut [f64],
    v: &[f64],
    first_increment: f64,
    report: &mut dyn FnMut(&str),
) -> Result<usize, Error> {
    solve_statics_with(model, t, q, v, first_increment, Refresh::Loads, report)
}

/// Solves the equilibrium of `model` at time t moving with velocities `v` (no acceleration),
/// starting from (and writing to) `q`, the iteration matrix refreshed as `refresh` says. The
/// external loads are ramped from 0 to 1; an increment whose Newton iteration fails is cut.
/// Each increment's outcome, and every 25th iteration's residual, goes to `report`. Returns
/// the number of Newton iterations.
pub fn solve_statics_with(
    model: &mut dyn Dynamics,
    t: f64,
    q: &mut [f64],
    v: &[f64],
    first_increment: f64,
    refresh: Refresh,
    report: &mut dyn FnMut(&str),
) -> Result<usize, Error> {
    let mut newton = Newton::new(model)?;
    let mut good = q.to_vec();
    let (mut lambda, mut inc) = (0.0_f64, first_increment.clamp(1e-6, 1.0));
    while lambda < 1.0 {
        let target = (lambda + inc).min(1.0);
        model.set_load_scale(target);
        let mut outcome = newton.increment(model, t, q, v, refresh, target, report);
        if !outcome.converged && refresh == Refresh::Loads {
            report(&format!(
                "statics: load {target:.4} of 1 not converged after {} iterations with the \
                 elements' tangent kept: again with the whole tangent each iteration",
                outcome.iterations
            ));
            q.copy_from_slice(&good);
            outcome = newton.increment(model, t, q, v, Refresh::Every, target, report);
        }
        report(&format!(
            "statics: load {target:.4} of 1 {} after {} iterations (largest residual force \
             {:.3e} N; {} in all, {} factorizations)",
            if outcome.converged {
                "converged"
            } else {
                "not converged: the increment is cut"
            },
            outcome.iterations,
            outcome.residual,
            newton.total,
            newton.factorizations
        ));
        if outcome.converged {
            lambda = target;
            good.copy_from_slice(q);
            inc = (inc * 2.0).min(1.0);
        } else {
            q.copy_from_slice(&good);
            inc /= 4.0;
            if inc < 1e-6 {
                model.set_load_scale(1.0);
                return Err(Error::Statics(format!(
                    "static equilibrium not found: load stepping stalled at {:.4} of the load",
                    lambda
                )));
            }
        }
    }
    model.set_load_scale(1.0);
    Ok(newton.total)
}

/// Newton's workspaces: the factorization, the matrix and its kept elements' part, the forces
/// and the right-hand side (allocated once per solve).
struct Newton {
    lu: SparseLu,
    values: Vec<f64>,
    elements: Vec<f64>,
    zeros: Vec<f64>,
    inertia: Vec<f64>,
    forces: Vec<f64>,
    rhs: Vec<f64>,
    total: usize,
    factorizations: usize,
}

impl Newton {
    fn new(model: &dyn Dynamics) -> Result<Self, Error> {
        let (n, ff, nnz) = (model.dofs(), model.first_free(), model.pattern().nnz());
        Ok(Newton {
            lu: SparseLu::new(model.pattern()).map_err(Error::Statics)?,
            values: vec![0.0; nnz],
            elements: vec![0.0; nnz],
            zeros: vec![0.0; n],
            inertia: vec![0.0; n],
            forces: vec![0.0; n],
            rhs: vec![0.0; n - ff],
            total: 0,
            factorizations: 0,
        })
    }

    /// Newton's iteration at one load level, from q: each iteration's correction damped so
    /// that no coordinate but the twists moves more than MAX_STEP; converged when the
    /// correction is at most 1e-11 of the largest coordinate.
    #[allow(clippy::too_many_arguments)]
    fn increment(
        &mut self,
        model: &mut dyn Dynamics,
        t: f64,
        q: &mut [f64],
        v: &[f64],
        refresh: Refresh,
        target: f64,
        report: &mut dyn FnMut(&str),
    ) -> Outcome {
        let mut outcome = Outcome {
            converged: false,
            iterations: 0,
            residual: f64::NAN,
        };
        let mut last = f64::INFINITY;
        for iteration in 1..=MAX_ITERATIONS {
            self.total += 1;
            outcome.iterations = iteration;
            let part = match refresh {
                Refresh::Loads if iteration == 1 => Part::All,
                Refresh::Loads => Part::Residual,
                Refresh::Every => Part::All,
            };
            let Some(mut residual) = self.correction(model, t, q, v, refresh, part) else {
                return outcome;
            };
            // A NaN correction does not contract either.
            let contracts = largest(&self.rhs) <= CONTRACTION * last;
            if part == Part::Residual && !contracts {
                match self.correction(model, t, q, v, refresh, Part::Loads) {
                    Some(r) => residual = r,
                    None => return outcome,
                }
            }
            outcome.residual = residual;
            if iteration % REPORT_EVERY == 0 {
                report(&format!(
                    "statics: load {target:.4} of 1, iteration {iteration}: largest residual \
                     force {residual:.3e} N"
                ));
            }
            let (norm, scale) = self.apply(model, q);
            if !norm.is_finite() {
                return outcome;
            }
            if norm <= 1e-11 * scale {
                outcome.converged = true;
                return outcome;
            }
            last = norm;
        }
        outcome
    }

    /// The Newton correction at q into `rhs`: the residual −(I + F) on the free rows, solved
    /// with the matrix `part` says (factored anew unless the residual only). Returns the
    /// largest residual force, or None if it or the matrix is not finite or singular.
    fn correction(
        &mut self,
        model: &mut dyn Dynamics,
        t: f64,
        q: &[f64],
        v: &[f64],
        refresh: Refresh,
        part: Part,
    ) -> Option<f64> {
        model.begin_step(q);
        match (part, refresh) {
            (Part::Residual, _) => self.evaluate(model, t, q, v, None),
            (Part::All, Refresh::Every) => self.evaluate(model, t, q, v, Some(true)),
            (Part::All, Refresh::Loads) => {
                self.evaluate(model, t, q, v, Some(true));
                std::mem::swap(&mut self.values, &mut self.elements);
                self.evaluate(model, t, q, v, Some(false));
                // The elements' part: the whole matrix less the loads'.
                for (e, l) in self.elements.iter_mut().zip(&self.values) {
                    *e -= l;
                }
                self.add_elements();
            }
            (Part::Loads, _) => {
                self.evaluate(model, t, q, v, Some(false));
                self.add_elements();
            }
        }
        let ff = model.first_free();
        for (k, r) in self.rhs.iter_mut().enumerate() {
            *r = -(self.inertia[ff + k] + self.forces[ff + k]);
        }
        if self.rhs.iter().any(|x| !x.is_finite()) {
            return None;
        }
        if part != Part::Residual {
            self.factorizations += 1;
            self.lu.factor(&self.values).ok()?;
        }
        let residual = largest(&self.rhs);
        self.lu.solve(&mut self.rhs);
        Some(residual)
    }

    /// I + F at (q, v, 0), and the iteration matrix ∂(I + F)/∂q into `values` if asked: with
    /// the elements' part (`Some(true)`) or without (`Some(false)`).
    fn evaluate(
        &mut self,
        model: &mut dyn Dynamics,
        t: f64,
        q: &[f64],
        v: &[f64],
        elements: Option<bool>,
    ) {
        let tangent = elements.map(|elements| {
            self.values.fill(0.0);
            Tangent {
                values: &mut self.values,
                c_acc: 0.0,
                c_vel: 0.0,
                c_pos: 1.0,
                w: 1.0,
                elements,
            }
        });
        model.evaluate(
            t,
            q,
            v,
            &self.zeros,
            &mut self.inertia,
            &mut self.forces,
            tangent,
        );
    }

    /// Adds the kept elements' part to the loads' part in `values`.
    fn add_elements(&mut self) {
        for (l, e) in self.values.iter_mut().zip(&self.elements) {
            *l += e;
        }
    }

    /// Damped Newton: scales the correction so that no coordinate but the twists moves more
    /// than MAX_STEP, and adds it to q. Returns the largest change and the largest coordinate
    /// (at least 1).
    fn apply(&mut self, model: &dyn Dynamics, q: &mut [f64]) -> (f64, f64) {
        let ff = model.first_free();
        let big = self
            .rhs
            .iter()
            .enumerate()
            .filter(|&(k, _)| !model.is_free_rotation(ff + k))
            .fold(0.0_f64, |a, (_, x)| a.max(x.abs()));
        if big > MAX_STEP {
            self.rhs.iter_mut().for_each(|x| *x *= MAX_STEP / big);
        }
        let (mut norm, mut scale) = (0.0_f64, 1.0_f64);
        for (k, dq) in self.rhs.iter().enumerate() {
            q[ff + k] += dq;
            norm = norm.max(dq.abs());
            scale = scale.max(q[ff + k].abs());
        }
        (norm, scale)
    }
}

/// Largest absolute entry.
fn largest(x: &[f64]) -> f64 {
    x.iter().fold(0.0_f64, |a, v| a.max(v.abs()))
}
