//! `fivelink sweep` (issue 7): where does the closed-form gait hold? A 1-D or 2-D grid over
//! any scalar case key ([`gait::case::SCALAR_KEYS`]), each point run through the whole chain —
//! the case value ([`gait::Case::set`], which re-validates), the reduced model (14), its
//! closed form (15) and the computed-torque closed loop (17) on the full model — and summarised
//! by a few [`Metric`]s.
//!
//! * [`parse_vary`] reads one `NAME=START:STOP:N` argument into a [`Vary`].
//! * [`Grid`] is the set of points, in grid order (the first `--vary` is the slow index).
//! * [`evaluate`] computes one point; it never fails — a failure is recorded in
//!   [`PointResult::failure`] with whatever metrics were computed before it.
//! * [`run`] evaluates every point in parallel (rayon) and returns them in grid order, so the
//!   results do not depend on the number of threads (each point is computed independently and
//!   no value is reduced across points).
//! * [`to_csv`] and [`summary_json`] write the results; [`plot`] draws the figure.

pub mod plot;

use std::fmt;
use std::fmt::Write as _;
use std::str::FromStr;

use gait::{Case, ClosedForm, GaitParams, Regime, SimOptions};
use model::{Robot, Vector5};
use rayon::prelude::*;
use serde_json::{Value, json};

/// Most points one sweep may have (a 1000 × 1000 grid): a guard against a typo in `N`.
pub const MAX_POINTS: usize = 1_000_000;

/// One `--vary NAME=START:STOP:N`: `n` equally spaced values from `start` to `stop` inclusive
/// (`n = 1` gives `start` only).
#[derive(Clone, Debug, PartialEq)]
pub struct Vary {
    /// The case key, e.g. `gait.period` or `robot.mass[3]` (see [`gait::Case::set`]).
    pub name: String,
    /// First value.
    pub start: f64,
    /// Last value.
    pub stop: f64,
    /// Number of values, at least 1.
    pub n: usize,
}

impl Vary {
    /// The `k`-th value: `start + (stop − start) k / (n − 1)`, with the last one exactly `stop`.
    pub fn value(&self, k: usize) -> f64 {
        if self.n <= 1 || k == 0 {
            self.start
        } else if k + 1 >= self.n {
            self.stop
        } else {
            self.start + (self.stop - self.start) * (k as f64) / ((self.n - 1) as f64)
        }
    }

    /// All `n` values.
    pub fn values(&self) -> Vec<f64> {
        (0..self.n).map(|k| self.value(k)).collect()
    }
}

/// Why a `--vary` or `--metric` argument is not usable; the message names the argument.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum SweepInputError {
    /// The text is not `NAME=START:STOP:N`.
    #[error("--vary {arg:?}: expected NAME=START:STOP:N, e.g. gait.period=0.5:2:50 ({reason})")]
    Malformed {
        /// The argument as given.
        arg: String,
        /// What is wrong with it.
        reason: String,
    },
    /// NAME is not a scalar case key.
    #[error("--vary {arg:?}: unknown parameter {name:?}: {reason}")]
    UnknownName {
        /// The argument as given.
        arg: String,
        /// The name.
        name: String,
        /// The case crate's message (lists the accepted keys).
        reason: String,
    },
    /// START or STOP is not a finite number.
    #[error("--vary {arg:?}: {which} {value:?} is not a finite number")]
    NotFinite {
        /// The argument as given.
        arg: String,
        /// `START` or `STOP`.
        which: &'static str,
        /// The text found.
        value: String,
    },
    /// N is not an integer ≥ 1.
    #[error("--vary {arg:?}: N {value:?} must be an integer >= 1")]
    BadCount {
        /// The argument as given.
        arg: String,
        /// The text found.
        value: String,
    },
    /// No `--vary` at all.
    #[error("--vary: at least one NAME=START:STOP:N is required")]
    NoVary,
    /// More than two `--vary`.
    #[error("--vary: at most two may be given (a 1-D or 2-D grid), got {count}")]
    TooMany {
        /// How many were given.
        count: usize,
    },
    /// The same parameter (or overlapping ones, `robot.mass` and `robot.mass[1]`) twice.
    #[error("--vary {second:?}: the parameter is already varied by --vary {first:?}")]
    Duplicate {
        /// The first name.
        first: String,
        /// The second name.
        second: String,
    },
    /// The grid has more than [`MAX_POINTS`] points.
    #[error("--vary: the grid has {points} points, more than the limit of {MAX_POINTS}")]
    TooLarge {
        /// Number of points.
        points: usize,
    },
    /// `--metric` is not one of [`Metric::ALL`].
    #[error("--metric {given:?}: unknown metric (expected one of: {})", Metric::names().join(", "))]
    UnknownMetric {
        /// The name given.
        given: String,
    },
}

/// Parses `NAME=START:STOP:N`, checking NAME against [`gait::Case::get`] on `case`.
pub fn parse_vary(arg: &str, case: &Case) -> Result<Vary, SweepInputError> {
    let malformed = |reason: &str| SweepInputError::Malformed {
        arg: arg.to_owned(),
        reason: reason.to_owned(),
    };
    let (name, range) = arg.split_once('=').ok_or_else(|| malformed("no '='"))?;
    let name = name.trim();
    if name.is_empty() {
        return Err(malformed("empty NAME"));
    }
    let parts: Vec<&str> = range.split(':').map(str::trim).collect();
    if parts.len() != 3 {
        return Err(malformed(&format!(
            "{} ':'-separated fields after '=', expected 3",
            parts.len()
        )));
    }
    if let Err(e) = case.get(name) {
        return Err(SweepInputError::UnknownName {
            arg: arg.to_owned(),
            name: name.to_owned(),
            reason: e.to_string(),
        });
    }
    let number = |which: &'static str, s: &str| -> Result<f64, SweepInputError> {
        match s.parse::<f64>() {
            Ok(v) if v.is_finite() => Ok(v),
            _ => Err(SweepInputError::NotFinite {
                arg: arg.to_owned(),
                which,
                value: s.to_owned(),
            }),
        }
    };
    let start = number("START", parts[0])?;
    let stop = number("STOP", parts[1])?;
    let n = match parts[2].parse::<usize>() {
        Ok(n) if n >= 1 => n,
        _ => {
            return Err(SweepInputError::BadCount {
                arg: arg.to_owned(),
                value: parts[2].to_owned(),
            });
        }
    };
    Ok(Vary {
        name: name.to_owned(),
        start,
        stop,
        n,
    })
}

/// Whether two keys change the same value: equal, or one is a whole array (`robot.mass`) and
/// the other one of its entries (`robot.mass[1]`).
fn overlaps(a: &str, b: &str) -> bool {
    let base = |s: &str| s.split('[').next().unwrap_or(s).trim().to_owned();
    let (ba, bb) = (base(a), base(b));
    let norm = |s: &str| s.chars().filter(|c| !c.is_whitespace()).collect::<String>();
    ba == bb && (norm(a) == norm(b) || !a.contains('[') || !b.contains('['))
}

/// The grid of a sweep: one or two [`Vary`]s.
#[derive(Clone, Debug, PartialEq)]
pub struct Grid {
    /// The varied parameters, in the order given; the first is the slow index of
    /// [`Grid::point`] (and the x axis of the heat map).
    pub vary: Vec<Vary>,
}

impl Grid {
    /// Parses the `--vary` arguments (one or two, distinct, at most [`MAX_POINTS`] points).
    pub fn parse(args: &[String], case: &Case) -> Result<Grid, SweepInputError> {
        if args.is_empty() {
            return Err(SweepInputError::NoVary);
        }
        if args.len() > 2 {
            return Err(SweepInputError::TooMany { count: args.len() });
        }
        let mut vary: Vec<Vary> = Vec::with_capacity(args.len());
        for a in args {
            let v = parse_vary(a, case)?;
            if let Some(prev) = vary.iter().find(|p| overlaps(&p.name, &v.name)) {
                return Err(SweepInputError::Duplicate {
                    first: prev.name.clone(),
                    second: v.name.clone(),
                });
            }
            vary.push(v);
        }
        let grid = Grid { vary };
        let points = grid
            .vary
            .iter()
            .try_fold(1usize, |acc, v| acc.checked_mul(v.n))
            .unwrap_or(usize::MAX);
        if points > MAX_POINTS {
            return Err(SweepInputError::TooLarge { points });
        }
        Ok(grid)
    }

    /// Number of points.
    pub fn len(&self) -> usize {
        self.vary.iter().map(|v| v.n).product()
    }

    /// Whether the grid has no point (never, for a parsed grid).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Grid indices of point `k` (row-major: the first `--vary` is the slow index).
    pub fn index(&self, k: usize) -> Vec<usize> {
        let mut idx = vec![0; self.vary.len()];
        let mut rest = k;
        for (d, v) in self.vary.iter().enumerate().rev() {
            idx[d] = rest % v.n;
            rest /= v.n;
        }
        idx
    }

    /// The varied values at point `k`.
    pub fn point(&self, k: usize) -> Vec<f64> {
        self.index(k)
            .iter()
            .zip(&self.vary)
            .map(|(&i, v)| v.value(i))
            .collect()
    }
}

/// A number reported per point (`--metric` chooses the one plotted).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Metric {
    /// max over the step of |U1(t)|, N m: the residual of Assumption 1 (5), U1 = 0.
    MaxAbsU1,
    /// max over the step and the five joints of |U_i(t)|, N m.
    MaxAbsU,
    /// min over the step of the swing-ankle height y of h(θd(t)) (1), m; the stance ankle is at
    /// y = 0, so a negative value means the designed swing foot goes through the ground.
    MinFootHeight,
    /// x of the swing ankle h(θd(tf)) at the end of the step, m: the distance between the feet
    /// at the end of the step (stance ankle at x = 0).
    StepLength,
    /// max over the step and the joints of |θ_i(t) − θd,i(t)| in the closed loop, rad.
    MaxTrackingError,
}

impl Metric {
    /// Every metric, in CSV column order.
    pub const ALL: [Metric; 5] = [
        Metric::MaxAbsU1,
        Metric::MaxAbsU,
        Metric::MinFootHeight,
        Metric::StepLength,
        Metric::MaxTrackingError,
    ];

    /// The name used by `--metric`, the CSV header and the JSON keys.
    pub fn name(self) -> &'static str {
        match self {
            Metric::MaxAbsU1 => "max_abs_u1",
            Metric::MaxAbsU => "max_abs_u",
            Metric::MinFootHeight => "min_foot_height",
            Metric::StepLength => "step_length",
            Metric::MaxTrackingError => "max_tracking_error",
        }
    }

    /// Every name, in [`Metric::ALL`] order.
    pub fn names() -> Vec<&'static str> {
        Metric::ALL.iter().map(|m| m.name()).collect()
    }

    /// A readable label for figures.
    pub fn label(self) -> &'static str {
        match self {
            Metric::MaxAbsU1 => "max |U₁|",
            Metric::MaxAbsU => "max |U|",
            Metric::MinFootHeight => "min swing-ankle height",
            Metric::StepLength => "step length",
            Metric::MaxTrackingError => "max tracking error",
        }
    }

    /// The unit.
    pub fn unit(self) -> &'static str {
        match self {
            Metric::MaxAbsU1 | Metric::MaxAbsU => "N m",
            Metric::MinFootHeight | Metric::StepLength => "m",
            Metric::MaxTrackingError => "rad",
        }
    }

    /// Whether the metric is a magnitude (≥ 0, may span decades: log colour scale when it does).
    pub fn is_magnitude(self) -> bool {
        matches!(
            self,
            Metric::MaxAbsU1 | Metric::MaxAbsU | Metric::MaxTrackingError
        )
    }

    /// The metric's value in a result.
    pub fn of(self, r: &PointResult) -> Option<f64> {
        match self {
            Metric::MaxAbsU1 => r.max_abs_u1,
            Metric::MaxAbsU => r.max_abs_u,
            Metric::MinFootHeight => r.min_foot_height,
            Metric::StepLength => r.step_length,
            Metric::MaxTrackingError => r.max_tracking_error,
        }
    }
}

impl fmt::Display for Metric {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Metric {
    type Err = SweepInputError;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Metric::ALL
            .into_iter()
            .find(|m| m.name() == s.trim())
            .ok_or_else(|| SweepInputError::UnknownMetric {
                given: s.to_owned(),
            })
    }
}

/// The unit of a case key, for axis labels ("" when dimensionless or unknown).
pub fn key_unit(key: &str) -> &'static str {
    match key.split('[').next().unwrap_or(key) {
        "gait.period" | "gait.t0" | "gait.tf" => "s",
        "gait.alpha" | "gait.theta10" | "gait.theta1f" | "control.initial_offset" => "rad",
        "robot.mass" => "kg",
        "robot.length" | "robot.com" => "m",
        "robot.inertia" => "kg m²",
        "robot.gravity" => "m/s²",
        "control.kp" => "1/s²",
        "control.kv" => "1/s",
        _ => "",
    }
}

/// How much work one point does.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PointOptions {
    /// Passed to [`gait::simulate_with`]; the sweep keeps no series (`samples = 0`).
    pub sim: SimOptions,
    /// Intervals of the uniform grid on [t0, tf] on which the swing-ankle height is scanned
    /// before its minimum is refined by a golden-section search.
    pub foot_intervals: usize,
}

impl Default for PointOptions {
    /// The sweep's cheaper settings: no series (`samples = 0`), the maxima scanned at the step
    /// ends only (`per_step = 1`, gait's default is 4) before gait's golden-section refinement
    /// of each max |U_i|, and 100 foot intervals.
    ///
    /// Measured on a 20 × 20 (period, α) grid at 1e-8 (README, sweep section): max |U1| and max |U| agree
    /// with `per_step = 4` to 3e-12 relative (the refinement finds the same maxima); the
    /// tracking error, which at zero initial offset is integrator noise of a few 1e-9 rad, is
    /// then sampled at the step ends only (it differs by up to 4e-9 rad absolute). This saves
    /// about 25 % of the time of a point.
    fn default() -> Self {
        PointOptions {
            sim: SimOptions {
                samples: 0,
                per_step: 1,
            },
            foot_intervals: 100,
        }
    }
}

/// The outcome at one grid point. Metrics computed before a failure are kept (e.g. the
/// closed-form metrics when only the closed-loop integration failed); the rest are `None`.
#[derive(Clone, Debug, PartialEq)]
pub struct PointResult {
    /// Grid indices (one per `--vary`).
    pub index: Vec<usize>,
    /// The varied values.
    pub values: Vec<f64>,
    /// [`Metric::MaxAbsU1`].
    pub max_abs_u1: Option<f64>,
    /// [`Metric::MaxAbsU`].
    pub max_abs_u: Option<f64>,
    /// [`Metric::MinFootHeight`].
    pub min_foot_height: Option<f64>,
    /// [`Metric::StepLength`].
    pub step_length: Option<f64>,
    /// [`Metric::MaxTrackingError`].
    pub max_tracking_error: Option<f64>,
    /// The regime of the closed form (15), if it was solved.
    pub regime: Option<Regime>,
    /// The first failure, one line, if any: an invalid case value, an ill-posed reduced model,
    /// an integrator or dynamics failure of the closed loop.
    pub failure: Option<String>,
}

fn one_line(s: &str) -> String {
    s.lines()
        .map(str::trim)
        .filter(|l| !l.is_empty())
        .collect::<Vec<_>>()
        .join(" ")
}

/// Applies the values to a copy of the case. Each [`Case::set`] re-validates the whole case;
/// when two coupled keys are varied (`gait.t0` and `gait.tf`) the first order may pass through
/// an invalid intermediate case, so the reverse order is tried before the point is declared
/// invalid (the error reported is that of the given order).
pub fn apply(case: &Case, names: &[&str], values: &[f64]) -> Result<Case, String> {
    let try_order = |order: &mut dyn Iterator<Item = usize>| -> Result<Case, String> {
        let mut c = case.clone();
        for k in order {
            c.set(names[k], values[k])
                .map_err(|e| one_line(&e.to_string()))?;
        }
        Ok(c)
    };
    match try_order(&mut (0..names.len())) {
        Ok(c) => Ok(c),
        Err(e) if names.len() > 1 => try_order(&mut (0..names.len()).rev()).map_err(|_| e),
        Err(e) => Err(e),
    }
}

/// Golden-section search for the minimum of `f` on [a, b]; returns the smallest value seen.
fn golden_min(mut a: f64, mut b: f64, f: impl Fn(f64) -> f64) -> f64 {
    const INV_PHI: f64 = 0.618_033_988_749_894_8;
    let mut c = b - INV_PHI * (b - a);
    let mut d = a + INV_PHI * (b - a);
    let (mut fc, mut fd) = (f(c), f(d));
    // 30 reductions shrink the bracket (≤ 2/200 of the step) by 0.618^30 ≈ 5e-7: the height is
    // quadratic at an interior minimum, so its value is then exact to ~1e-15 m.
    for _ in 0..30 {
        if fc < fd {
            b = d;
            d = c;
            fd = fc;
            c = b - INV_PHI * (b - a);
            fc = f(c);
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + INV_PHI * (b - a);
            fd = f(d);
        }
    }
    fc.min(fd)
}

/// The foot metrics of the designed gait θd(t): (min over [t0, tf] of the swing-ankle height,
/// x of the swing ankle at tf).
pub fn foot_metrics(
    robot: &Robot,
    cf: &ClosedForm,
    gait: &GaitParams,
    intervals: usize,
) -> (f64, f64) {
    let asm = gait::Assumptions::new(gait);
    let theta_d = |t: f64| -> Vector5 {
        let (th, dth, ddth) = cf.eval(t);
        asm.apply(t, th, dth, ddth).0
    };
    let height = |t: f64| robot.foot(&theta_d(t)).y;
    let (t0, tf) = (gait.t0, gait.tf);
    let n = intervals.max(2);
    let time = |k: usize| {
        if k == n {
            tf
        } else {
            t0 + (tf - t0) * (k as f64) / (n as f64)
        }
    };
    let (mut kmin, mut ymin) = (0usize, f64::INFINITY);
    for k in 0..=n {
        let y = height(time(k));
        if y < ymin || (k == 0 && y.is_nan()) {
            (kmin, ymin) = (k, y);
        }
    }
    let (a, b) = (time(kmin.saturating_sub(1)), time((kmin + 1).min(n)));
    let refined = golden_min(a, b, height);
    let step = robot.foot(&theta_d(tf)).x;
    (ymin.min(refined), step)
}

/// Evaluates one point: apply `values` to `names` of `case`, reduce, solve (15), compute the
/// foot metrics on θd(t), run the closed loop. Never fails; see [`PointResult::failure`].
pub fn evaluate(
    case: &Case,
    names: &[&str],
    index: Vec<usize>,
    values: Vec<f64>,
    opts: &PointOptions,
) -> PointResult {
    let mut r = PointResult {
        index,
        values,
        max_abs_u1: None,
        max_abs_u: None,
        min_foot_height: None,
        step_length: None,
        max_tracking_error: None,
        regime: None,
        failure: None,
    };
    let fail = |mut r: PointResult, e: String| {
        r.failure = Some(e);
        r
    };
    let c = match apply(case, names, &r.values) {
        Ok(c) => c,
        Err(e) => return fail(r, e),
    };
    let robot = match c.robot() {
        Ok(robot) => robot,
        Err(e) => return fail(r, one_line(&e.to_string())),
    };
    let cf = match gait::reduce(&robot, &c.gait).and_then(|red| ClosedForm::solve(&red, &c.gait)) {
        Ok(cf) => cf,
        Err(e) => return fail(r, one_line(&e.to_string())),
    };
    r.regime = Some(cf.regime());
    let (h, step) = foot_metrics(&robot, &cf, &c.gait, opts.foot_intervals);
    r.min_foot_height = Some(h).filter(|v| v.is_finite());
    r.step_length = Some(step).filter(|v| v.is_finite());
    match gait::simulate_with(&c, &opts.sim) {
        Ok(sim) => {
            let u = sim.report.max_abs_u;
            r.max_abs_u1 = Some(u[0]);
            r.max_abs_u = Some(u.iter().copied().fold(0.0, f64::max));
            r.max_tracking_error = Some(sim.report.max_tracking_error);
            r
        }
        Err(e) => fail(r, one_line(&e.to_string())),
    }
}

/// Evaluates every point of the grid in parallel on rayon's global pool, calling `progress`
/// once per finished point (from any thread). The results are in grid order.
pub fn run(
    case: &Case,
    grid: &Grid,
    opts: &PointOptions,
    progress: &(dyn Fn() + Sync),
) -> Vec<PointResult> {
    let names: Vec<&str> = grid.vary.iter().map(|v| v.name.as_str()).collect();
    (0..grid.len())
        .into_par_iter()
        .map(|k| {
            let r = evaluate(case, &names, grid.index(k), grid.point(k), opts);
            progress();
            r
        })
        .collect()
}

/// How many results have a failure.
pub fn failures(results: &[PointResult]) -> usize {
    results.iter().filter(|r| r.failure.is_some()).count()
}

fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_owned()
    }
}

/// A number in its shortest round-trip form, with an exponent when very large or small
/// (`1e-300`, `2.9e-9`, `0.5`, `1.0`): Rust's `Debug` form of f64.
fn num(x: f64) -> String {
    format!("{x:?}")
}

fn opt(v: Option<f64>) -> String {
    v.map(num).unwrap_or_default()
}

/// The results as CSV: header = the varied keys, every [`Metric`] name, `regime`, `failure`;
/// one row per point in grid order. Numbers are written in Rust's shortest round-trip form
/// (`Debug`, so `1e-300` rather than 300 zeros); a
/// missing value is an empty field; `failure` is quoted when it holds a comma.
pub fn to_csv(grid: &Grid, results: &[PointResult]) -> String {
    let mut out = String::new();
    let mut header: Vec<String> = grid.vary.iter().map(|v| csv_field(&v.name)).collect();
    header.extend(Metric::names().into_iter().map(str::to_owned));
    header.push("regime".into());
    header.push("failure".into());
    out.push_str(&header.join(","));
    out.push('\n');
    for r in results {
        let mut row: Vec<String> = r.values.iter().copied().map(num).collect();
        row.extend(Metric::ALL.iter().map(|m| opt(m.of(r))));
        row.push(r.regime.map(|g| g.name().to_owned()).unwrap_or_default());
        row.push(r.failure.as_deref().map(csv_field).unwrap_or_default());
        let _ = write!(out, "{}", row.join(","));
        out.push('\n');
    }
    out
}

/// The sweep summary (stdout with `--json`, and `sweep.json`): the grid, the tolerances, the
/// plotted metric, the failure count and one object per point in grid order. Deterministic:
/// no timing, so runs on any number of threads give the same text.
pub fn summary_json(case: &Case, grid: &Grid, metric: Metric, results: &[PointResult]) -> Value {
    let vary: Vec<Value> = grid
        .vary
        .iter()
        .map(|v| {
            json!({
                "name": v.name, "start": v.start, "stop": v.stop, "n": v.n, "values": v.values(),
            })
        })
        .collect();
    let points: Vec<Value> = results
        .iter()
        .map(|r| {
            let mut obj = serde_json::Map::new();
            obj.insert("index".into(), json!(r.index));
            let values: serde_json::Map<String, Value> = grid
                .vary
                .iter()
                .zip(&r.values)
                .map(|(v, x)| (v.name.clone(), json!(x)))
                .collect();
            obj.insert("values".into(), Value::Object(values));
            for m in Metric::ALL {
                obj.insert(m.name().into(), json!(m.of(r)));
            }
            obj.insert("regime".into(), json!(r.regime.map(Regime::name)));
            obj.insert("failure".into(), json!(r.failure));
            Value::Object(obj)
        })
        .collect();
    json!({
        "vary": vary,
        "shape": grid.vary.iter().map(|v| v.n).collect::<Vec<_>>(),
        "metric": metric.name(),
        "solver": { "rtol": case.solver.rtol, "atol": case.solver.atol },
        "points": results.len(),
        "failures": failures(results),
        "results": points,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn case() -> Case {
        Case::default()
    }

    #[test]
    fn parses_a_vary_and_spaces_values_inclusively() {
        let v = parse_vary("gait.period=0.5:2:4", &case()).unwrap();
        assert_eq!(v.name, "gait.period");
        assert_eq!(v.n, 4);
        let vals = v.values();
        // 0.5 + 1.5 k / 3: exact to rounding (1e-15); the ends are exact by construction.
        for (a, b) in vals.iter().zip([0.5, 1.0, 1.5, 2.0]) {
            assert!((a - b).abs() < 1e-15, "{a} vs {b}");
        }
        assert_eq!(vals[3].to_bits(), 2.0f64.to_bits());
        let one = parse_vary("robot.mass[3]= 7 : 9 : 1", &case()).unwrap();
        assert_eq!(one.values().len(), 1);
        assert_eq!(one.values()[0].to_bits(), 7.0f64.to_bits());
    }

    #[test]
    fn rejects_malformed_varies_naming_the_argument() {
        let c = case();
        let err = |s: &str| parse_vary(s, &c).unwrap_err();
        assert!(matches!(
            err("gait.period"),
            SweepInputError::Malformed { .. }
        ));
        assert!(matches!(
            err("gait.period=1:2"),
            SweepInputError::Malformed { .. }
        ));
        assert!(matches!(err("=1:2:3"), SweepInputError::Malformed { .. }));
        assert!(matches!(
            err("gait.perio=1:2:3"),
            SweepInputError::UnknownName { .. }
        ));
        assert!(matches!(
            err("gait.projection=1:2:3"),
            SweepInputError::UnknownName { .. }
        ));
        assert!(matches!(
            err("robot.mass[7]=1:2:3"),
            SweepInputError::UnknownName { .. }
        ));
        assert!(matches!(
            err("gait.period=nan:2:3"),
            SweepInputError::NotFinite { which: "START", .. }
        ));
        assert!(matches!(
            err("gait.period=1:inf:3"),
            SweepInputError::NotFinite { which: "STOP", .. }
        ));
        assert!(matches!(
            err("gait.period=1:x:3"),
            SweepInputError::NotFinite { which: "STOP", .. }
        ));
        assert!(matches!(
            err("gait.period=1:2:0"),
            SweepInputError::BadCount { .. }
        ));
        assert!(matches!(
            err("gait.period=1:2:-3"),
            SweepInputError::BadCount { .. }
        ));
        assert!(matches!(
            err("gait.period=1:2:2.5"),
            SweepInputError::BadCount { .. }
        ));
        let msg = err("gait.perio=1:2:3").to_string();
        assert!(
            msg.contains("--vary") && msg.contains("gait.perio"),
            "{msg}"
        );
    }

    #[test]
    fn grid_rejects_none_too_many_and_duplicates() {
        let c = case();
        let s = |v: &[&str]| v.iter().map(|x| x.to_string()).collect::<Vec<_>>();
        assert_eq!(Grid::parse(&[], &c).unwrap_err(), SweepInputError::NoVary);
        let three = s(&["gait.period=1:2:2", "gait.alpha=0:1:2", "gait.tf=1:2:2"]);
        assert_eq!(
            Grid::parse(&three, &c).unwrap_err(),
            SweepInputError::TooMany { count: 3 }
        );
        for pair in [
            ["gait.alpha=0:1:2", "gait.alpha=0:2:2"],
            ["robot.mass=1:2:2", "robot.mass[1]=1:2:2"],
            ["robot.mass[1]=1:2:2", "robot.mass[ 1]=1:2:2"],
        ] {
            assert!(
                matches!(
                    Grid::parse(&s(&pair), &c),
                    Err(SweepInputError::Duplicate { .. })
                ),
                "{pair:?}"
            );
        }
        assert!(Grid::parse(&s(&["robot.mass[1]=1:2:2", "robot.mass[2]=1:2:2"]), &c).is_ok());
        let big = s(&["gait.period=1:2:1001", "gait.alpha=0:1:1000"]);
        assert!(matches!(
            Grid::parse(&big, &c),
            Err(SweepInputError::TooLarge { .. })
        ));
    }

    #[test]
    fn grid_order_has_the_first_vary_slow() {
        let c = case();
        let g = Grid::parse(&["gait.period=1:2:2".into(), "gait.alpha=0:1:3".into()], &c).unwrap();
        assert_eq!(g.len(), 6);
        assert_eq!(g.index(0), vec![0, 0]);
        assert_eq!(g.index(1), vec![0, 1]);
        assert_eq!(g.index(3), vec![1, 0]);
        assert_eq!(g.index(5), vec![1, 2]);
    }

    #[test]
    fn metric_names_round_trip_and_unknown_is_an_error() {
        for m in Metric::ALL {
            assert_eq!(m.name().parse::<Metric>().unwrap(), m);
        }
        let e = "max_u1".parse::<Metric>().unwrap_err().to_string();
        assert!(e.contains("--metric") && e.contains("max_abs_u1"), "{e}");
    }

    #[test]
    fn coupled_keys_are_applied_in_a_valid_order() {
        // t0 = 2, tf = 3 from [0, 1]: setting t0 first passes through tf ≤ t0 (invalid).
        let c = apply(&case(), &["gait.t0", "gait.tf"], &[2.0, 3.0]).unwrap();
        assert_eq!(c.gait.t0.to_bits(), 2.0f64.to_bits());
        assert_eq!(c.gait.tf.to_bits(), 3.0f64.to_bits());
        let e = apply(&case(), &["gait.t0", "gait.tf"], &[3.0, 2.0]).unwrap_err();
        assert!(e.contains("gait.tf"), "{e}");
    }

    #[test]
    fn an_integrator_failure_keeps_the_closed_form_metrics() {
        // rtol = atol = 1e-300 is a valid case (both in (0, 1)) that no step size can meet:
        // the integrator gives up, the closed form (15) was already solved.
        let names = ["solver.rtol", "solver.atol"];
        let r = evaluate(
            &case(),
            &names,
            vec![0, 0],
            vec![1e-300, 1e-300],
            &PointOptions::default(),
        );
        assert!(
            r.failure
                .as_deref()
                .is_some_and(|f| f.contains("closed loop")),
            "{r:?}"
        );
        assert!(r.regime.is_some() && r.min_foot_height.is_some() && r.step_length.is_some());
        assert!(r.max_abs_u1.is_none() && r.max_tracking_error.is_none());
    }

    #[test]
    fn an_invalid_point_is_a_recorded_failure() {
        let r = evaluate(
            &case(),
            &["gait.period"],
            vec![0],
            vec![-1.0],
            &PointOptions::default(),
        );
        assert!(
            r.failure
                .as_deref()
                .is_some_and(|f| f.contains("gait.period")),
            "{r:?}"
        );
        assert!(r.max_abs_u1.is_none() && r.regime.is_none());
    }
}
