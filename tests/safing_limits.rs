//! A safing plan never passes a position limit. Every plan from
//! random states inside the limits either stays inside `[min, max]` for its
//! whole duration and ends at the safe angle at rest, or is refused for a
//! stated cause (the e-stop takes over, or the rate limit cannot be met).
//!
//! The travel is checked by integrating the pieces the plan reports, with
//! the profiles' accelerations written out here, not by trusting the plan's
//! own travel field or its `eval`.

use jm::hirdls::{
    can_stop, AccelProfile, AxisConfig, Config, MirrorState, Monitor, Piece, SafingMethod,
    SafingPlan, SAFING_MONITOR_HZ,
};
use std::f64::consts::PI;

mod common;
use common::{limits_toml, Rng};

/// The profile's acceleration `s` into a piece of length `h` and mean `a`.
fn accel(p: AccelProfile, a: f64, h: f64, s: f64) -> f64 {
    match p {
        AccelProfile::Constant => a,
        AccelProfile::SineBell => a * PI / 2. * (PI * s / h).sin(),
        AccelProfile::Versine => a * (1. - (2. * PI * s / h).cos()),
        other => panic!("no written-out acceleration for {other:?}"),
    }
}

/// Integrates pieces from `(th, w)`: the lowest and highest angle, the
/// final angle and rate, and the peak |rate| and |accel|. Midpoint rule on
/// the acceleration, 4,000 steps a piece.
fn integrate(p: AccelProfile, pieces: &[Piece], th: f64, w: f64) -> [f64; 6] {
    let (mut x, mut v) = (th, w);
    let (mut lo, mut hi, mut vmax, mut amax) = (th, th, w.abs(), 0f64);
    for q in pieces {
        let n = 4000;
        let ds = q.duration / n as f64;
        for k in 0..n {
            let s = (k as f64 + 0.5) * ds;
            let a = accel(p, q.accel, q.duration, s);
            x += v * ds + a * ds * ds / 2.;
            v += a * ds;
            lo = lo.min(x);
            hi = hi.max(x);
            vmax = vmax.max(v.abs());
            amax = amax.max(a.abs());
        }
    }
    [lo, hi, x, v, vmax, amax]
}

fn random_state(r: &mut Rng, c: &Config) -> MirrorState {
    MirrorState {
        az: r.range(c.az.min, c.az.max),
        el: r.range(c.el.min, c.el.max),
        az_rate: r.range(-c.az.rate_max, c.az.rate_max),
        el_rate: r.range(-c.el.rate_max, c.el.rate_max),
    }
}

/// Braking at `alpha_x` alone (the profile's peak at alpha_x) stops inside.
fn braking_alone_stays_inside(c: &AxisConfig, th: f64, w: f64, p: AccelProfile) -> bool {
    let ax = c.safing_accel / p.peak_factor();
    let stop = th + w * w.abs() / (2. * ax);
    c.min <= stop && stop <= c.max
}

#[test]
fn no_plan_passes_a_limit() {
    let mut r = Rng::new(9);
    let mut counts = std::collections::BTreeMap::new();
    let mut checked = 0;
    for (name, c) in [
        ("example", Config::example().check().unwrap()),
        ("limits.toml", limits_toml().check().unwrap()),
    ] {
        for p in [
            AccelProfile::Constant,
            AccelProfile::SineBell,
            AccelProfile::Versine,
        ] {
            for _ in 0..4000 {
                let s = random_state(&mut r, &c);
                let plan = SafingPlan::from_state(s, 0., &c, p).unwrap();
                *counts.entry((name, plan.method.name())).or_insert(0) += 1;
                let axes = [
                    (&plan.az, &c.az, s.az, s.az_rate),
                    (&plan.el, &c.el, s.el, s.el_rate),
                ];
                // Whenever braking alone stays inside, a plan inside is found.
                if axes
                    .iter()
                    .all(|(_, a, th, w)| braking_alone_stays_inside(a, *th, *w, p))
                {
                    assert!(
                        plan.within_limits && plan.estop.is_none(),
                        "{name} {p:?} {s:?}: {plan:?}"
                    );
                }
                // The flight monitor, watching what the plan commands, agrees:
                // it brakes exactly an e-stop plan (the same stop), never a
                // plan inside the limits.
                assert_eq!(
                    Monitor::LookAhead.run_plan(&plan, &c, SAFING_MONITOR_HZ),
                    Ok(plan.estop),
                    "{name} {p:?} {s:?}: {plan:?}"
                );
                if plan.method == SafingMethod::EStop {
                    // Refused for a stated cause, and the e-stop stops inside.
                    assert!(plan.limit_passed.is_some(), "{plan:?}");
                    let e = plan.estop.expect("the e-stop takes over");
                    // A state already beyond Eq. 10's critical rate cannot
                    // stop inside at all; every other one does.
                    let stoppable = axes.iter().all(|(_, a, th, w)| can_stop(a, *th, *w));
                    assert_eq!(e.inside(&c), stoppable, "{name} {s:?}: {e:?}");
                    assert_eq!(plan.within_limits, stoppable);
                    continue;
                }
                assert!(plan.within_limits, "{plan:?}");
                for (ax, a, th, w) in axes {
                    let [lo, hi, end, v_end, vmax, amax] =
                        integrate(p, ax.pieces.as_slice(), th, w);
                    // Integration error: a few 1e-7 of the travel's scale.
                    let tol = 1e-6 * (a.max - a.min);
                    assert!(
                        a.min - tol <= lo && hi <= a.max + tol,
                        "{name} {p:?} {s:?}: {lo}..{hi} {plan:?}"
                    );
                    assert!((end - a.safe).abs() <= tol, "{end} {plan:?}");
                    assert!(v_end.abs() <= 1e-6 * a.rate_max, "{v_end} {plan:?}");
                    // Within alpha_x, except a brake-first plan's braking,
                    // which may brake up to accel_max capped at alpha_E.
                    let limit = if plan.method == SafingMethod::BrakeFirst {
                        a.accel_max.min(a.emergency_accel).max(a.safing_accel)
                    } else {
                        a.safing_accel
                    };
                    assert!(amax <= limit * (1. + 1e-9), "{amax} {plan:?}");
                    if plan.speed_limit_met {
                        assert!(vmax <= a.rate_max * (1. + 1e-6), "{vmax} {plan:?}");
                    }
                    // The reported travel agrees with the integration.
                    assert!((ax.travel.min - lo).abs() <= tol && (ax.travel.max - hi).abs() <= tol);
                }
                checked += 1;
            }
        }
    }
    eprintln!("{counts:?}");
    assert!(checked >= 20_000, "{checked}");
    // Both configurations need the replanning somewhere.
    assert!(counts
        .keys()
        .any(|(n, m)| *n == "limits.toml" && *m != "memo"));
}

/// From az 40,000 µrad at 35,000 µrad/s the memo's lengthened plan peaks
/// near 54,519 µrad against max = 50,000; the plan now stays inside and says why.
#[test]
fn the_reproducer_stays_inside() {
    let c = limits_toml().check().unwrap();
    let s = MirrorState {
        az: 40_000.,
        el: -10_000.,
        az_rate: 35_000.,
        el_rate: 0.,
    };
    let plan = SafingPlan::from_state(s, 0., &c, AccelProfile::Constant).unwrap();
    assert_eq!(
        plan.limit_passed,
        Some((jm::hirdls::MirrorAxis::Az, 50_000.))
    );
    assert!(plan.within_limits && plan.speed_limit_met && plan.estop.is_none());
    assert_ne!(plan.method, SafingMethod::Memo);
    assert!(plan.az.travel.max <= 50_000.);
    // Braking at 1e5 from 35,000/s stops 6,125 further: 46,125.
    assert!((plan.az.travel.max - 46_125.).abs() < 1e-6, "{plan:?}");
}

/// The memo's own plan under the flight monitor: where it would pass a
/// limit the look-ahead e-stop brakes it, inside the limits whenever the
/// start could still stop there (Eq. 10); a memo plan inside the limits
/// (all within alpha_x <= alpha_E) is never braked.
#[test]
fn the_monitor_brakes_every_memo_plan_that_passes_a_limit() {
    let mut r = Rng::new(10);
    let mut braked = 0;
    for c in [Config::example(), limits_toml()].map(|c| c.check().unwrap()) {
        for p in [AccelProfile::Constant, AccelProfile::Versine] {
            for _ in 0..1500 {
                let s = random_state(&mut r, &c);
                let memo = SafingPlan::from_state(s, 0., &c, p)
                    .unwrap()
                    .memo(&c)
                    .unwrap();
                assert_eq!(memo.method, SafingMethod::Memo);
                let stop = Monitor::LookAhead
                    .run_plan(&memo, &c, SAFING_MONITOR_HZ)
                    .unwrap();
                if memo.within_limits {
                    assert_eq!(stop, None, "{s:?}: {memo:?}");
                    continue;
                }
                let e = stop.expect("a plan passing a limit is braked");
                let stoppable =
                    can_stop(&c.az, s.az, s.az_rate) && can_stop(&c.el, s.el, s.el_rate);
                assert_eq!(e.inside(&c), stoppable, "{s:?}: {e:?}");
                braked += 1;
            }
        }
    }
    assert!(braked > 300, "{braked}");
}

/// A safe angle on a position limit: the plans arrive at rest on the limit,
/// their last samples only within rounding of it. `jm scan safe` and
/// `jm scan estop` must agree on every such plan (random states, as
/// examples/limits.toml with each axis's safe angle moved onto each of its
/// limits in turn): a plan the safing accepts (rate and position limits
/// met, no e-stop) is never braked by the look-ahead monitor, the monitor
/// brakes exactly the plans the safing hands to the e-stop, and the memo's
/// own plan is braked exactly when it passes a limit.
#[test]
fn a_safe_angle_on_a_limit_is_reached_without_an_estop() {
    let mut r = Rng::new(44);
    let (mut accepted, mut on_limit, mut memo_braked) = (0, 0, 0);
    let base = limits_toml();
    let mut variants = Vec::new();
    for axis in [jm::hirdls::MirrorAxis::Az, jm::hirdls::MirrorAxis::El] {
        for on_max in [true, false] {
            let mut c = base;
            let a = match axis {
                jm::hirdls::MirrorAxis::Az => &mut c.az,
                jm::hirdls::MirrorAxis::El => &mut c.el,
            };
            a.safe = if on_max { a.max } else { a.min };
            variants.push((axis, c.check().unwrap()));
        }
    }
    for (axis, c) in &variants {
        let a = c.axis(*axis);
        for p in [
            AccelProfile::Constant,
            AccelProfile::SineBell,
            AccelProfile::Versine,
        ] {
            for _ in 0..400 {
                let s = random_state(&mut r, c);
                let plan = SafingPlan::from_state(s, 0., c, p).unwrap();
                let stop = Monitor::LookAhead
                    .run_plan(&plan, c, SAFING_MONITOR_HZ)
                    .unwrap();
                let ok = plan.speed_limit_met && plan.within_limits && plan.estop.is_none();
                if ok {
                    assert_eq!(stop, None, "{axis:?} {p:?} {s:?}: {plan:?}");
                    accepted += 1;
                    // It ends on the limit, to within rounding.
                    let (az, el) = plan.commanded(f64::INFINITY);
                    let end = match axis {
                        jm::hirdls::MirrorAxis::Az => az.angle,
                        jm::hirdls::MirrorAxis::El => el.angle,
                    };
                    assert!((end - a.safe).abs() <= a.limit_tolerance(), "{end}");
                    on_limit += usize::from(plan.interval > 0.);
                }
                assert_eq!(stop, plan.estop, "{axis:?} {p:?} {s:?}: {plan:?}");
                let memo = plan.memo(c).unwrap();
                let memo_stop = Monitor::LookAhead
                    .run_plan(&memo, c, SAFING_MONITOR_HZ)
                    .unwrap();
                assert_eq!(
                    memo_stop.is_none(),
                    memo.within_limits,
                    "{axis:?} {p:?} {s:?}: {memo:?}"
                );
                memo_braked += usize::from(memo_stop.is_some());
            }
        }
    }
    // Most plans are accepted, and both outcomes of the memo's plan occur.
    assert!(
        accepted > 4000 && on_limit == accepted,
        "{accepted} {on_limit}"
    );
    assert!(memo_braked > 500, "{memo_braked}");
}

/// The first plan the monitor used to brake: from this state with az's
/// safe angle on az max, the versine plan's last sample lay a rounding
/// beyond 50,000 with a rate of 1e-4 toward it.
#[test]
fn the_plan_ending_a_rounding_past_the_limit_is_not_braked() {
    let mut c = limits_toml();
    c.az.safe = c.az.max;
    let c = c.check().unwrap();
    let s = MirrorState {
        az: 39393.902992125324,
        el: 41269.016367907985,
        az_rate: -15851.497958084907,
        el_rate: -29473.204663059754,
    };
    let plan = SafingPlan::from_state(s, 0., &c, AccelProfile::Versine).unwrap();
    assert!(plan.within_limits && plan.speed_limit_met && plan.estop.is_none());
    assert_eq!(
        Monitor::LookAhead.run_plan(&plan, &c, SAFING_MONITOR_HZ),
        Ok(None)
    );
    // The tolerance is what it says: a rounding, not a margin.
    assert_eq!(c.az.limit_tolerance(), 5e-5);
    assert!(!can_stop(&c.az, c.az.max + 1e-4, 0.));
    assert!(can_stop(&c.az, c.az.max + 1e-11, 1e-4));
}
