//! Tyler's three regions under a jerk limit (beyond the memo).
//!
//! A region of length `t` that changes the velocity by `u` has the mean
//! acceleration `a = u/t` and, for a profile whose shape's jerk peaks at
//! `J_p` over a unit region ([`Profile::jerk_factor`](crate::Profile::jerk_factor)),
//! the peak jerk `|a| J_p / t = |u| J_p / t²`. So a region within `a_m` (the
//! profile's mean acceleration, memo Step 4) and `j_max` lasts at least
//!
//! ```text
//! t_min(u) = max(|u|/a_m, sqrt(|u| J_p / j_max)),
//! ```
//!
//! and the memo's generator is the case `j_max = ∞`: its regions run at
//! `±a_m` exactly, `t = |u|/a_m`. The jerk-limited generator keeps the
//! memo's rule, each region as short as the limits let it be (the largest
//! amplitude they allow), so that its motions are the memo's three regions
//! whose first and last regions are stretched where the jerk would pass
//! `j_max`.
//!
//! With `v2` the coast velocity, `t1 = t_min(v2 - v0)`, `t3 = t_min(v_end -
//! v2)` and `t2 = T - t1 - t3 >= 0`, the move covers (each region's shape
//! is symmetric in time, so it covers its mean velocity times its length)
//!
//! ```text
//! D(v2) = v2 T - (g(v2 - v0) + g(v2 - v_end))/2,   g(u) = u t_min(u),
//! ```
//!
//! and the solve at `T` is the `v2` with `D(v2) = dp`, `|v2| <= v_max` and
//! `S(v2) = t1 + t3 <= T`. Where `S <= T`, `D' = T - (g'(u1) + g'(u3))/2 >=
//! T - t1 - t3 >= 0` (`g'(u) = 2|u|/a_m` or `3/2 t_min`, at most `2 t_min`),
//! so `D` is monotone on each interval of admissible `v2`, and the solve is
//! a bracketed root. The admissible `v2` are found exactly: between the
//! breakpoints `v0 ± u_c`, `v_end ± u_c` (`u_c = a_m² J_p/j_max`, where the
//! two bounds of `t_min` meet) and `v0`, `v_end` each term of `S` is
//! linear or the square root of a linear function, so `S` is concave there
//! and `S <= T` is at most two end pieces of each interval.
//!
//! Layer 2 (the solver): plain numbers in, plain numbers out.

/// A region's limits: `a_m`, and `c = J_p/j_max` with `u_c = a_m² c`.
#[derive(Debug, Clone, Copy)]
pub(crate) struct RegionLimits {
    am: f64,
    c: f64,
    uc: f64,
}

impl RegionLimits {
    /// The limits of a profile's region: mean acceleration `am`, the
    /// shape's jerk factor `jp` and the jerk limit `j_max`.
    pub(crate) fn new(am: f64, jp: f64, j_max: f64) -> RegionLimits {
        let c = jp / j_max;
        RegionLimits {
            am,
            c,
            uc: am * am * c,
        }
    }

    /// The shortest region that changes the velocity by `u`.
    #[inline]
    pub(crate) fn t_min(&self, u: f64) -> f64 {
        let a = u.abs();
        if a >= self.uc {
            a / self.am
        } else {
            (self.c * a).sqrt()
        }
    }

    /// `u t_min(u)`: twice what the region covers beyond its start
    /// velocity's run.
    #[inline]
    fn g(&self, u: f64) -> f64 {
        u * self.t_min(u)
    }
}

/// One axis's jerk-limited problem at total time `T`, in the profile's
/// frame: start and end velocities, the position change and the limits.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Problem {
    pub(crate) v0: f64,
    pub(crate) v_end: f64,
    pub(crate) dp: f64,
    pub(crate) t_total: f64,
    pub(crate) v_max: f64,
    pub(crate) lim: RegionLimits,
}

/// The solved regions: the coast velocity, the velocity changes and the
/// lengths of regions 1 and 3 (region 2 is the rest of `T`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Regions {
    pub(crate) v2: f64,
    pub(crate) u1: f64,
    pub(crate) u3: f64,
    pub(crate) t1: f64,
    pub(crate) t3: f64,
}

/// Bisection steps: enough to close any bracket of doubles to adjacent
/// values (the loops also stop there).
const STEPS: usize = 2100;

impl Problem {
    /// `t1 + t3` at coast velocity `v`.
    #[inline]
    fn s(&self, v: f64) -> f64 {
        self.lim.t_min(v - self.v0) + self.lim.t_min(v - self.v_end)
    }

    /// The distance covered at coast velocity `v` in `T`.
    #[inline]
    fn d(&self, v: f64) -> f64 {
        v * self.t_total - 0.5 * (self.lim.g(v - self.v0) + self.lim.g(v - self.v_end))
    }

    /// The coast velocity where `S` peaks in `[a, b]`, an interval between
    /// neighbouring breakpoints (so each term of `S` has one form there):
    /// inside `[lo, hi]` from the closed forms, else the end farther from
    /// `[lo, hi]` (`S` grows away from it).
    fn peak_of_s(&self, a: f64, b: f64) -> f64 {
        let (lo, hi) = (self.v0.min(self.v_end), self.v0.max(self.v_end));
        if b <= lo {
            return a;
        }
        if a >= hi {
            return b;
        }
        let d = hi - lo;
        let mid = 0.5 * (a + b);
        let (x, y) = (mid - lo, hi - mid);
        let uc = self.lim.uc;
        let at = match (x < uc, y < uc) {
            // sqrt(c x) + sqrt(c (d - x)): at the middle.
            (true, true) => lo + 0.5 * d,
            // sqrt(c x) + (d - x)/am: where sqrt(c)/(2 sqrt x) = 1/am.
            (true, false) => lo + 0.25 * uc,
            (false, true) => hi - 0.25 * uc,
            // Both linear: S is constant.
            (false, false) => mid,
        };
        at.clamp(a, b)
    }

    /// Where `S` crosses `T` between `good` (`S <= T`) and `bad` (`S >
    /// T`), `S` monotone between them: the last admissible double.
    fn crossing(&self, mut good: f64, mut bad: f64) -> f64 {
        let t = self.t_total;
        for _ in 0..STEPS {
            let m = 0.5 * (good + bad);
            if m == good || m == bad {
                break;
            }
            if self.s(m) <= t {
                good = m;
            } else {
                bad = m;
            }
        }
        good
    }

    /// The admissible coast velocities in `[a, b]` (between neighbouring
    /// breakpoints): at most two pieces, each given as `(from, to)`.
    fn pieces(&self, a: f64, b: f64) -> [Option<(f64, f64)>; 2] {
        let t = self.t_total;
        let m = self.peak_of_s(a, b);
        let (sa, sb) = (self.s(a), self.s(b));
        if self.s(m) <= t {
            return [Some((a, b)), None];
        }
        // S is concave on [a, b], so S > T at m leaves at most one piece
        // on each side.
        let left = (sa <= t).then(|| (a, self.crossing(a, m)));
        let right = (sb <= t).then(|| (self.crossing(b, m), b));
        [left, right]
    }

    /// The breakpoints within `[-v_max, v_max]`, in order, ends included.
    fn breakpoints(&self) -> ([f64; 8], usize) {
        let (vm, uc) = (self.v_max, self.lim.uc);
        let mut b = [
            -vm,
            self.v0 - uc,
            self.v0,
            self.v0 + uc,
            self.v_end - uc,
            self.v_end,
            self.v_end + uc,
            vm,
        ];
        for x in &mut b[1..7] {
            *x = x.clamp(-vm, vm);
        }
        b.sort_by(f64::total_cmp);
        (b, 8)
    }

    /// The jerk-limited solve at `T` (module docs): the admissible coast
    /// velocity of the lowest value whose motion covers `dp`, or `None`
    /// where none does.
    pub(crate) fn solve(&self) -> Option<Regions> {
        let (b, n) = self.breakpoints();
        let dp = self.dp;
        if !(self.t_total > 0.) || !dp.is_finite() {
            return None;
        }
        for w in b[..n].windows(2) {
            let (a, z) = (w[0], w[1]);
            if !(a <= z) {
                continue;
            }
            for (lo, hi) in self.pieces(a, z).into_iter().flatten() {
                let (d_lo, d_hi) = (self.d(lo), self.d(hi));
                if d_lo <= dp && dp <= d_hi {
                    return Some(self.regions(self.root(lo, hi, d_lo, d_hi)));
                }
            }
        }
        None
    }

    /// The coast velocity in `[lo, hi]` where `D = dp` (`D` monotone,
    /// `D(lo) <= dp <= D(hi)`).
    fn root(&self, mut lo: f64, mut hi: f64, d_lo: f64, d_hi: f64) -> f64 {
        let dp = self.dp;
        if d_lo == dp {
            return lo;
        }
        if d_hi == dp {
            return hi;
        }
        for _ in 0..STEPS {
            let m = 0.5 * (lo + hi);
            if m == lo || m == hi {
                break;
            }
            if self.d(m) < dp {
                lo = m;
            } else {
                hi = m;
            }
        }
        // The nearer of the two.
        if (self.d(hi) - dp).abs() < (dp - self.d(lo)).abs() {
            hi
        } else {
            lo
        }
    }

    /// The regions at coast velocity `v2`.
    fn regions(&self, v2: f64) -> Regions {
        let (u1, u3) = (v2 - self.v0, self.v_end - v2);
        Regions {
            v2,
            u1,
            u3,
            t1: self.lim.t_min(u1),
            t3: self.lim.t_min(u3),
        }
    }

    /// The shortest `T` of a move from rest to rest (`v0 = v_end = 0`):
    /// both regions change the velocity by `v2` and back, so the fastest
    /// motion coasts at `v_max` or not at all, and `T` is, in closed form,
    /// `2 t_min(v*)` with `v* t_min(v*) = |dp|` or `2 t_min(v_max) +
    /// (|dp| - v_max t_min(v_max))/v_max`. Feasible times are then every
    /// `T` from there on (`D` at `S = T` grows with `T`).
    pub(crate) fn rest_to_rest_time(dp: f64, v_max: f64, lim: RegionLimits) -> f64 {
        let x = dp.abs();
        let at_vm = v_max * lim.t_min(v_max);
        if x >= at_vm {
            return 2. * lim.t_min(v_max) + (x - at_vm) / v_max;
        }
        // v t_min(v) = x: v^(3/2) sqrt(c) below u_c, v²/am above it.
        let uc = lim.uc;
        let v = if x < uc * lim.t_min(uc) {
            (x * x / lim.c).cbrt()
        } else {
            (x * lim.am).sqrt()
        };
        2. * lim.t_min(v)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn problem(v0: f64, v_end: f64, dp: f64, t: f64) -> Problem {
        Problem {
            v0,
            v_end,
            dp,
            t_total: t,
            v_max: 0.67,
            lim: RegionLimits::new(0.1, 2. * std::f64::consts::PI, 0.05),
        }
    }

    /// The solved regions make the move: their distance is `dp`, their
    /// lengths fit in `T`, and each region keeps both limits.
    #[test]
    fn the_solve_covers_the_move_within_the_limits() {
        let mut rng = crate::TestRng::new(26);
        let mut solved = 0;
        for _ in 0..20_000 {
            let v0 = rng.range(-0.6, 0.6);
            let ve = rng.range(-0.6, 0.6);
            let dp = rng.range(-5., 5.);
            let t = rng.range(0.1, 40.);
            let p = problem(v0, ve, dp, t);
            let Some(r) = p.solve() else { continue };
            solved += 1;
            let t2 = t - r.t1 - r.t3;
            assert!(t2 >= -1e-12 * t, "{p:?} {r:?}");
            let d = (v0 + r.v2) / 2. * r.t1 + r.v2 * t2 + (r.v2 + ve) / 2. * r.t3;
            approx::assert_abs_diff_eq!(d, dp, epsilon = 1e-9 * (1. + dp.abs()));
            for (u, tr) in [(r.u1, r.t1), (r.u3, r.t3)] {
                if tr > 0. {
                    assert!((u / tr).abs() <= 0.1 * (1. + 1e-12));
                    assert!((u / tr).abs() * 2. * std::f64::consts::PI / tr <= 0.05 * (1. + 1e-12));
                }
            }
            assert!(r.v2.abs() <= 0.67);
        }
        assert!(solved > 5_000, "{solved}");
    }

    /// From rest to rest the closed-form time is the boundary of the
    /// solvable times: feasible there, not a hair before.
    #[test]
    fn the_rest_to_rest_time_is_the_edge_of_the_feasible_times() {
        let mut rng = crate::TestRng::new(27);
        for _ in 0..5_000 {
            let dp = rng.range(-10., 10.) * 10f64.powf(rng.range(-3., 1.));
            let lim = RegionLimits::new(0.1, 2. * std::f64::consts::PI, rng.range(0.001, 1.));
            let t = Problem::rest_to_rest_time(dp, 0.67, lim);
            let at = |t| Problem {
                v0: 0.,
                v_end: 0.,
                dp,
                t_total: t,
                v_max: 0.67,
                lim,
            };
            assert!(at(t * (1. + 1e-9)).solve().is_some(), "{dp} {t}");
            assert!(at(t * (1. - 1e-9)).solve().is_none(), "{dp} {t}");
        }
    }
}
