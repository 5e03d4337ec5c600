//! The online planner's C entry points, declared in their own header,
//! `include/jmOnline.h`: a handle (`struct jmOnline`, opaque to C) over
//! the core's [`Online`], made by `jmOnlineNew`, stepped once a control
//! cycle by `jmOnlineUpdate` and freed by `jmOnlineFree`.
//!
//! As everywhere in the C layer, each function only checks its pointers,
//! converts its arguments and delegates: the planning and its checks are
//! the core's, and each value error's code is the core error's
//! [`Error::code`] for `jmCalcTrajectory` ([`Entry::Calc`]). Only the NULL
//! pointers and the handle's allocation have codes of their own, the
//! `jmo…` codes after the legacy ones.

use super::boundary::{ffi_panic_boundary, try_mut, try_ref};
use super::types::{FunctArg, Status, MAXNAXES};
use crate::plan::{Limits, Online, State};
use crate::problem::Checks;
use crate::{Code, Entry, Error, Profile};
use std::os::raw::{c_int, c_ulong};
use std::ptr;

/// An online planner: opaque to C, made by `jmOnlineNew` and freed only by
/// `jmOnlineFree`.
///
/// It holds the profile, the control period `dt`, each axis's limits and
/// the current plan; `jmOnlineUpdate` reads and writes it, so one planner
/// is used by one thread at a time (different planners may run at once).
///
/// ```
/// use jm::ffi::online::*;
/// use jm::ffi::*;
/// let (mut v_max, mut a_max) = ([0.67], [0.2]);
/// let mut o: *mut jmOnline = std::ptr::null_mut();
/// let s = unsafe { jmOnlineNew(&mut o, FunctArg(jmFunct::jmTylerB as i32), 0.001, 1, v_max.as_mut_ptr(), a_max.as_mut_ptr()) };
/// assert_eq!(s, Status::OK);
/// assert!(!o.is_null());
/// assert_eq!(unsafe { jmOnlineFree(&mut o) }, Status::OK);
/// ```
#[allow(non_camel_case_types)]
pub struct jmOnline {
    online: Online,
}

// A handle is a real allocation (the Box/global-allocator round trip
// below needs a type of non-zero size).
const _: () = assert!(std::mem::size_of::<jmOnline>() > 0);

/// The value error `e` as `jmCalcTrajectory` reports it.
fn code(e: Error) -> Status {
    e.code(Entry::Calc).into()
}

/// `h` on the heap, as a `Box` would hold it, or `jmoAlocError` where no
/// memory can be had (a `Box::new` would abort the process instead).
fn boxed(h: jmOnline) -> Result<*mut jmOnline, Code> {
    let layout = std::alloc::Layout::new::<jmOnline>();
    // SAFETY: the layout's size is not zero (asserted above).
    let p = unsafe { std::alloc::alloc(layout) }.cast::<jmOnline>();
    if p.is_null() {
        return Err(Code::OAlocError);
    }
    // SAFETY: p is a fresh allocation of jmOnline's own layout.
    unsafe { p.write(h) };
    Ok(p)
}

/// Makes an online planner for a control loop.
///
/// A planner for `nAxes` axes (1 to `MAXNAXES`) with profile `funct` (one
/// of the five of `enum jmFunct`), the control period `dt` (s, positive:
/// the time between two `jmOnlineUpdate` calls) and each axis's limits
/// `v_max[i]` and `a_max[i]` (positive; `nAxes` doubles each, only read).
/// On success `*pOnline` is the new planner, owned by the caller and freed
/// only by `jmOnlineFree`; its old value is overwritten, never freed. This
/// is the one call that allocates: the planner, its list of axes, and
/// each axis's plan history and impulses (2 + 2 `nAxes` heap blocks, all
/// freed by `jmOnlineFree`); on an error nothing is written and nothing
/// stays allocated.
///
/// Returns `jmNoError` or the first fault found, in this order:
/// - `jmoNullError`: a NULL `pOnline`;
/// - `jmcNAxesError`: `nAxes` outside 1 to `MAXNAXES`;
/// - `jmoArrayNullError`: a NULL `v_max` or `a_max`;
/// - `jmcFunctEnumError`: `funct` is not one of the five profiles;
/// - `jmcNegDtError`: `dt` not positive and finite;
/// - `jmcNegVmaxError`, `jmcNegAmaxError`: `v_max[i]` or `a_max[i]` not
///   positive and finite (axis by axis, `v_max` before `a_max`);
/// - `jmFailed`: a `dt` or limit outside the numeric domain (0 or a
///   magnitude from 1e-100 to 1e100);
/// - `jmoAlocError`: no memory for the planner.
///
/// # Safety
/// The pointer contract (`jmInclude.h`): `pOnline` is written; `v_max`
/// and `a_max` hold `nAxes` doubles each.
///
/// ```
/// use jm::ffi::online::*;
/// use jm::ffi::*;
/// let (mut v_max, mut a_max) = ([0.67], [0.0]);
/// let mut o: *mut jmOnline = std::ptr::null_mut();
/// let mut new = |o: &mut *mut jmOnline, funct: i32, n: i32, a_max: &mut [f64]| unsafe {
///     jmOnlineNew(o, FunctArg(funct), 0.001, n, v_max.as_mut_ptr(), a_max.as_mut_ptr())
/// };
/// assert_eq!(new(&mut o, 1, 1, &mut a_max), Status(jmErrorCodes::jmcNegAmaxError as i32));
/// assert_eq!(new(&mut o, 9, 1, &mut a_max), Status(jmErrorCodes::jmcFunctEnumError as i32));
/// assert_eq!(new(&mut o, 1, 7, &mut a_max), Status(jmErrorCodes::jmcNAxesError as i32));
/// assert!(o.is_null()); // nothing written on an error
/// ```
///
/// cbindgen:ptrs-as-arrays=[[v_max;], [a_max;]]
#[no_mangle]
#[allow(non_snake_case)]
pub unsafe extern "C" fn jmOnlineNew(
    pOnline: *mut *mut jmOnline,
    funct: FunctArg,
    dt: f64,
    nAxes: c_int,
    v_max: *mut f64,
    a_max: *mut f64,
) -> Status {
    ffi_panic_boundary! {
        let slot = try_mut!(pOnline, Code::ONullError);
        // The core's axis count check (a negative count is no count from 1
        // to MAXNAXES either).
        let n = usize::try_from(nAxes).unwrap_or(usize::MAX);
        let checks = Checks { entry: Entry::Calc, tyler_c: false, dt, tf: 0., smooth: true };
        if let Err(e) = checks.axis_count(n) {
            return code(e);
        }
        if v_max.is_null() || a_max.is_null() {
            return Code::OArrayNullError.into();
        }
        let profile = match Profile::try_from(funct) {
            Ok(p) => p,
            Err(e) => return code(e),
        };
        let mut limits = [Limits { v_max: 0., a_max: 0. }; MAXNAXES];
        for (i, l) in limits.iter_mut().enumerate().take(n) {
            // SAFETY: both arrays are non-NULL and hold nAxes doubles (the
            // pointer contract), and i < nAxes.
            *l = unsafe {
                Limits {
                    v_max: *v_max.add(i),
                    a_max: *a_max.add(i),
                }
            };
        }
        let online = match Online::new(profile, dt, &limits[..n]) {
            Ok(o) => o,
            Err(e) => return code(e),
        };
        match boxed(jmOnline { online }) {
            Ok(h) => {
                *slot = h;
                Status::OK
            }
            Err(c) => c.into(),
        }
    }
}

/// One control cycle of an online planner: the command one `dt` later.
///
/// `p[i]`, `v[i]`, `a[i]` are axis `i`'s state now (position, velocity,
/// acceleration; in a loop usually the last command), `pf[i]`, `vf[i]`,
/// `af[i]` its target now, which moves on at `vf[i]` and `af[i]` (the
/// memo's moving target); each array holds the planner's `nAxes` doubles.
/// On success `pNext[i]`, `vNext[i]`, `aNext[i]` are the commanded state
/// one `dt` later on the fastest plan from the state to the target (a
/// whole number of steps of `dt`, every axis arriving together, within
/// `v_max` and `a_max`). Given its own previous command as the state and
/// an unchanged target, the planner continues its plan exactly; any other
/// state or target (beyond a relative 1e-9) makes it plan again from that
/// state, acceleration included, so the commands stay continuous in
/// acceleration for the smooth profiles. A state outside the limits is no
/// error: it is braked inside them. Once arrived, the commands stay on the
/// target.
///
/// The outputs may be the input arrays themselves (every input is read
/// before an output is written); otherwise no output overlaps another
/// array. The call takes no heap memory, whether it continues or plans
/// again, and writes the outputs only on success: on an error they and
/// the planner's plan are left as they were, and the next call may go on.
///
/// Returns `jmNoError` or the first fault found, in this order:
/// - `jmoNullError`: a NULL `pOnline`;
/// - `jmoArrayNullError`: any of the nine arrays is NULL;
/// - `jmcVfBigError`: the target's velocity one `dt` on,
///   `|vf[i] + af[i]*dt|`, above `v_max[i]` or not a number;
/// - `jmcAfBigError`: a target acceleration `|af[i]|` above `a_max[i]`
///   (for `jmTylerC`: not below it), or not a number;
/// - `jmFailed`: a state or target value that is not finite or above the
///   numeric domain (one below its smallest magnitude, 1e-100, is taken as
///   0), or no common time within the limits for the axes;
/// - `jmcKbigFailure`: the fastest-time search found no time within its
///   limit (2^30 steps), as for a target that accelerates away until it
///   is faster than `v_max`;
/// - `jmcPAlocError`: a lead-in of more than 2^53 steps (a state far
///   outside the limits for `dt`).
///
/// # Safety
/// The pointer contract (`jmInclude.h`): `pOnline` is a planner from
/// `jmOnlineNew`, not freed, used by no other call meanwhile; the nine
/// arrays hold the planner's `nAxes` doubles each, the three outputs
/// written.
///
/// ```
/// use jm::ffi::online::*;
/// use jm::ffi::*;
/// let (mut v_max, mut a_max) = ([0.67], [0.2]);
/// let mut o: *mut jmOnline = std::ptr::null_mut();
/// unsafe { jmOnlineNew(&mut o, FunctArg(jmFunct::jmTylerB as i32), 0.01, 1, v_max.as_mut_ptr(), a_max.as_mut_ptr()) };
/// let (mut p, mut v, mut a) = ([0.0], [0.0], [0.0]);
/// let (mut pf, mut vf, mut af) = ([1.0], [0.0], [0.0]);
/// for _ in 0..700 {
///     // The state in, the next command out, in the same arrays.
///     let s = unsafe {
///         jmOnlineUpdate(o, p.as_mut_ptr(), v.as_mut_ptr(), a.as_mut_ptr(), pf.as_mut_ptr(),
///             vf.as_mut_ptr(), af.as_mut_ptr(), p.as_mut_ptr(), v.as_mut_ptr(), a.as_mut_ptr())
///     };
///     assert_eq!(s, Status::OK);
/// }
/// assert!((p[0] - 1.0).abs() < 1e-12 && v[0].abs() < 1e-12); // the 6.4 s move is over
/// unsafe { jmOnlineFree(&mut o) };
/// ```
///
/// cbindgen:ptrs-as-arrays=[[p;], [v;], [a;], [pf;], [vf;], [af;], [pNext;], [vNext;], [aNext;]]
#[no_mangle]
#[allow(non_snake_case)]
pub unsafe extern "C" fn jmOnlineUpdate(
    pOnline: *mut jmOnline,
    p: *mut f64,
    v: *mut f64,
    a: *mut f64,
    pf: *mut f64,
    vf: *mut f64,
    af: *mut f64,
    pNext: *mut f64,
    vNext: *mut f64,
    aNext: *mut f64,
) -> Status {
    ffi_panic_boundary! {
        let h = try_mut!(pOnline, Code::ONullError);
        let arrays = [p, v, a, pf, vf, af, pNext, vNext, aNext];
        if arrays.iter().any(|x| x.is_null()) {
            return Code::OArrayNullError.into();
        }
        let n = h.online.n_axes().min(MAXNAXES);
        let mut current = [State::default(); MAXNAXES];
        let mut target = [State::default(); MAXNAXES];
        for i in 0..n {
            // SAFETY: the six inputs are non-NULL and hold nAxes doubles
            // (the pointer contract), i < nAxes; they are read through raw
            // pointers, all before any output is written, so outputs that
            // are the inputs themselves are read first.
            unsafe {
                current[i] = State { p: *p.add(i), v: *v.add(i), a: *a.add(i) };
                target[i] = State { p: *pf.add(i), v: *vf.add(i), a: *af.add(i) };
            }
        }
        let next = match h.online.update(&current[..n], &target[..n]) {
            Ok(next) => next,
            Err(e) => return code(e),
        };
        for (i, s) in next.iter().enumerate().take(n) {
            // SAFETY: the outputs are non-NULL and hold nAxes writable
            // doubles (the pointer contract); every input was read above.
            unsafe {
                *pNext.add(i) = s.p;
                *vNext.add(i) = s.v;
                *aNext.add(i) = s.a;
            }
        }
        Status::OK
    }
}

/// What an online planner has done, for a loop's log or its display.
///
/// On success `*replans` is how many times `jmOnlineUpdate` has planned
/// (counted modulo `ULONG_MAX + 1` where `unsigned long` is narrower than
/// 64 bits), `*duration` the current plan's total time from its start,
/// `*elapsed` the time on that plan of the last command (so
/// `*duration - *elapsed` is how long till the axes arrive, if the target
/// holds still), and `carried[i]` how long axis `i`'s plan first carries
/// on the region of its profile's shape its previous plan was in, rounded
/// up to a whole step: 0 where it was planned from its state alone (the
/// first plan; a state that is not the last command; a coast, a hold or
/// the time past the last plan's end; `jmTylerA` and `jmTylerAC`; a
/// target that moved too far for that, or a plan with the region that
/// failed). Before the first update every value is 0. Only reads the
/// planner.
///
/// Returns `jmNoError`, `jmoNullError` for a NULL `pOnline`, or
/// `jmoArrayNullError` for a NULL output (nothing is written then).
///
/// # Safety
/// The pointer contract (`jmInclude.h`): `pOnline` is a planner from
/// `jmOnlineNew`, not freed, written by no other call meanwhile;
/// `carried` holds the planner's `nAxes` writable doubles.
///
/// ```
/// use jm::ffi::online::*;
/// use jm::ffi::*;
/// let (mut v_max, mut a_max) = ([0.67], [0.2]);
/// let mut o: *mut jmOnline = std::ptr::null_mut();
/// unsafe { jmOnlineNew(&mut o, FunctArg(jmFunct::jmTylerB as i32), 0.1, 1, v_max.as_mut_ptr(), a_max.as_mut_ptr()) };
/// let (mut p, mut v, mut a) = ([0.0], [0.0], [0.0]);
/// let (mut pf, mut vf, mut af) = ([1.0], [0.0], [0.0]);
/// for _ in 0..10 {
///     unsafe {
///         jmOnlineUpdate(o, p.as_mut_ptr(), v.as_mut_ptr(), a.as_mut_ptr(), pf.as_mut_ptr(),
///             vf.as_mut_ptr(), af.as_mut_ptr(), p.as_mut_ptr(), v.as_mut_ptr(), a.as_mut_ptr())
///     };
/// }
/// let (mut replans, mut duration, mut elapsed, mut carried) = (0, 0.0, 0.0, [9.0]);
/// let s = unsafe { jmOnlineInfo(o, &mut replans, &mut duration, &mut elapsed, carried.as_mut_ptr()) };
/// assert_eq!(s, Status::OK);
/// // Planned once, 6.4 s from rest to rest, a second of it done.
/// assert_eq!((replans, carried[0]), (1, 0.0));
/// assert!((duration - 6.4).abs() < 1e-9 && (elapsed - 1.0).abs() < 1e-12);
/// unsafe { jmOnlineFree(&mut o) };
/// ```
///
/// cbindgen:ptrs-as-arrays=[[carried;]]
#[no_mangle]
#[allow(non_snake_case)]
pub unsafe extern "C" fn jmOnlineInfo(
    pOnline: *const jmOnline,
    replans: *mut c_ulong,
    duration: *mut f64,
    elapsed: *mut f64,
    carried: *mut f64,
) -> Status {
    ffi_panic_boundary! {
        let h = try_ref!(pOnline, Code::ONullError);
        if replans.is_null() || duration.is_null() || elapsed.is_null() || carried.is_null() {
            return Code::OArrayNullError.into();
        }
        let o = &h.online;
        // The count as C's unsigned long holds it (the cast wraps where it
        // is narrower, as documented).
        let count = o.replans() as c_ulong;
        // SAFETY: the three scalars are non-NULL and writable (the
        // contract).
        unsafe {
            *replans = count;
            *duration = o.duration();
            *elapsed = o.time();
        }
        for i in 0..o.n_axes().min(MAXNAXES) {
            // SAFETY: carried is non-NULL and holds nAxes writable doubles
            // (the contract), and i < nAxes.
            unsafe { *carried.add(i) = o.carried(i) };
        }
        Status::OK
    }
}

/// Frees an online planner and sets `*pOnline` to NULL.
///
/// Frees the planner `*pOnline` that `jmOnlineNew` made, then sets
/// `*pOnline` to NULL, so that a second `jmOnlineFree` of the same
/// variable is `jmoNullError`, never a double free.
///
/// Returns `jmNoError`, or `jmoNullError` for a NULL `pOnline` or
/// `*pOnline` (nothing is freed then).
///
/// # Safety
/// The pointer contract (`jmInclude.h`): `*pOnline` is NULL or a planner
/// from `jmOnlineNew` not yet freed (through this or any copy of the
/// pointer), not used afterwards.
///
/// ```
/// use jm::ffi::online::*;
/// use jm::ffi::*;
/// let (mut v_max, mut a_max) = ([1.0], [1.0]);
/// let mut o: *mut jmOnline = std::ptr::null_mut();
/// unsafe { jmOnlineNew(&mut o, FunctArg(0), 0.01, 1, v_max.as_mut_ptr(), a_max.as_mut_ptr()) };
/// assert_eq!(unsafe { jmOnlineFree(&mut o) }, Status::OK);
/// assert!(o.is_null());
/// assert_eq!(unsafe { jmOnlineFree(&mut o) }, Status(jmErrorCodes::jmoNullError as i32));
/// assert_eq!(unsafe { jmOnlineFree(std::ptr::null_mut()) }, Status(jmErrorCodes::jmoNullError as i32));
/// ```
#[no_mangle]
#[allow(non_snake_case)]
pub unsafe extern "C" fn jmOnlineFree(pOnline: *mut *mut jmOnline) -> Status {
    ffi_panic_boundary! {
        let slot = try_mut!(pOnline, Code::ONullError);
        if slot.is_null() {
            return Code::ONullError.into();
        }
        // SAFETY: *pOnline is a planner jmOnlineNew made and not yet freed
        // (the contract): an allocation of the global allocator with
        // jmOnline's layout holding a jmOnline, which is what a Box owns.
        drop(unsafe { Box::from_raw(*slot) });
        *slot = ptr::null_mut();
        Status::OK
    }
}

#[cfg(test)]
mod tests {
    use super::super::types::jmErrorCodes;
    use super::*;

    /// A planner of `limits`, TylerB at `dt`.
    fn planner(dt: f64, v_max: &mut [f64], a_max: &mut [f64]) -> *mut jmOnline {
        let mut o = ptr::null_mut();
        // SAFETY: both arrays hold v_max.len() doubles; o is writable.
        let s = unsafe {
            jmOnlineNew(
                &mut o,
                FunctArg(1),
                dt,
                v_max.len() as c_int,
                v_max.as_mut_ptr(),
                a_max.as_mut_ptr(),
            )
        };
        assert_eq!(s, Status::OK);
        o
    }

    /// The C planner's commands, and what `jmOnlineInfo` tells of it, are
    /// the core planner's, bit for bit, over a run whose target jumps (so
    /// through re-plans): the layer only converts.
    #[test]
    fn commands_are_the_core_planners() {
        let (mut v_max, mut a_max) = ([0.67, 0.5], [0.2, 0.3]);
        let o = planner(0.01, &mut v_max, &mut a_max);
        let lim: Vec<Limits> = v_max
            .iter()
            .zip(&a_max)
            .map(|(&v_max, &a_max)| Limits { v_max, a_max })
            .collect();
        let mut core = Online::new(Profile::TylerB, 0.01, &lim).unwrap();
        let (mut p, mut v, mut a) = ([0.0, 1.0], [0.0; 2], [0.0; 2]);
        let mut rust = [State::default(), State::at_rest(1.0)];
        for k in 0..900 {
            let goal = if k < 300 { [1.0, -1.0] } else { [-0.5, 2.0] };
            let (mut pf, mut vf, mut af) = (goal, [0.0; 2], [0.0; 2]);
            let target = [State::at_rest(goal[0]), State::at_rest(goal[1])];
            let next: Vec<State> = core.update(&rust, &target).unwrap().to_vec();
            rust.copy_from_slice(&next);
            // SAFETY: o is a live planner of 2 axes; every array holds 2.
            let s = unsafe {
                jmOnlineUpdate(
                    o,
                    p.as_mut_ptr(),
                    v.as_mut_ptr(),
                    a.as_mut_ptr(),
                    pf.as_mut_ptr(),
                    vf.as_mut_ptr(),
                    af.as_mut_ptr(),
                    p.as_mut_ptr(),
                    v.as_mut_ptr(),
                    a.as_mut_ptr(),
                )
            };
            assert_eq!(s, Status::OK);
            for i in 0..2 {
                assert_eq!((p[i], v[i], a[i]), (rust[i].p, rust[i].v, rust[i].a), "{k}");
            }
            // What it has done, as the core planner tells it.
            let (mut replans, mut duration, mut elapsed, mut carried) = (42, 42., 42., [42.; 2]);
            // SAFETY: o is a live planner of 2 axes; carried holds 2.
            let s = unsafe {
                jmOnlineInfo(
                    o,
                    &mut replans,
                    &mut duration,
                    &mut elapsed,
                    carried.as_mut_ptr(),
                )
            };
            assert_eq!(s, Status::OK);
            // (u64 where c_ulong is, here; the cast is for where it is
            // narrower.)
            #[allow(clippy::unnecessary_cast)]
            let replans = replans as u64;
            assert_eq!(
                (replans, duration, elapsed, carried),
                (
                    core.replans(),
                    core.duration(),
                    core.time(),
                    [core.carried(0), core.carried(1)]
                ),
                "{k}"
            );
        }
        assert!(core.replans() >= 2);
        let mut o = o;
        // SAFETY: o is the live planner made above.
        assert_eq!(unsafe { jmOnlineFree(&mut o) }, Status::OK);
    }

    /// A value error is the core error's jmCalcTrajectory code, and leaves
    /// the outputs unwritten.
    #[test]
    fn value_errors_are_the_cores_codes_and_write_nothing() {
        let (mut v_max, mut a_max) = ([0.67], [0.2]);
        let mut o = planner(0.001, &mut v_max, &mut a_max);
        let (mut p, mut v, mut a) = ([0.0], [0.0], [0.0]);
        let mut out = [[7.0], [8.0], [9.0]];
        for (target, want) in [
            ([1.0, 0.7, 0.0], jmErrorCodes::jmcVfBigError),
            ([1.0, 0.0, 0.3], jmErrorCodes::jmcAfBigError),
            ([f64::NAN, 0.0, 0.0], jmErrorCodes::jmFailed),
            ([1e101, 0.0, 0.0], jmErrorCodes::jmFailed),
        ] {
            let [mut pf, mut vf, mut af] = target.map(|x| [x]);
            let [po, vo, ao] = &mut out;
            // SAFETY: o is a live planner of 1 axis; every array holds 1.
            let s = unsafe {
                jmOnlineUpdate(
                    o,
                    p.as_mut_ptr(),
                    v.as_mut_ptr(),
                    a.as_mut_ptr(),
                    pf.as_mut_ptr(),
                    vf.as_mut_ptr(),
                    af.as_mut_ptr(),
                    po.as_mut_ptr(),
                    vo.as_mut_ptr(),
                    ao.as_mut_ptr(),
                )
            };
            assert_eq!(s, Status(want as i32), "{target:?}");
            assert_eq!(out, [[7.0], [8.0], [9.0]]);
        }
        // SAFETY: o is the live planner made above.
        assert_eq!(unsafe { jmOnlineFree(&mut o) }, Status::OK);
    }
}
