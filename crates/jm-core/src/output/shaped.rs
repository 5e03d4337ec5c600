//! The shaped outputs as table samplers: Posicast's (memo Steps 25–26),
//! the inner trajectory's own PVA table read at `t ± P/4` and weighted
//! ([`PosicastInner`], [`PosicastSampler`]), and any shaper's, the inner
//! move read at each impulse and weighted ([`ShaperSampler`]).
//!
//! Layer 3 (the output): uses the solver's [`crate::posicast`] problem and
//! [`crate::table`].

use crate::error::Error;
use crate::posicast::{Problem, Shaping};
use crate::solve::Solution;
use crate::table::{fit, plain_bends_suffice, Columns, Ends, Grid, Sampler, TableRef};

/// One Posicast axis's solved inner trajectory, tabulated at `dt/4`, and
/// the weights to convolve it with: what its sampler
/// ([`PosicastInner::sampler`]) reads.
///
/// Where the inner motion is fast beside its acceleration over a quarter
/// step (past [`plain_bends_suffice`]), the table is the inner trajectory
/// seen from a frame moving at its start velocity `u`
/// ([`Solution::seen_from`]): `q(s) - u (s - t_before)`, the same piecewise
/// parabolas less a line, which the sampler adds back. Its `V` column is
/// then the inner velocity's change, rounded to an ulp of that change and
/// not of the speed: the velocity steps between one segment's end and the
/// next segment's `V` that rounding leaves in a table are what the
/// output's second differences see, and there an ulp of the speed is a
/// visible part of `a_max dt`. Every other table is the inner
/// trajectory's own, as in the memo.
#[derive(Debug, Clone)]
pub(crate) struct PosicastInner {
    /// The inner solution (its header values go to the output).
    pub inner: Solution,
    /// The inner trajectory's acceleration past its end (the target's).
    after_end_accel: f64,
    /// The velocity `u` of the frame the table is in, if it moves.
    frame: Option<f64>,
    /// The inner trajectory in that frame (the inner one if none).
    seen: Solution,
    cols: Columns,
    t_first: f64,
    dtp: f64,
    weights: (f64, f64),
    quarter: f64,
}

impl PosicastInner {
    /// The inner trajectory's table (Steps 23–25) from its solve, `inner`,
    /// at the output's time ([`Convolved::posicast`](crate::state::Convolved::posicast),
    /// which checks its reads).
    pub(crate) fn new(problem: &Problem<'_>, inner: Solution) -> Result<PosicastInner, Error> {
        let (tq, t_before) = (inner.t_total(), problem.pc.lead(problem.dt));
        let dtp = problem.dt / 4.;
        // Tq is a whole multiple of dt, so of dtp; the rounding only absorbs
        // the floating-point error of the subtraction.
        let n_q = (tq / dtp).round() as usize;
        let frame = (!plain_bends_suffice(inner.speed_per_accel(), dtp)).then_some(inner.v0);
        let seen = frame.map_or(inner, |u| inner.seen_from(u));
        let cols = fit(n_q, 0., dtp, &seen)?;
        Ok(PosicastInner {
            inner,
            after_end_accel: problem.after_end_accel(),
            frame,
            seen,
            cols,
            t_first: t_before,
            dtp,
            weights: problem.pc.weights(),
            quarter: 0.25 * problem.pc.mode.period,
        })
    }

    /// The inner table, in the output's time frame (`t_first = t_before`),
    /// seen from the frame moving at `u` if there is one (its start and end
    /// velocities and its end position too).
    pub(crate) fn inner_table(&self) -> TableRef<'_> {
        TableRef::new(
            Grid {
                t_first: self.t_first,
                dt: self.dtp,
            },
            Ends {
                v0: self.seen.v0,
                pf: self.seen.pfp,
                vf: self.seen.vfp,
                af: self.after_end_accel,
            },
            &self.cols.p,
            &self.cols.v,
            &self.cols.a,
        )
        .expect("the inner table has Tq/dtp >= 1 entries")
    }

    /// The output position: the weighted sum of the inner table at `t ± P/4`.
    pub(crate) fn sampler(&self) -> PosicastSampler<'_> {
        PosicastSampler {
            q: self.inner_table(),
            frame: self.frame.map(|u| (u, self.t_first)),
            weights: self.weights,
            quarter: self.quarter,
            speed_per_accel: self.inner.speed_per_accel(),
        }
    }
}

/// The Posicast output `A*q(t + P/4) + B*q(t - P/4)` as a table sampler,
/// `q` read from the inner table (plus its frame's line, if it moves).
pub(crate) struct PosicastSampler<'a> {
    /// The inner table, in the frame moving at `frame.0` if there is one.
    q: TableRef<'a>,
    /// That frame's velocity `u` and the time it starts from: `q(s)` is
    /// the table's position plus `u (s - t_before)`.
    frame: Option<(f64, f64)>,
    weights: (f64, f64),
    quarter: f64,
    /// The inner solution's.
    speed_per_accel: f64,
}

impl Sampler for PosicastSampler<'_> {
    fn position(&self, t: f64) -> f64 {
        let (a, b) = self.weights;
        let q = |s: f64| match self.frame {
            None => self.q.eval(s).p,
            Some((u, t0)) => self.q.eval(s).p + u * (s - t0),
        };
        a * q(t + self.quarter) + b * q(t - self.quarter)
    }
    fn rise(&self, t: f64, tau: f64) -> f64 {
        let (a, b) = self.weights;
        let q = |s: f64| match self.frame {
            None => self.q.rise(s, tau),
            Some((u, _)) => self.q.rise(s, tau) + u * tau,
        };
        a * q(t + self.quarter) + b * q(t - self.quarter)
    }
    fn rise_in_frame(&self, t: f64, tau: f64, v: f64) -> f64 {
        let (a, b) = self.weights;
        // A table in a frame moving at u is seen from the one moving at v
        // by taking off v - u.
        let w = self.frame.map_or(v, |(u, _)| v - u);
        let q = |s: f64| self.q.rise_in_frame(s, tau, w);
        a * q(t + self.quarter) + b * q(t - self.quarter)
    }
    fn speed_per_accel(&self) -> f64 {
        self.speed_per_accel
    }
}

/// An axis shaped by any shaper, as a table sampler: the inner
/// solution read at `t + c - τ_i` and weighted ([`Shaping`]). The inner
/// move is evaluated exactly (not through a table), and past its end it
/// follows the target, accelerating at `af`.
#[derive(Debug, Clone)]
pub(crate) struct ShaperSampler {
    /// The inner solution (its header values go to the output).
    pub inner: Solution,
    /// Where the inner move starts and ends, in output time.
    lead: f64,
    end: f64,
    /// The target's acceleration, followed past the end.
    af: f64,
    /// `(A_i, c - τ_i)`.
    reads: Vec<(f64, f64)>,
}

impl ShaperSampler {
    /// The sampler of the inner move's solve, `inner`, at the output's
    /// time ([`Convolved::shaper`](crate::state::Convolved::shaper), which
    /// checks its reads).
    pub(crate) fn new(s: &Shaping<'_>, inner: Solution) -> ShaperSampler {
        let tq = inner.t_total();
        // The lead is the centroid: the reads are at t + c - τ_i.
        let lead = s.lead;
        ShaperSampler {
            inner,
            lead,
            end: lead + tq,
            af: s.mv.af,
            reads: s.reads().into_iter().map(|(w, o)| (w, lead + o)).collect(),
        }
    }

    /// The inner move at output time `u`.
    fn q(&self, u: f64) -> f64 {
        if u <= self.end {
            self.inner.position(u - self.lead)
        } else {
            let d = u - self.end;
            self.inner.pfp + self.inner.vfp * d + 0.5 * self.af * d * d
        }
    }

    /// `q(u + tau) - q(u)` of the inner solution `inner` (this sampler's,
    /// or it seen from a moving frame, [`Solution::seen_from`]), from
    /// rises, never by differencing positions.
    fn q_rise(&self, inner: &Solution, u: f64, tau: f64) -> f64 {
        // Past the end: vfp*(d2 - d1) + af*(d2² - d1²)/2.
        let tail = |d1: f64, d2: f64| inner.vfp * (d2 - d1) + 0.5 * self.af * (d2 - d1) * (d2 + d1);
        if u + tau <= self.end {
            inner.rise(u - self.lead, tau)
        } else if u >= self.end {
            tail(u - self.end, u + tau - self.end)
        } else {
            let inside = self.end - u;
            inner.rise(u - self.lead, inside) + tail(0., tau - inside)
        }
    }
}

impl Sampler for ShaperSampler {
    fn position(&self, t: f64) -> f64 {
        self.reads.iter().map(|(a, off)| a * self.q(t + off)).sum()
    }
    fn rise(&self, t: f64, tau: f64) -> f64 {
        self.reads
            .iter()
            .map(|(a, off)| a * self.q_rise(&self.inner, t + off, tau))
            .sum()
    }
    fn rise_in_frame(&self, t: f64, tau: f64, v: f64) -> f64 {
        let inner = self.inner.seen_from(v);
        self.reads
            .iter()
            .map(|(a, off)| a * self.q_rise(&inner, t + off, tau))
            .sum()
    }
    /// The inner solution's (its tail past the end moves at its `vfp`).
    fn speed_per_accel(&self) -> f64 {
        self.inner.speed_per_accel()
    }
}
