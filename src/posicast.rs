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
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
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
    /// The inner trajectory's acceleration past its end (the target's).
    after_end_accel: f64,
    cols: Columns,
    t_first: f64,
    dtp: f64,
    weights: (f64, f64),
    quarter: f64,
}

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
    /// `Tq <= 0` is infeasible.
    fn inner_move(&self, t_total: f64) -> Result<(Move, f64, f64), Error> {
        let (mv, pc, dt) = (self.mv, self.pc, self.dt);
        let t_before = pc.lead(dt);
        let t_after = t_before;
        let tq = t_total - t_before - t_after;
        // Tq is a whole multiple of dt: anything under half a step is Tq <= 0
        // up to rounding, and would leave the inner table empty.
        if !(tq >= 0.5 * dt) {
            return Err(Error::Failed);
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
        pfpq -= (mv.af * pc.period * pc.period) / 32.;
        let q = Move {
            p0: mv.p0 + mv.v0 * t_before,
            v0: mv.v0,
            pf: pfpq,
            vf: vfpq,
            af: if accelerated { mv.af } else { 0. },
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
    /// The inner trajectory's acceleration past its end: the target's.
    fn after_end_accel(&self) -> f64 {
        self.mv.af
    }

    fn reads_within_limit(&self, q: &Move, t_after: f64) -> bool {
        let af = self.after_end_accel();
        (q.vf + af * (t_after + 0.25 * self.pc.period)).abs() <= q.v_max
    }

    /// Trial: is the Posicast axis feasible at output time `T`? (It is iff
    /// its inner trajectory is feasible at `Tq`.)
    pub(crate) fn feasible(&self, t_total: f64) -> Result<bool, Error> {
        match self.inner_move(t_total) {
            Ok((q, tq, t_before)) => {
                Ok(Solution::trial(self.profile, &q, 0., tq)?
                    && self.reads_within_limit(&q, t_before))
            }
            Err(Error::Failed) => Ok(false),
            Err(e) => Err(e),
        }
    }

    /// Builds the inner trajectory for output time `T` (Steps 23–25).
    pub(crate) fn shaped(&self, t_total: f64) -> Result<Shaped, Error> {
        let (q, tq, t_before) = self.inner_move(t_total)?;
        let inner = Solution::solve(self.profile, &q, 0., tq)?;
        if !self.reads_within_limit(&q, t_before) {
            return Err(Error::Failed);
        }
        let dtp = self.dt / 4.;
        // Tq is a whole multiple of dt, so of dtp; the rounding only absorbs
        // the floating-point error of the subtraction.
        let n_q = (tq / dtp).round() as usize;
        let cols = fit(n_q, 0., dtp, Family::Posicast, &inner)?;
        Ok(Shaped {
            inner,
            after_end_accel: self.after_end_accel(),
            cols,
            t_first: t_before,
            dtp,
            weights: self.pc.weights(),
            quarter: 0.25 * self.pc.period,
        })
    }
}

impl Shaped {
    /// The inner table, in the output's time frame (`t_first = t_before`).
    pub(crate) fn inner_table(&self) -> TableRef<'_> {
        TableRef::new(
            self.t_first,
            self.dtp,
            self.inner.v0,
            self.inner.pfp,
            self.inner.vfp,
            self.after_end_accel,
            &self.cols.p,
            &self.cols.v,
            &self.cols.a,
        )
        .expect("the inner table has Tq/dtp >= 1 entries")
    }

    /// The output position: the weighted sum of the inner table at `t ± P/4`.
    pub(crate) fn sampler(&self) -> Convolved<'_> {
        Convolved {
            q: self.inner_table(),
            weights: self.weights,
            quarter: self.quarter,
        }
    }
}

/// The Posicast output `A*q(t + P/4) + B*q(t - P/4)` as a table sampler.
pub(crate) struct Convolved<'a> {
    q: TableRef<'a>,
    weights: (f64, f64),
    quarter: f64,
}

impl crate::table::Sampler for Convolved<'_> {
    fn position(&self, t: f64) -> f64 {
        let (a, b) = self.weights;
        a * self.q.eval(t + self.quarter).p + b * self.q.eval(t - self.quarter).p
    }
    fn rise(&self, t: f64, tau: f64) -> f64 {
        let (a, b) = self.weights;
        a * self.q.rise(t + self.quarter, tau) + b * self.q.rise(t - self.quarter, tau)
    }
}
