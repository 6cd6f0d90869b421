//! Bit–rock interaction laws behind one interface, and the hole bottom the bit cuts
//! (docs/drilling.md). A law is stateless: what the bit has cut so far lives in a [`Cut`], which
//! the law reads inside Newton and advances once per committed step.

#![deny(missing_docs)]

mod cut;
mod detournay;
mod formation;
mod prescribed;

pub use cut::{Cut, RECORD_ANGLE};
pub use detournay::DetournayBit;
pub use formation::FormationBit;
pub use prescribed::PaperBit;

use crate::friction::Stick;

/// What a bit law sees of the bit.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct BitState {
    /// Rotation angle since the start θ_bit (rad).
    pub angle: f64,
    /// Spin rate ω_bit (rad/s).
    pub spin: f64,
    /// The bit's displacement along the hole axis since the start, positive down (m).
    pub position: f64,
    /// The WOB setpoint (N): only the prescribed law uses it, as its static weight W0.
    pub wob_setpoint: f64,
    /// Under the stick law, its constants (the stick distance in radians, the band in rad/s) and
    /// the bit's memory:
    /// the sign of the torque comes from the bit's angle instead of its spin.
    pub stick: Option<(Stick, BitStick)>,
}

/// The bit's memory under the stick law (docs/physics.md, "Static friction"): its angle at the
/// last committed step, its elastic slip ζ and whether it sticks.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BitStick {
    /// θ_bit at the last committed step (rad).
    pub angle: f64,
    /// The elastic slip ζ (units of the stick angle).
    pub slip: f64,
    /// Whether the bit stuck at the last committed step.
    pub stuck: bool,
}

/// The sign of the bit's rotation in its torque, with its slopes by spin and by angle.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RotationSign {
    /// The sign, in [−1, 1] sliding (beyond only while stuck, up to μ_s/μ_k).
    pub value: f64,
    /// ∂/∂ω_bit (s/rad).
    pub d_spin: f64,
    /// ∂/∂θ_bit (1/rad).
    pub d_angle: f64,
}

impl BitState {
    /// A bit turning at `spin` (rad/s) under the tanh law, at its start: the steady states.
    pub fn turning(spin: f64) -> Self {
        BitState {
            spin,
            ..BitState::default()
        }
    }

    /// The sign of the rotation in the bit's torque: tanh(ω/ω_s), or under the stick law the
    /// return-mapped slip ζ of the bit's angle (docs/physics.md, "Static friction").
    pub fn rotation_sign(&self, spin_scale: f64) -> RotationSign {
        match self.stick_slip() {
            Some((value, stuck)) => RotationSign {
                value,
                d_spin: 0.0,
                d_angle: match (stuck, self.stick) {
                    (true, Some((law, _))) => 1.0 / law.distance,
                    _ => 0.0,
                },
            },
            None => {
                let (t, dt) = tanh_with_slope(self.spin / spin_scale);
                RotationSign {
                    value: t,
                    d_spin: dt / spin_scale,
                    d_angle: 0.0,
                }
            }
        }
    }

    /// Under the stick law, the bit's slip ζ at this angle and whether it sticks.
    pub fn stick_slip(&self) -> Option<(f64, bool)> {
        let (law, m) = self.stick?;
        let trial = m.slip + (self.angle - m.angle) / law.distance;
        let ([z], stuck) = law.sign([trial], law.holds(m.stuck, self.spin));
        Some((z, stuck))
    }
}

/// The rock's axial force (upward along the hole) and torque (against the rotation) on the bit,
/// with their derivatives for the Newton matrix.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BitLoad {
    /// Weight on bit F_WOB (N), positive when the rock pushes the bit up the hole.
    pub wob: f64,
    /// Torque on bit T_TOB (N·m), positive against the rotation.
    pub tob: f64,
    /// ∂F_WOB/∂θ_bit (N/rad).
    pub dwob_dangle: f64,
    /// ∂T_TOB/∂θ_bit (N·m/rad).
    pub dtob_dangle: f64,
    /// ∂T_TOB/∂ω_bit (N·m·s/rad).
    pub dtob_dspin: f64,
    /// ∂F_WOB/∂z, z the bit's axial position (N/m).
    pub dwob_dposition: f64,
    /// ∂T_TOB/∂z (N).
    pub dtob_dposition: f64,
}

impl BitLoad {
    /// The load with every derivative dropped: a constant force (the steady start's statics).
    pub fn constant(wob: f64, tob: f64) -> Self {
        BitLoad {
            wob,
            tob,
            ..BitLoad::default()
        }
    }

    /// Every entry times k (statics ramps the bit's load with the weight).
    pub fn scaled(&self, k: f64) -> Self {
        BitLoad {
            wob: k * self.wob,
            tob: k * self.tob,
            dwob_dangle: k * self.dwob_dangle,
            dtob_dangle: k * self.dtob_dangle,
            dtob_dspin: k * self.dtob_dspin,
            dwob_dposition: k * self.dwob_dposition,
            dtob_dposition: k * self.dtob_dposition,
        }
    }
}

/// What holds steady drilling: the autodriller's WOB, or the block's feed rate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Feed {
    /// Drilling at this WOB (N).
    Wob(f64),
    /// Drilling at this rate of penetration (m/s).
    Rop(f64),
}

/// Steady drilling, revolution-averaged: WOB (N), TOB (N·m), ROP (m/s) and the depth of cut
/// per revolution (m; what the bit would cut per turn, also when it does not turn).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Steady {
    /// Weight on bit (N).
    pub wob: f64,
    /// Torque on bit (N·m).
    pub tob: f64,
    /// Rate of penetration (m/s).
    pub rop: f64,
    /// Depth of cut per revolution (m).
    pub depth: f64,
}

/// A bit–rock interaction law.
pub trait BitLaw: Send + std::fmt::Debug {
    /// The load at the bit's state, given what it has cut.
    fn load(&self, cut: &Cut, s: &BitState) -> BitLoad;
    /// Steady drilling at a WOB or a feed rate and a spin rate, averaged over a revolution;
    /// `None` if the law cannot tell (a prescribed force has no rate of penetration).
    fn steady(&self, feed: Feed, spin: f64, wob_setpoint: f64) -> Option<Steady>;
    /// Where the hole bottom is, relative to the bit, in steady drilling at `steady` (m, along
    /// the axis, positive down): what the start's cut memory is built from.
    fn start_bottom(&self, _steady: &Steady) -> f64 {
        0.0
    }
    /// The hole bottom below the bit (same measure as [`BitState::position`]) after a committed
    /// step of length h that ended in state s with load `load`.
    fn bottom_after(&self, cut: &Cut, h: f64, s: &BitState, load: &BitLoad) -> f64;
    /// Depth of cut per revolution (m): by default the bottom's advance over the last revolution.
    fn depth_of_cut(&self, cut: &Cut, _s: &BitState) -> f64 {
        cut.advance_per_revolution()
    }
}

/// tanh with its derivative: the regularized sign of the bit laws.
fn tanh_with_slope(x: f64) -> (f64, f64) {
    let t = x.tanh();
    (t, 1.0 - t * t)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A bit stuck under the stick law near angle 0.3 rad, 0.25 of its stick angle away.
    pub(super) const STUCK: (Stick, BitStick) = (
        Stick {
            static_ratio: 1.3,
            distance: 0.01,
            velocity: 0.05,
        },
        BitStick {
            angle: 0.2975,
            slip: 0.0,
            stuck: true,
        },
    );

    #[test]
    fn a_stuck_bit_turns_its_torque_with_the_angle() {
        let s = BitState {
            angle: 0.3,
            stick: Some(STUCK),
            ..BitState::default()
        };
        let sign = s.rotation_sign(1.0);
        assert!((sign.value - 0.25).abs() < 1e-12 && sign.d_angle == 100.0);
        // Past μ_s/μ_k it slides at the kinetic torque, the sign no longer the angle's.
        let slid = BitState { angle: 0.3175, ..s }.rotation_sign(1.0);
        assert_eq!((slid.value, slid.d_angle), (1.0, 0.0));
    }

    /// Central differences of a law's load in angle, spin and position against its derivatives,
    /// relative to `scale`.
    pub(super) fn check_derivatives(law: &dyn BitLaw, cut: &Cut, s: BitState, tol: f64) {
        let l = law.load(cut, &s);
        let scale = l.wob.abs().max(l.tob.abs()).max(1.0);
        let d = |f: &dyn Fn(f64) -> BitState, h: f64| {
            let (p, m) = (law.load(cut, &f(h)), law.load(cut, &f(-h)));
            ((p.wob - m.wob) / (2.0 * h), (p.tob - m.tob) / (2.0 * h))
        };
        let (wa, ta) = d(
            &|h| BitState {
                angle: s.angle + h,
                ..s
            },
            1e-6,
        );
        let (_, ts) = d(
            &|h| BitState {
                spin: s.spin + h,
                ..s
            },
            1e-6,
        );
        let (wp, tp) = d(
            &|h| BitState {
                position: s.position + h,
                ..s
            },
            1e-8,
        );
        let pairs = [
            ("dwob_dangle", wa, l.dwob_dangle, 1.0),
            ("dtob_dangle", ta, l.dtob_dangle, 1.0),
            ("dtob_dspin", ts, l.dtob_dspin, 1.0),
            ("dwob_dposition", wp, l.dwob_dposition, 1e-3),
            ("dtob_dposition", tp, l.dtob_dposition, 1e-3),
        ];
        for (name, fd, exact, unit) in pairs {
            assert!(
                (fd - exact).abs() <= tol * scale / unit,
                "{name}: finite difference {fd}, exact {exact}"
            );
        }
    }
}
