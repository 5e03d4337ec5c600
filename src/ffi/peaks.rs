//! Where the peak jerks of `jmLimitedTrajectory`'s structs live: a record
//! beside the structs, keyed by the struct's address, that
//! `jmPeakJerk` reads and `jmFreeTrajectory` drops.
//!
//! Why a record and not the struct: the legacy `struct jmPS` has no spare
//! byte (its ints fill the first 32 bytes exactly, then doubles and
//! pointers), so nothing inside a struct can say whether more memory
//! follows it. An extension allocated after the struct would be sound to
//! read only for structs known to have one, and a struct the caller filled
//! in (or one of the legacy generators) would be read past its end, which
//! is undefined. Nor can the peak jerks be recomputed from the struct:
//! `t1`, `t2`, `t3` are the slowest axis's only, and a lead-in's blends or
//! a jerk-limited plan's regions are in no field. The record answers for
//! every struct: one it holds, or none.
//!
//! Each entry also keeps the struct's fingerprint when it was made
//! (`nAxes`, `n_T`, `dt` and the addresses of its columns): a struct that
//! no longer matches it (emptied by `jmAlocTrajectory`'s `jmInitOnly`, or
//! given other columns) has no recorded peak jerks. `jmFreeTrajectory`
//! drops the entry before it frees the struct, so a later struct at the
//! same address is not taken for it; the map's memory is returned once it
//! is empty, so a program that frees its structs holds nothing at exit.

use super::types::{jmPS, MAXNAXES};
use crate::pipeline::Built;
use std::collections::HashMap;
use std::os::raw::c_int;
use std::sync::{Mutex, MutexGuard, PoisonError};

/// What identifies a struct as the one recorded: its header and the
/// addresses of its columns (which it owns, so no other live struct has
/// them).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct Fingerprint {
    n_axes: c_int,
    n_t: c_int,
    dt: u64,
    cols: [[usize; 3]; MAXNAXES],
}

impl Fingerprint {
    fn of(s: &jmPS) -> Fingerprint {
        let mut cols = [[0; 3]; MAXNAXES];
        for (i, c) in cols.iter_mut().enumerate() {
            *c = [s.pP[i] as usize, s.pV[i] as usize, s.pA[i] as usize];
        }
        Fingerprint {
            n_axes: s.nAxes,
            n_t: s.n_T,
            dt: s.dt.to_bits(),
            cols,
        }
    }
}

/// One struct's entry: its fingerprint and each axis's peak |jerk|.
#[derive(Debug, Clone, Copy)]
struct Entry {
    fingerprint: Fingerprint,
    peak_jerk: [f64; MAXNAXES],
}

/// The record, by struct address; `None` while it is empty (so it holds
/// no memory then).
static RECORD: Mutex<Option<HashMap<usize, Entry>>> = Mutex::new(None);

/// The record, locked. A panic never happens while it is held (nothing
/// in these functions panics), so a poisoned lock still guards a whole
/// map: it is taken as it is.
fn locked() -> MutexGuard<'static, Option<HashMap<usize, Entry>>> {
    RECORD.lock().unwrap_or_else(PoisonError::into_inner)
}

/// Records the peak jerks of `built` for `ps`, the struct just made from
/// it; `Err` if the record has no room for it (then nothing is recorded).
pub(crate) fn record(ps: *const jmPS, built: &Built) -> Result<(), ()> {
    // SAFETY: ps is the struct the caller just made, valid and not shared.
    let Some(s) = (unsafe { ps.as_ref() }) else {
        return Err(());
    };
    let mut peak_jerk = [0.; MAXNAXES];
    for (p, a) in peak_jerk.iter_mut().zip(built.axes.iter()) {
        *p = a.peak_jerk;
    }
    let entry = Entry {
        fingerprint: Fingerprint::of(s),
        peak_jerk,
    };
    let mut guard = locked();
    let map = guard.get_or_insert_with(HashMap::new);
    map.try_reserve(1).map_err(|_| ())?;
    map.insert(ps as usize, entry);
    Ok(())
}

/// Drops the entry of `ps`, if it has one.
pub(crate) fn forget(ps: *const jmPS) {
    let mut guard = locked();
    if let Some(map) = guard.as_mut() {
        map.remove(&(ps as usize));
        if map.is_empty() {
            *guard = None;
        }
    }
}

/// Axis `axis`'s recorded peak jerk of the struct `s` at `ps`: `None` if
/// it has no entry, or no longer matches its entry.
pub(crate) fn peak_jerk(ps: *const jmPS, s: &jmPS, axis: usize) -> Option<f64> {
    let guard = locked();
    let entry = guard.as_ref()?.get(&(ps as usize))?;
    if entry.fingerprint != Fingerprint::of(s) {
        return None;
    }
    entry.peak_jerk.get(axis).copied()
}
