//! The public API: per-axis moves, the generator, and the owned [`Trajectory`].
//!
//! One path for the data: validate everything (SPEC §2/§5, in order) →
//! the fastest time per axis (shared binary search) → solve every axis at the
//! slowest axis's `T` → sample `p(t)` (a profile, or a Posicast convolution)
//! → fit the PVA table → [`Trajectory`].
//!
//! Layer 4 (the public API): uses every layer below it; the C layer and the
//! command line build on it.

use crate::error::{Error, Family};
use crate::output::shaped::{Shaped, ShapedBy};
use crate::posicast::{Posicast, Problem, Shaping};
use crate::problem::{axis_count, entry_family, late_family, steps, validate, validate_axis};
use crate::profile::{Const, Profile};
use crate::search::{self, SearchRule};
use crate::shaper::Shaper;
use crate::solve::{target, Solution};
use crate::table::{fit_into, Columns, Ends, Grid, Pva, TableRef};

pub use crate::header::{AxisHeader, Header};
pub use crate::problem::{
    in_domain, out_of_domain, Move, DOMAIN_MAX, DOMAIN_MIN, MAX_AXES, T_MULTIPLE_EPS,
};

/// How long the motion takes.
///
/// ```
/// assert_ne!(jm::Timing::Fastest, jm::Timing::Fixed(6.4));
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Timing {
    /// The smallest whole multiple of `dt` that every axis can make
    /// (`jmFastest`).
    Fastest,
    /// A given total time, a whole multiple of `dt` (`jmSpecifyTime`).
    Fixed(f64),
}

/// Builds trajectories: a profile, a step `dt`, an optional target time `tf`,
/// and one [`Move`] per axis.
///
/// The error codes are the `jmc…` ones, or the `jmp…` ones as soon as one
/// axis carries Posicast parameters (as `jmPosicastTrajectory` would give).
///
/// ```
/// use jm::{Generator, Move, Profile};
/// let traj = Generator::new(Profile::TylerA, 0.1)
///     .axis(Move::new(0.0, 1.0, 0.67, 0.2))
///     .fastest()?;
/// assert!((traj.duration() - 4.5).abs() < 1e-9);
/// assert_eq!(traj.n_t(), 45);
/// # Ok::<(), jm::Error>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Generator {
    profile: Profile,
    dt: f64,
    tf: f64,
    rule: SearchRule,
    axes: Vec<Move>,
    /// One per axis: its shaper, if [`Generator::shaped`] gave it one.
    shapers: Vec<Option<Shaper>>,
}

/// One axis of a [`Trajectory`]: its header values and PVA table.
///
/// ```
/// # use jm::{Generator, Move, Profile};
/// let t = Generator::new(Profile::TylerA, 0.1).axis(Move::new(0.0, 1.0, 0.67, 0.2)).fastest()?;
/// assert_eq!(t.axes()[0].positions().len(), t.n_t());
/// # Ok::<(), jm::Error>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    /// Header values.
    pub header: AxisHeader,
    cols: Columns,
}

impl Axis {
    /// The `P` column: position at the start of each segment.
    ///
    /// ```
    /// # use jm::{Generator, Move, Profile};
    /// # let t = Generator::new(Profile::TylerA, 0.1).axis(Move::new(0.0, 1.0, 0.67, 0.2)).fastest()?;
    /// assert_eq!(t.axes()[0].positions()[0], 0.0);
    /// # Ok::<(), jm::Error>(())
    /// ```
    #[must_use]
    pub fn positions(&self) -> &[f64] {
        &self.cols.p
    }

    /// The `V` column: velocity at the start of each segment.
    ///
    /// ```
    /// # use jm::{Generator, Move, Profile};
    /// # let t = Generator::new(Profile::TylerA, 0.1).axis(Move::new(0.0, 1.0, 0.67, 0.2)).fastest()?;
    /// assert!(t.axes()[0].velocities().iter().all(|v| v.abs() <= 0.67));
    /// # Ok::<(), jm::Error>(())
    /// ```
    #[must_use]
    pub fn velocities(&self) -> &[f64] {
        &self.cols.v
    }

    /// The `A` column: acceleration of each segment.
    ///
    /// ```
    /// # use jm::{Generator, Move, Profile};
    /// # let t = Generator::new(Profile::TylerA, 0.1).axis(Move::new(0.0, 1.0, 0.67, 0.2)).fastest()?;
    /// assert!(t.axes()[0].accelerations().iter().all(|a| a.abs() <= 0.2 + 1e-12));
    /// # Ok::<(), jm::Error>(())
    /// ```
    #[must_use]
    pub fn accelerations(&self) -> &[f64] {
        &self.cols.a
    }
}

/// A computed trajectory: the PVA table of every axis, evaluable at any time.
///
/// ```
/// use jm::{Generator, Move, Profile};
/// let traj = Generator::new(Profile::TylerB, 0.02)
///     .axis(Move::new(0.0, 1.0, 0.67, 0.2))
///     .axis(Move::new(5.0, 4.0, 0.33, 0.2))
///     .fastest()?;
/// let end = traj.eval(traj.duration() + 1.0)?;
/// assert!((end[0].p - 1.0).abs() < 1e-9 && (end[1].p - 4.0).abs() < 1e-9);
/// # Ok::<(), jm::Error>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Trajectory {
    header: Header,
    axes: Vec<Axis>,
}

/// One row of the table: segment `j` of every axis.
///
/// ```
/// # use jm::{Generator, Move, Profile};
/// let t = Generator::new(Profile::TylerA, 0.1).axis(Move::new(0.0, 1.0, 0.67, 0.2)).fastest()?;
/// let last = t.rows().last().unwrap();
/// assert_eq!(last.j(), 44);
/// assert!((last.t() - 4.4).abs() < 1e-12);
/// assert!(last.pva(0).is_some() && last.pva(1).is_none());
/// # Ok::<(), jm::Error>(())
/// ```
#[derive(Debug, Clone, Copy)]
pub struct Row<'a> {
    traj: &'a Trajectory,
    j: usize,
}

impl Row<'_> {
    /// The segment index.
    ///
    /// ```
    /// # use jm::{Generator, Move, Profile};
    /// # let t = Generator::new(Profile::TylerA, 0.1).axis(Move::new(0.0, 1.0, 0.67, 0.2)).fastest()?;
    /// assert_eq!(t.rows().next().unwrap().j(), 0);
    /// # Ok::<(), jm::Error>(())
    /// ```
    #[must_use]
    pub fn j(&self) -> usize {
        self.j
    }

    /// The segment's start time, `t_first + j*dt`.
    ///
    /// ```
    /// # use jm::{Generator, Move, Profile};
    /// # let t = Generator::new(Profile::TylerA, 0.1).axis(Move::new(0.0, 1.0, 0.67, 0.2)).fastest()?;
    /// assert_eq!(t.rows().nth(3).unwrap().t(), 0.30000000000000004);
    /// # Ok::<(), jm::Error>(())
    /// ```
    #[must_use]
    pub fn t(&self) -> f64 {
        self.traj.header.t_first + self.j as f64 * self.traj.header.dt
    }

    /// The table entry (P, V, A) of `axis`, if the trajectory has that axis.
    ///
    /// ```
    /// # use jm::{Generator, Move, Profile};
    /// # let t = Generator::new(Profile::TylerA, 0.1).axis(Move::new(0.0, 1.0, 0.67, 0.2)).fastest()?;
    /// assert_eq!(t.rows().next().unwrap().pva(0).unwrap().p, 0.0);
    /// # Ok::<(), jm::Error>(())
    /// ```
    #[must_use]
    pub fn pva(&self, axis: usize) -> Option<Pva> {
        self.traj.table(axis)?.entry(self.j)
    }
}

impl Trajectory {
    /// Timing and region header.
    ///
    /// ```
    /// # use jm::{Generator, Move, Profile};
    /// # let t = Generator::new(Profile::TylerA, 0.1).axis(Move::new(0.0, 1.0, 0.67, 0.2)).fastest()?;
    /// assert_eq!(t.header().n_t, 45);
    /// # Ok::<(), jm::Error>(())
    /// ```
    #[must_use]
    pub fn header(&self) -> Header {
        self.header
    }

    /// The axes, in input order.
    ///
    /// ```
    /// # use jm::{Generator, Move, Profile};
    /// # let t = Generator::new(Profile::TylerA, 0.1).axis(Move::new(0.0, 1.0, 0.67, 0.2)).fastest()?;
    /// assert_eq!(t.axes().len(), 1);
    /// # Ok::<(), jm::Error>(())
    /// ```
    #[must_use]
    pub fn axes(&self) -> &[Axis] {
        &self.axes
    }

    /// Number of segments, `n_T`.
    ///
    /// ```
    /// # use jm::{Generator, Move, Profile};
    /// # let t = Generator::new(Profile::TylerA, 0.1).axis(Move::new(0.0, 1.0, 0.67, 0.2)).fastest()?;
    /// assert_eq!(t.n_t(), 45);
    /// # Ok::<(), jm::Error>(())
    /// ```
    #[must_use]
    pub fn n_t(&self) -> usize {
        self.header.n_t
    }

    /// Segment length `dt`.
    ///
    /// ```
    /// # use jm::{Generator, Move, Profile};
    /// # let t = Generator::new(Profile::TylerA, 0.1).axis(Move::new(0.0, 1.0, 0.67, 0.2)).fastest()?;
    /// assert_eq!(t.dt(), 0.1);
    /// # Ok::<(), jm::Error>(())
    /// ```
    #[must_use]
    pub fn dt(&self) -> f64 {
        self.header.dt
    }

    /// Time of the first segment (`t_first`, 0 for generated trajectories).
    ///
    /// ```
    /// # use jm::{Generator, Move, Profile};
    /// # let t = Generator::new(Profile::TylerA, 0.1).axis(Move::new(0.0, 1.0, 0.67, 0.2)).fastest()?;
    /// assert_eq!(t.t_first(), 0.0);
    /// # Ok::<(), jm::Error>(())
    /// ```
    #[must_use]
    pub fn t_first(&self) -> f64 {
        self.header.t_first
    }

    /// Total duration, `n_T * dt`.
    ///
    /// ```
    /// # use jm::{Generator, Move, Profile};
    /// # let t = Generator::new(Profile::TylerA, 0.1).axis(Move::new(0.0, 1.0, 0.67, 0.2)).fastest()?;
    /// assert!((t.duration() - 4.5).abs() < 1e-12);
    /// # Ok::<(), jm::Error>(())
    /// ```
    #[must_use]
    pub fn duration(&self) -> f64 {
        self.header.n_t as f64 * self.header.dt
    }

    /// The evaluation view of one axis's table.
    ///
    /// ```
    /// # use jm::{Generator, Move, Profile};
    /// # let t = Generator::new(Profile::TylerA, 0.1).axis(Move::new(0.0, 1.0, 0.67, 0.2)).fastest()?;
    /// assert_eq!(t.table(0).unwrap().len(), 45);
    /// assert!(t.table(1).is_none());
    /// # Ok::<(), jm::Error>(())
    /// ```
    #[must_use]
    #[inline]
    pub fn table(&self, axis: usize) -> Option<TableRef<'_>> {
        let a = self.axes.get(axis)?;
        let h = &a.header;
        TableRef::new(
            Grid {
                t_first: self.header.t_first,
                dt: self.header.dt,
            },
            Ends::from(h),
            &a.cols.p,
            &a.cols.v,
            &a.cols.a,
        )
    }

    /// Position, velocity and acceleration of `axis` at time `t`, with the
    /// extrapolation of SPEC §4 before the start and after the end.
    ///
    /// A non-finite `t`, or a `t` so far past the end that the
    /// extrapolation leaves the doubles, is [`Error::PEvalError`]; an axis
    /// the trajectory does not have is [`Error::FNAxesError`].
    ///
    /// ```
    /// # use jm::{Generator, Move, Profile};
    /// # let t = Generator::new(Profile::TylerA, 0.1).axis(Move::new(0.0, 1.0, 0.67, 0.2)).fastest()?;
    /// assert_eq!(t.eval_axis(0, -1.0)?.p, 0.0);
    /// assert!(t.eval_axis(0, f64::NAN).is_err());
    /// // TylerC ending on a target that accelerates at 0.05: about 1e10 s
    /// // later it is 0.05 (1e10)²/2 = 2.5e18 away, and 1e300 s after, past
    /// // any double.
    /// let c = Generator::new(Profile::TylerC, 0.1)
    ///     .axis(Move::new(0.0, 1.0, 0.67, 0.2).final_accel(0.05))
    ///     .fastest()?;
    /// assert!((c.eval_axis(0, 1e10)?.p / 2.5e18 - 1.0).abs() < 1e-6);
    /// assert_eq!(c.eval_axis(0, 1e300), Err(jm::Error::PEvalError));
    /// # Ok::<(), jm::Error>(())
    /// ```
    #[inline]
    pub fn eval_axis(&self, axis: usize, t: f64) -> Result<Pva, Error> {
        if !t.is_finite() {
            return Err(Error::PEvalError);
        }
        let e = self.table(axis).ok_or(Error::FNAxesError)?.eval(t);
        if e.is_finite() {
            Ok(e)
        } else {
            Err(Error::PEvalError)
        }
    }

    /// Every axis at time `t` (see [`Trajectory::eval_axis`]).
    ///
    /// ```
    /// # use jm::{Generator, Move, Profile};
    /// # let t = Generator::new(Profile::TylerA, 0.1).axis(Move::new(0.0, 1.0, 0.67, 0.2)).fastest()?;
    /// assert_eq!(t.eval(100.0)?[0].v, 0.0);
    /// # Ok::<(), jm::Error>(())
    /// ```
    pub fn eval(&self, t: f64) -> Result<Vec<Pva>, Error> {
        (0..self.axes.len()).map(|i| self.eval_axis(i, t)).collect()
    }

    /// The table rows, `j = 0 .. n_T`.
    ///
    /// ```
    /// # use jm::{Generator, Move, Profile};
    /// # let t = Generator::new(Profile::TylerA, 0.1).axis(Move::new(0.0, 1.0, 0.67, 0.2)).fastest()?;
    /// assert_eq!(t.rows().count(), 45);
    /// # Ok::<(), jm::Error>(())
    /// ```
    pub fn rows(&self) -> impl ExactSizeIterator<Item = Row<'_>> + '_ {
        (0..self.header.n_t).map(move |j| Row { traj: self, j })
    }

    /// Writes the `jmPrintTrajectory` dump (see [`crate::print`]).
    ///
    /// ```
    /// # use jm::{Generator, Move, Profile};
    /// # let t = Generator::new(Profile::TylerA, 0.1).axis(Move::new(0.0, 1.0, 0.67, 0.2)).fastest()?;
    /// let mut out = Vec::new();
    /// t.print(&mut out, "step", 3).unwrap();
    /// assert!(String::from_utf8(out).unwrap().starts_with("jmPrintTrajectory: step"));
    /// # Ok::<(), jm::Error>(())
    /// ```
    pub fn print<W: std::io::Write>(
        &self,
        w: &mut W,
        label: &str,
        k_rows: i32,
    ) -> std::io::Result<()> {
        let axes: Vec<_> = (0..self.axes.len())
            .filter_map(|i| Some((self.axes[i].header, self.table(i)?)))
            .collect();
        crate::print::write(w, label, &self.header, &axes, k_rows)
    }
}

/// The Posicast problem of axis `m`.
fn problem<'a>(profile: Profile, dt: f64, tf: f64, m: &'a Move, pc: &'a Posicast) -> Problem<'a> {
    Problem {
        profile,
        mv: m,
        pc,
        tf,
        dt,
    }
}

/// The fastest time of one validated axis (SPEC §2's search, through
/// [`search::steps`]).
fn axis_fastest(
    profile: Profile,
    dt: f64,
    tf: f64,
    rule: SearchRule,
    (m, shaper): (&Move, Option<&Shaper>),
) -> Result<f64, Error> {
    if let Some(shaper) = shaper {
        return shaped_fastest(profile, dt, tf, rule, (m, shaper));
    }
    if let Some(pc) = m.cancelled_mode() {
        return posicast_fastest(profile, dt, tf, rule, (m, pc));
    }
    // One function per profile (a const parameter, which the compiler cannot
    // merge back into one call), so that in each the profile is a constant.
    crate::profile::per_profile!(profile, plain_fastest(dt, tf, rule, m))
}

/// [`axis_fastest`] of a shaped axis. (This and [`posicast_fastest`] are not
/// inlined, so that the plain axis's path sets up nothing of theirs.)
#[inline(never)]
fn shaped_fastest(
    profile: Profile,
    dt: f64,
    tf: f64,
    rule: SearchRule,
    (m, shaper): (&Move, &Shaper),
) -> Result<f64, Error> {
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
    search::steps_in(dt, Family::Posicast, rule, None, horizon, |t| {
        shaping.feasible(t)
    })
}

/// [`axis_fastest`] of an axis with Posicast.
#[inline(never)]
fn posicast_fastest(
    profile: Profile,
    dt: f64,
    tf: f64,
    rule: SearchRule,
    (m, pc): (&Move, &Posicast),
) -> Result<f64, Error> {
    let trial = |t| problem(profile, dt, tf, m, pc).feasible(t);
    let scratch = &mut None;
    let known = crate::closed::posicast_feasible(profile, m, pc, tf, dt, scratch);
    let horizon = || {
        within(crate::closed::horizon(
            profile,
            m,
            tf,
            pc.lead(dt) + pc.period,
        ))
    };
    search::steps_in(dt, Family::Posicast, rule, known, horizon, trial)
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
    search::steps_in(dt, Family::Calc, rule, known, superset, trial)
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

/// The memo's trial for one validated axis: Posicast's or the plain one.
#[inline(always)]
fn axis_trial(
    profile: Profile,
    dt: f64,
    tf: f64,
    (m, shaper): (&Move, Option<&Shaper>),
    t_total: f64,
) -> Result<bool, Error> {
    if let Some(shaper) = shaper {
        return Shaping::new(profile, m, shaper, tf, dt).feasible(t_total);
    }
    match m.cancelled_mode() {
        Some(pc) => problem(profile, dt, tf, m, pc).feasible(t_total),
        None => Solution::trial(profile, m, tf, t_total),
    }
}

/// A shaper's impulses in the numeric domain ([`in_domain`]), else
/// [`Error::Failed`] (a period near `DOMAIN_MAX` gives times past it).
fn shaper_in_domain(shaper: Option<&Shaper>) -> Result<(), Error> {
    match shaper {
        Some(s)
            if !s
                .times()
                .iter()
                .chain(s.amplitudes())
                .all(|&x| in_domain(x)) =>
        {
            Err(Error::Failed)
        }
        _ => Ok(()),
    }
}

impl Generator {
    /// A generator with no axes yet, `tf = 0`.
    ///
    /// ```
    /// let g = jm::Generator::new(jm::Profile::SvH3, 0.1);
    /// assert!(g.fastest_time().is_err()); // no axes: jmcNAxesError
    /// ```
    #[must_use]
    pub fn new(profile: Profile, dt: f64) -> Generator {
        Generator {
            profile,
            dt,
            tf: 0.,
            rule: SearchRule::Memo,
            axes: Vec::new(),
            shapers: Vec::new(),
        }
    }

    /// Sets `tf`, the time at which the targets are at `(pf, vf, af)`:
    /// non-zero makes them moving targets to osculate with (memo §2.1).
    ///
    /// ```
    /// let g = jm::Generator::new(jm::Profile::TylerB, 0.02).target_time(9.9);
    /// # let _ = g;
    /// ```
    #[must_use]
    pub fn target_time(self, tf: f64) -> Generator {
        Generator { tf, ..self }
    }

    /// Adds an axis.
    ///
    /// ```
    /// let g = jm::Generator::new(jm::Profile::TylerA, 0.1).axis(jm::Move::new(0.0, 1.0, 1.0, 1.0));
    /// assert!(g.fastest_time().is_ok());
    /// ```
    #[must_use]
    pub fn axis(mut self, m: Move) -> Generator {
        self.axes.push(m);
        self.shapers.push(None);
        self
    }

    /// Shapes the last axis added with `shaper` (issue 15): its command is
    /// the convolution of a three-region move with the shaper's impulses,
    /// timed about their centroid, so that it starts at `p0` and ends on
    /// the target, within `v_max` and `a_max`, at the fastest whole multiple
    /// of `dt` (or the given time). It replaces the axis's Posicast mode, if
    /// it had one; the error codes are Posicast's (`jmp…`). With no axis yet
    /// it does nothing.
    ///
    /// ```
    /// use jm::shaper::{Design, Mode, Shaper};
    /// use jm::{Generator, Move, Profile};
    /// let mode = Mode { period: 1.0, zeta: 0.0 };
    /// let zvd = Shaper::design(Design::Zvd, mode)?;
    /// let t = Generator::new(Profile::TylerA, 0.01)
    ///     .axis(Move::new(0.0, 1.0, 0.67, 0.2))
    ///     .shaped(zvd)
    ///     .fastest()?;
    /// assert!((t.eval_axis(0, 0.0)?.p).abs() < 1e-12);
    /// assert!((t.eval_axis(0, t.duration())?.p - 1.0).abs() < 1e-12);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    #[must_use]
    pub fn shaped(mut self, shaper: Shaper) -> Generator {
        if let (Some(m), Some(s)) = (self.axes.last_mut(), self.shapers.last_mut()) {
            m.posicast = None;
            *s = Some(shaper);
        }
        self
    }

    /// Adds several axes.
    ///
    /// ```
    /// let m = jm::Move::new(0.0, 1.0, 1.0, 1.0);
    /// let g = jm::Generator::new(jm::Profile::TylerA, 0.1).axes([m, m]);
    /// assert_eq!(g.fastest()?.axes().len(), 2);
    /// # Ok::<(), jm::Error>(())
    /// ```
    #[must_use]
    pub fn axes(mut self, ms: impl IntoIterator<Item = Move>) -> Generator {
        self.axes.extend(ms);
        self.shapers.resize(self.axes.len(), None);
        self
    }

    /// The first input outside the numeric domain ([`DOMAIN_MAX`]), by
    /// name: why a request was refused with [`Error::Failed`] when it was.
    ///
    /// ```
    /// let g = jm::Generator::new(jm::Profile::TylerA, 0.1).axis(jm::Move::new(0.0, 1e300, 0.67, 0.2));
    /// assert_eq!(g.fastest().unwrap_err(), jm::Error::Failed);
    /// assert_eq!(g.out_of_domain(), Some("axis 0 pf".to_string()));
    /// ```
    #[must_use]
    pub fn out_of_domain(&self) -> Option<String> {
        out_of_domain(self.dt, self.tf, &self.axes)
    }

    /// The inputs over borrowed axes, shared with the C ABI.
    fn spec(&self) -> Spec<'_> {
        Spec {
            profile: self.profile,
            dt: self.dt,
            tf: self.tf,
            rule: self.rule,
            axes: &self.axes,
            axis0_checked: false,
            shapers: &self.shapers,
        }
    }

    /// Chooses the answer where feasibility is not monotone in `T` (see
    /// [`SearchRule`]); the default is the memo's.
    ///
    /// ```
    /// use jm::{search::SearchRule, Generator, Move, Profile};
    /// let g = Generator::new(Profile::TylerA, 0.1)
    ///     .axis(Move::new(0.0, 0.3, 0.67, 0.2).velocities(0.6, 0.6))
    ///     .search_rule(SearchRule::Shortest);
    /// assert!((g.fastest_time()? - 0.5).abs() < 1e-9); // the memo's search: 11.5
    /// # Ok::<(), jm::Error>(())
    /// ```
    #[must_use]
    pub fn search_rule(self, rule: SearchRule) -> Generator {
        Generator { rule, ..self }
    }

    /// The memo's trial (`jmTrial`): can every axis make its move in
    /// `t_total`? Validates first; builds nothing.
    ///
    /// ```
    /// let g = jm::Generator::new(jm::Profile::TylerA, 0.1).axis(jm::Move::new(0.0, 1.0, 0.67, 0.2));
    /// assert_eq!(g.trial(4.5), Ok(true));
    /// assert_eq!(g.trial(4.4), Ok(false));
    /// ```
    pub fn trial(&self, t_total: f64) -> Result<bool, Error> {
        self.spec().trial(t_total)
    }

    /// The fastest feasible total time, a whole multiple of `dt`
    /// (`jmFastestTime`). Builds no table.
    ///
    /// ```
    /// let g = jm::Generator::new(jm::Profile::TylerA, 0.1).axis(jm::Move::new(0.0, 1.0, 0.67, 0.2));
    /// assert!((g.fastest_time()? - 4.5).abs() < 1e-9);
    /// # Ok::<(), jm::Error>(())
    /// ```
    pub fn fastest_time(&self) -> Result<f64, Error> {
        self.spec().fastest_time()
    }

    /// The fastest trajectory (`jmFastest`); the slowest axis is flagged.
    ///
    /// ```
    /// let t = jm::Generator::new(jm::Profile::TylerB, 0.1)
    ///     .axis(jm::Move::new(0.0, 1.0, 0.67, 0.2))
    ///     .axis(jm::Move::new(0.0, 0.5, 0.67, 0.2))
    ///     .fastest()?;
    /// assert!(t.axes()[0].header.slowest && !t.axes()[1].header.slowest);
    /// # Ok::<(), jm::Error>(())
    /// ```
    pub fn fastest(&self) -> Result<Trajectory, Error> {
        self.generate(Timing::Fastest)
    }

    /// The trajectory with total time `t_total` (`jmSpecifyTime`): a positive
    /// whole multiple of `dt`, else `…BadTError`; shorter than the fastest
    /// time is [`Error::Failed`].
    ///
    /// ```
    /// use jm::{Error, Generator, Move, Profile};
    /// let g = Generator::new(Profile::TylerA, 0.1).axis(Move::new(0.0, 1.0, 0.67, 0.2));
    /// assert_eq!(g.with_duration(5.0)?.n_t(), 50);
    /// assert_eq!(g.with_duration(4.4).unwrap_err(), Error::Failed);
    /// assert_eq!(g.with_duration(4.55).unwrap_err(), Error::CBadTError);
    /// # Ok::<(), jm::Error>(())
    /// ```
    pub fn with_duration(&self, t_total: f64) -> Result<Trajectory, Error> {
        self.generate(Timing::Fixed(t_total))
    }

    /// The unshaped move of axis `axis` in a trajectory of total time
    /// `t_total`: the inner three-region move its shaper (or Posicast mode)
    /// is convolved with, made alone, without the shaper, over the inner
    /// move's duration (in steps of `dt`, or where the shaper does not last
    /// a whole number of them, of the largest step below `dt` that divides
    /// that duration). An axis
    /// without a shaper is its own unshaped move (the same move, `tf` and
    /// `t_total`). This is what a shaper's residual vibration is relative
    /// to ([`crate::sim::Residuals::versus`]). An axis it does not have is
    /// [`Error::CNAxesError`]; a `t_total` too short for the shaper is
    /// [`Error::Failed`].
    ///
    /// ```
    /// use jm::shaper::{Design, Mode, Shaper};
    /// use jm::{Generator, Move, Profile};
    /// let zvd = Shaper::design(Design::Zvd, Mode { period: 1.0, zeta: 0.0 })?;
    /// let g = Generator::new(Profile::TylerA, 0.01).axis(Move::new(0.0, 1.0, 0.67, 0.2));
    /// let shaped = g.clone().shaped(zvd);
    /// let t = shaped.fastest()?;
    /// // ZVD lasts 1 s: the unshaped move is the plain fastest one, 1 s shorter.
    /// let (inner, plain) = (shaped.unshaped(0, t.duration())?, g.fastest()?);
    /// assert_eq!(inner.axes()[0].positions(), plain.axes()[0].positions());
    /// assert!((t.duration() - 1.0 - g.fastest()?.duration()).abs() < 1e-9);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn unshaped(&self, axis: usize, t_total: f64) -> Result<Trajectory, Error> {
        let m = self.axes.get(axis).ok_or(Error::CNAxesError)?;
        let shaper = self.shapers.get(axis).and_then(Option::as_ref);
        let (q, tq, tf) = match (shaper, m.cancelled_mode()) {
            (Some(s), _) => {
                let (q, tq) = Shaping::new(self.profile, m, s, self.tf, self.dt)
                    .inner_move(t_total)
                    .ok_or(Error::Failed)?;
                (q, tq, 0.)
            }
            (None, Some(pc)) => {
                let (q, tq, _) =
                    problem(self.profile, self.dt, self.tf, m, pc).inner_move(t_total)?;
                (q, tq, 0.)
            }
            (None, None) => (*m, t_total, self.tf),
        };
        // Over exactly `tq`, in the fewest steps no longer than `dt` (a
        // hair over a whole number, from rounding, is not one step more).
        let steps = (tq / self.dt - 1e-9).ceil().max(1.);
        let dt = if steps * self.dt == tq {
            self.dt
        } else {
            tq / steps
        };
        Generator::new(self.profile, dt)
            .target_time(tf)
            .search_rule(self.rule)
            .axis(q)
            .with_duration(steps * dt)
    }

    /// Either of [`Generator::fastest`] and [`Generator::with_duration`].
    ///
    /// ```
    /// let g = jm::Generator::new(jm::Profile::TylerA, 0.1).axis(jm::Move::new(0.0, 1.0, 0.67, 0.2));
    /// assert_eq!(g.generate(jm::Timing::Fastest)?, g.fastest()?);
    /// # Ok::<(), jm::Error>(())
    /// ```
    pub fn generate(&self, timing: Timing) -> Result<Trajectory, Error> {
        let mut sink = VecSink(Vec::new());
        let built = self.spec().generate_into(timing, &mut sink)?;
        let axes = built
            .axes
            .iter()
            .zip(sink.0)
            .map(|(&header, cols)| Axis { header, cols })
            .collect();
        Ok(Trajectory {
            header: built.header,
            axes,
        })
    }
}

/// Where a trajectory's columns go: owned `Vec`s for the Rust API,
/// `malloc`'d columns for the C ABI (so C gets one copy, built in place).
pub(crate) trait Sink {
    /// Three zeroed columns of `n` doubles for the next axis; allocation
    /// failure is the family's P/V/A allocation code.
    fn columns(&mut self, n: usize, family: Family) -> Result<[&mut [f64]; 3], Error>;
}

struct VecSink(Vec<Columns>);

impl Sink for VecSink {
    fn columns(&mut self, n: usize, family: Family) -> Result<[&mut [f64]; 3], Error> {
        self.0.try_reserve(1).map_err(|_| family.p_aloc())?;
        self.0.push(Columns {
            p: crate::table::column(n, family.p_aloc())?,
            v: crate::table::column(n, family.v_aloc())?,
            a: crate::table::column(n, family.a_aloc())?,
        });
        let c = self.0.last_mut().expect("just pushed");
        Ok([&mut c.p, &mut c.v, &mut c.a])
    }
}

/// A generator's inputs over borrowed axes: what the Rust API and the C ABI
/// share (the C layer reads the moves into a stack array, so the search
/// allocates nothing).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Spec<'a> {
    pub profile: Profile,
    pub dt: f64,
    pub tf: f64,
    pub rule: SearchRule,
    pub axes: &'a [Move],
    /// Axis 0 has been checked already ([`validate_axis`]; the C layer
    /// checks it in the memo's order before the mode): not again.
    pub axis0_checked: bool,
    /// The shaper of each axis that has one ([`Generator::shaped`]; the C
    /// ABI passes none).
    pub shapers: &'a [Option<Shaper>],
}

/// The header values of a built trajectory; its columns are in the sink.
#[derive(Debug, Clone)]
pub(crate) struct Built {
    /// Read by the C layer (jmFastest returns it).
    #[cfg_attr(not(feature = "capi"), allow(dead_code))]
    pub t_total: f64,
    pub header: Header,
    pub axes: AxisHeaders,
}

/// The axis headers of a built trajectory, at most [`MAX_AXES`] of them, in
/// place: so the C table modes allocate nothing but their table.
#[derive(Debug, Clone)]
pub(crate) struct AxisHeaders {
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
        }; MAX_AXES],
        len: 0,
    };

    /// Appends `a`; the callers have checked the axis count
    /// ([`axis_count`]), so there is always room.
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
        self.shapers.get(i).and_then(Option::as_ref)
    }

    /// The entry point whose codes the input checks give: `jmp…` once any
    /// axis carries Posicast parameters (the C `jmPosicastTrajectory` gives
    /// every axis some).
    fn entry(&self) -> Family {
        if self.shapers.iter().any(Option::is_some) {
            Family::Posicast
        } else {
            entry_family(self.axes)
        }
    }

    /// The codes of axis `i`'s later faults: Posicast's for a shaped axis.
    fn late(&self, i: usize) -> Family {
        if self.shaper(i).is_some() {
            Family::Posicast
        } else {
            late_family(&self.axes[i])
        }
    }

    /// `jmTrial` over every axis: validates, then the memo's trial per axis.
    fn trial(&self, t_total: f64) -> Result<bool, Error> {
        validate(self.entry(), self.profile, self.dt, self.tf, self.axes)?;
        for (i, m) in self.axes.iter().enumerate() {
            let shaper = self.shaper(i);
            shaper_in_domain(shaper)?;
            if !axis_trial(self.profile, self.dt, self.tf, (m, shaper), t_total)? {
                return Ok(false);
            }
        }
        Ok(true)
    }

    /// `jmFastestTime`: checks and searches axis by axis; allocates nothing.
    pub(crate) fn fastest_time(&self) -> Result<f64, Error> {
        if let [_] = self.axes {
            // The usual call: its one axis (a valid count), without the
            // slowest-axis loop.
            return self.axis_time(0, || self.entry());
        }
        let entry = self.entry();
        axis_count(entry, self.axes)?;
        Ok(self.fastest_of(entry)?.0)
    }

    /// Axis `i`'s fastest time, after its checks (axis 0's only if the
    /// caller has not made them), which give the codes of `entry`'s family
    /// (found only if they run).
    #[inline(always)]
    fn axis_time(&self, i: usize, entry: impl FnOnce() -> Family) -> Result<f64, Error> {
        let (m, shaper) = (&self.axes[i], self.shaper(i));
        if i > 0 || !self.axis0_checked {
            validate_axis(entry(), self.profile, self.dt, self.tf, m)?;
        }
        shaper_in_domain(shaper)?;
        axis_fastest(self.profile, self.dt, self.tf, self.rule, (m, shaper))
    }

    /// The fastest time of the axes and the first slowest axis (SPEC §3),
    /// from the borrowed slice: no allocation, so the C ABI's
    /// `jmFastestTime` uses it directly. Each axis is checked just before it
    /// is searched, as the memo's multi-axis loop calls `jmCalcTrajectory`
    /// per axis: a later axis's bad input is found only after the earlier
    /// axes' searches succeed.
    fn fastest_of(&self, entry: Family) -> Result<(f64, usize), Error> {
        let mut best = (0., 0);
        for i in 0..self.axes.len() {
            let t = self.axis_time(i, || entry)?;
            if t > best.0 {
                best = (t, i);
            }
        }
        Ok(best)
    }

    /// `jmFastest` or `jmSpecifyTime`, with the columns written into `sink`.
    /// In the memo's order: for a given time axis 0 is checked, then the
    /// time (E9), then each axis is solved, a later one checked only after
    /// the earlier ones are solved.
    pub(crate) fn generate_into(
        &self,
        timing: Timing,
        sink: &mut impl Sink,
    ) -> Result<Built, Error> {
        let entry = self.entry();
        axis_count(entry, self.axes)?;
        let (t_total, slowest) = match timing {
            Timing::Fastest => {
                let (t, i) = self.fastest_of(entry)?;
                (t, Some(i))
            }
            Timing::Fixed(t) => {
                if !self.axis0_checked {
                    validate_axis(entry, self.profile, self.dt, self.tf, &self.axes[0])?;
                }
                (t, None)
            }
        };
        let n = steps(self.late(0), t_total, self.dt)?;
        self.build(t_total, n, slowest, sink)
    }

    /// Solves and tabulates every axis at `t_total` (SPEC §3); the header comes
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
        };
        let mut axes = AxisHeaders::EMPTY;
        for (i, m) in self.axes.iter().enumerate() {
            // A searched time has checked every axis; a given one only axis 0.
            if slowest.is_none() && i > 0 {
                validate_axis(self.entry(), self.profile, dt, self.tf, m)?;
            }
            let family = self.late(i);
            shaper_in_domain(self.shaper(i))?;
            let (sol, (pf, vf)) = match (self.shaper(i), m.cancelled_mode()) {
                (Some(shaper), _) => {
                    let shaping = Shaping::new(self.profile, m, shaper, self.tf, dt);
                    let shaped = ShapedBy::new(&shaping, t_total)?;
                    let [p, v, a] = sink.columns(n, family)?;
                    fit_into(0., dt, &shaped, p, v, a);
                    (shaped.inner, target(m.pf, m.vf, m.af, self.tf, t_total))
                }
                (None, Some(pc)) => {
                    let shaped = Shaped::new(&problem(self.profile, dt, self.tf, m, pc), t_total)?;
                    let [p, v, a] = sink.columns(n, family)?;
                    fit_into(0., dt, &shaped.sampler(), p, v, a);
                    (shaped.inner, target(m.pf, m.vf, m.af, self.tf, t_total))
                }
                (None, None) => {
                    let s = Solution::solve(self.profile, m, self.tf, t_total)?;
                    let [p, v, a] = sink.columns(n, family)?;
                    fit_into(0., dt, &s, p, v, a);
                    (s, (s.pfp, s.vfp))
                }
            };
            if i == lead {
                header.t1 = sol.t1;
                header.t2 = sol.t2;
                header.t3 = sol.t3;
            }
            axes.push(AxisHeader {
                slowest: slowest == Some(i),
                v0: m.v0,
                pf,
                vf,
                af: sol.af,
                x: sol.x,
                y: sol.y,
                a1: sol.a1,
                v2: sol.v2,
                a3: sol.a3,
            });
        }
        Ok(Built {
            t_total,
            header,
            axes,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn trajectory_is_send_and_sync() {
        fn check<T: Send + Sync>() {}
        check::<Trajectory>();
        check::<Generator>();
    }

    #[test]
    fn steps_checks_whole_multiples() {
        assert_eq!(steps(Family::Calc, 6.4, 0.1), Ok(64));
        assert_eq!(steps(Family::Calc, 6.45, 0.1), Err(Error::CBadTError));
        assert_eq!(steps(Family::Posicast, 0., 0.1), Err(Error::PBadTError));
        assert_eq!(steps(Family::Calc, -1., 0.1), Err(Error::CBadTError));
        assert_eq!(steps(Family::Calc, f64::NAN, 0.1), Err(Error::CBadTError));
        assert_eq!(
            steps(Family::Calc, f64::INFINITY, 0.1),
            Err(Error::CBadTError)
        );
        assert_eq!(steps(Family::Calc, 1e10, 1e-3), Err(Error::CPAlocError));
    }

    /// Issue 10: `k*dt` is a whole multiple for every `k` the C struct can
    /// hold, at dt values that are not exact in binary; half-way is not.
    #[test]
    fn large_whole_multiples_are_accepted() {
        let mut r = crate::TestRng::new(14);
        for _ in 0..20_000 {
            let dt = [1e-3, 0.01, 0.02, 0.1, 1. / 3., 7e-5][(r.range(0., 6.)) as usize % 6];
            let k = r.range(1e3, f64::from(i32::MAX)).floor();
            assert_eq!(steps(Family::Calc, k * dt, dt), Ok(k as usize), "{k} {dt}");
            assert_eq!(
                steps(Family::Calc, (k + 0.5) * dt, dt),
                Err(Error::CBadTError)
            );
            assert_eq!(
                steps(Family::Calc, (k + 1e-4) * dt, dt),
                Err(Error::CBadTError)
            );
        }
    }
}
