//! The hole bottom the bit has cut (docs/drilling.md, "The hole bottom"): the bottom below the
//! bit now, and a ring of records (time, bit angle, bottom) taken each time the bit turns
//! [`RECORD_ANGLE`] past its furthest angle so far. The depth-of-cut law looks one blade pass back
//! in it (a state-dependent delay, by angle rather than by time), and the rate of penetration is
//! the bottom's advance over the last revolution.

use crate::Error;
use std::f64::consts::TAU;

/// Angle between records (rad): 512 per revolution.
pub const RECORD_ANGLE: f64 = TAU / 512.0;
/// Records kept: more than two revolutions, i.e. the revolution the ROP is averaged over plus
/// the blade pass of a one-bladed bit.
const CAPACITY: usize = 1100;
/// Spin rate below which a steady start's history is spread as if at this rate (rad/s).
const SLOWEST_SPIN: f64 = 1e-3;

/// The cut so far.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Cut {
    /// (t, Φ, B) records in a ring, the oldest at `head`.
    #[serde(with = "crate::packed_floats::arrays")]
    records: Vec<[f64; 3]>,
    head: usize,
    /// (t, θ, B) after the last committed step.
    now: [f64; 3],
}

/// A point of the cut history: time, bottom and the bottom's slope dB/dΦ there.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CutPoint {
    pub t: f64,
    pub bottom: f64,
    pub slope: f64,
}

impl Cut {
    /// The cut of steady drilling up to (t0, θ0) with the bottom at `bottom0`, `depth` deeper
    /// per revolution, while the bit turns at `spin`: a helix back over the whole ring.
    pub fn steady(t0: f64, angle0: f64, bottom0: f64, depth: f64, spin: f64) -> Cut {
        let spin = spin.max(SLOWEST_SPIN);
        let records = (0..CAPACITY)
            .map(|k| {
                let back = (CAPACITY - 1 - k) as f64 * RECORD_ANGLE;
                [
                    t0 - back / spin,
                    angle0 - back,
                    bottom0 - depth * back / TAU,
                ]
            })
            .collect();
        Cut {
            records,
            head: 0,
            now: [t0, angle0, bottom0],
        }
    }

    fn record(&self, i: usize) -> [f64; 3] {
        self.records[(self.head + i) % CAPACITY]
    }

    fn newest(&self) -> [f64; 3] {
        self.record(CAPACITY - 1)
    }

    /// The bottom below the bit now (m along the axis from the bit's start, positive down).
    pub fn bottom(&self) -> f64 {
        self.now[2]
    }

    /// Time of the last committed step.
    pub fn time(&self) -> f64 {
        self.now[0]
    }

    /// Takes the state after a committed step: the time, the bit angle and the bottom below it.
    pub fn commit(&mut self, t: f64, angle: f64, bottom: f64) {
        self.now = [t, angle, bottom];
        if angle >= self.newest()[1] + RECORD_ANGLE {
            self.records[self.head] = self.now;
            self.head = (self.head + 1) % CAPACITY;
        }
    }

    /// The cut where the bit was at angle Φ (interpolated; the oldest record before the ring,
    /// the present beyond the newest record).
    pub fn at(&self, angle: f64) -> CutPoint {
        let oldest = self.record(0);
        if angle <= oldest[1] {
            return CutPoint {
                t: oldest[0],
                bottom: oldest[2],
                slope: 0.0,
            };
        }
        let newest = self.newest();
        let (a, b) = if angle >= newest[1] {
            if self.now[1] <= newest[1] {
                return CutPoint {
                    t: newest[0],
                    bottom: newest[2],
                    slope: 0.0,
                };
            }
            (newest, self.now)
        } else {
            // First record past the angle: the records' angles increase along the ring.
            let (mut lo, mut hi) = (0, CAPACITY - 1);
            while hi - lo > 1 {
                let mid = (lo + hi) / 2;
                if self.record(mid)[1] <= angle {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            (self.record(lo), self.record(hi))
        };
        let u = ((angle - a[1]) / (b[1] - a[1])).clamp(0.0, 1.0);
        let slope = (b[2] - a[2]) / (b[1] - a[1]);
        CutPoint {
            t: a[0] + u * (b[0] - a[0]),
            bottom: a[2] + u * (b[2] - a[2]),
            slope: if angle < b[1] { slope } else { 0.0 },
        }
    }

    /// The furthest angle the bit has turned to.
    fn furthest(&self) -> f64 {
        self.now[1].max(self.newest()[1])
    }

    /// The bottom's advance over the last revolution (m).
    pub fn advance_per_revolution(&self) -> f64 {
        self.now[2] - self.at(self.furthest() - TAU).bottom
    }

    /// Rate of penetration (m/s): the bottom's advance over the last revolution by the time it
    /// took, so that a bit that stops turning stops drilling.
    pub fn rop(&self) -> f64 {
        let then = self.at(self.furthest() - TAU);
        let dt = self.now[0] - then.t;
        if dt > 0.0 {
            (self.now[2] - then.bottom) / dt
        } else {
            0.0
        }
    }

    /// Copies another cut without allocating.
    pub fn copy_from(&mut self, o: &Cut) {
        self.records.copy_from_slice(&o.records);
        self.head = o.head;
        self.now = o.now;
    }

    /// Checks a restored cut's layout and numbers.
    pub fn validate(&self) -> Result<(), Error> {
        let finite = self
            .records
            .iter()
            .flatten()
            .chain(&self.now)
            .all(|x| x.is_finite());
        if self.records.len() != CAPACITY || self.head >= CAPACITY || !finite {
            return Err(Error::State(
                "saved state: the bit's cut history is damaged".into(),
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steady_helix_gives_its_rop_and_interpolates_exactly() {
        let (rop, spin) = (0.004, 6.0);
        let per_rev = rop * TAU / spin;
        let mut cut = Cut::steady(10.0, 3.0, 0.5, per_rev, spin);
        assert!((cut.rop() - rop).abs() < 1e-12);
        assert!((cut.advance_per_revolution() - per_rev).abs() < 1e-12);
        let p = cut.at(3.0 - 1.2345);
        assert!((p.bottom - (0.5 - rop * 1.2345 / spin)).abs() < 1e-12);
        assert!((p.slope - rop / spin).abs() < 1e-9);
        // Drilling on at the same rate keeps the helix, records and all.
        let h = 1e-3;
        for k in 1..=20_000 {
            let t = k as f64 * h;
            cut.commit(10.0 + t, 3.0 + spin * t, 0.5 + rop * t);
        }
        assert!((cut.rop() - rop).abs() < 1e-9, "{}", cut.rop());
        // Stopped for 5 s: the ROP over the last revolution falls.
        let now = cut.now;
        cut.commit(now[0] + 5.0, now[1], now[2]);
        let expected = per_rev / (TAU / spin + 5.0);
        assert!((cut.rop() - expected).abs() < 1e-9);
    }
}
