//! gait (skeleton)
