//! The mud motor: a positive-displacement motor (PDM) above the bit, driven by the mud that
//! flows through the string (docs/physics.md, "The mud motor"). Its rotor turns the bit relative
//! to the housing; the housing is the string's last section and carries the reaction.
//!
//! The motor is a volume machine with a leak: of the flow q through it, η_v q would fill the
//! cavities, and the seal lines leak G Δp back past the rotor, so the rotor turns at
//! ω = (2π/V)(η_v q − G Δp) \[M1\]. Read the other way, the rotor's speed sets the differential
//! pressure Δp = (η_v q − V ω/2π)/G, and the pressure the torque T = η_t V Δp/2π \[M2\]. The
//! leak G = η_v q_rated/p_stall makes the rotor stall (ω = 0) at the stall pressure at the rated
//! flow; at a lower flow it stalls at a proportionally lower pressure, as the parallel
//! speed–pressure lines of a PDM's performance chart say. Without flow the rotor is held by
//! the trapped mud: T = −c ω, the leak's damping.

#![deny(missing_docs)]

use std::f64::consts::TAU;

/// A PDM's data (the scenario key `string[i].motor`, SI).
#[derive(Clone, Copy, Debug, PartialEq, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Motor {
    /// Displacement V: the mud volume one rotor revolution passes (m³/rev).
    pub displacement: f64,
    /// Volumetric efficiency η_v (0–1]: the no-load speed is η_v q/V.
    pub volumetric_efficiency: f64,
    /// Torque efficiency η_t (0–1]: the torque is η_t V Δp/2π.
    pub torque_efficiency: f64,
    /// Differential pressure at which the rotor stops at the rated flow (Pa).
    pub stall_pressure: f64,
    /// The flow the stall pressure is given at (m³/s).
    pub rated_flow: f64,
    /// Polar moment of inertia of the rotor and the bit it turns (kg·m²).
    pub rotor_inertia: f64,
}

/// The motor's torque on the rotor and its slope by the rotor speed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MotorTorque {
    /// T (N·m), positive driving the rotor forwards.
    pub torque: f64,
    /// ∂T/∂ω (N·m·s/rad), −c.
    pub d_speed: f64,
}

impl Motor {
    /// The checks of a scenario's motor: every value positive, the efficiencies at most 1.
    pub fn check(&self) -> Result<(), String> {
        let positive = [
            ("displacement", self.displacement),
            ("volumetric_efficiency", self.volumetric_efficiency),
            ("torque_efficiency", self.torque_efficiency),
            ("stall_pressure", self.stall_pressure),
            ("rated_flow", self.rated_flow),
            ("rotor_inertia", self.rotor_inertia),
        ];
        for (key, x) in positive {
            if !(x.is_finite() && x > 0.0) {
                return Err(format!("motor.{key} {x} must be a positive number"));
            }
        }
        for (key, x) in [
            ("volumetric_efficiency", self.volumetric_efficiency),
            ("torque_efficiency", self.torque_efficiency),
        ] {
            if x > 1.0 {
                return Err(format!("motor.{key} {x} must be at most 1"));
            }
        }
        Ok(())
    }

    /// The seal lines' leak G (m³/(s·Pa)): η_v q_rated/p_stall \[M1\].
    pub fn leakage(&self) -> f64 {
        self.volumetric_efficiency * self.rated_flow / self.stall_pressure
    }

    /// The differential pressure across the motor at flow q (m³/s) with the rotor turning at ω
    /// (rad/s) relative to the housing: Δp = (η_v q − V ω/2π)/G \[M1\].
    pub fn differential_pressure(&self, flow: f64, speed: f64) -> f64 {
        (self.volumetric_efficiency * flow - self.displacement * speed / TAU) / self.leakage()
    }

    /// The torque on the rotor at flow q and rotor speed ω: T = η_t V Δp/2π \[M2\].
    pub fn torque(&self, flow: f64, speed: f64) -> MotorTorque {
        let k = self.torque_efficiency * self.displacement / TAU;
        MotorTorque {
            torque: k * self.differential_pressure(flow, speed),
            d_speed: -k * self.displacement / (TAU * self.leakage()),
        }
    }

    /// The rotor speed (rad/s) at which the motor carries `torque` at flow q: \[M1\] with
    /// Δp = 2π T/(η_t V) from \[M2\].
    pub fn speed_at(&self, flow: f64, torque: f64) -> f64 {
        let dp = TAU * torque / (self.torque_efficiency * self.displacement);
        TAU / self.displacement * (self.volumetric_efficiency * flow - self.leakage() * dp)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 6¾-in. 7/8-lobe motor's order of magnitude: 14.6 L/rev, 10 MPa stall at 2000 L/min.
    const MOTOR: Motor = Motor {
        displacement: 0.0146,
        volumetric_efficiency: 0.9,
        torque_efficiency: 0.8,
        stall_pressure: 10e6,
        rated_flow: 2000.0 / 60_000.0,
        rotor_inertia: 0.5,
    };

    #[test]
    fn the_rotor_turns_at_the_no_load_speed_and_stalls_at_the_stall_pressure() {
        let q = MOTOR.rated_flow;
        // No load: η_v q/V revolutions a second.
        let free = MOTOR.speed_at(q, 0.0);
        assert!((free - TAU * 0.9 * q / 0.0146).abs() < 1e-12);
        assert!(MOTOR.differential_pressure(q, free).abs() < 1e-6);
        // At rest the rated flow leaks through at the stall pressure.
        assert!((MOTOR.differential_pressure(q, 0.0) - 10e6).abs() < 1e-6);
        let stall = MOTOR.torque(q, 0.0).torque;
        assert!((stall - 0.8 * 0.0146 * 10e6 / TAU).abs() < 1e-9);
        assert!(MOTOR.speed_at(q, stall).abs() < 1e-12);
    }

    #[test]
    fn the_torque_slope_is_the_finite_difference() {
        let (q, w) = (0.02, 5.0);
        let h = 1e-5;
        let fd = (MOTOR.torque(q, w + h).torque - MOTOR.torque(q, w - h).torque) / (2.0 * h);
        let exact = MOTOR.torque(q, w).d_speed;
        assert!((fd - exact).abs() < 1e-6 * exact.abs(), "{fd} vs {exact}");
        // The torque is linear in ω, so speed_at inverts it exactly.
        let t = MOTOR.torque(q, w).torque;
        assert!((MOTOR.speed_at(q, t) - w).abs() < 1e-9);
    }
}
