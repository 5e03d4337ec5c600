//! The closed-form fastest time against the memo's binary search.
//!
//! On seeded random problems covering every profile (the C enum's five and
//! TylerAC), fixed, moving and accelerating targets, Posicast and 1–6
//! axes: wherever the 1999 search (`SearchRule::Literal`) succeeds, the
//! default search gives the same `T` bit for bit, and wherever it fails
//! with an error other than its limits, the same error. Where it fails only
//! by its limits, each axis's answer is a feasible whole multiple of `dt`
//! whose predecessor is not; where no answer is given, no sampled multiple
//! of `dt` is feasible. TylerC toward a target that accelerates away has a
//! window of feasible times that closes; it is among the mix. TylerAC,
//! TylerA in TylerC's accelerated frame, gets TylerC's final accelerations
//! and is held to the same properties, and more: where no answer is given
//! under Posicast toward a fixed target it meets accelerating, its sampled
//! multiples are checked too, where TylerC's are not.

mod common;
use common::Rng;
use jm::search::SearchRule;
use jm::{Error, ErrorKind, Generator, Move, Profile};

fn limit(e: Error) -> bool {
    matches!(e.kind(), ErrorKind::TooManyTrials | ErrorKind::SearchLimit)
}

struct Case {
    profile: Profile,
    dt: f64,
    tf: f64,
    moves: Vec<Move>,
}

impl Case {
    fn gen(&self, moves: &[Move]) -> Generator {
        Generator::new(self.profile, self.dt)
            .target_time(self.tf)
            .axes(moves.iter().cloned())
    }
}

fn problem(r: &mut Rng) -> Case {
    let profile = Profile::ALL[r.below(6)];
    let dt = [0.1, 0.05, 0.02, 0.01, 0.001][r.below(5)] * if r.chance(0.2) { 0.37 } else { 1. };
    let tf = if r.chance(0.5) {
        0.
    } else if r.chance(0.2) {
        1e-6
    } else {
        r.range(0.5, 30.)
    };
    let posicast = r.chance(0.3);
    let n_axes = 1 + r.below(6);
    let mut moves = Vec::new();
    for _ in 0..n_axes {
        let v_max = r.range(0.05, 1.5);
        let a_max = r.range(0.02, 0.6);
        let vel = |r: &mut Rng| {
            if r.chance(0.4) {
                0.
            } else {
                r.range(-0.9, 0.9) * v_max
            }
        };
        let (v0, vf) = (vel(r), vel(r));
        let span = [1., 10., 200.][r.below(3)];
        // TylerC or TylerAC toward a target that accelerates away (tf > 0,
        // af up to 0.3 a_max): a window of feasible times that closes,
        // which the memo's doubling can jump over.
        let frame = profile.accelerated_frame();
        let af = if (tf != 0. || frame) && r.chance(0.3) {
            let wide = tf == 0. || frame;
            r.range(-0.3, 0.3) * a_max * if wide { 1. } else { 0.1 }
        } else {
            0.
        };
        let mut m = Move::new(r.range(-span, span), r.range(-span, span), v_max, a_max)
            .velocities(v0, vf)
            .final_accel(af);
        if posicast {
            let period = if r.chance(0.2) { 0. } else { r.range(0.05, 3.) };
            m = m.posicast(period, if r.chance(0.5) { 0. } else { r.range(0., 0.3) });
        }
        // A few invalid inputs, so that the error paths are compared too.
        if r.chance(0.01) {
            m.v0 = 2. * v_max;
        }
        moves.push(m);
    }
    Case {
        profile,
        dt,
        tf,
        moves,
    }
}

#[test]
fn same_answer_as_the_memo_search_wherever_it_succeeds() {
    let mut r = Rng::new(0x0008_c105_ed00);
    let (mut same_t, mut same_err, mut past_limits, mut none, mut shorter) = (0, 0, 0, 0, 0);
    let mut unbounded = 0;
    let mut axes = 0;
    let cases = 100_000;
    for i in 0..cases {
        let c = problem(&mut r);
        let g = c.gen(&c.moves);
        let literal = g.clone().search_rule(SearchRule::Literal).fastest_time();
        let memo = g.fastest_time();
        match literal {
            Ok(t) => {
                assert_eq!(memo, Ok(t), "case {i}: {g:?}");
                same_t += 1;
            }
            Err(e) if !limit(e) => {
                assert_eq!(memo, Err(e), "case {i}: {g:?}");
                same_err += 1;
            }
            Err(_) => {
                // Axis by axis: past the limits, the first feasible multiple
                // (as far as neighbouring steps tell); with no answer, no
                // sampled multiple is feasible.
                for m in &c.moves {
                    let one = c.gen(std::slice::from_ref(m));
                    axes += 1;
                    match (
                        one.clone().search_rule(SearchRule::Literal).fastest_time(),
                        one.fastest_time(),
                    ) {
                        (Ok(a), b) => assert_eq!(b, Ok(a), "case {i}: {one:?}"),
                        // A later axis's bad input, which the memo's order
                        // reaches only after an earlier axis's search.
                        (Err(a), Err(b)) if !limit(b) => assert_eq!(a, b, "case {i}: {one:?}"),
                        (Err(_), Ok(t)) => {
                            past_limits += 1;
                            assert_eq!(one.trial(t), Ok(true), "case {i}: {one:?}");
                            let n = (t / c.dt).round();
                            assert_eq!(t, n * c.dt);
                            if n > 1. {
                                assert_eq!(one.trial(t - c.dt), Ok(false), "case {i}: {one:?}");
                            }
                        }
                        (Err(_), Err(e)) => {
                            assert!(limit(e), "case {i}: {e:?}");
                            // Posicast TylerC toward a fixed target that it
                            // meets accelerating has nothing that bounds its
                            // feasible times: a window past the scan's dense
                            // part can be missed (docs/c.md, Known limits).
                            // TylerAC's are sampled as every other axis's
                            // (none has been found feasible).
                            if c.profile == Profile::TylerC
                                && m.af != 0.
                                && c.tf == 0.
                                && m.cancel.posicast().is_some()
                            {
                                unbounded += 1;
                                continue;
                            }
                            none += 1;
                            for k in (1..=400).chain((0..100).map(|_| 1 + r.below(1_000_000))) {
                                assert_eq!(
                                    one.trial(k as f64 * c.dt),
                                    Ok(false),
                                    "case {i}: {one:?} k {k}"
                                );
                            }
                        }
                    }
                }
            }
        }
        if let (Ok(m), Ok(s)) = (
            memo,
            g.clone().search_rule(SearchRule::Shortest).fastest_time(),
        ) {
            assert!(s <= m, "case {i}: shortest {s} > memo {m}: {g:?}");
            if s < m {
                shorter += 1;
            }
        }
    }
    eprintln!(
        "{cases} cases: same T {same_t}, same error {same_err}; of {axes} axes of the rest, \
         {past_limits} answered past the memo's limits, {none} with no feasible multiple \
         ({unbounded} more unbounded, not sampled); shortest < memo in {shorter}"
    );
    assert!(same_t > 50_000 && same_err > 1_000 && past_limits > 1_000 && none > 100);
    assert!(shorter > 0);
}

/// TylerC toward a moving target that accelerates away: its feasible times
/// are one window, 10.26 s to 12.99 s (after that the target is faster
/// than v_max), which the memo's doubling (…, 7.9 s, 15.9 s) jumps over.
/// The answer is the window's first multiple of dt, 331 steps, where the
/// step before is infeasible; the C entry point gives the same.
#[test]
fn tyler_c_toward_an_accelerating_target_finds_its_window() {
    let m = Move::new(
        -1.8795871220648452,
        -2.2888763663982727,
        0.18701465686915628,
        0.07410559986519753,
    )
    .velocities(0., -0.056356706259285475)
    .final_accel(0.018720905557411772);
    let dt = 0.0310015;
    let g = Generator::new(Profile::TylerC, dt)
        .target_time(1e-6)
        .axis(m.clone());
    let t = g.fastest_time().unwrap();
    assert_eq!(t, 331. * dt);
    approx::assert_relative_eq!(t, 10.2614965, max_relative = 1e-15);
    assert_eq!(g.trial(330. * dt), Ok(false));
    // Every multiple of dt from 10.29 s to 12.90 s is feasible, and none
    // past 13 s: the window that closes.
    for n in (332..=416).step_by(7) {
        assert_eq!(g.trial(n as f64 * dt), Ok(true), "n {n}");
    }
    for n in [420, 512, 1024] {
        assert_eq!(g.trial(n as f64 * dt), Ok(false), "n {n}");
    }
    let table = g.fastest().unwrap();
    assert_eq!(table.n_t(), 331);
    // With Posicast on the axis too, an answer rather than a refusal.
    let pc = Generator::new(Profile::TylerC, dt)
        .target_time(1e-6)
        .axis(m.posicast(1.0, 0.0));
    let tp = pc.fastest_time().unwrap();
    assert_eq!(pc.trial(tp), Ok(true));
    assert_eq!(pc.trial(tp - dt), Ok(false));
}
