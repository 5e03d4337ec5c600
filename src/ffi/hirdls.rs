//! The HIRDLS C API (`include/hirdls.h`): opaque handles for tables and
//! motions, plain structs for states, configuration and results, integer
//! status codes with messages, and free functions. Like the jm layer, each
//! function only checks, converts and delegates to `crate::hirdls`, inside the
//! one panic boundary (`super::boundary`), under the pointer contract of
//! the `ffi` module.
//!
//! The plain structs are this layer's own, `#[repr(C)]` in the header's
//! layout, and converted at the boundary: the Rust types of
//! `crate::hirdls` are free to change without changing `hirdls.h`.

use super::boundary::{ffi_panic_boundary, try_ref, OnPanic};
use crate::hirdls::{self as h, AccelProfile, MirrorAxis};
use std::ffi::CStr;
use std::os::raw::{c_char, c_int};

/// The tolerance on the position limits, relative to their magnitude.
///
/// An angle beyond a limit by at most this fraction of the larger of the
/// axis's `|min|` and `|max|` counts as on the limit: the pretest, the
/// safing plans (their `within_limits`) and the e-stop all judge the limits
/// so. 1e-9 is far above the rounding of a plan's or a table's angles
/// (about 1e-16 of their magnitude, times the few operations that make
/// them) and far below any physical meaning (0.05 nrad for limits of
/// 50,000 urad).
///
/// ```
/// assert_eq!(jm::ffi::hirdls::HIRDLS_LIMIT_TOLERANCE, jm::hirdls::LIMIT_TOLERANCE);
/// ```
pub const HIRDLS_LIMIT_TOLERANCE: f64 = 1e-9;

/// The most samples one request may take (C: hirdlsEmergencyMonitor): 10^8.
///
/// It bounds the sampling of a motion and the e-stop monitor (whose
/// `rate_hz` times the motion's duration must stay below it): a 100 s
/// table at 1 MHz.
///
/// ```
/// assert_eq!(jm::ffi::hirdls::HIRDLS_MAX_SAMPLES, jm::hirdls::MAX_SAMPLES);
/// ```
pub const HIRDLS_MAX_SAMPLES: u64 = 100_000_000;

// The header needs the numbers themselves; they are the library's.
const _: () = assert!(HIRDLS_MAX_SAMPLES == h::MAX_SAMPLES);
const _: () = assert!(HIRDLS_LIMIT_TOLERANCE == h::LIMIT_TOLERANCE);

/// Status codes of the HIRDLS C API.
///
/// Every function that returns an `int` status returns `hirdlsOk` (0) or
/// one of these; `hirdlsStrError` gives each one's message. On an error
/// nothing is written through the output pointers and nothing is
/// allocated, except that `hirdlsTableFromCsv` reports where a malformed
/// line is.
///
/// ```
/// assert_eq!(jm::ffi::hirdls::HirdlsStatus::hirdlsCsvError as i32, 4);
/// ```
#[repr(C)]
#[allow(non_camel_case_types, clippy::enum_variant_names)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum HirdlsStatus {
    /// Success.
    hirdlsOk = 0,
    /// A required pointer was NULL.
    hirdlsNullPointer,
    /// The profile is not 0 (const), 1 (sine bell) or 2 (versine).
    hirdlsBadProfile,
    /// The axis is not 0 (az) or 1 (el).
    hirdlsBadAxis,
    /// The CSV text is malformed (line and column are returned).
    hirdlsCsvError,
    /// A configuration value is unusable.
    hirdlsBadConfig,
    /// A time or rate that is not finite (or not positive where required).
    hirdlsBadNumber,
    /// An internal error (not expected; nothing is written).
    hirdlsInternalError,
    /// The safing alternative is not 1, 2 or 3.
    hirdlsBadAlternative,
    /// Memory for a table, motion or report could not be had (nothing is made).
    ///
    /// Returned instead of an abort by `hirdlsTableFromCsv`,
    /// `hirdlsMotionNew` and `hirdlsPretest`, whose memory grows with the
    /// table (about 40 bytes an entry for a table, 128 for a motion).
    hirdlsOutOfMemory,
}

impl HirdlsStatus {
    const ALL: [HirdlsStatus; 10] = [
        HirdlsStatus::hirdlsOk,
        HirdlsStatus::hirdlsNullPointer,
        HirdlsStatus::hirdlsBadProfile,
        HirdlsStatus::hirdlsBadAxis,
        HirdlsStatus::hirdlsCsvError,
        HirdlsStatus::hirdlsBadConfig,
        HirdlsStatus::hirdlsBadNumber,
        HirdlsStatus::hirdlsInternalError,
        HirdlsStatus::hirdlsBadAlternative,
        HirdlsStatus::hirdlsOutOfMemory,
    ];

    fn message(self) -> &'static CStr {
        match self {
            HirdlsStatus::hirdlsOk => c"success",
            HirdlsStatus::hirdlsNullPointer => c"a required pointer is NULL",
            HirdlsStatus::hirdlsBadProfile => c"unknown profile (0 const, 1 sine bell, 2 versine)",
            HirdlsStatus::hirdlsBadAxis => c"unknown axis (0 az, 1 el)",
            HirdlsStatus::hirdlsCsvError => c"malformed scan-table CSV",
            HirdlsStatus::hirdlsBadConfig => c"unusable configuration value",
            HirdlsStatus::hirdlsBadNumber => c"time or rate not finite or not positive",
            HirdlsStatus::hirdlsInternalError => c"internal error",
            HirdlsStatus::hirdlsBadAlternative => {
                c"unknown safing alternative (1 at once, 2 finish the half-interval, 3 by threshold)"
            }
            HirdlsStatus::hirdlsOutOfMemory => {
                c"out of memory: the table is too large for the memory available"
            }
        }
    }
}

/// A required pointer that is NULL, as a function body's result.
const NULL: Result<(), HirdlsStatus> = Err(HirdlsStatus::hirdlsNullPointer);

/// A HIRDLS status as the body of an exported function returns it; a
/// panic is `hirdlsInternalError`.
impl OnPanic for Result<(), HirdlsStatus> {
    fn on_panic() -> Self {
        Err(HirdlsStatus::hirdlsInternalError)
    }
}

/// The mirror's state on both axes.
///
/// Angles and rates in the scan table's units (for example urad and
/// urad/s).
///
/// ```
/// use jm::ffi::hirdls::HirdlsState;
/// let s = HirdlsState { az: 1.0, ..Default::default() };
/// assert_eq!(jm::hirdls::MirrorState::from(s).az, 1.0);
/// ```
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct HirdlsState {
    /// Azimuth angle.
    pub az: f64,
    /// Elevation angle.
    pub el: f64,
    /// Azimuth rate (angle per second).
    pub az_rate: f64,
    /// Elevation rate (angle per second).
    pub el_rate: f64,
}

/// Angle, rate and acceleration of one axis.
///
/// In the scan table's units (for example urad, urad/s, urad/s^2).
///
/// ```
/// let s = jm::ffi::hirdls::HirdlsAxisState::from(jm::hirdls::AxisState { angle: 1.0, rate: 2.0, accel: 3.0 });
/// assert_eq!((s.angle, s.rate, s.accel), (1.0, 2.0, 3.0));
/// ```
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct HirdlsAxisState {
    /// Angle.
    pub angle: f64,
    /// Angular rate.
    pub rate: f64,
    /// Angular acceleration.
    pub accel: f64,
}

/// One axis's limits and motor model.
///
/// Angles, rates and accelerations are in the scan table's units, which
/// need only be consistent (the memo: urad, urad/s, urad/s^2, with times
/// in seconds). Power model (stated in the report): torque `= J*alpha +
/// spring*(theta - neutral)`, motor current `torque/K_t`, copper loss
/// `R*current^2`.
///
/// ```
/// use jm::ffi::hirdls::HirdlsAxisConfig;
/// let a = HirdlsAxisConfig::from(jm::hirdls::AxisConfig::example());
/// assert!(a.min < a.safe && a.safe < a.max);
/// ```
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HirdlsAxisConfig {
    /// Lowest allowed angle (below `max`).
    pub min: f64,
    /// Highest allowed angle.
    pub max: f64,
    /// Largest allowed |rate| (positive).
    pub rate_max: f64,
    /// Largest allowed |acceleration| (positive).
    pub accel_max: f64,
    /// Moment of inertia `J`.
    pub inertia: f64,
    /// Motor torque constant `K_t` (torque per unit current; not 0).
    pub torque_constant: f64,
    /// Winding resistance `R` (not negative).
    pub resistance: f64,
    /// Restoring spring constant (torque per unit angle; 0 for none).
    pub spring: f64,
    /// Angle at which the spring exerts no torque.
    pub neutral: f64,
    /// The safe angle, which safing brings the axis to rest at (within
    /// `[min, max]`).
    pub safe: f64,
    /// Maximum acceleration `alpha_x` for safing (positive; given, or
    /// derived from the axis's drives; C: `hirdlsAxisWithMotor`).
    pub safing_accel: f64,
    /// Emergency acceleration `alpha_E` for the e-stop (positive; given, or
    /// derived from the axis's drives; C: `hirdlsAxisWithMotor`).
    pub emergency_accel: f64,
}

/// The whole configuration: the state before entry 1 and both axes.
///
/// It is usable when every value is finite and 0 or of a magnitude from
/// 1e-100 to 1e100, and on each axis `min < max`, `rate_max`, `accel_max`,
/// `safing_accel` and `emergency_accel` are positive, `torque_constant`
/// is not 0, `inertia` and `resistance` are not negative, and `safe` lies
/// within `[min, max]`; the functions that take one refuse any other with
/// the status for an unusable configuration.
///
/// ```
/// use jm::ffi::hirdls::HirdlsConfig;
/// let c = HirdlsConfig::from(jm::hirdls::Config::example());
/// assert_eq!(jm::hirdls::Config::from(c), jm::hirdls::Config::example());
/// ```
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HirdlsConfig {
    /// The mirror state before entry 1 (each value defaults to 0).
    pub initial: HirdlsState,
    /// Azimuth.
    pub az: HirdlsAxisConfig,
    /// Elevation.
    pub el: HirdlsAxisConfig,
}

/// What one axis does over the whole table.
///
/// Times in seconds from the table's start; angles, rates and
/// accelerations in the table's units; power in the units the motor model
/// gives (`R*current^2`).
///
/// ```
/// let r = jm::ffi::hirdls::HirdlsAxisReport::default();
/// assert_eq!(r.peak_accel, 0.0);
/// ```
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct HirdlsAxisReport {
    /// Largest |acceleration| (the profile's peak, not its mean).
    pub peak_accel: f64,
    /// Largest |rate| (the initial state's included).
    pub peak_rate: f64,
    /// When the largest |rate| occurs.
    pub peak_rate_time: f64,
    /// Lowest angle, including the initial state and turning points inside
    /// intervals.
    pub min_angle: f64,
    /// When the lowest angle occurs.
    pub min_angle_time: f64,
    /// Highest angle (as `min_angle`).
    pub max_angle: f64,
    /// When the highest angle occurs.
    pub max_angle_time: f64,
    /// Copper loss averaged over the table's duration.
    pub avg_power: f64,
}

/// The pretest report: per-axis figures and the number of violations.
///
/// Written by `hirdlsPretest` into the caller's struct. Times in seconds
/// from the table's start; angles, rates and accelerations in the table's
/// units.
///
/// ```
/// use jm::ffi::hirdls::*;
/// let mut t = std::ptr::null_mut();
/// let csv = c"dt,az,el,az_rate,el_rate\n1,1000,0,0,0\n1,1000,99000,0,0\n";
/// assert_eq!(unsafe { hirdlsTableFromCsv(csv.as_ptr(), std::ptr::null(), &mut t, std::ptr::null_mut(), std::ptr::null_mut()) }, 0);
/// let mut r = HirdlsReport::default();
/// let c = HirdlsConfig::from(jm::hirdls::Config::example());
/// assert_eq!(unsafe { hirdlsPretest(t, &c, 0, &mut r) }, 0);
/// assert!(r.n_violations > 0 && r.duration == 2.0); // el 99,000 is past its limit
/// unsafe { hirdlsTableFree(t) };
/// ```
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct HirdlsReport {
    /// Total duration of the table, s (the sum of its entries' `dt`).
    pub duration: f64,
    /// What azimuth does.
    pub az: HirdlsAxisReport,
    /// What elevation does.
    pub el: HirdlsAxisReport,
    /// How many limit violations the table has: one for each entry, axis
    /// and limit it passes (below `min`, above `max`, |rate| above
    /// `rate_max`, peak |acceleration| above `accel_max`); at most INT_MAX.
    pub n_violations: c_int,
}

/// A safing plan: from `start` at `start_time` to rest at the safe angles.
///
/// Written by `hirdlsSafeFromState`, `hirdlsSafeDuring` and
/// `hirdlsSafeWhen` into the caller's struct (the memo's "Safing" and
/// "Emergency stop" sections). Times in seconds, angles, rates and
/// accelerations in the configuration's units.
///
/// ```
/// use jm::ffi::hirdls::*;
/// let s = HirdlsState { az: 4000.0, ..Default::default() };
/// let mut p = HirdlsSafing::default();
/// let c = HirdlsConfig::from(jm::hirdls::Config::example());
/// assert_eq!(unsafe { hirdlsSafeFromState(&c, &s, 0.0, 0, &mut p) }, 0);
/// // From rest: accelerate toward the safe angle 0, then brake, in two pieces.
/// assert_eq!((p.az_n_pieces, p.estop), (2, 0));
/// assert!(p.az_pieces[0].accel < 0.0 && p.az_pieces[1].accel > 0.0);
/// ```
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct HirdlsSafing {
    /// When safing starts, s: the command time, or (finishing the motion
    /// in progress) the next half-interval boundary after it.
    pub start_time: f64,
    /// The mirror state at `start_time`, which safing starts from.
    pub start: HirdlsState,
    /// The plan's interval, s: two equal halves, the longer axis's
    /// (0 when already at rest at the safe angles).
    pub interval: f64,
    /// Azimuth's case in the memo: 1 moving away from the safe angle, 2
    /// too fast to stop in time, 3 able to stop in time (also: at rest).
    pub az_case: c_int,
    /// Elevation's case (as `az_case`).
    pub el_case: c_int,
    /// Azimuth's mean acceleration over the first half (Eq. 2).
    pub az_accel_first: f64,
    /// Azimuth's mean acceleration over the second half (Eq. 3).
    pub az_accel_second: f64,
    /// Elevation's mean acceleration over the first half (Eq. 2).
    pub el_accel_first: f64,
    /// Elevation's mean acceleration over the second half (Eq. 3).
    pub el_accel_second: f64,
    /// 1 if the interval was lengthened to meet `rate_max`, else 0.
    pub extended: c_int,
    /// 1 if the peak |rate| is within `rate_max` on both axes, else 0.
    pub speed_limit_met: c_int,
    /// How the plan was made: 0 the memo's Eqs. 4-9 (two equal halves,
    /// lengthened for the rate limit where needed); 1 retimed (the memo's
    /// two halves at the shortest longer interval that keeps both axes
    /// inside their limits); 2 brake first (each axis brakes to rest, then
    /// moves from rest to the safe angle); 3 e-stop (no plan stays inside
    /// the limits: the memo's plan runs and the e-stop brakes it).
    pub method: c_int,
    /// 1 if both axes stay within [min, max] for the whole plan (method 3:
    /// both come to rest inside them), to `HIRDLS_LIMIT_TOLERANCE`; else 0.
    pub within_limits: c_int,
    /// The axis whose limit the memo's plan would pass (0 az, 1 el), or -1.
    pub limit_axis: c_int,
    /// That limit's angle (0 when limit_axis is -1).
    pub limit: f64,
    /// How many of `az_pieces` are used (0 to 3).
    pub az_n_pieces: c_int,
    /// The azimuth motion commanded from `start_time` until it rests at the
    /// safe angle, piece after piece (method 3: the memo's plan, which the
    /// e-stop interrupts).
    pub az_pieces: [HirdlsPiece; 3],
    /// The lowest azimuth angle those pieces reach.
    pub az_travel_min: f64,
    /// The highest azimuth angle those pieces reach.
    pub az_travel_max: f64,
    /// How many of `el_pieces` are used (0 to 3).
    pub el_n_pieces: c_int,
    /// The elevation pieces (as `az_pieces`).
    pub el_pieces: [HirdlsPiece; 3],
    /// The lowest elevation angle those pieces reach.
    pub el_travel_min: f64,
    /// The highest elevation angle those pieces reach.
    pub el_travel_max: f64,
    /// 1 if the e-stop takes over (method 3), else 0; see `estop_info`.
    pub estop: c_int,
    /// The e-stop when `estop` is 1, its times counted from `start_time`;
    /// all zero otherwise.
    pub estop_info: HirdlsEStop,
}

/// One piece of a safing motion: a duration at a mean acceleration.
///
/// ```
/// use jm::ffi::hirdls::*;
/// let s = HirdlsState { az: 4000.0, ..Default::default() };
/// let mut p = HirdlsSafing::default();
/// let c = HirdlsConfig::from(jm::hirdls::Config::example());
/// assert_eq!(unsafe { hirdlsSafeFromState(&c, &s, 0.0, 0, &mut p) }, 0);
/// let [a, b, _] = p.az_pieces; // equal halves of the interval
/// assert!(a.duration == b.duration && a.duration * 2.0 == p.interval);
/// ```
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct HirdlsPiece {
    /// Length of the piece, s.
    pub duration: f64,
    /// Mean acceleration over it (the plan's profile shapes it; constant
    /// for profile 0).
    pub accel: f64,
}

/// An emergency stop: when braking began, which axis set it off, and
/// where both axes came to rest (the memo's "Emergency stop", Eq. 10).
///
/// Both axes brake at their `emergency_accel`. Times in seconds, on the
/// motion's clock for `hirdlsEmergencyMonitor` (from `start_time` inside a
/// safing plan); angles in the configuration's units.
///
/// ```
/// use jm::ffi::hirdls::*;
/// let mut t = std::ptr::null_mut();
/// let csv = c"dt,az,el,az_rate,el_rate\n1,60000,0,0,0\n"; // past az max 50,000
/// assert_eq!(unsafe { hirdlsTableFromCsv(csv.as_ptr(), std::ptr::null(), &mut t, std::ptr::null_mut(), std::ptr::null_mut()) }, 0);
/// let mut m = std::ptr::null_mut();
/// assert_eq!(unsafe { hirdlsMotionNew(t, 0, &mut m) }, 0);
/// let (mut e, mut stopped) = (HirdlsEStop::default(), 0);
/// let c = HirdlsConfig::from(jm::hirdls::Config::example());
/// assert_eq!(unsafe { hirdlsEmergencyMonitor(m, &c, 100.0, &mut e, &mut stopped) }, 0);
/// assert_eq!((stopped, e.axis), (1, 0)); // azimuth set it off
/// assert!(e.az_stop_angle <= 50_000.0);
/// unsafe { hirdlsMotionFree(m); hirdlsTableFree(t) };
/// ```
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct HirdlsEStop {
    /// When braking began, s.
    pub time: f64,
    /// The axis that set it off (0 az, 1 el).
    pub axis: c_int,
    /// When azimuth came to rest, s.
    pub az_stop_time: f64,
    /// Where azimuth came to rest.
    pub az_stop_angle: f64,
    /// When elevation came to rest, s.
    pub el_stop_time: f64,
    /// Where elevation came to rest.
    pub el_stop_angle: f64,
}

/// The drives of one axis, from which `alpha_x` and `alpha_E` are derived.
///
/// The derivation is the HIRDLS memo's.
///
/// Torques and inertia are in the configuration's units, so that torque /
/// inertia is an acceleration (for example N*m and N*m per urad/s^2,
/// giving urad/s^2). The memo's derivation, made explicit:
///
/// - `alpha_x` (safing) is "determined by the
///   maximum torque from the motor(s) (which may vary, depending on whether
///   both of the elevation drives are operational), the restorative torque
///   (for elevation), and the moment of inertia". Safing must be able to
///   accelerate either way from anywhere in the travel, so the spring is
///   taken at its strongest against the drives, at the limit farthest from
///   `neutral`: `(working*torque - spring*max(|max - neutral|, |min -
///   neutral|)) / inertia`.
/// - `alpha_E` (e-stop) "includes the
///   restorative torque", which near a limit points back toward `neutral`
///   and helps the brake; the memo sets it "to the torque at some angle
///   (say, at 3/4ths of the maximum excursion)", not at the limit. One
///   constant serves both limits, so the side that gives the smaller value
///   is taken: `(working*torque + spring*0.75*min(max - neutral, neutral -
///   min)) / inertia`.
///
/// ```
/// use jm::ffi::hirdls::HirdlsMotor;
/// let m = jm::hirdls::Motor::from(HirdlsMotor { torque: 50.0, drives: 2, working: 1 });
/// assert_eq!((m.drives, m.working), (2, 1));
/// ```
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HirdlsMotor {
    /// Peak torque of one drive (positive).
    pub torque: f64,
    /// Number of drives on the axis.
    pub drives: u32,
    /// Number of them working, 1 to `drives` (the memo: elevation may run
    /// on one of two).
    pub working: u32,
}

// The conversions between the C structs and the Rust types, field by field.

impl From<HirdlsState> for h::MirrorState {
    fn from(s: HirdlsState) -> h::MirrorState {
        let HirdlsState {
            az,
            el,
            az_rate,
            el_rate,
        } = s;
        h::MirrorState {
            az,
            el,
            az_rate,
            el_rate,
        }
    }
}

impl From<h::MirrorState> for HirdlsState {
    fn from(s: h::MirrorState) -> HirdlsState {
        let h::MirrorState {
            az,
            el,
            az_rate,
            el_rate,
        } = s;
        HirdlsState {
            az,
            el,
            az_rate,
            el_rate,
        }
    }
}

impl From<h::AxisState> for HirdlsAxisState {
    fn from(s: h::AxisState) -> HirdlsAxisState {
        let h::AxisState { angle, rate, accel } = s;
        HirdlsAxisState { angle, rate, accel }
    }
}

/// The same fields, in both directions.
macro_rules! same_fields {
    ($c:ident, $rust:path, $($f:ident),*) => {
        impl From<$c> for $rust {
            fn from(c: $c) -> $rust {
                let $c { $($f),* } = c;
                $rust { $($f),* }
            }
        }
        impl From<$rust> for $c {
            fn from(r: $rust) -> $c {
                let $rust { $($f),* } = r;
                $c { $($f),* }
            }
        }
    };
}

same_fields!(
    HirdlsAxisConfig,
    h::AxisConfig,
    min,
    max,
    rate_max,
    accel_max,
    inertia,
    torque_constant,
    resistance,
    spring,
    neutral,
    safe,
    safing_accel,
    emergency_accel
);
same_fields!(HirdlsMotor, h::Motor, torque, drives, working);

/// A report's figures for C (the Rust report may grow: only these go out).
impl From<h::AxisReport> for HirdlsAxisReport {
    fn from(r: h::AxisReport) -> HirdlsAxisReport {
        HirdlsAxisReport {
            peak_accel: r.peak_accel,
            peak_rate: r.peak_rate,
            peak_rate_time: r.peak_rate_time,
            min_angle: r.min_angle,
            min_angle_time: r.min_angle_time,
            max_angle: r.max_angle,
            max_angle_time: r.max_angle_time,
            avg_power: r.avg_power,
        }
    }
}

impl From<HirdlsConfig> for h::Config {
    fn from(c: HirdlsConfig) -> h::Config {
        h::Config {
            initial: c.initial.into(),
            az: c.az.into(),
            el: c.el.into(),
        }
    }
}

impl From<h::Config> for HirdlsConfig {
    fn from(c: h::Config) -> HirdlsConfig {
        HirdlsConfig {
            initial: c.initial.into(),
            az: c.az.into(),
            el: c.el.into(),
        }
    }
}

/// An opaque scan table: the state before entry 1 and the entries.
///
/// Made by `hirdlsTableFromCsv`, owned by the caller, freed only by
/// `hirdlsTableFree`; the other functions only read it.
///
/// ```
/// use jm::ffi::hirdls::*;
/// let mut t = std::ptr::null_mut();
/// assert_eq!(unsafe { hirdlsTableFromCsv(c"dt,az,el,az_rate,el_rate\n1,100,0,0,0\n".as_ptr(), std::ptr::null(), &mut t, std::ptr::null_mut(), std::ptr::null_mut()) }, 0);
/// assert_eq!(unsafe { hirdlsTableLength(t) }, 1);
/// unsafe { hirdlsTableFree(t) };
/// ```
pub struct HirdlsTable(h::ScanTable);

/// An opaque interpolated motion: a table's entries as two half-intervals
/// per axis under one acceleration profile.
///
/// Made by `hirdlsMotionNew`, owned by the caller, freed only by
/// `hirdlsMotionFree`; it keeps no reference to the table it was made
/// from. The other functions only read it.
///
/// ```
/// use jm::ffi::hirdls::*;
/// let mut t = std::ptr::null_mut();
/// assert_eq!(unsafe { hirdlsTableFromCsv(c"dt,az,el,az_rate,el_rate\n1,100,0,0,0\n".as_ptr(), std::ptr::null(), &mut t, std::ptr::null_mut(), std::ptr::null_mut()) }, 0);
/// let mut m = std::ptr::null_mut();
/// assert_eq!(unsafe { hirdlsMotionNew(t, 0, &mut m) }, 0);
/// assert_eq!(unsafe { hirdlsMotionDuration(m) }, 1.0);
/// unsafe { hirdlsMotionFree(m); hirdlsTableFree(t) };
/// ```
pub struct HirdlsMotion(h::Motion);

/// A HIRDLS status as its C code.
fn code(r: Result<(), HirdlsStatus>) -> c_int {
    match r {
        Ok(()) => 0,
        Err(s) => s as c_int,
    }
}

fn to_profile(p: c_int) -> Result<AccelProfile, HirdlsStatus> {
    match p {
        0 => Ok(AccelProfile::Constant),
        1 => Ok(AccelProfile::SineBell),
        2 => Ok(AccelProfile::Versine),
        _ => Err(HirdlsStatus::hirdlsBadProfile),
    }
}

/// Reads a configuration and checks it.
///
/// # Safety
/// `c` is NULL or valid.
unsafe fn config(c: *const HirdlsConfig) -> Result<h::CheckedConfig, HirdlsStatus> {
    // SAFETY: NULL (refused) or valid for reads, per the pointer contract.
    let c = unsafe { c.as_ref() }.ok_or(HirdlsStatus::hirdlsNullPointer)?;
    h::Config::from(*c)
        .check()
        .map_err(|_| HirdlsStatus::hirdlsBadConfig)
}

/// A motion and its checked configuration.
///
/// # Safety
/// `m` is NULL or a valid motion (which outlives `'a`); `cfg` NULL or valid.
unsafe fn motion_config<'a>(
    m: *const HirdlsMotion,
    cfg: *const HirdlsConfig,
) -> Result<(&'a h::Motion, h::CheckedConfig), HirdlsStatus> {
    // SAFETY: NULL (refused) or valid for reads, per the pointer contract.
    let m = unsafe { m.as_ref() }.ok_or(HirdlsStatus::hirdlsNullPointer)?;
    // SAFETY: NULL or valid, per the contract.
    Ok((&m.0, unsafe { config(cfg) }?))
}

/// Writes a safing plan through `out`; a plan the core refused (an input
/// not finite or outside the numeric domain) is `hirdlsBadNumber`.
///
/// # Safety
/// `out` is NULL or valid for writing.
unsafe fn put_plan(
    out: *mut HirdlsSafing,
    plan: Result<h::SafingPlan, h::InputError>,
) -> Result<(), HirdlsStatus> {
    let plan = plan.map_err(|_| HirdlsStatus::hirdlsBadNumber)?;
    // SAFETY: NULL or valid for writing, per the contract.
    unsafe { put(out, safing(&plan)) }
}

/// C text as UTF-8, each invalid sequence replaced by U+FFFD (as
/// `String::from_utf8_lossy` does): borrowed when it is valid, else copied
/// into memory reserved fallibly (the text is the caller's, of any size).
fn lossy(bytes: &[u8]) -> Result<std::borrow::Cow<'_, str>, HirdlsStatus> {
    if let Ok(s) = std::str::from_utf8(bytes) {
        return Ok(s.into());
    }
    let mut s = String::new();
    for chunk in bytes.utf8_chunks() {
        let bad = !chunk.invalid().is_empty();
        s.try_reserve(chunk.valid().len() + if bad { 3 } else { 0 })
            .map_err(|_| HirdlsStatus::hirdlsOutOfMemory)?;
        s.push_str(chunk.valid());
        if bad {
            s.push(char::REPLACEMENT_CHARACTER);
        }
    }
    Ok(s.into())
}

/// Frees a handle made by `Box::into_raw`; NULL is ignored.
///
/// # Safety
/// `p` is NULL or came from `Box::into_raw` and is not used afterwards.
unsafe fn free_box<T>(p: *mut T) {
    if !p.is_null() {
        // SAFETY: per the contract, p came from Box::into_raw; freed once.
        drop(unsafe { Box::from_raw(p) });
    }
}

/// Writes `v` through `out`.
///
/// # Safety
/// `out` is NULL or valid for writing.
unsafe fn put<T>(out: *mut T, v: T) -> Result<(), HirdlsStatus> {
    // SAFETY: NULL or valid for writing, per the contract.
    let slot = unsafe { out.as_mut() }.ok_or(HirdlsStatus::hirdlsNullPointer)?;
    *slot = v;
    Ok(())
}

/// Parses a scan table from CSV text; hirdlsOutOfMemory if it does not fit.
///
/// `csv` is the whole text, NUL-terminated: the header line
/// `dt,az,el,az_rate,el_rate`, then one entry a line (blank lines and
/// lines starting with `#` are skipped). An entry (the memo's "Normal
/// Operation") is the time `dt` (s, positive) allowed to reach the angles
/// `az`, `el` with the rates `az_rate`, `el_rate`; the units need only be
/// consistent (the memo: urad, urad/s). Every number must be finite and 0
/// or of a magnitude from 1e-100 to 1e100. `initial` is the mirror state
/// before entry 1 (NULL: all zero). The text is only read; bytes that are
/// not UTF-8 read as a replacement character.
///
/// On success `*out` is a new table, owned by the caller and freed only by
/// `hirdlsTableFree`; the table keeps no reference to `csv` or `initial`.
///
/// Returns `hirdlsOk`, or: `hirdlsNullPointer` for a NULL `csv` or `out`;
/// `hirdlsBadNumber` for an `initial` state that is not finite or outside
/// the range above; `hirdlsCsvError` for a missing or wrong header, a
/// missing or extra field, a field that is not a number, not finite or
/// outside the range above, or a `dt` that is not positive, and then
/// `*line` (1-based) and `*column` (1-based byte offset in the line) say
/// where, each when not NULL; `hirdlsOutOfMemory` for a table larger than
/// the memory available (never an abort). On an error `*out` is left as it
/// was and nothing is allocated; `*line` and `*column` are written only for
/// `hirdlsCsvError`.
///
/// # Safety
/// `csv` is NULL or NUL-terminated; `initial` NULL or valid; `out`, `line`,
/// `column` NULL or valid for writing. Free the table with `hirdlsTableFree`.
///
/// ```
/// use jm::ffi::hirdls::*;
/// let (mut t, mut line, mut col) = (std::ptr::null_mut(), 0, 0);
/// let bad = c"dt,az,el,az_rate,el_rate\n1,x,0,0,0\n";
/// assert_eq!(unsafe { hirdlsTableFromCsv(bad.as_ptr(), std::ptr::null(), &mut t, &mut line, &mut col) }, HirdlsStatus::hirdlsCsvError as i32);
/// assert_eq!((line, col), (2, 3));
/// ```
#[no_mangle]
pub unsafe extern "C" fn hirdlsTableFromCsv(
    csv: *const c_char,
    initial: *const HirdlsState,
    out: *mut *mut HirdlsTable,
    line: *mut c_int,
    column: *mut c_int,
) -> c_int {
    code(ffi_panic_boundary! {
        if csv.is_null() || out.is_null() {
            return Err(HirdlsStatus::hirdlsNullPointer);
        }
        // SAFETY: non-NULL and NUL-terminated, per the contract.
        let text = lossy(unsafe { CStr::from_ptr(csv) }.to_bytes())?;
        // SAFETY: NULL or valid (the pointer contract).
        let init = unsafe { initial.as_ref() }.map_or_else(h::MirrorState::default, |s| (*s).into());
        match h::ScanTable::from_csv(init, &text) {
            Ok(t) => {
                // SAFETY: out is non-NULL (checked) and valid for writing.
                unsafe { *out = Box::into_raw(Box::new(HirdlsTable(t))) };
                Ok(())
            }
            Err(e) if matches!(e.kind, h::CsvErrorKind::BadInitial(_)) => {
                Err(HirdlsStatus::hirdlsBadNumber)
            }
            Err(e) if e.kind == h::CsvErrorKind::OutOfMemory => {
                Err(HirdlsStatus::hirdlsOutOfMemory)
            }
            Err(e) => {
                // SAFETY: NULL (skipped) or valid for writing.
                unsafe {
                    if let Some(l) = line.as_mut() {
                        *l = c_int::try_from(e.line).unwrap_or(c_int::MAX);
                    }
                    if let Some(c) = column.as_mut() {
                        *c = c_int::try_from(e.column).unwrap_or(c_int::MAX);
                    }
                }
                Err(HirdlsStatus::hirdlsCsvError)
            }
        }
    })
}

/// The number of entries of a table (0 for NULL).
///
/// The count of entry lines `hirdlsTableFromCsv` read (at most INT_MAX);
/// the table is only read.
///
/// # Safety
/// `t` is NULL or a table from `hirdlsTableFromCsv`.
///
/// ```
/// use jm::ffi::hirdls::*;
/// assert_eq!(unsafe { hirdlsTableLength(std::ptr::null()) }, 0);
/// ```
#[no_mangle]
pub unsafe extern "C" fn hirdlsTableLength(t: *const HirdlsTable) -> c_int {
    ffi_panic_boundary! {
        // SAFETY: NULL or valid, per the contract.
        unsafe { t.as_ref() }.map_or(0, |t| {
            c_int::try_from(t.0.entries().len()).unwrap_or(c_int::MAX)
        })
    }
}

/// Frees a table (NULL is ignored).
///
/// Frees a table made by `hirdlsTableFromCsv`, once. Motions made from it
/// stay valid (they hold their own copy).
///
/// # Safety
/// `t` is NULL or a table from `hirdlsTableFromCsv`, not used afterwards.
///
/// ```
/// use jm::ffi::hirdls::*;
/// unsafe { hirdlsTableFree(std::ptr::null_mut()) }; // NULL is ignored
/// ```
#[no_mangle]
pub unsafe extern "C" fn hirdlsTableFree(t: *mut HirdlsTable) {
    ffi_panic_boundary! {
        // SAFETY: NULL or from Box::into_raw, freed once, per the contract.
        unsafe { free_box(t) }
    }
}

/// Interpolates a table with a profile (0 const, 1 sine bell, 2 versine); may be hirdlsOutOfMemory.
///
/// The memo's "Normal Operation": from the table's initial state at time
/// 0, each entry takes each axis from the previous state to the entry's in
/// `dt`, over two equal halves whose mean accelerations are the memo's
/// Eqs. 2 and 3; `profile` shapes the acceleration within each half (0
/// constant, the memo's derivation; 1 sine bell, half a sine wave; 2
/// versine, sine squared). The table is only read.
///
/// On success `*out` is a new motion, owned by the caller and freed only
/// by `hirdlsMotionFree`; it does not refer to the table, which may be
/// freed first.
///
/// Returns `hirdlsOk`, or: `hirdlsNullPointer` for a NULL `t` or `out`;
/// `hirdlsBadProfile` for a `profile` other than 0, 1 and 2;
/// `hirdlsOutOfMemory` for a motion larger than the memory available
/// (never an abort). On an error `*out` is left as it was and nothing is
/// allocated.
///
/// # Safety
/// `t` is NULL or a valid table; `out` NULL or valid for writing. Free the
/// motion with `hirdlsMotionFree`.
///
/// ```
/// use jm::ffi::hirdls::*;
/// let mut t = std::ptr::null_mut();
/// assert_eq!(unsafe { hirdlsTableFromCsv(c"dt,az,el,az_rate,el_rate\n1,100,0,0,0\n".as_ptr(), std::ptr::null(), &mut t, std::ptr::null_mut(), std::ptr::null_mut()) }, 0);
/// let mut m = std::ptr::null_mut();
/// assert_eq!(unsafe { hirdlsMotionNew(t, 9, &mut m) }, HirdlsStatus::hirdlsBadProfile as i32);
/// unsafe { hirdlsTableFree(t) };
/// ```
#[no_mangle]
pub unsafe extern "C" fn hirdlsMotionNew(
    t: *const HirdlsTable,
    profile: c_int,
    out: *mut *mut HirdlsMotion,
) -> c_int {
    code(ffi_panic_boundary! {
        let t = try_ref!(t, NULL);
        let p = to_profile(profile)?;
        let motion = h::Motion::try_new(&t.0, p).map_err(|_| HirdlsStatus::hirdlsOutOfMemory)?;
        let m = Box::into_raw(Box::new(HirdlsMotion(motion)));
        // SAFETY: NULL or valid for writing; on NULL the motion is freed.
        unsafe { put(out, m) }.inspect_err(|_| {
            // SAFETY: m came from Box::into_raw just above.
            drop(unsafe { Box::from_raw(m) });
        })
    })
}

/// The total duration of a motion (NaN for NULL).
///
/// The sum of its table's `dt`, s (0 for a table of no entries); the
/// motion is only read.
///
/// # Safety
/// `m` is NULL or a valid motion.
///
/// ```
/// use jm::ffi::hirdls::*;
/// assert!(unsafe { hirdlsMotionDuration(std::ptr::null()) }.is_nan());
/// ```
#[no_mangle]
pub unsafe extern "C" fn hirdlsMotionDuration(m: *const HirdlsMotion) -> f64 {
    ffi_panic_boundary! {
        // SAFETY: NULL or valid, per the contract.
        unsafe { m.as_ref() }.map_or(f64::NAN, |m| m.0.duration())
    }
}

/// One axis (0 az, 1 el) of a motion at time `t`.
///
/// Writes the axis's angle, rate and acceleration at `t` (s, from the
/// table's start) into `*out`. Before 0 the axis moves on from the initial
/// state at its rate, after the end from the last entry's state at its
/// rate (acceleration 0 in both); a table of no entries holds the initial
/// state. The motion is only read.
///
/// Returns `hirdlsOk`, or: `hirdlsNullPointer` for a NULL `m` or `out`;
/// `hirdlsBadAxis` for an `axis` other than 0 and 1; `hirdlsBadNumber` for
/// a `t` that is not finite. Nothing is written on an error.
///
/// # Safety
/// `m` is NULL or a valid motion; `out` NULL or valid for writing.
///
/// ```
/// use jm::ffi::hirdls::*;
/// let mut t = std::ptr::null_mut();
/// assert_eq!(unsafe { hirdlsTableFromCsv(c"dt,az,el,az_rate,el_rate\n1,100,0,0,0\n".as_ptr(), std::ptr::null(), &mut t, std::ptr::null_mut(), std::ptr::null_mut()) }, 0);
/// let mut m = std::ptr::null_mut();
/// assert_eq!(unsafe { hirdlsMotionNew(t, 0, &mut m) }, 0);
/// let mut s = HirdlsAxisState::default();
/// assert_eq!(unsafe { hirdlsMotionEval(m, 0, 1.0, &mut s) }, 0);
/// assert!((s.angle - 100.0).abs() < 1e-9);
/// unsafe { hirdlsMotionFree(m); hirdlsTableFree(t) };
/// ```
#[no_mangle]
pub unsafe extern "C" fn hirdlsMotionEval(
    m: *const HirdlsMotion,
    axis: c_int,
    t: f64,
    out: *mut HirdlsAxisState,
) -> c_int {
    code(ffi_panic_boundary! {
        let m = try_ref!(m, NULL);
        let axis = match axis {
            0 => MirrorAxis::Az,
            1 => MirrorAxis::El,
            _ => return Err(HirdlsStatus::hirdlsBadAxis),
        };
        if !t.is_finite() {
            return Err(HirdlsStatus::hirdlsBadNumber);
        }
        // SAFETY: NULL or valid for writing.
        unsafe { put(out, m.0.eval(axis, t).into()) }
    })
}

/// Frees a motion (NULL is ignored).
///
/// Frees a motion made by `hirdlsMotionNew`, once.
///
/// # Safety
/// `m` is NULL or a motion from `hirdlsMotionNew`, not used afterwards.
///
/// ```
/// use jm::ffi::hirdls::*;
/// unsafe { hirdlsMotionFree(std::ptr::null_mut()) }; // NULL is ignored
/// ```
#[no_mangle]
pub unsafe extern "C" fn hirdlsMotionFree(m: *mut HirdlsMotion) {
    ffi_panic_boundary! {
        // SAFETY: NULL or from Box::into_raw, freed once, per the contract.
        unsafe { free_box(m) }
    }
}

/// The pretest report of a table under a configuration and profile; may be hirdlsOutOfMemory.
///
/// The memo's test algorithm, run on a proposed table before it is used:
/// the table interpolated as `hirdlsMotionNew` does with `profile` (0, 1
/// or 2), from the table's own initial state, and checked against the
/// limits of `cfg` (whose `initial` must be usable but is not used). On
/// success `*out` holds each axis's peak |acceleration|, peak |rate| and
/// its time, lowest and highest angle and their times (turning points
/// inside intervals included), average copper loss, the table's duration
/// and the number of limit violations. The table and configuration are
/// only read.
///
/// Returns `hirdlsOk`, or: `hirdlsNullPointer` for a NULL `t`, `cfg` or
/// `out`; `hirdlsBadConfig` for an unusable configuration (see
/// `HirdlsConfig`) or one whose figures for this table are not finite;
/// `hirdlsBadProfile` for a `profile` other than 0, 1 and 2;
/// `hirdlsOutOfMemory` when the violations do not fit in memory. Nothing
/// is written on an error.
///
/// # Safety
/// `t`, `cfg` NULL or valid; `out` NULL or valid for writing.
///
/// ```
/// use jm::ffi::hirdls::*;
/// let mut t = std::ptr::null_mut();
/// assert_eq!(unsafe { hirdlsTableFromCsv(c"dt,az,el,az_rate,el_rate\n1,100,0,0,0\n".as_ptr(), std::ptr::null(), &mut t, std::ptr::null_mut(), std::ptr::null_mut()) }, 0);
/// let c = HirdlsConfig::from(jm::hirdls::Config::example());
/// let mut r = HirdlsReport::default();
/// assert_eq!(unsafe { hirdlsPretest(t, &c, 0, &mut r) }, 0);
/// assert_eq!(r.az.peak_accel, 400.0); // 4*100/1²
/// unsafe { hirdlsTableFree(t) };
/// ```
#[no_mangle]
pub unsafe extern "C" fn hirdlsPretest(
    t: *const HirdlsTable,
    cfg: *const HirdlsConfig,
    profile: c_int,
    out: *mut HirdlsReport,
) -> c_int {
    code(ffi_panic_boundary! {
        let t = try_ref!(t, NULL);
        // SAFETY: NULL or valid.
        let c = unsafe { config(cfg) }?;
        let r = h::Report::new(&t.0, &c, to_profile(profile)?).map_err(|e| {
            if e.is_out_of_memory() {
                HirdlsStatus::hirdlsOutOfMemory
            } else {
                HirdlsStatus::hirdlsBadConfig
            }
        })?;
        let rep = HirdlsReport {
            duration: r.duration,
            az: r.az.into(),
            el: r.el.into(),
            n_violations: c_int::try_from(r.violations.len()).unwrap_or(c_int::MAX),
        };
        // SAFETY: NULL or valid for writing.
        unsafe { put(out, rep) }
    })
}

/// Plans safing from a state at time `t0` (the command obeyed at once).
///
/// The memo's "Safing" from `*state` at time `t0` (s): each axis to rest
/// at its `safe` angle, the two axes over one interval of two equal
/// halves (Eqs. 4-9, the longer axis's time), lengthened where needed to
/// meet `rate_max`; where that plan would pass a position limit a safer
/// one is chosen (see `HirdlsSafing.method`). `profile` (0 constant, 1
/// sine bell, 2 versine) shapes the acceleration. On success `*out` holds
/// the plan. The inputs are only read.
///
/// Returns `hirdlsOk`, or: `hirdlsNullPointer` for a NULL `cfg`, `state`
/// or `out`; `hirdlsBadConfig` for an unusable configuration (see
/// `HirdlsConfig`); `hirdlsBadProfile` for a `profile` other than 0, 1 and
/// 2; `hirdlsBadNumber` for a state value or `t0` that is not finite or
/// outside the numeric range (0, or a magnitude from 1e-100 to 1e100), or
/// a plan whose numbers would not be finite. Nothing is written on an
/// error.
///
/// # Safety
/// `cfg`, `state` NULL or valid; `out` NULL or valid for writing.
///
/// ```
/// use jm::ffi::hirdls::*;
/// let c = HirdlsConfig::from(jm::hirdls::Config::example());
/// let s = HirdlsState { az: 4000.0, ..Default::default() };
/// let mut p = HirdlsSafing::default();
/// assert_eq!(unsafe { hirdlsSafeFromState(&c, &s, 0.0, 0, &mut p) }, 0);
/// assert_eq!(p.az_case, 3);
/// ```
#[no_mangle]
pub unsafe extern "C" fn hirdlsSafeFromState(
    cfg: *const HirdlsConfig,
    state: *const HirdlsState,
    t0: f64,
    profile: c_int,
    out: *mut HirdlsSafing,
) -> c_int {
    code(ffi_panic_boundary! {
        // SAFETY: NULL or valid, per the contract.
        let c = unsafe { config(cfg) }?;
        let s = *try_ref!(state, NULL);
        let p = to_profile(profile)?;
        // SAFETY: NULL or valid for writing.
        unsafe { put_plan(out, h::SafingPlan::from_state(s.into(), t0, &c, p)) }
    })
}

/// Plans safing for a command at time `t` during a motion (alternative 2).
///
/// The memo's release behaviour: the motion finishes to the next
/// half-interval boundary after `t` (s, from the table's start), then
/// safes from there as `hirdlsSafeFromState` does, with the motion's
/// profile. After the table's end there is nothing to finish: safing
/// starts at `t`. On success `*out` holds the plan; the inputs are only
/// read.
///
/// Returns `hirdlsOk`, or: `hirdlsNullPointer` for a NULL `m`, `cfg` or
/// `out`; `hirdlsBadConfig` for an unusable configuration (see
/// `HirdlsConfig`); `hirdlsBadNumber` for a `t` that is not finite or a
/// plan whose numbers would not be finite. Nothing is written on an
/// error.
///
/// # Safety
/// `m`, `cfg` NULL or valid; `out` NULL or valid for writing.
///
/// ```
/// use jm::ffi::hirdls::*;
/// let mut t = std::ptr::null_mut();
/// assert_eq!(unsafe { hirdlsTableFromCsv(c"dt,az,el,az_rate,el_rate\n1,100,0,0,0\n".as_ptr(), std::ptr::null(), &mut t, std::ptr::null_mut(), std::ptr::null_mut()) }, 0);
/// let mut m = std::ptr::null_mut();
/// assert_eq!(unsafe { hirdlsMotionNew(t, 0, &mut m) }, 0);
/// let c = HirdlsConfig::from(jm::hirdls::Config::example());
/// let mut p = HirdlsSafing::default();
/// assert_eq!(unsafe { hirdlsSafeDuring(m, &c, 0.2, &mut p) }, 0);
/// assert_eq!(p.start_time, 0.5);
/// unsafe { hirdlsMotionFree(m); hirdlsTableFree(t) };
/// ```
#[no_mangle]
pub unsafe extern "C" fn hirdlsSafeDuring(
    m: *const HirdlsMotion,
    cfg: *const HirdlsConfig,
    t: f64,
    out: *mut HirdlsSafing,
) -> c_int {
    code(ffi_panic_boundary! {
        // SAFETY: NULL or valid, per the contract.
        let (m, c) = unsafe { motion_config(m, cfg) }?;
        // SAFETY: NULL or valid for writing.
        unsafe { put_plan(out, h::SafingPlan::during(m, t, &c)) }
    })
}

/// Plans safing for a command at time `t` during a motion, by alternative.
///
/// The memo's alternatives: 1 starts at once; 2 finishes the motion to the
/// next half-interval boundary first (as `hirdlsSafeDuring`); 3 finishes it
/// only when the commanded |acceleration| on either axis at `t` is above
/// `threshold` (angle/s^2), else starts at once. `t` is in seconds from
/// the table's start; the plan uses the motion's profile. On success
/// `*out` holds the plan; the inputs are only read.
///
/// Returns `hirdlsOk`, or: `hirdlsNullPointer` for a NULL `m`, `cfg` or
/// `out`; `hirdlsBadConfig` for an unusable configuration (see
/// `HirdlsConfig`); `hirdlsBadAlternative` for an `alternative` other than
/// 1, 2 and 3; `hirdlsBadNumber` for a `t` that is not finite, for
/// alternative 3 a `threshold` that is negative or not finite (it is read
/// for 3 only), or a plan whose numbers would not be finite. Nothing is
/// written on an error.
///
/// # Safety
/// `m`, `cfg` NULL or valid; `out` NULL or valid for writing.
///
/// ```
/// use jm::ffi::hirdls::*;
/// let mut t = std::ptr::null_mut();
/// assert_eq!(unsafe { hirdlsTableFromCsv(c"dt,az,el,az_rate,el_rate\n1,1000,0,0,0\n".as_ptr(), std::ptr::null(), &mut t, std::ptr::null_mut(), std::ptr::null_mut()) }, 0);
/// let mut m = std::ptr::null_mut();
/// assert_eq!(unsafe { hirdlsMotionNew(t, 0, &mut m) }, 0);
/// let c = HirdlsConfig::from(jm::hirdls::Config::example());
/// let mut p = HirdlsSafing::default();
/// assert_eq!(unsafe { hirdlsSafeWhen(m, &c, 0.2, 3, 5000.0, &mut p) }, 0);
/// assert_eq!(p.start_time, 0.2); // |accel| 4000 is not above 5000
/// assert_eq!(unsafe { hirdlsSafeWhen(m, &c, 0.2, 4, 0.0, &mut p) }, HirdlsStatus::hirdlsBadAlternative as i32);
/// unsafe { hirdlsMotionFree(m); hirdlsTableFree(t) };
/// ```
#[no_mangle]
pub unsafe extern "C" fn hirdlsSafeWhen(
    m: *const HirdlsMotion,
    cfg: *const HirdlsConfig,
    t: f64,
    alternative: c_int,
    threshold: f64,
    out: *mut HirdlsSafing,
) -> c_int {
    code(ffi_panic_boundary! {
        // SAFETY: NULL or valid, per the contract.
        let (m, c) = unsafe { motion_config(m, cfg) }?;
        let start = match alternative {
            1 => h::SafingStart::Immediately,
            2 => h::SafingStart::FinishHalf,
            3 => h::SafingStart::Threshold(threshold),
            _ => return Err(HirdlsStatus::hirdlsBadAlternative),
        };
        // SAFETY: NULL or valid for writing.
        unsafe { put_plan(out, h::SafingPlan::when(m, t, &c, start)) }
    })
}

/// Derives an axis's safing and emergency accelerations from its drives.
///
/// On success `*out` is `*axis` with `safing_accel` (alpha_x) and
/// `emergency_accel` (alpha_E) computed from `*motor` as the HIRDLS memo
/// does (see `HirdlsMotor`): the working drives' torque less the spring's
/// at the limit farthest from `neutral`, and plus the spring's at 3/4 of
/// the excursion to the nearer limit, over the inertia. The other fields
/// are copied unchanged. `out` may be `axis`; the inputs are only read.
///
/// Returns `hirdlsOk`, or: `hirdlsNullPointer` for a NULL `axis`, `motor`
/// or `out`; `hirdlsBadConfig` for a motor whose `torque` is not positive
/// and finite, whose `drives` is 0 or whose `working` is 0 or above
/// `drives`, for an axis whose `inertia` is not positive and finite, whose
/// `spring` or `neutral` is not finite or whose `min` is not below `max`,
/// or when the drives cannot overcome the spring (an acceleration that is
/// not positive). Nothing is written on an error.
///
/// # Safety
/// `axis`, `motor` NULL or valid; `out` NULL or valid for writing.
///
/// ```
/// use jm::ffi::hirdls::*;
/// let mut a = HirdlsAxisConfig { inertia: 0.25, ..jm::hirdls::AxisConfig::example().into() };
/// let m = HirdlsMotor { torque: 25_000.0, drives: 2, working: 1 };
/// assert_eq!(unsafe { hirdlsAxisWithMotor(&a, &m, &mut a) }, 0);
/// assert_eq!(a.safing_accel, 100_000.0);
/// ```
#[no_mangle]
pub unsafe extern "C" fn hirdlsAxisWithMotor(
    axis: *const HirdlsAxisConfig,
    motor: *const HirdlsMotor,
    out: *mut HirdlsAxisConfig,
) -> c_int {
    code(ffi_panic_boundary! {
        let a = *try_ref!(axis, NULL);
        let m = *try_ref!(motor, NULL);
        if out.is_null() {
            return Err(HirdlsStatus::hirdlsNullPointer);
        }
        let derived = h::AxisConfig::from(a)
            .with_motor(&m.into())
            .map_err(|_| HirdlsStatus::hirdlsBadConfig)?;
        // SAFETY: NULL or valid for writing (it may alias `axis`, which was
        // copied out above).
        unsafe { put(out, HirdlsAxisConfig::from(derived)) }
    })
}

fn estop(s: &h::EStop) -> HirdlsEStop {
    HirdlsEStop {
        time: s.time,
        axis: c_int::from(s.axis == MirrorAxis::El),
        az_stop_time: s.az.stop_time,
        az_stop_angle: s.az.stop_angle,
        el_stop_time: s.el.stop_time,
        el_stop_angle: s.el.stop_angle,
    }
}

fn pieces(p: &h::Pieces) -> (c_int, [HirdlsPiece; 3]) {
    let mut out = [HirdlsPiece::default(); 3];
    for (o, q) in out.iter_mut().zip(p.as_slice()) {
        *o = HirdlsPiece {
            duration: q.duration,
            accel: q.accel,
        };
    }
    (p.as_slice().len() as c_int, out)
}

fn safing(p: &h::SafingPlan) -> HirdlsSafing {
    let (az_n_pieces, az_pieces) = pieces(&p.az.pieces);
    let (el_n_pieces, el_pieces) = pieces(&p.el.pieces);
    HirdlsSafing {
        start_time: p.start_time,
        start: p.start.into(),
        interval: p.interval,
        az_case: c_int::from(p.az.case.number()),
        el_case: c_int::from(p.el.case.number()),
        az_accel_first: p.az.accel_first,
        az_accel_second: p.az.accel_second,
        el_accel_first: p.el.accel_first,
        el_accel_second: p.el.accel_second,
        extended: c_int::from(p.extended),
        speed_limit_met: c_int::from(p.speed_limit_met),
        method: match p.method {
            h::SafingMethod::Memo => 0,
            h::SafingMethod::Retimed => 1,
            h::SafingMethod::BrakeFirst => 2,
            h::SafingMethod::EStop => 3,
            // A method added to the Rust enum later has no C number yet.
            _ => -1,
        },
        within_limits: c_int::from(p.within_limits),
        limit_axis: p
            .limit_passed
            .map_or(-1, |(a, _)| c_int::from(a == MirrorAxis::El)),
        limit: p.limit_passed.map_or(0., |(_, l)| l),
        az_n_pieces,
        az_pieces,
        az_travel_min: p.az.travel.min,
        az_travel_max: p.az.travel.max,
        el_n_pieces,
        el_pieces,
        el_travel_min: p.el.travel.min,
        el_travel_max: p.el.travel.max,
        estop: c_int::from(p.estop.is_some()),
        estop_info: p.estop.as_ref().map_or(HirdlsEStop::default(), estop),
    }
}

/// Monitors a motion sampled at `rate_hz`, looking one sample ahead.
///
/// The memo's "Emergency stop": the motion is sampled at `rate_hz` (Hz)
/// from time 0 to its end (the last sample is the end); when the next
/// sample's rate on either axis would be beyond the critical rate of
/// Eq. 10 toward a limit (`sqrt(2*emergency_accel*distance to the
/// limit)`), both axes brake at their `emergency_accel` from the present
/// sample. On success `*stopped` is 1 and `*out` the first such stop, or
/// `*stopped` is 0 and `*out` all zero. The inputs are only read.
///
/// Returns `hirdlsOk`, or: `hirdlsNullPointer` for a NULL `m`, `cfg`,
/// `out` or `stopped`; `hirdlsBadConfig` for an unusable configuration
/// (see `HirdlsConfig`); `hirdlsBadNumber` for a rate that is not positive
/// and finite (from 1e-100 to 1e100), or that would take
/// `HIRDLS_MAX_SAMPLES` samples or more over the motion (refused at once).
/// Nothing is written on an error.
///
/// # Safety
/// `m`, `cfg` NULL or valid; `out`, `stopped` NULL or valid for writing.
///
/// ```
/// use jm::ffi::hirdls::*;
/// let mut t = std::ptr::null_mut();
/// assert_eq!(unsafe { hirdlsTableFromCsv(c"dt,az,el,az_rate,el_rate\n1,100,0,0,0\n".as_ptr(), std::ptr::null(), &mut t, std::ptr::null_mut(), std::ptr::null_mut()) }, 0);
/// let mut m = std::ptr::null_mut();
/// assert_eq!(unsafe { hirdlsMotionNew(t, 0, &mut m) }, 0);
/// let c = HirdlsConfig::from(jm::hirdls::Config::example());
/// let (mut e, mut stopped) = (HirdlsEStop::default(), -1);
/// assert_eq!(unsafe { hirdlsEmergencyMonitor(m, &c, 100.0, &mut e, &mut stopped) }, 0);
/// assert_eq!(stopped, 0);
/// unsafe { hirdlsMotionFree(m); hirdlsTableFree(t) };
/// ```
#[no_mangle]
pub unsafe extern "C" fn hirdlsEmergencyMonitor(
    m: *const HirdlsMotion,
    cfg: *const HirdlsConfig,
    rate_hz: f64,
    out: *mut HirdlsEStop,
    stopped: *mut c_int,
) -> c_int {
    code(ffi_panic_boundary! {
        // SAFETY: NULL or valid, per the contract.
        let (m, c) = unsafe { motion_config(m, cfg) }?;
        if !(rate_hz > 0. && rate_hz.is_finite()) {
            return Err(HirdlsStatus::hirdlsBadNumber);
        }
        if out.is_null() || stopped.is_null() {
            return Err(HirdlsStatus::hirdlsNullPointer);
        }
        let stop = h::Monitor::LookAhead
            .run(m, &c, rate_hz)
            .map_err(|_| HirdlsStatus::hirdlsBadNumber)?;
        // SAFETY: both non-NULL (checked) and valid for writing.
        unsafe {
            *stopped = c_int::from(stop.is_some());
            *out = stop.as_ref().map_or(HirdlsEStop::default(), estop);
        }
        Ok(())
    })
}

/// The message for a status code (a static string; unknown codes too).
///
/// A code that is no `HirdlsStatus` reads `unknown HIRDLS status`. The
/// string belongs to the library: do not modify or free it.
///
/// # Safety
/// None: any value is accepted; the result is never NULL.
///
/// ```
/// use jm::ffi::hirdls::*;
/// let m = unsafe { std::ffi::CStr::from_ptr(hirdlsStrError(4)) };
/// assert_eq!(m.to_str().unwrap(), "malformed scan-table CSV");
/// ```
#[no_mangle]
pub extern "C" fn hirdlsStrError(status: c_int) -> *const c_char {
    ffi_panic_boundary! {
        usize::try_from(status)
            .ok()
            .and_then(|i| HirdlsStatus::ALL.get(i))
            .map_or(c"unknown HIRDLS status".as_ptr(), |s| s.message().as_ptr())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Invalid UTF-8 reads as `from_utf8_lossy` reads it.
    #[test]
    fn lossy_is_from_utf8_lossy() {
        for bytes in [
            &b"dt,az"[..],
            b"1,\xff,2",
            b"\xf0\x9f",
            b"a\xc3\x28b\xe2\x82",
        ] {
            assert_eq!(lossy(bytes).unwrap(), String::from_utf8_lossy(bytes));
        }
    }

    #[test]
    fn every_status_has_a_message() {
        for (i, s) in HirdlsStatus::ALL.iter().enumerate() {
            assert_eq!(*s as usize, i);
            // SAFETY: hirdlsStrError returns static NUL-terminated strings.
            let m = unsafe { CStr::from_ptr(hirdlsStrError(i as c_int)) };
            assert!(!m.to_bytes().is_empty());
        }
        // SAFETY: as above.
        let m = unsafe { CStr::from_ptr(hirdlsStrError(99)) };
        assert_eq!(m.to_str().unwrap(), "unknown HIRDLS status");
    }
}
