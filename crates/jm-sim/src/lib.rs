//! The memo's spring-mass simulator (§2.4, eqs. 3–7), integrated exactly.
//!
//! A mass `M` is driven through a spring `K` (with damping `B`) by the
//! commanded position `y(t)`: `x'' = -(B/M)*x' - (K/M)*(x - y)`. In the memo's
//! terms `K/M = (2*PI*nu)²` and `B/M = 2*Q_d*nu` (frequency `nu`, logarithmic
//! damping decrement `Q_d`), so the damping ratio is `zeta = Q_d/(2*PI)`.
//!
//! A jm trajectory is piecewise quadratic. On a piece `y = p + v*s + a*s²/2`
//! the state is kept as the lag `e = x - y` and the mass's own velocity
//! `x'`: `e' = x' - y'`, `x'' = -beta*x' - w²*e` (`beta = 2*zeta*w`), whose
//! solution is
//! `e(s) = e0*g + x0'*h - v*G1 - a*G2`,
//! `x'(s) = e0*g' + x0'*h' + v*(1 - g) + a*(s - G1)`,
//! with `g` and `h` the free responses to a unit displacement and a unit
//! velocity, `G1 = ∫g` and `G2 = ∫G1`. Each segment's response is closed
//! form: no step size, no integration error. The functions are evaluated
//! in the dimensionless time `theta = w*s` (as `h = s*K(theta)`,
//! `s - G1 = s*theta²*N(theta)`, …) by their power series below
//! `theta = 1/2`, where `1 - cos` and the like would cancel, and by their
//! closed forms above it, divided by `w` one power at a time. No `a/w²`
//! particular solution is subtracted from the motion (the 1999-style
//! `x_p = P - a/w²` cancels to nothing for a soft mode and overflows for a
//! stiff one), and each quantity is kept where it is small: the lag for a
//! stiff mode, which follows the command, and the velocity for a soft one,
//! which barely moves. So every period from `2*PI/f64::MAX` to `f64::MAX`
//! is simulated to rounding.
//! The simulation starts at rest relative to the command (`x = y`,
//! `x' = y'`) and follows the trajectory's extrapolation after its end.
//!
//! Built on `jm-core`'s public API only. The identification of resonant
//! modes from a measurement is [`identify`].

#![forbid(unsafe_code)]
#![warn(missing_docs)]
// `!(x <= limit)` is deliberate throughout: it is true for NaN, so a NaN
// fails every check instead of slipping through one.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod identify;

use jm_core::trajectory::Trajectory;
use jm_core::Mode;
use std::f64::consts::PI;

/// The driven mode, a [`Mode`] checked for simulation: its natural angular
/// frequency `w = 2*PI/period` and damping ratio `zeta` (`0 <= zeta < 1`).
///
/// ```
/// use jm_core::Mode;
/// use jm_sim::Plant;
/// let p = Plant::new(Mode::new(1.0, 0.05))?;
/// assert_eq!(p.mode(), Mode::new(1.0, 0.05));
/// assert!((p.omega() - 2.0 * std::f64::consts::PI).abs() < 1e-15);
/// let memo = Plant::from_memo(1.0, 0.05)?; // the memo's Figure 7
/// assert!((memo.period() - 1.0).abs() < 1e-15);
/// assert!((memo.zeta() - 0.05 / (2.0 * std::f64::consts::PI)).abs() < 1e-15);
/// # Ok::<(), jm_sim::SimError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Plant {
    /// The undamped period, as given.
    period: f64,
    /// Natural angular frequency `sqrt(K/M)`.
    omega: f64,
    /// Damping ratio `(B/M)/(2*omega)`.
    zeta: f64,
}

/// Why a plant or simulation was refused.
///
/// ```
/// assert!(jm_sim::Plant::from_period(0.0, 0.0).is_err());
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum SimError {
    /// The period or frequency is not a positive normal number, or the
    /// angular frequency `2*PI/period` is not finite (a period below
    /// about 3.5e-308).
    #[error("the period (or frequency) must be positive and finite, the period at least 3.5e-308")]
    BadPeriod,
    /// The damping is negative, not finite, or not below critical.
    #[error("the damping ratio must be at least 0 and below 1 (log decrement below 2*pi)")]
    BadDamping,
    /// A time span or sample count that is not usable.
    #[error("the time span must be positive and finite")]
    BadSpan,
    /// No pieces, a value that is not finite, a duration that is not
    /// positive, or pieces out of time order.
    #[error(
        "the command must be one or more finite pieces in time order, each of positive duration"
    )]
    BadPieces,
    /// The request needs more than [`MAX_SAMPLES`] samples (a span of too
    /// many periods, or a rate too high), or more memory than there is.
    #[error("the request needs more than 10^8 samples (too many periods, or too high a rate)")]
    TooManySamples,
    /// An answer no double can hold: a mode so soft that the mass lags an
    /// accelerating command by more than `f64::MAX`, or a time so far into
    /// a stiff mode that its phase `w*t` is past it.
    #[error("the response does not fit in a double (a mode too soft for this command)")]
    Unrepresentable,
}

/// The most samples one simulation request may take: 10^8 (about two
/// seconds of work; [`Response::trace`] would hold 3.2 GB).
///
/// ```
/// use jm_sim::{Plant, Residuals};
/// # use jm_core::{Generator, Move, Profile};
/// let t = Generator::new(Profile::TylerA, 0.1).axis(Move::new(0.0, 1.0, 0.67, 0.2)).fastest()?;
/// let plant = Plant::from_period(1.0, 0.0)?;
/// // 10^9 periods after the end would take more than MAX_SAMPLES samples.
/// assert!(Residuals::of(&t, 0, plant, 1e9).is_err());
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub const MAX_SAMPLES: u64 = 100_000_000;

/// A sample count `span * per_unit`, checked against [`MAX_SAMPLES`].
fn sample_count(span: f64, per_unit: f64) -> Result<usize, SimError> {
    let n = span * per_unit;
    if n < MAX_SAMPLES as f64 {
        Ok(n.max(0.) as usize)
    } else {
        Err(SimError::TooManySamples)
    }
}

impl Plant {
    /// The plant of `mode`: every normal period whose angular frequency
    /// `2*PI/period` is finite, from about 3.5e-308 to `f64::MAX`, and a
    /// damping ratio `0 <= zeta < 1`. A subnormal period is
    /// [`SimError::BadPeriod`], a damping outside that range
    /// [`SimError::BadDamping`].
    ///
    /// ```
    /// use jm_core::Mode;
    /// use jm_sim::{Plant, SimError};
    /// let p = Plant::new(Mode::new(2.0, 0.0))?;
    /// assert!((p.omega() - std::f64::consts::PI).abs() < 1e-15);
    /// assert!(Plant::new(Mode::new(1e300, 0.0)).is_ok() && Plant::new(Mode::new(1e-300, 0.0)).is_ok());
    /// assert_eq!(Plant::new(Mode::new(1e-310, 0.0)), Err(SimError::BadPeriod));
    /// assert_eq!(Plant::new(Mode::new(3e-308, 0.0)), Err(SimError::BadPeriod)); // 2*PI/P overflows
    /// assert_eq!(Plant::new(Mode::new(1.0, 1.0)), Err(SimError::BadDamping));
    /// # Ok::<(), SimError>(())
    /// ```
    pub fn new(mode: Mode) -> Result<Plant, SimError> {
        let Mode { period, zeta } = mode;
        let omega = 2. * PI / period;
        if !(period > 0. && period.is_normal() && omega.is_finite()) {
            return Err(SimError::BadPeriod);
        }
        if !(0. ..1.).contains(&zeta) {
            return Err(SimError::BadDamping);
        }
        Ok(Plant {
            period,
            omega,
            zeta,
        })
    }

    /// The plant of period `period` and damping ratio `zeta`:
    /// [`Plant::new`] of that [`Mode`].
    ///
    /// ```
    /// use jm_core::Mode;
    /// use jm_sim::{Plant, SimError};
    /// assert_eq!(Plant::from_period(2.0, 0.1), Plant::new(Mode::new(2.0, 0.1)));
    /// assert_eq!(Plant::from_period(1e-310, 0.0), Err(SimError::BadPeriod));
    /// ```
    pub fn from_period(period: f64, zeta: f64) -> Result<Plant, SimError> {
        Plant::new(Mode::new(period, zeta))
    }

    /// The memo's parameters: frequency `nu` and log decrement `Q_d`
    /// (`B/M = 2*Q_d*nu`, `K/M = (2*PI*nu)²`).
    ///
    /// ```
    /// assert!(jm_sim::Plant::from_memo(1.0, 7.0).is_err()); // over-damped
    /// ```
    pub fn from_memo(nu: f64, q_d: f64) -> Result<Plant, SimError> {
        if !(nu > 0. && nu.is_normal()) {
            return Err(SimError::BadPeriod);
        }
        Plant::new(Mode::new(1. / nu, q_d / (2. * PI)))
    }

    /// The mode simulated: its undamped period and damping ratio.
    ///
    /// ```
    /// use jm_core::Mode;
    /// let p = jm_sim::Plant::from_memo(2.0, 0.0).unwrap();
    /// assert_eq!(p.mode(), Mode::new(0.5, 0.0));
    /// ```
    #[must_use]
    pub fn mode(&self) -> Mode {
        Mode::new(self.period, self.zeta)
    }

    /// The natural period, as given (`2*PI/omega` up to rounding).
    ///
    /// ```
    /// assert!((jm_sim::Plant::from_period(0.77, 0.0).unwrap().period() - 0.77).abs() < 1e-15);
    /// ```
    #[must_use]
    pub fn period(&self) -> f64 {
        self.period
    }

    /// The natural angular frequency `2*PI/period` (`sqrt(K/M)`).
    ///
    /// ```
    /// let p = jm_sim::Plant::from_period(0.5, 0.0).unwrap();
    /// assert!((p.omega() - 4.0 * std::f64::consts::PI).abs() < 1e-14);
    /// ```
    #[must_use]
    pub fn omega(&self) -> f64 {
        self.omega
    }

    /// The damping ratio `(B/M)/(2*omega)`.
    ///
    /// ```
    /// assert_eq!(jm_sim::Plant::from_period(1.0, 0.05).unwrap().zeta(), 0.05);
    /// ```
    #[must_use]
    pub fn zeta(&self) -> f64 {
        self.zeta
    }

    /// `sqrt(1 - zeta²)`, as `sqrt((1 - zeta)(1 + zeta))` (exact near
    /// critical damping).
    fn root(&self) -> f64 {
        ((1. - self.zeta) * (1. + self.zeta)).sqrt()
    }

    /// The largest `|u(t)|`, `t >= 0`, of the free oscillation with
    /// `u(0) = u0`, `u'(0) = du0`.
    ///
    /// In the dimensionless time `theta = w*t`, with `r = du0/w` and
    /// `c = sqrt(1 - zeta²)`: `u = exp(-zeta theta) (u0 cos(c theta) +
    /// B sin(c theta))`, `B = (r + zeta u0)/c`. Its extrema after 0 are where
    /// `tan(c theta) = r c / (zeta r + u0)`, half a damped period apart,
    /// each smaller than the one before: the largest is at 0 or at the
    /// first of them. Undamped it is the amplitude `hypot(u0, du0/w)`.
    /// Near critical damping (`c -> 0`) it stays the largest excursion,
    /// where an amplitude `hypot(u0, B)` would grow without bound. Only
    /// `du0/w` enters, never `w²`, which overflows or underflows for the
    /// stiffest and softest modes.
    fn free_peak(&self, u0: f64, du0: f64) -> f64 {
        let r = du0 / self.omega;
        if self.zeta == 0. {
            return u0.hypot(r);
        }
        let (z, c) = (self.zeta, self.root());
        let mut phase = (r * c).atan2(z * r + u0);
        if phase <= 0. {
            phase += PI;
        }
        let at = (-z * phase / c).exp() * (u0 * phase.cos() + (r + z * u0) * (phase.sin() / c));
        u0.abs().max(at.abs())
    }

    /// The amplitude of the free oscillation with `u(0) = u0`,
    /// `u'(0) = du0`: `hypot(u0, B)` in [`Plant::free_peak`]'s notation, the
    /// factor of its decaying envelope `exp(-zeta w t)` (undamped, the same
    /// as the peak). The ratio of two of these is the shaper literature's
    /// residual vibration; unlike the peak it does not depend on where in
    /// its cycle the oscillation is at `t = 0`.
    fn free_amplitude(&self, u0: f64, du0: f64) -> f64 {
        let r = du0 / self.omega;
        if self.zeta == 0. {
            return u0.hypot(r);
        }
        u0.hypot((r + self.zeta * u0) / self.root())
    }

    /// The responses over a time `s` ([`Kernel`]).
    fn kernel(&self, s: f64) -> Kernel {
        let (w, z) = (self.omega, self.zeta);
        let theta = w * s;
        if theta < SERIES_BELOW {
            // The displacement response c = sum c_i theta^i (c'' + 2 zeta c'
            // + c = 0 in theta, c(0) = 1, c'(0) = 0) has the recurrence
            // c_(i+2) = -(2 zeta (i+1) c_(i+1) + c_i) / ((i+2)(i+1)); with
            // t_i = -c_i theta^(i-2) (i >= 2), m = 1 - c, k = -c',
            // n = ∫m and o = ∫n: m/theta² = sum t_i, k/theta = sum i t_i,
            // n/theta³ = sum t_i/(i+1), o/theta⁴ = sum t_i/((i+1)(i+2)).
            let (mut t0, mut t1) = (0.5, -z * theta / 3.);
            let mut m = t0 + t1;
            let mut k = 2. * t0 + 3. * t1;
            let mut n = t0 / 3. + t1 / 4.;
            let mut o = t0 / 12. + t1 / 20.;
            let mut i = 2.;
            while t0.abs().max(t1.abs()) > 1e-18 && i < 60. {
                let t2 =
                    -(2. * z * (i + 1.) * t1 * theta + t0 * theta * theta) / ((i + 2.) * (i + 1.));
                m += t2;
                k += (i + 2.) * t2;
                n += t2 / (i + 3.);
                o += t2 / ((i + 3.) * (i + 4.));
                (t0, t1) = (t1, t2);
                i += 1.;
            }
            let (th2, kt) = (theta * theta, theta * k);
            let g = 1. - th2 * m;
            Kernel {
                g,
                dg: -w * kt,
                h: s * k,
                dh: g - 2. * z * kt,
                one_less_g: th2 * m,
                h_less_g1: -2. * z * s * theta * m,
                s_less_g1: s * th2 * n,
                g2: s * s * (0.5 - th2 * o),
            }
        } else {
            let c = self.root();
            let e = (-z * theta).exp();
            let (sn, cs) = (c * theta).sin_cos();
            let g = e * (cs + z / c * sn);
            let k = e * (sn / c);
            let m = 1. - g;
            // G1 = (k + 2 zeta m)/w, G2 = (m + 2 zeta (theta - w G1))/w².
            let s_less_g1 = s - (k + 2. * z * m) / w;
            Kernel {
                g,
                dg: -w * k,
                h: k / w,
                dh: g - 2. * z * k,
                one_less_g: m,
                h_less_g1: -2. * z * m / w,
                s_less_g1,
                g2: (m / w + 2. * z * s_less_g1) / w,
            }
        }
    }
}

impl TryFrom<Mode> for Plant {
    type Error = SimError;
    /// [`Plant::new`].
    ///
    /// ```
    /// use jm_core::Mode;
    /// use jm_sim::{Plant, SimError};
    /// assert_eq!(Plant::try_from(Mode::new(1.0, 0.1))?.period(), 1.0);
    /// assert_eq!(Plant::try_from(Mode::new(-1.0, 0.0)), Err(SimError::BadPeriod));
    /// # Ok::<(), SimError>(())
    /// ```
    fn try_from(mode: Mode) -> Result<Plant, SimError> {
        Plant::new(mode)
    }
}

/// Where the oscillator's functions switch from their power series to their
/// closed forms, in `theta = w*s`. Below it `1 - g` (about `theta²/2`) and
/// `theta - k - 2*zeta*(1 - g)` (about `theta³/6`) would lose
/// `log10(1/theta²)` digits and more; at it the closed forms lose a few
/// units in the last place, and the series (terms falling at least as
/// `(2*theta)^i/i!`) needs about 20 terms for 1e-18.
const SERIES_BELOW: f64 = 0.5;

/// The responses of the oscillator (the memo's eq. 3 with its input held
/// at 0) over a time `s`: `g` and `dg = g'` from a unit displacement, `h`
/// and `dh = h'` from a unit velocity, `one_less_g = 1 - g`, and with
/// `G1 = ∫g`: `h_less_g1 = h - G1` (`-2*zeta*(1 - g)/w`),
/// `s_less_g1 = s - G1` and `g2 = ∫G1`, each computed without cancelling.
struct Kernel {
    g: f64,
    dg: f64,
    h: f64,
    dh: f64,
    one_less_g: f64,
    h_less_g1: f64,
    s_less_g1: f64,
    g2: f64,
}

/// `a*b`, and 0 when `a` is 0 whatever `b` (an infinite response to a
/// forcing that is not there is no response).
fn times(a: f64, b: f64) -> f64 {
    if a == 0. {
        0.
    } else {
        a * b
    }
}

/// One quadratic piece of the command: `y = p + v*s + a*s²/2` for
/// `s = t - t0` in `[0, dt]` (`dt` infinite for the last piece).
///
/// ```
/// let q = jm_sim::Piece { t0: 0.0, dt: 1.0, p: 1.0, v: 0.0, a: 0.0 };
/// assert_eq!(q.p, 1.0);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Piece {
    /// Start time.
    pub t0: f64,
    /// Duration (`f64::INFINITY` for the final piece).
    pub dt: f64,
    /// Position at `t0`.
    pub p: f64,
    /// Velocity at `t0`.
    pub v: f64,
    /// Acceleration.
    pub a: f64,
}

impl Piece {
    /// The command `(y, y')` at `s` into the piece.
    fn command(&self, s: f64) -> (f64, f64) {
        (
            self.p + self.v * s + times(self.a, s * s / 2.),
            self.v + times(self.a, s),
        )
    }
}

/// The state of the mass at one time, and the command there.
///
/// ```
/// let s = jm_sim::Sample { t: 0.0, x: 0.0, v: 0.0, y: 0.0 };
/// assert_eq!(s.x - s.y, 0.0);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// Time.
    pub t: f64,
    /// Position of the mass.
    pub x: f64,
    /// Velocity of the mass.
    pub v: f64,
    /// Commanded position.
    pub y: f64,
}

/// The exact response to a piecewise-quadratic command.
///
/// ```
/// use jm_sim::{Piece, Plant, Response};
/// // Undamped, a unit step at t = 0: x = 1 - cos(w t) (memo eq. 9).
/// let plant = Plant::from_period(1.0, 0.0).unwrap();
/// let r = Response::new(plant, &[Piece { t0: 0.0, dt: f64::INFINITY, p: 1.0, v: 0.0, a: 0.0 }], 0.0, 0.0).unwrap();
/// assert!((r.at(0.5).x - 2.0).abs() < 1e-12);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Response {
    plant: Plant,
    pieces: Vec<Piece>,
    /// The lag `x - y` and the velocity `x'` at the start of each piece.
    starts: Vec<(f64, f64)>,
}

impl Response {
    /// Responds to `pieces` (contiguous, in time order, the last one
    /// unbounded) from the state `(x0, v0)` at the first piece's start.
    /// Empty, non-finite or disordered pieces are [`SimError::BadPieces`].
    ///
    /// ```
    /// use jm_sim::{Piece, Plant, Response, SimError};
    /// let p = Plant::from_period(1.0, 0.0).unwrap();
    /// assert_eq!(Response::new(p, &[], 0.0, 0.0).unwrap_err(), SimError::BadPieces);
    /// ```
    pub fn new(plant: Plant, pieces: &[Piece], x0: f64, v0: f64) -> Result<Response, SimError> {
        let finite = pieces.iter().all(|q| {
            q.t0.is_finite() && q.p.is_finite() && q.v.is_finite() && q.a.is_finite() && q.dt > 0.
        });
        let ordered = pieces
            .windows(2)
            .all(|w| w[0].dt.is_finite() && w[1].t0 >= w[0].t0);
        if pieces.is_empty() || !finite || !ordered || !x0.is_finite() || !v0.is_finite() {
            return Err(SimError::BadPieces);
        }
        Ok(Response::checked(plant, pieces, x0, v0))
    }

    /// [`Response::new`] for pieces known to be usable.
    fn checked(plant: Plant, pieces: &[Piece], x0: f64, v0: f64) -> Response {
        let mut starts = Vec::with_capacity(pieces.len());
        // The lag and the velocity at the start of the next piece.
        let mut state = (x0 - pieces[0].p, v0);
        for (j, q) in pieces.iter().enumerate() {
            starts.push(state);
            if let Some(next) = pieces.get(j + 1) {
                let (e, v) = Self::advance(plant, q, state, q.dt);
                state = (e + (q.command(q.dt).0 - next.p), v);
            }
        }
        Response {
            plant,
            pieces: pieces.to_vec(),
            starts,
        }
    }

    /// The response to axis `axis` of a trajectory, starting at `t_first` at
    /// rest relative to the command *before* the start (`x = P[0]`,
    /// `x' = v0`: the table's extrapolation backwards), and following the
    /// table's extrapolation after its end. `None` for an axis it does not
    /// have. (The first segment's fitted `V[0]` can differ slightly from
    /// `v0`, e.g. where Posicast's inner trajectory starts inside it; taking
    /// it as the start velocity would seed a spurious ringing of `|V[0] - v0|/w`.)
    ///
    /// ```
    /// use jm_core::{Generator, Move, Profile};
    /// use jm_sim::{Plant, Response};
    /// let t = Generator::new(Profile::TylerA, 0.02).axis(Move::new(0.0, 1.0, 0.67, 0.2)).fastest()?;
    /// let r = Response::of(&t, 0, Plant::from_period(1.0, 0.0).unwrap()).unwrap();
    /// assert!(r.ringing_after(t.duration()) > 1e-3); // plain TylerA rings
    /// # Ok::<(), jm_core::Error>(())
    /// ```
    #[must_use]
    pub fn of(t: &Trajectory, axis: usize, plant: Plant) -> Option<Response> {
        let tab = t.table(axis)?;
        let h = t.axes()[axis].header;
        let dt = t.dt();
        let mut pieces: Vec<Piece> = (0..tab.len())
            .filter_map(|j| {
                let e = tab.entry(j)?;
                Some(Piece {
                    t0: t.t_first() + j as f64 * dt,
                    dt,
                    p: e.p,
                    v: e.v,
                    a: e.a,
                })
            })
            .collect();
        pieces.push(Piece {
            t0: t.t_first() + tab.len() as f64 * dt,
            dt: f64::INFINITY,
            p: h.pf,
            v: h.vf,
            a: h.af,
        });
        let first = pieces[0];
        Some(Response::checked(plant, &pieces, first.p, h.v0))
    }

    /// The lag `x - y` and the velocity `x'` at `s` into piece `q`, from
    /// `(e0, v0)` at its start (module docs). The lag's `v0*h - v*G1` is
    /// taken as `(v0 - v)*h + v*(h - G1)`, which does not cancel when the
    /// mass moves with the command (a stiff mode); the velocity is kept
    /// whole, which does not lose a soft mode's small one to rounding.
    fn advance(plant: Plant, q: &Piece, (e0, v0): (f64, f64), s: f64) -> (f64, f64) {
        let k = plant.kernel(s);
        let e = times(e0, k.g) + times(v0 - q.v, k.h) + times(q.v, k.h_less_g1) - times(q.a, k.g2);
        let v =
            times(e0, k.dg) + times(v0, k.dh) + times(q.v, k.one_less_g) + times(q.a, k.s_less_g1);
        (e, v)
    }

    /// The mass and the command at `s` into piece `i`.
    fn sample(&self, i: usize, t: f64) -> Sample {
        let q = &self.pieces[i];
        let s = (t - q.t0).max(0.);
        let (e, v) = Self::advance(self.plant, q, self.starts[i], s);
        Sample {
            t,
            x: q.command(s).0 + e,
            v,
            y: q.command(s).0,
        }
    }

    /// The piece that holds `t` (the first for earlier times).
    fn piece(&self, t: f64) -> usize {
        self.pieces
            .partition_point(|q| q.t0 + q.dt <= t)
            .min(self.pieces.len() - 1)
    }

    /// The mass and the command at time `t` (at or after the first piece's
    /// start).
    ///
    /// ```
    /// use jm_sim::{Piece, Plant, Response};
    /// let p = Plant::from_period(1.0, 0.0).unwrap();
    /// let r = Response::new(p, &[Piece { t0: 0.0, dt: f64::INFINITY, p: 0.0, v: 1.0, a: 0.0 }], 0.0, 0.0).unwrap();
    /// // A ramp from rest: x = t - sin(w t)/w.
    /// let w = 2.0 * std::f64::consts::PI;
    /// assert!((r.at(0.3).x - (0.3 - (w * 0.3).sin() / w)).abs() < 1e-12);
    /// ```
    #[must_use]
    pub fn at(&self, t: f64) -> Sample {
        self.sample(self.piece(t), t)
    }

    /// Samples `[from, to]` at `rate_hz` (both ends included when the span is
    /// a whole number of steps), walking the pieces with a cursor. A sample
    /// that is not finite (a soft mode far behind an accelerating command)
    /// is [`SimError::Unrepresentable`].
    ///
    /// ```
    /// use jm_sim::{Piece, Plant, Response};
    /// let p = Plant::from_period(1.0, 0.0).unwrap();
    /// let r = Response::new(p, &[Piece { t0: 0.0, dt: f64::INFINITY, p: 1.0, v: 0.0, a: 0.0 }], 0.0, 0.0).unwrap();
    /// let tr = r.trace(0.0, 1.0, 100.0).unwrap();
    /// assert_eq!(tr.len(), 101);
    /// assert!((tr[50].x - 2.0).abs() < 1e-12);
    /// ```
    pub fn trace(&self, from: f64, to: f64, rate_hz: f64) -> Result<Vec<Sample>, SimError> {
        if !(from.is_finite()
            && to.is_finite()
            && to >= from
            && rate_hz > 0.
            && rate_hz.is_finite())
        {
            return Err(SimError::BadSpan);
        }
        let n = sample_count(to - from, rate_hz)?;
        let n = ((to - from) * rate_hz + 1e-9).floor().min(n as f64 + 1.) as usize;
        let mut out = Vec::new();
        out.try_reserve_exact(n + 1)
            .map_err(|_| SimError::TooManySamples)?;
        let mut i = self.piece(from);
        out.extend((0..=n).map(|k| {
            let t = from + k as f64 / rate_hz;
            while i + 1 < self.pieces.len() && self.pieces[i].t0 + self.pieces[i].dt <= t {
                i += 1;
            }
            self.sample(i, t)
        }));
        if out.iter().any(|s| !(s.x.is_finite() && s.v.is_finite())) {
            return Err(SimError::Unrepresentable);
        }
        Ok(out)
    }

    /// The ringing left at time `t`, once the command is a single quadratic
    /// from there on (e.g. after the trajectory ends): the largest `|u|`
    /// the free oscillation `u` (the homogeneous part of `x - y` for the
    /// piece holding `t`) reaches from `t` on. Undamped it is the exact
    /// amplitude `sqrt(u² + (u'/w)²)`; damped, the first extremum (it is at
    /// most that, and stays finite near critical damping).
    ///
    /// ```
    /// use jm_sim::{Piece, Plant, Response};
    /// let p = Plant::from_period(1.0, 0.0).unwrap();
    /// let step = Response::new(p, &[Piece { t0: 0.0, dt: f64::INFINITY, p: 1.0, v: 0.0, a: 0.0 }], 0.0, 0.0).unwrap();
    /// assert!((step.ringing_after(0.0) - 1.0).abs() < 1e-12);
    /// ```
    #[must_use]
    pub fn ringing_after(&self, t: f64) -> f64 {
        let i = self.piece(t);
        let ((u, du), _) = self.free(i, (t - self.pieces[i].t0).max(0.));
        self.plant.free_peak(u, du)
    }

    /// [`Response::ringing_after`] the end of the command: the free
    /// oscillation of the last piece (the one that lasts for ever, e.g. a
    /// table's extrapolation) at its start. Unlike `ringing_after(T)` it
    /// never reads the piece before, which a time rounded a hair below the
    /// last piece's start would.
    ///
    /// ```
    /// use jm_sim::{Piece, Plant, Response};
    /// let p = Plant::from_period(1.0, 0.0).unwrap();
    /// let hold = Response::new(p, &[Piece { t0: 0.0, dt: f64::INFINITY, p: 0.0, v: 0.0, a: 0.0 }], 0.0, 0.0).unwrap();
    /// assert_eq!(hold.ringing_at_end(), 0.0); // at rest where it is told to be
    /// ```
    #[must_use]
    pub fn ringing_at_end(&self) -> f64 {
        let ((u, du), _) = self.free(self.pieces.len() - 1, 0.);
        self.plant.free_peak(u, du)
    }

    /// The amplitude of the free oscillation left at the end (the start of
    /// the last piece): the factor of its envelope `exp(-zeta w t)` from
    /// there, `sqrt(u² + ((u' + zeta w u)/w_d)²)`. Undamped it is
    /// [`Response::ringing_at_end`]; damped it is at least that (the first
    /// extremum comes after some decay, or is `|u|` itself).
    ///
    /// ```
    /// use jm_sim::{Piece, Plant, Response};
    /// // A unit step on a damped mode: u = -1, u' = 0 at the step.
    /// let p = Plant::from_period(1.0, 0.1).unwrap();
    /// let step = Response::new(p, &[Piece { t0: 0.0, dt: f64::INFINITY, p: 1.0, v: 0.0, a: 0.0 }], 0.0, 0.0).unwrap();
    /// let amplitude = 1.0 / (1.0f64 - 0.01).sqrt();
    /// assert!((step.amplitude_at_end() - amplitude).abs() < 1e-15);
    /// assert_eq!(step.ringing_at_end(), 1.0);
    /// ```
    #[must_use]
    pub fn amplitude_at_end(&self) -> f64 {
        let ((u, du), _) = self.free(self.pieces.len() - 1, 0.);
        self.plant.free_amplitude(u, du)
    }

    /// `x - y` at the start of the last piece without its free oscillation:
    /// where the mass settles relative to the command (`-a/w²` for a
    /// constant acceleration `a`, undamped: the spring must push the mass
    /// along).
    ///
    /// ```
    /// use jm_sim::{Piece, Plant, Response};
    /// let p = Plant::from_period(1.0, 0.0).unwrap();
    /// let push = Response::new(p, &[Piece { t0: 0.0, dt: f64::INFINITY, p: 0.0, v: 0.0, a: 0.5 }], 0.0, 0.0).unwrap();
    /// let w = 2.0 * std::f64::consts::PI;
    /// assert!((push.offset_at_end() + 0.5 / (w * w)).abs() < 1e-15);
    /// ```
    #[must_use]
    pub fn offset_at_end(&self) -> f64 {
        self.free(self.pieces.len() - 1, 0.).1
    }

    /// The free oscillation `(u, u')` of piece `i` at `s` into it, and the
    /// particular solution minus the command there (the lag the mass
    /// settles to).
    ///
    /// The lag obeys `e'' + beta*e' + w²*e = -(a + beta*v) - beta*a*s` on
    /// the piece, whose particular solution is
    /// `e_p = -(a*(1 - 4*zeta²)/w + 2*zeta*(v + a*s))/w`, with
    /// `e_p' = -2*zeta*a/w`: 0 for a held position, whatever the mode.
    fn free(&self, i: usize, s: f64) -> ((f64, f64), f64) {
        let q = &self.pieces[i];
        let (e, v) = Self::advance(self.plant, q, self.starts[i], s);
        let (w, z) = (self.plant.omega, self.plant.zeta);
        let ep = -(times(q.a, (1. - 4. * z * z) / w) + times(2. * z, q.v + times(q.a, s))) / w;
        let dep = -times(2. * z * q.a, 1. / w);
        ((e - ep, v - q.command(s).1 - dep), ep)
    }

    /// The largest `|x - y|` over `[from, to]`, sampled `per_period` times a
    /// period (and at both ends); [`SimError::Unrepresentable`] if one is
    /// not finite.
    ///
    /// ```
    /// use jm_sim::{Piece, Plant, Response};
    /// let p = Plant::from_period(1.0, 0.0).unwrap();
    /// let step = Response::new(p, &[Piece { t0: 0.0, dt: f64::INFINITY, p: 1.0, v: 0.0, a: 0.0 }], 0.0, 0.0).unwrap();
    /// assert!((step.peak_error(0.0, 2.0, 400).unwrap() - 1.0).abs() < 1e-9);
    /// ```
    pub fn peak_error(&self, from: f64, to: f64, per_period: usize) -> Result<f64, SimError> {
        if !(from.is_finite() && to.is_finite() && to >= from) || per_period == 0 {
            return Err(SimError::BadSpan);
        }
        sample_count((to - from) / self.plant.period(), per_period as f64)?;
        let n = (((to - from) / self.plant.period()) * per_period as f64)
            .ceil()
            .max(1.) as usize;
        let peak = (0..=n)
            .map(|k| {
                let s = self.at(from + (to - from) * k as f64 / n as f64);
                (s.x - s.y).abs()
            })
            // Not f64::max, which would pass over a NaN.
            .fold(0., |m, e| if e > m || e.is_nan() { e } else { m });
        if peak.is_finite() {
            Ok(peak)
        } else {
            Err(SimError::Unrepresentable)
        }
    }
}

/// What a trajectory does to a mode: its duration, the largest error during
/// the motion, and what is left after it.
///
/// ```
/// use jm_core::{Generator, Move, Profile};
/// use jm_sim::{Plant, Residuals};
/// let plant = Plant::from_period(1.0, 0.0).unwrap();
/// let plain = Generator::new(Profile::TylerA, 0.02).axis(Move::new(0.0, 1.0, 0.67, 0.2)).fastest()?;
/// let shaped = Generator::new(Profile::TylerA, 0.02).axis(Move::new(0.0, 1.0, 0.67, 0.2).posicast(1.0, 0.0)).fastest()?;
/// let (a, b) = (Residuals::of(&plain, 0, plant, 5.0).unwrap(), Residuals::of(&shaped, 0, plant, 5.0).unwrap());
/// assert!(b.ringing < 0.01 * a.ringing);
/// # Ok::<(), jm_core::Error>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct Residuals {
    /// Trajectory duration `T`.
    pub duration: f64,
    /// Largest `|x - y|` during the motion.
    pub peak_during: f64,
    /// Largest `|x - y|` over the stated number of periods after the end.
    pub peak_after: f64,
    /// The largest excursion of the free oscillation left at the end
    /// ([`Response::ringing_at_end`]): 0 for a cancelled mode.
    pub ringing: f64,
    /// Where `x - y` settles at the end without the ringing
    /// ([`Response::offset_at_end`]): the constant offset of an
    /// accelerating target (memo Fig. 14).
    pub offset: f64,
    /// How many periods after the end `peak_after` covers.
    pub periods_after: f64,
    /// The amplitude of the free oscillation left at the end
    /// ([`Response::amplitude_at_end`]): the factor of its decaying
    /// envelope, in the units of the move.
    pub amplitude: f64,
    /// The residual vibration as input shapers define it: `amplitude`
    /// relative to that of the unshaped move (the same inner move without
    /// the shaper, on the same mode), each taken when its own move ends.
    /// A shaper promises this (its [`jm_core::shaper::Shaper::residual`]),
    /// not a size of `ringing`, which is absolute and, damped, the first
    /// peak rather than the envelope. [`Residuals::of`] takes the
    /// trajectory as its own unshaped move (1); [`Residuals::versus`]
    /// sets it from the actual unshaped move. `None` where the unshaped
    /// move leaves no vibration (no ratio to take).
    pub vs_unshaped: Option<f64>,
}

impl Residuals {
    /// Simulates axis `axis` of `t` on `plant`, `periods_after` periods past
    /// the end (200 samples a period for the peaks). A figure no double can
    /// hold (a mode too soft for an accelerating target) is
    /// [`SimError::Unrepresentable`], and a span of periods past `f64::MAX`
    /// [`SimError::BadSpan`], never a NaN or an infinity.
    ///
    /// A mode far softer than the move barely moves: the mass lags the
    /// whole move, so the ringing left is the move itself (here 1, to
    /// rounding):
    ///
    /// ```
    /// use jm_core::{Generator, Move, Profile};
    /// use jm_sim::{Plant, Residuals};
    /// let t = Generator::new(Profile::TylerA, 0.02).axis(Move::new(0.0, 1.0, 0.67, 0.2)).fastest()?;
    /// let r = Residuals::of(&t, 0, Plant::from_period(1e200, 0.0).unwrap(), 5.0).unwrap();
    /// assert!((r.ringing - 1.0).abs() < 1e-15 && (r.peak_after - 1.0).abs() < 1e-15);
    /// # Ok::<(), jm_core::Error>(())
    /// ```
    ///
    /// ```
    /// use jm_core::{Generator, Move, Profile};
    /// use jm_sim::{Plant, Residuals};
    /// let t = Generator::new(Profile::TylerB, 0.02).axis(Move::new(0.0, 1.0, 0.67, 0.2)).fastest()?;
    /// let r = Residuals::of(&t, 0, Plant::from_memo(1.0, 0.05).unwrap(), 5.0).unwrap();
    /// assert!(r.ringing < 3e-4 && r.peak_during > r.peak_after); // "about one arcsecond"
    /// # Ok::<(), jm_core::Error>(())
    /// ```
    pub fn of(
        t: &Trajectory,
        axis: usize,
        plant: Plant,
        periods_after: f64,
    ) -> Result<Residuals, SimError> {
        if !(periods_after > 0. && periods_after.is_finite()) {
            return Err(SimError::BadSpan);
        }
        let r = Response::of(t, axis, plant).ok_or(SimError::BadSpan)?;
        let (t0, t1) = (t.t_first(), t.t_first() + t.duration());
        let end = t1 + periods_after * plant.period();
        if !end.is_finite() {
            return Err(SimError::BadSpan);
        }
        let (ringing, offset) = (r.ringing_at_end(), r.offset_at_end());
        if !(ringing.is_finite() && offset.is_finite()) {
            return Err(SimError::Unrepresentable);
        }
        let amplitude = r.amplitude_at_end();
        if !amplitude.is_finite() {
            return Err(SimError::Unrepresentable);
        }
        Ok(Residuals {
            duration: t.duration(),
            peak_during: r.peak_error(t0, t1, 200)?,
            peak_after: r.peak_error(t1, end, 200)?,
            ringing,
            offset,
            periods_after,
            amplitude,
            vs_unshaped: ratio(amplitude, amplitude),
        })
    }

    /// These residuals with [`Residuals::vs_unshaped`] taken against axis
    /// `axis` of `unshaped` (the unshaped move,
    /// [`jm_core::Generator::unshaped`]) on the same `plant`. An axis it does
    /// not have is [`SimError::BadSpan`]; an amplitude no double holds,
    /// [`SimError::Unrepresentable`].
    ///
    /// ```
    /// use jm_core::shaper::{Design, Mode, Shaper};
    /// use jm_core::{Generator, Move, Profile};
    /// use jm_sim::{Plant, Residuals};
    /// let mode = Mode { period: 1.0, zeta: 0.0 };
    /// let g = Generator::new(Profile::TylerA, 0.01)
    ///     .axis(Move::new(0.0, 1.0, 0.67, 0.2).shaped(Shaper::design(Design::Zv, mode)?));
    /// let t = g.fastest()?;
    /// let plant = Plant::new(mode)?;
    /// let r = Residuals::of(&t, 0, plant, 5.0)?.versus(&g.unshaped(0, t.duration())?, 0, plant)?;
    /// assert!(r.vs_unshaped.unwrap() < 1e-9); // ZV cancels its mode
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn versus(
        self,
        unshaped: &Trajectory,
        axis: usize,
        plant: Plant,
    ) -> Result<Residuals, SimError> {
        let reference = Response::of(unshaped, axis, plant)
            .ok_or(SimError::BadSpan)?
            .amplitude_at_end();
        if !reference.is_finite() {
            return Err(SimError::Unrepresentable);
        }
        Ok(Residuals {
            vs_unshaped: ratio(self.amplitude, reference),
            ..self
        })
    }
}

/// `a / b`, or `None` for `b = 0` (or a quotient no double holds).
fn ratio(a: f64, b: f64) -> Option<f64> {
    Some(a / b).filter(|q| b > 0. && q.is_finite())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A constant acceleration `a` from rest at 0, for ever.
    fn push(a: f64) -> [Piece; 1] {
        [Piece {
            t0: 0.,
            dt: f64::INFINITY,
            p: 0.,
            v: 0.,
            a,
        }]
    }
    use approx::assert_relative_eq;

    fn step(t0: f64, height: f64) -> Piece {
        Piece {
            t0,
            dt: f64::INFINITY,
            p: height,
            v: 0.,
            a: 0.,
        }
    }

    /// Hildebrand (memo eqs. 9–11): a constant force over 0 < t < t0 leaves
    /// the amplitude (2A/k)|sin(w0*t0/2)|, zero when t0 is a whole period.
    #[test]
    fn hildebrand_pulse_leaves_the_closed_form_amplitude() {
        let plant = Plant::from_period(1.0, 0.0).unwrap();
        let w = plant.omega;
        for t0 in [0.1, 0.25, 0.5, 0.77, 1.0, 1.3, 2.0, 3.0] {
            // A force A = k*1 is a unit step of y, removed at t0.
            let pieces = [
                Piece {
                    t0: 0.,
                    dt: t0,
                    p: 1.,
                    v: 0.,
                    a: 0.,
                },
                step(t0, 0.),
            ];
            let r = Response::new(plant, &pieces, 0., 0.).unwrap();
            let expect = 2. * (w * t0 / 2.).sin().abs();
            assert_relative_eq!(
                r.ringing_after(t0 + 0.123),
                expect,
                epsilon = 1e-12,
                max_relative = 1e-9
            );
            // And the motion itself, eq. (11): x = (2A/k) sin(w t0/2) sin(w (t - t0/2)).
            for t in [t0 + 0.1, t0 + 0.37, t0 + 2.9] {
                let x = 2. * (w * t0 / 2.).sin() * (w * (t - t0 / 2.)).sin();
                assert_relative_eq!(r.at(t).x, x, epsilon = 1e-12, max_relative = 1e-9);
            }
            // While the force acts, eq. (10): x = 1 - cos(w t).
            let t = t0 * 0.6;
            assert_relative_eq!(
                r.at(t).x,
                1. - (w * t).cos(),
                epsilon = 1e-12,
                max_relative = 1e-9
            );
        }
    }

    #[test]
    fn damped_step_matches_the_closed_form() {
        let plant = Plant::from_period(0.77, 0.08).unwrap();
        let (w, z) = (plant.omega, plant.zeta);
        let wd = w * (1. - z * z).sqrt();
        let r = Response::new(plant, &[step(0., 1.)], 0., 0.).unwrap();
        for t in [0.05, 0.3, 1.1, 4.0] {
            let x = 1. - (-z * w * t).exp() * ((wd * t).cos() + z * w / wd * (wd * t).sin());
            assert_relative_eq!(r.at(t).x, x, epsilon = 1e-12, max_relative = 1e-9);
        }
    }

    /// The ringing is the largest |x - y| the free oscillation reaches from
    /// then on (here the command is a constant step, so x - y is all free
    /// oscillation): against a dense sampling over ten periods, whose own
    /// error at the peak is (w dt)^2/2 < 1e-7 of it, for light, strong and
    /// near-critical damping (where an amplitude sqrt(u² + B²) would read
    /// millions of times too high).
    #[test]
    fn ringing_is_the_largest_excursion_left() {
        for z in [0., 0.008, 0.08, 0.5, 0.9999999] {
            let plant = Plant::from_period(0.77, z).unwrap();
            let r = Response::new(plant, &[step(0., 1.)], 0., 0.).unwrap();
            for t0 in [0., 0.3, 1.0, 2.05] {
                let n = 200_000;
                let span = 10. * plant.period();
                let peak = (0..=n)
                    .map(|k| (r.at(t0 + span * k as f64 / n as f64).x - 1.).abs())
                    .fold(0., f64::max);
                let ring = r.ringing_after(t0);
                assert!(ring >= peak * (1. - 1e-12), "{z} {t0}: {ring} < {peak}");
                assert_relative_eq!(ring, peak, max_relative = 1e-7, epsilon = 1e-300);
            }
        }
    }

    /// A constant acceleration from rest: undamped, e = x - y is exactly
    /// -(a/w²)(1 - cos w t), a constant offset -a/w² plus ringing (memo
    /// Fig. 14's "constant offset ... due to constant acceleration"). With
    /// damping on the absolute velocity (the memo's eq. 3), the ringing decays
    /// and the lag tends to -(a + beta*q1)/w² - (beta*a/w²)*t.
    #[test]
    fn constant_acceleration_offsets_by_a_over_w_squared() {
        let a = 0.015;
        let ramp = push(a);
        let plant = Plant::from_period(1.0, 0.0).unwrap();
        let w2 = plant.omega * plant.omega;
        let r = Response::new(plant, &ramp, 0., 0.).unwrap();
        for t in [0.2, 0.9, 7.3] {
            let s = r.at(t);
            assert_relative_eq!(
                s.x - s.y,
                -(a / w2) * (1. - (plant.omega * t).cos()),
                epsilon = 1e-14,
                max_relative = 1e-9
            );
        }
        let damped = Plant::from_period(1.0, 0.1).unwrap();
        let (w2, beta) = (damped.omega * damped.omega, 2. * 0.1 * damped.omega);
        let q1 = -beta * a / w2;
        let r = Response::new(damped, &ramp, 0., 0.).unwrap();
        let s = r.at(60.); // the ringing has decayed by exp(-38)
        assert_relative_eq!(
            s.x - s.y,
            -(a + beta * q1) / w2 - beta * a / w2 * 60.,
            max_relative = 1e-9
        );
    }

    #[test]
    fn piecewise_is_continuous_across_pieces() {
        let plant = Plant::from_period(1.0, 0.02).unwrap();
        let pieces = [
            Piece {
                t0: 0.,
                dt: 0.4,
                p: 0.,
                v: 0.,
                a: 1.,
            },
            Piece {
                t0: 0.4,
                dt: 0.4,
                p: 0.08,
                v: 0.4,
                a: -1.,
            },
            step(0.8, 0.16),
        ];
        let r = Response::new(plant, &pieces, 0., 0.).unwrap();
        for t in [0.4, 0.8] {
            let (a, b) = (r.at(t - 1e-10), r.at(t + 1e-10));
            assert_relative_eq!(a.x, b.x, epsilon = 1e-9);
            assert_relative_eq!(a.v, b.v, epsilon = 1e-8);
        }
    }

    #[test]
    fn bad_pieces_are_refused() {
        let p = Plant::from_period(1., 0.).unwrap();
        assert_eq!(Response::new(p, &[], 0., 0.), Err(SimError::BadPieces));
        assert_eq!(
            Response::new(p, &[step(0., f64::NAN)], 0., 0.),
            Err(SimError::BadPieces)
        );
        assert_eq!(
            Response::new(p, &[step(0., 1.)], f64::INFINITY, 0.),
            Err(SimError::BadPieces)
        );
        let out_of_order = [
            Piece {
                t0: 1.,
                dt: 1.,
                p: 0.,
                v: 0.,
                a: 0.,
            },
            step(0., 1.),
        ];
        assert_eq!(
            Response::new(p, &out_of_order, 0., 0.),
            Err(SimError::BadPieces)
        );
        let zero = [
            Piece {
                t0: 0.,
                dt: 0.,
                p: 0.,
                v: 0.,
                a: 0.,
            },
            step(0., 1.),
        ];
        assert_eq!(Response::new(p, &zero, 0., 0.), Err(SimError::BadPieces));
    }

    use jm_core::{Generator, Move, Profile};

    /// The memo's unit step: TylerA from 0 to 1 at dt = 0.02 (T = 4.48 s).
    fn unit_move() -> Trajectory {
        Generator::new(Profile::TylerA, 0.02)
            .axis(Move::new(0., 1., 0.67, 0.2))
            .fastest()
            .unwrap()
    }

    /// The periods of a sweep: `per_decade` a decade from `10^lo` to `10^hi`.
    fn decades(lo: i32, hi: i32, per_decade: i32) -> impl Iterator<Item = f64> {
        (lo * per_decade..=hi * per_decade).map(move |k| 10f64.powf(k as f64 / per_decade as f64))
    }

    /// A mode far softer than the move (`w*T` small) barely moves: to first
    /// order in `w²`, undamped, `x(T) = w² I1` and `x'(T) = w² I0` with
    /// `I1 = ∫(T - t) y dt`, `I0 = ∫y dt` (the mass starts at rest at 0), so
    /// the ringing about the target 1, `hypot(1 - x(T), x'(T)/w)`, is
    /// `1 - w² (I1 - I0²/2) + O(w⁴ T⁴)`. The integrals are Simpson's rule on
    /// each piece, exact for the cubic `(T - t) y`. Against it the ringing
    /// is checked from P = 100 s (w T = 0.28) to 1e7 s, where the rounding
    /// of the ringing reaches the size of `w² K`: the relative tolerance is
    /// the next order, `(w T)²`, plus that rounding over `w² K`. The lag
    /// (about the whole move, 1) is carried from piece to piece, and each
    /// of the `N` pieces rounds it by at most a few ulps: `4 N eps`. The
    /// 1999-style particular solution `q0 = P - a/w²` cancelled to 3e-7 of
    /// the move at 1e6 s, 6 times that tolerance, and to 2000 times the
    /// move at 1e20 s.
    #[test]
    fn a_soft_mode_lags_the_whole_move() {
        let t = unit_move();
        let tt = t.duration();
        let r0 = Response::of(&t, 0, Plant::from_period(1., 0.).unwrap()).unwrap();
        let (mut i0, mut i1) = (0., 0.);
        let last = r0.pieces.len() - 1;
        for q in &r0.pieces[..last] {
            let y = |s: f64| q.command(s).0;
            let h = q.dt;
            let f = |s: f64| (tt - (q.t0 - t.t_first() + s), y(s));
            let (a, b, c) = (f(0.), f(h / 2.), f(h));
            i0 += h / 6. * (a.1 + 4. * b.1 + c.1);
            i1 += h / 6. * (a.0 * a.1 + 4. * b.0 * b.1 + c.0 * c.1);
        }
        let k = i1 - i0 * i0 / 2.;
        assert!(k > 0.1 && k < tt * tt, "{k}");
        let rounding = 4. * r0.pieces.len() as f64 * f64::EPSILON;
        for p in decades(2, 7, 4) {
            let plant = Plant::from_period(p, 0.).unwrap();
            let w2 = plant.omega * plant.omega;
            let r = Residuals::of(&t, 0, plant, 5.).unwrap();
            let got = (1. - r.ringing) / w2;
            let tol = w2 * tt * tt + rounding / (w2 * k);
            assert_relative_eq!(got, k, max_relative = tol);
        }
    }

    /// The unit move on modes from 1e6 s to the largest period (1e308):
    /// the ringing is `1 - w² K` ([`a_soft_mode_lags_the_whole_move`]),
    /// within `(w T)²` of 1 (`K < T²`, checked there) and the rounding of
    /// the lag over the `N` pieces, `4 N eps` (1e-13), so 1 to rounding
    /// beyond 1e8 s; the largest error during and after the move, `1 - x`,
    /// is the same. Damped too (`zeta = 0.1`, where the
    /// ringing is `|u(T)| = 1 - x(T)`, the first extremum after it being
    /// smaller). Never NaN, never an infinity.
    #[test]
    fn the_softest_modes_ring_by_the_whole_move() {
        let t = unit_move();
        let tt = t.duration();
        for zeta in [0., 0.1] {
            for p in decades(6, 308, 2).chain([f64::MAX]) {
                let plant = Plant::from_period(p, zeta).unwrap();
                let r = Response::of(&t, 0, plant).unwrap();
                let rounding = 4. * r.pieces.len() as f64 * f64::EPSILON;
                let tol = (plant.omega * tt).powi(2) + rounding;
                assert!(
                    (r.ringing_at_end() - 1.).abs() <= tol,
                    "P = {p:e}: {}",
                    r.ringing_at_end()
                );
                assert!(r.offset_at_end() == 0., "P = {p:e}");
                if p <= 1e200 {
                    let res = Residuals::of(&t, 0, plant, 5.).unwrap();
                    for x in [res.ringing, res.peak_during, res.peak_after] {
                        assert!((x - 1.).abs() <= tol, "P = {p:e}, zeta {zeta}: {res:?}");
                    }
                }
            }
            // Five periods of 1e308 s are past f64::MAX.
            let plant = Plant::from_period(1e308, zeta).unwrap();
            assert_eq!(Residuals::of(&t, 0, plant, 5.), Err(SimError::BadSpan));
        }
    }

    /// Where the lag is more than a double holds (a soft mode behind an
    /// accelerating target: `-a/w²`), the figures are refused, not NaN.
    #[test]
    fn an_unrepresentable_lag_is_refused() {
        let m = Move {
            vf: 0.01,
            af: 0.001,
            ..Move::new(0., 1., 0.67, 0.2)
        };
        let t = Generator::new(Profile::TylerC, 0.02)
            .axis(m)
            .fastest()
            .unwrap();
        let ok = Residuals::of(&t, 0, Plant::from_period(1e100, 0.).unwrap(), 5.).unwrap();
        let w = 2. * PI / 1e100;
        assert_relative_eq!(ok.offset, -0.001 / (w * w), max_relative = 1e-12);
        for p in [1e160, 1e200, 1e300] {
            let plant = Plant::from_period(p, 0.).unwrap();
            assert_eq!(
                Residuals::of(&t, 0, plant, 5.),
                Err(SimError::Unrepresentable)
            );
            let r = Response::of(&t, 0, plant).unwrap();
            let span = r.trace(0., 1., 10.);
            assert!(span.is_ok_and(|s| s.iter().all(|s| s.x.is_finite())));
        }
    }

    /// The series and the closed forms meet at `theta = w s = 1/2`: across
    /// it, and over `theta` from 1e-300 to 1e3, one piece with position,
    /// velocity and acceleration, from a lag, on a damped mode, against a
    /// fine Runge–Kutta integration of `e'' = -beta e' - w² e + f0 + f1 s`
    /// in the time `theta` (4000 steps: error about 1e-13 of the state),
    /// and undamped against `e = -(a/w²) 2 sin²(theta/2)` from rest.
    #[test]
    fn the_series_and_the_closed_forms_agree() {
        let q = Piece {
            t0: 0.,
            dt: f64::INFINITY,
            p: 0.3,
            v: -0.7,
            a: 1.9,
        };
        let (e0, v0) = (0.2, -0.45);
        for zeta in [0.05, 0.7] {
            let plant = Plant::from_period(2. * PI, zeta).unwrap(); // w = 1
                                                                    // e' = x' - y', x'' = -2 zeta x' - e.
            let rhs = |s: f64, (e, v): (f64, f64)| (v - q.v - q.a * s, -2. * zeta * v - e);
            for theta in [1e-3, 0.1, 0.4999999, 0.5, 0.5000001, 1.3, 7.] {
                let n = 4000;
                let h = theta / n as f64;
                let mut y = (e0, v0);
                for i in 0..n {
                    let s = i as f64 * h;
                    let k1 = rhs(s, y);
                    let k2 = rhs(s + h / 2., (y.0 + h / 2. * k1.0, y.1 + h / 2. * k1.1));
                    let k3 = rhs(s + h / 2., (y.0 + h / 2. * k2.0, y.1 + h / 2. * k2.1));
                    let k4 = rhs(s + h, (y.0 + h * k3.0, y.1 + h * k3.1));
                    y.0 += h / 6. * (k1.0 + 2. * k2.0 + 2. * k3.0 + k4.0);
                    y.1 += h / 6. * (k1.1 + 2. * k2.1 + 2. * k3.1 + k4.1);
                }
                let (e, v) = Response::advance(plant, &q, (e0, v0), theta);
                assert_relative_eq!(e, y.0, epsilon = 1e-13, max_relative = 1e-12);
                assert_relative_eq!(v, y.1, epsilon = 1e-13, max_relative = 1e-12);
            }
        }
        for p in [1e-200, 1e-3, 1., 1e3, 1e200] {
            let plant = Plant::from_period(p, 0.).unwrap();
            let w = plant.omega;
            for theta in [1e-300, 1e-9, 0.3, 0.4999999, 0.5, 0.5000001, 2., 1e3] {
                let s = theta / w;
                // At rest relative to the command: e = 0, x' = y' = v.
                let (e, v) = Response::advance(plant, &q, (0., q.v), s);
                // The phase of s itself (theta to rounding).
                let (sh, ch) = (w * s / 2.).sin_cos();
                // Products of finite factors, as is the answer.
                let want = -2. * q.a * (sh / w) * (sh / w);
                assert_relative_eq!(e, want, max_relative = 1e-13, epsilon = 1e-300);
                // x' = y' + e', to rounding of y' (the velocity is kept whole).
                let (dy, de) = (q.command(s).1, -2. * q.a * (sh / w) * ch);
                assert!(
                    (v - (dy + de)).abs() <= 1e-13 * (dy.abs() + de.abs()),
                    "{v} {dy} {de}"
                );
            }
        }
    }

    /// Stiff modes, down to the smallest period whose `w` is finite: a
    /// unit step from rest rings by exactly 1 (`x = 1 - cos w t`), a
    /// constant acceleration `a` settles at `-a/w²` and rings by `a/w²`
    /// (where that is a normal number: P >= 1e-150), never NaN, at every
    /// time whose phase `w t` is a double (beyond it the phase, and so the
    /// state, is not a number: [`Response::trace`] and [`Residuals::of`]
    /// refuse it).
    #[test]
    fn stiff_modes_are_exact() {
        let a = 0.015;
        let push = push(a);
        let small = 2. * PI / f64::MAX * (1. + 4. * f64::EPSILON);
        for p in decades(-307, -1, 1).chain([small]) {
            let plant = Plant::from_period(p, 0.).unwrap();
            let step = Response::new(plant, &[step(0., 1.)], 0., 0.).unwrap();
            for t in [1e-3, 0.1, 7.]
                .into_iter()
                .filter(|t| (plant.omega * t).is_finite())
            {
                assert_relative_eq!(step.ringing_after(t), 1., max_relative = 1e-15);
                let s = step.at(t);
                assert!(s.x.is_finite() && s.v.is_finite() && (s.x - 1.).abs() <= 1.);
            }
            let w2 = plant.omega * plant.omega;
            let r = Response::new(plant, &push, 0., 0.).unwrap();
            if p >= 1e-150 {
                assert_relative_eq!(r.offset_at_end(), -a / w2, max_relative = 1e-14);
                assert_relative_eq!(r.ringing_after(1e-3), a / w2, max_relative = 1e-12);
            } else {
                assert!(r.offset_at_end() <= 0. && r.offset_at_end() > -1e-290);
                assert!(r.ringing_after(1e-3) >= 0. && r.ringing_after(1e-3) < 1e-290);
            }
        }
    }

    /// The unit move on stiff modes: the mass follows the command, and what
    /// rings after it is what its pieces' joins kick in. Undamped the free
    /// oscillation's amplitude `hypot(u, u'/w)` is constant on a piece and
    /// a join adds at most `|dp| + |dv|/w + |da|/w²` to it (the jumps of
    /// the command and of its particular lag `-a/w²`), the start
    /// `|a0|/w²`: the ringing is within the sum of these, finite, for
    /// periods down to 1e-300 (where the rounding of the joins, 1e-17,
    /// is all of it). The figures over time are refused, at 200 samples a
    /// period, as too many samples.
    #[test]
    fn stiff_modes_ring_by_at_most_the_joins() {
        let t = unit_move();
        for p in [1e-3, 1e-6, 1e-20, 1e-100, 1e-300] {
            let plant = Plant::from_period(p, 0.).unwrap();
            let r = Response::of(&t, 0, plant).unwrap();
            let w = plant.omega;
            let mut bound = r.pieces[0].a.abs() / w / w + r.starts[0].1.abs() / w;
            for j in 0..r.pieces.len() - 1 {
                let (q, next) = (&r.pieces[j], &r.pieces[j + 1]);
                let (y, dy) = q.command(q.dt);
                bound +=
                    (y - next.p).abs() + (dy - next.v).abs() / w + (q.a - next.a).abs() / w / w;
            }
            let ring = r.ringing_at_end();
            assert!(
                ring.is_finite() && ring <= bound * (1. + 1e-9),
                "P = {p:e}: {ring} > {bound}"
            );
            if p <= 1e-6 {
                assert_eq!(
                    Residuals::of(&t, 0, plant, 5.),
                    Err(SimError::TooManySamples)
                );
            }
            let damped = Response::of(&t, 0, Plant::from_period(p, 0.1).unwrap()).unwrap();
            assert!(damped.ringing_at_end().is_finite());
        }
    }

    #[test]
    fn bad_plants_are_refused() {
        assert_eq!(Plant::from_period(-1., 0.), Err(SimError::BadPeriod));
        assert_eq!(Plant::from_period(f64::NAN, 0.), Err(SimError::BadPeriod));
        assert_eq!(Plant::from_period(1., 1.), Err(SimError::BadDamping));
        assert_eq!(Plant::from_period(1., -0.1), Err(SimError::BadDamping));
        assert_eq!(Plant::from_memo(0., 0.05), Err(SimError::BadPeriod));
        // Subnormal periods and frequencies, and periods whose w overflows.
        assert_eq!(Plant::from_period(1e-310, 0.), Err(SimError::BadPeriod));
        assert_eq!(
            Plant::from_period(f64::MIN_POSITIVE, 0.),
            Err(SimError::BadPeriod)
        );
        assert_eq!(Plant::from_memo(1e-310, 0.05), Err(SimError::BadPeriod));
        assert_eq!(Plant::from_memo(f64::MAX, 0.), Err(SimError::BadPeriod));
        assert!(Plant::from_period(f64::MAX, 0.).is_ok());
    }
}
