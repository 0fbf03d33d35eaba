//! The reduced model (14), derived from the model, never from the printed formulas.
//!
//! Linearize (3) about θeq = (π/2, …, π/2) as in (4) (H is quadratic in θ̇ and drops out):
//!
//! M_eq θ̈ + G(θeq) + P (θ − θeq) = D_true U,   M_eq = M(θeq),   P = ∂G/∂θ(θeq).
//!
//! The assumptions (6)–(9) make every desired angle affine in θ1 plus one cosine:
//! θd = a θ1 + d0 + d_c cos Ωt with Ω = 2π/T, a = (1, 1, 0, 1, 1), d0 = (0, 0, π/2, α, s/2),
//! d_c = (0, 0, 0, 0, −s/2) (since s·sin²(πt/T) = s/2 − (s/2) cos Ωt), and
//! θ̈d = a θ̈1 − Ω² d_c cos Ωt, which is (10)–(13). Projecting with a weight vector w
//! ([`Projection`]) and setting the projected torque wᵀ D_true U to zero (Assumption (5)):
//!
//! M1 θ̈1 + H1 θ1 = −K − F cos Ωt                                                      (14)
//!
//! M1 = wᵀ M_eq a,  H1 = wᵀ P a,  K = wᵀ (P (d0 − θeq) + G(θeq)),
//! F = f_gravity + f_inertia,  f_gravity = wᵀ P d_c,  f_inertia = −Ω² wᵀ M_eq d_c,  M2 = wᵀ M_eq e5.
//!
//! For `rows` (w = 1) the dropped torque is 1ᵀ D_true U ([`Reduced::torque_row`]), which is U1
//! only when D_true equals the printed D; for `ankle` (w = D_true⁻ᵀ e1) it is exactly U1.

use std::f64::consts::FRAC_PI_2;

use model::{Robot, Vector5};
use serde::Serialize;

use crate::case::{GaitParams, Projection};
use crate::closed_form::{ClosedForm, ReducedBvp, forcing_frequency};
use crate::error::GaitError;
use crate::theta_eq;

/// The assumptions (6)–(9) as data: θd(t) = `a` θ1,d(t) + `d0` + `dc` cos(Ωt).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Assumptions {
    /// a = (1, 1, 0, 1, 1): θ2 = θ1 (6), θ3 const (7), θ4 = θ1 + α (8), θ5 = θ1 + … (9).
    #[serde(serialize_with = "crate::ser_vector5")]
    pub a: Vector5,
    /// d0 = (0, 0, π/2, α, s/2).
    #[serde(serialize_with = "crate::ser_vector5")]
    pub d0: Vector5,
    /// d_c = (0, 0, 0, 0, −s/2), the cosine part of s·sin²(πt/T) in (9).
    #[serde(serialize_with = "crate::ser_vector5")]
    pub dc: Vector5,
    /// Ω = 2π/T.
    pub omega: f64,
}

impl Assumptions {
    /// The assumptions (6)–(9) for a gait (α, s, T).
    pub fn new(gait: &GaitParams) -> Assumptions {
        let s = gait.swing_sign;
        Assumptions {
            a: Vector5::new(1.0, 1.0, 0.0, 1.0, 1.0),
            d0: Vector5::new(0.0, 0.0, FRAC_PI_2, gait.alpha, 0.5 * s),
            dc: Vector5::new(0.0, 0.0, 0.0, 0.0, -0.5 * s),
            omega: forcing_frequency(gait.period),
        }
    }

    /// θd, θ̇d, θ̈d from θ1,d and its derivatives at time t: (6)–(9) and (10)–(13).
    pub fn apply(&self, t: f64, th1: f64, dth1: f64, ddth1: f64) -> (Vector5, Vector5, Vector5) {
        let (s, c) = (self.omega * t).sin_cos();
        let om = self.omega;
        (
            self.a * th1 + self.d0 + self.dc * c,
            self.a * dth1 - self.dc * (om * s),
            self.a * ddth1 - self.dc * (om * om * c),
        )
    }
}

/// The coefficients of the reduced model (14), M1 θ̈1 + H1 θ1 = −K − F cos(Ωt).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Reduced {
    /// M1 = wᵀ M(θeq) a.
    pub m1: f64,
    /// H1 = wᵀ ∂G/∂θ(θeq) a.
    pub h1: f64,
    /// K = wᵀ (P (d0 − θeq) + G(θeq)).
    pub k: f64,
    /// F = f_gravity + f_inertia, the amplitude of the paper's h(t) + s(t).
    pub f: f64,
    /// The gravity part wᵀ P d_c of F (the paper's h(t)).
    pub f_gravity: f64,
    /// The inertia part −Ω² wᵀ M(θeq) d_c of F (the paper's s(t)).
    pub f_inertia: f64,
    /// M2 = wᵀ M(θeq) e5.
    pub m2: f64,
    /// The projection weights w.
    #[serde(serialize_with = "crate::ser_vector5")]
    pub weights: Vector5,
    /// Ω = 2π/T.
    pub omega: f64,
    /// wᵀ D_true: the torque combination that Assumption (5) sets to zero. It is e1 (U1 alone)
    /// for `ankle`, and for `rows` only when D_true is the printed D.
    #[serde(serialize_with = "crate::ser_vector5")]
    pub torque_row: Vector5,
}

impl Reduced {
    /// The boundary-value problem of (14) for this gait's boundary conditions.
    pub fn bvp(&self, gait: &GaitParams) -> ReducedBvp {
        ReducedBvp {
            m1: self.m1,
            h1: self.h1,
            k: self.k,
            f: self.f,
            omega: self.omega,
            t0: gait.t0,
            tf: gait.tf,
            theta10: gait.theta10,
            theta1f: gait.theta1f,
        }
    }
}

/// The projection weights w: `rows` w = (1, …, 1); `ankle` w = D_true⁻ᵀ e1 (so wᵀ D_true = e1ᵀ).
pub fn projection_weights(robot: &Robot, projection: Projection) -> Vector5 {
    match projection {
        Projection::Rows => Vector5::repeat(1.0),
        Projection::Ankle => robot.torque_map_inverse().transpose() * Vector5::x(),
    }
}

/// (4) + (5)–(9) → (14): the reduced model's coefficients, computed from M(θeq), ∂G/∂θ(θeq),
/// G(θeq) and D_true of the robot (see the module documentation).
pub fn reduce(robot: &Robot, gait: &GaitParams) -> Result<Reduced, GaitError> {
    let q = theta_eq();
    let m = robot.mass_matrix(&q);
    let p = robot.gravity_jacobian(&q);
    let g = robot.gravity(&q);
    let w = projection_weights(robot, gait.projection);
    let asm = Assumptions::new(gait);
    let om2 = asm.omega * asm.omega;
    let f_gravity = w.dot(&(p * asm.dc));
    let f_inertia = -om2 * w.dot(&(m * asm.dc));
    let red = Reduced {
        m1: w.dot(&(m * asm.a)),
        h1: w.dot(&(p * asm.a)),
        k: w.dot(&(p * (asm.d0 - q) + g)),
        f: f_gravity + f_inertia,
        f_gravity,
        f_inertia,
        m2: w.dot(&m.column(4)),
        weights: w,
        omega: asm.omega,
        torque_row: robot.torque_map().transpose() * w,
    };
    if !(red
        .weights
        .iter()
        .chain(red.torque_row.iter())
        .all(|x| x.is_finite()))
    {
        return Err(GaitError::Singular {
            what: "the torque map D_true",
        });
    }
    Ok(red)
}

impl ClosedForm {
    /// Solves (14) with the gait's boundary conditions θ1(t0) = θ10, θ1(tf) = θ1f.
    pub fn solve(red: &Reduced, gait: &GaitParams) -> Result<ClosedForm, GaitError> {
        ClosedForm::new(red.bvp(gait))
    }
}

/// θd, θ̇d, θ̈d at time t from the closed form θ1,d and the assumptions (6)–(9) with the gait's
/// α, swing sign s and period T.
pub fn desired(cf: &ClosedForm, gait: &GaitParams, t: f64) -> (Vector5, Vector5, Vector5) {
    let (th, dth, ddth) = cf.eval(t);
    Assumptions::new(gait).apply(t, th, dth, ddth)
}
