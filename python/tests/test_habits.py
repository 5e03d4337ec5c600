"""The package's Python habits: array-likes wherever numbers are meant,
immutable values with ==, hash and a round-tripping repr, trajectories and
plans that pickle and copy bit for bit, jm.__version__, typed headers, the
exact duration, the pretest without a configuration, the search rules and
the numeric-domain check."""

import copy
import dataclasses
import importlib.metadata
import math
import pathlib
import pickle
import re

import numpy as np
import pytest

import jm

ROOT = pathlib.Path(__file__).resolve().parents[2]
TABLE = ROOT / "examples" / "limb_scan.csv"
CFG = ROOT / "examples" / "limits.toml"


def step(**kw):
    return jm.Move(0.0, 1.0, v_max=0.67, a_max=0.2, **kw)


def same_arrays(xs, ys):
    """Equal shapes and every element the same double (NaN as NaN)."""
    xs, ys = list(xs), list(ys)
    assert len(xs) == len(ys)
    for x, y in zip(xs, ys):
        assert x.shape == y.shape and x.dtype == y.dtype
        assert np.array_equal(x.view(np.uint64), y.view(np.uint64))


# ---- Inputs: any sequence or array-like ----------------------------------


def test_trajectory_eval_takes_any_array_like():
    t = jm.fastest("TylerB", 0.1, [step(), jm.Move(2.0, -1.0, 0.5, 0.3)])
    times = [0.0, 0.5, 3.0, 9.0]  # exact in float32 too
    ref = t.eval(np.array(times))
    assert all(x.shape == (4, 2) for x in ref)
    # Lists, tuples, integer and float32 arrays, strided and reversed views
    # and broadcast views are the same numbers, read as float64.
    same_arrays(t.eval(times), ref)
    same_arrays(t.eval(tuple(times)), ref)
    same_arrays(t.eval(np.array(times, dtype=np.float32)), ref)
    wide = np.array([0.0, -1.0, 0.5, -1.0, 3.0, -1.0, 9.0, -1.0])
    same_arrays(t.eval(wide[::2]), ref)
    same_arrays(t.eval(np.array(times[::-1])[::-1]), ref)
    ints = t.eval([0, 3])
    same_arrays(ints, t.eval([0.0, 3.0]))
    bcast = t.eval(np.broadcast_to(0.55, (3,)))
    same_arrays(bcast, t.eval([0.55, 0.55, 0.55]))
    # A number (Python or numpy, or a 0-D array) is one time, as [number].
    for one in (0.55, np.float64(0.55), np.array(0.55)):
        same_arrays(t.eval(one), t.eval([0.55]))


def test_eval_of_any_shape_adds_the_axis_dimension():
    """Times of shape S give arrays of shape S + (n_axes,), element (i, j,
    ..., k) the value of axis k at times[i, j, ...]."""
    t = jm.fastest("TylerB", 0.1, [step(), jm.Move(2.0, -1.0, 0.5, 0.3)])
    plan = jm.plan("TylerB", 0.1, [step(), jm.Move(2.0, -1.0, 0.5, 0.3)])
    grid = np.linspace(-1.0, 9.0, 24).reshape(2, 3, 4)
    for f, count in ((t.eval, 3), (plan.eval, 4)):
        out = f(grid)
        assert len(out) == count and all(x.shape == (2, 3, 4, 2) for x in out)
        flat = f(grid.ravel())
        same_arrays([x.reshape(-1, 2) for x in out], flat)
        assert all(x.shape == (2, 2, 2) for x in f(np.zeros((2, 2))))
        assert all(x.shape == (1, 2, 2) for x in f([[0.0, 1.0]]))
        assert all(x.shape == (0, 2) for x in f([]))
        assert all(x.shape == (3, 0, 2) for x in f(np.zeros((3, 0))))


def test_bad_times_are_clear_errors():
    t = jm.fastest("TylerA", 0.1, [step()])
    for bad in (None, "0.5", b"0.5"):
        with pytest.raises(TypeError, match="^times must be a number or an array-like of numbers, not "):
            t.eval(bad)
    with pytest.raises(ValueError, match="^times: could not convert string to float"):
        t.eval(["x"])
    with pytest.raises(ValueError, match="^times: "):
        t.eval([[0.0, 1.0], [2.0]])  # ragged
    with pytest.raises(TypeError, match="^times: "):
        t.eval([step()])
    with pytest.raises(jm.JmError) as e:
        t.eval(np.array([[0.0, math.nan]]))
    assert e.value.name == "jmpEvalError" and math.isnan(e.value.time)


def test_posicast_takes_any_pair():
    ref = jm.Move(0.0, 1.0, 0.67, 0.2, posicast=(0.8, 0.0))
    for pair in ([0.8, 0.0], np.array([0.8, 0.0]), (0.8, 0)):
        m = jm.Move(0.0, 1.0, 0.67, 0.2, posicast=pair)
        assert m == ref and m.posicast == (0.8, 0.0) and isinstance(m.posicast, tuple)
    a = jm.fastest("TylerA", 0.02, [ref])
    b = jm.fastest("TylerA", 0.02, [jm.Move(0.0, 1.0, 0.67, 0.2, posicast=[0.8, 0.0])])
    assert a == b
    same_arrays(a.table(), b.table())
    with pytest.raises(ValueError, match=r"^posicast: give two numbers \(period, zeta\), not 3$"):
        jm.Move(0.0, 1.0, 0.67, 0.2, posicast=[0.8, 0.0, 1.0])
    for bad in ("ab", 0.8, [0.8, "x"]):
        with pytest.raises(TypeError, match=r"^posicast must be \(period, zeta\), two numbers"):
            jm.Move(0.0, 1.0, 0.67, 0.2, posicast=bad)


def test_the_other_calls_take_array_likes_of_any_shape():
    zv = jm.shaper("zv", period=1.0)
    ratios = np.array([[0.9, 1.0], [1.1, 2.0]])
    s = zv.sensitivity(ratios)
    assert s.shape == (2, 2)
    same_arrays([s.ravel()], [zv.sensitivity(ratios.ravel())])
    same_arrays([zv.sensitivity(1.1)], [zv.sensitivity([1.1])])
    t = jm.fastest("TylerA", 0.02, [step()])
    plant = jm.sim.Plant(period=1.0)
    x, y = jm.sim.respond(t, plant, np.linspace(0.0, 6.0, 6).reshape(2, 3))
    assert x.shape == y.shape == (2, 3)
    x1, y1 = jm.sim.respond(t, plant, np.linspace(0.0, 6.0, 6))
    same_arrays([x.ravel(), y.ravel()], [x1, y1])
    assert jm.robust(np.array([0.9, 1.1])) == jm.robust([0.9, 1.1]) == jm.robust((0.9, 1.1))
    assert jm.hirdls.safe(CFG, state=np.array([40000.0, -10000, 35000, 0])) == jm.hirdls.safe(
        CFG, state=(40000, -10000, 35000, 0))


# ---- Immutable values ------------------------------------------------------


def moves_to_round_trip():
    zv, ei = jm.shaper("zv", period=1.0), jm.shaper("ei", period=0.4, zeta=0.05, vtol=0.1)
    return [
        jm.Move(0, 1, 1, 1),
        step(v0=0.1, vf=-0.05, af=0.01, a0=-0.02),
        step(posicast=(1.0, 0.05)),
        step(posicast=(0.0, 0.0)),
        step(shaper=zv),
        step(shaper=[zv, ei]),
        step(shaper=zv * ei * jm.shaper("zvd", frequency=3.0, vtol=0.2)),
        jm.Move(-0.0, 1e300, 1e-7, 1.0000000000000002, v0=0.1 + 0.2),
        jm.Move(0.0, math.inf, 1.0, -math.inf),
    ]


def test_moves_are_values():
    a, b = jm.Move(0, 1, 1, 1), jm.Move(0.0, 1.0, 1.0, 1.0)
    assert a == b and not a != b and hash(a) == hash(b) and len({a, b}) == 1
    assert a != jm.Move(0, 1, 1, 2) and a != step() and a != "Move"
    assert a == jm.Move(-0.0, 1, 1, 1) and hash(a) == hash(jm.Move(-0.0, 1, 1, 1))
    # A NaN equals nothing, as float('nan') does.
    nan = jm.Move(0.0, math.nan, 1.0, 1.0)
    assert nan != jm.Move(0.0, math.nan, 1.0, 1.0)
    # Each argument tells them apart, the shaper's design and tolerance too.
    base = dict(p0=0.0, pf=1.0, v_max=0.67, a_max=0.2)
    variants = [dict(v0=0.1), dict(vf=0.1), dict(af=0.1), dict(a0=0.0), dict(posicast=(1.0, 0.0)),
                dict(shaper=jm.shaper("zv", period=1.0)), dict(shaper=jm.shaper("zv", period=1.0, vtol=0.1))]
    made = [jm.Move(**base)] + [jm.Move(**base, **v) for v in variants]
    assert all(x == y if i == j else x != y for i, x in enumerate(made) for j, y in enumerate(made))


def test_moves_are_immutable():
    m = step(posicast=(1.0, 0.0))
    for field in ("p0", "pf", "v_max", "a_max", "v0", "vf", "af", "posicast", "shaper", "a0"):
        with pytest.raises(AttributeError):
            setattr(m, field, 2.0)
    assert m == step(posicast=(1.0, 0.0))


@pytest.mark.parametrize("m", moves_to_round_trip(), ids=repr)
def test_a_moves_repr_pickle_and_copies_round_trip(m):
    r = repr(m)
    assert r.startswith("jm.Move(p0=")
    back = eval(r, {"jm": jm})
    assert back == m and hash(back) == hash(m) and repr(back) == r
    for got in (pickle.loads(pickle.dumps(m)), copy.copy(m), copy.deepcopy(m)):
        assert got == m and repr(got) == r
    # The same trajectory, bit for bit, when it can be made.
    try:
        t = jm.fastest("TylerA", 0.01, [m])
    except jm.JmError:
        return
    same_arrays(t.table(), jm.fastest("TylerA", 0.01, [back]).table())


def test_a_nan_moves_repr_reads_back():
    m = jm.Move(0.0, math.nan, 1.0, 1.0, a0=math.nan)
    back = eval(repr(m), {"jm": jm})
    assert "float('nan')" in repr(m) and math.isnan(back.pf) and math.isnan(back.a0)


def every_shaper():
    for period, zeta in ((1.0, 0.0), (0.37, 0.1)):
        yield from (s for s in jm.shapers(period=period, zeta=zeta, vtol=0.08) if s is not None)
        yield from (s for s in jm.shapers(period=period, zeta=zeta) if s is not None)
    yield jm.robust((0.9, 1.1))[0]
    yield jm.robust((0.5, 0.6), (0.0, 0.1), vtol=0.1)[0]
    yield jm.shaper("zv", period=1.0) * jm.shaper("ei", period=0.4, vtol=0.1)


def test_shapers_are_values_whose_repr_and_pickle_round_trip():
    for s in every_shaper():
        for back in (eval(repr(s), {"jm": jm}), pickle.loads(pickle.dumps(s)), copy.deepcopy(s)):
            assert back == s and hash(back) == hash(s) and repr(back) == repr(s)
            same_arrays([back.times, back.amplitudes], [s.times, s.amplitudes])
            assert (back.name, back.design_period, back.zeta, back.vtol) == (s.name, s.design_period, s.zeta, s.vtol)
            if not isinstance(s.name, tuple):
                assert back.band() == s.band()
    zv, zvd = jm.shaper("zv", period=1.0), jm.shaper("zvd", period=0.4)
    assert zv == jm.shaper("zv", frequency=1.0) and zv != zvd and zv != jm.shaper("zv", period=1.0, vtol=0.1)
    assert zv * zvd != zvd * zv and zv * zvd == jm.shaper("zv", period=1.0) * jm.shaper("zvd", period=0.4)
    # The default tolerance is not shown; another one is, as it changes band().
    assert repr(zv) == 'jm.shaper("zv", period=1.0, zeta=0.0)'
    assert repr(jm.shaper("zv", period=1.0, vtol=0.1)) == 'jm.shaper("zv", period=1.0, zeta=0.0, vtol=0.1)'
    with pytest.raises(AttributeError):
        zv.name = "zvd"


def test_plants_are_values():
    p = jm.sim.Plant(frequency=2.0, qd=0.05)
    assert repr(p).startswith("jm.sim.Plant(period=0.5, zeta=")
    for back in (eval(repr(p), {"jm": jm}), pickle.loads(pickle.dumps(p)), copy.deepcopy(p)):
        assert back == p and hash(back) == hash(p)
    assert p != jm.sim.Plant(period=0.5) and jm.sim.Plant(period=0.5) == jm.sim.Plant(frequency=2.0)


# ---- Trajectories and plans pickle and copy ---------------------------------


def trajectories():
    zv = jm.shaper("zv", period=1.0)
    coast = [jm.Move(0.0, 0.3, v_max=0.67, a_max=0.2, v0=0.6, vf=0.6)]
    return {
        "plain": jm.fastest("TylerA", 0.1, [step()]),
        "two axes, tf": jm.fastest("TylerB", 0.02, [step(vf=0.01), jm.Move(5.0, 4.0, 0.33, 0.2)], tf=9.0),
        "posicast": jm.fastest("TylerA", 0.02, [step(posicast=(1.0, 0.02))]),
        "shaped": jm.fastest("SvH3", 0.01, [step(shaper=[zv, jm.shaper("zvd", period=0.4)])]),
        "from a state": jm.fastest("SvH4", 0.01, [step(v0=0.1, a0=0.15)]),
        "TylerC": jm.fastest("TylerC", 0.05, [step(af=0.01)]),
        "with_duration": jm.with_duration("TylerA", 0.1, [step()], 0.7 * 10),
        "shortest": jm.fastest("TylerA", 0.1, coast, rule=jm.SearchRule.SHORTEST),
        "plan table": jm.plan("TylerB", 0.1, [step(v0=0.1, a0=0.1)], duration=9.0).table(),
        "demo": jm.demo(),
    }


@pytest.mark.parametrize("name", list(trajectories()))
def test_trajectories_pickle_and_copy_bit_for_bit(name):
    t = trajectories()[name]
    times = np.concatenate([np.linspace(-1.0, t.duration + 1.0, 997), [t.duration, t.t_first]])
    for proto in range(pickle.HIGHEST_PROTOCOL + 1):
        for got in (pickle.loads(pickle.dumps(t, protocol=proto)), copy.deepcopy(t), copy.copy(t)):
            assert got == t and hash(got) == hash(t)
            assert (got.duration, got.n_t, got.dt, got.t_first, got.regions) == (
                t.duration, t.n_t, t.dt, t.t_first, t.regions)
            assert got.headers == t.headers
            same_arrays(got.table(), t.table())
            same_arrays(got.eval(times), t.eval(times))
            assert got.print("x", 5) == t.print("x", 5)
    plant = jm.sim.Plant(period=1.0)
    again = pickle.loads(pickle.dumps(t))
    assert jm.sim.residuals(again, plant) == jm.sim.residuals(t, plant)


def test_trajectory_equality_is_the_request_and_the_table():
    a = jm.fastest("TylerA", 0.1, [step()])
    assert a == jm.fastest("TylerA", 0.1, [step()]) == jm.plan("TylerA", 0.1, [step()]).table()
    assert a != jm.fastest("TylerB", 0.1, [step()]) and a != jm.fastest("TylerA", 0.05, [step()])
    # The same table from another rule is another request.
    assert a != jm.fastest("TylerA", 0.1, [step()], rule="shortest")
    assert a != "a trajectory" and len({a, jm.fastest("TylerA", 0.1, [step()])}) == 1


def test_plans_pickle_and_copy_bit_for_bit():
    zv = jm.shaper("zv", period=1.0)
    plans = [
        jm.plan("TylerB", 0.01, [step(v0=0.1, a0=0.15), jm.Move(2.0, -1.0, 0.5, 0.3)]),
        jm.plan("SvH3", 0.01, [step(shaper=zv)], duration=8.0),
        jm.plan("TylerA", 0.02, [step(posicast=(1.0, 0.0))], tf=2.0),
        jm.plan("TylerA", 0.1, [jm.Move(0.0, 0.3, 0.67, 0.2, v0=0.6, vf=0.6)], rule=jm.SearchRule.SHORTEST),
    ]
    for plan in plans:
        times = np.linspace(-1.0, plan.duration + 1.0, 1001)
        for got in (pickle.loads(pickle.dumps(plan)), copy.deepcopy(plan), copy.copy(plan)):
            assert got == plan and hash(got) == hash(plan)
            assert (got.duration, got.dt, got.profile, got.n_axes) == (plan.duration, plan.dt, plan.profile, plan.n_axes)
            same_arrays(got.eval(times), plan.eval(times))
            assert got.table() == plan.table()
    assert plans[3].duration == 0.5
    assert plans[0] != plans[1] and plans[0] == jm.plan("TylerB", 0.01, [step(v0=0.1, a0=0.15), jm.Move(2.0, -1.0, 0.5, 0.3)])


def test_an_unpickled_table_that_differs_is_refused():
    """A pickle carries a fingerprint of the table (or the plan's motion):
    one that another computation would not reproduce is a ValueError, not
    a different trajectory under the same name."""
    t = jm.fastest("TylerA", 0.1, [step()])
    remake, args = t.__reduce__()
    assert remake(*args) == t
    with pytest.raises(ValueError, match="pickled trajectory's table is not the one"):
        remake(*args[:-1], args[-1] ^ 1)
    plan = jm.plan("TylerA", 0.1, [step()])
    remake, args = plan.__reduce__()
    assert remake(*args) == plan
    with pytest.raises(ValueError, match="pickled plan is not the one"):
        remake(*args[:-1], args[-1] ^ 1)


def test_online_is_not_a_value():
    """The online planner holds the state of a running loop: it neither
    pickles nor compares by value (no habit asks it to)."""
    online = jm.Online("TylerB", 0.01, v_max=[0.67], a_max=[0.2])
    with pytest.raises(TypeError):
        pickle.dumps(online)


# ---- __version__ ------------------------------------------------------------


def test_version_is_the_packages():
    pyproject = (ROOT / "python" / "pyproject.toml").read_text()
    cargo = (ROOT / "python" / "Cargo.toml").read_text()
    version = re.search(r'^version = "([^"]+)"', pyproject, re.M).group(1)
    assert jm.__version__ == version
    assert re.search(r'^version = "([^"]+)"', cargo, re.M).group(1) == version
    assert importlib.metadata.version("jm-trajectories") == version


# ---- Typed headers ------------------------------------------------------------


def test_headers_are_frozen_dataclasses():
    t = jm.demo()
    h = t.headers
    assert all(isinstance(x, jm.AxisHeader) for x in h) and len(h) == 2
    assert [f.name for f in dataclasses.fields(jm.AxisHeader)] == [
        "slowest", "v0", "pf", "vf", "af", "x", "y", "a1", "v2", "a3", "peak_jerk", "duration"]
    assert h[0].slowest is True and h[1].slowest is False
    assert all(isinstance(getattr(h[0], f), float)
               for f in ("v0", "pf", "vf", "af", "x", "y", "a1", "v2", "a3", "peak_jerk", "duration"))
    # Every axis of the memo's demonstration runs to its common T.
    assert [x.duration for x in h] == [t.duration] * 2
    # The memo's demonstration: axis 0's target moved on to T = 9.9 s.
    assert h[0].pf == pytest.approx(106.603651, abs=1e-9) and h[0].vf == 0.003625
    with pytest.raises(dataclasses.FrozenInstanceError):
        h[0].a1 = 0.0
    # Read by name as the dicts of earlier versions were; compared by value.
    assert h[0]["a1"] == h[0].a1 and h[0]["slowest"] is True
    with pytest.raises(KeyError):
        h[0]["b1"]
    assert t.headers == jm.demo().headers and h[0] != h[1]
    assert dataclasses.asdict(h[0])["v2"] == h[0].v2
    assert eval(repr(h[0]), {"jm": jm}) == h[0]


# ---- duration ---------------------------------------------------------------


def test_duration_is_the_rust_product_of_steps_and_dt():
    """T is n_t * dt computed once, as the Rust side computes and solves at
    it: 7 steps of 0.1 are 7 * 0.1 = 0.7000000000000001 in IEEE arithmetic
    (0.1 is not a tenth in binary), and Python shows that double."""
    t = jm.fastest("TylerA", 0.1, [jm.Move(0.0, 0.1, 1.0, 1.0)])
    assert t.n_t == 7 and t.duration == 7 * 0.1 and repr(t.duration) == "0.7000000000000001"
    assert jm.fastest_time("TylerA", 0.1, [jm.Move(0.0, 0.1, 1.0, 1.0)]) == t.duration
    assert jm.plan("TylerA", 0.1, [jm.Move(0.0, 0.1, 1.0, 1.0)]).duration == t.duration
    for dt in (0.1, 0.02, 0.001, 1 / 3, 0.07):
        for profile in ("TylerA", "TylerB", "SvH4"):
            t = jm.fastest(profile, dt, [step(), jm.Move(1.0, -2.0, 0.4, 0.3)])
            assert t.duration == t.n_t * dt
            assert jm.fastest_time(profile, dt, [step(), jm.Move(1.0, -2.0, 0.4, 0.3)]) == t.duration
            times = t.table()[0]
            # Each time is t_first + j * dt, one product, never a running sum.
            assert np.array_equal(times, t.t_first + np.arange(t.n_t + 1) * dt)
            assert times[-1] == t.t_first + t.duration


def test_a_given_duration_is_kept_and_the_table_counts_its_steps():
    """with_duration(t) solves at t as given; its table has n_t = t/dt rows
    and its duration is n_t * dt, which may differ from t in the last bit.
    A plan of a given duration reports it as given."""
    t = jm.with_duration("TylerA", 0.1, [jm.Move(0.0, 0.1, 1.0, 1.0)], 0.7)
    assert t.n_t == 7 and t.duration == 7 * 0.1 != 0.7
    plan = jm.plan("TylerA", 0.1, [jm.Move(0.0, 0.1, 1.0, 1.0)], duration=0.7)
    assert plan.duration == 0.7 and plan.table().duration == 7 * 0.1


# ---- The pretest without a configuration ---------------------------------------


def test_pretest_without_a_config_reports_the_motion(tmp_path):
    """Without a configuration the report is the motion alone, the table
    starting at rest at 0: the same figures as a configuration without
    [initial] gives, and none of what needs one (violations, power)."""
    at_rest = "\n".join(line for line in CFG.read_text().splitlines()
                        if not line.startswith(("[initial]", "az = ", "el = ")))
    assert "[initial]" not in at_rest and "[az]" in at_rest and "min = " in at_rest
    cfg = tmp_path / "at_rest.toml"
    cfg.write_text(at_rest)
    for profile in ("const", "sine-bell", "versine"):
        full = jm.hirdls.pretest(TABLE, cfg, profile=profile)
        alone = jm.hirdls.pretest(TABLE, profile=profile)
        assert set(alone) == {"profile", "duration", "axes"}
        assert (alone["profile"], alone["duration"]) == (full["profile"], full["duration"])
        for axis in ("az", "el"):
            want = {k: v for k, v in full["axes"][axis].items() if k != "avg_power"}
            assert alone["axes"][axis] == want
            assert list(alone["axes"][axis]) == list(want)
        assert full["violations"]  # the example's limits are passed; the motion alone says nothing of them
    assert jm.hirdls.pretest(TABLE, None) == jm.hirdls.pretest(TABLE)
    with pytest.raises(ValueError, match="no/such.csv"):
        jm.hirdls.pretest("no/such.csv")


def test_pretest_from_a_given_start_equals_the_configurations(tmp_path):
    """initial= is the start a configuration's [initial] gives: the example
    table, which starts at el = -20000 (examples/limits.toml), reports the
    configuration's peaks from initial=(0, -20000), not the jump from 0
    that the table at rest at 0 shows; both forms of initial agree, and a
    start given beside a configuration, or of the wrong length, is refused."""
    for profile in ("const", "versine"):
        full = jm.hirdls.pretest(TABLE, CFG, profile=profile)
        given = jm.hirdls.pretest(TABLE, initial=(0.0, -20000.0), profile=profile)
        assert given == jm.hirdls.pretest(TABLE, initial=[0.0, -20000.0, 0.0, 0.0], profile=profile)
        for axis in ("az", "el"):
            want = {k: v for k, v in full["axes"][axis].items() if k != "avg_power"}
            assert given["axes"][axis] == want
    from_zero = jm.hirdls.pretest(TABLE)
    el_given = jm.hirdls.pretest(TABLE, initial=(0.0, -20000.0))["axes"]["el"]["peak_accel"]
    assert from_zero["axes"]["el"]["peak_accel"] > 10 * el_given
    with pytest.raises(ValueError, match="initial: .* gives the start in its \\[initial\\]"):
        jm.hirdls.pretest(TABLE, CFG, initial=(0.0, 0.0))
    with pytest.raises(ValueError, match="initial: give \\(az, el\\) or"):
        jm.hirdls.pretest(TABLE, initial=(1.0, 2.0, 3.0))


def test_a_table_s_text_for_its_path_is_named_so():
    """The table's text passed for its path is refused in one line, not
    echoed back as a file name that does not exist."""
    text = TABLE.read_text()
    with pytest.raises(ValueError) as e:
        jm.hirdls.pretest(text)
    assert str(e.value) == (
        f"expected a path to a file, got text of {len(text.splitlines())} lines "
        "(write it to a file and pass the path)"
    )


def test_the_example_config_is_usable(tmp_path):
    cfg = tmp_path / "example.toml"
    cfg.write_text(jm.hirdls.EXAMPLE_CONFIG)
    report = jm.hirdls.pretest(TABLE, cfg)
    assert set(report) == {"profile", "duration", "axes", "violations"}
    assert "rate_max = 20000.0" in jm.hirdls.EXAMPLE_CONFIG


# ---- Search rules and the numeric domain -------------------------------------


def test_search_rules():
    assert [r.value for r in jm.SearchRule] == ["memo", "shortest", "literal"]
    assert jm.SearchRule("shortest") is jm.SearchRule.SHORTEST and jm.SearchRule.SHORTEST == "shortest"
    coast = [jm.Move(0.0, 0.3, v_max=0.67, a_max=0.2, v0=0.6, vf=0.6)]
    # Feasible from 0.48 s to 0.52 s, then from 11.48 s: the memo's doubling
    # never lands in the first window.
    memo = jm.fastest_time("TylerA", 0.1, coast)
    assert memo == pytest.approx(11.5, abs=1e-9) and memo == jm.fastest_time("TylerA", 0.1, coast, rule="memo")
    assert jm.fastest_time("TylerA", 0.1, coast, rule=jm.SearchRule.SHORTEST) == 0.5
    assert jm.fastest("TylerA", 0.1, coast, rule="shortest").duration == 0.5
    assert jm.plan("TylerA", 0.1, coast, rule=jm.SearchRule.SHORTEST).duration == 0.5
    assert jm.fastest_time("TylerA", 0.1, coast, rule=jm.SearchRule.LITERAL) == memo
    # The 1999 search's own limit: more than its 30 trials past 2^15 steps.
    long = [step()]
    assert jm.fastest_time("TylerA", 1e-4, long) == pytest.approx(4.4722, abs=1e-9)
    with pytest.raises(jm.JmError) as e:
        jm.fastest_time("TylerA", 1e-4, long, rule=jm.SearchRule.LITERAL)
    assert e.value.name == "jmcBigKtotalError"
    with pytest.raises(ValueError, match=r'^rule "fast": expected jm.SearchRule.MEMO'):
        jm.fastest("TylerA", 0.1, long, rule="fast")


def test_the_numeric_domain_check():
    ok = step()
    assert jm.out_of_domain(0.1, [ok]) is None and jm.out_of_domain(0.1, [ok, ok], tf=3.0) is None
    assert (jm.DOMAIN_MIN, jm.DOMAIN_MAX) == (1e-100, 1e100)
    assert jm.in_domain(0.0) and jm.in_domain(-0.0) and jm.in_domain(jm.DOMAIN_MAX) and jm.in_domain(-jm.DOMAIN_MIN)
    assert not jm.in_domain(np.nextafter(jm.DOMAIN_MAX, math.inf)) and not jm.in_domain(jm.DOMAIN_MIN / 2)
    assert not any(jm.in_domain(x) for x in (math.nan, math.inf, -math.inf))
    # It names what the calls' errors name.
    cases = [
        (1e-200, [ok], 0.0, "dt"),
        (0.1, [ok], 1e101, "tf"),
        (0.1, [ok, jm.Move(0.0, 1e300, 0.67, 0.2)], 0.0, "axis 1 pf"),
        (0.1, [step(a0=1e-150)], 0.0, "axis 0 a0"),
        (0.1, [step(posicast=(1e200, 0.0))], 0.0, "axis 0 period"),
    ]
    for dt, moves, tf, name in cases:
        assert jm.out_of_domain(dt, moves, tf=tf) == name
        with pytest.raises(jm.JmError) as e:
            jm.fastest("TylerA", dt, moves, tf=tf)
        where = name.split()
        assert e.value.field == where[-1]
        assert e.value.axis == (int(where[1]) if len(where) == 3 else None)
