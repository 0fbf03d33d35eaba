//! Figure 8: eigenvalues of the linearisation about θeq, open and closed loop.

use plotters::element::Rectangle;
use plotters::style::Color;
use plotters::style::text_anchor::{HPos, VPos};

use super::canvas::{
    self, Axis, Decor, LegendEntry, Marker, Panel, SeriesStyle, draw_err, draw_legend,
    legend_height, u,
};
use super::{Figure, FigureError};
use crate::style::{self, STYLE, format_value};

/// Input of [`eigenvalues`]: eigenvalues as (real, imaginary) pairs (1/s).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct EigenInput {
    /// Eigenvalues of the open-loop linearisation (U = 0) of the state x = (θ − θeq, θ̇).
    pub open_loop: Vec<(f64, f64)>,
    /// Eigenvalues of the linearisation under the computed-torque law (17).
    pub closed_loop: Vec<(f64, f64)>,
}

const FIG: &str = "fig8_eigenvalues.svg";

/// Groups equal eigenvalues (within 1e-6 of the plot's scale): (value, multiplicity).
fn group(values: &[(f64, f64)], scale: f64) -> Vec<((f64, f64), usize)> {
    let tol = 1e-6 * scale.max(1e-300);
    let mut out: Vec<((f64, f64), usize)> = Vec::new();
    for &(re, im) in values
        .iter()
        .filter(|(r, i)| r.is_finite() && i.is_finite())
    {
        match out
            .iter_mut()
            .find(|((r, i), _)| (r - re).abs() <= tol && (i - im).abs() <= tol)
        {
            Some((_, n)) => *n += 1,
            None => out.push(((re, im), 1)),
        }
    }
    out
}

/// Figure 8: the complex plane with open-loop eigenvalues as crosses and closed-loop ones as
/// circles; the right half-plane (unstable) is shaded, multiplicities are written beside
/// repeated eigenvalues.
pub fn eigenvalues(input: &EigenInput) -> Result<Figure, FigureError> {
    let all: Vec<(f64, f64)> = input
        .open_loop
        .iter()
        .chain(&input.closed_loop)
        .copied()
        .filter(|(r, i)| r.is_finite() && i.is_finite())
        .collect();
    if all.is_empty() {
        return Err(FigureError::NoData {
            figure: FIG.to_string(),
        });
    }
    let re: Vec<f64> = all.iter().map(|p| p.0).chain([0.0]).collect();
    let (rlo, rhi) = canvas::finite_range([re.as_slice()]).unwrap_or((-1.0, 1.0));
    let imax = all.iter().fold(0.0f64, |m, p| m.max(p.1.abs()));
    // All-real spectra still get an imaginary axis a quarter of the real span high.
    let ispan = imax.max(0.25 * (rhi - rlo));
    let scale = (rhi - rlo).max(2.0 * ispan);
    let open_style = SeriesStyle::markers(style::VERMILLION, Marker::Cross);
    let closed_style = SeriesStyle::markers(style::BLUE, Marker::Circle);
    let boundary = SeriesStyle::dashed(style::GREY).width(STYLE.thin_line_width + 1);
    let legend = vec![
        LegendEntry::new("open loop (U = 0)", open_style),
        LegendEntry::new("closed loop (17)", closed_style),
        LegendEntry::new("Re λ = 0", boundary),
    ];
    let size = (STYLE.width, STYLE.height);
    let svg = canvas::render(size, |area| {
        let full = canvas::full(size);
        let (strip, rest) = full.split_top(legend_height(full.width(), &legend));
        let x = Axis::linear_data(rlo, rhi, "Re λ (1/s)", 6);
        let y = Axis::linear_data(-ispan, ispan, "Im λ (1/s)", 5);
        let panel = Panel::new(rest, x, y, Decor::default());
        // Shade the unstable half-plane before the axes so the grid stays visible.
        let (x0, _) = panel.px(0.0_f64.clamp(panel.x.lo, panel.x.hi), panel.y.lo);
        if x0 < panel.plot.x1 {
            let shade = style::ORANGE.mix(0.12);
            area.draw(&Rectangle::new(
                [(x0, panel.plot.y0), (panel.plot.x1, panel.plot.y1)],
                shade.filled(),
            ))
            .map_err(draw_err)?;
            canvas::text(
                area,
                "unstable",
                (panel.plot.x1 - u(5), panel.plot.y0 + u(4)),
                STYLE.legend_px,
                (HPos::Right, VPos::Top),
                false,
            )?;
        }
        panel.draw_axes(area)?;
        panel.vline(area, 0.0, &boundary)?;
        for (values, st) in [
            (&input.open_loop, open_style),
            (&input.closed_loop, closed_style),
        ] {
            for ((r, i), n) in group(values, scale) {
                if let Some(p) = panel.map(r, i) {
                    canvas::draw_marker(
                        area,
                        p,
                        st.marker.unwrap_or(Marker::Dot),
                        st.color,
                        u(STYLE.marker_radius + 1),
                    )?;
                    if n > 1 {
                        canvas::text_coloured(
                            area,
                            &format!("×{n}"),
                            (p.0 + u(7), p.1 - u(3)),
                            STYLE.annotation_px,
                            (HPos::Left, VPos::Bottom),
                            false,
                            st.color,
                        )?;
                    }
                }
            }
        }
        draw_legend(area, strip, &legend)
    })?;

    let describe = |v: &[(f64, f64)]| -> String {
        let unstable = v.iter().filter(|p| p.0 > 0.0).count();
        let max_re = v.iter().map(|p| p.0).fold(f64::NEG_INFINITY, f64::max);
        if v.is_empty() {
            "none given".to_string()
        } else {
            format!(
                "{unstable} of {} with Re λ > 0, max Re λ = {} 1/s",
                v.len(),
                format_value(max_re)
            )
        }
    };
    let caption = format!(
        "Eigenvalues of the linearisation about θeq: open loop (crosses; {}) and closed loop under (17) (circles; {}); stable means every circle left of the dashed line.",
        describe(&input.open_loop),
        describe(&input.closed_loop)
    );
    Ok(Figure {
        file_name: FIG.to_string(),
        title: "Eigenvalues of the linearisation, open and closed loop".to_string(),
        caption,
        svg,
    })
}
