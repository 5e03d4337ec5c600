//! Smith's half-cycle Posicast (memo Steps 23–26, SPEC §5).
//!
//! The output is a weighted sum of an inner trajectory `q` at two times a
//! half period apart: `y(t) = A*q(t + P/4) + B*q(t - P/4)` with
//! `A = 1/(1 + exp(-PI*zeta))`, `B = 1 - A`. The inner trajectory is a plain
//! three-region solve, shorter by the lead and lag, tabulated at `dt/4` and
//! evaluated through its own PVA table with extrapolation, exactly as the memo
//! does with `jmEvalTrajectory(q, …)`.

use crate::solve::{target, Solution};
use crate::table::{fit, Columns, TableRef};
use crate::{Error, Family, Move, Profile};
use std::f64::consts::PI;

/// The resonant mode a Posicast trajectory cancels: period `P` and damping
/// ratio `zeta`. A period of zero turns Posicast off for that axis.
///
/// ```
/// let m = jm::Posicast { period: 1.0, zeta: 0.0 };
/// assert_eq!(m.weights(), (0.5, 0.5));
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Posicast {
    /// Period of the resonant mode (same time unit as `dt`).
    pub period: f64,
    /// Damping ratio of the mode.
    pub zeta: f64,
}

impl Posicast {
    /// The impulse weights `(A, B)`: `A` for the impulse at `+P/4` (ahead),
    /// `B = 1 - A` at `-P/4`, with `B/A = exp(-PI*zeta)` (the memo's
    /// approximation of the exact `exp(-PI*zeta/sqrt(1 - zeta²))`).
    ///
    /// ```
    /// let (a, b) = jm::Posicast { period: 1.0, zeta: 0.1 }.weights();
    /// assert!((b / a - (-std::f64::consts::PI * 0.1).exp()).abs() < 1e-15);
    /// ```
    #[must_use]
    pub fn weights(&self) -> (f64, f64) {
        let a = 1. / (1. + (-PI * self.zeta).exp());
        (a, 1.0 - a)
    }

    /// The lead (`t_before`) and lag (`t_after`): `P/4` rounded up to a whole
    /// multiple of `dt`.
    ///
    /// ```
    /// let m = jm::Posicast { period: 1.0, zeta: 0.0 };
    /// assert!((m.lead(0.1) - 0.3).abs() < 1e-12);
    /// ```
    #[must_use]
    pub fn lead(&self, dt: f64) -> f64 {
        ((0.25 * self.period) / dt).ceil() * dt
    }
}

/// A solved inner trajectory and the weights to convolve it with: the
/// sampler for one Posicast axis.
#[derive(Debug, Clone)]
pub(crate) struct Shaped {
    /// The inner solution (its header values go to the output).
    pub inner: Solution,
    cols: Columns,
    t_first: f64,
    dtp: f64,
    weights: (f64, f64),
    quarter: f64,
}

/// The inner move at output time `T` (Step 24): start moved ahead by the lead,
/// target moved back by the lag (with the TylerC bisector correction), and
/// its duration `Tq`. `Tq <= 0` is infeasible.
fn inner_move(
    profile: Profile,
    mv: &Move,
    pc: &Posicast,
    tf: f64,
    t_total: f64,
    dt: f64,
) -> Result<(Move, f64, f64), Error> {
    let t_before = pc.lead(dt);
    let t_after = t_before;
    let tq = t_total - t_before - t_after;
    // Tq is a whole multiple of dt: anything under half a step is Tq <= 0
    // up to rounding, and would leave the inner table empty.
    if !(tq >= 0.5 * dt) {
        return Err(Error::Failed);
    }
    let (pfp, vfp) = target(mv.pf, mv.vf, mv.af, tf, t_total);
    let td = -t_after;
    let mut pfpq = pfp + vfp * td + 0.5 * mv.af * (td * td);
    let vfpq = vfp + mv.af * td;
    if profile.accelerated_frame() {
        pfpq -= (mv.af * pc.period * pc.period) / 32.;
    }
    let q = Move {
        p0: mv.p0 + mv.v0 * t_before,
        v0: mv.v0,
        pf: pfpq,
        vf: vfpq,
        af: if profile.accelerated_frame() {
            mv.af
        } else {
            0.
        },
        v_max: mv.v_max,
        a_max: mv.a_max,
        posicast: None,
    };
    Ok((q, tq, t_before))
}

/// The convolution reads `q` up to `P/4` past the lag, where `q` is
/// extrapolated with its final acceleration: the output velocity is a
/// weighted mean of `q`'s, so `q` must keep `|v| <= v_max` there too (not
/// checked by the 1999 listing). `q` ends with `vfpq` and accelerates at
/// `af` (TylerC) for `t_after + P/4`.
fn reads_within_limit(profile: Profile, q: &Move, pc: &Posicast, t_after: f64) -> bool {
    let af = if profile.accelerated_frame() {
        q.af
    } else {
        0.
    };
    (q.vf + af * (t_after + 0.25 * pc.period)).abs() <= q.v_max
}

/// Solves the inner trajectory for output time `T` (its solve's checks and
/// [`reads_within_limit`]).
fn inner_solution(
    profile: Profile,
    mv: &Move,
    pc: &Posicast,
    tf: f64,
    t_total: f64,
    dt: f64,
) -> Result<(Solution, f64, f64), Error> {
    let (q, tq, t_before) = inner_move(profile, mv, pc, tf, t_total, dt)?;
    let inner = Solution::solve(profile, &q, 0., tq)?;
    if !reads_within_limit(profile, &q, pc, t_before) {
        return Err(Error::Failed);
    }
    Ok((inner, tq, t_before))
}

/// Trial: is the Posicast axis feasible at output time `T`? (It is iff its
/// inner trajectory is feasible at `Tq`.)
pub(crate) fn feasible(
    profile: Profile,
    mv: &Move,
    pc: &Posicast,
    tf: f64,
    t_total: f64,
    dt: f64,
) -> Result<bool, Error> {
    match inner_move(profile, mv, pc, tf, t_total, dt) {
        Ok((q, tq, t_before)) => {
            Ok(Solution::trial(profile, &q, 0., tq)?
                && reads_within_limit(profile, &q, pc, t_before))
        }
        Err(Error::Failed) => Ok(false),
        Err(e) => Err(e),
    }
}

impl Shaped {
    /// Builds the inner trajectory for output time `T` (Steps 23–25).
    pub(crate) fn new(
        profile: Profile,
        mv: &Move,
        pc: &Posicast,
        tf: f64,
        t_total: f64,
        dt: f64,
    ) -> Result<Shaped, Error> {
        let (inner, tq, t_before) = inner_solution(profile, mv, pc, tf, t_total, dt)?;
        let dtp = dt / 4.;
        // Tq is a whole multiple of dt, so of dtp; the rounding only absorbs
        // the floating-point error of the subtraction.
        let n_q = (tq / dtp).round() as usize;
        let cols = fit(n_q, 0., dtp, Family::Posicast, |t| inner.position(t))?;
        Ok(Shaped {
            inner,
            cols,
            t_first: t_before,
            dtp,
            weights: pc.weights(),
            quarter: 0.25 * pc.period,
        })
    }

    /// The inner table, in the output's time frame (`t_first = t_before`).
    pub(crate) fn inner_table(&self) -> TableRef<'_> {
        TableRef::new(
            self.t_first,
            self.dtp,
            self.inner.v0,
            self.inner.pfp,
            self.inner.vfp,
            self.inner.af,
            &self.cols.p,
            &self.cols.v,
            &self.cols.a,
        )
        .expect("the inner table has Tq/dtp >= 1 entries")
    }

    /// The output position: the weighted sum of the inner table at `t ± P/4`.
    pub(crate) fn sampler(&self) -> impl Fn(f64) -> f64 + '_ {
        let q = self.inner_table();
        let (a, b) = self.weights;
        move |t| a * q.eval(t + self.quarter).p + b * q.eval(t - self.quarter).p
    }
}
