//! The dynamics by automatic differentiation of L = T − V: the independent ground truth.
//!
//! Nothing here reads the closed-form coefficients of [`Robot`]. The only input is the
//! geometry of [`crate::geometry`] — the positions of the centres of mass and the body
//! direction angles — evaluated with num-dual numbers:
//!
//! * velocities: the centre of mass p_i(θ + ε θ̇) with a dual ε gives v_i = ∂p_i/∂θ · θ̇ exactly,
//!   and φ_i(θ + ε θ̇) gives the angular velocity; then T = ½ Σ m_i |v_i|² + ½ Σ I_i φ̇_i²;
//! * M(θ) = ∂²T/∂θ̇² (Hessian, second-order duals), G = ∇V (gradient), ∂G/∂θ = ∇²V;
//! * H from the Euler–Lagrange equation with θ̈ = 0:
//!   H = (∂²T/∂θ̇∂θ) θ̇ − ∂T/∂θ, the first term as the derivative of ∇_θ̇ T along θ + ε θ̇
//!   (nested duals), so it does not go through Christoffel symbols at all;
//! * C from Christoffel symbols of the AD M, and Ṁ along θ̇, for the skew-symmetry test.
//!
//! These are slow (hundreds of nanoseconds to microseconds) and meant for tests and checks.

use nalgebra::{Const, SMatrix, SVector};
use num_dual::{Dual, Dual2Vec, Dual64, DualSVec64, DualVec, gradient, hessian, jacobian};

use crate::geometry::{AdScalar, Geometry};
use crate::robot::{Matrix2x5, Matrix5, Robot, Vector5};

/// T(θ, θ̇) from the centre-of-mass velocities, generic over the number type.
pub fn kinetic_energy_generic<D: AdScalar>(
    geometry: &Geometry,
    q: &SVector<D, 5>,
    dq: &SVector<D, 5>,
) -> D {
    // θ + ε θ̇: the ε parts of positions and angles are their time derivatives.
    let moving: SVector<Dual<D>, 5> = SVector::from_fn(|i, _| Dual::new(q[i], dq[i]));
    let com = geometry.centres_of_mass(&moving);
    let phi = geometry.body_angles(&moving);
    let mut t = D::from(0.0);
    for i in 0..5 {
        let (vx, vy, w) = (com[i][0].eps, com[i][1].eps, phi[i].eps);
        t += (vx * vx + vy * vy) * (0.5 * geometry.mass[i]) + w * w * (0.5 * geometry.inertia[i]);
    }
    t
}

/// T(θ, θ̇) by AD of the positions.
pub fn kinetic_energy(robot: &Robot, q: &Vector5, dq: &Vector5) -> f64 {
    kinetic_energy_generic(robot.geometry(), q, dq)
}

/// V(θ) = Σ m_i g y_{c,i} straight from the centre-of-mass positions.
pub fn potential_energy(robot: &Robot, q: &Vector5) -> f64 {
    robot.geometry().potential_energy(q)
}

/// M(θ) = ∂²T/∂θ̇² at a configuration of any dual type (f64 for M itself, [`Dual64`] for a
/// directional derivative of M).
fn mass_matrix_at<B: AdScalar>(geometry: &Geometry, q: &SVector<B, 5>) -> SMatrix<B, 5, 5> {
    let q_lifted = q.map(Dual2Vec::<B, Const<5>>::from_re);
    let (_, _, m) = hessian(
        |dq: SVector<Dual2Vec<B, Const<5>>, 5>| kinetic_energy_generic(geometry, &q_lifted, &dq),
        &SVector::<B, 5>::zeros(),
    );
    m
}

/// M(θ) as the Hessian of T with respect to θ̇.
pub fn mass_matrix(robot: &Robot, q: &Vector5) -> Matrix5 {
    mass_matrix_at(robot.geometry(), q)
}

/// Ṁ = d/dt M(θ(t)) along θ̇: M evaluated at θ + ε θ̇.
pub fn mass_matrix_derivative(robot: &Robot, q: &Vector5, dq: &Vector5) -> Matrix5 {
    let moving: SVector<Dual64, 5> = SVector::from_fn(|i, _| Dual64::new(q[i], dq[i]));
    mass_matrix_at(robot.geometry(), &moving).map(|x| x.eps)
}

/// ∂M/∂θ_k for k = 0..5 (0-based), each by a dual number in direction e_k.
pub fn mass_matrix_partials(robot: &Robot, q: &Vector5) -> [Matrix5; 5] {
    std::array::from_fn(|k| {
        let mut dir = Vector5::zeros();
        dir[k] = 1.0;
        mass_matrix_derivative(robot, q, &dir)
    })
}

/// C(θ, θ̇) from the Christoffel symbols of the AD mass matrix:
/// C_ij = Σ_k ½(∂M_ij/∂θ_k + ∂M_ik/∂θ_j − ∂M_jk/∂θ_i) θ̇_k.
pub fn coriolis_matrix(robot: &Robot, q: &Vector5, dq: &Vector5) -> Matrix5 {
    let dm = mass_matrix_partials(robot, q);
    Matrix5::from_fn(|i, j| {
        (0..5)
            .map(|k| 0.5 * (dm[k][(i, j)] + dm[j][(i, k)] - dm[i][(j, k)]) * dq[k])
            .sum()
    })
}

/// H(θ, θ̇) from the Euler–Lagrange equation at θ̈ = 0: (∂²T/∂θ̇∂θ) θ̇ − ∂T/∂θ.
pub fn coriolis(robot: &Robot, q: &Vector5, dq: &Vector5) -> Vector5 {
    let geometry = robot.geometry();
    // d/dt ∂T/∂θ̇ with θ̈ = 0: the ε part of ∇_θ̇ T evaluated at θ + ε θ̇.
    let q_moving: SVector<DualVec<Dual64, Const<5>>, 5> =
        SVector::from_fn(|i, _| DualVec::from_re(Dual64::new(q[i], dq[i])));
    let (_, momentum) = gradient(
        |v: SVector<DualVec<Dual64, Const<5>>, 5>| kinetic_energy_generic(geometry, &q_moving, &v),
        &dq.map(Dual64::from_re),
    );
    let dt_momentum = momentum.map(|p| p.eps);
    let dq_lifted = dq.map(DualSVec64::<5>::from_re);
    let (_, dt_dq) = gradient(
        |t: SVector<DualSVec64<5>, 5>| kinetic_energy_generic(geometry, &t, &dq_lifted),
        q,
    );
    dt_momentum - dt_dq
}

/// G(θ) = ∇V.
pub fn gravity(robot: &Robot, q: &Vector5) -> Vector5 {
    let (_, g) = gradient(
        |t: SVector<DualSVec64<5>, 5>| robot.geometry().potential_energy(&t),
        q,
    );
    g
}

/// ∂G/∂θ = ∇²V.
pub fn gravity_jacobian(robot: &Robot, q: &Vector5) -> Matrix5 {
    let (_, _, h) = hessian(
        |t: SVector<Dual2Vec<f64, Const<5>>, 5>| robot.geometry().potential_energy(&t),
        q,
    );
    h
}

/// J(θ) = ∂h/∂θ of (2), by differentiating the swing-ankle position.
pub fn foot_jacobian(robot: &Robot, q: &Vector5) -> Matrix2x5 {
    let (_, j) = jacobian(
        |t: SVector<DualSVec64<5>, 5>| {
            let p = robot.geometry().foot(&t);
            SVector::<_, 2>::from([p[0], p[1]])
        },
        q,
    );
    j
}

/// The left side of (3) by AD: M θ̈ + H + G = d/dt ∂L/∂θ̇ − ∂L/∂θ.
pub fn euler_lagrange(robot: &Robot, q: &Vector5, dq: &Vector5, ddq: &Vector5) -> Vector5 {
    mass_matrix(robot, q) * ddq + coriolis(robot, q, dq) + gravity(robot, q)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Convention, Params};

    #[test]
    fn torso_spin_about_the_hip_has_parallel_axis_kinetic_energy() {
        // Only θ3 moves: the torso rotates about the fixed hip, T = ½ (m3 k3² + I3) θ̇3²
        // (parallel-axis theorem), independent of the convention.
        for convention in Convention::ALL {
            let robot = Robot::new(Params::default(), convention).expect("valid");
            let p = robot.params();
            let q = Vector5::new(1.0, 1.2, 1.4, 1.6, 1.8);
            let w = 0.7;
            let dq = Vector5::new(0.0, 0.0, w, 0.0, 0.0);
            let expected = 0.5 * (p.mass[2] * p.com[2].powi(2) + p.inertia[2]) * w * w;
            // A handful of floating-point operations on O(1) numbers: a few ulps.
            approx::assert_relative_eq!(
                kinetic_energy(&robot, &q, &dq),
                expected,
                max_relative = 1e-14
            );
        }
    }
}
