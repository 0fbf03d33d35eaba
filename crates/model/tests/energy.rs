//! The passive flow (U = 0) conserves T + V: integrate the full model with `dopri` and watch the
//! energy, which checks M, H and G together (a wrong H or G pumps energy in or out).

use dopri::{Options, integrate};
use model::{Convention, Params, Robot, Vector5};
use nalgebra::SVector;

type State = SVector<f64, 10>;

fn split(y: &State) -> (Vector5, Vector5) {
    (
        y.fixed_rows::<5>(0).into_owned(),
        y.fixed_rows::<5>(5).into_owned(),
    )
}

fn energy(robot: &Robot, y: &State) -> f64 {
    let (q, dq) = split(y);
    robot.kinetic_energy(&q, &dq) + robot.potential_energy(&q)
}

#[test]
fn passive_flow_conserves_energy_for_two_seconds() {
    for convention in Convention::ALL {
        let robot = Robot::new(Params::default(), convention).expect("Table 1 is valid");
        // Near the upright posture of the paper, moving: the robot falls and flails for 2 s.
        let q0 = Vector5::new(1.45, 1.5, 1.6, 1.7, 1.4);
        let dq0 = Vector5::new(0.5, -0.3, 0.2, 1.0, -1.5);
        let mut y0 = State::zeros();
        y0.fixed_rows_mut::<5>(0).copy_from(&q0);
        y0.fixed_rows_mut::<5>(5).copy_from(&dq0);
        let zero = Vector5::zeros();
        let mut failure = None;
        let rhs = |_t: f64, y: &State, dy: &mut State| {
            let (q, dq) = split(y);
            match robot.forward_dynamics(&q, &dq, &zero) {
                Ok(ddq) => {
                    dy.fixed_rows_mut::<5>(0).copy_from(&dq);
                    dy.fixed_rows_mut::<5>(5).copy_from(&ddq);
                }
                Err(e) => {
                    failure.get_or_insert(e);
                    dy.fill(f64::NAN); // the integrator reports NonFinite
                }
            }
        };
        let opts = Options::default().rtol(1e-10).atol(1e-10);
        let sol = integrate(rhs, 0.0, &y0, 2.0, &opts).expect("integrates");
        assert!(failure.is_none(), "{failure:?}");
        let e0 = energy(&robot, &y0);
        // Scale of the energy exchanged: the largest kinetic energy reached (≥ the potential
        // energy released), and never less than |V| at the start.
        let scale = sol
            .states()
            .iter()
            .map(|y| {
                let (q, dq) = split(y);
                robot.kinetic_energy(&q, &dq)
            })
            .fold(robot.potential_energy(&q0).abs(), f64::max);
        let drift = sol
            .states()
            .iter()
            .map(|y| (energy(&robot, y) - e0).abs())
            .fold(0.0, f64::max);
        let steps = sol.stats().naccept as f64;
        // Each accepted step commits a local error ≲ tol (1e-10, mixed abs/rel) in the state,
        // which changes E by ≲ tol · scale; these add up (they do not grow exponentially, E is
        // conserved by the exact flow), so |ΔE| ≲ steps · 1e-10 · scale. A model error (a wrong
        // Coriolis sign or lever) drifts by O(1) of the scale within a fraction of a second.
        println!(
            "{convention}: {steps} steps, drift {drift:e} J, scale {scale:e} J, bound {:e} J",
            steps * 1e-10 * scale
        );
        assert!(
            drift <= steps * 1e-10 * scale,
            "energy drift {drift:e} J over {steps} steps"
        );
    }
}
