//! The closed-form fastest time against the memo's binary search (issue 8).
//!
//! On seeded random problems covering every profile, fixed, moving and
//! accelerating targets, Posicast and 1–6 axes: wherever the 1999 search
//! (`SearchRule::Literal`) succeeds, the default search gives the same `T`
//! bit for bit, and wherever it fails with an error other than its limits,
//! the same error. Where it fails only by its limits, each axis's answer is
//! a feasible whole multiple of `dt` whose predecessor is not; where no
//! answer is given, no sampled multiple of `dt` is feasible (except for
//! TylerC, which has no closed form).

mod common;
use common::Rng;
use jm::search::SearchRule;
use jm::{Error, Generator, Move, Profile};

fn limit(e: Error) -> bool {
    matches!(
        e,
        Error::CBigKtotalError | Error::PBigKtotalError | Error::CKbigFailure | Error::PKbigFailure
    )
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
            .axes(moves.iter().copied())
    }
}

fn problem(r: &mut Rng) -> Case {
    let profile = Profile::ALL[r.below(5)];
    let dt = [0.1, 0.05, 0.02, 0.01, 0.001][r.below(5)] * if r.chance(0.2) { 0.37 } else { 1. };
    let tf = if r.chance(0.5) { 0. } else { r.range(0.5, 30.) };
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
        let af = if (tf != 0. || profile == Profile::TylerC) && r.chance(0.3) {
            r.range(-0.3, 0.3) * a_max * if tf != 0. { 0.1 } else { 1. }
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
                            // TylerC has no closed form: like the 1999 search,
                            // its doubling can miss a window (README, Known limits).
                            if c.profile == Profile::TylerC {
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
         {past_limits} answered past the memo's limits, {none} with no feasible multiple; \
         shortest < memo in {shorter}"
    );
    assert!(same_t > 50_000 && same_err > 1_000 && past_limits > 1_000 && none > 100);
    assert!(shorter > 0);
}
