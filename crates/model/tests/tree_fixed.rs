//! The fixed-size route `tree::FixedModel<N, A>` against the dynamic route `tree::Model`: the
//! five-link (both conventions, N = A = 5) and random 12-link trees (A = 12).
//!
//! The two routes run the same kernels on the same constants; they differ only in sin/cos
//! (the lock-step kernel of `model::fast`, within 4e-16 of libm) and in the Cholesky solve
//! (L D Lᵀ on arrays against nalgebra's L Lᵀ). Tolerance 1e-12 of each quantity's scale, as
//! in `tree_properties.rs`; q̈ is compared through M Δq̈ (backward error) because M can be
//! ill-conditioned on random trees.

mod common;

use common::specs::spec_of;
use common::{config, robot};
use model::spec::{Actuator, Body, RobotSpec, Sense};
use model::tree::{FixedModel, Model, Site};
use nalgebra::{DVector, SVector};
use proptest::prelude::*;

const TOL: f64 = 1e-12;

fn dv<const N: usize>(v: &SVector<f64, N>) -> DVector<f64> {
    DVector::from_column_slice(v.as_slice())
}

/// One actuator per link, between its parent (or the ground) and it.
fn with_joint_actuators(mut spec: RobotSpec) -> RobotSpec {
    spec.actuators = spec
        .links
        .iter()
        .enumerate()
        .map(|(i, l)| Actuator {
            name: format!("u{i}"),
            between: [l.parent.map_or(Body::Ground, Body::Link), Body::Link(i)],
            positive: Sense::Ccw,
        })
        .collect();
    spec
}

fn compare<const N: usize, const A: usize>(
    spec: &RobotSpec,
    q: &SVector<f64, N>,
    dq: &SVector<f64, N>,
    u: &SVector<f64, A>,
) -> Result<(), TestCaseError> {
    let fixed = FixedModel::<N, A>::new(spec).expect("valid spec");
    let model = Model::new(spec).expect("valid spec");
    let (qd, dqd) = (dv(q), dv(dq));
    let t = model.terms(&qd, &dqd).unwrap();
    let (m, h, g) = fixed.terms(q, dq);
    let sm = t.m.amax();
    let w = model.link_rates(&dqd).unwrap().amax();
    let sg = spec.gravity.value * model.total_mass() * 20.0;
    let err = |a: &[f64], b: &[f64]| {
        a.iter()
            .zip(b)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max)
    };
    prop_assert!(err(m.as_slice(), t.m.as_slice()) <= TOL * sm);
    prop_assert!(err(fixed.mass_matrix(q).as_slice(), t.m.as_slice()) <= TOL * sm);
    prop_assert!(err(h.as_slice(), t.h.as_slice()) <= TOL * sm * w * w);
    prop_assert!(err(fixed.coriolis(q, dq).as_slice(), t.h.as_slice()) <= TOL * sm * w * w);
    prop_assert!(err(g.as_slice(), t.g.as_slice()) <= TOL * sg);
    prop_assert!(err(fixed.gravity(q).as_slice(), t.g.as_slice()) <= TOL * sg);
    // D is ±1/0 from the same constants: exact.
    prop_assert!(err(fixed.torque_map().as_slice(), model.torque_map().as_slice()) == 0.0);
    prop_assert!(
        err(
            fixed.link_angles(q).as_slice(),
            model.link_angles(&qd).unwrap().as_slice()
        ) == 0.0
    );
    let te = model.kinetic_energy(&qd, &dqd).unwrap();
    prop_assert!((fixed.kinetic_energy(q, dq) - te).abs() <= TOL * sm * w * w * N as f64);
    let ve = model.potential_energy(&qd).unwrap();
    prop_assert!((fixed.potential_energy(q) - ve).abs() <= TOL * sg);

    let ddq = fixed.forward_dynamics(q, dq, u).expect("positive definite");
    let ddq_dyn = model
        .forward_dynamics(&qd, &dqd, &dv(u))
        .expect("positive definite");
    let du = model.torque_map() * dv(u);
    let scale = sm * ddq_dyn.amax() + t.h.amax() + t.g.amax() + du.amax();
    let residual = &t.m * (dv(&ddq) - &ddq_dyn);
    prop_assert!(residual.amax() <= TOL * scale * N as f64, "M Δq̈ {residual}");
    let tau = fixed.inverse_dynamics(q, dq, &ddq);
    let tau_dyn = model.inverse_dynamics(&qd, &dqd, &dv(&ddq)).unwrap();
    prop_assert!(err(tau.as_slice(), tau_dyn.as_slice()) <= TOL * scale);
    let sites: Vec<Site> = (0..spec.points.len())
        .map(Site::Point)
        .chain([Site::CentreOfMass])
        .collect();
    // All sites at once from one evaluation of sin/cos: the same arithmetic as one by one,
    // so the same bits.
    for (&site, p) in sites.iter().zip(fixed.positions(&sites, q)) {
        prop_assert_eq!(p.unwrap(), fixed.position(site, q).unwrap());
    }
    for &site in &sites {
        let r = 20.0;
        let p = fixed.position(site, q).unwrap() - model.position(site, &qd).unwrap();
        prop_assert!(p.amax() <= TOL * r);
        let v = fixed.velocity(site, q, dq).unwrap() - model.velocity(site, &qd, &dqd).unwrap();
        prop_assert!(v.amax() <= TOL * r * w);
        let a = fixed.jacobian_rate_times_velocity(site, q, dq).unwrap()
            - model.jacobian_rate_times_velocity(site, &qd, &dqd).unwrap();
        prop_assert!(a.amax() <= TOL * r * w * w);
        let j = fixed.jacobian(site, q).unwrap();
        prop_assert!(err(j.as_slice(), model.jacobian(site, &qd).unwrap().as_slice()) <= TOL * r);
    }
    Ok(())
}

fn svec<const N: usize>(r: f64) -> impl Strategy<Value = SVector<f64, N>> {
    prop::collection::vec(-r..r, N).prop_map(|v| SVector::from_column_slice(&v))
}

proptest! {
    #![proptest_config(config(128, "tree_fixed"))]

    #[test]
    fn five_link_fixed_equals_dynamic(
        robot in robot(), q in svec::<5>(10.0), dq in svec::<5>(10.0), u in svec::<5>(100.0)
    ) {
        let spec = RobotSpec::five_link(robot.params(), robot.convention());
        compare::<5, 5>(&spec, &q, &dq, &u)?;
    }

    #[test]
    fn twelve_link_fixed_equals_dynamic(
        spec in spec_of(12).prop_map(with_joint_actuators),
        q in svec::<12>(10.0), dq in svec::<12>(5.0), u in svec::<12>(50.0)
    ) {
        compare::<12, 12>(&spec, &q, &dq, &u)?;
    }

    /// A passive robot: no actuators (A = 0).
    #[test]
    fn passive_three_link_fixed_equals_dynamic(
        spec in spec_of(3).prop_map(|mut s| { s.actuators.clear(); s }),
        q in svec::<3>(10.0), dq in svec::<3>(5.0)
    ) {
        compare::<3, 0>(&spec, &q, &dq, &SVector::zeros())?;
    }
}

#[test]
fn wrong_sizes_are_typed_errors() {
    let spec = RobotSpec::five_link(&model::Params::default(), model::Convention::Printed);
    assert_eq!(
        FixedModel::<4>::new(&spec).unwrap_err(),
        model::tree::ModelError::WrongDof {
            expected: 4,
            got: 5
        }
    );
    assert_eq!(
        FixedModel::<5, 2>::new(&spec).unwrap_err(),
        model::tree::ModelError::WrongActuatorCount {
            expected: 2,
            got: 5
        }
    );
    let m = FixedModel::<5>::new(&spec).unwrap();
    let q = SVector::<f64, 5>::from_element(f64::NAN);
    assert!(m.forward_dynamics(&q, &q, &SVector::zeros()).is_err());
}
