//! dopri (skeleton)
