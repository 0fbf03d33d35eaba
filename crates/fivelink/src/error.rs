//! What went wrong, and so which exit code the process returns: 0 success, 1 a check or a
//! computation failed on valid input, 2 bad input (a file, a key, an argument). The library
//! crates return typed errors; this is the one place that turns them into messages and codes.

use std::process::ExitCode;

/// A failed command, with the class that decides its exit code.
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

/// The exit of a command line clap did not accept: help and version print and exit 0 (help
/// shown because nothing was given exits 2); any other error prints clap's first line, which
/// names the argument, and exits 2.
pub fn clap_exit(e: &clap::Error) -> ExitCode {
    use clap::error::ErrorKind;
    match e.kind() {
        ErrorKind::DisplayHelp | ErrorKind::DisplayVersion => {
            let _ = e.print();
            ExitCode::from(0)
        }
        ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
            let _ = e.print();
            ExitCode::from(2)
        }
        _ => {
            // One line, what and where: clap's first line names the argument.
            let text = e.render().to_string();
            let mut lines = text.lines().filter(|l| !l.trim().is_empty());
            let first = lines.next().unwrap_or("invalid arguments");
            let first = first.trim_start_matches("error: ");
            if e.kind() == ErrorKind::MissingRequiredArgument {
                // "the following required arguments were not provided:" names them below.
                let missing = lines.next().map_or("", str::trim);
                eprintln!("fivelink: {} {missing}", first.trim_end());
            } else {
                eprintln!("fivelink: {first}");
            }
            ExitCode::from(2)
        }
    }
}

/// Fold a possibly multi-line library message (toml reports several lines) into one line.
pub fn one_line(s: &str) -> String {
    s.lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && *l != "|")
        .collect::<Vec<_>>()
        .join(" ")
}

/// Map a gait error to the exit codes: bad input and ill-posed cases are input errors (2),
/// integrator and dynamics failures are computation failures (1).
pub fn gait_error(e: gait::GaitError) -> CliError {
    use gait::GaitError as G;
    match e {
        G::Case(_) | G::Param(_) | G::IllPosed(_) => CliError::Input(one_line(&e.to_string())),
        _ => CliError::Failed(one_line(&e.to_string())),
    }
}

/// Map a pipeline error: unreadable claims, an unusable paper.toml or robot file and an
/// invalid robot are input errors (2), gait errors as [`gait_error`].
pub fn pipeline_error(e: report::pipeline::Error) -> CliError {
    use report::pipeline::Error as P;
    match e {
        P::Claims(e) => CliError::Input(one_line(&e.to_string())),
        P::RobotFile(e) => CliError::Input(one_line(&e.to_string())),
        P::Robot(e) => CliError::Input(e.to_string()),
        P::Gait(e) => gait_error(e),
    }
}
