//! A robot derivation (`checker = "robot"` in `paper.toml`): claims about a robot file's
//! model, judged by `ledger::RobotLedger` (exactly where the claim is in the exact class, by
//! sampling always), the tool's own checks on that model ([`super::robot_checks`]) and, when
//! `paper.toml` gives a published periodic gait (`[cycle]`), that gait reproduced with its
//! Floquet multipliers and the walking figures ([`crate::walking::cycle`]).

use std::path::Path;

use serde_json::{Value, json};

use super::{Error, Options, Verified, claims, robot_checks};
use crate::document::{CaseEntry, ReportInput, Section};
use crate::summary::Summary;
use crate::walking::cycle;

/// Runs the checker of the robot derivation `paper` (folder `derivations`) on the robot file
/// `robot_file` and assembles its report.
pub fn run(
    paper: &ledger::paper::Paper,
    derivations: &Path,
    robot_file: &Path,
    opts: &Options,
) -> Result<Verified, Error> {
    let spec = model::robot_file::load(robot_file)?;
    let ledger = ledger::RobotLedger::load(derivations, &spec)?;
    let lrep = ledger.check();

    let mut checks = robot_checks::model_checks(&spec);
    if spec.walking.is_some() {
        checks.extend(robot_checks::impact_checks(&spec));
    }
    checks.extend(claims::ledger_checks(&lrep));
    let cycle = paper
        .cycle
        .as_ref()
        .map(|reference| cycle::robot_cycle(&spec, reference).map_err(|e| e.to_string()));
    match &cycle {
        Some(Ok(c)) => checks.extend(c.checks()),
        Some(Err(_)) => checks.push(super::own_checks::row(
            "walking.cycle.computed",
            f64::NAN,
            0.0,
        )),
        None => {}
    }

    let robot_path = shown_path(robot_file);
    let mut sections: Vec<(String, Value)> = vec![
        ("paper".into(), json!(paper.title)),
        (
            "robot".into(),
            json!({"file": robot_path, "name": spec.name, "coordinates": spec.coordinates(), "gravity": spec.gravity.value}),
        ),
        ("parameters".into(), parameters_json(&spec)),
    ];
    if let Some(c) = &cycle {
        let v = match c {
            Ok(c) => serde_json::to_value(c).unwrap_or(Value::Null),
            Err(e) => json!({ "error": e }),
        };
        sections.push(("walking".into(), json!({ "cycle": v })));
    }
    sections.push((
        "ledger_errors".into(),
        Value::Array(lrep.errors.iter().map(|e| json!(e.to_string())).collect()),
    ));
    let summary = Summary {
        claims: claims::claim_rows(&lrep),
        checks,
        sections,
    };

    let mut figures = Vec::new();
    let mut figure_errors = Vec::new();
    if let Some(Ok(c)) = &cycle {
        for r in c.figures(&spec) {
            match r {
                Ok(f) => figures.push(f),
                Err(e) => figure_errors.push(e.to_string()),
            }
        }
    }

    let rounded = summary.rounded(&opts.format);
    let exact = lrep
        .claims
        .iter()
        .filter(|c| c.method == ledger::Method::Exact)
        .count();
    let mut notes = vec![
        format!(
            "Produced by `fivelink verify` (fivelink {}) from the claims in derivations/{} on the robot file {robot_path}.",
            env!("CARGO_PKG_VERSION"),
            paper.name,
        ),
        format!(
            "A claim's verdict comes only from its check. {exact} of the {} claims are in the exact class (polynomials in the parameters and velocities times sines and cosines of the angles): for them printed − true is brought into an exact normal form against the model derived symbolically from the robot file, and the claim holds exactly when that difference is zero (method exact; the difference is shown when it is not). Every claim is also evaluated against the numeric model at seeded random states and parameter sets (relative residual ≤ 1e-9 holds; method sampled where that is the only route), as an own check that both routes agree.",
            lrep.claims.len()
        ),
    ];
    notes.extend(lrep.errors.iter().map(|e| format!("Claim not loaded: {e}")));
    notes.extend(
        figure_errors
            .iter()
            .map(|e| format!("Figure not drawn: {e}")),
    );

    let mut report_sections = Vec::new();
    if let Some(c) = &cycle {
        report_sections.push(match c {
            Ok(c) => Section {
                id: "walking",
                heading: "Walking".to_string(),
                paragraphs: vec![c.paragraph()],
                tables: vec![c.table()],
            },
            Err(e) => Section {
                id: "walking",
                heading: "Walking".to_string(),
                paragraphs: vec![format!("The periodic gait: not computed: {e}")],
                tables: Vec::new(),
            },
        });
    }
    let document = ReportInput {
        title: format!("fivelink: {}, verified equation by equation", paper.title),
        notes,
        case_summary: spec
            .parameters
            .iter()
            .map(|p| CaseEntry::new(format!("parameters.{}", p.name), p.quantity.expr.clone()))
            .collect(),
        claims: claims::claim_lines(&lrep, &rounded),
        errata: claims::errata(&lrep),
        consistency: claims::consistency_lines(&lrep),
        checks: claims::check_lines(&rounded),
        figures: figures.clone(),
        sections: report_sections,
    };
    let summary_json = summary.to_json_string(&opts.format);
    Ok(Verified {
        paper: paper.clone(),
        summary,
        ledger: lrep,
        figures,
        figure_errors,
        document,
        summary_json,
        format: opts.format,
    })
}

/// The robot file's parameters, name → value (the summary's `parameters` section).
fn parameters_json(spec: &model::spec::RobotSpec) -> Value {
    let mut m = serde_json::Map::new();
    for p in &spec.parameters {
        m.insert(p.name.clone(), json!(p.quantity.value));
    }
    Value::Object(m)
}

/// The robot file's path as the report shows it: relative and with `/` separators, so that
/// the report is the same on every machine; the part from `robots/` on when it has one.
fn shown_path(p: &Path) -> String {
    let text = p.to_string_lossy().replace('\\', "/");
    match text.rfind("robots/") {
        Some(i) => text[i..].to_string(),
        None => p
            .file_name()
            .map_or(text.clone(), |n| n.to_string_lossy().into_owned()),
    }
}
