//! How long the whole ledger takes for the default case: load, every claim under every
//! reading, consistency and plausibility; and the robot-file ledger on the second paper
//! (Goswami's compass gait): load (symbolic derivation and sampled truth) and check.
//! `cargo bench -p ledger --bench check`.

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
    // The second paper: Goswami's claims on the compass-gait robot file. Loading derives the
    // model symbolically and samples the truth (72 points, impacts included); checking judges
    // every claim (11 exact, 2 sampled at heel strike).
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/../..");
    let goswami = std::path::PathBuf::from(root).join("derivations/goswami-1998");
    let Ok(spec) = model::robot_file::load(format!("{root}/robots/compass-gait.toml")) else {
        return;
    };
    let Ok(robot) = ledger::RobotLedger::load(&goswami, &spec) else {
        return;
    };
    c.bench_function("robot_load_goswami", |b| {
        b.iter(|| ledger::RobotLedger::load(&goswami, &spec).map(|l| l.claims().len()))
    });
    c.bench_function("robot_check_goswami", |b| {
        b.iter(|| robot.check().claims.len())
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(10);
    targets = bench
}
criterion_main!(benches);
