//! `fivelink sweep` (being written).

use clap::Args;

use super::CliError;

/// Arguments of `fivelink sweep`.
#[derive(Debug, Args)]
pub struct SweepArgs {}

/// Run `fivelink sweep`.
pub fn run(_args: &SweepArgs) -> Result<u8, CliError> {
    Err(CliError::Input("sweep: not available yet".into()))
}
