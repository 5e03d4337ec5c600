//! Posicast cancels the ringing (memo §3.2, Fig. 12).
//!
//! An undamped oscillator of period P is driven through a spring by the
//! commanded position y(t): x'' = -w²(x - y). After the motion y is a straight
//! line, so e = x - y rings with a constant amplitude sqrt(e² + (e'/w)²).
//! Posicast's cancellation is checked with the exact simulator (`jm::sim`)
//! at the level it reaches; an independent RK4 integration (h = 1 ms)
//! checks the simulator on plain TylerA against the closed form.

mod common;
use common::step;
use jm::{Generator, Profile, Trajectory};
use std::f64::consts::PI;

/// Residual amplitude of e = x - y after the trajectory ends.
fn residual(t: &Trajectory, period: f64) -> f64 {
    let y = |s: f64| {
        let pva = t.eval_axis(0, s).unwrap();
        (pva.p, pva.v)
    };
    residual_of(y, t.duration(), period)
}

/// The same for any commanded motion `y(s) = (position, velocity)` that is a
/// straight line after `duration`.
fn residual_of(y: impl Fn(f64) -> (f64, f64), duration: f64, period: f64) -> f64 {
    let w2 = (2. * PI / period).powi(2);
    let f = |s: f64, x: f64, v: f64| (v, -w2 * (x - y(s).0));
    let h = 1e-3;
    let t_end = duration + 2.0 * period;
    let (mut s, mut x, mut v) = (-1.0, y(-1.0).0, 0.0);
    while s < t_end - 1e-12 {
        let (k1x, k1v) = f(s, x, v);
        let (k2x, k2v) = f(s + h / 2., x + h / 2. * k1x, v + h / 2. * k1v);
        let (k3x, k3v) = f(s + h / 2., x + h / 2. * k2x, v + h / 2. * k2v);
        let (k4x, k4v) = f(s + h, x + h * k3x, v + h * k3v);
        x += h / 6. * (k1x + 2. * k2x + 2. * k3x + k4x);
        v += h / 6. * (k1v + 2. * k2v + 2. * k3v + k4v);
        s += h;
    }
    let e = x - y(s).0;
    let de = v - y(s).1;
    e.hypot(de / w2.sqrt())
}

/// Posicast cancels the mode to rounding wherever its half period is a
/// whole number of steps (so the shifted copy's table segments line up):
/// every profile, dt from 0.1 to 0.001, P = 1 and 0.8 s, undamped, with the
/// exact simulator (measured up to 1.1e-14 deg; 1e-12 asserted). Plain
/// TylerA at dt = 0.02 rings 6e-3.
#[test]
fn posicast_cancels_to_rounding() {
    use jm::sim::{Plant, Residuals};
    let profiles = [
        Profile::TylerA,
        Profile::TylerB,
        Profile::TylerC,
        Profile::SvH3,
        Profile::SvH4,
    ];
    for period in [1.0, 0.8] {
        let plant = Plant::from_period(period, 0.).unwrap();
        for dt in [0.1, 0.02, 0.001] {
            for p in profiles {
                let shaped = Generator::new(p, dt)
                    .axis(step().posicast(period, 0.0))
                    .fastest()
                    .unwrap();
                let r = Residuals::of(&shaped, 0, plant, 5.0).unwrap();
                assert!(
                    r.ringing <= 1e-12 && r.peak_after <= 1e-12,
                    "{p:?} dt {dt} P {period}: {r:?}"
                );
            }
        }
    }
    let plain = Generator::new(Profile::TylerA, 0.02)
        .axis(step())
        .fastest()
        .unwrap();
    let r = Residuals::of(&plain, 0, Plant::from_period(1.0, 0.).unwrap(), 5.0).unwrap();
    assert!(r.ringing > 5e-3, "{r:?}");
    // The RK4 integration below agrees on the plain ringing.
    assert!((residual(&plain, 1.0) - r.ringing).abs() <= 1e-4 * r.ringing);
}

#[test]
fn integrator_matches_the_closed_form_for_tyler_a() {
    // Duhamel: starting at rest, the free amplitude after a force history
    // y''(s) is |∫ y''(s) exp(-i w s) ds| / w. Continuous TylerA has
    // y'' = +a1 on [0, t1] and a3 on [T - t3, T], so the integral is closed
    // form: a/(i w) * (exp(-i w s0) - exp(-i w s1)) per pulse.
    let period = 1.0;
    let w = 2. * PI / period;
    let s = jm::Solution::solve(Profile::TylerA, &step(), 0.0, 4.48).unwrap();
    let pulse = |a: f64, s0: f64, s1: f64| {
        // a/(i w) (e^{-i w s0} - e^{-i w s1}) as (re, im)
        let (re, im) = (
            (w * s0).cos() - (w * s1).cos(),
            -(w * s0).sin() + (w * s1).sin(),
        );
        (a / w * im, -a / w * re)
    };
    let ((a1, _, a3), [t1, _, t3]) = (s.regions(), s.durations());
    let (r1, i1) = pulse(a1, 0.0, t1);
    let (r3, i3) = pulse(a3, 4.48 - t3, 4.48);
    let exact = (r1 + r3).hypot(i1 + i3) / w;
    let rk4 = residual_of(|t| (s.position(t), s.velocity(t)), 4.48, period);
    assert!(exact > 1e-3, "{exact}");
    // RK4 steps over two force discontinuities; 1e-4 relative is ample.
    assert!(
        (rk4 - exact).abs() <= 1e-4 * exact,
        "rk4 {rk4} vs exact {exact}"
    );
}
