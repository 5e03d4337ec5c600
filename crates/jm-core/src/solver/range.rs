//! The position range of a planned motion, and the quickest stop that
//! position limits ([`Move::position_limits`]) are first checked against.
//!
//! # The range of the memo's regions
//!
//! In each of Tyler's regions the acceleration has one sign, so the
//! velocity is monotone there and crosses 0 at most once; the position's
//! extremes over `[0, T]` are therefore at the ends, at the region
//! boundaries, and where the velocity crosses 0 inside a region. The
//! crossing is found by Newton's steps on the region's own velocity
//! formula (its acceleration the slope), kept inside the bracket, and the
//! position is evaluated there from the region's own formula, so
//! the range is exact to rounding, not sampled (the position is flat at the
//! crossing: an error `δ` in its time moves it by `a δ²/2`). TylerC's frame
//! accelerates at `af`, so its real velocity is monotone only between the
//! points where the real acceleration `a (1 - cos) + af` vanishes (those of
//! `peak_real_speed` in the solve): each region is split there first.
//!
//! A lead-in from a state (`Move::initial_accel`) is a blend whose
//! acceleration is monotone, or a hold: each is split where its
//! acceleration crosses 0, and each piece is a monotone velocity again.
//!
//! # Shaped and Posicast axes: a bound
//!
//! Their output is `y(t) = Σ w_i q(t + o_i)`, a combination of the inner
//! move `q`, extrapolated past its ends, whose weights sum to 1. Over the
//! times the convolution reads (`[min o_i, T + max o_i]` of `q`'s clock,
//! which holds all of `q`'s `[0, Tq]`), let `q` range over `[q_lo, q_hi]`,
//! `R = q_hi - q_lo`, and `N = Σ_{w_i < 0} |w_i|` (`(gain - 1)/2`). Then
//! `y(t) - c = Σ w_i (q - c)` for any `c`, so
//!
//! ```text
//! q_lo - N R  <=  y(t)  <=  q_hi + N R
//! ```
//!
//! With positive impulses (every shaper of gain 1, and Posicast) `N = 0`:
//! the output stays within the inner move's range over the window. With
//! negative impulses the bound is wider by `N R` at each side: sound, not
//! tight (so such an axis needs a margin of `N R` inside its limits, and a
//! rest-to-rest move whose limits are its own ends is refused). The range
//! of a shaped axis is this bound, not its exact range.
//!
//! Layer 2 (the solver): uses the model, [`crate::solve`],
//! [`crate::posicast`] and [`crate::state`].

use crate::error::{Error, ErrorKind, Field};
use crate::problem::Move;
use crate::profile::Profile;
use crate::solve::Solution;
use crate::state::{AxisPlan, Convolved, Lead, Motion};
use std::f64::consts::PI;

/// A closed interval of positions, `lo <= hi`, grown point by point.
#[derive(Debug, Clone, Copy)]
struct Span {
    lo: f64,
    hi: f64,
}

impl Span {
    const EMPTY: Span = Span {
        lo: f64::INFINITY,
        hi: f64::NEG_INFINITY,
    };

    fn add(&mut self, p: f64) {
        // NaN is kept: a range with a NaN is inside no limits.
        if p.is_nan() {
            self.lo = f64::NAN;
            self.hi = f64::NAN;
        } else {
            self.lo = self.lo.min(p);
            self.hi = self.hi.max(p);
        }
    }

    fn pair(self) -> (f64, f64) {
        (self.lo, self.hi)
    }
}

/// Where `f` crosses 0 in `[a, b]`, `f(a)` and `f(b)` of opposite signs
/// and `f` monotone: the Illinois variant of regula falsi (the secant
/// through the bracket's ends, the end kept twice in a row halved in
/// weight), which converges superlinearly on a smooth velocity, with a
/// bisection step whenever the secant's point falls outside the bracket;
/// to adjacent doubles, an exact zero, or 128 steps (near a crossing at 0
/// the bracket could otherwise shrink on into the subnormals, and the
/// position is flat there anyway).
fn root(f: impl Fn(f64) -> f64, mut a: f64, mut b: f64) -> f64 {
    let (mut fa, mut fb) = (f(a), f(b));
    let mut side = 0i8;
    for _ in 0..128 {
        let mut m = (a * fb - b * fa) / (fb - fa);
        if !(m > a.min(b) && m < a.max(b)) {
            m = 0.5 * a + 0.5 * b;
        }
        if !(m > a.min(b) && m < a.max(b)) {
            break;
        }
        let fm = f(m);
        if fm == 0. {
            return m;
        }
        if (fm > 0.) == (fa > 0.) {
            (a, fa) = (m, fm);
            if side == -1 {
                fb *= 0.5;
            }
            side = -1;
        } else {
            (b, fb) = (m, fm);
            if side == 1 {
                fa *= 0.5;
            }
            side = 1;
        }
        // Stop once the bracket is below the rounding of its ends.
        if (b - a).abs() <= 4. * f64::EPSILON * a.abs().max(b.abs()) {
            break;
        }
    }
    0.5 * a + 0.5 * b
}

/// Adds to `r` the position where the monotone velocity `v` crosses 0 in
/// `[a, b]`, if it does (`p` the position formula of the same piece).
fn crossing(r: &mut Span, v: &impl Fn(f64) -> f64, p: &impl Fn(f64) -> f64, a: f64, b: f64) {
    if b > a && v(a) * v(b) < 0. {
        r.add(p(root(v, a, b)));
    }
}

/// [`crossing`] where the piece's acceleration `acc` (the velocity's
/// slope) is known: [`root_by_slope`].
fn crossing_by_slope(
    r: &mut Span,
    v: &impl Fn(f64) -> f64,
    acc: &impl Fn(f64) -> f64,
    p: &impl Fn(f64) -> f64,
    a: f64,
    b: f64,
) {
    if !(b > a) {
        return;
    }
    let va = v(a);
    if va * v(b) < 0. {
        r.add(p(root_by_slope(v, acc, a, b, va)));
    }
}

/// Where the monotone velocity `v` crosses 0 in `[a, b]` (`v(a) = va`,
/// and `v(b)` of the other sign), its slope `acc` known: Newton's steps
/// from the middle, kept inside the bracket (a region's velocity is an
/// S-curve, whose slope vanishes only at the region's ends; a step that
/// would leave the bracket is a bisection instead), until a step moves
/// the time by less than 1e-10 of the piece. The position is flat at the
/// crossing, so that error in its time moves it by `a (1e-10 tr)²/2`, far
/// below its rounding.
fn root_by_slope(
    v: &impl Fn(f64) -> f64,
    acc: &impl Fn(f64) -> f64,
    a: f64,
    b: f64,
    va: f64,
) -> f64 {
    let f = |s| (v(s), acc(s));
    crate::jerk::bracketed_root(f, (a, b), va, 1e-10 * (b - a), 0.5 * (a + b))
}

/// Where in a region of length `tr` the velocity shape reaches the
/// fraction `y` of the region's change (`F'(s, tr) = y tr`, `0 <= y <=
/// 1`), given the velocity `v` and its slope `acc` there, `v(0) = v0`:
/// for TylerB and TylerC [`kepler_fraction`] of the region, else
/// [`root_by_slope`].
fn shape_inverse(
    profile: Profile,
    (y, tr): (f64, f64),
    (v, acc): (&impl Fn(f64) -> f64, &impl Fn(f64) -> f64),
    v0: f64,
) -> f64 {
    if matches!(profile, Profile::TylerB | Profile::TylerC) && (0. ..=1.).contains(&y) {
        return tr * kepler_fraction(y);
    }
    root_by_slope(v, acc, 0., tr, v0)
}

/// The coefficients of `θ(z)/z` as a polynomial in `z²`, where `θ - sin θ
/// = z³/6`, `0 <= z <= (6π)^(1/3)`: a least-squares fit (Chebyshev
/// points, degree 6) to `θ` solved to 30 digits, within 2.1e-6 of `θ`
/// relative to it. (Its first terms are the series' `1, 1/60, 1/1400`.)
const KEPLER_START: [f64; 7] = [
    1.0000005879272271,
    0.016652660600898095,
    0.0007479232838342497,
    1.1915554260143897e-5,
    1.27536271564967e-5,
    -1.6185532656050024e-6,
    1.3867460122187903e-7,
];

/// [`kepler_fraction`]'s start: `θ` where `θ - sin θ = m`, `0 <= m <= π`,
/// from [`KEPLER_START`] at `z = (6m)^(1/3)` ([`rough_cbrt`]).
fn kepler_start(m: f64) -> f64 {
    let z = rough_cbrt(6. * m);
    let x = z * z;
    z * KEPLER_START.iter().rev().fold(0., |acc, &c| acc * x + c)
}

/// The cube root of `x > 0` to about 1e-9 of itself, for a start: a
/// third of the bits (within a few percent), then two of Halley's steps
/// (`y (y³ + 2x)/(2y³ + x)`, each cubing the error); `f64::cbrt` below
/// the normal doubles, where the bits say less.
fn rough_cbrt(x: f64) -> f64 {
    if !(x >= 1e-290) {
        return x.cbrt();
    }
    // 1.0 maps to 1.0: its bits are a third of themselves plus two thirds.
    let mut y = f64::from_bits(x.to_bits() / 3 + 0x2AA0_0000_0000_0000);
    for _ in 0..2 {
        let y3 = y * y * y;
        y *= (y3 + 2. * x) / (2. * y3 + x);
    }
    y
}

/// `π/2` in two parts: the first its leading 33 bits, so that its
/// multiples by the quarter turns up to 4 are exact, the second the rest
/// (to within 4e-27).
const HALF_PI: (f64, f64) = (1.5707963267341256, 6.077100506506192e-11);

/// `(sin θ, cos θ)` for `0 <= θ <= 2π`, within about an ulp of each (libm's
/// to 2 ulps, and 1e-25 near their zeros, the tests check), reduced once for both: by the nearest
/// quarter turn `q` to `r = θ - q π/2`, `|r| <= π/4` ([`HALF_PI`]), then
/// the Taylor series of `sin r` to `r^17` and of `cos r` to `r^16` (the
/// first terms left out are below 1e-16 of the value), each as a
/// polynomial in `z = r²` by Estrin's scheme (products of independent
/// pairs, so that the steps overlap).
fn sin_cos(theta: f64) -> (f64, f64) {
    // (The nearest by truncation: θ >= 0, and a conversion, not libm's
    // round.)
    let q = f64::from((theta * (2. / PI) + 0.5) as i32);
    let r = (theta - q * HALF_PI.0) - q * HALF_PI.1;
    let z = r * r;
    let z2 = z * z;
    let z4 = z2 * z2;
    // sin r = r + r z (S1 + S2 z + ... + S8 z^7), S_k = (-1)^k/(2k+1)!.
    let s = [
        -1. / 6.,
        1. / 120.,
        -1. / 5_040.,
        1. / 362_880.,
        -1. / 39_916_800.,
        1. / 6_227_020_800.,
        -1. / 1_307_674_368_000.,
        1. / 355_687_428_096_000.,
    ];
    let ps = (s[0] + s[1] * z)
        + z2 * (s[2] + s[3] * z)
        + z4 * ((s[4] + s[5] * z) + z2 * (s[6] + s[7] * z));
    // cos r = 1 - z/2 + z² (C2 + C3 z + ... + C8 z^6), C_k = (-1)^k/(2k)!.
    let c = [
        1. / 24.,
        -1. / 720.,
        1. / 40_320.,
        -1. / 3_628_800.,
        1. / 479_001_600.,
        -1. / 87_178_291_200.,
        1. / 20_922_789_888_000.,
    ];
    let pc = (c[0] + c[1] * z) + z2 * (c[2] + c[3] * z) + z4 * ((c[4] + c[5] * z) + z2 * c[6]);
    let (sin_r, cos_r) = (r + r * z * ps, 1. - 0.5 * z + z2 * pc);
    match q as u8 & 3 {
        0 => (sin_r, cos_r),
        1 => (cos_r, -sin_r),
        2 => (-sin_r, -cos_r),
        _ => (-cos_r, sin_r),
    }
}

/// Where TylerB's and TylerC's velocity shape over a unit region, `x -
/// sin(2πx)/(2π)`, reaches `y` (`0 <= y <= 1`): Kepler's equation `θ - sin
/// θ = M` with `e = 1` (`θ = 2πx`, `M = 2πy`), solved for `m = min(M, 2π -
/// M)` (`θ(2π - M) = 2π - θ(M)`) by Newton's steps on `[0, 2π]` (slope `1 -
/// cos θ`) from [`kepler_start`], until a step moves `θ` by at most `1e-10
/// π` (the position is flat at the crossing: an error `δ` in its time moves
/// it by `a δ²/2`): two evaluations where the start's error is a few
/// millionths.
fn kepler_fraction(y: f64) -> f64 {
    let tau = 2. * PI;
    let m = tau * y.min(1. - y);
    if m <= 0. {
        return if y <= 0.5 { 0. } else { 1. };
    }
    let f = |th: f64| {
        let (sin, cos) = sin_cos(th);
        (th - sin - m, 1. - cos)
    };
    // (A bracket past the root at m = π, so that the root is inside it.)
    let theta = crate::jerk::bracketed_root(f, (0., 2. * PI), -m, 1e-10 * PI, kepler_start(m));
    let x = theta / tau;
    if y <= 0.5 {
        x
    } else {
        1. - x
    }
}

/// The points in `(0, tr)` where a TylerC region of mean acceleration `a`
/// in a frame accelerating at `af` has a real acceleration of 0, in order
/// (`a (1 - cos(2π s/tr)) + af = 0`); none for the other profiles, whose
/// velocity is monotone over the whole region.
fn frame_splits(p: Profile, a: f64, af: f64, tr: f64) -> [f64; 2] {
    let none = [tr, tr];
    if p != Profile::TylerC || af == 0. || a == 0. {
        return none;
    }
    let c = 1. + af / a;
    if !(c.abs() < 1.) {
        return none;
    }
    let s1 = tr / (2. * PI) * c.acos();
    [s1.min(tr - s1), s1.max(tr - s1)]
}

/// One region's motion, local time `s` over `[0, tr]`: its velocity,
/// acceleration and position.
struct Piece<V, A, P> {
    v: V,
    a: A,
    p: P,
}

/// The range over `[0, tr]` of a region, split where its frame's
/// acceleration vanishes (`splits`, in order, `tr` for none).
fn region<V, A, P>(r: &mut Span, tr: f64, splits: [f64; 2], piece: Piece<V, A, P>)
where
    V: Fn(f64) -> f64,
    A: Fn(f64) -> f64,
    P: Fn(f64) -> f64,
{
    if !(tr > 0.) {
        return;
    }
    let Piece { v, a: acc, p } = piece;
    let mut a = 0.;
    for b in [splits[0], splits[1], tr] {
        let b = b.min(tr);
        if b > a {
            crossing_by_slope(r, &v, &acc, &p, a, b);
            r.add(p(b));
            a = b;
        }
    }
    r.add(p(0.));
}

impl Solution {
    /// The exact range `(p_lo, p_hi)` of the position over `[0, T]`: the
    /// least and greatest of the ends, the region boundaries, and the
    /// positions where the velocity crosses 0 inside a region (found on
    /// the region's own velocity, which is monotone there; TylerC's real
    /// velocity is split where its acceleration vanishes first). Exact to
    /// rounding, not sampled.
    ///
    /// ```
    /// use jm_core::{Move, Profile, Solution};
    /// // From 0.6 deg/s toward a target 1 deg away: the fastest TylerB
    /// // plan overshoots, to 2.12, and comes back.
    /// let m = Move::new(0.0, 1.0, 0.67, 0.2).velocities(0.6, 0.0);
    /// let s = Solution::solve(Profile::TylerB, &m, 0.0, 11.66)?;
    /// let (lo, hi) = s.position_range();
    /// let sampled = (0..=100_000)
    ///     .map(|i| s.position(11.66 * f64::from(i) / 100_000.0))
    ///     .fold(f64::NEG_INFINITY, f64::max);
    /// assert_eq!(lo, 0.0);
    /// assert!(hi >= sampled && hi - sampled < 1e-9 && (hi - 2.121).abs() < 1e-3);
    /// # Ok::<(), jm_core::Error>(())
    /// ```
    #[must_use]
    pub fn position_range(&self) -> (f64, f64) {
        let mut r = Span::EMPTY;
        self.add_range(&mut r);
        r.pair()
    }

    /// [`Solution::position_range`] into `r`.
    fn add_range(&self, r: &mut Span) {
        let pr = self.profile;
        let (t1, t2, t3, big_t, af) = (self.t1, self.t2, self.t3, self.t_total, self.af);
        r.add(self.p0);
        r.add(self.pfp);
        // Each region's velocity runs monotonely between its ends' (v0, v2
        // and the end's): where none of them has the other sign, the
        // position is monotone, and its range is its ends.
        let v_end = self.v0 + self.dv;
        let (v0, v2) = (self.v0, self.v2);
        let forward = v0 >= 0. && v2 >= 0. && v_end >= 0.;
        let back = v0 <= 0. && v2 <= 0. && v_end <= 0.;
        if af == 0. && (forward || back) {
            return;
        }
        let t12 = t1 + t2;
        if af == 0. {
            // The regions' ends are the coast's, and each region's velocity
            // runs from one known end velocity to the other: a crossing
            // only where they differ in sign.
            r.add(self.position_2(t1));
            r.add(self.position_2(t12));
            // Each crossing where the shape reaches its fraction of the
            // region's velocity change (`shape_inverse`).
            if v0 * v2 < 0. {
                let v = |s| v0 + self.a1 * pr.shape_rate(s, t1);
                let a = |s| self.a1 * pr.shape_accel(s, t1);
                let s = shape_inverse(pr, (-v0 / (self.a1 * t1), t1), (&v, &a), v0);
                r.add(self.position_1(s, pr.shape(s, t1)));
            }
            if v2 * v_end < 0. {
                let v = |s| v_end - self.a3 * pr.shape_rate(s, t3);
                let a = |s| -self.a3 * pr.shape_accel(s, t3);
                let s = shape_inverse(pr, (v_end / (self.a3 * t3), t3), (&v, &a), v_end);
                r.add(self.position_3(big_t - s, pr.shape(s, t3)));
            }
            return;
        }
        // Region 1, s from its start.
        region(
            r,
            t1,
            frame_splits(pr, self.a1, af, t1),
            Piece {
                v: |s| self.v0 + self.a1 * pr.shape_rate(s, t1) + af * s,
                a: |s| self.a1 * pr.shape_accel(s, t1) + af,
                p: |s| self.position_1(s, pr.shape(s, t1)),
            },
        );
        // Region 2, the coast: a linear velocity (the frame's af t).
        if t2 > 0. {
            let (a, b) = (t1, t12);
            r.add(self.position_2(a));
            r.add(self.position_2(b));
            crossing(r, &|t| self.v2 + af * t, &|t| self.position_2(t), a, b);
        }
        // Region 3, s back from T.
        region(
            r,
            t3,
            frame_splits(pr, self.a3, af, t3),
            Piece {
                v: |s| v_end - self.a3 * pr.shape_rate(s, t3) + af * (big_t - s),
                a: |s| -self.a3 * pr.shape_accel(s, t3) - af,
                p: |s| self.position_3(big_t - s, pr.shape(s, t3)),
            },
        );
    }

    /// The range over `[lo, T + hi_past]` of the motion extrapolated past
    /// its ends, `lo <= 0 <= hi_past`: before the start at `v0`, after the
    /// end as a target accelerating at `after_af` (a shaped axis's inner
    /// move, read by its convolution).
    fn window_range(&self, lo: f64, hi_past: f64, after_af: f64) -> Span {
        let mut r = Span::EMPTY;
        self.add_range(&mut r);
        if lo < 0. {
            r.add(self.p0 + self.v0 * lo);
        }
        if hi_past > 0. {
            let (pf, vf) = (self.pfp, self.vfp);
            let p = |d: f64| pf + vf * d + 0.5 * after_af * d * d;
            r.add(p(hi_past));
            crossing(&mut r, &|d| vf + after_af * d, &p, 0., hi_past);
        }
        r
    }
}

/// The range of a lead-in over its length: each segment split where its
/// (monotone) acceleration crosses 0, then at the velocity's crossing in
/// each piece.
fn lead_range(lead: &Lead, r: &mut Span) {
    for seg in lead.segments() {
        let len = seg.len();
        let (p, v, a) = (
            |x: f64| seg.state(x).p,
            |x: f64| seg.state(x).v,
            |x: f64| seg.state(x).a,
        );
        r.add(p(0.));
        r.add(p(len));
        let mid = if a(0.) * a(len) < 0. {
            root(a, 0., len)
        } else {
            len
        };
        crossing(r, &v, &p, 0., mid);
        crossing(r, &v, &p, mid, len);
    }
}

/// The range of an axis planned from its state over `[0, T]`: its lead-in
/// and the memo's plan after it. Exact to rounding.
pub(crate) fn plan_range(plan: &AxisPlan) -> (f64, f64) {
    let mut r = Span::EMPTY;
    if let Some(lead) = &plan.lead {
        lead_range(lead, &mut r);
    }
    plan.main.add_range(&mut r);
    r.pair()
}

/// The bound of a shaped axis's output over `[0, T]` (module docs): the
/// inner move's range over the times the convolution reads, widened by
/// `N R` where impulses are negative.
pub(crate) fn convolved_range(c: &Convolved, t_total: f64) -> (f64, f64) {
    let reads = c.reads();
    let o_lo = reads.iter().map(|r| r.1).fold(f64::INFINITY, f64::min);
    let o_hi = reads.iter().map(|r| r.1).fold(f64::NEG_INFINITY, f64::max);
    let inner = c.inner();
    let q_end = inner.t_total();
    let lo = o_lo.min(0.);
    let hi_past = (t_total + o_hi - q_end).max(0.);
    let q = inner.window_range(lo, hi_past, c.after_accel());
    let neg: f64 = reads.iter().map(|r| (-r.0).max(0.)).sum();
    if neg == 0. {
        return q.pair();
    }
    let widen = neg * (q.hi - q.lo);
    (q.lo - widen, q.hi + widen)
}

/// The position range of one axis's motion of total time `t_total`
/// (exact for a plain axis and a lead-in, a bound for a shaped one).
pub(crate) fn motion_range(m: &Motion, t_total: f64) -> (f64, f64) {
    match m {
        Motion::Plan(p) => plan_range(p),
        Motion::Shaped(c) => convolved_range(c, t_total),
    }
}

/// The rounding a range may pass each of its limits by and still be
/// inside it: for a bound `b`, 4 ulps of the largest position the check
/// involves (`b`, `p0`, `pf`: the range's values are sums at that size)
/// and 64 ulps of `b`'s reach, its distance to the farther of `p0` and
/// `pf` (the displacements those sums add, each a few operations deep).
/// An infinite side needs none. So neither side's tolerance depends on the
/// other bound: a far one (`-1e300`, say, for none) does not loosen the
/// near one's.
pub(crate) fn tolerance(limits: (f64, f64), m: &Move) -> (f64, f64) {
    let side = |b: f64| {
        if b.is_finite() {
            let size = b.abs().max(m.p0.abs()).max(m.pf.abs());
            4. * f64::EPSILON * size + 64. * f64::EPSILON * reach(b, m)
        } else {
            0.
        }
    };
    (side(limits.0), side(limits.1))
}

/// A bound's reach: its distance to the farther of `p0` and `pf`.
fn reach(b: f64, m: &Move) -> f64 {
    (b - m.p0).abs().max((b - m.pf).abs())
}

/// How far a range goes past its limits, each side over its bound's reach
/// (below 0 inside them: the nearer side's margin), the measure the
/// lengthening's secant steps by. An infinite side is never passed.
pub(crate) fn excess(r: (f64, f64), (lo, hi): (f64, f64), m: &Move) -> f64 {
    let side = |past: f64, b: f64| {
        if b.is_finite() {
            past / reach(b, m).max(f64::MIN_POSITIVE)
        } else {
            f64::NEG_INFINITY
        }
    };
    side(lo - r.0, lo).max(side(r.1 - hi, hi))
}

/// Whether `range` lies within `limits`, to the rounding of
/// [`tolerance`].
pub(crate) fn inside(range: (f64, f64), limits: (f64, f64), tol: (f64, f64)) -> bool {
    range.0 >= limits.0 - tol.0 && range.1 <= limits.1 + tol.1
}

/// A bound on the path of every plan of a plain move (no lead-in, shaper or
/// Posicast; a fixed target, no accelerating frame), at any total time:
/// its velocity runs monotonely from `v0` to `v2` in region 1, holds `v2`,
/// and runs monotonely to `vf` in region 3, so its extremes are the ends
/// and where a region's velocity crosses 0. Region 1 crosses at most
/// `|v0| t1` past `p0` along `v0`, and region 3 at most `|vf| t3` before
/// `pf` against `vf`, with `t1` and `t3` at most the shortest region of a
/// velocity change of `|v0| + v_max` or `|vf| + v_max` (`|v2| <= v_max`).
/// `None` where the move is not such a one.
pub(crate) fn plain_bound(profile: Profile, m: &Move, tf: f64) -> Option<(f64, f64)> {
    if m.has_state() || m.is_shaped() || tf != 0. || m.af != 0. {
        return None;
    }
    let am = profile.mean_accel(m.a_max, 0.);
    let t_min = |u: f64| match m.j_max {
        Some(j) => crate::jerk::RegionLimits::of(profile, m, j).t_min(u),
        None => u / am,
    };
    let past_start = m.v0 * t_min(m.v0.abs() + m.v_max);
    let before_end = m.vf * t_min(m.vf.abs() + m.v_max);
    let ends = [m.p0, m.pf, m.p0 + past_start, m.pf - before_end];
    let lo = ends.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = ends.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    (lo.is_finite() && hi.is_finite()).then_some((lo, hi))
}

/// The path of a plain jerk-limited axis's one plan at `T`
/// ([`crate::jerk::Candidate::unique_motion`]), which coasts at `v2`
/// within `dv`: the exact range of the plan that coasts at `v2`, and how
/// far a crossing of 0 can move as the coast velocity moves by `dv`. A
/// crossing lies `E(u)` from its region's end, `u` the region's velocity
/// change, and `dE/du` is the integral up to the crossing of the
/// velocity's derivative in `u`, `R(x) - x R'(x) (u t'/t)`, with `R` the
/// velocity shape over a unit region ([`Profile::shape_rate`]): at most
/// `1 + max R' <= 4` for the smooth shapes (`u t'/t` is 1 or 1/2), so
/// `|dE| <= 4 t |dv|` (a generous bound: it is at most `t |dv|`). The
/// range, and that margin; `None` where no such plan is made.
pub(crate) fn unique_range(
    profile: Profile,
    m: &Move,
    t_total: f64,
    j_max: f64,
    (v2, dv): (f64, f64),
) -> Option<((f64, f64), f64)> {
    let s = Solution::limited_at(profile, m, t_total, j_max, v2).ok()?;
    Some((s.position_range(), 4. * (s.t1 + s.t3) * dv))
}

/// The quickest stop of an axis's motion, checked against its position
/// limits before the times past the fastest are searched (where the
/// fastest plan leaves them): [`ErrorKind::OutsidePositionLimits`] about
/// `v0` where the start's velocity carries the axis past a limit before
/// the quickest stop can stop it, and the target (`tf = 0`, `af = 0`)
/// needs it to stop: `vf` not along the velocity, or the position it
/// heads for, `to` (a shaped axis's inner move's), behind the start.
///
/// The plan stops first in region 1, braking by `u >= |v|` (to `v2 = 0`,
/// or on to a coast the other way). Without a jerk limit region 1 lasts
/// `u/am` (`am` the profile's mean acceleration,
/// [`Profile::mean_accel`]; in TylerC's or TylerAC's frame, `am + |af|`),
/// and braking to `v2 = 0` is the quickest stop, covering `v|v|/(2 am)`.
/// Under a jerk limit the region lasts `t_min(u)` (the jerk-limited
/// solve's rule), and where that is set by the jerk, braking harder (`u`
/// up to `|v| + v_max`) stops sooner: up to 2.5% sooner for TylerB, so the
/// least stop over those `u` ([`least_stop`]) is what is checked. It
/// starts where the plan starts: after a lead-in (whose own range must be
/// inside the limits: it is fixed by the state), or, for a shaped axis, at
/// the inner move's start (`p0 + v0 L`, the inner move limited to
/// `a_max/gain`, and with no jerk limit: the inner move's own may be any
/// from `j_max/gain` up, as the command's jerk allows), whose range bounds
/// the output.
pub(crate) fn quickest_stop(
    (start, to, prefix, a_max, j_max): ((f64, f64), f64, Option<&Lead>, f64, Option<f64>),
    profile: Profile,
    m: &Move,
    limits: (f64, f64),
    tf: f64,
) -> Result<(), Error> {
    let refuse = || Err(Error::of(ErrorKind::OutsidePositionLimits, Field::V0, m.v0));
    let tol = tolerance(limits, m);
    if let Some(lead) = prefix {
        let mut r = Span::EMPTY;
        lead_range(lead, &mut r);
        if !inside(r.pair(), limits, tol) {
            return refuse();
        }
    }
    let (p, v) = start;
    // Only a target that makes the axis stop, at a time that does not
    // depend on T: at rest, moving the other way, or behind the start (to
    // reach it the axis turns back, whatever it ends with).
    let stops = m.vf * v <= 0. || (to - p) * v < 0.;
    if v == 0. || tf != 0. || m.af != 0. || !stops {
        return Ok(());
    }
    let frame = if profile.accelerated_frame() {
        m.af.abs()
    } else {
        0.
    };
    let am = profile.mean_accel(a_max, m.af) + frame;
    let stop = p + v * v.abs() / (2. * am);
    if !inside((stop, stop), limits, tol) {
        return refuse();
    }
    if let (Some(j), true, 0.) = (j_max, profile.smooth(), frame) {
        let lim = crate::jerk::RegionLimits::new(am, profile.jerk_factor(), j);
        // The direct stop first: only where it passes a limit can a harder
        // braking's shorter one matter.
        let direct = p + 0.5 * v * lim.t_min(v);
        if !inside((direct, direct), limits, tol) {
            let stop = p + v.signum() * least_stop(profile, lim, v.abs(), m.v_max);
            if !inside((stop, stop), limits, tol) {
                return refuse();
            }
        }
    }
    Ok(())
}

/// The distance a region of `profile` covers from speed `w > 0` until it
/// stops, braking by `u >= w` in `t_min(u)`: with the shape `φ` over a unit
/// region (`φ' = ` [`Profile::shape_rate`]) it stops at `x*`, `φ'(x*) =
/// w/u`, having covered `t u (r x* - φ(x*))`, `r = w/u`.
fn stop_distance(profile: Profile, lim: crate::jerk::RegionLimits, w: f64, u: f64) -> f64 {
    let r = (w / u).min(1.);
    let f = |x: f64| profile.shape_rate(x, 1.) - r;
    let x = if r >= 1. { 1. } else { root(f, 0., 1.) };
    lim.t_min(u) * u * (r * x - profile.shape(x, 1.))
}

/// `k = u/w` at which a region whose length the jerk sets stops least
/// (braking by `u` from speed `w`; [`least_stop`]), per smooth shape:
/// found by golden-section search on the shape's own formulas to 40
/// digits (stopping at `1.3228 w`, TylerB and TylerC stop in 0.97525 of
/// the distance braking to rest takes; SvH3 at `1.1210 w` in 0.99045,
/// SvH4 at `1.0608 w` in 0.99549). 1 for the constant-acceleration
/// shapes, which a jerk limit refuses.
fn least_stop_ratio(profile: Profile) -> f64 {
    match profile {
        Profile::TylerB | Profile::TylerC => 1.322_773_335_471_607,
        Profile::SvH3 => 1.121_001_180_787_377,
        Profile::SvH4 => 1.060_759_953_542_426,
        Profile::TylerA | Profile::TylerAC => 1.,
    }
}

/// The least of [`stop_distance`] over `u` from `w` to `w + v_max` (the
/// coast the other way within `v_max`). Where the acceleration sets
/// `t_min` (`u >= u_c`) the distance grows with `u`, so that piece's least
/// is at its start. Where the jerk does (up to `4w`, or `u_c`, or `w +
/// v_max`, if less), the distance is `w^(3/2)` times a function of `k =
/// u/w` alone (`t_min(u) = sqrt(c u)`), with one minimum, at
/// [`least_stop_ratio`], and growing past it: so that piece's least is at
/// `k w`, or at its end where that is before it. The result is lowered by
/// 1e-9 of itself, so that the check it makes is never stricter than the
/// solve.
fn least_stop(profile: Profile, lim: crate::jerk::RegionLimits, w: f64, v_max: f64) -> f64 {
    let d = |u: f64| stop_distance(profile, lim, w, u);
    let hi = w + v_max.max(0.);
    let uc = lim.uc();
    let mut best = d(w);
    // (Past 4w neither piece has its least, and the shape's formula loses
    // the small distances there to cancellation.)
    if w < uc && uc < hi.min(4. * w) {
        best = best.min(d(uc));
    }
    let end = (4. * w).min(uc).min(hi);
    if end > w {
        best = best.min(d((least_stop_ratio(profile) * w).min(end)));
    }
    best * (1. - 1e-9)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// [`sin_cos`] is within 2 ulps of libm's `sin` and `cos` over
    /// `[0, 2π]`, and 1e-25 near their zeros (the part of `π/2` the
    /// reduction leaves out, 4e-27 a quarter turn), at 200,000 points and
    /// at the quarter turns.
    #[test]
    fn sin_cos_is_libms_to_two_ulps() {
        let ulp = |x: f64| x.abs().next_up() - x.abs() + 0.5e-25;
        let n = 200_000;
        let quarters = (0..=4).map(|k| f64::from(k) * PI / 2.);
        for theta in (0..=n)
            .map(|i| 2. * PI * f64::from(i) / f64::from(n))
            .chain(quarters)
        {
            let (s, c) = sin_cos(theta);
            let (ls, lc) = (theta.sin(), theta.cos());
            assert!((s - ls).abs() <= 2. * ulp(ls), "sin {theta}: {s} {ls}");
            assert!((c - lc).abs() <= 2. * ulp(lc), "cos {theta}: {c} {lc}");
        }
    }

    /// The start is within 2.1e-6 of Kepler's `θ` (`θ - sin θ = m`,
    /// solved here by bisection to adjacent doubles, `θ - sin θ` from its
    /// series below 0.1, where the difference cancels) over `m` in `(0,
    /// π]` (its cube root within 1e-9 of `f64::cbrt` over 1.7^±300), and
    /// the fraction solves TylerB's shape to its rounding.
    #[test]
    fn the_kepler_start_and_fraction_solve_the_shape() {
        let excess = |t: f64| {
            if t < 0.1 {
                let t2 = t * t;
                t * t2 / 6. * (1. - t2 / 20. * (1. - t2 / 42. * (1. - t2 / 72.)))
            } else {
                t - t.sin()
            }
        };
        let solve = |m: f64| {
            let (mut lo, mut hi) = (0., PI);
            loop {
                let mid = 0.5 * (lo + hi);
                if mid <= lo || mid >= hi {
                    return mid;
                }
                if excess(mid) < m {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
        };
        for k in 1..=20_000 {
            // Down to 1e-12 near 0, where the start's cube root matters.
            let m = PI * (f64::from(k) / 20_000.).powi(4);
            let theta = solve(m);
            assert!(
                (kepler_start(m) - theta).abs() <= 2.1e-6 * theta,
                "{m}: {} against {theta}",
                kepler_start(m)
            );
        }
        for k in -300..=300 {
            let x = 1.7f64.powi(k);
            let root = x.cbrt();
            assert!((rough_cbrt(x) - root).abs() <= 1e-9 * root, "{x}");
        }
        for k in 0..=20_000 {
            let y = f64::from(k) / 20_000.;
            let x = kepler_fraction(y);
            let shape = x - (2. * PI * x).sin() / (2. * PI);
            assert!((0. ..=1.).contains(&x), "{y}: {x}");
            assert!(
                (shape - y).abs() <= 4. * f64::EPSILON,
                "{y}: {x} gives {shape}"
            );
        }
    }

    /// Over seeded moves of every profile and random times, the exact
    /// range holds every sampled position and is within 1e-9 of the
    /// sampled extremes (a grid of 20 000 points over T: the sampled
    /// maximum misses the true one by at most `a (T/20000)²/8`, about
    /// 1e-9 for these moves, plus rounding).
    #[test]
    fn the_range_holds_every_sample_and_is_reached() {
        let mut rng = crate::TestRng::new(0x7a9e);
        let mut checked = 0;
        for _ in 0..3000 {
            let p = Profile::ALL[rng.below(6)];
            let af = if p.accelerated_frame() {
                rng.range(-0.05, 0.05)
            } else {
                0.
            };
            let m = Move::new(rng.range(-2., 2.), rng.range(-2., 2.), 0.67, 0.2)
                .velocities(rng.range(-0.6, 0.6), rng.range(-0.6, 0.6))
                .final_accel(af);
            let t = rng.range(2., 30.);
            let Ok(s) = Solution::solve(p, &m, 0., t) else {
                continue;
            };
            let (lo, hi) = s.position_range();
            let n = 20_000;
            let (mut slo, mut shi) = (f64::INFINITY, f64::NEG_INFINITY);
            for i in 0..=n {
                let x = s.position(t * f64::from(i) / f64::from(n));
                slo = slo.min(x);
                shi = shi.max(x);
            }
            let tol = 1e-12;
            assert!(lo <= slo + tol && shi <= hi + tol, "{p} {m:?} {t}");
            let near = 0.2 * (t / f64::from(n)).powi(2) + 1e-12;
            assert!(
                slo - lo <= near && hi - shi <= near,
                "{p} {m:?} {t}: {lo} {slo} {shi} {hi}"
            );
            checked += 1;
        }
        assert!(checked > 1000, "{checked}");
    }

    /// Where the jerk sets the region's length over the whole search, the
    /// least stop is the braking to rest's times the shape's own ratio
    /// (0.97525 TylerB, 0.99045 SvH3, 0.99549 SvH4, less the 1e-9 it is
    /// lowered by), and the distance grows on either side of its `k`.
    #[test]
    fn the_least_stops_ratio_is_each_shapes() {
        for (profile, ratio) in [
            (Profile::TylerB, 0.975_249_476_180_498_6),
            (Profile::SvH3, 0.990_452_078_379_547),
            (Profile::SvH4, 0.995_492_325_741_509),
        ] {
            // u_c far above 4w: the jerk sets every region's length.
            let lim = crate::jerk::RegionLimits::new(1., profile.jerk_factor(), 1e-3);
            let w = 0.5;
            let least = least_stop(profile, lim, w, 10.);
            let rest = stop_distance(profile, lim, w, w);
            assert!(
                (least / rest - ratio * (1. - 1e-9)).abs() <= 1e-12,
                "{profile:?}: {}",
                least / rest
            );
            let k = least_stop_ratio(profile) * w;
            let at = stop_distance(profile, lim, w, k);
            for side in [k * (1. - 1e-3), k * (1. + 1e-3)] {
                assert!(
                    stop_distance(profile, lim, w, side) > at,
                    "{profile:?} {side}"
                );
            }
        }
    }

    /// The least stop under a jerk limit, against a dense scan of `u` from
    /// `w` to `w + v_max` (2,000 points, and 2,000 more from `w` to
    /// `2w`): never above the scan's least, and within 1e-6 of it; at any
    /// scale of `w` against `v_max` and `u_c` (from 1e-300 to 1e300), in
    /// bounded time.
    #[test]
    fn the_least_stop_is_the_scans_least() {
        for profile in [Profile::TylerB, Profile::SvH3, Profile::SvH4] {
            for (w, v_max, am, j) in [
                (0.3, 0.8, 0.1, 0.002),
                (0.3, 0.8, 0.1, 10.),
                (0.3, 0.8, 0.1, 0.05),
                (1e-3, 1e3, 1., 1.),
                (2., 0.5, 0.01, 1e-4),
            ] {
                let lim = crate::jerk::RegionLimits::new(am, profile.jerk_factor(), j);
                let least = least_stop(profile, lim, w, v_max);
                let scan = (0..=2000)
                    .flat_map(|i| {
                        let x = f64::from(i) / 2000.;
                        [w + v_max * x, w * (1. + x)]
                    })
                    .filter(|&u| u <= w + v_max)
                    .map(|u| stop_distance(profile, lim, w, u))
                    .fold(f64::INFINITY, f64::min);
                assert!(least <= scan, "{profile:?} {w} {v_max}: {least} {scan}");
                assert!(
                    scan - least <= 1e-6 * scan,
                    "{profile:?} {w} {v_max}: {least} {scan}"
                );
            }
            for (w, v_max) in [(1e-300, 1.), (1., 1e300), (1e300, 1e300), (1e-300, 1e300)] {
                let lim = crate::jerk::RegionLimits::new(0.1, profile.jerk_factor(), 0.01);
                let least = least_stop(profile, lim, w, v_max);
                assert!(
                    least >= 0. && least <= 0.5 * w * lim.t_min(w),
                    "{w} {v_max} {least}"
                );
            }
        }
    }

    /// Every plan of a plain move, at any time it can be made, lies
    /// within [`plain_bound`]: seeded moves of every profile (a jerk limit
    /// on half of the smooth ones), 20 times each.
    #[test]
    fn every_plan_is_within_the_plain_bound() {
        let mut rng = crate::TestRng::new(0xb0d);
        let mut checked = 0;
        for _ in 0..2000 {
            let p = Profile::ALL[rng.below(6)];
            let mut m = Move::new(rng.range(-2., 2.), rng.range(-2., 2.), 0.67, 0.2)
                .velocities(rng.range(-0.6, 0.6), rng.range(-0.6, 0.6));
            if p.smooth() && rng.chance(0.5) {
                m = m.jerk_limit(rng.range(0.01, 1.));
            }
            let (lo, hi) = plain_bound(p, &m, 0.).unwrap();
            for _ in 0..20 {
                let Ok(s) = Solution::solve(p, &m, 0., rng.range(1., 40.)) else {
                    continue;
                };
                let (a, b) = s.position_range();
                assert!(lo <= a && b <= hi, "{p} {m:?}: [{a}, {b}] in [{lo}, {hi}]");
                checked += 1;
            }
        }
        assert!(checked > 10_000, "{checked}");
    }

    /// Where a jerk-limited move has one motion at `T`, the range of the
    /// plan the solve makes then lies within the margin of the range of
    /// the motion found from the candidate, on both sides.
    #[test]
    fn the_one_motions_range_is_the_solves_within_its_margin() {
        let mut rng = crate::TestRng::new(0x0e1);
        let mut checked = 0;
        for _ in 0..20_000 {
            let p = [
                Profile::TylerB,
                Profile::TylerC,
                Profile::SvH3,
                Profile::SvH4,
            ][rng.below(4)];
            let (v_max, a_max) = (rng.range(0.1, 1.), rng.range(0.05, 0.5));
            let j = a_max * a_max / v_max * 10f64.powf(rng.range(-1., 1.));
            let d = rng.range(-1., 1.) * 10f64.powf(rng.range(-2., 1.5));
            let v0 = rng.range(-0.9, 0.9) * v_max;
            let vf = if rng.chance(0.5) {
                0.
            } else {
                rng.range(-0.9, 0.9) * v_max
            };
            let m = Move::new(0., d, v_max, a_max)
                .velocities(v0, vf)
                .jerk_limit(j);
            let lim = crate::jerk::RegionLimits::of(p, &m, j);
            let Some(c) = crate::jerk::fixed_end_time(v0, vf, d, v_max, lim) else {
                continue;
            };
            let t = c.time * (1. + 10f64.powf(rng.range(-9., -1.)));
            let at = crate::jerk::Problem {
                v0,
                v_end: vf,
                dp: d,
                t_total: t,
                v_max,
                lim,
            };
            let Some(one) = c.unique_motion(&at) else {
                continue;
            };
            let ((lo, hi), margin) = unique_range(p, &m, t, j, one).expect("its plan is made");
            let (s_lo, s_hi) = Solution::solve(p, &m, 0., t).unwrap().position_range();
            assert!(
                (s_lo - lo).abs() <= margin && (s_hi - hi).abs() <= margin,
                "{p} {m:?} {t}: {lo} {hi} {margin} against {s_lo} {s_hi}"
            );
            checked += 1;
        }
        assert!(checked > 5_000, "{checked}");
    }
}
