//! The one figure style every figure shares: size, fonts, colours, line widths, and the
//! tick-label formatter.
//!
//! # Size
//! A figure is [`Style::width`] × [`Style::height`] = 504 × 336 SVG user units: a 3.5 in
//! journal column at 144 units per inch (3:2 aspect). Figures with several panels use the
//! double-column width [`Style::wide_width`] = 1008 units (7 in). At that scale 2 units are
//! 1 pt, so the 16-unit axis font is 8 pt and the 14-unit tick font 7 pt once the figure is
//! scaled to the column — the sizes journals ask for.
//!
//! # Fonts
//! plotters is built without its `ttf`/`ab_glyph` features, so it never opens a system font:
//! the SVG backend writes `<text font-family="…">` and the viewer picks a font. The family is
//! a generic CSS stack ([`FONT_FAMILY`]) that every SVG viewer can resolve. Text widths for
//! layout are estimated here ([`Style::text_width`]) from the character count, not from font
//! metrics, so layout is identical on every machine.
//!
//! # Colours
//! The Okabe–Ito palette ([`PALETTE`]), safe for the common forms of colour blindness; every
//! figure additionally separates its series by line style or marker so it survives greyscale
//! printing.
//!
//! # Ticks
//! [`nice_ticks`] picks 1-2-2.5-5 steps inside a range; [`TickLabels`] chooses the number of
//! decimals from the step, so neighbouring labels always differ (no column of "0.0" on a
//! 10⁻⁹ axis), switches to `m×10ⁿ` for tiny or huge magnitudes, and [`power_of_ten`] labels
//! log axes `10⁻⁹`.

use plotters::style::RGBColor;

/// The font family written into every `<text>` element: a generic stack needing no font file.
pub const FONT_FAMILY: &str = "Helvetica, Arial, Liberation Sans, DejaVu Sans, sans-serif";

/// Okabe–Ito black.
pub const BLACK: RGBColor = RGBColor(0, 0, 0);
/// Okabe–Ito orange.
pub const ORANGE: RGBColor = RGBColor(230, 159, 0);
/// Okabe–Ito sky blue.
pub const SKY_BLUE: RGBColor = RGBColor(86, 180, 233);
/// Okabe–Ito bluish green.
pub const BLUISH_GREEN: RGBColor = RGBColor(0, 158, 115);
/// Okabe–Ito yellow (too light for lines on white; used only for fills).
pub const YELLOW: RGBColor = RGBColor(240, 228, 66);
/// Okabe–Ito blue.
pub const BLUE: RGBColor = RGBColor(0, 114, 178);
/// Okabe–Ito vermillion.
pub const VERMILLION: RGBColor = RGBColor(213, 94, 0);
/// Okabe–Ito reddish purple.
pub const REDDISH_PURPLE: RGBColor = RGBColor(204, 121, 167);
/// Mid grey for reference lines and grid.
pub const GREY: RGBColor = RGBColor(128, 128, 128);
/// Light grey for the grid and the ground shading.
pub const LIGHT_GREY: RGBColor = RGBColor(225, 225, 225);
/// White.
pub const WHITE: RGBColor = RGBColor(255, 255, 255);

/// Series colours in the order figures use them (Okabe–Ito without yellow).
pub const PALETTE: [RGBColor; 7] = [
    BLUE,
    VERMILLION,
    BLUISH_GREEN,
    REDDISH_PURPLE,
    ORANGE,
    SKY_BLUE,
    BLACK,
];

/// The shared figure style. Use [`STYLE`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Style {
    /// Width of a single-column figure in SVG user units (3.5 in at 144 units/in).
    pub width: u32,
    /// Height of a single-column figure (3:2).
    pub height: u32,
    /// Width of a double-column figure (7 in at 144 units/in).
    pub wide_width: u32,
    /// Font size of axis titles and panel titles, in user units (8 pt).
    pub label_px: f64,
    /// Font size of tick labels (7 pt).
    pub tick_px: f64,
    /// Font size of legend entries (7 pt).
    pub legend_px: f64,
    /// Font size of annotations inside a plot, e.g. heat-map cell values (6 pt).
    pub annotation_px: f64,
    /// Width of data lines (1 pt).
    pub line_width: u32,
    /// Width of a highlighted data line (2 pt).
    pub bold_line_width: u32,
    /// Width of the frame, ticks and reference lines (0.5 pt).
    pub thin_line_width: u32,
    /// Radius of point markers.
    pub marker_radius: i32,
    /// Length of tick marks (drawn inwards).
    pub tick_length: i32,
    /// Outer margin around every panel group.
    pub margin: i32,
}

/// The one style all figures use.
pub const STYLE: Style = Style {
    width: 504,
    height: 336,
    wide_width: 1008,
    label_px: 16.0,
    tick_px: 14.0,
    legend_px: 14.0,
    annotation_px: 12.0,
    line_width: 2,
    bold_line_width: 4,
    thin_line_width: 1,
    marker_radius: 4,
    tick_length: 5,
    margin: 8,
};

impl Style {
    /// Estimated width of `text` at font size `px`, in user units.
    ///
    /// A deterministic estimate (0.56 em per character, the mean advance of Helvetica-like
    /// fonts on digits and lower case; superscripts count 0.4 em) used only for layout.
    pub fn text_width(&self, text: &str, px: f64) -> f64 {
        text.chars()
            .map(|c| if is_superscript(c) { 0.4 } else { 0.56 })
            .sum::<f64>()
            * px
    }
}

fn is_superscript(c: char) -> bool {
    matches!(
        c,
        '⁰' | '¹' | '²' | '³' | '⁴' | '⁵' | '⁶' | '⁷' | '⁸' | '⁹' | '⁻' | '⁺'
    )
}

/// Nicely spaced tick positions inside a range: steps 1, 2, 2.5 or 5 × 10ⁿ.
#[derive(Clone, Debug, PartialEq)]
pub struct Ticks {
    /// Tick positions, ascending, all within `[lo, hi]` (up to rounding).
    pub values: Vec<f64>,
    /// The step between ticks (> 0).
    pub step: f64,
}

/// Picks about `target` (≥ 2) nice ticks inside `[lo, hi]`.
///
/// The bounds may come in either order. A zero-width or non-finite range is widened first
/// with [`widen_range`] so the result always has at least two ticks.
pub fn nice_ticks(lo: f64, hi: f64, target: usize) -> Ticks {
    let (lo, hi) = widen_range(lo, hi);
    let target = target.max(2) as f64;
    let raw = (hi - lo) / target;
    let mag = 10f64.powi(floor_log10(raw));
    let norm = raw / mag;
    let factor = [1.0, 2.0, 2.5, 5.0, 10.0]
        .into_iter()
        .find(|f| *f >= norm * (1.0 - 1e-9))
        .unwrap_or(10.0);
    let step = factor * mag;
    // Integer multiples of the step avoid accumulated rounding; a small slack keeps ticks
    // that sit on the bounds up to rounding.
    let slack = step * 1e-9;
    let first = ((lo - slack) / step).ceil() as i64;
    let last = ((hi + slack) / step).floor() as i64;
    let mut values: Vec<f64> = (first..=last).map(|k| k as f64 * step).collect();
    if values.len() < 2 {
        values = vec![lo, hi];
    }
    Ticks { values, step }
}

/// Returns a usable plotting range: ordered, finite and of non-zero width.
///
/// Non-finite bounds give `[0, 1]`; a zero-width range around `c` becomes `c ± 0.1|c|`
/// (or `±1` around zero), so a constant series still gets a readable axis.
pub fn widen_range(lo: f64, hi: f64) -> (f64, f64) {
    if !lo.is_finite() || !hi.is_finite() {
        return (0.0, 1.0);
    }
    let (lo, hi) = if lo <= hi { (lo, hi) } else { (hi, lo) };
    let scale = lo.abs().max(hi.abs());
    // Below 64 ulps of the magnitude the width is rounding noise, not data.
    if hi - lo > scale * f64::EPSILON * 64.0 {
        return (lo, hi);
    }
    let c = 0.5 * (lo + hi);
    if c == 0.0 {
        (-1.0, 1.0)
    } else {
        (c - 0.1 * c.abs(), c + 0.1 * c.abs())
    }
}

/// Pads a data range by `fraction` of its width on both sides (after [`widen_range`]).
pub fn padded_range(lo: f64, hi: f64, fraction: f64) -> (f64, f64) {
    let (lo, hi) = widen_range(lo, hi);
    let pad = (hi - lo) * fraction;
    (lo - pad, hi + pad)
}

/// Formats the labels of one axis consistently from its ticks.
///
/// Decimals follow the step, so neighbouring labels differ; magnitudes ≥ 10⁵ or < 10⁻³ and
/// steps needing more than 4 decimals switch to `m×10ⁿ` with one exponent for the whole axis.
/// Negative numbers use the typographic minus "−"; zero is always "0".
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TickLabels {
    decimals: usize,
    exponent: Option<i32>,
}

impl TickLabels {
    /// Chooses the format for ticks spaced `step` apart whose largest magnitude is `max_abs`.
    pub fn new(step: f64, max_abs: f64) -> TickLabels {
        let step = if step.is_finite() && step > 0.0 {
            step
        } else {
            1.0
        };
        let max_abs = if max_abs.is_finite() { max_abs } else { 0.0 };
        let step_decimals = decimals_for(step);
        let sci = max_abs >= 1e5 || (max_abs > 0.0 && max_abs < 1e-3) || step_decimals > 4;
        if sci {
            let e = if max_abs > 0.0 {
                floor_log10(max_abs)
            } else {
                floor_log10(step)
            };
            let mantissa_step = step / 10f64.powi(e);
            TickLabels {
                decimals: decimals_for(mantissa_step),
                exponent: Some(e),
            }
        } else {
            TickLabels {
                decimals: step_decimals,
                exponent: None,
            }
        }
    }

    /// The format for a set of ticks.
    pub fn for_ticks(ticks: &Ticks) -> TickLabels {
        let max_abs = ticks.values.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        TickLabels::new(ticks.step, max_abs)
    }

    /// The label of one tick value.
    pub fn format(&self, value: f64) -> String {
        if !value.is_finite() {
            return format!("{value}");
        }
        match self.exponent {
            None => minus(&format!("{:.*}", self.decimals, value)),
            Some(e) => {
                let m = value / 10f64.powi(e);
                let text = format!("{:.*}", self.decimals, m);
                if is_zero_text(&text) {
                    "0".to_string()
                } else if e == 0 {
                    minus(&text)
                } else {
                    format!("{}×{}", minus(&text), power_of_ten(e))
                }
            }
        }
    }

    /// Labels for all `ticks`.
    pub fn labels(ticks: &Ticks) -> Vec<String> {
        let f = TickLabels::for_ticks(ticks);
        ticks.values.iter().map(|v| f.format(*v)).collect()
    }
}

/// ⌊log₁₀ x⌋ for x > 0, robust to log10 landing just below an exact power of ten.
fn floor_log10(x: f64) -> i32 {
    (x.log10() + 1e-12).floor() as i32
}

/// Smallest number of decimals (0..=15) that represents multiples of `step` exactly enough.
fn decimals_for(step: f64) -> usize {
    (0..=15)
        .find(|d| {
            let scaled = step * 10f64.powi(*d as i32);
            scaled.round() >= 1.0 && (scaled - scaled.round()).abs() < 1e-6 * scaled
        })
        .unwrap_or(15)
}

fn is_zero_text(text: &str) -> bool {
    text.chars().all(|c| matches!(c, '0' | '.' | '-'))
}

/// Replaces the ASCII hyphen-minus by the typographic minus and maps "-0" to "0".
fn minus(text: &str) -> String {
    if is_zero_text(text) {
        return text.trim_start_matches('-').to_string();
    }
    text.replacen('-', "−", 1)
}

/// `10ⁿ` with a Unicode superscript exponent, e.g. `power_of_ten(-9)` = "10⁻⁹".
pub fn power_of_ten(exponent: i32) -> String {
    format!("10{}", superscript(exponent))
}

/// An integer in Unicode superscript digits, e.g. −12 → "⁻¹²".
pub fn superscript(n: i32) -> String {
    const DIGITS: [char; 10] = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
    let mut out = String::new();
    if n < 0 {
        out.push('⁻');
    }
    for c in n.unsigned_abs().to_string().chars() {
        let d = c.to_digit(10).unwrap_or(0) as usize;
        out.push(DIGITS[d]);
    }
    out
}

/// A number in short scientific form for annotations: 3 significant digits,
/// e.g. 1.23×10⁻⁹, 0 for zero, and plain decimals between 0.01 and 1000.
pub fn format_value(value: f64) -> String {
    if !value.is_finite() {
        return format!("{value}");
    }
    if value == 0.0 {
        return "0".to_string();
    }
    let a = value.abs();
    if (0.01..1000.0).contains(&a) {
        let e = floor_log10(a);
        let decimals = (2 - e).max(0) as usize;
        return minus(&format!("{value:.decimals$}"));
    }
    let text = format!("{value:.2e}");
    match text.split_once('e') {
        Some((m, e)) => {
            let e: i32 = e.parse().unwrap_or(0);
            format!("{}×{}", minus(m), power_of_ten(e))
        }
        None => text,
    }
}
