//! The C types of `jmInclude.h`: the three enums, `struct jmPS`, and the
//! integer wrappers through which enum arguments arrive.

use crate::header::{AxisHeader, Header};
use crate::pipeline::Built;
use crate::table::{Ends, Grid, TableRef};
use crate::Code;
use std::os::raw::c_int;
use std::ptr;

/// Size of the per-axis arrays in `struct jmPS`: the most axes a
/// trajectory has (the legacy `MAXNAXES`, under jm's own prefix).
///
/// The header sizes `struct jmPS` with this name, never with `MAXNAXES`,
/// so the struct's layout does not depend on what a caller defines.
///
/// ```
/// assert_eq!(jm::ffi::JM_MAXNAXES, jm::MAX_AXES);
/// // An all-zero struct is an empty one (NULL columns).
/// let ps: jm::ffi::jmPS = unsafe { std::mem::zeroed() };
/// assert_eq!((ps.slowest.len(), ps.pP.len(), ps.a3.len()), (6, 6, 6));
/// ```
pub const JM_MAXNAXES: usize = 6;

/// The legacy name of `JM_MAXNAXES`, 6 (the memo's Appendix B).
///
/// The header defines it only where the caller has not defined `MAXNAXES`
/// before including it (`#ifndef MAXNAXES`). A caller's own `MAXNAXES`
/// is then left as it is, whatever its value, and no diagnostic is given:
/// the headers do not use it (`struct jmPS` is sized with `JM_MAXNAXES`,
/// so its layout is the same), and it means only what the caller made it
/// mean. Code that sizes or indexes the struct's per-axis arrays should
/// use `JM_MAXNAXES` where `MAXNAXES` may be the caller's. Defined after
/// the include, a `MAXNAXES` replaces the header's, as any redefinition
/// does (the compiler warns unless it is the same `6`).
///
/// ```
/// assert_eq!(jm::ffi::MAXNAXES, jm::ffi::JM_MAXNAXES);
/// ```
pub const MAXNAXES: usize = 6;

/// Buffer size `jmStrError` may fill, NUL included.
///
/// ```
/// assert_eq!(jm::ffi::JM_MAX_ERROR_MSG_LENGTH, 80);
/// ```
pub const JM_MAX_ERROR_MSG_LENGTH: usize = 80;

/// The library's major version (also the SONAME's: `libjm.so.0`).
///
/// ```
/// assert_eq!(jm::ffi::JM_VERSION_MAJOR.to_string(), env!("CARGO_PKG_VERSION_MAJOR"));
/// ```
pub const JM_VERSION_MAJOR: i32 = 0;

/// The library's minor version.
///
/// ```
/// assert_eq!(jm::ffi::JM_VERSION_MINOR.to_string(), env!("CARGO_PKG_VERSION_MINOR"));
/// ```
pub const JM_VERSION_MINOR: i32 = 1;

/// The library's patch version.
///
/// ```
/// assert_eq!(jm::ffi::JM_VERSION_PATCH.to_string(), env!("CARGO_PKG_VERSION_PATCH"));
/// ```
pub const JM_VERSION_PATCH: i32 = 0;

/// Pi, the double nearest it (the legacy `PI`, under jm's own prefix).
///
/// ```
/// assert_eq!(jm::ffi::JM_PI, std::f64::consts::PI);
/// ```
#[allow(clippy::approx_constant, clippy::excessive_precision)]
pub const JM_PI: f64 = 3.1415926535897932;

/// PI as the legacy header defines it: `JM_PI`'s value, spelled the same.
///
/// The header defines it only where the caller has not defined `PI`
/// before including it (`#ifndef PI`). A caller's own `PI` is then left as
/// it is, whatever its value, and no diagnostic is given: the headers do
/// not use it, and `JM_PI` is still the library's value. Defined after the
/// include, a `PI` replaces the header's, as any redefinition does (the
/// compiler warns unless it is the same `3.1415926535897932`).
///
/// ```
/// assert_eq!(jm::ffi::PI.to_bits(), jm::ffi::JM_PI.to_bits());
/// ```
#[allow(clippy::approx_constant, clippy::excessive_precision)]
pub const PI: f64 = 3.1415926535897932;

/// Profile functions (`enum jmFunct`), values 0..4.
///
/// ```
/// assert_eq!(jm::ffi::jmFunct::jmSvH4 as i32, jm::Profile::SvH4 as i32);
/// ```
#[repr(C)]
#[allow(non_camel_case_types, dead_code)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum jmFunct {
    /// Constant acceleration in each region.
    jmTylerA,
    /// Raised-cosine acceleration ("CPP-B").
    jmTylerB,
    /// TylerB in the target's accelerated frame (allows `af != 0` with
    /// `tf = 0`).
    jmTylerC,
    /// von Hoerner sin^3.
    jmSvH3,
    /// von Hoerner sin^4.
    jmSvH4,
}

/// Modes (`enum jmCalc`): the first three are public, the rest private.
///
/// The generators take the first three; `jmAlocTrajectory` the last two;
/// `jmTrial` and `jmNoAloc` are refused everywhere.
///
/// ```
/// assert_eq!(jm::ffi::jmCalc::jmInitOnly as i32, 6);
/// ```
#[repr(C)]
#[allow(non_camel_case_types, dead_code)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum jmCalc {
    /// Fastest time and its trajectory.
    jmFastest,
    /// Fastest time only (`*pTS` is set to NULL).
    jmFastestTime,
    /// The trajectory for `*timeInterval`.
    jmSpecifyTime,
    /// Private: one trial of the search (refused from outside).
    jmTrial,
    /// Private: one axis of several (refused from outside).
    jmNoAloc,
    /// `jmAlocTrajectory`: allocate and initialise.
    jmAlocAndInit,
    /// `jmAlocTrajectory`: initialise an existing struct.
    jmInitOnly,
}

/// Status codes (`enum jmErrorCodes`), in the legacy order (memo Appendix B).
///
/// Every function returns `jmNoError` (0) on success or one of these;
/// `jmStrError` and `jmPerror` give each one's message (memo Appendix A).
/// The letter after `jm` names the function that reports it: `c`
/// `jmCalcTrajectory`, `p` `jmPosicastTrajectory` (and
/// `jmShapedTrajectory`), `e` `jmEvalTrajectory` and `jmPrintTrajectory`,
/// `f` `jmFreeTrajectory`, `h` `jmHeadTrajectory`, `a`
/// `jmAlocTrajectory`. `jmStateTrajectory` has `jmCalcTrajectory`'s
/// codes. The three after the legacy ones, `jmo...`, are the online
/// planner's (`jmOnline.h`), and the five after them, `jml...`, those of
/// the limited generator (`jmLimitedTrajectory`): new values, never
/// renumbering an old one.
/// Should an internal error occur (none is expected), a function returns
/// `jmFailed`. The numbers and messages are defined once, in the
/// library's codes (`jm::Code`), and a test holds this list to them.
///
/// ```
/// assert_eq!(jm::ffi::jmErrorCodes::jmaUnrecModeError as i32, jm::Code::AUnrecModeError.number());
/// ```
#[repr(C)]
#[allow(
    non_camel_case_types,
    dead_code,
    missing_docs,
    clippy::enum_variant_names
)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum jmErrorCodes {
    jmNoError = 0,
    jmFailed,
    jmaPSAlocError,
    jmcAAlocError,
    jmcAfBigError,
    jmcBadTError,
    jmcFunctEnumError,
    jmcImpossError,
    jmcNAxesError,
    jmcNegAmaxError,
    jmcNegDtError,
    jmcNegVmaxError,
    jmcPAlocError,
    jmcTSAlocError,
    jmcUnrecFunctError,
    jmcUnrecMode1Error,
    jmcUnrecMode2Error,
    jmcV0BigError,
    jmcVAlocError,
    jmcVfBigError,
    jmePNullError,
    jmeTSNullError,
    jmfNAxesError,
    jmfTSNullError,
    jmhTSNullError,
    jmpAAlocError,
    jmpAfBigError,
    jmpBadTError,
    jmpEvalError,
    jmpNAxesError,
    jmpNegAmaxError,
    jmpNegDtError,
    jmpNegP0Error,
    jmpNegVmaxError,
    jmpNegZetaError,
    jmpPAlocError,
    jmpTSAlocError,
    jmpUnrecMode1Error,
    jmpUnrecMode2Error,
    jmpUnrecShapeError,
    jmpV0BigError,
    jmpVAlocError,
    jmpVfBigError,
    jmcKbigFailure,
    jmcAfNonzeroError,
    jmcBigKtotalError,
    jmpKbigFailure,
    jmpBigKtotalError,
    jmaUnrecModeError,
    // The online planner's (jmOnline.h), after the legacy codes.
    jmoNullError,
    jmoArrayNullError,
    jmoAlocError,
    // The limited generator's (jerk and position limits, sync).
    jmlJerkProfileError,
    jmlNegJmaxError,
    jmlPosLimitsError,
    jmlOutsideError,
    jmlSyncEnumError,
}

/// The legacy private structure, field for field (memo Appendix B).
///
/// A trajectory of `n_T` segments of length `dt`, the first at `t_first`.
/// Within segment `j` (`0 <= j < n_T`), at `tau = t - (t_first + j*dt)`,
/// axis `i` is at `pP[i][j] + pV[i][j]*tau + pA[i][j]*tau^2/2`.
/// Times are in seconds, positions in the caller's unit, velocities and
/// accelerations in that unit per second and per second squared.
///
/// Column lengths: in a trajectory made by the library, `pP[i]`, `pV[i]`
/// and `pA[i]` for each axis `i < nAxes` hold exactly `n_T` doubles each
/// (`n_T >= 1`): the valid indices are `pP[i][0]` to `pP[i][n_T - 1]`, one
/// per segment, and likewise for `pV` and `pA`. There is no `pP[i][n_T]`:
/// reading it reads past the end of the column. Segment `n_T - 1` ends at
/// `t_first + n_T*dt`; from there on the end state `pf[i]`, `vf[i]`,
/// `af[i]` takes over, and no column holds a row for it. (Python's
/// `table()` adds the state evaluated at `t_first + n_T*dt` as a last
/// row, so it has `n_T + 1` rows where each column has `n_T`;
/// `jmPrintTrajectory`'s dump prints it as row `n_T`.) For `i >= nAxes`
/// the columns are NULL and the per-axis numbers 0.
///
/// Trajectories made by the library own `pP[i]`, `pV[i]`, `pA[i]` for
/// `i < nAxes` (from `calloc`) and the struct itself;
/// `jmFreeTrajectory` frees them, and nothing else should.
///
/// ```
/// // The legacy layout: 4-byte ints, then 8-byte doubles and pointers.
/// assert_eq!(std::mem::size_of::<jm::ffi::jmPS>(), 8 * (1 + 3) + 8 * (2 + 4 * 6 + 3 * 6 + 3 + 5 * 6));
/// ```
#[repr(C)]
#[allow(non_snake_case, non_camel_case_types)]
#[derive(Debug)]
pub struct jmPS {
    /// Number of axes, 1 to `MAXNAXES` (0 in an empty struct from
    /// `jmAlocTrajectory`); the per-axis arrays are used up to it.
    pub nAxes: c_int,
    /// Number of PVA segments (table rows) per axis, and the length of
    /// each column; the trajectory lasts `n_T*dt`.
    pub n_T: c_int,
    /// Per axis: 1 for the axis that set the time of a `jmFastest`
    /// trajectory, else 0.
    pub slowest: [c_int; JM_MAXNAXES],
    /// Time of the first segment, s (0 for trajectories made by this
    /// library).
    pub t_first: f64,
    /// Segment length, s (the `dt` the trajectory was made with).
    pub dt: f64,
    /// Initial velocity per axis (held before the start).
    pub v0: [f64; JM_MAXNAXES],
    /// Final position per axis: where the axis is at the end of the table
    /// (for a moving target, the target's position then).
    pub pf: [f64; JM_MAXNAXES],
    /// Final velocity per axis (the motion continues with it after the
    /// end).
    pub vf: [f64; JM_MAXNAXES],
    /// Final acceleration per axis (the motion continues with it after the
    /// end).
    pub af: [f64; JM_MAXNAXES],
    /// Position column per axis: `pP[i][j]` is axis `i`'s position at the
    /// start of segment `j`; `n_T` doubles, valid indices `0` to
    /// `n_T - 1` (the end position is `pf[i]`); NULL for `i >= nAxes`.
    pub pP: [*mut f64; JM_MAXNAXES],
    /// Velocity column per axis: `pV[i][j]` is the velocity at the start
    /// of segment `j`; `n_T` doubles, valid indices `0` to `n_T - 1` (the
    /// end velocity is `vf[i]`); NULL for `i >= nAxes`.
    pub pV: [*mut f64; JM_MAXNAXES],
    /// Acceleration column per axis: `pA[i][j]` is the constant
    /// acceleration over segment `j`; `n_T` doubles, valid indices `0` to
    /// `n_T - 1` (the end acceleration is `af[i]`); NULL for `i >= nAxes`.
    pub pA: [*mut f64; JM_MAXNAXES],
    /// Region 1 duration, s, of the slowest axis (axis 0 for
    /// `jmSpecifyTime`); a debug variable (memo sec. 2.3).
    pub t1: f64,
    /// Region 2 duration, s (as `t1`).
    pub t2: f64,
    /// Region 3 duration, s (as `t1`).
    pub t3: f64,
    /// Normalised position change per axis (memo Step 5).
    pub x: [f64; JM_MAXNAXES],
    /// Normalised velocity change per axis (memo Step 5).
    pub y: [f64; JM_MAXNAXES],
    /// Region-1 acceleration per axis (memo Step 8).
    pub a1: [f64; JM_MAXNAXES],
    /// Region-2 (constant) velocity per axis (memo Step 8).
    pub v2: [f64; JM_MAXNAXES],
    /// Region-3 acceleration per axis (memo Step 8).
    pub a3: [f64; JM_MAXNAXES],
}

/// An `enum jmCalc` argument as it arrives: any `int`.
///
/// The header names it `enum jmCalc`; Rust receives the plain integer and
/// converts it with `TryFrom`, so an out-of-range value is an error code,
/// never undefined behaviour.
///
/// ```
/// use jm::ffi::*;
/// // An out-of-range mode is the documented code, not undefined behaviour.
/// let (mut x, mut t) = ([0.0], 0.0);
/// let (mut pf, mut lim) = ([1.0], [1.0]);
/// let mut ps = std::ptr::null_mut();
/// let s = unsafe {
///     jmCalcTrajectory(ModeArg(99), FunctArg(0), 0.1, 1, x.as_mut_ptr(), x.as_mut_ptr(), pf.as_mut_ptr(),
///         x.as_mut_ptr(), x.as_mut_ptr(), 0.0, lim.as_mut_ptr(), lim.as_mut_ptr(), &mut t, &mut ps)
/// };
/// assert_eq!(s, Status(jmErrorCodes::jmcUnrecMode1Error as i32));
/// ```
#[repr(transparent)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ModeArg(pub c_int);

/// An `enum jmFunct` argument as it arrives: any `int`.
///
/// ```
/// assert!(jm::Profile::try_from(jm::ffi::FunctArg(7)).is_err());
/// ```
#[repr(transparent)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct FunctArg(pub c_int);

/// An `enum jmErrorCodes` value, as returned or received: any `int`.
///
/// ```
/// assert_eq!(jm::ffi::Status::from(jm::Code::Failed), jm::ffi::Status(1));
/// ```
#[repr(transparent)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Status(pub c_int);

impl From<Code> for Status {
    fn from(c: Code) -> Status {
        Status(c.number())
    }
}

impl From<Result<(), Code>> for Status {
    /// `jmNoError`, or the code.
    fn from(r: Result<(), Code>) -> Status {
        match r {
            Ok(()) => Status::OK,
            Err(c) => c.into(),
        }
    }
}

impl Status {
    /// `jmNoError`.
    ///
    /// ```
    /// assert_eq!(jm::ffi::Status::OK, jm::ffi::Status(0));
    /// ```
    pub const OK: Status = Status(0);
}

/// The public modes a caller may pass to the generators.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum PublicMode {
    Fastest,
    FastestTime,
    SpecifyTime,
}

impl TryFrom<ModeArg> for PublicMode {
    type Error = ();

    /// Only the three public modes; the private ones and anything else fail.
    fn try_from(m: ModeArg) -> Result<Self, ()> {
        match m.0 {
            0 => Ok(PublicMode::Fastest),
            1 => Ok(PublicMode::FastestTime),
            2 => Ok(PublicMode::SpecifyTime),
            _ => Err(()),
        }
    }
}

/// The two modes of `jmAlocTrajectory`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum AlocMode {
    AlocAndInit,
    InitOnly,
}

impl TryFrom<ModeArg> for AlocMode {
    type Error = Code;

    fn try_from(m: ModeArg) -> Result<Self, Code> {
        match m.0 {
            5 => Ok(AlocMode::AlocAndInit),
            6 => Ok(AlocMode::InitOnly),
            _ => Err(Code::AUnrecModeError),
        }
    }
}

impl TryFrom<FunctArg> for crate::Profile {
    type Error = crate::Error;

    fn try_from(f: FunctArg) -> Result<Self, crate::Error> {
        crate::Profile::try_from(f.0)
    }
}

/// The conversions between `struct jmPS` and the core's types, all here:
/// the C layer builds a struct from a [`Built`] trajectory and reads the
/// header, the axis headers and the tables back from one.
impl jmPS {
    /// The struct of a built trajectory over its `calloc`'d columns; each
    /// column handed over is set to NULL in `cols`.
    pub(crate) fn from_built(b: &Built, cols: &mut [[*mut f64; 3]; MAXNAXES]) -> jmPS {
        let h = &b.header;
        let mut s = jmPS {
            nAxes: b.axes.len() as c_int,
            n_T: h.n_t as c_int,
            t_first: h.t_first,
            dt: h.dt,
            t1: h.t1,
            t2: h.t2,
            t3: h.t3,
            ..jmPS::EMPTY
        };
        for (i, ah) in b.axes.iter().enumerate() {
            s.slowest[i] = c_int::from(ah.slowest);
            (s.v0[i], s.pf[i], s.vf[i], s.af[i]) = (ah.v0, ah.pf, ah.vf, ah.af);
            (s.x[i], s.y[i], s.a1[i], s.v2[i], s.a3[i]) = (ah.x, ah.y, ah.a1, ah.v2, ah.a3);
            [s.pP[i], s.pV[i], s.pA[i]] = cols[i];
            cols[i] = [ptr::null_mut(); 3];
        }
        s
    }

    /// The axis count of a struct whose header can be read: 1 to
    /// `MAXNAXES` axes (else `jmfNAxesError`), at least one segment, a
    /// positive finite `dt` and a finite `t_first` (else `jmePNullError`).
    pub(crate) fn axis_count(&self) -> Result<usize, Code> {
        let n = usize::try_from(self.nAxes)
            .ok()
            .filter(|n| (1..=MAXNAXES).contains(n))
            .ok_or(Code::FNAxesError)?;
        let finite = |x: f64| crate::problem::zero_if_finite(x) == 0.;
        if self.n_T < 1 || !(self.dt > 0. && finite(self.dt)) || !finite(self.t_first) {
            return Err(Code::EPNullError);
        }
        Ok(n)
    }

    /// The trajectory's header.
    pub(crate) fn header(&self) -> Header {
        // (Field by field: the Rust header may grow, so it has no literal.)
        let mut h = Header::default();
        h.n_t = self.n_T as usize;
        h.t_first = self.t_first;
        h.dt = self.dt;
        (h.t1, h.t2, h.t3) = (self.t1, self.t2, self.t3);
        h
    }

    /// Axis `i`'s header values (`i < MAXNAXES`).
    pub(crate) fn axis_header(&self, i: usize) -> AxisHeader {
        let mut a = AxisHeader::default();
        a.slowest = self.slowest[i] != 0;
        (a.v0, a.pf, a.vf, a.af) = (self.v0[i], self.pf[i], self.vf[i], self.af[i]);
        (a.x, a.y) = (self.x[i], self.y[i]);
        (a.a1, a.v2, a.a3) = (self.a1[i], self.v2[i], self.a3[i]);
        a
    }

    /// The evaluation view of axis `i` (`i < MAXNAXES`, `n_T >= 1`, as
    /// [`jmPS::axis_count`] checks); a NULL column is `jmePNullError`.
    ///
    /// # Safety
    /// Non-NULL columns hold `n_T` readable doubles for as long as `'a`.
    pub(crate) unsafe fn table(&self, i: usize) -> Result<TableRef<'_>, Code> {
        let n = self.n_T as usize;
        let (p, v, a) = (self.pP[i], self.pV[i], self.pA[i]);
        if p.is_null() || v.is_null() || a.is_null() {
            return Err(Code::EPNullError);
        }
        // SAFETY: non-NULL columns of n_T doubles, per the contract.
        let (p, v, a) = unsafe {
            (
                std::slice::from_raw_parts(p, n),
                std::slice::from_raw_parts(v, n),
                std::slice::from_raw_parts(a, n),
            )
        };
        let grid = Grid {
            t_first: self.t_first,
            dt: self.dt,
        };
        TableRef::new(grid, Ends::from(&self.axis_header(i)), p, v, a).ok_or(Code::EPNullError)
    }
}

impl jmPS {
    /// A zeroed struct with NULL table pointers (what `jmAlocTrajectory`
    /// initialises).
    pub(crate) const EMPTY: jmPS = jmPS {
        nAxes: 0,
        n_T: 0,
        slowest: [0; MAXNAXES],
        t_first: 0.,
        dt: 0.,
        v0: [0.; MAXNAXES],
        pf: [0.; MAXNAXES],
        vf: [0.; MAXNAXES],
        af: [0.; MAXNAXES],
        pP: [std::ptr::null_mut(); MAXNAXES],
        pV: [std::ptr::null_mut(); MAXNAXES],
        pA: [std::ptr::null_mut(); MAXNAXES],
        t1: 0.,
        t2: 0.,
        t3: 0.,
        x: [0.; MAXNAXES],
        y: [0.; MAXNAXES],
        a1: [0.; MAXNAXES],
        v2: [0.; MAXNAXES],
        a3: [0.; MAXNAXES],
    };
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn enum_values_match_the_legacy_header() {
        assert_eq!(jmFunct::jmSvH4 as i32, 4);
        assert_eq!(jmCalc::jmInitOnly as i32, 6);
        for (v, e) in [(0, jmFunct::jmTylerA), (2, jmFunct::jmTylerC)] {
            assert_eq!(
                crate::Profile::try_from(FunctArg(v)).map(|p| p as i32),
                Ok(e as i32)
            );
        }
        let bad = crate::Profile::try_from(FunctArg(5)).unwrap_err();
        assert_eq!(bad.code(crate::Entry::Calc), Code::CFunctEnumError);
        for v in [3, 4, 5, 6, -1, 7, i32::MAX] {
            assert!(PublicMode::try_from(ModeArg(v)).is_err(), "{v}");
        }
        assert_eq!(AlocMode::try_from(ModeArg(0)), Err(Code::AUnrecModeError));
    }
}
