//! The geometry of the planar five-link chain, generic over the number type.
//!
//! Everything the dynamics needs follows from three facts encoded here:
//!
//! 1. the kinematic tree: links 1 → 2 → {3, 4}, 4 → 5 (torso and swing thigh both start at the
//!    hip, the far end of link 2), see [`GEOMETRIC_PARENT`];
//! 2. the direction map of each link, e_j = R_j u(θ_j) with u(θ) = (cos θ, sin θ) and
//!    R_j ∈ {I, diag(−1, 1), −I}, see [`DirectionMap`];
//! 3. where each centre of mass sits along its link, measured from the root-side joint:
//!    ρ = (k1, k2, k3, l4 − k4, l5 − k5).
//!
//! The functions are generic over [`AdScalar`] so that [`crate::ad`] can differentiate exactly
//! these positions with dual numbers, and the closed form in [`crate::Robot`] reads its
//! constant coefficients off the same tree.

use nalgebra::SVector;
use num_dual::DualNum;

use crate::params::{Convention, Params};

/// A number the geometry can be evaluated with: `f64` or any num-dual dual number over `f64`.
pub trait AdScalar: DualNum<Primitive = f64> + Copy {}
impl<T: DualNum<Primitive = f64> + Copy> AdScalar for T {}

/// A planar point or vector with generic components `[x, y]`.
pub type Point<D> = [D; 2];

/// `GEOMETRIC_PARENT[i]`: the link whose far end link `i` (0-based) starts at; `None` is the
/// stance ankle at the origin. Torso (2) and swing thigh (3) both start at the hip, the end of
/// the stance thigh (1).
pub const GEOMETRIC_PARENT: [Option<usize>; 5] = [None, Some(0), Some(1), Some(1), Some(3)];

/// `JOINT_PARENT[i]`: the first body of joint i (0-based), the one U_i acts *from*; `None` is
/// the ground. Joint 4 (index 3) sits at the hip between the torso and the swing thigh, so
/// the torque chain is serial although the geometric tree branches at the hip.
pub const JOINT_PARENT: [Option<usize>; 5] = [None, Some(0), Some(1), Some(2), Some(3)];

/// Whether k_i is measured from the root-side joint of link i (stance links point toward the
/// hip and k is measured from their lower joint; the torso's k is from the hip) or from the
/// far end (swing links point away from the hip, k from the knee or the ankle).
const COM_FROM_ROOT_SIDE: [bool; 5] = [true, true, true, false, false];

/// The direction map of one link: e = (x cos θ, y sin θ), i.e. R = diag(x, y) with x, y ∈ {±1}.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DirectionMap {
    /// Sign of the x component.
    pub x: f64,
    /// Sign of the y component.
    pub y: f64,
}

impl DirectionMap {
    /// R = I: stance links and torso, e = (cos θ, sin θ).
    pub const IDENTITY: DirectionMap = DirectionMap { x: 1.0, y: 1.0 };
    /// R = diag(−1, 1): swing links under `printed`, e = (−cos θ, sin θ).
    pub const MIRROR: DirectionMap = DirectionMap { x: -1.0, y: 1.0 };
    /// R = −I: swing links under `hanging`, e = −(cos θ, sin θ).
    pub const REVERSED: DirectionMap = DirectionMap { x: -1.0, y: -1.0 };

    /// The unit vector e(θ) the link points along.
    pub fn direction<D: AdScalar>(self, theta: D) -> Point<D> {
        let (s, c) = theta.sin_cos();
        [c * self.x, s * self.y]
    }

    /// The body direction angle φ(θ) with (cos φ, sin φ) = e(θ), continuous in θ:
    /// φ = θ for R = I, φ = π − θ for diag(−1, 1), φ = θ + π for −I.
    pub fn body_angle<D: AdScalar>(self, theta: D) -> D {
        theta * self.angle_sign() + self.angle_offset()
    }

    /// θ from the body direction angle, the inverse of [`DirectionMap::body_angle`].
    pub fn theta_from_body_angle<D: AdScalar>(self, phi: D) -> D {
        (phi - self.angle_offset()) * self.angle_sign()
    }

    /// dφ/dθ = det R = ±1: the body rotates with θ or against it.
    pub fn angle_sign(self) -> f64 {
        self.x * self.y
    }

    fn angle_offset(self) -> f64 {
        if self.x > 0.0 {
            0.0
        } else {
            std::f64::consts::PI
        }
    }
}

/// The direction maps of links 1..5 under a convention.
pub fn direction_maps(convention: Convention) -> [DirectionMap; 5] {
    let swing = match convention {
        Convention::Printed => DirectionMap::MIRROR,
        Convention::Hanging => DirectionMap::REVERSED,
    };
    let id = DirectionMap::IDENTITY;
    [id, id, id, swing, swing]
}

/// Whether link `j` lies on the path from the origin to the start of link `i` (a proper
/// ancestor in the geometric tree).
pub fn is_proper_ancestor(j: usize, i: usize) -> bool {
    let mut p = GEOMETRIC_PARENT[i];
    while let Some(k) = p {
        if k == j {
            return true;
        }
        p = GEOMETRIC_PARENT[k];
    }
    false
}

/// The geometry of one robot: parameters plus convention, ready to be evaluated.
#[derive(Clone, Debug)]
pub struct Geometry {
    /// Direction maps of links 1..5.
    pub maps: [DirectionMap; 5],
    /// Link lengths l_i.
    pub length: [f64; 5],
    /// Centre-of-mass distance from the root-side joint: (k1, k2, k3, l4 − k4, l5 − k5).
    pub rho: [f64; 5],
    /// Masses m_i.
    pub mass: [f64; 5],
    /// Inertias about the centre of mass I_i.
    pub inertia: [f64; 5],
    /// Gravity g (acting along −y).
    pub gravity: f64,
}

/// Joint positions with generic components (see [`crate::Joints`] for the `f64` version).
#[derive(Clone, Copy, Debug)]
pub struct JointPoints<D> {
    /// Stance ankle (the origin).
    pub ankle: Point<D>,
    /// Stance knee.
    pub knee: Point<D>,
    /// Hip.
    pub hip: Point<D>,
    /// Tip of the torso, hip + l3 e3.
    pub torso_tip: Point<D>,
    /// Swing knee.
    pub swing_knee: Point<D>,
    /// Swing ankle, the paper's h(θ) (1).
    pub swing_ankle: Point<D>,
}

impl Geometry {
    /// The geometry of `params` under `convention` (no validation here; see [`Params::validate`]).
    pub fn new(params: &Params, convention: Convention) -> Geometry {
        let rho = std::array::from_fn(|i| {
            if COM_FROM_ROOT_SIDE[i] {
                params.com[i]
            } else {
                params.length[i] - params.com[i]
            }
        });
        Geometry {
            maps: direction_maps(convention),
            length: params.length,
            rho,
            mass: params.mass,
            inertia: params.inertia,
            gravity: params.gravity,
        }
    }

    /// Unit direction vectors e_i(θ_i) of the five links.
    pub fn directions<D: AdScalar>(&self, q: &SVector<D, 5>) -> [Point<D>; 5] {
        std::array::from_fn(|i| self.maps[i].direction(q[i]))
    }

    /// Start points (root-side joint) of the five links, walking the tree from the origin.
    pub fn link_starts<D: AdScalar>(&self, q: &SVector<D, 5>) -> [Point<D>; 5] {
        let e = self.directions(q);
        let zero = D::from(0.0);
        let mut start = [[zero, zero]; 5];
        // GEOMETRIC_PARENT lists parents before children, so one forward pass suffices.
        for i in 0..5 {
            if let Some(p) = GEOMETRIC_PARENT[i] {
                start[i] = [
                    start[p][0] + e[p][0] * self.length[p],
                    start[p][1] + e[p][1] * self.length[p],
                ];
            }
        }
        start
    }

    /// Positions of the five centres of mass: start_i + ρ_i e_i.
    pub fn centres_of_mass<D: AdScalar>(&self, q: &SVector<D, 5>) -> [Point<D>; 5] {
        let e = self.directions(q);
        let start = self.link_starts(q);
        std::array::from_fn(|i| {
            [
                start[i][0] + e[i][0] * self.rho[i],
                start[i][1] + e[i][1] * self.rho[i],
            ]
        })
    }

    /// All joint positions.
    pub fn joints<D: AdScalar>(&self, q: &SVector<D, 5>) -> JointPoints<D> {
        let e = self.directions(q);
        let start = self.link_starts(q);
        let end = |i: usize| {
            [
                start[i][0] + e[i][0] * self.length[i],
                start[i][1] + e[i][1] * self.length[i],
            ]
        };
        JointPoints {
            ankle: start[0],
            knee: start[1],
            hip: start[2],
            torso_tip: end(2),
            swing_knee: start[4],
            swing_ankle: end(4),
        }
    }

    /// The swing ankle, h(θ) of (1).
    pub fn foot<D: AdScalar>(&self, q: &SVector<D, 5>) -> Point<D> {
        self.joints(q).swing_ankle
    }

    /// Body direction angles φ_i(θ) (see [`DirectionMap::body_angle`]); φ̇_i is the angular
    /// velocity of link i.
    pub fn body_angles<D: AdScalar>(&self, q: &SVector<D, 5>) -> SVector<D, 5> {
        SVector::from_fn(|i, _| self.maps[i].body_angle(q[i]))
    }

    /// Relative joint angles: q_i = φ(second body of joint i) − φ(first body), the ground
    /// having φ = 0. U_i does virtual work U_i δq_i.
    pub fn relative_angles<D: AdScalar>(&self, q: &SVector<D, 5>) -> SVector<D, 5> {
        let phi = self.body_angles(q);
        SVector::from_fn(|i, _| match JOINT_PARENT[i] {
            Some(p) => phi[i] - phi[p],
            None => phi[i],
        })
    }

    /// Absolute angles θ from relative joint angles, the inverse of
    /// [`Geometry::relative_angles`]: φ_i is the sum of the relative angles along the torque
    /// chain, then θ_i = θ(φ_i) per link.
    pub fn absolute_from_relative<D: AdScalar>(&self, rel: &SVector<D, 5>) -> SVector<D, 5> {
        let mut phi = *rel;
        for i in 0..5 {
            if let Some(p) = JOINT_PARENT[i] {
                phi[i] = phi[p] + rel[i];
            }
        }
        SVector::from_fn(|i, _| self.maps[i].theta_from_body_angle(phi[i]))
    }

    /// Potential energy V = Σ m_i g y_{c,i}.
    pub fn potential_energy<D: AdScalar>(&self, q: &SVector<D, 5>) -> D {
        let com = self.centres_of_mass(q);
        let mut v = D::from(0.0);
        for (i, c) in com.iter().enumerate() {
            v += c[1] * (self.mass[i] * self.gravity);
        }
        v
    }
}
