//! A parser from the exmex syntax (the ledger's and the robot files') straight into the
//! normal form.
//!
//! exmex itself evaluates and differentiates, but it keeps no tree one could walk and knows
//! no exact arithmetic, so this small precedence-climbing parser is written here (its tokens
//! and operator priorities are shared with [`crate::typeset`] in `token.rs`). It follows
//! exmex's grammar where the two meet: binary `+ - * / ^` with exmex's priorities
//! (`^` > `/` > `*` > `-` > `+`, equal priorities from the left), prefix operators (`-`, `+`,
//! functions) binding tighter than any binary operator (so `-x^2` is (−x)², as in exmex),
//! decimal numbers (also `.5` and, beyond exmex, `1e-3`), identifiers
//! `[A-Za-zα-ωΑ-Ω_][A-Za-zα-ωΑ-Ω_0-9]*` or `{any text}`, and the constants `pi`/`PI`/`π`,
//! `TAU`/`τ`. Decimals become exact rationals: `3.255` is 651/200.
//!
//! What is outside the class is a typed [`Error::NotExact`]: exmex's other functions (`exp`,
//! `sqrt`, `tan`, ...), the constant e, division by a non-constant, non-integer or negative
//! powers of non-constants, powers above [`MAX_POWER`], sin/cos of anything but an integer
//! combination of symbols plus a multiple of π/2.

use num_traits::{Signed, ToPrimitive, Zero};

use crate::error::Error;
use crate::expr::Expr;
use crate::token::{Cursor, Grammar, Tok, expr, read, syntax};

/// The largest exponent `^` accepts (a bound, so that no input can make the parser run for
/// ever: x^64 of a three-term sum is already ~2000 terms).
pub const MAX_POWER: u32 = 64;

/// exmex's unary functions other than sin and cos: well formed, but not in the exact class.
const OTHER_FUNCTIONS: [&str; 25] = [
    "abs", "signum", "tan", "asin", "acos", "atan", "sinh", "cosh", "tanh", "asinh", "acosh",
    "atanh", "floor", "round", "ceil", "trunc", "fract", "exp", "sqrt", "cbrt", "ln", "log2",
    "log10", "log", "atan2",
];

/// Parses `text` into the normal form.
///
/// ```
/// use symbolic::{parse, Expr};
/// let a = parse("(m4*l1*(l4 - k4) + m5*l1*l4)*cos(th1 + th4)")?;
/// let b = parse("m4*l1*l4*cos(th4 + th1) - m4*l1*k4*cos(-th1 - th4) + m5*l1*l4*cos(th1 + th4)")?;
/// assert_eq!(a, b);
/// assert_eq!(parse("sin(x)^2 + cos(x)^2")?, Expr::one());
/// assert!(matches!(parse("sqrt(x)"), Err(symbolic::Error::NotExact(_))));
/// # Ok::<(), symbolic::Error>(())
/// ```
pub fn parse(text: &str) -> Result<Expr, Error> {
    read(NormalForm, text)
}

/// The normal form's grammar: each operand and operator evaluated as it is read.
struct NormalForm;

impl Grammar for NormalForm {
    type Node = Expr;

    fn binary(&mut self, op: char, lhs: Expr, rhs: Expr) -> Result<Expr, Error> {
        Ok(match op {
            '+' => &lhs + &rhs,
            '-' => &lhs - &rhs,
            '*' => &lhs * &rhs,
            '/' => lhs.div(&rhs)?,
            _ => power(&lhs, &rhs)?,
        })
    }

    /// Prefix operators and functions, then an operand.
    fn unary(&mut self, c: &mut Cursor) -> Result<Expr, Error> {
        let at = c.at();
        match c.peek().cloned() {
            Some(Tok::Op('-')) => {
                c.pos += 1;
                Ok(-self.unary(c)?)
            }
            Some(Tok::Op('+')) => {
                c.pos += 1;
                self.unary(c)
            }
            Some(Tok::Ident(name)) if name == "sin" || name == "cos" => {
                c.pos += 1;
                let arg = self.unary(c)?;
                if name == "sin" {
                    Expr::sin_of(&arg)
                } else {
                    Expr::cos_of(&arg)
                }
            }
            Some(Tok::Ident(name)) if OTHER_FUNCTIONS.contains(&name.as_str()) => {
                c.pos += 1;
                // Parse the operand anyway, so that a syntax error is still reported as one.
                self.unary(c)?;
                Err(Error::NotExact(format!("the function `{name}`")))
            }
            Some(Tok::Ident(name)) => {
                c.pos += 1;
                match name.as_str() {
                    "pi" | "PI" | "π" => Ok(Expr::pi()),
                    "TAU" | "τ" => Ok(Expr::pi().scale(&crate::expr::rat(2))),
                    "E" | "e" => Err(Error::NotExact("the constant e".to_string())),
                    "min" | "max" => Err(Error::NotExact(format!("the function `{name}`"))),
                    _ => Ok(Expr::var(&name)),
                }
            }
            Some(Tok::Num(value)) => {
                c.pos += 1;
                Ok(Expr::constant(value))
            }
            Some(Tok::Open) => {
                c.pos += 1;
                let e = expr(self, c, 0)?;
                c.expect(Tok::Close, "`)`")?;
                Ok(e)
            }
            Some(Tok::Close) => Err(syntax(at, "unexpected `)`")),
            Some(Tok::Punct(c)) => Err(syntax(at, &format!("unexpected `{c}`"))),
            Some(Tok::Op(op)) => Err(syntax(at, &format!("`{op}` needs a left operand"))),
            None => Err(syntax(at, "unexpected end of the expression")),
        }
    }
}

/// base^exponent for an integer constant exponent.
fn power(base: &Expr, exponent: &Expr) -> Result<Expr, Error> {
    let n = exponent
        .as_constant()
        .filter(|n| n.is_integer())
        .ok_or_else(|| {
            Error::NotExact(format!(
                "the power {} (only integer constants are)",
                crate::print::to_exmex(exponent)
            ))
        })?;
    let n = n.to_integer();
    let magnitude = n
        .abs()
        .to_u32()
        .filter(|m| *m <= MAX_POWER)
        .ok_or_else(|| Error::NotExact(format!("a power above {MAX_POWER}")))?;
    if !n.is_negative() {
        return Ok(base.pow(magnitude));
    }
    match base.as_constant() {
        Some(c) if c.is_zero() => Err(Error::DivisionByZero),
        Some(c) => Ok(Expr::constant(c.recip()).pow(magnitude)),
        None => Err(Error::NotExact(format!(
            "a negative power of the non-constant {}",
            crate::print::to_exmex(base)
        ))),
    }
}
