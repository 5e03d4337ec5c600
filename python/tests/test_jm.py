"""pytest suite of the Python package: each call against the Rust results
(the memo's numbers, the golden file) and the command line's JSON, shapes,
errors and bad input."""

import json
import math
import os
import pathlib
import subprocess
import sys

import numpy as np
import pytest

import jm

ROOT = pathlib.Path(__file__).resolve().parents[2]
CFG = ROOT / "examples" / "limits.toml"
TABLE = ROOT / "examples" / "limb_scan.csv"


def jm_cli(*args):
    """The jm binary's stdout (built by `cargo test --release --all-features`
    before this suite runs; JM_BIN overrides the path)."""
    exe = os.environ.get("JM_BIN", str(ROOT / "target" / "release" / "jm"))
    assert os.path.exists(exe), f"{exe}: build it with cargo build --release --features cli"
    out = subprocess.run([exe, *map(str, args)], cwd=ROOT, capture_output=True, text=True)
    assert out.returncode in (0, 1), out.stderr
    return out.stdout


def step(**kw):
    return jm.Move(0.0, 1.0, v_max=0.67, a_max=0.2, **kw)


def test_demo_is_the_memos():
    t = jm.demo()
    assert t.duration == pytest.approx(9.9, abs=1e-12)
    assert t.n_t == 495 and t.n_axes == 2 and t.dt == 0.02
    assert [h["slowest"] for h in t.headers] == [True, False]
    assert abs(t.headers[0]["a1"]) == pytest.approx(0.1, abs=1e-12)
    # print() is the dump in the golden file of the C demo program.
    golden = (ROOT / "c-tests" / "expected" / "jmDemoProgramOut.txt").read_text()
    assert t.print("jmDemoProgram output", -50) in golden


def test_one_degree_step_times():
    assert jm.fastest_time("TylerA", 0.1, [step()]) == pytest.approx(4.5, abs=1e-12)
    tb = jm.fastest_time("TylerB", 0.1, [step()])
    assert 6.3 <= tb <= 6.4 + 1e-12
    t = jm.fastest("TylerA", 0.1, [step()])
    assert t.duration == jm.fastest_time("TylerA", 0.1, [step()])
    assert jm.with_duration("TylerA", 0.1, [step()], 5.0).n_t == 50


def test_table_shapes_and_end_row():
    moves = [step(), jm.Move(2.0, -1.0, 0.5, 0.3, v0=0.1)]
    t = jm.fastest("SvH3", 0.05, moves)
    times, P, V, A = t.table()
    n = t.n_t
    assert times.shape == (n + 1,) and P.shape == V.shape == A.shape == (n + 1, 2)
    assert times[-1] == pytest.approx(t.duration, abs=1e-12)
    # The last row is the end state: on target, at rest.
    assert P[-1] == pytest.approx([1.0, -1.0], abs=1e-12)
    assert V[-1] == pytest.approx([0.0, 0.0], abs=1e-12)
    # Within the limits (the invariants test's bounds).
    assert np.all(np.abs(V) <= np.array([0.67, 0.5]) + np.array([0.2, 0.3]) * 0.05 / 3 + 1e-9)


def test_eval_is_vectorised_and_extrapolates():
    t = jm.fastest("TylerB", 0.1, [step(vf=0.05), jm.Move(0.0, -0.5, 0.67, 0.2)])
    times, P, V, A = t.table()
    # Inside each row's segment eval is the row's parabola P + V h + A h²/2.
    h = 0.5 * t.dt
    p, v, a = t.eval(times[:-1] + h)
    assert p.shape == (t.n_t, 2)
    np.testing.assert_allclose(p, P[:-1] + V[:-1] * h + A[:-1] * h * h / 2, rtol=0, atol=1e-13)
    np.testing.assert_allclose(v, V[:-1] + A[:-1] * h, rtol=0, atol=1e-13)
    np.testing.assert_array_equal(a, A[:-1])
    # After the end: pf + vf*(t - T), as jmEvalTrajectory.
    p, v, a = t.eval([t.duration + 2.0])
    assert p[0, 0] == pytest.approx(1.0 + 0.05 * 2.0, abs=1e-12)
    assert v[0, 0] == pytest.approx(0.05, abs=1e-12) and a[0, 0] == 0.0
    # Before the start: p0 + v0*t.
    p, _, _ = t.eval(np.array([-1.0]))
    assert p[0, 1] == 0.0


def test_posicast_and_the_simulator():
    plant = jm.sim.Plant(period=1.0)
    plain = jm.fastest("TylerA", 0.02, [step()])
    shaped = jm.fastest("TylerA", 0.02, [step(posicast=(1.0, 0.0))])
    r0 = jm.sim.residuals(plain, plant)
    r1 = jm.sim.residuals(shaped, plant)
    assert r0["ringing"] > 5e-3
    assert r1["ringing"] <= 1e-12 and r1["peak_after"] <= 1e-12
    # The memo's parameters: frequency and log decrement.
    p = jm.sim.Plant(frequency=1.0, qd=0.05)
    assert p.zeta == pytest.approx(0.05 / (2 * math.pi), rel=1e-15)
    # Same figures as `jm simulate --json`.
    cli = json.loads(jm_cli("simulate", "--profile", "TylerA", "--dt", "0.02", "--p0", "0", "--pf", "1",
                            "--v-max", "0.67", "--a-max", "0.2", "--period", "1", "--json"))
    assert cli["axes"][0]["ringing"] == r0["ringing"]
    assert cli["axes"][0]["peak_after"] == r0["peak_after"]
    x, y = jm.sim.respond(plain, plant, np.linspace(0, 6, 7))
    assert x.shape == y.shape == (7,) and y[-1] == pytest.approx(1.0, abs=1e-12)


def test_errors_carry_the_c_code():
    with pytest.raises(jm.JmError) as e:
        jm.fastest("TylerA", -0.1, [step()])
    assert (e.value.code, e.value.name) == (10, "jmcNegDtError")
    assert e.value.message == "dt is less than zero"
    with pytest.raises(jm.JmError) as e:
        jm.fastest("TylerA", 0.1, [step(posicast=(-1.0, 0.0))])
    assert e.value.name == "jmpNegP0Error"
    with pytest.raises(jm.JmError) as e:
        jm.with_duration("TylerA", 0.1, [step()], 4.55)
    assert e.value.name == "jmcBadTError"
    with pytest.raises(jm.JmError) as e:
        jm.fastest("TylerA", 0.1, [])
    assert e.value.name == "jmcNAxesError"


def test_errors_say_which_input_is_wrong():
    # A NaN target: jmFailed in C, and it names pf on axis 0.
    with pytest.raises(jm.JmError) as e:
        jm.fastest("TylerA", 0.1, [jm.Move(0, float("nan"), 1, 1)])
    assert (e.value.field, e.value.axis, e.value.name) == ("pf", 0, "jmFailed")
    assert math.isnan(e.value.value)
    assert str(e.value) == "jmFailed: axis 0: pf must be 0 or of a magnitude from 1e-100 to 1e100, got NaN"
    # dt = 0 is not "less than zero": it says what it was, on no axis.
    with pytest.raises(jm.JmError) as e:
        jm.fastest("TylerA", 0.0, [step()])
    assert (e.value.field, e.value.axis, e.value.value) == ("dt", None, 0.0)
    assert str(e.value) == "jmcNegDtError: dt must be positive and finite, got 0"
    # The second axis's v_max; Posicast parameters (even of period 0) make
    # the C code jmPosicastTrajectory's, not the error.
    for posicast, name in [(None, "jmcNegVmaxError"), ((0.0, 0.0), "jmpNegVmaxError")]:
        with pytest.raises(jm.JmError) as e:
            jm.fastest("TylerA", 0.1, [step(), jm.Move(0, 1, 0.0, 0.2, posicast=posicast)])
        assert (e.value.field, e.value.axis, e.value.name) == ("v_max", 1, name)
        assert "axis 1: v_max must be positive and finite, got 0" in str(e.value)
    # A time that is not a whole number of steps; a NaN evaluation time.
    with pytest.raises(jm.JmError) as e:
        jm.with_duration("TylerA", 0.1, [step()], 4.55)
    assert (e.value.field, e.value.axis, e.value.value) == ("t_total", None, 4.55)
    t = jm.fastest("TylerA", 0.1, [step()])
    with pytest.raises(jm.JmError) as e:
        t.eval([float("inf")])
    assert (e.value.field, e.value.name, e.value.time) == ("t", "jmpEvalError", math.inf)


def test_bad_python_input_raises_clearly():
    with pytest.raises(ValueError, match="TylerZ"):
        jm.fastest("TylerZ", 0.1, [step()])
    with pytest.raises(TypeError):
        jm.fastest("TylerA", "fast", [step()])
    with pytest.raises(TypeError):
        jm.fastest("TylerA", 0.1, [1.0])
    with pytest.raises(TypeError):
        jm.Move("a", 1.0, 0.67, 0.2)
    with pytest.raises(jm.JmError) as e:
        jm.fastest("TylerA", float("nan"), [step()])
    assert e.value.name == "jmcNegDtError"
    t = jm.fastest("TylerA", 0.1, [step()])
    with pytest.raises(jm.JmError) as e:
        t.eval([0.0, float("nan")])
    assert e.value.name == "jmpEvalError"
    with pytest.raises((OverflowError, TypeError)):
        jm.sim.residuals(t, jm.sim.Plant(period=1.0), axis=-1)
    with pytest.raises(ValueError):
        jm.sim.residuals(t, jm.sim.Plant(period=1.0), axis=3)
    with pytest.raises(ValueError):
        jm.sim.Plant(period=-1.0)
    with pytest.raises(ValueError):
        jm.sim.Plant()


def test_to_pandas():
    import pandas as pd

    t = jm.demo()
    df = t.to_pandas()
    assert list(df.columns) == ["p_0", "v_0", "a_0", "p_1", "v_1", "a_1"]
    assert len(df) == t.n_t + 1 and df.index.name == "t"
    assert isinstance(df, pd.DataFrame)


def test_hirdls_pretest_equals_the_cli_json():
    for profile in ["const", "sine-bell", "versine"]:
        py = jm.hirdls.pretest(TABLE, CFG, profile=profile)
        cli = json.loads(jm_cli("scan", "check", TABLE, "--config", CFG, "--profile", profile, "--json"))
        assert py == cli


def test_hirdls_safe_equals_the_cli_json():
    py = jm.hirdls.safe(CFG, state=(40000, -10000, 35000, 0))
    cli = json.loads(jm_cli("scan", "safe", "--config", CFG, "--state", "40000,-10000,35000,0", "--json"))
    assert py == cli and py["method"] == "brake-first"
    py = jm.hirdls.safe(CFG, table=TABLE, at=6.3)
    cli = json.loads(jm_cli("scan", "safe", "--config", CFG, "--table", TABLE, "--at", "6.3", "--json"))
    assert py == cli and py["start_time"] == 6.75
    with pytest.raises(ValueError):
        jm.hirdls.safe(CFG, state=(1, 2, 3))
    with pytest.raises(ValueError, match="no/such"):
        jm.hirdls.safe("no/such.toml", state=(0, 0, 0, 0))


def test_hirdls_sample_equals_the_cli_csv():
    py = jm.hirdls.sample(TABLE, CFG, 10, profile="versine")
    rows = jm_cli("scan", "sample", TABLE, "--config", CFG, "--rate", "10", "--profile", "versine").splitlines()
    assert rows[0] == "t,az,az_rate,az_accel,el,el_rate,el_accel"
    cli = np.array([[float(x) for x in r.split(",")] for r in rows[1:]])
    for i, k in enumerate(["t", "az", "az_rate", "az_accel", "el", "el_rate", "el_accel"]):
        assert np.array_equal(py[k], cli[:, i]), k
    with pytest.raises(ValueError, match="10\\^8"):
        jm.hirdls.sample(TABLE, CFG, 1e9)


def test_the_plotting_example_runs(tmp_path):
    out = tmp_path / "step.png"
    r = subprocess.run([sys.executable, str(ROOT / "examples" / "plot_step.py"), str(out)],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert out.stat().st_size > 10_000


def python_blocks(path):
    """The ```python blocks of a Markdown file, in order."""
    return [b.split("```", 1)[0] for b in path.read_text().split("```python\n")[1:]]


def check_quick_start(block, name):
    """The quick start (the README's and docs/python.md's first block) does
    what its comments say: T = 5.0, numpy tables of n_t + 1 rows, one column
    per axis."""
    scope = {}
    exec(compile(block, name, "exec"), scope)
    t = scope["t"]
    assert t.duration == pytest.approx(5.0, abs=1e-12)
    assert scope["P"].shape == (t.n_t + 1, 1) and scope["p"].shape == (3, 1)


def test_the_readme_example_runs():
    """The README's Python block, run as it is (in a fresh venv after
    `pip install ./python`, as a user would)."""
    check_quick_start(python_blocks(ROOT / "README.md")[0], "README.md")


def test_the_guide_examples_run(capsys):
    """docs/python.md's Python blocks, run as they are: the quick start; the
    values (a Move made again from its repr, a trajectory of a (2, 3) array
    of times, pickled and copied); the plan from a state, which starts at
    (0, 0.1, 0.15) and ends at rest on 1; the control loop, which plans
    twice and arrives on the jumped target; the limits (the jerk-limited
    step's 10.018 s, a path held below 2, two axes at their own times); and
    the shaped move whose comments say it takes 5.473 s and leaves its mode
    still. Each prints what its comments say."""
    quick, values, plan, limits, loop, shaped = python_blocks(ROOT / "docs" / "python.md")
    check_quick_start(quick, "docs/python.md")
    expected = [
        (values, ["True 1", "(2, 3, 1) True", "True True"]),
        (plan, ["[0.0, 1.0] [0.1, 0.0] [0.15, 0.0]", "True"]),
        (limits, ["10.018", "True (1,)", "none [4.5, 2.3]"]),
        (loop, ["2 [0.5, 0.5] [0.0, 0.0] [0.0, 0.0]"]),
        (shaped, ["5.473", "True"]),
    ]
    for block, lines in expected:
        capsys.readouterr()
        exec(compile(block, "docs/python.md", "exec"), {})
        assert capsys.readouterr().out.splitlines() == lines
