//! The DOPRI5 driver: Hairer's `DOPCOR` step loop, which puts the pieces in order — the
//! initial step ([`crate::hinit`]), the six stages ([`crate::stages`]), the error test and
//! step size of one arithmetic ([`crate::control`]), the stiffness test
//! ([`crate::stiffness`]), the continuous extension ([`crate::dense`]), the output and events
//! ([`crate::recorder`]) and the step log ([`crate::step_log`]).
#![allow(
    clippy::float_cmp,
    reason = "exact comparisons are intended: they mirror Hairer's code (h == 0)"
)]

use crate::attempt::{bound_next, check_attempt};
use crate::control::{Fast, Hairer, StepControl};
use crate::dense::continuous_extension;
use crate::hinit::hinit;
use crate::recorder::Recorder;
use crate::stages::Stages;
use crate::step_log::StepLog;
use crate::stiffness::StiffnessTest;
use crate::tol::resolve;
use crate::{Arithmetic, Error, Event, Ode45Stats, Options, Solution, State, Stats, StepRecord};

fn all_finite(v: &[f64]) -> bool {
    v.iter().all(|x| x.is_finite())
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
        Arithmetic::Hairer => dopcor::<Hairer, S, F>(f, t0, y0, tf, opts, events),
        Arithmetic::Fast => {
            #[cfg(target_arch = "x86_64")]
            if std::arch::is_x86_feature_detected!("fma") {
                // SAFETY: the CPU has FMA (checked just above), the only feature the
                // function is compiled for beyond the target's baseline.
                return unsafe { dopcor_fast_fma(f, t0, y0, tf, opts, events) };
            }
            if cfg!(target_arch = "aarch64") {
                // FMA is part of the aarch64 baseline.
                return dopcor::<Fast<true>, S, F>(f, t0, y0, tf, opts, events);
            }
            dopcor::<Fast<false>, S, F>(f, t0, y0, tf, opts, events)
        }
        Arithmetic::FastPortable => dopcor::<Fast<false>, S, F>(f, t0, y0, tf, opts, events),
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
    dopcor::<Fast<true>, S, F>(f, t0, y0, tf, opts, events)
}

/// Hairer's `DOPCOR` with the step control `C` ([`Hairer`] or [`Fast`]). Each control is
/// compiled separately, so the choice costs nothing inside the step loop.
///
/// The loop is longer than this crate's usual functions: it is `DOPCOR`'s one loop, kept
/// whole so that it can be read beside the Fortran line by line; every computation in it is
/// a call into the modules named in this file's notes.
#[inline(always)]
fn dopcor<C: StepControl, S: State, F: FnMut(f64, &S, &mut S)>(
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
    let fixed = opts.fixed_step.is_some();

    let mut y = y0.clone();
    let mut st = Stages::new(y0);
    let need_con = Recorder::needs_extension(opts, events);
    let mut con = if need_con {
        vec![0.0; 5 * n]
    } else {
        Vec::new()
    };

    let mut stats = Stats::default();
    let mut f_calls = 0usize;
    let mut x = t0;
    f(x, &y, &mut st.k1);
    f_calls += 1;
    if !all_finite(st.k1.as_slice()) {
        return Err(Error::NonFinite { t: t0 });
    }
    let mut h = match (opts.fixed_step, opts.h0) {
        (Some(hf), _) => hf.abs() * posneg,
        (None, Some(h0)) => h0.abs() * posneg,
        (None, None) => {
            f_calls += 1;
            hinit(
                &mut f, x, &y, posneg, &st.k1, &mut st.k2, &mut st.y1, hmax, &tol, 5.0,
            )
        }
    };
    // Hairer: NFCN = NFCN + 2 here, whether or not HINIT was called.
    stats.nfev += 2;

    let mut rec = Recorder::new(opts, events, t0, &y, posneg);
    let mut ctl = C::new(opts, n);
    let mut stiff = StiffnessTest::new(opts);
    let mut log = StepLog::new(opts.record_steps);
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

        let e = st.attempt(&mut f, &mut ctl, x, &y, h, n);
        stats.nfev += 6;
        f_calls += 6;
        let v = ctl.judge(
            &tol,
            &y,
            &st.y1,
            &e,
            st.error_stages(),
            h,
            n,
            fixed,
            log.is_on(),
        );
        nonfinite = !v.finite;
        let mut hnew = v.h_new;
        // Hairer's HNEW as the controller proposes it, before |h| ≤ max_step and the no-growth
        // rule after a rejection (what a dopri5.f driver printing HNEW here shows).
        let h_proposed = if fixed { h } else { hnew };
        let record = |h_lambda| StepRecord {
            t: x,
            h,
            err: v.err,
            accepted: v.accepted,
            h_new: h_proposed,
            h_lambda,
        };

        if !v.accepted {
            reject = true;
            if stats.naccept >= 1 {
                stats.nreject += 1;
            }
            last = false;
            log.push(|| record(None));
            h = hnew;
            continue;
        }

        stats.naccept += 1;
        let h_lambda = stiff.after_accept(x, h, &st.k7, &st.k6, &st.y1, &st.ysti, n)?;
        log.push(|| record(h_lambda));
        if need_con {
            continuous_extension(&mut con, h, &y, &st.y1, st.error_stages(), n);
        }
        st.advance(&mut y);
        let xold = x;
        // Hairer sets X = XPH; on the last step we land on tf exactly (x + (tf − x) can
        // differ from tf in the last bit), so the final output time is tf itself.
        x = if last { tf } else { xold + h };

        if let Some((te, ye)) = rec.accept(events, &con, xold, x, h, &y) {
            y = ye;
            t_end = te;
            h = hnew;
            break;
        }
        if last {
            h = hnew;
            t_end = x;
            break;
        }
        if fixed {
            hnew = h;
        } else {
            hnew = bound_next(hnew, h, hmax, posneg, reject);
        }
        reject = false;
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
        ode45_stats: Ode45Stats {
            nsteps: stats.naccept,
            nfailed: stats.nstep - stats.naccept,
            nfevals: f_calls,
        },
        f_calls,
        events: rec.hits,
        terminal: rec.terminal,
        stiff_at: stiff.fired_at,
        h_next: h,
        steps: log.into_steps(),
    })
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
        let hairer = run(dopcor::<Hairer, _, _>(
            f,
            0.0,
            &p.y0(),
            p.tf(),
            &opts,
            &mut [],
        ));
        let plain = run(dopcor::<Fast<false>, _, _>(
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
        // The public API's portable arithmetic is the build without FMA on every CPU.
        let portable = run(integrate(
            f,
            0.0,
            &p.y0(),
            p.tf(),
            &opts.clone().arithmetic(Arithmetic::FastPortable),
        ));
        assert_eq!(portable.0, plain.0);
        assert_eq!(portable.1.map(f64::to_bits), plain.1.map(f64::to_bits));
    }
}
