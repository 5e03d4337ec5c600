//! Criterion benches of the limited generator's fastest time: a jerk limit
//! (and position limits) against rsruckig's `calculate` under the same
//! velocity, acceleration and jerk bounds, Discrete durations at the same
//! `dt`, in one run.
//!
//! `cargo bench --features capi --bench limits`. The mix: the memo's
//! 1-degree step and a 10-degree cruise with the jerk binding, and 1,024
//! seeded moves (rest to rest and between velocities, 0.01 to 100 units,
//! dt from 0.001 to 0.1, the jerk limit from a tenth to ten times the
//! memo's own), so that no branch predictor learns one.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use jm::{Generator, Move, Profile};
use rsruckig::prelude::*;

#[path = "../tests/common/rng.rs"]
mod rng;

/// One single-axis problem: the move (with its jerk limit) and dt.
#[derive(Clone)]
struct Case {
    name: &'static str,
    dt: f64,
    m: Move,
}

fn named_cases() -> Vec<Case> {
    vec![
        Case {
            name: "step_1deg_j0.05_dt0.001",
            dt: 0.001,
            m: Move::new(0.0, 1.0, 0.67, 0.2).jerk_limit(0.05),
        },
        Case {
            name: "cruise_10deg_j0.1_dt0.01",
            dt: 0.01,
            m: Move::new(0.0, 10.0, 0.67, 0.2).jerk_limit(0.1),
        },
        Case {
            name: "moving_ends_j0.1_dt0.01",
            dt: 0.01,
            m: Move::new(0.0, 2.0, 0.67, 0.2)
                .velocities(0.2, -0.1)
                .jerk_limit(0.1),
        },
    ]
}

fn random_cases() -> Vec<Case> {
    let mut r = rng::Rng::new(0x6a65_726b);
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
            let j = a_max * a_max / v_max * 10f64.powf(r.range(-1., 1.));
            Case {
                name: "random",
                dt: [0.1, 0.02, 0.01, 0.001][r.below(4)],
                m: Move::new(0., d, v_max, a_max)
                    .velocities(v0, vf)
                    .jerk_limit(j),
            }
        })
        .collect()
}

struct Ruck {
    otg: Ruckig<1, ThrowErrorHandler>,
    input: InputParameter<1>,
    traj: Trajectory<1>,
}

/// rsruckig with the same bounds: v_max, and TylerB's peak acceleration
/// `a_max`, and `j_max`.
fn ruckig(c: &Case) -> Ruck {
    let m = &c.m;
    let otg = Ruckig::<1, ThrowErrorHandler>::new(None, c.dt);
    let mut input = InputParameter::new(None);
    input.current_position = daov_stack![m.p0];
    input.current_velocity = daov_stack![m.v0];
    input.target_position = daov_stack![m.pf];
    input.target_velocity = daov_stack![m.vf];
    input.max_velocity = daov_stack![m.v_max];
    input.max_acceleration = daov_stack![m.a_max];
    input.max_jerk = daov_stack![m.j_max.unwrap()];
    input.duration_discretization = DurationDiscretization::Discrete;
    Ruck {
        otg,
        input,
        traj: Trajectory::new(None),
    }
}

fn gen(c: &Case) -> Generator {
    Generator::new(Profile::TylerB, c.dt).axis(c.m.clone())
}

fn fastest_time(c: &mut Criterion) {
    let mut g = c.benchmark_group("jerk_limited_fastest_time_1axis");
    let random = random_cases();
    for case in &named_cases() {
        let jm = gen(case);
        jm.fastest_time().unwrap();
        g.bench_function(format!("jm_rust/{}", case.name), |b| {
            b.iter(|| black_box(&jm).fastest_time().unwrap())
        });
        let mut r = ruckig(case);
        r.otg.calculate(&r.input, &mut r.traj).unwrap();
        g.bench_function(format!("rsruckig_discrete/{}", case.name), |b| {
            b.iter(|| r.otg.calculate(black_box(&r.input), &mut r.traj).unwrap())
        });
    }
    let gens: Vec<Generator> = random.iter().map(gen).collect();
    let mut rucks: Vec<Ruck> = random.iter().map(ruckig).collect();
    for (j, r) in gens.iter().zip(rucks.iter_mut()) {
        j.fastest_time().unwrap();
        r.otg.calculate(&r.input, &mut r.traj).unwrap();
    }
    let mut i = 0;
    g.bench_function("jm_rust/random_mix_1024", |b| {
        b.iter(|| {
            i = (i + 1) & 1023;
            black_box(&gens[i]).fastest_time().unwrap()
        })
    });
    g.bench_function("rsruckig_discrete/random_mix_1024", |b| {
        b.iter(|| {
            i = (i + 1) & 1023;
            let r = &mut rucks[i];
            r.otg.calculate(black_box(&r.input), &mut r.traj).unwrap()
        })
    });
    g.finish();
}

/// Position limits around the move, some of them binding: a start
/// velocity toward a limit the fastest motion would pass, and random
/// moves whose limits lie from 2% to 50% of the move beyond its ends.
fn position_cases() -> Vec<Case> {
    let mut cases = vec![
        Case {
            name: "overshoot_v0.6_pmax2_dt0.01",
            dt: 0.01,
            m: Move::new(0.0, 1.0, 0.67, 0.2)
                .velocities(0.6, 0.0)
                .jerk_limit(1.0)
                .position_limits(-1.0, 2.0),
        },
        Case {
            name: "step_within_pm1_dt0.001",
            dt: 0.001,
            m: Move::new(0.0, 1.0, 0.67, 0.2)
                .jerk_limit(0.05)
                .position_limits(-1.0, 2.0),
        },
    ];
    let mut r = rng::Rng::new(0x706f_7369);
    for _ in 0..1024 {
        let v_max = r.range(0.1, 1.0);
        let a_max = r.range(0.05, 0.5);
        let d = 10f64.powf(r.range(-1., 1.5)) * if r.chance(0.5) { 1. } else { -1. };
        let v0 = r.range(-0.5, 0.5) * v_max;
        let j = a_max * a_max / v_max * 10f64.powf(r.range(-1., 1.));
        let (lo, hi) = (d.min(0.), d.max(0.));
        let slack = d.abs() * r.range(0.02, 0.5);
        cases.push(Case {
            name: "random",
            dt: [0.02, 0.01, 0.001][r.below(3)],
            m: Move::new(0., d, v_max, a_max)
                .velocities(v0, 0.)
                .jerk_limit(j)
                .position_limits(lo - slack, hi + slack),
        });
    }
    cases
}

fn ruckig_limited(c: &Case) -> Ruck {
    let mut r = ruckig(c);
    let (lo, hi) = c.m.p_limits.unwrap();
    r.input.min_position = Some(daov_stack![lo]);
    r.input.max_position = Some(daov_stack![hi]);
    r
}

fn position_limited(c: &mut Criterion) {
    let mut g = c.benchmark_group("position_limited_fastest_time_1axis");
    let all = position_cases();
    // Both succeed on the same requests: the random mix keeps those.
    let kept: Vec<&Case> = all
        .iter()
        .filter(|c| {
            let mut r = ruckig_limited(c);
            gen(c).fastest_time().is_ok() && r.otg.calculate(&r.input, &mut r.traj).is_ok()
        })
        .collect();
    for case in kept.iter().filter(|c| c.name != "random") {
        let jm = gen(case);
        g.bench_function(format!("jm_rust/{}", case.name), |b| {
            b.iter(|| black_box(&jm).fastest_time().unwrap())
        });
        let mut r = ruckig_limited(case);
        g.bench_function(format!("rsruckig_discrete/{}", case.name), |b| {
            b.iter(|| r.otg.calculate(black_box(&r.input), &mut r.traj).unwrap())
        });
    }
    let random: Vec<&&Case> = kept.iter().filter(|c| c.name == "random").collect();
    let n = random.len().next_power_of_two() / 2;
    let gens: Vec<Generator> = random[..n].iter().map(|c| gen(c)).collect();
    let mut rucks: Vec<Ruck> = random[..n].iter().map(|c| ruckig_limited(c)).collect();
    let mask = n - 1;
    let mut i = 0;
    g.bench_function(format!("jm_rust/random_mix_{n}"), |b| {
        b.iter(|| {
            i = (i + 1) & mask;
            black_box(&gens[i]).fastest_time().unwrap()
        })
    });
    g.bench_function(format!("rsruckig_discrete/random_mix_{n}"), |b| {
        b.iter(|| {
            i = (i + 1) & mask;
            let r = &mut rucks[i];
            r.otg.calculate(black_box(&r.input), &mut r.traj).unwrap()
        })
    });
    g.finish();
}

criterion_group!(benches, fastest_time, position_limited);
criterion_main!(benches);
