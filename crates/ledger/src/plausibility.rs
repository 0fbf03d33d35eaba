//! Parameter plausibility: is every centre of mass inside its link, and is M(θ) positive
//! definite over the workspace?

use std::f64::consts::PI;

use model::Vector5;

use crate::check::Status;
use crate::report::PlausibilityResult;
use crate::rng::Rng;

/// Number of sampled configurations for the positive-definiteness check.
pub const WORKSPACE_SAMPLES: usize = 2000;

/// The findings for `case`: `com_inside_link[i]` (0 ≤ k_i ≤ l_i, i = 1..5) and
/// `M_positive_definite` (smallest eigenvalue of M(θ) over θ ∈ [−π, π]⁵, sampled, > 0).
pub fn findings(case: &gait::Case) -> Vec<PlausibilityResult> {
    let p = &case.robot;
    let mut out = Vec::new();
    for i in 0..5 {
        let (k, l) = (p.com[i], p.length[i]);
        let ok = (0.0..=l).contains(&k);
        out.push(PlausibilityResult {
            id: format!("com_inside_link[{}]", i + 1),
            what: format!(
                "0 ≤ k{} ≤ l{} (centre of mass of link {} on the link)",
                i + 1,
                i + 1,
                i + 1
            ),
            status: if ok { Status::Holds } else { Status::Fails },
            value: k,
            limit: l,
        });
    }
    if let Ok(robot) = case.robot() {
        let mut rng = Rng::new(7);
        let mut min_eig = f64::INFINITY;
        for k in 0..WORKSPACE_SAMPLES {
            let th = if k == 0 {
                gait::theta_eq()
            } else {
                Vector5::from_fn(|_, _| rng.uniform(-PI, PI))
            };
            let m = robot.mass_matrix(&th);
            let e = m.symmetric_eigenvalues().min();
            min_eig = min_eig.min(e);
        }
        out.push(PlausibilityResult {
            id: "M_positive_definite".into(),
            what: format!("smallest eigenvalue of M(θ) over {WORKSPACE_SAMPLES} sampled θ ∈ [−π, π]⁵ (must be > 0)"),
            status: if min_eig > 0.0 { Status::Holds } else { Status::Fails },
            value: min_eig,
            limit: 0.0,
        });
    }
    out
}
