//! Exact verdicts (`ledger::exact`): claims written by the test itself are judged exactly,
//! with the difference term; the data's exact verdicts agree with sampling; the data's
//! hand-written corrections equal the corrections generated from the model.
//!
//! As in `ledger.rs`, no test asserts the verdict of a paper claim.

use std::path::PathBuf;

use ledger::exact::ExactTruth;
use ledger::{Ledger, Method, SamplingOptions, Status};

fn data_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../derivations/arous-boubaker-2014")
}

/// Few points: the exact verdict does not depend on them, the sampled one agrees at any.
fn quick() -> SamplingOptions {
    SamplingOptions {
        seed: 11,
        case_points: 3,
        perturbed: 12,
    }
}

fn check(text: &str) -> ledger::LedgerReport {
    Ledger::from_str(text, "test.toml")
        .expect("parses")
        .check_with_options(&gait::Case::default(), &quick())
}

fn claim(id: &str, target: &str, printed: &str, corrected: Option<&str>) -> String {
    let mut s = format!(
        "[[claim]]\nid = \"{id}\"\nequation = \"3\"\ntarget = \"{target}\"\nprinted = \"{printed}\"\n"
    );
    if let Some(c) = corrected {
        s.push_str(&format!("corrected = \"{c}\"\n"));
    }
    s
}

#[test]
fn a_typo_is_found_exactly_with_its_difference_and_the_generated_correction() {
    // M13 from the geometry: the torso CoM is hip + k3 u(θ3), the hip l1 u(θ1) + l2 u(θ2), so
    // M13 = m3 l1 k3 cos(θ1 − θ3); the typo writes k2 for k3.
    let text = claim("good", "M13", "m3*l1*k3*cos(th1 - th3)", None)
        + &claim(
            "typo",
            "M13",
            "m3*l1*k2*cos(th1 - th3)",
            Some("m3*k3*l1*cos(th3 - th1)"),
        );
    let rep = check(&text);
    let good = &rep.claims[0];
    assert_eq!((good.method, good.status), (Method::Exact, Status::Holds));
    assert_eq!(good.difference, None);
    let typo = &rep.claims[1];
    assert_eq!(
        (typo.method, typo.status, typo.sampled_status),
        (Method::Exact, Status::Fails, Status::Fails)
    );
    // printed − true = m3 l1 (k2 − k3) cos(θ1 − θ3), in the paper's layout.
    assert_eq!(
        typo.difference.as_deref(),
        Some("m3*l1*(k2 - k3)*cos(th1 - th3)")
    );
    let generated = typo
        .generated
        .as_deref()
        .expect("generated for an exact failure");
    assert_eq!(typo.generated_entries, [generated]);
    assert_eq!(
        symbolic::parse(generated).unwrap(),
        symbolic::parse("m3*l1*k3*cos(th1 - th3)").unwrap()
    );
    assert_eq!(typo.corrected_exact_status, Some(Status::Holds));
    assert!(rep.exact_disagreements().is_empty());
}

#[test]
fn derived_symbols_are_bound_to_their_exact_truth() {
    // H_1 = Σ_j h1j θ̇j² with the true h1j (the reading of H), exact; a sign error on one term
    // is found with the difference 2 h12 θ̇2² (h12 of the model).
    let good = "h11*dth1^2 + h12*dth2^2 + h13*dth3^2 + h14*dth4^2 + h15*dth5^2";
    let bad = "h11*dth1^2 - h12*dth2^2 + h13*dth3^2 + h14*dth4^2 + h15*dth5^2";
    let rep = check(&(claim("good", "H_1", good, None) + &claim("bad", "H_1", bad, None)));
    assert_eq!(
        (rep.claims[0].method, rep.claims[0].status),
        (Method::Exact, Status::Holds)
    );
    assert_eq!(
        (rep.claims[1].method, rep.claims[1].status),
        (Method::Exact, Status::Fails)
    );
    let model = ledger::exact::model(model::Convention::Printed).unwrap();
    let h12 = ledger::exact::truth(model, "h12").unwrap();
    let expected = &h12 * &symbolic::parse("-2*dth2^2").unwrap();
    let diff = symbolic::parse(rep.claims[1].difference.as_deref().unwrap()).unwrap();
    assert_eq!(diff, expected);
    // The correction is generated in the claim's own terms: the sign of h12 θ̇2² restored,
    // nothing else changed (h21 = −h12 would do as well; the printed term is corrected).
    assert_eq!(
        rep.claims[1].generated.as_deref(),
        Some("h11*dth1^2 + h12*dth2^2 + h13*dth3^2 + h14*dth4^2 + h15*dth5^2")
    );
}

#[test]
fn outside_the_class_is_sampled() {
    let text = claim("sqrt", "M33", "sqrt((m3*k3^2 + I3)^2)", None)
        + &claim("time", "th2d", "th1d", None)
        + &claim("half", "G3", "m3*g*k3*cos(th3/2)^2*2 - m3*g*k3", None);
    let rep = check(&text);
    for c in &rep.claims {
        assert_eq!(c.method, Method::Sampled, "{}", c.id);
        assert_eq!(c.difference, None);
    }
    // sqrt of a square is M33 at every point: sampling still judges it.
    assert_eq!(rep.claims[0].status, Status::Holds);
}

/// Every exact verdict on the paper's data (printed and corrected) agrees with the sampled
/// one, and the exact class covers every entry of (1), (2) and (3): h(θ), J, M, h_ij, H, G, D,
/// and the constants of (14) built from them.
#[test]
fn the_datas_exact_verdicts_agree_with_sampling() {
    let rep = ledger::load(data_dir())
        .unwrap()
        .check_with_options(&gait::Case::default(), &quick());
    assert!(
        rep.exact_disagreements().is_empty(),
        "{:?}",
        rep.exact_disagreements()
    );
    for c in &rep.claims {
        let in_class = matches!(c.equation.as_str(), "1" | "2" | "3")
            || matches!(c.id.as_str(), "M1" | "H1" | "K" | "M2");
        assert_eq!(
            c.method == Method::Exact,
            in_class,
            "{} ({})",
            c.id,
            c.equation
        );
        if c.method == Method::Exact {
            assert_eq!(
                c.difference.is_some(),
                c.status == Status::Fails,
                "{}",
                c.id
            );
            assert_eq!(c.generated.is_some(), c.status == Status::Fails, "{}", c.id);
        }
    }
}

/// The hand-written `corrected` fields are tests of the generator: each correction in the
/// exact class equals the correction generated from the model, exactly. A correction
/// generated in the printed vocabulary (derived quantities such as M_ij, ∂G_i/∂θ_j) must equal
/// the hand-written text as an expression in those quantities, and its value must be the
/// truth; one generated as a polynomial in the parameters must be the truth itself. Lists
/// every one that does not.
#[test]
fn hand_written_corrections_equal_the_generated_ones() {
    let l = ledger::load(data_dir()).unwrap();
    let rep = l.check_with_options(&gait::Case::default(), &quick());
    let reading = gait::Reading::base();
    let model = ledger::exact::model(reading.convention).unwrap();
    let mut compared = Vec::new();
    let mut vocabulary = Vec::new();
    let mut unequal = Vec::new();
    for (c, r) in l.claims().iter().zip(&rep.claims) {
        let Some(body) = &c.corrected else { continue };
        let Ok(v) = ledger::exact::judge(c, body, model, &reading) else {
            continue;
        };
        compared.push(c.id.clone());
        if v.status != Status::Holds {
            unequal.push(format!("{}: corrected − true = {:?}", c.id, v.difference));
            continue;
        }
        let ledger::data::Body::Entries(hand) = body else {
            unequal.push(format!("{}: not entries", c.id));
            continue;
        };
        // The generated correction, read back from the report's text (what a user sees).
        let parse = |t: &str| symbolic::parse(t).ok();
        // In the printed vocabulary when every entry names a derived quantity.
        let in_vocabulary = r.generated_entries.len() == hand.len()
            && r.generated_entries.iter().all(|g| {
                parse(g).is_some_and(|e| {
                    e.symbols().iter().any(|s| {
                        let reg = ledger::registry::Registry::five_link();
                        reg.quantity(s.name())
                            .is_some_and(|q| reg.kind(q) == ledger::registry::Kind::Derived)
                    })
                })
            });
        for ((g, h), truth) in r.generated_entries.iter().zip(hand).zip(&v.truth) {
            let ok = if in_vocabulary {
                let five = ledger::exact::FiveLink {
                    model,
                    reading: &reading,
                };
                let holds = ledger::exact::bind(g, c.at, &five)
                    .and_then(|v| five.difference(&v, truth, c.at))
                    .is_ok_and(|d| d.is_zero());
                parse(g).is_some() && parse(g) == parse(&h.text) && holds
            } else {
                parse(g).as_ref() == Some(truth)
            };
            if !ok {
                unequal.push(format!(
                    "{}: generated {g:?}, hand-written {:?}",
                    c.id, h.text
                ));
            }
        }
        if r.generated_entries.len() != hand.len() {
            unequal.push(format!(
                "{}: {} generated entries",
                c.id,
                r.generated_entries.len()
            ));
        }
        if in_vocabulary {
            vocabulary.push(c.id.clone());
        }
    }
    assert!(unequal.is_empty(), "hand-written ≠ generated: {unequal:#?}");
    // M14, h13 and h32 of (3), and M1 and K of (14).
    assert_eq!(compared, ["M14", "h13", "h32", "M1", "K"]);
    // M1 and K are printed in terms of M_ij and ∂G_i/∂θ_j, and so are their corrections.
    assert_eq!(vocabulary, ["M1", "K"]);
}

/// The exact constants of (14) against gait::reduce's numbers, at Table 1 and at perturbed
/// parameters, under both swing signs: two independent routes (normal form of the symbolic
/// model; f64 matrices of the numeric one).
#[test]
fn exact_constants_of_14_equal_gait_reduce() {
    use symbolic::Symbol;
    let mut rng = ledger::rng::Rng::new(7);
    for trial in 0..6 {
        let mut case = gait::Case::default();
        if trial > 0 {
            for i in 0..5 {
                case.robot.mass[i] *= rng.uniform(0.7, 1.3);
                case.robot.length[i] *= rng.uniform(0.7, 1.3);
                case.robot.com[i] = case.robot.length[i] * rng.uniform(0.2, 0.8);
                case.robot.inertia[i] *= rng.uniform(0.7, 1.3);
            }
            case.gait.alpha *= rng.uniform(0.7, 1.3);
        }
        for swing_sign in [-1.0, 1.0] {
            let reading = gait::Reading {
                swing_sign,
                ..gait::Reading::base()
            };
            let case = case.with_reading(&reading);
            let red = gait::reduce(&case.robot().unwrap(), &case.gait).unwrap();
            let spec = model::spec::RobotSpec::five_link(&case.robot, reading.convention);
            let values = model::symbolic::SymbolicModel::parameter_values(&spec);
            let model = ledger::exact::model(reading.convention).unwrap();
            let value = |s: &Symbol| {
                (s.name() == "alpha")
                    .then_some(case.gait.alpha)
                    .or_else(|| values.iter().find(|(v, _)| v == s).map(|(_, x)| *x))
            };
            for (name, numeric) in [("M1", red.m1), ("H1", red.h1), ("K", red.k), ("M2", red.m2)] {
                let exact = ledger::exact::constant_truth(model, name, &reading)
                    .unwrap()
                    .eval(value)
                    .unwrap();
                // A sum of a few dozen products of O(10²) terms in f64 on each side: ~1e-14
                // relative.
                let scale = numeric.abs().max(1.0);
                assert!(
                    (exact - numeric).abs() <= 1e-13 * scale,
                    "{name} (trial {trial}, s = {swing_sign}): exact {exact}, gait {numeric}"
                );
            }
        }
    }
    // U1eq = 0: G(θeq) is exactly zero; projection ankle has no exact truth here.
    let model = ledger::exact::model(model::Convention::Printed).unwrap();
    assert_eq!(
        ledger::exact::constant_truth(model, "U1eq", &gait::Reading::base()),
        Some(symbolic::Expr::zero())
    );
    let ankle = gait::Reading {
        projection: gait::Projection::Ankle,
        ..gait::Reading::base()
    };
    assert_eq!(ledger::exact::constant_truth(model, "M1", &ankle), None);
}

#[test]
fn a_constant_of_14_is_judged_exactly_at_theta_eq() {
    // M2 of (14) as printed is the sum of column 5 of M(θeq); dropping M25 is found with the
    // difference −M25(θeq), a polynomial in the parameters.
    let text = "[[claim]]\nid = \"good\"\nequation = \"14\"\nat = \"theta_eq\"\ntarget = \"M2\"\nprinted = \"M15 + M25 + M35 + M45 + M55\"\n".to_string()
        + "[[claim]]\nid = \"bad\"\nequation = \"14\"\nat = \"theta_eq\"\ntarget = \"M2\"\nprinted = \"M15 + M35 + M45 + M55\"\n";
    let rep = check(&text);
    assert_eq!(
        (rep.claims[0].method, rep.claims[0].status),
        (Method::Exact, Status::Holds)
    );
    let bad = &rep.claims[1];
    assert_eq!(
        (bad.method, bad.status, bad.sampled_status),
        (Method::Exact, Status::Fails, Status::Fails)
    );
    let model = ledger::exact::model(model::Convention::Printed).unwrap();
    let m25 = ledger::exact::truth(model, "M25").unwrap();
    let m25_eq = ledger::exact::at_theta_eq(model, &m25).unwrap();
    let diff = symbolic::parse(bad.difference.as_deref().unwrap()).unwrap();
    assert_eq!(diff, -&m25_eq);
    assert!(!diff.is_zero());
    // The correction in the printed vocabulary adds M25 (not M52, the same value: the
    // lower index first), after the printed terms.
    assert_eq!(
        bad.generated.as_deref(),
        Some("M15 + M35 + M45 + M55 + M25")
    );
    let generated_math = bad.generated_math.as_ref().expect("typeset");
    assert!(
        generated_math.latex.contains("M_{25}"),
        "{}",
        generated_math.latex
    );
}

#[test]
fn a_printed_combination_with_no_exact_combination_falls_back_to_the_polynomial() {
    // M1 at θeq written with D entries (constants): no combination of D's entries is M1,
    // so the correction is the true polynomial in the parameters.
    let text = "[[claim]]\nid = \"odd\"\nequation = \"14\"\nat = \"theta_eq\"\ntarget = \"M1\"\nprinted = \"D11 + D22\"\n";
    let rep = check(text);
    let odd = &rep.claims[0];
    assert_eq!((odd.method, odd.status), (Method::Exact, Status::Fails));
    let generated = symbolic::parse(odd.generated.as_deref().unwrap()).unwrap();
    let model = ledger::exact::model(model::Convention::Printed).unwrap();
    let m1 = ledger::exact::constant_truth(model, "M1", &gait::Reading::base()).unwrap();
    assert_eq!(generated, m1);
}
