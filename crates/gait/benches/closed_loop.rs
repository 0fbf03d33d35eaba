//! Speed of the closed loop (the sweep's unit of work) and of reduce + closed form.
//!
//! `cargo bench -p gait --bench closed_loop`

use criterion::{Criterion, criterion_group, criterion_main};
use gait::{Case, ClosedForm, SimOptions, reduce, simulate_with};
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let mut case = Case::default();
    case.solver.rtol = 1e-8;
    case.solver.atol = 1e-8;
    let fast = SimOptions {
        samples: 0,
        ..SimOptions::default()
    };
    c.bench_function("closed_loop_default_step_1e-8", |b| {
        b.iter(|| simulate_with(black_box(&case), &fast).expect("simulates"))
    });
    c.bench_function("closed_loop_default_step_1e-8_with_201_samples", |b| {
        b.iter(|| simulate_with(black_box(&case), &SimOptions::default()).expect("simulates"))
    });
    let robot = case.robot().expect("valid");
    c.bench_function("reduce_and_closed_form_11_samples", |b| {
        b.iter(|| {
            let red = reduce(black_box(&robot), &case.gait).expect("reduces");
            ClosedForm::solve(&red, &case.gait)
                .expect("solves")
                .samples(11)
        })
    });
    let red = reduce(&robot, &case.gait).expect("reduces");
    let cf = ClosedForm::solve(&red, &case.gait).expect("solves");
    c.bench_function("closed_form_eval", |b| b.iter(|| cf.eval(black_box(0.37))));
}

criterion_group!(benches, bench);
criterion_main!(benches);
