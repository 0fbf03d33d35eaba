//! One compass-gait step (integration to heel strike + impact + swap) and the periodic gait
//! from a guess 10 % away, on `robots/compass-gait.toml` through the general model, the
//! dynamic route (`walk::walker`) and the fixed-size route (`walk::fixed_walker`) side by side,
//! with the default integrator (DOP853) and with DOPRI5 at the same tolerance (the ratio of the
//! two is what the integrator buys).
//! `cargo bench -p walk --bench walking -- --warm-up-time 1 --measurement-time 3`

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use std::path::PathBuf;

/// The published post-impact state (Spong, Holm & Lee 2007), file order (θs, θns, θ̇s, θ̇ns).
const FIXED_POINT: [f64; 4] = [0.2187, -0.3234, -1.0918, -0.3772];

fn bench(c: &mut Criterion) {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../robots/compass-gait.toml");
    let spec = model::robot_file::load(&path).expect("the shipped compass gait loads");
    let dynamic = walk::walker(&spec, None).expect("it walks");
    let fixed = walk::fixed_walker::<2, 0>(&spec, None).expect("it walks");
    let mut fixed_dopri5 = fixed.clone();
    fixed_dopri5.options.integrator = walk::Integrator::Dopri5;
    let guess: Vec<f64> = FIXED_POINT.iter().map(|v| 1.1 * v).collect();
    let opts = walk::CycleOptions::default();
    let mut g = c.benchmark_group("compass gait");
    g.bench_function("one step, dynamic route", |b| {
        b.iter(|| dynamic.step(black_box(&FIXED_POINT)).expect("a step"))
    });
    g.bench_function("one step, fixed-size route", |b| {
        b.iter(|| fixed.step(black_box(&FIXED_POINT)).expect("a step"))
    });
    g.bench_function("one step, fixed-size route, DOPRI5", |b| {
        b.iter(|| fixed_dopri5.step(black_box(&FIXED_POINT)).expect("a step"))
    });
    g.bench_function("fixed point from a 10 % guess, dynamic route", |b| {
        b.iter(|| walk::find_cycle(&dynamic, black_box(&guess), &opts).expect("a cycle"))
    });
    g.bench_function("fixed point from a 10 % guess, fixed-size route", |b| {
        b.iter(|| walk::find_cycle(&fixed, black_box(&guess), &opts).expect("a cycle"))
    });
    g.bench_function(
        "fixed point from a 10 % guess, fixed-size route, DOPRI5",
        |b| b.iter(|| walk::find_cycle(&fixed_dopri5, black_box(&guess), &opts).expect("a cycle")),
    );
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
