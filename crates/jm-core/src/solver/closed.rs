//! Closed-form feasibility: for which total times `T` can one axis make its
//! move? (The analysis behind the fastest-time search, memo Step 11.)
//!
//! Every profile but TylerC shares Tyler's three-region solve with a mean
//! acceleration `am`, so an axis is feasible at `T` exactly when a
//! bang-coast-bang motion at `±am` with coast velocity `|v2| <= v_max` makes
//! the move in `T`. Write the target as polynomials in the solve's own time
//! `τ`: the position change `dp(τ) = c0 + c1 τ + c2 τ²` and the target
//! velocity `vF(τ) = d0 + d1 τ` (a fixed target, a moving one, or one that
//! accelerates; Posicast's inner move is the same with `T = τ + 2 t_before`).
//! Every condition of the memo's trial is then a polynomial of degree two at
//! most in `τ`:
//!
//! - Figure 1's boundary, `Q_up(τ) >= 0` and `Q_lo(τ) >= 0`;
//! - the coast velocity at `±v_max`, where the motion that coasts at `v_max`
//!   makes exactly the move: `v_max τ - ((v_max-v0)² + (v_max-vF)²)/(2am) = dp`;
//! - the target's own speed, `|vF(τ)| <= v_max`, and `am τ >= |vF - v0|`.
//!
//! Between consecutive roots of these polynomials the trial's answer cannot
//! change, so the feasible times are a finite union of intervals
//! ([`Windows`]); one trial inside each interval classifies it.
//!
//! For a target without acceleration (`c2 = d1 = 0`, the common case) the
//! structure is simpler and needs no trial at all. With `D_max(τ)` the largest
//! displacement reachable in `τ` (ending at `vF`, within `am` and `v_max`),
//! `g_up = D_max - dp` is convex: a quadratic up to the time the fastest
//! motion reaches `v_max`, then linear with slope `v_max - c1 >= 0`. So the
//! infeasible set `{g_up < 0}` is one interval, and likewise `{g_lo < 0}` for
//! the smallest displacement. The feasible times are `[T0, ∞)` less these two
//! gaps: an up-set `[T*, ∞)` unless a gap lies past `T*` (the memo's
//! footnote 5, where feasibility is not monotone in `T`).
//!
//! The analysis only proposes; the search confirms every answer with the
//! memo's own trial (see [`crate::search`]).
//!
//! Layer 2 (the solver): uses the model, [`crate::solve`] and [`crate::posicast`].

use crate::jerk::{self, RegionLimits};
use crate::posicast::{Posicast, Problem};
use crate::problem::Move;
use crate::profile::Profile;
use crate::solve::Solution;

/// Most intervals a feasible set can have here: `lo` and at most 22 roots
/// (12, and the accelerated frame's 10 more) bound 23 pieces, and feasible
/// pieces that touch are merged, so at most 12.
const MAX_WINDOWS: usize = 12;

/// The feasible total times of one axis: sorted, disjoint intervals
/// `[lo, hi]`, the last possibly unbounded (`hi = ∞`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Windows {
    w: [(f64, f64); MAX_WINDOWS],
    len: usize,
}

impl Windows {
    pub(crate) const EMPTY: Windows = Windows {
        w: [(0., 0.); MAX_WINDOWS],
        len: 0,
    };

    /// Appends `[a, b]`, merging it with the last interval when they touch.
    #[inline(always)]
    fn push(&mut self, a: f64, b: f64) {
        if !(a <= b) {
            return;
        }
        if self.len > 0 && a <= self.w[self.len - 1].1 {
            self.w[self.len - 1].1 = self.w[self.len - 1].1.max(b);
        } else if self.len < MAX_WINDOWS {
            self.w[self.len] = (a, b);
            self.len += 1;
        }
    }

    /// The one interval `[0, hi]`.
    pub(crate) fn up_to(hi: f64) -> Windows {
        let mut w = Windows::EMPTY;
        w.push(0., hi);
        w
    }

    /// Whether the feasible set is `[T*, ∞)`: feasibility is monotone in `T`.
    #[must_use]
    pub(crate) fn is_up_set(&self) -> bool {
        self.len == 1 && self.w[0].1 == f64::INFINITY
    }

    /// The intervals, in increasing order.
    pub(crate) fn iter(&self) -> impl Iterator<Item = (f64, f64)> + '_ {
        self.w[..self.len].iter().copied()
    }
}

/// What the analysis found, as the search reads it: the common up-set
/// `[T*, ∞)` by its start alone (a value kept in registers), or the
/// intervals, which are stored (in the caller's scratch) only on that path.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Feasible<'w> {
    /// `[T*, ∞)`: feasibility is monotone in `T`.
    From(f64),
    /// Any other set (none, several intervals, or one bounded one).
    Windows(&'w Windows),
}

impl<'w> Feasible<'w> {
    /// From intervals, the up-set by its start.
    pub(crate) fn of(w: &'w Windows) -> Feasible<'w> {
        if w.is_up_set() {
            Feasible::From(w.w[0].0)
        } else {
            Feasible::Windows(w)
        }
    }

    /// As intervals.
    #[cfg(test)]
    fn windows(self) -> Windows {
        match self {
            Feasible::From(t) => {
                let mut w = Windows::EMPTY;
                w.push(t, f64::INFINITY);
                w
            }
            Feasible::Windows(w) => *w,
        }
    }
}

/// One axis's target as polynomials in the solve's time `τ` (module docs).
#[derive(Debug, Clone, Copy)]
struct Poly {
    v0: f64,
    am: f64,
    v_max: f64,
    /// `dp(τ) = c[0] + c[1] τ + c[2] τ²`.
    c: [f64; 3],
    /// `vF(τ) = d[0] + d[1] τ`.
    d: [f64; 2],
    /// What Posicast's convolution adds to `vF` where it reads past the
    /// inner trajectory's end (`af*(t_after + P/4)`; 0 for a plain axis):
    /// that velocity must be within `v_max` too.
    read: f64,
}

/// The target position and velocity at output time `T` as polynomials in
/// `T` (the moving target's `pfp`, `vfp`): `([P0, P1, P2], [V0, V1])`.
#[inline(always)]
fn target_poly(m: &Move, tf: f64) -> ([f64; 3], [f64; 2]) {
    if tf == 0. {
        ([m.pf, 0., 0.], [m.vf, 0.])
    } else {
        let v = m.vf - m.af * tf;
        (
            [m.pf - m.vf * tf + 0.5 * m.af * tf * tf, v, 0.5 * m.af],
            [v, m.af],
        )
    }
}

/// `p(τ + s)` for a quadratic `p`.
fn compose(p: [f64; 3], s: f64) -> [f64; 3] {
    [p[0] + p[1] * s + p[2] * s * s, p[1] + 2. * p[2] * s, p[2]]
}

/// The feasible total times of a plain axis (no Posicast) at target time
/// `tf`, or `None` for TylerC, whose real-velocity check is not polynomial.
///
/// The trial classifies the intervals; for a target without acceleration
/// none is needed. (The search reads [`plain_feasible`]; this is its
/// answer as intervals, for the tests.)
#[cfg(test)]
#[must_use]
pub(crate) fn plain(profile: Profile, m: &Move, tf: f64) -> Option<Windows> {
    plain_feasible(profile, m, tf, &mut None).map(Feasible::windows)
}

/// [`plain`] as the search reads it; intervals other than an up-set are
/// stored in `scratch`.
#[inline(always)]
pub(crate) fn plain_feasible<'w>(
    profile: Profile,
    m: &Move,
    tf: f64,
    scratch: &'w mut Option<Windows>,
) -> Option<Feasible<'w>> {
    // The analysis below is of the memo's regions at full a_m, not of
    // jerk-limited ones ([`jerk_rest_time`] and the search cover those).
    if m.j_max.is_some() {
        return None;
    }
    if profile.accelerated_frame() {
        return None;
    }
    let poly = Poly::plain(profile, m, tf, 0.);
    let trial = |t| Solution::trial(profile, m, tf, t).unwrap_or(false);
    poly.windows(0., 0., trial, scratch)
}

/// The feasible total times of a Posicast axis, or `None` for TylerC.
///
/// The Posicast inner move (memo Steps 23–26) starts at `p0 + v0*t_before` and runs for
/// `τ = T - 2*t_before`; its target is the output's target at `T` moved back
/// by `t_after`. (The search reads [`posicast_feasible`]; this is its
/// answer as intervals, for the tests.)
#[cfg(test)]
#[must_use]
pub(crate) fn posicast(
    profile: Profile,
    m: &Move,
    pc: &Posicast,
    tf: f64,
    dt: f64,
) -> Option<Windows> {
    posicast_feasible(profile, m, pc, tf, dt, &mut None).map(Feasible::windows)
}

/// [`posicast`] as the search reads it; intervals other than an up-set are
/// stored in `scratch`.
#[inline(always)]
pub(crate) fn posicast_feasible<'w>(
    profile: Profile,
    m: &Move,
    pc: &Posicast,
    tf: f64,
    dt: f64,
    scratch: &'w mut Option<Windows>,
) -> Option<Feasible<'w>> {
    // Its analysis is of the memo's regions at full a_m, not of
    // jerk-limited ones (the memo's search covers those).
    if m.j_max.is_some() {
        return None;
    }
    if profile.accelerated_frame() {
        return None;
    }
    let tb = pc.lead(dt);
    let s = 2. * tb;
    let (p, v) = target_poly(m, tf);
    // The inner target at output time T: pfp - vfp*ta + af*ta²/2, vfp - af*ta,
    // less the bisector correction af*P²/32 (posicast.rs).
    let pq = [
        p[0] - v[0] * tb + 0.5 * m.af * tb * tb - m.af * pc.mode.period * pc.mode.period / 32.,
        p[1] - v[1] * tb,
        p[2],
    ];
    let vq = [v[0] - m.af * tb, v[1]];
    let c = compose(pq, s);
    let d = [vq[0] + vq[1] * s, vq[1]];
    let poly = Poly {
        v0: m.v0,
        am: profile.mean_accel(m.a_max, 0.),
        v_max: m.v_max,
        c: [c[0] - (m.p0 + m.v0 * tb), c[1], c[2]],
        d,
        read: m.af * (tb + 0.25 * pc.mode.period),
    };
    let problem = Problem {
        profile,
        mv: m,
        pc,
        tf,
        dt,
    };
    let trial = |t| problem.feasible(t).unwrap_or(false);
    poly.windows(0.5 * dt, s, trial, scratch)
}

/// The fastest continuous time of a jerk-limited move from rest to rest
/// (`v0 = vf = af = 0`, `tf = 0`), in closed form
/// ([`jerk::Problem::rest_to_rest_time`]); `None` for any other move.
pub(crate) fn jerk_rest_time(profile: Profile, m: &Move, tf: f64, j_max: f64) -> Option<f64> {
    let rest = m.v0 == 0. && m.vf == 0. && m.af == 0. && tf == 0. && profile.smooth();
    rest.then(|| {
        jerk::Problem::rest_to_rest_time(m.pf - m.p0, m.v_max, RegionLimits::of(profile, m, j_max))
    })
}

/// A time after which an accelerated-frame axis (TylerC, TylerAC) cannot
/// be feasible, plus `extra`, or infinity where none is known.
///
/// A moving target that accelerates (`tf != 0`, `af != 0`) passes `v_max`
/// for good at `tf + (±v_max - vf)/af`, and a motion that ends on it then
/// is infeasible (its end velocity is the target's). The feasible times of
/// such an axis are then one window that closes, which the memo's doubling
/// can jump over; the search scans up to this time instead. `extra` is
/// what a Posicast or shaped axis adds (its inner move ends that much
/// earlier). Every other axis gives infinity (it has a closed form, or its
/// feasible times do not end).
#[must_use]
pub(crate) fn horizon(profile: Profile, m: &Move, tf: f64, extra: f64) -> f64 {
    if !profile.accelerated_frame() || tf == 0. || m.af == 0. {
        return f64::INFINITY;
    }
    let t = tf + (m.v_max.copysign(m.af) - m.vf) / m.af + extra;
    if t.is_finite() {
        t
    } else {
        f64::INFINITY
    }
}

/// The times at which an accelerated-frame axis (TylerC, TylerAC) meets
/// every condition of its trial but the real-velocity check: a superset of
/// its feasible times, as intervals, or `None` where the polynomials are
/// not finite.
///
/// In Tyler's accelerated frame the move is a plain one toward a target
/// whose position and velocity are still polynomials in `T` (less
/// `af T²/2` and `af T`), so the trial's polynomial conditions have the
/// same roots as a plain axis's, and the real target speed `|vfp| <= v_max`
/// adds two; between roots the frame's part of the trial cannot change.
/// The real-velocity check (not polynomial) can only take times away; the
/// search scans each interval for the first multiple of `dt` that passes
/// it too.
#[must_use]
pub(crate) fn accelerated_windows(profile: Profile, m: &Move, tf: f64) -> Option<Windows> {
    // Its analysis is of the memo's regions at full a_m, not of
    // jerk-limited ones (the memo's search covers those).
    if m.j_max.is_some() {
        return None;
    }
    if !profile.accelerated_frame() {
        return None;
    }
    let v = target_poly(m, tf).1;
    let poly = Poly::plain(profile, m, tf, m.af);
    if !poly.finite() {
        return None;
    }
    // The real target speed at v_max, and the coast velocity of the
    // same-sign regions at ±v_max: in the frame the target's velocity
    // itself can pass v_max, so v2 = (2e am dp - dv (v0 + vF)) /
    // (2(e am T - dv)) can too. Each is a quadratic in T (see `Step8` in
    // the solve).
    let mut extra = [f64::NAN; 10];
    if v[1] != 0. {
        extra[0] = (m.v_max - v[0]) / v[1];
        extra[1] = (-m.v_max - v[0]) / v[1];
    }
    let (am, v0, [c0, c1, c2], [d0, d1]) = (poly.am, m.v0, poly.c, poly.d);
    let mut k = 2;
    for e in [1f64, -1.] {
        for w in [m.v_max, -m.v_max] {
            let (r, nr) = roots(
                2. * e * am * c2 - d1 * d1,
                2. * e * am * c1 - 2. * d0 * d1 - 2. * w * e * am + 2. * w * d1,
                2. * e * am * c0 - d0 * d0 + v0 * v0 + 2. * w * d0 - 2. * w * v0,
            );
            extra[k..k + nr].copy_from_slice(&r[..nr]);
            k += 2;
        }
    }
    let trial = |t| Solution::frame_feasible(profile, m, tf, t);
    Some(poly.windows_general(0., 0., trial, &extra))
}

/// Real roots of `a x² + b x + c` (a linear or constant polynomial too).
#[inline(always)]
fn roots(a: f64, b: f64, c: f64) -> ([f64; 2], usize) {
    if a == 0. {
        return if b == 0. {
            ([0.; 2], 0)
        } else {
            ([-c / b, 0.], 1)
        };
    }
    let disc = b * b - 4. * a * c;
    if !(disc >= 0.) {
        return ([0.; 2], 0);
    }
    let q = -0.5 * (b + disc.sqrt().copysign(b));
    if q == 0. {
        ([0., 0.], 1)
    } else {
        ([q / a, c / q], 2)
    }
}

/// `{τ >= T0 : D_max(τ) - c - k τ < 0}` for a target moving at constant
/// velocity `vf` (`dp = c + k τ`), as `(start, end)`; see the module docs.
/// `inv_am` is `1/am`.
///
/// Written so that its one square root and its one division do not wait
/// for each other or for `1/am`: this is the fastest-time path's critical
/// chain. The roots are proposals only (the search confirms its answer with
/// the memo's trial), so their rounding differs harmlessly from the
/// textbook forms.
#[inline(always)]
fn gap(v0: f64, vf: f64, c: f64, k: f64, am: f64, inv_am: f64, v_max: f64) -> Option<(f64, f64)> {
    let dv = vf - v0;
    let t0 = dv.abs() * inv_am;
    let tv = (2. * v_max - v0 - vf) * inv_am;
    // Quadratic piece on [T0, Tv]: am/4 τ² + b τ + e with
    // e = -dv²/(4am) - c, roots 2(-b ± sqrt(b² - am e))/am, and
    // b² - am e = b² + dv²/4 + am c (no division before the root).
    let b = 0.5 * (v0 + vf) - k;
    let disc = b * b + 0.25 * dv * dv + am * c;
    let quad = if disc > 0. {
        let r = disc.sqrt();
        let two = 2. * inv_am;
        let (x, y) = ((-b - r) * two, (r - b) * two);
        Some((x.max(t0), y.min(tv))).filter(|(s, e)| s < e)
    } else {
        None
    };
    // Linear piece on [Tv, ∞): (v_max - k) τ - K with
    // K = ((v_max - v0)² + (v_max - vf)²)/(2am) + c; its root K/slope as
    // one division.
    let slope = v_max - k;
    let big_k_am = 0.5 * ((v_max - v0) * (v_max - v0) + (v_max - vf) * (v_max - vf)) + c * am;
    let lin_end = if slope > 0. {
        big_k_am / (slope * am)
    } else if big_k_am > 0. {
        f64::INFINITY
    } else {
        f64::NEG_INFINITY
    };
    let lin = (lin_end > tv).then_some((tv, lin_end));
    match (quad, lin) {
        (Some((s, _)), Some((_, e))) => Some((s, e)),
        (q, l) => q.or(l),
    }
}

/// Takes a gap out of the feasible set from `cur` on: the interval before it
/// (if any) goes to `scratch`, and `cur` moves past it.
#[inline(always)]
fn pass_gap(g: Option<(f64, f64)>, cur: &mut f64, shift: f64, scratch: &mut Option<Windows>) {
    let Some((gs, ge)) = g else { return };
    if ge <= *cur {
        return;
    }
    // A gap that starts within rounding of `cur` starts at `cur` (T0 and a
    // root that equals it are computed differently).
    if gs > *cur + 1e-12 * *cur {
        scratch
            .get_or_insert(Windows::EMPTY)
            .push(*cur + shift, gs + shift);
    }
    // max(cur, ge) (ge > cur here, unless ge is NaN: then cur).
    if ge > *cur {
        *cur = ge;
    }
}

impl Poly {
    /// A plain axis's target at output time `T`, in a frame accelerating
    /// at `frame_af` (Tyler's accelerated frame; 0 for the other profiles):
    /// less `frame_af T²/2` and `frame_af T`.
    #[inline(always)]
    fn plain(profile: Profile, m: &Move, tf: f64, frame_af: f64) -> Poly {
        let (p, v) = target_poly(m, tf);
        Poly {
            v0: m.v0,
            am: profile.mean_accel(m.a_max, m.af),
            v_max: m.v_max,
            c: [p[0] - m.p0, p[1], p[2] - 0.5 * frame_af],
            d: [v[0], v[1] - frame_af],
            read: 0.,
        }
    }

    /// Whether every coefficient is finite and `am > 0`, all at once (the
    /// sum is 0 exactly when every value is finite).
    #[inline(always)]
    fn finite(&self) -> bool {
        let [c0, c1, c2] = self.c;
        let [d0, d1] = self.d;
        let z = crate::problem::zero_if_finite;
        let zero = z(c0) + z(c1) + z(c2) + (z(d0) + z(d1) + z(self.am));
        self.am > 0. && zero == 0.
    }

    /// The feasible set for `τ >= lo`, moved to output time by `shift`.
    /// `trial` (in output time) classifies the intervals of the general case.
    /// `None` where the polynomials are not finite.
    #[inline(always)]
    fn windows<'w>(
        self,
        lo: f64,
        shift: f64,
        trial: impl FnMut(f64) -> bool,
        scratch: &'w mut Option<Windows>,
    ) -> Option<Feasible<'w>> {
        // All at once: the sum is 0 exactly when every value is finite.
        if !self.finite() {
            return None;
        }
        Some(if self.c[2] == 0. && self.d[1] == 0. {
            self.windows_constant_velocity(lo, shift, scratch)
        } else {
            Feasible::of(scratch.insert(self.windows_general(lo, shift, trial, &[])))
        })
    }

    /// The no-trial case (module docs): `[max(T0, lo), ∞)` less two gaps.
    /// The intervals go to `scratch` only where the set is not an up-set.
    #[inline(always)]
    fn windows_constant_velocity<'w>(
        &self,
        lo: f64,
        shift: f64,
        scratch: &'w mut Option<Windows>,
    ) -> Feasible<'w> {
        let (v0, vf, c, k) = (self.v0, self.d[0], self.c[0], self.c[1]);
        let (am, vm) = (self.am, self.v_max);
        let inv_am = 1. / am;
        let (mut a, mut b) = (
            gap(v0, vf, c, k, am, inv_am, vm),
            gap(-v0, -vf, -c, -k, am, inv_am, vm),
        );
        if let (Some(x), Some(y)) = (a, b) {
            if y.0 < x.0 {
                (a, b) = (b, a);
            }
        }
        // The two gaps in order, written out (a loop over them kept them in
        // memory). `scratch` is `None` on entry and stays so while the set
        // is an up-set.
        let mut cur = ((vf - v0).abs() * inv_am).max(lo);
        pass_gap(a, &mut cur, shift, scratch);
        pass_gap(b, &mut cur, shift, scratch);
        match (scratch.is_none(), cur.is_finite()) {
            (true, true) => Feasible::From(cur + shift),
            (_, finite) => {
                let w = scratch.get_or_insert(Windows::EMPTY);
                if finite {
                    w.push(cur + shift, f64::INFINITY);
                }
                Feasible::Windows(w)
            }
        }
    }

    /// The general case: every root of the trial's polynomials, and one trial
    /// per interval between them.
    ///
    /// Takes its arguments by value and is not inlined, so that the caller
    /// builds them only on this path (by reference, they were stored to
    /// memory on every call, the common constant-velocity one too).
    /// `extra` are further roots where the trial may change (the
    /// accelerated frame's real target speed).
    #[inline(never)]
    fn windows_general(
        self,
        lo: f64,
        shift: f64,
        mut trial: impl FnMut(f64) -> bool,
        extra: &[f64],
    ) -> Windows {
        let mut w = Windows::EMPTY;
        let (am, vm, v0) = (self.am, self.v_max, self.v0);
        let [c0, c1, c2] = self.c;
        let [d0, d1] = self.d;
        let (y0, y1) = (d0 - v0, d1);
        let (m0, n0) = (vm - d0, vm + d0);
        let r = self.read;
        let polys: [[f64; 3]; 10] = [
            [0., d1, d0 + r - vm],
            [0., d1, d0 + r + vm],
            [0., am - y1, -y0],
            [0., am + y1, y0],
            [0., d1, d0 - vm],
            [0., d1, d0 + vm],
            [
                am * am + 2. * am * y1 - y1 * y1 - 4. * am * c2,
                2. * am * y0 - 2. * y0 * y1 - 4. * am * (c1 - v0),
                -y0 * y0 - 4. * am * c0,
            ],
            [
                am * am - 2. * am * y1 - y1 * y1 + 4. * am * c2,
                -2. * am * y0 - 2. * y0 * y1 + 4. * am * (c1 - v0),
                -y0 * y0 + 4. * am * c0,
            ],
            [
                -d1 * d1 / (2. * am) - c2,
                vm + m0 * d1 / am - c1,
                -((vm - v0) * (vm - v0) + m0 * m0) / (2. * am) - c0,
            ],
            [
                d1 * d1 / (2. * am) - c2,
                -vm + n0 * d1 / am - c1,
                ((vm + v0) * (vm + v0) + n0 * n0) / (2. * am) - c0,
            ],
        ];
        let mut pts = [0.; 33];
        pts[0] = lo;
        let mut n = 1;
        for &x in extra.iter().take(10) {
            if x > lo && x.is_finite() {
                pts[n] = x;
                n += 1;
            }
        }
        for [a, b, c] in polys {
            let (r, nr) = roots(a, b, c);
            for &x in &r[..nr] {
                if x > lo && x.is_finite() {
                    pts[n] = x;
                    n += 1;
                }
            }
        }
        let pts = &mut pts[..n];
        pts.sort_unstable_by(f64::total_cmp);
        for i in 0..n {
            let a = pts[i];
            let (b, probe) = if i + 1 < n {
                (pts[i + 1], 0.5 * (a + pts[i + 1]))
            } else {
                (f64::INFINITY, a + a.max(1.))
            };
            if b > a && trial(probe + shift) {
                w.push(a + shift, b + shift);
            }
        }
        w
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mode::Mode;

    /// A rest-to-rest move's feasible times are an up-set from the
    /// optimum, `2*sqrt(1/0.2)` for this step.
    #[test]
    fn a_step_is_feasible_from_its_optimum_on() {
        let w = plain(Profile::TylerA, &Move::new(0.0, 1.0, 0.67, 0.2), 0.0).unwrap();
        assert!(w.is_up_set());
        let (lo, hi) = w.iter().next().unwrap();
        assert!((lo - 4.47213595499958).abs() < 1e-9 && hi.is_infinite()); // 2*sqrt(1/0.2)
    }

    /// Coasting through a fixed target at 0.6: feasible from 0.48 s to
    /// 0.52 s, then not until 11.48 s (the mirror cannot stay near pf).
    #[test]
    fn coasting_through_a_target_has_two_windows() {
        let m = Move::new(0.0, 0.3, 0.67, 0.2).velocities(0.6, 0.6);
        let w = plain(Profile::TylerA, &m, 0.0).unwrap();
        let v: Vec<_> = w.iter().collect();
        assert_eq!(v.len(), 2);
        assert!((v[0].0 - 0.4807).abs() < 1e-4 && (v[1].0 - 11.4772).abs() < 1e-4);
    }

    /// A Posicast step's feasible times are an up-set too.
    #[test]
    fn a_posicast_step_is_an_up_set() {
        let m = Move::new(0.0, 1.0, 0.67, 0.2);
        let pc = Posicast::new(Mode::new(1.0, 0.0));
        let w = posicast(Profile::TylerA, &m, &pc, 0.0, 0.1).unwrap();
        assert!(w.is_up_set());
    }

    fn general(p: &Poly, lo: f64, trial: impl FnMut(f64) -> bool) -> Windows {
        p.windows_general(lo, 0., trial, &[])
    }

    /// For constant-velocity targets the trial-free analysis and the general
    /// one (roots plus trials) find the same first feasible time.
    #[test]
    fn both_methods_agree_on_constant_velocity_targets() {
        let mut rng = crate::TestRng::new(7);
        let mut rnd = |lo: f64, hi: f64| rng.range(lo, hi);
        let mut checked = 0;
        for _ in 0..5000 {
            let (p0, pf) = (rnd(-5., 5.), rnd(-5., 5.));
            let m = Move::new(p0, pf, 0.67, 0.2).velocities(rnd(-0.6, 0.6), rnd(-0.6, 0.6));
            let tf = if rnd(0., 1.) < 0.5 { 0. } else { rnd(1., 20.) };
            let profile = Profile::TylerA;
            let (p, v) = target_poly(&m, tf);
            let poly = Poly {
                v0: m.v0,
                am: 0.2,
                v_max: 0.67,
                c: [p[0] - m.p0, p[1], p[2]],
                d: v,
                read: 0.,
            };
            let fast = poly.windows_constant_velocity(0., 0., &mut None).windows();
            let slow = general(&poly, 0., |t| Solution::trial(profile, &m, tf, t).unwrap());
            let (a, b) = (fast.iter().next(), slow.iter().next());
            match (a, b) {
                (Some((a, _)), Some((b, _))) => {
                    assert!((a - b).abs() <= 1e-9 * (1. + a), "{m:?} {tf} {a} {b}");
                    assert_eq!(fast.is_up_set(), slow.is_up_set(), "{m:?} {tf}");
                    checked += 1;
                }
                (None, None) => {}
                other => panic!("{m:?} {tf}: {other:?}"),
            }
        }
        assert!(checked > 4000, "{checked}");
    }

    #[test]
    fn roots_are_stable_and_complete() {
        assert_eq!(roots(0., 0., 1.).1, 0);
        assert_eq!(roots(0., 2., -4.), ([2., 0.], 1));
        let (r, n) = roots(1., -1e8, 1.);
        assert_eq!(n, 2);
        // The small root keeps full precision (no cancellation).
        assert!((r.iter().copied().fold(f64::INFINITY, f64::min) - 1e-8).abs() < 1e-22);
        assert_eq!(roots(1., 0., 1.).1, 0);
    }
}
