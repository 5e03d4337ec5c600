"""The motion's own limits: the jerk limit (Move(j_max=)), position limits
(Move(p_min=, p_max=)) and how the axes share their time (sync= on
jm.fastest, jm.with_duration, jm.fastest_time and jm.plan), with the header
values that report them (AxisHeader.peak_jerk and .duration,
Trajectory.sync, Plan.peak_jerk, .position_range, .axis_durations, .sync).

(test_limits.py is about something else: requests too large for memory.)"""

import copy
import math
import pickle

import numpy as np
import pytest

import jm

STEP = dict(v_max=0.67, a_max=0.2)


def step(**kw):
    """The memo's 1-unit step (v_max 0.67, a_max 0.2) with extra arguments."""
    return jm.Move(0.0, 1.0, **STEP, **kw)


def samples(plan, n=20001):
    """n times evenly over [0, T], the ends included."""
    return np.linspace(0.0, plan.duration, n)


# ---- The jerk limit -------------------------------------------------------


def test_jerk_limit_known_answer():
    """TylerB, the 1-unit step at dt 0.001 with j_max 0.05: T = 10.018 s,
    the fastest whole multiple of dt whose peak jerk is within 0.05 (the
    unlimited move takes 6.4 s at a peak jerk above 0.2). Every entry
    gives the same time, bit for bit (n * dt, one product)."""
    ms = [step(j_max=0.05)]
    t = jm.fastest_time("TylerB", 0.001, ms)
    assert t == 10018 * 0.001
    assert round(t, 12) == 10.018
    assert jm.fastest("TylerB", 0.001, ms).duration == t
    assert jm.plan("TylerB", 0.001, ms).duration == t
    free = jm.plan("TylerB", 0.001, [step()])
    assert free.duration < 6.5 and free.peak_jerk[0] > 0.2


@pytest.mark.parametrize("profile", ["TylerB", "TylerC", "SvH3", "SvH4"])
def test_sampled_jerk_is_within_j_max(profile):
    """Plan.eval's jerk, sampled densely over the motion, never exceeds
    j_max (to 1e-9 relative: the closed form is exact, its evaluation
    rounds), and reaches it to within 2 % (the limit binds: the time is
    the fastest multiple of dt, so the peak is just under it). The header's
    peak_jerk is the plan's, and is within j_max too. Without the limit the
    same move's jerk exceeds it, so the check could fail."""
    j_max = 0.05
    plan = jm.plan(profile, 0.001, [step(j_max=j_max)])
    _, _, _, j = plan.eval(samples(plan))
    peak = float(np.max(np.abs(j)))
    assert peak <= j_max * (1 + 1e-9), peak
    assert peak >= 0.98 * j_max, peak
    assert plan.peak_jerk.shape == (1,)
    assert plan.peak_jerk[0] <= j_max * (1 + 1e-12)
    header = jm.fastest(profile, 0.001, [step(j_max=j_max)]).headers[0]
    assert header.peak_jerk == plan.peak_jerk[0]
    free = jm.plan(profile, 0.001, [step()])
    assert free.peak_jerk[0] > j_max


@pytest.mark.parametrize("profile", ["TylerA", "TylerAC"])
def test_a_jerk_limit_needs_a_smooth_profile(profile):
    """TylerA and TylerAC step their acceleration: their peak jerk is
    infinite (math.inf in the header and the plan), and a jerk limit is
    refused with the library's message and the C code 52."""
    assert jm.fastest(profile, 0.1, [step()]).headers[0].peak_jerk == math.inf
    assert jm.plan(profile, 0.1, [step()]).peak_jerk.tolist() == [math.inf]
    with pytest.raises(jm.JmError) as e:
        jm.fastest(profile, 0.1, [step(j_max=0.05)])
    assert "jerk limit needs a smooth profile" in str(e.value)
    assert "TylerA's and TylerAC's acceleration steps" in str(e.value)
    assert (e.value.code, e.value.name) == (52, "jmlJerkProfileError")
    assert str(e.value).startswith("jmlJerkProfileError: ")


@pytest.mark.parametrize("j_max", [0.0, -0.05, math.inf, math.nan])
def test_a_jerk_limit_must_be_positive_and_finite(j_max):
    """A j_max that is not positive and finite is JmError
    jmlNegJmaxError (53) about field "j_max", whatever the profile."""
    for profile in ["TylerB", "TylerA"]:
        with pytest.raises(jm.JmError) as e:
            jm.plan(profile, 0.01, [step(j_max=j_max)])
        assert (e.value.code, e.value.name, e.value.field) == (53, "jmlNegJmaxError", "j_max")
        assert "j_max must be positive and finite" in str(e.value)


# ---- Position limits ------------------------------------------------------


def test_position_limits_keep_the_path_inside():
    """From 0.6 units/s toward 1, the fastest TylerB plan overshoots to
    above 2.12; with p_max = 2 the plan is longer and every sampled
    position, every table row and the plan's range stay within [0, 2]
    (to the library's rounding at the bound 2: 4 ulps of 2 and 64 of its
    reach, 2)."""
    free = jm.plan("TylerB", 0.01, [step(v0=0.6)])
    assert free.position_range[0, 1] > 2.12
    moves = [step(v0=0.6, p_min=0.0, p_max=2.0)]
    kept = jm.plan("TylerB", 0.01, moves)
    assert kept.duration > free.duration
    slack = 68 * math.ulp(2.0)
    p, _, _, _ = kept.eval(samples(kept))
    assert p.min() >= -slack and p.max() <= 2.0 + slack
    lo, hi = kept.position_range[0]
    assert kept.position_range.shape == (1, 2)
    assert lo == 0.0 and hi <= 2.0
    # The sampled path reaches the range's top (the range is the path's).
    assert p.max() >= hi - 1e-6
    _, P, _, _ = jm.fastest("TylerB", 0.01, moves).table()
    assert P.min() >= -slack and P.max() <= 2.0 + slack


def test_a_hopeless_start_is_refused():
    """It needs 1.8 units to stop from 0.6 units/s: below that no plan
    stays inside, JmError jmlOutsideError (55) about "v0"."""
    with pytest.raises(jm.JmError) as e:
        jm.fastest("TylerB", 0.01, [step(v0=0.6, p_min=0.0, p_max=1.7)])
    assert (e.value.code, e.value.name, e.value.field, e.value.axis) == (55, "jmlOutsideError", "v0", 0)
    assert "carries the path past a position limit" in str(e.value)


def test_a_given_time_that_leaves_the_limits_is_refused():
    """with_duration at the unlimited plan's time leaves p_max = 2: the
    library refuses it about "t_total" rather than lengthen a time given."""
    free = jm.plan("TylerB", 0.01, [step(v0=0.6)])
    with pytest.raises(jm.JmError) as e:
        jm.with_duration("TylerB", 0.01, [step(v0=0.6, p_min=0.0, p_max=2.0)], free.duration)
    assert (e.value.name, e.value.field) == ("jmlOutsideError", "t_total")


@pytest.mark.parametrize(
    "limits,field",
    [((2.0, 1.0), None), ((math.nan, 2.0), None), ((0.5, 2.0), "p0"), ((-1.0, 0.5), "pf")],
)
def test_bad_position_limits(limits, field):
    """Limits that are reversed or NaN, or that leave out p0 or pf:
    JmError jmlPosLimitsError (54), about the end outside where one is."""
    lo, hi = limits
    with pytest.raises(jm.JmError) as e:
        jm.plan("TylerB", 0.01, [step(p_min=lo, p_max=hi)])
    assert (e.value.code, e.value.name, e.value.field) == (54, "jmlPosLimitsError", field)


def test_a_bound_on_one_side():
    """One side alone, or the other infinite, is a bound on that side only:
    from 0.6 toward 1, TylerB overshoots to about 2.12; p_max=2.0 alone
    holds it below 2 in the time the pair (0, 2) takes, the lower side
    never binding; the Move reports the missing side as None, and its repr
    and pickle make the same Move again."""
    above = step(v0=0.6, p_max=2.0)
    assert (above.p_min, above.p_max) == (None, 2.0)
    assert step(v0=0.6, p_min=-math.inf, p_max=2.0) == above
    assert eval(repr(above), {"jm": jm}) == above
    assert pickle.loads(pickle.dumps(above)) == above
    pair = jm.plan("TylerB", 0.01, [step(v0=0.6, p_min=0.0, p_max=2.0)])
    plan = jm.plan("TylerB", 0.01, [above])
    assert plan.duration == pair.duration > 11.66 + 0.005
    assert plan.position_range[0, 1] <= 2.0
    # Both sides infinite: no limits at all.
    assert step(v0=0.6, p_min=-math.inf, p_max=math.inf) == step(v0=0.6)


# ---- Sync modes -----------------------------------------------------------

LINE = [
    jm.Move(0.0, 1.0, v_max=0.67, a_max=0.2),
    jm.Move(5.0, 3.0, v_max=0.5, a_max=0.3),
    jm.Move(-1.0, -0.5, v_max=0.2, a_max=0.05),
]


def off_line(p):
    """Each row's distance from the straight line from the start to the
    target in joint space, over the move's length |Δp|."""
    p0 = np.array([m.p0 for m in LINE])
    dp = np.array([m.pf - m.p0 for m in LINE])
    rel = p.reshape(-1, len(LINE)) - p0
    s = rel @ dp / (dp @ dp)
    return np.linalg.norm(rel - np.outer(s, dp), axis=1) / np.linalg.norm(dp)


def test_phase_sync_keeps_three_axes_on_a_line():
    """With sync="phase" every sampled point of three axes of different
    limits lies on the line from start to target, to 1e-9 of |Δp|, and so
    does every table row; the header says "phase". With "time" (each axis
    its own three-region motion) the path leaves the line by far more."""
    plan = jm.plan("TylerB", 0.01, LINE, sync="phase")
    assert plan.sync == "phase"
    p, _, _, _ = plan.eval(samples(plan, 4001))
    assert off_line(p).max() <= 1e-9
    t = jm.fastest("TylerB", 0.01, LINE, sync=jm.Sync.PHASE)
    assert t.sync == "phase" and t.duration == plan.duration
    _, P, _, _ = t.table()
    assert off_line(P).max() <= 1e-9
    timed = jm.plan("TylerB", 0.01, LINE)
    assert timed.sync == "time"
    p, _, _, _ = timed.eval(samples(timed, 4001))
    assert off_line(p).max() > 1e-3
    # Every axis keeps its own limits.
    _, v, a, _ = plan.eval(samples(plan, 4001))
    for i, m in enumerate(LINE):
        assert np.abs(v[:, i]).max() <= m.v_max * (1 + 1e-12)
        assert np.abs(a[:, i]).max() <= m.a_max * (1 + 1e-12)


def test_phase_falls_back_to_time_where_no_line_applies():
    """A start velocity off the line cannot be one line: the request runs
    as "time", bit for bit, and .sync says so."""
    ms = [LINE[0], jm.Move(5.0, 3.0, v_max=0.5, a_max=0.3, v0=0.1)]
    phase = jm.fastest("TylerB", 0.01, ms, sync="phase")
    time = jm.fastest("TylerB", 0.01, ms)
    assert phase.sync == "time"
    assert np.array_equal(phase.table()[1], time.table()[1])


def test_sync_none_gives_each_axis_its_own_duration():
    """With sync="none" each axis runs at its own fastest time (as alone),
    the trajectory lasts the longest, and a shorter axis holds its end
    state after its own time; with "time" every axis has the common T."""
    ms = [step(), jm.Move(0.0, 0.25, **STEP)]
    own = [jm.fastest_time("TylerA", 0.1, [m]) for m in ms]
    assert own[0] != own[1]
    t = jm.fastest("TylerA", 0.1, ms, sync="none")
    assert t.sync == "none"
    assert [h.duration for h in t.headers] == pytest.approx(own, abs=1e-12)
    assert t.duration == pytest.approx(max(own), abs=1e-12)
    assert jm.fastest_time("TylerA", 0.1, ms, sync="none") == t.duration
    plan = jm.plan("TylerA", 0.1, ms, sync="none")
    assert plan.axis_durations.tolist() == pytest.approx(own, abs=1e-12)
    p, v, _, _ = plan.eval([own[1] + 0.05, plan.duration])
    assert p[:, 1].tolist() == [0.25, 0.25] and v[:, 1].tolist() == [0.0, 0.0]
    common = jm.fastest("TylerA", 0.1, ms)
    assert common.sync == "time"
    assert [h.duration for h in common.headers] == [common.duration] * 2
    assert jm.plan("TylerA", 0.1, ms).axis_durations.tolist() == [common.duration] * 2


def test_a_given_time_is_every_axis_s():
    """with_duration (and plan with a duration) with sync="none": the time
    given is common, so it runs as "time"."""
    ms = [step(), jm.Move(0.0, 0.25, **STEP)]
    assert jm.with_duration("TylerA", 0.1, ms, 6.0, sync="none").sync == "time"
    assert jm.plan("TylerA", 0.1, ms, duration=6.0, sync="none").sync == "time"


@pytest.mark.parametrize("call", ["fastest", "fastest_time", "plan"])
def test_a_bad_sync_is_a_value_error_listing_the_choices(call):
    """A string that is no mode: ValueError naming it and the three
    choices; a value that is not a str: TypeError."""
    f = getattr(jm, call)
    with pytest.raises(ValueError) as e:
        f("TylerB", 0.1, [step()], sync="Phase!")
    msg = str(e.value)
    assert "'Phase!'" in msg or '"Phase!"' in msg
    for choice in ['"time"', '"phase"', '"none"']:
        assert choice in msg, msg
    with pytest.raises(TypeError):
        f("TylerB", 0.1, [step()], sync=1)
    with pytest.raises(ValueError, match="expected jm.Sync"):
        jm.with_duration("TylerB", 0.1, [step()], 7.0, sync="fast")


def test_sync_takes_the_enum_and_its_values():
    """jm.Sync's members are their values."""
    a = jm.fastest("TylerB", 0.1, LINE, sync=jm.Sync.PHASE)
    b = jm.fastest("TylerB", 0.1, LINE, sync="phase")
    assert a == b and a.sync == jm.Sync.PHASE
    assert [s.value for s in jm.Sync] == ["time", "phase", "none"]


# ---- Value semantics ------------------------------------------------------


def test_move_value_semantics_with_the_limits():
    """The new arguments are part of a Move's value: ==, hash, repr (the
    call that makes it again), pickle and copy keep them, and a Move
    differing only in them is another value."""
    m = step(j_max=0.05, p_min=-0.5, p_max=1.5)
    assert (m.j_max, m.p_min, m.p_max) == (0.05, -0.5, 1.5)
    assert step().j_max is None and step().p_min is None and step().p_max is None
    assert repr(m) == (
        "jm.Move(p0=0.0, pf=1.0, v_max=0.67, a_max=0.2, v0=0.0, vf=0.0, af=0.0, "
        "j_max=0.05, p_min=-0.5, p_max=1.5)"
    )
    again = eval(repr(m))
    assert again == m and hash(again) == hash(m)
    assert pickle.loads(pickle.dumps(m)) == m and copy.deepcopy(m) == m
    for other in [step(), step(j_max=0.05), step(p_min=-0.5, p_max=1.5), step(j_max=0.06, p_min=-0.5, p_max=1.5),
                  step(j_max=0.05, p_min=-0.5, p_max=1.25)]:
        assert other != m
    assert step(p_min=-0.0, p_max=1.5) == step(p_min=0.0, p_max=1.5)
    assert hash(step(p_min=-0.0, p_max=1.5)) == hash(step(p_min=0.0, p_max=1.5))
    # A jerk limit and an a0 of the same number are different values.
    assert step(a0=0.05) != step(j_max=0.05)


def test_trajectories_and_plans_keep_their_sync():
    """A trajectory and a plan pickle with the sync asked for, and compare
    by it: the same moves with "none" and with "time" are different
    values. A pickle made before sync= (without it) still loads, as
    "time"."""
    ms = [step(), jm.Move(0.0, 0.25, **STEP)]
    for make in (jm.fastest, jm.plan):
        none = make("TylerA", 0.1, ms, sync="none")
        back = pickle.loads(pickle.dumps(none))
        assert back == none and back.sync == "none"
        assert none != make("TylerA", 0.1, ms)
    for t in (jm.fastest("TylerA", 0.1, ms), jm.plan("TylerA", 0.1, ms)):
        remake, args = t.__reduce__()
        assert args[-2] == "time"
        assert remake(*args[:-2], args[-1]) == t
