//! `fivelink sweep`: a parallel 1-D or 2-D parameter study of the closed-form gait.
//! The computation is [`gait::sweep`], the outputs [`report::sweep`]; this file parses the
//! arguments (`--vary NAME=START:STOP:N`, `--metric`), shows the progress bar and writes the
//! files.

use std::path::PathBuf;
use std::time::Instant;

use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};

use gait::sweep::{self, Grid, GridError, Metric, PointOptions, Vary};

use super::{load_case, print_json, stderr_is_terminal};
use crate::error::{CliError, one_line};

/// Arguments of `fivelink sweep`.
#[derive(Debug, Args)]
pub struct SweepArgs {
    /// Case file (TOML); without it the built-in default case. Its
    /// `[solver]` tolerances are used for every closed-loop run.
    #[arg(long, value_name = "FILE")]
    pub case: Option<PathBuf>,
    /// A parameter to vary: NAME=START:STOP:N, N values from START to STOP inclusive. NAME is
    /// a scalar case key (gait.period, gait.alpha, `robot.mass[3]` (0-based), control.kp, ...).
    /// Once for a 1-D grid, twice for a 2-D grid (the first is the heat map's x axis).
    #[arg(long, value_name = "NAME=START:STOP:N", action = clap::ArgAction::Append)]
    pub vary: Vec<String>,
    /// The metric plotted in sweep.svg: max_abs_u1, max_abs_u, min_foot_height, step_length,
    /// max_tracking_error (every metric is in the CSV and JSON).
    #[arg(long, value_name = "NAME", default_value = "max_abs_u1")]
    pub metric: String,
    /// Output directory for sweep.csv, sweep.json and sweep.svg.
    #[arg(long, value_name = "DIR", default_value = "reports/sweep")]
    pub out: PathBuf,
    /// Print the sweep summary as JSON on stdout instead of the readable text.
    #[arg(long)]
    pub json: bool,
}

/// Why a `--vary` argument is not `NAME=START:STOP:N`.
fn malformed(arg: &str, reason: &str) -> CliError {
    CliError::Input(format!(
        "--vary {arg:?}: expected NAME=START:STOP:N, e.g. gait.period=0.5:2:50 ({reason})"
    ))
}

/// Parses one `--vary NAME=START:STOP:N`; the name is checked by [`Grid::new`].
pub fn parse_vary(arg: &str) -> Result<Vary, CliError> {
    let (name, range) = arg
        .split_once('=')
        .ok_or_else(|| malformed(arg, "no '='"))?;
    let name = name.trim();
    if name.is_empty() {
        return Err(malformed(arg, "empty NAME"));
    }
    let parts: Vec<&str> = range.split(':').map(str::trim).collect();
    if parts.len() != 3 {
        let reason = format!("{} ':'-separated fields after '=', expected 3", parts.len());
        return Err(malformed(arg, &reason));
    }
    let number = |which: &str, s: &str| match s.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        _ => Err(CliError::Input(format!(
            "--vary {arg:?}: {which} {s:?} is not a finite number"
        ))),
    };
    let start = number("START", parts[0])?;
    let stop = number("STOP", parts[1])?;
    let n = match parts[2].parse::<usize>() {
        Ok(n) if n >= 1 => n,
        _ => {
            return Err(CliError::Input(format!(
                "--vary {arg:?}: N {:?} must be an integer >= 1",
                parts[2]
            )));
        }
    };
    Ok(Vary {
        name: name.to_owned(),
        start,
        stop,
        n,
    })
}

/// The grid of the `--vary` arguments; a grid error names the argument it is about.
pub fn parse_grid(args: &[String], case: &gait::Case) -> Result<Grid, CliError> {
    let vary = args
        .iter()
        .map(|a| parse_vary(a))
        .collect::<Result<Vec<_>, _>>()?;
    Grid::new(vary, case).map_err(|e| {
        // The `--vary` that names `name` as the user wrote it (quoted; the last one, or the
        // first), else the bare name.
        let written = |name: &str, last: bool| {
            let names = |a: &&String| a.split('=').next().map(str::trim) == Some(name);
            let found = if last {
                args.iter().rev().find(names)
            } else {
                args.iter().find(names)
            };
            found.map_or_else(|| name.to_owned(), |a| format!("{a:?}"))
        };
        let arg = |name: &str| written(name, true);
        CliError::Input(match &e {
            GridError::Empty => "--vary: at least one NAME=START:STOP:N is required".to_owned(),
            GridError::TooMany { count } => {
                format!("--vary: at most two may be given (a 1-D or 2-D grid), got {count}")
            }
            GridError::UnknownName { name, reason } => {
                format!("--vary {}: unknown parameter {name:?}: {reason}", arg(name))
            }
            GridError::Duplicate { first, second } => format!(
                "--vary {}: the parameter is already varied by --vary {}",
                arg(second),
                written(first, false)
            ),
            GridError::BadRange { .. } | GridError::TooLarge { .. } => format!("--vary: {e}"),
        })
    })
}

/// Run `fivelink sweep`. Exit code 0 when the files are written, however many points failed
/// (a failed point is data: it is in the CSV, the JSON and the figure).
pub fn run(args: &SweepArgs) -> Result<u8, CliError> {
    let case = load_case(args.case.as_deref())?;
    let grid = parse_grid(&args.vary, &case)?;
    let metric: Metric = (args.metric.parse())
        .map_err(|e| CliError::Input(format!("--metric {:?}: {e}", args.metric)))?;
    let opts = PointOptions::default();

    let bar = if stderr_is_terminal() {
        let style = ProgressStyle::with_template(
            "{spinner} [{elapsed_precise}] {wide_bar} {pos}/{len} points (eta {eta})",
        )
        .unwrap_or_else(|_| ProgressStyle::default_bar());
        ProgressBar::new(grid.len() as u64).with_style(style)
    } else {
        ProgressBar::hidden()
    };
    let started = Instant::now();
    let results = sweep::run(&case, &grid, &opts, &|| bar.inc(1));
    let elapsed = started.elapsed().as_secs_f64();
    bar.finish_and_clear();

    let csv = report::sweep::to_csv(&grid, &results);
    let summary = report::sweep::summary_json(&case, &grid, metric, &results);
    let json_text = serde_json::to_string_pretty(&summary)
        .map_err(|e| CliError::Failed(format!("cannot write JSON: {e}")))?;
    let figure = report::sweep::plot::figure(&grid, metric, &results)
        .map_err(|e| CliError::Failed(format!("sweep.svg: {e}")))?;
    let files = [
        ("sweep.csv", csv.into_bytes()),
        ("sweep.json", format!("{json_text}\n").into_bytes()),
        ("sweep.svg", figure.svg.into_bytes()),
    ];
    report::atomic::write_files(&args.out, &files).map_err(|e| {
        CliError::Input(format!(
            "--out {}: {}",
            args.out.display(),
            one_line(&e.to_string())
        ))
    })?;

    if args.json {
        print_json(&summary)?;
    } else {
        let failed = sweep::failures(&results);
        let shape: Vec<String> = grid.vary().iter().map(|v| v.n.to_string()).collect();
        let names: Vec<&str> = grid.vary().iter().map(|v| v.name.as_str()).collect();
        println!(
            "sweep: {} points ({} over {}) at the case's rtol = {:e}, atol = {:e}",
            results.len(),
            shape.join(" × "),
            names.join(", "),
            case.solver.rtol,
            case.solver.atol
        );
        println!(
            "  {:.3} s on {} threads: {:.0} points/s",
            elapsed,
            rayon::current_num_threads(),
            results.len() as f64 / elapsed.max(1e-9)
        );
        println!("  failed points: {failed}");
        if let Some(r) = results.iter().find(|r| r.failure.is_some()) {
            println!(
                "  first failure at {:?}: {}",
                r.values,
                r.failure.as_deref().unwrap_or_default()
            );
        }
        let vals: Vec<f64> = results.iter().filter_map(|r| metric.of(r)).collect();
        if let (Some(lo), Some(hi)) = (
            vals.iter().copied().reduce(f64::min),
            vals.iter().copied().reduce(f64::max),
        ) {
            println!("  {metric}: from {lo:.6e} to {hi:.6e} {}", metric.unit());
        }
        for name in ["sweep.csv", "sweep.json", "sweep.svg"] {
            println!("  wrote {}", args.out.join(name).display());
        }
    }
    Ok(0)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn message(r: Result<impl std::fmt::Debug, CliError>) -> String {
        match r.unwrap_err() {
            CliError::Input(m) => m,
            e => panic!("not an input error: {e:?}"),
        }
    }

    #[test]
    fn parses_a_vary_with_spaces() {
        let v = parse_vary("robot.mass[3]= 7 : 9 : 1").unwrap();
        assert_eq!(
            (v.name.as_str(), v.start, v.stop, v.n),
            ("robot.mass[3]", 7.0, 9.0, 1)
        );
    }

    #[test]
    fn malformed_varies_name_the_argument_and_what_is_wrong() {
        for (arg, needle) in [
            ("gait.period", "no '='"),
            ("gait.period=1:2", "2 ':'-separated fields"),
            ("=1:2:3", "empty NAME"),
            ("gait.period=nan:2:3", "START \"nan\""),
            ("gait.period=1:inf:3", "STOP \"inf\""),
            ("gait.period=1:x:3", "STOP \"x\""),
            ("gait.period=1:2:0", "N \"0\""),
            ("gait.period=1:2:-3", "N \"-3\""),
            ("gait.period=1:2:2.5", "N \"2.5\""),
        ] {
            let m = message(parse_vary(arg));
            assert!(
                m.starts_with(&format!("--vary {arg:?}")) && m.contains(needle),
                "{m}"
            );
        }
    }

    #[test]
    fn grid_errors_name_the_argument() {
        let case = gait::Case::default();
        let args = |v: &[&str]| v.iter().map(|s| s.to_string()).collect::<Vec<_>>();
        let m = message(parse_grid(&args(&["gait.perio=1:2:3"]), &case));
        assert!(
            m.contains("--vary \"gait.perio=1:2:3\"") && m.contains("unknown parameter"),
            "{m}"
        );
        let m = message(parse_grid(
            &args(&["gait.alpha=0:1:2", "gait.alpha=0:2:2"]),
            &case,
        ));
        assert!(
            m.contains("already varied by --vary \"gait.alpha=0:1:2\""),
            "{m}"
        );
        let m = message(parse_grid(&[], &case));
        assert!(m.contains("at least one"), "{m}");
    }
}
