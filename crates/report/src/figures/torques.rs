//! Figure 7: joint torques U(t) of the closed loop, U₁ against Assumption 1 (5).

use plotters::style::text_anchor::{HPos, VPos};

use super::canvas::{
    self, Axis, Decor, LegendEntry, Panel, SeriesStyle, draw_legend, legend_height,
};
use super::joints::joint_marker;
use super::{Figure, FigureError, check_len, max_abs, sub};
use crate::style::{self, PALETTE, STYLE, format_value};

/// Input of [`torques`]: the five joint torques on one time grid.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TorquesInput {
    /// Sample times t (s), ascending.
    pub t: Vec<f64>,
    /// U_i(t), i = 1..5, of the computed-torque law (17) (N·m).
    pub u: [Vec<f64>; 5],
}

const FIG: &str = "fig7_torques.svg";

fn style_of(i: usize) -> SeriesStyle {
    if i == 0 {
        SeriesStyle::solid(style::BLACK).width(STYLE.bold_line_width)
    } else {
        SeriesStyle::solid(PALETTE[i]).with_marker(joint_marker(i), 10, i as f64 / 5.0)
    }
}

/// Figure 7: (a) all five torques with U₁ bold; (b) U₁ alone on its own scale with the
/// U₁ = 0 line that Assumption 1 (5) demands.
pub fn torques(input: &TorquesInput) -> Result<Figure, FigureError> {
    let n = input.t.len();
    for (i, u) in input.u.iter().enumerate() {
        check_len(FIG, &format!("u[{i}]"), n, u)?;
    }
    let (ulo, uhi) =
        canvas::finite_range(input.u.iter().map(|v| v.as_slice())).ok_or_else(|| {
            FigureError::NoData {
                figure: FIG.to_string(),
            }
        })?;
    let (tlo, thi) = canvas::finite_range([input.t.as_slice()]).unwrap_or((0.0, 1.0));
    let (u1lo, u1hi) = canvas::finite_range([input.u[0].as_slice()]).unwrap_or((-1.0, 1.0));
    let zero_style = SeriesStyle::dashed(style::GREY).width(STYLE.thin_line_width + 1);

    let mut legend: Vec<LegendEntry> = (0..5)
        .map(|i| LegendEntry::new(&format!("U{}", sub(i + 1)), style_of(i)))
        .collect();
    legend.push(LegendEntry::new("Assumption 1: U₁ = 0", zero_style));

    let size = (STYLE.width, STYLE.height * 3 / 2);
    let svg = canvas::render(size, |area| {
        let full = canvas::full(size);
        let (strip, rest) = full.split_top(legend_height(full.width(), &legend));
        let cells = rest.grid(2, 1, 0, canvas::u(2));
        let x = Axis::linear(tlo, thi, "time t (s)", 6);
        let ya = Axis::linear_data(ulo.min(0.0), uhi.max(0.0), "torque U (N·m)", 5);
        // U₁'s own axis always includes 0, the value Assumption 1 demands.
        let yb = Axis::linear_data(u1lo.min(0.0), u1hi.max(0.0), "U₁ (N·m)", 4);
        let mut top = Panel::new(
            cells[0],
            x.clone(),
            ya,
            Decor {
                x_labels: false,
                x_title: false,
                title: true,
                ..Decor::default()
            },
        );
        let mut bottom = Panel::new(
            cells[1],
            x,
            yb,
            Decor {
                title: true,
                ..Decor::default()
            },
        );
        let left = top.plot.x0.max(bottom.plot.x0);
        top.align_left(left);
        bottom.align_left(left);

        top.draw_axes(area)?;
        top.hline(area, 0.0, &zero_style)?;
        for i in (0..5).rev() {
            top.series(area, &input.t, &input.u[i], &style_of(i))?;
        }
        top.title(area, "(a) all joints")?;

        bottom.draw_axes(area)?;
        bottom.hline(area, 0.0, &zero_style)?;
        bottom.series(area, &input.t, &input.u[0], &style_of(0))?;
        bottom.title(area, "(b) ankle torque U₁ alone")?;
        let m = max_abs(&input.u[0]).unwrap_or(0.0);
        canvas::text(
            area,
            &format!("max |U₁| = {} N·m", format_value(m)),
            (bottom.plot.x1, bottom.plot.y0 - canvas::u(4)),
            STYLE.legend_px,
            (HPos::Right, VPos::Bottom),
            false,
        )?;
        draw_legend(area, strip, &legend)
    })?;

    let m1 = max_abs(&input.u[0]).unwrap_or(f64::NAN);
    let m_all = input
        .u
        .iter()
        .filter_map(|u| max_abs(u))
        .fold(0.0, f64::max);
    let caption = format!(
        "Joint torques U(t) of the computed-torque law (17): (a) all five, U₁ bold; (b) the ankle torque U₁ on its own scale against the U₁ = 0 line of Assumption 1 (5) — Assumption 1 holds where the bold curve lies on the dashed line (max |U₁| = {} N·m of max |U| = {} N·m).",
        format_value(m1),
        format_value(m_all)
    );
    Ok(Figure {
        file_name: FIG.to_string(),
        title: "Joint torques U(t) and Assumption 1".to_string(),
        caption,
        svg,
    })
}
