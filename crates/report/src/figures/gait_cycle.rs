//! The walking figures of a robot with a `[walking]` table (in the report of a derivation with a
//! periodic gait, such as the compass gait's): a passive walk
//! of several steps as stick figures on the slope, its limit cycle in the (θ, θ̇) plane with
//! the impact jumps, and its Floquet multipliers against the unit circle.

use plotters::element::{Circle, PathElement};
use plotters::style::{Color, RGBColor, ShapeStyle};

use super::canvas::{
    self, Axis, Decor, LegendEntry, Marker, Panel, SeriesStyle, draw_err, draw_legend,
    legend_height, stroke, u,
};
use super::walking::equal_aspect;
use super::{Figure, FigureError};
use crate::style::{self, STYLE, format_value};

/// One posture of a walk: its limbs as polylines in world coordinates (m), the first limb
/// the stance leg.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct StickPose {
    /// The limbs, each a polyline of points [x, y].
    pub limbs: Vec<Vec<[f64; 2]>>,
}

/// Input of [`passive_walk`].
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PassiveWalkInput {
    /// The robot's name, for the caption.
    pub robot: String,
    /// The ground slope, rad (descending towards +x).
    pub slope: f64,
    /// For each step, the postures drawn (evenly spaced in time).
    pub steps: Vec<Vec<StickPose>>,
    /// The world position of each heel strike, [x, y].
    pub strikes: Vec<[f64; 2]>,
    /// Step length and period, for the caption.
    pub step_length: f64,
    /// Step period, s.
    pub period: f64,
}

// The walking figures are the only figures of a robot derivation's report: numbered 1–3 there.
const WALK_FIG: &str = "fig1_passive_walk.svg";
const CYCLE_FIG: &str = "fig2_limit_cycle.svg";
const FLOQUET_FIG: &str = "fig3_floquet_multipliers.svg";

fn step_colour(k: usize) -> RGBColor {
    // Alternate the two legs' colours step by step: the leg that stands in step k swings in
    // step k + 1.
    if k % 2 == 0 {
        style::BLUE
    } else {
        style::VERMILLION
    }
}

/// The passive walk as stick figures on the slope, one colour per leg, several postures per
/// step (light = early), the heel strikes marked; equal scales.
pub fn passive_walk(input: &PassiveWalkInput) -> Result<Figure, FigureError> {
    let pts: Vec<[f64; 2]> = input
        .steps
        .iter()
        .flatten()
        .flat_map(|p| p.limbs.iter().flatten().copied())
        .filter(|p| p[0].is_finite() && p[1].is_finite())
        .collect();
    if pts.is_empty() {
        return Err(FigureError::NoData {
            figure: WALK_FIG.to_string(),
        });
    }
    let xs: Vec<f64> = pts.iter().map(|p| p[0]).collect();
    let (xlo, xhi) = canvas::finite_range([xs.as_slice()]).unwrap_or((-1.0, 1.0));
    let ground_y = |x: f64| -x * input.slope.tan();
    let ys: Vec<f64> = pts
        .iter()
        .map(|p| p[1])
        .chain([ground_y(xlo), ground_y(xhi)])
        .collect();
    let (ylo, yhi) = canvas::finite_range([ys.as_slice()]).unwrap_or((0.0, 1.0));
    let legs = [
        SeriesStyle::solid(step_colour(0)),
        SeriesStyle::solid(step_colour(1)),
    ];
    let ground = SeriesStyle::solid(style::GREY);
    let strike = SeriesStyle::markers(style::BLACK, Marker::Cross);
    let legend = vec![
        LegendEntry::new("leg A", legs[0]),
        LegendEntry::new("leg B", legs[1]),
        LegendEntry::new("heel strike", strike),
        LegendEntry::new("ground", ground),
    ];
    let size = (STYLE.wide_width, STYLE.height);
    let svg = canvas::render(size, |area| {
        let full = canvas::full(size);
        let (strip, rest) = full.split_top(legend_height(full.width(), &legend));
        let decor = Decor {
            grid: false,
            ..Decor::default()
        };
        let probe = Panel::new(
            rest,
            Axis::linear_data(xlo, xhi, "x (m)", 8),
            Axis::linear_data(ylo, yhi, "y (m)", 5),
            decor,
        );
        let panel = equal_aspect(rest, &probe, decor);
        panel.draw_axes(area)?;
        let gx = [panel.x.lo, panel.x.hi];
        panel.series(area, &gx, &[ground_y(gx[0]), ground_y(gx[1])], &ground)?;
        for (k, poses) in input.steps.iter().enumerate() {
            let count = poses.len();
            for (i, pose) in poses.iter().enumerate() {
                let alpha = if count > 1 {
                    0.25 + 0.75 * i as f64 / (count - 1) as f64
                } else {
                    1.0
                };
                for (j, limb) in pose.limbs.iter().enumerate() {
                    // Limb 0 stands; the others swing: in step k the stance leg is leg
                    // k mod 2.
                    let c = step_colour(k + usize::from(j > 0));
                    let px: Vec<(i32, i32)> =
                        limb.iter().filter_map(|q| panel.map(q[0], q[1])).collect();
                    let st = ShapeStyle::from(c.mix(alpha)).stroke_width(stroke(STYLE.line_width));
                    area.draw(&PathElement::new(px, st)).map_err(draw_err)?;
                    if let Some(hip) = limb.last().and_then(|q| panel.map(q[0], q[1])) {
                        if j == 0 {
                            area.draw(&Circle::new(hip, u(3), style::BLACK.mix(alpha).filled()))
                                .map_err(draw_err)?;
                        }
                    }
                }
            }
        }
        let sx: Vec<f64> = input.strikes.iter().map(|p| p[0]).collect();
        let sy: Vec<f64> = input.strikes.iter().map(|p| p[1]).collect();
        panel.series(area, &sx, &sy, &strike)?;
        draw_legend(area, strip, &legend)
    })?;
    let caption = format!(
        "{}: a passive walk of {} steps from the periodic gait down a {}° slope, stick figures at even times in each step (light = early), equal scales; each step is {} m long and lasts {} s — look for the same posture repeating step after step.",
        input.robot,
        input.steps.len(),
        format_value(input.slope.to_degrees()),
        format_value(input.step_length),
        format_value(input.period)
    );
    Ok(Figure {
        file_name: WALK_FIG.to_string(),
        title: format!("Passive walk of the {} on its slope", input.robot),
        caption,
        svg,
    })
}

/// One coordinate's path over one period of the gait.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct CyclePath {
    /// Legend label, e.g. "θs (stance leg)".
    pub label: String,
    /// θ samples, rad.
    pub theta: Vec<f64>,
    /// θ̇ samples, rad/s.
    pub dtheta: Vec<f64>,
}

/// Input of [`limit_cycle`].
#[derive(Clone, Debug, Default, PartialEq)]
pub struct LimitCycleInput {
    /// The robot's name, for the title.
    pub robot: String,
    /// The paths of the single-support phase, one per coordinate.
    pub paths: Vec<CyclePath>,
    /// The impact jumps, ((θ⁻, θ̇⁻), (θ⁺, θ̇⁺)): a coordinate's state at heel strike and its
    /// state after the impact and the swap, where the next step begins.
    pub jumps: Vec<((f64, f64), (f64, f64))>,
}

/// The limit cycle in the (θ, θ̇) plane: each coordinate's path over one period (solid), the
/// impact jumps (dashed, from pre- to post-impact), the post-impact states (circles).
pub fn limit_cycle(input: &LimitCycleInput) -> Result<Figure, FigureError> {
    for p in &input.paths {
        super::check_len(CYCLE_FIG, &p.label, p.theta.len(), &p.dtheta)?;
    }
    let xs: Vec<f64> = input
        .paths
        .iter()
        .flat_map(|p| p.theta.iter().copied())
        .collect();
    let ys: Vec<f64> = input
        .paths
        .iter()
        .flat_map(|p| p.dtheta.iter().copied())
        .collect();
    let (Some((xlo, xhi)), Some((ylo, yhi))) = (
        canvas::finite_range([xs.as_slice()]),
        canvas::finite_range([ys.as_slice()]),
    ) else {
        return Err(FigureError::NoData {
            figure: CYCLE_FIG.to_string(),
        });
    };
    let styles: Vec<SeriesStyle> = input
        .paths
        .iter()
        .enumerate()
        .map(|(i, _)| SeriesStyle::solid(style::PALETTE[(i + 4) % style::PALETTE.len()]))
        .collect();
    let jump = SeriesStyle::dashed(style::BLACK).width(STYLE.thin_line_width + 1);
    let post = SeriesStyle::markers(style::BLACK, Marker::Circle);
    let mut legend: Vec<LegendEntry> = input
        .paths
        .iter()
        .zip(&styles)
        .map(|(p, s)| LegendEntry::new(&p.label, *s))
        .collect();
    legend.push(LegendEntry::new("impact and swap", jump));
    legend.push(LegendEntry::new("post-impact state", post));
    let size = (STYLE.width, STYLE.height);
    let svg = canvas::render(size, |area| {
        let full = canvas::full(size);
        let (strip, rest) = full.split_top(legend_height(full.width(), &legend));
        let panel = Panel::new(
            rest,
            Axis::linear_data(xlo, xhi, "θ (rad)", 6),
            Axis::linear_data(ylo, yhi, "θ̇ (rad/s)", 6),
            Decor::default(),
        );
        panel.draw_axes(area)?;
        for (p, s) in input.paths.iter().zip(&styles) {
            panel.series(area, &p.theta, &p.dtheta, s)?;
        }
        for ((a, b), (c, d)) in &input.jumps {
            panel.series(area, &[*a, *c], &[*b, *d], &jump)?;
            panel.series(area, &[*c], &[*d], &post)?;
        }
        draw_legend(area, strip, &legend)
    })?;
    let caption = format!(
        "Limit cycle of the periodic gait in the (θ, θ̇) plane over one step: each coordinate's path in single support (solid) and the {} impact jumps (dashed: a coordinate's state at heel strike to its state after the impact and the swap of legs, where the step began); a closed loop means the gait repeats.",
        input.jumps.len()
    );
    Ok(Figure {
        file_name: CYCLE_FIG.to_string(),
        title: format!("Limit cycle of the {} with its impact jumps", input.robot),
        caption,
        svg,
    })
}

/// Input of [`floquet`]: the multipliers (re, im).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct FloquetInput {
    /// The robot's name, for the title.
    pub robot: String,
    /// Eigenvalues of the step-to-step map's Jacobian at the fixed point.
    pub multipliers: Vec<(f64, f64)>,
}

/// The Floquet multipliers in the complex plane against the unit circle (inside: stable).
pub fn floquet(input: &FloquetInput) -> Result<Figure, FigureError> {
    let finite: Vec<(f64, f64)> = input
        .multipliers
        .iter()
        .copied()
        .filter(|(r, i)| r.is_finite() && i.is_finite())
        .collect();
    if finite.is_empty() {
        return Err(FigureError::NoData {
            figure: FLOQUET_FIG.to_string(),
        });
    }
    let reach = finite.iter().fold(1.0_f64, |m, (r, i)| m.max(r.hypot(*i))) * 1.1;
    let circle = SeriesStyle::dashed(style::GREY);
    let marks = SeriesStyle::markers(style::BLUE, Marker::Cross);
    let legend = vec![
        LegendEntry::new("unit circle |λ| = 1", circle),
        LegendEntry::new("Floquet multiplier", marks),
    ];
    let size = (STYLE.width, STYLE.height);
    let svg = canvas::render(size, |area| {
        let full = canvas::full(size);
        let (strip, rest) = full.split_top(legend_height(full.width(), &legend));
        let decor = Decor::default();
        let probe = Panel::new(
            rest,
            Axis::linear(-reach, reach, "Re λ", 5),
            Axis::linear(-reach, reach, "Im λ", 5),
            decor,
        );
        let panel = equal_aspect(rest, &probe, decor);
        panel.draw_axes(area)?;
        let k = 361;
        let (cx, cy): (Vec<f64>, Vec<f64>) = (0..k)
            .map(|i| {
                let a = std::f64::consts::TAU * i as f64 / (k - 1) as f64;
                (a.cos(), a.sin())
            })
            .unzip();
        panel.series(area, &cx, &cy, &circle)?;
        for (r, i) in &finite {
            if let Some(p) = panel.map(*r, *i) {
                canvas::draw_marker(
                    area,
                    p,
                    Marker::Cross,
                    marks.color,
                    u(STYLE.marker_radius + 1),
                )?;
            }
        }
        draw_legend(area, strip, &legend)
    })?;
    let max = finite.iter().fold(0.0_f64, |m, (r, i)| m.max(r.hypot(*i)));
    let caption = format!(
        "Floquet multipliers of the periodic gait (eigenvalues of the step-to-step map's Jacobian at its fixed point) against the unit circle: the gait is stable when all lie inside; the largest |λ| is {} ({}).",
        format_value(max),
        if max < 1.0 { "stable" } else { "unstable" }
    );
    Ok(Figure {
        file_name: FLOQUET_FIG.to_string(),
        title: format!("Floquet multipliers of the {}", input.robot),
        caption,
        svg,
    })
}
