//! The shipped robot files through the general model (`model::tree::Model`), against published
//! or independent closed forms:
//! * the paper's biped, both conventions: today's closed form `model::Robot` (M, H, G, D, T, V,
//!   swing ankle and its Jacobian), at random states;
//! * RABBIT: the automatic-differentiation route;
//! * the paper's files are `RobotSpec::five_link` (the spec the symbolic route and the
//!   ledger derive from), field by field.
//!
//! The compass gait's published model (Goswami, Thuilot & Espiau 1998: M(θ), N(θ, θ̇), g(θ) and
//! the impact) is claims data, `derivations/goswami-1998/claims.toml`, judged by the ledger
//! against this file's model (`crates/ledger/tests/robot.rs`).

mod common;

use std::path::PathBuf;

use model::spec::RobotSpec;
use model::tree::{Model, Site};
use model::{Convention, Params, Robot, Vector5};
use nalgebra::DVector;
use proptest::prelude::*;

fn load(name: &str) -> RobotSpec {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../robots")
        .join(name);
    model::robot_file::load(&path).unwrap_or_else(|e| panic!("{e}"))
}

fn dv(v: &Vector5) -> DVector<f64> {
    DVector::from_column_slice(v.as_slice())
}

fn max_diff(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

fn scale(a: &[f64]) -> f64 {
    a.iter().fold(0.0f64, |m, x| m.max(x.abs())).max(1.0)
}

proptest! {
    #![proptest_config(common::config(256, "robot_files_model"))]

    /// The paper's files through the general model reproduce the closed form. Both evaluate the
    /// same sums of the same products in a different order: rounding of a few ulp of each
    /// quantity's largest term, so 1e-13 relative to its scale (1 for quantities near zero).
    #[test]
    fn the_paper_files_through_the_general_model_equal_the_closed_form(
        q in common::angles(), dq in common::vec5(5.0), hanging in any::<bool>()
    ) {
        let (file, convention) = if hanging {
            ("arous-boubaker-2014-hanging.toml", Convention::Hanging)
        } else {
            ("arous-boubaker-2014.toml", Convention::Printed)
        };
        let spec = load(file);
        let model = Model::new(&spec).expect("valid file");
        let robot = Robot::new(Params::default(), convention).expect("Table 1");
        let (qd, dqd) = (dv(&q), dv(&dq));
        let t = model.terms(&qd, &dqd).expect("lengths");
        for (name, got, want) in [
            ("M", t.m.as_slice().to_vec(), robot.mass_matrix(&q).as_slice().to_vec()),
            ("H", t.h.as_slice().to_vec(), robot.coriolis(&q, &dq).as_slice().to_vec()),
            ("G", t.g.as_slice().to_vec(), robot.gravity(&q).as_slice().to_vec()),
            ("D", model.torque_map().as_slice().to_vec(), robot.torque_map().as_slice().to_vec()),
        ] {
            let err = max_diff(&got, &want);
            prop_assert!(err <= 1e-13 * scale(&want), "{file} {name}: {err:e}");
        }
        let tk = model.kinetic_energy(&qd, &dqd).unwrap();
        let tr = robot.kinetic_energy(&q, &dq);
        prop_assert!((tk - tr).abs() <= 1e-13 * tr.abs().max(1.0));
        let v = model.potential_energy(&qd).unwrap();
        let vr = robot.potential_energy(&q);
        prop_assert!((v - vr).abs() <= 1e-13 * vr.abs().max(1.0));
        let ankle = spec.points.iter().position(|p| p.name == "swing ankle").expect("point");
        let p = model.position(Site::Point(ankle), &qd).unwrap();
        let f = robot.foot(&q);
        prop_assert!((p.x - f.x).abs() <= 1e-13 && (p.y - f.y).abs() <= 1e-13);
        let j = model.jacobian(Site::Point(ankle), &qd).unwrap();
        let jr = robot.foot_jacobian(&q);
        prop_assert!(max_diff(j.as_slice(), jr.as_slice()) <= 1e-13 * scale(jr.as_slice()));
    }
}

/// RABBIT has no published closed form in the form of the file; its model must at least be
/// what the automatic-differentiation route derives from its Lagrangian (the ground truth),
/// checked here at a few states against the general model. The two routes sum the same terms
/// in different orders (AD through dual numbers of the CoM positions, the general route
/// through the A_jk coefficients): a few ulp of the largest entry, so 1e-12 relative, the
/// bound `tree_properties.rs` uses for random trees.
#[test]
fn rabbit_through_the_general_model_equals_automatic_differentiation() {
    let spec = load("rabbit.toml");
    let model = Model::new(&spec).expect("valid file");
    let ad = model::tree::ad::Lagrangian::new(&spec).expect("valid file");
    for k in 0..8 {
        let x = f64::from(k);
        let q = DVector::from_fn(5, |i, _| 0.3 * (x + i as f64).sin());
        let dq = DVector::from_fn(5, |i, _| 2.0 * (x - i as f64).cos());
        let t = model.terms(&q, &dq).unwrap();
        let m = ad.mass_matrix(&q).unwrap();
        let h = ad.coriolis(&q, &dq).unwrap();
        let g = ad.gravity(&q).unwrap();
        assert!(max_diff(t.m.as_slice(), m.as_slice()) <= 1e-12 * scale(m.as_slice()));
        assert!(max_diff(t.h.as_slice(), h.as_slice()) <= 1e-12 * scale(h.as_slice()));
        assert!(max_diff(t.g.as_slice(), g.as_slice()) <= 1e-12 * scale(g.as_slice()));
    }
}

/// The paper's files are `RobotSpec::five_link` written as data: the same spec field by field
/// (links, angles, expressions and values of every quantity, points, actuators, `[walking]`),
/// apart from the name. The values compare exactly: both are the same decimal literals of
/// Table 1 and the same differences `l4 - k4`, `l5 - k5` evaluated in f64.
#[test]
fn the_paper_files_are_the_five_link_spec() {
    for (file, convention) in [
        ("arous-boubaker-2014.toml", Convention::Printed),
        ("arous-boubaker-2014-hanging.toml", Convention::Hanging),
    ] {
        let from_file = load(file);
        let spec = RobotSpec {
            name: from_file.name.clone(),
            ..RobotSpec::five_link(&Params::default(), convention)
        };
        assert_eq!(from_file, spec, "{file}");
    }
}
