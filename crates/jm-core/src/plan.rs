//! Plans evaluated exactly, without a table ([`Plan`]), and the online
//! planner of a control loop ([`Online`]), which re-plans from the axis's
//! state whenever the state or the target leaves the current plan.
//!
//! A plan is the motion itself: the memo's three regions (after a lead-in
//! from the state's acceleration, [`crate::state`]), or a Posicast or
//! shaped axis's convolution of its inner move. Planning costs the search
//! and one solve per axis, whatever `T/dt`; the memo's PVA table is built
//! only when asked for ([`Plan::table`]).
//!
//! Layer 4 (the public API): uses [`crate::pipeline`] and
//! [`crate::trajectory`].

use crate::error::{Entry, Error, ErrorKind, Field};
use crate::pipeline::{Line, Spec, Timed, Timing, VecSink};
use crate::problem::{Cancel, Move, Sync, MAX_AXES};
use crate::profile::{KnownShapes, Profile};
use crate::search::SearchRule;
use crate::state::{AxisPlan, Motion, Pvaj, Segment};
use crate::trajectory::{no_such_axis, Generator, Trajectory};

/// A planned motion of every axis, evaluated exactly at any time.
///
/// ```
/// use jm_core::{Generator, Move, Profile};
/// let g = Generator::new(Profile::TylerB, 0.1).axis(Move::new(0.0, 1.0, 0.67, 0.2));
/// let plan = g.plan()?;
/// assert!((plan.duration() - 6.4).abs() < 1e-9); // the memo's 1° TylerB step
/// let end = plan.eval_axis(0, plan.duration())?;
/// assert!((end.p - 1.0).abs() < 1e-12 && end.v.abs() < 1e-12);
/// // The table on demand is the one fastest() builds.
/// assert_eq!(plan.table()?, g.fastest()?);
/// # Ok::<(), jm_core::Error>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Plan {
    generator: Generator,
    /// How the axes share their time, and each axis's own.
    timed: Timed,
    /// Each axis's motion, or for [`Sync::Phase`] the one normalised
    /// motion that `line` scales.
    axes: Vec<Motion>,
    line: Option<Line>,
}

impl Generator {
    /// The fastest plan (the time [`Generator::fastest`] finds), without
    /// its table: each axis's motion, evaluated exactly
    /// ([`Plan::eval_axis`]). Its cost does not grow with `T/dt`.
    ///
    /// ```
    /// use jm_core::{Generator, Move, Profile};
    /// let g = Generator::new(Profile::TylerA, 0.001).axis(Move::new(0.0, 360.0, 0.67, 0.2));
    /// assert_eq!(g.plan()?.duration(), g.fastest_time()?);
    /// # Ok::<(), jm_core::Error>(())
    /// ```
    pub fn plan(&self) -> Result<Plan, Error> {
        self.plan_for(Timing::Fastest)
    }

    /// The plan of total time `t_total` (a whole multiple of `dt`, as for
    /// [`Generator::with_duration`]).
    ///
    /// ```
    /// use jm_core::{Generator, Move, Profile};
    /// let g = Generator::new(Profile::SvH4, 0.1).axis(Move::new(0.0, 1.0, 0.67, 0.2));
    /// let plan = g.plan_with_duration(10.0)?;
    /// assert_eq!(plan.duration(), 10.0);
    /// assert!(g.plan_with_duration(10.05).is_err()); // not a whole number of steps
    /// # Ok::<(), jm_core::Error>(())
    /// ```
    pub fn plan_with_duration(&self, t_total: f64) -> Result<Plan, Error> {
        self.plan_for(Timing::Fixed(t_total))
    }

    fn plan_for(&self, timing: Timing) -> Result<Plan, Error> {
        let (timed, axes, line) = self.spec().plan(timing)?;
        Ok(Plan {
            generator: self.clone(),
            timed,
            axes,
            line,
        })
    }
}

impl Plan {
    /// The total time `T`.
    ///
    /// ```
    /// use jm_core::{Generator, Move, Profile};
    /// let plan = Generator::new(Profile::TylerA, 0.1).axis(Move::new(0.0, 1.0, 0.67, 0.2)).plan()?;
    /// assert!((plan.duration() - 4.5).abs() < 1e-12);
    /// # Ok::<(), jm_core::Error>(())
    /// ```
    #[must_use]
    pub fn duration(&self) -> f64 {
        self.timed.t_total
    }

    /// How the axes share their time: the mode actually used, as
    /// [`crate::Header::sync`] says for a table.
    ///
    /// ```
    /// use jm_core::{Generator, Move, Profile, Sync};
    /// let g = Generator::new(Profile::TylerB, 0.1)
    ///     .axes([Move::new(0.0, 1.0, 0.67, 0.2), Move::new(0.0, -2.0, 0.67, 0.2)]);
    /// assert_eq!(g.clone().sync(Sync::Phase).plan()?.sync(), Sync::Phase);
    /// // A start velocity off the line: Time.
    /// let off = g.axis(Move::new(0.0, 1.0, 0.67, 0.2).velocities(0.1, 0.0)).sync(Sync::Phase);
    /// assert_eq!(off.plan()?.sync(), Sync::Time);
    /// # Ok::<(), jm_core::Error>(())
    /// ```
    #[must_use]
    pub fn sync(&self) -> Sync {
        self.timed.sync
    }

    /// Axis `axis`'s own duration, after which it holds its end state:
    /// [`Plan::duration`] for every axis but with [`Sync::None`], where it
    /// is the axis's own fastest time. `None` for an axis the plan does not
    /// have.
    ///
    /// ```
    /// use jm_core::{Generator, Move, Profile, Sync};
    /// let plan = Generator::new(Profile::TylerA, 0.1)
    ///     .axes([Move::new(0.0, 1.0, 0.67, 0.2), Move::new(0.0, 0.25, 0.67, 0.2)])
    ///     .sync(Sync::None)
    ///     .plan()?;
    /// assert!((plan.duration() - 4.5).abs() < 1e-9);
    /// assert!((plan.axis_duration(1).unwrap() - 2.3).abs() < 1e-9);
    /// let end = plan.eval_axis(1, 3.0)?; // after its own end: held
    /// assert_eq!((end.p, end.v), (0.25, 0.0));
    /// assert_eq!(plan.axis_duration(2), None);
    /// # Ok::<(), jm_core::Error>(())
    /// ```
    #[must_use]
    pub fn axis_duration(&self, axis: usize) -> Option<f64> {
        (axis < self.n_axes()).then(|| self.timed.times[axis])
    }

    /// The number of axes.
    ///
    /// ```
    /// use jm_core::{Generator, Move, Profile};
    /// let m = Move::new(0.0, 1.0, 0.67, 0.2);
    /// let plan = Generator::new(Profile::TylerA, 0.1).axes([m.clone(), m]).plan()?;
    /// assert_eq!(plan.n_axes(), 2);
    /// # Ok::<(), jm_core::Error>(())
    /// ```
    #[must_use]
    pub fn n_axes(&self) -> usize {
        self.line.as_ref().map_or(self.axes.len(), |l| l.n)
    }

    /// Axis `axis` at time `t`: position, velocity, acceleration and jerk
    /// of the motion itself, extrapolated before the start (at the start's
    /// velocity) and after the end (with the target) as the memo's eval
    /// is. A non-finite `t` is [`ErrorKind::BadEvalTime`], a motion past
    /// the range of a double [`ErrorKind::EvalOverflow`], a missing axis
    /// [`ErrorKind::NoSuchAxis`].
    ///
    /// ```
    /// use jm_core::{ErrorKind, Generator, Move, Profile};
    /// let m = Move::new(0.0, 1.0, 0.67, 0.2).initial_accel(-0.1);
    /// let plan = Generator::new(Profile::SvH3, 0.01).axis(m).plan()?;
    /// assert_eq!(plan.eval_axis(0, 0.0)?.a, -0.1); // starts at a0
    /// assert_eq!(plan.eval_axis(0, f64::NAN).unwrap_err().kind(), ErrorKind::BadEvalTime);
    /// assert_eq!(plan.eval_axis(1, 0.0).unwrap_err().kind(), ErrorKind::NoSuchAxis);
    /// # Ok::<(), jm_core::Error>(())
    /// ```
    pub fn eval_axis(&self, axis: usize, t: f64) -> Result<Pvaj, Error> {
        let t = crate::table::eval_time(t)?;
        let s = match &self.line {
            None => self.axes.get(axis).ok_or_else(|| no_such_axis(axis))?.at(t),
            Some(line) if axis < line.n => line.at(axis, &self.axes[0], t, self.timed.t_total),
            Some(_) => return Err(no_such_axis(axis)),
        };
        if s.is_finite() {
            Ok(s)
        } else {
            Err(Error::of(ErrorKind::EvalOverflow, Field::T, t).on_axis(axis))
        }
    }

    /// The position range `(p_lo, p_hi)` of axis `axis` over `[0, T]`.
    /// For a plain axis, with or without a lead-in from its state, it is
    /// exact to rounding: the ends, the region boundaries and the
    /// positions where the velocity crosses 0 inside a region. For a
    /// Posicast or shaped axis it is a bound: the inner move's range over
    /// the times the convolution reads, widened by `N R` where the
    /// shaper's impulses are negative (`N` the sum of their magnitudes,
    /// `R` the inner range's width). A missing axis is
    /// [`ErrorKind::NoSuchAxis`].
    ///
    /// ```
    /// use jm_core::{Generator, Move, Profile};
    /// // From 0.6 deg/s toward 1 deg: the fastest TylerB plan overshoots to
    /// // 2.12; with p_max = 2 the fastest plan within it is longer, and stays
    /// // below 2.
    /// let m = Move::new(0.0, 1.0, 0.67, 0.2).velocities(0.6, 0.0);
    /// let free = Generator::new(Profile::TylerB, 0.01).axis(m.clone()).plan()?;
    /// let (_, hi) = free.position_range(0)?;
    /// assert!(hi > 2.12);
    /// let kept = Generator::new(Profile::TylerB, 0.01)
    ///     .axis(m.position_limits(-1.0, 2.0))
    ///     .plan()?;
    /// let (lo, hi) = kept.position_range(0)?;
    /// assert!(lo == 0.0 && hi <= 2.0 && kept.duration() > free.duration());
    /// assert!(kept.position_range(1).is_err());
    /// # Ok::<(), jm_core::Error>(())
    /// ```
    pub fn position_range(&self, axis: usize) -> Result<(f64, f64), Error> {
        match &self.line {
            None => {
                let m = self.axes.get(axis).ok_or_else(|| no_such_axis(axis))?;
                Ok(crate::range::motion_range(m, self.timed.times[axis]))
            }
            Some(line) if axis < line.n => {
                let unit = crate::range::motion_range(&self.axes[0], self.timed.t_total);
                Ok(line.scaled_range(axis, unit))
            }
            Some(_) => Err(no_such_axis(axis)),
        }
    }

    /// The peak `|jerk|` of axis `axis`, in closed form from its regions
    /// (as [`AxisHeader::peak_jerk`](crate::AxisHeader::peak_jerk)):
    /// infinite for TylerA and TylerAC; for a Posicast or shaped axis, its
    /// command's own (the largest `|Σ w_i q'''(t + o_i)|` of its inner
    /// move `q`). A missing axis is [`ErrorKind::NoSuchAxis`].
    ///
    /// ```
    /// use jm_core::{Generator, Move, Profile};
    /// let m = Move::new(0.0, 1.0, 0.67, 0.2);
    /// let free = Generator::new(Profile::TylerB, 0.01).axis(m.clone()).plan()?;
    /// let kept = Generator::new(Profile::TylerB, 0.01).axis(m.jerk_limit(0.05)).plan()?;
    /// assert!(free.peak_jerk(0)? > 0.2 && kept.peak_jerk(0)? <= 0.05);
    /// assert!(kept.duration() > free.duration());
    /// # Ok::<(), jm_core::Error>(())
    /// ```
    pub fn peak_jerk(&self, axis: usize) -> Result<f64, Error> {
        match &self.line {
            None => Ok(self
                .axes
                .get(axis)
                .ok_or_else(|| no_such_axis(axis))?
                .peak_jerk(self.timed.times[axis])),
            Some(line) if axis < line.n => {
                // An axis that stands still has no jerk (0, not 0 times
                // TylerA's infinity).
                let r = line.scale(axis);
                Ok(if r == 0. {
                    0.
                } else {
                    r.abs() * self.axes[0].peak_jerk(self.timed.t_total)
                })
            }
            Some(_) => Err(no_such_axis(axis)),
        }
    }

    /// Every axis at time `t` ([`Plan::eval_axis`]).
    ///
    /// ```
    /// use jm_core::{Generator, Move, Profile};
    /// let m = Move::new(0.0, 1.0, 0.67, 0.2);
    /// let plan = Generator::new(Profile::TylerB, 0.1).axes([m.clone(), m.velocities(0.0, 0.0)]).plan()?;
    /// let at = plan.eval(1.0)?;
    /// assert_eq!(at.len(), 2);
    /// assert_eq!(at[0], at[1]);
    /// # Ok::<(), jm_core::Error>(())
    /// ```
    pub fn eval(&self, t: f64) -> Result<Vec<Pvaj>, Error> {
        (0..self.n_axes()).map(|i| self.eval_axis(i, t)).collect()
    }

    /// The memo's PVA table of this plan: the one [`Generator::fastest`]
    /// (or [`Generator::with_duration`]) builds, bit for bit.
    ///
    /// ```
    /// use jm_core::{Generator, Move, Profile};
    /// let g = Generator::new(Profile::TylerB, 0.1).axis(Move::new(0.0, 1.0, 0.67, 0.2).initial_accel(0.1));
    /// let t = g.plan()?.table()?;
    /// assert_eq!(t, g.fastest()?);
    /// assert_eq!(t.axes()[0].accelerations()[0] > 0.09, true); // starts accelerating
    /// # Ok::<(), jm_core::Error>(())
    /// ```
    pub fn table(&self) -> Result<Trajectory, Error> {
        let mut sink = VecSink(Vec::new());
        let built = self
            .generator
            .spec()
            .build_at(&self.timed, self.line.as_ref(), &mut sink)?;
        Ok(Trajectory::from_built(built, sink))
    }
}

/// The state of one axis: position, velocity and acceleration.
///
/// ```
/// let s = jm_core::plan::State { p: 1.0, v: 0.0, a: 0.0 };
/// assert_eq!(s, jm_core::plan::State::at_rest(1.0));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct State {
    /// Position.
    pub p: f64,
    /// Velocity.
    pub v: f64,
    /// Acceleration.
    pub a: f64,
}

impl State {
    /// At rest at `p`.
    ///
    /// ```
    /// assert_eq!(jm_core::plan::State::at_rest(2.0).v, 0.0);
    /// ```
    #[must_use]
    pub fn at_rest(p: f64) -> State {
        State { p, v: 0., a: 0. }
    }

    /// With each value below the numeric domain's smallest magnitude
    /// ([`crate::problem::DOMAIN_MIN`], 1e-100) taken as 0: a loop's own
    /// commands come that close to 0 (an acceleration `1e-132` at the end
    /// of a region), and the planner takes them as the zero they are.
    fn flushed(self) -> State {
        let f = |x: f64| {
            if x.abs() < crate::problem::DOMAIN_MIN {
                0.
            } else {
                x
            }
        };
        State {
            p: f(self.p),
            v: f(self.v),
            a: f(self.a),
        }
    }

    /// Moved on by `t` as a parabola (a moving target's state `t` later).
    fn moved(self, t: f64) -> State {
        State {
            p: self.p + self.v * t + 0.5 * self.a * t * t,
            v: self.v + self.a * t,
            a: self.a,
        }
    }
}

/// One axis's limits for [`Online`].
///
/// ```
/// let l = jm_core::plan::Limits { v_max: 0.67, a_max: 0.2 };
/// assert!(jm_core::plan::Online::new(jm_core::Profile::TylerB, 0.001, &[l]).is_ok());
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Limits {
    /// Velocity limit (`> 0`).
    pub v_max: f64,
    /// Acceleration limit (`> 0`).
    pub a_max: f64,
}

/// The relative tolerance within which a state or a target is "on the
/// plan" ([`Online::update`]): far below any change a loop makes, far
/// above the rounding of moving a target on by its own velocity.
pub const ON_PLAN_TOL: f64 = 1e-9;

/// An online planner, in the style of Ruckig's `update`: each control
/// cycle it takes the axes' state and the target now, and returns the
/// commanded state one `dt` later on the fastest plan to that target.
///
/// It re-plans only when the state or the target leaves the current plan
/// (beyond [`ON_PLAN_TOL`]); given its own previous output and an
/// unchanged target (a moving target moved on by its own velocity and
/// acceleration), it continues the plan exactly. Each plan takes the
/// shortest feasible whole multiple of `dt` ([`SearchRule::Shortest`]): a
/// control loop wants the fastest motion, where the memo's search may stop
/// at a later window of a moving start. Every plan starts at the
/// state given, acceleration included, so the commands are continuous in
/// acceleration for the smooth profiles; a state outside the limits is
/// brought inside first ([`crate::state`]). `update` allocates nothing.
///
/// An axis may cancel a resonant mode ([`Online::with_cancel`]): then the
/// planner plans the axis's *reference* online, and commands the
/// reference convolved with the shaper's impulses (Posicast's two, or any
/// [`crate::shaper::Shaper`]'s). A re-plan changes only the reference, from
/// the reference's own state, so the command is always the convolution of
/// one continuous reference: its acceleration stays continuous, its
/// limits hold (the reference keeps `v_max` and `a_max` over the shaper's
/// gain), and once the reference is steady the command is steady one
/// shaper duration later with the mode's residual vibration cancelled,
/// however often the move was re-planned on the way (the cancellation is
/// linear in the reference). The reference aims at the target moved on by
/// the shaper's centroid, so the command itself ends on a moving target.
///
/// ```
/// use jm_core::plan::{Limits, Online, State};
/// use jm_core::Profile;
/// let mut online = Online::new(Profile::TylerB, 0.01, &[Limits { v_max: 0.67, a_max: 0.2 }])?;
/// let mut s = [State::at_rest(0.0)];
/// let target = [State::at_rest(1.0)];
/// for _ in 0..700 {
///     s[0] = online.update(&s, &target)?[0];
/// }
/// assert!((s[0].p - 1.0).abs() < 1e-12 && s[0].v.abs() < 1e-12);
/// assert_eq!(online.replans(), 1); // planned once, then followed
/// # Ok::<(), jm_core::Error>(())
/// ```
#[derive(Debug, Clone)]
pub struct Online {
    profile: Profile,
    dt: f64,
    n: usize,
    limits: [Limits; MAX_AXES],
    axes: Vec<Reference>,
    /// The step of the last `current` (time `k*dt` of the planner's clock).
    k: u64,
    /// The target of the last update, at step `target_step`.
    target: [State; MAX_AXES],
    target_step: u64,
    out: [State; MAX_AXES],
    planned: bool,
    replans: u64,
    /// The moves of a re-plan, kept so that a re-plan builds none.
    moves: [Move; MAX_AXES],
    /// The plans of the last two re-plans, each axis's in place: `live`
    /// is the current one, started at step `start`; a re-plan fills the
    /// other and, once it has succeeded, makes it the current one, so
    /// that nothing is copied and an error changes nothing. A shaped
    /// axis's reference also keeps its plan in its history.
    plans: [[AxisPlan; MAX_AXES]; 2],
    live: usize,
    start: u64,
    /// The axis whose time the last re-plan took (the slowest), which a
    /// re-plan searches first.
    slowest: usize,
    /// The shapes each plain axis's commands last computed (in a shaped
    /// segment of a lead-in or in region 1), which the rest of that piece
    /// starts with on a re-plan where they are the ones at its start
    /// (they are kept with the time they are of, so an older command's
    /// are never taken for the last one's).
    known: [Option<KnownShapes>; MAX_AXES],
}

/// One axis's reference: where it was steady before its first plan, its
/// plans with the step each starts at (the newest last, the older ones
/// kept while the shaper still reads them), and its shaper's impulses.
#[derive(Debug, Clone)]
struct Reference {
    /// The steady line `(p, v)` at step `base.2`, before the first plan.
    base: (f64, f64, u64),
    plans: std::collections::VecDeque<(u64, AxisPlan)>,
    /// The impulses `(t_i, w_i)` (a single `(0, 1)` for a plain axis).
    impulses: Vec<(f64, f64)>,
    /// The centroid `L`, the spread `Var`, the gain `sum |w_i|`, and the
    /// last impulse's time (how far back the command reads).
    lead: f64,
    var: f64,
    gain: f64,
    span: f64,
}

impl Reference {
    fn new(cancel: &Cancel, dt: f64) -> Result<Reference, Error> {
        let impulses: Vec<(f64, f64)> = match cancel {
            Cancel::Shaper(s) => s
                .times()
                .iter()
                .copied()
                .zip(s.amplitudes().iter().copied())
                .collect(),
            Cancel::Posicast(pc) if pc.mode.period > 0. => {
                let (a, b) = pc.weights();
                vec![(0., a), (0.5 * pc.mode.period, b)]
            }
            _ => vec![(0., 1.)],
        };
        let lead: f64 = impulses.iter().map(|(t, w)| t * w).sum();
        let var = impulses
            .iter()
            .map(|(t, w)| w * (t - lead) * (t - lead))
            .sum();
        let gain = impulses.iter().map(|(_, w)| w.abs()).sum();
        let span = impulses.iter().map(|(t, _)| *t).fold(0., f64::max);
        // Each update adds at most one plan, and a plan is dropped once
        // the shaper reads only later ones: at most span/dt + 2 are kept.
        let cap = (span / dt).ceil() + 3.;
        if !(cap <= MAX_HISTORY) {
            return Err(Error::of(ErrorKind::TooBig, Field::Period, span));
        }
        // A long shaper's history is large (up to 2^20 plans): no memory
        // for it is an error, not an abort.
        let mut plans = std::collections::VecDeque::new();
        plans
            .try_reserve_exact(cap as usize)
            .map_err(|_| Error::of(ErrorKind::Alloc, Field::Period, span))?;
        Ok(Reference {
            base: (0., 0., 0),
            plans,
            impulses,
            lead,
            var,
            gain,
            span,
        })
    }

    /// The reference `ti` before step `k`: each plan read at its own
    /// time `(k - start) dt - ti`, a whole number of steps exactly where
    /// `ti` is 0, so that a plain axis's commands are its plan's own at
    /// `j dt`.
    fn at(&self, k: u64, ti: f64, dt: f64) -> Pvaj {
        let since = |start: u64| {
            let steps = if k >= start {
                (k - start) as f64
            } else {
                -((start - k) as f64)
            };
            steps * dt - ti
        };
        for (start, plan) in self.plans.iter().rev() {
            let t = since(*start);
            if t >= 0. {
                return plan.at(t);
            }
        }
        let (p, v, k0) = self.base;
        Pvaj {
            p: p + v * since(k0),
            v,
            a: 0.,
            j: 0.,
        }
    }

    /// The command at step `k`: the reference read at each impulse,
    /// weighted.
    fn command(&self, k: u64, dt: f64) -> State {
        let mut s = State::default();
        for &(ti, w) in &self.impulses {
            let r = self.at(k, ti, dt);
            s.p += w * r.p;
            s.v += w * r.v;
            s.a += w * r.a;
        }
        s
    }

    /// Restarts the reference as a steady line whose command is at
    /// `(p, v)` at step `k` (a shaped axis restarts from steady motion).
    fn restart(&mut self, c: State, k: u64) {
        self.plans.clear();
        self.base = (c.p + c.v * self.lead, c.v, k);
    }

    /// Drops the plans that no read from step `k` on needs.
    fn prune(&mut self, k: u64, dt: f64) {
        while self.plans.len() >= 2 && self.at_or_after(k, self.span, dt) {
            self.plans.pop_front();
        }
    }

    /// Whether the second plan starts no later than `span` before step
    /// `k` (then no read from `k` on needs the first).
    fn at_or_after(&self, k: u64, span: f64, dt: f64) -> bool {
        let start = self.plans[1].0;
        k >= start && (k - start) as f64 * dt >= span
    }

    #[inline]
    fn push(&mut self, k: u64, plan: AxisPlan) {
        if self.plans.len() == self.plans.capacity() {
            self.plans.pop_front();
        }
        self.plans.push_back((k, plan));
    }

    fn shaped(&self) -> bool {
        self.impulses.len() > 1
    }
}

/// A plain axis's command `steps` steps into its plan: the plan's own
/// state there, as a shaped axis's is the sum of its weighted reads (a
/// plain axis's one read weighs 1, and the sum starts at 0, so a zero is
/// always +0).
#[inline]
fn plain_command(
    plan: &AxisPlan,
    steps: u64,
    dt: f64,
    keep: Option<&mut Option<KnownShapes>>,
) -> State {
    let t = steps as f64 * dt;
    let r = match keep {
        Some(keep) => plan.at_kept(t, keep),
        None => plan.at(t),
    };
    State {
        p: 0. + r.p,
        v: 0. + r.v,
        a: 0. + r.a,
    }
}

/// The most plans a shaped axis's history may need
/// ([`Online::with_cancel`]): a shaper longer than this many steps of `dt`
/// is [`ErrorKind::TooBig`].
const MAX_HISTORY: f64 = 1_048_576.;

impl Online {
    /// An online planner for `limits.len()` axes (1 to [`MAX_AXES`]) with
    /// `profile` and the control period `dt`. Bad limits or `dt` get the
    /// errors the generator gives them.
    ///
    /// ```
    /// use jm_core::plan::{Limits, Online};
    /// use jm_core::{ErrorKind, Profile};
    /// let e = Online::new(Profile::TylerB, 0.001, &[Limits { v_max: 0.0, a_max: 0.2 }]).unwrap_err();
    /// assert_eq!(e.kind(), ErrorKind::BadVMax);
    /// assert_eq!(Online::new(Profile::TylerB, 0.001, &[]).unwrap_err().kind(), ErrorKind::NAxes);
    /// ```
    pub fn new(profile: Profile, dt: f64, limits: &[Limits]) -> Result<Online, Error> {
        let none: [Cancel; MAX_AXES] = Default::default();
        let n = limits.len().min(MAX_AXES);
        Online::with_cancel(profile, dt, limits, &none[..n])
    }

    /// An online planner whose axis `i` cancels a mode as `cancel[i]`
    /// says (one per axis; [`Cancel::None`] for a plain axis). A Posicast
    /// mode is its two impulses, `A` at 0 and `B` half a period later.
    /// A shaper longer than 2^20 steps is [`ErrorKind::TooBig`].
    ///
    /// ```
    /// use jm_core::plan::{Limits, Online, State};
    /// use jm_core::shaper::{Design, Shaper};
    /// use jm_core::{Cancel, Mode, Profile};
    /// let zvd = Shaper::design(Design::Zvd, Mode::new(0.5, 0.0))?;
    /// let l = Limits { v_max: 0.67, a_max: 0.2 };
    /// let mut o = Online::with_cancel(Profile::TylerB, 0.01, &[l], &[Cancel::Shaper(zvd)])?;
    /// let mut s = [State::at_rest(0.0)];
    /// for _ in 0..800 {
    ///     s[0] = o.update(&s, &[State::at_rest(1.0)])?[0];
    /// }
    /// assert!((s[0].p - 1.0).abs() < 1e-12 && s[0].v.abs() < 1e-12);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn with_cancel(
        profile: Profile,
        dt: f64,
        limits: &[Limits],
        cancel: &[Cancel],
    ) -> Result<Online, Error> {
        let checks = crate::problem::Checks::new(Entry::Calc, profile, dt, 0.);
        checks.axis_count(limits.len())?;
        if cancel.len() != limits.len() {
            return Err(Error::of(ErrorKind::NAxes, Field::Axes, cancel.len() as f64).global());
        }
        let mut axes = Vec::with_capacity(limits.len());
        for (i, (l, c)) in limits.iter().zip(cancel).enumerate() {
            let m = Move {
                cancel: c.clone(),
                ..Move::new(0., 0., l.v_max, l.a_max)
            };
            let entry = if c.is_none() {
                Entry::Calc
            } else {
                Entry::Posicast
            };
            let checks = crate::problem::Checks::new(entry, profile, dt, 0.);
            // Axis i's checks, which name it (as a request's later axes'
            // do), after the count's.
            checks.axis(i, &m)?;
            axes.push(Reference::new(c, dt).map_err(|e| e.on_axis(i))?);
        }
        let mut lim = [Limits {
            v_max: 1.,
            a_max: 1.,
        }; MAX_AXES];
        lim[..limits.len()].copy_from_slice(limits);
        Ok(Online {
            profile,
            dt,
            n: limits.len(),
            limits: lim,
            axes,
            k: 0,
            target: [State::default(); MAX_AXES],
            target_step: 0,
            out: [State::default(); MAX_AXES],
            planned: false,
            replans: 0,
            moves: std::array::from_fn(|_| Move::new(0., 0., 1., 1.)),
            plans: [[AxisPlan::EMPTY; MAX_AXES]; 2],
            live: 0,
            start: 0,
            slowest: 0,
            known: [None; MAX_AXES],
        })
    }

    /// The number of axes.
    ///
    /// ```
    /// use jm_core::plan::{Limits, Online};
    /// let l = Limits { v_max: 1.0, a_max: 1.0 };
    /// assert_eq!(Online::new(jm_core::Profile::TylerA, 0.01, &[l, l])?.n_axes(), 2);
    /// # Ok::<(), jm_core::Error>(())
    /// ```
    #[must_use]
    pub fn n_axes(&self) -> usize {
        self.n
    }

    /// How many times [`Online::update`] has planned.
    ///
    /// ```
    /// use jm_core::plan::{Limits, Online, State};
    /// let mut o = Online::new(jm_core::Profile::TylerB, 0.01, &[Limits { v_max: 1.0, a_max: 1.0 }])?;
    /// let s = o.update(&[State::at_rest(0.0)], &[State::at_rest(1.0)])?[0];
    /// o.update(&[s], &[State::at_rest(2.0)])?; // the target moved: a new plan
    /// assert_eq!(o.replans(), 2);
    /// # Ok::<(), jm_core::Error>(())
    /// ```
    #[must_use]
    pub fn replans(&self) -> u64 {
        self.replans
    }

    /// The current plan's total time (0 before the first update): how
    /// long the newest reference plan takes from its start.
    ///
    /// ```
    /// use jm_core::plan::{Limits, Online, State};
    /// let mut o = Online::new(jm_core::Profile::TylerB, 0.1, &[Limits { v_max: 0.67, a_max: 0.2 }])?;
    /// o.update(&[State::at_rest(0.0)], &[State::at_rest(1.0)])?;
    /// assert!((o.duration() - 6.4).abs() < 1e-9);
    /// # Ok::<(), jm_core::Error>(())
    /// ```
    #[must_use]
    pub fn duration(&self) -> f64 {
        if !self.planned {
            return 0.;
        }
        self.plans[self.live][..self.n]
            .iter()
            .map(AxisPlan::duration)
            .fold(0., f64::max)
    }

    /// The time on the current plan of the last command (0 before the
    /// first update).
    ///
    /// ```
    /// use jm_core::plan::{Limits, Online, State};
    /// let mut o = Online::new(jm_core::Profile::TylerB, 0.01, &[Limits { v_max: 0.67, a_max: 0.2 }])?;
    /// let s = o.update(&[State::at_rest(0.0)], &[State::at_rest(1.0)])?[0];
    /// o.update(&[s], &[State::at_rest(1.0)])?;
    /// assert!((o.time() - 0.02).abs() < 1e-15);
    /// # Ok::<(), jm_core::Error>(())
    /// ```
    #[must_use]
    pub fn time(&self) -> f64 {
        if !self.planned {
            return 0.;
        }
        // Every re-plan plans every axis: the newest plans all start at
        // the last re-plan's step.
        (self.k + 1 - self.start.min(self.k + 1)) as f64 * self.dt
    }

    /// How long the plan in force on `axis` carries on the region of its
    /// profile's shape that its previous plan was in, rounded up to a
    /// whole step, before its own regions start: 0 where it was planned
    /// from the state alone (the first plan; a state that is not the last
    /// command; a coast, a hold or the time past the last plan's end;
    /// TylerA and TylerAC; a target that moved too far for that, or a plan
    /// with the region that failed: see [`Online::update`]), or for an
    /// axis there is not.
    ///
    /// ```
    /// use jm_core::plan::{Limits, Online, State};
    /// use jm_core::Profile;
    /// let mut o = Online::new(Profile::TylerB, 0.001, &[Limits { v_max: 0.67, a_max: 0.2 }])?;
    /// let mut s = [State::at_rest(0.0)];
    /// for _ in 0..1000 {
    ///     s = [o.update(&s, &[State::at_rest(1.0)])?[0]];
    /// }
    /// assert_eq!(o.carried(0), 0.0); // planned once, from rest
    /// // A second into the first region (3.125 s long), the target moves
    /// // a little: the new plan finishes that region first.
    /// o.update(&s, &[State::at_rest(1.01)])?;
    /// assert!((o.carried(0) - 2.125).abs() < 1e-9);
    /// # Ok::<(), jm_core::Error>(())
    /// ```
    #[must_use]
    pub fn carried(&self, axis: usize) -> f64 {
        if axis >= self.n || !self.planned {
            return 0.;
        }
        self.plans[self.live][axis]
            .lead
            .as_ref()
            .map_or(0., |l| l.head_len())
    }

    /// One control cycle: `current` is each axis's state now, `target`
    /// each axis's target now (moving on at its velocity and
    /// acceleration, as the memo's moving target does). Returns each
    /// axis's commanded state one `dt` later, on the current plan if the
    /// state and the target are still on it, else on a new fastest plan
    /// from `current` (a whole number of `dt`, every axis finishing
    /// together).
    ///
    /// Where the state is the last command and the profile is a smooth
    /// one (TylerB, TylerC, SvH3, SvH4), the new plan first carries on the
    /// rest of the region of its shape that the last plan is in (its
    /// acceleration and jerk go on as they were), to the next whole step,
    /// and plans from there; [`Online::carried`] says how long. So a plan
    /// re-made every cycle does not give up the rise or the fall it is
    /// in. It does not where that region lasts longer than a blend from
    /// its acceleration would (see the lead-in in the module docs of
    /// [`crate::state`]) and the plan after it would change the velocity
    /// back, in its first region, by more than the region's rest adds: the
    /// target moved too far (an abort, say), and the axis plans from its
    /// state at once.
    ///
    /// Errors: a count of states or targets other than the axes'
    /// ([`ErrorKind::NAxes`]), and the generator's errors for the values
    /// (a target faster than `v_max` is [`ErrorKind::VfTooBig`], a value
    /// outside the numeric domain [`ErrorKind::OutOfDomain`]). A state
    /// outside the limits is not an error, and a value of a state or a
    /// target below the domain's smallest magnitude (`1e-100`) is taken as
    /// 0 (a loop's own commands come that close to it). After an error
    /// the planner keeps its last plan.
    ///
    /// ```
    /// use jm_core::plan::{Limits, Online, State};
    /// use jm_core::{ErrorKind, Profile};
    /// let mut o = Online::new(Profile::SvH4, 0.001, &[Limits { v_max: 0.67, a_max: 0.2 }])?;
    /// // Moving at twice the (lowered) limit: braked, never refused.
    /// let s = o.update(&[State { p: 0.0, v: 1.34, a: 0.0 }], &[State::at_rest(5.0)])?[0];
    /// assert!(s.v < 1.34 && s.v > 1.3);
    /// let e = o.update(&[s], &[State { p: 5.0, v: 1.0, a: 0.0 }]).unwrap_err();
    /// assert_eq!(e.kind(), ErrorKind::VfTooBig);
    /// # Ok::<(), jm_core::Error>(())
    /// ```
    pub fn update(&mut self, current: &[State], target: &[State]) -> Result<&[State], Error> {
        let (n, dt) = (self.n, self.dt);
        for len in [current.len(), target.len()] {
            if len != n {
                return Err(Error::of(ErrorKind::NAxes, Field::Axes, len as f64).global());
            }
        }
        let k = if self.planned { self.k + 1 } else { 0 };
        // The state is looked at even where the target is off the plan: a
        // re-plan from the last command carries on its region.
        let target_on = self.target_on(target, k);
        let state_on = self.state_on(current);
        if !(state_on && target_on) {
            self.replan(current, target, k, state_on)?;
        }
        self.k = k;
        let plans = &self.plans[self.live][..n];
        // A smooth profile's re-plan reads the shapes a command computes.
        let smooth = self.profile.smooth();
        let outs = self.out.iter_mut().zip(&mut self.known);
        for ((r, plan), (out, known)) in self.axes.iter_mut().zip(plans).zip(outs) {
            *out = if r.shaped() {
                r.prune(k + 1, dt);
                r.command(k + 1, dt)
            } else {
                plain_command(plan, k + 1 - self.start, dt, smooth.then_some(known))
            };
        }
        Ok(&self.out[..n])
    }

    /// Whether `a` is `b` within the rounding a fed-back command or a
    /// moved-on target may have (relative [`ON_PLAN_TOL`], and an absolute
    /// floor of 1e-12 of a step's motion at the limits). A value that is
    /// not finite is on no plan (the re-plan's checks then say what is
    /// wrong with it).
    #[inline(always)]
    fn near(&self, a: State, b: State, l: &Limits) -> bool {
        let close = |x: f64, y: f64, floor: f64| {
            x.is_finite() && (x - y).abs() <= ON_PLAN_TOL * (x.abs() + y.abs()) + floor
        };
        let (vs, as_) = (l.v_max * self.dt, l.a_max * self.dt);
        close(a.p, b.p, 1e-12 * vs)
            && close(a.v, b.v, 1e-12 * as_)
            && close(a.a, b.a, 1e-12 * l.a_max)
    }

    /// Whether every axis's state is the planner's last command (after a
    /// first plan).
    fn state_on(&self, current: &[State]) -> bool {
        // First the common case of a loop that feeds its commands back:
        // the same numbers, which are on the plan (the planner's commands
        // are finite).
        self.planned
            && (0..self.n).all(|i| {
                let (c, out) = (current[i], self.out[i]);
                c == out || self.near(c, out, &self.limits[i])
            })
    }

    /// Whether every target is the last one moved on to step `k` (after a
    /// first plan).
    fn target_on(&self, target: &[State], k: u64) -> bool {
        if !self.planned {
            return false;
        }
        let since = (k - self.target_step) as f64 * self.dt;
        (0..self.n).all(|i| {
            let (t, held) = (target[i], self.target[i]);
            // A target held still: the same numbers.
            (held.v == 0. && held.a == 0. && t == held)
                || self.near(t, held.moved(since), &self.limits[i])
        })
    }

    /// New reference plans at step `k` from each reference's state to the
    /// target; on an error nothing changes. Where the state is not the
    /// last command (`state_on` false), each reference restarts from the
    /// state given.
    fn replan(
        &mut self,
        current: &[State],
        target: &[State],
        k: u64,
        state_on: bool,
    ) -> Result<(), Error> {
        let (n, dt) = (self.n, self.dt);
        // Where the state is the last command, each axis's plan goes on
        // with the rest of the region of its shape it is in (see below);
        // TylerA and TylerAC have no such regions.
        let carry = state_on && self.profile.smooth();
        let mut heads: [Option<Segment>; MAX_AXES] = [None; MAX_AXES];
        let since = (k - self.start.min(k)) as f64 * dt;
        // The target now, referred to one step on (tf = dt: the memo's
        // tf = 0 would mean "at the end", not "now"); a shaped axis's
        // reference aims at it moved on by the centroid, less a·Var/2.
        for i in 0..n {
            let (r, l) = (&self.axes[i], self.limits[i]);
            let start = if !r.shaped() {
                current[i]
            } else if state_on {
                let s = r.at(k, 0., dt);
                State {
                    p: s.p,
                    v: s.v,
                    a: s.a,
                }
            } else {
                // A shaped axis restarts from steady motion at the state.
                let c = current[i];
                State {
                    p: c.p + c.v * r.lead,
                    v: c.v,
                    a: 0.,
                }
            };
            let c = start.flushed();
            if carry {
                // (A plain axis's last command computed the shapes there.)
                let plan = &self.plans[self.live][i];
                heads[i] = plan.tail_at(self.profile, since, (c.p, c.v, c.a), self.known[i]);
            }
            // The target as given first: its velocity and acceleration
            // are its own faults, not those of the target a step on.
            let goal = target[i];
            let af_ok = if self.profile.accelerated_frame() {
                goal.a.abs() < l.a_max
            } else {
                goal.a.abs() <= l.a_max
            };
            if !(goal.v.abs() <= l.v_max) {
                return Err(Error::of(ErrorKind::VfTooBig, Field::Vf, goal.v).on_axis(i));
            }
            if !af_ok {
                return Err(Error::of(ErrorKind::AfTooBig, Field::Af, goal.a).on_axis(i));
            }
            let a_ok = if goal.a.is_finite() { goal.a } else { 0. };
            let mut g = State { a: a_ok, ..goal }.moved(dt + r.lead);
            g.p -= 0.5 * a_ok * r.var;
            g.a = goal.a;
            let g = g.flushed();
            let m = &mut self.moves[i];
            (m.p0, m.v0, m.a0) = (c.p, c.v, Some(c.a));
            (m.pf, m.vf, m.af) = (g.p, g.v, g.a);
            (m.v_max, m.a_max) = (l.v_max / r.gain, l.a_max / r.gain);
        }
        let spec = Spec {
            entry: Entry::Calc,
            profile: self.profile,
            dt,
            tf: dt,
            rule: SearchRule::Shortest,
            sync: crate::problem::Sync::Time,
            axes: &self.moves[..n],
            axis0_checked: false,
        };
        // Every value passing every check at once (the loop's usual
        // case) spares the checks in the memo's order, which find the
        // first fault otherwise.
        let c = crate::problem::Checks::new(Entry::Calc, self.profile, dt, dt);
        let checked = self.moves[..n]
            .iter()
            .all(|m| crate::problem::inputs_ok_on(c.tyler_c, c.smooth, dt, dt, m));
        let spare = self.live ^ 1;
        let plans = &mut self.plans[spare][..n];
        // An axis goes on with its region, unless the plan after it would
        // turn back by more than the rest of the region adds: then the
        // target has moved too far for that, and the axis re-plans from
        // its state at once. At most once an axis; a plan after the heads
        // that fails is made again without them.
        loop {
            let any = heads[..n].iter().any(Option::is_some);
            let given: &[Option<Segment>] = if any { &heads[..n] } else { &[] };
            let done = spec.plan_plain_into(plans, checked, &mut self.slowest, given);
            if done.is_err() && any {
                heads = [None; MAX_AXES];
                continue;
            }
            done?;
            let mut turned = false;
            for ((head, plan), m) in heads.iter_mut().zip(plans.iter()).zip(&self.moves) {
                if head.is_some() && plan.head_turns_back(self.profile, m, dt) {
                    *head = None;
                    turned = true;
                }
            }
            // Each turn clears a head, so this ends within n + 1 plans.
            if !turned {
                break;
            }
        }
        (self.live, self.start) = (spare, k);
        for ((r, plan), c) in self.axes.iter_mut().zip(&self.plans[spare]).zip(current) {
            if r.shaped() {
                if !state_on {
                    r.restart(*c, k);
                }
                r.push(k, *plan);
            }
        }
        self.target[..n].copy_from_slice(target);
        self.target_step = k;
        self.planned = true;
        self.replans += 1;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Re-planning every cycle from its own commands, toward a target that
    /// moves by a hair each cycle (a saw-tooth of 1e-3 steps, 7 cycles
    /// long), never fails (its commands reach values far below 1e-100,
    /// which the checks refuse unless taken as 0), keeps the limits, for
    /// the smooth profiles changes the acceleration from step to step by
    /// no more than the plan's own jerk allows (each plan starts at the
    /// state, acceleration included, and goes on with the region it is
    /// in), and tracks the target: near the saw-tooth once the step's
    /// move is made. A smooth plan from (p, v, a) that restarted
    /// its region 1 each cycle never left p = 0 here.
    #[test]
    fn replanning_every_cycle_never_fails_or_jumps() {
        let l = Limits {
            v_max: 0.67,
            a_max: 0.2,
        };
        for p in Profile::ALL {
            let mut o = Online::new(p, 1e-3, &[l]).unwrap();
            let mut s = [State::at_rest(0.)];
            for k in 0..20_000 {
                let g = 1. + 1e-3 * (k % 7) as f64;
                let next = o.update(&s, &[State::at_rest(g)]).unwrap()[0];
                assert!(next.v.abs() <= l.v_max * (1. + 1e-12), "{p} {k}");
                assert!(next.a.abs() <= l.a_max * (1. + 1e-12), "{p} {k}");
                if p.smooth() {
                    // The jerk of the plan in force over the step just made.
                    let plan = &o.plans[o.live][0];
                    let t = (o.k + 1 - o.start) as f64 * o.dt;
                    let j = (0..=16)
                        .map(|m| plan.at(t - o.dt + o.dt * f64::from(m) / 16.).j.abs())
                        .fold(0., f64::max);
                    let da = (next.a - s[0].a).abs();
                    assert!(
                        da <= 1.5 * o.dt * j + 1e-12 * l.a_max,
                        "{p} {k}: Δa {da}, jerk {j}"
                    );
                }
                // The 1-unit move takes 6.4 s (TylerB); from 10 s every
                // profile is within 2e-3 of the saw-tooth's range [1,
                // 1.006] (measured: 0.99995 to 1.0074, SvH3 and SvH4
                // chasing its drops).
                if k >= 10_000 {
                    assert!(next.p > 0.998 && next.p < 1.008, "{p} {k}: at {}", next.p);
                }
                s = [next];
            }
            assert_eq!(o.replans(), 20_000, "{p}");
        }
    }
}
