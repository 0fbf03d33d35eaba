//! The closed form of `Robot` against automatic differentiation of L = T − V (`model::ad`).
//!
//! Tolerance 1e-12, relative to the natural scale of each quantity. Both sides are exact
//! formulas evaluated in f64: the closed form sums ≤ 25 products of O(1) coefficients, the AD
//! side sums the same physics in another order, so each entry carries a few tens of roundings
//! of relative size ε = 2.2e-16 of the largest term, i.e. ~1e-14 of the scale. 1e-12 leaves a
//! factor 100 for cancellation, and is still 1e8 times tighter than any modelling error (a
//! wrong sign or lever changes entries at 1e-2 of the scale or more). The scale is not the
//! entry itself because entries can vanish (cos(θ1 + θ5) = 0, G at θ = π/2):
//! M: ‖M‖_max; H, C θ̇, T: ‖M‖_max ‖θ̇‖²_∞ (|∂M_ij/∂θ_k| ≤ ‖M‖_max); G, ∂G/∂θ, V: Σ_j |b_j|,
//! the largest possible gravity torque, b_j² = G_j² + (∂G_j/∂θ_j)² by AD.
//! Observed (5000 random states and parameter sets, both conventions, a scratch run): at most
//! 8.1e-16 of scale for M, 7.2e-16 for H, 3.9e-16 for C, 2.5e-16 for G — ~4 ulps.

mod common;

use common::{angles, assert_close, config, robot, vec5};
use model::{Robot, Vector5, ad};
use proptest::prelude::*;

const TOL: f64 = 1e-12;

fn gravity_scale(robot: &Robot, q: &Vector5) -> f64 {
    let g = ad::gravity(robot, q);
    let dg = ad::gravity_jacobian(robot, q);
    (0..5).map(|j| g[j].hypot(dg[(j, j)])).sum()
}

proptest! {
    #![proptest_config(config(256, "ad_vs_closed_form"))]

    #[test]
    fn mass_matrix_equals_hessian_of_kinetic_energy(robot in robot(), q in angles()) {
        let m = robot.mass_matrix(&q);
        assert_close("M", &m, &ad::mass_matrix(&robot, &q), m.amax(), TOL)?;
    }

    #[test]
    fn coriolis_equals_euler_lagrange(robot in robot(), q in angles(), dq in vec5(10.0)) {
        let scale = robot.mass_matrix(&q).amax() * dq.amax().powi(2);
        assert_close("H", &robot.coriolis(&q, &dq), &ad::coriolis(&robot, &q, &dq), scale, TOL)?;
    }

    #[test]
    fn coriolis_matrix_equals_christoffel_symbols_of_ad_mass_matrix(
        robot in robot(), q in angles(), dq in vec5(10.0)
    ) {
        let scale = robot.mass_matrix(&q).amax() * dq.amax();
        let c = robot.coriolis_matrix(&q, &dq);
        assert_close("C", &c, &ad::coriolis_matrix(&robot, &q, &dq), scale, TOL)?;
        // and H = C θ̇ (same arithmetic up to summation order)
        assert_close("C dq", &(c * dq), &robot.coriolis(&q, &dq), scale * dq.amax(), TOL)?;
    }

    #[test]
    fn gravity_equals_gradient_of_potential(robot in robot(), q in angles()) {
        let scale = gravity_scale(&robot, &q);
        assert_close("G", &robot.gravity(&q), &ad::gravity(&robot, &q), scale, TOL)?;
        assert_close("dG", &robot.gravity_jacobian(&q), &ad::gravity_jacobian(&robot, &q), scale, TOL)?;
    }

    #[test]
    fn energies_equal_ad_energies(robot in robot(), q in angles(), dq in vec5(10.0)) {
        let t_scale = robot.mass_matrix(&q).amax() * dq.amax().powi(2);
        let t = robot.kinetic_energy(&q, &dq) - ad::kinetic_energy(&robot, &q, &dq);
        prop_assert!(t.abs() <= TOL * t_scale, "T differs by {t:e}");
        let v = robot.potential_energy(&q) - ad::potential_energy(&robot, &q);
        prop_assert!(v.abs() <= TOL * gravity_scale(&robot, &q), "V differs by {v:e}");
    }

    #[test]
    fn foot_jacobian_equals_derivative_of_foot(robot in robot(), q in angles()) {
        // Scale: the leg length Σ l_j bounds every entry of J.
        let scale: f64 = robot.params().length.iter().sum();
        assert_close("J", &robot.foot_jacobian(&q), &ad::foot_jacobian(&robot, &q), scale, TOL)?;
    }
}
