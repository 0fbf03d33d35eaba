//! The grid of a sweep: one or two varied case keys ([`Vary`]), their points in grid order.

use crate::case::Case;

/// Most points one sweep may have (a 1000 × 1000 grid): a guard against a typo in `n`.
pub const MAX_POINTS: usize = 1_000_000;

/// One varied parameter: `n` equally spaced values from `start` to `stop` inclusive
/// (`n = 1` gives `start` only).
#[derive(Clone, Debug, PartialEq)]
pub struct Vary {
    /// The case key, e.g. `gait.period` or `robot.mass[3]` (see [`crate::Case::set`]).
    pub name: String,
    /// First value.
    pub start: f64,
    /// Last value.
    pub stop: f64,
    /// Number of values, at least 1.
    pub n: usize,
}

impl Vary {
    /// The `k`-th value: `start + (stop − start) k / (n − 1)`, with the last one exactly `stop`.
    pub fn value(&self, k: usize) -> f64 {
        if self.n <= 1 || k == 0 {
            self.start
        } else if k + 1 >= self.n {
            self.stop
        } else {
            self.start + (self.stop - self.start) * (k as f64) / ((self.n - 1) as f64)
        }
    }

    /// All `n` values.
    pub fn values(&self) -> Vec<f64> {
        (0..self.n).map(|k| self.value(k)).collect()
    }
}

/// Why a set of [`Vary`]s is not a usable grid.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum GridError {
    /// No parameter is varied.
    #[error("at least one varied parameter is required")]
    Empty,
    /// More than two parameters.
    #[error("at most two parameters may be varied (a 1-D or 2-D grid), got {count}")]
    TooMany {
        /// How many were given.
        count: usize,
    },
    /// A key that is not a scalar case key.
    #[error("unknown parameter {name:?}: {reason}")]
    UnknownName {
        /// The name.
        name: String,
        /// The case's message (lists the accepted keys).
        reason: String,
    },
    /// A start or stop that is not finite, or no value at all.
    #[error("{name}: the range must have finite ends and at least one value")]
    BadRange {
        /// The name.
        name: String,
    },
    /// The same parameter (or overlapping ones, `robot.mass` and `robot.mass[1]`) twice.
    #[error("{second:?}: the parameter is already varied as {first:?}")]
    Duplicate {
        /// The first name.
        first: String,
        /// The second name.
        second: String,
    },
    /// More than [`MAX_POINTS`] points.
    #[error("the grid has {points} points, more than the limit of {MAX_POINTS}")]
    TooLarge {
        /// Number of points.
        points: usize,
    },
}

/// Whether two keys change the same value: equal, or one is a whole array (`robot.mass`) and
/// the other one of its entries (`robot.mass[1]`).
fn overlaps(a: &str, b: &str) -> bool {
    let base = |s: &str| s.split('[').next().unwrap_or(s).trim().to_owned();
    let (ba, bb) = (base(a), base(b));
    let norm = |s: &str| s.chars().filter(|c| !c.is_whitespace()).collect::<String>();
    ba == bb && (norm(a) == norm(b) || !a.contains('[') || !b.contains('['))
}

/// The grid of a sweep: one or two [`Vary`]s.
#[derive(Clone, Debug, PartialEq)]
pub struct Grid {
    /// The varied parameters, in the order given; the first is the slow index of
    /// [`Grid::point`] (and the x axis of the heat map). Private: [`Grid::new`] checks them.
    vary: Vec<Vary>,
}

impl Grid {
    /// A grid over one or two distinct scalar keys of `case` ([`Case::get`]), with finite
    /// ranges, at least one value each and at most [`MAX_POINTS`] points.
    pub fn new(vary: Vec<Vary>, case: &Case) -> Result<Grid, GridError> {
        if vary.is_empty() {
            return Err(GridError::Empty);
        }
        if vary.len() > 2 {
            return Err(GridError::TooMany { count: vary.len() });
        }
        for (k, v) in vary.iter().enumerate() {
            if let Err(e) = case.get(&v.name) {
                return Err(GridError::UnknownName {
                    name: v.name.clone(),
                    reason: e.to_string(),
                });
            }
            if !(v.start.is_finite() && v.stop.is_finite()) || v.n == 0 {
                return Err(GridError::BadRange {
                    name: v.name.clone(),
                });
            }
            if let Some(prev) = vary[..k].iter().find(|p| overlaps(&p.name, &v.name)) {
                return Err(GridError::Duplicate {
                    first: prev.name.clone(),
                    second: v.name.clone(),
                });
            }
        }
        let points = (vary.iter())
            .try_fold(1usize, |acc, v| acc.checked_mul(v.n))
            .unwrap_or(usize::MAX);
        if points > MAX_POINTS {
            return Err(GridError::TooLarge { points });
        }
        Ok(Grid { vary })
    }

    /// The varied parameters, in the order given.
    pub fn vary(&self) -> &[Vary] {
        &self.vary
    }

    /// Number of points.
    pub fn len(&self) -> usize {
        self.vary.iter().map(|v| v.n).product()
    }

    /// Whether the grid has no point (never, for a parsed grid).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Grid indices of point `k` (row-major: the first varied parameter is the slow index).
    pub fn index(&self, k: usize) -> Vec<usize> {
        let mut idx = vec![0; self.vary.len()];
        let mut rest = k;
        for (d, v) in self.vary.iter().enumerate().rev() {
            idx[d] = rest % v.n;
            rest /= v.n;
        }
        idx
    }

    /// The varied values at point `k`.
    pub fn point(&self, k: usize) -> Vec<f64> {
        self.index(k)
            .iter()
            .zip(&self.vary)
            .map(|(&i, v)| v.value(i))
            .collect()
    }
}

/// The unit of a case key, for axis labels ("" when dimensionless or unknown).
pub fn key_unit(key: &str) -> &'static str {
    match key.split('[').next().unwrap_or(key) {
        "gait.period" | "gait.t0" | "gait.tf" => "s",
        "gait.alpha" | "gait.theta10" | "gait.theta1f" | "control.initial_offset" => "rad",
        "robot.mass" => "kg",
        "robot.length" | "robot.com" => "m",
        "robot.inertia" => "kg m²",
        "robot.gravity" => "m/s²",
        "control.kp" => "1/s²",
        "control.kv" => "1/s",
        _ => "",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn vary(name: &str, start: f64, stop: f64, n: usize) -> Vary {
        Vary {
            name: name.to_owned(),
            start,
            stop,
            n,
        }
    }

    #[test]
    fn values_are_spaced_inclusively_with_exact_ends() {
        let vals = vary("gait.period", 0.5, 2.0, 4).values();
        // 0.5 + 1.5 k / 3: exact to rounding (1e-15); the ends are exact by construction.
        for (a, b) in vals.iter().zip([0.5, 1.0, 1.5, 2.0]) {
            assert!((a - b).abs() < 1e-15, "{a} vs {b}");
        }
        assert_eq!(vals[3].to_bits(), 2.0f64.to_bits());
        let one = vary("robot.mass[3]", 7.0, 9.0, 1).values();
        assert_eq!(one.len(), 1);
        assert_eq!(one[0].to_bits(), 7.0f64.to_bits());
    }

    #[test]
    fn a_grid_rejects_none_too_many_unknown_bad_ranges_and_duplicates() {
        let c = Case::default();
        assert_eq!(Grid::new(vec![], &c).unwrap_err(), GridError::Empty);
        let three = vec![
            vary("gait.period", 1.0, 2.0, 2),
            vary("gait.alpha", 0.0, 1.0, 2),
            vary("gait.tf", 1.0, 2.0, 2),
        ];
        assert_eq!(
            Grid::new(three, &c).unwrap_err(),
            GridError::TooMany { count: 3 }
        );
        for name in ["gait.perio", "gait.projection", "robot.mass[7]"] {
            assert!(
                matches!(
                    Grid::new(vec![vary(name, 1.0, 2.0, 3)], &c),
                    Err(GridError::UnknownName { .. })
                ),
                "{name}"
            );
        }
        for (start, stop, n) in [(f64::NAN, 2.0, 3), (1.0, f64::INFINITY, 3), (1.0, 2.0, 0)] {
            assert!(matches!(
                Grid::new(vec![vary("gait.period", start, stop, n)], &c),
                Err(GridError::BadRange { .. })
            ));
        }
        for [a, b] in [
            ["gait.alpha", "gait.alpha"],
            ["robot.mass", "robot.mass[1]"],
            ["robot.mass[1]", "robot.mass[ 1]"],
        ] {
            assert!(
                matches!(
                    Grid::new(vec![vary(a, 1.0, 2.0, 2), vary(b, 1.0, 2.0, 2)], &c),
                    Err(GridError::Duplicate { .. })
                ),
                "{a} {b}"
            );
        }
        let distinct = vec![
            vary("robot.mass[1]", 1.0, 2.0, 2),
            vary("robot.mass[2]", 1.0, 2.0, 2),
        ];
        assert!(Grid::new(distinct, &c).is_ok());
        let big = vec![
            vary("gait.period", 1.0, 2.0, 1001),
            vary("gait.alpha", 0.0, 1.0, 1000),
        ];
        assert!(matches!(
            Grid::new(big, &c),
            Err(GridError::TooLarge { .. })
        ));
    }

    #[test]
    fn grid_order_has_the_first_vary_slow() {
        let c = Case::default();
        let g = Grid::new(
            vec![
                vary("gait.period", 1.0, 2.0, 2),
                vary("gait.alpha", 0.0, 1.0, 3),
            ],
            &c,
        )
        .unwrap();
        assert_eq!(g.len(), 6);
        assert_eq!(g.index(0), vec![0, 0]);
        assert_eq!(g.index(1), vec![0, 1]);
        assert_eq!(g.index(3), vec![1, 0]);
        assert_eq!(g.index(5), vec![1, 2]);
        assert_eq!(g.point(5)[1].to_bits(), 1.0f64.to_bits());
    }
}
