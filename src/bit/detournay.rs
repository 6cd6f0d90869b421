//! The depth-of-cut law of Detournay & Defourny (1992) in the form of Richard, Germay & Detournay
//! (2007) (docs/drilling.md, "detournay"): cutting forces proportional to the depth of cut per
//! revolution, which the bit's own history sets (the bottom one blade pass back), plus friction
//! at the cutters' wearflats.

use super::{BitLaw, BitLoad, BitState, Cut, Feed, Steady, tanh_with_slope};
use std::f64::consts::TAU;

/// Depth of cut per revolution over which the wearflats take up their contact stress (m):
/// the regularization of the set-valued contact (W_f anywhere in [0, a l σ] at rest).
const WEARFLAT_DEPTH: f64 = 2e-4;
/// Spin rate that regularizes the sign of the bit torque (rad/s): a stuck bit holds torque up to
/// its static limit while creeping slower than this.
const STICK_SPIN: f64 = 0.05;

/// The law's constants (defaults: docs/drilling.md, after Richard et al. 2007, Table 1).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DetournayBit {
    /// Bit radius a (m).
    pub radius: f64,
    /// Intrinsic specific energy of the rock ε (Pa).
    pub specific_energy: f64,
    /// Ratio of the cutting force's axial to tangential component ζ.
    pub cutting_force_ratio: f64,
    /// Contact stress at the wearflats σ (Pa).
    pub contact_stress: f64,
    /// Total wearflat length l (m).
    pub wear_length: f64,
    /// Friction coefficient at the wearflats μ.
    pub wear_friction: f64,
    /// Bit geometry factor γ.
    pub geometry: f64,
    /// Number of blades n.
    pub blades: u32,
}

impl DetournayBit {
    /// The literature's constants (docs/drilling.md; the FMI parameters' defaults,
    /// [`crate::constants`]), radius 0: set it from the bit.
    pub const LITERATURE: DetournayBit = DetournayBit {
        radius: 0.0,
        specific_energy: crate::constants::ROCK_SPECIFIC_ENERGY.start,
        cutting_force_ratio: crate::constants::CUTTING_FORCE_RATIO.start,
        contact_stress: crate::constants::CONTACT_STRESS.start,
        wear_length: crate::constants::WEAR_LENGTH.start,
        wear_friction: crate::constants::WEAR_FRICTION.start,
        geometry: crate::constants::BIT_GEOMETRY.start,
        blades: crate::constants::BLADES.start as u32,
    };

    /// The literature's constants for a bit of radius a.
    pub fn with_radius(radius: f64) -> Self {
        DetournayBit {
            radius,
            ..Self::LITERATURE
        }
    }

    /// The angle between blades 2π/n: one blade pass.
    fn blade_pass(&self) -> f64 {
        TAU / self.blades as f64
    }

    /// The wearflats' full contact force a l σ (N).
    pub fn wearflat_force(&self) -> f64 {
        self.radius * self.wear_length * self.contact_stress
    }

    /// W = a ζ ε d + W_f and T0 = ½ a² ε d + ½ μ γ a W_f at depth of cut d > 0, with
    /// W_f = a l σ tanh(d/d_w), and their derivatives by d.
    fn forces(&self, d: f64) -> [f64; 4] {
        let a = self.radius;
        let (r, dr) = tanh_with_slope(d / WEARFLAT_DEPTH);
        let wf = self.wearflat_force();
        let friction_arm = 0.5 * self.wear_friction * self.geometry * a;
        let cut_w = a * self.cutting_force_ratio * self.specific_energy;
        let cut_t = 0.5 * a * a * self.specific_energy;
        [
            cut_w * d + wf * r,
            cut_t * d + friction_arm * wf * r,
            cut_w + wf * dr / WEARFLAT_DEPTH,
            cut_t + friction_arm * wf * dr / WEARFLAT_DEPTH,
        ]
    }

    /// The depth of cut at which the bit carries WOB w (Newton on the monotone W(d)).
    fn depth_at_wob(&self, w: f64) -> f64 {
        if w <= 0.0 {
            return 0.0;
        }
        let mut d = (w - self.wearflat_force()).max(0.0)
            / (self.radius * self.cutting_force_ratio * self.specific_energy);
        for _ in 0..100 {
            let [wd, _, dw, _] = self.forces(d);
            let step = (wd - w) / dw;
            d = (d - step).max(0.5 * d);
            if step.abs() <= 1e-14 * d.max(1e-9) {
                break;
            }
        }
        d
    }

    /// The depth of cut per revolution d = n (z − B(θ − 2π/n)) and ∂d/∂θ.
    fn depth(&self, cut: &Cut, s: &BitState) -> (f64, f64) {
        let n = self.blades as f64;
        let back = cut.at(s.angle - self.blade_pass());
        (n * (s.position - back.bottom), -n * back.slope)
    }
}

impl BitLaw for DetournayBit {
    /// For d > 0: W = a ζ ε d + W_f, T = (½ a² ε d + ½ μ γ a W_f) tanh(ω/ω_s); d ≤ 0 (the bit
    /// has lifted off its last cut): W = T = 0.
    fn load(&self, cut: &Cut, s: &BitState) -> BitLoad {
        let (d, dd_dangle) = self.depth(cut, s);
        if d <= 0.0 {
            return BitLoad::default();
        }
        let n = self.blades as f64;
        let [wob, torque, dw, dt] = self.forces(d);
        let sign = s.rotation_sign(STICK_SPIN);
        let g = sign.value;
        BitLoad {
            wob,
            tob: torque * g,
            dwob_dangle: dw * dd_dangle,
            dtob_dangle: dt * g * dd_dangle + torque * sign.d_angle,
            dtob_dspin: torque * sign.d_spin,
            dwob_dposition: dw * n,
            dtob_dposition: dt * g * n,
        }
    }

    fn steady(&self, feed: Feed, spin: f64, _wob_setpoint: f64) -> Option<Steady> {
        let d = match feed {
            Feed::Wob(w) => self.depth_at_wob(w),
            Feed::Rop(r) if spin > 0.0 => r * TAU / spin,
            Feed::Rop(_) => return None,
        };
        let [wob, torque, _, _] = if d > 0.0 { self.forces(d) } else { [0.0; 4] };
        Some(Steady {
            wob,
            tob: torque * BitState::turning(spin).rotation_sign(STICK_SPIN).value,
            rop: d * spin.max(0.0) / TAU,
            depth: d,
        })
    }

    /// Below the bit is the deeper of where it is and the surface the last blade left.
    fn bottom_after(&self, cut: &Cut, _h: f64, s: &BitState, _load: &BitLoad) -> f64 {
        s.position.max(cut.at(s.angle - self.blade_pass()).bottom)
    }

    fn depth_of_cut(&self, cut: &Cut, s: &BitState) -> f64 {
        self.depth(cut, s).0.max(0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn derivatives_and_steady_state() {
        let bit = DetournayBit::with_radius(0.1667);
        let w = 1e5;
        let st = bit.steady(Feed::Wob(w), TAU, 0.0).unwrap();
        // Away from the wearflat ramp, d = (W − a l σ)/(a ζ ε); at one revolution per second
        // the ROP is d per second.
        let d = (w - bit.wearflat_force()) / (0.1667 * 0.6 * 60e6);
        assert!((st.rop - d).abs() < 1e-9 * d, "{} vs {d}", st.rop);
        let cut = Cut::steady(0.0, 0.0, 0.0, st.depth, TAU);
        let s = BitState {
            angle: 0.0,
            spin: TAU,
            position: 0.0,
            wob_setpoint: 0.0,
            stick: None,
        };
        let l = bit.load(&cut, &s);
        assert!((l.wob - w).abs() < 1e-6 * w && (l.tob - st.tob).abs() < 1e-6 * st.tob);
        crate::bit::tests::check_derivatives(
            &bit,
            &cut,
            BitState {
                angle: 0.3,
                spin: 0.04,
                position: 1e-4,
                ..s
            },
            1e-5,
        );
        // Stuck under the stick law, the torque's sign follows the angle.
        crate::bit::tests::check_derivatives(
            &bit,
            &cut,
            BitState {
                angle: 0.3,
                spin: 0.0,
                position: 1e-4,
                stick: Some(crate::bit::tests::STUCK),
                ..s
            },
            1e-5,
        );
        // Lifted above its last cut, the bit carries nothing.
        let lifted = BitState { position: -d, ..s };
        assert_eq!(bit.load(&cut, &lifted), BitLoad::default());
    }
}
