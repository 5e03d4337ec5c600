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
