//! Typed errors of the integrator.

/// Why an integration (or a dense-output query) failed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum Error {
    /// The state or the right-hand side became NaN or infinite, and shrinking the step did
    /// not help (or it was already so at the initial point).
    #[error("non-finite state or derivative at t = {t}")]
    NonFinite {
        /// Time at which the integration stopped.
        t: f64,
    },
    /// The step size fell below Hairer's limit `0.1·|h| ≤ uround·|t|`.
    #[error("step size too small at t = {t} (h = {h})")]
    StepTooSmall {
        /// Time at which the integration stopped.
        t: f64,
        /// The step size that was too small.
        h: f64,
    },
    /// More than `max` steps (accepted + rejected) were needed.
    #[error("more than {max} steps needed; stopped at t = {t}")]
    TooManySteps {
        /// Time at which the integration stopped.
        t: f64,
        /// The step limit (`Options::max_steps`).
        max: usize,
    },
    /// Hairer's stiffness test fired (15 positive tests), and the options asked for an error
    /// (`Stiffness::Error`); with the default `Stiffness::Warn` it is only recorded.
    #[error("the problem seems to have become stiff at t = {t}")]
    Stiff {
        /// Start of the step at which the stiffness test fired for the 15th time.
        t: f64,
    },
    /// The options or the problem are inconsistent; the message says what is wrong.
    #[error("invalid options: {0}")]
    InvalidOptions(String),
    /// A dense-output query on a solution integrated with `dense(false)`.
    #[error("no dense output stored (integrate with Options::dense(true))")]
    NoDenseOutput,
    /// A dense-output query outside the integrated interval.
    #[error("t = {t} is outside the integrated interval [{start}, {end}]")]
    OutOfRange {
        /// The requested time.
        t: f64,
        /// Start of the integrated interval.
        start: f64,
        /// End of the integrated interval (the final time, or a terminal event).
        end: f64,
    },
}
