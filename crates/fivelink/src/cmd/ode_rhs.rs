//! `fivelink ode --rhs "…" --y0 … --tspan …`: MATLAB-style one-liners. The right-hand side is
//! written as exmex expressions over `t`, `y1`..`yn` (1-based, as in MATLAB); `--method
//! ode45` (default) is MATLAB's ode45 count for count ([`dopri::Controller::Matlab`]),
//! `--method dopri5` Hairer's DOPRI5 under the same options ([`dopri::Controller::Hairer`]).

use clap::Args;
use dopri::{Controller, Direction, Event, Ode45Options, ode45_with_events};
use serde::Serialize;

use super::ode_input::{Expr, parse_event, parse_matrix, parse_numbers, parse_rhs};
use super::print_json;
use crate::error::CliError;

/// The one-liner's arguments (with `--rhs`; MATLAB's option names).
#[derive(Debug, Args)]
pub struct RhsArgs {
    /// Right-hand sides over t, y1..yn, one per component, separated by `;` ("y2; -9.8").
    #[arg(long, allow_hyphen_values = true)]
    pub rhs: Option<String>,
    /// Initial state y(t0): numbers separated by commas or spaces, or @FILE.
    #[arg(long, allow_hyphen_values = true)]
    pub y0: Option<String>,
    /// Time span: t0,tf (Refine points per step) or more points (output exactly there), or
    /// @FILE.
    #[arg(long, allow_hyphen_values = true)]
    pub tspan: Option<String>,
    /// ode45 (MATLAB's algorithm, default) or dopri5 (Hairer's).
    #[arg(long, value_enum, default_value_t = Method::Ode45)]
    pub method: Method,
    /// RelTol (default 1e-3).
    #[arg(long, allow_hyphen_values = true)]
    pub rel_tol: Option<f64>,
    /// AbsTol: one number or one per component (default 1e-6).
    #[arg(long, allow_hyphen_values = true)]
    pub abs_tol: Option<String>,
    /// NormControl: the error in the 2-norm of the whole state (ode45 only).
    #[arg(long)]
    pub norm_control: bool,
    /// Refine: output points per step when --tspan has two entries (default 4).
    #[arg(long)]
    pub refine: Option<usize>,
    /// MaxStep (default 0.1·|tf − t0|).
    #[arg(long, allow_hyphen_values = true)]
    pub max_step: Option<f64>,
    /// InitialStep (default: the method's own estimate).
    #[arg(long, allow_hyphen_values = true)]
    pub initial_step: Option<f64>,
    /// NonNegative: components kept ≥ 0, 1-based ("1,3"; ode45 only).
    #[arg(long, allow_hyphen_values = true)]
    pub non_negative: Option<String>,
    /// Constant mass matrix of M y' = f: rows separated by `;`, entries by commas ("a,b;c,d"),
    /// or @FILE (rows on lines).
    #[arg(long, allow_hyphen_values = true)]
    pub mass: Option<String>,
    /// An event `EXPR[:DIR[:terminal]]`, DIR −1 falling, 0 either, 1 rising; repeatable.
    #[arg(long, allow_hyphen_values = true)]
    pub event: Vec<String>,
}

impl RhsArgs {
    /// The first one-liner flag given (other than `--rhs`), to refuse it without `--rhs`.
    pub fn given(&self) -> Option<&'static str> {
        let set = [
            ("--y0", self.y0.is_some()),
            ("--tspan", self.tspan.is_some()),
            ("--method", self.method != Method::Ode45),
            ("--rel-tol", self.rel_tol.is_some()),
            ("--abs-tol", self.abs_tol.is_some()),
            ("--norm-control", self.norm_control),
            ("--refine", self.refine.is_some()),
            ("--max-step", self.max_step.is_some()),
            ("--initial-step", self.initial_step.is_some()),
            ("--non-negative", self.non_negative.is_some()),
            ("--mass", self.mass.is_some()),
            ("--event", !self.event.is_empty()),
        ];
        set.iter().find(|(_, on)| *on).map(|(flag, _)| *flag)
    }
}

/// `--method` of the one-liner.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Method {
    /// MATLAB's ode45, count for count.
    Ode45,
    /// Hairer's DOPRI5 under MATLAB's option names.
    Dopri5,
}

/// ode45's statistics in the JSON, as MATLAB names them.
#[derive(Debug, Serialize)]
pub struct StatsOutput {
    /// Successful steps.
    pub nsteps: usize,
    /// Failed attempts.
    pub nfailed: usize,
    /// Function evaluations.
    pub nfevals: usize,
}

/// A located event in the JSON.
#[derive(Debug, Serialize)]
pub struct EventOutput {
    /// Its time.
    pub t: f64,
    /// The state there.
    pub y: Vec<f64>,
    /// Which `--event` (1-based, in the order given).
    pub index: usize,
}

/// The JSON of the one-liner.
#[derive(Debug, Serialize)]
pub struct RhsOutput {
    /// `ode45` or `dopri5`.
    pub method: &'static str,
    /// Output times.
    pub t: Vec<f64>,
    /// Output states, one row per time.
    pub y: Vec<Vec<f64>>,
    /// MATLAB's counts.
    pub stats: StatsOutput,
    /// Located events in time order.
    pub events: Vec<EventOutput>,
}

/// What an argument requires, as an input error.
fn input(m: impl Into<String>) -> CliError {
    CliError::Input(m.into())
}

/// The flag of a dopri option named at the start of one of its messages (the library names
/// its options, the CLI its flags).
fn flag_for(message: &str) -> String {
    const FLAGS: [(&str, &str); 9] = [
        ("tspan", "--tspan"),
        ("rel_tol", "--rel-tol"),
        ("abs_tol", "--abs-tol"),
        ("norm_control", "--norm-control"),
        ("non_negative", "--non-negative"),
        ("max_step", "--max-step"),
        ("initial_step", "--initial-step"),
        ("refine", "--refine"),
        ("mass", "--mass"),
    ];
    let first = FLAGS
        .iter()
        .filter_map(|(name, flag)| message.find(name).map(|at| (at, *flag)))
        .min();
    match first {
        Some((_, flag)) => format!("{flag}: {message}"),
        None => message.to_owned(),
    }
}

/// The problem of a one-liner, read from its arguments.
struct Problem {
    rhs: Vec<Expr>,
    y0: Vec<f64>,
    tspan: Vec<f64>,
    opts: Ode45Options,
}

/// Builds the options and the problem from the arguments; every error names its argument.
fn build(a: &RhsArgs) -> Result<Problem, CliError> {
    let rhs_text = a.rhs.as_deref().unwrap_or_default();
    let y0 = parse_numbers(
        a.y0.as_deref().ok_or_else(|| input("--rhs needs --y0"))?,
        "--y0",
    )
    .map_err(input)?;
    let tspan = parse_numbers(
        a.tspan
            .as_deref()
            .ok_or_else(|| input("--rhs needs --tspan"))?,
        "--tspan",
    )
    .map_err(input)?;
    let n = y0.len();
    let rhs = parse_rhs(rhs_text, n).map_err(input)?;
    let mut o = match a.method {
        Method::Ode45 => Ode45Options::matlab(),
        Method::Dopri5 => Ode45Options::default().controller(Controller::Hairer),
    };
    if let Some(r) = a.rel_tol {
        o = o.rel_tol(r);
    }
    if let Some(t) = &a.abs_tol {
        let v = parse_numbers(t, "--abs-tol").map_err(input)?;
        o = if v.len() == 1 {
            o.abs_tol(v[0])
        } else {
            o.abs_tol(v)
        };
    }
    if (a.norm_control || a.non_negative.is_some()) && a.method == Method::Dopri5 {
        let flag = if a.norm_control {
            "--norm-control"
        } else {
            "--non-negative"
        };
        return Err(input(format!("{flag} needs --method ode45")));
    }
    o = o.norm_control(a.norm_control);
    if let Some(k) = a.refine {
        o = o.refine(k);
    }
    if let Some(h) = a.max_step {
        o = o.max_step(h);
    }
    if let Some(h) = a.initial_step {
        o = o.initial_step(h);
    }
    if let Some(list) = &a.non_negative {
        let mut idx = Vec::new();
        for v in parse_numbers(list, "--non-negative").map_err(input)? {
            let ok = v.fract() == 0.0 && v >= 1.0 && v <= n as f64;
            if !ok {
                return Err(input(format!(
                    "--non-negative: component {v} is not one of 1..{n}"
                )));
            }
            let i = v as usize - 1;
            if y0[i] < 0.0 {
                return Err(input(format!(
                    "--non-negative: y{} starts negative ({} in --y0)",
                    i + 1,
                    y0[i]
                )));
            }
            idx.push(i);
        }
        o = o.non_negative(idx);
    }
    if let Some(m) = &a.mass {
        let rows = parse_matrix(m, n, "--mass").map_err(input)?;
        o = o.mass(nalgebra::DMatrix::from_row_slice(n, n, &rows));
    }
    Ok(Problem {
        rhs,
        y0,
        tspan,
        opts: o,
    })
}

/// Run the one-liner.
pub fn run(a: &RhsArgs, json: bool) -> Result<(), CliError> {
    let Problem {
        mut rhs,
        y0,
        tspan,
        opts,
    } = build(a)?;
    let n = y0.len();
    let mut specs = Vec::with_capacity(a.event.len());
    for (i, e) in a.event.iter().enumerate() {
        specs.push(parse_event(e, n, i + 1).map_err(input)?);
    }
    let mut events: Vec<Event<'_, Vec<f64>>> = specs
        .iter_mut()
        .map(|s| {
            let (dir, terminal) = (Direction::from_sign(s.direction), s.terminal);
            let expr = &mut s.expr;
            Event::new(move |t, y: &Vec<f64>| expr.eval(t, y))
                .direction(dir)
                .terminal(terminal)
        })
        .collect();
    let f = |t: f64, y: &Vec<f64>, dy: &mut Vec<f64>| {
        for (d, e) in dy.iter_mut().zip(rhs.iter_mut()) {
            *d = e.eval(t, y);
        }
    };
    let sol =
        ode45_with_events(f, &tspan, &y0, &opts.dense(false), &mut events).map_err(
            |e| match e {
                dopri::Error::InvalidOptions(m) => input(flag_for(&m)),
                other => CliError::Failed(other.to_string()),
            },
        )?;
    let s = sol.ode45_stats();
    let out = RhsOutput {
        method: match a.method {
            Method::Ode45 => "ode45",
            Method::Dopri5 => "dopri5",
        },
        t: sol.times().to_vec(),
        y: sol.states().to_vec(),
        stats: StatsOutput {
            nsteps: s.nsteps,
            nfailed: s.nfailed,
            nfevals: s.nfevals,
        },
        events: sol
            .events()
            .iter()
            .map(|h| EventOutput {
                t: h.t,
                y: h.y.clone(),
                index: h.index + 1,
            })
            .collect(),
    };
    if json {
        return print_json(&out);
    }
    let head: Vec<String> = (1..=n)
        .map(|k| format!("{:>24}", format!("y{k}")))
        .collect();
    println!("{:>24} {}", "t", head.join(" "));
    for (t, y) in out.t.iter().zip(&out.y) {
        let row: Vec<String> = y.iter().map(|v| format!("{v:>24e}")).collect();
        println!("{t:>24e} {}", row.join(" "));
    }
    for e in &out.events {
        println!("event {} at t = {:e}, y = {:?}", e.index, e.t, e.y);
    }
    println!("{} successful steps", out.stats.nsteps);
    println!("{} failed attempts", out.stats.nfailed);
    println!("{} function evaluations", out.stats.nfevals);
    Ok(())
}
