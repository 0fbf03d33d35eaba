//! Hairer's `HINIT`: the initial step when none is given.

use crate::State;
use crate::tol::Tol;

/// Hairer's `HINIT`: a first step from `‖y0‖`, `‖f0‖` and a difference estimate of `‖y''‖`
/// (one extra evaluation of `f`) for a method of order `iord` (5 for DOPRI5, 8 for DOP853).
/// `f1`, `y1` are scratch.
#[inline(never)]
#[allow(
    clippy::too_many_arguments,
    reason = "HINIT's own argument list (F, N, X, Y, POSNEG, F0, F1, Y1, HMAX, tolerances, IORD)"
)]
pub(crate) fn hinit<S: State, F: FnMut(f64, &S, &mut S)>(
    f: &mut F,
    x: f64,
    y: &S,
    posneg: f64,
    f0: &S,
    f1: &mut S,
    y1: &mut S,
    hmax: f64,
    tol: &Tol,
    iord: f64,
) -> f64 {
    let (ys, f0s) = (y.as_slice(), f0.as_slice());
    let n = ys.len();
    let (mut dnf, mut dny) = (0.0, 0.0);
    for i in 0..n {
        let sk = tol.sk(i, ys[i].abs());
        dnf += (f0s[i] / sk).powi(2);
        dny += (ys[i] / sk).powi(2);
    }
    let mut h = if dnf <= 1e-10 || dny <= 1e-10 {
        1.0e-6
    } else {
        (dny / dnf).sqrt() * 0.01
    };
    h = h.min(hmax);
    h = h.abs() * posneg;
    {
        let y1s = y1.as_mut_slice();
        for i in 0..n {
            y1s[i] = ys[i] + h * f0s[i];
        }
    }
    f(x + h, y1, f1);
    let f1s = f1.as_slice();
    let mut der2: f64 = 0.0;
    for i in 0..n {
        let sk = tol.sk(i, ys[i].abs());
        der2 += ((f1s[i] - f0s[i]) / sk).powi(2);
    }
    der2 = der2.sqrt() / h;
    let der12 = der2.abs().max(dnf.sqrt());
    let h1 = if der12 <= 1e-15 {
        (1.0e-6f64).max(h.abs() * 1.0e-3)
    } else {
        (0.01 / der12).powf(1.0 / iord)
    };
    let h = (100.0 * h.abs()).min(h1).min(hmax);
    if h.is_nan() {
        1.0e-6 * posneg
    } else {
        h.abs() * posneg
    }
}
