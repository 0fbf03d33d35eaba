//! Arenstorf orbit at rtol = atol = 1e-8: this crate's DOPRI5 against `ode_solvers::Dopri5`
//! (its `Sparse` output: the state at every accepted step, no dense output), side by side.
//!
//! Both start from Hairer's `HINIT` step. Before timing, the accepted and rejected step
//! counts are asserted equal, so both do the same work. After criterion's measurements the
//! bench prints the ratio of interleaved minimum and median times (ours / ode_solvers');
//! the target is ≤ 0.8.
//!
//! Run: `cargo bench -p dopri --bench arenstorf`

use std::hint::black_box;
use std::time::Instant;

use criterion::Criterion;
use dopri::problems::{Arenstorf, Problem};
use dopri::{Options, integrate};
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
    let opts = Options::default().rtol(TOL).atol(TOL).dense(false);
    let (a1, r1, y1) = ours(&p, &opts);
    let (a2, r2, y2) = theirs(&p);
    assert_eq!(
        (a1, r1),
        (a2, r2),
        "accepted/rejected steps differ: ours {a1}/{r1}, ode_solvers {a2}/{r2}"
    );
    println!(
        "arenstorf rtol=atol={TOL:e}: {a1} accepted, {r1} rejected in both; y1(T) ours {y1:.12}, ode_solvers {y2:.12}"
    );

    let mut c = Criterion::default().configure_from_args();
    let mut g = c.benchmark_group("arenstorf_1e-8");
    g.bench_function("dopri", |b| {
        b.iter(|| ours(black_box(&p), black_box(&opts)))
    });
    g.bench_function("ode_solvers", |b| b.iter(|| theirs(black_box(&p))));
    g.finish();

    // Side-by-side ratio from interleaved runs: on a shared machine the minimum over many
    // runs estimates the undisturbed time best; the median is printed too.
    let reps = 4000;
    let (mut t_ours, mut t_theirs) = (Vec::with_capacity(reps), Vec::with_capacity(reps));
    for _ in 0..reps {
        let t = Instant::now();
        black_box(ours(&p, &opts));
        t_ours.push(t.elapsed().as_secs_f64());
        let t = Instant::now();
        black_box(theirs(&p));
        t_theirs.push(t.elapsed().as_secs_f64());
    }
    t_ours.sort_by(f64::total_cmp);
    t_theirs.sort_by(f64::total_cmp);
    let (min_o, min_t) = (t_ours[0], t_theirs[0]);
    let (med_o, med_t) = (t_ours[reps / 2], t_theirs[reps / 2]);
    println!(
        "interleaved x{reps}: min dopri {:.1} µs, ode_solvers {:.1} µs, ratio {:.3}; median dopri {:.1} µs, ode_solvers {:.1} µs, ratio {:.3} (target ≤ 0.8)",
        min_o * 1e6,
        min_t * 1e6,
        min_o / min_t,
        med_o * 1e6,
        med_t * 1e6,
        med_o / med_t
    );
    c.final_summary();
}
