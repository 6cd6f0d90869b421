//! Rotary drillstring–wellbore dynamics after Li et al. (Machines 2026): ANCF beam elements with
//! an axial rotation coordinate, integrated with HHT-α, drilling its own hole. The rooms of this
//! crate and the one idea each holds are in docs/architecture.md, the model's equations in
//! docs/physics.md.
//!
//! Data flows one way: scenario → well path and hole → string mesh → model state → integrator
//! step → outputs.

pub mod adapter;
pub mod autodiff;
pub mod beam;
pub mod bit;
pub mod budget;
pub mod config;
pub mod constants;
pub mod contact;
pub mod drilling;
pub mod error;
pub mod feed;
pub mod friction;
pub mod imbalance;
pub mod indicators;
pub mod lanes;
pub mod motor;
pub mod packed_floats;
pub mod signal;
pub mod simulation;
pub mod solver;
pub mod string;
pub mod system;
pub mod well;

pub use error::Error;
