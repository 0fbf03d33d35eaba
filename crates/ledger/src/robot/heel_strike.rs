//! Heel-strike configurations: where a claim with `at = "heel_strike"` is evaluated.
//!
//! A heel-strike configuration has the `[walking]` swing point on the ground line (the line
//! through the stance contact that descends by the file's slope) and ahead of the stance
//! contact: both feet on the ground, the legs apart. It is found from a random q ~ U(−π, π)ⁿ
//! by Newton's method on the one equation height(q) = 0 with the minimum-norm step
//! q ← q − height ∇height / |∇height|² (the Jacobian row of the swing point along the
//! ground normal), so the other directions of q — for the compass gait the inter-leg angle,
//! α = (θns − θs)/2 — stay random. A start that does not converge in 30 steps to
//! |height| ≤ 1e-13 · (the robot's size), or that lands behind or on the stance contact
//! (ahead ≤ 1e-3 · size: the legs together), is discarded and another drawn, up to 50 times.
//! The coordinates found are returned in (−π, π].

use std::f64::consts::PI;

use model::spec::RobotSpec;
use model::tree::{Model, Site};
use nalgebra::DVector;

use crate::rng::Rng;

/// The representative of the angle `a` in (−π, π].
fn wrap(a: f64) -> f64 {
    let r = a.rem_euclid(2.0 * PI);
    if r > PI { r - 2.0 * PI } else { r }
}

/// A heel-strike configuration of `spec` (see the module docs); `None` without `[walking]`
/// or if none was found.
pub fn configuration(spec: &RobotSpec, model: &Model, rng: &mut Rng) -> Option<Vec<f64>> {
    let walking = spec.walking.as_ref()?;
    let n = spec.dof();
    let site = Site::Point(walking.swing_point);
    let (s, c) = walking.slope.value.sin_cos();
    // The robot's size: the sum of its link lengths (a scale for lengths).
    let size: f64 = spec
        .links
        .iter()
        .map(|l| l.length.value)
        .sum::<f64>()
        .max(1e-300);
    for _ in 0..50 {
        let mut q = DVector::from_fn(n, |_, _| rng.uniform(-PI, PI));
        for _ in 0..30 {
            let p = model.position(site, &q).ok()?;
            let height = p.x * s + p.y * c;
            let ahead = p.x * c - p.y * s;
            if height.abs() <= 1e-13 * size {
                if ahead > 1e-3 * size {
                    // Each coordinate an angle in (−π, π], as the swap writes them.
                    return Some(q.iter().map(|&x| wrap(x)).collect());
                }
                break;
            }
            let j = model.jacobian(site, &q).ok()?;
            let grad = DVector::from_fn(n, |k, _| j[(0, k)] * s + j[(1, k)] * c);
            let g2 = grad.norm_squared();
            if g2.is_nan() || g2 <= 0.0 {
                break;
            }
            q -= grad * (height / g2);
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every configuration found has the swing foot on the slope (to 1e-13 of the robot's
    /// size, the stopping rule) and ahead of the stance foot; the inter-leg angle varies.
    #[test]
    fn configurations_have_both_feet_on_the_ground_and_the_legs_apart() {
        let spec =
            model::robot_file::parse_str(include_str!("../../../../robots/compass-gait.toml"))
                .expect("shipped file");
        let model = Model::new(&spec).expect("valid");
        let walking = spec.walking.as_ref().expect("[walking]");
        let (s, c) = walking.slope.value.sin_cos();
        let mut rng = Rng::new(7);
        let mut alphas = Vec::new();
        for _ in 0..50 {
            let q = configuration(&spec, &model, &mut rng).expect("found");
            assert!(q.iter().all(|x| x.abs() <= PI));
            let p = model
                .position(
                    Site::Point(walking.swing_point),
                    &DVector::from_column_slice(&q),
                )
                .unwrap();
            // Legs of 1 m each: size 2 m.
            assert!(
                (p.x * s + p.y * c).abs() <= 2e-13,
                "height {}",
                p.x * s + p.y * c
            );
            assert!(p.x * c - p.y * s > 2e-3);
            alphas.push((q[1] - q[0]) / 2.0);
        }
        let spread = alphas.iter().fold(0.0f64, |m, a| m.max(a.abs()));
        assert!(spread > 0.5, "α stays near zero: {spread}");
    }
}
