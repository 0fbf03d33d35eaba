//! What the walking layer needs from a robot model, and nothing more.
//!
//! A walking robot in single support is a planar tree whose root (the stance contact) is pinned
//! at the origin; its generalised coordinates q (n of them, in the robot file's order) are the
//! link coordinates. The *extended* (floating-base) model frees the root: its coordinates are
//! q_e = (q, x, y), the n link coordinates followed by the stance contact's position (x, y).
//! The impact is computed on the extended model ([`crate::impact`](mod@crate::impact)).
//!
//! The trait works on slices so that one implementation serves robots loaded at run time;
//! [`Dynamics::passive_acceleration`] is called once per right-hand-side evaluation and should
//! not allocate. The integrator works on the model's own [`Dynamics::State`]: `Vec<f64>` for
//! a robot loaded at run time, a fixed-size array on the fixed-size route
//! ([`crate::fixed::Phase`]), so that a step there never touches the heap; the hot path
//! ([`Dynamics::vector_field`], [`Dynamics::watched_points_at`]) takes that state directly.

use dopri::State;
use nalgebra::DMatrix;

/// The extended (floating-base) model at one configuration, in the coordinates
/// q_e = (q, x, y): `mass` is M_e (n+2 × n+2), `swing_jacobian` the swing point's Jacobian
/// J_e (2 × n+2) in those coordinates.
#[derive(Clone, Debug, PartialEq)]
pub struct Extended {
    /// M_e(q), symmetric positive definite, (n+2) × (n+2). Independent of (x, y).
    pub mass: DMatrix<f64>,
    /// J_e(q) = ∂p_swing/∂q_e, 2 × (n+2): its last two columns are the identity.
    pub swing_jacobian: DMatrix<f64>,
}

/// A planar robot in single support, with a swing point that ends the step when it strikes
/// the ground. All positions are relative to the stance contact (the origin), y up, gravity −y.
pub trait Dynamics {
    /// The model's error (e.g. a singular mass matrix).
    type Error: std::error::Error + Send + Sync + 'static;

    /// The integrator's state x = (q, q̇), 2n components, q first.
    type State: State;

    /// The number n of generalised coordinates.
    fn dof(&self) -> usize;

    /// `x` (2n components: q then q̇) as a [`Dynamics::State`]; `x` has been checked to have
    /// 2n finite components.
    fn to_state(&self, x: &[f64]) -> Self::State;

    /// ẋ = (q̇, q̈) of the unactuated robot at x = (q, q̇), written into `dx`: the right-hand
    /// side the integrator calls. By default from [`Dynamics::passive_acceleration`].
    fn vector_field(&self, x: &Self::State, dx: &mut Self::State) -> Result<(), Self::Error> {
        let n = self.dof();
        let (q, dq) = x.as_slice().split_at(n);
        let (dq_out, ddq) = dx.as_mut_slice().split_at_mut(n);
        dq_out.copy_from_slice(dq);
        self.passive_acceleration(q, dq, ddq)
    }

    /// The points the guard watches at state `x` (from its q part), written into `out`, one
    /// per point: the swing point first, then [`Dynamics::guarded_points`] in order
    /// (`out.len()` = 1 + their number). Evaluated once per integration step, so a model may
    /// compute them together from one evaluation of its kinematics; by default point by
    /// point from [`Dynamics::swing_point`] and [`Dynamics::guarded_point`].
    fn watched_points_at(&self, x: &Self::State, out: &mut [[f64; 2]]) {
        let q = &x.as_slice()[..self.dof()];
        out[0] = self.swing_point(q);
        for (i, p) in out[1..].iter_mut().enumerate() {
            *p = self.guarded_point(i, q);
        }
    }

    /// q̈ of the unactuated robot (U = 0): M(q) q̈ = −C(q, q̇) q̇ − G(q), written into `ddq`.
    fn passive_acceleration(
        &self,
        q: &[f64],
        dq: &[f64],
        ddq: &mut [f64],
    ) -> Result<(), Self::Error>;

    /// Position (x, y) of the swing point.
    fn swing_point(&self, q: &[f64]) -> [f64; 2];

    /// The points besides the swing point that must stay above the ground in single support
    /// (a hip, knees, a torso tip), by name: a step ends with
    /// [`Error::ThroughGround`](crate::Error::ThroughGround) when one passes below it (the
    /// robot fell). None by default.
    fn guarded_points(&self) -> &[String] {
        &[]
    }

    /// Position of [`Dynamics::guarded_points`]`[i]` at configuration q (NaN by default).
    fn guarded_point(&self, i: usize, q: &[f64]) -> [f64; 2] {
        let _ = (i, q);
        [f64::NAN; 2]
    }

    /// Velocity of the swing point.
    fn swing_velocity(&self, q: &[f64], dq: &[f64]) -> [f64; 2];

    /// The extended model at q ([`Extended`]).
    fn extended(&self, q: &[f64]) -> Extended;

    /// Kinetic energy ½ q̇ᵀ M(q) q̇ of the pinned robot.
    fn kinetic_energy(&self, q: &[f64], dq: &[f64]) -> f64;

    /// Potential energy V(q) = Σ m g y of the pinned robot.
    fn potential_energy(&self, q: &[f64]) -> f64;

    /// Total angular momentum of the pinned robot about the point `about`
    /// (Σ over bodies of m (r − about) × v + I ω). Used as an independent check of the impact,
    /// so it should be computed from the bodies' positions and velocities, not from M.
    fn angular_momentum(&self, q: &[f64], dq: &[f64], about: [f64; 2]) -> f64;
}
