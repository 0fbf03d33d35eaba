//! Property tests (proptest).

use dopri::{Direction, Event, Options, integrate, integrate_with_events};
use proptest::prelude::*;
use std::f64::consts::{FRAC_PI_2, PI};

fn pendulum(_t: f64, y: &[f64; 2], dy: &mut [f64; 2]) {
    dy[0] = y[1];
    dy[1] = -y[0].sin();
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Forward to T then backward to t0 returns to y0. The pendulum (non-linear, not
    /// dissipative) at rtol = atol = 1e-10, librating with energy p²/2 − cos q ≤ 0.25, well
    /// below the separatrix (energy 1, where perturbations grow exponentially — proptest
    /// found a start near it, kept in properties.proptest-regressions): each leg's global
    /// error is a few tolerance units per unit of time (accuracy.rs: ~3 units over 20 for the
    /// linear oscillator), plus the linear phase drift of a non-isochronous oscillator, so
    /// over 2·T ≤ 40 the return error stays below ~1e-8; bound 1e-7.
    #[test]
    fn forward_then_backward_returns_to_the_start(
        q in -1.5f64..1.5, p in -0.8f64..0.8, t_end in 0.5f64..20.0
    ) {
        let opts = Options::default().rtol(1e-10).atol(1e-10).dense(false);
        let fwd = integrate(pendulum, 0.0, &[q, p], t_end, &opts).unwrap();
        let (t1, y1) = fwd.last();
        prop_assert!((t1 - t_end).abs() <= 1e-15 * t_end);
        let back = integrate(pendulum, t_end, y1, 0.0, &opts).unwrap();
        let (t0, y0) = back.last();
        prop_assert!(t0.abs() < 1e-300);
        prop_assert!((y0[0] - q).abs() < 1e-7 && (y0[1] - p).abs() < 1e-7, "returned to {:?} from ({}, {})", y0, q, p);
    }

    /// y = A cos(t + φ) crosses zero at t_k = π/2 + kπ − φ; falling when k is even.
    /// Located on the dense output: the interpolant's error at tol 1e-10 is ~1e-9·A and
    /// |y'| = A at a zero, so the times agree to ~1e-9; bound 1e-8.
    #[test]
    fn event_times_agree_with_the_closed_form_crossings(
        amp in 0.5f64..2.0, phi in 0.01f64..3.1, t_end in 1.0f64..30.0
    ) {
        let osc = |_t: f64, y: &[f64; 2], dy: &mut [f64; 2]| { dy[0] = y[1]; dy[1] = -y[0]; };
        let y0 = [amp * phi.cos(), -amp * phi.sin()];
        let mut events = [Event::new(|_t, y: &[f64; 2]| y[0])];
        let sol = integrate_with_events(osc, 0.0, &y0, t_end, &Options::default().rtol(1e-10).atol(1e-10).dense(false), &mut events).unwrap();
        let exact: Vec<f64> = (0..100)
            .map(|k| FRAC_PI_2 + k as f64 * PI - phi)
            .filter(|&t| t > 0.0 && t <= t_end)
            .collect();
        // A crossing within 1e-8 of t_end may fall on either side of it.
        let near_end = exact.last().is_some_and(|&t| t_end - t < 1e-8);
        let hits = sol.events();
        prop_assert!(hits.len() == exact.len() || (near_end && hits.len() + 1 == exact.len()), "{} events, expected {:?}", hits.len(), exact);
        for (h, (k, t)) in hits.iter().zip(exact.iter().enumerate()) {
            prop_assert!((h.t - t).abs() < 1e-8, "zero {}: {} vs {}", k, h.t, t);
            let k_global = ((t + phi - FRAC_PI_2) / PI).round() as i64;
            let want = if k_global % 2 == 0 { Direction::Falling } else { Direction::Rising };
            prop_assert_eq!(h.direction, want);
        }
    }

    /// Per-component tolerances control each component: two uncoupled oscillators
    /// (frequencies 1 and 2) with their own tolerances tol_1, tol_2 ∈ [1e-11, 1e-6]. The RMS
    /// norm keeps each component's local error within √2 of its own tolerance unit, so the
    /// global error over t ∈ [0, 10] is a few units (harmonic: ~3 units over 20, accuracy.rs)
    /// times the frequency; bound 50 units per component.
    #[test]
    fn per_component_tolerances_bound_each_component(a1 in 6.0f64..11.0, a2 in 6.0f64..11.0) {
        let (t1, t2) = (10f64.powf(-a1), 10f64.powf(-a2));
        let f = |_t: f64, y: &[f64; 4], dy: &mut [f64; 4]| {
            dy[0] = y[1];
            dy[1] = -y[0];
            dy[2] = y[3];
            dy[3] = -4.0 * y[2];
        };
        let tol = vec![t1, t1, t2, t2];
        let sol = integrate(f, 0.0, &[1.0, 0.0, 1.0, 0.0], 10.0, &Options::default().rtol(tol.clone()).atol(tol)).unwrap();
        for (t, y) in sol.times().iter().zip(sol.states()) {
            let exact = [t.cos(), -t.sin(), (2.0 * t).cos(), -2.0 * (2.0 * t).sin()];
            for i in 0..4 {
                let ti = if i < 2 { t1 } else { t2 };
                let units = (y[i] - exact[i]).abs() / (ti + ti * exact[i].abs());
                prop_assert!(units < 50.0, "component {} at t = {}: {} tolerance units (tols {:e}, {:e})", i, t, units, t1, t2);
            }
        }
    }
}
