//! The data path shared by the Rust API ([`crate::Generator`]) and the C
//! ABI: a request over borrowed axes ([`Spec`]), the fastest time of each
//! axis (plain, Posicast or shaped), and the build of every axis's table at
//! the slowest axis's time into a [`Sink`] (owned columns for Rust,
//! `malloc`'d ones for C).
//!
//! Not part of the Rust API: hidden from the docs, public only so the C
//! layer (a crate of its own) can build its tables in place.

use crate::error::{Entry, Error, ErrorKind, Field};
use crate::header::{AxisHeader, Header};
use crate::output::shaped::{PosicastInner, ShaperSampler};
use crate::posicast::{Posicast, Problem, Shaping};
use crate::problem::{in_domain, steps, Checks};
use crate::problem::{Move, Sync, MAX_AXES};
use crate::profile::{Const, Profile};
use crate::range;
use crate::search::{self, SearchRule};
use crate::shaper::Shaper;
use crate::solve::{target, Kept, Solution};
use crate::state::{AxisPlan, Convolved, Lead, Motion, Pvaj, Segment};
use crate::table::{fit_into, Columns};

pub use crate::problem::Timing;

/// The most steps past the slowest axis's fastest time that
/// [`Spec::plan_plain_into`] tries for a time every axis can make.
pub(crate) const COMMON_TRIES: usize = 64;

/// The most steps past the fastest time that a request with position
/// limits tries, one at a time, for a plan within them (`2^14`): the
/// bound of that search ([`Move::position_limits`]).
pub(crate) const LIMIT_TRIES: usize = 1 << 14;

/// The steps past the jerk-limited candidate time that are tried in turn
/// where the candidate's own step is infeasible ([`limited_fastest`]).
const CANDIDATE_STEPS: f64 = 16.;

/// A time's check of the position limits ([`Spec::limits_from`]).
enum Verdict {
    /// Every axis makes its move within its limits; the most any limited
    /// axis's path comes within them (how far past them, over their span:
    /// below 0, or to the rounding the check allows).
    Inside(f64),
    /// Why not, and how far past its limits that axis's path goes over
    /// their span (`None` where it cannot make its move, or its moving
    /// target is outside them).
    Out(Error, Option<f64>),
}

/// The next step to try past the fastest time, from the last (`last`,
/// outside the limits, with how far where known) and the ones before it
/// (`before`: the one before, then the one before that): where they are
/// known and shrinking, the estimate of where the path comes within the
/// limits, and a tenth more, so as to land past it; at least a step on,
/// and at most 8 times the last step; else twice the last step (the first
/// is 1). The estimate is the secant's through the last two, or where
/// three are known the inverse quadratic's through them, where that is
/// further: how far outside shrinks ever more slowly as the time grows,
/// so that the secant falls short.
fn next_step(before: [Option<(f64, f64)>; 2], (k, by): (f64, Option<f64>)) -> f64 {
    let double = (2. * k).max(1.);
    let ([Some((k0, b0)), older], Some(b)) = (before, by) else {
        return double;
    };
    if !(b > 0. && b0 > b && k > k0) {
        return double;
    }
    let secant = k + b * (k - k0) / (b0 - b);
    let est = match older {
        Some((k1, b1)) if b1 > b0 && k0 > k1 => {
            // k as a quadratic in the excess, at 0.
            let iqi = k1 * b0 * b / ((b1 - b0) * (b1 - b))
                + k0 * b1 * b / ((b0 - b1) * (b0 - b))
                + k * b1 * b0 / ((b - b1) * (b - b0));
            if iqi.is_finite() {
                iqi.max(secant)
            } else {
                secant
            }
        }
        _ => secant,
    };
    (k + 1.1 * (est - k)).ceil().clamp(k + 1., 8. * k)
}

/// The next step past the fastest time from the last two outside the
/// limits where each had one motion, `a` then `b` (step, how far outside,
/// the motion's coast velocity): how far outside is nearly linear in the
/// coast velocity (the crossing that overshoots is region 1's, which the
/// coast velocity sets), so the secant through them in it, and the first
/// step at or past the time the motion coasting there makes the move
/// (`coast_step`). `None` where they do not shrink toward the limits, or
/// the estimate is not past `b`.
fn coast_secant(
    (ka, ba, va): (f64, f64, f64),
    (kb, bb, vb): (f64, f64, f64),
    coast_step: &impl Fn(f64) -> f64,
) -> Option<f64> {
    if !(ba > bb && bb > 0. && kb > ka && va != vb) {
        return None;
    }
    let k = coast_step(vb - bb * (vb - va) / (bb - ba)).ceil();
    (k.is_finite() && k > kb).then_some(k)
}

/// Two steps that bracket the start of a stretch of times within the
/// limits ([`Spec::back_to_limits`]): the one outside (or infeasible),
/// with how far outside where known, and the one inside, with how far
/// inside; each with its one motion's coast velocity where known.
type Ends = ((f64, Option<f64>, Option<f64>), (f64, f64, Option<f64>));

/// The Posicast problem of axis `m`.
pub(crate) fn problem<'a>(
    profile: Profile,
    dt: f64,
    tf: f64,
    m: &'a Move,
    pc: &'a Posicast,
) -> Problem<'a> {
    Problem {
        profile,
        mv: m,
        pc,
        tf,
        dt,
    }
}

/// What a search of one axis is for: the profile, `dt`, `tf` and the
/// search rule.
type Search = (Profile, f64, f64, SearchRule);

/// What an axis's search knows of its every plan at the time it found
/// ([`limited_fastest`]), so that its position limits can be checked
/// without a plan ([`Spec::limited_fastest`]).
#[derive(Debug, Clone, Copy)]
enum Known {
    Nothing,
    /// The candidate time's proof, and the problem at the time found: from
    /// them, whether every plan keeps its velocity's sign
    /// ([`crate::jerk::Candidate::keeps_sign_at`]), and the axis's one
    /// plan where it has only one
    /// ([`crate::jerk::Candidate::unique_motion`]).
    Candidate(crate::jerk::Candidate, crate::jerk::Problem),
}

/// The fastest time of one validated axis (the memo's fastest-time search, through
/// [`search::steps`]), and what is known of its plans at that time (only
/// a plain jerk-limited axis with fixed ends tells: [`limited_fastest`]).
fn axis_fastest(
    profile: Profile,
    dt: f64,
    tf: f64,
    rule: SearchRule,
    (m, shaper): (&Move, Option<&Shaper>),
) -> Result<(f64, Known), Error> {
    if m.has_state() {
        if let Some(lead) = lead_of(profile, dt, m)? {
            return Ok((
                lead_fastest((profile, dt, tf, rule), m, &lead)?,
                Known::Nothing,
            ));
        }
    }
    if let Some(shaper) = shaper {
        return Ok((
            shaped_fastest((profile, dt, tf, rule), m, shaper)?,
            Known::Nothing,
        ));
    }
    if let Some(pc) = m.cancelled_mode() {
        return Ok((
            posicast_fastest((profile, dt, tf, rule), m, pc)?,
            Known::Nothing,
        ));
    }
    if let Some(j_max) = m.j_max {
        return limited_fastest(profile, dt, tf, rule, m, j_max);
    }
    // One function per profile (a const parameter, which the compiler cannot
    // merge back into one call), so that in each the profile is a constant.
    crate::profile::per_profile!(profile, plain_fastest(dt, tf, rule, m))
        .map(|t| (t, Known::Nothing))
}

/// The fastest time of a plain jerk-limited axis:
///
/// - from rest to rest, the closed form's next multiple of `dt` (confirmed
///   by the trial only where it lies within rounding of a multiple);
/// - with other fixed ends, the next multiple of the candidate fastest
///   time ([`crate::jerk::fixed_end_time`]), where it is feasible (shown
///   from the candidate, or by the trial) and a step less is not (proven
///   by the candidate, or by the trial), with the candidate and its
///   problem at that time ([`Known::Candidate`]); where it is infeasible,
///   the first step of the next stretch of feasible times where every
///   root is known ([`crate::jerk::feasible_gap`]: each step between is
///   infeasible) and that step is feasible, else the first feasible of
///   the [`CANDIDATE_STEPS`] after it;
/// - else the memo's own answer where its motion keeps the limit and a
///   step less is infeasible under it (a limit the memo keeps changes
///   nothing);
/// - else, with fixed ends, the memo's doubling search without its
///   limits from the bound no faster motion can beat
///   ([`crate::jerk::lower_bound`]), whose trials of times the candidate
///   proves infeasible are skipped; with a moving or accelerating target,
///   the memo's search and, past its limits, a scan up to the time the
///   target leaves `v_max` for good, as for the memo's generator.
#[inline(never)]
fn limited_fastest(
    profile: Profile,
    dt: f64,
    tf: f64,
    rule: SearchRule,
    m: &Move,
    j_max: f64,
) -> Result<(f64, Known), Error> {
    let trial = |t| Solution::trial(profile, m, tf, t);
    // Times the candidate proves infeasible, none to begin with: below
    // `.0`, and strictly between `.1` and `.2` (`feasible_gap`).
    let mut proven = (0., f64::NAN, f64::NAN);
    let proven_trial = |proven: (f64, f64, f64), t: f64| {
        if t < proven.0 || (proven.1 < t && t < proven.2) {
            Ok(false)
        } else {
            trial(t)
        }
    };
    if let Some(t_star) = crate::closed::jerk_rest_time(profile, m, tf, j_max) {
        let n = (t_star / dt).ceil().max(1.);
        // Clear of the rounding of T* on both sides: n is feasible and
        // n - 1 is not, by the closed form alone.
        let margin = 1e-9 * t_star;
        if n <= search::MAX_STEPS && n * dt >= t_star + margin && (n - 1.) * dt <= t_star - margin {
            return Ok((n * dt, Known::Nothing));
        }
        return search::doubling_from(dt, t_star * (1. - 1e-9), trial).map(|t| (t, Known::Nothing));
    }
    let fixed_ends = tf == 0. && !profile.accelerated_frame();
    if fixed_ends {
        // The candidate fastest time, confirmed: feasible, and a step less
        // not.
        let lim = crate::jerk::RegionLimits::of(profile, m, j_max);
        // The trial's own problem: the end velocity as its solve takes it.
        let (dp, v_end) = (m.pf - m.p0, m.v0 + (m.vf - m.v0));
        if let Some(c) = crate::jerk::fixed_end_time(m.v0, v_end, dp, m.v_max, lim) {
            let n = (c.time * (1. - 1e-12) / dt).ceil().max(1.);
            proven.0 = c.infeasible_below;
            if n + CANDIDATE_STEPS <= search::MAX_STEPS {
                let at_n = crate::jerk::Problem {
                    v0: m.v0,
                    v_end,
                    dp,
                    t_total: n * dt,
                    v_max: m.v_max,
                    lim,
                };
                let shown = m.vf.abs() <= m.v_max && c.shows_feasible(&at_n);
                if shown || trial(n * dt)? {
                    // A step less is infeasible where the candidate is
                    // proven the fastest and that step is below it.
                    let below = (n - 1.) * dt < c.infeasible_below;
                    if n == 1. || below || !trial((n - 1.) * dt)? {
                        return Ok((n * dt, Known::Candidate(c, at_n)));
                    }
                } else {
                    // Where the feasible times are known to resume only at
                    // g1, past the steps from n + 1 on: the first step
                    // there, each before it infeasible.
                    if let Some((g0, g1)) = crate::jerk::feasible_gap(m.v0, v_end, dp, m.v_max, lim)
                    {
                        (proven.1, proven.2) = (g0, g1);
                        let k = (g1 / dt).ceil();
                        if (n + 1.) * dt > g0 && n < k && k <= search::MAX_STEPS && trial(k * dt)? {
                            return Ok((k * dt, Known::Nothing));
                        }
                    }
                    // A window of feasible times can open just past the
                    // candidate (moving ends, memo footnote 5), shorter
                    // than the doubling search's steps: the next few steps
                    // in turn, each with an infeasible one before it.
                    for k in 1..=CANDIDATE_STEPS as usize {
                        let t = (n + k as f64) * dt;
                        if proven_trial(proven, t)? {
                            return Ok((t, Known::Nothing));
                        }
                    }
                }
            }
        }
    }
    let memo = m.without_jerk_limit();
    if let Ok(t) = crate::profile::per_profile!(profile, plain_fastest(dt, tf, rule, &memo)) {
        let keeps = Solution::solve(profile, &memo, tf, t).is_ok_and(|s| s.peak_jerk() <= j_max);
        if keeps && (t - dt <= 0.5 * dt || !proven_trial(proven, t - dt)?) {
            return Ok((t, Known::Nothing));
        }
    }
    if fixed_ends {
        let from = crate::jerk::lower_bound(profile, m, tf, j_max);
        return search::doubling_from(dt, from, |t| proven_trial(proven, t))
            .map(|t| (t, Known::Nothing));
    }
    let horizon = || within(crate::closed::horizon(profile, m, tf, 0.));
    search::steps_in(dt, rule, None, horizon, trial).map(|t| (t, Known::Nothing))
}

/// [`axis_fastest`] of a shaped axis. (This and [`posicast_fastest`] are not
/// inlined, so that the plain axis's path sets up nothing of theirs.)
#[inline(never)]
fn shaped_fastest(search: Search, m: &Move, shaper: &Shaper) -> Result<f64, Error> {
    let (profile, dt, tf, rule) = search;
    // No closed form yet: the memo's search, without its limits.
    let shaping = Shaping::new(profile, m, shaper, tf, dt);
    let horizon = || {
        within(crate::closed::horizon(
            profile,
            m,
            tf,
            shaper.duration() + dt,
        ))
    };
    if m.j_max.is_none() {
        return search::steps_in(dt, rule, None, horizon, |t| shaping.feasible(t));
    }
    let held = search::steps_in(dt, rule, None, horizon, |t| shaping.held_feasible(t))?;
    // (Where the memo's own search finds no time, only `held`'s stretch.)
    let memo = shaped_fastest(search, &m.without_jerk_limit(), shaper).unwrap_or(held);
    commands_limit(dt, (memo, held), |t| shaping.feasible(t))
}

/// The fastest time of a Posicast or shaped axis under a jerk limit, between
/// `memo`, the memo's search's time without the limit (no inner move is
/// feasible before it), and `held`, its time with the inner move held to
/// `j_max/gain` (trials of some hundreds of nanoseconds): `held` is
/// feasible for the command too, and earlier times may be, where the inner
/// move under a larger limit keeps the command within `j_max`
/// ([`Shaping::inner_move`], trials of up to half a millisecond). Those
/// need not form one stretch, even with fixed ends: the time is the first
/// of the stretch that holds `held` ([`search::stretch_start`]), unless
/// steps doubling up from `memo` find one before it, whose start a
/// bisection then finds. A step less breaks the limit; as with the memo's
/// own search, a stretch shorter than the doubling steps can be passed
/// over.
fn commands_limit(
    dt: f64,
    (memo, held): (f64, f64),
    mut feasible: impl FnMut(f64) -> Result<bool, Error>,
) -> Result<f64, Error> {
    let hi = search::stretch_start(dt, (held / dt).round(), &mut feasible)?;
    let n0 = (memo / dt).round().max(1.);
    let (mut below, mut n, mut step) = (n0 - 1., n0, 1.);
    // hi - 1 is infeasible: only the steps before it are tried.
    while n < hi - 1. {
        if feasible(n * dt)? {
            return Ok(search::bisect(dt, below, n, &mut feasible)? * dt);
        }
        (below, n, step) = (n, (n0 + step).min(hi - 1.), step * 2.);
    }
    Ok(hi * dt)
}

/// [`axis_fastest`] of an axis with Posicast.
#[inline(never)]
fn posicast_fastest(search: Search, m: &Move, pc: &Posicast) -> Result<f64, Error> {
    let (profile, dt, tf, rule) = search;
    let trial = |t| problem(profile, dt, tf, m, pc).feasible(t);
    let horizon = || {
        within(crate::closed::horizon(
            profile,
            m,
            tf,
            pc.lead(dt) + pc.mode.period,
        ))
    };
    if m.j_max.is_some() {
        let held = |t| problem(profile, dt, tf, m, pc).held_feasible(t);
        let held = search::steps_in(dt, rule, None, horizon, held)?;
        let memo = posicast_fastest(search, &m.without_jerk_limit(), pc).unwrap_or(held);
        return commands_limit(dt, (memo, held), trial);
    }
    let scratch = &mut None;
    let known = crate::closed::posicast_feasible(profile, m, pc, tf, dt, scratch);
    search::steps_in(dt, rule, known, horizon, trial)
}

/// [`axis_fastest`] of a plain axis (no shaper, no Posicast) of profile `P`.
/// (Not inlined: inlined, the compiler merged the six copies back into one
/// that reads the profile from memory.)
#[inline(never)]
fn plain_fastest<const P: i32>(dt: f64, tf: f64, rule: SearchRule, m: &Move) -> Result<f64, Error> {
    let profile = Const::<P>::PROFILE;
    let trial = PlainTrial::<P> { m, tf };
    let scratch = &mut None;
    let known = crate::closed::plain_feasible(profile, m, tf, scratch);
    let superset = || crate::closed::accelerated_windows(profile, m, tf);
    search::steps_in(dt, rule, known, superset, trial)
}

/// [`plain_fastest`] of a move without a jerk limit, whose trials keep
/// their last feasible frame in `kept` ([`Solution::trial_keeping`]).
#[inline(never)]
fn kept_fastest<const P: i32>(
    dt: f64,
    tf: f64,
    rule: SearchRule,
    m: &Move,
    kept: &mut Option<Kept>,
) -> Result<f64, Error> {
    let profile = Const::<P>::PROFILE;
    let trial = KeepingTrial::<P> { m, tf, kept };
    let scratch = &mut None;
    let known = crate::closed::plain_feasible(profile, m, tf, scratch);
    let superset = || crate::closed::accelerated_windows(profile, m, tf);
    search::steps_in(dt, rule, known, superset, trial)
}

/// A guess at the fastest time of a move from `(p, v)` to its target (as
/// if it were at rest there), which chooses the axis a multi-axis search
/// starts with and is trusted for nothing else: the time of a motion at
/// the mean acceleration up to a peak speed and down to the target's
/// velocity, coasting at `v_max` where the peak would pass it.
#[inline]
fn rough_time(profile: Profile, m: &Move, (p, v): (f64, f64)) -> f64 {
    let am = profile.mean_accel(m.a_max, m.af);
    let d = m.pf - p;
    let (u0, uf, dist) = if d < 0. {
        (-v, -m.vf, -d)
    } else {
        (v, m.vf, d)
    };
    let peak = (am * dist + 0.5 * (u0 * u0 + uf * uf)).max(0.).sqrt();
    let top = peak.min(m.v_max);
    let coast = (peak * peak - top * top) / (am * top);
    ((top - u0).abs() + (top - uf).abs()) / am + coast
}

/// [`Solution::solve`] of a move without a jerk limit, for profile `P`
/// (the profile a constant): the same numbers.
#[inline(never)]
fn solve_at<const P: i32>(m: &Move, tf: f64, t_total: f64) -> Result<Solution, Error> {
    Solution::solve_plain(Const::<P>::PROFILE, m, tf, t_total)
}

/// The lead-in of an axis that starts from a state ([`Lead`]), if it
/// needs one; an axis that cancels a mode cannot have one
/// ([`ErrorKind::StateWithCancel`]).
#[inline]
pub(crate) fn lead_of(profile: Profile, dt: f64, m: &Move) -> Result<Option<Lead>, Error> {
    let mut lead = None;
    lead_into(profile, dt, m, &mut lead, None)?;
    Ok(lead)
}

/// [`lead_of`] into `slot` (in place: [`Lead::new_into`]), starting with
/// `head` where there is one (an online re-plan's).
#[inline]
fn lead_into(
    profile: Profile,
    dt: f64,
    m: &Move,
    slot: &mut Option<Lead>,
    head: Option<Segment>,
) -> Result<(), Error> {
    if head.is_none() && !m.has_state() {
        *slot = None;
        return Ok(());
    }
    Lead::new_into(profile, m, dt, slot, head)?;
    if slot.is_some() && m.is_shaped() {
        return Err(Error::new(ErrorKind::StateWithCancel));
    }
    Ok(())
}

/// [`axis_fastest`] of an axis with a lead-in: its steps, then the memo's
/// fastest time of the rest (a whole number of steps, so the sum is).
#[inline(never)]
fn lead_fastest(search: Search, m: &Move, lead: &Lead) -> Result<f64, Error> {
    let (profile, dt, tf, rule) = search;
    let (q, tf2) = lead.rest(m, tf);
    let t = match q.j_max {
        Some(j_max) => limited_fastest(profile, dt, tf2, rule, &q, j_max).map(|(t, _)| t),
        None => crate::profile::per_profile!(profile, plain_fastest(dt, tf2, rule, &q)),
    }?;
    Ok((lead.steps() + (t / dt).round()) * dt)
}

/// [`axis_fastest`] of an axis without a jerk limit, after its lead-in
/// if it has one, whose search keeps its last feasible trial in `kept`
/// ([`kept_fastest`]).
#[inline]
fn fastest_keeping(
    (profile, dt, tf, rule): Search,
    m: &Move,
    lead: Option<&Lead>,
    kept: &mut Option<Kept>,
) -> Result<f64, Error> {
    use crate::profile::per_profile;
    match lead {
        None => per_profile!(profile, kept_fastest(dt, tf, rule, m, kept)),
        Some(lead) => {
            let (q, tf2) = lead.rest(m, tf);
            per_profile!(profile, kept_fastest(dt, tf2, rule, &q, kept))
                .map(|t| (lead.steps() + (t / dt).round()) * dt)
        }
    }
}

/// Where an axis's memo plan starts, `(p0, v0)`, and its time in a total
/// of `t_total`: after the lead-in its slot holds, if any (`None` where
/// no time is left for it).
#[inline]
fn main_part(plan: &AxisPlan, m: &Move, t_total: f64, dt: f64) -> ((f64, f64), Option<f64>) {
    match &plan.lead {
        None => ((m.p0, m.v0), Some(t_total)),
        Some(l) => (l.end(), main_time(l, t_total, dt)),
    }
}

/// The time left for the memo's plan after a lead-in, in a total of
/// `t_total` (a whole number of steps): `None` where none is left.
pub(crate) fn main_time(lead: &Lead, t_total: f64, dt: f64) -> Option<f64> {
    let k = (t_total / dt).round() - lead.steps();
    (k >= 1.).then_some(k * dt)
}

/// A plain axis planned at `t_total`, after its lead-in ([`lead_of`]) if it
/// has one.
#[inline]
pub(crate) fn plan_with(
    profile: Profile,
    dt: f64,
    tf: f64,
    m: &Move,
    lead: Option<&Lead>,
    t_total: f64,
) -> Result<AxisPlan, Error> {
    match lead {
        None => Solution::solve(profile, m, tf, t_total).map(AxisPlan::plain),
        Some(lead) => {
            let main = main_time(lead, t_total, dt).ok_or(Error::infeasible(t_total))?;
            AxisPlan::with_lead(profile, m, tf, *lead, main)
                .map_err(crate::state::infeasible_at(t_total))
        }
    }
}

/// An axis's header from its solution: its end `(pf, vf)`, its peak jerk
/// and its own duration.
fn axis_header(
    slowest: bool,
    m: &Move,
    sol: &Solution,
    (pf, vf): (f64, f64),
    peak_jerk: f64,
    duration: f64,
) -> AxisHeader {
    AxisHeader {
        slowest,
        v0: m.v0,
        pf,
        vf,
        af: sol.af,
        x: sol.x,
        y: sol.y,
        a1: sol.a1,
        v2: sol.v2,
        a3: sol.a3,
        peak_jerk,
        duration,
    }
}

/// `[0, horizon]` where the horizon is finite.
fn within(horizon: f64) -> Option<crate::closed::Windows> {
    (horizon < f64::INFINITY).then(|| crate::closed::Windows::up_to(horizon))
}

/// The memo's trial of a plain axis of profile `P`, inlined into the search
/// (the profile a constant, not a value the trial reads from memory).
struct PlainTrial<'a, const P: i32> {
    m: &'a Move,
    tf: f64,
}

impl<const P: i32> search::Trial for PlainTrial<'_, P> {
    #[inline(always)]
    fn feasible(&mut self, t_total: f64) -> Result<bool, Error> {
        Solution::trial(Const::<P>::PROFILE, self.m, self.tf, t_total)
    }
}

/// [`PlainTrial`] keeping its last feasible frame.
struct KeepingTrial<'a, const P: i32> {
    m: &'a Move,
    tf: f64,
    kept: &'a mut Option<Kept>,
}

impl<const P: i32> search::Trial for KeepingTrial<'_, P> {
    #[inline(always)]
    fn feasible(&mut self, t_total: f64) -> Result<bool, Error> {
        Solution::trial_keeping(Const::<P>::PROFILE, self.m, self.tf, t_total, self.kept)
    }
}

/// The memo's trial for one validated axis: Posicast's or the plain one.
#[inline(always)]
fn axis_trial(
    profile: Profile,
    dt: f64,
    tf: f64,
    (m, shaper): (&Move, Option<&Shaper>),
    t_total: f64,
) -> Result<bool, Error> {
    if m.has_state() {
        if let Some(lead) = lead_of(profile, dt, m)? {
            let (q, tf2) = lead.rest(m, tf);
            return match main_time(&lead, t_total, dt) {
                Some(t) => Solution::trial(profile, &q, tf2, t),
                None => Ok(false),
            };
        }
    }
    if let Some(shaper) = shaper {
        return Shaping::new(profile, m, shaper, tf, dt).feasible(t_total);
    }
    match m.cancelled_mode() {
        Some(pc) => problem(profile, dt, tf, m, pc).feasible(t_total),
        None => Solution::trial(profile, m, tf, t_total),
    }
}

/// A shaper's impulses in the numeric domain ([`in_domain`]), else
/// [`ErrorKind::OutOfDomain`] (a period near `DOMAIN_MAX` gives times past
/// it).
fn shaper_in_domain(shaper: Option<&Shaper>) -> Result<(), Error> {
    let Some(s) = shaper else { return Ok(()) };
    match s
        .times()
        .iter()
        .chain(s.amplitudes())
        .find(|&&x| !in_domain(x))
    {
        Some(&x) => Err(Error::of(ErrorKind::OutOfDomain, Field::Shaper, x)),
        None => Ok(()),
    }
}

/// A table column: which one could not be had ([`Sink::columns`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[doc(hidden)]
pub enum Column {
    /// Positions.
    P,
    /// Velocities.
    V,
    /// Accelerations.
    A,
}

impl Column {
    /// [`ErrorKind::Alloc`] of this column, of `n` segments.
    fn error(self, n: usize) -> Error {
        let field = match self {
            Column::P => Field::P,
            Column::V => Field::V,
            Column::A => Field::A,
        };
        Error::of(ErrorKind::Alloc, field, n as f64)
    }
}

/// Where a trajectory's columns go: owned `Vec`s for the Rust API,
/// `malloc`'d columns for the C ABI (so C gets one copy, built in place).
#[doc(hidden)]
pub trait Sink {
    /// Three zeroed columns of `n` doubles for the next axis; `Err` names
    /// the column that could not be had.
    fn columns(&mut self, n: usize) -> Result<[&mut [f64]; 3], Column>;
}

pub(crate) struct VecSink(pub(crate) Vec<Columns>);

impl Sink for VecSink {
    fn columns(&mut self, n: usize) -> Result<[&mut [f64]; 3], Column> {
        let column = |which, c| crate::table::column(n, which).map_err(|_| c);
        self.0.try_reserve(1).map_err(|_| Column::P)?;
        self.0.push(Columns {
            p: column(Field::P, Column::P)?,
            v: column(Field::V, Column::V)?,
            a: column(Field::A, Column::A)?,
        });
        let c = self.0.last_mut().expect("just pushed");
        Ok([&mut c.p, &mut c.v, &mut c.a])
    }
}

/// A generator's inputs over borrowed axes: what the Rust API and the C ABI
/// share (the C layer reads the moves into a stack array, so the search
/// allocates nothing).
#[derive(Debug, Clone, Copy)]
#[doc(hidden)]
pub struct Spec<'a> {
    /// The entry point (its checks' order and codes: [`Checks`]).
    pub entry: Entry,
    pub profile: Profile,
    pub dt: f64,
    pub tf: f64,
    pub rule: SearchRule,
    /// How the axes share their time (the legacy entry points: [`Sync::Time`]).
    pub sync: Sync,
    pub axes: &'a [Move],
    /// The axis count and axis 0's checks
    /// ([`crate::problem::Axis0::before_mode`] and `after_mode`) have been
    /// made already: the C layer makes them in the memo's order around its
    /// own arguments' checks.
    pub axis0_checked: bool,
}

/// The header values of a built trajectory; its columns are in the sink.
#[derive(Debug, Clone)]
#[doc(hidden)]
pub struct Built {
    /// Read by the C layer (jmFastest returns it).
    pub t_total: f64,
    pub header: Header,
    pub axes: AxisHeaders,
}

/// The axis headers of a built trajectory, at most [`MAX_AXES`] of them, in
/// place: so the C table modes allocate nothing but their table.
#[derive(Debug, Clone)]
#[doc(hidden)]
pub struct AxisHeaders {
    h: [AxisHeader; MAX_AXES],
    len: usize,
}

impl AxisHeaders {
    const EMPTY: AxisHeaders = AxisHeaders {
        h: [AxisHeader {
            slowest: false,
            v0: 0.,
            pf: 0.,
            vf: 0.,
            af: 0.,
            x: 0.,
            y: 0.,
            a1: 0.,
            v2: 0.,
            a3: 0.,
            peak_jerk: 0.,
            duration: 0.,
        }; MAX_AXES],
        len: 0,
    };

    /// Appends `a`; the callers have checked the axis count
    /// ([`Checks::axis_count`]), so there is always room.
    fn push(&mut self, a: AxisHeader) {
        if let Some(slot) = self.h.get_mut(self.len) {
            *slot = a;
            self.len += 1;
        }
    }
}

impl std::ops::Deref for AxisHeaders {
    type Target = [AxisHeader];
    fn deref(&self) -> &[AxisHeader] {
        &self.h[..self.len]
    }
}

impl Spec<'_> {
    /// Axis `i`'s shaper, if it has one.
    fn shaper(&self, i: usize) -> Option<&Shaper> {
        self.axes[i].cancel.shaper()
    }

    /// Whether axis `i` runs shaped (a shaper, or Posicast with a period
    /// above 0), which gives its later faults Posicast's codes.
    fn shaped(&self, i: usize) -> bool {
        self.axes[i].is_shaped()
    }

    /// The memo's checks of this request.
    fn checks(&self) -> Checks {
        Checks::new(self.entry, self.profile, self.dt, self.tf)
    }

    /// The axis count and axis 0's checks for `timing`, unless the caller
    /// has made them.
    #[inline(always)]
    fn head(&self, timing: Timing) -> Result<(), Error> {
        if self.axis0_checked {
            return Ok(());
        }
        let (c, n) = (self.checks(), self.axes.len());
        c.axis_count(n)?;
        let axis0 = c.axis0(n, &self.axes[0]);
        axis0.before_mode()?;
        axis0.after_mode(timing)
    }

    /// An error met on axis `i`, as reported: about that axis, with the
    /// codes of its run ([`Error::code`]).
    fn on(&self, i: usize) -> impl Fn(Error) -> Error + '_ {
        move |e| e.on_axis(i).when_shaped(self.shaped(i))
    }

    /// `jmTrial` over every axis: checks every input ([`Checks::first_fault`]),
    /// then the memo's trial per axis.
    pub(crate) fn trial(&self, t_total: f64) -> Result<bool, Error> {
        if let Some(line) = self.line(Timing::Fastest) {
            // On the line where the normalised move has a fastest time,
            // as `fastest` takes it.
            let unit = line.spec(self);
            if unit.fastest_time().is_ok() {
                return unit.trial(t_total).map_err(Error::global);
            }
        }
        if let Some(e) = self.checks().first_fault(Timing::Fastest, self.axes) {
            return Err(e);
        }
        for (i, m) in self.axes.iter().enumerate() {
            let shaper = self.shaper(i);
            let feasible = shaper_in_domain(shaper)
                .and_then(|()| axis_trial(self.profile, self.dt, self.tf, (m, shaper), t_total))
                .map_err(self.on(i))?;
            if !feasible {
                return Ok(false);
            }
        }
        if self.limited() {
            return Ok(self.limits_at(t_total)?.is_none());
        }
        Ok(true)
    }

    /// `jmFastestTime`: checks and searches axis by axis; allocates nothing.
    #[doc(hidden)]
    pub fn fastest_time(&self) -> Result<f64, Error> {
        if let Some(line) = self.line(Timing::Fastest) {
            if let Ok(t) = line.spec(self).fastest_time() {
                return Ok(t);
            }
        }
        // Sync::None: the longest of the axes' own times (each keeping its
        // position limits at its own time).
        if self.sync == Sync::None && self.axes.len() > 1 {
            self.head(Timing::Fastest)?;
            let (times, slowest) = self.each_fastest()?;
            return Ok(times[slowest]);
        }
        if let [m] = self.axes {
            // The usual call: its one axis (a valid count), without the
            // slowest-axis loop.
            if !self.axis0_checked {
                let c = self.checks();
                let axis0 = c.axis0(1, m);
                axis0.before_mode()?;
                axis0.after_mode(Timing::Fastest)?;
            }
            let (t, known) = self.axis_time(0)?;
            if m.p_limits.is_some() {
                return Ok(self.limited_fastest(t, 0, known)?.0);
            }
            return Ok(t);
        }
        self.head(Timing::Fastest)?;
        Ok(self.fastest_of()?.0)
    }

    /// Axis `i`'s fastest time, after its checks (axis 0's are
    /// [`Spec::head`]'s).
    #[inline(always)]
    fn axis_time(&self, i: usize) -> Result<(f64, Known), Error> {
        let (m, shaper) = (&self.axes[i], self.shaper(i));
        if i > 0 {
            self.checks().axis(i, m)?;
        }
        if let Err(e) = shaper_in_domain(shaper) {
            return Err(self.on(i)(e));
        }
        axis_fastest(self.profile, self.dt, self.tf, self.rule, (m, shaper)).map_err(self.on(i))
    }

    /// The fastest time of the axes and the first slowest axis (every axis then runs at the slowest one's time),
    /// from the borrowed slice: no allocation, so the C ABI's
    /// `jmFastestTime` uses it directly. Each axis is checked just before it
    /// is searched, as the memo's multi-axis loop calls `jmCalcTrajectory`
    /// per axis: a later axis's bad input is found only after the earlier
    /// axes' searches succeed.
    fn fastest_of(&self) -> Result<(f64, usize), Error> {
        let (mut best, mut known) = ((0., 0), Known::Nothing);
        for i in 0..self.axes.len() {
            let (t, k) = self.axis_time(i)?;
            if t > best.0 {
                (best, known) = ((t, i), k);
            }
        }
        if self.limited() {
            // What is known of one axis's plans (limited_fastest reads it
            // only for a single axis), as the single-axis call has it.
            return self.limited_fastest(best.0, best.1, known);
        }
        Ok(best)
    }

    /// Whether any axis has position limits.
    fn limited(&self) -> bool {
        self.axes.iter().any(|m| m.p_limits.is_some())
    }

    /// The quickest-stop check of every axis with position limits
    /// ([`range::quickest_stop`]), from where its plan starts: after its
    /// lead-in, or at a shaped axis's inner move.
    fn stop_checks(&self) -> Result<(), Error> {
        let (profile, dt) = (self.profile, self.dt);
        for (i, m) in self.axes.iter().enumerate() {
            let Some(limits) = m.p_limits else { continue };
            let check = || {
                let lead = lead_of(profile, dt, m)?;
                // Where the plan starts and the position it heads for (a
                // shaped axis's inner move's, which ends `vf` times the
                // lag before the target: only a fixed target is checked).
                let (start, to, a_max, j_max) = match (self.shaper(i), m.cancelled_mode(), &lead) {
                    (_, _, Some(l)) => (l.end(), m.pf, m.a_max, m.j_max),
                    // A shaped or Posicast axis's inner move may be held
                    // to any jerk limit from `j_max/gain` up, or none (the
                    // command keeping `j_max`): its quickest stop is the
                    // one with no jerk limit.
                    (Some(s), _, None) => {
                        let lead = Shaping::new(profile, m, s, self.tf, dt).lead;
                        let to = m.pf - m.vf * (s.duration() - lead);
                        ((m.p0 + m.v0 * lead, m.v0), to, m.a_max / s.gain(), None)
                    }
                    (None, Some(pc), None) => {
                        let lead = pc.lead(dt);
                        (
                            (m.p0 + m.v0 * lead, m.v0),
                            m.pf - m.vf * lead,
                            m.a_max,
                            None,
                        )
                    }
                    (None, None, None) => ((m.p0, m.v0), m.pf, m.a_max, m.j_max),
                };
                let stop = (start, to, lead.as_ref(), a_max, j_max);
                range::quickest_stop(stop, profile, m, limits, self.tf)
            };
            check().map_err(self.on(i))?;
        }
        Ok(())
    }

    /// Why axis `i`'s motion at `t_total` is not within its position
    /// limits, if it has them and is not: its moving target outside them
    /// at `t_total` (about `pf`, the target's position then), or its path
    /// ([`ErrorKind::OutsidePositionLimits`] about `t_total`).
    fn outside(&self, i: usize, motion: &Motion, t_total: f64) -> Result<f64, Verdict> {
        let m = &self.axes[i];
        let Some(limits) = m.p_limits else {
            return Ok(f64::NEG_INFINITY);
        };
        let tol = range::tolerance(limits, m);
        let out = |field, x, by| {
            Verdict::Out(
                self.on(i)(Error::of(ErrorKind::OutsidePositionLimits, field, x)),
                by,
            )
        };
        if self.tf != 0. {
            let (pfp, _) = target(m.pf, m.vf, m.af, self.tf, t_total);
            if !range::inside((pfp, pfp), limits, tol) {
                return Err(out(Field::Pf, pfp, None));
            }
        }
        let r = range::motion_range(motion, t_total);
        // How far past its limits the path goes, each side over its
        // bound's reach (below 0 inside them).
        let by = range::excess(r, limits, m);
        if !range::inside(r, limits, tol) {
            return Err(out(Field::TTotal, t_total, Some(by)));
        }
        Ok(by)
    }

    /// Whether every axis can make its move at `t_total` and every axis
    /// with position limits stays within them: `None` if so, else why not
    /// (an axis infeasible there, or [`Spec::outside`]).
    fn limits_at(&self, t_total: f64) -> Result<Option<Error>, Error> {
        Ok(match self.limits_from(t_total, false)? {
            Verdict::Inside(_) => None,
            Verdict::Out(e, _) => Some(e),
        })
    }

    /// [`Spec::limits_at`], with how far past its limits the path goes;
    /// `past_fastest` where `t_total` is at or past every axis's own
    /// fastest time, so that an axis that moves from rest to rest (no
    /// lead-in, shaper or Posicast, a fixed target) is feasible there, and
    /// its path, whose velocity never changes sign, is the span of its
    /// ends, which its limits hold: it is not planned.
    fn limits_from(&self, t_total: f64, past_fastest: bool) -> Result<Verdict, Error> {
        let mut worst = f64::NEG_INFINITY;
        for i in 0..self.axes.len() {
            if past_fastest && self.rests_to_rest(i) {
                continue;
            }
            let motion = match self.motion(i, t_total) {
                Ok(motion) => motion,
                Err(e) if e.is_infeasible() => return Ok(Verdict::Out(self.on(i)(e), None)),
                Err(e) => return Err(self.on(i)(e)),
            };
            match self.outside(i, &motion, t_total) {
                Ok(by) => worst = worst.max(by),
                Err(v) => return Ok(v),
            }
        }
        Ok(Verdict::Inside(worst))
    }

    /// Whether axis `i` moves from rest to rest toward a fixed target,
    /// with no lead-in, shaper or Posicast: its velocity never changes
    /// sign, and every time from its fastest on is feasible.
    fn rests_to_rest(&self, i: usize) -> bool {
        let m = &self.axes[i];
        m.v0 == 0.
            && m.vf == 0.
            && m.af == 0.
            && self.tf == 0.
            && !m.has_state()
            && !m.is_shaped()
            && self.shaper(i).is_none()
    }

    /// The fastest time within the position limits, from `t_fast`, the
    /// fastest without them: `t_fast`, then (past the limits there) the
    /// quickest-stop checks and later whole multiples of `dt`, `n + k` with
    /// `k` from 1 up to 2^53, each step at most 8 times the last
    /// ([`next_step`]: the secant or inverse quadratic of how far past its
    /// limits the path goes, or doubling) or, where the last two had one
    /// motion each, from the secant in its coast velocity
    /// ([`coast_secant`]), and back from the first within
    /// the limits to where that stretch of times begins
    /// ([`Spec::back_to_limits`]), so that a step less leaves them (or
    /// cannot make the move). Where no such step
    /// is within the limits, every multiple up to [`LIMIT_TRIES`] steps
    /// past `t_fast` is tried in turn, so that a stretch between the steps
    /// is not passed over before the request is refused. None is
    /// [`ErrorKind::OutsidePositionLimits`]: about the moving target if it
    /// was outside its limits at every time tried, else about no input.
    fn limited_fastest(
        &self,
        t_fast: f64,
        slowest: usize,
        known: Known,
    ) -> Result<(f64, usize), Error> {
        // One plain axis, at its own fastest time (so feasible there), whose
        // every plan stays inside: no plan need be made to know it (nor its
        // quickest stop checked: that stop is within the bound too). So
        // where every plan at that time keeps its velocity's sign, and its
        // ends are inside; or where it has one plan, and that plan's range,
        // widened by how far the plan the solve makes can be from it, is
        // inside.
        if let ([m], Some(limits)) = (self.axes, self.axes[0].p_limits) {
            let inside = |(lo, hi): (f64, f64)| lo >= limits.0 && hi <= limits.1;
            if let Known::Candidate(c, at) = known {
                let keeps_sign = c.keeps_sign_at(at.t_total, at.v0, at.v_end);
                if keeps_sign && inside((m.p0.min(m.pf), m.p0.max(m.pf))) {
                    return Ok((t_fast, slowest));
                }
            }
            let bound = range::plain_bound(self.profile, m, self.tf);
            if bound.is_some_and(inside) && self.shaper(0).is_none() {
                return Ok((t_fast, slowest));
            }
        }
        let n = (t_fast / self.dt).round();
        let at = |k: f64| if k == 0. { t_fast } else { (n + k) * self.dt };
        let mut target_outside = true;
        let mut first = None;
        let mut axis = None;
        let mut note = |e: Error| {
            target_outside &= e.field() == Some("pf");
            if e.kind() == ErrorKind::OutsidePositionLimits {
                axis = e.axis();
            }
            first.get_or_insert(e);
        };
        // Where the axis has one motion at each time tried, the step at
        // which the motion coasting at `v` makes the move.
        let coast_step = |v: f64| match known {
            Known::Candidate(_, p) => p.coast_time(v) / self.dt - n,
            Known::Nothing => f64::NAN,
        };
        // Steps past t_fast, each at most 8 times the last (doubling where
        // the excess gives no estimate), or where the one motion's coast
        // velocity is known at the last two, from it; then back to where
        // that stretch of times within the limits begins.
        let (verdict, v0) = self.verdict_at(known, at(0.))?;
        let by0 = match verdict {
            Verdict::Inside(_) => return Ok((t_fast, slowest)),
            Verdict::Out(e, by) => {
                // Past the limits at the fastest time: a start that cannot
                // stop inside them is refused before any later time is
                // tried. (Where the fastest plan is inside, every axis has
                // stopped in time.)
                self.stop_checks()?;
                note(e);
                by
            }
        };
        let mut last = (0., by0);
        let mut before: [Option<(f64, f64)>; 2] = [None; 2];
        // The last two steps' excess and coast velocity, where known.
        let mut coasts = [None, by0.zip(v0).map(|(b, v)| (0., b, v))];
        let mut step = 1.;
        while n + step <= search::MAX_STEPS {
            let (verdict, v) = self.verdict_at(known, at(step))?;
            match verdict {
                Verdict::Inside(by) => {
                    // (coasts[1], where known, is the last step's.)
                    let ends = ((last.0, last.1, coasts[1].map(|c| c.2)), (step, by, v));
                    let hi = self.back_to_limits((&at, known, &coast_step), ends)?;
                    return Ok((at(hi), slowest));
                }
                Verdict::Out(e, by) => {
                    note(e);
                    coasts = [coasts[1], by.zip(v).map(|(b, v)| (step, b, v))];
                    if let (Some(b), Some(l)) = (by, last.1) {
                        before = [Some((last.0, l)), before[0]];
                        last = (step, Some(b));
                    } else {
                        before = [None; 2];
                        last = (step, by);
                    }
                }
            }
            step = match coasts {
                [Some(a), Some(b)] => coast_secant(a, b, &coast_step),
                _ => None,
            }
            .unwrap_or_else(|| next_step(before, last));
        }
        for k in 1..=LIMIT_TRIES {
            match self.limits_from(at(k as f64), true)? {
                Verdict::Inside(_) => return Ok((at(k as f64), slowest)),
                Verdict::Out(e, _) => note(e),
            }
        }
        match (first, axis) {
            (Some(e), _) if target_outside => Err(e),
            (_, Some(i)) => Err(Error::new(ErrorKind::OutsidePositionLimits).on_axis(i)),
            _ => Err(Error::new(ErrorKind::OutsidePositionLimits)),
        }
    }

    /// [`Spec::limits_from`] at `t_total`, the fastest time or one the
    /// lengthening tries past it: where a single plain jerk-limited axis
    /// has one plan then ([`crate::jerk::Candidate::unique_motion`]), that
    /// plan's range ([`range::unique_range`]) decides where it is inside
    /// the limits, or outside them, by more than how far the solve's own
    /// plan can be from it; else the solve's.
    fn verdict_at(&self, known: Known, t_total: f64) -> Result<(Verdict, Option<f64>), Error> {
        if let ([m], Known::Candidate(c, at), Some(limits), Some(j_max)) =
            (self.axes, known, self.axes[0].p_limits, self.axes[0].j_max)
        {
            let at = crate::jerk::Problem { t_total, ..at };
            let one = c.unique_motion(&at);
            let range =
                one.and_then(|one| range::unique_range(self.profile, m, t_total, j_max, one));
            if let (Some((r, margin)), Some((v2, _))) = (range, one) {
                let by = range::excess(r, limits, m);
                if r.0 - margin >= limits.0 && r.1 + margin <= limits.1 {
                    return Ok((Verdict::Inside(by), Some(v2)));
                }
                // The least the plan's range can be, with its ends.
                let least = (
                    (r.0 + margin).min(m.p0).min(m.pf),
                    (r.1 - margin).max(m.p0).max(m.pf),
                );
                if !range::inside(least, limits, range::tolerance(limits, m)) {
                    let e = Error::of(ErrorKind::OutsidePositionLimits, Field::TTotal, t_total);
                    return Ok((Verdict::Out(self.on(0)(e), Some(by)), Some(v2)));
                }
            }
        }
        Ok((self.limits_from(t_total, true)?, None))
    }

    /// The first step within the limits after `below` (outside them, or
    /// infeasible, with how far outside where it is known) up to `hi`
    /// (within them, `by` below 0 or nearly), of the stretch that ends at
    /// `hi`: regula falsi on how far outside the path goes (in the coast
    /// velocity where both ends had one motion, as [`coast_secant`]), the
    /// Illinois variant (an end kept twice in a row counts half), a
    /// bisection where an end's excess is unknown, until the two are a step
    /// apart.
    fn back_to_limits(
        &self,
        (at, known, coast_step): (&impl Fn(f64) -> f64, Known, &impl Fn(f64) -> f64),
        ends: Ends,
    ) -> Result<f64, Error> {
        let ((mut lo, mut e_lo, mut v_lo), (mut hi, e_hi, mut v_hi)) = ends;
        let mut e_hi = Some(e_hi);
        let mut side = 0i8;
        while hi - lo > 1. {
            let mid = match (e_lo, e_hi) {
                (Some(a), Some(b)) if a > 0. && a.is_finite() && b <= 0. && b.is_finite() => {
                    // Where both ends' one motion is known, the first step
                    // at or past the time of the coast velocity the secant
                    // through them gives.
                    let by_coast = v_lo
                        .zip(v_hi)
                        .map(|(x, y)| coast_step(x + (y - x) * a / (a - b)).ceil())
                        .filter(|k| k.is_finite());
                    by_coast.unwrap_or_else(|| (lo + (hi - lo) * a / (a - b)).round())
                }
                _ => (0.5 * (lo + hi)).floor(),
            }
            .clamp(lo + 1., hi - 1.);
            let (verdict, v) = self.verdict_at(known, at(mid))?;
            match verdict {
                Verdict::Inside(by) => {
                    (hi, e_hi, v_hi) = (mid, Some(by), v);
                    if side == 1 {
                        e_lo = e_lo.map(|e| 0.5 * e);
                    }
                    side = 1;
                }
                Verdict::Out(_, by) => {
                    (lo, e_lo, v_lo) = (mid, by, v);
                    if side == -1 {
                        e_hi = e_hi.map(|e| 0.5 * e);
                    }
                    side = -1;
                }
            }
        }
        Ok(hi)
    }

    /// A given time's check of the position limits: the quickest-stop
    /// checks, then each limited axis's motion at `t_total` within its
    /// limits (an axis that cannot make its move then is left to the
    /// solve, which says so).
    fn fixed_limits(&self, t_total: f64) -> Result<(), Error> {
        self.stop_checks()?;
        match self.limits_at(t_total)? {
            Some(e) if e.kind() == ErrorKind::OutsidePositionLimits => Err(e),
            _ => Ok(()),
        }
    }

    /// `jmFastest` or `jmSpecifyTime`, with the columns written into `sink`.
    /// In the memo's order ([`Checks`]): the axis count, axis 0, for a given
    /// time the time, then each axis is searched or solved, a later one
    /// checked only after the earlier ones are.
    #[doc(hidden)]
    pub fn generate_into(&self, timing: Timing, sink: &mut impl Sink) -> Result<Built, Error> {
        if let Some(line) = self.line(timing) {
            let mut scratch = VecSink(Vec::new());
            if let Ok(unit) = line.spec(self).generate_into(timing, &mut scratch) {
                let slowest = (timing == Timing::Fastest).then_some(line.binding);
                return self.build_phase(&line, (&unit, &scratch), slowest, sink);
            }
        }
        self.head(timing)?;
        let (t_total, slowest) = match timing {
            Timing::Fastest if self.sync == Sync::None => {
                let (times, slowest) = self.each_fastest()?;
                return self.build_each(&times, slowest, sink);
            }
            Timing::Fastest => {
                let (t, i) = self.fastest_of()?;
                (t, Some(i))
            }
            Timing::Fixed(t) => (t, None),
        };
        let n = steps(t_total, self.dt).map_err(|e| e.when_shaped(self.shaped(0)))?;
        if slowest.is_none() && self.limited() {
            self.fixed_limits(t_total)?;
        }
        self.build(t_total, n, slowest, sink)
    }

    /// Every axis's motion at the fastest or the given time, without a
    /// table (so its cost does not grow with `T/dt`), in the checks' order
    /// of [`Spec::generate_into`]: how the axes share their time, and the
    /// motions: one per axis, or for [`Sync::Phase`] the one normalised
    /// motion, with its line.
    pub(crate) fn plan(&self, timing: Timing) -> Result<PlannedAxes, Error> {
        if let Some(line) = self.line(timing) {
            if let Ok((timed, axes, _)) = line.spec(self).plan(timing) {
                let slowest = (timing == Timing::Fastest).then_some(line.binding);
                let timed = Timed::common(Sync::Phase, timed.t_total, slowest);
                return Ok((timed, axes, Some(line)));
            }
        }
        self.head(timing)?;
        if self.sync == Sync::None && timing == Timing::Fastest {
            let (times, slowest) = self.each_fastest()?;
            let mut axes = Vec::with_capacity(self.axes.len());
            for (i, &t) in times.iter().enumerate().take(self.axes.len()) {
                axes.push(self.motion(i, t).map_err(self.on(i))?);
            }
            let timed = Timed {
                sync: Sync::None,
                t_total: times[slowest],
                slowest: Some(slowest),
                times,
            };
            return Ok((timed, axes, None));
        }
        let (t_total, slowest) = match timing {
            Timing::Fastest => {
                let (t, i) = self.fastest_of()?;
                (t, Some(i))
            }
            Timing::Fixed(t) => (t, None),
        };
        let mut axes = Vec::with_capacity(self.axes.len());
        for (i, m) in self.axes.iter().enumerate() {
            if slowest.is_none() && i > 0 {
                self.checks().axis(i, m)?;
            }
            axes.push(self.motion(i, t_total).map_err(self.on(i))?);
        }
        if slowest.is_none() && self.limited() {
            self.stop_checks()?;
            for (i, motion) in axes.iter().enumerate() {
                if let Err(Verdict::Out(e, _)) = self.outside(i, motion, t_total) {
                    return Err(e);
                }
            }
        }
        Ok((Timed::common(Sync::Time, t_total, slowest), axes, None))
    }

    /// Axis `i`'s motion at `t_total`.
    fn motion(&self, i: usize, t_total: f64) -> Result<Motion, Error> {
        let (m, dt, profile) = (&self.axes[i], self.dt, self.profile);
        shaper_in_domain(self.shaper(i))?;
        let lead = lead_of(profile, dt, m)?;
        Ok(match (self.shaper(i), m.cancelled_mode()) {
            (Some(shaper), _) => Motion::Shaped(Convolved::shaper(
                &Shaping::new(profile, m, shaper, self.tf, dt),
                t_total,
            )?),
            (None, Some(pc)) => Motion::Shaped(Convolved::posicast(
                &problem(profile, dt, self.tf, m, pc),
                t_total,
            )?),
            (None, None) => {
                Motion::Plan(plan_with(profile, dt, self.tf, m, lead.as_ref(), t_total)?)
            }
        })
    }

    /// The plans of plain axes at their fastest common time, into `out`,
    /// without allocating: what an online planner re-plans with. Where
    /// an axis cannot make the move at the slowest axis's time (its
    /// feasible times need not be an up-set), the time grows a step at a
    /// time, up to [`COMMON_TRIES`] steps, until every axis can.
    ///
    /// `checked`: the caller has found every check passed already (its
    /// values all in the domain and within the rules), so the memo's
    /// order of checks is not run. An axis's plan at the time its own
    /// search settled on is built from that search's last trial
    /// ([`Kept`]), bit for bit the solve's. `slowest`: the axis to search
    /// first ([`Spec::plan_slowest_first`]), and then the one whose time
    /// was taken. `heads`: where an axis's lead-in starts with the rest of
    /// the region its last plan is in (none past its end).
    pub(crate) fn plan_plain_into(
        &self,
        out: &mut [AxisPlan],
        checked: bool,
        slowest: &mut usize,
        heads: &[Option<Segment>],
    ) -> Result<f64, Error> {
        if !checked {
            if let Some(e) = self.checks().first_fault(Timing::Fastest, self.axes) {
                return Err(e);
            }
        }
        match self.plan_slowest_first(out, slowest, heads) {
            Some(t) => Ok(t),
            None => self.plan_each_into(out, heads),
        }
    }

    /// [`Spec::plan_plain_into`] axis by axis, its checks passed: each
    /// axis's fastest time, then all of them at the slowest one.
    fn plan_each_into(
        &self,
        out: &mut [AxisPlan],
        heads: &[Option<Segment>],
    ) -> Result<f64, Error> {
        let (profile, dt, tf, rule) = (self.profile, self.dt, self.tf, self.rule);
        // Each axis's lead-in (made once, in its slot), the move after it,
        // and its fastest time: the checks above are every check the
        // search makes.
        let mut kept: [Option<Kept>; MAX_AXES] = [None; MAX_AXES];
        let mut t_fast: f64 = 0.;
        for (i, m) in self.axes.iter().enumerate() {
            let slot = out[i].lead_mut();
            let head = heads.get(i).copied().flatten();
            lead_into(profile, dt, m, slot, head).map_err(|e| e.on_axis(i))?;
            let keep = &mut kept[i];
            let search = (profile, dt, tf, rule);
            let t = match slot {
                None if m.j_max.is_some() => {
                    crate::profile::per_profile!(profile, plain_fastest(dt, tf, rule, m))
                }
                Some(lead) if m.j_max.is_some() => lead_fastest(search, m, lead),
                lead => fastest_keeping(search, m, lead.as_ref(), keep),
            }
            .map_err(|e| e.on_axis(i))?;
            t_fast = t_fast.max(t);
        }
        let mut last = Error::infeasible(t_fast);
        for k in 0..=COMMON_TRIES {
            let t_total = t_fast + k as f64 * dt;
            let mut all = true;
            for (i, m) in self.axes.iter().enumerate() {
                let plan = &mut out[i];
                let (start, main) = main_part(plan, m, t_total, dt);
                let Some(main) = main else {
                    last = Error::infeasible(t_total).on_axis(i);
                    all = false;
                    break;
                };
                let done = match kept[i]
                    .as_ref()
                    .and_then(|kp| kp.solution(profile, start, main))
                {
                    Some(Ok(s)) => {
                        plan.set_main(s, (m.p0, m.v0));
                        Ok(())
                    }
                    _ => plan
                        .solve_main(profile, m, tf, main)
                        .map_err(crate::state::infeasible_at(t_total)),
                };
                match done {
                    Ok(()) => {}
                    Err(e) if e.is_infeasible() => {
                        last = Error::infeasible(t_total).on_axis(i);
                        all = false;
                        break;
                    }
                    Err(e) => return Err(e.on_axis(i)),
                }
            }
            if all {
                return Ok(t_total);
            }
        }
        Err(last)
    }

    /// [`Spec::plan_plain_into`] of plain axes without a jerk limit,
    /// searched with [`SearchRule::Shortest`], by their slowest axis: the
    /// axis `slowest` says (the last plan's slowest, say) is searched
    /// alone, and every other one is solved once, at the time found.
    /// Where each of them is feasible there, none is slower (the search
    /// finds an axis's shortest feasible time, which is then no later), so
    /// that time is the slowest axis's, and the plans are those the
    /// axis-by-axis search makes, bit for bit, with one solve in place of
    /// each other axis's search and solve. An axis that is not feasible
    /// there is searched next, up to once an axis, and `slowest` is left
    /// at the axis whose time it was. `None` where any of that does not
    /// hold, or anything fails: the caller then plans axis by axis (and
    /// finds the error, in the memo's order).
    fn plan_slowest_first(
        &self,
        out: &mut [AxisPlan],
        slowest: &mut usize,
        heads: &[Option<Segment>],
    ) -> Option<f64> {
        use crate::profile::per_profile;
        let (profile, dt, tf) = (self.profile, self.dt, self.tf);
        if self.rule != SearchRule::Shortest {
            return None;
        }
        // Each axis's lead-in, in its slot.
        for (i, m) in self.axes.iter().enumerate() {
            if m.j_max.is_some() {
                return None;
            }
            let head = heads.get(i).copied().flatten();
            lead_into(profile, dt, m, out[i].lead_mut(), head).ok()?;
        }
        let n = self.axes.len();
        let mut s = self.looks_slowest(out, *slowest);
        'search: for _ in 0..n {
            let mut kept: Option<Kept> = None;
            let search = (profile, dt, tf, self.rule);
            let lead = out[s].lead.as_ref();
            let t_total = fastest_keeping(search, &self.axes[s], lead, &mut kept).ok()?;
            for (i, m) in self.axes.iter().enumerate() {
                let plan = &mut out[i];
                let (start, main) = main_part(plan, m, t_total, dt);
                let Some(main) = main else {
                    s = i;
                    continue 'search;
                };
                let mine = kept.as_ref().filter(|_| i == s);
                let done = match mine.and_then(|kp| kp.solution(profile, start, main)) {
                    Some(sol) => sol.map(|sol| plan.set_main(sol, (m.p0, m.v0))),
                    None => plan.solve_main_with(m, tf, main, |q, tf, t| {
                        per_profile!(profile, solve_at(q, tf, t))
                    }),
                };
                match done {
                    Ok(()) => {}
                    Err(e) if e.is_infeasible() && i != s => {
                        s = i;
                        continue 'search;
                    }
                    Err(_) => return None,
                }
            }
            *slowest = s;
            return Some(t_total);
        }
        None
    }

    /// The axis of these plain axes that looks slowest, from their
    /// lead-ins in `out` ([`rough_time`]): `hint` (the last plan's slowest)
    /// unless another looks slower by more than 0.1%. A guess, which
    /// chooses the axis [`Spec::plan_slowest_first`] searches first.
    fn looks_slowest(&self, out: &[AxisPlan], hint: usize) -> usize {
        let n = self.axes.len();
        let mut s = if hint < n { hint } else { 0 };
        if n == 1 {
            return s;
        }
        let mut guesses = [0.; MAX_AXES];
        for ((g, m), plan) in guesses.iter_mut().zip(self.axes).zip(out) {
            *g = match &plan.lead {
                None => rough_time(self.profile, m, (m.p0, m.v0)),
                Some(l) => l.len() + rough_time(self.profile, m, l.end()),
            };
        }
        for (i, &g) in guesses[..n].iter().enumerate() {
            if g > guesses[s] * (1. + 1e-3) {
                s = i;
            }
        }
        s
    }

    /// The tables of a plan already made ([`Spec::plan`]), timed as it
    /// was, with its line if it is phase-synchronised: what
    /// [`Spec::generate_into`] builds.
    pub(crate) fn build_at(
        &self,
        timed: &Timed,
        line: Option<&Line>,
        sink: &mut impl Sink,
    ) -> Result<Built, Error> {
        let (t_total, slowest) = (timed.t_total, timed.slowest);
        if let Some(line) = line {
            let mut scratch = VecSink(Vec::new());
            let unit = line
                .spec(self)
                .generate_into(Timing::Fixed(t_total), &mut scratch)
                .map_err(Error::global)?;
            return self.build_phase(line, (&unit, &scratch), slowest, sink);
        }
        if timed.sync == Sync::None {
            return self.build_each(&timed.times, slowest.unwrap_or(0), sink);
        }
        let n = steps(t_total, self.dt).map_err(|e| e.when_shaped(self.shaped(0)))?;
        self.build(t_total, n, slowest, sink)
    }

    /// Solves and tabulates axis `i` at `t_total` (`n` steps) into the
    /// sink's columns of `cols >= n` rows: its solution and its end
    /// `(pf, vf)`. Rows past `n` hold the end state as the table's own
    /// extrapolation past its end does ([`hold`]); with `cols == n` (every
    /// table but a shorter axis's of [`Sync::None`]) there are none.
    fn build_axis(
        &self,
        i: usize,
        t_total: f64,
        n: usize,
        cols: usize,
        sink: &mut impl Sink,
    ) -> Result<(Solution, (f64, f64), f64), Error> {
        let (m, dt) = (&self.axes[i], self.dt);
        shaper_in_domain(self.shaper(i))?;
        if let Some(lead) = lead_of(self.profile, dt, m)? {
            let plan = plan_with(self.profile, dt, self.tf, m, Some(&lead), t_total)?;
            let s = plan.main;
            let [p, v, a] = sink.columns(cols).map_err(|c| c.error(cols))?;
            fit_into(0., dt, &plan, &mut p[..n], &mut v[..n], &mut a[..n]);
            hold(s.end(), s.af, dt, [&mut p[n..], &mut v[n..], &mut a[n..]]);
            return Ok((s, s.end(), plan.peak_jerk()));
        }
        Ok(match (self.shaper(i), m.cancelled_mode()) {
            (Some(shaper), _) => {
                let shaping = Shaping::new(self.profile, m, shaper, self.tf, dt);
                // The inner move solved once (under a jerk limit, its own
                // limit searched once), for the table and the peak jerk.
                let plan = Convolved::shaper(&shaping, t_total)?;
                let shaped = ShaperSampler::new(&shaping, *plan.inner());
                let end = target(m.pf, m.vf, m.af, self.tf, t_total);
                let [p, v, a] = sink.columns(cols).map_err(|c| c.error(cols))?;
                fit_into(0., dt, &shaped, &mut p[..n], &mut v[..n], &mut a[..n]);
                hold(
                    end,
                    shaped.inner.af,
                    dt,
                    [&mut p[n..], &mut v[n..], &mut a[n..]],
                );
                (shaped.inner, end, plan.peak_jerk(t_total))
            }
            (None, Some(pc)) => {
                let pc_problem = problem(self.profile, dt, self.tf, m, pc);
                let plan = Convolved::posicast(&pc_problem, t_total)?;
                let shaped = PosicastInner::new(&pc_problem, *plan.inner())?;
                let end = target(m.pf, m.vf, m.af, self.tf, t_total);
                let [p, v, a] = sink.columns(cols).map_err(|c| c.error(cols))?;
                fit_into(
                    0.,
                    dt,
                    &shaped.sampler(),
                    &mut p[..n],
                    &mut v[..n],
                    &mut a[..n],
                );
                hold(
                    end,
                    shaped.inner.af,
                    dt,
                    [&mut p[n..], &mut v[n..], &mut a[n..]],
                );
                (shaped.inner, end, plan.peak_jerk(t_total))
            }
            (None, None) => {
                let s = Solution::solve(self.profile, m, self.tf, t_total)?;
                let [p, v, a] = sink.columns(cols).map_err(|c| c.error(cols))?;
                fit_into(0., dt, &s, &mut p[..n], &mut v[..n], &mut a[..n]);
                hold(
                    (s.pfp, s.vfp),
                    s.af,
                    dt,
                    [&mut p[n..], &mut v[n..], &mut a[n..]],
                );
                (s, (s.pfp, s.vfp), s.peak_jerk())
            }
        })
    }

    /// Solves and tabulates every axis at `t_total` (the slowest axis's time); the header comes
    /// from the slowest axis (or axis 0 for a specified time).
    fn build(
        &self,
        t_total: f64,
        n: usize,
        slowest: Option<usize>,
        sink: &mut impl Sink,
    ) -> Result<Built, Error> {
        let dt = self.dt;
        let lead = slowest.unwrap_or(0);
        let mut header = Header {
            n_t: n,
            t_first: 0.,
            dt,
            t1: 0.,
            t2: 0.,
            t3: 0.,
            sync: Sync::Time,
        };
        let mut axes = AxisHeaders::EMPTY;
        for (i, m) in self.axes.iter().enumerate() {
            // A searched time has checked every axis; a given one only axis 0.
            if slowest.is_none() && i > 0 {
                self.checks().axis(i, m)?;
            }
            let (sol, (pf, vf), peak_jerk) = self
                .build_axis(i, t_total, n, n, sink)
                .map_err(self.on(i))?;
            if i == lead {
                header.t1 = sol.t1;
                header.t2 = sol.t2;
                header.t3 = sol.t3;
            }
            axes.push(axis_header(
                slowest == Some(i),
                m,
                &sol,
                (pf, vf),
                peak_jerk,
                t_total,
            ));
        }
        Ok(Built {
            t_total,
            header,
            axes,
        })
    }
}

/// What [`Spec::plan`] makes: how the axes share their time, the motions,
/// and for [`Sync::Phase`] the line the one motion is scaled along.
pub(crate) type PlannedAxes = (Timed, Vec<Motion>, Option<Line>);

/// How a planned request shares its time, from which its table is built
/// again ([`Spec::build_at`]): the mode used, the total time (the longest
/// axis's), the slowest axis of a fastest request, and each axis's own
/// time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Timed {
    pub(crate) sync: Sync,
    pub(crate) t_total: f64,
    pub(crate) slowest: Option<usize>,
    pub(crate) times: [f64; MAX_AXES],
}

impl Timed {
    /// Every axis at `t_total`.
    fn common(sync: Sync, t_total: f64, slowest: Option<usize>) -> Timed {
        Timed {
            sync,
            t_total,
            slowest,
            times: [t_total; MAX_AXES],
        }
    }
}

/// How far (relative) an axis's start or end velocity may be from the
/// line's, `c·Δp_i`, for [`Sync::Phase`] to apply: a few thousand ulps, so
/// that velocities computed as `c·Δp_i` by a caller pass, while any visible
/// departure from the line does not. The motion then starts and ends at the
/// line's velocities (the header and the extrapolations keep the given ones).
const ALONG_TOL: f64 = 1e-12;

/// A phase-synchronised request ([`Sync::Phase`]): one normalised move,
/// which every axis scales, `p_i = p0_i + r_i·s`.
///
/// The normalised move runs from 0 to `len`, the longest axis's `|Δp|`,
/// rather than to 1, and `r_i = Δp_i/len` is in `[-1, 1]`: the same motion
/// as one from 0 to 1 scaled by `len`, but its limits (the least of
/// `v_max_i/|r_i|`, ...) are at least the least of the axes' own and at most
/// the longest axis's, so they are in the numeric domain whenever the
/// axes' are (from 0 to 1, a move of 1e90 with limits of 1e-90 would ask
/// for 1e-180), and where every axis moves alike the normalised move is
/// their own move exactly (`r = ±1`), so it takes their time.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Line {
    /// The normalised move, from 0 to `len`.
    unit: Move,
    len: f64,
    /// The number of axes.
    pub(crate) n: usize,
    p0: [f64; MAX_AXES],
    pf: [f64; MAX_AXES],
    v0: [f64; MAX_AXES],
    vf: [f64; MAX_AXES],
    r: [f64; MAX_AXES],
    /// The first axis whose acceleration limit is the normalised move's:
    /// the one a fastest phase-synchronised trajectory flags as slowest.
    binding: usize,
}

impl Line {
    /// Axis `i`'s scale `r_i` of the normalised move.
    pub(crate) fn scale(&self, i: usize) -> f64 {
        self.r[i]
    }

    /// Axis `i`'s range from the normalised move's `(lo, hi)`.
    pub(crate) fn scaled_range(&self, i: usize, (lo, hi): (f64, f64)) -> (f64, f64) {
        let (p0, r) = (self.p0[i], self.r[i]);
        let (a, b) = (p0 + r * lo, p0 + r * hi);
        (a.min(b), a.max(b))
    }

    /// The request of the normalised move alone, as its own generator
    /// ([`Sync::Time`] of one axis).
    fn spec<'a>(&'a self, of: &Spec<'_>) -> Spec<'a> {
        Spec {
            entry: of.entry,
            profile: of.profile,
            dt: of.dt,
            tf: 0.,
            rule: of.rule,
            sync: Sync::Time,
            axes: std::slice::from_ref(&self.unit),
            axis0_checked: false,
        }
    }

    /// Axis `i` at `t`, from the normalised motion `unit` of total time
    /// `t_total`: `p0_i + r_i·s(t)` until `T`, and from `T` on the target
    /// `pf_i` exactly, plus `r_i` times the normalised motion's own
    /// extrapolation past its end.
    pub(crate) fn at(&self, i: usize, unit: &Motion, t: f64, t_total: f64) -> Pvaj {
        let (u, r) = (unit.at(t), self.r[i]);
        let p = if t < t_total {
            self.p0[i] + r * u.p
        } else {
            self.pf[i] + r * (u.p - self.len)
        };
        Pvaj {
            p,
            v: r * u.v,
            a: r * u.a,
            j: r * u.j,
        }
    }
}

impl Spec<'_> {
    /// The line of a [`Sync::Phase`] request whose inputs allow one (see
    /// [`Sync`]), else `None`: then the request runs as [`Sync::Time`]. A
    /// request with any fault runs as Time too, which reports it in the
    /// memo's order, and so does one whose normalised move would not pass
    /// the checks itself (a longest `|Δp|` past the numeric domain). Its
    /// callers run the normalised move and fall back to Time where it has
    /// no plan (its position limits hold none, or the time has none),
    /// every axis on its own may still have one: the header then says so.
    fn line(&self, timing: Timing) -> Option<Line> {
        if self.sync != Sync::Phase || self.tf != 0. {
            return None;
        }
        let axes = self.axes;
        if self.checks().first_fault(timing, axes).is_some() {
            return None;
        }
        let first = &axes[0];
        let alike = axes.iter().all(|m| {
            m.af == 0.
                && m.a0.is_none_or(|a| a == 0.)
                && m.v0.abs() <= m.v_max
                && m.cancel == first.cancel
        });
        if !alike || shaper_in_domain(first.cancel.shaper()).is_err() {
            return None;
        }
        let dp = |i: usize| axes[i].pf - axes[i].p0;
        let k = (1..axes.len()).fold(0, |k, i| if dp(i).abs() > dp(k).abs() { i } else { k });
        let len = dp(k).abs();
        if !(len > 0.) {
            return None; // no axis moves
        }
        let sign = dp(k).signum();
        let (v0s, vfs) = (sign * axes[k].v0, sign * axes[k].vf);
        let along = |x: f64, y: f64| (x - y).abs() <= ALONG_TOL * x.abs().max(y.abs());
        let mut line = Line {
            unit: Move::new(0., len, 1., 1.),
            len,
            n: axes.len(),
            p0: [0.; MAX_AXES],
            pf: [0.; MAX_AXES],
            v0: [0.; MAX_AXES],
            vf: [0.; MAX_AXES],
            r: [0.; MAX_AXES],
            binding: k,
        };
        let (mut v_lim, mut a_lim, mut j_lim) = (f64::INFINITY, f64::INFINITY, None::<f64>);
        let (mut lo, mut hi, mut ranged) = (f64::NEG_INFINITY, f64::INFINITY, false);
        for (i, m) in axes.iter().enumerate() {
            let r = dp(i) / len;
            if !(along(m.v0, r * v0s) && along(m.vf, r * vfs)) {
                return None;
            }
            (line.p0[i], line.pf[i], line.v0[i], line.vf[i], line.r[i]) =
                (m.p0, m.pf, m.v0, m.vf, r);
            if r == 0. {
                continue; // stands still: no limit of its own on the line
            }
            let q = r.abs();
            v_lim = v_lim.min(m.v_max / q);
            if m.a_max / q < a_lim {
                (a_lim, line.binding) = (m.a_max / q, i);
            }
            if let Some(j) = m.j_max {
                j_lim = Some(j_lim.map_or(j / q, |l| l.min(j / q)));
            }
            if let Some((p_min, p_max)) = m.p_limits {
                // The positions of s that keep this axis within its range.
                let (a, b) = ((p_min - m.p0) / r, (p_max - m.p0) / r);
                let (a, b) = if r < 0. { (b, a) } else { (a, b) };
                (lo, hi, ranged) = (lo.max(a), hi.min(b), true);
            }
        }
        // Within the line's limits: each axis's own v0 and vf are, to the
        // rounding of the ratios.
        line.unit = Move {
            v0: v0s.clamp(-v_lim, v_lim),
            vf: vfs.clamp(-v_lim, v_lim),
            v_max: v_lim,
            a_max: a_lim,
            cancel: first.cancel.clone(),
            j_max: j_lim,
            // The start and the target are in every axis's range, to the
            // rounding of the ratios, which is taken off.
            p_limits: ranged.then(|| (lo.min(0.), hi.max(len))),
            ..Move::new(0., len, v_lim, a_lim)
        };
        if self
            .checks()
            .first_fault(timing, std::slice::from_ref(&line.unit))
            .is_some()
        {
            return None;
        }
        Some(line)
    }

    /// [`Sync::Phase`]: from the normalised move's table (`unit`, built
    /// into a scratch of its own), each axis's as its scaled copy, `p0_i + r_i·P`, `r_i·V`,
    /// `r_i·A`, with the given ends: `pf_i` exactly, `v0_i` and `vf_i`.
    fn build_phase(
        &self,
        line: &Line,
        (unit, scratch): (&Built, &VecSink),
        slowest: Option<usize>,
        sink: &mut impl Sink,
    ) -> Result<Built, Error> {
        let (n, s, cols) = (unit.header.n_t, unit.axes[0], &scratch.0[0]);
        let mut axes = AxisHeaders::EMPTY;
        for i in 0..line.n {
            let (p0, r) = (line.p0[i], line.r[i]);
            let [p, v, a] = sink.columns(n).map_err(|c| self.on(i)(c.error(n)))?;
            for j in 0..n {
                (p[j], v[j], a[j]) = (p0 + r * cols.p[j], r * cols.v[j], r * cols.a[j]);
            }
            let sign = if r == 0. { 0. } else { r.signum() };
            axes.push(AxisHeader {
                slowest: slowest == Some(i),
                v0: line.v0[i],
                pf: line.pf[i],
                vf: line.vf[i],
                af: 0.,
                x: sign * s.x,
                y: sign * s.y,
                a1: r * s.a1,
                v2: r * s.v2,
                a3: r * s.a3,
                // An axis that stands still has no jerk (0, not 0 times
                // TylerA's infinity).
                peak_jerk: if r == 0. { 0. } else { r.abs() * s.peak_jerk },
                duration: unit.t_total,
            });
        }
        Ok(Built {
            t_total: unit.t_total,
            header: Header {
                sync: Sync::Phase,
                ..unit.header
            },
            axes,
        })
    }

    /// Every axis's own fastest time, each axis checked just before it is
    /// searched (as [`Spec::fastest_of`]), and the first slowest axis.
    fn each_fastest(&self) -> Result<([f64; MAX_AXES], usize), Error> {
        let (mut times, mut slowest) = ([0.; MAX_AXES], 0);
        for i in 0..self.axes.len() {
            times[i] = self.own_time(i)?;
            if times[i] > times[slowest] {
                slowest = i;
            }
        }
        for (i, m) in self.axes.iter().enumerate() {
            self.drift_within_limits(m, times[i], times[slowest])
                .map_err(self.on(i))?;
        }
        Ok((times, slowest))
    }

    /// A shorter axis of [`Sync::None`] follows its target from its own
    /// time `t_own` to the slowest's `t_end` (its table holds the target's
    /// state on, as the memo's extrapolation does): with position limits,
    /// that stretch too must stay within them, else the target is outside
    /// them by the table's end ([`ErrorKind::OutsidePositionLimits`] about
    /// `pf`, the value the farthest position the target reaches). The
    /// target's path there is `p + v d + af d²/2`, whose extremes are its
    /// ends and where its velocity crosses 0.
    fn drift_within_limits(&self, m: &Move, t_own: f64, t_end: f64) -> Result<(), Error> {
        let Some(limits) = m.p_limits else {
            return Ok(());
        };
        let span = t_end - t_own;
        if !(span > 0.) {
            return Ok(());
        }
        let (p, v) = target(m.pf, m.vf, m.af, self.tf, t_own);
        let at = |d: f64| crate::table::after((p, v, m.af), d).p;
        // The end, and where the velocity crosses 0 if it does before it.
        let d = -v / m.af;
        let turn = (m.af != 0. && d > 0. && d < span).then(|| at(d));
        let tol = range::tolerance(limits, m);
        for x in std::iter::once(at(span)).chain(turn) {
            if !range::inside((x, x), limits, tol) {
                return Err(Error::of(ErrorKind::OutsidePositionLimits, Field::Pf, x));
            }
        }
        Ok(())
    }

    /// Axis `i`'s own fastest time ([`Sync::None`]): [`Spec::axis_time`],
    /// and with position limits the fastest that keeps it within them
    /// ([`Spec::limited_fastest`] of the axis alone).
    fn own_time(&self, i: usize) -> Result<f64, Error> {
        let (t, known) = self.axis_time(i)?;
        if self.axes[i].p_limits.is_none() {
            return Ok(t);
        }
        let alone = Spec {
            axes: std::slice::from_ref(&self.axes[i]),
            sync: Sync::Time,
            axis0_checked: true,
            ..*self
        };
        alone
            .limited_fastest(t, 0, known)
            .map(|(t, _)| t)
            .map_err(|e| e.moved_from_axis_0(i))
    }

    /// [`Sync::None`]: each axis solved at its own time `times[i]` into the
    /// longest axis's number of rows, a shorter axis holding its end state
    /// after its own end; the header's region times are the slowest
    /// axis's, and each axis's `pf` and `vf` its state at the table's end.
    fn build_each(
        &self,
        times: &[f64; MAX_AXES],
        slowest: usize,
        sink: &mut impl Sink,
    ) -> Result<Built, Error> {
        let dt = self.dt;
        let shaped0 = self.shaped(0);
        let cols = steps(times[slowest], dt).map_err(|e| e.when_shaped(shaped0))?;
        let mut header = Header {
            n_t: cols,
            t_first: 0.,
            dt,
            t1: 0.,
            t2: 0.,
            t3: 0.,
            sync: Sync::None,
        };
        let mut axes = AxisHeaders::EMPTY;
        for (i, m) in self.axes.iter().enumerate() {
            let t = times[i];
            let n = steps(t, dt).map_err(self.on(i))?;
            let (sol, end, peak_jerk) = self.build_axis(i, t, n, cols, sink).map_err(self.on(i))?;
            if i == slowest {
                (header.t1, header.t2, header.t3) = (sol.t1, sol.t2, sol.t3);
            }
            let (pf, vf) = if n == cols {
                end
            } else {
                let e = crate::table::after((end.0, end.1, sol.af), (cols - n) as f64 * dt);
                (e.p, e.v)
            };
            axes.push(axis_header(i == slowest, m, &sol, (pf, vf), peak_jerk, t));
        }
        Ok(Built {
            t_total: times[slowest],
            header,
            axes,
        })
    }
}

/// The rows after an axis's own end, holding its end state `(pf, vf)` with
/// acceleration `af`: row `k` at `τ = k·dt` past the end is the table's own
/// extrapolation there ([`crate::table::after`]), so each row's parabola
/// is that extrapolation.
fn hold((pf, vf): (f64, f64), af: f64, dt: f64, [p, v, a]: [&mut [f64]; 3]) {
    for k in 0..p.len() {
        let e = crate::table::after((pf, vf, af), k as f64 * dt);
        (p[k], v[k], a[k]) = (e.p, e.v, e.a);
    }
}

#[cfg(test)]
mod tests {
    use super::next_step;
    use super::{Entry, Spec};
    use crate::problem::{Move, Sync, MAX_AXES};
    use crate::profile::Profile;
    use crate::search::SearchRule;
    use crate::state::AxisPlan;

    /// Planning the slowest axis first gives the plans and the time of
    /// planning axis by axis, bit for bit, whichever axis it is told to
    /// search first: over 1 to 6 axes of every profile, from random
    /// states (inside the limits and, one in eight, outside) to random
    /// targets, at rest, moving and accelerating, as an online planner
    /// re-plans (`tf` one step). It names the slowest axis: the one whose
    /// own fastest time is the plan's. Where it does not apply it says so
    /// and planning goes axis by axis; every problem whose targets do not
    /// accelerate takes it.
    #[test]
    fn the_slowest_axis_first_plans_as_axis_by_axis() {
        let mut rng = crate::TestRng::new(0x5eed_0fa1_1500);
        let mut next = move || rng.range(0., 1.);
        let dt = 1e-3;
        let (mut taken, mut total, mut up_sets, mut wrong_guesses) = (0, 0, 0, 0);
        for k in 0..6000 {
            let profile = Profile::ALL[k % Profile::ALL.len()];
            let n = 1 + k / Profile::ALL.len() % MAX_AXES;
            let moves: Vec<Move> = (0..n)
                .map(|_| {
                    let (vm, am) = (0.2 + next(), 0.1 + next());
                    let out = if next() < 0.125 { 1.5 } else { 0.95 };
                    let v0 = (2. * next() - 1.) * vm * out;
                    let a0 = (2. * next() - 1.) * am * out;
                    let vf = if next() < 0.5 {
                        0.
                    } else {
                        (2. * next() - 1.) * 0.3 * vm
                    };
                    let af = if next() < 0.75 {
                        0.
                    } else {
                        (2. * next() - 1.) * 0.2 * am
                    };
                    Move::new(20. * next() - 10., 20. * next() - 10., vm, am)
                        .velocities(v0, vf)
                        .final_accel(af)
                        .initial_accel(a0)
                })
                .collect();
            let spec = Spec {
                entry: Entry::Calc,
                profile,
                dt,
                tf: dt,
                rule: SearchRule::Shortest,
                sync: Sync::Time,
                axes: &moves,
                axis0_checked: false,
            };
            if spec
                .checks()
                .first_fault(super::Timing::Fastest, &moves)
                .is_some()
            {
                continue;
            }
            total += 1;
            let mut first = [AxisPlan::EMPTY; MAX_AXES];
            let mut each = [AxisPlan::EMPTY; MAX_AXES];
            let by_axis = spec.plan_each_into(&mut each[..n], &[]);
            let mut slowest = k % n;
            let fast = spec.plan_slowest_first(&mut first[..n], &mut slowest, &[]);
            if let Some(t) = fast {
                taken += 1;
                // The axis it guessed first, from the lead-ins it made.
                let pick = spec.looks_slowest(&first[..n], k % n);
                wrong_guesses += usize::from(pick != slowest);
                assert_eq!(by_axis, Ok(t), "{profile} {moves:?}");
                assert_eq!(first[..n], each[..n], "{profile} {moves:?}");
                let alone = Spec {
                    axes: &moves[slowest..=slowest],
                    ..spec
                };
                let mut one = [AxisPlan::EMPTY];
                assert_eq!(
                    alone.plan_each_into(&mut one, &[]),
                    Ok(t),
                    "{profile} {moves:?}"
                );
            }
            // Every target that does not accelerate (one that does passes
            // v_max in time, and may be out of reach at the slowest time).
            if moves.iter().all(|m| m.af == 0.) {
                assert!(fast.is_some(), "{profile} {moves:?}");
                up_sets += 1;
            }
        }
        // Enough of every kind to say something: problems it does not
        // take, and problems whose first guess was wrong (searched again).
        assert!(wrong_guesses > 100, "{wrong_guesses}");
        assert!(
            up_sets > 1500 && taken < total,
            "{up_sets} {taken} of {total}"
        );
    }

    /// How far outside its limits a lengthened plan went, at three of the
    /// steps the search tried (a jerk-limited TylerB move from a moving
    /// start, `dt` 1 ms, first inside 1187 steps past its fastest time):
    /// the secant through the last two lands at 966, short of it; the
    /// inverse quadratic through the three at 1108, nearer. An excess
    /// that does not shrink says nothing: the step doubles.
    #[test]
    fn the_inverse_quadratic_lands_nearer_the_limits_than_the_secant() {
        let [a, b, (k, by)] = [
            (64., 0.04602267195653957),
            (286., 0.026880778420161684),
            (629., 0.012681961748496137),
        ];
        assert_eq!(next_step([Some(b), None], (k, Some(by))), 966.);
        assert_eq!(next_step([Some(b), Some(a)], (k, Some(by))), 1108.);
        assert_eq!(next_step([Some(b), Some(a)], (k, Some(0.03))), 1258.);
        assert_eq!(next_step([None, None], (k, Some(by))), 1258.);
    }
}
