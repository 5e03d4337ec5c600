//! Online loops ([`Online::update`]) whose targets jump at random cycles:
//! seeded, every profile, 1 and 3 axes, at 1 kHz and 100 Hz. Each loop
//! feeds the planner its own previous command, as a controller that
//! tracks perfectly would, while the target jumps (now and then, and in
//! bursts of one jump every cycle) to random positions, at rest or moving
//! at a constant velocity, and at the end holds still.
//!
//! Each loop is held to:
//!
//! - *the plan*: for a re-plan from the state alone, beside the planner
//!   runs its shadow, the [`Plan`] that [`Generator::plan`] makes from
//!   the same state to the same target
//!   (the target one step on, `tf = dt`, and where several axes cannot
//!   share the slowest axis's time, the next whole steps, as the planner
//!   tries them) whenever [`Online::replans`] grows. Every command is that
//!   plan at the planner's own clock ([`Online::time`]) bit for bit; the
//!   plan at `k dt` differs from it only by the clock's rounding (`k`
//!   additions of `dt`, each rounding by half an ulp of the sum), bounded
//!   by `v_max k² ε dt` in position;
//! - *continuity*: each new plan from the state alone starts at the state
//!   it is given (`p` and `v`, and `a` for the smooth profiles; a carried
//!   one is held to the last plan from its first command on): exactly
//!   where it has a lead-in
//!   (a smooth profile's state with `a != 0`), within `1e-12` of the scales
//!   where it is the memo's own plan, whose region 1 evaluated at 0 rounds
//!   by an ulp or so; so the commands are one continuous motion. Step to
//!   step, `|Δv| <= a_max dt` and `|Δp - v dt| <= a_max dt²/2` (within
//!   `1e-9` relative, and for `Δp` the rounding of positions evaluated
//!   across the loop's span of a few units), which follow from
//!   `|a| <= a_max`, and for the smooth profiles `|Δa| <= 1.5 dt max|j|`
//!   over the step (`j` sampled at 16 points of the plan in force) plus
//!   `1e-12 a_max`;
//! - *the limits*: `|a| <= a_max` and `|v| <= v_max` within `1e-12`
//!   relative, but for the velocity just after a jump: a state on a plan
//!   that is still accelerating towards `v_max` within a step or so of
//!   reaching it cannot have its acceleration brought back (in whole steps
//!   of `dt`, at least one) without passing `v_max`, by at most what a
//!   one-step blend gains, `|a| dt / k <= a_max dt / k` (`k` the profile's
//!   peak factor; the loops print the largest excess they saw);
//! - *arrival*: once the target holds still, the command is on it within
//!   `64 ε` of the scales by the end of the plan (at its last cycle, to the
//!   clock's rounding too: the planner's clock may fall short of `T` by
//!   it, where the velocity is still `a` times the shortfall), stays there
//!   with no acceleration, and
//!   `replans()` grows no more: the loop follows the plan exactly.
//!
//! The errors for a wrong number of states or targets are checked too.

mod common;
use common::Rng;
use jm::plan::{Limits, Online, Plan, State};
use jm::{ErrorKind, Generator, Move, Profile};

/// One axis's target, moved on by `t` as the planner moves a target
/// (a parabola; the loops' targets do not accelerate).
fn moved(s: State, t: f64) -> State {
    State {
        p: s.p + s.v * t + 0.5 * s.a * t * t,
        v: s.v + s.a * t,
        a: s.a,
    }
}

/// The generator the planner plans with: each axis's move from its state
/// in `from` to its target in `to` one step on (`tf = dt`: the target
/// now), at the shortest feasible time.
fn planned(profile: Profile, dt: f64, lim: &[Limits], from: &[State], to: &[State]) -> Generator {
    let moves: Vec<Move> = (0..lim.len())
        .map(|i| {
            let (c, g, l) = (from[i], moved(to[i], dt), lim[i]);
            Move::new(c.p, g.p, l.v_max, l.a_max)
                .velocities(c.v, g.v)
                .final_accel(g.a)
                .initial_accel(c.a)
        })
        .collect();
    Generator::new(profile, dt)
        .target_time(dt)
        .search_rule(jm::search::SearchRule::Shortest)
        .axes(moves)
}

/// The plan the planner makes from `current` to `target` (module docs).
fn shadow(profile: Profile, dt: f64, lim: &[Limits], current: &[State], target: &[State]) -> Plan {
    let g = planned(profile, dt, lim, current, target);
    let fast = g.fastest_time().expect("the shadow's time");
    (0..=64)
        .find_map(|k| g.plan_with_duration(fast + k as f64 * dt).ok())
        .expect("a common time within 64 steps")
}

/// What one loop saw.
#[derive(Debug, Default)]
struct Seen {
    cycles: u64,
    replans: u64,
    /// Re-plans that carried on an axis's region first ([`Online::carried`]).
    carried: u64,
    /// The largest `|v| - v_max` just after a jump, in units of `a_max dt`.
    v_excess: f64,
    /// The largest distance of a command from the plan at `k dt`, over
    /// its bound.
    clock: f64,
    /// The largest distance of a carried plan's command from what it is
    /// held to, over the scale.
    carry: f64,
}

fn random_target(r: &mut Rng, lim: &Limits, moving: bool) -> State {
    State {
        p: r.range(-2., 2.),
        v: if moving {
            r.range(-0.5, 0.5) * lim.v_max
        } else {
            0.
        },
        a: 0.,
    }
}

/// What one axis's commands are held to: axis `axis` of `plan`, read
/// `offset` before the planner's clock; bit for bit where `exact`.
#[derive(Clone)]
struct Expect {
    plan: Plan,
    axis: usize,
    offset: f64,
    exact: bool,
}

/// An axis's plan that carries on the region its last plan was in for
/// `len`: till then held to `base` at the planner's clock plus `shift`.
#[derive(Clone)]
struct Head {
    base: Expect,
    shift: f64,
    len: f64,
}

/// The generator of one axis's plan from the state `s` at the end of its
/// carried region, `len` after the re-plan, to `target` (the target at
/// the re-plan) moved on by `len`.
fn fresh(profile: Profile, dt: f64, l: Limits, s: State, target: State, len: f64) -> Generator {
    planned(profile, dt, &[l], &[s], &[moved(target, len)])
}

/// One loop (module docs); panics with the cycle and the values on the
/// first broken check.
fn run_loop(profile: Profile, dt: f64, n_axes: usize, seed: u64) -> Seen {
    let mut r = Rng::new(seed);
    let lim: Vec<Limits> = (0..n_axes)
        .map(|_| Limits {
            v_max: r.range(0.3, 1.5),
            a_max: r.range(0.1, 1.0),
        })
        .collect();
    let mut online = Online::new(profile, dt, &lim).unwrap();
    let mut state: Vec<State> = (0..n_axes)
        .map(|_| State::at_rest(r.range(-1., 1.)))
        .collect();
    let mut target: Vec<State> = lim
        .iter()
        .map(|l| random_target(&mut r, l, false))
        .collect();
    let (jumping, cycles_per_s) = (20.0, 1. / dt);
    let jump_cycles = (jumping * cycles_per_s) as u64;
    let p_jump = 5. / jump_cycles as f64; // about five jumps, and bursts
    let mut burst = 0u32;
    let mut seen = Seen::default();
    // Each axis's expectation and its head, and the plan in force's first
    // cycle.
    let mut expect: Vec<Option<(Expect, Option<Head>)>> = vec![None; n_axes];
    let mut last_t = 0f64; // the planner's clock at the last cycle
    let mut k0 = 0u64;
    let mut replans = 0;
    let mut held_from: Option<u64> = None; // the plans made once still
    let tag = |k: u64| format!("{profile} dt {dt} {n_axes} axes seed {seed:#x}, cycle {k}");
    for k in 0.. {
        let jumps_now = k < jump_cycles && (burst > 0 || r.chance(p_jump));
        if jumps_now {
            burst = match burst {
                0 if r.chance(0.5) => 200,
                0 => 0,
                b => b - 1,
            };
            let moving = r.chance(0.5);
            target = lim
                .iter()
                .map(|l| random_target(&mut r, l, moving))
                .collect();
        } else if k == jump_cycles {
            // Hold still from here: where the target is now, at rest.
            target = target.iter().map(|t| State::at_rest(t.p)).collect();
        } else if k > 0 {
            // A moving target moves on by itself: no new plan for that.
            target = target.iter().map(|t| moved(*t, dt)).collect();
        }
        let prev = state.clone();
        let out = online
            .update(&state, &target)
            .unwrap_or_else(|e| panic!("{}: {e:?}", tag(k)))
            .to_vec();
        seen.cycles += 1;
        if online.replans() != replans {
            assert_eq!(online.replans(), replans + 1, "{}", tag(k));
            replans = online.replans();
            k0 = k;
            let lens: Vec<f64> = (0..n_axes).map(|i| online.carried(i)).collect();
            if lens.iter().all(|&l| l == 0.) {
                shadow_replan(
                    profile,
                    dt,
                    &lim,
                    &prev,
                    &target,
                    &online,
                    &tag(k),
                    &mut expect,
                );
            } else {
                seen.carried += 1;
                carried_replan(
                    profile,
                    dt,
                    &lim,
                    (&prev, &out, &target),
                    (&online, &lens, last_t),
                    &tag(k),
                    &mut expect,
                );
            }
        }
        let t = online.time();
        let steps = (k - k0 + 1) as f64;
        for (i, o) in out.iter().enumerate() {
            let l = &lim[i];
            let (e_now, head) = expect[i].as_ref().expect("planned");
            // The expectation in force: the carried region's, then the
            // plan's own.
            let (e, clock, exact) = match head {
                // (Its last step holds the acceleration the region ends
                // at, to the step grid: from there it is the plan's own.)
                Some(h) if t < h.len - 0.5 * dt => (&h.base, t + h.shift, false),
                _ => (e_now, t - e_now.offset, e_now.exact),
            };
            let at = e.plan.eval_axis(e.axis, clock).unwrap();
            if exact {
                // On the shadow at the planner's clock, bit for bit.
                assert!(
                    (at.p, at.v, at.a) == (o.p, o.v, o.a),
                    "{}: axis {i}: {o:?}, the plan at {clock} {at:?}",
                    tag(k)
                );
            } else {
                let sc = 1. + o.p.abs() + l.v_max + l.a_max;
                let d = (at.p - o.p)
                    .abs()
                    .max((at.v - o.v).abs())
                    .max((at.a - o.a).abs())
                    / sc;
                seen.carry = seen.carry.max(d);
                assert!(
                    d <= 1e-12,
                    "{}: axis {i}: {o:?}, held to {at:?} at {clock} (t {t}, head {:?}, k0 {k0})",
                    tag(k),
                    head.as_ref().map(|h| h.len)
                );
            }
            if exact && e.offset == 0. {
                // At k dt, within the clock's rounding.
                let at_k = e.plan.eval_axis(e.axis, steps * dt).unwrap();
                let bound = l.v_max * steps * steps * f64::EPSILON * dt
                    + 64. * f64::EPSILON * (o.p.abs() + 2.);
                seen.clock = seen.clock.max((at_k.p - o.p).abs() / bound);
                assert!(
                    (at_k.p - o.p).abs() <= bound,
                    "{}: axis {i}: {} at k dt, {} on the clock",
                    tag(k),
                    at_k.p,
                    o.p
                );
            }
            // The limits.
            assert!(
                o.a.abs() <= l.a_max * (1. + 1e-12),
                "{}: axis {i}: a {}",
                tag(k),
                o.a
            );
            let excess = o.v.abs() / l.v_max - 1.;
            if excess > 1e-12 {
                seen.v_excess = seen.v_excess.max((o.v.abs() - l.v_max) / (l.a_max * dt));
                assert!(
                    o.v.abs() <= l.v_max * (1. + 1e-12) + l.a_max * dt / profile.peak_factor(),
                    "{}: axis {i}: v {} past v_max {}",
                    tag(k),
                    o.v,
                    l.v_max
                );
            }
            // Step to step.
            let s = &prev[i];
            let (dv, dp) = (o.v - s.v, o.p - s.p - s.v * dt);
            assert!(
                dv.abs() <= l.a_max * dt * (1. + 1e-9),
                "{}: axis {i}: Δv {dv}",
                tag(k)
            );
            assert!(
                dp.abs()
                    <= 0.5 * l.a_max * dt * dt * (1. + 1e-9)
                        + 64. * f64::EPSILON * (4. + s.p.abs() + o.p.abs()),
                "{}: axis {i}: Δp - v dt {dp}, from {s:?} to {o:?}",
                tag(k)
            );
            if profile.smooth() {
                // The jerk over the step, of what the command is held to
                // (a carried region's end falls inside a step once a
                // plan: the jerk of both sides).
                let mut j: f64 = 0.;
                let base = head.as_ref().map(|h| (&h.base, t + h.shift));
                for (e, c) in [(e_now, t - e_now.offset)].into_iter().chain(base) {
                    for m in 0..=16 {
                        let at = e
                            .plan
                            .eval_axis(e.axis, c - dt + dt * f64::from(m) / 16.)
                            .unwrap();
                        j = j.max(at.j.abs());
                    }
                }
                let da = (o.a - s.a).abs();
                assert!(
                    da <= 1.5 * dt * j + 1e-12 * l.a_max,
                    "{}: axis {i}: Δa {da}, jerk {j}",
                    tag(k)
                );
            }
        }
        state = out;
        last_t = t;
        if k >= jump_cycles {
            // Still from here: no more plans, and on target by the end of
            // the plan in force (the command at cycle k is that plan at
            // (k - k0 + 1) dt), then staying there.
            let n_still = *held_from.get_or_insert(replans);
            assert_eq!(
                replans,
                n_still,
                "{}: re-planned after the target held still",
                tag(k)
            );
            // At that cycle the planner's clock may still be short of T
            // by its rounding (module docs), where the velocity is its
            // acceleration times the shortfall; a cycle later it is past.
            let arrive_by = k0 + (online.duration() / dt).round() as u64 - 1;
            if k >= arrive_by {
                let short = if k == arrive_by {
                    steps * steps * f64::EPSILON * dt
                } else {
                    0.
                };
                for (i, (o, g)) in state.iter().zip(&target).enumerate() {
                    let l = &lim[i];
                    let sc = g.p.abs() + 2. + l.v_max;
                    assert!(
                        (o.p - g.p).abs() <= 64. * f64::EPSILON * sc + l.v_max * short
                            && o.v.abs() <= 64. * f64::EPSILON * sc + l.a_max * short,
                        "{}: axis {i} at {o:?}, target {g:?}",
                        tag(k)
                    );
                    if k > arrive_by {
                        assert!(o.a == 0., "{}: axis {i} at {o:?}", tag(k));
                    }
                }
            }
            if k > arrive_by + 200 {
                break;
            }
        }
    }
    seen.replans = replans;
    seen
}

/// A re-plan from the states given alone: held to the shadow, bit for bit
/// (module docs), which starts at the state and takes the planner's time.
#[allow(clippy::too_many_arguments)]
fn shadow_replan(
    profile: Profile,
    dt: f64,
    lim: &[Limits],
    prev: &[State],
    target: &[State],
    online: &Online,
    tag: &str,
    expect: &mut [Option<(Expect, Option<Head>)>],
) {
    let p = shadow(profile, dt, lim, prev, target);
    // The new plan starts at the state given: exactly after a lead-in;
    // the memo's own plan (a state at its frame's acceleration, or any for
    // TylerA and TylerAC) evaluates its region 1 at 0, within an ulp or
    // so of the scales.
    for (i, s) in prev.iter().enumerate() {
        let e = p.eval_axis(i, 0.).unwrap();
        let l = &lim[i];
        let near = |x: f64, y: f64, sc: f64| (x - y).abs() <= 1e-12 * sc;
        let a_ok = !profile.smooth() || near(e.a, s.a, l.a_max);
        assert!(
            near(e.p, s.p, s.p.abs() + 2.) && near(e.v, s.v, l.v_max) && a_ok,
            "{tag}: axis {i} starts at {e:?}, not {s:?}"
        );
        if s.a != 0. && profile.smooth() {
            assert!(
                (e.p, e.v, e.a) == (s.p, s.v, s.a),
                "{tag}: axis {i} starts at {e:?}, not {s:?}"
            );
        }
    }
    // The planner sums its lead-in and the memo's plan; the plan counts
    // their steps: the same time to an ulp or two.
    let (d0, d1) = (online.duration(), p.duration());
    assert!(
        (d0 - d1).abs() <= 4. * f64::EPSILON * d1,
        "{tag}: {d0} {d1}"
    );
    for (i, e) in expect.iter_mut().enumerate() {
        *e = Some((
            Expect {
                plan: p.clone(),
                axis: i,
                offset: 0.,
                exact: true,
            },
            None,
        ));
    }
}

/// What an axis with expectation `old` (and `old_head`, the region it
/// carried on, if any) was held to at its last command, the planner's
/// clock then being `t_prev`, and that plan's clock there: the region the
/// last plan carried on, where the last command was before its end, else
/// the plan itself.
fn held_to(old: Expect, old_head: Option<&Head>, t_prev: f64, dt: f64) -> (Expect, f64) {
    match old_head {
        Some(h) if t_prev < h.len - 0.5 * dt => (h.base.clone(), t_prev + h.shift),
        _ => {
            let c = t_prev - old.offset;
            (old, c)
        }
    }
}

/// A re-plan that carries on some axes' regions first: each such axis is
/// held to what it was held to till its carried region ends, and from
/// there to the plan (one axis's) from the state it has there, to the
/// target moved on, over the rest of the planner's time; that time is the
/// shortest whole number of steps in which every axis can make its rest.
/// A carried axis is held to within 1e-12 of the scales, as its region is
/// the last plan's own read from another formula and its rest's target is
/// moved on by another sum; an axis carried on for no time is held to its
/// plan from the state given, bit for bit. The states where the carried
/// regions end are read from a copy of the planner followed on (its plan
/// is what is checked), and are checked against the plans they carry on.
fn carried_replan(
    profile: Profile,
    dt: f64,
    lim: &[Limits],
    (prev, out, target): (&[State], &[State], &[State]),
    (online, lens, last_t): (&Online, &[f64], f64),
    tag: &str,
    expect: &mut [Option<(Expect, Option<Head>)>],
) {
    let n = lim.len();
    let steps: Vec<u64> = lens.iter().map(|l| (l / dt).round() as u64).collect();
    // The state where each carried region ends: the planner's copy's
    // command at that clock (steps[i] - 1 cycles on).
    let mut ends: Vec<State> = prev.to_vec();
    let mut copy = online.clone();
    let mut s = out.to_vec();
    for m in 1..=steps.iter().copied().max().unwrap_or(0) {
        for i in 0..n {
            if steps[i] == m {
                ends[i] = s[i];
            }
        }
        // The target moved on as the planner moves it, so that the copy
        // follows its plan however far the target goes.
        let g: Vec<State> = target.iter().map(|t| moved(*t, m as f64 * dt)).collect();
        s = copy.update(&s, &g).unwrap().to_vec();
    }
    assert_eq!(
        copy.replans(),
        online.replans(),
        "{tag}: the copy re-planned"
    );
    // Those states, apart from the copy: where a carried region ends the
    // axis is on what it was held to (the region is that plan's own), and
    // after it holds its acceleration to the step grid, for less than a
    // step, where that plan goes on with a jerk of at most its peak. So
    // over the hold the two part by at most J dt in a, J dt²/2 in v and
    // J dt³/6 in p, beside rounding.
    for i in (0..n).filter(|&i| lens[i] > 0.) {
        let (old, old_head) = expect[i].clone().expect("planned before");
        let (base, clock) = held_to(old, old_head.as_ref(), last_t, dt);
        let at = base
            .plan
            .eval_axis(base.axis, clock + steps[i] as f64 * dt)
            .unwrap();
        let j = base.plan.peak_jerk(base.axis).unwrap();
        let (e, l) = (ends[i], lim[i]);
        let round = 1e-12 * (1. + e.p.abs() + l.v_max + l.a_max);
        assert!(
            (e.a - at.a).abs() <= j * dt + round
                && (e.v - at.v).abs() <= 0.5 * j * dt * dt + round
                && (e.p - at.p).abs() <= j * dt * dt * dt / 6. + round,
            "{tag}: axis {i}: its carried region ends at {e:?}, held to {at:?} (jerk {j})"
        );
    }
    // The planner's time: the shortest whole number of steps from the
    // slowest rest on, in which every axis makes its rest.
    let gens: Vec<Generator> = (0..n)
        .map(|i| fresh(profile, dt, lim[i], ends[i], target[i], lens[i]))
        .collect();
    let slowest = (0..n)
        .map(|i| lens[i] + gens[i].fastest_time().expect("a rest's time"))
        .fold(0., f64::max);
    let t_total = (0..=64)
        .map(|k| ((slowest / dt).round() + k as f64) * dt)
        .find(|&t| (0..n).all(|i| gens[i].plan_with_duration(t - lens[i]).is_ok()))
        .expect("a common time within 64 steps");
    let d0 = online.duration();
    assert!(
        (d0 - t_total).abs() <= 1e-9 * dt,
        "{tag}: {d0}, not {t_total}"
    );
    for i in 0..n {
        let plan = gens[i].plan_with_duration(t_total - lens[i]).unwrap();
        let (old, old_head) = expect[i].clone().expect("planned before");
        let head = (lens[i] > 0.).then(|| {
            let (base, clock) = held_to(old, old_head.as_ref(), last_t, dt);
            Head {
                base,
                shift: clock + dt - online.time(),
                len: lens[i],
            }
        });
        expect[i] = Some((
            Expect {
                plan,
                axis: 0,
                offset: lens[i],
                exact: lens[i] == 0.,
            },
            head,
        ));
    }
}

#[test]
fn loops_with_jumping_targets() {
    let mut report = Vec::new();
    let (mut replans, mut cycles, mut excess, mut clock) = (0, 0, 0f64, 0f64);
    let (mut carried, mut carry) = (0, 0f64);
    for (n, profile) in Profile::ALL.into_iter().enumerate() {
        let mut carried_here = 0;
        for dt in [0.001, 0.01] {
            for n_axes in [1, 3] {
                for s in 0..2u64 {
                    let seed = 0x0e1_0000
                        + ((n as u64) << 12)
                        + ((n_axes as u64) << 8)
                        + s
                        + if dt == 0.01 { 64 } else { 0 };
                    let seen = run_loop(profile, dt, n_axes, seed);
                    // Every loop re-planned for its jumps and its bursts.
                    assert!(seen.replans >= 2, "{profile} {dt} {n_axes}: {seen:?}");
                    replans += seen.replans;
                    cycles += seen.cycles;
                    excess = excess.max(seen.v_excess);
                    clock = clock.max(seen.clock);
                    carried += seen.carried;
                    carried_here += seen.carried;
                    carry = carry.max(seen.carry);
                    report.push(seen);
                }
            }
        }
        // The carried re-plans were checked: a smooth profile's loops
        // carry on a region (some 2,000 to 3,000 times, in the bursts of
        // one jump a cycle); TylerA's and TylerAC's never.
        if profile.smooth() {
            assert!(
                carried_here > 1000,
                "{profile}: {carried_here} re-plans carried on a region"
            );
        } else {
            assert_eq!(carried_here, 0, "{profile}");
        }
    }
    eprintln!(
        "online: {} loops, {cycles} cycles, {replans} plans; largest |v| past v_max after a jump \
         {:.2e} a_max dt; largest clock drift {:.3} of its bound; {carried} plans carried on a \
         region, held to within {carry:.2e} of the scale",
        report.len(),
        excess,
        clock
    );
}

/// A state given back unchanged with an unchanged target continues the
/// plan: the command at cycle `k` is the plan at `k dt`, to the clock's
/// rounding, and nothing is re-planned.
#[test]
fn fed_its_own_output_it_follows_the_plan() {
    for profile in Profile::ALL {
        let lim = [
            Limits {
                v_max: 0.67,
                a_max: 0.2,
            },
            Limits {
                v_max: 0.4,
                a_max: 0.5,
            },
        ];
        let dt = 0.01;
        let mut o = Online::new(profile, dt, &lim).unwrap();
        let start = [
            State {
                p: 0.1,
                v: 0.2,
                a: 0.05,
            },
            State {
                p: -1.,
                v: -0.3,
                a: -0.2,
            },
        ];
        let target = [
            State::at_rest(2.),
            State {
                p: 0.5,
                v: 0.1,
                a: 0.,
            },
        ];
        let plan = shadow(profile, dt, &lim, &start, &target);
        let mut s = start.to_vec();
        let mut g = target.to_vec();
        let n = (plan.duration() / dt).round() as usize + 100;
        for k in 1..=n {
            s = o.update(&s, &g).unwrap().to_vec();
            g = g.iter().map(|t| moved(*t, dt)).collect();
            for (i, c) in s.iter().enumerate() {
                let e = plan.eval_axis(i, k as f64 * dt).unwrap();
                let tol = 1e-12 * (1. + e.p.abs());
                assert!(
                    (e.p - c.p).abs() <= tol && (e.v - c.v).abs() <= tol,
                    "{profile} {k} {i}: {c:?} {e:?}"
                );
            }
        }
        assert_eq!(o.replans(), 1, "{profile}");
        // On the moving target at the end.
        let (end, gt) = (s[1], g[1]);
        assert!(
            (end.p - gt.p).abs() < 1e-12 && (end.v - gt.v).abs() < 1e-12,
            "{profile}: {end:?} {gt:?}"
        );
    }
}

/// A wrong number of states or targets is refused, and the planner keeps
/// its plan: the next good call continues it.
#[test]
fn wrong_lengths_are_errors() {
    let l = Limits {
        v_max: 0.67,
        a_max: 0.2,
    };
    let mut o = Online::new(Profile::TylerB, 0.01, &[l, l]).unwrap();
    let s = [State::at_rest(0.), State::at_rest(1.)];
    let g = [State::at_rest(1.), State::at_rest(0.)];
    let first = o.update(&s, &g).unwrap().to_vec();
    for (c, t) in [
        (&s[..1], &g[..]),
        (&s[..], &g[..1]),
        (&[][..], &[][..]),
        (&[s[0]; 3][..], &[g[0]; 3][..]),
    ] {
        let e = o.update(c, t).unwrap_err();
        assert_eq!(e.kind(), ErrorKind::NAxes, "{} {}", c.len(), t.len());
        assert_eq!(e.axis(), None);
    }
    let second = o.update(&first, &g).unwrap().to_vec();
    assert_eq!(o.replans(), 1);
    assert!((o.time() - 0.02).abs() < 1e-15);
    assert_ne!(first, second);
    let plan = shadow(Profile::TylerB, 0.01, &[l, l], &s, &g);
    assert_eq!(plan.eval_axis(0, o.time()).unwrap().p, second[0].p);
}

/// The limits of the memo's 1-degree step, at which the loops below run
/// at 1 kHz.
const ONE_DEGREE: Limits = Limits {
    v_max: 0.67,
    a_max: 0.2,
};

/// A set-point that changes far more often than a region lasts: at 1 kHz
/// a 1-unit step whose target toggles between 1 and 1.001 every cycle,
/// every 10, 100 and 1000 cycles, for 20 s, then holds at 1. Every plan
/// carries on the region the last one was in (unless the target moved
/// too far for that), so each smooth profile makes the move as a plan
/// followed through would: by 20 s (three times the one-shot plan's
/// 6.3 s) it is within 2e-3 of the target, it never passes the upper
/// target by more than 2e-3, and once the target holds it arrives within
/// a second (measured: 0.32 s at most). A plan that restarted its region
/// 1 at each re-plan stayed at 0 (every cycle) or ran past to 4.4 (every
/// second).
#[test]
fn a_target_changed_every_cycle_is_still_reached() {
    let (l, dt) = (ONE_DEGREE, 0.001);
    for p in Profile::ALL.into_iter().filter(|p| p.smooth()) {
        for period in [1u64, 10, 100, 1000] {
            let mut o = Online::new(p, dt, &[l]).unwrap();
            let mut s = [State::at_rest(0.)];
            let (hold, mut top, mut arrived) = (20_000u64, 0f64, None);
            for k in 0..hold + 1000 {
                let goal = if k < hold && (k / period) % 2 == 1 {
                    1.001
                } else {
                    1.
                };
                s = [o.update(&s, &[State::at_rest(goal)]).unwrap()[0]];
                top = top.max(s[0].p);
                if k + 1 == hold {
                    assert!(
                        (s[0].p - 1.).abs() <= 2e-3,
                        "{p} every {period}: at {:?}",
                        s[0]
                    );
                }
                if k >= hold
                    && arrived.is_none()
                    && (s[0].p - 1.).abs() < 1e-9
                    && s[0].v.abs() < 1e-9
                {
                    arrived = Some(k);
                }
            }
            assert!(top <= 1.003, "{p} every {period}: up to {top}");
            assert!(
                arrived.is_some(),
                "{p} every {period}: at {:?} a second on",
                s[0]
            );
        }
    }
}

/// Tracking a target that moves at 0.1 with noise on its position (a new
/// draw of ±n every cycle, or every 100 cycles), at 1 kHz: each smooth
/// profile's command stays within 4 n of the noiseless track once the
/// first 15 s are over (measured: 3.1 n at n = 1e-5, 1.9 n at 1e-3, 1.4
/// n at 0.1). And re-targeted back to its start a second into a 10-unit
/// slew, the axis turns at once: the re-plan carries on nothing, and the
/// axis is back at rest within 1 s of the abort.
#[test]
fn a_noisy_moving_target_is_tracked_and_an_abort_turns_at_once() {
    let (l, dt) = (ONE_DEGREE, 0.001);
    let mut r = Rng::new(0x0e1_7a0c);
    for p in Profile::ALL.into_iter().filter(|p| p.smooth()) {
        for noise in [1e-5, 1e-3, 1e-1] {
            for every in [1u64, 100] {
                let mut o = Online::new(p, dt, &[l]).unwrap();
                let mut s = [State::at_rest(0.)];
                let (mut worst, mut n) = (0f64, 0.);
                for k in 0..30_000u64 {
                    let track = 0.1 * k as f64 * dt;
                    if k % every == 0 {
                        n = r.range(-noise, noise);
                    }
                    let g = State {
                        p: track + n,
                        v: 0.1,
                        a: 0.,
                    };
                    s = [o.update(&s, &[g]).unwrap()[0]];
                    if k > 15_000 {
                        worst = worst.max((s[0].p - (track + 0.1 * dt)).abs());
                    }
                }
                assert!(
                    worst <= 4. * noise,
                    "{p} noise {noise} every {every}: {worst}"
                );
            }
        }
        let mut o = Online::new(p, dt, &[l]).unwrap();
        let mut s = [State::at_rest(0.)];
        let mut back = None;
        for k in 0..3_000u64 {
            let g = if k < 1_000 { 10. } else { 0. };
            s = [o.update(&s, &[State::at_rest(g)]).unwrap()[0]];
            if k == 1_000 {
                assert_eq!(o.carried(0), 0., "{p}");
            }
            if k > 1_000 && back.is_none() && s[0].p.abs() < 1e-9 && s[0].v.abs() < 1e-9 {
                back = Some(k);
            }
        }
        assert!(back.is_some_and(|k| k < 2_000), "{p}: {back:?}");
    }
}
