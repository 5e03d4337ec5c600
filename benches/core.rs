//! Criterion benches for the core engine (issue "Core engine").
//!
//! `cargo bench --bench core`. The rsruckig cases solve the same 1-axis
//! problems (the 1-degree step, v_max 0.67, a_max 0.2) with jerk unlimited
//! (second order, as TylerA) and Discrete duration at the same dt, so the
//! fastest-time ratio is measured side by side in one run.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use jm::{Generator, Move, Profile};
use rsruckig::prelude::*;

fn demo() -> Generator {
    Generator::new(Profile::TylerB, 0.020)
        .target_time(9.9)
        .axis(Move::new(104.144423, 106.603651, 0.66, 0.2).velocities(-0.000404, 0.003625))
        .axis(Move::new(48.766487, 47.693706, 0.33, 0.2).velocities(0.0, 0.003136))
}

fn step() -> Move {
    Move::new(0.0, 1.0, 0.67, 0.2)
}

/// The 1-axis problems both libraries solve: (name, dt, start velocity, target velocity).
const PROBLEMS: [(&str, f64, f64, f64); 2] = [
    ("step_dt0.1", 0.1, 0.0, 0.0),
    ("moving_dt0.02", 0.02, 0.1, -0.05),
];

fn fastest_time(c: &mut Criterion) {
    let mut g = c.benchmark_group("fastest_time_1axis");
    for (name, dt, v0, vf) in PROBLEMS {
        let gen = Generator::new(Profile::TylerA, dt).axis(step().velocities(v0, vf));
        g.bench_function(format!("jm_TylerA/{name}"), |b| {
            b.iter(|| black_box(&gen).fastest_time().unwrap())
        });
        let gen_b = Generator::new(Profile::TylerB, dt).axis(step().velocities(v0, vf));
        g.bench_function(format!("jm_TylerB/{name}"), |b| {
            b.iter(|| black_box(&gen_b).fastest_time().unwrap())
        });

        let mut otg = Ruckig::<1, ThrowErrorHandler>::new(None, dt);
        let mut input = InputParameter::new(None);
        input.current_position = daov_stack![0.0];
        input.current_velocity = daov_stack![v0];
        input.target_position = daov_stack![1.0];
        input.target_velocity = daov_stack![vf];
        input.max_velocity = daov_stack![0.67];
        input.max_acceleration = daov_stack![0.2];
        input.duration_discretization = DurationDiscretization::Discrete;
        let mut traj = Trajectory::new(None);
        otg.calculate(&input, &mut traj).unwrap();
        // Same problem: both find the same whole number of steps.
        let jm_t = gen.fastest_time().unwrap();
        assert!(
            (traj.get_duration() - jm_t).abs() < 1e-9,
            "ruckig {} vs jm {jm_t}",
            traj.get_duration()
        );
        g.bench_function(format!("rsruckig_discrete/{name}"), |b| {
            b.iter(|| {
                otg.calculate(black_box(&input), black_box(&mut traj))
                    .unwrap()
            })
        });
    }
    g.finish();

    let six = Generator::new(Profile::TylerB, 0.02).axes((0..6).map(|i| {
        Move::new(0.1 * i as f64, 1.0 + 0.3 * i as f64, 0.67, 0.2).velocities(0.01 * i as f64, 0.0)
    }));
    c.bench_function("fastest_time_6axes", |b| {
        b.iter(|| black_box(&six).fastest_time().unwrap())
    });
}

fn tables(c: &mut Criterion) {
    let g = demo();
    c.bench_function("demo_fastest_with_table", |b| {
        b.iter(|| black_box(&g).fastest().unwrap())
    });
    let pc = Generator::new(Profile::TylerA, 0.02).axis(step().posicast(1.0, 0.0));
    c.bench_function("posicast_step_fastest_with_table", |b| {
        b.iter(|| black_box(&pc).fastest().unwrap())
    });
}

/// 1024 times over the demo's motion and a little either side, fixed seed.
fn random_times() -> Vec<f64> {
    let mut s = 0x5EEDu64;
    (0..1024)
        .map(|_| {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            -0.5 + 10.9 * ((s >> 11) as f64 / (1u64 << 53) as f64)
        })
        .collect()
}

fn eval(c: &mut Criterion) {
    let t = demo().fastest().unwrap();
    let times = random_times();
    let mut i = 0;
    c.bench_function("eval_axis_random_time", |b| {
        b.iter(|| {
            i = (i + 1) & 1023;
            black_box(&t).eval_axis(0, black_box(times[i])).unwrap()
        })
    });
    let table = t.table(0).unwrap();
    c.bench_function("table_eval_random_time", |b| {
        b.iter(|| {
            i = (i + 1) & 1023;
            black_box(&table).eval(black_box(times[i]))
        })
    });
}

fn print(c: &mut Criterion) {
    let t = demo().fastest().unwrap();
    let mut buf = Vec::with_capacity(1 << 16);
    c.bench_function("print_demo", |b| {
        b.iter(|| {
            buf.clear();
            t.print(&mut buf, "jmDemoProgram output", -50).unwrap();
            black_box(buf.len())
        })
    });
}

/// The C entry points next to the Rust path they wrap: the demo's
/// jmCalcTrajectory (+ jmFreeTrajectory) and a 2-axis jmEvalTrajectory.
fn c_layer(c: &mut Criterion) {
    use jm::ffi::{jmCalcTrajectory, jmEvalTrajectory, jmFreeTrajectory, jmPS, FunctArg, ModeArg};
    let mut g = c.benchmark_group("c_layer");
    let gen = demo();
    g.bench_function("demo/rust_fastest", |b| {
        b.iter(|| black_box(&gen).fastest().unwrap())
    });
    let (mut p0, mut v0, mut pf, mut vf, mut af) = (
        [104.144423, 48.766487],
        [-0.000404, 0.0],
        [106.603651, 47.693706],
        [0.003625, 0.003136],
        [0.0, 0.0],
    );
    let (mut v_max, mut a_max) = ([0.66, 0.33], [0.2, 0.2]);
    let mut calc = |ps: &mut *mut jmPS, t: &mut f64| unsafe {
        jmCalcTrajectory(
            ModeArg(0),
            FunctArg(1),
            0.02,
            2,
            p0.as_mut_ptr(),
            v0.as_mut_ptr(),
            pf.as_mut_ptr(),
            vf.as_mut_ptr(),
            af.as_mut_ptr(),
            9.9,
            v_max.as_mut_ptr(),
            a_max.as_mut_ptr(),
            t,
            ps,
        )
    };
    g.bench_function("demo/c_jmCalcTrajectory", |b| {
        b.iter(|| {
            let (mut ps, mut t) = (std::ptr::null_mut(), 0.0);
            assert_eq!(calc(&mut ps, &mut t).0, 0);
            unsafe { jmFreeTrajectory(&mut ps) };
            t
        })
    });
    let traj = gen.fastest().unwrap();
    let (mut ps, mut t) = (std::ptr::null_mut(), 0.0);
    assert_eq!(calc(&mut ps, &mut t).0, 0);
    let times = random_times();
    let mut i = 0;
    g.bench_function("eval_2axes/rust_eval_axis", |b| {
        b.iter(|| {
            i = (i + 1) & 1023;
            let t = black_box(times[i]);
            (traj.eval_axis(0, t).unwrap(), traj.eval_axis(1, t).unwrap())
        })
    });
    let (mut p, mut v, mut a) = ([0.0; 2], [0.0; 2], [0.0; 2]);
    g.bench_function("eval_2axes/c_jmEvalTrajectory", |b| {
        b.iter(|| {
            i = (i + 1) & 1023;
            unsafe {
                jmEvalTrajectory(
                    ps,
                    black_box(times[i]),
                    p.as_mut_ptr(),
                    v.as_mut_ptr(),
                    a.as_mut_ptr(),
                )
            };
            p[0] + v[1]
        })
    });
    unsafe { jmFreeTrajectory(&mut ps) };
    g.finish();
}

criterion_group!(benches, fastest_time, tables, eval, print, c_layer);
criterion_main!(benches);
