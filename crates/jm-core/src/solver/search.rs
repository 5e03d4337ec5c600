//! The fastest feasible whole multiple of `dt` (memo Steps 11 and 27).
//!
//! [`fastest`] is the memo's binary search, trial for trial: the same
//! sequence of `T = (k + k_trial)*dt`, the same 30-trial limit and the same
//! 2^30 limit. It is the reference, and what the solver's search (`steps`)
//! falls back to.
//!
//! `steps` gives the same `T`, bit for bit, wherever the memo's search
//! succeeds, without its limits and usually without its trials:
//!
//! - Where the axis's feasible times are an up-set `[T*, ∞)` (see
//!   the solver's `closed` analysis), the memo's search can only return the first feasible
//!   multiple of `dt`, so `steps` takes `n = ceil(T*/dt)` and confirms it with
//!   the memo's own trial: `n` feasible and `n - 1` not (moving `n` by a step
//!   or two where rounding puts `T*` on the other side).
//! - Where they are not (moving ends, memo footnote 5), `steps` runs the
//!   memo's search and keeps its answer, or with [`SearchRule::Shortest`]
//!   takes the first feasible multiple of `dt`.
//! - Where the memo's search fails only by its trial limits, or because its
//!   doubling jumped over a window of feasible times, `steps` returns the
//!   first feasible multiple of `dt` instead of `…BigKtotalError` or
//!   `…KbigFailure`. `…KbigFailure` remains for "no multiple of `dt` up to
//!   2^53 steps is feasible"; `…BigKtotalError` cannot be returned.
//! - TylerC, whose real-velocity check is not polynomial in `T`, has no
//!   closed form: it runs the memo's search, and past its limits the same
//!   search without them.
//!
//! Nothing here builds a table, and nothing allocates.
//!
//! Layer 2 (the solver): uses the model and `closed`; the trial it
//! confirms with is passed in.

use crate::closed::{Feasible, Windows};
use crate::error::{Error, ErrorKind};

/// Which answer the fastest-time search gives where feasibility is not
/// monotone in `T` (moving ends, memo footnote 5).
///
/// ```
/// use jm_core::{search::SearchRule, Generator, Move, Profile};
/// // Coasting through a target 0.3 away at 0.6: feasible from 0.48 s to
/// // 0.52 s, then not until 11.48 s. The memo's doubling (0.1, 0.2, 0.4,
/// // 0.8, ...) never lands in the first window.
/// let g = Generator::new(Profile::TylerA, 0.1)
///     .axis(Move::new(0.0, 0.3, 0.67, 0.2).velocities(0.6, 0.6));
/// assert!((g.fastest_time()? - 11.5).abs() < 1e-9);
/// let shortest = g.clone().search_rule(SearchRule::Shortest).fastest_time()?;
/// assert!((shortest - 0.5).abs() < 1e-9);
/// # Ok::<(), jm_core::Error>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
#[non_exhaustive]
pub enum SearchRule {
    /// The memo's answer wherever its search succeeds (the default, and what
    /// the C ABI gives).
    #[default]
    Memo,
    /// The smallest feasible whole multiple of `dt`.
    Shortest,
    /// The 1999 search trial for trial, its limits included: `T/dt` above
    /// about 2^15 is `…BigKtotalError`, a window the doubling jumps over is
    /// `…KbigFailure`. The reference the tests hold [`SearchRule::Memo`] to.
    Literal,
}

/// The memo's trial at one total time `T`: `Ok(true)` feasible, `Ok(false)`
/// infeasible (`jmFailed`), `Err` for anything else, which ends the search.
///
/// Every `FnMut(f64) -> Result<bool, Error>` is one. A type of its own lets
/// the solver mark its trial `#[inline(always)]`, which a closure cannot be
/// on stable Rust, so the confirming trials compile into the search. (The
/// tests' [`steps`] takes a closure, whose argument type the compiler then
/// infers.)
pub(crate) trait Trial {
    /// Whether `T = t_total` is feasible.
    fn feasible(&mut self, t_total: f64) -> Result<bool, Error>;
}

impl<F: FnMut(f64) -> Result<bool, Error>> Trial for F {
    #[inline(always)]
    fn feasible(&mut self, t_total: f64) -> Result<bool, Error> {
        self(t_total)
    }
}

/// The largest step count whose `T = n*dt` is exact (2^53).
pub(crate) const MAX_STEPS: f64 = 9_007_199_254_740_992.;

fn is_limit(e: Error) -> bool {
    matches!(e.kind(), ErrorKind::TooManyTrials | ErrorKind::SearchLimit)
}

/// No feasible time within the search's limit ([`ErrorKind::SearchLimit`]).
const fn limit() -> Error {
    Error::new(ErrorKind::SearchLimit)
}

/// The fastest feasible `T = n*dt` of one axis (module docs), from the
/// axis's feasible set as [`crate::closed`] gives it (`windows`, if it has
/// one) and the memo's trial (`feasible`). Errors other than `jmFailed`
/// from the trial end the search with that error. (The solver calls
/// [`steps_in`]; this is its form for the tests.)
#[cfg(test)]
pub(crate) fn steps(
    dt: f64,
    rule: SearchRule,
    windows: Option<&Windows>,
    feasible: impl FnMut(f64) -> Result<bool, Error>,
) -> Result<f64, Error> {
    steps_in(dt, rule, windows.map(Feasible::of), || None, feasible)
}

/// [`steps`] from the analysis as [`crate::closed`] gives it to the solver.
///
/// `superset` gives, for an axis without a closed form, intervals that hold
/// all its feasible times, where they are known
/// ([`crate::closed::accelerated_windows`], [`crate::closed::horizon`]):
/// where the memo's search fails by its limits, each is scanned ([`scan`])
/// instead of doubling past a window; with [`SearchRule::Shortest`] they
/// are scanned up to the memo's answer too. It is called only then.
#[inline(always)]
pub(crate) fn steps_in(
    dt: f64,
    rule: SearchRule,
    feasible: Option<Feasible<'_>>,
    superset: impl FnOnce() -> Option<Windows>,
    mut trial: impl Trial,
) -> Result<f64, Error> {
    if rule == SearchRule::Literal {
        return fastest(dt, |t| trial.feasible(t));
    }
    match feasible {
        Some(Feasible::From(lo)) => {
            if let Some(n) = first_multiple(dt, lo, f64::INFINITY, &mut trial)? {
                return Ok(n * dt);
            }
        }
        Some(Feasible::Windows(w)) => {
            if rule == SearchRule::Memo {
                match fastest(dt, |t| trial.feasible(t)) {
                    Err(e) if is_limit(e) => {}
                    other => return other,
                }
            }
            for (lo, hi) in w.iter() {
                if let Some(n) = first_multiple(dt, lo, hi, &mut trial)? {
                    return Ok(n * dt);
                }
            }
            // The analysis missed nothing the memo's search would find.
            if rule == SearchRule::Shortest {
                return fastest(dt, |t| trial.feasible(t));
            }
            return Err(limit());
        }
        None => {}
    }
    let memo = fastest(dt, |t| trial.feasible(t));
    let cap = match memo {
        // The memo's answer, which Shortest may undercut.
        Ok(t) if rule == SearchRule::Shortest => t,
        Err(e) if is_limit(e) => f64::INFINITY,
        other => return other,
    };
    let found = match superset() {
        Some(w) => scan_all(dt, &w, cap, |t| trial.feasible(t))?,
        None if cap < f64::INFINITY => None,
        // Nothing known: every multiple from the first, then doubling.
        None => scan(dt, 0., f64::INFINITY, &mut |t| trial.feasible(t))?.map(|n| n * dt),
    };
    match found {
        Some(t) => Ok(t),
        // Shortest found nothing before the memo's answer: the start of the
        // stretch of feasible multiples that holds it.
        None if cap < f64::INFINITY => {
            let n = (cap / dt).round();
            Ok(stretch_start(dt, n, &mut |t| trial.feasible(t))? * dt)
        }
        None => Err(limit()),
    }
}

/// The memo's doubling search without its limits, from the bound `lo`
/// below which no time is feasible (for a move the solver has no closed
/// form of: a jerk-limited one with moving ends): `n = ceil(lo/dt)`, then
/// `n + 1, n + 2, n + 4, ...` up to the first feasible multiple, and a
/// bisection back to where its stretch of feasible multiples begins, so
/// that the answer's predecessor is infeasible. As the memo's, it can pass
/// over a window of feasible times shorter than its doubling steps.
/// `SearchLimit` past 2^53 steps.
pub(crate) fn doubling_from(
    dt: f64,
    lo: f64,
    mut feasible: impl FnMut(f64) -> Result<bool, Error>,
) -> Result<f64, Error> {
    let n0 = (lo / dt).ceil().max(1.);
    if !(n0 <= MAX_STEPS) {
        return Err(limit());
    }
    if feasible(n0 * dt)? {
        return Ok(stretch_start(dt, n0, &mut feasible)? * dt);
    }
    let (mut below, mut step) = (n0, 1.);
    loop {
        let n = (n0 + step).min(MAX_STEPS);
        if feasible(n * dt)? {
            return Ok(bisect(dt, below, n, &mut feasible)? * dt);
        }
        if n >= MAX_STEPS {
            return Err(limit());
        }
        (below, step) = (n, step * 2.);
    }
}

/// The first multiple of the stretch of feasible multiples of `dt` that
/// holds the feasible `n`: back by doubling steps to an infeasible one (or
/// to 0), then a bisection, so that the answer's predecessor is infeasible.
pub(crate) fn stretch_start(
    dt: f64,
    n: f64,
    feasible: &mut impl FnMut(f64) -> Result<bool, Error>,
) -> Result<f64, Error> {
    let (mut lo, mut hi, mut step) = (0f64, n, 1.);
    loop {
        let k = n - step;
        if k < 1. {
            break;
        }
        if feasible(k * dt)? {
            hi = k;
            step *= 2.;
        } else {
            lo = k;
            break;
        }
    }
    bisect(dt, lo, hi, feasible)
}

/// Where feasibility begins between the infeasible multiple `lo` (or 0)
/// and the feasible `hi`: a multiple that is feasible with its predecessor
/// not.
pub(crate) fn bisect(
    dt: f64,
    mut lo: f64,
    mut hi: f64,
    feasible: &mut impl FnMut(f64) -> Result<bool, Error>,
) -> Result<f64, Error> {
    while hi - lo > 1. {
        let mid = (0.5 * (lo + hi)).floor();
        if feasible(mid * dt)? {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    Ok(hi)
}

/// The first feasible multiple of `dt` in any of the intervals `w` before
/// `cap`, in order ([`scan`]).
fn scan_all(
    dt: f64,
    w: &Windows,
    cap: f64,
    mut feasible: impl FnMut(f64) -> Result<bool, Error>,
) -> Result<Option<f64>, Error> {
    for (lo, hi) in w.iter() {
        if lo >= cap {
            break;
        }
        if let Some(n) = scan(dt, lo, hi.min(cap), &mut feasible)? {
            if n * dt <= cap {
                return Ok(Some(n * dt));
            }
        }
    }
    Ok(None)
}

/// Multiples a scan tries one by one, and samples it takes of a longer
/// interval before it bisects.
const SCAN_SAMPLES: f64 = 4096.;

/// Multiples a scan of an unbounded interval tries one by one before it
/// doubles its steps (only where the memo's search failed by its limits
/// and nothing bounds the feasible times).
const SCAN_DENSE: f64 = 16384.;

/// The first feasible multiple `n` of `dt` in `[lo, hi]` (`hi` may be
/// infinite), for an axis whose feasible times lie in such intervals but
/// have no closed form (TylerC: its real-velocity check can take times
/// away from any of them).
///
/// Up to 4,096 multiples are tried in turn. Beyond, 4,096 evenly spaced
/// multiples are (of an unbounded interval: the first 16,384, then ever
/// doubling steps up to 2^53), and between the first feasible one and the
/// infeasible probe before it a bisection finds where feasibility begins:
/// `n` feasible and `n - 1` not, always. A stretch of feasible times
/// shorter than the probes' spacing, before the first one found, would be
/// passed over.
fn scan(
    dt: f64,
    lo: f64,
    hi: f64,
    feasible: &mut impl FnMut(f64) -> Result<bool, Error>,
) -> Result<Option<f64>, Error> {
    // A margin either side for the rounding of the interval's ends (roots
    // of polynomials, good to some ulps of their coefficients' size) and
    // of lo/dt and hi/dt.
    let n_lo = ((lo / dt * (1. - 1e-9)).floor() - 1.).max(1.);
    let n_hi = if hi < f64::INFINITY {
        ((hi / dt * (1. + 1e-9)).ceil() + 1.).min(MAX_STEPS)
    } else {
        MAX_STEPS
    };
    if !(n_lo <= n_hi) {
        return Ok(None);
    }
    let stride = if hi < f64::INFINITY {
        ((n_hi - n_lo) / SCAN_SAMPLES).max(1.)
    } else {
        1.
    };
    // The probes: n_lo + k*stride, and past 4,096 of them on an unbounded
    // interval, doubling steps.
    let mut below = n_lo - 1.;
    let mut k = 0.;
    loop {
        let step = if hi == f64::INFINITY && k > SCAN_DENSE {
            SCAN_DENSE * 2f64.powi((k - SCAN_DENSE) as i32)
        } else {
            k * stride
        };
        let n = (n_lo + step).floor().max(below + 1.);
        if n > n_hi {
            return Ok(None);
        }
        if feasible(n * dt)? {
            if k == 0. {
                // The interval's first multiple: its start may be rounded
                // past the true one, so look back from it.
                return stretch_start(dt, n, feasible).map(Some);
            }
            return bisect(dt, below, n, feasible).map(Some);
        }
        below = n;
        k += 1.;
    }
}

/// The first feasible multiple of `dt` in the window `[lo, hi]`, confirmed by
/// the trial (`n` feasible, `n - 1` not); `None` if a few steps around
/// `ceil(lo/dt)` do not confirm it.
#[inline(always)]
fn first_multiple(dt: f64, lo: f64, hi: f64, trial: &mut impl Trial) -> Result<Option<f64>, Error> {
    // lo/dt, by a reciprocal the processor can take while `lo` is still
    // being computed: a guess only, which the trials below confirm.
    let x = lo * (1. / dt);
    // ceil(x) past MAX_STEPS is refused.
    if x > MAX_STEPS {
        return Err(limit());
    }
    // ceil(x) for 1 < x <= 2^53 without a call to libm (the cast to i64
    // truncates, exactly); NaN and x <= 1 give 1.
    let mut n = if x > 1. {
        let t = x as i64 as f64;
        if t < x {
            t + 1.
        } else {
            t
        }
    } else {
        1.
    };
    // The first two trials side by side, so that the processor runs them
    // together: `n` and (the usual answer) `n - 1`, which is read only
    // once `n` is feasible.
    let at = trial.feasible(n * dt);
    let below = if n > 1. {
        trial.feasible((n - 1.) * dt)
    } else {
        Ok(false)
    };
    let mut down = 4;
    if at? {
        if !below? {
            return Ok(Some(n));
        }
        n -= 1.;
        down = 3;
    } else {
        // Up from `n`, at most four trials in all, not past the window.
        let mut found = false;
        for _ in 1..4 {
            n += 1.;
            if n * dt > hi + dt {
                break;
            }
            if trial.feasible(n * dt)? {
                found = true;
                break;
            }
        }
        if !found {
            return Ok(None);
        }
    }
    // Down while `n - 1` is feasible, at most four trials in all.
    for _ in 0..down {
        if n <= 1. || !trial.feasible((n - 1.) * dt)? {
            return Ok(Some(n));
        }
        n -= 1.;
    }
    Ok(None)
}

/// Searches for the smallest `T = n*dt` for which `feasible(T)` holds: the
/// memo's binary search, limits and all.
///
/// `feasible` returns `Ok(true)` for a feasible `T`, `Ok(false)` for an
/// infeasible one (`jmFailed`), and `Err` for anything else, which ends the
/// search with that error. More than 30 trials give
/// [`ErrorKind::TooManyTrials`] (`…BigKtotalError`); doubling `k_trial` to
/// 2^30 gives [`ErrorKind::SearchLimit`] (`…KbigFailure`).
///
/// ```
/// use jm_core::search::fastest;
/// // Feasible from T = 0.7 on, dt = 0.1.
/// let t = fastest(0.1, |t| Ok(t >= 0.7 - 1e-9)).unwrap();
/// assert!((t - 0.7).abs() < 1e-12);
/// ```
pub fn fastest(
    dt: f64,
    mut feasible: impl FnMut(f64) -> Result<bool, Error>,
) -> Result<f64, Error> {
    let mut k_trial: i64 = 1;
    let mut k_first = true;
    let mut k_total = 0;
    let mut k: i64 = 0;
    let mut t_save = f64::NAN;
    while k_trial > 0 {
        let t = (k + k_trial) as f64 * dt;
        let ok = feasible(t)?;
        k_total += 1;
        if k_total > 30 {
            return Err(Error::new(ErrorKind::TooManyTrials));
        }
        if !ok {
            if k_first {
                k_trial *= 2; // first pass: keep doubling until a success
                if k_trial >= 1 << 30 {
                    return Err(limit());
                }
            } else {
                k += k_trial;
                k_trial /= 2;
            }
        } else {
            t_save = t;
            if k_first {
                k += k_trial / 2; // first pass: set up the binary search
                k_trial /= 4;
                k_first = false;
            } else {
                k_trial /= 2;
            }
        }
    }
    // The loop only ends after a success, so t_save is set.
    Ok(t_save)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::problem::Move;
    use crate::profile::Profile;
    use crate::solve::Solution;

    /// A full azimuth slew at 100 Hz: 36,000 steps, past the memo's
    /// limits, which `steps` finds: feasible, and one step less is not.
    #[test]
    fn steps_goes_past_the_memos_limits() {
        let m = Move::new(0.0, 360.0, 0.67, 0.2);
        let w = crate::closed::plain(Profile::TylerA, &m, 0.0);
        let trial = |t| Solution::trial(Profile::TylerA, &m, 0.0, t);
        assert_eq!(
            fastest(0.01, trial).unwrap_err().kind(),
            crate::error::ErrorKind::TooManyTrials
        );
        let t = steps(0.01, SearchRule::Memo, w.as_ref(), trial).unwrap();
        assert!(trial(t).unwrap() && !trial(t - 0.01).unwrap());
    }

    /// The trial sequence for an optimum of n steps, computed by hand from the
    /// memo's listing: doubling 1, 2, 4, 8 (8 >= 7 succeeds), then k = 4,
    /// k_trial = 2: T = 6 fails, k = 6, k_trial = 1: T = 7 succeeds, stop.
    #[test]
    fn trial_sequence_matches_the_memo() {
        let mut seen = Vec::new();
        let t = fastest(1.0, |t| {
            seen.push(t);
            Ok(t >= 7.0)
        })
        .unwrap();
        assert_eq!(t, 7.0);
        assert_eq!(seen, vec![1., 2., 4., 8., 6., 7.]);
    }

    #[test]
    fn finds_every_optimum_up_to_a_thousand() {
        for n in 1..=1000 {
            let t = fastest(1.0, |t| Ok(t >= n as f64)).unwrap();
            assert_eq!(t, n as f64, "n = {n}");
        }
    }

    #[test]
    fn limits_give_their_kinds() {
        // 2^15 steps take 16 doublings and 15 halvings: 31 trials, over the limit.
        let big = (1u64 << 15) as f64 + 1.0;
        let kind = |r: Result<f64, Error>| r.unwrap_err().kind();
        assert_eq!(
            kind(fastest(1.0, |t| Ok(t >= big))),
            ErrorKind::TooManyTrials
        );
        // One step fewer takes 30 trials: found.
        assert_eq!(fastest(1.0, |t| Ok(t >= big - 1.0)), Ok(big - 1.0));
        // Never feasible: the doubling reaches 2^30 after 30 trials.
        assert_eq!(kind(fastest(1.0, |_| Ok(false))), ErrorKind::SearchLimit);
        // Any other error ends the search at once, as it is.
        let other = Error::new(ErrorKind::Impossible).on_axis(3);
        assert_eq!(fastest(1.0, |_| Err(other)), Err(other));
    }
}
