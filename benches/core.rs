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
    jm::demo::generator()
}

fn step() -> Move {
    Move::new(0.0, 1.0, 0.67, 0.2)
}

#[path = "../tests/common/mod.rs"]
mod common;

/// One single-axis fastest-time problem for both libraries: start state,
/// target state, limits and dt. jm solves it with TylerA (constant
/// acceleration, as rsruckig with unlimited jerk) and, where `tf != 0`,
/// osculates with the moving target; rsruckig is given the target's state at
/// `tf` (it has no moving targets), Discrete durations at the same dt.
#[derive(Clone)]
struct Case {
    name: &'static str,
    dt: f64,
    tf: f64,
    m: Move,
}

fn named_cases() -> Vec<Case> {
    let d = jm::demo::inputs();
    vec![
        Case {
            name: "step_1deg_dt0.1",
            dt: 0.1,
            tf: 0.,
            m: step(),
        },
        Case {
            name: "step_1deg_dt0.001",
            dt: 0.001,
            tf: 0.,
            m: step(),
        },
        Case {
            name: "demo_axis0_dt0.02",
            dt: 0.02,
            tf: jm::demo::TF,
            m: d[0].clone(),
        },
        Case {
            name: "demo_axis1_dt0.02",
            dt: 0.02,
            tf: jm::demo::TF,
            m: d[1].clone(),
        },
        Case {
            name: "flyback_moving_ends_dt0.02",
            dt: 0.02,
            tf: 0.,
            m: Move::new(0.0, -1.0, 0.67, 0.2).velocities(0.1, 0.1),
        },
        Case {
            name: "cruise_10deg_dt0.01",
            dt: 0.01,
            tf: 0.,
            m: Move::new(0.0, 10.0, 0.67, 0.2),
        },
    ]
}

/// 1,024 seeded problems: rest-to-rest and moving ends, 0.01..100 units,
/// dt from 0.001 to 0.1, so that no branch predictor learns one.
fn random_cases() -> Vec<Case> {
    let mut r = common::Rng::new(0xbe_0008);
    (0..1024)
        .map(|_| {
            let v_max = r.range(0.1, 1.0);
            let a_max = r.range(0.05, 0.5);
            let d = 10f64.powf(r.range(-2., 2.)) * if r.chance(0.5) { 1. } else { -1. };
            let (v0, vf) = if r.chance(0.5) {
                (0., 0.)
            } else {
                (r.range(-0.5, 0.5) * v_max, r.range(-0.5, 0.5) * v_max)
            };
            Case {
                name: "random",
                dt: [0.1, 0.02, 0.01, 0.001][r.below(4)],
                tf: 0.,
                m: Move::new(0., d, v_max, a_max).velocities(v0, vf),
            }
        })
        .collect()
}

struct Ruck {
    otg: Ruckig<1, ThrowErrorHandler>,
    input: InputParameter<1>,
    traj: Trajectory<1>,
}

fn ruckig(c: &Case) -> Ruck {
    let m = &c.m;
    let (pf, vf) = jm::solve::target(m.pf, m.vf, m.af, c.tf, c.tf);
    let otg = Ruckig::<1, ThrowErrorHandler>::new(None, c.dt);
    let mut input = InputParameter::new(None);
    input.current_position = daov_stack![m.p0];
    input.current_velocity = daov_stack![m.v0];
    input.target_position = daov_stack![pf];
    input.target_velocity = daov_stack![vf];
    input.max_velocity = daov_stack![m.v_max];
    input.max_acceleration = daov_stack![m.a_max];
    input.duration_discretization = DurationDiscretization::Discrete;
    Ruck {
        otg,
        input,
        traj: Trajectory::new(None),
    }
}

/// `jmCalcTrajectory(jmFastestTime, jmTylerA, …)` for one axis.
fn c_fastest_time(c: &Case) -> f64 {
    use jm::ffi::{jmCalcTrajectory, FunctArg, ModeArg};
    let m = &c.m;
    let (mut p0, mut v0, mut pf, mut vf, mut af) = ([m.p0], [m.v0], [m.pf], [m.vf], [m.af]);
    let (mut vm, mut am, mut t) = ([m.v_max], [m.a_max], 0.0);
    let mut ps = std::ptr::null_mut();
    let s = unsafe {
        jmCalcTrajectory(
            ModeArg(1),
            FunctArg(0),
            c.dt,
            1,
            p0.as_mut_ptr(),
            v0.as_mut_ptr(),
            pf.as_mut_ptr(),
            vf.as_mut_ptr(),
            af.as_mut_ptr(),
            c.tf,
            vm.as_mut_ptr(),
            am.as_mut_ptr(),
            &mut t,
            &mut ps,
        )
    };
    assert_eq!(s.0, 0);
    t
}

fn gen(c: &Case) -> Generator {
    Generator::new(Profile::TylerA, c.dt)
        .target_time(c.tf)
        .axis(c.m.clone())
}

fn fastest_time(c: &mut Criterion) {
    let mut g = c.benchmark_group("fastest_time_1axis");
    for case in named_cases() {
        let jm = gen(&case);
        let jm_t = jm.fastest_time().unwrap();
        assert_eq!(c_fastest_time(&case), jm_t);
        g.bench_function(format!("jm_rust/{}", case.name), |b| {
            b.iter(|| black_box(&jm).fastest_time().unwrap())
        });
        g.bench_function(format!("jm_c/{}", case.name), |b| {
            b.iter(|| c_fastest_time(black_box(&case)))
        });
        let mut r = ruckig(&case);
        r.otg.calculate(&r.input, &mut r.traj).unwrap();
        if case.tf == 0. {
            // Same problem: both find the same whole number of steps.
            assert!((r.traj.get_duration() - jm_t).abs() < 1e-9, "{}", case.name);
        }
        g.bench_function(format!("rsruckig_discrete/{}", case.name), |b| {
            b.iter(|| r.otg.calculate(black_box(&r.input), &mut r.traj).unwrap())
        });
    }
    let cases = random_cases();
    let gens: Vec<Generator> = cases.iter().map(gen).collect();
    let mut rucks: Vec<Ruck> = cases.iter().map(ruckig).collect();
    for (c, (j, r)) in cases.iter().zip(gens.iter().zip(rucks.iter_mut())) {
        let t = j.fastest_time().unwrap();
        r.otg.calculate(&r.input, &mut r.traj).unwrap();
        // Rest to rest, both find the same whole number of steps (with moving
        // ends rsruckig gives the true minimum, jm the memo's answer).
        if c.m.v0 == 0. && c.m.vf == 0. {
            assert!(
                (r.traj.get_duration() - t).abs() < 1e-6 * t.max(1.),
                "{} vs {t}",
                r.traj.get_duration()
            );
        }
        assert_eq!(c_fastest_time(c), t);
    }
    let mut i = 0;
    g.bench_function("jm_rust/random_mix_1024", |b| {
        b.iter(|| {
            i = (i + 1) & 1023;
            black_box(&gens[i]).fastest_time().unwrap()
        })
    });
    g.bench_function("jm_c/random_mix_1024", |b| {
        b.iter(|| {
            i = (i + 1) & 1023;
            c_fastest_time(black_box(&cases[i]))
        })
    });
    g.bench_function("rsruckig_discrete/random_mix_1024", |b| {
        b.iter(|| {
            i = (i + 1) & 1023;
            let r = &mut rucks[i];
            r.otg.calculate(black_box(&r.input), &mut r.traj).unwrap()
        })
    });
    // A full azimuth slew at 1 kHz costs what a 1-degree step at 10 Hz does.
    let slew = gen(&Case {
        name: "",
        dt: 0.001,
        tf: 0.,
        m: Move::new(0., 360., 0.67, 0.2),
    });
    g.bench_function("jm_rust/slew_360deg_dt0.001", |b| {
        b.iter(|| black_box(&slew).fastest_time().unwrap())
    });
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
    let slew = Generator::new(Profile::TylerB, 0.001).axis(Move::new(0., 360., 0.67, 0.2));
    c.bench_function("slew_360deg_dt0.001_with_table", |b| {
        b.iter(|| black_box(&slew).fastest().unwrap())
    });
    let pc = Generator::new(Profile::TylerA, 0.02).axis(step().posicast(1.0, 0.0));
    c.bench_function("posicast_step_fastest_with_table", |b| {
        b.iter(|| black_box(&pc).fastest().unwrap())
    });
}

/// 1024 times over the demo's motion and a little either side, fixed seed.
fn random_times() -> Vec<f64> {
    let mut r = common::Rng::new(0x5EED);
    (0..1024).map(|_| r.range(-0.5, 10.4)).collect()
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

/// The Rust loop that the Python package's vectorised `Trajectory.eval`
/// runs (python/bench_eval.py times the Python call on the same 10^6
/// times): the demo's two axes, p, v, a into preallocated columns.
fn eval_1e6(c: &mut Criterion) {
    let t = demo().fastest().unwrap();
    let n = 1_000_000;
    let times: Vec<f64> = (0..n)
        .map(|i| -0.5 + 10.9 * i as f64 / (n - 1) as f64)
        .collect();
    let tables: Vec<_> = (0..2).map(|i| t.table(i).unwrap()).collect();
    let mut out = vec![0.; 3 * 2 * n];
    let mut g = c.benchmark_group("eval_1e6_times");
    g.sample_size(20);
    g.bench_function("rust_loop_2axes", |b| {
        b.iter(|| {
            for (j, &s) in black_box(&times).iter().enumerate() {
                for (i, tab) in tables.iter().enumerate() {
                    let e = tab.eval(s);
                    let k = 2 * j + i;
                    out[k] = e.p;
                    out[2 * n + k] = e.v;
                    out[4 * n + k] = e.a;
                }
            }
            black_box(&out);
        })
    });
    // The same with three fresh columns a call, as a function returning
    // new arrays (the Python call) must allocate.
    g.bench_function("rust_loop_2axes_fresh_columns", |b| {
        b.iter(|| {
            let (mut p, mut v, mut a) = (
                Vec::with_capacity(2 * n),
                Vec::with_capacity(2 * n),
                Vec::with_capacity(2 * n),
            );
            for &s in black_box(&times).iter() {
                for tab in &tables {
                    let e = tab.eval(s);
                    p.push(e.p);
                    v.push(e.v);
                    a.push(e.a);
                }
            }
            black_box((p, v, a))
        })
    });
    g.finish();
}

fn print(c: &mut Criterion) {
    let t = demo().fastest().unwrap();
    let mut buf = Vec::with_capacity(1 << 16);
    c.bench_function("print_demo", |b| {
        b.iter(|| {
            buf.clear();
            t.print(&mut buf, "jmDemoProgram output", jm::print::Rows::Every(50))
                .unwrap();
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
    let d = jm::demo::inputs();
    let col = |f: fn(&Move) -> f64| [f(&d[0]), f(&d[1])];
    let (mut p0, mut v0, mut pf, mut vf, mut af) = (
        col(|m| m.p0),
        col(|m| m.v0),
        col(|m| m.pf),
        col(|m| m.vf),
        col(|m| m.af),
    );
    let (mut v_max, mut a_max) = (col(|m| m.v_max), col(|m| m.a_max));
    let mut calc = |ps: &mut *mut jmPS, t: &mut f64| unsafe {
        jmCalcTrajectory(
            ModeArg(0),
            FunctArg(1),
            jm::demo::DT,
            2,
            p0.as_mut_ptr(),
            v0.as_mut_ptr(),
            pf.as_mut_ptr(),
            vf.as_mut_ptr(),
            af.as_mut_ptr(),
            jm::demo::TF,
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

criterion_group!(
    benches,
    fastest_time,
    tables,
    eval,
    eval_1e6,
    print,
    c_layer
);
criterion_main!(benches);
