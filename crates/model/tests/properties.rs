//! Structural properties of the Lagrangian model that must hold for every robot and state.

mod common;

use common::{angles, assert_close, config, robot, vec5};
use model::{Robot, Vector2, Vector5, ad};
use nalgebra::SVector;
use num_dual::Dual64;
use proptest::prelude::*;

/// Unit relative rounding of f64.
const EPS: f64 = f64::EPSILON;

proptest! {
    #![proptest_config(config(256, "properties"))]

    /// M = Σ m_i J_iᵀ J_i + diag(I) ⪰ diag(I): symmetric, and its smallest eigenvalue is at
    /// least min_j I_j (the rotational part alone).
    #[test]
    fn mass_matrix_is_symmetric_positive_definite(robot in robot(), q in angles()) {
        let m = robot.mass_matrix(&q);
        // M_jk and M_kj multiply the same three numbers in a different order: ≤ 2 ulp apart.
        assert_close("M - Mᵀ", &m, &m.transpose(), m.amax(), 4.0 * EPS)?;
        prop_assert!(m.cholesky().is_some(), "Cholesky failed: {m}");
        let lambda_min = m.symmetric_eigenvalues().min();
        let i_min = robot.params().inertia.iter().copied().fold(f64::INFINITY, f64::min);
        // The symmetric eigensolver is backward stable: eigenvalues within ~10 ε ‖M‖.
        prop_assert!(lambda_min >= i_min - 1e-13 * m.amax(), "λ_min {lambda_min} < min I {i_min}");
    }

    /// Ṁ − 2C is skew-symmetric (the passivity property), with Ṁ by AD along θ̇.
    #[test]
    fn mdot_minus_two_c_is_skew(robot in robot(), q in angles(), dq in vec5(10.0)) {
        let s = ad::mass_matrix_derivative(&robot, &q, &dq) - 2.0 * robot.coriolis_matrix(&q, &dq);
        // Entries are O(‖M‖ ‖θ̇‖); both parts are exact formulas in f64: ~1e-15 relative.
        let scale = robot.mass_matrix(&q).amax() * dq.amax();
        assert_close("S + Sᵀ", &(s + s.transpose()), &nalgebra::SMatrix::zeros(), scale, 1e-12)?;
    }

    /// No velocity, no Coriolis or centrifugal force, exactly (every term carries θ̇²).
    #[test]
    fn coriolis_vanishes_at_rest(robot in robot(), q in angles()) {
        let zero = Vector5::zeros();
        prop_assert!(robot.coriolis(&q, &zero).amax() < f64::MIN_POSITIVE);
        prop_assert!(robot.coriolis_matrix(&q, &zero).amax() < f64::MIN_POSITIVE);
        prop_assert!(ad::coriolis(&robot, &q, &zero).amax() < f64::MIN_POSITIVE);
    }

    /// inverse_dynamics(forward_dynamics(U)) = U.
    #[test]
    fn inverse_undoes_forward_dynamics(
        robot in robot(), q in angles(), dq in vec5(10.0), u in vec5(100.0)
    ) {
        let ddq = robot.forward_dynamics(&q, &dq, &u).expect("M is positive definite");
        let back = robot.inverse_dynamics(&q, &dq, &ddq);
        // Cholesky is backward stable: the residual M θ̈ − rhs is ~10 ε (‖M‖ ‖θ̈‖ + ‖rhs‖)
        // whatever the conditioning of M; D⁻¹ has ±1/0 entries and adds ≤ 5 such terms.
        let t = robot.terms(&q, &dq);
        let scale = t.m.amax() * ddq.amax() + t.h.amax() + t.g.amax() + u.amax();
        assert_close("U", &back, &u, scale, 1e-13)?;
    }

    /// Virtual work: Q·δθ = Σ U_i δq_i, with δq_i the finite change of the relative joint angles
    /// measured from the joint positions (angles between consecutive link vectors). The
    /// relative angles are affine in θ, so a finite δθ gives an exact identity.
    #[test]
    fn torque_map_is_virtual_work(
        robot in robot(), q in angles(), dtheta in vec5(0.5), u in vec5(10.0)
    ) {
        let dq_rel = measured_relative_angles(&robot, &(q + dtheta)) - measured_relative_angles(&robot, &q);
        let dq_rel = dq_rel.map(wrap);
        let work_joint: f64 = u.dot(&dq_rel);
        let work_generalized: f64 = (robot.torque_map() * u).dot(&dtheta);
        // atan2 of vectors of O(1) length: ~1e-15 per angle, over angles up to ~10 rad.
        prop_assert!(
            (work_joint - work_generalized).abs() <= 1e-12 * u.amax(),
            "Σ U δq = {work_joint}, (D U)·δθ = {work_generalized}"
        );
        // and D⁻¹ is the inverse
        let id = robot.torque_map() * robot.torque_map_inverse();
        assert_close("D D⁻¹", &id, &nalgebra::SMatrix::identity(), 1.0, 0.0)?;
    }

    /// Statics: at rest, U = D⁻¹ G must hold every subchain beyond joint i against gravity:
    /// U_i = Σ_{bodies b beyond joint i} m_b g (x_{c,b} − x_{joint i}) (moments about the joint,
    /// from the positions only).
    #[test]
    fn static_torques_balance_gravity_moments(robot in robot(), q in angles()) {
        let zero = Vector5::zeros();
        let u = robot.inverse_dynamics(&q, &zero, &zero);
        let j = robot.joints(&q);
        let com = robot.centres_of_mass(&q);
        let p = robot.params();
        // joint i sits at: ankle, knee, hip, hip, swing knee; the torque chain is serial.
        let at = [j.ankle, j.knee, j.hip, j.hip, j.swing_knee];
        let expected = Vector5::from_fn(|i, _| {
            (i..5).map(|b| p.mass[b] * p.gravity * (com[b].x - at[i].x)).sum()
        });
        // Moments of O(total weight × leg length); rounding ~1e-15 of that.
        let scale: f64 = p.mass.iter().sum::<f64>() * p.gravity * 2.0;
        assert_close("U static", &u, &expected, scale, 1e-12)?;
    }

    /// Power balance, the instantaneous form of energy conservation:
    /// d/dt (T + V) along θ̈ = forward_dynamics(U) equals the joint power Σ U_i q̇_i.
    /// dT/dt and dV/dt are taken by AD of the energies along (θ̇, θ̈), independent of M, H, G.
    #[test]
    fn energy_rate_equals_joint_power(
        robot in robot(), q in angles(), dq in vec5(5.0), u in vec5(50.0)
    ) {
        let ddq = robot.forward_dynamics(&q, &dq, &u).expect("M is positive definite");
        let qt: SVector<Dual64, 5> = SVector::from_fn(|i, _| Dual64::new(q[i], dq[i]));
        let dqt: SVector<Dual64, 5> = SVector::from_fn(|i, _| Dual64::new(dq[i], ddq[i]));
        let e = model::ad::kinetic_energy_generic(robot.geometry(), &qt, &dqt)
            + robot.geometry().potential_energy(&qt);
        let power = u.dot(&(robot.torque_map().transpose() * dq));
        let t = robot.terms(&q, &dq);
        // Each side sums products of size ≤ ‖θ̇‖ (‖M‖‖θ̈‖ + ‖H‖ + ‖G‖ + ‖U‖); ~1e-14 of that,
        // plus the Cholesky residual (see inverse_undoes_forward_dynamics).
        let scale = dq.amax() * (t.m.amax() * ddq.amax() + t.h.amax() + t.g.amax() + u.amax());
        prop_assert!((e.eps - power).abs() <= 1e-12 * scale, "dE/dt = {}, power = {power}", e.eps);
    }

    /// The kinematics agree with each other: links have their lengths, h(θ) is the swing ankle.
    #[test]
    fn joints_are_consistent(robot in robot(), q in angles()) {
        let j = robot.joints(&q);
        let l = robot.params().length;
        let lengths = [
            (j.knee - j.ankle).norm(),
            (j.hip - j.knee).norm(),
            (j.torso_tip - j.hip).norm(),
            (j.swing_knee - j.hip).norm(),
            (j.swing_ankle - j.swing_knee).norm(),
        ];
        for (i, len) in lengths.iter().enumerate() {
            // |l (cos, sin)| = l up to rounding of sin² + cos².
            prop_assert!((len - l[i]).abs() <= 1e-14 * l[i], "link {} has length {len}", i + 1);
        }
        prop_assert!(j.ankle.norm() < f64::MIN_POSITIVE);
        let foot = robot.foot(&q);
        prop_assert!((foot - j.swing_ankle).norm() < f64::MIN_POSITIVE);
    }
}

/// Relative joint angles from the joint positions alone: the angle from the first body's link
/// vector to the second's (ground: +x). Differences of these are convention-free.
fn measured_relative_angles(robot: &Robot, q: &Vector5) -> Vector5 {
    let j = robot.joints(q);
    let links = [
        Vector2::new(1.0, 0.0),
        j.knee - j.ankle,
        j.hip - j.knee,
        j.torso_tip - j.hip,
        j.swing_knee - j.hip,
        j.swing_ankle - j.swing_knee,
    ];
    Vector5::from_fn(|i, _| {
        let (a, b) = (links[i], links[i + 1]);
        (a.x * b.y - a.y * b.x).atan2(a.dot(&b))
    })
}

/// Wrap an angle difference into (−π, π].
fn wrap(x: f64) -> f64 {
    let two_pi = std::f64::consts::TAU;
    x - two_pi * ((x + std::f64::consts::PI) / two_pi).floor()
}
