//! report (skeleton)

// --- report modules (figures, summary, baseline, report writers) ---
pub mod atomic;
pub mod baseline;
pub mod figures;
pub mod style;
pub mod summary;
