//! Figure 3: the five joint trajectories θd(t) with the closed-loop θ(t) (the paper's Fig. 4).

use super::canvas::{
    self, Axis, Decor, LegendEntry, Marker, Panel, SeriesStyle, draw_legend, legend_height,
};
use super::{Figure, FigureError, check_len, max_abs_diff, sub};
use crate::style::{self, PALETTE, STYLE, format_value};

/// Input of [`joints`]: desired and closed-loop angles on one time grid.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct JointsInput {
    /// Sample times t (s), ascending.
    pub t: Vec<f64>,
    /// θd,i(t) for i = 1..5 from (6)–(9) and the closed form (rad).
    pub desired: [Vec<f64>; 5],
    /// θi(t) of the computed-torque closed loop (17) (rad); `None` if not simulated.
    pub closed_loop: Option<[Vec<f64>; 5]>,
}

const FIG: &str = "fig3_joints.svg";

/// The link each absolute angle θi belongs to.
const LINKS: [&str; 5] = [
    "stance shank",
    "stance thigh",
    "torso",
    "swing thigh",
    "swing shank",
];

/// Figure 3: one small panel per joint with θd,i (solid) and the closed-loop θi (dashed with
/// markers), and a sixth panel with the tracking errors |θi − θd,i| on a log scale.
pub fn joints(input: &JointsInput) -> Result<Figure, FigureError> {
    let n = input.t.len();
    for (i, d) in input.desired.iter().enumerate() {
        check_len(FIG, &format!("desired[{i}]"), n, d)?;
    }
    if let Some(cl) = &input.closed_loop {
        for (i, a) in cl.iter().enumerate() {
            check_len(FIG, &format!("closed_loop[{i}]"), n, a)?;
        }
    }
    if canvas::finite_range(input.desired.iter().map(|v| v.as_slice())).is_none() {
        return Err(FigureError::NoData {
            figure: FIG.to_string(),
        });
    }
    let (tlo, thi) = canvas::finite_range([input.t.as_slice()]).unwrap_or((0.0, 1.0));
    let errors: Option<Vec<Vec<f64>>> = input.closed_loop.as_ref().map(|cl| {
        cl.iter()
            .zip(&input.desired)
            .map(|(a, d)| a.iter().zip(d).map(|(x, y)| (x - y).abs()).collect())
            .collect()
    });

    let desired_style = SeriesStyle::solid(style::BLACK);
    let actual_style = |c| SeriesStyle::dashed(c).with_marker(Marker::Circle, 10, 0.5);
    let mut legend = vec![LegendEntry::new("desired θd (6)–(9), (15)", desired_style)];
    if input.closed_loop.is_some() {
        legend.push(LegendEntry::new(
            "closed loop θ (17)",
            actual_style(style::BLUE),
        ));
        for (i, colour) in PALETTE.iter().take(5).enumerate() {
            let st = SeriesStyle::solid(*colour).with_marker(joint_marker(i), 8, 0.0);
            let label = if i == 0 {
                format!("(f) joint {}", i + 1)
            } else {
                format!("joint {}", i + 1)
            };
            legend.push(LegendEntry::new(&label, st));
        }
    }
    let size = (STYLE.wide_width, STYLE.height * 5 / 3);
    let svg = canvas::render(size, |area| {
        let full = canvas::full(size);
        let (strip, rest) = full.split_top(legend_height(full.width(), &legend));
        let cells = rest.grid(2, 3, canvas::u(16), canvas::u(4));
        for (k, cell) in cells.iter().enumerate() {
            let bottom = k >= 3;
            let decor = Decor {
                x_labels: bottom,
                x_title: bottom,
                title: true,
                ..Decor::default()
            };
            let x = Axis::linear(tlo, thi, "time t (s)", 5);
            let label = (b'a' + k as u8) as char;
            if k < 5 {
                let mut slices = vec![input.desired[k].as_slice()];
                if let Some(cl) = &input.closed_loop {
                    slices.push(cl[k].as_slice());
                }
                let (lo, hi) = canvas::finite_range(slices).unwrap_or((0.0, 1.0));
                // 0.05 rad ≈ 3°: a joint held constant (θ3 = π/2) shows as a flat line, not
                // as its solver noise magnified to fill the panel.
                let y = Axis::linear_data_min(lo, hi, &format!("θ{} (rad)", sub(k + 1)), 4, 0.05);
                let panel = Panel::new(*cell, x, y, decor);
                panel.draw_axes(area)?;
                panel.series(area, &input.t, &input.desired[k], &desired_style)?;
                if let Some(cl) = &input.closed_loop {
                    panel.series(area, &input.t, &cl[k], &actual_style(PALETTE[0]))?;
                }
                panel.title(area, &format!("({label}) joint {}: {}", k + 1, LINKS[k]))?;
            } else if let Some(err) = &errors {
                let (plo, phi) = canvas::positive_range(err.iter().map(|v| v.as_slice()))
                    .unwrap_or((1e-16, 1.0));
                let y = Axis::log(plo, phi, "|θ − θd| (rad)");
                let panel = Panel::new(*cell, x, y, decor);
                panel.draw_axes(area)?;
                for (i, e) in err.iter().enumerate() {
                    let st = SeriesStyle::solid(PALETTE[i]).with_marker(
                        joint_marker(i),
                        8,
                        i as f64 / 5.0,
                    );
                    panel.series(area, &input.t, e, &st)?;
                    // Exact zeros have no place on a log axis: markers just above the
                    // bottom edge stand for them.
                    let floor = 10f64.powf(panel.y.lo + 0.03 * (panel.y.hi - panel.y.lo));
                    let zeros: Vec<f64> = e
                        .iter()
                        .map(|v| if *v == 0.0 { floor } else { f64::NAN })
                        .collect();
                    let zs = SeriesStyle::markers(PALETTE[i], joint_marker(i)).with_marker(
                        joint_marker(i),
                        12,
                        i as f64 / 5.0,
                    );
                    panel.series(area, &input.t, &zeros, &zs)?;
                }
                panel.title(area, &format!("({label}) tracking error"))?;
            }
        }
        draw_legend(area, strip, &legend)
    })?;

    let mut caption = String::from(
        "Joint trajectories over the single-support phase, one panel per joint: desired θd (solid) from the closed form and (6)–(9)",
    );
    if let Some(cl) = &input.closed_loop {
        let worst = (0..5)
            .filter_map(|i| max_abs_diff(&cl[i], &input.desired[i]))
            .fold(0.0, f64::max);
        caption.push_str(&format!(
            ", closed-loop θ under the computed torque (17) (dashed); the dashed curves should lie on the solid ones, panel (f) gives the tracking error (max {} rad)",
            format_value(worst)
        ));
        let exact: Vec<String> = (0..5)
            .filter(|&i| errors.as_ref().is_some_and(|e| e[i].contains(&0.0)))
            .map(|i| (i + 1).to_string())
            .collect();
        if !exact.is_empty() {
            caption.push_str(&format!(
                "; exact zeros of the error (joints {}) are drawn as markers on the bottom edge",
                exact.join(", ")
            ));
        }
    }
    caption.push('.');
    Ok(Figure {
        file_name: FIG.to_string(),
        title: "Joint trajectories θd(t) and closed-loop θ(t)".to_string(),
        caption,
        svg,
    })
}

/// Marker of joint i (0-based) in multi-joint plots, so joints differ without colour.
pub(crate) fn joint_marker(i: usize) -> Marker {
    [
        Marker::Circle,
        Marker::Square,
        Marker::Triangle,
        Marker::Diamond,
        Marker::Cross,
    ][i % 5]
}
