//! Symbolic consistency checks among the printed equations themselves (no model needed).
//!
//! Each check differentiates printed expressions symbolically (exmex) and compares them with
//! other printed expressions at seeded random points, with the residual and tolerance of
//! [`crate::check`] (difference over the magnitude of the compared objects):
//!
//! * `hij~dMij/dthj` — h_ij = ∂M_ij/∂θ_j. This is the Christoffel coefficient of θ̇_j² in H_i
//!   **because** every printed M_ij depends on θ_i and θ_j only and every M_jj is constant,
//!   which `M_structure` checks: then c_ijj = ∂M_ij/∂θ_j − ½∂M_jj/∂θ_i = ∂M_ij/∂θ_j and all
//!   cross terms vanish.
//! * `Jrc~dh_r/dth_c` — J = ∂h/∂θ for the printed h(θ) of (1) and J(θ) of (2).
//! * `G_integrable` — ∂G_i/∂θ_j = ∂G_j/∂θ_i (G is a gradient), and `Gi~dV/dthi` against the
//!   potential implied by the printed h-geometry (auxiliary `V_geom`).
//! * `Mij=Mji` — symmetry of the printed M; `M_printed_pd` — the paper's "symmetric positive
//!   definite": smallest eigenvalue of the symmetric part of the printed (and corrected) M.
//! * `eqK~d2/dt2(eqJ)` — (10)–(13) against the second time derivatives of (6)–(9), with θ1,d a
//!   function of t: d²e/dt² = e_tt + 2e_tx ẋ + e_xx ẋ² + e_x ẍ, x = θ1,d.
//! * `eq15~eq14`, `eq15_bc0`, `eq15_bcf`, `r1~eq14`, `r2~eq14` — the printed (15) with its
//!   printed constants substituted into the printed (14) (with the printed h(t), s(t)) and its
//!   boundary conditions, with M1, H1, K, M2, ∂G5/∂θ5 free random numbers (M1 H1 < 0,
//!   t0 = 0 as the printed constants assume); also with the corrected expressions
//!   (`... (corrected)`) where the data gives them.

use crate::Ledger;
use crate::check::{Status, TINY, TOLERANCE};
use crate::data::{Body, Claim};
use crate::eval::{Binder, Definitions, Printed};
use crate::expr::Expr;
use crate::registry::Registry;
use crate::report::ConsistencyResult;
use crate::rng::Rng;

/// Number of random points of every consistency check.
pub const POINTS: usize = 64;
const SEED: u64 = 0x5EED_C0DE;

fn result(id: String, what: String, diff: f64, scale: f64, ok_points: usize) -> ConsistencyResult {
    let residual = if ok_points == 0 {
        f64::MAX
    } else {
        (diff / scale.max(TINY)).min(f64::MAX)
    };
    let status = if ok_points > 0 && residual <= TOLERANCE {
        Status::Holds
    } else {
        Status::Fails
    };
    ConsistencyResult {
        id,
        what,
        status,
        residual,
    }
}

/// A random environment: robot and gait parameters, state, time, and free values for the
/// reduced-model constants.
pub fn random_env(rng: &mut Rng) -> Vec<f64> {
    let reg = Registry::get();
    let mut env = vec![f64::NAN; reg.len()];
    let mut set = |n: &str, v: f64| {
        if let Some(q) = reg.quantity(n) {
            env[q] = v;
        }
    };
    for i in 1..=5 {
        let l = rng.uniform(0.2, 0.6);
        set(&format!("m{i}"), rng.uniform(1.0, 30.0));
        set(&format!("l{i}"), l);
        set(&format!("k{i}"), l * rng.uniform(0.1, 0.9));
        set(&format!("I{i}"), rng.uniform(0.05, 0.3));
        set(&format!("th{i}"), rng.uniform(-3.0, 3.0));
        set(&format!("dth{i}"), rng.uniform(-3.0, 3.0));
        set(&format!("kp{i}"), rng.uniform(50.0, 150.0));
        set(&format!("kv{i}"), rng.uniform(10.0, 30.0));
    }
    let tf = rng.uniform(0.7, 1.3);
    set("g", rng.uniform(7.0, 12.0));
    set("T", rng.uniform(0.7, 1.3));
    set("tf", tf);
    set("t0", 0.0);
    set("t", rng.uniform(0.0, tf));
    set("alpha", rng.uniform(0.1, 0.5));
    set("th10", rng.uniform(1.2, 1.6));
    set("th1f", rng.uniform(1.5, 1.9));
    set("pi", std::f64::consts::PI);
    set("M1", rng.uniform(0.5, 5.0));
    set("H1", rng.uniform(-60.0, -5.0));
    set("K", rng.uniform(-20.0, 20.0));
    set("M2", rng.uniform(-2.0, 2.0));
    set("U1eq", 0.0);
    for j in 1..=5 {
        set(&format!("dG{j}_dth{j}"), rng.uniform(-40.0, -1.0));
    }
    set("th1d", rng.uniform(1.0, 2.0));
    set("dth1d", rng.uniform(-2.0, 2.0));
    set("ddth1d", rng.uniform(-10.0, 10.0));
    env
}

fn claim_for<'a>(claims: &'a [Claim], target: &str) -> Option<&'a Expr> {
    let q = Registry::get().quantity(target)?;
    claims.iter().find_map(|c| match &c.printed {
        Body::Entries(es) => c
            .target
            .entries
            .iter()
            .position(|&x| x == q)
            .map(|k| &es[k]),
        Body::Matrix(_) => None,
    })
}

fn envs() -> Vec<Vec<f64>> {
    let mut rng = Rng::new(SEED);
    (0..POINTS).map(|_| random_env(&mut rng)).collect()
}

/// A comparison: id, description, and a function giving both sides at a point.
type Pair<'a> = (String, String, Box<dyn Fn(&[f64]) -> (f64, f64) + 'a>);

/// Compares pairs (a, b) of expressions at every point; one result per pair with a common
/// scale (the largest magnitude of any compared value at any point).
fn compare_pairs(envs: &[Vec<f64>], pairs: Vec<Pair<'_>>) -> Vec<ConsistencyResult> {
    let mut scale = 0.0f64;
    let mut diffs = vec![0.0f64; pairs.len()];
    for env in envs {
        for (k, (_, _, f)) in pairs.iter().enumerate() {
            let (a, b) = f(env);
            if a.is_finite() {
                scale = scale.max(a.abs());
            }
            if b.is_finite() {
                scale = scale.max(b.abs());
            }
            let d = if a.is_finite() && b.is_finite() {
                (a - b).abs()
            } else {
                f64::INFINITY
            };
            diffs[k] = diffs[k].max(d);
        }
    }
    pairs
        .into_iter()
        .zip(diffs)
        .map(|((id, what, _), d)| result(id, what, d, scale, envs.len()))
        .collect()
}

fn partial_or_zero(e: &Expr, q: Option<usize>) -> Option<Expr> {
    match q {
        None => None,
        Some(q) => e.partial(q).ok().flatten(),
    }
}

fn ev(e: &Option<Expr>, env: &[f64]) -> f64 {
    e.as_ref().map_or(0.0, |e| e.eval(env))
}

/// Runs every consistency check that the ledger's claims make possible.
pub fn run(ledger: &Ledger) -> Vec<ConsistencyResult> {
    let claims = ledger.claims();
    let reg = Registry::get();
    let envs = envs();
    let mut out = Vec::new();
    let qn = |n: &str| reg.quantity(n);

    // h_ij against ∂M_ij/∂θ_j, and the structure that makes this the right comparison.
    let mut pairs: Vec<Pair> = Vec::new();
    let mut structure_diff = 0.0f64;
    let mut structure_scale = 0.0f64;
    let mut violations: Vec<String> = Vec::new();
    let mut structure_seen = false;
    for i in 1..=5 {
        for j in 1..=5 {
            let (Some(m), Some(h)) = (
                claim_for(claims, &format!("M{i}{j}")),
                claim_for(claims, &format!("h{i}{j}")),
            ) else {
                continue;
            };
            structure_seen = true;
            for env in &envs {
                structure_scale = structure_scale.max(m.eval(env).abs());
            }
            for k in 1..=5 {
                let must_vanish = if i == j { true } else { k != i && k != j };
                if !must_vanish {
                    continue;
                }
                if let Some(d) = partial_or_zero(m, qn(&format!("th{k}"))) {
                    let worst = envs.iter().map(|e| d.eval(e).abs()).fold(0.0f64, f64::max);
                    if worst > 0.0 {
                        violations.push(format!("M{i}{j} depends on θ{k}"));
                    }
                    structure_diff = structure_diff.max(worst);
                }
            }
            let dm = partial_or_zero(m, qn(&format!("th{j}")));
            let h = h.clone();
            pairs.push((
                format!("h{i}{j}~dM{i}{j}/dth{j}"),
                format!("printed h{i}{j} vs ∂(printed M{i}{j})/∂θ{j}"),
                Box::new(move |e: &[f64]| (h.eval(e), ev(&dm, e))),
            ));
        }
    }
    out.extend(compare_pairs(&envs, pairs));
    if structure_seen {
        let mut what = "printed M_ij depends on θi, θj only and M_jj is constant (what makes h_ij = ∂M_ij/∂θ_j the coefficient of θ̇_j² in H_i)".to_string();
        if !violations.is_empty() {
            what.push_str(&format!("; violated: {}", violations.join(", ")));
        }
        out.push(result(
            "M_structure".into(),
            what,
            structure_diff,
            structure_scale,
            envs.len(),
        ));
    }

    // J against ∂h/∂θ.
    let mut pairs: Vec<Pair> = Vec::new();
    for (r, row) in [(1, "foot_x"), (2, "foot_y")] {
        let Some(h) = claim_for(claims, row) else {
            continue;
        };
        for c in 1..=5 {
            let Some(j) = claim_for(claims, &format!("J{r}{c}")) else {
                continue;
            };
            let dh = partial_or_zero(h, qn(&format!("th{c}")));
            let j = j.clone();
            pairs.push((
                format!("J{r}{c}~dh{r}/dth{c}"),
                format!("printed J{r}{c} vs ∂(printed h row {r})/∂θ{c}"),
                Box::new(move |e: &[f64]| (j.eval(e), ev(&dh, e))),
            ));
        }
    }
    out.extend(compare_pairs(&envs, pairs));

    // G integrability and G against ∂V/∂θ.
    let gs: Vec<Option<&Expr>> = (1..=5)
        .map(|i| claim_for(claims, &format!("G{i}")))
        .collect();
    if gs.iter().all(Option::is_some) {
        let mut pairs: Vec<Pair> = Vec::new();
        for i in 1..=5 {
            for j in (i + 1)..=5 {
                let (Some(gi), Some(gj)) = (gs[i - 1], gs[j - 1]) else {
                    continue;
                };
                let a = partial_or_zero(gi, qn(&format!("th{j}")));
                let b = partial_or_zero(gj, qn(&format!("th{i}")));
                pairs.push((
                    format!("dG{i}/dth{j}=dG{j}/dth{i}"),
                    format!("integrability of the printed G: ∂G{i}/∂θ{j} vs ∂G{j}/∂θ{i}"),
                    Box::new(move |e: &[f64]| (ev(&a, e), ev(&b, e))),
                ));
            }
        }
        let res = compare_pairs(&envs, pairs);
        let worst = res.iter().map(|r| r.residual).fold(0.0f64, f64::max);
        out.push(ConsistencyResult {
            id: "G_integrable".into(),
            what: "∂G_i/∂θ_j = ∂G_j/∂θ_i for all i < j (printed G is a gradient)".into(),
            status: if res.iter().all(|r| r.status == Status::Holds) {
                Status::Holds
            } else {
                Status::Fails
            },
            residual: worst,
        });
    }
    if let Some(v) = ledger
        .auxiliary()
        .iter()
        .find(|a| a.id == "V_geom")
        .and_then(|a| a.scalar())
    {
        let mut pairs: Vec<Pair> = Vec::new();
        for (i, g) in gs.iter().enumerate() {
            let Some(g) = g else { continue };
            let dv = partial_or_zero(v, qn(&format!("th{}", i + 1)));
            let g = (*g).clone();
            pairs.push((
                format!("G{}~dV/dth{}", i + 1, i + 1),
                format!(
                    "printed G{} vs ∂V/∂θ{} of the potential implied by the printed h(θ) geometry",
                    i + 1,
                    i + 1
                ),
                Box::new(move |e: &[f64]| (g.eval(e), ev(&dv, e))),
            ));
        }
        out.extend(compare_pairs(&envs, pairs));
    }

    // Symmetry of M.
    let mut pairs: Vec<Pair> = Vec::new();
    for i in 1..=5 {
        for j in (i + 1)..=5 {
            let (Some(a), Some(b)) = (
                claim_for(claims, &format!("M{i}{j}")),
                claim_for(claims, &format!("M{j}{i}")),
            ) else {
                continue;
            };
            let (a, b) = (a.clone(), b.clone());
            pairs.push((
                format!("M{i}{j}=M{j}{i}"),
                format!("symmetry of the printed M: M{i}{j} vs M{j}{i}"),
                Box::new(move |e: &[f64]| (a.eval(e), b.eval(e))),
            ));
        }
    }
    out.extend(compare_pairs(&envs, pairs));

    out.extend(positive_definite(claims, &envs));
    out.extend(second_derivatives(claims, &envs));
    out.extend(closed_form(ledger, &envs, false));
    out.extend(closed_form(ledger, &envs, true));
    out
}

/// "M(θ) is the symmetric positive definite inertia matrix": the smallest eigenvalue of the
/// symmetric part of the printed M (and of the corrected M) over the points, relative to the
/// largest |M_ij|; the check holds if it is positive everywhere (residual = how far below
/// zero it goes, 0 if it never does).
fn positive_definite(claims: &[Claim], envs: &[Vec<f64>]) -> Vec<ConsistencyResult> {
    let mut out = Vec::new();
    for corrected in [false, true] {
        let mut entries = Vec::new();
        let mut any_corr = false;
        for i in 1..=5 {
            for j in 1..=5 {
                let Some(q) = Registry::get().quantity(&format!("M{i}{j}")) else {
                    return out;
                };
                let found = claims
                    .iter()
                    .find_map(|c| match (&c.printed, &c.corrected) {
                        (Body::Entries(p), corr) if c.target.entries == [q] => {
                            match (corrected, corr) {
                                (true, Some(Body::Entries(k))) => {
                                    any_corr = true;
                                    k.first().cloned()
                                }
                                _ => p.first().cloned(),
                            }
                        }
                        _ => None,
                    });
                let Some(e) = found else { return out };
                entries.push(e);
            }
        }
        if corrected && !any_corr {
            continue;
        }
        let mut worst = f64::INFINITY;
        let mut scale = 0.0f64;
        for env in envs {
            let m = nalgebra::DMatrix::from_fn(5, 5, |r, c| entries[5 * r + c].eval(env));
            scale = scale.max(m.amax());
            let sym = (&m + m.transpose()) * 0.5;
            worst = worst.min(sym.symmetric_eigenvalues().min());
        }
        let residual = if worst > 0.0 {
            0.0
        } else {
            (-worst / scale.max(TINY)).min(f64::MAX)
        };
        let status = if worst > 0.0 {
            Status::Holds
        } else {
            Status::Fails
        };
        let suffix = if corrected { " (corrected)" } else { "" };
        out.push(ConsistencyResult {
            id: format!("M_printed_pd{suffix}"),
            what: format!(
                "symmetric part of the {} M positive definite at every point (smallest eigenvalue {worst:.3e})",
                if corrected { "corrected" } else { "printed" }
            ),
            status,
            residual,
        });
    }
    out
}

/// (10)–(13) against d²/dt² of (6)–(9).
fn second_derivatives(claims: &[Claim], envs: &[Vec<f64>]) -> Vec<ConsistencyResult> {
    let reg = Registry::get();
    let (Some(x), Some(dx), Some(ddx), Some(t)) = (
        reg.quantity("th1d"),
        reg.quantity("dth1d"),
        reg.quantity("ddth1d"),
        reg.quantity("t"),
    ) else {
        return Vec::new();
    };
    let id_of = |target: &str| {
        reg.quantity(target).and_then(|q| {
            claims
                .iter()
                .find(|c| c.target.entries == [q])
                .map(|c| c.id.clone())
        })
    };
    let mut pairs: Vec<Pair> = Vec::new();
    for k in 2..=5 {
        let (Some(pos), Some(acc)) = (
            claim_for(claims, &format!("th{k}d")),
            claim_for(claims, &format!("ddth{k}d")),
        ) else {
            continue;
        };
        let (Some(pid), Some(aid)) = (id_of(&format!("th{k}d")), id_of(&format!("ddth{k}d")))
        else {
            continue;
        };
        let e_t = pos.partial(t).ok().flatten();
        let e_x = pos.partial(x).ok().flatten();
        let e_tt = e_t.as_ref().and_then(|e| e.partial(t).ok().flatten());
        let e_tx = e_t.as_ref().and_then(|e| e.partial(x).ok().flatten());
        let e_xx = e_x.as_ref().and_then(|e| e.partial(x).ok().flatten());
        let acc = acc.clone();
        pairs.push((
            format!("{aid}~d2/dt2({pid})"),
            format!("printed ({aid}) vs the second time derivative of the printed ({pid}), θ1,d = θ1,d(t)"),
            Box::new(move |e: &[f64]| {
                let d2 = ev(&e_tt, e) + 2.0 * ev(&e_tx, e) * e[dx] + ev(&e_xx, e) * e[dx] * e[dx] + ev(&e_x, e) * e[ddx];
                (acc.eval(e), d2)
            }),
        ));
    }
    compare_pairs(envs, pairs)
}

/// (15) with its constants against (14) and the boundary conditions.
fn closed_form(ledger: &Ledger, envs: &[Vec<f64>], corrected: bool) -> Vec<ConsistencyResult> {
    let reg = Registry::get();
    let claims = ledger.claims();
    let find = |id: &str| claims.iter().find(|c| c.id == id);
    let Some(eq15) = find("eq15") else {
        return Vec::new();
    };
    let Body::Entries(es) = &eq15.printed else {
        return Vec::new();
    };
    let Some(theta) = es.first() else {
        return Vec::new();
    };
    let (Some(t), Some(t0), Some(tf), Some(th10), Some(th1f)) = (
        reg.quantity("t"),
        reg.quantity("t0"),
        reg.quantity("tf"),
        reg.quantity("th10"),
        reg.quantity("th1f"),
    ) else {
        return Vec::new();
    };
    // Which constants, and with which definitions.
    let consts = ["C1", "C2", "C3", "r1", "r2", "h_t", "s_t"];
    let defs = if corrected {
        let mut any = false;
        let mut m: Vec<Claim> = Vec::new();
        for c in claims {
            let mut c2 = c.clone();
            if consts.contains(&c.id.as_str())
                && let Some(b) = &c.corrected
            {
                c2.printed = b.clone();
                any = true;
            }
            m.push(c2);
        }
        if !any {
            return Vec::new();
        }
        Definitions::build(&m, Registry::five_link())
    } else {
        ledger.definitions().clone()
    };
    let printed: Vec<usize> = consts.iter().filter_map(|n| reg.quantity(n)).collect();
    if printed.iter().any(|&q| !defs.has(q)) {
        return Vec::new();
    }
    let Some(d2) = theta
        .partial(t)
        .ok()
        .flatten()
        .and_then(|e| e.partial(t).ok().flatten())
    else {
        return Vec::new();
    };
    let suffix = if corrected { " (corrected)" } else { "" };
    let name = |s: &str| format!("{s}{suffix}");
    let mut ode = (0.0f64, 0.0f64);
    let mut bc0 = (0.0f64, 0.0f64);
    let mut bcf = (0.0f64, 0.0f64);
    let mut r1c = (0.0f64, 0.0f64);
    let mut r2c = (0.0f64, 0.0f64);
    let q = |n: &str| reg.quantity(n).unwrap_or(0);
    for env in envs {
        let mut e = env.clone();
        e[t0] = 0.0;
        let b = Binder {
            defs: &defs,
            printed: Printed::Only(&printed),
            env: &e,
        };
        let (m1, h1, k) = (e[q("M1")], e[q("H1")], e[q("K")]);
        let th = b.expr(theta);
        let dd = b.expr(&d2);
        let (ht, st) = (b.value(q("h_t")), b.value(q("s_t")));
        let terms = [m1 * dd, h1 * th, k, ht, st];
        let res = terms.iter().sum::<f64>();
        upd(
            &mut ode,
            res,
            terms.iter().map(|v| v.abs()).fold(0.0, f64::max),
        );
        for (tt, target, acc) in [(e[t0], e[th10], &mut bc0), (e[tf], e[th1f], &mut bcf)] {
            let mut e2 = e.clone();
            e2[t] = tt;
            let v = Binder {
                defs: &defs,
                printed: Printed::Only(&printed),
                env: &e2,
            }
            .expr(theta);
            upd(acc, v - target, v.abs().max(target.abs()));
        }
        for (rn, acc) in [("r1", &mut r1c), ("r2", &mut r2c)] {
            let r = b.value(q(rn));
            upd(acc, m1 * r * r + h1, (m1 * r * r).abs().max(h1.abs()));
        }
    }
    let n = envs.len();
    vec![
        result(name("eq15~eq14"), "printed (15) with its printed C1, C2, C3, r1, r2 substituted into (14) with the printed h(t), s(t)".into(), ode.0, ode.1, n),
        result(name("eq15_bc0"), "printed (15) at t0 = 0 vs θ10".into(), bc0.0, bc0.1, n),
        result(name("eq15_bcf"), "printed (15) at tf vs θ1f".into(), bcf.0, bcf.1, n),
        result(name("r1~eq14"), "printed r1 solves the characteristic equation M1 r² + H1 = 0 of (14)".into(), r1c.0, r1c.1, n),
        result(name("r2~eq14"), "printed r2 solves M1 r² + H1 = 0".into(), r2c.0, r2c.1, n),
    ]
}

fn upd(acc: &mut (f64, f64), diff: f64, scale: f64) {
    acc.0 = acc.0.max(if diff.is_finite() {
        diff.abs()
    } else {
        f64::INFINITY
    });
    if scale.is_finite() {
        acc.1 = acc.1.max(scale);
    }
}
