//! The sampled truth of a robot file's claims: every quantity of its [`Vocabulary`] at
//! seeded random points, from the numeric model `model::tree::Model` and, for the state after
//! heel strike, the walking crate's impact map and swap of roles.
//!
//! Points: [`RobotSampling::case_points`] random states with the file's own parameters, then
//! [`RobotSampling::perturbed`] samples with perturbed parameters ([`super::sample`]), one
//! random state each. A random state has q_i ~ U(−π, π), q̇_i ~ U(−3, 3), q̈_i ~ U(−3, 3).
//! At `at = "heel_strike"` the state is a heel-strike configuration of the sample instead
//! ([`super::heel_strike`]). One reading: the robot file's (label "").

use std::f64::consts::PI;

use model::spec::RobotSpec;
use model::tree::{Model, Site};
use nalgebra::DVector;

use super::heel_strike;
use super::sample::{self, SampleError};
use super::vocabulary::{Quantity, Vocabulary};
use crate::check::{ReadingInfo, TruthSource, TruthTable};
use crate::data::At;
use crate::rng::Rng;

/// How many points, and the seed.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RobotSampling {
    /// Seed of the generator.
    pub seed: u64,
    /// Random states with the file's own parameters.
    pub case_points: usize,
    /// Samples with perturbed parameters (one state each).
    pub perturbed: usize,
}

impl Default for RobotSampling {
    /// Seed 1998, 8 points with the file's parameters, 64 perturbed samples (72 points, as
    /// for the five-link).
    fn default() -> Self {
        RobotSampling {
            seed: 1998,
            case_points: 8,
            perturbed: 64,
        }
    }
}

/// Why the truth of a robot cannot be computed.
#[derive(Debug, thiserror::Error)]
pub enum TruthError {
    /// A perturbed spec did not evaluate.
    #[error(transparent)]
    Sample(#[from] SampleError),
    /// The numeric model refused the spec.
    #[error("robot model: {0}")]
    Model(#[from] model::tree::ModelError),
    /// The walking layer refused the spec.
    #[error("robot walking model: {0}")]
    Walk(#[from] walk::Error),
}

/// One parameter sample's models.
struct Sample {
    spec: RobotSpec,
    model: Model,
    walking: Option<(walk::RobotDynamics, walk::Swap, walk::Ground)>,
}

impl Sample {
    fn new(spec: RobotSpec) -> Result<Sample, TruthError> {
        let model = Model::new(&spec)?;
        let walking = match &spec.walking {
            None => None,
            Some(w) => Some((
                walk::RobotDynamics::new(&spec)?,
                walk::Swap::from_spec(&spec)?,
                walk::Ground::new(w.slope.value),
            )),
        };
        Ok(Sample {
            spec,
            model,
            walking,
        })
    }
}

/// The truth tables of a robot file's vocabulary (one reading).
pub struct RobotTruth {
    readings: Vec<ReadingInfo>,
    /// [random, heel strike]
    tables: [Vec<TruthTable>; 2],
}

/// A state: q, q̇, q̈.
type State = (Vec<f64>, Vec<f64>, Vec<f64>);

fn random_state(n: usize, rng: &mut Rng) -> State {
    let q = (0..n).map(|_| rng.uniform(-PI, PI)).collect();
    let dq = (0..n).map(|_| rng.uniform(-3.0, 3.0)).collect();
    let ddq = (0..n).map(|_| rng.uniform(-3.0, 3.0)).collect();
    (q, dq, ddq)
}

impl RobotTruth {
    /// Samples the points of `spec` and computes every quantity of `vocab` at each.
    pub fn new(
        spec: &RobotSpec,
        vocab: &Vocabulary,
        opts: &RobotSampling,
    ) -> Result<RobotTruth, TruthError> {
        let n = spec.dof();
        let mut rng = Rng::new(opts.seed);
        let mut samples = vec![Sample::new(spec.clone())?];
        let mut points: Vec<(usize, State, State)> = Vec::new();
        // A sample without a heel-strike configuration gets a state of NaN there: its
        // truths are NaN, and the judge skips the point.
        let point = |sample: usize, s: &Sample, rng: &mut Rng| {
            let random = random_state(n, rng);
            let (_, dq, ddq) = random_state(n, rng);
            let q = heel_strike::configuration(&s.spec, &s.model, rng)
                .unwrap_or_else(|| vec![f64::NAN; n]);
            (sample, random, (q, dq, ddq))
        };
        for _ in 0..opts.case_points {
            points.push(point(0, &samples[0], &mut rng));
        }
        for _ in 0..opts.perturbed {
            let s = Sample::new(sample::perturbed(spec, &mut rng)?)?;
            points.push(point(samples.len(), &s, &mut rng));
            samples.push(s);
        }
        let label = |k: usize| {
            if k == 0 {
                "file".to_string()
            } else {
                format!("perturbed #{k}")
            }
        };
        let mut random = Vec::with_capacity(points.len());
        let mut strike = Vec::with_capacity(points.len());
        for (k, r, h) in &points {
            let s = &samples[*k];
            random.push(TruthTable {
                values: table(s, vocab, r),
                sample: label(*k),
            });
            strike.push(TruthTable {
                values: table(s, vocab, h),
                sample: label(*k),
            });
        }
        Ok(RobotTruth {
            readings: vec![ReadingInfo::from_label("")],
            tables: [random, strike],
        })
    }
}

/// Every quantity of `vocab` at state `(q, dq, ddq)` of sample `s` (NaN where the model
/// gives none, e.g. an impact that cannot be solved).
fn table(s: &Sample, vocab: &Vocabulary, (q, dq, ddq): &State) -> Vec<f64> {
    let qv = DVector::from_column_slice(q);
    let dqv = DVector::from_column_slice(dq);
    let m = &s.model;
    let mass = m.mass_matrix(&qv).ok();
    let cor = m.coriolis_matrix(&qv, &dqv).ok();
    let bias = m.coriolis(&qv, &dqv).ok();
    let grav = m.gravity(&qv).ok();
    let dgrav = m.gravity_jacobian(&qv).ok();
    let d = m.torque_map();
    let kinetic = m.kinetic_energy(&qv, &dqv).ok();
    let potential = m.potential_energy(&qv).ok();
    let points: Vec<_> = (0..s.spec.points.len())
        .map(|p| {
            (
                m.position(Site::Point(p), &qv).ok(),
                m.jacobian(Site::Point(p), &qv).ok(),
            )
        })
        .collect();
    let plus = s.walking.as_ref().and_then(|(dynamics, swap, ground)| {
        let imp = walk::impact(dynamics, ground, q, dq).ok()?;
        Some(swap.apply(q, &imp.dq_extended[..q.len()]))
    });
    let nan = f64::NAN;
    vocab
        .quantities
        .iter()
        .map(|quantity| match *quantity {
            Quantity::Parameter(k) => s.spec.parameters[k].quantity.value,
            Quantity::Pi => PI,
            Quantity::Coordinate(i) => q[i],
            Quantity::Velocity(i) => dq[i],
            Quantity::Acceleration(i) => ddq[i],
            Quantity::Mass(i, j) => mass.as_ref().map_or(nan, |x| x[(i, j)]),
            Quantity::Coriolis(i, j) => cor.as_ref().map_or(nan, |x| x[(i, j)]),
            Quantity::Bias(i) => bias.as_ref().map_or(nan, |x| x[i]),
            Quantity::Gravity(i) => grav.as_ref().map_or(nan, |x| x[i]),
            Quantity::GravityJacobian(i, j) => dgrav.as_ref().map_or(nan, |x| x[(i, j)]),
            Quantity::Torque(i, j) => d[(i, j)],
            Quantity::Kinetic => kinetic.unwrap_or(nan),
            Quantity::Potential => potential.unwrap_or(nan),
            Quantity::Point(p, r) => points[p].0.as_ref().map_or(nan, |x| x[r]),
            Quantity::Jacobian(p, r, c) => points[p].1.as_ref().map_or(nan, |x| x[(r, c)]),
            Quantity::QPlus(i) => plus.as_ref().map_or(nan, |(qp, _)| qp[i]),
            Quantity::DqPlus(i) => plus.as_ref().map_or(nan, |(_, dqp)| dqp[i]),
        })
        .collect()
}

impl TruthSource for RobotTruth {
    fn readings(&self) -> &[ReadingInfo] {
        &self.readings
    }
    fn tables(&self, reading: usize, at: At) -> &[TruthTable] {
        match (reading, at) {
            (0, At::Random) => &self.tables[0],
            (0, At::HeelStrike) => &self.tables[1],
            _ => &[],
        }
    }
}
