//! A randomized campaign with an invariant oracle, in the style of
//! Ruckig's long random test runs: every profile, fixed, moving and
//! accelerating targets, velocities at both ends, Posicast and shaped
//! axes, 1 to 6 axes, the three timings, at moderate scales, scaled over
//! the whole numeric domain, and with independent random magnitudes.
//!
//! Each success is held to the invariants (`tests/common/oracle.rs`):
//! each axis's own `T` is a whole multiple of `dt` and feasible; the
//! shortest feasible multiple is never after the memo's answer, and the
//! step before it is infeasible; from rest to rest it is the optimum
//! rounded up; the move's `T` is the slowest axis's. Every table of a
//! sensible size starts at `p0`, ends on its target and keeps its bounds;
//! a table is refused only where an axis's own trial finds its time
//! infeasible (a moving end, where feasibility is not monotone).
//!
//! `JM_CAMPAIGN=N` sets the number of problems (default 1,000,000, split
//! over the machine's cores; 10^9 is a run by hand, see the docs).

mod common;
use common::oracle::{check_axis, rest_to_rest, steps_bounds, EXACT_STEPS, PROFILES};
use common::Rng;
use jm::search::SearchRule;
use jm::shaper::{Design, Mode, Shaper};
use jm::{ErrorKind, Generator, Move, Profile};

/// Tables up to this many rows are built and checked row by row.
const MAX_ROWS: f64 = 2_000.;

/// One random problem: the generator, its moves, and whether every axis
/// is a plain move from rest to rest (the oracle's closed form applies).
struct Problem {
    g: Generator,
    profile: Profile,
    tf: f64,
    moves: Vec<Move>,
    dt: f64,
    rest: bool,
}

fn magnitude(r: &mut Rng) -> f64 {
    10f64.powf(r.range(-100., 100.))
}

fn problem(r: &mut Rng) -> Problem {
    let profile = PROFILES[r.below(6)];
    let kind = r.below(10);
    // 0-6: moderate; 7-8: moderate scaled by 10^(-90..90); 9: independent
    // magnitudes over the domain.
    let scale = if (7..9).contains(&kind) {
        10f64.powf(r.range(-90., 90.))
    } else {
        1.
    };
    let wild = kind == 9;
    let dt = if wild {
        magnitude(r)
    } else {
        [0.1, 0.05, 0.02, 0.01, 0.001][r.below(5)] * if r.chance(0.2) { 0.37 } else { 1. }
    };
    let tf = if wild || r.chance(0.5) {
        0.
    } else if r.chance(0.2) {
        1e-6
    } else {
        r.range(0.5, 30.)
    };
    let n_axes = 1 + r.below(if wild { 2 } else { 6 });
    let rest = r.chance(0.3);
    let cancel = r.below(10); // 0-1 Posicast, 2 shaped, else plain
    let mut moves = Vec::new();
    for _ in 0..n_axes {
        let (v_max, a_max) = if wild {
            (magnitude(r), magnitude(r))
        } else {
            (r.range(0.05, 1.5), r.range(0.02, 0.6))
        };
        let vel = |r: &mut Rng| {
            if rest || r.chance(0.3) {
                0.
            } else {
                r.range(-0.95, 0.95) * v_max
            }
        };
        let (v0, vf) = (vel(r), vel(r));
        let (p0, pf) = if wild {
            let sign = |r: &mut Rng| if r.chance(0.5) { 1. } else { -1. };
            (
                if r.chance(0.5) {
                    0.
                } else {
                    sign(r) * magnitude(r)
                },
                sign(r) * magnitude(r),
            )
        } else {
            let span = [1., 10., 200.][r.below(3)];
            (r.range(-span, span), r.range(-span, span))
        };
        let af = if !rest && profile.accelerated_frame() && r.chance(0.4) {
            r.range(-0.3, 0.3) * a_max * if tf == 0. { 1. } else { 0.5 }
        } else {
            0.
        };
        let mut m = Move::new(p0 * scale, pf * scale, v_max * scale, a_max * scale)
            .velocities(v0 * scale, vf * scale)
            .final_accel(af * scale);
        let period = dt * r.range(1., 60.);
        // Every profile under Posicast and the shapers, TylerAC too (its
        // acceleration jumps between regions, as TylerA's: the oracle gives
        // both the same Posicast slack).
        if cancel < 2 {
            m = m.posicast(period, 0.);
        }
        // (A period past the numeric domain has no shaper: the axis stays
        // plain.)
        let design = [Design::Zv, Design::Zvd, Design::Ei { vtol: 0.05 }][r.below(3)];
        let shaper = (cancel == 2)
            .then(|| Shaper::design(design, Mode { period, zeta: 0. }).ok())
            .flatten();
        moves.push(match shaper {
            Some(s) => m.shaped(s),
            None => m,
        });
    }
    let g = Generator::new(profile, dt)
        .target_time(tf)
        .axes(moves.iter().cloned());
    let rest = tf == 0. && cancel > 2 && at_rest(&moves);
    Problem {
        g,
        profile,
        tf,
        moves,
        dt,
        rest,
    }
}

/// Whether the oracle's rest-to-rest optimum applies to every axis (no
/// moving target, no end acceleration).
fn at_rest(moves: &[Move]) -> bool {
    moves.iter().all(|m| m.v0 == 0. && m.vf == 0. && m.af == 0.)
}

impl Problem {
    /// Axis `i` alone.
    fn axis(&self, i: usize) -> Generator {
        Generator::new(self.profile, self.dt)
            .target_time(self.tf)
            .axis(self.moves[i].clone())
    }
}

/// One axis's fastest time against the invariants: a feasible whole
/// multiple of `dt`; the shortest one never after it, with the step before
/// infeasible; from rest to rest the optimum rounded up.
fn check_axis_time(pr: &Problem, i: usize) -> Result<f64, String> {
    let (g, dt) = (pr.axis(i), pr.dt);
    let memo = g
        .fastest_time()
        .map_err(|e| format!("axis {i} alone: {e:?}"))?;
    // T/dt rounds by an ulp of n, which near 2^53 steps is half a step:
    // T is n dt for the n next to it.
    let n0 = (memo / dt).round();
    let Some(n) = [n0, n0 - 1., n0 + 1.].into_iter().find(|&n| n * dt == memo) else {
        return Err(format!(
            "axis {i}: T = {memo:e} is not a whole multiple of dt"
        ));
    };
    if n < 1. {
        return Err(format!("axis {i}: T = {memo:e} is below dt"));
    }
    if g.trial(memo) != Ok(true) {
        return Err(format!("axis {i}: T = {memo:e} is not feasible"));
    }
    let shortest = g
        .clone()
        .search_rule(SearchRule::Shortest)
        .fastest_time()
        .map_err(|e| format!("axis {i}: the shortest search refuses ({e:?})"))?;
    if shortest > memo {
        return Err(format!(
            "axis {i}: shortest {shortest:e} after the memo's {memo:e}"
        ));
    }
    let ns = (shortest / dt).round();
    if ns > 1. && ns <= EXACT_STEPS && g.trial(shortest - dt) == Ok(true) {
        return Err(format!(
            "axis {i}: T - dt = {:e} is feasible",
            shortest - dt
        ));
    }
    if pr.rest {
        let m = &pr.moves[i];
        let (lo, hi) = steps_bounds(rest_to_rest(pr.profile, m.pf - m.p0, m.v_max, m.a_max), dt);
        if !(n >= lo && n <= hi) {
            return Err(format!("axis {i}: {n} steps, the optimum is {lo}..{hi}"));
        }
    }
    Ok(memo)
}

/// Checks one problem; `Err` describes a broken invariant.
///
/// Several axes share the slowest axis's `T` (memo Step 12): each axis's
/// own time is checked, and `T` must be the largest of them. Where a
/// moving end makes another axis infeasible at that `T` the table is
/// refused (`Failed`), and that axis's trial must agree.
fn check(pr: &Problem, r: &mut Rng, worst: &mut f64) -> Result<&'static str, String> {
    let (g, dt) = (&pr.g, pr.dt);
    let memo = match g.fastest_time() {
        Ok(t) => t,
        Err(_) => {
            // Refused as a whole: some axis alone is refused too, or every
            // axis has a time and one is infeasible at the largest.
            return Ok("refused");
        }
    };
    let mut slowest = 0f64;
    for i in 0..pr.moves.len() {
        slowest = slowest.max(check_axis_time(pr, i)?);
    }
    if memo != slowest {
        return Err(format!("T = {memo:e}, the slowest axis's is {slowest:e}"));
    }
    let n = (memo / dt).round();
    // A table: the fastest, or a specified time a few steps longer.
    let extra = if r.chance(0.3) { r.below(5) as f64 } else { 0. };
    if n + extra <= MAX_ROWS {
        let at = (n + extra) * dt;
        let t = if extra == 0. {
            g.fastest()
        } else {
            g.with_duration(at)
        };
        let t = match t {
            Ok(t) => t,
            // Feasibility is not monotone for a moving end: some axis's
            // trial must say so.
            Err(e) if matches!(e.kind(), ErrorKind::Infeasible | ErrorKind::SearchLimit) => {
                let refused = (0..pr.moves.len()).any(|i| pr.axis(i).trial(at) == Ok(false));
                return if refused {
                    Ok("window")
                } else {
                    Err(format!(
                        "no table at {} steps, every axis feasible",
                        n + extra
                    ))
                };
            }
            Err(e) => return Err(format!("no table at {} steps: {e:?}", n + extra)),
        };
        for (i, m) in pr.moves.iter().enumerate() {
            check_axis(&t, i, pr.profile, m).map_err(|e| format!("axis {i}: {e}"))?;
            if m.cancel.posicast().is_some() {
                let peak = t.axes()[i]
                    .accelerations()
                    .iter()
                    .fold(0f64, |a, x| a.max(x.abs()));
                *worst = worst.max(peak / m.a_max - 1.);
            }
        }
        return Ok("table");
    }
    Ok("timed")
}

#[test]
fn randomized_campaign() {
    let total = common::campaign_size("JM_CAMPAIGN", 1_000_000);
    let results = common::split_campaign(total, 0x2303_0000, |k, r, problems| {
        let mut counts = [0u64; 5];
        let mut wrong = Vec::new();
        let mut worst = 0f64;
        for i in problems {
            let pr = problem(r);
            match check(&pr, r, &mut worst) {
                Ok(what) => {
                    let j = ["refused", "timed", "table", "window"]
                        .iter()
                        .position(|w| *w == what)
                        .unwrap();
                    counts[j] += 1;
                }
                Err(e) => {
                    counts[4] += 1;
                    if wrong.len() < 20 {
                        wrong.push(format!("thread {k} problem {i}: {e}: {:?}", pr.g));
                    }
                }
            }
        }
        (counts, wrong, worst)
    });
    let mut counts = [0u64; 5];
    let mut wrong = Vec::new();
    let mut worst = 0f64;
    for (c, w, x) in results {
        worst = worst.max(x);
        for (a, b) in counts.iter_mut().zip(c) {
            *a += b;
        }
        wrong.extend(w);
    }
    let [refused, timed, table, window, failures] = counts;
    eprintln!(
        "campaign: {total} problems: {table} tables checked, {timed} times checked, \
         {window} longer times infeasible, {refused} refused; {failures} failures; \
         Posicast's A at most {:.3}% past a_max",
        100. * worst
    );
    assert!(failures == 0, "{failures} failures:\n{}", wrong.join("\n"));
    assert_eq!(refused + timed + table + window, total);
    // The mix is meant to build many tables and refuse few problems.
    assert!(table > total / 5 && refused < total / 4, "{counts:?}");
}
