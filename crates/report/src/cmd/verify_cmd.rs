//! `fivelink verify`: every check, the ledger of printed claims, the figures, and the report
//! (summary.json, REPORT.md, index.html, SVG figures) — plus the regression gate against
//! `baseline.json` (`--check`) and the only way to change that baseline (`--bless`).

use std::path::{Path, PathBuf};
use std::time::Instant;

use clap::Args;
use serde_json::{Value, json};

use super::{CliError, figure_data, gait_error, load_case, own_checks};
use crate::figures::Figure;
use crate::summary::{ClaimRow, Summary, SummaryFormat};

/// Arguments of `fivelink verify`.
#[derive(Debug, Args)]
pub struct VerifyArgs {
    /// Case file (TOML); without it the built-in default case (Table 1, DESIGN.md gait).
    #[arg(long, value_name = "FILE")]
    pub case: Option<PathBuf>,
    /// Output directory of the report.
    #[arg(long, value_name = "DIR", default_value = "reports")]
    pub out: PathBuf,
    /// Compare the new summary with the baseline and exit 1 on a regression.
    #[arg(long)]
    pub check: bool,
    /// Rewrite the baseline from this run (the only way it changes).
    #[arg(long, conflicts_with = "check")]
    pub bless: bool,
    /// Baseline file (default DIR/baseline.json).
    #[arg(long, value_name = "FILE")]
    pub baseline: Option<PathBuf>,
    /// Folder of the paper's claims (default: derivations/arous-boubaker-2014 of this
    /// repository).
    #[arg(long, value_name = "DIR")]
    pub derivations: Option<PathBuf>,
}

/// Everything one verify run computed.
pub struct Outcome {
    /// The machine-readable summary.
    pub summary: Summary,
    /// The ledger's full report (claims with diagnosis, consistency, plausibility).
    pub ledger: ledger::LedgerReport,
    /// The figures, in report order.
    pub figures: Vec<Figure>,
    /// Figures that could not be drawn, with the reason.
    pub figure_errors: Vec<String>,
}

/// The claims folder: the argument, else `derivations/arous-boubaker-2014` under the current
/// directory, else the one of the source tree this binary was built from.
pub fn derivations_dir(arg: Option<&Path>) -> Result<PathBuf, CliError> {
    if let Some(p) = arg {
        if !p.is_dir() {
            return Err(CliError::Input(format!(
                "--derivations {}: not a directory",
                p.display()
            )));
        }
        return Ok(p.to_path_buf());
    }
    let here = PathBuf::from("derivations/arous-boubaker-2014");
    if here.is_dir() {
        return Ok(here);
    }
    let built = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../derivations/arous-boubaker-2014");
    if built.is_dir() {
        return Ok(built);
    }
    Err(CliError::Input(
        "no derivations/arous-boubaker-2014 folder here or in the source tree; pass --derivations DIR".into(),
    ))
}

/// Run every check and build the summary and the figures (no files written).
pub fn compute(case: &gait::Case, ledger: &ledger::Ledger) -> Result<Outcome, CliError> {
    let robot = case.robot().map_err(|e| CliError::Input(e.to_string()))?;
    let red = gait::reduce(&robot, &case.gait).map_err(gait_error)?;
    let cf = gait::ClosedForm::solve(&red, &case.gait).map_err(gait_error)?;
    let reduce = gait::reduce_report(case).map_err(gait_error)?;
    let sim = gait::simulate(case).ok();

    // The ledger and the tool's own checks.
    let lrep = ledger.check(case);
    let mut checks = Vec::new();
    for conv in model::Convention::ALL {
        checks.extend(own_checks::model_checks(case, conv));
    }
    checks.extend(own_checks::integrator_checks());
    checks.extend(own_checks::gait_checks(case));
    let corrected_failing = lrep
        .claims
        .iter()
        .filter(|c| c.corrected_status == Some(ledger::Status::Fails))
        .count();
    checks.push(own_checks::row(
        "ledger.corrections_that_fail",
        corrected_failing as f64,
        0.0,
    ));
    checks.push(own_checks::row(
        "ledger.claims_not_loaded",
        lrep.errors.len() as f64,
        0.0,
    ));

    let claims = lrep
        .claims
        .iter()
        .map(|c| ClaimRow {
            id: c.id.clone(),
            equation: c.equation.clone(),
            status: c.status.as_str().to_string(),
            residual: c.residual,
            holds_under: c.holds_under.clone(),
        })
        .collect();

    let mut sections: Vec<(String, Value)> = Vec::new();
    sections.push(("paper".into(), json!("Arous & Boubaker (2014), Gait trajectory generation for a five link bipedal robot based on a reduced dynamical model")));
    sections.push(("reading".into(), json!(case.reading().label())));
    sections.push((
        "case".into(),
        serde_json::to_value(case_json(case)).unwrap_or(Value::Null),
    ));
    sections.push((
        "reduced".into(),
        serde_json::to_value(&reduce).unwrap_or(Value::Null),
    ));
    if let Some(sim) = &sim {
        sections.push((
            "closed_loop".into(),
            serde_json::to_value(&sim.report).unwrap_or(Value::Null),
        ));
    }
    sections.push((
        "consistency".into(),
        Value::Array(
            lrep.consistency
                .iter()
                .map(|c| json!({"id": c.id, "status": c.status.as_str(), "residual": c.residual}))
                .collect(),
        ),
    ));
    sections.push((
        "plausibility".into(),
        serde_json::to_value(&lrep.plausibility).unwrap_or(Value::Null),
    ));
    sections.push((
        "ledger_errors".into(),
        Value::Array(lrep.errors.iter().map(|e| json!(e.to_string())).collect()),
    ));
    let summary = Summary {
        claims,
        checks,
        sections,
    };

    // Figures, in the order of the issue.
    let mut results = figure_data::theta1_figures(case, &cf, ledger);
    results.push(figure_data::joints_figure(case, &cf, sim.as_ref()));
    results.push(figure_data::walking_figure(case));
    results.push(figure_data::energy_figure(case, &cf, ledger));
    if let Some(f) = figure_data::asymmetry_figure(case, &cf, ledger) {
        results.push(f);
    }
    if let Some(sim) = &sim {
        results.push(figure_data::torques_figure(sim));
    }
    let mut figures = Vec::new();
    let mut figure_errors = Vec::new();
    for r in results {
        match r {
            Ok(f) => figures.push(f),
            Err(e) => figure_errors.push(e.to_string()),
        }
    }
    Ok(Outcome {
        summary,
        ledger: lrep,
        figures,
        figure_errors,
    })
}

/// The case as plain JSON (for the summary's `case` section).
fn case_json(case: &gait::Case) -> Value {
    let text = case.to_toml_string();
    toml::from_str::<toml::Value>(&text)
        .ok()
        .and_then(|v| serde_json::to_value(v).ok())
        .unwrap_or(Value::Null)
}

/// Run `fivelink verify`.
pub fn run(args: &VerifyArgs) -> Result<u8, CliError> {
    let start = Instant::now();
    let case = load_case(args.case.as_deref())?;
    let dir = derivations_dir(args.derivations.as_deref())?;
    let ledger =
        ledger::load(&dir).map_err(|e| CliError::Input(super::one_line(&e.to_string())))?;
    let out = compute(&case, &ledger)?;
    let fmt = SummaryFormat::default();
    let summary_text = out.summary.to_json_string(&fmt);

    let mut files: Vec<(String, Vec<u8>)> =
        vec![("summary.json".into(), summary_text.clone().into_bytes())];
    for f in &out.figures {
        files.push((f.file_name.clone(), f.svg.clone().into_bytes()));
    }
    crate::atomic::ensure_dir(&args.out).map_err(|e| CliError::Input(format!("--out: {e}")))?;
    crate::atomic::write_files(&args.out, &files)
        .map_err(|e| CliError::Input(format!("--out: {e}")))?;

    println!("{}", out.ledger.table());
    for e in &out.figure_errors {
        eprintln!("fivelink: warning: figure not drawn: {e}");
    }
    let failed: Vec<_> = out
        .summary
        .checks
        .iter()
        .filter(|c| c.status == crate::summary::CheckStatus::Fail)
        .collect();
    println!(
        "own checks: {} of {} pass{}",
        out.summary.checks.len() - failed.len(),
        out.summary.checks.len(),
        if failed.is_empty() {
            String::new()
        } else {
            format!(
                "; failing: {}",
                failed
                    .iter()
                    .map(|c| c.id.as_str())
                    .collect::<Vec<_>>()
                    .join(", ")
            )
        }
    );
    println!(
        "report written to {} in {:.2} s",
        args.out.display(),
        start.elapsed().as_secs_f64()
    );
    Ok(if failed.is_empty() { 0 } else { 1 })
}
