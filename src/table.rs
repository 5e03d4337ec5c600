//! The piecewise-parabolic (PVA) table: fitting it from a position sampler
//! (memo Step 9) and evaluating it at any time with extrapolation (SPEC §4).
//!
//! Segment `j` is `P[j] + V[j]*tau + A[j]*tau²/2` on
//! `[t_first + j*dt, t_first + (j+1)*dt]`; each parabola passes through the
//! sampled position at the start, the half step and the end of its interval.

use crate::{Error, Family};

/// Position, velocity and acceleration at one time.
///
/// ```
/// let s = jm::Pva { p: 1.0, v: 0.0, a: 0.0 };
/// assert_eq!(s.p, 1.0);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Pva {
    /// Position.
    pub p: f64,
    /// Velocity.
    pub v: f64,
    /// Acceleration.
    pub a: f64,
}

/// The three columns of one axis's table, `n_T` entries each.
#[derive(Debug, Clone, PartialEq, Default)]
pub(crate) struct Columns {
    pub p: Vec<f64>,
    pub v: Vec<f64>,
    pub a: Vec<f64>,
}

fn column(n: usize, err: Error) -> Result<Vec<f64>, Error> {
    let mut c = Vec::new();
    c.try_reserve_exact(n).map_err(|_| err)?;
    Ok(c)
}

/// Fits the PVA table for `n_t` steps of `dt` from `t_first`, sampling the
/// position at every half step (memo Step 9): `2*n_t + 1` calls of `p`.
///
/// Allocation failure gives the family's P/V/A allocation code.
pub(crate) fn fit(
    n_t: usize,
    t_first: f64,
    dt: f64,
    family: Family,
    mut p: impl FnMut(f64) -> f64,
) -> Result<Columns, Error> {
    let mut cols = Columns {
        p: column(n_t, family.p_aloc())?,
        v: column(n_t, family.v_aloc())?,
        a: column(n_t, family.a_aloc())?,
    };
    let half = dt / 2.;
    let mut p_start = p(t_first);
    for j in 0..n_t {
        let i = 2 * j;
        let p_half = p(t_first + (i + 1) as f64 * half);
        let p_end = p(t_first + (i + 2) as f64 * half);
        cols.p.push(p_start);
        cols.v.push((-3. * p_start + 4. * p_half - p_end) / dt);
        cols.a
            .push((4. * p_start - 8. * p_half + 4. * p_end) / (dt * dt));
        p_start = p_end;
    }
    Ok(cols)
}

/// A borrowed view of one axis's table and the values its extrapolation needs.
///
/// The Rust [`Trajectory`](crate::Trajectory) and the C `struct jmPS` both
/// evaluate through this one type.
///
/// ```
/// use jm::{TableRef, Pva};
/// let (p, v, a) = ([0.0, 1.0], [1.0, 1.0], [0.0, 0.0]);
/// let t = TableRef::new(0.0, 1.0, 1.0, 2.0, 1.0, 0.0, &p, &v, &a).unwrap();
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
    /// A view over columns of equal, non-zero length; `None` otherwise.
    ///
    /// ```
    /// assert!(jm::TableRef::new(0.0, 1.0, 0.0, 0.0, 0.0, 0.0, &[], &[], &[]).is_none());
    /// ```
    #[allow(clippy::too_many_arguments)]
    #[must_use]
    pub fn new(
        t_first: f64,
        dt: f64,
        v0: f64,
        pf: f64,
        vf: f64,
        af: f64,
        p: &'a [f64],
        v: &'a [f64],
        a: &'a [f64],
    ) -> Option<Self> {
        (!p.is_empty() && p.len() == v.len() && p.len() == a.len()).then_some(TableRef {
            t_first,
            dt,
            v0,
            pf,
            vf,
            af,
            p,
            v,
            a,
        })
    }

    /// Number of segments (`n_T`).
    ///
    /// ```
    /// let t = jm::TableRef::new(0.0, 1.0, 0.0, 0.0, 0.0, 0.0, &[0.0], &[0.0], &[0.0]).unwrap();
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
    /// let t = jm::TableRef::new(0.0, 1.0, 0.0, 0.0, 0.0, 0.0, &[5.0], &[6.0], &[7.0]).unwrap();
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

    /// Evaluates at time `t` (SPEC §4): the segment's parabola inside the
    /// table, a straight line at `v0` before it, and the `pf, vf, af` parabola
    /// after it. A non-finite `t` gives non-finite values; the public
    /// [`Trajectory::eval`](crate::Trajectory::eval) refuses it first.
    ///
    /// ```
    /// let (p, v, a) = ([0.0], [2.0], [4.0]);
    /// let tab = jm::TableRef::new(1.0, 0.5, 2.0, 0.5, 0.0, 0.0, &p, &v, &a).unwrap();
    /// assert_eq!(tab.eval(1.25), jm::Pva { p: 0.625, v: 3.0, a: 4.0 }); // 2*0.25 + 4*0.25²/2
    /// ```
    #[inline]
    #[must_use]
    pub fn eval(&self, t: f64) -> Pva {
        let rel = t - self.t_first;
        let jf = (rel / self.dt).floor();
        if jf < 0. {
            Pva {
                p: self.p[0] + self.v0 * rel,
                v: self.v0,
                a: 0.,
            }
        } else if jf >= self.p.len() as f64 {
            let tau = t - (self.t_first + self.p.len() as f64 * self.dt);
            Pva {
                p: self.pf + self.vf * tau + self.af * tau * tau / 2.,
                v: self.vf + self.af * tau,
                a: self.af,
            }
        } else {
            let j = jf as usize;
            let tau = t - (self.t_first + j as f64 * self.dt);
            let (p, v, a) = (self.p[j], self.v[j], self.a[j]);
            Pva {
                p: p + v * tau + a * tau * tau / 2.,
                v: v + a * tau,
                a,
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn fit_reproduces_a_parabola_exactly() {
        let f = |t: f64| 1. + 2. * t - 0.75 * t * t;
        let c = fit(10, 0.5, 0.1, Family::Calc, f).unwrap();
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
        let c = fit(7, 0., dt, Family::Calc, f).unwrap();
        let t = TableRef::new(
            0.,
            dt,
            3.,
            f(1.4),
            3. * (4.2f64).cos(),
            0.,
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
