//! Every error code that an input to the Rust API can cause, caused.
//! (The C-only codes — NULL pointers, bad enum values, freeing — are in
//! c-tests/.) `jmcImpossError` and `jmcUnrecFunctError` cannot be reached:
//! the four regions cover the feasible area and the profile is a Rust enum.
//! `jmpUnrecShapeError` comes only from the C shaper entry point
//! (`jmShapedTrajectory`, c-tests/test_shaper.c): a Rust shaper is a type.

mod common;
use common::step;
use jm::{Cancel, Error, Generator, Move, Profile};

const BAD: [f64; 3] = [f64::NAN, f64::INFINITY, f64::NEG_INFINITY];

fn fastest(p: Profile, dt: f64, m: Move) -> Error {
    Generator::new(p, dt).axis(m).fastest().unwrap_err()
}

/// Runs `fastest` once plain and once with Posicast parameters, expecting
/// the `jmc…` and the `jmp…` code.
fn both(m: Move, dt: f64, calc: Error, posi: Error) {
    assert_eq!(fastest(Profile::TylerB, dt, m.clone()), calc, "{m:?}");
    let mp = Move {
        cancel: match m.cancel {
            Cancel::None => Cancel::Posicast(jm::Posicast::new(jm::Mode::new(1.0, 0.0))),
            ref other => other.clone(),
        },
        ..m
    };
    assert_eq!(fastest(Profile::TylerB, dt, mp.clone()), posi, "{mp:?}");
}

#[test]
fn axis_count() {
    for n in [0, 7] {
        let g = Generator::new(Profile::TylerA, 0.1).axes(std::iter::repeat_n(step(), n));
        assert_eq!(g.fastest().unwrap_err(), Error::CNAxesError);
        assert_eq!(g.fastest_time().unwrap_err(), Error::CNAxesError);
        assert_eq!(g.with_duration(5.0).unwrap_err(), Error::CNAxesError);
        let gp = Generator::new(Profile::TylerA, 0.1)
            .axes(std::iter::repeat_n(step().posicast(1., 0.), n));
        if n > 0 {
            assert_eq!(gp.fastest().unwrap_err(), Error::PNAxesError);
        }
    }
}

#[test]
fn dt() {
    for dt in [0.0, -0.1].into_iter().chain(BAD) {
        both(step(), dt, Error::CNegDtError, Error::PNegDtError);
    }
}

#[test]
fn limits() {
    for v in [0.0, -1.0].into_iter().chain(BAD) {
        both(
            Move { v_max: v, ..step() },
            0.1,
            Error::CNegVmaxError,
            Error::PNegVmaxError,
        );
        both(
            Move { a_max: v, ..step() },
            0.1,
            Error::CNegAmaxError,
            Error::PNegAmaxError,
        );
    }
}

#[test]
fn velocities() {
    for v in [0.68, -0.68].into_iter().chain(BAD) {
        both(
            step().velocities(v, 0.),
            0.1,
            Error::CV0BigError,
            Error::PV0BigError,
        );
        both(
            step().velocities(0., v),
            0.1,
            Error::CVfBigError,
            Error::PVfBigError,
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
        assert_eq!(g.fastest().unwrap_err(), Error::CAfBigError);
        let g = Generator::new(Profile::TylerB, 0.1)
            .target_time(5.0)
            .axis(m(af).posicast(1., 0.));
        assert_eq!(g.fastest().unwrap_err(), Error::PAfBigError);
    }
    // TylerC: |af| == a_max is already too big (its am would be zero).
    assert_eq!(fastest(Profile::TylerC, 0.1, m(0.2)), Error::CAfBigError);
    // TylerB with af == a_max and a moving target passes validation.
    let g = Generator::new(Profile::TylerB, 0.1)
        .target_time(0.5)
        .axis(m(0.2));
    assert!(!matches!(g.fastest_time(), Err(Error::CAfBigError)));
    // af != 0 with tf == 0 needs TylerC, for every other profile.
    for p in [
        Profile::TylerA,
        Profile::TylerB,
        Profile::SvH3,
        Profile::SvH4,
    ] {
        assert_eq!(fastest(p, 0.1, m(0.01)), Error::CAfNonzeroError);
        assert_eq!(
            fastest(p, 0.1, m(0.01).posicast(1., 0.)),
            Error::CAfNonzeroError
        );
    }
    assert!(Generator::new(Profile::TylerC, 0.1)
        .axis(m(0.01))
        .fastest()
        .is_ok());
}

#[test]
fn positions_and_target_time_that_are_not_finite_fail() {
    for x in BAD {
        both(Move { p0: x, ..step() }, 0.1, Error::Failed, Error::Failed);
        both(Move { pf: x, ..step() }, 0.1, Error::Failed, Error::Failed);
        let g = Generator::new(Profile::TylerA, 0.1)
            .target_time(x)
            .axis(step());
        assert_eq!(g.fastest().unwrap_err(), Error::Failed);
    }
}

#[test]
fn posicast_parameters() {
    for p in [-1.0].into_iter().chain(BAD) {
        assert_eq!(
            fastest(Profile::TylerA, 0.1, step().posicast(p, 0.)),
            Error::PNegP0Error
        );
        assert_eq!(
            fastest(Profile::TylerA, 0.1, step().posicast(1., p)),
            Error::PNegZetaError
        );
    }
}

#[test]
fn specified_time() {
    let g = Generator::new(Profile::TylerA, 0.1).axis(step());
    let gp = Generator::new(Profile::TylerA, 0.1).axis(step().posicast(1., 0.));
    for t in [4.55, 0.0, -5.0, 1e-9].into_iter().chain(BAD) {
        assert_eq!(g.with_duration(t).unwrap_err(), Error::CBadTError, "T {t}");
        assert_eq!(gp.with_duration(t).unwrap_err(), Error::PBadTError, "T {t}");
    }
    // Below the fastest: not feasible.
    assert_eq!(g.with_duration(4.4).unwrap_err(), Error::Failed);
    assert_eq!(gp.with_duration(4.4).unwrap_err(), Error::Failed);
    // Posicast shorter than its lead and lag: Tq <= 0.
    assert_eq!(gp.with_duration(0.6).unwrap_err(), Error::Failed);
    // A multiple within 1e-8 of a whole number is accepted.
    assert_eq!(g.with_duration(5.0 + 1e-12).unwrap().n_t(), 50);
    // Too many steps for the C struct's int: the table cannot be allocated.
    let long = Generator::new(Profile::TylerA, 1e-3).axis(step());
    assert_eq!(long.with_duration(1e7).unwrap_err(), Error::CPAlocError);
    let long = Generator::new(Profile::TylerA, 1e-3).axis(step().posicast(1., 0.));
    assert_eq!(long.with_duration(1e7).unwrap_err(), Error::PPAlocError);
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
    assert_eq!(g.fastest_time().unwrap_err(), Error::CKbigFailure);
    let g = Generator::new(Profile::TylerA, 0.1)
        .target_time(1e-6)
        .axis(away.posicast(1., 0.));
    assert_eq!(g.fastest_time().unwrap_err(), Error::PKbigFailure);
    // T/dt above 2^15 took the memo's search more than 30 trials
    // (jm?BigKtotalError); now it is the first feasible multiple of dt:
    // 2*sqrt(1/0.2) = 4.47213... s, so 44,722 steps.
    let g = Generator::new(Profile::TylerA, 1e-4).axis(step());
    assert_eq!(g.fastest_time(), Ok(44722. * 1e-4));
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
        assert_eq!(t.eval(x).unwrap_err(), Error::PEvalError);
        assert_eq!(t.eval_axis(0, x).unwrap_err(), Error::PEvalError);
    }
    assert_eq!(t.eval_axis(1, 0.0).unwrap_err(), Error::FNAxesError);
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
    assert_eq!(g.fastest().unwrap_err(), Error::CNegVmaxError);
}
