//! Helpers shared by the integration tests.
#![allow(dead_code)]

/// Scaled global error, diffsol-style: max over the given points of the RMS over components
/// of `|y − exact| / (atol + rtol·|exact|)`. A value of 1 means "error equal to the tolerance".
pub fn scaled_error<const N: usize>(
    points: &[(f64, [f64; N])],
    exact: impl Fn(f64) -> [f64; N],
    rtol: f64,
    atol: f64,
) -> f64 {
    points
        .iter()
        .map(|(t, y)| {
            let e = exact(*t);
            let s: f64 = (0..N)
                .map(|i| ((y[i] - e[i]) / (atol + rtol * e[i].abs())).powi(2))
                .sum();
            (s / N as f64).sqrt()
        })
        .fold(0.0, f64::max)
}
