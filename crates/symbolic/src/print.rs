//! Printing: a layout tree in the paper's style, rendered as exmex text (re-parseable),
//! plain text (Unicode, as papers print), LaTeX and MathML.
//!
//! [`layout`] groups the terms by trigonometric factor and factors each coefficient the way
//! a paper does: the rational content and the sign first, then the terms that share a
//! *grouping* symbol (typically the masses: `m4 l1 (l4 − k4) + m5 l1 l4`), then a common
//! monomial, then the symbol that occurs in most terms. The layout is a presentation only:
//! it multiplies out to the same normal form (tested), so any two layouts of equal
//! expressions denote the same function.

use std::collections::BTreeMap;

use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, Signed, Zero};

use crate::expr::{Expr, Rational};
use crate::monomial::Monomial;
use crate::symbol::Symbol;
use crate::trig::{Angle, Trig};

/// A printable expression tree. Signs live only in [`Node::Sum`]; numbers are positive.
#[derive(Clone, Debug, PartialEq)]
pub enum Node {
    /// A positive rational.
    Num(Rational),
    /// s^e (e ≥ 1).
    Pow(Symbol, u32),
    /// A product of factors.
    Prod(Vec<Node>),
    /// A sum of signed terms (`true` = subtracted).
    Sum(Vec<(bool, Node)>),
    /// cos(angle) (`false`) or sin(angle) (`true`).
    Trig(bool, Angle),
}

/// How to lay an expression out.
#[derive(Clone, Debug, Default)]
pub struct Style {
    /// Symbols by which a coefficient is grouped first, in this order (for a mechanical
    /// model: the masses, so that each body's contribution is one group).
    pub grouping: Vec<Symbol>,
}

/// Display names of symbols for text, LaTeX and MathML: a name splits into a base and a
/// trailing index (`th12` → `th`, `12`); a base with a glyph prints as it (`th` → θ), the
/// index as a subscript (LaTeX, MathML) or as plain digits (text, as papers type `θ1`). With
/// a velocity prefix (`d`), `dth1` prints as θ̇1 when `th` has a glyph.
#[derive(Clone, Debug)]
pub struct Names {
    glyphs: BTreeMap<String, Glyph>,
    velocity_prefix: Option<String>,
    whole: BTreeMap<String, Glyph>,
}

/// How one base name prints.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Glyph {
    /// Plain text (Unicode), e.g. `θ`.
    pub text: String,
    /// LaTeX, e.g. `\theta`.
    pub latex: String,
    /// The content of a MathML `<mi>`, e.g. `θ`.
    pub mathml: String,
}

const GREEK: [(&str, &str, &str); 24] = [
    ("alpha", "α", "\\alpha"),
    ("beta", "β", "\\beta"),
    ("gamma", "γ", "\\gamma"),
    ("delta", "δ", "\\delta"),
    ("epsilon", "ε", "\\varepsilon"),
    ("zeta", "ζ", "\\zeta"),
    ("eta", "η", "\\eta"),
    ("theta", "θ", "\\theta"),
    ("iota", "ι", "\\iota"),
    ("kappa", "κ", "\\kappa"),
    ("lambda", "λ", "\\lambda"),
    ("mu", "μ", "\\mu"),
    ("nu", "ν", "\\nu"),
    ("xi", "ξ", "\\xi"),
    ("omicron", "ο", "o"),
    ("pi", "π", "\\pi"),
    ("rho", "ρ", "\\rho"),
    ("sigma", "σ", "\\sigma"),
    ("tau", "τ", "\\tau"),
    ("upsilon", "υ", "\\upsilon"),
    ("phi", "φ", "\\varphi"),
    ("chi", "χ", "\\chi"),
    ("psi", "ψ", "\\psi"),
    ("omega", "ω", "\\omega"),
];

impl Default for Names {
    /// Greek letter names (`alpha` → α, `theta` → θ, `pi` → π); no velocity prefix.
    fn default() -> Names {
        let mut names = Names {
            glyphs: BTreeMap::new(),
            velocity_prefix: None,
            whole: BTreeMap::new(),
        };
        for (name, text, latex) in GREEK {
            names = names.glyph(name, text, latex);
        }
        names
    }
}

impl Names {
    /// Adds (or replaces) the glyph of a base name.
    pub fn glyph(mut self, base: &str, text: &str, latex: &str) -> Names {
        self.glyphs.insert(
            base.to_string(),
            Glyph {
                text: text.to_string(),
                latex: latex.to_string(),
                mathml: text.to_string(),
            },
        );
        self
    }

    /// How one whole symbol name prints, overriding the base/index rule (`dG5_dth5` →
    /// ∂G5/∂θ5): plain text, LaTeX, and MathML markup (a fragment such as
    /// `<msub><mi>θ</mi><mn>1</mn></msub>`).
    pub fn whole(mut self, name: &str, text: &str, latex: &str, mathml: &str) -> Names {
        self.whole.insert(
            name.to_string(),
            Glyph {
                text: text.to_string(),
                latex: latex.to_string(),
                mathml: mathml.to_string(),
            },
        );
        self
    }

    /// Symbols `<prefix><base><index>` whose base has a glyph print as that glyph dotted.
    pub fn velocity_prefix(mut self, prefix: &str) -> Names {
        self.velocity_prefix = Some(prefix.to_string());
        self
    }

    /// (glyph or base text, index, dotted, has a glyph).
    fn split<'a>(&'a self, name: &'a str) -> (Option<&'a Glyph>, &'a str, &'a str, bool) {
        let base_end = name
            .char_indices()
            .rev()
            .take_while(|(_, c)| c.is_ascii_digit())
            .last()
            .map_or(name.len(), |(i, _)| i);
        let (base, index) = name.split_at(base_end);
        if let Some(g) = self.glyphs.get(base) {
            return (Some(g), base, index, false);
        }
        if let Some(p) = &self.velocity_prefix
            && let Some(rest) = base.strip_prefix(p.as_str())
            && let Some(g) = self.glyphs.get(rest)
        {
            return (Some(g), rest, index, true);
        }
        (None, base, index, false)
    }

    /// The plain-text name: `θ1`, `θ̇1`, `m4`.
    pub fn text(&self, s: &Symbol) -> String {
        if let Some(g) = self.whole.get(s.name()) {
            return g.text.clone();
        }
        let (g, base, index, dotted) = self.split(s.name());
        let base = g.map_or(base.to_string(), |g| g.text.clone());
        let dot = if dotted { "\u{307}" } else { "" };
        format!("{base}{dot}{index}")
    }

    /// The LaTeX name: `\theta_{1}`, `\dot{\theta}_{1}`, `m_{4}`, `\mathit{mH}`.
    pub fn latex(&self, s: &Symbol) -> String {
        if let Some(g) = self.whole.get(s.name()) {
            return g.latex.clone();
        }
        let (g, base, index, dotted) = self.split(s.name());
        let mut base = match g {
            Some(g) => g.latex.clone(),
            None if base.chars().count() == 1 => base.to_string(),
            None => format!("\\mathit{{{}}}", latex_escape(base)),
        };
        if dotted {
            base = format!("\\dot{{{base}}}");
        }
        if index.is_empty() {
            base
        } else {
            format!("{base}_{{{index}}}")
        }
    }

    /// The MathML name: `<msub><mi>θ</mi><mn>1</mn></msub>`, with `<mover>` for a dot.
    pub fn mathml(&self, s: &Symbol) -> String {
        if let Some(g) = self.whole.get(s.name()) {
            return g.mathml.clone();
        }
        let (g, base, index, dotted) = self.split(s.name());
        let base = g.map_or(xml_escape(base), |g| xml_escape(&g.mathml));
        let mut out = format!("<mi>{base}</mi>");
        if dotted {
            out = format!("<mover accent=\"true\">{out}<mo>˙</mo></mover>");
        }
        if index.is_empty() {
            out
        } else {
            format!("<msub>{out}<mn>{index}</mn></msub>")
        }
    }
}

pub(crate) fn latex_escape(s: &str) -> String {
    s.replace('_', "\\_")
}

pub(crate) fn xml_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

// ------------------------------------------------------------------------------- layout

/// The expression as printed in a paper: grouped by trigonometric factor (constant part
/// first), each coefficient factored (see the module docs).
pub fn layout(expr: &Expr, style: &Style) -> Node {
    let mut items: Vec<(bool, Node)> = Vec::new();
    for (trig, poly) in expr.by_trig() {
        let terms: Vec<(Monomial, Rational)> = poly
            .terms()
            .map(|(t, c)| (t.monomial.clone(), c.clone()))
            .collect();
        let (negative, coefficient) = factor(terms, style);
        match trig {
            Trig::One => match coefficient {
                Node::Sum(inner) => {
                    items.extend(inner.into_iter().map(|(n, t)| (n != negative, t)))
                }
                other => items.push((negative, other)),
            },
            Trig::Cos(a) => {
                let t = Node::Trig(false, a);
                items.push((negative, product(vec![coefficient, t])));
            }
            Trig::Sin(a) => {
                let t = Node::Trig(true, a);
                items.push((negative, product(vec![coefficient, t])));
            }
        }
    }
    match items.len() {
        0 => Node::Num(Rational::zero()),
        1 if !items[0].0 => items.pop().expect("one").1,
        _ => sum(items),
    }
}

/// The expanded normal form as a layout: one product per term, in canonical order.
pub fn layout_expanded(expr: &Expr) -> Node {
    let items: Vec<(bool, Node)> = expr
        .terms()
        .map(|(t, c)| {
            let mut f = vec![Node::Num(c.abs())];
            f.extend(
                t.monomial
                    .powers()
                    .iter()
                    .map(|(s, e)| Node::Pow(s.clone(), *e)),
            );
            if let Some(a) = t.trig.angle() {
                f.push(Node::Trig(matches!(t.trig, Trig::Sin(_)), a.clone()));
            }
            (c.is_negative(), product(f))
        })
        .collect();
    match items.len() {
        0 => Node::Num(Rational::zero()),
        1 if !items[0].0 => items.into_iter().next().expect("one").1,
        _ => Node::Sum(items),
    }
}

/// A product with 1s dropped, nested products flattened, numbers first.
fn product(factors: Vec<Node>) -> Node {
    let mut flat = Vec::new();
    for f in factors {
        match f {
            Node::Prod(inner) => flat.extend(inner),
            Node::Num(c) if c.is_one() => {}
            other => flat.push(other),
        }
    }
    flat.sort_by_key(|f| !matches!(f, Node::Num(_)));
    match flat.len() {
        0 => Node::Num(Rational::one()),
        1 => flat.pop().expect("one"),
        _ => Node::Prod(flat),
    }
}

/// The factors of a monomial: grouping symbols first (in the style's order), then the rest
/// in natural order.
fn monomial_factors(m: &Monomial, style: &Style) -> Vec<Node> {
    let mut powers: Vec<&(Symbol, u32)> = m.powers().iter().collect();
    let rank = |s: &Symbol| {
        style
            .grouping
            .iter()
            .position(|g| g == s)
            .unwrap_or(usize::MAX)
    };
    powers.sort_by(|a, b| rank(&a.0).cmp(&rank(&b.0)).then_with(|| a.0.cmp(&b.0)));
    powers
        .into_iter()
        .map(|(s, e)| Node::Pow(s.clone(), *e))
        .collect()
}

/// Factors a polynomial (its terms, non-zero coefficients): (negated, layout).
fn factor(mut terms: Vec<(Monomial, Rational)>, style: &Style) -> (bool, Node) {
    if terms.len() == 1 {
        let (m, c) = terms.pop().expect("one");
        let mut f = vec![Node::Num(c.abs())];
        f.extend(monomial_factors(&m, style));
        return (c.is_negative(), product(f));
    }
    // The sign: pulled out when most terms are negative (on a tie a positive term leads).
    let negatives = terms.iter().filter(|(_, c)| c.is_negative()).count();
    let negated = 2 * negatives > terms.len();
    if negated {
        for (_, c) in &mut terms {
            *c = -c.clone();
        }
    }
    // The rational content.
    let content = rational_content(&terms);
    if !content.is_one() {
        for (_, c) in &mut terms {
            *c = &*c / &content;
        }
        let (_, inner) = factor(terms, style);
        return (negated, product(vec![Node::Num(content), inner]));
    }
    let count = |s: &Symbol| terms.iter().filter(|(m, _)| m.power_of(s) > 0).count();
    // A grouping symbol shared by some, not all, terms.
    if let Some(s) = style.grouping.iter().find(|s| {
        let n = count(s);
        n >= 2 && n < terms.len()
    }) {
        return (negated, split(terms, s, style));
    }
    // A common monomial.
    let common = terms
        .iter()
        .skip(1)
        .fold(terms[0].0.clone(), |g, (m, _)| g.gcd(m));
    if !common.is_one() {
        let rest = terms
            .into_iter()
            .map(|(m, c)| (m.divide(&common).expect("gcd divides"), c))
            .collect();
        let (_, inner) = factor(rest, style);
        let mut f = monomial_factors(&common, style);
        f.push(inner);
        return (negated, product(f));
    }
    // The symbol in most terms (at least two; the smallest symbol among equals).
    let mut best: Option<(usize, Symbol)> = None;
    for (m, _) in &terms {
        for (s, _) in m.powers() {
            let n = count(s);
            if n >= 2
                && best
                    .as_ref()
                    .is_none_or(|(bn, bs)| n > *bn || (n == *bn && s < bs))
            {
                best = Some((n, s.clone()));
            }
        }
    }
    if let Some((_, s)) = best {
        return (negated, split(terms, &s, style));
    }
    let items = terms
        .into_iter()
        .map(|(m, c)| {
            let mut f = vec![Node::Num(c.abs())];
            f.extend(monomial_factors(&m, style));
            (c.is_negative(), product(f))
        })
        .collect();
    (negated, sum(items))
}

/// A sum led by a positive term where there is one (`l4 − k4`, not `−k4 + l4`).
fn sum(mut items: Vec<(bool, Node)>) -> Node {
    if items.first().is_some_and(|(n, _)| *n)
        && let Some(i) = items.iter().position(|(n, _)| !*n)
    {
        let first = items.remove(i);
        items.insert(0, first);
    }
    Node::Sum(items)
}

/// s^e · factor(terms with s / s^e) + factor(the others), e the smallest power of s there;
/// the two parts in the order of their smallest monomials.
fn split(terms: Vec<(Monomial, Rational)>, s: &Symbol, style: &Style) -> Node {
    let e = terms
        .iter()
        .map(|(m, _)| m.power_of(s))
        .filter(|&e| e > 0)
        .min()
        .expect("s occurs");
    let first_with = terms.iter().position(|(m, _)| m.power_of(s) > 0);
    let first_without = terms.iter().position(|(m, _)| m.power_of(s) == 0);
    let (with, without): (Vec<_>, Vec<_>) = terms.into_iter().partition(|(m, _)| m.power_of(s) > 0);
    let with: Vec<_> = with
        .into_iter()
        .map(|(m, c)| (m.divide_by_power(s, e).expect("power checked"), c))
        .collect();
    let (neg_q, q) = factor(with, style);
    // A grouping symbol leads its group (`m4 l1 (l4 − k4)`); any other symbol follows the
    // sum it multiplies (`(m2 + m3 + m4 + m5) l1²`).
    let f = if style.grouping.contains(s) {
        vec![Node::Pow(s.clone(), e), q]
    } else {
        vec![q, Node::Pow(s.clone(), e)]
    };
    let group = (neg_q, product(f));
    let (neg_r, r) = factor(without, style);
    let mut rest: Vec<(bool, Node)> = match r {
        Node::Sum(inner) => inner.into_iter().map(|(n, t)| (n != neg_r, t)).collect(),
        other => vec![(neg_r, other)],
    };
    if first_with < first_without {
        rest.insert(0, group);
    } else {
        rest.push(group);
    }
    sum(rest)
}

/// gcd of the numerators over the lcm of the denominators (positive).
fn rational_content(terms: &[(Monomial, Rational)]) -> Rational {
    let mut num = BigInt::zero();
    let mut den = BigInt::one();
    for (_, c) in terms {
        num = num.gcd(c.numer());
        den = den.lcm(c.denom());
    }
    Rational::new(num, den)
}

// ------------------------------------------------------------------------------- renderers

/// The expanded normal form in exmex syntax (canonical: equal expressions give equal text).
pub fn to_exmex(expr: &Expr) -> String {
    exmex(&layout_expanded(expr))
}

/// A layout in exmex syntax; `parse(exmex(layout(e)))` is `e` again.
pub fn exmex(node: &Node) -> String {
    let mut out = String::new();
    write_exmex(node, &mut out);
    out
}

/// exmex binds a prefix minus tighter than `^` (`-x^2` is (−x)²): a term that starts with a
/// power, or a sum, needs brackets after a leading minus.
fn needs_brackets_after_minus(t: &Node) -> bool {
    match t {
        Node::Pow(_, e) => *e > 1,
        Node::Sum(_) => true,
        Node::Prod(f) => f.first().is_some_and(needs_brackets_after_minus),
        _ => false,
    }
}

fn write_exmex(node: &Node, out: &mut String) {
    match node {
        Node::Num(c) => out.push_str(&c.to_string()),
        Node::Pow(s, 1) => out.push_str(s.name()),
        Node::Pow(s, e) => out.push_str(&format!("{}^{e}", s.name())),
        Node::Prod(factors) => {
            for (i, f) in factors.iter().enumerate() {
                if i > 0 {
                    out.push('*');
                }
                match f {
                    // A fraction times something: (1/2)*x reads the same, but is explicit.
                    Node::Sum(_) => {
                        out.push('(');
                        write_exmex(f, out);
                        out.push(')');
                    }
                    Node::Num(c) if !c.is_integer() && factors.len() > 1 => {
                        out.push('(');
                        write_exmex(f, out);
                        out.push(')');
                    }
                    _ => write_exmex(f, out),
                }
            }
        }
        Node::Sum(items) => {
            for (i, (negative, t)) in items.iter().enumerate() {
                if i == 0 {
                    if *negative {
                        out.push('-');
                        if needs_brackets_after_minus(t) {
                            out.push('(');
                            write_exmex(t, out);
                            out.push(')');
                            continue;
                        }
                    }
                } else {
                    out.push_str(if *negative { " - " } else { " + " });
                }
                if let Node::Sum(_) = t {
                    out.push('(');
                    write_exmex(t, out);
                    out.push(')');
                } else {
                    write_exmex(t, out);
                }
            }
        }
        Node::Trig(sin, a) => {
            out.push_str(if *sin { "sin(" } else { "cos(" });
            write_angle(a, out, &|s| s.name().to_string(), "-", "*");
            out.push(')');
        }
    }
}

fn write_angle(
    a: &Angle,
    out: &mut String,
    name: &dyn Fn(&Symbol) -> String,
    minus: &str,
    times: &str,
) {
    for (i, (s, k)) in a.terms().iter().enumerate() {
        if i == 0 {
            if *k < 0 {
                out.push_str(minus);
            }
        } else {
            out.push(' ');
            out.push_str(if *k < 0 { minus } else { "+" });
            out.push(' ');
        }
        let m = k.unsigned_abs();
        if m != 1 {
            out.push_str(&format!("{m}{times}"));
        }
        out.push_str(&name(s));
    }
}

/// Plain text in the paper's style: `(m4 l1 (l4 − k4) + m5 l1 l4) cos(θ1 + θ4)`.
pub fn text(node: &Node, names: &Names) -> String {
    let mut out = String::new();
    write_text(node, names, &mut out);
    out
}

fn superscript(e: u32) -> String {
    const SUP: [char; 10] = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
    e.to_string()
        .chars()
        .map(|d| SUP[d.to_digit(10).expect("digit") as usize])
        .collect()
}

fn write_text(node: &Node, names: &Names, out: &mut String) {
    match node {
        Node::Num(c) => out.push_str(&c.to_string()),
        Node::Pow(s, 1) => out.push_str(&names.text(s)),
        Node::Pow(s, e) => {
            out.push_str(&names.text(s));
            out.push_str(&superscript(*e));
        }
        Node::Prod(factors) => {
            for (i, f) in factors.iter().enumerate() {
                if i > 0 {
                    out.push(' ');
                }
                if let Node::Sum(_) = f {
                    out.push('(');
                    write_text(f, names, out);
                    out.push(')');
                } else {
                    write_text(f, names, out);
                }
            }
        }
        Node::Sum(items) => {
            for (i, (negative, t)) in items.iter().enumerate() {
                if i == 0 {
                    if *negative {
                        out.push('−');
                    }
                } else {
                    out.push_str(if *negative { " − " } else { " + " });
                }
                if let Node::Sum(_) = t {
                    out.push('(');
                    write_text(t, names, out);
                    out.push(')');
                } else {
                    write_text(t, names, out);
                }
            }
        }
        Node::Trig(sin, a) => {
            out.push_str(if *sin { "sin(" } else { "cos(" });
            write_angle(a, out, &|s| names.text(s), "−", " ");
            out.push(')');
        }
    }
}

/// LaTeX (math mode, without delimiters): `\left(m_{4} l_{1} \left(l_{4} - k_{4}\right) + …\right) \cos(\theta_{1} + \theta_{4})`.
pub fn latex(node: &Node, names: &Names) -> String {
    let mut out = String::new();
    write_latex(node, names, &mut out);
    out
}

fn write_latex(node: &Node, names: &Names, out: &mut String) {
    match node {
        Node::Num(c) if c.is_integer() => out.push_str(&c.to_string()),
        Node::Num(c) => out.push_str(&format!("\\frac{{{}}}{{{}}}", c.numer(), c.denom())),
        Node::Pow(s, 1) => out.push_str(&names.latex(s)),
        Node::Pow(s, e) => {
            let base = names.latex(s);
            // x_{1}^{2}: a subscripted base takes the exponent directly; one with a
            // superscript of its own (Q^{+}) is braced, or TeX sees a double superscript.
            if base.contains('^') {
                out.push_str(&format!("{{{base}}}^{{{e}}}"));
            } else {
                out.push_str(&format!("{base}^{{{e}}}"));
            }
        }
        Node::Prod(factors) => {
            for (i, f) in factors.iter().enumerate() {
                if i > 0 {
                    out.push_str(" \\, ");
                }
                if let Node::Sum(_) = f {
                    out.push_str("\\left(");
                    write_latex(f, names, out);
                    out.push_str("\\right)");
                } else {
                    write_latex(f, names, out);
                }
            }
        }
        Node::Sum(items) => {
            for (i, (negative, t)) in items.iter().enumerate() {
                if i == 0 {
                    if *negative {
                        out.push('-');
                    }
                } else {
                    out.push_str(if *negative { " - " } else { " + " });
                }
                if let Node::Sum(_) = t {
                    out.push_str("\\left(");
                    write_latex(t, names, out);
                    out.push_str("\\right)");
                } else {
                    write_latex(t, names, out);
                }
            }
        }
        Node::Trig(sin, a) => {
            out.push_str(if *sin { "\\sin(" } else { "\\cos(" });
            write_angle(a, out, &|s| names.latex(s), "-", " ");
            out.push(')');
        }
    }
}

/// Presentation MathML, one `<math>` element (display inline).
pub fn mathml(node: &Node, names: &Names) -> String {
    crate::typeset::math_element(&mathml_fragment(node, names))
}

/// Presentation MathML content without the `<math>` element (to compose into a matrix).
pub fn mathml_fragment(node: &Node, names: &Names) -> String {
    let mut out = String::new();
    write_mathml(node, names, &mut out);
    out
}

fn write_mathml(node: &Node, names: &Names, out: &mut String) {
    let paren = |inner: &Node, out: &mut String| {
        out.push_str("<mrow><mo>(</mo>");
        write_mathml(inner, names, out);
        out.push_str("<mo>)</mo></mrow>");
    };
    match node {
        Node::Num(c) if c.is_integer() => out.push_str(&format!("<mn>{c}</mn>")),
        Node::Num(c) => out.push_str(&format!(
            "<mfrac><mn>{}</mn><mn>{}</mn></mfrac>",
            c.numer(),
            c.denom()
        )),
        Node::Pow(s, 1) => out.push_str(&names.mathml(s)),
        Node::Pow(s, e) => out.push_str(&format!("<msup>{}<mn>{e}</mn></msup>", names.mathml(s))),
        Node::Prod(factors) => {
            for (i, f) in factors.iter().enumerate() {
                if i > 0 {
                    out.push_str("<mo>&#x2062;</mo>");
                }
                if let Node::Sum(_) = f {
                    paren(f, out);
                } else {
                    write_mathml(f, names, out);
                }
            }
        }
        Node::Sum(items) => {
            for (i, (negative, t)) in items.iter().enumerate() {
                if i == 0 {
                    if *negative {
                        out.push_str("<mo>−</mo>");
                    }
                } else {
                    out.push_str(if *negative {
                        "<mo>−</mo>"
                    } else {
                        "<mo>+</mo>"
                    });
                }
                if let Node::Sum(_) = t {
                    paren(t, out);
                } else {
                    write_mathml(t, names, out);
                }
            }
        }
        Node::Trig(sin, a) => {
            out.push_str(if *sin { "<mi>sin</mi>" } else { "<mi>cos</mi>" });
            out.push_str("<mo>&#x2061;</mo><mrow><mo>(</mo>");
            for (i, (s, k)) in a.terms().iter().enumerate() {
                if *k < 0 {
                    out.push_str("<mo>−</mo>");
                } else if i > 0 {
                    out.push_str("<mo>+</mo>");
                }
                let m = k.unsigned_abs();
                if m != 1 {
                    out.push_str(&format!("<mn>{m}</mn><mo>&#x2062;</mo>"));
                }
                out.push_str(&names.mathml(s));
            }
            out.push_str("<mo>)</mo></mrow>");
        }
    }
}
