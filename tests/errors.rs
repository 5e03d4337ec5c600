//! Every error an input to the Rust API can cause, caused: what it says
//! (kind, axis, field, value) and the legacy code the C entry point gives
//! for the same request (`Error::code` of `Generator::entry`). (The C-only
//! codes — NULL pointers, bad enum values, freeing — are in c-tests/.)
//! `jmcImpossError` and `jmcUnrecFunctError` cannot be reached: the four
//! regions cover the feasible area and the profile is a Rust enum.
//! `jmpUnrecShapeError` comes only from the C shaper entry point
//! (`jmShapedTrajectory`, c-tests/test_shaper.c): a Rust shaper is a type.

mod common;
use common::step;
use jm::{Cancel, Code, Entry, Error, ErrorKind, Generator, Move, Profile};

const BAD: [f64; 3] = [f64::NAN, f64::INFINITY, f64::NEG_INFINITY];

fn fastest(p: Profile, dt: f64, m: Move) -> Error {
    Generator::new(p, dt).axis(m).fastest().unwrap_err()
}

/// The legacy code of `g`'s error (C parity).
fn code(g: &Generator, e: Error) -> Code {
    e.code(g.entry())
}

/// `(kind, axis, field)` of an error.
fn what(e: Error) -> (ErrorKind, Option<usize>, Option<&'static str>) {
    (e.kind(), e.axis(), e.field())
}

/// Runs `fastest` once plain and once with Posicast parameters: the same
/// error (`kind`, on `axis` 0 unless it is about `dt`, about `field`), with
/// the `jmc…` and the `jmp…` code.
fn both(m: Move, dt: f64, kind: ErrorKind, field: &str, calc: Code, posi: Code) {
    let axis = (field != "dt" && field != "tf").then_some(0);
    let g = Generator::new(Profile::TylerB, dt).axis(m.clone());
    let e = g.fastest().unwrap_err();
    assert_eq!(what(e), (kind, axis, Some(field)), "{m:?}");
    assert_eq!(code(&g, e), calc, "{m:?}");
    let mp = Move {
        cancel: match m.cancel {
            Cancel::None => Cancel::Posicast(jm::Posicast::new(jm::Mode::new(1.0, 0.0))),
            ref other => other.clone(),
        },
        ..m
    };
    let g = Generator::new(Profile::TylerB, dt).axis(mp.clone());
    let e = g.fastest().unwrap_err();
    assert_eq!(what(e), (kind, axis, Some(field)), "{mp:?}");
    assert_eq!(code(&g, e), posi, "{mp:?}");
}

#[test]
fn axis_count() {
    for n in [0, 7] {
        let g = Generator::new(Profile::TylerA, 0.1).axes(std::iter::repeat_n(step(), n));
        for e in [
            g.fastest().unwrap_err(),
            g.fastest_time().unwrap_err(),
            g.with_duration(5.0).unwrap_err(),
        ] {
            assert_eq!(what(e), (ErrorKind::NAxes, None, Some("axes")));
            assert_eq!(e.value(), Some(n as f64));
            assert_eq!(code(&g, e), Code::CNAxesError);
        }
        let gp = Generator::new(Profile::TylerA, 0.1)
            .axes(std::iter::repeat_n(step().posicast(1., 0.), n));
        if n > 0 {
            let e = gp.fastest().unwrap_err();
            assert_eq!(e.kind(), ErrorKind::NAxes);
            assert_eq!(code(&gp, e), Code::PNAxesError);
        }
    }
}

#[test]
fn dt() {
    for dt in [0.0, -0.1].into_iter().chain(BAD) {
        both(
            step(),
            dt,
            ErrorKind::BadDt,
            "dt",
            Code::CNegDtError,
            Code::PNegDtError,
        );
    }
    // What it says: the value it was, not "less than zero".
    let e = fastest(Profile::TylerA, 0.0, step());
    assert_eq!(e.to_string(), "dt must be positive and finite, got 0");
    let e = fastest(Profile::TylerA, f64::NAN, step());
    assert_eq!(e.to_string(), "dt must be positive and finite, got NaN");
}

#[test]
fn limits() {
    for v in [0.0, -1.0].into_iter().chain(BAD) {
        both(
            Move { v_max: v, ..step() },
            0.1,
            ErrorKind::BadVMax,
            "v_max",
            Code::CNegVmaxError,
            Code::PNegVmaxError,
        );
        both(
            Move { a_max: v, ..step() },
            0.1,
            ErrorKind::BadAMax,
            "a_max",
            Code::CNegAmaxError,
            Code::PNegAmaxError,
        );
    }
    let e = fastest(
        Profile::TylerA,
        0.1,
        Move {
            v_max: 0.0,
            ..step()
        },
    );
    assert_eq!(
        e.to_string(),
        "axis 0: v_max must be positive and finite, got 0"
    );
}

#[test]
fn velocities() {
    for v in [0.68, -0.68].into_iter().chain(BAD) {
        both(
            step().velocities(v, 0.),
            0.1,
            ErrorKind::V0TooBig,
            "v0",
            Code::CV0BigError,
            Code::PV0BigError,
        );
        both(
            step().velocities(0., v),
            0.1,
            ErrorKind::VfTooBig,
            "vf",
            Code::CVfBigError,
            Code::PVfBigError,
        );
    }
    // Exactly v_max is allowed.
    assert!(Generator::new(Profile::TylerA, 0.1)
        .target_time(1.0)
        .axis(step().velocities(0.67, 0.0))
        .fastest()
        .is_ok());
}

#[test]
fn final_acceleration() {
    let m = |af| Move { af, ..step() };
    for af in [0.21, -0.21].into_iter().chain(BAD) {
        let g = Generator::new(Profile::TylerB, 0.1)
            .target_time(5.0)
            .axis(m(af));
        let e = g.fastest().unwrap_err();
        assert_eq!(what(e), (ErrorKind::AfTooBig, Some(0), Some("af")));
        assert_eq!(code(&g, e), Code::CAfBigError);
        let g = Generator::new(Profile::TylerB, 0.1)
            .target_time(5.0)
            .axis(m(af).posicast(1., 0.));
        assert_eq!(code(&g, g.fastest().unwrap_err()), Code::PAfBigError);
    }
    // TylerC: |af| == a_max is already too big (its am would be zero).
    let e = fastest(Profile::TylerC, 0.1, m(0.2));
    assert_eq!(e.kind(), ErrorKind::AfTooBig);
    assert_eq!(e.code(Entry::Calc), Code::CAfBigError);
    // TylerB with af == a_max and a moving target passes validation.
    let g = Generator::new(Profile::TylerB, 0.1)
        .target_time(0.5)
        .axis(m(0.2));
    assert!(!matches!(g.fastest_time(), Err(e) if e.kind() == ErrorKind::AfTooBig));
    // af != 0 with tf == 0 needs TylerC, for every other profile.
    for p in [
        Profile::TylerA,
        Profile::TylerB,
        Profile::SvH3,
        Profile::SvH4,
    ] {
        for mv in [m(0.01), m(0.01).posicast(1., 0.)] {
            let g = Generator::new(p, 0.1).axis(mv);
            let e = g.fastest().unwrap_err();
            assert_eq!(what(e), (ErrorKind::AfNeedsTylerC, Some(0), Some("af")));
            assert_eq!(e.value(), Some(0.01));
            assert_eq!(code(&g, e), Code::CAfNonzeroError);
        }
    }
    assert!(Generator::new(Profile::TylerC, 0.1)
        .axis(m(0.01))
        .fastest()
        .is_ok());
}

#[test]
fn positions_and_target_time_that_are_not_finite_fail() {
    for x in BAD {
        both(
            Move { p0: x, ..step() },
            0.1,
            ErrorKind::OutOfDomain,
            "p0",
            Code::Failed,
            Code::Failed,
        );
        both(
            Move { pf: x, ..step() },
            0.1,
            ErrorKind::OutOfDomain,
            "pf",
            Code::Failed,
            Code::Failed,
        );
        let g = Generator::new(Profile::TylerA, 0.1)
            .target_time(x)
            .axis(step());
        let e = g.fastest().unwrap_err();
        assert_eq!(what(e), (ErrorKind::OutOfDomain, None, Some("tf")));
        assert_eq!(code(&g, e), Code::Failed);
    }
    let e = fastest(Profile::TylerA, 0.1, Move::new(0.0, f64::NAN, 1.0, 1.0));
    assert_eq!(
        e.to_string(),
        "axis 0: pf must be 0 or of a magnitude from 1e-100 to 1e100, got NaN"
    );
}

#[test]
fn posicast_parameters() {
    for p in [-1.0].into_iter().chain(BAD) {
        let e = fastest(Profile::TylerA, 0.1, step().posicast(p, 0.));
        assert_eq!(
            what(e),
            (ErrorKind::PosicastPeriod, Some(0), Some("period"))
        );
        assert_eq!(e.code(Entry::Posicast), Code::PNegP0Error);
        let e = fastest(Profile::TylerA, 0.1, step().posicast(1., p));
        assert_eq!(what(e), (ErrorKind::PosicastDamping, Some(0), Some("zeta")));
        assert_eq!(e.code(Entry::Posicast), Code::PNegZetaError);
    }
}

/// An axis with Posicast parameters of period 0 is unshaped: its checks
/// say the same as a plain axis's, and only the legacy code's family
/// follows the entry point (`jmPosicastTrajectory`'s).
#[test]
fn a_period_of_zero_changes_the_code_not_the_error() {
    let bad = Move {
        v_max: 0.0,
        ..step()
    };
    let plain = Generator::new(Profile::TylerA, 0.1).axis(bad.clone());
    let zero = Generator::new(Profile::TylerA, 0.1).axis(bad.posicast(0.0, 0.0));
    let (a, b) = (plain.fastest().unwrap_err(), zero.fastest().unwrap_err());
    assert_eq!(a, b);
    assert_eq!(
        (code(&plain, a), code(&zero, b)),
        (Code::CNegVmaxError, Code::PNegVmaxError)
    );
    // Its time is jmCalcTrajectory's (Step 22): jmc.
    let zero = Generator::new(Profile::TylerA, 0.1).axis(step().posicast(0.0, 0.0));
    let e = zero.with_duration(4.55).unwrap_err();
    assert_eq!(code(&zero, e), Code::CBadTError);
}

#[test]
fn specified_time() {
    let g = Generator::new(Profile::TylerA, 0.1).axis(step());
    let gp = Generator::new(Profile::TylerA, 0.1).axis(step().posicast(1., 0.));
    for t in [4.55, 0.0, -5.0, 1e-9].into_iter().chain(BAD) {
        let e = g.with_duration(t).unwrap_err();
        assert_eq!(
            what(e),
            (ErrorKind::BadTime, None, Some("t_total")),
            "T {t}"
        );
        assert_eq!(e.value().map(f64::to_bits), Some(t.to_bits()));
        assert_eq!(code(&g, e), Code::CBadTError, "T {t}");
        assert_eq!(
            code(&gp, gp.with_duration(t).unwrap_err()),
            Code::PBadTError,
            "T {t}"
        );
    }
    // Below the fastest: not feasible.
    for g in [&g, &gp] {
        let e = g.with_duration(4.4).unwrap_err();
        assert_eq!(
            (e.kind(), e.axis(), e.value()),
            (ErrorKind::Infeasible, Some(0), Some(4.4))
        );
        assert!(e.is_infeasible() && !e.is_invalid_input());
        assert_eq!(code(g, e), Code::Failed);
    }
    // Posicast shorter than its lead and lag: Tq <= 0.
    let e = gp.with_duration(0.6).unwrap_err();
    assert_eq!(e.kind(), ErrorKind::Infeasible);
    assert_eq!(code(&gp, e), Code::Failed);
    // A multiple within 1e-8 of a whole number is accepted.
    assert_eq!(g.with_duration(5.0 + 1e-12).unwrap().n_t(), 50);
    // Too many steps for the C struct's int: the table cannot be allocated.
    let long = Generator::new(Profile::TylerA, 1e-3).axis(step());
    let e = long.with_duration(1e7).unwrap_err();
    assert!(e.kind() == ErrorKind::TooBig && e.is_too_big());
    assert_eq!(code(&long, e), Code::CPAlocError);
    let long = Generator::new(Profile::TylerA, 1e-3).axis(step().posicast(1., 0.));
    assert_eq!(
        code(&long, long.with_duration(1e7).unwrap_err()),
        Code::PPAlocError
    );
}

#[test]
fn search_limits() {
    // A target running away at v_max can never be caught: the doubling
    // reaches 2^30.
    let away = Move {
        pf: 10.0,
        vf: 0.67,
        ..step()
    };
    let g = Generator::new(Profile::TylerA, 0.1)
        .target_time(1e-6)
        .axis(away.clone());
    let e = g.fastest_time().unwrap_err();
    assert_eq!((e.kind(), e.axis()), (ErrorKind::SearchLimit, Some(0)));
    assert!(e.is_infeasible());
    assert_eq!(code(&g, e), Code::CKbigFailure);
    let g = Generator::new(Profile::TylerA, 0.1)
        .target_time(1e-6)
        .axis(away.posicast(1., 0.));
    assert_eq!(code(&g, g.fastest_time().unwrap_err()), Code::PKbigFailure);
    // T/dt above 2^15 took the memo's search more than 30 trials
    // (jm?BigKtotalError); now it is the first feasible multiple of dt:
    // 2*sqrt(1/0.2) = 4.47213... s, so 44,722 steps.
    let g = Generator::new(Profile::TylerA, 1e-4).axis(step());
    assert_eq!(g.fastest_time(), Ok(44722. * 1e-4));
    let literal = g.clone().search_rule(jm::search::SearchRule::Literal);
    let e = literal.fastest_time().unwrap_err();
    assert_eq!(e.kind(), ErrorKind::TooManyTrials);
    assert_eq!(code(&literal, e), Code::CBigKtotalError);
    let g = Generator::new(Profile::TylerA, 1e-4).axis(step().posicast(1., 0.));
    let t = g.fastest_time().unwrap();
    let n = (t / 1e-4).round();
    assert_eq!(t, n * 1e-4);
    // Posicast adds the lead and lag, 2 * ceil(0.25/1e-4) steps, to an inner
    // move that needs 44,722 steps.
    assert_eq!(n, 44722. + 5000.);
}

#[test]
fn evaluation() {
    let t = Generator::new(Profile::TylerA, 0.1)
        .axis(step())
        .fastest()
        .unwrap();
    for x in BAD {
        for e in [t.eval(x).unwrap_err(), t.eval_axis(0, x).unwrap_err()] {
            assert_eq!(what(e), (ErrorKind::BadEvalTime, None, Some("t")));
            assert_eq!(e.code(Entry::Eval), Code::PEvalError);
        }
    }
    let e = t.eval_axis(1, 0.0).unwrap_err();
    assert_eq!(what(e), (ErrorKind::NoSuchAxis, Some(1), Some("axis")));
    assert_eq!(e.code(Entry::Eval), Code::FNAxesError);
}

#[test]
fn first_bad_axis_reports_in_axis_order() {
    let g = Generator::new(Profile::TylerA, 0.1)
        .axis(step())
        .axis(Move {
            v_max: -1.,
            ..step()
        })
        .axis(step().velocities(5.0, 0.0));
    let e = g.fastest().unwrap_err();
    assert_eq!(what(e), (ErrorKind::BadVMax, Some(1), Some("v_max")));
    assert_eq!(e.value(), Some(-1.0));
    assert_eq!(code(&g, e), Code::CNegVmaxError);
}

/// The checks' one order (`problem::Checks`) is the pipeline's: on inputs
/// whose searches all succeed, the first fault a request reports is the
/// one `first_fault` names, for every entry point and timing; a request
/// without a fault is built.
#[test]
fn the_pipeline_reports_the_first_fault_of_the_checks() {
    use jm::problem::{Checks, Timing};
    let ok = step();
    let faults = [
        Move {
            v_max: -1.0,
            ..ok.clone()
        },
        Move {
            a_max: f64::NAN,
            ..ok.clone()
        },
        ok.clone().velocities(0.9, 0.0),
        ok.clone().final_accel(0.01),
        Move {
            pf: 1e200,
            ..ok.clone()
        },
        ok.clone().posicast(-1.0, 0.0),
        ok.clone().final_accel(0.01).posicast(1.0, 0.0),
        ok.clone().final_accel(0.01).posicast(0.0, 0.0),
        ok.clone().posicast(1.0, 0.0),
        ok.clone().posicast(0.0, 0.0),
        ok,
    ];
    let singles = faults.iter().map(|a| vec![a.clone()]);
    let pairs = faults
        .iter()
        .flat_map(|a| faults.iter().map(move |b| vec![a.clone(), b.clone()]));
    let requests: Vec<Vec<Move>> = singles.chain(pairs).collect();
    let (mut compared, mut faulty) = (0, 0);
    for dt in [0.1, -0.1] {
        for axes in &requests {
            for timing in [Timing::Fastest, Timing::Fixed(10.0), Timing::Fixed(4.55)] {
                let g = Generator::new(Profile::TylerA, dt).axes(axes.clone());
                let checks = Checks::new(g.entry(), Profile::TylerA, dt, 0.0);
                let want = checks.first_fault(timing, axes);
                let got = g.generate(timing).err();
                assert_eq!(got, want, "{axes:?} {timing:?} dt {dt}");
                compared += 1;
                faulty += usize::from(want.is_some());
            }
        }
    }
    assert_eq!(compared, 2 * (11 + 11 * 11) * 3);
    // Most have a fault, and some none (they were built).
    assert!(
        faulty > compared / 2 && faulty < compared,
        "{faulty} of {compared}"
    );
}
