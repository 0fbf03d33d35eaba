//! Claims about a robot file (`ledger::RobotLedger`): the second paper's data
//! (`derivations/goswami-1998` on `robots/compass-gait.toml`) holds, a wrong claim fails
//! exactly with its difference, unknown symbols are refused with file, line and id, and a
//! robot with actuators (RABBIT) gets its own vocabulary.

use std::path::{Path, PathBuf};

use ledger::{Method, RobotLedger, Status};
use model::spec::RobotSpec;

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn robot(name: &str) -> RobotSpec {
    model::robot_file::load(root().join("robots").join(name)).expect("shipped robot file")
}

/// Goswami's printed M, N, N θ̇ and g hold exactly on the compass-gait file; the impact
/// (velocities and relabelling, rational in the state) holds by sampling at heel strike.
#[test]
fn goswamis_printed_model_and_impact_hold_on_the_compass_gait_file() {
    let spec = robot("compass-gait.toml");
    let l = RobotLedger::load(&root().join("derivations/goswami-1998"), &spec).expect("loads");
    assert!(l.errors().is_empty(), "{:?}", l.errors());
    let rep = l.check();
    assert_eq!(rep.claims.len(), 13);
    for c in &rep.claims {
        assert_eq!(
            c.status,
            Status::Holds,
            "{} fails: {:?}",
            c.id,
            c.difference
        );
        assert_eq!(c.sampled_status, Status::Holds, "{} (sampled)", c.id);
        let impact = c.id.starts_with("impact");
        let want = if impact {
            Method::Sampled
        } else {
            Method::Exact
        };
        assert_eq!(c.method, want, "{}", c.id);
        // Every point was usable: 8 with the file's parameters, 64 perturbed.
        assert_eq!(c.points, 72, "{}", c.id);
    }
    // Typeset in Goswami's notation: θs, θ̇ns, m_H.
    let latex = |id: &str| {
        let c = rep.claims.iter().find(|c| c.id == id).expect("claim");
        c.printed_math.as_ref().expect("typeset").latex.clone()
    };
    assert_eq!(
        latex("M12"),
        "-m \\, l \\, b \\, \\cos(\\theta_{s} - \\theta_{ns})"
    );
    assert!(latex("N21").contains("\\dot{\\theta}_{ns}"));
    assert!(latex("M22").contains("m_{H}"));
}

/// A claim written wrong on purpose fails exactly, with printed − true as its difference;
/// the same entry written in the base parameters (a + b for l) holds exactly.
#[test]
fn a_wrong_claim_fails_exactly_with_its_difference() {
    let spec = robot("compass-gait.toml");
    let text = r#"
[[claim]]
id = "wrong"
equation = "test"
target = "M22"
printed = "m*b^2 + m*a^2"

[[claim]]
id = "expanded"
equation = "test"
target = "M11"
printed = "(mH + m)*(a + b)^2 + m*a^2"
"#;
    let l = RobotLedger::from_str(text, "synthetic.toml", &spec).expect("loads");
    let rep = l.check();
    let wrong = &rep.claims[0];
    assert_eq!((wrong.status, wrong.method), (Status::Fails, Method::Exact));
    assert_eq!(wrong.sampled_status, Status::Fails);
    let diff = symbolic::parse(wrong.difference.as_deref().expect("a difference")).unwrap();
    assert_eq!(diff, symbolic::parse("m*a^2").unwrap());
    let generated = symbolic::parse(wrong.generated.as_deref().expect("a correction")).unwrap();
    assert_eq!(generated, symbolic::parse("m*b^2").unwrap());
    let expanded = &rep.claims[1];
    assert_eq!(
        (expanded.status, expanded.method),
        (Status::Holds, Method::Exact)
    );
}

/// Unknown symbols and targets, θeq (the five-link's) and a misspelt key are refused with
/// file, line and id; the other claims still load and are judged.
#[test]
fn bad_claims_are_refused_with_file_line_and_id() {
    let spec = robot("compass-gait.toml");
    let text = r#"
[[claim]]
id = "ok"
equation = "test"
target = "G2"
printed = "m*b*g*sin(thns)"

[[claim]]
id = "unknown_symbol"
equation = "test"
target = "M22"
printed = "m*b^2*theta"

[[claim]]
id = "unknown_target"
equation = "test"
target = "M33"
printed = "0"

[[claim]]
id = "five_link_point"
equation = "test"
target = "M22"
at = "theta_eq"
printed = "m*b^2"
"#;
    let l = RobotLedger::from_str(text, "bad.toml", &spec).expect("loads");
    assert_eq!(l.claims().len(), 1);
    let errors: Vec<String> = l.errors().iter().map(ToString::to_string).collect();
    assert_eq!(errors.len(), 3, "{errors:?}");
    assert!(
        errors[0].starts_with("bad.toml:8: claim `unknown_symbol`"),
        "{errors:?}"
    );
    assert!(errors[0].contains("unknown symbol `theta`"), "{errors:?}");
    assert!(
        errors[1].starts_with("bad.toml:14: claim `unknown_target`"),
        "{errors:?}"
    );
    assert!(errors[1].contains("unknown target `M33`"), "{errors:?}");
    assert!(
        errors[2].starts_with("bad.toml:20: claim `five_link_point`"),
        "{errors:?}"
    );
    assert!(errors[2].contains("theta_eq"), "{errors:?}");
    let rep = l.check();
    assert_eq!(rep.claims[0].status, Status::Holds);
    assert_eq!(rep.errors.len(), 3);
}

/// `load` reads every claims file of the folder but `paper.toml` (the caller's).
#[test]
fn load_skips_paper_toml() {
    let spec = robot("compass-gait.toml");
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("paper.toml"),
        "robot = \"../../robots/x.toml\"\n",
    )
    .unwrap();
    std::fs::write(
        dir.path().join("claims.toml"),
        "[[claim]]\nid = \"g1\"\nequation = \"g\"\ntarget = \"G2\"\nprinted = \"m*b*g*sin(thns)\"\n",
    )
    .unwrap();
    let l = RobotLedger::load(dir.path(), &spec).expect("loads");
    assert_eq!(l.claims().len(), 1);
    assert!(l.errors().is_empty(), "{:?}", l.errors());
}

/// RABBIT (five links, four actuators, four points) gets its own vocabulary: the hip from the
/// file's geometry (stance tibia from +y clockwise, stance femur relative clockwise), its
/// Jacobian, D (each actuator σ(φ_second − φ_first) works on its own joint: a unit column)
/// exactly; H = C q̇ in the matrix language by sampling; a wrong D fails exactly.
#[test]
fn rabbit_claims_use_its_own_vocabulary() {
    let spec = robot("rabbit.toml");
    let text = r#"
[[claim]]
id = "hip"
equation = "geometry"
target = "hip"
printed = ["lt*sin(qa) + lf*sin(qa + qk1)", "lt*cos(qa) + lf*cos(qa + qk1)"]

[[claim]]
id = "dhip_x"
equation = "geometry"
target = "dhip_x_dqk1"
printed = "lf*cos(qa + qk1)"

[[claim]]
id = "D"
equation = "virtual work"
target = "D"
printed = [
    ["0", "0", "0", "0"],
    ["1", "0", "0", "0"],
    ["0", "1", "0", "0"],
    ["0", "0", "1", "0"],
    ["0", "0", "0", "1"],
]

[[claim]]
id = "D_wrong"
equation = "virtual work"
target = "D21"
printed = "-1"

[[claim]]
id = "H"
equation = "H = C dq"
target = "H"
form = "matrix"
printed = "C * dq"
"#;
    let l = RobotLedger::from_str(text, "rabbit.toml", &spec).expect("loads");
    assert!(l.errors().is_empty(), "{:?}", l.errors());
    let rep = l.check();
    let get = |id: &str| rep.claims.iter().find(|c| c.id == id).expect("claim");
    for id in ["hip", "dhip_x", "D"] {
        assert_eq!(
            (get(id).status, get(id).method),
            (Status::Holds, Method::Exact),
            "{id}"
        );
    }
    let h = get("H");
    assert_eq!((h.status, h.method), (Status::Holds, Method::Sampled));
    let wrong = get("D_wrong");
    assert_eq!((wrong.status, wrong.method), (Status::Fails, Method::Exact));
    assert_eq!(wrong.difference.as_deref(), Some("-2"));
}

/// A robot whose entry names would be ambiguous (10 coordinates: is `M111` M1,11 or
/// M11,1?) or whose symbols clash with the vocabulary is refused as a whole.
#[test]
fn ambiguous_or_clashing_robots_are_refused() {
    let chain = |n: usize, parameter: &str| {
        let mut t = format!(
            "name = \"chain\"\ngravity = \"g\"\n[parameters]\ng = 9.8\n{parameter} = 1.0\n"
        );
        for i in 0..n {
            let parent = if i == 0 {
                "ground".to_string()
            } else {
                format!("l{}", i - 1)
            };
            t.push_str(&format!(
                "[[link]]\nname = \"l{i}\"\nparent = \"{parent}\"\ncoordinate = \"q{i}\"\nangle = {{ from = \"-y\", positive = \"ccw\" }}\nlength = 1.0\ncom = 0.5\nmass = 1.0\ninertia = 0.1\n"
            ));
        }
        model::robot_file::parse_str(&t).expect("valid robot file")
    };
    let err = RobotLedger::from_str("", "empty.toml", &chain(10, "k")).unwrap_err();
    assert!(err.to_string().contains("10 coordinates"), "{err}");
    let err = RobotLedger::from_str("", "empty.toml", &chain(2, "M11")).unwrap_err();
    assert!(err.to_string().contains("`M11`"), "{err}");
    assert!(RobotLedger::from_str("", "empty.toml", &chain(2, "k")).is_ok());
}

/// The impact claims are not true by construction: written without the permutation that takes
/// Goswami's order back to the file's, the same matrices fail; and the transition holds at
/// any configuration, not only at heel strike (the angular momenta it conserves depend on the
/// inter-leg angle alone), which is what `at = "random"` finds.
#[test]
fn the_impact_claim_fails_without_the_permutation_and_holds_anywhere() {
    let spec = robot("compass-gait.toml");
    let data = std::fs::read_to_string(root().join("derivations/goswami-1998/claims.toml"))
        .expect("claims");
    let text = format!(
        "{}\n{}",
        data.replace("at = \"heel_strike\"", "at = \"random\""),
        r#"
[[claim]]
id = "impact_in_goswamis_order"
equation = "test"
target = "dq_plus"
form = "matrix"
at = "heel_strike"
printed = "inv(Qp) * Qm * P * dq"
"#
    );
    let l = RobotLedger::from_str(&text, "variant.toml", &spec).expect("loads");
    let rep = l.check();
    let get = |id: &str| rep.claims.iter().find(|c| c.id == id).expect("claim");
    assert_eq!(get("impact_in_goswamis_order").status, Status::Fails);
    // The swapped velocities differ by O(1) of their scale.
    assert!(get("impact_in_goswamis_order").residual > 1e-2);
    for id in ["impact_velocity", "impact_relabelling"] {
        assert_eq!(
            get(id).status,
            Status::Holds,
            "{id} at random configurations"
        );
        assert_eq!(get(id).points, 72, "{id}");
    }
}

/// The verdicts on Goswami's data do not depend on where the sampler looks: for any seed of
/// the sampled points, every claim holds and every exact verdict agrees with the sampled one.
mod any_seed {
    use super::*;
    use proptest::prelude::*;
    use proptest::test_runner::{Config, FileFailurePersistence, RngSeed};

    fn config() -> Config {
        let path = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/proptest-regressions/robot.txt"
        );
        Config {
            cases: 16,
            rng_seed: RngSeed::Fixed(0x1998),
            failure_persistence: Some(Box::new(FileFailurePersistence::Direct(path))),
            ..Config::default()
        }
    }

    proptest! {
        #![proptest_config(config())]
        #[test]
        fn goswamis_claims_hold_at_any_seed(seed in any::<u64>()) {
            let spec = robot("compass-gait.toml");
            let sampling = ledger::robot::RobotSampling { seed, case_points: 4, perturbed: 16 };
            let dir = root().join("derivations/goswami-1998");
            let l = RobotLedger::load_with(&dir, &spec, &sampling).expect("loads");
            let rep = l.check();
            for c in &rep.claims {
                prop_assert_eq!(c.status, Status::Holds, "{} at seed {}", &c.id, seed);
                prop_assert_eq!(c.sampled_status, c.status, "{}", &c.id);
                prop_assert_eq!(c.points, 20, "{}", &c.id);
            }
        }
    }
}
