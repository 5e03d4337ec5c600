//! End-to-end runs of the `jm` binary (feature "cli"), bad input included.
#![cfg(feature = "cli")]

use std::process::{Command, Output};

fn jm(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_jm"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("run jm")
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

const CFG: &str = "examples/limits.toml";
const TABLE: &str = "examples/limb_scan.csv";

fn temp(name: &str, text: &str) -> String {
    let dir = std::env::temp_dir().join(format!("jm-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p.to_string_lossy().into_owned()
}

/// One line on stderr, exit status 2, no panic or backtrace.
fn assert_bad_input(o: &Output, needle: &str) {
    assert_eq!(o.status.code(), Some(2), "{}", stderr(o));
    let e = stderr(o);
    assert!(e.contains(needle), "stderr {e:?} lacks {needle:?}");
    assert!(!e.contains("panicked") && !e.contains("backtrace"), "{e}");
}

#[test]
fn demo_prints_the_golden_output() {
    let o = jm(&["demo"]);
    assert!(o.status.success());
    assert_eq!(
        stdout(&o),
        include_str!("../c-tests/expected/jmDemoProgramOut.txt")
    );
}

#[test]
fn scan_check_the_example_passes() {
    for p in ["const", "sine-bell", "versine"] {
        let o = jm(&["scan", "check", TABLE, "--config", CFG, "--profile", p]);
        assert!(o.status.success(), "{}", stderr(&o));
        assert!(stdout(&o).contains("no limit violated"));
    }
    let o = jm(&["scan", "check", TABLE, "--config", CFG, "--json"]);
    let j = stdout(&o);
    for key in [
        "\"profile\":\"const\"",
        "\"duration\":23.5",
        "\"axes\":{\"az\":{\"peak_accel\":6000,",
        "\"peak_rate\":",
        "\"peak_rate_time\":",
        "\"min_angle\":",
        "\"min_angle_time\":",
        "\"max_angle\":",
        "\"max_angle_time\":",
        "\"avg_power\":",
        "\"el\":{\"peak_accel\":25600,\"peak_rate\":32000,\"peak_rate_time\":6.75,",
        "\"violations\":[]}",
    ] {
        assert!(j.contains(key), "{key} missing from {j}");
    }
}

#[test]
fn scan_check_reports_violations_and_exits_1() {
    // Entry 2 drives elevation past max 50000 too fast.
    let t = temp(
        "bad.csv",
        "dt,az,el,az_rate,el_rate\n1,0,-20000,0,0\n0.5,0,55000,0,0\n",
    );
    let o = jm(&["scan", "check", &t, "--config", CFG, "--json"]);
    assert_eq!(o.status.code(), Some(1));
    let j = stdout(&o);
    assert!(
        j.contains(
            "{\"entry\":2,\"axis\":\"el\",\"kind\":\"angle\",\"value\":55000,\"limit\":50000}"
        ),
        "{j}"
    );
    assert!(
        j.contains("\"kind\":\"rate\"") && j.contains("\"kind\":\"accel\""),
        "{j}"
    );
    let o = jm(&["scan", "check", &t, "--config", CFG]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stdout(&o).contains("entry 2: el angle 55000 beyond limit 50000"));
}

#[test]
fn bad_tables_and_configs_are_one_line_errors() {
    let t = temp(
        "malformed.csv",
        "dt,az,el,az_rate,el_rate\n1,0,0,0,0\n1,0,zz,0,0\n",
    );
    assert_bad_input(
        &jm(&["scan", "check", &t, "--config", CFG]),
        "line 3, column 5: `zz` is not a number",
    );
    let t = temp("short.csv", "dt,az,el,az_rate,el_rate\n1,0,0\n");
    assert_bad_input(
        &jm(&["scan", "check", &t, "--config", CFG]),
        "line 2, column 6: missing field",
    );
    assert_bad_input(
        &jm(&["scan", "check", "no/such.csv", "--config", CFG]),
        "no/such.csv",
    );
    let good = std::fs::read_to_string(CFG).unwrap();
    let c = temp(
        "unknown.toml",
        &good.replace(
            "rate_max = 40000.0\naccel_max",
            "rate_max = 40000.0\nrate_maxx = 1.0\naccel_max",
        ),
    );
    assert_bad_input(&jm(&["scan", "check", TABLE, "--config", &c]), "rate_maxx");
    let c = temp("missing.toml", &good.replacen("inertia = 2.0e-8\n", "", 1));
    assert_bad_input(&jm(&["scan", "check", TABLE, "--config", &c]), "inertia");
    let c = temp(
        "unusable.toml",
        &good.replacen("rate_max = 40000.0", "rate_max = -1.0", 1),
    );
    assert_bad_input(
        &jm(&["scan", "check", TABLE, "--config", &c]),
        "az.rate_max",
    );
    assert_bad_input(
        &jm(&[
            "scan",
            "check",
            TABLE,
            "--config",
            CFG,
            "--profile",
            "cubic",
        ]),
        "cubic",
    );
}

#[test]
fn scan_sample_writes_the_motion() {
    let o = jm(&["scan", "sample", TABLE, "--config", CFG, "--rate", "10"]);
    assert!(o.status.success());
    let s = stdout(&o);
    let lines: Vec<&str> = s.lines().collect();
    assert_eq!(lines[0], "t,az,az_rate,az_accel,el,el_rate,el_accel");
    assert_eq!(lines.len(), 1 + 236); // 23.5 s at 10 Hz, both ends
    assert!(lines[1].starts_with("0,0,0,0,-20000,0,"));
    let last: Vec<f64> = lines[236].split(',').map(|x| x.parse().unwrap()).collect();
    assert!((last[0] - 23.5).abs() < 1e-9 && last[1].abs() < 1e-6 && last[4].abs() < 1e-6);
    assert_bad_input(
        &jm(&["scan", "sample", TABLE, "--config", CFG, "--rate", "0"]),
        "--rate",
    );
}

#[test]
fn scan_safe_from_a_state_and_during_a_table() {
    let o = jm(&[
        "scan",
        "safe",
        "--config",
        CFG,
        "--state",
        "12000,-30000,5000,0",
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let j = stdout(&o);
    for key in [
        "\"interval\":1,",
        "\"start_time\":0,",
        "\"start\":{\"az\":12000,\"el\":-30000,",
        "\"az\":{\"case\":1,\"accel_first\":",
        "\"el\":{\"case\":3,",
        "\"extended\":true",
        "\"speed_limit_met\":true",
    ] {
        assert!(j.contains(key), "{key} missing from {j}");
    }
    let o = jm(&[
        "scan", "safe", "--config", CFG, "--table", TABLE, "--at", "6.3",
    ]);
    assert!(o.status.success());
    assert!(
        stdout(&o).starts_with("safing from t = 6.75:"),
        "{}",
        stdout(&o)
    );
    assert_bad_input(
        &jm(&["scan", "safe", "--config", CFG, "--state", "1,2,3"]),
        "four numbers",
    );
    assert_bad_input(
        &jm(&["scan", "safe", "--config", CFG, "--state", "1,2,nan,4"]),
        "--state",
    );
    assert_bad_input(
        &jm(&["scan", "safe", "--config", CFG, "--table", TABLE]),
        "--at",
    );
    // An initial rate above the limit cannot be helped: exit 1.
    let o = jm(&["scan", "safe", "--config", CFG, "--state", "0,0,45000,0"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stdout(&o).contains("RATE LIMIT NOT MET"));
}

#[test]
fn every_subcommand_has_help_with_an_example() {
    for args in [
        &["demo", "--help"][..],
        &["scan", "check", "--help"],
        &["scan", "sample", "--help"],
        &["scan", "safe", "--help"],
    ] {
        let o = jm(args);
        assert!(o.status.success());
        assert!(stdout(&o).contains("Example"), "{args:?}");
    }
    assert_bad_input(&jm(&["scan", "frobnicate"]), "frobnicate");
}
