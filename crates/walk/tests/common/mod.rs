//! Test fixtures: a small independent model of point masses on a chain of absolutely
//! measured links, written out here from the geometry, and the compass gait built on it.
#![allow(dead_code, reason = "each test target uses part of the fixtures")]

use model::spec::{Angle, Axis, Link, Point, PointMass, Quantity, RobotSpec, Sense, Walking};
use nalgebra::{DMatrix, Matrix2};
use walk::{Dynamics, Extended};

/// A point fixed in the chain: p = Σ r_k e(φ_k) over the listed (link, r) pairs,
/// e(φ) = (cos φ, sin φ), φ_k = base_k + q_k.
#[derive(Clone, Debug)]
pub struct ChainPoint(pub Vec<(usize, f64)>);

/// Point masses on links with absolute angles φ_k = base_k + q_k (no rotational inertia).
#[derive(Clone, Debug)]
pub struct PointMassChain {
    pub base: Vec<f64>,
    pub masses: Vec<(f64, ChainPoint)>,
    pub swing: ChainPoint,
    pub gravity: f64,
}

#[derive(Debug, thiserror::Error)]
#[error("singular mass matrix")]
pub struct Singular;

impl PointMassChain {
    fn phi(&self, q: &[f64]) -> Vec<f64> {
        self.base.iter().zip(q).map(|(b, q)| b + q).collect()
    }
    fn position(&self, p: &ChainPoint, q: &[f64]) -> [f64; 2] {
        let phi = self.phi(q);
        p.0.iter().fold([0.0, 0.0], |acc, &(k, r)| {
            [acc[0] + r * phi[k].cos(), acc[1] + r * phi[k].sin()]
        })
    }
    /// ∂p/∂q, 2 × n.
    fn jacobian(&self, p: &ChainPoint, q: &[f64]) -> DMatrix<f64> {
        let phi = self.phi(q);
        let mut j = DMatrix::zeros(2, q.len());
        for &(k, r) in &p.0 {
            j[(0, k)] += -r * phi[k].sin();
            j[(1, k)] += r * phi[k].cos();
        }
        j
    }
    /// J̇ q̇ = −Σ r φ̇² e(φ).
    fn bias(&self, p: &ChainPoint, q: &[f64], dq: &[f64]) -> [f64; 2] {
        let phi = self.phi(q);
        p.0.iter().fold([0.0, 0.0], |acc, &(k, r)| {
            let w2 = dq[k] * dq[k];
            [
                acc[0] - r * w2 * phi[k].cos(),
                acc[1] - r * w2 * phi[k].sin(),
            ]
        })
    }
    fn velocity(&self, p: &ChainPoint, q: &[f64], dq: &[f64]) -> [f64; 2] {
        let v = self.jacobian(p, q) * nalgebra::DVector::from_column_slice(dq);
        [v[0], v[1]]
    }
    pub fn mass_matrix(&self, q: &[f64]) -> DMatrix<f64> {
        let n = q.len();
        let mut m = DMatrix::zeros(n, n);
        for (mass, p) in &self.masses {
            let j = self.jacobian(p, q);
            m += *mass * j.transpose() * j;
        }
        m
    }
}

impl Dynamics for PointMassChain {
    type Error = Singular;
    type State = Vec<f64>;
    fn dof(&self) -> usize {
        self.base.len()
    }
    fn to_state(&self, x: &[f64]) -> Vec<f64> {
        x.to_vec()
    }
    fn passive_acceleration(&self, q: &[f64], dq: &[f64], ddq: &mut [f64]) -> Result<(), Singular> {
        let n = q.len();
        let mut rhs = nalgebra::DVector::zeros(n);
        for (mass, p) in &self.masses {
            let j = self.jacobian(p, q);
            let b = self.bias(p, q, dq);
            // M q̈ = −Σ m Jᵀ (J̇ q̇ + (0, g)).
            rhs -= *mass
                * j.transpose()
                * nalgebra::DVector::from_column_slice(&[b[0], b[1] + self.gravity]);
        }
        let x = self.mass_matrix(q).cholesky().ok_or(Singular)?.solve(&rhs);
        ddq.copy_from_slice(x.as_slice());
        Ok(())
    }
    fn swing_point(&self, q: &[f64]) -> [f64; 2] {
        self.position(&self.swing, q)
    }
    fn swing_velocity(&self, q: &[f64], dq: &[f64]) -> [f64; 2] {
        self.velocity(&self.swing, q, dq)
    }
    fn extended(&self, q: &[f64]) -> Extended {
        let n = q.len();
        let ext = |p: &ChainPoint| {
            let mut j = DMatrix::zeros(2, n + 2);
            j.view_mut((0, 0), (2, n)).copy_from(&self.jacobian(p, q));
            j.view_mut((0, n), (2, 2)).copy_from(&Matrix2::identity());
            j
        };
        let mut mass = DMatrix::zeros(n + 2, n + 2);
        for (m, p) in &self.masses {
            let j = ext(p);
            mass += *m * j.transpose() * j;
        }
        Extended {
            mass,
            swing_jacobian: ext(&self.swing),
        }
    }
    fn kinetic_energy(&self, q: &[f64], dq: &[f64]) -> f64 {
        self.masses
            .iter()
            .map(|(m, p)| {
                let v = self.velocity(p, q, dq);
                0.5 * m * (v[0] * v[0] + v[1] * v[1])
            })
            .sum()
    }
    fn potential_energy(&self, q: &[f64]) -> f64 {
        self.masses
            .iter()
            .map(|(m, p)| m * self.gravity * self.position(p, q)[1])
            .sum()
    }
    fn angular_momentum(&self, q: &[f64], dq: &[f64], about: [f64; 2]) -> f64 {
        self.masses
            .iter()
            .map(|(m, p)| {
                let r = self.position(p, q);
                let v = self.velocity(p, q, dq);
                m * ((r[0] - about[0]) * v[1] - (r[1] - about[1]) * v[0])
            })
            .sum()
    }
}

/// The compass gait of Goswami, Thuilot & Espiau (1998): legs of mass m with the CoM a from
/// the foot and b from the hip, hip mass mH, l = a + b. Coordinates in file order
/// (θs, θns): the stance leg from +y counter-clockwise, the swing leg from −y
/// counter-clockwise (Goswami's angles, both from the vertical).
#[derive(Clone, Copy, Debug)]
pub struct Compass {
    pub m: f64,
    pub mh: f64,
    pub a: f64,
    pub b: f64,
    pub g: f64,
    pub slope: f64,
}

/// The published case: m = 5, mH = 10, a = b = 0.5, g = 9.8, slope 3°.
pub const GOSWAMI: Compass = Compass {
    m: 5.0,
    mh: 10.0,
    a: 0.5,
    b: 0.5,
    g: 9.8,
    slope: 3.0 * std::f64::consts::PI / 180.0,
};

impl Compass {
    pub fn l(&self) -> f64 {
        self.a + self.b
    }
    pub fn chain(&self) -> PointMassChain {
        use std::f64::consts::FRAC_PI_2;
        let l = self.l();
        PointMassChain {
            base: vec![FRAC_PI_2, -FRAC_PI_2],
            masses: vec![
                (self.m, ChainPoint(vec![(0, self.a)])),
                (self.mh, ChainPoint(vec![(0, l)])),
                (self.m, ChainPoint(vec![(0, l), (1, self.b)])),
            ],
            swing: ChainPoint(vec![(0, l), (1, l)]),
            gravity: self.g,
        }
    }
    /// The robot-file description (only what the swap reads matters here).
    pub fn spec(&self) -> RobotSpec {
        let q = Quantity::number;
        let l = self.l();
        let link = |name: &str, parent, coordinate: &str, from, com| Link {
            name: name.into(),
            parent,
            at: if parent.is_some() {
                q(l)
            } else {
                Quantity::zero()
            },
            coordinate: coordinate.into(),
            angle: Angle::Absolute {
                from,
                positive: Sense::Ccw,
            },
            length: q(l),
            com: q(com),
            com_across: Quantity::zero(),
            mass: q(self.m),
            inertia: Quantity::zero(),
        };
        RobotSpec {
            name: "compass gait".into(),
            gravity: q(self.g),
            parameters: vec![],
            links: vec![
                link("stance leg", None, "ths", Axis::PosY, self.a),
                link("swing leg", Some(0), "thns", Axis::NegY, self.b),
            ],
            point_masses: vec![PointMass {
                name: "hip".into(),
                link: 0,
                at: q(l),
                across: Quantity::zero(),
                mass: q(self.mh),
            }],
            points: vec![Point {
                name: "swing foot".into(),
                link: 1,
                at: q(l),
                across: Quantity::zero(),
            }],
            actuators: vec![],
            walking: Some(Walking {
                swing_point: 0,
                swap: vec![[0, 1]],
                slope: q(self.slope),
            }),
        }
    }
    pub fn walker(&self) -> walk::Walker<PointMassChain> {
        walk::Walker::new(
            self.chain(),
            walk::Swap::from_spec(&self.spec()).unwrap(),
            walk::Ground::new(self.slope),
        )
    }
}

/// The published post-impact state of the passive gait at 3°, in file order
/// (θs, θns, θ̇s, θ̇ns). Spong, Holm & Lee (2007), "Passivity-based control of bipedal
/// locomotion", IEEE Robotics & Automation Magazine 14(2), give (θns, θs, θ̇ns, θ̇s) =
/// (−0.3234, 0.2187, −0.3772, −1.0918) to 4 digits.
pub const PUBLISHED_FIXED_POINT: [f64; 4] = [0.2187, -0.3234, -1.0918, -0.3772];
