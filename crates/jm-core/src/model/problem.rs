//! What a problem is: one axis's [`Move`], how it cancels a resonant mode
//! ([`Cancel`]), and the checks of every input in the memo's order (the
//! first step of the data path, before anything is solved).
//!
//! Layer 1 (the model): uses the rest of the model (the numeric domain, the
//! mode and the shapers) and [`crate::error`] and [`crate::profile`].

use crate::domain::outside_domain;
pub use crate::domain::{in_domain, DOMAIN_MAX, DOMAIN_MIN};
use crate::error::{Error, Family};
use crate::mode::Mode;
pub use crate::mode::Posicast;
use crate::profile::Profile;
use crate::shaper::Shaper;

/// The most axes one trajectory may have (`MAXNAXES`).
///
/// ```
/// use jm_core::{Error, Generator, Move, Profile, MAX_AXES};
/// let m = Move::new(0.0, 1.0, 0.67, 0.2);
/// assert!(Generator::new(Profile::TylerA, 0.1).axes(vec![m.clone(); MAX_AXES]).fastest().is_ok());
/// let seven = Generator::new(Profile::TylerA, 0.1).axes(vec![m; MAX_AXES + 1]);
/// assert_eq!(seven.fastest_time(), Err(Error::CNAxesError));
/// ```
pub const MAX_AXES: usize = 6;

/// Tolerance on `T/dt` being a whole number (the memo's `eps = 1e-8`).
///
/// ```
/// use jm_core::{trajectory::T_MULTIPLE_EPS, Error, Generator, Move, Profile};
/// let g = Generator::new(Profile::TylerA, 1.0).axis(Move::new(0.0, 1.0, 0.67, 0.2));
/// assert!(g.with_duration(5.0 + T_MULTIPLE_EPS / 2.0).is_ok()); // 5 steps, within eps
/// assert_eq!(g.with_duration(5.0 + 10.0 * T_MULTIPLE_EPS).unwrap_err(), Error::CBadTError);
/// ```
pub const T_MULTIPLE_EPS: f64 = 1e-8;

/// The first input outside the numeric domain ([`DOMAIN_MAX`]), by name
/// (`"dt"`, `"tf"`, `"axis 1 p0"`, `"axis 0 period"`, …), or `None`.
///
/// ```
/// use jm_core::{trajectory::out_of_domain, Move};
/// let ok = Move::new(0.0, 1.0, 0.67, 0.2);
/// assert_eq!(out_of_domain(0.1, 0.0, std::slice::from_ref(&ok)), None);
/// let far = Move::new(1e308, -1e308, 0.67, 0.2);
/// assert_eq!(out_of_domain(0.1, 0.0, &[ok, far]), Some("axis 1 p0".to_string()));
/// ```
#[must_use]
pub fn out_of_domain(dt: f64, tf: f64, axes: &[Move]) -> Option<String> {
    for (name, x) in [("dt", dt), ("tf", tf)] {
        if !in_domain(x) {
            return Some(name.into());
        }
    }
    for (i, m) in axes.iter().enumerate() {
        let (period, zeta) = m.posicast_values();
        for (name, x) in [
            ("p0", m.p0),
            ("v0", m.v0),
            ("pf", m.pf),
            ("vf", m.vf),
            ("af", m.af),
            ("v_max", m.v_max),
            ("a_max", m.a_max),
            ("period", period),
            ("zeta", zeta),
        ] {
            if !in_domain(x) {
                return Some(format!("axis {i} {name}"));
            }
        }
    }
    None
}

/// How one axis cancels a resonant mode: not at all, with the memo's
/// Posicast, or with any input shaper.
///
/// ```
/// use jm_core::shaper::{Design, Shaper};
/// use jm_core::{Cancel, Mode, Move};
/// let plain = Move::new(0.0, 1.0, 0.67, 0.2);
/// assert_eq!(plain.cancel, Cancel::None);
/// let pc = plain.clone().posicast(1.0, 0.0);
/// assert_eq!(pc.cancel.posicast().unwrap().mode, Mode::new(1.0, 0.0));
/// let zvd = Shaper::design(Design::Zvd, Mode::new(1.0, 0.0))?;
/// let shaped = pc.shaped(zvd.clone()); // replaces the Posicast mode
/// assert_eq!(shaped.cancel, Cancel::Shaper(zvd));
/// assert!(shaped.cancel.posicast().is_none());
/// # Ok::<(), jm_core::shaper::ShaperError>(())
/// ```
#[derive(Debug, Clone, PartialEq, Default)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(rename_all = "snake_case")
)]
#[non_exhaustive]
pub enum Cancel {
    /// A plain three-region move.
    #[default]
    None,
    /// Smith's half-cycle Posicast, as the memo makes it (Steps 23–26; a
    /// period of 0 turns it off, but the errors are still
    /// `jmPosicastTrajectory`'s).
    Posicast(Posicast),
    /// The three-region move convolved with the shaper's impulses, timed
    /// about their centroid, so that it starts at `p0` and ends on the
    /// target, within `v_max` and `a_max`, at the fastest whole multiple of
    /// `dt` (or the given time); its errors are Posicast's (`jmp…`).
    Shaper(Shaper),
}

impl Cancel {
    /// The Posicast mode, if this is Posicast.
    ///
    /// ```
    /// let m = jm_core::Move::new(0.0, 1.0, 1.0, 1.0).posicast(1.0, 0.05);
    /// assert_eq!(m.cancel.posicast().unwrap().mode.zeta, 0.05);
    /// assert!(jm_core::Cancel::None.posicast().is_none());
    /// ```
    #[must_use]
    pub fn posicast(&self) -> Option<&Posicast> {
        match self {
            Cancel::Posicast(p) => Some(p),
            _ => None,
        }
    }

    /// The shaper, if this is one.
    ///
    /// ```
    /// use jm_core::shaper::{Design, Shaper};
    /// let zv = Shaper::design(Design::Zv, jm_core::Mode::new(1.0, 0.0))?;
    /// let m = jm_core::Move::new(0.0, 1.0, 1.0, 1.0).shaped(zv);
    /// assert_eq!(m.cancel.shaper().unwrap().times(), [0.0, 0.5]);
    /// assert!(jm_core::Cancel::None.shaper().is_none());
    /// # Ok::<(), jm_core::shaper::ShaperError>(())
    /// ```
    #[must_use]
    pub fn shaper(&self) -> Option<&Shaper> {
        match self {
            Cancel::Shaper(s) => Some(s),
            _ => None,
        }
    }

    /// Whether this is [`Cancel::None`], a plain move.
    ///
    /// ```
    /// assert!(jm_core::Cancel::None.is_none());
    /// assert!(!jm_core::Move::new(0.0, 1.0, 1.0, 1.0).posicast(0.0, 0.0).cancel.is_none());
    /// ```
    #[must_use]
    pub fn is_none(&self) -> bool {
        matches!(self, Cancel::None)
    }
}

/// One axis's move: start state, target, limits, and how it cancels a
/// resonant mode ([`Cancel`]).
///
/// The target is `(pf, vf, af)`: at the end of the motion when the
/// generator's `tf` is 0, otherwise a moving target that is at `pf` with
/// velocity `vf` and acceleration `af` at time `tf` (memo §2.1). `af != 0`
/// with `tf == 0` needs [`Profile::TylerC`].
///
/// ```
/// let m = jm_core::Move::new(0.0, 1.0, 0.67, 0.2).velocities(0.0, 0.01).posicast(1.0, 0.0);
/// assert_eq!(m.vf, 0.01);
/// assert_eq!(m.cancel.posicast().unwrap().mode.period, 1.0);
/// ```
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Move {
    /// Initial position.
    pub p0: f64,
    /// Initial velocity.
    pub v0: f64,
    /// Final (target) position.
    pub pf: f64,
    /// Final (target) velocity.
    pub vf: f64,
    /// Final (target) acceleration.
    pub af: f64,
    /// Velocity limit (symmetric, `> 0`).
    pub v_max: f64,
    /// Acceleration limit (symmetric, `> 0`).
    pub a_max: f64,
    /// How the axis cancels a resonant mode ([`Cancel::None`]: it does not).
    #[cfg_attr(feature = "serde", serde(default))]
    pub cancel: Cancel,
}

impl Move {
    /// A rest-to-rest move from `p0` to `pf` within `v_max` and `a_max`.
    ///
    /// ```
    /// let m = jm_core::Move::new(2.0, 3.0, 1.0, 0.5);
    /// assert_eq!((m.v0, m.vf, m.af), (0.0, 0.0, 0.0));
    /// ```
    #[must_use]
    pub fn new(p0: f64, pf: f64, v_max: f64, a_max: f64) -> Move {
        Move {
            p0,
            v0: 0.,
            pf,
            vf: 0.,
            af: 0.,
            v_max,
            a_max,
            cancel: Cancel::None,
        }
    }

    /// Sets the initial and final velocities.
    ///
    /// ```
    /// assert_eq!(jm_core::Move::new(0.0, 1.0, 1.0, 1.0).velocities(0.1, 0.2).v0, 0.1);
    /// ```
    #[must_use]
    pub fn velocities(self, v0: f64, vf: f64) -> Move {
        Move { v0, vf, ..self }
    }

    /// Sets the final acceleration (TylerC, or a moving target with `tf != 0`).
    ///
    /// ```
    /// assert_eq!(jm_core::Move::new(0.0, 1.0, 1.0, 1.0).final_accel(0.015).af, 0.015);
    /// ```
    #[must_use]
    pub fn final_accel(self, af: f64) -> Move {
        Move { af, ..self }
    }

    /// Cancels a resonant mode of period `period` and damping ratio `zeta`
    /// with Posicast ([`Cancel::Posicast`]), in place of any shaper.
    ///
    /// ```
    /// assert!(jm_core::Move::new(0.0, 1.0, 1.0, 1.0).posicast(1.0, 0.05).cancel.posicast().is_some());
    /// ```
    #[must_use]
    pub fn posicast(self, period: f64, zeta: f64) -> Move {
        Move {
            cancel: Cancel::Posicast(Posicast::new(Mode::new(period, zeta))),
            ..self
        }
    }

    /// Shapes the move with `shaper` ([`Cancel::Shaper`]), in place of any
    /// Posicast mode: the command is the convolution of a three-region move
    /// with the shaper's impulses, timed about their centroid, so that it
    /// starts at `p0` and ends on the target, within `v_max` and `a_max`,
    /// at the fastest whole multiple of `dt` (or the given time). The error
    /// codes are Posicast's (`jmp…`).
    ///
    /// ```
    /// use jm_core::shaper::{Design, Mode, Shaper};
    /// use jm_core::{Generator, Move, Profile};
    /// let mode = Mode { period: 1.0, zeta: 0.0 };
    /// let zvd = Shaper::design(Design::Zvd, mode)?;
    /// let t = Generator::new(Profile::TylerA, 0.01)
    ///     .axis(Move::new(0.0, 1.0, 0.67, 0.2).shaped(zvd))
    ///     .fastest()?;
    /// assert!((t.eval_axis(0, 0.0)?.p).abs() < 1e-12);
    /// assert!((t.eval_axis(0, t.duration())?.p - 1.0).abs() < 1e-12);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    #[must_use]
    pub fn shaped(self, shaper: Shaper) -> Move {
        Move {
            cancel: Cancel::Shaper(shaper),
            ..self
        }
    }

    /// The mode this axis cancels with Posicast: its Posicast parameters
    /// when the period is above zero (`P = 0` turns Posicast off for the
    /// axis, memo §3.1).
    pub(crate) fn cancelled_mode(&self) -> Option<&Posicast> {
        self.cancel.posicast().filter(|p| p.mode.period > 0.)
    }

    /// Whether the axis's command is not its own three-region move: Posicast
    /// with a period above zero, or a shaper. This is the one rule for "is
    /// this axis shaped"; which entry point's codes the checks give is
    /// [`entry_family`].
    pub(crate) fn is_shaped(&self) -> bool {
        self.cancelled_mode().is_some() || self.cancel.shaper().is_some()
    }

    /// The Posicast period and damping ratio the checks see: `(0, 0)` for
    /// an axis without Posicast.
    #[inline(always)]
    fn posicast_values(&self) -> (f64, f64) {
        self.cancel
            .posicast()
            .map_or((0., 0.), |p| (p.mode.period, p.mode.zeta))
    }
}

/// Checks every input: the axis count, then each axis in turn
/// ([`validate_axis`]).
pub(crate) fn validate(
    entry: Family,
    profile: Profile,
    dt: f64,
    tf: f64,
    axes: &[Move],
) -> Result<(), Error> {
    axis_count(entry, axes)?;
    axes.iter()
        .try_for_each(|m| validate_axis(entry, profile, dt, tf, m))
}

/// 1 to [`MAX_AXES`] axes (E1 / E21), else the entry's `…NAxesError`.
pub(crate) fn axis_count(entry: Family, axes: &[Move]) -> Result<(), Error> {
    if axes.is_empty() || axes.len() > MAX_AXES {
        return Err(entry.n_axes());
    }
    Ok(())
}

/// The memo's checks of one axis, in its order (memo §2.1 E2–E8; §3.1
/// E22–E29 for Posicast, whose `af != 0` rule comes from the inner
/// `jmCalcTrajectory`, so after them), then what the memo did not check:
/// a non-finite position or `tf`, or a value outside the numeric domain, is
/// [`Error::Failed`]. A NaN or an infinity fails the check it belongs to.
pub(crate) fn validate_axis(
    entry: Family,
    profile: Profile,
    dt: f64,
    tf: f64,
    m: &Move,
) -> Result<(), Error> {
    let tyler_c = profile.accelerated_frame();
    if inputs_ok(tyler_c, dt, tf, m) {
        return Ok(());
    }
    early_checks(entry, tyler_c, dt, m)?;
    af_nonzero(tyler_c, tf, m)?;
    finite_in_domain(dt, tf, m)
}

/// `0` for a finite `x`, NaN for an infinite or NaN one: one subtraction,
/// where `x.is_finite()` compiles to a dozen integer instructions. So
/// `zero_if_finite(x) == 0.` is `x.is_finite()`, and a sum of them is 0
/// exactly when every term is finite.
#[inline(always)]
#[allow(clippy::eq_op)] // x - x is the point: 0, or NaN for a non-finite x
#[doc(hidden)]
pub fn zero_if_finite(x: f64) -> f64 {
    x - x
}

/// Whether one axis passes every check of [`early_checks`], [`af_nonzero`]
/// and [`finite_in_domain`]: exactly their conjunction, computed at once
/// and without a branch per value, so that good input (the usual case)
/// costs a few dozen instructions, and only bad input runs the checks in
/// the memo's order (which then find its first fault).
///
/// `|x|` is in the domain exactly when `|x| <= DOMAIN_MAX` (false for NaN)
/// and not `0 < |x| < DOMAIN_MIN`, which is [`in_domain`]. (It must be
/// given values in registers: read from a copy just stored, its wide loads
/// wait for the narrow stores.)
#[inline(always)]
#[doc(hidden)]
pub fn inputs_ok(tyler_c: bool, dt: f64, tf: f64, m: &Move) -> bool {
    let (period, zeta) = m.posicast_values();
    let all = [
        dt, tf, m.p0, m.v0, m.pf, m.vf, m.af, m.v_max, m.a_max, period, zeta, 0.,
    ];
    let out = all.into_iter().fold(0, |bad, x| bad | outside_domain(x)) >> 63 != 0;
    let af_ok = if tyler_c {
        m.af.abs() < m.a_max
    } else {
        m.af.abs() <= m.a_max
    };
    !out & (dt > 0.)
        & (m.v_max > 0.)
        & (m.a_max > 0.)
        & (m.v0.abs() <= m.v_max)
        & (m.vf.abs() <= m.v_max)
        & af_ok
        & (period >= 0.)
        & (zeta >= 0.)
        & (tf != 0. || m.af == 0. || tyler_c)
}

/// `0 < x < ∞` (NaN is not). (Only bad input reaches the ordered checks;
/// good input passes [`inputs_ok`].)
#[inline(always)]
fn positive_finite(x: f64) -> bool {
    x > 0. && x < f64::INFINITY
}

/// E2–E7 (E22–E27) and, for Posicast, E28–E29: `dt`, `v_max`, `a_max`,
/// `v0`, `vf`, `af` (`>= a_max` refused for TylerC: its mean acceleration would not be positive), `P`, `zeta`,
/// with the entry point's codes.
#[doc(hidden)]
pub fn early_checks(entry: Family, tyler_c: bool, dt: f64, m: &Move) -> Result<(), Error> {
    if !positive_finite(dt) {
        return Err(entry.neg_dt());
    }
    if !positive_finite(m.v_max) {
        return Err(entry.neg_vmax());
    }
    if !positive_finite(m.a_max) {
        return Err(entry.neg_amax());
    }
    if !(m.v0.abs() <= m.v_max) {
        return Err(entry.v0_big());
    }
    if !(m.vf.abs() <= m.v_max) {
        return Err(entry.vf_big());
    }
    let af_ok = if tyler_c {
        m.af.abs() < m.a_max
    } else {
        m.af.abs() <= m.a_max
    };
    if !af_ok {
        return Err(entry.af_big());
    }
    if let Some(pc) = m.cancel.posicast() {
        if !(pc.mode.period >= 0. && pc.mode.period < f64::INFINITY) {
            return Err(Error::PNegP0Error);
        }
        if !(pc.mode.zeta >= 0. && pc.mode.zeta < f64::INFINITY) {
            return Err(Error::PNegZetaError);
        }
    }
    Ok(())
}

/// E8: a final acceleration needs a moving target (`tf != 0`) or TylerC;
/// always `jmcAfNonzeroError` (Posicast hands it to `jmCalcTrajectory`).
#[doc(hidden)]
pub fn af_nonzero(tyler_c: bool, tf: f64, m: &Move) -> Result<(), Error> {
    if tf == 0. && m.af != 0. && !tyler_c {
        return Err(Error::CAfNonzeroError);
    }
    Ok(())
}

/// Finite positions and `tf`, and every value in the numeric domain, else
/// [`Error::Failed`].
#[inline]
#[doc(hidden)]
pub fn finite_in_domain(dt: f64, tf: f64, m: &Move) -> Result<(), Error> {
    // The earlier checks left the signs and the limits' finiteness; the
    // domain test refuses infinities and NaN too (`out_of_domain` names
    // the value; this is the same test, unnamed). All eleven at once: a
    // fold with `&` has no branch per value.
    let (period, zeta) = m.posicast_values();
    let all = [
        dt, tf, m.p0, m.v0, m.pf, m.vf, m.af, m.v_max, m.a_max, period, zeta,
    ];
    if !all.iter().fold(true, |ok, &x| ok & in_domain(x)) {
        return Err(Error::Failed);
    }
    Ok(())
}

/// The codes of an axis's later faults (its `T`, its search, its
/// columns): Posicast's where it is shaped (Posicast with `P > 0`, or a
/// shaper), else `jmCalcTrajectory`'s, which the memo hands `P = 0` to.
pub(crate) fn late_family(m: &Move) -> Family {
    if m.is_shaped() {
        Family::Posicast
    } else {
        Family::Calc
    }
}

/// `n_T` for a specified total time: a positive whole multiple of `dt`
/// within [`T_MULTIPLE_EPS`] (or, for large multiples, within the rounding
/// of `k*dt/dt`: 4 ulps of `n`), and small enough for the C struct's `int`.
#[doc(hidden)]
pub fn steps(family: Family, t_total: f64, dt: f64) -> Result<usize, Error> {
    let n = t_total / dt;
    let tol = T_MULTIPLE_EPS.max(4. * f64::EPSILON * n.abs());
    if !(t_total > 0. && n.is_finite() && (n - n.round()).abs() <= tol && n.round() >= 1.) {
        return Err(family.bad_t());
    }
    if n.round() > f64::from(i32::MAX) {
        return Err(family.p_aloc());
    }
    Ok(n.round() as usize)
}

/// The entry point whose codes the input checks give: `jmPosicastTrajectory`'s
/// (`jmp…`) once any axis carries Posicast parameters, even with `P = 0`
/// (the C `jmPosicastTrajectory` gives every axis some), or a shaper, else
/// `jmCalcTrajectory`'s. Which axes are shaped is [`Move::is_shaped`].
pub(crate) fn entry_family(axes: &[Move]) -> Family {
    if axes.iter().any(|m| !m.cancel.is_none()) {
        Family::Posicast
    } else {
        Family::Calc
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zero_if_finite_is_is_finite() {
        for x in [
            0.,
            -0.,
            1.,
            -1e308,
            f64::MAX,
            f64::MIN,
            f64::MIN_POSITIVE,
            5e-324,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
        ] {
            assert_eq!(zero_if_finite(x) == 0., x.is_finite(), "{x}");
        }
    }

    /// `in_domain` is the domain's definition, `|x| <= DOMAIN_MAX` and not
    /// `0 < |x| < DOMAIN_MIN`, at its ends, beside them and beyond.
    #[test]
    fn in_domain_is_the_definition() {
        let up = |x: f64| f64::from_bits(x.to_bits() + 1);
        let down = |x: f64| f64::from_bits(x.to_bits() - 1);
        for x in [
            0.,
            -0.,
            1.,
            DOMAIN_MIN,
            up(DOMAIN_MIN),
            down(DOMAIN_MIN),
            DOMAIN_MAX,
            up(DOMAIN_MAX),
            down(DOMAIN_MAX),
            5e-324,
            f64::MIN_POSITIVE,
            f64::MAX,
            f64::INFINITY,
            f64::NAN,
        ] {
            for x in [x, -x] {
                let a = x.abs();
                let want = a <= DOMAIN_MAX && !(a > 0. && a < DOMAIN_MIN);
                assert_eq!(in_domain(x), want, "{x:e}");
            }
        }
    }

    /// The ordered checks' verdict on one axis.
    fn ordered(tyler_c: bool, dt: f64, tf: f64, m: &Move) -> bool {
        early_checks(Family::Calc, tyler_c, dt, m).is_ok()
            && af_nonzero(tyler_c, tf, m).is_ok()
            && finite_in_domain(dt, tf, m).is_ok()
    }

    /// `inputs_ok` is exactly the conjunction of the ordered checks, on
    /// every field drawn from the boundary values of each check (signed
    /// zeros, the domain's ends and the doubles beside them, the limits,
    /// infinities and NaN), 200,000 seeded combinations.
    #[test]
    fn the_quick_check_is_the_ordered_checks() {
        let up = |x: f64| f64::from_bits(x.to_bits() + 1);
        let down = |x: f64| f64::from_bits(x.to_bits() - 1);
        let specials = [
            0.,
            -0.,
            1.,
            -1.,
            0.2,
            0.67,
            -0.67,
            up(0.67),
            down(0.2),
            up(0.2),
            DOMAIN_MIN,
            down(DOMAIN_MIN),
            -DOMAIN_MIN,
            DOMAIN_MAX,
            up(DOMAIN_MAX),
            -DOMAIN_MAX,
            f64::MIN_POSITIVE,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
            -f64::NAN,
        ];
        let mut rng = crate::TestRng::new(8);
        let (mut agree_ok, mut agree_bad) = (0, 0);
        for _ in 0..200_000 {
            // Each field a special value or a plain one, so that a single
            // fault is common.
            let mut pick = |plain: f64| {
                if rng.chance(0.7) {
                    plain
                } else {
                    specials[rng.below(specials.len())]
                }
            };
            let (dt, tf) = (pick(0.1), pick(0.));
            let mut m = Move::new(pick(0.), pick(1.), pick(0.67), pick(0.2))
                .velocities(pick(0.1), pick(-0.1));
            m.af = pick(0.);
            let pc = Posicast::new(Mode::new(pick(1.), pick(0.05)));
            let (with_pc, tyler_c) = (pick(1.) > 0.5, pick(0.) > 0.5);
            if with_pc {
                m.cancel = Cancel::Posicast(pc);
            }
            let want = ordered(tyler_c, dt, tf, &m);
            assert_eq!(
                inputs_ok(tyler_c, dt, tf, &m),
                want,
                "{tyler_c} {dt} {tf} {m:?}"
            );
            if want {
                agree_ok += 1;
            } else {
                agree_bad += 1;
            }
        }
        // Both verdicts well represented.
        assert!(
            agree_ok > 10_000 && agree_bad > 10_000,
            "{agree_ok} {agree_bad}"
        );
    }
}
