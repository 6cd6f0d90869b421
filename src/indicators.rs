//! Drilling indicators (docs/drilling.md, "Outputs"): the stick-slip index of the bit speed over
//! a sliding window, and Teale's mechanical specific energy.

use crate::Error;

/// Bins the window is kept in: the window slides in steps of window/BINS.
const BINS: usize = 200;
/// The ROP below which the MSE is reported at this ROP (m/s, 1 mm/h): a bit that does not
/// drill has an unbounded specific energy.
pub const MSE_MIN_ROP: f64 = 1e-3 / 3600.0;

/// The bit speed over the last `window` seconds, as per-bin minimum, maximum, integral and
/// duration, for the stick-slip index (ω_max − ω_min)/(2 ω_mean) (Simulator4nDOF's definition).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpeedWindow {
    window: f64,
    /// [min, max, ∫ω dt, duration] per bin, a ring; `current` is being filled.
    #[serde(with = "crate::packed_floats::arrays")]
    bins: Vec<[f64; 4]>,
    current: usize,
}

impl SpeedWindow {
    /// A window of `window` seconds over steady turning at `spin`.
    pub fn steady(window: f64, spin: f64) -> Self {
        let width = window / BINS as f64;
        SpeedWindow {
            window,
            bins: vec![[spin, spin, spin * width, width]; BINS],
            current: 0,
        }
    }

    /// Takes the bit speed at the end of a step of length h.
    pub fn push(&mut self, h: f64, spin: f64) {
        let width = self.window / BINS as f64;
        if self.bins[self.current][3] >= width {
            self.current = (self.current + 1) % BINS;
            self.bins[self.current] = [spin, spin, 0.0, 0.0];
        }
        let b = &mut self.bins[self.current];
        b[0] = b[0].min(spin);
        b[1] = b[1].max(spin);
        b[2] += spin * h;
        b[3] += h;
    }

    /// (ω_max − ω_min)/(2 ω_mean) over the window; 0 for a constant speed.
    pub fn stick_slip_index(&self) -> f64 {
        let (mut lo, mut hi, mut integral, mut duration) = (f64::MAX, f64::MIN, 0.0, 0.0);
        for b in &self.bins {
            lo = lo.min(b[0]);
            hi = hi.max(b[1]);
            integral += b[2];
            duration += b[3];
        }
        if hi <= lo {
            return 0.0;
        }
        (hi - lo) / (2.0 * (integral / duration).abs().max(1e-9))
    }

    /// Copies another window of the same length without allocating.
    pub fn copy_from(&mut self, o: &SpeedWindow) {
        self.window = o.window;
        self.bins.copy_from_slice(&o.bins);
        self.current = o.current;
    }

    /// Checks a restored window's layout.
    pub fn validate(&self) -> Result<(), Error> {
        let finite = self.bins.iter().flatten().all(|x| x.is_finite());
        if self.bins.len() != BINS || self.current >= BINS || !finite || self.window <= 0.0 {
            return Err(Error::State(
                "saved state: the stick-slip window is damaged".into(),
            ));
        }
        Ok(())
    }
}

/// Teale's (1965) mechanical specific energy MSE = W/A + ω T/(A ROP) (Pa), A = π a².
pub fn mechanical_specific_energy(wob: f64, tob: f64, spin: f64, rop: f64, radius: f64) -> f64 {
    let area = std::f64::consts::PI * radius * radius;
    wob / area + spin * tob / (area * rop.max(MSE_MIN_ROP))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stick_slip_index_of_a_sine_and_its_window() {
        // ω = 2 + 1.5 sin(2π t/4): index 1.5/2 = 0.75 once the window holds whole periods.
        let mut w = SpeedWindow::steady(20.0, 2.0);
        let h = 1e-3;
        for k in 0..40_000 {
            let t = k as f64 * h;
            w.push(h, 2.0 + 1.5 * (std::f64::consts::TAU * t / 4.0).sin());
        }
        assert!(
            (w.stick_slip_index() - 0.75).abs() < 1e-3,
            "{}",
            w.stick_slip_index()
        );
        // 21 s of constant speed later, the oscillation has left the window.
        for _ in 0..21_000 {
            w.push(h, 2.0);
        }
        assert_eq!(w.stick_slip_index(), 0.0);
    }
}
