//! The closed-loop biped (computed torque (17) on the full model, one step of the default case)
//! integrated by this workspace's `dopri` and by the `ode_solvers` crate's `Dopri5` (a port of
//! Hairer's code; `Sparse` output), same right-hand side, same tolerances (rtol = atol = 1e-8),
//! same accepted/rejected step counts asserted before timing. Ours runs with its default
//! `Arithmetic::Hairer` and with `Arithmetic::Fast`. Prints the time ratios.
//!
//! Run: `cargo bench -p gait --bench integrators`

use std::hint::black_box;
use std::time::Instant;

use criterion::Criterion;
use gait::{Case, ClosedForm, ComputedTorque, reduce};
use model::{Robot, Vector5};
use nalgebra::SVector;

const TOL: f64 = 1e-8;
type S10 = SVector<f64, 10>;

/// θ̈ of the closed loop: computed torque (17), then the model's forward dynamics.
fn closed_loop_rhs(robot: &Robot, ct: &ComputedTorque, t: f64, y: &[f64; 10], dy: &mut [f64; 10]) {
    let q = Vector5::from_fn(|i, _| y[i]);
    let dq = Vector5::from_fn(|i, _| y[i + 5]);
    let u = ct.torque(t, &q, &dq);
    let ddq = robot
        .forward_dynamics(&q, &dq, &u)
        .unwrap_or(Vector5::repeat(f64::NAN));
    for i in 0..5 {
        dy[i] = dq[i];
        dy[i + 5] = ddq[i];
    }
}

struct Theirs<'a> {
    robot: &'a Robot,
    ct: &'a ComputedTorque<'a>,
}

impl ode_solvers::System<f64, ode_solvers::SVector<f64, 10>> for Theirs<'_> {
    fn system(
        &self,
        t: f64,
        y: &ode_solvers::SVector<f64, 10>,
        dy: &mut ode_solvers::SVector<f64, 10>,
    ) {
        let yy: [f64; 10] = std::array::from_fn(|i| y[i]);
        let mut d = [0.0; 10];
        closed_loop_rhs(self.robot, self.ct, t, &yy, &mut d);
        for i in 0..10 {
            dy[i] = d[i];
        }
    }
}

fn main() {
    let case = Case::default();
    let robot = case.robot().expect("default robot");
    let red = reduce(&robot, &case.gait).expect("reduces");
    let cf = ClosedForm::solve(&red, &case.gait).expect("solves");
    let ct = ComputedTorque::new(&robot, &cf, &case.gait, &case.control);
    let (q0, dq0, _) = ct.desired(case.gait.t0);
    let y0: [f64; 10] = std::array::from_fn(|i| if i < 5 { q0[i] } else { dq0[i - 5] });
    let (t0, tf) = (case.gait.t0, case.gait.tf);
    let hairer = dopri::Options::default().rtol(TOL).atol(TOL).dense(false);
    let fast = hairer.clone().arithmetic(dopri::Arithmetic::Fast);

    let solve = |opts: &dopri::Options| {
        dopri::integrate(
            |t, y: &S10, dy: &mut S10| {
                let yy: [f64; 10] = std::array::from_fn(|i| y[i]);
                let mut d = [0.0; 10];
                closed_loop_rhs(&robot, &ct, t, &yy, &mut d);
                *dy = S10::from(d);
            },
            t0,
            &S10::from(y0),
            tf,
            opts,
        )
        .expect("dopri integrates")
    };
    let ours = |opts: &dopri::Options| {
        let sol = solve(opts);
        let s = sol.stats();
        (s.naccept, s.nreject, sol.last().1[0])
    };
    let theirs = || {
        let mut stepper = ode_solvers::Dopri5::from_param(
            Theirs {
                robot: &robot,
                ct: &ct,
            },
            t0,
            tf,
            0.0,
            ode_solvers::SVector::<f64, 10>::from(y0),
            TOL,
            TOL,
            0.9,
            0.04,
            0.2,
            10.0,
            tf - t0,
            0.0,
            100_000,
            1000,
            ode_solvers::OutputType::Sparse,
        );
        let s = stepper.integrate().expect("ode_solvers integrates");
        let y = stepper.y_out().last().map(|v| v[0]).unwrap_or(f64::NAN);
        (s.accepted_steps as usize, s.rejected_steps as usize, y)
    };

    let (a2, r2, y2) = theirs();
    for (name, opts) in [("hairer", &hairer), ("fast", &fast)] {
        let (a1, r1, y1) = ours(opts);
        assert_eq!(
            (a1, r1),
            (a2, r2),
            "steps differ: dopri ({name}) {a1}/{r1}, ode_solvers {a2}/{r2}"
        );
        println!(
            "closed-loop biped rtol=atol={TOL:e}: {a1} accepted, {r1} rejected in both; θ1(tf) dopri ({name}) {y1:.12}, ode_solvers {y2:.12}"
        );
    }

    let mut c = Criterion::default().configure_from_args();
    let mut g = c.benchmark_group("closed_loop_biped_1e-8");
    g.bench_function("dopri", |b| b.iter(|| black_box(ours(&hairer))));
    g.bench_function("dopri_fast_arithmetic", |b| {
        b.iter(|| black_box(ours(&fast)))
    });
    g.bench_function("ode_solvers", |b| b.iter(|| black_box(theirs())));
    g.finish();

    // The floor no integrator can go below: the right-hand-side evaluations alone (as many
    // as ours makes, 1 + 6·nstep with HINIT's one more, at times spread over the step).
    let calls = solve(&hairer).f_calls();
    let rhs_only = || {
        let mut d = [0.0; 10];
        for j in 0..calls {
            let t = t0 + (tf - t0) * j as f64 / calls as f64;
            closed_loop_rhs(&robot, &ct, t, black_box(&y0), &mut d);
            black_box(&d);
        }
    };

    // Interleaved runs for the ratios: on a shared machine the minimum estimates the
    // undisturbed time best; the median is printed too.
    let reps = 1000;
    let runs: [&dyn Fn(); 4] = [
        &|| {
            black_box(ours(&hairer));
        },
        &|| {
            black_box(ours(&fast));
        },
        &|| {
            black_box(theirs());
        },
        &rhs_only,
    ];
    let mut times = [(); 4].map(|_| Vec::with_capacity(reps));
    for _ in 0..reps {
        for (run, t) in runs.iter().zip(times.iter_mut()) {
            let s = Instant::now();
            run();
            t.push(s.elapsed().as_secs_f64());
        }
    }
    for t in times.iter_mut() {
        t.sort_by(f64::total_cmp);
    }
    for (what, at) in [("minimum", 0), ("median", reps / 2)] {
        let t = times.each_ref().map(|t| t[at] * 1e6);
        println!(
            "interleaved x{reps}, {what}: dopri {:.1} µs, dopri (Fast arithmetic) {:.1} µs, ode_solvers {:.1} µs; ratios {:.3} and {:.3} (target ≤ 0.8); the {calls} right-hand sides alone {:.1} µs, {:.1} % of ode_solvers' time (the floor of any ratio)",
            t[0],
            t[1],
            t[2],
            t[0] / t[2],
            t[1] / t[2],
            t[3],
            100.0 * t[3] / t[2]
        );
    }
    c.final_summary();
}
