//! Issue 10: bounded and honest under extreme input. Each test runs its
//! body in a child process (this test binary, re-run for one test) under
//! an address-space limit where the row is about memory, or a timeout where
//! it is about time: the body must finish inside them with the documented
//! answer, never abort its host.

use std::process::Command;
use std::time::{Duration, Instant};

mod common;

/// The environment variable that tells a re-run test binary which body to
/// run, and the address-space headroom it gets (bytes above what the
/// process already maps).
const CHILD: &str = "JM_BOUNDED_CHILD";
const HEADROOM: &str = "JM_BOUNDED_HEADROOM";

/// In the parent: re-runs this test alone in a child with `headroom` bytes
/// of address space above its start (None: unlimited) and a wall-clock
/// `timeout`, and returns its exit code and stderr. In the child: runs
/// `body` under the limit and exits 0 when it returns.
fn bounded(
    name: &str,
    headroom: Option<u64>,
    timeout: Duration,
    body: impl FnOnce(),
) -> Option<(i32, String)> {
    if std::env::var(CHILD).as_deref() == Ok(name) {
        if let Some(h) = std::env::var(HEADROOM)
            .ok()
            .and_then(|h| h.parse::<u64>().ok())
        {
            limit_address_space(h);
        }
        body();
        std::process::exit(0);
    }
    let mut cmd = Command::new(std::env::current_exe().unwrap());
    cmd.args([name, "--exact", "--nocapture", "--test-threads=1"])
        .env(CHILD, name)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::piped());
    if let Some(h) = headroom {
        cmd.env(HEADROOM, h.to_string());
    }
    let mut child = cmd.spawn().unwrap();
    let start = Instant::now();
    loop {
        if let Some(status) = child.try_wait().unwrap() {
            let mut err = String::new();
            std::io::Read::read_to_string(child.stderr.as_mut().unwrap(), &mut err).unwrap();
            // A signal (SIGABRT from a failed allocation) has no code.
            return Some((status.code().unwrap_or(-1), err));
        }
        if start.elapsed() > timeout {
            child.kill().unwrap();
            child.wait().unwrap();
            panic!("{name}: still running after {timeout:?}");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}

/// The process's mapped size now (VmSize in /proc/self/status), in bytes.
fn mapped() -> u64 {
    let s = std::fs::read_to_string("/proc/self/status").unwrap();
    let kb: u64 = s
        .lines()
        .find_map(|l| l.strip_prefix("VmSize:"))
        .and_then(|v| v.trim().trim_end_matches("kB").trim().parse().ok())
        .unwrap();
    kb * 1024
}

fn limit_address_space(headroom: u64) {
    let lim = libc::rlimit {
        rlim_cur: mapped() + headroom,
        rlim_max: mapped() + headroom,
    };
    // SAFETY: setrlimit reads a valid rlimit struct.
    assert_eq!(unsafe { libc::setrlimit(libc::RLIMIT_AS, &lim) }, 0);
}

const MB: u64 = 1 << 20;

/// A C trajectory of `n` steps of 1 ms on one axis (a slow TylerA move),
/// by `jmCalcTrajectory(jmSpecifyTime)`: the status and the struct.
fn c_table(n: usize) -> (i32, *mut jm::ffi::jmPS) {
    use jm::ffi::*;
    let dt = 1e-3;
    let (mut p0, mut v0, mut pf, mut vf, mut af) = ([0.], [0.], [1.], [0.], [0.]);
    let (mut vm, mut am) = ([1.], [1.]);
    let mut t = n as f64 * dt;
    let mut ps = std::ptr::null_mut();
    // SAFETY: one-element arrays for nAxes = 1; valid out-pointers.
    let s = unsafe {
        jmCalcTrajectory(
            ModeArg(jmCalc::jmSpecifyTime as i32),
            FunctArg(jmFunct::jmTylerA as i32),
            dt,
            1,
            p0.as_mut_ptr(),
            v0.as_mut_ptr(),
            pf.as_mut_ptr(),
            vf.as_mut_ptr(),
            af.as_mut_ptr(),
            0.,
            vm.as_mut_ptr(),
            am.as_mut_ptr(),
            &mut t,
            &mut ps,
        )
    };
    (s.0, ps)
}

/// Row 1: printing a 2-million-row table (a 150 MB dump) to /dev/null with
/// 100 MB of address space to spare beyond the 48 MB table: the dump is
/// streamed, not built in memory.
#[test]
fn print_streams_a_big_table() {
    let r = bounded(
        "print_streams_a_big_table",
        Some(48 * MB + 100 * MB),
        Duration::from_secs(120),
        || {
            let (s, ps) = c_table(2_000_000);
            assert_eq!(s, 0);
            // SAFETY: a path and a mode as C strings; the stream is closed below.
            let f = unsafe { libc::fopen(c"/dev/null".as_ptr(), c"w".as_ptr()) };
            assert!(!f.is_null());
            // SAFETY: an open stream and a struct from jmCalcTrajectory.
            let s = unsafe { jm::ffi::jmPrintTrajectory(f, ps, c"big".as_ptr().cast_mut(), 0) };
            assert_eq!(s.0, 0);
            // SAFETY: as above; each freed once.
            unsafe {
                libc::fclose(f);
                jm::ffi::jmFreeTrajectory(&mut { ps });
            }
        },
    );
    if let Some((code, err)) = r {
        assert_eq!(code, 0, "{err}");
    }
}

/// Row 2: a table the address space cannot hold is the memo's allocation
/// code for the column that did not fit, never an abort: 100 M steps need
/// 800 MB a column.
#[test]
fn c_tables_too_big_for_memory_are_aloc_errors() {
    use jm::ffi::jmErrorCodes as E;
    for (headroom, code) in [
        (500 * MB, E::jmcPAlocError),
        (1200 * MB, E::jmcVAlocError),
        (2000 * MB, E::jmcAAlocError),
    ] {
        let name = "c_tables_too_big_for_memory_are_aloc_errors";
        let r = bounded(name, Some(headroom), Duration::from_secs(60), || {
            let h: u64 = std::env::var(HEADROOM).unwrap().parse().unwrap();
            let want = if h < 800 * MB {
                E::jmcPAlocError
            } else if h < 1600 * MB {
                E::jmcVAlocError
            } else {
                E::jmcAAlocError
            };
            let (s, ps) = c_table(100_000_000);
            assert_eq!(s, want as i32);
            assert!(ps.is_null());
        });
        if let Some((c, err)) = r {
            assert_eq!(c, 0, "{code:?}: {err}");
        }
    }
}

/// Row 2, from Rust: the same request through `Generator` is the same
/// code (the columns are reserved fallibly).
#[test]
fn rust_tables_too_big_for_memory_are_aloc_errors() {
    let name = "rust_tables_too_big_for_memory_are_aloc_errors";
    let r = bounded(name, Some(1200 * MB), Duration::from_secs(60), || {
        let g = jm::Generator::new(jm::Profile::TylerA, 1e-3).axis(jm::Move::new(0., 1., 1., 1.));
        assert_eq!(
            g.with_duration(100_000.).unwrap_err(),
            jm::Error::CVAlocError
        );
    });
    if let Some((c, err)) = r {
        assert_eq!(c, 0, "{err}");
    }
}
