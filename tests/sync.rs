//! How the axes of a request share their time (`Sync`): phase
//! synchronisation keeps every axis on the straight line from the start to
//! the target in joint space, each axis within its own limits and ending on
//! its own target, never faster than time synchronisation; where the states
//! do not allow a line it is time synchronisation, bit for bit. `Sync::None`
//! runs each axis at its own fastest time and holds a shorter axis's end.
//!
//! The random campaigns are seeded (`common::Rng`), over every profile, 2
//! to 6 axes, rest to rest and start and end velocities along the move.

mod common;
use approx::assert_abs_diff_eq;
use common::Rng;
use jm::shaper::{Design, Shaper};
use jm::{Generator, Mode, Move, Profile, Sync, Trajectory};

/// The distance of the point `p` from the line `p0 + s·dp` (any `s`).
fn off_line(p: &[f64], p0: &[f64], dp: &[f64]) -> f64 {
    let d: Vec<f64> = p.iter().zip(p0).map(|(p, p0)| p - p0).collect();
    let norm2: f64 = dp.iter().map(|x| x * x).sum();
    let s = d.iter().zip(dp).map(|(d, dp)| d * dp).sum::<f64>() / norm2;
    d.iter()
        .zip(dp)
        .map(|(d, dp)| (d - s * dp).powi(2))
        .sum::<f64>()
        .sqrt()
}

/// The Euclidean length of the move in joint space.
fn norm(dp: &[f64]) -> f64 {
    dp.iter().map(|x| x * x).sum::<f64>().sqrt()
}

/// The largest distance from the line over `samples` times in `[0, T]`
/// (both ends included) of the table's evaluation and, if given, the
/// plan's.
fn worst_off_line(t: &Trajectory, plan: Option<&jm::Plan>, moves: &[Move], samples: usize) -> f64 {
    let p0: Vec<f64> = moves.iter().map(|m| m.p0).collect();
    let dp: Vec<f64> = moves.iter().map(|m| m.pf - m.p0).collect();
    let mut worst: f64 = 0.;
    for k in 0..=samples {
        let time = t.duration() * k as f64 / samples as f64;
        let at: Vec<f64> = t.eval(time).unwrap().iter().map(|e| e.p).collect();
        worst = worst.max(off_line(&at, &p0, &dp));
        if let Some(plan) = plan {
            let at: Vec<f64> = plan.eval(time).unwrap().iter().map(|e| e.p).collect();
            worst = worst.max(off_line(&at, &p0, &dp));
        }
    }
    worst
}

/// Whether two trajectories have the same columns, bit for bit.
fn same_tables(a: &Trajectory, b: &Trajectory) -> bool {
    a.axes().len() == b.axes().len()
        && a.axes().iter().zip(b.axes()).all(|(x, y)| {
            x.positions() == y.positions()
                && x.velocities() == y.velocities()
                && x.accelerations() == y.accelerations()
        })
}

/// Axis `i` of `plan` at 401 times over `[0, t_total]`.
fn samples(plan: &jm::Plan, i: usize, t_total: f64) -> impl Iterator<Item = jm::Pvaj> + '_ {
    (0..=400).map(move |k| plan.eval_axis(i, t_total * k as f64 / 400.0).unwrap())
}

/// A sample within its axis's `v_max` and `a_max`, to the rounding of
/// scaling the normalised move's limits back (1e-12 of them).
fn within_speed_and_accel(s: &jm::Pvaj, m: &Move, what: &str, i: usize) {
    assert!(
        s.v.abs() <= m.v_max * (1.0 + 1e-12),
        "{what} axis {i}: v {}",
        s.v
    );
    assert!(
        s.a.abs() <= m.a_max * (1.0 + 1e-12),
        "{what} axis {i}: a {}",
        s.a
    );
}

struct Case {
    profile: Profile,
    dt: f64,
    moves: Vec<Move>,
}

impl Case {
    fn generator(&self, sync: Sync) -> Generator {
        Generator::new(self.profile, self.dt)
            .axes(self.moves.iter().cloned())
            .sync(sync)
    }
}

/// 2 to 6 axes whose start and end velocities lie along the move (`c·Δp`,
/// one `c0` and one `cf` for every axis, within every axis's `v_max`), or
/// rest to rest; now and then an axis that stands still.
fn line_case(r: &mut Rng, rest: bool) -> Case {
    let profile = Profile::ALL[r.below(6)];
    let dt = [0.01, 0.02, 0.05, 0.1][r.below(4)];
    let n = 2 + r.below(5);
    let mut moves: Vec<Move> = (0..n)
        .map(|_| {
            let p0 = r.range(-10.0, 10.0);
            let dp = if r.chance(0.1) {
                0.0
            } else if r.chance(0.5) {
                r.range(0.1, 5.0)
            } else {
                -r.range(0.1, 5.0)
            };
            Move::new(p0, p0 + dp, r.range(0.2, 2.0), r.range(0.1, 1.0))
        })
        .collect();
    if moves.iter().all(|m| m.pf == m.p0) {
        moves[0].pf = moves[0].p0 + 1.0;
    }
    if !rest {
        let c_lim = moves
            .iter()
            .filter(|m| m.pf != m.p0)
            .map(|m| m.v_max / (m.pf - m.p0).abs())
            .fold(f64::INFINITY, f64::min);
        let (c0, cf) = (r.range(-0.5, 0.5) * c_lim, r.range(-0.3, 0.3) * c_lim);
        for m in &mut moves {
            let dp = m.pf - m.p0;
            (m.v0, m.vf) = (c0 * dp, cf * dp);
        }
    }
    Case { profile, dt, moves }
}

/// The phase-synchronised table and plan of random moves: one line (to
/// 1e-9 of the move's length: the scaled copies differ from it only by
/// the rounding of `p0 + r·s`), within each axis's limits, every axis
/// ending on its target, never faster than time synchronisation.
fn phase_campaign(seed: u64, rest: bool) {
    let mut r = Rng::new(seed);
    for case in 0..300 {
        let c = line_case(&mut r, rest);
        let g = c.generator(Sync::Phase);
        let t = g.fastest().unwrap();
        let plan = g.plan().unwrap();
        let what = format!("case {case} {:?} dt {} {:?}", c.profile, c.dt, c.moves);
        assert_eq!(t.header().sync, Sync::Phase, "{what}");
        assert_eq!(plan.sync(), Sync::Phase, "{what}");
        assert_eq!(plan.duration(), t.duration(), "{what}");
        assert_eq!(g.fastest_time().unwrap(), t.duration(), "{what}");
        assert_eq!(plan.table().unwrap(), t, "{what}");
        let t_total = t.duration();
        // The given time of the fastest: the same tables (no axis flagged).
        let fixed = g.with_duration(t_total).unwrap();
        assert_eq!(fixed.header(), t.header(), "{what}");
        assert!(same_tables(&fixed, &t), "{what}");
        assert_eq!(g.trial(t_total), Ok(true), "{what}");
        // Never faster than every axis at its own limits and profile.
        let t_time = c.generator(Sync::Time).fastest_time().unwrap();
        assert!(t_total >= t_time, "{what}: {t_total} < {t_time}");

        let dp: Vec<f64> = c.moves.iter().map(|m| m.pf - m.p0).collect();
        let worst = worst_off_line(&t, Some(&plan), &c.moves, 400);
        assert!(worst <= 1e-9 * norm(&dp), "{what}: {worst} off the line");

        let dt = c.dt;
        for (i, (m, ax)) in c.moves.iter().zip(t.axes()).enumerate() {
            // The plan is the motion itself: within the limits to the
            // rounding of scaling the normalised move's limits back.
            for s in samples(&plan, i, t_total) {
                within_speed_and_accel(&s, m, &what, i);
            }
            // The table, with the invariants test's slack: the rounding of a
            // second difference of positions of `scale` over dt², and a
            // parabola fit's V past v_max by at most a_max dt/3.
            let scale = 1.0 + m.p0.abs().max(m.pf.abs()) + 10.0 * m.v_max;
            let a_lim = m.a_max + 16.0 * f64::EPSILON * scale / (dt * dt);
            let v_lim = m.v_max + m.a_max * dt / 3.0 + 1e-9;
            let (p, v, a) = (ax.positions(), ax.velocities(), ax.accelerations());
            for j in 0..t.n_t() {
                assert!(a[j].abs() <= a_lim, "{what} axis {i} row {j}: A {}", a[j]);
                let v_end = v[j] + a[j] * dt;
                assert!(
                    v[j].abs().max(v_end.abs()) <= v_lim,
                    "{what} axis {i} row {j}"
                );
            }
            // The end: exactly the target, in the header, the table's
            // evaluation and the plan's; the last row's parabola to its
            // rounding.
            assert_eq!(ax.header.pf, m.pf, "{what} axis {i}");
            assert_eq!(t.eval_axis(i, t_total).unwrap().p, m.pf, "{what} axis {i}");
            assert_eq!(
                plan.eval_axis(i, t_total).unwrap().p,
                m.pf,
                "{what} axis {i}"
            );
            let last = t.n_t() - 1;
            let p_end = p[last] + v[last] * dt + a[last] * dt * dt / 2.0;
            assert!(
                (p_end - m.pf).abs() <= 1e-9 * scale,
                "{what} axis {i}: {p_end}"
            );
            assert_eq!(p[0], m.p0, "{what} axis {i}");
            assert_eq!(ax.header.duration, t_total, "{what} axis {i}");
            // An axis that does not move stands still.
            if m.pf == m.p0 {
                assert!(p.iter().all(|&x| x == m.p0), "{what} axis {i}");
                assert!(v.iter().chain(a).all(|&x| x == 0.0), "{what} axis {i}");
            }
        }
    }
}

#[test]
fn phase_rest_to_rest_stays_on_the_line() {
    phase_campaign(0x5_1ce, true);
}

#[test]
fn phase_with_velocities_along_the_move_stays_on_the_line() {
    phase_campaign(0x5_1cf, false);
}

/// Phase synchronisation under each axis's jerk limit and position
/// limits (smooth profiles; limits 2% to 50% of each move beyond its
/// ends): where it holds (the header says Phase), the path is on the line
/// to 1e-9 of the move's length, every axis keeps `v_max`, `a_max` (to
/// 1e-12 of them) and `j_max` (to 1e-9, the shapes' jerk) at 400 samples
/// of the exact plan, and its position limits to 1e-9 of their span, and
/// the time is never below time synchronisation's.
#[test]
fn phase_keeps_every_axis_jerk_and_position_limits() {
    let mut r = Rng::new(0x5_1d0);
    let smooth: Vec<Profile> = Profile::ALL.into_iter().filter(|p| p.smooth()).collect();
    let mut phased = 0;
    for case in 0..300 {
        let mut c = line_case(&mut r, case % 2 == 0);
        c.profile = smooth[r.below(smooth.len())];
        for m in &mut c.moves {
            let slack = (m.pf - m.p0).abs().max(0.1) * r.range(0.02, 0.5);
            let j = m.a_max * m.a_max / m.v_max * 10f64.powf(r.range(-1.0, 1.0));
            *m = m
                .clone()
                .jerk_limit(j)
                .position_limits(m.p0.min(m.pf) - slack, m.p0.max(m.pf) + slack);
        }
        let g = c.generator(Sync::Phase);
        let what = format!("case {case} {:?} dt {} {:?}", c.profile, c.dt, c.moves);
        let (Ok(plan), Ok(t_time)) = (g.plan(), c.generator(Sync::Time).fastest_time()) else {
            continue;
        };
        if plan.sync() != Sync::Phase {
            continue;
        }
        phased += 1;
        let t_total = plan.duration();
        assert!(t_total >= t_time, "{what}: {t_total} < {t_time}");
        let dp: Vec<f64> = c.moves.iter().map(|m| m.pf - m.p0).collect();
        let worst = worst_off_line(&g.fastest().unwrap(), Some(&plan), &c.moves, 400);
        assert!(worst <= 1e-9 * norm(&dp), "{what}: {worst} off the line");
        for (i, m) in c.moves.iter().enumerate() {
            let (lo, hi) = m.p_limits.unwrap();
            let tol = 1e-9 * (hi - lo);
            let j_max = m.j_max.unwrap();
            for s in samples(&plan, i, t_total) {
                within_speed_and_accel(&s, m, &what, i);
                assert!(
                    s.j.abs() <= j_max * (1.0 + 1e-9),
                    "{what} axis {i}: j {}",
                    s.j
                );
                assert!(
                    s.p >= lo - tol && s.p <= hi + tol,
                    "{what} axis {i}: p {}",
                    s.p
                );
            }
            assert!(
                plan.peak_jerk(i).unwrap() <= j_max * (1.0 + 1e-9),
                "{what} axis {i}"
            );
        }
    }
    // Most such requests keep the line.
    assert!(phased > 150, "{phased}");
}

/// A given time below the phase-synchronised fastest runs as time sync,
/// as the docs say: here (TylerB, Δp 1 within 1 and 0.2, Δp 2 within 0.3
/// and 1) the line's fastest time is 8.17 s and time sync's 7.27 s, and
/// 8.16 s gives a time-synchronised trajectory, whose header says so,
/// while `trial(8.16)` asks for the line and is false; a time below time
/// sync's fastest is infeasible.
#[test]
fn a_given_time_below_the_lines_runs_as_time_sync() {
    let g = Generator::new(Profile::TylerB, 0.01)
        .axes([Move::new(0.0, 1.0, 1.0, 0.2), Move::new(0.0, 2.0, 0.3, 1.0)])
        .sync(Sync::Phase);
    let time = g.clone().sync(Sync::Time);
    assert_abs_diff_eq!(g.fastest_time().unwrap(), 8.17, epsilon = 1e-9);
    assert_abs_diff_eq!(time.fastest_time().unwrap(), 7.27, epsilon = 1e-9);
    let t = g.with_duration(8.16).unwrap();
    assert_eq!(t.header().sync, Sync::Time);
    assert_eq!(g.trial(8.16), Ok(false));
    assert_eq!(time.trial(8.16), Ok(true));
    assert!(g.with_duration(7.26).unwrap_err().is_infeasible());
}

/// Where every axis moves by the same Δp within the same limits (from
/// different starts), the normalised move is each axis's own, so phase
/// synchronisation takes exactly time synchronisation's time, and the
/// axes are the same motion.
#[test]
fn equal_moves_take_the_time_of_time_sync() {
    let mut r = Rng::new(77);
    for case in 0..200 {
        let profile = Profile::ALL[r.below(6)];
        let dt = [0.01, 0.02, 0.05, 0.1][r.below(4)];
        let n = 2 + r.below(5);
        // A Δp of whole 64ths from whole-numbered starts: pf - p0 is Δp
        // exactly on every axis.
        let dp = (1.0 + r.below(320) as f64) / 64.0 * if r.chance(0.5) { 1.0 } else { -1.0 };
        let (v_max, a_max) = (r.range(0.2, 2.0), r.range(0.1, 1.0));
        let moves: Vec<Move> = (0..n)
            .map(|_| {
                let p0 = (r.below(21) as f64) - 10.0;
                Move::new(p0, p0 + dp, v_max, a_max)
            })
            .collect();
        let c = Case { profile, dt, moves };
        let phase = c.generator(Sync::Phase).fastest().unwrap();
        let time = c.generator(Sync::Time).fastest().unwrap();
        assert_eq!(phase.header().sync, Sync::Phase, "case {case}");
        assert_eq!(
            phase.duration(),
            time.duration(),
            "case {case} {profile:?} {dp}"
        );
        for (a, b) in phase.axes().iter().zip(time.axes()) {
            for (x, y) in a.positions().iter().zip(b.positions()) {
                assert!((x - y).abs() <= 1e-12 * (1.0 + y.abs()), "case {case}");
            }
        }
    }
}

/// Two axes, Δp = (1, 2), v_max = a_max = 1 each, TylerB. Normalised to
/// a move from 0 to 1, the limits are min(1/1, 1/2) = 1/2 for the velocity
/// and for the acceleration, both set by axis 1: the normalised move is
/// axis 1's own move scaled by 1/2, so the phase-synchronised time is that
/// of a single axis of Δp = 2 within 1 and 1. By hand: TylerB's mean
/// acceleration is half its peak, 0.5; from rest to rest without a coast
/// Δp = a_m T²/4, so T* = sqrt(4·2/0.5) = 4 s, where the peak speed
/// a_m T/2 = 1 just meets v_max; the fastest whole multiple of dt is
/// 4 s or one step more, at the boundary. Axis 0 is axis 1 halved, exactly
/// (a scale of 1/2 rounds nothing).
#[test]
fn phase_known_answer() {
    let dt = 0.01;
    let g = Generator::new(Profile::TylerB, dt)
        .axes([Move::new(0.0, 1.0, 1.0, 1.0), Move::new(0.0, 2.0, 1.0, 1.0)])
        .sync(Sync::Phase);
    let single = Generator::new(Profile::TylerB, dt).axis(Move::new(0.0, 2.0, 1.0, 1.0));
    let t = g.fastest().unwrap();
    let t_single = single.fastest_time().unwrap();
    assert_eq!(t.duration(), t_single);
    assert!(
        t_single >= 4.0 - 1e-9 && t_single <= 4.0 + dt + 1e-9,
        "{t_single}"
    );
    let one = single.fastest().unwrap();
    assert_eq!(t.axes()[1].positions(), one.axes()[0].positions());
    assert_eq!(t.axes()[1].accelerations(), one.axes()[0].accelerations());
    for (half, full) in t.axes()[0]
        .positions()
        .iter()
        .zip(one.axes()[0].positions())
    {
        assert_eq!(*half, 0.5 * full);
    }
    // Axis 1 sets the limits, and is flagged.
    assert!(!t.axes()[0].header.slowest && t.axes()[1].header.slowest);
    assert_eq!(t.axes()[0].header.a1, 0.5 * one.axes()[0].header.a1);
}

/// The reason for phase synchronisation: with every axis at the slowest
/// one's time but on its own three-region motion, a 3-axis move leaves the
/// line by a visible part of its length; phase-synchronised, it stays on
/// it.
#[test]
fn time_sync_leaves_the_line_phase_does_not() {
    let moves = [
        Move::new(0.0, 1.0, 1.0, 1.0),
        Move::new(0.0, 2.0, 1.0, 1.0),
        Move::new(0.0, -3.0, 1.0, 1.0),
    ];
    let dp = [1.0, 2.0, -3.0];
    for profile in Profile::ALL {
        let g = Generator::new(profile, 0.01).axes(moves.iter().cloned());
        let time = g.clone().sync(Sync::Time).fastest().unwrap();
        let phase = g.sync(Sync::Phase).fastest().unwrap();
        let off_time = worst_off_line(&time, None, &moves, 1000);
        let off_phase = worst_off_line(&phase, None, &moves, 1000);
        assert!(off_time > 1e-3 * norm(&dp), "{profile:?}: {off_time}");
        assert!(off_phase <= 1e-9 * norm(&dp), "{profile:?}: {off_phase}");
    }
}

/// Every axis shaped by the same ZVD: the convolution is linear, so the
/// normalised move shaped is every axis's, still on the line.
#[test]
fn phase_with_the_same_shaper_on_every_axis() {
    let zvd = Shaper::design(Design::Zvd, Mode::new(0.8, 0.05)).unwrap();
    let moves: Vec<Move> = [(0.0, 1.0), (2.0, 0.5), (-1.0, 2.0)]
        .iter()
        .map(|&(p0, pf)| Move::new(p0, pf, 0.67, 0.2).shaped(zvd.clone()))
        .collect();
    let dp: Vec<f64> = moves.iter().map(|m| m.pf - m.p0).collect();
    let g = Generator::new(Profile::TylerB, 0.01)
        .axes(moves.iter().cloned())
        .sync(Sync::Phase);
    let t = g.fastest().unwrap();
    let plan = g.plan().unwrap();
    assert_eq!(t.header().sync, Sync::Phase);
    assert_eq!(plan.table().unwrap(), t);
    assert!(worst_off_line(&t, Some(&plan), &moves, 1000) <= 1e-9 * norm(&dp));
    assert!(t.duration() >= g.clone().sync(Sync::Time).fastest_time().unwrap());
    for (i, m) in moves.iter().enumerate() {
        assert_eq!(t.eval_axis(i, t.duration()).unwrap().p, m.pf);
        // The convolution's end, to its rounding (as a shaped axis's is).
        let end = plan.eval_axis(i, t.duration()).unwrap().p;
        assert!((end - m.pf).abs() <= 1e-12, "{i}: {end}");
    }
}

/// Requests whose states allow no line run as time synchronisation: the
/// header says so, and every result is Time's bit for bit.
#[test]
fn phase_falls_back_to_time_bit_for_bit() {
    let zv = Shaper::design(Design::Zv, Mode::new(1.0, 0.0)).unwrap();
    let a = Move::new(0.0, 1.0, 0.67, 0.2);
    let b = Move::new(3.0, 1.0, 0.5, 0.3);
    let cases: Vec<(&str, Profile, f64, Vec<Move>)> = vec![
        ("tf != 0", Profile::TylerB, 9.0, vec![a.clone(), b.clone()]),
        (
            "v0 off the line",
            Profile::SvH3,
            0.0,
            vec![
                a.clone().velocities(0.1, 0.0),
                b.clone().velocities(0.1, 0.0),
            ],
        ),
        (
            "vf off the line",
            Profile::TylerA,
            0.0,
            vec![a.clone().velocities(0.0, 0.1), b.clone()],
        ),
        (
            "one axis shaped",
            Profile::TylerB,
            0.0,
            vec![a.clone().shaped(zv), b.clone()],
        ),
        (
            "Posicast on one axis",
            Profile::SvH4,
            0.0,
            vec![a.clone(), b.clone().posicast(1.0, 0.0)],
        ),
        (
            "af != 0",
            Profile::TylerC,
            0.0,
            vec![a.clone().final_accel(0.01), b.clone()],
        ),
        (
            "an initial acceleration",
            Profile::TylerB,
            0.0,
            vec![a.clone().initial_accel(0.05), b.clone()],
        ),
        (
            "no axis moves",
            Profile::TylerA,
            0.0,
            vec![Move::new(1.0, 1.0, 1.0, 1.0), Move::new(2.0, 2.0, 1.0, 1.0)],
        ),
    ];
    for (what, profile, tf, moves) in cases {
        let g = Generator::new(profile, 0.02).target_time(tf).axes(moves);
        let (time, phase) = (g.clone().sync(Sync::Time), g.sync(Sync::Phase));
        let t = time.fastest().unwrap();
        assert_eq!(phase.fastest().unwrap(), t, "{what}");
        assert_eq!(phase.fastest().unwrap().header().sync, Sync::Time, "{what}");
        let (tp, tt) = (phase.fastest_time().unwrap(), time.fastest_time().unwrap());
        assert_eq!(tp.to_bits(), tt.to_bits(), "{what}");
        let later = t.duration() + 1.0;
        assert_eq!(
            phase.with_duration(later),
            time.with_duration(later),
            "{what}"
        );
        let (pp, pt) = (phase.plan().unwrap(), time.plan().unwrap());
        assert_eq!(pp.sync(), Sync::Time, "{what}");
        assert_eq!(pp.table().unwrap(), t, "{what}");
        for k in 0..=50 {
            let s = t.duration() * k as f64 / 50.0;
            assert_eq!(pp.eval(s).unwrap(), pt.eval(s).unwrap(), "{what}");
        }
        assert_eq!(
            phase.trial(t.duration()),
            time.trial(t.duration()),
            "{what}"
        );
    }
    // Bad input: Time's first fault, in the memo's order.
    let bad = Generator::new(Profile::TylerA, 0.1).axes([a, Move { v_max: -1.0, ..b }]);
    assert_eq!(
        bad.clone().sync(Sync::Phase).fastest().unwrap_err(),
        bad.fastest().unwrap_err()
    );
}

/// A move of 1e90 beside one of 1 with limits of 1e-90 and 1: from 0 to 1
/// the normalised limits would be 1e-180, outside the numeric domain;
/// along the longest axis they are within it, and the line holds.
#[test]
fn phase_across_the_domain() {
    let moves = [
        Move::new(0.0, 1e90, 1e88, 1e87),
        Move::new(0.0, 1.0, 1.0, 1.0),
    ];
    let g = Generator::new(Profile::TylerA, 0.1)
        .axes(moves.iter().cloned())
        .sync(Sync::Phase);
    let t = g.fastest().unwrap();
    assert_eq!(t.header().sync, Sync::Phase);
    assert!(worst_off_line(&t, None, &moves, 200) <= 1e-9 * 1e90);
    assert_eq!(t.eval_axis(1, t.duration()).unwrap().p, 1.0);
}

/// `Sync::None`: each axis at its own fastest time (its table rows and its
/// plan the single-axis request's, bit for bit), after which a shorter
/// axis holds its end state (as the table's extrapolation past its own end
/// would); the trajectory's time is the longest.
#[test]
fn none_runs_each_axis_at_its_own_time() {
    let mut r = Rng::new(2024);
    for case in 0..200 {
        let rest = r.chance(0.5);
        let mut c = line_case(&mut r, rest);
        // Any start and end velocities: no line needed.
        for m in &mut c.moves {
            if r.chance(0.5) {
                m.vf = r.range(-0.3, 0.3) * m.v_max;
            }
        }
        let g = c.generator(Sync::None);
        let what = format!("case {case} {:?} dt {} {:?}", c.profile, c.dt, c.moves);
        let t = g.fastest().unwrap();
        let plan = g.plan().unwrap();
        assert_eq!(t.header().sync, Sync::None, "{what}");
        assert_eq!(plan.table().unwrap(), t, "{what}");
        let own: Vec<f64> = c
            .moves
            .iter()
            .map(|m| {
                Generator::new(c.profile, c.dt)
                    .axis(m.clone())
                    .fastest_time()
                    .unwrap()
            })
            .collect();
        let longest = own.iter().copied().fold(0.0, f64::max);
        assert_eq!(t.duration(), longest, "{what}");
        assert_eq!(g.fastest_time().unwrap(), longest, "{what}");
        assert_eq!(
            c.generator(Sync::Time).fastest_time().unwrap(),
            longest,
            "{what}"
        );
        for (i, m) in c.moves.iter().enumerate() {
            let ax = &t.axes()[i];
            assert_eq!(ax.header.duration, own[i], "{what} axis {i}");
            assert_eq!(plan.axis_duration(i), Some(own[i]), "{what} axis {i}");
            let alone_g = Generator::new(c.profile, c.dt).axis(m.clone());
            let alone = alone_g.fastest().unwrap();
            let alone_plan = alone_g.plan().unwrap();
            let n = alone.n_t();
            assert_eq!(
                &ax.positions()[..n],
                alone.axes()[0].positions(),
                "{what} axis {i}"
            );
            assert_eq!(
                &ax.accelerations()[..n],
                alone.axes()[0].accelerations(),
                "{what}"
            );
            // Held: each later row is the single axis's extrapolation past
            // its end, to the rounding of the time since it.
            let scale = 1.0 + m.pf.abs() + m.v_max * t.duration();
            for j in n..t.n_t() {
                let e = alone.eval_axis(0, j as f64 * c.dt).unwrap();
                let row = t.table(i).unwrap().entry(j).unwrap();
                assert!(
                    (row.p - e.p).abs() <= 1e-12 * scale,
                    "{what} axis {i} row {j}"
                );
                assert_eq!((row.v, row.a), (e.v, e.a), "{what} axis {i} row {j}");
            }
            for k in 0..=100 {
                let s = t.duration() * (k as f64 / 100.0) * 1.1;
                let (a, b) = (
                    plan.eval_axis(i, s).unwrap(),
                    alone_plan.eval_axis(0, s).unwrap(),
                );
                assert_eq!(a, b, "{what} axis {i} at {s}");
                let (x, y) = (
                    t.eval_axis(i, s).unwrap().p,
                    alone.eval_axis(0, s).unwrap().p,
                );
                assert!((x - y).abs() <= 1e-9 * scale, "{what} axis {i} at {s}");
            }
        }
        // A given time is common to every axis: Time's, and said so.
        let later = t.duration() + c.dt;
        let fixed = g.with_duration(later).unwrap();
        assert_eq!(fixed, c.generator(Sync::Time).with_duration(later).unwrap());
        assert_eq!(fixed.header().sync, Sync::Time);
    }
}
