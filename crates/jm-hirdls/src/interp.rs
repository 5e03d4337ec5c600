//! Scan-table interpolation (Ames 1998, Eqs. 1–3).
//!
//! Each entry's interval `dt` is split into two halves `h = dt/2`. The first
//! half has mean acceleration `a_F` (Eq. 2), the second `a_S` (Eq. 3), so that
//! the mirror passes the mid-point at rate `w_m` (Eq. 1) and reaches the
//! entry's angle and rate exactly. Within a half, with `s` the time into it,
//! the acceleration is one of three profiles of mean `a`:
//!
//! | profile | `alpha(s)` | peak |
//! |---|---|---|
//! | constant | `a` | `|a|` |
//! | sine bell | `a*(PI/2)*sin(PI*s/h)` | `PI/2*|a|` |
//! | versine | `2*a*sin²(PI*s/h)` | `2*|a|` |
//!
//! All three share the mid-point rate and angle and the end state.

use super::table::{MirrorState, ScanTable};
use std::f64::consts::PI;

/// The acceleration profile within each half-interval.
///
/// ```
/// use jm_hirdls::AccelProfile;
/// assert_eq!(AccelProfile::Versine.peak_factor(), 2.0);
/// assert_eq!("sine-bell".parse(), Ok(AccelProfile::SineBell));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum AccelProfile {
    /// Constant acceleration (the memo's derivation).
    Constant,
    /// Half a sine wave ("sine bell").
    SineBell,
    /// Sine squared ("versine").
    Versine,
}

/// A name that is no acceleration profile ([`AccelProfile`]'s `FromStr`):
/// the name as given, and a message listing the profiles.
///
/// ```
/// let e = "cubic".parse::<jm_hirdls::AccelProfile>().unwrap_err();
/// assert_eq!(e.name(), "cubic");
/// assert_eq!(e.to_string(), "unknown profile `cubic` (const, sine-bell, versine)");
/// ```
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown profile `{name}` (const, sine-bell, versine)")]
pub struct ParseAccelProfileError {
    name: String,
}

impl ParseAccelProfileError {
    /// The name that was given.
    ///
    /// ```
    /// assert_eq!("x".parse::<jm_hirdls::AccelProfile>().unwrap_err().name(), "x");
    /// ```
    #[must_use]
    pub fn name(&self) -> &str {
        &self.name
    }
}

impl std::str::FromStr for AccelProfile {
    type Err = ParseAccelProfileError;

    /// `const`, `sine-bell` or `versine`.
    fn from_str(s: &str) -> Result<Self, ParseAccelProfileError> {
        match s {
            "const" | "constant" => Ok(AccelProfile::Constant),
            "sine-bell" | "sinebell" => Ok(AccelProfile::SineBell),
            "versine" => Ok(AccelProfile::Versine),
            _ => Err(ParseAccelProfileError { name: s.into() }),
        }
    }
}

impl AccelProfile {
    /// The name `jm scan` uses: `const`, `sine-bell`, `versine`.
    ///
    /// ```
    /// assert_eq!(jm_hirdls::AccelProfile::SineBell.name(), "sine-bell");
    /// ```
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            AccelProfile::Constant => "const",
            AccelProfile::SineBell => "sine-bell",
            AccelProfile::Versine => "versine",
        }
    }

    /// Peak over mean acceleration: 1, PI/2, 2.
    ///
    /// ```
    /// assert_eq!(jm_hirdls::AccelProfile::Constant.peak_factor(), 1.0);
    /// ```
    #[must_use]
    pub fn peak_factor(self) -> f64 {
        match self {
            AccelProfile::Constant => 1.,
            AccelProfile::SineBell => PI / 2.,
            AccelProfile::Versine => 2.,
        }
    }

    /// The phase `x` of the profile's trig terms at `s` into a half of
    /// length `h` (`PI*s/h` for the sine bell, `2*PI*s/h` for the versine).
    pub(crate) fn phase(self, s: f64, h: f64) -> f64 {
        match self {
            AccelProfile::Constant => 0.,
            AccelProfile::SineBell => PI * s / h,
            AccelProfile::Versine => 2. * PI * s / h,
        }
    }

    /// Angle gained beyond `w*s`, rate gained, and acceleration at `s` into
    /// a half of length `h` with mean acceleration `a`.
    fn half(self, a: f64, h: f64, s: f64) -> (f64, f64, f64) {
        let (sin_x, cos_x) = self.phase(s, h).sin_cos();
        self.half_at_phase(a, h, s, sin_x, cos_x)
    }

    /// [`AccelProfile::half`] with `sin(x)` and `cos(x)` of the phase given
    /// (the pretest's quadrature nodes sit at fixed phases).
    pub(crate) fn half_at_phase(
        self,
        a: f64,
        h: f64,
        s: f64,
        sin_x: f64,
        cos_x: f64,
    ) -> (f64, f64, f64) {
        match self {
            AccelProfile::Constant => (a * s * s / 2., a * s, a),
            AccelProfile::SineBell => (
                a * h / 2. * (s - h / PI * sin_x),
                a * h / 2. * (1. - cos_x),
                a * PI / 2. * sin_x,
            ),
            AccelProfile::Versine => (
                a * (s * s / 2. + h * h / (4. * PI * PI) * (cos_x - 1.)),
                a * (s - h / (2. * PI) * sin_x),
                a * (1. - cos_x),
            ),
        }
    }
}

/// One half of an interval: start time, angle and rate, mean acceleration,
/// length.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Half {
    pub t0: f64,
    pub th: f64,
    pub w: f64,
    pub a: f64,
    pub h: f64,
}

impl Half {
    /// The state `s` into the half.
    pub(crate) fn at(&self, profile: AccelProfile, s: f64) -> AxisState {
        let (dth, dw, acc) = profile.half(self.a, self.h, s);
        AxisState {
            angle: self.th + self.w * s + dth,
            rate: self.w + dw,
            accel: acc,
        }
    }

    /// The state at `s` into the half, with the phase's sine and cosine given.
    pub(crate) fn at_phase(
        &self,
        profile: AccelProfile,
        s: f64,
        sin_x: f64,
        cos_x: f64,
    ) -> AxisState {
        let (dth, dw, acc) = profile.half_at_phase(self.a, self.h, s, sin_x, cos_x);
        AxisState {
            angle: self.th + self.w * s + dth,
            rate: self.w + dw,
            accel: acc,
        }
    }

    /// Angle and rate at the half's end: the same for every profile
    /// (`a*h²/2` and `a*h` gained), so no trig is needed.
    pub(crate) fn end(&self) -> (f64, f64) {
        let (a, h) = (self.a, self.h);
        (self.th + self.w * h + a * h * h / 2., self.w + a * h)
    }

    /// Where the rate crosses zero strictly inside the half, if it does.
    ///
    /// Within a half the acceleration keeps one sign, so the rate is
    /// monotone from `w` to `w + a*h` and crosses zero at most once.
    pub(crate) fn turn(&self, profile: AccelProfile) -> Option<f64> {
        let (w, a, h) = (self.w, self.a, self.h);
        if !(w * (w + a * h) < 0.) {
            return None;
        }
        let s = match profile {
            AccelProfile::Constant => -w / a,
            AccelProfile::SineBell => h / PI * (1. + 2. * w / (a * h)).clamp(-1., 1.).acos(),
            AccelProfile::Versine => {
                // w + a*(s - h/(2 PI) sin(2 PI s/h)) = 0: bracketed Newton.
                let g = |s: f64| w + a * (s - h / (2. * PI) * (2. * PI * s / h).sin());
                let (mut lo, mut hi) = (0., h);
                let mut s = h / PI * (1. + 2. * w / (a * h)).clamp(-1., 1.).acos();
                for _ in 0..60 {
                    let gs = g(s);
                    if gs == 0. {
                        break;
                    }
                    if (gs > 0.) == (a > 0.) {
                        hi = s;
                    } else {
                        lo = s;
                    }
                    let d = a * (1. - (2. * PI * s / h).cos());
                    let next = s - gs / d;
                    s = if d != 0. && next > lo && next < hi {
                        next
                    } else {
                        0.5 * (lo + hi)
                    };
                    if hi - lo < 1e-15 * h {
                        break;
                    }
                }
                s
            }
        };
        Some(s.clamp(0., h))
    }
}

/// Angle, rate and acceleration of one axis.
///
/// In the scan table's units (for example urad, urad/s, urad/s^2).
///
/// ```
/// let s = jm_hirdls::AxisState { angle: 1.0, rate: 0.0, accel: 0.0 };
/// assert_eq!(s.angle, 1.0);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct AxisState {
    /// Angle.
    pub angle: f64,
    /// Angular rate.
    pub rate: f64,
    /// Angular acceleration.
    pub accel: f64,
}

/// One axis over one interval: from `(th0, w0)` to `(th1, w1)` in `dt`.
///
/// ```
/// use jm_hirdls::{AccelProfile, Segment};
/// let s = Segment::new(0.0, 2.0, 0.0, 0.0, 4.0, 0.0);
/// assert_eq!((s.mid_rate(), s.a_first, s.a_second), (4.0, 4.0, -4.0));
/// let end = s.eval(AccelProfile::Versine, 2.0);
/// assert!((end.angle - 4.0).abs() < 1e-12 && end.rate.abs() < 1e-12);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Segment {
    /// Start time.
    pub t0: f64,
    /// Duration.
    pub dt: f64,
    /// Start angle.
    pub th0: f64,
    /// Start rate.
    pub w0: f64,
    /// End angle.
    pub th1: f64,
    /// End rate.
    pub w1: f64,
    /// First-half mean acceleration (Eq. 2).
    pub a_first: f64,
    /// Second-half mean acceleration (Eq. 3).
    pub a_second: f64,
}

impl Segment {
    /// The interval's accelerations by Eqs. 2 and 3.
    ///
    /// ```
    /// let s = jm_hirdls::Segment::new(0.0, 1.0, 0.0, 1.0, 1.0, 1.0);
    /// assert_eq!((s.a_first, s.a_second), (0.0, 0.0)); // case "A": constant rate
    /// ```
    #[must_use]
    pub fn new(t0: f64, dt: f64, th0: f64, w0: f64, th1: f64, w1: f64) -> Segment {
        let d = th1 - th0;
        Segment {
            t0,
            dt,
            th0,
            w0,
            th1,
            w1,
            a_first: 4. * d / (dt * dt) - (w1 + 3. * w0) / dt,
            a_second: (3. * w1 + w0) / dt - 4. * d / (dt * dt),
        }
    }

    /// The mid-point rate `w_m` (Eq. 1).
    ///
    /// ```
    /// assert_eq!(jm_hirdls::Segment::new(0.0, 2.0, 0.0, 1.0, 3.0, 1.0).mid_rate(), 2.0);
    /// ```
    #[must_use]
    pub fn mid_rate(&self) -> f64 {
        2. * (self.th1 - self.th0) / self.dt - (self.w1 + self.w0) / 2.
    }

    /// The mid-point angle (the same for every profile).
    ///
    /// ```
    /// assert_eq!(jm_hirdls::Segment::new(0.0, 2.0, 0.0, 0.0, 4.0, 0.0).mid_angle(), 2.0);
    /// ```
    #[must_use]
    pub fn mid_angle(&self) -> f64 {
        let h = self.dt / 2.;
        self.th0 + self.w0 * h + self.a_first * h * h / 2.
    }

    /// The two halves of the interval.
    pub(crate) fn halves(&self) -> [Half; 2] {
        let h = self.dt / 2.;
        [
            Half {
                t0: self.t0,
                th: self.th0,
                w: self.w0,
                a: self.a_first,
                h,
            },
            Half {
                t0: self.t0 + h,
                th: self.mid_angle(),
                w: self.mid_rate(),
                a: self.a_second,
                h,
            },
        ]
    }

    /// The state at time `t` within `[t0, t0 + dt]` (clamped to it).
    ///
    /// ```
    /// use jm_hirdls::{AccelProfile, Segment};
    /// let s = Segment::new(0.0, 2.0, 0.0, 0.0, 4.0, 0.0);
    /// assert_eq!(s.eval(AccelProfile::Constant, 1.0).angle, 2.0);
    /// ```
    #[must_use]
    pub fn eval(&self, profile: AccelProfile, t: f64) -> AxisState {
        let s = (t - self.t0).clamp(0., self.dt);
        let [first, second] = self.halves();
        if s < first.h {
            first.at(profile, s)
        } else {
            second.at(profile, s - first.h)
        }
    }
}

/// Which mirror axis.
///
/// ```
/// assert_ne!(jm_hirdls::MirrorAxis::Az, jm_hirdls::MirrorAxis::El);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum MirrorAxis {
    /// Azimuth.
    Az,
    /// Elevation.
    El,
}

impl MirrorAxis {
    /// `"az"` or `"el"`, as the reports and the command line write it.
    ///
    /// ```
    /// assert_eq!(jm_hirdls::MirrorAxis::El.name(), "el");
    /// ```
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            MirrorAxis::Az => "az",
            MirrorAxis::El => "el",
        }
    }
}

/// A scan table interpolated with one profile: evaluable at any time.
///
/// Outside the table the motion is extrapolated at constant rate, as jm's
/// tables are: before the first entry from the initial state, after the last
/// from the last entry's state (zero acceleration).
///
/// ```
/// use jm_hirdls::{AccelProfile, MirrorAxis, MirrorState, Motion, ScanTable};
/// let t = ScanTable::from_csv(MirrorState::default(), "dt,az,el,az_rate,el_rate\n2,4,0,0,0\n").unwrap();
/// let m = Motion::new(&t, AccelProfile::SineBell);
/// assert_eq!(m.duration(), 2.0);
/// assert!((m.eval(MirrorAxis::Az, 2.0).angle - 4.0).abs() < 1e-12);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Motion {
    profile: AccelProfile,
    initial: MirrorState,
    az: Vec<Segment>,
    el: Vec<Segment>,
}

impl Motion {
    /// Interpolates `table` with `profile`.
    ///
    /// ```
    /// # use jm_hirdls::{AccelProfile, MirrorState, Motion, ScanTable};
    /// let m = Motion::new(&ScanTable::new(MirrorState::default(), vec![]).unwrap(), AccelProfile::Constant);
    /// assert_eq!(m.duration(), 0.0);
    /// ```
    ///
    /// Its two segments per entry are allocated as any `Vec` is (a failure
    /// aborts the process): for a table of any size from outside,
    /// [`Motion::try_new`] reports it instead.
    #[must_use]
    pub fn new(table: &ScanTable, profile: AccelProfile) -> Motion {
        let n = table.entries().len();
        Motion::with_segments(table, profile, Vec::with_capacity(n), Vec::with_capacity(n))
    }

    /// Interpolates `table` with `profile`, its segments allocated
    /// fallibly: memory that cannot be had is an error (`table: has more
    /// entries than memory holds`), not an abort.
    ///
    /// ```
    /// # use jm_hirdls::{AccelProfile, MirrorState, Motion, ScanTable};
    /// let t = ScanTable::from_csv(MirrorState::default(), "dt,az,el,az_rate,el_rate\n2,4,0,0,0\n")?;
    /// let m = Motion::try_new(&t, AccelProfile::Constant)?;
    /// assert_eq!(m, Motion::new(&t, AccelProfile::Constant));
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn try_new(table: &ScanTable, profile: AccelProfile) -> Result<Motion, super::InputError> {
        let n = table.entries().len();
        let reserved = || {
            let mut v = Vec::new();
            v.try_reserve_exact(n)
                .map(|()| v)
                .map_err(|_| super::InputError::new("table", super::error::NO_MEMORY_ENTRIES))
        };
        Ok(Motion::with_segments(
            table,
            profile,
            reserved()?,
            reserved()?,
        ))
    }

    /// The motion, its segments pushed into `az` and `el` (each reserved
    /// for one per entry, so pushing allocates nothing).
    fn with_segments(
        table: &ScanTable,
        profile: AccelProfile,
        mut az: Vec<Segment>,
        mut el: Vec<Segment>,
    ) -> Motion {
        let mut prev = table.initial();
        let mut t0 = 0.;
        for e in table.entries() {
            az.push(Segment::new(
                t0,
                e.dt,
                prev.az,
                prev.az_rate,
                e.az,
                e.az_rate,
            ));
            el.push(Segment::new(
                t0,
                e.dt,
                prev.el,
                prev.el_rate,
                e.el,
                e.el_rate,
            ));
            t0 += e.dt;
            prev = e.state();
        }
        Motion {
            profile,
            initial: table.initial(),
            az,
            el,
        }
    }

    /// The profile used.
    ///
    /// ```
    /// # use jm_hirdls::{AccelProfile, MirrorState, Motion, ScanTable};
    /// # let m = Motion::new(&ScanTable::new(MirrorState::default(), vec![]).unwrap(), AccelProfile::Versine);
    /// assert_eq!(m.profile(), AccelProfile::Versine);
    /// ```
    #[must_use]
    pub fn profile(&self) -> AccelProfile {
        self.profile
    }

    /// The segments of one axis, one per entry.
    ///
    /// ```
    /// # use jm_hirdls::{AccelProfile, MirrorAxis, MirrorState, Motion, ScanTable};
    /// # let m = Motion::new(&ScanTable::new(MirrorState::default(), vec![]).unwrap(), AccelProfile::Versine);
    /// assert!(m.segments(MirrorAxis::El).is_empty());
    /// ```
    #[must_use]
    pub fn segments(&self, axis: MirrorAxis) -> &[Segment] {
        match axis {
            MirrorAxis::Az => &self.az,
            MirrorAxis::El => &self.el,
        }
    }

    /// Total duration (the sum of the entries' `dt`).
    ///
    /// ```
    /// # use jm_hirdls::{AccelProfile, MirrorState, Motion, ScanTable};
    /// # let m = Motion::new(&ScanTable::new(MirrorState::default(), vec![]).unwrap(), AccelProfile::Versine);
    /// assert_eq!(m.duration(), 0.0);
    /// ```
    #[must_use]
    pub fn duration(&self) -> f64 {
        self.az.last().map_or(0., |s| s.t0 + s.dt)
    }

    /// The number of rows [`Motion::samples`] gives at `rate_hz`: one every
    /// `1/rate_hz` from 0 to the end (inclusive when the duration is a whole
    /// number of steps). An error for a rate that is not positive and in the
    /// numeric domain, or more than [`MAX_SAMPLES`] rows.
    ///
    /// ```
    /// use jm_hirdls::{AccelProfile, MirrorState, Motion, ScanTable};
    /// let t = ScanTable::from_csv(MirrorState::default(), "dt,az,el,az_rate,el_rate\n2,4,0,0,0\n").unwrap();
    /// let m = Motion::new(&t, AccelProfile::Constant);
    /// assert_eq!(m.sample_count(10.0), Ok(21));
    /// assert_eq!(m.sample_count(1e9).unwrap_err().to_string(), "rate: gives more than 10^8 samples");
    /// ```
    pub fn sample_count(&self, rate_hz: f64) -> Result<usize, super::InputError> {
        positive_rate(rate_hz)?;
        let steps = (self.duration() * rate_hz + 1e-9).floor();
        if !(steps < MAX_SAMPLES as f64) {
            return Err(super::InputError::new(
                "rate",
                "gives more than 10^8 samples",
            ));
        }
        Ok(steps as usize + 1)
    }

    /// Samples both axes every `1/rate_hz` from 0 to the end, one row
    /// `(t, az, el)` at a time, in constant memory ([`Motion::sample_count`]
    /// rows; the same errors).
    ///
    /// ```
    /// use jm_hirdls::{AccelProfile, MirrorState, Motion, ScanTable};
    /// let t = ScanTable::from_csv(MirrorState::default(), "dt,az,el,az_rate,el_rate\n2,4,0,0,0\n").unwrap();
    /// let m = Motion::new(&t, AccelProfile::Constant);
    /// let last = m.samples(10.0).unwrap().last().unwrap();
    /// assert!((last.0 - 2.0).abs() < 1e-12 && (last.1.angle - 4.0).abs() < 1e-12);
    /// ```
    pub fn samples(&self, rate_hz: f64) -> Result<Samples<'_>, super::InputError> {
        let n = self.sample_count(rate_hz)?;
        Ok(Samples {
            motion: self,
            rate_hz,
            n,
            next: 0,
            az: Vec::new(),
            el: Vec::new(),
        })
    }

    /// All of [`Motion::samples`] in one `Vec`; memory that cannot be had
    /// is an error, not an abort.
    ///
    /// ```
    /// use jm_hirdls::{AccelProfile, MirrorState, Motion, ScanTable};
    /// let t = ScanTable::from_csv(MirrorState::default(), "dt,az,el,az_rate,el_rate\n2,4,0,0,0\n").unwrap();
    /// let rows = Motion::new(&t, AccelProfile::Constant).sample(10.0).unwrap();
    /// assert_eq!(rows.len(), 21);
    /// assert!((rows[20].1.angle - 4.0).abs() < 1e-12);
    /// ```
    pub fn sample(
        &self,
        rate_hz: f64,
    ) -> Result<Vec<(f64, AxisState, AxisState)>, super::InputError> {
        let rows = self.samples(rate_hz)?;
        let mut out = Vec::new();
        out.try_reserve_exact(rows.n)
            .map_err(|_| super::InputError::new("rate", super::error::NO_MEMORY_SAMPLES))?;
        out.extend(rows);
        Ok(out)
    }

    /// Samples `i0..=i1` of one axis at `rate_hz` into `out`, half-interval
    /// by half-interval.
    ///
    /// Within a half the profile's phase grows by a constant step per sample,
    /// so its sine and cosine advance by a rotation instead of a `sin_cos`
    /// call per sample; they are recomputed at the start of every half. A
    /// time on a boundary goes where [`Motion::eval`] puts it: a half's start
    /// to that half, a segment's end to that segment.
    fn fill_axis(
        &self,
        axis: MirrorAxis,
        rate_hz: f64,
        i0: usize,
        i1: usize,
        out: &mut Vec<AxisState>,
    ) {
        let segs = self.segments(axis);
        let t = |i: usize| i as f64 / rate_hz;
        let first = segs.partition_point(|s| s.t0 + s.dt < t(i0));
        let mut i = i0;
        for seg in &segs[first..] {
            if i > i1 {
                break;
            }
            let end = seg.t0 + seg.dt;
            for (k, half) in seg.halves().iter().enumerate() {
                let stop = |t: f64| {
                    if k == 0 {
                        t < half.t0 + half.h
                    } else {
                        t <= end
                    }
                };
                if i > i1 || !stop(t(i)) {
                    continue;
                }
                let speed = self.profile.phase(1., half.h);
                let (mut sn, mut cs) = (speed * (t(i) - half.t0)).sin_cos();
                let (sd, cd) = (speed / rate_hz).sin_cos();
                while i <= i1 && stop(t(i)) {
                    out.push(half.at_phase(self.profile, t(i) - half.t0, sn, cs));
                    (sn, cs) = (sn * cd + cs * sd, cs * cd - sn * sd);
                    i += 1;
                }
            }
        }
        out.extend((i..=i1).map(|i| self.eval(axis, t(i))));
    }

    /// The state of `axis` at time `t`.
    ///
    /// ```
    /// # use jm_hirdls::{AccelProfile, MirrorAxis, MirrorState, Motion, ScanTable};
    /// # let m = Motion::new(&ScanTable::new(MirrorState { el: 5.0, ..Default::default() }, vec![]).unwrap(), AccelProfile::Versine);
    /// assert_eq!(m.eval(MirrorAxis::El, 3.0).angle, 5.0); // an empty table holds the initial state
    /// ```
    #[must_use]
    pub fn eval(&self, axis: MirrorAxis, t: f64) -> AxisState {
        let segs = self.segments(axis);
        let (th, w) = match axis {
            MirrorAxis::Az => (self.initial.az, self.initial.az_rate),
            MirrorAxis::El => (self.initial.el, self.initial.el_rate),
        };
        let Some(last) = segs.last() else {
            return AxisState {
                angle: th,
                rate: w,
                accel: 0.,
            };
        };
        if t < 0. {
            return AxisState {
                angle: th + w * t,
                rate: w,
                accel: 0.,
            };
        }
        let end = last.t0 + last.dt;
        if t > end {
            return AxisState {
                angle: last.th1 + last.w1 * (t - end),
                rate: last.w1,
                accel: 0.,
            };
        }
        // The segment whose interval holds t (the last one for t == end).
        let i = segs
            .partition_point(|s| s.t0 + s.dt < t)
            .min(segs.len() - 1);
        segs[i].eval(self.profile, t)
    }
}

/// The most samples one request may take (C: hirdlsEmergencyMonitor): 10^8.
///
/// It bounds the sampling of a motion and the e-stop monitor (whose
/// `rate_hz` times the motion's duration must stay below it): a 100 s
/// table at 1 MHz.
///
/// ```
/// use jm_hirdls::{AccelProfile, MirrorState, Motion, ScanTable, MAX_SAMPLES};
/// let t = ScanTable::from_csv(MirrorState::default(), "dt,az,el,az_rate,el_rate\n1,4,0,0,0\n")?;
/// let m = Motion::new(&t, AccelProfile::Constant);
/// assert!(m.samples(MAX_SAMPLES as f64 / 2.0).is_ok()); // 1 s at 5e7 Hz: under the limit
/// assert!(m.samples(2.0 * MAX_SAMPLES as f64).is_err());
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub const MAX_SAMPLES: u64 = 100_000_000;

/// A sampling rate: positive and in the numeric domain.
pub(crate) fn positive_rate(rate_hz: f64) -> Result<(), super::InputError> {
    super::InputError::require(
        rate_hz > 0. && jm_core::problem::in_domain(rate_hz),
        "rate",
        "must be positive and finite, from 1e-100 to 1e100",
    )
}

/// The rows of [`Motion::samples`]: `(t, az, el)`, made 4,096 at a time.
///
/// ```
/// use jm_hirdls::{AccelProfile, MirrorState, Motion, ScanTable};
/// let t = ScanTable::from_csv(MirrorState::default(), "dt,az,el,az_rate,el_rate\n1,4,0,0,0\n").unwrap();
/// assert_eq!(Motion::new(&t, AccelProfile::Versine).samples(100.0).unwrap().len(), 101);
/// ```
#[derive(Debug)]
pub struct Samples<'a> {
    motion: &'a Motion,
    rate_hz: f64,
    n: usize,
    next: usize,
    az: Vec<AxisState>,
    el: Vec<AxisState>,
}

impl Iterator for Samples<'_> {
    type Item = (f64, AxisState, AxisState);

    fn next(&mut self) -> Option<Self::Item> {
        const CHUNK: usize = 4096;
        if self.next >= self.n {
            return None;
        }
        let k = self.next % CHUNK;
        if k == 0 {
            let i1 = (self.next + CHUNK).min(self.n) - 1;
            for (axis, buf) in [
                (MirrorAxis::Az, &mut self.az),
                (MirrorAxis::El, &mut self.el),
            ] {
                buf.clear();
                self.motion
                    .fill_axis(axis, self.rate_hz, self.next, i1, buf);
            }
        }
        let row = (self.next as f64 / self.rate_hz, self.az[k], self.el[k]);
        self.next += 1;
        Some(row)
    }

    fn size_hint(&self) -> (usize, Option<usize>) {
        let left = self.n - self.next;
        (left, Some(left))
    }
}

impl ExactSizeIterator for Samples<'_> {}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Entry;
    use approx::assert_relative_eq;

    const PROFILES: [AccelProfile; 3] = [
        AccelProfile::Constant,
        AccelProfile::SineBell,
        AccelProfile::Versine,
    ];

    fn table() -> ScanTable {
        let e = Entry::new;
        ScanTable::new(
            MirrorState {
                az: 0.,
                el: -100.,
                az_rate: 0.,
                el_rate: 5.,
            },
            vec![
                e(2.0, 30., -80., 10., 5.),
                e(1.0, 30., -60., 0., -20.),
                e(4.0, -10., 0., 0., 0.),
            ],
        )
        .unwrap()
    }

    /// Eqs. 1–3 reproduce each entry's end angle and rate, for all profiles.
    #[test]
    fn every_entry_is_reached_exactly() {
        let t = table();
        for p in PROFILES {
            let m = Motion::new(&t, p);
            let mut end = 0.;
            for e in t.entries() {
                end += e.dt;
                let (az, el) = (m.eval(MirrorAxis::Az, end), m.eval(MirrorAxis::El, end));
                assert_relative_eq!(az.angle, e.az, epsilon = 1e-10);
                assert_relative_eq!(az.rate, e.az_rate, epsilon = 1e-10);
                assert_relative_eq!(el.angle, e.el, epsilon = 1e-10);
                assert_relative_eq!(el.rate, e.el_rate, epsilon = 1e-10);
            }
        }
    }

    /// The profiles share the mid-point rate and angle, are continuous in
    /// angle and rate, and their peak accelerations are in the ratios
    /// 1 : PI/2 : 2.
    #[test]
    fn profiles_share_midpoints_and_scale_their_peaks() {
        let seg = Segment::new(1.0, 2.0, 3.0, -1.0, 5.0, 2.0);
        let mid = 2.0;
        let peaks: Vec<f64> = PROFILES
            .iter()
            .map(|&p| {
                let s = seg.eval(p, mid);
                assert_relative_eq!(s.rate, seg.mid_rate(), epsilon = 1e-12);
                assert_relative_eq!(s.angle, seg.mid_angle(), epsilon = 1e-12);
                let before = seg.eval(p, mid - 1e-9);
                assert_relative_eq!(before.angle, s.angle, epsilon = 1e-8);
                assert_relative_eq!(before.rate, s.rate, epsilon = 1e-7);
                // Peak over the first half (mean a_first), finely sampled.
                (0..=10_000)
                    .map(|i| seg.eval(p, 1.0 + i as f64 * 1e-4).accel.abs())
                    .fold(0., f64::max)
            })
            .collect();
        assert_relative_eq!(peaks[0], seg.a_first.abs(), epsilon = 1e-12);
        assert_relative_eq!(peaks[1] / peaks[0], PI / 2., epsilon = 1e-6);
        assert_relative_eq!(peaks[2] / peaks[0], 2., epsilon = 1e-6);
    }

    /// The rate is the derivative of the angle, and the acceleration that of
    /// the rate, in every half (central differences).
    #[test]
    fn derivatives_are_consistent() {
        let m = Motion::new(&table(), AccelProfile::SineBell);
        let h = 1e-6;
        for i in 1..700 {
            let t = i as f64 * 0.01 + 0.003;
            let (a, b, c) = (
                m.eval(MirrorAxis::El, t - h),
                m.eval(MirrorAxis::El, t),
                m.eval(MirrorAxis::El, t + h),
            );
            assert_relative_eq!(
                (c.angle - a.angle) / (2. * h),
                b.rate,
                epsilon = 1e-5,
                max_relative = 1e-6
            );
            assert_relative_eq!(
                (c.rate - a.rate) / (2. * h),
                b.accel,
                epsilon = 1e-3,
                max_relative = 1e-5
            );
        }
    }

    /// Sampling (rotated phases) agrees with eval (a sin_cos per call) at
    /// every sample, boundaries included, for every profile.
    #[test]
    fn sampling_matches_eval() {
        for p in PROFILES {
            let m = Motion::new(&table(), p);
            for hz in [4.0, 10.0, 97.0, 1000.0] {
                for (t, az, el) in m.sample(hz).unwrap() {
                    for (got, axis) in [(az, MirrorAxis::Az), (el, MirrorAxis::El)] {
                        let want = m.eval(axis, t);
                        assert_relative_eq!(got.angle, want.angle, epsilon = 1e-9);
                        assert_relative_eq!(got.rate, want.rate, epsilon = 1e-9);
                        assert_relative_eq!(got.accel, want.accel, epsilon = 1e-7);
                    }
                }
            }
        }
    }

    #[test]
    fn outside_the_table() {
        let m = Motion::new(&table(), AccelProfile::Constant);
        assert_eq!(
            m.eval(MirrorAxis::El, -1.0),
            AxisState {
                angle: -105.,
                rate: 5.,
                accel: 0.
            }
        );
        assert_eq!(m.eval(MirrorAxis::Az, 100.0).angle, -10.);
        assert_eq!(m.duration(), 7.0);
    }
}
