#![doc = include_str!("../README.md")]

mod error;
mod expr;
mod monomial;
mod parse;
pub mod print;
mod symbol;
mod token;
mod trig;
pub mod typeset;

pub use error::Error;
pub use expr::{Expr, Rational, Term, rat, ratio};
pub use monomial::Monomial;
pub use parse::{MAX_POWER, parse};
pub use symbol::{PI, Symbol};
pub use trig::{Angle, Trig};
