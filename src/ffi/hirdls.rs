//! The HIRDLS C API (`include/hirdls.h`): opaque handles for tables and
//! motions, plain structs for states, configuration and results, integer
//! status codes with messages, and free functions. Like the jm layer, each
//! function only checks, converts and delegates to `crate::hirdls`, inside the
//! one panic boundary (`super::boundary`).

use super::boundary::boundary;
use crate::hirdls::{self as h, AccelProfile, MirrorAxis};
use std::ffi::CStr;
use std::os::raw::{c_char, c_int};

/// Status codes of the HIRDLS C API.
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
    /// An internal error (a caught panic).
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

// The plain core structs (`MirrorState`, `AxisConfig`, `Config`, `AxisState`,
// `AxisReport`) are #[repr(C)] and used here as they are; the header names
// them `HirdlsState`, `HirdlsAxisConfig`, ... (cbindgen-hirdls.toml).

/// The pretest report: per-axis figures and the number of violations.
///
/// ```
/// use jm::ffi::hirdls::*;
/// let mut t = std::ptr::null_mut();
/// let csv = c"dt,az,el,az_rate,el_rate\n1,1000,0,0,0\n1,1000,99000,0,0\n";
/// assert_eq!(unsafe { hirdlsTableFromCsv(csv.as_ptr(), std::ptr::null(), &mut t, std::ptr::null_mut(), std::ptr::null_mut()) }, 0);
/// let mut r = HirdlsReport::default();
/// assert_eq!(unsafe { hirdlsPretest(t, &jm::hirdls::Config::example(), 0, &mut r) }, 0);
/// assert!(r.n_violations > 0 && r.duration == 2.0); // el 99,000 is past its limit
/// unsafe { hirdlsTableFree(t) };
/// ```
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct HirdlsReport {
    /// Total duration.
    pub duration: f64,
    /// Azimuth.
    pub az: h::AxisReport,
    /// Elevation.
    pub el: h::AxisReport,
    /// How many limit violations the table has.
    pub n_violations: c_int,
}

/// A safing plan.
///
/// ```
/// use jm::ffi::hirdls::*;
/// let s = jm::hirdls::MirrorState { az: 4000.0, ..Default::default() };
/// let mut p = HirdlsSafing::default();
/// assert_eq!(unsafe { hirdlsSafeFromState(&jm::hirdls::Config::example(), &s, 0.0, 0, &mut p) }, 0);
/// // From rest: accelerate toward the safe angle 0, then brake, in two pieces.
/// assert_eq!((p.az_n_pieces, p.estop), (2, 0));
/// assert!(p.az_pieces[0].accel < 0.0 && p.az_pieces[1].accel > 0.0);
/// ```
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct HirdlsSafing {
    /// When safing starts.
    pub start_time: f64,
    /// The state it starts from.
    pub start: h::MirrorState,
    /// The interval.
    pub interval: f64,
    /// Azimuth case (1, 2 or 3).
    pub az_case: c_int,
    /// Elevation case.
    pub el_case: c_int,
    /// Azimuth first- and second-half accelerations.
    pub az_accel_first: f64,
    /// Azimuth second-half acceleration.
    pub az_accel_second: f64,
    /// Elevation first-half acceleration.
    pub el_accel_first: f64,
    /// Elevation second-half acceleration.
    pub el_accel_second: f64,
    /// 1 if the interval was lengthened for the rate limit.
    pub extended: c_int,
    /// 1 if the rate limit is met.
    pub speed_limit_met: c_int,
    /// Method: 0 memo (Eqs. 4-9), 1 retimed, 2 brake first, 3 e-stop.
    ///
    /// As `jm::hirdls::SafingMethod`.
    pub method: c_int,
    /// 1 if both axes stay within [min, max] (method 3: stop inside them).
    pub within_limits: c_int,
    /// The axis whose limit the memo's plan would pass (0 az, 1 el), or -1.
    pub limit_axis: c_int,
    /// That limit (0 when limit_axis is -1).
    pub limit: f64,
    /// Number of azimuth pieces (0 to 3).
    pub az_n_pieces: c_int,
    /// The azimuth pieces, from start_time until it rests.
    pub az_pieces: [HirdlsPiece; 3],
    /// The lowest and highest azimuth angle over the plan.
    pub az_travel_min: f64,
    /// Highest azimuth angle.
    pub az_travel_max: f64,
    /// Number of elevation pieces (0 to 3).
    pub el_n_pieces: c_int,
    /// The elevation pieces.
    pub el_pieces: [HirdlsPiece; 3],
    /// Lowest elevation angle.
    pub el_travel_min: f64,
    /// Highest elevation angle.
    pub el_travel_max: f64,
    /// 1 if the e-stop takes over (method 3); see estop_info.
    ///
    /// Its time counts from `start_time`.
    pub estop: c_int,
    /// The e-stop, when estop is 1 (else zeroed).
    pub estop_info: HirdlsEStop,
}

/// One piece of a safing motion: a duration at a mean acceleration.
///
/// ```
/// use jm::ffi::hirdls::*;
/// let s = jm::hirdls::MirrorState { az: 4000.0, ..Default::default() };
/// let mut p = HirdlsSafing::default();
/// assert_eq!(unsafe { hirdlsSafeFromState(&jm::hirdls::Config::example(), &s, 0.0, 0, &mut p) }, 0);
/// let [a, b, _] = p.az_pieces; // equal halves of the interval
/// assert!(a.duration == b.duration && a.duration * 2.0 == p.interval);
/// ```
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct HirdlsPiece {
    /// Length of the piece.
    pub duration: f64,
    /// Mean acceleration over it.
    pub accel: f64,
}

/// An emergency stop.
///
/// ```
/// use jm::ffi::hirdls::*;
/// let mut t = std::ptr::null_mut();
/// let csv = c"dt,az,el,az_rate,el_rate\n1,60000,0,0,0\n"; // past az max 50,000
/// assert_eq!(unsafe { hirdlsTableFromCsv(csv.as_ptr(), std::ptr::null(), &mut t, std::ptr::null_mut(), std::ptr::null_mut()) }, 0);
/// let mut m = std::ptr::null_mut();
/// assert_eq!(unsafe { hirdlsMotionNew(t, 0, &mut m) }, 0);
/// let (mut e, mut stopped) = (HirdlsEStop::default(), 0);
/// assert_eq!(unsafe { hirdlsEmergencyMonitor(m, &jm::hirdls::Config::example(), 100.0, &mut e, &mut stopped) }, 0);
/// assert_eq!((stopped, e.axis), (1, 0)); // azimuth set it off
/// assert!(e.az_stop_angle <= 50_000.0);
/// unsafe { hirdlsMotionFree(m); hirdlsTableFree(t) };
/// ```
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct HirdlsEStop {
    /// When braking began.
    pub time: f64,
    /// The axis that set it off (0 az, 1 el).
    pub axis: c_int,
    /// When and where azimuth came to rest.
    pub az_stop_time: f64,
    /// Azimuth stop angle.
    pub az_stop_angle: f64,
    /// When elevation came to rest.
    pub el_stop_time: f64,
    /// Elevation stop angle.
    pub el_stop_angle: f64,
}

/// An opaque scan table.
///
/// ```
/// use jm::ffi::hirdls::*;
/// let mut t = std::ptr::null_mut();
/// assert_eq!(unsafe { hirdlsTableFromCsv(c"dt,az,el,az_rate,el_rate\n1,100,0,0,0\n".as_ptr(), std::ptr::null(), &mut t, std::ptr::null_mut(), std::ptr::null_mut()) }, 0);
/// assert_eq!(unsafe { hirdlsTableLength(t) }, 1);
/// unsafe { hirdlsTableFree(t) };
/// ```
pub struct HirdlsTable(h::ScanTable);

/// An opaque interpolated motion.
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
unsafe fn config(c: *const h::Config) -> Result<h::CheckedConfig, HirdlsStatus> {
    // SAFETY: NULL or valid, per the contract.
    let c = unsafe { c.as_ref() }.ok_or(HirdlsStatus::hirdlsNullPointer)?;
    c.check().map_err(|_| HirdlsStatus::hirdlsBadConfig)
}

/// A motion and its checked configuration.
///
/// # Safety
/// `m` is NULL or a valid motion (which outlives `'a`); `cfg` NULL or valid.
unsafe fn motion_config<'a>(
    m: *const HirdlsMotion,
    cfg: *const h::Config,
) -> Result<(&'a h::Motion, h::CheckedConfig), HirdlsStatus> {
    // SAFETY: NULL or valid, per the contract.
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
/// The header is `dt,az,el,az_rate,el_rate`. On a malformed line returns
/// `hirdlsCsvError` and, when `line`/`column` are not NULL, where it is.
/// A table larger than the memory available is `hirdlsOutOfMemory` (its
/// entries are held fallibly), never an abort; `*out` is then untouched.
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
    initial: *const h::MirrorState,
    out: *mut *mut HirdlsTable,
    line: *mut c_int,
    column: *mut c_int,
) -> c_int {
    code(boundary(|| {
        if csv.is_null() || out.is_null() {
            return Err(HirdlsStatus::hirdlsNullPointer);
        }
        // SAFETY: non-NULL and NUL-terminated, per the contract.
        let text = lossy(unsafe { CStr::from_ptr(csv) }.to_bytes())?;
        // SAFETY: NULL or valid.
        let init = unsafe { initial.as_ref() }.copied().unwrap_or_default();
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
    }))
}

/// The number of entries of a table (0 for NULL).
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
    boundary(|| {
        // SAFETY: NULL or valid, per the contract.
        unsafe { t.as_ref() }.map_or(0, |t| {
            c_int::try_from(t.0.entries().len()).unwrap_or(c_int::MAX)
        })
    })
}

/// Frees a table (NULL is ignored).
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
    // SAFETY: NULL or from Box::into_raw, freed once, per the contract.
    boundary(|| unsafe { free_box(t) })
}

/// Interpolates a table with a profile (0 const, 1 sine bell, 2 versine); may be hirdlsOutOfMemory.
///
/// A motion larger than the memory available is `hirdlsOutOfMemory`
/// (its segments are allocated fallibly), never an abort; `*out` is then
/// untouched.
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
    code(boundary(|| {
        // SAFETY: NULL or valid, per the contract.
        let t = unsafe { t.as_ref() }.ok_or(HirdlsStatus::hirdlsNullPointer)?;
        let p = to_profile(profile)?;
        let motion = h::Motion::try_new(&t.0, p).map_err(|_| HirdlsStatus::hirdlsOutOfMemory)?;
        let m = Box::into_raw(Box::new(HirdlsMotion(motion)));
        // SAFETY: NULL or valid for writing; on NULL the motion is freed.
        unsafe { put(out, m) }.inspect_err(|_| {
            // SAFETY: m came from Box::into_raw just above.
            drop(unsafe { Box::from_raw(m) });
        })
    }))
}

/// The total duration of a motion (NaN for NULL).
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
    boundary(|| {
        // SAFETY: NULL or valid, per the contract.
        unsafe { m.as_ref() }.map_or(f64::NAN, |m| m.0.duration())
    })
}

/// One axis (0 az, 1 el) of a motion at time `t`.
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
/// let mut s = jm::hirdls::AxisState::default();
/// assert_eq!(unsafe { hirdlsMotionEval(m, 0, 1.0, &mut s) }, 0);
/// assert!((s.angle - 100.0).abs() < 1e-9);
/// unsafe { hirdlsMotionFree(m); hirdlsTableFree(t) };
/// ```
#[no_mangle]
pub unsafe extern "C" fn hirdlsMotionEval(
    m: *const HirdlsMotion,
    axis: c_int,
    t: f64,
    out: *mut h::AxisState,
) -> c_int {
    code(boundary(|| {
        // SAFETY: NULL or valid, per the contract.
        let m = unsafe { m.as_ref() }.ok_or(HirdlsStatus::hirdlsNullPointer)?;
        let axis = match axis {
            0 => MirrorAxis::Az,
            1 => MirrorAxis::El,
            _ => return Err(HirdlsStatus::hirdlsBadAxis),
        };
        if !t.is_finite() {
            return Err(HirdlsStatus::hirdlsBadNumber);
        }
        // SAFETY: NULL or valid for writing.
        unsafe { put(out, m.0.eval(axis, t)) }
    }))
}

/// Frees a motion (NULL is ignored).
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
    // SAFETY: NULL or from Box::into_raw, freed once, per the contract.
    boundary(|| unsafe { free_box(m) })
}

/// The pretest report of a table under a configuration and profile; may be hirdlsOutOfMemory.
///
/// Its violations are held fallibly: more than memory holds is
/// `hirdlsOutOfMemory`.
///
/// # Safety
/// `t`, `cfg` NULL or valid; `out` NULL or valid for writing.
///
/// ```
/// use jm::ffi::hirdls::*;
/// let mut t = std::ptr::null_mut();
/// assert_eq!(unsafe { hirdlsTableFromCsv(c"dt,az,el,az_rate,el_rate\n1,100,0,0,0\n".as_ptr(), std::ptr::null(), &mut t, std::ptr::null_mut(), std::ptr::null_mut()) }, 0);
/// let c = jm::hirdls::Config::example();
/// let mut r = HirdlsReport::default();
/// assert_eq!(unsafe { hirdlsPretest(t, &c, 0, &mut r) }, 0);
/// assert_eq!(r.az.peak_accel, 400.0); // 4*100/1²
/// unsafe { hirdlsTableFree(t) };
/// ```
#[no_mangle]
pub unsafe extern "C" fn hirdlsPretest(
    t: *const HirdlsTable,
    cfg: *const h::Config,
    profile: c_int,
    out: *mut HirdlsReport,
) -> c_int {
    code(boundary(|| {
        // SAFETY: NULL or valid, per the contract.
        let t = unsafe { t.as_ref() }.ok_or(HirdlsStatus::hirdlsNullPointer)?;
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
            az: r.az,
            el: r.el,
            n_violations: c_int::try_from(r.violations.len()).unwrap_or(c_int::MAX),
        };
        // SAFETY: NULL or valid for writing.
        unsafe { put(out, rep) }
    }))
}

/// Plans safing from a state at time `t0` (the command obeyed at once).
///
/// # Safety
/// `cfg`, `state` NULL or valid; `out` NULL or valid for writing.
///
/// ```
/// use jm::ffi::hirdls::*;
/// let c = jm::hirdls::Config::example();
/// let s = jm::hirdls::MirrorState { az: 4000.0, ..Default::default() };
/// let mut p = HirdlsSafing::default();
/// assert_eq!(unsafe { hirdlsSafeFromState(&c, &s, 0.0, 0, &mut p) }, 0);
/// assert_eq!(p.az_case, 3);
/// ```
#[no_mangle]
pub unsafe extern "C" fn hirdlsSafeFromState(
    cfg: *const h::Config,
    state: *const h::MirrorState,
    t0: f64,
    profile: c_int,
    out: *mut HirdlsSafing,
) -> c_int {
    code(boundary(|| {
        // SAFETY: NULL or valid, per the contract.
        let c = unsafe { config(cfg) }?;
        // SAFETY: NULL or valid.
        let s = *unsafe { state.as_ref() }.ok_or(HirdlsStatus::hirdlsNullPointer)?;
        let p = to_profile(profile)?;
        // SAFETY: NULL or valid for writing.
        unsafe { put_plan(out, h::SafingPlan::from_state(s, t0, &c, p)) }
    }))
}

/// Plans safing for a command at time `t` during a motion (alternative 2).
///
/// The memo's release behaviour: the motion finishes to the next
/// half-interval boundary, then safes from there.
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
/// let c = jm::hirdls::Config::example();
/// let mut p = HirdlsSafing::default();
/// assert_eq!(unsafe { hirdlsSafeDuring(m, &c, 0.2, &mut p) }, 0);
/// assert_eq!(p.start_time, 0.5);
/// unsafe { hirdlsMotionFree(m); hirdlsTableFree(t) };
/// ```
#[no_mangle]
pub unsafe extern "C" fn hirdlsSafeDuring(
    m: *const HirdlsMotion,
    cfg: *const h::Config,
    t: f64,
    out: *mut HirdlsSafing,
) -> c_int {
    code(boundary(|| {
        // SAFETY: NULL or valid, per the contract.
        let (m, c) = unsafe { motion_config(m, cfg) }?;
        // SAFETY: NULL or valid for writing.
        unsafe { put_plan(out, h::SafingPlan::during(m, t, &c)) }
    }))
}

/// Plans safing for a command at time `t` during a motion, by alternative.
///
/// The memo's alternatives: 1 starts at once; 2 finishes the motion to the
/// next half-interval boundary first (as `hirdlsSafeDuring`); 3 finishes it
/// only when the commanded |acceleration| on either axis at `t` is above
/// `threshold`, else starts at once. `threshold` is read for 3 only, and
/// must then be finite and not negative (else `hirdlsBadNumber`); another
/// alternative is `hirdlsBadAlternative`.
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
/// let c = jm::hirdls::Config::example();
/// let mut p = HirdlsSafing::default();
/// assert_eq!(unsafe { hirdlsSafeWhen(m, &c, 0.2, 3, 5000.0, &mut p) }, 0);
/// assert_eq!(p.start_time, 0.2); // |accel| 4000 is not above 5000
/// assert_eq!(unsafe { hirdlsSafeWhen(m, &c, 0.2, 4, 0.0, &mut p) }, HirdlsStatus::hirdlsBadAlternative as i32);
/// unsafe { hirdlsMotionFree(m); hirdlsTableFree(t) };
/// ```
#[no_mangle]
pub unsafe extern "C" fn hirdlsSafeWhen(
    m: *const HirdlsMotion,
    cfg: *const h::Config,
    t: f64,
    alternative: c_int,
    threshold: f64,
    out: *mut HirdlsSafing,
) -> c_int {
    code(boundary(|| {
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
    }))
}

/// Derives an axis's safing and emergency accelerations from its drives.
///
/// `*out` is `*axis` with `safing_accel` (alpha_x) and `emergency_accel`
/// (alpha_E) computed from `motor` as the HIRDLS memo does (Rust
/// `jm::hirdls::Motor`): the working drives' torque less the spring's at
/// the limit farthest from neutral, and plus the spring's at 3/4 of the
/// excursion to the nearer limit, over the inertia. `hirdlsBadConfig` when
/// the motor or axis data are unusable or the drives cannot overcome the
/// spring; `out` may be `axis`.
///
/// # Safety
/// `axis`, `motor` NULL or valid; `out` NULL or valid for writing.
///
/// ```
/// use jm::ffi::hirdls::*;
/// use jm::hirdls::{AxisConfig, Motor};
/// let mut a = AxisConfig { inertia: 0.25, ..AxisConfig::example() };
/// let m = Motor { torque: 25_000.0, drives: 2, working: 1 };
/// assert_eq!(unsafe { hirdlsAxisWithMotor(&a, &m, &mut a) }, 0);
/// assert_eq!(a.safing_accel, 100_000.0);
/// ```
#[no_mangle]
pub unsafe extern "C" fn hirdlsAxisWithMotor(
    axis: *const h::AxisConfig,
    motor: *const h::Motor,
    out: *mut h::AxisConfig,
) -> c_int {
    code(boundary(|| {
        // SAFETY: NULL or valid, per the contract.
        let a = *unsafe { axis.as_ref() }.ok_or(HirdlsStatus::hirdlsNullPointer)?;
        // SAFETY: NULL or valid.
        let m = *unsafe { motor.as_ref() }.ok_or(HirdlsStatus::hirdlsNullPointer)?;
        if out.is_null() {
            return Err(HirdlsStatus::hirdlsNullPointer);
        }
        let derived = a
            .with_motor(&m)
            .map_err(|_| HirdlsStatus::hirdlsBadConfig)?;
        // SAFETY: NULL or valid for writing (it may alias `axis`, which was
        // copied out above).
        unsafe { put(out, derived) }
    }))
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
        start: p.start,
        interval: p.interval,
        az_case: c_int::from(p.az.case),
        el_case: c_int::from(p.el.case),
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
/// Sets `*stopped` to 1 and fills `out` when an emergency stop is needed, else 0.
/// A rate that is not positive and in the numeric domain, or that would take
/// more than `HIRDLS_MAX_SAMPLES` samples over the motion, is
/// `hirdlsBadNumber` (refused at once). The last sample is the motion's end.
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
/// let c = jm::hirdls::Config::example();
/// let (mut e, mut stopped) = (HirdlsEStop::default(), -1);
/// assert_eq!(unsafe { hirdlsEmergencyMonitor(m, &c, 100.0, &mut e, &mut stopped) }, 0);
/// assert_eq!(stopped, 0);
/// unsafe { hirdlsMotionFree(m); hirdlsTableFree(t) };
/// ```
#[no_mangle]
pub unsafe extern "C" fn hirdlsEmergencyMonitor(
    m: *const HirdlsMotion,
    cfg: *const h::Config,
    rate_hz: f64,
    out: *mut HirdlsEStop,
    stopped: *mut c_int,
) -> c_int {
    code(boundary(|| {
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
    }))
}

/// The message for a status code (a static string; unknown codes too).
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
    boundary(|| {
        usize::try_from(status)
            .ok()
            .and_then(|i| HirdlsStatus::ALL.get(i))
            .map_or(c"unknown HIRDLS status".as_ptr(), |s| s.message().as_ptr())
    })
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
