//! Hairer's `dopri5.f`, step by step: every attempted step's error norm and next step size,
//! every stiffness estimate, every accepted state and the dense output, against the printed
//! output of the Fortran code (`tests/data/dopri5_f/`, see its README for the source).
//!
//! With the default [`Arithmetic::Hairer`] each printed number must agree to its 16 printed
//! digits (|ours − printed| ≤ 1e-15·|printed|: the print's own rounding is at most half a
//! unit in the 16th digit), i.e. the run is the Fortran's bit for bit at every step, not only
//! in its final counts. [`Arithmetic::Fast`] and [`Arithmetic::FastPortable`] must take the
//! same decisions at every step, with numbers that differ by rounding only (bounds at each
//! test).

use dopri::problems::{Arenstorf, CosineDecay, Problem, VanDerPol};
use dopri::{Arithmetic, Options, StepRecord, integrate};

fn data(name: &str) -> String {
    let path = format!("{}/tests/data/dopri5_f/{name}", env!("CARGO_MANIFEST_DIR"));
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// The value after `key =` in a printed line (Fortran `E` notation).
fn field(line: &str, key: &str) -> f64 {
    let start = line
        .find(key)
        .unwrap_or_else(|| panic!("no {key} in {line}"))
        + key.len();
    let rest = line[start..]
        .trim_start()
        .trim_start_matches('=')
        .trim_start();
    let end = rest.find([',', ' ']).unwrap_or(rest.len());
    rest[..end]
        .parse()
        .unwrap_or_else(|e| panic!("{key} in {line}: {e}"))
}

/// All numbers after `y =` in a printed line.
fn y_values(line: &str) -> Vec<f64> {
    let start = line.find("y =").expect("y =") + 3;
    line[start..]
        .split_whitespace()
        .map(|v| v.parse().expect("a number"))
        .collect()
}

/// Agreement with a number printed to 16 significant digits.
fn printed(ours: f64, printed: f64) -> bool {
    (ours - printed).abs() <= 1e-15 * printed.abs()
}

/// One printed step line: accepted?, err, h_new, and h·λ where printed.
struct Logged {
    accepted: bool,
    err: f64,
    h_new: f64,
    h_lambda: Option<f64>,
}

fn logged_steps(text: &str) -> Vec<Logged> {
    text.lines()
        .filter_map(|l| {
            let accepted = if l.starts_with("accept:") || l.starts_with("step(A)") {
                true
            } else if l.starts_with("reject:") || l.starts_with("step(R)") {
                false
            } else {
                return None;
            };
            Some(Logged {
                accepted,
                err: field(l, "err"),
                h_new: field(l, "h_new"),
                h_lambda: l.contains("h*lambda").then(|| field(l, "h*lambda")),
            })
        })
        .collect()
}

/// Compares our step records with the log: same verdict at every step, and `err`, `h_new`
/// and `h·λ` to the printed digits (Hairer) or within `rel` (Fast). Where the stiffness test
/// did not run, the driver prints the last `h·λ` (initially 0).
fn compare(steps: &[StepRecord], log: &[Logged], arith: Arithmetic, rel: f64) {
    assert_eq!(steps.len(), log.len(), "number of attempted steps");
    let mut last_hlamb = 0.0;
    let close = |ours: f64, theirs: f64| match arith {
        Arithmetic::Hairer => printed(ours, theirs),
        Arithmetic::Fast | Arithmetic::FastPortable => (ours - theirs).abs() <= rel * theirs.abs(),
    };
    for (k, (s, l)) in steps.iter().zip(log).enumerate() {
        let step = k + 1;
        assert_eq!(s.accepted, l.accepted, "step {step}: verdict");
        assert!(
            close(s.err, l.err),
            "step {step}: err {:e} vs {:e}",
            s.err,
            l.err
        );
        assert!(
            close(s.h_new, l.h_new),
            "step {step}: h_new {:e} vs {:e}",
            s.h_new,
            l.h_new
        );
        if let Some(hl) = l.h_lambda {
            last_hlamb = s.h_lambda.unwrap_or(last_hlamb);
            assert!(
                close(last_hlamb, hl),
                "step {step}: h·λ {last_hlamb:e} vs {hl:e}"
            );
        }
    }
}

#[test]
fn arenstorf_every_step_as_printed() {
    let log = logged_steps(&data("arenstorf_debug.txt"));
    assert_eq!(log.len(), 238);
    let p = Arenstorf::default();
    for arith in [
        Arithmetic::Hairer,
        Arithmetic::Fast,
        Arithmetic::FastPortable,
    ] {
        let opts = Options::default()
            .rtol(1e-7)
            .atol(1e-7)
            .h0(1e-4)
            .record_steps(true)
            .arithmetic(arith);
        let f = |t: f64, y: &[f64; 4], dy: &mut [f64; 4]| p.rhs(t, y, dy);
        let sol = integrate(f, 0.0, &p.y0(), p.tf(), &opts).unwrap();
        // Fast: err is a difference of stages (cancellation), so rounding differences show
        // in it magnified, most in the first steps where h0 = 1e-4 makes err small
        // (1.3e-4); measured ≤ 2e-6 relative in err and h_new; bound 1e-4.
        compare(sol.steps(), &log, arith, 1e-4);
        // The steps tile [t0, tf]: each starts where the last accepted one ended.
        let mut t = 0.0f64;
        for s in sol.steps() {
            assert_eq!(s.t.to_bits(), t.to_bits());
            if s.accepted {
                t += s.h;
            }
        }
    }
}

#[test]
fn van_der_pol_every_step_and_stiffness_estimate_as_printed() {
    let text = data("van_der_pol_debug.txt");
    let log = logged_steps(&text);
    assert_eq!(log.len(), 426);
    let p = VanDerPol::default();
    for arith in [
        Arithmetic::Hairer,
        Arithmetic::Fast,
        Arithmetic::FastPortable,
    ] {
        let opts = Options::default()
            .rtol(1e-3)
            .atol(1e-3)
            .h0(1e-4)
            .nstiff(1)
            .record_steps(true)
            .arithmetic(arith);
        let f = |t: f64, y: &[f64; 2], dy: &mut [f64; 2]| p.rhs(t, y, dy);
        let sol = integrate(f, 0.0, &p.y0(), p.tf(), &opts).unwrap();
        // Fast: measured ≤ 6e-10 relative in err, h_new and h·λ; bound 1e-7.
        compare(sol.steps(), &log, arith, 1e-7);
        // Warned three times, at the starts of accepted steps 32, 189 and 357 (below).
        let accepted: Vec<f64> = sol
            .steps()
            .iter()
            .filter(|s| s.accepted)
            .map(|s| s.t)
            .collect();
        let at = [32, 189, 357].map(|k| accepted[k - 1].to_bits());
        assert_eq!(
            sol.stiff_warnings()
                .iter()
                .map(|t| t.to_bits())
                .collect::<Vec<_>>(),
            at
        );
    }
    // The printed counters follow Hairer's rule from the printed h·λ: a test with h·λ > 3.25
    // counts towards stiffness (n_yes), six in a row below reset it (n_no). They reach 15
    // at the accepted steps where the Fortran prints its stiffness warning.
    let (mut yes, mut no, mut warnings, mut accepted) = (0, 0, Vec::new(), 0);
    for line in text.lines().filter(|l| l.starts_with("step(A)")) {
        accepted += 1;
        if field(line, "h*lambda") > 3.25 {
            no = 0;
            yes += 1;
            if yes == 15 {
                warnings.push(accepted);
            }
        } else {
            no += 1;
            if no == 6 {
                yes = 0;
            }
        }
        assert_eq!(
            (yes, no),
            (field(line, "n_yes") as i32, field(line, "n_no") as i32)
        );
    }
    // "… STIFF AT X = …, ACCEPTED STEP = N" (N counts accepted steps; the log's step
    // numbers count attempted ones).
    let printed_warnings: Vec<i32> = text
        .lines()
        .filter(|l| l.contains("STIFF"))
        .map(|l| field(l, "ACCEPTED STEP") as i32)
        .collect();
    assert_eq!(printed_warnings, [32, 189, 357]);
    assert_eq!(warnings, printed_warnings);
}

#[test]
fn robertson_every_accepted_state_as_printed() {
    let text = data("robertson.txt");
    let states: Vec<Vec<f64>> = text
        .lines()
        .filter(|l| l.starts_with("step ="))
        .map(y_values)
        .collect();
    assert_eq!(states.len(), 211); // y0 and 210 accepted steps
    let rober = |_t: f64, y: &[f64; 3], dy: &mut [f64; 3]| {
        dy[0] = -0.04 * y[0] + 1.0e4 * y[1] * y[2];
        dy[2] = 3.0e7 * y[1] * y[1];
        dy[1] = -dy[0] - dy[2];
    };
    let opts = Options::default().rtol(1e-2).atol(1e-8).h0(1e-6);
    let sol = integrate(rober, 0.0, &[1.0, 0.0, 0.0], 0.3, &opts).unwrap();
    assert_eq!(sol.states().len(), states.len());
    for (k, (ours, theirs)) in sol.states().iter().zip(&states).enumerate() {
        for i in 0..3 {
            assert!(
                printed(ours[i], theirs[i]),
                "accepted step {k}, y[{i}]: {:e} vs {:e}",
                ours[i],
                theirs[i]
            );
        }
    }
    // The final line: Hairer's predicted next step.
    assert!(printed(sol.next_step(), printed_h(&text)));
}

/// Dense output lines `step = …, x = X, y = …` after the initial point, with X as the driver
/// computes it: `XOUT = XOUT + dx` from `XOUT = dx` (so 1.4 is 0.1 added fourteen times,
/// 1.4000000000000004, not the printed 1.40).
fn dense_lines(text: &str, dx: f64) -> Vec<(f64, Vec<f64>)> {
    let mut xout = 0.0;
    text.lines()
        .filter(|l| l.starts_with("step ="))
        .skip(1)
        .map(|l| {
            xout += dx;
            assert!((xout - field(l, "x")).abs() < 0.005, "{l}");
            (xout, y_values(l))
        })
        .collect()
}

/// Solves `p` with `opts` and compares the dense output with the `points` lines of `file`
/// printed every `dx`, and the next step with the file's final `h =`.
fn check_dense<const N: usize, P: Problem<N>>(
    p: &P,
    opts: &Options,
    file: &str,
    dx: f64,
    points: usize,
) {
    let text = data(file);
    let lines = dense_lines(&text, dx);
    assert_eq!(lines.len(), points, "{file}");
    let sol = integrate(
        |t, y: &[f64; N], dy: &mut [f64; N]| p.rhs(t, y, dy),
        p.t0(),
        &p.y0(),
        p.tf(),
        opts,
    )
    .unwrap();
    for (x, y) in &lines {
        let ours = sol.eval(*x);
        for i in 0..N {
            assert!(
                printed(ours[i], y[i]),
                "{file}: t = {x}, y[{i}]: {:e} vs {:e}",
                ours[i],
                y[i]
            );
        }
    }
    assert!(
        printed(sol.next_step(), printed_h(&text)),
        "{file}: next step"
    );
}

/// The `h = …` line at the end of a log: Hairer's `H` on return.
fn printed_h(text: &str) -> f64 {
    field(
        text.lines().find(|l| l.starts_with("h =")).expect("h ="),
        "h",
    )
}

#[test]
fn dense_output_as_printed() {
    // y' = −50(y − cos t) with output every 0.1 and the Arenstorf orbit with output every
    // 1.0: Hairer's CONTD5 evaluated at the output times in the step containing them.
    let opts = Options::default().rtol(1e-4).atol(1e-4).h0(1e-4);
    check_dense(
        &CosineDecay::default(),
        &opts,
        "hairer_wanner_eq1.txt",
        0.1,
        14,
    );
    let opts = Options::default().rtol(1e-7).atol(1e-7).h0(1e-4);
    check_dense(&Arenstorf::default(), &opts, "arenstorf.txt", 1.0, 17);
}
