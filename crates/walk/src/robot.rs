//! The walking layer on the general model of a robot file (`model::tree`).
//!
//! [`RobotDynamics`] implements [`Dynamics`] with `model::tree::Model` (single support) and
//! `model::tree::FloatingModel` (the extended model, coordinates (q, x, y) as documented
//! there); [`walker`] builds a [`Walker`] from a `RobotSpec` with a `[walking]` table.

use crate::dynamics::{Dynamics, Extended};
use crate::error::Error;
use crate::ground::Ground;
use crate::step::Walker;
use crate::swap::Swap;
use model::spec::RobotSpec;
use model::tree::{FloatingModel, Model, ModelError, Site};
use nalgebra::{DMatrix, DVector, Vector2};

/// A robot file's model as the walking layer sees it: the general tree model with the
/// `[walking]` swing point.
#[derive(Clone, Debug)]
pub struct RobotDynamics {
    floating: FloatingModel,
    swing: Site,
    no_torque: DVector<f64>,
    guarded: Vec<String>,
    guarded_sites: Vec<Site>,
}

impl RobotDynamics {
    /// The model of `spec` ([`Error::NoWalking`] without a `[walking]` table).
    pub fn new(spec: &RobotSpec) -> Result<RobotDynamics, Error> {
        let walking = spec.walking.as_ref().ok_or(Error::NoWalking)?;
        let floating = Model::floating(spec).map_err(|e| Error::Model(Box::new(e)))?;
        let no_torque = DVector::zeros(floating.fixed().actuators());
        let (guarded, guarded_sites) = guarded(spec, walking.swing_point, floating.fixed());
        Ok(RobotDynamics {
            floating,
            swing: Site::Point(walking.swing_point),
            no_torque,
            guarded,
            guarded_sites,
        })
    }

    /// The site of [`Dynamics::guarded_points`]`[i]`.
    pub(crate) fn guarded_site(&self, i: usize) -> Option<Site> {
        self.guarded_sites.get(i).copied()
    }

    /// The single-support (pinned) model.
    pub fn fixed(&self) -> &Model {
        self.floating.fixed()
    }
}

/// The robot file's named points that a step guards against passing below the ground: every
/// `[[point]]` but the swing point, except a point fixed at the stance contact (all lever arms
/// zero): its height is 0 at every configuration, and rounding would give it a random sign.
/// Such a point is recognised by its position at a generic configuration being exactly
/// (0, 0), which for non-zero lever arms happens only on a set of measure zero.
fn guarded(spec: &RobotSpec, swing: usize, model: &Model) -> (Vec<String>, Vec<Site>) {
    let generic = DVector::from_fn(model.dof(), |i, _| 0.3 + 0.4 * i as f64);
    spec.points
        .iter()
        .enumerate()
        .filter(|&(i, _)| i != swing)
        .filter(|&(i, _)| {
            model
                .position(Site::Point(i), &generic)
                .is_ok_and(|p| p != Vector2::zeros())
        })
        .map(|(i, p)| (p.name.clone(), Site::Point(i)))
        .unzip()
}

fn dv(x: &[f64]) -> DVector<f64> {
    DVector::from_column_slice(x)
}

/// Values of the model's methods at states the walking layer has checked (finite, right
/// length) cannot fail; a failure would be a bug of the model, shown as NaN rather than a
/// panic, and caught by the integrator and the own checks.
fn or_nan2(r: Result<Vector2<f64>, ModelError>) -> [f64; 2] {
    r.map_or([f64::NAN; 2], |v| [v.x, v.y])
}

impl Dynamics for RobotDynamics {
    type Error = ModelError;
    type State = Vec<f64>;

    fn dof(&self) -> usize {
        self.fixed().dof()
    }

    fn to_state(&self, x: &[f64]) -> Vec<f64> {
        x.to_vec()
    }

    fn passive_acceleration(
        &self,
        q: &[f64],
        dq: &[f64],
        ddq: &mut [f64],
    ) -> Result<(), ModelError> {
        let a = self
            .fixed()
            .forward_dynamics(&dv(q), &dv(dq), &self.no_torque)?;
        ddq.copy_from_slice(a.as_slice());
        Ok(())
    }

    fn swing_point(&self, q: &[f64]) -> [f64; 2] {
        or_nan2(self.fixed().position(self.swing, &dv(q)))
    }

    fn guarded_points(&self) -> &[String] {
        &self.guarded
    }

    fn guarded_point(&self, i: usize, q: &[f64]) -> [f64; 2] {
        match self.guarded_site(i) {
            Some(site) => or_nan2(self.fixed().position(site, &dv(q))),
            None => [f64::NAN; 2],
        }
    }

    fn swing_velocity(&self, q: &[f64], dq: &[f64]) -> [f64; 2] {
        or_nan2(self.fixed().velocity(self.swing, &dv(q), &dv(dq)))
    }

    fn extended(&self, q: &[f64]) -> Extended {
        let n = q.len();
        let mut qe = DVector::zeros(n + 2);
        qe.rows_mut(0, n).copy_from_slice(q);
        let mass = self
            .floating
            .mass_matrix(&qe)
            .unwrap_or_else(|_| DMatrix::from_element(n + 2, n + 2, f64::NAN));
        let swing_jacobian = self.floating.jacobian(self.swing, &qe).map_or_else(
            |_| DMatrix::from_element(2, n + 2, f64::NAN),
            |j| DMatrix::from_column_slice(2, n + 2, j.as_slice()),
        );
        Extended {
            mass,
            swing_jacobian,
        }
    }

    fn kinetic_energy(&self, q: &[f64], dq: &[f64]) -> f64 {
        self.fixed()
            .kinetic_energy(&dv(q), &dv(dq))
            .unwrap_or(f64::NAN)
    }

    fn potential_energy(&self, q: &[f64]) -> f64 {
        self.fixed().potential_energy(&dv(q)).unwrap_or(f64::NAN)
    }

    fn angular_momentum(&self, q: &[f64], dq: &[f64], about: [f64; 2]) -> f64 {
        self.fixed()
            .angular_momentum(&dv(q), &dv(dq), &Vector2::new(about[0], about[1]))
            .unwrap_or(f64::NAN)
    }
}

/// A walker for the robot of `spec`: its model, its swap of roles, its ground (the file's
/// slope, or `slope` when given, rad).
pub fn walker(spec: &RobotSpec, slope: Option<f64>) -> Result<Walker<RobotDynamics>, Error> {
    let model = RobotDynamics::new(spec)?;
    let swap = Swap::from_spec(spec)?;
    let file_slope = spec.walking.as_ref().map_or(0.0, |w| w.slope.value);
    Ok(Walker::new(
        model,
        swap,
        Ground::new(slope.unwrap_or(file_slope)),
    ))
}
