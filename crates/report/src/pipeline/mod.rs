//! The verify pipeline as a function: from the folder of a paper's claims (and, for the
//! five-link paper, a case) to everything the report writers and the regression gate need —
//! the summary (claims, the tool's own checks, the sections of `summary.json`), the ledger's
//! report, the figures and the report document. Nothing is written here; the caller writes
//! [`Verified::files`] (atomically, with [`crate::atomic`]) and runs the gate
//! ([`Verified::compare_with`]).
//!
//! A derivation folder names its checker in `paper.toml` (`ledger::paper`):
//!
//! * [`five_link`] — the five-link gait of Arous & Boubaker (2014) on a case: [`compute`] runs
//!   every check and figure for a case and a loaded ledger; [`run`] loads the ledger first
//!   and assembles the document.
//!   * [`own_checks`] — its own checks (model vs AD, integrator vs published runs, closed form
//!     vs integration, work–energy balance).
//!   * [`figure_data`] — the data of each figure, gathered from the model, gait and ledger.
//!   * [`ode45_check`] — the paper's ode45 check: (14) with MATLAB's ode45 at its defaults
//!     beside the closed form and DOPRI5 at 1e-10 (`summary.json` section `ode45_check`,
//!     figures 1–2).
//! * [`robot`] — claims about a robot file's model ([`robot::run`]), its own checks
//!   ([`robot_checks`]: the general model against automatic differentiation, the impact map)
//!   and, when `paper.toml` gives a published periodic gait, that gait reproduced.
//! * [`claims`] — what both share: the ledger's report as summary rows, document lines and
//!   own checks.
//! * [`verify_paper`] — reads `paper.toml` and runs the folder's checker.

pub mod claims;
pub mod figure_data;
pub mod five_link;
pub mod ode45_check;
pub mod own_checks;
pub mod robot;
pub mod robot_checks;

use std::path::Path;

pub use five_link::{Outcome, compute, run};

use crate::baseline::{BaselineError, Comparison, Tol, Tolerances};
use crate::document::ReportInput;
use crate::figures::Figure;
use crate::summary::{CheckRow, CheckStatus, Summary, SummaryFormat};

/// Why the pipeline could not run. A failing check is not an error: it is a row of the
/// summary with status `fail`.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// The claims folder cannot be read or parsed.
    #[error("{0}")]
    Claims(#[from] ledger::LedgerError),
    /// The robot file of a robot derivation cannot be used.
    #[error("{0}")]
    RobotFile(#[from] model::robot_file::RobotFileError),
    /// The case's robot parameters are not a valid robot.
    #[error("{0}")]
    Robot(#[from] gait::CaseError),
    /// The reduction (14) or its closed form (15) failed for this case.
    #[error("{0}")]
    Gait(#[from] gait::GaitError),
}

/// How the pipeline formats what it returns.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Options {
    /// Rounding and layout of `summary.json` (and of the tables of REPORT.md and index.html,
    /// which use the rounded summary so that they are as deterministic as it is).
    pub format: SummaryFormat,
}

/// What one paper's verification produced: the summary, the ledger's report, the figures,
/// the report document and the text of `summary.json`.
pub struct Verified {
    /// The paper (from its folder's `paper.toml`).
    pub paper: ledger::paper::Paper,
    /// The machine-readable summary.
    pub summary: Summary,
    /// The ledger's full report (claims with diagnosis, consistency, plausibility).
    pub ledger: ledger::LedgerReport,
    /// The figures, in report order.
    pub figures: Vec<Figure>,
    /// Figures that could not be drawn, with the reason.
    pub figure_errors: Vec<String>,
    /// The report document (REPORT.md and index.html are rendered from it).
    pub document: ReportInput,
    /// The text of `summary.json`, as [`Options::format`] writes it.
    pub summary_json: String,
    /// The format used (the gate compares in it).
    pub format: SummaryFormat,
}

impl Verified {
    /// Every file of the report, by name relative to the report folder: `summary.json`,
    /// `REPORT.md`, `index.html`, `errata.tex` and one SVG per figure.
    pub fn files(&self) -> Vec<(String, Vec<u8>)> {
        let mut files: Vec<(String, Vec<u8>)> = vec![
            (
                "summary.json".into(),
                self.summary_json.clone().into_bytes(),
            ),
            (
                "REPORT.md".into(),
                crate::markdown::render(&self.document).into_bytes(),
            ),
            (
                "index.html".into(),
                crate::html::render(&self.document).into_bytes(),
            ),
            (
                "errata.tex".into(),
                crate::latex::errata(&self.document).into_bytes(),
            ),
        ];
        for f in &self.figures {
            files.push((f.file_name.clone(), f.svg.clone().into_bytes()));
        }
        files
    }

    /// The own checks that fail (a check's failure makes the run fail; a claim's does not).
    pub fn failed_checks(&self) -> Vec<&CheckRow> {
        self.summary
            .checks
            .iter()
            .filter(|c| c.status == CheckStatus::Fail)
            .collect()
    }

    /// The regression gate: this run's summary against the baseline file, with
    /// [`tolerances`].
    pub fn compare_with(&self, baseline: &Path) -> Result<Comparison, BaselineError> {
        crate::baseline::check_against(baseline, &self.summary, &self.format, &tolerances())
    }
}

/// What a derivation's checker may be given besides its folder.
#[derive(Clone, Copy, Debug, Default)]
pub struct Inputs<'a> {
    /// The case of a five-link gait derivation (default: the built-in case, Table 1).
    pub case: Option<&'a gait::Case>,
    /// A robot file replacing the one `paper.toml` names (robot derivations only).
    pub robot: Option<&'a Path>,
}

/// Why [`verify_paper`] refuses its inputs, or the checker's error.
#[derive(Debug, thiserror::Error)]
pub enum PaperRunError {
    /// An input that the folder's checker does not take (`what` names it).
    #[error("{what}: {message}")]
    Input {
        /// The input (`case`, `robot`).
        what: &'static str,
        /// Why it does not apply.
        message: String,
    },
    /// The checker failed.
    #[error("{0}")]
    Pipeline(#[from] Error),
}

/// Whether the checker of `paper` takes a case (`case`) and a robot file (`robot`) when
/// they are given: a robot file only for a robot paper, a case only for the five-link paper.
pub fn accepts(paper: &ledger::paper::Paper, case: bool, robot: bool) -> Result<(), PaperRunError> {
    match &paper.checker {
        ledger::paper::Checker::FiveLinkGait if robot => Err(PaperRunError::Input {
            what: "robot",
            message: format!(
                "{} is checked on a five-link case, whose robot is the case's `[robot]`; a robot file applies to derivations with checker = \"robot\"",
                paper.name
            ),
        }),
        ledger::paper::Checker::Robot { .. } if case => Err(PaperRunError::Input {
            what: "case",
            message: format!(
                "{} is checked on a robot file, not on a five-link case",
                paper.name
            ),
        }),
        _ => Ok(()),
    }
}

/// Reads the folder's `paper.toml` and runs its checker ([`verify_loaded`]).
pub fn verify_paper(
    derivations: &Path,
    inputs: &Inputs<'_>,
    opts: &Options,
) -> Result<Verified, PaperRunError> {
    let paper = ledger::paper::load(derivations).map_err(Error::from)?;
    verify_loaded(&paper, derivations, inputs, opts)
}

/// Runs the checker of `paper` (read from the folder `derivations`) after [`accepts`]:
/// [`five_link::run_loaded`] on the case, or [`robot::run`] on the robot file.
pub fn verify_loaded(
    paper: &ledger::paper::Paper,
    derivations: &Path,
    inputs: &Inputs<'_>,
    opts: &Options,
) -> Result<Verified, PaperRunError> {
    accepts(paper, inputs.case.is_some(), inputs.robot.is_some())?;
    match &paper.checker {
        ledger::paper::Checker::FiveLinkGait => {
            let default = gait::Case::default();
            let case = inputs.case.unwrap_or(&default);
            Ok(five_link::run_loaded(
                paper.clone(),
                case,
                derivations,
                opts,
            )?)
        }
        ledger::paper::Checker::Robot { robot } => {
            let file = inputs.robot.unwrap_or(robot);
            Ok(robot::run(paper, derivations, file, opts)?)
        }
    }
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
        // Walking: the map's residual, the impact's momentum and constraint errors, the two
        // ground-reaction methods' difference and the vanishing Floquet multiplier are
        // rounding or truncation level (1e-16 … 1e-9): a factor 2, or anything below 1e-9.
        .with(
            "walking.cycle.residual",
            Tol {
                rel: 1.0,
                abs: 1e-9,
            },
        )
        .with(
            "walking.cycle.momentum_error",
            Tol {
                rel: 1.0,
                abs: 1e-9,
            },
        )
        .with(
            "walking.cycle.multiplier",
            Tol {
                rel: 1e-4,
                abs: 1e-9,
            },
        )
        .with(
            "walking.cycle.walk_drift",
            Tol {
                rel: 1.0,
                abs: 1e-9,
            },
        )
        .with("walking.cycle.iterations", Tol { rel: 0.0, abs: 1.0 })
        .with(
            "walking.paper_gait.printed.momentum_error",
            Tol {
                rel: 1.0,
                abs: 1e-9,
            },
        )
        .with(
            "walking.paper_gait.hanging.momentum_error",
            Tol {
                rel: 1.0,
                abs: 1e-9,
            },
        )
        .with(
            "walking.paper_gait.printed.constraint_residual",
            Tol {
                rel: 1.0,
                abs: 1e-9,
            },
        )
        .with(
            "walking.paper_gait.hanging.constraint_residual",
            Tol {
                rel: 1.0,
                abs: 1e-9,
            },
        )
        .with(
            "walking.paper_gait.printed.reaction_method_difference",
            Tol {
                rel: 1.0,
                abs: 1e-9,
            },
        )
        .with(
            "walking.paper_gait.hanging.reaction_method_difference",
            Tol {
                rel: 1.0,
                abs: 1e-9,
            },
        )
}
