//! `jm shapers --identify FILE`: the modes of a measurement and the
//! recommended shaper, as JSON, text and a plot; bad files refused with
//! exit 2 and a message naming the line.
#![cfg(feature = "cli")]

mod common;
use common::jm_with_stdin;
use common::synth::{chirp, free_decay, TrueMode};

const MODES: [TrueMode; 2] = [
    TrueMode {
        period: 1. / 110.,
        zeta: 0.05,
    },
    TrueMode {
        period: 1. / 45.,
        zeta: 0.1,
    },
];

fn jm(args: &[&str]) -> std::process::Output {
    jm_with_stdin(args, "")
}

/// A file in the system's temporary directory, named for the test.
fn write(name: &str, text: &str) -> String {
    let path = std::env::temp_dir().join(format!("jm-cli-identify-{}-{name}", std::process::id()));
    std::fs::write(&path, text).unwrap();
    path.to_str().unwrap().to_string()
}

fn csv(header: Option<&str>, rows: impl Iterator<Item = Vec<f64>>) -> String {
    let mut s = String::new();
    if let Some(h) = header {
        s.push_str(h);
        s.push('\n');
    }
    for r in rows {
        let cells: Vec<String> = r.iter().map(|v| format!("{v:?}")).collect();
        s.push_str(&cells.join(","));
        s.push('\n');
    }
    s
}

fn floats(v: &serde_json::Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

/// The JSON has the documented shape, the modes are the simulated ones to
/// 1% in frequency and 30% in damping, and the recommendation is the
/// library's for them.
#[test]
fn json_gives_the_modes_and_the_recommendation() {
    let rec = free_decay(MODES, 2000., 0.5, 0.02, 2);
    let path = write(
        "decay.csv",
        &csv(
            Some("time,signal"),
            (0..rec.t.len()).map(|i| vec![rec.t[i], rec.signal[i]]),
        ),
    );
    let o = jm(&["shapers", "--identify", &path, "--json"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let doc: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let keys: Vec<&str> = doc
        .as_object()
        .unwrap()
        .keys()
        .map(String::as_str)
        .collect();
    assert_eq!(
        keys,
        [
            "modes",
            "recommended",
            "shapers",
            "accel",
            "scv",
            "target_smoothing"
        ]
    );
    let modes = doc["modes"].as_array().unwrap();
    assert_eq!(modes.len(), 2);
    for (m, t) in modes.iter().zip([MODES[1], MODES[0]]) {
        let f = m["frequency"].as_f64().unwrap();
        assert!((f / t.frequency() - 1.).abs() < 0.01, "{m}");
        assert!((m["period"].as_f64().unwrap() * f - 1.).abs() < 1e-12);
        assert!(
            (m["zeta"].as_f64().unwrap() / t.zeta - 1.).abs() < 0.3,
            "{m}"
        );
        for k in ["frequency_sigma", "period_sigma", "zeta_sigma"] {
            assert!(m[k].as_f64().unwrap() >= 0.);
        }
        assert_eq!(m["method"], "time_domain");
    }
    let r = &doc["recommended"];
    for k in [
        "name",
        "design_period",
        "zeta",
        "times",
        "amplitudes",
        "duration",
        "vibration",
    ] {
        assert!(!r[k].is_null(), "{k}");
    }
    let amps = floats(&r["amplitudes"]);
    assert_eq!(amps.len(), floats(&r["times"]).len());
    assert!((amps.iter().sum::<f64>() - 1.).abs() < 1e-12);
    assert!(doc["shapers"].as_array().unwrap().contains(r));
    // The library's recommendation for the same record.
    let found = jm::identify::identify(&rec.t, &[&rec.signal], &Default::default()).unwrap();
    let lib = jm::identify::recommend(&found.modes, 0.05).unwrap();
    assert_eq!(r["name"], lib.recommended.name.as_str());
    let d = r["duration"].as_f64().unwrap();
    assert!((d - lib.recommended.duration).abs() <= 1e-12 * d);
    // Its figures at a printer's corner (the defaults), as the library
    // gives them for its impulses (to the JSON reader's rounding).
    let s = jm::shaper::Shaper::from_impulses(&lib.recommended.times, &lib.recommended.amplitudes)
        .unwrap();
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-14 * b.abs();
    assert!(close(
        r["smoothing"].as_f64().unwrap(),
        s.smoothing(5000., 5.)
    ));
    assert!(close(
        r["max_accel"].as_f64().unwrap(),
        s.max_accel(0.12, 5.)
    ));
    std::fs::remove_file(path).unwrap();
}

/// A sweep with its command as the input column: the frequency-response
/// fit; text output names the modes and the recommendation.
#[test]
fn text_for_a_sweep_with_its_input() {
    let rec = chirp(MODES, 2000., (10., 300.), 3., 0.5, 0.02, 4);
    let path = write(
        "sweep.csv",
        &csv(
            None,
            (0..rec.t.len()).map(|i| vec![rec.t[i], rec.signal[i], rec.command[i]]),
        ),
    );
    let o = jm(&["shapers", "--identify", &path, "--input-column", "2"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(text.contains("2 signal columns"), "{text}");
    assert_eq!(text.matches("frequency_response").count(), 2, "{text}");
    assert!(text.contains("\nrecommended: "), "{text}");
    let o = jm(&["shapers", "--identify", &path, "--input-column", "3"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("--input-column 3: "));
    std::fs::remove_file(path).unwrap();
    // One signal column: it cannot be the input and the response too.
    let one = write(
        "sweep1.csv",
        &csv(
            None,
            (0..rec.t.len()).map(|i| vec![rec.t[i], rec.signal[i]]),
        ),
    );
    let o = jm(&["shapers", "--identify", &one, "--input-column", "1"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        String::from_utf8_lossy(&o.stderr).contains("--input-column 1: ")
            && String::from_utf8_lossy(&o.stderr).contains(
                "has one signal column; a sweep needs a response column besides its input"
            )
    );
    std::fs::remove_file(one).unwrap();
}

#[test]
fn plot_writes_svg_and_png() {
    let rec = free_decay(MODES, 2000., 0.5, 0.02, 2);
    let path = write(
        "plot.csv",
        &csv(
            None,
            (0..rec.t.len()).map(|i| vec![rec.t[i], rec.signal[i]]),
        ),
    );
    let stem = std::env::temp_dir().join(format!("jm-cli-identify-{}-plot", std::process::id()));
    let stem = stem.to_str().unwrap();
    let o = jm(&["shapers", "--identify", &path, "--plot", stem]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let svg = std::fs::read_to_string(format!("{stem}.svg")).unwrap();
    assert!(svg.starts_with("<svg") || svg.starts_with("<?xml"));
    assert!(svg.contains("power [dB]") && svg.contains("residual vibration [%]"));
    let png = std::fs::read(format!("{stem}.png")).unwrap();
    assert_eq!(&png[1..4], b"PNG");
    for f in [format!("{stem}.svg"), format!("{stem}.png"), path] {
        std::fs::remove_file(f).unwrap();
    }
}

/// Bad files: exit 2 and a message naming the file and the line.
#[test]
fn bad_files_are_exit_2() {
    let good: String = (0..64)
        .map(|i| format!("{},{}\n", i as f64 * 0.01, (i as f64).sin()))
        .collect();
    let cases: Vec<(String, String)> = vec![
        (
            "t,y\n0,1\n0.01,x\n".into(),
            "line 3, column 2: \"x\" is not a finite number".into(),
        ),
        (
            "0,1\n0.01,nan\n".into(),
            "line 2, column 2: \"nan\" is not a finite number".into(),
        ),
        (
            "0,1\n0.01,1,2\n".into(),
            "line 2: 3 columns, the first row has 2".into(),
        ),
        (
            "0\n1\n".into(),
            "line 1: give the time and at least one signal column".into(),
        ),
        ("t,y\n".into(), "no rows of numbers".into()),
        (
            "0,1\n1,2\n".into(),
            "2 samples: at least 16 are needed".into(),
        ),
        (
            good.replace("0.2,", "0.1,"),
            "line 21: time 20 is not after the one before it".into(),
        ),
    ];
    for (i, (text, msg)) in cases.iter().enumerate() {
        let path = write(&format!("bad{i}.csv"), text);
        let o = jm(&["shapers", "--identify", &path]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{text}: {err}");
        assert!(
            err.contains(&path) && err.contains(msg.as_str()),
            "{msg}: {err}"
        );
        std::fs::remove_file(path).unwrap();
    }
    let o = jm(&["shapers", "--identify", "/nonexistent/jm-identify.csv"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("/nonexistent/jm-identify.csv"));
    // --identify takes no --period; --period or --identify is needed.
    let o = jm(&["shapers", "--identify", "x.csv", "--period", "1"]);
    assert_eq!(o.status.code(), Some(2));
    let o = jm(&["shapers"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("--period"));
}
