//! Fixed-size kernels of the forward-dynamics hot path: sin/cos of N angles at once, and an
//! N × N Cholesky solve. The five-link closed form uses them at N = 5, the general fixed-size
//! route of [`crate::tree`] at its own N (the arithmetic does not depend on N, so N = 5 gives
//! the same bits as before the kernels were generic).
//!
//! Measured with the min of 300 batches (release, this machine): nalgebra's general
//! `Cholesky` takes ~185 ns at this size (column views, generic loops), more than the whole
//! budget of one forward-dynamics evaluation; written out on arrays it takes ~40 ns. libm's
//! sin/cos take ~9 ns per angle, ~45 ns for five: the kernel below evaluates the five
//! angles in lock-step (branch-free, so the compiler vectorizes across them). The tests
//! check both against the library versions.

use std::f64::consts::{FRAC_2_PI, FRAC_PI_2};

use crate::{Matrix5, Vector5};

/// Beyond this |x| the three-part reduction below loses accuracy; libm takes over.
const REDUCTION_LIMIT: f64 = 1.0e5;

/// π/2 in three parts, P1 + P2 + P3 = π/2 to ~1e-33 (Cody–Waite reduction): P1 keeps the top
/// 33 bits of fl(π/2), so k·P1 is exact for |k| < 2^20; P2 = fl(π/2) − P1 is exactly its low
/// 20 bits; P3 = π/2 − fl(π/2), which is what f64 gives for cos(fl(π/2)) (cos(π/2 − δ) = δ).
const P1: f64 = f64::from_bits(FRAC_PI_2.to_bits() & !((1u64 << 20) - 1));
const P2: f64 = FRAC_PI_2 - P1;
const P3: f64 = 6.123_233_995_736_766e-17;

/// 1.5·2^52: adding and subtracting it rounds |v| < 2^51 to the nearest integer, and leaves
/// that integer mod 4 in the low mantissa bits (also for negative integers).
const ROUNDING_SHIFT: f64 = 6_755_399_441_055_744.0;

/// 1/n! as f64.
const fn inv_factorial(n: usize) -> f64 {
    let mut f = 1.0;
    let mut i = 2;
    while i <= n {
        f *= i as f64;
        i += 1;
    }
    1.0 / f
}

/// Taylor coefficients (−1)^n / (2n + offset)!, n = 0..8: offset 1 for sin r / r, 0 for cos r.
/// On |r| ≤ π/4 the first omitted terms are (π/4)^19/19! ≈ 8e-20 and (π/4)^18/18! ≈ 2e-18,
/// below half an ulp of the results.
const fn taylor(offset: usize) -> [f64; 9] {
    let mut c = [0.0; 9];
    let mut n = 0;
    while n < 9 {
        let sign = if n % 2 == 0 { 1.0 } else { -1.0 };
        c[n] = sign * inv_factorial(2 * n + offset);
        n += 1;
    }
    c
}
const SIN: [f64; 9] = taylor(1);
const COS: [f64; 9] = taylor(0);

/// c₀ + c₁ z + … + c₈ z⁸ by Estrin's scheme: pairs (c_{2j} + c_{2j+1} z), then pairs of pairs
/// with z², then z⁴. Its longest chain of dependent operations is six multiplications and
/// additions, against Horner's sixteen: the angles of a small robot (one or two, which fill
/// no vector unit) are evaluated in a third of Horner's latency. All terms have the sign
/// pattern of the series and |z| ≤ (π/4)², so the sum stays within 2 ulps as Horner's.
#[inline(always)]
fn estrin(c: &[f64; 9], z: f64) -> f64 {
    let z2 = z * z;
    let z4 = z2 * z2;
    let a0 = c[0] + c[1] * z;
    let a1 = c[2] + c[3] * z;
    let a2 = c[4] + c[5] * z;
    let a3 = c[6] + c[7] * z;
    let b0 = a0 + a1 * z2;
    let b1 = a2 + a3 * z2;
    b0 + (b1 + c[8] * z4) * z4
}

/// (sin θ_i, cos θ_i) for the five angles: [`sin_cos`] at N = 5.
#[inline]
pub fn sin_cos5(q: &[f64; 5]) -> ([f64; 5], [f64; 5]) {
    sin_cos(q)
}

/// (sin θ_i, cos θ_i) for N angles in lock-step, within 4e-16 of libm for |θ_i| ≤ 1e5 (libm
/// beyond that, and for NaN or ∞: then for all N).
#[inline(always)]
pub fn sin_cos<const N: usize>(q: &[f64; N]) -> ([f64; N], [f64; N]) {
    if !q.iter().all(|x| x.abs() <= REDUCTION_LIMIT) {
        let mut s = [0.0; N];
        let mut c = [0.0; N];
        for i in 0..N {
            (s[i], c[i]) = q[i].sin_cos();
        }
        return (s, c);
    }
    let shifted: [f64; N] = std::array::from_fn(|i| q[i] * FRAC_2_PI + ROUNDING_SHIFT);
    // x − k P1 and − k P2 are exact (k P1, k P2 exact, Sterbenz); the last step rounds once.
    let r: [f64; N] = std::array::from_fn(|i| {
        let k = shifted[i] - ROUNDING_SHIFT;
        ((q[i] - k * P1) - k * P2) - k * P3
    });
    let z: [f64; N] = std::array::from_fn(|i| r[i] * r[i]);
    let ps: [f64; N] = std::array::from_fn(|i| estrin(&SIN, z[i]));
    let pc: [f64; N] = std::array::from_fn(|i| estrin(&COS, z[i]));
    let mut s = [0.0; N];
    let mut c = [0.0; N];
    for i in 0..N {
        let (sr, cr) = (r[i] * ps[i], pc[i]);
        // quadrant k mod 4: (sin, cos) = (sr, cr), (cr, −sr), (−sr, −cr), (−cr, sr)
        let quadrant = shifted[i].to_bits();
        let (a, b) = if quadrant & 1 == 0 {
            (sr, cr)
        } else {
            (cr, sr)
        };
        let sign_s = if quadrant & 2 == 0 { 1.0 } else { -1.0 };
        let sign_c = if (quadrant + 1) & 2 == 0 { 1.0 } else { -1.0 };
        s[i] = sign_s * a;
        c[i] = sign_c * b;
    }
    (s, c)
}

/// Solves A x = b for symmetric positive definite A by A = L D Lᵀ, reading only the lower
/// triangle of A. `None` when a pivot is not positive (A not numerically positive definite,
/// or NaN).
#[inline]
pub fn cholesky_solve(a: &Matrix5, b: &Vector5) -> Option<Vector5> {
    let lower = std::array::from_fn(|i| std::array::from_fn(|j| a[(i, j)]));
    cholesky_solve_lower(lower, (*b).into()).map(Vector5::from)
}

/// [`cholesky_solve`] on arrays: [`ldlt_solve`] at N = 5.
#[inline]
pub fn cholesky_solve_lower(a: [[f64; 5]; 5], b: [f64; 5]) -> Option<[f64; 5]> {
    ldlt_solve(a, b)
}

/// Solves A x = b for symmetric positive definite N × N A given as arrays: `a[i][j]` for
/// j ≤ i is the lower triangle (the rest is ignored). Square-root-free Cholesky, A = L D Lᵀ
/// with unit lower L: the same operation count as L Lᵀ without the N square roots, which sit
/// on the factorisation's critical path (each pivot waits for the previous one). `None` when
/// a pivot is not positive.
#[inline]
#[allow(clippy::needless_range_loop)] // index loops mirror the textbook algorithm
pub fn ldlt_solve<const N: usize>(mut a: [[f64; N]; N], b: [f64; N]) -> Option<[f64; N]> {
    // After column j: a[i][j] = L_ij (i > j), inv_d[j] = 1/D_jj, ld[i][j] = L_ij D_jj.
    let mut inv_d = [0.0f64; N];
    let mut ld = [[0.0f64; N]; N];
    for j in 0..N {
        let mut p = a[j][j];
        for k in 0..j {
            p -= ld[j][k] * a[j][k];
        }
        if p.is_nan() || p <= 0.0 {
            return None;
        }
        inv_d[j] = 1.0 / p;
        for i in j + 1..N {
            let mut v = a[i][j];
            for k in 0..j {
                v -= ld[i][k] * a[j][k];
            }
            ld[i][j] = v;
            a[i][j] = v * inv_d[j];
        }
    }
    // L y = b (unit diagonal), then D z = y, then Lᵀ x = z.
    let mut y = [0.0f64; N];
    for i in 0..N {
        let mut v = b[i];
        for k in 0..i {
            v -= a[i][k] * y[k];
        }
        y[i] = v;
    }
    let mut x = [0.0f64; N];
    for i in (0..N).rev() {
        let mut v = y[i] * inv_d[i];
        for k in i + 1..N {
            v -= a[k][i] * x[k];
        }
        x[i] = v;
    }
    Some(x)
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn reduction_constants_sum_to_half_pi() {
        // P1 + P2 reproduces fl(π/2) bit for bit; P3 is what f64 says cos(fl(π/2)) is.
        assert_eq!((P1 + P2).to_bits(), FRAC_PI_2.to_bits());
        assert!((P3 - FRAC_PI_2.cos()).abs() < 1e-32);
        assert_eq!(P1.to_bits() & ((1 << 20) - 1), 0);
    }

    proptest! {
        #![proptest_config(ProptestConfig {
            cases: 20_000,
            rng_seed: proptest::test_runner::RngSeed::Fixed(7),
            failure_persistence: None,
            ..ProptestConfig::default()
        })]

        /// Within 4e-16 of libm (itself < 1 ulp): the reduction leaves ~1 ulp of r
        /// (≤ 1.1e-16), Horner ~2 ulps of the result (≤ 2.2e-16 for values ≤ 1); on the
        /// large range the reduction adds |k| · ulp(P3) < 1e-27.
        #[test]
        fn sin_cos5_matches_libm(
            x in prop::array::uniform5(prop_oneof![-10.0f64..10.0, -1e5f64..1e5, -1e-8f64..1e-8])
        ) {
            let (s, c) = sin_cos5(&x);
            for i in 0..5 {
                let (s0, c0) = x[i].sin_cos();
                prop_assert!((s[i] - s0).abs() <= 4e-16 && (c[i] - c0).abs() <= 4e-16,
                    "x = {}: ({}, {}) vs libm ({s0}, {c0})", x[i], s[i], c[i]);
            }
        }
    }

    #[test]
    fn sin_cos5_hands_large_and_non_finite_angles_to_libm() {
        let x = [1e6, -3e7, f64::INFINITY, f64::NAN, 0.5];
        let (s, c) = sin_cos5(&x);
        for i in 0..5 {
            let (s0, c0) = x[i].sin_cos();
            assert_eq!(
                (s[i].to_bits(), c[i].to_bits()),
                (s0.to_bits(), c0.to_bits())
            );
        }
    }

    #[test]
    fn cholesky_solve_matches_nalgebra_and_rejects_indefinite() {
        let a = Matrix5::from_fn(|i, j| 1.0 / (1.0 + i as f64 + j as f64)) + Matrix5::identity();
        let b = Vector5::new(1.0, -2.0, 3.0, 0.5, -1.5);
        let x = cholesky_solve(&a, &b).expect("SPD");
        let x0 = a.cholesky().expect("SPD").solve(&b);
        // Condition number of a is < 10: solutions agree to ~10 ε.
        assert!((x - x0).amax() <= 1e-14 * x0.amax(), "{x} vs {x0}");
        let mut indefinite = a;
        indefinite[(4, 4)] = -1.0;
        assert!(cholesky_solve(&indefinite, &b).is_none());
        assert!(cholesky_solve(&Matrix5::from_element(f64::NAN), &b).is_none());
    }
}
