//! `jm shapers`: every shaper for a mode, as text and JSON, the
//! robust choice for a range of periods, and the sensitivity plot.
#![cfg(feature = "cli")]

mod common;
use common::jm_with_stdin;
use jm::shaper::{Design, Mode, Shaper};

fn jm(args: &[&str]) -> std::process::Output {
    jm_with_stdin(args, "")
}

fn json(args: &[&str]) -> serde_json::Value {
    let o = jm(args);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    serde_json::from_slice(&o.stdout).unwrap()
}

fn floats(v: &serde_json::Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

/// Equal to the last bit or two: serde_json's default float parsing is not
/// exact to the ulp.
fn same(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len()
        && a.iter()
            .zip(b)
            .all(|(x, y)| (x - y).abs() <= 4. * f64::EPSILON * y.abs())
}

const NAMES: [&str; 10] = [
    "zv",
    "zvd",
    "zvdd",
    "mzv",
    "ei",
    "2hump_ei",
    "3hump_ei",
    "posicast",
    "posicast_quarter",
    "posicast_double",
];

/// Every shaper, by its name, with impulses from 0 that sum to 1, spaced by
/// the damped period, the residual and band of the library, and the
/// sensitivity curve from 0.5 to 1.5.
#[test]
fn json_lists_every_shaper() {
    for zeta in [0.0, 0.1] {
        let z = zeta.to_string();
        let doc = json(&["shapers", "--period", "0.8", "--zeta", &z, "--json"]);
        let shapers = doc["shapers"].as_array().unwrap();
        let names: Vec<&str> = shapers
            .iter()
            .map(|s| s["name"].as_str().unwrap())
            .collect();
        assert_eq!(names, NAMES);
        let mode = Mode { period: 0.8, zeta };
        for (s, d) in shapers.iter().zip(Design::ALL) {
            let (t, a) = (floats(&s["times"]), floats(&s["amplitudes"]));
            let lib = Shaper::design(d, mode).unwrap();
            assert!(same(&t, lib.times()) && same(&a, lib.amplitudes()), "{d:?}");
            assert_eq!(t[0], 0.0);
            assert!((a.iter().sum::<f64>() - 1.).abs() <= 1e-12);
            assert_eq!(s["duration"].as_f64().unwrap(), *t.last().unwrap());
            assert!(same(
                &[s["residual"].as_f64().unwrap()],
                &[lib.residual(mode)]
            ));
            let band = floats(&s["band"]);
            let (lo, hi) = lib.band(mode, 0.05).unwrap();
            assert!(same(&band, &[lo, hi]), "{d:?}: {band:?}");
            let r = floats(&s["sensitivity"]["ratio"]);
            let v = floats(&s["sensitivity"]["residual"]);
            assert_eq!((r.len(), r[0], r[50], r[100]), (101, 0.5, 1.0, 1.5));
            assert!((v[50] - lib.residual(mode)).abs() <= 1e-12);
        }
        // ZVD: impulses half a damped period apart.
        let td = 0.8 / (1. - zeta * zeta).sqrt();
        let zvd = floats(&shapers[1]["times"]);
        assert!((zvd[1] - td / 2.).abs() <= 1e-15 && (zvd[2] - td).abs() <= 1e-15);
    }
}

/// The text lists one line per shaper.
#[test]
fn text_lists_every_shaper() {
    let o = jm(&["shapers", "--period", "1"]);
    assert!(o.status.success());
    let text = String::from_utf8(o.stdout).unwrap();
    for n in NAMES {
        assert!(
            text.lines().any(|l| l.starts_with(n)),
            "{n} missing: {text}"
        );
    }
    assert!(text.contains("zvd                     3          1            0    0.8564..1.1436"));
}

/// `--shaper`'s help names every shaper.
#[test]
fn help_names_every_shaper() {
    let o = jm(&["calc", "--help"]);
    let help = String::from_utf8(o.stdout).unwrap().replace('\n', " ");
    for n in NAMES {
        assert!(help.contains(n), "{n} missing from --shaper's help");
    }
}

/// The robust choice stays within V_tol over the whole range (checked here
/// at 10,001 periods), and nothing shorter does at its design periods; a
/// range no shaper covers is exit 1.
#[test]
fn robust_choice_covers_the_range() {
    // docs/shapers.md: for 0.9..1.1 s, EI designed for 0.8803 s, outside the range.
    let doc = json(&["shapers", "--period", "1", "--range", "0.9,1.1", "--json"]);
    assert_eq!(doc["robust"]["name"], "ei");
    assert!((doc["robust"]["design_period"].as_f64().unwrap() - 0.8803).abs() < 1e-4);
    let lib = jm::shaper::robust((0.9, 1.1), (0., 0.), 0.05)
        .unwrap()
        .unwrap();
    assert!(same(
        &[doc["robust"]["design_period"].as_f64().unwrap()],
        &[lib.design_mode.period]
    ));
    for (lo, hi) in [(0.9, 1.1), (0.95, 1.05), (0.8, 1.25)] {
        let range = format!("{lo},{hi}");
        let doc = json(&["shapers", "--period", "1", "--range", &range, "--json"]);
        let r = &doc["robust"];
        let d: Design = r["name"].as_str().unwrap().parse().unwrap();
        let p = r["design_period"].as_f64().unwrap();
        let s = Shaper::design(
            d,
            Mode {
                period: p,
                zeta: 0.,
            },
        )
        .unwrap();
        assert!(same(&[r["duration"].as_f64().unwrap()], &[s.duration()]));
        let worst = (0..=10_000)
            .map(|i| lo + (hi - lo) * i as f64 / 10_000.)
            .map(|q| {
                s.residual(Mode {
                    period: q,
                    zeta: 0.,
                })
            })
            .fold(0., f64::max);
        assert!(worst <= 0.05 + 1e-9, "{range}: {d:?} at {p}: {worst}");
        // ZV, the shortest kind, covers none of these ranges at any design
        // period (its band is only 1 -+ 0.032 in frequency).
        assert!(
            s.duration()
                > Shaper::design(
                    Design::Zv,
                    Mode {
                        period: p,
                        zeta: 0.
                    }
                )
                .unwrap()
                .duration()
        );
    }
    let o = jm(&["shapers", "--period", "1", "--range", "0.5,2"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&o.stdout).contains("no shaper stays within V_tol = 0.05"));
}

/// Each shaper's figures in `--json`: smoothing at --accel and --scv,
/// max_accel for --smoothing, and the vibration over --zeta-range, equal
/// to the library's (to the JSON reader's rounding); the robust choice judged over the damping range.
#[test]
fn figures_and_damping_range_in_json() {
    let doc = json(&[
        "shapers",
        "--period",
        "0.02",
        "--zeta",
        "0.1",
        "--zeta-range",
        "0.075,0.15",
        "--accel",
        "3000",
        "--scv",
        "2",
        "--smoothing",
        "0.1",
        "--range",
        "0.019,0.021",
        "--json",
    ]);
    assert_eq!(doc["zeta_range"], serde_json::json!([0.075, 0.15]));
    let mode = Mode {
        period: 0.02,
        zeta: 0.1,
    };
    for e in doc["shapers"].as_array().unwrap() {
        let d: Design = e["name"].as_str().unwrap().parse().unwrap();
        let s = Shaper::design(d, mode).unwrap();
        assert!(
            same(
                &[e["smoothing"].as_f64().unwrap()],
                &[s.smoothing(3000., 2.)]
            ),
            "{d:?} smoothing"
        );
        assert!(
            same(&[e["max_accel"].as_f64().unwrap()], &[s.max_accel(0.1, 2.)]),
            "{d:?} max_accel"
        );
        assert!(
            same(
                &[e["vibration"].as_f64().unwrap()],
                &[s.vibration_over(0.02, (0.075, 0.15))]
            ),
            "{d:?} vibration"
        );
    }
    let lib = jm::shaper::robust((0.019, 0.021), (0.075, 0.15), 0.05)
        .unwrap()
        .unwrap();
    assert_eq!(doc["robust"]["name"], lib.design.name());
    assert!(same(
        &[doc["robust"]["design_zeta"].as_f64().unwrap()],
        &[lib.design_mode.zeta]
    ));
    assert!(same(
        &[doc["robust"]["worst"].as_f64().unwrap()],
        &[lib.worst]
    ));
}

#[test]
fn bad_input_is_exit_2() {
    for (args, msg) in [
        (
            &["shapers", "--period", "0"][..],
            "the period must be positive, from 1e-100 to 1e100",
        ),
        (
            &["shapers", "--period", "1", "--zeta", "1"],
            "the damping ratio must be 0, or from 1e-100 to below 1",
        ),
        (
            &["shapers", "--period", "1", "--vtol", "1"],
            "--vtol 1: must be from 1e-100 to below 1",
        ),
        (
            &["shapers", "--period", "1", "--range", "2,1"],
            "--range \"2,1\": give PMIN,PMAX",
        ),
        (
            &["shapers", "--period", "1", "--zeta-range", "0.2,0.1"],
            "--zeta-range \"0.2,0.1\": give ZMIN,ZMAX, two damping ratios, 0 <= ZMIN <= ZMAX < 1",
        ),
        (
            &["shapers", "--period", "1", "--accel", "-1"],
            "--accel -1: must be positive, from 1e-100 to 1e100",
        ),
        (
            &["shapers", "--period", "1", "--scv", "nan"],
            "--scv NaN: must be positive, from 1e-100 to 1e100",
        ),
    ] {
        let o = jm(args);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        assert!(String::from_utf8_lossy(&o.stderr).contains(msg), "{args:?}");
    }
}

/// The plot: an SVG with one curve per shaper and the tolerance (each
/// curve tagged with its name; the grid, ticks and legend are polylines
/// too), each named in the legend, and a PNG.
#[test]
fn plot_draws_every_curve() {
    let dir = std::env::temp_dir().join(format!("jm-shapers-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let stem = dir.join("sens");
    let o = jm(&["shapers", "--period", "1", "--plot", stem.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let svg = std::fs::read_to_string(stem.with_extension("svg")).unwrap();
    assert_eq!(svg.matches("class=\"curve\"").count(), NAMES.len() + 1);
    for n in NAMES {
        assert_eq!(
            svg.matches(&format!("data-label=\"{n}\"")).count(),
            1,
            "{n}"
        );
        assert!(svg.contains(&format!(">{n}</text>")), "{n}");
    }
    let png = std::fs::read(stem.with_extension("png")).unwrap();
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
    std::fs::remove_dir_all(&dir).unwrap();
}

const STEP: [&str; 12] = common::step_flags("0.001");

fn ringing(extra: &[&str]) -> f64 {
    let mut args = vec!["simulate"];
    args.extend(STEP);
    args.extend(extra);
    args.push("--json");
    json(&args)["axes"][0]["ringing"].as_f64().unwrap()
}

/// `--shaper` on calc/simulate/plot: a ZVD-shaped step leaves its mode
/// still (to 1e-9) where the plain step rings; `zv+zvd` with two periods
/// cancels both modes.
#[test]
fn shaper_flags_cancel_the_modes() {
    assert!(ringing(&["--period", "1"]) > 1e-3);
    assert!(ringing(&["--period", "1", "--shaper", "zvd", "--shaper-period", "1"]) <= 1e-9);
    let two = ["--shaper", "zv+zvd", "--shaper-period", "1+0.4"];
    for p in ["1", "0.4"] {
        let mut a = vec!["--period", p];
        a.extend(two);
        assert!(ringing(&a) <= 1e-9, "period {p}");
    }
    // Damped: the damping ratio in the form of the periods.
    let z = [
        "--period",
        "1",
        "--zeta",
        "0.1",
        "--shaper",
        "zvd",
        "--shaper-period",
        "1",
        "--shaper-zeta",
        "0.1",
    ];
    // (Here Td/2 = 0.5025 s is not a whole number of steps, and the mode
    // is still cancelled to 1e-12.)
    assert!(ringing(&z) <= 1e-9);
    assert!(ringing(&["--period", "1", "--zeta", "0.1"]) > 1e-3);
}

/// A job file's shaper keys give the same trajectory as the flags.
#[test]
fn job_file_shapers_equal_the_flags() {
    let dir = std::env::temp_dir().join(format!("jm-shaper-job-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let job = dir.join("job.toml");
    std::fs::write(
        &job,
        "profile = \"TylerA\"\ndt = 0.001\n[[axis]]\np0 = 0\npf = 1\nv_max = 0.67\na_max = 0.2\n\
         shaper = \"zv+zvd\"\nshaper_period = [1.0, 0.4]\n",
    )
    .unwrap();
    let from_file = json(&["calc", "--job", job.to_str().unwrap(), "--format", "json"]);
    let mut args = vec!["calc"];
    args.extend(STEP);
    args.extend([
        "--shaper",
        "zv+zvd",
        "--shaper-period",
        "1+0.4",
        "--format",
        "json",
    ]);
    assert_eq!(from_file, json(&args));
    std::fs::write(
        &job,
        "profile = \"TylerA\"\ndt = 0.001\n[[axis]]\np0 = 0\npf = 1\nv_max = 0.67\na_max = 0.2\n\
         shaper = \"zv\"\nshaper_period = 1.0\nperiod = 1.0\n",
    )
    .unwrap();
    let o = jm(&["calc", "--job", job.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        String::from_utf8_lossy(&o.stderr).contains("give period (Posicast) or shaper, not both")
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn bad_shaper_flags_are_exit_2() {
    for (extra, msg) in [
        (
            &["--shaper", "zz", "--shaper-period", "1"][..],
            "unknown shaper `zz`",
        ),
        (
            &["--shaper", "zv", "--shaper-period", "1+2"],
            "give one each per mode",
        ),
        (
            &["--shaper-period", "1"],
            "--shaper-period and --shaper-zeta need --shaper",
        ),
        (&["--shaper", "zv"], "give --shaper-period with --shaper"),
        (
            &["--shaper", "zv", "--shaper-period", "0"],
            "the period must be positive",
        ),
        (
            &["--shaper", "zv,zv", "--shaper-period", "1,1"],
            "one entry per axis (1)",
        ),
    ] {
        let mut args = vec!["calc"];
        args.extend(STEP);
        args.extend(extra);
        let o = jm(&args);
        assert_eq!(o.status.code(), Some(2), "{extra:?}");
        assert!(
            String::from_utf8_lossy(&o.stderr).contains(msg),
            "{extra:?}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
    }
}
