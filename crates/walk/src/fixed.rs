//! The walking layer on the fixed-size route of the general model (`model::tree::FixedModel`):
//! the same robot as [`crate::RobotDynamics`], integrated on a fixed-size state ([`Phase`]),
//! with the right-hand side (passive forward dynamics) and the guard (the swing point)
//! evaluated on stack arrays: a step's integration never touches the heap. The impact's
//! extended model and the angular momentum are evaluated once per step and come from the
//! dynamic route.

use crate::dynamics::{Dynamics, Extended};
use crate::error::Error;
use crate::ground::Ground;
use crate::robot::RobotDynamics;
use crate::step::Walker;
use crate::swap::Swap;
use model::spec::RobotSpec;
use model::tree::{FixedModel, ModelError, Site};
use nalgebra::SVector;

/// The state x = (q, q̇) of an N-coordinate robot on the fixed-size route: q in row 0, q̇ in
/// row 1, contiguous (`[[f64; N]; 2]` flattens to the 2N components q then q̇), so that dopri
/// integrates it on the stack. (A `[f64; 2N]` cannot be named with N a generic parameter.)
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Phase<const N: usize>(pub [[f64; N]; 2]);

impl<const N: usize> dopri::State for Phase<N> {
    #[inline(always)]
    fn len(&self) -> usize {
        2 * N
    }
    #[inline(always)]
    fn as_slice(&self) -> &[f64] {
        self.0.as_flattened()
    }
    #[inline(always)]
    fn as_mut_slice(&mut self) -> &mut [f64] {
        self.0.as_flattened_mut()
    }
    #[inline(always)]
    fn zeros_like(&self) -> Self {
        Phase([[0.0; N]; 2])
    }
}

/// A robot file's model with N coordinates and A actuators on the fixed-size route.
#[derive(Clone, Debug)]
pub struct FixedRobotDynamics<const N: usize, const A: usize> {
    fixed: FixedModel<N, A>,
    swing: Site,
    /// The swing point, then the guarded points: what the guard watches.
    watched: Vec<Site>,
    dynamic: RobotDynamics,
}

impl<const N: usize, const A: usize> FixedRobotDynamics<N, A> {
    /// The model of `spec` ([`Error::NoWalking`] without a `[walking]` table; a model error
    /// if the spec does not have N links and A actuators).
    pub fn new(spec: &RobotSpec) -> Result<FixedRobotDynamics<N, A>, Error> {
        let walking = spec.walking.as_ref().ok_or(Error::NoWalking)?;
        let fixed = FixedModel::<N, A>::new(spec).map_err(|e| Error::Model(Box::new(e)))?;
        let swing = Site::Point(walking.swing_point);
        let dynamic = RobotDynamics::new(spec)?;
        let watched = std::iter::once(swing)
            .chain((0..dynamic.guarded_points().len()).filter_map(|i| dynamic.guarded_site(i)))
            .collect();
        Ok(FixedRobotDynamics {
            fixed,
            swing,
            watched,
            dynamic,
        })
    }
}

fn sv<const N: usize>(x: &[f64]) -> SVector<f64, N> {
    SVector::from_fn(|i, _| x[i])
}

impl<const N: usize, const A: usize> Dynamics for FixedRobotDynamics<N, A> {
    type Error = ModelError;
    type State = Phase<N>;

    fn dof(&self) -> usize {
        N
    }

    fn to_state(&self, x: &[f64]) -> Phase<N> {
        Phase(std::array::from_fn(|r| {
            std::array::from_fn(|i| x[r * N + i])
        }))
    }

    #[inline]
    fn vector_field(&self, x: &Phase<N>, dx: &mut Phase<N>) -> Result<(), ModelError> {
        let [q, dq] = &x.0;
        let ddq = self.fixed.forward_dynamics(
            &SVector::from(*q),
            &SVector::from(*dq),
            &SVector::zeros(),
        )?;
        dx.0 = [*dq, ddq.into()];
        Ok(())
    }

    /// All watched points from one evaluation of the sines and cosines
    /// ([`FixedModel::positions`]).
    #[inline]
    fn watched_points_at(&self, x: &Phase<N>, out: &mut [[f64; 2]]) {
        let points = self.fixed.positions(&self.watched, &SVector::from(x.0[0]));
        for (o, p) in out.iter_mut().zip(points) {
            *o = p.map_or([f64::NAN; 2], |p| [p.x, p.y]);
        }
    }

    fn passive_acceleration(
        &self,
        q: &[f64],
        dq: &[f64],
        ddq: &mut [f64],
    ) -> Result<(), ModelError> {
        let a = self
            .fixed
            .forward_dynamics(&sv(q), &sv(dq), &SVector::zeros())?;
        ddq.copy_from_slice(a.as_slice());
        Ok(())
    }

    fn swing_point(&self, q: &[f64]) -> [f64; 2] {
        // A checked state cannot fail here (see `robot::or_nan2`): NaN, never a panic.
        self.fixed
            .position(self.swing, &sv(q))
            .map_or([f64::NAN; 2], |p| [p.x, p.y])
    }

    fn guarded_points(&self) -> &[String] {
        self.dynamic.guarded_points()
    }

    fn guarded_point(&self, i: usize, q: &[f64]) -> [f64; 2] {
        self.watched
            .get(i + 1)
            .and_then(|&site| self.fixed.position(site, &sv(q)).ok())
            .map_or([f64::NAN; 2], |p| [p.x, p.y])
    }

    fn swing_velocity(&self, q: &[f64], dq: &[f64]) -> [f64; 2] {
        self.fixed
            .velocity(self.swing, &sv(q), &sv(dq))
            .map_or([f64::NAN; 2], |v| [v.x, v.y])
    }

    fn extended(&self, q: &[f64]) -> Extended {
        self.dynamic.extended(q)
    }

    fn kinetic_energy(&self, q: &[f64], dq: &[f64]) -> f64 {
        self.fixed.kinetic_energy(&sv(q), &sv(dq))
    }

    fn potential_energy(&self, q: &[f64]) -> f64 {
        self.fixed.potential_energy(&sv(q))
    }

    fn angular_momentum(&self, q: &[f64], dq: &[f64], about: [f64; 2]) -> f64 {
        self.dynamic.angular_momentum(q, dq, about)
    }
}

/// A walker for `spec` on the fixed-size route (N links, A actuators): its ground is the
/// file's slope, or `slope` when given, rad. Steps equal [`crate::walker`]'s to rounding.
pub fn fixed_walker<const N: usize, const A: usize>(
    spec: &RobotSpec,
    slope: Option<f64>,
) -> Result<Walker<FixedRobotDynamics<N, A>>, Error> {
    let model = FixedRobotDynamics::<N, A>::new(spec)?;
    let swap = Swap::from_spec(spec)?;
    let file_slope = spec.walking.as_ref().map_or(0.0, |w| w.slope.value);
    Ok(Walker::new(
        model,
        swap,
        Ground::new(slope.unwrap_or(file_slope)),
    ))
}
