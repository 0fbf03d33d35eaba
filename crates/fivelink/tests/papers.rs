//! `fivelink verify` over several papers: every folder of `derivations/` gets its report
//! folder and the reports folder an index; `--derivations DIR --robot FILE` checks one paper on
//! another robot file; the compass gait's report prints Goswami's symbols (Q⁺, Q⁻, θ̇⁻);
//! inputs a paper's checker does not take, a bad `paper.toml` and a bad `symbol` of a claims
//! file are input errors (exit 2) naming the argument or key.

mod common;

use std::path::{Path, PathBuf};

use common::{assert_input_error, fivelink, robots_dir, scratch};
use serde_json::Value;

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn summary(path: &Path) -> Value {
    serde_json::from_slice(&std::fs::read(path).unwrap()).unwrap()
}

/// Without `--derivations`, every paper of the repository: one report folder each (the scratch
/// directory has no `derivations/`, so the source tree's are used), the index lists both, and
/// `--bless` then `--check` gates each against its own baseline.
#[test]
fn verify_checks_every_paper_and_writes_an_index() {
    let tmp = scratch("papers");
    let dir = tmp.path();
    let o = fivelink(&["verify", "--out", "r", "--bless"], dir);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    for paper in ["arous-boubaker-2014", "goswami-1998"] {
        for file in [
            "summary.json",
            "REPORT.md",
            "index.html",
            "errata.tex",
            "baseline.json",
        ] {
            assert!(
                dir.join("r").join(paper).join(file).is_file(),
                "{paper}/{file}"
            );
        }
    }
    let index = std::fs::read_to_string(dir.join("r/index.html")).unwrap();
    assert!(
        index.contains("href=\"arous-boubaker-2014/index.html\""),
        "{index}"
    );
    assert!(
        index.contains("href=\"goswami-1998/index.html\""),
        "{index}"
    );
    let md = std::fs::read_to_string(dir.join("r/README.md")).unwrap();
    assert!(md.contains("Goswami, Thuilot & Espiau (1998)"), "{md}");

    // The compass gait's report: its claims, its periodic gait, its figures.
    let g = summary(&dir.join("r/goswami-1998/summary.json"));
    assert!(!g["claims"].as_array().unwrap().is_empty());
    assert_eq!(g["robot"]["file"], "robots/compass-gait.toml");
    assert!(g["walking"]["cycle"]["stable"].as_bool().unwrap());
    for fig in [
        "fig1_passive_walk.svg",
        "fig2_limit_cycle.svg",
        "fig3_floquet_multipliers.svg",
    ] {
        assert!(dir.join("r/goswami-1998").join(fig).is_file(), "{fig}");
    }
    let check = fivelink(&["verify", "--out", "r", "--check"], dir);
    let text = String::from_utf8_lossy(&check.stdout);
    assert_eq!(check.status.code(), Some(0), "{text}");
    assert_eq!(text.matches("no regression against").count(), 2, "{text}");
}

/// `--derivations DIR --robot FILE`: the compass gait's claims on a heavier hip. The claims
/// are judged as identities in the parameters, so each gets the verdict it gets on the shipped
/// file; the published periodic gait belongs to Goswami's parameters, so its own check fails
/// and the run exits 1.
#[test]
fn one_paper_on_another_robot_file() {
    let tmp = scratch("robot");
    let dir = tmp.path();
    let text = std::fs::read_to_string(robots_dir().join("compass-gait.toml")).unwrap();
    let heavier = text.replace("mH = 10.0", "mH = 12.0");
    assert_ne!(text, heavier, "the shipped file writes mH = 10.0");
    std::fs::write(dir.join("heavier.toml"), heavier).unwrap();
    let d = repo().join("derivations/goswami-1998");
    let o = fivelink(
        &[
            "verify",
            "--out",
            "r",
            "--derivations",
            d.to_str().unwrap(),
            "--robot",
            "heavier.toml",
        ],
        dir,
    );
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert_eq!(o.status.code(), Some(1), "{stdout}");
    assert!(
        stdout.contains("walking.cycle.published_fixed_point"),
        "{stdout}"
    );
    let s = summary(&dir.join("r/goswami-1998/summary.json"));
    assert_eq!(s["parameters"]["mH"], 12.0);
    let shipped = fivelink(
        &[
            "verify",
            "--out",
            "shipped",
            "--derivations",
            d.to_str().unwrap(),
        ],
        dir,
    );
    assert_eq!(shipped.status.code(), Some(0));
    let t = summary(&dir.join("shipped/goswami-1998/summary.json"));
    let verdicts = |v: &Value| -> Vec<(String, String)> {
        v["claims"]
            .as_array()
            .unwrap()
            .iter()
            .map(|c| (c["id"].to_string(), c["status"].to_string()))
            .collect()
    };
    assert!(!verdicts(&t).is_empty());
    assert_eq!(verdicts(&s), verdicts(&t));
}

#[test]
fn inputs_a_checker_does_not_take_are_input_errors() {
    let tmp = scratch("inputs");
    let dir = tmp.path();
    let five = repo().join("derivations/arous-boubaker-2014");
    let compass = repo().join("derivations/goswami-1998");
    let robot = robots_dir().join("compass-gait.toml");
    let case = dir.join("case.toml");
    std::fs::write(&case, "").unwrap();
    assert_input_error(
        &fivelink(
            &[
                "verify",
                "--derivations",
                five.to_str().unwrap(),
                "--robot",
                robot.to_str().unwrap(),
            ],
            dir,
        ),
        "--robot",
    );
    assert_input_error(
        &fivelink(
            &[
                "verify",
                "--derivations",
                compass.to_str().unwrap(),
                "--case",
                case.to_str().unwrap(),
            ],
            dir,
        ),
        "--case",
    );
    assert_input_error(
        &fivelink(
            &[
                "verify",
                "--derivations",
                compass.to_str().unwrap(),
                "--robot",
                "missing.toml",
            ],
            dir,
        ),
        "--robot",
    );
    // A folder of paper folders stands for all of them: --robot then names no one paper.
    let root = repo().join("derivations");
    assert_input_error(
        &fivelink(
            &[
                "verify",
                "--derivations",
                root.to_str().unwrap(),
                "--robot",
                robot.to_str().unwrap(),
            ],
            dir,
        ),
        "--robot: applies to one paper",
    );
    // --robot and --baseline name one paper's inputs: they need --derivations.
    let o = fivelink(&["verify", "--robot", robot.to_str().unwrap()], dir);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("--derivations"));
}

#[test]
fn a_bad_paper_file_names_its_key() {
    let tmp = scratch("paper-toml");
    let dir = tmp.path();
    let paper = dir.join("p");
    std::fs::create_dir(&paper).unwrap();
    std::fs::copy(
        repo().join("derivations/arous-boubaker-2014/claims.toml"),
        paper.join("claims.toml"),
    )
    .unwrap();
    for (text, key) in [
        ("title = \"T\"\nchecker = \"walk\"\n", "checker"),
        ("title = \"T\"\nchecker = \"robot\"\n", "robot"),
        (
            "title = \"T\"\nchecker = \"robot\"\nrobot = \"nowhere.toml\"\n",
            "nowhere.toml",
        ),
        ("title = \"T\"\nchekcer = \"robot\"\n", "chekcer"),
    ] {
        std::fs::write(paper.join("paper.toml"), text).unwrap();
        let o = fivelink(
            &[
                "verify",
                "--out",
                "r",
                "--derivations",
                paper.to_str().unwrap(),
            ],
            dir,
        );
        assert_input_error(&o, key);
    }
    assert!(!dir.join("r").exists(), "nothing is written on bad input");
}

/// The compass gait's report prints the impact in Goswami's notation: `Qp`, `Qm` as their
/// `symbol`s Q⁺, Q⁻ (derivations/goswami-1998/claims.toml), the velocities before the impact
/// as θ̇⁻, in REPORT.md and as MathML in index.html, every `<math>` of which is well-formed XML.
#[test]
fn the_compass_gait_report_prints_goswamis_symbols() {
    let tmp = scratch("symbols");
    let dir = tmp.path();
    let d = repo().join("derivations/goswami-1998");
    let o = fivelink(
        &["verify", "--out", "r", "--derivations", d.to_str().unwrap()],
        dir,
    );
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let md = std::fs::read_to_string(dir.join("r/goswami-1998/REPORT.md")).unwrap();
    assert!(
        md.contains("$P \\, {Q^{+}}^{-1} \\, Q^{-} \\, P \\, \\dot{\\theta}^{-}$"),
        "{md}"
    );
    assert!(
        !md.contains("\\mathit{Qp}") && !md.contains("\\mathit{dq}"),
        "{md}"
    );
    let html = std::fs::read_to_string(dir.join("r/goswami-1998/index.html")).unwrap();
    assert!(
        html.contains("<msup><mi>Q</mi><mrow><mo>+</mo></mrow></msup>"),
        "Q⁺ in index.html"
    );
    let maths: Vec<&str> = html
        .split("<math ")
        .skip(1)
        .map(|m| &m[..m.find("</math>").expect("closed") + "</math>".len()])
        .collect();
    assert!(maths.len() >= 13, "{} formulas", maths.len());
    for m in maths {
        let xml = format!("<math {m}");
        roxmltree::Document::parse(&xml).unwrap_or_else(|e| panic!("{e}: {xml}"));
    }
}

/// A `symbol` that is no symbol's LaTeX stops `verify` with exit 2 and one line naming the
/// file, the auxiliary and the key; nothing is written.
#[test]
fn a_bad_symbol_is_an_input_error() {
    let tmp = scratch("bad-symbol");
    let dir = tmp.path();
    let paper = dir.join("p");
    std::fs::create_dir(&paper).unwrap();
    let claims =
        std::fs::read_to_string(repo().join("derivations/goswami-1998/claims.toml")).unwrap();
    let robot = robots_dir().join("compass-gait.toml");
    std::fs::write(
        paper.join("paper.toml"),
        format!(
            "title = \"T\"\nchecker = \"robot\"\nrobot = {:?}\n",
            robot.to_str().unwrap()
        ),
    )
    .unwrap();
    for (bad, says) in [
        ("symbol = \"\"", "auxiliary `Qp`: symbol: is empty"),
        ("symbol = \"Q^{+\"", "auxiliary `Qp`: symbol: \"Q^{+\""),
        (
            "symbol = \"Q⁺\"",
            "auxiliary `Qp`: symbol: \"Q⁺\" does not parse",
        ),
    ] {
        let edited = claims.replace("symbol = \"Q^{+}\"", bad);
        assert_ne!(edited, claims, "the shipped file gives Qp its symbol");
        std::fs::write(paper.join("claims.toml"), edited).unwrap();
        let o = fivelink(
            &[
                "verify",
                "--out",
                "r",
                "--derivations",
                paper.to_str().unwrap(),
            ],
            dir,
        );
        assert_input_error(&o, says);
        assert_input_error(&o, "claims.toml:");
    }
    assert!(!dir.join("r").exists(), "nothing is written on bad input");
}
