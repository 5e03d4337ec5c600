//! HIRDLS scan-mirror algorithms (L. Ames, "Scan Table Interpolation
//! Algorithms", 1998).
//!
//! - [`ScanTable`]: an initial state and entries, read from CSV with errors
//!   that give the line and column;
//! - [`Motion`]: the table interpolated by Eqs. 1–3 with the constant,
//!   sine-bell or versine profile, evaluable and sampleable at any time;
//! - [`Report`]: the pretest ("test algorithm") — peaks, extreme travel,
//!   average power under a stated motor model, violations — as text or JSON;
//! - [`SafingPlan`]: safing from any state or during a table (Eqs. 4–9);
//! - [`Monitor`]: the emergency stop (Eq. 10) with a look-ahead monitor;
//! - [`read_text`]: a configuration, job file or table read with a size cap
//!   ([`MAX_CONFIG_BYTES`], [`MAX_TABLE_BYTES`]).
//!
//! Built on `jm-core`'s public API: its numeric domain
//! ([`jm_core::problem::in_domain`]), its number format ([`jm_core::print`])
//! and, with feature `json`, its JSON helpers.
//! Its own error types: [`InputError`] for any unusable input, [`CsvError`]
//! for a table's text (with line and column).
//!
//! ```
//! use jm_hirdls::{AccelProfile, MirrorAxis, MirrorState, Motion, ScanTable};
//! let csv = "dt,az,el,az_rate,el_rate\n1.0,0,100,0,0\n1.0,50,100,0,0\n";
//! let m = Motion::new(&ScanTable::from_csv(MirrorState::default(), csv)?, AccelProfile::Versine);
//! let mid = m.eval(MirrorAxis::El, 0.5);
//! assert!((mid.angle - 50.0).abs() < 1e-9); // half way at the half interval
//! # Ok::<(), jm_hirdls::CsvError>(())
//! ```

#![forbid(unsafe_code)]
#![warn(missing_docs)]
// `!(x <= limit)` is deliberate throughout: it is true for NaN, so a NaN
// fails every check instead of slipping through one.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

mod config;
mod error;
mod estop;
mod input;
mod interp;
mod report;
mod safing;
mod table;

pub use config::{AxisConfig, CheckedConfig, Config, Motor, LIMIT_TOLERANCE};
pub use error::InputError;
pub use estop::{can_stop, critical_rate, Braking, EStop, Monitor};
pub use input::{read_bounded, read_text, ReadError, MAX_CONFIG_BYTES, MAX_TABLE_BYTES};
pub use interp::{
    AccelProfile, AxisState, MirrorAxis, Motion, ParseAccelProfileError, Samples, Segment,
    MAX_SAMPLES,
};
pub use report::{AxisReport, Report, Violation, ViolationKind};
pub use safing::{
    AxisSafing, Piece, Pieces, SafingCase, SafingMethod, SafingPlan, SafingStart, Travel,
    SAFING_MONITOR_HZ,
};
pub use table::{CsvError, CsvErrorKind, Entry, MirrorState, ScanTable, CSV_HEADER};

/// The seeded generator of the unit tests, shared with the integration tests.
#[cfg(test)]
#[path = "../../../tests/common/rng.rs"]
mod test_rng;
#[cfg(test)]
pub(crate) use test_rng::Rng as TestRng;

/// A table starting at rest at 0 (for the unit tests).
#[cfg(test)]
pub(crate) fn at_rest(entries: Vec<Entry>) -> ScanTable {
    ScanTable::new(MirrorState::default(), entries).unwrap()
}
