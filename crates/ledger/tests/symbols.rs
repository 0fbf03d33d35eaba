//! Printed symbols: an `[[auxiliary]]`'s `symbol` key (Goswami's `Qp` as Q⁺) is read,
//! validated and used wherever the name appears in a typeset formula; a bad one stops loading
//! with a one-line error naming the key. A robot file's own names print from the file: the
//! state vectors as θ, θ̇, the state before an impact with a superscript − at heel strike.

use std::path::{Path, PathBuf};

use ledger::{LedgerError, RobotLedger};
use model::spec::RobotSpec;

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn compass() -> RobotSpec {
    model::robot_file::load(root().join("robots/compass-gait.toml")).expect("shipped robot file")
}

/// A claims file with the auxiliary `Qp` (its `symbol` line given) and a claim naming it.
fn with_symbol(symbol_line: &str) -> String {
    format!(
        r#"
[[auxiliary]]
id = "Qp"
{symbol_line}
expr = [["m*b^2", "0"], ["0", "m*b^2"]]

[[claim]]
id = "uses_Qp"
equation = "Qp dq"
target = "dq_plus"
form = "matrix"
at = "heel_strike"
printed = "inv(Qp) * Qp * dq_plus"

[[claim]]
id = "at_random"
equation = "M dq"
target = "H"
form = "matrix"
printed = "C * dq"
"#
    )
}

fn printed_math(l: &RobotLedger, id: &str) -> ledger::typeset::Math {
    let rep = l.check();
    let c = rep.claims.iter().find(|c| c.id == id).expect("claim");
    c.printed_math.clone().expect("typeset")
}

#[test]
fn an_auxiliarys_symbol_prints_wherever_its_name_does() {
    let spec = compass();
    let l =
        RobotLedger::from_str(&with_symbol("symbol = \"Q^+\""), "s.toml", &spec).expect("loads");
    assert!(l.errors().is_empty(), "{:?}", l.errors());
    let aux = &l.auxiliary()[0];
    assert_eq!(aux.symbol.as_ref().map(|g| g.latex.as_str()), Some("Q^{+}"));
    let m = printed_math(&l, "uses_Qp");
    // Both occurrences, the inverse braced (TeX refuses a double superscript); the state
    // after the impact with a superscript +.
    assert_eq!(m.latex, "{Q^{+}}^{-1} \\, Q^{+} \\, \\dot{\\theta}^{+}");
    let doc = roxmltree::Document::parse(&m.mathml).unwrap_or_else(|e| panic!("{e}: {}", m.mathml));
    let msup = doc
        .descendants()
        .filter(|n| n.tag_name().name() == "msup")
        .count();
    // Q⁺ twice, its inverse, θ̇⁺.
    assert_eq!(msup, 4, "{}", m.mathml);
    // Without the key the name prints by the default rule, as before.
    let plain = RobotLedger::from_str(&with_symbol(""), "s.toml", &spec).expect("loads");
    assert!(plain.auxiliary()[0].symbol.is_none());
    assert_eq!(
        printed_math(&plain, "uses_Qp").latex,
        "\\mathit{Qp}^{-1} \\, \\mathit{Qp} \\, \\dot{\\theta}^{+}"
    );
}

#[test]
fn the_robot_files_names_print_from_the_file() {
    let spec = compass();
    let l = RobotLedger::from_str(&with_symbol(""), "s.toml", &spec).expect("loads");
    // At random states q̇ is θ̇ (every coordinate of the compass gait is a θ).
    assert_eq!(printed_math(&l, "at_random").latex, "C \\, \\dot{\\theta}");
    // At heel strike the state read is the one before the impact.
    let text = r#"
[[claim]]
id = "relabelling"
equation = "θ⁺ = (θs⁻, θns⁻)"
target = "q_plus"
at = "heel_strike"
printed = ["thns", "ths + 0*dths"]
"#;
    let l = RobotLedger::from_str(text, "s.toml", &spec).expect("loads");
    let m = printed_math(&l, "relabelling");
    assert_eq!(
        m.latex,
        "\\begin{bmatrix}\\theta_{ns}^{-} \\\\ \\theta_{s}^{-} + 0 \\, \\dot{\\theta}_{s}^{-}\\end{bmatrix}"
    );
    assert!(
        m.mathml.contains(
            "<msubsup><mi>θ</mi><mrow><mi>ns</mi></mrow><mrow><mo>−</mo></mrow></msubsup>"
        ),
        "{}",
        m.mathml
    );
    roxmltree::Document::parse(&m.mathml).unwrap_or_else(|e| panic!("{e}: {}", m.mathml));
}

/// The error of a claims file, which must fail to load with a `symbol` error.
fn symbol_error(text: &str) -> String {
    match RobotLedger::from_str(text, "bad.toml", &compass()) {
        Err(e @ LedgerError::Symbol { .. }) => e.to_string(),
        Err(e) => panic!("another error: {e}"),
        Ok(_) => panic!("loaded: {text}"),
    }
}

#[test]
fn a_bad_symbol_stops_loading_and_names_the_key() {
    for (line, says) in [
        (
            "symbol = \"\"",
            "symbol: is empty; give the name's printed form",
        ),
        ("symbol = \"  \"", "symbol: is empty"),
        (
            "symbol = 3",
            "must be a string of LaTeX (e.g. \"Q^{+}\"), found integer",
        ),
        (
            "symbol = \"Q⁺\"",
            "\"Q⁺\" does not parse at character 1: unexpected `⁺`",
        ),
        ("symbol = '\\frac{Q}{2}'", "unknown command `\\frac`"),
        ("symbol = \"Q^{+\"", "a script needs an item"),
    ] {
        let e = symbol_error(&with_symbol(line));
        assert!(
            e.starts_with("bad.toml:2: auxiliary `Qp`: symbol: "),
            "{line}: {e}"
        );
        assert!(e.contains(says), "{line}: {e}");
        assert!(!e.contains('\n'), "one line: {e}");
    }
    // A claim is no name of the formulas: it has no symbol to give.
    let e = symbol_error(
        r#"
[[claim]]
id = "M11"
symbol = "M_{11}"
equation = "M(θ)"
target = "M22"
printed = "m*b^2"
"#,
    );
    assert!(
        e.starts_with("bad.toml:2: claim `M11`: symbol: a claim defines no name"),
        "{e}"
    );
}

/// The five-link ledger reads the key the same way.
#[test]
fn the_five_link_ledger_reads_the_key_too() {
    let text = r#"
[[auxiliary]]
id = "V_geom"
symbol = "V_{\\mathrm{geom}}"
expr = "m1*g*l1*sin(th1)"
"#;
    let l = ledger::Ledger::from_str(text, "five.toml").expect("loads");
    assert_eq!(
        l.auxiliary()[0].symbol.as_ref().map(|g| g.latex.as_str()),
        Some("V_{\\mathrm{geom}}")
    );
    match ledger::Ledger::from_str(&text.replace("V_{\\\\mathrm{geom}}", ""), "five.toml") {
        Err(e @ LedgerError::Symbol { .. }) => {
            assert!(
                e.to_string().contains("auxiliary `V_geom`: symbol: "),
                "{e}"
            );
        }
        other => panic!("{other:?}"),
    }
}
