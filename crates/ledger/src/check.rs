//! Judging claims: residuals over sampled points, status, and the diagnosis by alternative
//! readings.
//!
//! **Residual.** For a claim with printed entries p_e and true entries t_e at the points P
//! where it is evaluated (and its condition holds),
//!
//! residual = max_{P, e} |p_e − t_e| / max(max_{P, f} |t_f|, [`TINY`]),
//!
//! where f runs over the whole object the target belongs to (all of M for `M14`, all of D for
//! `D`): an entry whose true value is zero (M34, h11) is still measured against the
//! magnitude of its matrix, not against its own rounding noise.
//!
//! **Tolerance.** A claim holds when its residual ≤ [`TOLERANCE`] = 1e-9. Both sides are
//! double-precision closed forms of modest depth (sums of ≲ 30 products of trigonometric
//! terms; the closed form (15) has e^{r t} ≲ e^{10} and cancels at worst to ~1e4·ε ≈ 2e-12
//! relative), and the linearisation (4) is taken by Richardson-extrapolated central
//! differences with error ~1e-12. A correct formula therefore agrees to ≲ 1e-11; a typo
//! changes a term that, at randomly perturbed parameters, is a fraction ≳ 1e-3 of the scale.
//! 1e-9 sits two orders above round-off and six below any typo.

use serde::Serialize;

use crate::data::{At, Body, Claim};
use crate::eval::{Binder, Definitions, Printed};
use crate::registry::Registry;

/// Largest residual at which a claim holds (see the module documentation).
pub const TOLERANCE: f64 = 1e-9;
/// Floor of the residual's denominator (an object that is exactly zero everywhere).
pub const TINY: f64 = 1e-300;

/// One reading of the paper, as the checker needs it.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct ReadingInfo {
    /// Label: "" for the base reading, else the changed keys joined by commas.
    pub label: String,
    /// The changed keys (`robot.convention=hanging`, ...); empty for the base.
    pub keys: Vec<String>,
}

impl ReadingInfo {
    /// From a label as written by `gait::Reading::label`.
    pub fn from_label(label: &str) -> ReadingInfo {
        let keys = label
            .split(',')
            .filter(|s| !s.is_empty())
            .map(str::to_string)
            .collect();
        ReadingInfo {
            label: label.to_string(),
            keys,
        }
    }
}

/// The true value of every quantity at one point.
#[derive(Clone, Debug)]
pub struct TruthTable {
    /// Values indexed by quantity (NaN where the truth is not defined, e.g. C1 outside the
    /// exponential regime).
    pub values: Vec<f64>,
    /// Which parameter sample this point uses ("case" or "perturbed #k").
    pub sample: String,
}

/// Where the truth comes from: the model and gait crates ([`crate::truth::ModelTruth`]) or a
/// synthetic table in tests.
pub trait TruthSource {
    /// The readings, base first.
    fn readings(&self) -> &[ReadingInfo];
    /// Truth tables of every point under reading `reading`, at random states or at θeq.
    fn tables(&self, reading: usize, at: At) -> &[TruthTable];
    /// θ̈ of the true model at the state of that point under torque `u` (for `ddth_cl17`).
    fn closed_loop(&self, _reading: usize, _at: At, _point: usize, _u: &[f64]) -> Option<Vec<f64>> {
        None
    }
    /// Reading `reading` as the gait crate spells it, when the truth is the paper's model
    /// (then claims in the exact class are also judged exactly, [`crate::exact`]); `None` for
    /// a synthetic truth.
    fn reading(&self, _reading: usize) -> Option<gait::Reading> {
        None
    }
}

/// Holds or fails.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Status {
    /// Residual ≤ [`TOLERANCE`] at every point.
    Holds,
    /// Residual above the tolerance (or no point where it could be evaluated).
    Fails,
}

impl Status {
    /// "holds" / "fails".
    pub fn as_str(self) -> &'static str {
        match self {
            Status::Holds => "holds",
            Status::Fails => "fails",
        }
    }
    fn from_residual(r: f64, points: usize) -> Status {
        if points > 0 && r <= TOLERANCE {
            Status::Holds
        } else {
            Status::Fails
        }
    }
}

/// The point where a claim is worst.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct WorstPoint {
    /// Index of the point.
    pub point: usize,
    /// Parameter sample ("case", "perturbed #k").
    pub sample: String,
    /// The target entry that is worst.
    pub entry: String,
    /// Printed value there.
    pub printed: f64,
    /// True value there.
    pub truth: f64,
    /// The coordinates at the point (θ1..θ5; a robot file's, in file order).
    pub theta: Vec<f64>,
    /// Their velocities.
    pub dtheta: Vec<f64>,
    /// t at the point (the five-link's gait time; `None` for a robot file).
    pub t: Option<f64>,
}

/// The outcome of one claim under one reading.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Judgement {
    /// The residual (clamped to f64::MAX when the printed value is not finite).
    pub residual: f64,
    /// Holds or fails.
    pub status: Status,
    /// Points where the claim was evaluated.
    pub points: usize,
    /// The worst point.
    pub worst: Option<WorstPoint>,
}

/// Judges `body` (the printed or corrected expression of `claim`, read against `reg`)
/// under reading `r`.
pub fn judge(
    claim: &Claim,
    body: &Body,
    claims: &[Claim],
    defs: &Definitions,
    truth: &dyn TruthSource,
    r: usize,
    reg: &Registry,
) -> Judgement {
    let tables = truth.tables(r, claim.at);
    let mut max_diff = 0.0f64;
    let mut scale = 0.0f64;
    let mut points = 0;
    let mut worst: Option<WorstPoint> = None;
    let torque_claim = claim
        .torque_from
        .as_ref()
        .and_then(|id| claims.iter().find(|c| &c.id == id));
    for (p, table) in tables.iter().enumerate() {
        let env = &table.values;
        let binder = Binder {
            defs,
            printed: Printed::Only(&claim.uses_printed),
            env,
        };
        if let Some(c) = &claim.condition {
            let v = Binder {
                defs,
                printed: Printed::Only(&[]),
                env,
            }
            .expr(c);
            if v.is_nan() || v <= 0.0 {
                continue;
            }
        }
        // The truth at this point.
        let (truth_vals, scale_vals): (Vec<f64>, Vec<f64>) = if let Some(tc) = torque_claim {
            let tb = Binder {
                defs,
                printed: Printed::Only(&tc.uses_printed),
                env,
            };
            let Ok(u) = tb.body(&tc.printed) else {
                continue;
            };
            let Some(a) = truth.closed_loop(r, claim.at, p, &u) else {
                continue;
            };
            (a.clone(), a)
        } else {
            (
                claim.target.entries.iter().map(|&q| env[q]).collect(),
                claim.target.scale.iter().map(|&q| env[q]).collect(),
            )
        };
        if truth_vals.iter().any(|v| !v.is_finite()) {
            continue;
        }
        let Ok(printed) = binder.body(body) else {
            continue;
        };
        points += 1;
        for v in scale_vals.iter().filter(|v| v.is_finite()) {
            scale = scale.max(v.abs());
        }
        for (k, (pv, tv)) in printed.iter().zip(&truth_vals).enumerate() {
            let d = if pv.is_finite() {
                (pv - tv).abs()
            } else {
                f64::INFINITY
            };
            if worst.is_none() || d > max_diff {
                max_diff = max_diff.max(d);
                worst = Some(WorstPoint {
                    point: p,
                    sample: table.sample.clone(),
                    entry: claim
                        .target
                        .entries
                        .get(k)
                        .map_or_else(|| format!("#{k}"), |&q| reg.name(q).to_string()),
                    printed: *pv,
                    truth: *tv,
                    theta: reg.coordinates().iter().map(|&q| env[q]).collect(),
                    dtheta: reg.velocities().iter().map(|&q| env[q]).collect(),
                    t: reg.quantity("t").map(|q| env[q]),
                });
            }
        }
    }
    let residual = if points == 0 {
        f64::MAX
    } else {
        (max_diff / scale.max(TINY)).min(f64::MAX)
    };
    Judgement {
        residual,
        status: Status::from_residual(residual, points),
        points,
        worst,
    }
}

/// Keeps only minimal readings: a reading is dropped if another holding reading changes a
/// strict subset of its keys.
pub fn minimal(holding: &[&ReadingInfo]) -> Vec<String> {
    holding
        .iter()
        .filter(|r| {
            !holding
                .iter()
                .any(|o| o.keys.len() < r.keys.len() && o.keys.iter().all(|k| r.keys.contains(k)))
        })
        .map(|r| r.label.clone())
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    const KEYS: [&str; 3] = ["a=1", "b=1", "c=1"];

    fn reading(mask: u8) -> ReadingInfo {
        let keys: Vec<&str> = (0..3)
            .filter(|i| mask & (1 << i) != 0)
            .map(|i| KEYS[i])
            .collect();
        ReadingInfo::from_label(&keys.join(","))
    }

    proptest! {
        /// `minimal` returns an antichain that covers every holding reading from below.
        #[test]
        fn minimal_is_an_antichain_covering_all_holding_readings(set in 0u8..=255) {
            let holding: Vec<ReadingInfo> = (1u8..8).filter(|m| set & (1 << m) != 0).map(reading).collect();
            let refs: Vec<&ReadingInfo> = holding.iter().collect();
            let out = minimal(&refs);
            let subset = |a: &ReadingInfo, b: &ReadingInfo| a.keys.iter().all(|k| b.keys.contains(k));
            let outs: Vec<ReadingInfo> = out.iter().map(|l| ReadingInfo::from_label(l)).collect();
            for a in &outs {
                for b in &outs {
                    prop_assert!(a == b || !subset(a, b), "{:?} ⊂ {:?}", a, b);
                }
            }
            for h in &holding {
                prop_assert!(outs.iter().any(|o| subset(o, h)));
            }
        }
    }
}
