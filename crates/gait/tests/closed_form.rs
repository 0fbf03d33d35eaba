//! The closed form of (14) in every regime, against the integrator, the ODE residual with the
//! analytic derivatives, finite differences, the textbook form and its own limits.

use gait::{ClosedForm, GaitError, IllPosed, ReducedBvp, Regime};
use proptest::prelude::*;
use std::f64::consts::PI;

#[allow(
    clippy::too_many_arguments,
    reason = "the nine numbers of the problem, in the paper's order"
)]
fn bvp(
    m1: f64,
    h1: f64,
    k: f64,
    f: f64,
    omega: f64,
    t0: f64,
    len: f64,
    a: f64,
    b: f64,
) -> ReducedBvp {
    ReducedBvp {
        m1,
        h1,
        k,
        f,
        omega,
        t0,
        tf: t0 + len,
        theta10: a,
        theta1f: b,
    }
}

/// Largest |θ1,ode − θ1| over [t0, tf] for dopri at rtol = atol = 1e-12, started from the
/// closed form's θ1(t0), θ̇1(t0); and the largest |θ1| seen.
fn integrator_deviation(cf: &ClosedForm) -> (f64, f64) {
    let b = *cf.bvp();
    let opts = dopri::Options::default().rtol(1e-12).atol(1e-12);
    let sol = dopri::integrate(
        |t, y: &[f64; 2], dy: &mut [f64; 2]| {
            dy[0] = y[1];
            dy[1] = b.acceleration(t, y[0]);
        },
        b.t0,
        &[b.theta10, cf.dtheta1(b.t0)],
        b.tf,
        &opts,
    )
    .expect("integrates");
    let (mut dev, mut size) = (0.0_f64, 0.0_f64);
    for i in 0..=400 {
        let t = b.t0 + (b.tf - b.t0) * f64::from(i) / 400.0;
        let th = cf.theta1(t);
        dev = dev.max((sol.eval(t)[0] - th).abs());
        size = size.max(th.abs());
    }
    (dev, size)
}

/// Checks boundary values, the residual of (14) with the analytic θ̈1, and θ̇1, θ̈1 against
/// central differences, at 41 points of [t0, tf].
fn check_analytic(cf: &ClosedForm) -> Result<(), TestCaseError> {
    let b = *cf.bvp();
    let len = b.tf - b.t0;
    // Boundary values are built in exactly (ρ(L) = 1, ρ(0) = Q = R = 0) up to a few roundings.
    prop_assert!((cf.theta1(b.t0) - b.theta10).abs() <= 1e-12 * (1.0 + b.theta10.abs()));
    prop_assert!((cf.theta1(b.tf) - b.theta1f).abs() <= 1e-12 * (1.0 + b.theta1f.abs()));
    let rate = (1.0 / len).max(cf.r()).max(b.omega);
    let h = 1e-4 / rate;
    // The natural size of θ1 and of its derivatives divided by rate^n.
    let size = (0..=40)
        .map(|i| cf.theta1(b.t0 + len * f64::from(i) / 40.0).abs())
        .fold(0.0, f64::max)
        + (b.k.abs() + b.f.abs()) / (b.m1.abs() * rate * rate);
    for i in 0..=40 {
        let t = b.t0 + len * f64::from(i) / 40.0;
        let (th, dth, ddth) = cf.eval(t);
        prop_assert!(th.is_finite() && dth.is_finite() && ddth.is_finite());
        // Residual: each term is evaluated to a few ulps of its own size, so the sum of
        // magnitudes bounds the rounding error; 1e-10 of it leaves room for the ~1/sin(ωL)
        // conditioning of oscillatory cases kept away from eigenvalues by the strategies.
        let scale = (b.m1 * ddth).abs() + (b.h1 * th).abs() + b.k.abs() + b.f.abs();
        let res = b.residual(t, th, ddth);
        prop_assert!(
            res.abs() <= 1e-10 * scale,
            "residual {res} at t = {t} (scale {scale})"
        );
        // Central differences have truncation error (h²/6)|θ'''| ≈ 1.7e-9 (h·rate = 1e-4) of
        // the derivative's natural size rate·size, plus rounding ε·size/h ≈ 2e-12 of it
        // (relative); 1e-7 covers both with margin.
        if i > 0 && i < 40 {
            let fd1 = (cf.theta1(t + h) - cf.theta1(t - h)) / (2.0 * h);
            prop_assert!(
                (fd1 - dth).abs() <= 1e-7 * rate * size + 1e-7 * dth.abs(),
                "θ̇1 {dth} vs {fd1}"
            );
            let fd2 = (cf.dtheta1(t + h) - cf.dtheta1(t - h)) / (2.0 * h);
            prop_assert!(
                (fd2 - ddth).abs() <= 1e-7 * rate * rate * size + 1e-7 * ddth.abs(),
                "θ̈1 {ddth} vs {fd2}"
            );
        }
    }
    Ok(())
}

fn check_integrator(cf: &ClosedForm) -> Result<(), TestCaseError> {
    let (dev, size) = integrator_deviation(cf);
    // dopri at 1e-12 has a global error of ~1e-11 relative; the strategies keep the growth of
    // the homogeneous solutions below e^8 ≈ 3e3 (or ωL ≤ 30 with |sin ωL| ≥ 0.05), so 1e-6
    // relative to the solution's size has a margin of about 30.
    prop_assert!(dev <= 1e-6 * (1.0 + size), "deviation {dev} (size {size})");
    Ok(())
}

fn common() -> impl Strategy<Value = (f64, f64, f64, f64, f64, f64)> {
    // K/M1, F/M1 of order 1..100 rad/s², Ω for T in [0.2, 5], t0, boundary values.
    (
        -100.0..100.0f64,
        -100.0..100.0f64,
        0.2..5.0f64,
        -2.0..2.0f64,
        -3.0..3.0f64,
        -3.0..3.0f64,
    )
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    #[test]
    fn exponential_regime_matches_integrator_and_residual(
        m1 in prop_oneof![0.1..100.0f64, -100.0..-0.1f64],
        rl in 0.05..8.0f64, len in 0.2..3.0f64,
        (k, f, period, t0, a, b) in common(),
    ) {
        let r = rl / len;
        let cf = ClosedForm::new(bvp(m1, -m1 * r * r, k * m1, f * m1, 2.0 * PI / period, t0, len, a, b)).unwrap();
        prop_assert_eq!(cf.regime(), Regime::Exponential);
        check_analytic(&cf)?;
        check_integrator(&cf)?;
    }

    #[test]
    fn exponential_regime_is_stable_for_large_r_l(
        m1 in 0.1..100.0f64, rl in 8.0..800.0f64, len in 0.2..3.0f64,
        (k, f, period, t0, a, b) in common(),
    ) {
        let r = rl / len;
        let red = bvp(m1, -m1 * r * r, k * m1, f * m1, 2.0 * PI / period, t0, len, a, b);
        let cf = ClosedForm::new(red).unwrap();
        check_analytic(&cf)?;
        // Away from the boundary layers (width ~1/r) only the particular solution is left:
        // θ1 ≈ −K/H1 + C3 cos Ωt with C3 = F/(M1Ω² − H1); the homogeneous part there is below
        // e^{−r L/2}·max(|θ10|, |θ1f|, …) ≤ e^{−4}·6 — so check the middle for r L ≥ 60 only.
        if rl >= 60.0 {
            let t = t0 + 0.5 * len;
            let om = red.omega;
            let particular = -red.k / red.h1 + red.f / (red.m1 * om * om - red.h1) * (om * t).cos();
            prop_assert!((cf.theta1(t) - particular).abs() <= 1e-9 * (1.0 + particular.abs()));
        }
    }

    #[test]
    fn oscillatory_regime_matches_integrator_and_residual(
        m1 in prop_oneof![0.1..100.0f64, -100.0..-0.1f64],
        wl in 0.05..30.0f64, len in 0.2..3.0f64,
        (k, f, period, t0, a, b) in common(),
    ) {
        prop_assume!(wl.sin().abs() >= 0.05);
        let w = wl / len;
        let omega = 2.0 * PI / period;
        prop_assume!((w - omega).abs() > 1e-6 * omega);
        let cf = ClosedForm::new(bvp(m1, m1 * w * w, k * m1, f * m1, omega, t0, len, a, b)).unwrap();
        prop_assert_eq!(cf.regime(), Regime::Oscillatory);
        check_analytic(&cf)?;
        check_integrator(&cf)?;
    }

    #[test]
    fn linear_regime_matches_integrator_and_residual(
        m1 in prop_oneof![0.1..100.0f64, -100.0..-0.1f64], len in 0.2..3.0f64,
        (k, f, period, t0, a, b) in common(),
    ) {
        let cf = ClosedForm::new(bvp(m1, 0.0, k * m1, f * m1, 2.0 * PI / period, t0, len, a, b)).unwrap();
        prop_assert_eq!(cf.regime(), Regime::Linear);
        check_analytic(&cf)?;
        check_integrator(&cf)?;
    }

    #[test]
    fn resonant_and_near_resonant_cases_match_integrator_and_residual(
        m1 in 0.1..100.0f64, len in 0.2..3.0f64,
        rel in prop_oneof![Just(0.0), -1e-3..1e-3f64, -1e-12..1e-12f64, -0.4..0.4f64],
        (k, f, period, t0, a, b) in common(),
    ) {
        let omega = 2.0 * PI / period;
        let w = omega * (1.0 + rel);
        prop_assume!((w * len).sin().abs() >= 0.05);
        let cf = ClosedForm::new(bvp(m1, m1 * w * w, k * m1, f * m1, omega, t0, len, a, b)).unwrap();
        check_analytic(&cf)?;
        check_integrator(&cf)?;
    }

    #[test]
    fn solution_is_continuous_across_h1_equal_zero(
        m1 in 0.1..100.0f64, len in 0.2..3.0f64, eps in 1e-14..1e-9f64,
        (k, f, period, t0, a, b) in common(),
    ) {
        let omega = 2.0 * PI / period;
        let at = |h1: f64| ClosedForm::new(bvp(m1, h1, k * m1, f * m1, omega, t0, len, a, b)).unwrap();
        let (neg, zero, pos) = (at(-eps * m1), at(0.0), at(eps * m1));
        for i in 0..=10 {
            let t = t0 + len * f64::from(i) / 10.0;
            // θ1 is analytic in λ with ∂θ1/∂λ of order L²·max|θ1| ≤ 10·(1 + |θ|): the change
            // over |λ| ≤ 1e-9 is below 1e-8; a form with cancellation near λ = 0 (e.g. K/H1
            // minus its boundary correction) would be off by ε/λ ≥ 1e-7.
            let z = zero.theta1(t);
            prop_assert!((neg.theta1(t) - z).abs() <= 1e-8 * (1.0 + z.abs()));
            prop_assert!((pos.theta1(t) - z).abs() <= 1e-8 * (1.0 + z.abs()));
        }
    }

    #[test]
    fn solution_is_continuous_through_resonance(
        m1 in 0.1..100.0f64, len in 0.2..3.0f64, eps in 1e-14..1e-10f64,
        (k, f, period, t0, a, b) in common(),
    ) {
        let omega = 2.0 * PI / period;
        prop_assume!((omega * len).sin().abs() >= 0.05);
        let at = |l: f64| ClosedForm::new(bvp(m1, m1 * l, k * m1, f * m1, omega, t0, len, a, b)).unwrap();
        let om2 = omega * omega;
        let (lo, mid, hi) = (at(om2 * (1.0 - eps)), at(om2), at(om2 * (1.0 + eps)));
        prop_assert_eq!(mid.regime(), Regime::Resonant);
        for i in 0..=10 {
            let t = t0 + len * f64::from(i) / 10.0;
            // Smooth in λ with ∂θ1/∂λ = O(L²·max|θ1|/|sin ωL|): a relative change of λ of 1e-10
            // moves θ1 by < 1e-6·(1 + |θ1|); the undivided form (cos Ωt − …)/(λ − Ω²) would lose
            // ε/1e-10 ≈ 1e-6 relative *per unit of F/M1* (here up to 100).
            let m = mid.theta1(t);
            prop_assert!((lo.theta1(t) - m).abs() <= 1e-6 * (1.0 + m.abs()));
            prop_assert!((hi.theta1(t) - m).abs() <= 1e-6 * (1.0 + m.abs()));
        }
    }

    #[test]
    fn textbook_coefficients_reproduce_the_stable_form(
        m1 in 0.1..100.0f64, lam in prop_oneof![-40.0..-0.5f64, 0.5..40.0f64, Just(0.0)],
        (k, f, period, t0, a, b) in common(), len in 0.2..2.0f64,
    ) {
        let omega = 2.0 * PI / period;
        prop_assume!(lam <= 0.0 || (lam.sqrt() * len).sin().abs() >= 0.05);
        prop_assume!((lam - omega * omega).abs() >= 0.05 * omega * omega);
        let cf = ClosedForm::new(bvp(m1, m1 * lam, k * m1, f * m1, omega, t0, len, a, b)).unwrap();
        for i in 0..=10 {
            let t = t0 + len * f64::from(i) / 10.0;
            let tb = cf.theta1_textbook(t).expect("finite for these moderate r·t");
            // The textbook form sums terms as large as |K/H1| + |C3| + |C1| e^{r t}, which here
            // stay below ~1e4; its cancellation error is ~1e4·ε ≈ 2e-12. 1e-9 is generous.
            prop_assert!((tb - cf.theta1(t)).abs() <= 1e-9 * (1.0 + tb.abs()), "{tb} vs {}", cf.theta1(t));
        }
    }
}

#[test]
fn resonance_with_textbook_coefficients() {
    // H1 = M1 Ω² exactly (Ω = 2π/3, L = 1: sin(ΩL) ≠ 0): the textbook form
    // C1 cos Ωt + C2 sin Ωt + C3 t sin Ωt − K/H1 must reproduce the stable form.
    let omega = 2.0 * PI / 3.0;
    let cf = ClosedForm::new(bvp(
        2.0,
        2.0 * omega * omega,
        3.0,
        -5.0,
        omega,
        0.0,
        1.0,
        1.4,
        1.75,
    ))
    .unwrap();
    assert_eq!(cf.regime(), Regime::Resonant);
    assert!(
        cf.c3()
            .is_some_and(|c3| (c3 - 5.0 / (2.0 * 2.0 * omega)).abs() < 1e-15)
    );
    for i in 0..=10 {
        let t = f64::from(i) / 10.0;
        // Terms of order 1; rounding only.
        assert!((cf.theta1_textbook(t).unwrap() - cf.theta1(t)).abs() < 1e-12);
    }
}

#[test]
fn large_r_l_gives_finite_values_and_overflowing_textbook_coefficients_are_none() {
    // r L = 800 on [10, 11]: e^{r t} overflows (r·t ≈ 8800) but the stable form does not.
    let r: f64 = 800.0;
    let cf = ClosedForm::new(bvp(1.0, -r * r, 2.0, 3.0, 2.0 * PI, 10.0, 1.0, 1.4, 1.75)).unwrap();
    assert_eq!(cf.regime(), Regime::Exponential);
    assert!(cf.r1().is_some_and(|r1| (r1 - r).abs() < 1e-12 * r));
    for i in 0..=100 {
        let t = 10.0 + f64::from(i) / 100.0;
        let (a, b, c) = cf.eval(t);
        assert!(a.is_finite() && b.is_finite() && c.is_finite());
    }
    assert!(cf.c2().is_none(), "C2 ∝ e^{{r t0}} = e^8000 overflows");
    assert!((cf.theta1(10.0) - 1.4).abs() < 1e-14 && (cf.theta1(11.0) - 1.75).abs() < 1e-14);
}

#[test]
fn dirichlet_eigenvalue_is_a_typed_error() {
    // λ = ω² with ω L = π: sin(ω L) = 0, the homogeneous BVP has the solution sin(ω τ).
    let err =
        ClosedForm::new(bvp(1.0, PI * PI, 1.0, 1.0, 2.0 * PI, 0.0, 1.0, 0.0, 0.0)).unwrap_err();
    assert!(
        matches!(err, GaitError::IllPosed(IllPosed::Eigenvalue { .. })),
        "{err}"
    );
    assert!(err.to_string().contains("sin(ω (tf − t0))"), "{err}");
    // 2π as well (the default T = tf − t0 = 1 at resonance is such a case).
    let err = ClosedForm::new(bvp(
        1.0,
        4.0 * PI * PI,
        1.0,
        1.0,
        2.0 * PI,
        0.0,
        1.0,
        0.0,
        0.0,
    ))
    .unwrap_err();
    assert!(matches!(
        err,
        GaitError::IllPosed(IllPosed::Eigenvalue { .. })
    ));
}

#[test]
fn degenerate_problems_are_typed_errors() {
    let e = |p: ReducedBvp| ClosedForm::new(p).unwrap_err();
    assert!(matches!(
        e(bvp(0.0, 1.0, 1.0, 1.0, 1.0, 0.0, 1.0, 0.0, 0.0)),
        GaitError::IllPosed(IllPosed::NotSecondOrder { .. })
    ));
    assert!(matches!(
        e(bvp(1.0, f64::NAN, 1.0, 1.0, 1.0, 0.0, 1.0, 0.0, 0.0)),
        GaitError::IllPosed(IllPosed::NonFinite { name: "H1", .. })
    ));
    assert!(matches!(
        e(bvp(1.0, 1.0, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0)),
        GaitError::IllPosed(IllPosed::EmptyInterval { .. })
    ));
    assert!(matches!(
        e(bvp(1e-320, 1e10, 1.0, 1.0, 1.0, 0.0, 1.0, 0.0, 0.0)),
        GaitError::IllPosed(IllPosed::NonFinite { .. })
    ));
}

#[test]
fn samples_are_eleven_equally_spaced_points_including_both_ends() {
    let cf = ClosedForm::new(bvp(
        60.0,
        -378.0,
        593.0,
        -5.0,
        2.0 * PI,
        0.0,
        1.0,
        1.4,
        1.75,
    ))
    .unwrap();
    let s = cf.samples(11);
    assert_eq!(s.len(), 11);
    for (i, [t, th]) in s.iter().enumerate() {
        assert!((t - i as f64 / 10.0).abs() < 1e-15);
        assert!((th - cf.theta1(*t)).abs() < 1e-15);
    }
    assert!((s[10][1] - 1.75).abs() < 1e-14);
}
