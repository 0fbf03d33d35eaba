//! report (skeleton)

// --- report modules (figures, summary, baseline, report writers) ---
pub mod atomic;
pub mod baseline;
pub mod document;
pub mod figures;
pub mod html;
pub mod markdown;
pub mod style;
pub mod summary;
pub mod sweep;
