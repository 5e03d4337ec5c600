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
    /// `Tq <= 0` is infeasible.
    pub(crate) fn inner_move(&self, t_total: f64) -> Result<(Move, f64, f64), Error> {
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

    /// The convolution reads `q` up to `P/4` past the lag, where `q` is
    /// extrapolated with its final acceleration: the output velocity is a
    /// weighted mean of `q`'s, so `q` must keep `|v| <= v_max` there too (not
    /// checked by the 1999 listing). `q` ends with `vfpq` and accelerates at
    /// `af` (TylerC) for `t_after + P/4`.
    /// The inner trajectory's acceleration past its end: the target's.
    pub(crate) fn after_end_accel(&self) -> f64 {
        self.mv.af
    }

    pub(crate) fn reads_within_limit(&self, q: &Move, t_after: f64) -> bool {
        let af = self.after_end_accel();
        (q.vf + af * (t_after + 0.25 * self.pc.mode.period)).abs() <= q.v_max
    }

    /// Trial: is the Posicast axis feasible at output time `T`? (It is iff
    /// its inner trajectory is feasible at `Tq`.)
    pub(crate) fn feasible(&self, t_total: f64) -> Result<bool, Error> {
        match self.inner_move(t_total) {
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

    /// The inner move at output time `T` and its duration `Tq` (`None`
    /// where `Tq` is under half a step: infeasible).
    pub(crate) fn inner_move(&self, t_total: f64) -> Option<(Move, f64)> {
        let mv = self.mv;
        let (lead, lag, var) = (self.lead, self.lag, self.var);
        let tq = t_total - lead - lag;
        if !(tq >= 0.5 * self.dt) {
            return None;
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
        Some((q, tq))
    }

    /// Whether the reads past the inner move's end, up to `G + c`, keep
    /// `|v| <= v_max`.
    pub(crate) fn reads_within_limit(&self, q: &Move) -> bool {
        (q.vf + self.mv.af * (self.lag + self.lead)).abs() <= q.v_max
    }

    /// Trial: is the shaped axis feasible at output time `T`?
    pub(crate) fn feasible(&self, t_total: f64) -> Result<bool, Error> {
        match self.inner_move(t_total) {
            Some((q, tq)) => {
                Ok(Solution::trial(self.profile, &q, 0., tq)? && self.reads_within_limit(&q))
            }
            None => Ok(false),
        }
    }
}
