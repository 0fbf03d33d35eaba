//! The exact route for a robot file's claims: truths from `model::symbolic::derive` of the
//! file, compared in normal form after [`SymbolicModel::expand`] of both sides (a derived
//! parameter such as `l = "a + b"` is replaced by its definition on both sides, so a paper
//! that writes `a + b` where the model has `l` is judged equal).
//!
//! Exact truths: `M`, `C`, `H`, `G`, `dG_dq`, `D`, `T`, `V`, every point and its Jacobian.
//! The state after heel strike (`q_plus`, `dq_plus`) is a rational function of the state (an
//! inverse of the impact's inertia matrix), outside the normal form: those claims are
//! sampled, as are claims at `heel_strike` (the configuration is a solution of an equation
//! the normal form does not carry).

use model::spec::RobotSpec;
use model::symbolic::SymbolicModel;
use symbolic::print::Style;
use symbolic::{Expr, Symbol};

use super::vocabulary::{Quantity, Vocabulary};
use crate::data::At;
use crate::exact::{ExactTruth, Sampled};
use crate::registry::Registry;

/// A robot file's exact truths.
pub struct RobotExact<'a> {
    /// The vocabulary the claims were read against.
    pub vocabulary: &'a Vocabulary,
    /// The file's model, derived symbolically.
    pub model: &'a SymbolicModel,
    /// Layout of generated corrections: coefficients grouped by these symbols (the masses).
    pub grouping: Vec<Symbol>,
}

/// The symbols the spec's masses are written as (`m`, `mH`), in file order: generated
/// corrections group their coefficients by mass, as papers print them.
pub fn mass_symbols(spec: &RobotSpec) -> Vec<Symbol> {
    let mut out: Vec<Symbol> = Vec::new();
    let written = spec
        .links
        .iter()
        .map(|l| &l.mass.expr)
        .chain(spec.point_masses.iter().map(|m| &m.mass.expr));
    for e in written {
        if spec.parameters.iter().any(|p| p.name == e.trim()) {
            let s = Symbol::new(e.trim());
            if !out.contains(&s) {
                out.push(s);
            }
        }
    }
    out
}

impl RobotExact<'_> {
    fn entry(&self, q: Quantity) -> Option<Expr> {
        let m = self.model;
        let at = |rows: &[Vec<Expr>], i: usize, j: usize| rows.get(i)?.get(j).cloned();
        match q {
            Quantity::Mass(i, j) => at(&m.mass_matrix, i, j),
            Quantity::Coriolis(i, j) => at(&m.coriolis_matrix, i, j),
            Quantity::Bias(i) => m.coriolis.get(i).cloned(),
            Quantity::Gravity(i) => m.gravity.get(i).cloned(),
            Quantity::GravityJacobian(i, j) => at(&m.gravity_jacobian, i, j),
            Quantity::Torque(i, j) => at(&m.torque_map, i, j),
            Quantity::Kinetic => Some(m.kinetic.clone()),
            Quantity::Potential => Some(m.potential.clone()),
            Quantity::Point(p, r) => m.points.get(p).map(|p| p.position[r].clone()),
            Quantity::Jacobian(p, r, c) => m.points.get(p)?.jacobian[r].get(c).cloned(),
            _ => None,
        }
    }
}

impl ExactTruth for RobotExact<'_> {
    fn registry(&self) -> &Registry {
        &self.vocabulary.registry
    }
    fn own(&self, s: &Symbol) -> bool {
        crate::exact::is_model_symbol(self.model, s)
    }
    fn indeterminate(&self, _name: &str) -> bool {
        // The only inputs that are not the model's own symbols are the accelerations, which
        // the sampler draws independently.
        true
    }
    fn truth(&self, name: &str, at: At) -> Result<Expr, Sampled> {
        if at != At::Random {
            return Err(Sampled::Form("evaluated at a heel-strike configuration"));
        }
        let reg = &self.vocabulary.registry;
        reg.quantity(name)
            .and_then(|k| self.vocabulary.quantities.get(k).copied())
            .and_then(|q| self.entry(q))
            .ok_or_else(|| Sampled::NoExactTruth(name.to_string()))
    }
    fn difference(&self, printed: &Expr, truth: &Expr, _at: At) -> Result<Expr, Sampled> {
        let p = self.model.expand(printed).map_err(Sampled::NotExact)?;
        let t = self.model.expand(truth).map_err(Sampled::NotExact)?;
        Ok(&p - &t)
    }
    fn style(&self) -> Style {
        Style {
            grouping: self.grouping.clone(),
        }
    }
}
