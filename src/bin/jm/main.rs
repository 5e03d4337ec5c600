//! `jm`: the command line of the jm crate (feature "cli").
//!
//! `jm demo` prints the memo's demonstration; `jm calc` computes a
//! trajectory; `jm online` replays a file of targets through the online
//! planner; `jm simulate` reports the ringing it leaves in a resonant
//! mode; `jm plot` draws a trajectory (and a mode's response);
//! `jm shapers` designs input shapers; `jm scan …` pretests, samples,
//! safes and e-stops HIRDLS scan tables; `jm completions SHELL` and `jm
//! man [SUBCOMMAND]` print a completion script and the manual pages. What
//! a command says besides its output (`jm: wrote step.svg and step.png`,
//! warnings, errors) is one line on stderr, `jm: …`, but for the usage
//! errors clap catches as it parses the options, which are clap's own
//! message (`error: …`, a tip or the usage where it has one, and `For
//! more information, try '--help'.`). Exit status: 0 success; 1 a request
//! that cannot be met (no feasible trajectory, the search failing, a table
//! too big for memory), a limit violated (`scan check`), a plan outside the
//! limits (`scan safe`), an e-stop (`scan estop`), or standard output that
//! cannot be written (`cannot write to stdout: …` on stderr); 2 a usage or
//! input error (never a backtrace). Output into a pipe whose reader has
//! gone (`jm calc … | head`) ends quietly with status 0. Every file
//! argument takes `-` for stdin.

// `!(a < b)` is deliberate: it is true for NaN, so NaN fails the check.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

mod config;
mod figures;
mod identify;
mod job;
mod mode;
mod motion;
mod online;
mod plot;
mod scan;
mod shapers;
mod values;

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
    Calc(CalcArgs),
    /// Replay a file of targets through the online planner, cycle by cycle, and print the commanded states.
    #[command(
        after_help = "Examples:\n  jm online examples/retarget.csv --profile TylerB --dt 0.5 --v-max 0.67 --a-max 0.2 --p0 0\n  jm online targets.csv --profile SvH4 --dt 0.001 --v-max 1,1 --a-max 0.5,0.5 --shaper zvd,none --shaper-period 0.4,0 --json"
    )]
    Online(online::OnlineArgs),
    /// Compute a trajectory, drive a resonant mode with it, and report the ringing.
    #[command(
        after_help = "Example:\n  jm simulate --profile TylerA --dt 0.02 --p0 0 --pf 1 --v-max 0.67 --a-max 0.2 --period 1 --qd 0.05"
    )]
    Simulate(SimulateArgs),
    /// Plot a trajectory: position, velocity, acceleration and jerk; with a mode (--period or --frequency) also its response and the residual. SVG and PNG.
    #[command(
        override_usage = "jm plot [MOVE: --profile P --dt DT --p0 .. --pf .. --v-max .. --a-max .. | --job FILE] [--period P | --frequency F] [--zeta Z | --qd Q] [--units U] [--magnify M] --out OUT",
        after_help = "Examples:\n  jm plot --profile TylerB --dt 0.02 --p0 0 --pf 1 --v-max 0.67 --a-max 0.2 --out step\n  (writes step.svg and step.png: position, velocity, acceleration, jerk)\n  jm plot --profile TylerA --dt 0.02 --p0 0 --pf 1 --v-max 0.67 --a-max 0.2 --period 1 --qd 0.05 --out ringing\n  (and the response to a 1 s mode, and the residual in real units)"
    )]
    Plot(PlotArgs),
    /// Regenerate the memo's Figures 7, 9 and 12-14 as plots, with a table of T and residuals.
    #[command(
        after_help = "Example:\n  jm figures figures/\n  (writes fig07.svg/png ... fig14.svg/png and figures.txt, and prints the table)"
    )]
    Figures {
        /// Output directory.
        outdir: String,
    },
    /// Input shapers for a mode: impulses, duration, residual, band, sensitivity; the robust choice; the modes of a measurement and the shaper for them.
    #[command(
        after_help = "Examples:\n  jm shapers --period 1 --zeta 0.05\n  jm shapers --period 1 --json\n  jm shapers --period 1 --range 0.9,1.1 --vtol 0.05\n  jm shapers --period 1 --plot sensitivity\n  (writes sensitivity.svg and sensitivity.png)\n  jm shapers --identify decay.csv --json\n  jm shapers --identify sweep.csv --input-column 2 --plot modes"
    )]
    Shapers(shapers::ShapersArgs),
    /// HIRDLS scan tables: pretest (check), sample, safe, e-stop (estop).
    #[command(
        subcommand,
        after_help = "Example:\n  jm scan check examples/limb_scan.csv --config examples/limits.toml"
    )]
    Scan(scan::Scan),
    /// Print a shell completion script (bash, zsh, fish, elvish, powershell).
    #[command(after_help = "Example:\n  jm completions bash > /etc/bash_completion.d/jm")]
    Completions {
        /// The shell.
        shell: clap_complete::Shell,
    },
    /// Print a manual page (roff): jm(1), or a subcommand's (jm-calc(1) is `jm man calc`); --out DIR writes them all.
    #[command(
        after_help = "Examples:\n  jm man > jm.1 && man ./jm.1\n  jm man calc | man -l -\n  jm man scan check\n  jm man --out man/   (writes man/jm.1, man/jm-calc.1, ...)"
    )]
    Man(ManArgs),
}

/// The arguments of `jm man`.
#[derive(clap::Args)]
struct ManArgs {
    /// The subcommand whose page to print: `calc`, `scan check` (or
    /// `scan-check`, `jm-scan-check`; the completions offer each page's
    /// one-word form); none: jm(1).
    #[arg(value_parser = values::PAGES, hide_possible_values = true)]
    page: Vec<String>,
    /// Write every page (jm.1, jm-calc.1, ..., jm-scan-check.1, ...) into DIR instead.
    #[arg(long, value_name = "DIR", conflicts_with = "page", value_hint = clap::ValueHint::DirPath)]
    out: Option<String>,
}

/// The arguments of `jm calc`.
#[derive(clap::Args)]
struct CalcArgs {
    #[command(flatten)]
    job: job::JobArgs,
    /// Output: the jmPrintTrajectory table, CSV of the PVA rows, or JSON.
    #[arg(long, value_enum, default_value = "table")]
    format: Format,
    /// jmPrintTrajectory's k_rows (table format): 0 or 1 every row (as the memo's), -k every k-th, k > 1 the first and last k.
    #[arg(long, default_value_t = 0, allow_hyphen_values = true)]
    rows: i32,
}

/// The arguments of `jm simulate`.
#[derive(clap::Args)]
struct SimulateArgs {
    #[command(flatten)]
    job: job::JobArgs,
    #[command(flatten)]
    mode: ModeArgs,
    /// How many periods after the end the residual peak covers.
    #[arg(long, allow_hyphen_values = true, default_value_t = 5.0)]
    periods_after: f64,
    /// Print JSON.
    #[arg(long)]
    json: bool,
}

/// The arguments of `jm plot`.
#[derive(clap::Args)]
struct PlotArgs {
    #[command(flatten)]
    job: job::JobArgs,
    #[command(flatten)]
    mode: PlotModeArgs,
    /// The residual panel's scale as a multiple of the position panel's
    /// (its values are shown in real units; default: the largest of 1, 2,
    /// 5, 10, 20, ... at which the residual fits).
    #[arg(long, allow_hyphen_values = true)]
    magnify: Option<f64>,
    /// The unit of the positions, for the axes' labels: `position [U]`,
    /// `velocity [U/s]`, `acceleration [U/s²]`, `jerk [U/s³]`.
    #[arg(long, default_value = "deg", value_name = "U", value_hint = clap::ValueHint::Other)]
    units: String,
    /// Output path without extension.
    #[arg(long)]
    out: String,
}

/// `jm plot`'s mode, optional: without one it draws the motion alone.
#[derive(clap::Args)]
struct PlotModeArgs {
    /// Period of a mode to drive (its response and residual are drawn too).
    #[arg(long, allow_hyphen_values = true, conflicts_with = "frequency")]
    period: Option<f64>,
    /// Or its frequency (1/period).
    #[arg(long, allow_hyphen_values = true)]
    frequency: Option<f64>,
    /// Damping ratio (default 0).
    #[arg(long, allow_hyphen_values = true, conflicts_with = "qd")]
    zeta: Option<f64>,
    /// Logarithmic decrement Q_d (the memo's damping parameter).
    #[arg(long, allow_hyphen_values = true)]
    qd: Option<f64>,
}

/// The resonant mode that `jm simulate` and `jm plot` drive: its period
/// (or frequency) and its damping (zeta, or the memo's Q_d).
#[derive(clap::Args)]
struct ModeArgs {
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
}

impl ModeArgs {
    /// The plant, its period and how the mode was given ([`plant`]).
    fn plant(&self) -> Result<Driven, String> {
        let given =
            mode::Given::of(self.period, self.frequency).ok_or("give --period or --frequency")?;
        plant(given, self.zeta, self.qd)
    }
}

impl PlotModeArgs {
    /// The plant, its period and how the mode was given, if a mode is
    /// given ([`plant`]).
    fn plant(&self) -> Result<Option<Driven>, String> {
        let Some(given) = mode::Given::of(self.period, self.frequency) else {
            if self.zeta.is_some() || self.qd.is_some() {
                return Err("--zeta and --qd are a mode's: give --period or --frequency".into());
            }
            return Ok(None);
        };
        plant(given, self.zeta, self.qd).map(Some)
    }
}

/// The mode `jm simulate` and `jm plot` drive: the plant, its period, and
/// how it was given (the output shows a frequency given as one).
#[derive(Clone, Copy)]
pub struct Driven {
    pub plant: jm::sim::Plant,
    pub period: f64,
    pub given: mode::Given,
}

/// The plant of the mode as given: `--period` (or `1/--frequency`),
/// checked as every mode's is ([`mode::checked`]), with `--zeta`, or
/// `--qd` converted as the memo does ([`jm::sim::Plant::from_memo`]); a
/// damping the plant refuses is named with the option the mode was given
/// by (`--frequency 42 --zeta 2: …`).
fn plant(given: mode::Given, zeta: Option<f64>, qd: Option<f64>) -> Result<Driven, String> {
    let period = given.period()?;
    let plant = match (zeta, qd) {
        // The memo's Q_d -> zeta, at the period as given.
        (None, Some(q)) => jm::sim::Plant::from_memo(1. / period, q)
            .and_then(|m| jm::sim::Plant::new(jm::Mode::new(period, m.zeta()))),
        (z, _) => jm::sim::Plant::from_period(period, z.unwrap_or(0.)),
    };
    let plant = plant.map_err(|e| {
        let damping = match (zeta, qd) {
            (Some(z), _) => format!(" --zeta {}", number(z)),
            (None, Some(q)) => format!(" --qd {}", number(q)),
            (None, None) => String::new(),
        };
        format!("{}{damping}: {e}", given.flag())
    })?;
    Ok(Driven {
        plant,
        period,
        given,
    })
}

#[derive(Clone, Copy, ValueEnum)]
enum Format {
    Table,
    Csv,
    Json,
}

/// Runs a job: the trajectory, or `None` for a request jm cannot meet (no
/// feasible trajectory, the search's failures, a table too big for memory)
/// with the message on stderr (exit status [`REFUSED`]). Bad input is `Err` (exit 2),
/// as for every other command.
fn trajectory(job: &job::JobArgs) -> Result<Option<jm::Trajectory>, String> {
    Ok(job_trajectory(job)?.map(|(t, _)| t))
}

/// [`trajectory`], with the job's generator (for what else it can make).
fn job_trajectory(job: &job::JobArgs) -> Result<Option<(jm::Trajectory, jm::Generator)>, String> {
    let j = job.job()?;
    match j.generator.generate(j.timing) {
        Ok(t) => Ok(Some((t, j.generator))),
        // Usable input that jm cannot meet: infeasible, too big, internal.
        Err(e) if !e.is_invalid_input() => {
            warn(&jm_error(&j.generator, e));
            Ok(None)
        }
        Err(e) => Err(jm_error(&j.generator, e)),
    }
}

/// The exit status of a request the library refused (its message is on
/// stderr already).
const REFUSED: u8 = 1;

/// A generator's error as one line: the legacy code the C library gives
/// for the same request, then what is wrong with which input.
fn jm_error(g: &jm::Generator, e: jm::Error) -> String {
    format!("{}: {e}", e.code(g.entry()).c_name())
}

/// The end state at T of every axis (the table's extrapolation there).
fn end_row(t: &jm::Trajectory) -> Vec<jm::Pva> {
    let end = t.t_first() + t.duration();
    (0..t.axes().len())
        .filter_map(|i| t.eval_axis(i, end).ok())
        .collect()
}

/// The PVA rows as CSV, streamed: `t,p_0,v_0,a_0,p_1,…`, one row per step
/// and the end state at T last.
fn calc_csv(out: &mut impl Write, t: &jm::Trajectory) -> std::io::Result<()> {
    let mut w = std::io::BufWriter::new(out);
    write!(w, "t")?;
    for i in 0..t.axes().len() {
        write!(w, ",p_{i},v_{i},a_{i}")?;
    }
    writeln!(w)?;
    for row in t.rows() {
        write!(w, "{}", row.t())?;
        for i in 0..t.axes().len() {
            if let Some(e) = row.pva(i) {
                write!(w, ",{},{},{}", e.p, e.v, e.a)?;
            }
        }
        writeln!(w)?;
    }
    write!(w, "{}", t.t_first() + t.duration())?;
    for e in end_row(t) {
        write!(w, ",{},{},{}", e.p, e.v, e.a)?;
    }
    writeln!(w)?;
    w.flush()
}

/// What `jm calc --format json` prints: the header, `"t"` (the row times
/// and T), and per axis its header values and `"p"`, `"v"`, `"a"` with the
/// end state at T last, as the CSV. The columns are serialized as they are
/// written (no copy).
#[derive(serde::Serialize)]
struct CalcDoc<'a> {
    duration: serde_json::Value,
    n_t: usize,
    dt: serde_json::Value,
    t_first: serde_json::Value,
    t1: serde_json::Value,
    t2: serde_json::Value,
    t3: serde_json::Value,
    /// How the axes shared their time, the mode used: "time", "phase", "none".
    sync: jm::Sync,
    t: Times,
    axes: Vec<AxisDoc<'a>>,
}

/// One axis of [`CalcDoc`]: its header values (the library's serde form,
/// `peak_jerk` null where it is infinite, TylerA's and TylerAC's), then its
/// own `duration`, then its columns.
#[derive(serde::Serialize)]
struct AxisDoc<'a> {
    #[serde(flatten)]
    header: serde_json::Value,
    p: jm::json::ColumnThen<'a>,
    v: jm::json::ColumnThen<'a>,
    a: jm::json::ColumnThen<'a>,
}

/// The row times `t_first + j*dt` (`j < n`), then `end`, as a JSON array
/// written as it goes.
struct Times {
    t_first: f64,
    dt: f64,
    n: usize,
    end: f64,
}

impl serde::Serialize for Times {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeSeq;
        let mut seq = s.serialize_seq(Some(self.n + 1))?;
        for j in 0..self.n {
            seq.serialize_element(&(self.t_first + j as f64 * self.dt))?;
        }
        seq.serialize_element(&self.end)?;
        seq.end()
    }
}

/// The trajectory as JSON ([`CalcDoc`]); a non-finite value anywhere is an
/// error before anything is written.
fn calc_json(out: &mut impl Write, t: &jm::Trajectory) -> Result<(), String> {
    use jm::json::{num, ColumnThen};
    let h = t.header();
    for a in t.axes() {
        for c in [a.positions(), a.velocities(), a.accelerations()] {
            if let Some(x) = c.iter().find(|x| !x.is_finite()) {
                return Err(format!("a table value is {x}: JSON has no such number"));
            }
        }
    }
    let end = end_row(t);
    let axes = t
        .axes()
        .iter()
        .zip(&end)
        .map(|(a, e)| {
            // AxisHeader's serde derive; a non-finite number would be null.
            // The one null it may hold is TylerA's and TylerAC's unbounded
            // peak jerk.
            let mut header = serde_json::to_value(a.header).map_err(|e| e.to_string())?;
            let unbounded = |k: &str| k == "peak_jerk" && a.header.peak_jerk == f64::INFINITY;
            if header
                .as_object()
                .is_none_or(|m| m.iter().any(|(k, v)| v.is_null() && !unbounded(k)))
            {
                return Err(format!(
                    "an axis header has a number JSON cannot hold: {header}"
                ));
            }
            // The axis's own duration, which the serde form leaves out.
            if let Some(m) = header.as_object_mut() {
                m.insert("duration".into(), num("duration", a.header.duration)?);
            }
            Ok(AxisDoc {
                header,
                p: ColumnThen(a.positions(), e.p),
                v: ColumnThen(a.velocities(), e.v),
                a: ColumnThen(a.accelerations(), e.a),
            })
        })
        .collect::<Result<Vec<_>, String>>()?;
    let doc = CalcDoc {
        duration: num("duration", t.duration())?,
        n_t: h.n_t,
        dt: num("dt", h.dt)?,
        t_first: num("t_first", h.t_first)?,
        t1: num("t1", h.t1)?,
        t2: num("t2", h.t2)?,
        t3: num("t3", h.t3)?,
        sync: h.sync,
        t: Times {
            t_first: t.t_first(),
            dt: t.dt(),
            n: t.n_t(),
            end: t.t_first() + t.duration(),
        },
        axes,
    };
    jm::json::write(out, &doc)
}

fn run(cli: Cli, out: &mut Stdout) -> Result<ExitCode, String> {
    match cli.command {
        Command::Demo => demo(out),
        Command::Calc(a) => calc(&a, out),
        Command::Online(a) => online::run(&a, out),
        Command::Simulate(a) => simulate(&a, out),
        Command::Plot(a) => plot(&a),
        Command::Figures { outdir } => {
            write!(out, "{}", figures::write_all(&outdir)?).map_err(io)?;
            Ok(ExitCode::SUCCESS)
        }
        Command::Scan(s) => scan::run(s, out),
        Command::Shapers(a) => shapers::run(&a, out),
        Command::Completions { shell } => {
            let mut cmd = <Cli as clap::CommandFactory>::command();
            // Into memory first: clap_complete panics on a write error.
            let mut script = Vec::new();
            clap_complete::generate(shell, &mut cmd, "jm", &mut script);
            out.write_all(&script).map_err(io)?;
            Ok(ExitCode::SUCCESS)
        }
        Command::Man(a) => man(&a, out),
    }
}

/// The command tree as the manual pages show it (no `help` subcommands),
/// built, so that each subcommand knows its page's name (`jm-calc`).
fn man_tree() -> clap::Command {
    let mut cmd = <Cli as clap::CommandFactory>::command().disable_help_subcommand(true);
    cmd.build();
    cmd
}

/// A command's page, headed with jm's name and version (a subcommand has
/// no version of its own).
fn man_page(cmd: clap::Command) -> clap_mangen::Man {
    clap_mangen::Man::new(cmd).source(concat!("jm ", env!("CARGO_PKG_VERSION")))
}

/// Every page's command, depth first, jm's first.
fn man_pages(cmd: &clap::Command) -> Vec<clap::Command> {
    let mut out = vec![cmd.clone()];
    for sub in cmd.get_subcommands().filter(|s| !s.is_hide_set()) {
        out.extend(man_pages(sub));
    }
    out
}

/// `jm man [PAGE...]`: jm(1), or the page of the subcommand the words
/// name (`calc`, `scan check`, `scan-check`, `jm-scan-check`); `jm man
/// --out DIR`: every page, as `DIR/jm.1`, `DIR/jm-calc.1`, ...
fn man(a: &ManArgs, out: &mut impl Write) -> Result<ExitCode, String> {
    let tree = man_tree();
    if let Some(dir) = &a.out {
        if dir.is_empty() {
            return Err("--out is empty: give a directory, e.g. jm man --out man".into());
        }
        std::fs::create_dir_all(dir).map_err(|e| format!("{dir}: {e}"))?;
        let pages = man_pages(&tree);
        for p in &pages {
            man_page(p.clone())
                .generate_to(dir)
                .map_err(|e| format!("{dir}: {e}"))?;
        }
        let names: Vec<String> = pages
            .iter()
            .map(|p| format!("{}.1", p.get_display_name().unwrap_or(p.get_name())))
            .collect();
        note(&format!(
            "wrote {} manual pages in {dir}: {}",
            names.len(),
            names.join(", ")
        ));
        return Ok(ExitCode::SUCCESS);
    }
    let words: Vec<String> = a
        .page
        .iter()
        .flat_map(|w| {
            w.trim_start_matches("jm-")
                .split('-')
                .map(str::to_string)
                .collect::<Vec<_>>()
        })
        .filter(|w| !(w.is_empty() || w == "jm"))
        .collect();
    let mut cmd = tree.clone();
    for w in &words {
        let Some(sub) = cmd.find_subcommand(w).cloned() else {
            let all: Vec<String> = man_pages(&tree)[1..]
                .iter()
                .filter_map(|p| p.get_display_name())
                .map(|n| n.trim_start_matches("jm-").replace('-', " "))
                .collect();
            return Err(format!(
                "no manual page `{}` (give one of: {})",
                a.page.join(" "),
                all.join(", ")
            ));
        };
        cmd = sub;
    }
    let mut page = Vec::new();
    man_page(cmd).render(&mut page).map_err(io)?;
    out.write_all(&page).map_err(io)?;
    Ok(ExitCode::SUCCESS)
}

/// An I/O error as the one-line message `main` prints.
fn io(e: std::io::Error) -> String {
    e.to_string()
}

/// A number as an error message quotes it: as the user would write it
/// where that is short (`1000000000`, `0.25`, `1`), else Rust's shortest
/// form that reads back as the same double, in exponent form (`1e300`,
/// `1e-300`, `NaN`), so never the hundreds of digits that `{}` writes for
/// 1e300; at most 24 characters.
pub fn number(x: f64) -> String {
    let plain = format!("{x}");
    if plain.len() <= 20 {
        plain
    } else {
        format!("{x:?}")
    }
}

/// One line on stderr, `jm: msg`. A stderr that cannot be written has
/// nowhere to report it; the exit status still tells.
fn warn(msg: &str) {
    let _ = writeln!(std::io::stderr(), "jm: {msg}");
}

/// What a command did besides its output (`jm: wrote step.svg and
/// step.png`): one line on stderr, as a warning is, so that standard
/// output carries the output alone.
pub fn note(msg: &str) {
    warn(msg);
}

/// Writes figure `f` as `STEM.svg` and `STEM.png` and says so on stderr
/// (with a warning if the PNG has no text: no font found).
pub fn write_figure(stem: &str, f: &plot::Figure) -> Result<(), String> {
    let font = plot::write(stem, f)?;
    note(&format!("wrote {stem}.svg and {stem}.png"));
    if !font {
        warn(&format!(
            "no DejaVu Sans font found: {stem}.png has no text (install fonts-dejavu-core)"
        ));
    }
    Ok(())
}

/// Standard output, remembering the first error a write to it gave (the
/// commands turn I/O errors into messages; `main` tells a closed pipe and
/// a failed write apart by this).
struct Stdout {
    inner: std::io::StdoutLock<'static>,
    error: Option<std::io::Error>,
}

impl Stdout {
    fn new() -> Stdout {
        Stdout {
            inner: std::io::stdout().lock(),
            error: None,
        }
    }

    /// Keeps the first error of `r`.
    fn note<T>(&mut self, r: std::io::Result<T>) -> std::io::Result<T> {
        if let Err(e) = &r {
            if self.error.is_none() {
                self.error = Some(std::io::Error::new(e.kind(), e.to_string()));
            }
        }
        r
    }
}

impl Write for Stdout {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        let r = self.inner.write(buf);
        self.note(r)
    }
    fn flush(&mut self) -> std::io::Result<()> {
        let r = self.inner.flush();
        self.note(r)
    }
}

/// The exit status for a failed write to stdout: 0, quietly, for a pipe
/// whose reader has gone (as `head` leaves it), else the message on stderr
/// and status 1.
fn write_failed(e: &std::io::Error) -> ExitCode {
    if e.kind() == std::io::ErrorKind::BrokenPipe {
        return ExitCode::SUCCESS;
    }
    warn(&format!("cannot write to stdout: {e}"));
    ExitCode::from(1)
}

/// `jm demo`: the memo's demonstration output.
fn demo(out: &mut impl Write) -> Result<ExitCode, String> {
    jm::demo::write(out).map_err(io)?;
    Ok(ExitCode::SUCCESS)
}

/// `jm calc`: the trajectory as jmPrintTrajectory's table, CSV or JSON.
fn calc(a: &CalcArgs, out: &mut impl Write) -> Result<ExitCode, String> {
    let (format, rows) = (a.format, a.rows);
    let Some(t) = trajectory(&a.job)? else {
        return Ok(REFUSED.into());
    };
    match format {
        Format::Table => calc_table(out, &t, jm::print::Rows::from_k_rows(rows)).map_err(io)?,
        Format::Csv => calc_csv(out, &t).map_err(io)?,
        Format::Json => calc_json(out, &t)?,
    }
    Ok(ExitCode::SUCCESS)
}

/// A sync mode's name, as the JSON and `--sync` give it.
fn sync_name(s: jm::Sync) -> String {
    serde_json::to_value(s)
        .ok()
        .and_then(|v| v.as_str().map(str::to_string))
        .unwrap_or_default()
}

/// `jm calc`'s table: jmPrintTrajectory's text, streamed, with the values
/// the C struct has no field for below the header lines they belong with:
/// `sync=…` after the region times where the mode used is not time, and
/// after each axis's values `  peak_jerk=…` (`inf` for TylerA and TylerAC),
/// with sync none also the axis's own `duration=…`.
fn calc_table(
    out: &mut impl Write,
    t: &jm::Trajectory,
    rows: jm::print::Rows,
) -> std::io::Result<()> {
    let g = |x: f64| jm::text::fmt_g(x, 6);
    let h = t.header();
    // (the line after which, the line): the print's lines are its title,
    // nAxes, the region times, then three per axis.
    let mut notes = Vec::new();
    if h.sync != jm::Sync::Time {
        notes.push((2, format!("sync={}", sync_name(h.sync))));
    }
    for (j, a) in t.axes().iter().enumerate() {
        let mut line = format!("  peak_jerk={}", g(a.header.peak_jerk));
        if h.sync == jm::Sync::None {
            line += &format!(" duration={}", g(a.header.duration));
        }
        notes.push((2 + 3 * (j + 1), line));
    }
    let mut w = Annotated {
        inner: std::io::BufWriter::new(out),
        line: 0,
        notes: notes.into_iter().peekable(),
    };
    t.print(&mut w, "jm calc", rows)?;
    w.inner.flush()
}

/// A writer that adds lines after given lines of what passes through it
/// (`notes`: the index of the line after which, and the line, in order).
struct Annotated<W: Write, I: Iterator<Item = (usize, String)>> {
    inner: W,
    /// Lines passed so far.
    line: usize,
    notes: std::iter::Peekable<I>,
}

impl<W: Write, I: Iterator<Item = (usize, String)>> Write for Annotated<W, I> {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        if self.notes.peek().is_none() {
            return self.inner.write(buf);
        }
        // Up to the first line's end: then the notes that follow it.
        let Some(end) = buf.iter().position(|&b| b == b'\n') else {
            self.inner.write_all(buf)?;
            return Ok(buf.len());
        };
        self.inner.write_all(&buf[..=end])?;
        while let Some((_, note)) = self.notes.next_if(|(after, _)| *after == self.line) {
            writeln!(self.inner, "{note}")?;
        }
        self.line += 1;
        Ok(end + 1)
    }
    fn flush(&mut self) -> std::io::Result<()> {
        self.inner.flush()
    }
}

/// What `jm simulate --json` prints for one axis.
#[derive(serde::Serialize)]
struct SimAxis {
    peak_during: serde_json::Value,
    peak_after: serde_json::Value,
    ringing: serde_json::Value,
    /// The residual vibration relative to the unshaped move's (null where
    /// that leaves none).
    residual_vs_unshaped: serde_json::Value,
}

/// What `jm simulate --json` prints.
#[derive(serde::Serialize)]
struct SimDoc {
    duration: serde_json::Value,
    period: serde_json::Value,
    /// The mode's frequency, where it was given as one (`--frequency`).
    #[serde(skip_serializing_if = "Option::is_none")]
    frequency: Option<serde_json::Value>,
    zeta: serde_json::Value,
    periods_after: serde_json::Value,
    axes: Vec<SimAxis>,
}

/// `jm simulate`: each axis's trajectory driving the mode, and its ringing.
fn simulate(a: &SimulateArgs, out: &mut impl Write) -> Result<ExitCode, String> {
    let periods_after = a.periods_after;
    let Some((t, generator)) = job_trajectory(&a.job)? else {
        return Ok(REFUSED.into());
    };
    let Driven {
        plant,
        period,
        given,
    } = a.mode.plant()?;
    let zeta = plant.zeta();
    let unshaped = (0..t.axes().len())
        .map(|i| generator.unshaped(i, t.duration()))
        .collect::<Result<Vec<_>, _>>()
        .map_err(|e| {
            format!(
                "axis's move without its shaper: {}",
                jm_error(&generator, e)
            )
        })?;
    let res: Vec<jm::sim::Residuals> = (0..t.axes().len())
        .map(|i| {
            jm::sim::Residuals::of(&t, i, plant, periods_after)?.versus(&unshaped[i], 0, plant)
        })
        .collect::<Result<_, _>>()
        .map_err(|e| {
            format!(
                "{}, --periods-after {}: {e}",
                given.flag(),
                number(periods_after)
            )
        })?;
    if a.json {
        use jm::json::num;
        let axes = res
            .iter()
            .map(|r| {
                Ok(SimAxis {
                    peak_during: num("peak_during", r.peak_during)?,
                    peak_after: num("peak_after", r.peak_after)?,
                    ringing: num("ringing", r.ringing)?,
                    residual_vs_unshaped: match r.vs_unshaped {
                        Some(v) => num("residual_vs_unshaped", v)?,
                        None => serde_json::Value::Null,
                    },
                })
            })
            .collect::<Result<Vec<_>, String>>()?;
        let doc = SimDoc {
            duration: num("duration", t.duration())?,
            period: num("period", period)?,
            frequency: given.frequency().map(|f| num("frequency", f)).transpose()?,
            zeta: num("zeta", zeta)?,
            periods_after: num("periods_after", periods_after)?,
            axes,
        };
        let doc = serde_json::to_value(&doc).map_err(|e| e.to_string())?;
        jm::json::write(out, &doc)?;
        return Ok(ExitCode::SUCCESS);
    }
    let g = |x: f64| jm::text::fmt_g(x, 6);
    let frequency = given
        .frequency()
        .map_or(String::new(), |f| format!("frequency {}, ", g(f)));
    writeln!(
        out,
        "T = {} ({frequency}period {}, zeta {})",
        g(t.duration()),
        g(period),
        g(zeta)
    )
    .map_err(io)?;
    writeln!(
        out,
        "{:<5} {:>14} {:>14} {:>14} {:>20}",
        "axis", "peak during", "peak after", "ringing", "residual vs unshaped"
    )
    .map_err(io)?;
    for (i, r) in res.iter().enumerate() {
        writeln!(
            out,
            "{i:<5} {:>14} {:>14} {:>14} {:>20}",
            g(r.peak_during),
            g(r.peak_after),
            g(r.ringing),
            r.vs_unshaped.map_or_else(|| "-".to_string(), g)
        )
        .map_err(io)?;
    }
    writeln!(out, "peak after: largest |x - y| over {} periods after the end; ringing: the free-oscillation amplitude at the end", g(periods_after)).map_err(io)?;
    writeln!(out, "residual vs unshaped: that amplitude's envelope relative to the same move's without its shaper (what a shaper's tolerance bounds)").map_err(io)?;
    Ok(ExitCode::SUCCESS)
}

/// `jm plot`: the motion's position, velocity, acceleration and jerk
/// (and with a mode its response and the residual), as SVG and PNG.
fn plot(a: &PlotArgs) -> Result<ExitCode, String> {
    let path = a.out.as_str();
    // A stem: "dir/" or "" would write the hidden files ".svg"/".png".
    let stem = std::path::Path::new(path)
        .file_name()
        .map(|f| f.to_string_lossy());
    if path.ends_with('/') || !stem.is_some_and(|f| !f.is_empty() && !f.starts_with('.')) {
        return Err(format!(
            "--out {path:?}: give a file name without extension, e.g. --out plots/step (writes plots/step.svg and plots/step.png)"
        ));
    }
    let j = a.job.job()?;
    let (t, plan) = match j
        .generator
        .generate(j.timing)
        .and_then(|t| Ok((t, j.plan()?)))
    {
        Ok(tp) => tp,
        Err(e) if !e.is_invalid_input() => {
            warn(&jm_error(&j.generator, e));
            return Ok(REFUSED.into());
        }
        Err(e) => return Err(jm_error(&j.generator, e)),
    };
    let mode = a.mode.plant()?;
    if let Some(m) = a.magnify {
        if !(m.is_finite() && m > 0.) {
            return Err(format!(
                "--magnify {}: must be positive and finite",
                number(m)
            ));
        }
        if mode.is_none() {
            return Err(
                "--magnify is the residual's: give a mode (--period or --frequency)".into(),
            );
        }
    }
    let (fig, clipped) = motion::figure(&motion::Request {
        traj: &t,
        plan: &plan,
        profile: j.profile,
        mode,
        magnify: a.magnify,
        units: &a.units,
        from_state: j.from_state,
    })?;
    write_figure(path, &fig)?;
    if clipped {
        warn(&format!(
            "the residual does not fit its panel at --magnify {}: drawn clipped",
            number(a.magnify.unwrap_or(1.))
        ));
    }
    Ok(ExitCode::SUCCESS)
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) if e.use_stderr() => {
            let _ = e.print();
            return ExitCode::from(2);
        }
        // --help and --version, on stdout.
        Err(e) => {
            return match e.print().and_then(|()| std::io::stdout().flush()) {
                Ok(()) => ExitCode::SUCCESS,
                Err(e) => write_failed(&e),
            }
        }
    };
    let mut out = Stdout::new();
    let result = run(cli, &mut out);
    // What is still buffered, written now so that its error is seen.
    let _ = out.flush();
    if let Some(e) = &out.error {
        return write_failed(e);
    }
    match result {
        Ok(code) => code,
        Err(msg) => {
            warn(&msg);
            ExitCode::from(2)
        }
    }
}
