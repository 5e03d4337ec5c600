//! `jm shapers --identify FILE`: the resonant modes of a measurement
//! (`jm::identify`) and the recommended shaper, as text, JSON or a plot of
//! the spectrum with the shaper's sensitivity.

use crate::plot::{Curve, Figure, Panel, PALETTE};
use jm::identify::{identify, recommend, Candidate, Identification, IdentifyError, Options};
use jm::shaper::{Corner, Shaper};
use serde::Serialize;
use std::io::Write;
use std::process::ExitCode;

/// The largest file `--identify` reads: 256 MiB (about 2^21 rows of a few
/// columns, the library's limit).
pub const MAX_BYTES: u64 = 256 << 20;

/// A record read from a CSV file: times, signal columns, and the file's
/// line of each row (for messages).
struct Table {
    t: Vec<f64>,
    cols: Vec<Vec<f64>>,
    lines: Vec<usize>,
}

/// Parses `text`: rows of comma-separated numbers, the first column the
/// time; blank lines and lines starting with `#` are skipped, and the first
/// row may be a header (a row whose first cell is not a number).
fn parse(name: &str, text: &str) -> Result<Table, String> {
    let text = text.strip_prefix('\u{FEFF}').unwrap_or(text);
    let mut table = Table {
        t: Vec::new(),
        cols: Vec::new(),
        lines: Vec::new(),
    };
    let mut width = None;
    let mut first = true;
    for (i, line) in text.lines().enumerate() {
        let line_no = i + 1;
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let cells: Vec<&str> = line.split(',').map(str::trim).collect();
        if std::mem::take(&mut first) && cells[0].parse::<f64>().is_err() {
            width = Some(cells.len());
            continue;
        }
        let w = *width.get_or_insert(cells.len());
        if cells.len() != w {
            return Err(format!(
                "{name} line {line_no}: {} columns, the first row has {w}",
                cells.len()
            ));
        }
        if w < 2 {
            return Err(format!(
                "{name} line {line_no}: give the time and at least one signal column"
            ));
        }
        if table.cols.is_empty() {
            table.cols = vec![Vec::new(); w - 1];
        }
        for (c, cell) in cells.iter().enumerate() {
            let v: f64 = cell
                .parse()
                .ok()
                .filter(|v: &f64| v.is_finite())
                .ok_or_else(|| {
                    format!(
                        "{name} line {line_no}, column {}: {:?} is not a finite number",
                        c + 1,
                        jm::text::shorten(cell)
                    )
                })?;
            if c == 0 {
                table.t.push(v);
            } else {
                table.cols[c - 1].push(v);
            }
        }
        table.lines.push(line_no);
    }
    if table.t.is_empty() {
        return Err(format!("{name}: no rows of numbers"));
    }
    Ok(table)
}

/// The library's error, with the file's line where it names a sample.
fn explain(name: &str, table: &Table, e: &IdentifyError) -> String {
    let line = |i: &usize| table.lines.get(*i).copied();
    let at = match e {
        IdentifyError::NotIncreasing { index }
        | IdentifyError::NotUniform { index }
        | IdentifyError::TimeNotFinite { index }
        | IdentifyError::SignalNotFinite { index, .. } => line(index),
        _ => None,
    };
    match at {
        Some(l) => format!("{name} line {l}: {e}"),
        None => format!("{name}: {e}"),
    }
}

#[derive(Serialize)]
struct ModeDoc {
    frequency: f64,
    period: f64,
    zeta: f64,
    frequency_sigma: f64,
    period_sigma: f64,
    zeta_sigma: f64,
    method: &'static str,
}

/// A candidate with its figures at the corner given (`--accel`, `--scv`,
/// `--smoothing`, as `jm shapers` reports them for a mode).
#[derive(Serialize)]
struct Figured<'a> {
    #[serde(flatten)]
    candidate: &'a Candidate,
    smoothing: f64,
    /// `null` (infinite) for a shaper that does not smooth.
    max_accel: Option<f64>,
}

impl<'a> Figured<'a> {
    fn of(c: &'a Candidate, corner: Corner) -> Result<Figured<'a>, String> {
        let s = Shaper::from_impulses(&c.times, &c.amplitudes).map_err(|e| e.to_string())?;
        let a = s.max_accel(corner.smoothing, corner.scv);
        Ok(Figured {
            candidate: c,
            smoothing: s.smoothing(corner.accel, corner.scv),
            max_accel: a.is_finite().then_some(a),
        })
    }
}

#[derive(Serialize)]
struct Doc<'a> {
    modes: Vec<ModeDoc>,
    recommended: Figured<'a>,
    shapers: Vec<Figured<'a>>,
    accel: f64,
    scv: f64,
    target_smoothing: f64,
}

/// `jm shapers --identify FILE [--input-column K] [--vtol V] [--json]
/// [--plot OUT]`.
pub fn run(
    file: &str,
    input: Option<usize>,
    vtol: f64,
    corner: Corner,
    json: bool,
    plot_stem: Option<&str>,
    out: &mut impl Write,
) -> Result<ExitCode, String> {
    let text = jm::hirdls::read_text(file, MAX_BYTES).map_err(|e| e.to_string())?;
    let table = parse(file, &text)?;
    let n_cols = table.cols.len();
    let input = match input {
        Some(k) if n_cols < 2 => {
            return Err(format!(
                "--input-column {k}: {file} has one signal column; a sweep needs a response column besides its input"
            ))
        }
        Some(k) if k >= 1 && k <= n_cols => Some(k - 1),
        Some(k) => {
            return Err(format!(
                "--input-column {k}: {file} has signal columns 1 to {n_cols}"
            ))
        }
        None => None,
    };
    let cols: Vec<&[f64]> = table.cols.iter().map(Vec::as_slice).collect();
    let options = Options::default().with_input(input);
    let found = identify(&table.t, &cols, &options).map_err(|e| explain(file, &table, &e))?;
    let rec = recommend(&found.modes, vtol).map_err(|e| format!("{file}: {e}"))?;
    if let Some(stem) = plot_stem {
        crate::write_figure(stem, &figure(&found, &rec.recommended)?)?;
    }
    let io = |e: std::io::Error| e.to_string();
    if json {
        let doc = Doc {
            modes: found
                .modes
                .iter()
                .map(|m| ModeDoc {
                    frequency: m.frequency,
                    period: m.period,
                    zeta: m.zeta,
                    frequency_sigma: m.frequency_sigma,
                    period_sigma: m.period_sigma,
                    zeta_sigma: m.zeta_sigma,
                    method: m.method.name(),
                })
                .collect(),
            recommended: Figured::of(&rec.recommended, corner)?,
            shapers: rec
                .shapers
                .iter()
                .map(|c| Figured::of(c, corner))
                .collect::<Result<_, _>>()?,
            accel: corner.accel,
            scv: corner.scv,
            target_smoothing: corner.smoothing,
        };
        jm::json::write(out, &doc)?;
        return Ok(ExitCode::SUCCESS);
    }
    let g = |x: f64| jm::text::fmt_g(x, 6);
    writeln!(
        out,
        "modes of {file} ({} samples, {n_cols} signal column{}):",
        table.t.len(),
        if n_cols == 1 { "" } else { "s" }
    )
    .map_err(io)?;
    writeln!(
        out,
        "{:>12} {:>10} {:>12} {:>10} {:>10} {:>10}  method",
        "frequency", "+-", "period", "+-", "zeta", "+-"
    )
    .map_err(io)?;
    for m in &found.modes {
        writeln!(
            out,
            "{:>12} {:>10} {:>12} {:>10} {:>10} {:>10}  {}",
            g(m.frequency),
            g(m.frequency_sigma),
            g(m.period),
            g(m.period_sigma),
            g(m.zeta),
            g(m.zeta_sigma),
            m.method.name()
        )
        .map_err(io)?;
    }
    let r = &rec.recommended;
    let list = |v: &[f64]| v.iter().map(|x| g(*x)).collect::<Vec<_>>().join("+");
    writeln!(
        out,
        "recommended: {} designed for P = {}, zeta = {} (duration {}, vibration {} at the modes, at most {} over their uncertainty)",
        r.name,
        list(&r.design_period),
        list(&r.zeta),
        g(r.duration),
        g(r.vibration),
        g(r.worst)
    )
    .map_err(io)?;
    let imp: Vec<String> = r
        .times
        .iter()
        .zip(&r.amplitudes)
        .map(|(t, a)| format!("{}: {}", g(*t), g(*a)))
        .collect();
    writeln!(out, "impulses (time: amplitude): {}", imp.join(", ")).map_err(io)?;
    let fig = Figured::of(r, corner)?;
    writeln!(
        out,
        "smoothing {} at accel {}, scv {}; max_accel {} for smoothing {}",
        g(fig.smoothing),
        g(corner.accel),
        g(corner.scv),
        fig.max_accel.map_or_else(|| "inf".to_string(), g),
        g(corner.smoothing)
    )
    .map_err(io)?;
    writeln!(
        out,
        "{:<36} {:>10} {:>12} {:>12} {:>8}",
        "candidate", "duration", "vibration", "worst", "gain"
    )
    .map_err(io)?;
    for c in &rec.shapers {
        writeln!(
            out,
            "{:<36} {:>10} {:>12} {:>12} {:>8}",
            format!("{} @ P = {}", c.name, list(&c.design_period)),
            g(c.duration),
            g(c.vibration),
            g(c.worst),
            g(c.gain)
        )
        .map_err(io)?;
    }
    Ok(ExitCode::SUCCESS)
}

/// The spectrum in dB with the modes marked, and the recommended shaper's
/// vibration against frequency (each frequency at the damping of the
/// nearest mode), up to three times the highest mode's frequency.
fn figure(found: &Identification, r: &Candidate) -> Result<Figure, String> {
    let f_top = found.modes.iter().fold(0., |a: f64, m| a.max(m.frequency));
    let f_max = (3. * f_top).min(*found.spectrum.frequency.last().unwrap_or(&f_top));
    let spectrum: Vec<(f64, f64)> = found
        .spectrum
        .frequency
        .iter()
        .zip(&found.spectrum.power)
        .filter(|(f, p)| **f <= f_max && **p > 0.)
        .map(|(f, p)| (*f, 10. * p.log10()))
        .collect();
    let modes: Vec<(jm::shaper::Design, jm::shaper::Mode)> = r
        .name
        .split('+')
        .zip(r.design_period.iter().zip(&r.zeta))
        .filter_map(|(name, (&period, &zeta))| {
            Some((name.parse().ok()?, jm::shaper::Mode { period, zeta }))
        })
        .collect();
    let s = jm::shaper::Shaper::for_designs(&modes).map_err(|e| e.to_string())?;
    let vib: Vec<(f64, f64)> = (1..=1000)
        .map(|i| {
            let f = f_max * i as f64 / 1000.;
            let near = found
                .modes
                .iter()
                .min_by(|a, b| (a.frequency - f).abs().total_cmp(&(b.frequency - f).abs()))
                .map_or(0., |m| m.zeta);
            let v = s.residual(jm::shaper::Mode {
                period: 1. / f,
                zeta: near,
            });
            (f, 100. * v)
        })
        .collect();
    Ok(Figure {
        title: format!(
            "Identified modes ({}) and the {} shaper",
            found
                .modes
                .iter()
                .map(|m| jm::text::fmt_g(m.frequency, 4))
                .collect::<Vec<_>>()
                .join(", "),
            r.name
        ),
        x_label: "frequency [1/time unit]".into(),
        top_axis: None,
        x_range: None,
        panels: vec![
            Panel::new("power [dB]", vec![Curve::new("", spectrum, PALETTE[0])]),
            Panel::new(
                "residual vibration [%]",
                vec![Curve::new("", vib, PALETTE[1])],
            ),
        ],
        marks: found
            .modes
            .iter()
            .map(|m| (m.frequency, (200, 0, 0)))
            .collect(),
    })
}
