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
use crate::table::{entry, fit_rows, plain_bends_suffice, Sampler};

impl Sampler for Solution {
    fn position(&self, t: f64) -> f64 {
        Solution::position(self, t)
    }
    fn rise(&self, t: f64, tau: f64) -> f64 {
        Solution::rise(self, t, tau)
    }
    fn rise_in_frame(&self, t: f64, tau: f64, v: f64) -> f64 {
        self.seen_from(v).rise(t, tau)
    }
    /// The largest of the velocities the rises multiply (start, coast,
    /// region 3's, end, and TylerC's frame's `af T`) over the peak
    /// acceleration (each region's mean times the profile's peak factor,
    /// plus the frame's).
    fn speed_per_accel(&self) -> f64 {
        let speed = self
            .v0
            .abs()
            .max(self.v2.abs())
            .max((self.v0 + self.dv).abs())
            .max(self.vfp.abs())
            + (self.af * self.t_total).abs();
        let accel = self.a1.abs().max(self.a3.abs()) * self.profile.peak_factor() + self.af.abs();
        speed / accel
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
    fn rise_in_frame(&self, t: f64, tau: f64, v: f64) -> f64 {
        match &self.lead {
            None => self.main.rise_in_frame(t, tau, v),
            Some(l) if t >= l.len() => self.main.rise_in_frame(t - l.len(), tau, v),
            // The lead-in's segments give their rises from local positions:
            // the frame's line comes off the sum, so the lead-in's rows keep
            // the rounding of their rises.
            Some(_) => AxisPlan::rise(self, t, tau) - v * tau,
        }
    }
    /// The memo's plan's (the lead-in's rows take the plain bends or the
    /// line off their rises alike).
    fn speed_per_accel(&self) -> f64 {
        self.main.speed_per_accel()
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

impl Solution {
    /// This motion seen from a frame moving at `v`, for its second
    /// differences: `p(t) - v t`, the same profile with `v` taken off every
    /// velocity (start, coast, end; TylerC's region 3 runs from the start's
    /// plus `dv`, and follows) and `v T` off the end positions. Its rises
    /// are this motion's less `v*tau`, each region's velocity reduced
    /// before it multiplies the region's length, so its second differences
    /// are this motion's without the rounding of a large `v*tau`.
    ///
    /// The coast's velocity is region 1's end, `v0 + a1 t1`: the solved
    /// `v2` equals it in exact arithmetic but is rounded to an ulp of
    /// itself, a jump in velocity at `t1` that a fast coast beside a tiny
    /// acceleration makes a visible part of a straddling step's second
    /// difference. (`t1` is the solver's region-1 velocity change over
    /// `a1`, as `t3` is region 3's, so the coast then meets region 3 as
    /// those two changes and `dv` agree, to their rounding in a
    /// well-conditioned solve, not to an ulp of the speed.) The normalised
    /// `x` and `y` are the solver's, left as they are.
    pub(crate) fn seen_from(&self, v: f64) -> Solution {
        let shift = v * self.t_total;
        let v0 = self.v0 - v;
        Solution {
            v0,
            v2: v0 + self.a1 * self.t1,
            vfp: self.vfp - v,
            pfp: self.pfp - shift,
            dp: self.dp - shift,
            ..*self
        }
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
    // Where the rises' own second differences are precise (every ordinary
    // table) they are the bends, as in the memo; else the bends are taken
    // in the frame of each region's own velocity.
    let plain = plain_bends_suffice(Sampler::speed_per_accel(s), dt);
    let mut consts = None;
    let mut j = 0;
    while j < n {
        let t = row_t(j);
        let Some(r) = region(t) else {
            fit_rows(s, t_first, dt, j..j + 1, p, v, a);
            j += 1;
            continue;
        };
        // The moving frame is the region's own velocity's (region 3's is the
        // end's), in which that velocity is exactly 0: the rises of that
        // frame are only the shape's and the accelerated frame's. (TylerC's
        // region 3 runs back from `v0 + dv`, which is the end's velocity
        // less the frame's `af T`: a velocity change of the motion, not its
        // speed.)
        let frame = s.seen_from(match r {
            Region::One => s.v0,
            Region::Coast => s.v2,
            Region::Three => s.vfp,
        });
        if r == Region::Coast {
            while j < n {
                let t = row_t(j);
                if !inside(r, t) {
                    break;
                }
                let (mid_h, mid_e) = (t + 0.5 * half, t + half);
                let d_h = s.rise_2(half, mid_h);
                let d_e = s.rise_2(dt, mid_e);
                let bend = if plain {
                    d_e - 2. * d_h
                } else {
                    frame.rise_2(dt, mid_e) - 2. * frame.rise_2(half, mid_h)
                };
                (p[j], v[j], a[j]) = entry(s.position_2(t), d_h, d_e, bend, dt);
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
            let (mid_h, mid_e) = (t + 0.5 * half, t + half);
            let (pj, d_h, d_e, bend) = if r == Region::One {
                let (d_h, d_e) = (s.rise_1(half, mid_h, fr_h), s.rise_1(dt, mid_e, fr_e));
                let bend = if plain {
                    d_e - 2. * d_h
                } else {
                    frame.rise_1(dt, mid_e, fr_e) - 2. * frame.rise_1(half, mid_h, fr_h)
                };
                (s.position_1(t, f), d_h, d_e, bend)
            } else {
                let (d_h, d_e) = (s.rise_3(half, mid_h, fr_h), s.rise_3(dt, mid_e, fr_e));
                let bend = if plain {
                    d_e - 2. * d_h
                } else {
                    frame.rise_3(dt, mid_e, fr_e) - 2. * frame.rise_3(half, mid_h, fr_h)
                };
                (s.position_3(t, f), d_h, d_e, bend)
            };
            (p[j], v[j], a[j]) = entry(pj, d_h, d_e, bend, dt);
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

    /// The fit's `A` of the step `[t, t + dt]` from the continuous
    /// acceleration: the second difference is `∫ min(s, dt - s) a(t + s) ds`
    /// over the step, so `A` is the mean of `a` weighted by that tent
    /// (its integral is `dt²/4`). Gauss–Legendre, five points on each of
    /// eight pieces of either half, where the tent is linear.
    fn tent_mean(sol: &Solution, t: f64, dt: f64) -> f64 {
        const X: [f64; 5] = [
            -0.906_179_845_938_664,
            -0.538_469_310_105_683,
            0.,
            0.538_469_310_105_683,
            0.906_179_845_938_664,
        ];
        const W: [f64; 5] = [
            0.236_926_885_056_189,
            0.478_628_670_499_366,
            0.568_888_888_888_889,
            0.478_628_670_499_366,
            0.236_926_885_056_189,
        ];
        let (half, pieces) = (0.5 * dt, 8);
        let len = half / f64::from(pieces);
        let mut sum = 0.;
        for k in 0..2 * pieces {
            let c = (f64::from(k) + 0.5) * len;
            for (x, w) in X.iter().zip(W) {
                let s = c + 0.5 * len * x;
                sum += 0.5 * len * w * s.min(dt - s) * sol.acceleration(t + s);
            }
        }
        sum * 4. / (dt * dt)
    }

    /// A move found by fuzzing the C entry point: SvH3 chasing a target
    /// one unit ahead, both at about 1, with a_max 2.3e-12 and dt 21 s.
    /// The speed over a step (21) is 10^11 times a_max dt², so a rise
    /// rounds at 1.4e-5 a_max dt²/4, and A taken as 4 (d_e - 2 d_h)/dt²
    /// of the rises passed a_max by 1.9e-6 of it at row 23992. Taken in
    /// the moving frame, every row of both the recurrence and the direct
    /// path is the exact fit's, the tent mean of the acceleration, to
    /// 1e-9 a_max (what is left is the shape's own rounding, of the order
    /// of `eps T/dt`: at most 4.9e-11 a_max here), and the peak is below
    /// a_max: the tent mean of a smooth peak lies under it, here by 4.6e-10
    /// of it.
    #[test]
    fn a_fast_chase_with_a_tiny_a_max_fits_its_acceleration() {
        let (v, a_max, dt) = (0.999_969_482_421_875, 2.302_605_156_878_482_6e-12, 21.);
        let m = Move::new(0., v, 4., a_max).velocities(v, v);
        let tf = 1. / 4096.;
        let g = crate::Generator::new(Profile::SvH3, dt)
            .target_time(tf)
            .axis(m.clone());
        let t = g.fastest_time().unwrap();
        assert_eq!(t, 2_022_867.);
        let sol = Solution::solve(Profile::SvH3, &m, tf, t).unwrap();
        // The speed is 2e10 times a_max dt: the moving frame's case.
        assert!(!crate::table::plain_bends_suffice(
            Sampler::speed_per_accel(&sol),
            dt
        ));
        let n = (t / dt).round() as usize;
        let (mut p, mut vv, mut a) = (vec![0.; n], vec![0.; n], vec![0.; n]);
        fill(&sol, 0., dt, &mut p, &mut vv, &mut a);
        let (mut pd, mut vd, mut ad) = (vec![0.; n], vec![0.; n], vec![0.; n]);
        fit_rows(&sol, 0., dt, 0..n, &mut pd, &mut vd, &mut ad);
        let mut worst = (0f64, 0);
        for j in 0..n {
            let want = tent_mean(&sol, j as f64 * dt, dt);
            for got in [a[j], ad[j]] {
                let e = (got - want).abs() / a_max;
                if e > worst.0 {
                    worst = (e, j);
                }
            }
        }
        assert!(
            worst.0 <= 1e-9,
            "row {}: A off by {:e} a_max",
            worst.1,
            worst.0
        );
        let peak = a.iter().chain(&ad).fold(0f64, |m, x| m.max(x.abs()));
        assert!(peak <= a_max, "peak {:e} a_max", peak / a_max);
        // The table a C caller gets is this one.
        let built = g.fastest().unwrap();
        assert_eq!(built.axes()[0].accelerations(), &a[..]);
    }

    /// Where the rises' rounding is far below a_max (every ordinary table:
    /// here the speed is at most 34 times a_max dt, its rounding in A at
    /// most 2.4e-13 of a_max), A is the memo's `4 (d_e - 2 d_h)/dt²` of
    /// the rises themselves, bit for bit, on the direct path and in the
    /// recurrence's coast.
    #[test]
    fn ordinary_tables_keep_the_rises_own_second_differences() {
        let m = Move::new(0., 2.5, 0.67, 0.2).velocities(0.05, -0.02);
        let dt = 0.1;
        let sol = Solution::solve(Profile::SvH4, &m, 0., 12.).unwrap();
        assert!(crate::table::plain_bends_suffice(
            Sampler::speed_per_accel(&sol),
            dt
        ));
        let n = 120;
        let (mut p, mut v, mut a) = (vec![0.; n], vec![0.; n], vec![0.; n]);
        fit_rows(&sol, 0., dt, 0..n, &mut p, &mut v, &mut a);
        let (mut pf, mut vf, mut af) = (vec![0.; n], vec![0.; n], vec![0.; n]);
        fill(&sol, 0., dt, &mut pf, &mut vf, &mut af);
        let (t1, t2) = (sol.t1, sol.t2);
        for j in 0..n {
            let t = j as f64 * dt;
            let (d_h, d_e) = (sol.rise(t, 0.5 * dt), sol.rise(t, dt));
            assert_eq!(a[j], (d_e - 2. * d_h) * (4. / (dt * dt)), "row {j}");
            if t >= t1 && t + dt <= t1 + t2 {
                let (d_h, d_e) = (
                    sol.rise_2(0.5 * dt, t + 0.25 * dt),
                    sol.rise_2(dt, t + 0.5 * dt),
                );
                assert_eq!(af[j], (d_e - 2. * d_h) * (4. / (dt * dt)), "coast row {j}");
            }
        }
    }
}
