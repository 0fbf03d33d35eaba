//! How long the exact verdicts take (issue target: every exact-class claim of the paper judged
//! exactly in ≤ 100 ms): `ledger::exact::judge` on every claim of
//! `derivations/arous-boubaker-2014` whose printed expression is in the exact class, on the
//! printed body and on the correction, in the base reading — without the sampled route.
//!
//! * `exact/judge_all` uses the symbolic model derived once (`ledger::exact::model`; the
//!   derivation has its own benchmark, `cargo bench -p model --bench symbolic`);
//! * `exact/derive_and_judge_all` derives the base reading's model inside the timed loop too;
//! * `exact/generate_failing` generates the correction of every claim whose printed body fails
//!   exactly (`ledger::exact::vocabulary::generate`: in the printed vocabulary for M1 and K).
//!
//! `cargo bench -p ledger --bench exact -- --warm-up-time 1 --measurement-time 3`.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use ledger::{Claim, Status};
use model::Params;
use model::spec::RobotSpec;
use model::symbolic::{SymbolicModel, derive};

/// Judges the printed body and the correction of every claim in the exact class; returns how
/// many bodies were judged and how many of them hold (so nothing is optimised away).
fn judge_all(claims: &[Claim], model: &SymbolicModel, reading: &gait::Reading) -> (usize, usize) {
    let (mut judged, mut holding) = (0, 0);
    for c in claims {
        for body in std::iter::once(&c.printed).chain(c.corrected.as_ref()) {
            if let Ok(v) = ledger::exact::judge(c, body, model, reading) {
                judged += 1;
                holding += usize::from(v.status == Status::Holds);
            }
        }
    }
    (judged, holding)
}

fn bench(c: &mut Criterion) {
    let dir = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../derivations/arous-boubaker-2014"
    );
    let ledger = ledger::load(dir).expect("the paper's claims load");
    let reading = gait::Reading::base();
    let model = ledger::exact::model(reading.convention).expect("the paper's model derives");
    let (judged, _) = judge_all(ledger.claims(), model, &reading);
    // 73 claims of the paper are in the exact class, five of them with a correction there.
    assert!(judged >= 73, "only {judged} bodies judged exactly");
    let spec = RobotSpec::five_link(&Params::default(), reading.convention);
    let mut group = c.benchmark_group("exact");
    group.bench_function("judge_all", |b| {
        b.iter(|| judge_all(black_box(ledger.claims()), model, &reading))
    });
    group.bench_function("derive_and_judge_all", |b| {
        b.iter(|| {
            let model = derive(black_box(&spec)).expect("in the exact class");
            judge_all(ledger.claims(), &model, &reading)
        })
    });
    let failing: Vec<(&Claim, ledger::exact::ExactVerdict)> = ledger
        .claims()
        .iter()
        .filter_map(|c| {
            let v = ledger::exact::judge(c, &c.printed, model, &reading).ok()?;
            (v.status == Status::Fails).then_some((c, v))
        })
        .collect();
    group.bench_function("generate_failing", |b| {
        b.iter(|| {
            failing
                .iter()
                .map(|(c, v)| {
                    let five = ledger::exact::FiveLink {
                        model,
                        reading: &reading,
                    };
                    ledger::exact::vocabulary::generate(c, &five, v)
                })
                .filter(|g| g.vocabulary)
                .count()
        })
    });
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(10);
    targets = bench
}
criterion_main!(benches);
