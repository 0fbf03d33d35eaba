//! Side by side with the `ode_solvers` crate's `Dopri5` (a Rust port of Hairer's code):
//! same accepted and rejected steps on the same problems and tolerances, with Hairer's
//! initial step heuristic in both.
//!
//! Known difference, checked here: ode_solvers counts `num_eval = 3 + 6·nstep` when it
//! computes the initial step — its `hinit` evaluates `f(t0)` itself (2 counted) and the main
//! loop evaluates it again (1 more) — while Hairer (and this crate) count `2 + 6·nstep`.

use dopri::Options;
use dopri::problems::{Arenstorf, Harmonic, Kepler, Problem, VanDerPol, solve};
use ode_solvers::{OutputType, System, Vector2, Vector4};

struct Wrap4<P>(P);
impl<P: Problem<4>> System<f64, Vector4<f64>> for Wrap4<P> {
    fn system(&self, t: f64, y: &Vector4<f64>, dy: &mut Vector4<f64>) {
        let mut d = [0.0; 4];
        self.0.rhs(t, &[y[0], y[1], y[2], y[3]], &mut d);
        for i in 0..4 {
            dy[i] = d[i];
        }
    }
}

struct Wrap2<P>(P);
impl<P: Problem<2>> System<f64, Vector2<f64>> for Wrap2<P> {
    fn system(&self, t: f64, y: &Vector2<f64>, dy: &mut Vector2<f64>) {
        let mut d = [0.0; 2];
        self.0.rhs(t, &[y[0], y[1]], &mut d);
        dy[0] = d[0];
        dy[1] = d[1];
    }
}

/// ode_solvers' Dopri5 on `sys` from 0 to `tf` with Hairer's defaults (safety 0.9, β 0.04,
/// step ratio 0.2–10, max step tf, HINIT, nmax 100000, nstiff 1000), Sparse output.
fn theirs<const D: usize, S: System<f64, ode_solvers::SVector<f64, D>>>(
    sys: S,
    tf: f64,
    y0: ode_solvers::SVector<f64, D>,
    tol: f64,
) -> ode_solvers::dop_shared::Stats {
    ode_solvers::Dopri5::from_param(
        sys,
        0.0,
        tf,
        0.0,
        y0,
        tol,
        tol,
        0.9,
        0.04,
        0.2,
        10.0,
        tf,
        0.0,
        100_000,
        1000,
        OutputType::Sparse,
    )
    .integrate()
    .unwrap()
}

fn compare(name: &str, ours: dopri::Stats, theirs: ode_solvers::dop_shared::Stats) {
    println!("{name}: ours {ours:?}; ode_solvers {theirs:?}");
    assert_eq!(
        ours.naccept, theirs.accepted_steps as usize,
        "{name}: accepted"
    );
    assert_eq!(
        ours.nreject, theirs.rejected_steps as usize,
        "{name}: rejected"
    );
    assert_eq!(
        ours.nfev + 1,
        theirs.num_eval as usize,
        "{name}: ode_solvers counts one more evaluation"
    );
}

#[test]
fn arenstorf_and_kepler_take_the_same_steps_as_ode_solvers() {
    for tol in [1e-6, 1e-8, 1e-10] {
        let p = Arenstorf::default();
        let ours = solve(&p, &Options::default().rtol(tol).atol(tol).dense(false))
            .unwrap()
            .stats();
        compare(
            &format!("arenstorf {tol:e}"),
            ours,
            theirs(Wrap4(p), p.tf(), Vector4::from(p.y0()), tol),
        );
    }
    for e in [0.1, 0.5, 0.9] {
        let p = Kepler::new(Some(e), None).unwrap();
        let tol = 1e-9;
        let ours = solve(&p, &Options::default().rtol(tol).atol(tol).dense(false))
            .unwrap()
            .stats();
        compare(
            &format!("kepler e = {e}"),
            ours,
            theirs(Wrap4(p), p.tf(), Vector4::from(p.y0()), tol),
        );
    }
}

#[test]
fn harmonic_and_van_der_pol_take_the_same_steps_as_ode_solvers() {
    let h = Harmonic::default();
    let ours = solve(&h, &Options::default().rtol(1e-7).atol(1e-7))
        .unwrap()
        .stats();
    compare(
        "harmonic",
        ours,
        theirs(Wrap2(h), h.tf(), Vector2::from(h.y0()), 1e-7),
    );
    // Van der Pol with ε = 0.1 (non-stiff enough that ode_solvers' stiffness error, raised
    // where this crate only warns by default, does not fire).
    let v = VanDerPol::new(Some(0.1), Some(2.0)).unwrap();
    let ours = solve(&v, &Options::default().rtol(1e-6).atol(1e-6))
        .unwrap()
        .stats();
    compare(
        "vdp eps 0.1",
        ours,
        theirs(Wrap2(v), v.tf(), Vector2::from(v.y0()), 1e-6),
    );
}
