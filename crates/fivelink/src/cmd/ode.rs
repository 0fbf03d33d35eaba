//! `fivelink ode`: integrate a reference problem with the Dormand–Prince integrator, or (with
//! `--rhs`) a MATLAB-style one-liner ([`super::ode_rhs`]).

use clap::Args;
use dopri::problems::{self, Problem};
use serde::Serialize;

use super::print_json;
use crate::error::CliError;

/// Arguments of `fivelink ode`.
#[derive(Debug, Args)]
pub struct OdeArgs {
    /// Problem: arenstorf | vdp | cosine-decay | harmonic | kepler (or --rhs instead).
    #[arg(required_unless_present = "rhs", conflicts_with = "rhs")]
    pub problem: Option<String>,
    /// Relative tolerance.
    #[arg(
        long,
        default_value_t = 1e-6,
        allow_negative_numbers = true,
        conflicts_with = "rhs"
    )]
    pub rtol: f64,
    /// Absolute tolerance.
    #[arg(
        long,
        default_value_t = 1e-6,
        allow_negative_numbers = true,
        conflicts_with = "rhs"
    )]
    pub atol: f64,
    /// Initial step (default: Hairer's heuristic).
    #[arg(long, allow_negative_numbers = true, conflicts_with = "rhs")]
    pub h0: Option<f64>,
    /// Final time (default: the problem's own).
    #[arg(long, allow_hyphen_values = true, conflicts_with = "rhs")]
    pub tf: Option<f64>,
    /// ε of vdp.
    #[arg(long, conflicts_with = "rhs")]
    pub eps: Option<f64>,
    /// Eccentricity of kepler.
    #[arg(long, conflicts_with = "rhs")]
    pub ecc: Option<f64>,
    /// Arithmetic of the steps: `hairer` (dopri5.f bit for bit) or `fast` (~23 % less time on
    /// small systems; may take other steps where rounding decides them).
    #[arg(long, value_enum, default_value_t = ArithmeticArg::Hairer, conflicts_with = "rhs")]
    pub arithmetic: ArithmeticArg,
    /// Run Hairer's stiffness test every N accepted steps (NSTIFF; 0 never).
    #[arg(long, default_value_t = 1000, conflicts_with = "rhs")]
    pub nstiff: usize,
    /// Also list every attempted step (t, h, err, accepted, h_new, h·λ): JSON key `steps`.
    #[arg(long, conflicts_with = "rhs")]
    pub steps: bool,
    /// The one-liner form: `--rhs "y2; -9.8" --y0 0,20 --tspan 0,30` and MATLAB's options.
    #[command(flatten)]
    pub one_liner: super::ode_rhs::RhsArgs,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
}

/// `--arithmetic` of `fivelink ode` (see [`dopri::Arithmetic`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum ArithmeticArg {
    /// `dopri5.f`'s operations in its order ([`dopri::Arithmetic::Hairer`]).
    Hairer,
    /// Arranged for speed ([`dopri::Arithmetic::Fast`]).
    Fast,
    /// Arranged for speed, the same bits on every CPU ([`dopri::Arithmetic::FastPortable`]).
    FastPortable,
}

impl From<ArithmeticArg> for dopri::Arithmetic {
    fn from(a: ArithmeticArg) -> Self {
        match a {
            ArithmeticArg::Hairer => dopri::Arithmetic::Hairer,
            ArithmeticArg::Fast => dopri::Arithmetic::Fast,
            ArithmeticArg::FastPortable => dopri::Arithmetic::FastPortable,
        }
    }
}

/// The JSON of `fivelink ode` (the README's JSON keys).
#[derive(Debug, Serialize)]
pub struct OdeOutput {
    /// Problem name.
    pub problem: String,
    /// Right-hand-side evaluations.
    pub nfev: usize,
    /// Steps (accepted + rejected).
    pub nstep: usize,
    /// Accepted steps.
    pub naccept: usize,
    /// Rejected steps.
    pub nreject: usize,
    /// Final time.
    pub t: f64,
    /// Final state.
    pub y: Vec<f64>,
    /// Exact final state where the problem has one.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub exact: Option<Vec<f64>>,
    /// Where Hairer's stiffness test fired (a warning; the integration went on), if it did.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stiff_at: Option<f64>,
    /// Every time the stiffness test fired (dopri5.f warns each time), if it did.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub stiff_warnings: Vec<f64>,
    /// Every attempted step, with `--steps`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub steps: Option<Vec<StepOutput>>,
}

/// One attempted step in `fivelink ode --steps` (see [`dopri::StepRecord`]).
#[derive(Debug, Serialize)]
pub struct StepOutput {
    /// Start of the step.
    pub t: f64,
    /// Its size.
    pub h: f64,
    /// Hairer's error norm (accepted when ≤ 1).
    pub err: f64,
    /// Whether it was accepted.
    pub accepted: bool,
    /// Hairer's proposed next size `HNEW`.
    pub h_new: f64,
    /// The stiffness estimate h·λ where the test ran.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub h_lambda: Option<f64>,
}

/// The problem names `fivelink ode` accepts (`van-der-pol` and `cosine_decay` are accepted
/// too).
pub const PROBLEMS: [&str; 5] = ["arenstorf", "vdp", "cosine-decay", "harmonic", "kepler"];

/// Solves one reference problem to its end (no dense output) and keeps what `fivelink ode`
/// prints.
fn solve_one<const N: usize, P: Problem<N>>(
    p: &P,
    opts: &dopri::Options,
    with_steps: bool,
) -> Result<OdeOutput, dopri::Error> {
    let sol = problems::solve(p, &opts.clone().dense(false))?;
    let (t, y) = sol.last();
    let stats = sol.stats();
    Ok(OdeOutput {
        problem: p.name().to_string(),
        nfev: stats.nfev,
        nstep: stats.nstep,
        naccept: stats.naccept,
        nreject: stats.nreject,
        t,
        y: y.to_vec(),
        exact: p.exact(t).map(|v| v.to_vec()),
        stiff_at: sol.stiff_at(),
        stiff_warnings: sol.stiff_warnings().to_vec(),
        steps: with_steps.then(|| {
            sol.steps()
                .iter()
                .map(|s| StepOutput {
                    t: s.t,
                    h: s.h,
                    err: s.err,
                    accepted: s.accepted,
                    h_new: s.h_new,
                    h_lambda: s.h_lambda,
                })
                .collect()
        }),
    })
}

/// Solves the problem `args.problem` (one of [`PROBLEMS`]) with its `--tf`, `--eps`, `--ecc`
/// and the integrator options `opts`.
pub fn solve_named(args: &OdeArgs, opts: &dopri::Options) -> Result<OdeOutput, dopri::Error> {
    let steps = args.steps;
    match args.problem.as_deref().unwrap_or_default() {
        "arenstorf" => solve_one(&problems::Arenstorf::new(args.tf)?, opts, steps),
        "vdp" | "van-der-pol" => {
            solve_one(&problems::VanDerPol::new(args.eps, args.tf)?, opts, steps)
        }
        "cosine-decay" | "cosine_decay" => {
            solve_one(&problems::CosineDecay::new(args.tf)?, opts, steps)
        }
        "harmonic" => solve_one(&problems::Harmonic::new(args.tf)?, opts, steps),
        "kepler" => solve_one(&problems::Kepler::new(args.ecc, args.tf)?, opts, steps),
        other => Err(dopri::Error::InvalidOptions(format!(
            "unknown problem `{other}`; expected one of {}",
            PROBLEMS.join(", ")
        ))),
    }
}

/// Run `fivelink ode`.
pub fn run(args: &OdeArgs) -> Result<(), CliError> {
    if args.one_liner.rhs.is_some() {
        return super::ode_rhs::run(&args.one_liner, args.json);
    }
    if let Some(flag) = args.one_liner.given() {
        return Err(CliError::Input(format!(
            "{flag} belongs to the one-liner form: give --rhs (or drop {flag} for a named problem)"
        )));
    }
    let mut opts = dopri::Options::default()
        .rtol(args.rtol)
        .atol(args.atol)
        .arithmetic(args.arithmetic.into())
        .record_steps(args.steps)
        .nstiff(args.nstiff);
    if let Some(h0) = args.h0 {
        opts = opts.h0(h0);
    }
    let out = solve_named(args, &opts).map_err(|e| match e {
        dopri::Error::InvalidOptions(_) => CliError::Input(e.to_string()),
        _ => CliError::Failed(e.to_string()),
    })?;
    if args.json {
        return print_json(&out);
    }
    println!(
        "{}: rtol {:e}, atol {:e}",
        out.problem, args.rtol, args.atol
    );
    println!(
        "  nfev {}  nstep {}  naccept {}  nreject {}",
        out.nfev, out.nstep, out.naccept, out.nreject
    );
    println!("  t = {}", out.t);
    println!("  y = {:?}", out.y);
    if let Some(ex) = &out.exact {
        let err = out
            .y
            .iter()
            .zip(ex)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        println!("  exact {ex:?}  (max error {err:.3e})");
    }
    if !out.stiff_warnings.is_empty() {
        let ts: Vec<String> = out.stiff_warnings.iter().map(|t| t.to_string()).collect();
        println!(
            "  note: Hairer's stiffness test fired at t = {}",
            ts.join(", ")
        );
    }
    if let Some(steps) = &out.steps {
        println!(
            "  {:>6}  {:>22}  {:>22}  {:>22}  {:8}  {:>22}",
            "step", "t", "h", "err", "", "h_new"
        );
        for (k, s) in steps.iter().enumerate() {
            println!(
                "  {:>6}  {:>22.15e}  {:>22.15e}  {:>22.15e}  {:8}  {:>22.15e}",
                k + 1,
                s.t,
                s.h,
                s.err,
                if s.accepted { "accepted" } else { "rejected" },
                s.h_new
            );
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(problem: &str) -> OdeArgs {
        OdeArgs {
            problem: Some(problem.into()),
            rtol: 1e-8,
            atol: 1e-8,
            h0: None,
            tf: None,
            eps: None,
            ecc: None,
            arithmetic: ArithmeticArg::Hairer,
            nstiff: 1000,
            steps: false,
            one_liner: super::super::ode_rhs::RhsArgs {
                rhs: None,
                y0: None,
                tspan: None,
                method: super::super::ode_rhs::Method::Ode45,
                rel_tol: None,
                abs_tol: None,
                norm_control: false,
                refine: None,
                max_step: None,
                initial_step: None,
                non_negative: None,
                mass: None,
                event: Vec::new(),
            },
            json: false,
        }
    }

    #[test]
    fn every_name_selects_its_problem_and_an_unknown_one_lists_them() {
        let opts = dopri::Options::default().rtol(1e-8).atol(1e-8);
        for name in PROBLEMS {
            assert_eq!(solve_named(&args(name), &opts).unwrap().problem, name);
        }
        for (alias, name) in [("van-der-pol", "vdp"), ("cosine_decay", "cosine-decay")] {
            assert_eq!(solve_named(&args(alias), &opts).unwrap().problem, name);
        }
        match solve_named(&args("nope"), &opts) {
            Err(dopri::Error::InvalidOptions(m)) => {
                assert!(PROBLEMS.iter().all(|n| m.contains(n)), "{m}")
            }
            other => panic!("{other:?}"),
        }
        // The variant options reach the problem: Kepler at e = 0.9 stops at tf = 5 (the
        // integrator lands on tf exactly, up to the rounding of t0 + Σh).
        let mut kepler = args("kepler");
        kepler.ecc = Some(0.9);
        kepler.tf = Some(5.0);
        let out = solve_named(&kepler, &opts).unwrap();
        assert!((out.t - 5.0).abs() < 1e-15, "{}", out.t);
        kepler.ecc = Some(1.0);
        assert!(matches!(
            solve_named(&kepler, &opts),
            Err(dopri::Error::InvalidOptions(_))
        ));
    }
}
