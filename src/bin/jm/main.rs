//! `jm`: the command line of the jm crate (feature "cli").
//!
//! `jm demo` prints the memo's demonstration; `jm scan …` pretests, samples
//! and safes HIRDLS scan tables. Exit status: 0 success, 1 a limit is
//! violated (`scan check`) or the speed limit cannot be met (`scan safe`),
//! 2 bad input (one line on stderr, never a backtrace).

mod config;

use clap::{Parser, Subcommand, ValueEnum};
use jm::hirdls::{AccelProfile, Config, MirrorState, Motion, Report, SafingPlan, ScanTable};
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
    /// HIRDLS scan tables: pretest, sample, safe.
    #[command(subcommand)]
    Scan(Scan),
}

#[derive(Clone, Copy, ValueEnum)]
enum ProfileArg {
    Const,
    SineBell,
    Versine,
}

impl From<ProfileArg> for AccelProfile {
    fn from(p: ProfileArg) -> Self {
        match p {
            ProfileArg::Const => AccelProfile::Constant,
            ProfileArg::SineBell => AccelProfile::SineBell,
            ProfileArg::Versine => AccelProfile::Versine,
        }
    }
}

#[derive(Subcommand)]
enum Scan {
    /// Pretest a scan table: peaks, extreme travel, average power, violations.
    #[command(
        after_help = "Example:\n  jm scan check examples/limb_scan.csv --config examples/limits.toml --profile versine --json\n\nExit status 1 when a limit is violated."
    )]
    Check {
        /// The scan table (CSV: dt,az,el,az_rate,el_rate).
        table: String,
        /// Limits, motor model and initial state (TOML).
        #[arg(long)]
        config: String,
        /// Acceleration profile within each half-interval.
        #[arg(long, value_enum, default_value = "const")]
        profile: ProfileArg,
        /// Print the report as JSON.
        #[arg(long)]
        json: bool,
    },
    /// Write the interpolated motion as CSV (t,az,az_rate,az_accel,el,el_rate,el_accel).
    #[command(
        after_help = "Example:\n  jm scan sample examples/limb_scan.csv --config examples/limits.toml --rate 50 > motion.csv"
    )]
    Sample {
        /// The scan table.
        table: String,
        /// The configuration (for the initial state).
        #[arg(long)]
        config: String,
        /// Samples per time unit.
        #[arg(long)]
        rate: f64,
        /// Acceleration profile.
        #[arg(long, value_enum, default_value = "const")]
        profile: ProfileArg,
    },
    /// Plan safing from a state, or from a time during a table.
    #[command(
        after_help = "Examples:\n  jm scan safe --config examples/limits.toml --state 12000,-30000,5000,0\n  jm scan safe --config examples/limits.toml --table examples/limb_scan.csv --at 6.3 --json\n\nExit status 1 when the rate limit cannot be met."
    )]
    Safe {
        /// The configuration.
        #[arg(long)]
        config: String,
        /// Start state AZ,EL,AZ_RATE,EL_RATE.
        #[arg(long, conflicts_with_all = ["table", "at"], required_unless_present = "table")]
        state: Option<String>,
        /// The table being executed when the safing command arrives.
        #[arg(long, requires = "at")]
        table: Option<String>,
        /// When the command arrives.
        #[arg(long, requires = "table")]
        at: Option<f64>,
        /// Acceleration profile.
        #[arg(long, value_enum, default_value = "const")]
        profile: ProfileArg,
        /// Print the plan as JSON.
        #[arg(long)]
        json: bool,
    },
}

fn read(path: &str) -> Result<String, String> {
    std::fs::read_to_string(path).map_err(|e| format!("{path}: {e}"))
}

fn load(config: &str) -> Result<Config, String> {
    config::parse(config, &read(config)?)
}

fn table(path: &str, cfg: &Config) -> Result<ScanTable, String> {
    ScanTable::from_csv(cfg.initial, &read(path)?).map_err(|e| format!("{path}: {e}"))
}

fn run(cli: Cli) -> Result<ExitCode, String> {
    let mut out = std::io::stdout().lock();
    let io = |e: std::io::Error| e.to_string();
    match cli.command {
        Command::Demo => {
            jm::demo::write(&mut out).map_err(io)?;
            Ok(ExitCode::SUCCESS)
        }
        Command::Scan(Scan::Check {
            table: t,
            config,
            profile,
            json,
        }) => {
            let cfg = load(&config)?;
            let r = Report::new(&table(&t, &cfg)?, &cfg, profile.into());
            if json {
                writeln!(out, "{}", r.to_json()).map_err(io)?;
            } else {
                write!(out, "{}", r.to_text()).map_err(io)?;
            }
            Ok(if r.violations.is_empty() {
                ExitCode::SUCCESS
            } else {
                ExitCode::from(1)
            })
        }
        Command::Scan(Scan::Sample {
            table: t,
            config,
            rate,
            profile,
        }) => {
            let cfg = load(&config)?;
            let m = Motion::new(&table(&t, &cfg)?, profile.into());
            let rows = m
                .sample(rate)
                .ok_or_else(|| format!("--rate {rate}: must be a positive number"))?;
            writeln!(out, "t,az,az_rate,az_accel,el,el_rate,el_accel").map_err(io)?;
            for (t, az, el) in rows {
                writeln!(
                    out,
                    "{t},{},{},{},{},{},{}",
                    az.angle, az.rate, az.accel, el.angle, el.rate, el.accel
                )
                .map_err(io)?;
            }
            Ok(ExitCode::SUCCESS)
        }
        Command::Scan(Scan::Safe {
            config,
            state,
            table: t,
            at,
            profile,
            json,
        }) => {
            let cfg = load(&config)?;
            let plan = match (state, t, at) {
                (Some(s), _, _) => {
                    SafingPlan::from_state(parse_state(&s)?, 0., &cfg, profile.into())
                }
                (None, Some(t), Some(at)) => {
                    if !at.is_finite() {
                        return Err(format!("--at {at}: must be a finite time"));
                    }
                    SafingPlan::during(&Motion::new(&table(&t, &cfg)?, profile.into()), at, &cfg)
                }
                _ => return Err("give --state, or --table with --at".into()),
            };
            if json {
                writeln!(out, "{}", safing_json(&plan)).map_err(io)?;
            } else {
                write!(out, "{}", safing_text(&plan)).map_err(io)?;
            }
            Ok(if plan.speed_limit_met {
                ExitCode::SUCCESS
            } else {
                ExitCode::from(1)
            })
        }
    }
}

fn parse_state(s: &str) -> Result<MirrorState, String> {
    let v: Vec<f64> = s
        .split(',')
        .map(|x| x.trim().parse::<f64>().ok().filter(|v| v.is_finite()))
        .collect::<Option<_>>()
        .ok_or_else(|| {
            format!("--state {s}: expected four finite numbers AZ,EL,AZ_RATE,EL_RATE")
        })?;
    match v[..] {
        [az, el, az_rate, el_rate] => Ok(MirrorState {
            az,
            el,
            az_rate,
            el_rate,
        }),
        _ => Err(format!(
            "--state {s}: expected four numbers AZ,EL,AZ_RATE,EL_RATE, got {}",
            v.len()
        )),
    }
}

fn safing_json(p: &SafingPlan) -> String {
    let axis = |a: &jm::hirdls::AxisSafing| {
        format!(
            "{{\"case\":{},\"accel_first\":{},\"accel_second\":{}}}",
            a.case, a.accel_first, a.accel_second
        )
    };
    format!(
        "{{\"interval\":{},\"start_time\":{},\"start\":{{\"az\":{},\"el\":{},\"az_rate\":{},\"el_rate\":{}}},\"az\":{},\"el\":{},\"extended\":{},\"speed_limit_met\":{}}}",
        p.interval,
        p.start_time,
        p.start.az,
        p.start.el,
        p.start.az_rate,
        p.start.el_rate,
        axis(&p.az),
        axis(&p.el),
        p.extended,
        p.speed_limit_met
    )
}

fn safing_text(p: &SafingPlan) -> String {
    let g = |x: f64| jm::print::fmt_g(x, 7);
    let mut s = format!(
        "safing from t = {}: az {} (rate {}), el {} (rate {})\ninterval {}{}\n",
        g(p.start_time),
        g(p.start.az),
        g(p.start.az_rate),
        g(p.start.el),
        g(p.start.el_rate),
        g(p.interval),
        if p.extended {
            " (lengthened for the rate limit)"
        } else {
            ""
        }
    );
    for (name, a) in [("az", &p.az), ("el", &p.el)] {
        s += &format!(
            "{name}: case {}, accelerations {} then {}\n",
            a.case,
            g(a.accel_first),
            g(a.accel_second)
        );
    }
    s += if p.speed_limit_met {
        "rate limit met\n"
    } else {
        "RATE LIMIT NOT MET even at 10x the interval\n"
    };
    s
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
