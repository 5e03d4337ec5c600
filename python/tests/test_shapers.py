"""pytest suite of the input shapers (jm.shaper, jm.shapers, jm.Shaper,
Move(shaper=...)): closed-form answers, the command line's `jm shapers`,
`jm calc` and `jm simulate` output, the simulator, and the errors."""

import inspect
import json
import math

import numpy as np
import pytest

import jm
from test_jm import ROOT, jm_cli

NAMES = ["zv", "zvd", "zvdd", "mzv", "ei", "2hump_ei", "3hump_ei",
         "posicast", "posicast_quarter", "posicast_double"]
STEP = ["--profile", "TylerA", "--dt", "0.02", "--p0", "0", "--pf", "1", "--v-max", "0.67", "--a-max", "0.2"]


def step(**kw):
    return jm.Move(0.0, 1.0, v_max=0.67, a_max=0.2, **kw)


def test_zv_and_zvd_closed_forms():
    zv = jm.shaper("zv", period=2.0)
    assert zv.times.dtype == np.float64 and zv.amplitudes.dtype == np.float64
    assert zv.times.tolist() == [0.0, 1.0] and zv.amplitudes.tolist() == [0.5, 0.5]
    assert zv.duration == 1.0 and zv.gain == 1.0 and zv.centroid == 0.5
    assert (zv.name, zv.design_period, zv.zeta, zv.vtol) == ("zv", 2.0, 0.0, None)
    assert zv.residual(2.0) < 1e-15
    # Away from its mode it rings: |cos(pi*P/(2Q))| at an actual period Q,
    # 1/2 at Q = 1.5 for P = 2.
    assert zv.residual(1.5) == pytest.approx(0.5, abs=1e-15)
    assert zv.residual(1.5) == pytest.approx(abs(math.cos(math.pi * 2.0 / (2 * 1.5))), abs=1e-15)
    zvd = jm.shaper("zvd", period=1.0)
    np.testing.assert_array_equal(zvd.times, [0.0, 0.5, 1.0])
    np.testing.assert_allclose(zvd.amplitudes, [0.25, 0.5, 0.25], rtol=0, atol=1e-15)
    # Damped ZV: weights 1/(1+K), K/(1+K), K = exp(-zeta*pi/sqrt(1-zeta^2)),
    # half a damped period apart; zero vibration at its own (damped) mode.
    z = 0.1
    k = math.exp(-z * math.pi / math.sqrt(1 - z * z))
    d = jm.shaper("zv", period=1.0, zeta=z)
    np.testing.assert_allclose(d.amplitudes, [1 / (1 + k), k / (1 + k)], rtol=1e-15)
    assert d.times[1] == pytest.approx(0.5 / math.sqrt(1 - z * z), rel=1e-15)
    assert d.residual(1.0) < 1e-15 and d.residual(1.0, zeta=0.0) > 1e-3


def test_zv_band_is_the_closed_form():
    lo, hi = jm.shaper("zv", period=1.0).band()
    half = 2 / math.pi * math.asin(0.05)
    assert lo == pytest.approx(1 - half, abs=1e-9) and hi == pytest.approx(1 + half, abs=1e-9)
    # A tolerance given with the shaper is the band's default.
    assert jm.shaper("zv", period=1.0, vtol=0.1).band() == jm.shaper("zv", period=1.0).band(vtol=0.1)
    # EI leaves its vtol at the mode: no band within a smaller tolerance.
    ei = jm.shaper("ei", period=1.0)
    assert ei.vtol == 0.05 and ei.residual(1.0) == pytest.approx(0.05, abs=1e-12)
    assert ei.band(vtol=0.01) is None


def test_sensitivity_is_the_residual_at_each_ratio():
    s = jm.shaper("zvd", period=1.0, zeta=0.05)
    ratios = [0.5, 0.9, 1.0, 1.2]
    v = s.sensitivity(ratios)
    assert isinstance(v, np.ndarray) and v.dtype == np.float64 and v.shape == (4,)
    for r, x in zip(ratios, v):
        assert x == s.residual(1.0 / r)
    assert s.sensitivity(np.array([], dtype=np.float64)).shape == (0,)


def test_frequency_and_period_give_the_same_shaper():
    for name in NAMES:
        a, b = jm.shaper(name, period=0.5, zeta=0.02), jm.shaper(name, frequency=2.0, zeta=0.02)
        assert np.array_equal(a.times, b.times) and np.array_equal(a.amplitudes, b.amplitudes), name
        assert a.design_period == b.design_period == 0.5


def test_the_table_is_every_design_in_order_and_equals_the_cli():
    assert jm.SHAPERS == tuple(NAMES)
    # The default tolerance is the command line's (the library's DEFAULT_VTOL).
    default = json.loads(jm_cli("shapers", "--period", "1", "--json"))["vtol"]
    for f in [jm.shaper, jm.shapers]:
        assert inspect.signature(f).parameters["vtol"].default == default == 0.05
    for zeta in ["0", "0.05"]:
        table = jm.shapers(period=1.0, zeta=float(zeta))
        assert [s.name for s in table] == NAMES
        cli = json.loads(jm_cli("shapers", "--period", "1", "--zeta", zeta, "--json"))["shapers"]
        for s, c in zip(table, cli):
            assert s.name == c["name"]
            assert s.times.tolist() == c["times"] and s.amplitudes.tolist() == c["amplitudes"], s.name
            assert s.duration == c["duration"] and s.residual(1.0) == c["residual"], s.name
            assert list(s.band()) == c["band"], s.name
            ratio = c["sensitivity"]["ratio"]
            assert s.sensitivity(ratio).tolist() == c["sensitivity"]["residual"], s.name
    # An EI design that does not exist at a damping is None in its place,
    # as the command line reports it.
    table = jm.shapers(period=1.0, zeta=0.5)
    cli = json.loads(jm_cli("shapers", "--period", "1", "--zeta", "0.5", "--json"))["shapers"]
    assert [s is None for s in table] == ["error" in c for c in cli]
    assert table[NAMES.index("3hump_ei")] is None and table[0].name == "zv"


def test_convolved_shapers():
    a, b = jm.shaper("zv", period=1.0), jm.shaper("zvd", period=0.4)
    c = a * b
    assert c.name == ("zv", "zvd") and c.design_period == (1.0, 0.4)
    assert c.zeta == (0.0, 0.0) and c.vtol == (None, None)
    assert [p.name for p in c.parts] == ["zv", "zvd"]
    assert c.duration == pytest.approx(a.duration + b.duration, abs=1e-15)
    assert c.amplitudes.sum() == pytest.approx(1.0, abs=1e-15) and len(c.times) == 6
    assert c.residual(1.0) < 1e-15 and c.residual(0.4) < 1e-15
    # Its sensitivity and band are relative to the mode given.
    assert c.sensitivity([1.0], period=0.4)[0] == c.residual(0.4)
    assert c.band(period=1.0) is not None
    with pytest.raises(ValueError, match="give period="):
        c.band()
    # Modes of different damping: the residual's zeta must be given.
    d = a * jm.shaper("zv", period=0.4, zeta=0.1)
    with pytest.raises(ValueError, match="differ in zeta: give zeta="):
        d.residual(0.4)
    assert d.residual(0.4, zeta=0.1) < 1e-15
    assert repr(c) == 'jm.shaper("zv", period=1.0, zeta=0.0) * jm.shaper("zvd", period=0.4, zeta=0.0)'
    with pytest.raises(TypeError):
        a * 2


def test_bad_input_raises_the_documented_errors():
    with pytest.raises(ValueError, match=r"^give period= or frequency=, not both$"):
        jm.shaper("zv", period=1.0, frequency=1.0)
    with pytest.raises(ValueError, match=r"^give period= \(the undamped period, s\) or frequency= \(Hz\)$"):
        jm.shaper("zv")
    with pytest.raises(ValueError, match=r"^give period="):
        jm.shapers()
    with pytest.raises(ValueError) as e:
        jm.shaper("zv", period=-1.0)
    assert str(e.value) == "zv for period -1.0, zeta 0.0: the period must be positive, from 1e-100 to 1e100"
    with pytest.raises(ValueError, match="frequency -2.0: must be positive and finite"):
        jm.shaper("zv", frequency=-2.0)
    with pytest.raises(ValueError, match="frequency nan: must be positive and finite"):
        jm.shaper("zv", frequency=float("nan"))
    for zeta in [1.0, 1.5, -0.1, float("nan")]:
        with pytest.raises(ValueError, match="the damping ratio must be 0, or from 1e-100 to below 1"):
            jm.shaper("zvd", period=1.0, zeta=zeta)
    with pytest.raises(ValueError, match="the vibration tolerance must be from 1e-100 to below 1"):
        jm.shaper("zv", period=1.0, vtol=1.0)
    with pytest.raises(ValueError) as e:
        jm.shaper("zvv", period=1.0)
    assert str(e.value) == "unknown shaper `zvv` (one of " + ", ".join(NAMES) + ")"
    with pytest.raises(ValueError, match="no EI shaper of this kind exists at this damping"):
        jm.shaper("3hump_ei", period=1.0, zeta=0.5)
    zv = jm.shaper("zv", period=1.0)
    with pytest.raises(ValueError, match=r"^5 modes: at most 4 modes may be shaped at once"):
        zv * zv * zv * zv * zv
    with pytest.raises(ValueError, match=r"^5 modes: at most 4 modes"):
        step(shaper=[zv] * 5)
    with pytest.raises(ValueError, match="the period must be positive"):
        zv.residual(0.0)
    with pytest.raises(ValueError, match="the damping ratio"):
        zv.residual(1.0, zeta=1.0)
    with pytest.raises(ValueError, match=r"^ratio 0.0: an actual/design frequency ratio must be positive and finite$"):
        zv.sensitivity([1.0, 0.0])
    with pytest.raises(ValueError, match=r"^ratio inf: an actual/design frequency ratio must be positive and finite$"):
        zv.sensitivity([np.inf])
    with pytest.raises(ValueError, match="band for vtol 0.0: the vibration tolerance"):
        zv.band(vtol=0.0)
    with pytest.raises(ValueError, match="give posicast= or shaper=, not both"):
        step(posicast=(1.0, 0.0), shaper=zv)
    with pytest.raises(ValueError, match=r"^shaper=\[\]"):
        step(shaper=[])
    with pytest.raises(TypeError):
        step(shaper=1.0)
    with pytest.raises(TypeError):
        step(shaper=[zv, "zv"])


def test_a_shaped_move_ends_at_pf_and_cancels_its_mode():
    zv = jm.shaper("zv", period=1.0)
    m = step(shaper=zv)
    assert repr(m.shaper) == repr(zv) and step().shaper is None
    t = jm.fastest("TylerA", 0.001, [m, jm.Move(0.0, -0.5, 0.67, 0.2)])
    times, P, V, A = t.table()
    assert P[0] == pytest.approx([0.0, 0.0], abs=1e-15)
    assert P[-1] == pytest.approx([1.0, -0.5], abs=1e-12) and V[-1] == pytest.approx([0.0, 0.0], abs=1e-12)
    plant = jm.sim.Plant(period=1.0)
    assert jm.sim.residuals(t, plant)["ringing"] < 1e-9
    assert jm.sim.residuals(t, plant, axis=1)["ringing"] > 1e-3  # the unshaped axis rings
    # The shaper costs about its duration over the plain move.
    plain = jm.fastest_time("TylerA", 0.001, [step()])
    assert abs(t.duration - plain - zv.duration) <= 2 * 0.001 + 1e-9


def test_a_list_of_shapers_cancels_both_modes():
    a, b = jm.shaper("zv", period=1.0), jm.shaper("zv", period=0.4)
    m = step(shaper=[a, b])
    assert m.shaper.name == ("zv", "zv") and m.shaper.design_period == (1.0, 0.4)
    t = jm.fastest("TylerA", 0.001, [m])
    assert t.table()[1][-1, 0] == pytest.approx(1.0, abs=1e-12)
    for period in [1.0, 0.4]:
        assert jm.sim.residuals(t, jm.sim.Plant(period=period))["ringing"] < 1e-9
    # The list and the product are the same shaper.
    assert repr(step(shaper=a * b).shaper) == repr(m.shaper)


def test_a_shaped_table_equals_the_cli():
    m = step(shaper=[jm.shaper("zv", period=1.0), jm.shaper("zvd", period=0.4)])
    t = jm.fastest("TylerA", 0.02, [m])
    times, P, V, A = t.table()
    cli = json.loads(jm_cli("calc", *STEP, "--shaper", "zv+zvd", "--shaper-period", "1+0.4", "--format", "json"))
    assert t.duration == cli["duration"] and times.tolist() == cli["t"]
    ax = cli["axes"][0]
    assert P[:, 0].tolist() == ax["p"] and V[:, 0].tolist() == ax["v"] and A[:, 0].tolist() == ax["a"]
    # Damped, with a fixed duration too.
    s = jm.shaper("zvd", period=1.0, zeta=0.1)
    t = jm.with_duration("TylerB", 0.02, [step(shaper=s)], 8.0)
    cli = json.loads(jm_cli("calc", *STEP[:1], "TylerB", *STEP[2:], "--shaper", "zvd", "--shaper-period", "1",
                            "--shaper-zeta", "0.1", "--time", "8", "--format", "json"))
    assert t.duration == cli["duration"] == 8.0 and t.table()[1][:, 0].tolist() == cli["axes"][0]["p"]


def test_residuals_of_a_shaped_trajectory_equal_the_cli():
    m = step(shaper=[jm.shaper("zv", period=1.0), jm.shaper("zvd", period=0.4)])
    t = jm.fastest("TylerA", 0.02, [m])
    for period in ["1", "0.4"]:
        r = jm.sim.residuals(t, jm.sim.Plant(period=float(period)))
        cli = json.loads(jm_cli("simulate", *STEP, "--period", period, "--shaper", "zv+zvd",
                                "--shaper-period", "1+0.4", "--json"))
        assert r["duration"] == cli["duration"]
        for k in ["ringing", "peak_after", "peak_during"]:
            assert r[k] == cli["axes"][0][k], (period, k)
        assert r["ringing"] < 1e-9


def test_residual_vs_unshaped_is_what_a_shaper_promises():
    # EI at 5%, damped 0.1, on its own mode: the amplitude left relative to
    # the unshaped move's is the shaper's residual there (to 1e-6: the table
    # fits the convolution by quadratic segments where impulses fall inside
    # steps), and the command line's figure.
    ei = jm.shaper("ei", period=1.0, zeta=0.1)
    t = jm.fastest("TylerA", 0.001, [step(shaper=ei)])
    r = jm.sim.residuals(t, jm.sim.Plant(period=1.0, zeta=0.1))
    assert abs(r["vs_unshaped"] - ei.residual(1.0)) < 1e-6
    cli = json.loads(jm_cli("simulate", "--profile", "TylerA", "--dt", "0.001", "--p0", "0",
                            "--pf", "1", "--v-max", "0.67", "--a-max", "0.2", "--period", "1",
                            "--zeta", "0.1", "--shaper", "ei", "--shaper-period", "1",
                            "--shaper-zeta", "0.1", "--json"))
    assert r["vs_unshaped"] == cli["axes"][0]["residual_vs_unshaped"]
    # A plain move is its own unshaped move.
    plain = jm.fastest("TylerA", 0.001, [step()])
    r = jm.sim.residuals(plain, jm.sim.Plant(period=1.0, zeta=0.1))
    assert abs(r["vs_unshaped"] - 1.0) < 1e-12 and r["amplitude"] > 0.0


def test_shaper_errors_in_a_trajectory_carry_posicasts_codes():
    # A shaped axis's faults are Posicast's (jmp...), as in Rust and C.
    with pytest.raises(jm.JmError) as e:
        jm.fastest("TylerA", 0.1, [step(shaper=jm.shaper("zv", period=1.0))] * 7)
    assert e.value.name == "jmpNAxesError"
    with pytest.raises(jm.JmError) as e:
        jm.fastest("TylerA", 0.1, [step()] * 20 + [step(shaper=jm.shaper("zv", period=1.0))])
    assert e.value.name == "jmpNAxesError"


def test_the_package_readme_shaper_example_runs(capsys):
    """python/README.md's shaper block, run as it is: what it prints is
    what its comments say."""
    readme = (ROOT / "python" / "README.md").read_text()
    block = readme.split("## Input shapers", 1)[1].split("```python\n", 1)[1].split("```", 1)[0]
    scope = {}
    exec(compile(block, "python/README.md", "exec"), scope)
    out = capsys.readouterr().out.splitlines()
    assert out[0] == "[0.  0.5] [0.5 0.5]"
    assert out[1].startswith("(0.968") and ", 1.031" in out[1]
    assert out[2] == "[('zv', 0.5), ('zvd', 1.0)]"
    t = scope["t"]
    assert out[3] == "5.373" and t.duration == pytest.approx(4.473 + 0.9, abs=1e-12)
    assert jm.fastest_time("TylerA", 0.001, [step()]) == pytest.approx(4.473, abs=1e-12)
    ringing = [jm.sim.residuals(t, jm.sim.Plant(period=p))["ringing"] for p in (1.0, 0.4)]
    assert max(ringing) < 1e-13


def test_the_robust_choice_equals_the_cli():
    for pr, zr, flags in [((0.9, 1.1), None, ["--range", "0.9,1.1"]),
                          ([1 / 52, 1 / 48], (0.075, 0.15), ["--range", f"{1 / 52!r},{1 / 48!r}",
                                                             "--zeta-range", "0.075,0.15"])]:
        s, worst = jm.robust(pr, zr)
        if zr is None:  # python/README.md: EI designed for 0.88 s.
            assert s.name == "ei" and round(s.design_period, 2) == 0.88
        cli = json.loads(jm_cli("shapers", "--period", "1", *flags, "--json"))["robust"]
        assert (s.name, s.design_period, s.zeta) == (cli["name"], cli["design_period"], cli["design_zeta"])
        assert s.times.tolist() == cli["times"] and s.amplitudes.tolist() == cli["amplitudes"]
        assert s.duration == cli["duration"] and worst == cli["worst"]
        assert worst <= 0.05 + 1e-13
        # The worst vibration is the largest at the periods and dampings judged.
        zs = zr or (0.0, 0.0)
        judged = [zs[0], 0.5 * (zs[0] + zs[1]), zs[1]]
        periods = [pr[0] + (pr[1] - pr[0]) * i / 1000 for i in range(1001)]
        assert worst == max(s.residual(q, zeta=z) for q in periods for z in judged)
    # ZV for 1 s covers 0.99 to 1.01 s (its band is 1 -+ 3.2%), so the
    # robust choice there is no longer than it.
    s, worst = jm.robust((0.99, 1.01))
    zv = jm.shaper("zv", period=1.0)
    assert max(zv.residual(0.99 + 0.02 * i / 100) for i in range(101)) <= 0.05
    assert s.duration <= zv.duration and worst <= 0.05 + 1e-13
    # Nothing covers a factor of 10; the command line says so too.
    assert jm.robust((0.1, 1.0)) is None
    assert json.loads(jm_cli("shapers", "--period", "1", "--range", "0.1,1", "--json"))["robust"] is None


def test_robust_bad_input():
    with pytest.raises(ValueError, match=r"^robust for periods \(1.0, 0.5\), zeta \(0.0, 0.0\), vtol 0.05: "
                                         "the period range must be two periods from 1e-100 to 1e100, "
                                         "the smaller first$"):
        jm.robust((1.0, 0.5))
    with pytest.raises(ValueError, match="the damping range must be two damping ratios"):
        jm.robust((0.9, 1.1), (0.2, 0.1))
    with pytest.raises(ValueError, match=r"^ratio -1.0: an actual/design frequency ratio must be positive and finite$"):
        jm.shaper("zv", period=1.0).sensitivity([1.0, -1.0])
    with pytest.raises(ValueError, match="the vibration tolerance"):
        jm.robust((0.9, 1.1), vtol=0.0)
    with pytest.raises(ValueError, match=r"^period_range: give two numbers \(low, high\), not 3$"):
        jm.robust((0.9, 1.0, 1.1))
    with pytest.raises(TypeError):
        jm.robust("0.9,1.1")
