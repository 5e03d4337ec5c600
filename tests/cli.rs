//! End-to-end runs of the `jm` binary (feature "cli"), bad input included.
#![cfg(feature = "cli")]

mod common;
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
    let j: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(j["profile"], "const");
    assert_eq!(j["duration"], 23.5);
    assert_eq!(j["axes"]["az"]["peak_accel"], 6000.0);
    for key in [
        "peak_rate",
        "peak_rate_time",
        "min_angle",
        "min_angle_time",
        "max_angle",
        "max_angle_time",
        "avg_power",
    ] {
        assert!(j["axes"]["az"][key].is_f64(), "{key} missing from {j}");
    }
    let el = &j["axes"]["el"];
    assert_eq!(
        (&el["peak_accel"], &el["peak_rate"], &el["peak_rate_time"]),
        (&25600.0.into(), &32000.0.into(), &6.75.into())
    );
    assert_eq!(j["violations"], serde_json::json!([]));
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
    let doc: serde_json::Value = serde_json::from_str(&j).unwrap();
    assert!(
        doc["violations"]
            .as_array()
            .unwrap()
            .contains(&serde_json::json!(
                {"entry": 2, "axis": "el", "kind": "angle", "value": 55000.0, "limit": 50000.0}
            )),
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
        "\"interval\":1.0,",
        "\"start_time\":0.0,",
        "\"start\":{\"az\":12000.0,\"el\":-30000.0,",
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
    // From az 40,000 µrad at 35,000 µrad/s the memo's plan would pass az
    // max (50,000); the plan taken brakes first and stays inside (exit 0),
    // and the JSON shows it as motion.
    let state = [
        "scan",
        "safe",
        "--config",
        CFG,
        "--state",
        "40000,-10000,35000,0",
    ];
    let o = jm(&state);
    assert!(o.status.success(), "{}", stdout(&o));
    assert!(stdout(&o).contains("the memo's plan would pass the az limit 50000"));
    assert!(stdout(&o).contains("travel -7.275958e-12 to 46125\n"));
    let o = jm(&[&state[..], &["--json"]].concat());
    let j = stdout(&o);
    for key in [
        "\"method\":\"brake-first\"",
        "\"within_limits\":true",
        "\"limit_passed\":{\"axis\":\"az\",\"limit\":50000.0}",
        "\"pieces\":[{\"duration\":0.35,\"accel\":-100000.0}",
        "\"travel\":{\"min\":",
        ",\"max\":46125.0}",
    ] {
        assert!(j.contains(key), "{key} in {j}");
    }
    assert!(!j.contains("\"estop\""));
    // Beyond Eq. 10's critical rate: the e-stop takes over, exit 1.
    let o = jm(&[
        "scan",
        "safe",
        "--config",
        CFG,
        "--state",
        "49900,-10000,19000,0",
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(1));
    let j = stdout(&o);
    assert!(
        j.contains("\"method\":\"estop\"") && j.contains("\"estop\":{\"time\":0.0,\"axis\":\"az\""),
        "{j}"
    );
}

#[test]
fn every_subcommand_has_help_with_an_example() {
    for args in [
        &["demo", "--help"][..],
        &["calc", "--help"],
        &["online", "--help"],
        &["scan", "check", "--help"],
        &["scan", "sample", "--help"],
        &["scan", "safe", "--help"],
        &["scan", "estop", "--help"],
    ] {
        let o = jm(args);
        assert!(o.status.success());
        assert!(stdout(&o).contains("Example"), "{args:?}");
    }
    assert_bad_input(&jm(&["scan", "frobnicate"]), "frobnicate");
}

/// The figures table: (figure, curve) -> [T, ringing, peak after, offset,
/// start step, end step].
fn figures_table(text: &str) -> Vec<(String, String, [f64; 6])> {
    text.lines()
        .skip(1)
        .take_while(|l| !l.trim().is_empty())
        .map(|l| {
            let w: Vec<&str> = l.split_whitespace().collect();
            let n = w.len();
            let nums: Vec<f64> = w[n - 6..].iter().map(|x| x.parse().unwrap()).collect();
            (
                w[0].to_string(),
                w[1..n - 6].join(" "),
                nums.try_into().unwrap(),
            )
        })
        .collect()
}

/// Every claim of the memo's Figures 7, 9 and 12-14 that `jm figures`
/// draws, read from its table (columns: T, ringing, peak after, offset).
/// An arcsecond is 1/3600 degree.
#[test]
fn figures_show_what_the_memo_shows() {
    let dir = std::env::temp_dir().join(format!("jm-figures-{}", std::process::id()));
    let o = jm(&["figures", dir.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    assert_eq!(
        text,
        std::fs::read_to_string(dir.join("figures.txt")).unwrap()
    );
    let rows = figures_table(&text);
    let get = |f: &str, c: &str| {
        rows.iter()
            .find(|r| r.0 == f && r.1 == c)
            .unwrap_or_else(|| panic!("{f} {c}"))
            .2
    };
    let arcsec = 1. / 3600.;
    // Fig. 7: "6.3 versus 4.5 s"; TylerA "about +-0.01 degree"; TylerB
    // "about one arcsecond"; SvH3 and SvH4 "even smaller vibration levels";
    // T grows from TylerA to SvH4 (the vertical lines).
    let (a, b, s3, s4) = (
        get("fig07", "TylerA"),
        get("fig07", "TylerB"),
        get("fig07", "SvH3"),
        get("fig07", "SvH4"),
    );
    assert!(
        (a[0] - 4.5).abs() < 0.05 && (b[0] - 6.3).abs() < 0.05,
        "{a:?} {b:?}"
    );
    assert!(a[0] < b[0] && b[0] < s3[0] && s3[0] < s4[0]);
    assert!((0.005..0.02).contains(&a[2]), "TylerA {}", a[2]);
    assert!(
        (0.5 * arcsec..2. * arcsec).contains(&b[2]),
        "TylerB {}",
        b[2]
    );
    assert!(
        s3[1] < b[1] && s4[1] < b[1],
        "SvH3 {} SvH4 {} TylerB {}",
        s3[1],
        s4[1],
        b[1]
    );
    // Fig. 9 (damped): the six-period TylerA leaves "much less than an
    // arcsecond"; SvH3 less than the fastest TylerA, but it "cannot compete
    // with the exact-timing technique".
    let six = get("fig09", "TylerA T=6P");
    assert_eq!(six[0], 6.);
    assert!(six[1] < 0.25 * arcsec, "{}", six[1]);
    let s3 = get("fig09", "SvH3");
    assert!(s3[1] < get("fig09", "TylerA fastest")[1] && six[1] < s3[1]);
    // Fig. 12 (undamped): six periods and Posicast cancel to rounding
    // (1e-14 measured; 1e-12 asserted); Posicast is "one-half cycle longer
    // than the fastest possible trajectory" (to a step).
    let fast = get("fig12", "TylerA fastest");
    let pc = get("fig12", "TylerA+Posicast");
    assert!(fast[1] > 0.005);
    assert!(
        get("fig12", "TylerA T=6P")[1] <= 1e-12 && pc[1] <= 1e-12,
        "{pc:?}"
    );
    assert!(
        (pc[0] - (fast[0] + 0.5)).abs() <= 0.001 + 1e-9,
        "{pc:?} {fast:?}"
    );
    // Fig. 13: TylerB "about +-5 arcsec", SvH3 "about half as much", and
    // TylerA + Posicast "perfect" and "the fastest trajectory shown".
    let (b, s3, pc) = (
        get("fig13", "TylerB"),
        get("fig13", "SvH3"),
        get("fig13", "TylerA+Posicast"),
    );
    assert!(
        (3. * arcsec..8. * arcsec).contains(&b[2]),
        "TylerB {}",
        b[2] / arcsec
    );
    assert!(
        (0.4..0.65).contains(&(s3[2] / b[2])),
        "SvH3/TylerB {}",
        s3[2] / b[2]
    );
    assert!(pc[1] <= 1e-12 && pc[2] <= 1e-12, "{pc:?}");
    assert!(pc[0] < b[0] && pc[0] < s3[0], "T {pc:?} {b:?} {s3:?}");
    // Fig. 14 (undamped, P = 1 s): with Posicast only the constant offset
    // -af/w^2 is left, and "the pure jmTylerC vibrating trace ... is offset
    // by exactly the same amount".
    let w = 2. * std::f64::consts::PI;
    let offset = -0.015 / (w * w);
    let (c, pc) = (get("fig14", "TylerC"), get("fig14", "TylerC+Posicast"));
    assert!(pc[1] <= 1e-12, "ringing {}", pc[1]);
    // The table prints 4 significant digits.
    assert!(
        (pc[3] - offset).abs() <= 5e-4 * offset.abs() && c[3] == pc[3],
        "{pc:?} {c:?}"
    );
    assert!(
        (pc[2] - offset.abs()).abs() <= 5e-4 * offset.abs(),
        "peak after {}",
        pc[2]
    );
    assert!(c[1] > 1e-3, "plain TylerC rings: {}", c[1]);
    // The plots: valid SVG and PNG of non-trivial size.
    for stem in ["fig07", "fig09", "fig12", "fig13", "fig14"] {
        let svg = std::fs::read_to_string(dir.join(format!("{stem}.svg"))).unwrap();
        assert!(
            svg.starts_with("<svg xmlns=\"http://www.w3.org/2000/svg\"")
                && svg.trim_end().ends_with("</svg>")
        );
        assert!(svg.len() > 20_000 && svg.matches("<polyline").count() >= 6);
        assert_eq!(svg.matches('<').count(), svg.matches('>').count());
        let bytes = std::fs::read(dir.join(format!("{stem}.png"))).unwrap();
        let decoder = png::Decoder::new(std::io::Cursor::new(&bytes));
        let mut reader = decoder.read_info().expect("a valid PNG");
        let mut buf = vec![0; reader.output_buffer_size().unwrap()];
        let info = reader.next_frame(&mut buf).unwrap();
        assert_eq!((info.width, info.height), (900, 640));
        let inked = buf.chunks(3).filter(|p| p.iter().any(|&c| c < 200)).count();
        assert!(inked > 10_000, "{stem}.png has only {inked} drawn pixels");
    }
}

const STEP: [&str; 10] = [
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
];

#[test]
fn figures_into_an_unusable_directory_is_a_one_line_error() {
    let file = temp("not-a-dir", "x");
    assert_bad_input(&jm(&["figures", &file]), "not-a-dir");
    assert_bad_input(&jm(&["figures"]), "OUTDIR");
}

#[test]
fn calc_from_flags_and_job_files() {
    let mut args = vec!["calc"];
    args.extend(STEP);
    args.extend(["--a-max", "0.2", "--format", "json"]);
    let o = jm(&args);
    assert!(o.status.success(), "{}", stderr(&o));
    let j = stdout(&o);
    assert!(
        j.starts_with("{\"duration\":4.5,\"n_t\":45,\"dt\":0.1,"),
        "{j}"
    );
    // The memo's demonstration as a job file, from jm::demo's inputs.
    let axis = |m: &jm::Move| {
        format!(
            "[[axis]]\np0 = {}\nv0 = {}\npf = {}\nvf = {}\nv_max = {}\na_max = {}\n",
            m.p0, m.v0, m.pf, m.vf, m.v_max, m.a_max
        )
    };
    let [a0, a1] = jm::demo::inputs();
    let text = format!(
        "profile = \"TylerB\"\ndt = {}\ntf = {}\n{}{}",
        jm::demo::DT,
        jm::demo::TF,
        axis(&a0),
        axis(&a1)
    );
    let job = temp("job.toml", &text);
    let o = jm(&["calc", "--job", &job, "--rows", "-50"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).contains("nAxes=2 n_T=495 dt=0.02"));
    let json = temp("job.json", "{\"profile\":\"SvH3\",\"dt\":0.05,\"time\":8.0,\"axis\":[{\"p0\":0,\"pf\":1,\"v_max\":0.67,\"a_max\":0.2,\"period\":1.0}]}");
    let o = jm(&["calc", "--job", &json, "--format", "csv"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let csv = stdout(&o);
    assert!(csv.starts_with("t,p_0,v_0,a_0\n0,0,"));
    // The header, the 160 rows and the end state at T = 8.
    assert_eq!(csv.lines().count(), 1 + 160 + 1);
    assert!(csv.ends_with("\n8,1,0,0\n"), "{}", &csv[csv.len() - 40..]);
    // Bad input: a jm error code, a bad list, a bad job file.
    let mut bad = vec!["calc"];
    bad.extend(STEP);
    bad.extend(["--a-max", "-1"]);
    assert_bad_input(
        &jm(&bad),
        "jmcNegAmaxError: axis 0: a_max must be positive and finite, got -1",
    );
    let mut bad = vec!["calc"];
    bad.extend(STEP);
    bad.extend(["--a-max", "0.2,0.3"]);
    assert_bad_input(&jm(&bad), "--a_max has 2 values, --p0 has 1");
    let job = temp(
        "bad.toml",
        "profile = \"TylerQ\"\ndt = 0.1\n[[axis]]\np0 = 0\npf = 1\nv_max = 1\na_max = 1\n",
    );
    assert_bad_input(&jm(&["calc", "--job", &job]), "unknown profile `TylerQ`");
    let job = temp("bad2.toml", "profile = \"TylerA\"\ndt = 0.1\nwhat = 1\n[[axis]]\np0 = 0\npf = 1\nv_max = 1\na_max = 1\n");
    assert_bad_input(&jm(&["calc", "--job", &job]), "what");
}

#[test]
fn simulate_and_plot() {
    let mut args = vec!["simulate"];
    args.extend(STEP);
    args.extend(["--a-max", "0.2", "--period", "1", "--qd", "0.05", "--json"]);
    let o = jm(&args);
    assert!(o.status.success(), "{}", stderr(&o));
    let j = stdout(&o);
    assert!(j.starts_with("{\"duration\":4.5,\"period\":1.0,"), "{j}");
    assert!(j.contains("\"ringing\":"));
    let mut bad = args.clone();
    let i = bad.iter().position(|a| *a == "--period").unwrap();
    bad[i + 1] = "-1";
    assert_bad_input(&jm(&bad), "period");
    let out = std::env::temp_dir().join(format!("jm-plot-{}", std::process::id()));
    let out = out.to_str().unwrap();
    let mut args = vec!["plot"];
    args.extend(STEP);
    args.extend([
        "--a-max", "0.2", "--period", "1", "--qd", "0.05", "--out", out,
    ]);
    let o = jm(&args);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(std::fs::metadata(format!("{out}.svg")).unwrap().len() > 10_000);
    assert!(std::fs::read(format!("{out}.png"))
        .unwrap()
        .starts_with(b"\x89PNG\r\n\x1a\n"));
}

/// docs/figures/figures.txt (the table docs/figures.md shows) is what
/// `jm figures` makes now: the committed table agrees with a fresh run (to
/// 1e-6 relative, or 1e-12 absolute for rounding-level values).
#[test]
fn committed_figures_table_is_current() {
    let dir = std::env::temp_dir().join(format!("jm-figures-doc-{}", std::process::id()));
    let fresh = stdout(&jm(&["figures", dir.to_str().unwrap()]));
    let committed =
        std::fs::read_to_string("docs/figures/figures.txt").expect("docs/figures/figures.txt");
    let (a, b) = (figures_table(&fresh), figures_table(&committed));
    assert_eq!(
        a.len(),
        b.len(),
        "regenerate with `jm figures docs/figures`"
    );
    for (x, y) in a.iter().zip(&b) {
        assert_eq!((&x.0, &x.1), (&y.0, &y.1));
        for (u, v) in x.2.iter().zip(&y.2) {
            assert!(
                (u - v).abs() <= 1e-12 + 1e-6 * u.abs().max(v.abs()),
                "{} {}: {u} vs {v}; regenerate with `jm figures docs/figures`",
                x.0,
                x.1
            );
        }
    }
}

/// `jm simulate` reports no ringing for a cancelled mode (it
/// reads the free oscillation after the end, not the last table segment),
/// at dt 0.1, 0.02 and 0.001; near critical damping the ringing is the
/// largest excursion left, which the 5-period peak samples (200 a period:
/// within 2e-4 of it), not an amplitude that grows without bound.
#[test]
fn simulate_reports_no_ringing_for_a_cancelled_mode() {
    let run = |dt: &'static str, extra: &[&str]| {
        let base = [&["simulate"][..], &common::step_flags(dt), &["--json"]].concat();
        let o = jm(&[&base[..], extra].concat());
        assert!(o.status.success(), "{}", stderr(&o));
        let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        let a = &v["axes"][0];
        (
            a["ringing"].as_f64().unwrap(),
            a["peak_after"].as_f64().unwrap(),
        )
    };
    for dt in ["0.1", "0.02", "0.001"] {
        let (ring, peak) = run(dt, &["--posicast-period", "1", "--period", "1"]);
        assert!(
            ring <= 1e-12 && peak <= 1e-12,
            "dt {dt}: ringing {ring}, peak after {peak}"
        );
    }
    for zeta in ["0.9999999", "0.5", "0.01"] {
        let (ring, peak) = run("0.02", &["--period", "1", "--zeta", zeta]);
        assert!(
            ring > 0. && (ring - peak).abs() <= 2e-4 * ring,
            "zeta {zeta}: {ring} vs {peak}"
        );
    }
}
