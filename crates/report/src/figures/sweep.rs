//! Sweep figures (issue 7): a metric over a 2-D parameter grid as a heat map, and over a
//! 1-D parameter as a line; failed runs are marked, never silently dropped.

use plotters::element::Rectangle;
use plotters::style::Color;
use plotters::style::text_anchor::{HPos, VPos};

use super::canvas::{
    self, Axis, Decor, LegendEntry, Marker, Panel, SeriesStyle, draw_err, draw_legend,
    legend_height, u,
};
use super::heat::{ColourScale, colour_bar, dark};
use super::{Figure, FigureError};
use crate::style::{self, STYLE, format_value};

/// Input of [`sweep_heatmap`]: `values[j][i]` is the metric at (`x[i]`, `y[j]`); `None`
/// (or a non-finite value) marks a failed run.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SweepHeatmapInput {
    /// Case-file key varied along x, e.g. `gait.alpha`.
    pub x_name: String,
    /// Its unit, e.g. `rad` (empty for none).
    pub x_unit: String,
    /// Case-file key varied along y.
    pub y_name: String,
    /// Its unit.
    pub y_unit: String,
    /// Name of the metric, e.g. `max tracking error`.
    pub metric: String,
    /// Its unit.
    pub metric_unit: String,
    /// Grid values along x, ascending.
    pub x: Vec<f64>,
    /// Grid values along y, ascending.
    pub y: Vec<f64>,
    /// The metric, one row per y value.
    pub values: Vec<Vec<Option<f64>>>,
    /// Colour on a log₁₀ scale (for metrics spanning decades).
    pub log: bool,
}

/// Input of [`sweep_line`]: `y[i]` is the metric at `x[i]`; `None` marks a failed run.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SweepLineInput {
    /// Case-file key varied, e.g. `gait.period`.
    pub x_name: String,
    /// Its unit.
    pub x_unit: String,
    /// Name of the metric.
    pub metric: String,
    /// Its unit.
    pub metric_unit: String,
    /// Parameter values, ascending.
    pub x: Vec<f64>,
    /// The metric at each value.
    pub y: Vec<Option<f64>>,
    /// Log₁₀ y axis.
    pub log: bool,
}

fn with_unit(name: &str, unit: &str) -> String {
    if unit.is_empty() {
        name.to_string()
    } else {
        format!("{name} ({unit})")
    }
}

/// Cell edges around grid values: midpoints between neighbours, half a step beyond the ends.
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

fn ok(v: Option<f64>, log: bool) -> Option<f64> {
    v.filter(|x| x.is_finite() && (!log || *x > 0.0))
}

/// Sweep heat map: one coloured cell per grid point (viridis, colour bar at the right), the
/// value written in the cell when the grid is small enough, failed runs as white cells
/// with a cross.
pub fn sweep_heatmap(input: &SweepHeatmapInput) -> Result<Figure, FigureError> {
    let file = "sweep_heatmap.svg";
    if input.values.len() != input.y.len() {
        return Err(FigureError::LengthMismatch {
            figure: file.into(),
            series: "values".into(),
            expected: input.y.len(),
            found: input.values.len(),
        });
    }
    for (j, row) in input.values.iter().enumerate() {
        if row.len() != input.x.len() {
            return Err(FigureError::LengthMismatch {
                figure: file.into(),
                series: format!("values[{j}]"),
                expected: input.x.len(),
                found: row.len(),
            });
        }
    }
    if input.x.is_empty() || input.y.is_empty() {
        return Err(FigureError::NoData {
            figure: file.into(),
        });
    }
    let good: Vec<f64> = input
        .values
        .iter()
        .flatten()
        .filter_map(|v| ok(*v, input.log))
        .collect();
    let failed = input
        .values
        .iter()
        .flatten()
        .filter(|v| ok(**v, input.log).is_none())
        .count();
    let total = input.x.len() * input.y.len();
    let metric_title = with_unit(&input.metric, &input.metric_unit);
    let axis = match canvas::finite_range([good.as_slice()]) {
        Some((lo, hi)) if input.log => Axis::log(lo, hi, &metric_title),
        Some((lo, hi)) => Axis::linear(lo, hi, &metric_title, 5),
        None => Axis::linear(0.0, 1.0, &metric_title, 5),
    };
    let scale = ColourScale { axis };
    let xe = edges(&input.x);
    let ye = edges(&input.y);
    let fail_style = SeriesStyle::markers(style::BLACK, Marker::Cross);
    let legend = if failed > 0 {
        vec![LegendEntry::new(
            &format!("failed run ({failed} of {total})"),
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
        // Values are written into the cells only if every label fits its cell.
        let narrowest = (0..input.x.len())
            .map(|i| (panel.px(xe[i + 1], ye[0]).0 - panel.px(xe[i], ye[0]).0).abs())
            .min()
            .unwrap_or(0);
        let lowest = (0..input.y.len())
            .map(|j| (panel.px(xe[0], ye[j]).1 - panel.px(xe[0], ye[j + 1]).1).abs())
            .min()
            .unwrap_or(0);
        let widest = good
            .iter()
            .map(|v| canvas::text_w(&format_value(*v), STYLE.annotation_px))
            .max()
            .unwrap_or(0);
        let annotate = (widest as f64) < 0.9 * narrowest as f64
            && canvas::uf(STYLE.annotation_px * 1.2) < lowest as f64;
        for (j, row) in input.values.iter().enumerate() {
            for (i, v) in row.iter().enumerate() {
                let a = panel.px(xe[i], ye[j + 1]);
                let b = panel.px(xe[i + 1], ye[j]);
                let centre = ((a.0 + b.0) / 2, (a.1 + b.1) / 2);
                match ok(*v, input.log) {
                    Some(val) => {
                        let c = scale.colour(val).unwrap_or(style::WHITE);
                        // One unit of overlap hides anti-aliasing seams between cells.
                        let b1 = (b.0 + 1, b.1 + 1);
                        area.draw(&Rectangle::new([a, b1], c.filled()))
                            .map_err(draw_err)?;
                        if annotate {
                            canvas::text_coloured(
                                area,
                                &format_value(val),
                                centre,
                                STYLE.annotation_px,
                                (HPos::Center, VPos::Center),
                                false,
                                if dark(c) { style::WHITE } else { style::BLACK },
                            )?;
                        }
                    }
                    None => {
                        canvas::draw_marker(area, centre, Marker::Cross, style::BLACK, u(6))?;
                    }
                }
            }
        }
        panel.draw_axes(area)?;
        let bar = canvas::Rect::new(
            bar_area.x0 + u(12),
            panel.plot.y0,
            bar_area.x1,
            panel.plot.y1,
        );
        colour_bar(area, bar, &scale)?;
        draw_legend(area, strip, &legend)
    })?;
    let range = match canvas::finite_range([good.as_slice()]) {
        Some((lo, hi)) => format!("from {} to {}", format_value(lo), format_value(hi)),
        None => "no successful run".to_string(),
    };
    let caption = format!(
        "{} over {} × {} ({} × {} grid), {range} {}; crosses mark the {failed} failed runs.",
        input.metric,
        input.x_name,
        input.y_name,
        input.x.len(),
        input.y.len(),
        input.metric_unit
    );
    Ok(Figure {
        file_name: file.to_string(),
        title: format!(
            "Sweep: {} over {} and {}",
            input.metric, input.x_name, input.y_name
        ),
        caption,
        svg,
    })
}

/// Sweep line: the metric against one parameter, line and dots through the successful
/// runs (broken at failures), failed runs as crosses on the bottom edge.
pub fn sweep_line(input: &SweepLineInput) -> Result<Figure, FigureError> {
    let file = "sweep_line.svg";
    if input.y.len() != input.x.len() {
        return Err(FigureError::LengthMismatch {
            figure: file.into(),
            series: "y".into(),
            expected: input.x.len(),
            found: input.y.len(),
        });
    }
    let ys: Vec<f64> = input
        .y
        .iter()
        .map(|v| ok(*v, input.log).unwrap_or(f64::NAN))
        .collect();
    let failed = ys.iter().filter(|v| v.is_nan()).count();
    if input.x.is_empty() {
        return Err(FigureError::NoData {
            figure: file.into(),
        });
    }
    let (xlo, xhi) = canvas::finite_range([input.x.as_slice()]).unwrap_or((0.0, 1.0));
    let metric_title = with_unit(&input.metric, &input.metric_unit);
    let y_axis = match canvas::finite_range([ys.as_slice()]) {
        Some((lo, hi)) if input.log => Axis::log(lo, hi, &metric_title),
        Some((lo, hi)) => Axis::linear_data(lo, hi, &metric_title, 6),
        None => Axis::linear(0.0, 1.0, &metric_title, 5),
    };
    let line = SeriesStyle::solid(style::BLUE).with_marker(Marker::Dot, 200, 0.0);
    let fail_style = SeriesStyle::markers(style::VERMILLION, Marker::Cross);
    let mut legend = vec![LegendEntry::new(&input.metric, line)];
    if failed > 0 {
        legend.push(LegendEntry::new(
            &format!("failed run ({failed} of {})", ys.len()),
            fail_style,
        ));
    }
    let size = (STYLE.width, STYLE.height);
    let svg = canvas::render(size, |area| {
        let full = canvas::full(size);
        let (strip, rest) = full.split_top(legend_height(full.width(), &legend));
        let x = Axis::linear_data(xlo, xhi, &with_unit(&input.x_name, &input.x_unit), 6);
        let panel = Panel::new(rest, x, y_axis.clone(), Decor::default());
        panel.draw_axes(area)?;
        panel.series(area, &input.x, &ys, &line)?;
        for (x, y) in input.x.iter().zip(&ys) {
            if y.is_nan() && x.is_finite() {
                let (px, py) = panel.px(*x, panel.y.lo);
                canvas::draw_marker(
                    area,
                    (px, py - u(7)),
                    Marker::Cross,
                    style::VERMILLION,
                    u(5),
                )?;
            }
        }
        draw_legend(area, strip, &legend)
    })?;
    let caption = format!(
        "{} against {} ({} runs); crosses on the bottom edge mark the {failed} failed runs.",
        input.metric,
        input.x_name,
        ys.len()
    );
    Ok(Figure {
        file_name: file.to_string(),
        title: format!("Sweep: {} over {}", input.metric, input.x_name),
        caption,
        svg,
    })
}
