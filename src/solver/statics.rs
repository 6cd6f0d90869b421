//! Static (or steady-motion) equilibrium I(q, q̇, 0) + F(q, q̇) = 0 for a given velocity field, by
//! Newton with adaptive load stepping (docs/physics.md, "The steady start"). With q̇ = 0 it is the
//! static equilibrium; with the velocity of steady rotation and feed it is the steady drilling
//! state.

use super::{Dynamics, SparseLu, Tangent};
use crate::Error;

/// Largest change of any coordinate in one Newton iteration (m or rad).
const MAX_STEP: f64 = 0.5;
/// Newton iterations between two progress reports within a load increment.
const REPORT_EVERY: usize = 25;

/// Solves the equilibrium of `model` at time t moving with velocities `v` (no acceleration),
/// starting from (and writing to) `q`. The external loads are ramped from 0 to 1; an increment
/// whose Newton iteration fails is cut. Each increment's outcome, and every 25th
/// iteration's residual, goes to `report`. Returns the number of Newton iterations.
pub fn solve_statics(
    model: &mut dyn Dynamics,
    t: f64,
    q: &mut [f64],
    v: &[f64],
    first_increment: f64,
    report: &mut dyn FnMut(&str),
) -> Result<usize, Error> {
    let n = model.dofs();
    let ff = model.first_free();
    let pattern = model.pattern().clone();
    let mut lu = SparseLu::new(&pattern).map_err(Error::Statics)?;
    let mut values = vec![0.0; pattern.nnz()];
    let zeros = vec![0.0; n];
    let mut inertia = vec![0.0; n];
    let mut forces = vec![0.0; n];
    let mut rhs = vec![0.0; n - ff];
    let mut good = q.to_vec();
    let (mut lambda, mut inc) = (0.0_f64, first_increment.clamp(1e-6, 1.0));
    let mut total = 0;
    while lambda < 1.0 {
        let target = (lambda + inc).min(1.0);
        model.set_load_scale(target);
        let mut converged = false;
        let (mut iterations, mut residual) = (0, f64::NAN);
        for _ in 0..100 {
            total += 1;
            iterations += 1;
            model.begin_step(q);
            values.fill(0.0);
            model.evaluate(
                t,
                q,
                v,
                &zeros,
                &mut inertia,
                &mut forces,
                Some(Tangent {
                    values: &mut values,
                    c_acc: 0.0,
                    c_vel: 0.0,
                    c_pos: 1.0,
                    w: 1.0,
                }),
            );
            for (k, r) in rhs.iter_mut().enumerate() {
                *r = -(inertia[ff + k] + forces[ff + k]);
            }
            residual = rhs.iter().fold(0.0_f64, |a, x| a.max(x.abs()));
            if iterations % REPORT_EVERY == 0 {
                report(&format!(
                    "statics: load {target:.4} of 1, iteration {iterations}: largest residual \
                     force {residual:.3e} N"
                ));
            }
            if rhs.iter().any(|x| !x.is_finite()) || lu.factor(&values).is_err() {
                break;
            }
            lu.solve(&mut rhs);
            // Damped Newton: no coordinate but the twists moves more than MAX_STEP in one
            // iteration.
            let big = rhs
                .iter()
                .enumerate()
                .filter(|&(k, _)| !model.is_free_rotation(ff + k))
                .fold(0.0_f64, |a, (_, x)| a.max(x.abs()));
            if big > MAX_STEP {
                rhs.iter_mut().for_each(|x| *x *= MAX_STEP / big);
            }
            let mut norm: f64 = 0.0;
            let mut scale: f64 = 1.0;
            for (k, dq) in rhs.iter().enumerate() {
                q[ff + k] += dq;
                norm = norm.max(dq.abs());
                scale = scale.max(q[ff + k].abs());
            }
            if !norm.is_finite() {
                break;
            }
            if norm <= 1e-11 * scale {
                converged = true;
                break;
            }
        }
        report(&format!(
            "statics: load {target:.4} of 1 {} after {iterations} iterations (largest residual \
             force {residual:.3e} N; {total} in all)",
            if converged {
                "converged"
            } else {
                "not converged: the increment is cut"
            }
        ));
        if converged {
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
    Ok(total)
}
