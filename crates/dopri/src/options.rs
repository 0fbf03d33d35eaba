//! Integration options (Hairer's DOPRI5 parameters) with a builder.
#![allow(
    clippy::float_cmp,
    reason = "exact comparisons are intended: they mirror Hairer's code (step ends, tf == t0, a == c in Brent)"
)]

use crate::Error;

/// A tolerance: one value for every component, or one per component.
#[derive(Clone, Debug, PartialEq)]
pub enum Tolerance {
    /// The same tolerance for every component (Hairer's `ITOL = 0`).
    Scalar(f64),
    /// One tolerance per component (Hairer's `ITOL = 1`); its length must equal the state's.
    Vector(Vec<f64>),
}

impl From<f64> for Tolerance {
    fn from(v: f64) -> Self {
        Tolerance::Scalar(v)
    }
}

impl From<Vec<f64>> for Tolerance {
    fn from(v: Vec<f64>) -> Self {
        Tolerance::Vector(v)
    }
}

impl From<&[f64]> for Tolerance {
    fn from(v: &[f64]) -> Self {
        Tolerance::Vector(v.to_vec())
    }
}

impl<const N: usize> From<[f64; N]> for Tolerance {
    fn from(v: [f64; N]) -> Self {
        Tolerance::Vector(v.to_vec())
    }
}

impl Tolerance {
    fn check(&self, name: &str, n: usize) -> Result<(), Error> {
        match self {
            Tolerance::Scalar(v) => {
                if !(v.is_finite() && *v > 0.0) {
                    return Err(Error::InvalidOptions(format!(
                        "{name} must be positive and finite, got {v}"
                    )));
                }
            }
            Tolerance::Vector(vs) => {
                if vs.len() != n {
                    return Err(Error::InvalidOptions(format!(
                        "{name} has {} components but the state has {n}",
                        vs.len()
                    )));
                }
                if let Some((i, v)) = vs
                    .iter()
                    .enumerate()
                    .find(|(_, v)| !(v.is_finite() && **v > 0.0))
                {
                    return Err(Error::InvalidOptions(format!(
                        "{name}[{i}] must be positive and finite, got {v}"
                    )));
                }
            }
        }
        Ok(())
    }
}

/// What to do when Hairer's stiffness test fires (15 positive tests of `h·λ > 3.25`, §IV.2).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Stiffness {
    /// Record the time in [`Solution::stiff_at`](crate::Solution::stiff_at) and go on — what
    /// Hairer's code does when it prints (`IPRINT > 0`); step counts are unaffected.
    #[default]
    Warn,
    /// Stop with [`Error::Stiff`] — what Hairer's code does when it does not print (`IDID = −4`).
    Error,
    /// Do not run the test at all.
    Ignore,
}

/// How a step's floating-point operations are arranged: both compute the same formulas
/// (Hairer's stages, error norm and step-size rule) and differ only in rounding.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Arithmetic {
    /// `dopri5.f`'s operations in its order (default): bit for bit what the Fortran code
    /// computes when compiled without fused multiply-add or extended precision, so the step
    /// sizes, and with them the accepted and rejected steps, are Hairer's in every regime —
    /// also where the error estimate is dominated by rounding (tiny first steps, tiny
    /// `atol`) or where the step size is limited by stability (stiff stretches), places at
    /// which any change in the last bits changes later steps.
    #[default]
    Hairer,
    /// Arranged for a short chain of dependent operations per step: stage sums with `h`
    /// folded into the coefficients and the newest stage added last (by fused multiply-add
    /// where the CPU has it: x86-64 with FMA, detected at run time, and aarch64), the error
    /// sum without its square root, and the step-size factor `err^{0.2−0.75β}/facold^β` from
    /// one logarithm and one exponential instead of two `pow`, a square root and three
    /// divisions. It takes ~23 % less time than [`Arithmetic::Hairer`] on small non-stiff systems
    /// (`cargo bench -p dopri --bench arenstorf`). The results differ from Hairer's by
    /// rounding, and between CPUs with and without FMA.
    ///
    /// It takes Hairer's steps on every published run this crate reproduces and on
    /// well-conditioned problems, but not always where the error estimate is rounding noise
    /// or the step size is limited by stability: of 3772 runs of the reference problems
    /// (tolerances 1e-2 to 1e-12, `atol/rtol` from 1e-3 to 10;
    /// `cargo run --release -p dopri --example arithmetic_scan`) 133 (3.5 %) took a different
    /// number of steps: 88 of 2296 for Van der Pol (stiff for small ε), 39 of 328 for
    /// Arenstorf (most with `atol = 1e-3·rtol`), 6 of 820 for Kepler, none for the
    /// oscillator and y' = −50(y − cos t).
    Fast,
    /// [`Arithmetic::Fast`]'s arrangement without fused multiply-adds, on every CPU: the
    /// same operations everywhere, so the results are the same bits on every machine with
    /// IEEE 754 doubles (given the same libm for `ln` and `exp`, as [`Arithmetic::Hairer`]
    /// needs for `pow`), where [`Arithmetic::Fast`] differs between CPUs with and without
    /// FMA. For right-hand sides that cost more than the step's own arithmetic it can also be
    /// the faster of the two: on the compass gait's walking step (`walk`, whose default it
    /// is) it took 8 % less time than [`Arithmetic::Hairer`], the FMA build 10 % more
    /// (measured side by side with `cargo bench -p walk --bench walking`).
    FastPortable,
}

/// Which points the solution's `times()`/`states()` hold.
#[derive(Clone, Debug, PartialEq, Default)]
pub enum Output {
    /// `t0` and the end of every accepted step.
    #[default]
    Steps,
    /// `t0`, then per accepted step `k − 1` equally spaced interior points (from the dense
    /// output) and the step's end: ode45's `Refine`.
    Refine(usize),
    /// Only at these times (sorted in the direction of integration, inside `[t0, tf]`);
    /// values between steps come from the dense output.
    Times(Vec<f64>),
}

/// Options of [`integrate`](crate::integrate): Hairer's DOPRI5 parameters, builder style.
///
/// Defaults are Hairer's (`safety 0.9`, `beta 0.04`, `fac_min 0.2`, `fac_max 10`,
/// `uround 2.3e-16`, `max_steps 100000`, `nstiff 1000`, `max_step = |tf − t0|`, initial step by
/// Hairer's `HINIT`), tolerances `rtol = 1e-3`, `atol = 1e-6` (ode45's), dense output on.
///
/// ```
/// let opts = dopri::Options::default().rtol(1e-10).atol(1e-10).h0(1e-4).dense(false);
/// # let _ = opts;
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Options {
    pub(crate) rtol: Tolerance,
    pub(crate) atol: Tolerance,
    pub(crate) h0: Option<f64>,
    pub(crate) max_step: Option<f64>,
    pub(crate) max_steps: usize,
    pub(crate) safety: f64,
    pub(crate) beta: f64,
    pub(crate) fac_min: f64,
    pub(crate) fac_max: f64,
    pub(crate) uround: f64,
    pub(crate) nstiff: usize,
    pub(crate) stiffness: Stiffness,
    pub(crate) dense: bool,
    pub(crate) output: Output,
    pub(crate) fixed_step: Option<f64>,
    pub(crate) arithmetic: Arithmetic,
    pub(crate) record_steps: bool,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            rtol: Tolerance::Scalar(1e-3),
            atol: Tolerance::Scalar(1e-6),
            h0: None,
            max_step: None,
            max_steps: 100_000,
            safety: 0.9,
            beta: 0.04,
            fac_min: 0.2,
            fac_max: 10.0,
            uround: 2.3e-16,
            nstiff: 1000,
            stiffness: Stiffness::Warn,
            dense: true,
            output: Output::Steps,
            fixed_step: None,
            arithmetic: Arithmetic::Hairer,
            record_steps: false,
        }
    }
}

impl Options {
    /// `dop853.f`'s defaults for [`dop853_with_events`](crate::dop853_with_events): safety
    /// 0.9, β = 0, step ratio in [0.333, 6], no dense store, no stiffness test; tolerances
    /// and the rest as [`Options::default`].
    pub fn dop853() -> Options {
        crate::dop853::defaults()
    }
    /// Relative tolerance, scalar or per component (`RTOL`).
    pub fn rtol(mut self, rtol: impl Into<Tolerance>) -> Self {
        self.rtol = rtol.into();
        self
    }
    /// Absolute tolerance, scalar or per component (`ATOL`).
    pub fn atol(mut self, atol: impl Into<Tolerance>) -> Self {
        self.atol = atol.into();
        self
    }
    /// Initial step size (its magnitude; the sign follows the direction of integration).
    /// Without it Hairer's `HINIT` heuristic chooses one (at the cost of one evaluation).
    pub fn h0(mut self, h0: f64) -> Self {
        self.h0 = Some(h0);
        self
    }
    /// Maximal step size (`HMAX`, default `|tf − t0|`).
    pub fn max_step(mut self, h: f64) -> Self {
        self.max_step = Some(h);
        self
    }
    /// Maximal number of steps, accepted and rejected (`NMAX`, default 100000).
    pub fn max_steps(mut self, n: usize) -> Self {
        self.max_steps = n;
        self
    }
    /// Safety factor of the step-size prediction (`SAFE`, default 0.9), in (1e-4, 1).
    pub fn safety(mut self, s: f64) -> Self {
        self.safety = s;
        self
    }
    /// Lund stabilisation exponent β of the PI controller (`BETA`, default 0.04), in [0, 0.2].
    pub fn beta(mut self, b: f64) -> Self {
        self.beta = b;
        self
    }
    /// Smallest allowed ratio new/old step (`FAC1`, default 0.2).
    pub fn fac_min(mut self, f: f64) -> Self {
        self.fac_min = f;
        self
    }
    /// Largest allowed ratio new/old step (`FAC2`, default 10).
    pub fn fac_max(mut self, f: f64) -> Self {
        self.fac_max = f;
        self
    }
    /// Unit roundoff used by the step-too-small test (`UROUND`, default 2.3e-16).
    pub fn uround(mut self, u: f64) -> Self {
        self.uround = u;
        self
    }
    /// Run the stiffness test every `n` accepted steps (`NSTIFF`, default 1000); 0 disables it.
    pub fn nstiff(mut self, n: usize) -> Self {
        self.nstiff = n;
        self
    }
    /// What a positive stiffness test does (default [`Stiffness::Warn`]).
    pub fn stiffness(mut self, s: Stiffness) -> Self {
        self.stiffness = s;
        self
    }
    /// Store the dense output (default `true`); needed by `Solution::eval`.
    pub fn dense(mut self, on: bool) -> Self {
        self.dense = on;
        self
    }
    /// Which points to store as the solution's output (default [`Output::Steps`]).
    pub fn output(mut self, output: Output) -> Self {
        self.output = output;
        self
    }
    /// Shorthand for `output(Output::Times(times))`.
    pub fn output_times(self, times: Vec<f64>) -> Self {
        self.output(Output::Times(times))
    }
    /// Shorthand for `output(Output::Refine(k))`.
    pub fn refine(self, k: usize) -> Self {
        self.output(Output::Refine(k))
    }
    /// Fixed step size `h` (magnitude): no error control, every step accepted, the last step
    /// stretched or cut onto `tf` by Hairer's rule. For order tests.
    pub fn fixed_step(mut self, h: f64) -> Self {
        self.fixed_step = Some(h);
        self
    }
    /// How the step's arithmetic is arranged (default [`Arithmetic::Hairer`], `dopri5.f` bit
    /// for bit; [`Arithmetic::Fast`] takes ~23 % less time on small systems but may take other
    /// steps where rounding decides them).
    pub fn arithmetic(mut self, a: Arithmetic) -> Self {
        self.arithmetic = a;
        self
    }
    /// Record every attempted step — start, size, error norm, verdict, next size, stiffness
    /// estimate — in [`Solution::steps`](crate::Solution::steps) (default off). For
    /// diagnosing step-size behaviour and for comparing with a `dopri5.f` run step by step.
    pub fn record_steps(mut self, on: bool) -> Self {
        self.record_steps = on;
        self
    }

    /// Checks the options for a problem from `t0` to `tf` with `n` components.
    pub fn validate(&self, t0: f64, tf: f64, n: usize) -> Result<(), Error> {
        let bad = |m: String| Err(Error::InvalidOptions(m));
        if n == 0 {
            return bad("the state has no components".into());
        }
        if !t0.is_finite() || !tf.is_finite() {
            return bad(format!(
                "t0 and tf must be finite, got t0 = {t0}, tf = {tf}"
            ));
        }
        if tf == t0 {
            return bad(format!("tf must differ from t0 (both are {t0})"));
        }
        self.rtol.check("rtol", n)?;
        self.atol.check("atol", n)?;
        if let Some(h) = self.h0
            && !(h.is_finite() && h != 0.0)
        {
            return bad(format!(
                "initial step h0 must be non-zero and finite, got {h}"
            ));
        }
        if let Some(h) = self.max_step
            && !(h.is_finite() && h > 0.0)
        {
            return bad(format!("max_step must be positive and finite, got {h}"));
        }
        if let Some(h) = self.fixed_step
            && !(h.is_finite() && h > 0.0)
        {
            return bad(format!("fixed_step must be positive and finite, got {h}"));
        }
        if self.max_steps == 0 {
            return bad("max_steps must be at least 1".into());
        }
        if !(self.safety > 1e-4 && self.safety < 1.0) {
            return bad(format!("safety must be in (1e-4, 1), got {}", self.safety));
        }
        if !(0.0..=0.2).contains(&self.beta) {
            return bad(format!("beta must be in [0, 0.2], got {}", self.beta));
        }
        if !(self.fac_min > 0.0 && self.fac_min <= 1.0) {
            return bad(format!("fac_min must be in (0, 1], got {}", self.fac_min));
        }
        if !(self.fac_max >= 1.0 && self.fac_max.is_finite()) {
            return bad(format!(
                "fac_max must be finite and at least 1, got {}",
                self.fac_max
            ));
        }
        if !(self.uround > 1e-35 && self.uround < 1.0) {
            return bad(format!("uround must be in (1e-35, 1), got {}", self.uround));
        }
        match &self.output {
            Output::Steps => {}
            Output::Refine(k) => {
                if *k == 0 {
                    return bad("refine must be at least 1".into());
                }
            }
            Output::Times(ts) => {
                let dir = (tf - t0).signum();
                let (lo, hi) = if t0 < tf { (t0, tf) } else { (tf, t0) };
                for (i, t) in ts.iter().enumerate() {
                    if !t.is_finite() || *t < lo || *t > hi {
                        return bad(format!("output time [{i}] = {t} is outside [{t0}, {tf}]"));
                    }
                    if i > 0 && (t - ts[i - 1]) * dir <= 0.0 {
                        return bad(format!(
                            "output times must be strictly sorted in the direction of integration; [{}] = {} then [{i}] = {t}",
                            i - 1,
                            ts[i - 1]
                        ));
                    }
                }
            }
        }
        Ok(())
    }
}
