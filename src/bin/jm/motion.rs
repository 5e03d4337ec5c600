//! Plots of motions: `jm plot` (a trajectory's position, velocity,
//! acceleration and jerk, and with a mode the response and the residual)
//! and the sampling `jm figures` shares with it.

use crate::plot::{self, Curve, Figure, Impulse, Panel, Style, PALETTE};
use jm::sim::{Plant, Response};
use jm::{Plan, Trajectory};

/// The most points one plotted curve may have.
pub const MAX_POINTS: f64 = 1e6;

/// The samples a second a plot of `span` seconds takes: enough for 1,000
/// points across it and 40 a period of the mode, at least 50; an error
/// when even 50 a second would pass [`MAX_POINTS`].
pub fn rate(span: f64, period: Option<f64>) -> Result<f64, String> {
    if !(span * 50. <= MAX_POINTS) {
        return Err(format!(
            "the plot would span {} s, more than {} s at 50 points a second ({} points)",
            jm::text::fmt_g(span, 6),
            MAX_POINTS / 50.,
            MAX_POINTS
        ));
    }
    let want = (1000. / span).max(50.).max(period.map_or(0., |p| 40. / p));
    Ok(want.min(MAX_POINTS / span).max(50.))
}

/// One axis sampled for a plot: the motion (the plan, exact) and, with a
/// mode, the command the mode is driven by (the table) and the response.
pub struct Trace {
    pub t: Vec<f64>,
    pub p: Vec<f64>,
    pub v: Vec<f64>,
    pub a: Vec<f64>,
    pub j: Vec<f64>,
    /// The command y and the response x (with a mode).
    pub yx: Option<(Vec<f64>, Vec<f64>)>,
    /// Where the acceleration steps (the jerk is an impulse there): time
    /// and whether it steps up.
    pub steps: Vec<(f64, bool)>,
}

/// Samples axis `axis` of `traj` (planned as `plan`) from its start to
/// `t_end` at `rate` a second, driving `plant` if given. `start_step`:
/// whether a step of the acceleration at the start counts (not for a move
/// from a state, whose acceleration continues).
pub fn trace(
    traj: &Trajectory,
    plan: &Plan,
    axis: usize,
    plant: Option<Plant>,
    t_end: f64,
    rate: f64,
    start_step: bool,
) -> Result<Trace, String> {
    let t0 = traj.t_first();
    let (t, yx) = match plant {
        Some(plant) => {
            let r = Response::of(traj, axis, plant).ok_or_else(|| format!("no axis {axis}"))?;
            let tr = r.trace(t0, t_end, rate).map_err(|e| e.to_string())?;
            (
                tr.iter().map(|s| s.t).collect::<Vec<_>>(),
                Some((
                    tr.iter().map(|s| s.y).collect(),
                    tr.iter().map(|s| s.x).collect(),
                )),
            )
        }
        None => {
            let n = ((t_end - t0) * rate + 1e-9).floor() as usize;
            ((0..=n).map(|k| t0 + k as f64 / rate).collect(), None)
        }
    };
    let nan = jm::Pvaj {
        p: f64::NAN,
        v: f64::NAN,
        a: f64::NAN,
        j: f64::NAN,
    };
    let at = |s: f64| plan.eval_axis(axis, s).unwrap_or(nan);
    let s: Vec<jm::Pvaj> = t.iter().map(|&x| at(x)).collect();
    let a_max = s
        .iter()
        .map(|q| q.a.abs())
        .filter(|x| x.is_finite())
        .fold(0., f64::max);
    let tol = 1e-2 * a_max;
    let mut steps = Vec::new();
    // A jump of the acceleration between two samples that its jerk does
    // not account for, located by bisection.
    let step = |lo: f64, hi: f64, a_lo: f64, a_hi: f64| {
        let (mut l, mut h) = (lo, hi);
        let mid = 0.5 * (a_lo + a_hi);
        for _ in 0..50 {
            let m = 0.5 * (l + h);
            if (at(m).a - mid) * (a_hi - a_lo) < 0. {
                l = m;
            } else {
                h = m;
            }
        }
        (0.5 * (l + h), a_hi > a_lo)
    };
    if start_step {
        let before = at(t0 - 1e-9 * (1. + t0.abs()));
        if (s[0].a - before.a).abs() > tol {
            steps.push((t0, s[0].a > before.a));
        }
    }
    for k in 1..t.len() {
        let (q0, q1) = (&s[k - 1], &s[k]);
        let smooth = 0.5 * (q0.j + q1.j) * (t[k] - t[k - 1]);
        if (q1.a - q0.a - smooth).abs() > tol {
            steps.push(step(t[k - 1], t[k], q0.a, q1.a));
        }
    }
    Ok(Trace {
        p: s.iter().map(|q| q.p).collect(),
        v: s.iter().map(|q| q.v).collect(),
        a: s.iter().map(|q| q.a).collect(),
        j: s.iter().map(|q| q.j).collect(),
        t,
        yx,
        steps,
    })
}

/// Points `(t, y)`.
pub fn points(t: &[f64], y: &[f64]) -> Vec<(f64, f64)> {
    t.iter().copied().zip(y.iter().copied()).collect()
}

/// The residual panel: `x - y` in real units, at `magnify` times the
/// scale of the position panel `pos` (same height), or (None) the largest
/// 1-2-5 magnification it fits at, the magnification stated in the panel.
/// `true` with it when the residual does not fit (a `magnify` too large).
pub fn residual_panel(
    y_label: String,
    pos: &Panel,
    curves: Vec<Curve>,
    magnify: Option<f64>,
) -> (Panel, f64, bool) {
    let (plo, phi) = plot::data_range(&pos.curves, plot::Scale::Linear);
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for &(_, v) in curves.iter().flat_map(|c| &c.points) {
        if v.is_finite() {
            lo = lo.min(v);
            hi = hi.max(v);
        }
    }
    if !(lo <= hi) {
        (lo, hi) = (0., 0.);
    }
    let need = 1.12 * (hi - lo);
    let fit = plot::round_down_125((phi - plo) / need).unwrap_or(1.);
    let m = magnify.unwrap_or(fit);
    let span = (phi - plo) / m;
    let mid = 0.5 * (lo + hi);
    let clipped = hi - lo > span;
    let mut p = Panel::new(y_label, curves);
    p.range = Some((mid - span / 2., mid + span / 2.));
    p.note = Some(if m == 1. {
        "at the position panel's scale".into()
    } else {
        format!(
            "drawn at {}× the position panel's scale",
            jm::text::fmt_g(m, 6)
        )
    });
    (p, m, clipped)
}

/// What `jm plot` draws.
pub struct Request<'a> {
    pub traj: &'a Trajectory,
    pub plan: &'a Plan,
    pub profile: jm::Profile,
    /// The mode, its period and how it was given.
    pub mode: Option<crate::Driven>,
    pub magnify: Option<f64>,
    pub units: &'a str,
    /// Whether the move starts from a given acceleration (`--a0`).
    pub from_state: bool,
}

/// `jm plot`'s figure: position (with the response, dashed, for a mode),
/// velocity, acceleration and jerk of every axis (the jerk's impulses as
/// arrows where the acceleration steps), and for a mode the residual.
/// `true` with it when the residual is clipped at the asked magnification.
pub fn figure(r: &Request) -> Result<(Figure, bool), String> {
    let t = r.traj;
    let u = r.units;
    let end = t.t_first() + t.duration();
    let after = match r.mode {
        Some(m) => 3. * m.plant.period(),
        None => 0.1 * t.duration().max(t.dt()),
    };
    let t_end = end + after;
    // What to change: the mode's three periods after the end, or the move.
    let fix = match r.mode.map(|m| m.given) {
        Some(crate::mode::Given::Period(_)) => "use a shorter --period",
        Some(crate::mode::Given::Frequency(_)) => "use a higher --frequency",
        None => "plot a shorter move",
    };
    let rate = rate(t_end - t.t_first(), r.mode.map(|m| m.plant.period()))
        .map_err(|e| format!("{e}: {fix}"))?;
    let n = t.axes().len();
    let name = |i: usize, single: &str| {
        if n == 1 {
            single.to_string()
        } else {
            format!("axis {i}")
        }
    };
    let mut pos = Panel::new(format!("position [{u}]"), vec![]);
    let mut vel = Panel::new(format!("velocity [{u}/s]"), vec![]);
    let mut acc = Panel::new(format!("acceleration [{u}/s²]"), vec![]);
    let mut jerk = Panel::new(format!("jerk [{u}/s³]"), vec![]);
    let mut res = Vec::new();
    for i in 0..n {
        let c = PALETTE[i % PALETTE.len()];
        let tr = trace(
            t,
            r.plan,
            i,
            r.mode.map(|m| m.plant),
            t_end,
            rate,
            !r.from_state,
        )?;
        match &tr.yx {
            Some((y, x)) => {
                let (ly, lx) = if n == 1 {
                    ("command y".to_string(), "response x".to_string())
                } else {
                    (format!("axis {i}"), String::new())
                };
                pos.curves.push(Curve::new(ly, points(&tr.t, y), c));
                pos.curves
                    .push(Curve::new(lx, points(&tr.t, x), c).styled(Style::Dashed));
                let d: Vec<f64> = x.iter().zip(y).map(|(x, y)| x - y).collect();
                res.push(Curve::new(name(i, ""), points(&tr.t, &d), c));
            }
            None => pos
                .curves
                .push(Curve::new(name(i, ""), points(&tr.t, &tr.p), c)),
        }
        vel.curves
            .push(Curve::new(name(i, ""), points(&tr.t, &tr.v), c));
        acc.curves
            .push(Curve::new(name(i, ""), points(&tr.t, &tr.a), c));
        jerk.curves
            .push(Curve::new(name(i, ""), points(&tr.t, &tr.j), c));
        jerk.impulses
            .extend(tr.steps.iter().map(|&(x, up)| Impulse { x, up, color: c }));
    }
    if n > 1 && r.mode.is_some() {
        pos.keys = vec![
            ("command y".into(), (0, 0, 0), Style::Solid),
            ("response x".into(), (0, 0, 0), Style::Dashed),
        ];
    }
    if !jerk.impulses.is_empty() {
        jerk.impulse_key = Some("acceleration step: jerk impulse".into());
        // Between its impulses the jerk is 0 (TylerA, TylerAC): its axis
        // has no other value to show than 0.
        let finite = jerk
            .curves
            .iter()
            .flat_map(|c| &c.points)
            .any(|&(_, j)| j.is_finite() && j != 0.);
        if !finite {
            jerk.ticks = Some(vec![0.]);
        }
    }
    let g = |x: f64| jm::text::fmt_g(x, 6);
    let mut title = format!(
        "{}: T = {} s, dt = {} s",
        r.profile.name(),
        g(t.duration()),
        g(t.dt())
    );
    let mut clipped = false;
    let mut panels = vec![];
    let residual = match r.mode {
        Some(m) => {
            let zeta = jm::text::fmt_g(m.plant.zeta(), 4);
            title += &match m.given.frequency() {
                Some(f) => format!(
                    "; mode f = {} Hz (P = {} s), zeta = {zeta}",
                    g(f),
                    g(m.period)
                ),
                None => format!("; mode P = {} s, zeta = {zeta}", g(m.period)),
            };
            let (p, _, c) = residual_panel(format!("residual x − y [{u}]"), &pos, res, r.magnify);
            clipped = c;
            Some(p)
        }
        None => None,
    };
    panels.extend([pos, vel, acc, jerk]);
    panels.extend(residual);
    Ok((
        Figure {
            title,
            x_label: "time [s]".into(),
            top_axis: None,
            x_range: None,
            panels,
            marks: vec![(end, (0, 0, 0))],
        },
        clipped,
    ))
}
