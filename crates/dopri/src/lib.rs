//! # dopri — Hairer's DOPRI5, generic, with dense output, events and an ode45 front end
//!
//! An explicit Runge–Kutta integrator of order 5(4) (Dormand & Prince 1980) that takes
//! exactly the steps of E. Hairer and G. Wanner's `dopri5.f` (Hairer, Nørsett, Wanner,
//! *Solving Ordinary Differential Equations I*, 2nd ed., Springer 1993, §II.4–II.6, and the
//! code's own documentation):
//!
//! * the Dormand–Prince tableau with FSAL (six evaluations per step after the first);
//! * the error norm `err = sqrt(1/n Σ (e_i/sk_i)²)`, `sk_i = atol_i + rtol_i·max(|y_i|, |y_new,i|)`,
//!   scalar or per-component tolerances; a step is accepted when `err ≤ 1`;
//! * PI step control with Lund stabilisation:
//!   `h_new = h / max(1/fac_max, min(1/fac_min, err^(0.2 − 0.75β) / (facold^β · safe)))`,
//!   `facold = max(err, 1e-4)` after each accepted step (initially `1e-4`), defaults
//!   `safe = 0.9`, `β = 0.04`, `fac_min = 0.2`, `fac_max = 10`; after a rejection
//!   `h_new = h / min(1/fac_min, err^(0.2−0.75β)/safe)` and the next accepted step may not grow;
//! * `HINIT` for the first step when none is given; the last step is stretched onto `tf` when
//!   `(t + 1.01 h − tf)·dir > 0`; `max_steps` (NMAX); step too small when `0.1|h| ≤ uround·|t|`;
//! * Hairer's stiffness test every `nstiff` accepted steps (reported as a warning,
//!   [`Solution::stiff_at`], or as [`Error::Stiff`], see [`Stiffness`]);
//! * statistics counted as Hairer counts them (see [`Stats`]);
//! * by default `dopri5.f`'s floating-point operations in its order, bit for bit
//!   ([`Arithmetic::Hairer`]); [`Arithmetic::Fast`] arranges the same formulas for speed
//!   (~23 % less time on small systems) at the price of rounding differences that can change the
//!   steps where rounding decides them.
//!
//! On top: Shampine's continuous extension (Hairer's `CONTD5`) for value and derivative
//! anywhere in the interval ([`Solution::eval`]), output at chosen times or refined
//! ([`Output`]), events located on the dense output ([`Event`]), an ode45-style front end
//! ([`ode45`]), a fixed-step mode for order tests, and reference problems ([`problems`]).
//!
//! The state is anything implementing [`State`]: `[f64; N]`, `nalgebra::SVector<f64, N>`
//! (no heap allocation per step), `nalgebra::DVector<f64>`, `Vec<f64>`.
#![deny(missing_docs)]

mod error;
mod events;
mod integrate;
mod ode45;
mod options;
pub mod problems;
mod solution;
mod state;
mod tableau;

pub use error::Error;
pub use events::{Direction, Event, EventHit};
pub use integrate::{integrate, integrate_with_events};
pub use ode45::{Ode45Options, ode45, ode45_with_events};
pub use options::{Arithmetic, Options, Output, Stiffness, Tolerance};
pub use solution::{Solution, Stats, StepRecord};
pub use state::State;
