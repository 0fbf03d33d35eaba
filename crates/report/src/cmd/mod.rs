//! The command line: argument parsing, the subcommands and the mapping of errors to exit codes
//! (0 success, 1 a check or a computation failed, 2 bad input — DESIGN.md).

use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use clap::{Args, Parser, Subcommand};

pub mod figure_data;
pub mod model_cmd;
pub mod ode_cmd;
pub mod own_checks;
pub mod reduce_cmd;
pub mod simulate_cmd;
pub mod sweep_cmd;
pub mod verify_cmd;

/// What went wrong, and so which exit code the process returns.
#[derive(Debug, thiserror::Error)]
pub enum CliError {
    /// The user's input is wrong: a file, a key, an argument (exit code 2).
    #[error("{0}")]
    Input(String),
    /// A computation or a check failed on valid input (exit code 1).
    #[error("{0}")]
    Failed(String),
}

impl CliError {
    /// The process exit code for this error.
    pub fn exit_code(&self) -> u8 {
        match self {
            CliError::Input(_) => 2,
            CliError::Failed(_) => 1,
        }
    }
}

/// `fivelink`: verifies Arous & Boubaker (2014), "Gait trajectory generation for a five link
/// bipedal robot based on a reduced dynamical model", equation by equation.
#[derive(Debug, Parser)]
#[command(name = "fivelink", version, about, long_about = None)]
pub struct Cli {
    /// The subcommand.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Run every check and write the report (summary.json, REPORT.md, index.html, figures).
    Verify(verify_cmd::VerifyArgs),
    /// Evaluate the derived model at one state: M, H, G, D, energies, swing-ankle position.
    Model(model_cmd::ModelArgs),
    /// The reduced model (14) and its closed-form solution (15), checked against integration.
    Reduce(CaseArgs),
    /// The computed-torque closed loop (17) on the full nonlinear robot.
    Simulate(simulate_cmd::SimulateArgs),
    /// Integrate a reference ODE problem with the Dormand–Prince integrator.
    Ode(ode_cmd::OdeArgs),
    /// A parallel 1-D or 2-D parameter study of the closed-form gait.
    Sweep(sweep_cmd::SweepArgs),
}

/// Arguments shared by the commands that read a case file.
#[derive(Debug, Clone, Args)]
pub struct CaseArgs {
    /// Case file (TOML, DESIGN.md schema); without it the built-in default case (Table 1).
    #[arg(long, value_name = "FILE")]
    pub case: Option<PathBuf>,
    /// Print JSON for machines instead of the readable text.
    #[arg(long)]
    pub json: bool,
}

/// Parse the arguments, run the command, and turn the outcome into an exit code.
pub fn main() -> ExitCode {
    restore_sigpipe();
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            use clap::error::ErrorKind;
            if matches!(e.kind(), ErrorKind::DisplayHelp | ErrorKind::DisplayVersion)
                || matches!(
                    e.kind(),
                    ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand
                )
            {
                let _ = e.print();
                return ExitCode::from(
                    if e.kind() == ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand {
                        2
                    } else {
                        0
                    },
                );
            }
            // One line, what and where: clap's first line names the argument.
            let text = e.render().to_string();
            let first = text
                .lines()
                .find(|l| !l.trim().is_empty())
                .unwrap_or("invalid arguments");
            eprintln!("fivelink: {}", first.trim_start_matches("error: "));
            return ExitCode::from(2);
        }
    };
    match run(&cli.command) {
        Ok(code) => ExitCode::from(code),
        Err(e) => {
            eprintln!("fivelink: {e}");
            ExitCode::from(e.exit_code())
        }
    }
}

/// Lets a closed standard output end the process quietly, as it does `cat` or `grep`
/// (`fivelink ode … --steps | head`): the Rust runtime ignores SIGPIPE, so every `println!`
/// after the reader has gone would panic with a backtrace instead. Killed by the signal, the
/// process exits with status 141, never 0, so a pipeline with `pipefail` still sees it.
/// Files are unaffected: they are written atomically (see `atomic`) and only stdout raises
/// the signal.
fn restore_sigpipe() {
    #[cfg(unix)]
    // SAFETY: called first thing in `main`, before any other thread exists; SIG_DFL is a
    // valid disposition for SIGPIPE.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
}

/// Run one command; `Ok(code)` is 0, or 1 when a check failed but everything was written.
pub fn run(command: &Command) -> Result<u8, CliError> {
    match command {
        Command::Verify(a) => verify_cmd::run(a),
        Command::Model(a) => model_cmd::run(a).map(|()| 0),
        Command::Reduce(a) => reduce_cmd::run(a).map(|()| 0),
        Command::Simulate(a) => simulate_cmd::run(a).map(|()| 0),
        Command::Ode(a) => ode_cmd::run(a).map(|()| 0),
        Command::Sweep(a) => sweep_cmd::run(a),
    }
}

/// Load a case file (or the built-in default) and print its warnings to stderr.
pub fn load_case(path: Option<&Path>) -> Result<gait::Case, CliError> {
    let Some(path) = path else {
        return Ok(gait::Case::default());
    };
    let text = std::fs::read_to_string(path)
        .map_err(|e| CliError::Input(format!("--case {}: cannot read: {e}", path.display())))?;
    let (case, warnings) = gait::Case::from_toml_str(&text).map_err(|e| {
        CliError::Input(format!("{}: {}", path.display(), one_line(&e.to_string())))
    })?;
    for w in &warnings {
        eprintln!("fivelink: warning: {}: {w}", path.display());
    }
    Ok(case)
}

/// Fold a possibly multi-line library message (toml reports several lines) into one line.
pub fn one_line(s: &str) -> String {
    s.lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && *l != "|")
        .collect::<Vec<_>>()
        .join(" ")
}

/// Print a serializable value as pretty JSON on stdout.
pub fn print_json<T: serde::Serialize>(value: &T) -> Result<(), CliError> {
    let text = serde_json::to_string_pretty(value)
        .map_err(|e| CliError::Failed(format!("cannot write JSON: {e}")))?;
    println!("{text}");
    Ok(())
}

/// Whether stderr is a terminal (progress bars only then).
pub fn stderr_is_terminal() -> bool {
    std::io::stderr().is_terminal()
}

/// Parse a comma-separated list of exactly five finite numbers (for `--theta`, `--dtheta`).
pub fn parse_five(s: &str) -> Result<[f64; 5], String> {
    let parts: Vec<&str> = s.split(',').map(str::trim).collect();
    if parts.len() != 5 {
        return Err(format!(
            "expected 5 comma-separated numbers, got {}",
            parts.len()
        ));
    }
    let mut out = [0.0; 5];
    for (i, p) in parts.iter().enumerate() {
        let v: f64 = p
            .parse()
            .map_err(|_| format!("entry {} ('{p}') is not a number", i + 1))?;
        if !v.is_finite() {
            return Err(format!("entry {} ('{p}') is not finite", i + 1));
        }
        out[i] = v;
    }
    Ok(out)
}

/// Map a gait error to the CLI's exit codes: bad input and ill-posed cases are input errors (2),
/// integrator and dynamics failures are computation failures (1).
pub fn gait_error(e: gait::GaitError) -> CliError {
    use gait::GaitError as G;
    match e {
        G::Case(_) | G::Param(_) | G::IllPosed(_) => CliError::Input(one_line(&e.to_string())),
        _ => CliError::Failed(one_line(&e.to_string())),
    }
}

#[cfg(test)]
mod tests {
    use super::parse_five;

    #[test]
    fn parse_five_accepts_five_numbers_and_names_the_bad_entry() {
        // Exact: these decimal literals parse to the same f64 on both sides.
        let parsed = parse_five("1, 2,3,4,5.5").unwrap();
        assert!(
            parsed
                .iter()
                .zip([1.0, 2.0, 3.0, 4.0, 5.5])
                .all(|(a, b)| a.to_bits() == f64::to_bits(b))
        );
        assert!(parse_five("1,2,3,4").unwrap_err().contains("got 4"));
        assert!(parse_five("1,2,x,4,5").unwrap_err().contains("entry 3"));
        assert!(
            parse_five("1,2,3,4,inf")
                .unwrap_err()
                .contains("not finite")
        );
    }
}
