//! `fivelink verify` (being written).

use std::path::PathBuf;

use clap::Args;

use super::CliError;

/// Arguments of `fivelink verify`.
#[derive(Debug, Args)]
pub struct VerifyArgs {
    /// Case file (TOML); without it the built-in default case.
    #[arg(long, value_name = "FILE")]
    pub case: Option<PathBuf>,
    /// Output directory.
    #[arg(long, value_name = "DIR", default_value = "reports")]
    pub out: PathBuf,
    /// Compare with DIR/baseline.json and exit 1 on a regression.
    #[arg(long)]
    pub check: bool,
    /// Rewrite DIR/baseline.json from this run.
    #[arg(long, conflicts_with = "check")]
    pub bless: bool,
}

/// Run `fivelink verify`.
pub fn run(_args: &VerifyArgs) -> Result<u8, CliError> {
    Err(CliError::Input("verify: not available yet".into()))
}
