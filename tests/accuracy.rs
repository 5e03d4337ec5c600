//! The solver's accuracy guarantee (`tests/common/oracle.rs`) over the whole
//! numeric domain, every input 0 or of magnitude 1e-100..1e100: each
//! parameter scanned one at a time for every profile, with Posicast too,
//! specified times from 1e-100 s to 1e100 s, and random mixes of every
//! magnitude with Posicast and shaped axes. A refusal of a specified time
//! must be a time below the optimum; a refusal of a fastest time, a step
//! count past 2^53.

mod common;
use common::oracle::{check_table, rest_to_rest, steps_bounds, EXACT_STEPS, PROFILES};
use common::Rng;
use jm::search::SearchRule;
use jm::shaper::{Design, Mode, Shaper};
use jm::{ErrorKind, Generator, Move, Profile};

/// The largest table a scan builds (rows); longer successes are checked by
/// their time alone.
const MAX_ROWS: f64 = 20_000.;

/// A rest-to-rest move's fastest time and table against the oracle:
/// `Ok(true)` checked, `Ok(false)` refused as outside what a double holds
/// (a `T/dt` past 2^53 steps), `Err` a wrong answer. With Posicast (ζ = 0)
/// the inner move runs for `T - 2 lead`, so `T` is the optimum rounded up
/// plus the two leads.
fn check_fastest(p: Profile, dt: f64, m: Move) -> Result<bool, String> {
    let g = Generator::new(p, dt).axis(m.clone());
    let t_star = rest_to_rest(p, m.pf - m.p0, m.v_max, m.a_max);
    let (mut lo, mut hi) = steps_bounds(t_star, dt);
    if let Some(pc) = m.cancel.posicast() {
        let leads = 2. * (0.25 * pc.mode.period / dt).ceil();
        (lo, hi) = (lo + leads, hi + leads);
    }
    let t = match g.fastest_time() {
        Ok(t) => t,
        // Only a step count no double holds may be refused.
        Err(e) if e.kind() == ErrorKind::SearchLimit && lo > 2f64.powi(53) => return Ok(false),
        Err(e) => return Err(format!("{e:?} (T* {t_star:e}, {lo:e} steps)")),
    };
    let n = (t / dt).round();
    if !(n >= lo && n <= hi) {
        return Err(format!(
            "T = {t:e} ({n} steps); the optimum {t_star:e} is {lo}..{hi} steps"
        ));
    }
    if n <= MAX_ROWS {
        let traj = g.fastest().map_err(|e| format!("fastest: {e:?}"))?;
        check_table(&traj, p, &m)?;
    }
    Ok(true)
}

/// Scans one parameter over the domain in half decades, for every profile,
/// plain and with Posicast (a 1 s mode).
fn scan_one_parameter(name: &str, build: impl Fn(f64) -> (f64, Move)) {
    let mut wrong = Vec::new();
    let (mut checked, mut refused) = (0, 0);
    for p in PROFILES {
        for posicast in [false, true] {
            for e in -200..=200 {
                let x = 10f64.powf(e as f64 / 2.);
                let (dt, mut m) = build(x);
                if posicast {
                    m = m.posicast(1., 0.);
                }
                match check_fastest(p, dt, m) {
                    Ok(true) => checked += 1,
                    Ok(false) => refused += 1,
                    Err(s) => wrong.push(format!("{p:?} posicast {posicast} {name} = {x:e}: {s}")),
                }
            }
        }
    }
    assert!(
        wrong.is_empty(),
        "{} of {} wrong:\n{}",
        wrong.len(),
        checked + refused + wrong.len(),
        wrong.join("\n")
    );
    // Refusals are only step counts past 2^53 (checked above), as for a
    // tiny dt or v_max.
    assert!(checked > 2600, "{checked} checked, {refused} refused");
}

/// A 1-unit move at v_max 0.1, dt 0.01, a_max from 1e-100 to 1e100: the
/// fastest time is 10 s from a_max ~ 1e14 on.
#[test]
fn a_max_over_the_domain() {
    scan_one_parameter("a_max", |a| (0.01, Move::new(0., 1., 0.1, a)));
}

#[test]
fn v_max_over_the_domain() {
    scan_one_parameter("v_max", |v| (0.01, Move::new(0., 1., v, 0.2)));
}

#[test]
fn move_size_over_the_domain() {
    scan_one_parameter("dp", |d| (0.01, Move::new(0., d, 0.67, 0.2)));
}

#[test]
fn dt_over_the_domain() {
    scan_one_parameter("dt", |dt| (dt, Move::new(0., 1., 0.67, 0.2)));
}

/// The three limits and the move scaled together, the step fixed: a
/// motion whose T is the same at every scale.
#[test]
fn a_max_with_a_fast_move_over_the_domain() {
    scan_one_parameter("a_max (v_max 1e3)", |a| (1e-3, Move::new(-3., 5., 1e3, a)));
}

/// Specified times over the domain, from rest to rest: each success ends
/// on target within its bounds, and each refusal is below the optimum.
#[test]
fn specified_time_over_the_domain() {
    let mut wrong = Vec::new();
    let mut counts = [0; 2];
    for p in PROFILES {
        for e in -200..=200 {
            let t = 10f64.powf(e as f64 / 2.);
            for (n, m) in [
                (1000., Move::new(0., 1., 0.67, 0.2)),
                (100., Move::new(5., -2., 1e50, 1e60)),
                (1000., Move::new(0., 1e-40, 1e-45, 1e-50)),
            ] {
                let dt = t / n;
                let t_star = rest_to_rest(p, m.pf - m.p0, m.v_max, m.a_max);
                let g = Generator::new(p, dt).axis(m.clone());
                match g.with_duration(t) {
                    Ok(traj) => {
                        counts[0] += 1;
                        if t < t_star * (1. - 1e-12) {
                            wrong.push(format!("{p:?} T {t:e} {m:?}: below T* {t_star:e}"));
                        } else if let Err(s) = check_table(&traj, p, &m) {
                            wrong.push(format!("{p:?} T {t:e} {m:?}: {s}"));
                        }
                    }
                    // Refused (jmFailed): no trajectory takes T, or its dt
                    // (a fraction of T) is outside the numeric domain.
                    Err(e)
                        if matches!(e.kind(), ErrorKind::Infeasible | ErrorKind::OutOfDomain) =>
                    {
                        counts[1] += 1;
                        if t > t_star * (1. + 1e-12) {
                            wrong.push(format!("{p:?} T {t:e} {m:?}: refused above T* {t_star:e}"));
                        }
                    }
                    Err(e) => wrong.push(format!("{p:?} T {t:e} {m:?}: {e:?}")),
                }
            }
        }
    }
    assert!(
        wrong.is_empty(),
        "{} wrong:\n{}",
        wrong.len(),
        wrong.join("\n")
    );
    assert!(counts[0] > 1500 && counts[1] > 1500, "{counts:?}");
}

/// Long specified times: a 1-unit TylerA move over a day at 100 Hz
/// (8.64 million rows), and over 1e8 and 1e9 s at 1,000 rows, all end on
/// the target.
#[test]
fn long_specified_times_end_on_target() {
    let m = Move::new(0., 1., 0.67, 0.2);
    for (t, dt) in [(86_400., 0.01), (1e8, 1e5), (1e9, 1e6), (1e12, 1e9)] {
        let traj = Generator::new(Profile::TylerA, dt)
            .axis(m.clone())
            .with_duration(t)
            .unwrap();
        check_table(&traj, Profile::TylerA, &m).unwrap_or_else(|e| panic!("T {t}: {e}"));
    }
}

/// Random mixes: every magnitude drawn over the domain, velocities at the
/// ends, every profile, and Posicast and shaped axes. Each success ends on
/// its target within its bounds, and `T - dt` is infeasible (the trial);
/// from rest to rest `T` is the oracle's.
#[test]
fn random_mixes_over_the_domain() {
    let mut r = Rng::new(23);
    let mag = |r: &mut Rng| 10f64.powf(r.range(-100., 100.));
    let mut wrong = Vec::new();
    let (mut built, mut timed, mut refused) = (0, 0, 0);
    for k in 0..30_000 {
        let profile = PROFILES[k % 6];
        // dt and the limits in a band wide enough that some moves are
        // feasible in a sensible number of steps.
        let dt = mag(&mut r);
        let v_max = mag(&mut r);
        let a_max = mag(&mut r);
        let dp = mag(&mut r) * if r.chance(0.5) { 1. } else { -1. };
        let p0 = if r.chance(0.5) { 0. } else { mag(&mut r) };
        let rest = r.chance(0.5);
        let mut m = Move::new(p0, p0 + dp, v_max, a_max);
        if !rest {
            m = m.velocities(r.range(-1., 1.) * v_max, r.range(-1., 1.) * v_max);
        }
        let mut g = Generator::new(profile, dt);
        let kind = k % 5;
        // Posicast (3) and ZVD (4) for every profile, TylerAC too.
        if kind == 3 {
            m = m.posicast(dt * r.range(0.5, 40.), 0.);
        }
        if kind == 4 {
            let mode = Mode {
                period: dt * r.range(1., 40.),
                zeta: 0.,
            };
            // A period past the numeric domain has no shaper: refused.
            let Ok(zvd) = Shaper::design(Design::Zvd, mode) else {
                refused += 1;
                continue;
            };
            m = m.shaped(zvd);
        }
        g = g.axis(m.clone());
        let t = match g.fastest_time() {
            Ok(t) => t,
            Err(_) => {
                refused += 1;
                continue;
            }
        };
        let plain = kind < 3;
        if rest && plain && p0 == 0. {
            let t_star = rest_to_rest(profile, dp, v_max, a_max);
            let (lo, hi) = steps_bounds(t_star, dt);
            let n = (t / dt).round();
            if !(n >= lo && n <= hi.max(1.)) {
                wrong.push(format!(
                    "{profile:?} dt {dt:e} {m:?}: {n} steps, T* {t_star:e}"
                ));
                continue;
            }
        }
        // Where feasibility is not monotone (moving ends) the memo's answer
        // can follow a window; the shortest feasible multiple is never
        // after it, and the step before that is infeasible.
        let short = g.clone().search_rule(SearchRule::Shortest).fastest_time();
        let Ok(ts) = short else {
            wrong.push(format!(
                "{profile:?} dt {dt:e} {m:?}: shortest {short:?}, memo {t:e}"
            ));
            continue;
        };
        if ts > t {
            wrong.push(format!(
                "{profile:?} dt {dt:e} {m:?}: shortest {ts:e} > {t:e}"
            ));
            continue;
        }
        if ts / dt > 1.5 && ts / dt <= EXACT_STEPS && g.trial(ts - dt) == Ok(true) {
            wrong.push(format!("{profile:?} dt {dt:e} {m:?}: T - dt feasible"));
            continue;
        }
        timed += 1;
        if t / dt <= MAX_ROWS {
            match g.fastest() {
                Ok(traj) => {
                    built += 1;
                    if let Err(s) = check_table(&traj, profile, &m) {
                        wrong.push(format!("{profile:?} kind {kind} dt {dt:e} {m:?}: {s}"));
                    }
                }
                Err(e) => wrong.push(format!("{profile:?} dt {dt:e} {m:?}: table {e:?}")),
            }
        }
    }
    assert!(
        wrong.is_empty(),
        "{} wrong:\n{}",
        wrong.len(),
        wrong.join("\n")
    );
    assert!(
        built > 1000 && timed > 3000 && refused > 1000,
        "{built} built, {timed} timed, {refused} refused"
    );
}

/// A move of length zero at every scale of the domain: the header's
/// normalised coordinates are 0 (not 0/0), the table stays at p0, and
/// `jm calc --format json` (which refuses non-finite numbers) writes it.
#[test]
fn zero_length_moves_at_every_scale() {
    for e in (-100..=100).step_by(10) {
        // The decimal literal itself (10^e by powi can round past the
        // domain's ends).
        let x: f64 = format!("1e{e}").parse().unwrap();
        for p in PROFILES {
            let m = Move::new(x, x, x, x);
            let t = Generator::new(p, x).axis(m).fastest().unwrap();
            let h = &t.axes()[0].header;
            assert_eq!((h.x, h.y), (0., 0.), "{p:?} at {x:e}");
            assert!(t.axes()[0].positions().iter().all(|&q| q == x));
        }
    }
    let x = "1e-90";
    let out = common::jm_with_stdin(
        &[
            "calc",
            "--profile",
            "TylerB",
            "--dt",
            x,
            "--p0",
            x,
            "--pf",
            x,
            "--v-max",
            x,
            "--a-max",
            x,
            "--format",
            "json",
        ],
        "",
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        text.contains("\"x\":0.0") && !text.contains("null"),
        "{text}"
    );
}

/// A 1-unit TylerA move at v_max 0.1 and dt 0.01 needs `10 + 0.1/a_max`
/// seconds: 1001 steps up to a_max ~1e14, then 1000, however large a_max
/// is (a huge a_max once gave 0.01 s at 1e100 and 9.99 s at 1e12, with a
/// jump in the last step). The last segment ends on the target.
#[test]
fn a_huge_a_max_still_takes_the_coast() {
    for (a, n) in [
        (1e3, 1001),
        (1e12, 1001),
        (1e16, 1000),
        (1e50, 1000),
        (1e100, 1000),
    ] {
        let m = Move::new(0., 1., 0.1, a);
        let t = Generator::new(Profile::TylerA, 0.01)
            .axis(m.clone())
            .fastest()
            .unwrap();
        assert_eq!(t.n_t(), n, "a_max {a:e}");
        check_table(&t, Profile::TylerA, &m).unwrap_or_else(|e| panic!("a_max {a:e}: {e}"));
    }
}

/// A chase of a target one unit ahead, both moving at 1 (v_max 4), for
/// profile `p` at a_max over `rows` steps of its optimum, plain (`kind`
/// 0), with Posicast (1) or with a ZVD shaper (2), whose mode is a tenth
/// of that optimum: `None` if the shortest feasible multiple of dt is past
/// twice the largest table built, else the table against the oracle.
fn check_chase(p: Profile, kind: usize, a_max: f64, rows: f64) -> Option<Result<(), String>> {
    let t_star = rest_to_rest(p, 1., 3., a_max);
    let dt = t_star / rows;
    let mut m = Move::new(0., 1., 4., a_max).velocities(1., 1.);
    let mode = Mode {
        period: t_star / 10.,
        zeta: 0.,
    };
    match kind {
        1 => m = m.posicast(mode.period, mode.zeta),
        2 => m = m.shaped(Shaper::design(Design::Zvd, mode).unwrap()),
        _ => {}
    }
    // The target moves on from tf: at T it is 1 - 1e-3 ahead of the
    // coast at 1.
    let g = Generator::new(p, dt)
        .target_time(1e-3)
        .axis(m.clone())
        .search_rule(SearchRule::Shortest);
    let t = g.fastest_time().ok()?;
    if t / dt > 2. * MAX_ROWS {
        return None;
    }
    Some(
        g.fastest()
            .map_err(|e| format!("{e:?}"))
            .and_then(|traj| check_table(&traj, p, &m)),
    )
}

/// Fast chases with tiny accelerations: the speed over a step is far above
/// `a_max dt` (up to 10^20 times it). A taken from the rises' second
/// difference `d_e - 2 d_h` carried their rounding, an ulp of `|v| dt`,
/// over `dt²/4`: 4 eps |v|/(a_max dt) of a_max, which passed the oracle's
/// 1e-6 (Posicast's 1e-3) in 1,355 of these tables, up to 10^4 a_max plain
/// and 10^10 a_max shaped. Every profile, plain, Posicast and ZVD, a_max
/// from 1e-2 to 1e-40 over 2 to 10^4 steps: all are built and within the
/// oracle's bounds.
#[test]
fn fast_chases_keep_their_acceleration() {
    let mut wrong = Vec::new();
    let mut checked = 0;
    for p in PROFILES {
        for kind in 0..3 {
            for e in 4..=80 {
                let a_max = 10f64.powf(-f64::from(e) / 2.);
                for rows in [2., 30., 1e4] {
                    match check_chase(p, kind, a_max, rows) {
                        Some(Ok(())) => checked += 1,
                        Some(Err(s)) => wrong.push(format!(
                            "{p:?} kind {kind} a_max {a_max:e} rows {rows}: {s}"
                        )),
                        None => {}
                    }
                }
            }
        }
    }
    assert!(
        wrong.is_empty(),
        "{} wrong:\n{}",
        wrong.len(),
        wrong.join("\n")
    );
    assert_eq!(checked, 6 * 3 * 77 * 3);
}

/// The request the C entry point's fuzzer found (jmFastest, jmSvH3, one
/// axis): a target moving at 0.99997 from 0.99997 at tf = 2^-12, chased
/// from 0 at 0.99997, v_max 4, a_max 2.3e-12, dt 21. Its table
/// (96,327 rows) had |A| 1.9e-6 of a_max past a_max at row 23992; now it
/// is within a_max, and the C table is the Rust one.
#[test]
fn the_fuzzed_fast_chase_stays_within_a_max() {
    let (v, a_max, dt, tf) = (
        0.999_969_482_421_875,
        2.302_605_156_878_482_6e-12,
        21.,
        1. / 4096.,
    );
    let m = Move::new(0., v, 4., a_max).velocities(v, v);
    let traj = Generator::new(Profile::SvH3, dt)
        .target_time(tf)
        .axis(m.clone())
        .fastest()
        .unwrap();
    assert_eq!(traj.n_t(), 96_327);
    check_table(&traj, Profile::SvH3, &m).unwrap();
    #[cfg(feature = "capi")]
    {
        use jm::ffi::*;
        let (s, mut ps, _) = common::c_calc_one(jmCalc::jmFastest, jmFunct::jmSvH3, &m, dt, tf, 0.);
        assert_eq!(s, 0);
        // SAFETY: the table the call just returned, n_T rows a column.
        let a = unsafe {
            let st = &*ps;
            std::slice::from_raw_parts(st.pA[0], usize::try_from(st.n_T).unwrap()).to_vec()
        };
        // SAFETY: the library's own table, freed once.
        assert_eq!(unsafe { jmFreeTrajectory(&mut ps) }.0, 0);
        assert_eq!(a, traj.axes()[0].accelerations());
    }
}

/// Near the corners of the memo's Figure 1, `(x, y) -> (±1/2, ±1)`, the
/// whole of `T` is spent at full acceleration one way: the coast shrinks to
/// nothing and the split of `T` between regions 1 and 3 is ill-conditioned
/// (any split is nearly the same motion). Its three velocities came from
/// three quotients by the same vanishing denominator and disagreed: the
/// velocity jumped between the regions (by 3e-5 of v0 at `y = -1 + 2.4e-13`)
/// and the table's A passed a_max. Now, at every scale and every distance
/// from the corner, for every profile, `v2 = v0 + a1 t1` and
/// `v_end = v2 + a3 t3` hold to a few roundings (1e-14 of the velocities'
/// scale `|v0| + |v_end| + a_max T`), `t1, t3 >= 0`, and the sum is `T`.
#[test]
fn the_corners_of_figure_1_keep_the_velocity_continuous() {
    let mut checked = 0;
    for p in PROFILES {
        for scale in [3.3e-28, 7e-9, 1., 4e9] {
            for k in 1..=15 {
                let delta = 10f64.powi(-k);
                for (sx, sy) in [(1., 1.), (-1., -1.)] {
                    for v0 in [0., 0.3 * scale, -2. * scale, 50. * scale] {
                        let (a_max, big_t) = (scale, 1.);
                        let am = p.mean_accel(a_max, 0.);
                        let y = sy * (1. - delta);
                        let x = sx * (0.5 - 0.5 * delta);
                        let dv = y * am * big_t;
                        let dp = x * am * big_t * big_t + v0 * big_t;
                        let m = Move::new(0., dp, 100. * scale, a_max).velocities(v0, v0 + dv);
                        let what = format!("{p:?} scale {scale:e} delta {delta:e} {sx} v0 {v0:e}");
                        // Within 1e-13 of the corner the inputs' own rounding
                        // may put the point just outside Figure 1: refused.
                        let s = match jm::Solution::solve(p, &m, 0., big_t) {
                            Ok(s) => s,
                            Err(e) if k >= 14 && e.kind() == ErrorKind::Infeasible => continue,
                            Err(e) => panic!("{what}: {e}"),
                        };
                        let ([t1, t2, t3], (a1, v2, a3)) = (s.durations(), s.regions());
                        let v_end = v0 + dv;
                        let tol = 1e-14 * (v0.abs() + v_end.abs() + a_max * big_t);
                        assert!(t1 >= 0. && t2 >= 0. && t3 >= 0., "{what}: {t1} {t2} {t3}");
                        assert!((t1 + t2 + t3 - big_t).abs() <= 1e-14 * big_t, "{what}");
                        assert!(
                            (v0 + a1 * t1 - v2).abs() <= tol,
                            "{what}: region 1 ends at {} not {v2}",
                            v0 + a1 * t1
                        );
                        assert!(
                            (v2 + a3 * t3 - v_end).abs() <= tol,
                            "{what}: region 3 ends at {} not {v_end}",
                            v2 + a3 * t3
                        );
                        checked += 1;
                    }
                }
            }
        }
    }
    // Every case to 1e-13 of the corner (TylerC's af is 0 here: TylerB's
    // plan), and most of those closer.
    assert!(checked >= 6 * 4 * 13 * 2 * 4 + 50, "{checked}");
}

/// Next to the same corner, but on the opposite-sign side of Figure 1:
/// region 1 turns the start velocity `v0 = S δ/2` to a coast at about 0,
/// and region 3 accelerates over the rest of `T` (`x = 1/2 - δ + δ²/4`
/// less a little for the coast, `y = 1 - δ`). Both `B = S - (v0 + v_end)`
/// and Tyler's `Q` vanish there, so the conjugate quotient for `v2` is
/// 0/0 rounded: a fuzzed request had `v2 = -2^-17` where it is about
/// `1e-19`, and its coast at that velocity put the table's A over a_max.
///
/// What the arithmetic can promise there, in units of the velocities'
/// scale `|v0| + |v_end| + a_max T`: `v2` is a double root's, so the
/// inputs' own rounding (1e-16) moves it by up to its square root, 1e-8;
/// region 1's velocity change divides by `S - Y ≈ S δ`, so the joins
/// between the regions lose up to 1e-16/δ, 1e-9 at the closest `δ` that
/// is not refused. Points on Figure 1's boundary (no coast), or within
/// rounding of it, may be refused; most are not.
#[test]
fn a_turn_to_a_still_coast_next_to_the_corner_keeps_its_velocity() {
    let (mut checked, mut refused) = (0, 0);
    for p in PROFILES {
        for scale in [3.3e-28, 7e-9, 1., 4e9] {
            // Down to δ = 1e-7: the point's distance from the boundary
            // with the same-sign region, δ²/4, stays above the inputs'
            // rounding, so the construction is still the solved motion.
            for k in 1..=7 {
                let delta = 10f64.powi(-k);
                for coast in [0., 0.01 * delta] {
                    for sign in [1., -1.] {
                        let (a_max, big_t) = (scale, 1.);
                        let am = p.mean_accel(a_max, 0.);
                        let v0 = sign * am * big_t * delta / 2.;
                        let (t1, t2) = (delta * big_t / 2., coast * big_t);
                        let t3 = big_t - t1 - t2;
                        let v_end = sign * am * t3;
                        let dp = v0 * t1 / 2. + v_end * t3 / 2.;
                        let m = Move::new(0., dp, 100. * scale, a_max).velocities(v0, v_end);
                        let what =
                            format!("{p:?} scale {scale:e} delta {delta:e} coast {coast:e} {sign}");
                        let s = match jm::Solution::solve(p, &m, 0., big_t) {
                            Ok(s) => s,
                            Err(e) if e.kind() == ErrorKind::Infeasible => {
                                refused += 1;
                                continue;
                            }
                            Err(e) => panic!("{what}: {e}"),
                        };
                        let ([t1, t2, t3], (a1, v2, a3)) = (s.durations(), s.regions());
                        let scale_v = v0.abs() + v_end.abs() + a_max * big_t;
                        assert!(t1 >= 0. && t2 >= 0. && t3 >= 0., "{what}: {t1} {t2} {t3}");
                        assert!(v2.abs() <= 1e-8 * scale_v, "{what}: v2 {v2}");
                        let (j1, j3) = (v0 + a1 * t1 - v2, v2 + a3 * t3 - v_end);
                        assert!(j1.abs() <= 1e-9 * scale_v, "{what}: region 1 ends {j1} off");
                        assert!(j3.abs() <= 1e-9 * scale_v, "{what}: region 3 ends {j3} off");
                        checked += 1;
                    }
                }
            }
        }
    }
    assert!(
        checked > 3 * refused,
        "{checked} checked, {refused} refused"
    );
}

/// The three requests the C entry point's fuzzer found at those corners
/// (jmFastest, jmTylerA, one axis, a target moving with acceleration):
/// their tables had |A| at 9.8 a_max, 1.000034 a_max and 1.00006 a_max
/// (the last the turn to a still coast above); now all keep the oracle's
/// bounds.
#[test]
fn the_fuzzed_corner_requests_stay_within_a_max() {
    let x = 3.310_369_715_525_099e-28;
    let w = 7.041_529_113_171_147e-9;
    let cases = [
        (
            0.016_601_562_5,
            3.281_661_365_719_409e-28,
            Move::new(x, x, 1.371_479_540_523_300_4e-27, x)
                .velocities(x, x)
                .final_accel(x),
        ),
        (
            1. / 16.,
            2.,
            Move::new(0., w, w, w)
                .velocities(7.041_529_113_169_453e-9, w)
                .final_accel(w),
        ),
        (
            1. / 16.,
            2.,
            Move::new(0., 7.041_529_112_953_456e-9, 1.029_120_632_821_285_2e40, w)
                .velocities(7.041_529_113_169_453e-9, 7.041_529_113_171_304e-9)
                .final_accel(w),
        ),
    ];
    for (dt, tf, m) in cases {
        let traj = Generator::new(Profile::TylerA, dt)
            .target_time(tf)
            .axis(m.clone())
            .fastest()
            .unwrap();
        check_table(&traj, Profile::TylerA, &m).unwrap();
        let worst = traj.axes()[0]
            .accelerations()
            .iter()
            .fold(0f64, |w, a| w.max(a.abs()));
        // A row's A is a second difference of the rises over dt, and each
        // rise carries the rounding of the velocity it starts from: a few
        // ulps of the largest velocity, since region 3 runs back from the
        // end. With a long region 3 that is 3e-11 of a_max in the last case.
        let v_top = traj.axes()[0]
            .velocities()
            .iter()
            .fold(0f64, |w, v| w.max(v.abs()));
        let slack = 8. * f64::EPSILON * v_top / dt;
        assert!(worst <= m.a_max + slack, "{worst} > {} + {slack}", m.a_max);
    }
}
