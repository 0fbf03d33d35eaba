//! What the five-link and the robot pipelines share: the ledger's report as `summary.json`
//! rows, as the ledger's own checks, and as the lines of the report document (claims, errata,
//! consistency, own checks with what each measures).

use crate::document::{CheckLine, ClaimLine, ConsistencyLine, Erratum, Math};
use crate::pipeline::own_checks;
use crate::summary::{CheckRow, ClaimRow, Summary};

/// One `claims` row per claim of the ledger's report.
pub fn claim_rows(ledger: &ledger::LedgerReport) -> Vec<ClaimRow> {
    ledger
        .claims
        .iter()
        .map(|c| ClaimRow {
            id: c.id.clone(),
            equation: c.equation.clone(),
            status: c.status.as_str().to_string(),
            method: c.method.as_str().to_string(),
            residual: c.residual,
            holds_under: c.holds_under.clone(),
            difference: c.difference.clone(),
            generated: c.generated.clone(),
        })
        .collect()
}

/// The ledger's own checks: corrections the checker does not confirm, exact verdicts that
/// disagree with sampled ones, claims that did not load.
pub fn ledger_checks(ledger: &ledger::LedgerReport) -> Vec<CheckRow> {
    let corrected_failing = ledger
        .claims
        .iter()
        .filter(|c| c.corrected_status == Some(ledger::Status::Fails))
        .count();
    vec![
        own_checks::row(
            "ledger.corrections_that_fail",
            corrected_failing as f64,
            0.0,
        ),
        // Every exact verdict (printed and corrected) against the sampled one: two
        // independent routes to the same verdict, so any disagreement is a bug in one of them.
        own_checks::row(
            "ledger.exact_disagrees_with_sampled",
            ledger.exact_disagreements().len() as f64,
            0.0,
        ),
        own_checks::row("ledger.claims_not_loaded", ledger.errors.len() as f64, 0.0),
    ]
}

/// The claims table's lines, from the rounded summary (so that the tables are as
/// deterministic as summary.json).
pub fn claim_lines(ledger: &ledger::LedgerReport, rounded: &Summary) -> Vec<ClaimLine> {
    ledger
        .claims
        .iter()
        .zip(&rounded.claims)
        .map(|(c, row)| {
            let mut why = Vec::new();
            if let Some(d) = &c.difference {
                why.push(format!("exactly, printed − true = {d}"));
            }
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
            ClaimLine {
                printed: c.printed.clone(),
                printed_math: c.printed_math.clone().map(math),
                ..ClaimLine::from_row(row, why.join("; "))
            }
        })
        .collect()
}

/// The errata's lines: each failing claim, printed beside its correction, with the evidence.
pub fn errata(ledger: &ledger::LedgerReport) -> Vec<Erratum> {
    ledger
        .errata()
        .into_iter()
        .map(|e| {
            let (corrected, corrected_math) = correction(&e);
            let mut evidence = Vec::new();
            if let Some(d) = &e.difference {
                evidence.push(format!("exactly, printed − true = {d}"));
            }
            if e.generated.is_some() {
                evidence.push(
                    match e.corrected_exact_status {
                        Some(ledger::Status::Holds) => "correction generated from the model; the hand-written one equals it exactly",
                        Some(ledger::Status::Fails) => "correction generated from the model; the hand-written one DIFFERS from it",
                        None => "correction generated from the model",
                    }
                    .to_string(),
                );
                if !e.holds_under.is_empty() {
                    evidence.push(format!("or as printed, under {}", e.holds_under.join(" or ")));
                }
            }
            evidence.push(e.evidence.clone());
            Erratum {
                equation: format!("({}) {}", e.equation, e.id),
                printed: e.printed.clone(),
                printed_math: e.printed_math.clone().map(math),
                corrected,
                corrected_math,
                evidence: evidence.join("; "),
            }
        })
        .collect()
}

/// The consistency and plausibility lines.
pub fn consistency_lines(ledger: &ledger::LedgerReport) -> Vec<ConsistencyLine> {
    let mut consistency: Vec<ConsistencyLine> = ledger
        .consistency
        .iter()
        .map(|c| ConsistencyLine {
            id: c.id.clone(),
            description: c.what.clone(),
            value: c.residual,
            limit: Some(ledger.tolerance),
            ok: c.status == ledger::Status::Holds,
        })
        .collect();
    consistency.extend(ledger.plausibility.iter().map(|p| ConsistencyLine {
        id: p.id.clone(),
        description: p.what.clone(),
        value: p.value,
        limit: Some(p.limit),
        ok: p.status == ledger::Status::Holds,
    }));
    consistency
}

/// The own checks' lines, from the rounded summary, with what each measures.
pub fn check_lines(rounded: &Summary) -> Vec<CheckLine> {
    rounded
        .checks
        .iter()
        .map(|c| CheckLine {
            id: c.id.clone(),
            description: describe_check(&c.id).to_string(),
            status: c.status,
            value: c.value,
            limit: c.limit,
        })
        .collect()
}

/// What a check measures, for the report.
pub fn describe_check(id: &str) -> &'static str {
    let table: [(&str, &str); 30] = [
        (
            "cycle.published_fixed_point",
            "periodic gait: max |fixed point found from the scaled guess − published state|",
        ),
        (
            "cycle.map_residual",
            "periodic gait: max |P(x*) − x*| of the step-to-step map at the fixed point",
        ),
        (
            "cycle.impact_momentum",
            "periodic gait: |L⁺ − L⁻| through each impact of a 4-step walk, relative to max(|L|, 1)",
        ),
        (
            "impact.momentum",
            "impact map at 32 random states: |L⁺ − L⁻| about the new stance contact, relative to max(|L|, 1)",
        ),
        (
            "impact.constraint",
            "impact map at 32 random states: max |J_e q̇_e⁺| (the striking point at rest), m/s",
        ),
        (
            "impact.energy_gain",
            "impact map at 32 random states: largest kinetic energy gained (a plastic impact gains none), J",
        ),
        (
            "model.general_vs_ad",
            "general model (M, C q̇, G) vs automatic differentiation of L = T − V at 64 random states, relative",
        ),
        (
            "paper_printed.impact_momentum",
            "paper's gait, printed: |L⁺ − L⁻| about the swing ankle through the impact at tf and the swap, relative to max(|L|, 1)",
        ),
        (
            "paper_hanging.impact_momentum",
            "paper's gait, hanging: |L⁺ − L⁻| about the swing ankle through the impact at tf and the swap, relative to max(|L|, 1)",
        ),
        (
            "impact_constraint",
            "paper's gait: max |J_e q̇_e⁺| after the impact at tf (the swing ankle at rest), m/s",
        ),
        (
            "impact_energy_gain",
            "paper's gait: kinetic energy gained at the impact at tf (a plastic impact gains none), J",
        ),
        (
            "reaction_two_methods",
            "paper's gait: ground reaction on the stance foot, floating-base model vs m × (difference of the CoM velocity) + m g, relative to m g",
        ),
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
            "exact_disagrees_with_sampled",
            "claims whose exact verdict (printed or corrected) differs from the sampled one",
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

fn math(m: ledger::typeset::Math) -> Math {
    Math {
        latex: m.latex,
        mathml: m.mathml,
    }
}

/// The errata's correction: the one generated from the model for an exact failure, else the
/// data's if the checker confirms it, else what to read instead.
fn correction(e: &ledger::Erratum) -> (String, Option<Math>) {
    if let Some(g) = &e.generated {
        return (g.clone(), e.generated_math.clone().map(math));
    }
    match (&e.corrected, e.corrected_status) {
        (Some(k), Some(ledger::Status::Holds)) => (k.clone(), e.corrected_math.clone().map(math)),
        (Some(k), _) => (format!("{k} (NOT confirmed by the checker)"), None),
        (None, _) if !e.holds_under.is_empty() => (
            format!("as printed, under {}", e.holds_under.join(" or ")),
            None,
        ),
        (None, _) => ("—".into(), None),
    }
}
