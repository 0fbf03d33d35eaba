//! Criterion benchmarks of the dynamics: one forward-dynamics evaluation (M, H, G, D u,
//! Cholesky solve) of the paper's closed form and of the general model (fixed-size and
//! dynamic routes) side by side in one group, on the five-link and on a 12-link chain; then
//! the closed form's ingredients. Run with `cargo bench -p model --bench dynamics`.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use model::spec::{Actuator, Angle, Body, Link, Quantity, RobotSpec, Sense};
use model::tree::{FixedModel, Model};
use model::{Convention, Params, Robot, Vector5};
use nalgebra::{DVector, SVector};

/// A serial chain of 12 links on relative angles (each 0.3 m, 1 kg, I = 0.01 kg m², centre
/// of mass mid-link), one actuator per joint.
fn chain12() -> RobotSpec {
    let num = Quantity::number;
    let links = (0..12)
        .map(|i| Link {
            name: format!("link{i}"),
            parent: if i == 0 { None } else { Some(i - 1) },
            at: num(if i == 0 { 0.0 } else { 0.3 }),
            coordinate: format!("q{i}"),
            angle: Angle::Relative {
                positive: Sense::Ccw,
                offset: Quantity::zero(),
            },
            length: num(0.3),
            com: num(0.15),
            com_across: Quantity::zero(),
            mass: num(1.0),
            inertia: num(0.01),
        })
        .collect();
    let actuators = (0..12)
        .map(|i| Actuator {
            name: format!("u{i}"),
            between: [
                if i == 0 {
                    Body::Ground
                } else {
                    Body::Link(i - 1)
                },
                Body::Link(i),
            ],
            positive: Sense::Ccw,
        })
        .collect();
    RobotSpec {
        name: "12-link chain".into(),
        gravity: num(9.81),
        parameters: Vec::new(),
        links,
        point_masses: Vec::new(),
        points: Vec::new(),
        actuators,
        walking: None,
    }
}

fn forward_dynamics(c: &mut Criterion) {
    let robot = Robot::new(Params::default(), Convention::Printed).expect("Table 1 is valid");
    let spec = RobotSpec::five_link(&Params::default(), Convention::Printed);
    let fixed5 = FixedModel::<5>::new(&spec).expect("valid");
    let dyn5 = Model::new(&spec).expect("valid");
    let q = Vector5::new(1.4, 1.45, 1.57, 1.7, 1.2);
    let dq = Vector5::new(0.3, -0.2, 0.1, 0.5, -0.4);
    let u = Vector5::new(0.0, 5.0, -3.0, 2.0, 1.0);
    let (qd, dqd, ud) = (
        DVector::from_column_slice(q.as_slice()),
        DVector::from_column_slice(dq.as_slice()),
        DVector::from_column_slice(u.as_slice()),
    );
    let chain = chain12();
    let fixed12 = FixedModel::<12>::new(&chain).expect("valid");
    let dyn12 = Model::new(&chain).expect("valid");
    let q12 = SVector::<f64, 12>::from_fn(|i, _| 0.1 * i as f64 - 0.5);
    let dq12 = SVector::<f64, 12>::from_fn(|i, _| 0.3 - 0.05 * i as f64);
    let u12 = SVector::<f64, 12>::from_fn(|i, _| (i as f64 - 6.0) * 0.5);
    let (q12d, dq12d, u12d) = (
        DVector::from_column_slice(q12.as_slice()),
        DVector::from_column_slice(dq12.as_slice()),
        DVector::from_column_slice(u12.as_slice()),
    );

    let mut group = c.benchmark_group("forward_dynamics");
    group.bench_function("five_link_closed_form", |b| {
        b.iter(|| robot.forward_dynamics(black_box(&q), black_box(&dq), black_box(&u)))
    });
    group.bench_function("five_link_general_fixed", |b| {
        b.iter(|| fixed5.forward_dynamics(black_box(&q), black_box(&dq), black_box(&u)))
    });
    group.bench_function("five_link_general_dynamic", |b| {
        b.iter(|| dyn5.forward_dynamics(black_box(&qd), black_box(&dqd), black_box(&ud)))
    });
    group.bench_function("chain12_general_fixed", |b| {
        b.iter(|| fixed12.forward_dynamics(black_box(&q12), black_box(&dq12), black_box(&u12)))
    });
    group.bench_function("chain12_general_dynamic", |b| {
        b.iter(|| dyn12.forward_dynamics(black_box(&q12d), black_box(&dq12d), black_box(&u12d)))
    });
    group.finish();
}

/// The two-link compass gait (`robots/compass-gait.toml`) on the fixed-size route: the
/// pieces of one right-hand side of a walking step (forward dynamics, and the swing point the
/// guard reads), and its two sin/cos pairs by the lock-step kernel and by libm.
fn compass(c: &mut Criterion) {
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../robots/compass-gait.toml");
    let spec = model::robot_file::load(&path).expect("the shipped compass gait loads");
    let fixed = FixedModel::<2, 0>::new(&spec).expect("valid");
    let swing = model::tree::Site::Point(spec.walking.as_ref().expect("walks").swing_point);
    let q = SVector::<f64, 2>::new(0.2187, -0.3234);
    let dq = SVector::<f64, 2>::new(-1.0918, -0.3772);
    let qa: [f64; 2] = q.into();
    let mut group = c.benchmark_group("compass");
    group.bench_function("forward_dynamics_fixed", |b| {
        b.iter(|| fixed.forward_dynamics(black_box(&q), black_box(&dq), &SVector::zeros()))
    });
    group.bench_function("swing_point_fixed", |b| {
        b.iter(|| fixed.position(swing, black_box(&q)))
    });
    group.bench_function("fast_sin_cos_x2", |b| {
        b.iter(|| model::fast::sin_cos(black_box(&qa)))
    });
    group.bench_function("std_sin_cos_x2", |b| {
        b.iter(|| black_box(qa).map(f64::sin_cos))
    });
    group.finish();
}

fn closed_form(c: &mut Criterion) {
    let robot = Robot::new(Params::default(), Convention::Printed).expect("Table 1 is valid");
    let q = Vector5::new(1.4, 1.45, 1.57, 1.7, 1.2);
    let dq = Vector5::new(0.3, -0.2, 0.1, 0.5, -0.4);
    let u = Vector5::new(0.0, 5.0, -3.0, 2.0, 1.0);
    c.bench_function("forward_dynamics", |b| {
        b.iter(|| robot.forward_dynamics(black_box(&q), black_box(&dq), black_box(&u)))
    });
    c.bench_function("mass_matrix", |b| {
        b.iter(|| robot.mass_matrix(black_box(&q)))
    });
    c.bench_function("terms", |b| {
        b.iter(|| robot.terms(black_box(&q), black_box(&dq)))
    });
    // The two ingredients that dominate: five sin/cos pairs and a 5 × 5 Cholesky solve.
    c.bench_function("std_sin_cos_x5", |b| {
        b.iter(|| black_box(&q).map(f64::sin_cos))
    });
    let qa: [f64; 5] = q.into();
    c.bench_function("fast_sin_cos_x5", |b| {
        b.iter(|| model::fast::sin_cos5(black_box(&qa)))
    });
    let m = robot.mass_matrix(&q);
    c.bench_function("fast_cholesky_solve", |b| {
        b.iter(|| model::fast::cholesky_solve(black_box(&m), black_box(&u)))
    });
    c.bench_function("nalgebra_cholesky_solve", |b| {
        b.iter(|| black_box(m).cholesky().map(|ch| ch.solve(black_box(&u))))
    });
    c.bench_function("inverse_dynamics", |b| {
        b.iter(|| robot.inverse_dynamics(black_box(&q), black_box(&dq), black_box(&u)))
    });
}

criterion_group!(benches, forward_dynamics, compass, closed_form);
criterion_main!(benches);
