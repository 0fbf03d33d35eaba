//! The closed-form solution of the reduced model (14), the paper's (15) done right.
//!
//! The boundary-value problem is
//!
//! M1 θ̈1 + H1 θ1 = −K − F cos(Ω t),   θ1(t0) = θ10,   θ1(tf) = θ1f,   Ω = 2π/T.
//!
//! With λ = H1/M1, k = K/M1, f = F/M1, τ = t − t0, σ = tf − t and L = tf − t0 the
//! solution is written as the sum of three pieces, each with its own boundary values:
//!
//! θ1(t) = θ10 ρ(σ) + θ1f ρ(τ) + k Q(t) − f R(t)
//!
//! * ρ(x) = S(x)/S(L) is the boundary-anchored homogeneous solution, S(x) = sinh(r x)/r for
//!   λ = −r² < 0 ("exponential"), S(x) = x for λ = 0 ("linear") and S(x) = sin(ω x)/ω for
//!   λ = ω² > 0 ("oscillatory"). For λ < 0 the ratio is evaluated as
//!   e^{−r(L−x)}·expm1(−2rx)/expm1(−2rL): every exponent is ≤ 0, so r·L = 800 neither
//!   overflows nor cancels. For λ > 0 it is x·sinc(ωx)/(L·sinc(ωL)), continuous at ω → 0.
//! * Q solves Q̈ + λQ = −1 with Q = 0 at both ends (the constant forcing −K):
//!   Q = 2 sinh(rσ/2) sinh(rτ/2)/(r² cosh(rL/2)) = expm1(−rσ)·expm1(−rτ)/(r²(1 + e^{−rL})),
//!   Q = στ/2 for λ = 0 and Q = 2 sin(ωσ/2) sin(ωτ/2)/(ω² cos(ωL/2)) for λ > 0. This is
//!   −K/H1 times (1 − its boundary correction), written so that it stays finite and smooth
//!   as H1 → 0 from either side.
//! * R solves R̈ + λR = cos(Ω t) with R = 0 at both ends (the periodic forcing −F cos Ωt):
//!   R = [cos Ωt − cos(Ωt0) ρ(σ) − cos(Ωtf) ρ(τ)]/(λ − Ω²). Near resonance (λ > 0 and
//!   |ω − Ω| ≤ Ω/2) the numerator vanishes with λ − Ω² and is rewritten by product-to-sum as a
//!   sum of divided differences (sin ωx − sin Ωx)/(ω − Ω) = x cos((ω+Ω)x/2)·sinc((ω−Ω)x/2),
//!   so R is smooth through resonance λ = Ω² (then R contains the secular t·sin Ωt term).
//!
//! The derivatives θ̇1, θ̈1 are differentiated analytically from the same stable forms.
//!
//! The problem has no unique solution when M1 = 0 (not second order), when a coefficient is not
//! finite, or when λ > 0 and sin(ω L) = 0 (a Dirichlet eigenvalue); see [`IllPosed`].

use serde::{Deserialize, Serialize};
use std::f64::consts::PI;
use std::fmt;

use crate::error::{GaitError, IllPosed};

/// |λ|·L² at or below this is labelled [`Regime::Linear`]. Only the label (and the form of the
/// reported coefficients) depends on it: the solution itself is continuous in λ.
const LINEAR_TOL: f64 = 1e-12;
/// |λ − Ω²| ≤ `RESONANT_TOL`·Ω² is labelled [`Regime::Resonant`]; again only a label.
const RESONANT_TOL: f64 = 1e-12;
/// For λ > 0, |sin(ωL)| below `SINGULAR_TOL`·max(1, ωL) is treated as zero: sin(ωL) is only
/// known to an absolute error of about ε·ωL, and the solution scales as 1/sin(ωL), so below
/// this it would carry fewer than about seven significant digits.
const SINGULAR_TOL: f64 = 1e-9;

/// Which kind of solution the reduced model (14) has, decided by λ = H1/M1.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Regime {
    /// λ = H1/M1 < 0 (the paper's case M1·H1 < 0): homogeneous solutions e^{±r t}, r = √(−λ).
    Exponential,
    /// λ > 0, away from resonance: homogeneous solutions cos ωt, sin ωt, ω = √λ.
    Oscillatory,
    /// H1 = 0 (|λ|·L² ≤ 1e-12): homogeneous solutions 1, t; the constant forcing gives −K t²/(2 M1).
    Linear,
    /// H1 = M1 Ω² (|λ − Ω²| ≤ 1e-12 Ω²): the forcing is at the natural frequency and the
    /// particular solution is t·sin Ωt.
    Resonant,
}

impl Regime {
    /// The lowercase name used in JSON and reports ("exponential", ...).
    pub fn name(self) -> &'static str {
        match self {
            Regime::Exponential => "exponential",
            Regime::Oscillatory => "oscillatory",
            Regime::Linear => "linear",
            Regime::Resonant => "resonant",
        }
    }
}

impl fmt::Display for Regime {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// The boundary-value problem of the reduced model (14):
/// `m1` θ̈1 + `h1` θ1 = −`k` − `f` cos(`omega` t), θ1(`t0`) = `theta10`, θ1(`tf`) = `theta1f`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ReducedBvp {
    /// M1, the coefficient of θ̈1 in (14).
    pub m1: f64,
    /// H1, the coefficient of θ1 in (14).
    pub h1: f64,
    /// K, the constant forcing of (14).
    pub k: f64,
    /// F, the amplitude of the periodic forcing of (14) (the paper's h(t) + s(t) = F cos Ωt).
    pub f: f64,
    /// Ω = 2π/T, the forcing frequency.
    pub omega: f64,
    /// Start time t0 of the step.
    pub t0: f64,
    /// End time tf of the step.
    pub tf: f64,
    /// θ1(t0).
    pub theta10: f64,
    /// θ1(tf).
    pub theta1f: f64,
}

impl ReducedBvp {
    /// The residual M1 θ̈1 + H1 θ1 + K + F cos(Ωt) of (14) for given θ1, θ̈1 at time t.
    pub fn residual(&self, t: f64, theta1: f64, ddtheta1: f64) -> f64 {
        self.m1 * ddtheta1 + self.h1 * theta1 + self.k + self.f * (self.omega * t).cos()
    }

    /// θ̈1 from (14) for given θ1 at time t: (−K − F cos Ωt − H1 θ1)/M1.
    pub fn acceleration(&self, t: f64, theta1: f64) -> f64 {
        (-self.k - self.f * (self.omega * t).cos() - self.h1 * theta1) / self.m1
    }
}

/// The coefficients of the textbook form of the solution, where that form exists.
///
/// * [`Regime::Exponential`]: the paper's (15),
///   θ1 = C1 e^{r1 t} + C2 e^{r2 t} + C3 cos Ωt − K/H1, r1 = +r, r2 = −r, C3 = F/(M1Ω² − H1).
///   C1 and C2 are computed from the boundary-anchored form with only non-positive exponents
///   where possible; they are `None` when they overflow (e^{r t} itself does for large r·t).
/// * [`Regime::Oscillatory`]: θ1 = C1 cos ωt + C2 sin ωt + C3 cos Ωt − K/H1, C3 = F/(M1Ω² − H1).
/// * [`Regime::Linear`]: θ1 = C1 + C2 t + C3 cos Ωt − K t²/(2 M1), C3 = F/(M1 Ω²).
/// * [`Regime::Resonant`]: θ1 = C1 cos Ωt + C2 sin Ωt + C3 t sin Ωt − K/H1, C3 = −F/(2 M1 Ω).
///
/// `r1`, `r2` are `Some` only in the exponential regime.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Coefficients {
    /// C1 (see the type's documentation for the form it belongs to).
    pub c1: Option<f64>,
    /// C2.
    pub c2: Option<f64>,
    /// C3.
    pub c3: Option<f64>,
    /// r1 = +√(−H1/M1), exponential regime only.
    pub r1: Option<f64>,
    /// r2 = −√(−H1/M1), exponential regime only.
    pub r2: Option<f64>,
}

/// Homogeneous solutions: λ ≤ 0 as exponentials with rate r ≥ 0 (r = 0 is the linear case),
/// λ > 0 as trigonometric functions with frequency ω.
#[derive(Clone, Copy, Debug)]
enum Kind {
    Exp { r: f64 },
    Osc { w: f64 },
}

/// expm1(−a x)/a, continuous at a = 0 where it is −x.
fn em(a: f64, x: f64) -> f64 {
    let ax = a * x;
    if ax == 0.0 { -x } else { (-ax).exp_m1() / a }
}

/// sin(x)/x, with its Taylor series near 0 (truncation error below x⁶/5040 < 1e-27).
pub(crate) fn sinc(x: f64) -> f64 {
    if x.abs() < 1e-4 {
        let x2 = x * x;
        1.0 - x2 / 6.0 * (1.0 - x2 / 20.0)
    } else {
        x.sin() / x
    }
}

/// Everything the solution needs from the homogeneous solutions at one time:
/// ρ(σ), ρ(τ), ρ'(σ), ρ'(τ) and Q, dQ/dt, d²Q/dt².
#[derive(Clone, Copy, Debug)]
struct Basis {
    rs: f64,
    rt: f64,
    drs: f64,
    drt: f64,
    q: f64,
    dq: f64,
    ddq: f64,
}

/// Constants of the homogeneous solutions that depend only on L.
#[derive(Clone, Copy, Debug)]
enum Consts {
    /// em(2r, L) = expm1(−2rL)/(2r) and 1 + e^{−rL}.
    Exp { el2: f64, qden: f64 },
    /// S(L) = L sinc(ωL) = sin(ωL)/ω and cos(ωL/2).
    Osc { sl: f64, cl2: f64 },
}

impl Kind {
    fn consts(self, l: f64) -> Consts {
        match self {
            Kind::Exp { r } => {
                // em(2r, L) written exactly as `basis` writes em(2r, σ) at σ = L, so that
                // ρ(L) = 1 holds to the last bit and θ1(t0) = θ10, θ1(tf) = θ1f exactly.
                let e = (-r * l).exp();
                Consts::Exp {
                    el2: em(r, l) * (1.0 + e) * 0.5,
                    qden: 1.0 + e,
                }
            }
            Kind::Osc { w } => Consts::Osc {
                sl: l * sinc(w * l),
                cl2: (0.5 * w * l).cos(),
            },
        }
    }

    /// The stable forms of the module documentation, sharing transcendental evaluations:
    /// for λ ≤ 0 four (e^{−rσ}, e^{−rτ}, expm1(−rσ), expm1(−rτ)), all with exponents ≤ 0.
    fn basis(self, consts: Consts, sigma: f64, tau: f64) -> Basis {
        match (self, consts) {
            (Kind::Exp { r }, Consts::Exp { el2, qden }) => {
                let (es, et) = ((-r * sigma).exp(), (-r * tau).exp());
                let (ms, mt) = (em(r, sigma), em(r, tau));
                // em(2r, x) = em(r, x)(1 + e^{−rx})/2, since e^{−2y} − 1 = (e^{−y} − 1)(e^{−y} + 1).
                Basis {
                    rs: et * (ms * (1.0 + es) * 0.5) / el2,
                    rt: es * (mt * (1.0 + et) * 0.5) / el2,
                    drs: et * (1.0 + es * es) / (-2.0 * el2),
                    drt: es * (1.0 + et * et) / (-2.0 * el2),
                    q: ms * mt / qden,
                    dq: (es * mt - ms * et) / qden,
                    ddq: -(es + et) / qden,
                }
            }
            (Kind::Osc { w }, Consts::Osc { sl, cl2 }) => {
                let d = 0.5 * (sigma - tau);
                Basis {
                    rs: sigma * sinc(w * sigma) / sl,
                    rt: tau * sinc(w * tau) / sl,
                    drs: (w * sigma).cos() / sl,
                    drt: (w * tau).cos() / sl,
                    q: 0.5 * sigma * tau * sinc(0.5 * w * sigma) * sinc(0.5 * w * tau) / cl2,
                    dq: d * sinc(w * d) / cl2,
                    ddq: -(w * d).cos() / cl2,
                }
            }
            // `consts` is always built from the same kind.
            _ => Basis {
                rs: f64::NAN,
                rt: f64::NAN,
                drs: f64::NAN,
                drt: f64::NAN,
                q: f64::NAN,
                dq: f64::NAN,
                ddq: f64::NAN,
            },
        }
    }
}

/// The solution of (14) with θ1(t0) = θ10, θ1(tf) = θ1f, in every regime (see the module
/// documentation for the stable forms used).
#[derive(Clone, Debug)]
pub struct ClosedForm {
    bvp: ReducedBvp,
    lambda: f64,
    regime: Regime,
    kind: Kind,
    consts: Consts,
    /// K/M1 and F/M1.
    kc: f64,
    fc: f64,
    len: f64,
    /// cos(Ω t0), cos(Ω tf).
    c0: f64,
    cf: f64,
    near_resonance: bool,
    coefficients: Coefficients,
}

impl ClosedForm {
    /// Solves the boundary-value problem of (14). Errors with [`GaitError::IllPosed`] when it
    /// has no unique solution (M1 = 0, a non-finite coefficient, tf ≤ t0, Ω ≤ 0, or λ > 0 with
    /// sin(ω(tf − t0)) = 0).
    pub fn new(bvp: ReducedBvp) -> Result<ClosedForm, GaitError> {
        let named = [
            ("M1", bvp.m1),
            ("H1", bvp.h1),
            ("K", bvp.k),
            ("F", bvp.f),
            ("omega", bvp.omega),
            ("t0", bvp.t0),
            ("tf", bvp.tf),
            ("theta10", bvp.theta10),
            ("theta1f", bvp.theta1f),
        ];
        for (name, value) in named {
            if !value.is_finite() {
                return Err(IllPosed::NonFinite { name, value }.into());
            }
        }
        if bvp.m1 == 0.0 {
            return Err(IllPosed::NotSecondOrder {
                m1: bvp.m1,
                h1: bvp.h1,
            }
            .into());
        }
        let len = bvp.tf - bvp.t0;
        if len <= 0.0 || !len.is_finite() {
            return Err(IllPosed::EmptyInterval {
                t0: bvp.t0,
                tf: bvp.tf,
            }
            .into());
        }
        if bvp.omega <= 0.0 {
            return Err(IllPosed::NonPositiveFrequency { omega: bvp.omega }.into());
        }
        let lambda = bvp.h1 / bvp.m1;
        let (kc, fc) = (bvp.k / bvp.m1, bvp.f / bvp.m1);
        for (name, value) in [("H1/M1", lambda), ("K/M1", kc), ("F/M1", fc)] {
            if !value.is_finite() {
                return Err(IllPosed::NonFinite { name, value }.into());
            }
        }
        let om2 = bvp.omega * bvp.omega;
        let regime = if (lambda * len * len).abs() <= LINEAR_TOL {
            Regime::Linear
        } else if lambda < 0.0 {
            Regime::Exponential
        } else if (lambda - om2).abs() <= RESONANT_TOL * om2 {
            Regime::Resonant
        } else {
            Regime::Oscillatory
        };
        let kind = if lambda <= 0.0 {
            Kind::Exp {
                r: (-lambda).sqrt(),
            }
        } else {
            let w = lambda.sqrt();
            let sine = (w * len).sin();
            if sine.abs() < SINGULAR_TOL * (w * len).max(1.0) {
                return Err(IllPosed::Eigenvalue {
                    omega: w,
                    length: len,
                    sine,
                }
                .into());
            }
            Kind::Osc { w }
        };
        let near_resonance = match kind {
            Kind::Osc { w } => (w - bvp.omega).abs() <= 0.5 * bvp.omega,
            Kind::Exp { .. } => false,
        };
        let mut cf = ClosedForm {
            bvp,
            lambda,
            regime,
            kind,
            consts: kind.consts(len),
            kc,
            fc,
            len,
            c0: (bvp.omega * bvp.t0).cos(),
            cf: (bvp.omega * bvp.tf).cos(),
            near_resonance,
            coefficients: Coefficients {
                c1: None,
                c2: None,
                c3: None,
                r1: None,
                r2: None,
            },
        };
        cf.coefficients = cf.textbook_coefficients();
        Ok(cf)
    }

    /// The problem this solves.
    pub fn bvp(&self) -> &ReducedBvp {
        &self.bvp
    }

    /// The regime of (14), see [`Regime`].
    pub fn regime(&self) -> Regime {
        self.regime
    }

    /// λ = H1/M1.
    pub fn lambda(&self) -> f64 {
        self.lambda
    }

    /// r = √|H1/M1|: the exponential rate in the exponential regime, the natural frequency ω
    /// in the oscillatory and resonant regimes, ≈ 0 in the linear regime.
    pub fn r(&self) -> f64 {
        self.lambda.abs().sqrt()
    }

    /// r1 = +r of (15), exponential regime only.
    pub fn r1(&self) -> Option<f64> {
        self.coefficients.r1
    }

    /// r2 = −r of (15), exponential regime only.
    pub fn r2(&self) -> Option<f64> {
        self.coefficients.r2
    }

    /// C1 of the textbook form, see [`Coefficients`].
    pub fn c1(&self) -> Option<f64> {
        self.coefficients.c1
    }

    /// C2 of the textbook form, see [`Coefficients`].
    pub fn c2(&self) -> Option<f64> {
        self.coefficients.c2
    }

    /// C3 of the textbook form, see [`Coefficients`].
    pub fn c3(&self) -> Option<f64> {
        self.coefficients.c3
    }

    /// All textbook-form coefficients, see [`Coefficients`].
    pub fn coefficients(&self) -> Coefficients {
        self.coefficients
    }

    /// R, dR/dt, d²R/dt²: R̈ + λR = cos Ωt with R(t0) = R(tf) = 0.
    fn forcing(&self, t: f64, sigma: f64, tau: f64, basis: &Basis) -> (f64, f64, f64) {
        let om = self.bvp.omega;
        let (s, c) = (om * t).sin_cos();
        let (l, c0, cf) = (self.len, self.c0, self.cf);
        match self.kind {
            Kind::Osc { w } if self.near_resonance => {
                // Divided differences D(x) = (sin ωx − sin Ωx)/(ω − Ω) and their x-derivatives.
                let (a, b) = (0.5 * (w + om), 0.5 * (w - om));
                let d = |x: f64| x * (a * x).cos() * sinc(b * x);
                let dd = |x: f64| (w * x).cos() - om * x * (a * x).sin() * sinc(b * x);
                let ddd = |x: f64| -(w + om) * (w * x).sin() - om * om * d(x);
                let den = (w + om) * l * sinc(w * l) * w;
                let dl = d(l);
                (
                    (c * dl - c0 * d(sigma) - cf * d(tau)) / den,
                    (-om * s * dl + c0 * dd(sigma) - cf * dd(tau)) / den,
                    (-om * om * c * dl - c0 * ddd(sigma) - cf * ddd(tau)) / den,
                )
            }
            _ => {
                let den = self.lambda - om * om;
                let (rs, rt) = (basis.rs, basis.rt);
                (
                    (c - c0 * rs - cf * rt) / den,
                    (-om * s + c0 * basis.drs - cf * basis.drt) / den,
                    (-om * om * c + self.lambda * (c0 * rs + cf * rt)) / den,
                )
            }
        }
    }

    /// θ1, θ̇1, θ̈1 at time t, all analytic.
    pub fn eval(&self, t: f64) -> (f64, f64, f64) {
        let (sigma, tau) = (self.bvp.tf - t, t - self.bvp.t0);
        let b = self.kind.basis(self.consts, sigma, tau);
        let (th0, th1) = (self.bvp.theta10, self.bvp.theta1f);
        let hom = th0 * b.rs + th1 * b.rt;
        let dhom = -th0 * b.drs + th1 * b.drt;
        let (r, dr, ddr) = self.forcing(t, sigma, tau, &b);
        (
            hom + self.kc * b.q - self.fc * r,
            dhom + self.kc * b.dq - self.fc * dr,
            -self.lambda * hom + self.kc * b.ddq - self.fc * ddr,
        )
    }

    /// θ1(t) = θ1,d(t), the solution (15).
    pub fn theta1(&self, t: f64) -> f64 {
        self.eval(t).0
    }

    /// θ̇1(t), analytic.
    pub fn dtheta1(&self, t: f64) -> f64 {
        self.eval(t).1
    }

    /// θ̈1(t), analytic.
    pub fn ddtheta1(&self, t: f64) -> f64 {
        self.eval(t).2
    }

    /// `n` equally spaced samples [t, θ1(t)] from t0 to tf inclusive (n ≥ 2; the JSON key
    /// `theta1` uses n = 11).
    pub fn samples(&self, n: usize) -> Vec<[f64; 2]> {
        let n = n.max(2);
        (0..n)
            .map(|i| {
                let t = if i + 1 == n {
                    self.bvp.tf
                } else {
                    self.bvp.t0 + self.len * (i as f64) / ((n - 1) as f64)
                };
                [t, self.theta1(t)]
            })
            .collect()
    }

    fn textbook_coefficients(&self) -> Coefficients {
        let b = &self.bvp;
        let fin = |x: f64| if x.is_finite() { Some(x) } else { None };
        let om = b.omega;
        match self.regime {
            Regime::Exponential => {
                let r = self.r();
                let c3 = b.f / (b.m1 * om * om - b.h1);
                let kh = b.k / b.h1;
                let a0 = b.theta10 - c3 * self.c0 + kh;
                let af = b.theta1f - c3 * self.cf + kh;
                // 2 sinh(rL) e^{-rL} = −expm1(−2rL); see the module docs for the algebra.
                let den = -(-2.0 * r * self.len).exp_m1();
                let c1 = (af * (-r * b.tf).exp() - a0 * (-r * (2.0 * b.tf - b.t0)).exp()) / den;
                let c2 = (a0 * (r * b.t0).exp() - af * (r * (2.0 * b.t0 - b.tf)).exp()) / den;
                Coefficients {
                    c1: fin(c1),
                    c2: fin(c2),
                    c3: fin(c3),
                    r1: Some(r),
                    r2: Some(-r),
                }
            }
            Regime::Oscillatory | Regime::Resonant => {
                let w = self.r();
                let kh = b.k / b.h1;
                let (c3, p0, pf) = if self.regime == Regime::Oscillatory {
                    let c3 = b.f / (b.m1 * om * om - b.h1);
                    (c3, c3 * self.c0, c3 * self.cf)
                } else {
                    let c3 = -b.f / (2.0 * b.m1 * om);
                    (
                        c3,
                        c3 * b.t0 * (om * b.t0).sin(),
                        c3 * b.tf * (om * b.tf).sin(),
                    )
                };
                let a0 = b.theta10 - p0 + kh;
                let af = b.theta1f - pf + kh;
                let det = (w * self.len).sin();
                let c1 = (a0 * (w * b.tf).sin() - af * (w * b.t0).sin()) / det;
                let c2 = (af * (w * b.t0).cos() - a0 * (w * b.tf).cos()) / det;
                Coefficients {
                    c1: fin(c1),
                    c2: fin(c2),
                    c3: fin(c3),
                    r1: None,
                    r2: None,
                }
            }
            Regime::Linear => {
                let c3 = b.f / (b.m1 * om * om);
                let half_k = 0.5 * self.kc;
                let a0 = b.theta10 - c3 * self.c0 + half_k * b.t0 * b.t0;
                let af = b.theta1f - c3 * self.cf + half_k * b.tf * b.tf;
                let c2 = (af - a0) / self.len;
                let c1 = a0 - c2 * b.t0;
                Coefficients {
                    c1: fin(c1),
                    c2: fin(c2),
                    c3: fin(c3),
                    r1: None,
                    r2: None,
                }
            }
        }
    }

    /// θ1 from the textbook form of [`Coefficients`] (for cross-checks; it loses accuracy or
    /// overflows where the stable form does not).
    pub fn theta1_textbook(&self, t: f64) -> Option<f64> {
        let b = &self.bvp;
        let c = self.coefficients;
        let (c1, c2, c3) = (c.c1?, c.c2?, c.c3?);
        let om = b.omega;
        let v = match self.regime {
            Regime::Exponential => {
                let r = self.r();
                c1 * (r * t).exp() + c2 * (-r * t).exp() + c3 * (om * t).cos() - b.k / b.h1
            }
            Regime::Oscillatory => {
                let w = self.r();
                c1 * (w * t).cos() + c2 * (w * t).sin() + c3 * (om * t).cos() - b.k / b.h1
            }
            Regime::Resonant => {
                let w = self.r();
                c1 * (w * t).cos() + c2 * (w * t).sin() + c3 * t * (om * t).sin() - b.k / b.h1
            }
            Regime::Linear => c1 + c2 * t + c3 * (om * t).cos() - 0.5 * self.kc * t * t,
        };
        v.is_finite().then_some(v)
    }
}

/// Ω = 2π/T.
pub fn forcing_frequency(period: f64) -> f64 {
    2.0 * PI / period
}
