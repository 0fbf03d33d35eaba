//! An ode45-style front end: MATLAB's option names and defaults over Hairer's DOPRI5 core.
//!
//! The steps are Hairer's (RMS error norm, PI control), not MATLAB's own step selection;
//! what follows MATLAB is the interface: `RelTol = 1e-3`, `AbsTol = 1e-6` (scalar or vector),
//! `MaxStep = 0.1·|tf − t0|`, `InitialStep` (default: Hairer's `HINIT`), `Refine = 4` when
//! `tspan` is `[t0, tf]`, output exactly at `tspan` when it has more entries.

use crate::{
    Arithmetic, Error, Event, Options, Output, Solution, State, Tolerance, integrate_with_events,
};

/// ode45's options (MATLAB names and defaults).
#[derive(Clone, Debug, PartialEq)]
pub struct Ode45Options {
    rel_tol: f64,
    abs_tol: Tolerance,
    max_step: Option<f64>,
    initial_step: Option<f64>,
    refine: usize,
    dense: bool,
    arithmetic: Arithmetic,
}

impl Default for Ode45Options {
    fn default() -> Self {
        Ode45Options {
            rel_tol: 1e-3,
            abs_tol: Tolerance::Scalar(1e-6),
            max_step: None,
            initial_step: None,
            refine: 4,
            dense: true,
            arithmetic: Arithmetic::Hairer,
        }
    }
}

impl Ode45Options {
    /// `RelTol` (default 1e-3).
    pub fn rel_tol(mut self, v: f64) -> Self {
        self.rel_tol = v;
        self
    }
    /// `AbsTol`, scalar or per component (default 1e-6).
    pub fn abs_tol(mut self, v: impl Into<Tolerance>) -> Self {
        self.abs_tol = v.into();
        self
    }
    /// `MaxStep` (default `0.1·|tf − t0|`).
    pub fn max_step(mut self, v: f64) -> Self {
        self.max_step = Some(v);
        self
    }
    /// `InitialStep` (default: Hairer's `HINIT`).
    pub fn initial_step(mut self, v: f64) -> Self {
        self.initial_step = Some(v);
        self
    }
    /// `Refine` (default 4): output points per step when `tspan = [t0, tf]`.
    pub fn refine(mut self, k: usize) -> Self {
        self.refine = k;
        self
    }
    /// Keep the dense output for `Solution::eval` (MATLAB's `deval`; default on).
    pub fn dense(mut self, on: bool) -> Self {
        self.dense = on;
        self
    }

    /// The step arithmetic (no ode45 counterpart; default [`Arithmetic::Hairer`]).
    pub fn arithmetic(mut self, a: Arithmetic) -> Self {
        self.arithmetic = a;
        self
    }

    /// The equivalent core [`Options`] for this `tspan`.
    pub fn to_options(&self, tspan: &[f64]) -> Result<Options, Error> {
        if tspan.len() < 2 {
            return Err(Error::InvalidOptions(format!(
                "tspan needs at least 2 entries, got {}",
                tspan.len()
            )));
        }
        let (t0, tf) = (tspan[0], tspan[tspan.len() - 1]);
        let output = if tspan.len() == 2 {
            Output::Refine(self.refine)
        } else {
            Output::Times(tspan.to_vec())
        };
        let mut o = Options::default()
            .rtol(self.rel_tol)
            .atol(self.abs_tol.clone())
            .max_step(self.max_step.unwrap_or(0.1 * (tf - t0).abs()))
            .dense(self.dense)
            .output(output)
            .arithmetic(self.arithmetic);
        if let Some(h) = self.initial_step {
            o = o.h0(h);
        }
        Ok(o)
    }
}

/// Solves `y' = f(t, y)`, `y(tspan[0]) = y0`, over `tspan` like MATLAB's `ode45` (see the
/// module notes). `tspan` may decrease (backward integration).
///
/// ```
/// use dopri::{ode45, Ode45Options};
/// let sol = ode45(|t, _y: &[f64; 1], dy: &mut [f64; 1]| dy[0] = t.cos(), &[0.0, 1.0], &[0.0],
///                 &Ode45Options::default())?;
/// assert!((sol.last().1[0] - 1f64.sin()).abs() < 1e-5);
/// # Ok::<(), dopri::Error>(())
/// ```
pub fn ode45<S: State, F: FnMut(f64, &S, &mut S)>(
    f: F,
    tspan: &[f64],
    y0: &S,
    opts: &Ode45Options,
) -> Result<Solution<S>, Error> {
    ode45_with_events(f, tspan, y0, opts, &mut [])
}

/// [`ode45`] with events (ode45's `Events` option).
pub fn ode45_with_events<S: State, F: FnMut(f64, &S, &mut S)>(
    f: F,
    tspan: &[f64],
    y0: &S,
    opts: &Ode45Options,
    events: &mut [Event<'_, S>],
) -> Result<Solution<S>, Error> {
    let o = opts.to_options(tspan)?;
    integrate_with_events(f, tspan[0], y0, tspan[tspan.len() - 1], &o, events)
}
