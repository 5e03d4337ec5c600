//! Vibration cancelling online: an axis whose move is re-planned mid-way
//! still leaves its mode at rest. The online planner re-plans the axis's
//! reference and commands the reference convolved with the shaper, so the
//! command is always one continuous reference shaped; the simulator
//! (exact for piecewise-quadratic commands) measures the ringing left.

use jm::plan::{Limits, Online, State};
use jm::shaper::{Design, Shaper};
use jm::sim::{Piece, Plant, Response};
use jm::{Cancel, Mode, Profile};

const DT: f64 = 1e-3;
const LIMITS: Limits = Limits {
    v_max: 0.67,
    a_max: 0.2,
};

/// Runs the loop for `secs`, the target jumping at the given times, and
/// returns the commands at every step (the state fed back is the command).
fn run(profile: Profile, cancel: Cancel, jumps: &[(f64, f64)], secs: f64) -> Vec<State> {
    let mut o = Online::with_cancel(profile, DT, &[LIMITS], &[cancel]).unwrap();
    let mut s = [State::at_rest(0.0)];
    let mut out = vec![s[0]];
    let steps = (secs / DT) as usize;
    for k in 0..steps {
        let t = k as f64 * DT;
        let goal = jumps
            .iter()
            .rev()
            .find(|(at, _)| t >= *at)
            .map_or(0., |j| j.1);
        s[0] = o.update(&s, &[State::at_rest(goal)]).unwrap()[0];
        out.push(s[0]);
    }
    out
}

/// The command as the simulator's quadratic pieces, one per step, the
/// last one held for ever.
fn ringing(commands: &[State], plant: Plant) -> f64 {
    let mut pieces: Vec<Piece> = commands
        .iter()
        .enumerate()
        .map(|(k, c)| Piece {
            t0: k as f64 * DT,
            dt: DT,
            p: c.p,
            v: c.v,
            a: c.a,
        })
        .collect();
    let last = pieces.last_mut().unwrap();
    last.dt = f64::INFINITY;
    Response::new(plant, &pieces, 0., 0.)
        .unwrap()
        .ringing_at_end()
}

/// Re-targeted twice mid-move (1.0, then back to 0.4 at 1.3 s, then on to
/// 1.5 at 2.7 s): unshaped, the 2 s mode rings; shaped with ZVD or
/// Posicast it is left at rest, to the simulator's precision, and the
/// command ends on the last target, within the limits, with a continuous
/// acceleration.
#[test]
fn a_retargeted_shaped_axis_leaves_its_mode_at_rest() {
    let mode = Mode::new(2.0, 0.0);
    let plant = Plant::new(mode).unwrap();
    let jumps = [(0.0, 1.0), (1.3, 0.4), (2.7, 1.5)];
    for profile in [Profile::TylerB, Profile::SvH3, Profile::SvH4] {
        let plain = run(profile, Cancel::None, &jumps, 14.0);
        let unshaped = ringing(&plain, plant);
        assert!(
            unshaped > 1e-2,
            "{profile}: the mode is excited ({unshaped})"
        );
        let zvd = Cancel::Shaper(Shaper::design(Design::Zvd, mode).unwrap());
        let posicast = Cancel::Posicast(jm::Posicast::new(mode));
        for cancel in [zvd, posicast] {
            let c = run(profile, cancel.clone(), &jumps, 14.0);
            let end = c.last().unwrap();
            assert!(
                (end.p - 1.5).abs() < 1e-12 && end.v.abs() < 1e-12,
                "{profile} {end:?}"
            );
            let left = ringing(&c, plant);
            // The impulses fall on whole steps (0, 1 and 2 s), so the
            // pieces are themselves the shaped pieces of the reference:
            // what is left is rounding (about 1e-14 here).
            assert!(
                left < 1e-12,
                "{profile} {cancel:?}: {left} (unshaped {unshaped})"
            );
            for w in c.windows(2) {
                assert!(w[1].v.abs() <= LIMITS.v_max * (1. + 1e-12));
                assert!(w[1].a.abs() <= LIMITS.a_max * (1. + 1e-12));
                // No jump: the acceleration moves by less than 1% of
                // a_max a step (the jerk of these moves is below 2).
                assert!((w[1].a - w[0].a).abs() < 2e-3, "{profile}: {w:?}");
            }
        }
    }
}

/// A damped mode, whose ZVD impulses fall between steps (at multiples of
/// the damped half-period): each piece is still the weighted sum of the
/// reference's pieces read at the impulses, so the shaper cancels the
/// mode for them too, and what is left is rounding (about 2e-15 here).
#[test]
fn a_damped_mode_is_cancelled_between_steps() {
    let mode = Mode::new(2.0, 0.05);
    let plant = Plant::new(mode).unwrap();
    let jumps = [(0.0, 1.0), (1.3, 0.4), (2.7, 1.5)];
    let unshaped = ringing(&run(Profile::TylerB, Cancel::None, &jumps, 14.0), plant);
    let zvd = Cancel::Shaper(Shaper::design(Design::Zvd, mode).unwrap());
    let left = ringing(&run(Profile::TylerB, zvd, &jumps, 14.0), plant);
    assert!(unshaped > 1e-3, "the mode is excited ({unshaped})");
    assert!(left < 1e-12, "{left} vs {unshaped}");
}

/// Re-planned every cycle: the target toggles between 1 and 1.001 each
/// cycle for 12 s, then holds at 1. The shaped axis's reference carries
/// on its regions as a plain axis does (its plans are the reference's),
/// so it makes its move (within 2e-3 of the target by 12 s: the plain
/// move of about 6.5 s plus the shaper's 2 s), and once the target holds
/// the command ends on it with the mode at rest to the simulator's
/// precision, within the limits.
#[test]
fn a_shaped_axis_replanned_every_cycle_still_cancels_its_mode() {
    let mode = Mode::new(2.0, 0.0);
    let plant = Plant::new(mode).unwrap();
    for profile in [Profile::TylerB, Profile::SvH4] {
        let zvd = Cancel::Shaper(Shaper::design(Design::Zvd, mode).unwrap());
        let mut o = Online::with_cancel(profile, DT, &[LIMITS], &[zvd]).unwrap();
        let mut s = [State::at_rest(0.0)];
        let mut out = vec![s[0]];
        for k in 0..24_000u64 {
            let goal = if k < 12_000 && k % 2 == 1 { 1.001 } else { 1.0 };
            s[0] = o.update(&s, &[State::at_rest(goal)]).unwrap()[0];
            out.push(s[0]);
            assert!(s[0].v.abs() <= LIMITS.v_max * (1. + 1e-12), "{profile} {k}");
            assert!(s[0].a.abs() <= LIMITS.a_max * (1. + 1e-12), "{profile} {k}");
            if k == 11_999 {
                assert!(
                    (s[0].p - 1.).abs() < 2e-3,
                    "{profile}: at {:?} by 12 s",
                    s[0]
                );
            }
        }
        assert!(o.replans() >= 12_000, "{profile}");
        let end = out.last().unwrap();
        assert!(
            (end.p - 1.).abs() < 1e-12 && end.v.abs() < 1e-12,
            "{profile} {end:?}"
        );
        let left = ringing(&out, plant);
        assert!(left < 1e-12, "{profile}: {left}");
    }
}
