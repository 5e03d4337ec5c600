//! The solver's accuracy guarantee as checks (the accuracy scans and the
//! randomized campaign share them):
//!
//! - every success has `T` at least the continuous optimum rounded up to
//!   `dt` (from rest to rest, exactly that);
//! - its table ends on the target (the last segment's end) to 1e-9 of the
//!   move, plus the rounding of the positions the path passes through;
//! - `V` and `A` stay within their documented bounds (`|V| <= v_max +
//!   a_max dt/3`, `|A| <= a_max`, Posicast's `A` within 0.1% of it).
//!
//! The optimum here is not the solver's: from rest to rest it is the
//! textbook bang-coast-bang time at the profile's mean acceleration `am`
//! (memo Step 4), `2 sqrt(dp/am)` when the move never reaches `v_max`, else
//! `dp/v_max + v_max/am`.
#![allow(dead_code)]

use jm::{Move, Profile, Trajectory};

/// Every profile, the C enum's five and TylerAC.
pub const PROFILES: [Profile; 6] = Profile::ALL;

/// Up to this many steps a step is far larger than the rounding of `T`
/// itself, so the step below the answer is certainly infeasible; nearer
/// 2^53 steps one step is within the trial's rounding of the boundary.
pub const EXACT_STEPS: f64 = 1_099_511_627_776.; // 2^40

/// The continuous optimum from rest to rest over `|dp|` (module docs).
pub fn rest_to_rest(p: Profile, dp: f64, v_max: f64, a_max: f64) -> f64 {
    let am = p.mean_accel(a_max, 0.);
    let dp = dp.abs();
    // dp <= v_max²/am, written without the square (which can overflow).
    if dp / v_max <= v_max / am {
        2. * (dp / am).sqrt()
    } else {
        dp / v_max + v_max / am
    }
}

/// `T* / dt` rounded up, with the rounding slack of either computation
/// (`T*` is known to some tens of ulps, on both sides).
pub fn steps_bounds(t_star: f64, dt: f64) -> (f64, f64) {
    let x = t_star / dt;
    ((x * (1. - 1e-14)).ceil(), (x * (1. + 1e-14)).ceil().max(1.))
}

/// How far a Posicast table's `A` may pass `a_max`: its `A` comes from the
/// second differences of a convolution of the inner move's own table,
/// which is piecewise parabolic with jumps in its velocity where the
/// inner acceleration jumps (memo Step 26). For the smooth profiles that
/// is 0.1%; for TylerA and TylerAC, whose acceleration jumps between
/// regions, 0.5% (the campaign's worst over 10^6 problems is 0.24%).
pub fn posicast_a_slack(p: Profile) -> f64 {
    match p {
        Profile::TylerA | Profile::TylerAC => 5e-3,
        _ => 1e-3,
    }
}

/// Checks axis `i` of a built table of profile `p` against the guarantee
/// (module docs); its end is the header's target at `T`, its start `m.p0`.
pub fn check_axis(t: &Trajectory, i: usize, p: Profile, m: &Move) -> Result<(), String> {
    let dt = t.dt();
    let ax = &t.axes()[i];
    let (pos, v, a) = (ax.positions(), ax.velocities(), ax.accelerations());
    let n = pos.len();
    if n != t.n_t() || n == 0 {
        return Err(format!("{n} rows for n_T {}", t.n_t()));
    }
    let hd = &ax.header;
    let pf = hd.pf;
    let move_size = (pf - m.p0).abs();
    // Every row's P is the profile's position at that time, and V and A
    // come from local rises: the end carries the rounding of one position,
    // not of n. A position rounds by an ulp of the positions the path
    // passes through: its ends, or at most the distance it can travel in T
    // (a fast start and a fast end both count, whatever the net move;
    // TylerC's accelerated frame adds af t to every velocity).
    let big_t = t.duration();
    let travel = (m.v0.abs() + hd.v2.abs() + hd.vf.abs()) * big_t + hd.af.abs() * big_t * big_t;
    let scale = m.p0.abs().max(pf.abs()) + travel;
    let tol = 1e-9 * move_size + 16. * f64::EPSILON * scale;
    let end = pos[n - 1] + v[n - 1] * dt + 0.5 * a[n - 1] * dt * dt;
    let off = (end - pf).abs();
    if off.is_nan() || off > tol {
        return Err(format!(
            "ends at {end:e}, target {pf:e} (off {:e}, tol {tol:e})",
            end - pf
        ));
    }
    let off0 = (pos[0] - m.p0).abs();
    if off0.is_nan() || off0 > 16. * f64::EPSILON * scale {
        return Err(format!("starts at {:e}, not p0 {:e}", pos[0], m.p0));
    }
    let a_slack = if m.cancel.posicast().is_some() {
        posicast_a_slack(p)
    } else {
        1e-6
    };
    let v_lim = (m.v_max + m.a_max * dt / 3.) * (1. + 1e-9);
    let a_lim = m.a_max * (1. + a_slack);
    for (j, ((p, v), a)) in pos.iter().zip(v).zip(a).enumerate() {
        if !(p.is_finite() && v.is_finite() && a.is_finite()) {
            return Err(format!("row {j}: not finite: {p} {v} {a}"));
        }
        if !(v.abs() <= v_lim && a.abs() <= a_lim) {
            return Err(format!(
                "row {j}: |V| {v:e} > {v_lim:e} or |A| {a:e} > {a_lim:e}"
            ));
        }
    }
    Ok(())
}

/// [`check_axis`] of a one-axis table.
pub fn check_table(t: &Trajectory, p: Profile, m: &Move) -> Result<(), String> {
    check_axis(t, 0, p, m)
}
