//! How long the whole ledger takes for the default case: load, every claim under every
//! reading, consistency and plausibility. `cargo bench -p ledger --bench check`.

use criterion::{Criterion, criterion_group, criterion_main};

fn bench(c: &mut Criterion) {
    let dir = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../derivations/arous-boubaker-2014"
    );
    let case = gait::Case::default();
    let Ok(ledger) = ledger::load(dir) else {
        return;
    };
    c.bench_function("load", |b| {
        b.iter(|| ledger::load(dir).map(|l| l.claims().len()))
    });
    c.bench_function("check_default_case", |b| {
        b.iter(|| ledger.check(&case).claims.len())
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(10);
    targets = bench
}
criterion_main!(benches);
