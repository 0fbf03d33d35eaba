//! Reproduction of published runs of Hairer's `dopri5.f`.
//!
//! Source of every reference number below: the outputs of Hairer's Fortran `dopri5.f`
//! (drivers after Hairer's `dr_dopri5.f`) committed by the russell project,
//! github.com/cpmech/russell, files `russell_ode/data/fortran_dopri5_arenstorf.txt`,
//! `fortran_dopri5_hairer_wanner_eq1.txt`, `fortran_dopri5_van_der_pol_debug.txt` and
//! `logs/fortran_dopri5_robertson.txt` (drivers with the parameters quoted in each test).
//! Step counts must match exactly; states agree to the printed digits up to rounding
//! differences between Fortran and Rust arithmetic (a few ulps per step, amplified by the
//! problem's conditioning — hence the 1e-9 for Arenstorf asked for by the issue).
//!
//! Every run is checked under every arithmetic: [`Arithmetic::Hairer`] (the default,
//! `dopri5.f`'s operations), [`Arithmetic::Fast`] and [`Arithmetic::FastPortable`] (the same
//! formulas arranged for speed, which differ in rounding only), with the same bounds.

use dopri::problems::{Arenstorf, CosineDecay, VanDerPol, solve};
use dopri::{Arithmetic, Options, Stats, integrate};

const ALL: [Arithmetic; 3] = [
    Arithmetic::Hairer,
    Arithmetic::Fast,
    Arithmetic::FastPortable,
];

/// `y` agrees with a value `printed` by `dopri5.f` to 16 significant digits. Under
/// [`Arithmetic::Hairer`] it must agree to every printed digit: the run is the Fortran's bit for
/// bit, so only the print's rounding (≤ half a unit in the 16th digit, ≤ 1e-15·|printed|)
/// separates them. Under the fast arithmetics rounding differences accumulate over the run,
/// amplified by the problem's conditioning, so `fast_bound` (absolute) is the test's own.
fn agrees(arith: Arithmetic, y: f64, printed: f64, fast_bound: f64) -> bool {
    let bound = match arith {
        Arithmetic::Hairer => 1e-15 * printed.abs(),
        Arithmetic::Fast | Arithmetic::FastPortable => fast_bound,
    };
    (y - printed).abs() <= bound
}

#[test]
fn arenstorf_rtol_1e_7_h0_1e_4_matches_dopri5_f() {
    for arith in ALL {
        // dr_dopri5: RTOL = ATOL = 1e-7, WORK(7) = H = 1e-4, all other parameters default.
        let p = Arenstorf::default();
        let sol = solve(
            &p,
            &Options::default()
                .arithmetic(arith)
                .rtol(1e-7)
                .atol(1e-7)
                .h0(1e-4)
                .dense(false),
        )
        .unwrap();
        assert_eq!(
            sol.stats(),
            Stats {
                nfev: 1430,
                nstep: 238,
                naccept: 217,
                nreject: 21
            }
        );
        let (t, y) = sol.last();
        assert!((t - Arenstorf::PERIOD).abs() < 1e-15 * Arenstorf::PERIOD);
        let published = [
            9.940021704030663e-01,
            9.040891036151961e-06,
            1.459758305600828e-03,
            -2.001245515834718e+00,
        ];
        for i in 0..4 {
            // Fast: 1e-9, the bound (the orbit passes the moon and amplifies
            // rounding differences ~1e4-fold; measured 4e-13 … 2e-10 with FMA).
            assert!(
                agrees(arith, y[i], published[i], 1e-9),
                "y[{i}] = {:e}, published {:e}",
                y[i],
                published[i]
            );
        }
        // Hairer's H on return (predicted next step), printed as h = 5.258587607119909E-04.
        assert!(agrees(arith, sol.next_step(), 5.258587607119909e-4, 1e-10));
        // The actual number of calls: Hairer counts 2 at the start although, with H given,
        // HINIT is not called.
        assert_eq!(sol.f_calls(), 1 + 6 * 238);
    }
}

#[test]
fn hairer_wanner_eq1_rtol_1e_4_h0_1e_4_matches_dopri5_f() {
    for arith in ALL {
        // Driver: F(1) = -50 (Y(1) - COS(X)), X = 0..1.5, RTOL = ATOL = 1e-4, H = 1e-4.
        let sol = solve(
            &CosineDecay::default(),
            &Options::default()
                .arithmetic(arith)
                .rtol(1e-4)
                .atol(1e-4)
                .h0(1e-4),
        )
        .unwrap();
        assert_eq!(
            sol.stats(),
            Stats {
                nfev: 236,
                nstep: 39,
                naccept: 39,
                nreject: 0
            }
        );
        // printed y = 9.063921649310544E-02; the problem is strongly contractive, so rounding
        // differences stay at the ulp level.
        assert!(agrees(arith, sol.last().1[0], 9.063921649310544e-02, 1e-13));
    }
}

#[test]
fn van_der_pol_eps_0_003_matches_dopri5_f_and_detects_stiffness() {
    for arith in ALL {
        // Driver: EPS = 0.003, y0 = (2, 0), X = 0..2, RTOL = ATOL = 1e-3, H = 1e-4, NSTIFF = 1.
        let p = VanDerPol::default();
        let sol = solve(
            &p,
            &Options::default()
                .arithmetic(arith)
                .rtol(1e-3)
                .atol(1e-3)
                .h0(1e-4)
                .nstiff(1),
        )
        .unwrap();
        assert_eq!(
            sol.stats(),
            Stats {
                nfev: 2558,
                nstep: 426,
                naccept: 406,
                nreject: 20
            }
        );
        let (_, y) = sol.last();
        // printed y = 1.820788982019278E+00 -7.853646714272298E-01
        assert!(agrees(arith, y[0], 1.820788982019278, 1e-9));
        assert!(agrees(arith, y[1], -7.853646714272298e-01, 1e-9));
        // printed: THE PROBLEM SEEMS TO BECOME STIFF AT X = 8.973510130811428E-02, ACCEPTED STEP = 32
        let ts = sol.stiff_at().expect("stiffness detected");
        assert!(
            agrees(arith, ts, 8.973510130811428e-02, 1e-12),
            "stiff at {ts}"
        );
        // The same run asked to stop on stiffness stops there with Error::Stiff.
        let err = solve(
            &p,
            &Options::default()
                .arithmetic(arith)
                .rtol(1e-3)
                .atol(1e-3)
                .h0(1e-4)
                .nstiff(1)
                .stiffness(dopri::Stiffness::Error),
        );
        match err {
            Err(dopri::Error::Stiff { t }) => assert!((t - ts).abs() < 1e-15),
            other => panic!("expected Error::Stiff, got {other:?}"),
        }
    }
}

#[test]
fn robertson_rtol_1e_2_atol_1e_8_matches_dopri5_f() {
    for arith in ALL {
        // Driver: Robertson's reaction, X = 0..0.3, RTOL = 1e-2, ATOL = 1e-6·RTOL, H = 1e-6.
        let rober = |_t: f64, y: &[f64; 3], dy: &mut [f64; 3]| {
            dy[0] = -0.04 * y[0] + 1.0e4 * y[1] * y[2];
            dy[2] = 3.0e7 * y[1] * y[1];
            dy[1] = -dy[0] - dy[2];
        };
        let sol = integrate(
            rober,
            0.0,
            &[1.0, 0.0, 0.0],
            0.3,
            &Options::default()
                .arithmetic(arith)
                .rtol(1e-2)
                .atol(1e-8)
                .h0(1e-6),
        )
        .unwrap();
        assert_eq!(
            sol.stats(),
            Stats {
                nfev: 1298,
                nstep: 216,
                naccept: 210,
                nreject: 6
            }
        );
        let (_, y) = sol.last();
        // printed y = 9.886740219082688E-01 3.441229862210223E-05 1.129156579311001E-02
        let published = [
            9.886740219082688e-01,
            3.441229862210223e-05,
            1.129156579311001e-02,
        ];
        for i in 0..3 {
            assert!(
                agrees(
                    arith,
                    y[i],
                    published[i],
                    1e-9 * published[i].abs().max(1e-3)
                ),
                "y[{i}] = {:e}",
                y[i]
            );
        }
    }
}
