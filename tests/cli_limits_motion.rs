//! The motion's own limits on the command line: `--j-max` (the jerk
//! limit), `--p-min`/`--p-max` (position limits) and `--sync` (how the
//! axes share their time) on `jm calc`, `jm simulate` and `jm plot`, the
//! same per axis (`j_max`, `p_min`, `p_max`) and per job (`sync`) in job
//! files, and what the output reports of them: the JSON's `sync`, each
//! axis's `peak_jerk` and `duration`, the table's `peak_jerk=` lines.
//! (tests/cli_limits.rs is about something else: the edges of the input.)
#![cfg(feature = "cli")]

mod common;
use common::jm_with_stdin;
use jm::{Generator, Move, Profile};
use std::process::Output;

fn jm(args: &[&str]) -> Output {
    jm_with_stdin(args, "")
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Success, and its stdout.
fn ok(o: &Output) -> String {
    assert_eq!(o.status.code(), Some(0), "{}", stderr(o));
    stdout(o)
}

/// Exit status `code`, one line on stderr containing `needle`, nothing
/// on stdout, no panic.
fn refused(o: &Output, code: i32, needle: &str) {
    let e = stderr(o);
    assert_eq!(o.status.code(), Some(code), "{e}");
    assert!(e.contains(needle), "stderr {e:?} lacks {needle:?}");
    assert_eq!(e.lines().count(), 1, "{e}");
    assert!(!e.contains("panicked"), "{e}");
    assert!(o.stdout.is_empty(), "{}", stdout(o));
}

/// `args` split on whitespace, then `extra`.
fn args<'a>(cmd: &'a str, extra: &[&'a str]) -> Vec<&'a str> {
    cmd.split_whitespace()
        .chain(extra.iter().copied())
        .collect()
}

/// The memo's 1-unit step (v_max 0.67, a_max 0.2), TylerB at dt 0.001.
const STEP: &str = "calc --profile TylerB --dt 0.001 --p0 0 --pf 1 --v-max 0.67 --a-max 0.2";

fn json(o: &Output) -> serde_json::Value {
    serde_json::from_str(&ok(o)).expect("JSON")
}

/// The CSV's rows as numbers (the header line dropped).
fn csv_rows(text: &str) -> Vec<Vec<f64>> {
    text.lines()
        .skip(1)
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect()
}

/// TylerB's 1-unit step with `--j-max 0.05` at dt 0.001 takes 10.018 s
/// (the library's answer, n·dt as one product), 6.4 s without; the JSON's
/// peak jerk is within the limit (and above it without), and the table
/// says it under the axis's values. Between any two rows the acceleration
/// changes by at most j_max·dt: each row's `a` is the memo's fit over its
/// step, a mean of the plan's acceleration over the step with a
/// non-negative weight (the second difference of the positions), the same
/// weight a step later on the next row, and the last row is the exact end
/// state, within j_max·dt of the last step's mean (1e-12 for the rounding
/// of the printed doubles).
#[test]
fn j_max_known_answer() {
    let doc = json(&jm(&args(STEP, &["--j-max", "0.05", "--format", "json"])));
    let t = doc["duration"].as_f64().unwrap();
    assert_eq!(t, 10018. * 0.001);
    assert_eq!(doc["n_t"], 10018);
    let lib = Generator::new(Profile::TylerB, 0.001)
        .axis(Move::new(0.0, 1.0, 0.67, 0.2).jerk_limit(0.05))
        .fastest_time()
        .unwrap();
    assert_eq!(t, lib);
    let peak = doc["axes"][0]["peak_jerk"].as_f64().unwrap();
    assert!(peak <= 0.05 && peak > 0.049, "{peak}");
    assert_eq!(doc["axes"][0]["duration"].as_f64(), Some(t));
    let free = json(&jm(&args(STEP, &["--format", "json"])));
    assert!(free["axes"][0]["peak_jerk"].as_f64().unwrap() > 0.2);
    assert!(free["duration"].as_f64().unwrap() < 6.5);

    let table = ok(&jm(&args(STEP, &["--j-max", "0.05", "--rows", "2"])));
    let lines: Vec<&str> = table.lines().collect();
    assert!(lines[5].starts_with("  x="), "{table}");
    assert_eq!(lines[6], "  peak_jerk=0.05", "{table}");
    assert!(!table.contains("sync="), "time is not said: {table}");

    let rows = csv_rows(&ok(&jm(&args(
        STEP,
        &["--j-max", "0.05", "--format", "csv"],
    ))));
    assert_eq!(rows.len(), 10019);
    let worst = rows
        .windows(2)
        .map(|w| (w[1][3] - w[0][3]).abs() / 0.001)
        .fold(0., f64::max);
    assert!(worst <= 0.05 + 1e-12 && worst > 0.04, "{worst}");
}

/// TylerA and TylerAC step their acceleration: `--j-max` is bad input,
/// exit status 2 with the library's message; in the JSON their peak jerk
/// is null (infinite), in the table `inf`.
#[test]
fn tyler_a_refuses_a_jerk_limit() {
    for profile in ["TylerA", "TylerAC"] {
        let cmd =
            format!("calc --profile {profile} --dt 0.01 --p0 0 --pf 1 --v-max 0.67 --a-max 0.2");
        let o = jm(&args(&cmd, &["--j-max", "0.05"]));
        refused(
            &o,
            2,
            "jm: jmlJerkProfileError: axis 0: a jerk limit needs a smooth profile",
        );
        assert!(stderr(&o).contains("TylerA's and TylerAC's acceleration steps"));
        let doc = json(&jm(&args(&cmd, &["--format", "json"])));
        assert!(doc["axes"][0]["peak_jerk"].is_null(), "{profile}");
        assert!(ok(&jm(&args(&cmd, &["--rows", "1"]))).contains("\n  peak_jerk=inf\n"));
    }
    let o = jm(&args(STEP, &["--j-max", "0"]));
    refused(
        &o,
        2,
        "jmlNegJmaxError: axis 0: j_max must be positive and finite, got 0",
    );
}

/// Three axes of different limits on one straight line (`--sync phase`):
/// every CSV row is on the line from start to target, to 1e-9 of |Δp|;
/// the JSON and the table say "phase". Without it (time) the path leaves
/// the line by far more, so the check could fail.
#[test]
fn sync_phase_output_on_the_line() {
    let cmd = "calc --profile TylerB --dt 0.01 --p0 0,5,-1 --pf 1,3,-0.5 --v-max 0.67,0.5,0.2 --a-max 0.2,0.3,0.05";
    let (p0, dp) = ([0., 5., -1.], [1., -2., 0.5]);
    let len = dp.iter().map(|d| d * d).sum::<f64>().sqrt();
    let off_line = |text: &str| {
        csv_rows(text)
            .iter()
            .map(|r| {
                let rel: Vec<f64> = (0..3).map(|i| r[1 + 3 * i] - p0[i]).collect();
                let s = (0..3).map(|i| rel[i] * dp[i]).sum::<f64>() / (len * len);
                let d2: f64 = (0..3).map(|i| (rel[i] - s * dp[i]).powi(2)).sum();
                d2.sqrt() / len
            })
            .fold(0., f64::max)
    };
    let phase = ok(&jm(&args(cmd, &["--sync", "phase", "--format", "csv"])));
    assert!(off_line(&phase) <= 1e-9, "{}", off_line(&phase));
    let time = ok(&jm(&args(cmd, &["--format", "csv"])));
    assert!(off_line(&time) > 1e-3, "{}", off_line(&time));

    let doc = json(&jm(&args(cmd, &["--sync", "phase", "--format", "json"])));
    assert_eq!(doc["sync"], "phase");
    assert_eq!(json(&jm(&args(cmd, &["--format", "json"])))["sync"], "time");
    let table = ok(&jm(&args(cmd, &["--sync", "phase", "--rows", "1"])));
    assert_eq!(table.lines().nth(3), Some("sync=phase"), "{table}");
    // A start velocity off the line: phase does not apply, and it says time.
    let off = jm(&args(
        cmd,
        &["--v0", "0,0.1,0", "--sync", "phase", "--format", "json"],
    ));
    assert_eq!(json(&off)["sync"], "time");
}

/// `--sync none`: each axis at its own fastest time, reported in the JSON
/// and the table; with time every axis has the common T.
#[test]
fn sync_none_gives_each_axis_its_duration() {
    let cmd =
        "calc --profile TylerA --dt 0.1 --p0 0,0 --pf 1,0.25 --v-max 0.67,0.67 --a-max 0.2,0.2";
    let doc = json(&jm(&args(cmd, &["--sync", "none", "--format", "json"])));
    assert_eq!(doc["sync"], "none");
    let d: Vec<f64> = (0..2)
        .map(|i| doc["axes"][i]["duration"].as_f64().unwrap())
        .collect();
    assert!(
        (d[0] - 4.5).abs() < 1e-9 && (d[1] - 2.3).abs() < 1e-9,
        "{d:?}"
    );
    assert_eq!(doc["duration"].as_f64(), Some(d[0]));
    let table = ok(&jm(&args(cmd, &["--sync", "none", "--rows", "1"])));
    assert!(
        table.contains("\n  peak_jerk=inf duration=2.3\n"),
        "{table}"
    );
    let time = json(&jm(&args(cmd, &["--format", "json"])));
    assert_eq!(time["axes"][1]["duration"], time["duration"]);
}

/// A `--sync` that is no mode is clap's usage error, naming the three.
#[test]
fn bad_sync_value() {
    let o = jm(&args(STEP, &["--sync", "fast"]));
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert!(
        e.contains("invalid value 'fast' for '--sync <SYNC>'"),
        "{e}"
    );
    assert!(e.contains("[possible values: time, phase, none]"), "{e}");
    assert!(o.stdout.is_empty());
}

/// From 0.6 units/s toward 1 the fastest TylerB plan overshoots past 2.12;
/// with `--p-max 2` every printed row stays at or below 2 within the
/// table's fit of the plan (J (dt/2)³/(9√3), J the JSON's peak jerk, plus
/// the range's rounding, some ulps of 2), and the plan is longer. A start that cannot
/// stop below 1.7 is refused (exit 1: usable input jm cannot meet).
#[test]
fn p_max_keeps_every_row_inside() {
    let cmd = "calc --profile TylerB --dt 0.01 --p0 0 --v0 0.6 --pf 1 --v-max 0.67 --a-max 0.2";
    let free = csv_rows(&ok(&jm(&args(cmd, &["--format", "csv"]))));
    assert!(free.iter().any(|r| r[1] > 2.12));
    let limits = ["--p-min", "0", "--p-max", "2"];
    let doc = json(&jm(&args(
        cmd,
        &[&limits[..], &["--format", "json"]].concat(),
    )));
    let j = doc["axes"][0]["peak_jerk"].as_f64().unwrap();
    // The range's rounding at the bound 2 (p0 = 0, pf = 1): 4 ulps of 2 and
    // 64 of its reach, 2.
    let fit = j * 0.005f64.powi(3) / (9. * 3f64.sqrt()) + (4. + 64.) * f64::EPSILON * 2.;
    let kept = csv_rows(&ok(&jm(&args(
        cmd,
        &[&limits[..], &["--format", "csv"]].concat(),
    ))));
    assert!(kept.len() > free.len());
    for r in &kept {
        assert!(r[1] <= 2. + fit && r[1] >= -fit, "{r:?} (fit {fit:e})");
    }
    assert!(kept.iter().any(|r| r[1] > 1.99), "the limit binds");

    let o = jm(&args(cmd, &["--p-min", "0", "--p-max", "1.7"]));
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).starts_with("jm: jmlOutsideError: axis 0: the start's velocity v0 0.6"));
    // Limits that leave out the target: bad input.
    let o = jm(&args(cmd, &["--p-min", "0", "--p-max", "0.5"]));
    refused(
        &o,
        2,
        "jmlPosLimitsError: axis 0: pf 1 is outside the position limits",
    );
}

/// The per-axis forms: `none` for an axis without, one value per axis;
/// `--p-min` or `--p-max` alone, or `none` on one side, a bound on the
/// other side only.
#[test]
fn per_axis_limit_flags() {
    let two = "calc --profile TylerB --dt 0.01 --p0 0,0 --pf 1,0.5 --v-max 0.67,0.67 --a-max 0.2,0.2 --format json";
    let doc = json(&jm(&args(two, &["--j-max", "0.05,none"])));
    assert!(doc["axes"][0]["peak_jerk"].as_f64().unwrap() <= 0.05);
    // Axis 1 has no limit of its own: the library's time for the same pair.
    let lib = Generator::new(Profile::TylerB, 0.01)
        .axes([
            Move::new(0.0, 1.0, 0.67, 0.2).jerk_limit(0.05),
            Move::new(0.0, 0.5, 0.67, 0.2),
        ])
        .fastest_time()
        .unwrap();
    assert_eq!(doc["duration"].as_f64(), Some(lib));
    let both = json(&jm(&args(two, &["--j-max", "0.05,0.001"])));
    assert!(
        both["duration"].as_f64().unwrap() > lib,
        "axis 1's limit binds"
    );
    let o = jm(&args(two, &["--j-max", "0.05"]));
    refused(&o, 2, "--j-max has 1 values, --p0 has 2: give one per axis");
    let o = jm(&args(two, &["--j-max", "0.05,fast"]));
    refused(&o, 2, "--j-max 0.05,fast: `fast` is not a number or none");
    // A side given alone, or `none` on one side, is a bound on the other
    // only: the library's time with that side infinite.
    let one_sided = |limits: [(f64, f64); 2]| {
        Generator::new(Profile::TylerB, 0.01)
            .axes([
                Move::new(0.0, 1.0, 0.67, 0.2)
                    .velocities(0.6, 0.0)
                    .position_limits(limits[0].0, limits[0].1),
                Move::new(0.0, 0.5, 0.67, 0.2).position_limits(limits[1].0, limits[1].1),
            ])
            .fastest_time()
            .unwrap()
    };
    let (inf, lim) = (f64::INFINITY, 1.9);
    let doc = json(&jm(&args(
        two,
        &["--v0", "0.6,0", "--p-min", "0,none", "--p-max", "1.9,1.9"],
    )));
    let lib = one_sided([(0.0, lim), (-inf, lim)]);
    assert_eq!(doc["duration"].as_f64(), Some(lib));
    let doc = json(&jm(&args(two, &["--v0", "0.6,0", "--p-max", "1.9,none"])));
    assert_eq!(
        doc["duration"].as_f64(),
        Some(lib),
        "the lower side never binds"
    );
    let free = json(&jm(&args(two, &["--v0", "0.6,0"])));
    assert!(
        lib > free["duration"].as_f64().unwrap(),
        "the bound above binds"
    );
    let doc = json(&jm(&args(two, &["--v0", "0.6,0", "--p-min", "0,0"])));
    assert_eq!(doc["duration"], free["duration"]);
    let fine = jm(&args(two, &["--p-min", "none,-1", "--p-max", "none,1"]));
    assert_eq!(json(&fine)["sync"], "time");
}

/// A job file's `j_max`, `p_min`, `p_max` (per axis) and `sync` (per job)
/// give the output the flags give, byte for byte, in TOML and in JSON (a
/// `p_min` alone too); an unknown `sync` is refused with the file named.
#[test]
fn job_file_fields() {
    let toml = "profile = \"TylerB\"\ndt = 0.01\nsync = \"phase\"\n\
        [[axis]]\np0 = 0\npf = 1\nv_max = 0.67\na_max = 0.2\nj_max = 0.1\np_min = -0.5\np_max = 1.5\n\
        [[axis]]\np0 = 0\npf = -2\nv_max = 0.67\na_max = 0.2\n";
    let flags =
        "calc --profile TylerB --dt 0.01 --p0 0,0 --pf 1,-2 --v-max 0.67,0.67 --a-max 0.2,0.2 \
        --j-max 0.1,none --p-min -0.5,none --p-max 1.5,none --sync phase --format json";
    let want = ok(&jm(&args(flags, &[])));
    let doc: serde_json::Value = serde_json::from_str(&want).unwrap();
    assert_eq!(doc["sync"], "phase");
    assert!(doc["axes"][0]["peak_jerk"].as_f64().unwrap() <= 0.1);
    let got = ok(&jm_with_stdin(
        &["calc", "--job", "-", "--format", "json"],
        toml,
    ));
    assert_eq!(got, want);
    let as_json = r#"{"profile": "TylerB", "dt": 0.01, "sync": "phase", "axis": [
        {"p0": 0, "pf": 1, "v_max": 0.67, "a_max": 0.2, "j_max": 0.1, "p_min": -0.5, "p_max": 1.5},
        {"p0": 0, "pf": -2, "v_max": 0.67, "a_max": 0.2}]}"#;
    assert_eq!(
        ok(&jm_with_stdin(
            &["calc", "--job", "-", "--format", "json"],
            as_json
        )),
        want
    );
    // Without the fields: the flags without them.
    let plain = toml
        .replace("sync = \"phase\"\n", "")
        .replace("j_max = 0.1\np_min = -0.5\np_max = 1.5\n", "");
    let flags_plain = "calc --profile TylerB --dt 0.01 --p0 0,0 --pf 1,-2 --v-max 0.67,0.67 --a-max 0.2,0.2 --format json";
    assert_eq!(
        ok(&jm_with_stdin(
            &["calc", "--job", "-", "--format", "json"],
            &plain
        )),
        ok(&jm(&args(flags_plain, &[])))
    );

    // p_min alone: a bound below only, as the flag alone gives.
    let alone = toml.replace("p_max = 1.5\n", "");
    let flags_alone = flags.replace(" --p-max 1.5,none", "");
    assert_eq!(
        ok(&jm_with_stdin(
            &["calc", "--job", "-", "--format", "json"],
            &alone
        )),
        ok(&jm(&args(&flags_alone, &[])))
    );
    let bad = toml.replace("\"phase\"", "\"fast\"");
    let o = jm_with_stdin(&["calc", "--job", "-"], &bad);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    let e = stderr(&o);
    assert!(
        e.contains("fast") && e.contains("time") && e.contains("phase") && e.contains("none"),
        "{e}"
    );
    // The flags belong to the flags' job: with --job every one of them is
    // a usage error (none is dropped in silence).
    for flag in [
        "--sync=none",
        "--time=11.66",
        "--dt=0.05",
        "--tf=1",
        "--v0=0.1",
        "--v-max=1",
        "--a-max=1",
        "--shaper-vtol=0.1",
        "--p-min=-1",
    ] {
        let o = jm_with_stdin(&["calc", "--job", "-", flag], toml);
        assert_eq!(o.status.code(), Some(2), "{flag}");
        assert!(
            stderr(&o).contains("cannot be used with"),
            "{flag}: {}",
            stderr(&o)
        );
    }
}

/// `jm simulate` and `jm plot` take the same move flags: the jerk-limited
/// step's simulation lasts 10.018 s too, and TylerA refuses the limit there
/// as in `jm calc`.
#[test]
fn simulate_and_plot_take_the_flags() {
    let sim = "simulate --profile TylerB --dt 0.001 --p0 0 --pf 1 --v-max 0.67 --a-max 0.2 --period 1 --json";
    let doc = json(&jm(&args(sim, &["--j-max", "0.05"])));
    assert_eq!(doc["duration"].as_f64(), Some(10018. * 0.001));
    let dir = std::env::temp_dir().join(format!("jm-cli-limits-motion-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("step");
    let plot = [
        &["plot"][..],
        &common::step_flags("0.02"),
        &["--j-max", "0.05", "--out", out.to_str().unwrap()],
    ]
    .concat();
    let o = jm(&plot);
    refused(&o, 2, "jmlJerkProfileError");
    let _ = std::fs::remove_dir_all(&dir);
}

/// The manual pages and the completions have the new options: `jm man
/// calc` documents each, and bash completes `--sync` with its three values
/// for each of calc, simulate and plot.
#[test]
fn man_and_completions_have_the_flags() {
    let page = ok(&jm(&["man", "calc"]));
    for flag in [r"\-\-j\-max", r"\-\-p\-min", r"\-\-p\-max", r"\-\-sync"] {
        assert!(page.contains(flag), "jm man calc lacks {flag}");
    }
    let bash = ok(&jm(&["completions", "bash"]));
    assert_eq!(bash.matches("compgen -W \"time phase none\"").count(), 3);
}
