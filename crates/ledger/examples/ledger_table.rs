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
    let case = gait::Case::default();
    let printed = ledger.chain_theta1(&case, ledger::Chain::Printed);
    let corrected = ledger.chain_theta1(&case, ledger::Chain::Corrected);
    let truth = gait::reduce(&case.robot().expect("robot"), &case.gait)
        .and_then(|r| gait::ClosedForm::solve(&r, &case.gait));
    if let (Some(p), Some(c), Ok(cf)) = (printed, corrected, truth) {
        println!("\n  t      printed chain   corrected chain   gait θ1,d");
        for i in 0..=10 {
            let t = case.gait.t0 + (case.gait.tf - case.gait.t0) * f64::from(i) / 10.0;
            println!("{t:5.2} {:16.6} {:17.9} {:11.9}", p(t), c(t), cf.theta1(t));
        }
    }
}
