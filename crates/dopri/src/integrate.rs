//! The DOPRI5 core: Hairer's `DOPCOR` step loop, `HINIT`, and the per-step output work.
#![allow(
    clippy::float_cmp,
    reason = "exact comparisons are intended: they mirror Hairer's code (step ends, tf == t0, a == c in Brent)"
)]

use std::borrow::Cow;

use crate::events::{brent, crossing};
use crate::solution::{DenseStore, interp};
use crate::tableau::*;
use crate::{
    Arithmetic, Error, Event, EventHit, Options, Output, Solution, State, Stats, StepRecord,
    Stiffness, Tolerance,
};

/// Tolerances resolved for a problem of `n` components: one pair for all, or a pair per
/// component (borrowed when both were given per component, expanded otherwise).
enum Tol<'a> {
    Scalar(f64, f64),
    PerComponent(Cow<'a, [f64]>, Cow<'a, [f64]>),
}

impl Tol<'_> {
    #[inline(always)]
    fn sk(&self, i: usize, y: f64) -> f64 {
        match self {
            Tol::Scalar(a, r) => a + r * y,
            Tol::PerComponent(a, r) => a[i] + r[i] * y,
        }
    }
}

/// Evaluates `$body` with `$sk(i, y) = atol_i + rtol_i·y` bound to a closure specialised to
/// the tolerance's variant, so that per-component loops carry no `match`.
macro_rules! with_sk {
    ($tol:expr, $n:expr, |$sk:ident| $body:expr) => {
        match $tol {
            Tol::Scalar(a, r) => {
                let $sk = |_i: usize, y: f64| a + r * y;
                $body
            }
            Tol::PerComponent(a, r) => {
                let (a, r) = (&a[..$n], &r[..$n]);
                let $sk = |i: usize, y: f64| a[i] + r[i] * y;
                $body
            }
        }
    };
}

fn resolve<'a>(atol: &'a Tolerance, rtol: &'a Tolerance, n: usize) -> Tol<'a> {
    let per_component = |t: &'a Tolerance| match t {
        Tolerance::Scalar(v) => Cow::Owned(vec![*v; n]),
        Tolerance::Vector(v) => Cow::Borrowed(v.as_slice()),
    };
    match (atol, rtol) {
        (Tolerance::Scalar(a), Tolerance::Scalar(r)) => Tol::Scalar(*a, *r),
        _ => Tol::PerComponent(per_component(atol), per_component(rtol)),
    }
}

fn all_finite(v: &[f64]) -> bool {
    v.iter().all(|x| x.is_finite())
}

#[inline(never)]
/// Hairer's `HINIT`: a first step from `‖y0‖`, `‖f0‖` and a difference estimate of `‖y''‖`
/// (one extra evaluation of `f`). `f1`, `y1` are scratch.
#[allow(clippy::too_many_arguments)]
fn hinit<S: State, F: FnMut(f64, &S, &mut S)>(
    f: &mut F,
    x: f64,
    y: &S,
    posneg: f64,
    f0: &S,
    f1: &mut S,
    y1: &mut S,
    hmax: f64,
    tol: &Tol,
) -> f64 {
    const IORD: f64 = 5.0;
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
        (0.01 / der12).powf(1.0 / IORD)
    };
    let h = (100.0 * h.abs()).min(h1).min(hmax);
    if h.is_nan() {
        1.0e-6 * posneg
    } else {
        h.abs() * posneg
    }
}

/// Integrates `y' = f(t, y)`, `y(t0) = y0`, from `t0` to `tf` (either direction) with
/// Hairer's DOPRI5: Dormand–Prince 5(4), FSAL, RMS error norm with
/// `sk_i = atol_i + rtol_i·max(|y_i|, |y_new,i|)`, PI (Lund-stabilised) step control,
/// `HINIT`, the stretch of the last step onto `tf`, and the stiffness test.
///
/// `f(t, y, dy)` writes `y'` into `dy`. Step counts equal those of Hairer's `dopri5.f` for
/// the same problem and parameters; see [`Stats`] for how they are counted.
///
/// ```
/// use dopri::{integrate, Options};
/// // y'' = −y as a first-order system, one period.
/// let sol = integrate(|_t, y: &[f64; 2], dy: &mut [f64; 2]| { dy[0] = y[1]; dy[1] = -y[0]; },
///     0.0, &[1.0, 0.0], std::f64::consts::TAU, &Options::default().rtol(1e-10).atol(1e-10))?;
/// let (_, y) = sol.last();
/// assert!((y[0] - 1.0).abs() < 1e-8);
/// # Ok::<(), dopri::Error>(())
/// ```
pub fn integrate<S: State, F: FnMut(f64, &S, &mut S)>(
    f: F,
    t0: f64,
    y0: &S,
    tf: f64,
    opts: &Options,
) -> Result<Solution<S>, Error> {
    integrate_with_events(f, t0, y0, tf, opts, &mut [])
}

/// [`integrate`] with event functions (see [`Event`]): zeros are located on the dense
/// output, reported in time order in [`Solution::events`]; a terminal event ends the
/// solution exactly at its zero (the final state is the dense value there).
pub fn integrate_with_events<S: State, F: FnMut(f64, &S, &mut S)>(
    f: F,
    t0: f64,
    y0: &S,
    tf: f64,
    opts: &Options,
    events: &mut [Event<'_, S>],
) -> Result<Solution<S>, Error> {
    match opts.arithmetic {
        Arithmetic::Hairer => dopcor::<true, false, S, F>(f, t0, y0, tf, opts, events),
        Arithmetic::Fast => {
            #[cfg(target_arch = "x86_64")]
            if std::arch::is_x86_feature_detected!("fma") {
                // SAFETY: the CPU has FMA (checked just above), the only feature the
                // function is compiled for beyond the target's baseline.
                return unsafe { dopcor_fast_fma(f, t0, y0, tf, opts, events) };
            }
            if cfg!(target_arch = "aarch64") {
                // FMA is part of the aarch64 baseline.
                return dopcor::<false, true, S, F>(f, t0, y0, tf, opts, events);
            }
            dopcor::<false, false, S, F>(f, t0, y0, tf, opts, events)
        }
    }
}

/// [`Arithmetic::Fast`] compiled for CPUs with fused multiply-add, which shortens each stage's
/// wait on the previous one from a multiplication and an addition to one FMA.
///
/// # Safety
/// Call only on a CPU with the `fma` feature.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "fma")]
unsafe fn dopcor_fast_fma<S: State, F: FnMut(f64, &S, &mut S)>(
    f: F,
    t0: f64,
    y0: &S,
    tf: f64,
    opts: &Options,
    events: &mut [Event<'_, S>],
) -> Result<Solution<S>, Error> {
    dopcor::<false, true, S, F>(f, t0, y0, tf, opts, events)
}

/// Hairer's `DOPCOR`. `HAIRER` selects [`Arithmetic::Hairer`] (`dopri5.f`'s operations in
/// its order) or [`Arithmetic::Fast`], `FMA` whether `Fast` fuses its multiply-adds (only in
/// a function compiled with the `fma` feature: elsewhere `mul_add` is a slow library call).
/// Each combination is compiled separately, so the choice costs nothing inside the step loop.
#[inline(always)]
fn dopcor<const HAIRER: bool, const FMA: bool, S: State, F: FnMut(f64, &S, &mut S)>(
    mut f: F,
    t0: f64,
    y0: &S,
    tf: f64,
    opts: &Options,
    events: &mut [Event<'_, S>],
) -> Result<Solution<S>, Error> {
    let n = y0.len();
    opts.validate(t0, tf, n)?;
    if !all_finite(y0.as_slice()) {
        return Err(Error::NonFinite { t: t0 });
    }
    let tol = resolve(&opts.atol, &opts.rtol, n);
    let posneg = if tf > t0 { 1.0 } else { -1.0 };
    let hmax = opts.max_step.unwrap_or(tf - t0).abs();
    let nmax = opts.max_steps;
    let uround = opts.uround;
    let safe = opts.safety;
    let beta = opts.beta;
    let expo1 = 0.2 - beta * 0.75;
    let facc1 = 1.0 / opts.fac_min;
    let facc2 = 1.0 / opts.fac_max;
    let nstiff = if opts.stiffness == Stiffness::Ignore {
        0
    } else {
        opts.nstiff
    };
    let fixed = opts.fixed_step;

    // Work arrays: allocated once, never per step.
    let mut y = y0.clone();
    let mut k1 = y0.zeros_like();
    let mut k2 = y0.zeros_like();
    let mut k3 = y0.zeros_like();
    let mut k4 = y0.zeros_like();
    let mut k5 = y0.zeros_like();
    let mut k6 = y0.zeros_like();
    let mut k7 = y0.zeros_like();
    let mut y1 = y0.zeros_like();
    let mut ysti = y0.zeros_like();
    let tmp = y0.zeros_like();

    let need_con = opts.dense
        || !events.is_empty()
        || matches!(opts.output, Output::Times(_))
        || matches!(opts.output, Output::Refine(k) if k > 1);
    let mut con = if need_con {
        vec![0.0; 5 * n]
    } else {
        Vec::new()
    };

    let mut stats = Stats::default();
    let mut f_calls = 0usize;
    let mut x = t0;
    f(x, &y, &mut k1);
    f_calls += 1;
    if !all_finite(k1.as_slice()) {
        return Err(Error::NonFinite { t: t0 });
    }
    let mut h = match (fixed, opts.h0) {
        (Some(hf), _) => hf.abs() * posneg,
        (None, Some(h0)) => h0.abs() * posneg,
        (None, None) => {
            f_calls += 1;
            hinit(&mut f, x, &y, posneg, &k1, &mut k2, &mut y1, hmax, &tol)
        }
    };
    // Hairer: NFCN = NFCN + 2 here, whether or not HINIT was called.
    stats.nfev += 2;

    // Output set-up.
    let out_times: &[f64] = match &opts.output {
        Output::Times(ts) => ts,
        _ => &[],
    };
    let refine = match opts.output {
        Output::Refine(k) => k.max(1),
        _ => 1,
    };
    let times_mode = matches!(opts.output, Output::Times(_));
    let mut rec = Recorder {
        times: Vec::new(),
        states: Vec::new(),
        out_times,
        next_out: 0,
        times_mode,
        refine,
        dense: opts.dense.then(DenseStore::default),
        g_old: events.iter_mut().map(|e| (e.g)(t0, &y)).collect(),
        g_new: vec![0.0; events.len()],
        hits: Vec::new(),
        step_hits: Vec::new(),
        terminal: None,
        tmp,
        posneg,
        n,
    };
    if times_mode {
        while rec.next_out < out_times.len() && out_times[rec.next_out] == t0 {
            rec.times.push(t0);
            rec.states.push(y.clone());
            rec.next_out += 1;
        }
    } else {
        rec.times.push(t0);
        rec.states.push(y.clone());
    }
    // The common case (output at the steps only) stays in the hot loop; everything else
    // (events, interpolated output, dense storage) is recorded out of line.
    let simple = events.is_empty() && rec.dense.is_none() && !times_mode && refine == 1;

    let mut facold: f64 = 1.0e-4;
    // The log-domain step control of `Arithmetic::Fast`: ln FACOLD, and the part of the
    // exponent that does not depend on the current step, ln(SAFE·n^{EXPO1/2}) + β ln FACOLD
    // (the n from ln err = (ln Σ − ln n)/2).
    const LN_FACOLD_MIN: f64 = -9.210_340_371_976_184; // ln 1e-4
    let inv_n = 1.0 / n as f64;
    let half_ln_inv_n = 0.5 * inv_n.ln();
    let half_expo1 = 0.5 * expo1;
    let ln_safe_n = safe.ln() - expo1 * half_ln_inv_n;
    let mut ln_facold = LN_FACOLD_MIN;
    let mut ln_facold_term = ln_safe_n + beta * ln_facold;
    let mut stiff_countdown = nstiff; // NACCPT mod NSTIFF == 0 when it reaches 0
    let mut reject = false;
    let mut last = false;
    let mut hlamb = 0.0;
    let mut iasti = 0usize;
    let mut nonsti = 0usize;
    let mut stiff_at: Vec<f64> = Vec::new();
    let mut nonfinite = false;
    let t_end;
    let record = opts.record_steps;
    let mut steps: Vec<StepRecord> = Vec::new();
    // Pushes this step's record (only with `record_steps`).
    macro_rules! record_step {
        ($t:expr, $h:expr, $err:expr, $accepted:expr, $h_next:expr, $h_lambda:expr) => {
            if record {
                steps.push(StepRecord {
                    t: $t,
                    h: $h,
                    err: $err,
                    accepted: $accepted,
                    h_new: $h_next,
                    h_lambda: $h_lambda,
                });
            }
        };
    }

    loop {
        if stats.nstep > nmax {
            return Err(Error::TooManySteps { t: x, max: nmax });
        }
        if 0.1 * h.abs() <= x.abs() * uround || h == 0.0 {
            return Err(if nonfinite {
                Error::NonFinite { t: x }
            } else {
                Error::StepTooSmall { t: x, h }
            });
        }
        if (x + 1.01 * h - tf) * posneg > 0.0 {
            h = tf - x;
            last = true;
        }
        stats.nstep += 1;
        let (step_t, step_h) = (x, h);
        let mut step_err = f64::NAN;
        let mut step_hlamb = None;

        // The six stages. `y1` holds each stage's argument in turn (the 5th-order solution
        // last); `ysti` keeps stage 6's for the stiffness test.
        let hc = StageCoefficients::new::<HAIRER>(h);
        stage::<HAIRER, FMA, 1, S>(&mut y1, &y, h, &hc.a2, [&k1], n);
        f(x + C2 * h, &y1, &mut k2);
        // FACOLD**BETA does not depend on this step: computing it here, between stages, lets
        // it overlap the latency of the stage evaluations instead of delaying the next step
        // (same value as Hairer's, bit for bit; it is ~10 % of a step for small systems).
        let facold_beta = if HAIRER { facold.powf(beta) } else { 0.0 };
        stage::<HAIRER, FMA, 2, S>(&mut y1, &y, h, &hc.a3, [&k1, &k2], n);
        f(x + C3 * h, &y1, &mut k3);
        stage::<HAIRER, FMA, 3, S>(&mut y1, &y, h, &hc.a4, [&k1, &k2, &k3], n);
        f(x + C4 * h, &y1, &mut k4);
        stage::<HAIRER, FMA, 4, S>(&mut y1, &y, h, &hc.a5, [&k1, &k2, &k3, &k4], n);
        f(x + C5 * h, &y1, &mut k5);
        stage::<HAIRER, FMA, 5, S>(&mut ysti, &y, h, &hc.a6, [&k1, &k2, &k3, &k4, &k5], n);
        let xph = x + h;
        f(xph, &ysti, &mut k6);
        stage::<HAIRER, FMA, 5, S>(&mut y1, &y, h, &hc.a7, [&k1, &k3, &k4, &k5, &k6], n);
        f(xph, &y1, &mut k7);
        stats.nfev += 6;
        f_calls += 6;

        // Error estimate and the step-size factor. Hairer: ERR = sqrt(1/n Σ (e_i/sk_i)²),
        // FAC11 = ERR**EXPO1, FAC = MAX(FACC2, MIN(FACC1, FAC11/FACOLD**BETA/SAFE)),
        // HNEW = H/FAC; after a rejection HNEW = H/MIN(FACC1, FAC11/SAFE).
        let (accepted, mut hnew);
        if HAIRER {
            let err = error_norm(&tol, &y, &y1, &hc.e, [&k1, &k3, &k4, &k5, &k6, &k7], h, n);
            step_err = err;
            nonfinite = !err.is_finite();
            accepted = if fixed.is_some() {
                !nonfinite
            } else {
                err <= 1.0
            };
            let fac11 = err.powf(expo1);
            hnew = if accepted {
                facold = err.max(1.0e-4);
                h / facc2.max(facc1.min(fac11 / facold_beta / safe))
            } else {
                h / facc1.min(fac11 / safe)
            };
        } else {
            // The same quantities in the log domain, from one logarithm and one exponential
            // (`pow` costs both and more, and the square root and three divisions go):
            // ln err = (ln Σ − ln n)/2, and H/FAC = H·exp(ln SAFE + β ln FACOLD − EXPO1 ln err),
            // clamped to [fac_min, fac_max]. The step is accepted when Σ/n ≤ 1 + ε: for a
            // correctly rounded square root (IEEE 754) that is exactly √(Σ/n) ≤ 1.
            let sum = error_sum::<FMA, S>(&tol, &y, &y1, &hc.e, [&k1, &k3, &k4, &k5, &k6, &k7], n);
            nonfinite = !sum.is_finite();
            if record {
                step_err = (sum * inv_n).sqrt();
            }
            accepted = if fixed.is_some() {
                !nonfinite
            } else {
                sum * inv_n <= 1.0 + f64::EPSILON
            };
            let ln_sum = sum.ln();
            let ln_err = 0.5 * ln_sum + half_ln_inv_n;
            hnew = if accepted {
                let lf = if FMA {
                    (-half_expo1).mul_add(ln_sum, ln_facold_term)
                } else {
                    ln_facold_term - half_expo1 * ln_sum
                };
                ln_facold = ln_err.max(LN_FACOLD_MIN);
                ln_facold_term = ln_safe_n + beta * ln_facold;
                h * lf.exp().clamp(opts.fac_min, opts.fac_max)
            } else {
                h * (ln_safe_n - half_expo1 * ln_sum).exp().max(opts.fac_min)
            };
        }

        // Hairer's HNEW as the controller proposes it, before |h| ≤ max_step and the no-growth
        // rule after a rejection (what a dopri5.f driver printing HNEW here shows).
        let h_proposed = if fixed.is_some() { h } else { hnew };

        if accepted {
            stats.naccept += 1;
            stiff_countdown = stiff_countdown.saturating_sub(1);

            // Stiffness detection (Hairer, §IV.2): h·λ estimated from the last two stages.
            if nstiff > 0 && (stiff_countdown == 0 || iasti > 0) {
                if stiff_countdown == 0 {
                    stiff_countdown = nstiff;
                }
                let (stnum, stden) = stiffness_sums(&k7, &k6, &y1, &ysti, n);
                if stden > 0.0 {
                    hlamb = h * (stnum / stden).sqrt();
                }
                step_hlamb = Some(hlamb);
                if hlamb > 3.25 {
                    nonsti = 0;
                    iasti += 1;
                    if iasti == 15 {
                        match opts.stiffness {
                            Stiffness::Error => return Err(Error::Stiff { t: x }),
                            _ => {
                                stiff_at.push(x);
                            }
                        }
                    }
                } else {
                    nonsti += 1;
                    if nonsti == 6 {
                        iasti = 0;
                    }
                }
            }

            if need_con {
                continuous_extension(&mut con, h, &y, &y1, [&k1, &k3, &k4, &k5, &k6, &k7], n);
            }

            // FSAL: the last stage becomes the first of the next step.
            std::mem::swap(&mut k1, &mut k7);
            std::mem::swap(&mut y, &mut y1);
            let xold = x;
            // Hairer sets X = XPH; on the last step we land on tf exactly (x + (tf − x) can
            // differ from tf in the last bit), so the final output time is tf itself.
            x = if last { tf } else { xph };

            if simple {
                rec.times.push(x);
                rec.states.push(y.clone());
            } else if let Some((te, ye)) = rec.record_step(events, &con, xold, x, h, &y) {
                y = ye;
                t_end = te;
                record_step!(step_t, step_h, step_err, true, h_proposed, step_hlamb);
                h = hnew;
                break;
            }

            if last {
                record_step!(step_t, step_h, step_err, true, h_proposed, step_hlamb);
                h = hnew;
                t_end = x;
                break;
            }
            if fixed.is_some() {
                hnew = h;
            } else {
                if hnew.abs() > hmax {
                    hnew = posneg * hmax;
                }
                if reject {
                    hnew = posneg * hnew.abs().min(h.abs());
                }
            }
            reject = false;
        } else {
            reject = true;
            if stats.naccept >= 1 {
                stats.nreject += 1;
            }
            last = false;
        }
        record_step!(step_t, step_h, step_err, accepted, h_proposed, step_hlamb);
        h = hnew;
    }

    Ok(Solution {
        t0,
        y0: y0.clone(),
        t_end,
        y_end: y,
        times: rec.times,
        states: rec.states,
        dense: rec.dense,
        stats,
        f_calls,
        events: rec.hits,
        terminal: rec.terminal,
        stiff_at,
        h_next: h,
        steps,
    })
}

/// What an integration records besides the state: output points, dense output, events.
struct Recorder<'o, S> {
    times: Vec<f64>,
    states: Vec<S>,
    out_times: &'o [f64],
    next_out: usize,
    times_mode: bool,
    refine: usize,
    dense: Option<DenseStore>,
    g_old: Vec<f64>,
    g_new: Vec<f64>,
    hits: Vec<EventHit<S>>,
    step_hits: Vec<(f64, usize, crate::Direction)>,
    terminal: Option<usize>,
    tmp: S,
    posneg: f64,
    n: usize,
}

impl<S: State> Recorder<'_, S> {
    /// Records the accepted step `[xold, x]` of size `h` ending in `y`, whose continuous
    /// extension is `con`: events located on it, output points, the dense segment. Returns
    /// the time and state of a terminal event if one ends the integration in this step.
    #[inline(never)]
    fn record_step(
        &mut self,
        events: &mut [Event<'_, S>],
        con: &[f64],
        xold: f64,
        x: f64,
        h: f64,
        y: &S,
    ) -> Option<(f64, S)> {
        let (n, posneg) = (self.n, self.posneg);
        let mut stop_at: Option<f64> = None;
        if !events.is_empty() {
            self.step_hits.clear();
            for (j, ev) in events.iter_mut().enumerate() {
                self.g_new[j] = (ev.g)(x, y);
                if let Some(dir) = crossing(self.g_old[j], self.g_new[j], ev.direction) {
                    let tol_t = 0.5e-12 * xold.abs().max(x.abs());
                    let g = &mut ev.g;
                    let tmp = &mut self.tmp;
                    let te = brent(
                        |t| {
                            interp(con, n, (t - xold) / h, tmp.as_mut_slice());
                            g(t, tmp)
                        },
                        xold,
                        x,
                        self.g_old[j],
                        self.g_new[j],
                        tol_t,
                    );
                    self.step_hits.push((te, j, dir));
                }
            }
            self.step_hits
                .sort_by(|a, b| ((a.0 - b.0) * posneg).total_cmp(&0.0));
            for &(te, j, dir) in self.step_hits.iter() {
                let is_terminal = events[j].terminal;
                let ye = if te == x {
                    y.clone()
                } else {
                    let mut ye = y.zeros_like();
                    interp(con, n, (te - xold) / h, ye.as_mut_slice());
                    ye
                };
                self.hits.push(EventHit {
                    index: j,
                    t: te,
                    y: ye,
                    direction: dir,
                    terminal: is_terminal,
                });
                if is_terminal {
                    self.terminal = Some(self.hits.len() - 1);
                    stop_at = Some(te);
                    break;
                }
            }
            std::mem::swap(&mut self.g_old, &mut self.g_new);
        }
        let t_stop = stop_at.unwrap_or(x);

        // Output points of this step.
        if self.times_mode {
            while self.next_out < self.out_times.len()
                && (self.out_times[self.next_out] - t_stop) * posneg <= 0.0
            {
                let t = self.out_times[self.next_out];
                let yo = if t == x {
                    y.clone()
                } else {
                    let mut yo = y.zeros_like();
                    interp(con, n, (t - xold) / h, yo.as_mut_slice());
                    yo
                };
                self.times.push(t);
                self.states.push(yo);
                self.next_out += 1;
            }
        } else {
            let k = self.refine;
            for j in 1..k {
                let s = j as f64 / k as f64;
                let t = xold + h * s;
                if (t - t_stop) * posneg >= 0.0 {
                    break;
                }
                let mut yo = y.zeros_like();
                interp(con, n, s, yo.as_mut_slice());
                self.times.push(t);
                self.states.push(yo);
            }
            if stop_at.is_none() {
                self.times.push(x);
                self.states.push(y.clone());
            }
        }
        if let Some(d) = self.dense.as_mut() {
            d.seg_t.push(xold);
            d.seg_h.push(h);
            d.coef.extend_from_slice(con);
        }
        let te = stop_at?;
        let ye = self
            .terminal
            .and_then(|i| self.hits.get(i))
            .map(|e| e.y.clone())
            .unwrap_or_else(|| y.clone());
        if self.times.last() != Some(&te) {
            self.times.push(te);
            self.states.push(ye.clone());
        }
        Some((te, ye))
    }
}

/// The step's Runge–Kutta coefficients `a` (rows 2–7) and error weights `e`: as printed for
/// [`Arithmetic::Hairer`], which multiplies by `h` after summing, and premultiplied by `h` for
/// [`Arithmetic::Fast`] (row 2 stays as printed in both: `dopri5.f` already multiplies
/// `H*A21` first).
struct StageCoefficients {
    a2: [f64; 1],
    a3: [f64; 2],
    a4: [f64; 3],
    a5: [f64; 4],
    a6: [f64; 5],
    a7: [f64; 5],
    e: [f64; 6],
}

impl StageCoefficients {
    #[inline(always)]
    fn new<const HAIRER: bool>(h: f64) -> Self {
        let s = if HAIRER { 1.0 } else { h };
        StageCoefficients {
            a2: [A21],
            a3: [A31, A32].map(|a| a * s),
            a4: [A41, A42, A43].map(|a| a * s),
            a5: [A51, A52, A53, A54].map(|a| a * s),
            a6: [A61, A62, A63, A64, A65].map(|a| a * s),
            a7: [A71, A73, A74, A75, A76].map(|a| a * s),
            e: [E1, E3, E4, E5, E6, E7].map(|e| e * s),
        }
    }
}

/// One stage argument `out = y + h Σ_j a_j k_j`.
///
/// [`Arithmetic::Hairer`] evaluates `y + h·(a_1 k_1 + … + a_M k_M)` as `dopri5.f` does
/// (the one-term row as `y + (h·a_1)·k_1`, in both arithmetics). [`Arithmetic::Fast`] takes coefficients already multiplied by `h` and
/// sums `((y + a_1 k_1) + …) + a_M k_M`: everything but the last term is ready before the
/// previous stage's evaluation ends, so a stage waits one multiply-add on it instead of
/// two multiplications and two additions.
#[inline(always)]
fn stage<const HAIRER: bool, const FMA: bool, const M: usize, S: State>(
    out: &mut S,
    y: &S,
    h: f64,
    a: &[f64; M],
    k: [&S; M],
    n: usize,
) {
    let ys = &y.as_slice()[..n];
    let k = k.map(|v| &v.as_slice()[..n]);
    let out = &mut out.as_mut_slice()[..n];
    if M == 1 {
        // Row 2 as `dopri5.f` writes it, Y(I)+H*A21*K1(I), which Fortran evaluates as
        // (H·A21)·K1(I); fused where Fast has FMA.
        let ha = h * a[0];
        for i in 0..n {
            out[i] = if FMA {
                ha.mul_add(k[0][i], ys[i])
            } else {
                ys[i] + ha * k[0][i]
            };
        }
    } else if HAIRER {
        for i in 0..n {
            let mut acc = a[0] * k[0][i];
            for j in 1..M {
                acc += a[j] * k[j][i];
            }
            out[i] = ys[i] + h * acc;
        }
    } else {
        for i in 0..n {
            let mut acc = ys[i];
            for j in 0..M {
                acc = if FMA {
                    a[j].mul_add(k[j][i], acc)
                } else {
                    acc + a[j] * k[j][i]
                };
            }
            out[i] = acc;
        }
    }
}

/// Hairer's error norm `sqrt(1/n Σ (e_i/sk_i)²)` with `e = h Σ e_j k_j` and
/// `sk_i = atol_i + rtol_i·max(|y_i|, |y1_i|)`, in `dopri5.f`'s order of operations.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn error_norm<S: State>(
    tol: &Tol,
    y: &S,
    y1: &S,
    e: &[f64; 6],
    k: [&S; 6],
    h: f64,
    n: usize,
) -> f64 {
    let (ys, y1s) = (&y.as_slice()[..n], &y1.as_slice()[..n]);
    let k = k.map(|v| &v.as_slice()[..n]);
    let mut err = 0.0;
    with_sk!(tol, n, |sk| for i in 0..n {
        let ei = (e[0] * k[0][i]
            + e[1] * k[1][i]
            + e[2] * k[2][i]
            + e[3] * k[3][i]
            + e[4] * k[4][i]
            + e[5] * k[5][i])
            * h;
        let sk = sk(i, ys[i].abs().max(y1s[i].abs()));
        err += (ei / sk) * (ei / sk);
    });
    (err / n as f64).sqrt()
}

/// [`Arithmetic::Fast`]'s `Σ (e_i/sk_i)²` (no `1/n`, no square root), arranged so that the
/// sum waits on the last stage `k7` for one multiply-add, a multiplication by `1/sk_i`
/// (computed before `k7` is ready) and four partial sums: `e` premultiplied by `h`, the
/// `k7` term added last.
#[inline(always)]
fn error_sum<const FMA: bool, S: State>(
    tol: &Tol,
    y: &S,
    y1: &S,
    e: &[f64; 6],
    k: [&S; 6],
    n: usize,
) -> f64 {
    let (ys, y1s) = (&y.as_slice()[..n], &y1.as_slice()[..n]);
    let k = k.map(|v| &v.as_slice()[..n]);
    let mut acc = [0.0f64; 4];
    with_sk!(tol, n, |sk| for i in 0..n {
        let rsk = 1.0 / sk(i, ys[i].abs().max(y1s[i].abs()));
        let p = e[0] * k[0][i] + e[1] * k[1][i] + e[2] * k[2][i] + e[3] * k[3][i] + e[4] * k[4][i];
        if FMA {
            let q = e[5].mul_add(k[5][i], p) * rsk;
            acc[i % 4] = q.mul_add(q, acc[i % 4]);
        } else {
            let q = (p + e[5] * k[5][i]) * rsk;
            acc[i % 4] += q * q;
        }
    });
    (acc[0] + acc[1]) + (acc[2] + acc[3])
}

/// Sums of Hairer's stiffness estimate `h·λ ≈ h·sqrt(Σ(k7 − k6)² / Σ(y_new − y_stage6)²)`.
#[inline(never)]
fn stiffness_sums<S: State>(k7: &S, k6: &S, y1: &S, ysti: &S, n: usize) -> (f64, f64) {
    let (k7s, k6s, y1s, yss) = (
        &k7.as_slice()[..n],
        &k6.as_slice()[..n],
        &y1.as_slice()[..n],
        &ysti.as_slice()[..n],
    );
    let (mut stnum, mut stden) = (0.0, 0.0);
    for i in 0..n {
        stnum += (k7s[i] - k6s[i]).powi(2);
        stden += (y1s[i] - yss[i]).powi(2);
    }
    (stnum, stden)
}

/// Hairer's `CONT` coefficients of the step from `y` to `y1` (Shampine's continuous
/// extension): `y`, `Δy`, `h k1 − Δy`, `Δy − h k7 − (h k1 − Δy)`, `h Σ d_i k_i`.
#[inline(never)]
fn continuous_extension<S: State>(con: &mut [f64], h: f64, y: &S, y1: &S, k: [&S; 6], n: usize) {
    let (ys, y1s) = (&y.as_slice()[..n], &y1.as_slice()[..n]);
    let [k1, k3, k4, k5, k6, k7] = k.map(|v| &v.as_slice()[..n]);
    let (c0, rest) = con.split_at_mut(n);
    let (c1, rest) = rest.split_at_mut(n);
    let (c2, rest) = rest.split_at_mut(n);
    let (c3, c4) = rest.split_at_mut(n);
    let c4 = &mut c4[..n];
    for i in 0..n {
        let ydiff = y1s[i] - ys[i];
        let bspl = h * k1[i] - ydiff;
        c0[i] = ys[i];
        c1[i] = ydiff;
        c2[i] = bspl;
        c3[i] = -h * k7[i] + ydiff - bspl;
        c4[i] = h * (D1 * k1[i] + D3 * k3[i] + D4 * k4[i] + D5 * k5[i] + D6 * k6[i] + D7 * k7[i]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::problems::{Arenstorf, Problem};

    /// Both builds of [`Arithmetic::Fast`] (with and without FMA; a machine runs only one
    /// through the public API) take Hairer's steps on the benchmark's orbit and agree with
    /// it far inside its global error (~7e-5 at 1e-8: the moon amplifies rounding and
    /// truncation alike; measured differences ≤ 1e-10, bound 1e-8).
    #[test]
    fn fast_with_and_without_fma_take_hairers_steps() {
        let p = Arenstorf::default();
        let opts = Options::default().rtol(1e-8).atol(1e-8).dense(false);
        let f = |t: f64, y: &[f64; 4], dy: &mut [f64; 4]| p.rhs(t, y, dy);
        let run = |sol: Result<Solution<[f64; 4]>, Error>| {
            let sol = sol.unwrap();
            (sol.stats(), *sol.last().1)
        };
        let hairer = run(dopcor::<true, false, _, _>(
            f,
            0.0,
            &p.y0(),
            p.tf(),
            &opts,
            &mut [],
        ));
        let plain = run(dopcor::<false, false, _, _>(
            f,
            0.0,
            &p.y0(),
            p.tf(),
            &opts,
            &mut [],
        ));
        assert_eq!(plain.0, hairer.0);
        for i in 0..4 {
            assert!((plain.1[i] - hairer.1[i]).abs() < 1e-8, "component {i}");
        }
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("fma") {
            // SAFETY: the CPU has FMA.
            let fused = run(unsafe { dopcor_fast_fma(f, 0.0, &p.y0(), p.tf(), &opts, &mut []) });
            assert_eq!(fused.0, hairer.0);
            for i in 0..4 {
                assert!((fused.1[i] - hairer.1[i]).abs() < 1e-8, "component {i}");
            }
            // Three different computations.
            assert_ne!(fused.1.map(f64::to_bits), plain.1.map(f64::to_bits));
            assert_ne!(fused.1.map(f64::to_bits), hairer.1.map(f64::to_bits));
        }
        assert_ne!(plain.1.map(f64::to_bits), hairer.1.map(f64::to_bits));
    }
}
