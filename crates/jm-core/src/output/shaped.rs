//! The shaped outputs as table samplers: Posicast's (memo Steps 25–26),
//! the inner trajectory's own PVA table read at `t ± P/4` and weighted
//! ([`PosicastInner`], [`PosicastSampler`]), and any shaper's, the inner
//! move read at each impulse and weighted ([`ShaperSampler`]).
//!
//! Layer 3 (the output): uses the solver's [`crate::posicast`] problem and
//! [`crate::table`].

use crate::error::{Error, ErrorKind};
use crate::posicast::{Problem, Shaping};
use crate::solve::Solution;
use crate::table::{fit, Columns, Ends, Grid, Sampler, TableRef};

/// The inner move's infeasibility as the output's: no trajectory takes
/// the output time `t_total` (the inner time is the solver's business).
fn at(t_total: f64) -> impl Fn(Error) -> Error {
    move |e| {
        if e.kind() == ErrorKind::Infeasible {
            Error::infeasible(t_total)
        } else {
            e
        }
    }
}

/// One Posicast axis's solved inner trajectory, tabulated at `dt/4`, and
/// the weights to convolve it with: what its sampler
/// ([`PosicastInner::sampler`]) reads.
#[derive(Debug, Clone)]
pub(crate) struct PosicastInner {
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

impl PosicastInner {
    /// Builds the inner trajectory for output time `T` (Steps 23–25).
    pub(crate) fn new(problem: &Problem<'_>, t_total: f64) -> Result<PosicastInner, Error> {
        let (q, tq, t_before) = problem.inner_move(t_total)?;
        let inner = Solution::solve(problem.profile, &q, 0., tq).map_err(at(t_total))?;
        if !problem.reads_within_limit(&q, t_before) {
            return Err(Error::infeasible(t_total));
        }
        let dtp = problem.dt / 4.;
        // Tq is a whole multiple of dt, so of dtp; the rounding only absorbs
        // the floating-point error of the subtraction.
        let n_q = (tq / dtp).round() as usize;
        let cols = fit(n_q, 0., dtp, &inner)?;
        Ok(PosicastInner {
            inner,
            after_end_accel: problem.after_end_accel(),
            cols,
            t_first: t_before,
            dtp,
            weights: problem.pc.weights(),
            quarter: 0.25 * problem.pc.mode.period,
        })
    }

    /// The inner table, in the output's time frame (`t_first = t_before`).
    pub(crate) fn inner_table(&self) -> TableRef<'_> {
        TableRef::new(
            Grid {
                t_first: self.t_first,
                dt: self.dtp,
            },
            Ends {
                v0: self.inner.v0,
                pf: self.inner.pfp,
                vf: self.inner.vfp,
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
            weights: self.weights,
            quarter: self.quarter,
        }
    }
}

/// The Posicast output `A*q(t + P/4) + B*q(t - P/4)` as a table sampler.
pub(crate) struct PosicastSampler<'a> {
    q: TableRef<'a>,
    weights: (f64, f64),
    quarter: f64,
}

impl Sampler for PosicastSampler<'_> {
    fn position(&self, t: f64) -> f64 {
        let (a, b) = self.weights;
        a * self.q.eval(t + self.quarter).p + b * self.q.eval(t - self.quarter).p
    }
    fn rise(&self, t: f64, tau: f64) -> f64 {
        let (a, b) = self.weights;
        a * self.q.rise(t + self.quarter, tau) + b * self.q.rise(t - self.quarter, tau)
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
    /// Solves the inner move for output time `T`.
    pub(crate) fn new(s: &Shaping<'_>, t_total: f64) -> Result<ShaperSampler, Error> {
        let (q, tq) = s.inner_move(t_total).ok_or(Error::infeasible(t_total))?;
        let inner = Solution::solve(s.profile, &q, 0., tq).map_err(at(t_total))?;
        if !s.reads_within_limit(&q) {
            return Err(Error::infeasible(t_total));
        }
        // The lead is the centroid: the reads are at t + c - τ_i.
        let lead = s.lead;
        Ok(ShaperSampler {
            inner,
            lead,
            end: lead + tq,
            af: s.mv.af,
            reads: s
                .shaper
                .times()
                .iter()
                .zip(s.shaper.amplitudes())
                .map(|(t, a)| (*a, lead - t))
                .collect(),
        })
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

    /// `q(u + tau) - q(u)`, from rises, never by differencing positions.
    fn q_rise(&self, u: f64, tau: f64) -> f64 {
        // Past the end: vfp*(d2 - d1) + af*(d2² - d1²)/2.
        let tail =
            |d1: f64, d2: f64| self.inner.vfp * (d2 - d1) + 0.5 * self.af * (d2 - d1) * (d2 + d1);
        if u + tau <= self.end {
            self.inner.rise(u - self.lead, tau)
        } else if u >= self.end {
            tail(u - self.end, u + tau - self.end)
        } else {
            let inside = self.end - u;
            self.inner.rise(u - self.lead, inside) + tail(0., tau - inside)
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
            .map(|(a, off)| a * self.q_rise(t + off, tau))
            .sum()
    }
}
