//! The tool's own checks on a robot file's model, before its claims are judged: the general
//! model (`model::tree::Model`) against automatic differentiation of L = T − V
//! (`model::tree::ad::Lagrangian`, an independent route) and its invariants; for a robot with
//! a `[walking]` table, the impact map's conservation laws (`walk::Walker::impact_and_swap`).
//! Each is a `checks` row: pass when `value ≤ limit`.

use ledger::rng::Rng;
use model::spec::RobotSpec;
use model::tree::Model;
use model::tree::ad::Lagrangian;
use nalgebra::{DMatrix, DVector};

use super::own_checks::row;
use crate::summary::CheckRow;

/// Random states of an n-coordinate robot: angles anywhere on the circle, rates in ±3 rad/s
/// (seeded, reproducible).
fn states(seed: u64, n: usize, count: usize) -> Vec<(DVector<f64>, DVector<f64>)> {
    let mut rng = Rng::new(seed);
    (0..count)
        .map(|_| {
            let q = DVector::from_fn(n, |_, _| {
                rng.uniform(-std::f64::consts::PI, std::f64::consts::PI)
            });
            let dq = DVector::from_fn(n, |_, _| rng.uniform(-3.0, 3.0));
            (q, dq)
        })
        .collect()
}

fn amax_m(m: &DMatrix<f64>) -> f64 {
    m.amax()
}

fn rel(a: f64, scale: f64) -> f64 {
    a / scale.max(f64::MIN_POSITIVE)
}

/// The model checks at 64 random states: M, H = C q̇ and G of the general model against AD
/// (relative), M symmetric and positive definite, Ṁ − 2C skew-symmetric. A model that cannot
/// be built from the file is one failing row.
pub fn model_checks(spec: &RobotSpec) -> Vec<CheckRow> {
    let (Ok(model), Ok(ad)) = (Model::new(spec), Lagrangian::new(spec)) else {
        return vec![row("model.valid", f64::NAN, 0.0)];
    };
    let n = model.dof();
    let (mut vs_ad, mut sym, mut skew) = (0.0_f64, 0.0_f64, 0.0_f64);
    let mut not_pd = 0usize;
    let mut failed = false;
    for (q, dq) in states(0x5eed_0101, n, 64) {
        let terms = (|| {
            let m = model.mass_matrix(&q).ok()?;
            let h = model.coriolis(&q, &dq).ok()?;
            let g = model.gravity(&q).ok()?;
            let c = model.coriolis_matrix(&q, &dq).ok()?;
            let m_ad = ad.mass_matrix(&q).ok()?;
            let h_ad = ad.coriolis(&q, &dq).ok()?;
            let g_ad = ad.gravity(&q).ok()?;
            let dm_ad = ad.mass_matrix_derivative(&q, &dq).ok()?;
            Some((m, h, g, c, m_ad, h_ad, g_ad, dm_ad))
        })();
        let Some((m, h, g, c, m_ad, h_ad, g_ad, dm_ad)) = terms else {
            failed = true;
            continue;
        };
        let scale_m = amax_m(&m);
        vs_ad = vs_ad
            .max(rel(amax_m(&(&m - &m_ad)), scale_m))
            .max(rel((&h - &h_ad).amax(), h.amax().max(scale_m)))
            .max(rel((&g - &g_ad).amax(), g.amax().max(1.0)));
        sym = sym.max(rel(amax_m(&(&m - m.transpose())), scale_m));
        if m.clone().cholesky().is_none() {
            not_pd += 1;
        }
        let nmat = &dm_ad - 2.0 * &c;
        skew = skew.max(rel(
            amax_m(&(&nmat + nmat.transpose())),
            scale_m * dq.amax().max(1.0),
        ));
    }
    if failed {
        return vec![row("model.valid", f64::NAN, 0.0)];
    }
    vec![
        // Two routes that round differently on sums of a few products: ~1e-15 relative;
        // 1e-12 leaves room for robots of a dozen links.
        row("model.general_vs_ad", vs_ad, 1e-12),
        // M is assembled symmetric by construction: exact (the limit is the summary's zero
        // floor).
        row("model.mass_symmetric", sym, 1e-12),
        row("model.mass_not_positive_definite", not_pd as f64, 0.0),
        // Ṁ by AD against 2C from the Christoffel symbols: rounding, ~1e-15 relative.
        row("model.mdot_minus_2c_skew", skew, 1e-12),
    ]
}

/// The impact map at 32 random pre-impact states (the impact law and its checks hold at any
/// configuration, on the ground or not): angular momentum about the new stance contact
/// conserved through impact and swap (relative to max(|L|, 1)), the striking point at rest
/// after the impact, and no kinetic energy gained.
pub fn impact_checks(spec: &RobotSpec) -> Vec<CheckRow> {
    let Ok(walker) = walk::walker(spec, None) else {
        return vec![row("walking.impact.computed", f64::NAN, 0.0)];
    };
    let n = spec.dof();
    let (mut momentum, mut constraint, mut gain) = (0.0_f64, 0.0_f64, 0.0_f64);
    let mut failed = false;
    for (q, dq) in states(0x5eed_0102, n, 32) {
        let pre: Vec<f64> = q.iter().chain(dq.iter()).copied().collect();
        match walker.impact_and_swap(&pre) {
            Ok((_, _, c)) => {
                momentum = momentum.max(c.momentum_error / c.momentum.max(1.0));
                constraint = constraint.max(c.constraint_residual);
                gain = gain.max(-c.energy_lost);
            }
            Err(_) => failed = true,
        }
    }
    if failed {
        // f64::max drops NaN: a state where the impact could not be computed fails here.
        momentum = f64::NAN;
    }
    vec![
        // Rounding of sums of ~10 terms of the KKT solve and the swap (walk's own tests).
        row("walking.impact.momentum", momentum, 1e-12),
        row("walking.impact.constraint", constraint, 1e-12),
        // A plastic impact loses energy: −ΔT ≤ rounding of T.
        row("walking.impact.energy_gain", gain.max(0.0), 1e-12),
    ]
}
