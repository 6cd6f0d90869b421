//! The planned well: survey stations → minimum-curvature trajectory with a rotation-minimizing
//! frame (docs/physics.md, "The planned path and its frame"), and the hole sections along it
//! (docs/physics.md, "Contact with the wall").

#![deny(missing_docs)]

mod hole;
mod path;
mod survey;

pub use hole::{
    EllipseSearch, Hole, HoleSection, Shape, WallGap, check_apart, closest_point_on_ellipse,
    paper_closest_point,
};
pub use path::{PathPoint, WellPath};
pub use survey::{Station, check_station_order, direction};

/// A 3-vector in the global frame: x north, y east, z true vertical depth (down).
pub type Vec3 = nalgebra::Vector3<f64>;
