//! Smith's half-cycle Posicast (memo Steps 23–26).
//!
//! The output is a weighted sum of an inner trajectory `q` at two times a
//! half period apart: `y(t) = A*q(t + P/4) + B*q(t - P/4)` with
//! `A = 1/(1 + exp(-PI*zeta))`, `B = 1 - A`. The inner trajectory is a plain
//! three-region solve, shorter by the lead and lag, tabulated at `dt/4` and
//! evaluated through its own PVA table with extrapolation, exactly as the memo
//! does with `jmEvalTrajectory(q, …)`.
//!
//! This module is the solver's half: the inner move at an output time and
//! the memo's trial. The convolution that samples the output is
//! `output::shaped`.
//!
//! Layer 2 (the solver): uses the model and [`crate::solve`].

use crate::error::{Error, ErrorKind};
use crate::problem::{Cancel, Move};
use crate::profile::Profile;
use crate::solve::{target, Solution};

pub use crate::mode::Posicast;

/// One Posicast axis to solve: everything but the output time `T`.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Problem<'a> {
    pub profile: Profile,
    pub mv: &'a Move,
    pub pc: &'a Posicast,
    pub tf: f64,
    pub dt: f64,
}

impl Problem<'_> {
    /// The inner move at output time `T` (Step 24): start moved ahead by the
    /// lead, target moved back by the lag (with the TylerC bisector
    /// correction), and its duration `Tq`; returns `(q, Tq, t_before)`.
    /// `Tq <= 0` is infeasible. Under a jerk limit `q`'s own is the one
    /// [`InnerJerk`] chooses (none keeping the command within it:
    /// infeasible).
    pub(crate) fn inner_move(&self, t_total: f64) -> Result<(Move, f64, f64), Error> {
        let (q, tq, t_before) = self.held_inner_move(t_total)?;
        match self.mv.j_max {
            None => Ok((q, tq, t_before)),
            Some(j_max) => {
                let reads = self.reads(t_before);
                let inner = InnerJerk {
                    profile: self.profile,
                    tq,
                    j_max,
                    gain: 1.,
                    t_total,
                };
                Ok((inner.apply(q, &reads)?, tq, t_before))
            }
        }
    }

    /// [`Problem::inner_move`] with `q` held to the axis's own jerk limit
    /// (the impulses are positive and sum to 1, so the command keeps it).
    pub(crate) fn held_inner_move(&self, t_total: f64) -> Result<(Move, f64, f64), Error> {
        let (mv, pc, dt) = (self.mv, self.pc, self.dt);
        let t_before = pc.lead(dt);
        let t_after = t_before;
        let tq = t_total - t_before - t_after;
        // Tq is a whole multiple of dt: anything under half a step is Tq <= 0
        // up to rounding, and would leave the inner table empty.
        if !(tq >= 0.5 * dt) {
            return Err(Error::infeasible(t_total));
        }
        let (pfp, vfp) = target(mv.pf, mv.vf, mv.af, self.tf, t_total);
        let td = -t_after;
        let mut pfpq = pfp + vfp * td + 0.5 * mv.af * (td * td);
        let vfpq = vfp + mv.af * td;
        let accelerated = self.profile.accelerated_frame();
        // The weighted sum of a parabola at t +- P/4 lies af*(P/4)^2/2 off
        // it (the memo's TylerC correction). Every profile gets it: past its
        // end the inner trajectory follows the accelerating target
        // (`after_end_accel`), so the output lands on the target at T in
        // position and velocity (undamped), whatever the profile.
        pfpq -= (mv.af * pc.mode.period * pc.mode.period) / 32.;
        let q = Move {
            p0: mv.p0 + mv.v0 * t_before,
            v0: mv.v0,
            pf: pfpq,
            vf: vfpq,
            af: if accelerated { mv.af } else { 0. },
            v_max: mv.v_max,
            a_max: mv.a_max,
            cancel: Cancel::None,
            a0: None,
            // Posicast's impulses are positive and sum to 1: the output's
            // jerk is a weighted mean of q's.
            j_max: mv.j_max,
            p_limits: None,
        };
        Ok((q, tq, t_before))
    }

    /// The reads of the inner move, whose own clock starts `t_before`
    /// after the output's: `(w_i, o_i)`, the output at `t` is
    /// `Σ w_i q(t + o_i)`.
    pub(crate) fn reads(&self, t_before: f64) -> [(f64, f64); 2] {
        let (a, b) = self.pc.weights();
        let quarter = 0.25 * self.pc.mode.period;
        [(a, quarter - t_before), (b, -quarter - t_before)]
    }

    /// The inner trajectory's acceleration past its end: the target's.
    pub(crate) fn after_end_accel(&self) -> f64 {
        self.mv.af
    }

    /// The convolution reads `q` up to `P/4` past the lag, where `q` is
    /// extrapolated with its final acceleration: the output velocity is a
    /// weighted mean of `q`'s, so `q` must keep `|v| <= v_max` there too (not
    /// checked by the 1999 listing). `q` ends with `vfpq` and accelerates at
    /// `af` (TylerC) for `t_after + P/4`.
    pub(crate) fn reads_within_limit(&self, q: &Move, t_after: f64) -> bool {
        let af = self.after_end_accel();
        (q.vf + af * (t_after + 0.25 * self.pc.mode.period)).abs() <= q.v_max
    }

    /// Trial: is the Posicast axis feasible at output time `T`? (It is iff
    /// its inner trajectory is feasible at `Tq`.)
    pub(crate) fn feasible(&self, t_total: f64) -> Result<bool, Error> {
        self.trial_of(self.inner_move(t_total))
    }

    /// [`Problem::feasible`] with the inner move held to the axis's jerk
    /// limit ([`Problem::held_inner_move`]): a time it finds feasible is.
    pub(crate) fn held_feasible(&self, t_total: f64) -> Result<bool, Error> {
        self.trial_of(self.held_inner_move(t_total))
    }

    fn trial_of(&self, inner: Result<(Move, f64, f64), Error>) -> Result<bool, Error> {
        match inner {
            Ok((q, tq, t_before)) => {
                Ok(Solution::trial(self.profile, &q, 0., tq)?
                    && self.reads_within_limit(&q, t_before))
            }
            Err(e) if e.kind() == ErrorKind::Infeasible => Ok(false),
            Err(e) => Err(e),
        }
    }
}

/// One axis shaped by any [`Shaper`](crate::shaper::Shaper):
/// everything but the output time `T`.
///
/// The output is `y(t) = sum A_i q(t + c - τ_i)`, with `c` the shaper's
/// centroid, so that a ramp is not moved. The inner move `q` starts
/// `L = c` after the output, at `p0 + v0*L`, and lasts `Tq = T - L - G`,
/// with `G = τ_n - c`. Its target is the output's at `T` moved back by `G`, less
/// `af*Var/2` for `Var = sum A_i (τ_i - c)²` (the spread of the impulses:
/// the memo's `af*P²/32` for Posicast). Then `y(0) = p0`, and `y(T)`,
/// `y'(T)` are the target's. Velocity and acceleration are weighted sums
/// of `q`'s, at most `gain = sum|A_i|` times them: `q` gets `1/gain` of
/// the limits (all of them for the positive shapers, gain 1); reads past
/// `q`'s end, up to `G + c`, must keep within them too.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Shaping<'a> {
    pub profile: Profile,
    pub mv: &'a Move,
    pub shaper: &'a crate::shaper::Shaper,
    pub tf: f64,
    pub dt: f64,
    /// The lead `L = c` (the centroid), the lag `G = τ_n - c`, the spread
    /// `Var` and the gain `sum|A_i|`. (`L` and `G` are not rounded to whole
    /// steps: the inner move is evaluated exactly, not through a table, and
    /// unrounded its start and end fall on the reads of the first and last
    /// impulse, so no kink of `q` lies inside the output's first or last
    /// segment.)
    pub lead: f64,
    lag: f64,
    var: f64,
    gain: f64,
}

impl<'a> Shaping<'a> {
    /// The shaping of axis `mv` by `shaper` (its offsets computed once).
    pub(crate) fn new(
        profile: Profile,
        mv: &'a Move,
        shaper: &'a crate::shaper::Shaper,
        tf: f64,
        dt: f64,
    ) -> Shaping<'a> {
        let c = shaper.centroid();
        let var: f64 = shaper
            .times()
            .iter()
            .zip(shaper.amplitudes())
            .map(|(t, a)| a * (t - c) * (t - c))
            .sum();
        Shaping {
            profile,
            mv,
            shaper,
            tf,
            dt,
            lead: c,
            lag: shaper.duration() - c,
            var,
            gain: shaper.gain(),
        }
    }

    /// The inner move at output time `T` and its duration `Tq` (infeasible
    /// where `Tq` is under half a step). Under a jerk limit its own is the
    /// one [`InnerJerk`] chooses (none keeping the command within it:
    /// infeasible).
    pub(crate) fn inner_move(&self, t_total: f64) -> Result<(Move, f64), Error> {
        let (q, tq) = self.held_inner_move(t_total)?;
        let Some(j_max) = self.mv.j_max else {
            return Ok((q, tq));
        };
        let inner = InnerJerk {
            profile: self.profile,
            tq,
            j_max,
            gain: self.gain,
            t_total,
        };
        Ok((inner.apply(q, &self.reads())?, tq))
    }

    /// [`Shaping::inner_move`] with the inner move held to `j_max/gain`,
    /// which the command keeps whatever the impulses.
    pub(crate) fn held_inner_move(&self, t_total: f64) -> Result<(Move, f64), Error> {
        let mv = self.mv;
        let (lead, lag, var) = (self.lead, self.lag, self.var);
        let tq = t_total - lead - lag;
        if !(tq >= 0.5 * self.dt) {
            return Err(Error::infeasible(t_total));
        }
        let (pfp, vfp) = target(mv.pf, mv.vf, mv.af, self.tf, t_total);
        let q = Move {
            p0: mv.p0 + mv.v0 * lead,
            v0: mv.v0,
            pf: pfp - vfp * lag + 0.5 * mv.af * lag * lag - 0.5 * mv.af * var,
            vf: vfp - mv.af * lag,
            af: if self.profile.accelerated_frame() {
                mv.af
            } else {
                0.
            },
            // A weighted mean keeps q's limits; negative impulses (gain > 1)
            // would not, so q gets 1/gain of them.
            v_max: mv.v_max / self.gain,
            a_max: mv.a_max / self.gain,
            cancel: Cancel::None,
            a0: None,
            j_max: mv.j_max.map(|j| j / self.gain),
            p_limits: None,
        };
        Ok((q, tq))
    }

    /// The reads of the inner move: `(w_i, o_i)`, the output at `t` is
    /// `Σ w_i q(t + o_i)` with `o_i = -τ_i`.
    pub(crate) fn reads(&self) -> Vec<(f64, f64)> {
        self.shaper
            .times()
            .iter()
            .zip(self.shaper.amplitudes())
            .map(|(t, w)| (*w, -t))
            .collect()
    }

    /// Whether the reads past the inner move's end, up to `G + c`, keep
    /// `|v| <= v_max`.
    pub(crate) fn reads_within_limit(&self, q: &Move) -> bool {
        (q.vf + self.mv.af * (self.lag + self.lead)).abs() <= q.v_max
    }

    /// Trial: is the shaped axis feasible at output time `T`?
    pub(crate) fn feasible(&self, t_total: f64) -> Result<bool, Error> {
        self.trial_of(self.inner_move(t_total))
    }

    /// [`Shaping::feasible`] with the inner move held to `j_max/gain`
    /// ([`Shaping::held_inner_move`]): a time it finds feasible is.
    pub(crate) fn held_feasible(&self, t_total: f64) -> Result<bool, Error> {
        self.trial_of(self.held_inner_move(t_total))
    }

    fn trial_of(&self, inner: Result<(Move, f64), Error>) -> Result<bool, Error> {
        match inner {
            Ok((q, tq)) => {
                Ok(Solution::trial(self.profile, &q, 0., tq)? && self.reads_within_limit(&q))
            }
            Err(e) if e.kind() == ErrorKind::Infeasible => Ok(false),
            Err(e) => Err(e),
        }
    }
}

/// The jerk limit under which a Posicast or shaped axis's inner move is
/// solved at output time `T`, so that the command keeps `j_max`.
///
/// The command's jerk is `Σ w_i q'''(t + o_i)`, at most `gain = Σ|w_i|`
/// times the inner move's peak, and usually less: the impulses spread the
/// inner move's pulses, by how much depending on how the regions' lengths
/// fall against the impulses' spacing. So the limits tried, in turn, until
/// one keeps the command within `j_max`, are
///
/// 1. `j_max/gain`, which the command keeps whatever the impulses;
/// 2. none: the memo's own inner move;
/// 3. between the least limit under which the inner move is still feasible
///    at `Tq` (by bisection between the two: the solve's regions only
///    lengthen as the limit falls) and the memo's peak, a search for the
///    limit whose command peaks least, which takes the first it meets that
///    keeps `j_max`: 24 limits evenly spaced in `1/sqrt(limit)`, then
///    golden-section steps about the three lowest local minima among them.
///    (The command's peak is not monotone in the inner limit: it dips where
///    a stretched region's length meets the impulses' spacing, and those
///    lengths go as `1/sqrt(limit)`.)
///
/// The axis is feasible at `T` where one of them keeps it; the pipeline's
/// search (`commands_limit`) finds a time whose predecessor is not, so a
/// step less breaks the limit under each inner limit from `j_max/gain` up.
/// Past [`SEARCH_PEAK_TERMS`] a command's peak is not searched: the axis
/// is held to `j_max/gain`.
#[derive(Debug, Clone, Copy)]
struct InnerJerk {
    profile: Profile,
    tq: f64,
    j_max: f64,
    gain: f64,
    t_total: f64,
}

/// The relative width to which [`InnerJerk::limit`] brackets the least
/// feasible inner limit.
const LEAST_LIMIT_WIDTH: f64 = 1e-9;

/// The inner limits [`InnerJerk::limit`] samples between the least and the
/// memo's peak, both included, before it refines the best.
const LIMIT_SAMPLES: u32 = 24;

/// The lowest local minima among the samples that [`InnerJerk::limit`]
/// refines.
const LIMIT_MINIMA: usize = 3;

impl InnerJerk {
    /// `q` under the limit [`InnerJerk::limit`] chooses; infeasible where
    /// there is none.
    fn apply(&self, q: Move, reads: &[(f64, f64)]) -> Result<Move, Error> {
        match self.limit(&q, reads)? {
            Some(j_max) => Ok(Move { j_max, ..q }),
            None => Err(Error::infeasible(self.t_total)),
        }
    }

    /// The inner move `q`'s limit (`Some(None)`: none, the memo's), or
    /// `None` where none keeps the command within `j_max`.
    fn limit(&self, q: &Move, reads: &[(f64, f64)]) -> Result<Option<Option<f64>>, Error> {
        let (profile, tq) = (self.profile, self.tq);
        let with = |j: Option<f64>| Move {
            j_max: j,
            ..q.clone()
        };
        let lo = self.j_max / self.gain;
        if Solution::trial(profile, &with(Some(lo)), 0., tq)? {
            return Ok(Some(Some(lo)));
        }
        let memo = match Solution::solve(profile, &with(None), 0., tq) {
            Ok(s) => s,
            Err(e) if e.kind() == ErrorKind::Infeasible => return Ok(None),
            Err(e) => return Err(e),
        };
        // The command's peak, from its samples where they already pass
        // `j_max` (they are at most the peak), else refined; infinite past
        // the search's budget.
        let peak = |s: &Solution| {
            let within =
                |refined| command_peak_within(s, reads, self.t_total, refined, SEARCH_PEAK_TERMS);
            match within(0) {
                Some(sampled) if sampled > self.j_max => sampled,
                Some(_) => within(PEAKS_REFINED).unwrap_or(f64::INFINITY),
                None => f64::INFINITY,
            }
        };
        // Past the budget (judged on the memo's inner move, whose regions
        // are the shortest of those tried): held to the first limit.
        if command_peak_within(&memo, reads, self.t_total, 0, SEARCH_PEAK_TERMS).is_none() {
            return Ok(None);
        }
        if peak(&memo) <= self.j_max {
            return Ok(Some(None));
        }
        // `lo` infeasible, `hi` (just over the memo's own peak) feasible.
        let top = memo.peak_jerk() * (1. + LEAST_LIMIT_WIDTH);
        let (mut lo, mut hi) = (lo, top);
        if !(hi > lo) || !Solution::trial(profile, &with(Some(hi)), 0., tq)? {
            return Ok(None);
        }
        while hi > lo * (1. + LEAST_LIMIT_WIDTH) {
            let mid = (lo * hi).sqrt();
            if !(mid > lo && mid < hi) {
                break;
            }
            if Solution::trial(profile, &with(Some(mid)), 0., tq)? {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        // The command's peak under the limit `y^-2`: infinite where the
        // solve fails.
        let at = |y: f64| -> Result<f64, Error> {
            match Solution::solve(profile, &with(Some(y.powi(-2))), 0., tq) {
                Ok(s) => Ok(peak(&s)),
                Err(e) if e.kind() == ErrorKind::Infeasible => Ok(f64::INFINITY),
                Err(e) => Err(e),
            }
        };
        // Sampled evenly in `1/sqrt(limit)`, the stretched regions' length
        // to a factor: the dips come where a length meets the impulses'
        // spacing, about evenly in it.
        let (y0, y1) = (hi.sqrt().recip(), top.sqrt().recip());
        let step = (y1 - y0) / f64::from(LIMIT_SAMPLES - 1);
        let y = |i: u32| {
            if i + 1 == LIMIT_SAMPLES {
                y1
            } else {
                y0 + step * f64::from(i)
            }
        };
        let mut f = [f64::INFINITY; LIMIT_SAMPLES as usize];
        for (i, fi) in (0..LIMIT_SAMPLES).zip(f.iter_mut()) {
            *fi = at(y(i))?;
            if *fi <= self.j_max {
                return Ok(Some(Some(y(i).powi(-2))));
            }
        }
        // The lowest local minima among the samples, each refined by
        // golden-section steps between its neighbours.
        let last = LIMIT_SAMPLES as usize - 1;
        let mut minima: Vec<usize> = (0..=last)
            .filter(|&i| (i == 0 || f[i] <= f[i - 1]) && (i == last || f[i] <= f[i + 1]))
            .collect();
        minima.sort_by(|&i, &k| f[i].total_cmp(&f[k]));
        for &i in minima.iter().take(LIMIT_MINIMA) {
            let (a, b) = (y(i.saturating_sub(1) as u32), y((i + 1).min(last) as u32));
            if let Some(yk) = golden_below(&at, a, b, self.j_max, 1e-5 * (y1 - y0).abs())? {
                return Ok(Some(Some(yk.powi(-2))));
            }
        }
        Ok(None)
    }
}

/// Golden-section steps toward a least value of `f` on `[a, b]`, to a
/// bracket of `tol`: the first point where `f <= bound`, if one is met.
fn golden_below(
    f: &impl Fn(f64) -> Result<f64, Error>,
    mut a: f64,
    mut b: f64,
    bound: f64,
    tol: f64,
) -> Result<Option<f64>, Error> {
    let g = 0.5 * (5f64.sqrt() - 1.);
    let (mut u, mut v) = (b - g * (b - a), a + g * (b - a));
    let (mut fu, mut fv) = (f(u)?, f(v)?);
    for _ in 0..200 {
        for (x, fx) in [(u, fu), (v, fv)] {
            if fx <= bound {
                return Ok(Some(x));
            }
        }
        if !((b - a).abs() > tol) {
            break;
        }
        if fu <= fv {
            (b, v, fv) = (v, u, fu);
            u = b - g * (b - a);
            fu = f(u)?;
        } else {
            (a, u, fu) = (u, v, fv);
            v = a + g * (b - a);
            fv = f(v)?;
        }
    }
    Ok(None)
}

/// The most terms `w_i q'''(t + o_i)` a shaped axis's peak jerk is found
/// from ([`Convolved::peak_jerk`](crate::state::Convolved::peak_jerk)): 2^22, some milliseconds.
pub(crate) const PEAK_JERK_TERMS: f64 = 4_194_304.;

/// The local peaks [`Convolved::peak_jerk`](crate::state::Convolved::peak_jerk) refines.
pub(crate) const PEAKS_REFINED: usize = 16;

/// The most terms [`InnerJerk::limit`]'s search spends on one command's
/// peak (it finds some 60 of them a time tried): 2^14, about a third of a
/// millisecond. A shaper whose command would cost more (some 20 impulses)
/// is held to `j_max/gain`.
const SEARCH_PEAK_TERMS: f64 = 16_384.;

/// [`Convolved::peak_jerk`](crate::state::Convolved::peak_jerk) of the
/// inner move `s` read at `reads`: the command's own peak `|jerk|` over
/// `[0, T]`, `T = t_total`, with the `refined` highest local peaks among
/// the samples refined (with none, the samples' highest: at most the peak,
/// and within 5% of it); past [`PEAK_JERK_TERMS`] the sound bound, the
/// impulses' magnitudes summed times the inner move's peak.
pub(crate) fn command_peak_jerk(
    s: &Solution,
    reads: &[(f64, f64)],
    t_total: f64,
    refined: usize,
) -> f64 {
    command_peak_within(s, reads, t_total, refined, PEAK_JERK_TERMS)
        .unwrap_or_else(|| s.peak_jerk() * reads.iter().map(|r| r.0.abs()).sum::<f64>())
}

/// [`command_peak_jerk`] where it costs at most `budget` terms
/// (`N (32 T/t_r + 8 N + 720)` for `N` impulses and the shorter of the
/// inner move's regions 1 and 3, `t_r`), else `None`.
fn command_peak_within(
    s: &Solution,
    reads: &[(f64, f64)],
    t_total: f64,
    refined: usize,
    budget: f64,
) -> Option<f64> {
    let inner = s.peak_jerk();
    if !inner.is_finite() || inner == 0. || !(t_total > 0.) {
        return Some(inner);
    }
    let (t1, t12, tq) = (s.t1, s.t1 + s.t2, s.t_total());
    let t_r = [s.t1, s.t3]
        .into_iter()
        .filter(|t| *t > 0.)
        .fold(f64::INFINITY, f64::min);
    let n = reads.len() as f64;
    let terms = n * (32. * t_total / t_r + 8. * n + 720.);
    if !(terms <= budget) {
        return None;
    }
    let jerk = |t: f64| {
        reads
            .iter()
            .fold(0., |acc, &(w, o)| acc + w * s.jerk(t + o))
            .abs()
    };
    let mut cuts = vec![0., t_total];
    for &(_, o) in reads {
        for tau in [0., t1, t12, tq] {
            let t = tau - o;
            if t > 0. && t < t_total {
                cuts.push(t);
            }
        }
    }
    cuts.sort_by(f64::total_cmp);
    cuts.dedup();
    // Local peaks among the samples: (height, bracket, piece length).
    let mut peaks: Vec<(f64, f64, f64, f64)> = Vec::new();
    let mut best: f64 = 0.;
    for w in cuts.windows(2) {
        let (a, b) = (w[0], w[1]);
        if !(b > a) {
            continue;
        }
        let k_max = (32. * (b - a) / t_r).ceil().clamp(2., 4096.) as usize;
        let h = (b - a) / k_max as f64;
        let x = |k: usize| if k == k_max { b } else { a + h * k as f64 };
        let f: Vec<f64> = (0..=k_max).map(|k| jerk(x(k))).collect();
        for k in 0..=k_max {
            best = best.max(f[k]);
            let left = k == 0 || f[k] >= f[k - 1];
            let right = k == k_max || f[k] >= f[k + 1];
            if left && right && f[k] > 0. {
                let lo = if k == 0 { a } else { x(k - 1) };
                let hi = if k == k_max { b } else { x(k + 1) };
                peaks.push((f[k], lo, hi, b - a));
            }
        }
    }
    peaks.retain(|p| p.0 >= 0.8 * best);
    peaks.sort_by(|p, q| q.0.total_cmp(&p.0));
    let mut peak = best;
    for &(_, lo, hi, len) in peaks.iter().take(refined) {
        peak = peak.max(golden_max(&jerk, lo, hi, 1e-9 * len));
    }
    Some(peak)
}

/// The largest value of `f` on `[lo, hi]` that golden-section steps find,
/// to a bracket of `tol`: the maximum where `f` has one peak there.
fn golden_max(f: &impl Fn(f64) -> f64, mut lo: f64, mut hi: f64, tol: f64) -> f64 {
    let g = 0.5 * (5f64.sqrt() - 1.);
    let (mut x1, mut x2) = (hi - g * (hi - lo), lo + g * (hi - lo));
    let (mut f1, mut f2) = (f(x1), f(x2));
    let mut best = f(lo).max(f(hi)).max(f1).max(f2);
    for _ in 0..200 {
        if !(hi - lo > tol) {
            break;
        }
        if f1 >= f2 {
            (hi, x2, f2) = (x2, x1, f1);
            x1 = hi - g * (hi - lo);
            f1 = f(x1);
            best = best.max(f1);
        } else {
            (lo, x1, f1) = (x1, x2, f2);
            x2 = lo + g * (hi - lo);
            f2 = f(x2);
            best = best.max(f2);
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shaper::{Design, Mode, Shaper};
    use crate::{Generator, TestRng};

    /// A Posicast or shaped axis's fastest time under `j_max` is a step at
    /// which some inner move keeps the command within the limit: a step
    /// less, the command breaks it under every inner limit from
    /// `j_max/gain` to none at all (41 limits, evenly spaced in their
    /// logarithm, and none), or the inner move has no plan. At the time
    /// itself, the command's peak is within the limit.
    #[test]
    fn a_step_less_breaks_the_limit_under_every_inner_limit() {
        let mut rng = TestRng::new(0x5368_4a6b);
        let profiles = [
            Profile::TylerB,
            Profile::TylerC,
            Profile::SvH3,
            Profile::SvH4,
        ];
        let negative = Shaper::from_impulses(&[0.0, 0.3, 0.6], &[1.0, -0.2, 1.0]).unwrap();
        let (mut binding, dt) = (0, 0.01);
        for k in 0..160 {
            let profile = profiles[rng.below(4)];
            let j_max = rng.range(0.01, 0.3);
            let plain = Move::new(0., rng.range(0.5, 5.), 0.67, 0.2);
            let (period, zeta) = (rng.range(0.2, 3.), rng.range(0., 0.2));
            let shaper = match k % 4 {
                0 => None,
                1 => Some(Shaper::design(Design::Zvd, Mode { period, zeta }).unwrap()),
                2 => Some(Shaper::design(Design::Zv, Mode { period, zeta }).unwrap()),
                _ => Some(negative.clone()),
            };
            let m = match &shaper {
                None => plain.clone().posicast(period, zeta),
                Some(s) => plain.clone().shaped(s.clone()),
            };
            let plan = Generator::new(profile, dt)
                .axis(m.clone().jerk_limit(j_max))
                .plan()
                .unwrap();
            let t = plan.duration();
            assert!(plan.peak_jerk(0).unwrap() <= j_max * (1. + 1e-12));
            let before = t - dt;
            // The inner move a step less, with no limit of its own yet.
            let (q, tq, reads, gain) = match &shaper {
                None => {
                    let pc = m.cancelled_mode().unwrap();
                    let pr = Problem {
                        profile,
                        mv: &m,
                        pc,
                        tf: 0.,
                        dt,
                    };
                    match pr.inner_move(before) {
                        Ok((q, tq, t_before)) => (q, tq, pr.reads(t_before).to_vec(), 1.),
                        Err(_) => continue,
                    }
                }
                Some(s) => {
                    let sh = Shaping::new(profile, &m, s, 0., dt);
                    match sh.inner_move(before) {
                        Ok((q, tq)) => (q, tq, sh.reads(), s.gain()),
                        Err(_) => continue,
                    }
                }
            };
            let Ok(memo) = Solution::solve(profile, &q, 0., tq) else {
                continue;
            };
            let (lo, hi) = (j_max / gain, memo.peak_jerk());
            let limits = (0..=40)
                .map(|i| Some(lo * (hi / lo).powf(f64::from(i) / 40.)))
                .chain([None]);
            for j in limits {
                let q = Move {
                    j_max: j,
                    ..q.clone()
                };
                if let Ok(s) = Solution::solve(profile, &q, 0., tq) {
                    let peak = command_peak_jerk(&s, &reads, before, PEAKS_REFINED);
                    assert!(
                        peak > j_max,
                        "{profile:?} {m:?} {j_max} at {before}, {j:?}: {peak}"
                    );
                }
            }
            // Where j_max/gain binds the memo's inner move, the old rule's
            // time would have been later: count those.
            binding += i32::from(hi > lo);
        }
        assert!(binding >= 30, "{binding}");
    }
}
