//! The feed at the top of the string (docs/drilling.md, "The feed"): an autodriller that holds
//! the WOB setpoint the way a rig's does, from the surface measurement. The surface WOB is the
//! off-bottom hook load less the hook load; a PI loop on its error sets the block velocity,
//! limited to [0, max_block_velocity].

/// Crossover of the WOB loop (rad/s): a tenth of the first axial mode of a 6 km string
/// (c/2L ≈ 0.4 Hz ≈ 2.7 rad/s), so that the string's axial resonance stays out of the loop.
const CROSSOVER: f64 = 0.15;
/// Integral time as a multiple of 1/crossover: about 75° phase margin on the integrating plant.
const INTEGRAL_TIMES: f64 = 4.0;
/// Time constant of the hook-load filter (s), as the rig's load cell signal is smoothed.
const FILTER_TIME: f64 = 1.0;
/// A block slower than this (m/s) is still: off bottom, the hook load is then the zero.
const STILL: f64 = 1e-4;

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
            integral: 0.0,
            velocity: 0.0,
        }
    }

    /// Starts in steady drilling: hook load H0 at WOB W0 and feed v0. As a driller zeroes the
    /// WOB indicator off bottom, the zero is H0 + W0 (the drag is taken as unchanged on bottom).
    pub fn start(&mut self, hook_load: f64, wob: f64, feed: f64) {
        self.off_bottom_hook_load = hook_load + wob;
        self.hook_load = hook_load;
        self.integral = feed.clamp(0.0, self.max_velocity);
        self.velocity = self.integral;
    }

    /// The WOB the surface measurement shows (N).
    pub fn surface_wob(&self) -> f64 {
        self.off_bottom_hook_load - self.hook_load
    }

    /// One control step of length h with the hook load measured now: the block velocity.
    /// The integral stops while the command is saturated and the error would push it further.
    /// While the bit is `off_bottom` with the block still the zero follows the filtered hook
    /// load, as a driller zeroes the WOB indicator rotating off bottom; an engaged autodriller
    /// lowers the string at its largest velocity until the bit tags. Released (`released` the
    /// feed in effect), the command follows that feed, so that engaging again is bumpless.
    pub fn update(
        &mut self,
        h: f64,
        hook_load: f64,
        setpoint: f64,
        off_bottom: bool,
        released: Option<f64>,
    ) -> f64 {
        self.hook_load += (1.0 - (-h / FILTER_TIME).exp()) * (hook_load - self.hook_load);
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
        let error = setpoint - self.surface_wob();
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
        ad.start(weight - wob, wob, c * wob);
        let h = 1e-2;
        for _ in 0..(200.0 / h) as usize {
            let v = ad.update(h, weight - wob, 1.5e5, false, None);
            wob += h * k * (v - c * wob);
        }
        assert!((wob - 1.5e5).abs() < 1e-3 * 1.5e5, "{wob}");
        assert!((ad.velocity - c * 1.5e5).abs() < 1e-3 * c * 1.5e5);
        assert!(ad.velocity <= ad.max_velocity);
    }
}
