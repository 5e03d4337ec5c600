//! The comparison of jerk-limited jm with rsruckig that
//! `examples/jerk_vs_ruckig.rs` prints and `tests/limits_doc.rs` checks
//! against docs/limits.md: one module, so the page, the example and the
//! test cannot disagree.
//!
//! Every move is made under the same bounds: `v_max`, `a_max` (the peak
//! acceleration of each of jm's profiles, as of ruckig's) and `j_max`, at
//! the same `dt` (ruckig with Discrete durations). Each command is
//! simulated on a lightly damped mode as the same kind of table: jm's own
//! PVA table, and ruckig's trajectory sampled into one with the same fit
//! (each step's parabola through the position at the step's start, middle
//! and end, the memo's Step 9), from the steady state of its start. The
//! residual is the amplitude of the free vibration left when the command
//! ends ([`Response::amplitude_at_end`]), the largest over the axes.

use jm::sim::{Piece, Plant, Response};
use jm::{Generator, Move, Profile};
use rsruckig::prelude::*;

/// The step of every table, s.
pub const DT: f64 = 0.01;
/// The velocity limit, units/s (the memo's 0.67 deg/s).
pub const V_MAX: f64 = 0.67;
/// The peak acceleration, units/s² (the memo's 0.2 deg/s²).
pub const A_MAX: f64 = 0.2;
/// The jerk limit, units/s³: about half the peak jerk of the memo's
/// TylerB 1-degree step (0.207), so that it binds there.
pub const J_MAX: f64 = 0.1;
/// The modes the commands are simulated on: (period s, damping ratio).
pub const MODES: [(f64, f64); 2] = [(1.0, 0.01), (0.25, 0.01)];

/// jm's generators in the table, in its order.
pub const PROFILES: [(&str, Profile); 3] = [
    ("jm TylerB", Profile::TylerB),
    ("jm SvH3", Profile::SvH3),
    ("jm SvH4", Profile::SvH4),
];

/// The name of ruckig's rows.
pub const RUCKIG: &str = "ruckig";

/// One move of the mix: its name, whether it is a 1-DoF step from rest to
/// rest, and its axes (each within `V_MAX`, `A_MAX`, `J_MAX`).
#[derive(Debug, Clone)]
pub struct Case {
    /// The move as the table names it.
    pub name: &'static str,
    /// A single axis from rest to rest.
    pub step: bool,
    /// The axes.
    pub axes: Vec<Move>,
}

fn axis(p0: f64, pf: f64) -> Move {
    Move::new(p0, pf, V_MAX, A_MAX).jerk_limit(J_MAX)
}

/// The mix: steps of 0.1 to 30 units (`v_max²/a_max` is 2.24), a move
/// between velocities, and a 3-DoF move.
pub fn cases() -> Vec<Case> {
    let step = |name, d| Case {
        name,
        step: true,
        axes: vec![axis(0., d)],
    };
    vec![
        step("step 0.1", 0.1),
        step("step 1", 1.),
        step("step 3", 3.),
        step("step 10", 10.),
        step("step 30", 30.),
        Case {
            name: "0 to 2, v 0.2 to -0.1",
            step: false,
            axes: vec![axis(0., 2.).velocities(0.2, -0.1)],
        },
        Case {
            name: "3-DoF 10, -1, 3",
            step: false,
            axes: vec![axis(0., 10.), axis(5., 4.), axis(-1., 2.)],
        },
    ]
}

/// One generator's command for one move.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    /// The move ([`Case::name`]).
    pub case: &'static str,
    /// Whether the move is a 1-DoF step ([`Case::step`]).
    pub step: bool,
    /// [`PROFILES`]' name, or [`RUCKIG`].
    pub generator: &'static str,
    /// The duration, s (a whole number of `DT`).
    pub duration: f64,
    /// The duration over ruckig's for the same move.
    pub vs_ruckig: f64,
    /// The peak |jerk| the command reaches, the largest over the axes.
    pub peak_jerk: f64,
    /// The residual on each of [`MODES`], the largest over the axes.
    pub residual: [f64; 2],
}

/// A plant of [`MODES`].
fn plants() -> [Plant; 2] {
    MODES.map(|(period, zeta)| Plant::from_period(period, zeta).unwrap())
}

/// The residual one axis's command leaves on `plant`: its pieces (the
/// last one the hold after the end) simulated from the steady state of
/// the start velocity `v0` (the mass `2 zeta v0 / w` behind the command,
/// moving with it), so that only the move itself excites the mode.
fn residual(plant: Plant, pieces: &[Piece], v0: f64) -> f64 {
    let lag = 2. * plant.zeta() * v0 / plant.omega();
    Response::new(plant, pieces, pieces[0].p - lag, v0)
        .unwrap()
        .amplitude_at_end()
}

/// The largest residual over the axes on each of [`MODES`].
fn residuals(axes: &[Vec<Piece>], moves: &[Move]) -> [f64; 2] {
    plants().map(|plant| {
        axes.iter()
            .zip(moves)
            .map(|(pieces, m)| residual(plant, pieces, m.v0))
            .fold(0., f64::max)
    })
}

/// The hold after the end of a table of `steps` steps: at `pf`, moving at
/// `vf`.
fn hold(steps: usize, m: &Move) -> Piece {
    Piece {
        t0: steps as f64 * DT,
        dt: f64::INFINITY,
        p: m.pf,
        v: m.vf,
        a: 0.,
    }
}

/// A command sampled from its exact positions `y(t)` (one per axis) into
/// pieces of `DT / k` fitted as the table is, and the hold after `steps`
/// steps of `DT`.
fn sampled(y: &dyn Fn(f64) -> Vec<f64>, moves: &[Move], steps: usize, k: usize) -> Vec<Vec<Piece>> {
    let h = DT / k as f64;
    let mut axes: Vec<Vec<Piece>> = vec![Vec::with_capacity(steps * k + 1); moves.len()];
    for j in 0..steps * k {
        let t0 = j as f64 * h;
        let (y0, ym, ye) = (y(t0), y(t0 + h / 2.), y(t0 + h));
        for (i, axis) in axes.iter_mut().enumerate() {
            let (d_m, d_e) = (ym[i] - y0[i], ye[i] - y0[i]);
            axis.push(Piece {
                t0,
                dt: h,
                p: y0[i],
                v: (4. * d_m - d_e) / h,
                a: 4. * (d_e - 2. * d_m) / (h * h),
            });
        }
    }
    for (axis, m) in axes.iter_mut().zip(moves) {
        axis.push(hold(steps, m));
    }
    axes
}

/// jm's command: its duration, peak jerk (the headers') and residuals,
/// its own PVA table simulated.
fn jm_command(profile: Profile, c: &Case, k: usize) -> (f64, f64, [f64; 2]) {
    let t = Generator::new(profile, DT)
        .axes(c.axes.clone())
        .fastest()
        .unwrap();
    let peak = t
        .axes()
        .iter()
        .map(|a| a.header.peak_jerk)
        .fold(0., f64::max);
    if k > 1 {
        let plan = Generator::new(profile, DT)
            .axes(c.axes.clone())
            .plan()
            .unwrap();
        assert_eq!(plan.duration(), t.duration());
        let y = |s: f64| plan.eval(s).unwrap().iter().map(|q| q.p).collect();
        let steps = t.n_t();
        return (
            t.duration(),
            peak,
            residuals(&sampled(&y, &c.axes, steps, k), &c.axes),
        );
    }
    let axes: Vec<Vec<Piece>> = t
        .axes()
        .iter()
        .zip(&c.axes)
        .map(|(a, m)| {
            let (p, v, acc) = (a.positions(), a.velocities(), a.accelerations());
            let mut pieces: Vec<Piece> = (0..p.len())
                .map(|j| Piece {
                    t0: t.t_first() + j as f64 * DT,
                    dt: DT,
                    p: p[j],
                    v: v[j],
                    a: acc[j],
                })
                .collect();
            pieces.push(hold(p.len(), m));
            pieces
        })
        .collect();
    (t.duration(), peak, residuals(&axes, &c.axes))
}

/// ruckig's command under the same bounds: its duration, peak jerk (the
/// largest of its constant-jerk phases that last) and residuals, its
/// trajectory sampled into a table at `DT` as jm's is fitted.
fn ruckig_command(c: &Case, k: usize) -> (f64, f64, [f64; 2]) {
    let n = c.axes.len();
    let daov = |f: &dyn Fn(&Move) -> f64| {
        let mut d = DataArrayOrVec::<f64, 0>::new(Some(n), 0.);
        for (x, m) in d.iter_mut().zip(&c.axes) {
            *x = f(m);
        }
        d
    };
    let mut otg = Ruckig::<0, ThrowErrorHandler>::new(Some(n), DT);
    let mut input = InputParameter::<0>::new(Some(n));
    input.current_position = daov(&|m| m.p0);
    input.current_velocity = daov(&|m| m.v0);
    input.target_position = daov(&|m| m.pf);
    input.target_velocity = daov(&|m| m.vf);
    input.max_velocity = daov(&|m| m.v_max);
    input.max_acceleration = daov(&|m| m.a_max);
    input.max_jerk = daov(&|m| m.j_max.unwrap());
    input.duration_discretization = DurationDiscretization::Discrete;
    let mut traj = Trajectory::<0>::new(Some(n));
    otg.calculate(&input, &mut traj).unwrap();
    let duration = traj.get_duration();
    let peak = traj
        .get_profiles()
        .iter()
        .flat_map(|section| section.iter())
        .flat_map(|p| {
            let phases = p.t.iter().zip(p.j);
            let brake = p.brake.t.iter().zip(p.brake.j);
            phases
                .chain(brake)
                .filter(|(t, _)| **t > 0.)
                .map(|(_, j)| j.abs())
        })
        .fold(0., f64::max);
    let steps = (duration / DT).round() as usize;
    let y = |t: f64| {
        let mut p = DataArrayOrVec::<f64, 0>::new(Some(n), 0.);
        traj.at_time(
            t,
            &mut Some(&mut p),
            &mut None,
            &mut None,
            &mut None,
            &mut None,
        );
        p.to_vec()
    };
    let pieces = sampled(&y, &c.axes, steps, k);
    (duration, peak, residuals(&pieces, &c.axes))
}

/// Every move of [`cases`], by ruckig and then by each of [`PROFILES`]:
/// jm's own table and ruckig's sampled at `DT`.
pub fn rows() -> Vec<Row> {
    rows_sampled(1)
}

/// [`rows`] with each command sampled from its exact motion (jm's plan,
/// ruckig's trajectory) at `DT / k` instead (for `k > 1`): how much the
/// table's fit at `DT` changes the residuals.
pub fn rows_sampled(k: usize) -> Vec<Row> {
    let mut out = Vec::new();
    for c in cases() {
        let (t_r, peak, residual) = ruckig_command(&c, k);
        out.push(Row {
            case: c.name,
            step: c.step,
            generator: RUCKIG,
            duration: t_r,
            vs_ruckig: 1.,
            peak_jerk: peak,
            residual,
        });
        for (name, profile) in PROFILES {
            let (t, peak, residual) = jm_command(profile, &c, k);
            out.push(Row {
                case: c.name,
                step: c.step,
                generator: name,
                duration: t,
                vs_ruckig: t / t_r,
                peak_jerk: peak,
                residual,
            });
        }
    }
    out
}

/// The rows as the markdown table of docs/limits.md.
pub fn table(rows: &[Row]) -> String {
    let mut s = format!(
        "| move | generator | T [s] | T / ruckig's | peak jerk | residual, P = {} s | residual, P = {} s |\n",
        MODES[0].0, MODES[1].0
    );
    s.push_str("|---|---|---|---|---|---|---|\n");
    for r in rows {
        s.push_str(&format!(
            "| {} | {} | {:.2} | {:.3} | {:.4} | {:.2e} | {:.2e} |\n",
            r.case, r.generator, r.duration, r.vs_ruckig, r.peak_jerk, r.residual[0], r.residual[1]
        ));
    }
    s
}
