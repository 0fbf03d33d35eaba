//! Arenstorf orbit at rtol = atol = 1e-8: this crate's DOPRI5 against `ode_solvers::Dopri5`
//! (its `Sparse` output: the state at every accepted step, no dense output), side by side.
//!
//! Ours runs twice: with its default [`Arithmetic::Hairer`] (`dopri5.f`'s operations in
//! its order, bit for bit) and with [`Arithmetic::Fast`] (the same formulas arranged for a
//! shorter chain of dependent operations). All start from Hairer's
//! `HINIT` step. Before timing, the accepted and rejected step counts are asserted equal, so
//! all do the same work. After criterion's measurements the bench prints the ratios of
//! interleaved minimum and median times (ours / ode_solvers'); the target is ≤ 0.8.
//!
//! Run: `cargo bench -p dopri --bench arenstorf`

use std::hint::black_box;
use std::time::Instant;

use criterion::Criterion;
use dopri::problems::{Arenstorf, Problem};
use dopri::{Arithmetic, Options, integrate};
use nalgebra::SVector;

const TOL: f64 = 1e-8;

/// The same right-hand side for both crates (ode_solvers uses nalgebra 0.34's vectors).
struct OdeSolversArenstorf(Arenstorf);

impl ode_solvers::System<f64, ode_solvers::Vector4<f64>> for OdeSolversArenstorf {
    fn system(&self, t: f64, y: &ode_solvers::Vector4<f64>, dy: &mut ode_solvers::Vector4<f64>) {
        let yy = [y[0], y[1], y[2], y[3]];
        let mut d = [0.0; 4];
        self.0.rhs(t, &yy, &mut d);
        for i in 0..4 {
            dy[i] = d[i];
        }
    }
}

fn ours(p: &Arenstorf, opts: &Options) -> (usize, usize, f64) {
    let y0 = SVector::<f64, 4>::from(p.y0());
    let sol = integrate(
        |t, y: &SVector<f64, 4>, dy: &mut SVector<f64, 4>| {
            let yy = [y[0], y[1], y[2], y[3]];
            let mut d = [0.0; 4];
            p.rhs(t, &yy, &mut d);
            *dy = SVector::from(d);
        },
        0.0,
        &y0,
        p.tf(),
        opts,
    )
    .expect("arenstorf integrates");
    let s = sol.stats();
    (s.naccept, s.nreject, sol.last().1[0])
}

fn theirs(p: &Arenstorf) -> (usize, usize, f64) {
    let y0 = ode_solvers::Vector4::from(p.y0());
    let mut stepper = ode_solvers::Dopri5::from_param(
        OdeSolversArenstorf(*p),
        0.0,
        p.tf(),
        0.0,
        y0,
        TOL,
        TOL,
        0.9,
        0.04,
        0.2,
        10.0,
        p.tf(),
        0.0,
        100_000,
        1000,
        ode_solvers::OutputType::Sparse,
    );
    let s = stepper.integrate().expect("ode_solvers integrates");
    let y = stepper.y_out().last().map(|v| v[0]).unwrap_or(f64::NAN);
    (s.accepted_steps as usize, s.rejected_steps as usize, y)
}

fn main() {
    let p = Arenstorf::default();
    let hairer = Options::default().rtol(TOL).atol(TOL).dense(false);
    let fast = hairer.clone().arithmetic(Arithmetic::Fast);
    let (a2, r2, y2) = theirs(&p);
    for (name, opts) in [("hairer", &hairer), ("fast", &fast)] {
        let (a1, r1, y1) = ours(&p, opts);
        assert_eq!(
            (a1, r1),
            (a2, r2),
            "accepted/rejected steps differ: ours ({name}) {a1}/{r1}, ode_solvers {a2}/{r2}"
        );
        println!(
            "arenstorf rtol=atol={TOL:e}: {a1} accepted, {r1} rejected in both; y1(T) ours ({name}) {y1:.12}, ode_solvers {y2:.12}"
        );
    }

    let mut c = Criterion::default().configure_from_args();
    let mut g = c.benchmark_group("arenstorf_1e-8");
    g.bench_function("dopri", |b| {
        b.iter(|| ours(black_box(&p), black_box(&hairer)))
    });
    g.bench_function("dopri_fast_arithmetic", |b| {
        b.iter(|| ours(black_box(&p), black_box(&fast)))
    });
    g.bench_function("ode_solvers", |b| b.iter(|| theirs(black_box(&p))));
    g.finish();

    // Side-by-side ratios from interleaved runs: on a shared machine the minimum over many
    // runs estimates the undisturbed time best; the median is printed too.
    let reps = 4000;
    let runs: [&dyn Fn(); 3] = [
        &|| {
            black_box(ours(&p, &hairer));
        },
        &|| {
            black_box(ours(&p, &fast));
        },
        &|| {
            black_box(theirs(&p));
        },
    ];
    let mut times = [(); 3].map(|_| Vec::with_capacity(reps));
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
            "interleaved x{reps}, {what}: dopri {:.1} µs, dopri (Fast arithmetic) {:.1} µs, ode_solvers {:.1} µs; ratios {:.3} and {:.3} (target ≤ 0.8)",
            t[0],
            t[1],
            t[2],
            t[0] / t[2],
            t[1] / t[2]
        );
    }
    c.final_summary();
}
