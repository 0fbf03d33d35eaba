//! The reports' walking sections: in the five-link paper's report, its gait through the
//! impact ([`paper`]: `summary.json` section `walking`, own checks `walking.paper_*`, the
//! report's "Walking" section); in the report of a robot derivation with a published periodic
//! gait, that gait reproduced ([`cycle`]: fixed point, Floquet multipliers, walking figures).

pub mod cycle;
pub mod paper;

use model::Convention;
use serde_json::{Value, json};

use crate::document::{Cell, Emphasis, Section, Table, number};
use crate::pipeline::own_checks::row;
use crate::summary::CheckRow;

/// Everything the five-link paper's walking section shows.
pub struct Walking {
    /// The paper's gait through the impact, one per convention (or why it failed).
    pub paper: Vec<(Convention, Result<paper::ThroughImpact, String>)>,
}

/// Computes the walking section for `case`.
pub fn compute(case: &gait::Case) -> Walking {
    let paper = Convention::ALL
        .iter()
        .map(|&c| (c, paper::through_impact(case, c).map_err(|e| e.to_string())))
        .collect();
    Walking { paper }
}

impl Walking {
    /// The `walking` section of `summary.json`.
    pub fn summary(&self) -> Value {
        let mut paper = serde_json::Map::new();
        for (c, r) in &self.paper {
            let v = match r {
                Ok(t) => serde_json::to_value(t).unwrap_or(Value::Null),
                Err(e) => json!({ "error": e }),
            };
            paper.insert(c.as_str().to_string(), v);
        }
        json!({ "paper_gait": paper })
    }

    /// The own checks: the impact's at the paper's tf (angular momentum, constraint,
    /// energy) and the ground reaction by two methods. A part that could not be computed is a
    /// failing check.
    pub fn checks(&self) -> Vec<CheckRow> {
        let mut out = Vec::new();
        for (c, r) in &self.paper {
            let id = |s: &str| format!("walking.paper_{}.{s}", c.as_str());
            match r {
                Ok(t) => {
                    // Rounding of sums of ~10 terms (see walk's tests).
                    out.push(row(id("impact_momentum"), t.momentum_error, 1e-12));
                    out.push(row(id("impact_constraint"), t.constraint_residual, 1e-12));
                    // A plastic impact loses energy: −ΔT ≤ rounding of T (~1e-12 J here).
                    out.push(row(
                        id("impact_energy_gain"),
                        (-t.energy_lost).max(0.0),
                        1e-12,
                    ));
                    // Two methods for the ground reaction: their difference is the central
                    // difference's truncation and rounding, ~1e-10 of m g.
                    out.push(row(
                        id("reaction_two_methods"),
                        t.reaction_method_difference,
                        1e-7,
                    ));
                }
                Err(_) => out.push(row(id("computed"), f64::NAN, 0.0)),
            }
        }
        out
    }

    /// The report's "Walking" section.
    pub fn section(&self) -> Section {
        let mut paragraphs = vec![
            "The paper designs the single-support phase only. Below, the desired gait θd(t) of this case is taken through the end of its step: where the swing ankle is at tf, the heel strike there (rigid, plastic, no slip, the stance ankle lifting off; crate walk, from the floating-base model), the swap of legs, and the resulting state against the gait's own start θd(t0), θ̇d(t0); along the step, the ground reaction on the stance foot (root rows of the floating-base model, checked against the centre of mass's acceleration) and the swing foot's clearance. Every verdict below is computed from these numbers.".to_string(),
        ];
        for (c, r) in &self.paper {
            paragraphs.push(match r {
                Ok(t) => t.verdict.clone(),
                Err(e) => format!("convention {}: not computed: {e}", c.as_str()),
            });
        }
        let mut tables = vec![self.impact_table()];
        for (c, r) in &self.paper {
            if let Ok(t) = r {
                tables.push(state_table(*c, t));
            }
        }
        Section {
            id: "walking",
            heading: "Walking".to_string(),
            paragraphs,
            tables,
        }
    }

    fn impact_table(&self) -> Table {
        let ok: Vec<&paper::ThroughImpact> = self
            .paper
            .iter()
            .filter_map(|(_, r)| r.as_ref().ok())
            .collect();
        let at = |v: f64, t: f64| format!("{} (t = {} s)", number(v), number(t));
        let rows: Vec<(&str, RowFn)> = vec![
            (
                "swing ankle height at tf (m)",
                Box::new(|t| num(t.height_tf)),
            ),
            (
                "swing ankle ahead of the stance ankle at tf (m)",
                Box::new(|t| num(t.ahead_tf)),
            ),
            (
                "swing ankle normal velocity at tf (m/s)",
                Box::new(|t| num(t.normal_speed_tf)),
            ),
            ("heel strike at tf", Box::new(|t| yes_no(t.strikes_at_tf))),
            (
                "swing ankle height at t0 (m)",
                Box::new(|t| num(t.height_t0)),
            ),
            (
                "impulse at tf, tangential (N·s)",
                Box::new(|t| num(t.impulse[0])),
            ),
            (
                "impulse at tf, normal (N·s)",
                Box::new(|t| num(t.impulse[1])),
            ),
            (
                "kinetic energy lost at tf (J)",
                Box::new(|t| num(t.energy_lost)),
            ),
            (
                "old stance ankle lift-off speed (m/s)",
                Box::new(|t| num(t.lift_off_speed)),
            ),
            (
                "max |θ⁺ − θd(t0)| (rad)",
                Box::new(|t| num(max_abs(&t.defect_q))),
            ),
            (
                "max |θ̇⁺ − θ̇d(t0)| (rad/s)",
                Box::new(|t| num(max_abs(&t.defect_dq))),
            ),
            (
                "smallest normal force on the stance foot (N)",
                Box::new(move |t| Cell::Number(at(t.min_normal_force, t.t_min_normal_force))),
            ),
            (
                "largest friction ratio |F_t/F_n| needed",
                Box::new(move |t| Cell::Number(at(t.max_friction_ratio, t.t_max_friction_ratio))),
            ),
            (
                "smallest swing-ankle height inside (t0, tf) (m)",
                Box::new(move |t| Cell::Number(at(t.min_clearance, t.t_min_clearance))),
            ),
            ("periodic walk", Box::new(|t| yes_no(t.periodic_walk))),
        ];
        Table {
            id: "walking-impact",
            heading: "The paper's gait at the end of its step and through the impact",
            empty: "Not computed.",
            header: &["quantity", "convention printed", "convention hanging"],
            rows: rows
                .iter()
                .map(|(what, f)| {
                    std::iter::once(Cell::Text((*what).to_string()))
                        .chain(ok.iter().map(|t| f(t)))
                        .collect()
                })
                .filter(|r: &Vec<Cell>| r.len() == 1 + Convention::ALL.len())
                .collect(),
        }
    }
}

/// One row of the impact table: its value for one convention.
type RowFn = Box<dyn Fn(&paper::ThroughImpact) -> Cell>;

fn num(v: f64) -> Cell {
    Cell::Number(number(v))
}

fn yes_no(ok: bool) -> Cell {
    Cell::Verdict {
        word: if ok { "yes" } else { "no" }.to_string(),
        ok,
        emphasis: Emphasis::WhenBad,
    }
}

fn max_abs(x: &[f64]) -> f64 {
    x.iter().fold(0.0_f64, |a, v| a.max(v.abs()))
}

/// Per joint: θd(tf), θ̇d(tf), the state after impact and swap, θd(t0), θ̇d(t0), the defect.
fn state_table(c: Convention, t: &paper::ThroughImpact) -> Table {
    let n = t.defect_q.len();
    let (id, heading) = match c {
        Convention::Printed => (
            "walking-printed",
            "Desired state at tf, after impact and swap, and at t0 (convention printed)",
        ),
        Convention::Hanging => (
            "walking-hanging",
            "Desired state at tf, after impact and swap, and at t0 (convention hanging)",
        ),
    };
    Table {
        id,
        heading,
        empty: "",
        header: &[
            "joint",
            "θd(tf)",
            "θ̇d(tf)",
            "θ⁺",
            "θ̇⁺",
            "θd(t0)",
            "θ̇d(t0)",
            "θ⁺ − θd(t0)",
            "θ̇⁺ − θ̇d(t0)",
        ],
        rows: (0..n)
            .map(|i| {
                vec![
                    Cell::Text(format!("θ{}", i + 1)),
                    num(t.end[i]),
                    num(t.end[n + i]),
                    num(t.post[i]),
                    num(t.post[n + i]),
                    num(t.start[i]),
                    num(t.start[n + i]),
                    num(t.defect_q[i]),
                    num(t.defect_dq[i]),
                ]
            })
            .collect(),
    }
}
