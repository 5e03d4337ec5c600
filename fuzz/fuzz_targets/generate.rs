//! The C ABI generator, `jmCalcTrajectory`, with an invariant oracle: the
//! status is one of the 49 codes; on success with a table, every value is
//! finite, |V| <= v_max + a_max*dt/3 and |A| <= a_max (the invariants
//! test's slack), and jmFreeTrajectory frees it.
#![no_main]
use jm::ffi::*;
use libfuzzer_sys::fuzz_target;

/// The next value from the input: a raw f64 (any bits), or a "nice" one
/// (a small decimal), as a control byte says, so both garbage and
/// realistic moves are reached.
fn value(data: &mut &[u8]) -> f64 {
    let Some((&c, rest)) = data.split_first() else {
        return 0.;
    };
    *data = rest;
    if c & 1 == 0 {
        let (v, rest) = data.split_at(8.min(data.len()));
        *data = rest;
        let mut b = [0u8; 8];
        b[..v.len()].copy_from_slice(v);
        f64::from_le_bytes(b)
    } else {
        let (v, rest) = data.split_at(2.min(data.len()));
        *data = rest;
        let n = v.iter().fold(0i32, |a, &x| a * 256 + i32::from(x)) - 32768;
        f64::from(n) / f64::from(1 << (c >> 4))
    }
}

fuzz_target!(|data: &[u8]| {
    let mut d = data;
    let byte = |d: &mut &[u8]| {
        let b = d.first().copied().unwrap_or(0);
        *d = d.get(1..).unwrap_or(&[]);
        b
    };
    let mode = i32::from(byte(&mut d) % 6) - 1;
    let funct = i32::from(byte(&mut d) % 8) - 1;
    let n_axes = i32::from(byte(&mut d) % 9) - 1;
    let dt = value(&mut d);
    let tf = value(&mut d);
    let mut cols = [[0f64; 6]; 7];
    for i in 0..6 {
        for c in cols.iter_mut() {
            c[i] = value(&mut d);
        }
    }
    let mut t = value(&mut d);
    let [mut p0, mut v0, mut pf, mut vf, mut af, mut vm, mut am] = cols;
    // One call of jmCalcTrajectory on these inputs with `mode`.
    let mut calc = |mode: i32, t: &mut f64, ps: &mut *mut jmPS| {
        // SAFETY: six-element arrays (the C layer refuses nAxes above 6
        // before reading); valid out-pointers.
        unsafe {
            jmCalcTrajectory(
                ModeArg(mode),
                FunctArg(funct),
                dt,
                n_axes,
                p0.as_mut_ptr(),
                v0.as_mut_ptr(),
                pf.as_mut_ptr(),
                vf.as_mut_ptr(),
                af.as_mut_ptr(),
                tf,
                vm.as_mut_ptr(),
                am.as_mut_ptr(),
                t,
                ps,
            )
        }
    };
    // Never build a table too long to fill in a fuzzing run (more than
    // 10^5 steps): the time is asked for first. A time that is not finite
    // still goes through, to be refused.
    let steps = if mode == jmCalc::jmSpecifyTime as i32 {
        t / dt
    } else if mode == jmCalc::jmFastest as i32 {
        let (mut ft, mut ps) = (0., std::ptr::null_mut());
        if calc(jmCalc::jmFastestTime as i32, &mut ft, &mut ps).0 == 0 {
            ft / dt
        } else {
            0.
        }
    } else {
        0.
    };
    if steps.is_finite() && steps.abs() > 1e5 {
        return;
    }
    let mut ps = std::ptr::null_mut();
    let s = calc(mode, &mut t, &mut ps);
    assert!(jm::Code::from_number(s.0).is_some(), "status {}", s.0);
    if std::env::var_os("JM_FUZZ_SHOW").is_some() {
        eprintln!(
            "mode {mode} funct {funct} nAxes {n_axes}: status {}, table {}",
            s.0,
            !ps.is_null()
        );
    }
    if ps.is_null() {
        return;
    }
    assert_eq!(s.0, 0);
    // SAFETY: a struct the library just returned, with n_T rows per column.
    unsafe {
        let st = &*ps;
        let n = usize::try_from(st.n_T).unwrap();
        for i in 0..usize::try_from(st.nAxes).unwrap() {
            let v_lim = (vm[i] + am[i] * st.dt / 3.) * (1. + 1e-9);
            let a_lim = am[i] * (1. + 1e-6);
            for j in 0..n {
                let (p, v, a) = (*st.pP[i].add(j), *st.pV[i].add(j), *st.pA[i].add(j));
                assert!(
                    p.is_finite() && v.is_finite() && a.is_finite(),
                    "axis {i} row {j}"
                );
                assert!(v.abs() <= v_lim, "axis {i} row {j}: |V| {v} > {v_lim}");
                assert!(a.abs() <= a_lim, "axis {i} row {j}: |A| {a} > {a_lim}");
            }
        }
        assert_eq!(jmFreeTrajectory(&mut ps).0, 0);
    }
});
