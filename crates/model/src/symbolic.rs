//! The model of any [`RobotSpec`], derived exactly in the robot file's own symbols.
//!
//! [`derive()`] builds, in the `symbolic` crate's normal form (polynomials in the parameters and
//! velocities with exact rational coefficients, times sines and cosines of integer
//! combinations of the coordinates):
//!
//! * the centre-of-mass and point positions from the tree (link directions
//!   e = (cos φ, sin φ), φ linear in the coordinates; proximal joints from `at`), their
//!   Jacobians by differentiation;
//! * T = ½ Σ (m |v|² + I φ̇²) over links and ½ Σ m |v|² over point masses, V = g Σ m y;
//! * M = ∂²T/∂q̇², C by the Christoffel symbols of M, H = C q̇, G = ∂V/∂q, ∂G/∂q;
//! * D, one column per actuator: σ (∂φ_second/∂q − ∂φ_first/∂q) (virtual work).
//!
//! Nothing is re-typed from the numeric code: every entry is a derivative of T, V or a
//! position. Velocities are the symbols `d<coordinate>` (`dth1`). Parameters stay symbols
//! (a derived parameter such as `l = "a + b"` stays `l`; [`SymbolicModel::expand`]
//! substitutes the definitions). Numbers written in the file become exact rationals
//! (`3.255` = 651/200); an expression outside the exact class (`sqrt`, a division by a
//! parameter, an offset that is not a multiple of π/2) is an error that names its key.

use symbolic::{Expr, Symbol};

use crate::spec::{Angle, Axis, Body, RobotSpec, Sense};

/// Why a robot could not be derived symbolically.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum SymbolicModelError {
    /// The expression of a key is not in the exact class or does not parse.
    #[error("{key}: {source}")]
    Expression {
        /// The robot-file key, e.g. `link[2].length`, `parameters.l`.
        key: String,
        /// What the symbolic engine said.
        source: symbolic::Error,
    },
}

/// A named point's position and Jacobian.
#[derive(Clone, Debug, PartialEq)]
pub struct SymbolicPoint {
    /// Its name in the robot file.
    pub name: String,
    /// [x, y].
    pub position: [Expr; 2],
    /// ∂[x, y]/∂q: two rows of n entries.
    pub jacobian: [Vec<Expr>; 2],
}

/// The model of a robot, every entry an exact expression in the file's symbols.
#[derive(Clone, Debug, PartialEq)]
pub struct SymbolicModel {
    /// The coordinate symbols, in file order.
    pub coordinates: Vec<Symbol>,
    /// The velocity symbols `d<coordinate>`, in the same order.
    pub velocities: Vec<Symbol>,
    /// Each parameter with its defining expression (a number for a plain value).
    pub parameters: Vec<(Symbol, Expr)>,
    /// The world direction angle φ of each link (linear in the coordinates).
    pub link_angles: Vec<Expr>,
    /// The centre of mass of each link.
    pub centres_of_mass: Vec<[Expr; 2]>,
    /// Named points, in file order.
    pub points: Vec<SymbolicPoint>,
    /// Kinetic energy T(q, q̇).
    pub kinetic: Expr,
    /// Potential energy V(q).
    pub potential: Expr,
    /// M(q) = ∂²T/∂q̇², n × n rows.
    pub mass_matrix: Vec<Vec<Expr>>,
    /// C(q, q̇) from the Christoffel symbols of M, n × n rows.
    pub coriolis_matrix: Vec<Vec<Expr>>,
    /// H(q, q̇) = C q̇.
    pub coriolis: Vec<Expr>,
    /// G(q) = ∂V/∂q.
    pub gravity: Vec<Expr>,
    /// ∂G/∂q, n × n rows (row i: ∂G_i/∂q_j).
    pub gravity_jacobian: Vec<Vec<Expr>>,
    /// D, n × actuators rows (Q = D U).
    pub torque_map: Vec<Vec<Expr>>,
}

fn parse(key: &str, text: &str) -> Result<Expr, SymbolicModelError> {
    symbolic::parse(text).map_err(|source| SymbolicModelError::Expression {
        key: key.to_string(),
        source,
    })
}

fn exact(key: &str, r: Result<Expr, symbolic::Error>) -> Result<Expr, SymbolicModelError> {
    r.map_err(|source| SymbolicModelError::Expression {
        key: key.to_string(),
        source,
    })
}

/// The axis angle as a multiple of π.
fn axis_angle(axis: Axis) -> Expr {
    let half_turns = match axis {
        Axis::PosX => symbolic::rat(0),
        Axis::PosY => symbolic::ratio(1, 2),
        Axis::NegX => symbolic::rat(1),
        Axis::NegY => symbolic::ratio(-1, 2),
    };
    Expr::pi().scale(&half_turns)
}

fn sign(sense: Sense) -> Expr {
    match sense {
        Sense::Ccw => Expr::int(1),
        Sense::Cw => Expr::int(-1),
    }
}

/// Σ_j ∂f/∂q_j q̇_j.
fn time_derivative(f: &Expr, q: &[Symbol], dq: &[Symbol]) -> Expr {
    q.iter().zip(dq).fold(Expr::zero(), |acc, (qj, dqj)| {
        &acc + &(&f.derivative(qj) * &Expr::symbol(dqj.clone()))
    })
}

/// Derives the model of `spec` (see the module docs).
pub fn derive(spec: &RobotSpec) -> Result<SymbolicModel, SymbolicModelError> {
    let n = spec.dof();
    let coordinates: Vec<Symbol> = spec
        .links
        .iter()
        .map(|l| Symbol::new(&l.coordinate))
        .collect();
    let velocities: Vec<Symbol> = spec
        .links
        .iter()
        .map(|l| Symbol::new(&format!("d{}", l.coordinate)))
        .collect();
    let parameters = spec
        .parameters
        .iter()
        .map(|p| {
            Ok((
                Symbol::new(&p.name),
                parse(&format!("parameters.{}", p.name), &p.quantity.expr)?,
            ))
        })
        .collect::<Result<Vec<_>, SymbolicModelError>>()?;

    // Directions and proximal joints, parents first.
    let mut angles: Vec<Expr> = Vec::with_capacity(n);
    let mut dirs: Vec<[Expr; 2]> = Vec::with_capacity(n);
    let mut starts: Vec<[Expr; 2]> = Vec::with_capacity(n);
    for (i, link) in spec.links.iter().enumerate() {
        let key = |field: &str| format!("link[{i}].{field}");
        let qi = Expr::symbol(coordinates[i].clone());
        let phi = match &link.angle {
            Angle::Absolute { from, positive } => &axis_angle(*from) + &(&sign(*positive) * &qi),
            Angle::Relative { positive, offset } => {
                let base = link.parent.map_or(Expr::zero(), |p| angles[p].clone());
                let offset = parse(&key("angle.offset"), &offset.expr)?;
                &(&base + &(&sign(*positive) * &qi)) + &offset
            }
        };
        let dir = [
            exact(&key("angle"), Expr::cos_of(&phi))?,
            exact(&key("angle"), Expr::sin_of(&phi))?,
        ];
        let start = match link.parent {
            None => [Expr::zero(), Expr::zero()],
            Some(p) => {
                let at = parse(&key("at"), &link.at.expr)?;
                [
                    &starts[p][0] + &(&at * &dirs[p][0]),
                    &starts[p][1] + &(&at * &dirs[p][1]),
                ]
            }
        };
        angles.push(phi);
        dirs.push(dir);
        starts.push(start);
    }
    // A point `along` the link and `across` it (to the left of its direction).
    let on_link = |i: usize, along: &Expr, across: &Expr| -> [Expr; 2] {
        let [c, s] = &dirs[i];
        [
            &(&starts[i][0] + &(along * c)) - &(across * s),
            &(&starts[i][1] + &(along * s)) + &(across * c),
        ]
    };

    let gravity = parse("gravity", &spec.gravity.expr)?;
    let mut kinetic = Expr::zero();
    let mut potential = Expr::zero();
    let half = Expr::constant(symbolic::ratio(1, 2));
    let mut centres_of_mass = Vec::with_capacity(n);
    let add_mass = |mass: &Expr, p: &[Expr; 2], kinetic: &mut Expr, potential: &mut Expr| {
        let vx = time_derivative(&p[0], &coordinates, &velocities);
        let vy = time_derivative(&p[1], &coordinates, &velocities);
        let v2 = &(&vx * &vx) + &(&vy * &vy);
        *kinetic = &*kinetic + &(&(&half * mass) * &v2);
        *potential = &*potential + &(&(&gravity * mass) * &p[1]);
    };
    for (i, link) in spec.links.iter().enumerate() {
        let key = |field: &str| format!("link[{i}].{field}");
        let com = parse(&key("com"), &link.com.expr)?;
        let across = parse(&key("com_across"), &link.com_across.expr)?;
        let mass = parse(&key("mass"), &link.mass.expr)?;
        let inertia = parse(&key("inertia"), &link.inertia.expr)?;
        let c = on_link(i, &com, &across);
        add_mass(&mass, &c, &mut kinetic, &mut potential);
        let omega = time_derivative(&angles[i], &coordinates, &velocities);
        kinetic = &kinetic + &(&(&half * &inertia) * &(&omega * &omega));
        centres_of_mass.push(c);
    }
    for (i, pm) in spec.point_masses.iter().enumerate() {
        let key = |field: &str| format!("point_mass[{i}].{field}");
        let at = parse(&key("at"), &pm.at.expr)?;
        let across = parse(&key("across"), &pm.across.expr)?;
        let mass = parse(&key("mass"), &pm.mass.expr)?;
        let p = on_link(pm.link, &at, &across);
        add_mass(&mass, &p, &mut kinetic, &mut potential);
    }
    let points = spec
        .points
        .iter()
        .enumerate()
        .map(|(i, pt)| {
            let key = |field: &str| format!("point[{i}].{field}");
            let at = parse(&key("at"), &pt.at.expr)?;
            let across = parse(&key("across"), &pt.across.expr)?;
            let position = on_link(pt.link, &at, &across);
            let jacobian = [0, 1].map(|r| {
                coordinates
                    .iter()
                    .map(|qj| position[r].derivative(qj))
                    .collect()
            });
            Ok(SymbolicPoint {
                name: pt.name.clone(),
                position,
                jacobian,
            })
        })
        .collect::<Result<Vec<_>, SymbolicModelError>>()?;

    // M = ∂²T/∂q̇²: T is a quadratic form in q̇, so M_jk = ∂/∂q̇_k (∂T/∂q̇_j).
    let dt_ddq: Vec<Expr> = velocities.iter().map(|v| kinetic.derivative(v)).collect();
    let mass_matrix: Vec<Vec<Expr>> = dt_ddq
        .iter()
        .map(|row| velocities.iter().map(|v| row.derivative(v)).collect())
        .collect();
    // C_ij = Σ_k Γ_ijk q̇_k, Γ_ijk = ½ (∂M_ij/∂q_k + ∂M_ik/∂q_j − ∂M_jk/∂q_i).
    let dm: Vec<Vec<Vec<Expr>>> = mass_matrix
        .iter()
        .map(|row| {
            row.iter()
                .map(|mij| coordinates.iter().map(|qk| mij.derivative(qk)).collect())
                .collect()
        })
        .collect();
    let coriolis_matrix: Vec<Vec<Expr>> = (0..n)
        .map(|i| {
            (0..n)
                .map(|j| {
                    let mut c = Expr::zero();
                    for k in 0..n {
                        let gamma = &(&dm[i][j][k] + &dm[i][k][j]) - &dm[j][k][i];
                        if !gamma.is_zero() {
                            c = &c + &(&gamma * &Expr::symbol(velocities[k].clone()));
                        }
                    }
                    &half * &c
                })
                .collect()
        })
        .collect();
    let coriolis: Vec<Expr> = coriolis_matrix
        .iter()
        .map(|row| {
            row.iter()
                .zip(&velocities)
                .fold(Expr::zero(), |acc, (cij, v)| {
                    &acc + &(cij * &Expr::symbol(v.clone()))
                })
        })
        .collect();
    let gravity_vector: Vec<Expr> = coordinates
        .iter()
        .map(|q| potential.derivative(q))
        .collect();
    let gravity_jacobian = gravity_vector
        .iter()
        .map(|g| coordinates.iter().map(|q| g.derivative(q)).collect())
        .collect();

    let body_angle = |b: Body| match b {
        Body::Ground => Expr::zero(),
        Body::Link(i) => angles[i].clone(),
    };
    let torque_map = (0..n)
        .map(|j| {
            spec.actuators
                .iter()
                .map(|a| {
                    let relative = &body_angle(a.between[1]) - &body_angle(a.between[0]);
                    &sign(a.positive) * &relative.derivative(&coordinates[j])
                })
                .collect()
        })
        .collect();

    Ok(SymbolicModel {
        coordinates,
        velocities,
        parameters,
        link_angles: angles,
        centres_of_mass,
        points,
        kinetic,
        potential,
        mass_matrix,
        coriolis_matrix,
        coriolis,
        gravity: gravity_vector,
        gravity_jacobian,
        torque_map,
    })
}

impl SymbolicModel {
    /// The named point `name` (`"swing ankle"`), if the robot has one.
    pub fn point(&self, name: &str) -> Option<&SymbolicPoint> {
        self.points.iter().find(|p| p.name == name)
    }

    /// `e` with every parameter defined by an expression of other parameters replaced by that
    /// expression, recursively (`l` → `a + b`), so that equality with an expression written
    /// in the base parameters is decided exactly. Parameters with plain numbers stay symbols.
    pub fn expand(&self, e: &Expr) -> Result<Expr, symbolic::Error> {
        let mut out = e.clone();
        for (s, def) in self.parameters.iter().rev() {
            if def.as_constant().is_none() && out.symbols().contains(s) {
                out = out.substitute(s, &self.expand(def)?)?;
            }
        }
        Ok(out)
    }

    /// The symbol table for evaluation: every parameter's value as written in `spec`.
    pub fn parameter_values(spec: &RobotSpec) -> Vec<(Symbol, f64)> {
        spec.parameters
            .iter()
            .map(|p| (Symbol::new(&p.name), p.quantity.value))
            .collect()
    }
}
