//! Figure 5: passive dynamics (U = 0), energy drift of the derived and the printed model.

use super::canvas::{
    self, Axis, Decor, LegendEntry, Marker, Panel, SeriesStyle, draw_legend, legend_height, u,
};
use super::{Figure, FigureError, check_len};
use crate::style::{self, STYLE, format_value};

/// Input of [`energy_drift`]: total energy E = T + V along passive (U = 0) simulations.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct EnergyInput {
    /// Sample times of the derived-model run (s).
    pub t: Vec<f64>,
    /// E(t) of the model derived here (J).
    pub derived: Vec<f64>,
    /// Sample times of the printed-model run (s); may end early if that run diverged.
    pub printed_t: Option<Vec<f64>>,
    /// E(t) along the run of the printed M, H, G (J); `None` if not simulated.
    pub printed: Option<Vec<f64>>,
}

const FIG: &str = "fig5_energy_drift.svg";

/// |E(t) − E(t₀)| with the first finite sample as E(t₀).
fn drift(e: &[f64]) -> Vec<f64> {
    let e0 = e
        .iter()
        .copied()
        .find(|v| v.is_finite())
        .unwrap_or(f64::NAN);
    e.iter().map(|v| (v - e0).abs()).collect()
}

/// Figure 5: |E(t) − E(0)| on a log scale for the passive robot. A conservative model keeps
/// it at integration-error level; a model whose M, H, G are inconsistent gains or loses
/// energy. Exact zeros (other than t₀) are marked on the bottom edge.
pub fn energy_drift(input: &EnergyInput) -> Result<Figure, FigureError> {
    check_len(FIG, "derived", input.t.len(), &input.derived)?;
    let printed: Option<(&Vec<f64>, &Vec<f64>)> = match (&input.printed_t, &input.printed) {
        (Some(t), Some(e)) => {
            check_len(FIG, "printed", t.len(), e)?;
            Some((t, e))
        }
        (None, Some(e)) => {
            check_len(FIG, "printed", input.t.len(), e)?;
            Some((&input.t, e))
        }
        _ => None,
    };
    let d_der = drift(&input.derived);
    let d_pr = printed.map(|(t, e)| (t, drift(e)));
    let mut slices: Vec<&[f64]> = vec![&d_der];
    if let Some((_, d)) = &d_pr {
        slices.push(d);
    }
    if canvas::finite_range(slices.iter().copied()).is_none() {
        return Err(FigureError::NoData {
            figure: FIG.to_string(),
        });
    }
    let (plo, phi) = canvas::positive_range(slices.iter().copied()).unwrap_or((1e-16, 1.0));
    let mut times: Vec<&[f64]> = vec![&input.t];
    if let Some((t, _)) = &d_pr {
        times.push(t);
    }
    let (tlo, thi) = canvas::finite_range(times).unwrap_or((0.0, 1.0));

    let der_style = SeriesStyle::solid(style::BLUE);
    let pr_style = SeriesStyle::dashed(style::VERMILLION);
    let zero_style = SeriesStyle::markers(style::GREY, Marker::Triangle);
    let zeros = d_der.iter().skip(1).filter(|v| **v == 0.0).count()
        + d_pr
            .as_ref()
            .map_or(0, |(_, d)| d.iter().skip(1).filter(|v| **v == 0.0).count());
    let mut legend = vec![LegendEntry::new("derived model", der_style)];
    if d_pr.is_some() {
        legend.push(LegendEntry::new("printed M, H, G", pr_style));
    }
    if zeros > 0 {
        legend.push(LegendEntry::new("exact 0 (at axis floor)", zero_style));
    }
    let size = (STYLE.width, STYLE.height);
    let svg = canvas::render(size, |area| {
        let full = canvas::full(size);
        let (strip, rest) = full.split_top(legend_height(full.width(), &legend));
        let x = Axis::linear(tlo, thi, "time t (s)", 6);
        let y = Axis::log(plo, phi, "|E(t) − E(0)| (J)");
        let panel = Panel::new(rest, x, y, Decor::default());
        panel.draw_axes(area)?;
        panel.series(area, &input.t, &d_der, &der_style)?;
        if let Some((t, d)) = &d_pr {
            panel.series(area, t, d, &pr_style)?;
        }
        let mut marks: Vec<(&[f64], &[f64])> = vec![(&input.t, &d_der)];
        if let Some((t, d)) = &d_pr {
            marks.push((t.as_slice(), d.as_slice()));
        }
        for (t, d) in marks {
            for (tt, v) in t.iter().zip(d).skip(1) {
                if *v == 0.0 && tt.is_finite() {
                    let (px, py) = panel.px(*tt, panel.y.lo);
                    canvas::draw_marker(
                        area,
                        (px, py - u(STYLE.marker_radius + 1)),
                        Marker::Triangle,
                        style::GREY,
                        u(STYLE.marker_radius),
                    )?;
                }
            }
        }
        draw_legend(area, strip, &legend)
    })?;

    let max = |d: &[f64]| {
        d.iter()
            .copied()
            .filter(|v| v.is_finite())
            .fold(0.0, f64::max)
    };
    let mut caption = format!(
        "Energy drift |E(t) − E(0)| of the unactuated robot (U = 0) on a log scale: the derived model (max {} J) should stay at the integrator's error level",
        format_value(max(&d_der))
    );
    if let Some((t, d)) = &d_pr {
        caption.push_str(&format!(
            "; the printed M, H, G (max {} J",
            format_value(max(d))
        ));
        let end = t
            .iter()
            .copied()
            .filter(|v| v.is_finite())
            .fold(f64::NEG_INFINITY, f64::max);
        if end < thi {
            caption.push_str(&format!(", run ended at t = {} s", format_value(end)));
        }
        caption.push_str(") do not conserve energy if their curve climbs away");
    }
    caption.push('.');
    Ok(Figure {
        file_name: FIG.to_string(),
        title: "Passive dynamics: energy drift, derived vs printed model".to_string(),
        caption,
        svg,
    })
}
