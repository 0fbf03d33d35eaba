//! A robot's periodic passive gait, reproduced from a published one (a derivation's `[cycle]`,
//! `ledger::paper::CycleReference`): the fixed point of the step-to-step map found by Newton's
//! method from the published state scaled by `guess_scale`, its Floquet multipliers, and a
//! passive walk of several steps from it — with its own checks, its table and the data of the
//! walking figures (passive walk, limit cycle, multipliers).

use ledger::paper::CycleReference;
use model::spec::RobotSpec;
use serde::Serialize;
use walk::Dynamics as _;

use crate::document::{Cell, Emphasis, Table, number};
use crate::figures::{self, Figure, FigureError};
use crate::pipeline::own_checks::row;
use crate::summary::CheckRow;

/// Steps of the passive walk drawn in the stick figure.
pub const STEPS: usize = 4;

/// A robot's periodic gait and a walk along it.
#[derive(Clone, Debug, Serialize)]
pub struct RobotCycle {
    /// The fixed point x* (post-impact q then q̇, the file's order).
    pub fixed_point: Vec<f64>,
    /// The published state it is compared with.
    pub published: Vec<f64>,
    /// Decimals as published.
    pub decimals: u32,
    /// Where it is published.
    pub source: String,
    /// Newton's method started from the published state times this.
    pub guess_scale: f64,
    /// max |x* − published|.
    pub published_difference: f64,
    /// The step period, s.
    pub period: f64,
    /// max |P(x*) − x*|.
    pub residual: f64,
    /// Newton iterations.
    pub iterations: usize,
    /// Floquet multipliers [re, im], by decreasing modulus.
    pub multipliers: Vec<[f64; 2]>,
    /// Their moduli.
    pub multiplier_moduli: Vec<f64>,
    /// Every |λ| < 1.
    pub stable: bool,
    /// Energy lost per step at x*, J.
    pub energy_lost: f64,
    /// Step length (swing point ahead of the stance contact at heel strike), m.
    pub step_length: f64,
    /// Largest relative angular-momentum error of the walk's impacts.
    pub momentum_error: f64,
    /// Largest |P^k(x*) − x*| over the walk's steps.
    pub walk_drift: f64,
    /// The ground slope, rad.
    pub slope: f64,
    /// The walk: per step, (t, state) samples from its start to heel strike (pre-impact) —
    /// not serialised.
    #[serde(skip)]
    pub trajectories: Vec<Vec<(f64, Vec<f64>)>>,
    /// Post-impact state after each step — not serialised.
    #[serde(skip)]
    pub posts: Vec<Vec<f64>>,
    /// The coordinate names, file order — not serialised.
    #[serde(skip)]
    pub coordinates: Vec<String>,
    /// The robot's name — not serialised.
    #[serde(skip)]
    pub robot: String,
}

/// Why the cycle could not be computed.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// The walking layer (no `[walking]` table, no heel strike, Newton did not converge, ...).
    #[error("{0}")]
    Walk(#[from] walk::Error),
    /// The published state does not fit the robot.
    #[error("cycle.published has {found} numbers; the robot's state has {expected} (q then q̇)")]
    Length {
        /// 2 × the robot's coordinates.
        expected: usize,
        /// The published state's length.
        found: usize,
    },
}

fn max_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(p, q)| (p - q).abs())
        .fold(0.0, f64::max)
}

/// The periodic gait of `spec` near `reference` (see the module docs).
pub fn robot_cycle(spec: &RobotSpec, reference: &CycleReference) -> Result<RobotCycle, Error> {
    let mut walker = walk::walker(spec, None)?;
    let n = walker.model.dof();
    if reference.published.len() != 2 * n {
        return Err(Error::Length {
            expected: 2 * n,
            found: reference.published.len(),
        });
    }
    let guess: Vec<f64> = reference
        .published
        .iter()
        .map(|v| reference.guess_scale * v)
        .collect();
    let cycle = walk::find_cycle(&walker, &guess, &walk::CycleOptions::default())?;
    walker.options.record = true;
    // Five samples per integration step: DOP853 takes ~26 steps per walking step, too few
    // for a smooth limit cycle on their own (~130 points per step this way).
    walker.options.samples_per_step = 5;
    let walked = walker.walk(&cycle.fixed_point, STEPS);
    if let Some(e) = walked.stopped {
        return Err(e.into());
    }
    let x = &cycle.fixed_point;
    let first = &walked.steps[0];
    let strike = walker.model.swing_point(&first.pre[..n]);
    Ok(RobotCycle {
        published_difference: max_diff(x, &reference.published),
        published: reference.published.clone(),
        decimals: reference.decimals,
        source: reference.source.clone(),
        guess_scale: reference.guess_scale,
        period: cycle.period,
        residual: cycle.residual,
        iterations: cycle.iterations,
        multipliers: cycle.multipliers.iter().map(|z| [z.re, z.im]).collect(),
        multiplier_moduli: cycle.multipliers.iter().map(|z| z.abs()).collect(),
        stable: cycle.stable,
        energy_lost: first.impact.energy_lost,
        step_length: walker.ground.ahead(strike),
        momentum_error: walked
            .steps
            .iter()
            .map(|s| s.checks.momentum_error / s.checks.momentum.max(1.0))
            .fold(0.0, f64::max),
        walk_drift: walked
            .steps
            .iter()
            .map(|s| max_diff(&s.post, x))
            .fold(0.0, f64::max),
        trajectories: walked.steps.iter().map(|s| s.trajectory.clone()).collect(),
        posts: walked.steps.iter().map(|s| s.post.clone()).collect(),
        slope: walker.ground.slope,
        coordinates: spec.coordinates().iter().map(|c| c.to_string()).collect(),
        robot: spec.name.clone(),
        fixed_point: cycle.fixed_point,
    })
}

impl RobotCycle {
    /// Half a unit of the published state's last decimal (its rounding), plus 1e-9 for the
    /// fixed point's own accuracy (the map's residual is ≤ 1e-10).
    pub fn published_limit(&self) -> f64 {
        0.5 * 10f64.powi(-(self.decimals as i32)) + 1e-9
    }

    /// The own checks: the published fixed point, the map's residual, the walk's impacts.
    pub fn checks(&self) -> Vec<CheckRow> {
        vec![
            row(
                "walking.cycle.published_fixed_point",
                self.published_difference,
                self.published_limit(),
            ),
            // Newton stops at 1e-10 in the map (walk::CycleOptions::default).
            row("walking.cycle.map_residual", self.residual, 1e-10),
            // Rounding of sums of ~10 terms (see walk's tests).
            row("walking.cycle.impact_momentum", self.momentum_error, 1e-12),
        ]
    }

    /// The paragraph of the report's walking section.
    pub fn paragraph(&self) -> String {
        format!(
            "From a guess {} away from the published post-impact state ({}) Newton's method finds the periodic passive gait in {} iterations, |P(x) − x| = {}, within {} of the published {} decimals; period {} s, step length {} m, largest Floquet multiplier |λ| = {}: {}.",
            guess_text(self),
            self.source,
            self.iterations,
            number(self.residual),
            number(self.published_difference),
            self.decimals,
            number(self.period),
            number(self.step_length),
            number(self.multiplier_moduli.first().copied().unwrap_or(f64::NAN)),
            if self.stable { "stable" } else { "unstable" }
        )
    }

    /// The table: fixed point beside the published state, period, step, multipliers.
    pub fn table(&self) -> Table {
        let n = self.coordinates.len();
        let names: Vec<String> = self
            .coordinates
            .iter()
            .cloned()
            .chain(self.coordinates.iter().map(|c| format!("d{c}")))
            .collect();
        let dash = || Cell::Number("—".into());
        let mut rows: Vec<Vec<Cell>> = self
            .fixed_point
            .iter()
            .zip(&self.published)
            .zip(&names)
            .map(|((x, p), name)| {
                // The published state with its own decimals, the computed one with two more.
                let d = self.decimals as usize;
                vec![
                    Cell::Text(format!("post-impact {name}")),
                    Cell::Number(fixed(*x, d + 2)),
                    Cell::Number(fixed(*p, d)),
                ]
            })
            .collect();
        debug_assert_eq!(rows.len(), 2 * n);
        for (what, v) in [
            ("period (s)", self.period),
            ("step length (m)", self.step_length),
            ("energy lost per step (J)", self.energy_lost),
        ] {
            rows.push(vec![Cell::Text(what.into()), num(v), dash()]);
        }
        for (k, (z, r)) in self
            .multipliers
            .iter()
            .zip(&self.multiplier_moduli)
            .enumerate()
        {
            rows.push(vec![
                Cell::Text(format!("multiplier λ{} (re, im; |λ|)", k + 1)),
                Cell::Number(format!(
                    "{}, {}; {}",
                    number(z[0]),
                    number(z[1]),
                    number(*r)
                )),
                dash(),
            ]);
        }
        rows.push(vec![
            Cell::Text("verdict".into()),
            Cell::Verdict {
                word: if self.stable { "stable" } else { "unstable" }.into(),
                ok: self.stable,
                emphasis: Emphasis::Always,
            },
            dash(),
        ]);
        Table {
            id: "walking-cycle",
            heading: "The periodic passive gait",
            empty: "",
            header: &["quantity", "computed", "published"],
            rows,
        }
    }

    /// The walking figures: a passive walk of [`STEPS`] steps, the limit cycle, the Floquet
    /// multipliers against the unit circle.
    pub fn figures(&self, spec: &RobotSpec) -> Vec<Result<Figure, FigureError>> {
        vec![
            figures::passive_walk(&self.walk_input(spec)),
            figures::limit_cycle(&self.cycle_input()),
            figures::floquet(&figures::FloquetInput {
                robot: self.robot.clone(),
                multipliers: self.multipliers.iter().map(|z| (z[0], z[1])).collect(),
            }),
        ]
    }

    /// Stick figures of the walk: four postures per step, every link from its joint to its
    /// far end, in world coordinates (each step's stance contact where the previous step
    /// struck).
    fn walk_input(&self, spec: &RobotSpec) -> figures::PassiveWalkInput {
        let dynamics = walk::RobotDynamics::new(spec).ok();
        let mut steps = Vec::new();
        let mut strikes = Vec::new();
        let mut origin = [0.0, 0.0];
        if let Some(d) = dynamics {
            let n = d.dof();
            for traj in &self.trajectories {
                let Some(t_end) = traj.last().map(|(t, _)| *t) else {
                    continue;
                };
                let mut poses = Vec::new();
                let per_step = 4;
                for k in 0..per_step {
                    // The sample nearest to k/per_step of the step.
                    let target = t_end * k as f64 / per_step as f64;
                    let Some((_, x)) = traj
                        .iter()
                        .min_by(|a, b| (a.0 - target).abs().total_cmp(&(b.0 - target).abs()))
                    else {
                        continue;
                    };
                    let w = |p: [f64; 2]| [origin[0] + p[0], origin[1] + p[1]];
                    poses.push(figures::StickPose {
                        limbs: limbs(spec, &d, &x[..n])
                            .into_iter()
                            .map(|[a, b]| vec![w(a), w(b)])
                            .collect(),
                    });
                }
                if let Some((_, pre)) = traj.last() {
                    let f = d.swing_point(&pre[..n]);
                    origin = [origin[0] + f[0], origin[1] + f[1]];
                    strikes.push(origin);
                }
                steps.push(poses);
            }
        }
        figures::PassiveWalkInput {
            robot: self.robot.clone(),
            slope: self.slope,
            steps,
            strikes,
            step_length: self.step_length,
            period: self.period,
        }
    }

    /// The limit cycle: each coordinate over the first step, and its impact jump from the
    /// pre-impact state back to the post-impact one (after the swap) where the step began.
    fn cycle_input(&self) -> figures::LimitCycleInput {
        let Some(traj) = self.trajectories.first() else {
            return figures::LimitCycleInput::default();
        };
        let n = self.coordinates.len();
        let mut paths = Vec::new();
        let mut jumps = Vec::new();
        for (i, name) in self.coordinates.iter().enumerate() {
            paths.push(figures::CyclePath {
                label: name.clone(),
                theta: traj.iter().map(|(_, x)| x[i]).collect(),
                dtheta: traj.iter().map(|(_, x)| x[n + i]).collect(),
            });
            if let (Some((_, pre)), Some(post)) = (traj.last(), self.posts.first()) {
                jumps.push(((pre[i], pre[n + i]), (post[i], post[n + i])));
            }
        }
        figures::LimitCycleInput {
            robot: self.robot.clone(),
            paths,
            jumps,
        }
    }
}

/// `v` with `decimals` decimals and a typographic minus, as the report's numbers are written.
fn fixed(v: f64, decimals: usize) -> String {
    format!("{v:.decimals$}").replace('-', "−")
}

fn num(v: f64) -> Cell {
    Cell::Number(number(v))
}

/// "10 %" for a guess scale of 1.1.
fn guess_text(c: &RobotCycle) -> String {
    // Rounded to 0.1 %: the scale is written with a few decimals (1.1).
    format!(
        "{} %",
        fixed(((c.guess_scale - 1.0) * 100.0).abs(), 1).trim_end_matches(".0")
    )
}

/// Every link as a segment from its joint to its far end, at configuration `q`, in the
/// model's frame (the stance contact at the origin).
fn limbs(spec: &RobotSpec, d: &walk::RobotDynamics, q: &[f64]) -> Vec<[[f64; 2]; 2]> {
    let Ok(phi) = d
        .fixed()
        .link_angles(&nalgebra::DVector::from_column_slice(q))
    else {
        return Vec::new();
    };
    let mut base: Vec<[f64; 2]> = Vec::with_capacity(spec.links.len());
    let mut out = Vec::with_capacity(spec.links.len());
    for (i, link) in spec.links.iter().enumerate() {
        let b = match link.parent {
            None => [0.0, 0.0],
            Some(p) => {
                let at = link.at.value;
                [
                    base[p][0] + at * phi[p].cos(),
                    base[p][1] + at * phi[p].sin(),
                ]
            }
        };
        let l = link.length.value;
        out.push([b, [b[0] + l * phi[i].cos(), b[1] + l * phi[i].sin()]]);
        base.push(b);
    }
    out
}
