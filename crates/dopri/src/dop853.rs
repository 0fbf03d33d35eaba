//! Hairer's DOP853: the explicit Runge–Kutta pair of order 8(5,3) of Dormand and Prince with
//! Hairer's step-size control, in `dop853.f`'s operations and order (Hairer, Nørsett & Wanner,
//! *Solving Ordinary Differential Equations I*, 2nd ed., Sec. II.10; the coefficients in
//! [`crate::tableau853`]).
//!
//! Per step: twelve stages (the first is the previous step's last evaluation, FSAL), the
//! 8th-order solution, an error estimate that blends a 5th- and a 3rd-order estimator
//! (`err = |h| Σ(e5/sk)² / sqrt(n (Σ(e5/sk)² + 0.01 Σ(e3/sk)²))`), the step-size factor
//! `err^{1/8 − 0.2β} / facold^β`. At tight tolerances it needs far fewer evaluations than
//! DOPRI5 (the error falls as h⁸): on the compass gait's step at rtol = atol = 2e-11 it took
//! 687 evaluations with DOPRI5, fewer than half of that here (`walk`'s tests and benchmark).
//!
//! Events are located as [`crate::integrate_with_events`] locates them, by Brent's method,
//! on the step's 7th-order continuous extension (Hairer's `CONTD8`). That extension costs
//! three further evaluations, so it is built only for a step in which an event function
//! changes sign: a run whose events fire once pays for one extension, not one per step.
//!
//! Output is at the steps, or with [`Output::Refine`]`(k)` also at k − 1 equally spaced
//! points inside each step, from the extension (then built in every step). What this driver
//! does not do (an option asking for it is an [`Error::InvalidOptions`]): store dense output
//! for [`Solution::eval`](crate::Solution::eval), output at chosen times ([`Output::Times`]
//! with times), fixed steps, step logs, other arithmetics than `dop853.f`'s, and Hairer's
//! stiffness test.
#![allow(
    clippy::float_cmp,
    reason = "exact comparisons are intended: they mirror Hairer's code (h == 0, te == x)"
)]

use crate::attempt::{bound_next, check_attempt};
use crate::events::{brent, crossing};
use crate::hinit::hinit;
use crate::tableau853::*;
use crate::tol::{resolve, with_sk};
use crate::{
    Arithmetic, Error, Event, EventHit, Ode45Stats, Options, Output, Solution, State, Stats,
    Stiffness,
};

/// `out = y + h·(a₁ k_{j₁} + a₂ k_{j₂} + …)`, summed left to right as `dop853.f` writes it.
#[inline(always)]
fn stage<S: State>(out: &mut S, y: &S, h: f64, terms: &[(f64, usize)], k: &[S; 16]) {
    let n = y.len();
    let ys = &y.as_slice()[..n];
    let o = &mut out.as_mut_slice()[..n];
    for i in 0..n {
        let mut acc = terms[0].0 * k[terms[0].1 - 1].as_slice()[i];
        for &(a, j) in &terms[1..] {
            acc += a * k[j - 1].as_slice()[i];
        }
        o[i] = ys[i] + h * acc;
    }
}

/// The rows of the stages 3–12 (stage 2 is `y + (h a21) k1`, as the Fortran multiplies).
const ROWS: [&[(f64, usize)]; 10] = [
    &[(A3_1, 1), (A3_2, 2)],
    &[(A4_1, 1), (A4_3, 3)],
    &[(A5_1, 1), (A5_3, 3), (A5_4, 4)],
    &[(A6_1, 1), (A6_4, 4), (A6_5, 5)],
    &[(A7_1, 1), (A7_4, 4), (A7_5, 5), (A7_6, 6)],
    &[(A8_1, 1), (A8_4, 4), (A8_5, 5), (A8_6, 6), (A8_7, 7)],
    &[
        (A9_1, 1),
        (A9_4, 4),
        (A9_5, 5),
        (A9_6, 6),
        (A9_7, 7),
        (A9_8, 8),
    ],
    &[
        (A10_1, 1),
        (A10_4, 4),
        (A10_5, 5),
        (A10_6, 6),
        (A10_7, 7),
        (A10_8, 8),
        (A10_9, 9),
    ],
    &[
        (A11_1, 1),
        (A11_4, 4),
        (A11_5, 5),
        (A11_6, 6),
        (A11_7, 7),
        (A11_8, 8),
        (A11_9, 9),
        (A11_10, 10),
    ],
    &[
        (A12_1, 1),
        (A12_4, 4),
        (A12_5, 5),
        (A12_6, 6),
        (A12_7, 7),
        (A12_8, 8),
        (A12_9, 9),
        (A12_10, 10),
        (A12_11, 11),
    ],
];

/// Nodes of the stages 3–12.
const NODES: [f64; 10] = [C3, C4, C5, C6, C7, C8, C9, C10, C11, 1.0];

/// The 8th-order weights.
const WEIGHTS: Terms<8> = [
    (B1, 1),
    (B6, 6),
    (B7, 7),
    (B8, 8),
    (B9, 9),
    (B10, 10),
    (B11, 11),
    (B12, 12),
];

/// The 5th-order error estimator.
const ER: Terms<8> = [
    (ER1, 1),
    (ER6, 6),
    (ER7, 7),
    (ER8, 8),
    (ER9, 9),
    (ER10, 10),
    (ER11, 11),
    (ER12, 12),
];

/// The dense output's three extra stages 14–16 (stage 13 is f at the new point).
const EXTRA: [(f64, &[(f64, usize)]); 3] = [
    (
        C14,
        &[
            (A14_1, 1),
            (A14_7, 7),
            (A14_8, 8),
            (A14_9, 9),
            (A14_10, 10),
            (A14_11, 11),
            (A14_12, 12),
            (A14_13, 13),
        ],
    ),
    (
        C15,
        &[
            (A15_1, 1),
            (A15_6, 6),
            (A15_7, 7),
            (A15_8, 8),
            (A15_11, 11),
            (A15_12, 12),
            (A15_13, 13),
            (A15_14, 14),
        ],
    ),
    (
        C16,
        &[
            (A16_1, 1),
            (A16_6, 6),
            (A16_7, 7),
            (A16_8, 8),
            (A16_9, 9),
            (A16_13, 13),
            (A16_14, 14),
            (A16_15, 15),
        ],
    ),
];

/// Coefficients a_j of stages j: `(a_j, j)`.
type Terms<const M: usize> = [(f64, usize); M];

/// Rows 4–7 of the interpolant: the part from stages 1–12, then the part from 13–16.
const DENSE: [(Terms<8>, Terms<4>); 4] = [
    (
        [
            (D4_1, 1),
            (D4_6, 6),
            (D4_7, 7),
            (D4_8, 8),
            (D4_9, 9),
            (D4_10, 10),
            (D4_11, 11),
            (D4_12, 12),
        ],
        [(D4_13, 13), (D4_14, 14), (D4_15, 15), (D4_16, 16)],
    ),
    (
        [
            (D5_1, 1),
            (D5_6, 6),
            (D5_7, 7),
            (D5_8, 8),
            (D5_9, 9),
            (D5_10, 10),
            (D5_11, 11),
            (D5_12, 12),
        ],
        [(D5_13, 13), (D5_14, 14), (D5_15, 15), (D5_16, 16)],
    ),
    (
        [
            (D6_1, 1),
            (D6_6, 6),
            (D6_7, 7),
            (D6_8, 8),
            (D6_9, 9),
            (D6_10, 10),
            (D6_11, 11),
            (D6_12, 12),
        ],
        [(D6_13, 13), (D6_14, 14), (D6_15, 15), (D6_16, 16)],
    ),
    (
        [
            (D7_1, 1),
            (D7_6, 6),
            (D7_7, 7),
            (D7_8, 8),
            (D7_9, 9),
            (D7_10, 10),
            (D7_11, 11),
            (D7_12, 12),
        ],
        [(D7_13, 13), (D7_14, 14), (D7_15, 15), (D7_16, 16)],
    ),
];

/// `Σ a_j k_j[i]` left to right.
#[inline(always)]
fn sum<S: State>(terms: &[(f64, usize)], k: &[S; 16], i: usize) -> f64 {
    let mut acc = terms[0].0 * k[terms[0].1 - 1].as_slice()[i];
    for &(a, j) in &terms[1..] {
        acc += a * k[j - 1].as_slice()[i];
    }
    acc
}

/// One step's continuous extension (`CONTD8`): eight coefficient vectors, flat.
struct Contd8 {
    coef: Vec<f64>,
    xold: f64,
    h: f64,
    n: usize,
}

impl Contd8 {
    /// The extension of the step of size `h` from `(xold, y)` to `y_new`; `k[0..13]` hold
    /// the stages 1–13 (13: f at the new point). Makes the three further evaluations.
    fn build<S: State, F: FnMut(f64, &S, &mut S)>(
        f: &mut F,
        k: &mut [S; 16],
        tmp: &mut S,
        y: &S,
        y_new: &S,
        xold: f64,
        h: f64,
    ) -> Contd8 {
        let n = y.len();
        for (s, (c, row)) in EXTRA.iter().enumerate() {
            stage(tmp, y, h, row, k);
            f(xold + c * h, tmp, &mut k[13 + s]);
        }
        let mut coef = vec![0.0; 8 * n];
        let (ys, yn) = (y.as_slice(), y_new.as_slice());
        for i in 0..n {
            let ydiff = yn[i] - ys[i];
            let bspl = h * k[0].as_slice()[i] - ydiff;
            coef[i] = ys[i];
            coef[n + i] = ydiff;
            coef[2 * n + i] = bspl;
            coef[3 * n + i] = ydiff - h * k[12].as_slice()[i] - bspl;
            for (r, (first, last)) in DENSE.iter().enumerate() {
                let part = sum(first, k, i);
                coef[(4 + r) * n + i] = h * (part + sum(last, k, i));
            }
        }
        Contd8 { coef, xold, h, n }
    }

    /// The extension at `t` (Hairer's `CONTD8`).
    fn eval(&self, t: f64, out: &mut [f64]) {
        let (n, c) = (self.n, &self.coef);
        let s = (t - self.xold) / self.h;
        let s1 = 1.0 - s;
        for i in 0..n {
            let conf1 = c[4 * n + i] + s * (c[5 * n + i] + s1 * (c[6 * n + i] + s * c[7 * n + i]));
            out[i] = c[i] + s * (c[n + i] + s1 * (c[2 * n + i] + s * (c[3 * n + i] + s1 * conf1)));
        }
    }
}

/// Options with `dop853.f`'s defaults: safety 0.9, β = 0, step ratio in [0.333, 6], no
/// dense store, no stiffness test (the rest as [`Options::default`]). Set tolerances and the
/// initial step on it as usual.
pub(crate) fn defaults() -> Options {
    Options::default()
        .beta(0.0)
        .fac_min(0.333)
        .fac_max(6.0)
        .dense(false)
        .stiffness(Stiffness::Ignore)
}

fn unsupported(opts: &Options) -> Result<(), Error> {
    let bad = |m: &str| Err(Error::InvalidOptions(format!("dop853: {m}")));
    if opts.dense {
        return bad(
            "no dense output is stored (Options::dense(false)); events are located on each step's own extension",
        );
    }
    match &opts.output {
        Output::Times(t) if !t.is_empty() => {
            return bad("no output at chosen times (Output::Steps or Output::Times(vec![]))");
        }
        _ => {}
    }
    if opts.fixed_step.is_some() {
        return bad("no fixed-step mode");
    }
    if opts.record_steps {
        return bad("no step log");
    }
    if opts.arithmetic != Arithmetic::Hairer {
        return bad("one arithmetic only, dop853.f's (Arithmetic::Hairer)");
    }
    if opts.stiffness != Stiffness::Ignore && opts.nstiff > 0 {
        return bad("no stiffness test (Options::stiffness(Stiffness::Ignore))");
    }
    Ok(())
}

/// Integrates `y' = f(t, y)`, `y(t0) = y0`, from `t0` to `tf` (either direction) with
/// Hairer's DOP853 (the crate README's "DOP853" section), locating the zeros of `events` on
/// the steps' continuous extensions; a terminal event ends the solution exactly at its zero.
///
/// Start the options from [`Options::dop853`] for `dop853.f`'s defaults. Counts: [`Stats`]
/// as `dop853.f` counts them (`nfev = 11·nstep + naccept + 2`), [`Solution::f_calls`] the
/// calls made: three more per step that built an extension (for an event or for
/// [`Output::Refine`]).
///
/// ```
/// use dopri::{dop853_with_events, Options};
/// // y'' = −y, one period: back to the start to far below the tolerance.
/// let sol = dop853_with_events(|_t, y: &[f64; 2], dy: &mut [f64; 2]| { dy[0] = y[1]; dy[1] = -y[0]; },
///     0.0, &[1.0, 0.0], std::f64::consts::TAU, &Options::dop853().rtol(1e-12).atol(1e-12), &mut [])?;
/// assert!((sol.last().1[0] - 1.0).abs() < 1e-10);
/// # Ok::<(), dopri::Error>(())
/// ```
pub fn dop853_with_events<S: State, F: FnMut(f64, &S, &mut S)>(
    mut f: F,
    t0: f64,
    y0: &S,
    tf: f64,
    opts: &Options,
    events: &mut [Event<'_, S>],
) -> Result<Solution<S>, Error> {
    let n = y0.len();
    opts.validate(t0, tf, n)?;
    unsupported(opts)?;
    if !y0.as_slice().iter().all(|v| v.is_finite()) {
        return Err(Error::NonFinite { t: t0 });
    }
    let tol = resolve(&opts.atol, &opts.rtol, n);
    let posneg = if tf > t0 { 1.0 } else { -1.0 };
    let hmax = opts.max_step.unwrap_or(tf - t0).abs();
    let expo1 = 1.0 / 8.0 - opts.beta * 0.2;
    let (facc1, facc2) = (1.0 / opts.fac_min, 1.0 / opts.fac_max);
    let (safe, beta) = (opts.safety, opts.beta);
    let mut facold: f64 = 1.0e-4;

    let mut k: [S; 16] = std::array::from_fn(|_| y0.zeros_like());
    let mut y = y0.clone();
    let mut y1 = y0.zeros_like();
    let mut ynew = y0.zeros_like();
    let mut bsum = y0.zeros_like();
    let mut x = t0;
    let mut stats = Stats::default();
    f(x, &y, &mut k[0]);
    let mut f_calls = 1usize;
    if !k[0].as_slice().iter().all(|v| v.is_finite()) {
        return Err(Error::NonFinite { t: t0 });
    }
    let mut h = match opts.h0 {
        Some(h0) => h0.abs() * posneg,
        None => {
            f_calls += 1;
            let (k0, rest) = k.split_at_mut(1);
            hinit(
                &mut f,
                x,
                &y,
                posneg,
                &k0[0],
                &mut rest[0],
                &mut y1,
                hmax,
                &tol,
                8.0,
            )
        }
    };
    // dop853.f: NFCN = NFCN + 2 here, whether or not HINIT was called.
    stats.nfev += 2;

    let keep = matches!(opts.output, Output::Steps | Output::Refine(_));
    let refine = match opts.output {
        Output::Refine(k) => k.max(1),
        _ => 1,
    };
    let (mut times, mut states) = (Vec::new(), Vec::new());
    if keep {
        times.push(t0);
        states.push(y0.clone());
    }
    let mut g_old: Vec<f64> = events.iter_mut().map(|e| (e.g)(t0, y0)).collect();
    let mut g_new = vec![0.0; events.len()];
    let mut hits: Vec<EventHit<S>> = Vec::new();
    let mut terminal = None;
    let mut reject = false;
    let mut last = false;
    let mut nonfinite = false;
    let t_end;

    loop {
        if let Some(to_end) = check_attempt(&stats, opts, x, h, tf, posneg, nonfinite)? {
            h = to_end;
            last = true;
        }
        stats.nstep += 1;

        // Stages 2–12.
        {
            let (ys, k1) = (y.as_slice(), k[0].as_slice());
            let o = y1.as_mut_slice();
            let ha = h * A2_1;
            for i in 0..n {
                o[i] = ys[i] + ha * k1[i];
            }
        }
        f(x + C2 * h, &y1, &mut k[1]);
        for (s, (row, c)) in ROWS.iter().zip(NODES).enumerate() {
            stage(&mut y1, &y, h, row, &k);
            let xs = if s == 9 { x + h } else { x + c * h };
            f(xs, &y1, &mut k[2 + s]);
        }
        stats.nfev += 11;
        f_calls += 11;
        let xph = x + h;

        // The 8th-order solution and the error estimate.
        let mut err: f64 = 0.0;
        let mut err2: f64 = 0.0;
        {
            let ys = y.as_slice();
            let (bs, yn) = (bsum.as_mut_slice(), ynew.as_mut_slice());
            for i in 0..n {
                bs[i] = sum(&WEIGHTS, &k, i);
                yn[i] = ys[i] + h * bs[i];
            }
            with_sk!(&tol, n, |sk| for i in 0..n {
                let sk = sk(i, ys[i].abs().max(yn[i].abs()));
                let e3 = bs[i]
                    - BHH1 * k[0].as_slice()[i]
                    - BHH2 * k[8].as_slice()[i]
                    - BHH3 * k[11].as_slice()[i];
                err2 += (e3 / sk) * (e3 / sk);
                let e5 = sum(&ER, &k, i);
                err += (e5 / sk) * (e5 / sk);
            });
        }
        let mut deno = err + 0.01 * err2;
        if deno <= 0.0 {
            deno = 1.0;
        }
        err = h.abs() * err * (1.0 / (n as f64 * deno)).sqrt();
        nonfinite = !err.is_finite();
        let fac11 = err.powf(expo1);
        let fac = fac11 / facold.powf(beta);
        let fac = facc2.max(facc1.min(fac / safe));
        let mut hnew = h / fac;

        if err.is_nan() || err > 1.0 {
            hnew = h / facc1.min(fac11 / safe);
            reject = true;
            if stats.naccept >= 1 {
                stats.nreject += 1;
            }
            last = false;
            h = hnew;
            continue;
        }

        facold = err.max(1.0e-4);
        stats.naccept += 1;
        f(xph, &ynew, &mut k[12]);
        stats.nfev += 1;
        f_calls += 1;
        let xold = x;
        let x_new = if last { tf } else { xph };

        // Events on this step, and refined output: the extension only if an event changed
        // sign or interior output points are asked for.
        let mut stop: Option<(f64, S)> = None;
        let mut crossed = Vec::new();
        for (j, ev) in events.iter_mut().enumerate() {
            g_new[j] = (ev.g)(x_new, &ynew);
            if let Some(dir) = crossing(g_old[j], g_new[j], ev.direction) {
                crossed.push((j, dir));
            }
        }
        let ext = (!crossed.is_empty() || refine > 1).then(|| {
            f_calls += 3;
            Contd8::build(&mut f, &mut k, &mut y1, &y, &ynew, xold, h)
        });
        if let Some(ext) = &ext {
            let mut found = Vec::new();
            for (j, dir) in crossed {
                let g = &mut events[j].g;
                let tmp = &mut y1;
                let tol_t = 0.5e-12 * xold.abs().max(x_new.abs());
                let te = brent(
                    |t| {
                        ext.eval(t, tmp.as_mut_slice());
                        g(t, tmp)
                    },
                    xold,
                    x_new,
                    g_old[j],
                    g_new[j],
                    tol_t,
                );
                found.push((te, j, dir));
            }
            found.sort_by(|a, b| ((a.0 - b.0) * posneg).total_cmp(&0.0));
            for (te, j, dir) in found {
                let ye = if te == x_new {
                    ynew.clone()
                } else {
                    let mut ye = y.zeros_like();
                    ext.eval(te, ye.as_mut_slice());
                    ye
                };
                let is_terminal = events[j].terminal;
                hits.push(EventHit {
                    index: j,
                    t: te,
                    y: ye.clone(),
                    direction: dir,
                    terminal: is_terminal,
                });
                if is_terminal {
                    terminal = Some(hits.len() - 1);
                    stop = Some((te, ye));
                    break;
                }
            }
            // ode45's Refine: k − 1 equally spaced interior points, up to a terminal event.
            let t_stop = stop.as_ref().map_or(x_new, |(te, _)| *te);
            for j in 1..refine {
                let t = xold + h * (j as f64 / refine as f64);
                if (t - t_stop) * posneg >= 0.0 {
                    break;
                }
                let mut yo = y.zeros_like();
                ext.eval(t, yo.as_mut_slice());
                times.push(t);
                states.push(yo);
            }
        }
        std::mem::swap(&mut g_old, &mut g_new);

        // FSAL: the new point's derivative is the next step's first stage.
        k.swap(0, 12);
        std::mem::swap(&mut y, &mut ynew);
        x = x_new;
        if let Some((te, ye)) = stop {
            if keep {
                times.push(te);
                states.push(ye.clone());
            }
            y = ye;
            t_end = te;
            h = hnew;
            break;
        }
        if keep {
            times.push(x);
            states.push(y.clone());
        }
        if last {
            h = hnew;
            t_end = x;
            break;
        }
        h = bound_next(hnew, h, hmax, posneg, reject);
        reject = false;
    }

    Ok(Solution {
        t0,
        y0: y0.clone(),
        t_end,
        y_end: y,
        times,
        states,
        dense: None,
        stats,
        ode45_stats: Ode45Stats {
            nsteps: stats.naccept,
            nfailed: stats.nstep - stats.naccept,
            nfevals: f_calls,
        },
        f_calls,
        events: hits,
        terminal,
        stiff_at: Vec::new(),
        h_next: h,
        steps: Vec::new(),
    })
}
