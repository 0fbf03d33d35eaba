//! One file per subcommand, and what they share: reading a case file, printing JSON, parsing
//! a list of five numbers.

use std::io::IsTerminal;
use std::path::Path;

use crate::cli::Command;
use crate::error::{CliError, one_line};

pub mod cycle;
pub mod model;
pub mod ode;
pub mod ode_input;
pub mod ode_rhs;
pub mod reduce;
pub mod simulate;
pub mod sweep;
pub mod verify;
pub mod walk;
pub mod walking;

/// Run one command; `Ok(code)` is 0, or 1 when a check failed but everything was written.
pub fn run(command: &Command) -> Result<u8, CliError> {
    match command {
        Command::Verify(a) => verify::run(a),
        Command::Model(a) => model::run(a).map(|()| 0),
        Command::Reduce(a) => reduce::run(a).map(|()| 0),
        Command::Simulate(a) => simulate::run(a).map(|()| 0),
        Command::Ode(a) => ode::run(a).map(|()| 0),
        Command::Sweep(a) => sweep::run(a),
        Command::Walk(a) => walk::run(a),
        Command::Cycle(a) => cycle::run(a),
    }
}

/// Load a case file (or the built-in default) and print its warnings to stderr.
pub fn load_case(path: Option<&Path>) -> Result<gait::Case, CliError> {
    let Some(path) = path else {
        return Ok(gait::Case::default());
    };
    let text = std::fs::read_to_string(path)
        .map_err(|e| CliError::Input(format!("--case {}: cannot read: {e}", path.display())))?;
    // A relative `[robot] file` is relative to the case file, not to the working directory.
    let dir = path.parent().unwrap_or(Path::new(""));
    let (case, warnings) = gait::Case::from_toml_str_in(&text, dir).map_err(|e| {
        CliError::Input(format!("{}: {}", path.display(), one_line(&e.to_string())))
    })?;
    for w in &warnings {
        eprintln!("fivelink: warning: {}: {w}", path.display());
    }
    Ok(case)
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
