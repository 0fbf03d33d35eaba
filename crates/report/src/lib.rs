#![doc = include_str!("../README.md")]
//!
//! report: everything `fivelink verify` computes and writes, as a library.
//!
//! * [`pipeline`] — the verify pipeline as a function: a derivation folder (and, for the
//!   five-link paper, a case) in; the summary, the own checks, the figures and the report
//!   document out.
//! * [`index`] — the reports folder's index (index.html, README.md), one row per paper.
//! * [`figures`] with the shared [`style`] — one function per figure (SVG, plotters).
//! * [`summary`] — the deterministic `summary.json`; [`baseline`] — the regression gate.
//! * [`document`], [`markdown`], [`html`] — REPORT.md and the self-contained index.html;
//!   [`latex`] — errata.tex, the errata as a LaTeX table.
//! * [`reduced`] — the reduction (14)–(15) with its ODE check, as `fivelink reduce` prints it.
//! * [`junit`] — the run as JUnit XML for CI (own checks fail, claims are findings).
//! * [`atomic`] — atomic file writes; [`sweep`] — the parameter study's outputs (CSV, JSON, figure).
//! * [`walking`] — the walking sections: the five-link paper's gait through the impact, and a
//!   robot derivation's periodic gait with its figures.

pub mod atomic;
pub mod baseline;
pub mod document;
pub mod figures;
pub mod html;
pub mod index;
pub mod junit;
pub mod latex;
pub mod markdown;
pub mod pipeline;
pub mod reduced;
pub mod style;
pub mod summary;
pub mod sweep;
pub mod walking;
