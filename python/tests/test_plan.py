"""Plans from a state (jm.plan, Move(a0=...)) and the online planner of a
control loop (jm.Online): against the tables of jm.fastest and
jm.with_duration, the states they start and end at, the limits, and the
errors."""

import gc
import math
import pathlib
import weakref

import numpy as np
import pytest

import jm

V_MAX, A_MAX = 0.67, 0.2


def step(**kw):
    return jm.Move(0.0, 1.0, v_max=V_MAX, a_max=A_MAX, **kw)


def same_table(a, b):
    """Two Trajectories equal bit for bit: header and every table column."""
    assert (a.duration, a.n_t, a.dt, a.t_first, a.n_axes) == (b.duration, b.n_t, b.dt, b.t_first, b.n_axes)
    assert a.regions == b.regions and a.headers == b.headers
    for x, y in zip(a.table(), b.table()):
        assert np.array_equal(x, y)


def moves_of(profile):
    """A rest-to-rest step and a move with moving ends (TylerC with an end
    acceleration, its own case)."""
    af = 0.01 if profile == "TylerC" else 0.0
    return [step(), jm.Move(2.0, -1.0, 0.5, 0.3, v0=0.1, vf=-0.05, af=af)]


# ---- Move(a0=...) --------------------------------------------------------


def test_a0_is_kept_and_shown():
    m = step(a0=0.05)
    assert m.a0 == 0.05 and step().a0 is None
    assert repr(m).endswith(", a0=0.05)") and "a0" not in repr(step())
    # Positional arguments keep their places: a0 is after shaper=.
    assert jm.Move(0.0, 1.0, V_MAX, A_MAX, 0.1, 0.0, 0.0, None, None, 0.02).a0 == 0.02


@pytest.mark.parametrize("profile", ["TylerA", "TylerB", "SvH3", "SvH4", "TylerAC"])
def test_a0_none_and_zero_are_the_same_without_a_frame_acceleration(profile):
    """Where the profile's frame does not accelerate, a0=0.0 is the memo's
    start: no lead-in, the same table bit for bit."""
    ms = [step(v0=0.1, vf=0.05)]
    m0 = [step(v0=0.1, vf=0.05, a0=0.0)]
    same_table(jm.fastest(profile, 0.01, ms), jm.fastest(profile, 0.01, m0))


def test_tyler_c_a0_none_is_the_targets_af():
    af = 0.01
    none = jm.fastest("TylerC", 0.01, [step(af=af)])
    same_table(none, jm.fastest("TylerC", 0.01, [step(af=af, a0=af)]))
    zero = jm.plan("TylerC", 0.01, [step(af=af, a0=0.0)])
    assert zero.eval(0.0)[2][0, 0] == 0.0
    assert jm.plan("TylerC", 0.01, [step(af=af)]).eval(0.0)[2][0, 0] == af
    assert not np.array_equal(zero.table().table()[3], none.table()[3])


def test_a0_passes_through_every_call():
    ms = [step(v0=0.1, a0=0.15)]
    t = jm.fastest("SvH3", 0.01, ms)
    assert jm.fastest_time("SvH3", 0.01, ms) == t.duration
    # a0 reaches the search: the time is not the same move's from a = 0
    # (here its lead-in, seconds long, makes it slower).
    assert t.duration > jm.fastest_time("SvH3", 0.01, [step(v0=0.1)])
    w = jm.with_duration("SvH3", 0.01, ms, t.duration + 1.0)
    assert w.duration == pytest.approx(t.duration + 1.0, abs=1e-12)
    # The table's first row starts near a0: its parabola fits the motion's
    # positions at 0, dt/2 and dt, so its acceleration is the motion's mean
    # over the first step, a0 to O(dt * jerk) = 1e-2 * 0.2 at most.
    assert t.table()[3][0, 0] == pytest.approx(0.15, abs=2e-3)


def test_a0_with_a_cancelled_mode_is_an_error():
    for kw in (dict(posicast=(1.0, 0.0)), dict(shaper=jm.shaper("zv", period=1.0))):
        with pytest.raises(jm.JmError) as e:
            jm.fastest("TylerB", 0.01, [step(a0=0.1, **kw)])
        assert e.value.axis == 0 and "initial acceleration" in str(e.value)


# ---- jm.plan ---------------------------------------------------------------


@pytest.mark.parametrize("profile", jm.PROFILES)
def test_plan_from_rest_tables_are_fastest_bit_for_bit(profile):
    for tf in (0.0, 3.0):
        ms = moves_of(profile)
        plan = jm.plan(profile, 0.02, ms, tf=tf)
        fastest = jm.fastest(profile, 0.02, ms, tf=tf)
        assert plan.duration == fastest.duration
        same_table(plan.table(), fastest)
        fixed = fastest.duration + 1.0
        same_table(
            jm.plan(profile, 0.02, ms, tf=tf, duration=fixed).table(),
            jm.with_duration(profile, 0.02, ms, fixed, tf=tf),
        )


@pytest.mark.parametrize("profile", ["TylerA", "TylerB", "TylerC", "SvH3", "SvH4"])
def test_plan_with_a0_starts_at_the_state_and_ends_on_the_target(profile):
    af = 0.01 if profile == "TylerC" else 0.0
    ms = [
        jm.Move(0.3, 1.0, V_MAX, A_MAX, v0=0.1, a0=0.15, af=af),
        jm.Move(2.0, -1.0, 0.5, 0.3, v0=-0.2, vf=-0.05, a0=-0.1, af=af),
    ]
    plan = jm.plan(profile, 0.01, ms)
    p, v, a, _ = plan.eval(0.0)
    for i, m in enumerate(ms):
        assert (p[0, i], v[0, i]) == (m.p0, m.v0)  # exactly
        if profile == "TylerA":
            # TylerA steps from a0 to its constant acceleration at once.
            assert abs(a[0, i]) <= m.a_max and a[0, i] != m.a0
        else:
            assert a[0, i] == m.a0  # exactly
    p, v, a, _ = plan.eval(plan.duration)
    for i, m in enumerate(ms):
        # Unit-sized closed forms summed over a few regions: rounding is
        # ~1e-15; 1e-12 is far below any error of planning (a step of dt).
        assert p[0, i] == pytest.approx(m.pf, abs=1e-12)
        assert v[0, i] == pytest.approx(m.vf, abs=1e-12)
        assert a[0, i] == pytest.approx(m.af, abs=1e-12)
    # The table of the plan is fastest's for the same moves, bit for bit.
    same_table(plan.table(), jm.fastest(profile, 0.01, ms))


def test_the_table_samples_the_plan():
    """Each table parabola passes through the motion at its start and its
    half step (memo Step 9): the plan's exact positions there."""
    ms = [step(v0=0.1, a0=0.05)]
    plan = jm.plan("TylerB", 0.01, ms)
    t = plan.table()
    times, P, _, _ = t.table()
    assert np.allclose(plan.eval(times)[0], P, rtol=0, atol=1e-12)
    half = times[:-1] + t.dt / 2
    assert np.allclose(plan.eval(half)[0], t.eval(half)[0], rtol=0, atol=1e-12)


def test_plan_eval_shapes_and_values():
    ms = [step(), jm.Move(0.0, -2.0, 0.5, 0.3)]
    plan = jm.plan("TylerB", 0.1, ms)
    assert plan.n_axes == 2 and plan.dt == 0.1 and plan.profile == "TylerB"
    assert repr(plan) == f"Plan(profile='TylerB', dt=0.1, duration={plan.duration}, n_axes=2)"
    out = plan.eval(1.5)
    assert len(out) == 4 and all(x.shape == (1, 2) and x.dtype == np.float64 for x in out)
    for times in ([0.0, 1.0, 2.5], np.array([0, 1, 2]), (0.5, 7.0, -1.0, 3.0)):
        out = plan.eval(times)
        assert all(x.shape == (len(times), 2) for x in out)
    assert all(x.shape == (0, 2) for x in plan.eval([]))
    # Rows are times, columns axes; each axis's value is its own motion.
    p, v, a, j = plan.eval([0.0, plan.duration, plan.duration + 5.0])
    assert p[:, 0].tolist() == pytest.approx([0.0, 1.0, 1.0], abs=1e-12)
    assert p[:, 1].tolist() == pytest.approx([0.0, -2.0, -2.0], abs=1e-12)
    assert np.abs(v[1:]).max() < 1e-12 and np.abs(a[1:]).max() < 1e-12 and np.abs(j[2:]).max() == 0.0
    # The middle of the 1-unit TylerB step: halfway, at its top speed.
    mid = plan.eval(plan.duration / 2)
    assert mid[0][0, 0] == pytest.approx(0.5, abs=1e-12) and abs(mid[2][0, 0]) < 1e-12
    # numpy scalars and 0-D arrays are one time, like a float.
    for one in (np.float64(1.5), np.int32(1), np.array(1.5), 1):
        got = plan.eval(one)
        assert got[0].shape == (1, 2)
        assert np.array_equal(got[0], plan.eval(float(one))[0])
    # Times of any shape S give arrays of shape S + (n_axes,), each the
    # same values as the times one by one.
    for times in ([[0.0, 1.0]], np.zeros((2, 2)), np.linspace(0.0, 7.0, 24).reshape(2, 3, 4)):
        out = plan.eval(times)
        shape = np.shape(times)
        assert all(x.shape == (*shape, 2) for x in out)
        flat = plan.eval(np.ravel(times))
        assert all(np.array_equal(x.reshape(-1, 2), y) for x, y in zip(out, flat))
    for bad in (None, "1.5", b"1.5"):
        with pytest.raises(TypeError, match="times must be a number or an array-like of numbers"):
            plan.eval(bad)
    with pytest.raises(ValueError, match="^times: could not convert"):
        plan.eval(["x"])


def test_plan_eval_errors():
    plan = jm.plan("TylerB", 0.1, [step()])
    for bad in (math.nan, math.inf, -math.inf):
        with pytest.raises(jm.JmError) as e:
            plan.eval([0.0, bad])
        assert e.value.name == "jmpEvalError" and e.value.field == "t"
        assert e.value.time == bad or (math.isnan(bad) and math.isnan(e.value.time))
    with pytest.raises(jm.JmError) as e:
        plan.eval(math.nan)
    assert e.value.name == "jmpEvalError"


def test_plan_errors_are_the_generators():
    with pytest.raises(jm.JmError) as e:
        jm.plan("TylerB", -0.1, [step()])
    assert e.value.name == "jmcNegDtError" and e.value.field == "dt"
    with pytest.raises(jm.JmError) as e:
        jm.plan("TylerB", 0.1, [step()], duration=1.0)  # faster than the fastest
    with pytest.raises(jm.JmError) as w:
        jm.with_duration("TylerB", 0.1, [step()], 1.0)
    assert (e.value.code, e.value.field, e.value.axis, str(e.value)) == (
        w.value.code, w.value.field, w.value.axis, str(w.value))
    assert "total time of 1" in str(e.value)
    with pytest.raises(ValueError):
        jm.plan("Tyler", 0.1, [step()])


# ---- jm.Online -------------------------------------------------------------


def run(online, targets, cycles, p0):
    """A control loop: each cycle the planner is given its own last command
    as the state and the target of that cycle (targets: {cycle: pf}, held
    until the next). Returns the commands, (cycles, 3, n_axes), and the
    state at each cycle the target changed."""
    n = online.n_axes
    p, v, a = np.array(p0, dtype=float), np.zeros(n), np.zeros(n)
    out = np.empty((cycles, 3, n))
    at_jump = {}
    target = None
    for k in range(cycles):
        if k in targets:
            target = targets[k]
            at_jump[k] = (p.copy(), v.copy(), a.copy())
        p, v, a = online.update(p, v, a, target)
        out[k] = p, v, a
    return out, at_jump


def test_online_loop_follows_jumping_targets_smoothly():
    """1 kHz, TylerB, one axis; the target jumps three times, each while
    the axis accelerates. The commands keep the acceleration continuous:
    the per-cycle change is bounded by 5 % of a_max. The jerkiest plan
    here is the last, 2.8 s from a state accelerating away, whose shortest
    region lasts about 0.13 s: TylerB's jerk over a region t1 at mean
    acceleration a1 peaks at 2 pi a1 / t1, about 5 units/s^3, 5e-3 a cycle,
    so 1e-2 leaves twice that; a plan restarting at the memo's zero
    acceleration would jump by |a| at the replan, asserted here to be at
    least 0.5 a_max, ten times the bound."""
    dt = 0.001
    online = jm.Online("TylerB", dt, v_max=[V_MAX], a_max=[A_MAX])
    assert online.replans == 0 and online.duration == 0.0 and online.time == 0.0
    targets = {0: [1.0], 1500: [-0.5], 4000: [2.0], 6500: [0.8]}
    cmd, at_jump = run(online, targets, 21000, [0.0])
    p, v, a = cmd[:, 0, 0], cmd[:, 1, 0], cmd[:, 2, 0]
    bound = 0.05 * A_MAX
    for k, (_, _, a_then) in at_jump.items():
        if k:
            assert abs(a_then[0]) >= 10 * bound, k
    assert np.abs(np.diff(a)).max() <= bound
    # The first command starts from rest: a within one cycle of jerk.
    assert abs(a[0]) <= bound
    # Limits (to rounding).
    assert np.abs(v).max() <= V_MAX * (1 + 1e-12)
    assert np.abs(a).max() <= A_MAX * (1 + 1e-12)
    # One plan per target: between jumps it follows its plan exactly.
    assert online.replans == len(targets)
    # Arrival: at rest on the last target, and the plan is over.
    assert online.time >= online.duration > 0
    assert abs(p[-1] - 0.8) <= 1e-12 and abs(v[-1]) <= 1e-12 and abs(a[-1]) <= 1e-12
    arrived = np.flatnonzero(np.abs(p - 0.8) + np.abs(v) + np.abs(a) > 1e-12)[-1] + 1
    assert arrived < len(p) - 100  # and stays there


def test_online_carries_on_the_region_it_is_in():
    """A second into the first region (3.125 s long) of a 1-unit TylerB
    step, the target moves by 0.01: the new plan finishes the region
    first (2.125 s, the rest of it), as Online::carried says in Rust; a
    re-plan from rest carries on nothing, and neither does an abort."""
    online = jm.Online("TylerB", 0.001, v_max=[V_MAX], a_max=[A_MAX])
    p, v, a = [0.0], [0.0], [0.0]
    for _ in range(1000):
        p, v, a = online.update(p, v, a, [1.0])
    assert online.carried == [0.0]
    p, v, a = online.update(p, v, a, [1.01])
    assert abs(online.carried[0] - 2.125) < 1e-9
    p, v, a = online.update(p, v, a, [-5.0])
    assert online.carried == [0.0] and online.replans == 3


def test_online_three_axes_finish_together():
    dt = 0.001
    v_max, a_max = [0.67, 0.5, 1.0], [0.2, 0.3, 0.1]
    online = jm.Online("SvH4", dt, v_max=v_max, a_max=a_max)
    assert online.n_axes == 3
    targets = {0: [1.0, -2.0, 0.0], 2000: [1.0, -1.0, 0.5]}
    cmd, _ = run(online, targets, 20000, [0.0, 0.0, 0.5])
    assert online.replans == 2
    # Continuous acceleration: per cycle at most 5 % of each axis's a_max
    # (measured: 3.6 %, 1 % and 0.2 %; the re-planned plans' shortest
    # regions set it, as in the one-axis loop above).
    steps = np.abs(np.diff(cmd[:, 2, :], axis=0)).max(axis=0)
    assert (steps <= 0.05 * np.array(a_max)).all(), steps
    assert (np.abs(cmd[:, 1, :]).max(axis=0) <= np.array(v_max) * (1 + 1e-12)).all()
    assert (np.abs(cmd[:, 2, :]).max(axis=0) <= np.array(a_max) * (1 + 1e-12)).all()
    goal = np.array(targets[2000])
    dist = np.abs(cmd[:, 0, :] - goal) + np.abs(cmd[:, 1, :]) + np.abs(cmd[:, 2, :])
    # The second plan's end, in cycles: its first command is cycle 2000,
    # at time dt on it.
    end = 2000 + round(online.duration / dt) - 1
    assert end < len(cmd) - 100
    # Every axis is on its target from the end on, and still on its way
    # 50 cycles before it (the last approach, jerk-limited, is still ~1e-6
    # away): the axes finish together.
    assert (dist[end:] <= 1e-12).all()
    assert (dist[end - 50] > 1e-9).all()


def test_online_moving_target_is_one_plan():
    """A target moving at vf: given each cycle the target's state now, the
    planner plans once and follows; it ends moving with the target. The
    target here is computed afresh each cycle (not moved on by the
    planner), so it matches the plan's to rounding, within the planner's
    1e-9 relative tolerance."""
    online = jm.Online("TylerB", 0.001, v_max=V_MAX, a_max=A_MAX)
    state = (0.0, 0.0, 0.0)
    for k in range(12000):
        state = online.update(*state, 1.0 + 0.1 * k * 0.001, vf=0.1)
    assert online.replans == 1
    goal = 1.0 + 0.1 * 12000 * 0.001
    assert state[0][0] == pytest.approx(goal, rel=1e-9)
    assert state[1][0] == pytest.approx(0.1, abs=1e-12) and abs(state[2][0]) < 1e-12


def test_online_inputs_and_outputs():
    online = jm.Online("TylerB", 0.01, v_max=[V_MAX, V_MAX], a_max=[A_MAX, A_MAX])
    assert online.dt == 0.01 and online.profile == "TylerB"
    ref = jm.Online("TylerB", 0.01, v_max=[V_MAX, V_MAX], a_max=[A_MAX, A_MAX])
    first = ref.update(np.zeros(2), np.zeros(2), np.zeros(2), np.array([1.0, 2.0]), None, None)
    assert all(x.shape == (2,) and x.dtype == np.float64 for x in first)
    # Lists, tuples, integer arrays, float32 arrays, non-contiguous and
    # reversed views are the same numbers.
    got = online.update([0, 0], (0.0, 0.0), np.zeros(2, dtype=np.int64), np.array([2.0, 9.0, 1.0])[::-2])
    assert all(np.array_equal(x, y) for x, y in zip(got, first))
    assert online.replans == 1
    # Fed its own output, it follows without planning.
    nxt = online.update(*got, [1.0, 2.0], [0, 0], np.zeros(2, dtype=np.float32))
    assert online.replans == 1 and online.time == pytest.approx(0.02, abs=1e-15)
    assert all(np.array_equal(x, y) for x, y in zip(nxt, ref.update(*first, [1.0, 2.0])))
    # Each cycle's command is new arrays: the last ones are left as they were.
    assert all(x is not y for x, y in zip(nxt, got)) and all(np.array_equal(x, y) for x, y in zip(got, first))
    # None is zeros, for the state as for the target's vf and af.
    fresh = jm.Online("TylerB", 0.01, v_max=[V_MAX, V_MAX], a_max=[A_MAX, A_MAX])
    assert all(np.array_equal(x, y) for x, y in zip(fresh.update(None, None, None, [1.0, 2.0]), first))
    r = repr(online)
    assert r.startswith("Online(profile='TylerB', dt=0.01, n_axes=2, replans=1, time=0.02")
    assert r.endswith(f", duration={online.duration})")


def test_online_errors():
    online = jm.Online("TylerB", 0.001, v_max=[V_MAX, 0.5], a_max=[A_MAX, 0.3])
    z = np.zeros(2)
    with pytest.raises(jm.JmError) as e:
        online.update(z, z, np.zeros(3), [1.0, 1.0])
    assert e.value.name == "jmcNAxesError" and e.value.field == "axes" and e.value.value == 3
    assert "a has 3 values for the planner's 2 axes" in str(e.value)
    with pytest.raises(jm.JmError) as e:
        online.update(z, z, z, np.zeros(1000))
    assert e.value.value == 1000 and str(e.value).startswith("jmcNAxesError: pf has 1000 values")
    with pytest.raises(jm.JmError) as e:
        online.update(z, z, z, [1.0, 1.0], [0.0])
    assert "vf has 1 values" in str(e.value)
    # A value that is not finite is outside the numeric domain, named as
    # the Move's field: p0, v0, a0 for the state, pf for the target; a
    # target velocity that is not finite is one faster than v_max.
    names = [("p0", "jmFailed"), ("v0", "jmFailed"), ("a0", "jmFailed"), ("pf", "jmFailed"), ("vf", "jmcVfBigError")]
    for k, (field, name) in enumerate(names):
        for bad in (math.nan, math.inf):
            args = [z, z, z, [1.0, 1.0], z, z]
            args[k] = [0.0, bad]
            with pytest.raises(jm.JmError) as e:
                online.update(*args)
            assert (e.value.name, e.value.field, e.value.axis) == (name, field, 1)
            assert e.value.value == bad or math.isnan(e.value.value)
    with pytest.raises(jm.JmError) as e:
        online.update(z, z, z, [1.0, 1.0], [0.0, 0.6])  # axis 1's v_max is 0.5
    assert (e.value.name, e.value.field, e.value.axis, e.value.value) == ("jmcVfBigError", "vf", 1, 0.6)
    assert online.replans == 0
    # After an error the planner keeps its plan.
    s = online.update(z, z, z, [1.0, 1.0])
    with pytest.raises(jm.JmError):
        online.update(*s, [1.0, math.nan])
    online.update(*s, [1.0, 1.0])
    assert online.replans == 1
    with pytest.raises(TypeError):
        online.update(z, z, z, ["x", "y"])


def test_online_names_a_bad_target_acceleration():
    online = jm.Online("TylerB", 0.001, v_max=[V_MAX, 0.5], a_max=[A_MAX, 0.3])
    z = np.zeros(2)
    with pytest.raises(jm.JmError) as e:
        online.update(z, z, z, [1.0, 1.0], z, [0.0, math.nan])
    assert (e.value.field, e.value.axis) == ("af", 1)


@pytest.mark.parametrize("which", ["p", "pf"])
def test_online_refuses_an_infinite_value_while_following(which):
    online = jm.Online("TylerB", 0.001, v_max=[V_MAX], a_max=[A_MAX])
    p, v, a = online.update(0.0, 0.0, 0.0, 1.0)
    args = dict(p=p, v=v, a=a, pf=1.0)
    args[which] = math.inf
    with pytest.raises(jm.JmError):
        online.update(**args)


def test_online_names_the_axis_of_a_bad_limit():
    with pytest.raises(jm.JmError) as e:
        jm.Online("TylerB", 0.001, v_max=[V_MAX, V_MAX], a_max=[A_MAX, -1.0])
    assert e.value.field == "a_max" and e.value.axis == 1


def test_online_construction_errors():
    with pytest.raises(jm.JmError) as e:
        jm.Online("TylerB", 0.001, v_max=[0.0], a_max=[A_MAX])
    assert e.value.name == "jmcNegVmaxError" and e.value.field == "v_max"
    with pytest.raises(jm.JmError) as e:
        jm.Online("TylerB", 0.001, v_max=[V_MAX, V_MAX], a_max=[A_MAX, -1.0])
    assert e.value.name == "jmcNegAmaxError" and e.value.field == "a_max" and e.value.value == -1.0
    with pytest.raises(jm.JmError) as e:
        jm.Online("TylerB", 0.0, v_max=[V_MAX], a_max=[A_MAX])
    assert e.value.name == "jmcNegDtError"
    for n in (0, 7):
        with pytest.raises(jm.JmError) as e:
            jm.Online("TylerB", 0.001, v_max=[V_MAX] * n, a_max=[A_MAX] * n)
        assert e.value.name == "jmcNAxesError"
    with pytest.raises(jm.JmError) as e:
        jm.Online("TylerB", 0.001, v_max=[V_MAX] * 50, a_max=[A_MAX] * 50)
    assert e.value.name == "jmcNAxesError" and e.value.value == 50 and "50 values" in str(e.value)
    with pytest.raises(ValueError):
        jm.Online("TylerB", 0.001, v_max=[V_MAX, V_MAX], a_max=[A_MAX])
    with pytest.raises(TypeError, match="v_max must be a number"):
        jm.Online("TylerB", 0.001, v_max=np.ones((1, 1)), a_max=[A_MAX])
    with pytest.raises(ValueError):
        jm.Online("Tyler", 0.001, v_max=[V_MAX], a_max=[A_MAX])


def test_the_package_readme_online_example_runs(capsys):
    """python/README.md's control-loop block, run as it is: it arrives on
    the target having planned once, as its comment says."""
    readme = (pathlib.Path(__file__).resolve().parents[1] / "README.md").read_text()
    block = readme.split("Plans from a state and control loops", 1)[1]
    block = block.split("```python\n", 1)[1].split("```", 1)[0]
    capsys.readouterr()
    exec(compile(block, "python/README.md", "exec"), {})
    assert capsys.readouterr().out.splitlines() == ["[1.] 1"]


def same_bits(x, y):
    """Two float64 arrays of the same shape holding the same bits."""
    return x.dtype == y.dtype == np.float64 and x.shape == y.shape and x.tobytes() == y.tobytes()


def test_online_reads_every_kind_of_number_alike():
    """Exact float64 arrays, exact floats and lists of exact floats are
    read at once, everything else through the general reading: every kind
    of the same numbers gives a fresh planner the same command, bit for
    bit (the values have bits set low in the mantissa, so a conversion
    through float32 or a rounding would show)."""
    p0, v0 = [0.1, -1 / 3], [0.3, 0.0]

    class Floats(list):
        pass

    class Sub(np.ndarray):
        pass

    def command(p):
        online = jm.Online("TylerB", 0.001, v_max=[V_MAX, 0.5], a_max=[A_MAX, 0.3])
        return online.update(p, v0, None, [1.0, 2.0])

    ref = command(np.array(p0))
    kinds = [
        p0,
        tuple(p0),
        Floats(p0),
        [p0[0], np.float64(p0[1])],
        np.array(p0, dtype=">f8"),
        np.array(p0).view(Sub),
        np.array([p0])[0],
        np.array([p0[0], 9.0, p0[1]])[::2],
        np.array([p0[1], p0[0]])[::-1],
        np.array([[p0[0]], [p0[1]]])[:, 0],
    ]
    readonly = np.array(p0)
    readonly.flags.writeable = False
    kinds.append(readonly)
    for p in kinds:
        assert all(same_bits(x, y) for x, y in zip(command(p), ref)), p
    # The comparison sees a rounding: through float32, the command differs.
    assert not same_bits(command(np.array(p0, dtype=np.float32))[0], ref[0])
    # One axis: a float, a numpy scalar, a 0-D array, a list, an array.
    one = jm.Online("TylerB", 0.001, v_max=V_MAX, a_max=A_MAX).update(0.1, 0.3, 0.0, 1.0)
    for p in (np.float64(0.1), np.array(0.1), [0.1], np.array([0.1])):
        got = jm.Online("TylerB", 0.001, v_max=V_MAX, a_max=A_MAX).update(p, 0.3, 0.0, 1.0)
        assert all(same_bits(x, y) for x, y in zip(got, one)), p
    # A list read at once up to a value that is not an exact float goes on
    # through the general reading: its errors are those of the value.
    online = jm.Online("TylerB", 0.001, v_max=[V_MAX, 0.5], a_max=[A_MAX, 0.3])
    with pytest.raises(TypeError, match="must be real number, not str"):
        online.update([0.0, "x"], v0, None, [1.0, 2.0])
    with pytest.raises(jm.JmError) as e:
        online.update([0.0] * 9, v0, None, [1.0, 2.0])
    assert e.value.value == 9 and "p has 9 values" in str(e.value)
    assert online.replans == 0


def loop_commands(keep, cycles=60):
    """A two-axis 1 kHz loop fed back its own commands, the target
    jumping at cycle 20: each cycle's (p, v, a) as bytes. With keep, every
    result is held to the end (so the planner can write none of them
    again); without, each is let go as the loop moves on."""
    online = jm.Online("TylerB", 0.001, v_max=[V_MAX, 0.5], a_max=[A_MAX, 0.3])
    p, v, a = np.zeros(2), np.zeros(2), np.zeros(2)
    held, out = [], []
    for k in range(cycles):
        p, v, a = online.update(p, v, a, [1.0, -1.0] if k < 20 else [0.5, 0.25])
        out.append(b"".join(x.tobytes() for x in (p, v, a)))
        if keep:
            held.append((p, v, a))
    return out, online.replans


def test_online_results_are_the_same_whether_kept_or_let_go():
    """The planner writes a let-go result array again in place of a new
    one: the commands are the same bits as those of a loop that keeps
    every result (none written again)."""
    kept, plans = loop_commands(keep=True)
    dropped, plans_dropped = loop_commands(keep=False)
    assert plans == plans_dropped == 2
    assert kept == dropped
    assert len(set(kept)) == len(kept)  # every cycle's command differs


def test_online_never_changes_a_result_anything_can_see():
    """Whatever still reaches an earlier result (the array itself, a view,
    a memoryview, a buffer made from it, a weak reference) sees it as it
    was returned, however many cycles later; each result is a new,
    writeable, C-contiguous float64 array owning its data, whatever was
    done to the arrays let go before (made read-only, reshaped or resized
    in place, written)."""
    assert not gc.is_tracked(np.zeros(2))  # nothing lists a let-go result
    online = jm.Online("TylerB", 0.001, v_max=[V_MAX, 0.5], a_max=[A_MAX, 0.3])
    p, v, a = np.zeros(2), np.zeros(2), np.zeros(2)
    handles = []  # (k, a handle, how to read it, the bytes then)
    weak = []  # (weak reference, the bytes then)
    for k in range(80):
        last = (p, v, a)
        p, v, a = online.update(*last, [1.0, -1.0] if k < 30 else [0.25, 0.5])
        for x in (p, v, a):
            assert type(x) is np.ndarray and x.dtype == np.float64 and x.shape == (2,)
            assert x.base is None and x.flags.owndata and x.flags.writeable
            assert x.flags.c_contiguous and x.flags.aligned
            assert all(x is not y for y in last)
        then = p.tobytes()
        kind = k % 8
        if kind == 0:
            handles.append((k, p, lambda h: h.tobytes(), then))
        elif kind == 1:
            handles.append((k, p[:], lambda h: h.tobytes(), then))
        elif kind == 2:
            handles.append((k, memoryview(p), lambda h: h.tobytes(), then))
        elif kind == 3:
            handles.append((k, np.frombuffer(memoryview(p)), lambda h: h.tobytes(), then))
        elif kind == 4:
            weak.append((weakref.ref(p), then))
        # Last cycle's v and a (no handle on them), no longer fed back, are
        # done with: tampered with, then let go.
        if k % 4 == 1:
            last[1].flags.writeable = False
        elif k % 4 == 2:
            last[1].shape = (2, 1)
            last[2].resize(5, refcheck=False)  # the planner holds it too
        elif k % 4 == 3:
            last[1][:] = 7.0
            last[2][:] = np.nan
        del last
        # Held from earlier cycles: never the same arrays.
        assert all(x is not h for _, h, _, _ in handles[:-1] for x in (p, v, a))
    for k, h, read, then in handles:
        assert read(h) == then, k
    alive = 0
    for w, then in weak:
        x = w()
        if x is not None:
            alive += 1
            assert x.tobytes() == then
    # The planner lets a weakly referenced result go when it would have
    # written it again: no more than its last two sets stay alive.
    assert alive <= 2


def test_online_results_count_one_more_reference():
    """The planner holds its last two results (to write one again once it
    is let go), so a result is referenced once more than a new array:
    ndarray.resize in place refuses it unless told refcheck=False."""
    online = jm.Online("TylerB", 0.001, v_max=[V_MAX], a_max=[A_MAX])
    p, v, a = online.update(0.0, 0.0, 0.0, 1.0)
    with pytest.raises(ValueError, match="cannot resize"):
        p.resize(4)
    before = p[0]
    p.resize(4, refcheck=False)
    assert p[0] == before and p.shape == (4,)
    q, w, b = online.update(*online.update(0.0, 0.0, 0.0, 1.0), 1.0)
    assert q.shape == (1,) and q is not p
