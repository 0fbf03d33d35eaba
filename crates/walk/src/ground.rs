//! The ground line and the heel-strike guard.
//!
//! The ground is the line through the stance contact (the origin) that descends towards +x by
//! the slope γ: its unit tangent, the walking direction, is t = (cos γ, −sin γ) and its upward
//! unit normal n = (sin γ, cos γ). A point p is at height p·n above the ground and p·t ahead
//! of the stance contact. The robot walks towards +x, down the slope for γ > 0.
//!
//! Heel strike is the swing point's height crossing zero downwards while the swing point is
//! ahead of the stance contact. Right after an impact the new swing point starts on the ground
//! behind the stance contact and may pass below it for a while (scuffing: a compass gait's
//! swing foot does so until the legs are parallel). Crossings are ignored **until the swing
//! point is ahead of the stance contact** — a geometric rule with no tuning constant, valid at
//! every walking speed, which is the "ahead" condition of the guard itself; a time window
//! would need a value per robot and gait, and would either accept a scuff of a slow gait or
//! miss the strike of a fast one.

/// The ground line of a walking robot: slope γ, rad (positive: descending towards +x).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ground {
    /// γ, rad.
    pub slope: f64,
}

impl Ground {
    /// The ground of slope `slope` (rad).
    pub fn new(slope: f64) -> Ground {
        Ground { slope }
    }

    /// Height of `p` above the ground line, along its upward normal (sin γ, cos γ).
    pub fn height(&self, p: [f64; 2]) -> f64 {
        self.axes().height(p)
    }

    /// Distance of `p` ahead of the stance contact along the ground, (cos γ, −sin γ).
    pub fn ahead(&self, p: [f64; 2]) -> f64 {
        self.axes().ahead(p)
    }

    /// The ground's directions, for evaluating [`Ground::height`] and [`Ground::ahead`]
    /// many times (the guard at every integration step) with one sine and cosine.
    pub(crate) fn axes(&self) -> Axes {
        let (s, c) = self.slope.sin_cos();
        Axes { s, c }
    }

    /// The point of the ground line `d` ahead of the origin (negative: behind).
    pub fn point(&self, d: f64) -> [f64; 2] {
        let (s, c) = self.slope.sin_cos();
        [d * c, -d * s]
    }
}

/// sin γ and cos γ of a [`Ground`], computed once ([`Ground::axes`]).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Axes {
    s: f64,
    c: f64,
}

impl Axes {
    /// [`Ground::height`].
    #[inline]
    pub(crate) fn height(&self, p: [f64; 2]) -> f64 {
        p[0] * self.s + p[1] * self.c
    }

    /// [`Ground::ahead`].
    #[inline]
    pub(crate) fn ahead(&self, p: [f64; 2]) -> f64 {
        p[0] * self.c - p[1] * self.s
    }
}
