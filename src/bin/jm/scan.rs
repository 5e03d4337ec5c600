//! `jm scan …`: HIRDLS scan tables (pretest, sample, safe, e-stop).

use clap::{Subcommand, ValueEnum};
use jm::hirdls::{AccelProfile, Config, MirrorState, Motion, Report, SafingPlan, ScanTable};
use std::io::Write;
use std::process::ExitCode;

#[derive(Clone, Copy, ValueEnum)]
pub enum ProfileArg {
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
pub enum Scan {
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
        #[arg(long, allow_hyphen_values = true)]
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
        #[arg(long, allow_hyphen_values = true, conflicts_with_all = ["table", "at"], required_unless_present = "table")]
        state: Option<String>,
        /// The table being executed when the safing command arrives.
        #[arg(long, requires = "at")]
        table: Option<String>,
        /// When the command arrives.
        #[arg(long, allow_hyphen_values = true, requires = "table")]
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
    crate::config::parse(config, &read(config)?)
}

fn table(path: &str, cfg: &Config) -> Result<ScanTable, String> {
    ScanTable::from_csv(cfg.initial, &read(path)?).map_err(|e| format!("{path}: {e}"))
}

/// Runs one `jm scan` subcommand, writing to `out`.
pub fn run(scan: Scan, out: &mut impl Write) -> Result<ExitCode, String> {
    let io = |e: std::io::Error| e.to_string();
    match scan {
        Scan::Check {
            table: t,
            config,
            profile,
            json,
        } => {
            let cfg = load(&config)?;
            let r =
                Report::new(&table(&t, &cfg)?, &cfg, profile.into()).map_err(|e| e.to_string())?;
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
        Scan::Sample {
            table: t,
            config,
            rate,
            profile,
        } => {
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
        Scan::Safe {
            config,
            state,
            table: t,
            at,
            profile,
            json,
        } => {
            let cfg = load(&config)?;
            let plan = match (state, t, at) {
                (Some(s), _, _) => {
                    SafingPlan::from_state(parse_state(&s)?, 0., &cfg, profile.into())
                        .map_err(|e| e.to_string())?
                }
                (None, Some(t), Some(at)) => {
                    if !at.is_finite() {
                        return Err(format!("--at {at}: must be a finite time"));
                    }
                    SafingPlan::during(&Motion::new(&table(&t, &cfg)?, profile.into()), at, &cfg)
                        .map_err(|e| e.to_string())?
                }
                _ => return Err("give --state, or --table with --at".into()),
            };
            if json {
                writeln!(out, "{}", safing_json(&plan)).map_err(io)?;
            } else {
                write!(out, "{}", safing_text(&plan)).map_err(io)?;
            }
            // 0 only for a plan inside every limit (rate and position).
            Ok(
                if plan.speed_limit_met && plan.within_limits && plan.estop.is_none() {
                    ExitCode::SUCCESS
                } else {
                    ExitCode::from(1)
                },
            )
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
    let pieces = |ps: &jm::hirdls::Pieces| {
        let v: Vec<String> = ps
            .as_slice()
            .iter()
            .map(|q| format!("{{\"duration\":{},\"accel\":{}}}", q.duration, q.accel))
            .collect();
        format!("[{}]", v.join(","))
    };
    let axis = |a: &jm::hirdls::AxisSafing| {
        format!(
            "{{\"case\":{},\"accel_first\":{},\"accel_second\":{},\"pieces\":{},\"travel\":{{\"min\":{},\"max\":{}}}}}",
            a.case,
            a.accel_first,
            a.accel_second,
            pieces(&a.pieces),
            a.travel.min,
            a.travel.max
        )
    };
    let limit = match p.limit_passed {
        Some((ax, l)) => format!("{{\"axis\":\"{}\",\"limit\":{l}}}", axis_name(ax)),
        None => "null".into(),
    };
    let estop = match &p.estop {
        None => String::new(),
        Some(e) => {
            let brake = |b: &jm::hirdls::Braking| {
                let len = b.stop_time - e.time;
                let accel = b.at(e.time, e.time).accel;
                format!(
                    "{{\"from\":{{\"angle\":{},\"rate\":{}}},\"pieces\":[{{\"duration\":{len},\"accel\":{accel}}}],\"stop_time\":{},\"stop_angle\":{}}}",
                    b.from.angle, b.from.rate, b.stop_time, b.stop_angle
                )
            };
            format!(
                ",\"estop\":{{\"time\":{},\"axis\":\"{}\",\"limit\":{limit},\"az\":{},\"el\":{}}}",
                e.time,
                axis_name(e.axis),
                brake(&e.az),
                brake(&e.el)
            )
        }
    };
    format!(
        "{{\"interval\":{},\"start_time\":{},\"start\":{{\"az\":{},\"el\":{},\"az_rate\":{},\"el_rate\":{}}},\"az\":{},\"el\":{},\"extended\":{},\"speed_limit_met\":{},\"method\":\"{}\",\"profile\":\"{}\",\"within_limits\":{},\"limit_passed\":{limit},\"duration\":{}{estop}}}",
        p.interval,
        p.start_time,
        p.start.az,
        p.start.el,
        p.start.az_rate,
        p.start.el_rate,
        axis(&p.az),
        axis(&p.el),
        p.extended,
        p.speed_limit_met,
        p.method.name(),
        p.profile().name(),
        p.within_limits,
        p.duration()
    )
}

fn axis_name(a: jm::hirdls::MirrorAxis) -> &'static str {
    match a {
        jm::hirdls::MirrorAxis::Az => "az",
        jm::hirdls::MirrorAxis::El => "el",
    }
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
    if let Some((ax, l)) = p.limit_passed {
        s += &format!(
            "the memo's plan would pass the {} limit {}: ",
            axis_name(ax),
            g(l)
        );
        s += match p.method {
            jm::hirdls::SafingMethod::Retimed => "retimed to a longer interval that stays inside\n",
            jm::hirdls::SafingMethod::BrakeFirst => {
                "each axis brakes to rest first, then moves to the safe angle\n"
            }
            _ => "no plan found stays inside; the e-stop takes over\n",
        };
    }
    for (name, a) in [("az", &p.az), ("el", &p.el)] {
        let ps: Vec<String> = a
            .pieces
            .as_slice()
            .iter()
            .map(|q| format!("{} s at {}", g(q.duration), g(q.accel)))
            .collect();
        s += &format!(
            "{name}: case {}, accelerations {} then {}; pieces {}; travel {} to {}\n",
            a.case,
            g(a.accel_first),
            g(a.accel_second),
            if ps.is_empty() {
                "none".into()
            } else {
                ps.join(", ")
            },
            g(a.travel.min),
            g(a.travel.max)
        );
    }
    if let Some(e) = &p.estop {
        s += &format!(
            "E-STOP at t = {} (set off by {}): az stops at {} (t = {}), el at {} (t = {}){}\n",
            g(p.start_time + e.time),
            axis_name(e.axis),
            g(e.az.stop_angle),
            g(p.start_time + e.az.stop_time),
            g(e.el.stop_angle),
            g(p.start_time + e.el.stop_time),
            if p.within_limits {
                ", inside the limits"
            } else {
                ", OUTSIDE the limits"
            }
        );
    } else if p.within_limits {
        s += "position limits met\n";
    } else {
        s += "POSITION LIMITS NOT MET\n";
    }
    s += if p.speed_limit_met {
        "rate limit met\n"
    } else {
        "RATE LIMIT NOT MET even at 10x the interval\n"
    };
    s
}
