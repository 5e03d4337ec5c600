//! Criterion benches for planning from a state: the online planner
//! ([`Online::update`]) per control cycle, re-planning every cycle (the
//! target changes every cycle) and following (the target fixed), for 1 and
//! 3 axes, against rsruckig's online `update` for the same axes and limits
//! in the same run; and [`Generator::plan`] against
//! [`Generator::fastest`] (which fills the table) for a 1° step and a 360°
//! slew at 1 kHz.
//!
//! `cargo bench --bench online`. rsruckig runs with jerk unlimited (second
//! order, as TylerA's constant acceleration) and Discrete durations at the
//! same `dt`, as in `benches/core.rs`, and in the re-planning cases also
//! with a jerk limit (`rsruckig_jerk`, third order: continuous acceleration,
//! as TylerB's), each axis's the peak jerk of TylerB's plan to the case's
//! first target; jm runs TylerA and TylerB (whose plans start at the
//! state's acceleration, with a lead-in where it is not 0). Both are fed
//! their own previous output as the next state.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use jm::plan::{Limits, Online, State};
use jm::{Generator, Move, Profile};
use rsruckig::prelude::*;

#[path = "../tests/common/mod.rs"]
mod common;

/// The control period of every online case (1 kHz).
const DT: f64 = 0.001;

/// Three axes' limits (the first is the memo's 1° step's).
const LIMITS: [Limits; 3] = [
    Limits {
        v_max: 0.67,
        a_max: 0.2,
    },
    Limits {
        v_max: 0.33,
        a_max: 0.2,
    },
    Limits {
        v_max: 1.0,
        a_max: 0.5,
    },
];

/// One online case: the start and 1,024 targets, cycled one a cycle.
struct Case {
    name: &'static str,
    start: Vec<State>,
    targets: Vec<Vec<State>>,
}

/// Named cases of `n` axes: a 1° step and a 360° slew whose target
/// jitters by up to 1e-3 every cycle (a noisy set-point), from rest.
fn named(n: usize) -> Vec<Case> {
    let mut r = common::Rng::new(0x0b_e001);
    [("step_1deg_jitter", 1.0), ("slew_360deg_jitter", 360.0)]
        .into_iter()
        .map(|(name, pf)| Case {
            name,
            start: vec![State::at_rest(0.); n],
            targets: (0..1024)
                .map(|_| {
                    (0..n)
                        .map(|_| State::at_rest(pf + r.range(-1e-3, 1e-3)))
                        .collect()
                })
                .collect(),
        })
        .collect()
}

/// 1,024 seeded targets of `n` axes anywhere within ±10, at rest or
/// moving at up to 0.3 v_max, so that every cycle plans from wherever the
/// last plan has taken the state (moving, accelerating).
fn random(n: usize) -> Case {
    let mut r = common::Rng::new(0x0b_e002);
    Case {
        name: "random_1024",
        start: vec![State::at_rest(0.); n],
        targets: (0..1024)
            .map(|_| {
                LIMITS[..n]
                    .iter()
                    .map(|l| State {
                        p: r.range(-10., 10.),
                        v: if r.chance(0.5) {
                            0.
                        } else {
                            r.range(-0.3, 0.3) * l.v_max
                        },
                        a: 0.,
                    })
                    .collect()
            })
            .collect(),
    }
}

/// rsruckig's online generator for `N` axes with the cases' limits.
struct Ruck<const N: usize> {
    otg: Ruckig<N, ThrowErrorHandler>,
    input: InputParameter<N>,
    output: OutputParameter<N>,
}

impl<const N: usize> Ruck<N> {
    /// From `start`, jerk unlimited, or limited to `jerk[i]` on axis `i`.
    fn new(start: &[State], jerk: Option<&[f64]>) -> Ruck<N> {
        let mut input = InputParameter::new(None);
        for i in 0..N {
            input.current_position[i] = start[i].p;
            input.current_velocity[i] = start[i].v;
            input.current_acceleration[i] = start[i].a;
            input.max_velocity[i] = LIMITS[i].v_max;
            input.max_acceleration[i] = LIMITS[i].a_max;
            if let Some(j) = jerk {
                input.max_jerk[i] = j[i];
            }
        }
        input.duration_discretization = DurationDiscretization::Discrete;
        Ruck {
            otg: Ruckig::new(None, DT),
            input,
            output: OutputParameter::new(None),
        }
    }

    /// One cycle towards `target`, the output fed back as the next state:
    /// whether it calculated a new trajectory, and whether it finished.
    #[inline]
    fn cycle(&mut self, target: &[State]) -> (bool, bool) {
        for (i, t) in target.iter().enumerate().take(N) {
            self.input.target_position[i] = t.p;
            self.input.target_velocity[i] = t.v;
        }
        let r = self.otg.update(&self.input, &mut self.output).unwrap();
        self.output.pass_to_input(&mut self.input);
        (self.output.new_calculation, r == RuckigResult::Finished)
    }
}

/// jm's planner for `n` axes, fed its own output.
struct Jm {
    online: Online,
    state: Vec<State>,
}

impl Jm {
    fn new(profile: Profile, start: &[State]) -> Jm {
        Jm {
            online: Online::new(profile, DT, &LIMITS[..start.len()]).unwrap(),
            state: start.to_vec(),
        }
    }

    #[inline]
    fn cycle(&mut self, target: &[State]) {
        let out = self.online.update(&self.state, target).unwrap();
        self.state.copy_from_slice(out);
    }
}

/// The same planner through the C ABI (`jmOnlineUpdate`), fed its own
/// output: what a C control loop pays per cycle.
struct JmC {
    online: *mut jm::ffi::online::jmOnline,
    p: Vec<f64>,
    v: Vec<f64>,
    a: Vec<f64>,
    pf: Vec<f64>,
    vf: Vec<f64>,
    af: Vec<f64>,
}

impl JmC {
    fn new(profile: Profile, start: &[State]) -> JmC {
        let n = start.len();
        let mut vm: Vec<f64> = LIMITS[..n].iter().map(|l| l.v_max).collect();
        let mut am: Vec<f64> = LIMITS[..n].iter().map(|l| l.a_max).collect();
        let mut online = std::ptr::null_mut();
        // SAFETY: the pointers are to live vectors of n doubles each.
        let s = unsafe {
            jm::ffi::online::jmOnlineNew(
                &mut online,
                jm::ffi::FunctArg(profile as i32),
                DT,
                n as i32,
                vm.as_mut_ptr(),
                am.as_mut_ptr(),
            )
        };
        assert_eq!(s.0, 0);
        JmC {
            online,
            p: start.iter().map(|s| s.p).collect(),
            v: start.iter().map(|s| s.v).collect(),
            a: start.iter().map(|s| s.a).collect(),
            pf: vec![0.; n],
            vf: vec![0.; n],
            af: vec![0.; n],
        }
    }

    #[inline]
    fn cycle(&mut self, target: &[State]) {
        for (i, t) in target.iter().enumerate() {
            (self.pf[i], self.vf[i], self.af[i]) = (t.p, t.v, t.a);
        }
        let (p, v, a) = (
            self.p.as_mut_ptr(),
            self.v.as_mut_ptr(),
            self.a.as_mut_ptr(),
        );
        // SAFETY: every array holds the planner's n doubles, and the
        // outputs may be the inputs.
        let s = unsafe {
            jm::ffi::online::jmOnlineUpdate(
                self.online,
                p,
                v,
                a,
                self.pf.as_mut_ptr(),
                self.vf.as_mut_ptr(),
                self.af.as_mut_ptr(),
                p,
                v,
                a,
            )
        };
        assert_eq!(s.0, 0);
    }
}

impl Drop for JmC {
    fn drop(&mut self) {
        // SAFETY: the planner jmOnlineNew made, freed once.
        unsafe { jm::ffi::online::jmOnlineFree(&mut self.online) };
    }
}

fn replan_group<const N: usize>(c: &mut Criterion) {
    let mut g = c.benchmark_group(format!("online_replan_{N}axes"));
    let mut cases = named(N);
    cases.push(random(N));
    for case in &cases {
        for profile in [Profile::TylerA, Profile::TylerB] {
            let mut jm = Jm::new(profile, &case.start);
            // Every cycle is a new plan.
            for k in 0..2048 {
                jm.cycle(&case.targets[k & 1023]);
            }
            assert_eq!(jm.online.replans(), 2048, "{}", case.name);
            let mut k = 0;
            g.bench_function(format!("jm_{profile}/{}", case.name), |b| {
                b.iter(|| {
                    k = (k + 1) & 1023;
                    jm.cycle(black_box(&case.targets[k]));
                })
            });
        }
        for profile in [Profile::TylerA, Profile::TylerB] {
            let mut jm = JmC::new(profile, &case.start);
            for k in 0..2048 {
                jm.cycle(&case.targets[k & 1023]);
            }
            let mut k = 0;
            g.bench_function(format!("jm_c_{profile}/{}", case.name), |b| {
                b.iter(|| {
                    k = (k + 1) & 1023;
                    jm.cycle(black_box(&case.targets[k]));
                })
            });
        }
        // rsruckig jerk unlimited, and (beside the smooth TylerB) limited
        // to the peak jerk of TylerB's plan from the start to the first
        // target, axis by axis: a motion of continuous acceleration too.
        let jerk = tyler_b_jerk(&case.start, &case.targets[0]);
        for (peer, jerk) in [("rsruckig", None), ("rsruckig_jerk", Some(&jerk[..]))] {
            let mut r = Ruck::<N>::new(&case.start, jerk);
            for k in 0..2048 {
                assert!(r.cycle(&case.targets[k & 1023]).0, "{}", case.name);
            }
            let mut k = 0;
            g.bench_function(format!("{peer}/{}", case.name), |b| {
                b.iter(|| {
                    k = (k + 1) & 1023;
                    r.cycle(black_box(&case.targets[k]));
                })
            });
        }
    }
    g.finish();
}

/// The peak jerk of each axis of TylerB's fastest plan from `start` to
/// `target` (as the online planner plans it: the target one step on).
fn tyler_b_jerk(start: &[State], target: &[State]) -> Vec<f64> {
    let moves: Vec<Move> = start
        .iter()
        .zip(target)
        .zip(&LIMITS)
        .map(|((s, t), l)| Move::new(s.p, t.p + t.v * DT, l.v_max, l.a_max).velocities(s.v, t.v))
        .collect();
    let plan = Generator::new(Profile::TylerB, DT)
        .target_time(DT)
        .axes(moves)
        .plan()
        .unwrap();
    (0..start.len())
        .map(|i| plan.peak_jerk(i).unwrap())
        .collect()
}

/// Following a fixed target: a long slew (540 s at 1 kHz, 3 axes to 360,
/// 100 and 250), turned back to the other end when it arrives.
fn follow_group<const N: usize>(c: &mut Criterion) {
    let mut g = c.benchmark_group(format!("online_follow_{N}axes"));
    let ends: [Vec<State>; 2] = [
        vec![State::at_rest(0.); N],
        [360., 100., 250.][..N]
            .iter()
            .map(|&p| State::at_rest(p))
            .collect(),
    ];
    for profile in [Profile::TylerA, Profile::TylerB] {
        let mut jm = Jm::new(profile, &ends[0]);
        let mut side = 1;
        jm.cycle(&ends[side]);
        let plans = jm.online.replans();
        for _ in 0..10_000 {
            jm.cycle(&ends[side]);
        }
        assert_eq!(jm.online.replans(), plans, "following, not planning");
        g.bench_function(format!("jm_{profile}/slew"), |b| {
            b.iter(|| {
                if jm.online.time() >= jm.online.duration() {
                    side ^= 1;
                }
                jm.cycle(black_box(&ends[side]));
            })
        });
    }
    let mut r = Ruck::<N>::new(&ends[0], None);
    let mut side = 1;
    r.cycle(&ends[side]);
    for _ in 0..10_000 {
        assert!(!r.cycle(&ends[side]).0, "following, not planning");
    }
    g.bench_function("rsruckig/slew", |b| {
        b.iter(|| {
            if r.cycle(black_box(&ends[side])).1 {
                side ^= 1;
            }
        })
    });
    g.finish();
}

fn online(c: &mut Criterion) {
    replan_group::<1>(c);
    replan_group::<3>(c);
    follow_group::<1>(c);
    follow_group::<3>(c);
}

/// `Generator::plan` (no table) against `Generator::fastest` (its table
/// filled), TylerB at dt = 1 ms: the 1° step (6.4 s, 6,400 rows) and a
/// 360° slew (540.7 s, 540,660 rows). The plan's cost should not grow
/// with `T/dt`.
fn plans(c: &mut Criterion) {
    let mut g = c.benchmark_group("plan_vs_table_dt0.001");
    for (name, pf) in [("step_1deg", 1.0), ("slew_360deg", 360.0)] {
        let gen = Generator::new(Profile::TylerB, 0.001).axis(Move::new(0., pf, 0.67, 0.2));
        assert_eq!(gen.plan().unwrap().duration(), gen.fastest_time().unwrap());
        g.bench_function(format!("plan/{name}"), |b| {
            b.iter(|| black_box(&gen).plan().unwrap())
        });
        g.bench_function(format!("fastest/{name}"), |b| {
            b.iter(|| black_box(&gen).fastest().unwrap())
        });
    }
    g.finish();
}

criterion_group!(benches, online, plans);
criterion_main!(benches);
