#![doc = include_str!("../README.md")]

pub mod cycle;
pub mod dynamics;
mod error;
pub mod fixed;
pub mod ground;
pub mod impact;
pub mod robot;
pub mod step;
pub mod swap;

pub use cycle::{Cycle, CycleOptions, Multiplier, find_cycle, map_jacobian};
pub use dynamics::{Dynamics, Extended};
pub use error::Error;
pub use fixed::{FixedRobotDynamics, Phase, fixed_walker};
pub use ground::Ground;
pub use impact::{Impact, impact};
pub use robot::{RobotDynamics, walker};
pub use step::{DEFAULT_TOLERANCE, Integrator, Step, StepChecks, StepOptions, Walk, Walker};
pub use swap::Swap;
