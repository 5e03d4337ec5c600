//! Invariants over 10,000 generated cases: every profile (the C enum's five
//! and TylerAC), 1–6 axes, `tf = 0` and `tf != 0`, TylerC and TylerAC with
//! `af != 0`, and Posicast with a range of P and zeta. The generator is
//! seeded, so every run checks the same cases.
//!
//! TylerAC is held to the same properties as the others. Where it differs
//! from TylerC, its accelerated-frame twin, it is in its shape: constant
//! acceleration, which jumps between regions as TylerA's does, so under
//! Posicast its acceleration gets TylerA's slack, not the smooth profiles'.

mod common;
use common::Rng;
use jm::{Cancel, ErrorKind, Generator, Mode, Move, Posicast, Profile, Trajectory};

const CASES: usize = 10_000;

struct Case {
    gen: Generator,
    /// Every axis from rest to rest, tf = 0, af = 0: feasibility is monotone in T.
    rest: bool,
    profile: Profile,
    dt: f64,
    tf: f64,
    moves: Vec<Move>,
}

fn case(r: &mut Rng) -> Case {
    let profile = Profile::ALL[r.below(6)];
    let dt = [0.01, 0.02, 0.05, 0.1][r.below(4)];
    let n = 1 + r.below(6);
    let tf = if r.chance(0.5) {
        0.0
    } else {
        r.range(0.5, 8.0)
    };
    let posicast = r.chance(0.35);
    let rest = tf == 0.0 && r.chance(0.3);
    let moves: Vec<Move> = (0..n)
        .map(|_| {
            let v_max = r.range(0.2, 2.0);
            let a_max = r.range(0.1, 1.0);
            let p0 = r.range(-10.0, 10.0);
            let pf = p0 + r.range(-5.0, 5.0);
            let v0 = if r.chance(0.3) {
                0.0
            } else {
                r.range(-0.5, 0.5) * v_max
            };
            let vf = if r.chance(0.3) {
                0.0
            } else {
                r.range(-0.3, 0.3) * v_max
            };
            let (v0, vf) = if rest { (0.0, 0.0) } else { (v0, vf) };
            let af = match profile {
                _ if rest => 0.0,
                // The accelerated frame (TylerC, TylerAC) meets a final
                // acceleration, with tf = 0 too.
                p if p.accelerated_frame() && r.chance(0.8) => r.range(-0.3, 0.3) * a_max,
                // A moving target may accelerate for any profile, but the
                // plain profiles end with zero acceleration, and Posicast's
                // inner trajectory keeps the target's acceleration only in
                // the accelerated frame.
                _ if tf != 0.0 && !posicast && r.chance(0.3) => r.range(-0.05, 0.05) * a_max,
                _ => 0.0,
            };
            let posicast = (posicast && r.chance(0.85)).then(|| {
                Posicast::new(Mode {
                    period: r.range(0.3, 3.0),
                    zeta: if r.chance(0.4) {
                        0.0
                    } else {
                        r.range(0.0, 0.3)
                    },
                })
            });
            Move {
                p0,
                v0,
                pf,
                vf,
                af,
                v_max,
                a_max,
                cancel: posicast.map_or(Cancel::None, Cancel::Posicast),
                a0: None,
                j_max: None,
                p_limits: None,
            }
        })
        .collect();
    let gen = Generator::new(profile, dt)
        .target_time(tf)
        .axes(moves.iter().cloned());
    Case {
        gen,
        rest,
        profile,
        dt,
        tf,
        moves,
    }
}

/// Where the table should end for axis `m` at `T`: the target (`pfp`),
/// offset for damped Posicast by the memo's `vfp*(P/4)*(A - B)`: the two
/// copies of the inner move, P/4 either side of the output, both follow the
/// moving target at its end, and their weighted mean is that far off it
/// when the weights A and B differ.
fn expected_end(c: &Case, m: &Move, t_total: f64) -> (f64, f64) {
    let (pfp, vfp) = jm::solve::target(m.pf, m.vf, m.af, c.tf, t_total);
    let offset = match m.cancel.posicast().filter(|p| p.mode.period > 0.0) {
        Some(pc) => {
            let (a, b) = pc.weights();
            vfp * (pc.mode.period / 4.0) * (a - b)
        }
        None => 0.0,
    };
    (pfp + offset, pfp)
}

fn check(c: &Case, t: &Trajectory) {
    let dt = c.dt;
    let t_total = t.duration();
    // T is a whole multiple of dt.
    let steps = t_total / dt;
    assert!((steps - steps.round()).abs() < 1e-9);
    for (i, (m, ax)) in c.moves.iter().zip(t.axes()).enumerate() {
        let table = t.table(i).unwrap();
        let (p, v, a) = (ax.positions(), ax.velocities(), ax.accelerations());
        let scale = 1.0 + m.p0.abs().max(m.pf.abs()) + 10.0 * m.v_max;
        let shaped = m.cancel.posicast().is_some_and(|p| p.mode.period > 0.0);
        // Peak acceleration: a_max, plus the rounding of a second difference
        // of positions of size `scale` divided by dt². Posicast reads a
        // piecewise-parabolic inner table whose V has small kinks, so its
        // second differences may pass the peak slightly: 0.1% for the
        // smooth profiles. TylerA's and TylerAC's acceleration jumps, and
        // over these 10,000 cases their largest excess was 0.33% (TylerA)
        // and 0.29% (TylerAC), so they get 0.5%.
        let round = 16.0 * f64::EPSILON * scale / (dt * dt);
        let excess = match (shaped, c.profile) {
            (false, _) => 1.0,
            (true, Profile::TylerA | Profile::TylerAC) => 1.005,
            (true, _) => 1.001,
        };
        let a_lim = m.a_max * excess + round;
        // A parabola fit's V can pass v_max by about a_peak*dt/3 near a change
        // of region (the largest seen here is 0.17*a*dt, TylerA's).
        let v_lim = m.v_max + m.a_max * dt / 3.0 + 1e-9;
        for j in 0..t.n_t() {
            assert!(
                a[j].abs() <= a_lim,
                "axis {i} seg {j}/{}: |A| {} > {a_lim} {:?} tf {} dt {dt} {m:?}",
                t.n_t(),
                a[j],
                c.profile,
                c.tf
            );
            let v_end = v[j] + a[j] * dt;
            assert!(
                v[j].abs().max(v_end.abs()) <= v_lim,
                "axis {i} seg {j}/{}: V {} {v_end} > {v_lim} {:?} tf {} dt {dt} {m:?}",
                t.n_t(),
                v[j],
                c.profile,
                c.tf
            );
            // C0 across segment boundaries.
            let p_end = p[j] + v[j] * dt + a[j] * dt * dt / 2.0;
            if j + 1 < t.n_t() {
                assert!(
                    (p_end - p[j + 1]).abs() <= 1e-10 * scale,
                    "axis {i} seg {j} jump"
                );
            }
        }
        // Ends on the target.
        let last = t.n_t() - 1;
        let p_end = p[last] + v[last] * dt + a[last] * dt * dt / 2.0;
        let (end, pfp) = expected_end(c, m, t_total);
        assert!(
            (p_end - end).abs() <= 1e-9 * scale,
            "axis {i}: ends at {p_end}, target {end}"
        );
        // Continuity into the extrapolated regions (exact at the start; at
        // the end eval restarts from pfp, which differs from the table's end
        // only by the damped-Posicast offset).
        let eps = 1e-9;
        let before = table.eval(t.t_first() - eps).p;
        assert!((before - p[0]).abs() <= (m.v0.abs() + 1.0) * 2.0 * eps + 1e-12 * scale);
        let after = table.eval(t_total + eps).p;
        assert!((after - (pfp + (p_end - end))).abs() <= 1e-9 * scale + 2.0 * eps * m.v_max);
        // And inside: just before and just after every 7th boundary.
        for j in (1..t.n_t()).step_by(7) {
            let tb = j as f64 * dt;
            let (l, r) = (table.eval(tb - eps).p, table.eval(tb + eps).p);
            assert!(
                (l - r).abs() <= 1e-9 * scale + 2.0 * eps * 2.0 * m.v_max,
                "axis {i} t {tb}"
            );
        }
    }
}

#[test]
fn ten_thousand_generated_cases() {
    let mut r = Rng::new(0x1999_1231);
    let mut ok = 0;
    let mut by_profile = [0usize; 6];
    let mut by_axes = [0usize; 7];
    let (mut moving, mut shaped, mut accelerated, mut rest) = (0, 0, 0, 0);
    // TylerAC toward an accelerating target, and that under Posicast.
    let (mut ac_accelerated, mut ac_shaped) = (0, 0);
    let mut explained_failures = 0;
    for n in 0..CASES {
        let c = case(&mut r);
        let target_moves = c.tf != 0.0 || c.moves.iter().any(|m| m.af != 0.0);
        let traj = match c.gen.fastest() {
            Ok(t) => t,
            // A moving or accelerating target may be out of reach, or its
            // feasible window of T may be jumped over by the doubling (memo
            // footnote 5).
            Err(e)
                if target_moves
                    && matches!(e.kind(), ErrorKind::Infeasible | ErrorKind::SearchLimit) =>
            {
                continue
            }
            // With moving start or end states feasibility is not monotone in
            // T, so another axis may be infeasible at the slowest axis's T
            // (as in the 1999 code). Then that axis alone must fail there.
            Err(e) if e.kind() == ErrorKind::Infeasible && c.moves.len() > 1 && !c.rest => {
                let t_common = c.gen.fastest_time().unwrap();
                let alone = |m: &Move| {
                    Generator::new(c.profile, c.dt)
                        .target_time(c.tf)
                        .axis(m.clone())
                        .with_duration(t_common)
                };
                assert!(
                    c.moves
                        .iter()
                        .any(|m| alone(m).is_err_and(|e| e.kind() == ErrorKind::Infeasible)),
                    "case {n}"
                );
                explained_failures += 1;
                continue;
            }
            Err(e) => panic!("case {n}: {e:?} for {:?} {:?}", c.profile, c.moves),
        };
        check(&c, &traj);
        let t_total = traj.duration();
        assert_eq!(c.gen.fastest_time().unwrap(), t_total);
        // For jmFastest, T - dt is infeasible (the search tested it).
        if traj.n_t() > 1 {
            let shorter = c.gen.with_duration(t_total - c.dt);
            assert_eq!(
                shorter.unwrap_err().kind(),
                ErrorKind::Infeasible,
                "case {n}: T - dt feasible, {:?}",
                c.moves
            );
        }
        // Rest to rest, feasibility is monotone: every specified time below
        // the fastest fails, and every longer one works and keeps every
        // invariant.
        if c.rest {
            if traj.n_t() > 1 {
                let k = 1 + r.below(traj.n_t() - 1);
                let shorter = c.gen.with_duration(t_total - k as f64 * c.dt);
                assert_eq!(
                    shorter.unwrap_err().kind(),
                    ErrorKind::Infeasible,
                    "case {n}: T - {k} dt feasible"
                );
            }
            let longer = c
                .gen
                .with_duration(t_total + (1 + r.below(20)) as f64 * c.dt)
                .unwrap();
            check(&c, &longer);
        }
        ok += 1;
        by_profile[c.profile as usize] += 1;
        by_axes[c.moves.len()] += 1;
        moving += usize::from(c.tf != 0.0);
        rest += usize::from(c.rest);
        shaped += usize::from(c.moves.iter().any(|m| m.cancel.posicast().is_some()));
        let af = c.moves.iter().any(|m| m.af != 0.0);
        accelerated += usize::from(c.profile.accelerated_frame() && af);
        if c.profile == Profile::TylerAC && af {
            ac_accelerated += 1;
            ac_shaped += usize::from(c.moves.iter().any(|m| m.cancel.posicast().is_some()));
        }
    }
    // The checks above ran on a real spread of cases.
    assert!(ok >= CASES * 8 / 10, "only {ok} of {CASES} succeeded");
    assert!(by_profile.iter().all(|&n| n > CASES / 20), "{by_profile:?}");
    assert!(by_axes[1..].iter().all(|&n| n > CASES / 20), "{by_axes:?}");
    assert!(moving > CASES / 4 && shaped > CASES / 5 && accelerated > CASES / 20);
    assert!(rest > CASES / 10, "{rest}");
    assert!(explained_failures < CASES / 20, "{explained_failures}");
    assert!(
        ac_accelerated > CASES / 40 && ac_shaped > CASES / 200,
        "TylerAC accelerated {ac_accelerated}, under Posicast {ac_shaped}"
    );
    eprintln!("{ok} ok, by profile {by_profile:?}, by axes {by_axes:?}, moving {moving}, shaped {shaped}, accelerated {accelerated} (TylerAC {ac_accelerated}, {ac_shaped} under Posicast), rest {rest}, explained failures {explained_failures}");
}

/// At its end, `t_first + n_T dt`, a trajectory is its end state, exactly:
/// `pf`, `vf` and `af` of the target there, never the last segment's
/// acceleration (which `(n_T dt)/dt` rounding below `n_T`, for about one
/// `n_T` in 16 at dt 0.01, used to read: a = -0.00482 at the end of a
/// TylerB step of 0.00197 that ends at rest). Every profile, rest to rest,
/// across dt and move sizes; and through the C entry point.
#[test]
fn at_its_end_a_trajectory_is_its_end_state() {
    let mut checked = 0;
    for p in jm::Profile::ALL {
        for dt in [0.01, 0.02, 0.1, 0.03, 1. / 3.] {
            for i in 1..=60 {
                let pf = 0.00197 * f64::from(i) * f64::from(i);
                let traj = Generator::new(p, dt)
                    .axis(Move::new(0., pf, 0.67, 0.2))
                    .fastest()
                    .unwrap();
                let end = traj.t_first() + traj.n_t() as f64 * traj.dt();
                let s = traj.eval(end).unwrap()[0];
                assert_eq!((s.p, s.v, s.a), (pf, 0., 0.), "{p} dt {dt} pf {pf}");
                #[cfg(feature = "capi")]
                {
                    use jm::ffi::{jmCalc, jmEvalTrajectory, jmFreeTrajectory, jmFunct};
                    let funct = [
                        jmFunct::jmTylerA,
                        jmFunct::jmTylerB,
                        jmFunct::jmTylerC,
                        jmFunct::jmSvH3,
                        jmFunct::jmSvH4,
                    ];
                    let Some(&f) = funct.get(p as usize) else {
                        checked += 1;
                        continue;
                    };
                    let m = Move::new(0., pf, 0.67, 0.2);
                    let (st, mut ps, _) = common::c_calc_one(jmCalc::jmFastest, f, &m, dt, 0., 0.);
                    assert_eq!(st, 0);
                    let (mut q, mut v, mut a) = ([0.], [0.], [0.]);
                    // SAFETY: the struct the call just made, one axis; freed once.
                    unsafe {
                        let st = jmEvalTrajectory(
                            ps,
                            end,
                            q.as_mut_ptr(),
                            v.as_mut_ptr(),
                            a.as_mut_ptr(),
                        );
                        assert_eq!(st.0, 0);
                        assert_eq!(jmFreeTrajectory(&mut ps).0, 0);
                    }
                    assert_eq!((q[0], v[0], a[0]), (pf, 0., 0.), "C: {p} dt {dt} pf {pf}");
                }
                checked += 1;
            }
        }
    }
    assert_eq!(checked, 6 * 5 * 60);
}
