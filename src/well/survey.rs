//! Survey stations: measured depth, inclination and azimuth.

use super::Vec3;
use crate::Error;

/// One survey station (SI: metres and radians).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Station {
    /// Measured depth (m).
    pub md: f64,
    /// Inclination from vertical (rad).
    pub inc: f64,
    /// Azimuth from north towards east (rad).
    pub azi: f64,
}

impl Station {
    /// A station from the survey convention (degrees).
    pub fn from_degrees(md: f64, inc_deg: f64, azi_deg: f64) -> Self {
        Station {
            md,
            inc: inc_deg.to_radians(),
            azi: azi_deg.to_radians(),
        }
    }
}

/// Unit tangent for an inclination (from vertical) and azimuth (from north towards east).
pub fn direction(inc: f64, azi: f64) -> Vec3 {
    Vec3::new(inc.sin() * azi.cos(), inc.sin() * azi.sin(), inc.cos())
}

/// Checks that station i's measured depth `md` is greater than the previous station's, naming
/// it as the scenario does (`survey[i].md`).
pub fn check_station_order(i: usize, previous: f64, md: f64) -> Result<(), Error> {
    if md.is_nan() || md <= previous {
        return Err(Error::Well(format!(
            "survey[{i}].md must be greater than survey[{}].md {previous}, got {md}",
            i - 1
        )));
    }
    Ok(())
}
