//! Runs the C regression suite (`c-tests/run.sh`) against the C library
//! `make` builds from this tree (`libjm.a`, and `libjm.so.VERSION` linked
//! from it with the symbol versions of `jm.map`, the library `make
//! install` installs; the crate's own `crate-type` is only `rlib`, so a
//! Rust dependent never builds them). The build goes to its own target
//! directory, `target/capi`, beside the one this test runs from.
//!
//! The suite needs valgrind, gcc, g++, make and binutils' strip. Where one
//! is missing the test says so on stderr and passes without running the
//! suite, unless `JM_REQUIRE_C_SUITE` is set (`.ci/run` sets it, after
//! installing them): then a missing tool fails the test.

#[cfg(feature = "capi")]
use std::{path::Path, process::Command};

/// The tools the suite runs: `c-tests/run.sh` (valgrind, gcc, g++) and the
/// Makefile (make, cc, strip).
#[cfg(feature = "capi")]
const TOOLS: [&str; 6] = ["valgrind", "gcc", "g++", "make", "cc", "strip"];

/// Whether an executable `name` is on `PATH`.
#[cfg(feature = "capi")]
fn on_path(name: &str) -> bool {
    use std::os::unix::fs::PermissionsExt;
    std::env::var_os("PATH").is_some_and(|path| {
        std::env::split_paths(&path).any(|dir| {
            std::fs::metadata(dir.join(name))
                .is_ok_and(|m| m.is_file() && m.permissions().mode() & 0o111 != 0)
        })
    })
}

/// Whether the environment asks for the suite to run, never be skipped.
#[cfg(feature = "capi")]
fn required() -> bool {
    std::env::var_os("JM_REQUIRE_C_SUITE").is_some_and(|v| !v.is_empty() && v != "0")
}

#[test]
#[cfg(feature = "capi")]
fn c_regression_suite_passes_under_valgrind() {
    let missing: Vec<&str> = TOOLS.into_iter().filter(|t| !on_path(t)).collect();
    if !missing.is_empty() {
        let why = format!(
            "{} not found (install valgrind, gcc, g++, make and binutils; .ci/run does)",
            missing.join(", ")
        );
        assert!(!required(), "the C suite cannot run: {why}");
        // Straight to stderr: the test harness keeps what `eprintln!`
        // prints from a passing test to itself.
        use std::io::Write;
        let _ = writeln!(std::io::stderr(), "skipping the C suite: {why}");
        return;
    }
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let target = root.join("target").join("capi");
    // `make` as a user runs it, whatever make (`make check`) or cargo
    // this test runs under.
    let build = Command::new("make")
        .arg("-s")
        .arg("all")
        .arg(format!("CARGO={}", env!("CARGO")))
        .env("CARGO_TARGET_DIR", &target)
        .env_remove("MAKEFLAGS")
        .env_remove("MFLAGS")
        .env_remove("MAKELEVEL")
        .current_dir(root)
        .output()
        .expect("run make");
    assert!(
        build.status.success(),
        "make failed:\n{}",
        String::from_utf8_lossy(&build.stderr)
    );
    let lib = target.join("release");
    // What run.sh links against is the versioned library.
    let so = std::fs::canonicalize(lib.join("libjm.so")).expect("libjm.so");
    let version = env!("CARGO_PKG_VERSION");
    assert_eq!(
        so.file_name().unwrap().to_str(),
        Some(format!("libjm.so.{version}").as_str())
    );
    let out = Command::new("bash")
        .arg("c-tests/run.sh")
        .arg(&lib)
        .current_dir(root)
        .output()
        .expect("run c-tests/run.sh");
    let text = String::from_utf8_lossy(&out.stdout);
    println!("{text}{}", String::from_utf8_lossy(&out.stderr));
    assert!(out.status.success(), "the C suite failed:\n{text}");
    assert!(text.contains(", 0 failed"), "no summary line:\n{text}");
}

#[test]
fn rust_demo_matches_the_golden_file() {
    let mut out = Vec::new();
    jm::demo::write(&mut out).unwrap();
    let golden = include_str!("../c-tests/expected/jmDemoProgramOut.txt");
    assert_eq!(String::from_utf8(out).unwrap(), golden);
}
