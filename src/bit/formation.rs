//! Khulief's formation law with a drillability law for the bottom's advance (docs/drilling.md,
//! "formation"): the rock is a spring k_f on the bit's penetration below a bottom surface that
//! undulates by x0 sin θ, and the bottom advances at the rate Bingham's drillability law gives.

use super::{BitLaw, BitLoad, BitState, Cut, Feed, PaperBit, Steady};
use std::f64::consts::TAU;

/// The formation law.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FormationBit {
    /// k_f, x0 and the torque law of the paper.
    pub paper: PaperBit,
    /// Depth cut per revolution per newton of WOB, c_d (m/N): Bingham's law R = K N (W/d_b)
    /// with weight exponent 1, c_d = K/d_b.
    pub drillability: f64,
}

impl FormationBit {
    /// 3.5 mm per revolution at 100 kN: the paper's well drills 3.5 mm/s at 60 rpm (the FMI
    /// parameter `formation_drillability`'s default).
    pub const DEFAULT_DRILLABILITY: f64 = crate::constants::FORMATION_DRILLABILITY.start;

    /// The paper's constants with the default drillability.
    pub fn new(paper: PaperBit) -> Self {
        FormationBit {
            paper,
            drillability: Self::DEFAULT_DRILLABILITY,
        }
    }

    /// ROP = c_d W max(ω, 0)/2π (drillability law): a bit that does not turn does not cut.
    pub fn rop(&self, wob: f64, spin: f64) -> f64 {
        self.drillability * wob.max(0.0) * spin.max(0.0) / TAU
    }
}

impl BitLaw for FormationBit {
    /// F_WOB = k_f δ for δ = z − B − x0 sin θ > 0, else 0 (lift-off); T_TOB = f(ω) F_WOB with the
    /// paper's f (§3.3).
    fn load(&self, cut: &Cut, s: &BitState) -> BitLoad {
        let p = &self.paper;
        let (sin, cos) = s.angle.sin_cos();
        let penetration = s.position - cut.bottom() - p.x0 * sin;
        if penetration <= 0.0 {
            return BitLoad::default();
        }
        p.load_with_torque(p.kf * penetration, -p.kf * p.x0 * cos, p.kf, s)
    }

    fn steady(&self, feed: Feed, spin: f64, _wob_setpoint: f64) -> Option<Steady> {
        let wob = match feed {
            Feed::Wob(w) => w,
            Feed::Rop(r) => {
                let per_newton = self.rop(1.0, spin);
                if per_newton <= 0.0 {
                    return None;
                }
                r / per_newton
            }
        };
        Some(Steady {
            wob,
            tob: self.paper.torque_factor(&BitState::turning(spin)).0 * wob,
            rop: self.rop(wob, spin),
            depth: self.drillability * wob.max(0.0),
        })
    }

    /// At θ = 0 the undulation is zero: the bit is W/k_f below the bottom.
    fn start_bottom(&self, steady: &Steady) -> f64 {
        if self.paper.kf > 0.0 {
            -steady.wob / self.paper.kf
        } else {
            0.0
        }
    }

    /// The bottom advances by h ROP(W, ω) (explicit: its time constant k_f c_d ω/2π is about
    /// a second, ten thousand steps).
    fn bottom_after(&self, cut: &Cut, h: f64, s: &BitState, load: &BitLoad) -> f64 {
        cut.bottom() + h * self.rop(load.wob, s.spin)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn derivatives_lift_off_and_steady_state() {
        let bit = FormationBit::new(PaperBit::default());
        let cut = Cut::steady(0.0, 0.0, -4e-3, 3.5e-3, TAU);
        let s = BitState {
            angle: 0.7,
            spin: 1.3,
            position: 0.0,
            wob_setpoint: 0.0,
            stick: None,
        };
        crate::bit::tests::check_derivatives(&bit, &cut, s, 1e-6);
        // 25 MN/m: lifted 5 mm above the bottom, the bit carries nothing.
        let lifted = BitState {
            position: -9e-3,
            ..s
        };
        assert_eq!(bit.load(&cut, &lifted), BitLoad::default());
        // The calibration: 100 kN at 60 rpm drills 3.5 mm/s; and the two steady forms agree.
        let at_wob = bit.steady(Feed::Wob(1e5), TAU, 0.0).unwrap();
        assert!((at_wob.rop - 3.5e-3).abs() < 1e-15);
        let at_rop = bit.steady(Feed::Rop(at_wob.rop), TAU, 0.0).unwrap();
        assert!((at_rop.wob - 1e5).abs() < 1e-6);
        // At the start's bottom and θ = 0 the law carries the steady WOB.
        let start = Cut::steady(0.0, 0.0, bit.start_bottom(&at_wob), at_wob.depth, TAU);
        let l = bit.load(
            &start,
            &BitState {
                angle: 0.0,
                spin: TAU,
                ..s
            },
        );
        assert!((l.wob - 1e5).abs() < 1e-6 && (l.tob - at_wob.tob).abs() < 1e-6);
        assert!(bit.steady(Feed::Rop(1e-3), 0.0, 0.0).is_none());
    }
}
