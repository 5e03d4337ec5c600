//! The residual vibration as input shapers define it: the amplitude of the
//! free vibration a shaped move leaves, relative to the unshaped move's
//! (the same inner move without its shaper, on the same mode), beside the
//! absolute `ringing`.
//!
//! The simulator is exact for the piecewise-quadratic tables, and a shaped
//! table is the sum of the impulse-weighted copies of its inner move, so
//! the ratio equals the shaper's own residual (`Shaper::residual`) to
//! rounding when the inner move is made over the same steps, i.e. when the
//! shaper lasts a whole number of steps: here the mode's damped period is
//! 1 s and `dt` 0.01 s.

mod common;
use jm::shaper::{Design, Mode, Shaper};
use jm::sim::{Plant, Residuals};
use jm::{Generator, Move, Profile};

/// A mode whose damped period is 1 s.
fn mode(zeta: f64) -> Mode {
    Mode {
        period: (1. - zeta * zeta).sqrt(),
        zeta,
    }
}

fn step() -> Move {
    Move::new(0.0, 1.0, 0.67, 0.2)
}

fn plain() -> Generator {
    Generator::new(Profile::TylerA, 0.01).axis(step())
}

/// The plain move shaped by `s`.
fn shaped(s: Shaper) -> Generator {
    Generator::new(Profile::TylerA, 0.01).axis(step().shaped(s))
}

/// The residuals of `g`'s fastest trajectory on `m`, against its unshaped
/// move.
fn residuals(g: &Generator, m: Mode) -> Residuals {
    let t = g.fastest().unwrap();
    let plant = Plant::from_period(m.period, m.zeta).unwrap();
    let unshaped = g.unshaped(0, t.duration()).unwrap();
    Residuals::of(&t, 0, plant, 5.0)
        .unwrap()
        .versus(&unshaped, 0, plant)
        .unwrap()
}

/// EI at 5% designed at zeta 0.1 and simulated on that mode leaves 5% of
/// the unshaped move's vibration. Damped, EI's impulses (0, 0.5026 s,
/// 0.9959 s) fall inside steps of 0.01 s: the table's segments that hold a
/// weighted copy's change of acceleration are quadratic fits, not the exact
/// convolution, and the ratio departs from the design by 1.7e-7 (ZV and
/// ZVD above, on whole steps, agree to 1e-9). The tolerance is 1e-6.
/// The envelope is also at least the absolute ringing (the first peak).
#[test]
fn ei_leaves_its_tolerance_of_the_unshaped_vibration() {
    let m = mode(0.1);
    let ei = Shaper::design(Design::Ei { vtol: 0.05 }, m).unwrap();
    let expect = ei.residual(m);
    assert!((expect - 0.05).abs() < 1e-12, "{expect}");
    let r = residuals(&shaped(ei), m);
    let v = r.vs_unshaped.unwrap();
    assert!((v - expect).abs() < 1e-6, "{v} against {expect}");
    assert!(r.amplitude >= r.ringing);
}

/// ZV cancels its damped mode: nothing is left (to 1e-9).
#[test]
fn zv_leaves_nothing() {
    for zeta in [0., 0.1] {
        let m = mode(zeta);
        let zv = Shaper::design(Design::Zv, m).unwrap();
        let v = residuals(&shaped(zv), m).vs_unshaped.unwrap();
        assert!(v < 1e-9, "zeta {zeta}: {v}");
    }
}

/// Another shaper, off its mode: the ratio is the shaper's residual at the
/// actual mode (here ZVD designed undamped, on a damped mode 10% faster).
#[test]
fn off_the_mode_the_ratio_is_the_shapers_curve() {
    let zvd = Shaper::design(Design::Zvd, mode(0.)).unwrap();
    let actual = Mode {
        period: 0.9,
        zeta: 0.05,
    };
    let v = residuals(&shaped(zvd.clone()), actual).vs_unshaped.unwrap();
    let expect = zvd.residual(actual);
    assert!(expect > 1e-3);
    assert!((v - expect).abs() < 1e-9, "{v} against {expect}");
}

/// An unshaped move is its own unshaped move: the ratio is 1.
#[test]
fn an_unshaped_move_is_one() {
    let m = mode(0.1);
    let g = plain();
    let t = g.fastest().unwrap();
    let u = g.unshaped(0, t.duration()).unwrap();
    assert_eq!(u.axes()[0].positions(), t.axes()[0].positions());
    let r = residuals(&g, m);
    assert!((r.vs_unshaped.unwrap() - 1.).abs() <= 1e-12);
    let plant = Plant::from_period(m.period, m.zeta).unwrap();
    let alone = Residuals::of(&t, 0, plant, 5.0).unwrap();
    assert_eq!(alone.vs_unshaped, Some(1.));
    // Undamped, the envelope and the peak are one amplitude.
    let undamped = Plant::from_period(1., 0.).unwrap();
    let r = Residuals::of(&t, 0, undamped, 5.0).unwrap();
    assert_eq!(r.amplitude, r.ringing);
}

/// `jm simulate` prints the ratio beside the ringing, in text and JSON;
/// the ringing is what it was.
#[cfg(feature = "cli")]
#[test]
fn simulate_prints_the_residual_vs_unshaped() {
    let m = mode(0.1);
    let p = m.period.to_string();
    let mut args = vec!["simulate"];
    args.extend(common::step_flags("0.01"));
    args.extend(["--period", &p, "--zeta", "0.1"]);
    let plain_args = args.clone();
    args.extend([
        "--shaper",
        "ei",
        "--shaper-period",
        &p,
        "--shaper-zeta",
        "0.1",
    ]);
    let json = |a: &[&str]| {
        let mut a = a.to_vec();
        a.push("--json");
        let o = common::jm_with_stdin(&a, "");
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        serde_json::from_slice::<serde_json::Value>(&o.stdout).unwrap()
    };
    let doc = json(&args);
    let axis = &doc["axes"][0];
    let v = axis["residual_vs_unshaped"].as_f64().unwrap();
    assert!((v - 0.05).abs() < 1e-6, "{v}");
    let ei = Shaper::design(Design::Ei { vtol: 0.05 }, m).unwrap();
    let lib = residuals(&shaped(ei), m);
    assert_eq!(axis["ringing"].as_f64().unwrap(), lib.ringing);
    let one = json(&plain_args)["axes"][0]["residual_vs_unshaped"]
        .as_f64()
        .unwrap();
    assert!((one - 1.).abs() <= 1e-12, "{one}");
    let o = common::jm_with_stdin(&args, "");
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(text.contains("residual vs unshaped"), "{text}");
    let row = text.lines().nth(2).unwrap();
    let last: f64 = row.split_whitespace().last().unwrap().parse().unwrap();
    assert!((last - 0.05).abs() < 1e-6, "{row}");
}
