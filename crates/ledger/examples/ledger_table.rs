//! Prints the ledger's claims table for the default case (Table 1):
//! `cargo run -p ledger --example ledger_table [DIR]`.

fn main() {
    let dir = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "derivations/arous-boubaker-2014".into());
    let ledger = match ledger::load(&dir) {
        Ok(l) => l,
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(2);
        }
    };
    let start = std::time::Instant::now();
    let report = ledger.check(&gait::Case::default());
    let elapsed = start.elapsed();
    print!("{}", report.table());
    println!("\nerrata:");
    for e in report.errata() {
        println!(
            "  {} ({}): printed {} -> corrected {:?}\n      {}",
            e.id, e.equation, e.printed, e.corrected, e.evidence
        );
    }
    println!("checked in {:.0} ms", elapsed.as_secs_f64() * 1e3);
}
