//! The command line at the edges of its input and output: modes far
//! softer and stiffer than the move, periods outside jm's numeric domain,
//! more shaped modes than one shaper may cancel, huge and tiny numbers
//! quoted in messages, and a standard output that cannot be written.
#![cfg(feature = "cli")]

mod common;
use std::process::{Command, Output, Stdio};

fn jm(args: &[&str]) -> Output {
    jm_to(args, Stdio::piped())
}

fn jm_to(args: &[&str], stdout: Stdio) -> Output {
    Command::new(env!("CARGO_BIN_EXE_jm"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdin(Stdio::null())
        .stdout(stdout)
        .stderr(Stdio::piped())
        .output()
        .expect("run jm")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Exit status `code` and exactly one line on stderr, `jm: ` and
/// `needle` in it, no panic.
fn refused(o: &Output, code: i32, needle: &str) {
    let e = stderr(o);
    assert_eq!(o.status.code(), Some(code), "{e}");
    assert!(
        e.starts_with("jm: ") && e.contains(needle),
        "{e:?} lacks {needle:?}"
    );
    assert_eq!(e.lines().count(), 1, "{e}");
    assert!(!e.contains("panicked"), "{e}");
}

/// The 1-degree step at dt 0.02.
const STEP: [&str; 12] = common::step_flags("0.02");

fn simulate(extra: &[&str]) -> Output {
    let mut args = vec!["simulate"];
    args.extend(STEP);
    args.extend(extra);
    args.push("--json");
    jm(&args)
}

/// `jm simulate` of the unit move on modes from 1e6 s to 1e100 s (the
/// numeric domain's end): the mass barely moves, so the ringing, the peak
/// during and the peak after are the whole move, 1, within `(w T)²` (the
/// mass's own motion, at most 8e-10 at 1e6 s) and the rounding of the lag
/// over the move's 225 pieces (4 ulps each: 2e-13). Before, the
/// particular solution `P - a/w²` cancelled: 2043 at 1e20 s, 5.3e83 at
/// 1e100 s. Past the domain's end (`-nan` with exit 0 at 1e200 s once) a
/// period is refused, as `jm shapers` refuses it.
#[test]
fn soft_modes_ring_by_the_whole_move() {
    for p in ["1e200", "1e300"] {
        let o = simulate(&["--period", p]);
        refused(
            &o,
            2,
            &format!("--period {p}: the period must be positive, from 1e-100 to 1e100"),
        );
    }
    for (p, zeta) in [
        ("1e6", "0"),
        ("1e20", "0"),
        ("1e50", "0.5"),
        ("1e100", "0.1"),
    ] {
        let o = simulate(&["--period", p, "--zeta", zeta]);
        assert!(o.status.success(), "{p}: {}", stderr(&o));
        let j: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        let w = 2. * std::f64::consts::PI / p.parse::<f64>().unwrap();
        let tol = (w * 4.48).powi(2) + 225. * 4. * f64::EPSILON;
        for key in ["ringing", "peak_during", "peak_after"] {
            let x = j["axes"][0][key].as_f64().unwrap();
            assert!((x - 1.).abs() <= tol, "P = {p}: {key} = {x}");
        }
    }
}

/// Stiff modes: 200 samples a period over the move is too many, refused
/// with the period quoted short (at the domain's end, 1e-100 s, and as a
/// frequency); a period or frequency outside the domain (whose `2*PI/P`
/// would overflow, or subnormal) is refused naming the option, never a NaN
/// with exit 0; and a span past the largest double is refused.
#[test]
fn stiff_and_unusable_modes_are_refused() {
    let o = simulate(&["--period", "1e-100"]);
    refused(
        &o,
        2,
        "--period 1e-100, --periods-after 5: the request needs more than 10^8 samples",
    );
    let o = simulate(&["--frequency", "1e100"]);
    refused(
        &o,
        2,
        "--frequency 1e100, --periods-after 5: the request needs more than 10^8 samples",
    );
    for (flag, what, x) in [
        ("--period", "period", "1e-300"),
        ("--period", "period", "3e-308"),
        ("--period", "period", "1e308"),
        ("--frequency", "frequency", "1e-310"),
        ("--frequency", "frequency", "1e300"),
    ] {
        let o = simulate(&[flag, x]);
        refused(
            &o,
            2,
            &format!("{flag} {x}: the {what} must be positive, from 1e-100 to 1e100"),
        );
    }
    // 1e300 periods of 1e100 s are past the largest double.
    let o = simulate(&["--period", "1e100", "--periods-after", "1e300"]);
    refused(
        &o,
        2,
        "--period 1e100, --periods-after 1e300: the time span must be positive and finite",
    );
}

/// `jm shapers` refuses periods outside jm's numeric domain (before: 1,030
/// `null`s and exit 0 for 1e-310), and damping ratios and tolerances that
/// are subnormal, with the library's message; its ends are designs.
#[test]
fn shapers_refuse_periods_outside_the_domain() {
    for p in ["1e-310", "1e-101", "1e101", "1e300"] {
        let o = jm(&["shapers", "--period", p, "--json"]);
        refused(
            &o,
            2,
            &format!("--period {p}: the period must be positive, from 1e-100 to 1e100"),
        );
        assert!(o.stdout.is_empty());
    }
    let o = jm(&["shapers", "--period", "1", "--zeta", "1e-310"]);
    refused(
        &o,
        2,
        "--zeta 1e-310: the damping ratio must be 0, or from 1e-100 to below 1",
    );
    let o = jm(&["shapers", "--period", "1", "--vtol", "1e-310"]);
    refused(&o, 2, "--vtol 1e-310: must be from 1e-100 to below 1");
    let o = jm(&["shapers", "--period", "1", "--range", "1e-310,1"]);
    refused(&o, 2, "two periods from 1e-100 to 1e100");
    for p in ["1e-100", "1e100"] {
        let o = jm(&["shapers", "--period", p, "--json"]);
        assert!(o.status.success(), "{p}: {}", stderr(&o));
        let text = String::from_utf8_lossy(&o.stdout);
        assert!(!text.contains("null"), "{p}: {text}");
    }
}

/// Numbers quoted in error messages are short: 1e300 is `1e300`, not its
/// 301 digits, and 1e-300 is `1e-300`, so each message stays one short
/// line (under 160 characters here, the longest text being the reason).
#[test]
fn messages_quote_numbers_short() {
    let cases: [&[&str]; 6] = [
        &["shapers", "--period", "1e300", "--zeta", "1e-300"],
        &["shapers", "--period", "1", "--vtol", "1e300"],
        &["shapers", "--period", "1", "--zeta", "-1e-300"],
        &["simulate", "--period", "-1e300", "--zeta", "1e-300"],
        &["simulate", "--period", "1e-300", "--periods-after", "1e300"],
        &["plot", "--period", "1", "--magnify", "-1e300", "--out", "x"],
    ];
    for args in cases {
        let mut all: Vec<&str> = args.to_vec();
        if args[0] != "shapers" {
            all.extend(STEP);
        }
        let o = jm(&all);
        let e = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {e}");
        assert!(e.len() < 160 && e.lines().count() == 1, "{args:?}: {e}");
        assert!(!e.contains("000000000000"), "{args:?}: {e}");
        assert!(e.contains("e300") || e.contains("e-300"), "{args:?}: {e}");
    }
}

/// The scan commands quote their numbers short too.
#[test]
fn scan_messages_quote_numbers_short() {
    let cfg = ["--config", "examples/limits.toml"];
    let cases: [(&[&str], &str); 3] = [
        (
            &["scan", "estop", "--state", "0,0,0,0", "--rate", "-1e300"],
            "--rate -1e300: must be a positive number",
        ),
        (
            &[
                "scan",
                "sample",
                "examples/limb_scan.csv",
                "--rate",
                "1e300",
            ],
            "--rate 1e300: must be positive and finite, from 1e-100 to 1e100",
        ),
        (
            &[
                "scan",
                "safe",
                "--table",
                "examples/limb_scan.csv",
                "--at",
                "1e999",
            ],
            "--at inf: must be a finite time",
        ),
    ];
    for (args, needle) in cases {
        let mut all: Vec<&str> = args.to_vec();
        all.extend(cfg);
        let o = jm(&all);
        refused(&o, 2, needle);
        assert!(!stderr(&o).contains("000000000000"), "{args:?}");
    }
}

/// A shaper for five modes on one axis is refused, as C's `JM_MAX_MODES`
/// refuses it (before: 11 modes ran past two minutes and 14 aborted); four
/// are shaped.
#[test]
fn at_most_four_modes_are_shaped() {
    let run = |names: &str, periods: &str| {
        let mut args = vec!["calc"];
        args.extend(STEP);
        args.extend([
            "--shaper",
            names,
            "--shaper-period",
            periods,
            "--format",
            "csv",
        ]);
        jm(&args)
    };
    let o = run("zv+zv+zv+zv", "1+1.3+1.7+2.9");
    assert!(o.status.success(), "{}", stderr(&o));
    let o = run("zv+zv+zv+zv+zv", "1+1.3+1.7+2.9+3.1");
    refused(
        &o,
        2,
        "axis 0: 5 modes: at most 4 modes may be shaped at once",
    );
    let many = vec!["posicast_double"; 14].join("+");
    let periods = (0..14)
        .map(|i| format!("{}", 1. + 0.1 * i as f64))
        .collect::<Vec<_>>()
        .join("+");
    let o = run(&many, &periods);
    refused(&o, 2, "axis 0: 14 modes: at most 4 modes");
}

/// Standard output that cannot be written (`/dev/full`): a message on
/// stderr and exit 1, never a panic (`jm completions` panicked with 101)
/// nor a silent success (`--help`, `--version`).
#[test]
fn an_unwritable_stdout_is_an_error() {
    let mut simulate = vec!["simulate"];
    simulate.extend(STEP);
    simulate.extend(["--period", "1"]);
    let cases: [&[&str]; 6] = [
        &["completions", "bash"],
        &["--help"],
        &["--version"],
        &["man"],
        &["demo"],
        &simulate,
    ];
    for args in cases {
        let full = std::fs::File::create("/dev/full").unwrap();
        let o = jm_to(args, full.into());
        refused(&o, 1, "jm: cannot write to stdout: No space left on device");
    }
}

/// A pipe whose reader has gone ends the output quietly, status 0, as
/// `jm … | head` leaves it.
#[test]
fn a_closed_pipe_ends_quietly() {
    for args in [
        &["completions", "bash"][..],
        &["man"],
        &["--help"],
        &["demo"],
    ] {
        let mut child = Command::new(env!("CARGO_BIN_EXE_jm"))
            .args(args)
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        drop(child.stdout.take()); // the reader goes before a byte is read
        let o = child.wait_with_output().unwrap();
        assert_eq!(o.status.code(), Some(0), "{args:?}: {}", stderr(&o));
        assert!(o.stderr.is_empty(), "{args:?}: {}", stderr(&o));
    }
}

/// One check for a mode's period or frequency, worded alike by every
/// subcommand that takes a mode (`jm simulate`, `jm plot`, `jm shapers`)
/// and naming the option given: positive, from 1e-100 to 1e100 (the
/// numeric domain `jm shapers` always enforced; before, `jm simulate`
/// took 1e200 and worded 0 as "the period at least 3.5e-308").
#[test]
fn one_wording_for_a_modes_period_everywhere() {
    let plot_out = std::env::temp_dir()
        .join(format!("jm-domain-{}", std::process::id()))
        .to_str()
        .unwrap()
        .to_string();
    for (flag, what) in [("--period", "period"), ("--frequency", "frequency")] {
        for x in ["0", "-1", "1e200", "1e-101", "1e101", "NaN", "inf"] {
            let want = format!(
                "jm: {flag} {}: the {what} must be positive, from 1e-100 to 1e100\n",
                if x == "inf" { "inf" } else { x }
            );
            let runs: [Vec<&str>; 3] = [
                [&["simulate"][..], &STEP, &[flag, x]].concat(),
                [&["plot"][..], &STEP, &[flag, x, "--out", &plot_out]].concat(),
                vec!["shapers", flag, x],
            ];
            for args in runs {
                let o = jm(&args);
                assert_eq!(o.status.code(), Some(2), "{args:?}");
                assert_eq!(stderr(&o), want, "{args:?}");
                assert!(o.stdout.is_empty());
            }
        }
        // The domain's ends are modes.
        for x in ["1e-100", "1e100"] {
            assert!(jm(&["shapers", flag, x]).status.success(), "{flag} {x}");
        }
    }
    assert!(!std::path::Path::new(&format!("{plot_out}.svg")).exists());
    // A mode too soft to plot: what to change, in the option given.
    for (mode, fix) in [
        (["--period", "1e6"], "use a shorter --period"),
        (["--frequency", "1e-6"], "use a higher --frequency"),
    ] {
        let o = jm(&[&["plot"][..], &STEP, &mode, &["--out", &plot_out]].concat());
        refused(
            &o,
            2,
            &format!("more than 20000 s at 50 points a second (1000000 points): {fix}"),
        );
    }
    // A damping the plant refuses names the option the mode was given by.
    let o = jm(&[
        &["simulate"][..],
        &STEP,
        &["--frequency", "42", "--zeta", "2"],
    ]
    .concat());
    refused(
        &o,
        2,
        "jm: --frequency 42 --zeta 2: the damping ratio must be",
    );
    let o = jm(&[&["simulate"][..], &STEP, &["--period", "1", "--qd", "-1"]].concat());
    refused(&o, 2, "jm: --period 1 --qd -1: the damping ratio must be");
}
