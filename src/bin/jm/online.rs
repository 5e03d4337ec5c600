//! `jm online`: a file of targets replayed through the online planner
//! (`jm::plan::Online`) one control cycle at a time, each cycle's command
//! fed back as the next cycle's state, and the commanded states printed as
//! CSV or JSON.
//!
//! The target file (`examples/retarget.csv`) is CSV with a header row: `t`
//! first, then `pf_K` for every axis `K` from 0, and optionally `vf_K` and
//! `af_K` (the target's velocity and acceleration, default 0), in any order
//! (`pf0` for `pf_0` is accepted too). Each row is a target from its time
//! `t` on (strictly increasing); blank lines and lines starting with `#`
//! are skipped.
//!
//! ```text
//! t,pf_0
//! 0,1
//! 2,1.5
//! ```
//!
//! Cycle `k` is at `t_first + k*dt` (`t_first` the first row's time). Its
//! target is the last row whose time is not after it (to a millionth of a
//! cycle), moved on from that row's time at the row's velocity and
//! acceleration as the memo's moving target is. The run ends at the first
//! cycle, once the last row is in force, at which every axis's plan (and a
//! shaped axis's shaper after it) has finished, so that the axes are on
//! the last target; or after `--duration`.

use crate::job;
use jm::plan::{Limits, Online, State};
use jm::problem::MAX_AXES;
use jm::shaper::Mode;
use jm::{Cancel, Entry, Profile};
use serde::Serialize;
use std::io::Write;
use std::process::ExitCode;

/// The most cycles `jm online` runs (as many as `jm scan sample`'s
/// samples).
pub const MAX_CYCLES: u64 = 100_000_000;

/// A row's time within this fraction of a cycle after a cycle's time is
/// in force from that cycle: `k*dt` rounds, and a row written at `1.5`
/// with `dt = 0.1` is meant for cycle 15.
const CYCLE_TOL: f64 = 1e-6;

/// The arguments of `jm online`.
#[derive(clap::Args)]
pub struct OnlineArgs {
    /// The targets: CSV with a header `t,pf_0[,pf_1...]` and optional `vf_K`, `af_K` columns ("-": stdin; format: examples/retarget.csv).
    targets: String,
    /// Profile: TylerA, TylerB, TylerC, SvH3, SvH4 or TylerAC (TylerA accelerated as TylerC).
    #[arg(long, value_enum, ignore_case = true, hide_possible_values = true)]
    profile: crate::values::ProfileArg,
    /// The control period: one cycle, one row of output.
    #[arg(long, allow_hyphen_values = true)]
    dt: f64,
    /// Velocity limits, one per axis (comma-separated).
    #[arg(long, allow_hyphen_values = true)]
    v_max: String,
    /// Acceleration limits.
    #[arg(long, allow_hyphen_values = true)]
    a_max: String,
    /// Start positions (default: the first row's pf).
    #[arg(long, allow_hyphen_values = true)]
    p0: Option<String>,
    /// Start velocities (default 0).
    #[arg(long, allow_hyphen_values = true)]
    v0: Option<String>,
    /// Start accelerations (default 0).
    #[arg(long, allow_hyphen_values = true)]
    a0: Option<String>,
    /// Posicast periods (0: none for that axis).
    #[arg(long, allow_hyphen_values = true)]
    posicast_period: Option<String>,
    /// Or their frequencies (1/period; 0: none for that axis).
    #[arg(long, allow_hyphen_values = true, conflicts_with = "posicast_period")]
    posicast_frequency: Option<String>,
    /// Posicast damping ratios (default 0).
    #[arg(long, allow_hyphen_values = true)]
    posicast_zeta: Option<String>,
    /// Input shapers, one per axis, as for `jm calc` (`none` for an axis without; `zv+zvd` for two modes).
    #[arg(long, conflicts_with_all = ["posicast_period", "posicast_frequency"], value_parser = crate::values::SHAPERS, hide_possible_values = true)]
    shaper: Option<String>,
    /// The shaped modes' undamped periods, in the form of --shaper (`1,1+0.4`).
    #[arg(long, allow_hyphen_values = true)]
    shaper_period: Option<String>,
    /// Or their undamped frequencies (1/period: `50,50+120`).
    #[arg(long, allow_hyphen_values = true, conflicts_with = "shaper_period")]
    shaper_frequency: Option<String>,
    /// Their damping ratios, in the same form (default 0).
    #[arg(long, allow_hyphen_values = true)]
    shaper_zeta: Option<String>,
    /// The EI family's tolerated vibration (default 0.05).
    #[arg(long, default_value_t = jm::shaper::DEFAULT_VTOL, allow_hyphen_values = true)]
    shaper_vtol: f64,
    /// Run this long from the first row's time (default: until the axes are on the last target).
    #[arg(long, allow_hyphen_values = true)]
    duration: Option<f64>,
    /// Print JSON (the columns of the CSV as arrays).
    #[arg(long)]
    json: bool,
}

/// What a column of the target file holds.
#[derive(Clone, Copy, PartialEq, Debug)]
enum Col {
    T,
    Pf(usize),
    Vf(usize),
    Af(usize),
}

impl Col {
    fn name(self) -> String {
        match self {
            Col::T => "t".into(),
            Col::Pf(k) => format!("pf_{k}"),
            Col::Vf(k) => format!("vf_{k}"),
            Col::Af(k) => format!("af_{k}"),
        }
    }
}

/// A header cell as a column: `t`, or `pf_K`, `vf_K`, `af_K` (`pf0` too)
/// with `K` a plain decimal; `None` for anything else. An axis index past
/// the last axis is `Err` with it.
fn column(cell: &str) -> Result<Option<Col>, usize> {
    if cell == "t" {
        return Ok(Some(Col::T));
    }
    let Some((kind, rest)) = ["pf", "vf", "af"]
        .iter()
        .find_map(|k| cell.strip_prefix(k).map(|r| (*k, r)))
    else {
        return Ok(None);
    };
    let digits = rest.strip_prefix('_').unwrap_or(rest);
    let plain = !digits.is_empty()
        && digits.bytes().all(|b| b.is_ascii_digit())
        && (digits == "0" || !digits.starts_with('0'));
    let Some(k) = digits.parse::<usize>().ok().filter(|_| plain) else {
        return Ok(None);
    };
    if k >= MAX_AXES {
        return Err(k);
    }
    Ok(Some(match kind {
        "pf" => Col::Pf(k),
        "vf" => Col::Vf(k),
        _ => Col::Af(k),
    }))
}

/// The targets read from a file: per row its time and each axis's target
/// state, with the file's line of each row (for messages).
struct Targets {
    name: String,
    n: usize,
    cols: Vec<Col>,
    /// The rows' cells, `cols.len()` a row, in the file's order.
    cells: Vec<f64>,
    lines: Vec<u32>,
}

impl Targets {
    fn len(&self) -> usize {
        self.lines.len()
    }

    fn t(&self, j: usize) -> f64 {
        self.cells[j * self.cols.len()]
    }

    /// Row `j`'s target state of every axis, into `out`.
    fn states(&self, j: usize, out: &mut [State]) {
        out[..self.n].fill(State::default());
        let w = self.cols.len();
        for (c, &x) in self.cols.iter().zip(&self.cells[j * w..(j + 1) * w]) {
            match *c {
                Col::T => {}
                Col::Pf(k) => out[k].p = x,
                Col::Vf(k) => out[k].v = x,
                Col::Af(k) => out[k].a = x,
            }
        }
    }

    /// `name line L` for row `j`.
    fn at(&self, j: usize) -> String {
        format!("{} line {}", self.name, self.lines[j])
    }
}

/// Parses a target file (`name` for messages).
fn parse(name: &str, text: &str) -> Result<Targets, String> {
    let text = text.strip_prefix('\u{FEFF}').unwrap_or(text);
    let mut rows = text
        .lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.trim()))
        .filter(|(_, l)| !l.is_empty() && !l.starts_with('#'));
    let expect = "give a header row first, `t,pf_0[,pf_1...]` with optional `vf_K`, `af_K` columns";
    let Some((hl, header)) = rows.next() else {
        return Err(format!("{name}: no targets: {expect}"));
    };
    let mut cols: Vec<Col> = Vec::new();
    for (c, cell) in header.split(',').map(str::trim).enumerate() {
        let at = format!("{name} line {hl}, column {}", c + 1);
        let col = match column(cell) {
            Ok(Some(col)) => col,
            Err(_) => {
                return Err(format!(
                    "{at}: `{}`: at most {MAX_AXES} axes (0 to {})",
                    jm::text::shorten(cell),
                    MAX_AXES - 1
                ))
            }
            Ok(None) if c == 0 && cell.parse::<f64>().is_ok() => {
                return Err(format!("{name} line {hl}: {expect}"))
            }
            Ok(None) => {
                return Err(format!(
                    "{at}: `{}` is not a column of targets (t, pf_K, vf_K or af_K)",
                    jm::text::shorten(cell)
                ))
            }
        };
        if (c == 0) != (col == Col::T) {
            return Err(format!("{at}: the first column is `t`, and only the first"));
        }
        if cols.contains(&col) {
            return Err(format!("{at}: `{}` is given twice", col.name()));
        }
        cols.push(col);
    }
    let n = cols
        .iter()
        .map(|c| match *c {
            Col::T => 0,
            Col::Pf(k) | Col::Vf(k) | Col::Af(k) => k + 1,
        })
        .max()
        .unwrap_or(0);
    if n == 0 {
        return Err(format!("{name} line {hl}: no `pf_0` column: {expect}"));
    }
    if let Some(k) = (0..n).find(|k| !cols.contains(&Col::Pf(*k))) {
        return Err(format!(
            "{name} line {hl}: no `pf_{k}` column: every axis up to {} needs one",
            n - 1
        ));
    }
    let w = cols.len();
    let mut cells = Vec::new();
    let mut lines = Vec::new();
    let most = text.lines().count();
    if cells.try_reserve_exact(most * w).is_err() || lines.try_reserve_exact(most).is_err() {
        return Err(format!("{name}: has more rows than memory holds"));
    }
    for (line, row) in rows {
        let values: Vec<&str> = row.split(',').map(str::trim).collect();
        if values.len() != w {
            return Err(format!(
                "{name} line {line}: {} columns, the header has {w}",
                values.len()
            ));
        }
        for (c, cell) in values.iter().enumerate() {
            let x = cell
                .parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| {
                    format!(
                        "{name} line {line}, column {} ({}): {:?} is not a finite number",
                        c + 1,
                        cols[c].name(),
                        jm::text::shorten(cell)
                    )
                })?;
            if c == 0 {
                if let Some(&before) = cells.len().checked_sub(w).map(|i| &cells[i]) {
                    if !(x > before) {
                        return Err(format!(
                            "{name} line {line}, column 1 (t): {} is not after the previous row's {}",
                            crate::number(x),
                            crate::number(before)
                        ));
                    }
                }
            }
            cells.push(x);
        }
        // A file of at most 16 MiB has fewer lines than u32 counts.
        lines.push(line as u32);
    }
    if lines.is_empty() {
        return Err(format!(
            "{name}: no targets: the header has no rows after it"
        ));
    }
    Ok(Targets {
        name: name.to_string(),
        n,
        cols,
        cells,
        lines,
    })
}

/// A state moved on by `t` at its velocity and acceleration (the memo's
/// moving target, `t` later).
fn moved(s: State, t: f64) -> State {
    State {
        p: s.p + s.v * t + 0.5 * s.a * t * t,
        v: s.v + s.a * t,
        a: s.a,
    }
}

/// Everything a replay needs besides the targets.
struct Setup {
    online: Online,
    dt: f64,
    /// The error codes' entry point (the one `jm calc` would use).
    entry: Entry,
    start: [State; MAX_AXES],
    /// The longest shaper: how long after its reference a command settles.
    span: f64,
    /// Each row's cycle.
    cycles: Vec<u64>,
    /// The last cycle, when `--duration` gives it.
    last: Option<u64>,
}

/// Why a replay stopped early: bad input (exit 2), a request that cannot
/// be met (exit 1, the message on stderr), or the output failing.
enum Stop {
    Invalid(String),
    Refused(String),
    Output(String),
}

/// What a whole replay gives besides its rows.
struct Summary {
    rows: u64,
    replans: u64,
}

/// A count of cycles `x` (a whole number up to a millionth), checked
/// against [`MAX_CYCLES`].
fn whole_cycles(x: f64, what: impl FnOnce() -> String) -> Result<u64, String> {
    let k = (x - CYCLE_TOL).ceil().max(0.);
    if !(k < MAX_CYCLES as f64) {
        return Err(format!(
            "{}: more than 10^8 cycles of --dt (give a larger --dt)",
            what()
        ));
    }
    Ok(k as u64)
}

impl OnlineArgs {
    /// Per-axis values of `--name`, one per target axis.
    fn per_axis(
        &self,
        name: &str,
        s: &Option<String>,
        n: usize,
    ) -> Result<Option<Vec<f64>>, String> {
        let v = job::list_of(name, s, None)?;
        if let Some(v) = &v {
            if v.len() != n {
                let axes = if n == 1 { "axis" } else { "axes" };
                return Err(format!(
                    "--{name} has {} values, the targets have {n} {axes} (pf_K columns): give one per axis",
                    v.len()
                ));
            }
        }
        Ok(v)
    }

    /// The planner, the start and the cycles for `tg`.
    fn setup(&self, tg: &Targets) -> Result<Setup, String> {
        let n = tg.n;
        let profile: Profile = self.profile.into();
        let v_max = self.per_axis("v-max", &Some(self.v_max.clone()), n)?;
        let a_max = self.per_axis("a-max", &Some(self.a_max.clone()), n)?;
        let (v_max, a_max) = (v_max.unwrap_or_default(), a_max.unwrap_or_default());
        let limits: Vec<Limits> = (0..n)
            .map(|i| Limits {
                v_max: v_max[i],
                a_max: a_max[i],
            })
            .collect();
        let cancel = self.cancel(n)?;
        let entry = if cancel.iter().any(|c| c.shaper().is_some()) {
            Entry::Shaped
        } else if cancel.iter().any(|c| c.posicast().is_some()) {
            Entry::Posicast
        } else {
            Entry::Calc
        };
        let span = cancel
            .iter()
            .map(|c| match c {
                Cancel::Shaper(s) => s.duration(),
                Cancel::Posicast(p) if p.mode.period > 0. => 0.5 * p.mode.period,
                _ => 0.,
            })
            .fold(0., f64::max);
        let online = Online::with_cancel(profile, self.dt, &limits, &cancel)
            .map_err(|e| format!("{}: {e}", e.code(entry).c_name()))?;
        let mut first = [State::default(); MAX_AXES];
        tg.states(0, &mut first);
        let p0 = self.per_axis("p0", &self.p0, n)?;
        let v0 = self.per_axis("v0", &self.v0, n)?;
        let a0 = self.per_axis("a0", &self.a0, n)?;
        let mut start = [State::default(); MAX_AXES];
        for (i, s) in start[..n].iter_mut().enumerate() {
            *s = State {
                p: p0.as_ref().map_or(first[i].p, |p| p[i]),
                v: v0.as_ref().map_or(0., |v| v[i]),
                a: a0.as_ref().map_or(0., |a| a[i]),
            };
        }
        let dt = self.dt;
        let t0 = tg.t(0);
        let cycles = (0..tg.len())
            .map(|j| {
                whole_cycles((tg.t(j) - t0) / dt, || {
                    format!("{}: t = {}", tg.at(j), crate::number(tg.t(j)))
                })
            })
            .collect::<Result<Vec<_>, _>>()?;
        let last = match self.duration {
            None => None,
            Some(d) if d.is_finite() && d >= 0. => {
                // The cycles at or before d, to a millionth of a cycle.
                let k = (d / dt + CYCLE_TOL).floor();
                if !(k < MAX_CYCLES as f64) {
                    return Err(format!(
                        "--duration {}: more than 10^8 cycles of --dt",
                        crate::number(d)
                    ));
                }
                Some(k as u64)
            }
            Some(d) => {
                return Err(format!(
                    "--duration {}: must be finite and not negative",
                    crate::number(d)
                ))
            }
        };
        Ok(Setup {
            online,
            dt,
            entry,
            start,
            span,
            cycles,
            last,
        })
    }

    /// Each axis's way of cancelling a mode, as `jm calc` reads it.
    fn cancel(&self, n: usize) -> Result<Vec<Cancel>, String> {
        let periods = match &self.posicast_frequency {
            Some(f) => self
                .per_axis("posicast-frequency", &self.posicast_frequency, n)?
                .map(|v| job::posicast_reciprocals(f, v))
                .transpose()?,
            None => self.per_axis("posicast-period", &self.posicast_period, n)?,
        };
        if let Some(periods) = periods {
            let zetas = self
                .per_axis("posicast-zeta", &self.posicast_zeta, n)?
                .unwrap_or_else(|| vec![0.; n]);
            return Ok(periods
                .iter()
                .zip(&zetas)
                .map(|(&p, &z)| Cancel::Posicast(jm::Posicast::new(Mode::new(p, z))))
                .collect());
        }
        if self.posicast_zeta.is_some() {
            return Err("--posicast-zeta needs --posicast-period (or --posicast-frequency)".into());
        }
        let shapers = job::shapers(
            n,
            self.shaper.as_deref(),
            job::ModePeriods::of(
                self.shaper_period.as_deref(),
                self.shaper_frequency.as_deref(),
            ),
            self.shaper_zeta.as_deref(),
            self.shaper_vtol,
        )?;
        Ok(shapers
            .into_iter()
            .map(|s| s.map_or(Cancel::None, Cancel::Shaper))
            .collect())
    }
}

/// One cycle of a replay: its time, the axes' state (the command of the
/// cycle before, or the start), whether the planner re-planned at it, and
/// how long each axis's plan in force carries on the region its previous
/// plan was in ([`Online::carried`]).
struct Cycle<'a> {
    t: f64,
    state: &'a [State],
    replanned: bool,
    carried: &'a [f64],
}

/// Runs the planner over the targets, calling `each` with every cycle.
/// Deterministic: every replay of the same setup gives the same rows.
fn replay(
    s: &Setup,
    tg: &Targets,
    mut each: impl FnMut(Cycle) -> Result<(), Stop>,
) -> Result<Summary, Stop> {
    let (n, dt) = (tg.n, s.dt);
    let mut online = s.online.clone();
    let t0 = tg.t(0);
    let last_row = tg.len() - 1;
    let mut state = s.start;
    let mut row = [State::default(); MAX_AXES];
    let mut target = [State::default(); MAX_AXES];
    let mut j = 0;
    tg.states(0, &mut row);
    let mut bound: Option<u64> = None;
    let mut k: u64 = 0;
    loop {
        if j < last_row && s.cycles[j + 1] <= k {
            while j < last_row && s.cycles[j + 1] <= k {
                j += 1;
            }
            tg.states(j, &mut row);
        }
        let now = t0 + k as f64 * dt;
        let since = now - tg.t(j);
        for i in 0..n {
            target[i] = moved(row[i], since);
        }
        let before = online.replans();
        let mut command = [State::default(); MAX_AXES];
        let given = online.update(&state[..n], &target[..n]).map_err(|e| {
            let msg = format!(
                "{}, the target at t = {}: {}: {e}",
                tg.at(j),
                crate::number(now),
                e.code(s.entry).c_name()
            );
            if e.is_invalid_input() {
                Stop::Invalid(msg)
            } else {
                Stop::Refused(msg)
            }
        })?;
        command[..n].copy_from_slice(given);
        let replanned = online.replans() > before;
        if let Some(x) = state[..n]
            .iter()
            .flat_map(|s| [s.p, s.v, s.a])
            .find(|x| !x.is_finite())
        {
            return Err(Stop::Refused(format!(
                "the state at t = {} is {x}: no such motion",
                crate::number(now)
            )));
        }
        let mut carried = [0.; MAX_AXES];
        for (i, c) in carried.iter_mut().enumerate().take(n) {
            *c = online.carried(i);
        }
        each(Cycle {
            t: now,
            state: &state[..n],
            replanned,
            carried: &carried[..n],
        })?;
        let done = match s.last {
            Some(last) => k >= last,
            None if j == last_row => {
                // The state printed is the command one cycle before the
                // planner's: so many steps into the current plan.
                let on = (online.time() / dt).round() - 1.;
                let left = (online.duration() + s.span) / dt - on;
                if left <= CYCLE_TOL {
                    true
                } else {
                    let b = *bound.get_or_insert_with(|| k.saturating_add(left.ceil() as u64 + 2));
                    if b >= MAX_CYCLES {
                        return Err(Stop::Invalid(
                            "the last plan arrives after more than 10^8 cycles of --dt \
                             (give a larger --dt, or --duration to stop sooner)"
                                .into(),
                        ));
                    }
                    if k >= b {
                        return Err(Stop::Refused(format!(
                            "the axes are not on the last target by t = {} (give --duration to run longer)",
                            crate::number(now)
                        )));
                    }
                    false
                }
            }
            None => false,
        };
        if done {
            break;
        }
        state = command;
        k += 1;
    }
    Ok(Summary {
        rows: k + 1,
        replans: online.replans(),
    })
}

/// What `jm online --json` prints: the CSV's columns as arrays, each
/// written as the replay gives it (no copy).
#[derive(Serialize)]
struct OnlineDoc<'a> {
    dt: serde_json::Value,
    t_first: serde_json::Value,
    cycles: u64,
    replans: u64,
    t: Series<'a>,
    replanned: Series<'a>,
    axes: Vec<AxisSeries<'a>>,
}

/// One axis of [`OnlineDoc`].
#[derive(Serialize)]
struct AxisSeries<'a> {
    p: Series<'a>,
    v: Series<'a>,
    a: Series<'a>,
    carried: Series<'a>,
}

/// One column of the replay.
#[derive(Clone, Copy)]
enum What {
    T,
    Replanned,
    P(usize),
    V(usize),
    A(usize),
    Carried(usize),
}

/// A column of the replay as a JSON array, replayed as it is written.
struct Series<'a> {
    setup: &'a Setup,
    targets: &'a Targets,
    rows: u64,
    what: What,
}

impl Serialize for Series<'_> {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::{Error, SerializeSeq};
        let mut seq = s.serialize_seq(usize::try_from(self.rows).ok())?;
        let mut failed = None;
        let r = replay(self.setup, self.targets, |c| {
            let r = match self.what {
                What::T => seq.serialize_element(&c.t),
                What::Replanned => seq.serialize_element(&c.replanned),
                What::P(i) => seq.serialize_element(&c.state[i].p),
                What::V(i) => seq.serialize_element(&c.state[i].v),
                What::A(i) => seq.serialize_element(&c.state[i].a),
                What::Carried(i) => seq.serialize_element(&c.carried[i]),
            };
            r.map_err(|e| {
                failed = Some(e);
                Stop::Output(String::new())
            })
        });
        if let Some(e) = failed {
            return Err(e);
        }
        match r {
            Ok(_) => seq.end(),
            Err(Stop::Invalid(m) | Stop::Refused(m) | Stop::Output(m)) => Err(S::Error::custom(m)),
        }
    }
}

/// `jm online`: the replay, checked whole first (so that bad input is an
/// error before any output), then printed.
pub fn run(a: &OnlineArgs, out: &mut impl Write) -> Result<ExitCode, String> {
    let name = if a.targets == "-" {
        "stdin"
    } else {
        &a.targets
    };
    let text = crate::scan::read(&a.targets, jm::hirdls::MAX_TABLE_BYTES)?;
    let tg = parse(name, &text)?;
    drop(text);
    let setup = a.setup(&tg)?;
    let fail = |stop: Stop| match stop {
        Stop::Invalid(m) | Stop::Output(m) => Err(m),
        Stop::Refused(m) => {
            crate::warn(&m);
            Ok(ExitCode::from(crate::REFUSED))
        }
    };
    let summary = match replay(&setup, &tg, |_| Ok(())) {
        Ok(s) => s,
        Err(stop) => return fail(stop),
    };
    if a.json {
        let series = |what| Series {
            setup: &setup,
            targets: &tg,
            rows: summary.rows,
            what,
        };
        let doc = OnlineDoc {
            dt: jm::json::num("dt", setup.dt)?,
            t_first: jm::json::num("t_first", tg.t(0))?,
            cycles: summary.rows,
            replans: summary.replans,
            t: series(What::T),
            replanned: series(What::Replanned),
            axes: (0..tg.n)
                .map(|i| AxisSeries {
                    p: series(What::P(i)),
                    v: series(What::V(i)),
                    a: series(What::A(i)),
                    carried: series(What::Carried(i)),
                })
                .collect(),
        };
        jm::json::write(out, &doc)?;
        return Ok(ExitCode::SUCCESS);
    }
    let mut w = std::io::BufWriter::new(out);
    let io = |e: std::io::Error| Stop::Output(e.to_string());
    let header = (|| {
        write!(w, "t")?;
        for i in 0..tg.n {
            write!(w, ",p_{i},v_{i},a_{i}")?;
        }
        write!(w, ",replanned")?;
        for i in 0..tg.n {
            write!(w, ",carried_{i}")?;
        }
        writeln!(w)
    })();
    if let Err(e) = header {
        return Err(e.to_string());
    }
    let r = replay(&setup, &tg, |c| {
        write!(w, "{}", c.t).map_err(io)?;
        for s in c.state {
            write!(w, ",{},{},{}", s.p, s.v, s.a).map_err(io)?;
        }
        write!(w, ",{}", u8::from(c.replanned)).map_err(io)?;
        for x in c.carried {
            write!(w, ",{x}").map_err(io)?;
        }
        writeln!(w).map_err(io)
    });
    if let Err(stop) = r {
        return fail(stop);
    }
    w.flush().map_err(crate::io)?;
    Ok(ExitCode::SUCCESS)
}
