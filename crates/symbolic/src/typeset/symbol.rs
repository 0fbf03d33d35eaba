//! A name's printed symbol, given in LaTeX (`Q^{+}`, `\dot\theta^{-}`, `U_{1,\mathrm{eq}}`),
//! read into the three forms a [`Glyph`] holds: plain text, LaTeX and MathML.
//!
//! Identifiers of the formulas stay ASCII (they are parsed); how one prints comes from data,
//! in LaTeX, the notation papers are written in. So that the LaTeX compiles and the MathML is
//! well formed, only a symbol's notation is accepted, not LaTeX at large:
//!
//! ```text
//! symbol := base scripts          scripts := at most one `_` and one `^`, in either order
//! base   := letter | greek | accent arg | font{letters and digits}
//! arg    := letter | greek | {base}
//! script := item | {item item …}  item := letter | digit | + | - | , | greek | font{…}
//! accent := \dot \ddot \hat \bar \tilde \vec      font := \mathrm \mathit \mathbf
//! greek  := \alpha … \omega, \varepsilon \vartheta \varpi \varrho \varsigma \varphi,
//!           \Gamma \Delta \Theta \Lambda \Xi \Pi \Sigma \Upsilon \Phi \Psi \Omega
//! ```
//!
//! Spaces between tokens are ignored. The LaTeX is written back in one form (`\dot\theta^-`
//! becomes `\dot{\theta}^{-}`); the text form prints a subscript as plain characters (as
//! papers type `θs`) and a superscript in superscript characters where Unicode has them
//! (`Q⁺`).

use crate::error::Error;
use crate::print::Glyph;

/// The Greek letters a symbol may use: LaTeX command, character.
const GREEK: [(&str, char); 41] = [
    ("alpha", 'α'),
    ("beta", 'β'),
    ("gamma", 'γ'),
    ("delta", 'δ'),
    ("epsilon", 'ϵ'),
    ("varepsilon", 'ε'),
    ("zeta", 'ζ'),
    ("eta", 'η'),
    ("theta", 'θ'),
    ("vartheta", 'ϑ'),
    ("iota", 'ι'),
    ("kappa", 'κ'),
    ("lambda", 'λ'),
    ("mu", 'μ'),
    ("nu", 'ν'),
    ("xi", 'ξ'),
    ("pi", 'π'),
    ("varpi", 'ϖ'),
    ("rho", 'ρ'),
    ("varrho", 'ϱ'),
    ("sigma", 'σ'),
    ("varsigma", 'ς'),
    ("tau", 'τ'),
    ("upsilon", 'υ'),
    ("phi", 'ϕ'),
    ("varphi", 'φ'),
    ("chi", 'χ'),
    ("psi", 'ψ'),
    ("omega", 'ω'),
    ("Gamma", 'Γ'),
    ("Delta", 'Δ'),
    ("Theta", 'Θ'),
    ("Lambda", 'Λ'),
    ("Xi", 'Ξ'),
    ("Pi", 'Π'),
    ("Sigma", 'Σ'),
    ("Upsilon", 'Υ'),
    ("Phi", 'Φ'),
    ("Psi", 'Ψ'),
    ("Omega", 'Ω'),
    ("ell", 'ℓ'),
];

/// The accents: LaTeX command, combining character (text), MathML accent character.
const ACCENTS: [(&str, char, char); 6] = [
    ("dot", '\u{307}', '˙'),
    ("ddot", '\u{308}', '¨'),
    ("hat", '\u{302}', '^'),
    ("bar", '\u{304}', '¯'),
    ("tilde", '\u{303}', '˜'),
    ("vec", '\u{20d7}', '→'),
];

/// The font commands: LaTeX command, MathML `mathvariant`.
const FONTS: [(&str, &str); 3] = [
    ("mathrm", "normal"),
    ("mathit", "italic"),
    ("mathbf", "bold"),
];

/// What a symbol may be, for messages.
const EXPECTED: &str = "a symbol is a letter, a Greek letter (\\theta), an accent (\\dot, \\ddot, \\hat, \\bar, \\tilde, \\vec) or a font (\\mathrm, \\mathit, \\mathbf) with an optional subscript _{...} and superscript ^{...} of letters, digits, +, - and commas";

/// Reads a symbol's LaTeX (see the module docs). An empty text, anything outside the
/// notation (an unknown command, a non-ASCII character, a bracket that does not close, a
/// second subscript) is [`Error::Syntax`] with its character position.
pub fn symbol(latex: &str) -> Result<Glyph, Error> {
    let mut r = Reader {
        chars: latex.chars().collect(),
        pos: 0,
    };
    r.skip_spaces();
    if r.at_end() {
        return Err(err(0, &format!("the symbol is empty; {EXPECTED}")));
    }
    let base = r.base()?;
    let (mut sub, mut sup): (Option<Vec<Item>>, Option<Vec<Item>>) = (None, None);
    loop {
        r.skip_spaces();
        let at = r.pos;
        let slot = match r.next() {
            None => break,
            Some('_') => &mut sub,
            Some('^') => &mut sup,
            Some(c) => {
                return Err(err(
                    at,
                    &format!("unexpected `{c}` after the symbol's base; {EXPECTED}"),
                ));
            }
        };
        if slot.is_some() {
            return Err(err(at, "a second script of the same kind"));
        }
        *slot = Some(r.script()?);
    }
    Ok(glyph(&base, sub.as_deref(), sup.as_deref()))
}

fn err(at: usize, message: &str) -> Error {
    Error::Syntax {
        at,
        message: message.to_string(),
    }
}

/// A symbol's base.
enum Base {
    /// A Latin letter.
    Letter(char),
    /// A Greek letter: its command and character.
    Greek(&'static str, char),
    /// An accent (index into [`ACCENTS`]) over a base.
    Accent(usize, Box<Base>),
    /// Letters and digits in a font (index into [`FONTS`]).
    Font(usize, String),
}

/// One item of a script.
enum Item {
    Letter(char),
    Digit(char),
    /// `+`, `-` or `,`.
    Mark(char),
    Greek(&'static str, char),
    Font(usize, String),
}

struct Reader {
    chars: Vec<char>,
    pos: usize,
}

impl Reader {
    fn at_end(&self) -> bool {
        self.pos >= self.chars.len()
    }

    fn peek(&self) -> Option<char> {
        self.chars.get(self.pos).copied()
    }

    fn next(&mut self) -> Option<char> {
        let c = self.peek();
        self.pos += usize::from(c.is_some());
        c
    }

    fn skip_spaces(&mut self) {
        while self.peek().is_some_and(char::is_whitespace) {
            self.pos += 1;
        }
    }

    /// The letters of a command after its `\`.
    fn command(&mut self) -> Result<(usize, String), Error> {
        let at = self.pos - 1;
        let mut name = String::new();
        while let Some(c) = self.peek().filter(char::is_ascii_alphabetic) {
            name.push(c);
            self.pos += 1;
        }
        if name.is_empty() {
            return Err(err(at, &format!("a `\\` without a command; {EXPECTED}")));
        }
        Ok((at, name))
    }

    fn expect(&mut self, want: char) -> Result<(), Error> {
        self.skip_spaces();
        let at = self.pos;
        match self.next() {
            Some(c) if c == want => Ok(()),
            Some(c) => Err(err(at, &format!("expected `{want}`, found `{c}`"))),
            None => Err(err(at, &format!("expected `{want}` before the end"))),
        }
    }

    /// `{letters and digits}` after a font command.
    fn font_text(&mut self) -> Result<String, Error> {
        self.expect('{')?;
        let at = self.pos;
        let mut text = String::new();
        while let Some(c) = self.peek().filter(char::is_ascii_alphanumeric) {
            text.push(c);
            self.pos += 1;
        }
        if text.is_empty() {
            return Err(err(at, "a font takes letters or digits"));
        }
        self.expect('}')?;
        Ok(text)
    }

    fn base(&mut self) -> Result<Base, Error> {
        self.skip_spaces();
        let at = self.pos;
        match self.next() {
            Some(c) if c.is_ascii_alphabetic() => Ok(Base::Letter(c)),
            Some('\\') => {
                let (at, name) = self.command()?;
                if let Some(&(cmd, ch)) = GREEK.iter().find(|(g, _)| *g == name) {
                    return Ok(Base::Greek(cmd, ch));
                }
                if let Some(k) = ACCENTS.iter().position(|a| a.0 == name) {
                    return Ok(Base::Accent(k, Box::new(self.accent_arg()?)));
                }
                if let Some(k) = FONTS.iter().position(|f| f.0 == name) {
                    return Ok(Base::Font(k, self.font_text()?));
                }
                Err(err(at, &format!("unknown command `\\{name}`; {EXPECTED}")))
            }
            Some(c) => Err(err(at, &format!("unexpected `{c}`; {EXPECTED}"))),
            None => Err(err(at, &format!("the symbol ends early; {EXPECTED}"))),
        }
    }

    /// An accent's argument: a letter, a Greek letter, or a braced base.
    fn accent_arg(&mut self) -> Result<Base, Error> {
        self.skip_spaces();
        if self.peek() == Some('{') {
            self.pos += 1;
            let b = self.base()?;
            self.expect('}')?;
            return Ok(b);
        }
        let at = self.pos;
        match self.base()? {
            b @ (Base::Letter(_) | Base::Greek(..)) => Ok(b),
            _ => Err(err(
                at,
                "an accent without braces takes one letter; brace a longer argument",
            )),
        }
    }

    /// A script after `_` or `^`: one item, or braced items.
    fn script(&mut self) -> Result<Vec<Item>, Error> {
        self.skip_spaces();
        if self.peek() != Some('{') {
            return Ok(vec![self.item()?]);
        }
        self.pos += 1;
        let mut items = Vec::new();
        loop {
            self.skip_spaces();
            if self.peek() == Some('}') {
                self.pos += 1;
                break;
            }
            items.push(self.item()?);
        }
        if items.is_empty() {
            return Err(err(self.pos - 1, "an empty script"));
        }
        Ok(items)
    }

    fn item(&mut self) -> Result<Item, Error> {
        self.skip_spaces();
        let at = self.pos;
        match self.next() {
            Some(c) if c.is_ascii_alphabetic() => Ok(Item::Letter(c)),
            Some(c) if c.is_ascii_digit() => Ok(Item::Digit(c)),
            Some(c @ ('+' | '-' | ',')) => Ok(Item::Mark(c)),
            Some('\\') => {
                let (at, name) = self.command()?;
                if let Some(&(cmd, ch)) = GREEK.iter().find(|(g, _)| *g == name) {
                    return Ok(Item::Greek(cmd, ch));
                }
                if let Some(k) = FONTS.iter().position(|f| f.0 == name) {
                    return Ok(Item::Font(k, self.font_text()?));
                }
                Err(err(
                    at,
                    &format!("unknown command `\\{name}` in a script; {EXPECTED}"),
                ))
            }
            Some(c) => Err(err(
                at,
                &format!("unexpected `{c}` in a script; {EXPECTED}"),
            )),
            None => Err(err(at, "a script needs an item after `_` or `^`")),
        }
    }
}

/// A MathML `<mi>`, with `mathvariant="normal"` where a single letter is upright in LaTeX
/// (capital Greek) and for a font.
fn mi(text: &str, variant: Option<&str>) -> String {
    match variant {
        Some(v) => format!("<mi mathvariant=\"{v}\">{text}</mi>"),
        None => format!("<mi>{text}</mi>"),
    }
}

fn greek_variant(ch: char) -> Option<&'static str> {
    ch.is_uppercase().then_some("normal")
}

/// (text, LaTeX, MathML) of a base.
fn base_forms(b: &Base) -> (String, String, String) {
    match b {
        Base::Letter(c) => (c.to_string(), c.to_string(), mi(&c.to_string(), None)),
        Base::Greek(cmd, ch) => (
            ch.to_string(),
            format!("\\{cmd}"),
            mi(&ch.to_string(), greek_variant(*ch)),
        ),
        Base::Accent(k, inner) => {
            let (cmd, combining, mark) = ACCENTS[*k];
            let (t, l, m) = base_forms(inner);
            (
                format!("{t}{combining}"),
                format!("\\{cmd}{{{l}}}"),
                format!("<mover accent=\"true\">{m}<mo>{mark}</mo></mover>"),
            )
        }
        Base::Font(k, text) => {
            let (cmd, variant) = FONTS[*k];
            (
                text.clone(),
                format!("\\{cmd}{{{text}}}"),
                mi(text, Some(variant)),
            )
        }
    }
}

/// Superscript characters of the marks and digits Unicode has them for.
fn superscript_char(c: char) -> Option<char> {
    const DIGITS: [char; 10] = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
    match c {
        '+' => Some('⁺'),
        '-' => Some('⁻'),
        d if d.is_ascii_digit() => d.to_digit(10).map(|k| DIGITS[k as usize]),
        _ => None,
    }
}

/// (text, LaTeX, MathML) of a script's items; `sup` picks superscript characters for the
/// text form where every item has one (else `^(...)`).
fn script_forms(items: &[Item], sup: bool) -> (String, String, String) {
    let (mut text, mut latex, mut mathml) = (String::new(), String::new(), String::new());
    let mut run = String::new();
    let mut digits = String::new();
    let flush = |run: &mut String, digits: &mut String, mathml: &mut String| {
        if !run.is_empty() {
            mathml.push_str(&mi(run, None));
            run.clear();
        }
        if !digits.is_empty() {
            mathml.push_str(&format!("<mn>{digits}</mn>"));
            digits.clear();
        }
    };
    let mut after_command = false;
    for item in items {
        match item {
            Item::Letter(c) => {
                flush(&mut String::new(), &mut digits, &mut mathml);
                run.push(*c);
                text.push(*c);
                if after_command {
                    latex.push(' ');
                }
                latex.push(*c);
                after_command = false;
            }
            Item::Digit(c) => {
                flush(&mut run, &mut String::new(), &mut mathml);
                digits.push(*c);
                text.push(*c);
                latex.push(*c);
                after_command = false;
            }
            Item::Mark(c) => {
                flush(&mut run, &mut digits, &mut mathml);
                text.push(*c);
                latex.push(*c);
                mathml.push_str(match c {
                    '-' => "<mo>−</mo>",
                    '+' => "<mo>+</mo>",
                    _ => "<mo>,</mo>",
                });
                after_command = false;
            }
            Item::Greek(cmd, ch) => {
                flush(&mut run, &mut digits, &mut mathml);
                text.push(*ch);
                latex.push_str(&format!("\\{cmd}"));
                mathml.push_str(&mi(&ch.to_string(), greek_variant(*ch)));
                after_command = true;
            }
            Item::Font(k, t) => {
                flush(&mut run, &mut digits, &mut mathml);
                let (cmd, variant) = FONTS[*k];
                text.push_str(t);
                latex.push_str(&format!("\\{cmd}{{{t}}}"));
                mathml.push_str(&mi(t, Some(variant)));
                after_command = false;
            }
        }
    }
    flush(&mut run, &mut digits, &mut mathml);
    if sup {
        text = match text
            .chars()
            .map(superscript_char)
            .collect::<Option<String>>()
        {
            Some(s) => s,
            None => format!("^({text})"),
        };
    }
    (text, latex, mathml)
}

fn glyph(base: &Base, sub: Option<&[Item]>, sup: Option<&[Item]>) -> Glyph {
    let (mut text, mut latex, base_ml) = base_forms(base);
    let sub = sub.map(|s| script_forms(s, false));
    let sup = sup.map(|s| script_forms(s, true));
    for (script, mark) in [(&sub, '_'), (&sup, '^')] {
        if let Some((t, l, _)) = script {
            text.push_str(t);
            latex.push_str(&format!("{mark}{{{l}}}"));
        }
    }
    let mathml = match (&sub, &sup) {
        (None, None) => base_ml,
        (Some((_, _, s)), None) => format!("<msub>{base_ml}<mrow>{s}</mrow></msub>"),
        (None, Some((_, _, p))) => format!("<msup>{base_ml}<mrow>{p}</mrow></msup>"),
        (Some((_, _, s)), Some((_, _, p))) => {
            format!("<msubsup>{base_ml}<mrow>{s}</mrow><mrow>{p}</mrow></msubsup>")
        }
    };
    Glyph {
        text,
        latex,
        mathml,
    }
}
