//! The command line's plots: units on every axis, a legend in each panel
//! (not one beside the plot), `jm plot` of a motion alone (position,
//! velocity, acceleration, jerk) and with a mode (the response and the
//! residual in real units, its magnification stated), and `jm shapers
//! --plot` in Hz with the ratio above, a style per shaper and a log option.
#![cfg(feature = "cli")]

mod common;
use common::jm_with_stdin;

fn jm(args: &[&str]) -> std::process::Output {
    jm_with_stdin(args, "")
}

fn stderr(o: &std::process::Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

const STEP: [&str; 12] = common::step_flags("0.02");

/// A per-test file stem in the system's temporary directory.
fn stem(name: &str) -> String {
    let p = std::env::temp_dir().join(format!("jm-cli-plots-{}-{name}", std::process::id()));
    p.to_str().unwrap().to_string()
}

/// Runs `jm args --out|--plot STEM`-style commands that write STEM.svg
/// and STEM.png, checks the PNG decodes (900 px wide, some ink), and
/// returns the SVG.
fn written(args: &[&str], stem: &str) -> String {
    let o = jm(args);
    assert!(o.status.success(), "{args:?}: {}", stderr(&o));
    let bytes = std::fs::read(format!("{stem}.png")).unwrap();
    let decoder = png::Decoder::new(std::io::Cursor::new(&bytes));
    let mut reader = decoder.read_info().expect("a valid PNG");
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut buf).unwrap();
    assert_eq!(info.width, 900);
    assert!(info.height >= 640);
    let inked = buf.chunks(3).filter(|p| p.iter().any(|&c| c < 200)).count();
    assert!(inked > 10_000, "{stem}.png has only {inked} drawn pixels");
    let svg = std::fs::read_to_string(format!("{stem}.svg")).unwrap();
    for f in [format!("{stem}.svg"), format!("{stem}.png")] {
        std::fs::remove_file(f).unwrap();
    }
    assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
    svg
}

/// One `<text>` of the SVG.
#[derive(Debug)]
struct Text {
    x: f64,
    y: f64,
    anchor: String,
    vertical: bool,
    body: String,
}

fn attr<'a>(tag: &'a str, name: &str) -> Option<&'a str> {
    let from = tag.find(&format!(" {name}=\""))? + name.len() + 3;
    tag[from..].split('"').next()
}

fn texts(svg: &str) -> Vec<Text> {
    svg.lines()
        .filter(|l| l.starts_with("<text "))
        .map(|l| {
            let (tag, rest) = l.split_once('>').unwrap();
            Text {
                x: attr(tag, "x").unwrap().parse().unwrap(),
                y: attr(tag, "y").unwrap().parse().unwrap(),
                anchor: attr(tag, "text-anchor").unwrap_or("start").to_string(),
                vertical: tag.contains("rotate(-90"),
                body: rest.trim_end_matches("</text>").replace("&amp;", "&"),
            }
        })
        .collect()
}

/// The y axes' tick labels, panel by panel (each panel's are written
/// from its lowest value up, so a label lower on the page than the one
/// before starts the next panel).
fn y_ticks(svg: &str) -> Vec<Vec<f64>> {
    let mut out: Vec<Vec<f64>> = Vec::new();
    let mut last = f64::INFINITY;
    for t in texts(svg) {
        if t.anchor != "end" || t.vertical || t.x > 80. {
            continue;
        }
        if t.y > last || out.is_empty() {
            out.push(vec![]);
        }
        last = t.y;
        out.last_mut().unwrap().push(t.body.parse().unwrap());
    }
    out
}

/// The x axis's tick labels (below the last panel).
fn x_ticks(svg: &str, bottom: bool) -> Vec<f64> {
    let ts = texts(svg);
    let ys: Vec<f64> = ts
        .iter()
        .filter(|t| t.anchor == "middle" && !t.vertical && t.body.parse::<f64>().is_ok())
        .map(|t| t.y)
        .collect();
    let y = if bottom {
        ys.iter().copied().fold(f64::MIN, f64::max)
    } else {
        ys.iter().copied().fold(f64::MAX, f64::min)
    };
    ts.iter()
        .filter(|t| t.anchor == "middle" && t.y == y)
        .filter_map(|t| t.body.parse().ok())
        .collect()
}

/// Every axis has its unit: each y axis's name (the vertical texts) and
/// the x axis's end in `[unit]`.
fn assert_units(svg: &str, x_label: &str) {
    let ts = texts(svg);
    let names: Vec<&Text> = ts.iter().filter(|t| t.vertical).collect();
    assert!(!names.is_empty());
    for n in names {
        assert!(
            n.body.contains('[') && n.body.trim_end().ends_with(']'),
            "{:?}",
            n.body
        );
    }
    assert!(ts.iter().any(|t| t.body == x_label), "{x_label}");
}

/// The curves' labels (`class="curve" data-label="…"`), in order.
fn curves(svg: &str) -> Vec<String> {
    svg.lines()
        .filter(|l| l.contains("class=\"curve\""))
        .map(|l| attr(l, "data-label").unwrap().to_string())
        .collect()
}

/// `jm plot` without a mode: position, velocity, acceleration and jerk,
/// each in its unit (`--units`, deg by default), one curve each, no
/// residual; TylerA's acceleration steps drawn as jerk impulses (TylerB's
/// acceleration is smooth: none).
#[test]
fn plot_without_a_mode_draws_the_motion() {
    let s = stem("motion");
    let svg = written(&[&["plot"][..], &STEP, &["--out", &s]].concat(), &s);
    assert_units(&svg, "time [s]");
    for name in [
        "position [deg]",
        "velocity [deg/s]",
        "acceleration [deg/s²]",
        "jerk [deg/s³]",
    ] {
        assert!(svg.contains(&format!(">{name}</text>")), "{name}");
    }
    assert!(!svg.contains("residual"));
    assert_eq!(curves(&svg).len(), 4);
    assert_eq!(y_ticks(&svg).len(), 4);
    assert!(svg.contains(">acceleration step: jerk impulse</text>"));
    // The velocity panel's range is the cruise's, v2 = 0.421467 (jm
    // calc's header at dt 0.02), padded 6%: ticks to 0.4, none past 0.45.
    let v = &y_ticks(&svg)[1];
    assert!(v.contains(&0.4) && !v.iter().any(|x| *x > 0.45), "{v:?}");
    let mut tyler_b = STEP;
    tyler_b[1] = "TylerB";
    let svg = written(
        &[&["plot"][..], &tyler_b, &["--units", "mm", "--out", &s]].concat(),
        &s,
    );
    for name in ["position [mm]", "velocity [mm/s]", "jerk [mm/s³]"] {
        assert!(svg.contains(&format!(">{name}</text>")), "{name}");
    }
    assert!(!svg.contains("jerk impulse") && !svg.contains("[deg"));
    // The usage line says the mode is optional.
    let help = String::from_utf8_lossy(&jm(&["plot", "--help"]).stdout).into_owned();
    let usage = help.lines().find(|l| l.starts_with("Usage:")).unwrap();
    assert!(
        usage.contains("[--period P | --frequency F]") && usage.contains("--out OUT"),
        "{usage}"
    );
}

/// With a mode the residual `x - y` is drawn in real units (its tick
/// labels of the size of the ringing `jm simulate` reports, not ten times
/// it), at a 1-2-5 magnification of the position panel's scale stated in
/// the panel; `--magnify` sets it, and one at which the residual does not
/// fit is drawn clipped with a warning.
#[test]
fn plot_with_a_mode_shows_the_residual_in_real_units() {
    let mode = ["--period", "1", "--qd", "0.05"];
    let sim = jm(&[&["simulate"][..], &STEP, &mode, &["--json"]].concat());
    let j: serde_json::Value = serde_json::from_slice(&sim.stdout).unwrap();
    let a = &j["axes"][0];
    let peak = a["peak_during"]
        .as_f64()
        .unwrap()
        .max(a["peak_after"].as_f64().unwrap());
    assert!(peak > 0.01 && peak < 0.02, "{peak}");
    let s = stem("mode");
    let svg = written(&[&["plot"][..], &STEP, &mode, &["--out", &s]].concat(), &s);
    assert_units(&svg, "time [s]");
    assert!(svg.contains(">residual x − y [deg]</text>"));
    let ticks = y_ticks(&svg);
    assert_eq!(ticks.len(), 5, "{ticks:?}");
    let top = ticks[4].iter().fold(0., |m: f64, x| m.max(x.abs()));
    assert!(
        top >= 0.5 * peak && top <= 3. * peak,
        "{top} vs {peak}: {:?}",
        ticks[4]
    );
    let note = texts(&svg)
        .into_iter()
        .find(|t| t.body.starts_with("drawn at "))
        .expect("the magnification stated");
    let m: f64 = note.body["drawn at ".len()..]
        .split('×')
        .next()
        .unwrap()
        .parse()
        .unwrap();
    let mantissa = m / 10f64.powf(m.log10().floor());
    assert!(
        [1., 2., 5.].iter().any(|x| (mantissa - x).abs() < 1e-9),
        "{m}"
    );
    assert_eq!(
        note.body,
        format!("drawn at {m}× the position panel's scale")
    );
    assert_eq!(
        curves(&svg),
        ["command y", "response x", "", "", "", ""],
        "position (2), velocity, acceleration, jerk, residual"
    );
    let o = jm(&[
        &["plot"][..],
        &STEP,
        &mode,
        &["--magnify", "7", "--out", &s],
    ]
    .concat());
    assert!(
        o.status.success() && stderr(&o).lines().count() == 1,
        "{}",
        stderr(&o)
    );
    let svg = std::fs::read_to_string(format!("{s}.svg")).unwrap();
    assert!(svg.contains(">drawn at 7× the position panel's scale</text>"));
    let o = jm(&[
        &["plot"][..],
        &STEP,
        &mode,
        &["--magnify", "1000", "--out", &s],
    ]
    .concat());
    assert!(o.status.success());
    assert!(
        stderr(&o)
            .contains("jm: the residual does not fit its panel at --magnify 1000: drawn clipped"),
        "{}",
        stderr(&o)
    );
    let o = jm(&[&["plot"][..], &STEP, &["--magnify", "10", "--out", &s]].concat());
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("--magnify is the residual's: give a mode"));
    for f in [format!("{s}.svg"), format!("{s}.png")] {
        std::fs::remove_file(f).unwrap();
    }
}

/// Each panel has its own legend, inside it (the plot area spans the
/// width but for the axis labels' margin): in the memo's Figure 7 the
/// position panel names the four profiles and what solid and dashed
/// mean, the residual panel the four profiles again.
#[test]
fn each_panel_has_its_own_legend_inside_it() {
    let dir = stem("figs");
    let o = jm(&["figures", &dir]);
    assert!(o.status.success(), "{}", stderr(&o));
    let svg = std::fs::read_to_string(format!("{dir}/fig07.svg")).unwrap();
    assert_units(&svg, "time [s]");
    let ts = texts(&svg);
    let frames: Vec<&str> = svg
        .lines()
        .filter(|l| {
            l.contains("stroke=\"rgb(0,0,0)\" stroke-width=\"1\"")
                && attr(l, "points").is_some_and(|p| p.split(' ').count() == 5)
        })
        .collect();
    assert_eq!(frames.len(), 2, "two panels' frames");
    for f in &frames {
        let pts = attr(f, "points").unwrap();
        let xs: Vec<f64> = pts
            .split(' ')
            .map(|p| p.split(',').next().unwrap().parse().unwrap())
            .collect();
        let (lo, hi) = (
            xs.iter().copied().fold(f64::MAX, f64::min),
            xs.iter().copied().fold(0., f64::max),
        );
        assert!(hi - lo > 0.85 * 900., "the panel spans {lo}..{hi}");
    }
    let panel_of = |y: f64| {
        ts.iter()
            .filter(|t| t.vertical)
            .position(|t| (t.y - y).abs() < 140.)
    };
    for name in ["TylerA", "TylerB", "SvH3", "SvH4"] {
        let entries: Vec<&Text> = ts.iter().filter(|t| t.body == name).collect();
        assert_eq!(entries.len(), 2, "{name}: one entry per panel");
        for e in &entries {
            assert!(e.x > 86. && e.x < 876., "{name} at x = {}", e.x);
        }
        assert_ne!(panel_of(entries[0].y), panel_of(entries[1].y), "{name}");
    }
    for key in ["command y", "response x"] {
        assert_eq!(ts.iter().filter(|t| t.body == key).count(), 1, "{key}");
    }
    assert!(ts.iter().any(|t| t.body.starts_with("drawn at ")));
    std::fs::remove_dir_all(&dir).unwrap();
}

/// `jm shapers --plot`: the mode's frequency in Hz below and the ratio to
/// the design's above, every shaper in its own colour and stroke family
/// (ZV, whose curve Posicast's is undamped, drawn wider beneath it), the
/// tolerance in the legend, and `--plot-scale log` in decades.
#[test]
fn shapers_plot_in_hz_and_ratio_with_a_style_each() {
    let s = stem("sens");
    let svg = written(&["shapers", "--frequency", "40", "--plot", &s], &s);
    assert_units(&svg, "mode frequency [Hz]");
    assert!(svg.contains(">actual / design frequency</text>"));
    assert!(svg.contains(">residual vibration [%]</text>"));
    let hz = x_ticks(&svg, true);
    let ratio = x_ticks(&svg, false);
    assert!(
        hz.contains(&20.) && hz.contains(&40.) && hz.contains(&60.),
        "{hz:?}"
    );
    assert!(
        ratio.contains(&0.6) && ratio.contains(&1.) && ratio.contains(&1.4),
        "{ratio:?}"
    );
    let lines: Vec<&str> = svg
        .lines()
        .filter(|l| l.contains("class=\"curve\""))
        .collect();
    assert_eq!(lines.len(), 11);
    let style = |l: &str| {
        (
            attr(l, "stroke").unwrap().to_string(),
            attr(l, "stroke-dasharray").unwrap_or("solid").to_string(),
        )
    };
    let styles: Vec<_> = lines.iter().map(|l| style(l)).collect();
    for (i, a) in styles.iter().enumerate() {
        for b in &styles[i + 1..] {
            assert_ne!(a, b, "two curves drawn alike");
        }
        assert!(
            styles.iter().filter(|s| s.0 == a.0).count() == 1,
            "colour {} twice",
            a.0
        );
    }
    let width = |name: &str| {
        let l = lines
            .iter()
            .find(|l| l.contains(&format!("data-label=\"{name}\"")))
            .unwrap();
        attr(l, "stroke-width").unwrap().parse::<f64>().unwrap()
    };
    assert!(width("zv") > width("posicast"), "ZV beneath Posicast");
    assert_eq!(width("zvd"), width("posicast"));
    assert!(svg.contains(">V_tol = 5%</text>"));
    let linear = &y_ticks(&svg)[0];
    assert!(linear.contains(&0.) && linear.contains(&50.), "{linear:?}");
    let svg = written(
        &[
            "shapers",
            "--frequency",
            "40",
            "--plot",
            &s,
            "--plot-scale",
            "log",
        ],
        &s,
    );
    assert_eq!(y_ticks(&svg)[0], vec![0.01, 0.1, 1., 10., 100.]);
    let o = jm(&["shapers", "--period", "1", "--plot-scale", "log"]);
    assert_eq!(o.status.code(), Some(2), "--plot-scale without --plot");
}

/// `jm shapers --identify … --plot`: its axes have units, and it says
/// what it wrote as the other plots do.
#[test]
fn identify_plot_says_what_it_wrote() {
    use common::synth::{free_decay, TrueMode};
    let modes = [
        TrueMode {
            period: 1. / 110.,
            zeta: 0.05,
        },
        TrueMode {
            period: 1. / 45.,
            zeta: 0.1,
        },
    ];
    let rec = free_decay(modes, 2000., 0.5, 0.02, 2);
    let csv: String = (0..rec.t.len())
        .map(|i| format!("{:?},{:?}\n", rec.t[i], rec.signal[i]))
        .collect();
    let path = format!("{}.csv", stem("decay"));
    std::fs::write(&path, csv).unwrap();
    let s = stem("modes");
    let o = jm(&["shapers", "--identify", &path, "--plot", &s]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(stderr(&o), format!("jm: wrote {s}.svg and {s}.png\n"));
    let svg = written(&["shapers", "--identify", &path, "--plot", &s], &s);
    assert_units(&svg, "frequency [1/time unit]");
    std::fs::remove_file(path).unwrap();
}

/// The panels' frames (a black 1 px rectangle each), top to bottom, as
/// (y0, y1).
fn frames(svg: &str) -> Vec<(f64, f64)> {
    let mut out: Vec<(f64, f64)> = svg
        .lines()
        .filter(|l| l.contains("stroke=\"rgb(0,0,0)\" stroke-width=\"1\""))
        .filter_map(|l| attr(l, "points"))
        .filter(|p| p.split(' ').count() == 5)
        .map(|p| {
            let ys: Vec<f64> = p
                .split(' ')
                .map(|q| q.split(',').nth(1).unwrap().parse().unwrap())
                .collect();
            (
                ys.iter().copied().fold(f64::MAX, f64::min),
                ys.iter().copied().fold(f64::MIN, f64::max),
            )
        })
        .collect();
    out.sort_by(|a, b| a.0.total_cmp(&b.0));
    out
}

/// The y ticks' labels as written, panel by panel (as [`y_ticks`]).
fn y_tick_labels(svg: &str) -> Vec<Vec<String>> {
    let mut out: Vec<Vec<String>> = Vec::new();
    let mut last = f64::INFINITY;
    for t in texts(svg) {
        if t.anchor != "end" || t.vertical || t.x > 80. {
            continue;
        }
        if t.y > last || out.is_empty() {
            out.push(vec![]);
        }
        last = t.y;
        out.last_mut().unwrap().push(t.body);
    }
    out
}

/// The residual panel's magnification is written above the panel, in the
/// gap between its frame and the jerk panel's, so it covers no curve
/// (before, a white box inside the panel's top left corner hid the
/// residual where autoscale put its peak there: this move's axis 1). Its
/// text, 12 px high, fits the gap whole; the same in `jm figures`.
#[test]
fn the_magnification_is_written_outside_the_panel() {
    let s = stem("two");
    let svg = written(
        &[
            "plot",
            "--profile",
            "SvH3",
            "--dt",
            "0.001",
            "--p0",
            "0,10",
            "--pf",
            "50,-20",
            "--v-max",
            "100,80",
            "--a-max",
            "1000,500",
            "--frequency",
            "42",
            "--zeta",
            "0.1",
            "--units",
            "mm",
            "--out",
            &s,
        ],
        &s,
    );
    let check = |svg: &str, panels: usize| {
        let f = frames(svg);
        assert_eq!(f.len(), panels, "{f:?}");
        let note = texts(svg)
            .into_iter()
            .find(|t| t.body.starts_with("drawn at "))
            .expect("the magnification stated");
        let (above, residual) = (f[panels - 2], f[panels - 1]);
        // The baseline above the frame by the descenders, the cap height
        // (9 px at 12 px) below the panel above.
        assert!(
            note.y <= residual.0 - 3. && note.y - 12. >= above.1,
            "the note at y = {} between {above:?} and {residual:?}",
            note.y
        );
        assert!(
            !svg.contains("fill-opacity=\"0.85\""),
            "no box over the data"
        );
    };
    check(&svg, 5);
    let dir = stem("figs-note");
    assert!(jm(&["figures", &dir]).status.success());
    for fig in ["fig07", "fig13"] {
        let svg = std::fs::read_to_string(format!("{dir}/{fig}.svg")).unwrap();
        check(&svg, 2);
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Every panel's ticks read in plain digits: the jerk of this move, up to
/// 16,000 mm/s³, is `10000` and `-10000` (before, `1e+04`).
#[test]
fn tick_labels_are_plain_digits_in_every_panel() {
    let s = stem("jerk-ticks");
    let svg = written(
        &[
            "plot",
            "--profile",
            "SvH3",
            "--dt",
            "0.001",
            "--p0",
            "0,10",
            "--pf",
            "50,-20",
            "--v-max",
            "100,80",
            "--a-max",
            "1000,500",
            "--units",
            "mm",
            "--out",
            &s,
        ],
        &s,
    );
    let labels = y_tick_labels(&svg);
    assert_eq!(labels.len(), 4);
    for l in labels.iter().flatten() {
        assert!(
            !l.contains('e') && l.parse::<f64>().is_ok(),
            "{l}: {labels:?}"
        );
    }
    assert!(
        labels[3].contains(&"10000".to_string()) && labels[3].contains(&"-10000".to_string()),
        "{:?}",
        labels[3]
    );
    assert_eq!(labels[2], ["-1000", "0", "1000"]);
}

/// TylerA's jerk is 0 between its impulses: its axis has the one tick 0
/// (before, ±1 deg/s³ that meant nothing), the impulses are arrows to the
/// panel's edges in the axis's colour, and the legend keys them with an
/// arrow of that colour (before, a black line).
#[test]
fn jerk_impulses_are_keyed_by_their_own_arrow() {
    let s = stem("impulses");
    let svg = written(&[&["plot"][..], &STEP, &["--out", &s]].concat(), &s);
    let labels = y_tick_labels(&svg);
    assert_eq!(labels[3], ["0"], "{labels:?}");
    let blue = "stroke=\"rgb(31,119,180)\"";
    let key = texts(&svg)
        .into_iter()
        .find(|t| t.body == "acceleration step: jerk impulse")
        .expect("the impulses' key");
    let points = |l: &str| -> Vec<(f64, f64)> {
        attr(l, "points")
            .unwrap()
            .split(' ')
            .map(|p| {
                let (x, y) = p.split_once(',').unwrap();
                (x.parse().unwrap(), y.parse().unwrap())
            })
            .collect()
    };
    // The swatch: what is drawn just left of the key's text, on its row.
    let swatch: Vec<&str> = svg
        .lines()
        .filter(|l| l.starts_with("<polyline") && !l.contains("class=\"curve\""))
        .filter(|l| {
            points(l)
                .iter()
                .all(|&(x, y)| x < key.x && x > key.x - 40. && y > key.y - 14. && y < key.y + 6.)
        })
        .collect();
    assert!(!swatch.is_empty());
    for l in &swatch {
        assert!(l.contains(blue), "{l}");
    }
    let vertical = swatch.iter().any(|l| {
        let p = points(l);
        p.len() == 2 && p[0].0 == p[1].0 && p[0].1 > p[1].1
    });
    assert!(vertical, "an upward arrow: {swatch:?}");
    // The impulses: TylerA's four steps, two up (start, end) and two down,
    // each an arrow of the axis's colour reaching a frame's edge.
    let jerk = frames(&svg)[3];
    let arrows: Vec<Vec<(f64, f64)>> = svg
        .lines()
        .filter(|l| {
            l.starts_with("<polyline") && l.contains(blue) && l.contains("stroke-width=\"1.6\"")
        })
        .map(points)
        .filter(|p| p.len() == 2 && p[0].0 == p[1].0 && p[0].1 > jerk.0 && p[0].1 < jerk.1)
        .collect();
    let up = arrows
        .iter()
        .filter(|p| (p[1].1 - (jerk.0 + 2.)).abs() < 0.01)
        .count();
    let down = arrows
        .iter()
        .filter(|p| (p[1].1 - (jerk.1 - 2.)).abs() < 0.01)
        .count();
    assert_eq!((up, down), (2, 2), "{arrows:?}");
}
