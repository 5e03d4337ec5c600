//! `jm scan …`: HIRDLS scan tables (pretest, sample, safe, e-stop).

use clap::{Args, Subcommand, ValueEnum};
use jm::hirdls::{
    AccelProfile, CheckedConfig, Config, EStop, MirrorAxis, MirrorState, Monitor, Motion, Report,
    SafingPlan, SafingStart, ScanTable,
};
use jm::json::{self, num};
use serde_json::{json, Value};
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
        after_help = "Examples:\n  jm scan safe --config examples/limits.toml --state 12000,-30000,5000,0\n  jm scan safe --config examples/limits.toml --table examples/limb_scan.csv --at 6.3 --json\n  jm scan safe --config examples/limits.toml --table examples/limb_scan.csv --at 6.3 --start threshold --threshold 5000\n\nExit status 1 when the rate limit cannot be met, or the plan would pass a\nposition limit (the e-stop takes over)."
    )]
    Safe {
        /// The configuration.
        #[arg(long)]
        config: String,
        /// Start state AZ,EL,AZ_RATE,EL_RATE.
        #[arg(long, allow_hyphen_values = true, conflicts_with_all = ["table", "at"], required_unless_present = "table")]
        state: Option<String>,
        /// The table being executed when the safing command arrives ("-": stdin).
        #[arg(long, requires = "at")]
        table: Option<String>,
        #[command(flatten)]
        plan: PlanArgs,
        /// Acceleration profile.
        #[arg(long, value_enum, default_value = "const")]
        profile: ProfileArg,
        /// Print the plan as JSON.
        #[arg(long)]
        json: bool,
    },
    /// Run the look-ahead emergency stop (Eq. 10) over a table's motion, or a safing plan.
    #[command(
        after_help = "Examples:\n  jm scan estop examples/limb_scan.csv --config examples/limits.toml\n  jm scan estop --config examples/limits.toml --state 40000,-10000,35000,0 --memo --json\n  jm scan estop examples/limb_scan.csv --config examples/limits.toml --at 6.3 --rate 200\n\nWith a table alone the monitor watches the table's motion; with --state, or\nthe table and --at, it watches the safing plan jm commands from there (--memo:\nthe memo's own plan). Times are on the table's clock (--state: from 0).\nExit status 0 when the monitor never fires, 1 when it brakes."
    )]
    Estop {
        /// The scan table ("-": stdin).
        #[arg(required_unless_present = "state")]
        table: Option<String>,
        /// The configuration (limits and alpha_E).
        #[arg(long)]
        config: String,
        /// Watch the safing plan from this state AZ,EL,AZ_RATE,EL_RATE.
        #[arg(long, allow_hyphen_values = true, conflicts_with_all = ["table", "at"])]
        state: Option<String>,
        #[command(flatten)]
        plan: PlanArgs,
        /// Samples per second the monitor takes.
        #[arg(long, allow_hyphen_values = true, default_value_t = 1000.0)]
        rate: f64,
        /// Look one sample ahead (the memo's monitor done right), or judge the present sample only.
        #[arg(long, value_enum, default_value = "look-ahead")]
        monitor: MonitorArg,
        /// Acceleration profile.
        #[arg(long, value_enum, default_value = "const")]
        profile: ProfileArg,
        /// Print the result as JSON.
        #[arg(long)]
        json: bool,
    },
}

/// How a safing plan is made (`scan safe`, `scan estop`).
#[derive(Args)]
pub struct PlanArgs {
    /// When the safing command arrives during the table.
    #[arg(long, allow_hyphen_values = true, requires = "table")]
    at: Option<f64>,
    /// When a command during the table starts: the memo's alternative 1 (immediately), 2 (finish-half, its release choice) or 3 (threshold).
    #[arg(long, value_enum, requires = "at")]
    start: Option<StartArg>,
    /// Alternative 3: finish the half-interval only when |accel| on either axis is above this.
    #[arg(long, allow_hyphen_values = true, required_if_eq("start", "threshold"))]
    threshold: Option<f64>,
    /// The memo's own plan (Eqs. 4-9, rate lengthening only), not jm's limit-safe one.
    #[arg(long)]
    memo: bool,
}

#[derive(Clone, Copy, PartialEq, ValueEnum)]
pub enum StartArg {
    Immediately,
    FinishHalf,
    Threshold,
}

#[derive(Clone, Copy, ValueEnum)]
pub enum MonitorArg {
    LookAhead,
    CurrentSample,
}

impl PlanArgs {
    /// The plan from a state (at time 0) or for a command during a table.
    fn plan(
        &self,
        state: Option<&str>,
        table: Option<&ScanTable>,
        cfg: &CheckedConfig,
        profile: AccelProfile,
    ) -> Result<SafingPlan, String> {
        if self.threshold.is_some() && self.start != Some(StartArg::Threshold) {
            return Err("--threshold is for --start threshold".into());
        }
        if self.at.is_none() && (self.start.is_some() || self.threshold.is_some()) {
            return Err("--start and --threshold are for a command during a table (--at)".into());
        }
        let plan = match (state, table, self.at) {
            (Some(s), _, _) => SafingPlan::from_state(parse_state(s)?, 0., cfg, profile)
                .map_err(|e| e.to_string())?,
            (None, Some(t), Some(at)) => {
                if !at.is_finite() {
                    return Err(format!("--at {}: must be a finite time", crate::number(at)));
                }
                let start = match self.start {
                    Some(StartArg::Immediately) => SafingStart::Immediately,
                    None | Some(StartArg::FinishHalf) => SafingStart::FinishHalf,
                    Some(StartArg::Threshold) => {
                        SafingStart::Threshold(self.threshold.unwrap_or(0.))
                    }
                };
                let m = Motion::try_new(t, profile).map_err(|e| e.to_string())?;
                SafingPlan::when(&m, at, cfg, start).map_err(|e| match self.threshold {
                    Some(a) if e.location == "threshold" => {
                        format!("--threshold {a}: {}", e.reason)
                    }
                    _ => e.to_string(),
                })?
            }
            _ => return Err("give --state, or a table with --at".into()),
        };
        if self.memo {
            plan.memo(cfg).map_err(|e| e.to_string())
        } else {
            Ok(plan)
        }
    }
}

/// A file's text of at most `limit` bytes (`jm::hirdls::MAX_CONFIG_BYTES`
/// for a configuration or job, `MAX_TABLE_BYTES` for a table); "-" reads
/// standard input, no further than the limit.
pub fn read(path: &str, limit: u64) -> Result<String, String> {
    if path == "-" {
        jm::hirdls::read_bounded(std::io::stdin().lock(), "stdin", limit)
    } else {
        jm::hirdls::read_text(path, limit)
    }
    .map_err(|e| e.to_string())
}

fn load(config: &str) -> Result<CheckedConfig, String> {
    crate::config::parse(config, &read(config, jm::hirdls::MAX_CONFIG_BYTES)?)
}

fn table(path: &str, cfg: &Config) -> Result<ScanTable, String> {
    let name = if path == "-" { "stdin" } else { path };
    let text = read(path, jm::hirdls::MAX_TABLE_BYTES)?;
    ScanTable::from_csv(cfg.initial, &text).map_err(|e| format!("{name}: {e}"))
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
                jm::json::write(out, &r.json()?)?;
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
            let m =
                Motion::try_new(&table(&t, &cfg)?, profile.into()).map_err(|e| e.to_string())?;
            // Streamed: constant memory for any count up to MAX_SAMPLES.
            let rows = m
                .samples(rate)
                .map_err(|e| format!("--rate {}: {}", crate::number(rate), e.reason))?;
            let mut w = std::io::BufWriter::new(&mut *out);
            writeln!(w, "t,az,az_rate,az_accel,el,el_rate,el_accel").map_err(io)?;
            for (t, az, el) in rows {
                writeln!(
                    w,
                    "{t},{},{},{},{},{},{}",
                    az.angle, az.rate, az.accel, el.angle, el.rate, el.accel
                )
                .map_err(io)?;
            }
            w.flush().map_err(io)?;
            Ok(ExitCode::SUCCESS)
        }
        Scan::Safe {
            config,
            state,
            table: t,
            plan,
            profile,
            json,
        } => {
            let cfg = load(&config)?;
            let t = t.map(|t| table(&t, &cfg)).transpose()?;
            let plan = plan.plan(state.as_deref(), t.as_ref(), &cfg, profile.into())?;
            if json {
                json::write(out, &plan.json(&cfg)?)?;
            } else {
                write!(out, "{}", safing_text(&plan, &cfg)).map_err(io)?;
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
        Scan::Estop {
            table: t,
            config,
            state,
            plan,
            rate,
            monitor,
            profile,
            json,
        } => {
            let cfg = load(&config)?;
            if !(rate > 0. && rate.is_finite()) {
                return Err(format!(
                    "--rate {}: must be a positive number",
                    crate::number(rate)
                ));
            }
            let monitor = match monitor {
                MonitorArg::LookAhead => Monitor::LookAhead,
                MonitorArg::CurrentSample => Monitor::CurrentSample,
            };
            let name = t.clone().unwrap_or_default();
            let t = t.map(|t| table(&t, &cfg)).transpose()?;
            let watched = match (&t, state.is_some() || plan.at.is_some()) {
                (Some(t), false) => {
                    if plan.memo || plan.threshold.is_some() || plan.start.is_some() {
                        return Err("--memo, --start and --threshold need --state or --at".into());
                    }
                    let m = Motion::try_new(t, profile.into()).map_err(|e| e.to_string())?;
                    Watched::table(name, m, &cfg, monitor, rate)
                }
                _ => {
                    let p = plan.plan(state.as_deref(), t.as_ref(), &cfg, profile.into())?;
                    Watched::plan(p, plan.memo, &cfg, monitor, rate)
                }
            }
            .map_err(|e| e.to_string())?;
            if json {
                json::write(out, &watched.json(&cfg)?)?;
            } else {
                write!(out, "{}", watched.text(&cfg)).map_err(io)?;
            }
            Ok(if watched.stop.is_some() {
                ExitCode::from(1)
            } else {
                ExitCode::SUCCESS
            })
        }
    }
}

/// What `scan estop` watched, and what the monitor did; times on the
/// table's clock.
struct Watched {
    /// "table FILE", "jm's safing plan", "the memo's safing plan".
    source: String,
    monitor: Monitor,
    rate: f64,
    /// The watched motion's span.
    start: f64,
    end: f64,
    /// The stop, its `time` and stop times moved onto the table's clock.
    stop: Option<EStop>,
    /// Where each axis ends: at rest after the stop, or the motion's end.
    last: [(f64, f64); 2],
}

impl Watched {
    fn table(
        name: String,
        m: Motion,
        cfg: &CheckedConfig,
        monitor: Monitor,
        rate: f64,
    ) -> Result<Watched, jm::hirdls::InputError> {
        let stop = monitor.run(&m, cfg, rate)?;
        let end = m.duration();
        let at = |a| m.eval(a, end);
        let last = [at(MirrorAxis::Az), at(MirrorAxis::El)].map(|s| (s.angle, s.rate));
        let source = format!("table {name}");
        Ok(Watched::new(source, (monitor, rate), (0., end), stop, last))
    }

    fn plan(
        p: SafingPlan,
        memo: bool,
        cfg: &CheckedConfig,
        monitor: Monitor,
        rate: f64,
    ) -> Result<Watched, jm::hirdls::InputError> {
        let stop = monitor.run_plan(&p, cfg, rate)?.map(|mut e| {
            e.time += p.start_time;
            e.az.stop_time += p.start_time;
            e.el.stop_time += p.start_time;
            e
        });
        let end = p.start_time + p.commanded_duration();
        // At rest after the last piece (evaluated past it, free of the
        // rounding of the pieces' summed lengths).
        let (az, el) = p.commanded(f64::INFINITY);
        let source = if memo {
            "the memo's safing plan"
        } else {
            "jm's safing plan"
        };
        let source = format!("{source} ({}) from t = {}", p.method.name(), p.start_time);
        let last = [(az.angle, az.rate), (el.angle, el.rate)];
        let span = (p.start_time, end);
        Ok(Watched::new(source, (monitor, rate), span, stop, last))
    }

    /// A watched motion: its source, the monitor and its rate, its span
    /// `(start, end)`, the stop and where each axis ends without it.
    fn new(
        source: String,
        (monitor, rate): (Monitor, f64),
        (start, end): (f64, f64),
        stop: Option<EStop>,
        last: [(f64, f64); 2],
    ) -> Watched {
        let last = match &stop {
            Some(e) => [(e.az.stop_angle, 0.), (e.el.stop_angle, 0.)],
            None => last,
        };
        Watched {
            source,
            monitor,
            rate,
            start,
            end,
            stop,
            last,
        }
    }

    fn monitor_name(&self) -> &'static str {
        match self.monitor {
            Monitor::LookAhead => "look-ahead",
            Monitor::CurrentSample => "current-sample",
        }
    }

    fn inside(&self, cfg: &Config) -> [bool; 2] {
        [(self.last[0].0, &cfg.az), (self.last[1].0, &cfg.el)].map(|(x, a)| a.within(x))
    }

    fn json(&self, cfg: &Config) -> Result<Value, String> {
        let inside = self.inside(cfg);
        let stop = match &self.stop {
            Some(e) => json!({
                "time": num("time", e.time)?,
                "axis": e.axis.name(),
                "az": e.az.json(e.time)?,
                "el": e.el.json(e.time)?,
            }),
            None => Value::Null,
        };
        let end = |i: usize| -> Result<Value, String> {
            Ok(json!({
                "angle": num("angle", self.last[i].0)?,
                "rate": num("rate", self.last[i].1)?,
                "inside": inside[i],
            }))
        };
        Ok(json!({
            "source": self.source,
            "monitor": self.monitor_name(),
            "rate": num("rate", self.rate)?,
            "start": num("start", self.start)?,
            "end": num("end", self.end)?,
            "stopped": self.stop.is_some(),
            "estop": stop,
            "last": {"az": end(0)?, "el": end(1)?},
            "inside": inside[0] && inside[1],
        }))
    }

    fn text(&self, cfg: &Config) -> String {
        let g = |x: f64| jm::text::fmt_g(x, 7);
        let mut s = format!(
            "{} monitor at {} Hz over {}, t = {} to {}\n",
            self.monitor_name(),
            g(self.rate),
            self.source,
            g(self.start),
            g(self.end)
        );
        let inside = self.inside(cfg);
        let limits = |i: usize| {
            let a = if i == 0 { &cfg.az } else { &cfg.el };
            format!(
                "{} [{}, {}]",
                if inside[i] { "inside" } else { "OUTSIDE" },
                g(a.min),
                g(a.max)
            )
        };
        match &self.stop {
            None => {
                s += "no e-stop: every sample can still stop inside the limits at alpha_E\n";
                for (i, n) in ["az", "el"].iter().enumerate() {
                    s += &format!(
                        "{n} ends at {} (rate {}), {}\n",
                        g(self.last[i].0),
                        g(self.last[i].1),
                        limits(i)
                    );
                }
            }
            Some(e) => {
                s += &format!(
                    "E-STOP at t = {}: {} {} beyond Eq. 10's critical rate\n",
                    g(e.time),
                    e.axis.name(),
                    match self.monitor {
                        Monitor::LookAhead => "would be, at the next sample,",
                        Monitor::CurrentSample => "is",
                    }
                );
                for (i, (n, b)) in [("az", &e.az), ("el", &e.el)].into_iter().enumerate() {
                    let a = b.accel;
                    s += &format!(
                        "{n}: brakes at {} from {} (rate {}) for {} s; stops at {} at t = {}, {}\n",
                        g(a),
                        g(b.from.angle),
                        g(b.from.rate),
                        g(b.stop_time - e.time),
                        g(b.stop_angle),
                        g(b.stop_time),
                        limits(i)
                    );
                }
            }
        }
        s
    }
}

fn parse_state(s: &str) -> Result<MirrorState, String> {
    let v: Vec<f64> = s
        .split(',')
        .map(|x| x.trim().parse::<f64>().ok().filter(|v| v.is_finite()))
        .collect::<Option<_>>()
        .ok_or_else(|| {
            format!(
                "--state {}: expected four finite numbers AZ,EL,AZ_RATE,EL_RATE",
                jm::text::shorten(s)
            )
        })?;
    match v[..] {
        [az, el, az_rate, el_rate] => Ok(MirrorState {
            az,
            el,
            az_rate,
            el_rate,
        }),
        _ => Err(format!(
            "--state {}: expected four numbers AZ,EL,AZ_RATE,EL_RATE, got {}",
            jm::text::shorten(s),
            v.len()
        )),
    }
}

fn safing_text(p: &SafingPlan, cfg: &Config) -> String {
    let g = |x: f64| jm::text::fmt_g(x, 7);
    let mut s = format!(
        "safing from t = {}: az {} (rate {}), el {} (rate {})\nalpha_x az {}, el {}; alpha_E az {}, el {}\ninterval {}{}\n",
        g(p.start_time),
        g(p.start.az),
        g(p.start.az_rate),
        g(p.start.el),
        g(p.start.el_rate),
        g(cfg.az.safing_accel),
        g(cfg.el.safing_accel),
        g(cfg.az.emergency_accel),
        g(cfg.el.emergency_accel),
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
            ax.name(),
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
            a.case.number(),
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
            e.axis.name(),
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
