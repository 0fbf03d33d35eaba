//! The truth: every derived quantity computed by the `model` and `gait` crates at sampled
//! points, under each reading of the paper.
//!
//! Points. Sample 0 is the case itself (Table 1 by default): its first point is θ = θeq, the
//! others random. Then [`SamplingOptions::perturbed`] samples with perturbed parameters (one
//! random state each): masses, lengths, inertias, g, T and the gains × U(0.7, 1.3); each
//! CoM k_i = l_i · U(0.2, 0.8) (inside its link, so that Table 1's equalities m2 = m4,
//! l1 = l5, … cannot hide a swapped symbol); α × U(0.7, 1.3); θ10, θ1f + U(−0.1, 0.1);
//! tf − t0 × U(0.7, 1.3); t0 is kept (the printed C1, C2 assume t0 = 0). Random states:
//! θ_i ∈ U(−π, π), θ̇_i ∈ U(−3, 3), t ∈ U(t0, tf).
//!
//! Readings. Every point is evaluated under each of `gait::Reading::all()` applied to the
//! case (base first): the case's own convention, swing sign and projection are replaced.
//!
//! Sources: M, H (h_ij = H_i(θ, e_j)), G, ∂G/∂θ, D_true, h(θ), J(θ), inverse and forward
//! dynamics from `model::Robot`; M1, H1, K, M2, F = f_gravity + f_inertia (h(t) =
//! f_gravity cos Ωt, s(t) = f_inertia cos Ωt), C1, C2, C3, r1, r2, θ1(t) and θd(t) from
//! `gait::{reduce, ClosedForm, desired}`. The matrices A, B of (4) are the Jacobians of the
//! true state equation at (θeq, 0, U_eq) by Richardson-extrapolated central differences
//! (step 1e-4, error O(h⁴); B exactly, the state equation being affine in U).

use std::f64::consts::PI;

use gait::{Case, ClosedForm, Reading};
use model::{Matrix5, Robot, Vector5};

use crate::check::{ReadingInfo, TruthSource, TruthTable};
use crate::data::At;
use crate::registry::{Registry, Slots, q};
use crate::rng::Rng;

/// How many points, and the seed.
#[derive(Clone, Debug, PartialEq)]
pub struct SamplingOptions {
    /// Seed of the generator.
    pub seed: u64,
    /// Random states with the case's own parameters (the first is θeq).
    pub case_points: usize,
    /// Samples with perturbed parameters (one state each).
    pub perturbed: usize,
}

impl Default for SamplingOptions {
    /// Seed 2014, 8 points of the case, 64 perturbed samples.
    fn default() -> Self {
        SamplingOptions {
            seed: 2014,
            case_points: 8,
            perturbed: 64,
        }
    }
}

#[derive(Clone, Debug)]
struct Point {
    sample: usize,
    theta: Vector5,
    dtheta: Vector5,
    t: f64,
}

/// Truth tables for every reading, from the model and gait crates.
pub struct ModelTruth {
    readings: Vec<ReadingInfo>,
    points: Vec<Point>,
    /// robots[reading][sample]
    robots: Vec<Vec<Option<Robot>>>,
    /// tables[reading][0 = random, 1 = θeq][point]
    tables: Vec<[Vec<TruthTable>; 2]>,
}

fn perturb(case: &Case, rng: &mut Rng) -> Case {
    let mut c = case.clone();
    let mut f = |x: f64| x * rng.uniform(0.7, 1.3);
    for i in 0..5 {
        c.robot.mass[i] = f(c.robot.mass[i]);
        c.robot.length[i] = f(c.robot.length[i]);
        c.robot.inertia[i] = f(c.robot.inertia[i]);
        c.control.kp[i] = f(c.control.kp[i]);
        c.control.kv[i] = f(c.control.kv[i]);
    }
    c.robot.gravity = f(c.robot.gravity);
    c.gait.period = f(c.gait.period);
    c.gait.alpha = f(c.gait.alpha);
    let span = f(c.gait.tf - c.gait.t0);
    for i in 0..5 {
        c.robot.com[i] = c.robot.length[i] * rng.uniform(0.2, 0.8);
    }
    c.gait.tf = c.gait.t0 + span;
    c.gait.theta10 += rng.uniform(-0.1, 0.1);
    c.gait.theta1f += rng.uniform(-0.1, 0.1);
    c
}

fn random_state(case: &Case, rng: &mut Rng) -> (Vector5, Vector5, f64) {
    let th = Vector5::from_fn(|_, _| rng.uniform(-PI, PI));
    let dth = Vector5::from_fn(|_, _| rng.uniform(-3.0, 3.0));
    let t = rng.uniform(case.gait.t0, case.gait.tf);
    (th, dth, t)
}

/// Values that depend on the sample and t but not on the state.
struct Common {
    vals: Vec<(usize, f64)>,
}

fn put_vec(v: &mut [f64], off: usize, x: &Vector5) {
    for i in 0..5 {
        v[off + i] = x[i];
    }
}

fn put_mat(v: &mut [f64], off: usize, m: &Matrix5) {
    for i in 0..5 {
        for j in 0..5 {
            v[off + 5 * i + j] = m[(i, j)];
        }
    }
}

/// Jacobians A (10×10) and B (10×5) of ẋ = f(x, U) at (θeq, 0, U_eq).
fn linearisation(robot: &Robot) -> Option<(Vec<f64>, Vec<f64>)> {
    let qe = gait::theta_eq();
    let ueq = robot.torque_map_inverse() * robot.gravity(&qe);
    let f = |th: &Vector5, dth: &Vector5, u: &Vector5| robot.forward_dynamics(th, dth, u).ok();
    // f(θeq) = 0, so the differences carry no large offset: rounding stays ~ε|A|, and a
    // small step keeps the O(h⁴) truncation of one Richardson level negligible even when
    // M(θ) is ill-conditioned and the high derivatives of M⁻¹ are large.
    let h = 1e-4;
    let central = |dir: usize, step: f64| -> Option<Vector5> {
        let mut tp = qe;
        let mut tm = qe;
        let mut dp = Vector5::zeros();
        let mut dm = Vector5::zeros();
        if dir < 5 {
            tp[dir] += step;
            tm[dir] -= step;
        } else {
            dp[dir - 5] += step;
            dm[dir - 5] -= step;
        }
        Some((f(&tp, &dp, &ueq)? - f(&tm, &dm, &ueq)?) / (2.0 * step))
    };
    let mut a = vec![0.0; 100];
    for k in 0..5 {
        a[10 * k + 5 + k] = 1.0;
    }
    for dir in 0..10 {
        let d1 = central(dir, h)?;
        let d2 = central(dir, h / 2.0)?;
        let r = (d2 * 4.0 - d1) / 3.0;
        for i in 0..5 {
            a[10 * (5 + i) + dir] = r[i];
        }
    }
    let mut b = vec![0.0; 50];
    for j in 0..5 {
        let mut up = ueq;
        let mut um = ueq;
        up[j] += 1.0;
        um[j] -= 1.0;
        let d = (f(&qe, &Vector5::zeros(), &up)? - f(&qe, &Vector5::zeros(), &um)?) / 2.0;
        for i in 0..5 {
            b[5 * (5 + i) + j] = d[i];
        }
    }
    Some((a, b))
}

fn common(
    case: &Case,
    robot: &Robot,
    t: f64,
    s: &Slots,
    lin: &Option<(Vec<f64>, Vec<f64>)>,
) -> Common {
    let mut vals = Vec::new();
    let qe = gait::theta_eq();
    let g0 = robot.gravity(&qe);
    let ueq = robot.torque_map_inverse() * g0;
    vals.push((q("U1eq"), ueq[0]));
    for i in 0..5 {
        vals.push((s.theta_eq + i, qe[i]));
    }
    if let Some((a, b)) = lin {
        vals.extend(a.iter().enumerate().map(|(k, v)| (s.a + k, *v)));
        vals.extend(b.iter().enumerate().map(|(k, v)| (s.b + k, *v)));
    }
    let Ok(red) = gait::reduce(robot, &case.gait) else {
        return Common { vals };
    };
    let cos = (red.omega * t).cos();
    for (n, v) in [
        ("M1", red.m1),
        ("H1", red.h1),
        ("K", red.k),
        ("M2", red.m2),
        ("F", red.f),
        ("f_gravity", red.f_gravity),
        ("f_inertia", red.f_inertia),
        ("Omega", red.omega),
        ("h_t", red.f_gravity * cos),
        ("s_t", red.f_inertia * cos),
    ] {
        vals.push((q(n), v));
    }
    let Ok(cf) = ClosedForm::solve(&red, &case.gait) else {
        return Common { vals };
    };
    if cf.regime() == gait::Regime::Exponential {
        let c = cf.coefficients();
        for (n, v) in [
            ("C1", c.c1),
            ("C2", c.c2),
            ("C3", c.c3),
            ("r1", c.r1),
            ("r2", c.r2),
        ] {
            if let Some(v) = v {
                vals.push((q(n), v));
            }
        }
    } else if let Some(c3) = cf.c3() {
        // C3 = F/(M1 Ω² − H1) is the same particular solution in the oscillatory regime.
        if cf.regime() == gait::Regime::Oscillatory {
            vals.push((q("C3"), c3));
        }
    }
    vals.push((q("theta1"), cf.theta1(t)));
    let (thd, dthd, ddthd) = gait::desired(&cf, &case.gait, t);
    for i in 0..5 {
        vals.push((s.thd + i, thd[i]));
        vals.push((s.dthd + i, dthd[i]));
        vals.push((s.ddthd + i, ddthd[i]));
    }
    // (5): the torque the linearised model (4) needs along θd, and the full model's.
    let m0 = robot.mass_matrix(&qe);
    let p0 = robot.gravity_jacobian(&qe);
    let u_lin = robot.torque_map_inverse() * (m0 * ddthd + p0 * (thd - qe) + g0);
    let u_full = robot.inverse_dynamics(&thd, &dthd, &ddthd);
    for i in 0..5 {
        vals.push((s.u_lin + i, u_lin[i]));
        vals.push((s.u_full + i, u_full[i]));
    }
    Common { vals }
}

fn table(
    case: &Case,
    robot: Option<&Robot>,
    th: &Vector5,
    dth: &Vector5,
    t: f64,
    common: Option<&Common>,
    s: &Slots,
) -> Vec<f64> {
    let reg = Registry::get();
    let mut v = vec![f64::NAN; reg.len()];
    let p = &case.robot;
    for i in 0..5 {
        v[s.mass + i] = p.mass[i];
        v[s.length + i] = p.length[i];
        v[s.com + i] = p.com[i];
        v[s.inertia + i] = p.inertia[i];
        v[s.kp + i] = case.control.kp[i];
        v[s.kv + i] = case.control.kv[i];
    }
    put_vec(&mut v, s.th, th);
    put_vec(&mut v, s.dth, dth);
    for (n, x) in [
        ("g", p.gravity),
        ("t", t),
        ("T", case.gait.period),
        ("alpha", case.gait.alpha),
        ("t0", case.gait.t0),
        ("tf", case.gait.tf),
        ("th10", case.gait.theta10),
        ("th1f", case.gait.theta1f),
        ("pi", PI),
    ] {
        v[q(n)] = x;
    }
    let Some(robot) = robot else { return v };
    if let Some(c) = common {
        for &(k, x) in &c.vals {
            v[k] = x;
        }
    }
    put_mat(&mut v, s.m, &robot.mass_matrix(th));
    for j in 0..5 {
        let hj = robot.coriolis(th, &Vector5::ith(j, 1.0));
        for i in 0..5 {
            v[s.hcoef + 5 * i + j] = hj[i];
        }
    }
    put_vec(&mut v, s.h, &robot.coriolis(th, dth));
    put_vec(&mut v, s.g_vec, &robot.gravity(th));
    put_mat(&mut v, s.dg, &robot.gravity_jacobian(th));
    put_mat(&mut v, s.d, &robot.torque_map());
    let foot = robot.foot(th);
    v[s.foot] = foot[0];
    v[s.foot + 1] = foot[1];
    let jac = robot.foot_jacobian(th);
    for r in 0..2 {
        for c in 0..5 {
            v[s.j + 5 * r + c] = jac[(r, c)];
        }
    }
    // (16)/(17): the computed torque that makes the true model follow (16).
    if v[s.thd].is_finite() {
        let thd = Vector5::from_fn(|i, _| v[s.thd + i]);
        let dthd = Vector5::from_fn(|i, _| v[s.dthd + i]);
        let ddthd = Vector5::from_fn(|i, _| v[s.ddthd + i]);
        let kp = Vector5::from(case.control.kp);
        let kv = Vector5::from(case.control.kv);
        let acc = ddthd - kv.component_mul(&(dth - dthd)) - kp.component_mul(&(th - thd));
        put_vec(&mut v, s.u_ct, &robot.inverse_dynamics(th, dth, &acc));
    }
    v
}

impl ModelTruth {
    /// Samples the points and computes every truth table under every reading.
    pub fn new(case: &Case, opts: &SamplingOptions) -> ModelTruth {
        let s = Slots::get();
        let mut rng = Rng::new(opts.seed);
        let mut samples = vec![case.clone()];
        let mut points = Vec::new();
        for k in 0..opts.case_points {
            let (th, dth, t) = random_state(case, &mut rng);
            let th = if k == 0 { gait::theta_eq() } else { th };
            points.push(Point {
                sample: 0,
                theta: th,
                dtheta: dth,
                t,
            });
        }
        for _ in 0..opts.perturbed {
            let c = perturb(case, &mut rng);
            let (th, dth, t) = random_state(&c, &mut rng);
            points.push(Point {
                sample: samples.len(),
                theta: th,
                dtheta: dth,
                t,
            });
            samples.push(c);
        }
        let all = Reading::all();
        let readings = all
            .iter()
            .map(|r| ReadingInfo::from_label(&r.label()))
            .collect();
        let mut robots = Vec::new();
        let mut tables = Vec::new();
        for r in &all {
            let cases: Vec<Case> = samples.iter().map(|c| c.with_reading(r)).collect();
            let rob: Vec<Option<Robot>> = cases.iter().map(|c| c.robot().ok()).collect();
            let lins: Vec<_> = rob
                .iter()
                .map(|r| r.as_ref().and_then(linearisation))
                .collect();
            let mut rand_t = Vec::with_capacity(points.len());
            let mut eq_t = Vec::with_capacity(points.len());
            for p in &points {
                let c = &cases[p.sample];
                let robot = rob[p.sample].as_ref();
                let com = robot.map(|rb| common(c, rb, p.t, &s, &lins[p.sample]));
                let label = if p.sample == 0 {
                    "case".to_string()
                } else {
                    format!("perturbed #{}", p.sample)
                };
                rand_t.push(TruthTable {
                    values: table(c, robot, &p.theta, &p.dtheta, p.t, com.as_ref(), &s),
                    sample: label.clone(),
                });
                eq_t.push(TruthTable {
                    values: table(
                        c,
                        robot,
                        &gait::theta_eq(),
                        &Vector5::zeros(),
                        p.t,
                        com.as_ref(),
                        &s,
                    ),
                    sample: label,
                });
            }
            robots.push(rob);
            tables.push([rand_t, eq_t]);
        }
        ModelTruth {
            readings,
            points,
            robots,
            tables,
        }
    }
}

impl TruthSource for ModelTruth {
    fn readings(&self) -> &[ReadingInfo] {
        &self.readings
    }
    fn reading(&self, reading: usize) -> Option<Reading> {
        Reading::all().get(reading).copied()
    }
    fn tables(&self, reading: usize, at: At) -> &[TruthTable] {
        // The five-link has no heel-strike points (its claims may not ask for them).
        if at == At::HeelStrike {
            return &[];
        }
        let k = usize::from(at == At::ThetaEq);
        self.tables.get(reading).map_or(&[], |t| &t[k])
    }
    fn closed_loop(&self, reading: usize, at: At, point: usize, u: &[f64]) -> Option<Vec<f64>> {
        let p = self.points.get(point)?;
        let robot = self.robots.get(reading)?.get(p.sample)?.as_ref()?;
        if u.len() != 5 {
            return None;
        }
        let u = Vector5::from_fn(|i, _| u[i]);
        let (th, dth) = match at {
            At::Random => (p.theta, p.dtheta),
            At::ThetaEq => (gait::theta_eq(), Vector5::zeros()),
            At::HeelStrike => return None,
        };
        robot
            .forward_dynamics(&th, &dth, &u)
            .ok()
            .map(|a| a.iter().copied().collect())
    }
}

/// The truth table of `case` (its own reading) at θeq, θ̇ = 0, t = t0.
pub fn equilibrium_table(case: &Case) -> Option<Vec<f64>> {
    let s = Slots::get();
    let robot = case.robot().ok()?;
    let lin = linearisation(&robot);
    let t = case.gait.t0;
    let com = common(case, &robot, t, &s, &lin);
    Some(table(
        case,
        Some(&robot),
        &gait::theta_eq(),
        &Vector5::zeros(),
        t,
        Some(&com),
        &s,
    ))
}
