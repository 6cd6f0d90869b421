//! Bit–rock interaction laws behind one interface (DESIGN.md §3.4).

/// What a bit law sees: the bit's rotation angle and spin rate, and the WOB setpoint.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BitState {
    /// Rotation angle θ_bit (rad).
    pub angle: f64,
    /// Spin rate ω_bit (rad/s).
    pub spin: f64,
    /// Static weight on bit W0 (N).
    pub wob_setpoint: f64,
    /// How far the bit is below the hole bottom along the hole axis (m); the bottom is drilled
    /// at the block velocity, so this is the bit's axial displacement less the top's feed.
    pub depth: f64,
}

/// The rock's axial force (upward along the hole) and torque (against the rotation) on the bit,
/// with their derivatives for the Newton matrix.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct BitLoad {
    pub wob: f64,
    pub tob: f64,
    pub dwob_dangle: f64,
    pub dtob_dangle: f64,
    pub dtob_dspin: f64,
    pub dwob_ddepth: f64,
    pub dtob_ddepth: f64,
}

/// A bit–rock interaction law.
pub trait BitLaw: Send + std::fmt::Debug {
    fn load(&self, state: &BitState) -> BitLoad;
    /// The load averaged over a revolution at the state's spin rate: what steady drilling
    /// carries (the start state), without the angle-periodic part.
    fn mean_load(&self, state: &BitState) -> BitLoad {
        self.load(state)
    }
}

/// The paper's law after Khulief et al.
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
    fn default() -> Self {
        PaperBit {
            kf: 2.5e7,
            x0: 1e-3,
            mu: 0.04,
            alpha1: 2.0,
            alpha2: 1.0,
        }
    }
}

impl BitLaw for PaperBit {
    /// F_WOB = W0 + k_f x0 (1 − sin θ), T_TOB = μ_k (tanh ω + α1 ω/(1 + α2 ω²)) F_WOB (§3.4).
    fn load(&self, s: &BitState) -> BitLoad {
        let (sin, cos) = s.angle.sin_cos();
        let wob = s.wob_setpoint + self.kf * self.x0 * (1.0 - sin);
        let dwob_dangle = -self.kf * self.x0 * cos;
        let w = s.spin;
        let den = 1.0 + self.alpha2 * w * w;
        let f = w.tanh() + self.alpha1 * w / den;
        let df = 1.0 - w.tanh().powi(2) + self.alpha1 * (1.0 - self.alpha2 * w * w) / (den * den);
        BitLoad {
            wob,
            tob: self.mu * f * wob,
            dwob_dangle,
            dtob_dangle: self.mu * f * dwob_dangle,
            dtob_dspin: self.mu * df * wob,
            dwob_ddepth: 0.0,
            dtob_ddepth: 0.0,
        }
    }

    /// sin θ averages to zero over a revolution: F_WOB = W0 + k_f x0.
    fn mean_load(&self, s: &BitState) -> BitLoad {
        let quarter = self.load(&BitState { angle: 0.0, ..*s });
        BitLoad {
            dwob_dangle: 0.0,
            dtob_dangle: 0.0,
            ..quarter
        }
    }
}

/// Khulief et al.'s form of the law, which the paper cites: the formation is a spring k_f on the
/// bit's depth below a bottom whose surface undulates by x0 (1 − sin θ), so
/// F_WOB = max(0, W0 + k_f (x0 (1 − sin θ) + depth)) — the rock restrains the bit, and the bit
/// leaves the bottom (F_WOB = 0) when it lifts off. Same torque law as [`PaperBit`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FormationBit(pub PaperBit);

impl BitLaw for FormationBit {
    fn load(&self, s: &BitState) -> BitLoad {
        let surface = self.0.load(s);
        let b = &self.0;
        let wob = surface.wob + b.kf * s.depth;
        if wob <= 0.0 {
            // Off the bottom: no force, no torque.
            return BitLoad::default();
        }
        let f = surface.tob / surface.wob.max(f64::MIN_POSITIVE);
        let df = surface.dtob_dspin / surface.wob.max(f64::MIN_POSITIVE);
        BitLoad {
            wob,
            tob: f * wob,
            dwob_dangle: surface.dwob_dangle,
            dtob_dangle: f * surface.dwob_dangle,
            dtob_dspin: df * wob,
            dwob_ddepth: b.kf,
            dtob_ddepth: f * b.kf,
        }
    }

    /// At the bottom (depth 0, which the start state defines), averaged over a revolution.
    fn mean_load(&self, s: &BitState) -> BitLoad {
        let full = self.load(&BitState {
            angle: 0.0,
            depth: 0.0,
            ..*s
        });
        BitLoad {
            dwob_dangle: 0.0,
            dtob_dangle: 0.0,
            dwob_ddepth: 0.0,
            dtob_ddepth: 0.0,
            ..full
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn derivatives_match_finite_differences() {
        let bit = PaperBit::default();
        let s = BitState {
            angle: 0.7,
            spin: 1.3,
            wob_setpoint: 1e5,
            depth: 0.0,
        };
        let l = bit.load(&s);
        let h = 1e-6;
        let at = |angle: f64, spin: f64| bit.load(&BitState { angle, spin, ..s });
        let (ap, am) = (at(0.7 + h, 1.3), at(0.7 - h, 1.3));
        assert!(((ap.wob - am.wob) / (2.0 * h) - l.dwob_dangle).abs() < 1e-3);
        assert!(((ap.tob - am.tob) / (2.0 * h) - l.dtob_dangle).abs() < 1e-4);
        let (sp, sm) = (at(0.7, 1.3 + h), at(0.7, 1.3 - h));
        assert!(((sp.tob - sm.tob) / (2.0 * h) - l.dtob_dspin).abs() < 1e-4);
        // At θ = π/2 the undulation term vanishes: F_WOB = W0.
        assert_eq!(at(std::f64::consts::FRAC_PI_2, 0.0).wob, 1e5);
    }

    #[test]
    fn formation_law_derivatives_and_lift_off() {
        let bit = FormationBit(PaperBit::default());
        let s = BitState {
            angle: 0.7,
            spin: 1.3,
            wob_setpoint: 1e5,
            depth: -1e-3,
        };
        let l = bit.load(&s);
        let h = 1e-7;
        let at = |depth: f64| bit.load(&BitState { depth, ..s });
        let (p, m) = (at(s.depth + h), at(s.depth - h));
        assert!(((p.wob - m.wob) / (2.0 * h) - l.dwob_ddepth).abs() < 1e-3 * l.dwob_ddepth);
        assert!(((p.tob - m.tob) / (2.0 * h) - l.dtob_ddepth).abs() < 1e-3 * l.dtob_ddepth);
        let ha = 1e-6;
        let turned = |a: f64| bit.load(&BitState { angle: a, ..s });
        let (p, m) = (turned(0.7 + ha), turned(0.7 - ha));
        assert!(((p.tob - m.tob) / (2.0 * ha) - l.dtob_dangle).abs() < 1e-4 * l.tob);
        // 25 MN/m: lifted 5 mm above the bottom, the bit carries nothing.
        assert_eq!(at(-5e-3).wob, 0.0);
    }
}
