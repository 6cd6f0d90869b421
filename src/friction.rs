//! Static and kinetic friction as one elastoplastic law, the stick law (docs/physics.md, "Static
//! friction"): a contact carries its friction through an elastic slip ζ, in units of the stick
//! distance s_e, and the friction is μ_k F_n ζ. While |ζ| stays within μ_s/μ_k the contact sticks
//! and holds its force at rest; past it the contact slides with |ζ| = 1, the kinetic force. A
//! sliding contact whose trial slip falls back within 1 sticks again.
//!
//! The slip is a displacement, not a velocity, so a string at rest holds its trapped torque for
//! ever, where the tanh-smoothed law creeps at the speed its regularization needs to carry it.

use crate::autodiff::Real;

/// Which wall and bit friction a scenario asks for (the scenario key `friction.law`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum FrictionLaw {
    /// The paper's: Coulomb friction smoothed with tanh of the slip velocity at the wall, and
    /// the bit law's own tanh of the bit speed.
    #[default]
    Tanh,
    /// The stick law of this module at the wall and the bit: static and kinetic friction.
    Stick,
}

/// The stick law's constants: the scenario keys `friction.static_ratio`,
/// `friction.stick_distance` and `friction.stick_velocity`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stick {
    /// μ_s/μ_k ≥ 1: how much more a stuck contact holds than a sliding one carries.
    pub static_ratio: f64,
    /// Elastic slip s_e (m) at which a stuck wall contact carries its kinetic force.
    pub distance: f64,
    /// Karnopp's band v_s (m/s): a sliding contact slower than this holds up to the static
    /// force again, so that it comes to rest instead of creeping to rest.
    pub velocity: f64,
}

impl Stick {
    /// The default stick distance s_e (m).
    pub const DEFAULT_DISTANCE: f64 = 1e-3;
    /// The default μ_s/μ_k.
    pub const DEFAULT_STATIC_RATIO: f64 = 1.25;
    /// The default Karnopp band (m/s).
    pub const DEFAULT_VELOCITY: f64 = 5e-3;

    /// Whether a contact that stuck at the last step (`stuck`), or slides at `speed` (m/s, or
    /// rad/s for the bit, the band scaled alike) holds up to the static force.
    pub fn holds(&self, stuck: bool, speed: f64) -> bool {
        stuck || speed.abs() < self.velocity
    }

    /// The friction's direction and size ζ after the return mapping of the trial elastic slip
    /// `trial` (units of s_e), and whether the contact sticks: within the limit (μ_s/μ_k if the
    /// contact `holds`, else 1) ζ is the trial, beyond it the trial's direction.
    pub fn sign<S: Real, const N: usize>(&self, trial: [S; N], holds: bool) -> ([S; N], bool) {
        let limit = if holds { self.static_ratio } else { 1.0 };
        let size2 = trial.iter().fold(S::cst(0.0), |acc, &x| acc + x * x);
        if size2.value() <= limit * limit {
            return (trial, true);
        }
        let size = size2.sqrt();
        (trial.map(|x| x / size), false)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::autodiff::{Dual, seed1};

    const STICK: Stick = Stick {
        static_ratio: 1.5,
        distance: 1e-3,
        velocity: 1e-2,
    };

    #[test]
    fn a_stuck_contact_holds_up_to_the_static_ratio_then_slides_at_one() {
        assert_eq!(STICK.sign([1.4, 0.0], true), ([1.4, 0.0], true));
        assert_eq!(STICK.sign([0.0, -1.6], true), ([0.0, -1.0], false));
        // Sliding, the limit is the kinetic one: 1.4 slides, 0.9 sticks again.
        assert_eq!(STICK.sign([1.4], false), ([1.0], false));
        assert_eq!(STICK.sign([0.9], false), ([0.9], true));
        // Within Karnopp's band a sliding contact holds again.
        assert!(STICK.holds(false, -0.009) && !STICK.holds(false, 0.011));
        assert_eq!(STICK.sign([1.4], STICK.holds(false, 0.005)), ([1.4], true));
    }

    #[test]
    fn the_sliding_direction_has_the_slope_of_a_unit_vector() {
        // ζ = x/|x|: ∂ζ_0/∂x_1 = −x_0 x_1/|x|³, against the dual number.
        let x = [3.0, 4.0];
        let d = seed1(&x);
        let (z, stuck): ([Dual<f64, 2>; 2], bool) = STICK.sign(d, false);
        assert!(!stuck);
        let expected = -3.0 * 4.0 / 125.0;
        assert!((z[0].eps[1] - expected).abs() < 1e-15, "{}", z[0].eps[1]);
        assert!((z[0].re - 0.6).abs() < 1e-15);
    }
}
