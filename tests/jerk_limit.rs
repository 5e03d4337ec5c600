//! The jerk limit ([`Move::jerk_limit`]): the fastest whole multiple of
//! `dt` whose peak `|jerk|` is at most `j_max`, for the smooth profiles and
//! shaped axes; TylerA and TylerAC refuse it.
//!
//! What holds for every success, axis by axis, sampled densely from the
//! exact plan:
//!
//! - the peak `|jerk|` is at most `j_max` (to the rounding of the shape's
//!   jerk, `1e-9` relative), and the header's closed-form peak is the
//!   sampled one's bound;
//! - `T - dt` is refused as infeasible: `T` is the fastest;
//! - the motion ends on its target, within `v_max` and `a_max` (the same
//!   relative slack);
//! - with a limit the memo's motion keeps anyway, the trajectory is the
//!   memo's, bit for bit.

mod common;
use approx::assert_abs_diff_eq;
use common::{campaign_size, split_campaign, Rng};
use jm::shaper::{Design, Mode, Shaper};
use jm::{Code, ErrorKind, Generator, Move, Profile};
use std::f64::consts::PI;

const SMOOTH: [Profile; 4] = [
    Profile::TylerB,
    Profile::TylerC,
    Profile::SvH3,
    Profile::SvH4,
];

/// Samples per plan.
const SAMPLES: usize = 4000;

/// The relative slack on sampled values: the shapes' jerk, acceleration
/// and velocity are closed forms good to some ulps of their size.
const REL: f64 = 1e-9;

/// A random move of one axis: rest to rest, from and to a velocity, or
/// (TylerC) toward an accelerating end; limits over three decades.
fn random_move(rng: &mut Rng, profile: Profile) -> Move {
    let scale = 10f64.powf(rng.range(-2., 2.));
    let v_max = rng.range(0.2, 2.) * scale;
    let a_max = rng.range(0.1, 1.) * scale;
    let dp = rng.range(-5., 5.) * scale;
    let mut m = Move::new(0., dp, v_max, a_max);
    if rng.chance(0.5) {
        m = m.velocities(rng.range(-0.9, 0.9) * v_max, rng.range(-0.9, 0.9) * v_max);
    }
    if profile == Profile::TylerC && rng.chance(0.5) {
        m = m.final_accel(rng.range(-0.5, 0.5) * a_max);
    }
    // From a tenth to ten times the memo's own peak jerk at full speed.
    let j_scale = a_max * a_max / v_max;
    m.jerk_limit(j_scale * 10f64.powf(rng.range(-1.5, 1.)))
}

/// Every check of the module docs on one generator's fastest plan;
/// `false` where the request fails (it may be infeasible: a moving end
/// the memo's search finds no time for).
fn check(g: &Generator, moves: &[Move], dt: f64) -> bool {
    let plan = match g.plan() {
        Ok(p) => p,
        Err(e) => {
            assert!(e.is_infeasible(), "{g:?}: {e}");
            return false;
        }
    };
    let t = plan.duration();
    let traj = g.fastest().expect("the plan's table");
    assert_eq!(traj.duration(), t);
    for (i, m) in moves.iter().enumerate() {
        let j_max = m.j_max.unwrap();
        let mut peak: f64 = 0.;
        for k in 0..=SAMPLES {
            let s = plan.eval_axis(i, t * k as f64 / SAMPLES as f64).unwrap();
            peak = peak.max(s.j.abs());
            assert!(s.v.abs() <= m.v_max * (1. + REL), "{m:?}: v {}", s.v);
            assert!(s.a.abs() <= m.a_max * (1. + REL), "{m:?}: a {}", s.a);
        }
        assert!(
            peak <= j_max * (1. + REL),
            "{m:?}: sampled jerk {peak} > {j_max}"
        );
        let header = traj.axes()[i].header.peak_jerk;
        assert!(
            header <= j_max * (1. + 1e-12),
            "{m:?}: header jerk {header}"
        );
        assert!(
            peak <= header * (1. + REL),
            "{m:?}: {peak} > header {header}"
        );
        // Ends on the target (pf moved on where tf != 0).
        let end = plan.eval_axis(i, t).unwrap();
        let span = m.pf.abs().max(m.v_max * t).max(1e-300);
        approx::assert_abs_diff_eq!(end.p, traj.axes()[i].header.pf, epsilon = 1e-9 * span);
    }
    let before = g.with_duration(t - dt).unwrap_err();
    assert!(before.is_infeasible(), "{g:?}: T - dt: {before}");
    true
}

/// The campaign: 10^4 random moves by default (`JM_JERK_CAMPAIGN` sets
/// another count), one to three axes, over the smooth profiles. Some
/// random requests have no feasible time at all (a TylerC end accelerating
/// faster than the frame's mean acceleration lets it follow, a moving end
/// the memo's search finds no time for); the jerk limit must not add many
/// to those the memo's generator already refuses.
#[test]
fn random_jerk_limited_moves_keep_every_limit_and_are_the_fastest() {
    let total = campaign_size("JM_JERK_CAMPAIGN", 10_000);
    let counts: Vec<(u64, u64)> = split_campaign(total, 0x4a65726b, |_, rng, range| {
        let (mut ok, mut memo_ok) = (0, 0);
        for _ in range {
            let profile = SMOOTH[rng.below(4)];
            let n = 1 + rng.below(3);
            let dt = 10f64.powf(rng.range(-3., -1.5));
            let moves: Vec<Move> = (0..n).map(|_| random_move(rng, profile)).collect();
            let g = Generator::new(profile, dt).axes(moves.clone());
            ok += u64::from(check(&g, &moves, dt));
            let memo = moves.iter().map(|m| Move {
                j_max: None,
                ..m.clone()
            });
            memo_ok += u64::from(Generator::new(profile, dt).axes(memo).plan().is_ok());
        }
        (ok, memo_ok)
    });
    let (solved, memo) = counts.iter().fold((0, 0), |s, c| (s.0 + c.0, s.1 + c.1));
    assert!(
        solved * 100 >= memo * 95,
        "{solved} solved, the memo's generator {memo}, of {total}"
    );
}

/// Moving targets (`tf != 0`) under a jerk limit.
#[test]
fn moving_targets_keep_the_jerk_limit() {
    let mut rng = Rng::new(0x6d6f7665);
    let mut solved = 0;
    for _ in 0..2_000 {
        let profile = SMOOTH[rng.below(4)];
        let mut m = random_move(&mut rng, profile);
        m.vf = rng.range(-0.3, 0.3) * m.v_max;
        m.af = 0.;
        let g = Generator::new(profile, 0.01)
            .target_time(rng.range(0.5, 5.))
            .axis(m.clone());
        solved += i32::from(check(&g, &[m], 0.01));
    }
    assert!(solved > 1_000, "{solved}");
}

/// A Posicast or shaped axis keeps the limit with its command, the
/// convolution of its inner move.
#[test]
fn shaped_axes_keep_the_jerk_limit() {
    let mut rng = Rng::new(0x73686170);
    for k in 0..300 {
        let profile = SMOOTH[rng.below(4)];
        let m = Move::new(0., rng.range(0.5, 5.), 0.67, 0.2).jerk_limit(rng.range(0.01, 0.3));
        let period = rng.range(0.2, 3.);
        let m = match k % 3 {
            0 => m.posicast(period, rng.range(0., 0.2)),
            1 => m.shaped(Shaper::design(Design::Zvd, Mode { period, zeta: 0.05 }).unwrap()),
            _ => m.shaped(Shaper::design(Design::Zv, Mode { period, zeta: 0. }).unwrap()),
        };
        assert!(check(
            &Generator::new(profile, 0.01).axis(m.clone()),
            &[m],
            0.01
        ));
    }
}

/// From rest to rest, with neither `v_max` nor `a_max` reached, the
/// regions meet with no coast and the jerk at the limit: each region lasts
/// `t` with `v2 = a t`, `a J_p/t = j_max` and `v2 t = dp`, so `T = 2 t =
/// 2 (J_p dp / j_max)^(1/3)`; the answer is its next multiple of `dt`.
#[test]
fn a_jerk_bound_step_takes_the_closed_form_time() {
    let factor = [
        (Profile::TylerB, 2. * PI),
        (Profile::TylerC, 2. * PI),
        (Profile::SvH3, 3f64.sqrt() * PI * PI / 2.),
        (Profile::SvH4, 2. * 3f64.sqrt() * PI),
    ];
    for (profile, jp) in factor {
        for (dp, j_max) in [(1., 0.05), (0.3, 0.02), (2.5, 0.01)] {
            let dt = 1e-3;
            let m = Move::new(0., dp, 0.67, 0.2).jerk_limit(j_max);
            let t = Generator::new(profile, dt).axis(m).fastest_time().unwrap();
            let exact = 2. * (jp * dp / j_max).cbrt();
            // The a_max and v_max of the answer are not reached.
            assert!(dp / exact * 2. < 0.67 && 2. * dp / (exact * exact / 4.) / 2. < 0.2);
            assert_eq!(
                (t / dt).round(),
                (exact / dt).ceil(),
                "{profile:?} {dp} {j_max}"
            );
        }
    }
}

/// A limit above the memo's own peak jerk changes nothing, bit for bit,
/// in all but a few cases with moving ends: there the limited search takes
/// its own family's first time, which can come before the memo's answer
/// (where the memo's search passed over a window of feasible times, memo
/// footnote 5, or where a region the jerk stretches covers the move when
/// the memo's region does not), faster and within the limit.
#[test]
fn a_limit_the_memo_keeps_changes_nothing() {
    let mut rng = Rng::new(0x6d656d6f);
    let (mut same, mut faster) = (0, 0);
    for _ in 0..3000 {
        let profile = SMOOTH[rng.below(4)];
        let m = random_move(&mut rng, profile);
        let memo = Move {
            j_max: None,
            ..m.clone()
        };
        let g = Generator::new(profile, 0.01).axis(memo.clone());
        let Ok(t) = g.fastest() else { continue };
        let peak = t.axes()[0].header.peak_jerk;
        let j_max = peak * 1.000001;
        let limited = Generator::new(profile, 0.01).axis(memo.jerk_limit(j_max));
        let l = limited.fastest().unwrap();
        if l == t {
            same += 1;
            continue;
        }
        faster += 1;
        assert!(l.duration() < t.duration(), "{m:?}");
        // A region the jerk sets peaks at j_max, to its rounding.
        assert!(
            l.axes()[0].header.peak_jerk <= j_max * (1. + 1e-12),
            "{m:?}"
        );
        // The first time of its own family.
        assert_eq!(limited.trial(l.duration() - 0.01), Ok(false), "{m:?}");
    }
    eprintln!("{same} as the memo's, {faster} faster");
    assert!(same > 2000 && faster * 100 < same, "{same} {faster}");
}

/// TylerA and TylerAC step their acceleration: a jerk limit on them is
/// refused, with its own code; a limit that is not positive and finite
/// is refused on every profile.
#[test]
fn unbounded_profiles_and_bad_limits_are_refused() {
    let m = Move::new(0., 1., 0.67, 0.2);
    for profile in [Profile::TylerA, Profile::TylerAC] {
        let g = Generator::new(profile, 0.01).axis(m.clone().jerk_limit(0.1));
        let e = g.fastest().unwrap_err();
        assert_eq!(e.kind(), ErrorKind::JerkUnbounded);
        assert_eq!(e.code(g.entry()), Code::LJerkProfileError);
        assert!(e.to_string().contains("jerk is unbounded"), "{e}");
        assert_eq!(
            g.fastest_time().unwrap_err().kind(),
            ErrorKind::JerkUnbounded
        );
    }
    for bad in [0., -1., f64::NAN, f64::INFINITY] {
        let g = Generator::new(Profile::TylerB, 0.01).axis(m.clone().jerk_limit(bad));
        let e = g.plan().unwrap_err();
        assert_eq!(
            (e.kind(), e.axis(), e.field()),
            (ErrorKind::BadJerkLimit, Some(0), Some("j_max"))
        );
        assert_eq!(e.code(g.entry()), Code::LNegJmaxError);
    }
    // Axis 1's bad limit is axis 1's.
    let g = Generator::new(Profile::SvH3, 0.01).axes([m.clone(), m.jerk_limit(-2.)]);
    assert_eq!(g.fastest().unwrap_err().axis(), Some(1));
}

/// A Posicast or shaped axis's header gives its command's own peak jerk,
/// the largest `|Σ w_i q'''(t + o_i)|`: no sample of 200,000 over the
/// motion passes it, and the largest comes within 1e-6 of it (the grid's
/// step is about 5e-5 s, so a sample misses the peak by at most the
/// jerk's curvature times 3e-10). Under a limit it keeps `j_max`, and
/// reaches it within what one step leaves.
#[test]
fn a_shaped_axis_reports_its_commands_peak_jerk() {
    let mode = Mode {
        period: 0.8,
        zeta: 0.05,
    };
    let shapers = [
        Shaper::design(Design::Zvd, mode).unwrap(),
        Shaper::from_impulses(&[0.0, 0.3, 0.6], &[1.0, -0.2, 1.0]).unwrap(),
    ];
    let step = Move::new(0.0, 1.0, 0.67, 0.2);
    let mut moves: Vec<Move> = shapers
        .iter()
        .map(|s| step.clone().shaped(s.clone()))
        .collect();
    moves.push(step.clone().posicast(0.8, 0.05));
    for profile in [Profile::TylerB, Profile::SvH3, Profile::SvH4] {
        for m in &moves {
            for j_max in [None, Some(0.05)] {
                let mut m = m.clone();
                m.j_max = j_max;
                let g = Generator::new(profile, 0.01).axis(m.clone());
                let plan = g.plan().unwrap();
                let peak = plan.peak_jerk(0).unwrap();
                assert_eq!(g.fastest().unwrap().axes()[0].header.peak_jerk, peak);
                let t = plan.duration();
                let n = 200_000;
                let sampled = (0..=n)
                    .map(|k| plan.eval_axis(0, t * k as f64 / n as f64).unwrap().j.abs())
                    .fold(0.0, f64::max);
                assert!(
                    sampled <= peak * (1. + 1e-12),
                    "{profile:?} {m:?}: {sampled} {peak}"
                );
                assert!(
                    peak - sampled <= 1e-6 * peak,
                    "{profile:?} {m:?}: {sampled} {peak}"
                );
                if let Some(j) = j_max {
                    assert!(peak <= j * (1. + REL), "{profile:?} {m:?}: {peak}");
                    // As docs/limits.md gives them: 0.997 to 0.99995 of
                    // the limit, the fastest step's (a step of 0.01 in
                    // about 10 s moves a jerk-bound peak by about 0.3%).
                    let r = peak / j;
                    assert!(r >= 0.997, "{profile:?} {m:?}: {r}");
                    // And a step less is refused.
                    assert!(g.with_duration(t - 0.01).unwrap_err().is_infeasible());
                }
            }
        }
    }
    // The docs' example: TylerB with the impulses 1, -0.2, 1 takes
    // 10.34 s (holding the inner move to j_max/gain alone, 0.05/1.22 with
    // the amplitudes normalised to sum 1, took 11.32 s).
    let m = step.shaped(shapers[1].clone()).jerk_limit(0.05);
    let t = Generator::new(Profile::TylerB, 0.01)
        .axis(m)
        .fastest_time()
        .unwrap();
    assert_abs_diff_eq!(t, 10.34, epsilon = 1e-9);
}

/// A shaper of many impulses (800 here, from 7^4 = 2,401 allowed) gives
/// as its peak jerk the sound bound, the sum of the impulses' magnitudes
/// times the inner move's peak, rather than a search over its 3,200
/// pieces: it still bounds every sample of the command's jerk, and keeps
/// `j_max`.
#[test]
fn many_impulses_give_the_bound() {
    let times: Vec<f64> = (0..800).map(|i| 0.001 * i as f64).collect();
    let amps: Vec<f64> = (0..800).map(|i| 1.0 + (i % 7) as f64).collect();
    let shaper = Shaper::from_impulses(&times, &amps).unwrap();
    for j_max in [None, Some(0.05)] {
        let mut m = Move::new(0.0, 1.0, 0.67, 0.2).shaped(shaper.clone());
        m.j_max = j_max;
        let plan = Generator::new(Profile::TylerB, 0.01)
            .axis(m)
            .plan()
            .unwrap();
        let peak = plan.peak_jerk(0).unwrap();
        let t = plan.duration();
        let sampled = (0..=5_000)
            .map(|k| plan.eval_axis(0, t * k as f64 / 5_000.).unwrap().j.abs())
            .fold(0.0, f64::max);
        assert!(sampled <= peak && peak.is_finite(), "{sampled} {peak}");
        if let Some(j) = j_max {
            // The inner move is held to j_max/gain (gain 1 here), which
            // its jerk reaches: the bound is j_max itself, while the
            // command's own peak, the impulses spreading it, is lower.
            assert!((peak - j).abs() <= REL * j, "{peak}");
            assert!(sampled < 0.99 * j, "{sampled}");
        }
    }
}

/// With moving ends the feasible times can open in a short window just
/// past the candidate fastest time (memo footnote 5): where the
/// candidate's own step is infeasible, the next steps are tried in turn,
/// so that the window is taken rather than passed over by the doubling
/// search. On each of these moves every earlier step is infeasible, and
/// the window (of 3 steps, or 1) ends long before the next one opens
/// (past step 300, or at 192 and 166).
#[test]
fn a_short_window_past_the_candidate_is_taken() {
    for (profile, v0, dp, vf, j_max, dt, first, len, next) in [
        (
            Profile::TylerB,
            -0.5275,
            -0.9433,
            -0.67,
            0.8603,
            0.01,
            157,
            3,
            300,
        ),
        (
            Profile::SvH3,
            0.4094,
            2.0876,
            0.6099,
            0.1665,
            0.1,
            43,
            1,
            192,
        ),
        (Profile::TylerB, 0.67, 1.964, 0.368, 0.1725, 0.1, 40, 1, 166),
    ] {
        let m = Move::new(0.0, dp, 0.67, 0.2)
            .velocities(v0, vf)
            .jerk_limit(j_max);
        let g = Generator::new(profile, dt).axis(m);
        let t = g.fastest_time().unwrap();
        assert_eq!((t / dt).round() as usize, first, "{profile:?}");
        for k in 1..next {
            let window = (first..first + len).contains(&k);
            assert_eq!(g.trial(k as f64 * dt), Ok(window), "{profile:?} {k}");
        }
    }
}

/// Where the candidate's stretch of feasible times ends before its own
/// step (here a lone time, or a window narrower than a step), and the next
/// stretch begins more than 16 steps on, the next stretch's start is found
/// from the roots of the no-coast distance, not by the doubling search,
/// which passed over it: each time is the first feasible step (every
/// earlier step is tried), where the doubling search gave 12.92 s, 34.22 s
/// and 48.82 s, and with position limits refused the move.
#[test]
fn the_next_stretch_past_the_candidates_is_found() {
    let cases = [
        (
            Profile::SvH3,
            0.02,
            (-0.2015101936243141, -0.05661214932396346),
            -0.9693072312234916,
            (0.24044923706619054, 0.274958550602918, 0.024397619806870757),
            None,
            7.94,
        ),
        (
            Profile::TylerB,
            0.01,
            (0.180241732422569, 0.2846641664419091),
            2.3653705955013815,
            (0.5126563599953046, 0.2412770697525241, 0.007057136776769186),
            None,
            10.33,
        ),
        (
            Profile::TylerB,
            0.02,
            (-0.5214310341493876, -0.24222618682278294),
            -7.8230016999266025,
            (
                0.5332783746116838,
                0.08007611100910646,
                0.004788821889192837,
            ),
            None,
            21.2,
        ),
        (
            Profile::SvH4,
            0.001,
            (0.5317804337620476, 0.15950441013944788),
            2.928066879322505,
            (0.8053832306572711, 0.12103100258024059, 0.11911453797363207),
            Some((-0.07282711627813784, 3.000893995600643)),
            8.411,
        ),
    ];
    for (profile, dt, (v0, vf), dp, (v_max, a_max, j_max), limits, time) in cases {
        let mut m = Move::new(0.0, dp, v_max, a_max)
            .velocities(v0, vf)
            .jerk_limit(j_max);
        if let Some((lo, hi)) = limits {
            m = m.position_limits(lo, hi);
        }
        let g = Generator::new(profile, dt).axis(m.clone());
        let t = g.fastest_time().unwrap();
        assert_abs_diff_eq!(t, time, epsilon = 1e-9);
        let n = (t / dt).round() as usize;
        for k in 1..n {
            assert_eq!(g.trial(k as f64 * dt), Ok(false), "{profile:?} {k}");
        }
        assert_eq!(g.trial(t), Ok(true));
        assert!(check(&g, &[m], dt), "{profile:?}");
    }
}

/// The search for a shaped axis's inner limit spends at most 2^14 terms
/// on each command's peak: past that (here 24 impulses 0.05 s apart on the
/// 1° step) the inner move is held to `j_max/gain`, so the axis takes the
/// plain move's jerk-limited time plus the shaper's duration (the inner
/// move's own time, a whole number of steps) and its command stays below
/// the limit; within it (12 impulses) the search finds a shorter time
/// whose command comes within 0.2% of the limit.
#[test]
fn a_long_shaper_is_held_to_the_bound() {
    let m = Move::new(0.0, 1.0, 0.67, 0.2).jerk_limit(0.05);
    let plain = Generator::new(Profile::TylerB, 0.01)
        .axis(m.clone())
        .fastest_time()
        .unwrap();
    let shaper = |n: usize| {
        let times: Vec<f64> = (0..n).map(|i| 0.05 * i as f64).collect();
        let amps: Vec<f64> = (0..n).map(|i| if i % 5 == 2 { 0.5 } else { 1.0 }).collect();
        Shaper::from_impulses(&times, &amps).unwrap()
    };
    let shaped = |n: usize| {
        let g = Generator::new(Profile::TylerB, 0.01).axis(m.clone().shaped(shaper(n)));
        let plan = g.plan().unwrap();
        (plan.duration(), plan.peak_jerk(0).unwrap())
    };
    let (t, peak) = shaped(24);
    assert_abs_diff_eq!(t, plain + shaper(24).duration(), epsilon = 1e-9);
    assert!(peak < 0.95 * 0.05, "{peak}");
    let (t, peak) = shaped(12);
    assert!(t < plain + shaper(12).duration() - 0.05, "{t}");
    assert!(peak > 0.998 * 0.05 && peak <= 0.05 * (1. + REL), "{peak}");
}

/// A shaped axis's feasible times under a jerk limit need not form one
/// stretch even rest to rest: here (a reviewer's case) every step from
/// 3.20 s to 3.42 s keeps the command within `j_max`, 3.43 s to 3.70 s do
/// not, and the stretch that holds the time with the inner move held to
/// `j_max/gain` begins at 3.71 s. The search doubles up from the memo's own
/// time as well, and finds the earlier stretch's start.
#[test]
fn an_earlier_stretch_of_feasible_times_is_found() {
    let shaper = Shaper::from_impulses(
        &[0.0, 0.8027497207563947, 1.6054994415127894],
        &[0.2743115738473863, 0.49887210069041465, 0.226816325462199],
    )
    .unwrap();
    let m = Move::new(
        0.0,
        0.28342031319508837,
        1.3810383699126343,
        1.1991627168282961,
    )
    .jerk_limit(1.8646509589323674)
    .shaped(shaper);
    let g = Generator::new(Profile::SvH4, 0.01).axis(m.clone());
    let t = g.fastest_time().unwrap();
    assert!(t <= 3.2 + 1e-9, "{t}");
    assert!(check(&g, &[m], 0.01));
    for k in [3.2, 3.3, 3.42] {
        assert!(g.with_duration(k).is_ok(), "{k}");
    }
    assert!(g.with_duration(3.5).unwrap_err().is_infeasible());
}

/// A speed limit far above every speed a move reaches (1e9, as a caller
/// might write for none) changes nothing: the fastest time is the one
/// under a limit of 1, with and without position limits that hold the
/// path to the span of its ends. On both moves the feasible times begin
/// with a short stretch (3.84 s to 4.59 s, and 2.96 s to 3.52 s), far
/// from the next (9.70 s, and 29.64 s): the first is the answer.
#[test]
fn a_far_speed_limit_changes_nothing() {
    for (v0, vf, dp, a_max, j_max, first) in [
        (
            0.14174869900299825,
            0.41129594897978095,
            1.1057138437427754,
            0.1541565167663655,
            0.38013619611602173,
            3.84,
        ),
        (
            0.47993703828654577,
            0.4356658799383719,
            1.4560306491743953,
            0.11041623446380189,
            0.21243928473471188,
            2.96,
        ),
    ] {
        let m = |v_max: f64| {
            Move::new(0.0, dp, v_max, a_max)
                .velocities(v0, vf)
                .jerk_limit(j_max)
        };
        for v_max in [1.0, 1e9] {
            let g = Generator::new(Profile::TylerB, 0.01).axis(m(v_max));
            let t = g.fastest_time().unwrap();
            assert_abs_diff_eq!(t, first, epsilon = 1e-9);
            assert_eq!(g.trial(first - 0.01), Ok(false), "{v_max}");
            let held =
                Generator::new(Profile::TylerB, 0.01).axis(m(v_max).position_limits(0.0, dp));
            let t = held.fastest_time();
            assert!(t.is_ok_and(|t| (t - first).abs() < 1e-9), "{v_max}: {t:?}");
        }
    }
}
