//! The emergency stop (Ames 1998, Eq. 10): an "algorithmic air
//! bag" that brakes at the emergency acceleration `alpha_E` before the mirror
//! can pass a limit.
//!
//! Eq. 10: moving up, the critical rate is `w_C = +sqrt(2*alpha_E*(max - th))`;
//! moving down, `w_C = -sqrt(2*alpha_E*(th - min))`. A state whose rate is
//! beyond `w_C` cannot stop inside the limits any more.
//!
//! A monitor that samples the commanded motion must look one sample ahead:
//! when the *next* sample would be beyond `w_C` it brakes *now*, from a state
//! that can still stop inside. Checking only the present sample can find out
//! one sample too late ([`Monitor::CurrentSample`] shows it).

use super::config::{AxisConfig, CheckedConfig, Config};
use super::interp::{AxisState, MirrorAxis, Motion};

/// The critical rate of Eq. 10 for a state moving with `rate` (0 at or past
/// the limit it is heading for).
///
/// ```
/// let c = jm_hirdls::AxisConfig { max: 100.0, emergency_accel: 50.0, ..jm_hirdls::AxisConfig::example() };
/// assert_eq!(jm_hirdls::critical_rate(&c, 0.0, 1.0), 100.0); // sqrt(2*50*100)
/// ```
#[must_use]
pub fn critical_rate(c: &AxisConfig, angle: f64, rate: f64) -> f64 {
    let a = c.emergency_accel;
    if rate >= 0. {
        (2. * a * (c.max - angle).max(0.)).sqrt()
    } else {
        -(2. * a * (angle - c.min).max(0.)).sqrt()
    }
}

/// Whether a state can still stop inside the limits by braking at
/// `alpha_E`: inside them and not beyond Eq. 10's critical rate, both
/// judged with each limit widened by [`AxisConfig::limit_tolerance`], so
/// that a motion arriving at rest on a limit (to within rounding) is not
/// braked.
///
/// ```
/// use jm_hirdls::{can_stop, AxisConfig};
/// let c = AxisConfig { max: 100.0, emergency_accel: 50.0, ..AxisConfig::example() };
/// assert!(can_stop(&c, 0.0, 100.0));
/// assert!(!can_stop(&c, 0.0, 100.1));
/// // On the limit at rest, or a rounding past it creeping to rest: can stop.
/// assert!(can_stop(&c, 100.0, 0.0) && can_stop(&c, 100.0 + 1e-12, 1e-6));
/// assert!(!can_stop(&c, 100.001, 0.0));
/// ```
#[must_use]
pub fn can_stop(c: &AxisConfig, angle: f64, rate: f64) -> bool {
    if !c.within(angle) {
        return false;
    }
    let (min, max) = c.widened_limits();
    let widened = AxisConfig { min, max, ..*c };
    let wc = critical_rate(&widened, angle, rate);
    if rate >= 0. {
        rate <= wc
    } else {
        rate >= wc
    }
}

/// One axis braking at `alpha_E` from a state to rest.
///
/// ```
/// let b = jm_hirdls::Braking { from: jm_hirdls::AxisState { angle: 0.0, rate: 10.0, accel: 0.0 }, accel: -5.0, stop_time: 2.0, stop_angle: 10.0 };
/// let mid = b.at(0.0, 1.0); // one second into braking from 10 at -5
/// assert_eq!((mid.angle, mid.rate), (7.5, 5.0));
/// assert_eq!(b.at(0.0, 3.0).angle, 10.0); // at rest after the stop
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Braking {
    /// The state braking starts from.
    pub from: AxisState,
    /// The constant braking acceleration: `-alpha_E` moving up, `+alpha_E`
    /// moving down, 0 at rest.
    pub accel: f64,
    /// When the axis comes to rest.
    pub stop_time: f64,
    /// Where it comes to rest.
    pub stop_angle: f64,
}

impl Braking {
    /// The axis at time `s`, braking having begun at `t_b` (the stop's
    /// `time`): constant deceleration from `from` to rest at `stop_angle`,
    /// then rest.
    ///
    /// ```
    /// use jm_hirdls::{AxisState, Braking};
    /// let b = Braking { from: AxisState { angle: 0.0, rate: 10.0, accel: 0.0 }, accel: -5.0, stop_time: 3.0, stop_angle: 10.0 };
    /// assert_eq!(b.at(1.0, 1.0).accel, -5.0);
    /// assert_eq!(b.at(1.0, 2.0).angle, 7.5);
    /// assert_eq!(b.at(1.0, 5.0).angle, 10.0);
    /// ```
    #[must_use]
    pub fn at(&self, t_b: f64, s: f64) -> AxisState {
        let (w, a) = (self.from.rate, self.accel);
        if s >= self.stop_time || self.stop_time <= t_b {
            return AxisState {
                angle: self.stop_angle,
                rate: 0.,
                accel: 0.,
            };
        }
        let tau = s - t_b;
        AxisState {
            angle: self.from.angle + w * tau + a * tau * tau / 2.,
            rate: w + a * tau,
            accel: a,
        }
    }

    fn new(c: &AxisConfig, t: f64, from: AxisState) -> Braking {
        let a = c.emergency_accel;
        Braking {
            from,
            accel: if from.rate == 0. {
                0.
            } else {
                -from.rate.signum() * a
            },
            stop_time: t + from.rate.abs() / a,
            stop_angle: from.angle + from.rate * from.rate.abs() / (2. * a),
        }
    }
}

#[cfg(feature = "json")]
impl Braking {
    /// This braking as JSON, braking having begun at `t_b` (feature "json"):
    /// the state it starts from, its one constant piece, and where and when
    /// it rests.
    ///
    /// ```
    /// use jm_hirdls::{AxisState, Braking};
    /// let b = Braking { from: AxisState { angle: 0.0, rate: 10.0, accel: 0.0 }, accel: -5.0, stop_time: 3.0, stop_angle: 10.0 };
    /// assert_eq!(b.json(1.0).unwrap()["pieces"][0]["duration"], 2.0);
    /// ```
    pub fn json(&self, t_b: f64) -> Result<serde_json::Value, String> {
        let b = self;
        use jm_core::json::num;
        Ok(serde_json::json!({
            "from": {"angle": num("angle", b.from.angle)?, "rate": num("rate", b.from.rate)?},
            "pieces": [{"duration": num("duration", b.stop_time - t_b)?, "accel": num("accel", b.accel)?}],
            "stop_time": num("stop_time", b.stop_time)?,
            "stop_angle": num("stop_angle", b.stop_angle)?,
        }))
    }
}

/// An emergency stop: when, which axis set it off, and how both axes braked.
///
/// ```
/// use jm_hirdls::{Config, Monitor, Motion, ScanTable, AccelProfile};
/// let c = Config::example().check().unwrap();
/// let t = ScanTable::from_csv(c.initial, "dt,az,el,az_rate,el_rate\n1,60000,0,0,0\n").unwrap();
/// let stop = Monitor::LookAhead.run(&Motion::new(&t, AccelProfile::Constant), &c, 100.0).unwrap().unwrap();
/// assert!(stop.az.stop_angle <= c.az.max);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct EStop {
    /// When braking began.
    pub time: f64,
    /// The axis whose state (or next state) was beyond the critical rate.
    pub axis: MirrorAxis,
    /// Azimuth braking.
    pub az: Braking,
    /// Elevation braking.
    pub el: Braking,
}

impl EStop {
    /// Whether both axes came to rest inside their limits
    /// ([`AxisConfig::within`]).
    ///
    /// ```
    /// # use jm_hirdls::{Config, Monitor, Motion, ScanTable, AccelProfile};
    /// # let c = Config::example().check().unwrap();
    /// # let t = ScanTable::from_csv(c.initial, "dt,az,el,az_rate,el_rate\n1,60000,0,0,0\n").unwrap();
    /// # let stop = Monitor::LookAhead.run(&Motion::new(&t, AccelProfile::Constant), &c, 100.0).unwrap().unwrap();
    /// assert!(stop.inside(&c));
    /// ```
    #[must_use]
    pub fn inside(&self, c: &Config) -> bool {
        [(&self.az, &c.az), (&self.el, &c.el)]
            .iter()
            .all(|(b, a)| a.within(b.stop_angle))
    }
}

/// How a sampling monitor decides to brake.
///
/// ```
/// assert_ne!(jm_hirdls::Monitor::LookAhead, jm_hirdls::Monitor::CurrentSample);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Monitor {
    /// Brake now when the next sample would be beyond the critical rate
    /// (the one to use: it never lets the mirror pass a limit from a
    /// state that started inside).
    LookAhead,
    /// Brake when the present sample is beyond it (can be one sample late).
    CurrentSample,
}

impl Monitor {
    /// Samples `motion` at `rate_hz` from 0 to its end and returns the
    /// emergency stop, if one is needed. A rate that is not positive and
    /// finite, or an unusable configuration, is an error (never "no stop").
    ///
    /// ```
    /// use jm_hirdls::{AccelProfile, Config, Monitor, Motion, ScanTable};
    /// let c = Config::example().check().unwrap();
    /// let t = ScanTable::from_csv(c.initial, "dt,az,el,az_rate,el_rate\n1,1000,0,0,0\n").unwrap();
    /// let m = Motion::new(&t, AccelProfile::Constant);
    /// assert_eq!(Monitor::LookAhead.run(&m, &c, 100.0), Ok(None)); // inside the limits
    /// assert!(Monitor::LookAhead.run(&m, &c, 0.0).is_err());
    /// ```
    pub fn run(
        self,
        motion: &Motion,
        cfg: &CheckedConfig,
        rate_hz: f64,
    ) -> Result<Option<EStop>, super::InputError> {
        check_samples(motion.duration(), rate_hz)?;
        Ok(self.scan(motion.duration(), cfg, rate_hz, |t| {
            (
                motion.eval(MirrorAxis::Az, t),
                motion.eval(MirrorAxis::El, t),
            )
        }))
    }

    /// Samples a safing plan's commanded motion ([`SafingPlan::commanded`](super::SafingPlan::commanded),
    /// without any e-stop of its own) at `rate_hz` from `start_time` to
    /// its end, and returns the emergency stop, if one is needed, on the
    /// plan's clock (`time` counts from `start_time`). For a
    /// [`SafingMethod::EStop`](super::SafingMethod::EStop) plan at
    /// [`SAFING_MONITOR_HZ`](super::SAFING_MONITOR_HZ) it is the plan's own
    /// `estop`; for a plan inside the limits within `alpha_E` it is `None`.
    ///
    /// ```
    /// use jm_hirdls::{AccelProfile, Config, MirrorState, Monitor, SafingPlan};
    /// let c = Config::example().check().unwrap();
    /// let s = MirrorState { az: 40_000.0, az_rate: 20_000.0, ..Default::default() };
    /// let memo = SafingPlan::from_state(s, 0.0, &c, AccelProfile::Constant).unwrap().memo(&c).unwrap();
    /// let stop = Monitor::LookAhead.run_plan(&memo, &c, 1000.0).unwrap().unwrap();
    /// assert!(stop.inside(&c)); // the memo's plan would pass az max; braked in time
    /// let jm_plan = SafingPlan::from_state(s, 0.0, &c, AccelProfile::Constant).unwrap();
    /// assert_eq!(Monitor::LookAhead.run_plan(&jm_plan, &c, 1000.0), Ok(None));
    /// ```
    pub fn run_plan(
        self,
        plan: &super::SafingPlan,
        cfg: &CheckedConfig,
        rate_hz: f64,
    ) -> Result<Option<EStop>, super::InputError> {
        check_samples(plan.commanded_duration(), rate_hz)?;
        Ok(self.watch_plan(plan, cfg, rate_hz))
    }

    /// [`Self::run_plan`] with the inputs known to be usable.
    pub(crate) fn watch_plan(
        self,
        plan: &super::SafingPlan,
        cfg: &Config,
        rate_hz: f64,
    ) -> Option<EStop> {
        self.scan(plan.commanded_duration(), cfg, rate_hz, |s| {
            plan.commanded(plan.start_time + s)
        })
    }

    fn scan(
        self,
        duration: f64,
        cfg: &Config,
        rate_hz: f64,
        state: impl Fn(f64) -> (AxisState, AxisState),
    ) -> Option<EStop> {
        let unsafe_axis = |(az, el): (AxisState, AxisState)| {
            if !can_stop(&cfg.az, az.angle, az.rate) {
                Some(MirrorAxis::Az)
            } else if !can_stop(&cfg.el, el.angle, el.rate) {
                Some(MirrorAxis::El)
            } else {
                None
            }
        };
        let brake = |t: f64, axis| {
            let (az, el) = state(t);
            EStop {
                time: t,
                axis,
                az: Braking::new(&cfg.az, t, az),
                el: Braking::new(&cfg.el, t, el),
            }
        };
        // Samples every 1/rate_hz, and the look-ahead's last one at the end
        // itself: what lies past the end is not the motion watched.
        let n = (duration * rate_hz).ceil() as usize;
        let t = |k: usize| (k as f64 / rate_hz).min(duration);
        // The first sample can only be judged as it is.
        if let Some(axis) = unsafe_axis(state(0.)) {
            return Some(brake(0., axis));
        }
        for k in 0..=n {
            match self {
                Monitor::LookAhead => {
                    if let Some(axis) = unsafe_axis(state(t(k + 1))) {
                        return Some(brake(t(k), axis));
                    }
                }
                Monitor::CurrentSample => {
                    if let Some(axis) = unsafe_axis(state(t(k))) {
                        return Some(brake(t(k), axis));
                    }
                }
            }
        }
        None
    }
}

/// A monitor's rate: positive, in the numeric domain, and at most
/// [`MAX_SAMPLES`](super::MAX_SAMPLES) samples over `duration`.
fn check_samples(duration: f64, rate_hz: f64) -> Result<(), super::InputError> {
    super::interp::positive_rate(rate_hz)?;
    super::InputError::require(
        (duration * rate_hz).ceil() < super::MAX_SAMPLES as f64,
        "rate",
        "gives more than 10^8 samples",
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{AccelProfile, Entry, MirrorState, ScanTable};

    use crate::TestRng;

    /// Random motions heading into a limit: the look-ahead monitor stops
    /// every one inside the limits; the present-sample monitor does not.
    #[test]
    fn look_ahead_never_passes_a_limit() {
        let c = Config::example().check().unwrap();
        let mut r = TestRng::new(99);
        let (mut stopped, mut late) = (0, 0);
        for _ in 0..2000 {
            // From inside, a ramp at high rate toward (and past) a limit.
            let up = r.range(0., 1.) < 0.5;
            let (az0, el0) = (r.range(-30_000., 30_000.), r.range(-30_000., 30_000.));
            let target = if up {
                r.range(52_000., 90_000.)
            } else {
                r.range(-90_000., -52_000.)
            };
            let rate = r.range(5_000., 20_000.) * if up { 1. } else { -1. };
            let dt = (target - az0).abs() / rate.abs();
            let t = ScanTable::new(
                MirrorState {
                    az: az0,
                    el: el0,
                    az_rate: rate,
                    el_rate: 0.,
                },
                vec![Entry {
                    dt,
                    az: target,
                    el: el0,
                    az_rate: rate,
                    el_rate: 0.,
                }],
            )
            .unwrap();
            if !can_stop(&c.az, az0, rate) {
                continue; // already too late at the start: not a fair case
            }
            let m = Motion::new(&t, AccelProfile::Constant);
            let hz = r.range(20., 200.);
            let stop = Monitor::LookAhead
                .run(&m, &c, hz)
                .unwrap()
                .expect("the ramp passes the limit");
            assert!(stop.inside(&c), "{stop:?}");
            assert!(stop.az.stop_angle <= c.az.max && stop.az.stop_angle >= c.az.min);
            stopped += 1;
            if let Some(s) = Monitor::CurrentSample.run(&m, &c, hz).unwrap() {
                late += usize::from(!s.inside(&c));
            }
        }
        assert!(stopped > 1500, "{stopped}");
        // The naive monitor is too late in most of these cases.
        assert!(late > stopped / 2, "{late} of {stopped}");
    }

    #[test]
    fn a_motion_inside_the_limits_is_never_stopped() {
        let c = Config::example().check().unwrap();
        let t = ScanTable::from_csv(
            c.initial,
            "dt,az,el,az_rate,el_rate\n1,10000,-10000,0,0\n1,0,0,0,0\n",
        )
        .unwrap();
        assert_eq!(
            Monitor::LookAhead
                .run(&Motion::new(&t, AccelProfile::Versine), &c, 100.)
                .unwrap(),
            None
        );
    }

    #[test]
    fn critical_rate_is_eq_10() {
        let c = AxisConfig {
            min: -100.,
            max: 100.,
            emergency_accel: 2.,
            ..AxisConfig::example()
        };
        assert_eq!(critical_rate(&c, 50., 1.), (2. * 2. * 50f64).sqrt());
        assert_eq!(critical_rate(&c, 50., -1.), -(2. * 2. * 150f64).sqrt());
        assert!(can_stop(&c, 50., 0.) && !can_stop(&c, 101., 0.) && !can_stop(&c, 99., 3.));
        // Braking from the critical rate ends exactly at the limit.
        let b = Braking::new(
            &c,
            0.,
            AxisState {
                angle: 50.,
                rate: critical_rate(&c, 50., 1.),
                accel: 0.,
            },
        );
        assert!((b.stop_angle - 100.).abs() < 1e-12);
    }
}
