//! Input shapers: a set of impulses whose convolution with a
//! command leaves little or no vibration of a resonant mode.
//!
//! A [`Shaper`] is impulse times from 0 and amplitudes that sum to 1. The
//! designs ([`Design`]) are the memo's Posicast (its approximate weight
//! `exp(-PI*zeta)`, impulses half the undamped period apart, exactly as
//! [`Posicast::weights`] and the 1999 code give them) and the shapers of
//! the literature the memo cites and of today's practice:
//!
//! - ZV, ZVD, ZVDD (Singer & Seering): zero vibration at the mode, and zero
//!   derivatives of it with respect to frequency (ZVD: first, ZVDD: first
//!   and second). Exact closed forms for any damping:
//!   `K = exp(-zeta*PI/sqrt(1 - zeta²))`, binomial weights `1, K, K², …`,
//!   impulses half a damped period `Td = P/sqrt(1 - zeta²)` apart.
//! - MZV: three impulses `0.375*Td` apart with zero vibration at the mode,
//!   shorter than ZVD (`0.75*Td` against `Td`), weights
//!   `1 - 1/sqrt(2)`, `(sqrt(2) - 1)*K'`, `(1 - 1/sqrt(2))*K'²` with
//!   `K' = exp(-0.75*zeta*PI/sqrt(1 - zeta²))`: exact for any damping (the
//!   decay of each impulse's contribution is cancelled by its weight).
//! - EI, 2-hump EI, 3-hump EI (Singhose): "extra insensitive", leaving a
//!   tolerated vibration `V_tol` (default 5%) at the mode, or zero for
//!   2-hump EI, in exchange for a wide band where the vibration stays below
//!   `V_tol`. Undamped they have Singhose's closed forms. Damped, each is
//!   solved from the full set of conditions that defines it: zero vibration
//!   at each of its zeros, `V_tol` with zero slope at each hump
//!   ([`Design::Ei`] lists them). Designs are computed in time normalised by
//!   the period, so they are the same at any unit of time. At 5% a design
//!   exists up to a damping of about 0.69 (EI), 0.44 (2-hump EI) and 0.27
//!   (3-hump EI): past it the curve that defines it no longer exists, and
//!   the design is [`ShaperError::NoDesign`].
//! - Smith's quarter-cycle Posicast ([`Design::PosicastQuarter`]) and the
//!   memo's "double-cycle" one, von Hoerner's even-cycle move written as a
//!   shaper ([`Design::PosicastDouble`]): exact for any damping.
//!
//! [`Shaper::residual`] is the percentage vibration of Singer & Seering,
//! the amplitude of the free oscillation a shaped step leaves, relative to
//! the unshaped step's, at any actual mode; [`Shaper::band`] is where it
//! stays at or below a tolerance. [`Shaper::for_modes`] cancels several
//! modes at once (one design for each, convolved: [`Shaper::convolve`]).
//!
//! Layer 1 (the model): uses the numeric domain and [`crate::mode`]'s
//! [`Mode`] and `Posicast`.

mod ei;
mod figures;
mod numeric;

pub use figures::{robust, Corner, Robust, PRINTER};

use crate::domain::in_domain;
/// The resonant mode a shaper is designed for (the crate's one [`Mode`],
/// re-exported here).
pub use crate::mode::Mode;
use crate::mode::Posicast;
use ei::{ei_damped, ei_undamped};
use std::f64::consts::PI;

/// The most modes one shaper may cancel ([`Shaper::for_modes`],
/// [`Shaper::for_designs`]; C:
/// `JM_MAX_MODES` per axis): the impulses of the modes' shapers multiply,
/// so at most 7^4 = 2401 (double-cycle Posicast), where 11 modes of ZV's
/// two already take minutes to solve and 14 more memory than there is.
///
/// ```
/// assert_eq!(jm_core::shaper::MAX_MODES, 4);
/// ```
pub const MAX_MODES: usize = 4;

/// The most impulses a shaper may have: [`MAX_MODES`] double-cycle
/// Posicasts' 7^4 (a shaper from [`Shaper::from_impulses`] is held to it).
///
/// ```
/// assert_eq!(jm_core::shaper::MAX_IMPULSES, 7usize.pow(4));
/// ```
pub const MAX_IMPULSES: usize = 2401;

/// A shaper's mode: `Ok` for a positive period and `0 <= zeta < 1`, both
/// in jm's numeric domain ([`in_domain`]: 0 or a magnitude from 1e-100 to
/// 1e100), as a Posicast mode's are. A subnormal period would give impulse
/// times and a sensitivity curve that are not numbers.
fn check(mode: &Mode) -> Result<(), ShaperError> {
    if !(mode.period > 0. && in_domain(mode.period)) {
        return Err(ShaperError::BadPeriod);
    }
    if !(mode.zeta >= 0. && mode.zeta < 1. && in_domain(mode.zeta)) {
        return Err(ShaperError::BadZeta);
    }
    Ok(())
}

/// Why a shaper cannot be designed.
///
/// ```
/// use jm_core::shaper::{Design, Mode, Shaper, ShaperError};
/// let e = Shaper::design(Design::Zv, Mode { period: 0.0, zeta: 0.0 }).unwrap_err();
/// assert_eq!(e, ShaperError::BadPeriod);
/// assert_eq!(e.to_string(), "the period must be positive, from 1e-100 to 1e100");
/// // Subnormal, and beyond jm's numeric domain:
/// for period in [1e-310, 1e-101, 1e101, f64::INFINITY] {
///     assert_eq!(Shaper::design(Design::Zv, Mode { period, zeta: 0.0 }), Err(ShaperError::BadPeriod));
/// }
/// assert_eq!(Shaper::design(Design::Zv, Mode { period: 1.0, zeta: 1e-310 }), Err(ShaperError::BadZeta));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum ShaperError {
    /// The period is not positive or outside jm's numeric domain
    /// (`1e-100..=1e100`).
    #[error("the period must be positive, from 1e-100 to 1e100")]
    BadPeriod,
    /// The damping ratio is not in `[0, 1)`, or is below 1e-100 and not 0.
    #[error("the damping ratio must be 0, or from 1e-100 to below 1")]
    BadZeta,
    /// The vibration tolerance is not in `(0, 1)`, or is below 1e-100.
    #[error("the vibration tolerance must be from 1e-100 to below 1")]
    BadTolerance,
    /// More than [`MAX_MODES`] modes for one shaper.
    #[error("at most 4 modes may be shaped at once (their impulses multiply)")]
    TooManyModes,
    /// No EI design of this kind exists at this damping: its vibration
    /// curve (the humps and zeros that define it) no longer exists there.
    #[error("no EI shaper of this kind exists at this damping")]
    NoDesign,
    /// A period range that is not two periods from 1e-100 to 1e100, the
    /// smaller first ([`robust`]).
    #[error("the period range must be two periods from 1e-100 to 1e100, the smaller first")]
    BadPeriodRange,
    /// A damping range that is not two damping ratios in `[0, 1)`, the
    /// smaller first ([`robust`]).
    #[error("the damping range must be two damping ratios from 0 to below 1, the smaller first")]
    BadZetaRange,
    /// Impulses given to [`Shaper::from_impulses`] that are not a shaper.
    #[error("impulses must be finite, at most 2401, times from 0 increasing, amplitudes summing to a positive number")]
    BadImpulses,
}

/// Which shaper to design for a mode.
///
/// ```
/// use jm_core::shaper::Design;
/// assert_eq!(Design::ALL.map(Design::name), ["zv", "zvd", "zvdd", "mzv", "ei", "2hump_ei", "3hump_ei", "posicast", "posicast_quarter", "posicast_double"]);
/// assert_eq!("2hump_ei".parse::<Design>(), Ok(Design::TwoHumpEi { vtol: 0.05 }));
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum Design {
    /// Zero vibration: two impulses half a damped period apart.
    Zv,
    /// Zero vibration and zero derivative: three impulses over `Td`.
    Zvd,
    /// Zero vibration and zero first and second derivatives: four impulses.
    Zvdd,
    /// Modified ZV: three impulses over `0.75*Td`.
    Mzv,
    /// Extra insensitive: three impulses, vibration `vtol` at the mode and
    /// zero derivative there (a hump), zero at a frequency either side.
    Ei {
        /// The tolerated vibration (fraction, default 0.05).
        vtol: f64,
    },
    /// Two-hump EI: four impulses; zero vibration at the mode, then on
    /// either side a hump of height `vtol` and a zero beyond it.
    TwoHumpEi {
        /// The tolerated vibration.
        vtol: f64,
    },
    /// Three-hump EI: five impulses; a hump of height `vtol` at the mode,
    /// then on either side a zero, a hump of height `vtol` and a zero.
    ThreeHumpEi {
        /// The tolerated vibration.
        vtol: f64,
    },
    /// The memo's half-cycle Posicast: weights `(A, B)` of
    /// [`Posicast::weights`] half an undamped period apart.
    Posicast,
    /// Smith's quarter-cycle Posicast, as the memo describes it: a positive
    /// impulse, a negative one an eighth of a (damped) period later and a
    /// positive one at a quarter, amplitudes `1 + 1/sqrt(2)`,
    /// `-(1 + sqrt(2))`, `1 + 1/sqrt(2)` undamped ("amplitude greater than
    /// unity (1.707)"), exact for any damping. A shaped move keeps its
    /// limits by giving the inner move `1/sum|A|` of them.
    PosicastQuarter,
    /// Double-cycle Posicast, the memo's name for von Hoerner's even-cycle
    /// technique: his step move accelerates for one whole cycle and
    /// decelerates for the next, the second half duplicating the first, so
    /// its velocity is a triangle two cycles long, the convolution of two
    /// one-cycle boxes (a force held for exactly one period leaves no
    /// vibration, the memo's eq. 11 and footnote 8). As a shaper, each box
    /// is sampled at quarter cycles (`0, Td/4, Td/2, 3Td/4`, weights
    /// decaying as `exp(-zeta*w*t)`), so the set is seven impulses over
    /// `1.5*Td`, weights `1, 2, 3, 4, 3, 2, 1` (/16) undamped. It cancels
    /// the mode doubly (zero vibration and derivative, as ZVD), exactly for
    /// any damping. Undamped it also cancels the mode's second and third
    /// harmonics exactly; damped it does not (the weights follow the mode's
    /// decay, not the faster one of a harmonic): at `zeta = 0.1` a mode two
    /// or three times as fast, with the same damping, is left 0.24% or
    /// 1.27%. All impulses are positive, so it keeps the limits. Slow, as
    /// the memo says: one and a half cycles against ZVD's one.
    PosicastDouble,
}

/// The largest frequency ratio [`Shaper::band`] searches to.
///
/// ```
/// use jm_core::shaper::{Design, Mode, Shaper, MAX_RATIO};
/// let damped = Mode { period: 1.0, zeta: 0.9 };
/// let (_, hi) = Shaper::design(Design::Zv, damped)?.band(damped, 0.05).unwrap();
/// assert_eq!(hi, MAX_RATIO); // within 5% however fast the mode
/// # Ok::<(), jm_core::shaper::ShaperError>(())
/// ```
pub const MAX_RATIO: f64 = 10.;

/// The default vibration tolerance of the EI family: 5%.
///
/// ```
/// use jm_core::shaper::{Design, Mode, Shaper, DEFAULT_VTOL};
/// let s = Shaper::design(Design::Ei { vtol: DEFAULT_VTOL }, Mode { period: 1.0, zeta: 0.0 })?;
/// assert!((s.residual(Mode { period: 1.0, zeta: 0.0 }) - 0.05).abs() < 1e-12);
/// # Ok::<(), jm_core::shaper::ShaperError>(())
/// ```
pub const DEFAULT_VTOL: f64 = 0.05;

impl Design {
    /// Every design, the EI family at [`DEFAULT_VTOL`].
    pub const ALL: [Design; 10] = [
        Design::Zv,
        Design::Zvd,
        Design::Zvdd,
        Design::Mzv,
        Design::Ei { vtol: DEFAULT_VTOL },
        Design::TwoHumpEi { vtol: DEFAULT_VTOL },
        Design::ThreeHumpEi { vtol: DEFAULT_VTOL },
        Design::Posicast,
        Design::PosicastQuarter,
        Design::PosicastDouble,
    ];

    /// The design's name (`jm shapers` and `--shaper`).
    ///
    /// ```
    /// assert_eq!(jm_core::shaper::Design::Mzv.name(), "mzv");
    /// ```
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Design::Zv => "zv",
            Design::Zvd => "zvd",
            Design::Zvdd => "zvdd",
            Design::Mzv => "mzv",
            Design::Ei { .. } => "ei",
            Design::TwoHumpEi { .. } => "2hump_ei",
            Design::ThreeHumpEi { .. } => "3hump_ei",
            Design::Posicast => "posicast",
            Design::PosicastQuarter => "posicast_quarter",
            Design::PosicastDouble => "posicast_double",
        }
    }

    /// The same design with vibration tolerance `vtol` (the EI family; the
    /// others have none and are returned as they are).
    ///
    /// ```
    /// use jm_core::shaper::Design;
    /// assert_eq!(Design::Ei { vtol: 0.05 }.with_vtol(0.1), Design::Ei { vtol: 0.1 });
    /// assert_eq!(Design::Zvd.with_vtol(0.1), Design::Zvd);
    /// ```
    #[must_use]
    pub fn with_vtol(self, vtol: f64) -> Design {
        match self {
            Design::Ei { .. } => Design::Ei { vtol },
            Design::TwoHumpEi { .. } => Design::TwoHumpEi { vtol },
            Design::ThreeHumpEi { .. } => Design::ThreeHumpEi { vtol },
            d => d,
        }
    }

    /// The tolerance the design leaves at its mode, if it has one: `vtol`
    /// for EI and 3-hump EI, 0 for the zero-vibration designs and 2-hump EI.
    ///
    /// ```
    /// use jm_core::shaper::Design;
    /// assert_eq!(Design::ThreeHumpEi { vtol: 0.05 }.residual_at_mode(), 0.05);
    /// assert_eq!(Design::TwoHumpEi { vtol: 0.05 }.residual_at_mode(), 0.0);
    /// ```
    #[must_use]
    pub fn residual_at_mode(self) -> f64 {
        match self {
            Design::Ei { vtol } | Design::ThreeHumpEi { vtol } => vtol,
            _ => 0.,
        }
    }
}

/// A name that is no design ([`Design`]'s `FromStr`): the name as given,
/// and a message listing the designs.
///
/// ```
/// let e = "zz".parse::<jm_core::shaper::Design>().unwrap_err();
/// assert_eq!(e.name(), "zz");
/// assert!(e.to_string().starts_with("unknown shaper `zz` (one of zv, zvd,"));
/// ```
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ParseDesignError {
    name: String,
}

impl ParseDesignError {
    /// The name that was given.
    ///
    /// ```
    /// assert_eq!("ZV".parse::<jm_core::shaper::Design>().unwrap_err().name(), "ZV");
    /// ```
    #[must_use]
    pub fn name(&self) -> &str {
        &self.name
    }
}

impl std::fmt::Display for ParseDesignError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "unknown shaper `{}` (one of ", self.name)?;
        for (i, d) in Design::ALL.iter().enumerate() {
            let sep = if i == 0 { "" } else { ", " };
            write!(f, "{sep}{}", d.name())?;
        }
        f.write_str(")")
    }
}

impl std::error::Error for ParseDesignError {}

impl std::str::FromStr for Design {
    type Err = ParseDesignError;

    /// A design by its name ([`Design::name`]), the EI family at
    /// [`DEFAULT_VTOL`].
    ///
    /// ```
    /// use jm_core::shaper::Design;
    /// assert_eq!("mzv".parse::<Design>(), Ok(Design::Mzv));
    /// assert!("MZV".parse::<Design>().is_err());
    /// ```
    fn from_str(s: &str) -> Result<Design, ParseDesignError> {
        Design::ALL
            .into_iter()
            .find(|d| d.name() == s)
            .ok_or_else(|| ParseDesignError { name: s.into() })
    }
}

/// A shaper: impulse times from 0, increasing, and amplitudes summing to 1.
///
/// ```
/// use jm_core::shaper::{Design, Mode, Shaper};
/// let zvd = Shaper::design(Design::Zvd, Mode { period: 1.0, zeta: 0.0 })?;
/// assert_eq!(zvd.times(), [0.0, 0.5, 1.0]);
/// assert_eq!(zvd.amplitudes(), [0.25, 0.5, 0.25]);
/// assert!(zvd.residual(Mode { period: 1.0, zeta: 0.0 }) < 1e-15);
/// # Ok::<(), jm_core::shaper::ShaperError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(try_from = "Impulses")
)]
pub struct Shaper {
    times: Vec<f64>,
    amplitudes: Vec<f64>,
}

/// A shaper as it is read (feature `serde`): its impulses, checked by
/// [`Shaper::from_impulses`].
#[cfg(feature = "serde")]
#[derive(serde::Deserialize)]
struct Impulses {
    times: Vec<f64>,
    amplitudes: Vec<f64>,
}

#[cfg(feature = "serde")]
impl TryFrom<Impulses> for Shaper {
    type Error = ShaperError;
    fn try_from(i: Impulses) -> Result<Shaper, ShaperError> {
        Shaper::from_impulses(&i.times, &i.amplitudes)
    }
}

/// Binomial weights `C(n, k) K^k`, normalised.
fn binomial(n: usize, k: f64) -> Vec<f64> {
    let mut w = vec![1.0];
    for _ in 0..n {
        let mut next = vec![0.; w.len() + 1];
        for (i, x) in w.iter().enumerate() {
            next[i] += x;
            next[i + 1] += x * k;
        }
        w = next;
    }
    let sum: f64 = w.iter().sum();
    w.iter().map(|x| x / sum).collect()
}

impl Shaper {
    /// Designs `design` for `mode` (module docs).
    ///
    /// ```
    /// use jm_core::shaper::{Design, Mode, Shaper};
    /// let mode = Mode { period: 1.0, zeta: 0.1 };
    /// for d in Design::ALL {
    ///     let s = Shaper::design(d, mode)?;
    ///     assert!((s.amplitudes().iter().sum::<f64>() - 1.0).abs() < 1e-12);
    ///     assert_eq!(s.times()[0], 0.0);
    /// }
    /// # Ok::<(), jm_core::shaper::ShaperError>(())
    /// ```
    pub fn design(design: Design, mode: Mode) -> Result<Shaper, ShaperError> {
        check(&mode)?;
        let td = mode.damped_period();
        let root = (1. - mode.zeta * mode.zeta).sqrt();
        let k = (-mode.zeta * PI / root).exp();
        let spaced = |w: Vec<f64>, step: f64| Shaper {
            times: (0..w.len()).map(|i| i as f64 * step).collect(),
            amplitudes: w,
        };
        Ok(match design {
            Design::Zv => spaced(binomial(1, k), 0.5 * td),
            Design::Zvd => spaced(binomial(2, k), 0.5 * td),
            Design::Zvdd => spaced(binomial(3, k), 0.5 * td),
            Design::Mzv => {
                let k = (-0.75 * mode.zeta * PI / root).exp();
                let a1 = 1. - 1. / 2f64.sqrt();
                let w = [a1, (2f64.sqrt() - 1.) * k, a1 * k * k];
                let sum: f64 = w.iter().sum();
                spaced(w.iter().map(|x| x / sum).collect(), 0.375 * td)
            }
            Design::PosicastQuarter => {
                // B_i = A_i exp(zeta w t_i) cancel as the undamped ones do:
                // B_1 = B_3 = 1, B_2 = -sqrt(2), at phases 0, PI/4, PI/2.
                let e = (-0.25 * mode.zeta * PI / root).exp(); // exp(-zeta w Td/8)
                let w = [1., -(2f64.sqrt()) * e, e * e];
                let sum: f64 = w.iter().sum();
                spaced(w.iter().map(|x| x / sum).collect(), 0.125 * td)
            }
            Design::PosicastDouble => {
                // One damped cycle's box sampled at quarters has equal
                // B_i = A_i exp(zeta w t_i) at phases 0, PI/2, PI, 3PI/2,
                // summing to zero (undamped, also at 2w and 3w). The set is that box
                // convolved with itself: B = 1, 2, 3, 4, 3, 2, 1.
                let e = (-0.5 * mode.zeta * PI / root).exp(); // exp(-zeta w Td/4)
                let w: Vec<f64> = [1., 2., 3., 4., 3., 2., 1.]
                    .iter()
                    .zip(0..)
                    .map(|(b, i)| b * e.powi(i))
                    .collect();
                let sum: f64 = w.iter().sum();
                spaced(w.iter().map(|x| x / sum).collect(), 0.25 * td)
            }
            Design::Posicast => {
                let (a, b) = Posicast::new(mode).weights();
                Shaper {
                    times: vec![0., 0.5 * mode.period],
                    amplitudes: vec![a, b],
                }
            }
            Design::Ei { vtol } | Design::TwoHumpEi { vtol } | Design::ThreeHumpEi { vtol } => {
                if !(vtol > 0. && vtol < 1. && in_domain(vtol)) {
                    return Err(ShaperError::BadTolerance);
                }
                if mode.zeta == 0. {
                    ei_undamped(design, vtol, td)
                } else {
                    ei_damped(design, vtol, mode)?
                }
            }
        })
    }

    /// A shaper from its impulses: `times` from 0, strictly increasing, and
    /// `amplitudes` of the same length, which are divided by their sum (a
    /// published table often gives them unnormalised). Both finite, at most
    /// [`MAX_IMPULSES`] impulses, and the sum positive; anything else is
    /// [`ShaperError::BadImpulses`].
    ///
    /// ```
    /// use jm_core::shaper::{Mode, Shaper, ShaperError};
    /// let zv = Shaper::from_impulses(&[0.0, 0.5], &[1.0, 1.0])?;
    /// assert_eq!(zv.amplitudes(), [0.5, 0.5]);
    /// assert!(zv.residual(Mode { period: 1.0, zeta: 0.0 }) < 1e-15);
    /// assert_eq!(Shaper::from_impulses(&[0.5, 0.0], &[1.0, 1.0]), Err(ShaperError::BadImpulses));
    /// # Ok::<(), ShaperError>(())
    /// ```
    pub fn from_impulses(times: &[f64], amplitudes: &[f64]) -> Result<Shaper, ShaperError> {
        let sum: f64 = amplitudes.iter().sum();
        let ok = !times.is_empty()
            && times.len() == amplitudes.len()
            && times.len() <= MAX_IMPULSES
            && times[0] == 0.
            && times.iter().all(|t| t.is_finite())
            && times.windows(2).all(|p| p[0] < p[1])
            && amplitudes.iter().all(|a| a.is_finite())
            && sum > 0.
            && sum.is_finite();
        if !ok {
            return Err(ShaperError::BadImpulses);
        }
        Ok(Shaper {
            times: times.to_vec(),
            amplitudes: amplitudes.iter().map(|a| a / sum).collect(),
        })
    }

    /// The impulse times, from 0.
    ///
    /// ```
    /// use jm_core::shaper::{Design, Mode, Shaper};
    /// let zv = Shaper::design(Design::Zv, Mode { period: 2.0, zeta: 0.0 })?;
    /// assert_eq!(zv.times(), [0.0, 1.0]);
    /// # Ok::<(), jm_core::shaper::ShaperError>(())
    /// ```
    #[must_use]
    pub fn times(&self) -> &[f64] {
        &self.times
    }

    /// The impulse amplitudes (summing to 1).
    ///
    /// ```
    /// use jm_core::shaper::{Design, Mode, Shaper};
    /// let zv = Shaper::design(Design::Zv, Mode { period: 2.0, zeta: 0.0 })?;
    /// assert_eq!(zv.amplitudes(), [0.5, 0.5]);
    /// # Ok::<(), jm_core::shaper::ShaperError>(())
    /// ```
    #[must_use]
    pub fn amplitudes(&self) -> &[f64] {
        &self.amplitudes
    }

    /// The sum of the amplitudes' magnitudes: 1 unless an impulse is
    /// negative (quarter-cycle Posicast: `3 + 2 sqrt(2)` undamped). A shaped
    /// command's velocity and acceleration are at most this many times the
    /// inner move's.
    ///
    /// ```
    /// use jm_core::shaper::{Design, Mode, Shaper};
    /// let mode = Mode { period: 1.0, zeta: 0.0 };
    /// assert_eq!(Shaper::design(Design::Zvd, mode)?.gain(), 1.0);
    /// let q = Shaper::design(Design::PosicastQuarter, mode)?;
    /// assert!((q.gain() - (3.0 + 2.0 * 2f64.sqrt())).abs() < 1e-12);
    /// # Ok::<(), jm_core::shaper::ShaperError>(())
    /// ```
    #[must_use]
    pub fn gain(&self) -> f64 {
        self.amplitudes.iter().map(|a| a.abs()).sum()
    }

    /// The time from the first impulse to the last: what the shaper adds
    /// to a move.
    ///
    /// ```
    /// use jm_core::shaper::{Design, Mode, Shaper};
    /// let mode = Mode { period: 1.0, zeta: 0.0 };
    /// assert_eq!(Shaper::design(Design::Zvdd, mode)?.duration(), 1.5);
    /// assert_eq!(Shaper::design(Design::Mzv, mode)?.duration(), 0.75);
    /// # Ok::<(), jm_core::shaper::ShaperError>(())
    /// ```
    #[must_use]
    pub fn duration(&self) -> f64 {
        self.times.last().copied().unwrap_or(0.)
    }

    /// The amplitude-weighted mean time of the impulses. Timing a shaped
    /// command about it keeps a ramp's position where the unshaped one is.
    ///
    /// ```
    /// use jm_core::shaper::{Design, Mode, Shaper};
    /// let zvd = Shaper::design(Design::Zvd, Mode { period: 1.0, zeta: 0.0 })?;
    /// assert_eq!(zvd.centroid(), 0.5);
    /// # Ok::<(), jm_core::shaper::ShaperError>(())
    /// ```
    #[must_use]
    pub fn centroid(&self) -> f64 {
        self.times
            .iter()
            .zip(&self.amplitudes)
            .map(|(t, a)| t * a)
            .sum()
    }

    /// The shaper that cancels several modes at once: `design` for each of
    /// `modes`, convolved ([`Shaper::convolve`]), so that it cancels what
    /// each of them cancels (zero residual at every mode, for the
    /// zero-vibration designs). More than [`MAX_MODES`] modes is
    /// [`ShaperError::TooManyModes`], before anything is designed (the
    /// impulses multiply: 7 for a double-cycle Posicast, so 7^k for k
    /// modes); none is the single unit impulse, which shapes nothing. A
    /// different design for each mode is [`Shaper::for_designs`].
    ///
    /// ```
    /// use jm_core::shaper::{Design, Shaper, ShaperError, MAX_MODES};
    /// use jm_core::Mode;
    /// let modes = [Mode::new(1.0, 0.0), Mode::new(0.3, 0.05), Mode::new(0.11, 0.02)];
    /// let s = Shaper::for_modes(&modes, Design::Zvd)?;
    /// assert_eq!(s.times().len(), 27); // 3 impulses per mode
    /// for m in modes {
    ///     assert!(s.residual(m) < 1e-12, "{m:?}: {}", s.residual(m));
    /// }
    /// // Each mode alone is left, by ZVD for another mode, far from still.
    /// let one = Shaper::design(Design::Zvd, modes[0])?;
    /// assert!(one.residual(modes[1]) > 0.1);
    /// assert_eq!(Shaper::for_modes(&[], Design::Zv)?.amplitudes(), [1.0]);
    /// let five = [modes[0]; MAX_MODES + 1];
    /// assert_eq!(Shaper::for_modes(&five, Design::Zv), Err(ShaperError::TooManyModes));
    /// # Ok::<(), ShaperError>(())
    /// ```
    pub fn for_modes(modes: &[Mode], design: Design) -> Result<Shaper, ShaperError> {
        if modes.len() > MAX_MODES {
            return Err(ShaperError::TooManyModes);
        }
        modes.iter().try_fold(Shaper::unit(), |out, &m| {
            Ok(out.convolve(&Shaper::design(design, m)?))
        })
    }

    /// The shaper for several modes at once, a design of its own for each
    /// mode: each design for its mode, convolved ([`Shaper::convolve`]), as
    /// [`Shaper::for_modes`] (at most [`MAX_MODES`]; none is the unit
    /// impulse).
    ///
    /// ```
    /// use jm_core::shaper::{Design, Mode, Shaper, ShaperError, MAX_MODES};
    /// let (m1, m2) = (Mode { period: 1.0, zeta: 0.0 }, Mode { period: 0.3, zeta: 0.05 });
    /// let both = Shaper::for_designs(&[(Design::Zv, m1), (Design::Zvd, m2)])?;
    /// assert_eq!(both.times().len(), 6);
    /// assert!(both.residual(m1) < 1e-12 && both.residual(m2) < 1e-12);
    /// assert_eq!(Shaper::for_designs(&[])?.amplitudes(), [1.0]);
    /// let five = [(Design::Zv, m1); MAX_MODES + 1];
    /// assert_eq!(Shaper::for_designs(&five), Err(ShaperError::TooManyModes));
    /// # Ok::<(), jm_core::shaper::ShaperError>(())
    /// ```
    pub fn for_designs(designs: &[(Design, Mode)]) -> Result<Shaper, ShaperError> {
        if designs.len() > MAX_MODES {
            return Err(ShaperError::TooManyModes);
        }
        designs.iter().try_fold(Shaper::unit(), |out, &(d, m)| {
            Ok(out.convolve(&Shaper::design(d, m)?))
        })
    }

    /// The single unit impulse at 0, which shapes nothing.
    fn unit() -> Shaper {
        Shaper {
            times: vec![0.],
            amplitudes: vec![1.],
        }
    }

    /// The shaper for two modes at once: every pair of impulses, times
    /// added and amplitudes multiplied (sorted by time, coincident impulses
    /// merged). It cancels what each of the two cancels.
    ///
    /// ```
    /// use jm_core::shaper::{Design, Mode, Shaper};
    /// let (m1, m2) = (Mode { period: 1.0, zeta: 0.0 }, Mode { period: 0.3, zeta: 0.05 });
    /// let both = Shaper::design(Design::Zv, m1)?.convolve(&Shaper::design(Design::Zvd, m2)?);
    /// assert_eq!(both.times().len(), 6);
    /// assert!(both.residual(m1) < 1e-12 && both.residual(m2) < 1e-12);
    /// # Ok::<(), jm_core::shaper::ShaperError>(())
    /// ```
    #[must_use]
    pub fn convolve(&self, other: &Shaper) -> Shaper {
        let mut pairs: Vec<(f64, f64)> = Vec::new();
        for (t, a) in self.times.iter().zip(&self.amplitudes) {
            for (u, b) in other.times.iter().zip(&other.amplitudes) {
                pairs.push((t + u, a * b));
            }
        }
        pairs.sort_by(|x, y| x.0.total_cmp(&y.0));
        let mut out = Shaper {
            times: Vec::new(),
            amplitudes: Vec::new(),
        };
        let scale = self.duration() + other.duration();
        for (t, a) in pairs {
            match out.times.last() {
                Some(&last) if (t - last).abs() <= 1e-12 * scale => {
                    *out.amplitudes.last_mut().expect("a time has an amplitude") += a;
                }
                _ => {
                    out.times.push(t);
                    out.amplitudes.push(a);
                }
            }
        }
        out
    }

    /// The vibration the shaper leaves at an actual `mode`: the amplitude
    /// of the free oscillation after the last impulse, relative to one
    /// unshaped impulse's (Singer & Seering's percentage vibration,
    /// `exp(-zeta w t_n) |sum A_i exp(zeta w t_i) exp(i w_d t_i)|`).
    ///
    /// ```
    /// use jm_core::shaper::{Design, Mode, Shaper};
    /// let zv = Shaper::design(Design::Zv, Mode { period: 1.0, zeta: 0.0 })?;
    /// assert!(zv.residual(Mode { period: 1.0, zeta: 0.0 }) < 1e-15);
    /// // A mode 20% slower than designed for: |cos(PI*0.5/1.2)|.
    /// let v = zv.residual(Mode { period: 1.2, zeta: 0.0 });
    /// assert!((v - (std::f64::consts::PI / 2.4).cos().abs()).abs() < 1e-15);
    /// # Ok::<(), jm_core::shaper::ShaperError>(())
    /// ```
    #[must_use]
    pub fn residual(&self, mode: Mode) -> f64 {
        self.vibration(2. * PI / mode.period, mode.zeta)
    }

    /// `|V|` at angular frequency `w` and damping `zeta`.
    fn vibration(&self, w: f64, zeta: f64) -> f64 {
        let (c, s) = phasor(&self.times, &self.amplitudes, w, zeta).0;
        c.hypot(s)
    }

    /// The sensitivity curve: the residual at actual/design frequency ratio
    /// `r` (the mode's frequency times `r`, its damping as designed) for
    /// each `r` in `ratios`.
    ///
    /// ```
    /// use jm_core::shaper::{Design, Mode, Shaper};
    /// let mode = Mode { period: 1.0, zeta: 0.0 };
    /// let v = Shaper::design(Design::Zvd, mode)?.sensitivity(mode, &[0.8, 1.0, 1.2]);
    /// assert!(v[1] < 1e-15 && v[0] > 0.0 && v[2] > 0.0);
    /// # Ok::<(), jm_core::shaper::ShaperError>(())
    /// ```
    #[must_use]
    pub fn sensitivity(&self, design: Mode, ratios: &[f64]) -> Vec<f64> {
        ratios
            .iter()
            .map(|r| {
                self.residual(Mode {
                    period: design.period / r,
                    zeta: design.zeta,
                })
            })
            .collect()
    }

    /// The band of actual/design frequency ratios around 1 where the
    /// residual stays at or below `vtol`: `(low, high)`, found by bisection
    /// to 1e-12 from a scan in steps of 0.001 (so a dip narrower than that
    /// outside the band is not counted), and searched up to a ratio of
    /// [`MAX_RATIO`] (a heavily damped mode can stay within `vtol` beyond:
    /// the band is then reported to end there). `None` if the residual at
    /// the design mode is already above `vtol`.
    ///
    /// ```
    /// use jm_core::shaper::{Design, Mode, Shaper};
    /// let mode = Mode { period: 1.0, zeta: 0.0 };
    /// let (lo, hi) = Shaper::design(Design::Zv, mode)?.band(mode, 0.05).unwrap();
    /// // ZV: |cos(PI r/2)| <= 0.05 for r within 1 -+ (2/PI) asin(0.05).
    /// let half = 2.0 / std::f64::consts::PI * 0.05f64.asin();
    /// assert!((lo - (1.0 - half)).abs() < 1e-9 && (hi - (1.0 + half)).abs() < 1e-9);
    /// # Ok::<(), jm_core::shaper::ShaperError>(())
    /// ```
    #[must_use]
    pub fn band(&self, design: Mode, vtol: f64) -> Option<(f64, f64)> {
        let v = |r: f64| self.sensitivity(design, &[r])[0];
        // Rounding at the mode itself: a zero-vibration design is 0 to 1e-15.
        if !(v(1.) <= vtol + 1e-12) {
            return None;
        }
        let edge = |dir: f64| {
            let (mut inside, mut r) = (1., 1.);
            loop {
                let next = r + dir * 1e-3;
                if next > MAX_RATIO {
                    return MAX_RATIO;
                }
                if !(next > 0.) || v(next) > vtol {
                    let (mut a, mut b) = (inside, next.max(f64::MIN_POSITIVE));
                    for _ in 0..60 {
                        let m = 0.5 * (a + b);
                        if v(m) <= vtol {
                            a = m;
                        } else {
                            b = m;
                        }
                    }
                    return a;
                }
                inside = next;
                r = next;
            }
        };
        Some((edge(-1.), edge(1.)))
    }
}

/// The complex vibration `sum A_i exp(zeta w t_i) exp(i w_d t_i)` at
/// frequency `w`, scaled by `exp(-zeta w t_n)`, as `(re, im)`, and its
/// derivative with respect to `w`, `(d re, d im)`.
fn phasor(times: &[f64], amps: &[f64], w: f64, zeta: f64) -> ((f64, f64), (f64, f64)) {
    let root = (1. - zeta * zeta).sqrt();
    let wd = w * root;
    let tn = times.last().copied().unwrap_or(0.);
    let (mut c, mut s, mut dc, mut ds) = (0., 0., 0., 0.);
    for (t, a) in times.iter().zip(amps) {
        // exp(zeta w (t - t_n)): bounded by 1, so long shapers do not overflow.
        let e = a * (zeta * w * (t - tn)).exp();
        let (sin, cos) = (wd * t).sin_cos();
        c += e * cos;
        s += e * sin;
        let g = zeta * (t - tn);
        dc += e * (g * cos - root * t * sin);
        ds += e * (g * sin + root * t * cos);
    }
    ((c, s), (dc, ds))
}
