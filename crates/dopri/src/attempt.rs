//! The checks at the head of Hairer's step loop, the same in `dopri5.f` (`DOPCOR`) and
//! `dop853.f` (`DP86CO`): too many steps, a step too small for the arithmetic (or one that
//! shrank to nothing on non-finite values), and the stretch of the last step onto `tf`; and the
//! bounds on the next step after an accepted one.

use crate::{Error, Options, Stats};

/// Before attempting a step of size `h` from `x`: an error if `stats` has more than
/// `max_steps` steps or `h` is below Hairer's limit `0.1·|h| ≤ uround·|x|` (reported as
/// [`Error::NonFinite`] when the last error estimate was not finite, the reason the step
/// shrank). Otherwise `Some(tf − x)` when the step reaches (within 1 %) or passes `tf`: it
/// is then the last one, stretched or cut to end on `tf` exactly.
#[inline(always)]
pub(crate) fn check_attempt(
    stats: &Stats,
    opts: &Options,
    x: f64,
    h: f64,
    tf: f64,
    posneg: f64,
    nonfinite: bool,
) -> Result<Option<f64>, Error> {
    if stats.nstep > opts.max_steps {
        return Err(Error::TooManySteps {
            t: x,
            max: opts.max_steps,
        });
    }
    if 0.1 * h.abs() <= x.abs() * opts.uround || h == 0.0 {
        return Err(if nonfinite {
            Error::NonFinite { t: x }
        } else {
            Error::StepTooSmall { t: x, h }
        });
    }
    Ok(((x + 1.01 * h - tf) * posneg > 0.0).then_some(tf - x))
}

/// The next step after an accepted one, from the controller's proposal `hnew` (signed):
/// at most `hmax`, and no larger than the accepted step `h` right after a rejection.
#[inline(always)]
pub(crate) fn bound_next(hnew: f64, h: f64, hmax: f64, posneg: f64, after_reject: bool) -> f64 {
    let mut hnew = if hnew.abs() > hmax {
        posneg * hmax
    } else {
        hnew
    };
    if after_reject {
        hnew = posneg * hnew.abs().min(h.abs());
    }
    hnew
}
