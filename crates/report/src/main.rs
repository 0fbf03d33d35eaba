//! `fivelink`: verify Arous & Boubaker (2014) end to end. See the README for the commands.

use std::process::ExitCode;

fn main() -> ExitCode {
    report::cmd::main()
}
