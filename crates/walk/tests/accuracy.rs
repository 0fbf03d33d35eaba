//! What the default integration tolerance ([`walk::DEFAULT_TOLERANCE`]) costs in accuracy:
//! the step-to-step map and the fixed point against a reference run at rtol = atol = 1e-13,
//! on the compass gait's robot file (fixed-size route; `tests/robots.rs` shows the dynamic
//! route steps alike to 1e-12). The reference is checked against a tighter run and against
//! the other integrator (DOP853, the default, against DOPRI5).

mod common;

use common::PUBLISHED_FIXED_POINT;
use std::path::PathBuf;
use walk::{CycleOptions, DEFAULT_TOLERANCE, Walker, find_cycle};

type Compass = Walker<walk::FixedRobotDynamics<2, 0>>;

fn walker(tol: f64) -> Compass {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../robots/compass-gait.toml");
    let mut w = walk::fixed_walker::<2, 0>(&model::robot_file::load(&path).unwrap(), None).unwrap();
    w.options.rtol = tol;
    w.options.atol = tol;
    w
}

fn max_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

fn guess() -> Vec<f64> {
    PUBLISHED_FIXED_POINT.iter().map(|v| 1.1 * v).collect()
}

#[test]
fn the_reference_run_is_converged() {
    // 1e-13 and 1e-14 differ by 3.6e-13 and 7.7e-14 (measured), and two different methods at
    // 1e-13 (DOP853 and DOPRI5, independent tableaus and error estimators) by 1.9e-13 and
    // 2.4e-13: the reference is good to ~4e-13, far below the errors measured against it.
    let (r13, r14) = (walker(1e-13), walker(1e-14));
    let mut r5 = walker(1e-13);
    r5.options.integrator = walk::Integrator::Dopri5;
    for x in [PUBLISHED_FIXED_POINT.to_vec(), guess()] {
        let reference = r13.step(&x).unwrap().post;
        let d = max_diff(&reference, &r14.step(&x).unwrap().post);
        assert!(d <= 1e-12, "{d:e}");
        let d = max_diff(&reference, &r5.step(&x).unwrap().post);
        assert!(d <= 1e-12, "DOPRI5 {d:e}");
    }
}

#[test]
fn the_step_map_at_the_default_tolerance_is_accurate_to_well_inside_1e_10() {
    let (w, reference) = (walker(DEFAULT_TOLERANCE), walker(1e-13));
    assert_eq!(w.options, walk::StepOptions::default());
    for x in [PUBLISHED_FIXED_POINT.to_vec(), guess()] {
        let (s, r) = (w.step(&x).unwrap(), reference.step(&x).unwrap());
        let d = max_diff(&s.post, &r.post);
        // Measured 3.0e-11 at the fixed point, 3.2e-12 at the guess (DOPRI5: 3.8e-11 and
        // 4.9e-11); the fixed-point search stops at 1e-10, so the map must be better than that.
        assert!(d <= 1e-10, "map error {d:e} at {x:?}");
        assert!((s.duration - r.duration).abs() <= 1e-10);
        // The integrator is what buys the speed: DOP853 takes fewer than half of DOPRI5's
        // right-hand sides at this tolerance (measured 314 and 304 against 687 and ~680).
        let mut five = walker(DEFAULT_TOLERANCE);
        five.options.integrator = walk::Integrator::Dopri5;
        let five = five.step(&x).unwrap();
        assert!(max_diff(&five.post, &r.post) <= 1e-10);
        assert!(
            s.evaluations * 2 < five.evaluations,
            "{} vs {}",
            s.evaluations,
            five.evaluations
        );
    }
}

#[test]
fn the_fixed_point_at_the_default_tolerance_is_the_reference_fixed_point() {
    let opts = CycleOptions::default();
    let c = find_cycle(&walker(DEFAULT_TOLERANCE), &guess(), &opts).unwrap();
    let r = find_cycle(&walker(1e-13), &guess(), &opts).unwrap();
    // Newton converges quadratically on the computed map: the residual ends far below the
    // 1e-10 asked (measured 9.2e-15), the computed map being smooth at that scale.
    assert!(c.residual <= 1e-10, "{:e}", c.residual);
    // x* moves by (I − DP)⁻¹ times the map's error: measured 2.4e-11.
    let d = max_diff(&c.fixed_point, &r.fixed_point);
    assert!(d <= 1e-10, "fixed point {d:e} from the reference");
    // Spong, Holm & Lee (2007), 4 decimals: within half a unit of the last digit.
    for (x, p) in c.fixed_point.iter().zip(PUBLISHED_FIXED_POINT) {
        assert!((x - p).abs() <= 0.5e-4, "{x} vs published {p}");
    }
    // The multipliers from the finite-difference Jacobian (step ε^{1/3}, error ~ε^{2/3}
    // ~ 1e-7 at worst): measured within 2.7e-9 of the reference's (the vanishing fourth one
    // is that far from 0; the others within 8.3e-10).
    for (a, b) in c.multipliers.iter().zip(&r.multipliers) {
        assert!((a.abs() - b.abs()).abs() <= 1e-8, "{a:?} vs {b:?}");
    }
    assert!((c.period - r.period).abs() <= 1e-10);
}
