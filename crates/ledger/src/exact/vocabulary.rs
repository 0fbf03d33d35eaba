//! Generated corrections in the printed claim's own vocabulary.
//!
//! A claim such as M1 of (14) is printed in terms of other derived quantities
//! (`(M11 + M22 + M44 + M55 + M23) + 2*(M12 + M14 + M15 + M25 + M45)`, the M_ij at θeq).
//! Its true value, a polynomial in the parameters, is correct but is not how the paper
//! writes it. When every entry of the printed claim is a linear combination of derived
//! quantities — Σ c · (monomial in the inputs) · (derived quantity), c rational, such as
//! `2*M12` or `dG1_dth1*th1` or `alpha*dG4_dth4` — the correction is generated in the same
//! vocabulary:
//!
//! * the *atoms* are every product of a multiplier (each monomial the printed entry multiplies
//!   a derived quantity by, and 1) with every entry of the families of the derived quantities
//!   it uses (all of `M`, all of `dG_dth`, ...), except the claim's own target, each with its
//!   exact truth where the claim is evaluated ([`super::ExactTruth::truth`]), all compared in
//!   the form the judge compares them in (`ExactTruth::difference`: at θeq for the five-link's
//!   constants, the multiplier too; expanded for a robot file's derived parameters);
//! * rational coefficients are found with Σ c_k · truth(atom_k) = truth(target) exactly in the
//!   normal form, as close to the printed coefficients as [`super::combination::closest`]
//!   finds: it changes one coefficient for each independent direction that is wrong, an
//!   existing term before a new one, a new term on the atom listed first (atoms are listed
//!   in the order the printed text names them, then by registry order: M13 before M31);
//! * the result is checked by judging it again exactly ([`super::bind`]) and written like
//!   the printed claim: the terms grouped by coefficient in the order the printed text has
//!   them (`a + b + 2*(c + d)`), each group's new terms after its printed ones.
//!
//! Otherwise (a printed entry with no derived quantity, a product of two of them, a
//! trigonometric factor, no combination that reaches the truth) the correction stays the
//! true polynomial in the paper's layout ([`super::entries_in`]).

use std::collections::{BTreeMap, BTreeSet};

use num_traits::{One, Signed, Zero};
use symbolic::print::{self, Names, Style};
use symbolic::typeset::{Syntax, parse_syntax};
use symbolic::{Expr, Monomial, Rational, Symbol, Trig};

use super::{ExactTruth, ExactVerdict, combination};
use crate::data::{Body, Claim};
use crate::registry::{Kind, Registry};
use crate::typeset::{self, Math};

/// A generated correction, entry by entry (row-major).
#[derive(Clone, Debug, PartialEq)]
pub struct Generated {
    /// Each entry as exmex text.
    pub entries: Vec<String>,
    /// Whether the entries are written in the printed claim's vocabulary (derived
    /// quantities, grouped as printed) rather than as the true polynomial.
    pub vocabulary: bool,
}

impl Generated {
    /// The entries typeset with the symbols printed by `names`: as written for the printed
    /// vocabulary, else laid out again from their normal form in `style`
    /// ([`typeset::generated_in`]).
    pub fn math(&self, shape: (usize, usize), names: &Names, style: &Style) -> Option<Math> {
        if self.vocabulary {
            let texts: Vec<&str> = self.entries.iter().map(String::as_str).collect();
            typeset::written_in(&texts, shape, names).ok()
        } else {
            typeset::generated_in(&self.entries, shape, names, style).ok()
        }
    }
}

/// The correction of a failing exact `verdict` on `claim`'s printed body: in the printed
/// vocabulary where every entry allows it, else the true polynomial (module docs).
pub fn generate(claim: &Claim, exact: &dyn ExactTruth, verdict: &ExactVerdict) -> Generated {
    let written = match &claim.printed {
        Body::Entries(es) if es.len() == verdict.truth.len() => es
            .iter()
            .zip(&verdict.truth)
            .zip(&claim.target.entries)
            .map(|((e, truth), &target)| entry(claim, &e.text, target, truth, exact))
            .collect::<Option<Vec<_>>>(),
        _ => None,
    };
    match written {
        Some(entries) => Generated {
            entries,
            vocabulary: true,
        },
        None => Generated {
            entries: super::entries_in(&verdict.truth, &exact.style()),
            vocabulary: false,
        },
    }
}

/// A multiplier times a derived quantity.
#[derive(Clone, Debug)]
struct Atom {
    /// Registry index of the derived quantity.
    quantity: usize,
    multiplier: Monomial,
    /// Its coefficient in the printed entry (0 if the entry does not use it).
    printed: Rational,
    /// The position of the printed term that names it, if one does.
    ordinal: Option<usize>,
    /// Whether that term writes the quantity before its multiplier (`dG1_dth1*th1`).
    name_first: bool,
}

impl Atom {
    fn text(&self, reg: &Registry) -> String {
        let name = reg.name(self.quantity);
        if self.multiplier.is_one() {
            return name.to_string();
        }
        let m = print::to_exmex(&Expr::term(
            Rational::one(),
            self.multiplier.clone(),
            Trig::One,
        ));
        if self.name_first {
            format!("{name}*{m}")
        } else {
            format!("{m}*{name}")
        }
    }

    /// The order of listing: printed terms as printed, then by registry index and multiplier.
    fn key(&self) -> (usize, usize, &Monomial) {
        (
            self.ordinal.unwrap_or(usize::MAX),
            self.quantity,
            &self.multiplier,
        )
    }
}

/// The printed entry as Σ c · multiplier · derived quantity, keyed by (quantity,
/// multiplier); `None` if it is not of that form or names no derived quantity.
fn linear_form(expr: &Expr, reg: &Registry) -> Option<BTreeMap<(usize, Monomial), Rational>> {
    let mut out = BTreeMap::new();
    for (term, c) in expr.terms() {
        if term.trig != Trig::One {
            return None;
        }
        let derived: Vec<(usize, &Symbol, u32)> = term
            .monomial
            .powers()
            .iter()
            .filter_map(|(s, e)| {
                let q = reg.quantity(s.name())?;
                (reg.kind(q) == Kind::Derived).then_some((q, s, *e))
            })
            .collect();
        let [(q, s, 1)] = derived[..] else {
            return None;
        };
        let multiplier = term.monomial.divide_by_power(s, 1)?;
        out.insert((q, multiplier), c.clone());
    }
    (!out.is_empty()).then_some(out)
}

/// The additive terms of a formula as written (through brackets, signs, sums and numeric
/// factors: `2*(M12 + M14)` has the terms `M12`, `M14`), each as its symbol names in the
/// order written.
fn written_terms(s: &Syntax, out: &mut Vec<Vec<String>>) {
    fn names(s: &Syntax, out: &mut Vec<String>) {
        match s {
            Syntax::Num(_) => {}
            Syntax::Sym(n) => out.push(n.clone()),
            Syntax::Neg(x) | Syntax::Paren(x) | Syntax::Call(_, x) => names(x, out),
            Syntax::Bin(_, a, b) => {
                names(a, out);
                names(b, out);
            }
            Syntax::Block(rows) => rows.iter().flatten().for_each(|x| names(x, out)),
        }
    }
    let numeric = |x: &Syntax| {
        let mut n = Vec::new();
        names(x, &mut n);
        n.is_empty()
    };
    match s {
        Syntax::Paren(x) | Syntax::Neg(x) => written_terms(x, out),
        Syntax::Bin('+' | '-', a, b) => {
            written_terms(a, out);
            written_terms(b, out);
        }
        Syntax::Bin('*' | '/', a, b) if numeric(a) => written_terms(b, out),
        Syntax::Bin('*' | '/', a, b) if numeric(b) => written_terms(a, out),
        _ => {
            let mut n = Vec::new();
            names(s, &mut n);
            out.push(n);
        }
    }
}

/// One entry in the printed vocabulary (module docs), or `None`.
fn entry(
    claim: &Claim,
    text: &str,
    target: usize,
    truth: &Expr,
    exact: &dyn ExactTruth,
) -> Option<String> {
    let reg = exact.registry();
    let at = claim.at;
    // The form in which the judge compares: printed − true is `difference(printed, truth)`,
    // so `difference(x, 0)` is x as compared (at θeq, expanded, ...).
    let compared = |x: &Expr| exact.difference(x, &Expr::zero(), at).ok();
    let printed = linear_form(&symbolic::parse(text).ok()?, reg)?;
    let mut families = BTreeSet::new();
    let mut multipliers = BTreeSet::from([Monomial::one()]);
    for (q, m) in printed.keys() {
        let f = reg.family_of(*q);
        families.insert((f.offset, f.len()));
        multipliers.insert(m.clone());
    }
    let mut terms = Vec::new();
    if let Ok(tree) = parse_syntax(text) {
        written_terms(&tree, &mut terms);
    }
    let mut atoms = Vec::new();
    let mut columns = Vec::new();
    for &(offset, len) in &families {
        for q in (offset..offset + len).filter(|&q| q != target) {
            let Ok(t) = exact.truth(reg.name(q), at) else {
                continue;
            };
            for m in &multipliers {
                let factor = Expr::term(Rational::one(), m.clone(), Trig::One);
                let mut names: BTreeSet<&str> = m.powers().iter().map(|(s, _)| s.name()).collect();
                names.insert(reg.name(q));
                let ordinal = terms
                    .iter()
                    .position(|t| t.iter().map(String::as_str).collect::<BTreeSet<_>>() == names);
                atoms.push(Atom {
                    quantity: q,
                    multiplier: m.clone(),
                    printed: printed
                        .get(&(q, m.clone()))
                        .cloned()
                        .unwrap_or_else(Rational::zero),
                    ordinal,
                    name_first: ordinal.is_some_and(|o| terms[o][0] == reg.name(q)),
                });
                columns.push(compared(&(&factor * &t))?);
            }
        }
    }
    // Every printed term must be an atom (its quantity has an exact truth here).
    let covered = atoms.iter().filter(|a| !a.printed.is_zero()).count();
    if covered != printed.len() {
        return None;
    }
    let mut order: Vec<usize> = (0..atoms.len()).collect();
    order.sort_by(|&a, &b| atoms[a].key().cmp(&atoms[b].key()));
    let cols: Vec<Expr> = order.iter().map(|&k| columns[k].clone()).collect();
    let coefs: Vec<Rational> = order.iter().map(|&k| atoms[k].printed.clone()).collect();
    let x = combination::closest(&cols, &coefs, &compared(truth)?)?;
    let chosen: Vec<(Rational, &Atom)> = order
        .iter()
        .zip(x)
        .filter(|(_, c)| !c.is_zero())
        .map(|(&k, c)| (c, &atoms[k]))
        .collect();
    let out = render(&chosen, reg);
    // The generated text must hold, exactly, by the judge's own binding and comparison.
    let bound = super::bind(&out, at, exact).ok()?;
    exact
        .difference(&bound, truth, at)
        .ok()?
        .is_zero()
        .then_some(out)
}

/// Terms grouped by coefficient, groups in the order of their first term (atoms come in
/// listing order): `a + b + 2*(c + d) - 1/2*e`.
fn render(chosen: &[(Rational, &Atom)], reg: &Registry) -> String {
    let mut groups: Vec<(Rational, Vec<String>)> = Vec::new();
    for (c, a) in chosen {
        match groups.iter_mut().find(|(g, _)| g == c) {
            Some((_, members)) => members.push(a.text(reg)),
            None => groups.push((c.clone(), vec![a.text(reg)])),
        }
    }
    // Printed terms first: a group's position is that of its first printed member.
    let first = |c: &Rational| {
        chosen
            .iter()
            .filter(|(g, _)| g == c)
            .map(|(_, a)| a.key())
            .min()
    };
    groups.sort_by(|a, b| first(&a.0).cmp(&first(&b.0)));
    let mut out = String::new();
    for (i, (c, members)) in groups.iter().enumerate() {
        let magnitude = c.abs();
        let sum = members.join(" + ");
        let body = match (magnitude.is_one(), members.len()) {
            (true, 1) => sum,
            (true, _) if !c.is_negative() => sum,
            (true, _) => format!("({sum})"),
            (false, 1) => format!("{magnitude}*{sum}"),
            (false, _) => format!("{magnitude}*({sum})"),
        };
        let sign = match (i, c.is_negative()) {
            (0, false) => "",
            (0, true) => "-",
            (_, false) => " + ",
            (_, true) => " - ",
        };
        out.push_str(sign);
        out.push_str(&body);
    }
    out
}
