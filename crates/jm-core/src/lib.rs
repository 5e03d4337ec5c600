//! # jm-core — the jerk-minimizing trajectories themselves
//!
//! The safe core of jm, a Rust port of D. Wells' 1999 NRAO "jm" package
//! (GBT memo, "Jerk-Minimizing Trajectory Generator in C"): Tyler's
//! three-region trajectories with the acceleration profiles of [`Profile`],
//! the fastest-time search, the piecewise-parabolic (PVA) tables with
//! extrapolating evaluation, Smith's Posicast vibration cancelling
//! ([`Posicast`]) and the other input shapers ([`shaper`]), each for a
//! resonant [`Mode`] and chosen per axis ([`Cancel`]).
//!
//! Plain data in, plain data out, and no `unsafe`. It depends on nothing but
//! `thiserror` (and `serde`/`serde_json` with features `serde` and `json`).
//! Most programs depend on the `jm-trajectories` crate (library `jm`), which
//! re-exports this crate with the HIRDLS algorithms and the simulator and
//! carries the C ABI; a program that wants only the trajectories can depend
//! on this one.
//!
//! ```
//! use jm_core::{Generator, Move, Profile};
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
//! # Ok::<(), jm_core::Error>(())
//! ```
//!
//! Where this port differs from the 1999 listing (whose scan lost or
//! garbled parts), it follows the memo's prose, and the difference is
//! documented on the item concerned (TylerC's mean acceleration, TylerC's
//! real-velocity check, the Posicast bisector sign).

#![forbid(unsafe_code)]
#![warn(missing_docs)]
// `!(x <= limit)` is deliberate throughout: it is true for NaN, so a NaN
// fails every check instead of slipping through one.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

// The layers, each importing only from those above it in this list (see
// ARCHITECTURE.md; `tests/layers.rs` checks it). The folders are private and
// their modules are re-exported here, so the public paths stay
// `jm_core::solve`, `jm_core::table`, ...
mod model;
use model::domain;
pub use model::{error, header, mode, problem, profile, shaper};
mod solver;
use solver::{closed, jerk, range};
pub use solver::{posicast, search, solve, state};
mod output;
pub use output::{print, table, text};
pub mod demo;
// The JSON writers the command line, the Python package and the HIRDLS
// reports share (feature `json`): not part of the Rust API.
#[cfg(feature = "json")]
#[doc(hidden)]
pub mod json;
#[doc(hidden)]
pub mod pipeline;
pub mod plan;
pub mod trajectory;

pub use error::{Code, Entry, Error, ErrorKind, Family};
pub use mode::{Mode, Posicast};
pub use plan::{Online, Plan};
pub use problem::{Cancel, Sync};
pub use profile::{ParseProfileError, Profile};
pub use solve::Solution;
pub use state::Pvaj;
pub use table::{Pva, TableRef};
pub use trajectory::{
    Axis, AxisHeader, Generator, Header, Move, Row, Timing, Trajectory, MAX_AXES,
};

/// The seeded generator of the crate's randomised unit tests: the one the
/// integration tests and benches use (`tests/common/rng.rs`).
#[cfg(test)]
#[path = "../../../tests/common/rng.rs"]
mod test_rng;
#[cfg(test)]
pub(crate) use test_rng::Rng as TestRng;
