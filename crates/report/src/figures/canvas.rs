//! Drawing primitives shared by all figures: axes, panels, series, legends.
//!
//! Layout is done here in pixel coordinates on a plotters `DrawingArea` (SVG backend), so
//! every figure gets the same frame, inward ticks, tick labels from [`crate::style`] and a
//! legend strip outside the data.

use plotters::backend::SVGBackend;
use plotters::coord::Shift;
use plotters::drawing::{DrawingArea, IntoDrawingArea};
use plotters::element::{Circle, DashedPathElement, PathElement, Polygon, Rectangle, Text};
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::{
    Color, FontDesc, FontFamily, FontStyle, FontTransform, RGBColor, ShapeStyle, TextStyle,
};

use super::FigureError;
use crate::style::{self, STYLE, TickLabels};

/// The drawing surface of one figure.
pub(crate) type Area<'a> = DrawingArea<SVGBackend<'a>, Shift>;

/// Renders a figure of `size` into an SVG string.
pub(crate) fn render<F>(size: (u32, u32), draw: F) -> Result<String, FigureError>
where
    F: FnOnce(&Area) -> Result<(), FigureError>,
{
    let mut svg = String::new();
    let inner = (size.0 * S as u32, size.1 * S as u32);
    {
        let area = SVGBackend::with_string(&mut svg, inner).into_drawing_area();
        area.fill(&style::WHITE).map_err(draw_err)?;
        draw(&area)?;
        area.present().map_err(draw_err)?;
    }
    // Drawn on an S-times finer grid (plotters' SVG coordinates are integers), shown at the
    // style's size: only the root element's width/height change, the viewBox keeps the grid.
    let old = format!("<svg width=\"{}\" height=\"{}\"", inner.0, inner.1);
    let new = format!("<svg width=\"{}\" height=\"{}\"", size.0, size.1);
    Ok(svg.replacen(&old, &new, 1))
}

/// Internal drawing units per SVG user unit.
///
/// plotters' SVG backend writes integer coordinates; drawing on a 4× finer grid keeps lines
/// smooth (resolution 1/576 in at the journal size).
pub(crate) const S: i32 = 4;

/// User units → internal drawing units.
pub(crate) fn u(v: i32) -> i32 {
    v * S
}

/// User units (fractional) → internal drawing units.
pub(crate) fn uf(v: f64) -> f64 {
    v * S as f64
}

/// Estimated width of `s` at font size `px` (user units), in internal units.
pub(crate) fn text_w(s: &str, px: f64) -> i32 {
    uf(STYLE.text_width(s, px)).ceil() as i32
}

/// A stroke width in user units as an internal stroke width.
pub(crate) fn stroke(w: u32) -> u32 {
    w * S as u32
}

/// Converts a plotters error into [`FigureError::Draw`].
pub(crate) fn draw_err<E: std::fmt::Display>(e: E) -> FigureError {
    FigureError::Draw(e.to_string())
}

/// A pixel rectangle, `x0 < x1`, `y0 < y1` (y down).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Rect {
    pub x0: i32,
    pub y0: i32,
    pub x1: i32,
    pub y1: i32,
}

impl Rect {
    pub fn new(x0: i32, y0: i32, x1: i32, y1: i32) -> Rect {
        Rect { x0, y0, x1, y1 }
    }
    pub fn width(&self) -> i32 {
        self.x1 - self.x0
    }
    pub fn height(&self) -> i32 {
        self.y1 - self.y0
    }
    /// Splits into `rows` × `cols` cells (row-major).
    pub fn grid(&self, rows: usize, cols: usize, gap_x: i32, gap_y: i32) -> Vec<Rect> {
        let rows_i = rows.max(1) as i32;
        let cols_i = cols.max(1) as i32;
        let w = (self.width() - gap_x * (cols_i - 1)) / cols_i;
        let h = (self.height() - gap_y * (rows_i - 1)) / rows_i;
        let mut out = Vec::new();
        for r in 0..rows_i {
            for c in 0..cols_i {
                let x0 = self.x0 + c * (w + gap_x);
                let y0 = self.y0 + r * (h + gap_y);
                out.push(Rect::new(x0, y0, x0 + w, y0 + h));
            }
        }
        out
    }
    /// Splits off a strip of `h` pixels at the top: (strip, rest).
    pub fn split_top(&self, h: i32) -> (Rect, Rect) {
        let y = (self.y0 + h).min(self.y1);
        (
            Rect::new(self.x0, self.y0, self.x1, y),
            Rect::new(self.x0, y, self.x1, self.y1),
        )
    }
    /// Splits off a strip of `w` pixels at the right: (rest, strip).
    pub fn split_right(&self, w: i32) -> (Rect, Rect) {
        let x = (self.x1 - w).max(self.x0);
        (
            Rect::new(self.x0, self.y0, x, self.y1),
            Rect::new(x, self.y0, self.x1, self.y1),
        )
    }
}

/// The whole figure as a rectangle inside the outer margin.
pub(crate) fn full(size: (u32, u32)) -> Rect {
    let m = u(STYLE.margin);
    Rect::new(m, m, u(size.0 as i32) - m, u(size.1 as i32) - m)
}

/// A text style in the shared font at `px` user units.
pub(crate) fn font(px: f64, color: RGBColor, h: HPos, v: VPos) -> TextStyle<'static> {
    // The SVG backend writes font-size = size / 1.24 (its point-to-pixel factor); undo it so
    // the written size is `px`.
    let desc = FontDesc::new(
        FontFamily::Name(style::FONT_FAMILY),
        uf(px) * 1.24,
        FontStyle::Normal,
    );
    TextStyle {
        font: desc,
        color: color.to_backend_color(),
        pos: Pos::new(h, v),
    }
}

/// Draws `text` at `(x, y)` anchored by `h`/`v`; `rotate` turns it to read bottom-up.
pub(crate) fn text(
    area: &Area,
    s: &str,
    at: (i32, i32),
    px: f64,
    anchor: (HPos, VPos),
    rotate: bool,
) -> Result<(), FigureError> {
    text_coloured(area, s, at, px, anchor, rotate, style::BLACK)
}

/// [`text`] in a colour.
pub(crate) fn text_coloured(
    area: &Area,
    s: &str,
    at: (i32, i32),
    px: f64,
    anchor: (HPos, VPos),
    rotate: bool,
    color: RGBColor,
) -> Result<(), FigureError> {
    let mut st = font(px, color, anchor.0, anchor.1);
    if rotate {
        st.font = st.font.transform(FontTransform::Rotate270);
    }
    area.draw(&Text::new(s.to_string(), at, st))
        .map_err(draw_err)
}

/// One axis: range, ticks with labels, title, and whether values are shown in log₁₀.
#[derive(Clone, Debug)]
pub(crate) struct Axis {
    /// Lower end in axis space (log₁₀ of the value for a log axis).
    pub lo: f64,
    /// Upper end in axis space.
    pub hi: f64,
    /// Major ticks in axis space.
    pub ticks: Vec<f64>,
    /// Labels of the major ticks.
    pub labels: Vec<String>,
    /// Minor ticks in axis space (log axes: 2..9 × 10ⁿ).
    pub minor: Vec<f64>,
    /// Axis title with unit.
    pub title: String,
    /// Whether the axis is logarithmic.
    pub log: bool,
}

impl Axis {
    /// A linear axis over `[lo, hi]` with about `target` ticks.
    pub fn linear(lo: f64, hi: f64, title: &str, target: usize) -> Axis {
        let (lo, hi) = style::widen_range(lo, hi);
        let t = style::nice_ticks(lo, hi, target);
        let labels = TickLabels::labels(&t);
        Axis {
            lo,
            hi,
            ticks: t.values,
            labels,
            minor: Vec::new(),
            title: title.to_string(),
            log: false,
        }
    }

    /// A linear axis padded by 4 % around the data range `[lo, hi]`.
    pub fn linear_data(lo: f64, hi: f64, title: &str, target: usize) -> Axis {
        let (lo, hi) = style::padded_range(lo, hi, 0.04);
        Axis::linear(lo, hi, title, target)
    }

    /// Like [`Axis::linear_data`], but at least `min_span` wide (centred on the data), so a
    /// nearly constant series is not blown up into rounding noise.
    pub fn linear_data_min(lo: f64, hi: f64, title: &str, target: usize, min_span: f64) -> Axis {
        let (lo, hi) = if lo.is_finite() && hi.is_finite() {
            (lo.min(hi), lo.max(hi))
        } else {
            style::widen_range(lo, hi)
        };
        let (lo, hi) = if hi - lo < min_span {
            let c = 0.5 * (lo + hi);
            (c - 0.5 * min_span, c + 0.5 * min_span)
        } else {
            (lo, hi)
        };
        Axis::linear_data(lo, hi, title, target)
    }

    /// A log₁₀ axis covering positive values from `min` to `max` (whole decades).
    pub fn log(min: f64, max: f64, title: &str) -> Axis {
        let (min, max) = if min.is_finite() && max.is_finite() && min > 0.0 && max > 0.0 {
            (min.min(max), min.max(max))
        } else {
            (1e-16, 1.0)
        };
        let lo = (min.log10() + 1e-9).floor();
        let mut hi = (max.log10() - 1e-9).ceil();
        if hi <= lo {
            hi = lo + 1.0;
        }
        // At most ~7 labelled decades; the ends move out to labelled decades.
        let every = (((hi - lo) as i64 + 6) / 7).max(1);
        let lo = (lo / every as f64).floor() * every as f64;
        let hi = (hi / every as f64).ceil() * every as f64;
        let span = (hi - lo) as i64;
        let mut ticks = Vec::new();
        let mut labels = Vec::new();
        let mut minor = Vec::new();
        for e in (lo as i64)..=(hi as i64) {
            if e.rem_euclid(every) == 0 {
                ticks.push(e as f64);
                labels.push(style::power_of_ten(e as i32));
            } else {
                minor.push(e as f64);
            }
            if span <= 6 && e < hi as i64 {
                for k in 2..10 {
                    minor.push(e as f64 + (k as f64).log10());
                }
            }
        }
        Axis {
            lo,
            hi,
            ticks,
            labels,
            minor,
            title: title.to_string(),
            log: true,
        }
    }

    /// Maps a data value to axis space (log₁₀ for log axes); `None` if not representable.
    pub fn to_axis(&self, v: f64) -> Option<f64> {
        if !v.is_finite() {
            return None;
        }
        if self.log {
            if v > 0.0 { Some(v.log10()) } else { None }
        } else {
            Some(v)
        }
    }

    fn max_label_width(&self) -> i32 {
        self.labels
            .iter()
            .map(|l| text_w(l, STYLE.tick_px))
            .fold(0, i32::max)
    }
}

/// Which decorations a panel draws around its plot area.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Decor {
    /// Tick labels under the x axis.
    pub x_labels: bool,
    /// Title under the x axis.
    pub x_title: bool,
    /// Tick labels left of the y axis.
    pub y_labels: bool,
    /// Title left of the y axis.
    pub y_title: bool,
    /// Light grid lines at the major ticks.
    pub grid: bool,
    /// Reserve a row above the plot for a panel title ([`Panel::title`]).
    pub title: bool,
}

impl Default for Decor {
    fn default() -> Self {
        Decor {
            x_labels: true,
            x_title: true,
            y_labels: true,
            y_title: true,
            grid: true,
            title: false,
        }
    }
}

/// One plot: a plot rectangle with two axes.
#[derive(Clone, Debug)]
pub(crate) struct Panel {
    /// The data rectangle in pixels.
    pub plot: Rect,
    /// Horizontal axis.
    pub x: Axis,
    /// Vertical axis.
    pub y: Axis,
    decor: Decor,
    outer: Rect,
}

impl Panel {
    /// Lays out a panel in `outer`, leaving room for the decorations.
    pub fn new(outer: Rect, x: Axis, y: Axis, decor: Decor) -> Panel {
        let left = Self::left_margin(&y, decor);
        let tick_h = uf(STYLE.tick_px * 1.25).ceil() as i32;
        let title_h = uf(STYLE.label_px * 1.4).ceil() as i32;
        let bottom = if decor.x_labels { tick_h + u(4) } else { u(2) }
            + if decor.x_title { title_h } else { 0 };
        // Half of the last x label may stick out to the right.
        let right = x
            .labels
            .last()
            .map(|l| text_w(l, STYLE.tick_px) / 2 + u(2))
            .unwrap_or(u(4))
            .max(u(4));
        let top = if decor.title {
            uf(STYLE.label_px * 1.3).ceil() as i32
        } else {
            uf(STYLE.tick_px * 0.5).ceil() as i32
        };
        let plot = Rect::new(
            outer.x0 + left,
            outer.y0 + top,
            outer.x1 - right,
            outer.y1 - bottom,
        );
        Panel {
            plot,
            x,
            y,
            decor,
            outer,
        }
    }

    /// The left margin a panel with this y axis and decoration needs.
    pub fn left_margin(y: &Axis, decor: Decor) -> i32 {
        let labels = if decor.y_labels {
            y.max_label_width() + u(7)
        } else {
            u(2)
        };
        let title = if decor.y_title {
            uf(STYLE.label_px * 1.4).ceil() as i32
        } else {
            0
        };
        labels + title
    }

    /// Forces the plot rectangle's left edge (to align stacked panels).
    pub fn align_left(&mut self, x0: i32) {
        self.plot.x0 = x0;
    }

    /// Maps a point in axis space to internal pixels.
    pub fn px(&self, ax: f64, ay: f64) -> (i32, i32) {
        let (x, y) = self.pxf(ax, ay);
        (x.round() as i32, y.round() as i32)
    }

    /// [`Panel::px`] without rounding.
    pub fn pxf(&self, ax: f64, ay: f64) -> (f64, f64) {
        let fx = (ax - self.x.lo) / (self.x.hi - self.x.lo);
        let fy = (ay - self.y.lo) / (self.y.hi - self.y.lo);
        let x = self.plot.x0 as f64 + fx * self.plot.width() as f64;
        let y = self.plot.y1 as f64 - fy * self.plot.height() as f64;
        (x, y)
    }

    /// Maps a data point to pixels (through the log transform); `None` if not representable.
    pub fn map(&self, x: f64, y: f64) -> Option<(i32, i32)> {
        Some(self.px(self.x.to_axis(x)?, self.y.to_axis(y)?))
    }

    /// Draws the grid, frame, ticks, tick labels and axis titles.
    pub fn draw_axes(&self, area: &Area) -> Result<(), FigureError> {
        let p = self.plot;
        let thin = ShapeStyle::from(style::BLACK).stroke_width(stroke(STYLE.thin_line_width));
        let grid = ShapeStyle::from(style::LIGHT_GREY).stroke_width(stroke(STYLE.thin_line_width));
        let tl = u(STYLE.tick_length);
        if self.decor.grid {
            for t in &self.x.ticks {
                let (x, _) = self.px(*t, self.y.lo);
                if x > p.x0 && x < p.x1 {
                    area.draw(&PathElement::new(vec![(x, p.y0), (x, p.y1)], grid))
                        .map_err(draw_err)?;
                }
            }
            for t in &self.y.ticks {
                let (_, y) = self.px(self.x.lo, *t);
                if y > p.y0 && y < p.y1 {
                    area.draw(&PathElement::new(vec![(p.x0, y), (p.x1, y)], grid))
                        .map_err(draw_err)?;
                }
            }
        }
        outline(area, (p.x0, p.y0), (p.x1, p.y1), thin)?;
        for (i, t) in self.x.ticks.iter().enumerate() {
            let (x, _) = self.px(*t, self.y.lo);
            area.draw(&PathElement::new(vec![(x, p.y1), (x, p.y1 - tl)], thin))
                .map_err(draw_err)?;
            area.draw(&PathElement::new(vec![(x, p.y0), (x, p.y0 + tl)], thin))
                .map_err(draw_err)?;
            if self.decor.x_labels
                && let Some(l) = self.x.labels.get(i)
            {
                text(
                    area,
                    l,
                    (x, p.y1 + u(4)),
                    STYLE.tick_px,
                    (HPos::Center, VPos::Top),
                    false,
                )?;
            }
        }
        for t in &self.x.minor {
            let (x, _) = self.px(*t, self.y.lo);
            area.draw(&PathElement::new(vec![(x, p.y1), (x, p.y1 - tl / 2)], thin))
                .map_err(draw_err)?;
        }
        for (i, t) in self.y.ticks.iter().enumerate() {
            let (_, y) = self.px(self.x.lo, *t);
            area.draw(&PathElement::new(vec![(p.x0, y), (p.x0 + tl, y)], thin))
                .map_err(draw_err)?;
            area.draw(&PathElement::new(vec![(p.x1, y), (p.x1 - tl, y)], thin))
                .map_err(draw_err)?;
            if self.decor.y_labels
                && let Some(l) = self.y.labels.get(i)
            {
                text(
                    area,
                    l,
                    (p.x0 - u(5), y),
                    STYLE.tick_px,
                    (HPos::Right, VPos::Center),
                    false,
                )?;
            }
        }
        for t in &self.y.minor {
            let (_, y) = self.px(self.x.lo, *t);
            area.draw(&PathElement::new(vec![(p.x0, y), (p.x0 + tl / 2, y)], thin))
                .map_err(draw_err)?;
            area.draw(&PathElement::new(vec![(p.x1, y), (p.x1 - tl / 2, y)], thin))
                .map_err(draw_err)?;
        }
        if self.decor.x_title {
            text(
                area,
                &self.x.title,
                ((p.x0 + p.x1) / 2, self.outer.y1),
                STYLE.label_px,
                (HPos::Center, VPos::Bottom),
                false,
            )?;
        }
        if self.decor.y_title {
            let x = self.plot.x0 - Self::left_margin(&self.y, self.decor);
            text(
                area,
                &self.y.title,
                (x.max(0), (p.y0 + p.y1) / 2),
                STYLE.label_px,
                (HPos::Center, VPos::Top),
                true,
            )?;
        }
        Ok(())
    }

    /// Draws the panel title left-aligned above the plot (needs `decor.title`).
    pub fn title(&self, area: &Area, s: &str) -> Result<(), FigureError> {
        text(
            area,
            s,
            (self.plot.x0, self.plot.y0 - u(4)),
            STYLE.label_px,
            (HPos::Left, VPos::Bottom),
            false,
        )
    }

    /// Draws a series of data points (x, y) in `st`; non-finite or unrepresentable points
    /// break the line.
    pub fn series(
        &self,
        area: &Area,
        xs: &[f64],
        ys: &[f64],
        st: &SeriesStyle,
    ) -> Result<(), FigureError> {
        let mut segments: Vec<Vec<(i32, i32)>> = vec![Vec::new()];
        let mut points = Vec::new();
        for (x, y) in xs.iter().zip(ys) {
            match self.map(*x, *y) {
                Some(p) => {
                    if let Some(last) = segments.last_mut() {
                        last.push(p);
                    }
                    points.push(p);
                }
                None => segments.push(Vec::new()),
            }
        }
        for seg in segments.iter().filter(|s| !s.is_empty()) {
            draw_line(area, seg, st)?;
        }
        if let Some(marker) = st.marker {
            let n = points.len();
            if n > 0 {
                let every = n.div_ceil(st.max_markers.max(1)).max(1);
                let offset = ((st.marker_phase * every as f64) as usize).min(every - 1);
                for p in points.iter().skip(offset).step_by(every) {
                    draw_marker(area, *p, marker, st.color, u(STYLE.marker_radius))?;
                }
            }
        }
        Ok(())
    }

    /// A horizontal reference line at data value `y` across the plot.
    pub fn hline(&self, area: &Area, y: f64, st: &SeriesStyle) -> Result<(), FigureError> {
        if let Some(ay) = self.y.to_axis(y) {
            let a = self.px(self.x.lo, ay);
            let b = self.px(self.x.hi, ay);
            draw_line(area, &[a, b], st)?;
        }
        Ok(())
    }

    /// A vertical reference line at data value `x` across the plot.
    pub fn vline(&self, area: &Area, x: f64, st: &SeriesStyle) -> Result<(), FigureError> {
        if let Some(ax) = self.x.to_axis(x) {
            let a = self.px(ax, self.y.lo);
            let b = self.px(ax, self.y.hi);
            draw_line(area, &[a, b], st)?;
        }
        Ok(())
    }
}

/// How a data line is stroked.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum LineKind {
    /// Continuous line.
    Solid,
    /// Long dashes.
    Dashed,
    /// Short dashes.
    Dotted,
    /// No line (markers only).
    None,
}

/// Point marker shapes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Marker {
    /// Open circle.
    Circle,
    /// Filled circle.
    Dot,
    /// Open square.
    Square,
    /// Filled upward triangle.
    Triangle,
    /// Diagonal cross ×.
    Cross,
    /// Open diamond.
    Diamond,
}

/// The look of one series, shared by the plot and its legend entry.
#[derive(Clone, Copy, Debug)]
pub(crate) struct SeriesStyle {
    pub color: RGBColor,
    pub width: u32,
    pub line: LineKind,
    pub marker: Option<Marker>,
    /// At most this many markers along the series.
    pub max_markers: usize,
    /// Shift of the marker positions as a fraction of their spacing (0..1), so markers of
    /// overlapping series do not sit on each other.
    pub marker_phase: f64,
}

impl SeriesStyle {
    /// A solid line.
    pub fn solid(color: RGBColor) -> SeriesStyle {
        SeriesStyle {
            color,
            width: STYLE.line_width,
            line: LineKind::Solid,
            marker: None,
            max_markers: 20,
            marker_phase: 0.0,
        }
    }
    /// A dashed line.
    pub fn dashed(color: RGBColor) -> SeriesStyle {
        SeriesStyle {
            line: LineKind::Dashed,
            ..SeriesStyle::solid(color)
        }
    }
    /// A dotted line.
    pub fn dotted(color: RGBColor) -> SeriesStyle {
        SeriesStyle {
            line: LineKind::Dotted,
            ..SeriesStyle::solid(color)
        }
    }
    /// Markers only.
    pub fn markers(color: RGBColor, marker: Marker) -> SeriesStyle {
        SeriesStyle {
            line: LineKind::None,
            marker: Some(marker),
            ..SeriesStyle::solid(color)
        }
    }
    /// The same with a marker added.
    pub fn with_marker(self, marker: Marker, max: usize, phase: f64) -> SeriesStyle {
        SeriesStyle {
            marker: Some(marker),
            max_markers: max,
            marker_phase: phase,
            ..self
        }
    }
    /// The same with another line width.
    pub fn width(self, width: u32) -> SeriesStyle {
        SeriesStyle { width, ..self }
    }
}

fn draw_line(area: &Area, pts: &[(i32, i32)], st: &SeriesStyle) -> Result<(), FigureError> {
    if pts.is_empty() {
        return Ok(());
    }
    let shape = ShapeStyle::from(st.color).stroke_width(stroke(st.width));
    let w = u(st.width as i32);
    match st.line {
        LineKind::None => Ok(()),
        LineKind::Solid => area
            .draw(&PathElement::new(pts.to_vec(), shape))
            .map_err(draw_err),
        LineKind::Dashed => area
            .draw(&DashedPathElement::new(
                pts.iter().copied(),
                5 * w,
                3 * w,
                shape,
            ))
            .map_err(draw_err),
        LineKind::Dotted => area
            .draw(&DashedPathElement::new(
                pts.iter().copied(),
                w.max(u(2)),
                2 * w,
                shape,
            ))
            .map_err(draw_err),
    }
}

/// Strokes the outline of a rectangle (the SVG backend's own outlined rectangle ignores
/// the stroke width).
pub(crate) fn outline(
    area: &Area,
    a: (i32, i32),
    b: (i32, i32),
    st: ShapeStyle,
) -> Result<(), FigureError> {
    let pts = vec![(a.0, a.1), (b.0, a.1), (b.0, b.1), (a.0, b.1), (a.0, a.1)];
    area.draw(&PathElement::new(pts, st)).map_err(draw_err)
}

/// Draws one marker centred at `p`.
pub(crate) fn draw_marker(
    area: &Area,
    p: (i32, i32),
    marker: Marker,
    color: RGBColor,
    r: i32,
) -> Result<(), FigureError> {
    let line = ShapeStyle::from(color).stroke_width(stroke(STYLE.thin_line_width + 1));
    let (x, y) = p;
    match marker {
        Marker::Circle => {
            area.draw(&Circle::new(p, r, style::WHITE.filled()))
                .map_err(draw_err)?;
            area.draw(&Circle::new(p, r, line)).map_err(draw_err)
        }
        Marker::Dot => area
            .draw(&Circle::new(p, r, color.filled()))
            .map_err(draw_err),
        Marker::Square => {
            area.draw(&Rectangle::new(
                [(x - r, y - r), (x + r, y + r)],
                style::WHITE.filled(),
            ))
            .map_err(draw_err)?;
            outline(area, (x - r, y - r), (x + r, y + r), line)
        }
        Marker::Triangle => {
            let h = r + S;
            area.draw(&Polygon::new(
                vec![(x, y - h), (x - h, y + r), (x + h, y + r)],
                color.filled(),
            ))
            .map_err(draw_err)
        }
        Marker::Cross => {
            area.draw(&PathElement::new(
                vec![(x - r, y - r), (x + r, y + r)],
                line,
            ))
            .map_err(draw_err)?;
            area.draw(&PathElement::new(
                vec![(x - r, y + r), (x + r, y - r)],
                line,
            ))
            .map_err(draw_err)
        }
        Marker::Diamond => {
            let h = r + S;
            let pts = vec![(x, y - h), (x + h, y), (x, y + h), (x - h, y), (x, y - h)];
            area.draw(&Polygon::new(pts.clone(), style::WHITE.filled()))
                .map_err(draw_err)?;
            area.draw(&PathElement::new(pts, line)).map_err(draw_err)
        }
    }
}

/// One legend entry.
#[derive(Clone, Debug)]
pub(crate) struct LegendEntry {
    pub label: String,
    pub style: SeriesStyle,
}

impl LegendEntry {
    pub fn new(label: &str, style: SeriesStyle) -> LegendEntry {
        LegendEntry {
            label: label.to_string(),
            style,
        }
    }
}

const SAMPLE_W: i32 = 26 * S;
const SAMPLE_GAP: i32 = 5 * S;
const ENTRY_GAP: i32 = 12 * S;

fn entry_width(e: &LegendEntry) -> i32 {
    SAMPLE_W + SAMPLE_GAP + text_w(&e.label, STYLE.legend_px) + ENTRY_GAP
}

fn legend_rows(width: i32, entries: &[LegendEntry]) -> Vec<Vec<&LegendEntry>> {
    let mut rows: Vec<Vec<&LegendEntry>> = Vec::new();
    let mut used = 0;
    for e in entries {
        let w = entry_width(e);
        match rows.last_mut() {
            Some(row) if used + w <= width => {
                row.push(e);
                used += w;
            }
            _ => {
                rows.push(vec![e]);
                used = w;
            }
        }
    }
    rows
}

fn row_height() -> i32 {
    uf(STYLE.legend_px * 1.45).ceil() as i32
}

/// Height of a legend strip holding `entries` in `width` pixels (0 if empty).
pub(crate) fn legend_height(width: i32, entries: &[LegendEntry]) -> i32 {
    let rows = legend_rows(width, entries).len() as i32;
    if rows == 0 {
        0
    } else {
        rows * row_height() + u(4)
    }
}

/// Draws the legend as rows of entries in the strip `rect` (above the plot, so it never
/// hides data). Rows are centred horizontally.
pub(crate) fn draw_legend(
    area: &Area,
    rect: Rect,
    entries: &[LegendEntry],
) -> Result<(), FigureError> {
    let rh = row_height();
    for (i, row) in legend_rows(rect.width(), entries).iter().enumerate() {
        let total: i32 = row.iter().map(|e| entry_width(e)).sum::<i32>() - ENTRY_GAP;
        let mut x = rect.x0 + ((rect.width() - total) / 2).max(0);
        let y = rect.y0 + i as i32 * rh + rh / 2 + u(2);
        for e in row {
            let st = e.style;
            if st.line != LineKind::None {
                draw_line(area, &[(x, y), (x + SAMPLE_W, y)], &st)?;
            }
            if let Some(m) = st.marker {
                draw_marker(
                    area,
                    (x + SAMPLE_W / 2, y),
                    m,
                    st.color,
                    u(STYLE.marker_radius),
                )?;
            }
            text(
                area,
                &e.label,
                (x + SAMPLE_W + SAMPLE_GAP, y),
                STYLE.legend_px,
                (HPos::Left, VPos::Center),
                false,
            )?;
            x += entry_width(e);
        }
    }
    Ok(())
}

/// Range of the finite values of several slices, or `None` if there are none.
pub(crate) fn finite_range<'a, I: IntoIterator<Item = &'a [f64]>>(slices: I) -> Option<(f64, f64)> {
    let mut lo = f64::INFINITY;
    let mut hi = f64::NEG_INFINITY;
    for s in slices {
        for v in s.iter().filter(|v| v.is_finite()) {
            lo = lo.min(*v);
            hi = hi.max(*v);
        }
    }
    if lo <= hi { Some((lo, hi)) } else { None }
}

/// Range of the finite positive values of several slices, or `None`.
pub(crate) fn positive_range<'a, I: IntoIterator<Item = &'a [f64]>>(
    slices: I,
) -> Option<(f64, f64)> {
    let mut lo = f64::INFINITY;
    let mut hi = f64::NEG_INFINITY;
    for s in slices {
        for v in s.iter().filter(|v| v.is_finite() && **v > 0.0) {
            lo = lo.min(*v);
            hi = hi.max(*v);
        }
    }
    if lo <= hi { Some((lo, hi)) } else { None }
}
