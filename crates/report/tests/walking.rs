//! The reports' walking sections: the paper's gait through the impact (own checks, agreement
//! of the robot-file route with the case's robot, verdicts that follow from the numbers) and
//! the compass gait's periodic gait of derivations/goswami-1998 (the published fixed point,
//! determinism of the figures).

use std::path::PathBuf;

use model::Convention;
use report::walking::{self, paper};
use walk::Dynamics as _;

fn robot_file(name: &str) -> model::spec::RobotSpec {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../robots")
        .join(name);
    model::robot_file::load(&path).expect("a shipped robot")
}

#[test]
fn every_walking_check_passes_on_the_default_case() {
    let w = walking::compute(&gait::Case::default());
    let checks = w.checks();
    assert_eq!(checks.len(), 8, "4 per convention");
    for c in &checks {
        assert_eq!(
            c.status,
            report::summary::CheckStatus::Pass,
            "{}: {} > {}",
            c.id,
            c.value,
            c.limit
        );
    }
}

#[test]
fn the_shipped_paper_files_give_the_same_impact_as_the_cases_robot() {
    // The section builds the robot from the case (RobotSpec::five_link); with Table 1 it must
    // be robots/arous-boubaker-2014*.toml, [walking] table included.
    let case = gait::Case::default();
    for (conv, file) in [
        (Convention::Printed, "arous-boubaker-2014.toml"),
        (Convention::Hanging, "arous-boubaker-2014-hanging.toml"),
    ] {
        let t = paper::through_impact(&case, conv).unwrap();
        let w = walk::walker(&robot_file(file), None).unwrap();
        let (post, imp, _) = w.impact_and_swap(&t.end).unwrap();
        // Two evaluations of the same model from differently written specs: rounding.
        for (a, b) in post.iter().zip(&t.post) {
            assert!((a - b).abs() <= 1e-12, "{conv:?}: {a} vs {b}");
        }
        assert!((imp.energy_lost - t.energy_lost).abs() <= 1e-12);
        let n = w.model.dof();
        let ankle = w.model.swing_point(&t.end[..n]);
        assert!((ankle[1] - t.height_tf).abs() <= 1e-12);
    }
}

#[test]
fn verdicts_follow_from_the_numbers() {
    let case = gait::Case::default();
    for conv in Convention::ALL {
        let t = paper::through_impact(&case, conv).unwrap();
        let max = |x: &[f64]| x.iter().fold(0.0_f64, |a, v| a.max(v.abs()));
        let expected = t.strikes_at_tf
            && max(&t.defect_q) <= paper::PERIODIC
            && max(&t.defect_dq) <= paper::PERIODIC
            && t.t_normal_force_lost.is_none()
            && t.t_below_ground.is_none();
        assert_eq!(t.periodic_walk, expected);
        assert_eq!(t.verdict.contains("cannot be a periodic walk"), !expected);
        // The strike test is the geometry's: on the ground within a micrometre.
        assert_eq!(
            t.strikes_at_tf,
            t.height_tf.abs() <= paper::ON_GROUND && t.ahead_tf > 0.0 && t.normal_speed_tf < 0.0
        );
        // The defect is the relabelled post-impact state minus the gait's start.
        let n = t.defect_q.len();
        for i in 0..n {
            assert!((t.post[n + i] - t.start[n + i] - t.defect_dq[i]).abs() <= 1e-15);
        }
        // The robot's weight is carried on average: the normal force's smallest value is
        // below m g ≈ 448 N (Table 1's 45.6 kg at 9.81 m/s²) unless the robot accelerates
        // upwards throughout, which a step of a biped does not.
        assert!(t.min_normal_force < 45.615 * 9.81, "{}", t.min_normal_force);
    }
}

#[test]
fn the_compass_gait_is_the_published_one_and_its_figures_are_deterministic() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../derivations/goswami-1998");
    let paper = ledger::paper::load(&dir).expect("paper.toml");
    let reference = paper.cycle.expect("[cycle]");
    let spec = robot_file("compass-gait.toml");
    let a = walking::cycle::robot_cycle(&spec, &reference).unwrap();
    let b = walking::cycle::robot_cycle(&spec, &reference).unwrap();
    assert!(a.stable);
    assert_eq!(a.multipliers.len(), 4);
    // Half a unit of the published 4th decimal, and the map solved to 1e-10.
    assert!(
        a.published_difference <= 0.5e-4 + 1e-9,
        "{}",
        a.published_difference
    );
    assert!(a.residual <= 1e-10);
    for c in a.checks() {
        assert_eq!(c.status, report::summary::CheckStatus::Pass, "{}", c.id);
    }
    let fa: Vec<_> = a.figures(&spec).into_iter().map(|f| f.unwrap()).collect();
    let fb: Vec<_> = b.figures(&spec).into_iter().map(|f| f.unwrap()).collect();
    assert_eq!(fa.len(), 3);
    for (x, y) in fa.iter().zip(&fb) {
        assert_eq!(x.svg, y.svg, "{} differs between runs", x.file_name);
        usvg::Tree::from_str(&x.svg, &usvg::Options::default())
            .unwrap_or_else(|e| panic!("{}: {e}", x.file_name));
    }
    assert!(a.paragraph().contains("stable"));
    assert_eq!(a.table().rows.len(), 4 + 3 + 4 + 1);
}
