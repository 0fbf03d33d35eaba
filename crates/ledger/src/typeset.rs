//! The claims as typeset formulas: LaTeX and MathML of every printed and corrected expression
//! (as written, `symbolic::typeset`) and of every generated correction (the normal form laid
//! out in the paper's style, `symbolic::print`), in the paper's notation.

use serde::Serialize;
use symbolic::print::{self, Names, Style};
use symbolic::typeset::{self, parse_syntax};

use crate::data::{Auxiliary, Body};

/// One formula, typeset.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Math {
    /// LaTeX, math mode, without delimiters.
    pub latex: String,
    /// One `<math>` element (presentation MathML).
    pub mathml: String,
}

/// MathML `base` with subscript `index` (both markup).
pub(crate) fn sub(base: &str, index: &str) -> String {
    format!("<msub>{base}<mrow>{index}</mrow></msub>")
}

/// MathML `base` with `dots` (0, 1 or 2) dots above: a velocity, an acceleration.
pub(crate) fn dotted(base: &str, dots: usize) -> String {
    let accent = ["", "˙", "¨"][dots];
    if dots == 0 {
        base.to_string()
    } else {
        format!("<mover accent=\"true\">{base}<mo>{accent}</mo></mover>")
    }
}

/// The paper's notation for the symbols of a claims file: `th1` θ1, `dth1` θ̇1, `th1d` θ1,d,
/// `ddth1d` θ̈1,d, `dG5_dth5` ∂G5/∂θ5, `th10` θ1,0, `th1f` θ1,f, `U1eq` U1,eq, `h_t` h(t),
/// `s_t` s(t), `H_1` H1, `kp1` kp,1, `t0` t0, the matrix symbols (`thd` θd, `dG_dth` ∂G/∂θ,
/// `Z` 0), Greek names (`alpha` α); any other name is its base with the trailing digits as
/// a subscript (`M14` M₁₄).
pub fn names() -> Names {
    let theta = "<mi>θ</mi>";
    let mut n = Names::default()
        .glyph("th", "θ", "\\theta")
        .velocity_prefix("d");
    for i in 1..=5 {
        for (dots, prefix, lx) in [
            (0, "", "\\theta"),
            (1, "d", "\\dot{\\theta}"),
            (2, "dd", "\\ddot{\\theta}"),
        ] {
            n = n.whole(
                &format!("{prefix}th{i}d"),
                &format!("{prefix}θ{i},d"),
                &format!("{lx}_{{{i},d}}"),
                &sub(
                    &dotted(theta, dots),
                    &format!("<mn>{i}</mn><mo>,</mo><mi>d</mi>"),
                ),
            );
        }
        for j in 1..=5 {
            n = n.whole(
                &format!("dG{i}_dth{j}"),
                &format!("∂G{i}/∂θ{j}"),
                &format!("\\frac{{\\partial G_{{{i}}}}}{{\\partial \\theta_{{{j}}}}}"),
                &format!(
                    "<mfrac><mrow><mo>∂</mo>{}</mrow><mrow><mo>∂</mo>{}</mrow></mfrac>",
                    sub("<mi>G</mi>", &format!("<mn>{i}</mn>")),
                    sub(theta, &format!("<mn>{j}</mn>"))
                ),
            );
        }
        n = n.whole(
            &format!("H_{i}"),
            &format!("H{i}"),
            &format!("H_{{{i}}}"),
            &sub("<mi>H</mi>", &format!("<mn>{i}</mn>")),
        );
        for (k, letter) in [("kp", "p"), ("kv", "v")] {
            n = n.whole(
                &format!("{k}{i}"),
                &format!("k{letter},{i}"),
                &format!("k_{{{letter},{i}}}"),
                &sub(
                    "<mi>k</mi>",
                    &format!("<mi>{letter}</mi><mo>,</mo><mn>{i}</mn>"),
                ),
            );
        }
    }
    for (name, text, latex, mathml) in [
        (
            "th10",
            "θ1,0",
            "\\theta_{1,0}",
            sub(theta, "<mn>1</mn><mo>,</mo><mn>0</mn>"),
        ),
        (
            "th1f",
            "θ1,f",
            "\\theta_{1,f}",
            sub(theta, "<mn>1</mn><mo>,</mo><mi>f</mi>"),
        ),
        (
            "U1eq",
            "U1,eq",
            "U_{1,\\mathrm{eq}}",
            sub("<mi>U</mi>", "<mn>1</mn><mo>,</mo><mi>eq</mi>"),
        ),
        ("t0", "t0", "t_{0}", sub("<mi>t</mi>", "<mn>0</mn>")),
        ("tf", "tf", "t_{f}", sub("<mi>t</mi>", "<mi>f</mi>")),
        (
            "h_t",
            "h(t)",
            "h(t)",
            "<mrow><mi>h</mi><mo>(</mo><mi>t</mi><mo>)</mo></mrow>".into(),
        ),
        (
            "s_t",
            "s(t)",
            "s(t)",
            "<mrow><mi>s</mi><mo>(</mo><mi>t</mi><mo>)</mo></mrow>".into(),
        ),
        ("th", "θ", "\\theta", theta.into()),
        ("dth", "θ̇", "\\dot{\\theta}", dotted(theta, 1)),
        ("thd", "θd", "\\theta_{d}", sub(theta, "<mi>d</mi>")),
        (
            "dthd",
            "θ̇d",
            "\\dot{\\theta}_{d}",
            sub(&dotted(theta, 1), "<mi>d</mi>"),
        ),
        (
            "ddthd",
            "θ̈d",
            "\\ddot{\\theta}_{d}",
            sub(&dotted(theta, 2), "<mi>d</mi>"),
        ),
        ("Kp", "Kp", "K_{p}", sub("<mi>K</mi>", "<mi>p</mi>")),
        ("Kv", "Kv", "K_{v}", sub("<mi>K</mi>", "<mi>v</mi>")),
        (
            "dG_dth",
            "∂G/∂θ",
            "\\frac{\\partial G}{\\partial \\theta}",
            format!(
                "<mfrac><mrow><mo>∂</mo><mi>G</mi></mrow><mrow><mo>∂</mo>{theta}</mrow></mfrac>"
            ),
        ),
        ("Z", "0", "0", "<mn>0</mn>".into()),
    ] {
        n = n.whole(name, text, latex, &mathml);
    }
    n
}

/// `names` with every auxiliary that has a `symbol` printed as it (`Qp` as Q⁺): a name
/// the claims file defines prints as the claims file says.
pub fn with_symbols(names: Names, auxiliary: &[Auxiliary]) -> Names {
    auxiliary.iter().fold(names, |n, a| match &a.symbol {
        Some(g) => n.whole(&a.id, &g.text, &g.latex, &g.mathml),
        None => n,
    })
}

/// Rows of a target of `shape` from its entries (row-major).
fn rows<T: Clone>(entries: &[T], shape: (usize, usize)) -> Vec<Vec<T>> {
    let cols = shape.1.max(1);
    entries.chunks(cols).map(<[T]>::to_vec).collect()
}

/// A body as written (printed or corrected): one formula, or the matrix of its entries.
pub fn body(body: &Body, shape: (usize, usize)) -> Result<Math, symbolic::Error> {
    body_in(body, shape, &names())
}

/// [`body`] with the symbols printed by `names`.
pub fn body_in(body: &Body, shape: (usize, usize), names: &Names) -> Result<Math, symbolic::Error> {
    let texts: Vec<&str> = match body {
        Body::Entries(es) => es.iter().map(|e| e.text.as_str()).collect(),
        Body::Matrix(m) => vec![m.text.as_str()],
    };
    written_in(&texts, shape, names)
}

/// Entries as written (exmex text, typeset without normalising) with the symbols printed by
/// `names`: one formula, or the matrix of the entries of a target of `shape`.
pub fn written_in(
    texts: &[&str],
    shape: (usize, usize),
    names: &Names,
) -> Result<Math, symbolic::Error> {
    let shape = if texts.len() == 1 { (1, 1) } else { shape };
    let trees = texts
        .iter()
        .map(|t| parse_syntax(t))
        .collect::<Result<Vec<_>, _>>()?;
    let latex: Vec<String> = trees.iter().map(|t| t.latex(names)).collect();
    let mathml: Vec<String> = trees.iter().map(|t| t.mathml(names)).collect();
    Ok(Math {
        latex: typeset::matrix_latex(&rows(&latex, shape)),
        mathml: typeset::math_element(&typeset::matrix_mathml(&rows(&mathml, shape))),
    })
}

/// Generated entries (exmex text in the paper's layout, as [`crate::exact::entries`] writes
/// them), laid out again from their normal form.
pub fn generated(entries: &[String], shape: (usize, usize)) -> Result<Math, symbolic::Error> {
    generated_in(entries, shape, &names(), &crate::exact::style())
}

/// [`generated`] with the symbols printed by `names`, laid out in `style`.
pub fn generated_in(
    entries: &[String],
    shape: (usize, usize),
    names: &Names,
    style: &Style,
) -> Result<Math, symbolic::Error> {
    let nodes = entries
        .iter()
        .map(|e| symbolic::parse(e).map(|x| print::layout(&x, style)))
        .collect::<Result<Vec<_>, _>>()?;
    let shape = if nodes.len() == 1 { (1, 1) } else { shape };
    let latex: Vec<String> = nodes.iter().map(|n| print::latex(n, names)).collect();
    let mathml: Vec<String> = nodes
        .iter()
        .map(|n| print::mathml_fragment(n, names))
        .collect();
    Ok(Math {
        latex: typeset::matrix_latex(&rows(&latex, shape)),
        mathml: typeset::math_element(&typeset::matrix_mathml(&rows(&mathml, shape))),
    })
}
