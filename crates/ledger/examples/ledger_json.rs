//! Prints the ledger report for the default case as JSON:
//! `cargo run -p ledger --example ledger_json [DIR]`.

fn main() {
    let dir = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "derivations/arous-boubaker-2014".into());
    match ledger::load(&dir) {
        Ok(l) => {
            let rep = l.check(&gait::Case::default());
            match serde_json::to_string_pretty(&rep) {
                Ok(s) => println!("{s}"),
                Err(e) => eprintln!("{e}"),
            }
        }
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(2);
        }
    }
}
