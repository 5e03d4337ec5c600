//! The accelerated TylerA (the memo's "obviously we need"):
//! TylerA in TylerC's accelerated frame, for a final acceleration with a
//! fixed target time. It ends on the target, accelerating with it, keeps
//! the real velocity and acceleration within their limits, and, unless the
//! real velocity binds, is faster than TylerC (its mean acceleration is
//! a_max - |af|, TylerC's half that).

mod common;
use jm::search::SearchRule;
use jm::{Code, Entry, ErrorKind, Generator, Move, Profile};

#[test]
fn accelerated_tyler_a_meets_an_accelerating_target() {
    let mut r = common::Rng::new(0x7ac0);
    let mut next = |lo: f64, hi: f64| r.range(lo, hi);
    let (mut checked, mut compared, mut slower) = (0, 0, 0);
    for _ in 0..300 {
        let (v_max, a_max) = (next(0.2, 1.0), next(0.1, 0.5));
        let m = Move::new(next(-5., 5.), next(-5., 5.), v_max, a_max)
            .velocities(next(-0.5, 0.5) * v_max, next(-0.5, 0.5) * v_max)
            .final_accel(next(-0.5, 0.5) * a_max);
        let dt = [0.1, 0.02, 0.01][checked % 3];
        let Ok(ac) = Generator::new(Profile::TylerAC, dt)
            .axis(m.clone())
            .fastest()
        else {
            continue;
        };
        let end = ac.eval_axis(0, ac.duration()).unwrap();
        assert!(
            (end.p - m.pf).abs() <= 1e-9 && (end.v - m.vf).abs() <= 1e-9,
            "{m:?}"
        );
        // After the end it follows the target, accelerating with it (the
        // constant profile's acceleration jumps there, as TylerA's does).
        let after = ac.eval_axis(0, ac.duration() + 0.5).unwrap();
        assert_eq!(after.a, m.af);
        let expect = m.pf + m.vf * 0.5 + m.af * 0.125;
        assert!((after.p - expect).abs() <= 1e-9, "{m:?}");
        let a = &ac.axes()[0];
        assert!(a
            .velocities()
            .iter()
            .all(|v| v.abs() <= v_max + a_max * dt / 3. + 1e-12));
        assert!(a
            .accelerations()
            .iter()
            .all(|x| x.abs() <= a_max * (1. + 1e-9)));
        // TylerC, with half TylerAC's mean acceleration, takes at least as
        // long: compared by their shortest feasible times (with a final
        // acceleration the feasible times can be windows, and the memo's
        // search may answer a later one for either).
        let shortest = |p| {
            Generator::new(p, dt)
                .axis(m.clone())
                .search_rule(SearchRule::Shortest)
                .fastest_time()
        };
        if let (Ok(a), Ok(c)) = (shortest(Profile::TylerAC), shortest(Profile::TylerC)) {
            compared += 1;
            if a > c + 1e-9 {
                slower += 1;
            }
            assert!(ac.duration() >= a - 1e-9, "{m:?}");
        }
        checked += 1;
    }
    // Many are infeasible for every T: with a fixed target time the
    // accelerated frame adds af*t to the velocity, so long moves pass v_max
    // (TylerC refuses them too: about half of these 300).
    assert!(checked > 100, "{checked}");
    // Where the real velocity binds, TylerAC's longer coast (its regions 1
    // and 3 are shorter) lets the frame's af t carry it past v_max sooner,
    // and TylerC can be feasible earlier; otherwise TylerAC is faster.
    eprintln!("{compared} compared, TylerAC slower in {slower}");
    assert!(
        compared > 50 && slower * 20 <= compared,
        "{slower} of {compared}"
    );
}

/// With af = 0 it is TylerA: the same T, and the same table to rounding
/// (region 3 is computed back from the target in the accelerated frame).
#[test]
fn without_a_final_acceleration_it_is_tyler_a() {
    let m = Move::new(0.0, 1.0, 0.67, 0.2).velocities(0.1, -0.05);
    let a = Generator::new(Profile::TylerA, 0.02)
        .axis(m.clone())
        .fastest()
        .unwrap();
    let ac = Generator::new(Profile::TylerAC, 0.02)
        .axis(m)
        .fastest()
        .unwrap();
    assert_eq!(a.duration(), ac.duration());
    let (x, y) = (a.axes()[0].positions(), ac.axes()[0].positions());
    assert!(
        x.iter().zip(y).all(|(p, q)| (p - q).abs() <= 1e-14),
        "{x:?} {y:?}"
    );
}

/// As TylerC: af must be below a_max; from C, funct 5 is still unknown.
#[test]
fn its_limits_are_tyler_cs() {
    let m = Move::new(0.0, 1.0, 0.67, 0.2).final_accel(0.2);
    let e = Generator::new(Profile::TylerAC, 0.1)
        .axis(m)
        .fastest_time()
        .unwrap_err();
    assert_eq!(
        (e.kind(), e.field(), e.axis()),
        (ErrorKind::AfTooBig, Some("af"), Some(0))
    );
    assert_eq!(e.code(Entry::Calc), Code::CAfBigError);
    let e = Profile::try_from(5).unwrap_err();
    assert_eq!(e.code(Entry::Calc), Code::CFunctEnumError);
    assert_eq!("TylerAC".parse::<Profile>(), Ok(Profile::TylerAC));
}
