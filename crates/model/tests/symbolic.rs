//! The symbolic route (`model::symbolic::derive` on `RobotSpec::five_link`) against the numeric
//! closed form `model::Robot`, and its exact internal identities.

mod common;

use std::collections::HashMap;

use model::spec::RobotSpec;
use model::symbolic::{SymbolicModel, derive};
use model::{Convention, Params, Robot, Vector5};
use proptest::prelude::*;
use symbolic::{Expr, Symbol, parse};

fn eval(e: &Expr, values: &HashMap<String, f64>) -> f64 {
    e.eval(|s| values.get(s.name()).copied())
        .unwrap_or_else(|err| panic!("{e}: {err}"))
}

fn values(params: &Params, q: &Vector5, dq: &Vector5) -> HashMap<String, f64> {
    let spec = RobotSpec::five_link(params, Convention::Printed);
    let mut v: HashMap<String, f64> = SymbolicModel::parameter_values(&spec)
        .into_iter()
        .map(|(s, x)| (s.name().to_string(), x))
        .collect();
    for i in 0..5 {
        v.insert(format!("th{}", i + 1), q[i]);
        v.insert(format!("dth{}", i + 1), dq[i]);
    }
    v
}

/// max |a − b| over entries, relative to max |b| (the object's scale, as the ledger measures).
fn rel(a: &[f64], b: &[f64]) -> f64 {
    let scale = b.iter().fold(0.0f64, |m, x| m.max(x.abs())).max(1e-300);
    a.iter()
        .zip(b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
        / scale
}

fn matrix(m: &[Vec<Expr>], v: &HashMap<String, f64>) -> Vec<f64> {
    m.iter().flatten().map(|e| eval(e, v)).collect()
}

fn vector(m: &[Expr], v: &HashMap<String, f64>) -> Vec<f64> {
    m.iter().map(|e| eval(e, v)).collect()
}

fn models() -> [(Convention, SymbolicModel); 2] {
    Convention::ALL.map(|c| {
        (
            c,
            derive(&RobotSpec::five_link(&Params::default(), c)).expect("exact class"),
        )
    })
}

fn params_strategy() -> impl Strategy<Value = Params> {
    let f = prop::array::uniform5(0.5f64..2.0);
    (
        f.clone(),
        f.clone(),
        prop::array::uniform5(0.0f64..2.0),
        f,
        0.5f64..2.0,
    )
        .prop_map(|(fm, fl, fk, fi, fg)| {
            let b = Params::default();
            Params {
                mass: std::array::from_fn(|i| b.mass[i] * fm[i]),
                length: std::array::from_fn(|i| b.length[i] * fl[i]),
                com: std::array::from_fn(|i| b.com[i] * fk[i]),
                inertia: std::array::from_fn(|i| b.inertia[i] * fi[i]),
                gravity: b.gravity * fg,
            }
        })
}

fn state() -> impl Strategy<Value = (Vector5, Vector5)> {
    (
        prop::array::uniform5(-std::f64::consts::PI..std::f64::consts::PI),
        prop::array::uniform5(-3.0f64..3.0),
    )
        .prop_map(|(q, dq)| (Vector5::from(q), Vector5::from(dq)))
}

proptest! {
    #![proptest_config(common::config(128, "symbolic"))]

    /// Every derived quantity equals the numeric closed form at random states and perturbed
    /// parameters, both conventions. Both routes are sums of ≲ 30 products of O(1) numbers
    /// (our coefficients are exact; the f64 evaluation rounds each term once or twice), so
    /// they agree to a few 1e-16 of each object's scale; 1e-13 is the bound.
    #[test]
    fn equals_the_numeric_route(params in params_strategy(), (q, dq) in state()) {
        for (convention, sym) in models() {
            let robot = Robot::new(params.clone(), convention).expect("valid parameters");
            let v = values(&params, &q, &dq);
            let check = |name: &str, ours: Vec<f64>, theirs: Vec<f64>| {
                let e = rel(&ours, &theirs);
                assert!(e <= 1e-13, "{convention} {name}: relative error {e:e}");
            };
            check("M", matrix(&sym.mass_matrix, &v), robot.mass_matrix(&q).transpose().as_slice().to_vec());
            check("C", matrix(&sym.coriolis_matrix, &v), robot.coriolis_matrix(&q, &dq).transpose().as_slice().to_vec());
            check("H", vector(&sym.coriolis, &v), robot.coriolis(&q, &dq).as_slice().to_vec());
            check("G", vector(&sym.gravity, &v), robot.gravity(&q).as_slice().to_vec());
            check("dG/dq", matrix(&sym.gravity_jacobian, &v), robot.gravity_jacobian(&q).transpose().as_slice().to_vec());
            check("D", matrix(&sym.torque_map, &v), robot.torque_map().transpose().as_slice().to_vec());
            check("T", vec![eval(&sym.kinetic, &v)], vec![robot.kinetic_energy(&q, &dq)]);
            check("V", vec![eval(&sym.potential, &v)], vec![robot.potential_energy(&q)]);
            let foot = sym.point("swing ankle").expect("the foot");
            check("foot", vector(&foot.position, &v), robot.foot(&q).as_slice().to_vec());
            let j: Vec<f64> = foot.jacobian.iter().flat_map(|row| vector(row, &v)).collect();
            check("J", j, robot.foot_jacobian(&q).transpose().as_slice().to_vec());
            let com: Vec<f64> = sym.centres_of_mass.iter().flat_map(|c| vector(c, &v)).collect();
            let theirs: Vec<f64> = robot.centres_of_mass(&q).iter().flat_map(|c| [c[0], c[1]]).collect();
            check("centres of mass", com, theirs);
        }
    }
}

/// Identities that hold exactly in the normal form, not only to rounding: M symmetric with
/// constant diagonal; H from the Christoffel symbols equals H from the Euler–Lagrange
/// equation, d/dt(∂T/∂q̇) − ∂T/∂q − M q̈; Ṁ − 2C is skew-symmetric; T = ½ q̇ᵀ M q̇.
#[test]
fn exact_identities() {
    for (convention, sym) in models() {
        let n = sym.coordinates.len();
        let dq: Vec<Expr> = sym
            .velocities
            .iter()
            .map(|v| Expr::symbol(v.clone()))
            .collect();
        let mut quadratic = Expr::zero();
        for i in 0..n {
            for j in 0..n {
                assert_eq!(
                    sym.mass_matrix[i][j], sym.mass_matrix[j][i],
                    "{convention} M{i}{j}"
                );
                quadratic = &quadratic + &(&(&dq[i] * &sym.mass_matrix[i][j]) * &dq[j]);
            }
            for q in &sym.coordinates {
                assert!(
                    sym.mass_matrix[i][i].derivative(q).is_zero(),
                    "{convention} M{i}{i}"
                );
            }
        }
        assert_eq!(
            quadratic.scale(&symbolic::ratio(1, 2)),
            sym.kinetic,
            "{convention} T"
        );
        for i in 0..n {
            let p_i = sym.kinetic.derivative(&sym.velocities[i]);
            let mut lagrange = -&sym.kinetic.derivative(&sym.coordinates[i]);
            for (q, d) in sym.coordinates.iter().zip(&dq) {
                lagrange = &lagrange + &(&p_i.derivative(q) * d);
            }
            assert_eq!(lagrange, sym.coriolis[i], "{convention} H{i}");
            for j in 0..n {
                let mdot = sym
                    .coordinates
                    .iter()
                    .zip(&dq)
                    .fold(Expr::zero(), |acc, (q, d)| {
                        &acc + &(&sym.mass_matrix[i][j].derivative(q) * d)
                    });
                let mdot_ji = sym
                    .coordinates
                    .iter()
                    .zip(&dq)
                    .fold(Expr::zero(), |acc, (q, d)| {
                        &acc + &(&sym.mass_matrix[j][i].derivative(q) * d)
                    });
                let two = Expr::int(2);
                let s_ij = &mdot - &(&two * &sym.coriolis_matrix[i][j]);
                let s_ji = &mdot_ji - &(&two * &sym.coriolis_matrix[j][i]);
                assert_eq!(s_ij, -&s_ji, "{convention} skew ({i}, {j})");
            }
        }
    }
}

/// In the paper's own symbols the derived entries are exactly the printed ones where the
/// paper is right, and the hand-written corrections where it is not (printed convention).
#[test]
fn the_papers_entries_in_its_symbols() {
    let [(_, sym), _] = models();
    let m = |i: usize, j: usize| &sym.mass_matrix[i - 1][j - 1];
    let p = |s: &str| parse(s).expect("class");
    assert_eq!(
        *m(1, 2),
        p("(m2*l1*k2 + m3*l1*l2 + m4*l1*l2 + m5*l1*l2)*cos(th1 - th2)")
    );
    assert_eq!(*m(1, 1), p("m1*k1^2 + I1 + (m2 + m3 + m4 + m5)*l1^2"));
    assert_eq!(
        *m(1, 4),
        p("(m4*l1*(l4 - k4) + m5*l1*l4)*cos(th1 + th4)"),
        "corrected M14"
    );
    assert_ne!(
        *m(1, 4),
        p("(m4*l1*(l4 - k4)) + m5*l1*l5*cos(th1 + th5)"),
        "printed M14"
    );
    assert_eq!(
        sym.gravity[0],
        p("g*(m1*k1 + (m2 + m3 + m4 + m5)*l1)*cos(th1)")
    );
    let h13 = sym.coriolis[0]
        .derivative(&Symbol::new("dth3"))
        .derivative(&Symbol::new("dth3"));
    assert_eq!(
        h13.scale(&symbolic::ratio(1, 2)),
        p("m3*l1*k3*sin(th1 - th3)"),
        "corrected h13"
    );
    assert_eq!(
        sym.point("swing ankle").expect("the foot").position[0],
        p("l1*cos(th1) + l2*cos(th2) - l4*cos(th4) - l5*cos(th5)")
    );
}

#[test]
fn outside_the_class_names_the_key() {
    let mut spec = RobotSpec::five_link(&Params::default(), Convention::Printed);
    spec.links[2].com.expr = "sqrt(k3)".into();
    let err = derive(&spec).unwrap_err().to_string();
    assert_eq!(
        err,
        "link[2].com: not in the exact class: the function `sqrt`"
    );
    let mut spec = RobotSpec::five_link(&Params::default(), Convention::Printed);
    spec.links[1].angle = model::spec::Angle::Relative {
        positive: model::spec::Sense::Ccw,
        offset: model::spec::Quantity::number(0.3),
    };
    let err = derive(&spec).unwrap_err().to_string();
    assert!(
        err.starts_with("link[1].angle: not in the exact class"),
        "{err}"
    );
}
