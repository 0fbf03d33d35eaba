//! The reduced model (14) against independent evaluations of the projected linearized model (4)
//! along the assumptions (6)–(9), written out in the test from the paper's statements.

use gait::{Case, ClosedForm, Projection, Reading, desired, reduce, theta_eq};
use model::{Matrix5, Robot, Vector5};
use proptest::prelude::*;
use std::f64::consts::{FRAC_PI_2, PI};

/// ∂G/∂θ by central differences of the model's G (step 1e-6: truncation ~h²·|G'''| ≈ 1e-10,
/// rounding ~ε|G|/h ≈ 1e-8 for |G| ~ 100 N m).
fn gravity_jacobian_fd(robot: &Robot, q: &Vector5) -> Matrix5 {
    let h = 1e-6;
    let mut p = Matrix5::zeros();
    for j in 0..5 {
        let (mut qp, mut qm) = (*q, *q);
        qp[j] += h;
        qm[j] -= h;
        p.set_column(j, &((robot.gravity(&qp) - robot.gravity(&qm)) / (2.0 * h)));
    }
    p
}

/// The weights, from their defining property: 1 for `rows`, the solution of D_trueᵀ w = e1 for
/// `ankle` (solved by LU here, not through the model's D_true⁻¹).
fn weights(robot: &Robot, projection: Projection) -> Vector5 {
    match projection {
        Projection::Rows => Vector5::repeat(1.0),
        Projection::Ankle => robot
            .torque_map()
            .transpose()
            .lu()
            .solve(&Vector5::x())
            .expect("D_true is invertible"),
    }
}

/// θd and θ̈d from (6)–(9) and (10)–(13) as stated in the paper (with the swing sign s):
/// θ2 = θ1, θ3 = π/2, θ4 = θ1 + α, θ5 = θ1 + s sin²(πt/T); θ̈5 = θ̈1 + 2 s (π/T)² cos(2πt/T).
fn assumed(case: &Case, t: f64, th1: f64, ddth1: f64) -> (Vector5, Vector5) {
    let g = &case.gait;
    let s = g.swing_sign;
    let x = PI * t / g.period;
    let q = Vector5::new(
        th1,
        th1,
        FRAC_PI_2,
        th1 + g.alpha,
        th1 + s * x.sin().powi(2),
    );
    let ddq = Vector5::new(
        ddth1,
        ddth1,
        0.0,
        ddth1,
        ddth1 + 2.0 * s * (PI / g.period).powi(2) * (2.0 * x).cos(),
    );
    (q, ddq)
}

fn reading_index() -> impl Strategy<Value = usize> {
    0..8usize
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    /// (14) equals wᵀ(M(θeq) θ̈d + G(θeq) + P(θd − θeq)) for any θ1, θ̈1 and t, with P the
    /// model's ∂G/∂θ (tight) and a finite-difference P (loose), under every reading.
    #[test]
    fn reduced_model_equals_projected_linearization_along_the_assumptions(
        ri in reading_index(), t in -1.0..3.0f64, th1 in 0.5..2.5f64, ddth1 in -20.0..20.0f64,
        alpha in -1.0..1.0f64, period in 0.3..4.0f64,
    ) {
        let mut case = Case::default().with_reading(&Reading::all()[ri]);
        case.gait.alpha = alpha;
        case.gait.period = period;
        let robot = case.robot().unwrap();
        let red = reduce(&robot, &case.gait).unwrap();
        let q0 = theta_eq();
        let (qd, ddqd) = assumed(&case, t, th1, ddth1);
        let w = weights(&robot, case.gait.projection);
        let m = robot.mass_matrix(&q0);
        let g0 = robot.gravity(&q0);
        let lhs = red.m1 * ddth1 + red.h1 * th1 + red.k + red.f * (red.omega * t).cos();
        let scale = (w.abs().transpose() * (m.abs() * ddqd.abs() + g0.abs()
            + robot.gravity_jacobian(&q0).abs() * (qd - q0).abs()))[0];
        // Same matrices, different order of operations: rounding only (~1e-15 of the scale).
        let exact = w.dot(&(m * ddqd + g0 + robot.gravity_jacobian(&q0) * (qd - q0)));
        prop_assert!((lhs - exact).abs() <= 1e-12 * scale, "{lhs} vs {exact}");
        // Finite-difference P: relative error ~1e-8 per entry (see gravity_jacobian_fd).
        let fd = w.dot(&(m * ddqd + g0 + gravity_jacobian_fd(&robot, &q0) * (qd - q0)));
        prop_assert!((lhs - fd).abs() <= 1e-6 * scale, "{lhs} vs {fd}");
    }

    /// The generated gait satisfies the projected linearized dynamics with zero projected
    /// torque at every t: wᵀ(M(θeq) θ̈d(t) + G(θeq) + P(θd(t) − θeq)) = 0.
    #[test]
    fn closed_form_gait_zeroes_the_projected_linearized_dynamics(ri in reading_index(), t in 0.0..1.0f64) {
        let case = Case::default().with_reading(&Reading::all()[ri]);
        let robot = case.robot().unwrap();
        let red = reduce(&robot, &case.gait).unwrap();
        let cf = ClosedForm::solve(&red, &case.gait).unwrap();
        let (qd, _, ddqd) = desired(&cf, &case.gait, t);
        let q0 = theta_eq();
        let w = weights(&robot, case.gait.projection);
        let m = robot.mass_matrix(&q0);
        let p = gravity_jacobian_fd(&robot, &q0);
        let terms = m * ddqd + robot.gravity(&q0) + p * (qd - q0);
        let scale = (w.abs().transpose() * (m.abs() * ddqd.abs() + p.abs() * (qd - q0).abs()))[0];
        // Finite-difference P (1e-8 relative) dominates the error.
        prop_assert!(w.dot(&terms).abs() <= 1e-6 * scale, "{} (scale {scale})", w.dot(&terms));
    }

    /// θd of `desired` is (6)–(9), and θ̇d, θ̈d are its derivatives (central differences).
    #[test]
    fn desired_trajectories_follow_the_assumptions(ri in reading_index(), t in 0.01..0.99f64) {
        let case = Case::default().with_reading(&Reading::all()[ri]);
        let robot = case.robot().unwrap();
        let red = reduce(&robot, &case.gait).unwrap();
        let cf = ClosedForm::solve(&red, &case.gait).unwrap();
        let (q, dq, ddq) = desired(&cf, &case.gait, t);
        let (expect, expect_dd) = assumed(&case, t, cf.theta1(t), cf.ddtheta1(t));
        // Same formulas rearranged (s/2 − (s/2) cos vs s sin²): rounding only.
        prop_assert!((q - expect).amax() <= 1e-14);
        prop_assert!((ddq - expect_dd).amax() <= 1e-12);
        let h = 1e-5;
        let (qp, dqp, _) = desired(&cf, &case.gait, t + h);
        let (qm, dqm, _) = desired(&cf, &case.gait, t - h);
        // Central differences: truncation h²/6·|θ'''| ≲ 1e-10·(r³ + Ω³) ≈ 3e-8, rounding ε/h ≈ 2e-11.
        prop_assert!(((qp - qm) / (2.0 * h) - dq).amax() <= 1e-7);
        prop_assert!(((dqp - dqm) / (2.0 * h) - ddq).amax() <= 1e-6);
    }

    /// Assumption (5) drops exactly the torque combination wᵀ D_true U = torque_row · U, and for
    /// `ankle` that is U1 alone.
    #[test]
    fn torque_row_is_the_dropped_torque(ri in reading_index(), u in proptest::array::uniform5(-50.0..50.0f64)) {
        let case = Case::default().with_reading(&Reading::all()[ri]);
        let robot = case.robot().unwrap();
        let red = reduce(&robot, &case.gait).unwrap();
        let u = Vector5::from(u);
        let w = weights(&robot, case.gait.projection);
        // Sums of a few products of numbers ≤ 50: rounding ~1e-13.
        prop_assert!((w.dot(&(robot.torque_map() * u)) - red.torque_row.dot(&u)).abs() <= 1e-12);
        if case.gait.projection == Projection::Ankle {
            prop_assert!((red.torque_row.dot(&u) - u[0]).abs() <= 1e-12);
        }
    }
}

#[test]
fn model_gravity_jacobian_matches_finite_differences_at_the_equilibrium() {
    for reading in Reading::all() {
        let robot = Case::default().with_reading(&reading).robot().unwrap();
        let q0 = theta_eq();
        let (exact, fd) = (
            robot.gravity_jacobian(&q0),
            gravity_jacobian_fd(&robot, &q0),
        );
        // See gravity_jacobian_fd: ~1e-8 relative to |G| ~ 1e2.
        assert!(
            (exact - fd).amax() <= 1e-6 * (1.0 + exact.amax()),
            "{reading}"
        );
    }
}

#[test]
fn the_periodic_forcing_is_odd_in_the_swing_sign() {
    // d_c = (0, 0, 0, 0, −s/2), so F = wᵀ(P − Ω² M) d_c is linear in s; K shifts by wᵀ P e5·(Δs/2).
    for base in Reading::all().into_iter().filter(|r| r.swing_sign < 0.0) {
        let flipped = Reading {
            swing_sign: 1.0,
            ..base
        };
        let case = Case::default();
        let (c1, c2) = (case.with_reading(&base), case.with_reading(&flipped));
        let robot = c1.robot().unwrap();
        let (r1, r2) = (
            reduce(&robot, &c1.gait).unwrap(),
            reduce(&robot, &c2.gait).unwrap(),
        );
        // Two evaluations of the same products with opposite signs: exact up to rounding.
        assert!((r1.f + r2.f).abs() <= 1e-12 * r1.f.abs().max(1.0));
        assert!((r1.f_gravity + r2.f_gravity).abs() <= 1e-12 * r1.f_gravity.abs().max(1.0));
        let pe5 = r1
            .weights
            .dot(&robot.gravity_jacobian(&theta_eq()).column(4));
        assert!((r2.k - r1.k - pe5).abs() <= 1e-12 * r1.k.abs());
        assert!(
            (r1.m1 - r2.m1).abs() <= 1e-15 * r1.m1.abs()
                && (r1.h1 - r2.h1).abs() <= 1e-15 * r1.h1.abs()
        );
    }
}

/// The coefficients of (14) as explicit double sums over the automatic-differentiation ground
/// truth of the model (`model::ad`: M and ∂G/∂θ from derivatives of T and V), an evaluation
/// path independent of the closed-form M, G and ∂G/∂θ that `reduce` uses.
#[test]
fn coefficients_match_explicit_sums_over_the_ad_model() {
    for reading in Reading::all() {
        for alpha in [0.3, -0.4] {
            let mut case = Case::default().with_reading(&reading);
            case.gait.alpha = alpha;
            let robot = case.robot().unwrap();
            let red = reduce(&robot, &case.gait).unwrap();
            let q0 = theta_eq();
            let (m, p, g) = (
                model::ad::mass_matrix(&robot, &q0),
                model::ad::gravity_jacobian(&robot, &q0),
                model::ad::gravity(&robot, &q0),
            );
            let w = weights(&robot, case.gait.projection);
            let s = case.gait.swing_sign;
            let a = [1.0, 1.0, 0.0, 1.0, 1.0];
            let d0 = [0.0, 0.0, FRAC_PI_2, alpha, s / 2.0];
            let omega = 2.0 * PI / case.gait.period;
            let (mut m1, mut h1, mut k, mut fg, mut fi, mut m2) = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
            for i in 0..5 {
                k += w[i] * g[i];
                m2 += w[i] * m[(i, 4)];
                fg += w[i] * p[(i, 4)] * (-s / 2.0);
                fi += -omega * omega * w[i] * m[(i, 4)] * (-s / 2.0);
                for j in 0..5 {
                    m1 += w[i] * m[(i, j)] * a[j];
                    h1 += w[i] * p[(i, j)] * a[j];
                    k += w[i] * p[(i, j)] * (d0[j] - FRAC_PI_2);
                }
            }
            // AD and the closed-form model agree to ~1e-14 relative (rounding in different
            // orders); sums of ≤ 25 terms of size ≤ 10³ keep that: 1e-12 relative to the
            // largest term.
            let close = |x: f64, y: f64, size: f64| (x - y).abs() <= 1e-12 * size.max(1.0);
            let tag = format!("{reading}, α = {alpha}");
            assert!(
                close(red.m1, m1, m.amax() * 5.0),
                "M1 {tag}: {} vs {m1}",
                red.m1
            );
            assert!(
                close(red.h1, h1, p.amax() * 5.0),
                "H1 {tag}: {} vs {h1}",
                red.h1
            );
            assert!(
                close(red.k, k, p.amax() * 10.0),
                "K {tag}: {} vs {k}",
                red.k
            );
            assert!(close(red.f_gravity, fg, p.amax()), "f_gravity {tag}");
            assert!(
                close(red.f_inertia, fi, omega * omega * m.amax()),
                "f_inertia {tag}"
            );
            assert!(
                close(red.f, fg + fi, omega * omega * m.amax() + p.amax()),
                "F {tag}"
            );
            assert!(close(red.m2, m2, m.amax()), "M2 {tag}");
        }
    }
}
