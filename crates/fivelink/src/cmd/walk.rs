//! `fivelink walk`: a passive (U = 0) hybrid walk of a robot file with a `[walking]` table —
//! single support to heel strike, impact, swap of roles, step after step (crate `walk`).
//! What it shares with `fivelink cycle` is in [`super::walking`].

use std::path::PathBuf;

use clap::Args;
use serde::Serialize;

use super::print_json;
use super::walking::{
    CSV_SAMPLES_PER_STEP, RobotHeader, StepOutput, WalkingRobotArgs, load_robot, parse_state, show,
    step_error, trajectory_csv, write_csv,
};
use crate::error::{CliError, one_line};

/// Arguments of `fivelink walk`.
#[derive(Debug, Args)]
pub struct WalkArgs {
    /// The robot, as shared by `walk` and `cycle`.
    #[command(flatten)]
    pub robot: WalkingRobotArgs,
    /// The post-impact state to start from: q then q̇, comma-separated, in the robot file's
    /// coordinate order (2n numbers).
    #[arg(
        long,
        visible_alias = "x0",
        value_name = "Q..,DQ..",
        allow_hyphen_values = true
    )]
    pub state: String,
    /// The number of steps.
    #[arg(long, value_name = "N", default_value_t = 1)]
    pub steps: usize,
    /// Also write the trajectory as CSV (step, t, t in the step, q, q̇ at every accepted
    /// integration step and at each heel strike before and after the impact).
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
}

/// The JSON of `fivelink walk`.
#[derive(Debug, Serialize)]
pub struct WalkOutput {
    /// The robot, its coordinates (states are q then q̇ in this order) and the slope.
    #[serde(flatten)]
    pub header: RobotHeader,
    /// The start state.
    pub state: Vec<f64>,
    /// The steps made.
    pub steps: Vec<StepOutput>,
    /// Why the walk ended before `--steps` steps, or null.
    pub stopped: Option<String>,
}

/// Run `fivelink walk`: 0 when every step was made and passed its own checks, 1 when the
/// walk stopped early (the robot fell) or a check failed, after printing what was made.
pub fn run(args: &WalkArgs) -> Result<u8, CliError> {
    let mut robot = load_robot(&args.robot)?;
    let x0 = parse_state("--state", &args.state, &robot)?;
    if args.steps == 0 {
        return Err(CliError::Input("--steps 0: expected at least 1".into()));
    }
    robot.walker.options.record = args.csv.is_some();
    robot.walker.options.samples_per_step = CSV_SAMPLES_PER_STEP;
    let walked = robot.walker.walk(&x0, args.steps);
    if walked.steps.is_empty() {
        if let Some(e) = &walked.stopped {
            return Err(step_error("--state", e));
        }
    }
    let mut t = 0.0;
    let steps: Vec<StepOutput> = walked
        .steps
        .iter()
        .enumerate()
        .map(|(k, s)| {
            let out = StepOutput::new(k + 1, t, s, &robot);
            t += s.duration;
            out
        })
        .collect();
    if let Some(path) = &args.csv {
        write_csv(path, &trajectory_csv(&walked.steps, &robot))?;
    }
    let stopped = walked
        .stopped
        .as_ref()
        .map(|e| format!("step {}: {}", steps.len() + 1, one_line(&e.to_string())));
    let all_pass = steps.iter().all(|s| s.checks.pass);
    let code = u8::from(stopped.is_some() || !all_pass);
    let out = WalkOutput {
        header: robot.header(),
        state: x0,
        steps,
        stopped,
    };
    if args.json {
        print_json(&out)?;
        return Ok(code);
    }
    println!("{}", robot.heading("passive walk"));
    println!("start        {}", show(&out.state));
    for s in &out.steps {
        println!(
            "step {:>3}  t = {:.6} s  period {:.9} s  energy lost {:.6e} J  impulse ({:.6}, {:.6}) N·s  checks {}",
            s.index,
            s.t,
            s.period,
            s.energy_lost,
            s.impulse[0],
            s.impulse[1],
            if s.checks.pass { "pass" } else { "FAIL" }
        );
        println!("  post       {}", show(&s.post));
    }
    if let Some(why) = &out.stopped {
        println!("stopped: {why}");
    }
    Ok(code)
}
