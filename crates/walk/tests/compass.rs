//! The compass gait against its published impact law and periodic gait, on the independent
//! point-mass fixture of `common`.

mod common;

use common::{Compass, GOSWAMI, PUBLISHED_FIXED_POINT};
use proptest::prelude::*;
use walk::{CycleOptions, Error, Ground, find_cycle, impact, map_jacobian};

/// Goswami, Thuilot & Espiau (1998), "A study of the passive gait of a compass-like biped
/// robot", IJRR 17(12): the impact law Q⁺(α) θ̇⁺ = Q⁻(α) θ̇⁻ in Goswami's order
/// θ = (θns, θs), α = (θns⁻ − θs⁻)/2 (half the inter-leg angle). Returns Q⁺ θ̇⁺ − Q⁻ θ̇⁻
/// and the scale |Q⁻ θ̇⁻|.
fn goswami_residual(
    c: &Compass,
    alpha: f64,
    dth_minus: [f64; 2],
    dth_plus: [f64; 2],
) -> (f64, f64) {
    let (m, mh, a, b, l) = (c.m, c.mh, c.a, c.b, c.l());
    let c2 = (2.0 * alpha).cos();
    let qm = [
        [-m * a * b, -m * a * b + (mh * l * l + 2.0 * m * a * l) * c2],
        [0.0, -m * a * b],
    ];
    let qp = [
        [
            m * b * (b - l * c2),
            m * l * (l - b * c2) + m * a * a + mh * l * l,
        ],
        [m * b * b, -m * b * l * c2],
    ];
    let mv = |q: [[f64; 2]; 2], v: [f64; 2]| {
        [
            q[0][0] * v[0] + q[0][1] * v[1],
            q[1][0] * v[0] + q[1][1] * v[1],
        ]
    };
    let (p, n) = (mv(qp, dth_plus), mv(qm, dth_minus));
    ((p[0] - n[0]).hypot(p[1] - n[1]), n[0].hypot(n[1]))
}

/// The impact of the walking layer (KKT on the extended model, then the swap) in Goswami's
/// order: returns (θ⁺, θ̇⁺) for file-order (θs, θns) pre-impact state.
fn impact_and_swap(c: &Compass, q: [f64; 2], dq: [f64; 2]) -> ([f64; 2], [f64; 2], walk::Impact) {
    let w = c.walker();
    let imp = impact(&w.model, &w.ground, &q, &dq).unwrap();
    let (qn, dqn) = w.swap.apply(&q, &imp.dq_extended[..2]);
    ([qn[1], qn[0]], [dqn[1], dqn[0]], imp)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, rng_seed: proptest::test_runner::RngSeed::Fixed(14), ..ProptestConfig::default() })]

    #[test]
    fn impact_equals_goswamis_law_at_random_states(
        ths in -0.6f64..0.6, thns in -0.6f64..0.6, dths in -3.0f64..3.0, dthns in -3.0f64..3.0,
        m in 0.5f64..10.0, mh in 0.5f64..20.0, a in 0.1f64..1.0, b in 0.1f64..1.0,
    ) {
        let c = Compass { m, mh, a, b, ..GOSWAMI };
        let (th_plus, dth_plus, imp) = impact_and_swap(&c, [ths, thns], [dths, dthns]);
        // θ⁺ = (θs⁻, θns⁻) in Goswami's order: the swap exchanges the legs exactly (a
        // direction reversed by π and back; only the rounding of the ± π).
        prop_assert!((th_plus[0] - ths).abs() <= 1e-15 && (th_plus[1] - thns).abs() <= 1e-15);
        let alpha = (thns - ths) / 2.0;
        let (res, scale) = goswami_residual(&c, alpha, [dthns, dths], dth_plus);
        // LU of a 6×6 KKT system with entries up to ~25 and O(1) condition: rounding of a
        // few ulps of the largest product; 1e-13 of the momentum scale.
        prop_assert!(res <= 1e-13 * scale.max(1.0), "residual {res:e}, scale {scale:e}");
        prop_assert!(imp.constraint_residual <= 1e-13);
        prop_assert!(imp.energy_lost >= -1e-12 * scale.max(1.0));
    }
}

#[test]
fn published_fixed_point_is_found_from_a_guess_ten_percent_away() {
    let walker = GOSWAMI.walker();
    let guess: Vec<f64> = PUBLISHED_FIXED_POINT.iter().map(|v| 1.1 * v).collect();
    let cycle = find_cycle(&walker, &guess, &CycleOptions::default()).unwrap();
    assert!(cycle.residual <= 1e-10, "residual {:e}", cycle.residual);
    for (x, p) in cycle.fixed_point.iter().zip(PUBLISHED_FIXED_POINT) {
        // Published to 4 decimals: within half a unit of the last digit (plus the fixed
        // point's own error, ~1e-10).
        assert!((x - p).abs() <= 0.5e-4 + 1e-9, "{x} vs published {p}");
    }
    assert!(cycle.stable);
    assert_eq!(cycle.multipliers.len(), 4);
    // P's image lies on the post-impact surface, so one multiplier is 0; the extrapolated
    // differences leave an error of ~1e-10 in DP.
    let smallest = cycle.multipliers.last().unwrap().abs();
    assert!(smallest <= 1e-8, "smallest multiplier {smallest:e}");
    assert!(cycle.multipliers[0].abs() < 1.0 && cycle.multipliers[0].abs() > 0.1);
    assert!(cycle.period > 0.5 && cycle.period < 1.0, "{}", cycle.period);
}

#[test]
fn jacobian_predicts_the_map_along_a_direction_it_was_not_built_from() {
    let walker = GOSWAMI.walker();
    let x: Vec<f64> = PUBLISHED_FIXED_POINT.to_vec();
    let (jac, _) = map_jacobian(&walker, &x).unwrap();
    let v = [0.3, -0.5, 0.7, 0.4];
    // A different step than the Jacobian's (ε^{1/3} = 2.7e-4 and half of it), along a diagonal
    // direction, extrapolated the same way.
    let e = 3e-4;
    let at = |s: f64| {
        let y: Vec<f64> = x.iter().zip(v).map(|(a, b)| a + s * b).collect();
        walker.step(&y).unwrap().post
    };
    let (p, m, ph, mh) = (at(e), at(-e), at(0.5 * e), at(-0.5 * e));
    for i in 0..4 {
        let fd = (4.0 * (ph[i] - mh[i]) / e - (p[i] - m[i]) / (2.0 * e)) / 3.0;
        let lin: f64 = (0..4).map(|j| jac[(i, j)] * v[j]).sum();
        // Both O(δ⁴) (~1e-12) plus the map's non-smooth part over δ (measured ~1e-11).
        assert!((fd - lin).abs() <= 1e-9, "row {i}: {fd} vs {lin}");
    }
}

#[test]
fn every_step_of_a_walk_passes_its_own_checks_and_converges_to_the_cycle() {
    let walker = GOSWAMI.walker();
    let x0: Vec<f64> = PUBLISHED_FIXED_POINT.iter().map(|v| 1.05 * v).collect();
    let walk = walker.walk(&x0, 30);
    assert!(walk.stopped.is_none(), "{:?}", walk.stopped);
    for s in &walk.steps {
        let c = &s.checks;
        // Momentum: the fixture's bodies (not M_e) on both sides; rounding only.
        assert!(c.momentum_error <= 1e-12 * c.momentum.max(1.0), "{c:?}");
        assert!(c.constraint_residual <= 1e-13, "{c:?}");
        assert!(c.energy_lost > 0.0, "{c:?}");
        // The same energy from M_e (impact) and from the bodies in the new coordinates.
        assert!(
            (c.energy_lost - s.impact.energy_lost).abs() <= 1e-12,
            "{c:?}"
        );
        assert!(c.swap_mismatch <= 1e-14, "{c:?}");
        // The old stance foot lifts off and the ground pushes up.
        assert!(s.impact.lift_off_speed > 0.0 && s.impact.impulse_ground[1] > 0.0);
        // The strike is on the ground, ahead.
        let q = &s.pre[..2];
        let p = walk::Dynamics::swing_point(&walker.model, q);
        assert!(walker.ground.height(p).abs() <= 1e-10 && walker.ground.ahead(p) > 0.0);
    }
    // A stable gait (|λ| ≤ 0.58): 30 steps shrink a 5 % error by 0.58^30 ~ 1e-7.
    let last = &walk.steps.last().unwrap().post;
    for (x, p) in last.iter().zip(PUBLISHED_FIXED_POINT) {
        assert!((x - p).abs() <= 1e-4, "{x} vs {p}");
    }
}

#[test]
fn passive_flow_conserves_energy_between_impacts() {
    // The step's trajectory: T + V constant along the single-support phase to the
    // integration's accuracy (rtol = atol = 2e-11, the default, over ~115 steps).
    let mut walker = GOSWAMI.walker();
    walker.options.record = true;
    let s = walker.step(&PUBLISHED_FIXED_POINT).unwrap();
    assert!(s.trajectory.len() > 10);
    let e = |x: &[f64]| {
        walk::Dynamics::kinetic_energy(&walker.model, &x[..2], &x[2..])
            + walk::Dynamics::potential_energy(&walker.model, &x[..2])
    };
    let e0 = e(&s.trajectory[0].1);
    let drift = s
        .trajectory
        .iter()
        .map(|(_, x)| (e(x) - e0).abs())
        .fold(0.0, f64::max);
    assert!(drift <= 1e-9, "drift {drift:e}");
    assert_eq!(s.trajectory.last().unwrap().1, s.pre);
    assert!((s.trajectory.last().unwrap().0 - s.duration).abs() == 0.0);
}

#[test]
fn bad_states_are_errors_not_panics() {
    let walker = GOSWAMI.walker();
    assert!(matches!(
        walker.step(&[0.1, 0.2, 0.3]),
        Err(Error::StateLength {
            expected: 4,
            found: 3
        })
    ));
    assert!(matches!(
        walker.step(&[0.1, f64::NAN, 0.3, 0.0]),
        Err(Error::NonFinite { index: 1 })
    ));
    // Thrown backwards: the stance leg falls back and the swing foot never strikes ahead
    // within 3 s, by either integrator. (Spinning on, near t = 2.95 s the legs line up and
    // the swing foot passes through the stance foot: not a heel strike, a step of length 0.)
    let mut w = GOSWAMI.walker();
    w.options.max_time = 3.0;
    for integrator in [walk::Integrator::Dop853, walk::Integrator::Dopri5] {
        w.options.integrator = integrator;
        assert!(matches!(
            w.step(&[0.2, -0.3, 3.0, 0.0]),
            Err(Error::NoHeelStrike { within: 3.0 })
        ));
    }
    assert!(find_cycle(&w, &[0.2, -0.3, 3.0, 0.0], &CycleOptions::default()).is_err());
}

#[test]
fn ground_line_geometry() {
    let g = Ground::new(0.1);
    let p = g.point(-0.7);
    assert!(g.height(p).abs() <= 1e-16 && (g.ahead(p) + 0.7).abs() <= 1e-15);
}
