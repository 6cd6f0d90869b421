//! The mud's two flow paths, from the drillstring's scenario (docs/hydraulics.md, "Geometry
//! from the scenario"): the string's bore from its top to the bit, the annulus between hole and
//! string from the bit up to the rig floor, the bit's true vertical depth and the hole's area at
//! the bit.
//!
//! The last string entry is the bit. For the mud it is a point: the flow leaves the string
//! through its nozzles (the nozzle drop, [`crate::circuit`]) and returns past it through its
//! junk slots, so its length is in neither path.
//!
//! A full-gauge entry (a stabilizer: the hole's diameter less its OD below
//! [`Assumptions::full_gauge_clearance`], at most [`FULL_GAUGE_TOOL_LENGTH`] long) is a cylinder of its blades' OD for the string's wall
//! contact; the mud passes between its blades. Its annulus is taken around the OD of the
//! nearest entry above that is not full-gauge (its body, as the collar it sits between).

use drillstring::config::{HoleEntry, Scenario};
use drillstring::well::{Station, WellPath};
use std::f64::consts::PI;

/// One stretch of a flow path with one cross-section.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Conduit {
    /// Length along the path (m).
    pub length: f64,
    /// Flow area A (m²).
    pub area: f64,
    /// Hydraulic diameter D_h (m): a bore's diameter, or an annulus's outer less inner diameter.
    pub hydraulic_diameter: f64,
}

impl Conduit {
    /// The conduit's volume L·A (m³).
    pub fn volume(&self) -> f64 {
        self.length * self.area
    }

    /// Its share of the flow's inertia integral ∫dx/A, L/A (1/m).
    pub fn length_over_area(&self) -> f64 {
        self.length / self.area
    }
}

/// The geometry of the mud circuit.
#[derive(Clone, Debug, PartialEq)]
pub struct Geometry {
    /// The string's bore, top to bit (the bit itself excluded).
    pub string: Vec<Conduit>,
    /// The annulus around the string below the rig floor, top to bit (the bit excluded).
    pub annulus: Vec<Conduit>,
    /// True vertical depth of the bit below the rig floor (m).
    pub bit_tvd: f64,
    /// The hole's cross-section at the bit (m²): the area the bit drills.
    pub bit_hole_area: f64,
}

/// What the scenario does not say about the mud's way (the FMU's parameters of the same
/// names).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Assumptions {
    /// The bore taken for a solid entry above the bit (m; 0: such an entry is an error).
    pub solid_section_bore: f64,
    /// The diametral clearance below which a short entry is full-gauge (m; 0: only one wider
    /// than the hole).
    pub full_gauge_clearance: f64,
}

/// The longest a full-gauge entry is (m): stabilizers, reamers and near-bit tools are 1 to
/// 3 m long; a longer entry at the hole's size is pipe that leaves no annulus.
pub const FULL_GAUGE_TOOL_LENGTH: f64 = 3.0;

/// A circle's area from its diameter.
fn disc(diameter: f64) -> f64 {
    PI / 4.0 * diameter * diameter
}

/// A stretch of hole of one cross-section, in measured depth.
#[derive(Clone, Debug)]
struct HolePiece {
    top: f64,
    bottom: f64,
    /// The ellipse's diameters (equal for a circle).
    major: f64,
    minor: f64,
    /// What the messages call it: `hole[i] (name)` or the gauge hole.
    label: String,
}

impl HolePiece {
    /// The hole's area π·a·b (a, b the semi-axes).
    fn area(&self) -> f64 {
        PI / 4.0 * self.major * self.minor
    }

    /// The diameter of the circle of the same area: the annulus's outer diameter.
    fn equivalent_diameter(&self) -> f64 {
        (self.major * self.minor).sqrt()
    }

    fn of(i: usize, h: &HoleEntry) -> HolePiece {
        let (major, minor) = match (h.diameter, h.major, h.minor) {
            (Some(d), _, _) => (d, d),
            (_, Some(a), Some(b)) => (a, b),
            _ => unreachable!("validated: a hole section is a circle or an ellipse"),
        };
        HolePiece {
            top: h.top,
            bottom: h.bottom,
            major,
            minor,
            label: format!("hole[{i}] ({})", h.name),
        }
    }
}

/// The hole's sections by depth, with the drillstring model's gauge hole: with
/// `gauge_length` > 0 the bottom `gauge_length` metres are a circle of the bit's diameter
/// (docs/drilling.md, "The hole the bit cuts").
fn hole_pieces(sc: &Scenario) -> Vec<HolePiece> {
    let mut pieces: Vec<HolePiece> = sc
        .hole
        .iter()
        .enumerate()
        .map(|(i, h)| HolePiece::of(i, h))
        .collect();
    if sc.gauge_length > 0.0 {
        let cut = sc.bit_depth - sc.gauge_length;
        let bit = sc.string.last().map_or(0.0, |s| s.od);
        pieces.retain(|p| p.top < cut);
        for p in &mut pieces {
            p.bottom = p.bottom.min(cut);
        }
        pieces.push(HolePiece {
            top: cut,
            bottom: sc.bit_depth,
            major: bit,
            minor: bit,
            label: "the gauge hole (gauge_length above the bit, at the bit's diameter)".into(),
        });
    }
    pieces.sort_by(|a, b| a.top.total_cmp(&b.top));
    pieces
}

/// The bore of string entry `i`: its `id`, or `solid_bore` for a solid section (id 0); an
/// error names a solid section when `solid_bore` is 0.
fn bore(sc: &Scenario, i: usize, solid_bore: f64) -> Result<f64, String> {
    let s = &sc.string[i];
    if s.id > 0.0 {
        return Ok(s.id);
    }
    if solid_bore > 0.0 && solid_bore < s.od {
        return Ok(solid_bore);
    }
    Err(format!(
        "config_file: string[{i}] ({}, od {} m) is solid (id 0) and the mud has to pass it: give \
         its bore as id, or set solid_section_bore (now {solid_bore} m) between 0 and its od",
        s.name, s.od
    ))
}

/// The string's bore, top to bit, the bit excluded.
fn string_bore(sc: &Scenario, solid_bore: f64) -> Result<Vec<Conduit>, String> {
    let above_bit = sc.string.len() - 1;
    (0..above_bit)
        .map(|i| {
            let d = bore(sc, i, solid_bore)?;
            Ok(Conduit {
                length: sc.string[i].length,
                area: disc(d),
                hydraulic_diameter: d,
            })
        })
        .collect()
}

/// The hole pieces around md `top`–`bottom`.
fn around(holes: &[HolePiece], top: f64, bottom: f64) -> impl Iterator<Item = &HolePiece> {
    holes
        .iter()
        .filter(move |h| h.bottom > top.max(0.0) && h.top < bottom)
}

/// The OD the annulus is taken around for each string entry above the bit: its own, or a
/// full-gauge entry's body (the nearest entry above that is not full-gauge).
fn body_ods(sc: &Scenario, holes: &[HolePiece], clearance: f64) -> Result<Vec<f64>, String> {
    let mut top = sc.bit_depth - sc.string_length();
    let mut body: Option<f64> = None;
    let mut out = Vec::with_capacity(sc.string.len());
    for (i, s) in sc.string[..sc.string.len() - 1].iter().enumerate() {
        let bottom = top + s.length;
        let tight = around(holes, top, bottom).any(|h| h.minor - s.od < clearance);
        let full_gauge = tight && s.length <= FULL_GAUGE_TOOL_LENGTH;
        if !full_gauge {
            body = Some(s.od);
        }
        out.push(body.ok_or_else(|| {
            format!(
                "config_file: string[{i}] ({}, od {} m) is full-gauge (within \
                 full_gauge_clearance {clearance} m of the hole): the annulus volume around it \
                 is zero, and no entry above gives a body to take instead",
                s.name, s.od
            )
        })?);
        top = bottom;
    }
    Ok(out)
}

/// The annulus around the string below the rig floor (md ≥ 0; the string above it stands in
/// the derrick), one conduit per string entry and hole section it passes, the bit excluded.
fn annulus(sc: &Scenario, clearance: f64) -> Result<Vec<Conduit>, String> {
    let holes = hole_pieces(sc);
    let ods = body_ods(sc, &holes, clearance)?;
    let mut out = Vec::new();
    let mut top = sc.bit_depth - sc.string_length();
    for (i, (s, &od)) in sc.string.iter().zip(&ods).enumerate() {
        let bottom = top + s.length;
        let mut covered = top.max(0.0);
        for h in around(&holes, top, bottom) {
            if h.top > covered + 1e-9 {
                break;
            }
            let length = h.bottom.min(bottom) - covered;
            let area = h.area() - disc(od);
            if area <= 0.0 {
                return Err(format!(
                    "config_file: the annulus volume around string[{i}] ({}, od {od} m) in {} \
                     (diameters {} × {} m) at md {covered}–{} is zero: the hole leaves the \
                     mud no way back",
                    s.name,
                    h.label,
                    h.major,
                    h.minor,
                    covered + length
                ));
            }
            out.push(Conduit {
                length,
                area,
                hydraulic_diameter: h.equivalent_diameter() - od,
            });
            covered += length;
        }
        if covered < bottom - 1e-9 {
            return Err(format!(
                "config_file: no hole section around string[{i}] ({}) at md {covered}",
                s.name
            ));
        }
        top = bottom;
    }
    Ok(out)
}

/// True vertical depth at measured depth `md` on the scenario's survey (minimum curvature,
/// as the drillstring model's path).
fn tvd(sc: &Scenario, md: f64) -> Result<f64, String> {
    let stations: Vec<Station> = sc
        .stations()
        .iter()
        .map(|s| Station::from_degrees(s.md, s.inc_deg, s.azi_deg))
        .collect();
    let path = WellPath::from_survey(&stations).map_err(|e| format!("config_file: {e}"))?;
    Ok(path.at(md).position.z)
}

impl Geometry {
    /// The circuit's geometry from a validated scenario, with what it does not say.
    pub fn from_scenario(sc: &Scenario, a: &Assumptions) -> Result<Geometry, String> {
        let string = string_bore(sc, a.solid_section_bore)?;
        let annulus = annulus(sc, a.full_gauge_clearance)?;
        let bit_tvd = tvd(sc, sc.bit_depth)?;
        if bit_tvd <= 0.0 {
            return Err(format!(
                "config_file: the bit's true vertical depth {bit_tvd} m is not below the rig \
                 floor: no hydrostatic head, no ECD"
            ));
        }
        let holes = hole_pieces(sc);
        let at_bit = holes
            .iter()
            .rfind(|h| h.top < sc.bit_depth && h.bottom >= sc.bit_depth)
            .ok_or_else(|| {
                format!(
                    "config_file: no hole section at the bit, md {}",
                    sc.bit_depth
                )
            })?;
        Ok(Geometry {
            string,
            annulus,
            bit_tvd,
            bit_hole_area: at_bit.area(),
        })
    }

    /// V_d, the string's bore volume (m³).
    pub fn string_volume(&self) -> f64 {
        self.string.iter().map(Conduit::volume).sum()
    }

    /// V_a, the annulus volume (m³).
    pub fn annulus_volume(&self) -> f64 {
        self.annulus.iter().map(Conduit::volume).sum()
    }

    /// ∫dx/A over the string's bore and the annulus (1/m): M = ρ ∫dx/A.
    pub fn length_over_area(&self) -> f64 {
        let paths = self.string.iter().chain(&self.annulus);
        paths.map(Conduit::length_over_area).sum()
    }
}
