//! `fivelink cycle`: a periodic passive gait of a robot file with a `[walking]` table — the
//! fixed point of the step-to-step (Poincaré) map on the post-impact section by Newton's
//! method from a guess, its period and its Floquet multipliers (crate `walk`).

use std::path::PathBuf;

use clap::Args;
use serde::Serialize;

use super::print_json;
use super::walking::{
    CSV_SAMPLES_PER_STEP, RobotHeader, StepOutput, WalkingRobotArgs, load_robot, parse_state, show,
    step_error, trajectory_csv, write_csv,
};
use crate::error::CliError;

/// Arguments of `fivelink cycle`.
#[derive(Debug, Args)]
pub struct CycleArgs {
    /// The robot, as shared with `walk`.
    #[command(flatten)]
    pub robot: WalkingRobotArgs,
    /// A guess of the post-impact state of the periodic gait: q then q̇, comma-separated, in
    /// the robot file's coordinate order (2n numbers).
    #[arg(long, value_name = "Q..,DQ..", allow_hyphen_values = true)]
    pub guess: String,
    /// Stop when max |P(x) − x| is at most this.
    #[arg(
        long,
        value_name = "TOL",
        default_value_t = 1e-10,
        allow_hyphen_values = true
    )]
    pub tolerance: f64,
    /// At most this many Newton iterations.
    #[arg(long, value_name = "N", default_value_t = 30)]
    pub max_iterations: usize,
    /// Also write one period of the gait as CSV (the columns of `walk --csv`).
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
}

/// The JSON of `fivelink cycle`.
#[derive(Debug, Serialize)]
pub struct CycleOutput {
    /// The robot, its coordinates and the slope.
    #[serde(flatten)]
    pub header: RobotHeader,
    /// The post-impact state x* = P(x*) (q then q̇, file order).
    pub fixed_point: Vec<f64>,
    /// The step period, s.
    pub period: f64,
    /// max |P(x*) − x*|.
    pub residual: f64,
    /// Newton iterations made.
    pub iterations: usize,
    /// The Floquet multipliers [re, im], by decreasing modulus.
    pub multipliers: Vec<[f64; 2]>,
    /// |λ| of each multiplier, same order.
    pub multiplier_moduli: Vec<f64>,
    /// Every |λ| < 1.
    pub stable: bool,
    /// `stable` or `unstable`.
    pub verdict: &'static str,
    /// The step from x* (impulse, energy lost, own checks).
    pub step: StepOutput,
}

/// Run `fivelink cycle`: 0 when a gait was found and its step passes its own checks.
pub fn run(args: &CycleArgs) -> Result<u8, CliError> {
    let mut robot = load_robot(&args.robot)?;
    let guess = parse_state("--guess", &args.guess, &robot)?;
    if !(args.tolerance.is_finite() && args.tolerance > 0.0) {
        return Err(CliError::Input(format!(
            "--tolerance {}: expected a positive number",
            args.tolerance
        )));
    }
    let opts = walk::CycleOptions {
        tolerance: args.tolerance,
        max_iterations: args.max_iterations,
    };
    let cycle =
        walk::find_cycle(&robot.walker, &guess, &opts).map_err(|e| step_error("--guess", &e))?;
    robot.walker.options.record = args.csv.is_some();
    robot.walker.options.samples_per_step = CSV_SAMPLES_PER_STEP;
    let step = robot
        .walker
        .step(&cycle.fixed_point)
        .map_err(|e| step_error("--guess", &e))?;
    if let Some(path) = &args.csv {
        write_csv(path, &trajectory_csv(std::slice::from_ref(&step), &robot))?;
    }
    let step_out = StepOutput::new(1, 0.0, &step, &robot);
    let code = u8::from(!step_out.checks.pass);
    let out = CycleOutput {
        header: robot.header(),
        fixed_point: cycle.fixed_point.clone(),
        period: cycle.period,
        residual: cycle.residual,
        iterations: cycle.iterations,
        multipliers: cycle.multipliers.iter().map(|z| [z.re, z.im]).collect(),
        multiplier_moduli: cycle.multipliers.iter().map(|z| z.abs()).collect(),
        stable: cycle.stable,
        verdict: if cycle.stable { "stable" } else { "unstable" },
        step: step_out,
    };
    if args.json {
        print_json(&out)?;
        return Ok(code);
    }
    println!("{}", robot.heading("periodic passive gait"));
    println!("fixed point  {}", show(&out.fixed_point));
    println!(
        "period {:.9} s   |P(x) − x| = {:.3e}   Newton iterations {}",
        out.period, out.residual, out.iterations
    );
    for (z, r) in cycle.multipliers.iter().zip(&out.multiplier_moduli) {
        println!("multiplier {:>12.8} {:+.8}i   |λ| = {:.8}", z.re, z.im, r);
    }
    println!(
        "{}   energy lost per step {:.6e} J   own checks {}",
        out.verdict,
        out.step.energy_lost,
        if out.step.checks.pass { "pass" } else { "FAIL" }
    );
    Ok(code)
}
