//! Bounded and honest under extreme input. Each test runs its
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
#[cfg(feature = "capi")]
fn c_table(n: usize) -> (i32, *mut jm::ffi::jmPS) {
    let dt = 1e-3;
    common::c_specify_time_tyler_a(jm::Move::new(0., 1., 1., 1.), dt, n as f64 * dt)
}

/// Row 1: printing a 2-million-row table (a 150 MB dump) to /dev/null with
/// 100 MB of address space to spare beyond the 48 MB table: the dump is
/// streamed, not built in memory.
#[cfg(feature = "capi")]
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
#[cfg(feature = "capi")]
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
        let e = g.with_duration(100_000.).unwrap_err();
        assert_eq!(
            (e.kind(), e.field(), e.axis()),
            (jm::ErrorKind::Alloc, Some("v"), Some(0))
        );
        assert_eq!(e.code(g.entry()), jm::Code::CVAlocError);
    });
    if let Some((c, err)) = r {
        assert_eq!(c, 0, "{err}");
    }
}

/// Runs the `jm` binary with `headroom` bytes of address space above a
/// small program's (the limit is set in the child before exec) and a
/// timeout; stdin from `stdin`. Returns (exit code, stdout line count,
/// the first 64 KiB of stdout, stderr).
#[cfg(feature = "cli")]
fn jm_bounded(
    args: &[&str],
    headroom: u64,
    timeout: Duration,
    stdin: &str,
) -> (i32, usize, String, String) {
    use std::io::{Read, Write};
    use std::os::unix::process::CommandExt;
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_jm"));
    cmd.args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped());
    // A Rust program maps about 10 MB before main; the limit is above that.
    let limit = 16 * MB + headroom;
    // SAFETY: setrlimit is async-signal-safe; the closure allocates nothing.
    unsafe {
        cmd.pre_exec(move || {
            let lim = libc::rlimit {
                rlim_cur: limit,
                rlim_max: limit,
            };
            if libc::setrlimit(libc::RLIMIT_AS, &lim) == 0 {
                Ok(())
            } else {
                Err(std::io::Error::last_os_error())
            }
        });
    }
    let mut child = cmd.spawn().unwrap();
    let mut input = child.stdin.take().unwrap();
    let stdin = stdin.to_string();
    let feeder = std::thread::spawn(move || {
        let _ = input.write_all(stdin.as_bytes());
    });
    let mut out = child.stdout.take().unwrap();
    let reader = std::thread::spawn(move || {
        let (mut lines, mut head, mut buf) = (0, Vec::new(), vec![0u8; 1 << 16]);
        loop {
            match out.read(&mut buf) {
                Ok(0) | Err(_) => break,
                Ok(n) => {
                    lines += buf[..n].iter().filter(|&&b| b == b'\n').count();
                    if head.len() < 1 << 16 {
                        head.extend_from_slice(&buf[..n.min((1 << 16) - head.len())]);
                    }
                }
            }
        }
        (lines, String::from_utf8_lossy(&head).into_owned())
    });
    let mut err = child.stderr.take().unwrap();
    let err_reader = std::thread::spawn(move || {
        let mut e = Vec::new();
        let _ = err.read_to_end(&mut e);
        String::from_utf8_lossy(&e).into_owned()
    });
    let start = Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().unwrap() {
            break s;
        }
        if start.elapsed() > timeout {
            child.kill().unwrap();
            child.wait().unwrap();
            panic!("jm {args:?}: still running after {timeout:?}");
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    feeder.join().unwrap();
    let (lines, head) = reader.join().unwrap();
    (
        status.code().unwrap_or(-1),
        lines,
        head,
        err_reader.join().unwrap(),
    )
}

/// Exit 2 with one short line on stderr that contains `needle`.
#[cfg(feature = "cli")]
fn refused(r: &(i32, usize, String, String), needle: &str) {
    let (code, _, _, err) = r;
    assert_eq!(*code, 2, "{err}");
    assert!(err.contains(needle), "{err:?} lacks {needle:?}");
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.len() < 400, "{} bytes: {}", err.len(), &err[..200]);
}

#[cfg(feature = "cli")]
const CFG: &str = "examples/limits.toml";
#[cfg(feature = "cli")]
const TABLE: &str = "examples/limb_scan.csv";
const SEC: Duration = Duration::from_secs(10);

/// Row 3: sampling refuses a count above 10^8 at once, streams a large one
/// in constant memory, and refuses rows whose times would not be finite.
#[cfg(feature = "cli")]
#[test]
fn scan_sample_is_bounded() {
    let r = jm_bounded(
        &["scan", "sample", TABLE, "--config", CFG, "--rate", "1e9"],
        200 * MB,
        SEC,
        "",
    );
    refused(&r, "--rate 1000000000: gives more than 10^8 samples");
    // 4.7 million rows (about 500 MB of states if held) in 100 MB.
    let (code, lines, _, err) = jm_bounded(
        &["scan", "sample", TABLE, "--config", CFG, "--rate", "2e5"],
        100 * MB,
        Duration::from_secs(120),
        "",
    );
    assert_eq!(code, 0, "{err}");
    assert_eq!(lines, 1 + 23.5e5 as usize * 2 + 1); // header, then 0..=23.5*2e5
    let big = "dt,az,el,az_rate,el_rate\n1e308,1,1,0,0\n1e308,2,2,0,0\n";
    let r = jm_bounded(
        &["scan", "sample", "-", "--config", CFG, "--rate", "1"],
        200 * MB,
        SEC,
        big,
    );
    refused(
        &r,
        "stdin: line 2, column 1: `1e308` is outside the numeric domain",
    );
}

/// Row 4: `jm calc` streams CSV and JSON: 2 million rows (a 48 MB table,
/// 100+ MB of text) in 100 MB of headroom.
#[cfg(feature = "cli")]
#[test]
fn calc_output_streams() {
    let base = [
        "calc",
        "--profile",
        "TylerA",
        "--dt",
        "0.001",
        "--time",
        "2000",
        "--p0",
        "0",
        "--pf",
        "1",
        "--v-max",
        "1",
        "--a-max",
        "1",
    ];
    for (format, lines) in [("csv", 2_000_002), ("json", 1)] {
        let args = [&base[..], &["--format", format]].concat();
        let (code, n, head, err) = jm_bounded(&args, 100 * MB, Duration::from_secs(120), "");
        assert_eq!(code, 0, "{format}: {err}");
        assert_eq!(n, lines, "{format}");
        if format == "json" {
            assert!(
                head.starts_with("{\"duration\":2000.0,\"n_t\":2000000,"),
                "{}",
                &head[..80]
            );
        }
    }
}

/// Row 5: `jm plot` of a 1-ulp move and of a residual magnified by
/// 1.7e308 finishes; a trace longer than 10^6 points is refused.
#[cfg(feature = "cli")]
#[test]
fn plot_is_bounded() {
    let dir = std::env::temp_dir().join(format!("jm-bounded-plot-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("p");
    let out = out.to_str().unwrap();
    let plot = |extra: &[&str]| {
        let args = [
            &[
                "plot",
                "--profile",
                "TylerA",
                "--dt",
                "0.1",
                "--v-max",
                "0.67",
                "--a-max",
                "0.2",
                "--out",
                out,
            ][..],
            extra,
        ]
        .concat();
        jm_bounded(&args, 400 * MB, Duration::from_secs(30), "")
    };
    let r = plot(&["--p0", "1", "--pf", "1.0000000000000002", "--period", "1"]);
    assert_eq!(r.0, 0, "{}", r.3);
    let r = plot(&[
        "--p0",
        "0",
        "--pf",
        "1",
        "--period",
        "1",
        "--magnify",
        "1.7e308",
    ]);
    assert_eq!(r.0, 0, "{}", r.3);
    assert!(std::fs::metadata(format!("{out}.png")).unwrap().len() > 1000);
    let r = plot(&["--p0", "0", "--pf", "1", "--period", "1e6"]);
    refused(&r, "more than 20000 s at 50 points a second");
}

/// Row 6: a simulation of more than 10^8 samples is refused at once.
#[cfg(feature = "cli")]
#[test]
fn simulate_is_bounded() {
    let base = [&["simulate"][..], &common::step_flags("0.1")].concat();
    for extra in [
        &["--period", "1e-9"][..],
        &["--period", "1", "--periods-after", "1e9"],
    ] {
        let r = jm_bounded(&[&base[..], extra].concat(), 200 * MB, SEC, "");
        refused(&r, "more than 10^8 samples");
    }
}

/// Row 7: the e-stop monitor refuses more than 10^8 samples at once, and
/// a rate outside the domain; a very slow monitor samples no later than
/// the motion's end, so it does not fire on the extrapolation past it.
#[cfg(feature = "capi")]
#[test]
fn monitor_is_bounded() {
    use jm::hirdls::{AccelProfile, Config, Monitor, Motion, ScanTable};
    let r = bounded("monitor_is_bounded", Some(200 * MB), SEC, || {
        let c = Config::example();
        // Ends at az 1000 still moving at 15,000/s: stoppable (1,750 more).
        let t =
            ScanTable::from_csv(c.initial, "dt,az,el,az_rate,el_rate\n1,1000,0,15000,0\n").unwrap();
        let m = Motion::new(&t, AccelProfile::Constant);
        for hz in [1e12, 4.9e-324, f64::NAN] {
            assert!(
                Monitor::LookAhead.run(&m, &c.check().unwrap(), hz).is_err(),
                "{hz}"
            );
        }
        assert_eq!(
            Monitor::LookAhead.run(&m, &c.check().unwrap(), 0.01),
            Ok(None)
        );
        assert_eq!(
            Monitor::LookAhead.run(&m, &c.check().unwrap(), 1e7),
            Ok(None)
        );
        // The C API: hirdlsBadNumber, at once.
        use jm::ffi::hirdls::*;
        let c = HirdlsConfig::from(c);
        let mut ht = std::ptr::null_mut();
        let csv = c"dt,az,el,az_rate,el_rate\n1,1000,0,15000,0\n";
        // SAFETY: valid C strings and out-pointers; freed below.
        unsafe {
            assert_eq!(
                hirdlsTableFromCsv(
                    csv.as_ptr(),
                    &c.initial,
                    &mut ht,
                    std::ptr::null_mut(),
                    std::ptr::null_mut()
                ),
                0
            );
            let mut hm = std::ptr::null_mut();
            assert_eq!(hirdlsMotionNew(ht, 0, &mut hm), 0);
            let (mut e, mut stopped) = (HirdlsEStop::default(), -1);
            assert_eq!(
                hirdlsEmergencyMonitor(hm, &c, 1e12, &mut e, &mut stopped),
                HirdlsStatus::hirdlsBadNumber as i32
            );
            assert_eq!(
                hirdlsEmergencyMonitor(hm, &c, 0.01, &mut e, &mut stopped),
                0
            );
            assert_eq!(stopped, 0);
            hirdlsMotionFree(hm);
            hirdlsTableFree(ht);
        }
    });
    if let Some((code, err)) = r {
        assert_eq!(code, 0, "{err}");
    }
}

/// Row 8: JSON never carries NaN or infinities: requests that would are
/// refused, and what is printed parses as JSON.
#[cfg(feature = "cli")]
#[test]
fn json_is_rfc_8259() {
    let r = jm_bounded(
        &[
            "scan",
            "safe",
            "--config",
            CFG,
            "--state",
            "0,0,1e308,0",
            "--json",
        ],
        200 * MB,
        SEC,
        "",
    );
    refused(&r, "state az_rate: is outside the numeric domain");
    let calc = [
        "--profile",
        "TylerA",
        "--dt",
        "0.1",
        "--p0",
        "1e308",
        "--pf",
        "1e308",
        "--v-max",
        "0.67",
        "--a-max",
        "0.2",
    ];
    let r = jm_bounded(
        &[&["calc"][..], &calc, &["--format", "json"]].concat(),
        200 * MB,
        SEC,
        "",
    );
    refused(
        &r,
        "jmFailed: axis 0: p0 must be 0 or of a magnitude from 1e-100 to 1e100, got 1e308",
    );
    let r = jm_bounded(
        &[&["simulate"][..], &calc, &["--period", "1", "--json"]].concat(),
        200 * MB,
        SEC,
        "",
    );
    refused(&r, "jmFailed");
    for args in [
        &[
            "scan",
            "safe",
            "--config",
            CFG,
            "--state",
            "40000,-10000,35000,0",
            "--json",
        ][..],
        &[
            "scan",
            "safe",
            "--config",
            CFG,
            "--state",
            "49900,-10000,19000,0",
            "--json",
        ],
        &["scan", "estop", TABLE, "--config", CFG, "--json"],
        &["scan", "check", TABLE, "--config", CFG, "--json"],
        &[
            "calc",
            "--profile",
            "TylerB",
            "--dt",
            "0.1",
            "--p0",
            "0",
            "--pf",
            "1",
            "--v-max",
            "0.67",
            "--a-max",
            "0.2",
            "--format",
            "json",
        ],
        &[
            "simulate",
            "--profile",
            "TylerB",
            "--dt",
            "0.1",
            "--p0",
            "0",
            "--pf",
            "1",
            "--v-max",
            "0.67",
            "--a-max",
            "0.2",
            "--period",
            "1",
            "--json",
        ],
    ] {
        let (code, _, head, err) = jm_bounded(args, 200 * MB, SEC, "");
        assert!(code == 0 || code == 1, "{args:?}: {err}");
        let v: serde_json::Value =
            serde_json::from_str(&head).unwrap_or_else(|e| panic!("{args:?}: {e}: {head}"));
        assert!(v.is_object());
    }
}

/// Row 11: HIRDLS physical parameters outside the domain are refused by
/// name; inside it, a power model that overflows is refused, not reported.
#[cfg(feature = "cli")]
#[test]
fn hirdls_parameters_are_in_the_domain() {
    let good = std::fs::read_to_string(std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(CFG))
        .unwrap();
    let dir = std::env::temp_dir().join(format!("jm-bounded-cfg-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let cfg = |name: &str, from: &str, to: &str| {
        assert!(good.contains(from), "{from}");
        let p = dir.join(name);
        std::fs::write(&p, good.replacen(from, to, 1)).unwrap();
        p.to_string_lossy().into_owned()
    };
    for (from, to, key) in [
        (
            "torque_constant = 0.5",
            "torque_constant = 4.9e-324",
            "az.torque_constant",
        ),
        ("inertia = 2.0e-8", "inertia = 1e300", "az.inertia"),
        (
            "safing_accel = 100000.0",
            "safing_accel = 4.9e-324",
            "az.safing_accel",
        ),
    ] {
        let c = cfg("bad.toml", from, to);
        let r = jm_bounded(&["scan", "check", TABLE, "--config", &c], 200 * MB, SEC, "");
        refused(&r, &format!("`{key}` is not usable"));
    }
    // Each in the domain, together too large: J*alpha/K_t squared overflows.
    let c = cfg(
        "over.toml",
        "inertia = 2.0e-8\ntorque_constant = 0.5\nresistance = 4.0",
        "inertia = 1e100\ntorque_constant = 1e-100\nresistance = 1e100",
    );
    let r = jm_bounded(&["scan", "check", TABLE, "--config", &c], 200 * MB, SEC, "");
    refused(&r, "config az: gives a result that is not finite");
}

/// Row 12: a 10 MiB CSV field and a 3 MiB TOML key (each under its
/// input's size cap) are quoted in at most
/// 80 characters.
#[cfg(feature = "cli")]
#[test]
fn errors_quote_little_of_the_input() {
    // Under the caps on a table (16 MiB) and a configuration (4 MiB).
    let field = "x".repeat(10 << 20);
    let csv = format!("dt,az,el,az_rate,el_rate\n1,{field},0,0,0\n");
    let r = jm_bounded(
        &["scan", "check", "-", "--config", CFG],
        400 * MB,
        Duration::from_secs(60),
        &csv,
    );
    refused(&r, "stdin: line 2, column 3: `xxxxxxxxxx");
    assert!(
        r.3.contains("... (10485760 bytes)` is not a number"),
        "{}",
        r.3
    );
    let dir = std::env::temp_dir().join(format!("jm-bounded-key-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join("key.toml");
    let good = std::fs::read_to_string(std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(CFG))
        .unwrap();
    std::fs::write(
        &p,
        good.replacen("[az]\n", &format!("[az]\n{} = 1\n", "k".repeat(3 << 20)), 1),
    )
    .unwrap();
    let r = jm_bounded(
        &["scan", "check", TABLE, "--config", p.to_str().unwrap()],
        600 * MB,
        Duration::from_secs(60),
        "",
    );
    refused(&r, "unknown field `kkkkkkkk");
}

/// Row 13: a UTF-8 BOM and CR-only line ends are read as the plain file.
#[cfg(feature = "cli")]
#[test]
fn bom_and_cr_only_tables_are_read() {
    let table =
        std::fs::read_to_string(std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(TABLE))
            .unwrap();
    let plain = jm_bounded(
        &["scan", "check", TABLE, "--config", CFG, "--json"],
        200 * MB,
        SEC,
        "",
    );
    assert_eq!(plain.0, 0, "{}", plain.3);
    for text in [
        format!("\u{FEFF}{table}"),
        table.replace('\n', "\r"),
        table.replace('\n', "\r\n"),
    ] {
        let r = jm_bounded(
            &["scan", "check", "-", "--config", CFG, "--json"],
            200 * MB,
            SEC,
            &text,
        );
        assert_eq!((r.0, &r.2), (0, &plain.2), "{}", r.3);
    }
    let good = std::fs::read_to_string(std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(CFG))
        .unwrap();
    let dir = std::env::temp_dir().join(format!("jm-bounded-bom-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join("bom.toml");
    std::fs::write(&p, format!("\u{FEFF}{good}")).unwrap();
    let r = jm_bounded(
        &[
            "scan",
            "check",
            TABLE,
            "--config",
            p.to_str().unwrap(),
            "--json",
        ],
        200 * MB,
        SEC,
        "",
    );
    assert_eq!((r.0, &r.2), (0, &plain.2), "{}", r.3);
}

/// Row 15: `--out dir/` and an empty OUTDIR are refused, writing nothing.
#[cfg(feature = "cli")]
#[test]
fn output_paths_are_checked() {
    let dir = std::env::temp_dir().join(format!("jm-bounded-out-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let slash = format!("{}/", dir.display());
    for out in [slash.as_str(), ""] {
        let r = jm_bounded(
            &[
                "plot",
                "--profile",
                "TylerA",
                "--dt",
                "0.1",
                "--p0",
                "0",
                "--pf",
                "1",
                "--v-max",
                "0.67",
                "--a-max",
                "0.2",
                "--period",
                "1",
                "--out",
                out,
            ],
            200 * MB,
            SEC,
            "",
        );
        refused(&r, "give a file name without extension");
    }
    assert!(!dir.join(".svg").exists() && !dir.join(".png").exists());
    let r = jm_bounded(&["figures", ""], 200 * MB, SEC, "");
    refused(&r, "OUTDIR is empty");
}

/// `n` scan-table rows of "1,0,0,0,0" (10 bytes each) under the header.
fn rows(n: usize) -> String {
    let mut s = String::from("dt,az,el,az_rate,el_rate\n");
    s.reserve(10 * n);
    for _ in 0..n {
        s.push_str("1,0,0,0,0\n");
    }
    s
}

/// A scan table, its motion and its pretest's violations are held
/// fallibly: past the memory there is, each is an error, never an abort.
/// In 300 MB, 5 million entries (50 MB of text, 200 MB of entries as they
/// grow to 335 MB) do not fit; 2 million entries fit in 120 MB, but not
/// beside their motion (256 MB) in 250; 3 million entries each passing az
/// max fit, but not beside their violations (134 MB as they grow) in 200.
/// And a line of 50 million fields is an extra field in 150 MB: a line's
/// fields are not collected.
#[test]
fn hirdls_tables_too_big_for_memory_are_errors() {
    use jm::hirdls::{
        AccelProfile, Config, CsvErrorKind, Entry, MirrorState, Motion, Report, ScanTable,
    };
    let name = "hirdls_tables_too_big_for_memory_are_errors";
    for headroom in [300 * MB, 250 * MB, 200 * MB, 150 * MB] {
        let r = bounded(name, Some(headroom), Duration::from_secs(120), || {
            let h: u64 = std::env::var(HEADROOM).unwrap().parse().unwrap();
            let s0 = MirrorState::default();
            if h == 300 * MB {
                let e = ScanTable::from_csv(s0, &rows(5_000_000)).unwrap_err();
                assert_eq!(e.kind, CsvErrorKind::OutOfMemory);
                assert!(e.line > 1_000_000 && e.line < 5_000_000, "{e}");
                assert_eq!(
                    e.to_string(),
                    format!(
                        "line {}, column 1: the table has more entries than memory holds",
                        e.line
                    )
                );
            } else if h == 250 * MB {
                let t =
                    ScanTable::new(s0, vec![Entry::new(1., 0., 0., 0., 0.); 2_000_000]).unwrap();
                let e = Motion::try_new(&t, AccelProfile::Constant).unwrap_err();
                assert!(e.is_out_of_memory());
                assert_eq!(e.to_string(), "table: has more entries than memory holds");
            } else if h == 150 * MB {
                let wide = format!(
                    "dt,az,el,az_rate,el_rate\n1,2,3,4,5{}\n",
                    ",".repeat(50_000_000)
                );
                let e = ScanTable::from_csv(s0, &wide).unwrap_err();
                assert_eq!(
                    (e.line, e.column, e.kind),
                    (2, 11, CsvErrorKind::ExtraField)
                );
            } else {
                let t = ScanTable::new(s0, vec![Entry::new(1., 99_000., 0., 0., 0.); 3_000_000])
                    .unwrap();
                let c = Config::example().check().unwrap();
                let e = Report::new(&t, &c, AccelProfile::Constant).unwrap_err();
                assert!(e.is_out_of_memory());
                assert_eq!(
                    e.to_string(),
                    "table: has more violations than memory holds"
                );
            }
        });
        if let Some((c, err)) = r {
            assert_eq!(c, 0, "{headroom}: {err}");
        }
    }
}

/// Configuration, job and table files are read with a size cap checked
/// before the text is held (`jm::hirdls::MAX_CONFIG_BYTES`, 4 MiB;
/// `MAX_TABLE_BYTES`, 16 MiB), from a file by its length and from stdin by
/// reading no more than the cap: a 100 MB TOML, which the parser would take
/// some 700 MB to read, and a 5-million-row table (50 MB) are refused with
/// one line in the address space of `ulimit -v 700000`, never aborted.
#[cfg(feature = "cli")]
#[test]
fn inputs_beyond_their_cap_are_refused_unread() {
    let headroom = 700_000 * 1024 - 16 * MB;
    let dir = std::env::temp_dir().join(format!("jm-caps-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let big_toml = dir.join("big.toml");
    std::fs::write(&big_toml, "# x\n".repeat(25_000_000)).unwrap();
    let big = big_toml.to_string_lossy().into_owned();
    let limit = "larger than 4 MiB, the limit for this input; refused unread";
    for args in [
        &["scan", "check", TABLE, "--config", &big][..],
        &["scan", "safe", "--config", &big, "--state", "0,0,0,0"],
        &["calc", "--job", &big],
    ] {
        let r = jm_bounded(args, headroom, SEC, "");
        refused(&r, &format!("{big}: {limit}"));
    }
    let toml = std::fs::read_to_string(std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(CFG))
        .unwrap();
    let padded = format!("{toml}{}", "# x\n".repeat(25_000_000));
    let r = jm_bounded(
        &["scan", "check", TABLE, "--config", "-"],
        headroom,
        SEC,
        &padded,
    );
    refused(&r, &format!("stdin: {limit}"));
    let r = jm_bounded(&["calc", "--job", "-"], headroom, SEC, &padded);
    refused(&r, &format!("stdin: {limit}"));

    let table = rows(5_000_000);
    let big_csv = dir.join("big.csv");
    std::fs::write(&big_csv, &table).unwrap();
    let csv = big_csv.to_string_lossy().into_owned();
    let limit = "larger than 16 MiB, the limit for this input; refused unread";
    for args in [
        &["scan", "check", &csv, "--config", CFG][..],
        &["scan", "sample", &csv, "--config", CFG, "--rate", "1"],
        &["scan", "estop", &csv, "--config", CFG],
    ] {
        let r = jm_bounded(args, headroom, SEC, "");
        refused(&r, &format!("{csv}: {limit}"));
    }
    for cmd in ["check", "sample"] {
        let r = jm_bounded(
            &["scan", cmd, "-", "--config", CFG, "--rate", "1"]
                [..if cmd == "check" { 5 } else { 7 }],
            headroom,
            SEC,
            &table,
        );
        refused(&r, &format!("stdin: {limit}"));
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A table under the cap whose motion does not fit the memory there is:
/// `jm scan sample` says so (one line, exit 2); `jm scan check`, which
/// needs no motion, runs in the same space. 1.6 million rows (16 MB of
/// text, 64 MB of entries) in 180 MB: the motion needs 205 MB more.
#[cfg(feature = "cli")]
#[test]
fn a_motion_too_big_for_memory_is_an_error() {
    let table = rows(1_600_000);
    assert!(table.len() as u64 <= jm::hirdls::MAX_TABLE_BYTES);
    let r = jm_bounded(
        &["scan", "sample", "-", "--config", CFG, "--rate", "1"],
        180 * MB,
        Duration::from_secs(60),
        &table,
    );
    refused(&r, "table: has more entries than memory holds");
    let (code, _, out, err) = jm_bounded(
        &["scan", "check", "-", "--config", CFG],
        180 * MB,
        Duration::from_secs(60),
        &table,
    );
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("no limit violated"), "{out}");
}
