//! The paper's bit law read literally (docs/drilling.md, "prescribed"): a force and torque that
//! depend on the bit's angle and speed but not on where the bit is. Kept for comparison only.

use super::{BitLaw, BitLoad, BitState, Cut, Feed, Steady};
use std::f64::consts::TAU;

/// The constants of the paper's law after Khulief et al.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PaperBit {
    /// Formation contact stiffness k_f (N/m).
    pub kf: f64,
    /// Formation undulation amplitude x0 (m).
    pub x0: f64,
    /// Torque coefficient μ_k (m).
    pub mu: f64,
    /// α1 (s/rad).
    pub alpha1: f64,
    /// α2 (s²/rad²).
    pub alpha2: f64,
}

impl Default for PaperBit {
    /// The paper's constants (the FMI parameters' defaults, [`crate::constants`]).
    fn default() -> Self {
        use crate::constants as c;
        PaperBit {
            kf: c::BIT_KF.start,
            x0: c::BIT_X0.start,
            mu: c::BIT_MU.start,
            alpha1: c::BIT_ALPHA1.start,
            alpha2: c::BIT_ALPHA2.start,
        }
    }
}

impl PaperBit {
    /// The torque factor f(ω) = μ_k (tanh ω + α1 ω/(1 + α2 ω²)) of T_TOB = f(ω) F_WOB (paper §3.3),
    /// tanh ω the stick law's sign under it (docs/physics.md, "Static friction"), and
    /// ∂f/∂ω, ∂f/∂θ.
    pub fn torque_factor(&self, s: &BitState) -> (f64, f64, f64) {
        let w = s.spin;
        let den = 1.0 + self.alpha2 * w * w;
        let sign = s.rotation_sign(1.0);
        let f = sign.value + self.alpha1 * w / den;
        let df = sign.d_spin + self.alpha1 * (1.0 - self.alpha2 * w * w) / (den * den);
        (self.mu * f, self.mu * df, self.mu * sign.d_angle)
    }

    /// The load of an axial force W (with ∂W/∂θ and ∂W/∂z) and the paper's torque f(ω) W.
    pub fn load_with_torque(
        &self,
        wob: f64,
        dwob_dangle: f64,
        dwob_dposition: f64,
        s: &BitState,
    ) -> BitLoad {
        let (f, df, df_dangle) = self.torque_factor(s);
        BitLoad {
            wob,
            tob: f * wob,
            dwob_dangle,
            dtob_dangle: f * dwob_dangle + df_dangle * wob,
            dtob_dspin: df * wob,
            dwob_dposition,
            dtob_dposition: f * dwob_dposition,
        }
    }
}

impl BitLaw for PaperBit {
    /// F_WOB = W0 + k_f x0 (1 − sin θ), T_TOB = μ_k (tanh ω + α1 ω/(1 + α2 ω²)) F_WOB (paper
    /// §3.3), W0 the WOB setpoint.
    fn load(&self, _cut: &Cut, s: &BitState) -> BitLoad {
        let (sin, cos) = s.angle.sin_cos();
        let wob = s.wob_setpoint + self.kf * self.x0 * (1.0 - sin);
        self.load_with_torque(wob, -self.kf * self.x0 * cos, 0.0, s)
    }

    /// sin θ averages to zero over a revolution: F_WOB = W0 + k_f x0. A force has no rate of
    /// penetration: the feed must be given.
    fn steady(&self, feed: Feed, spin: f64, wob_setpoint: f64) -> Option<Steady> {
        let Feed::Rop(rop) = feed else { return None };
        let wob = wob_setpoint + self.kf * self.x0;
        Some(Steady {
            wob,
            tob: self.torque_factor(&BitState::turning(spin)).0 * wob,
            rop,
            depth: if spin > 0.0 { rop * TAU / spin } else { 0.0 },
        })
    }

    /// The hole is wherever the bit has been deepest.
    fn bottom_after(&self, cut: &Cut, _h: f64, s: &BitState, _load: &BitLoad) -> f64 {
        cut.bottom().max(s.position)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn derivatives_match_finite_differences() {
        let cut = Cut::steady(0.0, 0.0, 0.0, 0.0, 1.0);
        let s = BitState {
            angle: 0.7,
            spin: 1.3,
            position: 0.0,
            wob_setpoint: 1e5,
            stick: None,
        };
        crate::bit::tests::check_derivatives(&PaperBit::default(), &cut, s, 1e-6);
        let stuck = BitState {
            stick: Some(crate::bit::tests::STUCK),
            ..s
        };
        crate::bit::tests::check_derivatives(&PaperBit::default(), &cut, stuck, 1e-6);
        // At θ = π/2 the undulation term vanishes: F_WOB = W0.
        let up = BitState {
            angle: std::f64::consts::FRAC_PI_2,
            ..s
        };
        assert_eq!(PaperBit::default().load(&cut, &up).wob, 1e5);
    }
}
