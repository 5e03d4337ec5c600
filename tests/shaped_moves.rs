//! Any shaper applied to a jm move: the shaped trajectory starts
//! at p0 and ends on the target, keeps the limits, takes the fastest whole
//! multiple of dt, and the simulator finds the mode cancelled.

use jm::shaper::{Design, Mode, Shaper};
use jm::sim::{Plant, Residuals};
use jm::{Generator, Move, Profile, Trajectory};

fn step() -> Move {
    Move::new(0.0, 1.0, 0.67, 0.2)
}

fn shaped(p: Profile, dt: f64, m: Move, s: &Shaper) -> Trajectory {
    Generator::new(p, dt)
        .axis(m.shaped(s.clone()))
        .fastest()
        .unwrap()
}

/// Start, end, limits and the fastest multiple of dt, for every design and
/// profile but TylerC, fixed and moving targets. (A shaper with a negative
/// impulse gives the inner move 1/gain of the limits: a move whose end
/// velocities pass those is refused.)
#[test]
fn shaped_moves_start_end_and_keep_the_limits() {
    let mode = Mode {
        period: 1.0,
        zeta: 0.0,
    };
    let moves = [
        step(),
        Move::new(0.5, -2.0, 0.67, 0.2).velocities(0.1, 0.0),
        Move::new(0.0, 3.0, 0.5, 0.3).velocities(0.0, 0.2),
    ];
    for d in Design::ALL {
        let s = Shaper::design(d, mode).unwrap();
        for p in [
            Profile::TylerA,
            Profile::TylerB,
            Profile::SvH3,
            Profile::SvH4,
        ] {
            for (k, m) in moves.iter().enumerate() {
                for dt in [0.01, 0.001] {
                    let ctx = format!("{d:?} {p:?} move {k} dt {dt}");
                    if m.v0.abs().max(m.vf.abs()) > m.v_max / s.gain() {
                        let g = Generator::new(p, dt).axis(m.clone().shaped(s.clone()));
                        let e = g.fastest_time().unwrap_err();
                        assert_eq!(e.kind(), jm::ErrorKind::SearchLimit, "{ctx}");
                        assert_eq!(e.code(g.entry()), jm::Code::PKbigFailure, "{ctx}");
                        continue;
                    }
                    let t = shaped(p, dt, m.clone(), &s);
                    let a = &t.axes()[0];
                    assert!((a.positions()[0] - m.p0).abs() <= 1e-12, "{ctx}: start");
                    let end = t.eval_axis(0, t.duration()).unwrap();
                    assert!((end.p - m.pf).abs() <= 1e-9, "{ctx}: end {}", end.p);
                    assert!((end.v - m.vf).abs() <= 1e-9, "{ctx}: end v {}", end.v);
                    let v_lim = m.v_max + m.a_max * dt / 3.;
                    assert!(a.velocities().iter().all(|v| v.abs() <= v_lim), "{ctx}: v");
                    let a_lim = m.a_max * (1. + 1e-6);
                    assert!(
                        a.accelerations().iter().all(|x| x.abs() <= a_lim),
                        "{ctx}: a"
                    );
                    // The fastest whole multiple of dt: one step less is refused.
                    let n = (t.duration() / dt).round();
                    assert!((t.duration() - n * dt).abs() <= 1e-9 * t.duration());
                    let shorter = Generator::new(p, dt)
                        .axis(m.clone().shaped(s.clone()))
                        .with_duration((n - 1.) * dt);
                    assert!(
                        shorter.is_err(),
                        "{ctx}: {} s is feasible too",
                        (n - 1.) * dt
                    );
                }
            }
        }
    }
}

/// A moving target (tf != 0): the shaped command meets it at T.
#[test]
fn shaped_moves_meet_a_moving_target() {
    let mode = Mode {
        period: 1.0,
        zeta: 0.05,
    };
    let [m0, _] = jm::demo::inputs();
    for d in [Design::Zv, Design::Zvd, Design::Ei { vtol: 0.05 }] {
        let s = Shaper::design(d, mode).unwrap();
        let t = Generator::new(Profile::TylerB, 0.02)
            .target_time(jm::demo::TF)
            .axis(m0.clone().shaped(s))
            .fastest()
            .unwrap();
        let (pf, vf) = jm::solve::target(m0.pf, m0.vf, m0.af, jm::demo::TF, t.duration());
        let end = t.eval_axis(0, t.duration()).unwrap();
        assert!(
            (end.p - pf).abs() <= 1e-9 && (end.v - vf).abs() <= 1e-9,
            "{d:?}"
        );
    }
}

/// The simulator: every zero-vibration design leaves at most 1e-9 of
/// ringing at its design mode, damped and undamped, where its impulse
/// spacing is a whole number of steps (as for the memo's Posicast, the
/// shifted copies' table segments then line up); the unshaped move rings
/// millions of times more.
#[test]
fn zero_vibration_shapers_cancel_their_mode_in_the_simulator() {
    let dt = 0.001;
    for zeta in [0.0, 0.1] {
        // The undamped period whose damped period is exactly 1 s.
        let period = (1f64 - zeta * zeta).sqrt();
        let mode = Mode { period, zeta };
        let plant = Plant::from_period(period, zeta).unwrap();
        for d in [
            Design::Zv,
            Design::Zvd,
            Design::Zvdd,
            Design::Mzv,
            Design::PosicastQuarter,
            Design::PosicastDouble,
        ] {
            let s = Shaper::design(d, mode).unwrap();
            for p in [Profile::TylerA, Profile::TylerB, Profile::SvH3] {
                let t = shaped(p, dt, step(), &s);
                let r = Residuals::of(&t, 0, plant, 5.0).unwrap();
                assert!(r.ringing <= 1e-9, "{d:?} {p:?} zeta {zeta}: {}", r.ringing);
            }
        }
        let plain = Generator::new(Profile::TylerA, dt)
            .axis(step())
            .fastest()
            .unwrap();
        let r = Residuals::of(&plain, 0, plant, 5.0).unwrap();
        assert!(r.ringing > 1e-3, "{}", r.ringing);
    }
}

/// Two modes cancelled together by one convolved shaper.
#[test]
fn a_convolved_shaper_cancels_two_modes_in_the_simulator() {
    let (m1, m2) = (
        Mode {
            period: 1.0,
            zeta: 0.0,
        },
        Mode {
            period: 0.4,
            zeta: 0.0,
        },
    );
    let s = Shaper::design(Design::Zv, m1)
        .unwrap()
        .convolve(&Shaper::design(Design::Zvd, m2).unwrap());
    let t = shaped(Profile::TylerA, 0.001, step(), &s);
    for m in [m1, m2] {
        let plant = Plant::from_period(m.period, 0.).unwrap();
        let r = Residuals::of(&t, 0, plant, 5.0).unwrap();
        assert!(r.ringing <= 1e-9, "{m:?}: {}", r.ringing);
    }
}

/// Each shaper's time cost over the plain fastest move (1° step, TylerA,
/// dt 1 ms, P = 1 s): at most the shaper's duration plus two steps of
/// rounding, and at least a step less than it.
#[test]
fn each_shaper_costs_about_its_duration() {
    let mode = Mode {
        period: 1.0,
        zeta: 0.0,
    };
    let dt = 0.001;
    let plain = Generator::new(Profile::TylerA, dt)
        .axis(step())
        .fastest_time()
        .unwrap();
    for d in Design::ALL {
        let s = Shaper::design(d, mode).unwrap();
        let t = shaped(Profile::TylerA, dt, step(), &s).duration();
        if s.gain() > 1. {
            // Quarter-cycle Posicast: the inner move gets 1/gain of the
            // limits, so it is the plain move at those, plus the shaper.
            let m = step();
            let slow = Move::new(m.p0, m.pf, m.v_max / s.gain(), m.a_max / s.gain());
            let inner = Generator::new(Profile::TylerA, dt)
                .axis(slow)
                .fastest_time()
                .unwrap();
            assert!(
                (t - (inner + s.duration())).abs() <= 2. * dt,
                "{d:?}: {t} vs {inner}"
            );
            // docs/shapers.md: "a 1° step at 1 ms: 12.3 s against 4.473 s plain".
            assert!(
                (t - 12.3).abs() < 1e-9 && (plain - 4.473).abs() < 1e-9,
                "{t} {plain}"
            );
            continue;
        }
        let cost = t - plain;
        assert!(
            cost <= s.duration() + 2. * dt + 1e-9 && cost >= s.duration() - dt - 1e-9,
            "{d:?}: costs {cost} for a {} s shaper",
            s.duration()
        );
    }
}

/// The EI family in the simulator: the shaped move's ringing over the
/// ringing of its own inner move (the plain move of the same `Tq`) is the
/// shaper's vibration: `vtol` at the design mode for EI and 3-hump EI
/// (to 1e-6 of it), none for 2-hump EI (1e-9), and at most `vtol` at
/// periods across its band.
#[test]
fn insensitive_shapers_in_the_simulator() {
    let dt = 0.001;
    let mode = Mode {
        period: 1.0,
        zeta: 0.0,
    };
    for d in [
        Design::Ei { vtol: 0.05 },
        Design::TwoHumpEi { vtol: 0.05 },
        Design::ThreeHumpEi { vtol: 0.05 },
    ] {
        let s = Shaper::design(d, mode).unwrap();
        let t = shaped(Profile::TylerA, dt, step(), &s);
        // The inner move lasts T - (the shaper's duration), a whole number
        // of steps here (the designs last 1, 1.5 and 2 s).
        let inner = Generator::new(Profile::TylerA, dt)
            .axis(step())
            .with_duration(t.duration() - s.duration())
            .unwrap();
        let (lo, hi) = s.band(mode, 0.05).unwrap();
        for ratio in [1.0, lo + 0.01, 0.5 * (lo + 1.), 0.5 * (1. + hi), hi - 0.01] {
            let plant = Plant::from_period(1.0 / ratio, 0.).unwrap();
            let shaped_ring = Residuals::of(&t, 0, plant, 5.0).unwrap().ringing;
            let inner_ring = Residuals::of(&inner, 0, plant, 5.0).unwrap().ringing;
            let v = shaped_ring / inner_ring;
            let expect = s.residual(Mode {
                period: 1.0 / ratio,
                zeta: 0.,
            });
            assert!(
                (v - expect).abs() <= 1e-6 * expect.max(1e-3),
                "{d:?} at {ratio}: {v} vs {expect}"
            );
            assert!(v <= 0.05 + 1e-6, "{d:?} at {ratio}: {v}");
            if ratio == 1.0 {
                assert!(
                    (shaped_ring / inner_ring - d.residual_at_mode()).abs() <= 1e-6 * 0.05 + 1e-9
                );
            }
        }
    }
}
