//! Event functions `g(t, y)` whose zeros are located on the dense output.
#![allow(
    clippy::float_cmp,
    reason = "exact comparisons are intended: they mirror Hairer's code (step ends, tf == t0, a == c in Brent)"
)]

/// Which zero crossings of an event function count.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Direction {
    /// `g` goes from negative to positive (ode45's `+1`).
    Rising,
    /// `g` goes from positive to negative (ode45's `−1`).
    Falling,
    /// Either way (ode45's `0`).
    #[default]
    Either,
}

impl Direction {
    /// ode45's encoding: `+1` rising, `−1` falling, anything else either.
    pub fn from_sign(s: i32) -> Direction {
        match s.signum() {
            1 => Direction::Rising,
            -1 => Direction::Falling,
            _ => Direction::Either,
        }
    }

    fn accepts(self, crossing: Direction) -> bool {
        self == Direction::Either || self == crossing
    }
}

/// The boxed event function `g(t, y)`.
type EventFn<'a, S> = Box<dyn FnMut(f64, &S) -> f64 + 'a>;

/// An event: a function `g(t, y)`, the crossing direction that counts, and whether the
/// integration stops at it.
///
/// A zero is detected when `g` at the end of an accepted step has a sign different from (or
/// is zero, unlike) its value at the step's start; it is then located on Shampine's
/// interpolant by Brent's method to a relative `1e-12` in `t`. A zero exactly at `t0` is not
/// reported (as in ode45).
pub struct Event<'a, S> {
    pub(crate) g: EventFn<'a, S>,
    pub(crate) direction: Direction,
    pub(crate) terminal: bool,
}

impl<S> std::fmt::Debug for Event<'_, S> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Event")
            .field("direction", &self.direction)
            .field("terminal", &self.terminal)
            .finish_non_exhaustive()
    }
}

impl<'a, S> Event<'a, S> {
    /// An event on the zeros of `g`, either direction, not terminal.
    pub fn new(g: impl FnMut(f64, &S) -> f64 + 'a) -> Self {
        Event {
            g: Box::new(g),
            direction: Direction::Either,
            terminal: false,
        }
    }
    /// Only crossings in this direction count.
    pub fn direction(mut self, d: Direction) -> Self {
        self.direction = d;
        self
    }
    /// Stop the integration at the first counted zero (the solution ends exactly there).
    pub fn terminal(mut self, terminal: bool) -> Self {
        self.terminal = terminal;
        self
    }
}

/// A located zero of an event function.
#[derive(Clone, Debug, PartialEq)]
pub struct EventHit<S> {
    /// Index of the event in the slice given to the integrator.
    pub index: usize,
    /// Time of the zero.
    pub t: f64,
    /// State at that time (dense output).
    pub y: S,
    /// The direction `g` crossed in ([`Direction::Rising`] or [`Direction::Falling`]).
    pub direction: Direction,
    /// Whether this event stopped the integration.
    pub terminal: bool,
}

/// Whether a sign change from `g_old` to `g_new` is a crossing counted by `dir`; returns the
/// crossing direction if so.
pub(crate) fn crossing(g_old: f64, g_new: f64, dir: Direction) -> Option<Direction> {
    if g_old == 0.0 || g_old.is_nan() || g_new.is_nan() {
        return None;
    }
    let crossed = g_new == 0.0 || (g_new > 0.0) != (g_old > 0.0);
    if !crossed {
        return None;
    }
    let c = if g_old < 0.0 {
        Direction::Rising
    } else {
        Direction::Falling
    };
    dir.accepts(c).then_some(c)
}

/// Brent's zero finder on `[a, b]` with `g(a) = fa`, `g(b) = fb` of opposite signs (or one
/// of them zero). Returns a point within `tol` (plus a few ulps) of a zero.
pub(crate) fn brent(
    mut g: impl FnMut(f64) -> f64,
    a: f64,
    b: f64,
    fa: f64,
    fb: f64,
    tol: f64,
) -> f64 {
    if fa == 0.0 {
        return a;
    }
    if fb == 0.0 {
        return b;
    }
    let (mut a, mut b, mut fa, mut fb) = (a, b, fa, fb);
    let (mut c, mut fc) = (a, fa);
    let mut d = b - a;
    let mut e = d;
    for _ in 0..200 {
        if (fb > 0.0) == (fc > 0.0) {
            c = a;
            fc = fa;
            d = b - a;
            e = d;
        }
        if fc.abs() < fb.abs() {
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        let tol1 = 2.0 * f64::EPSILON * b.abs() + 0.5 * tol;
        let xm = 0.5 * (c - b);
        if xm.abs() <= tol1 || fb == 0.0 {
            return b;
        }
        if e.abs() >= tol1 && fa.abs() > fb.abs() {
            let s = fb / fa;
            let (mut p, mut q);
            if a == c {
                p = 2.0 * xm * s;
                q = 1.0 - s;
            } else {
                let qq = fa / fc;
                let r = fb / fc;
                p = s * (2.0 * xm * qq * (qq - r) - (b - a) * (r - 1.0));
                q = (qq - 1.0) * (r - 1.0) * (s - 1.0);
            }
            if p > 0.0 {
                q = -q;
            } else {
                p = -p;
            }
            if 2.0 * p < (3.0 * xm * q - (tol1 * q).abs()).min((e * q).abs()) {
                e = d;
                d = p / q;
            } else {
                d = xm;
                e = d;
            }
        } else {
            d = xm;
            e = d;
        }
        a = b;
        fa = fb;
        b += if d.abs() > tol1 { d } else { tol1.copysign(xm) };
        fb = g(b);
        if fb.is_nan() {
            return b;
        }
    }
    b
}
