//! Tabulating a [`Solution`] fast: inside regions 1 and 3 the phase of the
//! shape's trig terms is advanced by a rotation recurrence instead of
//! calling `sin` and `cos` for every sample (memo Step 9).
//!
//! Along a table the samples of a region's base angle `θ` are equally
//! spaced: a quarter step `dt/4` apart (row starts, the half steps' centres
//! and the whole steps' centres). So `(cos θ, sin θ)` is carried from one
//! sample to the next by multiplying with a fixed rotation, and the
//! harmonics `2θ`, `3θ` of SvH3 and SvH4 follow by Chebyshev's recurrences
//! ([`Unit`]). Rounding accumulates by a few ulps a rotation, so the phase is
//! set afresh from `sin`/`cos` every [`RESYNC`] rows: each value stays within
//! about `3 * RESYNC * 2^-52` of the direct one.
//!
//! The coast needs no trig and is tabulated by its own formulas. Rows that
//! straddle a region boundary, and rows before the start or after the end,
//! take the direct path ([`Solution::position`], [`Solution::rise`]).
//!
//! Layer 3 (the output): a [`Solution`] as a table [`Sampler`]; uses the
//! solver's [`crate::solve`] and [`crate::table`].

use crate::profile::{Const, Unit};
use crate::solve::Solution;
use crate::state::AxisPlan;
use crate::table::{entry, fit_rows, Sampler};

impl Sampler for Solution {
    fn position(&self, t: f64) -> f64 {
        Solution::position(self, t)
    }
    fn rise(&self, t: f64, tau: f64) -> f64 {
        Solution::rise(self, t, tau)
    }
    fn fill(&self, t_first: f64, dt: f64, p: &mut [f64], v: &mut [f64], a: &mut [f64]) {
        fill(self, t_first, dt, p, v, a);
    }
}

/// A plan from a state: its lead-in's rows sampled directly, the memo's
/// plan's rows by its own fast fill, on its own clock (the lead-in is a
/// whole number of steps, so no row straddles the two).
impl Sampler for AxisPlan {
    fn position(&self, t: f64) -> f64 {
        AxisPlan::position(self, t)
    }
    fn rise(&self, t: f64, tau: f64) -> f64 {
        AxisPlan::rise(self, t, tau)
    }
    fn fill(&self, t_first: f64, dt: f64, p: &mut [f64], v: &mut [f64], a: &mut [f64]) {
        let Some(lead) = &self.lead else {
            return fill(&self.main, t_first, dt, p, v, a);
        };
        // t_first is 0 for every table the crate builds; another start
        // samples every row directly.
        let n = lead.steps() as usize;
        if t_first != 0. || n >= p.len() {
            return fit_rows(self, t_first, dt, 0..p.len(), p, v, a);
        }
        fit_rows(self, 0., dt, 0..n, p, v, a);
        fill(&self.main, 0., dt, &mut p[n..], &mut v[n..], &mut a[n..]);
    }
}

/// Rows between two direct settings of the phase.
pub(crate) const RESYNC: usize = 32;

/// `z * r` for unit complex numbers.
#[inline(always)]
fn rotate(z: Unit, r: Unit) -> Unit {
    Unit {
        c: z.c * r.c - z.s * r.s,
        s: z.s * r.c + z.c * r.s,
    }
}

/// `z * e^{i d}` to first order, for `|d|` of a few ulps.
#[inline(always)]
fn nudge(z: Unit, d: f64) -> Unit {
    Unit {
        c: z.c - z.s * d,
        s: z.s + z.c * d,
    }
}

/// `(cos x, sin x)`.
#[inline(always)]
fn unit(x: f64) -> Unit {
    let (s, c) = x.sin_cos();
    Unit { c, s }
}

/// Which region a row lies wholly inside.
#[derive(Clone, Copy, PartialEq)]
enum Region {
    One,
    Coast,
    Three,
}

/// Fits `p`, `v`, `a` for steps of `dt` from `t_first` (see
/// [`crate::table::fit_into`]): the same samples and formulas as the direct
/// path, with the trig terms from the rotation recurrence.
pub(crate) fn fill(
    s: &Solution,
    t_first: f64,
    dt: f64,
    p: &mut [f64],
    v: &mut [f64],
    a: &mut [f64],
) {
    // One copy per profile, so that the profile's shape functions in the
    // inner loop are resolved at compile time.
    crate::profile::per_profile!(s.profile, fill_for(s, (t_first, dt), [p, v, a]));
}

/// [`fill`] for a solution of profile `P`: the grid `(t_first, dt)` into
/// the columns `[p, v, a]`.
#[inline(never)]
fn fill_for<const P: i32>(s: &Solution, (t_first, dt): (f64, f64), [p, v, a]: [&mut [f64]; 3]) {
    let prof = Const::<P>::PROFILE;
    let half = dt / 2.;
    let n = p.len().min(v.len()).min(a.len());
    let row_t = |j: usize| t_first + (2 * j) as f64 * half;
    let bounds = |r: Region| match r {
        Region::One => (0., s.t1),
        Region::Coast => (s.t1, s.t1 + s.t2),
        Region::Three => (s.t1 + s.t2, s.t_total),
    };
    let inside = |r: Region, t: f64| {
        let (lo, hi) = bounds(r);
        t >= lo && t + dt <= hi
    };
    let region = |t: f64| {
        [Region::One, Region::Coast, Region::Three]
            .into_iter()
            .find(|&r| inside(r, t))
    };
    let mut consts = None;
    let mut j = 0;
    while j < n {
        let t = row_t(j);
        let Some(r) = region(t) else {
            fit_rows(s, t_first, dt, j..j + 1, p, v, a);
            j += 1;
            continue;
        };
        if r == Region::Coast {
            while j < n {
                let t = row_t(j);
                if !inside(r, t) {
                    break;
                }
                let d_h = s.rise_2(half, t + 0.5 * half);
                let d_e = s.rise_2(dt, t + half);
                (p[j], v[j], a[j]) = entry(s.position_2(t), d_h, d_e, dt);
                j += 1;
            }
            continue;
        }
        // The region's local time x runs forward in region 1 (x = t) and
        // backward in region 3 (x = T - t); tr is its length.
        let (tr, sign) = if r == Region::One {
            (s.t1, 1.)
        } else {
            (s.t3, -1.)
        };
        let x_of = |t: f64| if r == Region::One { t } else { s.t_total - t };
        // The region's rotations and rise factors: computed once a region,
        // not again at each resync (they are its constants).
        let ((r1, r2, r4), (k_h, k_e)) = match consts {
            Some((region, c)) if region == r => c,
            _ => {
                let quarter = sign * prof.angle(0.25 * dt, tr);
                let c = (
                    (unit(quarter), unit(2. * quarter), unit(4. * quarter)),
                    (prof.rise_factors(half, tr), prof.rise_factors(dt, tr)),
                );
                consts = Some((r, c));
                c
            }
        };
        let x_r = x_of(t);
        let mut z = unit(prof.angle(x_r, tr));
        // After k rows the phase is exact for x_r + sign*k*dt, while the
        // row's own x is a rounded float: nudging the phase to that float
        // keeps the trig terms and the polynomial ones at one point. The
        // step centres are then x + sign*dt/4 and x + sign*dt/2, exactly:
        // the shape rise takes them as (x, offset) pairs.
        let (sd, w) = (sign * dt, prof.angle(1., tr));
        let (off_h, off_e) = (0.25 * sd, 0.5 * sd);
        let (mut k, end) = (0., (j + RESYNC).min(n));
        while j < end {
            let t = row_t(j);
            if !inside(r, t) {
                break;
            }
            let x = x_of(t);
            let z0 = nudge(z, ((x - x_r) - k * sd) * w);
            let (z_h, z_e) = (rotate(z0, r1), rotate(z0, r2));
            let f = prof.shape_at(x, tr, z0);
            let (fr_h, fr_e) = (
                prof.shape_rise_at(half, (x, off_h), tr, z_h, k_h),
                prof.shape_rise_at(dt, (x, off_e), tr, z_e, k_e),
            );
            let (pj, d_h, d_e) = if r == Region::One {
                (
                    s.position_1(t, f),
                    s.rise_1(half, t + 0.5 * half, fr_h),
                    s.rise_1(dt, t + half, fr_e),
                )
            } else {
                (
                    s.position_3(t, f),
                    s.rise_3(half, t + 0.5 * half, fr_h),
                    s.rise_3(dt, t + half, fr_e),
                )
            };
            (p[j], v[j], a[j]) = entry(pj, d_h, d_e, dt);
            z = rotate(z, r4);
            k += 1.;
            j += 1;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Move, Profile};

    /// The recurrence gives the direct path's table to within its rounding
    /// bound, for every profile, far from 0 and at fine and coarse dt: P to
    /// a few ulps, V to 2e-15 v_max, and A to 1e-14 a_max / dt (a phase
    /// error `δ` moves A by about `a_max·δ/(ω dt)`, and `δ` stays under
    /// `3·RESYNC` rotations' rounding).
    #[test]
    fn recurrence_matches_direct_trig() {
        let mut worst = [0f64; 3];
        for prof in Profile::ALL {
            for &(p0, dt) in &[(0., 0.1), (-3., 0.02), (1e8, 0.001), (1e10, 1e-4)] {
                let m = Move::new(p0, p0 + 2.5, 0.67, 0.2).velocities(0.05, -0.02);
                let tf = 0.;
                let t = crate::Generator::new(prof, dt)
                    .axis(m.clone())
                    .fastest_time()
                    .unwrap();
                let sol = Solution::solve(prof, &m, tf, t).unwrap();
                let n = (t / dt).round() as usize;
                let (mut pd, mut vd, mut ad) = (vec![0.; n], vec![0.; n], vec![0.; n]);
                fit_rows(&sol, 0., dt, 0..n, &mut pd, &mut vd, &mut ad);
                let (mut p, mut v, mut a) = (vec![0.; n], vec![0.; n], vec![0.; n]);
                fill(&sol, 0., dt, &mut p, &mut v, &mut a);
                for j in 0..n {
                    // P: the shape term is at most a_max*t²; its trig part
                    // carries ~100 ulps of the phase.
                    let ep = (p[j] - pd[j]).abs() / (1. + pd[j].abs());
                    let ev = (v[j] - vd[j]).abs() / m.v_max;
                    let ea = (a[j] - ad[j]).abs() * dt / m.a_max;
                    worst = [worst[0].max(ep), worst[1].max(ev), worst[2].max(ea)];
                }
            }
        }
        assert!(
            worst[0] <= 1e-15 && worst[1] <= 2e-15 && worst[2] <= 1e-14,
            "{worst:?}"
        );
    }

    /// A known answer: row 2000 of a TylerB move at p0 = 1e8, dt = 0.001.
    /// The parabola through p(2), p(2.0005), p(2.001), evaluated in 50-digit
    /// arithmetic (mpmath) from the solution's a1 = 0.1, t1 = 4.4999999999999405
    /// and v0 = 0.05, has A = 0.19399311286975879. Differencing positions
    /// would lose every digit at 1e8; the rises keep 12.
    #[test]
    fn fit_far_from_zero_matches_extended_precision() {
        let m = Move::new(1e8, 1e8 + 2.5, 0.67, 0.2).velocities(0.05, -0.02);
        let t = crate::Generator::new(Profile::TylerB, 0.001)
            .axis(m.clone())
            .fastest_time()
            .unwrap();
        let sol = Solution::solve(Profile::TylerB, &m, 0., t).unwrap();
        assert_eq!((sol.a1, sol.t1), (0.1, 4.4999999999999405));
        let n = 2001;
        let (mut p, mut v, mut a) = (vec![0.; n], vec![0.; n], vec![0.; n]);
        fill(&sol, 0., 0.001, &mut p, &mut v, &mut a);
        approx::assert_abs_diff_eq!(a[2000], 0.193_993_112_869_758_8, epsilon = 1e-12);
    }
}
