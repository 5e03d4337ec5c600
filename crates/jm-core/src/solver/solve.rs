//! One axis at a given total time `T`: Tyler's three-region solve
//! (memo Steps 3–8) and the continuous profile `p(t)` (Step 10).
//!
//! The solve takes already-validated inputs (see `problem::validate`); it
//! only decides feasibility, and returns [`ErrorKind::Infeasible`] when the
//! axis cannot make the move in `T`.
//!
//! Layer 2 (the solver): uses the model only.

use crate::error::{Error, ErrorKind};
use crate::jerk::{self, RegionLimits};
use crate::problem::Move;
use crate::profile::Profile;
use std::f64::consts::PI;

/// The solved axis at time `T`: everything Tyler's algorithm computes, and what
/// [`Solution::position`] needs to evaluate the continuous profile. Its
/// values are read through [`Solution::regions`], [`Solution::durations`]
/// and the other accessors.
///
/// ```
/// use jm_core::{Move, Profile, Solution};
/// // 1-degree step from rest, TylerA at T = 4.5 s.
/// let s = Solution::solve(Profile::TylerA, &Move::new(0.0, 1.0, 0.67, 0.2), 0.0, 4.5).unwrap();
/// assert!((s.position(4.5) - 1.0).abs() < 1e-12);
/// let (a1, _, a3) = s.regions();
/// assert!((a1 - 0.2).abs() < 1e-15 && (a3 + 0.2).abs() < 1e-15);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Solution {
    /// The profile solved for.
    pub(crate) profile: Profile,
    /// Total time.
    pub(crate) t_total: f64,
    /// Start position and velocity.
    pub(crate) p0: f64,
    /// Start velocity.
    pub(crate) v0: f64,
    /// Target position at `T` (`pfp`: the moving target's position when `tf != 0`).
    pub(crate) pfp: f64,
    /// Target velocity at `T` (`vfp`).
    pub(crate) vfp: f64,
    /// The final acceleration the profile matches (TylerC's `af`, else 0).
    pub(crate) af: f64,
    /// Position change in the profile's frame (TylerC: the accelerated frame).
    pub(crate) dp: f64,
    /// Velocity change in the profile's frame.
    pub(crate) dv: f64,
    /// Normalised position change.
    pub(crate) x: f64,
    /// Normalised velocity change.
    pub(crate) y: f64,
    /// Region-1 mean acceleration (`e0 * am`).
    pub(crate) a1: f64,
    /// Region-2 velocity (TylerC: in the accelerated frame).
    pub(crate) v2: f64,
    /// Region-3 mean acceleration (`ef * am`).
    pub(crate) a3: f64,
    /// Duration of region 1.
    pub(crate) t1: f64,
    /// Duration of region 2.
    pub(crate) t2: f64,
    /// Duration of region 3.
    pub(crate) t3: f64,
}

/// The target at total time `T` (the target moving on at `vf`): `(pfp, vfp)`.
///
/// With `tf == 0` the target is `(pf, vf)` at `T`; otherwise it is the parabola
/// through `(pf, vf, af)` at `tf`, followed to `T`.
///
/// ```
/// assert_eq!(jm_core::solve::target(1.0, 0.5, 0.0, 0.0, 3.0), (1.0, 0.5));
/// assert_eq!(jm_core::solve::target(1.0, 0.5, 0.0, 1.0, 3.0), (2.0, 0.5));
/// ```
#[must_use]
pub fn target(pf: f64, vf: f64, af: f64, tf: f64, t_total: f64) -> (f64, f64) {
    if tf == 0. {
        (pf, vf)
    } else {
        let td = t_total - tf;
        (pf + vf * td + af * td * td / 2., vf + af * td)
    }
}

impl Solution {
    /// A solution of nothing (every value 0): a slot's content before it
    /// is solved into.
    pub(crate) const EMPTY: Solution = Solution {
        profile: Profile::TylerA,
        t_total: 0.,
        p0: 0.,
        v0: 0.,
        pfp: 0.,
        vfp: 0.,
        af: 0.,
        dp: 0.,
        dv: 0.,
        x: 0.,
        y: 0.,
        a1: 0.,
        v2: 0.,
        a3: 0.,
        t1: 0.,
        t2: 0.,
        t3: 0.,
    };

    /// The profile solved for.
    ///
    /// ```
    /// use jm_core::{Move, Profile, Solution};
    /// let s = Solution::solve(Profile::SvH3, &Move::new(0.0, 1.0, 0.67, 0.2), 0.0, 7.0)?;
    /// assert_eq!(s.profile(), Profile::SvH3);
    /// # Ok::<(), jm_core::Error>(())
    /// ```
    #[must_use]
    pub fn profile(&self) -> Profile {
        self.profile
    }

    /// The total time `T`.
    ///
    /// ```
    /// use jm_core::{Move, Profile, Solution};
    /// let s = Solution::solve(Profile::TylerA, &Move::new(0.0, 1.0, 0.67, 0.2), 0.0, 4.5)?;
    /// assert_eq!(s.t_total(), 4.5);
    /// # Ok::<(), jm_core::Error>(())
    /// ```
    #[must_use]
    pub fn t_total(&self) -> f64 {
        self.t_total
    }

    /// The start: position and velocity `(p0, v0)`.
    ///
    /// ```
    /// use jm_core::{Move, Profile, Solution};
    /// let m = Move::new(2.0, 3.0, 0.67, 0.2).velocities(0.1, 0.0);
    /// assert_eq!(Solution::solve(Profile::TylerA, &m, 0.0, 6.0)?.start(), (2.0, 0.1));
    /// # Ok::<(), jm_core::Error>(())
    /// ```
    #[must_use]
    pub fn start(&self) -> (f64, f64) {
        (self.p0, self.v0)
    }

    /// The target at `T`: position and velocity `(pfp, vfp)`, the moving
    /// target's where `tf != 0` ([`target`]).
    ///
    /// ```
    /// use jm_core::{Move, Profile, Solution};
    /// // A target at 1 at tf = 2 s moving at 0.01: at T = 6 s it is at 1.04.
    /// let m = Move::new(0.0, 1.0, 0.67, 0.2).velocities(0.0, 0.01);
    /// let (pfp, vfp) = Solution::solve(Profile::TylerA, &m, 2.0, 6.0)?.end();
    /// assert!((pfp - 1.04).abs() < 1e-15 && vfp == 0.01);
    /// # Ok::<(), jm_core::Error>(())
    /// ```
    #[must_use]
    pub fn end(&self) -> (f64, f64) {
        (self.pfp, self.vfp)
    }

    /// The final acceleration the profile matches: TylerC's `af`, else 0.
    ///
    /// ```
    /// use jm_core::{Move, Profile, Solution};
    /// let m = Move::new(0.0, 1.0, 0.67, 0.2).final_accel(0.015);
    /// assert_eq!(Solution::solve(Profile::TylerC, &m, 0.0, 7.0)?.final_accel(), 0.015);
    /// # Ok::<(), jm_core::Error>(())
    /// ```
    #[must_use]
    pub fn final_accel(&self) -> f64 {
        self.af
    }

    /// The position and velocity changes in the profile's frame (TylerC:
    /// the target's accelerated frame), `(dp, dv)` (Step 3).
    ///
    /// ```
    /// use jm_core::{Move, Profile, Solution};
    /// let m = Move::new(0.0, 1.0, 0.67, 0.2).velocities(0.1, 0.0);
    /// assert_eq!(Solution::solve(Profile::TylerA, &m, 0.0, 6.0)?.change(), (1.0, -0.1));
    /// # Ok::<(), jm_core::Error>(())
    /// ```
    #[must_use]
    pub fn change(&self) -> (f64, f64) {
        (self.dp, self.dv)
    }

    /// Tyler's normalised coordinates `(x, y)` (Step 5), where the region
    /// test of Figure 1 is made.
    ///
    /// ```
    /// use jm_core::{Move, Profile, Solution};
    /// // From rest to rest: y = 0, and x = dp/(am T²) = 1/(0.2*25).
    /// let (x, y) = Solution::solve(Profile::TylerA, &Move::new(0.0, 1.0, 0.67, 0.2), 0.0, 5.0)?.normalised();
    /// assert!((x - 0.2).abs() < 1e-15 && y == 0.0);
    /// # Ok::<(), jm_core::Error>(())
    /// ```
    #[must_use]
    pub fn normalised(&self) -> (f64, f64) {
        (self.x, self.y)
    }

    /// The three regions: region 1's mean acceleration `a1`, region 2's
    /// velocity `v2` (TylerC: in the accelerated frame) and region 3's mean
    /// acceleration `a3`.
    ///
    /// ```
    /// use jm_core::{Move, Profile, Solution};
    /// let (a1, v2, a3) = Solution::solve(Profile::TylerA, &Move::new(0.0, 1.0, 0.67, 0.2), 0.0, 5.0)?.regions();
    /// assert_eq!((a1, a3), (0.2, -0.2));
    /// assert!(v2 > 0.0 && v2 < 0.67);
    /// # Ok::<(), jm_core::Error>(())
    /// ```
    #[must_use]
    pub fn regions(&self) -> (f64, f64, f64) {
        (self.a1, self.v2, self.a3)
    }

    /// The durations of the three regions, `[t1, t2, t3]`, which sum to `T`.
    ///
    /// ```
    /// use jm_core::{Move, Profile, Solution};
    /// let [t1, t2, t3] = Solution::solve(Profile::TylerA, &Move::new(0.0, 1.0, 0.67, 0.2), 0.0, 5.0)?.durations();
    /// assert!((t1 + t2 + t3 - 5.0).abs() < 1e-12 && t1 == t3);
    /// # Ok::<(), jm_core::Error>(())
    /// ```
    #[must_use]
    pub fn durations(&self) -> [f64; 3] {
        [self.t1, self.t2, self.t3]
    }
}

/// Steps 3–8 up to the region-2 velocity, shared by the trial and the solve.
///
/// Tyler's normalised test is multiplied through by `S² = (am*T)² > 0`, so
/// it needs no division: with `X = x*S² = am*(dp - v0*T)` and `Y = y*S = dv`,
/// Figure 1's boundary is `Q_up = S² + 2YS - Y² - 4X >= 0` and
/// `Q_lo = S² - 2YS - Y² + 4X >= 0`, the regions of eq. (10) keep their form
/// (`y*y/2 <= x` becomes `Y²/2 <= X`, and so on), and in the two opposite-sign
/// regions `S²*ww` is `Q_up` or `Q_lo` itself. The trial and the solve run
/// this same code, so they never disagree at the boundary.
///
/// Two things keep it exact over the whole numeric domain:
///
/// - **Scaled by a power of two.** `S`, `Y` and `X` are computed in units
///   of `k`, a power of two with `S/k` near `2^250` (`X` in units of `k²`).
///   Multiplying by a power of two is exact, so every comparison and every
///   rounding is the unscaled formula's; but nothing overflows (`S²` and
///   `X` reach `1e316` for inputs of `1e100` over `2^53` steps) and
///   nothing is lost in the subnormals (`x` reaches `1e-430`, a tiny move
///   over a huge `T`), anywhere in the numeric domain.
/// - **Step 8 without cancellation.** In the opposite-sign regions the
///   memo's `y2 = (y*ef - 1 + sqrt(ww))/(ef - e0)` subtracts two numbers
///   close to 1 whenever the move is small beside what the axis could do in
///   `T` (`a_max*T` much larger than `v_max`, a long specified time, a tiny
///   move): at `x = 1e-20` it returns 0, a motion that never leaves `p0`.
///   Multiplied by its conjugate it is a quotient of positive terms
///   ([`Step8`]), exact to a few ulps at any size. And `v2` itself is not
///   taken as `v0 + S*y2`, which loses a slow coast beside a fast start
///   (`|v2| << |v0|`, over a long `T`), but solved for directly, as are the
///   two velocity changes `v2 - v0` and `v_end - v2` that set `t1` and `t3`.
#[derive(Debug, Clone, Copy)]
struct Frame {
    pfp: f64,
    vfp: f64,
    af: f64,
    dp: f64,
    dv: f64,
    /// Region 1's velocity change `v2 - v0` (`y2*S`).
    u1: f64,
    /// Region 3's velocity change `v_end - v2` (in the profile's frame).
    u3: f64,
    /// Tyler's normalised coordinates `x`, `y` (Step 5).
    x: f64,
    y: f64,
    a1: f64,
    a3: f64,
    v2: f64,
}

/// A feasible trial's frame at `t_total`, kept by
/// [`Solution::trial_keeping`].
#[derive(Debug, Clone, Copy)]
pub(crate) struct Kept {
    t_total: f64,
    frame: Frame,
}

impl Kept {
    /// The solution at `t_total` of the move the trial was made on (which
    /// starts at `start`, its `(p0, v0)`), if this trial was at that
    /// time: bit for bit [`Solution::solve`]'s.
    #[inline(always)]
    pub(crate) fn solution(
        &self,
        profile: Profile,
        start: (f64, f64),
        t_total: f64,
    ) -> Option<Result<Solution, Error>> {
        (self.t_total == t_total).then(|| Solution::of_frame(profile, start, t_total, &self.frame))
    }
}

/// The exponent of `S/k` (see [`Frame`]): `S'² = 2^500 ≈ 3e150` leaves
/// room for `x` from `1e-430` to `1e150` without underflow or overflow.
const SCALE_EXP: u64 = 250;

/// `(1/k, k)` for `k` the power of two with `2^250 k <= s < 2^251 k`, or
/// `None` where `s` is too small for that (below `1e-230`, far outside the
/// numeric domain, where `s >= 4e-201`).
#[inline(always)]
fn pow2_scale(s: f64) -> Option<(f64, f64)> {
    let e = (s.to_bits() >> 52) & 0x7ff;
    if e <= SCALE_EXP || e == 0x7ff {
        return None;
    }
    let ek = e - SCALE_EXP;
    Some((f64::from_bits((2046 - ek) << 52), f64::from_bits(ek << 52)))
}

/// Step 8's three velocities, each from a formula without cancellation,
/// in units of `k` (see [`Frame`]).
///
/// With `v_end = v0 + dv`, region 1 changes the velocity by `u1 = v2 - v0`
/// at `e0*am` and region 3 by `u3 = v_end - v2` at `ef*am`, and the move is
/// `dp = (v0 + v2)/2 t1 + v2 t2 + (v2 + v_end)/2 t3`. Solved for `v2`:
///
/// - same signs (`e0 = ef = e`), a linear equation:
///   `v2 = (2e*am*dp - dv*(v0 + v_end)) / (2(e*S - dv))`, and `u1` is the
///   memo's `(Y²e - 2X)/(2(Ye - S))`;
/// - opposite signs (`e0 = -ef = σ`), a quadratic whose discriminant is
///   Tyler's `Q = S²*ww`; its root, `v2 = σ(B - sqrt(Q))/2` with
///   `B = S + σ(v0 + v_end)`, is multiplied by its conjugate where `B > 0`,
///   `v2 = σ(v0² + v_end² + 2σ*am*dp) / (B + sqrt(Q))`, and
///   likewise `u1 = σ(Y² + 2σX) / (S + σY + sqrt(Q))`: quotients of terms
///   that do not cancel on the region's own side of its boundary (the
///   memo's `(Y*ef - S + sqrt(Q))/(ef - e0)` is the same number).
///
/// `u3` is `u1` of the same move run backwards in time (from `-v_end` to
/// `-v0`, region 3 first), so it needs no difference either.
struct Step8 {
    /// `S` and `Y = dv` (units of `k`).
    s: f64,
    ys: f64,
    /// `X = am*(dp - v0*T)` (units of `k²`).
    xs: f64,
    /// For `v2` solved directly: `am*dp` (units of `k²`), `v0` and `v_end`
    /// (units of `k`). `None` where `|v0|` or `|v_end|` is above `2S`:
    /// then `|v2| > |v0|/2` (a velocity change is at most `S`), and
    /// `v0 + u1` loses nothing.
    direct: Option<(f64, f64, f64)>,
}

/// `v` kept between `a` and `b` (either order); not a number stays so, for
/// the checks after it to refuse.
#[inline(always)]
fn between(v: f64, a: f64, b: f64) -> f64 {
    if v.is_nan() {
        return v;
    }
    v.max(a.min(b)).min(a.max(b))
}

impl Step8 {
    /// `(u1, u3, v2)` in units of `k` for region signs `(e0, ef)` (`v2`:
    /// `None` where `v0 + u1` is exact enough; see `direct`); `q` is `Q_up`
    /// in region 3 and `Q_lo` in region 4.
    #[inline(always)]
    fn solve(&self, e0: f64, ef: f64, q: f64) -> (f64, f64, Option<f64>) {
        let Step8 { s, ys, xs, direct } = *self;
        if e0 == ef {
            // Both regions change the velocity the same way, by Y in all, so
            // v2 lies between v0 and v_end. Near the corners of Figure 1
            // (|y| -> 1, |x| -> 1/2: the whole of T at full acceleration)
            // the denominator vanishes and the split between the regions is
            // ill-conditioned: any split is nearly the same motion (t2 ->
            // 0), but three separately rounded quotients would disagree and
            // make the velocity jump between the regions. So one quantity is
            // solved for, kept between the ends, and the others follow from
            // it: v2 where it is solved directly, else u1; u1 + u3 = Y.
            let e = ef;
            let den = 2. * (ys * e - s);
            match direct {
                Some((am_dp, v0, v_end)) => {
                    let v2 = between((2. * am_dp - e * ys * (v0 + v_end)) / -den, v0, v_end);
                    (v2 - v0, v_end - v2, Some(v2))
                }
                None => {
                    let u1 = between((ys * ys * e - 2. * xs) / den, 0., ys);
                    (u1, ys - u1, None)
                }
            }
        } else {
            let sig = e0;
            // The backward move's X, am*(v_end*T - dp) = S*Y - X.
            let xs_back = s * ys - xs;
            let root = q.sqrt();
            // Each denominator is positive on the feasible area; it is 0
            // only at a corner of it, where its numerator is 0 too.
            let ratio = |num: f64, den: f64| if den > 0. { num / den } else { 0. };
            (
                ratio(sig * (ys * ys + 2. * sig * xs), s + sig * ys + root),
                ratio(-sig * (ys * ys - 2. * sig * xs_back), s - sig * ys + root),
                // v2 is the smaller root of its quadratic (so that t2 >= 0),
                // (B - sqrt(Q))/2 with B = S + σ(v0 + v_end): by the
                // conjugate where B >= 0, directly where B < 0 (then nothing
                // cancels either).
                direct.and_then(|(am_dp, v0, v_end)| {
                    let b = s + sig * (v0 + v_end);
                    if b < 0. {
                        return Some(sig * 0.5 * (b - root));
                    }
                    // The conjugate's numerator rounds by about its largest
                    // term, and its quotient by that over B + sqrt(Q). Next
                    // to the corner where both B and Q vanish (a turn at
                    // full acceleration to a coast at about 0, then the
                    // rest of T at full acceleration) that is far more than
                    // v0 + u1 loses: its own rounding, and u1's, whose
                    // denominator stays large there. The smaller of the two
                    // errors wins; with v0 = 0 the two formulas are the
                    // same one.
                    let den = b + root;
                    let den_u1 = s + sig * ys + root;
                    let big = (v0 * v0).max(v_end * v_end).max((2. * am_dp).abs());
                    let big_u1 = (ys * ys).max((2. * xs).abs());
                    (big * den_u1 <= (v0.abs() * den_u1 + big_u1) * den)
                        .then(|| sig * ratio(v0 * v0 + v_end * v_end + 2. * sig * am_dp, den))
                }),
            )
        }
    }
}

impl Frame {
    /// Inlined: the search's confirming trials read only whether it
    /// succeeds, and inlined the unread fields are never stored.
    #[inline(always)]
    fn new(profile: Profile, mv: &Move, tf: f64, t_total: f64) -> Result<Frame, Error> {
        let big_t = t_total;
        // Step 3: position and velocity change (TylerC: in the target's
        // accelerated frame [Tyl94 p.151]).
        let (pfp, vfp) = target(mv.pf, mv.vf, mv.af, tf, big_t);
        let af = if profile.accelerated_frame() {
            mv.af
        } else {
            0.
        };
        let mut dp = pfp - mv.p0;
        let mut dv = vfp - mv.v0;
        if profile.accelerated_frame() {
            dp -= af * big_t * big_t / 2.;
            dv -= af * big_t;
        }
        // Step 4: mean acceleration.
        let am = profile.mean_accel(mv.a_max, mv.af);
        // Step 5: normalised coordinates, scaled by S and S² (and all three
        // by the power of two k <= S, exactly: see the type's docs).
        let s_full = am * big_t;
        let Some((inv_k, k)) = pow2_scale(s_full) else {
            return Err(Error::infeasible(t_total));
        };
        let s = s_full * inv_k;
        let am_k = am * inv_k;
        // X = am*(dp - v0 T)/k², scaled in this order so that no factor
        // leaves the range of doubles anywhere in the domain.
        let xs = (dp - mv.v0 * big_t) * inv_k * am_k;
        let ys = dv * inv_k;
        // Step 6: Figure 1's outer boundary.
        let q_up = s * s + 2. * ys * s - ys * ys - 4. * xs;
        let q_lo = s * s - 2. * ys * s - ys * ys + 4. * xs;
        if !(q_up >= 0. && q_lo >= 0.) {
            return Err(Error::infeasible(t_total));
        }
        // Step 7: which of four regions (Tyler's eq. 10 as corrected).
        let h = ys * ys / 2.;
        let (e0, ef) = if (ys <= 0.) && (ys * s + h <= xs) && (xs <= -h) {
            (-1., -1.)
        } else if (ys > 0.) && (h <= xs) && (xs <= ys * s - h) {
            (1., 1.)
        } else if ((ys > 0.) && (xs > ys * s - h)) || ((ys <= 0.) && (xs > -h)) {
            (1., -1.)
        } else if ((ys > 0.) && (xs < h)) || ((ys <= 0.) && (xs < ys * s + h)) {
            (-1., 1.)
        } else {
            return Err(Error::new(ErrorKind::Impossible));
        };
        // Step 8: accelerations, the region-2 velocity and the two
        // velocity changes.
        let v_end = mv.v0 + dv;
        let near = |v: f64| v.abs() <= 2. * s_full;
        let step8 = Step8 {
            s,
            ys,
            xs,
            direct: (near(mv.v0) && near(v_end)).then_some((
                dp * inv_k * am_k,
                mv.v0 * inv_k,
                v_end * inv_k,
            )),
        };
        let (u1, u3, v2) = step8.solve(e0, ef, if e0 > ef { q_up } else { q_lo });
        let (u1, u3) = (u1 * k, u3 * k);
        let v2 = v2.map_or(mv.v0 + u1, |v2| v2 * k);
        // The region-2 velocity, and (not in the 1999 listing) the moving
        // target's own velocity at T: the profile's velocity is monotone in
        // each region, so with |v0| <= v_max these bound it everywhere.
        if !(v2.abs() <= mv.v_max && vfp.abs() <= mv.v_max) {
            return Err(Error::infeasible(t_total));
        }
        Ok(Frame {
            pfp,
            vfp,
            af,
            dp,
            dv,
            u1,
            u3,
            x: xs / (s * s),
            y: ys / s,
            a1: e0 * am,
            a3: ef * am,
            v2,
        })
    }
}

impl Solution {
    /// Solves one axis for total time `t_total` (memo Steps 3–8).
    ///
    /// Returns [`ErrorKind::Infeasible`] when `(x, y)` is outside the feasible area of
    /// Figure 1, when the region-2 velocity passes `v_max`, when `t2 < 0`, or
    /// (TylerC) when the real velocity passes `v_max` anywhere in the motion.
    /// The caller validates the inputs first.
    ///
    /// Two checks go beyond the 1999 listing, so that every trajectory keeps
    /// `|v| <= v_max`: a moving target whose velocity at `T` (`vfp`) is above
    /// `v_max` is infeasible (memo footnote 5 names the case), and so is a
    /// TylerC motion whose real velocity passes `v_max` (the memo's prose on TylerC). A `t2`
    /// that is negative only by rounding (within `1e-12*T` of zero, where the
    /// exact value is zero) is taken as zero, so that the time the search
    /// finds can always be built; the shared arithmetic (Tyler's test scaled by `(am*T)²`, free of
    /// divisions) is documented in the source of `Frame`.
    ///
    /// ```
    /// use jm_core::{ErrorKind, Move, Profile, Solution};
    /// let m = Move::new(0.0, 1.0, 0.67, 0.2);
    /// let e = Solution::solve(Profile::TylerA, &m, 0.0, 4.4).unwrap_err();
    /// assert_eq!((e.kind(), e.value()), (ErrorKind::Infeasible, Some(4.4)));
    /// ```
    pub fn solve(profile: Profile, mv: &Move, tf: f64, t_total: f64) -> Result<Solution, Error> {
        match mv.j_max {
            None => Solution::solve_plain(profile, mv, tf, t_total),
            Some(j_max) => Solution::solve_limited(profile, mv, tf, t_total, j_max)?
                .within_real_speed(profile, mv.v_max, t_total),
        }
    }

    /// `self`, unless it is TylerC's and its real velocity passes `v_max`
    /// (the memo's prose on TylerC): then infeasible at `t_total`.
    /// (`profile` is its own, given where the caller has it as a constant.)
    #[inline(always)]
    fn within_real_speed(
        self,
        profile: Profile,
        v_max: f64,
        t_total: f64,
    ) -> Result<Solution, Error> {
        if profile.accelerated_frame() && self.peak_real_speed() > v_max {
            return Err(Error::infeasible(t_total));
        }
        Ok(self)
    }

    /// [`Solution::solve`] of a move without a jerk limit (its `j_max`
    /// not read), inlined: where the profile is a constant, its branches
    /// are gone.
    #[inline(always)]
    pub(crate) fn solve_plain(
        profile: Profile,
        mv: &Move,
        tf: f64,
        t_total: f64,
    ) -> Result<Solution, Error> {
        Solution::solve_frame(profile, mv, tf, t_total)?
            .within_real_speed(profile, mv.v_max, t_total)
    }

    /// Trial (the memo's `jmTrial` mode): is the axis feasible at `t_total`?
    ///
    /// It runs Steps 3–8 up to the region-2 velocity and its checks (and, for
    /// TylerC, the real-velocity check), as the memo's trial does, without
    /// the region times. The search calls it; it builds nothing.
    ///
    /// ```
    /// use jm_core::{Move, Profile, Solution};
    /// let m = Move::new(0.0, 1.0, 0.67, 0.2);
    /// assert_eq!(Solution::trial(Profile::TylerA, &m, 0.0, 4.5), Ok(true));
    /// assert_eq!(Solution::trial(Profile::TylerA, &m, 0.0, 4.4), Ok(false));
    /// ```
    #[inline(always)]
    pub fn trial(profile: Profile, mv: &Move, tf: f64, t_total: f64) -> Result<bool, Error> {
        let outcome = if profile.accelerated_frame() {
            Solution::solve(profile, mv, tf, t_total).map(|_| ())
        } else if let Some(j_max) = mv.j_max {
            Solution::limited_feasible(profile, mv, tf, t_total, j_max)
        } else {
            Frame::new(profile, mv, tf, t_total).map(|_| ())
        };
        match outcome {
            Ok(()) => Ok(true),
            Err(e) if e.kind() == ErrorKind::Infeasible => Ok(false),
            Err(e) => Err(e),
        }
    }

    /// Whether Steps 3–8 succeed without TylerC's real-velocity check (the
    /// polynomial part of the trial, which the solver's `closed` analyses).
    pub(crate) fn frame_feasible(profile: Profile, mv: &Move, tf: f64, t_total: f64) -> bool {
        Frame::new(profile, mv, tf, t_total).is_ok()
    }

    /// Whether [`Solution::solve_limited`] succeeds (for a profile without
    /// TylerC's real-velocity check), without solving for the regions.
    fn limited_feasible(
        profile: Profile,
        mv: &Move,
        tf: f64,
        t_total: f64,
        j_max: f64,
    ) -> Result<(), Error> {
        let problem = Solution::limited_problem(profile, mv, tf, t_total, j_max)?;
        if problem.1.feasible() {
            Ok(())
        } else {
            Err(Error::infeasible(t_total))
        }
    }

    /// The jerk-limited problem at `T` in the profile's frame, with the
    /// target `(pfp, vfp)` and the frame's `af`; infeasible where the
    /// target's own velocity at `T` passes `v_max`.
    #[allow(clippy::type_complexity)]
    fn limited_problem(
        profile: Profile,
        mv: &Move,
        tf: f64,
        t_total: f64,
        j_max: f64,
    ) -> Result<((f64, f64, f64), jerk::Problem), Error> {
        if !profile.smooth() {
            return Err(Error::new(ErrorKind::JerkUnbounded));
        }
        let big_t = t_total;
        let (pfp, vfp) = target(mv.pf, mv.vf, mv.af, tf, big_t);
        let af = if profile.accelerated_frame() {
            mv.af
        } else {
            0.
        };
        let (dp, dv) = (
            pfp - mv.p0 - af * big_t * big_t / 2.,
            vfp - mv.v0 - af * big_t,
        );
        if !(vfp.abs() <= mv.v_max && big_t > 0.) {
            return Err(Error::infeasible(t_total));
        }
        let problem = jerk::Problem {
            v0: mv.v0,
            v_end: mv.v0 + dv,
            dp,
            t_total: big_t,
            v_max: mv.v_max,
            lim: RegionLimits::of(profile, mv, j_max),
        };
        Ok(((pfp, vfp, af), problem))
    }

    /// Steps 3–8 under a jerk limit, without TylerC's real-velocity check:
    /// the memo's three regions, each as short as `a_m` and `j_max` let it
    /// be (the solver's `jerk` module).
    fn solve_limited(
        profile: Profile,
        mv: &Move,
        tf: f64,
        t_total: f64,
        j_max: f64,
    ) -> Result<Solution, Error> {
        if !profile.smooth() {
            return Err(Error::new(ErrorKind::JerkUnbounded));
        }
        // Where the memo's own motion keeps the limit, it is the answer
        // (each of its regions is then as short as a_m lets it be, which
        // is the rule below), bit for bit.
        if let Ok(s) = Solution::solve_frame(profile, mv, tf, t_total) {
            if s.peak_jerk() <= j_max {
                return Ok(s);
            }
        }
        let (target, problem) = Solution::limited_problem(profile, mv, tf, t_total, j_max)?;
        let r = problem.solve().ok_or(Error::infeasible(t_total))?;
        Solution::of_regions(profile, mv, (target, problem), r)
    }

    /// The jerk-limited motion at `T` that coasts at `v2` (the move's only
    /// one, [`crate::jerk::Candidate::unique_motion`]), as the solve builds
    /// its own.
    pub(crate) fn limited_at(
        profile: Profile,
        mv: &Move,
        t_total: f64,
        j_max: f64,
        v2: f64,
    ) -> Result<Solution, Error> {
        let (target, problem) = Solution::limited_problem(profile, mv, 0., t_total, j_max)?;
        let r = problem.regions(v2);
        Solution::of_regions(profile, mv, (target, problem), r)
    }

    /// The solution of the jerk-limited `problem` (with its target and
    /// frame's `af`) whose regions are `r`.
    fn of_regions(
        profile: Profile,
        mv: &Move,
        ((pfp, vfp, af), problem): ((f64, f64, f64), jerk::Problem),
        r: jerk::Regions,
    ) -> Result<Solution, Error> {
        let (big_t, dp) = (problem.t_total, problem.dp);
        let t_total = big_t;
        let dv = problem.v_end - mv.v0;
        let am = problem.lim.am();
        let mut t2 = big_t - r.t1 - r.t3;
        // As the memo's: a t2 negative only by rounding is 0.
        if t2 < 0. && t2 >= -1e-12 * big_t {
            t2 = 0.;
        }
        if !(t2 >= 0.) {
            return Err(Error::infeasible(t_total));
        }
        let mean = |u: f64, t: f64| if t > 0. { u / t } else { 0. };
        Ok(Solution {
            profile,
            t_total: big_t,
            p0: mv.p0,
            v0: mv.v0,
            pfp,
            vfp,
            af,
            dp,
            dv,
            x: (dp - mv.v0 * big_t) / (am * big_t * big_t),
            y: dv / (am * big_t),
            a1: mean(r.u1, r.t1),
            v2: r.v2,
            a3: mean(r.u3, r.t3),
            t1: r.t1,
            t2,
            t3: r.t3,
        })
    }

    /// Steps 3–8 without TylerC's real-velocity check.
    #[inline(always)]
    fn solve_frame(profile: Profile, mv: &Move, tf: f64, t_total: f64) -> Result<Solution, Error> {
        let f = Frame::new(profile, mv, tf, t_total)?;
        Solution::of_frame(profile, (mv.p0, mv.v0), t_total, &f)
    }

    /// The memo's trial at `t_total` ([`Solution::trial`]) of a move
    /// without a jerk limit, on a profile without TylerC's real-velocity
    /// check, that keeps what it found where it is feasible: the plan at
    /// the time the search settles on is then built from its last
    /// feasible trial ([`Kept::solution`]), not solved again.
    #[inline(always)]
    pub(crate) fn trial_keeping(
        profile: Profile,
        mv: &Move,
        tf: f64,
        t_total: f64,
        kept: &mut Option<Kept>,
    ) -> Result<bool, Error> {
        if profile.accelerated_frame() || mv.j_max.is_some() {
            return Solution::trial(profile, mv, tf, t_total);
        }
        match Frame::new(profile, mv, tf, t_total) {
            Ok(frame) => {
                *kept = Some(Kept { t_total, frame });
                Ok(true)
            }
            Err(e) if e.kind() == ErrorKind::Infeasible => Ok(false),
            Err(e) => Err(e),
        }
    }

    /// The solution from a solved frame (Steps 3–8 done): the region times.
    #[inline(always)]
    fn of_frame(
        profile: Profile,
        (p0, v0): (f64, f64),
        t_total: f64,
        f: &Frame,
    ) -> Result<Solution, Error> {
        let big_t = t_total;
        // From the velocity changes themselves, not from v2 - v0 (which
        // loses them beside a large v0).
        let t1 = f.u1 / f.a1;
        let t3 = f.u3 / f.a3;
        let mut t2 = big_t - t1 - t3;
        // In exact arithmetic t2 is T*sqrt(ww) or T*(1 -/+ y), never negative
        // for a feasible point; a negative value within rounding of zero is
        // that zero (so the search's answer can always be built).
        if t2 < 0. && t2 >= -1e-12 * big_t {
            t2 = 0.;
        }
        if !(t2 >= 0.) {
            return Err(Error::infeasible(t_total));
        }
        Ok(Solution {
            profile,
            t_total: big_t,
            p0,
            v0,
            pfp: f.pfp,
            vfp: f.vfp,
            af: f.af,
            dp: f.dp,
            dv: f.dv,
            x: f.x,
            y: f.y,
            a1: f.a1,
            v2: f.v2,
            a3: f.a3,
            t1,
            t2,
            t3,
        })
    }

    /// The largest real `|v|` over `[0, T]`: at the region boundaries, at the
    /// ends, and where the real acceleration `a*(1 - cos) + af` vanishes inside
    /// regions 1 and 3. Exact for TylerB/TylerC, whose shapes are a raised
    /// cosine; for other profiles (`af = 0`, or TylerAC's constant shape) it
    /// is the boundary maximum, which is exact too since their velocity is
    /// monotone in each region.
    ///
    /// Each velocity comes from its region's own formula at the region's own
    /// time (`s` into region 1, `s` back from `T` in region 3), never from
    /// an absolute time: `T - (t1 + t2)` loses a short region 3 beside a long
    /// `T`, and the shape's rate read past its region's end is not the
    /// motion's.
    fn peak_real_speed(&self) -> f64 {
        let p = self.profile;
        let (t1, t3, big_t, af) = (self.t1, self.t3, self.t_total, self.af);
        let v_end = self.v0 + self.dv;
        let region_1 = |s: f64| self.v0 + self.a1 * p.shape_rate(s, t1) + af * s;
        let region_3 = |s: f64| v_end - self.a3 * p.shape_rate(s, t3) + af * (big_t - s);
        // The ends and the coast's two ends (v2 plus the frame's af t).
        let mut peak = self
            .v0
            .abs()
            .max(self.vfp.abs())
            .max((self.v2 + af * t1).abs())
            .max((self.v2 + af * (big_t - t3)).abs());
        for (a, tr, from_end) in [(self.a1, t1, false), (self.a3, t3, true)] {
            let c = 1. + af / a;
            if tr > 0. && c.abs() < 1. {
                let s1 = tr / (2. * PI) * c.acos();
                for s in [s1, tr - s1] {
                    let v = if from_end { region_3(s) } else { region_1(s) };
                    peak = peak.max(v.abs());
                }
            }
        }
        peak
    }

    /// Start of region 3 (`t1 + t2`).
    fn t12(&self) -> f64 {
        self.t1 + self.t2
    }

    /// The position and velocity that region 3's mirrored formula runs back
    /// from: the target itself, or (TylerC) the target in the accelerated frame.
    fn frame_end(&self) -> (f64, f64) {
        if self.profile.accelerated_frame() {
            (self.p0 + self.dp, self.v0 + self.dv)
        } else {
            (self.pfp, self.vfp)
        }
    }

    /// The continuous position `p(t)` (memo Step 10), with the before-start
    /// and after-end extrapolations.
    ///
    /// ```
    /// use jm_core::{Move, Profile, Solution};
    /// let s = Solution::solve(Profile::SvH3, &Move::new(0.0, 1.0, 0.67, 0.2), 0.0, 7.0).unwrap();
    /// assert_eq!(s.position(-1.0), 0.0);
    /// assert!((s.position(8.0) - 1.0).abs() < 1e-12);
    /// ```
    #[must_use]
    pub fn position(&self, t: f64) -> f64 {
        let p = self.profile;
        if t < 0. {
            self.p0 + self.v0 * t
        } else if t < self.t1 {
            self.position_1(t, p.shape(t, self.t1))
        } else if t < self.t12() {
            self.position_2(t)
        } else if t < self.t_total {
            self.position_3(t, p.shape(self.t_total - t, self.t3))
        } else {
            let tmt = t - self.t_total;
            self.pfp + self.vfp * tmt + 0.5 * self.af * tmt * tmt
        }
    }

    /// `p(t + tau) - p(t)` for `tau >= 0`, summed region by region from
    /// local rises ([`Profile::shape_rise`]), never by differencing absolute
    /// positions: accurate relative to the rise itself, whatever `p0` is.
    ///
    /// ```
    /// use jm_core::{Move, Profile, Solution};
    /// // A 1-unit move near 0, and the same move at an encoder count of 1e10:
    /// // the rises are the same, bit for bit.
    /// let near = Solution::solve(Profile::TylerB, &Move::new(0.0, 1.0, 0.67, 0.2), 0.0, 6.4).unwrap();
    /// let far = Solution::solve(Profile::TylerB, &Move::new(1e10, 1e10 + 1.0, 0.67, 0.2), 0.0, 6.4).unwrap();
    /// assert_eq!(near.rise(1.0, 1e-3), far.rise(1.0, 1e-3));
    /// assert!((near.rise(1.0, 1e-3) - (near.position(1.001) - near.position(1.0))).abs() < 1e-15);
    /// ```
    #[must_use]
    pub fn rise(&self, t: f64, tau: f64) -> f64 {
        let p = self.profile;
        let (t1, t3, big_t) = (self.t1, self.t3, self.t_total);
        // The pieces' lengths add up to `tau` itself, not to `fl(t + tau) - t`:
        // far from t = 0 the two differ by an ulp of t, which the fit's
        // `(d_e - 2 d_h)/dt²` would magnify.
        //
        // Region 3 and the time after the end are measured back from T
        // (`d0`, `d1`: from the step's start and end to T, exact near T):
        // a region 3 shorter than an ulp of T (a fast end velocity met in
        // an instant of a long move) still contributes its whole rise,
        // which `T - (t1 + t2)` would lose.
        let d0 = big_t - t;
        let d1 = d0 - tau;
        if d1 >= 0. && d0 <= t3 {
            // Wholly inside region 3: one piece of length tau, centred
            // tau/2 before d0.
            let fr = p.shape_rise_by(tau, d0 - 0.5 * tau, t3);
            return self.rise_3(tau, t + 0.5 * tau, fr);
        }
        let mut sum = 0.;
        let after = if d1 < 0. { (-d1).min(tau) } else { 0. };
        if after > 0. {
            let start = (-d0).max(0.);
            sum += self.vfp * after + self.af * after * (start + 0.5 * after);
        }
        let (lo3, hi3) = (d1.max(0.), d0.min(t3));
        let len3 = if hi3 > lo3 { hi3 - lo3 } else { 0. };
        if len3 > 0. {
            let mid_back = lo3 + 0.5 * len3;
            let fr = p.shape_rise_by(len3, mid_back, t3);
            sum += self.rise_3(len3, big_t - mid_back, fr);
        }
        // The rest lies before region 3: before the start, region 1, and
        // the coast.
        let mut left = if len3 == 0. && after == 0. {
            tau
        } else {
            tau - len3 - after
        };
        let mut a = t;
        if left > 0. && a < 0. {
            let l = (-a).min(left);
            sum += self.v0 * l;
            (a, left) = (0., left - l);
        }
        if left > 0. && a < t1 {
            let l = (t1 - a).min(left);
            let mid = a + 0.5 * l;
            sum += self.rise_1(l, mid, p.shape_rise_by(l, mid, t1));
            (a, left) = (t1, left - l);
        }
        if left > 0. {
            sum += self.rise_2(left, a + 0.5 * left);
        }
        sum
    }

    /// Region 1's `p(t)`, given the shape `f = F(t, t1)`.
    #[inline(always)]
    pub(crate) fn position_1(&self, t: f64, f: f64) -> f64 {
        self.with_frame(self.p0 + self.v0 * t + self.a1 * f, t)
    }

    /// `p + af t²/2`: TylerC's accelerated frame (`af = 0` adds nothing).
    #[inline(always)]
    fn with_frame(&self, p: f64, t: f64) -> f64 {
        if self.af == 0. {
            p
        } else {
            p + 0.5 * self.af * t * t
        }
    }

    /// `d + af l mid`: the frame's rise over a step of length `l` centred on
    /// `mid`.
    #[inline(always)]
    fn with_frame_rise(&self, d: f64, l: f64, mid: f64) -> f64 {
        if self.af == 0. {
            d
        } else {
            d + self.af * l * mid
        }
    }

    /// Region 2's `p(t)`: the coast.
    #[inline(always)]
    pub(crate) fn position_2(&self, t: f64) -> f64 {
        let p = self.p0 + self.v0 * self.t1 + self.v2 * (t - self.t1);
        self.with_frame(p + 0.5 * self.a1 * self.t1 * self.t1, t)
    }

    /// Region 2's rise over a step of length `l` centred on `mid`.
    #[inline(always)]
    pub(crate) fn rise_2(&self, l: f64, mid: f64) -> f64 {
        self.with_frame_rise(self.v2 * l, l, mid)
    }

    /// Region 3's `p(t)`, given the shape `f = F(T - t, t3)`.
    #[inline(always)]
    pub(crate) fn position_3(&self, t: f64, f: f64) -> f64 {
        let (pe, ve) = self.frame_end();
        self.with_frame(pe - ve * (self.t_total - t) + self.a3 * f, t)
    }

    /// Region 1's rise over a step of length `l` centred on `mid`, given the
    /// shape's rise `fr` over it.
    #[inline(always)]
    pub(crate) fn rise_1(&self, l: f64, mid: f64, fr: f64) -> f64 {
        self.with_frame_rise(self.v0 * l + self.a1 * fr, l, mid)
    }

    /// Region 3's rise over a step of length `l` centred on `mid`, given the
    /// shape's rise `fr` over the mirrored step (centred on `T - mid`).
    #[inline(always)]
    pub(crate) fn rise_3(&self, l: f64, mid: f64, fr: f64) -> f64 {
        self.with_frame_rise(self.frame_end().1 * l - self.a3 * fr, l, mid)
    }

    /// The continuous velocity `p'(t)`.
    ///
    /// ```
    /// use jm_core::{Move, Profile, Solution};
    /// let s = Solution::solve(Profile::TylerB, &Move::new(0.0, 1.0, 0.67, 0.2), 0.0, 6.4).unwrap();
    /// let ([t1, t2, _], (_, v2, _)) = (s.durations(), s.regions());
    /// assert!((s.velocity(t1 + 0.5 * t2) - v2).abs() < 1e-12);
    /// ```
    #[must_use]
    pub fn velocity(&self, t: f64) -> f64 {
        let p = self.profile;
        let frame = self.af * t;
        if t < 0. {
            self.v0
        } else if t < self.t1 {
            self.v0 + self.a1 * p.shape_rate(t, self.t1) + frame
        } else if t < self.t12() {
            self.v2 + frame
        } else if t < self.t_total {
            let tmt = self.t_total - t;
            self.frame_end().1 - self.a3 * p.shape_rate(tmt, self.t3) + frame
        } else {
            self.vfp + self.af * (t - self.t_total)
        }
    }

    /// The continuous acceleration `p''(t)`.
    ///
    /// ```
    /// use jm_core::{Move, Profile, Solution};
    /// let s = Solution::solve(Profile::TylerA, &Move::new(0.0, 1.0, 0.67, 0.2), 0.0, 4.5).unwrap();
    /// assert_eq!(s.acceleration(0.1), 0.2);
    /// ```
    #[must_use]
    pub fn acceleration(&self, t: f64) -> f64 {
        let p = self.profile;
        if t < 0. {
            0.
        } else if t < self.t1 {
            self.a1 * p.shape_accel(t, self.t1) + self.af
        } else if t < self.t12() {
            self.af
        } else if t < self.t_total {
            self.a3 * p.shape_accel(self.t_total - t, self.t3) + self.af
        } else {
            self.af
        }
    }
}

impl Solution {
    /// `[p, v, a, j]` at `t`: exactly [`Solution::position`],
    /// [`Solution::velocity`], [`Solution::acceleration`] and
    /// [`Solution::jerk`], bit for bit, from one look-up of the region and
    /// one set of shapes ([`Profile::shapes`]), which it keeps in `keep`
    /// in region 1 (else leaving `keep` as it was).
    #[inline(always)]
    pub(crate) fn pvaj_keeping(
        &self,
        t: f64,
        keep: &mut Option<crate::profile::KnownShapes>,
    ) -> [f64; 4] {
        let p = self.profile;
        if t < 0. {
            [self.p0 + self.v0 * t, self.v0, 0., 0.]
        } else if t < self.t1 {
            let [f, fr, fa, fj] = crate::profile::KnownShapes::keep(keep, p, t, self.t1);
            [
                self.position_1(t, f),
                self.v0 + self.a1 * fr + self.af * t,
                self.a1 * fa + self.af,
                self.a1 * fj,
            ]
        } else if t < self.t12() {
            [self.position_2(t), self.v2 + self.af * t, self.af, 0.]
        } else if t < self.t_total {
            let tmt = self.t_total - t;
            let [f, fr, fa, fj] = p.shapes(tmt, self.t3);
            [
                self.position_3(t, f),
                self.frame_end().1 - self.a3 * fr + self.af * t,
                self.a3 * fa + self.af,
                -self.a3 * fj,
            ]
        } else {
            let tmt = t - self.t_total;
            // Past the end (or not a number, which the jerk reads as
            // region 3, as `jerk` does).
            let j = if t >= self.t_total {
                0.
            } else {
                -self.a3 * p.shape_jerk(self.t_total - t, self.t3)
            };
            [
                self.pfp + self.vfp * tmt + 0.5 * self.af * tmt * tmt,
                self.vfp + self.af * tmt,
                self.af,
                j,
            ]
        }
    }

    /// The peak `|jerk|` of the motion: `|a1| k / t1` and `|a3| k / t3` for
    /// the profile's [`Profile::jerk_factor`] `k`, over the regions that
    /// take time (0 for a motion that is one coast). TylerA and TylerAC
    /// step their acceleration: infinity where a region takes time.
    /// TylerC's frame adds a constant acceleration, no jerk.
    ///
    /// ```
    /// use jm_core::{Move, Profile, Solution};
    /// let s = Solution::solve(Profile::TylerB, &Move::new(0.0, 1.0, 0.67, 0.2), 0.0, 6.4)?;
    /// let sampled = (0..=64_000)
    ///     .map(|i| s.jerk(f64::from(i) * 1e-4).abs())
    ///     .fold(0.0, f64::max);
    /// assert!(sampled <= s.peak_jerk() && s.peak_jerk() - sampled < 1e-6 * s.peak_jerk());
    /// # Ok::<(), jm_core::Error>(())
    /// ```
    #[must_use]
    pub fn peak_jerk(&self) -> f64 {
        let k = self.profile.jerk_factor();
        let region = |a: f64, t: f64| if t > 0. { a.abs() * k / t } else { 0. };
        region(self.a1, self.t1).max(region(self.a3, self.t3))
    }

    /// The continuous jerk, the derivative of [`Solution::acceleration`]
    /// (0 outside regions 1 and 3; the steps of TylerA and TylerAC are not
    /// counted).
    ///
    /// ```
    /// use jm_core::{Move, Profile, Solution};
    /// let s = Solution::solve(Profile::TylerB, &Move::new(0.0, 1.0, 0.67, 0.2), 0.0, 6.4).unwrap();
    /// let t1 = s.durations()[0];
    /// assert!(s.jerk(t1 / 4.0) > 0.0 && s.jerk(3.0 * t1 / 4.0) < 0.0);
    /// ```
    #[must_use]
    pub fn jerk(&self, t: f64) -> f64 {
        let p = self.profile;
        if t < 0. || t >= self.t_total {
            0.
        } else if t < self.t1 {
            self.a1 * p.shape_jerk(t, self.t1)
        } else if t < self.t12() {
            0.
        } else {
            -self.a3 * p.shape_jerk(self.t_total - t, self.t3)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    fn step() -> Move {
        Move::new(0., 1., 0.67, 0.2)
    }

    /// The closed-form peak jerk is the jerk at the shape's peak, in each
    /// region (TylerB a quarter in, SvH3 where cos(πx) = 1/√3, SvH4 a
    /// third in), to rounding, and nothing sampled passes it: every smooth
    /// profile over seeded moves, rest to rest and moving; TylerA's is
    /// infinite.
    #[test]
    fn peak_jerk_is_the_shapes_peak() {
        let mut rng = crate::TestRng::new(0x5eed);
        let mut next = || rng.range(0., 1.);
        let peak_at = |p: Profile| match p {
            Profile::SvH3 => (1. / 3f64.sqrt()).acos() / PI,
            Profile::SvH4 => 1. / 3.,
            _ => 0.25,
        };
        let mut checked = 0;
        for _ in 0..300 {
            let m = Move::new(0., next() * 10. - 5., 0.67, 0.2)
                .velocities(0.3 * (next() - 0.5), 0.3 * (next() - 0.5));
            for p in [
                Profile::TylerB,
                Profile::TylerC,
                Profile::SvH3,
                Profile::SvH4,
            ] {
                let t_total = 30. + 10. * next();
                let Ok(s) = Solution::solve(p, &m, 0., t_total) else {
                    continue;
                };
                let pk = s.peak_jerk();
                let [t1, _, t3] = s.durations();
                let at_peak = s
                    .jerk(peak_at(p) * t1)
                    .abs()
                    .max(s.jerk(t_total - peak_at(p) * t3).abs());
                assert!((at_peak - pk).abs() <= 1e-12 * pk, "{p}: {at_peak} {pk}");
                let sampled = (0..=20_000)
                    .map(|i| s.jerk(t_total * f64::from(i) / 20_000.).abs())
                    .fold(0., f64::max);
                assert!(sampled <= pk * (1. + 1e-12), "{p}: {sampled} > {pk}");
                checked += 1;
            }
        }
        assert!(checked > 1000, "{checked}");
        let a = Solution::solve(Profile::TylerA, &step(), 0., 4.5).unwrap();
        assert_eq!(a.peak_jerk(), f64::INFINITY);
    }

    #[test]
    fn every_profile_is_continuous_and_lands_on_target() {
        for p in Profile::ALL {
            let m = Move {
                v0: 0.05,
                vf: -0.03,
                ..step()
            };
            let s = Solution::solve(p, &m, 0.0, 9.0).unwrap();
            assert_relative_eq!(s.position(9.0), -0.03 * 0.0 + 1.0, epsilon = 1e-12);
            for t in [s.t1, s.t1 + s.t2] {
                let h = 1e-9;
                assert_relative_eq!(s.position(t - h), s.position(t + h), epsilon = 1e-8);
                assert_relative_eq!(s.velocity(t - h), s.velocity(t + h), epsilon = 1e-8);
            }
            assert_relative_eq!(s.position(9.0 - 1e-12), 1.0, epsilon = 1e-10);
            assert_relative_eq!(s.velocity(9.0 - 1e-12), -0.03, epsilon = 1e-10);
        }
    }

    #[test]
    fn tyler_c_lands_on_accelerated_target() {
        let m = Move {
            v0: 0.0,
            vf: 0.02,
            af: 0.015,
            ..step()
        };
        let s = Solution::solve(Profile::TylerC, &m, 1e-6, 12.0).unwrap();
        let (pfp, vfp) = target(m.pf, m.vf, m.af, 1e-6, 12.0);
        let e = 12.0 - 1e-10;
        assert_relative_eq!(s.position(e), pfp, epsilon = 1e-9);
        assert_relative_eq!(s.velocity(e), vfp, epsilon = 1e-9);
        assert_relative_eq!(s.acceleration(e), 0.015, epsilon = 1e-9);
        // Real acceleration peaks at a_max, never above.
        let peak = (0..12000)
            .map(|i| s.acceleration(i as f64 * 1e-3).abs())
            .fold(0., f64::max);
        assert!(peak <= 0.2 + 1e-12 && peak > 0.19, "{peak}");
    }

    #[test]
    fn infeasible_short_time_fails() {
        assert_eq!(
            Solution::solve(Profile::TylerB, &step(), 0., 6.2).unwrap_err(),
            Error::infeasible(6.2)
        );
        assert!(Solution::solve(Profile::TylerB, &step(), 0., 6.4).is_ok());
    }

    /// TylerC's real-velocity check (the memo's prose on TylerC) rejects exactly the motions
    /// whose real velocity passes v_max: over random accelerated targets,
    /// every accepted motion stays within v_max on a fine grid, every motion
    /// rejected only by this check really passes it, and there are some.
    #[test]
    fn tyler_c_real_speed_check_is_exact() {
        let mut rng = crate::TestRng::new(12345);
        let mut rnd = |lo: f64, hi: f64| rng.range(lo, hi);
        let (mut accepted, mut rejected) = (0, 0);
        for _ in 0..3000 {
            let v0 = rnd(-0.59, 0.59);
            let m = Move::new(0., rnd(-12., 12.), 0.6, 0.2)
                .velocities(v0, rnd(-0.59, 0.59))
                .final_accel(rnd(-0.06, 0.06));
            let t = rnd(4., 40.);
            let grid_peak = |s: &Solution| {
                (0..=4000)
                    .map(|i| s.velocity(t * i as f64 / 4000.).abs())
                    .fold(0., f64::max)
            };
            match (
                Solution::solve_frame(Profile::TylerC, &m, 0., t),
                Solution::solve(Profile::TylerC, &m, 0., t),
            ) {
                (Ok(_), Ok(s)) => {
                    accepted += 1;
                    assert!(grid_peak(&s) <= 0.6 * (1. + 1e-12));
                }
                (Ok(s), Err(e)) if e.kind() == ErrorKind::Infeasible => {
                    rejected += 1;
                    // The analytic peak is at least the sampled one, and above v_max.
                    assert!(s.peak_real_speed() > 0.6);
                    assert!(s.peak_real_speed() >= grid_peak(&s) - 1e-12);
                }
                (Err(a), Err(b)) => assert_eq!(a, b),
                other => panic!("{other:?}"),
            }
        }
        eprintln!("{accepted} accepted, {rejected} rejected");
        assert!(
            accepted > 100 && rejected > 20,
            "{accepted} accepted, {rejected} rejected"
        );
    }
}
