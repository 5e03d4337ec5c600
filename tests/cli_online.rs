//! Planning from a state on the command line: `jm calc --a0` starts the
//! move at a given acceleration (and prints what it always did without
//! it), and `jm online` replays a file of targets through the online
//! planner, cycle by cycle, feeding each command back.
#![cfg(feature = "cli")]

mod common;
use common::jm_with_stdin;
use jm::{Generator, Move, Profile};
use std::process::{Command, Output, Stdio};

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

/// One line on stderr containing `needle`, exit status 2, nothing on
/// stdout, no panic.
fn assert_bad_input(o: &Output, needle: &str) {
    assert_eq!(o.status.code(), Some(2), "{}", stderr(o));
    let e = stderr(o);
    assert!(e.contains(needle), "stderr {e:?} lacks {needle:?}");
    assert_eq!(e.lines().count(), 1, "{e}");
    assert!(!e.contains("panicked"), "{e}");
    assert!(o.stdout.is_empty(), "{}", stdout(o));
}

fn temp(name: &str, text: &str) -> String {
    let dir = std::env::temp_dir().join(format!("jm-online-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p.to_string_lossy().into_owned()
}

/// The rows of a CSV with a header, as numbers.
fn rows(csv: &str) -> (Vec<String>, Vec<Vec<f64>>) {
    let mut lines = csv.lines();
    let header = lines.next().unwrap().split(',').map(String::from).collect();
    let rows = lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    (header, rows)
}

const STEP_B: [&str; 12] = [
    "--profile",
    "TylerB",
    "--dt",
    "0.01",
    "--p0",
    "0",
    "--pf",
    "1",
    "--v-max",
    "0.67",
    "--a-max",
    "0.2",
];

/// `--a0` starts the table at the given acceleration. The plan starts at
/// exactly `a0`; the table's first row is the memo's parabola through the
/// positions at 0, dt/2 and dt, whose `A` is a mean of the acceleration over
/// the first step (weighted by a tent, so between its values at 0 and dt
/// while it falls monotonically, as the lead-in's blend does). The table is
/// the library's for `Move::initial_accel`, value for value.
#[test]
fn a0_starts_the_table_at_the_given_acceleration() {
    let csv = ok(&jm(&[
        &["calc"][..],
        &STEP_B,
        &["--a0", "0.1", "--format", "csv"],
    ]
    .concat()));
    let (header, table) = rows(&csv);
    assert_eq!(header, ["t", "p_0", "v_0", "a_0"]);
    let first = &table[0];
    let m = Move::new(0.0, 1.0, 0.67, 0.2).initial_accel(0.1);
    let g = Generator::new(Profile::TylerB, 0.01).axis(m);
    let plan = g.plan().unwrap();
    let (a_0, a_dt) = (
        plan.eval_axis(0, 0.0).unwrap().a,
        plan.eval_axis(0, 0.01).unwrap().a,
    );
    assert_eq!(a_0, 0.1);
    assert!(a_dt < a_0, "the blend falls: {a_dt}");
    assert!(
        a_dt <= first[3] && first[3] <= a_0,
        "A[0] = {} outside [{a_dt}, {a_0}]",
        first[3]
    );
    // The blend falls by a(0) - a(dt), 0.0006 over this step, and the
    // fit lies within that: within 1% of a0.
    assert!((first[3] - 0.1).abs() < 1e-3, "{}", first[3]);
    // Without --a0 the move starts from rest: the same row's A is the
    // fit of TylerB's own start, far from 0.1.
    let (_, rest) = rows(&ok(&jm(
        &[&["calc"][..], &STEP_B, &["--format", "csv"]].concat()
    )));
    assert!(rest[0][3].abs() < 0.01, "{}", rest[0][3]);
    assert_is_table_of(&table, &g);
}

/// The CSV rows (the last is the end state) are the library's table for
/// `g`, value for value.
fn assert_is_table_of(table: &[Vec<f64>], g: &Generator) {
    let t = g.fastest().unwrap();
    assert_eq!(table.len(), t.n_t() + 1);
    for (i, axis) in t.axes().iter().enumerate() {
        for (j, row) in table[..t.n_t()].iter().enumerate() {
            let lib = [
                axis.positions()[j],
                axis.velocities()[j],
                axis.accelerations()[j],
            ];
            assert_eq!(row[1 + 3 * i..4 + 3 * i], lib, "axis {i} row {j}");
        }
    }
}

/// One value per axis, as the other per-axis flags; a job file's `a0` per
/// axis is the same as the flag, and the wrong count is an error.
#[test]
fn a0_per_axis_from_flags_and_job_files() {
    let flags = [
        "calc",
        "--profile",
        "SvH4",
        "--dt",
        "0.05",
        "--p0",
        "0,2",
        "--pf",
        "1,0",
        "--v-max",
        "0.67,0.5",
        "--a-max",
        "0.2,0.3",
        "--a0",
        "0.05,-0.2",
        "--format",
        "csv",
    ];
    let csv = ok(&jm(&flags));
    let (_, table) = rows(&csv);
    let g = Generator::new(Profile::SvH4, 0.05).axes([
        Move::new(0.0, 1.0, 0.67, 0.2).initial_accel(0.05),
        Move::new(2.0, 0.0, 0.5, 0.3).initial_accel(-0.2),
    ]);
    assert_is_table_of(&table, &g);
    // Each axis's first A between its acceleration at 0 and at dt (the
    // first step's tent-weighted mean; both blends are monotone).
    let plan = g.plan().unwrap();
    for (i, a0) in [(0, 0.05), (1, -0.2)] {
        let at = |t| plan.eval_axis(i, t).unwrap().a;
        assert_eq!(at(0.0), a0);
        let (lo, hi) = (at(0.0).min(at(0.05)), at(0.0).max(at(0.05)));
        let a = table[0][3 + 3 * i];
        assert!(lo <= a && a <= hi, "axis {i}: {a} outside [{lo}, {hi}]");
    }
    let job = "profile = \"SvH4\"\ndt = 0.05\n\
               [[axis]]\np0 = 0.0\npf = 1.0\nv_max = 0.67\na_max = 0.2\na0 = 0.05\n\
               [[axis]]\np0 = 2.0\npf = 0.0\nv_max = 0.5\na_max = 0.3\na0 = -0.2\n";
    let o = jm_with_stdin(&["calc", "--job", "-", "--format", "csv"], job);
    assert_eq!(ok(&o), csv);
    let o = jm(&[&["calc"][..], &STEP_B, &["--a0", "0.1,0.2"]].concat());
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("--a0 has 2 values, --p0 has 1"),
        "{}",
        stderr(&o)
    );
}

/// Without `--a0` every output is what the command printed before the
/// flag existed: the files in tests/golden/cli were written by that
/// binary, before any of this file's commands could start from a state.
/// (Fields joined since, and those golden files were rewritten by the
/// binary then, each differing from the old one by them alone: the JSON
/// axis header's `peak_jerk`; later the JSON's `sync` and each axis's
/// `duration`, and the table's `  peak_jerk=…` line per axis. The Posicast
/// axis's `peak_jerk` then became its command's own, 0.19423, from its
/// inner move's 0.23184: the two impulses 0.539 and 0.461, half a period
/// apart, add the inner move's jerk pulse, `0.23184 sin(2π s/t1)` with
/// `t1 = 2.7101`, at a phase of `2π·0.5/t1`, to an amplitude of
/// `0.23184·|0.539 + 0.461 e^{iφ}| = 0.19423`.)
#[test]
fn without_a0_the_output_is_unchanged() {
    let cases = [
        ("tylerc_table", "calc --profile TylerC --dt 0.2 --p0 0 --pf 2 --vf 0.1 --af 0.01 --v-max 0.67 --a-max 0.2"),
        ("svh4_two_axes_csv", "calc --profile SvH4 --dt 0.25 --p0 0,1 --v0 0.05,0 --pf 1,0 --vf 0,-0.02 --v-max 0.67,0.5 --a-max 0.2,0.3 --format csv"),
        ("posicast_json", "calc --profile TylerB --dt 0.2 --p0 0 --pf 1 --v-max 0.67 --a-max 0.2 --posicast-period 1 --posicast-zeta 0.05 --format json"),
        ("zvd_table", "calc --profile TylerA --dt 0.1 --p0 0 --pf 1 --v-max 0.67 --a-max 0.2 --shaper zvd --shaper-period 0.8 --rows -5"),
        ("svh3_simulate_json", "simulate --profile SvH3 --dt 0.05 --p0 0 --pf 1 --v-max 0.67 --a-max 0.2 --period 1 --zeta 0.02 --json"),
        ("tylerac_moving_csv", "calc --profile TylerAC --dt 0.5 --p0 0 --pf 10 --vf 0.5 --af 0.02 --tf 30 --v-max 1 --a-max 0.2 --format csv"),
        ("job_table", "calc --job examples/job.toml --rows -50"),
    ];
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/golden/cli");
    for (name, cmd) in cases {
        let want = std::fs::read_to_string(dir.join(format!("{name}.txt"))).unwrap();
        assert!(want.len() > 200, "{name}");
        let args: Vec<&str> = cmd.split_whitespace().collect();
        assert_eq!(ok(&jm(&args)), want, "{name}: jm {cmd}");
    }
}

/// The example's flags (docs/cli.md) at the control period `dt`.
fn retarget(dt: &str) -> Vec<String> {
    [
        "online",
        "examples/retarget.csv",
        "--profile",
        "TylerB",
        "--dt",
        dt,
        "--v-max",
        "0.67",
        "--a-max",
        "0.2",
        "--p0",
        "0",
    ]
    .map(String::from)
    .to_vec()
}

fn run(args: &[String]) -> Output {
    jm(&args.iter().map(String::as_str).collect::<Vec<_>>())
}

/// The example re-targets a TylerB move at t = 2 and t = 4: the output
/// starts at the given state, re-plans exactly at 0, 2 and 4, stays
/// within the limits (to the rounding of the shapes' peaks), and stops at
/// the first cycle on the last target, at rest.
#[test]
fn online_replays_the_example_onto_its_last_target() {
    let csv = ok(&run(&retarget("0.01")));
    let (header, table) = rows(&csv);
    assert_eq!(header, ["t", "p_0", "v_0", "a_0", "replanned", "carried_0"]);
    assert_eq!(table[0], [0.0, 0.0, 0.0, 0.0, 1.0, 0.0]);
    for (k, row) in table.iter().enumerate() {
        assert_eq!(row[0], k as f64 * 0.01, "row {k}: t is k*dt");
        assert!(row[4] == 0.0 || row[4] == 1.0, "{row:?}");
        assert!(row[2].abs() <= 0.67 * (1. + 1e-12), "{row:?}");
        assert!(row[3].abs() <= 0.2 * (1. + 1e-12), "{row:?}");
    }
    let replanned: Vec<usize> = (0..table.len()).filter(|&k| table[k][4] == 1.).collect();
    assert_eq!(replanned, [0, 200, 400]);
    let last = table.last().unwrap();
    assert_eq!(last[1..4], [0.5, 0.0, 0.0], "{last:?}");
    // It stops on arrival: a cycle earlier the axis was still moving.
    let before = &table[table.len() - 2];
    assert!(before[1] != 0.5 || before[2] != 0.0, "{before:?}");
    // Re-targeted to 1.5 before it reached 1, it went on past 1, and at
    // speed when sent back to 0.5 it braked beyond 1.5 before returning.
    let peak = table.iter().map(|r| r[1]).fold(f64::MIN, f64::max);
    assert!(
        table[400][1] > 0.5 && table[400][2] > 0.3,
        "{:?}",
        table[400]
    );
    assert!(peak > 1.5, "{peak}");
}

/// `carried_K` is how long the plan in force goes on with the region its
/// previous plan was in: the first plan, from rest, carries nothing; the
/// re-target at 2, mid-rise, carries on the first plan's rise, whose
/// commands are then the first plan's own (the same run with the first
/// target alone, to the rounding of the region's other formula); the
/// value holds till the next plan; TylerA carries nothing.
#[test]
fn online_says_how_long_a_plan_carries_on_its_region() {
    let (_, table) = rows(&ok(&run(&retarget("0.01"))));
    let carried: Vec<f64> = table.iter().map(|r| r[5]).collect();
    for k in 1..table.len() {
        if table[k][4] == 0. {
            assert_eq!(
                carried[k],
                carried[k - 1],
                "row {k}: held till the next plan"
            );
        }
    }
    assert_eq!(carried[0], 0.);
    let c = carried[200];
    let steps = (c / 0.01).round() as usize;
    assert!(
        c > 0. && (c / 0.01 - steps as f64).abs() < 1e-9,
        "{c}: whole steps"
    );
    // The first target alone, over the same cycles.
    let alone = temp("first.csv", "t,pf_0\n0,1\n");
    let mut args = retarget("0.01");
    args[1] = alone;
    args.extend(["--duration", "4"].map(String::from));
    let (_, first) = rows(&ok(&run(&args)));
    // The row printed at a cycle is the command of the cycle before, so
    // the carried commands are the rows after the re-plan's, to its end.
    for k in 201..=200 + steps {
        let (a, b) = (&table[k], &first[k]);
        let d = (a[1] - b[1])
            .abs()
            .max((a[2] - b[2]).abs())
            .max((a[3] - b[3]).abs());
        assert!(d <= 1e-12, "row {k}: {a:?}, the first plan {b:?}");
    }
    // After it the new plan heads for the farther target.
    let k = 200 + steps + 50;
    assert!(
        table[k][1] - first[k][1] > 1e-6,
        "{:?} {:?}",
        table[k],
        first[k]
    );
    // TylerA steps to its accelerations: it carries on nothing.
    let mut a = retarget("0.01");
    a[3] = "TylerA".into();
    let (_, table_a) = rows(&ok(&run(&a)));
    assert!(
        table_a.iter().all(|r| r[5] == 0.),
        "TylerA carried on a region"
    );
    assert_eq!(table_a.iter().filter(|r| r[4] == 1.).count(), 3);
}

/// Two axes, a moving target and a shaped axis: each axis starts at its
/// state, re-plans only where a target row changes, and ends on the last
/// target moving on at its velocity; `--json` holds the CSV's columns.
#[test]
fn online_moving_targets_shaped_and_json() {
    let file = temp(
        "moving.csv",
        "t,pf_0,vf_1,pf_1\n0,1,0,0\n1.5,1.5,0.1,-1\n# a comment\n\n3.25,2,0.05,0\n",
    );
    let args = [
        "online",
        &file,
        "--profile",
        "SvH4",
        "--dt",
        "0.01",
        "--v-max",
        "0.67,1",
        "--a-max",
        "0.2,0.5",
        "--p0",
        "0,0.5",
        "--v0",
        "0,-0.1",
        "--shaper",
        "zvd,none",
        "--shaper-period",
        "1,0",
    ];
    let csv = ok(&jm(&args));
    let (header, table) = rows(&csv);
    assert_eq!(header.len(), 1 + 3 * 2 + 1 + 2);
    assert_eq!(header[7..], ["replanned", "carried_0", "carried_1"]);
    assert_eq!(table[0][..7], [0.0, 0.0, 0.0, 0.0, 0.5, -0.1, 0.0]);
    let replanned: Vec<usize> = (0..table.len()).filter(|&k| table[k][7] == 1.).collect();
    assert_eq!(replanned, [0, 150, 325]);
    for row in &table {
        assert!(row[2].abs() <= 0.67 * (1. + 1e-9), "{row:?}");
        assert!(row[3].abs() <= 0.2 * (1. + 1e-9), "{row:?}");
        assert!(row[5].abs() <= 1. * (1. + 1e-9), "{row:?}");
        assert!(row[6].abs() <= 0.5 * (1. + 1e-9), "{row:?}");
    }
    // Axis 1's last target: 0 at 3.25, moving at 0.05.
    let last = table.last().unwrap();
    let t_end = last[0];
    assert!(t_end > 3.25 + 1.0, "{t_end}");
    assert!(
        (last[1] - 2.0).abs() < 1e-12 && last[2].abs() < 1e-12,
        "{last:?}"
    );
    let p1 = 0.05 * (t_end - 3.25);
    assert!((last[4] - p1).abs() < 1e-9, "{} vs {p1}", last[4]);
    assert!(
        (last[5] - 0.05).abs() < 1e-12 && last[6].abs() < 1e-9,
        "{last:?}"
    );

    let j: serde_json::Value =
        serde_json::from_str(&ok(&jm(&[&args[..], &["--json"]].concat()))).unwrap();
    assert_eq!(j["dt"], 0.01);
    assert_eq!(j["t_first"], 0.0);
    assert_eq!(j["cycles"].as_u64(), Some(table.len() as u64));
    assert_eq!(j["replans"], 3);
    // The numbers as written (serde_json's reader may round the last
    // digit; Rust's reads them back exactly, as it reads the CSV).
    let text = stdout(&jm(&[&args[..], &["--json"]].concat()));
    let arrays = |key: &str| -> Vec<Vec<f64>> {
        text.split(&format!("\"{key}\":["))
            .skip(1)
            .map(|rest| {
                let body = &rest[..rest.find(']').unwrap()];
                body.split(',').map(|x| x.parse().unwrap()).collect()
            })
            .collect()
    };
    let csv_col = |c: usize| table.iter().map(|r| r[c]).collect::<Vec<_>>();
    assert_eq!(arrays("t"), [csv_col(0)]);
    for (k, key) in ["p", "v", "a"].iter().enumerate() {
        let cols = arrays(key);
        assert_eq!(cols.len(), 2, "{key}");
        for (i, c) in cols.iter().enumerate() {
            assert_eq!(*c, csv_col(1 + 3 * i + k), "axis {i} {key}");
        }
    }
    assert_eq!(arrays("carried"), [csv_col(8), csv_col(9)]);
    let flags: Vec<bool> = j["replanned"]
        .as_array()
        .unwrap()
        .iter()
        .map(|b| b.as_bool().unwrap())
        .collect();
    assert_eq!(
        flags,
        csv_col(7).iter().map(|&x| x == 1.).collect::<Vec<_>>()
    );
}

/// `--duration` prints the cycles up to that time after the first row,
/// past arrival or short of it; `-` reads the targets from stdin; the
/// default start is at rest on the first row's target.
#[test]
fn online_duration_stdin_and_default_start() {
    let text = std::fs::read_to_string("examples/retarget.csv").unwrap();
    let mut args = retarget("0.1");
    args[1] = "-".into();
    let from_stdin = jm_with_stdin(&args.iter().map(String::as_str).collect::<Vec<_>>(), &text);
    assert_eq!(ok(&from_stdin), ok(&run(&retarget("0.1"))));

    let mut long = retarget("0.1");
    long.extend(["--duration".into(), "30".into()]);
    let (_, table) = rows(&ok(&run(&long)));
    assert_eq!(table.len(), 301);
    assert_eq!(table[300][..4], [300. * 0.1, 0.5, 0.0, 0.0]);
    let mut short = retarget("0.1");
    short.extend(["--duration".into(), "2.55".into()]);
    let (_, table) = rows(&ok(&run(&short)));
    assert_eq!(table.len(), 26, "cycles 0 to 25, at or before 2.55");

    // No --p0: at rest on the first target, where the first plan is empty.
    let file = temp("still.csv", "t,pf_0\n5,1\n");
    let csv = ok(&jm(&[
        "online",
        &file,
        "--profile",
        "SvH3",
        "--dt",
        "0.1",
        "--v-max",
        "1",
        "--a-max",
        "1",
    ]));
    let (_, table) = rows(&csv);
    assert_eq!(table[0], [5.0, 1.0, 0.0, 0.0, 1.0, 0.0]);
    assert!(table.iter().all(|r| r[1..4] == [1.0, 0.0, 0.0]), "{csv}");
}

/// A malformed target file is an error naming its line (and column), exit
/// 2, with nothing printed; so is a target the planner refuses, naming the
/// row in force.
#[test]
fn online_errors_name_the_line_and_column() {
    let flags = [
        "--profile",
        "TylerB",
        "--dt",
        "0.1",
        "--v-max",
        "0.67",
        "--a-max",
        "0.2",
    ];
    let cases = [
        (
            "t,pf_0\n0,1\n1,x\n",
            "line 3, column 2 (pf_0): \"x\" is not a finite number",
        ),
        (
            "t,pf_0\n0,1\n1,inf\n",
            "line 3, column 2 (pf_0): \"inf\" is not a finite number",
        ),
        (
            "# c\nt,pf_0\n0,1\n1,2,3\n",
            "line 4: 3 columns, the header has 2",
        ),
        (
            "t,pf_0\n0,1\n0,2\n",
            "line 3, column 1 (t): 0 is not after the previous row's 0",
        ),
        ("0,1\n1,2\n", "line 1: give a header row first"),
        (
            "t,pos\n0,1\n",
            "line 1, column 2: `pos` is not a column of targets",
        ),
        ("t,pf_1\n0,1\n", "line 1: no `pf_0` column"),
        (
            "t,pf_0,pf0\n0,1,1\n",
            "line 1, column 3: `pf_0` is given twice",
        ),
        ("pf_0,t\n0,1\n", "line 1, column 1: the first column is `t`"),
        ("t,pf_6\n0,1\n", "line 1, column 2: `pf_6`: at most 6 axes"),
        ("t,pf_0\n", "no targets: the header has no rows after it"),
        ("", "no targets"),
        (
            "t,pf_0\n0,1\n1e300,2\n",
            "line 3: t = 1e300: more than 10^8 cycles",
        ),
        (
            "t,pf_0,vf_0\n0,1,0\n2,1,0.9\n",
            "line 3, the target at t = 2: jmcVfBigError: axis 0: vf must not exceed v_max",
        ),
    ];
    for (text, needle) in cases {
        let file = temp("bad.csv", text);
        let o = jm(&[&["online", &file][..], &flags].concat());
        assert_bad_input(&o, needle);
        assert!(
            stderr(&o).contains(&format!("{file} line")) || needle.starts_with("no targets"),
            "{}",
            stderr(&o)
        );
    }
    let o = jm_with_stdin(&[&["online", "-"][..], &flags].concat(), "t,pf_0\n0,y\n");
    assert_bad_input(&o, "stdin line 2, column 2 (pf_0)");
    let good = temp("good.csv", "t,pf_0\n0,1\n");
    for (extra, needle) in [
        (
            &["--v-max", "0.67,1"][..],
            "--v-max has 2 values, the targets have 1 axis",
        ),
        (&["--p0", "0,1"], "--p0 has 2 values"),
        (&["--dt", "0"], "jmcNegDtError"),
        (
            &["--duration", "-1"],
            "--duration -1: must be finite and not negative",
        ),
        (
            &["--duration", "1e12"],
            "--duration 1000000000000: more than 10^8 cycles",
        ),
        (&["--shaper", "zvd"], "give --shaper-period with --shaper"),
        (
            &["--posicast-zeta", "0.1"],
            "--posicast-zeta needs --posicast-period",
        ),
    ] {
        let mut args = vec!["online", good.as_str()];
        let mut given = flags.to_vec();
        for pair in extra.chunks(2) {
            // The case's value replaces the default flag's.
            if let Some(i) = given.iter().position(|f| *f == pair[0]) {
                given[i + 1] = pair[1];
            } else {
                given.extend_from_slice(pair);
            }
        }
        args.extend(given);
        assert_bad_input(&jm(&args), needle);
    }
    // The last plan would need more than 10^8 cycles: refused before output.
    let far = temp("far.csv", "t,pf_0\n0,1e9\n");
    let o = jm(&[
        "online",
        &far,
        "--profile",
        "TylerB",
        "--dt",
        "0.001",
        "--v-max",
        "1",
        "--a-max",
        "1",
        "--p0",
        "0",
    ]);
    assert_bad_input(&o, "more than 10^8 cycles of --dt");
}

/// The CLI's output conventions: a reader that goes ends the output
/// quietly with status 0, a full disk is status 1 with the reason.
#[test]
fn online_closed_pipe_and_full_disk() {
    for json in [false, true] {
        let mut args = retarget("0.001");
        if json {
            args.push("--json".into());
        }
        let mut child = Command::new(env!("CARGO_BIN_EXE_jm"))
            .args(&args)
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        drop(child.stdout.take());
        let o = child.wait_with_output().unwrap();
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        assert!(o.stderr.is_empty(), "{}", stderr(&o));
        let full = std::fs::File::create("/dev/full").unwrap();
        let o = Command::new(env!("CARGO_BIN_EXE_jm"))
            .args(&args)
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .stdout(full)
            .output()
            .unwrap();
        assert_eq!(o.status.code(), Some(1));
        assert!(
            stderr(&o).contains("jm: cannot write to stdout: No space left on device"),
            "{}",
            stderr(&o)
        );
    }
}
