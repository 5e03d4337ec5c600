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

use criterion::measurement::WallTime;
use criterion::{black_box, criterion_group, criterion_main, BenchmarkGroup, Criterion};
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

/// `jmLimitedTrajectory(jmFastestTime, jmTylerB, …)` for one axis, with
/// its jerk limit and (where it has them) position limits.
fn c_fastest_time(c: &Case) -> f64 {
    use jm::ffi::limited::{jmLimitedTrajectory, SyncArg};
    use jm::ffi::{FunctArg, ModeArg};
    let m = &c.m;
    let (mut p0, mut v0, mut pf, mut vf, mut af) = ([m.p0], [m.v0], [m.pf], [m.vf], [m.af]);
    let (mut vm, mut am, mut jm) = ([m.v_max], [m.a_max], [m.j_max.unwrap()]);
    let (lo, hi) = m.p_limits.unwrap_or((f64::NEG_INFINITY, f64::INFINITY));
    let (mut p_min, mut p_max, mut t) = ([lo], [hi], 0.0);
    let mut ps = std::ptr::null_mut();
    // SAFETY: every array holds one double, as nAxes = 1 needs; jmFastestTime
    // writes only the time.
    let s = unsafe {
        jmLimitedTrajectory(
            ModeArg(1),
            FunctArg(1),
            c.dt,
            1,
            p0.as_mut_ptr(),
            v0.as_mut_ptr(),
            std::ptr::null_mut(),
            pf.as_mut_ptr(),
            vf.as_mut_ptr(),
            af.as_mut_ptr(),
            0.,
            vm.as_mut_ptr(),
            am.as_mut_ptr(),
            jm.as_mut_ptr(),
            p_min.as_mut_ptr(),
            p_max.as_mut_ptr(),
            SyncArg(0),
            &mut t,
            &mut ps,
        )
    };
    assert_eq!(s.0, 0);
    t
}

fn gen(c: &Case) -> Generator {
    Generator::new(Profile::TylerB, c.dt).axis(c.m.clone())
}

/// One named case in Rust, through C (asserting they agree) and in
/// rsruckig (`r`, set up for it).
fn bench_named(g: &mut BenchmarkGroup<'_, WallTime>, case: &Case, mut r: Ruck) {
    let jm = gen(case);
    assert_eq!(c_fastest_time(case), jm.fastest_time().unwrap());
    g.bench_function(format!("jm_rust/{}", case.name), |b| {
        b.iter(|| black_box(&jm).fastest_time().unwrap())
    });
    g.bench_function(format!("jm_c/{}", case.name), |b| {
        b.iter(|| c_fastest_time(black_box(case)))
    });
    g.bench_function(format!("rsruckig_discrete/{}", case.name), |b| {
        b.iter(|| r.otg.calculate(black_box(&r.input), &mut r.traj).unwrap())
    });
}

/// A mix of cases (a power of two of them), cycled one an iteration so
/// that no branch predictor learns one: in Rust (`gens`), through C and in
/// rsruckig (`rucks`).
fn bench_mix(
    g: &mut BenchmarkGroup<'_, WallTime>,
    cases: &[&Case],
    gens: Vec<Generator>,
    mut rucks: Vec<Ruck>,
) {
    let n = cases.len();
    let mask = n - 1;
    let mut i = 0;
    g.bench_function(format!("jm_rust/random_mix_{n}"), |b| {
        b.iter(|| {
            i = (i + 1) & mask;
            black_box(&gens[i]).fastest_time().unwrap()
        })
    });
    g.bench_function(format!("jm_c/random_mix_{n}"), |b| {
        b.iter(|| {
            i = (i + 1) & mask;
            c_fastest_time(black_box(cases[i]))
        })
    });
    g.bench_function(format!("rsruckig_discrete/random_mix_{n}"), |b| {
        b.iter(|| {
            i = (i + 1) & mask;
            let r = &mut rucks[i];
            r.otg.calculate(black_box(&r.input), &mut r.traj).unwrap()
        })
    });
}

fn fastest_time(c: &mut Criterion) {
    let mut g = c.benchmark_group("jerk_limited_fastest_time_1axis");
    let random = random_cases();
    for case in &named_cases() {
        let mut r = ruckig(case);
        r.otg.calculate(&r.input, &mut r.traj).unwrap();
        bench_named(&mut g, case, r);
    }
    let gens: Vec<Generator> = random.iter().map(gen).collect();
    let mut rucks: Vec<Ruck> = random.iter().map(ruckig).collect();
    for (c, (j, r)) in random.iter().zip(gens.iter().zip(rucks.iter_mut())) {
        assert_eq!(c_fastest_time(c), j.fastest_time().unwrap());
        r.otg.calculate(&r.input, &mut r.traj).unwrap();
    }
    bench_mix(&mut g, &random.iter().collect::<Vec<_>>(), gens, rucks);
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
        bench_named(&mut g, case, ruckig_limited(case));
    }
    let random: Vec<&&Case> = kept.iter().filter(|c| c.name == "random").collect();
    let n = random.len().next_power_of_two() / 2;
    let gens: Vec<Generator> = random[..n].iter().map(|c| gen(c)).collect();
    let rucks: Vec<Ruck> = random[..n].iter().map(|c| ruckig_limited(c)).collect();
    let cases: Vec<&Case> = random[..n].iter().map(|c| **c).collect();
    bench_mix(&mut g, &cases, gens, rucks);
    // The same moves through C without their position limits: what the
    // jerk-limited fastest time from a moving start costs alone.
    let free: Vec<Case> = cases
        .iter()
        .map(|c| {
            let mut c = (*c).clone();
            c.m.p_limits = None;
            c
        })
        .collect();
    let (mask, mut i) = (n - 1, 0);
    g.bench_function(
        format!("jm_c_without_position_limits/random_mix_{n}"),
        |b| {
            b.iter(|| {
                i = (i + 1) & mask;
                c_fastest_time(black_box(&free[i]))
            })
        },
    );
    g.finish();
}

/// Shaped and Posicast axes under a jerk limit (no peer: rsruckig has no
/// shapers): the memo's 1-degree step with ZVD, with Posicast and with a
/// negative impulse (1, -0.2, 1) under `j_max` 0.05 at dt 0.01, and the
/// step with ZVD under 0.006 at dt 0.0005 (21 s: past the memo's search's
/// 30 trials), each searching for the inner move's limit.
fn shaped_jerk_limited(c: &mut Criterion) {
    use jm::shaper::{Design, Mode, Shaper};
    let mut g = c.benchmark_group("shaped_jerk_limited_fastest_time_1axis");
    let step = Move::new(0.0, 1.0, 0.67, 0.2);
    let zvd = |period| Shaper::design(Design::Zvd, Mode { period, zeta: 0.05 }).unwrap();
    let negative = Shaper::from_impulses(&[0.0, 0.3, 0.6], &[1.0, -0.2, 1.0]).unwrap();
    let cases = [
        (
            "zvd_step_j0.05_dt0.01",
            0.01,
            step.clone().shaped(zvd(0.8)).jerk_limit(0.05),
        ),
        (
            "posicast_step_j0.05_dt0.01",
            0.01,
            step.clone().posicast(0.8, 0.05).jerk_limit(0.05),
        ),
        (
            "negative_impulse_step_j0.05_dt0.01",
            0.01,
            step.clone().shaped(negative).jerk_limit(0.05),
        ),
        (
            "zvd_step_j0.006_dt0.0005",
            0.0005,
            step.clone().shaped(zvd(1.0)).jerk_limit(0.006),
        ),
    ];
    for (name, dt, m) in cases {
        let jm = Generator::new(Profile::TylerB, dt).axis(m);
        assert!(jm.fastest_time().is_ok());
        g.bench_function(format!("jm_rust/{name}"), |b| {
            b.iter(|| black_box(&jm).fastest_time().unwrap())
        });
    }
    g.finish();
}

criterion_group!(benches, fastest_time, position_limited, shaped_jerk_limited);
criterion_main!(benches);
