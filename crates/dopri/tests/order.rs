//! Order of convergence with a fixed step size: the global error of a 5th-order method
//! falls by 2⁵ = 32 when h halves.
//!
//! The error is C h⁵ (1 + O(h)); with the step sizes below (h ≤ 0.1 on problems of unit
//! time scale) the O(h) correction changes the ratio by a few per cent, and rounding
//! (~1e-16 per step × ≤ 10³ steps) stays far below the smallest error (~1e-12). The band
//! [28, 36] is 32 ± 12 %: a 4th-order result (ratio 16), or a wrong weight, fails it.

use dopri::Options;
use dopri::problems::{Harmonic, Kepler, Problem, solve};

fn final_error<const N: usize, P: Problem<N>>(p: &P, steps: usize) -> f64 {
    let h = (p.tf() - p.t0()) / steps as f64;
    let sol = solve(p, &Options::default().fixed_step(h).dense(false)).unwrap();
    assert_eq!(
        sol.stats().naccept,
        steps,
        "fixed step mode takes exactly the requested steps"
    );
    assert_eq!(sol.stats().nreject, 0);
    let (t, y) = sol.last();
    let e = p.exact(t).unwrap();
    (0..N).map(|i| (y[i] - e[i]).abs()).fold(0.0, f64::max)
}

fn check_order<const N: usize, P: Problem<N>>(p: &P, steps: &[usize]) {
    let errs: Vec<f64> = steps.iter().map(|&n| final_error(p, n)).collect();
    for (w, n) in errs.windows(2).zip(steps) {
        let ratio = w[0] / w[1];
        println!(
            "{}: {n} → {} steps, error {:.3e} → {:.3e}, ratio {ratio:.2}",
            p.name(),
            2 * n,
            w[0],
            w[1]
        );
        assert!(
            (28.0..=36.0).contains(&ratio),
            "{}: error ratio {ratio} for h halved ({errs:?})",
            p.name()
        );
    }
}

#[test]
fn fixed_step_global_error_falls_by_32_when_h_halves_harmonic() {
    // tf = 10: h = 0.1 … 0.0125.
    check_order(&Harmonic::new(Some(10.0)).unwrap(), &[100, 200, 400, 800]);
}

#[test]
fn fixed_step_global_error_falls_by_32_when_h_halves_kepler() {
    // e = 0.1, one orbit (2π): h ≈ 0.05 … 0.012.
    check_order(
        &Kepler::new(Some(0.1), Some(std::f64::consts::TAU)).unwrap(),
        &[128, 256, 512],
    );
}
