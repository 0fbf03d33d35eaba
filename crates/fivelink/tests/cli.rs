//! End-to-end tests of the `fivelink` binary: every subcommand's JSON contract (the README's keys),
//! bad input (one line naming the key or argument, exit code 2), and the verify report.

mod common;

use common::{assert_input_error, fivelink, json, robots_dir, scratch};
use std::path::Path;
use std::process::Command;

use serde_json::Value;

fn numbers(v: &Value) -> Vec<f64> {
    match v {
        Value::Number(n) => vec![n.as_f64().unwrap()],
        Value::Array(a) => a.iter().flat_map(numbers).collect(),
        _ => panic!("not numeric: {v}"),
    }
}

#[test]
fn model_json_has_the_design_keys_and_a_symmetric_inertia_matrix() {
    let tmp = scratch("model");
    let dir = tmp.path();
    for conv in ["printed", "hanging"] {
        let v = json(&fivelink(
            &[
                "model",
                "--convention",
                conv,
                "--theta",
                "1.4,1.5,1.6,1.2,0.9",
                "--dtheta",
                "0.3,-0.2,0.1,0.5,-0.4",
                "--json",
            ],
            dir,
        ));
        for key in ["M", "H", "G", "D", "kinetic", "potential", "foot"] {
            assert!(v.get(key).is_some(), "{conv}: missing {key}");
        }
        let m = numbers(&v["M"]);
        assert_eq!(m.len(), 25);
        for i in 0..5 {
            for j in 0..5 {
                // The closed form writes M_ij and M_ji from the same coefficient: equal bits.
                assert!(
                    (m[5 * i + j] - m[5 * j + i]).abs() <= 1e-15 * m[5 * i + j].abs(),
                    "{conv} M{i}{j}"
                );
            }
        }
        assert_eq!(numbers(&v["D"]).len(), 25);
        assert_eq!(numbers(&v["foot"]).len(), 2);
        // T = ½ θ̇ᵀ M θ̇ from the printed M and θ̇: the two outputs agree to rounding.
        let dq = [0.3, -0.2, 0.1, 0.5, -0.4];
        let t: f64 = (0..5)
            .map(|i| {
                (0..5)
                    .map(|j| 0.5 * dq[i] * m[5 * i + j] * dq[j])
                    .sum::<f64>()
            })
            .sum();
        assert!(
            (t - v["kinetic"].as_f64().unwrap()).abs() <= 1e-12 * t.abs(),
            "{conv}"
        );
    }
}

#[test]
fn model_rejects_a_malformed_theta_list_naming_the_argument() {
    let tmp = scratch("theta");
    let dir = tmp.path();
    assert_input_error(&fivelink(&["model", "--theta", "1,2,3"], dir), "--theta");
    assert_input_error(
        &fivelink(&["model", "--theta", "1,2,x,4,5"], dir),
        "--theta",
    );
    assert_input_error(
        &fivelink(&["model", "--dtheta", "1,2,3,4,nan"], dir),
        "--dtheta",
    );
    assert_input_error(
        &fivelink(&["model", "--convention", "upside-down"], dir),
        "--convention",
    );
}

#[test]
fn bad_case_files_name_the_key_and_exit_2() {
    let tmp = scratch("case");
    let dir = tmp.path();
    let cases = [
        (
            "unknown.toml",
            "[robot]\nmasss = [1, 2, 3, 4, 5]\n",
            "masss",
        ),
        (
            "length.toml",
            "[robot]\nmass = [1, 2, 3, 4]\n",
            "robot.mass",
        ),
        (
            "negative.toml",
            "[robot]\nmass = [3.255, -7.0, 24.85, 7.0, 3.255]\n",
            "robot.mass",
        ),
        ("period.toml", "[gait]\nperiod = -1.0\n", "gait.period"),
        ("interval.toml", "[gait]\nt0 = 1.0\ntf = 0.5\n", "gait.t"),
        ("table.toml", "[robots]\nmass = 1\n", "robots"),
        ("syntax.toml", "[gait\nperiod = 1\n", "syntax.toml"),
    ];
    for (name, text, needle) in cases {
        std::fs::write(dir.join(name), text).unwrap();
        assert_input_error(&fivelink(&["reduce", "--case", name], dir), needle);
    }
    assert_input_error(
        &fivelink(&["reduce", "--case", "missing.toml"], dir),
        "missing.toml",
    );
}

#[test]
fn centre_of_mass_outside_its_link_is_a_warning_not_an_error() {
    let tmp = scratch("warning");
    let dir = tmp.path();
    // Table 1 itself has the torso's k3 = 1.53 m > l3 = 0.299 m.
    let out = fivelink(&["reduce", "--json"], dir);
    assert!(out.status.success());
    std::fs::write(
        dir.join("k.toml"),
        "[robot]\ncom = [0.5, 0.366, 0.2, 0.366, 0.164]\n",
    )
    .unwrap();
    let out = fivelink(&["reduce", "--case", "k.toml", "--json"], dir);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(String::from_utf8_lossy(&out.stderr).contains("warning"));
}

#[test]
fn reduce_json_has_the_design_keys_and_meets_the_boundary_conditions() {
    let tmp = scratch("reduce");
    let dir = tmp.path();
    std::fs::write(
        dir.join("c.toml"),
        "[gait]\ntheta10 = 1.3\ntheta1f = 1.8\nt0 = 0.1\ntf = 0.9\n",
    )
    .unwrap();
    let v = json(&fivelink(&["reduce", "--case", "c.toml", "--json"], dir));
    for key in [
        "M1",
        "H1",
        "K",
        "F",
        "M2",
        "regime",
        "r",
        "C1",
        "C2",
        "C3",
        "theta1",
        "ode_max_deviation",
    ] {
        assert!(v.get(key).is_some(), "missing {key}");
    }
    let samples = v["theta1"].as_array().unwrap();
    assert_eq!(samples.len(), 11);
    let first = numbers(&samples[0]);
    let last = numbers(&samples[10]);
    // Boundary-anchored closed form: θ1(t0) and θ1(tf) are met to rounding.
    assert!((first[0] - 0.1).abs() < 1e-15 && (first[1] - 1.3).abs() < 1e-12);
    assert!((last[0] - 0.9).abs() < 1e-15 && (last[1] - 1.8).abs() < 1e-12);
    // Integrating (14) at rtol = atol = 1e-11 reproduces the closed form to ~1e-11.
    assert!(v["ode_max_deviation"].as_f64().unwrap() < 1e-9);
}

#[test]
fn simulate_json_and_csv() {
    let tmp = scratch("simulate");
    let dir = tmp.path();
    let v = json(&fivelink(&["simulate", "--json", "--csv", "run.csv"], dir));
    for key in [
        "max_abs_u",
        "max_tracking_error",
        "energy_balance_error",
        "nfev",
        "naccept",
        "nreject",
    ] {
        assert!(v.get(key).is_some(), "missing {key}");
    }
    assert_eq!(numbers(&v["max_abs_u"]).len(), 5);
    let csv = std::fs::read_to_string(dir.join("run.csv")).unwrap();
    let header = csv.lines().next().unwrap();
    assert!(header.starts_with("t,theta1,"), "{header}");
    assert_eq!(header.split(',').count(), 16);
    assert!(csv.lines().count() > 10);
}

#[test]
fn ode_reproduces_hairers_published_arenstorf_run() {
    // Hairer's dopri5 driver on the Arenstorf orbit, rtol = atol = 1e-7, h0 = 1e-4 (from the
    // output printed with dopri5.f's driver): NFCN 1430, NSTEP 238, NACCPT 217, NREJCT 21.
    let tmp = scratch("ode");
    let dir = tmp.path();
    let run = |extra: &[&str]| {
        let mut args = vec![
            "ode",
            "arenstorf",
            "--rtol",
            "1e-7",
            "--atol",
            "1e-7",
            "--h0",
            "1e-4",
            "--json",
        ];
        args.extend_from_slice(extra);
        json(&fivelink(&args, dir))
    };
    let v = run(&[]);
    assert_eq!(v["nfev"], 1430);
    assert_eq!(v["nstep"], 238);
    assert_eq!(v["naccept"], 217);
    assert_eq!(v["nreject"], 21);
    let y = numbers(&v["y"]);
    let published = [
        0.9940021704030663,
        9.040891036151961e-6,
        1.459758305600828e-3,
        -2.001245515834718,
    ];
    for (a, b) in y.iter().zip(published) {
        // The default arithmetic is dopri5.f's, bit for bit: every printed digit agrees
        // (up to the print's rounding in the 16th digit).
        assert!((a - b).abs() <= 1e-15 * b.abs(), "{a} vs {b}");
    }
    // --arithmetic fast: the same steps, the state to rounding amplified by the orbit
    // (measured ≤ 2e-10 with FMA; the issue's bound 1e-9).
    let fast = run(&["--arithmetic", "fast"]);
    for key in ["nfev", "nstep", "naccept", "nreject"] {
        assert_eq!(fast[key], v[key], "{key}");
    }
    for (a, b) in numbers(&fast["y"]).iter().zip(published) {
        assert!((a - b).abs() < 1e-9, "{a} vs {b}");
    }
    // --steps: one entry per attempted step; the last proposes Hairer's returned h.
    let traced = run(&["--steps"]);
    let steps = traced["steps"].as_array().expect("steps");
    assert_eq!(steps.len(), 238);
    let rejected = steps.iter().filter(|s| s["accepted"] == false).count();
    assert_eq!(rejected, 21);
    let h_last = steps[237]["h_new"].as_f64().unwrap();
    assert!((h_last - 5.258587607119909e-4).abs() <= 1e-15 * 5.258587607119909e-4);
    assert!(v.get("steps").is_none(), "steps only with --steps");
    // Hairer's Van der Pol run with NSTIFF = 1 warns three times (step_by_step.rs).
    let vdp = json(&fivelink(
        &[
            "ode", "vdp", "--rtol", "1e-3", "--atol", "1e-3", "--h0", "1e-4", "--nstiff", "1",
            "--json",
        ],
        dir,
    ));
    assert_eq!(vdp["nstep"], 426);
    assert_eq!(vdp["stiff_warnings"].as_array().map(Vec::len), Some(3));
    assert_eq!(vdp["stiff_at"], vdp["stiff_warnings"][0]);
    assert_input_error(&fivelink(&["ode", "lorenz"], dir), "lorenz");
    assert_input_error(&fivelink(&["ode", "vdp", "--rtol", "-1"], dir), "tol");
    assert_input_error(
        &fivelink(&["ode", "vdp", "--arithmetic", "quick"], dir),
        "arithmetic",
    );
}

#[test]
fn verify_writes_a_deterministic_summary_and_well_formed_figures() {
    let tmp = scratch("verify");
    let dir = tmp.path();
    let repo = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let derivations = repo.join("derivations/arous-boubaker-2014");
    let d = derivations.to_str().unwrap();
    let run = |out: &str| {
        let o = fivelink(&["verify", "--out", out, "--derivations", d], dir);
        assert!(
            o.status.code() == Some(0),
            "stderr: {}",
            String::from_utf8_lossy(&o.stderr)
        );
        std::fs::read(dir.join(out).join("arous-boubaker-2014/summary.json")).unwrap()
    };
    let a = run("a");
    let b = run("b");
    assert!(a == b, "two runs must give the same bytes");
    let v: Value = serde_json::from_slice(&a).unwrap();
    let claims = v["claims"].as_array().unwrap();
    assert!(claims.len() > 50);
    for c in claims {
        for key in ["id", "equation", "status", "residual", "holds_under"] {
            assert!(c.get(key).is_some(), "claim without {key}: {c}");
        }
        assert!(c["status"] == "holds" || c["status"] == "fails");
    }
    for c in v["checks"].as_array().unwrap() {
        for key in ["id", "status", "value", "limit"] {
            assert!(c.get(key).is_some(), "check without {key}: {c}");
        }
    }
    let mut svgs = 0;
    for entry in std::fs::read_dir(dir.join("a/arous-boubaker-2014")).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "svg") {
            let text = std::fs::read_to_string(&path).unwrap();
            usvg::Tree::from_str(&text, &usvg::Options::default())
                .unwrap_or_else(|e| panic!("{}: not well-formed SVG: {e}", path.display()));
            svgs += 1;
        }
    }
    assert!(svgs >= 7, "{svgs} figures");
}

/// `--junit FILE`: one test case per own check and per claim; every own check passes, so no
/// `<failure>`; each failing claim is a skipped case with its finding; the file is the same on
/// two runs (no timestamps).
#[test]
fn verify_writes_junit_with_claims_as_findings() {
    let tmp = scratch("junit");
    let dir = tmp.path();
    let repo = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let derivations = repo.join("derivations/arous-boubaker-2014");
    let d = derivations.to_str().unwrap();
    let run = |name: &str| {
        let o = fivelink(
            &["verify", "--out", "r", "--derivations", d, "--junit", name],
            dir,
        );
        assert_eq!(
            o.status.code(),
            Some(0),
            "{}",
            String::from_utf8_lossy(&o.stderr)
        );
        std::fs::read_to_string(dir.join(name)).unwrap()
    };
    let xml = run("a.xml");
    assert_eq!(xml, run("b.xml"), "two runs must give the same bytes");
    let v: Value = serde_json::from_slice(
        &std::fs::read(dir.join("r/arous-boubaker-2014/summary.json")).unwrap(),
    )
    .unwrap();
    let claims = v["claims"].as_array().unwrap();
    let checks = v["checks"].as_array().unwrap();
    let failing = claims.iter().filter(|c| c["status"] == "fails").count();
    assert!(failing > 0, "the paper has errata");
    assert_eq!(
        xml.matches("<testcase ").count(),
        claims.len() + checks.len()
    );
    assert_eq!(xml.matches("<skipped ").count(), failing);
    assert_eq!(xml.matches("<failure").count(), 0);
    assert!(
        xml.contains("name=\"M14\"") && xml.contains("finding: eq"),
        "{xml}"
    );
    let out = fivelink(
        &[
            "verify",
            "--out",
            "r",
            "--derivations",
            d,
            "--junit",
            "no/such/dir/x.xml",
        ],
        dir,
    );
    assert_input_error(&out, "--junit");
}

#[test]
fn verify_rejects_an_unwritable_output_directory() {
    let tmp = scratch("unwritable");
    let dir = tmp.path();
    std::fs::write(dir.join("file"), "x").unwrap();
    let out = fivelink(&["verify", "--out", "file/sub"], dir);
    assert_eq!(
        out.status.code(),
        Some(2),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(String::from_utf8_lossy(&out.stderr).contains("--out"));
}

#[test]
fn check_passes_on_the_blessed_baseline_and_fails_on_a_perturbed_one() {
    let tmp = scratch("gate");
    let dir = tmp.path();
    let repo = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let d = repo.join("derivations/arous-boubaker-2014");
    let d = d.to_str().unwrap();
    // No baseline yet: a clear input error, nothing compared.
    let none = fivelink(
        &["verify", "--out", "r", "--derivations", d, "--check"],
        dir,
    );
    assert_input_error(&none, "--bless");
    let bless = fivelink(
        &["verify", "--out", "r", "--derivations", d, "--bless"],
        dir,
    );
    assert_eq!(
        bless.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&bless.stderr)
    );
    let baseline = dir.join("r/arous-boubaker-2014/baseline.json");
    let blessed = std::fs::read_to_string(&baseline).unwrap();
    assert_eq!(
        blessed,
        std::fs::read_to_string(dir.join("r/arous-boubaker-2014/summary.json")).unwrap()
    );
    let pass = fivelink(
        &["verify", "--out", "r", "--derivations", d, "--check"],
        dir,
    );
    assert_eq!(
        pass.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&pass.stdout)
    );

    // Move the first claim's residual by 1 (beyond any claim tolerance: rel 1e-4, abs 1e-10)
    // and flip the first check's status: both must be reported and make --check exit 1.
    let mut v: Value = serde_json::from_str(&blessed).unwrap();
    let claim = &mut v["claims"][0];
    let id = claim["id"].as_str().unwrap().to_string();
    let r = claim["residual"].as_f64().unwrap();
    claim["residual"] = serde_json::json!(r + 1.0);
    let flipped = if v["checks"][0]["status"] == "pass" {
        "fail"
    } else {
        "pass"
    };
    v["checks"][0]["status"] = serde_json::json!(flipped);
    let check_id = v["checks"][0]["id"].as_str().unwrap().to_string();
    std::fs::write(&baseline, serde_json::to_string_pretty(&v).unwrap()).unwrap();
    let fail = fivelink(
        &["verify", "--out", "r", "--derivations", d, "--check"],
        dir,
    );
    let text = String::from_utf8_lossy(&fail.stdout);
    assert_eq!(fail.status.code(), Some(1), "{text}");
    assert!(
        text.contains(&id),
        "the perturbed claim {id} is named: {text}"
    );
    assert!(
        text.contains(&check_id),
        "the flipped check {check_id} is named: {text}"
    );
    // --check never rewrites the baseline.
    assert_eq!(
        std::fs::read_to_string(&baseline).unwrap(),
        serde_json::to_string_pretty(&v).unwrap()
    );
}

#[cfg(unix)]
#[test]
fn a_reader_that_stops_early_ends_the_run_quietly() {
    // `fivelink ode … --steps | head -1`: the step table of a long run (~3000 steps, 400 kB,
    // far more than a pipe buffers) outlives its reader. The process must end by SIGPIPE like `cat`, not panic with
    // a backtrace on stderr.
    use std::io::Read;
    use std::os::unix::process::ExitStatusExt;
    use std::process::Stdio;
    let tmp = scratch("sigpipe");
    let dir = tmp.path();
    let mut child = Command::new(env!("CARGO_BIN_EXE_fivelink"))
        .args([
            "ode", "vdp", "--rtol", "1e-10", "--atol", "1e-10", "--steps",
        ])
        .current_dir(dir)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the fivelink binary runs");
    let mut first = [0u8; 64];
    let mut stdout = child.stdout.take().unwrap();
    stdout.read_exact(&mut first).unwrap();
    drop(stdout);
    let out = child.wait_with_output().unwrap();
    // SIGPIPE is 13 on every Unix this runs on (POSIX fixes it for XSI systems).
    assert_eq!(out.status.signal(), Some(13), "status {:?}", out.status);
    assert!(
        out.stderr.is_empty(),
        "stderr: {}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// `fivelink model --robot FILE` on the compass gait: the README's keys, sizes from the file,
/// and the values of the general model (checked against Goswami's printed model in
/// `model/tests/robot_files_model.rs`): here M's symmetry and the hip's place.
#[test]
fn model_of_a_robot_file_has_the_design_keys() {
    let tmp = scratch("model-robot");
    let file = robots_dir().join("compass-gait.toml");
    let v = json(&fivelink(
        &[
            "model",
            "--robot",
            file.to_str().unwrap(),
            "--q",
            "0.2,-0.3",
            "--dq",
            "-1,0.5",
            "--json",
        ],
        tmp.path(),
    ));
    for key in [
        "n",
        "coordinates",
        "M",
        "C",
        "H",
        "G",
        "D",
        "kinetic",
        "potential",
        "points",
        "jacobians",
    ] {
        assert!(v.get(key).is_some(), "missing key {key}: {v}");
    }
    assert_eq!(v["n"], 2);
    assert_eq!(v["coordinates"], serde_json::json!(["ths", "thns"]));
    let m = numbers(&v["M"]);
    assert_eq!(m.len(), 4);
    // M = Sᵀ M_φ S of a symmetric M_φ: symmetric up to the rounding of the products.
    assert!(
        (m[1] - m[2]).abs() <= 1e-15 * m[3].abs(),
        "M symmetric: {m:?}"
    );
    // The hip is l = 1 m up the stance leg: (−sin θs, cos θs), to rounding.
    let hip = numbers(&v["points"]["hip"]);
    assert!((hip[0] + 0.2f64.sin()).abs() < 1e-15 && (hip[1] - 0.2f64.cos()).abs() < 1e-15);
    assert_eq!(numbers(&v["jacobians"]["swing foot"]).len(), 4);
    // H = C q̇ (same model, two code paths: rounding only).
    let c = numbers(&v["C"]);
    let h = numbers(&v["H"]);
    let dq = [-1.0, 0.5];
    for i in 0..2 {
        let ch = c[2 * i] * dq[0] + c[2 * i + 1] * dq[1];
        assert!((ch - h[i]).abs() < 1e-12, "H[{i}] = {} vs C q̇ = {ch}", h[i]);
    }
}

#[test]
fn model_of_a_robot_file_rejects_bad_states_and_files() {
    let tmp = scratch("model-robot-bad");
    let dir = tmp.path();
    let file = robots_dir().join("compass-gait.toml");
    let f = file.to_str().unwrap();
    let out = fivelink(&["model", "--robot", f, "--q", "1,2,3"], dir);
    assert_input_error(&out, "--q: expected 2");
    let out = fivelink(&["model", "--robot", f, "--dq", "1,inf"], dir);
    assert_input_error(&out, "--dq: entry 2");
    let out = fivelink(&["model", "--robot", "missing.toml"], dir);
    assert_input_error(&out, "missing.toml");
    std::fs::write(dir.join("bad.toml"), "name = \"x\"\n[[link]]\nname = 3\n").unwrap();
    let out = fivelink(&["model", "--robot", "bad.toml"], dir);
    assert_input_error(&out, "link");
    // --q belongs to --robot; --theta to the paper's robot.
    let out = fivelink(&["model", "--q", "1,2"], dir);
    assert_eq!(out.status.code(), Some(2));
    let out = fivelink(&["model", "--robot", f, "--theta", "1,1,1,1,1"], dir);
    assert_eq!(out.status.code(), Some(2));
}

/// A case whose `[robot] file` names the paper's robot file, relative to the case file (run
/// from another directory): the same model as the built-in Table 1, because the shipped file
/// holds Table 1.
#[test]
fn a_case_reads_its_robot_from_a_file_relative_to_itself() {
    let tmp = scratch("case-robot-file");
    let dir = tmp.path();
    let cases = dir.join("cases");
    std::fs::create_dir(&cases).unwrap();
    std::fs::copy(
        robots_dir().join("arous-boubaker-2014-hanging.toml"),
        cases.join("biped.toml"),
    )
    .unwrap();
    std::fs::write(cases.join("c.toml"), "[robot]\nfile = \"biped.toml\"\n").unwrap();
    let from_file = json(&fivelink(
        &["model", "--case", "cases/c.toml", "--json"],
        dir,
    ));
    let builtin = json(&fivelink(
        &["model", "--convention", "hanging", "--json"],
        dir,
    ));
    assert_eq!(from_file["convention"], "hanging");
    assert_eq!(from_file["M"], builtin["M"]);
    assert_eq!(from_file["G"], builtin["G"]);
    std::fs::write(cases.join("d.toml"), "[robot]\nfile = \"nope.toml\"\n").unwrap();
    let out = fivelink(&["model", "--case", "cases/d.toml"], dir);
    assert_input_error(&out, "nope.toml");
}
