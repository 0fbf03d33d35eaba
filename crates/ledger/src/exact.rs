//! Exact verdicts: a claim whose printed expression lies in the exact class is judged by the
//! normal form of printed − true, not by sampling.
//!
//! The truth is `model::symbolic::derive` on `model::spec::RobotSpec::five_link` — the paper's robot derived
//! symbolically in the paper's own symbols (`m1..m5 l1..l5 k1..k5 I1..I5 g th1..th5
//! dth1..dth5`) — for the convention of the reading. A claim is judged exactly when
//!
//! * it has no `condition`, `uses_printed`, `aliases` or `torque_from`, and its body is one
//!   expression per entry;
//! * every entry parses into the normal form (`symbolic::parse`: no exp, sqrt, division by a
//!   non-constant, ...);
//! * every symbol it uses is a symbol of the model, another input of the claims file (`alpha`,
//!   `T`, the gains, ...: an independent indeterminate, as the sampler varies each of them;
//!   not `t0`, which the sampler keeps at the case's value), or a derived quantity with an
//!   exact truth, bound to that truth (the binding rule of [`crate::eval`]), and so is the
//!   target. Derived quantities with an exact truth: `M<i><j>`, `h<i><j>`, `H_<i>`, `G<i>`,
//!   `dG<i>_dth<j>`, `D<i><j>`, `J<i><j>`, `foot_x`, `foot_y` ([`truth`]), and at θeq the
//!   constants of (14) `M1`, `H1`, `K`, `M2` and `U1eq` ([`constant_truth`]).
//!
//! A claim at `theta_eq` is judged after substituting θ = θeq = (π/2, …, π/2) and θ̇ = 0 into
//! printed − true (exactly: cos and sin of an angle plus a multiple of π/2 are exact phase
//! shifts). Everything else is judged by sampling alone ([`Sampled`] says why). The sampled
//! verdict is still computed for exact claims, as an independent check: the two must agree.

use std::sync::OnceLock;

use gait::{Projection, Reading};
use model::spec::RobotSpec;
use model::symbolic::{SymbolicModel, derive};
use model::{Convention, Params};
use symbolic::print::{self, Names, Style};
use symbolic::{Expr, Symbol, ratio};

use crate::check::Status;
use crate::data::{At, Body, Claim};
use crate::registry::{Kind, Registry};

pub mod combination;
pub mod vocabulary;

/// Where the exact truths of a claims file's derived quantities come from: the paper's
/// five-link ([`FiveLink`]) or a robot file (`crate::robot`'s exact route).
pub trait ExactTruth {
    /// The registry the claims were read against.
    fn registry(&self) -> &Registry;
    /// Whether `s` is one of the model's own symbols (a parameter, coordinate or velocity),
    /// left as it is in printed − true.
    fn own(&self, s: &Symbol) -> bool;
    /// Whether the input `name`, not one of the model's own symbols, may stand as an
    /// independent indeterminate (the sampler varies it independently of everything else).
    fn indeterminate(&self, name: &str) -> bool;
    /// The exact truth of the derived quantity `name` where a claim at `at` is evaluated.
    fn truth(&self, name: &str, at: At) -> Result<Expr, Sampled>;
    /// printed − true, from the printed entry (its derived symbols already replaced by their
    /// truths) and the truth of its target, where a claim at `at` is evaluated.
    fn difference(&self, printed: &Expr, truth: &Expr, at: At) -> Result<Expr, Sampled>;
    /// How generated corrections and differences are laid out.
    fn style(&self) -> Style;
}

/// Whether `s` is a parameter, coordinate or velocity of `model`.
pub fn is_model_symbol(model: &SymbolicModel, s: &Symbol) -> bool {
    model.parameters.iter().any(|(p, _)| p == s)
        || model.coordinates.contains(s)
        || model.velocities.contains(s)
}

/// The exact truth of the paper's five-link in one reading (`derivations/arous-boubaker-2014`).
pub struct FiveLink<'a> {
    /// The symbolic model of the reading's convention.
    pub model: &'a SymbolicModel,
    /// The reading.
    pub reading: &'a Reading,
}

impl ExactTruth for FiveLink<'_> {
    fn registry(&self) -> &Registry {
        Registry::five_link()
    }
    fn own(&self, s: &Symbol) -> bool {
        is_model_symbol(self.model, s)
    }
    fn indeterminate(&self, name: &str) -> bool {
        // An input the model does not have (α, T, the gains, ...): an independent
        // indeterminate, except t0, which the sampler never varies.
        name != "t0"
    }
    fn truth(&self, name: &str, at: At) -> Result<Expr, Sampled> {
        let no = || Sampled::NoExactTruth(name.to_string());
        if at == At::ThetaEq {
            if let Some(t) = constant_truth(self.model, name, self.reading) {
                return Ok(t);
            }
            let t = truth(self.model, name).ok_or_else(no)?;
            return at_theta_eq(self.model, &t).map_err(Sampled::NotExact);
        }
        truth(self.model, name).ok_or_else(no)
    }
    fn difference(&self, printed: &Expr, truth: &Expr, at: At) -> Result<Expr, Sampled> {
        if at == At::ThetaEq {
            let p = at_theta_eq(self.model, printed).map_err(Sampled::NotExact)?;
            return Ok(&p - truth);
        }
        Ok(printed - truth)
    }
    fn style(&self) -> Style {
        style()
    }
}

/// The symbolic models of the paper's robot, `printed` then `hanging` (derived once per
/// process; `None` if the derivation failed, which would be a bug the tests catch).
pub fn models() -> Option<&'static [SymbolicModel; 2]> {
    static MODELS: OnceLock<Option<[SymbolicModel; 2]>> = OnceLock::new();
    MODELS
        .get_or_init(|| {
            let p = derive(&RobotSpec::five_link(
                &Params::default(),
                Convention::Printed,
            ))
            .ok()?;
            let h = derive(&RobotSpec::five_link(
                &Params::default(),
                Convention::Hanging,
            ))
            .ok()?;
            Some([p, h])
        })
        .as_ref()
}

/// The model of a convention.
pub fn model(convention: Convention) -> Option<&'static SymbolicModel> {
    models().map(|m| match convention {
        Convention::Printed => &m[0],
        Convention::Hanging => &m[1],
    })
}

/// Two 1-based indices from the digits of `s` (`"14"` → (1, 4)).
fn two_indices(s: &str) -> Option<(usize, usize)> {
    let b = s.as_bytes();
    if b.len() != 2 || !b.iter().all(u8::is_ascii_digit) {
        return None;
    }
    Some((usize::from(b[0] - b'0'), usize::from(b[1] - b'0')))
}

fn one_index(s: &str) -> Option<usize> {
    (s.len() == 1).then(|| s.parse().ok()).flatten()
}

/// The point of the paper's robot whose position is h(θ) of (1) (`foot_x`, `foot_y`) and whose
/// Jacobian is J(θ) of (2) (`J<i><j>`).
const FOOT: &str = "swing ankle";

/// The exact truth of the registry quantity `name` in `model`, if it has one.
pub fn truth(model: &SymbolicModel, name: &str) -> Option<Expr> {
    let n = model.coordinates.len();
    let entry = |m: &[Vec<Expr>], (i, j): (usize, usize)| -> Option<Expr> {
        (1..=m.len())
            .contains(&i)
            .then(|| m[i - 1].get(j.checked_sub(1)?).cloned())
            .flatten()
    };
    if let Some(rest) = name.strip_prefix("dG") {
        let (i, j) = rest.split_once("_dth")?;
        return entry(&model.gravity_jacobian, (one_index(i)?, one_index(j)?));
    }
    if let Some(i) = name.strip_prefix("H_") {
        return model.coriolis.get(one_index(i)?.checked_sub(1)?).cloned();
    }
    if let Some(rest) = name.strip_prefix('M') {
        return entry(&model.mass_matrix, two_indices(rest)?);
    }
    if let Some(rest) = name.strip_prefix('D') {
        return entry(&model.torque_map, two_indices(rest)?);
    }
    if let Some(rest) = name.strip_prefix('J') {
        let foot = model.point(FOOT)?;
        return entry(&foot.jacobian, two_indices(rest)?);
    }
    if let Some(rest) = name.strip_prefix('h') {
        // h_ij = H_i(θ, e_j): the coefficient of θ̇_j² in H_i.
        let (i, j) = two_indices(rest)?;
        let mut h = model.coriolis.get(i.checked_sub(1)?)?.clone();
        for (k, v) in model.velocities.iter().enumerate().take(n) {
            let value = Expr::int(i64::from(k + 1 == j));
            h = h.substitute(v, &value).ok()?;
        }
        return Some(h);
    }
    if let Some(i) = name.strip_prefix('G') {
        return model.gravity.get(one_index(i)?.checked_sub(1)?).cloned();
    }
    match name {
        "foot_x" => model.point(FOOT).map(|p| p.position[0].clone()),
        "foot_y" => model.point(FOOT).map(|p| p.position[1].clone()),
        _ => None,
    }
}

/// θeq = (π/2, …, π/2), the equilibrium of (4) printed below (14) (`gait::theta_eq`).
fn half_pi() -> Expr {
    Expr::pi().scale(&ratio(1, 2))
}

/// `e` at θ = θeq, θ̇ = 0.
pub fn at_theta_eq(model: &SymbolicModel, e: &Expr) -> Result<Expr, symbolic::Error> {
    let mut out = e.clone();
    for q in &model.coordinates {
        out = out.substitute(q, &half_pi())?;
    }
    for v in &model.velocities {
        out = out.substitute(v, &Expr::zero())?;
    }
    Ok(out)
}

/// The exact truth of a constant of the reduced model (14) at θeq under `reading`, as
/// `gait::reduce` computes it numerically (see its module docs): with M = M(θeq),
/// P = ∂G/∂θ(θeq), the weights w = (1, …, 1) of projection `rows`, a = (1, 1, 0, 1, 1) and
/// d0 = (0, 0, π/2, α, s/2) of the assumptions (6)–(9),
/// M1 = wᵀ M a, H1 = wᵀ P a, K = wᵀ (P (d0 − θeq) + G(θeq)), M2 = wᵀ M e5; and U1eq, the
/// first entry of D⁻¹ G(θeq), which is 0 when G(θeq) is exactly 0. `None` for other names,
/// for projection `ankle` (its weights D⁻ᵀ e1 are not derived exactly here) and for a model
/// that is not five-link.
pub fn constant_truth(model: &SymbolicModel, name: &str, reading: &Reading) -> Option<Expr> {
    if model.coordinates.len() != 5 || reading.projection != Projection::Rows {
        return None;
    }
    let eq = |e: &Expr| at_theta_eq(model, e).ok();
    let g: Vec<Expr> = model.gravity.iter().map(eq).collect::<Option<_>>()?;
    if name == "U1eq" {
        return g.iter().all(Expr::is_zero).then(Expr::zero);
    }
    let s = if reading.swing_sign > 0.0 { 1 } else { -1 };
    let a = [1, 1, 0, 1, 1].map(Expr::int);
    let d0 = [
        Expr::zero(),
        Expr::zero(),
        half_pi(),
        Expr::var("alpha"),
        Expr::constant(ratio(s, 2)),
    ];
    let weighted = |m: &[Vec<Expr>], v: &[Expr]| -> Option<Expr> {
        let mut sum = Expr::zero();
        for row in m {
            for (mij, vj) in row.iter().zip(v) {
                sum = &sum + &(&eq(mij)? * vj);
            }
        }
        Some(sum)
    };
    match name {
        "M1" => weighted(&model.mass_matrix, &a),
        "H1" => weighted(&model.gravity_jacobian, &a),
        "M2" => {
            let e5: Vec<Expr> = (0..5).map(|j| Expr::int(i64::from(j == 4))).collect();
            weighted(&model.mass_matrix, &e5)
        }
        "K" => {
            let offset: Vec<Expr> = d0.iter().map(|d| d - &half_pi()).collect();
            let gsum = g.iter().fold(Expr::zero(), |acc, gi| &acc + gi);
            Some(&weighted(&model.gravity_jacobian, &offset)? + &gsum)
        }
        _ => None,
    }
}

/// Why a claim is judged by sampling only.
#[derive(Clone, Debug, PartialEq)]
pub enum Sampled {
    /// Its form is not one the exact judge takes (matrix form, a condition, printed
    /// bindings, aliases, a closed-loop target).
    Form(&'static str),
    /// An entry is outside the exact class (exp, sqrt, a division by a non-constant, ...).
    NotExact(symbolic::Error),
    /// A symbol (or the target) has no exact truth (t, T, α, θd, M1, ...).
    NoExactTruth(String),
}

/// The exact verdict on one body of a claim.
#[derive(Clone, Debug, PartialEq)]
pub struct ExactVerdict {
    /// Holds iff every entry of printed − true is exactly zero.
    pub status: Status,
    /// printed − true, per target entry (row-major), in normal form.
    pub difference: Vec<Expr>,
    /// The true value of every target entry, in normal form (the generated correction).
    pub truth: Vec<Expr>,
}

/// The names of the target's entries, row-major.
fn entry_names<'r>(claim: &Claim, reg: &'r Registry) -> Vec<&'r str> {
    claim.target.entries.iter().map(|&q| reg.name(q)).collect()
}

/// One entry `text` (exmex) of a claim at `at` in the normal form, every derived symbol
/// replaced by its exact truth (the binding rule of [`crate::eval`]); inputs the model does
/// not have stay indeterminates where `exact` allows it. printed − true is then
/// `exact.difference` of this and the target's truth.
pub fn bind(text: &str, at: At, exact: &dyn ExactTruth) -> Result<Expr, Sampled> {
    let reg = exact.registry();
    let mut printed = symbolic::parse(text).map_err(Sampled::NotExact)?;
    for s in printed.symbols() {
        if s.is_pi() || exact.own(&s) {
            continue;
        }
        let q = reg
            .quantity(s.name())
            .ok_or_else(|| Sampled::NoExactTruth(s.name().to_string()))?;
        if reg.kind(q) == Kind::Input {
            if !exact.indeterminate(s.name()) {
                return Err(Sampled::NoExactTruth(s.name().to_string()));
            }
            continue;
        }
        printed = printed
            .substitute(&s, &exact.truth(s.name(), at)?)
            .map_err(Sampled::NotExact)?;
    }
    Ok(printed)
}

/// Judges `body` of `claim` exactly against `model` (the five-link model of `reading`'s
/// convention) under `reading`: [`judge_with`] and [`FiveLink`].
pub fn judge(
    claim: &Claim,
    body: &Body,
    model: &SymbolicModel,
    reading: &Reading,
) -> Result<ExactVerdict, Sampled> {
    judge_with(claim, body, &FiveLink { model, reading })
}

/// Judges `body` of `claim` exactly against the truths of `exact` (see the module docs for
/// which claims are in the exact class).
pub fn judge_with(
    claim: &Claim,
    body: &Body,
    exact: &dyn ExactTruth,
) -> Result<ExactVerdict, Sampled> {
    if claim.condition.is_some() {
        return Err(Sampled::Form("has a condition"));
    }
    if !claim.uses_printed.is_empty() {
        return Err(Sampled::Form("binds printed claims"));
    }
    if !claim.aliases.is_empty() {
        return Err(Sampled::Form("has aliases"));
    }
    if claim.torque_from.is_some() {
        return Err(Sampled::Form("closed-loop target"));
    }
    let Body::Entries(entries) = body else {
        return Err(Sampled::Form("matrix form"));
    };
    let reg = exact.registry();
    let names = entry_names(claim, reg);
    if entries.len() != names.len() {
        return Err(Sampled::Form("entries do not match the target"));
    }
    let at = claim.at;
    let mut difference = Vec::with_capacity(entries.len());
    let mut truths = Vec::with_capacity(entries.len());
    for (e, target) in entries.iter().zip(&names) {
        let printed = bind(&e.text, at, exact)?;
        let t = exact.truth(target, at)?;
        difference.push(exact.difference(&printed, &t, at)?);
        truths.push(t);
    }
    let status = if difference.iter().all(Expr::is_zero) {
        Status::Holds
    } else {
        Status::Fails
    };
    Ok(ExactVerdict {
        status,
        difference,
        truth: truths,
    })
}

/// The paper's layout: coefficients grouped by mass first (`m4 l1 (l4 − k4) + m5 l1 l4`).
pub fn style() -> Style {
    Style {
        grouping: (1..=5).map(|i| Symbol::new(&format!("m{i}"))).collect(),
    }
}

/// The paper's glyphs: `th1` → θ1, `dth1` → θ̇1.
pub fn names() -> Names {
    Names::default()
        .glyph("th", "θ", "\\theta")
        .velocity_prefix("d")
}

/// Each entry in the paper's style as exmex text.
pub fn entries(entries: &[Expr]) -> Vec<String> {
    entries_in(entries, &style())
}

/// Each entry laid out in `style`, as exmex text.
pub fn entries_in(entries: &[Expr], style: &Style) -> Vec<String> {
    entries
        .iter()
        .map(|e| print::exmex(&print::layout(e, style)))
        .collect()
}

/// Entries in the paper's style as exmex text, joined as the claims' texts are (entries by
/// "; " for a vector, rows by " | " for a matrix).
pub fn joined(claim: &Claim, entries: &[Expr]) -> String {
    joined_in(claim, entries, &style())
}

/// [`joined`] in `style`.
pub fn joined_in(claim: &Claim, entries: &[Expr], style: &Style) -> String {
    join(claim, &entries_in(entries, style))
}

/// Entries already written as exmex text, joined as [`joined`] joins them.
pub fn join(claim: &Claim, text: &[String]) -> String {
    let (rows, cols) = claim.target.shape;
    if rows * cols == 1 {
        return text.join("");
    }
    if rows == 1 || cols == 1 {
        return text.join("; ");
    }
    text.chunks(cols)
        .map(|r| r.join("; "))
        .collect::<Vec<_>>()
        .join(" | ")
}

/// The non-zero entries of printed − true in the paper's style (exmex text), each named by
/// its target entry for a vector or matrix: `D44: 2; D45: -2`.
pub fn difference_text(claim: &Claim, difference: &[Expr]) -> String {
    difference_text_in(claim, difference, &style(), Registry::five_link())
}

/// [`difference_text`] in `style`, the entries named from `reg`.
pub fn difference_text_in(
    claim: &Claim,
    difference: &[Expr],
    style: &Style,
    reg: &Registry,
) -> String {
    if difference.len() == 1 {
        return print::exmex(&print::layout(&difference[0], style));
    }
    entry_names(claim, reg)
        .iter()
        .zip(difference)
        .filter(|(_, d)| !d.is_zero())
        .map(|(n, d)| format!("{n}: {}", print::exmex(&print::layout(d, style))))
        .collect::<Vec<_>>()
        .join("; ")
}
