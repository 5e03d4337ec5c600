//! The safing planner (Ames 1998, Eqs. 4–9, and the retimed and
//! brake-first plans where the memo's would pass a limit): from a state,
//! or from a command during a scan, to a [`SafingPlan`].

use super::{
    AxisSafing, Piece, Pieces, SafingCase, SafingMethod, SafingPlan, SafingStart, Travel,
    SAFING_MONITOR_HZ,
};
use crate::config::{AxisConfig, CheckedConfig, Config};
use crate::estop::Monitor;
use crate::interp::{AccelProfile, MirrorAxis, Motion, Segment};
use crate::table::MirrorState;

/// Retimed plans are looked for on this many intervals between the memo's
/// (or the rate limit's) and 10 times the memo's, spaced geometrically.
const RETIME_STEPS: usize = 400;

/// The brake-first plan's harder braking: `accel_max` capped at `alpha_E`,
/// never below `alpha_x`.
pub(super) fn hard_brake(c: &AxisConfig) -> f64 {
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
            SAFING_MONITOR_HZ.min(crate::MAX_SAMPLES as f64 / 2. / span.max(f64::MIN_POSITIVE));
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
    ) -> Result<SafingPlan, crate::InputError> {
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
    pub fn memo(&self, cfg: &CheckedConfig) -> Result<SafingPlan, crate::InputError> {
        Self::checked(self.start, self.start_time, cfg, self.profile(), false)
    }

    /// [`Self::plan`] after checking its inputs, and only if it is finite.
    fn checked(
        start: MirrorState,
        t0: f64,
        cfg: &CheckedConfig,
        profile: AccelProfile,
        replan: bool,
    ) -> Result<SafingPlan, crate::InputError> {
        start.check("state ")?;
        crate::error::finite("", &[("t0", t0)])?;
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
    fn finite(self) -> Result<SafingPlan, crate::InputError> {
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
            Err(crate::InputError::new(
                "state",
                "gives a safing plan that is not finite (the state's and the configuration's numbers are too large together)",
            ))
        }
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
    ) -> Result<SafingPlan, crate::InputError> {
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
    ) -> Result<SafingPlan, crate::InputError> {
        crate::error::finite("", &[("t", t)])?;
        let finish = match start {
            SafingStart::Immediately => false,
            SafingStart::FinishHalf => true,
            SafingStart::Threshold(a) => {
                if !(a >= 0. && a.is_finite()) {
                    return Err(crate::InputError::new(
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
}
