//! Runs the C regression suite (`c-tests/run.sh`) against the libjm that this
//! `cargo test` just built (`libjm.so`/`libjm.a` in `target/<profile>/deps`).

use std::process::Command;

#[test]
fn c_regression_suite_passes_under_valgrind() {
    let exe = std::env::current_exe().expect("test executable path");
    let deps = exe.parent().expect("deps directory");
    let out = Command::new("bash")
        .arg("c-tests/run.sh")
        .arg(deps)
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
