//! The exmex syntax's tokens and its precedence climbing, shared by the two readers of a
//! formula: [`crate::parse`] (straight into the normal form) and [`crate::typeset`] (a
//! syntax tree kept as written). One tokenizer and one operator grammar, so that both read
//! every text alike: binary `+ - * / ^` with exmex's priorities (`^` > `/` > `*` > `-` > `+`,
//! equal priorities from the left), decimal numbers (`.5`, `1e-3`), identifiers
//! `[A-Za-zα-ωΑ-Ω_][A-Za-zα-ωΑ-Ω_0-9]*` or `{any text}`, brackets and the ledger's block
//! punctuation `[ ] , ;`.

use num_bigint::BigInt;

use crate::error::Error;
use crate::expr::Rational;

/// A token of the exmex syntax.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Tok {
    Num(Rational),
    Ident(String),
    Op(char),
    Open,
    Close,
    /// `[`, `]`, `,` or `;` (the ledger's matrix blocks; never part of an exact expression).
    Punct(char),
}

#[derive(Clone, Debug)]
pub(crate) struct Token {
    pub(crate) tok: Tok,
    /// 0-based character position.
    pub(crate) at: usize,
    /// The source text of the token (a number as written: `3.255`).
    pub(crate) text: String,
}

pub(crate) fn syntax(at: usize, message: &str) -> Error {
    Error::Syntax {
        at,
        message: message.to_string(),
    }
}

fn is_ident_start(c: char) -> bool {
    c.is_ascii_alphabetic() || c == '_' || ('α'..='ω').contains(&c) || ('Α'..='Ω').contains(&c)
}

fn is_ident_char(c: char) -> bool {
    is_ident_start(c) || c.is_ascii_digit()
}

pub(crate) fn tokenize(text: &str) -> Result<Vec<Token>, Error> {
    let chars: Vec<char> = text.chars().collect();
    let mut out: Vec<Token> = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        let before = out.len();
        let start = i;
        tokenize_one(&chars, &mut i, &mut out)?;
        if out.len() > before
            && let Some(t) = out.last_mut()
        {
            t.text = chars[start..i].iter().collect();
        }
    }
    Ok(out)
}

/// Reads one token (or one whitespace character) at `chars[*i..]`.
fn tokenize_one(chars: &[char], pos: &mut usize, out: &mut Vec<Token>) -> Result<(), Error> {
    // The source text is filled in by `tokenize`, which knows where the token ends.
    let text = String::new();
    let mut i = *pos;
    {
        let c = chars[i];
        let at = i;
        if c.is_whitespace() {
            i += 1;
        } else if c.is_ascii_digit() || c == '.' {
            let (value, next) = number(chars, i)?;
            out.push(Token {
                tok: Tok::Num(value),
                at,
                text: text.clone(),
            });
            i = next;
        } else if is_ident_start(c) {
            let start = i;
            while i < chars.len() && is_ident_char(chars[i]) {
                i += 1;
            }
            out.push(Token {
                tok: Tok::Ident(chars[start..i].iter().collect()),
                at,
                text: text.clone(),
            });
        } else if c == '{' {
            let close = chars[i..]
                .iter()
                .position(|&d| d == '}')
                .ok_or_else(|| syntax(at, "`{` without `}`"))?;
            let name: String = chars[i + 1..i + close].iter().collect();
            if name.is_empty() {
                return Err(syntax(at, "empty `{}`"));
            }
            out.push(Token {
                tok: Tok::Ident(name),
                at,
                text: text.clone(),
            });
            i += close + 1;
        } else if "+-*/^".contains(c) {
            out.push(Token {
                tok: Tok::Op(c),
                at,
                text: text.clone(),
            });
            i += 1;
        } else if c == '(' {
            out.push(Token {
                tok: Tok::Open,
                at,
                text: text.clone(),
            });
            i += 1;
        } else if c == ')' {
            out.push(Token {
                tok: Tok::Close,
                at,
                text: text.clone(),
            });
            i += 1;
        } else if "[],;".contains(c) {
            out.push(Token {
                tok: Tok::Punct(c),
                at,
                text,
            });
            i += 1;
        } else {
            return Err(syntax(at, &format!("unexpected `{c}`")));
        }
    }
    *pos = i;
    Ok(())
}

/// A decimal number at `chars[start..]`: digits, at most one dot, an optional exponent.
fn number(chars: &[char], start: usize) -> Result<(Rational, usize), Error> {
    let mut i = start;
    let mut digits = String::new();
    let mut scale = 0i64; // digits after the dot
    let mut dot = false;
    while i < chars.len() && (chars[i].is_ascii_digit() || chars[i] == '.') {
        if chars[i] == '.' {
            if dot {
                return Err(syntax(i, "a second `.` in a number"));
            }
            dot = true;
        } else {
            digits.push(chars[i]);
            if dot {
                scale += 1;
            }
        }
        i += 1;
    }
    if digits.is_empty() {
        return Err(syntax(start, "a `.` without digits"));
    }
    let mut exponent = 0i64;
    if i < chars.len() && (chars[i] == 'e' || chars[i] == 'E') {
        let mut j = i + 1;
        let negative = j < chars.len() && chars[j] == '-';
        if j < chars.len() && (chars[j] == '-' || chars[j] == '+') {
            j += 1;
        }
        let first = j;
        while j < chars.len() && chars[j].is_ascii_digit() {
            j += 1;
        }
        if j > first {
            let text: String = chars[first..j].iter().collect();
            let e: i64 = text
                .parse()
                .ok()
                .filter(|e: &i64| *e <= 400)
                .ok_or_else(|| syntax(i, "an exponent beyond ±400"))?;
            exponent = if negative { -e } else { e };
            i = j;
        }
    }
    let mantissa: BigInt = digits.parse().expect("ASCII digits");
    let shift = exponent - scale;
    let ten = BigInt::from(10);
    let value = if shift >= 0 {
        Rational::from_integer(mantissa * num_traits::pow(ten, shift as usize))
    } else {
        Rational::new(mantissa, num_traits::pow(ten, (-shift) as usize))
    };
    Ok((value, i))
}

/// exmex's binary priorities (`FloatOpsFactory`): + 0, − 1, * 2, / 3, ^ 4.
fn priority(op: char) -> u8 {
    match op {
        '+' => 0,
        '-' => 1,
        '*' => 2,
        '/' => 3,
        _ => 4,
    }
}

/// The tokens of one text and the position of the next one to read.
pub(crate) struct Cursor {
    pub(crate) tokens: Vec<Token>,
    pub(crate) pos: usize,
}

impl Cursor {
    /// The tokens of `text`, before the first.
    pub(crate) fn new(text: &str) -> Result<Cursor, Error> {
        Ok(Cursor {
            tokens: tokenize(text)?,
            pos: 0,
        })
    }

    /// The next token, not consumed.
    pub(crate) fn peek(&self) -> Option<&Tok> {
        self.tokens.get(self.pos).map(|t| &t.tok)
    }

    /// The position of the next token (of the last one at the end), for messages.
    pub(crate) fn at(&self) -> usize {
        self.tokens
            .get(self.pos)
            .or(self.tokens.last())
            .map_or(0, |t| t.at)
    }

    /// Consumes `tok` or fails with "expected `what`".
    pub(crate) fn expect(&mut self, tok: Tok, what: &str) -> Result<(), Error> {
        if self.peek() == Some(&tok) {
            self.pos += 1;
            Ok(())
        } else {
            Err(syntax(self.at(), &format!("expected {what}")))
        }
    }
}

/// A reader of the exmex syntax: what an operand is ([`Grammar::unary`]) and what a binary
/// operator makes of two ([`Grammar::binary`]); the operators' priorities are shared
/// ([`expr`]).
pub(crate) trait Grammar {
    /// What the reader builds.
    type Node;
    /// Prefix operators and functions, then an operand, from `c`.
    fn unary(&mut self, c: &mut Cursor) -> Result<Self::Node, Error>;
    /// `lhs op rhs`.
    fn binary(&mut self, op: char, lhs: Self::Node, rhs: Self::Node) -> Result<Self::Node, Error>;
}

/// Binary operators of priority ≥ `min`, from the left.
pub(crate) fn expr<G: Grammar>(g: &mut G, c: &mut Cursor, min: u8) -> Result<G::Node, Error> {
    let mut lhs = g.unary(c)?;
    while let Some(Tok::Op(op)) = c.peek().cloned() {
        let p = priority(op);
        if p < min {
            break;
        }
        c.pos += 1;
        let rhs = expr(g, c, p + 1)?;
        lhs = g.binary(op, lhs, rhs)?;
    }
    Ok(lhs)
}

/// The whole of `text` as one expression of `g`.
pub(crate) fn read<G: Grammar>(mut g: G, text: &str) -> Result<G::Node, Error> {
    let mut c = Cursor::new(text)?;
    let e = expr(&mut g, &mut c, 0)?;
    match c.tokens.get(c.pos) {
        None => Ok(e),
        Some(t) => Err(syntax(t.at, "expected an operator or the end")),
    }
}
