//! The walking layer on the shipped compass gait (`robots/compass-gait.toml`): its periodic
//! passive gait from a guess 10 % away from the published one, its Floquet multipliers, and a
//! passive walk of several steps from it — the data of the walking figures.

use serde::Serialize;
use walk::Dynamics as _;

/// The published post-impact state of the compass gait (m = 5 kg, m_H = 10 kg, a = b = 0.5 m,
/// g = 9.8 m/s², slope 3°): Spong, Holm & Lee (2007), "Passivity-based control of bipedal
/// locomotion", IEEE Robotics & Automation Magazine 14(2), in the file's order
/// (θs, θns, θ̇s, θ̇ns) — 4 digits as published.
pub const PUBLISHED: [f64; 4] = [0.2187, -0.3234, -1.0918, -0.3772];

/// Steps of the passive walk drawn in the stick figure.
pub const STEPS: usize = 4;

/// The compass gait's periodic gait and a walk along it.
#[derive(Clone, Debug, Serialize)]
pub struct CompassGait {
    /// The fixed point x* found from 1.1 × [`PUBLISHED`].
    pub fixed_point: Vec<f64>,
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
    /// Step length (swing foot ahead of the stance foot at heel strike), m.
    pub step_length: f64,
    /// Largest relative angular-momentum error of the walk's impacts.
    pub momentum_error: f64,
    /// Largest |P^k(x*) − x*| over the walk's steps.
    pub walk_drift: f64,
    /// The walk: per step, (t, state) samples from its start to heel strike (pre-impact),
    /// then the post-impact state — not serialised.
    #[serde(skip)]
    pub trajectories: Vec<Vec<(f64, Vec<f64>)>>,
    /// Post-impact state after each step — not serialised.
    #[serde(skip)]
    pub posts: Vec<Vec<f64>>,
    /// The ground slope, rad.
    pub slope: f64,
    /// Leg length, m.
    #[serde(skip)]
    pub leg: f64,
}

/// Why the compass gait could not be computed.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// The robot file.
    #[error("{0}")]
    File(#[from] model::robot_file::RobotFileError),
    /// The walking layer.
    #[error("{0}")]
    Walk(#[from] walk::Error),
}

/// The compass gait of `spec` (the shipped file).
pub fn compass_gait(spec: &model::spec::RobotSpec) -> Result<CompassGait, Error> {
    let mut walker = walk::walker(spec, None)?;
    let guess: Vec<f64> = PUBLISHED.iter().map(|v| 1.1 * v).collect();
    let cycle = walk::find_cycle(&walker, &guess, &walk::CycleOptions::default())?;
    walker.options.record = true;
    let walked = walker.walk(&cycle.fixed_point, STEPS);
    if let Some(e) = walked.stopped {
        return Err(e.into());
    }
    let x = &cycle.fixed_point;
    let n = walker.model.dof();
    let first = &walked.steps[0];
    let strike = walker.model.swing_point(&first.pre[..n]);
    let diff = |a: &[f64], b: &[f64]| {
        a.iter()
            .zip(b)
            .map(|(p, q)| (p - q).abs())
            .fold(0.0, f64::max)
    };
    let leg = spec.links.first().map_or(f64::NAN, |l| l.length.value);
    Ok(CompassGait {
        published_difference: diff(x, &PUBLISHED),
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
            .map(|s| diff(&s.post, x))
            .fold(0.0, f64::max),
        trajectories: walked.steps.iter().map(|s| s.trajectory.clone()).collect(),
        posts: walked.steps.iter().map(|s| s.post.clone()).collect(),
        slope: walker.ground.slope,
        leg,
        fixed_point: cycle.fixed_point,
    })
}
