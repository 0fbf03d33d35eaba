//! Achieved global error on problems with exact solutions, its decrease with the
//! tolerance, and the accuracy of the dense output between steps.
//!
//! Bounds are in units of the tolerance (`common::scaled_error`). DOPRI5 controls the
//! *local* error per step; the global error is the sum of propagated local errors, so it
//! is the tolerance times a problem-dependent factor (the number of steps over which errors
//! accumulate, and the growth of perturbations: linear in time for the orbits, because the
//! period depends on the energy). The bounds below are that factor with room (measured
//! values are printed with `--nocapture`), and small enough that a wrong tableau
//! coefficient, a wrong error norm or a wrong interpolant fails them by orders of magnitude.

mod common;

use common::scaled_error;
use dopri::problems::{CosineDecay, Harmonic, Kepler, Problem, solve};
use dopri::{Options, integrate};

fn step_points<const N: usize>(sol: &dopri::Solution<[f64; N]>) -> Vec<(f64, [f64; N])> {
    sol.times()
        .iter()
        .copied()
        .zip(sol.states().iter().copied())
        .collect()
}

/// Points in the middle of every step, from the dense output.
fn midpoints<const N: usize>(sol: &dopri::Solution<[f64; N]>) -> Vec<(f64, [f64; N])> {
    sol.times()
        .windows(2)
        .map(|w| 0.5 * (w[0] + w[1]))
        .map(|t| (t, sol.eval(t)))
        .collect()
}

fn check_problem<const N: usize, P: Problem<N>>(p: &P, tols: &[f64], bound: f64) -> Vec<f64> {
    let exact = |t| p.exact(t).expect("problem has an exact solution");
    let mut errs = Vec::new();
    for &tol in tols {
        let sol = solve(p, &Options::default().rtol(tol).atol(tol)).unwrap();
        let at_steps = scaled_error(&step_points(&sol), exact, tol, tol);
        let between = scaled_error(&midpoints(&sol), exact, tol, tol);
        println!(
            "{} tol {tol:e}: steps {} scaled error at steps {at_steps:.3}, between steps {between:.3}",
            p.name(),
            sol.stats().naccept
        );
        assert!(
            at_steps < bound,
            "{}: scaled global error {at_steps} at tol {tol:e} exceeds {bound}",
            p.name()
        );
        // Dense output is order 4, one less than the steps: its error is of the size of the
        // embedded 4th-order error estimate, which the controller keeps near one tolerance
        // unit per step (not accumulated). So between steps: within 5 units, or 5× the
        // (accumulated) error at the steps.
        assert!(
            between < 5.0 * at_steps.max(1.0),
            "{}: dense error {between} vs steps {at_steps} at tol {tol:e}",
            p.name()
        );
        let abs_err = step_points(&sol)
            .iter()
            .map(|(t, y)| {
                let e = exact(*t);
                (0..N).map(|i| (y[i] - e[i]).abs()).fold(0.0, f64::max)
            })
            .fold(0.0, f64::max);
        errs.push(abs_err);
    }
    // Decreasing with the tolerance: each 100× tighter tolerance gives at least 20× smaller
    // absolute error (proportional to tol for a well-tuned 5(4) pair: error ∝ tol^(5/5)).
    for w in errs.windows(2) {
        assert!(
            w[1] < w[0] / 20.0,
            "{}: error did not decrease enough with the tolerance: {errs:?}",
            p.name()
        );
    }
    errs
}

const TOLS: [f64; 4] = [1e-4, 1e-6, 1e-8, 1e-10];

#[test]
fn harmonic_oscillator_global_error_is_a_small_multiple_of_the_tolerance() {
    check_problem(&Harmonic::new(Some(20.0)).unwrap(), &TOLS, 20.0);
}

#[test]
fn cosine_decay_global_error_is_a_small_multiple_of_the_tolerance() {
    // Strongly contractive: errors do not accumulate.
    check_problem(&CosineDecay::default(), &TOLS, 5.0);
}

#[test]
fn kepler_orbits_e_0_1_to_0_9_global_error_scales_with_the_tolerance() {
    // DETEST D1–D5 over tf = 20 (about three orbits). The global error of the orbits is
    // dominated by a phase error that grows linearly in time (the period depends on the
    // energy error), and it concentrates at pericentre passages, where the speed is
    // sqrt((1+e)/(1−e)) and the time scale (1−e)^{3/2}: measured, the scaled error is
    // ≈ 150 (e = 0.1) to ≈ 2·10⁴ (e = 0.9) tolerance units, constant in the tolerance
    // (tolerance proportionality). Bound: 300/(1−e)² units.
    for e in [0.1, 0.3, 0.5, 0.7, 0.9] {
        let bound = 300.0 / ((1.0 - e) * (1.0 - e));
        check_problem(
            &Kepler::new(Some(e), Some(20.0)).unwrap(),
            &[1e-8, 1e-10, 1e-12],
            bound,
        );
    }
}

/// A scalar DETEST-style problem: right-hand side, y0, tf, exact solution.
struct Scalar {
    name: &'static str,
    f: fn(f64, f64) -> f64,
    y0: f64,
    tf: f64,
    exact: fn(f64) -> f64,
}

impl Problem<1> for Scalar {
    fn name(&self) -> &'static str {
        self.name
    }
    fn tf(&self) -> f64 {
        self.tf
    }
    fn y0(&self) -> [f64; 1] {
        [self.y0]
    }
    fn rhs(&self, t: f64, y: &[f64; 1], dy: &mut [f64; 1]) {
        dy[0] = (self.f)(t, y[0]);
    }
    fn exact(&self, t: f64) -> Option<[f64; 1]> {
        Some([(self.exact)(t)])
    }
}

#[test]
fn detest_a1_to_a4_global_error_is_a_small_multiple_of_the_tolerance() {
    // DETEST class A (Hull, Enright, Fellen, Sedgwick, SIAM J. Numer. Anal. 9 (1972)):
    // A1 y' = −y; A2 y' = −y³/2; A3 y' = y cos t; A4 y' = y/4 (1 − y/20); t ∈ [0, 20].
    let problems = [
        Scalar {
            name: "A1",
            f: |_, y| -y,
            y0: 1.0,
            tf: 20.0,
            exact: |t| (-t).exp(),
        },
        Scalar {
            name: "A2",
            f: |_, y| -0.5 * y * y * y,
            y0: 1.0,
            tf: 20.0,
            exact: |t| 1.0 / (1.0 + t).sqrt(),
        },
        Scalar {
            name: "A3",
            f: |t, y| y * t.cos(),
            y0: 1.0,
            tf: 20.0,
            exact: |t| t.sin().exp(),
        },
        Scalar {
            name: "A4",
            f: |_, y| 0.25 * y * (1.0 - y / 20.0),
            y0: 1.0,
            tf: 20.0,
            exact: |t| 20.0 / (1.0 + 19.0 * (-0.25 * t).exp()),
        },
    ];
    for p in &problems {
        check_problem(p, &TOLS, 20.0);
    }
}

/// DETEST E1: y'' + y'/(t+1) + (1 − 1/(4(t+1)²)) y = 0, Bessel's equation of order 1/2 in
/// x = t + 1, so y = J_{1/2}(t + 1) = sqrt(2/(π(t+1))) sin(t + 1).
struct E1;

impl Problem<2> for E1 {
    fn name(&self) -> &'static str {
        "E1"
    }
    fn tf(&self) -> f64 {
        20.0
    }
    fn y0(&self) -> [f64; 2] {
        self.exact(0.0).unwrap_or([0.0; 2])
    }
    fn rhs(&self, t: f64, y: &[f64; 2], dy: &mut [f64; 2]) {
        let x = t + 1.0;
        dy[0] = y[1];
        dy[1] = -(y[1] / x + (1.0 - 0.25 / (x * x)) * y[0]);
    }
    fn exact(&self, t: f64) -> Option<[f64; 2]> {
        let x = t + 1.0;
        let c = (2.0 / std::f64::consts::PI).sqrt();
        let j = c * x.sin() / x.sqrt();
        let dj = c * (x.cos() / x.sqrt() - 0.5 * x.sin() / (x * x.sqrt()));
        Some([j, dj])
    }
}

#[test]
fn detest_e1_bessel_global_error_is_a_small_multiple_of_the_tolerance() {
    check_problem(&E1, &TOLS, 20.0);
}

#[test]
fn dense_derivative_matches_the_right_hand_side_of_the_exact_solution() {
    // eval_derivative is the derivative of a 4th-order interpolant: its error is of the size
    // of the local error divided by h — at tol 1e-10 on the harmonic oscillator, ~1e-8.
    let sol = solve(
        &Harmonic::default(),
        &Options::default().rtol(1e-10).atol(1e-10),
    )
    .unwrap();
    for k in 0..=200 {
        let t = 10.0 * k as f64 / 200.0;
        let d = sol.eval_derivative(t);
        assert!(
            (d[0] + t.sin()).abs() < 1e-7 && (d[1] + t.cos()).abs() < 1e-7,
            "t = {t}: {d:?}"
        );
    }
}

#[test]
fn dense_output_at_the_final_point_is_the_final_state() {
    // ode_solvers' dense mode gets the last point wrong; here eval(tf) is the final step's
    // result bit for bit, and just before tf it agrees to interpolation accuracy.
    let p = Harmonic::new(Some(7.3)).unwrap();
    let sol = solve(&p, &Options::default().rtol(1e-9).atol(1e-9)).unwrap();
    let (tf, y_last) = sol.last();
    assert_eq!(tf.to_bits(), 7.3f64.to_bits());
    let y = sol.eval(tf);
    assert_eq!(y.map(f64::to_bits), y_last.map(f64::to_bits));
    let y_before = sol.eval(tf - 1e-9);
    // Moving 1e-9 back changes y by ~|y'|·1e-9 ≤ 1e-9; interpolation error ≤ ~1e-9.
    assert!((y_before[0] - y_last[0]).abs() < 3e-9 && (y_before[1] - y_last[1]).abs() < 3e-9);
    // Every step end is reproduced exactly by the dense output.
    for (t, y) in sol.times().iter().zip(sol.states()) {
        assert_eq!(
            sol.eval(*t).map(f64::to_bits),
            y.map(f64::to_bits),
            "t = {t}"
        );
    }
}

#[test]
fn backward_integration_follows_the_exact_solution() {
    // y' = −y³/2 backwards from t = 20 to 0 (A2 reversed): y(0) = 1 from y(20) = 1/sqrt(21).
    let f = |_t: f64, y: &[f64; 1], dy: &mut [f64; 1]| dy[0] = -0.5 * y[0] * y[0] * y[0];
    let sol = integrate(
        f,
        20.0,
        &[1.0 / 21f64.sqrt()],
        0.0,
        &Options::default().rtol(1e-10).atol(1e-10),
    )
    .unwrap();
    let (t, y) = sol.last();
    assert!(t.abs() < 1e-300);
    // Backwards the problem is expanding (error grows like y³ ~ 1/(1+t)^{3/2}·…): allow 100·tol.
    assert!((y[0] - 1.0).abs() < 1e-8, "y(0) = {}", y[0]);
    for k in 0..=40 {
        let t = 0.5 * k as f64;
        assert!(
            (sol.eval(t)[0] - 1.0 / (1.0 + t).sqrt()).abs() < 1e-8,
            "t = {t}"
        );
    }
    assert!(sol.times().windows(2).all(|w| w[1] < w[0]));
}
