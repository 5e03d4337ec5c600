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
    /// `1/a_m`, for slopes (a region's length itself divides by `a_m`).
    inv_am: f64,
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
            inv_am: 1. / am,
        }
    }

    /// The limits of axis `m`'s regions with `profile` under `j_max`: its
    /// mean acceleration (memo Step 4, TylerC's from its `af`) and the
    /// shape's jerk factor.
    pub(crate) fn of(
        profile: crate::profile::Profile,
        m: &crate::problem::Move,
        j_max: f64,
    ) -> RegionLimits {
        RegionLimits::new(
            profile.mean_accel(m.a_max, m.af),
            profile.jerk_factor(),
            j_max,
        )
    }

    /// The mean acceleration limit `a_m`.
    pub(crate) fn am(&self) -> f64 {
        self.am
    }

    /// `u_c = a_m² J_p/j_max`: the velocity change above which `a_m`, not
    /// `j_max`, sets a region's shortest time.
    pub(crate) fn uc(&self) -> f64 {
        self.uc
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

    /// `d t_min(v - w)/dv` at `u = v - w` (the tests' check of the slopes
    /// the root search takes).
    #[cfg(test)]
    fn t_min_slope(&self, u: f64) -> f64 {
        let a = u.abs();
        let slope = if a >= self.uc {
            1. / self.am
        } else if a > 0. {
            0.5 * (self.c / a).sqrt()
        } else {
            f64::INFINITY
        };
        u.signum() * slope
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

/// One end of an admissible run of coast velocities: a breakpoint, or
/// where `S` crosses `T` between an admissible `good` and an inadmissible
/// `bad` ([`Problem::crossing`]), found only where a check needs it.
#[derive(Debug, Clone, Copy)]
enum End {
    At(f64),
    Crossing { good: f64, bad: f64 },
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
    /// T`), `S` monotone between them and each of its terms of one form
    /// (linear, or the square root of a linear function): the root of that
    /// form's equation, a linear or quadratic one ([`Self::crossing_roots`]),
    /// kept where it is admissible; by bisection where rounding leaves no
    /// candidate between the two.
    fn crossing(&self, good: f64, bad: f64) -> f64 {
        let t = self.t_total;
        let (lo, hi) = (good.min(bad), good.max(bad));
        // Of the roots on this side where S is within rounding of T, the
        // one nearest the inadmissible end (the first, if both are as
        // near), with S there for the first step below.
        let [first, second] = self.crossing_roots(0.5 * (good + bad));
        let candidate = |root: Option<f64>| {
            let v = root.filter(|v| lo <= *v && *v <= hi)?;
            let sv = self.s(v);
            ((sv - t).abs() <= 1e-12 * t).then_some((v, sv))
        };
        let best = match (candidate(first), candidate(second)) {
            (Some(x), Some(y)) if (y.0 - bad).abs() < (x.0 - bad).abs() => Some(y),
            (x, y) => x.or(y),
        };
        if let Some((mut v, mut sv)) = best {
            // Rounded past the crossing by an ulp or so: back towards the
            // admissible end, by 1, 2, 4, ... ulps, until S <= T.
            let toward = (good - v).signum();
            let mut step = (v.next_up() - v).max(f64::MIN_POSITIVE);
            for _ in 0..32 {
                if sv <= t {
                    return v;
                }
                v += toward * step;
                step *= 2.;
                if (good - v) * (good - bad) < 0. {
                    break;
                }
                sv = self.s(v);
            }
        }
        self.bisect_crossing(good, bad)
    }

    /// The roots of `S(v) = T` with each term of `S` of its form at `m`.
    fn crossing_roots(&self, m: f64) -> [Option<f64>; 2] {
        let (t, am, c, uc) = (self.t_total, self.lim.am, self.lim.c, self.lim.uc);
        let k = c.sqrt();
        let (w1, w3) = (self.v0, self.v_end);
        let (s1, s3) = ((m - w1).signum(), (m - w3).signum());
        let (r1, r3) = ((m - w1).abs() < uc, (m - w3).abs() < uc);
        // Roots of A z² + B z + C = 0.
        let quad = |a: f64, b: f64, cc: f64| -> [Option<f64>; 2] {
            if a == 0. {
                return [(b != 0.).then(|| -cc / b), None];
            }
            let disc = b * b - 4. * a * cc;
            if !(disc >= 0.) {
                return [None, None];
            }
            let q = -0.5 * (b + b.signum() * disc.sqrt());
            [Some(q / a), (q != 0.).then(|| cc / q)]
        };
        match (r1, r3) {
            (false, false) => {
                // (s1 (v - w1) + s3 (v - w3))/am = T.
                let n = s1 + s3;
                [(n != 0.).then(|| (am * t + s1 * w1 + s3 * w3) / n), None]
            }
            (true, true) => {
                // k(√p + √q) = T, p = s1 (v - w1), q = σ p + e.
                let (sigma, e) = (s1 * s3, s3 * (w1 - w3));
                let tau = t / k;
                let from_z = |z: Option<f64>| z.filter(|z| *z >= 0.).map(|z| w1 + s1 * z * z);
                if sigma > 0. {
                    [from_z(Some((tau * tau - e) / (2. * tau))), None]
                } else {
                    // z² - τ z + (τ² - e)/2 = 0.
                    let [a, b] = quad(1., -tau, 0.5 * (tau * tau - e));
                    [from_z(a), from_z(b)]
                }
            }
            (sqrt_1, _) => {
                // One square root, k z with z² = s (v - w), beside a linear
                // term s'(v - w')/am = s'(w + s z² - w')/am.
                let (w, s, wl, sl) = if sqrt_1 {
                    (w1, s1, w3, s3)
                } else {
                    (w3, s3, w1, s1)
                };
                let [a, b] = quad(s * sl / am, k, sl * (w - wl) / am - t);
                let from_z = |z: Option<f64>| z.filter(|z| *z >= 0.).map(|z| w + s * z * z);
                [from_z(a), from_z(b)]
            }
        }
    }

    /// [`Self::crossing`] by bisection: the last admissible double.
    fn bisect_crossing(&self, mut good: f64, mut bad: f64) -> f64 {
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

    /// Where `S` peaks in `[a, b]` (between neighbouring breakpoints,
    /// `S(a) = sa`, `S(b) = sb`), and its value there. Outside `[v0,
    /// v_end]` `S` grows away from it, so the end farther from it; inside,
    /// `S` is concave and [`Self::peak_of_s`] finds its peak.
    fn peak(&self, a: f64, b: f64, sa: f64, sb: f64) -> (f64, f64) {
        let (lo, hi) = (self.v0.min(self.v_end), self.v0.max(self.v_end));
        let m = if b <= lo {
            a
        } else if a >= hi {
            b
        } else {
            self.peak_of_s(a, b)
        };
        let sm = if m == a {
            sa
        } else if m == b {
            sb
        } else {
            self.s(m)
        };
        (m, sm)
    }

    /// `D` at both ends of an admissible run, if they hold `dp`: `(from, to,
    /// D(from), D(to))`. An end at a breakpoint is checked first (else the
    /// upper end: a `T` too short fails most often by covering too little),
    /// so that the other end, where a crossing is to be found, is found
    /// only where the first leaves `dp` in range (the values are the same
    /// whichever end is found first).
    fn check(&self, from: End, to: End) -> Option<(f64, f64, f64, f64)> {
        let dp = self.dp;
        let (lo, hi, d_lo, d_hi) = match (from, to) {
            (End::At(lo), to) => {
                let d_lo = self.d(lo);
                if !(d_lo <= dp) {
                    return None;
                }
                let hi = self.end(to);
                (lo, hi, d_lo, self.d(hi))
            }
            (from, to) => {
                let hi = self.end(to);
                let d_hi = self.d(hi);
                if !(dp <= d_hi) {
                    return None;
                }
                let lo = self.end(from);
                (lo, hi, self.d(lo), d_hi)
            }
        };
        (d_lo <= dp && dp <= d_hi).then_some((lo, hi, d_lo, d_hi))
    }

    /// Adds the next admissible piece, `from` to `to`, to the `run` of
    /// those before it, or checks the run and starts a new one with it:
    /// pieces that meet are one interval on which `D` is monotone, so its
    /// ends decide. A piece that ends at a crossing meets no later one (the
    /// next starts at or past the peak beyond it), nor does one that starts
    /// at a crossing meet an earlier one, so only pieces that meet at a
    /// breakpoint join.
    fn push(
        &self,
        run: &mut Option<(End, End)>,
        from: End,
        to: End,
    ) -> Option<(f64, f64, f64, f64)> {
        *run = match (*run, from) {
            (Some((start, End::At(end))), End::At(lo)) if end == lo => Some((start, to)),
            (Some((start, end)), _) => {
                if let Some(found) = self.check(start, end) {
                    return Some(found);
                }
                Some((from, to))
            }
            (None, _) => Some((from, to)),
        };
        None
    }

    /// The velocity at an end of an admissible run.
    fn end(&self, e: End) -> f64 {
        match e {
            End::At(v) => v,
            End::Crossing { good, bad } => self.crossing(good, bad),
        }
    }

    /// The breakpoints within `[-v_max, v_max]`, in order, ends included.
    ///
    /// Each end velocity `w` gives the triple `w - u_c, w, w + u_c`, in
    /// order already, and still in order once clamped to `[-v_max,
    /// v_max]`; the two triples are merged between `-v_max` and `v_max`
    /// (in the total order of doubles, so that `-0.0` comes before `0.0`).
    fn breakpoints(&self) -> [f64; 8] {
        let (vm, uc) = (self.v_max, self.lim.uc);
        let triple = |w: f64| {
            [
                (w - uc).clamp(-vm, vm),
                w.clamp(-vm, vm),
                (w + uc).clamp(-vm, vm),
            ]
        };
        let (x, y) = (triple(self.v0), triple(self.v_end));
        let mut b = [-vm, 0., 0., 0., 0., 0., 0., vm];
        let (mut i, mut j) = (0, 0);
        for slot in &mut b[1..7] {
            *slot = if j == 3 || (i < 3 && x[i].total_cmp(&y[j]).is_le()) {
                i += 1;
                x[i - 1]
            } else {
                j += 1;
                y[j - 1]
            };
        }
        b
    }

    /// The admissible piece whose motions cover `dp`, the lowest first:
    /// `(from, to, D(from), D(to))`.
    fn piece_of_dp(&self) -> Option<(f64, f64, f64, f64)> {
        let (dp, t) = (self.dp, self.t_total);
        if !(t > 0.) || !dp.is_finite() {
            return None;
        }
        // Every coast velocity takes at least the velocity change's own
        // shortest time (t_min is subadditive).
        if self.lim.t_min(self.v_end - self.v0) > t {
            return None;
        }
        let b = self.breakpoints();
        let mut run: Option<(End, End)> = None;
        let mut s_a = self.s(b[0]);
        for k in 0..b.len() - 1 {
            let (a, z) = (b[k], b[k + 1]);
            // Breakpoints often coincide (at ±v_max, where u_c is large):
            // S depends on v only through |v - v0| and |v - v_end|, which
            // equal velocities (even 0 and -0) give alike.
            let s_z = if z == a { s_a } else { self.s(z) };
            if a < z {
                let (m, sm) = self.peak(a, z, s_a, s_z);
                if sm <= t {
                    if let Some(found) = self.push(&mut run, End::At(a), End::At(z)) {
                        return Some(found);
                    }
                } else {
                    // S is concave on [a, z], so S > T at m leaves at most
                    // one piece on each side.
                    if s_a <= t && m != a {
                        let to = End::Crossing { good: a, bad: m };
                        if let Some(found) = self.push(&mut run, End::At(a), to) {
                            return Some(found);
                        }
                    }
                    if s_z <= t && m != z {
                        let from = End::Crossing { good: z, bad: m };
                        if let Some(found) = self.push(&mut run, from, End::At(z)) {
                            return Some(found);
                        }
                    }
                }
            } else if s_z <= t && run.is_none() {
                run = Some((End::At(a), End::At(z)));
            }
            s_a = s_z;
        }
        run.and_then(|(from, to)| self.check(from, to))
    }

    /// Whether the move can be made in `T` ([`Self::solve`] succeeds),
    /// without solving for the coast velocity.
    pub(crate) fn feasible(&self) -> bool {
        self.piece_of_dp().is_some()
    }

    /// The jerk-limited solve at `T` (module docs): the admissible coast
    /// velocity of the lowest value whose motion covers `dp`, or `None`
    /// where none does.
    pub(crate) fn solve(&self) -> Option<Regions> {
        let (lo, hi, d_lo, d_hi) = self.piece_of_dp()?;
        Some(self.regions(self.root(lo, hi, d_lo, d_hi)))
    }

    /// `D''(v)`: `-(g''(v - v0) + g''(v - v_end))/2`, with `g''(u) = 2
    /// s/a_m` or `3/4 s sqrt(c/|u|)` (`s` the sign of `u`; not finite at
    /// `u = 0`).
    fn d_curve(&self, v: f64) -> f64 {
        let l = &self.lim;
        let g2 = |u: f64| {
            let a = u.abs();
            if a >= l.uc {
                2. * u.signum() * l.inv_am
            } else {
                0.75 * u.signum() * l.t_min(u) / a
            }
        };
        -0.5 * (g2(v - self.v0) + g2(v - self.v_end))
    }

    /// `D'(v)`: `T - (g'(v - v0) + g'(v - v_end))/2`, with `g'(u) =
    /// 2|u|/a_m` or `3/2 sqrt(c|u|)`.
    fn d_slope(&self, v: f64) -> f64 {
        let l = &self.lim;
        let g1 = |u: f64| {
            let a = u.abs();
            if a >= l.uc {
                2. * a * l.inv_am
            } else {
                1.5 * (l.c * a).sqrt()
            }
        };
        self.t_total - 0.5 * (g1(v - self.v0) + g1(v - self.v_end))
    }

    /// The coast velocity in `[lo, hi]` where `D = dp` (`D` monotone,
    /// `D(lo) <= dp <= D(hi)`): Newton's steps kept inside the bracket,
    /// which each step narrows (a bisection where a step would leave it),
    /// to adjacent doubles or an exact root.
    fn root(&self, lo: f64, hi: f64, d_lo: f64, d_hi: f64) -> f64 {
        let dp = self.dp;
        if d_lo == dp {
            return lo;
        }
        if d_hi == dp {
            return hi;
        }
        let secant = lo + (dp - d_lo) * (hi - lo) / (d_hi - d_lo);
        bracketed_root(
            |v| (self.d(v) - dp, self.d_slope(v)),
            (lo, hi),
            d_lo - dp,
            0.,
            secant,
        )
    }

    /// The time at which the motion that coasts at `v != 0` makes the move:
    /// the `T` of `D(v) = v T - Q(v) = dp`, `(dp + Q(v))/v` (module docs).
    pub(crate) fn coast_time(&self, v: f64) -> f64 {
        (self.dp + 0.5 * (self.lim.g(v - self.v0) + self.lim.g(v - self.v_end))) / v
    }

    /// The regions at coast velocity `v2`.
    pub(crate) fn regions(&self, v2: f64) -> Regions {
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

/// The fastest continuous time of a jerk-limited move with fixed ends
/// ([`fixed_end_time`]), and a time below which no motion of the family
/// makes the move.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Candidate {
    /// The shortest of the motions that coast at `±v_max` or not at all,
    /// over the coast velocities where one was found.
    pub(crate) time: f64,
    /// Its coast velocity.
    pub(crate) v2: f64,
    /// Every time below this one is infeasible: the candidate less its
    /// rounding where every motion without a coast that covers `dp` was
    /// found, else 0 (nothing is known).
    pub(crate) infeasible_below: f64,
    /// The same bound over the motions that coast at `v > 0` only, and
    /// over those that coast at `v < 0` only (a root at 0 counts for
    /// both): below the one, every feasible motion coasts the other way.
    pub(crate) sides_below: [f64; 2],
}

/// `x* = (15 + sqrt 153)/36`, where the no-coast distance between a
/// velocity and rest peaks, in the velocity's fraction
/// ([`Roots::unimodal_split`]).
const UNIMODAL_AT: f64 = 0.760258802134805;

/// The most sub-intervals [`fixed_end_time`] examines between the end
/// velocities (and 0) before it gives up proving its candidate.
const ROOT_PIECES: usize = 24;

/// The fastest continuous time of a jerk-limited move with fixed ends
/// (`v0`, `v_end`, `dp`), with the proof that it is the fastest where one
/// is found.
///
/// With the coast velocity `v` and the coast `t2 = (dp - P(v))/v >= 0`,
/// where `P(v)` is the distance of the motion that coasts at `v` for no
/// time and `Q(v) = (g(v - v0) + g(v - v_end))/2` (module docs), the time is
/// `T(v) = S(v) + t2` and `dT/dv = (Q'(v) - T)/v`. Since `g'(u)` is `2
/// t_min(u)` or `3/2 t_min(u)`, `Q' <= S <= T`: the time falls as a
/// positive coast velocity grows, or a negative one falls, so the fastest
/// motion coasts at `±v_max` or not at all (`t2 = 0`, a root of `P(v) =
/// dp`). The candidate is the shortest of those found:
///
/// - beyond the end velocities and 0 (`v > max(v0, v_end, 0)` or `v <
///   min(v0, v_end, 0)`) `P` rises (each region's term of `P'` is
///   `s v/a_m`, or `s (3v - w) sqrt(c/|v - w|)/4` with `w` its end
///   velocity and `s` the sign of `v - w`, which there is `v`'s, as is
///   that of `v` and of `3v - w`: each term is positive), so a change of
///   sign at the ends brackets the one root;
/// - between them `P` can rise and fall, so that stretch is cut at the
///   breakpoints (where each term keeps one form) and then in halves: a
///   piece whose slope's range, each term's exact range added, keeps one
///   sign has at most one root, bracketed; one where the slope's range
///   and the values at its ends leave `P` no way to reach `dp` has none
///   (between a velocity and rest, within `u_c` of each other, `P` has
///   one extreme, where the stretch is cut instead:
///   [`Roots::unimodal_split`]).
///
/// Where every piece is settled so, within [`ROOT_PIECES`], and no root
/// lies within rounding of an end velocity or of a piece's end, every root
/// has been found, and `infeasible_below` is the candidate less its
/// rounding; else 0, and the search's trials decide.
pub(crate) fn fixed_end_time(
    v0: f64,
    v_end: f64,
    dp: f64,
    v_max: f64,
    lim: RegionLimits,
) -> Option<Candidate> {
    let roots = Roots { v0, v_end, dp, lim };
    let st = roots.stretches(v_max);
    let (top, bottom) = (st.top, st.bottom);
    // The fastest found with a positive and with a negative coast
    // velocity: (time, coast velocity, the rounding of the time).
    let mut sides = [(f64::INFINITY, 0., 0.); 2];
    let mut keep = |t: f64, v: f64, margin: f64| {
        for (k, side) in sides.iter_mut().enumerate() {
            let on = if k == 0 { v >= 0. } else { v <= 0. };
            if on && t < side.0 {
                *side = (t, v, margin);
            }
        }
    };
    // Coasting at ±v_max: t2 = -(P(v) - dp)/v >= 0 (false where skipped:
    // NaN).
    for (v, e) in [(v_max, top), (-v_max, bottom)] {
        let t2 = -e.f / v;
        if t2 >= 0. {
            keep(e.s + t2, v, 0.);
        }
    }
    let mut proven = true;
    let mut found = |found: Found| match found {
        Found::Root(v, e) => keep(e.s, v, roots.rounding(v, &e)),
        Found::Unsure => proven = false,
    };
    roots.search(&st, v_max, &mut found);
    let below = |(t, _, margin): (f64, f64, f64)| {
        if proven && t.is_finite() {
            (t - margin - 1e-9 * t).max(0.)
        } else if proven {
            f64::INFINITY
        } else {
            0.
        }
    };
    let [pos, neg] = sides;
    let best = if neg.0 < pos.0 { neg } else { pos };
    let sides_below = [below(pos), below(neg)];
    best.0.is_finite().then(|| Candidate {
        time: best.0,
        v2: best.1,
        infeasible_below: sides_below[0].min(sides_below[1]),
        sides_below,
    })
}

/// The most roots of `P = dp` [`feasible_gap`] keeps (past them it tells
/// nothing).
const GAP_ROOTS: usize = 8;

/// Where the feasible times of a jerk-limited move with fixed ends resume
/// after the stretch that begins at the candidate's ([`fixed_end_time`]):
/// `(g0, g1)`, every time strictly between them infeasible, `g0` at or
/// past the candidate; `None` where that is not known (a root not found
/// or within rounding of an end velocity, of 0 or of another, or the
/// candidate's stretch running on for good).
///
/// With every root of `P(v) = dp` found, the feasible times are known
/// exactly. A coast velocity `v != 0` makes the move at one time only,
/// `T(v) = S(v) + t2(v)` with the coast `t2 = (dp - P(v))/v`, where `t2 >=
/// 0`: on the runs of `v > 0` where `P <= dp`, and of `v < 0` where `P >=
/// dp`, whose ends are roots (`t2 = 0`, `T = S`), `±v_max` and 0 (where
/// `T` grows without bound). On such a run `T(v)` falls as `|v|` grows
/// ([`fixed_end_time`]), so it covers the times from `T` at its end
/// farther from 0 to `T` at its nearer end: the feasible times are the
/// union of those stretches, the candidate the least of their starts
/// (`v = 0` makes the move only where `P(0) = dp`, a root at 0, which
/// gives `None`). Each end is widened by its rounding and 1e-9 of itself,
/// as the candidate's `infeasible_below` is lowered.
pub(crate) fn feasible_gap(
    v0: f64,
    v_end: f64,
    dp: f64,
    v_max: f64,
    lim: RegionLimits,
) -> Option<(f64, f64)> {
    let roots = Roots { v0, v_end, dp, lim };
    let st = roots.stretches(v_max);
    // (v, S(v), the rounding of S there), in the order found.
    let mut found = [(0., 0., 0.); GAP_ROOTS];
    let (mut k, mut complete) = (0, true);
    roots.search(&st, v_max, &mut |f: Found| match f {
        Found::Root(v, e) if k < GAP_ROOTS => {
            found[k] = (v, e.s, roots.rounding(v, &e));
            k += 1;
        }
        _ => complete = false,
    });
    if !complete {
        return None;
    }
    let found = &mut found[..k];
    found.sort_unstable_by(|a, b| a.0.total_cmp(&b.0));
    // P - dp at 0, of one sign beyond its rounding (no root there).
    let at_0 = roots.at(0.);
    if !(at_0.f.abs() > at_0.tol) || found.windows(2).any(|w| w[0].0 == w[1].0) {
        return None;
    }
    // Each run's stretch of times, `(from, to)`, each end as the least and
    // the greatest it can be.
    let mut stretches = [((0., 0.), (0., 0.)); GAP_ROOTS + 2];
    let mut n = 0;
    let widen = |t: f64, margin: f64| {
        let m = margin + 1e-9 * t;
        (t - m, t + m)
    };
    for side in [1., -1.] {
        // The run from 0 outward (its end nearer 0 first: 0 itself, where
        // T grows without bound), P - dp of at_0's sign, which changes at
        // each root (each is a change of sign: the search finds no other).
        let mut near = (f64::INFINITY, f64::INFINITY);
        let mut sign = at_0.f.signum();
        let mut run_to = |far: (f64, f64), sign: f64, near: (f64, f64)| {
            // A run whose coast covers dp (t2 >= 0): v's sign against P - dp's.
            if side * sign < 0. {
                stretches[n] = (far, near);
                n += 1;
            }
        };
        let mut each = |r: &(f64, f64, f64)| {
            let far = widen(r.1, r.2);
            run_to(far, sign, near);
            (near, sign) = (far, -sign);
        };
        if side > 0. {
            found.iter().filter(|r| r.0 > 0.).for_each(&mut each);
        } else {
            found.iter().rev().filter(|r| r.0 < 0.).for_each(&mut each);
        }
        // The last run, out to ±v_max: where that stretch was skipped, P -
        // dp is of v's sign there (no coast covers dp); else of its sign
        // at ±v_max, which must agree.
        let (end, skipped) = if side > 0. {
            (st.top, st.skip_top)
        } else {
            (st.bottom, st.skip_bottom)
        };
        if skipped {
            if side * sign < 0. {
                return None;
            }
        } else {
            if !(end.f.abs() > end.tol) || end.f.signum() != sign {
                return None;
            }
            let v = side * v_max;
            run_to(widen(end.s - end.f / v, end.tol / v_max), sign, near);
        }
    }
    let stretches = &mut stretches[..n];
    if stretches.iter().any(|(a, b)| a.0.is_nan() || b.1.is_nan()) {
        return None;
    }
    stretches.sort_unstable_by(|a, b| a.0 .0.total_cmp(&b.0 .0));
    // From the candidate's stretch, the stretches that meet it, to the
    // first that does not.
    let mut reach = stretches.first()?.1 .1;
    for &(from, to) in &stretches[1..] {
        if from.0 > reach {
            return Some((reach, from.0));
        }
        reach = reach.max(to.1);
    }
    None
}

/// The stretches [`fixed_end_time`]'s root search examines, beyond and
/// between the end velocities and 0, with `P - dp` at their ends.
struct Stretches {
    lo: (f64, At),
    hi: (f64, At),
    /// At `v_max` and at `-v_max` (NaN where that stretch is skipped).
    top: At,
    bottom: At,
    skip_top: bool,
    skip_bottom: bool,
}

impl Candidate {
    /// Whether at `t` every feasible motion keeps its velocity's sign
    /// (the end velocities' common sign, its coast of that sign too), so
    /// that its path is the span of its ends: each region's velocity runs
    /// monotonely between its ends.
    pub(crate) fn keeps_sign_at(&self, t: f64, v0: f64, v_end: f64) -> bool {
        let [positive, negative] = self.sides_below;
        (v0 >= 0. && v_end >= 0. && t < negative) || (v0 <= 0. && v_end <= 0. && t < positive)
    }

    /// The one motion the move has at `problem`'s time, where it is known
    /// to have only one: its coast velocity, and how far the solve's own
    /// can be from it. So where both end velocities are of one sign (or
    /// 0), no motion coasts that way at `T` (`T` below that side's
    /// bound), and the candidate coasts the other way: every coast
    /// velocity that way is beyond the end velocities and 0, where `P`
    /// rises and `T(v)` rises with `v` (module docs), so at most one of
    /// them makes the move in `T`, and [`Self::feasible_bracket`] shows
    /// one does. Newton's steps on `D` in that bracket find it; the
    /// distance is `P`'s rounding over `D`'s slope, and a few ulps.
    pub(crate) fn unique_motion(&self, problem: &Problem) -> Option<(f64, f64)> {
        let (v0, ve, t) = (problem.v0, problem.v_end, problem.t_total);
        let [positive, negative] = self.sides_below;
        let forward = v0 >= 0. && ve >= 0. && self.v2 < 0. && t < positive;
        let back = v0 <= 0. && ve <= 0. && self.v2 > 0. && t < negative;
        if !(forward || back) {
            return None;
        }
        let ((a, fa), (b, fb)) = self.feasible_bracket(problem)?;
        let p = problem;
        // Near the candidate's time the root is near a, where D is nearly
        // flat (at T* itself D' can vanish there): from the root of D's
        // quadratic at a (toward b: D' > 0, and D'' has the sign against
        // a's, so -2 D'' fa > 0), until D - dp is within the rounding
        // `tol` of D (the distance below allows for it), or to adjacent
        // doubles.
        let f_lo = if a < b { fa } else { fb };
        let (slope, curve) = (p.d_slope(a), p.d_curve(a));
        let start = a - 2. * fa / (slope + (slope * slope - 2. * curve * fa).sqrt());
        let rounding = |v: f64| 1e-12 * ((v.abs() + v0.abs() + ve.abs()) * t + p.dp.abs());
        let f = |v: f64| {
            let r = p.d(v) - p.dp;
            (if r.abs() <= rounding(v) { 0. } else { r }, p.d_slope(v))
        };
        let v = bracketed_root(f, (a.min(b), a.max(b)), f_lo, 0., start);
        let tol = rounding(v);
        let slope = p.d_slope(v);
        let dv = 8. * (v.next_up() - v) + tol / slope.abs();
        (slope > 0. && dv.is_finite()).then_some((v, dv))
    }

    /// Whether `problem` (the candidate's move, at a time `T` from about
    /// the candidate's on) is shown feasible without its solve: at the
    /// candidate's coast velocity `v`, `D(v) - dp = v (T - T*)` is of `v`'s
    /// sign, and a Newton step of `D` toward the end velocities (up to
    /// three, each twice the last, and at most to the nearer end
    /// velocity) finds a coast velocity where it is of the other sign,
    /// both admissible (`S <= T`, `|v| <= v_max`) and beyond the end
    /// velocities, where `S` is monotone, so that every coast velocity
    /// between them is admissible too, and one of them covers `dp`. (At
    /// `T*` itself `D` is flat where `S = T`, so the step can be far too
    /// long; the end velocity bounds it.) False where this does not show
    /// it, by a margin over rounding (the trial decides then).
    pub(crate) fn shows_feasible(&self, problem: &Problem) -> bool {
        self.feasible_bracket(problem).is_some()
    }

    /// [`Self::shows_feasible`]'s two coast velocities, the candidate's
    /// and the other, between which `D - dp` changes sign, all of them
    /// admissible.
    fn feasible_bracket(&self, problem: &Problem) -> Option<((f64, f64), (f64, f64))> {
        let (p, v) = (problem, self.v2);
        let t = p.t_total;
        let (lo, hi) = (p.v0.min(p.v_end), p.v0.max(p.v_end));
        // The end of v's stretch beyond the end velocities.
        let end = if v > hi {
            hi
        } else if v < lo {
            lo
        } else {
            return None;
        };
        let admissible = |x: f64| x.abs() <= p.v_max && p.s(x) <= t * (1. - 1e-12);
        if !admissible(v) {
            return None;
        }
        let tol = 1e-12 * ((v.abs() + p.v0.abs() + p.v_end.abs()) * t + p.dp.abs());
        let sign = v.signum();
        let fv = p.d(v) - p.dp;
        let slope = p.d_slope(v);
        if !(fv * sign > tol && slope > 0.) {
            return None;
        }
        let mut step = fv / slope;
        for _ in 0..3 {
            // Not past the stretch's end.
            let x = if (v - step - end) * sign > 0. {
                v - step
            } else {
                end
            };
            if !admissible(x) {
                return None;
            }
            let fx = p.d(x) - p.dp;
            if fx * sign < -tol {
                return Some(((v, fv), (x, fx)));
            }
            if x == end {
                return None;
            }
            step *= 2.;
        }
        None
    }
}

/// A root of `P(v) = dp` found in a piece, with what is known there, or a
/// piece not settled.
enum Found {
    Root(f64, At),
    Unsure,
}

/// `P - dp` at a coast velocity, its slope, the rounding of `P` there,
/// `S` there, and what makes them: each region's length and the slope of
/// its length.
#[derive(Debug, Clone, Copy)]
struct At {
    f: f64,
    slope: f64,
    tol: f64,
    s: f64,
    t: [f64; 2],
    rates: [f64; 2],
}

/// The roots of the no-coast distance `P(v) = dp` ([`fixed_end_time`]).
struct Roots {
    v0: f64,
    v_end: f64,
    dp: f64,
    lim: RegionLimits,
}

impl Roots {
    /// The stretch `[lo, hi]` between the end velocities and 0, where `P`
    /// can rise and fall, and `P - dp` at its ends and at `±v_max`, where
    /// the stretches beyond it end, each skipped where it has no root and
    /// no coast there covers `dp`.
    #[inline(always)]
    fn stretches(&self, v_max: f64) -> Stretches {
        let (v0, v_end, dp) = (self.v0, self.v_end, self.dp);
        let (lo, hi) = (v0.min(v_end).min(0.), v0.max(v_end).max(0.));
        let (lo, hi) = (lo.clamp(-v_max, v_max), hi.clamp(-v_max, v_max));
        // Where both end velocities are of one sign (or 0), every term of P,
        // `(v + w) t/2`, has that sign beyond them and 0 on that side: where
        // dp has the other, that stretch has no root, nor does a coast at that
        // end of [-v_max, v_max] cover dp (t2 < 0), and it is skipped.
        let skip_bottom = dp > 0. && v0 <= 0. && v_end <= 0.;
        let skip_top = dp < 0. && v0 >= 0. && v_end >= 0.;
        let none = At {
            f: f64::NAN,
            slope: f64::NAN,
            tol: 0.,
            s: f64::INFINITY,
            t: [0.; 2],
            rates: [0.; 2],
        };
        // P rises beyond the end velocities and 0: where P(lo) < dp, so is
        // P(-v_max), and that stretch has no root, nor does the coast at
        // -v_max cover dp (t2 < 0); as for hi where P(hi) > dp. (Each by more
        // than its rounding, else the stretch is examined.)
        let (at_lo, at_hi) = (self.at(lo), self.at(hi));
        let skip_bottom = skip_bottom || at_lo.f < -at_lo.tol;
        let skip_top = skip_top || at_hi.f > at_hi.tol;
        Stretches {
            lo: (lo, at_lo),
            hi: (hi, at_hi),
            bottom: if skip_bottom { none } else { self.at(-v_max) },
            top: if skip_top { none } else { self.at(v_max) },
            skip_top,
            skip_bottom,
        }
    }

    /// Every root of `P = dp` in `[-v_max, v_max]`, each to `found` (or
    /// [`Found::Unsure`] where a piece is not settled): beyond the end
    /// velocities and 0 by their brackets, between them by
    /// [`Self::between`].
    #[inline(always)]
    fn search(&self, st: &Stretches, v_max: f64, found: &mut impl FnMut(Found)) {
        if !st.skip_bottom {
            self.bracket((-v_max, st.bottom), st.lo, found);
        }
        if !st.skip_top {
            self.bracket(st.hi, (v_max, st.top), found);
        }
        if st.lo.0 < st.hi.0 {
            self.between(st.lo, st.hi, found);
        }
    }

    /// [`At`] `v`, from one `t_min` of each region: `P(v)`, the distance
    /// of the motion that coasts at `v` for no time (each region covers
    /// its mean velocity times its length), and `P'(v)`, each region's
    /// term `(t + (v + w) t')/2` with `t' = 1/a_m` or `t/(2u)`.
    #[inline]
    fn at(&self, v: f64) -> At {
        let l = &self.lim;
        let term = |w: f64| {
            let u = v - w;
            let t = l.t_min(u);
            let a = u.abs();
            let rate = if a >= l.uc {
                l.inv_am
            } else if a > 0. {
                0.5 * t / a
            } else {
                f64::INFINITY
            };
            let p = 0.5 * (w + v) * t;
            (p, 0.5 * (t + (v + w) * u.signum() * rate), t, rate)
        };
        let ((p1, d1, t1, r1), (p3, d3, t3, r3)) = (term(self.v0), term(self.v_end));
        let s = t1 + t3;
        let scale = (self.v0.abs() + v.abs() + self.v_end.abs()) * s;
        At {
            f: p1 + p3 - self.dp,
            slope: d1 + d3,
            tol: 1e-12 * (scale + self.dp.abs()),
            s,
            t: [t1, t3],
            rates: [r1, r3],
        }
    }

    /// How far the time `S` at a root found at `v` can be from `S` at the
    /// true root: its slope times the root's rounding (`P`'s rounding over
    /// its slope, and a few ulps); infinite where the root lies within
    /// rounding of an end velocity, where `S`'s slope has no bound.
    fn rounding(&self, v: f64, e: &At) -> f64 {
        let near = |w: f64| (v - w).abs() <= 1e-9 * (v.abs() + w.abs()) + f64::MIN_POSITIVE;
        if near(self.v0) || near(self.v_end) {
            return f64::INFINITY;
        }
        let dv = 4. * (v.next_up() - v) + e.tol / e.slope.abs();
        (e.rates[0] + e.rates[1]) * dv
    }

    /// A piece `[a, b]` on which `P` is monotone (`P - dp` at its ends
    /// given): its root, if the sign changes; unsettled where an end is
    /// within rounding of a root.
    fn bracket(&self, (a, ea): (f64, At), (b, eb): (f64, At), found: &mut impl FnMut(Found)) {
        if !(a < b) {
            return;
        }
        let (fa, fb) = (ea.f, eb.f);
        if fa.abs() <= ea.tol || fb.abs() <= eb.tol {
            found(Found::Unsure);
        }
        if fa == 0. {
            found(Found::Root(a, ea));
        }
        if fb == 0. {
            found(Found::Root(b, eb));
        }
        if fa * fb < 0. {
            let (v, e) = self.root((a, &ea), (b, &eb));
            found(Found::Root(v, e));
        }
    }

    /// The root of `P = dp` in `[a, b]`, where `P - dp` changes sign
    /// (known at the ends): Newton's steps from the secant's root, until
    /// `P - dp` is within `P`'s rounding there (so the root is within
    /// that rounding over the slope, as [`Self::rounding`] allows), or to
    /// adjacent doubles. (Not to a size of the bracket's: beyond the end
    /// velocities the bracket reaches `±v_max`, which can be far above
    /// the root, a caller's 1e9 for no speed limit, say.) With [`At`] the
    /// root: the last evaluation's, where it was there
    /// ([`bracketed_root_with`]), so that it is not made twice.
    fn root(&self, (a, ea): (f64, &At), (b, eb): (f64, &At)) -> (f64, At) {
        let (fa, fb) = (ea.f, eb.f);
        let start = a - fa * (b - a) / (fb - fa);
        // Within rounding of the root: as good as one.
        let parts = |e: &At| (e.f.abs() > e.tol).then_some((e.f, e.slope));
        match bracketed_root_with(|v| self.at(v), parts, (a, b), fa, 0., start) {
            (v, Some(e)) => (v, e),
            (v, None) => (v, self.at(v)),
        }
    }

    /// The stretch `[lo, hi]` between the end velocities and 0: cut at
    /// the breakpoints inside it, then each piece in halves until it is
    /// settled ([`Self::settle`]), within [`ROOT_PIECES`] pieces.
    fn between(
        &self,
        (lo, at_lo): (f64, At),
        (hi, at_hi): (f64, At),
        found: &mut impl FnMut(Found),
    ) {
        if self.out_of_reach((lo, &at_lo), (hi, &at_hi)) {
            return;
        }
        if let Some(m) = self.unimodal_split(lo, hi) {
            // Each side of P's one extreme is monotone: bracketed, the
            // upper first (as the pieces below are taken).
            let at_m = (m, self.at(m));
            self.bracket(at_m, (hi, at_hi), found);
            self.bracket((lo, at_lo), at_m, found);
            return;
        }
        let uc = self.lim.uc;
        let mut cuts = [0.; 7];
        let mut k = 0;
        for w in [self.v0, self.v_end] {
            for x in [w - uc, w, w + uc] {
                if lo < x && x < hi {
                    cuts[k] = x;
                    k += 1;
                }
            }
        }
        if lo < 0. && 0. < hi {
            cuts[k] = 0.;
            k += 1;
        }
        let cuts = &mut cuts[..k];
        cuts.sort_unstable_by(f64::total_cmp);
        // Each piece, the last first (as a stack would take them).
        let mut budget = ROOT_PIECES;
        let mut upper = (hi, at_hi);
        for &x in cuts.iter().rev() {
            let lower = (x, self.at(x));
            if x < upper.0 {
                self.piece(lower, upper, &mut budget, found);
            }
            upper = lower;
        }
        if lo < upper.0 {
            self.piece((lo, at_lo), upper, &mut budget, found);
        }
    }

    /// Where one end velocity is 0 and the other, `w`, within `u_c` of it,
    /// so that the jerk sets both regions over the whole stretch `[lo, hi]`
    /// (`0` to `w`), the one extreme of `P` there, at `x* w`
    /// ([`UNIMODAL_AT`]). With `v = x w` and `k = sqrt(c |w|³)/2`, `P = k
    /// h(x)` (times `w`'s sign), `h(x) = (1 + x) sqrt(1 - x) + x sqrt(x)`, whose
    /// slope `(1 - 3x)/(2 sqrt(1 - x)) + 3/2 sqrt(x)` is `1/2` at 0, falls
    /// without bound toward 1, and vanishes only where `3x - 1 = 3 sqrt(x (1
    /// - x))`, `x >= 1/3`: squared, `18x² - 15x + 1 = 0`, whose one root
    /// past 1/3 is `x* = (15 + sqrt 153)/36`. `None` elsewhere.
    fn unimodal_split(&self, lo: f64, hi: f64) -> Option<f64> {
        let w = if self.v_end == 0. {
            self.v0
        } else if self.v0 == 0. {
            self.v_end
        } else {
            return None;
        };
        let whole = w != 0. && w.abs() < self.lim.uc && lo == w.min(0.) && hi == w.max(0.);
        whole.then_some(UNIMODAL_AT * w)
    }

    /// Settles the piece `[a, b]` ([`Self::settle`]), or halves it and
    /// settles each half, the upper first, while `budget` lasts (each
    /// halving takes one).
    fn piece(&self, a: (f64, At), b: (f64, At), budget: &mut usize, found: &mut impl FnMut(Found)) {
        if self.settle(a, b, found) {
            return;
        }
        let m = 0.5 * (a.0 + b.0);
        if *budget == 0 || !(a.0 < m && m < b.0) {
            found(Found::Unsure);
            // Still a candidate where the sign changes.
            if a.1.f * b.1.f < 0. {
                let (v, e) = self.root((a.0, &a.1), (b.0, &b.1));
                found(Found::Root(v, e));
            }
            return;
        }
        *budget -= 1;
        let at_m = (m, self.at(m));
        self.piece(at_m, b, budget, found);
        self.piece(a, at_m, budget, found);
    }

    /// Settles a piece `[a, b]` within which each term of `P` keeps one
    /// form, where it can: monotone (its slope's range keeps one sign), so
    /// [`Self::bracket`]; or `dp` out of `P`'s reach, by the lines from
    /// each end at the slope's bounds. False where neither holds.
    fn settle(
        &self,
        (a, ea): (f64, At),
        (b, eb): (f64, At),
        found: &mut impl FnMut(Found),
    ) -> bool {
        let tol = ea.tol.max(eb.tol);
        if self.out_of_reach((a, &ea), (b, &eb)) {
            return true;
        }
        let (fa, fb) = (ea.f, eb.f);
        let (x1, y1) = self.term_slope(self.v0, a, b);
        let (x3, y3) = self.term_slope(self.v_end, a, b);
        let (lo, hi) = (x1 + x3, y1 + y3);
        // Of the finite bounds only: an infinite one is of its own sign.
        let size = |x: f64| if x.is_finite() { x.abs() } else { 0. };
        let tiny = 1e-12 * (size(x1) + size(y1) + size(x3) + size(y3));
        if lo > tiny || hi < -tiny {
            self.bracket((a, ea), (b, eb), found);
            return true;
        }
        if lo == 0. && hi == 0. {
            // The slope is 0 throughout: P is constant.
            if fa.abs() <= ea.tol {
                found(Found::Unsure);
            }
            return true;
        }
        // P - dp lies below the lines from a at slope hi and from b at
        // slope lo, and above those from a at lo and from b at hi: its
        // greatest and least values are where the finite ones meet.
        let len = b - a;
        let meet = |fa: f64, sa: f64, fb: f64, sb: f64| match (sa.is_finite(), sb.is_finite()) {
            (true, true) if sa != sb => {
                let x = ((fb - fa) - sb * len) / (sa - sb);
                Some(fa + sa * x.clamp(0., len))
            }
            _ => None,
        };
        let top = match (hi.is_finite(), lo.is_finite()) {
            (true, true) => meet(fa, hi, fb, lo).unwrap_or(fa.max(fb)),
            (true, false) => fa.max(fa + hi * len),
            (false, true) => fb.max(fb - lo * len),
            (false, false) => f64::INFINITY,
        };
        let bottom = match (lo.is_finite(), hi.is_finite()) {
            (true, true) => meet(fa, lo, fb, hi).unwrap_or(fa.min(fb)),
            (true, false) => fa.min(fa + lo * len),
            (false, true) => fb.min(fb - hi * len),
            (false, false) => f64::NEG_INFINITY,
        };
        bottom > tol || top < -tol
    }

    /// Whether `P` cannot reach `dp` on `[a, b]` by more than the ends'
    /// rounding, by the product of the ranges of each term's mean velocity
    /// `(v + w)/2` and its region's length `t_min(v - w)` there (which
    /// grows with `|v - w|`: from the nearer end's, or 0 where `w` is
    /// inside, to the farther end's).
    fn out_of_reach(&self, (a, ea): (f64, &At), (b, eb): (f64, &At)) -> bool {
        let term = |k: usize, w: f64| {
            let (ta, tb) = (ea.t[k], eb.t[k]);
            let t_lo = if a <= w && w <= b { 0. } else { ta.min(tb) };
            let t_hi = ta.max(tb);
            let (m_lo, m_hi) = (0.5 * (w + a), 0.5 * (w + b));
            (
                (m_lo * t_lo).min(m_lo * t_hi),
                (m_hi * t_lo).max(m_hi * t_hi),
            )
        };
        let ((x1, y1), (x3, y3)) = (term(0, self.v0), term(1, self.v_end));
        let tol = ea.tol.max(eb.tol);
        self.dp < x1 + x3 - tol || self.dp > y1 + y3 + tol
    }

    /// The range of the slope of the term of end velocity `w` (`(v + w)
    /// t_min(v - w)/2`) over `[a, b]`, within which the term keeps one
    /// form and `v - w` one sign: `s v/a_m` where `|v - w| >= u_c`, else `s
    /// sqrt(c)/4 h(v)` with `h(v) = (3v - w)/sqrt(|v - w|)`, whose one
    /// turning point is at `v = 5w/3` (`h` is infinite where `v = w`, of
    /// `w`'s sign, and 0 there if `w = 0`).
    fn term_slope(&self, w: f64, a: f64, b: f64) -> (f64, f64) {
        let l = &self.lim;
        let m = 0.5 * (a + b);
        let s = if m >= w { 1. } else { -1. };
        if (m - w).abs() >= l.uc {
            let (x, y) = (s * a / l.am, s * b / l.am);
            return (x.min(y), x.max(y));
        }
        let h = |v: f64| {
            let u = (v - w).abs();
            if u == 0. {
                if w == 0. {
                    0.
                } else {
                    w.signum() * f64::INFINITY
                }
            } else {
                (3. * v - w) / u.sqrt()
            }
        };
        let (ha, hb) = (h(a), h(b));
        let (mut x, mut y) = (ha.min(hb), ha.max(hb));
        let turn = 5. * w / 3.;
        if a < turn && turn < b {
            let ht = h(turn);
            x = x.min(ht);
            y = y.max(ht);
        }
        let k = 0.25 * s * l.c.sqrt();
        let (x, y) = (k * x, k * y);
        (x.min(y), x.max(y))
    }
}

/// The root of `f` in `[a, b]`, where `f` changes sign (`f(a) = fa`),
/// `f` giving its value and its slope at once: Newton's steps from
/// `start` (the middle where it is not inside the bracket), kept inside
/// the bracket, which each step narrows (a bisection where a step would
/// leave it), to adjacent doubles or an exact root, or once a step moves
/// by at most `tol` (0: to adjacent doubles).
pub(crate) fn bracketed_root(
    f: impl Fn(f64) -> (f64, f64),
    bracket: (f64, f64),
    fa: f64,
    tol: f64,
    start: f64,
) -> f64 {
    bracketed_root_with(
        f,
        |&(r, slope)| (r != 0.).then_some((r, slope)),
        bracket,
        fa,
        tol,
        start,
    )
    .0
}

/// [`bracketed_root`] on an evaluation `eval` whose value and slope
/// `parts` reads (`None` where the value is as good as 0): with the root,
/// the root's own evaluation where the root was evaluated last (an exact
/// root, or a step to itself), else `None` (a bracket closed to adjacent
/// doubles, or a step within `tol`).
#[inline(always)]
pub(crate) fn bracketed_root_with<E>(
    eval: impl Fn(f64) -> E,
    parts: impl Fn(&E) -> Option<(f64, f64)>,
    (a, b): (f64, f64),
    fa: f64,
    tol: f64,
    start: f64,
) -> (f64, Option<E>) {
    let (mut lo, mut hi) = if fa < 0. { (a, b) } else { (b, a) };
    let mut v = start;
    for _ in 0..STEPS {
        let (x, y) = (lo.min(hi), lo.max(hi));
        if !(x < v && v < y) {
            v = 0.5 * (x + y);
        }
        if v == x || v == y {
            break;
        }
        let found = eval(v);
        let Some((r, slope)) = parts(&found) else {
            return (v, Some(found));
        };
        if r < 0. {
            lo = v;
        } else {
            hi = v;
        }
        let next = v - r / slope;
        if next == v {
            return (v, Some(found));
        }
        if (next - v).abs() <= tol {
            let (x, y) = (lo.min(hi), lo.max(hi));
            return (if x < next && next < y { next } else { v }, None);
        }
        v = next;
    }
    (v, None)
}

/// A time below which no jerk-limited motion of `m` is feasible: with
/// fixed ends (`tf = 0`, no accelerated frame) the longer of the time the
/// velocity change takes at its shortest, `t_min(|vf - v0|)` (no coast
/// velocity changes it faster: `t_min` is subadditive), and `|dp|/v_max`;
/// 0 otherwise.
pub(crate) fn lower_bound(
    profile: crate::profile::Profile,
    m: &crate::problem::Move,
    tf: f64,
    j_max: f64,
) -> f64 {
    if tf != 0. || profile.accelerated_frame() || !profile.smooth() {
        return 0.;
    }
    let lim = RegionLimits::of(profile, m, j_max);
    let t = lim.t_min(m.vf - m.v0).max((m.pf - m.p0).abs() / m.v_max);
    // Below the rounding of either.
    if t.is_finite() {
        t * (1. - 1e-9)
    } else {
        0.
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

    /// A random fixed-end problem: end velocities within `v_max` (often
    /// 0 or equal), any distance, and limits over several decades.
    fn fixed_ends(rng: &mut crate::TestRng) -> (f64, f64, f64, f64, RegionLimits) {
        let v_max = rng.range(0.1, 1.);
        let pick = |rng: &mut crate::TestRng| match rng.below(4) {
            0 => 0.,
            _ => rng.range(-1., 1.) * v_max,
        };
        let v0 = pick(rng);
        let ve = if rng.chance(0.1) { v0 } else { pick(rng) };
        let am = rng.range(0.05, 0.5);
        let lim = RegionLimits::new(
            am,
            2. * std::f64::consts::PI,
            am * am / v_max * 10f64.powf(rng.range(-1.5, 1.5)),
        );
        let dp = rng.range(-1., 1.) * 10f64.powf(rng.range(-3., 2.));
        (v0, ve, dp, v_max, lim)
    }

    /// `D''` is the slope of `D'`: against the central difference of `D'`
    /// over a step `h` of a millionth of the speed limit, which is within
    /// about `h |D'''|` of it (`D'''` about `D''/|v - w|`: within a
    /// ten-thousandth where every `|v - w|` is above a hundred steps), and
    /// the difference's rounding.
    #[test]
    fn the_curvature_is_the_slopes_slope() {
        let mut rng = crate::TestRng::new(2617);
        let mut checked = 0;
        for _ in 0..20_000 {
            let (v0, ve, dp, v_max, lim) = fixed_ends(&mut rng);
            let p = Problem {
                v0,
                v_end: ve,
                dp,
                t_total: rng.range(0.1, 100.),
                v_max,
                lim,
            };
            let v = rng.range(-1., 1.) * v_max;
            let h = 1e-6 * v_max;
            if (v - v0).abs() < 100. * h || (v - ve).abs() < 100. * h {
                continue;
            }
            // Not across a breakpoint, where D'' jumps.
            let across = |w: f64| ((v - w).abs() - lim.uc).abs() < 2. * h;
            if across(v0) || across(ve) {
                continue;
            }
            let (above, below) = (p.d_slope(v + h), p.d_slope(v - h));
            let diff = (above - below) / (2. * h);
            let curve = p.d_curve(v);
            // The difference's own rounding: the terms of D' (up to T) to a few
            // ulps, over 2h.
            let rounding = 8. * f64::EPSILON * (p.t_total + above.abs()) / h;
            assert!(
                (diff - curve).abs() <= 1e-4 * curve.abs() + rounding,
                "{p:?} {v}: {diff} against {curve}"
            );
            checked += 1;
        }
        assert!(checked > 15_000, "{checked}");
    }

    /// The fixed-end problem `ends` ([`fixed_ends`]) at total time `t`.
    fn at_time((v0, v_end, dp, v_max, lim): (f64, f64, f64, f64, RegionLimits), t: f64) -> Problem {
        Problem {
            v0,
            v_end,
            dp,
            t_total: t,
            v_max,
            lim,
        }
    }

    /// Each of 40,000 random fixed-end problems from `seed` ([`fixed_ends`])
    /// that has a candidate, with it, and the generator for the test's own
    /// draws.
    fn each_candidate(
        seed: u64,
        mut test: impl FnMut(&mut crate::TestRng, (f64, f64, f64, f64, RegionLimits), Candidate),
    ) {
        let mut rng = crate::TestRng::new(seed);
        for _ in 0..40_000 {
            let problem = fixed_ends(&mut rng);
            let (v0, ve, dp, v_max, lim) = problem;
            if let Some(c) = fixed_end_time(v0, ve, dp, v_max, lim) {
                test(&mut rng, problem, c);
            }
        }
    }

    /// Each region's term of `P'` lies within the range the proof takes
    /// for it on any piece where the term keeps one form.
    #[test]
    fn a_term_slope_lies_within_its_range() {
        let mut rng = crate::TestRng::new(2612);
        for _ in 0..20_000 {
            let (v0, ve, dp, v_max, lim) = fixed_ends(&mut rng);
            let roots = Roots {
                v0,
                v_end: ve,
                dp,
                lim,
            };
            for w in [v0, ve] {
                // A piece on one side of w and of one form.
                let cuts = [-v_max, w - lim.uc, w, w + lim.uc, v_max];
                let k = rng.below(4);
                let (a, b) = (cuts[k].max(-v_max), cuts[k + 1].min(v_max));
                if !(a < b) {
                    continue;
                }
                let (x, y) = (rng.range(a, b), rng.range(a, b));
                let (a, b) = (x.min(y), x.max(y));
                let (lo, hi) = roots.term_slope(w, a, b);
                for _ in 0..8 {
                    let v = rng.range(a, b);
                    let u = v - w;
                    let slope = 0.5 * (lim.t_min(u) + (v + w) * lim.t_min_slope(u));
                    let tol = 1e-9 * (lo.abs().max(hi.abs()).min(1e300) + slope.abs());
                    assert!(
                        lo - tol <= slope && slope <= hi + tol,
                        "{w} [{a}, {b}] {v}: {slope} not in [{lo}, {hi}]"
                    );
                }
            }
        }
    }

    /// Where the candidate is proven the fastest, every time below its
    /// bound is infeasible, and the bound is the candidate to its rounding.
    #[test]
    fn a_proven_candidate_is_the_edge_of_the_feasible_times() {
        let mut proven = 0;
        each_candidate(2613, |rng, ends, c| {
            let (v0, ve, dp, v_max, lim) = ends;
            let at = |t| at_time(ends, t);
            if c.infeasible_below > 0. {
                proven += 1;
                assert!(c.infeasible_below < c.time);
                // Tight: within 1e-6 of the candidate. (The candidate
                // need not be followed by feasible times: near an end
                // velocity the no-coast distance has a cusp, and where
                // the root is in one, the feasible times can start with
                // a window narrower than rounding, or a lone time. The
                // search's trial at the candidate's step decides.)
                assert!(c.time - c.infeasible_below <= 1e-6 * c.time, "{c:?}");
                let random = rng.range(0.5, 1.);
                for f in [1., 1. - 1e-9, 1. - 1e-6, 0.99, 0.9, random] {
                    let t = c.infeasible_below * f;
                    assert!(
                        !at(t).feasible(),
                        "{v0} {ve} {dp} {v_max} {lim:?} {c:?} at {t}"
                    );
                }
            }
        });
        // Nearly every candidate is proven.
        assert!(proven > 38_000, "{proven}");
    }

    /// Between a velocity `w` and rest, within `u_c` of each other, the
    /// no-coast distance rises on one side of [`Roots::unimodal_split`]'s
    /// point and falls on the other (sampled at 2,000 points each side, to
    /// the rounding of `P`), and its slope vanishes there (`x*` solves
    /// `18x² - 15x + 1 = 0`).
    #[test]
    fn the_distance_between_a_velocity_and_rest_has_one_extreme() {
        let x = UNIMODAL_AT;
        assert!((18. * x * x - 15. * x + 1.).abs() < 1e-15);
        let mut rng = crate::TestRng::new(2620);
        for _ in 0..400 {
            let w = rng.range(0.01, 1.) * if rng.chance(0.5) { 1. } else { -1. };
            let am = rng.range(0.05, 0.5);
            // u_c = am² c above |w|: c > |w|/am².
            let c = w.abs() / (am * am) * rng.range(1.001, 100.);
            let lim = RegionLimits::new(am, c, 1.0);
            let (v0, v_end) = if rng.chance(0.5) { (w, 0.) } else { (0., w) };
            let roots = Roots {
                v0,
                v_end,
                dp: 0.,
                lim,
            };
            let (lo, hi) = (w.min(0.), w.max(0.));
            let m = roots.unimodal_split(lo, hi).unwrap();
            let p = |v: f64| roots.at(v).f;
            let tol = 1e-13 * p(m).abs();
            // From 0 to the extreme P moves away from 0 (toward w's sign),
            // then back toward P(w) = P(0).
            let n = 2000;
            let (mut last, mut back) = (p(0.), p(m));
            for i in 1..=n {
                let f = f64::from(i) / f64::from(n);
                let (a, b) = (p(f * m), p(m + f * (w - m)));
                assert!(
                    (a - last) * w.signum() >= -tol,
                    "{w} {lim:?} rising at {}",
                    f * m
                );
                assert!(
                    (back - b) * w.signum() >= -tol,
                    "{w} {lim:?} falling at {}",
                    m + f * (w - m)
                );
                (last, back) = (a, b);
            }
            assert!(roots.at(m).slope.abs() <= 1e-9 * roots.at(0.5 * m).slope.abs());
        }
        // Not where an end velocity is neither 0, nor where u_c is below it.
        let lim = RegionLimits::new(0.2, 1.0, 1.0);
        let roots = Roots {
            v0: 0.1,
            v_end: 0.05,
            dp: 0.,
            lim,
        };
        assert_eq!(roots.unimodal_split(0., 0.1), None);
        let roots = Roots {
            v0: 0.5,
            v_end: 0.,
            dp: 0.,
            lim,
        };
        assert!(0.5 > lim.uc && roots.unimodal_split(0., 0.5).is_none());
    }

    /// The motion that coasts at `v` covers `dp` at [`Problem::coast_time`]:
    /// `D(v) = dp` there, to its rounding.
    #[test]
    fn the_coast_time_is_when_the_coast_covers_the_move() {
        let mut rng = crate::TestRng::new(2619);
        let mut checked = 0;
        for _ in 0..20_000 {
            let ends = fixed_ends(&mut rng);
            let (v0, ve, dp, v_max, lim) = ends;
            let v = rng.range(-1., 1.) * v_max;
            let p = at_time(ends, at_time(ends, 0.).coast_time(v));
            if !(p.t_total > 0. && p.t_total < 1e6) {
                continue;
            }
            let q = 0.5 * (lim.g(v - v0) + lim.g(v - ve));
            let scale = (v * p.t_total).abs() + q.abs() + dp.abs();
            assert!((p.d(v) - dp).abs() <= 1e-14 * scale, "{p:?} at {v}");
            checked += 1;
        }
        assert!(checked > 5_000, "{checked}");
    }

    /// Between the ends of the gap [`feasible_gap`] finds past the
    /// candidate's stretch of feasible times no time is feasible, and
    /// just past its end one is: the next stretch begins there.
    #[test]
    fn a_gap_past_the_candidate_holds_no_feasible_time() {
        let (mut gaps, mut resumed) = (0, 0);
        each_candidate(2618, |rng, ends, c| {
            let (v0, ve, dp, v_max, lim) = ends;
            let Some((g0, g1)) = feasible_gap(v0, ve, dp, v_max, lim) else {
                return;
            };
            let at = |t| at_time(ends, t);
            gaps += 1;
            assert!(c.time <= g0 && g0 < g1, "{c:?} {g0} {g1}");
            let random = rng.range(0., 1.);
            for f in [1e-9, 1e-3, 0.25, 0.5, 0.75, 1. - 1e-3, 1. - 1e-9, random] {
                let t = g0 + f * (g1 - g0);
                assert!(
                    !at(t).feasible(),
                    "{v0} {ve} {dp} {v_max} {lim:?} {c:?} at {t}"
                );
            }
            if [1e-9, 1e-8, 1e-7]
                .iter()
                .any(|e| at(g1 * (1. + e)).feasible())
            {
                // (The gap's end is the next stretch's start less its
                // rounding and 1e-9 of it.)
                resumed += 1;
            }
        });
        // About one candidate in 13 has its stretch end in a gap (moving
        // ends); the next stretch begins within 1e-7 past every gap.
        assert!(gaps > 2_000 && resumed == gaps, "{gaps} {resumed}");
    }

    /// What the candidate shows feasible, the solve finds feasible: at
    /// times from the candidate's to a tenth past it, and at whole steps.
    #[test]
    fn what_the_candidate_shows_feasible_is() {
        let (mut tried, mut shown) = (0, 0);
        each_candidate(2614, |rng, (v0, ve, dp, v_max, lim), c| {
            let dt = [0.1, 0.01, 0.001][rng.below(3)];
            let times = [
                c.time * (1. + 10f64.powf(rng.range(-12., -1.))),
                (c.time / dt).ceil() * dt,
                c.time,
            ];
            for t in times {
                let p = Problem {
                    v0,
                    v_end: ve,
                    dp,
                    t_total: t,
                    v_max,
                    lim,
                };
                tried += 1;
                if c.shows_feasible(&p) {
                    shown += 1;
                    assert!(p.feasible(), "{p:?} {c:?}");
                }
            }
        });
        // It shows most of them.
        assert!(shown * 2 > tried, "{shown} of {tried}");
    }

    /// Below a side's bound no feasible motion coasts on that side: the
    /// solve's coast velocity, the lowest feasible, is not negative below
    /// the negative side's bound, and the mirrored move's (every velocity
    /// and the distance negated, whose motions are the original's
    /// mirrored) not negative below the positive side's.
    #[test]
    fn below_a_sides_bound_no_motion_coasts_on_that_side() {
        let mut checked = [0; 2];
        each_candidate(2615, |rng, (v0, ve, dp, v_max, lim), c| {
            for _ in 0..4 {
                let t = c.time * rng.range(0.999, 3.);
                for (side, sign) in [(1, 1.), (0, -1.)] {
                    let p = Problem {
                        v0: sign * v0,
                        v_end: sign * ve,
                        dp: sign * dp,
                        t_total: t,
                        v_max,
                        lim,
                    };
                    if t < c.sides_below[side] {
                        if let Some(r) = p.solve() {
                            checked[side] += 1;
                            assert!(r.v2 >= 0., "{p:?} {c:?} {r:?}");
                        }
                    }
                }
            }
        });
        assert!(checked[0] > 10_000 && checked[1] > 10_000, "{checked:?}");
    }

    /// Where the move is known to have one motion at `T`, the solve's,
    /// the lowest coast velocity that makes it, and the mirrored move's
    /// (the highest, mirrored) are that motion's, within its distance.
    #[test]
    fn a_unique_motion_is_the_lowest_and_the_highest() {
        let mut unique = 0;
        each_candidate(2616, |rng, (v0, ve, dp, v_max, lim), c| {
            let t = c.time * (1. + 10f64.powf(rng.range(-9., -0.5)));
            let at = |sign: f64| Problem {
                v0: sign * v0,
                v_end: sign * ve,
                dp: sign * dp,
                t_total: t,
                v_max,
                lim,
            };
            let Some((v, dv)) = c.unique_motion(&at(1.)) else {
                return;
            };
            unique += 1;
            let lowest = at(1.).solve().expect("a unique motion is feasible").v2;
            let highest = -at(-1.).solve().expect("so is its mirror").v2;
            assert!(
                (lowest - v).abs() <= dv && (highest - v).abs() <= dv,
                "{:?} {c:?} {v} {dv}: {lowest} {highest}",
                at(1.)
            );
        });
        assert!(unique > 15_000, "{unique}");
    }

    /// A speed limit far above the end velocities (`|v0|, |v_end| <= 1`,
    /// `|dp| <= 3`) changes no candidate: no motion coasts at `±v_max`
    /// (with no coast its regions cover far more than `dp`: `|P(±1e3)|`
    /// is `1e3` times regions of at least 8 s here, so `t2 < 0`), and `P`
    /// rises beyond the end velocities, so no root of `P = dp` lies beyond
    /// `±1e3`. The roots, the candidate and
    /// its bound are then the same under `v_max = 1e3` and `1e9` (a
    /// caller's "no speed limit"), to their rounding. The roots beyond the
    /// end velocities are found in brackets that reach `±v_max`: Newton's
    /// steps must stop by the root's own size, not the bracket's.
    #[test]
    fn a_far_speed_limit_changes_no_candidate() {
        let mut rng = crate::TestRng::new(2617);
        let (mut compared, mut differ) = (0, Vec::new());
        for _ in 0..4000 {
            let (_, _, _, _, lim) = fixed_ends(&mut rng);
            let v0 = if rng.chance(0.2) {
                0.
            } else {
                rng.range(-1., 1.)
            };
            let ve = if rng.chance(0.2) {
                0.
            } else {
                rng.range(-1., 1.)
            };
            let dp = rng.range(-3., 3.);
            let at = |v_max: f64| fixed_end_time(v0, ve, dp, v_max, lim);
            let (Some(near), Some(far)) = (at(1e3), at(1e9)) else {
                continue;
            };
            compared += 1;
            let close = |x: f64, y: f64| (x - y).abs() <= 1e-9 * x.abs().max(y.abs());
            if !close(near.time, far.time) || !close(near.infeasible_below, far.infeasible_below) {
                differ.push((v0, ve, dp, lim, near, far));
            }
        }
        assert!(compared > 3000, "{compared}");
        assert!(
            differ.is_empty(),
            "{} differ, first {:?}",
            differ.len(),
            differ[0]
        );
    }

    /// A creeping start (`v0` 1e-14 of `v_max`) back to where it started:
    /// the fastest motion coasts at a velocity of about that size, far
    /// below the bracket `[0, v_max]` its root is found in. A proven bound
    /// still holds: here `2.4e-6` is feasible (the solve makes the move),
    /// so the bound must not pass it.
    #[test]
    fn a_creeping_starts_bound_holds() {
        let p = problem(-1e-14, 0., 0., 2.4e-6);
        assert!(p.feasible());
        let c = fixed_end_time(-1e-14, 0., 0., 0.67, p.lim).unwrap();
        assert!(
            c.infeasible_below <= 2.4e-6 && c.sides_below[0] <= 2.4e-6,
            "{c:?}"
        );
    }
}
