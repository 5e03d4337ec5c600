//! The public API: per-axis moves, the generator, and the owned [`Trajectory`].
//!
//! One path for the data ([`crate::pipeline`]): validate everything in the
//! memo's order (Steps 1–4 of each axis, then the time) → the fastest time
//! per axis (shared search) → solve every axis at the slowest axis's `T` →
//! sample `p(t)` (a profile, or a Posicast or shaper convolution) → fit the
//! PVA table → [`Trajectory`].
//!
//! Layer 4 (the public API): uses every layer below it; the C layer and the
//! command line build on it.

use crate::error::{Entry, Error, ErrorKind, Field};
pub use crate::pipeline::Timing;
use crate::pipeline::{problem, Spec, VecSink};
use crate::posicast::Shaping;
use crate::print::Rows;
use crate::problem::{Cancel, Sync};
use crate::profile::Profile;
use crate::search::SearchRule;
use crate::table::{Columns, Ends, Grid, Pva, TableRef};

pub use crate::header::{AxisHeader, Header};
pub use crate::problem::{
    in_domain, out_of_domain, Move, DOMAIN_MAX, DOMAIN_MIN, MAX_AXES, T_MULTIPLE_EPS,
};

/// Builds trajectories: a profile, a step `dt`, an optional target time `tf`,
/// and one [`Move`] per axis.
///
/// Its errors say which input of which axis is wrong ([`Error`]); the
/// legacy code a C caller would get for one is [`Error::code`] of the
/// generator's [`Generator::entry`].
///
/// ```
/// use jm_core::{Generator, Move, Profile};
/// let traj = Generator::new(Profile::TylerA, 0.1)
///     .axis(Move::new(0.0, 1.0, 0.67, 0.2))
///     .fastest()?;
/// assert!((traj.duration() - 4.5).abs() < 1e-9);
/// assert_eq!(traj.n_t(), 45);
/// # Ok::<(), jm_core::Error>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Generator {
    profile: Profile,
    dt: f64,
    tf: f64,
    rule: SearchRule,
    sync: Sync,
    axes: Vec<Move>,
    /// The entry point of the request ([`Generator::entry`]), kept as axes
    /// are added (it only moves from `Calc` to `Posicast` to `Shaped`), so
    /// that a request does not look for it.
    entry: Entry,
}

/// One axis of a [`Trajectory`]: its header values and PVA table.
///
/// ```
/// # use jm_core::{Generator, Move, Profile};
/// let t = Generator::new(Profile::TylerA, 0.1).axis(Move::new(0.0, 1.0, 0.67, 0.2)).fastest()?;
/// assert_eq!(t.axes()[0].positions().len(), t.n_t());
/// # Ok::<(), jm_core::Error>(())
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
    /// # use jm_core::{Generator, Move, Profile};
    /// # let t = Generator::new(Profile::TylerA, 0.1).axis(Move::new(0.0, 1.0, 0.67, 0.2)).fastest()?;
    /// assert_eq!(t.axes()[0].positions()[0], 0.0);
    /// # Ok::<(), jm_core::Error>(())
    /// ```
    #[must_use]
    pub fn positions(&self) -> &[f64] {
        &self.cols.p
    }

    /// The `V` column: velocity at the start of each segment.
    ///
    /// ```
    /// # use jm_core::{Generator, Move, Profile};
    /// # let t = Generator::new(Profile::TylerA, 0.1).axis(Move::new(0.0, 1.0, 0.67, 0.2)).fastest()?;
    /// assert!(t.axes()[0].velocities().iter().all(|v| v.abs() <= 0.67));
    /// # Ok::<(), jm_core::Error>(())
    /// ```
    #[must_use]
    pub fn velocities(&self) -> &[f64] {
        &self.cols.v
    }

    /// The `A` column: acceleration of each segment.
    ///
    /// ```
    /// # use jm_core::{Generator, Move, Profile};
    /// # let t = Generator::new(Profile::TylerA, 0.1).axis(Move::new(0.0, 1.0, 0.67, 0.2)).fastest()?;
    /// assert!(t.axes()[0].accelerations().iter().all(|a| a.abs() <= 0.2 + 1e-12));
    /// # Ok::<(), jm_core::Error>(())
    /// ```
    #[must_use]
    pub fn accelerations(&self) -> &[f64] {
        &self.cols.a
    }
}

/// A computed trajectory: the PVA table of every axis, evaluable at any time.
///
/// ```
/// use jm_core::{Generator, Move, Profile};
/// let traj = Generator::new(Profile::TylerB, 0.02)
///     .axis(Move::new(0.0, 1.0, 0.67, 0.2))
///     .axis(Move::new(5.0, 4.0, 0.33, 0.2))
///     .fastest()?;
/// let end = traj.eval(traj.duration() + 1.0)?;
/// assert!((end[0].p - 1.0).abs() < 1e-9 && (end[1].p - 4.0).abs() < 1e-9);
/// # Ok::<(), jm_core::Error>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Trajectory {
    header: Header,
    axes: Vec<Axis>,
}

/// One row of the table: segment `j` of every axis.
///
/// ```
/// # use jm_core::{Generator, Move, Profile};
/// let t = Generator::new(Profile::TylerA, 0.1).axis(Move::new(0.0, 1.0, 0.67, 0.2)).fastest()?;
/// let last = t.rows().last().unwrap();
/// assert_eq!(last.j(), 44);
/// assert!((last.t() - 4.4).abs() < 1e-12);
/// assert!(last.pva(0).is_some() && last.pva(1).is_none());
/// # Ok::<(), jm_core::Error>(())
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
    /// # use jm_core::{Generator, Move, Profile};
    /// # let t = Generator::new(Profile::TylerA, 0.1).axis(Move::new(0.0, 1.0, 0.67, 0.2)).fastest()?;
    /// assert_eq!(t.rows().next().unwrap().j(), 0);
    /// # Ok::<(), jm_core::Error>(())
    /// ```
    #[must_use]
    pub fn j(&self) -> usize {
        self.j
    }

    /// The segment's start time, `t_first + j*dt`.
    ///
    /// ```
    /// # use jm_core::{Generator, Move, Profile};
    /// # let t = Generator::new(Profile::TylerA, 0.1).axis(Move::new(0.0, 1.0, 0.67, 0.2)).fastest()?;
    /// assert_eq!(t.rows().nth(3).unwrap().t(), 0.30000000000000004);
    /// # Ok::<(), jm_core::Error>(())
    /// ```
    #[must_use]
    pub fn t(&self) -> f64 {
        self.traj.header.t_first + self.j as f64 * self.traj.header.dt
    }

    /// The table entry (P, V, A) of `axis`, if the trajectory has that axis.
    ///
    /// ```
    /// # use jm_core::{Generator, Move, Profile};
    /// # let t = Generator::new(Profile::TylerA, 0.1).axis(Move::new(0.0, 1.0, 0.67, 0.2)).fastest()?;
    /// assert_eq!(t.rows().next().unwrap().pva(0).unwrap().p, 0.0);
    /// # Ok::<(), jm_core::Error>(())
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
    /// # use jm_core::{Generator, Move, Profile};
    /// # let t = Generator::new(Profile::TylerA, 0.1).axis(Move::new(0.0, 1.0, 0.67, 0.2)).fastest()?;
    /// assert_eq!(t.header().n_t, 45);
    /// # Ok::<(), jm_core::Error>(())
    /// ```
    #[must_use]
    pub fn header(&self) -> Header {
        self.header
    }

    /// The axes, in input order.
    ///
    /// ```
    /// # use jm_core::{Generator, Move, Profile};
    /// # let t = Generator::new(Profile::TylerA, 0.1).axis(Move::new(0.0, 1.0, 0.67, 0.2)).fastest()?;
    /// assert_eq!(t.axes().len(), 1);
    /// # Ok::<(), jm_core::Error>(())
    /// ```
    #[must_use]
    pub fn axes(&self) -> &[Axis] {
        &self.axes
    }

    /// Number of segments, `n_T`.
    ///
    /// ```
    /// # use jm_core::{Generator, Move, Profile};
    /// # let t = Generator::new(Profile::TylerA, 0.1).axis(Move::new(0.0, 1.0, 0.67, 0.2)).fastest()?;
    /// assert_eq!(t.n_t(), 45);
    /// # Ok::<(), jm_core::Error>(())
    /// ```
    #[must_use]
    pub fn n_t(&self) -> usize {
        self.header.n_t
    }

    /// Segment length `dt`.
    ///
    /// ```
    /// # use jm_core::{Generator, Move, Profile};
    /// # let t = Generator::new(Profile::TylerA, 0.1).axis(Move::new(0.0, 1.0, 0.67, 0.2)).fastest()?;
    /// assert_eq!(t.dt(), 0.1);
    /// # Ok::<(), jm_core::Error>(())
    /// ```
    #[must_use]
    pub fn dt(&self) -> f64 {
        self.header.dt
    }

    /// Time of the first segment (`t_first`, 0 for generated trajectories).
    ///
    /// ```
    /// # use jm_core::{Generator, Move, Profile};
    /// # let t = Generator::new(Profile::TylerA, 0.1).axis(Move::new(0.0, 1.0, 0.67, 0.2)).fastest()?;
    /// assert_eq!(t.t_first(), 0.0);
    /// # Ok::<(), jm_core::Error>(())
    /// ```
    #[must_use]
    pub fn t_first(&self) -> f64 {
        self.header.t_first
    }

    /// Total duration, `n_T * dt`.
    ///
    /// ```
    /// # use jm_core::{Generator, Move, Profile};
    /// # let t = Generator::new(Profile::TylerA, 0.1).axis(Move::new(0.0, 1.0, 0.67, 0.2)).fastest()?;
    /// assert!((t.duration() - 4.5).abs() < 1e-12);
    /// # Ok::<(), jm_core::Error>(())
    /// ```
    #[must_use]
    pub fn duration(&self) -> f64 {
        self.header.n_t as f64 * self.header.dt
    }

    /// The evaluation view of one axis's table.
    ///
    /// ```
    /// # use jm_core::{Generator, Move, Profile};
    /// # let t = Generator::new(Profile::TylerA, 0.1).axis(Move::new(0.0, 1.0, 0.67, 0.2)).fastest()?;
    /// assert_eq!(t.table(0).unwrap().len(), 45);
    /// assert!(t.table(1).is_none());
    /// # Ok::<(), jm_core::Error>(())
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
    /// extrapolation before the start and after the end that the memo's
    /// `jmEvalTrajectory` gives.
    ///
    /// A non-finite `t` is [`ErrorKind::BadEvalTime`], a `t` so far past the
    /// end that the extrapolation leaves the doubles
    /// [`ErrorKind::EvalOverflow`] (both `jmpEvalError` in C), and an axis
    /// the trajectory does not have [`ErrorKind::NoSuchAxis`]
    /// (`jmfNAxesError`).
    ///
    /// ```
    /// # use jm_core::{Generator, Move, Profile};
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
    /// let far = c.eval_axis(0, 1e300).unwrap_err();
    /// assert_eq!((far.kind(), far.axis()), (jm_core::ErrorKind::EvalOverflow, Some(0)));
    /// assert_eq!(far.code(jm_core::Entry::Eval), jm_core::Code::PEvalError);
    /// # Ok::<(), jm_core::Error>(())
    /// ```
    #[inline]
    pub fn eval_axis(&self, axis: usize, t: f64) -> Result<Pva, Error> {
        let t = crate::table::eval_time(t)?;
        self.table(axis)
            .ok_or_else(|| no_such_axis(axis))?
            .try_eval(t)
            .map_err(|e| e.on_axis(axis))
    }

    /// Every axis at time `t` (see [`Trajectory::eval_axis`]).
    ///
    /// ```
    /// # use jm_core::{Generator, Move, Profile};
    /// # let t = Generator::new(Profile::TylerA, 0.1).axis(Move::new(0.0, 1.0, 0.67, 0.2)).fastest()?;
    /// assert_eq!(t.eval(100.0)?[0].v, 0.0);
    /// # Ok::<(), jm_core::Error>(())
    /// ```
    pub fn eval(&self, t: f64) -> Result<Vec<Pva>, Error> {
        (0..self.axes.len()).map(|i| self.eval_axis(i, t)).collect()
    }

    /// The table rows, `j = 0 .. n_T`.
    ///
    /// ```
    /// # use jm_core::{Generator, Move, Profile};
    /// # let t = Generator::new(Profile::TylerA, 0.1).axis(Move::new(0.0, 1.0, 0.67, 0.2)).fastest()?;
    /// assert_eq!(t.rows().count(), 45);
    /// # Ok::<(), jm_core::Error>(())
    /// ```
    pub fn rows(&self) -> impl ExactSizeIterator<Item = Row<'_>> + '_ {
        (0..self.header.n_t).map(move |j| Row { traj: self, j })
    }

    /// Writes the `jmPrintTrajectory` dump (see [`crate::print`]), of the
    /// rows `rows` selects.
    ///
    /// ```
    /// # use jm_core::{Generator, Move, Profile};
    /// use jm_core::print::Rows;
    /// # let t = Generator::new(Profile::TylerA, 0.1).axis(Move::new(0.0, 1.0, 0.67, 0.2)).fastest()?;
    /// let mut out = Vec::new();
    /// t.print(&mut out, "step", Rows::FirstAndLast(3)).unwrap();
    /// assert!(String::from_utf8(out).unwrap().starts_with("jmPrintTrajectory: step"));
    /// # Ok::<(), jm_core::Error>(())
    /// ```
    pub fn print<W: std::io::Write>(
        &self,
        w: &mut W,
        label: &str,
        rows: Rows,
    ) -> std::io::Result<()> {
        let axes: Vec<_> = (0..self.axes.len())
            .filter_map(|i| Some((self.axes[i].header, self.table(i)?)))
            .collect();
        crate::print::write(w, label, &self.header, &axes, rows)
    }
}

impl Generator {
    /// A generator with no axes yet, `tf = 0`.
    ///
    /// ```
    /// let g = jm_core::Generator::new(jm_core::Profile::SvH3, 0.1);
    /// assert!(g.fastest_time().is_err()); // no axes: jmcNAxesError
    /// ```
    #[must_use]
    pub fn new(profile: Profile, dt: f64) -> Generator {
        Generator {
            profile,
            dt,
            tf: 0.,
            rule: SearchRule::Memo,
            sync: Sync::Time,
            axes: Vec::new(),
            entry: Entry::Calc,
        }
    }

    /// Sets `tf`, the time at which the targets are at `(pf, vf, af)`:
    /// non-zero makes them moving targets to osculate with (memo §2.1).
    ///
    /// ```
    /// let g = jm_core::Generator::new(jm_core::Profile::TylerB, 0.02).target_time(9.9);
    /// # let _ = g;
    /// ```
    #[must_use]
    pub fn target_time(self, tf: f64) -> Generator {
        Generator { tf, ..self }
    }

    /// Adds an axis. How it cancels a resonant mode is the move's own
    /// ([`Move::posicast`], [`Move::shaped`]).
    ///
    /// ```
    /// let g = jm_core::Generator::new(jm_core::Profile::TylerA, 0.1).axis(jm_core::Move::new(0.0, 1.0, 1.0, 1.0));
    /// assert!(g.fastest_time().is_ok());
    /// ```
    #[must_use]
    pub fn axis(mut self, m: Move) -> Generator {
        self.entry = entry_with(self.entry, &m);
        self.axes.push(m);
        self
    }

    /// Adds several axes.
    ///
    /// ```
    /// let m = jm_core::Move::new(0.0, 1.0, 1.0, 1.0);
    /// let g = jm_core::Generator::new(jm_core::Profile::TylerA, 0.1).axes([m.clone(), m]);
    /// assert_eq!(g.fastest()?.axes().len(), 2);
    /// # Ok::<(), jm_core::Error>(())
    /// ```
    #[must_use]
    pub fn axes(mut self, ms: impl IntoIterator<Item = Move>) -> Generator {
        let old = self.axes.len();
        self.axes.extend(ms);
        self.entry = self.axes[old..].iter().fold(self.entry, entry_with);
        self
    }

    /// The first input outside the numeric domain ([`DOMAIN_MAX`]), by
    /// name (the request's error names it too, as its
    /// [`Error::field`] and [`Error::axis`]).
    ///
    /// ```
    /// let g = jm_core::Generator::new(jm_core::Profile::TylerA, 0.1).axis(jm_core::Move::new(0.0, 1e300, 0.67, 0.2));
    /// let e = g.fastest().unwrap_err();
    /// assert_eq!((e.kind(), e.axis(), e.field()), (jm_core::ErrorKind::OutOfDomain, Some(0), Some("pf")));
    /// assert_eq!(g.out_of_domain(), Some("axis 0 pf".to_string()));
    /// ```
    #[must_use]
    pub fn out_of_domain(&self) -> Option<String> {
        out_of_domain(self.dt, self.tf, &self.axes)
    }

    /// The C entry point this generator's request is: `jmShapedTrajectory`
    /// once an axis has a shaper, else `jmPosicastTrajectory` once an axis
    /// carries Posicast parameters (even with a period of 0), else
    /// `jmCalcTrajectory`. [`Error::code`] of it is the code a C caller
    /// would get for the same request.
    ///
    /// ```
    /// use jm_core::{Code, Entry, Generator, Move, Profile};
    /// let m = Move::new(0.0, 1.0, 0.0, 0.2); // v_max 0
    /// let g = Generator::new(Profile::TylerA, 0.1).axis(m.clone());
    /// assert_eq!(g.entry(), Entry::Calc);
    /// assert_eq!(g.fastest().unwrap_err().code(g.entry()), Code::CNegVmaxError);
    /// let g = Generator::new(Profile::TylerA, 0.1).axis(m.posicast(0.0, 0.0));
    /// assert_eq!(g.entry(), Entry::Posicast);
    /// assert_eq!(g.fastest().unwrap_err().code(g.entry()), Code::PNegVmaxError);
    /// ```
    #[must_use]
    pub fn entry(&self) -> Entry {
        self.entry
    }

    /// The inputs over borrowed axes, shared with the C ABI.
    pub(crate) fn spec(&self) -> Spec<'_> {
        Spec {
            entry: self.entry(),
            profile: self.profile,
            dt: self.dt,
            tf: self.tf,
            rule: self.rule,
            sync: self.sync,
            axes: &self.axes,
            axis0_checked: false,
        }
    }

    /// Chooses how the axes share their time ([`Sync`]); the default is
    /// [`Sync::Time`], the memo's.
    ///
    /// ```
    /// use jm_core::{Generator, Profile, Sync};
    /// let g = Generator::new(Profile::TylerB, 0.01).sync(Sync::Phase);
    /// assert_eq!(g.sync_mode(), Sync::Phase);
    /// ```
    #[must_use]
    pub fn sync(self, sync: Sync) -> Generator {
        Generator { sync, ..self }
    }

    /// How the axes share their time ([`Generator::sync`]).
    ///
    /// ```
    /// use jm_core::{Generator, Profile, Sync};
    /// assert_eq!(Generator::new(Profile::TylerB, 0.01).sync_mode(), Sync::Time);
    /// ```
    #[must_use]
    pub fn sync_mode(&self) -> Sync {
        self.sync
    }

    /// Chooses the answer where feasibility is not monotone in `T` (see
    /// [`SearchRule`]); the default is the memo's.
    ///
    /// ```
    /// use jm_core::{search::SearchRule, Generator, Move, Profile};
    /// let g = Generator::new(Profile::TylerA, 0.1)
    ///     .axis(Move::new(0.0, 0.3, 0.67, 0.2).velocities(0.6, 0.6))
    ///     .search_rule(SearchRule::Shortest);
    /// assert!((g.fastest_time()? - 0.5).abs() < 1e-9); // the memo's search: 11.5
    /// # Ok::<(), jm_core::Error>(())
    /// ```
    #[must_use]
    pub fn search_rule(self, rule: SearchRule) -> Generator {
        Generator { rule, ..self }
    }

    /// The memo's trial (`jmTrial`): can every axis make its move in
    /// `t_total`? Validates first; builds nothing.
    ///
    /// ```
    /// let g = jm_core::Generator::new(jm_core::Profile::TylerA, 0.1).axis(jm_core::Move::new(0.0, 1.0, 0.67, 0.2));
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
    /// let g = jm_core::Generator::new(jm_core::Profile::TylerA, 0.1).axis(jm_core::Move::new(0.0, 1.0, 0.67, 0.2));
    /// assert!((g.fastest_time()? - 4.5).abs() < 1e-9);
    /// # Ok::<(), jm_core::Error>(())
    /// ```
    pub fn fastest_time(&self) -> Result<f64, Error> {
        self.spec().fastest_time()
    }

    /// The fastest trajectory (`jmFastest`); the slowest axis is flagged.
    ///
    /// ```
    /// let t = jm_core::Generator::new(jm_core::Profile::TylerB, 0.1)
    ///     .axis(jm_core::Move::new(0.0, 1.0, 0.67, 0.2))
    ///     .axis(jm_core::Move::new(0.0, 0.5, 0.67, 0.2))
    ///     .fastest()?;
    /// assert!(t.axes()[0].header.slowest && !t.axes()[1].header.slowest);
    /// # Ok::<(), jm_core::Error>(())
    /// ```
    pub fn fastest(&self) -> Result<Trajectory, Error> {
        self.generate(Timing::Fastest)
    }

    /// The trajectory with total time `t_total` (`jmSpecifyTime`): a positive
    /// whole multiple of `dt`, else [`ErrorKind::BadTime`]; shorter than the
    /// fastest time is [`ErrorKind::Infeasible`]. With [`Sync::Phase`], a
    /// `t_total` at which the line has no plan (below its fastest time, or
    /// where its position limits hold none) runs as [`Sync::Time`], as any
    /// request the line does not fit: it succeeds where every axis can make
    /// its move then, and its header says `Time` ([`Generator::trial`],
    /// which asks for the line, is false there).
    ///
    /// ```
    /// use jm_core::{ErrorKind, Generator, Move, Profile};
    /// let g = Generator::new(Profile::TylerA, 0.1).axis(Move::new(0.0, 1.0, 0.67, 0.2));
    /// assert_eq!(g.with_duration(5.0)?.n_t(), 50);
    /// assert_eq!(g.with_duration(4.4).unwrap_err().kind(), ErrorKind::Infeasible);
    /// assert_eq!(g.with_duration(4.55).unwrap_err().kind(), ErrorKind::BadTime);
    /// # Ok::<(), jm_core::Error>(())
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
    /// to (`jm::sim::Residuals::versus`). An axis it does not have is
    /// [`ErrorKind::NoSuchAxis`]; a `t_total` too short for the shaper is
    /// [`ErrorKind::Infeasible`].
    ///
    /// ```
    /// use jm_core::shaper::{Design, Mode, Shaper};
    /// use jm_core::{Generator, Move, Profile};
    /// let zvd = Shaper::design(Design::Zvd, Mode { period: 1.0, zeta: 0.0 })?;
    /// let step = Move::new(0.0, 1.0, 0.67, 0.2);
    /// let g = Generator::new(Profile::TylerA, 0.01).axis(step.clone());
    /// let shaped = Generator::new(Profile::TylerA, 0.01).axis(step.shaped(zvd));
    /// let t = shaped.fastest()?;
    /// // ZVD lasts 1 s: the unshaped move is the plain fastest one, 1 s shorter.
    /// let (inner, plain) = (shaped.unshaped(0, t.duration())?, g.fastest()?);
    /// assert_eq!(inner.axes()[0].positions(), plain.axes()[0].positions());
    /// assert!((t.duration() - 1.0 - g.fastest()?.duration()).abs() < 1e-9);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn unshaped(&self, axis: usize, t_total: f64) -> Result<Trajectory, Error> {
        let m = self.axes.get(axis).ok_or_else(|| no_such_axis(axis))?;
        let (q, tq, tf) = match (m.cancel.shaper(), m.cancelled_mode()) {
            (Some(s), _) => {
                let (q, tq) = Shaping::new(self.profile, m, s, self.tf, self.dt)
                    .inner_move(t_total)
                    .map_err(|e| e.on_axis(axis))?;
                (q, tq, 0.)
            }
            (None, Some(pc)) => {
                let (q, tq, _) = problem(self.profile, self.dt, self.tf, m, pc)
                    .inner_move(t_total)
                    .map_err(|e| e.on_axis(axis))?;
                (q, tq, 0.)
            }
            (None, None) => (m.clone(), t_total, self.tf),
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
    /// let g = jm_core::Generator::new(jm_core::Profile::TylerA, 0.1).axis(jm_core::Move::new(0.0, 1.0, 0.67, 0.2));
    /// assert_eq!(g.generate(jm_core::Timing::Fastest)?, g.fastest()?);
    /// # Ok::<(), jm_core::Error>(())
    /// ```
    pub fn generate(&self, timing: Timing) -> Result<Trajectory, Error> {
        let mut sink = VecSink(Vec::new());
        let built = self.spec().generate_into(timing, &mut sink)?;
        Ok(Trajectory::from_built(built, sink))
    }
}

impl Trajectory {
    /// The trajectory of a build and the columns it wrote.
    pub(crate) fn from_built(built: crate::pipeline::Built, sink: VecSink) -> Trajectory {
        let axes = built
            .axes
            .iter()
            .zip(sink.0)
            .map(|(&header, cols)| Axis { header, cols })
            .collect();
        Trajectory {
            header: built.header,
            axes,
        }
    }
}

/// The entry point once axis `m` is added to a request through `entry`:
/// `jmPosicastTrajectory` once an axis carries Posicast parameters (even
/// with `P = 0`: the C `jmPosicastTrajectory` gives every axis some), unless
/// it is `jmShapedTrajectory` already.
fn entry_with(entry: Entry, m: &Move) -> Entry {
    match (entry, &m.cancel) {
        (_, Cancel::Shaper(_)) => Entry::Shaped,
        (Entry::Calc, Cancel::Posicast(_)) => Entry::Posicast,
        (e, _) => e,
    }
}

/// [`ErrorKind::NoSuchAxis`] for index `axis`.
pub(crate) fn no_such_axis(axis: usize) -> Error {
    Error::of(ErrorKind::NoSuchAxis, Field::Axis, axis as f64).on_axis(axis)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::problem::steps;

    #[test]
    fn trajectory_is_send_and_sync() {
        fn check<T: Send + std::marker::Sync>() {}
        check::<Trajectory>();
        check::<Generator>();
    }

    #[test]
    fn steps_checks_whole_multiples() {
        let kind = |t, dt| steps(t, dt).unwrap_err().kind();
        assert_eq!(steps(6.4, 0.1), Ok(64));
        for t in [6.45, 0., -1., f64::NAN, f64::INFINITY] {
            assert_eq!(kind(t, 0.1), ErrorKind::BadTime, "{t}");
            assert_eq!(
                steps(t, 0.1).unwrap_err().value().map(f64::to_bits),
                Some(t.to_bits())
            );
        }
        assert_eq!(kind(1e10, 1e-3), ErrorKind::TooBig);
    }

    /// `k*dt` is a whole multiple for every `k` the C struct can
    /// hold, at dt values that are not exact in binary; half-way is not.
    #[test]
    fn large_whole_multiples_are_accepted() {
        let mut r = crate::TestRng::new(14);
        for _ in 0..20_000 {
            let dt = [1e-3, 0.01, 0.02, 0.1, 1. / 3., 7e-5][(r.range(0., 6.)) as usize % 6];
            let k = r.range(1e3, f64::from(i32::MAX)).floor();
            assert_eq!(steps(k * dt, dt), Ok(k as usize), "{k} {dt}");
            for off in [0.5, 1e-4] {
                let e = steps((k + off) * dt, dt).unwrap_err();
                assert_eq!(e.kind(), ErrorKind::BadTime, "{k} {dt} {off}");
            }
        }
    }
}
