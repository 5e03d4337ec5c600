//! Position limits ([`Move::position_limits`]): the fastest plan that keeps
//! the path within `[p_min, p_max]`, or a refusal, never a success outside.
//!
//! # What is checked
//!
//! - The motivating case: TylerB from 0.6 deg/s toward a target 1 deg
//!   away overshoots to 2.12 at its fastest; held below 2 it is longer,
//!   stays below 2 and arrives; below its stopping distance (1.8) it is
//!   refused, about `v0`.
//! - A seeded campaign over all six profiles: random starts and targets,
//!   velocities, states (`a0`, some outside `v_max`), accelerating and
//!   moving targets, Posicast and shapers (one with negative impulses),
//!   a second axis, and limits around `p0` and `pf`, some tight (a limit on
//!   the start or the target itself). Every request either succeeds, and
//!   then its plan and its table, sampled densely over `[0, T]`, stay
//!   within the limits to `1e-9` of their span, or is refused with
//!   `OutsidePositionLimits` (or `BadPositionLimits`), or fails as the
//!   same request without limits does. A refusal about `v0` is confirmed
//!   by brute force: without limits, the plan at each of 60 times from the
//!   fastest on, sampled, passes the limit.
//! - The range ([`Plan::position_range`]) holds every sampled position,
//!   and for a plain axis (with or without a lead-in) it is within
//!   `A h²/8` of the sampled extremes, `A` the largest `|a|` and `h` the
//!   grid step: the most a sample can miss a smooth extreme by.
//! - Limits wide enough to hold the fastest plan change nothing: the
//!   trajectory is the one without limits, bit for bit.
//! - A jerk-limited single axis from a moving start: the fastest time
//!   alone (which keeps a plan whose every motion keeps its velocity's
//!   sign, or whose one motion's range is inside, without planning it) is
//!   the time of the plan, whose path, sampled, stays within the limits
//!   to `1e-9` of their span.

mod common;

use common::Rng;
use jm::shaper::{Design, Mode, Shaper};
use jm::{ErrorKind, Generator, Move, Plan, Profile, Trajectory};

/// The smallest and largest of `f` on `n` intervals of `[0, t]` (and
/// their ends).
fn sampled(t: f64, n: usize, f: impl Fn(f64) -> f64) -> (f64, f64) {
    (0..=n).fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), i| {
        let x = f(t * i as f64 / n as f64);
        (lo.min(x), hi.max(x))
    })
}

/// Axis `i` of a plan and of a table sampled on `n` intervals of `[0, T]`.
fn sample_both(plan: &Plan, traj: &Trajectory, i: usize, n: usize) -> [(f64, f64); 2] {
    let t = plan.duration();
    [
        sampled(t, n, |x| plan.eval_axis(i, x).unwrap().p),
        sampled(t, n, |x| traj.eval_axis(i, x).unwrap().p),
    ]
}

fn step() -> Move {
    Move::new(0.0, 1.0, 0.67, 0.2)
}

#[test]
fn tyler_b_from_speed_overshoots_and_the_limits_hold_it() {
    let m = step().velocities(0.6, 0.0);
    let free = Generator::new(Profile::TylerB, 0.01).axis(m.clone());
    let plan = free.plan().unwrap();
    let (_, hi) = sampled(plan.duration(), 20_000, |t| plan.eval_axis(0, t).unwrap().p);
    assert!(hi > 2.12, "the fastest plan overshoots: {hi}");

    let kept = Generator::new(Profile::TylerB, 0.01).axis(m.clone().position_limits(-0.5, 2.0));
    let (plan, traj) = (kept.plan().unwrap(), kept.fastest().unwrap());
    assert_eq!(kept.fastest_time().unwrap(), plan.duration());
    assert_eq!(traj.duration(), plan.duration());
    assert!(plan.duration() > free.fastest_time().unwrap());
    for (lo, hi) in sample_both(&plan, &traj, 0, 20_000) {
        assert!(lo >= -0.5 && hi <= 2.0 + 1e-9 * 2.5, "{lo} {hi}");
    }
    let (lo, hi) = plan.position_range(0).unwrap();
    assert!(lo == 0.0 && hi <= 2.0, "{lo} {hi}");
    let end = plan.eval_axis(0, plan.duration()).unwrap();
    assert!((end.p - 1.0).abs() < 1e-12 && end.v.abs() < 1e-12);
    // Each faster time leaves the limits (the search took the first inside),
    // and a given time is held to them too.
    let t0 = free.fastest_time().unwrap();
    let steps = ((plan.duration() - t0) / 0.01).round() as usize;
    for k in 0..steps {
        let t = ((t0 / 0.01).round() + k as f64) * 0.01;
        let e = kept.with_duration(t).unwrap_err();
        assert_eq!(
            (e.kind(), e.field()),
            (ErrorKind::OutsidePositionLimits, Some("t_total"))
        );
        assert!(kept.plan_with_duration(t).is_err());
        assert_eq!(kept.trial(t), Ok(false));
    }
    assert_eq!(kept.trial(plan.duration()), Ok(true));
    let again = kept.with_duration(plan.duration()).unwrap();
    assert!(again.axes()[0].positions() == traj.axes()[0].positions());

    // 1.2 is below where braking at TylerB's mean acceleration (0.1) stops
    // it, 0.6²/0.2 = 1.8: refused, about v0, whatever the timing.
    let short = Generator::new(Profile::TylerB, 0.01).axis(m.position_limits(-0.5, 1.2));
    for e in [
        short.fastest().unwrap_err(),
        short.plan().unwrap_err(),
        short.fastest_time().unwrap_err(),
        short.with_duration(30.0).unwrap_err(),
        short.plan_with_duration(30.0).unwrap_err(),
    ] {
        assert_eq!(
            (e.kind(), e.axis(), e.field(), e.value()),
            (
                ErrorKind::OutsidePositionLimits,
                Some(0),
                Some("v0"),
                Some(0.6)
            )
        );
    }
    assert_eq!(
        short.fastest().unwrap_err().code(jm::Entry::Calc),
        jm::Code::LOutsideError
    );
}

/// Two axes run at one time: the limited axis's longer plan sets it, and
/// the other axis (no limits) is planned at that time too.
#[test]
fn the_common_time_keeps_the_limited_axis_inside() {
    let limited = step().velocities(0.6, 0.0).position_limits(-0.5, 2.0);
    let other = Move::new(0.0, 3.0, 0.67, 0.2);
    let g = Generator::new(Profile::TylerB, 0.02).axes([other.clone(), limited.clone()]);
    let alone = Generator::new(Profile::TylerB, 0.02)
        .axis(limited)
        .fastest_time()
        .unwrap();
    let other_t = Generator::new(Profile::TylerB, 0.02)
        .axis(other)
        .fastest_time()
        .unwrap();
    let (plan, traj) = (g.plan().unwrap(), g.fastest().unwrap());
    assert!(plan.duration() >= alone.max(other_t) - 1e-9);
    for (lo, hi) in sample_both(&plan, &traj, 1, 20_000) {
        assert!(lo >= -0.5 && hi <= 2.0 + 2.5e-9, "{lo} {hi}");
    }
    let end = traj.eval(plan.duration()).unwrap();
    assert!((end[0].p - 3.0).abs() < 1e-9 && (end[1].p - 1.0).abs() < 1e-9);
}

/// A moving target that leaves the limits before the axis can meet it is
/// refused, about the target.
#[test]
fn a_moving_target_outside_the_limits_is_refused() {
    // At 1 at tf = 1 s, moving on at 0.05: past 1.2 from T = 5 s on, and
    // the axis needs 7 s or so to get there.
    let m = step().velocities(0.0, 0.05).position_limits(-1.0, 1.2);
    let g = Generator::new(Profile::TylerB, 0.01)
        .target_time(1.0)
        .axis(m);
    let e = g.fastest().unwrap_err();
    assert_eq!(
        (e.kind(), e.axis(), e.field()),
        (ErrorKind::OutsidePositionLimits, Some(0), Some("pf"))
    );
    assert!(e.value().unwrap() > 1.2, "{e}");
    let e = g.with_duration(10.0).unwrap_err();
    assert_eq!(
        (e.kind(), e.field()),
        (ErrorKind::OutsidePositionLimits, Some("pf"))
    );
    assert!((e.value().unwrap() - 1.45).abs() < 1e-12, "{e}");
}

/// Negative impulses widen the shaped axis's bound by `N R`, so a
/// rest-to-rest move whose limits are its own ends is refused with such a
/// shaper, and kept with a positive one.
#[test]
fn negative_impulses_need_a_margin() {
    let neg = Shaper::from_impulses(&[0.0, 0.3, 0.6], &[1.0, -0.2, 1.0]).unwrap();
    let zvd = Shaper::design(
        Design::Zvd,
        Mode {
            period: 0.6,
            zeta: 0.0,
        },
    )
    .unwrap();
    let tight = |s: Shaper| {
        Generator::new(Profile::TylerB, 0.01).axis(step().shaped(s).position_limits(0.0, 1.0))
    };
    let e = tight(neg.clone()).fastest().unwrap_err();
    assert_eq!(
        (e.kind(), e.axis(), e.field()),
        (ErrorKind::OutsidePositionLimits, Some(0), None)
    );
    let g = tight(zvd);
    let (plan, traj) = (g.plan().unwrap(), g.fastest().unwrap());
    for (lo, hi) in sample_both(&plan, &traj, 0, 20_000) {
        assert!(lo >= -1e-9 && hi <= 1.0 + 1e-9, "{lo} {hi}");
    }
    // With room for the widening (N = 0.2/1.8 of the inner range 1), it is kept.
    let roomy =
        Generator::new(Profile::TylerB, 0.01).axis(step().shaped(neg).position_limits(-0.12, 1.12));
    let (plan, traj) = (roomy.plan().unwrap(), roomy.fastest().unwrap());
    let (lo, hi) = plan.position_range(0).unwrap();
    assert!(
        (lo + 1.0 / 9.0).abs() < 1e-12 && (hi - 10.0 / 9.0).abs() < 1e-12,
        "{lo} {hi}"
    );
    for (slo, shi) in sample_both(&plan, &traj, 0, 20_000) {
        assert!(slo >= lo - 1e-9 && shi <= hi + 1e-9, "{slo} {shi}");
    }
}

/// One random request of the campaign.
struct Case {
    g: Generator,
    free: Generator,
    profile: Profile,
    dt: f64,
    tf: f64,
    moves: Vec<Move>,
    /// The largest |a| the axes' plans reach.
    a_bound: f64,
}

fn random_move(r: &mut Rng, profile: Profile, moving: bool, shaped: bool) -> Move {
    let v_max = r.range(0.3, 1.5);
    let a_max = r.range(0.1, 1.0);
    let p0 = r.range(-3.0, 3.0);
    let mut pf = r.range(-3.0, 3.0);
    if (pf - p0).abs() < 0.01 {
        pf = p0 + 0.5;
    }
    let state = !shaped && r.chance(0.35);
    let v0_max = if state && r.chance(0.3) { 1.3 } else { 0.95 };
    let v0 = if r.chance(0.2) {
        0.0
    } else {
        r.range(-v0_max, v0_max) * v_max
    };
    let vf = if r.chance(0.4) || moving {
        0.0
    } else {
        r.range(-0.5, 0.5) * v_max
    };
    let vf = if moving {
        r.range(-0.05, 0.05) * v_max
    } else {
        vf
    };
    let af = if profile.accelerated_frame() && r.chance(0.5) {
        r.range(-0.1, 0.1) * a_max
    } else {
        0.0
    };
    let mut m = Move::new(p0, pf, v_max, a_max)
        .velocities(v0, vf)
        .final_accel(af);
    if state {
        m = m.initial_accel(r.range(-1.2, 1.2) * a_max);
    }
    if shaped {
        let period = r.range(0.3, 2.0);
        m = match r.below(3) {
            0 => m.posicast(period, r.range(0.0, 0.2)),
            1 => m.shaped(Shaper::design(Design::Zvd, Mode { period, zeta: 0.05 }).unwrap()),
            _ => m.shaped(Shaper::from_impulses(&[0.0, 0.3, 0.6], &[1.0, -0.2, 1.0]).unwrap()),
        };
    }
    // Limits around p0 and pf: each side tight (on the nearer end itself)
    // a quarter of the time, else up to twice the move past it.
    let d = (pf - p0).abs();
    let mut margin = || {
        if r.chance(0.25) {
            0.0
        } else {
            r.range(0.0, 2.0) * d * r.range(0.0, 1.0)
        }
    };
    let (lo, hi) = (p0.min(pf) - margin(), p0.max(pf) + margin());
    // A jerk limit on a third of the smooth axes, binding on most: it
    // lengthens the quickest stop.
    if profile.smooth() && r.chance(0.3) {
        m = m.jerk_limit(a_max * a_max / v_max * 10f64.powf(r.range(-1.5, 0.5)));
    }
    m.position_limits(lo, hi)
}

fn random_case(r: &mut Rng) -> Case {
    let profile = Profile::ALL[r.below(6)];
    let dt = [0.01, 0.02, 0.05][r.below(3)];
    let moving = r.chance(0.1);
    let shaped = r.chance(0.25);
    let mut axes = vec![random_move(r, profile, moving, shaped)];
    if r.chance(0.2) {
        let mut m = random_move(r, profile, moving, false);
        if r.chance(0.5) {
            m.p_limits = None;
        }
        axes.push(m);
    }
    let tf = if moving { r.range(1.0, 8.0) } else { 0.0 };
    if !moving && !profile.accelerated_frame() {
        for m in &mut axes {
            m.af = 0.0;
        }
    }
    let a_bound = axes
        .iter()
        .map(|m| m.a_max.max(m.a0.unwrap_or(0.0).abs()))
        .fold(0.0, f64::max);
    let g = Generator::new(profile, dt)
        .target_time(tf)
        .axes(axes.clone());
    let free = Generator::new(profile, dt)
        .target_time(tf)
        .axes(axes.iter().cloned().map(|mut m| {
            m.p_limits = None;
            m
        }));
    Case {
        g,
        free,
        profile,
        dt,
        tf,
        moves: axes,
        a_bound,
    }
}

#[test]
fn a_seeded_campaign_never_succeeds_outside_the_limits() {
    let mut r = Rng::new(0x9051_7104);
    let n_cases = 1200;
    let n = 3000;
    let (mut ok, mut lengthened, mut by_stop, mut other_refusal, mut failed_anyway) =
        (0, 0, 0, 0, 0);
    let mut profiles_ok = std::collections::HashSet::new();
    for case_no in 0..n_cases {
        let c = random_case(&mut r);
        match c.g.plan() {
            Ok(plan) => {
                let traj = c.g.fastest().unwrap();
                let t = plan.duration();
                assert_eq!(traj.duration(), t, "case {case_no}");
                assert_eq!(c.g.fastest_time().unwrap(), t, "case {case_no}");
                ok += 1;
                profiles_ok.insert(c.profile);
                if let Ok(t_free) = c.free.fastest_time() {
                    assert!(t >= t_free - 1e-9, "case {case_no}");
                    if t > t_free + 1e-9 {
                        lengthened += 1;
                    }
                }
                let h = t / n as f64;
                for i in 0..plan.n_axes() {
                    let [sp, st] = sample_both(&plan, &traj, i, n);
                    let (lo, hi) = plan.position_range(i).unwrap();
                    let scale = lo.abs().max(hi.abs()).max(1.0);
                    let tol = 1e-12 * scale;
                    assert!(
                        lo - tol <= sp.0 && sp.1 <= hi + tol,
                        "case {case_no} axis {i}: {lo} {hi} {sp:?}"
                    );
                    let mv = &c.moves[i];
                    if matches!(mv.cancel, jm::Cancel::None) {
                        let near = c.a_bound * h * h / 8.0 + tol;
                        assert!(
                            sp.0 - lo <= near && hi - sp.1 <= near,
                            "case {case_no} axis {i}: range {lo} {hi}, sampled {sp:?}, near {near}"
                        );
                    }
                    if let Some((p_min, p_max)) = mv.p_limits {
                        let span_tol = 1e-9 * (p_max - p_min);
                        let fit = table_fit_bound(&plan, i, c.profile, c.dt, c.a_bound);
                        for (what, (slo, shi), tol) in
                            [("plan", sp, span_tol), ("table", st, span_tol.max(fit))]
                        {
                            assert!(
                                slo >= p_min - tol && shi <= p_max + tol,
                                "case {case_no} axis {i}: the {what} [{slo}, {shi}] is outside [{p_min}, {p_max}], range [{lo}, {hi}]: {mv:?} {:?} T {t}", c.profile
                            );
                        }
                    }
                }
                // Limits wide enough for the fastest plan change nothing.
                if let (Ok(free_traj), true) = (c.free.fastest(), case_no % 5 == 0) {
                    let wide = widen(&c, 10.0);
                    if let Ok(w) = wide.fastest() {
                        if w.duration() == free_traj.duration() {
                            assert!(w == free_traj, "case {case_no}");
                        }
                    }
                }
            }
            Err(e) => match e.kind() {
                ErrorKind::OutsidePositionLimits => {
                    if e.field() == Some("v0") {
                        by_stop += 1;
                        confirm_stop_refusal(&c, e.axis().unwrap(), case_no);
                    } else {
                        other_refusal += 1;
                    }
                    // The other timings refuse it too (the quickest stop is
                    // checked first, so these are quick).
                    if e.field() == Some("v0") {
                        assert_eq!(c.g.fastest().unwrap_err(), e, "case {case_no}");
                        assert_eq!(c.g.fastest_time().unwrap_err(), e, "case {case_no}");
                    }
                }
                ErrorKind::BadPositionLimits => other_refusal += 1,
                _ => {
                    assert!(
                        c.free.plan().is_err(),
                        "case {case_no}: {e} only with limits"
                    );
                    failed_anyway += 1;
                }
            },
        }
    }
    eprintln!(
        "{ok} kept ({lengthened} lengthened), {by_stop} refused by the quickest stop, \
         {other_refusal} otherwise refused, {failed_anyway} failed without limits too"
    );
    assert_eq!(profiles_ok.len(), 6);
    assert!(
        ok > 400 && lengthened > 20 && by_stop > 100 && other_refusal > 100,
        "too few of a kind"
    );
}

/// The most the table of axis `i` may stray from its plan: each segment
/// is the parabola through the plan at its start, middle and end, so the
/// error `e` vanishes at three points `h = dt/2` apart and `|e'''|` is the
/// plan's `|jerk|` `J`: `|e| <= J h³ max|s(s-1)(s-2)|/6 = J h³/(9√3)`
/// (`J` sampled on a grid ten times finer than the table, and taken 1.5
/// times over for what the grid misses). TylerA and TylerAC step their
/// acceleration inside a segment: there `e` vanishes at two points `h`
/// apart with `|e''| <= 2A`, so `|e| <= A h²/4`.
fn table_fit_bound(plan: &Plan, i: usize, profile: Profile, dt: f64, a_bound: f64) -> f64 {
    let h = dt / 2.0;
    if !profile.smooth() {
        return a_bound * h * h / 4.0;
    }
    let t = plan.duration();
    let n = ((t / dt).ceil() as usize * 10).max(100);
    let (lo, hi) = sampled(t, n, |x| plan.eval_axis(i, x).unwrap().j);
    let j = lo.abs().max(hi.abs()) * 1.5;
    j * h * h * h / (9.0 * 3f64.sqrt())
}

/// The same request with every limit `k` times as far from the move.
fn widen(c: &Case, k: f64) -> Generator {
    let axes = c.moves.iter().cloned().map(|mut m| {
        if let Some((lo, hi)) = m.p_limits {
            let (a, b) = (m.p0.min(m.pf), m.p0.max(m.pf));
            let w = (b - a).max(1.0) * k;
            m.p_limits = Some((lo.min(a - w), hi.max(b + w)));
        }
        m
    });
    Generator::new(c.profile, c.dt).target_time(c.tf).axes(axes)
}

/// A refusal about `v0` is real: without the limits, the plan at each of
/// 60 times (the fastest and the next 39 steps, then up to 20 times longer)
/// either cannot be made or, sampled, passes a limit (a shaped axis: its
/// range's bound passes one, the rule such an axis is held to).
fn confirm_stop_refusal(c: &Case, i: usize, case_no: usize) {
    let Ok(t0) = c.free.fastest_time() else {
        return;
    };
    let mv = &c.moves[i];
    let (p_min, p_max) = mv.p_limits.unwrap();
    let dt = c.dt;
    let n0 = (t0 / dt).round();
    let times = (0..40)
        .map(|k| n0 + k as f64)
        .chain((1..=20).map(|k| (n0 * (1.0 + k as f64)).round()));
    for steps in times {
        let t = steps * dt;
        let Ok(plan) = c.free.plan_with_duration(t) else {
            continue;
        };
        // A shaped axis is held to its range's bound (the inner move's range
        // over the convolution's reads), not to its exact range.
        let (lo, hi) = if matches!(c.moves[i].cancel, jm::Cancel::None) {
            // The whole motion, and its first 4 s (a lead-in) finer.
            let (a, b) = sampled(t, 4000, |x| plan.eval_axis(i, x).unwrap().p);
            let (c, d) = sampled(t.min(4.0), 8000, |x| plan.eval_axis(i, x).unwrap().p);
            (a.min(c), b.max(d))
        } else {
            plan.position_range(i).unwrap()
        };
        assert!(
            lo < p_min || hi > p_max,
            "case {case_no}: at {t} the plan stays in [{p_min}, {p_max}]: [{lo}, {hi}]: {:?} {:?} tf {}", c.moves[i], c.profile, c.tf
        );
    }
}

/// A jerk limit lengthens the quickest stop: from 0.3 toward `p_max`, with
/// the target behind, TylerB (mean acceleration 0.1) stops within 0.45 at
/// its acceleration, but a region of `j_max` 0.002 braking by `u` lasts
/// `sqrt(2π u/0.002)`: braking to rest (u = 0.3) covers `0.15 sqrt(300π)
/// = 4.605`, and braking harder, on to a coast the other way, about 2.5%
/// less. A limit at 3 is refused about v0 at once; one at 4.56, short of
/// the direct stop but past the harder one, is kept, by a plan that
/// brakes past rest.
#[test]
fn a_jerk_limit_lengthens_the_quickest_stop() {
    let m = Move::new(0.0, -1.0, 0.8, 0.2)
        .velocities(0.3, 0.0)
        .jerk_limit(0.002);
    let direct = 0.15 * (300.0 * std::f64::consts::PI).sqrt();
    assert!((direct - 4.605).abs() < 1e-3);
    let at = |p_max: f64| {
        Generator::new(Profile::TylerB, 0.01).axis(m.clone().position_limits(-2.0, p_max))
    };
    let e = at(3.0).fastest_time().unwrap_err();
    assert_eq!(
        (e.kind(), e.field(), e.value()),
        (ErrorKind::OutsidePositionLimits, Some("v0"), Some(0.3))
    );
    // Without position limits, no plan at any of a thousand times from
    // the fastest stays below 3.
    let free = Generator::new(Profile::TylerB, 0.01).axis(m.clone());
    let t0 = free.fastest_time().unwrap();
    for k in 0..1000 {
        let t = t0 + 0.1 * k as f64;
        if let Ok(plan) = free.plan_with_duration((t / 0.01).round() * 0.01) {
            assert!(plan.position_range(0).unwrap().1 > 3.0, "{t}");
        }
    }
    let kept = at(4.56);
    let plan = kept.plan().unwrap();
    let (lo, hi) = plan.position_range(0).unwrap();
    assert!(lo >= -2.0 && hi <= 4.56 && hi > 4.4, "{lo} {hi}");
    assert!(hi < direct);
    let end = plan.eval_axis(0, plan.duration()).unwrap();
    assert!((end.p + 1.0).abs() < 1e-12 && end.v.abs() < 1e-12);
}

/// A bound on one side only (the other `±∞`): the path keeps that side,
/// and the answer is the one a finite bound beyond reach on the other side
/// gives (10^6 times the move's reach past its farther end), the same
/// time or the same refusal: an infinite side is no limit, and the finite
/// one is checked to the same tolerance of its own scale.
#[test]
fn a_bound_on_one_side_is_kept_as_a_far_one_would_be() {
    let mut r = Rng::new(0x0e5e_51de);
    let (mut kept, mut lengthened, mut refused) = (0, 0, 0);
    for case_no in 0..800 {
        let c = random_case(&mut r);
        let upper = r.chance(0.5);
        let one_sided = |far: Option<f64>| {
            let axes: Vec<Move> = c
                .moves
                .iter()
                .map(|m| {
                    let mut m = m.clone();
                    if let Some((lo, hi)) = m.p_limits {
                        let reach = (m.pf - m.p0).abs().max(hi - lo).max(1.0);
                        m.p_limits = Some(if upper {
                            (
                                far.map_or(f64::NEG_INFINITY, |k| m.p0.min(m.pf) - k * reach),
                                hi,
                            )
                        } else {
                            (
                                lo,
                                far.map_or(f64::INFINITY, |k| m.p0.max(m.pf) + k * reach),
                            )
                        });
                    }
                    m
                })
                .collect();
            let g = Generator::new(c.profile, c.dt)
                .target_time(c.tf)
                .axes(axes.clone());
            (g, axes)
        };
        let ((g, moves), (far, _)) = (one_sided(None), one_sided(Some(1e6)));
        match (g.plan(), far.plan()) {
            (Ok(plan), Ok(far_plan)) => {
                let t = plan.duration();
                assert_eq!(t, far_plan.duration(), "case {case_no}");
                kept += 1;
                if c.free.fastest_time().is_ok_and(|f| t > f + 1e-9) {
                    lengthened += 1;
                }
                let traj = g.fastest().unwrap();
                for (i, m) in moves.iter().enumerate() {
                    let Some((p_min, p_max)) = m.p_limits else {
                        continue;
                    };
                    // The bound's own scale: its distance to the farther end.
                    let bound = if upper { p_max } else { p_min };
                    let reach = (bound - m.p0).abs().max((bound - m.pf).abs());
                    let [sp, _] = sample_both(&plan, &traj, i, 3000);
                    let tol = 1e-9 * reach.max(1e-300);
                    assert!(
                        sp.0 >= p_min - tol && sp.1 <= p_max + tol,
                        "case {case_no} axis {i}: [{}, {}] outside [{p_min}, {p_max}]",
                        sp.0,
                        sp.1
                    );
                }
            }
            (Err(e), Err(far_e)) => {
                assert_eq!(
                    (e.kind(), e.field(), e.axis()),
                    (far_e.kind(), far_e.field(), far_e.axis()),
                    "case {case_no}"
                );
                refused += 1;
            }
            (a, b) => panic!(
                "case {case_no}: {:?} against {:?}",
                a.map(|p| p.duration()),
                b.map(|p| p.duration())
            ),
        }
    }
    eprintln!("{kept} kept ({lengthened} lengthened), {refused} refused");
    assert!(
        kept > 300 && lengthened > 10 && refused > 30,
        "too few of a kind"
    );
}

/// A bound's rounding tolerance comes from the positions its own check
/// involves: a far finite bound on the other side (`-1e14`, `-1e300`, the
/// largest double) holds the near one as an infinite side does, and an
/// offset of 1e12 from a 1-unit move does not let a real overshoot pass.
#[test]
fn a_far_bound_does_not_loosen_the_near_one() {
    let fast = |p0: f64, lo: f64, hi: f64| {
        let m = Move::new(p0, p0 + 1.0, 0.67, 0.2).velocities(0.6, 0.0);
        Generator::new(Profile::TylerB, 0.01).axis(m.position_limits(lo, hi))
    };
    let one_sided = fast(0.0, f64::NEG_INFINITY, 2.0).plan().unwrap();
    for lo in [-1e3, -1e14, -1e300, -f64::MAX] {
        let plan = fast(0.0, lo, 2.0).plan().unwrap();
        assert_eq!(plan.duration(), one_sided.duration(), "{lo}");
        assert!(plan.position_range(0).unwrap().1 <= 2.0, "{lo}");
    }
    // Unlimited, the path passes 2.12 at 11.66 s; held below 2, longer.
    assert!(one_sided.duration() > 11.66 + 0.5);
    // The same 1 unit from 1e12 (positions a ulp of 1.2e-4 apart): the
    // path stays within some ulps of the bound, not 0.0134 past it.
    let (p0, ulp) = (1e12, 1e12f64.next_up() - 1e12);
    let plan = fast(p0, p0 - 1.0, p0 + 2.0).plan().unwrap();
    let (_, hi) = plan.position_range(0).unwrap();
    assert!(hi <= p0 + 2.0 + 8.0 * ulp, "{} past", hi - (p0 + 2.0));
}

/// A start moving away from a target behind it must turn back, whatever
/// velocity it ends with: where its quickest stop passes a limit it is
/// refused at once about `v0`, as a target at rest is.
#[test]
fn a_target_behind_the_start_needs_its_stop() {
    let m = Move::new(0.0, 1.0, 0.67, 0.2)
        .velocities(-0.5, -0.2)
        .position_limits(0.0, f64::INFINITY);
    let e = Generator::new(Profile::TylerB, 0.01)
        .axis(m.clone())
        .fastest_time()
        .unwrap_err();
    assert_eq!(
        (e.kind(), e.field()),
        (ErrorKind::OutsidePositionLimits, Some("v0"))
    );
    // With room to stop (1.25 at TylerB's mean acceleration, 0.1), a plan.
    let roomy = m.position_limits(-1.5, f64::INFINITY);
    let plan = Generator::new(Profile::TylerB, 0.01)
        .axis(roomy)
        .plan()
        .unwrap();
    assert!(plan.position_range(0).unwrap().0 >= -1.5);
}

/// The fastest time of a jerk-limited single axis from a moving start, by
/// itself, is the plan's, and that plan stays inside: over every smooth
/// profile, starts toward the target and away from it, end velocities of
/// either sign, and limits from tight to loose.
#[test]
fn the_fastest_time_alone_is_the_plans_within_the_limits() {
    let mut r = Rng::new(0x0f_a5_71);
    let (mut ok, mut refused) = (0, 0);
    for _ in 0..3000 {
        let profile = [
            Profile::TylerB,
            Profile::TylerC,
            Profile::SvH3,
            Profile::SvH4,
        ][r.below(4)];
        let v_max = r.range(0.1, 1.0);
        let a_max = r.range(0.05, 0.5);
        let d = 10f64.powf(r.range(-1.5, 1.5)) * if r.chance(0.5) { 1.0 } else { -1.0 };
        let v0 = r.range(-0.9, 0.9) * v_max;
        let vf = if r.chance(0.6) {
            0.0
        } else {
            r.range(-0.5, 0.5) * v_max
        };
        let j = a_max * a_max / v_max * 10f64.powf(r.range(-1.0, 1.0));
        let (lo, hi) = (d.min(0.0), d.max(0.0));
        let (below, above) = (d.abs() * r.range(0.0, 0.6), d.abs() * r.range(0.0, 0.6));
        let dt = [0.02, 0.01, 0.001][r.below(3)];
        let m = Move::new(0.0, d, v_max, a_max)
            .velocities(v0, vf)
            .jerk_limit(j)
            .position_limits(lo - below, hi + above);
        let g = Generator::new(profile, dt).axis(m);
        match (g.fastest_time(), g.plan()) {
            (Ok(t), Ok(plan)) => {
                ok += 1;
                assert_eq!(t, plan.duration(), "{g:?}");
                let (p_lo, p_hi) = sampled(t, 4000, |x| plan.eval_axis(0, x).unwrap().p);
                let span = hi + above - (lo - below);
                assert!(
                    p_lo >= lo - below - 1e-9 * span && p_hi <= hi + above + 1e-9 * span,
                    "{g:?}: {p_lo} {p_hi}"
                );
            }
            (Err(a), Err(b)) => {
                refused += 1;
                assert_eq!(a.kind(), b.kind(), "{g:?}");
            }
            (a, b) => panic!("{g:?}: {a:?} against {:?}", b.map(|p| p.duration())),
        }
    }
    // About half are refused: a start away from a tight limit cannot stop.
    assert!(ok > 1400 && refused > 900, "{ok} {refused}");
}
