//! A trajectory job for `jm calc` and `jm simulate`: from flags (one
//! comma-separated value per axis) or from a TOML or JSON job file.
//!
//! ```toml
//! profile = "TylerB"     # TylerA, TylerB, TylerC, SvH3, SvH4, TylerAC
//! dt = 0.02
//! tf = 9.9               # optional: the targets' time (0: at the end)
//! time = 9.9             # optional: a fixed total time (default: fastest)
//! [[axis]]
//! p0 = 104.144423
//! v0 = -0.000404         # v0, vf, af default to 0
//! a0 = 0.001             # optional: the initial acceleration (default:
//!                        # the memo's start, 0 or TylerC's frame's af)
//! pf = 106.603651
//! vf = 0.003625
//! v_max = 0.66
//! a_max = 0.2
//! period = 1.0           # optional Posicast mode: period (or frequency,
//! zeta = 0.0             # not both) and damping ratio
//! j_max = 0.05           # optional: the jerk limit (not TylerA, TylerAC)
//! p_min = 100.0          # optional (one alone: a bound on that side
//! p_max = 110.0          # only): the path stays within [p_min, p_max]
//! ```
//!
//! A top-level `sync = "time"` (the default), `"phase"` or `"none"` sets how
//! the axes share their time, as `--sync` does.
//!
//! Instead of a Posicast mode an axis may have input shapers (`jm shapers`):
//! `shaper = "zvd"` with `shaper_period = 1.0` or `shaper_frequency = 1.0`
//! (and `shaper_zeta`), or several modes, `shaper = "zv+zvd"`,
//! `shaper_period = [1.0, 0.4]` (`shaper_frequency = [1.0, 2.5]`); a
//! top-level `shaper_vtol` sets the EI family's tolerance.

use clap::Args;
use jm::shaper::{Design, Mode, Shaper};
use jm::{Cancel, Generator, Move, Profile, Timing};
use serde::Deserialize;

#[derive(Args, Debug, Default)]
pub struct JobArgs {
    /// A TOML or JSON job file instead of the flags below ("-": stdin; format: examples/job.toml).
    #[arg(long, conflicts_with_all = [
        "profile", "dt", "time", "tf", "p0", "v0", "a0", "pf", "vf", "af", "v_max", "a_max",
        "posicast_period", "posicast_frequency", "posicast_zeta", "shaper", "shaper_period",
        "shaper_frequency", "shaper_zeta", "shaper_vtol", "j_max", "p_min", "p_max", "sync",
    ])]
    pub job: Option<String>,
    /// Profile: TylerA, TylerB, TylerC, SvH3, SvH4 or TylerAC (TylerA accelerated as TylerC).
    #[arg(long, value_enum, ignore_case = true, hide_possible_values = true)]
    pub profile: Option<crate::values::ProfileArg>,
    /// Table step.
    #[arg(long, allow_hyphen_values = true)]
    pub dt: Option<f64>,
    /// A fixed total time (default: the fastest).
    #[arg(long, allow_hyphen_values = true)]
    pub time: Option<f64>,
    /// The targets' time (0: the targets are the end state).
    #[arg(long, allow_hyphen_values = true, default_value_t = 0.0)]
    pub tf: f64,
    /// Start positions, one per axis (comma-separated).
    #[arg(long, allow_hyphen_values = true)]
    pub p0: Option<String>,
    /// Start velocities (default 0).
    #[arg(long, allow_hyphen_values = true)]
    pub v0: Option<String>,
    /// Start accelerations (default: the memo's start, 0, or af for TylerC and TylerAC).
    #[arg(long, allow_hyphen_values = true)]
    pub a0: Option<String>,
    /// Target positions.
    #[arg(long, allow_hyphen_values = true)]
    pub pf: Option<String>,
    /// Target velocities (default 0).
    #[arg(long, allow_hyphen_values = true)]
    pub vf: Option<String>,
    /// Target accelerations (default 0).
    #[arg(long, allow_hyphen_values = true)]
    pub af: Option<String>,
    /// Velocity limits.
    #[arg(long, allow_hyphen_values = true)]
    pub v_max: Option<String>,
    /// Acceleration limits.
    #[arg(long, allow_hyphen_values = true)]
    pub a_max: Option<String>,
    /// Posicast periods (0: none for that axis).
    #[arg(long, allow_hyphen_values = true)]
    pub posicast_period: Option<String>,
    /// Or their frequencies (1/period; 0: none for that axis).
    #[arg(long, allow_hyphen_values = true, conflicts_with = "posicast_period")]
    pub posicast_frequency: Option<String>,
    /// Posicast damping ratios (default 0).
    #[arg(long, allow_hyphen_values = true)]
    pub posicast_zeta: Option<String>,
    /// Input shapers, one per axis (comma-separated; `none` for an axis
    /// without): zv, zvd, zvdd, mzv, ei, 2hump_ei, 3hump_ei, posicast,
    /// posicast_quarter or posicast_double (`jm shapers` lists them);
    /// several modes on one axis joined by `+` (`zv+zvd`).
    #[arg(long, conflicts_with_all = ["posicast_period", "posicast_frequency"], value_parser = crate::values::SHAPERS, hide_possible_values = true)]
    pub shaper: Option<String>,
    /// The shaped modes' undamped periods, in the form of --shaper (`1,1+0.4`).
    #[arg(long, allow_hyphen_values = true)]
    pub shaper_period: Option<String>,
    /// Or their undamped frequencies (1/period: `50,50+120` for modes at 50 and 120 Hz).
    #[arg(long, allow_hyphen_values = true, conflicts_with = "shaper_period")]
    pub shaper_frequency: Option<String>,
    /// Their damping ratios, in the same form (default 0).
    #[arg(long, allow_hyphen_values = true)]
    pub shaper_zeta: Option<String>,
    /// The EI family's tolerated vibration (default 0.05).
    #[arg(long, default_value_t = jm::shaper::DEFAULT_VTOL, allow_hyphen_values = true)]
    pub shaper_vtol: f64,
    /// Jerk limits, one per axis (`none` for an axis without): the fastest
    /// multiple of dt whose peak |jerk| is within it (not TylerA, TylerAC).
    #[arg(long, allow_hyphen_values = true)]
    pub j_max: Option<String>,
    /// Lower position limits, one per axis (`none` for no bound below):
    /// the path stays within [p_min, p_max].
    #[arg(long, allow_hyphen_values = true)]
    pub p_min: Option<String>,
    /// Upper position limits, one per axis (`none` for no bound above).
    #[arg(long, allow_hyphen_values = true)]
    pub p_max: Option<String>,
    /// How the axes share their time: time (every axis at the slowest
    /// one's T), phase (on one straight line in joint space, where the ends
    /// allow it) or none (each axis at its own fastest time).
    #[arg(long, value_enum)]
    pub sync: Option<crate::values::SyncArg>,
}

/// One axis's shaper from its names, periods and damping ratios (one each
/// per mode): the designs convolved.
pub fn shaper_of(
    axis: usize,
    names: &[&str],
    periods: &[f64],
    zetas: &[f64],
    vtol: f64,
) -> Result<Option<Shaper>, String> {
    if names == ["none"] {
        return Ok(None);
    }
    if names.len() > jm::shaper::MAX_MODES {
        let e = jm::shaper::ShaperError::TooManyModes;
        return Err(format!("axis {axis}: {} modes: {e}", names.len()));
    }
    if periods.len() != names.len() || zetas.len() != names.len() {
        return Err(format!(
            "axis {axis}: {} shaper(s), {} period(s), {} damping ratio(s): give one each per mode",
            names.len(),
            periods.len(),
            zetas.len()
        ));
    }
    let mut out: Option<Shaper> = None;
    for ((name, &period), &zeta) in names.iter().zip(periods).zip(zetas) {
        let d: Design = name
            .parse()
            .map_err(|e: jm::shaper::ParseDesignError| e.to_string())?;
        let s = Shaper::design(d.with_vtol(vtol), Mode { period, zeta }).map_err(|e| {
            let (p, z) = (crate::number(period), crate::number(zeta));
            format!("axis {axis}: {name} for period {p}, zeta {z}: {e}")
        })?;
        out = Some(match out {
            Some(o) => o.convolve(&s),
            None => s,
        });
    }
    Ok(out)
}

/// `a+b,c` as per-axis lists of numbers.
fn modes(flag: &str, s: &str) -> Result<Vec<Vec<f64>>, String> {
    s.split(',')
        .map(|axis| {
            axis.split('+')
                .map(|x| {
                    x.trim()
                        .parse::<f64>()
                        .map_err(|_| format!("--{flag} {s}: `{}` is not a number", x.trim()))
                })
                .collect()
        })
        .collect()
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct JobFile {
    profile: String,
    dt: f64,
    #[serde(default)]
    tf: f64,
    time: Option<f64>,
    /// How the axes share their time: "time" (the default), "phase", "none".
    #[serde(default)]
    sync: jm::Sync,
    /// The EI family's tolerated vibration (default 0.05).
    shaper_vtol: Option<f64>,
    axis: Vec<AxisFile>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct AxisFile {
    p0: f64,
    #[serde(default)]
    v0: f64,
    /// The initial acceleration (none: the memo's start).
    a0: Option<f64>,
    pf: f64,
    #[serde(default)]
    vf: f64,
    #[serde(default)]
    af: f64,
    v_max: f64,
    a_max: f64,
    /// The Posicast mode's period (0: none), or its frequency.
    period: Option<f64>,
    frequency: Option<f64>,
    #[serde(default)]
    zeta: f64,
    /// `"zvd"` or several modes `"zv+zvd"`.
    shaper: Option<String>,
    /// The shaped modes' periods, or their frequencies.
    shaper_period: Option<OneOrMore>,
    shaper_frequency: Option<OneOrMore>,
    shaper_zeta: Option<OneOrMore>,
    /// The jerk limit.
    j_max: Option<f64>,
    /// The position limits: one alone is a bound on that side only.
    p_min: Option<f64>,
    p_max: Option<f64>,
}

impl AxisFile {
    /// The position limits from `p_min` and `p_max`: one alone is a
    /// bound on that side only.
    fn p_limits(&self) -> Result<Option<(f64, f64)>, String> {
        Ok(pair_of_limits(self.p_min, self.p_max))
    }

    /// The Posicast period from `period` or `frequency` (its reciprocal;
    /// 0: none), not both; None when neither is given.
    fn posicast_period(&self) -> Result<Option<f64>, String> {
        match (self.period, self.frequency) {
            (Some(_), Some(_)) => {
                Err("give period or frequency (the Posicast mode's), not both".into())
            }
            (Some(p), None) => Ok(Some(p)),
            (None, Some(f)) => crate::mode::reciprocal(f, true)
                .map(Some)
                .map_err(|must| format!("frequency {}: {must}", crate::number(f))),
            (None, None) => Ok(None),
        }
    }

    /// The shaped modes' periods from `shaper_period` or
    /// `shaper_frequency` (their reciprocals), not both; none when neither
    /// is given.
    fn shaper_periods(&self) -> Result<Vec<f64>, String> {
        match (&self.shaper_period, &self.shaper_frequency) {
            (Some(_), Some(_)) => {
                Err("give shaper_period or shaper_frequency (the shaped modes'), not both".into())
            }
            (Some(p), None) => Ok(p.values()),
            (None, Some(f)) => f
                .values()
                .into_iter()
                .map(|x| {
                    crate::mode::reciprocal(x, false)
                        .map_err(|must| format!("shaper_frequency {}: {must}", crate::number(x)))
                })
                .collect(),
            (None, None) => Ok(vec![]),
        }
    }
}

/// A number, or a list of them (one per shaped mode).
#[derive(Deserialize)]
#[serde(untagged)]
enum OneOrMore {
    One(f64),
    More(Vec<f64>),
}

impl OneOrMore {
    fn values(&self) -> Vec<f64> {
        match self {
            OneOrMore::One(x) => vec![*x],
            OneOrMore::More(v) => v.clone(),
        }
    }
}

/// A generator and the timing to run it with.
pub struct Job {
    pub generator: Generator,
    pub timing: Timing,
    /// Whether an axis starts from a given acceleration (`a0`).
    pub from_state: bool,
    pub profile: Profile,
}

impl Job {
    /// The job's plan: its motion, evaluated exactly (the table is built
    /// from it).
    pub fn plan(&self) -> Result<jm::Plan, jm::Error> {
        match self.timing {
            Timing::Fastest => self.generator.plan(),
            Timing::Fixed(t) => self.generator.plan_with_duration(t),
        }
    }
}

fn list(name: &str, s: &Option<String>, n: Option<usize>) -> Result<Option<Vec<f64>>, String> {
    list_of(name, s, n.map(|n| (n, "--p0")))
}

/// A comma-separated list of `--NAME`, one per axis (`n`, as `--p0` has),
/// each a number or `none` (no limit on that axis).
fn limits_list(
    name: &str,
    s: &Option<String>,
    n: usize,
) -> Result<Option<Vec<Option<f64>>>, String> {
    let Some(s) = s else { return Ok(None) };
    let v: Vec<Option<f64>> = s
        .split(',')
        .map(|x| match x.trim() {
            "none" => Ok(None),
            x => x.parse::<f64>().map(Some).map_err(|_| {
                format!(
                    "--{name} {}: `{x}` is not a number or none",
                    jm::text::shorten(s)
                )
            }),
        })
        .collect::<Result<_, _>>()?;
    if v.len() != n {
        return Err(format!(
            "--{name} has {} values, --p0 has {n}: give one per axis",
            v.len()
        ));
    }
    Ok(Some(v))
}

/// An axis's position limits from its lower and upper bound, either
/// absent: one alone is a bound on that side only (the other infinite),
/// neither no limits.
fn pair_of_limits(lo: Option<f64>, hi: Option<f64>) -> Option<(f64, f64)> {
    (lo.is_some() || hi.is_some())
        .then(|| (lo.unwrap_or(f64::NEG_INFINITY), hi.unwrap_or(f64::INFINITY)))
}

/// Each of `n` axes' position limits from `--p-min` and `--p-max`, either
/// flag absent or an axis's entry `none`: [`pair_of_limits`].
fn position_limits(
    p_min: &Option<String>,
    p_max: &Option<String>,
    n: usize,
) -> Result<Vec<Option<(f64, f64)>>, String> {
    let lo = limits_list("p-min", p_min, n)?.unwrap_or_else(|| vec![None; n]);
    let hi = limits_list("p-max", p_max, n)?.unwrap_or_else(|| vec![None; n]);
    Ok(lo
        .into_iter()
        .zip(hi)
        .map(|(lo, hi)| pair_of_limits(lo, hi))
        .collect())
}

/// A comma-separated list of numbers given as `--NAME`, of `n.0` values
/// (one per axis, as `n.1` has) where `n` is given.
pub fn list_of(
    name: &str,
    s: &Option<String>,
    n: Option<(usize, &str)>,
) -> Result<Option<Vec<f64>>, String> {
    let Some(s) = s else { return Ok(None) };
    let v: Vec<f64> = s
        .split(',')
        .map(|x| {
            x.trim()
                .parse::<f64>()
                .map_err(|_| format!("--{name} {s}: `{}` is not a number", x.trim()))
        })
        .collect::<Result<_, _>>()?;
    if let Some((n, what)) = n {
        if v.len() != n {
            return Err(format!(
                "--{name} has {} values, {what} has {n}: give one per axis",
                v.len()
            ));
        }
    }
    Ok(Some(v))
}

impl JobArgs {
    pub fn job(&self) -> Result<Job, String> {
        match &self.job {
            Some(path) => from_file(path),
            None => self.flags_job(),
        }
    }

    fn flags_job(&self) -> Result<Job, String> {
        let profile: Profile = self.profile.ok_or("give --profile (or --job FILE)")?.into();
        let dt = self.dt.ok_or("give --dt")?;
        let p0 = list("p0", &self.p0, None)?.ok_or("give --p0, one value per axis")?;
        let n = Some(p0.len());
        let need = |name, s: &Option<String>| {
            list(name, s, n)?.ok_or(format!("give --{}", name.replace('_', "-")))
        };
        let zeros = || vec![0.; p0.len()];
        let pf = need("pf", &self.pf)?;
        let v_max = need("v_max", &self.v_max)?;
        let a_max = need("a_max", &self.a_max)?;
        let v0 = list("v0", &self.v0, n)?.unwrap_or_else(zeros);
        let a0 = list("a0", &self.a0, n)?;
        let vf = list("vf", &self.vf, n)?.unwrap_or_else(zeros);
        let af = list("af", &self.af, n)?.unwrap_or_else(zeros);
        let period = posicast_periods(&self.posicast_period, &self.posicast_frequency, n)?;
        let zeta = list("posicast-zeta", &self.posicast_zeta, n)?.unwrap_or_else(zeros);
        let shapers = self.shapers(p0.len())?;
        let j_max = limits_list("j-max", &self.j_max, p0.len())?;
        let p_limits = position_limits(&self.p_min, &self.p_max, p0.len())?;
        let moves = (0..p0.len()).map(|i| Move {
            p0: p0[i],
            v0: v0[i],
            pf: pf[i],
            vf: vf[i],
            af: af[i],
            v_max: v_max[i],
            a_max: a_max[i],
            cancel: period.as_ref().map_or(Cancel::None, |p| {
                Cancel::Posicast(jm::Posicast::new(Mode::new(p[i], zeta[i])))
            }),
            a0: a0.as_ref().map(|a| a[i]),
            j_max: j_max.as_ref().and_then(|j| j[i]),
            p_limits: p_limits[i],
        });
        let sync = self.sync.unwrap_or_default().into();
        let mut generator = Generator::new(profile, dt).target_time(self.tf).sync(sync);
        for (m, s) in moves.zip(shapers) {
            generator = generator.axis(match s {
                Some(s) => m.shaped(s),
                None => m,
            });
        }
        Ok(Job {
            generator,
            timing: self.time.map_or(Timing::Fastest, Timing::Fixed),
            from_state: a0.is_some(),
            profile,
        })
    }

    /// Each axis's shaper from --shaper, --shaper-period (or
    /// --shaper-frequency) and --shaper-zeta.
    fn shapers(&self, n: usize) -> Result<Vec<Option<Shaper>>, String> {
        shapers(
            n,
            self.shaper.as_deref(),
            ModePeriods::of(
                self.shaper_period.as_deref(),
                self.shaper_frequency.as_deref(),
            ),
            self.shaper_zeta.as_deref(),
            self.shaper_vtol,
        )
    }
}

/// Each axis's Posicast period (0: none) from `--posicast-period` or
/// `--posicast-frequency` (its reciprocal; 0: none), one per axis (`n`, as
/// `--p0` has, where given).
fn posicast_periods(
    periods: &Option<String>,
    frequencies: &Option<String>,
    n: Option<usize>,
) -> Result<Option<Vec<f64>>, String> {
    let n = n.map(|n| (n, "--p0"));
    if periods.is_some() {
        return list_of("posicast-period", periods, n);
    }
    match frequencies {
        Some(f) => {
            let v = list_of("posicast-frequency", frequencies, n)?.unwrap_or_default();
            posicast_reciprocals(f, v).map(Some)
        }
        None => Ok(None),
    }
}

/// The Posicast periods of the frequencies `v` given as
/// `--posicast-frequency given` (0: none for that axis), or the message
/// naming the value that is not a mode's frequency (`jm calc`'s and `jm
/// online`'s).
pub fn posicast_reciprocals(given: &str, v: Vec<f64>) -> Result<Vec<f64>, String> {
    v.into_iter()
        .map(|x| {
            crate::mode::reciprocal(x, true).map_err(|must| {
                format!(
                    "--posicast-frequency {}: `{}` {must}",
                    jm::text::shorten(given),
                    crate::number(x)
                )
            })
        })
        .collect()
}

/// The shaped modes' periods as given: `--shaper-period`, or
/// `--shaper-frequency` (their reciprocals), or neither.
pub enum ModePeriods<'a> {
    Periods(&'a str),
    Frequencies(&'a str),
    None,
}

impl<'a> ModePeriods<'a> {
    /// From the two flags (clap keeps them apart).
    pub fn of(periods: Option<&'a str>, frequencies: Option<&'a str>) -> ModePeriods<'a> {
        match (periods, frequencies) {
            (Some(p), _) => ModePeriods::Periods(p),
            (None, Some(f)) => ModePeriods::Frequencies(f),
            (None, None) => ModePeriods::None,
        }
    }

    /// The periods, per axis and mode.
    fn periods(&self) -> Result<Option<Vec<Vec<f64>>>, String> {
        match self {
            ModePeriods::Periods(p) => modes("shaper-period", p).map(Some),
            ModePeriods::Frequencies(f) => {
                let v = modes("shaper-frequency", f)?;
                v.into_iter()
                    .map(|axis| {
                        axis.into_iter()
                            .map(|x| {
                                crate::mode::reciprocal(x, false).map_err(|must| {
                                    format!(
                                        "--shaper-frequency {}: `{}` {must}",
                                        jm::text::shorten(f),
                                        crate::number(x)
                                    )
                                })
                            })
                            .collect()
                    })
                    .collect::<Result<_, _>>()
                    .map(Some)
            }
            ModePeriods::None => Ok(None),
        }
    }
}

/// Each of `n` axes' shaper from the flags --shaper, --shaper-period (or
/// --shaper-frequency), --shaper-zeta and --shaper-vtol (`jm calc`'s and
/// `jm online`'s).
pub fn shapers(
    n: usize,
    names: Option<&str>,
    periods: ModePeriods,
    zetas: Option<&str>,
    vtol: f64,
) -> Result<Vec<Option<Shaper>>, String> {
    let Some(names) = names else {
        match periods {
            ModePeriods::Frequencies(_) => return Err("--shaper-frequency needs --shaper".into()),
            ModePeriods::Periods(_) => {
                return Err("--shaper-period and --shaper-zeta need --shaper".into())
            }
            ModePeriods::None if zetas.is_some() => {
                return Err("--shaper-period and --shaper-zeta need --shaper".into())
            }
            ModePeriods::None => return Ok(vec![None; n]),
        }
    };
    let names: Vec<Vec<&str>> = names
        .split(',')
        .map(|a| a.split('+').map(str::trim).collect())
        .collect();
    let periods = periods
        .periods()?
        .ok_or("give --shaper-period with --shaper (or --shaper-frequency)")?;
    let zetas = match zetas {
        Some(z) => modes("shaper-zeta", z)?,
        None => names.iter().map(|a| vec![0.; a.len()]).collect(),
    };
    if names.len() != n || periods.len() != n || zetas.len() != n {
        return Err(format!(
            "--shaper, --shaper-period and --shaper-zeta need one entry per axis ({n})"
        ));
    }
    (0..n)
        .map(|i| shaper_of(i, &names[i], &periods[i], &zetas[i], vtol))
        .collect()
}

fn from_file(path: &str) -> Result<Job, String> {
    let text = crate::scan::read(path, jm::hirdls::MAX_CONFIG_BYTES)?;
    let text = text.strip_prefix('\u{FEFF}').unwrap_or(&text);
    // JSON by its extension, or (from stdin) by its first character.
    let json = path.ends_with(".json") || (path == "-" && text.trim_start().starts_with('{'));
    let f: JobFile = if json {
        serde_json::from_str(text)
            .map_err(|e| format!("{path}: {}", crate::config::short_quotes(&e.to_string())))?
    } else {
        toml::from_str(text).map_err(|e| crate::config::toml_error(path, text, &e))?
    };
    let profile: Profile = f.profile.parse().map_err(|e| format!("{path}: {e}"))?;
    let posicast = f
        .axis
        .iter()
        .enumerate()
        .map(|(i, a)| {
            a.posicast_period()
                .map_err(|e| format!("{path}: axis {i}: {e}"))
        })
        .collect::<Result<Vec<_>, _>>()?;
    let any_posicast = posicast.iter().any(Option::is_some);
    let p_limits = f
        .axis
        .iter()
        .enumerate()
        .map(|(i, a)| a.p_limits().map_err(|e| format!("{path}: axis {i}: {e}")))
        .collect::<Result<Vec<_>, _>>()?;
    let moves = f
        .axis
        .iter()
        .zip(&posicast)
        .zip(&p_limits)
        .map(|((a, period), &p_limits)| Move {
            p0: a.p0,
            v0: a.v0,
            pf: a.pf,
            vf: a.vf,
            af: a.af,
            v_max: a.v_max,
            a_max: a.a_max,
            cancel: if any_posicast {
                Cancel::Posicast(jm::Posicast::new(Mode::new(period.unwrap_or(0.), a.zeta)))
            } else {
                Cancel::None
            },
            a0: a.a0,
            j_max: a.j_max,
            p_limits,
        });
    let mut generator = Generator::new(profile, f.dt).target_time(f.tf).sync(f.sync);
    for (i, (mut m, a)) in moves.zip(&f.axis).enumerate() {
        let periods = a
            .shaper_periods()
            .map_err(|e| format!("{path}: axis {i}: {e}"))?;
        if let Some(names) = &a.shaper {
            if posicast[i].is_some() {
                let key = if a.period.is_some() {
                    "period"
                } else {
                    "frequency"
                };
                return Err(format!(
                    "{path}: axis {i}: give {key} (Posicast) or shaper, not both"
                ));
            }
            let names: Vec<&str> = names.split('+').map(str::trim).collect();
            let zetas = a
                .shaper_zeta
                .as_ref()
                .map_or_else(|| vec![0.; names.len()], OneOrMore::values);
            let vtol = f.shaper_vtol.unwrap_or(jm::shaper::DEFAULT_VTOL);
            if let Some(s) =
                shaper_of(i, &names, &periods, &zetas, vtol).map_err(|e| format!("{path}: {e}"))?
            {
                m = m.shaped(s);
            }
        }
        generator = generator.axis(m);
    }
    Ok(Job {
        generator,
        timing: f.time.map_or(Timing::Fastest, Timing::Fixed),
        from_state: f.axis.iter().any(|a| a.a0.is_some()),
        profile,
    })
}
