//! The feed at the top of the string (docs/drilling.md, "The feed"): an autodriller that holds
//! a setpoint the way a rig's does, from the surface measurement. In its WOB mode the surface
//! WOB is the off-bottom hook load less the hook load; a PI loop on its error sets the block
//! velocity, limited to [0, max_block_velocity]. The torque and differential-pressure modes
//! run the same loop on their error divided by its sensitivity to the WOB, so that one tuning
//! serves each; the ROP mode feeds at its setpoint.

use crate::Error;
use crate::constants as c;

/// Crossover of the WOB loop (rad/s): a tenth of the first axial mode of a 6 km string
/// (c/2L ≈ 0.4 Hz ≈ 2.7 rad/s), so that the string's axial resonance stays out of the loop.
const CROSSOVER: f64 = 0.15;
/// Integral time as a multiple of 1/crossover: about 75° phase margin on the integrating plant.
const INTEGRAL_TIMES: f64 = 4.0;
/// Time constant of the hook-load filter (s), as the rig's load cell signal is smoothed.
const FILTER_TIME: f64 = 1.0;
/// A block slower than this (m/s) is still: off bottom, the hook load is then the zero.
const STILL: f64 = 1e-4;

/// What the autodriller holds (the input `autodriller_mode`), as drillers and OSDC's Rig
/// schema name the modes.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Mode {
    /// The surface WOB at `wob_setpoint`.
    #[default]
    Wob,
    /// The block fed at `rop_setpoint`.
    Rop,
    /// The surface torque at `torque_setpoint`.
    Torque,
    /// The mud motor's differential pressure at `differential_pressure_setpoint`.
    DifferentialPressure,
}

impl Mode {
    /// The mode of the input's value: 1 wob, 2 rop, 3 torque, 4 differential_pressure.
    pub fn from_input(x: f64) -> Result<Mode, Error> {
        Ok(match x {
            1.0 => Mode::Wob,
            2.0 => Mode::Rop,
            3.0 => Mode::Torque,
            4.0 => Mode::DifferentialPressure,
            _ => {
                return Err(Error::Scenario(format!(
                    "autodriller_mode {x}: 1 (wob), 2 (rop), 3 (torque) or 4 \
                     (differential_pressure)"
                )));
            }
        })
    }

    /// The input's value of the mode.
    pub fn input(self) -> f64 {
        match self {
            Mode::Wob => 1.0,
            Mode::Rop => 2.0,
            Mode::Torque => 3.0,
            Mode::DifferentialPressure => 4.0,
        }
    }
}

/// The autodriller's mode and the setpoints of the modes other than WOB (the inputs
/// `autodriller_mode`, `rop_setpoint`, `torque_setpoint`, `differential_pressure_setpoint`).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Setpoints {
    /// What is held.
    pub mode: Mode,
    /// ROP (m/s).
    pub rop: f64,
    /// Surface torque (N·m).
    pub torque: f64,
    /// The motor's differential pressure (Pa).
    pub differential_pressure: f64,
}

impl Setpoints {
    /// The WOB mode and the inputs' start values.
    pub const DEFAULT: Setpoints = Setpoints {
        mode: Mode::Wob,
        rop: c::ROP_SETPOINT.start,
        torque: c::TORQUE_SETPOINT.start,
        differential_pressure: c::DIFFERENTIAL_PRESSURE_SETPOINT.start,
    };
}

impl Default for Setpoints {
    fn default() -> Self {
        Setpoints::DEFAULT
    }
}

/// What the rig measures at the surface for the autodriller, unfiltered.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Measured {
    /// Hook load (N).
    pub hook_load: f64,
    /// Surface torque (N·m).
    pub surface_torque: f64,
    /// The mud motor's differential pressure (Pa; 0 without a motor).
    pub differential_pressure: f64,
}

/// The autodriller's settings and state.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Autodriller {
    /// Proportional gain K_p (m/s per N of WOB error).
    pub gain: f64,
    /// Integral time T_i (s).
    pub integral_time: f64,
    /// Largest block velocity (m/s).
    pub max_velocity: f64,
    /// The surface WOB's zero: the hook load with the bit off bottom (N).
    pub off_bottom_hook_load: f64,
    /// The filtered hook load (N).
    pub hook_load: f64,
    /// The filtered surface torque (N·m).
    pub surface_torque: f64,
    /// The filtered differential pressure of the motor (Pa).
    pub differential_pressure: f64,
    /// The surface torque's sensitivity to the WOB (m): the torque mode's error over it is a
    /// WOB error.
    pub torque_per_wob: f64,
    /// The differential pressure's sensitivity to the torque on bit, 2π/(η_t V) (1/m³; 0
    /// without a motor).
    pub pressure_per_torque: f64,
    /// The integral part of the command: the feed of steady drilling (m/s).
    pub integral: f64,
    /// The block velocity commanded (m/s).
    pub velocity: f64,
}

impl Autodriller {
    /// Tuned to a string of axial stiffness k (N/m), block to bit: the plant from block velocity
    /// to WOB is k/s, so K_p = ω_c/k puts the crossover at ω_c.
    pub fn tuned(axial_stiffness: f64, max_velocity: f64) -> Self {
        Autodriller {
            gain: CROSSOVER / axial_stiffness,
            integral_time: INTEGRAL_TIMES / CROSSOVER,
            max_velocity,
            off_bottom_hook_load: 0.0,
            hook_load: 0.0,
            surface_torque: 0.0,
            differential_pressure: 0.0,
            torque_per_wob: 0.0,
            pressure_per_torque: 0.0,
            integral: 0.0,
            velocity: 0.0,
        }
    }

    /// Starts in steady drilling: the surface measurements at WOB W0 and feed v0, with the
    /// torque's sensitivity to the WOB (m) and the motor's pressure per torque (1/m³). As a
    /// driller zeroes the WOB indicator off bottom, the zero is H0 + W0 (the drag is taken as
    /// unchanged on bottom).
    pub fn start(&mut self, at: &Measured, wob: f64, feed: f64, sensitivities: [f64; 2]) {
        self.off_bottom_hook_load = at.hook_load + wob;
        self.hook_load = at.hook_load;
        self.surface_torque = at.surface_torque;
        self.differential_pressure = at.differential_pressure;
        [self.torque_per_wob, self.pressure_per_torque] = sensitivities;
        self.integral = feed.clamp(0.0, self.max_velocity);
        self.velocity = self.integral;
    }

    /// The WOB the surface measurement shows (N).
    pub fn surface_wob(&self) -> f64 {
        self.off_bottom_hook_load - self.hook_load
    }

    /// One control step of length h with the surface measured now, to hold the mode's
    /// setpoint (`wob`, N, for the WOB mode): the block velocity. The integral stops while the
    /// command is saturated and the error would push it further, and it carries the feed from
    /// mode to mode, so that switching is bumpless. While the bit is `off_bottom` with the
    /// block still the zero follows the filtered hook load, as a driller zeroes the WOB
    /// indicator rotating off bottom; an engaged autodriller lowers the string at its largest
    /// velocity until the bit tags. Released (`released` the feed in effect), the command
    /// follows that feed, so that engaging again is bumpless.
    pub fn update(
        &mut self,
        h: f64,
        measured: &Measured,
        (wob, target): (f64, &Setpoints),
        off_bottom: bool,
        released: Option<f64>,
    ) -> f64 {
        let k = 1.0 - (-h / FILTER_TIME).exp();
        self.hook_load += k * (measured.hook_load - self.hook_load);
        self.surface_torque += k * (measured.surface_torque - self.surface_torque);
        self.differential_pressure +=
            k * (measured.differential_pressure - self.differential_pressure);
        let feed = released.unwrap_or(self.velocity);
        if off_bottom && feed.abs() < STILL {
            self.off_bottom_hook_load = self.hook_load;
        }
        if let Some(feed) = released {
            self.integral = feed.clamp(0.0, self.max_velocity);
            self.velocity = self.integral;
            return self.velocity;
        }
        if off_bottom {
            // Tagging bottom is the autodriller's first job; its loop starts at the tag.
            self.velocity = self.max_velocity;
            return self.velocity;
        }
        let error = match target.mode {
            Mode::Wob => wob - self.surface_wob(),
            Mode::Rop => {
                self.integral = target.rop.clamp(0.0, self.max_velocity);
                self.velocity = self.integral;
                return self.velocity;
            }
            Mode::Torque => (target.torque - self.surface_torque) / self.torque_per_wob,
            Mode::DifferentialPressure => {
                let per_wob = self.torque_per_wob * self.pressure_per_torque;
                (target.differential_pressure - self.differential_pressure) / per_wob
            }
        };
        let raw = self.integral + self.gain * error;
        self.velocity = raw.clamp(0.0, self.max_velocity);
        let saturated = (raw > self.max_velocity && error > 0.0) || (raw < 0.0 && error < 0.0);
        if !saturated {
            self.integral += h * self.gain / self.integral_time * error;
            self.integral = self.integral.clamp(0.0, self.max_velocity);
        }
        self.velocity
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Against an ideal plant dW/dt = k (v − ROP), ROP = c W: a setpoint step settles on the
    /// setpoint and the feed on c W_sp, as the closed loop's final-value theorem says.
    #[test]
    fn holds_a_setpoint_on_an_integrating_plant() {
        let (k, c) = (2e5, 3.5e-8);
        let mut ad = Autodriller::tuned(k, 0.02);
        let (weight, mut wob) = (2.5e6, 1e5);
        let at = |wob: f64| Measured {
            hook_load: weight - wob,
            ..Measured::default()
        };
        ad.start(&at(wob), wob, c * wob, [0.0; 2]);
        let h = 1e-2;
        for _ in 0..(200.0 / h) as usize {
            let v = ad.update(h, &at(wob), (1.5e5, &Setpoints::DEFAULT), false, None);
            wob += h * k * (v - c * wob);
        }
        assert!((wob - 1.5e5).abs() < 1e-3 * 1.5e5, "{wob}");
        assert!((ad.velocity - c * 1.5e5).abs() < 1e-3 * c * 1.5e5);
        assert!(ad.velocity <= ad.max_velocity);
    }
}
