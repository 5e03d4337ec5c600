//! HIRDLS scan-mirror algorithms (L. Ames, "Scan Table Interpolation
//! Algorithms", 1998; SPEC §7).
//!
//! Built so far: scan tables read from CSV with precise errors
//! ([`ScanTable`]), and their interpolation by the memo's Eqs. 1–3 with the
//! constant, sine-bell and versine profiles ([`Motion`]). The pretest report,
//! safing (Eqs. 4–9) and the emergency stop (Eq. 10) are still to come.
//!
//! ```
//! use jm::hirdls::{AccelProfile, MirrorAxis, MirrorState, Motion, ScanTable};
//! let csv = "dt,az,el,az_rate,el_rate\n1.0,0,100,0,0\n1.0,50,100,0,0\n";
//! let m = Motion::new(&ScanTable::from_csv(MirrorState::default(), csv)?, AccelProfile::Versine);
//! let mid = m.eval(MirrorAxis::El, 0.5);
//! assert!((mid.angle - 50.0).abs() < 1e-9); // half way at the half interval
//! # Ok::<(), jm::hirdls::CsvError>(())
//! ```

mod config;
mod interp;
mod report;
mod safing;
mod table;

pub use config::{AxisConfig, Config};
pub use interp::{AccelProfile, AxisState, MirrorAxis, Motion, Segment};
pub use report::{AxisReport, Report, Violation, ViolationKind};
pub use safing::{AxisSafing, SafingPlan};
pub use table::{CsvError, CsvErrorKind, Entry, MirrorState, ScanTable, CSV_HEADER};
