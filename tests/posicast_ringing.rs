//! Posicast cancels the ringing (issue "Core engine", memo §3.2, Fig. 12).
//!
//! An undamped oscillator of period P is driven through a spring by the
//! commanded position y(t): x'' = -w²(x - y). After the motion y is a straight
//! line, so e = x - y rings with a constant amplitude sqrt(e² + (e'/w)²). We
//! integrate with fixed-step RK4 (h = 1 ms, w*h = 0.006, global error far
//! below the amplitudes compared) and compare that amplitude for plain TylerA
//! and TylerA + Posicast on the 1-degree step at dt = 0.02, where plain TylerA
//! really rings (at dt = 0.1 its 2.0 s pulses would cancel a 1 s mode).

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

#[test]
fn posicast_leaves_under_one_percent_of_plain_tyler_a_ringing() {
    let period = 1.0;
    let plain = Generator::new(Profile::TylerA, 0.02)
        .axis(step())
        .fastest()
        .unwrap();
    let shaped = Generator::new(Profile::TylerA, 0.02)
        .axis(step().posicast(period, 0.0))
        .fastest()
        .unwrap();
    let (r_plain, r_shaped) = (residual(&plain, period), residual(&shaped, period));
    // Plain TylerA really rings: its amplitude is a sizeable fraction of the
    // static deflection a_max/w² = 0.2/(2π)² = 0.005 deg.
    eprintln!("residual amplitude: plain TylerA {r_plain:.3e}, Posicast {r_shaped:.3e}");
    assert!(r_plain > 1e-3, "plain residual {r_plain}");
    assert!(
        r_shaped < 0.01 * r_plain,
        "posicast {r_shaped} vs plain {r_plain}"
    );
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
    let (r1, i1) = pulse(s.a1, 0.0, s.t1);
    let (r3, i3) = pulse(s.a3, 4.48 - s.t3, 4.48);
    let exact = (r1 + r3).hypot(i1 + i3) / w;
    let rk4 = residual_of(|t| (s.position(t), s.velocity(t)), 4.48, period);
    assert!(exact > 1e-3, "{exact}");
    // RK4 steps over two force discontinuities; 1e-4 relative is ample.
    assert!(
        (rk4 - exact).abs() <= 1e-4 * exact,
        "rk4 {rk4} vs exact {exact}"
    );
}
