//! The shipped robot files (`robots/`) describe the robots their comments say.
//!
//! Until the general model consumes them, each file is checked through a small, independent
//! reading of the format written here (the direction angle of each link, the positions of its
//! joints, centres of mass and points), against:
//! * the paper's five-link: today's closed-form geometry (`model::Robot`: joints, centres of
//!   mass, V, D_true) for both conventions, at random states;
//! * the compass gait: the hip and foot positions (Goswami's printed model is claims data,
//!   `derivations/goswami-1998`, judged by the ledger);
//! * RABBIT: the upright pose at q = 0, and every actuator working on its own coordinate alone.

#![allow(
    clippy::float_cmp,
    reason = "values that are decimal literals of the file or exact sums compare exactly"
)]

mod common;

use std::f64::consts::PI;
use std::path::PathBuf;

use model::spec::{Angle, Body, RobotSpec};
use model::{Convention, Params, Robot, Vector2};
use proptest::prelude::*;

fn robots_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../robots")
}

fn load(name: &str) -> RobotSpec {
    let path = robots_dir().join(name);
    model::robot_file::load(&path).unwrap_or_else(|e| panic!("{e}"))
}

/// φ of every link as an affine function of q: φ_i = c_i + Σ_j a_ij q_j (coefficients a, c).
fn angle_map(spec: &RobotSpec) -> (Vec<Vec<f64>>, Vec<f64>) {
    let n = spec.dof();
    let mut a = vec![vec![0.0; n]; n];
    let mut c = vec![0.0; n];
    for (i, link) in spec.links.iter().enumerate() {
        match &link.angle {
            Angle::Absolute { from, positive } => {
                c[i] = from.angle();
                a[i][i] = positive.sign();
            }
            Angle::Relative { positive, offset } => {
                if let Some(p) = link.parent {
                    a[i] = a[p].clone();
                    c[i] = c[p];
                }
                c[i] += offset.value;
                a[i][i] += positive.sign();
            }
        }
    }
    (a, c)
}

/// Link direction angles, proximal joints, and a function placing a point (link, at, across).
struct Pose {
    phi: Vec<f64>,
    start: Vec<Vector2>,
}

impl Pose {
    fn new(spec: &RobotSpec, q: &[f64]) -> Pose {
        let (a, c) = angle_map(spec);
        let phi: Vec<f64> = (0..spec.dof())
            .map(|i| c[i] + a[i].iter().zip(q).map(|(x, y)| x * y).sum::<f64>())
            .collect();
        let mut start = vec![Vector2::zeros(); spec.dof()];
        for (i, link) in spec.links.iter().enumerate() {
            if let Some(p) = link.parent {
                start[i] = start[p] + dir(phi[p]) * link.at.value;
            }
        }
        Pose { phi, start }
    }

    fn at(&self, link: usize, along: f64, across: f64) -> Vector2 {
        let e = dir(self.phi[link]);
        self.start[link] + e * along + Vector2::new(-e.y, e.x) * across
    }

    fn point(&self, spec: &RobotSpec, name: &str) -> Vector2 {
        let p = &spec.points[spec.point_index(name).expect("point exists")];
        self.at(p.link, p.at.value, p.across.value)
    }

    fn potential(&self, spec: &RobotSpec) -> f64 {
        let g = spec.gravity.value;
        let links: f64 = (spec.links.iter().enumerate())
            .map(|(i, l)| l.mass.value * g * self.at(i, l.com.value, l.com_across.value).y)
            .sum();
        let masses: f64 = (spec.point_masses.iter())
            .map(|m| m.mass.value * g * self.at(m.link, m.at.value, m.across.value).y)
            .sum();
        links + masses
    }
}

fn dir(phi: f64) -> Vector2 {
    Vector2::new(phi.cos(), phi.sin())
}

/// D of the file by virtual work: column k is σ (∂φ_second/∂q − ∂φ_first/∂q).
fn torque_map(spec: &RobotSpec) -> Vec<Vec<f64>> {
    let (a, _) = angle_map(spec);
    let grad = |b: Body| match b {
        Body::Ground => vec![0.0; spec.dof()],
        Body::Link(i) => a[i].clone(),
    };
    spec.actuators
        .iter()
        .map(|act| {
            let (first, second) = (grad(act.between[0]), grad(act.between[1]));
            (0..spec.dof())
                .map(|j| act.positive.sign() * (second[j] - first[j]))
                .collect()
        })
        .collect()
}

fn paper(convention: Convention) -> (RobotSpec, Robot) {
    let file = match convention {
        Convention::Printed => "arous-boubaker-2014.toml",
        Convention::Hanging => "arous-boubaker-2014-hanging.toml",
    };
    (
        load(file),
        Robot::new(Params::default(), convention).expect("Table 1"),
    )
}

#[test]
fn the_paper_files_hold_table_1() {
    for convention in Convention::ALL {
        let (spec, robot) = paper(convention);
        let p = robot.params();
        assert_eq!(spec.coordinates(), ["th1", "th2", "th3", "th4", "th5"]);
        assert_eq!(spec.gravity.value, p.gravity);
        for (i, link) in spec.links.iter().enumerate() {
            // The same decimal literals, so the same f64: exact equality.
            assert_eq!(link.mass.value, p.mass[i]);
            assert_eq!(link.length.value, p.length[i]);
            assert_eq!(link.inertia.value, p.inertia[i]);
            // l4 − k4 is one subtraction of the two literals, as Geometry computes it.
            assert_eq!(link.com.value, robot.geometry().rho[i], "link {i}");
        }
        assert_eq!(
            spec.links.iter().map(|l| l.parent).collect::<Vec<_>>(),
            model::geometry::GEOMETRIC_PARENT
        );
        let joint_parent: Vec<Option<usize>> = (spec.actuators.iter())
            .map(|a| match a.between[0] {
                Body::Ground => None,
                Body::Link(i) => Some(i),
            })
            .collect();
        assert_eq!(joint_parent, model::geometry::JOINT_PARENT);
        // D is a constant matrix of 0, ±1: exact.
        let d = torque_map(&spec);
        let d_true = robot.torque_map();
        for (k, column) in d.iter().enumerate() {
            for (j, &v) in column.iter().enumerate() {
                assert_eq!(v, d_true[(j, k)], "{convention}: D[{j}][{k}]");
            }
        }
    }
}

proptest! {
    #![proptest_config(common::config(256, "robot_files"))]

    /// Joints, centres of mass and V from the files equal today's closed-form geometry. Both
    /// sides compute the same sums of l cos θ terms in a different order; at |θ| ≤ 10 and
    /// lengths under 2 m the rounding is a few ulp of 2 m, so 1e-14 m (V: 1e-12 J of ~600 J).
    #[test]
    fn the_paper_files_reproduce_todays_geometry(q in common::angles(), hanging in any::<bool>()) {
        let convention = if hanging { Convention::Hanging } else { Convention::Printed };
        let (spec, robot) = paper(convention);
        let pose = Pose::new(&spec, q.as_slice());
        let j = robot.joints(&q);
        for (name, expected) in [
            ("stance knee", j.knee), ("hip", j.hip), ("torso tip", j.torso_tip),
            ("swing knee", j.swing_knee), ("swing ankle", j.swing_ankle),
        ] {
            let got = pose.point(&spec, name);
            prop_assert!((got - expected).amax() < 1e-14, "{name}: {got} vs {expected}");
        }
        for (i, c) in robot.centres_of_mass(&q).iter().enumerate() {
            let l = &spec.links[i];
            let got = pose.at(i, l.com.value, l.com_across.value);
            prop_assert!((got - c).amax() < 1e-14, "com {i}");
        }
        let dv = pose.potential(&spec) - robot.potential_energy(&q);
        prop_assert!(dv.abs() < 1e-12, "V differs by {dv:e}");
    }

    /// The compass gait's hip and swing foot sit where its comment says (Goswami's printed
    /// model itself is claims data, `derivations/goswami-1998`, judged by the ledger).
    #[test]
    fn the_compass_gait_file_places_its_hip_and_foot(ths in -1.5f64..1.5, thns in -1.5f64..1.5) {
        let spec = load("compass-gait.toml");
        let l = 1.0;
        // Hip and foot: l (−sin θs, cos θs) and hip + l (sin θns, −cos θns), to rounding.
        let pose = Pose::new(&spec, &[ths, thns]);
        let hip = Vector2::new(-l * ths.sin(), l * ths.cos());
        let foot = hip + Vector2::new(l * thns.sin(), -l * thns.cos());
        prop_assert!((pose.point(&spec, "hip") - hip).amax() < 1e-15);
        prop_assert!((pose.point(&spec, "swing foot") - foot).amax() < 1e-15);
    }

    /// Each RABBIT actuator works on its own relative coordinate alone: σ(φ_second − φ_first)
    /// minus that coordinate is a constant (0, or π at the swing hip) at every state.
    #[test]
    fn rabbit_actuators_drive_their_own_joint_angle(q in common::vec5(3.0)) {
        let spec = load("rabbit.toml");
        let pose = Pose::new(&spec, q.as_slice());
        let phi = |b: Body| match b { Body::Ground => 0.0, Body::Link(i) => pose.phi[i] };
        for (act, (coordinate, constant)) in spec.actuators.iter().zip([
            ("qk1", 0.0), ("qh1", 0.0), ("qh2", PI), ("qk2", 0.0),
        ]) {
            let k = spec.coordinates().iter().position(|c| *c == coordinate).expect("coordinate");
            let rel = act.positive.sign() * (phi(act.between[1]) - phi(act.between[0]));
            // Sums of at most five angles |q| ≤ 3 plus π: rounding ~1e-15.
            prop_assert!((rel - q[k] - constant).abs() < 1e-14, "{}: {rel} vs {}", act.name, q[k]);
        }
    }
}

#[test]
fn the_compass_gait_file_has_goswamis_data() {
    let spec = load("compass-gait.toml");
    assert_eq!(spec.coordinates(), ["ths", "thns"]);
    let value = |name: &str| {
        let p = spec
            .parameters
            .iter()
            .find(|p| p.name == name)
            .expect("parameter");
        p.quantity.value
    };
    // Decimal literals and one exact sum: exact.
    assert_eq!(
        [value("m"), value("mH"), value("a"), value("b"), value("l")],
        [5.0, 10.0, 0.5, 0.5, 1.0]
    );
    assert_eq!(spec.gravity.value, 9.8);
    assert_eq!(spec.point_masses[0].mass.value, 10.0);
    let walking = spec.walking.as_ref().expect("[walking]");
    // 3 * PI / 180: two roundings, in an order exmex chooses, so within 2 ulp of 0.052.
    assert!((walking.slope.value - 3.0 * PI / 180.0).abs() <= 2.0 * f64::EPSILON * 0.06);
    assert_eq!(walking.slope.expr, "3 * PI / 180");
    assert_eq!(spec.points[walking.swing_point].name, "swing foot");
}

#[test]
fn rabbit_stands_upright_at_zero_with_chevallereaus_data() {
    let spec = load("rabbit.toml");
    assert_eq!(spec.coordinates(), ["qa", "qk1", "qh1", "qh2", "qk2"]);
    let pose = Pose::new(&spec, &[0.0; 5]);
    // cos(π/2) = 6e-17 and sin(−π/2 + π) rounding: positions to 1e-15 m.
    let close = |name: &str, x: f64, y: f64| {
        let p = pose.point(&spec, name);
        assert!((p - Vector2::new(x, y)).amax() < 1e-15, "{name}: {p}");
    };
    close("hip", 0.0, 0.8);
    close("torso tip", 0.0, 0.8 + 0.63);
    close("swing knee", 0.0, 0.4);
    close("swing foot", 0.0, 0.0);
    let mass: f64 = spec.links.iter().map(|l| l.mass.value).sum();
    // 12 + 2 × 6.8 + 2 × 3.2 = 32 kg, sums of decimals: 1e-12.
    assert!((mass - 32.0).abs() < 1e-12);
    // The stance tibia's centre of mass is 0.24 m from the knee, 0.16 m above the foot.
    assert!((pose.at(0, spec.links[0].com.value, 0.0).y - 0.16).abs() < 1e-15);
    // Four actuators, none at the stance ankle: D's first row is zero.
    let d = torque_map(&spec);
    assert_eq!(d.len(), 4);
    assert!(d.iter().all(|column| column[0] == 0.0));
}

#[test]
fn every_shipped_file_loads() {
    let mut names: Vec<_> = std::fs::read_dir(robots_dir())
        .expect("robots/")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    names.sort();
    assert_eq!(names.len(), 4, "{names:?}");
    for path in names {
        let spec = model::robot_file::load(&path).unwrap_or_else(|e| panic!("{e}"));
        assert!(spec.dof() >= 2, "{}", path.display());
    }
}

/// The example in robots/README.md is the shipped compass gait, less its `hip` point.
#[test]
fn the_readme_example_is_the_shipped_compass_gait() {
    let readme = std::fs::read_to_string(robots_dir().join("README.md")).expect("README");
    let start = readme.find("```toml\n").expect("a toml block") + "```toml\n".len();
    let len = readme[start..].find("```").expect("closed");
    let example = model::robot_file::parse_str(&readme[start..start + len])
        .unwrap_or_else(|e| panic!("the README example: {e}"));
    let mut shipped = load("compass-gait.toml");
    shipped.points.retain(|p| p.name != "hip");
    let swing_point = shipped.point_index("swing foot").expect("swing foot");
    if let Some(w) = shipped.walking.as_mut() {
        w.swing_point = swing_point;
    }
    assert_eq!(example, shipped);
}
