//! The walking layer on the shipped robot files, through the general model.

mod common;

use common::{GOSWAMI, PUBLISHED_FIXED_POINT};
use proptest::prelude::*;
use std::path::PathBuf;
use walk::{CycleOptions, Dynamics, find_cycle};

fn robot(name: &str) -> model::spec::RobotSpec {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../robots")
        .join(name);
    model::robot_file::load(&path).unwrap()
}

const WALKING_ROBOTS: [&str; 4] = [
    "compass-gait.toml",
    "arous-boubaker-2014.toml",
    "arous-boubaker-2014-hanging.toml",
    "rabbit.toml",
];

#[test]
fn compass_gait_file_steps_like_the_independent_fixture() {
    let file = walk::walker(&robot("compass-gait.toml"), None).unwrap();
    let fixture = GOSWAMI.walker();
    assert!((file.ground.slope - fixture.ground.slope).abs() <= 1e-16);
    let a = file.step(&PUBLISHED_FIXED_POINT).unwrap();
    let b = fixture.step(&PUBLISHED_FIXED_POINT).unwrap();
    // Two models of the same robot, equal to rounding (~1e-15 per evaluation); the
    // integrator's steps amplify rounding differences by at most the step count (~100).
    assert!((a.duration - b.duration).abs() <= 1e-12);
    for (x, y) in a.post.iter().zip(&b.post) {
        assert!((x - y).abs() <= 1e-12, "{x} vs {y}");
    }
}

#[test]
fn compass_gait_file_finds_the_published_gait() {
    let file = walk::walker(&robot("compass-gait.toml"), None).unwrap();
    let guess: Vec<f64> = PUBLISHED_FIXED_POINT.iter().map(|v| 1.1 * v).collect();
    let cycle = find_cycle(&file, &guess, &CycleOptions::default()).unwrap();
    assert!(cycle.residual <= 1e-10);
    for (x, p) in cycle.fixed_point.iter().zip(PUBLISHED_FIXED_POINT) {
        assert!((x - p).abs() <= 0.5e-4 + 1e-9, "{x} vs published {p}");
    }
    assert!(cycle.stable);
}

#[test]
fn slope_override_replaces_the_files_slope() {
    let w = walk::walker(&robot("compass-gait.toml"), Some(0.07)).unwrap();
    assert!((w.ground.slope - 0.07).abs() <= 0.0);
}

#[test]
fn a_robot_without_walking_is_an_error() {
    let mut spec = robot("compass-gait.toml");
    spec.walking = None;
    assert!(matches!(
        walk::walker(&spec, None),
        Err(walk::Error::NoWalking)
    ));
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, rng_seed: proptest::test_runner::RngSeed::Fixed(14), ..ProptestConfig::default() })]

    /// The impact's own checks on every shipped walking robot at random states near its
    /// nominal posture (every coordinate within ±0.5 rad of the file's zero or of the
    /// paper's θ = π/2, rates within ±3 rad/s).
    #[test]
    fn impact_passes_its_own_checks_on_every_shipped_walking_robot(
        dq in proptest::collection::vec(-3.0f64..3.0, 5),
        dev in proptest::collection::vec(-0.5f64..0.5, 5),
    ) {
        for name in WALKING_ROBOTS {
            let w = walk::walker(&robot(name), None).unwrap();
            let n = w.model.dof();
            let base = if name.starts_with("arous") { std::f64::consts::FRAC_PI_2 } else { 0.0 };
            let mut pre: Vec<f64> = dev[..n].iter().map(|d| base + d).collect();
            pre.extend_from_slice(&dq[..n]);
            let (_, imp, c) = w.impact_and_swap(&pre).unwrap();
            let scale = w.model.kinetic_energy(&pre[..n], &pre[n..]).max(1.0);
            // Momentum about the strike point, before (old labels) and after (new labels):
            // rounding of sums of ~10 terms of size ≤ |L|.
            prop_assert!(c.momentum_error <= 1e-12 * c.momentum.max(1.0), "{name}: {c:?}");
            // The KKT solve's rounding.
            prop_assert!(c.constraint_residual <= 1e-12, "{name}: {c:?}");
            // A plastic impact never creates energy (up to rounding of T).
            prop_assert!(c.energy_lost >= -1e-12 * scale, "{name}: {c:?}");
            prop_assert!((c.energy_lost - imp.energy_lost).abs() <= 1e-11 * scale, "{name}: {c:?}");
            // The legs are symmetric in every shipped file, so the swap is a mirror.
            prop_assert!(c.swap_mismatch <= 1e-12, "{name}: {c:?}");
        }
    }
}

#[test]
fn the_fixed_size_route_steps_like_the_dynamic_route() {
    let spec = robot("compass-gait.toml");
    let dynamic = walk::walker(&spec, None).unwrap();
    let fixed = walk::fixed_walker::<2, 0>(&spec, None).unwrap();
    let a = dynamic.step(&PUBLISHED_FIXED_POINT).unwrap();
    let b = fixed.step(&PUBLISHED_FIXED_POINT).unwrap();
    // The same model evaluated by two routes, equal to rounding (~1e-15 per evaluation);
    // the integrator's ~100 steps amplify it by at most their number.
    assert!((a.duration - b.duration).abs() <= 1e-12);
    for (x, y) in a.post.iter().zip(&b.post) {
        assert!((x - y).abs() <= 1e-12, "{x} vs {y}");
    }
    let guess: Vec<f64> = PUBLISHED_FIXED_POINT.iter().map(|v| 1.1 * v).collect();
    let cycle = find_cycle(&fixed, &guess, &CycleOptions::default()).unwrap();
    assert!(cycle.residual <= 1e-10);
    for (x, p) in cycle.fixed_point.iter().zip(PUBLISHED_FIXED_POINT) {
        assert!((x - p).abs() <= 0.5e-4 + 1e-9, "{x} vs published {p}");
    }
    // A spec of the wrong size is a typed error, not a panic.
    assert!(walk::fixed_walker::<3, 0>(&spec, None).is_err());
}

/// The compass gait's hip is at l (−sin θs, cos θs), its height above the slope γ is
/// l cos(θs + γ): it reaches the ground when the stance leg lies flat, θs = π/2 − γ.
fn hip_height(spec: &model::spec::RobotSpec, ths: f64) -> f64 {
    let walking = spec.walking.as_ref().unwrap();
    let l = spec.links[0].length.value;
    l * (ths + walking.slope.value).cos()
}

#[test]
fn a_hip_through_the_ground_ends_the_step_as_a_fall_on_both_routes() {
    let spec = robot("compass-gait.toml");
    // Thrown backwards: the stance leg rotates back and falls flat before the swing foot
    // can strike ahead (without the hip's guard: no heel strike within the time limit).
    let x0 = [0.2, -0.3, 3.0, 0.0];
    let dynamic = walk::walker(&spec, None).unwrap();
    let fixed = walk::fixed_walker::<2, 0>(&spec, None).unwrap();
    assert_eq!(dynamic.model.guarded_points(), ["hip".to_string()]);
    let mut times = Vec::new();
    for err in [dynamic.step(&x0), fixed.step(&x0)] {
        match err {
            Err(walk::Error::ThroughGround { point, t }) => {
                assert_eq!(point, "hip");
                times.push(t);
            }
            other => panic!("expected a fall, got {other:?}"),
        }
    }
    assert!(
        times[0] > 0.0 && (times[0] - times[1]).abs() <= 1e-12,
        "{times:?}"
    );
    // Independently of the walker's events: integrate the pinned model to that time with
    // dopri and look at θs there, where the hip must be on the ground (the event is
    // located to ~1e-12 in t; the hip moves at ~3 m/s).
    let fm = model::tree::FixedModel::<2, 0>::new(&spec).unwrap();
    let rhs = |_t: f64, y: &[f64; 4], dy: &mut [f64; 4]| {
        let v = nalgebra::SVector::<f64, 2>::new;
        let a = fm
            .forward_dynamics(&v(y[0], y[1]), &v(y[2], y[3]), &nalgebra::SVector::zeros())
            .unwrap();
        *dy = [y[2], y[3], a[0], a[1]];
    };
    let opts = dopri::Options::default().rtol(1e-12).atol(1e-12);
    let sol = dopri::integrate(rhs, 0.0, &x0, times[0], &opts).unwrap();
    let ths = sol.last().1[0];
    assert!(
        hip_height(&spec, ths).abs() <= 1e-9,
        "hip at {}",
        hip_height(&spec, ths)
    );
    // Just before it the hip was above the ground: the first crossing, not a later one.
    let before = dopri::integrate(rhs, 0.0, &x0, 0.99 * times[0], &opts).unwrap();
    assert!(hip_height(&spec, before.last().1[0]) > 0.0);
}

#[test]
fn a_start_with_the_hip_below_the_ground_is_a_fall_at_once() {
    let spec = robot("compass-gait.toml");
    let w = walk::walker(&spec, None).unwrap();
    // θs = 1.6 > π/2 − γ: the stance leg leans back below the slope.
    assert!(hip_height(&spec, 1.6) < 0.0);
    assert!(matches!(
        w.step(&[1.6, -0.3, 0.0, 0.0]),
        Err(walk::Error::ThroughGround { ref point, t }) if point == "hip" && t == 0.0
    ));
    // A walk stops there with the reason and no step.
    let walk = w.walk(&[1.6, -0.3, 0.0, 0.0], 3);
    assert!(walk.steps.is_empty());
    assert!(
        walk.stopped
            .unwrap()
            .to_string()
            .contains("hip passed below the ground")
    );
}

#[test]
fn every_named_point_but_the_swing_point_is_guarded() {
    // The paper's five-link files name the stance knee, the hip, the torso tip and the swing
    // knee besides the swing ankle; RABBIT the hip, the torso tip and the swing knee.
    let names = |file: &str| {
        walk::walker(&robot(file), None)
            .unwrap()
            .model
            .guarded_points()
            .to_vec()
    };
    assert_eq!(
        names("arous-boubaker-2014.toml"),
        ["stance knee", "hip", "torso tip", "swing knee"]
    );
    assert_eq!(names("rabbit.toml"), ["hip", "torso tip", "swing knee"]);
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 256,
        rng_seed: proptest::test_runner::RngSeed::Fixed(3),
        failure_persistence: None,
        ..ProptestConfig::default()
    })]

    /// Both legs together (ths = thns puts the swing foot on the stance foot, 1e-16 m to
    /// either side by rounding) is not a heel strike: a step from there ends in a real strike
    /// ahead of the stance foot, a fall or no strike, never in a step of length zero (which it
    /// was before the guard treated a foot within 1 nm as not ahead).
    #[test]
    fn legs_together_is_not_a_zero_length_step(
        th in -0.4f64..0.4, dths in -2.0f64..2.0, dthns in -3.0f64..3.0
    ) {
        let w = walk::fixed_walker::<2, 0>(&robot("compass-gait.toml"), None).unwrap();
        if let Ok(s) = w.step(&[th, th, dths, dthns]) {
            let strike = w.model.swing_point(&s.pre[..2]);
            // Ahead beyond the 1 nm within which the feet count as together (a strike a
            // fraction of a millimetre ahead is a real, if short, step: legs that part
            // slowly from the vertical).
            prop_assert!(w.ground.ahead(strike) > 1e-9, "{:?} after {} s", strike, s.duration);
            prop_assert!(s.duration > 0.0);
        }
    }
}
