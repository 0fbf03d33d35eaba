//! Expressions: scalar ones parsed by exmex, and a small matrix language on top of them.
//!
//! Scalar expressions use exmex's default float operators (`+ - * / ^`, `sin`, `cos`,
//! `exp`, `sqrt`, ...); every variable must be a quantity of the [`Registry`] the claims are
//! read against (the five-link's or a robot file's). The matrix language (claims with
//! `form = "matrix"`) has operands that are families (`M`, `D`, `H`, `dG_dth`, `th`, `thd`,
//! ...; a robot file's `q`, `dq`, `C`, ...), scalar quantities, numbers, named matrices of
//! scalar expressions (`[[auxiliary]]` tables whose `expr` is an array, [`Literal`]), and the
//! constants `I` (n×n identity), `Z` (n×n zero, n the number of coordinates), `Kp`, `Kv`
//! (the five-link's diagonal gain matrices); operators `+ - *`, unary `-`, `inv(...)`,
//! parentheses and blocks `[A, B; C, D]`.

use std::collections::HashMap;

use exmex::prelude::*;
use nalgebra::DMatrix;

use crate::registry::Registry;

/// A parsed scalar expression with its variables resolved to quantity indices.
#[derive(Clone, Debug)]
pub struct Expr {
    /// The text as written in the data file.
    pub text: String,
    pub(crate) flat: FlatEx<f64>,
    /// Quantity index of each exmex variable, in exmex's (alphabetical) order.
    pub(crate) vars: Vec<usize>,
}

/// Why an expression could not be used.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ExprError {
    /// exmex (or the matrix parser) rejected the text.
    #[error("does not parse: {0}")]
    Parse(String),
    /// A variable is not a known symbol.
    #[error("unknown symbol `{0}`")]
    UnknownSymbol(String),
    /// Shapes do not fit in a matrix expression.
    #[error("shape mismatch: {0}")]
    Shape(String),
}

impl Expr {
    /// Parses `text` against the symbols of `reg`; `aliases` maps a written symbol to the
    /// quantity it stands for.
    pub fn parse(
        text: &str,
        aliases: &HashMap<String, String>,
        reg: &Registry,
    ) -> Result<Expr, ExprError> {
        let flat = FlatEx::<f64>::parse(text).map_err(|e| ExprError::Parse(e.to_string()))?;
        let mut vars = Vec::new();
        for name in flat.var_names() {
            let resolved = aliases.get(name).map(String::as_str).unwrap_or(name);
            let q = reg
                .quantity(resolved)
                .ok_or_else(|| ExprError::UnknownSymbol(name.clone()))?;
            vars.push(q);
        }
        Ok(Expr {
            text: text.to_string(),
            flat,
            vars,
        })
    }

    /// Partial derivative with respect to quantity `q` (zero if `q` does not occur).
    pub fn partial(&self, q: usize) -> Result<Option<Expr>, ExprError> {
        match self.vars.iter().position(|&v| v == q) {
            None => Ok(None),
            Some(i) => {
                let name = self.flat.var_names()[i].clone();
                let flat = self
                    .flat
                    .clone()
                    .partial(i)
                    .map_err(|e| ExprError::Parse(e.to_string()))?;
                Ok(Some(Expr {
                    text: format!("d({})/d{name}", self.text),
                    flat,
                    vars: self.vars.clone(),
                }))
            }
        }
    }

    /// Evaluates with variable values looked up by `value(quantity)`.
    pub fn eval_with(&self, mut value: impl FnMut(usize) -> f64) -> f64 {
        let mut buf = [0.0f64; 64];
        if self.vars.len() <= buf.len() {
            for (b, &q) in buf.iter_mut().zip(&self.vars) {
                *b = value(q);
            }
            self.flat.eval(&buf[..self.vars.len()]).unwrap_or(f64::NAN)
        } else {
            let v: Vec<f64> = self.vars.iter().map(|&q| value(q)).collect();
            self.flat.eval(&v).unwrap_or(f64::NAN)
        }
    }

    /// Evaluates in a full table of quantity values.
    pub fn eval(&self, values: &[f64]) -> f64 {
        self.eval_with(|q| values[q])
    }

    /// Quantities the expression uses.
    pub fn symbols(&self) -> &[usize] {
        &self.vars
    }
}

/// A named matrix of scalar expressions: an `[[auxiliary]]` table whose `expr` is an array
/// (a vector) or an array of arrays (a matrix), usable by name in matrix expressions.
#[derive(Clone, Debug)]
pub struct Literal {
    /// Its name (the auxiliary's id).
    pub name: String,
    /// Rows.
    pub rows: usize,
    /// Columns.
    pub cols: usize,
    /// The entries, row-major.
    pub entries: Vec<Expr>,
}

/// A node of a matrix expression.
#[derive(Clone, Debug)]
pub enum MatNode {
    /// A family (vector or matrix) by its first quantity and shape.
    Family {
        /// Family name.
        name: String,
        /// Rows.
        rows: usize,
        /// Columns.
        cols: usize,
        /// Offset of the first member.
        offset: usize,
    },
    /// A number.
    Number(f64),
    /// A named matrix of scalar expressions.
    Literal(Literal),
    /// n×n identity.
    Identity(usize),
    /// n×n zero.
    Zero(usize),
    /// diag(kp1..kp5) or diag(kv1..kv5): offset of the gain vector and its length.
    Diag(usize, usize),
    /// Unary minus.
    Neg(Box<MatNode>),
    /// Sum.
    Add(Box<MatNode>, Box<MatNode>),
    /// Difference.
    Sub(Box<MatNode>, Box<MatNode>),
    /// Product (matrix or scalar × matrix).
    Mul(Box<MatNode>, Box<MatNode>),
    /// Inverse.
    Inv(Box<MatNode>),
    /// Block matrix, rows of blocks.
    Block(Vec<Vec<MatNode>>),
}

/// A parsed matrix expression.
#[derive(Clone, Debug)]
pub struct MatExpr {
    /// The text as written.
    pub text: String,
    /// The tree.
    pub root: MatNode,
}

#[derive(Clone, Debug, PartialEq)]
enum Tok {
    Name(String),
    Num(f64),
    Sym(char),
}

fn tokenize(s: &str) -> Result<Vec<Tok>, ExprError> {
    let mut out = Vec::new();
    let cs: Vec<char> = s.chars().collect();
    let mut i = 0;
    while i < cs.len() {
        let c = cs[i];
        if c.is_whitespace() {
            i += 1;
        } else if c.is_ascii_alphabetic() || c == '_' {
            let st = i;
            while i < cs.len() && (cs[i].is_ascii_alphanumeric() || cs[i] == '_') {
                i += 1;
            }
            out.push(Tok::Name(cs[st..i].iter().collect()));
        } else if c.is_ascii_digit() || c == '.' {
            let st = i;
            while i < cs.len() && (cs[i].is_ascii_digit() || cs[i] == '.') {
                i += 1;
            }
            let t: String = cs[st..i].iter().collect();
            out.push(Tok::Num(
                t.parse()
                    .map_err(|_| ExprError::Parse(format!("bad number `{t}`")))?,
            ));
        } else if "+-*()[],;".contains(c) {
            out.push(Tok::Sym(c));
            i += 1;
        } else {
            return Err(ExprError::Parse(format!("unexpected character `{c}`")));
        }
    }
    Ok(out)
}

struct Parser<'a> {
    toks: Vec<Tok>,
    pos: usize,
    aliases: &'a HashMap<String, String>,
    reg: &'a Registry,
    literals: &'a [Literal],
}

impl Parser<'_> {
    fn peek(&self) -> Option<&Tok> {
        self.toks.get(self.pos)
    }
    fn eat(&mut self, c: char) -> bool {
        if self.peek() == Some(&Tok::Sym(c)) {
            self.pos += 1;
            true
        } else {
            false
        }
    }
    fn expect(&mut self, c: char) -> Result<(), ExprError> {
        if self.eat(c) {
            Ok(())
        } else {
            Err(ExprError::Parse(format!(
                "expected `{c}` at token {}",
                self.pos
            )))
        }
    }
    fn expr(&mut self) -> Result<MatNode, ExprError> {
        let mut lhs = self.term()?;
        loop {
            if self.eat('+') {
                lhs = MatNode::Add(Box::new(lhs), Box::new(self.term()?));
            } else if self.eat('-') {
                lhs = MatNode::Sub(Box::new(lhs), Box::new(self.term()?));
            } else {
                return Ok(lhs);
            }
        }
    }
    fn term(&mut self) -> Result<MatNode, ExprError> {
        let mut lhs = self.unary()?;
        while self.eat('*') {
            lhs = MatNode::Mul(Box::new(lhs), Box::new(self.unary()?));
        }
        Ok(lhs)
    }
    fn unary(&mut self) -> Result<MatNode, ExprError> {
        if self.eat('-') {
            Ok(MatNode::Neg(Box::new(self.unary()?)))
        } else {
            self.primary()
        }
    }
    fn primary(&mut self) -> Result<MatNode, ExprError> {
        match self.toks.get(self.pos).cloned() {
            Some(Tok::Num(v)) => {
                self.pos += 1;
                Ok(MatNode::Number(v))
            }
            Some(Tok::Sym('(')) => {
                self.pos += 1;
                let e = self.expr()?;
                self.expect(')')?;
                Ok(e)
            }
            Some(Tok::Sym('[')) => {
                self.pos += 1;
                let mut rows = vec![vec![self.expr()?]];
                loop {
                    if self.eat(',') {
                        let e = self.expr()?;
                        if let Some(r) = rows.last_mut() {
                            r.push(e);
                        }
                    } else if self.eat(';') {
                        rows.push(vec![self.expr()?]);
                    } else {
                        self.expect(']')?;
                        return Ok(MatNode::Block(rows));
                    }
                }
            }
            Some(Tok::Name(n)) => {
                self.pos += 1;
                if n == "inv" {
                    self.expect('(')?;
                    let e = self.expr()?;
                    self.expect(')')?;
                    return Ok(MatNode::Inv(Box::new(e)));
                }
                let n = self.aliases.get(&n).cloned().unwrap_or(n);
                let reg = self.reg;
                let gains = |f: &str| reg.family(f).map(|f| MatNode::Diag(f.offset, f.len()));
                match n.as_str() {
                    "I" => return Ok(MatNode::Identity(reg.dof())),
                    "Z" => return Ok(MatNode::Zero(reg.dof())),
                    _ => {}
                }
                let gain = match n.as_str() {
                    "Kp" => gains("kp"),
                    "Kv" => gains("kv"),
                    _ => None,
                };
                if let Some(g) = gain {
                    return Ok(g);
                }
                if let Some(l) = self.literals.iter().find(|l| l.name == n) {
                    return Ok(MatNode::Literal(l.clone()));
                }
                if let Some(f) = reg.family(&n) {
                    return Ok(MatNode::Family {
                        name: n,
                        rows: f.rows,
                        cols: f.cols,
                        offset: f.offset,
                    });
                }
                if let Some(q) = reg.quantity(&n) {
                    return Ok(MatNode::Family {
                        name: n,
                        rows: 1,
                        cols: 1,
                        offset: q,
                    });
                }
                Err(ExprError::UnknownSymbol(n))
            }
            other => Err(ExprError::Parse(format!("unexpected token {other:?}"))),
        }
    }
}

impl MatExpr {
    /// Parses a matrix expression over the families and quantities of `reg` and the named
    /// matrices `literals`.
    pub fn parse(
        text: &str,
        aliases: &HashMap<String, String>,
        reg: &Registry,
        literals: &[Literal],
    ) -> Result<MatExpr, ExprError> {
        let mut p = Parser {
            toks: tokenize(text)?,
            pos: 0,
            aliases,
            reg,
            literals,
        };
        let root = p.expr()?;
        if p.pos != p.toks.len() {
            return Err(ExprError::Parse(format!(
                "trailing input at token {}",
                p.pos
            )));
        }
        Ok(MatExpr {
            text: text.to_string(),
            root,
        })
    }

    /// Quantities the expression reads (for binding checks).
    pub fn symbols(&self) -> Vec<usize> {
        fn walk(n: &MatNode, out: &mut Vec<usize>) {
            match n {
                MatNode::Family {
                    rows, cols, offset, ..
                } => out.extend(*offset..offset + rows * cols),
                MatNode::Diag(o, n) => out.extend(*o..o + n),
                MatNode::Literal(l) => {
                    out.extend(l.entries.iter().flat_map(|e| e.symbols().iter().copied()));
                }
                MatNode::Neg(a) | MatNode::Inv(a) => walk(a, out),
                MatNode::Add(a, b) | MatNode::Sub(a, b) | MatNode::Mul(a, b) => {
                    walk(a, out);
                    walk(b, out);
                }
                MatNode::Block(rows) => rows.iter().flatten().for_each(|x| walk(x, out)),
                _ => {}
            }
        }
        let mut v = Vec::new();
        walk(&self.root, &mut v);
        v
    }

    /// Evaluates with quantity values from `value`.
    pub fn eval_with(
        &self,
        value: &mut dyn FnMut(usize) -> f64,
    ) -> Result<DMatrix<f64>, ExprError> {
        eval_node(&self.root, value)
    }
}

fn is_scalar(m: &DMatrix<f64>) -> bool {
    m.nrows() == 1 && m.ncols() == 1
}

fn eval_node(n: &MatNode, value: &mut dyn FnMut(usize) -> f64) -> Result<DMatrix<f64>, ExprError> {
    Ok(match n {
        MatNode::Family {
            rows, cols, offset, ..
        } => DMatrix::from_fn(*rows, *cols, |r, c| value(offset + r * cols + c)),
        MatNode::Number(v) => DMatrix::from_element(1, 1, *v),
        MatNode::Literal(l) => {
            let mut m = DMatrix::zeros(l.rows, l.cols);
            for r in 0..l.rows {
                for c in 0..l.cols {
                    m[(r, c)] = l.entries[r * l.cols + c].eval_with(&mut *value);
                }
            }
            m
        }
        MatNode::Identity(n) => DMatrix::identity(*n, *n),
        MatNode::Zero(n) => DMatrix::zeros(*n, *n),
        MatNode::Diag(o, n) => {
            let mut m = DMatrix::zeros(*n, *n);
            for i in 0..*n {
                m[(i, i)] = value(o + i);
            }
            m
        }
        MatNode::Neg(a) => -eval_node(a, value)?,
        MatNode::Add(a, b) | MatNode::Sub(a, b) => {
            let x = eval_node(a, value)?;
            let y = eval_node(b, value)?;
            if x.shape() != y.shape() {
                return Err(ExprError::Shape(format!(
                    "{:?} ± {:?}",
                    x.shape(),
                    y.shape()
                )));
            }
            if matches!(n, MatNode::Add(..)) {
                x + y
            } else {
                x - y
            }
        }
        MatNode::Mul(a, b) => {
            let x = eval_node(a, value)?;
            let y = eval_node(b, value)?;
            if is_scalar(&x) {
                y * x[(0, 0)]
            } else if is_scalar(&y) {
                x * y[(0, 0)]
            } else if x.ncols() == y.nrows() {
                x * y
            } else {
                return Err(ExprError::Shape(format!(
                    "{:?} * {:?}",
                    x.shape(),
                    y.shape()
                )));
            }
        }
        MatNode::Inv(a) => {
            let x = eval_node(a, value)?;
            if x.nrows() != x.ncols() {
                return Err(ExprError::Shape(format!("inv of {:?}", x.shape())));
            }
            let n = x.nrows();
            x.try_inverse()
                .unwrap_or_else(|| DMatrix::from_element(n, n, f64::NAN))
        }
        MatNode::Block(rows) => {
            let mut blocks = Vec::new();
            for r in rows {
                let mut row = Vec::new();
                for b in r {
                    row.push(eval_node(b, value)?);
                }
                blocks.push(row);
            }
            let heights: Vec<usize> = blocks.iter().map(|r| r[0].nrows()).collect();
            let width: usize = blocks[0].iter().map(|b| b.ncols()).sum();
            for (r, h) in blocks.iter().zip(&heights) {
                if r.iter().any(|b| b.nrows() != *h)
                    || r.iter().map(|b| b.ncols()).sum::<usize>() != width
                {
                    return Err(ExprError::Shape("blocks do not line up".into()));
                }
            }
            let mut m = DMatrix::zeros(heights.iter().sum(), width);
            let mut r0 = 0;
            for (r, h) in blocks.iter().zip(&heights) {
                let mut c0 = 0;
                for b in r {
                    m.view_mut((r0, c0), b.shape()).copy_from(b);
                    c0 += b.ncols();
                }
                r0 += h;
            }
            m
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn none() -> HashMap<String, String> {
        HashMap::new()
    }

    #[test]
    fn scalar_expressions_resolve_symbols_and_aliases() {
        let reg = Registry::get();
        let e = Expr::parse("m1*k1^2 + I1", &none(), reg).expect("parses");
        let mut v = vec![0.0; reg.len()];
        for (n, x) in [("m1", 2.0), ("k1", 3.0), ("I1", 0.5)] {
            v[reg.quantity(n).expect("known")] = x;
        }
        // 2·9 + 0.5, exact in binary floating point.
        assert!((e.eval(&v) - 18.5).abs() < 1e-15);
        assert_eq!(
            Expr::parse("m7", &none(), reg).err(),
            Some(ExprError::UnknownSymbol("m7".into()))
        );
        let al: HashMap<String, String> = [("J".to_string(), "M11".to_string())].into();
        assert!(Expr::parse("J + 1", &al, reg).is_ok());
    }

    #[test]
    fn matrix_blocks_products_and_inverses() {
        let e = MatExpr::parse("[Z, I; -inv(2*I)*I, Z]", &none(), Registry::get(), &[])
            .expect("parses");
        let m = e.eval_with(&mut |_| 0.0).expect("evaluates");
        assert_eq!(m.shape(), (10, 10));
        for i in 0..5 {
            // inv(2 I) = I/2 exactly.
            assert!((m[(i, 5 + i)] - 1.0).abs() < 1e-15);
            assert!((m[(5 + i, i)] + 0.5).abs() < 1e-15);
        }
        assert!(matches!(
            MatExpr::parse("M*foot", &none(), Registry::get(), &[])
                .map(|e| e.eval_with(&mut |_| 1.0)),
            Ok(Err(ExprError::Shape(_)))
        ));
        assert!(matches!(
            MatExpr::parse("M + ", &none(), Registry::get(), &[]),
            Err(ExprError::Parse(_))
        ));
        assert!(matches!(
            MatExpr::parse("Q*M", &none(), Registry::get(), &[]),
            Err(ExprError::UnknownSymbol(_))
        ));
    }
}
