//! How the symbols of a robot file's claims are typeset: the file's own vocabulary
//! ([`super::vocabulary`]) in the notation a paper on that robot prints.
//!
//! The names come from the robot file, so their printed form does too, from the way the file
//! names its coordinates: a coordinate `th<index>` is θ with that index (`ths` θs, `thns`
//! θns). The vectors of the state follow the coordinates: `q`, `dq`, `ddq` are θ, θ̇, θ̈ when
//! every coordinate is such a θ, else q, q̇, q̈. The state after heel strike (`q_plus`,
//! `dq_plus` and their entries) carries a superscript + (θ⁺, θ̇s⁺); in a claim judged at heel
//! strike the state the claim reads is the one just before the impact, and its coordinates,
//! velocities, accelerations and vectors carry a superscript − (θ̇⁻, θs⁻), as papers on
//! walking write the two sides of an impact. A name the claims file defines itself (an
//! `[[auxiliary]]`) prints as its `symbol` ([`crate::typeset::with_symbols`]).

use model::spec::RobotSpec;
use symbolic::print::{Glyph, Names};

use crate::data::At;
use crate::typeset::{dotted, sub};

/// Which side of an impact a state is on: its superscript.
#[derive(Clone, Copy)]
enum Side {
    /// Just before (−).
    Before,
    /// Just after (+).
    After,
}

/// A symbol's printed parts: its base and an optional index (each as text, LaTeX, MathML).
struct Parts {
    base: Glyph,
    index: Option<Glyph>,
}

impl Parts {
    /// The symbol, with the superscript of `side` if any. Without one it is the base with
    /// its index as a subscript (`<msub>base<mrow>index</mrow></msub>`).
    fn glyph(&self, side: Option<Side>) -> Glyph {
        let (text_mark, latex_mark, mathml_mark) = match side {
            None => ("", String::new(), None),
            Some(Side::Before) => ("⁻", "^{-}".to_string(), Some("<mo>−</mo>")),
            Some(Side::After) => ("⁺", "^{+}".to_string(), Some("<mo>+</mo>")),
        };
        let b = &self.base;
        let Some(i) = &self.index else {
            return Glyph {
                text: format!("{}{text_mark}", b.text),
                latex: format!("{}{latex_mark}", b.latex),
                mathml: match mathml_mark {
                    None => b.mathml.clone(),
                    Some(m) => format!("<msup>{}<mrow>{m}</mrow></msup>", b.mathml),
                },
            };
        };
        Glyph {
            text: format!("{}{}{text_mark}", b.text, i.text),
            latex: format!("{}_{{{}}}{latex_mark}", b.latex, i.latex),
            mathml: match mathml_mark {
                None => sub(&b.mathml, &i.mathml),
                Some(m) => format!(
                    "<msubsup>{}<mrow>{}</mrow><mrow>{m}</mrow></msubsup>",
                    b.mathml, i.mathml
                ),
            },
        }
    }
}

/// θ, θ̇, θ̈ (`dots` 0, 1, 2) as a base.
fn theta(dots: usize) -> Glyph {
    Glyph {
        text: ["θ", "θ̇", "θ̈"][dots].to_string(),
        latex: ["\\theta", "\\dot{\\theta}", "\\ddot{\\theta}"][dots].to_string(),
        mathml: dotted("<mi>θ</mi>", dots),
    }
}

/// The index of a coordinate printed as θ: `ths` → `s`; `None` for any other name.
fn theta_index(coordinate: &str) -> Option<&str> {
    coordinate
        .strip_prefix("th")
        .filter(|rest| !rest.is_empty() && rest.chars().all(|ch| ch.is_ascii_alphanumeric()))
}

fn add(n: Names, name: &str, g: &Glyph) -> Names {
    n.whole(name, &g.text, &g.latex, &g.mathml)
}

/// How the symbols of a claim judged at random states are typeset: see [`names_at`].
pub fn names(spec: &RobotSpec) -> Names {
    names_at(spec, At::Random)
}

/// How a robot file's symbols are typeset in a claim judged at `at` (see the module docs):
/// a coordinate `th<index>` as θ with that index (`ths` θs; `dths` θ̇s, `ddths` θ̈s), `q`,
/// `dq`, `ddq` as θ, θ̇, θ̈ (or q, q̇, q̈), `dG_dq` as ∂G/∂θ (∂G/∂q), `dG<i>_d<coordinate>`
/// as ∂G_i/∂θs, the state after heel strike with a superscript +, and at
/// [`At::HeelStrike`] the state before it with a superscript −; a parameter of the form
/// lowercase-then-uppercase as a subscripted letter (`mH` m_H); every other name by the
/// default rule (trailing digits as a subscript, Greek names as letters).
pub fn names_at(spec: &RobotSpec, at: At) -> Names {
    let plain = Names::default()
        .glyph("th", "θ", "\\theta")
        .velocity_prefix("d");
    let mut n = plain.clone();
    let before = (at == At::HeelStrike).then_some(Side::Before);
    let coordinates = spec.coordinates();
    // Each coordinate's parts, with 0, 1 and 2 dots: θ with its index, or the default rule's
    // form of the name as a base.
    let parts = |c: &str, dots: usize| -> Parts {
        match theta_index(c) {
            Some(index) => Parts {
                base: theta(dots),
                index: Some(Glyph {
                    text: index.to_string(),
                    latex: index.to_string(),
                    mathml: format!("<mi>{index}</mi>"),
                }),
            },
            None => {
                let name = symbolic::Symbol::new(&format!("{}{c}", ["", "d", "dd"][dots]));
                Parts {
                    base: Glyph {
                        text: plain.text(&name),
                        latex: plain.latex(&name),
                        mathml: plain.mathml(&name),
                    },
                    index: None,
                }
            }
        }
    };
    for (i, c) in coordinates.iter().enumerate() {
        for (dots, prefix) in ["", "d", "dd"].into_iter().enumerate() {
            let p = parts(c, dots);
            // A name the default rule prints is left to it, unless it takes a superscript.
            if theta_index(c).is_some() || before.is_some() {
                n = add(n, &format!("{prefix}{c}"), &p.glyph(before));
            }
            if dots < 2 {
                n = add(
                    n,
                    &format!("{prefix}q_plus{}", i + 1),
                    &p.glyph(Some(Side::After)),
                );
            }
        }
    }
    // The vectors of the state, and ∂G/∂q.
    let all_theta = !coordinates.is_empty() && coordinates.iter().all(|c| theta_index(c).is_some());
    let letter = |dots: usize| Parts {
        base: if all_theta {
            theta(dots)
        } else {
            Glyph {
                text: ["q", "q̇", "q̈"][dots].to_string(),
                latex: ["q", "\\dot{q}", "\\ddot{q}"][dots].to_string(),
                mathml: dotted("<mi>q</mi>", dots),
            }
        },
        index: None,
    };
    for (dots, prefix) in ["", "d", "dd"].into_iter().enumerate() {
        n = add(n, &format!("{prefix}q"), &letter(dots).glyph(before));
        if dots < 2 {
            n = add(
                n,
                &format!("{prefix}q_plus"),
                &letter(dots).glyph(Some(Side::After)),
            );
        }
    }
    let q = letter(0).base;
    n = n.whole(
        "dG_dq",
        &format!("∂G/∂{}", q.text),
        &format!("\\frac{{\\partial G}}{{\\partial {}}}", q.latex),
        &format!(
            "<mfrac><mrow><mo>∂</mo><mi>G</mi></mrow><mrow><mo>∂</mo>{}</mrow></mfrac>",
            q.mathml
        ),
    );
    for i in 1..=spec.dof() {
        for c in &coordinates {
            let g = parts(c, 0).glyph(None);
            n = n.whole(
                &format!("dG{i}_d{c}"),
                &format!("∂G{i}/∂{}", g.text),
                &format!("\\frac{{\\partial G_{{{i}}}}}{{\\partial {}}}", g.latex),
                &format!(
                    "<mfrac><mrow><mo>∂</mo>{}</mrow><mrow><mo>∂</mo>{}</mrow></mfrac>",
                    sub("<mi>G</mi>", &format!("<mn>{i}</mn>")),
                    g.mathml
                ),
            );
        }
    }
    for p in &spec.parameters {
        let split = p
            .name
            .find(|ch: char| ch.is_ascii_uppercase())
            .filter(|&k| k > 0 && p.name[..k].chars().all(|ch| ch.is_ascii_lowercase()));
        if let Some(k) = split {
            let (base, index) = p.name.split_at(k);
            n = n.whole(
                &p.name,
                &format!("{base}{index}"),
                &format!("{base}_{{{index}}}"),
                &sub(&format!("<mi>{base}</mi>"), &format!("<mi>{index}</mi>")),
            );
        }
    }
    n
}
