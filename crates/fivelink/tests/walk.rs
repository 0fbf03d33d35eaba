//! End-to-end tests of `fivelink walk` and `fivelink cycle` on the shipped compass gait: the
//! JSON contracts, the trajectory CSV, the published periodic gait, and bad input (one line
//! naming the argument, exit code 2; no heel strike reported as such).

mod common;

use common::{assert_input_error, fivelink, floats, json, robots_dir, scratch};
use std::path::Path;

use serde_json::Value;

fn compass() -> String {
    robots_dir().join("compass-gait.toml").display().to_string()
}

/// The published post-impact state (Spong, Holm & Lee 2007, Goswami's parameters, 3°), in
/// the file's order (θs, θns, θ̇s, θ̇ns).
const PUBLISHED: [f64; 4] = [0.2187, -0.3234, -1.0918, -0.3772];

fn list(x: &[f64]) -> String {
    x.iter()
        .map(|v| format!("{v}"))
        .collect::<Vec<_>>()
        .join(",")
}

fn cycle_from_ten_percent(dir: &Path) -> Value {
    let guess: Vec<f64> = PUBLISHED.iter().map(|v| 1.1 * v).collect();
    json(&fivelink(
        &[
            "cycle",
            "--robot",
            &compass(),
            "--guess",
            &list(&guess),
            "--json",
        ],
        dir,
    ))
}

#[test]
fn cycle_finds_the_published_gait_with_its_multipliers() {
    let tmp = scratch("cycle");
    let v = cycle_from_ten_percent(tmp.path());
    let x = floats(&v["fixed_point"]);
    assert_eq!(x.len(), 4);
    for (a, p) in x.iter().zip(PUBLISHED) {
        // Published to 4 decimals: half a unit of the last digit.
        assert!((a - p).abs() <= 0.5e-4 + 1e-9, "{a} vs published {p}");
    }
    // The Newton tolerance of the map (the 1e-10).
    assert!(v["residual"].as_f64().unwrap() <= 1e-10);
    assert!(v["iterations"].as_u64().unwrap() >= 1);
    let period = v["period"].as_f64().unwrap();
    assert!(period > 0.5 && period < 1.0, "{period}");
    let mults: Vec<Vec<f64>> = v["multipliers"]
        .as_array()
        .unwrap()
        .iter()
        .map(floats)
        .collect();
    let moduli = floats(&v["multiplier_moduli"]);
    assert_eq!(mults.len(), 4);
    for (z, r) in mults.iter().zip(&moduli) {
        assert_eq!(z.len(), 2);
        // |λ| is hypot(re, im) of the same printed numbers (shortest round-trip decimals).
        assert!((z[0].hypot(z[1]) - r).abs() <= 1e-15 * r.max(1.0));
    }
    assert!(moduli.windows(2).all(|w| w[0] >= w[1]), "by modulus");
    // The image of P lies on the post-impact surface: one multiplier vanishes up to the
    // extrapolated difference Jacobian's error (~1e-10, see walk::cycle).
    assert!(moduli[3] <= 1e-6, "{moduli:?}");
    assert_eq!(v["stable"], Value::Bool(moduli[0] < 1.0));
    assert_eq!(v["verdict"], "stable");
    assert_eq!(v["step"]["checks"]["pass"], Value::Bool(true));
    assert!(v["step"]["energy_lost"].as_f64().unwrap() > 0.0);
    assert_eq!(v["coordinates"], serde_json::json!(["ths", "thns"]));
}

#[test]
fn walk_from_the_fixed_point_repeats_it_and_writes_its_trajectory() {
    let tmp = scratch("walk");
    let dir = tmp.path();
    let c = cycle_from_ten_percent(dir);
    let x = floats(&c["fixed_point"]);
    let period = c["period"].as_f64().unwrap();
    let out = fivelink(
        &[
            "walk",
            "--robot",
            &compass(),
            "--state",
            &list(&x),
            "--steps",
            "3",
            "--csv",
            "walk.csv",
            "--json",
        ],
        dir,
    );
    let v = json(&out);
    assert_eq!(v["stopped"], Value::Null);
    let steps = v["steps"].as_array().unwrap();
    assert_eq!(steps.len(), 3);
    let mut start = x.clone();
    let mut t = 0.0;
    for (k, s) in steps.iter().enumerate() {
        assert_eq!(s["index"].as_u64().unwrap() as usize, k + 1);
        assert!((s["t"].as_f64().unwrap() - t).abs() <= 1e-12);
        let post = floats(&s["post"]);
        // A fixed point to 1e-10 in the map; the stable multipliers (|λ| < 0.6) keep the
        // deviation from growing over three steps.
        for (a, b) in post.iter().zip(&x) {
            assert!((a - b).abs() <= 1e-9, "step {k}: {a} vs {b}");
        }
        assert!((s["period"].as_f64().unwrap() - period).abs() <= 1e-9);
        assert_eq!(s["checks"]["pass"], Value::Bool(true), "{s}");
        assert_eq!(floats(&s["pre"]).len(), 4);
        assert_eq!(floats(&s["impulse"]).len(), 2);
        assert!(s["energy_lost"].as_f64().unwrap() > 0.0);
        t += s["period"].as_f64().unwrap();
        start = post;
    }
    assert_eq!(start.len(), 4);

    let csv = std::fs::read_to_string(dir.join("walk.csv")).unwrap();
    let mut lines = csv.lines();
    assert_eq!(lines.next(), Some("step,t,t_step,ths,thns,dths,dthns"));
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|c| c.parse().unwrap()).collect())
        .collect();
    assert!(rows.iter().all(|r| r.len() == 7));
    assert!(
        rows.windows(2).all(|w| w[1][1] >= w[0][1]),
        "time runs forward"
    );
    // Each step ends with its pre-impact and post-impact states at the same time. Both
    // outputs print shortest round-trip decimals of the same f64, but serde_json's default
    // parser may land one ulp off: equal to 2 ulps.
    let same = |a: &[f64], b: &[f64]| {
        a.len() == b.len()
            && a.iter()
                .zip(b)
                .all(|(x, y)| (x - y).abs() <= 2.0 * f64::EPSILON * x.abs())
    };
    for (k, s) in steps.iter().enumerate() {
        let of_step: Vec<&Vec<f64>> = rows
            .iter()
            .filter(|r| r[0].to_bits() == ((k + 1) as f64).to_bits())
            .collect();
        assert!(of_step.len() > 10, "step {k}: {} rows", of_step.len());
        let last = of_step[of_step.len() - 1];
        let before = of_step[of_step.len() - 2];
        assert!(same(&last[3..], &floats(&s["post"])), "step {k}: {last:?}");
        assert!(
            same(&before[3..], &floats(&s["pre"])),
            "step {k}: {before:?}"
        );
        assert!(same(&last[2..3], &[s["period"].as_f64().unwrap()]));
    }
}

#[test]
fn text_output_names_the_verdict() {
    let tmp = scratch("text");
    let guess: Vec<f64> = PUBLISHED.iter().map(|v| 1.1 * v).collect();
    let out = fivelink(
        &["cycle", "--robot", &compass(), "--guess", &list(&guess)],
        tmp.path(),
    );
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("fixed point"), "{text}");
    assert!(text.lines().any(|l| l.starts_with("stable")), "{text}");
}

#[test]
fn a_slope_override_changes_the_gait() {
    let tmp = scratch("slope");
    let a = fivelink(
        &[
            "walk",
            "--robot",
            &compass(),
            "--state",
            &list(&PUBLISHED),
            "--json",
        ],
        tmp.path(),
    );
    let b = fivelink(
        &[
            "walk",
            "--robot",
            &compass(),
            "--state",
            &list(&PUBLISHED),
            "--slope",
            "3",
            "--json",
        ],
        tmp.path(),
    );
    let c = fivelink(
        &[
            "walk",
            "--robot",
            &compass(),
            "--state",
            &list(&PUBLISHED),
            "--slope",
            "4",
            "--json",
        ],
        tmp.path(),
    );
    let (a, b, c) = (json(&a), json(&b), json(&c));
    // The file's slope is 3 * PI / 180; the option's is 3_f64.to_radians() = 3 * (PI / 180):
    // equal to one rounding.
    assert!((a["slope"].as_f64().unwrap() - b["slope"].as_f64().unwrap()).abs() <= 1e-17);
    assert!((c["slope"].as_f64().unwrap() - 4f64.to_radians()).abs() <= 0.0);
    let pa = a["steps"][0]["period"].as_f64().unwrap();
    let pc = c["steps"][0]["period"].as_f64().unwrap();
    assert!((pa - pc).abs() > 1e-6, "{pa} {pc}");
}

#[test]
fn bad_input_names_the_argument_and_exits_2() {
    let tmp = scratch("bad");
    let dir = tmp.path();
    let text = std::fs::read_to_string(robots_dir().join("compass-gait.toml")).unwrap();
    let cut = text.find("[walking]").unwrap();
    std::fs::write(dir.join("no-walking.toml"), &text[..cut]).unwrap();
    let good = list(&PUBLISHED);
    let cg = compass();
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (
            vec!["walk", "--robot", "no-walking.toml", "--state", &good],
            "[walking]",
        ),
        (
            vec!["cycle", "--robot", "no-walking.toml", "--guess", &good],
            "[walking]",
        ),
        (
            vec!["walk", "--robot", "missing.toml", "--state", &good],
            "--robot",
        ),
        (
            vec!["walk", "--robot", &cg, "--state", "0.2,-0.3,-1"],
            "--state",
        ),
        (
            vec!["cycle", "--robot", &cg, "--guess", "0.2,-0.3,-1,-0.4,0"],
            "--guess",
        ),
        (
            vec!["walk", "--robot", &cg, "--state", "0.2,-0.3,-1,inf"],
            "--state",
        ),
        (
            vec!["walk", "--robot", &cg, "--state", "0.2,-0.3,x,-0.4"],
            "--state",
        ),
        (
            vec!["cycle", "--robot", &cg, "--guess", "0.2,NaN,-1,-0.4"],
            "--guess",
        ),
        (
            vec!["walk", "--robot", &cg, "--state", &good, "--slope", "95"],
            "--slope",
        ),
        (
            vec!["walk", "--robot", &cg, "--state", &good, "--slope", "nan"],
            "--slope",
        ),
        (
            vec!["walk", "--robot", &cg, "--state", &good, "--steps", "0"],
            "--steps",
        ),
        (
            vec!["walk", "--robot", &cg, "--state", &good, "--max-time", "-1"],
            "--max-time",
        ),
        (vec!["walk", "--robot", &cg], "required"),
        // The period is ~0.73 s: nothing strikes within 0.1 s.
        (
            vec![
                "walk",
                "--robot",
                &cg,
                "--state",
                &good,
                "--max-time",
                "0.1",
            ],
            "no heel strike",
        ),
        (
            vec![
                "cycle",
                "--robot",
                &cg,
                "--guess",
                &good,
                "--max-time",
                "0.1",
            ],
            "no heel strike",
        ),
        // Thrown backwards: the stance leg falls flat, the hip through the ground.
        (
            vec!["walk", "--robot", &cg, "--state", "0.2,-0.3,3,0"],
            "the hip passed below the ground",
        ),
        // Zero iterations from a guess that is not a fixed point to 1e-10.
        (
            vec![
                "cycle",
                "--robot",
                &cg,
                "--guess",
                &good,
                "--max-iterations",
                "0",
            ],
            "no periodic gait found",
        ),
    ];
    for (args, needle) in cases {
        let out = fivelink(&args, dir);
        assert_input_error(&out, needle);
        if [
            "no heel strike",
            "no periodic gait found",
            "the hip passed below the ground",
        ]
        .contains(&needle)
        {
            let err = String::from_utf8_lossy(&out.stderr);
            assert!(
                err.contains(if args[0] == "walk" {
                    "--state"
                } else {
                    "--guess"
                }),
                "{err}"
            );
        }
    }
}

#[test]
fn a_walk_that_falls_reports_the_steps_made_and_exits_1() {
    let tmp = scratch("falls");
    // On level ground the passive compass gait loses energy at every impact and falls
    // (measured: two steps, then the stance leg falls back flat and the hip passes below
    // the ground in the third; without the hip's guard the walk went on through the ground
    // to "no heel strike" at step 16).
    let out = fivelink(
        &[
            "walk",
            "--robot",
            &compass(),
            "--state",
            &list(&PUBLISHED),
            "--slope",
            "0",
            "--steps",
            "40",
            "--json",
        ],
        tmp.path(),
    );
    assert_eq!(out.status.code(), Some(1));
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    let made = v["steps"].as_array().unwrap().len();
    assert!((1..40).contains(&made), "{made}");
    let why = v["stopped"].as_str().unwrap();
    assert!(why.contains("the hip passed below the ground"), "{why}");
    assert!(why.starts_with(&format!("step {}", made + 1)), "{why}");
}
