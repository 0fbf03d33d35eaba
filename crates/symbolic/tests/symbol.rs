//! A name's printed symbol from its LaTeX (`symbolic::typeset::symbol`): the three forms of
//! the accepted notation, the refusals with their position, and a formula typeset with such
//! symbols (LaTeX that TeX reads, MathML that parses as XML).

use symbolic::print::{Glyph, Names};
use symbolic::typeset::{math_element, parse_syntax, symbol};

/// Parses as XML and returns the number of elements named `tag`.
fn count(xml: &str, tag: &str) -> usize {
    let doc = roxmltree::Document::parse(xml).unwrap_or_else(|e| panic!("{e}: {xml}"));
    doc.descendants()
        .filter(|n| n.tag_name().name() == tag)
        .count()
}

fn glyph(text: &str, latex: &str, mathml: &str) -> Glyph {
    Glyph {
        text: text.into(),
        latex: latex.into(),
        mathml: mathml.into(),
    }
}

#[test]
fn the_notation_of_a_symbol_in_three_forms() {
    assert_eq!(
        symbol("Q^{+}").unwrap(),
        glyph(
            "Q⁺",
            "Q^{+}",
            "<msup><mi>Q</mi><mrow><mo>+</mo></mrow></msup>"
        )
    );
    // Written back in one form: braces added, spaces dropped.
    assert_eq!(
        symbol(" \\dot\\theta ^ - ").unwrap(),
        glyph(
            "θ̇⁻",
            "\\dot{\\theta}^{-}",
            "<msup><mover accent=\"true\"><mi>θ</mi><mo>˙</mo></mover><mrow><mo>−</mo></mrow></msup>"
        )
    );
    // Both scripts (either order), letters, digits, commas and fonts inside them.
    let both = glyph(
        "θs1⁺",
        "\\theta_{s1}^{+}",
        "<msubsup><mi>θ</mi><mrow><mi>s</mi><mn>1</mn></mrow><mrow><mo>+</mo></mrow></msubsup>",
    );
    assert_eq!(symbol("\\theta_{s1}^{+}").unwrap(), both);
    assert_eq!(symbol("\\theta^+_{s1}").unwrap(), both);
    assert_eq!(
        symbol("U_{1,\\mathrm{eq}}").unwrap(),
        glyph(
            "U1,eq",
            "U_{1,\\mathrm{eq}}",
            "<msub><mi>U</mi><mrow><mn>1</mn><mo>,</mo><mi mathvariant=\"normal\">eq</mi></mrow></msub>"
        )
    );
    // A superscript without superscript characters is spelt out in the text form.
    assert_eq!(symbol("x^{ab}").unwrap().text, "x^(ab)");
    // Capital Greek is upright, as TeX sets it; a font's letters keep their variant.
    assert_eq!(
        symbol("\\Omega").unwrap().mathml,
        "<mi mathvariant=\"normal\">Ω</mi>"
    );
    assert_eq!(
        symbol("\\mathbf{q}").unwrap(),
        glyph("q", "\\mathbf{q}", "<mi mathvariant=\"bold\">q</mi>")
    );
    assert_eq!(
        symbol("\\ddot{\\hat{x}}").unwrap().latex,
        "\\ddot{\\hat{x}}"
    );
    for s in [
        "Q^{+}",
        "\\dot\\theta^{-}",
        "\\theta_{s1}^{+}",
        "U_{1,\\mathrm{eq}}",
        "\\ddot{\\hat{x}}",
        "\\vec{F}_{\\alpha b}",
    ] {
        assert_eq!(
            count(&math_element(&symbol(s).unwrap().mathml), "math"),
            1,
            "{s}"
        );
    }
    // A Greek letter followed by a letter in a script keeps a space (`\alpha b`, not `\alphab`).
    assert_eq!(symbol("F_{\\alpha b}").unwrap().latex, "F_{\\alpha b}");
}

#[test]
fn anything_else_is_refused_at_its_position() {
    for (text, at, says) in [
        ("", 0, "empty"),
        ("   ", 0, "empty"),
        ("Q⁺", 1, "unexpected `⁺`"),
        ("\\frac{a}{b}", 0, "unknown command `\\frac`"),
        ("Q^{+", 4, "a script needs an item"),
        ("Q_1_2", 3, "a second script"),
        ("Q^{}", 3, "an empty script"),
        ("QP", 1, "unexpected `P` after the symbol's base"),
        ("\\dot{Q", 6, "expected `}`"),
        ("\\mathrm{}", 8, "a font takes letters or digits"),
        ("x^{\\sin}", 3, "unknown command `\\sin` in a script"),
        ("\\", 0, "without a command"),
        ("\\dot\\mathrm{ab}", 4, "brace a longer argument"),
        ("{Q}", 0, "unexpected `{`"),
        ("Q^<", 2, "unexpected `<` in a script"),
    ] {
        match symbol(text) {
            Err(symbolic::Error::Syntax { at: got, message }) => {
                assert_eq!(got, at, "{text}: {message}");
                assert!(message.contains(says), "{text}: {message}");
            }
            other => panic!("{text}: {other:?}"),
        }
    }
}

/// Goswami's impact with `Qp`, `Qm` and `dq` given their printed symbols.
#[test]
fn a_formula_with_symbols() {
    let mut names = Names::default();
    for (name, latex) in [("Qp", "Q^{+}"), ("Qm", "Q^{-}"), ("dq", "\\dot\\theta^{-}")] {
        let g = symbol(latex).unwrap();
        names = names.whole(name, &g.text, &g.latex, &g.mathml);
    }
    let s = parse_syntax("P * inv(Qp) * Qm * P * dq").unwrap();
    // The inverse of a symbol with a superscript is braced: `Q^{+}^{-1}` is a double
    // superscript to TeX.
    assert_eq!(
        s.latex(&names),
        "P \\, {Q^{+}}^{-1} \\, Q^{-} \\, P \\, \\dot{\\theta}^{-}"
    );
    let m = math_element(&s.mathml(&names));
    assert_eq!(count(&m, "msup"), 4, "{m}");
    assert!(
        m.contains("<msup><mrow><msup><mi>Q</mi><mrow><mo>+</mo></mrow></msup></mrow><mrow><mo>−</mo><mn>1</mn></mrow></msup>"),
        "{m}"
    );
    // A power of such a symbol is braced too, as written and in the normal form's layout.
    assert_eq!(parse_syntax("Qp^2").unwrap().latex(&names), "{Q^{+}}^{2}");
    let expr = symbolic::parse("Qp^2").unwrap();
    let layout = symbolic::print::layout(&expr, &Default::default());
    assert_eq!(symbolic::print::latex(&layout, &names), "{Q^{+}}^{2}");
    assert_eq!(symbolic::print::text(&layout, &names), "Q⁺²");
    // Without symbols the names print as before.
    assert_eq!(
        s.latex(&Names::default()),
        "P \\, \\mathit{Qp}^{-1} \\, \\mathit{Qm} \\, P \\, \\mathit{dq}"
    );
}
