//! The general model: kinematics and Lagrangian dynamics of any planar tree of links,
//! from a [`RobotSpec`](crate::spec::RobotSpec).
//!
//! * [`Model`]: the dynamic route, any n known at run time (`DVector`, `DMatrix`); every
//!   quantity: M, C, H, G, ∂G/∂q, D, T, V, forward and inverse dynamics, positions,
//!   velocities, Jacobians and J̇q̇ of every [`Site`], link angles and rates, angular momentum.
//! * [`FixedModel`]: the fixed-size route, `SVector<f64, N>` with N links and A actuators
//!   known at compile time, no heap: the hot path (M, H, G, D, T, V, forward and inverse
//!   dynamics, sites).
//! * [`FloatingModel`]: the same robot with its root point free, coordinates (q, x, y).
//! * [`RobotSpec::five_link`](crate::spec::RobotSpec::five_link) (outside this module, shared
//!   with the symbolic route): the paper's biped as a spec.
//!
//! Coordinates are the spec's: q_i belongs to link i, in file order, and the equations of
//! motion are M(q) q̈ + C(q, q̇) q̇ + G(q) = D u.
//!
//! # The algorithm, and why
//!
//! Every link's world direction angle is affine in q, φ = S q + φ₀, with S = ∂φ/∂q constant
//! and lower triangular with σ_i = ±1 on its diagonal (an absolute coordinate gives
//! φ_i = from + σ_i q_i, a relative one adds φ_parent). Write a direction as the complex
//! number e^{iφ}. Every point fixed on the robot — a centre of mass, a point mass, a named
//! point — is then a sum z = Σ_j w_j e^{iφ_j} with constant complex lever arms w_j: for the
//! links on its path from the ground, w_j is the distance `at` where the next link is
//! attached, and on its own link w = along + i·across. So
//!
//! * ż = Σ_j i w_j φ̇_j e^{iφ_j}, and T = ½ φ̇ᵀ M_φ φ̇ with
//!   **M_φ,jk = Re(A_jk e^{i(φ_j − φ_k)}) = |A_jk| cos(φ_j − φ_k + arg A_jk)**, where
//!   A_jk = Σ_masses m w_j w̄_k + δ_jk I_j is a constant Hermitian matrix — the a_jk of
//!   [`crate::robot`] become complex once centres of mass sit off the link line;
//! * V = g Σ m Im z = Σ_j g Im(B_j e^{iφ_j}), B_j = Σ_masses m w_j;
//! * in q: M = Sᵀ M_φ S, G = Sᵀ g_φ, C = Sᵀ C_φ S, ∂G/∂q = Sᵀ (∂g_φ/∂φ) S (S constant).
//!
//! M_φ,jk depends on φ_j − φ_k only and M_φ,jj = A_jj is constant, so the Christoffel
//! symbols collapse as in the five-link derivation: with P_jk = ∂M_φ,jk/∂φ_k
//! = Im(A_jk e^{i(φ_j − φ_k)}) (antisymmetric), **C_φ = P diag(φ̇)** and h_φ,j = Σ_k P_jk φ̇_k²;
//! g_φ,j = g Re(B_j e^{iφ_j}). A site's Jacobian column in φ is i w_j e^{iφ_j}, and
//! J̇q̇ = −Σ_j w_j φ̇_j² e^{iφ_j}. The angular momentum about the origin is
//! Σ m z × ż + Σ I φ̇ = Σ_jk M_φ,jk φ̇_k = 1ᵀ M_φ φ̇ (a global rotation moves every φ alike),
//! and about a point p it is that minus p × (m v_CoM).
//!
//! Forward dynamics never forms Sᵀ M_φ S: the equations in φ, M_φ φ̈ + h_φ + g_φ = Q_φ, hold
//! with Q_φ = S⁻ᵀ D u = D_φ u (an actuator adds σu to the angle equation of its second body
//! and −σu to its first), so φ̈ = M_φ⁻¹(D_φ u − h_φ − g_φ) and q̈ = S⁻¹ φ̈, which is
//! q̈_i = σ_i (φ̈_i − φ̈_parent) — O(n) on either side of one Cholesky solve.
//!
//! Why this and not a recursive algorithm (CRBA, RNEA, ABA): at n ≤ 12 the cost is sin and
//! cos of n angles, n² multiply-adds for M_φ and h_φ, and an n × n Cholesky solve; every
//! constant of the robot sits in A and B, computed once; there is no per-link spatial
//! algebra. A recursive O(n) ABA wins only for long chains, and it would not give M, C and
//! the Christoffel structure (Ṁ − 2C skew) that the checks and the symbolic route compare
//! against. [`crate::ad`]'s ground truth for the five-link and [`ad`] here for any spec
//! recompute everything from the positions alone.

pub mod ad;
mod coefficients;
mod dynamic;
mod error;
mod fixed;
mod floating;
mod kernel;
mod site;

pub use dynamic::{Model, Terms};
pub use error::ModelError;
pub use fixed::FixedModel;
pub use floating::FloatingModel;
pub use site::Site;
