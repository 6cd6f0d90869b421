//! The physics crate's one error type: which part refused or failed, and a message that names
//! the scenario key, station, section or time it is about; and the integrator's [`StepError`],
//! one of its variants. The FMU's adapter turns it into the
//! FMI layer's `fmi2::Error`.

#![deny(missing_docs)]

/// Why a scenario, a model, its start or a saved state was refused, or a step failed.
#[derive(Clone, Debug, PartialEq)]
pub enum Error {
    /// The scenario: an unknown key, a value out of range, a file that cannot be read or
    /// parsed, a bit law's name (the message names the key or the file).
    Scenario(String),
    /// The well: survey stations out of order, hole sections that overlap or are empty.
    Well(String),
    /// The string's mesh: no sections, or elements that cannot be formed.
    Mesh(String),
    /// No steady drilling at the inputs: the bit law has no steady state there.
    Start(String),
    /// The steady start's static equilibrium was not found.
    Statics(String),
    /// The integrator: a step, or the start's first solve, failed (the state is the last good
    /// one).
    Step(StepError),
    /// A saved state that does not fit the model or is damaged.
    State(String),
    /// The scenario is larger than the size budget allows, or a large buffer could not be
    /// allocated (the message names the key or the buffer, the count and the bytes).
    Memory(String),
    /// A command the rig cannot carry out, e.g. pulling the block beyond its travel.
    Rig(String),
}

impl std::fmt::Display for Error {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Error::Scenario(m)
            | Error::Well(m)
            | Error::Mesh(m)
            | Error::Start(m)
            | Error::Statics(m)
            | Error::State(m)
            | Error::Memory(m)
            | Error::Rig(m) => f.write_str(m),
            Error::Step(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for Error {}

impl From<StepError> for Error {
    fn from(e: StepError) -> Self {
        Error::Step(e)
    }
}

/// Why a step failed; the integrator state is that of the last good step.
#[derive(Clone, Debug, PartialEq)]
pub enum StepError {
    /// Newton did not converge in the step from t (s) of length h (s).
    NoConvergence {
        /// Start of the step (s).
        t: f64,
        /// The step's length (s).
        h: f64,
    },
    /// The residual was not finite at t (s).
    NonFinite {
        /// Time (s).
        t: f64,
    },
    /// The linear solver failed (its message).
    Linear(String),
}

impl std::fmt::Display for StepError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            StepError::NoConvergence { t, h } => {
                write!(f, "Newton did not converge at t = {t} s with step {h} s")
            }
            StepError::NonFinite { t } => write!(f, "non-finite residual at t = {t} s"),
            StepError::Linear(m) => f.write_str(m),
        }
    }
}
