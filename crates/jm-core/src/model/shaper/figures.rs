//! What a shaper costs and how robust it is: the figures a printer's
//! calibration reports (smoothing, the largest acceleration for a given
//! smoothing, the vibration left over a damping range), and the robust
//! choice, the shortest design that keeps the vibration within a tolerance
//! over a range of periods and dampings.

use super::{Design, Mode, Shaper, ShaperError, MAX_RATIO};
use crate::domain::in_domain;

/// The defaults of a printer's calibration, in millimetres and seconds:
/// acceleration 5000 mm/s², square-corner velocity 5 mm/s, and a target
/// smoothing of 0.12 mm for [`Shaper::max_accel`]. Motions at other scales
/// (a telescope's degrees) give their own.
///
/// ```
/// use jm_core::shaper::PRINTER;
/// assert_eq!((PRINTER.accel, PRINTER.scv, PRINTER.smoothing), (5000.0, 5.0, 0.12));
/// ```
pub const PRINTER: Corner = Corner {
    accel: 5000.,
    scv: 5.,
    smoothing: 0.12,
};

/// The corner a shaper's smoothing is judged at: the acceleration, the
/// square-corner velocity, and the smoothing aimed at when the largest
/// acceleration is sought, in the motion's units (position and seconds).
///
/// ```
/// let c = jm_core::shaper::Corner { accel: 2.0, scv: 0.1, smoothing: 1e-3 };
/// assert_eq!(c.accel, 2.0);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Corner {
    /// The acceleration through the corner.
    pub accel: f64,
    /// The square-corner velocity: the speed kept through a 90° corner.
    pub scv: f64,
    /// The smoothing aimed at by [`Shaper::max_accel`].
    pub smoothing: f64,
}

impl Shaper {
    /// The smoothing: how far a shaped path strays from the commanded one
    /// at a corner, taken at `accel` and square-corner velocity `scv`.
    /// Each impulse delays the command by its time less the centroid
    /// `t_c` ([`Shaper::centroid`]), `d_i = t_i - t_c`. Through a 90°
    /// corner, an axis that starts at `scv` and accelerates at `accel` lags
    /// by `sqrt(2) * sum_{d_i >= 0} A_i (scv + accel/2 d_i) d_i`; through a
    /// reversal, by `sum A_i accel/2 d_i²`. The smoothing is the larger,
    /// as a printer's calibration reports it.
    ///
    /// ```
    /// use jm_core::shaper::{Design, Mode, Shaper};
    /// // ZV at 50 Hz: impulses 1/100 s apart, d = -+1/200 s.
    /// let zv = Shaper::design(Design::Zv, Mode { period: 0.02, zeta: 0.0 })?;
    /// let d = 1.0 / 200.0;
    /// let turn = 2f64.sqrt() * 0.5 * (5.0 + 2500.0 * d) * d; // 0.0619
    /// let reversal = 2500.0 * d * d; // 0.0625, the larger
    /// assert!((zv.smoothing(5000.0, 5.0) - reversal).abs() < 1e-15);
    /// // Faster through the corner, the turn is the larger.
    /// let turn = 2f64.sqrt() * 0.5 * (20.0 + 2500.0 * d) * d;
    /// assert!((zv.smoothing(5000.0, 20.0) - turn).abs() < 1e-15);
    /// # Ok::<(), jm_core::shaper::ShaperError>(())
    /// ```
    #[must_use]
    pub fn smoothing(&self, accel: f64, scv: f64) -> f64 {
        let (turn, reversal) = self.lags();
        let ninety = 2f64.sqrt() * (scv * turn.0 + 0.5 * accel * turn.1);
        ninety.max(0.5 * accel * reversal)
    }

    /// `(sum_{d >= 0} A d, sum_{d >= 0} A d²)` and `sum A d²`, over the
    /// impulses' delays from the centroid.
    fn lags(&self) -> ((f64, f64), f64) {
        let tc = self.centroid();
        let (mut s1, mut s2, mut all) = (0., 0., 0.);
        for (t, a) in self.times.iter().zip(&self.amplitudes) {
            let d = t - tc;
            if d >= 0. {
                s1 += a * d;
                s2 += a * d * d;
            }
            all += a * d * d;
        }
        ((s1, s2), all)
    }

    /// The largest acceleration whose [`smoothing`](Shaper::smoothing) at
    /// square-corner velocity `scv` is at most `target`. The smoothing is
    /// the larger of two lines in the acceleration, so this is exact: the
    /// smaller of the two lines' crossings of `target`. 0 when the corner
    /// speed alone already smooths by more than `target`; infinite for a
    /// single impulse, which does not smooth.
    ///
    /// ```
    /// use jm_core::shaper::{Design, Mode, Shaper};
    /// let mzv = Shaper::design(Design::Mzv, Mode { period: 1.0 / 60.0, zeta: 0.1 })?;
    /// let a = mzv.max_accel(0.12, 5.0);
    /// assert!((mzv.smoothing(a, 5.0) - 0.12).abs() < 1e-12);
    /// assert!(mzv.smoothing(1.01 * a, 5.0) > 0.12);
    /// # Ok::<(), jm_core::shaper::ShaperError>(())
    /// ```
    #[must_use]
    pub fn max_accel(&self, target: f64, scv: f64) -> f64 {
        let ((s1, s2), all) = self.lags();
        let r2 = 2f64.sqrt();
        let ninety = if s2 > 0. {
            (target - r2 * scv * s1) / (0.5 * r2 * s2)
        } else {
            f64::INFINITY
        };
        let reversal = if all > 0. {
            target / (0.5 * all)
        } else {
            f64::INFINITY
        };
        ninety.min(reversal).max(0.)
    }

    /// The largest vibration the shaper leaves at the actual `period` over
    /// a range of dampings `(zmin, zmax)`, judged at its two ends and its
    /// middle (as a printer's calibration judges 0.075 to 0.15 at 0.075,
    /// 0.1 and 0.15).
    ///
    /// ```
    /// use jm_core::shaper::{Design, Mode, Shaper};
    /// let zv = Shaper::design(Design::Zv, Mode { period: 1.0, zeta: 0.1 })?;
    /// let v = zv.vibration_over(1.0, (0.075, 0.15));
    /// // Zero at 0.1, more at either end.
    /// assert!(v > 0.01 && v == zv.residual(Mode { period: 1.0, zeta: 0.15 }).max(zv.residual(Mode { period: 1.0, zeta: 0.075 })));
    /// # Ok::<(), jm_core::shaper::ShaperError>(())
    /// ```
    #[must_use]
    pub fn vibration_over(&self, period: f64, (zmin, zmax): (f64, f64)) -> f64 {
        [zmin, 0.5 * (zmin + zmax), zmax]
            .into_iter()
            .map(|zeta| self.residual(Mode { period, zeta }))
            .fold(0., f64::max)
    }
}

/// The robust choice for a range of periods and dampings ([`robust`]).
///
/// ```
/// use jm_core::shaper::{robust, Design};
/// let r = robust((0.9, 1.1), (0.0, 0.0), 0.05)?.unwrap();
/// assert_eq!(r.design, Design::Ei { vtol: 0.05 });
/// assert!(r.design_mode.period < 0.9); // designed outside the range
/// # Ok::<(), jm_core::shaper::ShaperError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct Robust {
    /// The design chosen.
    pub design: Design,
    /// The mode it is designed for.
    pub design_mode: Mode,
    /// Its impulses.
    pub shaper: Shaper,
    /// The largest vibration it leaves over the ranges, checked at 1001
    /// periods and each judged damping.
    pub worst: f64,
}

/// The steps of the frequency-ratio scan that finds where a vibration
/// stays within a tolerance: 0.001.
const SCAN_STEP: f64 = 1e-3;

/// The intervals of the frequency ratio `r` (actual over design frequency,
/// from [`SCAN_STEP`] to [`MAX_RATIO`]) where a shaper designed for period
/// 1 leaves at most `vtol` (+5e-14, half the slack [`robust`] promises,
/// the rest for the rounding of the ratio) at damping `zeta`; each end found by
/// bisection from a scan in steps of [`SCAN_STEP`].
fn within(s: &Shaper, zeta: f64, vtol: f64) -> Vec<(f64, f64)> {
    let v = |r: f64| {
        s.residual(Mode {
            period: 1. / r,
            zeta,
        })
    };
    let inside = |r: f64| v(r) <= vtol + 5e-14;
    let cross = |mut a: f64, mut b: f64| {
        // inside(a) != inside(b); returns the last inside point.
        let a_in = inside(a);
        for _ in 0..45 {
            let m = 0.5 * (a + b);
            if inside(m) == a_in {
                a = m;
            } else {
                b = m;
            }
        }
        if a_in {
            a
        } else {
            b
        }
    };
    let n = (MAX_RATIO / SCAN_STEP) as usize;
    let mut out = Vec::new();
    let mut start: Option<f64> = None;
    let mut prev = (SCAN_STEP, inside(SCAN_STEP));
    if prev.1 {
        start = Some(SCAN_STEP);
    }
    for i in 2..=n {
        let r = i as f64 * SCAN_STEP;
        let now = inside(r);
        if now != prev.1 {
            let edge = cross(prev.0, r);
            if now {
                start = Some(edge);
            } else if let Some(a) = start.take() {
                out.push((a, edge));
            }
        }
        prev = (r, now);
    }
    if let Some(a) = start {
        out.push((a, MAX_RATIO));
    }
    out
}

/// The intersection of two sorted lists of disjoint intervals.
fn intersect(a: &[(f64, f64)], b: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let mut out = Vec::new();
    for &(a0, a1) in a {
        for &(b0, b1) in b {
            let (lo, hi) = (a0.max(b0), a1.min(b1));
            if lo < hi {
                out.push((lo, hi));
            }
        }
    }
    out
}

/// The robust choice: the shortest shaper, of any design, whose vibration
/// stays within `vtol` (to 1e-13, for the designs that leave exactly
/// `vtol` at their mode) at every period from `pmin` to `pmax` and every
/// damping from `zmin` to `zmax` (judged at its ends and middle, as
/// [`Shaper::vibration_over`]).
///
/// Every design whose impulses are all positive is tried (quarter-cycle
/// Posicast is not: its negative impulse makes a shaped move take a
/// fraction of the limits, so it costs more than its duration), for the
/// dampings `zmin`, the middle and `zmax`,
/// and for any design period, inside or outside the range. A design's
/// vibration depends only on the ratio of the actual frequency to its own,
/// so each is solved once at period 1: the ratios where it stays within
/// `vtol` at every judged damping are found (a scan in steps of 0.001 to a
/// ratio of 10, each edge bisected), and the shortest design period is the
/// smallest whose ratios `P/pmax` to `P/pmin` fit in one of them. The
/// choice is then checked at 1001 periods over the range and each judged
/// damping; `worst` is the largest vibration found. `None` when no design
/// covers the ranges. A design that does not exist at a damping
/// ([`ShaperError::NoDesign`]) is skipped.
///
/// Errors: a period range that is not `0 < pmin < pmax` within jm's
/// numeric domain is [`ShaperError::BadPeriodRange`]; a damping range not
/// `0 <= zmin <= zmax < 1`, [`ShaperError::BadZetaRange`]; `vtol` outside
/// `(0, 1)`, [`ShaperError::BadTolerance`].
///
/// ```
/// use jm_core::shaper::{robust, Design};
/// // ZV covers 0.99 to 1.01 and is the shortest design.
/// let r = robust((0.99, 1.01), (0.0, 0.0), 0.05)?.unwrap();
/// assert_eq!(r.design, Design::Zv);
/// assert!(r.worst <= 0.05 + 1e-13);
/// // A damping range too: a printer's 0.075 to 0.15.
/// let r = robust((1.0 / 52.0, 1.0 / 48.0), (0.075, 0.15), 0.05)?.unwrap();
/// assert!(r.worst <= 0.05 + 1e-13);
/// // Nothing covers a factor of 10.
/// assert_eq!(robust((0.1, 1.0), (0.0, 0.0), 0.05)?, None);
/// # Ok::<(), jm_core::shaper::ShaperError>(())
/// ```
pub fn robust(
    (pmin, pmax): (f64, f64),
    (zmin, zmax): (f64, f64),
    vtol: f64,
) -> Result<Option<Robust>, ShaperError> {
    let period = |p: f64| p > 0. && in_domain(p);
    if !(period(pmin) && period(pmax) && pmin < pmax) {
        return Err(ShaperError::BadPeriodRange);
    }
    let zeta = |z: f64| (0. ..1.).contains(&z) && in_domain(z);
    if !(zeta(zmin) && zeta(zmax) && zmin <= zmax) {
        return Err(ShaperError::BadZetaRange);
    }
    if !(vtol > 0. && vtol < 1. && in_domain(vtol)) {
        return Err(ShaperError::BadTolerance);
    }
    let judged = [zmin, 0.5 * (zmin + zmax), zmax];
    let k = pmax / pmin;
    // (duration, design, design damping, design period).
    let mut best: Option<(f64, Design, f64, f64)> = None;
    for d in Design::ALL.map(|d| d.with_vtol(vtol)) {
        for &zd in &judged {
            let Ok(unit) = Shaper::design(
                d,
                Mode {
                    period: 1.,
                    zeta: zd,
                },
            ) else {
                continue;
            };
            if unit.amplitudes().iter().any(|a| *a < 0.) {
                continue;
            }
            let mut ok = within(&unit, judged[0], vtol);
            for &z in &judged[1..] {
                ok = intersect(&ok, &within(&unit, z, vtol));
            }
            // Ratios P/pmax..P/pmin = x..k x inside [a, b]: x = a at best.
            let Some(x) = ok
                .iter()
                .filter(|(a, b)| b / a >= k)
                .map(|(a, _)| *a)
                .reduce(f64::min)
            else {
                continue;
            };
            let p = x * pmax;
            let duration = unit.duration() * p;
            if best.is_none_or(|b| duration < b.0) {
                best = Some((duration, d, zd, p));
            }
        }
    }
    let Some((_, design, zd, p)) = best else {
        return Ok(None);
    };
    let design_mode = Mode {
        period: p,
        zeta: zd,
    };
    let shaper = Shaper::design(design, design_mode)?;
    let worst = (0..=1000)
        .map(|i| pmin + (pmax - pmin) * i as f64 / 1000.)
        .flat_map(|q| judged.map(|z| shaper.residual(Mode { period: q, zeta: z })))
        .fold(0., f64::max);
    Ok(Some(Robust {
        design,
        design_mode,
        shaper,
        worst,
    }))
}
