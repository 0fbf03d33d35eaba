//! Periodic gaits: the step-to-step (Poincaré) map, its fixed point, its Floquet multipliers.
//!
//! The section is the set of post-impact states: P maps the state right after one impact
//! (and swap) to the state right after the next ([`Walker::step`]). A periodic gait (a period-one
//! limit cycle) is a fixed point x* = P(x*), found by Newton's method on r(x) = P(x) − x:
//!
//! ```text
//! x_{k+1} = x_k − (DP(x_k) − I)⁻¹ (P(x_k) − x_k),
//! ```
//!
//! with a backtracking halving of the step when the residual would grow. Its linearisation's
//! eigenvalues, the Floquet multipliers, decide stability: the gait is `stable` iff every
//! |λ| < 1. Because P's image lies on the post-impact surface (codimension one in the 2n-state)
//! one multiplier is 0 up to the Jacobian's error; all 2n are reported.
//!
//! DP is taken by central differences with one Richardson extrapolation, column j from
//! P(x ± δ_j e_j) and P(x ± δ_j/2 e_j): D = (4 D(δ/2) − D(δ))/3, truncation error O(δ⁴).
//! The step is δ_j = ε^{1/3} max(1, |x_j|), ε = max(rtol, atol) of the integration (2.7e-4
//! at the default 2e-11). The integration error enters as (its non-smooth part)/δ ≤ ε/δ = ε^{2/3}
//! at worst. Measured on the compass gait's fixed point along a fixed direction (at 1e-12): a plain
//! central difference is off by ~27 δ² (2.7e-3 at δ = 1e-2, 3e-7 at 1e-4: the heel-strike
//! time gives the map large higher derivatives), the extrapolated one agrees with itself to
//! 1e-11 for every δ from 8e-4 down to 1e-5, i.e. the map's non-smooth part is far below ε;
//! at δ = ε^{1/3} DP is good to ~1e-10, ample for Newton's quadratic phase and for the
//! multipliers. At the default tolerance the multipliers agree with those of a run at 1e-13
//! to 3e-10 (`tests/accuracy.rs`).

use crate::dynamics::Dynamics;
use crate::error::Error;
use crate::step::Walker;
use faer::Mat;
use nalgebra::{DMatrix, DVector};

/// Settings of the fixed-point search.
#[derive(Clone, Debug, PartialEq)]
pub struct CycleOptions {
    /// Stop when max |P(x) − x| ≤ this (default 1e-10).
    pub tolerance: f64,
    /// At most this many Newton iterations (default 30).
    pub max_iterations: usize,
}

impl Default for CycleOptions {
    fn default() -> Self {
        CycleOptions {
            tolerance: 1e-10,
            max_iterations: 30,
        }
    }
}

/// A Floquet multiplier (an eigenvalue of DP), complex.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Multiplier {
    /// Real part.
    pub re: f64,
    /// Imaginary part.
    pub im: f64,
}

impl Multiplier {
    /// |λ|.
    pub fn abs(&self) -> f64 {
        self.re.hypot(self.im)
    }
}

/// A periodic gait ([`find_cycle`]).
#[derive(Clone, Debug, PartialEq)]
pub struct Cycle {
    /// The post-impact state x* (q then q̇, the robot file's coordinate order).
    pub fixed_point: Vec<f64>,
    /// The step period: the duration of the single-support phase from x*, s.
    pub period: f64,
    /// max |P(x*) − x*|.
    pub residual: f64,
    /// Newton iterations made.
    pub iterations: usize,
    /// DP(x*), 2n × 2n (central differences, see the module docs).
    pub jacobian: DMatrix<f64>,
    /// Eigenvalues of DP(x*), by decreasing modulus.
    pub multipliers: Vec<Multiplier>,
    /// Every |λ| < 1.
    pub stable: bool,
}

/// DP(x) by extrapolated central differences (see the module docs for the step), and P(x).
pub fn map_jacobian<D: Dynamics>(
    walker: &Walker<D>,
    x: &[f64],
) -> Result<(DMatrix<f64>, Vec<f64>), Error> {
    let m = x.len();
    let px = walker.step(x)?.post;
    let eps = walker.options.rtol.max(walker.options.atol);
    let mut jac = DMatrix::<f64>::zeros(m, m);
    let mut xp = x.to_vec();
    let mut central = |j: usize, d: f64| -> Result<Vec<f64>, Error> {
        xp[j] = x[j] + d;
        let plus = walker.step(&xp)?.post;
        xp[j] = x[j] - d;
        let minus = walker.step(&xp)?.post;
        xp[j] = x[j];
        Ok(plus
            .iter()
            .zip(&minus)
            .map(|(p, q)| (p - q) / (2.0 * d))
            .collect())
    };
    for j in 0..m {
        let d = eps.cbrt() * x[j].abs().max(1.0);
        let coarse = central(j, d)?;
        let fine = central(j, 0.5 * d)?;
        for i in 0..m {
            jac[(i, j)] = (4.0 * fine[i] - coarse[i]) / 3.0;
        }
    }
    Ok((jac, px))
}

/// Eigenvalues of a square matrix (faer), by decreasing modulus then real part.
pub fn multipliers(jac: &DMatrix<f64>) -> Result<Vec<Multiplier>, Error> {
    let m = Mat::<f64>::from_fn(jac.nrows(), jac.ncols(), |i, j| jac[(i, j)]);
    let ev = m.eigenvalues().map_err(|_| Error::Eigen)?;
    let mut out: Vec<Multiplier> = ev
        .iter()
        .map(|z| Multiplier { re: z.re, im: z.im })
        .collect();
    out.sort_by(|a, b| {
        b.abs()
            .total_cmp(&a.abs())
            .then(b.re.total_cmp(&a.re))
            .then(b.im.total_cmp(&a.im))
    });
    Ok(out)
}

fn max_abs_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

/// The periodic gait near `guess` (a post-impact state), by Newton's method on P(x) − x.
pub fn find_cycle<D: Dynamics>(
    walker: &Walker<D>,
    guess: &[f64],
    options: &CycleOptions,
) -> Result<Cycle, Error> {
    walker.check_state(guess)?;
    let m = guess.len();
    let mut x = guess.to_vec();
    let mut iterations = 0;
    let mut px = walker.step(&x)?.post;
    let mut residual = max_abs_diff(&px, &x);
    while residual > options.tolerance {
        if iterations == options.max_iterations {
            return Err(Error::NoConvergence {
                iterations,
                residual,
            });
        }
        iterations += 1;
        let (jac, _) = map_jacobian(walker, &x)?;
        let a = jac - DMatrix::<f64>::identity(m, m);
        let r = DVector::from_iterator(m, px.iter().zip(&x).map(|(p, xi)| p - xi));
        let dx = a.lu().solve(&(-r)).ok_or(Error::SingularNewton)?;
        // Backtracking: take the full Newton step unless the residual grows (or the step
        // fails), then halve it, at most 10 times.
        let mut lambda = 1.0;
        let mut accepted = None;
        let mut last_err = None;
        for _ in 0..=10 {
            let trial: Vec<f64> = x
                .iter()
                .zip(dx.iter())
                .map(|(a, b)| a + lambda * b)
                .collect();
            match walker.step(&trial) {
                Ok(s) => {
                    let r_new = max_abs_diff(&s.post, &trial);
                    if r_new < residual {
                        accepted = Some((trial, s.post, r_new));
                        break;
                    }
                }
                Err(e) => last_err = Some(e),
            }
            lambda *= 0.5;
        }
        match accepted {
            Some((xn, pn, rn)) => {
                x = xn;
                px = pn;
                residual = rn;
            }
            None => {
                return Err(last_err.unwrap_or(Error::NoConvergence {
                    iterations,
                    residual,
                }));
            }
        }
    }
    let step = walker.step(&x)?;
    let (jacobian, _) = map_jacobian(walker, &x)?;
    let multipliers = multipliers(&jacobian)?;
    let stable = multipliers.iter().all(|z| z.abs() < 1.0);
    Ok(Cycle {
        residual: max_abs_diff(&step.post, &x),
        period: step.duration,
        fixed_point: x,
        iterations,
        jacobian,
        multipliers,
        stable,
    })
}
