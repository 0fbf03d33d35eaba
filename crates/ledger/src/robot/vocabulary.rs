//! The vocabulary of a robot file's claims: a [`Registry`] built from the file's own
//! symbols, and what each derived quantity is.
//!
//! Inputs (set by each sampled point): every parameter of the file by its name, `pi`, the
//! coordinates (family `q`, entries the file's coordinate names in file order), their
//! velocities `d<coordinate>` (family `dq`) and accelerations `dd<coordinate>` (family
//! `ddq`).
//!
//! Derived (bound to the truth of the model), indices 1-based in file order:
//!
//! | family | entries | quantity |
//! |---|---|---|
//! | `M` | `M<i><j>` | the inertia matrix M(q) |
//! | `C` | `C<i><j>` | the Coriolis matrix from the Christoffel symbols of M (H = C q̇) |
//! | `H` | `H<i>` | H(q, q̇) = C q̇ |
//! | `G` | `G<i>` | G(q) = ∂V/∂q |
//! | `dG_dq` | `dG<i>_d<coordinate>` | ∂G_i/∂q_j |
//! | `D` | `D<i><j>` | the torque map (Q = D u; only with actuators; j the actuator) |
//! | `T`, `V` | (scalars) | kinetic and potential energy |
//! | `<point>` | `<point>_x`, `<point>_y` | each named point (name made an identifier: `swing foot` → `swing_foot`) |
//! | `J_<point>` | `d<point>_x_d<coordinate>`, `d<point>_y_d<coordinate>` | its Jacobian, 2 × n |
//! | `q_plus`, `dq_plus` | `q_plus<i>`, `dq_plus<i>` | with `[walking]`: the state just after heel strike at (q, q̇), roles swapped (impact map, then the file's `swap`) |
//!
//! Indices are single digits: a robot with more than 9 coordinates (or actuators) is refused
//! for claims ([`VocabularyError::TooLarge`]), since `M1011` would be ambiguous. A name that
//! two of these roles would share (a parameter called `M11`, a point called `q`) is refused
//! too.

use std::collections::HashMap;

use model::spec::RobotSpec;

use crate::registry::{Kind, Registry};

/// Why a robot file's vocabulary cannot be built.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum VocabularyError {
    /// More than 9 coordinates or actuators: entry names such as `M<i><j>` would be ambiguous.
    #[error(
        "robot `{robot}` has {count} {what}; claims files support at most 9 (entry names such as M<i><j> take one digit per index)"
    )]
    TooLarge {
        /// The robot's name.
        robot: String,
        /// How many.
        count: usize,
        /// "coordinates" or "actuators".
        what: &'static str,
    },
    /// Two roles would share a name.
    #[error("robot `{robot}`: the symbol `{name}` would be both {first} and {second}")]
    Clash {
        /// The robot's name.
        robot: String,
        /// The shared name.
        name: String,
        /// Its first role.
        first: String,
        /// Its second role.
        second: String,
    },
    /// A point's name does not make an identifier.
    #[error(
        "robot `{robot}`: point `{point}` does not make a symbol (it must start with a letter)"
    )]
    PointName {
        /// The robot's name.
        robot: String,
        /// The point's name.
        point: String,
    },
}

/// What a quantity of a robot vocabulary is (indices 0-based).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Quantity {
    /// A parameter, by index into the spec's parameters.
    Parameter(usize),
    /// π.
    Pi,
    /// Coordinate i.
    Coordinate(usize),
    /// Velocity i.
    Velocity(usize),
    /// Acceleration i.
    Acceleration(usize),
    /// M_ij.
    Mass(usize, usize),
    /// C_ij.
    Coriolis(usize, usize),
    /// H_i.
    Bias(usize),
    /// G_i.
    Gravity(usize),
    /// ∂G_i/∂q_j.
    GravityJacobian(usize, usize),
    /// D_ij (j the actuator).
    Torque(usize, usize),
    /// T.
    Kinetic,
    /// V.
    Potential,
    /// Point p, coordinate r (0 = x, 1 = y).
    Point(usize, usize),
    /// ∂(point p coordinate r)/∂q_c.
    Jacobian(usize, usize, usize),
    /// The coordinates after heel strike and the swap, entry i.
    QPlus(usize),
    /// The velocities after heel strike and the swap, entry i.
    DqPlus(usize),
}

/// A robot file's registry and the meaning of each of its quantities.
#[derive(Clone, Debug)]
pub struct Vocabulary {
    /// The registry claims are read against.
    pub registry: Registry,
    /// What quantity k of the registry is.
    pub quantities: Vec<Quantity>,
}

/// A point's name as a symbol: every character that is not a letter, a digit or `_` becomes
/// `_` (`swing foot` → `swing_foot`); `None` unless it starts with a letter.
pub fn point_symbol(name: &str) -> Option<String> {
    let s: String = name
        .trim()
        .chars()
        .map(|c| if c.is_ascii_alphanumeric() { c } else { '_' })
        .collect();
    s.starts_with(|c: char| c.is_ascii_alphabetic())
        .then_some(s)
}

struct Builder {
    robot: String,
    registry: Registry,
    quantities: Vec<Quantity>,
    roles: HashMap<String, String>,
}

impl Builder {
    fn claim(&mut self, name: &str, role: &str) -> Result<(), VocabularyError> {
        if let Some(first) = self.roles.get(name) {
            return Err(VocabularyError::Clash {
                robot: self.robot.clone(),
                name: name.to_string(),
                first: first.clone(),
                second: role.to_string(),
            });
        }
        self.roles.insert(name.to_string(), role.to_string());
        Ok(())
    }

    fn add(
        &mut self,
        family: &str,
        shape: (usize, usize),
        members: Vec<(String, Quantity)>,
        kind: Kind,
        role: &str,
    ) -> Result<(), VocabularyError> {
        let single = shape == (1, 1) && members.len() == 1 && members[0].0 == family;
        if !single {
            self.claim(family, &format!("the family of {role}"))?;
        }
        for (name, _) in &members {
            self.claim(name, role)?;
        }
        let (names, qs): (Vec<String>, Vec<Quantity>) = members.into_iter().unzip();
        self.registry.add(family, shape.0, shape.1, names, kind);
        self.quantities.extend(qs);
        Ok(())
    }
}

/// The vocabulary of `spec` (see the module docs).
pub fn build(spec: &RobotSpec) -> Result<Vocabulary, VocabularyError> {
    use Kind::{Derived, Input};
    let n = spec.dof();
    let na = spec.actuators.len();
    for (count, what) in [(n, "coordinates"), (na, "actuators")] {
        if count > 9 {
            return Err(VocabularyError::TooLarge {
                robot: spec.name.clone(),
                count,
                what,
            });
        }
    }
    let mut b = Builder {
        robot: spec.name.clone(),
        registry: Registry::empty(),
        quantities: Vec::new(),
        roles: HashMap::new(),
    };
    let coords = spec.coordinates();
    let vec_of = |f: &dyn Fn(usize) -> (String, Quantity)| (0..n).map(f).collect::<Vec<_>>();
    let mat_of = |cols: usize, f: &dyn Fn(usize, usize) -> (String, Quantity)| {
        (0..n)
            .flat_map(|i| (0..cols).map(move |j| (i, j)))
            .map(|(i, j)| f(i, j))
            .collect::<Vec<_>>()
    };
    // Inputs.
    for (k, p) in spec.parameters.iter().enumerate() {
        b.add(
            &p.name,
            (1, 1),
            vec![(p.name.clone(), Quantity::Parameter(k))],
            Input,
            "a parameter",
        )?;
    }
    b.add("pi", (1, 1), vec![("pi".into(), Quantity::Pi)], Input, "π")?;
    b.add(
        "q",
        (n, 1),
        vec_of(&|i| (coords[i].to_string(), Quantity::Coordinate(i))),
        Input,
        "a coordinate",
    )?;
    b.add(
        "dq",
        (n, 1),
        vec_of(&|i| (format!("d{}", coords[i]), Quantity::Velocity(i))),
        Input,
        "a velocity",
    )?;
    b.add(
        "ddq",
        (n, 1),
        vec_of(&|i| (format!("dd{}", coords[i]), Quantity::Acceleration(i))),
        Input,
        "an acceleration",
    )?;
    // Derived: the model.
    let ij = |p: &str, i: usize, j: usize| format!("{p}{}{}", i + 1, j + 1);
    b.add(
        "M",
        (n, n),
        mat_of(n, &|i, j| (ij("M", i, j), Quantity::Mass(i, j))),
        Derived,
        "an entry of M",
    )?;
    b.add(
        "C",
        (n, n),
        mat_of(n, &|i, j| (ij("C", i, j), Quantity::Coriolis(i, j))),
        Derived,
        "an entry of C",
    )?;
    b.add(
        "H",
        (n, 1),
        vec_of(&|i| (format!("H{}", i + 1), Quantity::Bias(i))),
        Derived,
        "an entry of H",
    )?;
    b.add(
        "G",
        (n, 1),
        vec_of(&|i| (format!("G{}", i + 1), Quantity::Gravity(i))),
        Derived,
        "an entry of G",
    )?;
    b.add(
        "dG_dq",
        (n, n),
        mat_of(n, &|i, j| {
            (
                format!("dG{}_d{}", i + 1, coords[j]),
                Quantity::GravityJacobian(i, j),
            )
        }),
        Derived,
        "an entry of ∂G/∂q",
    )?;
    if na > 0 {
        b.add(
            "D",
            (n, na),
            mat_of(na, &|i, j| (ij("D", i, j), Quantity::Torque(i, j))),
            Derived,
            "an entry of D",
        )?;
    }
    b.add(
        "T",
        (1, 1),
        vec![("T".into(), Quantity::Kinetic)],
        Derived,
        "T",
    )?;
    b.add(
        "V",
        (1, 1),
        vec![("V".into(), Quantity::Potential)],
        Derived,
        "V",
    )?;
    for (p, point) in spec.points.iter().enumerate() {
        let s = point_symbol(&point.name).ok_or_else(|| VocabularyError::PointName {
            robot: spec.name.clone(),
            point: point.name.clone(),
        })?;
        let role = format!("a coordinate of point `{}`", point.name);
        b.add(
            &s,
            (2, 1),
            vec![
                (format!("{s}_x"), Quantity::Point(p, 0)),
                (format!("{s}_y"), Quantity::Point(p, 1)),
            ],
            Derived,
            &role,
        )?;
        let jac: Vec<(String, Quantity)> = (0..2)
            .flat_map(|r| (0..n).map(move |c| (r, c)))
            .map(|(r, c)| {
                let axis = ["x", "y"][r];
                (
                    format!("d{s}_{axis}_d{}", coords[c]),
                    Quantity::Jacobian(p, r, c),
                )
            })
            .collect();
        b.add(
            &format!("J_{s}"),
            (2, n),
            jac,
            Derived,
            &format!("an entry of the Jacobian of point `{}`", point.name),
        )?;
    }
    if spec.walking.is_some() {
        b.add(
            "q_plus",
            (n, 1),
            vec_of(&|i| (format!("q_plus{}", i + 1), Quantity::QPlus(i))),
            Derived,
            "a coordinate after heel strike",
        )?;
        b.add(
            "dq_plus",
            (n, 1),
            vec_of(&|i| (format!("dq_plus{}", i + 1), Quantity::DqPlus(i))),
            Derived,
            "a velocity after heel strike",
        )?;
    }
    b.registry.set_state("q", "dq", "dG_dq");
    Ok(Vocabulary {
        registry: b.registry,
        quantities: b.quantities,
    })
}
