//! The computed-torque closed loop (16)–(17) on the full model, and the eigenvalues of (4).

use gait::linear::{closed_loop_eigenvalues, open_loop_eigenvalues};
use gait::{
    Case, ClosedForm, GaitError, Reading, SimOptions, desired, reduce, simulate, simulate_with,
    theta_eq,
};
use model::Vector5;
use nalgebra::{Cholesky, SymmetricEigen};

fn cases() -> Vec<Case> {
    Reading::all()
        .iter()
        .map(|r| Case::default().with_reading(r))
        .collect()
}

/// e(τ) for ë + kv ė + kp e = 0, e(0) = e0, ė(0) = 0 (all three root configurations).
fn pd_error(kp: f64, kv: f64, e0: f64, tau: f64) -> f64 {
    let disc = kv * kv - 4.0 * kp;
    if disc > 1e-12 {
        let (s1, s2) = ((-kv + disc.sqrt()) / 2.0, (-kv - disc.sqrt()) / 2.0);
        e0 * (s1 * (s2 * tau).exp() - s2 * (s1 * tau).exp()) / (s1 - s2)
    } else if disc < -1e-12 {
        let (a, b) = (-kv / 2.0, (-disc).sqrt() / 2.0);
        e0 * (a * tau).exp() * ((b * tau).cos() - a / b * (b * tau).sin())
    } else {
        let s = -kv / 2.0;
        e0 * (1.0 - s * tau) * (s * tau).exp()
    }
}

#[test]
fn zero_offset_torques_equal_inverse_dynamics_along_the_desired_trajectory() {
    for case in cases() {
        let sim = simulate(&case).unwrap();
        let robot = case.robot().unwrap();
        let red = reduce(&robot, &case.gait).unwrap();
        let cf = ClosedForm::solve(&red, &case.gait).unwrap();
        let umax = sim.report.max_abs_u.iter().copied().fold(0.0, f64::max);
        let s = &sim.series;
        for k in 0..s.t.len() {
            let (qd, dqd, ddqd) = desired(&cf, &case.gait, s.t[k]);
            let u_id = robot.inverse_dynamics(&qd, &dqd, &ddqd);
            let u_sim = Vector5::from(s.u[k]);
            // The simulated state differs from θd by the integrator's error (≤ ~1e-10 rad at
            // tolerance 1e-10); (17) multiplies it by at most ‖M‖·Kp ≈ 60·100 plus the
            // gravity stiffness ≈ 400 N m/rad: |ΔU| ≲ 1e4 × 1e-10 = 1e-6 ≈ 2e-8·max|U|.
            assert!(
                (u_sim - u_id).amax() <= 1e-6 * umax,
                "{} at t = {}: {u_sim} vs {u_id}",
                case.reading(),
                s.t[k]
            );
            assert!((Vector5::from(s.theta_d[k]) - qd).amax() <= 1e-15);
        }
    }
}

#[test]
fn max_abs_u_is_located_on_the_true_maximum() {
    for case in cases() {
        let sim = simulate(&case).unwrap();
        let robot = case.robot().unwrap();
        let red = reduce(&robot, &case.gait).unwrap();
        let cf = ClosedForm::solve(&red, &case.gait).unwrap();
        let mut brute = [0.0_f64; 5];
        let n = 20_000;
        for j in 0..=n {
            let t = case.gait.t0 + (case.gait.tf - case.gait.t0) * f64::from(j) / f64::from(n);
            let (qd, dqd, ddqd) = desired(&cf, &case.gait, t);
            let u = robot.inverse_dynamics(&qd, &dqd, &ddqd);
            for (b, x) in brute.iter_mut().zip(u.iter()) {
                *b = b.max(x.abs());
            }
        }
        for (i, (&rep, &b)) in sim.report.max_abs_u.iter().zip(&brute).enumerate() {
            // A grid of spacing 5e-5 misses an interior maximum by ½|U''|·(2.5e-5)² ≲ 1e-7
            // relative; the simulation's U differs from inverse dynamics by ≲ 2e-8 (see above).
            assert!(
                (rep - b).abs() <= 1e-6 * b.max(1.0),
                "{} U{}: {rep} vs {b}",
                case.reading(),
                i + 1
            );
        }
    }
}

#[test]
fn max_abs_u_does_not_depend_on_the_scan_density() {
    let case = Case::default();
    let at = |per_step| {
        simulate_with(
            &case,
            &SimOptions {
                samples: 0,
                per_step,
            },
        )
        .unwrap()
        .report
        .max_abs_u
    };
    let (coarse, fine) = (at(1), at(8));
    for (c, f) in coarse.iter().zip(&fine) {
        // Parabolic refinement converges to the same maximum of the same dense output from
        // either grid (differences are rounding and the 1e-10 stopping width): 1e-9 relative.
        assert!((c - f).abs() <= 1e-9 * f, "{c} vs {f}");
    }
}

#[test]
fn energy_balance_closes_to_the_integrator_tolerance() {
    for mut case in cases() {
        case.control.initial_offset = [0.02, -0.01, 0.03, -0.02, 0.01];
        let sim = simulate(&case).unwrap();
        // E(t) − E(t0) − W(t) is a sum of integrator errors in θ̇ (~1e-10 relative) times the
        // momentum scale, relative to the energy scale: expected ~1e-10, 1e-7 leaves margin.
        assert!(
            sim.report.energy_balance_error <= 1e-7,
            "{}: {}",
            case.reading(),
            sim.report.energy_balance_error
        );
        assert!(
            sim.energy_scale > 1.0,
            "the robot does work of order joules"
        );
    }
}

#[test]
fn initial_offset_decays_at_the_rate_of_the_pd_roots() {
    let mut case = Case::default();
    let e0 = [0.02, -0.01, 0.03, -0.02, 0.01];
    case.control.initial_offset = e0;
    // Critically damped, overdamped and underdamped joints.
    case.control.kp = [100.0, 100.0, 400.0, 50.0, 100.0];
    case.control.kv = [20.0, 30.0, 10.0, 5.0, 20.0];
    let sim = simulate(&case).unwrap();
    let s = &sim.series;
    for k in 0..s.t.len() {
        let tau = s.t[k] - case.gait.t0;
        for (i, &e0i) in e0.iter().enumerate() {
            let e = s.theta[k][i] - s.theta_d[k][i];
            let expect = pd_error(case.control.kp[i], case.control.kv[i], e0i, tau);
            // Computed torque makes θ̈ = θ̈d − Kv ė − Kp e exactly, so e follows (16) up to
            // the integrator's global error, ~1e-9 rad at tolerance 1e-10.
            assert!(
                (e - expect).abs() <= 1e-7,
                "joint {} at τ = {tau}: {e} vs {expect}",
                i + 1
            );
        }
    }
    let worst = e0.iter().map(|x: &f64| x.abs()).fold(0.0, f64::max);
    assert!(
        (sim.report.max_tracking_error - worst).abs() <= 1e-12,
        "the offset itself at t0 is the largest error"
    );
}

#[test]
fn csv_has_the_documented_columns() {
    let sim = simulate_with(
        &Case::default(),
        &SimOptions {
            samples: 11,
            per_step: 4,
        },
    )
    .unwrap();
    let csv = sim.to_csv();
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines.len(), 12);
    assert_eq!(
        lines[0],
        "t,theta1,theta2,theta3,theta4,theta5,theta_d1,theta_d2,theta_d3,theta_d4,theta_d5,U1,U2,U3,U4,U5"
    );
    assert!(
        lines[1..]
            .iter()
            .all(|l| l.split(',').count() == 16 && l.split(',').all(|x| x.parse::<f64>().is_ok()))
    );
    let fast = simulate_with(
        &Case::default(),
        &SimOptions {
            samples: 0,
            per_step: 4,
        },
    )
    .unwrap();
    assert!(fast.series.t.is_empty());
    assert_eq!(
        fast.report, sim.report,
        "the series does not change the maxima"
    );
}

#[test]
fn integrator_failure_is_a_typed_error() {
    // Kv = 1e9 makes the closed loop extremely stiff: the explicit integrator needs far more
    // than its 100000 allowed steps.
    let mut case = Case::default();
    case.set("control.kv", 1e9).unwrap();
    let e = simulate(&case).unwrap_err();
    assert!(matches!(e, GaitError::Integrator { .. }), "{e}");
    assert!(e.to_string().contains("closed loop"), "{e}");
}

#[test]
fn bad_cases_are_rejected_before_simulating() {
    let mut case = Case::default();
    case.gait.period = -1.0;
    assert!(matches!(simulate(&case), Err(GaitError::Case(_))));
}

/// Pairs every expected eigenvalue with the nearest not yet used computed one (sorting alone
/// mis-pairs eigenvalues with equal real parts) and returns the largest distance.
fn spectrum_distance(got: &[gait::Eigenvalue], expect: &[(f64, f64)]) -> f64 {
    assert_eq!(got.len(), expect.len());
    let mut used = vec![false; got.len()];
    let mut worst = 0.0_f64;
    for e in expect {
        let (j, d) = got
            .iter()
            .enumerate()
            .filter(|(j, _)| !used[*j])
            .map(|(j, g)| (j, (g.re - e.0).hypot(g.im - e.1)))
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .expect("as many computed as expected");
        used[j] = true;
        worst = worst.max(d);
    }
    worst
}

#[test]
fn closed_loop_eigenvalues_are_the_pd_roots() {
    for case in cases() {
        let robot = case.robot().unwrap();
        let mut control = case.control;
        control.kp = [100.0, 64.0, 400.0, 50.0, 10.0];
        control.kv = [25.0, 10.0, 10.0, 30.0, 2.0];
        let mut expect = Vec::new();
        for i in 0..5 {
            let (kp, kv) = (control.kp[i], control.kv[i]);
            let disc = kv * kv - 4.0 * kp;
            if disc >= 0.0 {
                expect.push(((-kv - disc.sqrt()) / 2.0, 0.0));
                expect.push(((-kv + disc.sqrt()) / 2.0, 0.0));
            } else {
                expect.push((-kv / 2.0, -(-disc).sqrt() / 2.0));
                expect.push((-kv / 2.0, (-disc).sqrt() / 2.0));
            }
        }
        let got = closed_loop_eigenvalues(&robot, &control).unwrap();
        // Simple eigenvalues of a matrix with entries ≤ ~1e3 built from products with
        // M⁻¹: backward-stable QR gives errors ~1e-13·‖A‖; 1e-8 is generous.
        let d = spectrum_distance(&got, &expect);
        assert!(d <= 1e-8, "{}: {got:?} vs {expect:?}", case.reading());
        // The default gains are critically damped: a double root −10 per joint, five 2×2 Jordan
        // blocks, whose eigenvalues are only determined to √(ε‖A‖) ≈ 1e-7.
        for g in closed_loop_eigenvalues(&robot, &case.control).unwrap() {
            assert!((g.re + 10.0).abs() <= 1e-5 && g.im.abs() <= 1e-5, "{g:?}");
        }
    }
}

#[test]
fn open_loop_eigenvalues_are_square_roots_of_the_generalized_gravity_stiffness() {
    // A = [[0, I], [−M⁻¹P, 0]]: s² = −μ for the eigenvalues μ of M⁻¹P, i.e. of the symmetric
    // L⁻¹ P L⁻ᵀ (M = L Lᵀ, P = ∂G/∂θ is a Hessian of V, hence symmetric) — computed here with
    // nalgebra's symmetric solver, independent of faer's nonsymmetric one.
    for case in cases() {
        let robot = case.robot().unwrap();
        let q0 = theta_eq();
        let p = robot.gravity_jacobian(&q0);
        let l = Cholesky::new(robot.mass_matrix(&q0)).unwrap().l();
        let li = l.try_inverse().unwrap();
        let sym = li * p * li.transpose();
        let sym = (sym + sym.transpose()) * 0.5;
        let mut expect = Vec::new();
        for mu in SymmetricEigen::new(sym).eigenvalues.iter() {
            if *mu < 0.0 {
                expect.push((-(-mu).sqrt(), 0.0));
                expect.push(((-mu).sqrt(), 0.0));
            } else {
                expect.push((0.0, -mu.sqrt()));
                expect.push((0.0, mu.sqrt()));
            }
        }
        let got = open_loop_eigenvalues(&robot).unwrap();
        let scale = expect
            .iter()
            .map(|e| e.0.abs().max(e.1.abs()))
            .fold(0.0, f64::max);
        // Eigenvalues of a nonnormal 10×10 matrix: ~1e-12·scale from faer (zero real parts come
        // out as ±1e-15); 1e-8 relative is generous.
        let d = spectrum_distance(&got, &expect);
        assert!(
            d <= 1e-8 * scale,
            "{}: {got:?} vs {expect:?}",
            case.reading()
        );
    }
}
