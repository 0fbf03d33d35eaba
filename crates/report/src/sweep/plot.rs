//! The sweep figure: a heat map for a 2-D grid, a line for a 1-D grid, of one [`Metric`], in
//! the shared style ([`crate::style`]); failed points are crosses.
//!
//! * Magnitudes (max |U1|, max |U|, tracking error) and every 1-D sweep use the report's shared
//!   figures [`crate::figures::sweep_heatmap`] (viridis, log₁₀ colour when the values span more
//!   than two decades) and [`crate::figures::sweep_line`].
//! * Signed metrics on a 2-D grid (min swing-ankle height, step length) use
//!   [`crate::figures::sweep_heatmap_diverging`], the same heat map with a red–white–blue map
//!   centred at 0 (red below zero, blue above, each side scaled to its own extreme), so the
//!   sign boundary — for the foot height, where the swing foot stops going through the
//!   ground — is the white band between the two colours. Failed points are grey cells with a
//!   black cross.

use crate::figures::{self, Figure, FigureError, SweepHeatmapInput, SweepLineInput};
use gait::sweep::{Grid, Metric, PointResult, Vary, key_unit};

/// Whether a magnitude metric is drawn on a log₁₀ scale: all plotted values positive and
/// spanning more than two decades.
fn use_log(metric: Metric, values: &[Option<f64>]) -> bool {
    if !metric.is_magnitude() {
        return false;
    }
    let good: Vec<f64> = values
        .iter()
        .flatten()
        .copied()
        .filter(|v| v.is_finite())
        .collect();
    let lo = good.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = good.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    !good.is_empty() && lo > 0.0 && hi / lo > 100.0
}

/// The values of a [`Vary`] in ascending order, and the map from a grid index to its
/// position in that order (the shared figures want ascending axes; `START > STOP` is allowed).
fn ascending(v: &Vary) -> (Vec<f64>, impl Fn(usize) -> usize) {
    let mut values = v.values();
    let reversed = v.stop < v.start;
    if reversed {
        values.reverse();
    }
    let n = v.n;
    (values, move |i: usize| if reversed { n - 1 - i } else { i })
}

/// The figure of `metric` over the grid (results in grid order, as `gait::sweep::run` returns).
pub fn figure(grid: &Grid, metric: Metric, results: &[PointResult]) -> Result<Figure, FigureError> {
    // A point whose run failed is drawn as failed even if the metric itself was computed
    // (e.g. the closed-form foot height of a point whose closed loop did not integrate).
    let value = |r: &PointResult| {
        if r.failure.is_some() {
            None
        } else {
            metric.of(r)
        }
    };
    match grid.vary() {
        [x] => {
            let (xs, xi) = ascending(x);
            let mut y = vec![None; x.n];
            for r in results {
                y[xi(r.index[0])] = value(r);
            }
            let log = use_log(metric, &y);
            figures::sweep_line(&SweepLineInput {
                x_name: x.name.clone(),
                x_unit: key_unit(&x.name).into(),
                metric: metric.label().into(),
                metric_unit: metric.unit().into(),
                x: xs,
                y,
                log,
            })
        }
        [x, y] => {
            // values[j][i] is the metric at (x_i, y_j); results are x-slow.
            let (xs, xi) = ascending(x);
            let (ys, yi) = ascending(y);
            let mut values = vec![vec![None; x.n]; y.n];
            for r in results {
                values[yi(r.index[1])][xi(r.index[0])] = value(r);
            }
            let input = SweepHeatmapInput {
                x_name: x.name.clone(),
                x_unit: key_unit(&x.name).into(),
                y_name: y.name.clone(),
                y_unit: key_unit(&y.name).into(),
                metric: metric.label().into(),
                metric_unit: metric.unit().into(),
                x: xs,
                y: ys,
                log: use_log(metric, &values.concat()),
                values,
            };
            if metric.is_magnitude() {
                figures::sweep_heatmap(&input)
            } else {
                figures::sweep_heatmap_diverging(&input)
            }
        }
        _ => Err(FigureError::NoData {
            figure: "sweep.svg".into(),
        }),
    }
}
