//! Planning from a state `(p0, v0, a0)`: the lead-in that takes the axis
//! from its own acceleration (and, outside the limits, its own velocity)
//! to where the memo's three-region plan starts, then that plan.
//!
//! # The construction
//!
//! The memo's regions 1 and 3 start and end at the acceleration of the
//! profile's frame (0, or TylerC's `af`). TylerC matches an end
//! acceleration by a frame the whole motion shares; an initial one is met
//! the same way, by the profile's own shape, but over a region of its own
//! before region 1, in which the acceleration falls from `a0` to the
//! frame's `a_s`:
//!
//! ```text
//! a(t) = a_s + (a0 - a_s) F''(τ + t, 2τ) / k,   0 <= t <= τ
//! ```
//!
//! the second half of a region of length `2τ` (`k` its peak factor): the
//! acceleration starts at exactly `a0`, level as at the shape's peak, and
//! reaches `a_s` as smoothly as region 1 leaves it. Its velocity gain is
//! `τ (a_s + (a0 - a_s)/k)`. The memo's profiles have no jerk limit, so
//! the blend's length is a choice: long enough to keep the jerk of the
//! order of the profile's own, short enough that a re-planned move does
//! not carry the old acceleration far (a blend as long as the profile's
//! region 1 of a full-speed slew overshoots a reversed target by more than
//! the move). jm takes a blend of the whole `a_max` to last an eighth of
//! the time the axis takes to reach full speed at full acceleration, and
//! a smaller change proportionally less:
//!
//! ```text
//! τ = |a0 - a_s| / a_max · v_max / (8 a_max)
//! ```
//!
//! rounded up to a whole number of `dt` (at least one), and shortened
//! where the velocity would otherwise pass `v_max` (to no less than one
//! `dt`): at the blend's end, or, where `a0` and TylerC's `a_s` have
//! opposite signs, where the acceleration crosses 0 inside it. TylerA and TylerAC step to their constant accelerations at the
//! start anyway, so for them there is no such region: `a0` is where they
//! step from.
//!
//! A state outside the limits is brought inside first: above `v_max`, the
//! lead-in brakes with a plateau `a_p` (at most `a_max`) between two more
//! such blends, `a_s → a_p → a_s`, whose velocity change is exactly the
//! excess, so that region 1 starts at `±v_max`; an `|a0|` above `a_max`
//! falls inside the limit within the first region. The lead-in is fixed
//! by the state; the memo's search then gives the fastest whole multiple of
//! `dt` for the rest, so the plan's total time is the fastest of this
//! construction (its closed forms included). With `a0` at the frame's own
//! acceleration and `|v0| <= v_max` there is no lead-in at all, and the
//! plan is the memo's, bit for bit.
//!
//! An online re-plan from the planner's own last command may start with a
//! *head* instead: the rest of the region of the profile's shape its last
//! plan is in (`AxisPlan::tail_at`), a piece `a_e + k F''(off + x, L)`
//! of that region to its end, then a hold of the acceleration it ends at
//! to the next whole step. The blend and the brake follow from there. A
//! plan re-made every cycle so goes on with the rise or the fall it is
//! in, instead of restarting it with no jerk each time (the planner's
//! rule for when not to is in the docs of `Online::update`).
//!
//! Layer 2 (the solver): uses the model and [`crate::solve`].

use crate::error::{Error, ErrorKind, Field};
use crate::posicast::{command_peak_jerk, PEAKS_REFINED};
use crate::problem::Move;
use crate::profile::{KnownShapes, Profile};
use crate::solve::Solution;

/// The most segments a lead-in has: an online re-plan's head and its
/// hold to the step grid, a blend to the frame's acceleration, then
/// (above `v_max`) a blend to a braking plateau, the plateau, and a blend
/// back.
const MAX_SEGMENTS: usize = 6;

/// The most steps of `dt` a lead-in segment may take (`2^53`).
const MAX_STEPS: f64 = 9_007_199_254_740_992.;

/// Position, velocity, acceleration and jerk at one time.
///
/// ```
/// use jm_core::{Generator, Move, Profile};
/// let plan = Generator::new(Profile::TylerB, 0.1).axis(Move::new(0.0, 1.0, 0.67, 0.2)).plan()?;
/// let s = plan.eval_axis(0, 3.2)?; // the middle of the 6.4 s move: full speed, no acceleration
/// assert!((s.p - 0.5).abs() < 1e-12 && s.a.abs() < 1e-12);
/// # Ok::<(), jm_core::Error>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Pvaj {
    /// Position.
    pub p: f64,
    /// Velocity.
    pub v: f64,
    /// Acceleration.
    pub a: f64,
    /// Jerk.
    pub j: f64,
}

impl Pvaj {
    /// Whether every value is finite.
    ///
    /// ```
    /// assert!(jm_core::Pvaj::default().is_finite());
    /// ```
    #[must_use]
    pub fn is_finite(&self) -> bool {
        self.p.is_finite() && self.v.is_finite() && self.a.is_finite() && self.j.is_finite()
    }
}

/// One segment of a lead-in: a blend of the acceleration from `a_s` to
/// `a_e` along a profile's falling half region, the rest of a region a
/// plan was already in (a *tail*, see [`Segment::tail`]), or (no profile)
/// a hold of `a_s`.
///
/// A shaped segment is a piece of one region of the profile, of length
/// `full`, from `off` into it: `a(x) = a_e + k F''(off + x, full)`, so
/// that a blend is the piece from `τ` of a region of `2τ` (where its
/// shape peaks, `k = (a_s - a_e)/k_p`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Segment {
    len: f64,
    p: f64,
    v: f64,
    a_s: f64,
    a_e: f64,
    blend: Option<Profile>,
    /// The region's scale `k`, where the piece starts in it, its length,
    /// and `F` and `F'` there (`F(off, full)`, `F'(off, full)`).
    k: f64,
    off: f64,
    full: f64,
    f_mid: f64,
    fr_mid: f64,
    /// The jerk at its start (0 at a blend's peak).
    j_s: f64,
}

impl Segment {
    const NONE: Segment = Segment {
        len: 0.,
        p: 0.,
        v: 0.,
        a_s: 0.,
        a_e: 0.,
        blend: None,
        k: 0.,
        off: 0.,
        full: 0.,
        f_mid: 0.,
        fr_mid: 0.,
        j_s: 0.,
    };

    /// A segment of length `len` from `(p, v)`.
    fn new(len: f64, (p, v): (f64, f64), a_s: f64, a_e: f64, blend: Option<Profile>) -> Segment {
        Segment::blend_with(len, (p, v), a_s, a_e, blend, |pr| pr.shape(len, 2. * len))
    }

    /// [`Segment::new`], with `F(τ, 2τ)` from `mid`.
    fn blend_with(
        len: f64,
        (p, v): (f64, f64),
        a_s: f64,
        a_e: f64,
        blend: Option<Profile>,
        mid: impl FnOnce(Profile) -> f64,
    ) -> Segment {
        Segment {
            len,
            p,
            v,
            a_s,
            a_e,
            blend,
            k: blend.map_or(0., |pr| (a_s - a_e) / pr.peak_factor()),
            off: len,
            full: 2. * len,
            f_mid: blend.map_or(0., mid),
            // F'(τ, 2τ) = τ: the shapes are symmetric about their middle.
            fr_mid: len,
            j_s: 0.,
        }
    }

    /// The rest of a region of `profile` that a plan is in: `a(x) = base +
    /// k F''(off + x, full)` from `(p, v, a)` (the state there, which the
    /// segment starts at exactly) to the region's end, where the
    /// acceleration is `base`.
    pub(crate) fn tail(
        profile: Profile,
        (k, base): (f64, f64),
        (off, full): (f64, f64),
        (p, v, a): (f64, f64, f64),
        known: Option<KnownShapes>,
    ) -> Segment {
        let [f, fr, _, fj] = KnownShapes::or_compute(known, profile, off, full);
        Segment {
            len: full - off,
            p,
            v,
            a_s: a,
            a_e: base,
            blend: Some(profile),
            k,
            off,
            full,
            f_mid: f,
            fr_mid: fr,
            j_s: k * fj,
        }
    }

    /// `(p, v)` at the end of a shaped segment, where its region ends (a
    /// blend's end too), in closed form: there `F = L²/2` and `F' = L`
    /// (the shapes are symmetric about their middle), so no shape is
    /// evaluated.
    fn region_end(&self) -> (f64, f64) {
        let (x, l, k) = (self.len, self.full, self.k);
        let dv = self.a_e * x + k * (l - self.fr_mid);
        let dp =
            self.v * x + 0.5 * self.a_e * x * x + k * (0.5 * l * l - self.f_mid - x * self.fr_mid);
        (self.p + dp, self.v + dv)
    }

    /// The velocity it gains over its whole length (for the tests).
    #[cfg(test)]
    fn gain(&self) -> f64 {
        match self.blend {
            Some(pr) => self.len * mean(pr, self.a_s, self.a_e),
            None => self.a_s * self.len,
        }
    }

    /// `(p - p_start, v - v_start, a, j)` at `x` into the segment,
    /// `0 <= x <= len`.
    fn local(&self, x: f64) -> (f64, f64, f64, f64) {
        self.local_keeping(x, &mut None)
    }

    /// [`Segment::local`], keeping the shapes it computes in `keep`.
    #[inline(always)]
    fn local_keeping(&self, x: f64, keep: &mut Option<KnownShapes>) -> (f64, f64, f64, f64) {
        let Some(pr) = self.blend else {
            let a = self.a_s;
            return (self.v * x + 0.5 * a * x * x, a * x, a, 0.);
        };
        if x == 0. {
            return (0., 0., self.a_s, self.j_s);
        }
        self.blend_local(x, KnownShapes::keep(keep, pr, self.off + x, self.full))
    }

    /// A shaped segment's [`Segment::local`] at `x > 0` from its
    /// profile's shapes there (the shape and its three derivatives at
    /// `(off + x, full)`).
    #[inline(always)]
    fn blend_local(&self, x: f64, [f, fr, fa, fj]: [f64; 4]) -> (f64, f64, f64, f64) {
        let k = self.k;
        let dv = self.a_e * x + k * (fr - self.fr_mid);
        (self.blend_rise(x, f), dv, self.a_e + k * fa, k * fj)
    }

    /// A shaped segment's `p - p_start` at `x` into it, given the shape
    /// `f = F(off + x, full)`.
    #[inline(always)]
    fn blend_rise(&self, x: f64, f: f64) -> f64 {
        let k = self.k;
        self.v * x + 0.5 * self.a_e * x * x + k * (f - self.f_mid - x * self.fr_mid)
    }

    /// `p - p_start` at `x` into the segment (the first of [`Self::local`],
    /// from the one shape it needs).
    fn local_p(&self, x: f64) -> f64 {
        let Some(pr) = self.blend else {
            return self.v * x + 0.5 * self.a_s * x * x;
        };
        if x == 0. {
            return 0.;
        }
        self.blend_rise(x, pr.shape(self.off + x, self.full))
    }

    /// Its length.
    pub(crate) fn len(&self) -> f64 {
        self.len
    }

    /// The state `x` into it, `0 <= x <= len` (for the position range).
    pub(crate) fn state(&self, x: f64) -> Pvaj {
        self.at(x)
    }

    fn at(&self, x: f64) -> Pvaj {
        self.at_keeping(x, &mut None)
    }

    /// [`Segment::at`], keeping the shapes it computes in `keep`.
    #[inline(always)]
    fn at_keeping(&self, x: f64, keep: &mut Option<KnownShapes>) -> Pvaj {
        let (dp, dv, a, j) = self.local_keeping(x, keep);
        Pvaj {
            p: self.p + dp,
            v: self.v + dv,
            a,
            j,
        }
    }
}

/// A blend's shapes that depend on its profile, its length and the step
/// alone: `F(τ, 2τ)` where its falling half starts, the shape and its
/// three derivatives at its end (`(2τ, 2τ)`), from which its end state
/// follows, and the same one step into it (`(τ + dt, 2τ)`, where an online
/// planner reads its command; unused where the blend is one step long).
/// A lead-in keeps those of its first blend, so that one built in the same
/// place with a blend of the same length (a planner re-planning every
/// cycle, whose blends keep their length for many cycles) takes them
/// instead of computing them again: the same numbers, bit for bit.
#[derive(Debug, Clone, Copy, PartialEq)]
struct BlendShapes {
    profile: Profile,
    len: f64,
    dt: f64,
    mid: f64,
    end: [f64; 4],
    step: Option<[f64; 4]>,
}

impl BlendShapes {
    fn of(profile: Profile, len: f64, dt: f64) -> BlendShapes {
        let l = 2. * len;
        BlendShapes {
            profile,
            len,
            dt,
            mid: profile.shape(len, l),
            end: profile.shapes(len + len, l),
            step: (dt < len).then(|| profile.shapes(len + dt, l)),
        }
    }
}

/// The acceleration of the profile's frame, where the memo's regions
/// start and end: TylerC's (and TylerAC's) target `af`, else 0.
fn frame_accel(profile: Profile, mv: &Move) -> f64 {
    if profile.accelerated_frame() {
        mv.af
    } else {
        0.
    }
}

/// The mean acceleration of a blend from `a_s` to `a_e`: the falling half
/// of a region has the mean of the whole, `1/k` of its peak.
fn mean(pr: Profile, a_s: f64, a_e: f64) -> f64 {
    a_e + (a_s - a_e) / pr.peak_factor()
}

/// The velocity a blend from `a0` to `a_e` of unit length gains up to
/// where its acceleration crosses 0, where they have opposite signs (a
/// TylerC frame accelerating against `a0`): the velocity's extreme inside
/// the blend, which it reaches before turning back towards its end value.
/// The blend's acceleration is monotone, so the crossing is found by
/// bisection.
fn gain_to_crossing(pr: Profile, a0: f64, a_e: f64) -> Option<f64> {
    if !(a0 * a_e < 0.) {
        return None;
    }
    let unit = Segment::new(1., (0., 0.), a0, a_e, Some(pr));
    // a(lo) has a0's sign, a(hi) does not.
    let (mut lo, mut hi) = (0f64, 1f64);
    for _ in 0..64 {
        let mid = 0.5 * (lo + hi);
        if unit.local(mid).2 * a0 > 0. {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(unit.local(hi).1)
}

/// The steps of a blend that changes the acceleration by `da` (module
/// docs): `|da|/a_max` of [`BLEND_TIME`] `v_max/a_max`, in whole steps, at
/// least one.
///
/// Under a jerk limit the blend is long enough to keep it: its jerk peaks
/// at `|da|/k · J_p/(2τ)` (a falling half region of `2τ`, `k` the shape's
/// peak over its mean), so `τ >= |da| J_p / (2 k j_max)`.
fn blend_steps(da: f64, mv: &Move, dt: f64, pr: Profile) -> Result<f64, Error> {
    let mut tau = BLEND_TIME * (da.abs() / mv.a_max) * (mv.v_max / mv.a_max);
    if let Some(j_max) = mv.j_max {
        tau = tau.max(da.abs() * pr.jerk_factor() / (2. * pr.peak_factor() * j_max));
    }
    let n = (tau / dt).ceil().max(1.);
    if !(n <= MAX_STEPS) {
        return Err(Error::of(ErrorKind::TooBig, Field::A0, da));
    }
    Ok(n)
}

/// How long a blend of the whole `a_max` takes, as a fraction of the
/// time `v_max/a_max` the axis takes to reach full speed at full
/// acceleration: an eighth.
pub const BLEND_TIME: f64 = 0.125;

/// The lead-in of one axis: up to six segments from the state to where
/// the memo's plan starts.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Lead {
    segs: [Segment; MAX_SEGMENTS],
    n: usize,
    /// Its whole length, in steps of `dt`.
    steps: f64,
    dt: f64,
    /// Where it ends: the memo's plan's `(p0, v0)`.
    end: (f64, f64),
    /// Its first blend's shapes, if it has one.
    shapes: Option<BlendShapes>,
    /// How many of its steps the rest of the last plan's region and its
    /// hold to the step grid take (0: it has no such head), and the
    /// velocity the head changes.
    head: f64,
    head_dv: f64,
}

/// Two lead-ins are equal where their segments in use and the rest of
/// their fields are (the slots past `n` may hold an older lead-in's).
impl PartialEq for Lead {
    fn eq(&self, o: &Lead) -> bool {
        self.n == o.n
            && self.segs[..self.n] == o.segs[..o.n]
            && self.steps == o.steps
            && self.dt == o.dt
            && self.end == o.end
            && self.shapes == o.shapes
            && self.head == o.head
            && self.head_dv == o.head_dv
    }
}

impl Lead {
    /// The lead-in of `mv` from its state into `slot`, or `None` there
    /// where it needs none (the memo's start: `a0` at the frame's
    /// acceleration, or not given, and `|v0| <= v_max`). Built in the slot
    /// (a lead-in is some hundreds of bytes, which a planner re-planning
    /// every cycle does not copy); on an error `slot` holds no meaning.
    ///
    /// With a `head` (the rest of the region the axis is in on its last
    /// plan, from its state: an online re-plan, see [`AxisPlan::tail_at`])
    /// the lead-in starts with it and holds the acceleration it ends at
    /// to the next whole step; the blend and the brake then start from
    /// there.
    #[inline]
    pub(crate) fn new_into(
        profile: Profile,
        mv: &Move,
        dt: f64,
        slot: &mut Option<Lead>,
        head: Option<Segment>,
    ) -> Result<(), Error> {
        let known = slot.as_ref().and_then(|l| l.shapes);
        let a_s = frame_accel(profile, mv);
        let smooth = profile.smooth();
        // The acceleration the blend starts from: where the head ends, or
        // the state's (TylerA's and TylerAC's steps start at a_s).
        let a0 = match (head, mv.a0) {
            (Some(h), _) => h.a_e,
            (None, Some(a0)) if smooth => a0,
            (None, Some(_)) => a_s,
            (None, None) => {
                *slot = None;
                return Ok(());
            }
        };
        if head.is_none() && a0 == a_s && mv.v0.abs() <= mv.v_max {
            *slot = None;
            return Ok(());
        }
        // Built over the slot's last lead-in, if it has one: its segments
        // past the new count are never read (nor compared).
        let lead = slot.get_or_insert_with(|| Lead {
            segs: [Segment::NONE; MAX_SEGMENTS],
            n: 0,
            steps: 0.,
            dt,
            end: (mv.p0, mv.v0),
            shapes: None,
            head: 0.,
            head_dv: 0.,
        });
        (lead.n, lead.steps, lead.dt, lead.end) = (0, 0., dt, (mv.p0, mv.v0));
        (lead.shapes, lead.head, lead.head_dv) = (None, 0., 0.);
        if let Some(h) = head {
            lead.push_head(h);
        }
        let v_max = mv.v_max;
        // Where the blend starts: after the head and its hold, if any.
        let v0 = lead.end.1;
        if a0 != a_s {
            let mut n = blend_steps(a0 - a_s, mv, dt, profile)?;
            // Shortened, to no less than one step, where the velocity would
            // pass v_max: at the blend's end, or where a0 and a_s have
            // opposite signs (TylerC's frame), at its extreme inside the
            // blend, where the acceleration crosses 0. Both gains grow
            // with the blend's length in proportion.
            if v0.abs() <= v_max {
                let gains = [
                    Some(mean(profile, a0, a_s)),
                    gain_to_crossing(profile, a0, a_s),
                ];
                for g in gains.into_iter().flatten().filter(|&g| g != 0.) {
                    let room = v_max - v0 * g.signum();
                    n = n.min((room / (g.abs() * dt)).floor().max(1.));
                }
            }
            if head.is_some() {
                lead.push(n, a0, a_s, Some(profile));
            } else {
                lead.push_blend(n, a0, a_s, profile, known);
            }
        }
        let v1 = lead.end.1;
        if !(v1.abs() <= v_max) {
            lead.brake(profile, smooth, a_s, v1.signum() * v_max, mv)?;
        }
        Ok(())
    }

    /// Starts with `head`, then holds the acceleration it ends at to the
    /// next whole step (the plan after it starts on the step grid).
    fn push_head(&mut self, h: Segment) {
        let (dt, end) = (self.dt, h.region_end());
        // A region that ends within rounding past a step ends at it.
        let n = (h.len / dt * (1. - 4. * f64::EPSILON)).ceil().max(1.);
        self.segs[0] = h;
        self.n = 1;
        self.end = end;
        self.head_dv = end.1 - h.v;
        let hold = n * dt - h.len;
        if hold > 0. {
            self.push_len(hold, h.a_e, h.a_e, None);
        }
        self.steps = n;
        self.head = n;
    }

    /// How long its head (with the hold to the step grid) lasts: 0
    /// without one.
    pub(crate) fn head_len(&self) -> f64 {
        self.head * self.dt
    }

    /// The velocity its head changes the axis's by, to where the head
    /// ends (0 without one).
    pub(crate) fn head_gain(&self) -> f64 {
        self.head_dv
    }

    /// Appends the first blend, of `n` steps, from `a_s` to `a_e`: as
    /// [`Lead::push`] does, with the shapes `known` if they are its own.
    fn push_blend(&mut self, n: f64, a_s: f64, a_e: f64, pr: Profile, known: Option<BlendShapes>) {
        let len = n * self.dt;
        let shapes = match known {
            Some(b) if b.profile == pr && b.len == len && b.dt == self.dt => b,
            _ => BlendShapes::of(pr, len, self.dt),
        };
        let seg = Segment::blend_with(len, self.end, a_s, a_e, Some(pr), |_| shapes.mid);
        let (dp, dv, _, _) = seg.blend_local(len, shapes.end);
        self.segs[self.n] = seg;
        self.n += 1;
        self.steps += n;
        self.end = (seg.p + dp, seg.v + dv);
        self.shapes = Some(shapes);
    }

    /// Appends a segment of `n` steps.
    fn push(&mut self, n: f64, a_s: f64, a_e: f64, blend: Option<Profile>) {
        self.push_len(n * self.dt, a_s, a_e, blend);
        self.steps += n;
    }

    /// Appends a segment of length `len` from where the lead-in ends (its
    /// steps are the caller's to count).
    fn push_len(&mut self, len: f64, a_s: f64, a_e: f64, blend: Option<Profile>) {
        let seg = Segment::new(len, self.end, a_s, a_e, blend);
        let e = seg.at(len);
        self.segs[self.n] = seg;
        self.n += 1;
        self.end = (e.p, e.v);
    }

    /// Brakes from the current end velocity to `v_target` (`±v_max`):
    /// a plateau `a_p` with a blend into it and out of it (smooth), or a
    /// hold (TylerA, TylerAC), whose velocity change is the excess.
    fn brake(
        &mut self,
        pr: Profile,
        smooth: bool,
        a_s: f64,
        v_target: f64,
        mv: &Move,
    ) -> Result<(), Error> {
        let dt = self.dt;
        let need = v_target - self.end.1;
        let sign = need.signum();
        let too_big = || Error::of(ErrorKind::TooBig, Field::V0, mv.v0);
        if !smooth {
            let n = (need.abs() / (mv.a_max * dt)).ceil().max(1.);
            if !(n <= MAX_STEPS) {
                return Err(too_big());
            }
            self.push(n, need / (n * dt), need / (n * dt), None);
        } else {
            // Blends a_s → a_p → a_s of nb steps each, and a hold of nh:
            // the velocity change is a_p (τb + τh) + a_s τb (the two
            // blends' means add to a_p + a_s), linear in a_p.
            let solve = |nb: f64, nh: f64| (need - a_s * nb * dt) / ((nb + nh) * dt);
            let mut nb = blend_steps(sign * mv.a_max - a_s, mv, dt, pr)?;
            let mut nh = 0.;
            let mut a_p = solve(nb, nh);
            if a_p.abs() <= mv.a_max && a_p * sign > 0. {
                // A shorter blend for the smaller plateau, where it still
                // keeps the plateau within a_max.
                let mut nb2 = blend_steps(a_p - a_s, mv, dt, pr)?;
                let mut a2 = solve(nb2, 0.);
                // Under a jerk limit the shorter blend must be long enough
                // for its own plateau, which grows as the blend shortens:
                // lengthened to the blend that plateau needs, until it is
                // (the plateau falls as the blend grows, so this settles).
                if mv.j_max.is_some() {
                    for _ in 0..64 {
                        let need_nb = blend_steps(a2 - a_s, mv, dt, pr)?;
                        if need_nb <= nb2 {
                            break;
                        }
                        (nb2, a2) = (need_nb, solve(need_nb, 0.));
                    }
                }
                let keeps_jerk = mv.j_max.is_none() || blend_steps(a2 - a_s, mv, dt, pr)? <= nb2;
                if a2.abs() <= mv.a_max
                    && a2 * sign > 0.
                    && keeps_jerk
                    && (mv.j_max.is_none() || nb2 <= nb)
                {
                    (nb, a_p) = (nb2, a2);
                }
            } else {
                let per_step = (sign * mv.a_max) * dt;
                nh = ((need - a_s * nb * dt) / per_step - nb).ceil().max(0.);
                if !(nh <= MAX_STEPS) {
                    return Err(too_big());
                }
                a_p = solve(nb, nh);
            }
            self.push(nb, a_s, a_p, Some(pr));
            if nh > 0. {
                self.push(nh, a_p, a_p, None);
            }
            self.push(nb, a_p, a_s, Some(pr));
        }
        // Exactly the limit, as the memo's plan requires of its start.
        self.end.1 = v_target;
        Ok(())
    }

    /// Its peak `|jerk|`, in closed form: each blend's `|a_s - a_e|/k ·
    /// J_p/(2τ)` (`k` the shape's peak over its mean); holds have none.
    /// TylerA and TylerAC have no blends, so none. For an online re-plan's
    /// head it is its whole region's peak, which the head may have passed:
    /// a bound, not the peak (only plans from the generator, which have no
    /// heads, report it).
    pub(crate) fn peak_jerk(&self) -> f64 {
        self.segs[..self.n]
            .iter()
            .filter_map(|s| {
                let pr = s.blend?;
                let da = (s.a_s - s.a_e).abs();
                // A blend is the second half of its region (`full = 2 len`);
                // a head that happens to be one too (the rest of a region
                // from its middle, where a_s - a_e = k k_p) has the same
                // peak by either formula.
                Some(if s.full != 2. * s.len {
                    // A head: its region's peak, which it may have passed.
                    s.k.abs() * pr.jerk_factor() / s.full
                } else if da == 0. {
                    0.
                } else {
                    da / pr.peak_factor() * pr.jerk_factor() / (2. * s.len)
                })
            })
            .fold(0., f64::max)
    }

    /// Its segments, in order.
    pub(crate) fn segments(&self) -> &[Segment] {
        &self.segs[..self.n]
    }

    /// Where it ends: the memo's plan's `(p0, v0)`.
    pub(crate) fn end(&self) -> (f64, f64) {
        self.end
    }

    /// Its length in steps of `dt`.
    pub(crate) fn steps(&self) -> f64 {
        self.steps
    }

    /// Its length.
    pub(crate) fn len(&self) -> f64 {
        self.steps * self.dt
    }

    /// The move the memo's plan makes after the lead-in, and its target
    /// time: from the lead-in's end, the target's clock moved on by the
    /// lead-in's length.
    pub(crate) fn rest(&self, mv: &Move, tf: f64) -> (Move, f64) {
        let mut q = mv.clone();
        (q.p0, q.v0) = self.end;
        q.a0 = None;
        if tf == 0. {
            return (q, tf);
        }
        let shift = self.len();
        let tf2 = tf - shift;
        if tf2 != 0. {
            return (q, tf2);
        }
        // tf = 0 means "at the end"; refer the target to another time.
        let (pf, vf) = crate::solve::target(mv.pf, mv.vf, mv.af, tf, tf + shift);
        (q.pf, q.vf) = (pf, vf);
        (q, shift)
    }

    /// The state `x` into the lead-in, `0 <= x < len`, keeping in `keep`
    /// the shapes it computes (none where it reads those it keeps itself).
    #[inline(always)]
    fn at_keeping(&self, x: f64, keep: &mut Option<KnownShapes>) -> Pvaj {
        // One step into its first blend: from the shapes it keeps.
        if let Some(BlendShapes {
            dt,
            step: Some(step),
            ..
        }) = self.shapes
        {
            let first = &self.segs[0];
            if x == dt {
                let (dp, dv, a, j) = first.blend_local(x, step);
                return Pvaj {
                    p: first.p + dp,
                    v: first.v + dv,
                    a,
                    j,
                };
            }
        }
        match self.segment_at(x) {
            Some((s, local)) => s.at_keeping(local, keep),
            None => {
                let last = &self.segs[self.n - 1];
                last.at(last.len)
            }
        }
    }

    /// The segment `x` into the lead-in falls in, and `x` into it; `None`
    /// at or past its end.
    fn segment_at(&self, x: f64) -> Option<(&Segment, f64)> {
        let mut start = 0.;
        for s in &self.segs[..self.n] {
            if x < start + s.len {
                return Some((s, x - start));
            }
            start += s.len;
        }
        None
    }

    /// `p(x + tau) - p(x)` within the lead-in (`x + tau <= len`), from the
    /// segments' local rises.
    fn rise(&self, x: f64, tau: f64) -> f64 {
        let (mut start, mut sum) = (0., 0.);
        let (lo, hi) = (x, x + tau);
        for s in &self.segs[..self.n] {
            let (a, b) = (lo.max(start), hi.min(start + s.len));
            if b > a {
                sum += s.local_p(b - start) - s.local_p(a - start);
            }
            start += s.len;
        }
        sum
    }

    /// The velocity the lead-in gains (for the tests).
    #[cfg(test)]
    fn gain(&self) -> f64 {
        self.segs[..self.n].iter().map(Segment::gain).sum()
    }
}

/// One axis planned from its state: its lead-in, then the memo's plan.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct AxisPlan {
    pub(crate) lead: Option<Lead>,
    pub(crate) main: Solution,
    /// The start `(p0, v0)`, for the extrapolation before it.
    start: (f64, f64),
}

impl AxisPlan {
    /// The memo's plan without a lead-in.
    pub(crate) fn plain(main: Solution) -> AxisPlan {
        AxisPlan {
            lead: None,
            start: main.start(),
            main,
        }
    }

    /// A plan that holds nothing yet: a slot that [`AxisPlan::lead_mut`]
    /// and [`AxisPlan::set_main`] fill in place.
    pub(crate) const EMPTY: AxisPlan = AxisPlan {
        lead: None,
        main: Solution::EMPTY,
        start: (0., 0.),
    };

    /// Its lead-in's slot, to build the lead-in in ([`Lead::new_into`]).
    pub(crate) fn lead_mut(&mut self) -> &mut Option<Lead> {
        &mut self.lead
    }

    /// Sets the memo's plan after the lead-in (or the whole plan, without
    /// one) to `main`; the axis starts at `start`.
    pub(crate) fn set_main(&mut self, main: Solution, start: (f64, f64)) {
        self.main = main;
        self.start = start;
    }

    /// Solves the memo's plan after the lead-in this slot holds (or of
    /// the whole move, without one) for `main_time`, in place: the
    /// lead-in kept, as [`AxisPlan::with_lead`] builds it.
    pub(crate) fn solve_main(
        &mut self,
        profile: Profile,
        mv: &Move,
        tf: f64,
        main_time: f64,
    ) -> Result<(), Error> {
        self.solve_main_with(mv, tf, main_time, |q, tf, t| {
            Solution::solve(profile, q, tf, t)
        })
    }

    /// [`AxisPlan::solve_main`] by `solve`, given the move after the
    /// lead-in, its target time and the time to solve for.
    #[inline(always)]
    pub(crate) fn solve_main_with(
        &mut self,
        mv: &Move,
        tf: f64,
        main_time: f64,
        solve: impl FnOnce(&Move, f64, f64) -> Result<Solution, Error>,
    ) -> Result<(), Error> {
        let main = match &self.lead {
            None => solve(mv, tf, main_time)?,
            Some(lead) => {
                let (q, tf2) = lead.rest(mv, tf);
                solve(&q, tf2, main_time)?
            }
        };
        self.set_main(main, (mv.p0, mv.v0));
        Ok(())
    }

    /// The lead-in and then the memo's plan of the move after it, solved
    /// for `main_time`.
    #[inline]
    pub(crate) fn with_lead(
        profile: Profile,
        mv: &Move,
        tf: f64,
        lead: Lead,
        main_time: f64,
    ) -> Result<AxisPlan, Error> {
        let (q, tf2) = lead.rest(mv, tf);
        let main = Solution::solve(profile, &q, tf2, main_time)?;
        Ok(AxisPlan {
            lead: Some(lead),
            main,
            start: (mv.p0, mv.v0),
        })
    }

    /// The rest of the region of the profile's shape this plan is in at
    /// `t`, as a segment from `state` (the plan's own state there), or
    /// `None` where it is in none: coasting, holding, before the start or
    /// after the end, or a profile without shaped regions (TylerA,
    /// TylerAC).
    pub(crate) fn tail_at(
        &self,
        profile: Profile,
        t: f64,
        state: (f64, f64, f64),
        known: Option<KnownShapes>,
    ) -> Option<Segment> {
        if !profile.smooth() || !(t >= 0.) {
            return None;
        }
        let mut t = t;
        if let Some(l) = &self.lead {
            if t < l.len() {
                let (s, x) = l.segment_at(t)?;
                let pr = s.blend?;
                let off = s.off + x;
                return (off < s.full)
                    .then(|| Segment::tail(pr, (s.k, s.a_e), (off, s.full), state, known));
            }
            t -= l.len();
        }
        let m = &self.main;
        let ([t1, t2, t3], (a1, _, a3)) = (m.durations(), m.regions());
        let (big_t, af) = (m.t_total(), m.final_accel());
        if t < t1 {
            Some(Segment::tail(profile, (a1, af), (t, t1), state, known))
        } else if t >= t1 + t2 && t < big_t {
            let off = t3 - (big_t - t);
            (off >= 0. && off < t3)
                .then(|| Segment::tail(profile, (a3, af), (off, t3), state, known))
        } else {
            None
        }
    }

    /// Whether its lead-in starts with a head (the rest of the region its
    /// last plan was in, [`AxisPlan::tail_at`]) that the axis should not
    /// have gone on with: the head lasts longer than a blend from its
    /// state's acceleration to the frame's would, and the plan after it
    /// turns back by more than it adds (its region 1 changes the real
    /// velocity against the head's change, and by more; a plan with no
    /// region 1 does not turn back). A head that ends no
    /// later than that blend takes the acceleration away at least as soon
    /// as a re-plan from the state would, so it is always kept.
    pub(crate) fn head_turns_back(&self, profile: Profile, mv: &Move, dt: f64) -> bool {
        let Some(lead) = self.lead.as_ref().filter(|l| l.head > 0.) else {
            return false;
        };
        let h = &lead.segs[0];
        match blend_steps(h.a_s - frame_accel(profile, mv), mv, dt, profile) {
            Ok(n) if h.len <= n * dt => return false,
            _ => {}
        }
        let w = lead.head_gain();
        // Region 1's real velocity change (TylerC's frame adds af t1).
        let ([t1, _, _], (_, v2, _)) = (self.main.durations(), self.main.regions());
        let u1 = v2 - self.main.start().1 + self.main.final_accel() * t1;
        u1 * w < 0. && u1.abs() > w.abs()
    }

    /// Its peak `|jerk|` in closed form: the lead-in's blends' and the
    /// memo's plan's ([`Solution::peak_jerk`]).
    pub(crate) fn peak_jerk(&self) -> f64 {
        let lead = self.lead.as_ref().map_or(0., Lead::peak_jerk);
        lead.max(self.main.peak_jerk())
    }

    fn lead_len(&self) -> f64 {
        self.lead.as_ref().map_or(0., Lead::len)
    }

    /// The total time.
    pub(crate) fn duration(&self) -> f64 {
        self.lead_len() + self.main.t_total()
    }

    /// The state at `t`, extrapolated before the start as the memo's eval
    /// is (at the start's velocity) and after the end as the target moves.
    pub(crate) fn at(&self, t: f64) -> Pvaj {
        self.at_keeping(t, &mut None)
    }

    /// [`AxisPlan::at`], keeping in `keep` the shapes it computes in a
    /// lead-in's shaped segment or in region 1, where
    /// [`AxisPlan::tail_at`] at the same `t` reads the same ones (else
    /// leaving it as it was).
    pub(crate) fn at_kept(&self, t: f64, keep: &mut Option<KnownShapes>) -> Pvaj {
        self.at_keeping(t, keep)
    }

    #[inline(always)]
    fn at_keeping(&self, t: f64, keep: &mut Option<KnownShapes>) -> Pvaj {
        if t < 0. {
            let (p0, v0) = self.start;
            return Pvaj {
                p: p0 + v0 * t,
                v: v0,
                a: 0.,
                j: 0.,
            };
        }
        match &self.lead {
            Some(l) if t < l.len() => l.at_keeping(t, keep),
            Some(l) => self.main_at(t - l.len(), keep),
            None => self.main_at(t, keep),
        }
    }

    #[inline(always)]
    fn main_at(&self, t: f64, keep: &mut Option<KnownShapes>) -> Pvaj {
        let [p, v, a, j] = self.main.pvaj_keeping(t, keep);
        Pvaj { p, v, a, j }
    }

    /// `p(t)`.
    pub(crate) fn position(&self, t: f64) -> f64 {
        match &self.lead {
            None => self.main.position(t),
            Some(_) => self.at(t).p,
        }
    }

    /// `p(t + tau) - p(t)`, from the pieces' own rises.
    pub(crate) fn rise(&self, t: f64, tau: f64) -> f64 {
        let Some(l) = &self.lead else {
            return self.main.rise(t, tau);
        };
        let len = l.len();
        let (lo, hi) = (t, t + tau);
        let mut sum = 0.;
        if lo < 0. {
            sum += self.start.1 * (hi.min(0.) - lo);
        }
        let (a, b) = (lo.max(0.), hi.min(len));
        if b > a {
            sum += l.rise(a, b - a);
        }
        let a = lo.max(len);
        if hi > a {
            sum += self.main.rise(a - len, hi - a);
        }
        sum
    }
}

/// A shaped axis as a plan: the continuous inner move, read at each
/// impulse and weighted (`sum w_i q(t + o_i)`), the motion that the
/// shaped table is fitted to. (The memo's Posicast reads the inner move's
/// own PVA table at `t ± P/4`; this reads the inner move itself, so it
/// differs from that table by the table's fit, as every table does.)
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Convolved {
    inner: Solution,
    /// The inner move's start, for its extrapolation before it.
    q0: (f64, f64),
    /// The acceleration the inner move follows after its end.
    after_af: f64,
    /// The reads `(w_i, o_i)`.
    reads: Vec<(f64, f64)>,
}

impl Convolved {
    /// The Posicast output of the inner move `q` of `tq` (read at
    /// `u - t_before` of its own clock).
    pub(crate) fn posicast(
        problem: &crate::posicast::Problem<'_>,
        t_total: f64,
    ) -> Result<Convolved, Error> {
        let (q, tq, t_before) = problem.inner_move(t_total)?;
        let inner = Solution::solve(problem.profile, &q, 0., tq).map_err(infeasible_at(t_total))?;
        if !problem.reads_within_limit(&q, t_before) {
            return Err(Error::infeasible(t_total));
        }
        Ok(Convolved {
            inner,
            q0: (q.p0, q.v0),
            after_af: problem.after_end_accel(),
            reads: problem.reads(t_before).to_vec(),
        })
    }

    /// A shaper's output of its inner move.
    pub(crate) fn shaper(
        s: &crate::posicast::Shaping<'_>,
        t_total: f64,
    ) -> Result<Convolved, Error> {
        let (q, tq) = s.inner_move(t_total)?;
        let inner = Solution::solve(s.profile, &q, 0., tq).map_err(infeasible_at(t_total))?;
        if !s.reads_within_limit(&q) {
            return Err(Error::infeasible(t_total));
        }
        Ok(Convolved {
            inner,
            q0: (q.p0, q.v0),
            after_af: s.mv.af,
            reads: s.reads(),
        })
    }

    /// The inner move.
    pub(crate) fn inner(&self) -> &Solution {
        &self.inner
    }

    /// The acceleration the inner move follows after its end.
    pub(crate) fn after_accel(&self) -> f64 {
        self.after_af
    }

    /// The reads `(w_i, o_i)`: the output at `t` is `sum w_i q(t + o_i)`.
    pub(crate) fn reads(&self) -> &[(f64, f64)] {
        &self.reads
    }

    /// The command's own peak `|jerk|` over `[0, T]`, `T = t_total`: the
    /// largest `|Σ w_i q'''(t + o_i)|`. Each term is the inner move's
    /// jerk, which vanishes at its regions' ends for every smooth profile,
    /// so the sum is continuous, and smooth between the times where one of
    /// the reads crosses a region's end (`τ - o_i` for `τ` in `0, t1, t1 +
    /// t2, Tq`): on each such piece it is a sum of pulses no shorter than
    /// the shorter of regions 1 and 3, `t_r`, whose highest harmonic is the
    /// third. Each piece is sampled at least every `t_r/32` (and at its
    /// ends), so that a sample falls within 5% of each peak's height
    /// (`1 - cos(3π/32)`), and the local peaks among the samples within
    /// 80% of the highest are refined, the 16 highest, by golden-section
    /// steps to 1e-9 of their piece, where the jerk is flat. TylerA's and
    /// TylerAC's steps make theirs infinite, as the inner move's.
    ///
    /// That costs about `N (32 T/t_r + 8 N + 720)` terms for `N`
    /// impulses. Past [`PEAK_JERK_TERMS`](crate::posicast::PEAK_JERK_TERMS) of them (a shaper of some
    /// hundreds of impulses) the sound bound `Σ |w_i|` times the inner
    /// move's peak is given instead.
    pub(crate) fn peak_jerk(&self, t_total: f64) -> f64 {
        command_peak_jerk(&self.inner, &self.reads, t_total, PEAKS_REFINED)
    }

    /// The inner move at `u` of its own clock, extrapolated.
    fn q(&self, u: f64) -> Pvaj {
        let s = &self.inner;
        let tq = s.t_total();
        if u < 0. {
            let (p0, v0) = self.q0;
            return Pvaj {
                p: p0 + v0 * u,
                v: v0,
                a: 0.,
                j: 0.,
            };
        }
        if u >= tq {
            let (pf, vf) = s.end();
            let d = u - tq;
            return Pvaj {
                p: pf + vf * d + 0.5 * self.after_af * d * d,
                v: vf + self.after_af * d,
                a: self.after_af,
                j: 0.,
            };
        }
        Pvaj {
            p: s.position(u),
            v: s.velocity(u),
            a: s.acceleration(u),
            j: s.jerk(u),
        }
    }

    fn at(&self, t: f64) -> Pvaj {
        self.reads.iter().fold(Pvaj::default(), |acc, &(w, o)| {
            let q = self.q(t + o);
            Pvaj {
                p: acc.p + w * q.p,
                v: acc.v + w * q.v,
                a: acc.a + w * q.a,
                j: acc.j + w * q.j,
            }
        })
    }
}

/// A part's infeasibility (an inner move's, or the memo's plan after a
/// lead-in) as the whole motion's: no trajectory takes `t_total` (the
/// part's own time is the solver's business).
pub(crate) fn infeasible_at(t_total: f64) -> impl Fn(Error) -> Error {
    move |e| {
        if e.kind() == ErrorKind::Infeasible {
            Error::infeasible(t_total)
        } else {
            e
        }
    }
}

/// One axis of a plan: planned from its state, or shaped.
// A plain axis's plan is kept inline, not boxed: a plan is one value an
// axis, and a box would be an allocation in every plan for no saving.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Motion {
    /// A plain axis, with its lead-in if it has one.
    Plan(AxisPlan),
    /// A Posicast or shaped axis.
    Shaped(Convolved),
}

impl Motion {
    /// Its peak `|jerk|` over `[0, T]`, `T = t_total`: a plain axis's (with
    /// its lead-in) in closed form, a Posicast or shaped axis's command's
    /// ([`Convolved::peak_jerk`]).
    pub(crate) fn peak_jerk(&self, t_total: f64) -> f64 {
        match self {
            Motion::Plan(p) => p.peak_jerk(),
            Motion::Shaped(c) => c.peak_jerk(t_total),
        }
    }

    /// The state at `t`.
    pub(crate) fn at(&self, t: f64) -> Pvaj {
        match self {
            Motion::Plan(p) => p.at(t),
            Motion::Shaped(c) => c.at(t),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    fn plan(profile: Profile, mv: &Move, dt: f64) -> AxisPlan {
        plan_from(profile, mv, dt, None).unwrap()
    }

    /// The fastest plan of `mv` (the memo's search after its lead-in,
    /// which `head` starts, if given), or `None` where the search finds
    /// none (TylerC may refuse a state next to v_max: module docs).
    fn plan_from(profile: Profile, mv: &Move, dt: f64, head: Option<Segment>) -> Option<AxisPlan> {
        let mut slot = None;
        Lead::new_into(profile, mv, dt, &mut slot, head).unwrap();
        let lead = slot.unwrap();
        let (q, tf2) = lead.rest(mv, 0.);
        let t = crate::search::fastest(dt, |t| Solution::trial(profile, &q, tf2, t)).ok()?;
        Some(AxisPlan::with_lead(profile, mv, 0., lead, t).unwrap())
    }

    /// Checks [`AxisPlan::tail_at`] of plan `p` at `t` from the plan's own
    /// state there, and returns the tail: it is the plan from `t` to the
    /// end of its region, at 21 points, to 1e-12 of the scales, and so is
    /// its end in closed form. Where there is none (a coast, a hold, past
    /// the end) the plan has no jerk at `t`.
    fn checked_tail(pr: Profile, p: &AxisPlan, t: f64) -> Option<Segment> {
        let s = p.at(t);
        let tail = p.tail_at(pr, t, (s.p, s.v, s.a), None);
        // The same, bit for bit, from the shapes the state's evaluation
        // kept (as an online planner's last command keeps them).
        let mut kept = None;
        assert_eq!(p.at_kept(t, &mut kept), s, "{pr} t {t}");
        assert_eq!(p.tail_at(pr, t, (s.p, s.v, s.a), kept), tail, "{pr} t {t}");
        let Some(tail) = tail else {
            assert_eq!(s.j, 0., "{pr} t {t}");
            return None;
        };
        let ((pe, ve), g) = (tail.region_end(), p.at(t + tail.len));
        assert!(
            (pe - g.p).abs() <= 1e-12 * (1. + g.p.abs()) && (ve - g.v).abs() <= 1e-12,
            "{pr} t {t}: end ({pe}, {ve}) {g:?}"
        );
        for m in 0..=20 {
            let x = tail.len * f64::from(m) / 20.;
            let (e, g) = (tail.at(x), p.at(t + x));
            let tol = 1e-12 * (1. + e.p.abs());
            assert!(
                (e.p - g.p).abs() <= tol
                    && (e.v - g.v).abs() <= 1e-12
                    && (e.a - g.a).abs() <= 1e-12,
                "{pr} t {t} x {x}: {e:?} {g:?}"
            );
        }
        Some(tail)
    }

    /// A random in-limit move of a smooth profile from 0 with an initial
    /// acceleration (TylerC's target accelerating too).
    fn random_move(rng: &mut crate::TestRng, pr: Profile) -> Move {
        Move::new(0., rng.range(-3., 3.), 0.67, 0.2)
            .velocities(rng.range(-0.3, 0.3), 0.)
            .final_accel(if pr == Profile::TylerC {
                rng.range(-0.05, 0.05)
            } else {
                0.
            })
            .initial_accel(rng.range(-0.19, 0.19))
    }

    fn smooth_profiles() -> Vec<Profile> {
        Profile::ALL.into_iter().filter(|p| p.smooth()).collect()
    }

    /// The rest of the region a plan is in, as a segment from the plan's
    /// own state there ([`AxisPlan::tail_at`]), is that plan from there to
    /// the region's end (its end in closed form too): to 1e-12 of the
    /// scales, for a time in a lead-in blend, in region 1 and in region 3
    /// of every smooth profile, and none in a coast or past the end.
    #[test]
    fn a_tail_is_the_rest_of_its_region() {
        let mut rng = crate::TestRng::new(0x7a11);
        let (mut in_lead, mut in_main, mut none) = (0, 0, 0);
        let smooth = smooth_profiles();
        for _ in 0..2000 {
            let pr = smooth[rng.below(smooth.len())];
            let mv = random_move(&mut rng, pr);
            let Some(p) = plan_from(pr, &mv, 0.01, None) else {
                continue;
            };
            let t = rng.range(0., p.duration() * 1.1);
            if checked_tail(pr, &p, t).is_none() {
                none += 1;
            } else if t < p.lead.as_ref().map_or(0., Lead::len) {
                in_lead += 1;
            } else {
                in_main += 1;
            }
        }
        assert!(
            in_lead > 10 && in_main > 100 && none > 20,
            "{in_lead} {in_main} {none}"
        );
    }

    /// The same of the lead-ins a re-plan and a state outside the limits
    /// build: a plan whose lead-in starts with the tail of another plan
    /// (its head), taken in the head, in the hold after it to the step
    /// grid (none there: the acceleration is held) and after them; and a
    /// plan from a state past v_max or a_max, taken in its braking blends
    /// and in its plateau at the limit (none there either).
    #[test]
    fn a_tail_is_the_rest_of_its_region_in_a_head_a_hold_and_a_brake() {
        let mut rng = crate::TestRng::new(0x7a12);
        let dt = 0.01;
        let smooth = smooth_profiles();
        let (mut in_head, mut in_hold, mut after_head) = (0, 0, 0);
        let (mut in_brake, mut in_plateau) = (0, 0);
        for _ in 0..3000 {
            let pr = smooth[rng.below(smooth.len())];
            // A re-plan: the first plan's state somewhere in a region, and
            // a new target from there; the new lead-in starts with the
            // rest of that region.
            let mv = random_move(&mut rng, pr);
            let Some(p1) = plan_from(pr, &mv, dt, None) else {
                continue;
            };
            let t1 = rng.range(0., p1.duration());
            let Some(head) = checked_tail(pr, &p1, t1) else {
                continue;
            };
            let s1 = p1.at(t1);
            let mv2 = Move::new(s1.p, rng.range(-3., 3.), 0.67, 0.2)
                .velocities(s1.v, 0.)
                .final_accel(mv.af)
                .initial_accel(s1.a);
            let Some(p2) = plan_from(pr, &mv2, dt, Some(head)) else {
                continue;
            };
            let lead = p2.lead.as_ref().unwrap();
            // The head and its hold: a whole number of steps, the first
            // at or past the region's end (within rounding).
            let steps = lead.head;
            assert!(
                steps == steps.round()
                    && steps >= 1.
                    && lead.head_len() >= head.len * (1. - 8. * f64::EPSILON)
                    && lead.head_len() < head.len + dt,
                "{pr}: head {} carried {}",
                head.len,
                lead.head_len()
            );
            // In the head, in its hold (if it has one) and anywhere after.
            let hold = lead.head_len() - head.len;
            let times = [
                rng.range(0., head.len),
                head.len + rng.range(0.05, 0.95) * hold,
                rng.range(lead.head_len(), p2.duration()),
            ];
            for (i, &t) in times.iter().enumerate() {
                let tail = checked_tail(pr, &p2, t);
                match (i, tail) {
                    (0, Some(rest)) => {
                        in_head += 1;
                        // The rest of the head is the rest of the first
                        // plan's region: it ends where and when that does.
                        let ((p, v), (pe, ve)) = (rest.region_end(), head.region_end());
                        assert!(
                            (rest.len - (head.len - t)).abs() <= 1e-12 * head.full
                                && (p - pe).abs() <= 1e-12 * (1. + pe.abs())
                                && (v - ve).abs() <= 1e-12,
                            "{pr} t {t}: {rest:?} {head:?}"
                        );
                    }
                    (0, None) => panic!("{pr}: no tail in the head at {t}"),
                    (1, None) if hold > 0. => in_hold += 1,
                    (1, Some(_)) if hold > 0. => panic!("{pr}: a tail in the hold at {t}"),
                    (2, Some(_)) => after_head += 1,
                    _ => {}
                }
            }
            // A state past the limits: braked in blends, held at the limit.
            let v0 = rng.range(0.7, 1.2) * if rng.chance(0.5) { 1. } else { -1. };
            let a0 = rng.range(-0.3, 0.3);
            let fast = Move::new(0., rng.range(-3., 3.), 0.67, 0.2)
                .velocities(v0, 0.)
                .initial_accel(a0);
            let Some(p3) = plan_from(pr, &fast, dt, None) else {
                continue;
            };
            // Where the lead-in's own segment there is shaped, a tail;
            // where it holds an acceleration (the plateau at the limit),
            // none.
            let lead = p3.lead.as_ref().unwrap();
            let t = rng.range(0., lead.len());
            let (seg, _) = lead.segment_at(t).unwrap();
            match (seg.blend, checked_tail(pr, &p3, t)) {
                (Some(_), Some(_)) => in_brake += 1,
                (None, None) if seg.a_s != 0. => in_plateau += 1,
                (None, None) => {}
                (b, tail) => panic!("{pr} t {t}: segment {b:?}, tail {tail:?}"),
            }
        }
        assert!(
            in_head > 2000
                && in_hold > 2000
                && after_head > 2000
                && in_brake > 1000
                && in_plateau > 500,
            "{in_head} {in_hold} {after_head} {in_brake} {in_plateau}"
        );
    }

    /// A blend starts at a0 and ends at the frame's acceleration, with the
    /// velocity it says it gains, continuous in p, v and a.
    #[test]
    fn blends_start_at_the_state_and_join_the_plan() {
        for pr in [
            Profile::TylerB,
            Profile::SvH3,
            Profile::SvH4,
            Profile::TylerC,
        ] {
            let mv = Move::new(0., 2., 0.67, 0.2)
                .velocities(0.1, 0.)
                .initial_accel(0.15);
            let ap = plan(pr, &mv, 0.01);
            let s = ap.at(0.);
            assert_eq!((s.p, s.v, s.a), (0., 0.1, 0.15), "{pr}");
            let l = ap.lead.unwrap();
            assert_relative_eq!(l.end.1 - 0.1, l.gain(), epsilon = 1e-15);
            let h = 1e-9;
            for t in [l.len(), l.len() + ap.main.durations()[0]] {
                let (a, b) = (ap.at(t - h), ap.at(t + h));
                assert!((a.p - b.p).abs() < 1e-9, "{pr} {t}");
                assert!((a.v - b.v).abs() < 1e-8, "{pr} {t}");
                assert!((a.a - b.a).abs() < 1e-6, "{pr} {t}: {} {}", a.a, b.a);
            }
        }
    }

    /// An acceleration pushing further past v_max, far above it: a blend
    /// back to the frame's acceleration, then a braking blend, a plateau
    /// at the limit and a blend back, four segments in all.
    #[test]
    fn blend_then_braking_hold() {
        for pr in [
            Profile::TylerB,
            Profile::SvH3,
            Profile::SvH4,
            Profile::TylerC,
        ] {
            let mv = Move::new(0., 50., 0.67, 0.2)
                .velocities(2., 0.)
                .initial_accel(0.3);
            let ap = plan(pr, &mv, 0.01);
            let l = ap.lead.unwrap();
            assert_eq!(l.n, 4, "{pr}");
            let s = ap.at(0.);
            assert_eq!((s.p, s.v, s.a), (0., 2., 0.3), "{pr}");
            assert_eq!(l.end.1, 0.67, "{pr}");
            assert_relative_eq!(2. + l.gain(), 0.67, epsilon = 1e-12);
            // The excess needs a hold, at a plateau within the limit.
            let hold = l.segs[2];
            assert!(hold.blend.is_none() && hold.a_s == hold.a_e, "{pr}");
            assert!(hold.a_s < -0.19 && hold.a_s >= -0.2, "{pr}: {}", hold.a_s);
            assert_relative_eq!(ap.at(ap.duration()).p, 50., epsilon = 1e-9);
        }
    }

    /// TylerC's frame accelerating against a0: the velocity's extreme is
    /// inside the blend, where the acceleration crosses 0, and the blend
    /// is shortened so that it stays within v_max there, not only at the
    /// blend's end (this state passed v_max by 5e-4 when only the end was
    /// kept within it).
    #[test]
    fn blend_against_the_frame_keeps_v_max_inside() {
        let (v0, a0, af, v_max) = (
            -0.8821031320414852,
            -0.3536406704432271,
            0.06317528124143246,
            1.2890961761669615,
        );
        let mv = Move::new(
            -9.772907179116942,
            -12.016732846255877,
            v_max,
            0.4304535737586308,
        )
        .velocities(v0, -0.19594719908158342)
        .final_accel(af)
        .initial_accel(a0);
        let ap = plan(Profile::TylerC, &mv, 0.001);
        let l = ap.lead.unwrap();
        let peak = (0..=10_000)
            .map(|i| ap.at(l.len() * i as f64 / 10_000.).v.abs())
            .fold(0., f64::max);
        assert!(peak <= v_max, "{peak} > {v_max}");
        // The gain to the crossing is the unit blend's extreme velocity.
        let unit = Segment::new(1., (0., 0.), a0, af, Some(Profile::TylerC));
        let lowest = (0..=100_000)
            .map(|i| unit.local(i as f64 / 100_000.).1)
            .fold(f64::INFINITY, f64::min);
        let g = gain_to_crossing(Profile::TylerC, a0, af).unwrap();
        assert!(g <= lowest && lowest - g < 1e-9, "{g} {lowest}");
        assert!(gain_to_crossing(Profile::TylerC, a0, -af).is_none());
    }

    /// Above v_max the lead-in brakes to exactly v_max within a_max.
    #[test]
    fn braking_reaches_the_limit() {
        for pr in Profile::ALL {
            let mv = Move::new(0., 50., 0.67, 0.2)
                .velocities(1.2, 0.)
                .initial_accel(0.);
            let ap = plan(pr, &mv, 0.01);
            let l = ap.lead.unwrap();
            assert_eq!(l.end.1, 0.67, "{pr}");
            assert_relative_eq!(1.2 + l.gain(), 0.67, epsilon = 1e-12);
            let n = (ap.duration() / 0.001) as usize;
            for i in 0..n {
                let s = ap.at(i as f64 * 0.001);
                assert!(s.a.abs() <= 0.2 * (1. + 1e-12), "{pr} {i} {}", s.a);
            }
            assert_relative_eq!(ap.at(ap.duration()).p, 50., epsilon = 1e-9);
        }
    }
}
