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

use super::config::{AxisConfig, CheckedConfig, Config};
use super::estop::{EStop, Monitor};
use super::interp::{AccelProfile, AxisState, Half, MirrorAxis, Motion, Segment};
use super::table::{Entry, MirrorState, ScanTable};
#[cfg(feature = "json")]
use jm_core::json::num;
#[cfg(feature = "json")]
use serde_json::{json, Value};

/// The rate at which the look-ahead e-stop watches a safing plan that would
/// pass a limit (the flight software's servo rate is not in the
/// configuration; 1 kHz is finer than any HIRDLS half-interval).
pub const SAFING_MONITOR_HZ: f64 = 1000.;

/// Retimed plans are looked for on this many intervals between the memo's
/// (or the rate limit's) and 10 times the memo's, spaced geometrically.
const RETIME_STEPS: usize = 400;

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
    /// look-ahead [`Monitor`].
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

/// The brake-first plan's harder braking: `accel_max` capped at `alpha_E`,
/// never below `alpha_x`.
fn hard_brake(c: &AxisConfig) -> f64 {
    c.accel_max.min(c.emergency_accel).max(c.safing_accel)
}

/// Eqs. 4–9 for one axis: the case and the half-interval.
fn axis_half(thi: f64, wi: f64, ths: f64, ax: f64) -> (SafingCase, f64) {
    let d = ths - thi;
    let stop = wi * wi / (2. * ax);
    if wi * d > 0. && stop < d.abs() {
        let thx = thi - wi.signum() * stop;
        (SafingCase::StopsInTime, ((ths - thx).abs() / ax).sqrt())
    } else {
        let thx = if wi == 0. {
            thi
        } else {
            thi + wi.signum() * stop
        };
        let case = if wi == 0. {
            SafingCase::StopsInTime
        } else if wi * d < 0. {
            SafingCase::MovingAway
        } else {
            SafingCase::TooFast
        };
        (case, wi.abs() / ax + ((ths - thx).abs() / ax).sqrt())
    }
}

/// The shortest interval whose mid-point rate is within `r`, from rate `wi`
/// over distance `d` (0 when any interval will do).
fn speed_interval(d: f64, wi: f64, r: f64) -> f64 {
    if d == 0. {
        return 0.;
    }
    let denom = r + d.signum() * wi / 2.;
    if denom > 0. {
        2. * d.abs() / denom
    } else {
        f64::INFINITY
    }
}

/// One safing request, its inputs already checked: the planners below
/// share it.
#[derive(Clone, Copy)]
struct Request<'c> {
    start: MirrorState,
    t0: f64,
    cfg: &'c Config,
    profile: AccelProfile,
}

impl<'c> Request<'c> {
    /// The memo's plan, and (`replan`) the limit-safe choice where it would
    /// pass a limit. Inputs already checked.
    fn plan(&self, replan: bool) -> SafingPlan {
        let Request { cfg, profile, .. } = *self;
        let axes = self.axes();
        let halves =
            axes.map(|(th, w, c)| axis_half(th, w, c.safe, c.safing_accel / profile.peak_factor()));
        let base = 2. * halves[0].1.max(halves[1].1);
        let needed = axes
            .iter()
            .map(|(th, w, c)| speed_interval(c.safe - th, *w, c.rate_max))
            .fold(0., f64::max);
        let rates_ok = axes.iter().all(|(_, w, c)| w.abs() <= c.rate_max);
        let (interval, extended, met) = if needed <= base || base == 0. {
            (base, false, rates_ok && (needed <= base))
        } else if needed <= 10. * base {
            (needed, true, rates_ok)
        } else {
            (10. * base, true, false)
        };
        let memo = self.two_halves(halves, interval, extended, met);
        if memo.within_limits || !replan {
            return memo;
        }
        // The memo's plan would pass a limit: the shortest of the other plans
        // that stays inside, preferring one that also meets the rate limit.
        let retimed = (base > 0.)
            .then(|| {
                let lo = base.max(needed.min(10. * base));
                let ratio = (10. * base / lo).max(1.);
                (1..=RETIME_STEPS).find_map(|k| {
                    let dt = lo * ratio.powf(k as f64 / RETIME_STEPS as f64);
                    let p = self.two_halves(halves, dt, true, rates_ok && dt >= needed);
                    p.within_limits.then_some(p)
                })
            })
            .flatten()
            .map(|mut p| {
                p.method = SafingMethod::Retimed;
                p.limit_passed = memo.limit_passed;
                p
            });
        // Braking at alpha_x first; failing that, harder (up to alpha_E).
        let brake = |hard: bool| {
            let mut p = self.brake_first(hard);
            p.limit_passed = memo.limit_passed;
            p
        };
        let soft = brake(false);
        let hard = (!soft.within_limits).then(|| brake(true));
        let best = [retimed, Some(soft), hard]
            .into_iter()
            .flatten()
            .filter(|p| p.within_limits)
            .min_by(|a, b| {
                (!a.speed_limit_met, a.duration())
                    .partial_cmp(&(!b.speed_limit_met, b.duration()))
                    .unwrap_or(std::cmp::Ordering::Equal)
            });
        if let Some(p) = best {
            return p;
        }
        // Nothing stays inside: the memo's plan runs and the e-stop brakes it.
        // At 1 kHz, or coarser for a plan so long that 1 kHz would pass
        // MAX_SAMPLES (only far outside any real configuration).
        let span = memo.commanded_duration();
        let hz =
            SAFING_MONITOR_HZ.min(super::MAX_SAMPLES as f64 / 2. / span.max(f64::MIN_POSITIVE));
        let estop = Monitor::LookAhead.watch_plan(&memo, cfg, hz);
        SafingPlan {
            method: SafingMethod::EStop,
            within_limits: estop.is_some_and(|e| e.inside(cfg)),
            estop,
            ..memo
        }
    }

    /// Each axis's `(angle, rate, config)` at the start.
    fn axes(&self) -> [(f64, f64, &'c AxisConfig); 2] {
        let (start, cfg) = (&self.start, self.cfg);
        [
            (start.az, start.az_rate, &cfg.az),
            (start.el, start.el_rate, &cfg.el),
        ]
    }

    /// The memo's plan shape, two equal halves of `interval / 2` from the
    /// start to rest at the safe angles, with its pieces and travel.
    fn two_halves(
        &self,
        halves: [(SafingCase, f64); 2],
        interval: f64,
        extended: bool,
        met: bool,
    ) -> SafingPlan {
        let profile = self.profile;
        let axes = self.axes();
        let axis = |i: usize| {
            let (th, w, c) = axes[i];
            let (a_f, a_s) = if interval > 0. {
                let s = Segment::new(0., interval, th, w, c.safe, 0.);
                (s.a_first, s.a_second)
            } else {
                (0., 0.)
            };
            let h = interval / 2.;
            let pieces = Pieces::of(&[
                Piece {
                    duration: h,
                    accel: a_f,
                },
                Piece {
                    duration: h,
                    accel: a_s,
                },
            ]);
            AxisSafing {
                case: halves[i].0,
                half: halves[i].1,
                accel_first: a_f,
                accel_second: a_s,
                pieces,
                travel: Travel::of(&pieces, th, w, profile),
            }
        };
        let timing = (interval, extended, met);
        self.assemble([axis(0), axis(1)], SafingMethod::Memo, timing)
    }

    /// Each axis brakes to rest at `alpha_x` (`hard`: at the smaller of
    /// `accel_max` and `alpha_E`, if more than `alpha_x`), then moves from
    /// rest to the safe angle in two equal halves within `alpha_x` and
    /// `rate_max`. Braking harder than `alpha_E` would gain nothing: a state
    /// that cannot stop inside at `alpha_E` sets off the e-stop at once,
    /// and a plan that brakes harder near a limit would set it off too.
    fn brake_first(&self, hard: bool) -> SafingPlan {
        let profile = self.profile;
        let axes = self.axes();
        let axis = |i: usize| {
            let (th, w, c) = axes[i];
            let ax = c.safing_accel / profile.peak_factor();
            let ab = if hard {
                hard_brake(c) / profile.peak_factor()
            } else {
                ax
            };
            let t_b = w.abs() / ab;
            // (f64::signum(0.0) is 1: at rest there is no braking.)
            let brake = if w == 0. { 0. } else { -w.signum() * ab };
            let stop = th + w * t_b / 2.;
            let d = c.safe - stop;
            let h = (d.abs() / ax).sqrt().max(d.abs() / c.rate_max);
            let a2 = if h > 0. { d / (h * h) } else { 0. };
            let pieces = Pieces::of(&[
                Piece {
                    duration: t_b,
                    accel: brake,
                },
                Piece {
                    duration: h,
                    accel: a2,
                },
                Piece {
                    duration: h,
                    accel: 0. - a2,
                },
            ]);
            AxisSafing {
                case: axis_half(th, w, c.safe, ax).0,
                half: t_b + h,
                accel_first: brake,
                accel_second: 0. - a2,
                pieces,
                travel: Travel::of(&pieces, th, w, profile),
            }
        };
        let [az, el] = [axis(0), axis(1)];
        let interval = az.pieces.duration().max(el.pieces.duration());
        let met = axes.iter().all(|(_, w, c)| w.abs() <= c.rate_max);
        self.assemble([az, el], SafingMethod::BrakeFirst, (interval, false, met))
    }

    fn assemble(
        &self,
        [az, el]: [AxisSafing; 2],
        method: SafingMethod,
        (interval, extended, met): (f64, bool, bool),
    ) -> SafingPlan {
        let Request {
            start,
            t0,
            cfg,
            profile,
        } = *self;
        let passed = |a: &AxisSafing, c: &AxisConfig| {
            c.limit_passed(a.travel.max)
                .filter(|&l| l == c.max)
                .or_else(|| c.limit_passed(a.travel.min).filter(|&l| l == c.min))
        };
        let limit_passed = passed(&az, &cfg.az)
            .map(|l| (MirrorAxis::Az, l))
            .or_else(|| passed(&el, &cfg.el).map(|l| (MirrorAxis::El, l)));
        SafingPlan {
            start_time: t0,
            start,
            interval,
            within_limits: az.travel.inside(&cfg.az) && el.travel.inside(&cfg.el),
            limit_passed,
            az,
            el,
            extended,
            speed_limit_met: met,
            method,
            estop: None,
            profile,
            safe: (cfg.az.safe, cfg.el.safe),
        }
    }
}

impl SafingPlan {
    /// Safes from a given state at time `t0` (the command is obeyed at once).
    /// A state or time that is not finite, or an unusable configuration
    /// ([`Config::check`]), is an error.
    ///
    /// ```
    /// use jm_hirdls::{AccelProfile, Config, MirrorState, SafingPlan};
    /// let c = Config::example().check().unwrap();
    /// let s = MirrorState { az: 2000.0, az_rate: 3000.0, ..Default::default() };
    /// let p = SafingPlan::from_state(s, 0.0, &c, AccelProfile::Constant).unwrap();
    /// assert_eq!(p.az.case.number(), 1); // moving away from the safe angle 0
    /// ```
    pub fn from_state(
        start: MirrorState,
        t0: f64,
        cfg: &CheckedConfig,
        profile: AccelProfile,
    ) -> Result<SafingPlan, super::InputError> {
        Self::checked(start, t0, cfg, profile, true)
    }

    /// The memo's own plan from this plan's start (its state, time and
    /// profile), as the 1999 release code would command it: Eqs. 4–9 and the
    /// rate limit's lengthening (up to 10x), with no replanning for the
    /// position limits ([`SafingMethod::Memo`] always; `within_limits` and
    /// `limit_passed` still say whether it passes one, and
    /// [`Monitor::run_plan`] finds the e-stop that would brake it). `cfg` is
    /// the configuration this plan was made with.
    ///
    /// ```
    /// use jm_hirdls::{AccelProfile, Config, MirrorState, SafingMethod, SafingPlan};
    /// let c = Config::example().check()?;
    /// let s = MirrorState { az: 40_000.0, az_rate: 20_000.0, ..Default::default() };
    /// let jm_plan = SafingPlan::from_state(s, 0.0, &c, AccelProfile::Constant)?;
    /// let p = jm_plan.memo(&c)?;
    /// assert_eq!((p.method, p.start, p.start_time), (SafingMethod::Memo, s, 0.0));
    /// assert!(!p.within_limits && jm_plan.within_limits); // it would pass az max = 50,000
    /// # Ok::<(), jm_hirdls::InputError>(())
    /// ```
    pub fn memo(&self, cfg: &CheckedConfig) -> Result<SafingPlan, super::InputError> {
        Self::checked(self.start, self.start_time, cfg, self.profile(), false)
    }

    /// [`Self::plan`] after checking its inputs, and only if it is finite.
    fn checked(
        start: MirrorState,
        t0: f64,
        cfg: &CheckedConfig,
        profile: AccelProfile,
        replan: bool,
    ) -> Result<SafingPlan, super::InputError> {
        start.check("state ")?;
        super::error::finite("", &[("t0", t0)])?;
        let request = Request {
            start,
            t0,
            cfg,
            profile,
        };
        request.plan(replan).finite()
    }

    /// The plan, if every number in it is finite; else an error (inside
    /// the numeric domain a plan's products of three inputs can still
    /// overflow: never report that as a plan).
    fn finite(self) -> Result<SafingPlan, super::InputError> {
        let mut all = vec![self.interval, self.duration()];
        for a in [&self.az, &self.el] {
            all.extend([
                a.half,
                a.accel_first,
                a.accel_second,
                a.travel.min,
                a.travel.max,
            ]);
            all.extend(
                a.pieces
                    .as_slice()
                    .iter()
                    .flat_map(|q| [q.duration, q.accel]),
            );
        }
        if let Some(e) = &self.estop {
            for b in [&e.az, &e.el] {
                all.extend([
                    b.from.angle,
                    b.from.rate,
                    b.accel,
                    b.stop_time,
                    b.stop_angle,
                ]);
            }
        }
        if all.iter().all(|x| x.is_finite()) {
            Ok(self)
        } else {
            Err(super::InputError::new(
                "state",
                "gives a safing plan that is not finite (the state's and the configuration's numbers are too large together)",
            ))
        }
    }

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

    /// Safes during a scan (the memo's release behaviour, alternative 2): a
    /// command at time `t` first finishes the motion to the next
    /// half-interval boundary of `motion`, then safes from that state. After
    /// the table's end there is no motion to finish: safing starts at `t`.
    ///
    /// ```
    /// use jm_hirdls::{AccelProfile, Config, Motion, SafingPlan, ScanTable};
    /// let c = Config::example().check().unwrap();
    /// let t = ScanTable::from_csv(c.initial, "dt,az,el,az_rate,el_rate\n1,1000,0,0,0\n").unwrap();
    /// let m = Motion::new(&t, AccelProfile::Constant);
    /// let p = SafingPlan::during(&m, 0.3, &c).unwrap();
    /// assert_eq!(p.start_time, 0.5); // the mid-point of the first interval
    /// ```
    pub fn during(
        motion: &Motion,
        t: f64,
        cfg: &CheckedConfig,
    ) -> Result<SafingPlan, super::InputError> {
        SafingPlan::when(motion, t, cfg, SafingStart::FinishHalf)
    }

    /// Safes for a command at time `t` during `motion`, starting as
    /// `start` says (the memo's alternatives 1–3). A threshold that is
    /// negative or not finite is an error.
    ///
    /// ```
    /// use jm_hirdls::{AccelProfile, Config, Motion, SafingPlan, SafingStart, ScanTable};
    /// let c = Config::example().check().unwrap();
    /// let t = ScanTable::from_csv(c.initial, "dt,az,el,az_rate,el_rate\n1,1000,0,0,0\n").unwrap();
    /// let m = Motion::new(&t, AccelProfile::Versine);
    /// let p = SafingPlan::when(&m, 0.25, &c, SafingStart::Immediately).unwrap();
    /// assert_eq!((p.start_time, p.start.az), (0.25, m.eval(jm_hirdls::MirrorAxis::Az, 0.25).angle));
    /// assert!(SafingPlan::when(&m, 0.25, &c, SafingStart::Threshold(-1.0)).is_err());
    /// ```
    pub fn when(
        motion: &Motion,
        t: f64,
        cfg: &CheckedConfig,
        start: SafingStart,
    ) -> Result<SafingPlan, super::InputError> {
        super::error::finite("", &[("t", t)])?;
        let finish = match start {
            SafingStart::Immediately => false,
            SafingStart::FinishHalf => true,
            SafingStart::Threshold(a) => {
                if !(a >= 0. && a.is_finite()) {
                    return Err(super::InputError::new(
                        "threshold",
                        "must be finite and not negative",
                    ));
                }
                [MirrorAxis::Az, MirrorAxis::El]
                    .iter()
                    .any(|&x| motion.eval(x, t).accel.abs() > a)
            }
        };
        let next_boundary = || {
            motion
                .segments(MirrorAxis::Az)
                .iter()
                .flat_map(|s| [s.t0, s.t0 + s.dt / 2., s.t0 + s.dt])
                .find(|&b| b >= t)
        };
        let start_time = if finish { next_boundary() } else { None }.unwrap_or(t);
        let (az, el) = (
            motion.eval(MirrorAxis::Az, start_time),
            motion.eval(MirrorAxis::El, start_time),
        );
        let start = MirrorState {
            az: az.angle,
            el: el.angle,
            az_rate: az.rate,
            el_rate: el.rate,
        };
        SafingPlan::from_state(start, start_time, cfg, motion.profile())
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

#[cfg(feature = "json")]
impl SafingPlan {
    /// The plan as `jm scan safe --json` prints it (feature "json"): each
    /// axis's case, accelerations, pieces, travel and `alpha_x`/`alpha_E`,
    /// the method, the limits and the e-stop; a number that is not finite
    /// is an error.
    ///
    /// ```
    /// use jm_hirdls::{AccelProfile, Config, MirrorState, SafingPlan};
    /// let c = Config::example().check().unwrap();
    /// let p = SafingPlan::from_state(MirrorState { az: 1000.0, ..Default::default() }, 0.0, &c, AccelProfile::Constant).unwrap();
    /// let j = p.json(&c).unwrap();
    /// assert_eq!(j["method"], "memo");
    /// assert_eq!(j["az"]["pieces"].as_array().unwrap().len(), 2);
    /// ```
    pub fn json(&self, cfg: &Config) -> Result<Value, String> {
        let p = self;
        let pieces = |ps: &Pieces| {
            ps.as_slice()
                .iter()
                .map(|q| Ok(json!({"duration": num("duration", q.duration)?, "accel": num("accel", q.accel)?})))
                .collect::<Result<Vec<Value>, String>>()
        };
        let axis = |a: &AxisSafing, c: &AxisConfig| -> Result<Value, String> {
            Ok(json!({
                "case": a.case.number(),
                "accel_first": num("accel_first", a.accel_first)?,
                "accel_second": num("accel_second", a.accel_second)?,
                "pieces": pieces(&a.pieces)?,
                "travel": {"min": num("travel", a.travel.min)?, "max": num("travel", a.travel.max)?},
                "safing_accel": num("safing_accel", c.safing_accel)?,
                "emergency_accel": num("emergency_accel", c.emergency_accel)?,
            }))
        };
        let limit = match p.limit_passed {
            Some((ax, l)) => json!({"axis": ax.name(), "limit": num("limit", l)?}),
            None => Value::Null,
        };
        let mut doc = json!({
            "interval": num("interval", p.interval)?,
            "start_time": num("start_time", p.start_time)?,
            "start": {
                "az": num("az", p.start.az)?,
                "el": num("el", p.start.el)?,
                "az_rate": num("az_rate", p.start.az_rate)?,
                "el_rate": num("el_rate", p.start.el_rate)?,
            },
            "az": axis(&p.az, &cfg.az)?,
            "el": axis(&p.el, &cfg.el)?,
            "extended": p.extended,
            "speed_limit_met": p.speed_limit_met,
            "method": p.method.name(),
            "profile": p.profile().name(),
            "within_limits": p.within_limits,
            "limit_passed": limit.clone(),
            "duration": num("duration", p.duration())?,
        });
        if let Some(e) = &p.estop {
            doc["estop"] = json!({
                "time": num("time", e.time)?,
                "axis": e.axis.name(),
                "limit": limit,
                "az": e.az.json(e.time)?,
                "el": e.el.json(e.time)?,
            });
        }
        Ok(doc)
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::at_rest;
    use approx::assert_relative_eq;

    use crate::TestRng;

    fn check_plan(p: &SafingPlan, c: &Config, profile: AccelProfile) {
        if p.method == SafingMethod::EStop {
            // Refused for a stated cause (tests/safing_limits.rs checks
            // where the e-stop stops).
            assert!(p.estop.is_some() && p.limit_passed.is_some() && p.table().is_some());
            return;
        }
        let end = p.eval(p.start_time + p.interval);
        for (s, a) in [(end.0, &c.az), (end.1, &c.el)] {
            assert!(
                (s.angle - a.safe).abs() <= 1e-9 * (1. + a.max.abs()),
                "{p:?}"
            );
            assert!(s.rate.abs() <= 1e-9 * a.rate_max, "{p:?}");
        }
        // Later: at rest there.
        let later = p.eval(p.start_time + p.interval + 5.);
        assert!((later.0.angle - c.az.safe).abs() <= 1e-9 * 5e4 && later.0.rate.abs() < 1e-9);
        if p.method == SafingMethod::Memo && !p.extended && p.interval > 0. {
            // The limiting axis (the larger h) stays within alpha_x.
            let (lim, a) = if p.az.half >= p.el.half {
                (&p.az, &c.az)
            } else {
                (&p.el, &c.el)
            };
            let peak = lim.accel_first.abs().max(lim.accel_second.abs()) * profile.peak_factor();
            assert!(
                peak <= a.safing_accel * (1. + 1e-9),
                "{peak} > {} {p:?}",
                a.safing_accel
            );
        }
        // Both axes stay within alpha_x (a brake-first plan may brake at
        // the axis's accel_max).
        for (ax, a) in [(&p.az, &c.az), (&p.el, &c.el)] {
            let peak = ax.accel_first.abs().max(ax.accel_second.abs()) * profile.peak_factor();
            let limit = if p.method == SafingMethod::BrakeFirst {
                hard_brake(a)
            } else {
                a.safing_accel
            };
            assert!(peak <= limit * (1. + 1e-9), "{p:?}");
        }
        if p.speed_limit_met {
            for i in 0..=200 {
                let s = p.eval(p.start_time + p.interval * i as f64 / 200.);
                assert!(
                    s.0.rate.abs() <= c.az.rate_max * (1. + 1e-9)
                        && s.1.rate.abs() <= c.el.rate_max * (1. + 1e-9)
                );
            }
        }
    }

    /// Random states over all three cases and the borderlines: each plan
    /// ends at the safe angle at rest at the computed time, within alpha_x.
    #[test]
    fn safing_from_random_states() {
        let c = Config::example().check().unwrap();
        let mut r = TestRng::new(7);
        let mut cases = [0usize; 4];
        for p in [
            AccelProfile::Constant,
            AccelProfile::SineBell,
            AccelProfile::Versine,
        ] {
            for _ in 0..3000 {
                let s = MirrorState {
                    az: r.range(-50_000., 50_000.),
                    el: r.range(-50_000., 50_000.),
                    az_rate: r.range(-20_000., 20_000.),
                    el_rate: r.range(-20_000., 20_000.),
                };
                let plan = SafingPlan::from_state(s, r.range(0., 10.), &c, p).unwrap();
                cases[usize::from(plan.az.case.number())] += 1;
                check_plan(&plan, &c, p);
            }
        }
        assert!(
            // Case 2 (toward the safe angle, too fast to stop) is the rarest.
            cases[1] > 500 && cases[2] > 50 && cases[3] > 500,
            "{cases:?}"
        );
    }

    /// The memo says case 3's second half has the limiting acceleration;
    /// with half-intervals of t_d, Eqs. 1–3 give both halves below alpha_x
    /// (README, HIRDLS choices).
    #[test]
    fn case_3_second_half_is_below_alpha_x() {
        let c = Config::example().check().unwrap();
        let ax = c.az.safing_accel;
        let mut r = TestRng::new(3);
        for _ in 0..1000 {
            let az = r.range(1000., 40_000.);
            // Moving toward 0 slowly enough to stop in time: case 3.
            let w = -r.range(0.01, 0.99) * (2. * ax * az).sqrt();
            let s = MirrorState {
                az,
                az_rate: w,
                ..Default::default()
            };
            let p = SafingPlan::from_state(s, 0., &c, AccelProfile::Constant).unwrap();
            assert_eq!(p.az.case, SafingCase::StopsInTime);
            assert!(
                p.az.accel_second.abs() < ax && p.az.accel_first.abs() < ax,
                "{p:?}"
            );
        }
        let s = MirrorState {
            az: 10_000.,
            az_rate: -5000.,
            ..Default::default()
        };
        let p = SafingPlan::from_state(s, 0., &c, AccelProfile::Constant).unwrap();
        assert_relative_eq!(p.az.accel_first, -33_750., max_relative = 1e-12);
        assert_relative_eq!(p.az.accel_second, 45_000., max_relative = 1e-12);
    }

    #[test]
    fn borderlines() {
        let c = Config::example().check().unwrap();
        let ax = c.az.safing_accel;
        for p in [AccelProfile::Constant, AccelProfile::Versine] {
            // At rest at the safe angles: nothing to do.
            let plan = SafingPlan::from_state(MirrorState::default(), 1.0, &c, p).unwrap();
            assert_eq!(plan.interval, 0.);
            check_plan(&plan, &c, p);
            // At rest elsewhere: accelerate, then decelerate, h = sqrt(d/ax).
            let plan = SafingPlan::from_state(
                MirrorState {
                    az: 4000.,
                    ..Default::default()
                },
                0.,
                &c,
                p,
            )
            .unwrap();
            assert_relative_eq!(
                plan.az.half,
                (4000. / (ax / p.peak_factor())).sqrt(),
                max_relative = 1e-12
            );
            check_plan(&plan, &c, p);
            // Moving at exactly the right speed to stop at the safe angle.
            let ae = ax / p.peak_factor();
            let w: f64 = 3000.;
            let d = w * w / (2. * ae);
            let plan = SafingPlan::from_state(
                MirrorState {
                    az: -d,
                    az_rate: w,
                    ..Default::default()
                },
                0.,
                &c,
                p,
            )
            .unwrap();
            assert_eq!(plan.az.case, SafingCase::TooFast);
            assert_relative_eq!(plan.az.half, w / ae, max_relative = 1e-12);
            assert_relative_eq!(plan.az.accel_second, 0., epsilon = 1e-6 * ae);
            check_plan(&plan, &c, p);
            // At the safe angle but moving: overshoot and come back (case 2).
            let plan = SafingPlan::from_state(
                MirrorState {
                    el_rate: -500.,
                    ..Default::default()
                },
                0.,
                &c,
                p,
            )
            .unwrap();
            assert_eq!(plan.el.case, SafingCase::TooFast);
            check_plan(&plan, &c, p);
        }
    }

    #[test]
    fn interval_is_lengthened_for_the_rate_limit() {
        let mut c = Config::example();
        c.az.rate_max = 2000.;
        let c = c.check().unwrap();
        // From rest 3000 away: h = sqrt(3000/1e5), dt = 0.346 s, and the
        // mid-point rate 2*3000/dt = 17,300 would pass 2000.
        let from = |s, c: &CheckedConfig| {
            SafingPlan::from_state(s, 0., c, AccelProfile::Constant).unwrap()
        };
        let plan = from(
            MirrorState {
                az: 3000.,
                ..Default::default()
            },
            &c,
        );
        assert!(plan.extended && plan.speed_limit_met);
        // The shortest that meets it: |w_m| = 2*3000/dt = 2000 exactly.
        assert_relative_eq!(plan.interval, 3., max_relative = 1e-12);
        check_plan(&plan, &c, AccelProfile::Constant);
        // An initial rate above the limit cannot be helped.
        let plan = from(
            MirrorState {
                az_rate: 5000.,
                ..Default::default()
            },
            &c,
        );
        assert!(!plan.speed_limit_met);
        // Needing more than 10x: capped, and reported.
        let mut raw = *c;
        raw.az.rate_max = 10.;
        let c = raw.check().unwrap();
        let plan = from(
            MirrorState {
                az: 40_000.,
                ..Default::default()
            },
            &c,
        );
        assert!(plan.extended && !plan.speed_limit_met);
        let base = 2. * (40_000. / c.az.safing_accel).sqrt();
        assert_relative_eq!(plan.interval, 10. * base, max_relative = 1e-12);
    }

    /// Alternative 3 is alternative 2 when the commanded |accel| on either
    /// axis is above the threshold, else alternative 1; each starts from the
    /// table's own state at its start time.
    #[test]
    fn alternative_3_finishes_only_above_the_threshold() {
        let c = Config::example().check().unwrap();
        let csv = "dt,az,el,az_rate,el_rate\n1,1000,200,500,0\n0.4,1500,0,0,0\n2,-3000,800,0,100\n";
        let mut r = TestRng::new(31);
        let (mut finished, mut at_once) = (0, 0);
        for p in [
            AccelProfile::Constant,
            AccelProfile::SineBell,
            AccelProfile::Versine,
        ] {
            let m = Motion::new(&ScanTable::from_csv(c.initial, csv).unwrap(), p);
            for _ in 0..500 {
                let t = r.range(-0.5, 4.);
                let thr = r.range(0., 20_000.);
                let a = SafingPlan::when(&m, t, &c, SafingStart::Threshold(thr)).unwrap();
                let big = [MirrorAxis::Az, MirrorAxis::El]
                    .iter()
                    .any(|&x| m.eval(x, t).accel.abs() > thr);
                let alt = if big {
                    finished += 1;
                    SafingStart::FinishHalf
                } else {
                    at_once += 1;
                    SafingStart::Immediately
                };
                assert_eq!(a, SafingPlan::when(&m, t, &c, alt).unwrap(), "{t} {thr}");
                let (az, el) = (
                    m.eval(MirrorAxis::Az, a.start_time),
                    m.eval(MirrorAxis::El, a.start_time),
                );
                assert_eq!((a.start.az, a.start.el_rate), (az.angle, el.rate));
                assert!(a.start_time >= t || t < 0.);
                check_plan(&a, &c, p);
            }
            // The extremes: a zero threshold finishes wherever the mirror
            // accelerates; an infinite one is refused, a huge one is (1).
            let t = 0.3;
            assert_eq!(
                SafingPlan::when(&m, t, &c, SafingStart::Threshold(0.)).unwrap(),
                SafingPlan::during(&m, t, &c).unwrap()
            );
            assert_eq!(
                SafingPlan::when(&m, t, &c, SafingStart::Threshold(1e300))
                    .unwrap()
                    .start_time,
                t
            );
            for bad in [f64::INFINITY, f64::NAN, -1.] {
                let e = SafingPlan::when(&m, t, &c, SafingStart::Threshold(bad)).unwrap_err();
                assert_eq!(e.to_string(), "threshold: must be finite and not negative");
            }
        }
        assert!(finished > 200 && at_once > 200, "{finished} {at_once}");
    }

    #[test]
    fn release_behaviour_finishes_the_half_interval() {
        let c = Config::example().check().unwrap();
        let t = at_rest(vec![
            Entry {
                dt: 1.,
                az: 1000.,
                el: 200.,
                az_rate: 500.,
                el_rate: 0.,
            },
            Entry {
                dt: 0.4,
                az: 1500.,
                el: 0.,
                az_rate: 0.,
                el_rate: 0.,
            },
        ]);
        let m = Motion::new(&t, AccelProfile::SineBell);
        for (cmd, start) in [
            (0.0, 0.0),
            (0.2, 0.5),
            (0.5, 0.5),
            (0.51, 1.0),
            (1.1, 1.2),
            (1.3, 1.4),
            (3.0, 3.0),
        ] {
            let p = SafingPlan::during(&m, cmd, &c).unwrap();
            assert_relative_eq!(p.start_time, start, epsilon = 1e-12);
            // It starts from the table's state at that boundary, continuously.
            let (az, el) = (m.eval(MirrorAxis::Az, start), m.eval(MirrorAxis::El, start));
            assert_eq!(
                (p.start.az, p.start.az_rate, p.start.el, p.start.el_rate),
                (az.angle, az.rate, el.angle, el.rate)
            );
            check_plan(&p, &c, AccelProfile::SineBell);
        }
    }
}
