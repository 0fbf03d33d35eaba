#![doc = include_str!("../README.md")]
//!
//! # Modules
//!
//! * [`Params`] — Table 1 and its validation; [`Convention`] — how the swing links point.
//! * [`Robot`] — closed-form kinematics (h(θ) of (1), J(θ) of (2)) and the Lagrangian dynamics
//!   M(θ) θ̈ + H(θ, θ̇) + G(θ) = D_true U of (3). Start at [`Robot::mass_matrix`]; the
//!   derivation is in the [`robot`] module docs.
//! * [`geometry`] — the chain's geometry, generic over the number type.
//! * [`symbolic`] — the model of any [`spec::RobotSpec`] as exact expressions in its own symbols
//!   ([`spec::RobotSpec::five_link`] is the paper's robot as one).
//! * [`ad`] — the same quantities by automatic differentiation of L = T − V: the independent
//!   ground truth the tests compare against.
//! * [`spec`] — a planar tree robot as data, the input of the general model.
//! * [`tree`] — the general model of any planar tree of links from a spec: numeric routes
//!   ([`tree::Model`], dynamic size), the floating-base model ([`tree::FloatingModel`]) and
//!   the AD ground truth ([`tree::ad`]).
//! * [`spec::RobotSpec::five_link`] — the paper's biped as a spec, in its symbols: the one
//!   description the symbolic and the numeric routes share.

pub mod ad;
pub mod fast;
mod five_link;
pub mod geometry;
mod params;
pub mod robot;
pub mod robot_file;
pub mod spec;
pub mod symbolic;
pub mod tree;

pub use params::{Convention, ParamError, ParamWarning, Params, ParseConventionError};
pub use robot::{DynamicsError, Joints, Matrix2x5, Matrix5, Robot, Terms, Vector2, Vector5};
