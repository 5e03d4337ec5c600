//! The limits combined: position limits with each sync mode and a fine
//! `dt`, a jerk limit from a state, a phase-synchronised axis that stands
//! still. Each case is one a user meets by combining features that are
//! tested one at a time elsewhere.

use jm::{Generator, Move, Profile, Sync};

/// The path's sampled extremes and peak |jerk| of axis `i` of a plan.
fn sampled(plan: &jm::Plan, i: usize) -> (f64, f64, f64) {
    let t = plan.duration();
    let (mut lo, mut hi, mut jerk) = (f64::INFINITY, f64::NEG_INFINITY, 0f64);
    for k in 0..=20_000 {
        let s = plan.eval_axis(i, t * f64::from(k) / 20_000.).unwrap();
        (lo, hi, jerk) = (lo.min(s.p), hi.max(s.p), jerk.max(s.j.abs()));
    }
    (lo, hi, jerk)
}

/// From 0.6 toward 1 the fastest TylerB plan passes 2.12: with each axis
/// at its own time (`Sync::None`) the limited axis still keeps its
/// limits, at the time it would take alone, and `fastest_time` is the
/// plan's.
#[test]
fn each_axis_at_its_own_time_keeps_its_position_limits() {
    let fast = Move::new(0., 1., 0.67, 0.2).velocities(0.6, 0.);
    let limited = fast.clone().position_limits(-0.5, 2.0);
    let alone = Generator::new(Profile::TylerB, 0.01).axis(limited.clone());
    let g = Generator::new(Profile::TylerB, 0.01)
        .sync(Sync::None)
        .axes([limited, Move::new(0., 0.2, 0.67, 0.2)]);
    let plan = g.plan().unwrap();
    let (_, hi, _) = sampled(&plan, 0);
    assert!(hi <= 2.0, "{hi}");
    assert_eq!(plan.axis_duration(0), Some(alone.fastest_time().unwrap()));
    assert_eq!(g.fastest_time().unwrap(), plan.duration());
    assert_eq!(g.fastest().unwrap().duration(), plan.duration());
    // Without the limits the same axis passes 2.12 at its own time.
    let free = Generator::new(Profile::TylerB, 0.01)
        .sync(Sync::None)
        .axes([fast, Move::new(0., 0.2, 0.67, 0.2)]);
    assert!(sampled(&free.plan().unwrap(), 0).1 > 2.12);
    // A start that cannot stop in time is refused with each axis on its own
    // too, about that axis.
    let hopeless = Move::new(0., 1., 0.67, 0.2)
        .velocities(0.6, 0.)
        .position_limits(-0.5, 1.2);
    let e = Generator::new(Profile::TylerB, 0.01)
        .sync(Sync::None)
        .axes([Move::new(0., 0.2, 0.67, 0.2), hopeless])
        .plan()
        .unwrap_err();
    assert_eq!(
        (e.kind(), e.axis()),
        (jm::ErrorKind::OutsidePositionLimits, Some(1))
    );
}

/// The lengthening search counts doubling steps up to 2^53 steps, so a
/// fine `dt` finds the same plan a coarse one does (at 1e-5 it takes about
/// 60,000 steps more than the fastest time without limits).
#[test]
fn a_fine_dt_lengthens_as_a_coarse_one_does() {
    let m = Move::new(0., 1., 0.67, 0.2)
        .velocities(0.6, 0.)
        .position_limits(-0.5, 2.0);
    let coarse = Generator::new(Profile::TylerB, 1e-3)
        .axis(m.clone())
        .plan()
        .unwrap();
    let fine = Generator::new(Profile::TylerB, 1e-5)
        .axis(m)
        .plan()
        .unwrap();
    assert!(
        (fine.duration() - coarse.duration()).abs() <= 1e-3,
        "{} {}",
        fine.duration(),
        coarse.duration()
    );
    assert!(fine.position_range(0).unwrap().1 <= 2.0);
}

/// Where the normalised move of a phase-synchronised request has no plan
/// within the position limits but each axis alone has one, the axes share
/// their time as with `Sync::Time`, and the header says so.
#[test]
fn phase_falls_back_to_time_where_the_line_has_no_plan() {
    let axes = [
        Move::new(0., 1., 0.67, 0.2)
            .velocities(0.3, 0.)
            .position_limits(-0.5, 1.5),
        Move::new(0., 1., 0.67, 0.05)
            .velocities(0.3, 0.)
            .position_limits(-0.5, 10.),
    ];
    let time = Generator::new(Profile::TylerB, 0.01)
        .axes(axes.clone())
        .fastest()
        .unwrap();
    let phase = Generator::new(Profile::TylerB, 0.01)
        .sync(Sync::Phase)
        .axes(axes)
        .fastest()
        .unwrap();
    assert_eq!(phase.header().sync, Sync::Time);
    assert_eq!(phase, time);
}

/// A phase-synchronised axis that stands still has no jerk: 0, for TylerA
/// too (whose moving axes' jerk is infinite), in the header and the plan.
#[test]
fn a_still_axis_on_the_line_has_no_jerk() {
    for profile in [Profile::TylerA, Profile::TylerB] {
        let g = Generator::new(profile, 0.01)
            .sync(Sync::Phase)
            .axes([Move::new(0., 1., 0.67, 0.2), Move::new(5., 5., 0.67, 0.2)]);
        assert_eq!(g.plan().unwrap().peak_jerk(1).unwrap(), 0.);
        assert_eq!(g.fastest().unwrap().axes()[1].header.peak_jerk, 0.);
    }
}

/// From a state above `v_max` the lead-in brakes back within the jerk
/// limit (its shorter blend is lengthened for its own plateau), and the
/// whole plan keeps it.
#[test]
fn braking_from_above_v_max_keeps_the_jerk_limit() {
    for profile in [Profile::TylerB, Profile::SvH3, Profile::SvH4] {
        let m = Move::new(0., 5., 0.67, 0.2)
            .velocities(0.7, 0.)
            .initial_accel(0.)
            .jerk_limit(0.05);
        let plan = Generator::new(profile, 0.01).axis(m).plan().unwrap();
        let (_, _, jerk) = sampled(&plan, 0);
        assert!(jerk <= 0.05 * (1. + 1e-9), "{profile:?}: {jerk}");
        assert!(plan.peak_jerk(0).unwrap() <= 0.05 * (1. + 1e-12));
    }
}

/// From a state whose acceleration cannot be brought back to 0 within
/// `j_max` before the velocity passes `v_max` (0.19 at 0.6 of 0.67: within
/// 0.05 the blend takes 6 s and gains 0.57), the lead-in keeps `v_max`
/// with a shorter blend; its jerk then passes `j_max`, and the header says
/// by how much (the docs state this exception).
#[test]
fn a_state_that_cannot_keep_both_keeps_v_max_and_reports_its_jerk() {
    let m = Move::new(0., 5., 0.67, 0.2)
        .velocities(0.6, 0.)
        .initial_accel(0.19)
        .jerk_limit(0.05);
    let plan = Generator::new(Profile::TylerB, 0.01)
        .axis(m)
        .plan()
        .unwrap();
    let t = plan.duration();
    let top = (0..=20_000)
        .map(|k| {
            plan.eval_axis(0, t * f64::from(k) / 20_000.)
                .unwrap()
                .v
                .abs()
        })
        .fold(0., f64::max);
    assert!(top <= 0.67 * (1. + 1e-9), "{top}");
    let (_, _, jerk) = sampled(&plan, 0);
    let header = plan.peak_jerk(0).unwrap();
    assert!(header > 0.05 && jerk <= header * (1. + 1e-9) && jerk > 0.99 * header);
}

/// With each axis at its own time (`Sync::None`) a shorter axis follows
/// its target after its own end, until the slowest axis ends: toward 0.2
/// at 0.1 units/s, it drifts on by 0.1 times the difference of the times.
/// Its limits hold over that stretch too: where the drift would pass them
/// the request is refused, about `pf`, with the drifted target's position
/// at the table's end; where they leave room, the table stays inside them
/// to its end. Time-synchronised, the same axis arrives with the slowest
/// and never drifts, so the tight limits are kept.
#[test]
fn a_shorter_axis_drifting_on_keeps_its_limits() {
    let long = Move::new(0., 10., 0.67, 0.2);
    let short = Move::new(0., 0.2, 0.67, 0.2).velocities(0., 0.1);
    let each = |p_max: f64| {
        Generator::new(Profile::TylerB, 0.01)
            .sync(Sync::None)
            .axes([long.clone(), short.clone().position_limits(-1., p_max)])
    };
    let free = Generator::new(Profile::TylerB, 0.01)
        .sync(Sync::None)
        .axes([long.clone(), short.clone()])
        .plan()
        .unwrap();
    let (t_long, t_short) = (
        free.axis_duration(0).unwrap(),
        free.axis_duration(1).unwrap(),
    );
    assert!(t_long > t_short + 5.);
    let drifted = 0.2 + 0.1 * (t_long - t_short);
    let e = each(0.3).fastest().unwrap_err();
    assert_eq!(
        (e.kind(), e.axis(), e.field()),
        (jm::ErrorKind::OutsidePositionLimits, Some(1), Some("pf"))
    );
    assert!((e.value().unwrap() - drifted).abs() < 1e-9, "{e}");
    assert_eq!(each(0.3).plan().unwrap_err(), e);
    assert_eq!(each(0.3).fastest_time().unwrap_err(), e);
    let wide = each(drifted + 0.01).fastest().unwrap();
    let p = wide.axes()[1].positions();
    assert!(p.iter().all(|&x| x <= drifted + 0.01), "{:?}", p.last());
    let end = each(drifted + 0.01)
        .plan()
        .unwrap()
        .eval_axis(1, t_long)
        .unwrap();
    assert!((end.p - drifted).abs() < 1e-9 && (end.v - 0.1).abs() < 1e-12);
    let time = Generator::new(Profile::TylerB, 0.01)
        .axes([long.clone(), short.clone().position_limits(-1., 0.3)])
        .fastest()
        .unwrap();
    assert!(time.axes()[1].positions().iter().all(|&x| x <= 0.3));
}
