//! # jm — jerk-minimizing trajectories
//!
//! A Rust port of D. Wells' 1999 NRAO "jm" package (GBT memo, "Jerk-Minimizing
//! Trajectory Generator in C"): Tyler's three-region trajectories with five
//! acceleration profiles ([`Profile`]), the fastest-time binary search, the
//! piecewise-parabolic (PVA) tables with extrapolating evaluation, and Smith's
//! half-cycle Posicast vibration cancelling ([`Posicast`]); with the HIRDLS
//! scan-mirror algorithms ([`hirdls`]) and the memo's spring-mass simulator
//! ([`sim`]).
//!
//! This crate is the front door: it re-exports the products, each a crate of
//! its own, so the compiler keeps them apart:
//!
//! - `jm-core` — the trajectories (everything at this crate's root); no
//!   `unsafe`, and no C, command-line or HIRDLS dependency;
//! - `jm-hirdls` — [`hirdls`], built on `jm-core`'s public API;
//! - `jm-sim` — [`sim`] and [`identify`], likewise.
//!
//! The C ABI of the original (`jmInclude.h`, `-ljm`) lives here, in a hidden
//! `ffi` module (feature `capi`), not part of the Rust API; it only checks,
//! converts and delegates, through the same public API. Feature `serde`
//! derives Serialize/Deserialize on the public data types, `json` adds the
//! JSON helpers, and `cli` builds the `jm` command line.
//!
//! ```
//! use jm::{Generator, Move, Profile};
//!
//! // The memo's demonstration: two axes, jmTylerB, jmFastest, dt = 0.02 s,
//! // osculating with a target that moves at about the sidereal rate.
//! let traj = Generator::new(Profile::TylerB, 0.020)
//!     .target_time(9.9)
//!     .axis(Move::new(104.144423, 106.603651, 0.66, 0.2).velocities(-0.000404, 0.003625))
//!     .axis(Move::new(48.766487, 47.693706, 0.33, 0.2).velocities(0.0, 0.003136))
//!     .fastest()?;
//! assert!((traj.duration() - 9.9).abs() < 1e-9);
//! assert_eq!(traj.n_t(), 495);
//! assert!(traj.axes()[0].header.slowest);
//! let at = traj.eval(9.0137)?;
//! assert!(at[1].v.abs() < 0.33);
//! # Ok::<(), jm::Error>(())
//! ```
//!
//! Where this port differs from the 1999 listing (whose scan lost or
//! garbled parts), it follows the memo's prose, and the difference is
//! documented on the item concerned (TylerC's mean acceleration, TylerC's
//! real-velocity check, the Posicast bisector sign).

#![deny(unsafe_code)]
#![deny(unsafe_op_in_unsafe_fn)]
#![warn(missing_docs)]
// `!(x <= limit)` is deliberate throughout: it is true for NaN, so a NaN
// fails every check instead of slipping through one.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

#[doc(inline)]
pub use jm_core::*;
#[doc(inline)]
pub use jm_hirdls as hirdls;
#[doc(inline)]
pub use jm_sim as sim;
#[doc(inline)]
pub use jm_sim::identify;

/// The C ABI (`jmInclude.h`, `hirdls.h`, `jmShaper.h`, `jmOnline.h`, `jmLimited.h`): not part of the Rust
/// API (hidden from the docs and free to change with the C side); Rust
/// programs use the types above.
#[cfg(feature = "capi")]
#[allow(unsafe_code)]
#[doc(hidden)]
pub mod ffi;

/// The README's Rust examples run as doctests, so they stay true.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;

/// The guide's Rust examples (`docs/*.md` pages with Rust code blocks) run
/// as doctests too, so every example in the guide compiles and does what it
/// says.
#[cfg(doctest)]
mod guide_doctests {
    #[doc = include_str!("../docs/rust.md")]
    struct RustGuide;
    #[doc = include_str!("../docs/shapers.md")]
    struct ShapersGuide;
    #[doc = include_str!("../docs/online.md")]
    struct OnlineGuide;
    #[doc = include_str!("../docs/limits.md")]
    struct LimitsGuide;
}
