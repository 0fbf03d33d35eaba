#![doc = include_str!("../README.md")]
//!
//! # Modules
//!
//! * [`paper`] reads `derivations/<paper>/paper.toml` (title, checker, robot file).
//! * [`load`] reads `derivations/<paper>/*.toml` ([`data`] documents the schema).
//! * [`Ledger::check`] judges every claim for a [`gait::Case`] ([`check`] defines residual
//!   and tolerance; [`eval`] states the binding rule; [`truth`] computes the truth).
//! * [`consistency`] compares printed equations with each other (exmex differentiation).
//! * [`Ledger::printed_theta1`] is θ1,d(t) of (15) as a reader computes it from the paper
//!   alone (the printed chain).
//!
//! Verdicts come only from these checks; nothing in this crate lists which claims hold.

pub mod check;
pub mod consistency;
pub mod data;
pub mod eval;
pub mod exact;
pub mod expr;
pub mod paper;
pub mod plausibility;
pub mod registry;
pub mod report;
pub mod rng;
pub mod robot;
pub mod truth;
pub mod typeset;
mod verdict;

use std::path::Path;

pub use check::{ReadingInfo, Status, TOLERANCE, TruthSource, TruthTable, WorstPoint};
pub use data::{At, Claim, ClaimError, LedgerError};
pub use report::{
    ClaimResult, ConsistencyResult, Erratum, LedgerReport, Method, PlausibilityResult,
    ReadingResidual,
};
pub use robot::RobotLedger;
pub use truth::{ModelTruth, SamplingOptions};

use eval::{Binder, Definitions, Printed};
use registry::Registry;

/// The loaded claims of one paper.
#[derive(Clone, Debug)]
pub struct Ledger {
    claims: Vec<Claim>,
    auxiliary: Vec<data::Auxiliary>,
    errors: Vec<ClaimError>,
    defs: Definitions,
}

/// Loads every `*.toml` claims file in `dir`. Claims with errors are kept as
/// [`ClaimError`]s (reported by [`Ledger::check`]); only unreadable files, invalid TOML or
/// a bad `symbol` key ([`LedgerError::Symbol`]) are a [`LedgerError`].
pub fn load(dir: impl AsRef<Path>) -> Result<Ledger, LedgerError> {
    Ok(Ledger::from_loaded(data::load_dir(
        dir.as_ref(),
        Registry::five_link(),
    )?))
}

impl Ledger {
    /// Builds a ledger from one claims file's text (`file` names it in messages).
    pub fn from_str(text: &str, file: &str) -> Result<Ledger, LedgerError> {
        Ok(Ledger::from_loaded(data::parse_str(
            text,
            Path::new(file),
            Registry::five_link(),
        )?))
    }

    fn from_loaded(mut l: data::Loaded) -> Ledger {
        // Heel strike is a robot file's (`[walking]`); the five-link's truth has no such points.
        data::refuse(&mut l, |c| {
            (c.at == At::HeelStrike).then(|| data::HEEL_STRIKE_NEEDS_WALKING.to_string())
        });
        let defs = Definitions::build(&l.claims, Registry::five_link());
        Ledger {
            claims: l.claims,
            auxiliary: l.auxiliary,
            errors: l.errors,
            defs,
        }
    }

    /// The claims that loaded.
    pub fn claims(&self) -> &[Claim] {
        &self.claims
    }

    /// Claims that could not be loaded.
    pub fn errors(&self) -> &[ClaimError] {
        &self.errors
    }

    /// Auxiliary expressions (not printed claims).
    pub fn auxiliary(&self) -> &[data::Auxiliary] {
        &self.auxiliary
    }

    /// The printed definitions of derived symbols (for the printed chain).
    pub fn definitions(&self) -> &Definitions {
        &self.defs
    }

    /// Checks every claim against the model and gait crates for `case` (with the default
    /// sampling: the case itself plus 64 perturbed samples), then the consistency and
    /// plausibility checks.
    pub fn check(&self, case: &gait::Case) -> LedgerReport {
        self.check_with_options(case, &SamplingOptions::default())
    }

    /// [`Ledger::check`] with explicit sampling options.
    pub fn check_with_options(&self, case: &gait::Case, opts: &SamplingOptions) -> LedgerReport {
        let truth = ModelTruth::new(case, opts);
        let mut rep = self.check_with(&truth);
        rep.plausibility = plausibility::findings(case);
        rep.consistency.extend(self.chain_results(case));
        rep
    }

    /// θ1,d(t) through the printed and the corrected chains against `gait`'s closed form for
    /// `case` (101 times over [t0, tf]; residual relative to max |θ1,d|).
    pub fn chain_results(&self, case: &gait::Case) -> Vec<ConsistencyResult> {
        let Ok(robot) = case.robot() else {
            return Vec::new();
        };
        let Ok(cf) =
            gait::reduce(&robot, &case.gait).and_then(|r| gait::ClosedForm::solve(&r, &case.gait))
        else {
            return Vec::new();
        };
        let mut out = Vec::new();
        for (chain, id, what) in [
            (
                Chain::Printed,
                "eq15_chain",
                "θ1,d(t) of (15) computed from the paper alone (printed chain) vs the closed form of the true (14)",
            ),
            (
                Chain::Corrected,
                "eq15_chain (corrected)",
                "θ1,d(t) of (15) through every correction (corrected chain) vs the closed form of the true (14)",
            ),
        ] {
            let Some(f) = self.chain_theta1(case, chain) else {
                continue;
            };
            let (mut diff, mut scale) = (0.0f64, 0.0f64);
            for i in 0..=100 {
                let t = case.gait.t0 + (case.gait.tf - case.gait.t0) * f64::from(i) / 100.0;
                let (a, b) = (f(t), cf.theta1(t));
                diff = diff.max(if a.is_finite() {
                    (a - b).abs()
                } else {
                    f64::INFINITY
                });
                scale = scale.max(b.abs());
            }
            let residual = (diff / scale.max(check::TINY)).min(f64::MAX);
            let status = if residual <= TOLERANCE {
                Status::Holds
            } else {
                Status::Fails
            };
            out.push(ConsistencyResult {
                id: id.into(),
                what: what.into(),
                status,
                residual,
            });
        }
        out
    }

    /// Judges the claims against any truth source, and runs the consistency checks.
    pub fn check_with(&self, truth: &dyn TruthSource) -> LedgerReport {
        let readings = truth.readings();
        let reg = Registry::five_link();
        // The exact route: the paper's model in the base reading's convention, when the
        // truth is the paper's model.
        let reading = truth.reading(0);
        let model = reading.and_then(|r| exact::model(r.convention).map(|m| (m, r)));
        let five_link = model
            .as_ref()
            .map(|(model, reading)| exact::FiveLink { model, reading });
        let names = typeset::with_symbols(typeset::names(), &self.auxiliary);
        let claims = verdict::claim_results(
            &self.claims,
            &self.defs,
            truth,
            reg,
            five_link.as_ref().map(|f| f as &dyn exact::ExactTruth),
            &|_| &names,
        );
        LedgerReport {
            claims,
            consistency: consistency::run(self),
            plausibility: Vec::new(),
            errors: self.errors.clone(),
            readings: readings.iter().map(|r| r.label.clone()).collect(),
            tolerance: TOLERANCE,
        }
    }

    /// Evaluates claim `id` in the printed chain (every derived symbol bound to its printed
    /// claim) in the truth table `env`. `None` if there is no such claim or it has no value.
    pub fn printed_chain_value(&self, id: &str, env: &[f64]) -> Option<Vec<f64>> {
        let c = self.claims.iter().find(|c| c.id == id)?;
        Binder {
            defs: &self.defs,
            printed: Printed::All,
            env,
        }
        .body(&c.printed)
        .ok()
    }

    /// θ1,d(t) of the paper's printed (15), computed as a reader would from the paper alone
    /// (printed chain: printed M_ij, G_i and their symbolic derivatives, printed M1, H1, K,
    /// M2, C1, C2, C3, r1, r2), for the parameters of `case` in its own reading.
    /// Returns `None` if there is no claim `eq15` or the case's truth table cannot be built.
    pub fn printed_theta1(&self, case: &gait::Case) -> Option<impl Fn(f64) -> f64 + '_> {
        self.chain_theta1(case, Chain::Printed)
    }

    /// θ1,d(t) of (15) through a whole chain of claims: [`Chain::Printed`] as printed, or
    /// [`Chain::Corrected`] with every claim that has a correction replaced by it (the
    /// corrected chain should reproduce `gait`'s θ1,d(t) when the corrections are complete).
    pub fn chain_theta1(
        &self,
        case: &gait::Case,
        chain: Chain,
    ) -> Option<impl Fn(f64) -> f64 + '_> {
        let env = truth::equilibrium_table(case)?;
        let c = self.claims.iter().find(|c| c.id == "eq15")?;
        let body = match chain {
            Chain::Printed => c.printed.clone(),
            Chain::Corrected => c.corrected.clone().unwrap_or_else(|| c.printed.clone()),
        };
        let defs = match chain {
            Chain::Printed => self.defs.clone(),
            Chain::Corrected => {
                let corrected: Vec<Claim> = self
                    .claims
                    .iter()
                    .map(|c| {
                        let mut c = c.clone();
                        if let Some(b) = &c.corrected {
                            c.printed = b.clone();
                        }
                        c
                    })
                    .collect();
                Definitions::build(&corrected, Registry::five_link())
            }
        };
        let tq = Registry::five_link().quantity("t")?;
        Some(move |t: f64| {
            let mut e = env.clone();
            e[tq] = t;
            Binder {
                defs: &defs,
                printed: Printed::All,
                env: &e,
            }
            .body(&body)
            .ok()
            .and_then(|v| v.first().copied())
            .unwrap_or(f64::NAN)
        })
    }
}

/// Which chain of claims [`Ledger::chain_theta1`] follows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Chain {
    /// Every derived symbol from its printed claim.
    Printed,
    /// Every derived symbol from its corrected claim where the data gives a correction.
    Corrected,
}
