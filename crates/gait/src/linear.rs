//! The linearization (4) about θeq: ẋ = A x + B v with x = (θ − θeq, θ̇), and its eigenvalues,
//! open loop and with the PD feedback of the computed-torque law (17) (eigen-analysis by faer).
//!
//! `A = [[0, I], [−M_eq⁻¹ P, 0]]`, `B = [[0], [M_eq⁻¹ D_true]]`, M_eq = M(θeq), P = ∂G/∂θ(θeq).
//! (The paper writes J⁻¹ for M_eq⁻¹.)
//! The law (17) with θd ≡ θeq, linearized about θeq, is D_true δU = P δθ − M_eq(Kp δθ + Kv δθ̇),
//! so A_cl = A + B K with `K = D_true⁻¹ [P − M_eq Kp, −M_eq Kv]`; exactly, `A_cl = [[0, I], [−Kp, −Kv]]`
//! and its eigenvalues are the roots of s² + kv,i s + kp,i. The code builds A + B K from the
//! model's matrices rather than typing in the result, so the test against the PD roots checks
//! the chain.

use faer::Mat;
use model::{Matrix5, Robot};
use nalgebra::SMatrix;
use serde::Serialize;

use crate::case::ControlParams;
use crate::error::GaitError;
use crate::theta_eq;

/// A 10×10 state matrix.
pub type Matrix10 = SMatrix<f64, 10, 10>;

/// One complex eigenvalue.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Eigenvalue {
    /// Real part.
    pub re: f64,
    /// Imaginary part.
    pub im: f64,
}

fn blocks(a11: &Matrix5, a12: &Matrix5, a21: &Matrix5, a22: &Matrix5) -> Matrix10 {
    let mut a = Matrix10::zeros();
    a.fixed_view_mut::<5, 5>(0, 0).copy_from(a11);
    a.fixed_view_mut::<5, 5>(0, 5).copy_from(a12);
    a.fixed_view_mut::<5, 5>(5, 0).copy_from(a21);
    a.fixed_view_mut::<5, 5>(5, 5).copy_from(a22);
    a
}

fn m_eq_inverse(robot: &Robot) -> Result<Matrix5, GaitError> {
    robot
        .mass_matrix(&theta_eq())
        .try_inverse()
        .ok_or(GaitError::Singular { what: "M(θeq)" })
}

/// A of (4): [[0, I], [−M(θeq)⁻¹ ∂G/∂θ(θeq), 0]].
pub fn state_matrix(robot: &Robot) -> Result<Matrix10, GaitError> {
    let p = robot.gravity_jacobian(&theta_eq());
    let z = Matrix5::zeros();
    Ok(blocks(
        &z,
        &Matrix5::identity(),
        &(-m_eq_inverse(robot)? * p),
        &z,
    ))
}

/// B of (4) (its lower block M(θeq)⁻¹ D_true; the upper block is zero), as a 10×5 matrix.
pub fn input_matrix(robot: &Robot) -> Result<SMatrix<f64, 10, 5>, GaitError> {
    let mut b = SMatrix::<f64, 10, 5>::zeros();
    b.fixed_view_mut::<5, 5>(5, 0)
        .copy_from(&(m_eq_inverse(robot)? * robot.torque_map()));
    Ok(b)
}

/// A + B K: (4) under the computed-torque law (17) linearized about θeq with θd ≡ θeq.
pub fn closed_loop_matrix(robot: &Robot, control: &ControlParams) -> Result<Matrix10, GaitError> {
    let q = theta_eq();
    let m = robot.mass_matrix(&q);
    let p = robot.gravity_jacobian(&q);
    let kp = Matrix5::from_diagonal(&control.kp.into());
    let kv = Matrix5::from_diagonal(&control.kv.into());
    let d_inv = robot.torque_map_inverse();
    let mut k = SMatrix::<f64, 5, 10>::zeros();
    k.fixed_view_mut::<5, 5>(0, 0)
        .copy_from(&(d_inv * (p - m * kp)));
    k.fixed_view_mut::<5, 5>(0, 5)
        .copy_from(&(d_inv * (-m * kv)));
    Ok(state_matrix(robot)? + input_matrix(robot)? * k)
}

/// The eigenvalues of a 10×10 matrix (faer's real Schur-based solver), sorted by real part,
/// then imaginary part.
pub fn eigenvalues(a: &Matrix10) -> Result<Vec<Eigenvalue>, GaitError> {
    let m = Mat::<f64>::from_fn(10, 10, |i, j| a[(i, j)]);
    let ev = m.eigenvalues().map_err(|_| GaitError::Eigen)?;
    let mut out: Vec<Eigenvalue> = ev
        .iter()
        .map(|z| Eigenvalue { re: z.re, im: z.im })
        .collect();
    out.sort_by(|x, y| x.re.total_cmp(&y.re).then(x.im.total_cmp(&y.im)));
    Ok(out)
}

/// Eigenvalues of A of (4), the open loop about θeq.
pub fn open_loop_eigenvalues(robot: &Robot) -> Result<Vec<Eigenvalue>, GaitError> {
    eigenvalues(&state_matrix(robot)?)
}

/// Eigenvalues of A + B K, the closed loop about θeq with the PD feedback of (17).
pub fn closed_loop_eigenvalues(
    robot: &Robot,
    control: &ControlParams,
) -> Result<Vec<Eigenvalue>, GaitError> {
    eigenvalues(&closed_loop_matrix(robot, control)?)
}
