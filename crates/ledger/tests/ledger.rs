//! Tests of the ledger: loading, binding, verdicts that follow the expression, error
//! reporting, minimal `holds_under`, consistency checks on synthetic input.
//!
//! No test asserts the verdict of a paper claim: claims whose verdict is asserted are
//! written by the test itself, with the derivation in a comment.

use std::path::PathBuf;

use ledger::registry::Registry;
use ledger::rng::Rng;
use ledger::{At, Ledger, ReadingInfo, SamplingOptions, Status, TruthSource, TruthTable};

fn data_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../derivations/arous-boubaker-2014")
}

fn data_text() -> String {
    std::fs::read_to_string(data_dir().join("claims.toml")).expect("claims file is readable")
}

/// Fewer points than the default keep the tests quick; a typo still shows at every point.
fn quick() -> SamplingOptions {
    SamplingOptions {
        seed: 11,
        case_points: 3,
        perturbed: 12,
    }
}

fn claim<'a>(rep: &'a ledger::LedgerReport, id: &str) -> &'a ledger::ClaimResult {
    rep.claims
        .iter()
        .find(|c| c.id == id)
        .unwrap_or_else(|| panic!("claim {id} reported"))
}

#[test]
fn every_claim_of_the_data_loads() {
    let l = ledger::load(data_dir()).expect("data loads");
    assert!(l.errors().is_empty(), "errors: {:?}", l.errors());
    let tables = data_text()
        .lines()
        .filter(|s| s.trim() == "[[claim]]")
        .count();
    assert_eq!(
        l.claims().len(),
        tables,
        "every [[claim]] table became a claim"
    );
    // Every printed symbol resolved (a dangling one would be a load error above), and every
    // claim id is unique and non-empty.
    let mut ids: Vec<&str> = l.claims().iter().map(|c| c.id.as_str()).collect();
    ids.sort_unstable();
    ids.dedup();
    assert_eq!(ids.len(), l.claims().len());
}

#[test]
fn a_claim_written_correctly_holds_and_the_same_with_a_typo_fails() {
    // M13 from the geometry: the torso CoM is hip + k3 u(θ3), the hip is l1 u(θ1) + l2 u(θ2),
    // so ∂p3/∂θ1 · ∂p3/∂θ3 = l1 k3 cos(θ1 − θ3) and M13 = m3 l1 k3 cos(θ1 − θ3).
    let file = |expr: &str| {
        format!("[[claim]]\nid = \"X\"\nequation = \"3\"\ntarget = \"M13\"\nprinted = \"{expr}\"\n")
    };
    let case = gait::Case::default();
    let good = Ledger::from_str(&file("m3*l1*k3*cos(th1 - th3)"), "good.toml").expect("parses");
    let bad = Ledger::from_str(&file("m3*l1*k2*cos(th1 - th3)"), "bad.toml").expect("parses");
    let g = good.check_with_options(&case, &quick());
    let b = bad.check_with_options(&case, &quick());
    assert_eq!(
        claim(&g, "X").status,
        Status::Holds,
        "residual {}",
        claim(&g, "X").residual
    );
    assert_eq!(claim(&b, "X").status, Status::Fails);
}

#[test]
fn editing_one_transcribed_expression_changes_its_verdict() {
    // The test's own derivation of M14: the swing thigh's CoM is hip + (l4 − k4) w(θ4) and
    // the swing knee hip + l4 w(θ4), w = (−cos, sin); with ∂u1/∂θ1 · ∂w4/∂θ4 = cos(θ1 + θ4),
    // M14 = (m4 l1 (l4 − k4) + m5 l1 l4) cos(θ1 + θ4).
    let text = data_text();
    let start = text.find("id = \"M14\"").expect("M14 in data");
    let line_start = text[start..]
        .find("printed = ")
        .map(|i| start + i)
        .expect("printed line");
    let line_end = text[line_start..]
        .find('\n')
        .map(|i| line_start + i)
        .expect("eol");
    let derived = "printed = \"(m4*l1*(l4 - k4) + m5*l1*l4)*cos(th1 + th4)\"";
    let edited = format!("{}{}{}", &text[..line_start], derived, &text[line_end..]);
    let case = gait::Case::default();
    let before = Ledger::from_str(&text, "claims.toml")
        .expect("parses")
        .check_with_options(&case, &quick());
    let after = Ledger::from_str(&edited, "edited.toml")
        .expect("parses")
        .check_with_options(&case, &quick());
    assert_eq!(claim(&after, "M14").status, Status::Holds);
    assert_ne!(claim(&before, "M14").printed, claim(&after, "M14").printed);
    assert_ne!(
        claim(&before, "M14").status,
        claim(&after, "M14").status,
        "the verdict follows the text"
    );
    // The other claims are untouched by the edit.
    for (a, b) in before
        .claims
        .iter()
        .zip(&after.claims)
        .filter(|(a, _)| a.id != "M14")
    {
        assert_eq!(a.status, b.status, "{}", a.id);
    }
}

#[test]
fn bad_claims_are_reported_with_file_line_and_id_and_the_rest_still_run() {
    let text = "\
paper = \"t\"

[[claim]]
id = \"broken\"
equation = \"3\"
target = \"M11\"
printed = \"m1*(k1\"

[[claim]]
id = \"stranger\"
equation = \"3\"
target = \"M11\"
printed = \"m6*k1^2\"

[[claim]]
id = \"nowhere\"
equation = \"3\"
target = \"M66\"
printed = \"m1\"

[[claim]]
id = \"fine\"
equation = \"2\"
target = \"J21\"
printed = \"l1*cos(th1)\"
";
    let l = Ledger::from_str(text, "bad.toml").expect("valid TOML");
    let errs = l.errors();
    assert_eq!(errs.len(), 3, "{errs:?}");
    let find = |id: &str| {
        errs.iter()
            .find(|e| e.id == id)
            .unwrap_or_else(|| panic!("error for {id}"))
    };
    // Lines of the [[claim]] headers in `text` (1-based): 3, 9, 15.
    assert_eq!(
        (find("broken").file.as_str(), find("broken").line),
        ("bad.toml", 3)
    );
    assert!(
        find("broken").message.contains("does not parse"),
        "{}",
        find("broken").message
    );
    assert_eq!(find("stranger").line, 9);
    assert!(
        find("stranger").message.contains("unknown symbol `m6`"),
        "{}",
        find("stranger").message
    );
    assert_eq!(find("nowhere").line, 15);
    assert!(
        find("nowhere").message.contains("unknown target `M66`"),
        "{}",
        find("nowhere").message
    );
    let rep = l.check_with_options(&gait::Case::default(), &quick());
    assert_eq!(rep.errors.len(), 3);
    assert_eq!(rep.claims.len(), 1);
    // J21 = ∂y/∂θ1 of the ankle y = l1 sin θ1 + …: l1 cos θ1.
    assert_eq!(claim(&rep, "fine").status, Status::Holds);
    assert!(rep.table().contains("bad.toml:9: claim `stranger`"));
}

/// A truth source with four readings (base, a, b, a+b) where the target `M1` equals
/// m1 + m2 only under the readings in `holds`, else m1 − m2.
struct Synthetic {
    readings: Vec<ReadingInfo>,
    tables: Vec<Vec<TruthTable>>,
}

impl Synthetic {
    fn new(holds: &[&str]) -> Synthetic {
        let reg = Registry::get();
        let labels = ["", "a=1", "b=1", "a=1,b=1"];
        let q = |n: &str| reg.quantity(n).expect("known quantity");
        let mut rng = Rng::new(3);
        let points: Vec<(f64, f64)> = (0..16)
            .map(|_| (rng.uniform(1.0, 2.0), rng.uniform(1.0, 2.0)))
            .collect();
        let tables = labels
            .iter()
            .map(|l| {
                points
                    .iter()
                    .map(|&(a, b)| {
                        let mut v = vec![f64::NAN; reg.len()];
                        v[q("m1")] = a;
                        v[q("m2")] = b;
                        v[q("M1")] = if holds.contains(l) { a + b } else { a - b };
                        TruthTable {
                            values: v,
                            sample: "synthetic".into(),
                        }
                    })
                    .collect()
            })
            .collect();
        Synthetic {
            readings: labels.iter().map(|l| ReadingInfo::from_label(l)).collect(),
            tables,
        }
    }
}

impl TruthSource for Synthetic {
    fn readings(&self) -> &[ReadingInfo] {
        &self.readings
    }
    fn tables(&self, reading: usize, _at: At) -> &[TruthTable] {
        &self.tables[reading]
    }
}

fn holds_under(holds: &[&str]) -> (Status, Vec<String>) {
    let text = "[[claim]]\nid = \"S\"\nequation = \"0\"\ntarget = \"M1\"\nprinted = \"m1 + m2\"\n";
    let l = Ledger::from_str(text, "s.toml").expect("parses");
    let rep = l.check_with(&Synthetic::new(holds));
    let c = claim(&rep, "S");
    (c.status, c.holds_under.clone())
}

#[test]
fn holds_under_lists_only_minimal_readings() {
    assert_eq!(
        holds_under(&[""]),
        (Status::Holds, vec![]),
        "holds in the base: nothing listed"
    );
    assert_eq!(
        holds_under(&[]),
        (Status::Fails, vec![]),
        "holds nowhere: nothing listed"
    );
    assert_eq!(
        holds_under(&["a=1", "a=1,b=1"]),
        (Status::Fails, vec!["a=1".to_string()]),
        "a+b is not minimal"
    );
    assert_eq!(
        holds_under(&["a=1,b=1"]),
        (Status::Fails, vec!["a=1,b=1".to_string()]),
        "only the pair"
    );
    assert_eq!(
        holds_under(&["a=1", "b=1", "a=1,b=1"]),
        (Status::Fails, vec!["a=1".to_string(), "b=1".to_string()])
    );
}

fn consistency(text: &str) -> Vec<ledger::ConsistencyResult> {
    let l = Ledger::from_str(text, "c.toml").expect("parses");
    assert!(l.errors().is_empty(), "{:?}", l.errors());
    ledger::consistency::run(&l)
}

fn status_of(res: &[ledger::ConsistencyResult], id: &str) -> Status {
    res.iter()
        .find(|r| r.id == id)
        .unwrap_or_else(|| panic!("check {id} ran: {res:?}"))
        .status
}

fn scalar(id: &str, target: &str, expr: &str) -> String {
    format!(
        "[[claim]]\nid = \"{id}\"\nequation = \"0\"\ntarget = \"{target}\"\nprinted = \"{expr}\"\n\n"
    )
}

#[test]
fn consistency_h_against_dm_and_symmetry_on_synthetic_claims() {
    // ∂/∂θ2 of a cos(θ1 − θ2) is a sin(θ1 − θ2).
    let m12 = scalar("M12", "M12", "m2*l1*k2*cos(th1 - th2)");
    let m21 = scalar("M21", "M21", "m2*l1*k2*cos(th1 - th2)");
    let good = format!(
        "{m12}{m21}{}",
        scalar("h12", "h12", "m2*l1*k2*sin(th1 - th2)")
    );
    let bad = format!(
        "{m12}{}{}",
        scalar("M21", "M21", "m2*l1*k1*cos(th1 - th2)"),
        scalar("h12", "h12", "-m2*l1*k2*sin(th1 - th2)")
    );
    let g = consistency(&good);
    let b = consistency(&bad);
    assert_eq!(status_of(&g, "h12~dM12/dth2"), Status::Holds);
    assert_eq!(status_of(&g, "M12=M21"), Status::Holds);
    assert_eq!(status_of(&g, "M_structure"), Status::Holds);
    assert_eq!(status_of(&b, "h12~dM12/dth2"), Status::Fails);
    assert_eq!(status_of(&b, "M12=M21"), Status::Fails);
    // A mass-matrix entry that depends on a third angle breaks the structure.
    let third = format!(
        "{}{}",
        scalar("M12", "M12", "m2*cos(th1 - th3)"),
        scalar("h12", "h12", "0")
    );
    assert_eq!(
        status_of(&consistency(&third), "M_structure"),
        Status::Fails
    );
}

#[test]
fn consistency_second_derivatives_on_synthetic_claims() {
    // d²/dt² sin²(πt/T) = d²/dt² (1 − cos(2πt/T))/2 = 2(π/T)² cos(2πt/T).
    let pos = scalar("p", "th5d", "th1d + (sin(pi/T*t))^2");
    let right = format!(
        "{pos}{}",
        scalar("a", "ddth5d", "ddth1d + 2*(pi/T)^2*cos(2*pi/T*t)")
    );
    let wrong = format!(
        "{pos}{}",
        scalar("a", "ddth5d", "ddth1d - 2*(pi/T)^2*cos(2*pi/T*t)")
    );
    assert_eq!(
        status_of(&consistency(&right), "a~d2/dt2(p)"),
        Status::Holds
    );
    assert_eq!(
        status_of(&consistency(&wrong), "a~d2/dt2(p)"),
        Status::Fails
    );
    // A nonlinear dependence on θ1,d exercises the chain rule: d²/dt² x² = 2ẋ² + 2x ẍ.
    let sq = format!(
        "{}{}",
        scalar("p", "th4d", "th1d^2"),
        scalar("a", "ddth4d", "2*dth1d^2 + 2*th1d*ddth1d")
    );
    assert_eq!(status_of(&consistency(&sq), "a~d2/dt2(p)"), Status::Holds);
}

#[test]
fn consistency_closed_form_on_synthetic_claims() {
    // M1 θ̈ + H1 θ = −K − F cos Ωt with F = h + s amplitudes, Ω = 2π/T, t0 = 0:
    // θ = C1 e^{r t} + C2 e^{−r t} + C3 cos Ωt − K/H1, r = √(−H1/M1), C3 = F/(M1Ω² − H1),
    // θ(0) = θ10 → C1 + C2 = θ10 − C3 + K/H1 =: a; θ(tf) = θ1f → C1 e^{r tf} + C2 e^{−r tf} =
    // θ1f − C3 cos Ωtf + K/H1 =: b; so C2 = (b − a e^{r tf})/(e^{−r tf} − e^{r tf}), C1 = a − C2.
    let common = [
        scalar("h_t", "h_t", "dG5_dth5*cos(2*pi/T*t)"),
        scalar("s_t", "s_t", "M2*cos(2*pi/T*t)"),
        scalar("r1", "r1", "sqrt(-H1/M1)"),
        scalar("r2", "r2", "-sqrt(-H1/M1)"),
        scalar("C3", "C3", "(dG5_dth5 + M2)/(M1*(2*pi/T)^2 - H1)"),
        scalar("C2", "C2", "((th1f - C3*cos(2*pi/T*tf) + K/H1) - (th10 - C3 + K/H1)*exp(r1*tf))/(exp(r2*tf) - exp(r1*tf))"),
        scalar("eq15", "theta1", "C1*exp(r1*t) + C2*exp(r2*t) + C3*cos(2*pi/T*t) - K/H1"),
    ]
    .concat();
    let right = format!("{common}{}", scalar("C1", "C1", "th10 - C3 + K/H1 - C2"));
    let wrong = format!("{common}{}", scalar("C1", "C1", "th10 - C3 - K/H1 - C2"));
    let r = consistency(&right);
    assert_eq!(status_of(&r, "eq15~eq14"), Status::Holds);
    assert_eq!(status_of(&r, "eq15_bc0"), Status::Holds);
    assert_eq!(status_of(&r, "eq15_bcf"), Status::Holds);
    assert_eq!(status_of(&r, "r1~eq14"), Status::Holds);
    let w = consistency(&wrong);
    assert_eq!(status_of(&w, "eq15_bc0"), Status::Fails);
    // The ODE itself does not see C1 (a homogeneous solution), only the boundary does.
    assert_eq!(status_of(&w, "eq15~eq14"), Status::Holds);
}

#[test]
fn uses_printed_binds_to_the_printed_claim_and_the_rest_to_the_truth() {
    // P is printed as 2·m1 (wrong for the synthetic truth M1 = m1 + m2); a claim that uses
    // the printed M1 sees 2·m1, one that does not sees the truth.
    let text = [
        scalar("M1", "M1", "2*m1"),
        scalar("viaTruth", "M1", "M1"),
        "[[claim]]\nid = \"viaPrinted\"\nequation = \"0\"\ntarget = \"M1\"\nprinted = \"M1\"\nuses_printed = [\"M1\"]\n".into(),
    ]
    .concat();
    let l = Ledger::from_str(&text, "b.toml").expect("parses");
    let rep = l.check_with(&Synthetic::new(&["", "a=1", "b=1", "a=1,b=1"]));
    assert_eq!(claim(&rep, "viaTruth").status, Status::Holds);
    assert_eq!(claim(&rep, "viaPrinted").status, Status::Fails);
    assert_eq!(claim(&rep, "M1").status, Status::Fails);
}

#[test]
fn printed_theta1_is_eq15_evaluated_in_the_printed_chain() {
    // The printed chain evaluates every derived symbol from its printed claim; for the
    // chain's θ1 we only check it is defined over the step (its value is the report's
    // business), and that it reproduces the printed (15) evaluated by hand from the printed
    // chain values of its constants.
    let l = ledger::load(data_dir()).expect("loads");
    let case = gait::Case::default();
    let f = l
        .printed_theta1(&case)
        .expect("eq15 and a truth table exist");
    let env = ledger::truth::equilibrium_table(&case).expect("table");
    let val = |id: &str| {
        l.printed_chain_value(id, &env)
            .and_then(|v| v.first().copied())
            .expect(id)
    };
    let (c1, c2, c3, r1, r2, k, h1) = (
        val("C1"),
        val("C2"),
        val("C3"),
        val("r1"),
        val("r2"),
        val("K"),
        val("H1"),
    );
    let omega = 2.0 * std::f64::consts::PI / case.gait.period;
    for i in 0..=10 {
        let t = case.gait.t0 + (case.gait.tf - case.gait.t0) * f64::from(i) / 10.0;
        let by_hand = c1 * (r1 * t).exp() + c2 * (r2 * t).exp() + c3 * (omega * t).cos() - k / h1;
        let v = f(t);
        assert!(v.is_finite());
        // Same formula, same inputs, different evaluation order: agreement to ~1e-12 relative.
        approx::assert_relative_eq!(v, by_hand, max_relative = 1e-12);
    }
}

#[test]
fn consistency_positive_definiteness_of_a_synthetic_mass_matrix() {
    // diag(m1, …, m5) with zero off-diagonals is positive definite for positive masses; one
    // negated diagonal entry makes it indefinite.
    let matrix = |neg: bool| {
        let mut s = String::new();
        for i in 1..=5 {
            for j in 1..=5 {
                let e = if i != j {
                    "0".to_string()
                } else if neg && i == 3 {
                    "-m3".into()
                } else {
                    format!("m{i}")
                };
                s.push_str(&scalar(&format!("M{i}{j}"), &format!("M{i}{j}"), &e));
            }
        }
        s
    };
    assert_eq!(
        status_of(&consistency(&matrix(false)), "M_printed_pd"),
        Status::Holds
    );
    assert_eq!(
        status_of(&consistency(&matrix(true)), "M_printed_pd"),
        Status::Fails
    );
}

/// One point where M11 = 10 and M34 carries rounding noise.
struct ZeroEntry;

impl TruthSource for ZeroEntry {
    fn readings(&self) -> &[ReadingInfo] {
        static R: std::sync::OnceLock<Vec<ReadingInfo>> = std::sync::OnceLock::new();
        R.get_or_init(|| vec![ReadingInfo::from_label("")])
    }
    fn tables(&self, _reading: usize, _at: At) -> &[TruthTable] {
        static T: std::sync::OnceLock<Vec<TruthTable>> = std::sync::OnceLock::new();
        T.get_or_init(|| {
            let reg = Registry::get();
            let mut v = vec![0.0; reg.len()];
            v[reg.quantity("M11").expect("M11")] = 10.0;
            v[reg.quantity("M34").expect("M34")] = 1e-17;
            vec![TruthTable {
                values: v,
                sample: "synthetic".into(),
            }]
        })
    }
}

#[test]
fn a_zero_entry_is_measured_against_its_matrix_not_its_rounding_noise() {
    let l = Ledger::from_str(&scalar("Z", "M34", "0"), "z.toml").expect("parses");
    let rep = l.check_with(&ZeroEntry);
    // |0 − 1e-17| / max|M| = 1e-18.
    assert_eq!(claim(&rep, "Z").status, Status::Holds);
    approx::assert_relative_eq!(claim(&rep, "Z").residual, 1e-18, max_relative = 1e-12);
}

#[test]
fn a_dangling_torque_reference_and_an_unknown_table_are_errors() {
    let text = "[[claim]]\nid = \"c\"\nequation = \"16\"\ntarget = \"ddth_cl17\"\ntorque_from = \"nope\"\nprinted = [\"0\", \"0\", \"0\", \"0\", \"0\"]\n";
    let l = Ledger::from_str(text, "r.toml").expect("valid TOML");
    assert_eq!(l.claims().len(), 0);
    assert_eq!(l.errors().len(), 1);
    assert_eq!((l.errors()[0].id.as_str(), l.errors()[0].line), ("c", 1));
    assert!(l.errors()[0].message.contains("no claim `nope`"));
    // A misspelt array name is not silently ignored.
    assert!(Ledger::from_str("[[claims]]\nid = \"x\"\n", "r.toml").is_err());
}
