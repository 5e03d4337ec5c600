//! Runs the C regression suite (`c-tests/run.sh`) against a libjm built
//! from this tree with feature "capi" (`libjm.so`/`libjm.a`, as `make`
//! builds them; the library's `crate-type` is only `rlib`, so a Rust
//! dependent never builds them). The build goes to its own target
//! directory, `target/capi`, beside the one this test runs from.

use std::process::Command;

#[test]
#[cfg(feature = "capi")]
fn c_regression_suite_passes_under_valgrind() {
    let root = env!("CARGO_MANIFEST_DIR");
    let target = std::path::Path::new(root).join("target").join("capi");
    let build = Command::new(env!("CARGO"))
        .args([
            "rustc",
            "--release",
            "--lib",
            "--features",
            "capi",
            "--crate-type",
            "cdylib,staticlib",
            "--",
            "-C",
            "link-arg=-Wl,-soname,libjm.so.0",
        ])
        .env("CARGO_TARGET_DIR", &target)
        .current_dir(root)
        .output()
        .expect("run cargo rustc");
    assert!(
        build.status.success(),
        "building libjm failed:\n{}",
        String::from_utf8_lossy(&build.stderr)
    );
    let lib = target.join("release");
    let out = Command::new("bash")
        .arg("c-tests/run.sh")
        .arg(&lib)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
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
