//! The sweep figure: a heat map for a 2-D grid, a line for a 1-D grid, of one [`Metric`], in
//! the shared style ([`crate::style`]); failed points are crosses.
//!
//! * Magnitudes (max |U1|, max |U|, tracking error) and every 1-D sweep use the report's shared
//!   figures [`crate::figures::sweep_heatmap`] (viridis, log₁₀ colour when the values span more
//!   than two decades) and [`crate::figures::sweep_line`].
//! * Signed metrics on a 2-D grid (min swing-ankle height, step length) use [`diverging_heatmap`]:
//!   a red–white–blue map centred at 0 (red below zero, blue above, each side scaled to its
//!   own extreme), so the sign boundary — for the foot height, where the swing foot stops
//!   going through the ground — is the white band between the two colours. Failed points are
//!   grey cells with a black cross.

use plotters::element::Rectangle;
use plotters::style::text_anchor::{HPos, VPos};
use plotters::style::{Color, RGBColor, ShapeStyle};

use super::{Grid, Metric, PointResult, key_unit};
use crate::figures::canvas::{
    self, Axis, Decor, LegendEntry, Marker, Panel, Rect, SeriesStyle, draw_err, draw_legend,
    legend_height, stroke, text, u, uf,
};
use crate::figures::{self, Figure, FigureError, SweepHeatmapInput, SweepLineInput};
use crate::style::{self, STYLE, TickLabels, nice_ticks};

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

/// The values of a [`super::Vary`] in ascending order, and the map from a grid index to its
/// position in that order (the shared figures want ascending axes; `START > STOP` is allowed).
fn ascending(v: &super::Vary) -> (Vec<f64>, impl Fn(usize) -> usize) {
    let mut values = v.values();
    let reversed = v.stop < v.start;
    if reversed {
        values.reverse();
    }
    let n = v.n;
    (values, move |i: usize| if reversed { n - 1 - i } else { i })
}

/// The figure of `metric` over the grid (results in grid order, as [`super::run`] returns).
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
    match grid.vary.as_slice() {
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
            if !metric.is_magnitude() {
                return diverging_heatmap(&SweepHeatmapInput {
                    x_name: x.name.clone(),
                    x_unit: key_unit(&x.name).into(),
                    y_name: y.name.clone(),
                    y_unit: key_unit(&y.name).into(),
                    metric: metric.label().into(),
                    metric_unit: metric.unit().into(),
                    x: xs,
                    y: ys,
                    values,
                    log: false,
                });
            }
            let flat: Vec<Option<f64>> = values.iter().flatten().copied().collect();
            let log = use_log(metric, &flat);
            figures::sweep_heatmap(&SweepHeatmapInput {
                x_name: x.name.clone(),
                x_unit: key_unit(&x.name).into(),
                y_name: y.name.clone(),
                y_unit: key_unit(&y.name).into(),
                metric: metric.label().into(),
                metric_unit: metric.unit().into(),
                x: xs,
                y: ys,
                values,
                log,
            })
        }
        _ => Err(FigureError::NoData {
            figure: "sweep.svg".into(),
        }),
    }
}

/// ColorBrewer RdBu (reversed so that negative is red), five anchors from the most negative
/// (0) through white (0.5) to the most positive (1).
const RDBU: [(u8, u8, u8); 5] = [
    (178, 24, 43),
    (239, 138, 98),
    (247, 247, 247),
    (103, 169, 207),
    (33, 102, 172),
];

/// Colour of failed cells: grey, distinct from every colour of [`RDBU`].
const FAILED: RGBColor = style::GREY;

fn rdbu(f: f64) -> RGBColor {
    let f = if f.is_finite() {
        f.clamp(0.0, 1.0)
    } else {
        0.5
    };
    let x = f * (RDBU.len() - 1) as f64;
    let i = (x.floor() as usize).min(RDBU.len() - 2);
    let w = x - i as f64;
    let (a, b) = (RDBU[i], RDBU[i + 1]);
    let mix = |p: u8, q: u8| (p as f64 + w * (q as f64 - p as f64)).round() as u8;
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// A two-slope colour scale: `lo ≤ 0 ≤ hi`, [lo, 0] → [0, 0.5] and [0, hi] → [0.5, 1].
#[derive(Clone, Copy, Debug)]
struct TwoSlope {
    lo: f64,
    hi: f64,
}

impl TwoSlope {
    fn new(values: &[f64]) -> TwoSlope {
        let lo = values.iter().copied().fold(0.0, f64::min);
        let hi = values.iter().copied().fold(0.0, f64::max);
        TwoSlope { lo, hi }
    }
    fn frac(&self, v: f64) -> f64 {
        if v < 0.0 && self.lo < 0.0 {
            0.5 * (1.0 - v / self.lo)
        } else if v > 0.0 && self.hi > 0.0 {
            0.5 + 0.5 * v / self.hi
        } else {
            0.5
        }
    }
    /// The used part of [0, 1]: from the lowest to the highest value's fraction.
    fn span(&self) -> (f64, f64) {
        (self.frac(self.lo), self.frac(self.hi))
    }
    /// Ticks: nice ticks on each side of 0 (0 itself always), with their labels.
    fn ticks(&self) -> Vec<(f64, String)> {
        let mut out = Vec::new();
        for (a, b) in [(self.lo, 0.0), (0.0, self.hi)] {
            if b - a > 0.0 {
                let t = nice_ticks(a, b, 3);
                let f = TickLabels::for_ticks(&t);
                for v in t.values.into_iter().filter(|v| *v >= a && *v <= b) {
                    if !out
                        .iter()
                        .any(|(w, _): &(f64, String)| (w - v).abs() <= 1e-12 * (b - a))
                    {
                        out.push((v, f.format(v)));
                    }
                }
            }
        }
        if !out.iter().any(|(v, _)| *v == 0.0) {
            out.push((0.0, "0".into()));
        }
        out
    }
}

fn edges(v: &[f64]) -> Vec<f64> {
    match v.len() {
        0 => vec![],
        1 => vec![v[0] - 0.5, v[0] + 0.5],
        n => {
            let mut e = Vec::with_capacity(n + 1);
            e.push(v[0] - 0.5 * (v[1] - v[0]));
            for w in v.windows(2) {
                e.push(0.5 * (w[0] + w[1]));
            }
            e.push(v[n - 1] + 0.5 * (v[n - 1] - v[n - 2]));
            e
        }
    }
}

fn with_unit(name: &str, unit: &str) -> String {
    if unit.is_empty() {
        name.to_owned()
    } else {
        format!("{name} ({unit})")
    }
}

/// A signed metric over a 2-D grid: red below 0, white at 0, blue above (see the module
/// documentation); `values[j][i]` at (`x[i]`, `y[j]`), `None` or non-finite = failed run.
pub fn diverging_heatmap(input: &SweepHeatmapInput) -> Result<Figure, FigureError> {
    let file = "sweep.svg";
    if input.values.len() != input.y.len() || input.values.iter().any(|r| r.len() != input.x.len())
    {
        return Err(FigureError::LengthMismatch {
            figure: file.into(),
            series: "values".into(),
            expected: input.x.len() * input.y.len(),
            found: input.values.iter().map(Vec::len).sum(),
        });
    }
    if input.x.is_empty() || input.y.is_empty() {
        return Err(FigureError::NoData {
            figure: file.into(),
        });
    }
    let ok = |v: &Option<f64>| v.filter(|x| x.is_finite());
    let good: Vec<f64> = input.values.iter().flatten().filter_map(ok).collect();
    let total = input.x.len() * input.y.len();
    let failed = total - good.len();
    let negative = good.iter().filter(|v| **v < 0.0).count();
    let scale = TwoSlope::new(&good);
    let xe = edges(&input.x);
    let ye = edges(&input.y);
    let fail_style = SeriesStyle::markers(style::BLACK, Marker::Cross);
    let legend = if failed > 0 {
        vec![LegendEntry::new(
            &format!("failed run, grey ({failed} of {total})"),
            fail_style,
        )]
    } else {
        vec![]
    };
    let size = (STYLE.width, STYLE.height * 4 / 3);
    let svg = canvas::render(size, |area| {
        let full = canvas::full(size);
        let (strip, rest) = full.split_top(legend_height(full.width(), &legend));
        let (plot_area, bar_area) = rest.split_right(u(100));
        let x = Axis::linear(
            xe[0],
            xe[xe.len() - 1],
            &with_unit(&input.x_name, &input.x_unit),
            5,
        );
        let y = Axis::linear(
            ye[0],
            ye[ye.len() - 1],
            &with_unit(&input.y_name, &input.y_unit),
            5,
        );
        let panel = Panel::new(
            plot_area,
            x,
            y,
            Decor {
                grid: false,
                ..Decor::default()
            },
        );
        let r = u(6).min(
            (panel.plot.width() / (2 * input.x.len() as i32))
                .min(panel.plot.height() / (2 * input.y.len() as i32))
                .max(u(1)),
        );
        for (j, row) in input.values.iter().enumerate() {
            for (i, v) in row.iter().enumerate() {
                let a = panel.px(xe[i], ye[j + 1]);
                let b = panel.px(xe[i + 1], ye[j]);
                let c = ok(v).map_or(FAILED, |val| rdbu(scale.frac(val)));
                // One unit of overlap hides anti-aliasing seams between cells.
                area.draw(&Rectangle::new([a, (b.0 + 1, b.1 + 1)], c.filled()))
                    .map_err(draw_err)?;
                if ok(v).is_none() {
                    let centre = ((a.0 + b.0) / 2, (a.1 + b.1) / 2);
                    canvas::draw_marker(area, centre, Marker::Cross, style::BLACK, r)?;
                }
            }
        }
        panel.draw_axes(area)?;
        let bar = Rect::new(
            bar_area.x0 + u(12),
            panel.plot.y0,
            bar_area.x1,
            panel.plot.y1,
        );
        two_slope_bar(
            area,
            bar,
            &scale,
            &with_unit(&input.metric, &input.metric_unit),
        )?;
        draw_legend(area, strip, &legend)
    })?;
    let range = match (
        good.iter().copied().reduce(f64::min),
        good.iter().copied().reduce(f64::max),
    ) {
        (Some(lo), Some(hi)) => format!(
            "from {} to {}",
            style::format_value(lo),
            style::format_value(hi)
        ),
        _ => "no successful run".to_owned(),
    };
    Ok(Figure {
        file_name: file.to_owned(),
        title: format!(
            "Sweep: {} over {} and {}",
            input.metric, input.x_name, input.y_name
        ),
        caption: format!(
            "{} over {} × {} ({} × {} grid), {range} {}; red cells are below zero ({negative} of \
             {total}), blue above, grey crosses the {failed} failed runs.",
            input.metric,
            input.x_name,
            input.y_name,
            input.x.len(),
            input.y.len(),
            input.metric_unit
        ),
        svg,
    })
}

/// The colour bar of a [`TwoSlope`] scale, over the part of the map the data use.
fn two_slope_bar(
    area: &canvas::Area,
    rect: Rect,
    scale: &TwoSlope,
    title: &str,
) -> Result<(), FigureError> {
    let bar = Rect::new(rect.x0, rect.y0, rect.x0 + u(14), rect.y1);
    let (f_lo, f_hi) = scale.span();
    let (f_lo, f_hi) = if f_hi > f_lo {
        (f_lo, f_hi)
    } else {
        (0.0, 1.0)
    };
    // Bar position (0 bottom, 1 top) of a colour-map fraction.
    let pos = |f: f64| (f - f_lo) / (f_hi - f_lo);
    let y_of = |p: f64| bar.y1 - (p * bar.height() as f64).round() as i32;
    let steps = 64;
    for k in 0..steps {
        let (p0, p1) = (k as f64 / steps as f64, (k + 1) as f64 / steps as f64);
        let c = rdbu(f_lo + 0.5 * (p0 + p1) * (f_hi - f_lo));
        area.draw(&Rectangle::new(
            [(bar.x0, y_of(p1) - 1), (bar.x1, y_of(p0))],
            c.filled(),
        ))
        .map_err(draw_err)?;
    }
    let thin = ShapeStyle::from(style::BLACK).stroke_width(stroke(STYLE.thin_line_width));
    canvas::outline(area, (bar.x0, bar.y0), (bar.x1, bar.y1), thin)?;
    for (v, label) in scale.ticks() {
        let y = y_of(pos(scale.frac(v)));
        area.draw(&plotters::element::PathElement::new(
            vec![(bar.x1, y), (bar.x1 + u(4), y)],
            thin,
        ))
        .map_err(draw_err)?;
        text(
            area,
            &label,
            (bar.x1 + u(6), y),
            STYLE.tick_px,
            (HPos::Left, VPos::Center),
            false,
        )?;
    }
    text(
        area,
        title,
        (
            rect.x1 - uf(STYLE.label_px * 1.2) as i32,
            (rect.y0 + rect.y1) / 2,
        ),
        STYLE.label_px,
        (HPos::Center, VPos::Top),
        true,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn two_slope_puts_zero_at_white_and_the_extremes_at_the_ends() {
        let s = TwoSlope::new(&[-0.01, 0.0, 0.2]);
        // Exact: the fractions are ratios of the same floats (−0.01/−0.01 = 1, 0.2/0.2 = 1).
        assert_eq!(s.frac(-0.01).to_bits(), 0.0f64.to_bits());
        assert_eq!(s.frac(0.0).to_bits(), 0.5f64.to_bits());
        assert_eq!(s.frac(0.2).to_bits(), 1.0f64.to_bits());
        assert_eq!(rdbu(0.5), RGBColor(247, 247, 247));
        assert!(
            s.ticks()
                .iter()
                .any(|(v, l)| *v == 0.0 && l.chars().all(|c| c == '0' || c == '.'))
        );
        // Only positive data: the bar starts at white (0).
        let p = TwoSlope::new(&[0.1, 0.3]);
        assert_eq!(p.span().0.to_bits(), 0.5f64.to_bits());
    }
}
