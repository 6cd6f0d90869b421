//! A scenario → the model: the survey → the well path, the string table → the mesh along it,
//! the hole sections with the cut hole below them, contact, imbalance, the bit law and the feed
//! (docs/scenario.md).

use super::{GRAVITY, Model, StringParams};
use crate::Error;
use crate::bit::{BitLaw, DetournayBit, FormationBit, PaperBit};
use crate::config::{BitLawKind, Scenario};
use crate::contact::ContactParams;
use crate::friction::{FrictionLaw, Stick};
use crate::string::{DrillString, Material, MeshRule, SectionSpec};
use crate::well::{Hole, HoleSection, Shape, Station, WellPath};

impl Model {
    /// The model of a scenario (string along the well, hole, contact, bit) and its stress-free
    /// reference coordinates.
    pub fn from_scenario(sc: &Scenario) -> Result<(Model, Vec<f64>), Error> {
        let stations: Vec<Station> = sc
            .stations()
            .iter()
            .map(|s| Station::from_degrees(s.md, s.inc_deg, s.azi_deg))
            .collect();
        let path = WellPath::from_survey(&stations)?;
        let string = DrillString::mesh(
            &sections(sc),
            &material(sc),
            &path,
            sc.bit_depth,
            &mesh_rule(sc),
        )?;
        let q = string.reference_coordinates(&path);
        let hole = Hole::new(
            sc.hole
                .iter()
                .map(|h| HoleSection {
                    top: h.top,
                    bottom: h.bottom,
                    shape: match (h.diameter, h.major, h.minor) {
                        (Some(d), _, _) => Shape::Circle { radius: d / 2.0 },
                        (_, Some(a), Some(b)) => Shape::Ellipse {
                            a: a / 2.0,
                            b: b / 2.0,
                            orientation: h.orientation_deg.unwrap_or(0.0).to_radians(),
                        },
                        _ => unreachable!("validated: a hole section is a circle or an ellipse"),
                    },
                })
                .collect(),
        )?;
        let cut_top = cut_hole_top(&hole, sc);
        let hole = hole.with_gauge(cut_top, sc.string.last().map_or(0.0, |s| s.od) / 2.0)?;
        let params = StringParams {
            gravity: GRAVITY,
            mud_density: sc.mud.density,
            rayleigh_alpha: sc.damping.rayleigh_alpha,
            rayleigh_beta: sc.damping.rayleigh_beta,
        };
        let contact = ContactParams {
            stiffness: sc.contact.stiffness,
            exponent: sc.contact.exponent,
            damping: sc.contact.damping,
            hc_damping: sc.contact.hc_damping,
            friction: sc.friction.coefficient,
            slip_velocity: sc.friction.slip_velocity,
            points_per_element: sc.contact.points_per_element,
            ellipse_search: sc.contact.ellipse_search,
        };
        let b = &sc.bit;
        let paper = PaperBit {
            kf: b.kf,
            x0: b.x0,
            mu: b.mu,
            alpha1: b.alpha1,
            alpha2: b.alpha2,
        };
        let mut model = Model::new(string, &path, params)
            .with_contact(hole, contact)
            .with_imbalance(|i| sc.string[i].eccentricity);
        let law: Box<dyn BitLaw> = match b.law {
            BitLawKind::Prescribed => Box::new(paper),
            BitLawKind::Formation => Box::new(FormationBit {
                paper,
                drillability: b.drillability,
            }),
            BitLawKind::Detournay => Box::new(DetournayBit {
                radius: model.bit_radius(),
                specific_energy: b.rock_specific_energy,
                cutting_force_ratio: b.cutting_force_ratio,
                contact_stress: b.contact_stress,
                wear_length: b.wear_length,
                wear_friction: b.wear_friction,
                geometry: b.bit_geometry,
                blades: b.blades,
            }),
        };
        model = model.with_bit(law, 0.0);
        model = model.with_autodriller(sc.feed.max_block_velocity);
        if sc.friction.law == FrictionLaw::Stick {
            model = model.with_stick(Stick {
                static_ratio: sc.friction.static_ratio,
                distance: sc.friction.stick_distance,
                velocity: sc.friction.stick_velocity,
            });
        }
        if let Some(d) = model.drilling.as_mut() {
            d.ssi_window = sc.feed.ssi_window;
        }
        Ok((model, q))
    }
}

/// The scenario's string table as the mesh takes it.
pub(crate) fn sections(sc: &Scenario) -> Vec<SectionSpec> {
    sc.string
        .iter()
        .map(|s| SectionSpec {
            name: s.name.clone(),
            od: s.od,
            id: s.id,
            length: s.length,
            mass_per_length: s.mass_per_length,
            inertia_per_length: s.inertia_per_length,
            motor: s.motor,
        })
        .collect()
}

/// The scenario's pipe material.
pub(crate) fn material(sc: &Scenario) -> Material {
    Material {
        youngs_modulus: sc.material.youngs_modulus,
        poisson_ratio: sc.material.poisson_ratio,
        density: sc.material.density,
    }
}

/// The scenario's mesh rule (docs/physics.md, "The mesh"), damped by its β_k.
pub(crate) fn mesh_rule(sc: &Scenario) -> MeshRule {
    MeshRule {
        max_element_length: sc.mesh.max_element_length,
        max_frequency: sc.mesh.max_frequency,
        return_decay: sc.mesh.return_decay,
        damping: sc.damping.rayleigh_beta,
    }
}

/// Where the hole the bit cuts begins (docs/drilling.md, "The hole the bit cuts"): below the
/// scenario's deepest section, or `gauge_length` above the bit for a gauge section.
fn cut_hole_top(hole: &Hole, sc: &Scenario) -> f64 {
    if sc.gauge_length > 0.0 {
        sc.bit_depth - sc.gauge_length
    } else {
        hole.sections()
            .iter()
            .map(|s| s.bottom)
            .fold(f64::NEG_INFINITY, f64::max)
    }
}
