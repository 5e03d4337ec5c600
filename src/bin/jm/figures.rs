//! `jm figures`: the scenarios of the memo's Figures 7, 9 and 12–14,
//! simulated exactly, as plots and one table of T and residuals.
//!
//! The memo does not give every parameter, and it says itself that
//! "vibration levels depend on the exact timing of the trajectories". These
//! are the ones under which each of its claims holds (docs/figures.md, "The memo's
//! figures"): dt = 1 ms throughout (at dt = 0.02 SvH3 rings more than
//! TylerB in Fig. 7, and at dt = 0.1 TylerA's 2.0 s pulses cancel a 1 s
//! mode); the flyback on an undamped P = 1.36 s mode (at P = 1 s TylerB's
//! pulses last whole periods and cancel it); Fig. 14 undamped, where
//! Posicast cancels exactly and only the constant offset is left.

use crate::motion;
use crate::plot::{Curve, Figure, Panel, Style, PALETTE};
use jm::sim::{Plant, Residuals, Response};
use jm::{Generator, Move, Profile, Timing, Trajectory};

/// One curve of a scenario.
pub struct Case {
    pub label: &'static str,
    pub traj: Trajectory,
    /// The move as given (for the start/end steps).
    pub mv: Move,
}

/// One figure's scenario.
pub struct Scenario {
    pub stem: &'static str,
    pub title: &'static str,
    pub plant: Plant,
    pub cases: Vec<Case>,
}

/// A row of the figures table.
pub struct Row {
    pub figure: &'static str,
    pub curve: &'static str,
    pub duration: f64,
    pub ringing: f64,
    pub peak_after: f64,
    /// Where x - y settles without the ringing (Fig. 14's offset).
    pub offset: f64,
    /// Table start minus p0 (the damped-Posicast step at the start).
    pub start_step: f64,
    /// Table end minus the target pfp (the step at the end).
    pub end_step: f64,
}

/// One curve: `mv` with profile `p` at step [`DT`], the targets at `tf`.
fn case(
    label: &'static str,
    p: Profile,
    tf: f64,
    mv: Move,
    timing: Timing,
) -> Result<Case, String> {
    let traj = Generator::new(p, DT)
        .target_time(tf)
        .axis(mv.clone())
        .generate(timing)
        .map_err(|e| format!("{label}: {e}"))?;
    Ok(Case { label, traj, mv })
}

/// The fastest motion of `mv` with `p` (a fixed target).
fn fastest(label: &'static str, p: Profile, mv: Move) -> Result<Case, String> {
    case(label, p, 0., mv, Timing::Fastest)
}

/// The fastest motion of `mv` with each of `profiles`, labelled by name.
fn fastest_each(profiles: &[Profile], mv: Move) -> Result<Vec<Case>, String> {
    profiles
        .iter()
        .map(|&p| fastest(p.name(), p, mv.clone()))
        .collect()
}

/// The step of every scenario: 1 ms (a servo rate of 1 kHz).
const DT: f64 = 0.001;

/// The flyback's mode period (the memo does not give it): the first
/// period from 0.6 s up, in 0.01 s, at which its claims hold (TylerB about
/// +-5 arcsec, SvH3 about half of that, Posicast exact and the fastest).
const FLY_P: f64 = 1.36;

/// The figures' titles.
const FIG07: &str = "Fig. 7: 1-degree steps (P = 1 s, Qd = 0.05, dt = 1 ms)";
const FIG09: &str = "Fig. 9: six-period TylerA (T = 6P) (P = 1 s, Qd = 0.05)";
const FIG12: &str = "Fig. 12: TylerA + Posicast, undamped (P = 1 s)";
const FIG13: &str = "Fig. 13: flyback 0.6 deg from v = 0.05, undamped (P = 1.36 s)";
const FIG14: &str = "Fig. 14: accelerated target af = 0.015, undamped (P = 1 s)";

/// A scenario: its stem (`fig07`, ...), title, plant and curves.
fn scenario(
    (stem, title): (&'static str, &'static str),
    plant: Plant,
    cases: Vec<Case>,
) -> Scenario {
    Scenario {
        stem,
        title,
        plant,
        cases,
    }
}

/// The five scenarios.
pub fn scenarios() -> Result<Vec<Scenario>, String> {
    use Profile::{SvH3, SvH4, TylerA, TylerB, TylerC};
    let step = Move::new(0., 1., 0.67, 0.2);
    let fig7 = Plant::from_memo(1.0, 0.05).map_err(|e| e.to_string())?;
    let undamped = Plant::from_period(1.0, 0.).map_err(|e| e.to_string())?;
    let fly_plant = Plant::from_period(FLY_P, 0.).map_err(|e| e.to_string())?;
    let flyback = Move::new(0.6, 0.0, 0.67, 0.2).velocities(0.05, 0.05);
    let target = flyback.clone().final_accel(0.015);
    let accelerated = |label, mv| case(label, TylerC, 1e-6, mv, Timing::Fastest);
    // Figs. 9 and 12 both show the fastest TylerA beside the six-period one.
    let six_p = || -> Result<Vec<Case>, String> {
        Ok(vec![
            fastest("TylerA fastest", TylerA, step.clone())?,
            case("TylerA T=6P", TylerA, 0., step.clone(), Timing::Fixed(6.0))?,
        ])
    };
    let c07 = fastest_each(&[TylerA, TylerB, SvH3, SvH4], step.clone())?;
    let mut c09 = six_p()?;
    c09.push(fastest("SvH3", SvH3, step.clone())?);
    let mut c12 = six_p()?;
    c12.push(fastest("TylerA+Posicast", TylerA, step.posicast(1.0, 0.))?);
    let mut c13 = fastest_each(&[TylerB, SvH3], flyback.clone())?;
    c13.push(fastest(
        "TylerA+Posicast",
        TylerA,
        flyback.posicast(FLY_P, 0.),
    )?);
    let c14 = vec![
        accelerated("TylerC", target.clone())?,
        accelerated("TylerC+Posicast", target.posicast(1.0, 0.))?,
    ];
    Ok(vec![
        scenario(("fig07", FIG07), fig7, c07),
        scenario(("fig09", FIG09), fig7, c09),
        scenario(("fig12", FIG12), undamped, c12),
        scenario(("fig13", FIG13), fly_plant, c13),
        scenario(("fig14", FIG14), undamped, c14),
    ])
}

/// The table rows of a scenario.
pub fn rows(s: &Scenario) -> Result<Vec<Row>, String> {
    s.cases
        .iter()
        .map(|c| {
            let r = Residuals::of(&c.traj, 0, s.plant, 5.0).map_err(|e| e.to_string())?;
            let a = &c.traj.axes()[0];
            let n = c.traj.n_t() - 1;
            let dt = c.traj.dt();
            let end =
                a.positions()[n] + a.velocities()[n] * dt + a.accelerations()[n] * dt * dt / 2.;
            Ok(Row {
                figure: s.stem,
                curve: c.label,
                duration: r.duration,
                ringing: r.ringing,
                peak_after: r.peak_after,
                offset: r.offset,
                start_step: a.positions()[0] - c.mv.p0,
                end_step: end - a.header.pf,
            })
        })
        .collect()
}

/// The plot of a scenario: the commands (solid) and the responses
/// (dashed) above, the residuals `x - y` below in degrees, at the largest
/// 1-2-5 magnification of the position scale at which they fit (the memo
/// draws them magnified 10 or 100 times on the position axes; here they
/// have a panel of their own, the magnification stated), each `T` marked.
pub fn figure(s: &Scenario) -> Result<Figure, String> {
    let t_end =
        s.cases.iter().map(|c| c.traj.duration()).fold(0., f64::max) + 3. * s.plant.period();
    let rate = motion::rate(t_end, Some(s.plant.period()))?;
    let mut top = Vec::new();
    let mut bottom = Vec::new();
    let mut marks = Vec::new();
    for (i, c) in s.cases.iter().enumerate() {
        let color = PALETTE[i % PALETTE.len()];
        let r = Response::of(&c.traj, 0, s.plant).ok_or("no axis 0")?;
        let tr = r
            .trace(c.traj.t_first(), t_end, rate)
            .map_err(|e| e.to_string())?;
        top.push(Curve::new(
            c.label,
            tr.iter().map(|q| (q.t, q.y)).collect(),
            color,
        ));
        top.push(
            Curve::new("", tr.iter().map(|q| (q.t, q.x)).collect(), color).styled(Style::Dashed),
        );
        bottom.push(Curve::new(
            c.label,
            tr.iter().map(|q| (q.t, q.x - q.y)).collect(),
            color,
        ));
        marks.push((c.traj.duration(), color));
    }
    let mut pos = Panel::new("position [deg]", top);
    pos.keys = vec![
        ("command y".into(), (0, 0, 0), Style::Solid),
        ("response x".into(), (0, 0, 0), Style::Dashed),
    ];
    let (res, _, _) = motion::residual_panel("residual x − y [deg]".into(), &pos, bottom, None);
    Ok(Figure {
        title: s.title.into(),
        x_label: "time [s]".into(),
        top_axis: None,
        x_range: None,
        panels: vec![pos, res],
        marks,
    })
}

/// The figures table as text.
pub fn table(rows: &[Row]) -> String {
    // -0 (an offset of exactly nothing, negated) as 0.
    let g = |x: f64| jm::text::fmt_g(x + 0., 4);
    let mut s = format!(
        "{:<7} {:<16} {:>6} {:>11} {:>11} {:>11} {:>11} {:>11}\n",
        "figure", "curve", "T [s]", "ringing", "peak after", "offset", "start step", "end step"
    );
    for r in rows {
        s += &format!(
            "{:<7} {:<16} {:>6} {:>11} {:>11} {:>11} {:>11} {:>11}\n",
            r.figure,
            r.curve,
            g(r.duration),
            g(r.ringing),
            g(r.peak_after),
            g(r.offset),
            g(r.start_step),
            g(r.end_step)
        );
    }
    s += "\nringing: the largest excursion of the free oscillation left at T [deg]; peak after: largest |x - y|\n";
    s += "over 5 periods after T; offset: where x - y settles without the ringing (-af/w^2 for an accelerating\n";
    s += "target); start/end step: where the table starts and ends minus p0 and the target. dt = 1 ms.\n";
    s
}

/// Writes every plot (SVG and PNG) and the table into `dir`.
pub fn write_all(dir: &str) -> Result<String, String> {
    if dir.is_empty() {
        return Err(
            "OUTDIR is empty: give a directory, e.g. jm figures figures (\".\" for this one)"
                .into(),
        );
    }
    std::fs::create_dir_all(dir).map_err(|e| format!("{dir}: {e}"))?;
    let mut all = Vec::new();
    for s in scenarios()? {
        all.extend(rows(&s)?);
        let f = figure(&s)?;
        let base = std::path::Path::new(dir).join(s.stem);
        crate::write_figure(&base.to_string_lossy(), &f)?;
    }
    let t = table(&all);
    let txt = std::path::Path::new(dir).join("figures.txt");
    std::fs::write(&txt, &t).map_err(|e| format!("{}: {e}", txt.display()))?;
    crate::note(&format!("wrote {}", txt.display()));
    Ok(t)
}
