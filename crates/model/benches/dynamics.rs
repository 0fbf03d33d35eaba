//! Criterion benchmarks of the closed-form dynamics: one forward-dynamics evaluation
//! (M, H, G, Cholesky solve; target < 150 ns), M alone, and `terms()`.
//! Run with `cargo bench -p model --bench dynamics`.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use model::{Convention, Params, Robot, Vector5};

fn dynamics(c: &mut Criterion) {
    let robot = Robot::new(Params::default(), Convention::Printed).expect("Table 1 is valid");
    let q = Vector5::new(1.4, 1.45, 1.57, 1.7, 1.2);
    let dq = Vector5::new(0.3, -0.2, 0.1, 0.5, -0.4);
    let u = Vector5::new(0.0, 5.0, -3.0, 2.0, 1.0);
    c.bench_function("forward_dynamics", |b| {
        b.iter(|| robot.forward_dynamics(black_box(&q), black_box(&dq), black_box(&u)))
    });
    c.bench_function("mass_matrix", |b| {
        b.iter(|| robot.mass_matrix(black_box(&q)))
    });
    c.bench_function("terms", |b| {
        b.iter(|| robot.terms(black_box(&q), black_box(&dq)))
    });
    // The two ingredients that dominate: five sin/cos pairs and a 5 × 5 Cholesky solve.
    c.bench_function("std_sin_cos_x5", |b| {
        b.iter(|| black_box(&q).map(f64::sin_cos))
    });
    let qa: [f64; 5] = q.into();
    c.bench_function("fast_sin_cos_x5", |b| {
        b.iter(|| model::fast::sin_cos5(black_box(&qa)))
    });
    let m = robot.mass_matrix(&q);
    c.bench_function("fast_cholesky_solve", |b| {
        b.iter(|| model::fast::cholesky_solve(black_box(&m), black_box(&u)))
    });
    c.bench_function("nalgebra_cholesky_solve", |b| {
        b.iter(|| black_box(m).cholesky().map(|ch| ch.solve(black_box(&u))))
    });
    c.bench_function("inverse_dynamics", |b| {
        b.iter(|| robot.inverse_dynamics(black_box(&q), black_box(&dq), black_box(&u)))
    });
}

criterion_group!(benches, dynamics);
criterion_main!(benches);
