//! The five-link gait of Arous & Boubaker (2014) on a case: the model against automatic
//! differentiation, the reduction (14), the closed form (15), the controller (17), the paper's
//! ode45 check, the ledger of printed claims in the five-link vocabulary, the paper's gait
//! through the impact, and the report's figures 1–8.

use std::path::Path;

use serde_json::{Value, json};

use super::{Error, Options, Verified, claims, figure_data, ode45_check, own_checks};
use crate::document::{CaseEntry, ReportInput};
use crate::figures::Figure;
use crate::summary::Summary;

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
    /// The walking section (the paper's gait through the impact).
    pub walking: crate::walking::Walking,
}

/// Run every check and build the summary and the figures (no files written).
pub fn compute(case: &gait::Case, ledger: &ledger::Ledger) -> Result<Outcome, Error> {
    let robot = case.robot()?;
    let red = gait::reduce(&robot, &case.gait)?;
    let cf = gait::ClosedForm::solve(&red, &case.gait)?;
    let reduce = crate::reduced::reduce_report(case)?;
    let sim = gait::simulate(case).ok();

    // The ledger and the tool's own checks.
    let lrep = ledger.check(case);
    let mut checks = Vec::new();
    for conv in model::Convention::ALL {
        checks.extend(own_checks::model_checks(case, conv));
    }
    checks.extend(own_checks::integrator_checks());
    checks.extend(own_checks::gait_checks(case, &reduce, sim.as_ref()));
    checks.extend(claims::ledger_checks(&lrep));
    let claims = claims::claim_rows(&lrep);

    let paper = "Arous & Boubaker (2014), Gait trajectory generation for a five link bipedal robot based on a reduced dynamical model";
    let mut sections: Vec<(String, Value)> = vec![
        ("paper".into(), json!(paper)),
        ("reading".into(), json!(case.reading().label())),
        ("case".into(), case_json(case)),
        (
            "reduced".into(),
            serde_json::to_value(&reduce).unwrap_or(Value::Null),
        ),
    ];
    if let Some(sim) = &sim {
        sections.push((
            "closed_loop".into(),
            serde_json::to_value(&sim.report).unwrap_or(Value::Null),
        ));
    }
    let ode45 = ode45_check::ode45_check(&cf);
    if let Some(c) = &ode45 {
        sections.push(("ode45_check".into(), c.summary()));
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
    let walking = crate::walking::compute(case);
    checks.extend(walking.checks());
    sections.push(("walking".into(), walking.summary()));
    let summary = Summary {
        claims,
        checks,
        sections,
    };

    // Figures, in the order of the issue.
    let mut results = figure_data::theta1_figures(case, &cf, ledger, ode45.as_ref());
    results.push(figure_data::joints_figure(case, &cf, sim.as_ref()));
    results.push(figure_data::walking_figure(case));
    results.push(figure_data::energy_figure(case, &cf, ledger));
    if let Some(f) = figure_data::asymmetry_figure(case, &cf, ledger) {
        results.push(f);
    }
    if let Some(sim) = &sim {
        results.push(figure_data::torques_figure(sim));
    }
    results.push(figure_data::eigen_figure(case, &robot));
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
        walking,
    })
}

/// Runs the pipeline: loads the claims of `derivations` (a folder such as
/// `derivations/arous-boubaker-2014`), runs every check and figure for `case`
/// ([`compute`]) and assembles the report document.
pub fn run(case: &gait::Case, derivations: &Path, opts: &Options) -> Result<Verified, Error> {
    run_loaded(ledger::paper::load(derivations)?, case, derivations, opts)
}

/// [`run`] for a `paper` already read from the folder `derivations`.
pub fn run_loaded(
    paper: ledger::paper::Paper,
    case: &gait::Case,
    derivations: &Path,
    opts: &Options,
) -> Result<Verified, Error> {
    let ledger = ledger::load(derivations)?;
    let outcome = compute(case, &ledger)?;
    let summary_json = outcome.summary.to_json_string(&opts.format);
    let notes = notes(case, &outcome, &paper.name);
    let document = document(
        case,
        &outcome,
        &outcome.summary.rounded(&opts.format),
        notes,
    );
    Ok(Verified {
        paper,
        summary: outcome.summary,
        ledger: outcome.ledger,
        figures: outcome.figures,
        figure_errors: outcome.figure_errors,
        document,
        summary_json,
        format: opts.format,
    })
}

/// The notes at the top of the report: provenance, how verdicts are reached, warnings.
fn notes(case: &gait::Case, out: &Outcome, folder: &str) -> Vec<String> {
    let mut notes = vec![
        format!(
            "Produced by `fivelink verify` (fivelink {}) from the claims in {}; reading: {}.",
            env!("CARGO_PKG_VERSION"),
            format!("derivations/{folder}"),
            if case.reading().label().is_empty() {
                "the paper's own (convention printed, s = −1, projection rows)".to_string()
            } else {
                case.reading().label()
            }
        ),
        format!(
            "A claim's verdict comes only from its check. {} of the {} claims are in the exact class (polynomials in the parameters and velocities times sines and cosines of the angles): for them printed − true is brought into an exact normal form against the model derived symbolically here, and the claim holds exactly when that difference is zero (method exact; the difference is shown when it is not). Every other claim is evaluated against the model at 64+ seeded random states and parameter sets (relative residual ≤ 1e-9 holds; method sampled), and so is every exact claim, as an own check that both routes agree. holds_under lists the minimal alternative readings under which a failing claim holds.",
            out.ledger
                .claims
                .iter()
                .filter(|c| c.method == ledger::Method::Exact)
                .count(),
            out.ledger.claims.len()
        ),
    ];
    if let Ok(robot) = case.robot() {
        notes.extend(
            robot
                .warnings()
                .iter()
                .map(|w| format!("Warning: {}: {}", w.key, w.message)),
        );
    }
    notes.extend(
        out.ledger
            .errors
            .iter()
            .map(|e| format!("Claim not loaded: {e}")),
    );
    notes.extend(
        out.figure_errors
            .iter()
            .map(|e| format!("Figure not drawn: {e}")),
    );
    notes
}

/// The case as plain JSON (for the summary's `case` section).
fn case_json(case: &gait::Case) -> Value {
    let text = case.to_toml_string();
    toml::from_str::<toml::Value>(&text)
        .ok()
        .and_then(|v| serde_json::to_value(v).ok())
        .unwrap_or(Value::Null)
}

/// Assemble the report document from the outcome.
/// The tables use the summary as rounded for summary.json, so REPORT.md and index.html are as
/// deterministic as summary.json itself (noise-level residuals do not leak their last digits).
pub fn document(
    case: &gait::Case,
    out: &Outcome,
    rounded: &Summary,
    notes: Vec<String>,
) -> ReportInput {
    let claims = claims::claim_lines(&out.ledger, rounded);
    let errata = claims::errata(&out.ledger);
    let consistency = claims::consistency_lines(&out.ledger);
    let checks = claims::check_lines(rounded);
    let mut case_summary = Vec::new();
    flatten("", &case_json(case), &mut case_summary);
    ReportInput {
        title: "fivelink: Arous & Boubaker (2014), verified equation by equation".into(),
        notes,
        case_summary,
        claims,
        errata,
        consistency,
        checks,
        figures: out.figures.clone(),
        sections: vec![out.walking.section()],
    }
}

fn flatten(prefix: &str, v: &Value, out: &mut Vec<CaseEntry>) {
    match v {
        Value::Object(m) => {
            for (k, v) in m {
                let key = if prefix.is_empty() {
                    k.clone()
                } else {
                    format!("{prefix}.{k}")
                };
                flatten(&key, v, out);
            }
        }
        other => out.push(CaseEntry::new(prefix, other.to_string().trim_matches('"'))),
    }
}
