//! The whole `fivelink verify` computation (every check, the ledger, all figures) on the
//! default case, without the file writes, and of both papers side by side in two threads as
//! `fivelink verify` runs them (target: both ≤ 1.5 s wall on the 2-core machine).
//! Run: `cargo bench -p report --bench verify`.

use criterion::{Criterion, criterion_group, criterion_main};

fn verify(c: &mut Criterion) {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../derivations/arous-boubaker-2014");
    let ledger = ledger::load(&dir).expect("the claims load");
    let case = gait::Case::default();
    let mut group = c.benchmark_group("verify");
    group.sample_size(10);
    group.bench_function("compute_default_case", |b| {
        b.iter(|| {
            report::pipeline::compute(&case, &ledger)
                .map(|o| o.summary.claims.len())
                .unwrap_or(0)
        })
    });
    group.bench_function("ledger_check_only", |b| {
        b.iter(|| ledger.check(&case).claims.len())
    });
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../derivations");
    let papers = [root.join("arous-boubaker-2014"), root.join("goswami-1998")];
    let opts = report::pipeline::Options::default();
    let inputs = report::pipeline::Inputs::default();
    group.bench_function("goswami_1998_only", |b| {
        b.iter(|| {
            report::pipeline::verify_paper(&papers[1], &inputs, &opts)
                .map(|v| v.summary.claims.len())
                .unwrap_or(0)
        })
    });
    group.bench_function("both_papers_side_by_side", |b| {
        b.iter(|| {
            std::thread::scope(|s| {
                let handles: Vec<_> = papers
                    .iter()
                    .map(|d| s.spawn(|| report::pipeline::verify_paper(d, &inputs, &opts)))
                    .collect();
                handles
                    .into_iter()
                    .map(|h| {
                        h.join()
                            .ok()
                            .and_then(Result::ok)
                            .map_or(0, |v| v.files().len())
                    })
                    .sum::<usize>()
            })
        })
    });
    group.finish();
}

criterion_group!(benches, verify);
criterion_main!(benches);
