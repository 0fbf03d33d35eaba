//! `[robot] file = "..."`: the paper's five-link biped read from a robot file.
//!
//! The gait, the ledger and the report work on the paper's five-link model, so a robot file
//! named by a case must be that robot: five links, stance shank (on the ground) → stance thigh
//! → {torso, swing thigh → swing shank}, each attached at its parent's far end; absolute angles,
//! the stance links and the torso from `+x` counter-clockwise, both swing links from `-x`
//! (`positive = "cw"` is the convention `printed`, `"ccw"` is `hanging`); no offsets across a
//! link and no point masses; and the five actuators U1..U5 of the paper's joints, each
//! `between = [parent, child]`, `positive = "ccw"`. Anything else is
//! [`CaseError::NotFiveLink`], saying what differs.
//!
//! Its parameters become the case's `robot.*` values. The file measures a centre of mass from a
//! link's proximal joint; the case, as Table 1, from the joint farther from the hip, so for the
//! swing links k = l − com (see `farther_distance`).

use std::path::Path;

use model::spec::{Actuator, Angle, Axis, Body, Link, RobotSpec, Sense};
use model::{Convention, Params};

use crate::error::CaseError;

/// Link i of the paper (0-based) as it is called in messages.
const ROLES: [&str; 5] = [
    "stance shank",
    "stance thigh",
    "torso",
    "swing thigh",
    "swing shank",
];

/// Reads the robot file at `path` (already joined to the case file's directory) as the paper's
/// five-link robot.
pub(super) fn load(path: &Path) -> Result<(Params, Convention), CaseError> {
    let spec = model::robot_file::load(path).map_err(|source| CaseError::RobotFile {
        source: Box::new(source),
    })?;
    five_link(&spec).map_err(|reason| CaseError::NotFiveLink {
        file: path.to_owned(),
        reason,
    })
}

/// The paper's parameters and convention of `spec`, or what keeps it from being the paper's
/// five-link robot.
pub fn five_link(spec: &RobotSpec) -> Result<(Params, Convention), String> {
    let order = paper_order(spec)?;
    let link = |i: usize| &spec.links[order[i]];
    for (i, &index) in order.iter().enumerate().skip(1) {
        let parent = match i {
            1 => 0,
            2 | 3 => 1,
            _ => 3,
        };
        let l = &spec.links[index];
        // The default `at` is the parent's length, so this is a bit-for-bit comparison.
        #[allow(
            clippy::float_cmp,
            reason = "the default is a copy of the parent's length"
        )]
        if l.at.value != link(parent).length.value {
            return Err(format!(
                "the {} ({:?}) must be attached at the far end of the {} (at = {}), not at {}",
                ROLES[i],
                l.name,
                ROLES[parent],
                link(parent).length.value,
                l.at.value
            ));
        }
    }
    let convention = convention(spec, &order)?;
    for (i, role) in ROLES.iter().enumerate() {
        if link(i).com_across.value != 0.0 {
            return Err(format!(
                "the {role} ({:?}) has com_across = {}; the paper's links have their centre of mass on the link",
                link(i).name,
                link(i).com_across.value
            ));
        }
    }
    if let Some(p) = spec.point_masses.iter().find(|p| p.mass.value != 0.0) {
        return Err(format!(
            "point mass {:?}: the paper's robot has none",
            p.name
        ));
    }
    actuators(spec, &order)?;
    let values = |f: fn(&Link) -> f64| -> [f64; 5] { std::array::from_fn(|i| f(link(i))) };
    let mut com = values(|l| l.com.value);
    for i in [3, 4] {
        com[i] = farther_distance(link(i).length.value, com[i]);
    }
    let params = Params {
        mass: values(|l| l.mass.value),
        length: values(|l| l.length.value),
        com,
        inertia: values(|l| l.inertia.value),
        gravity: spec.gravity.value,
    };
    Ok((params, convention))
}

/// The file's link indices in the paper's order (stance shank, stance thigh, torso, swing
/// thigh, swing shank), found from the tree alone.
fn paper_order(spec: &RobotSpec) -> Result<[usize; 5], String> {
    let n = spec.links.len();
    if n != 5 {
        return Err(format!("it has {n} links; the paper's robot has 5"));
    }
    let children = |p: Option<usize>| -> Vec<usize> {
        (0..n).filter(|&i| spec.links[i].parent == p).collect()
    };
    let only = |list: Vec<usize>, what: &str| -> Result<usize, String> {
        match list[..] {
            [i] => Ok(i),
            _ => Err(format!(
                "{what} must carry exactly one link, not {} ({})",
                list.len(),
                names(spec, &list)
            )),
        }
    };
    let shank = only(children(None), "the ground")?;
    let thigh = only(
        children(Some(shank)),
        &format!("the stance shank ({:?})", spec.links[shank].name),
    )?;
    let at_hip = children(Some(thigh));
    let leaves: Vec<usize> = at_hip
        .iter()
        .copied()
        .filter(|&i| children(Some(i)).is_empty())
        .collect();
    let (torso, swing_thigh) = match (&at_hip[..], &leaves[..]) {
        ([a, b], [leaf]) => (*leaf, if leaf == a { *b } else { *a }),
        _ => {
            return Err(format!(
                "the stance thigh ({:?}) must carry the torso (a link with nothing on it) and the \
                 swing thigh (carrying the swing shank); it carries {}",
                spec.links[thigh].name,
                names(spec, &at_hip)
            ));
        }
    };
    let swing_shank = only(
        children(Some(swing_thigh)),
        &format!("the swing thigh ({:?})", spec.links[swing_thigh].name),
    )?;
    Ok([shank, thigh, torso, swing_thigh, swing_shank])
}

fn names(spec: &RobotSpec, list: &[usize]) -> String {
    if list.is_empty() {
        return "none".to_owned();
    }
    list.iter()
        .map(|&i| format!("{:?}", spec.links[i].name))
        .collect::<Vec<_>>()
        .join(", ")
}

/// The swing-leg convention, from the angles of the five links.
fn convention(spec: &RobotSpec, order: &[usize; 5]) -> Result<Convention, String> {
    let absolute = |i: usize| match spec.links[order[i]].angle {
        Angle::Absolute { from, positive } => Some((from, positive)),
        Angle::Relative { .. } => None,
    };
    let describe = |i: usize| {
        let l = &spec.links[order[i]];
        match &l.angle {
            Angle::Absolute { from, positive } => format!(
                "the {} ({:?}) has angle = {{ from = \"{}\", positive = \"{}\" }}",
                ROLES[i],
                l.name,
                axis_name(*from),
                sense_name(*positive)
            ),
            Angle::Relative { .. } => {
                format!("the {} ({:?}) has a relative angle", ROLES[i], l.name)
            }
        }
    };
    for i in 0..3 {
        if absolute(i) != Some((Axis::PosX, Sense::Ccw)) {
            return Err(format!(
                "{}; the paper's stance links and torso have absolute angles from \"+x\", \"ccw\"",
                describe(i)
            ));
        }
    }
    let swing = |i: usize| match absolute(i) {
        Some((Axis::NegX, Sense::Cw)) => Ok(Convention::Printed),
        Some((Axis::NegX, Sense::Ccw)) => Ok(Convention::Hanging),
        _ => Err(format!(
            "{}; the paper's swing links have absolute angles from \"-x\", \"cw\" (printed) or \
             \"ccw\" (hanging)",
            describe(i)
        )),
    };
    let (thigh, shank) = (swing(3)?, swing(4)?);
    if thigh != shank {
        return Err(format!(
            "the swing thigh reads as {thigh} and the swing shank as {shank}; both swing links \
             follow one convention"
        ));
    }
    Ok(thigh)
}

fn axis_name(a: Axis) -> &'static str {
    match a {
        Axis::PosX => "+x",
        Axis::PosY => "+y",
        Axis::NegX => "-x",
        Axis::NegY => "-y",
    }
}

fn sense_name(s: Sense) -> &'static str {
    match s {
        Sense::Ccw => "ccw",
        Sense::Cw => "cw",
    }
}

/// Checks that the actuators are the paper's U1..U5: joint i between the two bodies it joins
/// (ground–stance shank, stance shank–stance thigh, stance thigh–torso, torso–swing thigh,
/// swing thigh–swing shank), positive counter-clockwise on the second, one each.
fn actuators(spec: &RobotSpec, order: &[usize; 5]) -> Result<(), String> {
    let body = |b: Body| match b {
        Body::Ground => "the ground".to_owned(),
        Body::Link(i) => format!("{:?}", spec.links[i].name),
    };
    let joints: [[Body; 2]; 5] = [
        [Body::Ground, Body::Link(order[0])],
        [Body::Link(order[0]), Body::Link(order[1])],
        [Body::Link(order[1]), Body::Link(order[2])],
        [Body::Link(order[2]), Body::Link(order[3])],
        [Body::Link(order[3]), Body::Link(order[4])],
    ];
    let is = |a: &Actuator, j: &[Body; 2]| a.between == *j && a.positive == Sense::Ccw;
    for (i, j) in joints.iter().enumerate() {
        let count = spec.actuators.iter().filter(|a| is(a, j)).count();
        if count != 1 {
            return Err(format!(
                "the paper's joint {} needs one actuator between = [{}, {}], positive = \"ccw\"; \
                 the file has {count}",
                i + 1,
                body(j[0]),
                body(j[1])
            ));
        }
    }
    if let Some(a) = spec
        .actuators
        .iter()
        .find(|a| !joints.iter().any(|j| is(a, j)))
    {
        return Err(format!(
            "actuator {:?} between {} and {} is not one of the paper's joints",
            a.name,
            body(a.between[0]),
            body(a.between[1])
        ));
    }
    Ok(())
}

/// k = l − c: the distance of a swing link's centre of mass from its far joint, given its
/// distance `c` from the proximal one.
///
/// l − c is rounded, so a file that writes `com = "l5 - k5"` need not give back k5 bit for bit
/// (0.426 − (0.426 − 0.164) is 0.16399999999999998). Every double k whose fl(l − k) is c
/// describes the file's robot equally well (the model computes the centre of mass as
/// fl(l − k)); of those near fl(l − c) this takes the shortest decimal, the number a person
/// wrote: Table 1's 0.164.
fn farther_distance(l: f64, c: f64) -> f64 {
    let k = l - c;
    if !k.is_finite() {
        return k;
    }
    let step = |x: f64, d: i64| f64::from_bits((x.to_bits() as i64 + d) as u64);
    (-4..=4)
        .map(|d| if k > 0.0 { step(k, d) } else { k })
        .filter(|&x| {
            #[allow(
                clippy::float_cmp,
                reason = "the exact preimage of c is what is sought"
            )]
            let same = l - x == c;
            same
        })
        .min_by_key(|x| (format!("{x:?}").len(), (x - k).abs().to_bits()))
        .unwrap_or(k)
}
