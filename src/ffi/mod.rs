//! The drop-in C ABI of the 1999 jm package (`jmInclude.h`, `-ljm`).
//!
//! Every function here only checks its pointers, converts its arguments and
//! delegates to the safe core: the memo's checks and their order are the
//! core's (`problem::Checks`, which the Rust API runs too), the numbers are
//! the core's, bit for bit, and each code is the core error's
//! [`Error::code`] for the entry point. Only the codes no Rust input can
//! cause come from here: a NULL pointer, an allocation only this layer
//! makes, an enum argument out of range. Each body is one
//! `ffi_panic_boundary!` (`boundary.rs`): a panic becomes `jmFailed` (or the
//! function's failure value), never an unwind into C. Enum arguments arrive
//! as plain `int`s ([`ModeArg`], [`FunctArg`], [`Status`]) and are converted
//! with `TryFrom`, so any value gives a documented code.
//!
//! # Safety: the pointer contract
//!
//! Every pointer argument of every function of the C ABI (here, in
//! `hirdls`, in `shaper` and in `online`) must satisfy this; each function's own
//! `# Safety` adds only how many elements its arrays hold.
//!
//! - It is NULL, or valid for what the function does through it (reads an
//!   input, writes an output) for the whole call: allocated, properly
//!   aligned for its type, and initialised where it is read. A NULL is
//!   reported with the function's documented code (or skipped, where the
//!   function says so), never dereferenced.
//! - An array said to hold `n` values is valid for `n` of them; an output
//!   array is writable for its `n`.
//! - No output overlaps an input or another output, except where the
//!   function says it may.
//! - A `struct jmPS *` is NULL, or a struct the library made and has not
//!   freed, or one the caller filled in whose non-NULL columns hold `n_T`
//!   doubles each (and, to be freed by `jmFreeTrajectory`, came from
//!   `malloc` with the struct itself). A HIRDLS handle, or an online
//!   planner (`struct jmOnline *`), is NULL or one the library made and
//!   has not freed.
//! - A string is NULL or NUL-terminated (a `jmPrintTrajectory` label may
//!   instead hold 40 readable bytes).
//! - No struct, handle or array is written by another thread during the
//!   call. The library keeps no global state but one, behind a lock: the
//!   record of the peak jerks of the structs `jmLimitedTrajectory` hands
//!   out (`jmLimited.h`), dropped by `jmFreeTrajectory`. Calls on
//!   different data may run at once, and one struct may be read by
//!   several at once.
//! - Nothing is kept after the call: the library holds no pointer argument
//!   once it returns, except the structs and handles it hands out, which
//!   the caller owns and frees with the function named for them.
//!
//! Choices where the memo is silent (documented in docs/c.md too):
//! - the arguments are checked in this order: `nAxes`, the arrays, axis
//!   0's numbers, `mode`, the pointers, the time, `funct`, then the later
//!   axes as they are reached (the memo's order, `problem::Checks`, with
//!   this layer's own checks in the gaps it leaves);
//! - a NULL input array is `jm?NAxesError` (it holds no axes; so is a
//!   NULL `a0` of `jmStateTrajectory`), a NULL
//!   `timeInterval` is `jm?BadTError`, a NULL `pTS` is `jm?TSAlocError`;
//! - on an error `*pTS` is left as it was;
//! - `jmHeadTrajectory` skips NULL output pointers; `jmEvalTrajectory`
//!   refuses NULL outputs with `jmePNullError`, a non-finite `t` with
//!   `jmpEvalError`, a struct whose `nAxes` is out of range with
//!   `jmfNAxesError`, and an empty table, bad `dt` or NULL column with
//!   `jmePNullError`;
//! - `jmStrError` with a NULL buffer and `jmPrintTrajectory` with a NULL
//!   `FILE *` (or a failed write) return `jmFailed`.

#![allow(non_snake_case)]
// cbindgen's `ptrs-as-arrays=[[p0;], ...]` annotations must stay verbatim in
// the doc comments, where rustdoc would read them as links.
#![allow(rustdoc::broken_intra_doc_links)]

pub(crate) mod boundary;
/// The HIRDLS C API, which has its own header (`include/hirdls.h`).
///
/// cbindgen:ignore
pub mod hirdls;
/// The limited generator (jerk and position limits, sync modes) and its
/// peak-jerk accessor, which have their own header (`include/jmLimited.h`).
///
/// cbindgen:ignore
pub mod limited;
/// The online planner of a control loop, which has its own header
/// (`include/jmOnline.h`).
///
/// cbindgen:ignore
pub mod online;
mod peaks;
/// The input-shaper entry point, which has its own header
/// (`include/jmShaper.h`).
///
/// cbindgen:ignore
pub mod shaper;
mod types;

use boundary::{ffi_panic_boundary, try_mut, try_ref};
pub use types::{
    jmCalc, jmErrorCodes, jmFunct, jmPS, FunctArg, ModeArg, Status, JM_MAXNAXES,
    JM_MAX_ERROR_MSG_LENGTH, JM_PI, JM_VERSION_MAJOR, JM_VERSION_MINOR, JM_VERSION_PATCH, MAXNAXES,
    PI,
};
use types::{AlocMode, PublicMode};

use crate::pipeline::{Built, Column, Sink, Spec};
use crate::problem::{Checks, Timing};
use crate::search::SearchRule;
use crate::{Cancel, Code, Entry, Error, Mode, Move, Posicast, Profile};
use std::ffi::CStr;
use std::mem::MaybeUninit;
use std::os::raw::{c_char, c_int};
use std::ptr;

/// The per-axis input arrays of the two generators.
pub(crate) struct Inputs {
    p0: *const f64,
    v0: *const f64,
    pf: *const f64,
    vf: *const f64,
    af: *const f64,
    v_max: *const f64,
    a_max: *const f64,
    /// `P` and `zeta` for `jmPosicastTrajectory`.
    posicast: Option<(*const f64, *const f64)>,
    /// `a0` for `jmStateTrajectory`.
    a0: Option<*const f64>,
    /// The limits and the sync mode of `jmLimitedTrajectory`.
    limited: Option<limited::Limited>,
}

impl Inputs {
    /// The arrays `[p0, v0, pf, vf, af, v_max, a_max]` and, for
    /// `jmPosicastTrajectory`, `(P, zeta)`.
    #[inline(always)]
    pub(crate) fn new(
        [p0, v0, pf, vf, af, v_max, a_max]: [*mut f64; 7],
        posicast: Option<(*mut f64, *mut f64)>,
    ) -> Inputs {
        let c = |p: *mut f64| p.cast_const();
        Inputs {
            p0: c(p0),
            v0: c(v0),
            pf: c(pf),
            vf: c(vf),
            af: c(af),
            v_max: c(v_max),
            a_max: c(a_max),
            posicast: posicast.map(|(p, z)| (c(p), c(z))),
            a0: None,
            limited: None,
        }
    }

    /// The same arrays with `a0`, each axis's initial acceleration
    /// (`jmStateTrajectory`).
    #[inline(always)]
    pub(crate) fn with_a0(self, a0: *mut f64) -> Inputs {
        Inputs {
            a0: Some(a0.cast_const()),
            ..self
        }
    }

    /// The same arrays with `jmLimitedTrajectory`'s limits and sync mode.
    #[inline(always)]
    pub(crate) fn with_limits(self, limited: limited::Limited) -> Inputs {
        Inputs {
            limited: Some(limited),
            ..self
        }
    }

    /// Whether any array is NULL (of the limit arrays, which may be NULL,
    /// see [`limited::Limited::arrays_fault`]).
    fn any_null(&self) -> bool {
        let shaped = self.posicast.unwrap_or((self.p0, self.p0));
        let a0 = self.a0.unwrap_or(self.p0);
        let all = [
            self.p0, self.v0, self.pf, self.vf, self.af, self.v_max, self.a_max, shaped.0,
            shaped.1, a0,
        ];
        all.iter().any(|p| p.is_null())
    }

    /// Axis `i`, by value (so that its checks run on registers, not on a
    /// copy just stored).
    ///
    /// # Safety
    /// No array is NULL ([`Inputs::any_null`]), and each holds more than `i`
    /// readable doubles; so does each limit array of `jmLimitedTrajectory`
    /// that is not NULL, and `p_min` and `p_max` are both NULL or neither
    /// ([`limited::Limited::arrays_fault`]).
    #[inline(always)]
    unsafe fn read(&self, i: usize) -> Move {
        let read = |p: *const f64| {
            // SAFETY: p is non-NULL and holds more than i doubles (the
            // caller's contract).
            unsafe { *p.add(i) }
        };
        Move {
            p0: read(self.p0),
            v0: read(self.v0),
            pf: read(self.pf),
            vf: read(self.vf),
            af: read(self.af),
            v_max: read(self.v_max),
            a_max: read(self.a_max),
            cancel: match self.posicast {
                Some((p, z)) => Cancel::Posicast(Posicast::new(Mode::new(read(p), read(z)))),
                None => Cancel::None,
            },
            a0: self.a0.map(read),
            // SAFETY: each limit array is NULL (no limit) or holds more
            // than i doubles, and not just one of p_min, p_max is NULL (the
            // caller's contract).
            j_max: self.limited.and_then(|l| unsafe { l.j_max(i) }),
            // SAFETY: as for j_max.
            p_limits: self.limited.and_then(|l| unsafe { l.p_limits(i) }),
        }
    }

    /// Reads `n <= MAXNAXES` axes into `moves` (a stack array, written only
    /// where it is read: no allocation, no initialisation of the unused
    /// slots).
    ///
    /// # Safety
    /// As for [`Inputs::read`], with `n` doubles in each array.
    #[inline(always)]
    unsafe fn read_into<'m>(
        &self,
        n: usize,
        moves: &'m mut [MaybeUninit<Move>; MAXNAXES],
    ) -> &'m [Move] {
        let n = n.min(MAXNAXES);
        for (i, m) in moves.iter_mut().enumerate().take(n) {
            // SAFETY: i < n (the caller's contract).
            m.write(unsafe { self.read(i) });
        }
        // SAFETY: the first n slots were written just above, and
        // MaybeUninit<Move> has Move's layout.
        unsafe { std::slice::from_raw_parts(moves.as_ptr().cast::<Move>(), n) }
    }
}

/// The shared body of `jmCalcTrajectory`, `jmPosicastTrajectory` and
/// `jmShapedTrajectory` (`entry`): the memo's checks (`problem::Checks`)
/// with this layer's own in their gaps, then the core's data path.
///
/// # Safety
/// As for those functions.
/// Inlined into each: built in place, `Inputs` stays in registers (a
/// by-value copy read the caller's 8-byte stack arguments with 16-byte
/// loads, a store-forwarding stall on every call).
#[inline(always)]
pub(crate) unsafe fn generate(
    entry: Entry,
    (mode, funct): (ModeArg, FunctArg),
    (dt, n_axes, tf): (f64, c_int, f64),
    inputs: Inputs,
    (time_interval, p_ts): (*mut f64, *mut *mut jmPS),
    shapers: &[Option<crate::shaper::Shaper>],
) -> Result<(), Code> {
    let code = |e: Error| e.code(entry);
    let checks = Checks {
        entry,
        tyler_c: funct.0 == jmFunct::jmTylerC as c_int,
        dt,
        tf,
        // Read only for a jerk limit, which the legacy entries never carry;
        // a bad profile number is refused later, in the memo's order (so
        // it is taken as smooth here: its jerk limit is not what is wrong).
        smooth: Profile::try_from(funct).map_or(true, Profile::smooth),
    };
    // A negative count is no count from 1 to MAXNAXES either.
    let n = usize::try_from(n_axes).unwrap_or(usize::MAX);
    checks.axis_count(n).map_err(code)?;
    if inputs.any_null() {
        return Err(entry.family().n_axes());
    }
    let limited = inputs.limited;
    if let Some(fault) = limited.and_then(|l| l.arrays_fault()) {
        return Err(fault);
    }
    // SAFETY: no array is NULL, and each holds nAxes >= 1 readable doubles
    // (the pointer contract).
    let read = unsafe { inputs.read(0) };
    // Axis 0 carries its shaper (jmShapedTrajectory), as the checks see it
    // (a copy only then: the plain axis is used where it was read).
    let shaped;
    let m0 = match shapers.first() {
        Some(Some(s)) => {
            shaped = read.clone().shaped(s.clone());
            &shaped
        }
        _ => &read,
    };
    let axis0 = checks.axis0(n, m0);
    axis0.before_mode().map_err(code)?;
    // The mode and the output pointers, in the family the checks give them
    // (found only on a fault: the usual call skips it).
    let mode = PublicMode::try_from(mode).map_err(|()| {
        if n == 1 {
            axis0.family().unrec_mode1()
        } else {
            axis0.family().unrec_mode2()
        }
    })?;
    let time_interval = try_mut!(time_interval, Err(axis0.family().bad_t()));
    if p_ts.is_null() {
        return Err(axis0.family().ts_aloc());
    }
    let timing = match mode {
        PublicMode::SpecifyTime => Timing::Fixed(*time_interval),
        PublicMode::Fastest | PublicMode::FastestTime => Timing::Fastest,
    };
    axis0.after_mode(timing).map_err(code)?;
    let profile = Profile::try_from(funct).map_err(code)?;
    let sync = match limited {
        Some(l) => l.sync()?,
        None => jm_core::Sync::Time,
    };
    let mut storage = [const { MaybeUninit::<Move>::uninit() }; MAXNAXES];
    let moves = if n == 1 && shapers.is_empty() {
        // The one axis, read above.
        std::slice::from_ref(m0)
    } else {
        // SAFETY: as for axis 0 above, with nAxes doubles in each array.
        unsafe { inputs.read_into(n, &mut storage) }
    };
    // jmShapedTrajectory's axes carry their shapers, which own memory: in a
    // Vec that drops them (the stack array is never dropped, and the moves
    // read from C own nothing).
    let with_shapers: Vec<Move>;
    let moves = if shapers.is_empty() {
        moves
    } else {
        with_shapers = moves
            .iter()
            .zip(shapers)
            .map(|(m, s)| match s {
                Some(s) => m.clone().shaped(s.clone()),
                None => m.clone(),
            })
            .collect();
        &with_shapers
    };
    let spec = Spec {
        entry,
        profile,
        dt,
        tf,
        rule: SearchRule::Memo,
        sync,
        axes: moves,
        axis0_checked: true,
    };
    if mode == PublicMode::FastestTime {
        *time_interval = spec.fastest_time().map_err(code)?;
        // SAFETY: p_ts was checked non-NULL above and is valid for writing
        // (the pointer contract).
        unsafe { *p_ts = ptr::null_mut() };
        return Ok(());
    }
    let mut sink = MallocSink::default();
    let built = spec.generate_into(timing, &mut sink).map_err(code)?;
    let ps = sink.into_struct(&built, entry)?;
    // jmLimitedTrajectory's struct carries its peak jerks in the record
    // `jmPeakJerk` reads (`peaks`); no room for the record is no struct.
    if limited.is_some() && peaks::record(ps, &built).is_err() {
        // SAFETY: ps was made just above and is not handed out.
        unsafe { release(ps, built.axes.len()) };
        return Err(entry.family().ts_aloc());
    }
    if mode == PublicMode::Fastest {
        *time_interval = built.t_total;
    }
    // SAFETY: p_ts was checked non-NULL above and is valid for writing.
    unsafe { *p_ts = ps };
    Ok(())
}

/// Columns `calloc`'d for C and filled in place by the core: the only copy
/// of the table. Whatever is not handed over in a struct is freed on drop.
struct MallocSink {
    cols: [[*mut f64; 3]; MAXNAXES],
    axes: usize,
}

impl Default for MallocSink {
    fn default() -> Self {
        MallocSink {
            cols: [[ptr::null_mut(); 3]; MAXNAXES],
            axes: 0,
        }
    }
}

impl Sink for MallocSink {
    fn columns(&mut self, n: usize) -> Result<[&mut [f64]; 3], Column> {
        if self.axes >= MAXNAXES || n > isize::MAX as usize / std::mem::size_of::<f64>() {
            return Err(Column::P);
        }
        let slot = &mut self.cols[self.axes];
        self.axes += 1;
        for (col, err) in slot.iter_mut().zip([Column::P, Column::V, Column::A]) {
            // SAFETY: calloc has no preconditions; it checks n*8 for overflow
            // and zeroes the doubles.
            *col = unsafe { libc::calloc(n.max(1), std::mem::size_of::<f64>()) }.cast::<f64>();
            if col.is_null() {
                return Err(err);
            }
        }
        // SAFETY: three distinct fresh allocations of n zeroed doubles each,
        // owned by this sink and not aliased until handed to C.
        Ok(slot.map(|c| unsafe { std::slice::from_raw_parts_mut(c, n) }))
    }
}

impl MallocSink {
    /// A `calloc`'d `struct jmPS` that takes over the columns; no memory
    /// for it is the entry point's `…TSAlocError`.
    fn into_struct(mut self, b: &Built, entry: Entry) -> Result<*mut jmPS, Code> {
        // SAFETY: calloc has no preconditions.
        let ps = unsafe { libc::calloc(1, std::mem::size_of::<jmPS>()) }.cast::<jmPS>();
        if ps.is_null() {
            return Err(entry.family().ts_aloc());
        }
        let s = jmPS::from_built(b, &mut self.cols);
        // SAFETY: ps is a fresh, suitably aligned allocation of one jmPS.
        unsafe { ps.write(s) };
        Ok(ps)
    }
}

impl Drop for MallocSink {
    fn drop(&mut self) {
        for col in self.cols.iter_mut().flatten() {
            // SAFETY: each column is NULL or a calloc'd block this sink still
            // owns (handed-over ones were set to NULL).
            unsafe { libc::free(col.cast()) };
        }
    }
}

/// Frees the columns of the first `n` axes and the struct.
///
/// # Safety
/// `ps` was allocated by this library (or is a struct whose non-NULL columns
/// came from `malloc`), and is not used afterwards.
unsafe fn release(ps: *mut jmPS, n: usize) {
    // SAFETY: per the contract, ps is a valid struct.
    let s = unsafe { &mut *ps };
    for i in 0..n.min(MAXNAXES) {
        for col in [&mut s.pP[i], &mut s.pV[i], &mut s.pA[i]] {
            // SAFETY: the column is NULL or from malloc, and freed once.
            unsafe { libc::free(col.cast()) };
            *col = ptr::null_mut();
        }
    }
    // SAFETY: the struct came from calloc/malloc.
    unsafe { libc::free(ps.cast()) };
}

/// Computes a three-region trajectory (memo sec. 2.1).
///
/// Tyler's three-region profiles (memo Steps 1-13): one axis, or several
/// that share one total time, the slowest axis's.
///
/// Arguments: `mode` is `jmFastest` (search the shortest time that is a
/// whole number of steps, and return its trajectory), `jmFastestTime`
/// (search only: the time, no trajectory) or `jmSpecifyTime` (the
/// trajectory for the time given in `*timeInterval`); `funct` is one of the
/// five profiles of `enum jmFunct`; `dt` is the table step (s, positive);
/// `nAxes` is 1 to `MAXNAXES`. The arrays `p0`, `v0` (start position and
/// velocity), `pf`, `vf`, `af` (the target's position, velocity and
/// acceleration at time `tf`), `v_max`, `a_max` (the symmetric limits,
/// positive) hold `nAxes` values each, element `i` for axis `i`. `tf` (s)
/// is the time at which the target is at `pf`, `vf`, `af`; 0 means at the
/// end of the move, and then `af` must be 0 unless `funct` is `jmTylerC`.
/// Positions are in any one unit (the memo's examples: degrees), velocities
/// in that unit per second, accelerations per second squared. Every number
/// must be 0 or have a magnitude from 1e-100 to 1e100. The arrays are only
/// read.
///
/// On success `*timeInterval` is the total time T (s; for `jmSpecifyTime`
/// it is left as given) and `*pTS` a new struct of `n_T = T/dt` segments
/// (NULL for `jmFastestTime`), owned by the caller and freed only by
/// `jmFreeTrajectory`. On an error nothing is written: `*timeInterval` and
/// `*pTS` keep their values and nothing stays allocated.
///
/// `*pTS` need not be NULL on entry. The library never reads its old value
/// (it may be uninitialised), never dereferences it and never frees it: on
/// success it is overwritten (with the new struct, or with NULL for
/// `jmFastestTime`), on an error left as it was. A struct it pointed to is
/// untouched and stays the caller's: free it with `jmFreeTrajectory`
/// before the call, or keep another pointer to it, or it leaks.
///
/// Returns `jmNoError` or the first fault found, in the memo's order
/// (`nAxes`, axis 0's numbers, the mode, the pointers, the time, the
/// profile, then each further axis as it is reached); `jmStrError` gives
/// each message:
/// - `jmcNAxesError`: `nAxes` outside 1 to `MAXNAXES`, or a NULL array;
/// - `jmcNegDtError`, `jmcNegVmaxError`, `jmcNegAmaxError`: `dt`,
///   `v_max[i]` or `a_max[i]` not positive and finite;
/// - `jmcV0BigError`, `jmcVfBigError`: `|v0[i]|` or `|vf[i]|` above
///   `v_max[i]` (or not a number);
/// - `jmcAfBigError`: `|af[i]|` above `a_max[i]` (for `jmTylerC`: not
///   below it);
/// - `jmcAfNonzeroError`: `tf` is 0 and `af[i]` is not, without `jmTylerC`;
/// - `jmcUnrecMode1Error` (one axis), `jmcUnrecMode2Error` (several):
///   `mode` is not one of the three public modes;
/// - `jmcBadTError`: a NULL `timeInterval`, or for `jmSpecifyTime` a time
///   that is not a positive whole number of steps (within 1e-8 of a step);
/// - `jmcTSAlocError`: a NULL `pTS`, or no memory for the struct;
/// - `jmcFunctEnumError`: `funct` is not one of the five profiles;
/// - `jmcPAlocError`, `jmcVAlocError`, `jmcAAlocError`: no memory for a
///   position, velocity or acceleration column (`jmcPAlocError` also for
///   more than INT_MAX segments);
/// - `jmcKbigFailure`, `jmcBigKtotalError`: the search for the fastest time
///   did not end (memo Step 11);
/// - `jmcImpossError`: the phase-space mapping failed (not expected);
/// - `jmFailed`: no trajectory meets the limits at the specified time, a
///   number that is not finite or outside the range above, or an internal
///   error.
///
/// # Safety
/// The pointer contract: each array holds `nAxes` doubles (a NULL one is
/// an error); `timeInterval` and `pTS` are written. Free the result with
/// `jmFreeTrajectory`.
///
/// ```
/// use jm::ffi::*;
/// let (mut p0, mut v0, mut pf, mut vf, mut af) = ([0.0], [0.0], [1.0], [0.0], [0.0]);
/// let (mut v_max, mut a_max, mut t) = ([0.67], [0.2], 0.0);
/// let mut ps = std::ptr::null_mut();
/// let s = unsafe {
///     jmCalcTrajectory(ModeArg(jmCalc::jmFastest as i32), FunctArg(jmFunct::jmTylerA as i32), 0.1, 1,
///         p0.as_mut_ptr(), v0.as_mut_ptr(), pf.as_mut_ptr(), vf.as_mut_ptr(), af.as_mut_ptr(), 0.0,
///         v_max.as_mut_ptr(), a_max.as_mut_ptr(), &mut t, &mut ps)
/// };
/// assert_eq!((s, t), (Status::OK, 4.5));
/// assert_eq!(unsafe { (*ps).n_T }, 45);
/// // A non-NULL *pTS is overwritten, not freed: here with NULL.
/// let mut old = ps;
/// let s = unsafe {
///     jmCalcTrajectory(ModeArg(jmCalc::jmFastestTime as i32), FunctArg(jmFunct::jmTylerA as i32), 0.1, 1,
///         p0.as_mut_ptr(), v0.as_mut_ptr(), pf.as_mut_ptr(), vf.as_mut_ptr(), af.as_mut_ptr(), 0.0,
///         v_max.as_mut_ptr(), a_max.as_mut_ptr(), &mut t, &mut ps)
/// };
/// assert_eq!((s, ps), (Status::OK, std::ptr::null_mut()));
/// assert_eq!(unsafe { (*old).n_T }, 45); // still the caller's
/// assert_eq!(unsafe { jmFreeTrajectory(&mut old) }, Status::OK);
/// ```
///
/// cbindgen:ptrs-as-arrays=[[p0;], [v0;], [pf;], [vf;], [af;], [v_max;], [a_max;]]
#[no_mangle]
pub unsafe extern "C" fn jmCalcTrajectory(
    mode: ModeArg,
    funct: FunctArg,
    dt: f64,
    nAxes: c_int,
    p0: *mut f64,
    v0: *mut f64,
    pf: *mut f64,
    vf: *mut f64,
    af: *mut f64,
    tf: f64,
    v_max: *mut f64,
    a_max: *mut f64,
    timeInterval: *mut f64,
    pTS: *mut *mut jmPS,
) -> Status {
    ffi_panic_boundary! {
        let inputs = Inputs::new([p0, v0, pf, vf, af, v_max, a_max], None);
        let out = (timeInterval, pTS);
        // SAFETY: forwarded from this function's contract.
        Status::from(unsafe {
            generate(Entry::Calc, (mode, funct), (dt, nAxes, tf), inputs, out, &[])
        })
    }
}

/// Computes a three-region trajectory from a state `(p0, v0, a0)`.
///
/// `jmCalcTrajectory` with each axis's initial acceleration: the arguments
/// and results are `jmCalcTrajectory`'s (the modes `jmFastest`,
/// `jmFastestTime` and `jmSpecifyTime`; `jmTrial` and the other private
/// modes are refused as there), with `a0[]` (`nAxes` doubles, in the
/// acceleration unit) after `v0[]`. The trajectory starts exactly at
/// `p0[i]`, `v0[i]`, `a0[i]`: with `jmTylerB`, `jmTylerC`, `jmSvH3` and
/// `jmSvH4` a lead-in of whole steps brings the acceleration smoothly from
/// `a0[i]` to where the memo's region 1 starts (0, or `af[i]` for
/// `jmTylerC`), then the memo's three regions follow; `jmTylerA` steps to
/// its constant accelerations at once, as it does from rest. The state may
/// be outside the limits: `|v0[i]|` above `v_max[i]` (not
/// `jmcV0BigError` here) or `|a0[i]|` above `a_max[i]`; the lead-in then
/// brakes it inside them first. The fastest time is the lead-in's steps
/// plus the memo's fastest time for the rest; a `jmSpecifyTime` time must
/// leave at least one step after the lead-in. An axis with `a0[i] = 0`
/// (for `jmTylerC`, `a0[i] = af[i]`) and `|v0[i]| <= v_max[i]` has no
/// lead-in: its table is `jmCalcTrajectory`'s, bit for bit.
///
/// The struct is `jmCalcTrajectory`'s. Its first segment's `pA[i][0]` is
/// the parabola fitted to the first step (memo Step 9): for the smooth
/// profiles close to `a0[i]` (the acceleration is level at the start, so
/// they differ by about `7 a''(0) dt^2/48`, `a''` the acceleration's
/// second derivative), for `jmTylerA` its constant region-1 acceleration.
/// `v0[i]` is the start velocity as given, and `t1`,
/// `t2`, `t3`, `x`, `y`, `a1`, `v2`, `a3` are those of the memo's plan
/// after the lead-in. Before `t_first` the struct extrapolates at `v0[i]`
/// without acceleration, as every struct does. `*pTS` is written as by
/// `jmCalcTrajectory`: it need not be NULL on entry, its old value is
/// never read or freed, and on an error nothing is written and nothing
/// stays allocated.
///
/// Returns `jmNoError` or `jmCalcTrajectory`'s codes, in its order, with:
/// `jmcNAxesError` for a NULL `a0` (as for the other arrays); `jmFailed`
/// for an `a0[i]` or a `v0[i]` that is not finite or outside the numeric
/// domain (a `v0[i]` above the limit is no error here); `jmcPAlocError`
/// for a lead-in of more than 2^53 steps.
///
/// # Safety
/// The pointer contract, as `jmCalcTrajectory`; `a0` also holds `nAxes`
/// doubles.
///
/// ```
/// use jm::ffi::*;
/// let (mut p0, mut v0, mut pf, mut vf, mut af) = ([0.0], [0.0], [1.0], [0.0], [0.0]);
/// let (mut v_max, mut a_max, mut t) = ([0.67], [0.2], 0.0);
/// let mut ps = std::ptr::null_mut();
/// let mut state = |a0: f64, t: &mut f64, ps: &mut *mut jmPS| unsafe {
///     jmStateTrajectory(ModeArg(jmCalc::jmFastest as i32), FunctArg(jmFunct::jmTylerB as i32), 0.1, 1,
///         p0.as_mut_ptr(), v0.as_mut_ptr(), [a0].as_mut_ptr(), pf.as_mut_ptr(), vf.as_mut_ptr(),
///         af.as_mut_ptr(), 0.0, v_max.as_mut_ptr(), a_max.as_mut_ptr(), t, ps)
/// };
/// // From rest: the memo's 1-degree TylerB step.
/// assert_eq!(state(0.0, &mut t, &mut ps), Status::OK);
/// assert!((t - 6.4).abs() < 1e-9);
/// assert_eq!(unsafe { jmFreeTrajectory(&mut ps) }, Status::OK);
/// // Already accelerating at 0.1: the table starts so.
/// assert_eq!(state(0.1, &mut t, &mut ps), Status::OK);
/// let a_first = unsafe { *(*ps).pA[0] };
/// assert!((a_first - 0.1).abs() < 0.01);
/// assert_eq!(unsafe { jmFreeTrajectory(&mut ps) }, Status::OK);
/// ```
///
/// cbindgen:ptrs-as-arrays=[[p0;], [v0;], [a0;], [pf;], [vf;], [af;], [v_max;], [a_max;]]
#[no_mangle]
pub unsafe extern "C" fn jmStateTrajectory(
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
    timeInterval: *mut f64,
    pTS: *mut *mut jmPS,
) -> Status {
    ffi_panic_boundary! {
        let inputs = Inputs::new([p0, v0, pf, vf, af, v_max, a_max], None).with_a0(a0);
        let out = (timeInterval, pTS);
        // SAFETY: forwarded from this function's contract.
        Status::from(unsafe {
            generate(Entry::Calc, (mode, funct), (dt, nAxes, tf), inputs, out, &[])
        })
    }
}

/// Computes a Posicast vibration-cancelling trajectory (memo sec. 3.1).
///
/// Smith's Posicast (memo Steps 21-29): each axis's three-region move is
/// split into two copies, a quarter period ahead and behind, weighted `A`
/// and `B = 1 - A` with `B/A = exp(-PI*zeta)` (Step 23), so that the move
/// does not excite a resonance of period `P`. The lead and the lag, each
/// `P/4` rounded up to whole steps, lengthen the move by their sum.
///
/// The arguments and results are `jmCalcTrajectory`'s, plus `P[]`, the
/// period (s) of each axis's resonant mode, and `zeta[]`, its damping ratio,
/// `nAxes` values each, both 0 or positive and finite. `P[i] = 0` leaves
/// axis `i` unshaped; with one axis and `P[0] = 0` the call is
/// `jmCalcTrajectory`'s (Step 22). On success `*timeInterval` and `*pTS`
/// are written as there (the struct owned by the caller, freed only by
/// `jmFreeTrajectory`; `*pTS` need not be NULL on entry, and its old
/// value is never read or freed); on an error nothing is written and
/// nothing stays allocated.
///
/// Returns `jmNoError` or the first fault found, in the memo's order
/// (`nAxes`, axis 0's numbers, `P`, `zeta`, the mode, the pointers, the
/// time, then the inner `jmCalcTrajectory`'s checks and each further
/// axis): the `jmp...` codes of the faults listed for `jmCalcTrajectory`
/// (`jmpNAxesError`, `jmpNegDtError`, `jmpNegVmaxError`,
/// `jmpNegAmaxError`, `jmpV0BigError`, `jmpVfBigError`, `jmpAfBigError`,
/// `jmpUnrecMode1Error`, `jmpUnrecMode2Error`, `jmpBadTError`,
/// `jmpTSAlocError`, `jmpPAlocError`, `jmpVAlocError`, `jmpAAlocError`,
/// `jmpKbigFailure`, `jmpBigKtotalError`), `jmFailed` as there, and:
/// - `jmpNegP0Error`: `P[i]` negative or not finite;
/// - `jmpNegZetaError`: `zeta[i]` negative or not finite;
/// - `jmcAfNonzeroError`, `jmcFunctEnumError` and `jmcImpossError` keep
///   their `jmc` codes (the inner `jmCalcTrajectory` finds them);
/// - an axis with `P[i] = 0` is computed by `jmCalcTrajectory` after its
///   argument checks, so its time, search and allocation faults have `jmc`
///   codes; with one axis and `P[0] = 0` so do the mode and pointer faults.
///
/// # Safety
/// The pointer contract, as `jmCalcTrajectory`; `P` and `zeta` also hold
/// `nAxes` doubles.
///
/// ```
/// use jm::ffi::*;
/// let (mut p0, mut v0, mut pf, mut vf, mut af) = ([0.0], [0.0], [1.0], [0.0], [0.0]);
/// let (mut v_max, mut a_max, mut period, mut zeta, mut t) = ([0.67], [0.2], [1.0], [0.0], 0.0);
/// let mut ps = std::ptr::null_mut();
/// let s = unsafe {
///     jmPosicastTrajectory(ModeArg(jmCalc::jmFastestTime as i32), FunctArg(0), 0.1, 1,
///         p0.as_mut_ptr(), v0.as_mut_ptr(), pf.as_mut_ptr(), vf.as_mut_ptr(), af.as_mut_ptr(), 0.0,
///         v_max.as_mut_ptr(), a_max.as_mut_ptr(), period.as_mut_ptr(), zeta.as_mut_ptr(), &mut t, &mut ps)
/// };
/// assert_eq!(s, Status::OK);
/// assert!(ps.is_null() && t > 4.5);
/// ```
///
/// cbindgen:ptrs-as-arrays=[[p0;], [v0;], [pf;], [vf;], [af;], [v_max;], [a_max;], [P;], [zeta;]]
#[no_mangle]
pub unsafe extern "C" fn jmPosicastTrajectory(
    mode: ModeArg,
    funct: FunctArg,
    dt: f64,
    nAxes: c_int,
    p0: *mut f64,
    v0: *mut f64,
    pf: *mut f64,
    vf: *mut f64,
    af: *mut f64,
    tf: f64,
    v_max: *mut f64,
    a_max: *mut f64,
    P: *mut f64,
    zeta: *mut f64,
    timeInterval: *mut f64,
    pTS: *mut *mut jmPS,
) -> Status {
    ffi_panic_boundary! {
        let inputs = Inputs::new([p0, v0, pf, vf, af, v_max, a_max], Some((P, zeta)));
        let out = (timeInterval, pTS);
        // SAFETY: forwarded from this function's contract.
        Status::from(unsafe {
            generate(Entry::Posicast, (mode, funct), (dt, nAxes, tf), inputs, out, &[])
        })
    }
}

/// Returns the key header values of a trajectory (memo sec. 2.2).
///
/// Copies the struct's number of axes, number of segments `n_T`, time of
/// the first segment `t_first` (s; 0 for trajectories made by this
/// library) and segment length `dt` (s) into `*nAxes`, `*n_T`, `*t_first`
/// and `*dt`; the trajectory lasts `n_T*dt`. Any of the four output
/// pointers may be NULL: that value is then not written. The values are
/// copied as they are, unchecked; the struct is only read and stays the
/// caller's.
///
/// Returns `jmNoError`, or `jmhTSNullError` for a NULL `pTS` (nothing is
/// written then).
///
/// # Safety
/// The pointer contract: `pTS` is read; each output pointer is NULL (not
/// written) or written.
///
/// ```
/// use jm::ffi::*;
/// let mut n = 0;
/// let s = unsafe { jmHeadTrajectory(std::ptr::null_mut(), &mut n, std::ptr::null_mut(), std::ptr::null_mut(), std::ptr::null_mut()) };
/// assert_eq!(s, Status(jmErrorCodes::jmhTSNullError as i32));
/// ```
#[no_mangle]
pub unsafe extern "C" fn jmHeadTrajectory(
    pTS: *mut jmPS,
    nAxes: *mut c_int,
    n_T: *mut c_int,
    t_first: *mut f64,
    dt: *mut f64,
) -> Status {
    ffi_panic_boundary! {
        let s = try_ref!(pTS, Code::HTSNullError);
        // SAFETY: each output is NULL (skipped) or valid for writing (the
        // pointer contract).
        unsafe {
            if let Some(o) = nAxes.as_mut() {
                *o = s.nAxes;
            }
            if let Some(o) = n_T.as_mut() {
                *o = s.n_T;
            }
            if let Some(o) = t_first.as_mut() {
                *o = s.t_first;
            }
            if let Some(o) = dt.as_mut() {
                *o = s.dt;
            }
        }
        Status::OK
    }
}

/// Evaluates every axis at time t, with extrapolation (memo sec. 2.2).
///
/// Position, velocity and acceleration at time `t` (s, on the struct's
/// clock), extrapolating before the start and after the end: before
/// `t_first` the axis moves from `pP[i][0]` at `v0[i]` (a = 0); inside the
/// table, in segment `j` with `tau = t - (t_first + j*dt)`, it is at
/// `P + V*tau + A*tau^2/2` with velocity `V + A*tau` from that segment's
/// `pP`, `pV`, `pA` entries; after the last segment it moves from `pf[i]`
/// at `vf[i]` with acceleration `af[i]`. On success the values are written
/// to `p[i]`, `v[i]`, `a[i]` for each axis `i < nAxes` (three caller-owned
/// arrays of `nAxes` doubles each); the struct is only read.
///
/// Returns `jmNoError`, or: `jmeTSNullError` for a NULL `pTS`;
/// `jmfNAxesError` for a struct whose `nAxes` is outside 1 to `MAXNAXES`
/// (so also one fresh from `jmAlocTrajectory`); `jmePNullError` for a NULL
/// `p`, `v` or `a`, an empty table (`n_T` below 1), a `dt` that is not
/// positive and finite, a `t_first` that is not finite, or a NULL column;
/// `jmpEvalError` for a `t` that is not finite or a value no double holds
/// (extrapolated too far). Nothing is written on an error.
///
/// # Safety
/// The pointer contract: `pTS` is read, its non-NULL columns hold `n_T`
/// doubles; `p`, `v`, `a` hold `nAxes` doubles each, written.
///
/// ```
/// use jm::ffi::*;
/// let mut ps = std::ptr::null_mut();
/// unsafe { jmAlocTrajectory(&mut ps, ModeArg(jmCalc::jmAlocAndInit as i32)) };
/// let (mut p, mut v, mut a) = ([0.0], [0.0], [0.0]);
/// // A struct with no axes cannot be evaluated.
/// let s = unsafe { jmEvalTrajectory(ps, 0.0, p.as_mut_ptr(), v.as_mut_ptr(), a.as_mut_ptr()) };
/// assert_eq!(s, Status(jmErrorCodes::jmfNAxesError as i32));
/// unsafe { jmFreeTrajectory(&mut ps) };
/// ```
///
/// cbindgen:ptrs-as-arrays=[[p;], [v;], [a;]]
#[no_mangle]
pub unsafe extern "C" fn jmEvalTrajectory(
    pTS: *mut jmPS,
    t: f64,
    p: *mut f64,
    v: *mut f64,
    a: *mut f64,
) -> Status {
    ffi_panic_boundary! {
        let s = try_ref!(pTS, Code::ETSNullError);
        let code = |e: Error| e.code(Entry::Eval);
        Status::from((|| {
            let n = s.axis_count()?;
            if p.is_null() || v.is_null() || a.is_null() {
                return Err(Code::EPNullError);
            }
            let t = crate::table::eval_time(t).map_err(code)?;
            // Every axis shares t_first, dt and n_T: locate once.
            // SAFETY: columns hold n_T doubles (the pointer contract).
            let place = unsafe { s.table(0) }?.locate(t);
            let mut out = [crate::table::Pva::default(); crate::problem::MAX_AXES];
            for (i, o) in out.iter_mut().enumerate().take(n) {
                // SAFETY: columns hold n_T doubles (the pointer contract).
                *o = unsafe { s.table(i) }?.at(place);
            }
            // Extrapolated far enough, the motion leaves the doubles: no
            // value is written then.
            for o in &out[..n] {
                o.representable(t).map_err(code)?;
            }
            for (i, e) in out[..n].iter().enumerate() {
                // SAFETY: outputs are non-NULL (checked) and hold nAxes
                // doubles (the pointer contract).
                unsafe {
                    *p.add(i) = e.p;
                    *v.add(i) = e.v;
                    *a.add(i) = e.a;
                }
            }
            Ok(())
        })())
    }
}

/// Frees a trajectory and sets *pTS to NULL (memo sec. 2.2).
///
/// Frees the columns `pP[i]`, `pV[i]`, `pA[i]` of the axes `i < nAxes`
/// (NULL columns are skipped) and the struct itself, with `free`, then sets
/// `*pTS` to NULL. This is the one way to free a struct the library hands
/// out (from `jmCalcTrajectory`, `jmStateTrajectory`,
/// `jmPosicastTrajectory`, `jmShapedTrajectory`, `jmLimitedTrajectory` or
/// `jmAlocTrajectory`); free each once. A struct with `nAxes` 0 (fresh
/// from `jmAlocTrajectory`) has only itself freed. The peak jerks
/// `jmLimitedTrajectory` recorded for a struct are dropped with it.
///
/// Returns `jmNoError`, or: `jmfTSNullError` for a NULL `pTS` or `*pTS`;
/// `jmfNAxesError` for a struct whose `nAxes` is negative or above
/// `MAXNAXES`. On an error nothing is freed and `*pTS` is left as it was.
///
/// # Safety
/// The pointer contract: `*pTS` is NULL or a struct made by this library
/// (or one whose non-NULL columns and itself came from `malloc`), not used
/// afterwards.
///
/// ```
/// use jm::ffi::*;
/// let mut ps = std::ptr::null_mut();
/// unsafe { jmAlocTrajectory(&mut ps, ModeArg(jmCalc::jmAlocAndInit as i32)) };
/// assert_eq!(unsafe { jmFreeTrajectory(&mut ps) }, Status::OK);
/// assert!(ps.is_null());
/// assert_eq!(unsafe { jmFreeTrajectory(&mut ps) }, Status(jmErrorCodes::jmfTSNullError as i32));
/// ```
#[no_mangle]
pub unsafe extern "C" fn jmFreeTrajectory(pTS: *mut *mut jmPS) -> Status {
    ffi_panic_boundary! {
        let slot = try_mut!(pTS, Code::FTSNullError);
        let s = try_ref!(*slot, Code::FTSNullError);
        // 0 is a struct fresh from jmAlocTrajectory: it has no columns.
        let Some(n) = usize::try_from(s.nAxes).ok().filter(|n| *n <= MAXNAXES) else {
            return Code::FNAxesError.into();
        };
        // A struct of jmLimitedTrajectory's has its peak jerks recorded:
        // dropped with it (a later struct at the same address has none).
        peaks::forget(*slot);
        // SAFETY: the struct is ours per the contract, and is dropped from the
        // caller's pointer right after.
        unsafe { release(*slot, n) };
        *slot = ptr::null_mut();
        Status::OK
    }
}

/// Prints a trajectory through the caller's FILE * (memo sec. 2.3).
///
/// Writes text to `fp`: a title line with the label `string`, the header
/// (`nAxes`, `n_T`, `dt`, `t_first`, `t1`, `t2`, `t3`), each axis's values
/// (`slowest`, `v0`, `pf`, `vf`, `af`, `x`, `y`, `a1`, `v2`, `a3`), then one
/// line per table row, `j`, its time and each axis's P, V and A: the
/// extrapolated state one step before the start (row -1), the rows that
/// `k_rows` selects, and the state at the end (row `n_T`). `k_rows` 0 or 1
/// selects every row; a negative `k_rows` the rows `j` that are multiples
/// of `|k_rows|` (the memo's demonstration passes `-1/dt` for one row a
/// second); a positive one the first and the last `k_rows` rows; the last
/// row is always printed. `string` is the caller's label, NULL for none,
/// only read (`const`: a string literal may be passed, in C++ too); at
/// most 40 characters of it are printed. The stream is flushed
/// (`fflush`), not closed; the struct is only read.
///
/// Returns `jmNoError`, or: `jmeTSNullError` for a NULL `pPS`;
/// `jmfNAxesError` for a struct whose `nAxes` is outside 1 to `MAXNAXES`;
/// `jmePNullError` for an empty table (`n_T` below 1), a `dt` that is not
/// positive and finite, a `t_first` that is not finite, or a NULL column;
/// `jmFailed` for a NULL `fp`. Nothing is printed after these. A write or
/// flush that fails is `jmFailed` too; what was written before stays
/// written.
///
/// # Safety
/// The pointer contract: `fp` is NULL or an open stream; `pPS` as for
/// `jmEvalTrajectory`; at most 40 bytes of `string` are read.
///
/// ```
/// use jm::ffi::*;
/// let s = unsafe { jmPrintTrajectory(std::ptr::null_mut(), std::ptr::null_mut(), c"label".as_ptr(), 0) };
/// assert_eq!(s, Status(jmErrorCodes::jmeTSNullError as i32));
/// ```
///
/// cbindgen:ptrs-as-arrays=[[string;]]
#[no_mangle]
pub unsafe extern "C" fn jmPrintTrajectory(
    fp: *mut libc::FILE,
    pPS: *mut jmPS,
    string: *const c_char,
    k_rows: c_int,
) -> Status {
    ffi_panic_boundary! {
        let s = try_ref!(pPS, Code::ETSNullError);
        Status::from((|| {
            let n = s.axis_count()?;
            let mut axes = Vec::with_capacity(n);
            for i in 0..n {
                // SAFETY: columns hold n_T doubles, per the contract.
                axes.push((s.axis_header(i), unsafe { s.table(i) }?));
            }
            let header = s.header();
            // SAFETY: string is NULL or NUL-terminated; at most 40 bytes read.
            let label = unsafe { label(string) };
            if fp.is_null() {
                return Err(Code::Failed);
            }
            // Streamed through a 64 KiB buffer: constant memory for any
            // table size; a failed write is jmFailed.
            let mut out = std::io::BufWriter::with_capacity(1 << 16, CFile(fp));
            let rows = crate::print::Rows::from_k_rows(k_rows);
            crate::print::write(&mut out, &label, &header, &axes, rows)
                .and_then(|()| std::io::Write::flush(&mut out))
                .map_err(|_| Code::Failed)
        })())
    }
}

/// A C stream as a [`std::io::Write`]: `fwrite` each buffer; a short
/// write is an error. Flushing is `fflush`, so that a write the stream
/// only buffered (a full disk is found when the buffer goes out) is
/// reported too; it does not reorder the caller's own output on the stream.
struct CFile(*mut libc::FILE);

impl std::io::Write for CFile {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        // SAFETY: the stream is open (jmPrintTrajectory's contract) and buf
        // is a valid slice of buf.len() bytes.
        let n = unsafe { libc::fwrite(buf.as_ptr().cast(), 1, buf.len(), self.0) };
        if n == buf.len() {
            Ok(n)
        } else {
            Err(std::io::Error::other("fwrite wrote less than asked"))
        }
    }

    fn flush(&mut self) -> std::io::Result<()> {
        // SAFETY: the stream is open (jmPrintTrajectory's contract).
        if unsafe { libc::fflush(self.0) } == 0 {
            Ok(())
        } else {
            Err(std::io::Error::other("fflush failed"))
        }
    }
}

/// Reads a label of at most 40 bytes.
///
/// # Safety
/// `s` is NULL or points to a NUL-terminated string or at least 40 bytes.
unsafe fn label(s: *const c_char) -> String {
    if s.is_null() {
        return String::new();
    }
    let max = crate::print::MAX_LABEL;
    let mut bytes = Vec::with_capacity(max);
    for i in 0..max {
        // SAFETY: reading stops at the NUL or after 40 bytes, per the contract.
        let b = unsafe { *s.add(i) } as u8;
        if b == 0 {
            break;
        }
        bytes.push(b);
    }
    String::from_utf8_lossy(&bytes).into_owned()
}

/// The library's version, "MAJOR.MINOR.PATCH" (a static string).
///
/// The header's `JM_VERSION_MAJOR`/`MINOR`/`PATCH` give the version a
/// program was compiled against; this gives the one it runs with. The
/// string belongs to the library: do not modify or free it.
///
/// # Safety
/// None: the result is a static NUL-terminated string, never NULL.
///
/// ```
/// let v = unsafe { std::ffi::CStr::from_ptr(jm::ffi::jmVersion()) };
/// assert_eq!(v.to_str().unwrap(), env!("CARGO_PKG_VERSION"));
/// ```
#[no_mangle]
pub extern "C" fn jmVersion() -> *const c_char {
    ffi_panic_boundary! {
        const V: &std::ffi::CStr = match std::ffi::CStr::from_bytes_with_nul(
            concat!(env!("CARGO_PKG_VERSION"), "\0").as_bytes(),
        ) {
            Ok(v) => v,
            Err(_) => c"",
        };
        V.as_ptr()
    }
}

/// Copies the message for an error code into string (memo appendix A).
///
/// Writes the message of `error` (the memo's text, Steps 41-45) into the
/// caller's buffer `string` as a NUL-terminated string of at most
/// `JM_MAX_ERROR_MSG_LENGTH` bytes with the NUL (a longer one is cut).
/// Any number is accepted: one that is no code reads
/// `unrecognized error number N`.
///
/// Returns `jmNoError`, or `jmFailed` for a NULL `string` (nothing is
/// written then).
///
/// # Safety
/// The pointer contract: `string` holds `JM_MAX_ERROR_MSG_LENGTH` bytes,
/// written.
///
/// ```
/// use jm::ffi::*;
/// let mut buf = [0 as std::os::raw::c_char; JM_MAX_ERROR_MSG_LENGTH];
/// unsafe { jmStrError(Status(10), buf.as_mut_ptr()) };
/// let msg = unsafe { std::ffi::CStr::from_ptr(buf.as_ptr()) };
/// assert_eq!(msg.to_str().unwrap(), "dt is less than zero");
/// ```
///
/// cbindgen:ptrs-as-arrays=[[string;]]
#[no_mangle]
pub unsafe extern "C" fn jmStrError(error: Status, string: *mut c_char) -> Status {
    ffi_panic_boundary! {
        if string.is_null() {
            return Code::Failed.into();
        }
        let msg = Code::describe(error.0);
        let bytes = &msg.as_bytes()[..msg.len().min(JM_MAX_ERROR_MSG_LENGTH - 1)];
        // SAFETY: string holds JM_MAX_ERROR_MSG_LENGTH bytes; we write at most
        // that many, the NUL included.
        unsafe {
            ptr::copy_nonoverlapping(bytes.as_ptr().cast::<c_char>(), string, bytes.len());
            *string.add(bytes.len()) = 0;
        }
        Status::OK
    }
}

/// Prints "string: message" for an error code on stderr, like perror.
///
/// Writes one line to the C library's `stderr`: `string`, a colon, a space
/// and the message `jmStrError` gives for `error`, or the message alone
/// when `string` is NULL or empty. `string` is only read (`const`: a
/// string literal may be passed, in C++ too). Any number is accepted.
/// Returns `jmNoError` (a failed write is not reported).
///
/// # Safety
/// The pointer contract: `string` is NULL or NUL-terminated.
///
/// ```
/// use jm::ffi::*;
/// assert_eq!(unsafe { jmPerror(Status(1), c"demo".as_ptr()) }, Status::OK);
/// ```
///
/// cbindgen:ptrs-as-arrays=[[string;]]
#[no_mangle]
pub unsafe extern "C" fn jmPerror(error: Status, string: *const c_char) -> Status {
    ffi_panic_boundary! {
        let msg = Code::describe(error.0);
        let prefix = if string.is_null() {
            String::new()
        } else {
            // SAFETY: non-NULL and NUL-terminated, per the contract.
            unsafe { CStr::from_ptr(string) }
                .to_string_lossy()
                .into_owned()
        };
        let line = if prefix.is_empty() {
            format!("{msg}\n")
        } else {
            format!("{prefix}: {msg}\n")
        };
        // Through C's own `stderr` stream, so the line lands in order with
        // the caller's fprintf(stderr, ...) even when stderr is buffered.
        // SAFETY: `stderr` is the C library's stream, valid for the life of
        // the process; line is a valid buffer.
        unsafe { libc::fwrite(line.as_ptr().cast(), 1, line.len(), c_stderr()) };
        Status::OK
    }
}

/// C's `stderr` stream.
///
/// # Safety
/// Reads the C library's global; valid once the C runtime is initialised.
unsafe fn c_stderr() -> *mut libc::FILE {
    #[cfg(target_os = "macos")]
    extern "C" {
        #[link_name = "__stderrp"]
        static STDERR: *mut libc::FILE;
    }
    #[cfg(not(target_os = "macos"))]
    extern "C" {
        #[link_name = "stderr"]
        static STDERR: *mut libc::FILE;
    }
    // SAFETY: per this function's contract.
    unsafe { STDERR }
}

/// Allocates or initialises a trajectory struct (private in the original).
///
/// A private function of the memo's package (sec. 2.2), exported for
/// legacy code. With `jmAlocAndInit` it allocates a new struct, empty
/// (every number 0, `nAxes` 0, every column NULL), and stores it in
/// `*pTS`; the old value of `*pTS` is overwritten, not freed. The struct
/// is the caller's, freed only by `jmFreeTrajectory`. With `jmInitOnly` it
/// empties the struct `*pTS` points to, in place; columns it held are not
/// freed (free them first, or they leak). An empty struct holds no
/// trajectory: `jmEvalTrajectory` and `jmPrintTrajectory` refuse it.
///
/// Returns `jmNoError`, or: `jmaUnrecModeError` for a `mode` other than
/// `jmAlocAndInit` and `jmInitOnly`; `jmaPSAlocError` for a NULL `pTS`,
/// for `jmInitOnly` with a NULL `*pTS`, or when no memory can be had.
/// Nothing is written on an error.
///
/// # Safety
/// The pointer contract; with `jmInitOnly`, `*pTS` is NULL or a struct,
/// written (its old columns are not freed).
///
/// ```
/// use jm::ffi::*;
/// let mut ps = std::ptr::null_mut();
/// assert_eq!(unsafe { jmAlocTrajectory(&mut ps, ModeArg(jmCalc::jmFastest as i32)) },
///            Status(jmErrorCodes::jmaUnrecModeError as i32));
/// assert_eq!(unsafe { jmAlocTrajectory(&mut ps, ModeArg(jmCalc::jmAlocAndInit as i32)) }, Status::OK);
/// assert_eq!(unsafe { (*ps).nAxes }, 0);
/// unsafe { jmFreeTrajectory(&mut ps) };
/// ```
#[no_mangle]
pub unsafe extern "C" fn jmAlocTrajectory(pTS: *mut *mut jmPS, mode: ModeArg) -> Status {
    ffi_panic_boundary! {
        let mode = match AlocMode::try_from(mode) {
            Ok(m) => m,
            Err(e) => return e.into(),
        };
        let slot = try_mut!(pTS, Code::APSAlocError);
        match mode {
            AlocMode::AlocAndInit => {
                // SAFETY: calloc has no preconditions.
                let ps = unsafe { libc::calloc(1, std::mem::size_of::<jmPS>()) }.cast::<jmPS>();
                if ps.is_null() {
                    return Code::APSAlocError.into();
                }
                // SAFETY: a fresh allocation of one jmPS.
                unsafe { ps.write(jmPS::EMPTY) };
                *slot = ps;
            }
            AlocMode::InitOnly => {
                if slot.is_null() {
                    return Code::APSAlocError.into();
                }
                // SAFETY: *pTS is a writable struct, per the contract.
                unsafe { slot.write(jmPS::EMPTY) };
            }
        }
        Status::OK
    }
}

#[cfg(test)]
mod header {
    /// `committed` (in include/) is what cbindgen generates now (build.rs
    /// writes the fresh one to OUT_DIR).
    fn assert_current(name: &str, generated: &str, committed: &str) {
        assert!(
            generated == committed,
            "include/{name} is stale: regenerate it with `JM_UPDATE_HEADERS=1 cargo build --features capi` and commit it"
        );
    }

    #[test]
    fn committed_headers_are_current() {
        assert_current(
            "jmInclude.h",
            include_str!(concat!(env!("OUT_DIR"), "/jmInclude.h")),
            include_str!("../../include/jmInclude.h"),
        );
        assert_current(
            "hirdls.h",
            include_str!(concat!(env!("OUT_DIR"), "/hirdls.h")),
            include_str!("../../include/hirdls.h"),
        );
        assert_current(
            "jmShaper.h",
            include_str!(concat!(env!("OUT_DIR"), "/jmShaper.h")),
            include_str!("../../include/jmShaper.h"),
        );
        assert_current(
            "jmOnline.h",
            include_str!(concat!(env!("OUT_DIR"), "/jmOnline.h")),
            include_str!("../../include/jmOnline.h"),
        );
        assert_current(
            "jmLimited.h",
            include_str!(concat!(env!("OUT_DIR"), "/jmLimited.h")),
            include_str!("../../include/jmLimited.h"),
        );
    }

    /// The header's `enum jmErrorCodes` lists exactly the codes of
    /// `crate::Code`, in order (the numbers' one source of truth).
    #[test]
    fn header_error_codes_match_the_error_type() {
        let h = include_str!("../../include/jmInclude.h");
        let start = h.find("enum jmErrorCodes {").expect("enum in header");
        let body = &h[start..start + h[start..].find("};").unwrap()];
        let names: Vec<&str> = body
            .lines()
            .skip(1)
            .map(|l| l.trim().trim_end_matches(',').trim_end_matches(" = 0"))
            .filter(|l| !l.is_empty())
            .collect();
        let expect: Vec<&str> = crate::Code::ALL.iter().map(|e| e.c_name()).collect();
        assert_eq!(names, expect);
    }
}
