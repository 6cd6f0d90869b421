//! The model-constant parameters and the scenario fields they set: the scenario's table
//! ([`MODEL_CONSTANTS`](crate::config::MODEL_CONSTANTS)), looked up by the variable's name.

use crate::config::{NumberField, Scenario, model_constant};

/// The numeric model constant of value reference `r`, if it is one.
fn number(r: u32) -> Option<NumberField> {
    model_constant(super::variable(r)?.name)?.number
}

/// A parameter's value in the scenario, integers and booleans as f64.
pub fn get(sc: &Scenario, r: u32) -> Option<f64> {
    number(r).map(|n| (n.get)(sc))
}

/// Sets a parameter's value in the scenario (checked against the variable's range before).
pub fn set(sc: &mut Scenario, r: u32, x: f64) {
    if let Some(n) = number(r) {
        (n.set)(sc, x);
    }
}
