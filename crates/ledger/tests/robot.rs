//! Claims about a robot file (`ledger::RobotLedger`): the second paper's data
//! (`derivations/goswami-1998` on `robots/compass-gait.toml`) holds, a wrong claim fails
//! exactly with its difference, unknown symbols are refused with file, line and id, and a
//! robot with actuators (RABBIT) gets its own vocabulary.

use std::path::{Path, PathBuf};

use ledger::{Method, RobotLedger, Status};
use model::spec::RobotSpec;

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn robot(name: &str) -> RobotSpec {
    model::robot_file::load(root().join("robots").join(name)).expect("shipped robot file")
}

/// Goswami's printed M, N, N θ̇ and g hold exactly on the compass-gait file; the impact
/// (velocities and relabelling, rational in the state) holds by sampling at heel strike.
#[test]
fn goswamis_printed_model_and_impact_hold_on_the_compass_gait_file() {
    let spec = robot("compass-gait.toml");
    let l = RobotLedger::load(&root().join("derivations/goswami-1998"), &spec).expect("loads");
    assert!(l.errors().is_empty(), "{:?}", l.errors());
    let rep = l.check();
    assert_eq!(rep.claims.len(), 13);
    for c in &rep.claims {
        assert_eq!(
            c.status,
            Status::Holds,
            "{} fails: {:?}",
            c.id,
            c.difference
        );
        assert_eq!(c.sampled_status, Status::Holds, "{} (sampled)", c.id);
        let impact = c.id.starts_with("impact");
        let want = if impact {
            Method::Sampled
        } else {
            Method::Exact
        };
        assert_eq!(c.method, want, "{}", c.id);
        // Every point was usable: 8 with the file's parameters, 64 perturbed.
        assert_eq!(c.points, 72, "{}", c.id);
    }
}
