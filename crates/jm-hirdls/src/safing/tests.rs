//! The planner's unit tests: every case, the borderlines, the rate limit
//! and the alternatives.

use super::plan::hard_brake;
use super::*;
use crate::at_rest;
use crate::config::{CheckedConfig, Config};
use approx::assert_relative_eq;

use crate::TestRng;

fn check_plan(p: &SafingPlan, c: &Config, profile: AccelProfile) {
    if p.method == SafingMethod::EStop {
        // Refused for a stated cause (tests/safing_limits.rs checks
        // where the e-stop stops).
        assert!(p.estop.is_some() && p.limit_passed.is_some() && p.table().is_some());
        return;
    }
    let end = p.eval(p.start_time + p.interval);
    for (s, a) in [(end.0, &c.az), (end.1, &c.el)] {
        assert!(
            (s.angle - a.safe).abs() <= 1e-9 * (1. + a.max.abs()),
            "{p:?}"
        );
        assert!(s.rate.abs() <= 1e-9 * a.rate_max, "{p:?}");
    }
    // Later: at rest there.
    let later = p.eval(p.start_time + p.interval + 5.);
    assert!((later.0.angle - c.az.safe).abs() <= 1e-9 * 5e4 && later.0.rate.abs() < 1e-9);
    if p.method == SafingMethod::Memo && !p.extended && p.interval > 0. {
        // The limiting axis (the larger h) stays within alpha_x.
        let (lim, a) = if p.az.half >= p.el.half {
            (&p.az, &c.az)
        } else {
            (&p.el, &c.el)
        };
        let peak = lim.accel_first.abs().max(lim.accel_second.abs()) * profile.peak_factor();
        assert!(
            peak <= a.safing_accel * (1. + 1e-9),
            "{peak} > {} {p:?}",
            a.safing_accel
        );
    }
    // Both axes stay within alpha_x (a brake-first plan may brake at
    // the axis's accel_max).
    for (ax, a) in [(&p.az, &c.az), (&p.el, &c.el)] {
        let peak = ax.accel_first.abs().max(ax.accel_second.abs()) * profile.peak_factor();
        let limit = if p.method == SafingMethod::BrakeFirst {
            hard_brake(a)
        } else {
            a.safing_accel
        };
        assert!(peak <= limit * (1. + 1e-9), "{p:?}");
    }
    if p.speed_limit_met {
        for i in 0..=200 {
            let s = p.eval(p.start_time + p.interval * i as f64 / 200.);
            assert!(
                s.0.rate.abs() <= c.az.rate_max * (1. + 1e-9)
                    && s.1.rate.abs() <= c.el.rate_max * (1. + 1e-9)
            );
        }
    }
}

/// Random states over all three cases and the borderlines: each plan
/// ends at the safe angle at rest at the computed time, within alpha_x.
#[test]
fn safing_from_random_states() {
    let c = Config::example().check().unwrap();
    let mut r = TestRng::new(7);
    let mut cases = [0usize; 4];
    for p in [
        AccelProfile::Constant,
        AccelProfile::SineBell,
        AccelProfile::Versine,
    ] {
        for _ in 0..3000 {
            let s = MirrorState {
                az: r.range(-50_000., 50_000.),
                el: r.range(-50_000., 50_000.),
                az_rate: r.range(-20_000., 20_000.),
                el_rate: r.range(-20_000., 20_000.),
            };
            let plan = SafingPlan::from_state(s, r.range(0., 10.), &c, p).unwrap();
            cases[usize::from(plan.az.case.number())] += 1;
            check_plan(&plan, &c, p);
        }
    }
    assert!(
        // Case 2 (toward the safe angle, too fast to stop) is the rarest.
        cases[1] > 500 && cases[2] > 50 && cases[3] > 500,
        "{cases:?}"
    );
}

/// The memo says case 3's second half has the limiting acceleration;
/// with half-intervals of t_d, Eqs. 1–3 give both halves below alpha_x
/// (docs/hirdls.md, "Choices where the HIRDLS memo is silent").
#[test]
fn case_3_second_half_is_below_alpha_x() {
    let c = Config::example().check().unwrap();
    let ax = c.az.safing_accel;
    let mut r = TestRng::new(3);
    for _ in 0..1000 {
        let az = r.range(1000., 40_000.);
        // Moving toward 0 slowly enough to stop in time: case 3.
        let w = -r.range(0.01, 0.99) * (2. * ax * az).sqrt();
        let s = MirrorState {
            az,
            az_rate: w,
            ..Default::default()
        };
        let p = SafingPlan::from_state(s, 0., &c, AccelProfile::Constant).unwrap();
        assert_eq!(p.az.case, SafingCase::StopsInTime);
        assert!(
            p.az.accel_second.abs() < ax && p.az.accel_first.abs() < ax,
            "{p:?}"
        );
    }
    let s = MirrorState {
        az: 10_000.,
        az_rate: -5000.,
        ..Default::default()
    };
    let p = SafingPlan::from_state(s, 0., &c, AccelProfile::Constant).unwrap();
    assert_relative_eq!(p.az.accel_first, -33_750., max_relative = 1e-12);
    assert_relative_eq!(p.az.accel_second, 45_000., max_relative = 1e-12);
}

#[test]
fn borderlines() {
    let c = Config::example().check().unwrap();
    let ax = c.az.safing_accel;
    for p in [AccelProfile::Constant, AccelProfile::Versine] {
        // At rest at the safe angles: nothing to do.
        let plan = SafingPlan::from_state(MirrorState::default(), 1.0, &c, p).unwrap();
        assert_eq!(plan.interval, 0.);
        check_plan(&plan, &c, p);
        // At rest elsewhere: accelerate, then decelerate, h = sqrt(d/ax).
        let plan = SafingPlan::from_state(
            MirrorState {
                az: 4000.,
                ..Default::default()
            },
            0.,
            &c,
            p,
        )
        .unwrap();
        assert_relative_eq!(
            plan.az.half,
            (4000. / (ax / p.peak_factor())).sqrt(),
            max_relative = 1e-12
        );
        check_plan(&plan, &c, p);
        // Moving at exactly the right speed to stop at the safe angle.
        let ae = ax / p.peak_factor();
        let w: f64 = 3000.;
        let d = w * w / (2. * ae);
        let plan = SafingPlan::from_state(
            MirrorState {
                az: -d,
                az_rate: w,
                ..Default::default()
            },
            0.,
            &c,
            p,
        )
        .unwrap();
        assert_eq!(plan.az.case, SafingCase::TooFast);
        assert_relative_eq!(plan.az.half, w / ae, max_relative = 1e-12);
        assert_relative_eq!(plan.az.accel_second, 0., epsilon = 1e-6 * ae);
        check_plan(&plan, &c, p);
        // At the safe angle but moving: overshoot and come back (case 2).
        let plan = SafingPlan::from_state(
            MirrorState {
                el_rate: -500.,
                ..Default::default()
            },
            0.,
            &c,
            p,
        )
        .unwrap();
        assert_eq!(plan.el.case, SafingCase::TooFast);
        check_plan(&plan, &c, p);
    }
}

#[test]
fn interval_is_lengthened_for_the_rate_limit() {
    let mut c = Config::example();
    c.az.rate_max = 2000.;
    let c = c.check().unwrap();
    // From rest 3000 away: h = sqrt(3000/1e5), dt = 0.346 s, and the
    // mid-point rate 2*3000/dt = 17,300 would pass 2000.
    let from =
        |s, c: &CheckedConfig| SafingPlan::from_state(s, 0., c, AccelProfile::Constant).unwrap();
    let plan = from(
        MirrorState {
            az: 3000.,
            ..Default::default()
        },
        &c,
    );
    assert!(plan.extended && plan.speed_limit_met);
    // The shortest that meets it: |w_m| = 2*3000/dt = 2000 exactly.
    assert_relative_eq!(plan.interval, 3., max_relative = 1e-12);
    check_plan(&plan, &c, AccelProfile::Constant);
    // An initial rate above the limit cannot be helped.
    let plan = from(
        MirrorState {
            az_rate: 5000.,
            ..Default::default()
        },
        &c,
    );
    assert!(!plan.speed_limit_met);
    // Needing more than 10x: capped, and reported.
    let mut raw = *c;
    raw.az.rate_max = 10.;
    let c = raw.check().unwrap();
    let plan = from(
        MirrorState {
            az: 40_000.,
            ..Default::default()
        },
        &c,
    );
    assert!(plan.extended && !plan.speed_limit_met);
    let base = 2. * (40_000. / c.az.safing_accel).sqrt();
    assert_relative_eq!(plan.interval, 10. * base, max_relative = 1e-12);
}

/// Alternative 3 is alternative 2 when the commanded |accel| on either
/// axis is above the threshold, else alternative 1; each starts from the
/// table's own state at its start time.
#[test]
fn alternative_3_finishes_only_above_the_threshold() {
    let c = Config::example().check().unwrap();
    let csv = "dt,az,el,az_rate,el_rate\n1,1000,200,500,0\n0.4,1500,0,0,0\n2,-3000,800,0,100\n";
    let mut r = TestRng::new(31);
    let (mut finished, mut at_once) = (0, 0);
    for p in [
        AccelProfile::Constant,
        AccelProfile::SineBell,
        AccelProfile::Versine,
    ] {
        let m = Motion::new(&ScanTable::from_csv(c.initial, csv).unwrap(), p);
        for _ in 0..500 {
            let t = r.range(-0.5, 4.);
            let thr = r.range(0., 20_000.);
            let a = SafingPlan::when(&m, t, &c, SafingStart::Threshold(thr)).unwrap();
            let big = [MirrorAxis::Az, MirrorAxis::El]
                .iter()
                .any(|&x| m.eval(x, t).accel.abs() > thr);
            let alt = if big {
                finished += 1;
                SafingStart::FinishHalf
            } else {
                at_once += 1;
                SafingStart::Immediately
            };
            assert_eq!(a, SafingPlan::when(&m, t, &c, alt).unwrap(), "{t} {thr}");
            let (az, el) = (
                m.eval(MirrorAxis::Az, a.start_time),
                m.eval(MirrorAxis::El, a.start_time),
            );
            assert_eq!((a.start.az, a.start.el_rate), (az.angle, el.rate));
            assert!(a.start_time >= t || t < 0.);
            check_plan(&a, &c, p);
        }
        // The extremes: a zero threshold finishes wherever the mirror
        // accelerates; an infinite one is refused, a huge one is (1).
        let t = 0.3;
        assert_eq!(
            SafingPlan::when(&m, t, &c, SafingStart::Threshold(0.)).unwrap(),
            SafingPlan::during(&m, t, &c).unwrap()
        );
        assert_eq!(
            SafingPlan::when(&m, t, &c, SafingStart::Threshold(1e300))
                .unwrap()
                .start_time,
            t
        );
        for bad in [f64::INFINITY, f64::NAN, -1.] {
            let e = SafingPlan::when(&m, t, &c, SafingStart::Threshold(bad)).unwrap_err();
            assert_eq!(e.to_string(), "threshold: must be finite and not negative");
        }
    }
    assert!(finished > 200 && at_once > 200, "{finished} {at_once}");
}

#[test]
fn release_behaviour_finishes_the_half_interval() {
    let c = Config::example().check().unwrap();
    let t = at_rest(vec![
        Entry {
            dt: 1.,
            az: 1000.,
            el: 200.,
            az_rate: 500.,
            el_rate: 0.,
        },
        Entry {
            dt: 0.4,
            az: 1500.,
            el: 0.,
            az_rate: 0.,
            el_rate: 0.,
        },
    ]);
    let m = Motion::new(&t, AccelProfile::SineBell);
    for (cmd, start) in [
        (0.0, 0.0),
        (0.2, 0.5),
        (0.5, 0.5),
        (0.51, 1.0),
        (1.1, 1.2),
        (1.3, 1.4),
        (3.0, 3.0),
    ] {
        let p = SafingPlan::during(&m, cmd, &c).unwrap();
        assert_relative_eq!(p.start_time, start, epsilon = 1e-12);
        // It starts from the table's state at that boundary, continuously.
        let (az, el) = (m.eval(MirrorAxis::Az, start), m.eval(MirrorAxis::El, start));
        assert_eq!(
            (p.start.az, p.start.az_rate, p.start.el, p.start.el_rate),
            (az.angle, az.rate, el.angle, el.rate)
        );
        check_plan(&p, &c, AccelProfile::SineBell);
    }
}
