//! The limited generator's C entry points, declared in their own header,
//! `include/jmLimited.h`: `jmLimitedTrajectory`, `jmStateTrajectory` with
//! a jerk limit and position limits per axis and a choice of how the axes
//! share their time (`enum jmSync`), and `jmPeakJerk`, the peak jerk of
//! each axis of the struct it returns.
//!
//! As everywhere in the C layer, the entry only checks its pointers,
//! converts its arguments and delegates: it runs `jmCalcTrajectory`'s
//! body (`generate`) with the limits read into each axis's `Move`
//! (`Move::j_max`, `Move::p_limits`) and the sync mode in the `Spec`, so
//! the limits' checks, their order and the plans are the core's, and each
//! code is the core error's [`Error::code`](crate::Error::code) for
//! `jmCalcTrajectory` ([`Entry::Calc`](crate::Entry::Calc)). Only the
//! conversions are this layer's: which C values mean "no limit", a NULL
//! position-limit array beside a non-NULL one, and a sync value out of
//! range.
//!
//! The peak jerks live in a record beside the structs (`peaks.rs` says
//! why there): the legacy struct cannot hold them.

use super::boundary::{ffi_panic_boundary, try_mut, try_ref};
use super::types::{jmPS, FunctArg, ModeArg, Status, MAXNAXES};
use super::{generate, peaks, Inputs};
use crate::{Code, Entry};
use std::os::raw::c_int;

/// How the axes share their time (`enum jmSync`), values 0..2.
///
/// ```
/// use jm::ffi::limited::jmSync;
/// assert_eq!((jmSync::jmSyncTime as i32, jmSync::jmSyncPhase as i32, jmSync::jmSyncNone as i32), (0, 1, 2));
/// ```
#[repr(C)]
#[allow(non_camel_case_types, dead_code)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum jmSync {
    /// Every axis ends at the slowest axis's time (the memo's, and what
    /// `jmCalcTrajectory` does).
    jmSyncTime = 0,
    /// Every axis a scaled copy of one normalised motion, on one straight
    /// line from `p0[]` to `pf[]`, where the ends allow it: rest to rest,
    /// or velocities along the move, with `tf` 0, `af[]` 0, `a0` NULL or
    /// all 0. Otherwise as `jmSyncTime`, bit for bit.
    jmSyncPhase = 1,
    /// Each axis at its own fastest time; a shorter axis holds its end
    /// state until the longest ends. With `jmSpecifyTime` the time is
    /// every axis's, as `jmSyncTime`.
    jmSyncNone = 2,
}

/// An `enum jmSync` argument as it arrives: any `int`, converted with
/// `TryFrom`; a value outside 0..2 is `jmlSyncEnumError`.
///
/// ```
/// use jm::ffi::limited::SyncArg;
/// assert_eq!(jm::Sync::try_from(SyncArg(1)), Ok(jm::Sync::Phase));
/// assert_eq!(jm::Sync::try_from(SyncArg(3)), Err(jm::Code::LSyncEnumError));
/// ```
#[repr(transparent)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SyncArg(pub c_int);

impl TryFrom<SyncArg> for crate::Sync {
    type Error = Code;

    fn try_from(s: SyncArg) -> Result<Self, Code> {
        match s.0 {
            0 => Ok(crate::Sync::Time),
            1 => Ok(crate::Sync::Phase),
            2 => Ok(crate::Sync::None),
            _ => Err(Code::LSyncEnumError),
        }
    }
}

/// `jmLimitedTrajectory`'s limit arrays (each may be NULL) and its sync
/// mode, as they arrive.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Limited {
    j_max: *const f64,
    p_min: *const f64,
    p_max: *const f64,
    sync: SyncArg,
}

impl Limited {
    /// Exactly one of `p_min` and `p_max` NULL is `jmlPosLimitsError` (a
    /// bound on one side only is given per axis, as `-HUGE_VAL` or
    /// `HUGE_VAL` on the other).
    pub(crate) fn arrays_fault(&self) -> Option<Code> {
        (self.p_min.is_null() != self.p_max.is_null()).then_some(Code::LPosLimitsError)
    }

    /// The sync mode, or `jmlSyncEnumError`.
    pub(crate) fn sync(&self) -> Result<crate::Sync, Code> {
        crate::Sync::try_from(self.sync)
    }

    /// Axis `i`'s jerk limit: none for a NULL `j_max` or an entry of
    /// `+HUGE_VAL`; any other entry as given (the core refuses one that is
    /// not positive and finite).
    ///
    /// # Safety
    /// `j_max` is NULL or holds more than `i` readable doubles.
    #[inline(always)]
    pub(crate) unsafe fn j_max(&self, i: usize) -> Option<f64> {
        if self.j_max.is_null() {
            return None;
        }
        // SAFETY: non-NULL, with more than i doubles (the caller's contract).
        let j = unsafe { *self.j_max.add(i) };
        (j != f64::INFINITY).then_some(j)
    }

    /// Axis `i`'s position limits: none where both arrays are NULL or the
    /// entries are `-HUGE_VAL` and `HUGE_VAL`; any other pair as given
    /// (one infinite side is a bound on the other only; the core refuses
    /// a pair that is not ordered or does not hold `p0` and `pf`).
    ///
    /// # Safety
    /// `p_min` and `p_max` are both NULL (see [`Limited::arrays_fault`]),
    /// or both hold more than `i` readable doubles.
    #[inline(always)]
    pub(crate) unsafe fn p_limits(&self, i: usize) -> Option<(f64, f64)> {
        if self.p_min.is_null() || self.p_max.is_null() {
            return None;
        }
        // SAFETY: non-NULL, with more than i doubles (the caller's contract).
        let (lo, hi) = unsafe { (*self.p_min.add(i), *self.p_max.add(i)) };
        (!(lo == f64::NEG_INFINITY && hi == f64::INFINITY)).then_some((lo, hi))
    }
}

/// Computes a trajectory within jerk and position limits, its axes
/// synchronised as `sync` says.
///
/// `jmStateTrajectory` with three more limits per axis and a sync mode:
/// the arguments, modes and results are `jmCalcTrajectory`'s
/// (`jmFastest`: the fastest trajectory, `*time_interval` its time;
/// `jmFastestTime`: the time alone, `*pTS` set to NULL; `jmSpecifyTime`:
/// the trajectory for the time given in `*time_interval`), with:
/// - `a0[]`, each axis's initial acceleration, as for
///   `jmStateTrajectory`; NULL for none: the memo's start (0, or `af[i]`
///   for `jmTylerC`), where `|v0[i]|` above `v_max[i]` is
///   `jmcV0BigError`, as for `jmCalcTrajectory`.
/// - `j_max[]`, each axis's jerk limit: the fastest whole number of steps
///   whose peak `|jerk|` is at most `j_max[i]`, each of Tyler's regions as
///   short as `a_max[i]` and `j_max[i]` allow. An entry of `HUGE_VAL`
///   (`INFINITY`) is no limit on that axis, and a NULL `j_max` none on any.
///   0, a negative number, NaN or `-HUGE_VAL` is `jmlNegJmaxError`; a
///   finite limit with `jmTylerA` (whose acceleration steps: its jerk is
///   unbounded) is `jmlJerkProfileError`.
/// - `p_min[]` and `p_max[]`, each axis's position limits: the path stays
///   within `[p_min[i], p_max[i]]` over the whole motion; where the fastest
///   plan would leave them the plan is lengthened: steps past the fastest
///   that grow to where the secant, or the inverse quadratic, of how far
///   outside the path goes says it comes inside (at most eight-fold; for a
///   single plain axis with one motion, the secant in its coast
///   velocity), then back to where the plans inside begin, so that one
///   step less leaves them. The pair `-HUGE_VAL`, `HUGE_VAL` is no limit
///   on that axis, and both arrays NULL none on any; `-HUGE_VAL` in
///   `p_min[i]` alone (or `HUGE_VAL` in `p_max[i]`) is a bound on the other
///   side only. Each bound is checked to 4 ulps of the largest of it,
///   `|p0|` and `|pf|`, and 64 ulps of its distance to the farther of `p0`
///   and `pf` (the other bound plays no part). NaN,
///   `p_min[i] > p_max[i]`, and `p0[i]` or `pf[i]` outside them are
///   `jmlPosLimitsError`, and so is exactly one of the two arrays NULL.
/// - `sync`, one of `enum jmSync`: `jmSyncTime` (every axis ends at the
///   slowest axis's time, as `jmCalcTrajectory`), `jmSyncPhase` (one
///   straight line where the ends allow it, else `jmSyncTime`) or
///   `jmSyncNone` (each axis at its own fastest time, the table as long as
///   the longest); any other value is `jmlSyncEnumError`.
///
/// With every limit absent, `a0` NULL and `jmSyncTime` the result is
/// `jmCalcTrajectory`'s, bit for bit (and with `a0` given,
/// `jmStateTrajectory`'s). The struct is `jmCalcTrajectory`'s; its peak
/// jerks are read with `jmPeakJerk`. `*pTS` is written as by
/// `jmCalcTrajectory`: it need not be NULL on entry, its old value is never
/// read or freed, and on an error nothing is written and nothing stays
/// allocated. Free the struct with `jmFreeTrajectory`.
///
/// Returns `jmNoError` or the first fault found, in `jmCalcTrajectory`'s
/// order (`nAxes`, the arrays, axis 0's numbers and then its limits, the
/// mode, the pointers, the time, `funct`, `sync`, then each further axis
/// as it is reached), with its codes and:
/// - `jmcNAxesError`: a NULL `p0`, `v0`, `pf`, `vf`, `af`, `v_max` or
///   `a_max` (as there);
/// - `jmlPosLimitsError`: exactly one of `p_min` and `p_max` NULL, or an
///   axis's limits as above;
/// - `jmlNegJmaxError`, `jmlJerkProfileError`: an axis's jerk limit as
///   above;
/// - `jmlSyncEnumError`: `sync` is not one of `enum jmSync`'s;
/// - `jmlOutsideError`: no plan stays within the position limits: the
///   start's velocity carries the axis past a limit before the quickest
///   stop can stop it, a `jmSpecifyTime` time whose plan leaves them, a
///   moving target outside them at the end (with `jmSyncNone`, a shorter
///   axis's target, which it follows after its own end, outside them
///   before the slowest axis ends), or none found (none of the growing
///   steps up to 2^53 steps, nor any of the 16384 steps past the fastest
///   time, inside);
/// - `jmcTSAlocError` also when no memory can be had for the record of
///   the struct's peak jerks.
///
/// # Safety
/// The pointer contract (`jmInclude.h`): `p0`, `v0`, `pf`, `vf`, `af`,
/// `v_max`, `a_max` hold `nAxes` doubles each, and so do `a0`, `j_max`,
/// `p_min` and `p_max` where they are not NULL; `time_interval` and `pTS`
/// are written.
///
/// ```
/// use jm::ffi::limited::*;
/// use jm::ffi::*;
/// // The 1-degree TylerB step within j_max = 0.05 deg/s^3: two regions of
/// // (2 pi / 0.05)^(1/3) s each, rounded up to whole steps.
/// let (mut p0, mut v0, mut pf, mut vf, mut af) = ([0.0], [0.0], [1.0], [0.0], [0.0]);
/// let (mut v_max, mut a_max, mut j_max) = ([0.67], [0.2], [0.05]);
/// let (mut t, mut ps) = (0.0, std::ptr::null_mut());
/// let s = unsafe {
///     jmLimitedTrajectory(ModeArg(jmCalc::jmFastest as i32), FunctArg(jmFunct::jmTylerB as i32), 0.001, 1,
///         p0.as_mut_ptr(), v0.as_mut_ptr(), std::ptr::null_mut(), pf.as_mut_ptr(), vf.as_mut_ptr(),
///         af.as_mut_ptr(), 0.0, v_max.as_mut_ptr(), a_max.as_mut_ptr(), j_max.as_mut_ptr(),
///         std::ptr::null_mut(), std::ptr::null_mut(), SyncArg(jmSync::jmSyncTime as i32), &mut t, &mut ps)
/// };
/// assert_eq!(s, Status::OK);
/// assert!((t - 10.018).abs() < 1e-9);
/// let mut j = 0.0;
/// assert_eq!(unsafe { jmPeakJerk(ps, 0, &mut j) }, Status::OK);
/// assert!(j <= 0.05 && j > 0.0499);
/// assert_eq!(unsafe { jmFreeTrajectory(&mut ps) }, Status::OK);
/// ```
///
/// cbindgen:ptrs-as-arrays=[[p0;], [v0;], [a0;], [pf;], [vf;], [af;], [v_max;], [a_max;], [j_max;], [p_min;], [p_max;]]
#[no_mangle]
#[allow(non_snake_case)]
pub unsafe extern "C" fn jmLimitedTrajectory(
    mode: ModeArg,
    funct: FunctArg,
    dt: f64,
    nAxes: c_int,
    p0: *mut f64,
    v0: *mut f64,
    a0: *mut f64,
    pf: *mut f64,
    vf: *mut f64,
    af: *mut f64,
    tf: f64,
    v_max: *mut f64,
    a_max: *mut f64,
    j_max: *mut f64,
    p_min: *mut f64,
    p_max: *mut f64,
    sync: SyncArg,
    time_interval: *mut f64,
    pTS: *mut *mut jmPS,
) -> Status {
    ffi_panic_boundary! {
        let mut inputs = Inputs::new([p0, v0, pf, vf, af, v_max, a_max], None);
        // A NULL a0 is the memo's start (jmStateTrajectory refuses it).
        if !a0.is_null() {
            inputs = inputs.with_a0(a0);
        }
        let inputs = inputs.with_limits(Limited {
            j_max: j_max.cast_const(),
            p_min: p_min.cast_const(),
            p_max: p_max.cast_const(),
            sync,
        });
        let out = (time_interval, pTS);
        // SAFETY: forwarded from this function's contract.
        Status::from(unsafe {
            generate(Entry::Calc, (mode, funct), (dt, nAxes, tf), inputs, out, &[])
        })
    }
}

/// The peak jerk of one axis of a trajectory from `jmLimitedTrajectory`.
///
/// Writes to `*pJerk` the largest `|jerk|` of axis `axis` (0 to
/// `nAxes - 1`) over the motion, in the position unit per second cubed:
/// the closed form of the plan's regions (and of its lead-in, if it has
/// one), or for a Posicast or shaped axis the command's own, found over the
/// pieces of its convolution; not a difference of the table's rows. It is
/// at most the axis's `j_max` where one was given; for `jmTylerA`, whose
/// acceleration steps, it is `HUGE_VAL` (`INFINITY`).
///
/// The peak jerks are recorded by `jmLimitedTrajectory` beside the struct
/// it returns (the legacy `struct jmPS` has no field for them, and no
/// spare byte to say whether more follows it), and dropped by
/// `jmFreeTrajectory`. For any other struct (from `jmCalcTrajectory` or
/// the other legacy generators, one the caller filled in or copied, or one
/// changed since: other columns, `n_T`, `nAxes` or `dt`) nothing is
/// recorded, and `*pJerk` is NaN, with `jmNoError`: a NaN compares false
/// with any limit. The struct is only read.
///
/// Returns `jmNoError`, or (in this order, nothing written): `jmeTSNullError`
/// for a NULL `pTS`; `jmePNullError` for a NULL `pJerk`; `jmfNAxesError`
/// for a struct whose `nAxes` is outside 1 to `MAXNAXES`, or an `axis`
/// outside 0 to `nAxes - 1`.
///
/// # Safety
/// The pointer contract (`jmInclude.h`): `pTS` is read, `pJerk` written.
///
/// ```
/// use jm::ffi::limited::*;
/// use jm::ffi::*;
/// let (mut p0, mut v0, mut pf, mut vf, mut af) = ([0.0], [0.0], [1.0], [0.0], [0.0]);
/// let (mut v_max, mut a_max, mut t) = ([0.67], [0.2], 0.0);
/// let mut ps = std::ptr::null_mut();
/// // A legacy struct records no peak jerk.
/// unsafe {
///     jmCalcTrajectory(ModeArg(jmCalc::jmFastest as i32), FunctArg(jmFunct::jmTylerB as i32), 0.1, 1,
///         p0.as_mut_ptr(), v0.as_mut_ptr(), pf.as_mut_ptr(), vf.as_mut_ptr(), af.as_mut_ptr(), 0.0,
///         v_max.as_mut_ptr(), a_max.as_mut_ptr(), &mut t, &mut ps)
/// };
/// let mut j = 0.0;
/// assert_eq!(unsafe { jmPeakJerk(ps, 0, &mut j) }, Status::OK);
/// assert!(j.is_nan());
/// assert_eq!(unsafe { jmPeakJerk(ps, 1, &mut j) }, Status(jmErrorCodes::jmfNAxesError as i32));
/// unsafe { jmFreeTrajectory(&mut ps) };
/// ```
#[no_mangle]
#[allow(non_snake_case)]
pub unsafe extern "C" fn jmPeakJerk(pTS: *mut jmPS, axis: c_int, pJerk: *mut f64) -> Status {
    ffi_panic_boundary! {
        let s = try_ref!(pTS, Code::ETSNullError);
        let out = try_mut!(pJerk, Code::EPNullError);
        let Some(n) = usize::try_from(s.nAxes).ok().filter(|n| (1..=MAXNAXES).contains(n)) else {
            return Code::FNAxesError.into();
        };
        let Some(i) = usize::try_from(axis).ok().filter(|&i| i < n) else {
            return Code::FNAxesError.into();
        };
        *out = peaks::peak_jerk(pTS, s, i).unwrap_or(f64::NAN);
        Status::OK
    }
}
