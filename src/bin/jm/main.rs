//! `jm`: the command line of the jm crate (feature "cli").
//!
//! `jm demo` prints the memo's demonstration; `jm calc` computes a
//! trajectory; `jm simulate` reports the ringing it leaves in a resonant
//! mode; `jm scan …` pretests, samples and safes HIRDLS scan tables. Exit status: 0 success, 1 a limit is
//! violated (`scan check`) or the speed limit cannot be met (`scan safe`),
//! 2 bad input (one line on stderr, never a backtrace).

// `!(a < b)` is deliberate: it is true for NaN, so NaN fails the check.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

mod config;
mod figures;
mod job;
mod plot;
mod scan;

use clap::{Parser, Subcommand, ValueEnum};
use std::io::Write;
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "jm",
    version,
    about = "Jerk-minimizing trajectories and HIRDLS scan tables"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Print the memo's demonstration program output.
    #[command(after_help = "Example:\n  jm demo")]
    Demo,
    /// Compute a trajectory and print its table, CSV or JSON.
    #[command(
        after_help = "Examples:\n  jm calc --profile TylerA --dt 0.1 --p0 0 --pf 1 --v-max 0.67 --a-max 0.2\n  jm calc --job job.toml --format json\n  jm calc --profile TylerA --dt 0.02 --p0 0 --pf 1 --v-max 0.67 --a-max 0.2 --posicast-period 1 --format csv"
    )]
    Calc {
        #[command(flatten)]
        job: job::JobArgs,
        /// Output: the jmPrintTrajectory table, CSV of the PVA rows, or JSON.
        #[arg(long, value_enum, default_value = "table")]
        format: Format,
        /// jmPrintTrajectory's k_rows (table format): 0 all, -k every k-th, k first and last k.
        #[arg(long, default_value_t = 0, allow_hyphen_values = true)]
        rows: i32,
    },
    /// Compute a trajectory, drive a resonant mode with it, and report the ringing.
    #[command(
        after_help = "Example:\n  jm simulate --profile TylerA --dt 0.02 --p0 0 --pf 1 --v-max 0.67 --a-max 0.2 --period 1 --qd 0.05"
    )]
    Simulate {
        #[command(flatten)]
        job: job::JobArgs,
        /// Period of the mode.
        #[arg(
            long,
            allow_hyphen_values = true,
            conflicts_with = "frequency",
            required_unless_present = "frequency"
        )]
        period: Option<f64>,
        /// Frequency of the mode (1/period).
        #[arg(long, allow_hyphen_values = true)]
        frequency: Option<f64>,
        /// Damping ratio (default 0).
        #[arg(long, allow_hyphen_values = true, conflicts_with = "qd")]
        zeta: Option<f64>,
        /// Logarithmic decrement Q_d (the memo's damping parameter).
        #[arg(long, allow_hyphen_values = true)]
        qd: Option<f64>,
        /// How many periods after the end the residual peak covers.
        #[arg(long, allow_hyphen_values = true, default_value_t = 5.0)]
        periods_after: f64,
        /// Print JSON.
        #[arg(long)]
        json: bool,
    },
    /// Plot a trajectory driving a resonant mode: SVG and PNG in the memo's style.
    #[command(
        after_help = "Example:\n  jm plot --profile TylerA --dt 0.02 --p0 0 --pf 1 --v-max 0.67 --a-max 0.2 --period 1 --qd 0.05 --out step\n  (writes step.svg and step.png)"
    )]
    Plot {
        #[command(flatten)]
        job: job::JobArgs,
        /// Period of the mode.
        #[arg(long, allow_hyphen_values = true)]
        period: f64,
        /// Damping ratio (default 0).
        #[arg(long, allow_hyphen_values = true, conflicts_with = "qd")]
        zeta: Option<f64>,
        /// Logarithmic decrement Q_d.
        #[arg(long, allow_hyphen_values = true)]
        qd: Option<f64>,
        /// Residual magnification.
        #[arg(long, allow_hyphen_values = true, default_value_t = 10.0)]
        magnify: f64,
        /// Output path without extension.
        #[arg(long)]
        out: String,
    },
    /// Regenerate the memo's Figures 7, 9 and 12-14 as plots, with a table of T and residuals.
    #[command(
        after_help = "Example:\n  jm figures figures/\n  (writes fig07.svg/png ... fig14.svg/png and figures.txt, and prints the table)"
    )]
    Figures {
        /// Output directory.
        outdir: String,
    },
    /// HIRDLS scan tables: pretest, sample, safe.
    #[command(
        subcommand,
        after_help = "Example:\n  jm scan check examples/limb_scan.csv --config examples/limits.toml"
    )]
    Scan(scan::Scan),
}

#[derive(Clone, Copy, ValueEnum)]
enum Format {
    Table,
    Csv,
    Json,
}

fn jm_error(e: jm::Error) -> String {
    format!("{}: {}", e.c_name(), e)
}

fn calc_csv(t: &jm::Trajectory) -> String {
    let mut s = String::from("t");
    for i in 0..t.axes().len() {
        s += &format!(",p{i},v{i},a{i}");
    }
    s.push('\n');
    for row in t.rows() {
        s += &format!("{}", row.t());
        for i in 0..t.axes().len() {
            if let Some(e) = row.pva(i) {
                s += &format!(",{},{},{}", e.p, e.v, e.a);
            }
        }
        s.push('\n');
    }
    s
}

fn calc_json(t: &jm::Trajectory) -> String {
    let h = t.header();
    let nums = |v: &[f64]| {
        v.iter()
            .map(|x| format!("{x}"))
            .collect::<Vec<_>>()
            .join(",")
    };
    let axes: Vec<String> = t
        .axes()
        .iter()
        .map(|a| {
            let x = a.header;
            format!(
                "{{\"slowest\":{},\"v0\":{},\"pf\":{},\"vf\":{},\"af\":{},\"x\":{},\"y\":{},\"a1\":{},\"v2\":{},\"a3\":{},\"p\":[{}],\"v\":[{}],\"a\":[{}]}}",
                x.slowest, x.v0, x.pf, x.vf, x.af, x.x, x.y, x.a1, x.v2, x.a3,
                nums(a.positions()), nums(a.velocities()), nums(a.accelerations())
            )
        })
        .collect();
    format!(
        "{{\"duration\":{},\"n_t\":{},\"dt\":{},\"t_first\":{},\"t1\":{},\"t2\":{},\"t3\":{},\"axes\":[{}]}}",
        t.duration(), h.n_t, h.dt, h.t_first, h.t1, h.t2, h.t3, axes.join(",")
    )
}

fn run(cli: Cli) -> Result<ExitCode, String> {
    let mut out = std::io::stdout().lock();
    let io = |e: std::io::Error| e.to_string();
    match cli.command {
        Command::Demo => {
            jm::demo::write(&mut out).map_err(io)?;
            Ok(ExitCode::SUCCESS)
        }
        Command::Calc { job, format, rows } => {
            let j = job.job()?;
            let t = j.generator.generate(j.timing).map_err(jm_error)?;
            match format {
                Format::Table => t.print(&mut out, "jm calc", rows).map_err(io)?,
                Format::Csv => write!(out, "{}", calc_csv(&t)).map_err(io)?,
                Format::Json => writeln!(out, "{}", calc_json(&t)).map_err(io)?,
            }
            Ok(ExitCode::SUCCESS)
        }
        Command::Simulate {
            job,
            period,
            frequency,
            zeta,
            qd,
            periods_after,
            json,
        } => {
            let j = job.job()?;
            let t = j.generator.generate(j.timing).map_err(jm_error)?;
            let period = match (period, frequency) {
                (Some(p), _) => p,
                (None, Some(f)) if f > 0. => 1. / f,
                (None, Some(f)) => return Err(format!("--frequency {f}: must be positive")),
                (None, None) => return Err("give --period or --frequency".into()),
            };
            let zeta = match (zeta, qd) {
                (Some(z), _) => z,
                (None, Some(q)) => q / (2. * std::f64::consts::PI),
                (None, None) => 0.,
            };
            let plant = jm::sim::Plant::from_period(period, zeta).map_err(|e| e.to_string())?;
            let res: Vec<jm::sim::Residuals> = (0..t.axes().len())
                .map(|i| jm::sim::Residuals::of(&t, i, plant, periods_after))
                .collect::<Result<_, _>>()
                .map_err(|e| format!("--periods-after {periods_after}: {e}"))?;
            if json {
                let axes: Vec<String> = res
                    .iter()
                    .map(|r| {
                        format!(
                            "{{\"peak_during\":{},\"peak_after\":{},\"ringing\":{}}}",
                            r.peak_during, r.peak_after, r.ringing
                        )
                    })
                    .collect();
                writeln!(
                    out,
                    "{{\"duration\":{},\"period\":{},\"zeta\":{},\"periods_after\":{},\"axes\":[{}]}}",
                    t.duration(), period, zeta, periods_after, axes.join(",")
                )
                .map_err(io)?;
            } else {
                let g = |x: f64| jm::print::fmt_g(x, 6);
                writeln!(
                    out,
                    "T = {} (period {}, zeta {})",
                    g(t.duration()),
                    g(period),
                    g(zeta)
                )
                .map_err(io)?;
                writeln!(
                    out,
                    "{:<5} {:>14} {:>14} {:>14}",
                    "axis", "peak during", "peak after", "ringing"
                )
                .map_err(io)?;
                for (i, r) in res.iter().enumerate() {
                    writeln!(
                        out,
                        "{i:<5} {:>14} {:>14} {:>14}",
                        g(r.peak_during),
                        g(r.peak_after),
                        g(r.ringing)
                    )
                    .map_err(io)?;
                }
                writeln!(out, "peak after: largest |x - y| over {} periods after the end; ringing: the free-oscillation amplitude at the end", g(periods_after)).map_err(io)?;
            }
            Ok(ExitCode::SUCCESS)
        }
        Command::Plot {
            job,
            period,
            zeta,
            qd,
            magnify,
            out: path,
        } => {
            let j = job.job()?;
            let t = j.generator.generate(j.timing).map_err(jm_error)?;
            let zeta = zeta
                .or(qd.map(|q| q / (2. * std::f64::consts::PI)))
                .unwrap_or(0.);
            let plant = jm::sim::Plant::from_period(period, zeta).map_err(|e| e.to_string())?;
            if !(magnify.is_finite() && magnify > 0.) {
                return Err(format!("--magnify {magnify}: must be positive"));
            }
            let t_end = t.duration() + 3. * plant.period();
            let mut fig = plot::Figure {
                title: format!(
                    "T = {} s, P = {} s, zeta = {}",
                    jm::print::fmt_g(t.duration(), 6),
                    jm::print::fmt_g(period, 6),
                    jm::print::fmt_g(zeta, 4)
                ),
                x_label: "time".into(),
                top_label: "position: command y (solid), response x (dashed)".into(),
                top: vec![],
                bottom_label: format!("residual x - y, magnified x{magnify}"),
                bottom: vec![],
                marks: vec![(t.duration(), (0, 0, 0))],
            };
            for i in 0..t.axes().len() {
                let color = plot::PALETTE[i % plot::PALETTE.len()];
                let (y, x, e) =
                    plot::curves(&format!("axis {i}"), &t, i, plant, magnify, color, t_end)?;
                fig.top.extend([y, x]);
                fig.bottom.push(e);
            }
            std::fs::write(format!("{path}.svg"), plot::svg(&fig))
                .map_err(|e| format!("{path}.svg: {e}"))?;
            let (png, font) = plot::png(&fig)?;
            std::fs::write(format!("{path}.png"), png).map_err(|e| format!("{path}.png: {e}"))?;
            if !font {
                eprintln!("jm: no DejaVu Sans font found: {path}.png has no text (install fonts-dejavu-core)");
            }
            writeln!(out, "wrote {path}.svg and {path}.png").map_err(io)?;
            Ok(ExitCode::SUCCESS)
        }
        Command::Figures { outdir } => {
            write!(out, "{}", figures::write_all(&outdir)?).map_err(io)?;
            Ok(ExitCode::SUCCESS)
        }
        Command::Scan(s) => scan::run(s, &mut out),
    }
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            let _ = e.print();
            return ExitCode::from(if e.use_stderr() { 2 } else { 0 });
        }
    };
    match run(cli) {
        Ok(code) => code,
        Err(msg) => {
            eprintln!("jm: {msg}");
            ExitCode::from(2)
        }
    }
}
