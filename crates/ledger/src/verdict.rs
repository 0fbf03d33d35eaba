//! The verdict on every claim of a claims file: the sampled judgement under every reading
//! ([`crate::check::judge`]), the exact one where the claim is in the exact class
//! ([`crate::exact`]), the diagnosis by alternative readings, and the typeset formulas —
//! gathered into [`ClaimResult`]s. Shared by the five-link [`crate::Ledger`] and
//! [`crate::RobotLedger`].

use crate::check::{self, Status, TruthSource, judge};
use crate::data::{At, Claim};
use crate::eval::Definitions;
use crate::exact::{self, ExactTruth};
use crate::registry::Registry;
use crate::report::{ClaimResult, Method, ReadingResidual};
use crate::typeset;
use symbolic::print::Names;

/// Judges every claim against `truth` (sampled) and, where `exact` is given and the claim is
/// in the exact class, exactly; `reg` is the registry the claims were read against, `names`
/// how its symbols are typeset in a claim judged where its `at` says (a robot file's state
/// before an impact prints θ̇⁻ at heel strike).
pub(crate) fn claim_results<'n>(
    claims: &[Claim],
    defs: &Definitions,
    truth: &dyn TruthSource,
    reg: &Registry,
    exact: Option<&dyn ExactTruth>,
    names: &dyn Fn(At) -> &'n Names,
) -> Vec<ClaimResult> {
    let readings = truth.readings();
    let style = exact.map(ExactTruth::style);
    let mut out = Vec::with_capacity(claims.len());
    for c in claims {
        let names = names(c.at);
        let base = judge(c, &c.printed, claims, defs, truth, 0, reg);
        let mut tried = vec![ReadingResidual {
            reading: String::new(),
            residual: base.residual,
            status: base.status,
        }];
        let mut holding = Vec::new();
        if base.status == Status::Fails {
            for (r, info) in readings.iter().enumerate().skip(1) {
                let j = judge(c, &c.printed, claims, defs, truth, r, reg);
                if j.status == Status::Holds {
                    holding.push(info);
                }
                tried.push(ReadingResidual {
                    reading: info.label.clone(),
                    residual: j.residual,
                    status: j.status,
                });
            }
        }
        let corrected = c
            .corrected
            .as_ref()
            .map(|b| judge(c, b, claims, defs, truth, 0, reg));
        // The exact verdicts, where the claim is in the class (see `exact`).
        let verdict = exact.and_then(|x| exact::judge_with(c, &c.printed, x).ok());
        let corrected_exact = exact
            .zip(c.corrected.as_ref())
            .and_then(|(x, b)| exact::judge_with(c, b, x).ok().map(|v| v.status));
        let failed = verdict
            .as_ref()
            .filter(|v| v.status == Status::Fails)
            .zip(style.as_ref());
        let generated = exact
            .zip(failed)
            .map(|(x, (v, _))| exact::vocabulary::generate(c, x, v));
        out.push(ClaimResult {
            id: c.id.clone(),
            equation: c.equation.clone(),
            status: verdict.as_ref().map_or(base.status, |v| v.status),
            method: if verdict.is_some() {
                Method::Exact
            } else {
                Method::Sampled
            },
            sampled_status: base.status,
            difference: failed.map(|(v, s)| exact::difference_text_in(c, &v.difference, s, reg)),
            generated: generated.as_ref().map(|g| exact::join(c, &g.entries)),
            generated_entries: generated.as_ref().map_or(Vec::new(), |g| g.entries.clone()),
            shape: c.target.shape,
            printed_math: typeset::body_in(&c.printed, c.target.shape, names).ok(),
            corrected_math: c
                .corrected
                .as_ref()
                .and_then(|b| typeset::body_in(b, c.target.shape, names).ok()),
            generated_math: generated
                .as_ref()
                .zip(style.as_ref())
                .and_then(|(g, s)| g.math(c.target.shape, names, s)),
            corrected_exact_status: corrected_exact,
            residual: base.residual,
            holds_under: check::minimal(&holding),
            worst_point: base.worst,
            printed: c.printed_text.clone(),
            corrected: c.corrected_text.clone(),
            corrected_status: corrected.as_ref().map(|j| j.status),
            corrected_residual: corrected.as_ref().map(|j| j.residual),
            target: c.target.name.clone(),
            at: c.at,
            points: base.points,
            readings: tried,
            note: c.note.clone(),
            source: format!("{}:{}", c.file.display(), c.line),
        });
    }
    out
}
