//! What a problem is: one axis's [`Move`], how it cancels a resonant mode
//! ([`Cancel`]), and the checks of every input in the memo's order (the
//! first step of the data path, before anything is solved).
//!
//! Layer 1 (the model): uses the rest of the model (the numeric domain, the
//! mode and the shapers) and [`crate::error`] and [`crate::profile`].

use crate::domain::outside_domain;
pub use crate::domain::{in_domain, DOMAIN_MAX, DOMAIN_MIN};
use crate::error::{Entry, Error, ErrorKind, Family, Field};
pub use crate::header::Sync;
use crate::mode::Mode;
pub use crate::mode::Posicast;
use crate::profile::Profile;
use crate::shaper::Shaper;

/// The most axes one trajectory may have (`MAXNAXES`).
///
/// ```
/// use jm_core::{ErrorKind, Generator, Move, Profile, MAX_AXES};
/// let m = Move::new(0.0, 1.0, 0.67, 0.2);
/// assert!(Generator::new(Profile::TylerA, 0.1).axes(vec![m.clone(); MAX_AXES]).fastest().is_ok());
/// let seven = Generator::new(Profile::TylerA, 0.1).axes(vec![m; MAX_AXES + 1]);
/// assert_eq!(seven.fastest_time().unwrap_err().kind(), ErrorKind::NAxes);
/// ```
pub const MAX_AXES: usize = 6;

/// Tolerance on `T/dt` being a whole number (the memo's `eps = 1e-8`).
///
/// ```
/// use jm_core::{trajectory::T_MULTIPLE_EPS, ErrorKind, Generator, Move, Profile};
/// let g = Generator::new(Profile::TylerA, 1.0).axis(Move::new(0.0, 1.0, 0.67, 0.2));
/// assert!(g.with_duration(5.0 + T_MULTIPLE_EPS / 2.0).is_ok()); // 5 steps, within eps
/// let late = g.with_duration(5.0 + 10.0 * T_MULTIPLE_EPS).unwrap_err();
/// assert_eq!(late.kind(), ErrorKind::BadTime);
/// ```
pub const T_MULTIPLE_EPS: f64 = 1e-8;

/// The first input outside the numeric domain ([`DOMAIN_MAX`]), by name
/// (`"dt"`, `"tf"`, `"axis 1 p0"`, `"axis 0 period"`, …), or `None`.
///
/// ```
/// use jm_core::{trajectory::out_of_domain, Move};
/// let ok = Move::new(0.0, 1.0, 0.67, 0.2);
/// assert_eq!(out_of_domain(0.1, 0.0, std::slice::from_ref(&ok)), None);
/// let far = Move::new(1e308, -1e308, 0.67, 0.2);
/// assert_eq!(out_of_domain(0.1, 0.0, &[ok, far]), Some("axis 1 p0".to_string()));
/// ```
#[must_use]
pub fn out_of_domain(dt: f64, tf: f64, axes: &[Move]) -> Option<String> {
    for (name, x) in [("dt", dt), ("tf", tf)] {
        if !in_domain(x) {
            return Some(name.into());
        }
    }
    for (i, m) in axes.iter().enumerate() {
        let (period, zeta) = m.posicast_values();
        for (name, x) in [
            ("p0", m.p0),
            ("v0", m.v0),
            ("a0", m.a0.unwrap_or(0.)),
            ("pf", m.pf),
            ("vf", m.vf),
            ("af", m.af),
            ("v_max", m.v_max),
            ("a_max", m.a_max),
            ("period", period),
            ("zeta", zeta),
        ] {
            if !in_domain(x) {
                return Some(format!("axis {i} {name}"));
            }
        }
    }
    None
}

/// How one axis cancels a resonant mode: not at all, with the memo's
/// Posicast, or with any input shaper.
///
/// ```
/// use jm_core::shaper::{Design, Shaper};
/// use jm_core::{Cancel, Mode, Move};
/// let plain = Move::new(0.0, 1.0, 0.67, 0.2);
/// assert_eq!(plain.cancel, Cancel::None);
/// let pc = plain.clone().posicast(1.0, 0.0);
/// assert_eq!(pc.cancel.posicast().unwrap().mode, Mode::new(1.0, 0.0));
/// let zvd = Shaper::design(Design::Zvd, Mode::new(1.0, 0.0))?;
/// let shaped = pc.shaped(zvd.clone()); // replaces the Posicast mode
/// assert_eq!(shaped.cancel, Cancel::Shaper(zvd));
/// assert!(shaped.cancel.posicast().is_none());
/// # Ok::<(), jm_core::shaper::ShaperError>(())
/// ```
#[derive(Debug, Clone, PartialEq, Default)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(rename_all = "snake_case")
)]
#[non_exhaustive]
pub enum Cancel {
    /// A plain three-region move.
    #[default]
    None,
    /// Smith's half-cycle Posicast, as the memo makes it (Steps 23–26; a
    /// period of 0 turns it off, but the errors are still
    /// `jmPosicastTrajectory`'s).
    Posicast(Posicast),
    /// The three-region move convolved with the shaper's impulses, timed
    /// about their centroid, so that it starts at `p0` and ends on the
    /// target, within `v_max` and `a_max`, at the fastest whole multiple of
    /// `dt` (or the given time); its errors are Posicast's (`jmp…`).
    Shaper(Shaper),
}

impl Cancel {
    /// The Posicast mode, if this is Posicast.
    ///
    /// ```
    /// let m = jm_core::Move::new(0.0, 1.0, 1.0, 1.0).posicast(1.0, 0.05);
    /// assert_eq!(m.cancel.posicast().unwrap().mode.zeta, 0.05);
    /// assert!(jm_core::Cancel::None.posicast().is_none());
    /// ```
    #[must_use]
    pub fn posicast(&self) -> Option<&Posicast> {
        match self {
            Cancel::Posicast(p) => Some(p),
            _ => None,
        }
    }

    /// The shaper, if this is one.
    ///
    /// ```
    /// use jm_core::shaper::{Design, Shaper};
    /// let zv = Shaper::design(Design::Zv, jm_core::Mode::new(1.0, 0.0))?;
    /// let m = jm_core::Move::new(0.0, 1.0, 1.0, 1.0).shaped(zv);
    /// assert_eq!(m.cancel.shaper().unwrap().times(), [0.0, 0.5]);
    /// assert!(jm_core::Cancel::None.shaper().is_none());
    /// # Ok::<(), jm_core::shaper::ShaperError>(())
    /// ```
    #[must_use]
    pub fn shaper(&self) -> Option<&Shaper> {
        match self {
            Cancel::Shaper(s) => Some(s),
            _ => None,
        }
    }

    /// Whether this is [`Cancel::None`], a plain move.
    ///
    /// ```
    /// assert!(jm_core::Cancel::None.is_none());
    /// assert!(!jm_core::Move::new(0.0, 1.0, 1.0, 1.0).posicast(0.0, 0.0).cancel.is_none());
    /// ```
    #[must_use]
    pub fn is_none(&self) -> bool {
        matches!(self, Cancel::None)
    }
}

/// One axis's move: start state, target, limits, and how it cancels a
/// resonant mode ([`Cancel`]).
///
/// The target is `(pf, vf, af)`: at the end of the motion when the
/// generator's `tf` is 0, otherwise a moving target that is at `pf` with
/// velocity `vf` and acceleration `af` at time `tf` (memo §2.1). `af != 0`
/// with `tf == 0` needs [`Profile::TylerC`].
///
/// ```
/// let m = jm_core::Move::new(0.0, 1.0, 0.67, 0.2).velocities(0.0, 0.01).posicast(1.0, 0.0);
/// assert_eq!(m.vf, 0.01);
/// assert_eq!(m.cancel.posicast().unwrap().mode.period, 1.0);
/// ```
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Move {
    /// Initial position.
    pub p0: f64,
    /// Initial velocity.
    pub v0: f64,
    /// Final (target) position.
    pub pf: f64,
    /// Final (target) velocity.
    pub vf: f64,
    /// Final (target) acceleration.
    pub af: f64,
    /// Velocity limit (symmetric, `> 0`).
    pub v_max: f64,
    /// Acceleration limit (symmetric, `> 0`).
    pub a_max: f64,
    /// How the axis cancels a resonant mode ([`Cancel::None`]: it does not).
    #[cfg_attr(feature = "serde", serde(default))]
    pub cancel: Cancel,
    /// The initial acceleration, where the move starts from a measured
    /// state ([`Move::initial_accel`]); `None` is the memo's start: 0, or
    /// with TylerC and TylerAC the target's `af` (their frame accelerates
    /// from the start). A move with a state may start outside its limits
    /// (`|v0| > v_max`, `|a0| > a_max`): its plan first brings it inside.
    #[cfg_attr(feature = "serde", serde(default))]
    pub a0: Option<f64>,
    /// The jerk limit ([`Move::jerk_limit`]): `None` is the memo's
    /// generator, whose jerk follows from the move and `T`.
    #[cfg_attr(feature = "serde", serde(default))]
    pub j_max: Option<f64>,
    /// The position limits `(p_min, p_max)` the path may not leave
    /// ([`Move::position_limits`]); `None`: no limits.
    #[cfg_attr(feature = "serde", serde(default))]
    pub p_limits: Option<(f64, f64)>,
}

impl Move {
    /// A rest-to-rest move from `p0` to `pf` within `v_max` and `a_max`.
    ///
    /// ```
    /// let m = jm_core::Move::new(2.0, 3.0, 1.0, 0.5);
    /// assert_eq!((m.v0, m.vf, m.af), (0.0, 0.0, 0.0));
    /// ```
    #[must_use]
    pub fn new(p0: f64, pf: f64, v_max: f64, a_max: f64) -> Move {
        Move {
            p0,
            v0: 0.,
            pf,
            vf: 0.,
            af: 0.,
            v_max,
            a_max,
            cancel: Cancel::None,
            a0: None,
            j_max: None,
            p_limits: None,
        }
    }

    /// Sets the initial and final velocities.
    ///
    /// ```
    /// assert_eq!(jm_core::Move::new(0.0, 1.0, 1.0, 1.0).velocities(0.1, 0.2).v0, 0.1);
    /// ```
    #[must_use]
    pub fn velocities(self, v0: f64, vf: f64) -> Move {
        Move { v0, vf, ..self }
    }

    /// Sets the final acceleration (TylerC, or a moving target with `tf != 0`).
    ///
    /// ```
    /// assert_eq!(jm_core::Move::new(0.0, 1.0, 1.0, 1.0).final_accel(0.015).af, 0.015);
    /// ```
    #[must_use]
    pub fn final_accel(self, af: f64) -> Move {
        Move { af, ..self }
    }

    /// Starts the move from a state with acceleration `a0` (beside
    /// [`Move::final_accel`]): the plan starts exactly at `(p0, v0, a0)`.
    /// For the smooth profiles (TylerB, TylerC, SvH3, SvH4) its acceleration
    /// is continuous from `a0` on; TylerA and TylerAC step to their own
    /// constant accelerations at once, as they do from rest. The state may
    /// be outside the limits (`|v0| > v_max`, `|a0| > a_max`): the plan
    /// first brings it inside them.
    ///
    /// ```
    /// use jm_core::{Generator, Move, Profile};
    /// let m = Move::new(0.0, 1.0, 0.67, 0.2).velocities(0.1, 0.0).initial_accel(0.15);
    /// let plan = Generator::new(Profile::TylerB, 0.01).axis(m).plan()?;
    /// let s = plan.eval_axis(0, 0.0)?;
    /// assert_eq!((s.p, s.v, s.a), (0.0, 0.1, 0.15));
    /// # Ok::<(), jm_core::Error>(())
    /// ```
    #[must_use]
    pub fn initial_accel(self, a0: f64) -> Move {
        Move {
            a0: Some(a0),
            ..self
        }
    }

    /// Limits the jerk to `j_max` (`> 0`, finite): the fastest whole
    /// multiple of `dt` whose peak `|jerk|` is at most `j_max`, for the
    /// smooth profiles (TylerB, TylerC, SvH3, SvH4) and, on them, the
    /// command of a Posicast or shaped axis (its inner move's own limit
    /// chosen so that the command keeps `j_max`). TylerA and TylerAC,
    /// whose acceleration steps, refuse it ([`ErrorKind::JerkUnbounded`]).
    ///
    /// ```
    /// assert_eq!(jm_core::Move::new(0.0, 1.0, 0.67, 0.2).jerk_limit(0.1).j_max, Some(0.1));
    /// ```
    #[must_use]
    pub fn jerk_limit(self, j_max: f64) -> Move {
        Move {
            j_max: Some(j_max),
            ..self
        }
    }

    /// Keeps the path within `[p_min, p_max]` (`p_min <= p_max`, holding
    /// `p0` and `pf`, else [`ErrorKind::BadPositionLimits`]) over the
    /// motion, `[0, T]`. One side may be infinite (`f64::NEG_INFINITY` or
    /// `f64::INFINITY`): a bound on the other side only.
    ///
    /// The generator's fastest time is then the fastest whole multiple of
    /// `dt` at which every axis can make its move *and* every axis with
    /// limits stays within them: the memo's fastest time `T*` first; where
    /// its plan leaves the limits, the plan is *lengthened* (the longer
    /// plans brake earlier): `T*` plus `k` steps, `k` growing from 1 (by
    /// the secant of how far outside the path goes, at most eight-fold,
    /// doubling where that gives no estimate; for a single plain
    /// jerk-limited axis with one motion, the secant in its coast
    /// velocity) up to 2^53, then back to
    /// where that stretch inside begins, so that a step less leaves them;
    /// every step up to 16384 in turn only where none of those is inside,
    /// before a refusal. A plan's range is exact for a plain axis and a
    /// lead-in (the ends, the region boundaries, the zero-velocity
    /// crossings), and for a shaped or Posicast axis the sound bound of
    /// the inner move's range over the times its convolution reads
    /// (widened where the shaper's impulses are negative), inside the
    /// limits to their rounding: each bound to 4 ulps of the largest of
    /// it, `|p0|` and `|pf|`, and 64 ulps of its distance to the farther
    /// of `p0` and `pf` (the other bound plays no part, so a far one does
    /// not loosen it). Past `T` a moving target's motion is the target's.
    ///
    /// [`ErrorKind::OutsidePositionLimits`] refuses: a start whose velocity
    /// carries the axis past a limit before the quickest stop can stop it
    /// (region 1 alone braking to rest, `v0|v0|/(2 am)`, where the target
    /// makes the axis stop: at rest, moving the other way, or behind the
    /// start, with `tf = 0`);
    /// a lead-in from a state that leaves the limits; no plan within the
    /// search's bound; a given time
    /// ([`Generator::with_duration`](crate::Generator::with_duration),
    /// [`Generator::plan_with_duration`](crate::Generator::plan_with_duration))
    /// whose plan leaves the limits; a moving target outside them at `T`.
    ///
    /// ```
    /// use jm_core::{ErrorKind, Generator, Move, Profile};
    /// let m = jm_core::Move::new(0.0, 1.0, 0.67, 0.2).position_limits(-0.5, 1.5);
    /// assert_eq!(m.p_limits, Some((-0.5, 1.5)));
    /// // From 0.6 deg/s TylerB overshoots a 1-degree target to 2.12 at its
    /// // fastest, 11.66 s; held below 2, it takes longer.
    /// let g = |p_max| {
    ///     let m = Move::new(0.0, 1.0, 0.67, 0.2).velocities(0.6, 0.0);
    ///     Generator::new(Profile::TylerB, 0.01).axis(m.position_limits(0.0, p_max))
    /// };
    /// assert!(g(2.0).fastest_time()? > 11.66 + 0.005);
    /// assert_eq!(g(2.0).with_duration(11.66).unwrap_err().kind(), ErrorKind::OutsidePositionLimits);
    /// assert!(g(2.0).fastest()?.axes()[0].positions().iter().all(|&p| p <= 2.0));
    /// // It needs 1.8 to stop: below that, no plan.
    /// assert_eq!(g(1.7).fastest().unwrap_err().field(), Some("v0"));
    /// // Its lower limit never binds: a bound above alone gives the same.
    /// let above = Move::new(0.0, 1.0, 0.67, 0.2).velocities(0.6, 0.0);
    /// let above = Generator::new(Profile::TylerB, 0.01)
    ///     .axis(above.position_limits(f64::NEG_INFINITY, 2.0));
    /// assert_eq!(above.fastest_time()?, g(2.0).fastest_time()?);
    /// # Ok::<(), jm_core::Error>(())
    /// ```
    #[must_use]
    pub fn position_limits(self, p_min: f64, p_max: f64) -> Move {
        Move {
            p_limits: Some((p_min, p_max)),
            ..self
        }
    }

    /// Whether the move starts from a measured state ([`Move::initial_accel`]),
    /// which may be outside the limits.
    #[inline(always)]
    pub(crate) fn has_state(&self) -> bool {
        self.a0.is_some()
    }

    /// Cancels a resonant mode of period `period` and damping ratio `zeta`
    /// with Posicast ([`Cancel::Posicast`]), in place of any shaper.
    ///
    /// ```
    /// assert!(jm_core::Move::new(0.0, 1.0, 1.0, 1.0).posicast(1.0, 0.05).cancel.posicast().is_some());
    /// ```
    #[must_use]
    pub fn posicast(self, period: f64, zeta: f64) -> Move {
        Move {
            cancel: Cancel::Posicast(Posicast::new(Mode::new(period, zeta))),
            ..self
        }
    }

    /// Shapes the move with `shaper` ([`Cancel::Shaper`]), in place of any
    /// Posicast mode: the command is the convolution of a three-region move
    /// with the shaper's impulses, timed about their centroid, so that it
    /// starts at `p0` and ends on the target, within `v_max` and `a_max`,
    /// at the fastest whole multiple of `dt` (or the given time). The error
    /// codes are Posicast's (`jmp…`).
    ///
    /// ```
    /// use jm_core::shaper::{Design, Mode, Shaper};
    /// use jm_core::{Generator, Move, Profile};
    /// let mode = Mode { period: 1.0, zeta: 0.0 };
    /// let zvd = Shaper::design(Design::Zvd, mode)?;
    /// let t = Generator::new(Profile::TylerA, 0.01)
    ///     .axis(Move::new(0.0, 1.0, 0.67, 0.2).shaped(zvd))
    ///     .fastest()?;
    /// assert!((t.eval_axis(0, 0.0)?.p).abs() < 1e-12);
    /// assert!((t.eval_axis(0, t.duration())?.p - 1.0).abs() < 1e-12);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    #[must_use]
    pub fn shaped(self, shaper: Shaper) -> Move {
        Move {
            cancel: Cancel::Shaper(shaper),
            ..self
        }
    }

    /// The mode this axis cancels with Posicast: its Posicast parameters
    /// when the period is above zero (`P = 0` turns Posicast off for the
    /// axis, memo §3.1). With a shaper it is the rule for "is this axis
    /// shaped" ([`Move::is_shaped`]); which entry point's codes the checks
    /// give is [`Entry`]'s.
    pub(crate) fn cancelled_mode(&self) -> Option<&Posicast> {
        self.cancel.posicast().filter(|p| p.mode.period > 0.)
    }

    /// The same move without its jerk limit: the memo's.
    pub(crate) fn without_jerk_limit(&self) -> Move {
        Move {
            j_max: None,
            ..self.clone()
        }
    }

    /// Whether the axis's command is not its own three-region move: Posicast
    /// with a period above zero, or a shaper. This is the one rule for "is
    /// this axis shaped": its later faults (its time, its search, its
    /// columns) then have Posicast's codes, and an unshaped axis's the plain
    /// generator's, which the memo hands it to.
    pub(crate) fn is_shaped(&self) -> bool {
        self.cancelled_mode().is_some() || self.cancel.shaper().is_some()
    }

    /// The Posicast period and damping ratio the checks see: `(0, 0)` for
    /// an axis without Posicast.
    #[inline(always)]
    fn posicast_values(&self) -> (f64, f64) {
        self.cancel
            .posicast()
            .map_or((0., 0.), |p| (p.mode.period, p.mode.zeta))
    }
}

/// How long the motion takes.
///
/// ```
/// assert_ne!(jm_core::Timing::Fastest, jm_core::Timing::Fixed(6.4));
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Timing {
    /// The smallest whole multiple of `dt` that every axis can make
    /// (`jmFastest`, and `jmFastestTime`, which builds no table).
    Fastest,
    /// A given total time, a whole multiple of `dt` (`jmSpecifyTime`).
    Fixed(f64),
}

/// The memo's checks of a request's inputs, in the memo's order: the one
/// place that order is written down. The Rust API and the C ABI both run
/// them, so the first fault of any input is the same through either.
///
/// The order (memo §2.1 E1–E10, §3.1 E21–E30), in steps whose gaps are
/// where the C ABI checks its own arguments:
///
/// 1. [`Checks::axis_count`]: the number of axes (E1, E21). (C: then the
///    NULL arrays.)
/// 2. [`Axis0::before_mode`] (of [`Checks::axis0`]): axis 0's `dt`, `v_max`, `a_max`, `v0`, `vf`, `af`
///    and Posicast `period`, `zeta` (E2–E7, E22–E29); then, where the plain
///    generator checks axis 0 itself (`jmCalcTrajectory`, or
///    `jmPosicastTrajectory` handing one axis of period 0 to it, Step 22),
///    the final-acceleration rule (E8); then that every value is in the
///    numeric domain. (C: then the mode and the output pointers.)
/// 3. [`Axis0::after_mode`]: the final-acceleration rule where an unshaped axis 0
///    of several (or of `jmShapedTrajectory`) has it, before the time; the
///    specified time (E9, E30); the final-acceleration rule of a shaped
///    axis 0, which its inner `jmCalcTrajectory` checks after the time.
///    (C: then the profile.)
/// 4. [`Checks::axis`], for each later axis when the solver reaches it
///    (after the earlier axes are searched or solved, as the memo's Step 13
///    calls the generator once per axis): the axis's numbers, E8, the
///    domain.
///
/// [`Checks::first_fault`] runs them all in that order. Good input passes
/// each axis's checks in one branch-free test ([`inputs_ok`]); only bad
/// input runs them one by one.
///
/// ```
/// use jm_core::problem::{Checks, Timing};
/// use jm_core::{Entry, ErrorKind, Move, Profile};
/// let checks = Checks::new(Entry::Calc, Profile::TylerA, 0.1, 0.0);
/// let ok = Move::new(0.0, 1.0, 0.67, 0.2);
/// // Axis 1's v_max, and a time that is no whole number of steps: the
/// // time (axis 0's request) comes first.
/// let axes = [ok.clone(), Move { v_max: -1.0, ..ok.clone() }];
/// let e = checks.first_fault(Timing::Fixed(4.55), &axes).unwrap();
/// assert_eq!(e.kind(), ErrorKind::BadTime);
/// let e = checks.first_fault(Timing::Fastest, &axes).unwrap();
/// assert_eq!((e.kind(), e.axis()), (ErrorKind::BadVMax, Some(1)));
/// assert_eq!(checks.first_fault(Timing::Fastest, std::slice::from_ref(&ok)), None);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Checks {
    /// The entry point: it decides where axis 0's final-acceleration rule
    /// is checked, and the codes ([`Error::code`]).
    pub entry: Entry,
    /// The profile is TylerC (or TylerAC), whose `af` may be non-zero with
    /// `tf = 0` and must be below `a_max`.
    pub tyler_c: bool,
    /// The table step.
    pub dt: f64,
    /// The targets' time.
    pub tf: f64,
    /// The profile's acceleration is continuous (not TylerA or TylerAC),
    /// so a jerk limit applies to it.
    pub smooth: bool,
}

impl Checks {
    /// The checks of a request through `entry` with `profile`, `dt` and
    /// `tf`.
    ///
    /// ```
    /// use jm_core::{problem::Checks, Entry, Profile};
    /// assert!(Checks::new(Entry::Calc, Profile::TylerC, 0.1, 0.0).tyler_c);
    /// ```
    #[must_use]
    pub fn new(entry: Entry, profile: Profile, dt: f64, tf: f64) -> Checks {
        Checks {
            entry,
            tyler_c: profile.accelerated_frame(),
            dt,
            tf,
            smooth: profile.smooth(),
        }
    }

    /// Step 1: 1 to [`MAX_AXES`] axes (E1, E21).
    ///
    /// ```
    /// use jm_core::{problem::Checks, Entry, ErrorKind, Profile};
    /// let c = Checks::new(Entry::Calc, Profile::TylerA, 0.1, 0.0);
    /// assert_eq!(c.axis_count(7).unwrap_err().kind(), ErrorKind::NAxes);
    /// assert!(c.axis_count(6).is_ok());
    /// ```
    #[inline(always)]
    pub fn axis_count(&self, n: usize) -> Result<(), Error> {
        if n == 0 || n > MAX_AXES {
            return Err(Error::of(ErrorKind::NAxes, Field::Axes, n as f64).global());
        }
        Ok(())
    }

    /// Axis 0 of a request of `n` axes, with its branch-free verdict
    /// ([`inputs_ok`]), for its checks: [`Axis0::before_mode`] (step 2),
    /// then, after the entry point's own checks, [`Axis0::after_mode`]
    /// (step 3). Nothing is checked yet.
    ///
    /// ```
    /// use jm_core::{problem::Checks, Entry, ErrorKind, Move, Profile};
    /// let c = Checks::new(Entry::Calc, Profile::TylerA, 0.1, 0.0);
    /// let m = Move::new(0.0, 1.0, 0.67, 0.2).velocities(0.7, 0.0);
    /// assert_eq!(c.axis0(1, &m).before_mode().unwrap_err().kind(), ErrorKind::V0TooBig);
    /// ```
    #[inline(always)]
    #[must_use]
    pub fn axis0<'a>(&self, n: usize, m0: &'a Move) -> Axis0<'a> {
        Axis0 {
            checks: *self,
            m0,
            n,
            ok: inputs_ok_on(self.tyler_c, self.smooth, self.dt, self.tf, m0),
        }
    }

    /// Step 4: a later axis `i`'s checks, in the memo's order: its numbers
    /// (E2–E7, E22–E29), E8, the domain.
    ///
    /// ```
    /// use jm_core::{problem::Checks, Entry, ErrorKind, Move, Profile};
    /// let c = Checks::new(Entry::Posicast, Profile::TylerA, 0.1, 0.0);
    /// let e = c.axis(2, &Move::new(0.0, 1.0, 0.67, 0.2).posicast(-1.0, 0.0)).unwrap_err();
    /// assert_eq!((e.kind(), e.axis(), e.field()), (ErrorKind::PosicastPeriod, Some(2), Some("period")));
    /// ```
    #[inline(always)]
    pub fn axis(&self, i: usize, m: &Move) -> Result<(), Error> {
        if inputs_ok_on(self.tyler_c, self.smooth, self.dt, self.tf, m) {
            return Ok(());
        }
        self.ordered(i, m).map_err(|e| e.on_axis(i))
    }

    /// Axis `i`'s checks one by one (for input [`inputs_ok`] refused).
    fn ordered(&self, i: usize, m: &Move) -> Result<(), Error> {
        early_checks(self.tyler_c, self.dt, m)?;
        af_nonzero(self.tyler_c, self.tf, m)?;
        finite_in_domain(self.dt, self.tf, m).map_err(|e| e.on_axis(i))?;
        limit_checks(self.smooth, m)
    }

    /// The first fault of a request's inputs in the memo's order (steps 1
    /// to 4), or `None` (an axis 0 with a shaper, like one with a Posicast
    /// period above 0, gives its time Posicast's code). A
    /// later axis's fault is found here even where the solver would first
    /// fail on an earlier axis's search.
    ///
    /// ```
    /// use jm_core::problem::{Checks, Timing};
    /// use jm_core::{Code, Entry, Move, Profile};
    /// let c = Checks::new(Entry::Posicast, Profile::TylerA, 0.1, 0.0);
    /// let m = Move::new(0.0, 1.0, 0.67, 0.2).posicast(1.0, 0.0);
    /// let e = c.first_fault(Timing::Fixed(4.55), &[m]).unwrap();
    /// assert_eq!(e.code(Entry::Posicast), Code::PBadTError);
    /// ```
    #[must_use]
    pub fn first_fault(&self, timing: Timing, axes: &[Move]) -> Option<Error> {
        let all = || -> Result<(), Error> {
            self.axis_count(axes.len())?;
            let axis0 = self.axis0(axes.len(), &axes[0]);
            axis0.before_mode()?;
            axis0.after_mode(timing)?;
            for (i, m) in axes.iter().enumerate().skip(1) {
                self.axis(i, m)?;
            }
            Ok(())
        };
        all().err()
    }
}

/// Axis 0 of a request and its checks ([`Checks::axis0`]): those before
/// the mode ([`Axis0::before_mode`]) and those after it
/// ([`Axis0::after_mode`]), in that order.
#[derive(Debug, Clone, Copy)]
pub struct Axis0<'a> {
    checks: Checks,
    m0: &'a Move,
    n: usize,
    /// Axis 0 passed every check at once ([`inputs_ok`]).
    ok: bool,
}

/// Where axis 0's final-acceleration rule (E8) is checked.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum AfPlace {
    /// With axis 0's numbers, before the domain and the mode: the plain
    /// generator's own check.
    BeforeMode,
    /// After the mode, before the time: an unshaped axis 0 of a Posicast or
    /// shaped request, checked by its own `jmCalcTrajectory` call.
    BeforeTime,
    /// After the time: a shaped axis 0's inner `jmCalcTrajectory`.
    AfterTime,
}

impl Axis0<'_> {
    /// `jmPosicastTrajectory` with one axis of period 0 is
    /// `jmCalcTrajectory`'s from here on (memo Step 22).
    fn handed_over(&self) -> bool {
        let period0 = self.m0.posicast_values().0;
        self.checks.entry == Entry::Posicast && self.n == 1 && period0 == 0.
    }

    /// Where E8 is checked for this axis 0.
    fn af_place(&self) -> AfPlace {
        let period0 = self.m0.posicast_values().0;
        match self.checks.entry.family() {
            Family::Calc => AfPlace::BeforeMode,
            Family::Posicast if self.handed_over() => AfPlace::BeforeMode,
            Family::Posicast if period0 > 0. => AfPlace::AfterTime,
            Family::Posicast => AfPlace::BeforeTime,
        }
    }

    /// The code family of the entry point's own checks between step 2 and
    /// step 3 (in C: the mode and the output pointers): the plain
    /// generator's where `jmPosicastTrajectory` hands its one axis of
    /// period 0 to it (Step 22), else the entry point's.
    ///
    /// ```
    /// use jm_core::{problem::Checks, Entry, Family, Move, Profile};
    /// let c = Checks::new(Entry::Posicast, Profile::TylerA, 0.1, 0.0);
    /// let m = Move::new(0.0, 1.0, 0.67, 0.2);
    /// assert_eq!(c.axis0(1, &m.clone().posicast(0.0, 0.0)).family(), Family::Calc);
    /// assert_eq!(c.axis0(2, &m.clone().posicast(0.0, 0.0)).family(), Family::Posicast);
    /// assert_eq!(c.axis0(1, &m.posicast(1.0, 0.0)).family(), Family::Posicast);
    /// ```
    #[must_use]
    pub fn family(&self) -> Family {
        if self.handed_over() {
            Family::Calc
        } else {
            self.checks.entry.family()
        }
    }

    /// Step 2: axis 0's checks up to the mode (its numbers, E8 where the
    /// plain generator checks it, the domain), one by one only if the
    /// branch-free verdict refused them.
    ///
    /// ```
    /// use jm_core::{problem::Checks, Entry, ErrorKind, Move, Profile};
    /// let m = Move::new(0.0, 1.0, 0.67, 0.2).final_accel(0.01);
    /// // jmCalcTrajectory checks af here; a shaped Posicast axis's inner
    /// // generator, after the time.
    /// let calc = Checks::new(Entry::Calc, Profile::TylerA, 0.1, 0.0);
    /// assert_eq!(calc.axis0(1, &m).before_mode().unwrap_err().kind(), ErrorKind::AfNeedsTylerC);
    /// let posicast = Checks::new(Entry::Posicast, Profile::TylerA, 0.1, 0.0);
    /// assert!(posicast.axis0(1, &m.posicast(1.0, 0.0)).before_mode().is_ok());
    /// ```
    #[inline(always)]
    pub fn before_mode(&self) -> Result<(), Error> {
        if self.ok {
            return Ok(());
        }
        self.ordered_before_mode()
    }

    /// Step 2's checks one by one.
    fn ordered_before_mode(&self) -> Result<(), Error> {
        let c = &self.checks;
        let on0 = |e: Error| e.on_axis(0);
        early_checks(c.tyler_c, c.dt, self.m0).map_err(on0)?;
        if self.af_place() == AfPlace::BeforeMode {
            af_nonzero(c.tyler_c, c.tf, self.m0).map_err(on0)?;
        }
        finite_in_domain(c.dt, c.tf, self.m0).map_err(on0)?;
        limit_checks(c.smooth, self.m0).map_err(on0)
    }

    /// Step 3: the final-acceleration rule where it comes after the mode,
    /// and for `timing` a given time, the time (whose codes are Posicast's
    /// where axis 0 is shaped: Posicast with a period above 0, or a shaper).
    ///
    /// ```
    /// use jm_core::{problem::{Checks, Timing}, Entry, ErrorKind, Move, Profile};
    /// let c = Checks::new(Entry::Posicast, Profile::TylerA, 0.1, 0.0);
    /// // A shaped axis 0's inner generator checks af after the time.
    /// let m = Move::new(0.0, 1.0, 0.67, 0.2).final_accel(0.01).posicast(1.0, 0.0);
    /// let axis0 = c.axis0(1, &m);
    /// assert!(axis0.before_mode().is_ok());
    /// assert_eq!(axis0.after_mode(Timing::Fixed(4.55)).unwrap_err().kind(), ErrorKind::BadTime);
    /// assert_eq!(axis0.after_mode(Timing::Fixed(10.0)).unwrap_err().kind(), ErrorKind::AfNeedsTylerC);
    /// ```
    #[inline(always)]
    pub fn after_mode(&self, timing: Timing) -> Result<(), Error> {
        let c = &self.checks;
        let af = |place| {
            if !self.ok && self.af_place() == place {
                af_nonzero(c.tyler_c, c.tf, self.m0).map_err(|e| e.on_axis(0))
            } else {
                Ok(())
            }
        };
        af(AfPlace::BeforeTime)?;
        if let Timing::Fixed(t) = timing {
            steps(t, c.dt).map_err(|e| e.when_shaped(self.m0.is_shaped()))?;
        }
        af(AfPlace::AfterTime)
    }
}

/// `0` for a finite `x`, NaN for an infinite or NaN one: one subtraction,
/// where `x.is_finite()` compiles to a dozen integer instructions. So
/// `zero_if_finite(x) == 0.` is `x.is_finite()`, and a sum of them is 0
/// exactly when every term is finite.
#[inline(always)]
#[allow(clippy::eq_op)] // x - x is the point: 0, or NaN for a non-finite x
#[doc(hidden)]
pub fn zero_if_finite(x: f64) -> f64 {
    x - x
}

/// Whether one axis passes every check of the memo's order (its numbers,
/// E8 and the domain): exactly their conjunction, computed at once
/// and without a branch per value, so that good input (the usual case)
/// costs a few dozen instructions, and only bad input runs the checks in
/// the memo's order (which then find its first fault).
///
/// `|x|` is in the domain exactly when `|x| <= DOMAIN_MAX` (false for NaN)
/// and not `0 < |x| < DOMAIN_MIN`, which is [`in_domain`]. (It must be
/// given values in registers: read from a copy just stored, its wide loads
/// wait for the narrow stores.) A jerk limit is refused here (the profile,
/// which may step its acceleration, is not given), and left to the checks.
#[inline(always)]
#[doc(hidden)]
pub fn inputs_ok(tyler_c: bool, dt: f64, tf: f64, m: &Move) -> bool {
    // Without the profile, a jerk limit might be on TylerA or TylerAC:
    // taken as not smooth, so that a jerk limit is left to the checks.
    inputs_ok_on(tyler_c, false, dt, tf, m)
}

/// [`inputs_ok`] on a profile that is `smooth` or not (a jerk limit is
/// refused on one that is not): with the checks of the jerk and position
/// limits ([`limit_checks`]) too.
#[inline(always)]
pub(crate) fn inputs_ok_on(tyler_c: bool, smooth: bool, dt: f64, tf: f64, m: &Move) -> bool {
    let (period, zeta) = m.posicast_values();
    let all = [
        dt,
        tf,
        m.p0,
        m.v0,
        m.a0.unwrap_or(0.),
        m.pf,
        m.vf,
        m.af,
        m.v_max,
        m.a_max,
        period,
        zeta,
    ];
    let out = all.into_iter().fold(0, |bad, x| bad | outside_domain(x)) >> 63 != 0;
    let af_ok = if tyler_c {
        m.af.abs() < m.a_max
    } else {
        m.af.abs() <= m.a_max
    };
    !out & (dt > 0.)
        & (m.v_max > 0.)
        & (m.a_max > 0.)
        & ((m.v0.abs() <= m.v_max) | m.has_state())
        & (m.vf.abs() <= m.v_max)
        & af_ok
        & (period >= 0.)
        & (zeta >= 0.)
        & (tf != 0. || m.af == 0. || tyler_c)
        & m.j_max.is_none_or(|j| smooth & positive_finite(j))
        & m.p_limits.is_none_or(|(lo, hi)| {
            (lo <= hi) & (lo <= m.p0) & (m.p0 <= hi) & (lo <= m.pf) & (m.pf <= hi)
        })
}

/// The checks of a move's jerk and position limits, after the memo's
/// (which know nothing of them): a jerk limit is positive and finite, on a
/// profile whose acceleration is continuous (`smooth`); position limits
/// are ordered, `p_min <= p_max` (not NaN; one side may be infinite: a
/// bound on the other only), and hold the start and the target.
fn limit_checks(smooth: bool, m: &Move) -> Result<(), Error> {
    if let Some(j) = m.j_max {
        if !positive_finite(j) {
            return Err(Error::of(ErrorKind::BadJerkLimit, Field::JMax, j));
        }
        if !smooth {
            return Err(Error::new(ErrorKind::JerkUnbounded));
        }
    }
    if let Some((lo, hi)) = m.p_limits {
        if !(lo <= hi) {
            return Err(Error::new(ErrorKind::BadPositionLimits));
        }
        for (field, x) in [(Field::P0, m.p0), (Field::Pf, m.pf)] {
            if !(lo <= x && x <= hi) {
                return Err(Error::of(ErrorKind::BadPositionLimits, field, x));
            }
        }
    }
    Ok(())
}

/// `0 < x < ∞` (NaN is not). (Only bad input reaches the ordered checks;
/// good input passes [`inputs_ok`].)
#[inline(always)]
fn positive_finite(x: f64) -> bool {
    x > 0. && x < f64::INFINITY
}

/// E2–E7 (E22–E27) and, for Posicast, E28–E29: `dt`, `v_max`, `a_max`,
/// `v0`, `vf`, `af` (`>= a_max` refused for TylerC: its mean acceleration
/// would not be positive), `P`, `zeta`. (The caller names the axis.)
fn early_checks(tyler_c: bool, dt: f64, m: &Move) -> Result<(), Error> {
    use ErrorKind as K;
    if !positive_finite(dt) {
        return Err(Error::of(K::BadDt, Field::Dt, dt).global());
    }
    if !positive_finite(m.v_max) {
        return Err(Error::of(K::BadVMax, Field::VMax, m.v_max));
    }
    if !positive_finite(m.a_max) {
        return Err(Error::of(K::BadAMax, Field::AMax, m.a_max));
    }
    // A measured state may be above the limit (its domain is checked
    // later, with the other values).
    if !(m.v0.abs() <= m.v_max) && !m.has_state() {
        return Err(Error::of(K::V0TooBig, Field::V0, m.v0));
    }
    if !(m.vf.abs() <= m.v_max) {
        return Err(Error::of(K::VfTooBig, Field::Vf, m.vf));
    }
    let af_ok = if tyler_c {
        m.af.abs() < m.a_max
    } else {
        m.af.abs() <= m.a_max
    };
    if !af_ok {
        return Err(Error::of(K::AfTooBig, Field::Af, m.af));
    }
    if let Some(pc) = m.cancel.posicast() {
        if !(pc.mode.period >= 0. && pc.mode.period < f64::INFINITY) {
            return Err(Error::of(K::PosicastPeriod, Field::Period, pc.mode.period));
        }
        if !(pc.mode.zeta >= 0. && pc.mode.zeta < f64::INFINITY) {
            return Err(Error::of(K::PosicastDamping, Field::Zeta, pc.mode.zeta));
        }
    }
    Ok(())
}

/// E8: a final acceleration needs a moving target (`tf != 0`) or TylerC
/// (Posicast hands it to `jmCalcTrajectory`, whose code it keeps).
fn af_nonzero(tyler_c: bool, tf: f64, m: &Move) -> Result<(), Error> {
    if tf == 0. && m.af != 0. && !tyler_c {
        return Err(Error::of(ErrorKind::AfNeedsTylerC, Field::Af, m.af));
    }
    Ok(())
}

/// Finite positions and `tf`, and every value in the numeric domain, else
/// [`ErrorKind::OutOfDomain`] naming the first value that is not (in
/// [`out_of_domain`]'s order; `dt` and `tf` are no axis's).
fn finite_in_domain(dt: f64, tf: f64, m: &Move) -> Result<(), Error> {
    for (field, x) in [(Field::Dt, dt), (Field::Tf, tf)] {
        if !in_domain(x) {
            return Err(Error::of(ErrorKind::OutOfDomain, field, x).global());
        }
    }
    let (period, zeta) = m.posicast_values();
    for (field, x) in [
        (Field::P0, m.p0),
        (Field::V0, m.v0),
        (Field::A0, m.a0.unwrap_or(0.)),
        (Field::Pf, m.pf),
        (Field::Vf, m.vf),
        (Field::Af, m.af),
        (Field::VMax, m.v_max),
        (Field::AMax, m.a_max),
        (Field::Period, period),
        (Field::Zeta, zeta),
    ] {
        if !in_domain(x) {
            return Err(Error::of(ErrorKind::OutOfDomain, field, x));
        }
    }
    Ok(())
}

/// `n_T` for a specified total time: a positive whole multiple of `dt`
/// within [`T_MULTIPLE_EPS`] (or, for large multiples, within the rounding
/// of `k*dt/dt`: 4 ulps of `n`), else [`ErrorKind::BadTime`]; and small
/// enough for the C struct's `int`, else [`ErrorKind::TooBig`].
#[doc(hidden)]
pub fn steps(t_total: f64, dt: f64) -> Result<usize, Error> {
    let n = t_total / dt;
    let tol = T_MULTIPLE_EPS.max(4. * f64::EPSILON * n.abs());
    if !(t_total > 0. && n.is_finite() && (n - n.round()).abs() <= tol && n.round() >= 1.) {
        return Err(Error::of(ErrorKind::BadTime, Field::TTotal, t_total).global());
    }
    if n.round() > f64::from(i32::MAX) {
        return Err(Error::of(ErrorKind::TooBig, Field::TTotal, t_total).global());
    }
    Ok(n.round() as usize)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zero_if_finite_is_is_finite() {
        for x in [
            0.,
            -0.,
            1.,
            -1e308,
            f64::MAX,
            f64::MIN,
            f64::MIN_POSITIVE,
            5e-324,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
        ] {
            assert_eq!(zero_if_finite(x) == 0., x.is_finite(), "{x}");
        }
    }

    /// `in_domain` is the domain's definition, `|x| <= DOMAIN_MAX` and not
    /// `0 < |x| < DOMAIN_MIN`, at its ends, beside them and beyond.
    #[test]
    fn in_domain_is_the_definition() {
        let up = |x: f64| f64::from_bits(x.to_bits() + 1);
        let down = |x: f64| f64::from_bits(x.to_bits() - 1);
        for x in [
            0.,
            -0.,
            1.,
            DOMAIN_MIN,
            up(DOMAIN_MIN),
            down(DOMAIN_MIN),
            DOMAIN_MAX,
            up(DOMAIN_MAX),
            down(DOMAIN_MAX),
            5e-324,
            f64::MIN_POSITIVE,
            f64::MAX,
            f64::INFINITY,
            f64::NAN,
        ] {
            for x in [x, -x] {
                let a = x.abs();
                let want = a <= DOMAIN_MAX && !(a > 0. && a < DOMAIN_MIN);
                assert_eq!(in_domain(x), want, "{x:e}");
            }
        }
    }

    /// The ordered checks' verdict on one axis.
    fn ordered(tyler_c: bool, smooth: bool, dt: f64, tf: f64, m: &Move) -> bool {
        let c = Checks {
            entry: Entry::Calc,
            tyler_c,
            dt,
            tf,
            smooth,
        };
        c.ordered(0, m).is_ok()
    }

    /// `inputs_ok` is exactly the conjunction of the ordered checks, on
    /// every field drawn from the boundary values of each check (signed
    /// zeros, the domain's ends and the doubles beside them, the limits,
    /// infinities and NaN), with and without a jerk limit and position
    /// limits, 200,000 seeded combinations.
    #[test]
    fn the_quick_check_is_the_ordered_checks() {
        let up = |x: f64| f64::from_bits(x.to_bits() + 1);
        let down = |x: f64| f64::from_bits(x.to_bits() - 1);
        let specials = [
            0.,
            -0.,
            1.,
            -1.,
            0.2,
            0.67,
            -0.67,
            up(0.67),
            down(0.2),
            up(0.2),
            DOMAIN_MIN,
            down(DOMAIN_MIN),
            -DOMAIN_MIN,
            DOMAIN_MAX,
            up(DOMAIN_MAX),
            -DOMAIN_MAX,
            f64::MIN_POSITIVE,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
            -f64::NAN,
        ];
        let mut rng = crate::TestRng::new(8);
        let (mut agree_ok, mut agree_bad) = (0, 0);
        for _ in 0..200_000 {
            // Each field a special value or a plain one, so that a single
            // fault is common.
            let mut pick = |plain: f64| {
                if rng.chance(0.7) {
                    plain
                } else {
                    specials[rng.below(specials.len())]
                }
            };
            let (dt, tf) = (pick(0.1), pick(0.));
            let mut m = Move::new(pick(0.), pick(1.), pick(0.67), pick(0.2))
                .velocities(pick(0.1), pick(-0.1));
            m.af = pick(0.);
            let pc = Posicast::new(Mode::new(pick(1.), pick(0.05)));
            let (with_pc, tyler_c) = (pick(1.) > 0.5, pick(0.) > 0.5);
            if with_pc {
                m.cancel = Cancel::Posicast(pc);
            }
            // A jerk limit and position limits on most moves, drawn like
            // the rest (the limits a unit beyond p0 and pf, or a special
            // value), and a profile that is smooth or not.
            let smooth = pick(1.) > 0.5;
            if pick(1.) > 0.5 {
                m.j_max = Some(pick(0.3));
            }
            if pick(1.) > 0.5 {
                let (lo, hi) = (m.p0.min(m.pf), m.p0.max(m.pf));
                m.p_limits = Some((pick(lo - 1.), pick(hi + 1.)));
            }
            let want = ordered(tyler_c, smooth, dt, tf, &m);
            assert_eq!(
                inputs_ok_on(tyler_c, smooth, dt, tf, &m),
                want,
                "{tyler_c} {smooth} {dt} {tf} {m:?}"
            );
            if want {
                agree_ok += 1;
            } else {
                agree_bad += 1;
            }
        }
        // Both verdicts well represented.
        assert!(
            agree_ok > 10_000 && agree_bad > 10_000,
            "{agree_ok} {agree_bad}"
        );
    }
}
