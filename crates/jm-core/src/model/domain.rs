//! The numeric domain: the magnitudes every input value must have
//! ([`DOMAIN_MIN`] to [`DOMAIN_MAX`], or 0), where nothing the solver or a
//! shaper computes overflows or vanishes into the subnormals.
//!
//! Layer 1 (the model): imports nothing.

/// The numeric domain: every input value (positions, velocities,
/// accelerations, limits, `dt`, `tf`, the Posicast period and damping) is 0
/// or has a magnitude in `[DOMAIN_MIN, DOMAIN_MAX]`.
///
/// Inside it no product or quotient of the solver's intermediate values can
/// overflow or lose itself in the subnormals, so every trajectory it returns
/// is finite and within its bounds. A value outside it is refused with
/// [`ErrorKind::OutOfDomain`](crate::ErrorKind::OutOfDomain), which names
/// it (C: `jmFailed`, "Specified trajectory is not feasible";
/// [`out_of_domain`](crate::problem::out_of_domain) names it too). The 1999
/// code had no such check: at `|p| ~ 1e308` it returned NaN rows, and at
/// `1e-170` a wrong `T`, both as success.
///
/// ```
/// use jm_core::trajectory::{in_domain, DOMAIN_MAX};
/// assert!(in_domain(DOMAIN_MAX) && in_domain(-DOMAIN_MAX) && !in_domain(2.0 * DOMAIN_MAX));
/// ```
pub const DOMAIN_MAX: f64 = 1e100;

/// The smallest non-zero magnitude in the numeric domain ([`DOMAIN_MAX`]).
///
/// ```
/// use jm_core::trajectory::{in_domain, DOMAIN_MIN};
/// assert!(in_domain(DOMAIN_MIN) && !in_domain(DOMAIN_MIN / 2.0) && in_domain(0.0));
/// ```
pub const DOMAIN_MIN: f64 = 1e-100;

/// Whether `x` is in the numeric domain: 0, or finite with a magnitude in
/// `[DOMAIN_MIN, DOMAIN_MAX]`.
///
/// ```
/// use jm_core::trajectory::in_domain;
/// assert!(in_domain(0.0) && in_domain(-3.5) && in_domain(1e100));
/// assert!(!in_domain(1e308) && !in_domain(1e-170) && !in_domain(f64::NAN));
/// ```
#[must_use]
#[inline]
pub fn in_domain(x: f64) -> bool {
    outside_domain(x) >> 63 == 0
}

/// A word whose top bit is set exactly when `x` is outside the numeric
/// domain ([`in_domain`]), so that the OR over many values tests them all
/// at once, without a branch.
///
/// On the bits `a` of `|x|` (`a < 2^63`), whose order is that of the
/// magnitudes (NaN and infinity above every finite value): `hi - a` is
/// negative above DOMAIN_MAX, and `(a - lo) ^ (a - 1)` is negative exactly
/// for `0 < a < lo` (then `a - lo < 0 <= a - 1`).
#[inline(always)]
pub(crate) fn outside_domain(x: f64) -> u64 {
    let a = x.to_bits() & !(1 << 63);
    let (lo, hi) = (DOMAIN_MIN.to_bits(), DOMAIN_MAX.to_bits());
    hi.wrapping_sub(a) | (a.wrapping_sub(lo) ^ a.wrapping_sub(1))
}
