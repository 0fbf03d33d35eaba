#![doc = include_str!("../README.md")]
//!
//! # Where to start
//!
//! [`integrate`] and [`integrate_with_events`] with [`Options`] (Hairer's parameters and
//! [`Arithmetic`]); [`dop853_with_events`] with [`Options::dop853`] (Hairer's DOP853, order 8,
//! for tight tolerances); [`ode45`] with [`Ode45Options`] (MATLAB's names); the result is a
//! [`Solution`] ([`Stats`], dense output [`Solution::eval`], [`StepRecord`]s, events as
//! [`EventHit`]); [`Error`] says why a run stopped; [`problems`] holds reference problems
//! with known solutions.
#![deny(missing_docs)]

mod attempt;
mod control;
mod dense;
mod dop853;
mod error;
mod events;
mod hinit;
mod integrate;
mod kernels;
mod matlab;
mod ode45;
mod options;
pub mod problems;
mod recorder;
mod solution;
mod stages;
mod state;
mod step_log;
mod stiffness;
mod tableau;
mod tableau853;
mod tol;

pub use dop853::dop853_with_events;
pub use error::Error;
pub use events::{Direction, Event, EventHit};
pub use integrate::{integrate, integrate_with_events};
pub use ode45::{Controller, Ode45Options, ode45, ode45_with_events};
pub use options::{Arithmetic, Options, Output, Stiffness, Tolerance};
pub use solution::{Ode45Stats, Solution, Stats, StepRecord};
pub use state::State;
