//! Typed errors of the walking layer.

/// What can go wrong in a step, a walk or the search for a periodic gait.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// The robot has no `[walking]` table.
    #[error("the robot has no [walking] table (swing point, swap, slope)")]
    NoWalking,
    /// A `walking.swap` pair names a link twice or a link already swapped.
    #[error("walking.swap[{pair}]: a link may appear in one pair only, and not twice")]
    BadSwap {
        /// Index of the pair.
        pair: usize,
    },
    /// A state of the wrong length.
    #[error("a state needs {expected} values (q then q̇), found {found}")]
    StateLength {
        /// 2n.
        expected: usize,
        /// What was given.
        found: usize,
    },
    /// A state with a NaN or an infinity.
    #[error("state component {index} is not finite")]
    NonFinite {
        /// Index of the first non-finite component.
        index: usize,
    },
    /// The swing point did not strike the ground within the time limit.
    #[error(
        "no heel strike within {within} s (the swing point never reached the ground ahead of the stance contact, moving down)"
    )]
    NoHeelStrike {
        /// The time limit, s.
        within: f64,
    },
    /// A guarded point ([`crate::Dynamics::guarded_points`], e.g. the hip) passed below the
    /// ground during single support, or started below it: the robot fell.
    #[error(
        "the {point} passed below the ground {t} s into the step (the robot fell before a heel strike)"
    )]
    ThroughGround {
        /// The point's name in the robot file.
        point: String,
        /// Time into the step, s (0: it started below the ground).
        t: f64,
    },
    /// The impact's KKT system is singular (e.g. a swing point on the stance link's axis).
    #[error("the impact system is singular at this configuration")]
    SingularImpact,
    /// The model failed (e.g. a singular mass matrix).
    #[error("model: {0}")]
    Model(#[source] Box<dyn std::error::Error + Send + Sync>),
    /// The integrator failed.
    #[error("integrator: {0}")]
    Integration(#[from] dopri::Error),
    /// Newton's method did not reach the tolerance.
    #[error(
        "no periodic gait found: after {iterations} Newton iterations |P(x) − x| = {residual:e}"
    )]
    NoConvergence {
        /// Iterations made.
        iterations: usize,
        /// The last residual (max norm).
        residual: f64,
    },
    /// DP − I is singular (a multiplier at 1).
    #[error("the Newton matrix DP − I is singular (a Floquet multiplier is 1)")]
    SingularNewton,
    /// faer's eigenvalue solver failed.
    #[error("the eigenvalue solver did not converge")]
    Eigen,
}
