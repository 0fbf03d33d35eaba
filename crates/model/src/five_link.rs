//! The paper's five-link biped as a [`RobotSpec`], in the paper's symbols: the one description
//! both the symbolic route ([`crate::symbolic::derive`], the ledger's exact verdicts) and the
//! general model ([`crate::tree::Model`], the walking layer) start from. The robot files
//! `robots/arous-boubaker-2014.toml` and `-hanging.toml` write the same robot as data
//! (`tests/robot_files_model.rs` checks that they agree).

use crate::params::{Convention, Params};
use crate::spec::{
    Actuator, Angle, Axis, Body, Link, Parameter, Point, Quantity, RobotSpec, Sense, Walking,
};

/// The names of the five links, in the spec's order (link i carries coordinate `th{i+1}`).
const LINKS: [&str; 5] = [
    "stance shank",
    "stance thigh",
    "torso",
    "swing thigh",
    "swing shank",
];

/// The point at the far end of each link, in the same order (the swing ankle is h(θ) of (1)).
const POINTS: [&str; 5] = [
    "stance knee",
    "hip",
    "torso tip",
    "swing knee",
    "swing ankle",
];

/// The quantity written as the expression `expr` (in the parameters' symbols) with `value`.
fn symbol(expr: &str, value: f64) -> Quantity {
    Quantity {
        value,
        expr: expr.to_owned(),
    }
}

impl RobotSpec {
    /// The five-link biped of Arous & Boubaker (2014) with parameters `params` (Table 1 by
    /// default) under `convention`, in the paper's symbols.
    ///
    /// * Parameters `m1..m5`, `l1..l5`, `k1..k5`, `I1..I5` and `g`, each a plain number (the
    ///   value of `params`), as a robot file's `[parameters]` are: every other quantity is
    ///   written in these symbols, so that [`crate::symbolic::derive`] gives expressions in
    ///   them and the numeric routes their values.
    /// * Coordinates `th1..th5`, all absolute: stance shank, stance thigh and torso from `+x`
    ///   counter-clockwise (φ = θ); the swing thigh and shank from `-x`, clockwise under
    ///   [`Convention::Printed`] (φ = π − θ, direction (−cos θ, sin θ)) and counter-clockwise
    ///   under [`Convention::Hanging`] (φ = π + θ, direction −(cos θ, sin θ)).
    /// * Tree: shank → thigh (at `l1`) → torso and swing thigh (both at the hip, `l2`);
    ///   swing thigh → swing shank (at `l4`). Centres of mass from each link's proximal
    ///   joint: `k1`, `k2`, `k3`, `l4 - k4`, `l5 - k5` (Table 1's k_i is measured from the
    ///   joint farther from the hip).
    /// * Points at each link's far end: `stance knee`, `hip`, `torso tip`, `swing knee`,
    ///   `swing ankle` (h(θ) of (1)), in that order.
    /// * Actuators `U1..U5` between ground–stance shank, stance shank–thigh, stance
    ///   thigh–torso, torso–swing thigh, swing thigh–swing shank, counter-clockwise on the
    ///   second body: D is the D_true of [`crate::Robot::torque_map`].
    /// * `[walking]`: the swing ankle strikes; stance and swing shanks and thighs swap;
    ///   level ground.
    ///
    /// Nothing is validated here ([`Params::validate`] does that).
    pub fn five_link(params: &Params, convention: Convention) -> RobotSpec {
        let p = params;
        let swing = match convention {
            Convention::Printed => Sense::Cw,
            Convention::Hanging => Sense::Ccw,
        };
        let mut parameters = Vec::new();
        for (prefix, values) in [
            ("m", &p.mass),
            ("l", &p.length),
            ("k", &p.com),
            ("I", &p.inertia),
        ] {
            for (i, &value) in values.iter().enumerate() {
                parameters.push(Parameter {
                    name: format!("{prefix}{}", i + 1),
                    quantity: Quantity::number(value),
                });
            }
        }
        parameters.push(Parameter {
            name: "g".into(),
            quantity: Quantity::number(p.gravity),
        });
        let (l, k) = (&p.length, &p.com);
        // (parent, at, axis, sense, com along the link from its proximal joint)
        let tree = [
            (
                None,
                Quantity::zero(),
                Axis::PosX,
                Sense::Ccw,
                symbol("k1", k[0]),
            ),
            (
                Some(0),
                symbol("l1", l[0]),
                Axis::PosX,
                Sense::Ccw,
                symbol("k2", k[1]),
            ),
            (
                Some(1),
                symbol("l2", l[1]),
                Axis::PosX,
                Sense::Ccw,
                symbol("k3", k[2]),
            ),
            (
                Some(1),
                symbol("l2", l[1]),
                Axis::NegX,
                swing,
                symbol("l4 - k4", l[3] - k[3]),
            ),
            (
                Some(3),
                symbol("l4", l[3]),
                Axis::NegX,
                swing,
                symbol("l5 - k5", l[4] - k[4]),
            ),
        ];
        let links = tree
            .into_iter()
            .enumerate()
            .map(|(i, (parent, at, from, positive, com))| Link {
                name: LINKS[i].into(),
                parent,
                at,
                coordinate: format!("th{}", i + 1),
                angle: Angle::Absolute { from, positive },
                length: symbol(&format!("l{}", i + 1), l[i]),
                com,
                com_across: Quantity::zero(),
                mass: symbol(&format!("m{}", i + 1), p.mass[i]),
                inertia: symbol(&format!("I{}", i + 1), p.inertia[i]),
            })
            .collect();
        let points = POINTS
            .into_iter()
            .enumerate()
            .map(|(i, name)| Point {
                name: name.into(),
                link: i,
                at: symbol(&format!("l{}", i + 1), l[i]),
                across: Quantity::zero(),
            })
            .collect();
        let joints = [
            [Body::Ground, Body::Link(0)],
            [Body::Link(0), Body::Link(1)],
            [Body::Link(1), Body::Link(2)],
            [Body::Link(2), Body::Link(3)],
            [Body::Link(3), Body::Link(4)],
        ];
        let actuators = joints
            .into_iter()
            .enumerate()
            .map(|(i, between)| Actuator {
                name: format!("U{}", i + 1),
                between,
                positive: Sense::Ccw,
            })
            .collect();
        RobotSpec {
            name: format!("Arous & Boubaker (2014) five-link biped, {convention} convention"),
            gravity: symbol("g", p.gravity),
            parameters,
            links,
            point_masses: Vec::new(),
            points,
            actuators,
            walking: Some(Walking {
                swing_point: 4,
                swap: vec![[0, 4], [1, 3]],
                slope: Quantity::zero(),
            }),
        }
    }
}
