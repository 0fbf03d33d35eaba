//! Where the ledger's time goes (truth tables, claims, consistency):
//! `cargo run --release -p ledger --example ledger_timing`.

use std::time::Instant;

fn main() {
    let dir = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../derivations/arous-boubaker-2014"
    );
    let Ok(l) = ledger::load(dir) else { return };
    let case = gait::Case::default();
    let t = Instant::now();
    let truth = ledger::ModelTruth::new(&case, &ledger::SamplingOptions::default());
    let t_truth = t.elapsed();
    let t = Instant::now();
    let rep = l.check_with(&truth);
    let t_claims = t.elapsed();
    let t = Instant::now();
    let c = ledger::consistency::run(&l);
    let t_cons = t.elapsed();
    println!(
        "truth {:.1} ms, claims + consistency {:.1} ms (consistency alone {:.1} ms), {} claims, {} checks",
        t_truth.as_secs_f64() * 1e3,
        t_claims.as_secs_f64() * 1e3,
        t_cons.as_secs_f64() * 1e3,
        rep.claims.len(),
        c.len()
    );
}
