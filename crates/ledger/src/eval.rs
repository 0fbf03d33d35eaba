//! Evaluating a claim under a binding: which derived symbols take their true value and which
//! take the value of their printed claim.
//!
//! **Binding rule.** Every derived symbol a claim uses is bound to the TRUE value (from the
//! model and gait crates, under the reading being checked), except the symbols in the
//! claim's `uses_printed`, which are bound to their printed claims — recursively, with the
//! same set, so that e.g. (15) sees its printed C1, which sees its printed C2. In the
//! *printed chain* every derived symbol that has a printed claim is bound to it; ∂G_i/∂θ_j
//! is then the symbolic derivative (exmex) of the printed G_i.

use std::collections::HashMap;

use crate::data::{Body, Claim};
use crate::expr::{Expr, ExprError};
use crate::registry::{Kind, Registry};

/// Deepest chain of printed definitions followed before giving up (a cycle yields NaN).
const MAX_DEPTH: usize = 32;

/// The printed definition of every derived quantity that has one.
#[derive(Clone, Debug, Default)]
pub struct Definitions {
    defs: HashMap<usize, Expr>,
}

impl Definitions {
    /// Collects the definitions from scalar/entry claims, and ∂G_i/∂q_j from the printed G_i
    /// (the quantities of `reg`, the registry the claims were read against).
    pub fn build(claims: &[Claim], reg: &Registry) -> Definitions {
        let mut defs = HashMap::new();
        for c in claims {
            if let Body::Entries(es) = &c.printed {
                for (q, e) in c.target.entries.iter().zip(es) {
                    if reg.kind(*q) == Kind::Derived {
                        defs.entry(*q).or_insert_with(|| e.clone());
                    }
                }
            }
        }
        if let Some((gf, dgf)) = reg.gravity_families() {
            for i in 0..gf.len() {
                let Some(g) = defs.get(&(gf.offset + i)).cloned() else {
                    continue;
                };
                for (j, &th) in reg.coordinates().iter().enumerate().take(dgf.cols) {
                    let dq = dgf.at(i, j);
                    let d = match g.partial(th) {
                        Ok(Some(d)) => d,
                        Ok(None) => match Expr::parse("0", &HashMap::new(), reg) {
                            Ok(z) => z,
                            Err(_) => continue,
                        },
                        Err(_) => continue,
                    };
                    defs.entry(dq).or_insert(d);
                }
            }
        }
        Definitions { defs }
    }

    /// The printed definition of quantity `q`, if any.
    pub fn get(&self, q: usize) -> Option<&Expr> {
        self.defs.get(&q)
    }

    /// Whether `q` has a printed definition.
    pub fn has(&self, q: usize) -> bool {
        self.defs.contains_key(&q)
    }
}

/// Which quantities are bound to their printed claims.
#[derive(Clone, Copy, Debug)]
pub enum Printed<'a> {
    /// Exactly these (a claim's `uses_printed`).
    Only(&'a [usize]),
    /// Every derived quantity with a printed definition (the printed chain).
    All,
}

impl Printed<'_> {
    fn contains(&self, q: usize) -> bool {
        match self {
            Printed::Only(v) => v.contains(&q),
            Printed::All => true,
        }
    }
}

/// Evaluates quantities of one truth table under a binding.
pub struct Binder<'a> {
    /// Printed definitions.
    pub defs: &'a Definitions,
    /// Which quantities take their printed value.
    pub printed: Printed<'a>,
    /// The truth table (every quantity's true value at this point).
    pub env: &'a [f64],
}

impl Binder<'_> {
    /// The value of quantity `q` under this binding.
    pub fn value(&self, q: usize) -> f64 {
        self.value_at(q, 0)
    }

    fn value_at(&self, q: usize, depth: usize) -> f64 {
        if depth > MAX_DEPTH {
            return f64::NAN;
        }
        if self.printed.contains(q)
            && let Some(e) = self.defs.get(q)
        {
            return e.eval_with(|v| self.value_at(v, depth + 1));
        }
        self.env[q]
    }

    /// Evaluates a scalar expression.
    pub fn expr(&self, e: &Expr) -> f64 {
        e.eval_with(|v| self.value(v))
    }

    /// Evaluates a body to its entries, row-major.
    pub fn body(&self, b: &Body) -> Result<Vec<f64>, ExprError> {
        match b {
            Body::Entries(es) => Ok(es.iter().map(|e| self.expr(e)).collect()),
            Body::Matrix(m) => {
                let v = m.eval_with(&mut |q| self.value(q))?;
                let mut out = Vec::with_capacity(v.len());
                for r in 0..v.nrows() {
                    for c in 0..v.ncols() {
                        out.push(v[(r, c)]);
                    }
                }
                Ok(out)
            }
        }
    }
}
