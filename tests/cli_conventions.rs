//! The command line keeps the conventions of command lines:
//! completions and a man page, `-` for stdin wherever a file is read, the
//! end row in CSV and JSON, column names that say what they are, exit 1
//! for a request that cannot be met and 2 for bad input, a documented job
//! file, and plots with velocity and acceleration panels and time units.
#![cfg(feature = "cli")]

mod common;
use common::jm_with_stdin;

fn jm(args: &[&str]) -> std::process::Output {
    jm_with_stdin(args, "")
}

fn out(o: &std::process::Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

const STEP: [&str; 12] = common::step_flags("0.1");

#[test]
fn completions_and_man_page() {
    for (shell, needle) in [
        ("bash", "_jm()"),
        ("zsh", "#compdef jm"),
        ("fish", "complete -c jm"),
    ] {
        let o = jm(&["completions", shell]);
        assert!(o.status.success(), "{shell}");
        let s = out(&o);
        assert!(s.contains(needle), "{shell}: {}", &s[..s.len().min(200)]);
        assert!(s.contains("calc") && s.contains("scan"), "{shell}");
    }
    let o = jm(&["completions", "tcsh"]);
    assert_eq!(o.status.code(), Some(2));
    let man = out(&jm(&["man"]));
    assert!(
        man.starts_with(".ie") || man.starts_with(".TH"),
        "{}",
        &man[..80]
    );
    assert!(
        man.contains(".TH jm 1") && man.contains("calc"),
        "{}",
        &man[..400]
    );
}

#[test]
fn dash_reads_stdin_for_every_file() {
    let job = std::fs::read_to_string("examples/job.toml").unwrap();
    let o = jm_with_stdin(&["calc", "--job", "-", "--rows", "-50"], &job);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(out(&o).contains("nAxes=2 n_T=495 dt=0.02"));
    let json = "{\"profile\":\"TylerA\",\"dt\":0.1,\"axis\":[{\"p0\":0,\"pf\":1,\"v_max\":0.67,\"a_max\":0.2}]}";
    let o = jm_with_stdin(&["calc", "--job", "-", "--format", "json"], json);
    assert!(out(&o).starts_with("{\"duration\":4.5,"), "{}", out(&o));
    let cfg = std::fs::read_to_string("examples/limits.toml").unwrap();
    let o = jm_with_stdin(
        &[
            "scan",
            "check",
            "examples/limb_scan.csv",
            "--config",
            "-",
            "--json",
        ],
        &cfg,
    );
    assert!(o.status.success());
    let table = std::fs::read_to_string("examples/limb_scan.csv").unwrap();
    let o = jm_with_stdin(
        &[
            "scan",
            "check",
            "-",
            "--config",
            "examples/limits.toml",
            "--json",
        ],
        &table,
    );
    assert!(o.status.success());
    assert_eq!(
        out(&o),
        out(&jm(&[
            "scan",
            "check",
            "examples/limb_scan.csv",
            "--config",
            "examples/limits.toml",
            "--json"
        ]))
    );
}

/// The CSV and the JSON end with the state at T; columns `t,p_0,v_0,a_0`;
/// the JSON has a time array as long as its columns.
#[test]
fn csv_and_json_carry_the_end_row_and_times() {
    let o = jm(&[&["calc"][..], &STEP, &["--format", "csv"]].concat());
    let csv = out(&o);
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines[0], "t,p_0,v_0,a_0");
    assert_eq!(lines.len(), 1 + 45 + 1);
    assert_eq!(lines[46], "4.5,1,0,0");
    let mut tyler_b = STEP;
    tyler_b[1] = "TylerB";
    let o = jm(&[&["calc"][..], &tyler_b, &["--format", "json"]].concat());
    let j: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let n = j["n_t"].as_u64().unwrap() as usize;
    let t = j["t"].as_array().unwrap();
    assert_eq!(t.len(), n + 1);
    assert_eq!(t[n].as_f64(), j["duration"].as_f64());
    assert_eq!(t[1].as_f64(), Some(0.1));
    for k in ["p", "v", "a"] {
        assert_eq!(j["axes"][0][k].as_array().unwrap().len(), n + 1, "{k}");
    }
    assert_eq!(j["axes"][0]["p"][n].as_f64(), Some(1.0));
}

/// Exit 1: the request cannot be met; exit 2: usage or input error.
#[test]
fn exit_one_for_refused_two_for_bad_input() {
    let o = jm(&[&["calc"][..], &STEP, &["--time", "4.4"]].concat());
    assert_eq!(
        o.status.code(),
        Some(1),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    assert!(String::from_utf8_lossy(&o.stderr).contains("jmFailed"));
    let o = jm(&[
        &["simulate"][..],
        &STEP,
        &["--time", "4.4", "--period", "1"],
    ]
    .concat());
    assert_eq!(o.status.code(), Some(1));
    // Bad input, and a usage error.
    let o = jm(&[&["calc"][..], &STEP, &["--time", "4.45"]].concat());
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("jmcBadTError"));
    let o = jm(&[&["calc"][..], &STEP, &["--dt", "-1"]].concat());
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(jm(&["calc", "--frobnicate"]).status.code(), Some(2));
}

/// The job file's format is documented in examples/job.toml, which runs.
#[test]
fn the_job_file_example_is_the_demo() {
    let text = std::fs::read_to_string("examples/job.toml").unwrap();
    for key in [
        "profile",
        "dt",
        "tf",
        "time",
        "[[axis]]",
        "v_max",
        "a0",
        "period",
        "zeta",
        "shaper",
        "shaper_period",
        "shaper_zeta",
        "shaper_vtol",
    ] {
        assert!(
            text.contains(key),
            "examples/job.toml does not document {key}"
        );
    }
    let o = jm(&["calc", "--job", "examples/job.toml", "--format", "json"]);
    let j: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(j["n_t"], 495);
    let help = out(&jm(&["calc", "--help"]));
    assert!(help.contains("examples/job.toml"), "{help}");
}

/// `jm plot` draws position, velocity, acceleration and the residual over
/// a time axis in seconds.
#[test]
fn plot_has_velocity_and_acceleration_panels() {
    let dir = std::env::temp_dir().join(format!("jm-conv-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let stem = dir.join("p");
    let o = jm(&[
        &["plot"][..],
        &STEP,
        &["--period", "1", "--out", stem.to_str().unwrap()],
    ]
    .concat());
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let svg = std::fs::read_to_string(format!("{}.svg", stem.display())).unwrap();
    for label in [
        "position",
        "velocity",
        "acceleration",
        "residual",
        "time [s]",
    ] {
        assert!(svg.contains(label), "{label}");
    }
    assert!(svg.matches("<polyline").count() >= 5);
}

/// Runs `jm args` with its standard output a pipe whose reader goes after
/// reading `keep` bytes (0: before the first byte): the status and stderr.
fn with_reader_gone(args: &[&str], keep: usize) -> (std::process::ExitStatus, String) {
    use std::io::Read;
    use std::process::{Command, Stdio};
    let mut child = Command::new(env!("CARGO_BIN_EXE_jm"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut stdout = child.stdout.take().unwrap();
    // Up to `keep` bytes (fewer if the output is shorter).
    let mut buf = vec![0; keep];
    let mut got = 0;
    while got < keep {
        match stdout.read(&mut buf[got..]) {
            Ok(0) | Err(_) => break,
            Ok(n) => got += n,
        }
    }
    drop(stdout);
    let o = child.wait_with_output().unwrap();
    (o.status, String::from_utf8_lossy(&o.stderr).into_owned())
}

/// Status 0, or death by SIGPIPE (the default for a program that does not
/// ignore it): both are how `… | head` ends quietly.
fn quiet(status: std::process::ExitStatus) -> bool {
    #[cfg(unix)]
    {
        use std::os::unix::process::ExitStatusExt;
        if status.signal() == Some(13) {
            return true;
        }
    }
    status.code() == Some(0)
}

/// Every subcommand that prints ends quietly when the reader of its output
/// has gone, before the first byte or after a few: status 0 (or SIGPIPE)
/// and nothing on stderr (never `jm: Broken pipe (os error 32)` with the
/// usage status 2). `jm figures` says on stderr only what it wrote.
#[test]
fn a_closed_pipe_ends_every_subcommand_quietly() {
    let fine = common::step_flags("0.0001");
    let step = |extra: &[&'static str]| -> Vec<&'static str> { [&fine[..], extra].concat() };
    let figures = std::env::temp_dir().join(format!("jm-pipe-figures-{}", std::process::id()));
    let figures = figures.to_str().unwrap().to_string();
    let cfg = ["--config", "examples/limits.toml"];
    let table = "examples/limb_scan.csv";
    let cases: Vec<Vec<&str>> = vec![
        vec!["demo"],
        [&["calc"][..], &step(&[])].concat(),
        [&["calc"][..], &step(&["--format", "csv"])].concat(),
        [&["calc"][..], &step(&["--format", "json"])].concat(),
        [&["simulate"][..], &step(&["--period", "1"])].concat(),
        [&["simulate"][..], &step(&["--period", "1", "--json"])].concat(),
        vec![
            "online",
            "examples/retarget.csv",
            "--profile",
            "TylerB",
            "--dt",
            "0.001",
            "--v-max",
            "0.67",
            "--a-max",
            "0.2",
        ],
        vec![
            "online",
            "examples/retarget.csv",
            "--profile",
            "TylerB",
            "--dt",
            "0.001",
            "--v-max",
            "0.67",
            "--a-max",
            "0.2",
            "--json",
        ],
        vec!["shapers", "--period", "1"],
        vec!["shapers", "--frequency", "40", "--json"],
        [&["scan", "check", table][..], &cfg].concat(),
        [&["scan", "check", table, "--json"][..], &cfg].concat(),
        [&["scan", "sample", table, "--rate", "2000"][..], &cfg].concat(),
        [
            &["scan", "safe", "--state", "12000,-30000,5000,0"][..],
            &cfg,
        ]
        .concat(),
        [
            &["scan", "safe", "--state", "12000,-30000,5000,0", "--json"][..],
            &cfg,
        ]
        .concat(),
        [&["scan", "estop", table][..], &cfg].concat(),
        [&["scan", "estop", table, "--json"][..], &cfg].concat(),
        vec!["figures", &figures],
        vec!["completions", "bash"],
        vec!["completions", "zsh"],
        vec!["man"],
        vec!["man", "calc"],
        vec!["man", "scan", "estop"],
        vec!["--help"],
        vec!["scan", "--help"],
        vec!["--version"],
    ];
    for args in &cases {
        for keep in [0, 10] {
            let (status, err) = with_reader_gone(args, keep);
            assert!(
                quiet(status),
                "{args:?} (after {keep} bytes): {status:?} {err}"
            );
            let errors: Vec<&str> = err
                .lines()
                .filter(|l| !(args[0] == "figures" && l.starts_with("jm: wrote ")))
                .collect();
            assert!(errors.is_empty(), "{args:?} (after {keep} bytes): {err}");
        }
    }
    std::fs::remove_dir_all(&figures).unwrap();
}

/// The completion scripts offer the values of every option that takes one
/// from a set (the profiles, the shapers, the formats, the plot scale, the
/// shells, the manual pages), never file names for them.
#[test]
fn completions_offer_the_values_not_file_names() {
    let bash = out(&jm(&["completions", "bash"]));
    let profiles = "TylerA TylerB TylerC SvH3 SvH4 TylerAC";
    // calc, online, simulate and plot take a profile.
    assert_eq!(
        bash.matches(&format!("compgen -W \"{profiles}\"")).count(),
        4,
        "{bash}"
    );
    for (option, words) in [
        ("--profile", None),
        (
            "--shaper",
            Some("zv zvd zvdd mzv ei 2hump_ei 3hump_ei posicast posicast_quarter posicast_double none"),
        ),
        ("--format", Some("table csv json")),
        ("--plot-scale", Some("linear log")),
        ("--monitor", Some("look-ahead current-sample")),
        ("--start", Some("immediately finish-half threshold")),
    ] {
        let cases: Vec<&str> = bash
            .split(&format!("                {option})\n"))
            .skip(1)
            .collect();
        assert!(!cases.is_empty(), "{option}");
        for case in cases {
            let reply = case.lines().next().unwrap();
            assert!(
                reply.contains("compgen -W") && !reply.contains("compgen -f"),
                "{option}: {reply}"
            );
            if let Some(w) = words {
                assert!(reply.contains(&format!("\"{w}\"")), "{option}: {reply}");
            }
        }
    }
    assert!(
        bash.contains("bash elvish fish powershell zsh"),
        "the shells"
    );
    for shell in ["zsh", "fish"] {
        let s = out(&jm(&["completions", shell]));
        for p in profiles
            .split(' ')
            .chain(["2hump_ei", "posicast_double", "estop"])
        {
            assert!(s.contains(p), "{shell}: {p}");
        }
    }
}

/// `jm man` lists the subcommands' pages, and `jm man SUBCOMMAND` prints
/// each (`jm man calc` is jm-calc(1); `scan check`, `scan-check` and
/// `jm-scan-check` name the same page); `jm man --out DIR` writes them
/// all, the same pages, and says so on stderr.
#[test]
fn man_prints_every_page_it_lists() {
    let top = out(&jm(&["man"]));
    let listed: Vec<String> = top
        .split("jm\\-")
        .skip(1)
        .filter_map(|s| {
            s.split_once("(1)")
                .map(|(name, _)| name.replace("\\-", "-"))
        })
        .filter(|n| !n.contains(' '))
        .collect();
    for page in [
        "demo",
        "calc",
        "online",
        "simulate",
        "plot",
        "figures",
        "shapers",
        "scan",
        "completions",
        "man",
    ] {
        assert!(
            listed.iter().any(|l| l == page),
            "jm(1) lists {page}: {listed:?}"
        );
    }
    let calc = jm(&["man", "calc"]);
    assert!(
        calc.status.success(),
        "{}",
        String::from_utf8_lossy(&calc.stderr)
    );
    let calc = out(&calc);
    assert!(calc.contains(".TH jm-calc 1"), "{}", &calc[..200]);
    assert!(
        calc.contains("jm\\-calc \\- Compute a trajectory"),
        "{calc}"
    );
    assert!(calc.contains("\\-\\-profile") && !calc.contains(".TH jm 1"));
    for page in &listed {
        let o = jm(&["man", page]);
        assert!(o.status.success(), "jm man {page}");
        assert!(
            out(&o).contains(&format!(".TH jm-{page} 1")),
            "jm man {page}"
        );
    }
    let check = out(&jm(&["man", "scan", "check"]));
    assert!(check.contains(".TH jm-scan-check 1") && check.contains("\\-\\-config"));
    assert_eq!(out(&jm(&["man", "scan-check"])), check);
    assert_eq!(out(&jm(&["man", "jm-scan-check"])), check);
    let scan = out(&jm(&["man", "scan"]));
    for sub in ["check", "sample", "safe", "estop"] {
        assert!(
            scan.contains(&format!("jm\\-scan\\-{sub}(1)")),
            "jm-scan(1) lists {sub}"
        );
    }
    let o = jm(&["man", "frobnicate"]);
    assert_eq!(o.status.code(), Some(2));
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(
        e.starts_with("jm: no manual page `frobnicate`") && e.contains("scan estop"),
        "{e}"
    );
    let dir = std::env::temp_dir().join(format!("jm-man-{}", std::process::id()));
    let o = jm(&["man", "--out", dir.to_str().unwrap()]);
    assert!(o.status.success() && o.stdout.is_empty());
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(
        e.starts_with("jm: wrote 15 manual pages in ") && e.lines().count() == 1,
        "{e}"
    );
    let mut files: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|f| f.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    files.sort();
    assert_eq!(files.len(), 15, "{files:?}");
    assert_eq!(std::fs::read_to_string(dir.join("jm.1")).unwrap(), top);
    assert_eq!(
        std::fs::read_to_string(dir.join("jm-calc.1")).unwrap(),
        calc
    );
    assert_eq!(
        std::fs::read_to_string(dir.join("jm-scan-check.1")).unwrap(),
        check
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

/// `--frequency F` is `--period 1/F` wherever a period is taken: the same
/// output, byte for byte, for frequencies whose period is a short decimal
/// (1/4 = 0.25 exactly as a double); and a frequency that is not positive
/// is refused naming it.
#[test]
fn frequency_is_the_period_of_its_reciprocal() {
    let same = |a: &[&str], b: &[&str]| {
        let (x, y) = (jm(a), jm(b));
        assert!(
            x.status.success(),
            "{a:?}: {}",
            String::from_utf8_lossy(&x.stderr)
        );
        assert_eq!(x.stdout, y.stdout, "{a:?} vs {b:?}");
        assert_eq!(x.status.code(), y.status.code());
    };
    for (f, p) in [("4", "0.25"), ("0.5", "2"), ("50", "0.02")] {
        same(&["shapers", "--frequency", f], &["shapers", "--period", p]);
        same(
            &["shapers", "--frequency", f, "--zeta", "0.1", "--json"],
            &["shapers", "--period", p, "--zeta", "0.1", "--json"],
        );
        // jm simulate's JSON adds the frequency given; the rest is the
        // period's, number for number.
        let sim = [&["simulate"][..], &STEP, &["--json", "--qd", "0.05"]].concat();
        let doc = |args: &[&str]| -> serde_json::Value {
            let o = jm(args);
            assert!(o.status.success(), "{args:?}");
            serde_json::from_slice(&o.stdout).unwrap()
        };
        let mut by_f = doc(&[&sim[..], &["--frequency", f]].concat());
        let by_p = doc(&[&sim[..], &["--period", p]].concat());
        assert_eq!(by_f["frequency"].as_f64(), f.parse().ok());
        assert!(by_p.get("frequency").is_none(), "{by_p}");
        by_f.as_object_mut().unwrap().remove("frequency");
        assert_eq!(by_f, by_p);
        let calc = [
            &["calc"][..],
            &STEP,
            &["--format", "csv", "--shaper", "zvd"],
        ]
        .concat();
        same(
            &[&calc[..], &["--shaper-frequency", f]].concat(),
            &[&calc[..], &["--shaper-period", p]].concat(),
        );
    }
    // Two modes on one axis, and the robust choice over a range.
    let calc = [
        &["calc"][..],
        &STEP,
        &["--format", "json", "--shaper", "zv+zvd"],
    ]
    .concat();
    same(
        &[&calc[..], &["--shaper-frequency", "2+4"]].concat(),
        &[&calc[..], &["--shaper-period", "0.5+0.25"]].concat(),
    );
    same(
        &[
            "shapers",
            "--frequency",
            "1",
            "--frequency-range",
            "0.8,1.25",
        ],
        &["shapers", "--period", "1", "--range", "0.8,1.25"],
    );
    let online = [
        "online",
        "examples/retarget.csv",
        "--profile",
        "TylerB",
        "--dt",
        "0.01",
        "--v-max",
        "0.67",
        "--a-max",
        "0.2",
        "--shaper",
        "zvd",
    ];
    same(
        &[&online[..], &["--shaper-frequency", "4"]].concat(),
        &[&online[..], &["--shaper-period", "0.25"]].concat(),
    );
    // The shapers' header gives both.
    assert!(out(&jm(&["shapers", "--frequency", "4"]))
        .starts_with("shapers for P = 0.25 (f = 4), zeta = 0"));
    for (args, needle) in [
        (
            vec!["shapers", "--frequency", "0"],
            "--frequency 0: the frequency must be positive",
        ),
        (
            vec!["shapers", "--frequency", "-3"],
            "--frequency -3: the frequency must be positive",
        ),
        (
            [
                &["calc"][..],
                &STEP,
                &["--shaper", "zv", "--shaper-frequency", "0"],
            ]
            .concat(),
            "--shaper-frequency 0: `0` must be positive",
        ),
        (
            [&["calc"][..], &STEP, &["--shaper-frequency", "2"]].concat(),
            "--shaper-frequency needs --shaper",
        ),
    ] {
        let o = jm(&args);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        let e = String::from_utf8_lossy(&o.stderr);
        assert!(e.starts_with("jm: ") && e.contains(needle), "{args:?}: {e}");
    }
    // One or the other.
    let o = jm(&["shapers", "--frequency", "1", "--period", "1"]);
    assert_eq!(o.status.code(), Some(2));
}

/// A band that reaches the end of the search (10 times the design
/// frequency) is shown as `≥ 10` (`>= 10` with --ascii), with a line
/// saying what that means, never as the value 10.0000; JSON keeps the
/// number and says `band_capped`.
#[test]
fn search_caps_are_shown_as_at_least() {
    let text = out(&jm(&["shapers", "--period", "1", "--zeta", "0.5"]));
    assert!(!text.contains("10.0000"), "{text}");
    let row = |t: &str, name: &str| -> String {
        t.lines()
            .find(|l| l.split_whitespace().next() == Some(name))
            .unwrap_or_else(|| panic!("no {name} in {t}"))
            .to_string()
    };
    assert!(
        row(&text, "zvd").contains(" 0.6654..≥ 10 "),
        "{}",
        row(&text, "zvd")
    );
    // ZV's band ends inside the search.
    assert!(
        row(&text, "zv").contains(" 0.9092..1.1089 "),
        "{}",
        row(&text, "zv")
    );
    assert!(
        text.contains(
            "≥ 10: the band reaches the end of the search (10 times the design frequency)"
        ),
        "{text}"
    );
    let ascii = out(&jm(&[
        "shapers", "--period", "1", "--zeta", "0.5", "--ascii",
    ]));
    assert!(ascii.is_ascii(), "{ascii}");
    assert!(row(&ascii, "zvd").contains(" 0.6654..>= 10 "));
    // Undamped, no band reaches it: no such line.
    let undamped = out(&jm(&["shapers", "--period", "1"]));
    assert!(!undamped.contains('≥') && !undamped.contains("end of the search"));
    let j: serde_json::Value = serde_json::from_slice(
        &jm(&["shapers", "--period", "1", "--zeta", "0.5", "--json"]).stdout,
    )
    .unwrap();
    let entry = |n: &str| {
        j["shapers"]
            .as_array()
            .unwrap()
            .iter()
            .find(|s| s["name"] == n)
            .unwrap()
            .clone()
    };
    assert_eq!(entry("zvd")["band_capped"], true);
    assert_eq!(entry("zvd")["band"][1].as_f64(), Some(10.0));
    assert_eq!(entry("zv")["band_capped"], false);
    assert!(entry("zv")["band"][1].as_f64().unwrap() < 10.);
}

/// `jm scan --help` (and `jm --help`'s line for it) names every scan
/// subcommand, estop too.
#[test]
fn scan_help_lists_every_subcommand() {
    let help = out(&jm(&["scan", "--help"]));
    let about = help.lines().next().unwrap();
    for sub in ["check", "sample", "safe", "estop"] {
        assert!(about.contains(sub), "{about}");
        assert!(
            help.lines()
                .any(|l| l.trim_start().starts_with(&format!("{sub} "))),
            "{sub} in {help}"
        );
    }
    let top = out(&jm(&["--help"]));
    let line = top
        .lines()
        .find(|l| l.trim_start().starts_with("scan "))
        .unwrap();
    assert!(line.contains("estop"), "{line}");
}

/// What a command wrote, besides its output, is one line on stderr, the
/// same for every subcommand that writes files: `jm: wrote A.svg and
/// A.png`; its standard output carries its output alone (nothing for
/// `jm plot`).
#[test]
fn what_was_written_is_said_on_stderr_alike() {
    let dir = std::env::temp_dir().join(format!("jm-wrote-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let stem = |n: &str| dir.join(n).to_str().unwrap().to_string();
    let (plot, sens) = (stem("plot"), stem("sens"));
    let said = |o: &std::process::Output| String::from_utf8_lossy(&o.stderr).into_owned();
    let o = jm(&[&["plot"][..], &STEP, &["--out", &plot]].concat());
    assert!(o.status.success() && o.stdout.is_empty(), "{}", said(&o));
    assert_eq!(said(&o), format!("jm: wrote {plot}.svg and {plot}.png\n"));
    let o = jm(&["shapers", "--period", "1", "--plot", &sens]);
    assert!(o.status.success());
    assert_eq!(said(&o), format!("jm: wrote {sens}.svg and {sens}.png\n"));
    assert!(out(&o).starts_with("shapers for P = 1"));
    let figs = stem("figs");
    let o = jm(&["figures", &figs]);
    assert!(o.status.success());
    let mut want: String = ["fig07", "fig09", "fig12", "fig13", "fig14"]
        .iter()
        .map(|f| format!("jm: wrote {figs}/{f}.svg and {figs}/{f}.png\n"))
        .collect();
    want += &format!("jm: wrote {figs}/figures.txt\n");
    assert_eq!(said(&o), want);
    assert!(out(&o).starts_with("figure  curve"));
    for f in [
        format!("{plot}.png"),
        format!("{sens}.svg"),
        format!("{figs}/fig13.png"),
    ] {
        assert!(std::fs::metadata(&f).unwrap().len() > 1000, "{f}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// The pages the completions offer for `jm man`, in bash and zsh, are
/// exactly the pages `jm man` prints, each a word it takes (`scan-check`,
/// not `check`, which names no page) and each the page `jm man --out`
/// writes under that name.
#[test]
fn man_completions_are_the_pages_it_accepts() {
    let dir = std::env::temp_dir().join(format!("jm-man-words-{}", std::process::id()));
    let o = jm(&["man", "--out", dir.to_str().unwrap()]);
    assert!(o.status.success());
    let mut written: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n != "jm.1")
        .map(|n| {
            n.trim_start_matches("jm-")
                .trim_end_matches(".1")
                .to_string()
        })
        .collect();
    written.sort();
    let bash = out(&jm(&["completions", "bash"]));
    let opts = bash
        .split("        jm__subcmd__man)\n")
        .nth(1)
        .and_then(|c| c.lines().next())
        .and_then(|l| l.trim().strip_prefix("opts=\""))
        .and_then(|l| l.strip_suffix('"'))
        .expect("bash's case for jm man");
    let bash_words: Vec<&str> = opts.split(' ').filter(|w| !w.starts_with('-')).collect();
    let zsh = out(&jm(&["completions", "zsh"]));
    let line = zsh
        .lines()
        .find(|l| l.starts_with("'*::page -- "))
        .expect("zsh's page argument");
    let zsh_words: Vec<&str> = line
        .rsplit_once(":(")
        .and_then(|(_, w)| w.strip_suffix(")' \\"))
        .expect("zsh's values")
        .split(' ')
        .collect();
    assert_eq!(bash_words, zsh_words);
    let mut offered: Vec<String> = bash_words.iter().map(|w| w.to_string()).collect();
    offered.sort();
    assert_eq!(offered, written, "the completions are the pages");
    for w in &bash_words {
        let o = jm(&["man", w]);
        assert!(
            o.status.success(),
            "jm man {w}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
        let page = std::fs::read_to_string(dir.join(format!("jm-{w}.1"))).unwrap();
        assert_eq!(out(&o), page, "jm man {w}");
    }
    assert!(!bash_words.contains(&"check"));
    assert_eq!(jm(&["man", "check"]).status.code(), Some(2));
    std::fs::remove_dir_all(&dir).unwrap();
}

/// `jm plot --units` takes text, not a path: the completions offer no
/// file names for it (before, bash's `compgen -f` and zsh's `_default`).
#[test]
fn units_complete_as_text_not_file_names() {
    let bash = out(&jm(&["completions", "bash"]));
    let case = bash
        .split("                --units)\n")
        .nth(1)
        .expect("bash's case for --units");
    let body: String = case
        .lines()
        .take_while(|l| !l.trim().ends_with(";;"))
        .collect();
    assert!(
        !body.contains("compgen -f") && !body.contains("compgen -d"),
        "{body}"
    );
    let zsh = out(&jm(&["completions", "zsh"]));
    let line = zsh
        .lines()
        .find(|l| l.starts_with("'--units=["))
        .expect("zsh's --units");
    assert!(line.ends_with("]:U:' \\"), "{line}");
}

/// The two kinds of error docs/cli.md describes: a usage error that clap
/// catches (an unknown option, a value that is not a number or not one of
/// a set, a missing or conflicting option) is clap's message, `error: …`,
/// with the usage line where the options' form is wrong, ending `For more
/// information, try '--help'.`, status 2; every other error is one line,
/// `jm: …`, status 2; and neither writes to standard output.
#[test]
fn usage_errors_are_clap_s_and_input_errors_one_line() {
    let usage: [(&[&str], bool); 6] = [
        (&["calc", "--frobnicate"], true),
        (&["simulate", "--profile", "TylerA", "--period", "x"], false),
        (&["calc", "--profile", "Foo"], false),
        (&["shapers"], true),
        (&["shapers", "--period", "1", "--frequency", "1"], true),
        (&["man", "--out"], false),
    ];
    for (args, with_usage) in usage {
        let o = jm(args);
        let e = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        assert!(o.stdout.is_empty(), "{args:?}");
        assert!(e.starts_with("error: "), "{args:?}: {e}");
        assert!(
            e.ends_with("\n\nFor more information, try '--help'.\n"),
            "{args:?}: {e}"
        );
        assert_eq!(e.contains("\nUsage: jm "), with_usage, "{args:?}: {e}");
    }
    let input: [&[&str]; 4] = [
        &["shapers", "--period", "0"],
        &["man", "check"],
        &["calc", "--job", "no-such-job.toml"],
        &[
            "simulate",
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
            "--frequency",
            "-1",
        ],
    ];
    for args in input {
        let o = jm(args);
        let e = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        assert!(o.stdout.is_empty(), "{args:?}");
        assert!(
            e.starts_with("jm: ") && e.lines().count() == 1,
            "{args:?}: {e}"
        );
    }
    let doc = std::fs::read_to_string("docs/cli.md").unwrap();
    let conventions = doc
        .split("## Conventions")
        .nth(1)
        .and_then(|c| c.split("\n## ").next())
        .unwrap()
        .split_whitespace()
        .collect::<Vec<_>>()
        .join(" ");
    assert!(
        conventions.contains("starting `error:`")
            && conventions.contains("`For more information, try '--help'.`")
            && !conventions.contains("usage or input error, with one line on stderr"),
        "docs/cli.md's Conventions describe clap's usage errors"
    );
}

/// `--posicast-frequency F` is `--posicast-period 1/F` for `jm calc`,
/// `jm simulate`, `jm plot` and `jm online`, byte for byte (0: none for
/// that axis, as a period of 0), and a job file's `frequency` and
/// `shaper_frequency` are its `period` and `shaper_period`; the two forms
/// together are refused, naming both.
#[test]
fn posicast_and_job_file_frequencies_are_their_periods() {
    let same = |a: &[&str], b: &[&str]| {
        let (x, y) = (jm(a), jm(b));
        assert!(
            x.status.success(),
            "{a:?}: {}",
            String::from_utf8_lossy(&x.stderr)
        );
        assert_eq!(out(&x), out(&y), "{a:?} vs {b:?}");
        assert_eq!(x.stderr, y.stderr, "{a:?} vs {b:?}");
    };
    let two = [
        "--profile",
        "TylerB",
        "--dt",
        "0.02",
        "--p0",
        "0,0",
        "--pf",
        "1,-0.5",
        "--v-max",
        "0.67,0.67",
        "--a-max",
        "0.2,0.2",
        "--posicast-zeta",
        "0.05,0",
    ];
    for (f, p) in [("4", "0.25"), ("0.5,0", "2,0"), ("2,0.8", "0.5,1.25")] {
        let by_f = ["--posicast-frequency", f];
        let by_p = ["--posicast-period", p];
        for fmt in ["table", "csv", "json"] {
            let calc = [&["calc"][..], &two, &["--format", fmt]].concat();
            if f == "4" {
                // One value for two axes: refused alike.
                let (x, y) = (
                    jm(&[&calc[..], &by_f].concat()),
                    jm(&[&calc[..], &by_p].concat()),
                );
                assert_eq!(x.status.code(), Some(2));
                assert!(String::from_utf8_lossy(&x.stderr)
                    .contains("--posicast-frequency has 1 values"));
                assert!(
                    String::from_utf8_lossy(&y.stderr).contains("--posicast-period has 1 values")
                );
                continue;
            }
            same(&[&calc[..], &by_f].concat(), &[&calc[..], &by_p].concat());
        }
        if f == "4" {
            continue;
        }
        let sim = [&["simulate"][..], &two, &["--period", "1", "--json"]].concat();
        same(&[&sim[..], &by_f].concat(), &[&sim[..], &by_p].concat());
        let dir = std::env::temp_dir();
        let stem = |n: &str| {
            dir.join(format!("jm-posicast-f-{}-{n}", std::process::id()))
                .to_str()
                .unwrap()
                .to_string()
        };
        let (sf, sp) = (stem("f"), stem("p"));
        let plot = [&["plot"][..], &two, &["--period", "1"]].concat();
        assert!(jm(&[&plot[..], &by_f, &["--out", &sf]].concat())
            .status
            .success());
        assert!(jm(&[&plot[..], &by_p, &["--out", &sp]].concat())
            .status
            .success());
        for ext in ["svg", "png"] {
            let (a, b) = (format!("{sf}.{ext}"), format!("{sp}.{ext}"));
            assert_eq!(
                std::fs::read(&a).unwrap(),
                std::fs::read(&b).unwrap(),
                "{ext}"
            );
            std::fs::remove_file(a).unwrap();
            std::fs::remove_file(b).unwrap();
        }
    }
    let online = [
        "online",
        "examples/retarget.csv",
        "--profile",
        "TylerB",
        "--dt",
        "0.05",
        "--v-max",
        "0.67",
        "--a-max",
        "0.2",
        "--posicast-zeta",
        "0.05",
    ];
    same(
        &[&online[..], &["--posicast-frequency", "4"]].concat(),
        &[&online[..], &["--posicast-period", "0.25"]].concat(),
    );
    same(
        &[&online[..], &["--posicast-frequency", "4", "--json"]].concat(),
        &[&online[..], &["--posicast-period", "0.25", "--json"]].concat(),
    );
    // A frequency that is no mode's, and both forms.
    let step = [&["calc"][..], &STEP].concat();
    for (extra, needle) in [
        (
            &["--posicast-frequency", "-4"][..],
            "jm: --posicast-frequency -4: `-4` must be 0 (none) or positive, from 1e-100 to 1e100",
        ),
        (
            &["--posicast-frequency", "1e200"],
            "jm: --posicast-frequency 1e200: `1e200` must be 0 (none) or positive",
        ),
        (
            &["--posicast-frequency", "4", "--posicast-period", "0.25"],
            "error: the argument '--posicast-frequency <POSICAST_FREQUENCY>' cannot be used with '--posicast-period <POSICAST_PERIOD>'",
        ),
        (
            &["--posicast-frequency", "4", "--shaper", "zv"],
            "cannot be used with",
        ),
    ] {
        let o = jm(&[&step[..], extra].concat());
        assert_eq!(o.status.code(), Some(2), "{extra:?}");
        let e = String::from_utf8_lossy(&o.stderr);
        assert!(e.starts_with(needle) || e.contains(needle), "{extra:?}: {e}");
    }
    // The job file: frequency for period, shaper_frequency for
    // shaper_period, output for output.
    let dir = std::env::temp_dir().join(format!("jm-job-freq-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let job = |name: &str, axis: &str| {
        let path = dir.join(name);
        std::fs::write(
            &path,
            format!(
                "profile = \"TylerA\"\ndt = 0.01\n[[axis]]\np0 = 0\npf = 1\nv_max = 0.67\na_max = 0.2\n{axis}\n"
            ),
        )
        .unwrap();
        path.to_str().unwrap().to_string()
    };
    for (by_f, by_p) in [
        ("frequency = 4.0\nzeta = 0.05", "period = 0.25\nzeta = 0.05"),
        ("frequency = 0.0", "period = 0.0"),
        (
            "shaper = \"zv+zvd\"\nshaper_frequency = [2.0, 4.0]",
            "shaper = \"zv+zvd\"\nshaper_period = [0.5, 0.25]",
        ),
        (
            "shaper = \"zvd\"\nshaper_frequency = 0.5",
            "shaper = \"zvd\"\nshaper_period = 2.0",
        ),
    ] {
        let (f, p) = (job("f.toml", by_f), job("p.toml", by_p));
        for fmt in ["table", "json"] {
            let (x, y) = (
                jm(&["calc", "--job", &f, "--format", fmt]),
                jm(&["calc", "--job", &p, "--format", fmt]),
            );
            assert!(
                x.status.success(),
                "{by_f}: {}",
                String::from_utf8_lossy(&x.stderr)
            );
            assert_eq!(out(&x), out(&y), "{by_f} vs {by_p}");
        }
        let (x, y) = (
            jm(&["simulate", "--job", &f, "--period", "1"]),
            jm(&["simulate", "--job", &p, "--period", "1"]),
        );
        assert!(x.status.success());
        assert_eq!(out(&x), out(&y), "{by_f} vs {by_p}");
    }
    for (axis, needle) in [
        (
            "period = 0.25\nfrequency = 4.0",
            "axis 0: give period or frequency (the Posicast mode's), not both",
        ),
        (
            "shaper = \"zv\"\nshaper_period = 0.25\nshaper_frequency = 4.0",
            "axis 0: give shaper_period or shaper_frequency (the shaped modes'), not both",
        ),
        (
            "frequency = -4.0",
            "axis 0: frequency -4: must be 0 (none) or positive, from 1e-100 to 1e100",
        ),
        (
            "shaper = \"zv\"\nshaper_frequency = 0.0",
            "axis 0: shaper_frequency 0: must be positive, from 1e-100 to 1e100",
        ),
        (
            "shaper = \"zv\"\nshaper_frequency = 4.0\nfrequency = 4.0",
            "axis 0: give frequency (Posicast) or shaper, not both",
        ),
    ] {
        let path = job("bad.toml", axis);
        let o = jm(&["calc", "--job", &path]);
        let e = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{axis}: {e}");
        assert_eq!(e, format!("jm: {path}: {needle}\n"), "{axis}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A mode given by its frequency is shown by it too: `jm simulate`'s text
/// and JSON and `jm plot`'s title give the frequency with the period, as
/// `jm shapers --plot`'s title does; given by its period, as before.
#[test]
fn a_frequency_given_is_shown() {
    let sim = [&["simulate"][..], &STEP, &["--zeta", "0.1"]].concat();
    let text = out(&jm(&[&sim[..], &["--frequency", "42"]].concat()));
    assert!(
        text.starts_with("T = 4.5 (frequency 42, period 0.0238095, zeta 0.1)\n"),
        "{text}"
    );
    let text = out(&jm(&[&sim[..], &["--period", "0.5"]].concat()));
    assert!(
        text.starts_with("T = 4.5 (period 0.5, zeta 0.1)\n"),
        "{text}"
    );
    let j: serde_json::Value =
        serde_json::from_slice(&jm(&[&sim[..], &["--frequency", "42", "--json"]].concat()).stdout)
            .unwrap();
    assert_eq!(j["frequency"].as_f64(), Some(42.));
    assert_eq!(j["period"].as_f64(), Some(1. / 42.));
    let s = std::env::temp_dir()
        .join(format!("jm-title-{}", std::process::id()))
        .to_str()
        .unwrap()
        .to_string();
    let title = |mode: &[&str]| {
        let o = jm(&[&["plot"][..], &STEP, mode, &["--zeta", "0.1", "--out", &s]].concat());
        assert!(o.status.success());
        let svg = std::fs::read_to_string(format!("{s}.svg")).unwrap();
        let t = svg
            .lines()
            .find(|l| l.starts_with("<text ") && l.contains("font-size=\"16\""))
            .unwrap()
            .to_string();
        t
    };
    assert!(
        title(&["--frequency", "42"]).contains(
            ">TylerA: T = 4.5 s, dt = 0.1 s; mode f = 42 Hz (P = 0.0238095 s), zeta = 0.1</text>"
        ),
        "{}",
        title(&["--frequency", "42"])
    );
    assert!(
        title(&["--period", "0.5"]).contains("; mode P = 0.5 s, zeta = 0.1</text>"),
        "{}",
        title(&["--period", "0.5"])
    );
    for ext in ["svg", "png"] {
        std::fs::remove_file(format!("{s}.{ext}")).unwrap();
    }
}
