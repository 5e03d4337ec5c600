//! The piecewise-parabolic (PVA) table: fitting it from a position sampler
//! (memo Step 9) and evaluating it at any time with extrapolation before the start and after the end.
//!
//! Segment `j` is `P[j] + V[j]*tau + A[j]*tau²/2` on
//! `[t_first + j*dt, t_first + (j+1)*dt]`; each parabola passes through the
//! sampled position at the start, the half step and the end of its interval.
//!
//! Layer 3 (the output): generic over what it samples (a `Sampler`); uses
//! only [`crate::error`].

use crate::error::{Error, ErrorKind, Field};

/// Position, velocity and acceleration at one time.
///
/// ```
/// # use jm_core::{Generator, Move, Profile};
/// let t = Generator::new(Profile::TylerA, 0.1).axis(Move::new(0.0, 1.0, 0.67, 0.2)).fastest()?;
/// let s: jm_core::Pva = t.eval_axis(0, 10.0)?; // after the end: at rest on the target
/// assert_eq!(s, jm_core::Pva { p: 1.0, v: 0.0, a: 0.0 });
/// # Ok::<(), jm_core::Error>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Pva {
    /// Position.
    pub p: f64,
    /// Velocity.
    pub v: f64,
    /// Acceleration.
    pub a: f64,
}

impl Pva {
    /// Whether all three values are finite.
    ///
    /// ```
    /// assert!(jm_core::Pva { p: 1.0, v: 0.0, a: 0.0 }.is_finite());
    /// assert!(!jm_core::Pva { p: f64::INFINITY, v: 0.0, a: 0.0 }.is_finite());
    /// ```
    #[must_use]
    #[inline(always)]
    pub fn is_finite(&self) -> bool {
        let z = crate::problem::zero_if_finite;
        z(self.p) + z(self.v) + z(self.a) == 0.
    }

    /// The values at evaluation time `t` if a double holds them all, else
    /// [`ErrorKind::EvalOverflow`] (`jmEvalTrajectory`'s last check).
    ///
    /// ```
    /// use jm_core::{ErrorKind, Pva};
    /// let far = Pva { p: f64::INFINITY, v: 1e300, a: 1.0 };
    /// assert_eq!(far.representable(1e300).unwrap_err().kind(), ErrorKind::EvalOverflow);
    /// assert!(Pva { p: 1.0, v: 0.0, a: 0.0 }.representable(2.0).is_ok());
    /// ```
    #[inline(always)]
    pub fn representable(self, t: f64) -> Result<Pva, Error> {
        if self.is_finite() {
            Ok(self)
        } else {
            Err(Error::of(ErrorKind::EvalOverflow, Field::T, t))
        }
    }
}

/// An evaluation time that is finite, else [`ErrorKind::BadEvalTime`]
/// (`jmEvalTrajectory`'s first check).
///
/// ```
/// use jm_core::{table::eval_time, ErrorKind};
/// assert_eq!(eval_time(2.5), Ok(2.5));
/// let e = eval_time(f64::NAN).unwrap_err();
/// assert_eq!((e.kind(), e.field(), e.axis()), (ErrorKind::BadEvalTime, Some("t"), None));
/// ```
#[inline(always)]
pub fn eval_time(t: f64) -> Result<f64, Error> {
    if crate::problem::zero_if_finite(t) == 0. {
        Ok(t)
    } else {
        Err(Error::of(ErrorKind::BadEvalTime, Field::T, t).global())
    }
}

/// The three columns of one axis's table, `n_T` entries each.
#[derive(Debug, Clone, PartialEq, Default)]
pub(crate) struct Columns {
    pub p: Vec<f64>,
    pub v: Vec<f64>,
    pub a: Vec<f64>,
}

/// A position to tabulate: its value, and its rise over a step computed
/// without differencing absolute positions (so a table far from 0 keeps
/// its velocities and accelerations).
pub(crate) trait Sampler {
    /// `p(t)`.
    fn position(&self, t: f64) -> f64;
    /// `p(t + tau) - p(t)`, accurate relative to itself.
    fn rise(&self, t: f64, tau: f64) -> f64;
    /// The rise seen from a frame moving at `v`: `p(t + tau) - p(t) - v*tau`
    /// (a weighted sum of reads may take `v*tau` off each read, its
    /// weights summing to 1 only to rounding: the second differences of
    /// [`bend`] are the same). Each piece of the motion subtracts `v` from
    /// its own velocity before multiplying by its length, so with `v` near
    /// the motion's velocity the result is small and keeps the digits that
    /// rounding a rise of about `v*tau` would lose.
    fn rise_in_frame(&self, t: f64, tau: f64, v: f64) -> f64;
    /// The largest speed in the motion's formulas over its largest
    /// acceleration: a time, against which [`plain_bends_suffice`] judges
    /// whether the rises' own second differences are precise.
    fn speed_per_accel(&self) -> f64;
    /// Fits the rows of [`fit_into`]; by default each row is sampled
    /// directly ([`fit_rows`]).
    fn fill(&self, t_first: f64, dt: f64, p: &mut [f64], v: &mut [f64], a: &mut [f64]) {
        fit_rows(self, t_first, dt, 0..p.len(), p, v, a);
    }
}

/// One row's entry from its position, its rises to the half step (`d_h`)
/// and to the end (`d_e`), and its second difference `bend`
/// (`p_e - 2 p_h + p_s`): the parabola through the three samples, with
/// `A = 4 bend/dt²`. The bend is `d_e - 2 d_h` where that is precise
/// ([`plain_bends_suffice`]), else from rises in a moving frame ([`bend`]).
#[inline(always)]
pub(crate) fn entry(p: f64, d_h: f64, d_e: f64, bend: f64, dt: f64) -> (f64, f64, f64) {
    (p, (4. * d_h - d_e) * (1. / dt), bend * (4. / (dt * dt)))
}

/// The second difference `p(t + dt) - 2 p(t + dt/2) + p(t)` of a step from
/// the sampler's rises in a frame moving at `v`
/// ([`Sampler::rise_in_frame`]): a motion linear in time has none, so any
/// `v` gives it in exact arithmetic, and a `v` near the step's velocity
/// keeps its rounding to that of the velocity's change over the motion,
/// not of the velocity itself.
///
/// In exact arithmetic it is `(dt²/4)` times the mean of the acceleration
/// over the step weighted by the tent `min(s, dt - s)`, so the fit's `A`
/// never exceeds the largest `|a|` of its step.
#[inline(always)]
pub(crate) fn bend<S: Sampler + ?Sized>(s: &S, t: f64, dt: f64, v: f64) -> f64 {
    s.rise_in_frame(t, dt, v) - 2. * s.rise_in_frame(t, 0.5 * dt, v)
}

/// The most a table's `A` may carry of the rises' rounding, relative to the
/// motion's peak acceleration, for `d_e - 2 d_h` to be its second
/// difference.
const PLAIN_BEND_TOL: f64 = 1e-8;

/// Whether the rises' own second difference `d_e - 2 d_h` is precise enough
/// for a table of step `dt` whose motion has the given
/// [`Sampler::speed_per_accel`] `k`. Each rise is of a speed times a step
/// at most and rounds by a few (4) ulps of that, so `d_e - 2 d_h` by 8 ulps
/// of `speed dt`, and `A = 4 (d_e - 2 d_h)/dt²` by `32 eps k/dt` of the
/// peak acceleration: within [`PLAIN_BEND_TOL`] of it the plain difference
/// is kept (the memo's formula, bit for bit); past it (a fast motion
/// beside a tiny `a_max dt`) the rises' rounding would be a visible part
/// of `a_max`, and the bend is taken in a frame moving with the step.
#[inline(always)]
pub(crate) fn plain_bends_suffice(k: f64, dt: f64) -> bool {
    !(32. * f64::EPSILON * k > PLAIN_BEND_TOL * dt)
}

/// Rows `rows` of [`fit_into`], each sampled directly.
pub(crate) fn fit_rows<S: Sampler + ?Sized>(
    s: &S,
    t_first: f64,
    dt: f64,
    rows: std::ops::Range<usize>,
    p: &mut [f64],
    v: &mut [f64],
    a: &mut [f64],
) {
    let half = dt / 2.;
    let plain = plain_bends_suffice(s.speed_per_accel(), dt);
    for j in rows {
        let t = t_first + (2 * j) as f64 * half;
        let (d_h, d_e) = (s.rise(t, half), s.rise(t, dt));
        let b = if plain {
            d_e - 2. * d_h
        } else {
            // The step's mean velocity is the frame of its second
            // difference (none if it is not finite: then neither is V).
            let mean = d_e / dt;
            bend(s, t, dt, if mean.is_finite() { mean } else { 0. })
        };
        (p[j], v[j], a[j]) = entry(s.position(t), d_h, d_e, b, dt);
    }
}

/// A zeroed column of `n` doubles; allocation failure is
/// [`ErrorKind::Alloc`] of the column `which` (`Field::P`, `V` or `A`).
pub(crate) fn column(n: usize, which: Field) -> Result<Vec<f64>, Error> {
    let mut c = Vec::new();
    c.try_reserve_exact(n)
        .map_err(|_| Error::of(ErrorKind::Alloc, which, n as f64))?;
    c.resize(n, 0.);
    Ok(c)
}

/// Fits the PVA table into `p`, `v`, `a` (of equal length `n_T`) for steps
/// of `dt` from `t_first` (memo Step 9), in one pass.
///
/// The parabola through the samples at the start, the half step and the end
/// of each step is the memo's, `V = (-3 p_s + 4 p_h - p_e)/dt` and
/// `A = (4 p_s - 8 p_h + 4 p_e)/dt²`, written with the rises
/// `d_h = p_h - p_s` and `d_e = p_e - p_s` from the sampler:
/// `V = (4 d_h - d_e)/dt`, and `A = 4 (d_e - 2 d_h)/dt²`, the second
/// difference `d_e - 2 d_h` taken from rises in a frame moving with the
/// step ([`bend`]) where the rises' own rounding would be a visible part
/// of `A` ([`plain_bends_suffice`]). `P` is the sampled position itself, as
/// before.
pub(crate) fn fit_into(
    t_first: f64,
    dt: f64,
    s: &impl Sampler,
    p: &mut [f64],
    v: &mut [f64],
    a: &mut [f64],
) {
    s.fill(t_first, dt, p, v, a);
}

/// Fits a table of `n_t` steps into fresh columns (see [`fit_into`]).
///
/// Allocation failure is [`ErrorKind::Alloc`], naming the column.
pub(crate) fn fit(n_t: usize, t_first: f64, dt: f64, s: &impl Sampler) -> Result<Columns, Error> {
    let mut cols = Columns {
        p: column(n_t, Field::P)?,
        v: column(n_t, Field::V)?,
        a: column(n_t, Field::A)?,
    };
    fit_into(t_first, dt, s, &mut cols.p, &mut cols.v, &mut cols.a);
    Ok(cols)
}

/// Where a table's segments lie: segment `j` starts at `t_first + j*dt`.
///
/// ```
/// use jm_core::table::{Ends, Grid};
/// let (p, v, a) = ([0.0, 1.0], [1.0, 1.0], [0.0, 0.0]);
/// let t = jm_core::TableRef::new(Grid { t_first: 10.0, dt: 2.0 }, Ends::default(), &p, &v, &a).unwrap();
/// assert_eq!(t.eval(12.5).p, 1.5); // segment 1, half a second in
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Grid {
    /// Start of the first segment.
    pub t_first: f64,
    /// Length of every segment.
    pub dt: f64,
}

/// What a table extrapolates with (before the start and after the end; the per-axis `v0`, `pf`, `vf`,
/// `af` of `struct jmPS`): before the start the first position moves on at
/// `v0`; after the end the motion is `pf` with velocity `vf` and
/// acceleration `af`.
///
/// ```
/// use jm_core::table::{Ends, Grid};
/// let ends = Ends { v0: 1.0, pf: 2.0, vf: 0.5, af: 0.0 };
/// let t = jm_core::TableRef::new(Grid { t_first: 0.0, dt: 1.0 }, ends, &[0.0], &[1.0], &[0.0]).unwrap();
/// assert_eq!(t.eval(-2.0).p, -2.0); // 0 + v0*(t - t_first)
/// assert_eq!(t.eval(3.0).p, 3.0);   // pf + vf*(t - 1)
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Ends {
    /// Velocity before the start.
    pub v0: f64,
    /// Position at the end.
    pub pf: f64,
    /// Velocity at the end.
    pub vf: f64,
    /// Acceleration after the end.
    pub af: f64,
}

impl From<&crate::header::AxisHeader> for Ends {
    /// An axis header's extrapolation values.
    ///
    /// ```
    /// # use jm_core::table::{Ends, Grid};
    /// # use jm_core::{Generator, Move, Profile};
    /// let t = Generator::new(Profile::TylerA, 0.1).axis(Move::new(0.0, 1.0, 0.67, 0.2)).fastest()?;
    /// let e = Ends::from(&t.axes()[0].header);
    /// assert_eq!((e.pf, e.vf), (1.0, 0.0));
    /// # Ok::<(), jm_core::Error>(())
    /// ```
    fn from(h: &crate::header::AxisHeader) -> Ends {
        Ends {
            v0: h.v0,
            pf: h.pf,
            vf: h.vf,
            af: h.af,
        }
    }
}

/// A borrowed view of one axis's table and the values its extrapolation needs.
///
/// The Rust [`Trajectory`](crate::Trajectory) and the C `struct jmPS` both
/// evaluate through this one type.
///
/// ```
/// use jm_core::{TableRef, Pva};
/// use jm_core::table::{Ends, Grid};
/// let (p, v, a) = ([0.0, 1.0], [1.0, 1.0], [0.0, 0.0]);
/// let t = TableRef::new(Grid { t_first: 0.0, dt: 1.0 }, Ends { v0: 1.0, pf: 2.0, vf: 1.0, af: 0.0 }, &p, &v, &a).unwrap();
/// assert_eq!(t.eval(1.5), Pva { p: 1.5, v: 1.0, a: 0.0 });
/// assert_eq!(t.eval(-1.0).p, -1.0); // before the start: p0 + v0*(t - t_first)
/// assert_eq!(t.eval(3.0).p, 3.0);   // after the end: pf + vf*tau
/// ```
#[derive(Debug, Clone, Copy)]
pub struct TableRef<'a> {
    t_first: f64,
    dt: f64,
    v0: f64,
    pf: f64,
    vf: f64,
    af: f64,
    p: &'a [f64],
    v: &'a [f64],
    a: &'a [f64],
}

impl<'a> TableRef<'a> {
    /// A view over columns of equal, non-zero length, on `grid`,
    /// extrapolating with `ends`; `None` if the columns are empty or of
    /// different lengths.
    ///
    /// ```
    /// use jm_core::table::{Ends, Grid};
    /// let grid = Grid { t_first: 0.0, dt: 1.0 };
    /// assert!(jm_core::TableRef::new(grid, Ends::default(), &[], &[], &[]).is_none());
    /// assert!(jm_core::TableRef::new(grid, Ends::default(), &[0.0], &[0.0, 1.0], &[0.0]).is_none());
    /// assert!(jm_core::TableRef::new(grid, Ends::default(), &[0.0], &[0.0], &[0.0]).is_some());
    /// ```
    #[must_use]
    pub fn new(grid: Grid, ends: Ends, p: &'a [f64], v: &'a [f64], a: &'a [f64]) -> Option<Self> {
        (!p.is_empty() && p.len() == v.len() && p.len() == a.len()).then_some(TableRef {
            t_first: grid.t_first,
            dt: grid.dt,
            v0: ends.v0,
            pf: ends.pf,
            vf: ends.vf,
            af: ends.af,
            p,
            v,
            a,
        })
    }

    /// Number of segments (`n_T`).
    ///
    /// ```
    /// use jm_core::table::{Ends, Grid};
    /// let t = jm_core::TableRef::new(Grid { t_first: 0.0, dt: 1.0 }, Ends { v0: 0.0, pf: 0.0, vf: 0.0, af: 0.0 }, &[0.0], &[0.0], &[0.0]).unwrap();
    /// assert_eq!(t.len(), 1);
    /// ```
    #[must_use]
    #[allow(clippy::len_without_is_empty)] // never empty by construction
    pub fn len(&self) -> usize {
        self.p.len()
    }

    /// Entry `j` of the table, if there is one.
    ///
    /// ```
    /// use jm_core::table::{Ends, Grid};
    /// let t = jm_core::TableRef::new(Grid { t_first: 0.0, dt: 1.0 }, Ends { v0: 0.0, pf: 0.0, vf: 0.0, af: 0.0 }, &[5.0], &[6.0], &[7.0]).unwrap();
    /// assert_eq!(t.entry(0).unwrap().a, 7.0);
    /// assert!(t.entry(1).is_none());
    /// ```
    #[must_use]
    pub fn entry(&self, j: usize) -> Option<Pva> {
        Some(Pva {
            p: *self.p.get(j)?,
            v: *self.v.get(j)?,
            a: *self.a.get(j)?,
        })
    }

    /// `p(t + tau) - p(t)` along the table for `tau >= 0`, summed segment
    /// by segment from each parabola's own rise (and the extrapolations'),
    /// never by differencing absolute positions. It follows each segment's
    /// parabola to its end, so a rounding-level step between one segment's
    /// end and the next segment's `P` (or `pf`) is not counted.
    ///
    /// ```
    /// use jm_core::table::{Ends, Grid};
    /// let (p, v, a) = ([1e10, 1e10 + 1.0], [1.0, 1.0], [0.0, 0.0]);
    /// let t = jm_core::TableRef::new(Grid { t_first: 0.0, dt: 1.0 }, Ends { v0: 1.0, pf: 1e10 + 2.0, vf: 1.0, af: 0.0 }, &p, &v, &a).unwrap();
    /// assert_eq!(t.rise(0.5, 2.0), 2.0); // across a segment and past the end
    /// ```
    #[must_use]
    pub fn rise(&self, t: f64, tau: f64) -> f64 {
        // `x - 0.` is `x`: the rise itself, bit for bit.
        self.rise_in_frame(t, tau, 0.)
    }

    /// [`TableRef::rise`] seen from a frame moving at `u`: `p(t + tau) -
    /// p(t) - u*tau`, each piece's velocity less `u` before it is
    /// multiplied by the piece's length (see the table samplers'
    /// `rise_in_frame`).
    pub(crate) fn rise_in_frame(&self, t: f64, tau: f64, u: f64) -> f64 {
        let end = t + tau;
        let n = self.p.len() as i64;
        let jf = ((t - self.t_first) / self.dt).floor();
        let mut j = if jf < 0. {
            -1
        } else if jf >= n as f64 {
            n
        } else {
            jf as i64
        };
        let mut a = t;
        let mut sum = 0.;
        loop {
            let seg_end = if j < 0 {
                self.t_first
            } else if j >= n {
                f64::INFINITY
            } else {
                self.t_first + (j + 1) as f64 * self.dt
            };
            let b = end.min(seg_end).max(a);
            let l = b - a;
            sum += if j < 0 {
                (self.v0 - u) * l
            } else if j >= n {
                let t_end = self.t_first + n as f64 * self.dt;
                l * ((self.vf - u) + self.af * (0.5 * (a + b) - t_end))
            } else {
                let k = j as usize;
                let x0 = self.t_first + j as f64 * self.dt;
                l * ((self.v[k] - u) + self.a[k] * (0.5 * (a + b) - x0))
            };
            a = b;
            if a >= end || j >= n {
                return sum;
            }
            j += 1;
        }
    }

    /// Evaluates at time `t`: the segment's parabola inside the
    /// table, a straight line at `v0` before it, and the `pf, vf, af` parabola
    /// after it. A non-finite `t` gives non-finite values; the public
    /// [`Trajectory::eval`](crate::Trajectory::eval) refuses it first.
    ///
    /// ```
    /// use jm_core::table::{Ends, Grid};
    /// let (p, v, a) = ([0.0], [2.0], [4.0]);
    /// let tab = jm_core::TableRef::new(Grid { t_first: 1.0, dt: 0.5 }, Ends { v0: 2.0, pf: 0.5, vf: 0.0, af: 0.0 }, &p, &v, &a).unwrap();
    /// assert_eq!(tab.eval(1.25), jm_core::Pva { p: 0.625, v: 3.0, a: 4.0 }); // 2*0.25 + 4*0.25²/2
    /// ```
    #[inline]
    #[must_use]
    pub fn eval(&self, t: f64) -> Pva {
        self.at(self.locate(t))
    }

    /// [`TableRef::eval`] with `jmEvalTrajectory`'s checks: a `t` that is
    /// not finite is [`ErrorKind::BadEvalTime`] ([`eval_time`]), and values
    /// no double holds (extrapolated too far) [`ErrorKind::EvalOverflow`]
    /// ([`Pva::representable`]).
    ///
    /// ```
    /// use jm_core::table::{Ends, Grid};
    /// use jm_core::ErrorKind;
    /// let (p, v, a) = ([0.0], [0.0], [0.0]);
    /// let ends = Ends { v0: 0.0, pf: 0.0, vf: 0.0, af: 1.0 };
    /// let tab = jm_core::TableRef::new(Grid { t_first: 0.0, dt: 1.0 }, ends, &p, &v, &a).unwrap();
    /// assert_eq!(tab.try_eval(3.0)?.p, 2.0); // af (t - 1)²/2 after the end
    /// assert_eq!(tab.try_eval(f64::INFINITY).unwrap_err().kind(), ErrorKind::BadEvalTime);
    /// assert_eq!(tab.try_eval(1e300).unwrap_err().kind(), ErrorKind::EvalOverflow);
    /// # Ok::<(), jm_core::Error>(())
    /// ```
    #[inline]
    pub fn try_eval(&self, t: f64) -> Result<Pva, Error> {
        self.eval(eval_time(t)?).representable(t)
    }

    /// Where `t` falls: it depends only on `t_first`, `dt` and `n_T`, which
    /// every axis of a trajectory shares, so a multi-axis evaluation locates
    /// once.
    #[inline]
    #[doc(hidden)]
    pub fn locate(&self, t: f64) -> Place {
        let rel = t - self.t_first;
        // Segment index: `floor` by truncation once negatives are out (no
        // call to libm's `floor`); NaN falls through to segment 0. Counts
        // convert through i64 (a slice's length is at most isize::MAX): one
        // instruction, where usize to f64 takes several.
        let jf = rel / self.dt;
        let n = self.p.len() as i64 as f64;
        // The end `t_first + n_T dt`, as the trajectory's end is computed:
        // from there on the end state holds, even where `rel/dt` rounds to
        // just below `n_T` (about one `n_T` in 16 at dt 0.01), which would
        // read the last segment's acceleration at the end.
        let end = self.t_first + n * self.dt;
        if jf < 0. {
            Place::Before(rel)
        } else if jf >= n || t >= end {
            Place::After(t - end)
        } else {
            // 0 <= jf < n_T.
            let j = jf as i64;
            Place::Segment(j as usize, t - (self.t_first + j as f64 * self.dt))
        }
    }

    /// The value at a [`Place`] from [`Self::locate`] (of this table or of
    /// one with the same `t_first`, `dt` and `n_T`).
    #[inline]
    #[doc(hidden)]
    pub fn at(&self, place: Place) -> Pva {
        match place {
            Place::Before(rel) => Pva {
                p: self.p[0] + self.v0 * rel,
                v: self.v0,
                a: 0.,
            },
            Place::After(tau) => after((self.pf, self.vf, self.af), tau),
            Place::Segment(j, tau) => {
                let (p, v, a) = match (self.p.get(j), self.v.get(j), self.a.get(j)) {
                    (Some(&p), Some(&v), Some(&a)) => (p, v, a),
                    // A segment past this table's end (a place from a
                    // longer table): its after-end extrapolation.
                    _ => {
                        let past = (j - self.p.len()) as f64 * self.dt;
                        return after_cold((self.pf, self.vf, self.af), tau + past);
                    }
                };
                Pva {
                    p: p + v * tau + a * tau * tau / 2.,
                    v: v + a * tau,
                    a,
                }
            }
        }
    }
}

/// The extrapolation `tau` after a table's end `(pf, vf, af)`.
#[inline(always)]
pub(crate) fn after((pf, vf, af): (f64, f64, f64), tau: f64) -> Pva {
    Pva {
        p: pf + vf * tau + af * tau * tau / 2.,
        v: vf + af * tau,
        a: af,
    }
}

/// [`after`] for the rare segment past a table's end. Cold and given its
/// values, not `&TableRef`: a call taking the reference made every caller
/// store the whole table reference on every evaluation.
#[cold]
fn after_cold(end: (f64, f64, f64), tau: f64) -> Pva {
    after(end, tau)
}

/// Where a time falls in a table: before its start (time since `t_first`),
/// in segment `j` (time since its start), or after its end (time since it).
#[derive(Debug, Clone, Copy, PartialEq)]
#[doc(hidden)]
pub enum Place {
    /// Before the table's start, by this much.
    Before(f64),
    /// In segment `j`, this far into it.
    Segment(usize, f64),
    /// After the table's end, by this much.
    After(f64),
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    /// A place located in a longer table (the C eval locates once for every
    /// axis) gives, in a shorter one, that table's own after-end value.
    #[test]
    fn a_segment_past_the_end_is_the_extrapolation() {
        let grid = Grid {
            t_first: 0.5,
            dt: 0.25,
        };
        let ends = Ends {
            v0: 0.1,
            pf: 2.0,
            vf: 0.3,
            af: -0.2,
        };
        let z = [0.0; 8];
        let short = TableRef::new(grid, ends, &z[..2], &z[..2], &z[..2]).unwrap();
        let long = TableRef::new(grid, ends, &z, &z, &z).unwrap();
        for t in [1.0, 1.3, 2.4] {
            let place = long.locate(t);
            assert!(matches!(place, Place::Segment(j, _) if j >= 2), "{t}");
            let (got, want) = (short.at(place), short.eval(t));
            // The time past the end is summed in two steps there, in one
            // here: the same to a few ulps.
            for (g, w) in [(got.p, want.p), (got.v, want.v), (got.a, want.a)] {
                assert_relative_eq!(g, w, max_relative = 1e-15);
            }
        }
    }

    /// A sampler from a closure, its rises by plain differences.
    struct F<G: Fn(f64) -> f64>(G);
    impl<G: Fn(f64) -> f64> Sampler for F<G> {
        fn position(&self, t: f64) -> f64 {
            (self.0)(t)
        }
        fn rise(&self, t: f64, tau: f64) -> f64 {
            (self.0)(t + tau) - (self.0)(t)
        }
        fn rise_in_frame(&self, t: f64, tau: f64, v: f64) -> f64 {
            self.rise(t, tau) - v * tau
        }
        fn speed_per_accel(&self) -> f64 {
            1.
        }
    }

    #[test]
    fn fit_reproduces_a_parabola_exactly() {
        let f = |t: f64| 1. + 2. * t - 0.75 * t * t;
        let c = fit(10, 0.5, 0.1, &F(f)).unwrap();
        for j in 0..10 {
            let t0 = 0.5 + j as f64 * 0.1;
            assert_relative_eq!(c.p[j], f(t0), epsilon = 1e-12);
            assert_relative_eq!(c.v[j], 2. - 1.5 * t0, epsilon = 1e-10);
            assert_relative_eq!(c.a[j], -1.5, epsilon = 1e-8);
        }
    }

    #[test]
    fn each_segment_passes_through_its_three_samples() {
        let f = |t: f64| (3. * t).sin();
        let dt = 0.2;
        let c = fit(7, 0., dt, &F(f)).unwrap();
        let t = TableRef::new(
            Grid { t_first: 0., dt },
            Ends {
                v0: 3.,
                pf: f(1.4),
                vf: 3. * (4.2f64).cos(),
                af: 0.,
            },
            &c.p,
            &c.v,
            &c.a,
        )
        .unwrap();
        for j in 0..7 {
            let t0 = j as f64 * dt;
            let seg = t.entry(j).unwrap();
            for tau in [0., dt / 2., dt] {
                let p = seg.p + seg.v * tau + seg.a * tau * tau / 2.;
                assert_relative_eq!(p, f(t0 + tau), epsilon = 1e-12);
            }
        }
    }
}
