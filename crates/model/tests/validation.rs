//! Bad parameters are typed errors naming the case-file key; suspicious ones are warnings.

mod common;

use common::config;
use model::{Convention, ParamError, Params, Robot};
use proptest::prelude::*;

const FIELDS: [&str; 4] = ["mass", "length", "com", "inertia"];

fn field(p: &mut Params, f: usize) -> &mut [f64; 5] {
    match f {
        0 => &mut p.mass,
        1 => &mut p.length,
        2 => &mut p.com,
        _ => &mut p.inertia,
    }
}

proptest! {
    #![proptest_config(config(128, "validation"))]

    #[test]
    fn non_finite_entries_are_errors_naming_the_key(
        f in 0usize..4, i in 0usize..5,
        bad in prop_oneof![Just(f64::NAN), Just(f64::INFINITY), Just(f64::NEG_INFINITY)],
        convention in prop_oneof![Just(Convention::Printed), Just(Convention::Hanging)],
    ) {
        let mut p = Params::default();
        field(&mut p, f)[i] = bad;
        let key = format!("robot.{}[{i}]", FIELDS[f]);
        let err = Robot::new(p, convention).expect_err("non-finite must be rejected");
        prop_assert!(matches!(&err, ParamError::NotFinite { key: k, .. } if *k == key), "{err:?}");
        prop_assert!(err.to_string().starts_with(&key), "message {err} does not start with {key}");
    }

    #[test]
    fn non_positive_mass_length_inertia_are_errors(
        f in prop_oneof![Just(0usize), Just(1), Just(3)], i in 0usize..5, bad in -10.0f64..=0.0,
    ) {
        let mut p = Params::default();
        field(&mut p, f)[i] = bad;
        let key = format!("robot.{}[{i}]", FIELDS[f]);
        let err = p.validate().expect_err("non-positive must be rejected");
        prop_assert!(matches!(&err, ParamError::NotPositive { key: k, .. } if *k == key), "{err:?}");
        prop_assert_eq!(err.key(), key.as_str());
    }

    #[test]
    fn negative_com_is_an_error_and_zero_com_is_fine(i in 0usize..5, bad in -10.0f64..-1e-300) {
        let mut p = Params::default();
        p.com[i] = bad;
        let err = p.validate().expect_err("negative k must be rejected");
        let key = format!("robot.com[{i}]");
        prop_assert!(matches!(&err, ParamError::Negative { key: k, .. } if *k == key), "{err:?}");
        p.com[i] = 0.0;
        prop_assert!(p.validate().is_ok());
    }

    /// k_i > l_i is legal (Table 1's torso) but warned about, one warning per such link.
    #[test]
    fn com_outside_link_is_a_warning(i in 0usize..5, excess in 1e-9f64..1.0) {
        let mut p = Params::default();
        p.com[2] = 0.1; // bring Table 1's torso CoM inside so only link i can warn
        p.com[i] = p.length[i] + excess;
        let warnings = p.validate().expect("k > l is only a warning");
        prop_assert_eq!(warnings.len(), 1);
        prop_assert_eq!(warnings[0].key.clone(), format!("robot.com[{i}]"));
        let robot = Robot::new(p, Convention::Printed).expect("valid");
        prop_assert_eq!(robot.warnings().len(), 1);
    }
}

#[test]
fn bad_gravity_is_an_error() {
    for (g, nonfinite) in [(0.0, false), (-9.81, false), (f64::NAN, true)] {
        let p = Params {
            gravity: g,
            ..Params::default()
        };
        let err = p.validate().expect_err("bad gravity");
        assert_eq!(err.key(), "robot.gravity");
        assert_eq!(matches!(err, ParamError::NotFinite { .. }), nonfinite);
    }
}

#[test]
fn table1_torso_com_is_outside_its_link() {
    // Table 1: k3 = 1.530 m against l3 = 0.299 m.
    let warnings = Params::default().validate().expect("Table 1 is valid");
    let keys: Vec<_> = warnings.iter().map(|w| w.key.as_str()).collect();
    assert_eq!(keys, ["robot.com[2]"]);
}
