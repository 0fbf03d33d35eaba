//! `fivelink verify`: every check, the ledger of printed claims, the figures, and the report
//! (summary.json, REPORT.md, index.html, SVG figures) — plus the regression gate against
//! `baseline.json` (`--check`) and the only way to change that baseline (`--bless`).

use std::path::{Path, PathBuf};
use std::time::Instant;

use clap::Args;
use serde_json::{Value, json};

use super::{CliError, figure_data, gait_error, load_case, own_checks};
use crate::baseline::{Tol, Tolerances};
use crate::document::{CaseEntry, CheckLine, ClaimLine, ConsistencyLine, Erratum, ReportInput};
use crate::figures::Figure;
use crate::summary::{CheckStatus, ClaimRow, Summary, SummaryFormat};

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
    checks.extend(own_checks::gait_checks(case, &reduce, sim.as_ref()));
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

/// The regression gate's tolerance per metric (longest matching prefix wins). Statuses must
/// match exactly everywhere; these bound how far a number may move.
pub fn tolerances() -> Tolerances {
    Tolerances::default()
        // The tool's own checks are error measurements near round-off or integrator
        // tolerance (1e-16 … 1e-9): they may move by a factor across compilers and libm, and
        // only their pass/fail status is a contract. Allow a factor 2, or anything below 1e-9.
        .with(
            "checks.",
            Tol {
                rel: 1.0,
                abs: 1e-9,
            },
        )
        // A claim's residual is either round-off (holds; well below the 1e-9 verdict
        // tolerance) or an O(1e-3 … 1e2) discrepancy (fails) that is a property of the
        // printed formula: the latter must stay put to 1e-4.
        .with(
            "claims.",
            Tol {
                rel: 1e-4,
                abs: 1e-10,
            },
        )
        // Integrator-level numbers of the sections (deviations, balance errors): a factor 2.
        .with(
            "reduced.ode_max_deviation",
            Tol {
                rel: 1.0,
                abs: 1e-9,
            },
        )
        .with(
            "closed_loop.max_tracking_error",
            Tol {
                rel: 1.0,
                abs: 1e-9,
            },
        )
        .with(
            "closed_loop.energy_balance_error",
            Tol {
                rel: 1.0,
                abs: 1e-9,
            },
        )
        .with(
            "closed_loop.nfev",
            Tol {
                rel: 0.05,
                abs: 0.0,
            },
        )
        .with(
            "closed_loop.naccept",
            Tol {
                rel: 0.05,
                abs: 0.0,
            },
        )
        .with("closed_loop.nreject", Tol { rel: 0.5, abs: 5.0 })
}

/// What a check measures, for the report.
fn describe_check(id: &str) -> &'static str {
    let table: [(&str, &str); 17] = [
        (
            "closed_form_vs_ad",
            "closed-form M, H, G vs automatic differentiation of L = T − V (64 random states), relative",
        ),
        (
            "mass_symmetric",
            "max |M − Mᵀ| / max |M| over 64 random states",
        ),
        (
            "mass_not_positive_definite",
            "states (of 64) where the Cholesky factorisation of M fails",
        ),
        (
            "mdot_minus_2c_skew",
            "max |N + Nᵀ| with N = Ṁ − 2C (Ṁ by AD), relative",
        ),
        ("h_at_rest", "max |H(θ, 0)|"),
        (
            "inverse_forward_identity",
            "inverse ∘ forward dynamics on the torques, relative",
        ),
        (
            "passive_energy_drift",
            "relative drift of T + V along the passive flow (U = 0), 1 s, rtol = atol = 1e-11",
        ),
        (
            "step_counts_vs_hairer",
            "|Δ| of NFCN, NSTEP, NACCPT, NREJCT against Hairer's published Arenstorf run",
        ),
        (
            "final_state_vs_hairer",
            "max |y(T) − published y(T)| of the Arenstorf run",
        ),
        (
            "error_ratio",
            "global error at tol 1e-9 over that at 1e-6, Kepler orbit vs Kepler's equation",
        ),
        (
            "closed_form_vs_integration",
            "max |closed form − dopri integration of (14)| over [t0, tf], rad",
        ),
        (
            "tracking_error",
            "max |θ − θd| of the closed loop (17), rad",
        ),
        (
            "work_energy_balance",
            "max |E(t) − E(t0) − ∫θ̇ᵀD_true U dt| / energy scale",
        ),
        (
            "corrections_that_fail",
            "corrections in derivations/ that the checker does not confirm",
        ),
        (
            "claims_not_loaded",
            "claims with parse, symbol or target errors",
        ),
        (
            "closed_loop_eigenvalues",
            "max distance of the closed-loop eigenvalues of (4) from the roots of s² + kv s + kp",
        ),
        ("valid", "the robot parameters are valid"),
    ];
    table
        .iter()
        .find(|(k, _)| id.contains(k))
        .map_or("", |(_, d)| d)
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
    let claims = out
        .ledger
        .claims
        .iter()
        .zip(&rounded.claims)
        .map(|(c, row)| {
            let mut why = Vec::new();
            if c.status == ledger::Status::Fails {
                match (c.corrected_status, &c.corrected) {
                    (Some(ledger::Status::Holds), Some(k)) => why.push(format!("corrected: {k}")),
                    _ if c.holds_under.is_empty() => {
                        why.push("no alternative reading makes it hold".into())
                    }
                    _ => {}
                }
                if !c.holds_under.is_empty() {
                    why.push(format!("holds under {}", c.holds_under.join(" or ")));
                }
            }
            if let Some(n) = &c.note {
                why.push(n.clone());
            }
            ClaimLine::from_row(row, why.join("; "))
        })
        .collect();
    let errata = out
        .ledger
        .errata()
        .into_iter()
        .map(|e| Erratum {
            equation: format!("({}) {}", e.equation, e.id),
            printed: e.printed,
            corrected: match (e.corrected, e.corrected_status) {
                (Some(k), Some(ledger::Status::Holds)) => k,
                (Some(k), _) => format!("{k} (NOT confirmed by the checker)"),
                (None, _) if !e.holds_under.is_empty() => {
                    format!("as printed, under {}", e.holds_under.join(" or "))
                }
                (None, _) => "—".into(),
            },
            evidence: e.evidence,
        })
        .collect();
    let mut consistency: Vec<ConsistencyLine> = out
        .ledger
        .consistency
        .iter()
        .map(|c| ConsistencyLine {
            id: c.id.clone(),
            description: c.what.clone(),
            value: c.residual,
            limit: Some(out.ledger.tolerance),
            ok: c.status == ledger::Status::Holds,
        })
        .collect();
    consistency.extend(out.ledger.plausibility.iter().map(|p| ConsistencyLine {
        id: p.id.clone(),
        description: p.what.clone(),
        value: p.value,
        limit: Some(p.limit),
        ok: p.status == ledger::Status::Holds,
    }));
    let checks = rounded
        .checks
        .iter()
        .map(|c| CheckLine {
            id: c.id.clone(),
            description: describe_check(&c.id).to_string(),
            status: c.status,
            value: c.value,
            limit: c.limit,
        })
        .collect();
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

/// Run `fivelink verify`.
pub fn run(args: &VerifyArgs) -> Result<u8, CliError> {
    let start = Instant::now();
    let case = load_case(args.case.as_deref())?;
    let dir = derivations_dir(args.derivations.as_deref())?;
    let ledger =
        ledger::load(&dir).map_err(|e| CliError::Input(super::one_line(&e.to_string())))?;
    let baseline = args
        .baseline
        .clone()
        .unwrap_or_else(|| args.out.join("baseline.json"));
    // Fail early, before any work, when the gate has nothing to compare with.
    if args.check && !baseline.is_file() {
        return Err(CliError::Input(format!(
            "no baseline at {}: run `fivelink verify --bless` to create it",
            baseline.display()
        )));
    }
    let out = compute(&case, &ledger)?;
    let fmt = SummaryFormat::default();
    let summary_text = out.summary.to_json_string(&fmt);

    let mut notes = vec![
        format!(
            "Produced by `fivelink verify` (fivelink {}) from the claims in {}; reading: {}.",
            env!("CARGO_PKG_VERSION"),
            "derivations/arous-boubaker-2014",
            if case.reading().label().is_empty() { "the paper's own (convention printed, s = −1, projection rows)".to_string() } else { case.reading().label() }
        ),
        "A claim's verdict comes only from its check: the printed expression evaluated against the model derived here at 64+ seeded random states and parameter sets (relative residual ≤ 1e-9 holds). holds_under lists the minimal alternative readings under which a failing claim holds.".into(),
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
    let doc = document(&case, &out, &out.summary.rounded(&fmt), notes);

    let mut files: Vec<(String, Vec<u8>)> = vec![
        ("summary.json".into(), summary_text.clone().into_bytes()),
        (
            "REPORT.md".into(),
            crate::markdown::render(&doc).into_bytes(),
        ),
        ("index.html".into(), crate::html::render(&doc).into_bytes()),
    ];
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
        .filter(|c| c.status == CheckStatus::Fail)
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
    let mut code = if failed.is_empty() { 0 } else { 1 };
    if args.bless {
        crate::atomic::write_atomic(&baseline, summary_text.as_bytes())
            .map_err(|e| CliError::Input(format!("--bless: {e}")))?;
        println!("baseline {} rewritten from this run", baseline.display());
    }
    if args.check {
        let cmp = crate::baseline::check_against(&baseline, &out.summary, &fmt, &tolerances())
            .map_err(|e| CliError::Input(e.to_string()))?;
        print!("{}", cmp.to_text());
        if cmp.has_regression() {
            println!("regression against {}", baseline.display());
            code = 1;
        } else {
            println!("no regression against {}", baseline.display());
        }
    }
    println!(
        "report written to {} in {:.2} s",
        args.out.display(),
        start.elapsed().as_secs_f64()
    );
    Ok(code)
}
