//! A randomized campaign of plans from a state `(p0, v0, a0)`
//! ([`Move::initial_accel`], [`Generator::plan`]), in the style of
//! Ruckig's long random test runs: every profile, 1 to 3 axes, fixed,
//! moving and accelerating targets, states inside the limits and outside
//! them.
//!
//! # The states
//!
//! A state is *inside the limits* when `|v0| <= v_max`, `|a0| <= a_max`,
//! and the velocity stays within `v_max` while the acceleration is brought
//! back to the profile's frame `a_s` (0, or TylerC's and TylerAC's `af`)
//! in the shortest time the plan can take for it, one step of `dt`: over a
//! one-step blend along the profile's falling half region, `a(x) = a_s +
//! (a0 - a_s) F''(dt + x, 2 dt)/k` (`k` its peak factor), `|v|` stays
//! within `v_max` (at the blend's end, and where `a` crosses 0 inside it
//! when `a0` and TylerC's `a_s` have opposite signs). The plan's lead-in is
//! made of whole steps, so from a state beyond this the velocity passes
//! `v_max` by up to `a_max dt` before it is back. For TylerA and TylerAC,
//! which step to their own acceleration at once, `a0` plays no part and
//! only `|v0| <= v_max` counts.
//!
//! A state is *outside the limits* with `|v0|` up to `3 v_max` and `|a0|`
//! up to `3 a_max`.
//!
//! # What is checked
//!
//! For every plan, axis by axis:
//!
//! - it starts exactly at the state: `p(0) = p0` and `v(0) = v0` bit for
//!   bit, and for TylerB, TylerC, SvH3 and SvH4 `a(0) = a0` too (or the
//!   frame's `a_s` where no `a0` is given);
//! - it ends on the target at `T`: just before `T` (the largest double
//!   below it, so the end is the solve's own region 3, not the target the
//!   evaluation returns from `T` on) the position is within `64 ε` of the
//!   scale of the positions it passes through (`|p0|`, `|pf|` and the
//!   distance it can travel in `T`), and the velocity within `64 ε` of the
//!   velocities' scale (`|v0|`, `v_max`, `|vf|`, and the accelerations
//!   times `T`, as the region boundaries are times known to an ulp of `T`
//!   at which the acceleration may be at its limit): every term of
//!   the evaluation is a product or sum of such magnitudes, each rounded by
//!   half an ulp, and a few dozen of them add up (the campaign prints the
//!   largest error it saw in units of that `ε` scale);
//! - `T` is a whole multiple of `dt` and `T - dt` is infeasible
//!   ([`Generator::trial`] is `Ok(false)`);
//! - on a grid of 384 intervals over `[0, T]` and their mid-points,
//!   `|v| <= v_max` and `|a| <= a_max`, each within `1e-12` relative (the
//!   rounding of the velocity's and acceleration's own terms). A state
//!   outside the limits is held to them from the end of its lead-in on
//!   (`T` less the memo's three regions of the axis alone at `T`, from its
//!   table's header, where that table has at most 40,000 rows; the campaign
//!   prints how many axes it could not do so for), and at the lead-in's end
//!   itself; before it, `|a|` never passes its start's `max(a_max, |a0|)`;
//! - no jump of `p` or `v` for any profile, nor of `a` for the smooth ones:
//!   over each interval `[t, t + h]`, with `A` that bound on `|a|`,
//!   `|Δp| <= h (max|v| + A h/4)`, `|Δv| <= A h`, and
//!   `|a(t + h) - a(t)| <= 2 h max|j|` (`v` and `j` sampled at the ends and
//!   the middle), each plus `64 ε` of its scale; an
//!   interval that fails is halved, 40 times over, and only a failure
//!   that survives to `h 2^-40` counts (a jump keeps its size as `h`
//!   shrinks, a steep but continuous `a` does not). The first 64 steps of
//!   `dt`, where the lead-in's segments join, and the lead-in's end where
//!   it is found, are also checked so from `1e-9 dt` either side;
//! - for a state the memo's plan starts from (`a0` not given or at `a_s`,
//!   and for TylerA and TylerAC any `a0`; `|v0| <= v_max`), the plan is the
//!   memo's bit for bit: `plan.duration()` is
//!   [`Generator::fastest_time`] of the same move without `a0`, and its
//!   table is that move's [`Generator::fastest`] table;
//! - every table of up to 2,000 rows is [`Generator::fastest`]'s bit for
//!   bit ([`Plan::table`]) and, inside the limits, holds to the solver's
//!   accuracy guarantee (`tests/common/oracle.rs`).
//!
//! A state outside the limits must never be refused. Several axes share the
//! slowest axis's `T`: where another axis cannot make that `T` (a moving
//! target, whose feasible times have gaps), the plan is refused, and that
//! axis's own trial must agree. A state inside the limits with a target
//! that stands still or moves at a constant velocity must not be refused
//! either; one accelerating away (`tf != 0`, `af != 0`) may be out of reach.
//!
//! `JM_STATE_CAMPAIGN=N` sets the number of problems (default 100,000,
//! split over the machine's cores; 10^9 is a run by hand).

// `!(x <= limit)` is deliberate: it is true for NaN, so a NaN fails the
// check instead of slipping through it.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

mod common;
use common::oracle::{check_axis, EXACT_STEPS};
use common::Rng;
use jm::plan::Plan;
use jm::{ErrorKind, Generator, Move, Profile};

/// Tables up to this many rows are built and compared.
const MAX_ROWS: f64 = 2_000.;
/// Grid intervals over `[0, T]`.
const GRID: usize = 384;
/// Halvings of an interval whose acceleration change looks like a jump.
const HALVINGS: u32 = 40;
/// The steps at the start checked from either side.
const START_STEPS: usize = 64;
/// The end tolerance in units of `ε` times the scale (module docs).
const END_ULPS: f64 = 64.;
/// The relative slack on `v_max` and `a_max` (module docs).
const LIMIT_SLACK: f64 = 1e-12;

/// What a problem's states are.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Kind {
    Inside,
    Outside,
}

/// One random problem.
#[derive(Debug)]
struct Problem {
    profile: Profile,
    dt: f64,
    tf: f64,
    kind: Kind,
    moves: Vec<Move>,
}

impl Problem {
    fn generator(&self) -> Generator {
        Generator::new(self.profile, self.dt)
            .target_time(self.tf)
            .axes(self.moves.iter().cloned())
    }

    /// Axis `i` alone.
    fn axis(&self, i: usize) -> Generator {
        Generator::new(self.profile, self.dt)
            .target_time(self.tf)
            .axis(self.moves[i].clone())
    }

    /// The same problem with every axis's `a0` dropped: the memo's.
    fn memo(&self) -> Generator {
        Generator::new(self.profile, self.dt)
            .target_time(self.tf)
            .axes(self.moves.iter().map(|m| Move {
                a0: None,
                ..m.clone()
            }))
    }

    /// Whether the library plans axis `m` as the memo does (module docs).
    fn memo_start(&self, m: &Move) -> bool {
        let stepped = !smooth(self.profile);
        m.v0.abs() <= m.v_max && (stepped || m.a0.is_none_or(|a0| a0 == frame(self.profile, m)))
    }
}

fn smooth(p: Profile) -> bool {
    !matches!(p, Profile::TylerA | Profile::TylerAC)
}

/// The acceleration of the profile's frame: where the memo's plan starts.
fn frame(p: Profile, m: &Move) -> f64 {
    if p.accelerated_frame() {
        m.af
    } else {
        0.
    }
}

/// The velocity's extremes relative to `v0`, `(lowest, highest)`, over a
/// one-step blend from `a0` to the frame's `a_s` along the profile's
/// falling half region (module docs): `a(x) = a_s + (a0 - a_s) F''(τ + x,
/// 2τ)/k` with `τ = dt`, whose velocity gain is `a_s x + (a0 - a_s)
/// (F'(τ + x, 2τ) - τ)/k`. It is monotone in `a`, so the velocity's
/// extremes are at the ends and where `a` crosses 0 (found by bisection).
fn one_step_extremes(p: Profile, a0: f64, a_s: f64, dt: f64) -> (f64, f64) {
    let (k, l) = (p.peak_factor(), 2. * dt);
    let a = |x: f64| a_s + (a0 - a_s) * p.shape_accel(dt + x, l) / k;
    let gain = |x: f64| a_s * x + (a0 - a_s) * (p.shape_rate(dt + x, l) - dt) / k;
    let mut ends = vec![0., gain(dt)];
    if a0 * a_s < 0. {
        let (mut lo, mut hi) = (0., dt);
        for _ in 0..64 {
            let mid = 0.5 * (lo + hi);
            if a(mid) * a0 > 0. {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        ends.push(gain(lo));
        ends.push(gain(hi));
    }
    let lowest = ends.iter().copied().fold(f64::INFINITY, f64::min);
    let highest = ends.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    (lowest, highest)
}

fn sign(r: &mut Rng) -> f64 {
    if r.chance(0.5) {
        1.
    } else {
        -1.
    }
}

fn problem(r: &mut Rng) -> Problem {
    let profile = Profile::ALL[r.below(6)];
    let kind = if r.chance(0.8) {
        Kind::Inside
    } else {
        Kind::Outside
    };
    let dt = [0.1, 0.05, 0.02, 0.01, 0.001][r.below(5)] * if r.chance(0.2) { 0.37 } else { 1. };
    let tf = if r.chance(0.5) { 0. } else { r.range(0.5, 20.) };
    let n_axes = [1, 1, 1, 2, 3][r.below(5)];
    // Positions, velocities and accelerations scaled together (times kept).
    let scale = if r.chance(0.2) {
        10f64.powf(r.range(-8., 8.))
    } else {
        1.
    };
    let mut moves = Vec::new();
    for _ in 0..n_axes {
        let v_max = r.range(0.05, 1.5);
        let a_max = r.range(0.02, 0.6);
        let span = [1., 10., 200.][r.below(3)];
        let p0 = if r.chance(0.3) {
            0.
        } else {
            r.range(-span, span)
        };
        let pf = p0 + r.range(-span, span);
        let vf = if r.chance(0.3) {
            0.
        } else {
            r.range(-0.95, 0.95) * v_max
        };
        let af = if kind == Kind::Inside && profile.accelerated_frame() && r.chance(0.4) {
            r.range(-0.3, 0.3) * a_max * if tf == 0. { 1. } else { 0.5 }
        } else if tf != 0. && kind == Kind::Inside && r.chance(0.15) {
            // A moving target may accelerate for any profile; the plain
            // profiles end on its position and velocity.
            r.range(-0.05, 0.05) * a_max
        } else {
            0.
        };
        let m = Move::new(p0, pf, v_max, a_max)
            .velocities(0., vf)
            .final_accel(af);
        let a_s = frame(profile, &m);
        let (v0, a0) = match kind {
            Kind::Inside => inside_state(r, profile, &m, a_s, dt),
            Kind::Outside => {
                let (v, a) = match r.below(6) {
                    // Exactly at one limit, outside the other.
                    0 => (sign(r) * v_max, sign(r) * r.range(1.01, 3.) * a_max),
                    1 => (sign(r) * r.range(1.01, 3.) * v_max, a_s),
                    _ => loop {
                        let v = sign(r) * r.range(0., 3.) * v_max;
                        let a = sign(r) * r.range(0., 3.) * a_max;
                        if v.abs() > v_max || a.abs() > a_max {
                            break (v, a);
                        }
                    },
                };
                (v, Some(a))
            }
        };
        let mut m = Move {
            p0: p0 * scale,
            pf: pf * scale,
            v0: v0 * scale,
            vf: vf * scale,
            af: af * scale,
            v_max: v_max * scale,
            a_max: a_max * scale,
            ..m
        };
        m.a0 = a0.map(|a| a * scale);
        moves.push(m);
    }
    Problem {
        profile,
        dt,
        tf,
        kind,
        moves,
    }
}

/// A state inside the limits (module docs): `a0` not given, at the frame,
/// at a limit or anywhere within it; `v0` anywhere the one-step blend keeps
/// within `v_max`, sometimes on that edge or at `±v_max`.
fn inside_state(r: &mut Rng, p: Profile, m: &Move, a_s: f64, dt: f64) -> (f64, Option<f64>) {
    let (v_max, a_max) = (m.v_max, m.a_max);
    let a0 = match r.below(10) {
        0 | 1 => None,
        2 => Some(a_s),
        3 => Some(sign(r) * a_max),
        _ => Some(r.range(-a_max, a_max)),
    };
    let (low, high) = match a0 {
        Some(a) if smooth(p) && a != a_s => one_step_extremes(p, a, a_s, dt),
        _ => (0., 0.),
    };
    let (lo, hi) = (-v_max - low, v_max - high);
    let v0 = match r.below(10) {
        0 => 0.,
        1 => lo,
        2 => hi,
        _ => r.range(lo, hi),
    };
    (v0, a0)
}

/// The largest double below `t > 0`.
fn before(t: f64) -> f64 {
    f64::from_bits(t.to_bits() - 1)
}

/// Every kind of failure, counted.
const KINDS: [&str; 15] = [
    "refused",
    "start",
    "end",
    "p or v jump",
    "not a multiple of dt",
    "T - dt feasible",
    "v past v_max",
    "a past a_max",
    "acceleration jump",
    "not the memo's time",
    "not the memo's table",
    "table differs from fastest()",
    "table oracle",
    "window unexplained",
    "error",
];

struct Fail(&'static str, String);

fn fail<T>(kind: &'static str, msg: String) -> Result<T, Fail> {
    debug_assert!(KINDS.contains(&kind));
    Err(Fail(kind, msg))
}

/// The worst errors seen, in units of their tolerances' `ε` scales.
#[derive(Default, Clone, Copy)]
struct Worst {
    end_p: f64,
    end_v: f64,
}

impl Worst {
    fn max(self, o: Worst) -> Worst {
        Worst {
            end_p: self.end_p.max(o.end_p),
            end_v: self.end_v.max(o.end_v),
        }
    }
}

/// Outcomes that are not failures.
const OUTCOMES: [&str; 5] = [
    "checked",
    "window",
    "out of reach",
    "accelerating away",
    "TylerC frame",
];

fn check(pr: &Problem, worst: &mut Worst) -> Result<&'static str, Fail> {
    let g = pr.generator();
    let plan = match g.plan() {
        Ok(p) => p,
        Err(e) => return refused(pr, &g, e),
    };
    let t_total = plan.duration();
    let dt = pr.dt;
    let n = (t_total / dt).round();
    if !(n >= 1. && n * dt == t_total) {
        return fail("not a multiple of dt", format!("T = {t_total:e}"));
    }
    if n > 1. && n <= EXACT_STEPS && g.trial(t_total - dt) != Ok(false) {
        return fail(
            "T - dt feasible",
            format!("T = {t_total:e}: {:?}", g.trial(t_total - dt)),
        );
    }
    for (i, m) in pr.moves.iter().enumerate() {
        check_motion(pr, &plan, i, m, t_total, worst)
            .map_err(|Fail(k, s)| Fail(k, format!("axis {i}: {s}")))?;
    }
    check_memo(pr, &g, &plan, n)?;
    Ok("checked")
}

/// A refused plan: a multi-axis window; inside the limits, a target the
/// memo's own plan of the same move without `a0` cannot reach either (TylerC's
/// velocity check in its accelerated frame spans the whole motion), a
/// target accelerating away (`tf != 0`, `af != 0`: its feasible times end,
/// and the lead-in takes some of them), or TylerC's frame after the lead-in
/// (module docs); else a failure.
fn refused(pr: &Problem, g: &Generator, e: jm::Error) -> Result<&'static str, Fail> {
    if matches!(e.kind(), ErrorKind::Infeasible | ErrorKind::SearchLimit) {
        if let Ok(t) = g.fastest_time() {
            // Every axis has its time; one cannot make the slowest's.
            return if (0..pr.moves.len()).any(|i| pr.axis(i).trial(t) == Ok(false)) {
                Ok("window")
            } else {
                fail("window unexplained", format!("at {t:e}: {e:?}"))
            };
        }
        if pr.kind == Kind::Inside {
            if pr.memo().plan().map_err(|e| e.kind()) == Err(e.kind()) {
                return Ok("out of reach");
            }
            if pr.tf != 0. && pr.moves.iter().any(|m| m.af != 0.) {
                return Ok("accelerating away");
            }
            if pr.profile == Profile::TylerC && pr.moves.iter().any(|m| m.af != 0.) {
                return Ok("TylerC frame");
            }
        }
    }
    fail("refused", format!("{e:?}"))
}

/// The scales of one axis's values over `[0, T]`, which its tolerances
/// are in units of (module docs).
#[derive(Debug, Clone, Copy)]
struct Scales {
    p: f64,
    v: f64,
    a: f64,
}

impl Scales {
    fn of(m: &Move, pf: f64, vf: f64, t_total: f64) -> Scales {
        let a = m.a_max.max(m.a0.unwrap_or(0.).abs());
        let v = m.v0.abs() + m.v_max + vf.abs() + (m.af.abs() + a) * t_total;
        Scales {
            p: m.p0.abs() + pf.abs() + v * t_total + a * t_total * t_total,
            v,
            a,
        }
    }
}

/// One axis's plan against the module's checks.
fn check_motion(
    pr: &Problem,
    plan: &Plan,
    i: usize,
    m: &Move,
    t_total: f64,
    worst: &mut Worst,
) -> Result<(), Fail> {
    let at = |t: f64| {
        plan.eval_axis(i, t)
            .map_err(|e| Fail("error", format!("eval at {t:e}: {e:?}")))
    };
    let profile = pr.profile;
    let (pf, vf) = jm::solve::target(m.pf, m.vf, m.af, pr.tf, t_total);
    let sc = Scales::of(m, pf, vf, t_total);
    let tol = |scale: f64| END_ULPS * f64::EPSILON * scale;
    // The start: exact after a lead-in (its first segment starts at the
    // state itself); the memo's own plan evaluates its region 1 at 0,
    // whose shape terms cancel to within an ulp (SvH3's rate at 0 is
    // `tr/2 - 24 tr/48`), so within 1e-12 of the scales there.
    let s = at(0.)?;
    let a_start = m.a0.unwrap_or(frame(profile, m));
    let memo = pr.memo_start(m);
    let near = |x: f64, y: f64, scale: f64| x == y || (memo && (x - y).abs() <= 1e-12 * scale);
    if !(near(s.p, m.p0, sc.p) && near(s.v, m.v0, sc.v))
        || (smooth(profile) && !near(s.a, a_start, sc.a))
    {
        return fail(
            "start",
            format!(
                "({:e}, {:e}, {:e}), the state ({:e}, {:e}, {a_start:e})",
                s.p, s.v, s.a, m.p0, m.v0
            ),
        );
    }
    // The end, just before T, where the motion is still moving on at its
    // velocity and acceleration for the ulp of T that is left.
    let t_end = before(t_total);
    let e = at(t_end)?;
    let left = t_total - t_end;
    let (ep, ev) = (
        ((e.p - pf).abs() - sc.v * left) / (f64::EPSILON * sc.p),
        ((e.v - vf).abs() - sc.a * left) / (f64::EPSILON * sc.v),
    );
    worst.end_p = worst.end_p.max(ep);
    worst.end_v = worst.end_v.max(ev);
    if !(ep <= END_ULPS && ev <= END_ULPS) {
        return fail(
            "end",
            format!(
                "at T⁻ ({:e}, {:e}), target ({pf:e}, {vf:e}): {ep:.1} and {ev:.1} ε of scale",
                e.p, e.v
            ),
        );
    }
    // Where a state outside the limits has its lead-in end (module docs).
    let lead_end = match pr.kind {
        Kind::Inside => 0.,
        Kind::Outside => lead_length(pr, i, t_total)?.unwrap_or_else(|| {
            UNKNOWN_LEADS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
            t_total
        }),
    };
    // The limits on the grid, and the continuity of p, v and a.
    let (v_lim, a_lim) = (m.v_max * (1. + LIMIT_SLACK), m.a_max * (1. + LIMIT_SLACK));
    let a_bound = sc.a * (1. + LIMIT_SLACK);
    let bounds = Bounds {
        a: a_bound,
        p_tol: tol(sc.p),
        v_tol: tol(sc.v),
        a_tol: tol(sc.a),
        smooth: smooth(profile),
    };
    let in_limits = |t: f64, x: &jm::Pvaj| -> Result<(), Fail> {
        if !(x.a.abs() <= a_bound) {
            return fail(
                "a past a_max",
                format!("a({t:e}) = {:e}, past its start's", x.a),
            );
        }
        if t < lead_end {
            return Ok(());
        }
        if !(x.v.abs() <= v_lim) {
            return fail(
                "v past v_max",
                format!("v({t:e}) = {:e}, v_max {:e}", x.v, m.v_max),
            );
        }
        if !(x.a.abs() <= a_lim) {
            return fail(
                "a past a_max",
                format!("a({t:e}) = {:e}, a_max {:e}", x.a, m.a_max),
            );
        }
        Ok(())
    };
    let h = t_total / GRID as f64;
    let mut prev = s;
    for k in 1..=GRID {
        let (t0, t1) = (
            (k - 1) as f64 * h,
            if k == GRID { t_total } else { k as f64 * h },
        );
        let tm = 0.5 * (t0 + t1);
        let (mid, cur) = (at(tm)?, at(t1)?);
        in_limits(tm, &mid)?;
        in_limits(t1, &cur)?;
        continuous(&at, &bounds, (t0, prev), (t1, cur), mid)?;
        prev = cur;
    }
    // The joins of the lead-in's segments, from 1e-9 dt either side.
    let d = 1e-9 * pr.dt;
    let steps = ((t_total / pr.dt).round() as usize).min(START_STEPS);
    let joins = (1..steps)
        .map(|k| k as f64 * pr.dt)
        .chain((lead_end > 0. && lead_end < t_total).then_some(lead_end));
    for t in joins {
        let (l, r) = (at(t - d)?, at(t + d)?);
        in_limits(t + d, &r)?;
        let (dp, dv, da) = ((r.p - l.p).abs(), (r.v - l.v).abs(), (r.a - l.a).abs());
        let (v, j) = (l.v.abs().max(r.v.abs()), l.j.abs().max(r.j.abs()));
        let w = 2. * d;
        if !(dp <= w * (v + a_bound * w) + bounds.p_tol
            && dv <= w * a_bound + bounds.v_tol
            && (!bounds.smooth || da <= 2. * w * j + bounds.a_tol))
        {
            let kind =
                if dp > w * (v + a_bound * w) + bounds.p_tol || dv > w * a_bound + bounds.v_tol {
                    "p or v jump"
                } else {
                    "acceleration jump"
                };
            return fail(
                kind,
                format!(
                    "at {t:e}: ({:e}, {:e}, {:e}) to ({:e}, {:e}, {:e})",
                    l.p, l.v, l.a, r.p, r.v, r.a
                ),
            );
        }
    }
    Ok(())
}

/// Axes outside the limits whose lead-in's end was not found (their
/// tables too long to build here): only `|a|` within its start's bound is
/// checked on them, not the limits after the lead-in.
static UNKNOWN_LEADS: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);

/// Where axis `i`'s lead-in ends: `T` less the memo's three regions of the
/// axis alone at `T` (its table's header), in whole steps; `None` where
/// that table is too long to build here.
fn lead_length(pr: &Problem, i: usize, t_total: f64) -> Result<Option<f64>, Fail> {
    if t_total / pr.dt > 20. * MAX_ROWS {
        return Ok(None);
    }
    let t = pr
        .axis(i)
        .with_duration(t_total)
        .map_err(|e| Fail("error", format!("axis alone at T: {e:?}")))?;
    let h = t.header();
    let steps = ((t_total - (h.t1 + h.t2 + h.t3)) / pr.dt).round();
    Ok(Some(steps * pr.dt))
}

/// The bounds of one axis's continuity check ([`continuous`]).
struct Bounds {
    /// `|a|` nowhere above it.
    a: f64,
    p_tol: f64,
    v_tol: f64,
    a_tol: f64,
    /// Whether the acceleration is checked too.
    smooth: bool,
}

/// No jump of `p`, `v` or (smooth profiles) `a` over `[t0, t1]` (module
/// docs): the interval's bounds, or where they fail, its halves, down to
/// `HALVINGS` levels. With `|a| <= A` everywhere, `|v|` is at most its
/// largest sample plus `A h/4` over either half, so
/// `|Δp| <= h (max|v| + A h/4)` and `|Δv| <= A h`; `a` changes by at most
/// `h max|j|`, taken twice its largest sample.
fn continuous(
    at: &impl Fn(f64) -> Result<jm::Pvaj, Fail>,
    b: &Bounds,
    (t0, s0): (f64, jm::Pvaj),
    (t1, s1): (f64, jm::Pvaj),
    mid: jm::Pvaj,
) -> Result<(), Fail> {
    let mut stack = vec![(t0, s0, t1, s1, mid, 0u32)];
    while let Some((t0, s0, t1, s1, mid, depth)) = stack.pop() {
        let h = t1 - t0;
        let v = s0.v.abs().max(s1.v.abs()).max(mid.v.abs());
        let j = s0.j.abs().max(s1.j.abs()).max(mid.j.abs());
        let p_ok = (s1.p - s0.p).abs() <= h * (v + 0.25 * b.a * h) + b.p_tol;
        let v_ok = (s1.v - s0.v).abs() <= h * b.a + b.v_tol;
        let a_ok = !b.smooth || (s1.a - s0.a).abs() <= 2. * h * j + b.a_tol;
        if p_ok && v_ok && a_ok {
            continue;
        }
        let tm = 0.5 * (t0 + t1);
        if depth == HALVINGS || tm <= t0 || tm >= t1 {
            let kind = if p_ok && v_ok {
                "acceleration jump"
            } else {
                "p or v jump"
            };
            return fail(
                kind,
                format!(
                    "({:e}, {:e}, {:e}) at {t0:e} to ({:e}, {:e}, {:e}) at {t1:e} (jerk {j:e})",
                    s0.p, s0.v, s0.a, s1.p, s1.v, s1.a
                ),
            );
        }
        let (q0, q1) = (at(0.5 * (t0 + tm))?, at(0.5 * (tm + t1))?);
        stack.push((t0, s0, tm, mid, q0, depth + 1));
        stack.push((tm, mid, t1, s1, q1, depth + 1));
    }
    Ok(())
}

/// The memo's plan where the states are its starts, and the table.
fn check_memo(pr: &Problem, g: &Generator, plan: &Plan, n: f64) -> Result<(), Fail> {
    let memo_start = pr.moves.iter().all(|m| pr.memo_start(m));
    let memo = pr.memo();
    if memo_start {
        match memo.fastest_time() {
            Ok(t) if t == plan.duration() && g.fastest_time() == Ok(t) => {}
            other => {
                return fail(
                    "not the memo's time",
                    format!("plan {:e}, memo {other:?}", plan.duration()),
                )
            }
        }
    }
    if n > MAX_ROWS {
        return Ok(());
    }
    let table = plan
        .table()
        .map_err(|e| Fail("error", format!("table: {e:?}")))?;
    if g.fastest().as_ref() != Ok(&table) {
        return fail("table differs from fastest()", String::new());
    }
    if memo_start && memo.fastest().as_ref() != Ok(&table) {
        return fail("not the memo's table", String::new());
    }
    if pr.kind == Kind::Inside {
        for (i, m) in pr.moves.iter().enumerate() {
            check_axis(&table, i, pr.profile, m)
                .map_err(|e| Fail("table oracle", format!("axis {i}: {e}")))?;
        }
    }
    Ok(())
}

#[test]
fn state_campaign() {
    let total = common::campaign_size("JM_STATE_CAMPAIGN", 100_000);
    let results = common::split_campaign(total, 0x5747_0000, |k, r, problems| {
        let mut ok = [[0u64; OUTCOMES.len()]; 2];
        let mut bad = [0u64; KINDS.len()];
        let mut wrong = Vec::new();
        let mut worst = Worst::default();
        for i in problems {
            let pr = problem(r);
            let side = (pr.kind == Kind::Outside) as usize;
            match check(&pr, &mut worst) {
                Ok(what) => ok[side][OUTCOMES.iter().position(|w| *w == what).unwrap()] += 1,
                Err(Fail(kind, msg)) => {
                    bad[KINDS.iter().position(|w| *w == kind).unwrap()] += 1;
                    if wrong.len() < 20 {
                        wrong.push(format!("thread {k} problem {i}: {kind}: {msg}: {pr:?}"));
                    }
                }
            }
        }
        (ok, bad, wrong, worst)
    });
    let mut ok = [[0u64; OUTCOMES.len()]; 2];
    let mut bad = [0u64; KINDS.len()];
    let mut wrong = Vec::new();
    let mut worst = Worst::default();
    for (o, b, w, x) in results {
        for (s, t) in ok.iter_mut().zip(o) {
            for (a, b) in s.iter_mut().zip(t) {
                *a += b;
            }
        }
        for (a, b) in bad.iter_mut().zip(b) {
            *a += b;
        }
        wrong.extend(w);
        worst = worst.max(x);
    }
    let failures: u64 = bad.iter().sum();
    let summary: Vec<String> = KINDS
        .iter()
        .zip(bad)
        .filter(|(_, n)| *n > 0)
        .map(|(k, n)| format!("{k}: {n}"))
        .collect();
    eprintln!(
        "state campaign: {total} problems; inside the limits {} checked, {} windows, {} out of \
         reach of the memo's plan too, {} accelerating away, {} TylerC frames after the lead-in; \
         outside {} checked ({} axes without their lead-in's end found), {} windows; \
         {failures} failures{}{}; worst end {:.1} ε (p), {:.1} ε (v) of scale",
        ok[0][0],
        ok[0][1],
        ok[0][2],
        ok[0][3],
        ok[0][4],
        ok[1][0],
        UNKNOWN_LEADS.load(std::sync::atomic::Ordering::Relaxed),
        ok[1][1],
        if summary.is_empty() { "" } else { ": " },
        summary.join(", "),
        worst.end_p,
        worst.end_v,
    );
    assert!(failures == 0, "{failures} failures:\n{}", wrong.join("\n"));
    assert_eq!(ok.iter().flatten().sum::<u64>(), total);
    // Most problems are checked in full; few are windows or out of reach,
    // and TylerC's frame after a lead-in refuses few.
    assert!(ok[0][0] + ok[1][0] > total * 8 / 10, "{ok:?}");
    assert!(ok[0][4] * 2000 < total, "{ok:?}");
}

/// TylerC's lead-in must end where TylerC's accelerated frame can plan.
/// From this state inside the limits, a blend from `a0 = -0.18` to the
/// frame's `af = -0.0136` as long as the profile's region 1 of a
/// full-speed slew had to be shortened to end at `v = -0.5226`, next to
/// `-v_max`, and from there the frame, accelerating outward, passed
/// `-v_max` at once: no `T` was feasible. The blend is now an eighth of
/// that and ends at `-0.49`, and the plan is made. (Where the frame still
/// pushes a lead-in's end past the limit, the campaign counts the refusal
/// as a "TylerC frame after the lead-in": 8 in its 100,000 problems.)
#[test]
fn tyler_c_lead_in_ends_where_its_frame_can_plan() {
    let m = Move::new(0.0, 0.1, 0.523, 0.4055)
        .velocities(-0.48, 0.0)
        .final_accel(-0.0136);
    let memo = Generator::new(Profile::TylerC, 0.02).axis(m.clone());
    assert!((memo.plan().unwrap().duration() - 6.52).abs() < 1e-9);
    let from_state = Generator::new(Profile::TylerC, 0.02).axis(m.initial_accel(-0.18));
    assert!(from_state.plan().is_ok(), "{:?}", from_state.plan());
}
