//! `jm shapers`: every input shaper for a mode (`jm::shaper`), with its
//! impulses, duration, the vibration it leaves at the mode, its band within
//! the tolerance, its sensitivity curve, its smoothing and largest
//! acceleration; the robust choice for a range of periods and dampings;
//! the curves as a plot in the style of `jm figures`.

use crate::plot::{Curve, Figure, Panel, Scale, Style, TEN};
use jm::shaper::{Design, Mode, Shaper};
use serde::Serialize;
use std::io::Write;
use std::process::ExitCode;

/// The arguments of `jm shapers`.
#[derive(clap::Args)]
pub struct ShapersArgs {
    /// The mode's undamped period (as `jm simulate --period`); not with
    /// --identify.
    #[arg(
        long,
        allow_hyphen_values = true,
        required_unless_present_any = ["identify", "frequency"],
        conflicts_with = "frequency"
    )]
    period: Option<f64>,
    /// Or its undamped frequency, 1/period (a printer's shaper_freq).
    #[arg(long, allow_hyphen_values = true)]
    frequency: Option<f64>,
    /// Its damping ratio, 0 <= zeta < 1 (damped shapers space their impulses
    /// by the damped period P/sqrt(1 - zeta²)).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    zeta: f64,
    /// The tolerated vibration: the EI family's design value and the bands'.
    #[arg(long, default_value_t = jm::shaper::DEFAULT_VTOL, allow_hyphen_values = true)]
    vtol: f64,
    /// The robust choice: the shortest shaper whose vibration stays within
    /// --vtol for every period from PMIN to PMAX (and every damping of
    /// --zeta-range), designed for any period inside or outside the range
    /// (exit 1 if none does).
    #[arg(long, value_name = "PMIN,PMAX", conflicts_with = "frequency_range")]
    range: Option<String>,
    /// Or the range as frequencies: the same as --range 1/FMAX,1/FMIN.
    #[arg(long, value_name = "FMIN,FMAX")]
    frequency_range: Option<String>,
    /// A range of dampings: the robust choice and each shaper's
    /// "vibration" are judged at its ends and its middle (as a printer's
    /// calibration judges 0.075,0.15). Without it, --zeta alone.
    #[arg(long, value_name = "ZMIN,ZMAX")]
    zeta_range: Option<String>,
    /// The acceleration each shaper's smoothing is reported at (a
    /// printer's 5000 mm/s² by default; give your motion's own).
    #[arg(long, default_value_t = jm::shaper::PRINTER.accel, allow_hyphen_values = true)]
    accel: f64,
    /// The square-corner velocity of the smoothing and of max_accel (a
    /// printer's 5 mm/s by default).
    #[arg(long, default_value_t = jm::shaper::PRINTER.scv, allow_hyphen_values = true)]
    scv: f64,
    /// The smoothing max_accel aims at (a printer's 0.12 mm by default).
    #[arg(long, default_value_t = jm::shaper::PRINTER.smoothing, allow_hyphen_values = true)]
    smoothing: f64,
    /// Print JSON.
    #[arg(long)]
    json: bool,
    /// Also draw the sensitivity curves: OUT.svg and OUT.png (with
    /// --identify: the spectrum, the modes and the recommended shaper's
    /// vibration against frequency).
    #[arg(long, value_name = "OUT")]
    plot: Option<String>,
    /// The plot's vibration axis: linear (percent) or log (decades of
    /// percent, for the small vibration near the design frequency).
    #[arg(long, value_enum, default_value = "linear", requires = "plot")]
    plot_scale: PlotScale,
    /// ASCII text: `>=` for `≥` (a band that reaches the search's end).
    #[arg(long)]
    ascii: bool,
    /// Identify the modes of a measurement and recommend a shaper: FILE is
    /// CSV, the time then one or more signal columns (a free decay from the
    /// end of the excitation, or a sweep's response), an optional header
    /// row; at most 256 MiB.
    #[arg(long, value_name = "FILE", conflicts_with_all = ["period", "frequency", "zeta", "range", "frequency_range"])]
    identify: Option<String>,
    /// With --identify: signal column K (1 = the first after the time) is
    /// the sweep's input (its command), fitted against as a frequency
    /// response and not searched for modes.
    #[arg(long, value_name = "K", requires = "identify")]
    input_column: Option<usize>,
}

/// The vibration axis of `jm shapers --plot`.
#[derive(Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum PlotScale {
    Linear,
    Log,
}

/// The sensitivity curve's frequency ratios: 0.5 to 1.5 in steps of 0.01.
fn ratios() -> Vec<f64> {
    (0..=100).map(|i| 0.5 + i as f64 * 0.01).collect()
}

/// One shaper as `jm shapers --json` prints it.
#[derive(Serialize)]
struct Entry {
    name: &'static str,
    times: Vec<f64>,
    amplitudes: Vec<f64>,
    duration: f64,
    /// The vibration left at the design mode.
    residual: f64,
    /// The frequency ratios around 1 within which it stays <= vtol.
    band: Option<[f64; 2]>,
    /// Whether the band's high end is the search's end
    /// (`jm::shaper::MAX_RATIO`): it extends at least that far.
    band_capped: bool,
    /// The offset at --accel and --scv.
    smoothing: f64,
    /// The largest acceleration whose smoothing is --smoothing at --scv.
    max_accel: f64,
    /// The largest vibration at the mode over the damping range.
    vibration: f64,
    sensitivity: Sensitivity,
}

#[derive(Serialize)]
struct Sensitivity {
    ratio: Vec<f64>,
    residual: Vec<f64>,
}

/// The robust choice.
#[derive(Serialize, Clone)]
struct Robust {
    name: &'static str,
    design_period: f64,
    design_zeta: f64,
    duration: f64,
    /// The largest vibration over the ranges.
    worst: f64,
    times: Vec<f64>,
    amplitudes: Vec<f64>,
}

#[derive(Serialize)]
struct Doc {
    period: f64,
    frequency: f64,
    zeta: f64,
    vtol: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    zeta_range: Option<[f64; 2]>,
    accel: f64,
    scv: f64,
    target_smoothing: f64,
    shapers: Vec<serde_json::Value>,
    #[serde(skip_serializing_if = "Option::is_none")]
    robust: Option<Option<Robust>>,
}

/// `A,B`: two numbers, `A <= B` (`A < B` if `strict`), each passing `ok`;
/// `what` names the option and its form in the message.
fn parse_pair(
    s: &str,
    what: &str,
    ok: impl Fn(f64) -> bool,
    strict: bool,
) -> Result<(f64, f64), String> {
    let bad = || format!("{what} {:?}", jm::text::shorten(s));
    let (a, b) = s.split_once(',').ok_or_else(bad)?;
    let (a, b): (f64, f64) = (
        a.trim().parse().map_err(|_| bad())?,
        b.trim().parse().map_err(|_| bad())?,
    );
    if ok(a) && ok(b) && (a < b || (!strict && a == b)) {
        Ok((a, b))
    } else {
        Err(bad())
    }
}

/// `PMIN,PMAX`: two positive periods in jm's numeric domain, the first the
/// smaller.
fn parse_range(s: &str) -> Result<(f64, f64), String> {
    let period = |p: f64| p > 0. && jm::trajectory::in_domain(p);
    parse_pair(s, "--range", period, true)
        .map_err(|e| format!("{e}: give PMIN,PMAX, two periods from 1e-100 to 1e100, PMIN < PMAX"))
}

/// `FMIN,FMAX`: two positive frequencies, the first the smaller, as the
/// periods `(1/FMAX, 1/FMIN)`.
fn parse_frequency_range(s: &str) -> Result<(f64, f64), String> {
    let ok = |f: f64| f > 0. && jm::trajectory::in_domain(f);
    let (lo, hi) = parse_pair(s, "--frequency-range", ok, true).map_err(|e| {
        format!("{e}: give FMIN,FMAX, two frequencies from 1e-100 to 1e100, FMIN < FMAX")
    })?;
    Ok((1. / hi, 1. / lo))
}

/// `ZMIN,ZMAX`: two damping ratios, `0 <= ZMIN <= ZMAX < 1`.
fn parse_zeta_range(s: &str) -> Result<(f64, f64), String> {
    let zeta = |z: f64| (0. ..1.).contains(&z) && jm::trajectory::in_domain(z);
    parse_pair(s, "--zeta-range", zeta, false)
        .map_err(|e| format!("{e}: give ZMIN,ZMAX, two damping ratios, 0 <= ZMIN <= ZMAX < 1"))
}

/// A positive, finite number within jm's numeric domain, or the option's
/// message.
fn positive(name: &str, x: f64) -> Result<f64, String> {
    if x > 0. && jm::trajectory::in_domain(x) {
        Ok(x)
    } else {
        Err(format!(
            "{name} {}: must be positive, from 1e-100 to 1e100",
            crate::number(x)
        ))
    }
}

/// `jm shapers`.
pub fn run(a: &ShapersArgs, out: &mut impl Write) -> Result<ExitCode, String> {
    let n = crate::number;
    if !(a.vtol > 0. && a.vtol < 1. && jm::trajectory::in_domain(a.vtol)) {
        return Err(format!(
            "--vtol {}: must be from 1e-100 to below 1",
            n(a.vtol)
        ));
    }
    if let Some(file) = &a.identify {
        let corner = jm::shaper::Corner {
            accel: positive("--accel", a.accel)?,
            scv: if a.scv == 0. {
                0.
            } else {
                positive("--scv", a.scv)?
            },
            smoothing: positive("--smoothing", a.smoothing)?,
        };
        return crate::identify::run(
            file,
            a.input_column,
            a.vtol,
            corner,
            a.json,
            a.plot.as_deref(),
            out,
        );
    }
    let given = crate::mode::Given::of(a.period, a.frequency)
        .ok_or("give --period, --frequency or --identify")?;
    let period = given.period()?;
    let mode = Mode {
        period,
        zeta: a.zeta,
    };
    let range = match (&a.range, &a.frequency_range) {
        (Some(r), _) => Some(parse_range(r)?),
        (None, Some(f)) => Some(parse_frequency_range(f)?),
        (None, None) => None,
    };
    let zeta_range = a.zeta_range.as_deref().map(parse_zeta_range).transpose()?;
    let judged = zeta_range.unwrap_or((a.zeta, a.zeta));
    let (accel, target) = (
        positive("--accel", a.accel)?,
        positive("--smoothing", a.smoothing)?,
    );
    let scv = if a.scv == 0. {
        0.
    } else {
        positive("--scv", a.scv)?
    };
    let designs = Design::ALL.map(|d| d.with_vtol(a.vtol));
    let mut shapers = Vec::new();
    for d in designs {
        match Shaper::design(d, mode) {
            Ok(s) => shapers.push((d, Ok(s))),
            Err(e @ jm::shaper::ShaperError::NoDesign) => shapers.push((d, Err(e))),
            Err(e) => return Err(format!("{} --zeta {}: {e}", given.flag(), n(a.zeta))),
        }
    }
    let chosen = range
        .map(|r| jm::shaper::robust(r, judged, a.vtol))
        .transpose()
        .map_err(|e| e.to_string())?
        .map(|c| {
            c.map(|r| Robust {
                name: r.design.name(),
                design_period: r.design_mode.period,
                design_zeta: r.design_mode.zeta,
                duration: r.shaper.duration(),
                worst: r.worst,
                times: r.shaper.times().to_vec(),
                amplitudes: r.shaper.amplitudes().to_vec(),
            })
        });
    if let Some(stem) = &a.plot {
        let fig = figure(mode, a.vtol, &shapers, a.plot_scale);
        crate::write_figure(stem, &fig)?;
    }
    let cap = |hi: f64| hi >= jm::shaper::MAX_RATIO;
    let io = |e: std::io::Error| e.to_string();
    if a.json {
        let entries = shapers
            .iter()
            .map(|(d, s)| match s {
                Ok(s) => serde_json::to_value(Entry {
                    name: d.name(),
                    times: s.times().to_vec(),
                    amplitudes: s.amplitudes().to_vec(),
                    duration: s.duration(),
                    residual: s.residual(mode),
                    band: s.band(mode, a.vtol).map(|(lo, hi)| [lo, hi]),
                    band_capped: s.band(mode, a.vtol).is_some_and(|(_, hi)| cap(hi)),
                    smoothing: s.smoothing(accel, scv),
                    max_accel: s.max_accel(target, scv),
                    vibration: s.vibration_over(period, judged),
                    sensitivity: Sensitivity {
                        ratio: ratios(),
                        residual: s.sensitivity(mode, &ratios()),
                    },
                }),
                Err(e) => Ok(serde_json::json!({"name": d.name(), "error": e.to_string()})),
            })
            .collect::<Result<Vec<_>, _>>()
            .map_err(|e| e.to_string())?;
        let doc = Doc {
            period,
            frequency: 1. / period,
            zeta: a.zeta,
            vtol: a.vtol,
            zeta_range: zeta_range.map(|(lo, hi)| [lo, hi]),
            accel,
            scv,
            target_smoothing: target,
            shapers: entries,
            robust: chosen.clone(),
        };
        jm::json::write(out, &doc)?;
    } else {
        let g = |x: f64| jm::text::fmt_g(x, 6);
        writeln!(
            out,
            "shapers for P = {} (f = {}), zeta = {} (V_tol = {}; times from 0, band: actual/design frequency within V_tol)",
            g(period),
            g(1. / period),
            g(a.zeta),
            g(a.vtol)
        )
        .map_err(io)?;
        writeln!(
            out,
            "smoothing at accel {}, scv {}; max_accel for smoothing {}; vibration: the most left at the mode over zeta {}..{}",
            g(accel),
            g(scv),
            g(target),
            g(judged.0),
            g(judged.1)
        )
        .map_err(io)?;
        writeln!(
            out,
            "{:<16} {:>8} {:>10} {:>12} {:>17} {:>12} {:>12} {:>12}  impulses (time: amplitude)",
            "shaper",
            "impulses",
            "duration",
            "residual",
            "band",
            "smoothing",
            "max_accel",
            "vibration"
        )
        .map_err(io)?;
        let ge = if a.ascii { ">=" } else { "≥" };
        let mut capped = false;
        for (d, s) in &shapers {
            match s {
                Ok(s) => {
                    let band = s.band(mode, a.vtol).map_or("-".into(), |(lo, hi)| {
                        if cap(hi) {
                            capped = true;
                            format!("{lo:.4}..{ge} {}", g(jm::shaper::MAX_RATIO))
                        } else {
                            format!("{lo:.4}..{hi:.4}")
                        }
                    });
                    let imp: Vec<String> = s
                        .times()
                        .iter()
                        .zip(s.amplitudes())
                        .map(|(t, x)| format!("{}: {}", g(*t), g(*x)))
                        .collect();
                    writeln!(
                        out,
                        "{:<16} {:>8} {:>10} {:>12} {:>17} {:>12} {:>12} {:>12}  {}",
                        d.name(),
                        s.times().len(),
                        g(s.duration()),
                        g(s.residual(mode)),
                        band,
                        g(s.smoothing(accel, scv)),
                        g(s.max_accel(target, scv)),
                        g(s.vibration_over(period, judged)),
                        imp.join(", ")
                    )
                    .map_err(io)?;
                }
                Err(e) => writeln!(out, "{:<16} {e}", d.name()).map_err(io)?,
            }
        }
        if capped {
            writeln!(
                out,
                "{ge} {}: the band reaches the end of the search ({} times the design frequency) and may extend beyond it",
                g(jm::shaper::MAX_RATIO),
                g(jm::shaper::MAX_RATIO)
            )
            .map_err(io)?;
        }
        if let (Some((lo, hi)), Some(c)) = (range, &chosen) {
            match c {
                Some(r) => writeln!(
                    out,
                    "robust for P from {} to {}, zeta {}..{}: {} designed for P = {}, zeta = {} (duration {}, at most {} over the ranges)",
                    g(lo),
                    g(hi),
                    g(judged.0),
                    g(judged.1),
                    r.name,
                    g(r.design_period),
                    g(r.design_zeta),
                    g(r.duration),
                    g(r.worst)
                ),
                None => writeln!(
                    out,
                    "robust for P from {} to {}, zeta {}..{}: no shaper stays within V_tol = {} over the ranges",
                    g(lo),
                    g(hi),
                    g(judged.0),
                    g(judged.1),
                    g(a.vtol)
                ),
            }
            .map_err(io)?;
        }
    }
    Ok(match chosen {
        Some(None) => ExitCode::from(1),
        _ => ExitCode::SUCCESS,
    })
}

/// The shapers' strokes: a family each (ZV's solid, EI's dashed,
/// Posicast's dash-dotted), so that a design whose curve is another's
/// (Posicast's is ZV's undamped) still shows on top of it.
fn style(d: Design) -> Style {
    match d.name() {
        "ei" | "2hump_ei" | "3hump_ei" => Style::Dashed,
        n if n.starts_with("posicast") => Style::DashDot,
        _ => Style::Solid,
    }
}

/// The sensitivity curves in percent against the mode's frequency in Hz
/// (the ratio to the design's above), the tolerance and the design
/// frequency marked; the vibration linear or in decades.
fn figure(
    mode: Mode,
    vtol: f64,
    shapers: &[(Design, Result<Shaper, jm::shaper::ShaperError>)],
    scale: PlotScale,
) -> Figure {
    let f0 = 1. / mode.period;
    let r: Vec<f64> = (0..=500).map(|i| 0.5 + i as f64 * 0.002).collect();
    let mut curves = Vec::new();
    for (i, (d, s)) in shapers.iter().enumerate() {
        let Ok(s) = s else { continue };
        let v = s.sensitivity(mode, &r);
        curves.push(
            Curve::new(
                d.name(),
                r.iter().zip(v).map(|(x, y)| (x * f0, 100. * y)).collect(),
                TEN[i % TEN.len()],
            )
            .styled(style(*d)),
        );
    }
    let tol = 100. * vtol;
    let g = |x: f64| jm::text::fmt_g(x, 4);
    curves.push(
        Curve::new(
            format!("V_tol = {}%", g(tol)),
            vec![(0.5 * f0, tol), (1.5 * f0, tol)],
            (0, 0, 0),
        )
        .styled(Style::Dotted),
    );
    // A curve that another coincides with (ZV and Posicast undamped) is
    // drawn wider, so that both show.
    for i in 0..curves.len() {
        let same = |a: &Curve, b: &Curve| {
            a.points.len() == b.points.len()
                && a.points
                    .iter()
                    .zip(&b.points)
                    .all(|(p, q)| (p.1 - q.1).abs() <= 1e-6)
        };
        if curves[i + 1..].iter().any(|c| same(&curves[i], c)) {
            curves[i].width = 4.;
        }
    }
    let mut panel = Panel::new("residual vibration [%]", curves);
    if scale == PlotScale::Log {
        let top = panel
            .curves
            .iter()
            .flat_map(|c| c.points.iter().map(|p| p.1))
            .filter(|v| v.is_finite())
            .fold(tol, f64::max);
        panel.scale = Scale::Log;
        panel.range = Some(((tol / 100.).min(0.01), 1.5 * top));
    }
    Figure {
        title: format!(
            "Residual vibration of shapers designed for f = {} Hz (P = {} s), zeta = {}",
            jm::text::fmt_g(f0, 6),
            jm::text::fmt_g(mode.period, 6),
            jm::text::fmt_g(mode.zeta, 4)
        ),
        x_label: "mode frequency [Hz]".into(),
        top_axis: Some(("actual / design frequency".into(), mode.period)),
        x_range: Some((0.5 * f0, 1.5 * f0)),
        panels: vec![panel],
        marks: vec![(f0, (0, 0, 0))],
    }
}
