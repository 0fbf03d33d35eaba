//! The verdicts on a robot file's claims: `cargo run -p ledger --example robot_table --
//! derivations/goswami-1998 robots/compass-gait.toml`.

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let (Some(dir), Some(robot)) = (args.get(1), args.get(2)) else {
        eprintln!("usage: robot_table DERIVATION_DIR ROBOT_FILE");
        std::process::exit(2);
    };
    let spec = match model::robot_file::load(robot) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(2);
        }
    };
    let ledger = match ledger::RobotLedger::load(std::path::Path::new(dir), &spec) {
        Ok(l) => l,
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(2);
        }
    };
    let rep = ledger.check();
    for c in &rep.claims {
        println!(
            "{:<20} {:<8} {:<8} residual {:.3e} points {:>3} {}",
            c.id,
            c.status.as_str(),
            c.method.as_str(),
            c.residual,
            c.points,
            c.difference.as_deref().unwrap_or("")
        );
    }
    if std::env::var_os("ROBOT_TABLE_MATH").is_some() {
        for c in &rep.claims {
            let m = c.printed_math.as_ref().map_or("", |m| m.latex.as_str());
            println!("{:<20} {m}", c.id);
        }
    }
    for e in &rep.errors {
        println!("error: {e}");
    }
}
