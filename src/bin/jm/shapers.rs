//! `jm shapers`: every input shaper for a mode (`jm::shaper`), with its
//! impulses, duration, the vibration it leaves at the mode, its band within
//! the tolerance and its sensitivity curve; the robust choice for a range
//! of periods; the curves as a plot in the style of `jm figures`.

use crate::plot::{self, Curve, Figure, PALETTE};
use jm::shaper::{Design, Mode, Shaper};
use serde::Serialize;
use std::io::Write;
use std::process::ExitCode;

/// The arguments of `jm shapers`.
#[derive(clap::Args)]
pub struct ShapersArgs {
    /// The mode's undamped period (as `jm simulate --period`); not with
    /// --identify.
    #[arg(long, allow_hyphen_values = true, required_unless_present = "identify")]
    period: Option<f64>,
    /// Its damping ratio, 0 <= zeta < 1 (damped shapers space their impulses
    /// by the damped period P/sqrt(1 - zeta²)).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    zeta: f64,
    /// The tolerated vibration: the EI family's design value and the bands'.
    #[arg(long, default_value_t = jm::shaper::DEFAULT_VTOL, allow_hyphen_values = true)]
    vtol: f64,
    /// The robust choice: the shortest shaper whose vibration stays within
    /// --vtol for every period from PMIN to PMAX (its design period is
    /// searched within the range; exit 1 if none does).
    #[arg(long, value_name = "PMIN,PMAX")]
    range: Option<String>,
    /// Print JSON.
    #[arg(long)]
    json: bool,
    /// Also draw the sensitivity curves: OUT.svg and OUT.png (with
    /// --identify: the spectrum, the modes and the recommended shaper's
    /// vibration against frequency).
    #[arg(long, value_name = "OUT")]
    plot: Option<String>,
    /// Identify the modes of a measurement and recommend a shaper: FILE is
    /// CSV, the time then one or more signal columns (a free decay from the
    /// end of the excitation, or a sweep's response), an optional header
    /// row; at most 256 MiB.
    #[arg(long, value_name = "FILE", conflicts_with_all = ["period", "zeta", "range"])]
    identify: Option<String>,
    /// With --identify: signal column K (1 = the first after the time) is
    /// the sweep's input (its command), fitted against as a frequency
    /// response and not searched for modes.
    #[arg(long, value_name = "K", requires = "identify")]
    input_column: Option<usize>,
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
    duration: f64,
    /// The largest vibration over the range.
    worst: f64,
    times: Vec<f64>,
    amplitudes: Vec<f64>,
}

#[derive(Serialize)]
struct Doc {
    period: f64,
    zeta: f64,
    vtol: f64,
    shapers: Vec<serde_json::Value>,
    #[serde(skip_serializing_if = "Option::is_none")]
    robust: Option<Option<Robust>>,
}

/// The periods a range is checked at: 1001 from `lo` to `hi`.
fn periods((lo, hi): (f64, f64)) -> Vec<f64> {
    (0..=1000)
        .map(|i| lo + (hi - lo) * i as f64 / 1000.)
        .collect()
}

/// The shortest design whose vibration stays within `vtol` (to 1e-12) at
/// every period of the range (checked at 1001), trying for each design 101
/// design periods spread evenly over the range (the damping as given).
fn robust(range: (f64, f64), zeta: f64, vtol: f64) -> Option<Robust> {
    let check = periods(range);
    let mut best: Option<Robust> = None;
    for d in Design::ALL.map(|d| d.with_vtol(vtol)) {
        for p in (0..=100).map(|i| range.0 + (range.1 - range.0) * i as f64 / 100.) {
            let Ok(s) = Shaper::design(d, Mode { period: p, zeta }) else {
                continue;
            };
            if best.as_ref().is_some_and(|b| b.duration <= s.duration()) {
                continue;
            }
            let worst = check
                .iter()
                .map(|&q| s.residual(Mode { period: q, zeta }))
                .fold(0., f64::max);
            // Within rounding: EI and 3-hump EI reach vtol at their mode.
            if worst <= vtol + 1e-12 {
                best = Some(Robust {
                    name: d.name(),
                    design_period: p,
                    duration: s.duration(),
                    worst,
                    times: s.times().to_vec(),
                    amplitudes: s.amplitudes().to_vec(),
                });
            }
        }
    }
    best
}

/// `PMIN,PMAX`: two positive periods in jm's numeric domain, the first the
/// smaller.
fn parse_range(s: &str) -> Result<(f64, f64), String> {
    let bad = || {
        format!(
            "--range {:?}: give PMIN,PMAX, two periods from 1e-100 to 1e100, PMIN < PMAX",
            jm::print::shorten(s)
        )
    };
    let (a, b) = s.split_once(',').ok_or_else(bad)?;
    let (a, b): (f64, f64) = (
        a.trim().parse().map_err(|_| bad())?,
        b.trim().parse().map_err(|_| bad())?,
    );
    let period = |p: f64| p > 0. && jm::trajectory::in_domain(p);
    if period(a) && period(b) && a < b {
        Ok((a, b))
    } else {
        Err(bad())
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
        return crate::identify::run(file, a.input_column, a.vtol, a.json, a.plot.as_deref(), out);
    }
    let period = a.period.ok_or("give --period or --identify")?;
    let mode = Mode {
        period,
        zeta: a.zeta,
    };
    let range = a.range.as_deref().map(parse_range).transpose()?;
    let designs = Design::ALL.map(|d| d.with_vtol(a.vtol));
    let mut shapers = Vec::new();
    for d in designs {
        match Shaper::design(d, mode) {
            Ok(s) => shapers.push((d, Ok(s))),
            Err(e @ jm::shaper::ShaperError::NoDesign) => shapers.push((d, Err(e))),
            Err(e) => return Err(format!("--period {} --zeta {}: {e}", n(period), n(a.zeta))),
        }
    }
    let chosen = range.map(|r| robust(r, a.zeta, a.vtol));
    if let Some(stem) = &a.plot {
        write_plot(stem, mode, a.vtol, &shapers)?;
    }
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
            zeta: a.zeta,
            vtol: a.vtol,
            shapers: entries,
            robust: chosen.clone(),
        };
        jm::json::write(out, &doc)?;
    } else {
        let g = |x: f64| jm::print::fmt_g(x, 6);
        writeln!(
            out,
            "shapers for P = {}, zeta = {} (V_tol = {}; times from 0, band: actual/design frequency within V_tol)",
            g(period),
            g(a.zeta),
            g(a.vtol)
        )
        .map_err(io)?;
        writeln!(
            out,
            "{:<16} {:>8} {:>10} {:>12} {:>17}  impulses (time: amplitude)",
            "shaper", "impulses", "duration", "residual", "band"
        )
        .map_err(io)?;
        for (d, s) in &shapers {
            match s {
                Ok(s) => {
                    let band = s
                        .band(mode, a.vtol)
                        .map_or("-".into(), |(lo, hi)| format!("{:.4}..{:.4}", lo, hi));
                    let imp: Vec<String> = s
                        .times()
                        .iter()
                        .zip(s.amplitudes())
                        .map(|(t, x)| format!("{}: {}", g(*t), g(*x)))
                        .collect();
                    writeln!(
                        out,
                        "{:<16} {:>8} {:>10} {:>12} {:>17}  {}",
                        d.name(),
                        s.times().len(),
                        g(s.duration()),
                        g(s.residual(mode)),
                        band,
                        imp.join(", ")
                    )
                    .map_err(io)?;
                }
                Err(e) => writeln!(out, "{:<16} {e}", d.name()).map_err(io)?,
            }
        }
        if let (Some((lo, hi)), Some(c)) = (range, &chosen) {
            match c {
                Some(r) => writeln!(
                    out,
                    "robust for P from {} to {}: {} designed for P = {} (duration {}, at most {} over the range)",
                    g(lo),
                    g(hi),
                    r.name,
                    g(r.design_period),
                    g(r.duration),
                    g(r.worst)
                ),
                None => writeln!(
                    out,
                    "robust for P from {} to {}: no shaper stays within V_tol = {} over the range",
                    g(lo),
                    g(hi),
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

/// The sensitivity curves, in percent, with the tolerance dashed.
fn write_plot(
    stem: &str,
    mode: Mode,
    vtol: f64,
    shapers: &[(Design, Result<Shaper, jm::shaper::ShaperError>)],
) -> Result<(), String> {
    let r: Vec<f64> = (0..=500).map(|i| 0.5 + i as f64 * 0.002).collect();
    let mut curves = Vec::new();
    for (i, (d, s)) in shapers.iter().enumerate() {
        let Ok(s) = s else { continue };
        let v = s.sensitivity(mode, &r);
        curves.push(Curve {
            label: d.name().into(),
            points: r.iter().zip(v).map(|(x, y)| (*x, 100. * y)).collect(),
            color: PALETTE[i % PALETTE.len()],
            dashed: i >= PALETTE.len(),
        });
    }
    curves.push(Curve {
        label: "V_tol".into(),
        points: vec![(0.5, 100. * vtol), (1.5, 100. * vtol)],
        color: (0, 0, 0),
        dashed: true,
    });
    let fig = Figure {
        title: format!(
            "Shaper sensitivity, designed for P = {} s, zeta = {}",
            jm::print::fmt_g(mode.period, 6),
            jm::print::fmt_g(mode.zeta, 4)
        ),
        x_label: "actual / design frequency".into(),
        panels: vec![("residual vibration [%]".into(), curves)],
        marks: vec![(1.0, (0, 0, 0))],
    };
    std::fs::write(format!("{stem}.svg"), plot::svg(&fig))
        .map_err(|e| format!("{stem}.svg: {e}"))?;
    let (png, _) = plot::png(&fig)?;
    std::fs::write(format!("{stem}.png"), png).map_err(|e| format!("{stem}.png: {e}"))
}
