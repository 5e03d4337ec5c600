//! `jm scan estop`: the look-ahead monitor on the command line,
//! over a table's motion or a safing plan, and `jm scan safe`'s memo
//! alternatives and drive-derived accelerations.
#![cfg(feature = "cli")]

mod common;
use common::{jm_with_stdin, limits_toml, Rng};
use jm::hirdls::can_stop;
use std::process::Output;

const CFG: &str = "examples/limits.toml";
const TABLE: &str = "examples/limb_scan.csv";

fn jm(args: &[&str]) -> Output {
    jm_with_stdin(args, "")
}

fn json(o: &Output) -> serde_json::Value {
    serde_json::from_slice(&o.stdout).unwrap_or_else(|e| {
        panic!(
            "{e}: {}{}",
            String::from_utf8_lossy(&o.stdout),
            String::from_utf8_lossy(&o.stderr)
        )
    })
}

fn f(v: &serde_json::Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("{v} is not a number"))
}

/// One line on stderr, exit status 2.
fn assert_bad_input(o: &Output, needle: &str) {
    assert_eq!(o.status.code(), Some(2), "{o:?}");
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(e.contains(needle), "stderr {e:?} lacks {needle:?}");
    assert!(!e.contains("panicked"), "{e}");
}

/// The example table stays inside its limits: the monitor never fires
/// (exit 0), and both axes end where the table does, at rest.
#[test]
fn the_example_table_is_never_stopped() {
    let o = jm(&["scan", "estop", TABLE, "--config", CFG, "--json"]);
    assert_eq!(o.status.code(), Some(0), "{o:?}");
    let j = json(&o);
    assert_eq!(j["stopped"], false);
    assert_eq!(j["estop"], serde_json::Value::Null);
    assert_eq!(j["inside"], true);
    assert_eq!(j["monitor"], "look-ahead");
    assert_eq!(f(&j["rate"]), 1000.);
    assert_eq!(f(&j["end"]), 23.5);
    let text = String::from_utf8_lossy(&jm(&["scan", "estop", TABLE, "--config", CFG]).stdout)
        .into_owned();
    assert!(text.contains("no e-stop"), "{text}");
}

/// From az 40,000 µrad at 35,000 µrad/s the memo's own plan would pass az
/// max (50,000), and the monitor brakes it inside the limits (exit 1); jm's
/// plan from the same state is never braked (exit 0).
#[test]
fn the_memo_plan_of_the_reproducer_is_braked_and_jms_is_not() {
    let base = [
        "scan",
        "estop",
        "--config",
        CFG,
        "--state",
        "40000,-10000,35000,0",
        "--json",
    ];
    let o = jm(&[&base[..], &["--memo"]].concat());
    assert_eq!(o.status.code(), Some(1), "{o:?}");
    let j = json(&o);
    assert_eq!(j["stopped"], true);
    assert_eq!(j["estop"]["axis"], "az");
    let stop = f(&j["estop"]["az"]["stop_angle"]);
    assert!(stop <= 50_000. && stop > 40_000., "{stop}");
    assert_eq!(j["inside"], true);
    // Its braking is one piece at -alpha_E (150,000) to rest.
    let piece = &j["estop"]["az"]["pieces"][0];
    assert_eq!(f(&piece["accel"]), -150_000.);
    let from = &j["estop"]["az"]["from"];
    let rate = f(&from["rate"]);
    assert!((f(&piece["duration"]) - rate / 150_000.).abs() < 1e-12);
    assert!((stop - (f(&from["angle"]) + rate * rate / 300_000.)).abs() < 1e-6);
    // Braking starts just before the 54,519 peak would be reached: the
    // memo's plan fires at t = 0.283 with 1 kHz samples.
    assert!((f(&j["estop"]["time"]) - 0.283).abs() < 1e-9, "{j}");

    let o = jm(&base);
    assert_eq!(o.status.code(), Some(0), "{o:?}");
    let j = json(&o);
    assert_eq!(j["stopped"], false);
    assert!(j["source"].as_str().unwrap().contains("brake-first"), "{j}");
    assert!((f(&j["last"]["az"]["angle"])).abs() < 1e-6);
    assert!((f(&j["last"]["el"]["angle"]) + 10_000.).abs() < 1e-6);
}

/// The memo's alternatives 1-3 for a command during the table: 6.3 s is
/// inside a half-interval whose |accel| is above 5,000 and below 50,000.
#[test]
fn safing_alternatives_during_the_table() {
    let start = |extra: &[&str]| {
        let o = jm(&[
            &[
                "scan", "safe", "--config", CFG, "--table", TABLE, "--at", "6.3", "--json",
            ][..],
            extra,
        ]
        .concat());
        assert!(o.status.code().is_some_and(|c| c <= 1), "{o:?}");
        f(&json(&o)["start_time"])
    };
    assert_eq!(start(&[]), 6.75);
    assert_eq!(start(&["--start", "finish-half"]), 6.75);
    assert_eq!(start(&["--start", "immediately"]), 6.3);
    assert_eq!(
        start(&["--start", "threshold", "--threshold", "5000"]),
        6.75
    );
    assert_eq!(start(&["--start", "threshold", "--threshold", "1e9"]), 6.3);
    let with = |extra: &[&str]| {
        jm(&[
            &[
                "scan", "safe", "--config", CFG, "--table", TABLE, "--at", "6.3",
            ][..],
            extra,
        ]
        .concat())
    };
    assert_bad_input(&with(&["--start", "threshold"]), "--threshold");
    assert_bad_input(
        &with(&["--start", "threshold", "--threshold", "-1"]),
        "--threshold -1: must be finite and not negative",
    );
    assert_bad_input(&with(&["--threshold", "5"]), "--threshold");
    assert_bad_input(
        &jm(&[
            "scan",
            "safe",
            "--config",
            CFG,
            "--state",
            "0,0,0,0",
            "--start",
            "immediately",
        ]),
        "--at",
    );
}

#[test]
fn estop_bad_input_is_one_line() {
    assert_bad_input(
        &jm(&["scan", "estop", TABLE, "--config", CFG, "--rate", "0"]),
        "--rate 0",
    );
    assert_bad_input(
        &jm(&["scan", "estop", TABLE, "--config", CFG, "--memo"]),
        "--memo",
    );
    assert_bad_input(&jm(&["scan", "estop", "--config", CFG]), "TABLE");
    assert_bad_input(
        &jm_with_stdin(&["scan", "estop", "-", "--config", CFG], "dt,az\n1,2\n"),
        "stdin",
    );
}

/// alpha_x and alpha_E derived from the drives (examples/drives.toml):
/// az 0.003/2e-8; el (2*0.0025 - 2e-8*50,000)/2e-8 and (2*0.0025 +
/// 2e-8*0.75*50,000)/2e-8.
#[test]
fn accelerations_from_the_drives() {
    let o = jm(&[
        "scan",
        "safe",
        "--config",
        "examples/drives.toml",
        "--state",
        "1000,2000,0,0",
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(0), "{o:?}");
    let j = json(&o);
    for (axis, ax, ae) in [("az", 150_000., 150_000.), ("el", 200_000., 287_500.)] {
        assert!((f(&j[axis]["safing_accel"]) - ax).abs() < 1e-9 * ax, "{j}");
        assert!(
            (f(&j[axis]["emergency_accel"]) - ae).abs() < 1e-9 * ae,
            "{j}"
        );
    }
    // One elevation drive out.
    let one = std::fs::read_to_string("examples/drives.toml")
        .unwrap()
        .replace("working = 2", "working = 1");
    let dir = std::env::temp_dir().join(format!("jm-estop-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("one.toml");
    std::fs::write(&path, &one).unwrap();
    let p = path.to_string_lossy().into_owned();
    let j = json(&jm(&[
        "scan",
        "safe",
        "--config",
        &p,
        "--state",
        "1000,2000,0,0",
        "--json",
    ]));
    assert!((f(&j["el"]["safing_accel"]) - 75_000.).abs() < 1e-6);
    assert!((f(&j["el"]["emergency_accel"]) - 162_500.).abs() < 1e-6);
    // Too weak for the spring, or both ways at once: refused with the line.
    let weak = one.replace("torque = 0.0025", "torque = 0.0004");
    std::fs::write(&path, weak).unwrap();
    let el_line = one.lines().position(|l| l == "[el]").unwrap() + 1;
    assert_bad_input(
        &jm(&["scan", "safe", "--config", &p, "--state", "0,0,0,0"]),
        &format!("line {el_line}: motor.torque: is not usable"),
    );
    let both = one.replace("safe = -10000.0\n", "safe = -10000.0\nsafing_accel = 1.0\n");
    std::fs::write(&path, both).unwrap();
    assert_bad_input(
        &jm(&["scan", "safe", "--config", &p, "--state", "0,0,0,0"]),
        "not both",
    );
}

/// The e-stop subcommand stops every one of 2,000 random ramps
/// that start inside the limits, still able to stop there, and run at a
/// constant rate toward (and past) a limit: each stops inside, between its
/// start and the limit, braking at -alpha_E. The tables go in on stdin.
#[test]
fn every_random_ramp_is_stopped_inside() {
    let c = limits_toml();
    let mut r = Rng::new(2000);
    let mut stopped = 0;
    while stopped < 2000 {
        let on_az = r.chance(0.5);
        let up = r.chance(0.5);
        let a = if on_az { &c.az } else { &c.el };
        let sign = if up { 1. } else { -1. };
        let start = r.range(a.min * 0.9, a.max * 0.9);
        let rate = sign * r.range(1_000., a.rate_max);
        if !can_stop(a, start, rate) {
            continue; // already too late at the start: not a fair ramp
        }
        let target = if up {
            a.max + r.range(1_000., 40_000.)
        } else {
            a.min - r.range(1_000., 40_000.)
        };
        let dt = (target - start) / rate;
        let (other, other_rate) = (r.range(-20_000., 20_000.), r.range(-500., 500.));
        let (az0, el0, wa, we) = if on_az {
            (start, other, rate, other_rate)
        } else {
            (other, start, other_rate, rate)
        };
        let csv = format!(
            "# initial {az0},{el0},{wa},{we}\ndt,az,el,az_rate,el_rate\n{dt},{},{},{wa},{we}\n",
            az0 + wa * dt,
            el0 + we * dt,
        );
        let hz = r.range(20., 2000.);
        let profile = ["const", "sine-bell", "versine"][r.below(3)];
        // A table starts from the config's initial state: the ramp's own.
        let cfg = config_with_initial(az0, el0, wa, we);
        let o = jm_with_stdin(
            &[
                "scan",
                "estop",
                "-",
                "--config",
                &cfg,
                "--rate",
                &hz.to_string(),
                "--profile",
                profile,
                "--json",
            ],
            &csv,
        );
        assert_eq!(o.status.code(), Some(1), "{csv} {o:?}");
        let j = json(&o);
        assert_eq!(j["stopped"], true, "{j}");
        assert_eq!(j["inside"], true, "{csv} {j}");
        let axis = if on_az { "az" } else { "el" };
        let stop = f(&j["estop"][axis]["stop_angle"]);
        let lim = if up { a.max } else { a.min };
        assert!(
            (stop - start) * sign >= 0. && (lim - stop) * sign >= 0.,
            "{start} -> {stop}, limit {lim}: {j}"
        );
        let accel = f(&j["estop"][axis]["pieces"][0]["accel"]);
        assert!((accel + sign * a.emergency_accel).abs() < 1e-9 * a.emergency_accel);
        stopped += 1;
    }
}

/// A copy of examples/limits.toml with another initial state; one file per
/// state, in a per-process directory.
fn config_with_initial(az: f64, el: f64, az_rate: f64, el_rate: f64) -> String {
    let text = std::fs::read_to_string(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(CFG),
    )
    .unwrap()
    .replace(
        "[initial]\naz = 0.0\nel = -20000.0\n",
        &format!("[initial]\naz = {az:?}\nel = {el:?}\naz_rate = {az_rate:?}\nel_rate = {el_rate:?}\n"),
    );
    assert!(text.contains(&format!("az_rate = {az_rate:?}")));
    let dir = std::env::temp_dir().join(format!("jm-ramps-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("ramp.toml");
    std::fs::write(&path, text).unwrap();
    path.to_string_lossy().into_owned()
}

/// Every transcript in the README and in the guide's pages (`docs/*.md`): a
/// ```text block whose first line is `$ jm …`, continued on the next lines
/// while a line ends in `\`, is what the binary prints now, line for line.
#[test]
fn readme_transcripts_are_current() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut files = vec![root.join("README.md")];
    let mut guide: Vec<_> = std::fs::read_dir(root.join("docs"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "md"))
        .collect();
    guide.sort();
    files.extend(guide);
    let mut checked = 0;
    let mut per_file = Vec::new();
    for file in &files {
        let text = std::fs::read_to_string(file).unwrap();
        let name = file.strip_prefix(root).unwrap().display().to_string();
        let before = checked;
        for block in text.split("```text\n").skip(1) {
            let body = block.split("```").next().unwrap();
            let Some(first) = body.lines().next().and_then(|l| l.strip_prefix("$ jm ")) else {
                continue;
            };
            let mut lines = body.lines().skip(1);
            let mut cmd = first.to_string();
            while let Some(head) = cmd.strip_suffix('\\') {
                cmd = format!("{head} {}", lines.next().expect("a continued command"));
            }
            let args: Vec<&str> = cmd.split_whitespace().collect();
            let o = jm(&args);
            let shown: String = lines.map(|l| format!("{l}\n")).collect();
            assert_eq!(
                String::from_utf8_lossy(&o.stdout),
                shown,
                "{name}: $ jm {cmd}"
            );
            checked += 1;
        }
        per_file.push((name, checked - before));
    }
    // The pages known to hold transcripts: each still has its own.
    for (page, at_least) in [
        ("README.md", 1),
        ("docs/cli.md", 5),
        ("docs/figures.md", 3),
        ("docs/hirdls.md", 3),
        ("docs/shapers.md", 1),
    ] {
        let n = per_file.iter().find(|(f, _)| f == page).map_or(0, |x| x.1);
        assert!(
            n >= at_least,
            "{page}: {n} transcripts, expected {at_least}"
        );
    }
}

/// examples/limits.toml with az's safe angle set to `safe` (one file per
/// value, in a per-process directory).
fn config_with_az_safe(safe: &str) -> String {
    let text = std::fs::read_to_string(std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(CFG))
        .unwrap();
    let (head, el) = text.split_once("[el]").unwrap();
    assert_eq!(head.matches("safe = 0.0\n").count(), 1);
    let text = format!(
        "{}[el]{el}",
        head.replace("safe = 0.0\n", &format!("safe = {safe}\n"))
    );
    let dir = std::env::temp_dir().join(format!("jm-safe-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(format!("safe-{safe}.toml"));
    std::fs::write(&path, text).unwrap();
    path.to_string_lossy().into_owned()
}

/// A safe angle on a limit: `jm scan safe` accepts the plan from this
/// state (exit 0) and `jm scan estop` watching the same plan does not
/// brake it (exit 0; it used to, at the last sample, a rounding past
/// az max). A safe angle beyond a limit is refused by the configuration
/// check, naming the key.
#[test]
fn safe_and_estop_agree_on_a_safe_angle_at_a_limit() {
    let p = config_with_az_safe("50000.0");
    let state = "39393.902992125324,41269.016367907985,-15851.497958084907,-29473.204663059754";
    let args = |cmd| {
        [
            "scan",
            cmd,
            "--config",
            &p,
            "--state",
            state,
            "--profile",
            "versine",
            "--json",
        ]
        .map(str::to_string)
    };
    let run = |cmd| {
        let a = args(cmd);
        jm(&a.iter().map(String::as_str).collect::<Vec<_>>())
    };
    let safe = run("safe");
    assert_eq!(safe.status.code(), Some(0), "{safe:?}");
    let j = json(&safe);
    assert_eq!(j["within_limits"], true);
    assert_eq!(j["estop"], serde_json::Value::Null);
    let estop = run("estop");
    assert_eq!(estop.status.code(), Some(0), "{estop:?}");
    let j = json(&estop);
    assert_eq!(j["stopped"], false);
    assert_eq!(j["inside"], true);
    assert!((f(&j["last"]["az"]["angle"]) - 50_000.).abs() < 1e-6, "{j}");
    for bad in ["50000.5", "-60000.0"] {
        let p = config_with_az_safe(bad);
        assert_bad_input(
            &jm(&["scan", "safe", "--config", &p, "--state", "0,0,0,0"]),
            "`az.safe` must lie within the axis's limits [min, max]",
        );
    }
}
