//! One passive step: single support until heel strike, the impact, the swap of roles.
//!
//! The single-support phase is the unactuated flow M q̈ + C q̇ + G = 0 in the state
//! x = (q, q̇), integrated by Hairer's DOP853 (`dopri::dop853_with_events`, order 8: at the
//! tight tolerance a periodic-gait search needs, fewer than half of DOPRI5's evaluations), or
//! by DOPRI5 in its portable fast arithmetic (`dopri::Arithmetic::FastPortable`: the same bits
//! on every machine; [`Integrator`]).
//! Heel strike ([`crate::ground`]) is located on the integrator's dense output by its event
//! functions, in phases: while the swing point is behind the stance contact, the only event is
//! "the swing point passes ahead" (so scuffing is ignored; a swing point within 1 nm of the
//! stance contact, both legs together, is not ahead either); once it is ahead, the events are
//! "height crosses zero downwards" (heel strike, the end of the phase) and "the swing point falls back behind" (then the first
//! phase resumes). Each phase starts with the step size the previous one predicted. In every
//! phase a further event watches the robot's other named points ([`Dynamics::guarded_points`],
//! e.g. the hip): the lowest one crossing the ground downwards ends the step as a fall
//! ([`Error::ThroughGround`]), as does a start with one below the ground.

use crate::dynamics::Dynamics;
use crate::error::Error;
use crate::ground::Ground;
use crate::impact::{Impact, impact};
use crate::swap::Swap;
use dopri::{Arithmetic, Direction, Event, Options, Output, State as _};
use std::cell::{Ref, RefCell};

/// A swing point less than this far ahead of the stance contact (along the ground), m, is not
/// ahead of it: with both legs together the feet are on the same spot, and a heel strike
/// there would be a step of length zero (rounding puts such a foot 1e-16 m to either side).
/// It is treated as scuffing, like a swing point behind the stance contact.
const TOUCHING: f64 = 1e-9;

/// At most this many phases (passes of the swing point ahead of or behind the stance
/// contact) per step.
const MAX_PHASES: usize = 64;

/// The default relative and absolute tolerance of a step's integration, 2e-11.
///
/// Chosen so that the step-to-step map is accurate to well inside the fixed-point search's
/// 1e-10 ([`crate::CycleOptions`]). Measured on the compass gait against a run at 1e-13
/// (itself within 4e-13 of one at 1e-14, and within 2.4e-13 of DOPRI5's at 1e-13): with the
/// default [`Integrator::Dop853`] the map P(x) is off by 3.0e-11 at the published fixed
/// point and 3.2e-12 at a guess 10 % away, the fixed point by ~3e-11; `tests/accuracy.rs`
/// holds these to 1e-10 (1e-8 for the multipliers). A step takes 314 right-hand sides there,
/// against 687 with [`Integrator::Dopri5`] at the same tolerance (whose map error is
/// 3.8e-11 and 4.9e-11). DOP853's error is not monotone in its tolerance here: at 1e-10 it
/// was 1.5e-10 at the guess, so the tolerance was not loosened to 1e-10.
pub const DEFAULT_TOLERANCE: f64 = 2e-11;

/// The integrator of a step's single-support phase.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Integrator {
    /// Hairer's DOP853 (`dopri::dop853_with_events`, order 8), the default: at the default
    /// tolerance a step takes fewer than half of DOPRI5's evaluations for the same accuracy
    /// (see [`DEFAULT_TOLERANCE`]).
    #[default]
    Dop853,
    /// Hairer's DOPRI5 (`dopri::integrate_with_events`, order 5) in its portable fast
    /// arithmetic (`dopri::Arithmetic::FastPortable`).
    Dopri5,
}

/// Integration settings of a step.
#[derive(Clone, Debug, PartialEq)]
pub struct StepOptions {
    /// The integrator (default [`Integrator::Dop853`]).
    pub integrator: Integrator,
    /// Relative tolerance of the integration (default [`DEFAULT_TOLERANCE`]).
    pub rtol: f64,
    /// Absolute tolerance of the integration (default [`DEFAULT_TOLERANCE`]).
    pub atol: f64,
    /// No heel strike within this time after the step's start is an error
    /// ([`Error::NoHeelStrike`]), s (default 10).
    pub max_time: f64,
    /// Keep the trajectory (the state at every accepted integration step) in
    /// [`Step::trajectory`] (default false).
    pub record: bool,
    /// With [`StepOptions::record`], the trajectory also holds the states at
    /// `samples_per_step − 1` equally spaced times inside each integration step, from the
    /// integrator's continuous extension (default 1: the step ends only). DOP853's steps are
    /// long (~26 per walking step of the compass gait), so a figure drawn through them alone
    /// is visibly polygonal.
    pub samples_per_step: usize,
}

impl Default for StepOptions {
    fn default() -> Self {
        StepOptions {
            integrator: Integrator::Dop853,
            rtol: DEFAULT_TOLERANCE,
            atol: DEFAULT_TOLERANCE,
            max_time: 10.0,
            record: false,
            samples_per_step: 1,
        }
    }
}

/// The walking layer's own checks of one impact and swap.
#[derive(Clone, Debug, PartialEq)]
pub struct StepChecks {
    /// |L⁺ − L⁻|: the angular momentum about the impact point before the impact (old
    /// coordinates) and about the new stance contact after the swap (new coordinates), both
    /// from [`Dynamics::angular_momentum`], kg m²/s. Conserved: the only impulse acts there.
    pub momentum_error: f64,
    /// |L⁻|, the scale of `momentum_error`.
    pub momentum: f64,
    /// max |J_e q̇_e⁺|, m/s (the impact constraint).
    pub constraint_residual: f64,
    /// Kinetic energy before the impact minus after the swap, both from
    /// [`Dynamics::kinetic_energy`] in their own coordinates, J (≥ 0 for a plastic impact).
    pub energy_lost: f64,
    /// |p_swing(q⁺) + p_swing(q⁻)|, m: after the swap the new swing point must sit where the
    /// old stance contact was (the swap pairs describe the robot's mirror).
    pub swap_mismatch: f64,
}

/// One step from a post-impact (or any) state to the next post-impact state.
#[derive(Clone, Debug, PartialEq)]
pub struct Step {
    /// Duration of the single-support phase, s.
    pub duration: f64,
    /// State (q, q̇) at heel strike, before the impact.
    pub pre: Vec<f64>,
    /// State (q, q̇) after the impact and the swap of roles: the next step's start.
    pub post: Vec<f64>,
    /// The impact (impulse, energy, lift-off).
    pub impact: Impact,
    /// Own checks of the impact and the swap.
    pub checks: StepChecks,
    /// (t, x) at every accepted integration step from 0 to `duration` (and between them, see
    /// [`StepOptions::samples_per_step`]), when [`StepOptions::record`] was set.
    pub trajectory: Vec<(f64, Vec<f64>)>,
    /// Right-hand-side evaluations spent.
    pub evaluations: usize,
}

/// A walking robot: its model, its swap of roles, its ground.
#[derive(Clone, Debug)]
pub struct Walker<D> {
    /// The single-support model.
    pub model: D,
    /// The swap of roles at impact.
    pub swap: Swap,
    /// The ground line.
    pub ground: Ground,
    /// Integration settings.
    pub options: StepOptions,
}

impl<D: Dynamics> Walker<D> {
    /// A walker with default [`StepOptions`].
    pub fn new(model: D, swap: Swap, ground: Ground) -> Walker<D> {
        Walker {
            model,
            swap,
            ground,
            options: StepOptions::default(),
        }
    }

    /// Checks that `x` is a finite state (q, q̇) of this robot.
    pub fn check_state(&self, x: &[f64]) -> Result<(), Error> {
        let n = self.model.dof();
        if x.len() != 2 * n || self.swap.dof() != n {
            return Err(Error::StateLength {
                expected: 2 * n,
                found: x.len(),
            });
        }
        match x.iter().position(|v| !v.is_finite()) {
            Some(index) => Err(Error::NonFinite { index }),
            None => Ok(()),
        }
    }

    /// Integrates the single-support phase from `x0` to heel strike: (duration, state,
    /// trajectory, evaluations). The integration runs on the model's [`Dynamics::State`];
    /// states are stored only when [`StepOptions::record`] asks for the trajectory.
    #[allow(
        clippy::type_complexity,
        reason = "private; the tuple is destructured at once"
    )]
    fn to_heel_strike(
        &self,
        x0: &[f64],
    ) -> Result<(f64, Vec<f64>, Vec<(f64, Vec<f64>)>, usize), Error> {
        let failure: RefCell<Option<D::Error>> = RefCell::new(None);
        let rhs = |_t: f64, y: &D::State, dy: &mut D::State| {
            if let Err(e) = self.model.vector_field(y, dy) {
                dy.as_mut_slice().iter_mut().for_each(|v| *v = f64::NAN);
                failure.borrow_mut().get_or_insert(e);
            }
        };
        let (mut t, mut y) = (0.0, self.model.to_state(x0));
        // The events of a phase read the watched points (the swing point, then the guarded
        // points: a hip, knees) at the same state at the end of every integration step: they
        // are computed once per state, together (remembered with the state's bits, so a value
        // is reused only for the same input).
        let guarded = self.model.guarded_points();
        let mut points = vec![[0.0; 2]; 1 + guarded.len()];
        self.model.watched_points_at(&y, &mut points);
        let memo = RefCell::new((y.clone(), points));
        let watched = |x: &D::State| -> Ref<'_, [[f64; 2]]> {
            {
                let mut m = memo.borrow_mut();
                let same =
                    m.0.as_slice()
                        .iter()
                        .map(|v| v.to_bits())
                        .eq(x.as_slice().iter().map(|v| v.to_bits()));
                if !same {
                    let (state, points) = &mut *m;
                    state.clone_from(x);
                    self.model.watched_points_at(x, points);
                }
            }
            Ref::map(memo.borrow(), |m| m.1.as_slice())
        };
        let axes = self.ground.axes();
        let height = |x: &D::State| axes.height(watched(x)[0]);
        // How far the swing point is ahead of the stance contact beyond TOUCHING: within it
        // the feet are on the same spot (legs together), which counts as not ahead.
        let ahead = |x: &D::State| axes.ahead(watched(x)[0]) - TOUCHING;
        // The lowest guarded point's height above the ground, and which one it is. Passing
        // below the ground ends the step as a fall.
        let lowest = |x: &D::State| -> (f64, usize) {
            watched(x)[1..]
                .iter()
                .enumerate()
                .map(|(i, &p)| (axes.height(p), i))
                .fold((f64::INFINITY, 0), |a, b| if b.0 < a.0 { b } else { a })
        };
        let fell = |x: &D::State, t: f64| Error::ThroughGround {
            point: guarded[lowest(x).1].clone(),
            t,
        };
        if lowest(&y).0 < 0.0 {
            return Err(fell(&y, 0.0));
        }
        let mut h0: Option<f64> = None;
        let record = self.options.record;
        let mut trajectory = Vec::new();
        if record {
            trajectory.push((0.0, x0.to_vec()));
        }
        let mut evaluations = 0;
        // The phase comes from the event that ended the previous one, not from the sign at
        // its end: an event's state is located to ~1e-12 in t and may sit on either side.
        let mut ahead_now = ahead(&y) > 0.0;
        let tf = self.options.max_time;
        // Each phase but the last ends at a crossing of "ahead"; a robot that rocks about
        // the stance contact more often than this within max_time is treated as no strike.
        for _ in 0..MAX_PHASES {
            if t >= tf {
                break;
            }
            // Without a trajectory to keep, no output point at all (only the end and the
            // events): nothing is stored per step.
            let output = if record {
                Output::Refine(self.options.samples_per_step.max(1))
            } else {
                Output::Times(Vec::new())
            };
            let base = match self.options.integrator {
                Integrator::Dop853 => Options::dop853(),
                Integrator::Dopri5 => Options::default()
                    .dense(false)
                    .arithmetic(Arithmetic::FastPortable),
            };
            let mut opts = base
                .rtol(self.options.rtol)
                .atol(self.options.atol)
                .output(output);
            if let Some(h) = h0 {
                opts = opts.h0(h);
            }
            let mut events: Vec<Event<'_, D::State>> = if ahead_now {
                vec![
                    Event::new(|_, x: &D::State| height(x))
                        .direction(Direction::Falling)
                        .terminal(true),
                    Event::new(|_, x: &D::State| ahead(x))
                        .direction(Direction::Falling)
                        .terminal(true),
                ]
            } else {
                vec![
                    Event::new(|_, x: &D::State| ahead(x))
                        .direction(Direction::Rising)
                        .terminal(true),
                ]
            };
            let through = events.len();
            if !guarded.is_empty() {
                events.push(
                    Event::new(|_, x: &D::State| lowest(x).0)
                        .direction(Direction::Falling)
                        .terminal(true),
                );
            }
            let sol = match self.options.integrator {
                Integrator::Dop853 => dopri::dop853_with_events(rhs, t, &y, tf, &opts, &mut events),
                Integrator::Dopri5 => {
                    dopri::integrate_with_events(rhs, t, &y, tf, &opts, &mut events)
                }
            };
            if let Some(e) = failure.borrow_mut().take() {
                return Err(Error::Model(Box::new(e)));
            }
            let sol = sol?;
            evaluations += sol.f_calls();
            if record {
                let skip_last = sol.terminal_event().is_some();
                let k = sol.times().len();
                for (i, (tt, yy)) in sol.times().iter().zip(sol.states()).enumerate().skip(1) {
                    if !(skip_last && i + 1 == k) {
                        trajectory.push((*tt, yy.as_slice().to_vec()));
                    }
                }
            }
            let hit = sol.terminal_event().map(|e| e.index);
            let (t_end, y_end) = sol.last();
            t = t_end;
            y = y_end.clone();
            if record && hit.is_some() {
                trajectory.push((t, y.as_slice().to_vec()));
            }
            h0 = Some(sol.next_step().abs()).filter(|h| *h > 0.0 && h.is_finite());
            match hit {
                Some(i) if i == through => return Err(fell(&y, t)),
                // A heel strike is the swing point reaching the ground ahead of the stance
                // contact. A crossing located where it is not ahead (the fall back behind
                // was missed because the phase began on its zero, and the legs came together
                // within one integration step) is scuffing: the phase turns to "behind".
                Some(0) if ahead_now && ahead(&y) > 0.0 => {
                    return Ok((t, y.as_slice().to_vec(), trajectory, evaluations));
                }
                Some(_) => ahead_now = !ahead_now,
                None => break,
            }
        }
        Err(Error::NoHeelStrike { within: tf })
    }

    /// The impact at the pre-impact state `pre` = (q, q̇), the swap of roles, and the own
    /// checks of both: (post-swap state, impact, checks). `pre` need not be on the ground
    /// (the impact law and its checks hold at any configuration).
    pub fn impact_and_swap(&self, pre: &[f64]) -> Result<(Vec<f64>, Impact, StepChecks), Error> {
        self.check_state(pre)?;
        let n = self.model.dof();
        let (q, dq) = pre.split_at(n);
        let imp = impact(&self.model, &self.ground, q, dq)?;
        let (q_new, dq_new) = self.swap.apply(q, &imp.dq_extended[..n]);

        let strike = self.model.swing_point(q);
        let l_minus = self.model.angular_momentum(q, dq, strike);
        let l_plus = self.model.angular_momentum(&q_new, &dq_new, [0.0, 0.0]);
        let new_swing = self.model.swing_point(&q_new);
        let checks = StepChecks {
            momentum_error: (l_plus - l_minus).abs(),
            momentum: l_minus.abs(),
            constraint_residual: imp.constraint_residual,
            energy_lost: self.model.kinetic_energy(q, dq)
                - self.model.kinetic_energy(&q_new, &dq_new),
            swap_mismatch: (new_swing[0] + strike[0]).hypot(new_swing[1] + strike[1]),
        };
        let mut post = q_new;
        post.extend_from_slice(&dq_new);
        Ok((post, imp, checks))
    }

    /// One step from `x0`: integrate to heel strike, apply the impact, swap the roles.
    pub fn step(&self, x0: &[f64]) -> Result<Step, Error> {
        self.check_state(x0)?;
        let (duration, pre, trajectory, evaluations) = self.to_heel_strike(x0)?;
        let (post, impact, checks) = self.impact_and_swap(&pre)?;
        Ok(Step {
            duration,
            pre,
            post,
            impact,
            checks,
            trajectory,
            evaluations,
        })
    }

    /// Up to `steps` consecutive steps from `x0`. Stops at the first step that fails and
    /// returns the steps made with the error.
    pub fn walk(&self, x0: &[f64], steps: usize) -> Walk {
        let mut out = Vec::with_capacity(steps);
        let mut x = x0.to_vec();
        for _ in 0..steps {
            match self.step(&x) {
                Ok(s) => {
                    x.clone_from(&s.post);
                    out.push(s);
                }
                Err(e) => {
                    return Walk {
                        steps: out,
                        stopped: Some(e),
                    };
                }
            }
        }
        Walk {
            steps: out,
            stopped: None,
        }
    }
}

/// A passive walk of several steps ([`Walker::walk`]).
#[derive(Debug)]
pub struct Walk {
    /// The steps made, in order.
    pub steps: Vec<Step>,
    /// Why the walk ended early, if it did (e.g. [`Error::NoHeelStrike`]).
    pub stopped: Option<Error>,
}
