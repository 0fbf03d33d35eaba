//! Typesetting an expression *as written*: the exmex text of a printed formula (and the
//! ledger's matrix blocks `[A, B; C, D]` and `inv(...)`) rendered as LaTeX and MathML without
//! bringing it into the normal form, so that a typo stays where the paper put it.
//!
//! [`parse_syntax`] reads the text with the same tokens and priorities as [`crate::parse`]
//! (one tokenizer and operator grammar, `token.rs`; exmex's: `^` > `/` > `*` > `-` > `+`, prefix operators and functions tighter than any
//! binary operator) into a [`Syntax`] tree that keeps the brackets that were written.
//! Anything exmex reads is accepted here — `exp`, `sqrt`, division by a symbol — since a
//! printed formula need not be in the exact class. The renderers add no brackets the text
//! did not have, except around a negated or compound base of a power (exmex reads `-x^2` as
//! (−x)², and so it prints).
//!
//! A name prints as [`Names`] says; [`symbol`] reads a name's printed symbol from LaTeX
//! (`Q^{+}`), for names whose display comes from data. A symbol with a superscript of its own
//! is braced under an inverse (`{Q^{+}}^{-1}`).

use crate::error::Error;
use crate::print::{Names, latex_escape, xml_escape};
use crate::symbol::Symbol;
use crate::token::{Cursor, Grammar, Tok, expr, read, syntax};

mod symbol;
pub use symbol::symbol;

/// A formula as written.
#[derive(Clone, Debug, PartialEq)]
pub enum Syntax {
    /// A number, as written (`3.255`).
    Num(String),
    /// A symbol.
    Sym(String),
    /// Prefix minus.
    Neg(Box<Syntax>),
    /// A binary operation `+ - * / ^`.
    Bin(char, Box<Syntax>, Box<Syntax>),
    /// A bracket that was written.
    Paren(Box<Syntax>),
    /// A function applied to its operand (`sin`, `exp`, `sqrt`, `inv`, ...).
    Call(String, Box<Syntax>),
    /// A block matrix `[a, b; c, d]`: rows of entries.
    Block(Vec<Vec<Syntax>>),
}

/// The functions a printed formula may apply (exmex's and the ledger's `inv`).
const FUNCTIONS: [&str; 28] = [
    "sin", "cos", "tan", "exp", "sqrt", "inv", "abs", "signum", "asin", "acos", "atan", "sinh",
    "cosh", "tanh", "asinh", "acosh", "atanh", "floor", "round", "ceil", "trunc", "fract", "cbrt",
    "ln", "log2", "log10", "log", "atan2",
];

/// Reads `text` (exmex syntax, plus `[A, B; C, D]` blocks) into its syntax tree.
pub fn parse_syntax(text: &str) -> Result<Syntax, Error> {
    read(AsWritten, text)
}

/// The grammar as written: operands and operators become nodes.
struct AsWritten;

impl Grammar for AsWritten {
    type Node = Syntax;

    fn binary(&mut self, op: char, lhs: Syntax, rhs: Syntax) -> Result<Syntax, Error> {
        Ok(Syntax::Bin(op, Box::new(lhs), Box::new(rhs)))
    }

    fn unary(&mut self, c: &mut Cursor) -> Result<Syntax, Error> {
        let at = c.at();
        let Some(token) = c.tokens.get(c.pos).cloned() else {
            return Err(syntax(at, "unexpected end of the expression"));
        };
        c.pos += 1;
        match token.tok {
            Tok::Op('-') => Ok(Syntax::Neg(Box::new(self.unary(c)?))),
            Tok::Op('+') => self.unary(c),
            Tok::Op(op) => Err(syntax(at, &format!("`{op}` needs a left operand"))),
            Tok::Ident(name)
                if FUNCTIONS.contains(&name.as_str()) && c.peek() == Some(&Tok::Open) =>
            {
                Ok(Syntax::Call(name, Box::new(self.unary(c)?)))
            }
            Tok::Ident(name) => Ok(Syntax::Sym(name)),
            Tok::Num(_) => Ok(Syntax::Num(token.text)),
            Tok::Open => {
                let e = expr(self, c, 0)?;
                c.expect(Tok::Close, "`)`")?;
                Ok(Syntax::Paren(Box::new(e)))
            }
            Tok::Punct('[') => self.block(c),
            Tok::Close => Err(syntax(at, "unexpected `)`")),
            Tok::Punct(c) => Err(syntax(at, &format!("unexpected `{c}`"))),
        }
    }
}

impl AsWritten {
    /// The rest of a block after its `[`: entries by `,`, rows by `;`, up to `]`.
    fn block(&mut self, c: &mut Cursor) -> Result<Syntax, Error> {
        let mut rows = vec![Vec::new()];
        loop {
            let e = expr(self, c, 0)?;
            rows.last_mut().expect("a row").push(e);
            match c.peek() {
                Some(Tok::Punct(',')) => c.pos += 1,
                Some(Tok::Punct(';')) => {
                    c.pos += 1;
                    rows.push(Vec::new());
                }
                Some(Tok::Punct(']')) => {
                    c.pos += 1;
                    return Ok(Syntax::Block(rows));
                }
                _ => return Err(syntax(c.at(), "expected `,`, `;` or `]`")),
            }
        }
    }
}

/// The operand without the brackets that were written around it (for a fraction's parts, an
/// exponent, a function's argument).
fn unwrap(s: &Syntax) -> &Syntax {
    match s {
        Syntax::Paren(inner) => unwrap(inner),
        other => other,
    }
}

/// Whether a power's base needs brackets to read as written.
fn compound(s: &Syntax) -> bool {
    matches!(s, Syntax::Neg(_) | Syntax::Bin(..))
}

/// Whether the left factor ends and the right begins with digits (then `·` separates them).
fn digits_meet(a: &Syntax, b: &Syntax) -> bool {
    fn last_is_num(s: &Syntax) -> bool {
        match s {
            Syntax::Num(_) => true,
            Syntax::Bin('*', _, r) => last_is_num(r),
            _ => false,
        }
    }
    fn first_is_num(s: &Syntax) -> bool {
        match s {
            Syntax::Num(_) | Syntax::Neg(_) => true,
            Syntax::Bin('*' | '^', l, _) => first_is_num(l),
            _ => false,
        }
    }
    last_is_num(a) && first_is_num(b)
}

impl Syntax {
    /// LaTeX (math mode, without delimiters). Brackets are plain `(` `)` so that TeX may break
    /// a long formula inside them.
    pub fn latex(&self, names: &Names) -> String {
        let mut out = String::new();
        self.write_latex(names, &mut out);
        out
    }

    fn write_latex(&self, names: &Names, out: &mut String) {
        match self {
            Syntax::Num(n) => out.push_str(n),
            Syntax::Sym(s) => out.push_str(&symbol_latex(s, names)),
            Syntax::Neg(e) => {
                out.push('-');
                e.write_latex(names, out);
            }
            Syntax::Paren(e) => {
                out.push('(');
                e.write_latex(names, out);
                out.push(')');
            }
            Syntax::Bin('/', a, b) => {
                out.push_str("\\frac{");
                unwrap(a).write_latex(names, out);
                out.push_str("}{");
                unwrap(b).write_latex(names, out);
                out.push('}');
            }
            Syntax::Bin('^', a, b) => {
                out.push('{');
                if compound(a) {
                    out.push('(');
                    a.write_latex(names, out);
                    out.push(')');
                } else {
                    a.write_latex(names, out);
                }
                out.push_str("}^{");
                unwrap(b).write_latex(names, out);
                out.push('}');
            }
            Syntax::Bin('*', a, b) => {
                a.write_latex(names, out);
                out.push_str(if digits_meet(a, b) {
                    " \\cdot "
                } else {
                    " \\, "
                });
                b.write_latex(names, out);
            }
            Syntax::Bin(op, a, b) => {
                a.write_latex(names, out);
                out.push_str(if *op == '-' { " - " } else { " + " });
                b.write_latex(names, out);
            }
            Syntax::Call(f, arg) => call_latex(f, arg, names, out),
            Syntax::Block(rows) => {
                out.push_str("\\begin{bmatrix}");
                for (i, row) in rows.iter().enumerate() {
                    if i > 0 {
                        out.push_str(" \\\\ ");
                    }
                    for (j, e) in row.iter().enumerate() {
                        if j > 0 {
                            out.push_str(" & ");
                        }
                        e.write_latex(names, out);
                    }
                }
                out.push_str("\\end{bmatrix}");
            }
        }
    }

    /// Presentation MathML content (a fragment; [`math_element`] wraps it).
    pub fn mathml(&self, names: &Names) -> String {
        let mut out = String::new();
        self.write_mathml(names, &mut out);
        out
    }

    fn write_mathml(&self, names: &Names, out: &mut String) {
        let bracketed = |e: &Syntax, out: &mut String| {
            out.push_str("<mrow><mo>(</mo>");
            e.write_mathml(names, out);
            out.push_str("<mo>)</mo></mrow>");
        };
        match self {
            Syntax::Num(n) => out.push_str(&format!("<mn>{}</mn>", xml_escape(n))),
            Syntax::Sym(s) => out.push_str(&symbol_mathml(s, names)),
            Syntax::Neg(e) => {
                out.push_str("<mrow><mo>−</mo>");
                e.write_mathml(names, out);
                out.push_str("</mrow>");
            }
            Syntax::Paren(e) => bracketed(e, out),
            Syntax::Bin('/', a, b) => {
                out.push_str("<mfrac><mrow>");
                unwrap(a).write_mathml(names, out);
                out.push_str("</mrow><mrow>");
                unwrap(b).write_mathml(names, out);
                out.push_str("</mrow></mfrac>");
            }
            Syntax::Bin('^', a, b) => {
                out.push_str("<msup><mrow>");
                if compound(a) {
                    bracketed(a, out);
                } else {
                    a.write_mathml(names, out);
                }
                out.push_str("</mrow><mrow>");
                unwrap(b).write_mathml(names, out);
                out.push_str("</mrow></msup>");
            }
            Syntax::Bin(op, a, b) => {
                out.push_str("<mrow>");
                a.write_mathml(names, out);
                out.push_str(match op {
                    '*' if digits_meet(a, b) => "<mo>·</mo>",
                    '*' => "<mo>&#x2062;</mo>",
                    '-' => "<mo>−</mo>",
                    _ => "<mo>+</mo>",
                });
                b.write_mathml(names, out);
                out.push_str("</mrow>");
            }
            Syntax::Call(f, arg) => call_mathml(f, arg, names, out),
            Syntax::Block(rows) => {
                out.push_str("<mrow><mo>[</mo><mtable>");
                for row in rows {
                    out.push_str("<mtr>");
                    for e in row {
                        out.push_str("<mtd>");
                        e.write_mathml(names, out);
                        out.push_str("</mtd>");
                    }
                    out.push_str("</mtr>");
                }
                out.push_str("</mtable><mo>]</mo></mrow>");
            }
        }
    }
}

fn symbol_latex(s: &str, names: &Names) -> String {
    match s {
        "pi" | "PI" | "π" => "\\pi".to_string(),
        _ => names.latex(&Symbol::new(s)),
    }
}

fn symbol_mathml(s: &str, names: &Names) -> String {
    match s {
        "pi" | "PI" | "π" => "<mi>π</mi>".to_string(),
        _ => names.mathml(&Symbol::new(s)),
    }
}

fn call_latex(f: &str, arg: &Syntax, names: &Names, out: &mut String) {
    let inner = unwrap(arg).latex(names);
    match f {
        "exp" => out.push_str(&format!("e^{{{inner}}}")),
        "sqrt" => out.push_str(&format!("\\sqrt{{{inner}}}")),
        "abs" => out.push_str(&format!("\\lvert {inner} \\rvert")),
        // A symbol that has a superscript of its own (Q^{+}) is braced: `Q^{+}^{-1}` is a
        // double superscript to TeX.
        "inv" if matches!(unwrap(arg), Syntax::Sym(_)) && inner.contains('^') => {
            out.push_str(&format!("{{{inner}}}^{{-1}}"));
        }
        "inv" if matches!(unwrap(arg), Syntax::Sym(_)) => out.push_str(&format!("{inner}^{{-1}}")),
        "inv" => out.push_str(&format!("({inner})^{{-1}}")),
        "sin" | "cos" | "tan" | "sinh" | "cosh" | "tanh" | "ln" | "log" => {
            out.push_str(&format!("\\{f}({inner})"));
        }
        _ => out.push_str(&format!("\\operatorname{{{}}}({inner})", latex_escape(f))),
    }
}

fn call_mathml(f: &str, arg: &Syntax, names: &Names, out: &mut String) {
    let inner = unwrap(arg).mathml(names);
    let bracketed = format!("<mrow><mo>(</mo>{inner}<mo>)</mo></mrow>");
    match f {
        "exp" => out.push_str(&format!("<msup><mi>e</mi><mrow>{inner}</mrow></msup>")),
        "sqrt" => out.push_str(&format!("<msqrt>{inner}</msqrt>")),
        "abs" => out.push_str(&format!("<mrow><mo>|</mo>{inner}<mo>|</mo></mrow>")),
        "inv" => {
            let base = if matches!(unwrap(arg), Syntax::Sym(_)) {
                inner
            } else {
                bracketed
            };
            out.push_str(&format!(
                "<msup><mrow>{base}</mrow><mrow><mo>−</mo><mn>1</mn></mrow></msup>"
            ));
        }
        _ => out.push_str(&format!(
            "<mrow><mi>{}</mi><mo>&#x2061;</mo>{bracketed}</mrow>",
            xml_escape(f)
        )),
    }
}

/// A MathML fragment as one inline `<math>` element.
pub fn math_element(fragment: &str) -> String {
    format!("<math xmlns=\"http://www.w3.org/1998/Math/MathML\"><mrow>{fragment}</mrow></math>")
}

/// A matrix (rows of LaTeX entries) as a `bmatrix` (amsmath); a single row or column of one
/// entry is the entry itself.
pub fn matrix_latex(rows: &[Vec<String>]) -> String {
    if rows.len() == 1 && rows[0].len() == 1 {
        return rows[0][0].clone();
    }
    let body: Vec<String> = rows.iter().map(|r| r.join(" & ")).collect();
    format!("\\begin{{bmatrix}}{}\\end{{bmatrix}}", body.join(" \\\\ "))
}

/// A matrix (rows of MathML fragments) as a bracketed `<mtable>`; one entry is itself.
pub fn matrix_mathml(rows: &[Vec<String>]) -> String {
    if rows.len() == 1 && rows[0].len() == 1 {
        return rows[0][0].clone();
    }
    let mut out = String::from("<mrow><mo>[</mo><mtable>");
    for r in rows {
        out.push_str("<mtr>");
        for e in r {
            out.push_str(&format!("<mtd>{e}</mtd>"));
        }
        out.push_str("</mtr>");
    }
    out.push_str("</mtable><mo>]</mo></mrow>");
    out
}
