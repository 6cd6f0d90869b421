//! The model-constant parameters and the scenario fields they set (docs/fmi.md's table).

use super::vr;
use crate::config::Scenario;

/// A parameter's value in the scenario, integers and booleans as f64.
pub fn get(sc: &mut Scenario, r: u32) -> Option<f64> {
    match r {
        vr::BLADES => Some(sc.bit.blades as f64),
        vr::AUTODRILLER => Some(f64::from(u8::from(sc.feed.autodriller))),
        _ => slot(sc, r).map(|x| *x),
    }
}

/// Sets a parameter's value in the scenario (checked against the variable's range before).
pub fn set(sc: &mut Scenario, r: u32, x: f64) {
    match r {
        vr::BLADES => sc.bit.blades = x as u32,
        vr::AUTODRILLER => sc.feed.autodriller = x != 0.0,
        _ => {
            if let Some(slot) = slot(sc, r) {
                *slot = x;
            }
        }
    }
}

/// The scenario field a real model-constant parameter overrides.
fn slot(sc: &mut Scenario, r: u32) -> Option<&mut f64> {
    Some(match r {
        vr::INTERNAL_STEP => &mut sc.solver.internal_step,
        vr::STEP_TOLERANCE => &mut sc.solver.step_tolerance,
        vr::CONTACT_STIFFNESS => &mut sc.contact.stiffness,
        vr::CONTACT_EXPONENT => &mut sc.contact.exponent,
        vr::CONTACT_DAMPING => &mut sc.contact.damping,
        vr::CONTACT_HC_DAMPING => &mut sc.contact.hc_damping,
        vr::FRICTION_COEFFICIENT => &mut sc.friction.coefficient,
        vr::RAYLEIGH_ALPHA => &mut sc.damping.rayleigh_alpha,
        vr::RAYLEIGH_BETA => &mut sc.damping.rayleigh_beta,
        vr::HHT_ALPHA => &mut sc.solver.hht_alpha,
        vr::BIT_KF => &mut sc.bit.kf,
        vr::BIT_X0 => &mut sc.bit.x0,
        vr::BIT_MU => &mut sc.bit.mu,
        vr::BIT_ALPHA1 => &mut sc.bit.alpha1,
        vr::BIT_ALPHA2 => &mut sc.bit.alpha2,
        vr::MUD_DENSITY => &mut sc.mud.density,
        vr::MEMORY_BUDGET => &mut sc.limits.memory_budget,
        vr::MAX_BLOCK_VELOCITY => &mut sc.feed.max_block_velocity,
        vr::SSI_WINDOW => &mut sc.feed.ssi_window,
        vr::FORMATION_DRILLABILITY => &mut sc.bit.drillability,
        vr::ROCK_SPECIFIC_ENERGY => &mut sc.bit.rock_specific_energy,
        vr::CUTTING_FORCE_RATIO => &mut sc.bit.cutting_force_ratio,
        vr::CONTACT_STRESS => &mut sc.bit.contact_stress,
        vr::WEAR_LENGTH => &mut sc.bit.wear_length,
        vr::WEAR_FRICTION => &mut sc.bit.wear_friction,
        vr::BIT_GEOMETRY => &mut sc.bit.bit_geometry,
        _ => return None,
    })
}
