//! Shared helpers for the integration tests.
#![allow(dead_code)]

use jm::{Generator, Move};

pub mod oracle;
mod rng;
pub mod synth;
#[allow(unused_imports)]
pub use rng::Rng;

/// The memo's demonstration inputs (Figure 3).
pub fn demo() -> Generator {
    jm::demo::generator()
}

/// The 1-degree step from rest (v_max 0.67, a_max 0.2).
pub fn step() -> Move {
    Move::new(0.0, 1.0, 0.67, 0.2)
}

/// The same step as `jm` flags, TylerA at table step `dt`.
pub const fn step_flags(dt: &'static str) -> [&'static str; 12] {
    [
        "--profile",
        "TylerA",
        "--dt",
        dt,
        "--p0",
        "0",
        "--pf",
        "1",
        "--v-max",
        "0.67",
        "--a-max",
        "0.2",
    ]
}

/// `examples/limits.toml`, written out (the TOML reader is the CLI's).
pub fn limits_toml() -> jm::hirdls::Config {
    let az = jm::hirdls::AxisConfig {
        min: -50_000.,
        max: 50_000.,
        rate_max: 40_000.,
        accel_max: 200_000.,
        inertia: 2.0e-8,
        torque_constant: 0.5,
        resistance: 4.0,
        spring: 0.,
        neutral: 0.,
        safe: 0.,
        safing_accel: 100_000.,
        emergency_accel: 150_000.,
    };
    jm::hirdls::Config {
        initial: jm::hirdls::MirrorState {
            el: -20_000.,
            ..Default::default()
        },
        az,
        el: jm::hirdls::AxisConfig {
            spring: 2.0e-7,
            safe: -10_000.,
            ..az
        },
    }
}

/// Runs the `jm` binary (feature "cli") in the crate's directory with
/// `stdin` on its standard input.
pub fn jm_with_stdin(args: &[&str], stdin: &str) -> std::process::Output {
    use std::io::Write;
    use std::process::{Command, Stdio};
    // Tests without feature "cli" include this module too: no binary there.
    let Some(exe) = option_env!("CARGO_BIN_EXE_jm") else {
        panic!("the jm binary needs feature \"cli\"");
    };
    let mut child = Command::new(exe)
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("run jm");
    let mut input = child.stdin.take().unwrap();
    let text = stdin.to_string();
    // Written from a thread: a child that does not read stdin must not block us.
    let feeder = std::thread::spawn(move || {
        let _ = input.write_all(text.as_bytes());
    });
    let out = child.wait_with_output().unwrap();
    feeder.join().unwrap();
    out
}

/// `jmCalcTrajectory(jmSpecifyTime, jmTylerA, dt, 1, …)` for one
/// axis `m` and total time `t`: the status and the struct (feature "capi").
#[cfg(feature = "capi")]
pub fn c_specify_time_tyler_a(m: Move, dt: f64, t: f64) -> (i32, *mut jm::ffi::jmPS) {
    use jm::ffi::{jmCalc, jmFunct};
    let (s, ps, _) = c_calc_one(jmCalc::jmSpecifyTime, jmFunct::jmTylerA, &m, dt, 0., t);
    (s, ps)
}

/// `jmCalcTrajectory(mode, funct, dt, 1, …)` for one axis `m`, target time
/// `tf` and (for jmSpecifyTime) total time `t`: the status, the struct and
/// the time it gave (feature "capi").
#[cfg(feature = "capi")]
pub fn c_calc_one(
    mode: jm::ffi::jmCalc,
    funct: jm::ffi::jmFunct,
    m: &Move,
    dt: f64,
    tf: f64,
    t: f64,
) -> (i32, *mut jm::ffi::jmPS, f64) {
    use jm::ffi::*;
    let (mut p0, mut v0, mut pf, mut vf, mut af) = ([m.p0], [m.v0], [m.pf], [m.vf], [m.af]);
    let (mut vm, mut am, mut t) = ([m.v_max], [m.a_max], t);
    let mut ps = std::ptr::null_mut();
    // SAFETY: one-element arrays for nAxes = 1; valid out-pointers.
    let s = unsafe {
        jmCalcTrajectory(
            ModeArg(mode as i32),
            FunctArg(funct as i32),
            dt,
            1,
            p0.as_mut_ptr(),
            v0.as_mut_ptr(),
            pf.as_mut_ptr(),
            vf.as_mut_ptr(),
            af.as_mut_ptr(),
            tf,
            vm.as_mut_ptr(),
            am.as_mut_ptr(),
            &mut t,
            &mut ps,
        )
    };
    (s.0, ps, t)
}

/// How many problems a random campaign runs: the environment variable
/// `var` where it holds a number, else `default`.
pub fn campaign_size(var: &str, default: u64) -> u64 {
    std::env::var(var)
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(default)
}

/// `total` seeded problems split over the machine's threads: thread `k`
/// runs `run(k, rng, indices)` with its own `Rng::new(seed + k)` and its
/// share of the problem indices; the results come back in thread order.
pub fn split_campaign<R: Send>(
    total: u64,
    seed: u64,
    run: impl Fn(u64, &mut Rng, std::ops::Range<u64>) -> R + Sync,
) -> Vec<R> {
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get()) as u64;
    let per = total.div_ceil(threads);
    let run = &run;
    std::thread::scope(|s| {
        (0..threads)
            .map(|k| {
                s.spawn(move || {
                    let mut r = Rng::new(seed + k);
                    let n = per.min(total.saturating_sub(k * per));
                    run(k, &mut r, 0..n)
                })
            })
            .collect::<Vec<_>>()
            .into_iter()
            .map(|h| h.join().unwrap())
            .collect()
    })
}
