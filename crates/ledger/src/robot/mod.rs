//! Claims about any robot file: the printed formulas of a paper whose robot is a robot file
//! (`robots/*.toml`), read against the file's own symbols and judged against the general
//! model.
//!
//! * [`vocabulary`]: the symbols a claim may use — the file's parameters and coordinates,
//!   `d`/`dd` prefixes, `M<i><j>`, `C<i><j>`, `H<i>`, `G<i>`, `dG<i>_d<coordinate>`,
//!   `D<i><j>`, `T`, `V`, named points and their Jacobians, the state after heel strike.
//! * [`truth`]: the sampled truth, from `model::tree::Model` and the walking crate's impact
//!   map, at seeded random points with perturbed parameters ([`sample`]) or at heel-strike
//!   configurations ([`heel_strike`]).
//! * [`exact`]: the exact truth, from `model::symbolic::derive` (derived once per ledger).
//! * [`notation`]: how the vocabulary is typeset (θs, θ̇⁻, θ⁺ at heel strike).
//!
//! [`RobotLedger::check`] judges every claim by sampling and, where it is in the exact class,
//! exactly, with the five-link ledger's residual, tolerance and report
//! ([`crate::LedgerReport`]); there is one reading (label ""), and no consistency or
//! plausibility checks.

pub mod exact;
pub mod heel_strike;
pub mod notation;
pub mod sample;
pub mod truth;
pub mod vocabulary;

use std::path::Path;

use model::spec::RobotSpec;
use model::symbolic::SymbolicModel;

use crate::check::TOLERANCE;
use crate::data::{self, At, Claim, ClaimError, LedgerError};
use crate::eval::Definitions;
use crate::report::LedgerReport;
use crate::verdict;
pub use truth::{RobotSampling, RobotTruth, TruthError};
pub use vocabulary::{Vocabulary, VocabularyError};

/// Why a robot file's claims cannot be checked at all.
#[derive(Debug, thiserror::Error)]
pub enum RobotError {
    /// The vocabulary cannot be built (too many coordinates, a name clash).
    #[error(transparent)]
    Vocabulary(#[from] VocabularyError),
    /// The file's model cannot be derived symbolically.
    #[error("robot `{robot}`: symbolic model: {source}")]
    Symbolic {
        /// The robot's name.
        robot: String,
        /// Why.
        #[source]
        source: model::symbolic::SymbolicModelError,
    },
    /// The sampled truth cannot be computed.
    #[error("robot `{robot}`: {source}")]
    Truth {
        /// The robot's name.
        robot: String,
        /// Why.
        #[source]
        source: TruthError,
    },
}

/// The loaded claims of one paper about a robot file.
#[derive(Debug)]
pub struct RobotLedger {
    spec: RobotSpec,
    vocabulary: Vocabulary,
    model: SymbolicModel,
    claims: Vec<Claim>,
    auxiliary: Vec<data::Auxiliary>,
    errors: Vec<ClaimError>,
    defs: Definitions,
    truth: RobotTruth,
}

impl std::fmt::Debug for RobotTruth {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("RobotTruth")
    }
}

impl RobotLedger {
    /// Loads every `*.toml` claims file of `dir` (except `paper.toml`, which names the robot
    /// file and is read by the caller) against the vocabulary of `spec`, derives the model
    /// symbolically and samples the truth (default [`RobotSampling`]). Claims with errors
    /// are kept as [`ClaimError`]s (file, line, id); an unreadable file, invalid TOML, a bad
    /// `symbol` key or a robot whose vocabulary or model cannot be built is a
    /// [`LedgerError`].
    pub fn load(dir: &Path, spec: &RobotSpec) -> Result<RobotLedger, LedgerError> {
        RobotLedger::load_with(dir, spec, &RobotSampling::default())
    }

    /// [`RobotLedger::load`] with explicit sampling options.
    pub fn load_with(
        dir: &Path,
        spec: &RobotSpec,
        sampling: &RobotSampling,
    ) -> Result<RobotLedger, LedgerError> {
        let vocabulary = vocabulary::build(spec).map_err(RobotError::from)?;
        let loaded = data::load_dir(dir, &vocabulary.registry)?;
        RobotLedger::from_loaded(spec, vocabulary, loaded, sampling)
    }

    /// Builds a robot ledger from one claims file's text (`file` names it in messages).
    pub fn from_str(text: &str, file: &str, spec: &RobotSpec) -> Result<RobotLedger, LedgerError> {
        let vocabulary = vocabulary::build(spec).map_err(RobotError::from)?;
        let loaded = data::parse_str(text, Path::new(file), &vocabulary.registry)?;
        RobotLedger::from_loaded(spec, vocabulary, loaded, &RobotSampling::default())
    }

    fn from_loaded(
        spec: &RobotSpec,
        vocabulary: Vocabulary,
        mut loaded: data::Loaded,
        sampling: &RobotSampling,
    ) -> Result<RobotLedger, LedgerError> {
        let robot = || spec.name.clone();
        // Claims at θeq belong to the five-link paper; heel strike needs `[walking]`.
        data::refuse(&mut loaded, |c| {
            match c.at {
            At::Random => None,
            At::HeelStrike if spec.walking.is_some() => None,
            At::HeelStrike => Some(data::HEEL_STRIKE_NEEDS_WALKING.to_string()),
            At::ThetaEq => Some(
                "at = \"theta_eq\" is the five-link paper's; a robot file's claims are at \"random\" or \"heel_strike\"".into(),
            ),
        }
        });
        let model = model::symbolic::derive(spec).map_err(|source| RobotError::Symbolic {
            robot: robot(),
            source,
        })?;
        let truth =
            RobotTruth::new(spec, &vocabulary, sampling).map_err(|source| RobotError::Truth {
                robot: robot(),
                source,
            })?;
        let defs = Definitions::build(&loaded.claims, &vocabulary.registry);
        Ok(RobotLedger {
            spec: spec.clone(),
            vocabulary,
            model,
            claims: loaded.claims,
            auxiliary: loaded.auxiliary,
            errors: loaded.errors,
            defs,
            truth,
        })
    }

    /// The claims that loaded.
    pub fn claims(&self) -> &[Claim] {
        &self.claims
    }

    /// Claims that could not be loaded (file, line, id, message).
    pub fn errors(&self) -> &[ClaimError] {
        &self.errors
    }

    /// The named vectors and matrices (`[[auxiliary]]`) the claims may use.
    pub fn auxiliary(&self) -> &[data::Auxiliary] {
        &self.auxiliary
    }

    /// The vocabulary the claims were read against.
    pub fn vocabulary(&self) -> &Vocabulary {
        &self.vocabulary
    }

    /// The robot file's model, derived symbolically (the exact truths).
    pub fn model(&self) -> &SymbolicModel {
        &self.model
    }

    /// Judges every claim: exactly (normal form of printed − true) where the claim is in the
    /// exact class, by sampling always; the report has one reading (""), and no
    /// consistency or plausibility findings.
    pub fn check(&self) -> LedgerReport {
        let exact = exact::RobotExact {
            vocabulary: &self.vocabulary,
            model: &self.model,
            grouping: exact::mass_symbols(&self.spec),
        };
        let symbols =
            |at| crate::typeset::with_symbols(notation::names_at(&self.spec, at), &self.auxiliary);
        let (random, heel_strike) = (symbols(At::Random), symbols(At::HeelStrike));
        let claims = verdict::claim_results(
            &self.claims,
            &self.defs,
            &self.truth,
            &self.vocabulary.registry,
            Some(&exact),
            &|at| {
                if at == At::HeelStrike {
                    &heel_strike
                } else {
                    &random
                }
            },
        );
        LedgerReport {
            claims,
            consistency: Vec::new(),
            plausibility: Vec::new(),
            errors: self.errors.clone(),
            readings: vec![String::new()],
            tolerance: TOLERANCE,
        }
    }
}
