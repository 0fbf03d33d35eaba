//! Hairer's DOP853 (`dopri::dop853_with_events`): a published run of `dop853.f`, its accuracy
//! against DOPRI5, events on the 7th-order extension, and the options it refuses.
//!
//! Source of the reference numbers: the output of Hairer's Fortran `dop853.f` on Van der
//! Pol's equation committed by the russell project (github.com/cpmech/russell, file
//! `russell_ode/data/fortran_dop853_van_der_pol_debug.txt`; driver `examples/dop853_vdp_debug.f`
//! of github.com/cpmech/hwode: ε = 1e-3, y0 = (2, 0), x = 0..2, RTOL = ATOL = 1e-9,
//! H = 1e-6, all other parameters default).
#![allow(
    clippy::excessive_precision,
    reason = "printed digits are kept as printed"
)]
#![allow(
    clippy::float_cmp,
    reason = "a terminal event's time and state are the solution's end, exactly"
)]

use dopri::problems::{Arenstorf, Problem};
use dopri::{Direction, Error, Event, Options, Output, Stats, dop853_with_events};

fn van_der_pol(eps: f64) -> impl Fn(f64, &[f64; 2], &mut [f64; 2]) + Copy {
    move |_t, y, dy| {
        dy[0] = y[1];
        dy[1] = ((1.0 - y[0] * y[0]) * y[1] - y[0]) / eps;
    }
}

/// y'' = −y as a first-order system: from (1, 0), y = cos t, y' = −sin t.
fn oscillator(_t: f64, y: &[f64; 2], dy: &mut [f64; 2]) {
    dy[0] = y[1];
    dy[1] = -y[0];
}

#[test]
fn van_der_pol_matches_dop853_f() {
    let opts = Options::dop853().rtol(1e-9).atol(1e-9).h0(1e-6);
    let sol = dop853_with_events(van_der_pol(1e-3), 0.0, &[2.0, 0.0], 2.0, &opts, &mut []).unwrap();
    // Step counts exactly: 1469 attempted steps, each decided as the Fortran decided it.
    assert_eq!(
        sol.stats(),
        Stats {
            nfev: 17509,
            nstep: 1469,
            naccept: 1348,
            nreject: 121
        }
    );
    // The final state and step to the 16 printed digits: the same operations in the same
    // order give the Fortran's bits, so only the print's rounding (≤ 1e-15 relative) separates
    // them after 1469 steps.
    let y = sol.last().1;
    for (ours, printed) in y
        .iter()
        .zip([1.763234540172087E+00, -8.356886819301910E-01])
    {
        assert!(
            (ours - printed).abs() <= 1e-15 * printed.abs(),
            "{ours} vs {printed}"
        );
    }
    let printed_h = 8.656983588595286E-04;
    assert!((sol.next_step() - printed_h).abs() <= 1e-15 * printed_h);
    // Calls made: one per stage (12 per attempt but the first, FSAL), HINIT not called.
    assert_eq!(sol.f_calls(), 1 + 11 * 1469 + 1348);
}

#[test]
fn arenstorf_orbit_agrees_with_dopri5_and_needs_fewer_evaluations() {
    let p = Arenstorf::default();
    let f = |t: f64, y: &[f64; 4], dy: &mut [f64; 4]| p.rhs(t, y, dy);
    let tight = |o: Options| o.rtol(1e-12).atol(1e-12).dense(false);
    let ours = dop853_with_events(
        f,
        p.t0(),
        &p.y0(),
        p.tf(),
        &tight(Options::dop853()),
        &mut [],
    )
    .unwrap();
    let five = dopri::integrate(f, p.t0(), &p.y0(), p.tf(), &tight(Options::default())).unwrap();
    // Both are within ~1e-9 of the true orbit at this tolerance (the moon's close pass
    // amplifies local errors ~1e3): they agree to 1e-7, far inside the orbit's scale 1.
    for (a, b) in ours.last().1.iter().zip(five.last().1) {
        assert!((a - b).abs() <= 1e-7, "{a} vs {b}");
    }
    // The orbit is periodic: back to the start.
    for (a, b) in ours.last().1.iter().zip(p.y0()) {
        assert!((a - b).abs() <= 1e-7, "{a} vs {b}");
    }
    assert!(
        ours.f_calls() * 2 < five.f_calls(),
        "{} vs {}",
        ours.f_calls(),
        five.f_calls()
    );
}

#[test]
fn events_are_located_on_the_extension() {
    // y'' = −y from (1, 0): y = cos t, y' = −sin t. Zeros of y at π/2 (falling) and 3π/2
    // (rising); the terminal one at 3π/2 ends the run.
    let f = oscillator;
    let opts = Options::dop853().rtol(1e-12).atol(1e-12);
    let mut events = [
        Event::new(|_t, y: &[f64; 2]| y[0]).direction(Direction::Falling),
        Event::new(|_t, y: &[f64; 2]| y[0])
            .direction(Direction::Rising)
            .terminal(true),
    ];
    let sol = dop853_with_events(f, 0.0, &[1.0, 0.0], 10.0, &opts, &mut events).unwrap();
    let hits = sol.events();
    assert_eq!(hits.len(), 2);
    let pi = std::f64::consts::PI;
    // The zero to Brent's 0.5e-12 relative time tolerance (plus the solution's ~1e-12
    // error); the state there to the solution's accuracy: the 7th-order extension is as good
    // as the steps themselves at this tolerance.
    for (hit, (t, dir)) in hits.iter().zip([
        (pi / 2.0, Direction::Falling),
        (1.5 * pi, Direction::Rising),
    ]) {
        assert_eq!(hit.direction, dir);
        assert!((hit.t - t).abs() <= 1e-11, "{} vs {t}", hit.t);
        assert!((hit.y[1] + t.sin()).abs() <= 1e-11);
        assert!(hit.y[0].abs() <= 1e-11);
    }
    let (t_end, y_end) = sol.last();
    assert_eq!(t_end, hits[1].t);
    assert_eq!(y_end, &hits[1].y);
    assert!(sol.terminal_event().is_some_and(|e| e.index == 1));
    // The initial derivative, HINIT's one, 11 per attempted step, the new point's per
    // accepted step, and two extensions (one per step with a crossing), three calls each.
    let st = sol.stats();
    assert_eq!(sol.f_calls(), 2 + 11 * st.nstep + st.naccept + 2 * 3);
}

#[test]
fn refined_output_lies_on_the_solution() {
    // y'' = −y: Refine(5) puts four points inside every step, from the extension (three more
    // evaluations per step), each within the run's accuracy (~1e-12 at this tolerance) of
    // cos t; the step ends are the same as without refinement.
    let f = oscillator;
    let opts = Options::dop853().rtol(1e-12).atol(1e-12);
    let plain = dop853_with_events(f, 0.0, &[1.0, 0.0], 10.0, &opts, &mut []).unwrap();
    let fine = dop853_with_events(
        f,
        0.0,
        &[1.0, 0.0],
        10.0,
        &opts.output(Output::Refine(5)),
        &mut [],
    )
    .unwrap();
    let steps = plain.times().len() - 1;
    assert_eq!(fine.times().len(), 1 + 5 * steps);
    assert_eq!(fine.stats(), plain.stats());
    assert_eq!(fine.f_calls(), plain.f_calls() + 3 * steps);
    for (t, y) in fine.times().iter().zip(fine.states()) {
        assert!((y[0] - t.cos()).abs() <= 1e-11, "t = {t}");
        assert!((y[1] + t.sin()).abs() <= 1e-11, "t = {t}");
    }
    for w in fine.times().windows(2) {
        assert!(w[1] > w[0]);
    }
}

#[test]
fn options_it_does_not_implement_are_refused() {
    let f = |_t: f64, y: &[f64; 1], dy: &mut [f64; 1]| dy[0] = -y[0];
    let run = |o: Options| dop853_with_events(f, 0.0, &[1.0], 1.0, &o, &mut []).map(|_| ());
    let base = Options::dop853();
    for (o, what) in [
        (base.clone().dense(true), "dense"),
        (
            base.clone().output(Output::Times(vec![0.5])),
            "chosen times",
        ),
        (base.clone().fixed_step(0.1), "fixed-step"),
        (
            base.clone().arithmetic(dopri::Arithmetic::FastPortable),
            "arithmetic",
        ),
        (base.clone().stiffness(dopri::Stiffness::Warn), "stiffness"),
    ] {
        match run(o) {
            Err(Error::InvalidOptions(m)) => assert!(m.contains(what), "{m}"),
            other => panic!("{what}: {other:?}"),
        }
    }
    // The defaults run, and Output::Times(vec![]) (no output at all) too.
    assert!(run(base.clone()).is_ok());
    assert!(run(base.output(Output::Times(Vec::new()))).is_ok());
}
