//! Resonant modes from a measurement, and the shaper that cancels them.
//!
//! [`identify`] takes sample times and one or more signal columns (an
//! acceleration, a position error, …) recorded either as a **free decay**
//! (the record starting when the excitation ends, e.g. at the end of a
//! move) or as the response to a **sweep** (a chirp), and finds up to
//! [`MAX_MODES`] lightly damped modes: each one's undamped frequency,
//! period and damping ratio, with uncertainties.
//!
//! Everything is computed in normalised units: times are counted in mean
//! sample steps from the first sample, and each column is divided by its
//! largest magnitude, so nothing depends on the unit of time or of the
//! signal (a telescope's 0.5–10 s modes sampled at 20 Hz and a machine's
//! 20–200 Hz modes sampled at kHz are the same problem). The results are
//! converted back to the times' unit at the end.
//!
//! Three estimates, each mode reported from the best that holds
//! ([`Method`]):
//!
//! 1. **Spectral** (always): each column is detrended (its least-squares
//!    line removed), its last 10% tapered by a half cosine (so the record's
//!    end does not leak; a free decay's start is kept whole), zero-padded to
//!    a power of two of at least four times the samples (at most
//!    [`MAX_FFT`]) and transformed by a radix-2 FFT; the columns' power
//!    spectra are summed. Peaks are the local maxima between two cycles per
//!    record and 0.45 cycles per sample that stand out by 3 dB from the
//!    lowest point between them and any higher peak. Those that reach
//!    1/1000 of the highest peak and thirty times the spectrum's median
//!    (the noise floor: white noise passes it in one bin in 10^9) stand
//!    out on their own: the [`Options::max_modes`] highest of them are
//!    reported when no fit below is accepted (none is
//!    [`IdentifyError::NoModes`]). The candidates for the fits reach only
//!    1e-6 of the highest and ten times the median (white noise passes it
//!    in about one bin in a thousand): the `2 max_modes + 2` highest of
//!    them and the former, and the fits decide which are modes. A free decay's
//!    spectrum near its peak is a Lorentzian, `P ∝ 1/((w - w_d)² + s²)`
//!    with `s = zeta*w_n`, so `1/P` is fitted by a parabola over the
//!    half-power points (linear least squares): its vertex is the damped
//!    frequency `w_d`, its width `s`. The standard errors come from that
//!    fit's residual and covariance. This estimate is biased when the
//!    record is shorter than the decay (the window widens the peak) and
//!    for a forced response (the excitation's spectrum shapes the peak).
//! 2. **Time domain** (a free decay): the sum of the modes' damped
//!    sinusoids plus a straight line, per column, is fitted to the samples by
//!    nonlinear least squares (Levenberg–Marquardt over each mode's
//!    `ln w_n` and `zeta`, the amplitudes and phases solved linearly at
//!    every step: variable projection), started from the spectral
//!    estimates. The samples are thinned to about ten per period of the
//!    fastest mode, and at most [`MAX_FIT_ROWS`] values (samples times
//!    columns) are fitted, the first of the record. Standard errors: the
//!    residual variance times the inverse of `J^T J` (J the Jacobian of the
//!    projected residual). The fit is accepted when it explains at least
//!    90% of the signals' variance and every mode stays within a factor
//!    1.25 of its start, `0 <= zeta < 0.95`, with a standard error of its
//!    damping smaller than the damping. The modes are chosen among the
//!    candidates by forward selection on the fit's information criterion
//!    (BIC): the candidate that lowers it most is added while one does and
//!    leaves at most 90% of the variance left unexplained, so that a
//!    sidelobe or a noise bump is not reported and a weak, fast-decaying
//!    mode whose peak is lower than such bumps is still found.
//! 3. **Frequency response** (a sweep whose input column is given,
//!    [`Options::input`]): the ratio of each response's spectrum to the
//!    input's, where the input has at least 5% of its largest magnitude, is
//!    fitted by `c0 + c1 s + sum (a_k + b_k s)/(s² + 2 zeta_k w_k s + w_k²)`
//!    (`s = i w`; real coefficients, so a displacement, velocity or
//!    acceleration response are all of this form), weighted by the input's
//!    magnitude (the output error), by the same nonlinear least squares.
//!    Accepted when it explains at least half of the weighted variance, with
//!    the same bounds on the modes and the same selection among the
//!    candidates.
//!
//! The reported mode is the time-domain fit if accepted, else the
//! frequency-response fit if accepted, else the spectral estimate: a fitted
//! model that explains the record is unbiased where the spectral estimate
//! is not. Its uncertainty (`*_sigma`) is the larger of the chosen fit's
//! standard error and the difference between it and the spectral estimate
//! (which also covers a model that fits but is not quite the right one).
//!
//! [`recommend`] then designs every shaper ([`Design::ALL`]) for each mode
//! alone and, with several modes, the same design for all of them at once
//! ([`Shaper::for_modes`]), and picks one by the rule given there.
//!
//! Bounded work: at most [`MAX_SAMPLES`] samples and [`MAX_COLUMNS`]
//! columns, one FFT of at most [`MAX_FFT`] points per column, and at most
//! 100 Levenberg–Marquardt steps over at most [`MAX_FIT_ROWS`] values.
//!
//! Layer 5 (the tools): uses [`jm_core::shaper`] only.

use jm_core::shaper::{Design, Mode, Shaper, ShaperError, DEFAULT_VTOL, MAX_MODES};
use std::f64::consts::PI;

/// The fewest samples [`identify`] takes.
///
/// ```
/// use jm_sim::identify::{identify, IdentifyError, Options, MIN_SAMPLES};
/// let t: Vec<f64> = (0..MIN_SAMPLES - 1).map(|i| i as f64).collect();
/// let e = identify(&t, &[&t], &Options::default()).unwrap_err();
/// assert_eq!(e, IdentifyError::TooFewSamples { n: 15 });
/// ```
pub const MIN_SAMPLES: usize = 16;

/// The most samples [`identify`] takes: 2^21 = 2,097,152 (35 minutes at
/// 1 kHz, 29 hours at 20 Hz), so memory (a few hundred MB at most) and
/// time (seconds) are bounded.
///
/// ```
/// assert_eq!(jm_sim::identify::MAX_SAMPLES, 2_097_152);
/// ```
pub const MAX_SAMPLES: usize = 1 << 21;

/// The most signal columns [`identify`] takes.
///
/// ```
/// use jm_sim::identify::{identify, IdentifyError, Options, MAX_COLUMNS};
/// let t: Vec<f64> = (0..32).map(|i| i as f64).collect();
/// let cols = vec![&t[..]; MAX_COLUMNS + 1];
/// let e = identify(&t, &cols, &Options::default()).unwrap_err();
/// assert_eq!(e, IdentifyError::TooManyColumns { n: 17 });
/// ```
pub const MAX_COLUMNS: usize = 16;

/// The largest FFT [`identify`] computes: 2^22 points.
///
/// ```
/// assert_eq!(jm_sim::identify::MAX_FFT, 4_194_304);
/// ```
pub const MAX_FFT: usize = 1 << 22;

/// The most values (samples times columns) a nonlinear fit takes.
///
/// ```
/// assert_eq!(jm_sim::identify::MAX_FIT_ROWS, 100_000);
/// ```
pub const MAX_FIT_ROWS: usize = 100_000;

/// How far one time step may differ from the mean step: 10% of it (the
/// spectrum assumes uniform sampling).
///
/// ```
/// use jm_sim::identify::{identify, IdentifyError, Options};
/// let mut t: Vec<f64> = (0..32).map(|i| i as f64).collect();
/// t[20] += 0.3;
/// let e = identify(&t, &[&t], &Options::default()).unwrap_err();
/// assert_eq!(e, IdentifyError::NotUniform { index: 20 });
/// ```
pub const MAX_STEP_DEVIATION: f64 = 0.1;

/// Why a record could not be identified, or a shaper not recommended.
/// Indices count from 0: `index` is a sample, `column` a signal column.
///
/// ```
/// use jm_sim::identify::{identify, IdentifyError, Options};
/// let t: Vec<f64> = (0..32).map(|i| i as f64).collect();
/// let short = vec![0.0; 31];
/// let e = identify(&t, &[&short], &Options::default()).unwrap_err();
/// assert_eq!(e, IdentifyError::LengthMismatch { column: 0, len: 31, expected: 32 });
/// assert_eq!(e.to_string(), "signal column 0 has 31 samples, the times 32");
/// ```
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum IdentifyError {
    /// No signal column.
    #[error("no signal column: give the times and at least one signal")]
    NoSignal,
    /// More than [`MAX_COLUMNS`] signal columns.
    #[error("{n} signal columns: at most 16")]
    TooManyColumns {
        /// How many were given.
        n: usize,
    },
    /// Fewer than [`MIN_SAMPLES`] samples.
    #[error("{n} samples: at least 16 are needed")]
    TooFewSamples {
        /// How many were given.
        n: usize,
    },
    /// More than [`MAX_SAMPLES`] samples.
    #[error("{n} samples: at most 2097152 (2^21)")]
    TooManySamples {
        /// How many were given.
        n: usize,
    },
    /// A signal column's length differs from the times'.
    #[error("signal column {column} has {len} samples, the times {expected}")]
    LengthMismatch {
        /// The column.
        column: usize,
        /// Its length.
        len: usize,
        /// The times' length.
        expected: usize,
    },
    /// A time is NaN or infinite.
    #[error("time {index} is not finite")]
    TimeNotFinite {
        /// The sample.
        index: usize,
    },
    /// A signal value is NaN or infinite.
    #[error("signal column {column}, sample {index} is not finite")]
    SignalNotFinite {
        /// The column.
        column: usize,
        /// The sample.
        index: usize,
    },
    /// A time is not after the one before it.
    #[error("time {index} is not after the one before it")]
    NotIncreasing {
        /// The sample.
        index: usize,
    },
    /// The last time minus the first is not a finite positive number.
    #[error("the record's span (last time minus first) is not finite")]
    SpanNotFinite,
    /// The step to a sample differs from the mean step by more than
    /// [`MAX_STEP_DEVIATION`] of it.
    #[error("the step to time {index} differs from the mean step by more than 10%")]
    NotUniform {
        /// The sample.
        index: usize,
    },
    /// [`Options::input`] names a column that is not there, or the only one.
    #[error("input column {column}: there are {n} signal columns, and a response is needed besides the input")]
    BadInputColumn {
        /// The column named.
        column: usize,
        /// How many there are.
        n: usize,
    },
    /// [`Options::max_modes`] is not from 1 to [`MAX_MODES`].
    #[error("at most {0} modes asked for: must be from 1 to 4")]
    BadMaxModes(usize),
    /// Every response column is constant (or a straight line).
    #[error("the signals are constant (or straight lines): nothing to identify")]
    NoSignalVariation,
    /// No resonant peak stands out of the spectrum.
    #[error("no resonant peak stands out of the spectrum")]
    NoModes,
    /// No mode given to [`recommend`].
    #[error("no mode to shape")]
    NoModesToShape,
    /// A mode or tolerance a shaper cannot be designed for.
    #[error(transparent)]
    Shaper(#[from] ShaperError),
}

/// What [`identify`] looks for, and in which columns.
///
/// ```
/// let o = jm_sim::identify::Options::default();
/// assert_eq!((o.max_modes, o.input), (4, None));
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct Options {
    /// The most modes to report (1 to [`MAX_MODES`]; default 4): the
    /// highest peaks of the spectrum.
    pub max_modes: usize,
    /// The signal column (from 0) that is the excitation of a sweep (the
    /// commanded position, say): then it is not searched for modes itself,
    /// and the frequency-response fit is tried. Default none.
    pub input: Option<usize>,
}

impl Default for Options {
    fn default() -> Options {
        Options {
            max_modes: MAX_MODES,
            input: None,
        }
    }
}

impl Options {
    /// The same options, reporting at most `max_modes` modes.
    ///
    /// ```
    /// let o = jm_sim::identify::Options::default().with_max_modes(2);
    /// assert_eq!((o.max_modes, o.input), (2, None));
    /// ```
    #[must_use]
    pub fn with_max_modes(self, max_modes: usize) -> Options {
        Options { max_modes, ..self }
    }

    /// The same options, with signal column `input` (from 0) as the
    /// excitation of a sweep, or none.
    ///
    /// ```
    /// let o = jm_sim::identify::Options::default().with_input(Some(1));
    /// assert_eq!((o.max_modes, o.input), (4, Some(1)));
    /// ```
    #[must_use]
    pub fn with_input(self, input: Option<usize>) -> Options {
        Options { input, ..self }
    }
}

/// Which estimate a mode is reported from (module docs).
///
/// ```
/// assert_eq!(jm_sim::identify::Method::TimeDomain.name(), "time_domain");
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
#[non_exhaustive]
pub enum Method {
    /// The Lorentzian fit of the spectral peak.
    Spectral,
    /// The damped-sinusoid fit of a free decay.
    TimeDomain,
    /// The fit of the response-to-input frequency response.
    FrequencyResponse,
}

impl Method {
    /// The method's name: `spectral`, `time_domain` or `frequency_response`.
    ///
    /// ```
    /// assert_eq!(jm_sim::identify::Method::FrequencyResponse.name(), "frequency_response");
    /// ```
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Method::Spectral => "spectral",
            Method::TimeDomain => "time_domain",
            Method::FrequencyResponse => "frequency_response",
        }
    }
}

/// One estimate of a mode: undamped frequency (per unit of the times, Hz
/// for seconds) and damping ratio, with standard errors.
///
/// ```
/// let e = jm_sim::identify::Estimate { frequency: 2.0, zeta: 0.1, frequency_sigma: 0.01, zeta_sigma: 0.005 };
/// assert_eq!(e.mode().period, 0.5);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Estimate {
    /// The undamped natural frequency, `w_n/(2 PI)`.
    pub frequency: f64,
    /// The damping ratio.
    pub zeta: f64,
    /// The frequency's standard error.
    pub frequency_sigma: f64,
    /// The damping ratio's standard error.
    pub zeta_sigma: f64,
}

impl Estimate {
    /// The mode as the shapers take it: undamped period `1/frequency`.
    ///
    /// ```
    /// let e = jm_sim::identify::Estimate { frequency: 4.0, zeta: 0.02, frequency_sigma: 0.0, zeta_sigma: 0.0 };
    /// assert_eq!(e.mode(), jm_core::shaper::Mode { period: 0.25, zeta: 0.02 });
    /// ```
    #[must_use]
    pub fn mode(&self) -> Mode {
        Mode {
            period: 1. / self.frequency,
            zeta: self.zeta,
        }
    }
}

/// An identified mode: the reported estimate ([`Method`]) and the ones it
/// was chosen from.
///
/// ```
/// use jm_sim::identify::{Estimate, IdentifiedMode, Method};
/// let e = Estimate { frequency: 2.0, zeta: 0.1, frequency_sigma: 0.02, zeta_sigma: 0.01 };
/// let m = IdentifiedMode::from_estimates(e, None, None);
/// assert_eq!((m.frequency, m.period, m.method), (2.0, 0.5, Method::Spectral));
/// assert!((m.period_sigma - 0.005).abs() < 1e-15); // sigma_f / f²
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[non_exhaustive]
pub struct IdentifiedMode {
    /// The undamped natural frequency (per unit of the times).
    pub frequency: f64,
    /// The undamped period, `1/frequency`.
    pub period: f64,
    /// The damping ratio.
    pub zeta: f64,
    /// The frequency's uncertainty (module docs).
    pub frequency_sigma: f64,
    /// The period's uncertainty, `frequency_sigma/frequency²`.
    pub period_sigma: f64,
    /// The damping ratio's uncertainty.
    pub zeta_sigma: f64,
    /// Which estimate is reported.
    pub method: Method,
    /// The spectral peak's estimate.
    pub spectral: Estimate,
    /// The time-domain fit's, if it was accepted.
    pub time_domain: Option<Estimate>,
    /// The frequency-response fit's, if it was accepted.
    pub frequency_response: Option<Estimate>,
}

impl IdentifiedMode {
    /// The mode reported from its estimates: the time-domain one if there
    /// is one, else the frequency-response one, else the spectral one; the
    /// uncertainties are the larger of the chosen one's standard errors and
    /// its difference from the spectral estimate.
    ///
    /// ```
    /// use jm_sim::identify::{Estimate, IdentifiedMode, Method};
    /// let s = Estimate { frequency: 2.0, zeta: 0.12, frequency_sigma: 0.05, zeta_sigma: 0.01 };
    /// let t = Estimate { frequency: 2.01, zeta: 0.1, frequency_sigma: 0.001, zeta_sigma: 0.001 };
    /// let m = IdentifiedMode::from_estimates(s, Some(t), None);
    /// assert_eq!(m.method, Method::TimeDomain);
    /// assert_eq!(m.frequency, 2.01);
    /// assert!((m.frequency_sigma - 0.01).abs() < 1e-12 && (m.zeta_sigma - 0.02).abs() < 1e-12);
    /// ```
    #[must_use]
    pub fn from_estimates(
        spectral: Estimate,
        time_domain: Option<Estimate>,
        frequency_response: Option<Estimate>,
    ) -> IdentifiedMode {
        let (method, e) = match (time_domain, frequency_response) {
            (Some(t), _) => (Method::TimeDomain, t),
            (None, Some(r)) => (Method::FrequencyResponse, r),
            (None, None) => (Method::Spectral, spectral),
        };
        let fs = e
            .frequency_sigma
            .max((e.frequency - spectral.frequency).abs());
        let zs = e.zeta_sigma.max((e.zeta - spectral.zeta).abs());
        IdentifiedMode {
            frequency: e.frequency,
            period: 1. / e.frequency,
            zeta: e.zeta,
            frequency_sigma: fs,
            period_sigma: fs / (e.frequency * e.frequency),
            zeta_sigma: zs,
            method,
            spectral,
            time_domain,
            frequency_response,
        }
    }

    /// The mode as the shapers take it.
    ///
    /// ```
    /// use jm_sim::identify::{Estimate, IdentifiedMode};
    /// let e = Estimate { frequency: 0.5, zeta: 0.05, frequency_sigma: 0.0, zeta_sigma: 0.0 };
    /// assert_eq!(IdentifiedMode::from_estimates(e, None, None).mode().period, 2.0);
    /// ```
    #[must_use]
    pub fn mode(&self) -> Mode {
        Mode {
            period: self.period,
            zeta: self.zeta,
        }
    }
}

/// What [`identify`] found: the modes, by frequency, and the summed power
/// spectrum it found them in (for a plot).
///
/// ```
/// # use jm_sim::identify::{identify, Options};
/// # let t: Vec<f64> = (0..400).map(|i| i as f64 * 0.05).collect();
/// # let y: Vec<f64> = t.iter().map(|t| (-0.1 * t).exp() * (2.0 * std::f64::consts::PI * t).cos()).collect();
/// let found = identify(&t, &[&y], &Options::default())?;
/// assert_eq!(found.spectrum.frequency.len(), found.spectrum.power.len());
/// # Ok::<(), jm_sim::identify::IdentifyError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct Identification {
    /// The modes, lowest frequency first.
    pub modes: Vec<IdentifiedMode>,
    /// The spectrum, thinned to at most 4097 points by taking each span's
    /// largest value (so no peak is lost).
    pub spectrum: Spectrum,
}

/// A power spectrum: frequencies (per unit of the times) from 0 to the
/// Nyquist frequency, and the power at each, relative to its largest.
///
/// ```
/// let s = jm_sim::identify::Spectrum { frequency: vec![0.0, 1.0], power: vec![1.0, 0.5] };
/// assert_eq!(s.power[0], 1.0);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Spectrum {
    /// The frequencies.
    pub frequency: Vec<f64>,
    /// The relative power.
    pub power: Vec<f64>,
}

/// Finds the resonant modes of a record (module docs): `t` the sample
/// times, `signals` the columns (each as long as `t`).
///
/// ```
/// use jm_sim::identify::{identify, Method, Options};
/// use std::f64::consts::PI;
/// // A free decay at 20 Hz: a 0.8 Hz mode, zeta 0.03.
/// let (f, zeta) = (0.8, 0.03);
/// let (wn, wd) = (2.0 * PI * f, 2.0 * PI * f * (1.0 - zeta * zeta as f64).sqrt());
/// let t: Vec<f64> = (0..2000).map(|i| i as f64 / 20.0).collect();
/// let y: Vec<f64> = t.iter().map(|t| (-zeta * wn * t).exp() * (wd * t).cos()).collect();
/// let found = identify(&t, &[&y], &Options::default())?;
/// assert_eq!(found.modes.len(), 1);
/// let m = found.modes[0];
/// assert_eq!(m.method, Method::TimeDomain);
/// assert!((m.frequency - f).abs() < 1e-9 * f && (m.zeta - zeta).abs() < 1e-9);
/// assert!((m.period - 1.25).abs() < 1e-5);
/// # Ok::<(), jm_sim::identify::IdentifyError>(())
/// ```
pub fn identify(
    t: &[f64],
    signals: &[&[f64]],
    options: &Options,
) -> Result<Identification, IdentifyError> {
    let h = check(t, signals, options)?;
    let n = t.len();
    // Normalised times: mean steps from the first sample.
    let tau: Vec<f64> = t.iter().map(|x| (x - t[0]) / h).collect();
    let responses: Vec<usize> = (0..signals.len())
        .filter(|&c| Some(c) != options.input)
        .collect();
    let prepared: Vec<Vec<f64>> = responses
        .iter()
        .map(|&c| prepare(&tau, signals[c]))
        .collect();
    if prepared.iter().all(|c| c.iter().all(|v| *v == 0.)) {
        return Err(IdentifyError::NoSignalVariation);
    }
    let m = (4 * n)
        .next_power_of_two()
        .clamp(n.next_power_of_two(), MAX_FFT);
    let mut buf = vec![(0., 0.); m];
    let mut power = vec![0.; m / 2 + 1];
    for col in &prepared {
        load(&mut buf, col);
        fft(&mut buf);
        for (p, (re, im)) in power.iter_mut().zip(&buf) {
            *p += re * re + im * im;
        }
    }
    // The peaks that stand out on their own (reported when no fit is
    // accepted), and the candidates for the fits: twice as many peaks as
    // modes sought and two more, down to a lower floor.
    let strong = find_peaks(&power, n, m, options.max_modes, 30., 1e-3);
    if strong.is_empty() {
        return Err(IdentifyError::NoModes);
    }
    let mut peaks = find_peaks(&power, n, m, 2 * options.max_modes + 2, 10., 1e-6);
    for k in &strong {
        if !peaks.contains(k) {
            peaks.push(*k);
        }
    }
    // Spectral estimates in rad/sample.
    let spectral: Vec<Est> = peaks.iter().map(|&k| lorentzian(&power, k, m)).collect();
    let starts: Vec<(f64, f64)> = spectral.iter().map(|e| (e.w, e.zeta)).collect();
    // A sweep's record is not a free decay: only its frequency response is
    // fitted.
    let time = match options.input {
        None => time_fit(&tau, &prepared, &starts, options.max_modes),
        Some(_) => None,
    };
    let response = match options.input {
        Some(c) => {
            let input = prepare(&tau, signals[c]);
            frequency_response_fit(&mut buf, &input, &prepared, &starts, options.max_modes)
        }
        None => None,
    };
    // Back to the times' unit: w rad/sample is w/(2 PI h) per unit.
    let unit = |e: &Est| Estimate {
        frequency: e.w / (2. * PI * h),
        zeta: e.zeta,
        frequency_sigma: e.w_sigma / (2. * PI * h),
        zeta_sigma: e.zeta_sigma,
    };
    // With an accepted fit, the candidates it left out are not modes;
    // without one, the peaks that stand out on their own are reported.
    let fitted = time.as_ref().or(response.as_ref());
    let mut modes: Vec<IdentifiedMode> = (0..spectral.len())
        .filter(|&k| match fitted {
            Some(v) => v[k].is_some(),
            None => strong.contains(&peaks[k]),
        })
        .map(|k| {
            IdentifiedMode::from_estimates(
                unit(&spectral[k]),
                time.as_ref().and_then(|v| v[k].as_ref()).map(unit),
                response.as_ref().and_then(|v| v[k].as_ref()).map(unit),
            )
        })
        .collect();
    modes.sort_by(|a, b| a.frequency.total_cmp(&b.frequency));
    Ok(Identification {
        modes,
        spectrum: thin_spectrum(&power, m, h),
    })
}

/// Checks the record and options; returns the mean step.
fn check(t: &[f64], signals: &[&[f64]], options: &Options) -> Result<f64, IdentifyError> {
    if signals.is_empty() {
        return Err(IdentifyError::NoSignal);
    }
    if signals.len() > MAX_COLUMNS {
        return Err(IdentifyError::TooManyColumns { n: signals.len() });
    }
    if !(1..=MAX_MODES).contains(&options.max_modes) {
        return Err(IdentifyError::BadMaxModes(options.max_modes));
    }
    if let Some(c) = options.input {
        if c >= signals.len() || signals.len() < 2 {
            return Err(IdentifyError::BadInputColumn {
                column: c,
                n: signals.len(),
            });
        }
    }
    let n = t.len();
    if n < MIN_SAMPLES {
        return Err(IdentifyError::TooFewSamples { n });
    }
    if n > MAX_SAMPLES {
        return Err(IdentifyError::TooManySamples { n });
    }
    for (column, s) in signals.iter().enumerate() {
        if s.len() != n {
            return Err(IdentifyError::LengthMismatch {
                column,
                len: s.len(),
                expected: n,
            });
        }
    }
    if let Some(index) = t.iter().position(|x| !x.is_finite()) {
        return Err(IdentifyError::TimeNotFinite { index });
    }
    for (column, s) in signals.iter().enumerate() {
        if let Some(index) = s.iter().position(|x| !x.is_finite()) {
            return Err(IdentifyError::SignalNotFinite { column, index });
        }
    }
    if let Some(i) = t.windows(2).position(|w| !(w[1] > w[0])) {
        return Err(IdentifyError::NotIncreasing { index: i + 1 });
    }
    let span = t[n - 1] - t[0];
    let h = span / (n - 1) as f64;
    if !(span.is_finite() && h >= f64::MIN_POSITIVE) {
        return Err(IdentifyError::SpanNotFinite);
    }
    if let Some(i) = t
        .windows(2)
        .position(|w| !((w[1] - w[0] - h).abs() <= MAX_STEP_DEVIATION * h))
    {
        return Err(IdentifyError::NotUniform { index: i + 1 });
    }
    Ok(h)
}

/// A column scaled by its largest magnitude, its least-squares line
/// removed (then 0 if it was a line).
fn prepare(tau: &[f64], y: &[f64]) -> Vec<f64> {
    let scale = y.iter().fold(0., |a: f64, v| a.max(v.abs()));
    if scale == 0. {
        return vec![0.; y.len()];
    }
    let n = y.len() as f64;
    let ys: Vec<f64> = y.iter().map(|v| v / scale).collect();
    let (mt, my) = (tau.iter().sum::<f64>() / n, ys.iter().sum::<f64>() / n);
    let (mut stt, mut sty) = (0., 0.);
    for (t, v) in tau.iter().zip(&ys) {
        stt += (t - mt) * (t - mt);
        sty += (t - mt) * (v - my);
    }
    let slope = sty / stt;
    let out: Vec<f64> = tau
        .iter()
        .zip(&ys)
        .map(|(t, v)| v - my - slope * (t - mt))
        .collect();
    let rest = out.iter().fold(0., |a: f64, v| a.max(v.abs()));
    if rest <= 1e-12 {
        vec![0.; y.len()]
    } else {
        out
    }
}

/// `col` into `buf`, its last 10% tapered by a half cosine, zero-padded.
fn load(buf: &mut [(f64, f64)], col: &[f64]) {
    let n = col.len();
    let taper = (n / 10).max(1);
    for (i, b) in buf.iter_mut().enumerate() {
        *b = match col.get(i) {
            Some(v) => {
                let from_end = n - 1 - i;
                let w = if from_end < taper {
                    0.5 - 0.5 * (PI * from_end as f64 / taper as f64).cos()
                } else {
                    1.
                };
                (v * w, 0.)
            }
            None => (0., 0.),
        };
    }
}

/// In-place radix-2 FFT (`buf.len()` a power of two), `X_k = sum x_j
/// exp(-2 PI i j k / m)`.
fn fft(buf: &mut [(f64, f64)]) {
    let m = buf.len();
    let mut j = 0;
    for i in 1..m {
        let mut bit = m >> 1;
        while j & bit != 0 {
            j ^= bit;
            bit >>= 1;
        }
        j |= bit;
        if i < j {
            buf.swap(i, j);
        }
    }
    // Twiddles exp(-2 PI i k/m), k < m/2, each from its own sin_cos.
    let tw: Vec<(f64, f64)> = (0..m / 2)
        .map(|k| {
            let (s, c) = (-2. * PI * k as f64 / m as f64).sin_cos();
            (c, s)
        })
        .collect();
    let mut len = 2;
    while len <= m {
        let step = m / len;
        for start in (0..m).step_by(len) {
            for k in 0..len / 2 {
                let (wr, wi) = tw[k * step];
                let (ar, ai) = buf[start + k];
                let (br, bi) = buf[start + k + len / 2];
                let (tr, ti) = (br * wr - bi * wi, br * wi + bi * wr);
                buf[start + k] = (ar + tr, ai + ti);
                buf[start + k + len / 2] = (ar - tr, ai - ti);
            }
        }
        len <<= 1;
    }
}

/// The bins of the highest peaks (module docs), at most `max`.
fn find_peaks(p: &[f64], n: usize, m: usize, max: usize, noise: f64, rel: f64) -> Vec<usize> {
    let lo = (2 * m).div_ceil(n).max(1);
    let hi = ((0.45 * m as f64) as usize).min(p.len() - 2);
    if lo + 2 > hi {
        return Vec::new();
    }
    let band = &p[lo..=hi];
    let top = band.iter().fold(0., |a: f64, v| a.max(*v));
    let mut sorted = band.to_vec();
    sorted.sort_by(f64::total_cmp);
    let floor = (noise * sorted[sorted.len() / 2]).max(rel * top);
    if !(top > 0.) {
        return Vec::new();
    }
    let mut peaks: Vec<usize> = (lo + 1..hi)
        .filter(|&k| p[k] > p[k - 1] && p[k] >= p[k + 1] && p[k] >= floor)
        .filter(|&k| {
            // The lowest point on each side before a higher one (or the band's end).
            let side = |dir: isize| {
                let mut low = p[k];
                let mut i = k as isize + dir;
                while i >= lo as isize && i <= hi as isize {
                    let v = p[i as usize];
                    if v > p[k] {
                        return low;
                    }
                    low = low.min(v);
                    i += dir;
                }
                low
            };
            p[k] >= 2. * side(-1).max(side(1))
        })
        .collect();
    peaks.sort_by(|a, b| p[*b].total_cmp(&p[*a]));
    peaks.truncate(max);
    peaks.sort_unstable();
    peaks
}

/// An estimate in normalised units: `w` the undamped frequency in
/// rad/sample.
#[derive(Debug, Clone, Copy)]
struct Est {
    w: f64,
    zeta: f64,
    w_sigma: f64,
    zeta_sigma: f64,
}

/// `(w_n, zeta)` from a damped frequency and a decay rate.
fn natural(wd: f64, s: f64) -> (f64, f64) {
    let wn = wd.hypot(s);
    (wn, s / wn)
}

/// The Lorentzian fit of `1/P` at peak bin `k` (module docs).
fn lorentzian(p: &[f64], k: usize, m: usize) -> Est {
    let half = 0.5 * p[k];
    let (mut a, mut b) = (k, k);
    while a > 1 && k - a < 2000 && p[a - 1] >= half {
        a -= 1;
    }
    while b + 2 < p.len() && b - k < 2000 && p[b + 1] >= half {
        b += 1;
    }
    let a = a.min(k.saturating_sub(2)).max(1);
    let b = b.max(k + 2).min(p.len() - 1);
    let xs: Vec<f64> = (a..=b).map(|i| i as f64 - k as f64).collect();
    let ys: Vec<f64> = (a..=b)
        .map(|i| p[k] / p[i].max(f64::MIN_POSITIVE))
        .collect();
    let rad = 2. * PI / m as f64;
    // The half-power half-width, interpolated, for a fit that fails.
    let fallback = || {
        let cross = |i: usize, j: usize| {
            // Between bins i (>= half) and j (< half).
            let f = (p[i] - half) / (p[i] - p[j]).max(f64::MIN_POSITIVE);
            i as f64 + f * (j as f64 - i as f64)
        };
        let l = if a > 1 { cross(a, a - 1) } else { a as f64 };
        let r = if b + 1 < p.len() {
            cross(b, b + 1)
        } else {
            b as f64
        };
        let (wn, zeta) = natural(0.5 * (l + r) * rad, 0.5 * (r - l) * rad);
        Est {
            w: wn,
            zeta,
            w_sigma: 0.5 * rad,
            zeta_sigma: zeta,
        }
    };
    let Some((c, cov)) = polyfit2(&xs, &ys) else {
        return fallback();
    };
    let from = |c: &[f64]| -> Option<(f64, f64)> {
        if !(c[2] > 0.) {
            return None;
        }
        let x0 = -c[1] / (2. * c[2]);
        let s2 = c[0] / c[2] - x0 * x0;
        if !(s2 > 0.) || x0.abs() > (b - a) as f64 {
            return None;
        }
        Some(natural((k as f64 + x0) * rad, s2.sqrt() * rad))
    };
    let Some((wn, zeta)) = from(&c) else {
        return fallback();
    };
    // Delta method: the gradient of (w_n, zeta) in the coefficients.
    let mut g = [[0.; 3]; 2];
    for j in 0..3 {
        let d = 1e-7 * c[j].abs().max(1e-12);
        let mut cp = c;
        cp[j] += d;
        if let Some((w2, z2)) = from(&cp) {
            g[0][j] = (w2 - wn) / d;
            g[1][j] = (z2 - zeta) / d;
        }
    }
    let var = |g: &[f64; 3]| -> f64 {
        let mut v = 0.;
        for i in 0..3 {
            for j in 0..3 {
                v += g[i] * cov[i][j] * g[j];
            }
        }
        v.max(0.)
    };
    Est {
        w: wn,
        zeta,
        w_sigma: var(&g[0]).sqrt(),
        zeta_sigma: var(&g[1]).sqrt(),
    }
}

/// Least-squares parabola `c0 + c1 x + c2 x²` and its covariance.
fn polyfit2(xs: &[f64], ys: &[f64]) -> Option<([f64; 3], [[f64; 3]; 3])> {
    let mut a = vec![vec![0.; 3]; 3];
    let mut rhs = [0.; 3];
    for (x, y) in xs.iter().zip(ys) {
        let row = [1., *x, x * x];
        for i in 0..3 {
            rhs[i] += row[i] * y;
            for j in 0..3 {
                a[i][j] += row[i] * row[j];
            }
        }
    }
    let inv = invert(&a)?;
    let c: Vec<f64> = (0..3)
        .map(|i| (0..3).map(|j| inv[i][j] * rhs[j]).sum())
        .collect();
    let c = [c[0], c[1], c[2]];
    let rss: f64 = xs
        .iter()
        .zip(ys)
        .map(|(x, y)| (y - c[0] - c[1] * x - c[2] * x * x).powi(2))
        .sum();
    let s2 = rss / (xs.len() as f64 - 3.).max(1.);
    let mut cov = [[0.; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            cov[i][j] = s2 * inv[i][j];
        }
    }
    Some((c, cov))
}

/// The inverse of a small symmetric matrix by Gauss-Jordan elimination
/// with partial pivoting; `None` if it is singular.
fn invert(a: &[Vec<f64>]) -> Option<Vec<Vec<f64>>> {
    let n = a.len();
    let mut m: Vec<Vec<f64>> = a
        .iter()
        .enumerate()
        .map(|(i, r)| {
            let mut row = r.clone();
            row.extend((0..n).map(|j| if i == j { 1. } else { 0. }));
            row
        })
        .collect();
    let big = a
        .iter()
        .flatten()
        .fold(0., |x: f64, v| x.max(v.abs()))
        .max(f64::MIN_POSITIVE);
    for col in 0..n {
        let piv = (col..n).max_by(|&i, &j| m[i][col].abs().total_cmp(&m[j][col].abs()))?;
        if !(m[piv][col].abs() > 1e-14 * big) {
            return None;
        }
        m.swap(col, piv);
        let d = m[col][col];
        for v in m[col].iter_mut() {
            *v /= d;
        }
        let pivot_row = m[col].clone();
        for (i, row) in m.iter_mut().enumerate() {
            if i != col {
                let f = row[col];
                if f != 0. {
                    for (v, p) in row.iter_mut().zip(&pivot_row) {
                        *v -= f * p;
                    }
                }
            }
        }
    }
    Some(m.into_iter().map(|r| r[n..].to_vec()).collect())
}

/// The basis functions of a separable problem at nonlinear parameters.
type Basis<'a> = dyn Fn(&[f64]) -> Option<Vec<Vec<f64>>> + 'a;

/// A separable least-squares problem: data rows (the columns' values,
/// stacked), the rows' basis functions for nonlinear parameters `theta`
/// (`None` where `theta` is outside the model's domain), shared by every
/// column.
struct Separable<'a> {
    /// Each column's data, all of the same length.
    data: &'a [Vec<f64>],
    /// The basis functions at `theta`, each as long as a column.
    basis: &'a Basis<'a>,
}

/// A nonlinear fit's result: the parameters, their covariance and the
/// fraction of the data's variance explained.
struct FitResult {
    theta: Vec<f64>,
    cov: Vec<Vec<f64>>,
    explained: f64,
    /// The Bayesian information criterion of the fit,
    /// `N ln(RSS/N) + k ln N` over its `N` values and `k` parameters
    /// (linear and nonlinear): lower is better, and a mode that does not
    /// pay for its four parameters per column raises it.
    bic: f64,
}

impl Separable<'_> {
    /// The modes [`select`] keeps among `candidates`, each model fitted
    /// from its candidates' starts (two linear terms per column and two
    /// parameters per mode).
    fn select_modes(
        &self,
        candidates: &[(f64, f64)],
        max: usize,
        need: f64,
    ) -> Option<Vec<Option<Est>>> {
        select(candidates, max, need, |starts| {
            let fit = self.fit(theta0(starts), 2 + 2 * starts.len())?;
            Some((within_bounds(&fit, starts)?, fit.bic, fit.explained))
        })
    }

    /// The projected residual at `theta`: each column minus its
    /// least-squares combination of the basis, stacked.
    fn residual(&self, theta: &[f64]) -> Option<Vec<f64>> {
        let basis = (self.basis)(theta)?;
        let p = basis.len();
        let norms: Vec<f64> = basis
            .iter()
            .map(|b| b.iter().map(|v| v * v).sum::<f64>().sqrt())
            .collect();
        if norms.iter().any(|n| !(*n > 0.) || !n.is_finite()) {
            return None;
        }
        let unit: Vec<Vec<f64>> = basis
            .iter()
            .zip(&norms)
            .map(|(b, n)| b.iter().map(|v| v / n).collect())
            .collect();
        let mut g = vec![vec![0.; p]; p];
        for i in 0..p {
            for j in i..p {
                let d: f64 = unit[i].iter().zip(&unit[j]).map(|(a, b)| a * b).sum();
                g[i][j] = d;
                g[j][i] = d;
            }
        }
        let inv = invert(&g)?;
        let mut out = Vec::with_capacity(self.data.len() * self.data[0].len());
        for y in self.data {
            let bty: Vec<f64> = unit
                .iter()
                .map(|b| b.iter().zip(y).map(|(a, v)| a * v).sum())
                .collect();
            let c: Vec<f64> = (0..p)
                .map(|i| (0..p).map(|j| inv[i][j] * bty[j]).sum())
                .collect();
            out.extend(
                y.iter()
                    .enumerate()
                    .map(|(r, v)| v - (0..p).map(|i| c[i] * unit[i][r]).sum::<f64>()),
            );
        }
        out.iter().all(|v| v.is_finite()).then_some(out)
    }

    /// The Jacobian of the residual (central differences), by parameter.
    fn jacobian(&self, theta: &[f64]) -> Option<Vec<Vec<f64>>> {
        (0..theta.len())
            .map(|j| {
                let h = 1e-6 * theta[j].abs().max(1e-2);
                let (mut a, mut b) = (theta.to_vec(), theta.to_vec());
                a[j] += h;
                b[j] -= h;
                let (ra, rb) = (self.residual(&a)?, self.residual(&b)?);
                Some(
                    ra.iter()
                        .zip(&rb)
                        .map(|(x, y)| (x - y) / (2. * h))
                        .collect(),
                )
            })
            .collect()
    }

    /// Levenberg–Marquardt from `theta` (at most 100 steps).
    fn fit(&self, mut theta: Vec<f64>, n_linear: usize) -> Option<FitResult> {
        let np = theta.len();
        let sq = |r: &[f64]| r.iter().map(|v| v * v).sum::<f64>();
        let mut r = self.residual(&theta)?;
        let mut cost = sq(&r);
        let mut lambda = 1e-3;
        for _ in 0..100 {
            let jac = self.jacobian(&theta)?;
            let mut jtj = vec![vec![0.; np]; np];
            let mut jtr = vec![0.; np];
            for i in 0..np {
                jtr[i] = jac[i].iter().zip(&r).map(|(a, b)| a * b).sum();
                for j in i..np {
                    let d: f64 = jac[i].iter().zip(&jac[j]).map(|(a, b)| a * b).sum();
                    jtj[i][j] = d;
                    jtj[j][i] = d;
                }
            }
            let mut improved = false;
            for _ in 0..20 {
                let mut a = jtj.clone();
                for (i, row) in a.iter_mut().enumerate() {
                    row[i] += lambda * jtj[i][i].max(1e-30);
                }
                let Some(inv) = invert(&a) else {
                    lambda *= 10.;
                    continue;
                };
                let step: Vec<f64> = (0..np)
                    .map(|i| -(0..np).map(|j| inv[i][j] * jtr[j]).sum::<f64>())
                    .collect();
                let trial: Vec<f64> = theta.iter().zip(&step).map(|(a, b)| a + b).collect();
                if let Some(rt) = self.residual(&trial) {
                    let ct = sq(&rt);
                    if ct < cost {
                        let small = cost - ct <= 1e-12 * cost;
                        theta = trial;
                        r = rt;
                        cost = ct;
                        lambda = (lambda * 0.1).max(1e-12);
                        improved = !small;
                        break;
                    }
                }
                lambda *= 10.;
            }
            if !improved {
                break;
            }
        }
        let jac = self.jacobian(&theta)?;
        let mut jtj = vec![vec![0.; np]; np];
        for i in 0..np {
            for j in 0..np {
                jtj[i][j] = jac[i].iter().zip(&jac[j]).map(|(a, b)| a * b).sum();
            }
        }
        let rows = r.len();
        let dof = rows.saturating_sub(n_linear * self.data.len() + np).max(1);
        let s2 = cost / dof as f64;
        let cov = invert(&jtj)?
            .into_iter()
            .map(|row| row.into_iter().map(|v| v * s2).collect())
            .collect();
        let total: f64 = self
            .data
            .iter()
            .map(|y| {
                let mean = y.iter().sum::<f64>() / y.len() as f64;
                y.iter().map(|v| (v - mean).powi(2)).sum::<f64>()
            })
            .sum();
        let k = (n_linear * self.data.len() + np) as f64;
        let nf = rows as f64;
        Some(FitResult {
            theta,
            cov,
            explained: 1. - cost / total.max(f64::MIN_POSITIVE),
            bic: nf * (cost.max(f64::MIN_POSITIVE) / nf).ln() + k * nf.ln(),
        })
    }
}

/// The fitted modes from `(ln w_n, zeta)` pairs, if each stayed within a
/// factor 1.25 of its start and `0 <= zeta < 0.95`.
fn within_bounds(fit: &FitResult, starts: &[(f64, f64)]) -> Option<Vec<Est>> {
    starts
        .iter()
        .enumerate()
        .map(|(k, &(w0, _))| {
            let (lw, zeta) = (fit.theta[2 * k], fit.theta[2 * k + 1]);
            let w = lw.exp();
            let (vw, vz) = (fit.cov[2 * k][2 * k], fit.cov[2 * k + 1][2 * k + 1]);
            // A mode whose damping the data do not determine (its standard
            // error as large as itself) is not one.
            let ok = w >= w0 / 1.25
                && w <= w0 * 1.25
                && (0. ..0.95).contains(&zeta)
                && vz.max(0.).sqrt() < zeta;
            ok.then(|| Est {
                w,
                zeta,
                w_sigma: w * vw.max(0.).sqrt(),
                zeta_sigma: vz.max(0.).sqrt(),
            })
        })
        .collect()
}

/// The starting parameters `(ln w_n, zeta)`, zeta at least 1e-3.
fn theta0(starts: &[(f64, f64)]) -> Vec<f64> {
    starts
        .iter()
        .flat_map(|&(w, z)| [w.ln(), z.max(1e-3)])
        .collect()
}

/// The time-domain fit of a free decay (module docs).
fn time_fit(
    tau: &[f64],
    cols: &[Vec<f64>],
    candidates: &[(f64, f64)],
    max: usize,
) -> Option<Vec<Option<Est>>> {
    // About ten samples per period of the fastest candidate, the same
    // samples for every subset so that their criteria compare.
    let w_max = candidates.iter().fold(0., |a: f64, s| a.max(s.0));
    let stride = ((2. * PI / w_max / 10.).floor() as usize).max(1);
    let rows = (MAX_FIT_ROWS / cols.len()).min(tau.len().div_ceil(stride));
    let idx: Vec<usize> = (0..rows).map(|i| i * stride).collect();
    let ts: Vec<f64> = idx.iter().map(|&i| tau[i]).collect();
    let data: Vec<Vec<f64>> = cols
        .iter()
        .map(|c| idx.iter().map(|&i| c[i]).collect())
        .collect();
    let basis = |theta: &[f64]| -> Option<Vec<Vec<f64>>> {
        // The constant and the line prepare() removed.
        let mut out = vec![vec![1.; ts.len()], ts.clone()];
        for pair in theta.chunks(2) {
            let (w, zeta) = (pair[0].exp(), pair[1]);
            if !(0. ..0.95).contains(&zeta) || !w.is_finite() {
                return None;
            }
            let (s, wd) = (zeta * w, w * (1. - zeta * zeta).sqrt());
            let (c, sn): (Vec<f64>, Vec<f64>) = ts
                .iter()
                .map(|t| {
                    let e = (-s * t).exp();
                    let (a, b) = (wd * t).sin_cos();
                    (e * b, e * a)
                })
                .unzip();
            out.push(c);
            out.push(sn);
        }
        Some(out)
    };
    Separable {
        data: &data,
        basis: &basis,
    }
    .select_modes(candidates, max, 0.9)
}

/// One model's fit: its estimates, information criterion and explained
/// fraction of the data's variance.
type Scored = (Vec<Est>, f64, f64);

/// Forward selection of the modes among the spectral peaks `candidates`:
/// starting from none, the candidate whose addition gives the fit with the
/// lowest information criterion is added while that lowers it, up to `max`
/// modes (a spectral peak that is not a mode, such as a sidelobe or a noise
/// bump on the tails of overlapping modes, does not pay for its
/// parameters, and its fit is often singular; a weak mode whose peak is
/// lower than such bumps is still found). An added mode must also leave at
/// most 90% of the variance the model without it left unexplained, and
/// none is added once the model explains
/// all but 1e-12 of the data's variance (rounding). `fit` gives, for a subset's
/// starts, its estimates (each within the bounds), criterion and explained
/// fraction. The model taken must explain at least `need` of the data.
/// Returns, for each candidate, its fitted estimate or `None` where it
/// was left out; `None` when no model is accepted.
fn select(
    candidates: &[(f64, f64)],
    max: usize,
    need: f64,
    fit: impl Fn(&[(f64, f64)]) -> Option<Scored>,
) -> Option<Vec<Option<Est>>> {
    let mut keep: Vec<usize> = Vec::new();
    let mut best: Option<Scored> = None;
    while keep.len() < max.min(candidates.len()) {
        if best.as_ref().is_some_and(|b| b.2 >= 1. - 1e-12) {
            // All but rounding explained: nothing is left to be a mode.
            break;
        }
        let trials: Vec<(Vec<usize>, Scored)> = (0..candidates.len())
            .filter(|j| !keep.contains(j))
            .filter_map(|j| {
                let mut k = keep.clone();
                k.push(j);
                let starts: Vec<(f64, f64)> = k.iter().map(|&i| candidates[i]).collect();
                fit(&starts).map(|f| (k, f))
            })
            .collect();
        let Some(low) = trials.iter().map(|t| t.1 .1).reduce(f64::min) else {
            break;
        };
        // Two candidates can reach the same fit (a peak that is not a mode
        // moving onto one): of the fits as good as the best, the one whose
        // new mode moved least from its peak.
        let moved = |(k, (est, _, _)): &(Vec<usize>, Scored)| {
            let j = k[k.len() - 1];
            (est[est.len() - 1].w / candidates[j].0).ln().abs()
        };
        let trial = trials
            .into_iter()
            .filter(|t| t.1 .1 <= low + 1e-9 * low.abs().max(1.))
            .min_by(|a, b| moved(a).total_cmp(&moved(b)));
        // A mode must lower the criterion and leave at most 90% of what
        // the model without it left unexplained.
        let better = |f: &Scored| match &best {
            None => true,
            Some(b) => f.1 < b.1 && 1. - f.2 <= 0.9 * (1. - b.2),
        };
        match trial {
            Some((k, f)) if better(&f) => {
                keep = k;
                best = Some(f);
            }
            _ => break,
        }
    }
    let (est, _, explained) = best?;
    if !(explained >= need) {
        return None;
    }
    let mut out = vec![None; candidates.len()];
    for (i, e) in keep.into_iter().zip(est) {
        out[i] = Some(e);
    }
    Some(out)
}

/// The frequency-response fit of a sweep (module docs).
fn frequency_response_fit(
    buf: &mut [(f64, f64)],
    input: &[f64],
    responses: &[Vec<f64>],
    candidates: &[(f64, f64)],
    max: usize,
) -> Option<Vec<Option<Est>>> {
    let m = buf.len();
    load(buf, input);
    fft(buf);
    let y: Vec<(f64, f64)> = buf[..=m / 2].to_vec();
    let mag: Vec<f64> = y.iter().map(|(a, b)| a.hypot(*b)).collect();
    let top = mag.iter().skip(1).fold(0., |a: f64, v| a.max(*v));
    if !(top > 0.) {
        return None;
    }
    let mut bins: Vec<usize> = (1..=m / 2).filter(|&k| mag[k] >= 0.05 * top).collect();
    let keep = (MAX_FIT_ROWS / (2 * responses.len())).max(1);
    if bins.len() > keep {
        let step = bins.len().div_ceil(keep);
        bins = bins.into_iter().step_by(step).collect();
    }
    if bins.len() < 4 * max.min(candidates.len()) + 4 {
        return None;
    }
    let ws: Vec<f64> = bins
        .iter()
        .map(|&k| 2. * PI * k as f64 / m as f64)
        .collect();
    let wt: Vec<f64> = bins.iter().map(|&k| mag[k] / top).collect();
    let mut data = Vec::new();
    for col in responses {
        load(buf, col);
        fft(buf);
        // (R/Y) * |Y|/top, stacked as real parts then imaginary parts.
        let (mut re, mut im) = (Vec::new(), Vec::new());
        for (j, &k) in bins.iter().enumerate() {
            let (yr, yi) = y[k];
            let (rr, ri) = buf[k];
            let d = yr * yr + yi * yi;
            re.push(wt[j] * (rr * yr + ri * yi) / d);
            im.push(wt[j] * (ri * yr - rr * yi) / d);
        }
        re.extend(im);
        data.push(re);
    }
    let basis = |theta: &[f64]| -> Option<Vec<Vec<f64>>> {
        let n = ws.len();
        let stack = |f: &dyn Fn(usize) -> (f64, f64)| -> Vec<f64> {
            let (re, im): (Vec<f64>, Vec<f64>) = (0..n)
                .map(|j| {
                    let (a, b) = f(j);
                    (wt[j] * a, wt[j] * b)
                })
                .unzip();
            re.into_iter().chain(im).collect()
        };
        let mut out = vec![stack(&|_| (1., 0.)), stack(&|j| (0., ws[j]))];
        for pair in theta.chunks(2) {
            let (w0, zeta) = (pair[0].exp(), pair[1]);
            if !(0. ..0.95).contains(&zeta) || !w0.is_finite() {
                return None;
            }
            // 1/D and s/D, D = w0² - w² + 2 i zeta w0 w.
            let inv = |j: usize| {
                let (dr, di) = (w0 * w0 - ws[j] * ws[j], 2. * zeta * w0 * ws[j]);
                let d = dr * dr + di * di;
                (dr / d, -di / d)
            };
            out.push(stack(&inv));
            out.push(stack(&|j| {
                let (a, b) = inv(j);
                (-ws[j] * b, ws[j] * a)
            }));
        }
        Some(out)
    };
    Separable {
        data: &data,
        basis: &basis,
    }
    .select_modes(candidates, max, 0.5)
}

/// The spectrum relative to its largest value, at most 4097 points, each
/// the largest of its span.
fn thin_spectrum(p: &[f64], m: usize, h: f64) -> Spectrum {
    let top = p
        .iter()
        .fold(0., |a: f64, v| a.max(*v))
        .max(f64::MIN_POSITIVE);
    let step = p.len().div_ceil(4097).max(1);
    let (mut frequency, mut power) = (Vec::new(), Vec::new());
    for (c, chunk) in p.chunks(step).enumerate() {
        let (i, v) =
            chunk.iter().enumerate().fold(
                (0, f64::MIN),
                |a, (i, v)| if *v > a.1 { (i, *v) } else { a },
            );
        frequency.push((c * step + i) as f64 / (m as f64 * h));
        power.push(v / top);
    }
    Spectrum { frequency, power }
}

/// One candidate shaper of [`recommend`] and its figures.
///
/// ```
/// use jm_sim::identify::{recommend, Estimate, IdentifiedMode};
/// let e = Estimate { frequency: 1.0, zeta: 0.0, frequency_sigma: 0.0, zeta_sigma: 0.0 };
/// let r = recommend(&[IdentifiedMode::from_estimates(e, None, None)], 0.05)?;
/// let zv = r.shapers.iter().find(|c| c.name == "zv").unwrap();
/// assert_eq!((zv.times.clone(), zv.amplitudes.clone()), (vec![0.0, 0.5], vec![0.5, 0.5]));
/// assert_eq!((zv.design_period.clone(), zv.duration), (vec![1.0], 0.5));
/// # Ok::<(), jm_sim::identify::IdentifyError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[non_exhaustive]
pub struct Candidate {
    /// The design's name, or the names of the designs for several modes
    /// joined by `+` (as `jm simulate --shaper` takes them).
    pub name: String,
    /// The undamped period each design is for (one per mode it shapes).
    pub design_period: Vec<f64>,
    /// The damping ratio each design is for.
    pub zeta: Vec<f64>,
    /// The impulse times, from 0.
    pub times: Vec<f64>,
    /// The impulse amplitudes.
    pub amplitudes: Vec<f64>,
    /// The shaper's duration.
    pub duration: f64,
    /// The largest vibration it leaves at the identified modes.
    pub vibration: f64,
    /// The largest over each mode's uncertainty ([`recommend`]).
    pub worst: f64,
    /// The sum of the amplitudes' magnitudes (1 without negative impulses).
    pub gain: f64,
}

/// The recommended shaper and every candidate, in the order tried.
///
/// ```
/// use jm_sim::identify::{recommend, Estimate, IdentifiedMode};
/// let e = Estimate { frequency: 1.0, zeta: 0.0, frequency_sigma: 0.0, zeta_sigma: 0.0 };
/// let r = recommend(&[IdentifiedMode::from_estimates(e, None, None)], 0.05)?;
/// assert!(r.shapers.contains(&r.recommended));
/// # Ok::<(), jm_sim::identify::IdentifyError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[non_exhaustive]
pub struct Recommendation {
    /// The choice.
    pub recommended: Candidate,
    /// Every candidate.
    pub shapers: Vec<Candidate>,
}

/// The vibration tolerance [`recommend`] is usually given: the EI family's
/// default, 5%.
///
/// ```
/// assert_eq!(jm_sim::identify::RECOMMEND_VTOL, jm_core::shaper::DEFAULT_VTOL);
/// ```
pub const RECOMMEND_VTOL: f64 = DEFAULT_VTOL;

/// Recommends a shaper for identified modes.
///
/// The candidates: every design of [`Design::ALL`] (the EI family at
/// tolerance `vtol`) for each mode alone, and, with two or more modes, each
/// design for all of them at once ([`Shaper::for_modes`]); designs that do
/// not exist (damped EI at high damping) are left out. Each candidate's
/// `vibration` is the largest residual ([`Shaper::residual`]) at the
/// identified modes, and its `worst` the largest over each mode's
/// uncertainty: at the frequencies `f + {-1, -1/2, 0, 1/2, 1} sigma_f` and
/// the damping ratios `zeta + {-1, 0, 1} sigma_zeta` (at least 0).
///
/// The rule: only candidates without negative impulses (`gain` 1; a
/// negative impulse makes a shaped move keep `1/gain` of its limits) are
/// recommended; among those whose `worst` is at most `vtol` (to 1e-12),
/// the one of smallest `worst` of those at most 5% longer than the
/// shortest (so a zero-vibration ZV beats the memo's approximate Posicast,
/// half an undamped period long against half a damped one); if there is
/// none, the one of smallest `worst` (ties: the shorter).
///
/// ```
/// use jm_sim::identify::{recommend, Estimate, IdentifiedMode};
/// let mode = |f: f64, zeta: f64| {
///     let e = Estimate { frequency: f, zeta, frequency_sigma: 0.005 * f, zeta_sigma: 0.1 * zeta };
///     IdentifiedMode::from_estimates(e, None, None)
/// };
/// let r = recommend(&[mode(0.25, 0.05), mode(0.8, 0.02)], 0.05)?;
/// // Both modes cancelled, within 5% over their uncertainty, by two ZVs.
/// assert_eq!(r.recommended.name, "zv+zv");
/// assert!(r.recommended.vibration < 1e-12 && r.recommended.worst <= 0.05);
/// assert_eq!(r.recommended.design_period, [4.0, 1.25]);
/// # Ok::<(), jm_sim::identify::IdentifyError>(())
/// ```
pub fn recommend(modes: &[IdentifiedMode], vtol: f64) -> Result<Recommendation, IdentifyError> {
    if modes.is_empty() {
        return Err(IdentifyError::NoModesToShape);
    }
    if modes.len() > MAX_MODES {
        return Err(ShaperError::TooManyModes.into());
    }
    for m in modes {
        Shaper::design(Design::Zv, m.mode())?;
    }
    if let Err(e @ ShaperError::BadTolerance) = Shaper::design(Design::Ei { vtol }, modes[0].mode())
    {
        return Err(e.into());
    }
    let checks: Vec<Vec<Mode>> = modes
        .iter()
        .map(|m| {
            let mut v = Vec::new();
            for df in [-1., -0.5, 0., 0.5, 1.] {
                for dz in [-1., 0., 1.] {
                    let f = m.frequency + df * m.frequency_sigma;
                    let z = (m.zeta + dz * m.zeta_sigma).clamp(0., 0.999);
                    if f > 0. {
                        v.push(Mode {
                            period: 1. / f,
                            zeta: z,
                        });
                    }
                }
            }
            v
        })
        .collect();
    let mut shapers = Vec::new();
    let mut add = |designs: &[(Design, Mode)]| {
        let Ok(s) = Shaper::for_designs(designs) else {
            return;
        };
        let vibration = modes
            .iter()
            .map(|m| s.residual(m.mode()))
            .fold(0., f64::max);
        let worst = checks
            .iter()
            .flatten()
            .map(|m| s.residual(*m))
            .fold(vibration, f64::max);
        let names: Vec<&str> = designs.iter().map(|(d, _)| d.name()).collect();
        shapers.push(Candidate {
            name: names.join("+"),
            design_period: designs.iter().map(|(_, m)| m.period).collect(),
            zeta: designs.iter().map(|(_, m)| m.zeta).collect(),
            times: s.times().to_vec(),
            amplitudes: s.amplitudes().to_vec(),
            duration: s.duration(),
            vibration,
            worst,
            gain: s.gain(),
        });
    };
    for d in Design::ALL.map(|d| d.with_vtol(vtol)) {
        for m in modes {
            add(&[(d, m.mode())]);
        }
        if modes.len() > 1 {
            let all: Vec<(Design, Mode)> = modes.iter().map(|m| (d, m.mode())).collect();
            add(&all);
        }
    }
    let positive = shapers.iter().filter(|c| c.gain <= 1. + 1e-12);
    let within: Vec<&Candidate> = positive
        .clone()
        .filter(|c| c.worst <= vtol + 1e-12)
        .collect();
    let shortest = within
        .iter()
        .map(|c| c.duration)
        .fold(f64::INFINITY, f64::min);
    let by_worst = |a: &&Candidate, b: &&Candidate| {
        a.worst
            .total_cmp(&b.worst)
            .then(a.duration.total_cmp(&b.duration))
    };
    let chosen = within
        .into_iter()
        .filter(|c| c.duration <= 1.05 * shortest)
        .min_by(by_worst)
        .or_else(|| positive.min_by(by_worst));
    let recommended = chosen.cloned().ok_or(IdentifyError::NoModesToShape)?;
    Ok(Recommendation {
        recommended,
        shapers,
    })
}
