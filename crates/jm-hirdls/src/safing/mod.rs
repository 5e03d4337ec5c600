//! Safing (Ames 1998, Eqs. 4–9): from any state, to rest at the
//! safe angle as quickly as the safing acceleration allows.
//!
//! Per axis, from `(thi, wi)` with `ax` the safing acceleration divided by the
//! profile's peak factor (so the profile's peak stays within it):
//! - case 3 (moving toward the safe angle, able to stop in time:
//!   `wi*(ths - thi) > 0` and `wi²/(2ax) < |ths - thi|`):
//!   `thx = thi - sign(wi)*wi²/(2ax)`, half-interval `h = sqrt(|ths - thx|/ax)`;
//! - cases 1 (moving away) and 2 (too fast), and the borderlines (at rest,
//!   at the safe angle, exactly the right speed):
//!   `thx = thi + sign(wi)*wi²/(2ax)`, `h = |wi|/ax + sqrt(|ths - thx|/ax)`.
//!
//! The interval is `2*max(h)` over the axes (symmetric half-intervals; the
//! slower axis sets it), then Eqs. 1–3 from `(thi, wi)` to `(ths, 0)`.
//!
//! Speed: the extreme rate of such an interval is `|wi|` or the mid-point
//! rate `w_m = 2*D/dt - wi/2` (`D = ths - thi`). When it passes `rate_max`,
//! the interval is lengthened to the shortest that meets the limit, which is
//! closed form, `dt >= 2|D|/(rate_max + sign(D)*wi/2)`, but never beyond 10
//! times the first interval (the memo's bound). When even that cannot meet
//! the limit (or `|wi|` itself is above it), the plan says so.
//!
//! This module holds what a plan is ([`SafingPlan`], each axis's
//! [`AxisSafing`] and its [`Pieces`]) and how a plan is read (its duration,
//! its state at any time, its table); the planner is in `plan.rs`, the JSON
//! in `json.rs` (feature `json`).

#[cfg(feature = "json")]
mod json;
mod plan;
#[cfg(test)]
mod tests;

use crate::config::AxisConfig;
use crate::estop::EStop;
use crate::interp::{AccelProfile, AxisState, Half, MirrorAxis, Motion};
use crate::table::{Entry, MirrorState, ScanTable};

/// The rate at which the look-ahead e-stop watches a safing plan that would
/// pass a limit (the flight software's servo rate is not in the
/// configuration; 1 kHz is finer than any HIRDLS half-interval).
pub const SAFING_MONITOR_HZ: f64 = 1000.;

/// One piece of an axis's safing motion: `duration` at mean acceleration
/// `accel`, shaped by the plan's [`AccelProfile`] (constant pieces for the
/// constant profile and for the e-stop's braking).
///
/// ```
/// let p = jm_hirdls::Piece { duration: 0.5, accel: -2.0 };
/// assert_eq!(p.duration * p.accel, -1.0); // the rate it changes by
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Piece {
    /// Length of the piece.
    pub duration: f64,
    /// Mean acceleration over it.
    pub accel: f64,
}

/// Up to three pieces, in order, from the plan's start until the axis rests.
///
/// ```
/// use jm_hirdls::{AccelProfile, Config, MirrorState, SafingPlan};
/// let p = SafingPlan::from_state(MirrorState { az: 1000.0, ..Default::default() }, 0.0, &Config::example().check().unwrap(), AccelProfile::Constant).unwrap();
/// assert_eq!(p.az.pieces.as_slice().len(), 2); // the memo's two half-intervals
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Pieces {
    p: [Piece; 3],
    len: usize,
}

impl Pieces {
    /// The pieces.
    ///
    /// ```
    /// assert!(jm_hirdls::Pieces::default().as_slice().is_empty());
    /// ```
    #[must_use]
    pub fn as_slice(&self) -> &[Piece] {
        &self.p[..self.len]
    }

    fn of(pieces: &[Piece]) -> Pieces {
        let mut out = Pieces::default();
        for &q in pieces.iter().filter(|q| q.duration > 0.).take(3) {
            out.p[out.len] = q;
            out.len += 1;
        }
        out
    }

    /// The halves (start angle and rate chained piece to piece) from
    /// `(th, w)` at time 0.
    fn halves(&self, th: f64, w: f64) -> impl Iterator<Item = Half> + '_ {
        let mut cur = (0., th, w);
        self.as_slice().iter().map(move |q| {
            let h = Half {
                t0: cur.0,
                th: cur.1,
                w: cur.2,
                a: q.accel,
                h: q.duration,
            };
            let (th1, w1) = h.end();
            cur = (cur.0 + q.duration, th1, w1);
            h
        })
    }

    /// Total duration: when the axis comes to rest, from the plan's start.
    ///
    /// ```
    /// use jm_hirdls::{AccelProfile, Config, MirrorState, SafingPlan};
    /// let p = SafingPlan::from_state(MirrorState { az: 1000.0, ..Default::default() }, 0.0, &Config::example().check().unwrap(), AccelProfile::Constant).unwrap();
    /// assert_eq!(p.az.pieces.duration(), p.interval);
    /// ```
    #[must_use]
    pub fn duration(&self) -> f64 {
        self.as_slice().iter().map(|q| q.duration).sum()
    }
}

/// The lowest and highest angle an axis reaches over a plan, turning points
/// inside a piece included.
///
/// ```
/// let t = jm_hirdls::Travel { min: -10.0, max: 5.0 };
/// assert!(t.min <= t.max);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Travel {
    /// Lowest angle.
    pub min: f64,
    /// Highest angle.
    pub max: f64,
}

impl Travel {
    /// The travel of pieces from `(th, w)` under `profile`.
    fn of(pieces: &Pieces, th: f64, w: f64, profile: AccelProfile) -> Travel {
        let mut t = Travel { min: th, max: th };
        let mut see = |x: f64| {
            t.min = t.min.min(x);
            t.max = t.max.max(x);
        };
        for h in pieces.halves(th, w) {
            see(h.end().0);
            if let Some(s) = h.turn(profile) {
                see(h.at(profile, s).angle);
            }
        }
        t
    }

    /// Whether it stays within `[min, max]` of the axis
    /// ([`AxisConfig::within`], as the e-stop monitor judges it).
    fn inside(&self, c: &AxisConfig) -> bool {
        c.within(self.min) && c.within(self.max)
    }
}

/// How a safing plan was made.
///
/// ```
/// use jm_hirdls::{AccelProfile, Config, MirrorState, SafingMethod, SafingPlan};
/// let p = SafingPlan::from_state(MirrorState::default(), 0.0, &Config::example().check().unwrap(), AccelProfile::Constant).unwrap();
/// assert_eq!(p.method, SafingMethod::Memo);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum SafingMethod {
    /// The memo's Eqs. 4–9: two equal half-intervals (lengthened for the
    /// rate limit where needed, [`SafingPlan::extended`]).
    Memo,
    /// The memo's two half-intervals at a longer interval, the shortest
    /// found that keeps both axes inside their limits.
    Retimed,
    /// Each axis brakes to rest at `alpha_x` first (where that would pass a
    /// limit: at the smaller of `accel_max` and `alpha_E`), then moves from
    /// rest to the safe angle (within `alpha_x` and `rate_max`).
    BrakeFirst,
    /// No plan found stays inside the limits: the memo's plan runs and the
    /// look-ahead e-stop (Eq. 10) brakes it ([`SafingPlan::estop`]).
    EStop,
}

impl SafingMethod {
    /// The name `jm scan safe` prints: `memo`, `retimed`, `brake-first`,
    /// `estop`.
    ///
    /// ```
    /// assert_eq!(jm_hirdls::SafingMethod::BrakeFirst.name(), "brake-first");
    /// ```
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            SafingMethod::Memo => "memo",
            SafingMethod::Retimed => "retimed",
            SafingMethod::BrakeFirst => "brake-first",
            SafingMethod::EStop => "estop",
        }
    }
}

/// When a safing command that arrives during a scan starts: the memo's
/// three alternatives ("to be considered prior to coding").
///
/// ```
/// use jm_hirdls::{AccelProfile, Config, Motion, SafingPlan, SafingStart, ScanTable};
/// let c = Config::example().check().unwrap();
/// let t = ScanTable::from_csv(c.initial, "dt,az,el,az_rate,el_rate\n1,1000,0,0,0\n").unwrap();
/// let m = Motion::new(&t, AccelProfile::Constant); // 4,000 urad/s^2 in the first half
/// let at = |start| SafingPlan::when(&m, 0.3, &c, start).unwrap().start_time;
/// assert_eq!(at(SafingStart::Immediately), 0.3);
/// assert_eq!(at(SafingStart::FinishHalf), 0.5);
/// assert_eq!(at(SafingStart::Threshold(1000.0)), 0.5); // |accel| 4000 is above it
/// assert_eq!(at(SafingStart::Threshold(5000.0)), 0.3); // below it: at once
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum SafingStart {
    /// Alternative (1): start moving toward the safe position at once.
    Immediately,
    /// Alternative (2), the memo's release version: finish the motion in
    /// progress to the next half-interval boundary, then safe from there
    /// (it avoids a jerk).
    FinishHalf,
    /// Alternative (3): finish the half-interval as (2) when the magnitude
    /// of the commanded acceleration, on either axis at the command time,
    /// is above this threshold; otherwise start at once as (1). A jerk is
    /// a jump of acceleration, so a small acceleration costs little to
    /// leave. The threshold must be finite and not negative.
    Threshold(f64),
}

/// The memo's case of one axis's safing (Eqs. 4–9), by where the axis is
/// going: [`SafingCase::number`] is the memo's number (C: `az_case`,
/// `el_case`; JSON: `"case"`).
///
/// ```
/// use jm_hirdls::{AccelProfile, Config, MirrorState, SafingCase, SafingPlan};
/// let c = Config::example().check().unwrap();
/// // Moving toward the safe angle 0, slowly enough to stop in time.
/// let s = MirrorState { az: 2000.0, az_rate: -300.0, ..Default::default() };
/// let p = SafingPlan::from_state(s, 0.0, &c, AccelProfile::Constant)?;
/// assert_eq!(p.az.case, SafingCase::StopsInTime);
/// assert_eq!(p.az.case.number(), 3);
/// # Ok::<(), jm_hirdls::InputError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum SafingCase {
    /// Case 1: moving away from the safe angle.
    MovingAway = 1,
    /// Case 2: moving toward it too fast to stop in time (also: at the safe
    /// angle while moving, or exactly the right speed).
    TooFast = 2,
    /// Case 3: moving toward it, able to stop in time (also: at rest).
    StopsInTime = 3,
}

impl SafingCase {
    /// The memo's number of the case: 1, 2 or 3.
    ///
    /// ```
    /// use jm_hirdls::SafingCase;
    /// assert_eq!([SafingCase::MovingAway, SafingCase::TooFast].map(SafingCase::number), [1, 2]);
    /// ```
    #[must_use]
    pub const fn number(self) -> u8 {
        self as u8
    }
}

/// How one axis is safed.
///
/// ```
/// use jm_hirdls::{AccelProfile, Config, MirrorState, SafingPlan};
/// // At rest away from the safe angle: accelerate toward it, then brake.
/// let p = SafingPlan::from_state(MirrorState { az: 1000.0, ..Default::default() }, 0.0, &Config::example().check().unwrap(), AccelProfile::Constant)?;
/// let az = p.az;
/// assert!(az.accel_first * az.accel_second < 0.0);
/// assert_eq!(az.pieces.as_slice().len(), 2);
/// # Ok::<(), jm_hirdls::InputError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct AxisSafing {
    /// The memo's case: moving away, too fast to stop in time, or able to.
    pub case: SafingCase,
    /// This axis's own half-interval `h` (Eqs. 4–8).
    pub half: f64,
    /// Mean acceleration of the first half of the chosen interval (Eq. 2).
    pub accel_first: f64,
    /// Mean acceleration of the second half (Eq. 3).
    pub accel_second: f64,
    /// The motion the plan commands, from its start until the axis rests
    /// at the safe angle (for [`SafingMethod::EStop`]: the memo's plan,
    /// which the e-stop interrupts).
    pub pieces: Pieces,
    /// The angles those pieces reach.
    pub travel: Travel,
}

/// A safing motion: from `start` at `start_time` to rest at the safe angles
/// after `interval`.
///
/// ```
/// use jm_hirdls::{AccelProfile, Config, MirrorState, SafingPlan};
/// let c = Config::example().check().unwrap();
/// let p = SafingPlan::from_state(MirrorState { az: 1000.0, ..Default::default() }, 0.0, &c, AccelProfile::Constant).unwrap();
/// let end = p.eval(p.start_time + p.interval);
/// assert!((end.0.angle - c.az.safe).abs() < 1e-9 && end.0.rate.abs() < 1e-9);
/// ```
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct SafingPlan {
    /// When safing starts (the next half-interval boundary after the
    /// command, or the command time for a plain state).
    pub start_time: f64,
    /// The state safing starts from.
    pub start: MirrorState,
    /// The interval `dt` (0 when already at rest at the safe angles).
    pub interval: f64,
    /// Azimuth.
    pub az: AxisSafing,
    /// Elevation.
    pub el: AxisSafing,
    /// The interval was lengthened to meet the rate limit.
    pub extended: bool,
    /// The peak |rate| is within `rate_max` on both axes.
    pub speed_limit_met: bool,
    /// How the plan was made.
    pub method: SafingMethod,
    /// Both axes stay within `[min, max]` for the whole plan (for
    /// [`SafingMethod::EStop`]: both come to rest inside them), judged as
    /// the e-stop monitor judges them ([`AxisConfig::within`]): a plan
    /// with this set that meets the rate limit is never braked by the
    /// look-ahead [`Monitor`](crate::Monitor).
    pub within_limits: bool,
    /// The axis and the limit the memo's plan would pass, if it would.
    pub limit_passed: Option<(MirrorAxis, f64)>,
    /// The e-stop that takes over ([`SafingMethod::EStop`] only), on the
    /// plan's clock (its `time` counts from `start_time`).
    pub estop: Option<EStop>,
    profile: AccelProfile,
    /// The safe angles `(az, el)` the plan ends at.
    safe: (f64, f64),
}

impl SafingPlan {
    /// When the last axis comes to rest, counted from `start_time` (for an
    /// e-stop: when both have braked to rest).
    ///
    /// ```
    /// use jm_hirdls::{AccelProfile, Config, MirrorState, SafingPlan};
    /// let p = SafingPlan::from_state(MirrorState { az: 10.0, ..Default::default() }, 0.0, &Config::example().check().unwrap(), AccelProfile::Constant).unwrap();
    /// assert_eq!(p.duration(), p.interval);
    /// ```
    #[must_use]
    pub fn duration(&self) -> f64 {
        match &self.estop {
            Some(e) => e.az.stop_time.max(e.el.stop_time),
            None => self.az.pieces.duration().max(self.el.pieces.duration()),
        }
    }

    /// How long the commanded motion lasts from `start_time` (the interval,
    /// or the longer axis's pieces; for [`SafingMethod::EStop`] the memo's
    /// plan that the e-stop interrupts, which [`Self::duration`] does not
    /// count).
    ///
    /// ```
    /// use jm_hirdls::{AccelProfile, Config, MirrorState, SafingPlan};
    /// let p = SafingPlan::from_state(MirrorState { az: 10.0, ..Default::default() }, 0.0, &Config::example().check().unwrap(), AccelProfile::Constant).unwrap();
    /// assert_eq!(p.commanded_duration(), p.interval);
    /// ```
    #[must_use]
    pub fn commanded_duration(&self) -> f64 {
        self.interval
            .max(self.az.pieces.duration())
            .max(self.el.pieces.duration())
    }

    /// The safing motion as a scan table from the start state: one entry to
    /// the safe angles at rest (none when already there). A
    /// [`SafingMethod::BrakeFirst`] plan has no such table (its axes have
    /// pieces of their own lengths): `None`. For [`SafingMethod::EStop`] it
    /// is the memo's plan that the e-stop interrupts.
    ///
    /// ```
    /// use jm_hirdls::{AccelProfile, Config, MirrorState, SafingPlan};
    /// let c = Config::example().check().unwrap();
    /// let p = SafingPlan::from_state(MirrorState { el: -2000.0, ..Default::default() }, 0.0, &c, AccelProfile::Versine).unwrap();
    /// assert_eq!(p.table().unwrap().entries().len(), 1);
    /// ```
    #[must_use]
    pub fn table(&self) -> Option<ScanTable> {
        if self.method == SafingMethod::BrakeFirst {
            return None;
        }
        let entries = if self.interval > 0. {
            vec![Entry {
                dt: self.interval,
                az: self.safe.0,
                el: self.safe.1,
                az_rate: 0.,
                el_rate: 0.,
            }]
        } else {
            Vec::new()
        };
        Some(ScanTable::trusted(self.start, entries))
    }

    /// The motion of [`Self::table`], on a clock that starts at
    /// `start_time`.
    ///
    /// ```
    /// use jm_hirdls::{AccelProfile, Config, MirrorState, SafingPlan};
    /// let p = SafingPlan::from_state(MirrorState { az: 10.0, ..Default::default() }, 0.0, &Config::example().check().unwrap(), AccelProfile::Constant).unwrap();
    /// assert_eq!(p.motion().unwrap().duration(), p.interval);
    /// ```
    #[must_use]
    pub fn motion(&self) -> Option<Motion> {
        Some(Motion::new(&self.table()?, self.profile))
    }

    /// The profile that shapes the plan's pieces.
    ///
    /// ```
    /// use jm_hirdls::{AccelProfile, Config, MirrorState, SafingPlan};
    /// let p = SafingPlan::from_state(MirrorState::default(), 0.0, &Config::example().check().unwrap(), AccelProfile::Versine).unwrap();
    /// assert_eq!(p.profile(), AccelProfile::Versine);
    /// ```
    #[must_use]
    pub fn profile(&self) -> AccelProfile {
        self.profile
    }

    /// Both axes at time `t` (of the same clock as `start_time`): the state
    /// at the start before it, the plan's pieces (until the e-stop, if it
    /// takes over, then its braking at `alpha_E`), then rest.
    ///
    /// ```
    /// use jm_hirdls::{AccelProfile, Config, MirrorState, SafingPlan};
    /// let c = Config::example().check().unwrap();
    /// let p = SafingPlan::from_state(MirrorState { az: 500.0, ..Default::default() }, 2.0, &c, AccelProfile::SineBell).unwrap();
    /// assert_eq!(p.eval(1.0).0.angle, 500.0);
    /// ```
    #[must_use]
    pub fn eval(&self, t: f64) -> (AxisState, AxisState) {
        let s = (t - self.start_time).max(0.);
        if let Some(e) = &self.estop {
            if s >= e.time {
                return (e.az.at(e.time, s), e.el.at(e.time, s));
            }
        }
        self.commanded(t)
    }

    /// Both axes at time `t` as the plan commands them, with no e-stop: the
    /// start state before `start_time`, the pieces, then rest (for
    /// [`SafingMethod::EStop`], the memo's plan that the e-stop
    /// interrupts; [`Self::eval`] follows the braking instead).
    ///
    /// ```
    /// use jm_hirdls::{AccelProfile, Config, MirrorState, SafingMethod, SafingPlan};
    /// let c = Config::example().check().unwrap();
    /// // Too fast to stop inside even at alpha_E: the e-stop brakes at once.
    /// let p = SafingPlan::from_state(MirrorState { az: 49_000.0, az_rate: 20_000.0, ..Default::default() }, 0.0, &c, AccelProfile::Constant).unwrap();
    /// assert_eq!(p.method, SafingMethod::EStop);
    /// let late = p.start_time + p.interval.max(p.duration());
    /// assert!((p.commanded(late).0.angle - c.az.safe).abs() < 1e-6);
    /// assert_eq!(p.eval(late).0.angle, p.estop.unwrap().az.stop_angle);
    /// ```
    #[must_use]
    pub fn commanded(&self, t: f64) -> (AxisState, AxisState) {
        let s = (t - self.start_time).max(0.);
        (
            pieces_at(
                &self.az.pieces,
                self.start.az,
                self.start.az_rate,
                s,
                self.profile,
            ),
            pieces_at(
                &self.el.pieces,
                self.start.el,
                self.start.el_rate,
                s,
                self.profile,
            ),
        )
    }
}

/// An axis `s` after the start of its pieces; at rest after the last.
fn pieces_at(p: &Pieces, th: f64, w: f64, s: f64, profile: AccelProfile) -> AxisState {
    let mut end = (th, w);
    for h in p.halves(th, w) {
        if s < h.t0 + h.h {
            return h.at(profile, s - h.t0);
        }
        end = h.end();
    }
    AxisState {
        angle: end.0,
        rate: if p.as_slice().is_empty() { w } else { 0. },
        accel: 0.,
    }
}
