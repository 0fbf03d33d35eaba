//! What `fivelink walk` and `fivelink cycle` share: the robot arguments (file, slope, time
//! limit) and loading the walking robot, reading a state, the header of their JSON and text
//! output, the JSON of one step and its own checks, the trajectory CSV.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use clap::Args;
use serde::Serialize;

use crate::error::{CliError, one_line};

/// The arguments `walk` and `cycle` share: the robot file, the slope, the time limit.
#[derive(Debug, Clone, Args)]
pub struct WalkingRobotArgs {
    /// Robot file (TOML) with a `[walking]` table.
    #[arg(long, value_name = "FILE")]
    pub robot: PathBuf,
    /// Ground slope in degrees (positive: descending in the walking direction, +x); default
    /// the file's `walking.slope`.
    #[arg(long, value_name = "DEG", allow_hyphen_values = true)]
    pub slope: Option<f64>,
    /// A step with no heel strike within this many seconds is an error ("no heel strike").
    #[arg(
        long,
        value_name = "S",
        default_value_t = 10.0,
        allow_hyphen_values = true
    )]
    pub max_time: f64,
}

/// A walking robot read from the command line.
pub struct Robot {
    /// The robot file's content.
    pub spec: model::spec::RobotSpec,
    /// The walker (model, swap, ground, options).
    pub walker: walk::Walker<walk::RobotDynamics>,
}

impl Robot {
    /// The coordinate names, q then q̇ (`d` + name).
    pub fn state_names(&self) -> Vec<String> {
        let q = self.spec.coordinates();
        q.iter()
            .map(|c| c.to_string())
            .chain(q.iter().map(|c| format!("d{c}")))
            .collect()
    }
}

/// Loads the robot file and builds its walker; every failure names the argument.
pub fn load_robot(args: &WalkingRobotArgs) -> Result<Robot, CliError> {
    let path = &args.robot;
    let spec = model::robot_file::load(path)
        .map_err(|e| CliError::Input(format!("--robot: {}", one_line(&e.to_string()))))?;
    if spec.walking.is_none() {
        return Err(CliError::Input(format!(
            "--robot {}: the robot has no [walking] table (swing_point, swap, slope)",
            path.display()
        )));
    }
    let slope = match args.slope {
        None => None,
        Some(d) if d.is_finite() && d.abs() < 90.0 => Some(d.to_radians()),
        Some(d) => {
            return Err(CliError::Input(format!(
                "--slope {d}: expected a finite angle in degrees between −90 and 90"
            )));
        }
    };
    if !(args.max_time.is_finite() && args.max_time > 0.0) {
        return Err(CliError::Input(format!(
            "--max-time {}: expected a positive number of seconds",
            args.max_time
        )));
    }
    let mut walker = walk::walker(&spec, slope)
        .map_err(|e| CliError::Input(format!("--robot {}: {e}", path.display())))?;
    walker.options.max_time = args.max_time;
    Ok(Robot { spec, walker })
}

/// Parses a state (q then q̇) for `robot`: 2n finite comma-separated numbers; errors name
/// `arg`.
pub fn parse_state(arg: &str, text: &str, robot: &Robot) -> Result<Vec<f64>, CliError> {
    let n = robot.spec.dof();
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    if parts.len() != 2 * n {
        return Err(CliError::Input(format!(
            "{arg}: expected {} comma-separated numbers (q then q̇ of {}), got {}",
            2 * n,
            robot.spec.coordinates().join(", "),
            parts.len()
        )));
    }
    parts
        .iter()
        .enumerate()
        .map(|(i, p)| match p.parse::<f64>() {
            Ok(v) if v.is_finite() => Ok(v),
            Ok(_) => Err(CliError::Input(format!(
                "{arg}: entry {} ('{p}') is not finite",
                i + 1
            ))),
            Err(_) => Err(CliError::Input(format!(
                "{arg}: entry {} ('{p}') is not a number",
                i + 1
            ))),
        })
        .collect()
}

/// The own checks of one step (impact and swap) with their verdicts.
#[derive(Debug, Serialize)]
pub struct ChecksOutput {
    /// |L⁺ − L⁻| about the impact point, kg m²/s.
    pub momentum_error: f64,
    /// |L⁻|, its scale.
    pub momentum: f64,
    /// max |J_e q̇_e⁺|, m/s.
    pub constraint_residual: f64,
    /// Kinetic energy lost through impact and swap, J.
    pub energy_lost: f64,
    /// |p_swing(q⁺) + p_swing(q⁻)|, m.
    pub swap_mismatch: f64,
    /// Every check within its limit ([`checks_pass`]).
    pub pass: bool,
}

/// Whether a step's own checks pass. The limits are rounding-level: the momentum balance
/// and the constraint are sums of ~10 products (1e-12 relative to max(|L|, 1)); the energy
/// may not grow beyond rounding of T; the swap's geometry is exact up to rounding of the
/// forward kinematics (1e-12 m).
pub fn checks_pass(c: &walk::StepChecks, kinetic: f64) -> bool {
    c.momentum_error <= 1e-12 * c.momentum.max(1.0)
        && c.constraint_residual <= 1e-12
        && c.energy_lost >= -1e-12 * kinetic.max(1.0)
        && c.swap_mismatch <= 1e-12
}

/// One step in the JSON of `walk` and `cycle`.
#[derive(Debug, Serialize)]
pub struct StepOutput {
    /// The step's number, from 1.
    pub index: usize,
    /// Time at the start of the step since the start of the walk, s.
    pub t: f64,
    /// Duration of the single-support phase (the step period), s.
    pub period: f64,
    /// The state at heel strike, before the impact (q then q̇, file order).
    pub pre: Vec<f64>,
    /// The state after the impact and the swap of roles (the next step's start).
    pub post: Vec<f64>,
    /// The impulse of the ground on the swing point, world [x, y], N·s.
    pub impulse: [f64; 2],
    /// The impulse along the ground [tangential, normal], N·s.
    pub impulse_ground: [f64; 2],
    /// Kinetic energy lost at the impact, J.
    pub energy_lost: f64,
    /// Speed of the old stance contact along the ground normal after the impact, m/s.
    pub lift_off_speed: f64,
    /// The own checks.
    pub checks: ChecksOutput,
    /// Right-hand-side evaluations.
    pub evaluations: usize,
}

impl StepOutput {
    /// The JSON of `step`, the `index`-th, starting at time `t`.
    pub fn new(index: usize, t: f64, step: &walk::Step, robot: &Robot) -> StepOutput {
        use walk::Dynamics as _;
        let n = robot.spec.dof();
        let kinetic = robot
            .walker
            .model
            .kinetic_energy(&step.pre[..n], &step.pre[n..]);
        let c = &step.checks;
        StepOutput {
            index,
            t,
            period: step.duration,
            pre: step.pre.clone(),
            post: step.post.clone(),
            impulse: step.impact.impulse,
            impulse_ground: step.impact.impulse_ground,
            energy_lost: step.impact.energy_lost,
            lift_off_speed: step.impact.lift_off_speed,
            checks: ChecksOutput {
                momentum_error: c.momentum_error,
                momentum: c.momentum,
                constraint_residual: c.constraint_residual,
                energy_lost: c.energy_lost,
                swap_mismatch: c.swap_mismatch,
                pass: checks_pass(c, kinetic),
            },
            evaluations: step.evaluations,
        }
    }
}

/// The first keys of the JSON of `walk` and `cycle`: which robot, its coordinates, the slope.
#[derive(Debug, Serialize)]
pub struct RobotHeader {
    /// The robot's name.
    pub robot: String,
    /// Coordinate names in file order (states are q then q̇ in this order).
    pub coordinates: Vec<String>,
    /// The ground slope, rad.
    pub slope: f64,
}

impl Robot {
    /// The header of the JSON output.
    pub fn header(&self) -> RobotHeader {
        RobotHeader {
            robot: self.spec.name.clone(),
            coordinates: self
                .spec
                .coordinates()
                .iter()
                .map(|c| c.to_string())
                .collect(),
            slope: self.walker.ground.slope,
        }
    }

    /// The first line of the text output: `<robot>: <what> on a <slope>° slope, states (...)`.
    pub fn heading(&self, what: &str) -> String {
        format!(
            "{}: {what} on a {}° slope, states ({})",
            self.spec.name,
            degrees(self.walker.ground.slope),
            self.state_names().join(", ")
        )
    }
}

/// States per integration step in a `--csv` trajectory: the step's end and three points
/// inside it from the continuous extension (DOP853's steps are long: ~26 per compass-gait
/// step), so that the rows trace the motion smoothly.
pub const CSV_SAMPLES_PER_STEP: usize = 4;

/// The trajectory of `steps` as CSV: `step,t,t_step,<q names>,<dq names>`; each step's
/// heel strike appears twice, before (`pre`) and after the impact and swap (`post`).
pub fn trajectory_csv(steps: &[walk::Step], robot: &Robot) -> String {
    let mut out = format!("step,t,t_step,{}\n", robot.state_names().join(","));
    let mut t0 = 0.0;
    for (k, s) in steps.iter().enumerate() {
        let rows = s
            .trajectory
            .iter()
            .map(|(t, x)| (*t, x.as_slice()))
            .chain([(s.duration, s.post.as_slice())]);
        for (t, x) in rows {
            let _ = write!(out, "{},{:e},{:e}", k + 1, t0 + t, t);
            for v in x {
                let _ = write!(out, ",{v:e}");
            }
            out.push('\n');
        }
        t0 += s.duration;
    }
    out
}

/// Writes `text` to the `--csv` path atomically.
pub fn write_csv(path: &Path, text: &str) -> Result<(), CliError> {
    report::atomic::write_atomic(path, text.as_bytes())
        .map_err(|e| CliError::Input(format!("--csv {}: {e}", path.display())))
}

/// A step error as the CLI reports it: from the start state it is bad input naming `arg`
/// (exit 2); a model or integrator failure on valid input is a failure (exit 1).
pub fn step_error(arg: &str, e: &walk::Error) -> CliError {
    match e {
        walk::Error::Model(_) | walk::Error::Integration(_) | walk::Error::Eigen => {
            CliError::Failed(one_line(&e.to_string()))
        }
        _ => CliError::Input(format!("{arg}: {}", one_line(&e.to_string()))),
    }
}

/// Formats a state for the text output.
pub fn show(x: &[f64]) -> String {
    x.iter()
        .map(|v| format!("{v:>12.8}"))
        .collect::<Vec<_>>()
        .join(" ")
}

/// An angle in degrees for the text output, to 6 significant digits.
pub fn degrees(rad: f64) -> String {
    let d = rad.to_degrees();
    let s = format!("{d:.6}");
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}
