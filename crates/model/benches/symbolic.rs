//! Criterion benchmark of the symbolic derivation of the paper's five-link model (target
//! ≤ 20 ms): `model::symbolic::derive` on `RobotSpec::five_link`, both conventions.
//! Run with `cargo bench -p model --bench symbolic`.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use model::spec::RobotSpec;
use model::{Convention, Params, symbolic};

fn derive(c: &mut Criterion) {
    for convention in Convention::ALL {
        let spec = RobotSpec::five_link(&Params::default(), convention);
        c.bench_function(&format!("symbolic_derive/five_link_{convention}"), |b| {
            b.iter(|| symbolic::derive(black_box(&spec)).expect("in the exact class"))
        });
    }
}

criterion_group!(benches, derive);
criterion_main!(benches);
