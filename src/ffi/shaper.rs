//! The C entry point for input shapers: `jmShapedTrajectory`,
//! declared in its own header, `include/jmShaper.h`, so that `jmInclude.h`
//! stays the 1999 one. It checks and reads the shaper arrays, then runs
//! the same body as `jmCalcTrajectory` and returns the same `struct jmPS`.

use super::boundary::ffi_panic_boundary;
use super::types::{jmPS, FunctArg, ModeArg, Status, MAXNAXES};
use super::{generate, Inputs};
use crate::shaper::{Design, Mode, Shaper, DEFAULT_VTOL};
use crate::{Code, Entry};
use std::os::raw::c_int;

/// The most modes one axis may cancel (its shapers are convolved).
///
/// ```
/// assert_eq!(jm::ffi::shaper::JM_MAX_MODES, 4);
/// ```
pub const JM_MAX_MODES: usize = 4;

// The header needs the number itself; it is the library's cap.
const _: () = assert!(JM_MAX_MODES == crate::shaper::MAX_MODES);

/// The input shapers `jmShapedTrajectory` takes, values 0..9.
///
/// Each is a train of impulses that cancels a resonant mode of a given
/// period and damping; the move is convolved with it, which lengthens it
/// by the shaper's duration.
///
/// ```
/// assert_eq!(jm::ffi::shaper::jmShaperId::jmsPosicast as i32, 7);
/// ```
#[repr(C)]
#[allow(non_camel_case_types)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum jmShaperId {
    /// Zero vibration: two impulses.
    jmsZV = 0,
    /// Zero vibration and derivative: three impulses.
    jmsZVD = 1,
    /// Zero vibration and two derivatives: four impulses.
    jmsZVDD = 2,
    /// Modified ZV: three impulses over 0.75 damped periods.
    jmsMZV = 3,
    /// Extra insensitive (vibration vtol at the mode).
    jmsEI = 4,
    /// Two-hump EI.
    jms2HumpEI = 5,
    /// Three-hump EI.
    jms3HumpEI = 6,
    /// The memo's half-cycle Posicast.
    jmsPosicast = 7,
    /// Smith's quarter-cycle Posicast (a negative middle impulse).
    jmsPosicastQuarter = 8,
    /// Double-cycle Posicast (von Hoerner's even-cycle move as a shaper):
    /// seven impulses over 1.5 damped periods.
    jmsPosicastDouble = 9,
}

/// A shaper id as it arrives (any `int`); out of range is
/// `jmpUnrecShapeError`.
fn design(id: c_int, vtol: f64) -> Result<Design, Code> {
    usize::try_from(id)
        .ok()
        .and_then(|i| Design::ALL.get(i).copied())
        .map(|d| d.with_vtol(vtol))
        .ok_or(Code::PUnrecShapeError)
}

/// Each axis's shaper from the C arrays (their conversion is this layer's:
/// the Rust API takes shapers as a type, so their codes are C-only).
///
/// # Safety
/// The pointer contract; `n_modes` holds `n` ints; `shaper`, `period`,
/// `zeta` hold the sum of them (or are NULL when it is 0).
unsafe fn shapers(
    n: usize,
    n_modes: *const c_int,
    (shaper, period, zeta): (*const c_int, *const f64, *const f64),
    vtol: f64,
) -> Result<Vec<Option<Shaper>>, Code> {
    if n_modes.is_null() {
        return Err(Code::PNAxesError);
    }
    // SAFETY: n_modes holds n ints, per the contract.
    let counts = unsafe { std::slice::from_raw_parts(n_modes, n) };
    let counts: Vec<usize> = counts
        .iter()
        .map(|&k| usize::try_from(k).ok().filter(|k| *k <= JM_MAX_MODES))
        .collect::<Option<_>>()
        .ok_or(Code::PUnrecShapeError)?;
    let total: usize = counts.iter().sum();
    if total > 0 && (shaper.is_null() || period.is_null() || zeta.is_null()) {
        return Err(Code::PNAxesError);
    }
    let vtol = if vtol == 0. { DEFAULT_VTOL } else { vtol };
    if !(vtol > 0. && vtol < 1.) {
        return Err(Code::Failed);
    }
    let mut next = 0;
    counts
        .iter()
        .map(|&k| {
            let mut out: Option<Shaper> = None;
            for j in next..next + k {
                // SAFETY: j < total; the arrays hold total entries.
                let (id, p, z) = unsafe { (*shaper.add(j), *period.add(j), *zeta.add(j)) };
                let d = design(id, vtol)?;
                if !(p > 0. && p.is_finite()) {
                    return Err(Code::PNegP0Error);
                }
                if !(0. ..1.).contains(&z) {
                    return Err(Code::PNegZetaError);
                }
                let s = Shaper::design(d, Mode { period: p, zeta: z }).map_err(|_| Code::Failed)?;
                out = Some(match out {
                    Some(o) => o.convolve(&s),
                    None => s,
                });
            }
            next += k;
            Ok(out)
        })
        .collect()
}

/// Computes a trajectory whose axes are input-shaped.
///
/// The arguments before `nModes` are `jmCalcTrajectory`'s: `mode`
/// (`jmFastest`, `jmFastestTime` or `jmSpecifyTime`), `funct`, the table
/// step `dt` (s), `nAxes` (1 to `MAXNAXES`), the arrays `p0`, `v0`, `pf`,
/// `vf`, `af`, `v_max`, `a_max` of `nAxes` values each, the targets' time
/// `tf` (s). Axis `i` cancels `nModes[i]` modes (0: none, at most
/// `JM_MAX_MODES`). `shaper[]` (an `enum jmShaperId` value), `period[]`
/// (the mode's undamped period, s, positive and finite) and `zeta[]` (its
/// damping ratio, 0 <= zeta < 1) hold one entry per mode, axis 0's modes
/// first, then axis 1's, and so on: `nModes[0] + ... + nModes[nAxes-1]`
/// entries each. The shapers of one axis are convolved. `vtol` is the
/// tolerated vibration of the EI designs at their mode, 0 < vtol < 1, or
/// 0 for the default 5% (0.05); the other designs ignore it.
///
/// On success `*timeInterval` is the total time (s; an input for
/// `jmSpecifyTime`) and `*pTS` a new trajectory (NULL for `jmFastestTime`),
/// owned by the caller and freed only by `jmFreeTrajectory`. `*pTS` need
/// not be NULL on entry: as for `jmCalcTrajectory`, its old value is never
/// read or freed, only overwritten on success. On an error `*pTS` is left
/// as it was and nothing is allocated.
///
/// Returns `jmNoError`, or the codes of `jmPosicastTrajectory` (`jmp...`,
/// e.g. `jmpNAxesError` for `nAxes` out of range or a NULL array), and:
/// `jmpUnrecShapeError` for an unknown shaper id or a mode count out of
/// range; `jmpNegP0Error` for a period that is not positive and finite;
/// `jmpNegZetaError` for a damping ratio outside 0..1; `jmFailed` for a
/// `vtol` outside 0..1 or where no design exists at that damping.
///
/// # Safety
/// As `jmCalcTrajectory` (the pointer contract); `nModes` holds `nAxes`
/// ints and `shaper`, `period`, `zeta` hold `sum(nModes)` values each (NULL
/// if that is 0).
///
/// ```
/// use jm::ffi::{shaper::*, *};
/// let (mut p0, mut v0, mut pf, mut vf, mut af) = ([0.0], [0.0], [1.0], [0.0], [0.0]);
/// let (mut v_max, mut a_max, mut t) = ([0.67], [0.2], 0.0);
/// let (mut n, mut id, mut period, mut zeta) = ([1], [jmShaperId::jmsZVD as i32], [1.0], [0.0]);
/// let mut ps = std::ptr::null_mut();
/// let s = unsafe {
///     jmShapedTrajectory(ModeArg(jmCalc::jmFastest as i32), FunctArg(0), 0.01, 1,
///         p0.as_mut_ptr(), v0.as_mut_ptr(), pf.as_mut_ptr(), vf.as_mut_ptr(), af.as_mut_ptr(), 0.0,
///         v_max.as_mut_ptr(), a_max.as_mut_ptr(), n.as_mut_ptr(), id.as_mut_ptr(),
///         period.as_mut_ptr(), zeta.as_mut_ptr(), 0.0, &mut t, &mut ps)
/// };
/// assert_eq!(s, Status::OK);
/// assert!((t - 5.48).abs() < 1e-9); // the plain 4.48 s and ZVD's 1 s
/// assert_eq!(unsafe { jmFreeTrajectory(&mut ps) }, Status::OK);
/// ```
///
/// cbindgen:ptrs-as-arrays=[[p0;], [v0;], [pf;], [vf;], [af;], [v_max;], [a_max;], [nModes;], [shaper;], [period;], [zeta;]]
#[no_mangle]
#[allow(non_snake_case)]
pub unsafe extern "C" fn jmShapedTrajectory(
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
    nModes: *mut c_int,
    shaper: *mut c_int,
    period: *mut f64,
    zeta: *mut f64,
    vtol: f64,
    timeInterval: *mut f64,
    pTS: *mut *mut jmPS,
) -> Status {
    ffi_panic_boundary! {
        let n = match usize::try_from(nAxes) {
            Ok(n) if (1..=MAXNAXES).contains(&n) => n,
            _ => return Code::PNAxesError.into(),
        };
        let arrays = (shaper.cast_const(), period.cast_const(), zeta.cast_const());
        // SAFETY: forwarded from this function's contract.
        let shapers = match unsafe { shapers(n, nModes, arrays, vtol) } {
            Ok(s) => s,
            Err(e) => return e.into(),
        };
        let inputs = Inputs::new([p0, v0, pf, vf, af, v_max, a_max], None);
        let out = (timeInterval, pTS);
        // SAFETY: forwarded from this function's contract.
        Status::from(unsafe {
            generate(Entry::Shaped, (mode, funct), (dt, nAxes, tf), inputs, out, &shapers)
        })
    }
}

#[cfg(test)]
mod tests {
    use super::super::types::{jmCalc, jmErrorCodes};
    use super::*;

    /// Every code is the entry point's family, `jmp…`, as documented: axis
    /// 1's too, and with no axis shaped (`nModes` all 0).
    #[test]
    fn every_axis_has_posicast_codes() {
        let (mut p0, mut v0, mut pf, mut vf, mut af) =
            ([0.0; 2], [0.0; 2], [1.0; 2], [0.0; 2], [0.0; 2]);
        let (mut v_max, mut a_max, mut t) = ([0.67, 0.0], [0.2; 2], 0.0);
        let mut n_modes = [0, 0];
        let mut ps = std::ptr::null_mut();
        // SAFETY: every array holds 2 values; no modes, so the shaper
        // arrays may be NULL; t and ps are valid outputs.
        let s = unsafe {
            jmShapedTrajectory(
                ModeArg(jmCalc::jmFastest as i32),
                FunctArg(0),
                0.1,
                2,
                p0.as_mut_ptr(),
                v0.as_mut_ptr(),
                pf.as_mut_ptr(),
                vf.as_mut_ptr(),
                af.as_mut_ptr(),
                0.0,
                v_max.as_mut_ptr(),
                a_max.as_mut_ptr(),
                n_modes.as_mut_ptr(),
                std::ptr::null_mut(),
                std::ptr::null_mut(),
                std::ptr::null_mut(),
                0.0,
                &mut t,
                &mut ps,
            )
        };
        assert_eq!(s, Status(jmErrorCodes::jmpNegVmaxError as i32));
        assert!(ps.is_null());
    }
}
