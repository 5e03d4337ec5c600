//! The limited generator's C entry, `jmLimitedTrajectory`, and its
//! accessor `jmPeakJerk`, called from Rust: the times, tables and peak
//! jerks are the Rust API's bit for bit (the layer only converts), each
//! "no limit" value means what the header says, each enum out of range
//! has its code, no input makes a panic cross into C, and the record of
//! peak jerks answers for every struct, across threads.
#![cfg(feature = "capi")]

use jm::ffi::limited::{jmLimitedTrajectory, jmPeakJerk, jmSync, SyncArg};
use jm::ffi::*;
use jm::{Code, Generator, Move, Profile, Sync};
use std::ptr;

/// One call's arguments, per axis; `None` arrays are passed as NULL.
#[derive(Clone)]
struct Call {
    funct: i32,
    dt: f64,
    p0: Vec<f64>,
    v0: Vec<f64>,
    a0: Option<Vec<f64>>,
    pf: Vec<f64>,
    vf: Vec<f64>,
    af: Vec<f64>,
    tf: f64,
    v_max: Vec<f64>,
    a_max: Vec<f64>,
    j_max: Option<Vec<f64>>,
    p_min: Option<Vec<f64>>,
    p_max: Option<Vec<f64>>,
    sync: i32,
}

/// A pointer to `v`'s doubles, or NULL.
fn arr(v: &mut Option<Vec<f64>>) -> *mut f64 {
    v.as_mut().map_or(ptr::null_mut(), |v| v.as_mut_ptr())
}

impl Call {
    /// Rest-to-rest moves from `p0` to `pf`, TylerB, no limits, Time.
    fn rest(p0: &[f64], pf: &[f64], v_max: f64, a_max: f64, dt: f64) -> Call {
        let n = p0.len();
        Call {
            funct: jmFunct::jmTylerB as i32,
            dt,
            p0: p0.to_vec(),
            v0: vec![0.; n],
            a0: None,
            pf: pf.to_vec(),
            vf: vec![0.; n],
            af: vec![0.; n],
            tf: 0.,
            v_max: vec![v_max; n],
            a_max: vec![a_max; n],
            j_max: None,
            p_min: None,
            p_max: None,
            sync: jmSync::jmSyncTime as i32,
        }
    }

    /// `jmLimitedTrajectory` in `mode` with `*time_interval = t` on entry:
    /// the status, the time and the struct after the call.
    fn run(&self, mode: i32, t: f64) -> (Status, f64, *mut jmPS) {
        let mut c = self.clone();
        let n = c.p0.len() as i32;
        let mut t = t;
        let mut ps: *mut jmPS = ptr::null_mut();
        // SAFETY: every non-NULL array holds n doubles; t and ps are
        // writable.
        let s = unsafe {
            jmLimitedTrajectory(
                ModeArg(mode),
                FunctArg(c.funct),
                c.dt,
                n,
                c.p0.as_mut_ptr(),
                c.v0.as_mut_ptr(),
                arr(&mut c.a0),
                c.pf.as_mut_ptr(),
                c.vf.as_mut_ptr(),
                c.af.as_mut_ptr(),
                c.tf,
                c.v_max.as_mut_ptr(),
                c.a_max.as_mut_ptr(),
                arr(&mut c.j_max),
                arr(&mut c.p_min),
                arr(&mut c.p_max),
                SyncArg(c.sync),
                &mut t,
                &mut ps,
            )
        };
        (s, t, ps)
    }

    /// `jmFastest`'s status, time and struct.
    fn fastest(&self) -> (Status, f64, *mut jmPS) {
        self.run(jmCalc::jmFastest as i32, 0.)
    }

    /// The code of `jmFastest` (the struct, if any, freed).
    fn code(&self) -> i32 {
        let (s, _, mut ps) = self.fastest();
        if !ps.is_null() {
            // SAFETY: a struct the call made.
            unsafe { jmFreeTrajectory(&mut ps) };
        }
        s.0
    }

    /// The same request through the Rust API.
    fn generator(&self) -> Generator {
        let profile = Profile::try_from(self.funct).unwrap();
        let sync = match self.sync {
            0 => Sync::Time,
            1 => Sync::Phase,
            _ => Sync::None,
        };
        let mut g = Generator::new(profile, self.dt)
            .target_time(self.tf)
            .sync(sync);
        for i in 0..self.p0.len() {
            let mut m = Move::new(self.p0[i], self.pf[i], self.v_max[i], self.a_max[i])
                .velocities(self.v0[i], self.vf[i])
                .final_accel(self.af[i]);
            if let Some(a0) = &self.a0 {
                m = m.initial_accel(a0[i]);
            }
            if let Some(j) = &self.j_max {
                if j[i] != f64::INFINITY {
                    m = m.jerk_limit(j[i]);
                }
            }
            if let (Some(lo), Some(hi)) = (&self.p_min, &self.p_max) {
                if !(lo[i] == f64::NEG_INFINITY && hi[i] == f64::INFINITY) {
                    m = m.position_limits(lo[i], hi[i]);
                }
            }
            g = g.axis(m);
        }
        g
    }
}

/// The `n_T` rows of axis `i`'s column `col` (0: P, 1: V, 2: A).
///
/// # Safety
/// `ps` is a struct the library made, with more than `i` axes.
unsafe fn column(ps: *mut jmPS, i: usize, col: usize) -> Vec<f64> {
    // SAFETY: per the contract, the column holds n_T doubles.
    unsafe {
        let s = &*ps;
        let c = [s.pP[i], s.pV[i], s.pA[i]][col];
        std::slice::from_raw_parts(c, s.n_T as usize).to_vec()
    }
}

/// `jmPeakJerk` of axis `i`.
fn peak(ps: *mut jmPS, i: i32) -> (Status, f64) {
    let mut j = -1.;
    // SAFETY: ps is a struct the library made; j is writable.
    let s = unsafe { jmPeakJerk(ps, i, &mut j) };
    (s, j)
}

fn free(mut ps: *mut jmPS) {
    // SAFETY: a struct the library made, freed once.
    assert_eq!(unsafe { jmFreeTrajectory(&mut ps) }, Status::OK);
}

/// The C struct's time, header, columns and peak jerks are the Rust
/// trajectory's, bit for bit.
fn assert_same_as_rust(c: &Call) {
    let (s, t, ps) = c.fastest();
    assert_eq!(s, Status::OK);
    let r = c.generator().fastest().unwrap();
    assert_eq!(t.to_bits(), r.duration().to_bits());
    // SAFETY: ps is the struct just made.
    let h = unsafe { &*ps };
    assert_eq!(h.n_T as usize, r.n_t());
    assert_eq!(h.nAxes as usize, r.axes().len());
    for (i, a) in r.axes().iter().enumerate() {
        let cols = [a.positions(), a.velocities(), a.accelerations()];
        for (k, want) in cols.iter().enumerate() {
            // SAFETY: axis i < nAxes.
            let got = unsafe { column(ps, i, k) };
            assert!(
                got.iter()
                    .zip(want.iter())
                    .all(|(x, y)| x.to_bits() == y.to_bits()),
                "axis {i} column {k}"
            );
        }
        let (s, j) = peak(ps, i as i32);
        assert_eq!(s, Status::OK);
        assert_eq!(j.to_bits(), a.header.peak_jerk.to_bits(), "axis {i}");
        assert_eq!(h.pf[i].to_bits(), a.header.pf.to_bits());
    }
    free(ps);
}

/// The known answer: TylerB's 1-unit step within j_max 0.05 takes two
/// regions of (2 pi/0.05)^(1/3) s each (the jerk limit binds: 0.2 and
/// 0.67 do not), rounded up to whole steps of 0.001 s: 10.018 s. Its peak
/// jerk is the Rust header's, and at most j_max (the time is rounded up,
/// so slightly below it).
#[test]
fn the_jerk_limited_step_is_the_known_answer() {
    let mut c = Call::rest(&[0.], &[1.], 0.67, 0.2, 0.001);
    c.j_max = Some(vec![0.05]);
    let (s, t, ps) = c.run(jmCalc::jmFastestTime as i32, 0.);
    assert_eq!((s, ps), (Status::OK, ptr::null_mut()));
    let k = (2. * (2. * std::f64::consts::PI / 0.05_f64).cbrt() / 0.001).ceil();
    assert_eq!(k, 10018.);
    assert!((t - k * 0.001).abs() < 1e-9, "{t}");
    assert_eq!(t.to_bits(), c.generator().fastest_time().unwrap().to_bits());
    let (s, _, ps) = c.fastest();
    assert_eq!(s, Status::OK);
    let (s, j) = peak(ps, 0);
    assert_eq!(s, Status::OK);
    // At most j_max, and within the rounding up of T of it: (10.0178 s /
    // 10.018 s)^3 of it at least.
    assert!((0.05 * 0.9999..=0.05).contains(&j), "{j}");
    free(ps);
    assert_same_as_rust(&c);
}

/// Each limit and sync mode gives the Rust API's trajectory: position
/// limits (the overshoot held below 2), phase sync of three axes, Sync
/// None, a jerk limit on some axes only, a state with a0, a one-axis
/// `jmSpecifyTime`.
#[test]
fn every_limit_and_sync_is_the_rust_apis() {
    let mut over = Call::rest(&[0.], &[1.], 0.67, 0.2, 0.01);
    over.v0 = vec![0.6];
    over.p_min = Some(vec![0.]);
    over.p_max = Some(vec![2.]);
    assert_same_as_rust(&over);
    let mut phase = Call::rest(&[0., 1., -1.], &[1., -1., 0.5], 0.67, 0.2, 0.01);
    phase.sync = jmSync::jmSyncPhase as i32;
    assert_same_as_rust(&phase);
    phase.sync = jmSync::jmSyncNone as i32;
    assert_same_as_rust(&phase);
    phase.j_max = Some(vec![0.05, f64::INFINITY, 0.1]);
    phase.sync = jmSync::jmSyncTime as i32;
    assert_same_as_rust(&phase);
    phase.a0 = Some(vec![0.05, 0., -0.1]);
    assert_same_as_rust(&phase);
    // jmSpecifyTime: the given time, kept.
    let mut c = Call::rest(&[0.], &[1.], 0.67, 0.2, 0.01);
    c.j_max = Some(vec![0.1]);
    let t_fast = c.generator().fastest_time().unwrap();
    let (s, t, ps) = c.run(jmCalc::jmSpecifyTime as i32, t_fast + 1.);
    assert_eq!((s, t), (Status::OK, t_fast + 1.));
    let r = c.generator().with_duration(t_fast + 1.).unwrap();
    // SAFETY: the struct just made, one axis.
    assert_eq!(unsafe { column(ps, 0, 0) }, r.axes()[0].positions());
    assert_eq!(
        peak(ps, 0).1.to_bits(),
        r.axes()[0].header.peak_jerk.to_bits()
    );
    free(ps);
}

/// No limits (NULL arrays, or INFINITY entries and the pair -INFINITY,
/// INFINITY), `a0` NULL and Time: `jmCalcTrajectory`'s struct, bit for
/// bit; with `a0`, `jmStateTrajectory`'s.
#[test]
fn without_limits_it_is_the_legacy_generator() {
    let mut c = Call::rest(&[0., 2.], &[1., -1.], 0.67, 0.2, 0.01);
    c.v0 = vec![0.1, -0.2];
    let mut unlimited = c.clone();
    unlimited.j_max = Some(vec![f64::INFINITY; 2]);
    unlimited.p_min = Some(vec![f64::NEG_INFINITY; 2]);
    unlimited.p_max = Some(vec![f64::INFINITY; 2]);
    for funct in [0, 1, 3] {
        for call in [&c, &unlimited] {
            let mut call = call.clone();
            call.funct = funct;
            let (s, t, ps) = call.fastest();
            assert_eq!(s, Status::OK);
            let mut l = call.clone();
            let (mut t2, mut legacy) = (0., ptr::null_mut());
            // SAFETY: arrays of 2 doubles; t2 and legacy writable.
            let s2 = unsafe {
                jmCalcTrajectory(
                    ModeArg(0),
                    FunctArg(funct),
                    l.dt,
                    2,
                    l.p0.as_mut_ptr(),
                    l.v0.as_mut_ptr(),
                    l.pf.as_mut_ptr(),
                    l.vf.as_mut_ptr(),
                    l.af.as_mut_ptr(),
                    0.,
                    l.v_max.as_mut_ptr(),
                    l.a_max.as_mut_ptr(),
                    &mut t2,
                    &mut legacy,
                )
            };
            assert_eq!((s2, t2.to_bits()), (Status::OK, t.to_bits()));
            assert_same_struct(ps, legacy);
            // The legacy struct records no peak jerk; the limited one does
            // (TylerA's is unbounded).
            assert!(peak(legacy, 0).1.is_nan());
            let j = peak(ps, 0).1;
            assert!(if funct == 0 {
                j == f64::INFINITY
            } else {
                j.is_finite() && j > 0.
            });
            free(ps);
            free(legacy);
        }
    }
    c.a0 = Some(vec![0.05, -0.05]);
    let (s, _, ps) = c.fastest();
    assert_eq!(s, Status::OK);
    let mut l = c.clone();
    let (mut t2, mut state) = (0., ptr::null_mut());
    // SAFETY: arrays of 2 doubles; t2 and state writable.
    let s2 = unsafe {
        jmStateTrajectory(
            ModeArg(0),
            FunctArg(1),
            l.dt,
            2,
            l.p0.as_mut_ptr(),
            l.v0.as_mut_ptr(),
            l.a0.as_mut().unwrap().as_mut_ptr(),
            l.pf.as_mut_ptr(),
            l.vf.as_mut_ptr(),
            l.af.as_mut_ptr(),
            0.,
            l.v_max.as_mut_ptr(),
            l.a_max.as_mut_ptr(),
            &mut t2,
            &mut state,
        )
    };
    assert_eq!(s2, Status::OK);
    assert_same_struct(ps, state);
    free(ps);
    free(state);
}

/// Two structs hold the same numbers: every field and every column, bit
/// for bit.
fn assert_same_struct(a: *mut jmPS, b: *mut jmPS) {
    // SAFETY: two structs the library made.
    let (x, y) = unsafe { (&*a, &*b) };
    assert_eq!((x.nAxes, x.n_T, x.slowest), (y.nAxes, y.n_T, y.slowest));
    let bits = |v: &[f64]| v.iter().map(|f| f.to_bits()).collect::<Vec<_>>();
    for (p, q) in [
        (&x.v0, &y.v0),
        (&x.pf, &y.pf),
        (&x.vf, &y.vf),
        (&x.af, &y.af),
        (&x.x, &y.x),
        (&x.y, &y.y),
        (&x.a1, &y.a1),
        (&x.v2, &y.v2),
        (&x.a3, &y.a3),
    ] {
        assert_eq!(bits(p), bits(q));
    }
    assert_eq!(
        bits(&[x.t_first, x.dt, x.t1, x.t2, x.t3]),
        bits(&[y.t_first, y.dt, y.t1, y.t2, y.t3])
    );
    for i in 0..x.nAxes as usize {
        for k in 0..3 {
            // SAFETY: axis i < nAxes of both.
            let (p, q) = unsafe { (column(a, i, k), column(b, i, k)) };
            assert_eq!(bits(&p), bits(&q), "axis {i} column {k}");
        }
    }
}

/// Each refusal's code, with nothing written: an out-of-range sync, mode
/// or profile, NULL arrays, bad limits, a start that cannot stop in time.
#[test]
fn each_refusal_has_its_code() {
    let base = Call::rest(&[0., 0.], &[1., 2.], 0.67, 0.2, 0.01);
    let code = |c: &Call| c.code();
    let with = |f: &dyn Fn(&mut Call)| {
        let mut c = base.clone();
        f(&mut c);
        code(&c)
    };
    use jmErrorCodes as E;
    for sync in [3, -1, i32::MAX, i32::MIN] {
        assert_eq!(
            with(&|c| c.sync = sync),
            E::jmlSyncEnumError as i32,
            "{sync}"
        );
    }
    // The mode: one axis and several.
    let (s, _, _) = base.run(99, 0.);
    assert_eq!(s.0, E::jmcUnrecMode2Error as i32);
    let mut one = Call::rest(&[0.], &[1.], 0.67, 0.2, 0.01);
    one.sync = 7;
    assert_eq!(one.run(3, 0.).0 .0, E::jmcUnrecMode1Error as i32);
    // A bad profile is its own code even beside a jerk limit (not
    // jmlJerkProfileError), and comes before a bad sync.
    assert_eq!(
        with(&|c| {
            c.funct = 9;
            c.j_max = Some(vec![0.1; 2]);
            c.sync = 5;
        }),
        E::jmcFunctEnumError as i32
    );
    assert_eq!(with(&|c| c.funct = -1), E::jmcFunctEnumError as i32);
    // Jerk limits.
    assert_eq!(
        with(&|c| {
            c.funct = 0;
            c.j_max = Some(vec![0.1, 0.1]);
        }),
        E::jmlJerkProfileError as i32
    );
    for bad in [0., -0.1, f64::NAN, f64::NEG_INFINITY] {
        assert_eq!(
            with(&|c| c.j_max = Some(vec![0.1, bad])),
            E::jmlNegJmaxError as i32,
            "{bad}"
        );
    }
    // Position limits: one array NULL, one side infinite, unordered, the
    // start or the target outside, NaN.
    assert_eq!(
        with(&|c| c.p_max = Some(vec![5.; 2])),
        E::jmlPosLimitsError as i32
    );
    assert_eq!(
        with(&|c| c.p_min = Some(vec![-5.; 2])),
        E::jmlPosLimitsError as i32
    );
    let limits = |lo: f64, hi: f64| {
        with(&|c| {
            c.p_min = Some(vec![-5., lo]);
            c.p_max = Some(vec![5., hi]);
        })
    };
    assert_eq!(limits(-5., 5.), 0);
    // An infinite side is a bound on the other only.
    assert_eq!(limits(f64::NEG_INFINITY, 5.), 0);
    assert_eq!(limits(-5., f64::INFINITY), 0);
    for (lo, hi) in [
        (5., -5.),
        (0.5, 5.),
        (-5., 1.5),
        (f64::NAN, 5.),
        (f64::INFINITY, f64::NEG_INFINITY),
    ] {
        assert_eq!(limits(lo, hi), E::jmlPosLimitsError as i32, "{lo} {hi}");
    }
    // From 0.6 toward 1, TylerB needs about 1.8 to stop: a limit of 1.7
    // cannot be kept.
    let mut fast = Call::rest(&[0.], &[1.], 0.67, 0.2, 0.01);
    fast.v0 = vec![0.6];
    fast.p_min = Some(vec![0.]);
    fast.p_max = Some(vec![1.7]);
    assert_eq!(code(&fast), E::jmlOutsideError as i32);
    // NULL required arrays are jmCalcTrajectory's code; so is nAxes.
    let mut c = base.clone();
    let mut t = 3.5;
    // A sentinel, never read or written on an error.
    // SAFETY: an all-zero struct is an empty one (NULL columns).
    let mut sentinel: jmPS = unsafe { std::mem::zeroed() };
    let mut ps: *mut jmPS = &mut sentinel;
    // SAFETY: the non-NULL arrays hold 2 doubles; t and ps writable.
    let s = unsafe {
        jmLimitedTrajectory(
            ModeArg(0),
            FunctArg(1),
            0.01,
            2,
            ptr::null_mut(),
            c.v0.as_mut_ptr(),
            ptr::null_mut(),
            c.pf.as_mut_ptr(),
            c.vf.as_mut_ptr(),
            c.af.as_mut_ptr(),
            0.,
            c.v_max.as_mut_ptr(),
            c.a_max.as_mut_ptr(),
            ptr::null_mut(),
            ptr::null_mut(),
            ptr::null_mut(),
            SyncArg(0),
            &mut t,
            &mut ps,
        )
    };
    assert_eq!(s.0, E::jmcNAxesError as i32);
    assert_eq!((t, ps), (3.5, &mut sentinel as *mut jmPS));
    // A NULL time or struct pointer: jmCalcTrajectory's codes.
    let mut c = base.clone();
    // SAFETY: the arrays hold 2 doubles; the NULL outputs are refused.
    let (s1, s2) = unsafe {
        let mut call = |t: *mut f64, p: *mut *mut jmPS| {
            jmLimitedTrajectory(
                ModeArg(0),
                FunctArg(1),
                0.01,
                2,
                c.p0.as_mut_ptr(),
                c.v0.as_mut_ptr(),
                ptr::null_mut(),
                c.pf.as_mut_ptr(),
                c.vf.as_mut_ptr(),
                c.af.as_mut_ptr(),
                0.,
                c.v_max.as_mut_ptr(),
                c.a_max.as_mut_ptr(),
                ptr::null_mut(),
                ptr::null_mut(),
                ptr::null_mut(),
                SyncArg(0),
                t,
                p,
            )
        };
        let mut ps = ptr::null_mut();
        let mut t = 0.;
        (
            call(ptr::null_mut(), &mut ps),
            call(&mut t, ptr::null_mut()),
        )
    };
    assert_eq!(
        (s1.0, s2.0),
        (E::jmcBadTError as i32, E::jmcTSAlocError as i32)
    );
    for n in [0, 7, -1] {
        let mut c = Call::rest(&[0.; 7], &[1.; 7], 0.67, 0.2, 0.01);
        let mut t = 0.;
        let mut ps = ptr::null_mut();
        // SAFETY: arrays of 7 doubles (n is refused before any is read).
        let s = unsafe {
            jmLimitedTrajectory(
                ModeArg(0),
                FunctArg(1),
                0.01,
                n,
                c.p0.as_mut_ptr(),
                c.v0.as_mut_ptr(),
                ptr::null_mut(),
                c.pf.as_mut_ptr(),
                c.vf.as_mut_ptr(),
                c.af.as_mut_ptr(),
                0.,
                c.v_max.as_mut_ptr(),
                c.a_max.as_mut_ptr(),
                ptr::null_mut(),
                ptr::null_mut(),
                ptr::null_mut(),
                SyncArg(0),
                &mut t,
                &mut ps,
            )
        };
        assert_eq!(s.0, E::jmcNAxesError as i32, "{n}");
    }
    // Each code's number is the core error's, for jmCalcTrajectory.
    let e = base.clone();
    let mut g = e.clone();
    g.j_max = Some(vec![0.1, -1.]);
    let rust = g.generator().fastest().unwrap_err();
    assert_eq!(rust.code(jm::Entry::Calc), Code::LNegJmaxError);
    assert_eq!(code(&g), Code::LNegJmaxError.number());
}

/// No input makes a panic cross into C (an unwind out of an `extern "C"`
/// function aborts the process, so surviving is the check): every
/// combination of awkward values over every argument returns a code of
/// `enum jmErrorCodes`, and an error leaves the outputs as they were.
#[test]
fn awkward_inputs_give_codes_never_a_panic() {
    let awkward = [
        0.,
        -0.,
        1e-300,
        -1.,
        1e100,
        1e300,
        f64::NAN,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::MAX,
    ];
    let mut seed = 0x2545_f491_4f6c_dd1d_u64;
    let mut next = |n: usize| {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed % n as u64) as usize
    };
    let mut ok = 0;
    for _ in 0..3000 {
        let n = 1 + next(3);
        let pick = |next: &mut dyn FnMut(usize) -> usize, good: f64| {
            if next(8) == 0 {
                awkward[next(awkward.len())]
            } else {
                good
            }
        };
        let mut c = Call::rest(&vec![0.; n], &vec![1.; n], 0.67, 0.2, 0.01);
        c.funct = next(6) as i32;
        c.sync = next(4) as i32;
        c.dt = pick(&mut next, 0.01);
        c.tf = pick(&mut next, 0.);
        for i in 0..n {
            c.p0[i] = pick(&mut next, 0.);
            c.v0[i] = pick(&mut next, 0.3);
            c.pf[i] = pick(&mut next, 1.);
            c.vf[i] = pick(&mut next, 0.);
            c.v_max[i] = pick(&mut next, 0.67);
            c.a_max[i] = pick(&mut next, 0.2);
        }
        if next(2) == 0 {
            c.a0 = Some((0..n).map(|_| pick(&mut next, 0.05)).collect());
        }
        if next(2) == 0 {
            c.j_max = Some((0..n).map(|_| pick(&mut next, 0.1)).collect());
        }
        if next(2) == 0 {
            c.p_min = Some((0..n).map(|_| pick(&mut next, -3.)).collect());
            c.p_max = Some((0..n).map(|_| pick(&mut next, 4.)).collect());
        }
        let mode = next(4) as i32;
        let (s, t, ps) = c.run(mode, 2.0);
        assert!(Code::from_number(s.0).is_some(), "{}", s.0);
        if s == Status::OK {
            ok += 1;
            if !ps.is_null() {
                free(ps);
            }
        } else {
            assert_eq!((t, ps), (2.0, ptr::null_mut()));
        }
    }
    // The sweep reaches plans as well as refusals.
    assert!(ok > 100, "{ok}");
}

/// `jmPeakJerk`'s own codes, and the record's life: a struct emptied by
/// `jmAlocTrajectory` has no axis; a freed struct's record is gone, so a
/// legacy struct at its address records nothing.
#[test]
fn the_peak_jerk_record_follows_each_struct() {
    let mut c = Call::rest(&[0., 1.], &[1., 0.], 0.67, 0.2, 0.01);
    c.j_max = Some(vec![0.1, 0.2]);
    let (s, _, mut ps) = c.fastest();
    assert_eq!(s, Status::OK);
    let mut j = 0.;
    use jmErrorCodes as E;
    // SAFETY: NULL is refused; ps is a live struct; the NULL output is refused.
    unsafe {
        assert_eq!(
            jmPeakJerk(ptr::null_mut(), 0, &mut j).0,
            E::jmeTSNullError as i32
        );
        assert_eq!(
            jmPeakJerk(ps, 0, ptr::null_mut()).0,
            E::jmePNullError as i32
        );
    }
    for axis in [-1, 2, i32::MAX] {
        assert_eq!(peak(ps, axis).0 .0, E::jmfNAxesError as i32);
    }
    let (j0, j1) = (peak(ps, 0).1, peak(ps, 1).1);
    assert!(j0 <= 0.1 && j1 <= 0.2 && j0 > 0. && j1 > 0.);
    // A copy elsewhere records nothing.
    // SAFETY: ps is a live struct; the copy is only read.
    let mut copy = unsafe { ptr::read(ps) };
    assert!(peak(&mut copy, 0).1.is_nan());
    // Freed, then a legacy struct of the same size (often at the same
    // address): nothing recorded for it.
    let old = ps as usize;
    free(ps);
    let (mut t, mut legacy) = (0., ptr::null_mut());
    let mut l = c.clone();
    // SAFETY: arrays of 2 doubles; t and legacy writable.
    unsafe {
        jmCalcTrajectory(
            ModeArg(0),
            FunctArg(1),
            0.01,
            2,
            l.p0.as_mut_ptr(),
            l.v0.as_mut_ptr(),
            l.pf.as_mut_ptr(),
            l.vf.as_mut_ptr(),
            l.af.as_mut_ptr(),
            0.,
            l.v_max.as_mut_ptr(),
            l.a_max.as_mut_ptr(),
            &mut t,
            &mut legacy,
        )
    };
    let _same_address = legacy as usize == old;
    assert!(peak(legacy, 0).1.is_nan());
    free(legacy);
    // Emptied in place: no axes; freed as usual.
    let (_, _, ps2) = c.fastest();
    ps = ps2;
    // SAFETY: ps is a live struct, emptied (its columns leak unless kept:
    // they are freed by hand below).
    let cols = unsafe { [(*ps).pP, (*ps).pV, (*ps).pA] };
    // SAFETY: as above.
    assert_eq!(unsafe { jmAlocTrajectory(&mut ps, ModeArg(6)) }, Status::OK);
    assert_eq!(peak(ps, 0).0 .0, E::jmfNAxesError as i32);
    for col in cols.iter().flat_map(|c| c.iter()) {
        // SAFETY: the columns the struct owned, from calloc, freed once.
        unsafe { libc_free(col.cast()) };
    }
    free(ps);
}

extern "C" {
    #[link_name = "free"]
    fn libc_free(p: *mut std::ffi::c_void);
}

/// The record is shared by the threads: each makes, reads and frees its
/// own structs at once, and each reads its own peak jerks.
#[test]
fn threads_read_their_own_peak_jerks() {
    let handles: Vec<_> = (0..4)
        .map(|k| {
            std::thread::spawn(move || {
                let mut c = Call::rest(&[0.], &[1. + k as f64], 0.67, 0.2, 0.01);
                c.j_max = Some(vec![0.05 + 0.01 * k as f64]);
                let want = c.generator().fastest().unwrap().axes()[0].header.peak_jerk;
                for _ in 0..50 {
                    let (s, _, ps) = c.fastest();
                    assert_eq!(s, Status::OK);
                    assert_eq!(peak(ps, 0).1.to_bits(), want.to_bits());
                    free(ps);
                }
            })
        })
        .collect();
    for h in handles {
        h.join().unwrap();
    }
}
