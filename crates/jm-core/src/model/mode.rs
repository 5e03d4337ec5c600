//! A resonant mode ([`Mode`]: its undamped period and damping ratio), the
//! one description of a vibration that Posicast, the input shapers and the
//! simulator share, and the memo's half-cycle Posicast for a mode
//! ([`Posicast`]: its impulse weights and its lead).
//!
//! Layer 1 (the model): imports nothing.

use std::f64::consts::PI;

/// A resonant mode: its undamped period and damping ratio.
///
/// The same value describes the mode a Posicast move cancels
/// ([`Posicast`]), the one a shaper is designed for
/// ([`Shaper::design`](crate::shaper::Shaper::design)) and the simulator's
/// spring-mass plant (`jm::sim::Plant::new`). Each checks the range it
/// needs where it takes it (a shaper: a positive period and
/// `0 <= zeta < 1`, in the numeric domain).
///
/// ```
/// let m = jm_core::Mode::new(1.0, 0.6);
/// assert_eq!((m.period, m.zeta), (1.0, 0.6));
/// assert!((m.damped_period() - 1.25).abs() < 1e-15); // P/sqrt(1 - 0.36)
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Mode {
    /// The undamped period (as `jm simulate --period`), in the time unit of
    /// the trajectory's `dt`.
    pub period: f64,
    /// The damping ratio.
    pub zeta: f64,
}

impl Mode {
    /// The mode of undamped period `period` and damping ratio `zeta`.
    ///
    /// ```
    /// use jm_core::Mode;
    /// assert_eq!(Mode::new(2.0, 0.1), Mode { period: 2.0, zeta: 0.1 });
    /// ```
    #[must_use]
    pub const fn new(period: f64, zeta: f64) -> Mode {
        Mode { period, zeta }
    }

    /// The period of the damped oscillation, `P/sqrt(1 - zeta²)`.
    ///
    /// ```
    /// assert_eq!(jm_core::Mode::new(2.0, 0.0).damped_period(), 2.0);
    /// ```
    #[must_use]
    pub fn damped_period(&self) -> f64 {
        self.period / (1. - self.zeta * self.zeta).sqrt()
    }
}

/// Smith's half-cycle Posicast for a resonant [`Mode`], as the memo makes
/// it (Steps 23–26): the move is the weighted sum of an inner move at two
/// times half an undamped period apart. A period of zero turns Posicast off
/// for that axis (memo §3.1).
///
/// ```
/// use jm_core::{Mode, Posicast};
/// let pc = Posicast::new(Mode::new(1.0, 0.0));
/// assert_eq!(pc.weights(), (0.5, 0.5));
/// assert_eq!(pc.mode.period, 1.0);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(transparent)
)]
pub struct Posicast {
    /// The mode cancelled: its period (same time unit as `dt`) and damping
    /// ratio.
    pub mode: Mode,
}

impl Posicast {
    /// Posicast for `mode`.
    ///
    /// ```
    /// use jm_core::{Mode, Posicast};
    /// assert_eq!(Posicast::new(Mode::new(1.0, 0.05)).mode.zeta, 0.05);
    /// ```
    #[must_use]
    pub const fn new(mode: Mode) -> Posicast {
        Posicast { mode }
    }

    /// The impulse weights `(A, B)`: `A` for the impulse at `+P/4` (ahead),
    /// `B = 1 - A` at `-P/4`, with `B/A = exp(-PI*zeta)` (the memo's
    /// approximation of the exact `exp(-PI*zeta/sqrt(1 - zeta²))`).
    ///
    /// ```
    /// use jm_core::{Mode, Posicast};
    /// let (a, b) = Posicast::new(Mode::new(1.0, 0.1)).weights();
    /// assert!((b / a - (-std::f64::consts::PI * 0.1).exp()).abs() < 1e-15);
    /// ```
    #[must_use]
    pub fn weights(&self) -> (f64, f64) {
        let a = 1. / (1. + (-PI * self.mode.zeta).exp());
        (a, 1.0 - a)
    }

    /// The lead (`t_before`) and lag (`t_after`): `P/4` rounded up to a whole
    /// multiple of `dt`.
    ///
    /// ```
    /// use jm_core::{Mode, Posicast};
    /// let pc = Posicast::new(Mode::new(1.0, 0.0));
    /// assert!((pc.lead(0.1) - 0.3).abs() < 1e-12);
    /// ```
    #[must_use]
    pub fn lead(&self, dt: f64) -> f64 {
        ((0.25 * self.mode.period) / dt).ceil() * dt
    }
}

impl From<Mode> for Posicast {
    /// Posicast for the mode ([`Posicast::new`]).
    ///
    /// ```
    /// use jm_core::{Mode, Posicast};
    /// assert_eq!(Posicast::from(Mode::new(1.0, 0.0)), Posicast::new(Mode::new(1.0, 0.0)));
    /// ```
    fn from(mode: Mode) -> Posicast {
        Posicast::new(mode)
    }
}
