"""Hostile sizes: requests too large for memory are MemoryError (never an
abort, never a PanicException), long calls stop on Ctrl-C with
KeyboardInterrupt, and configuration files have a size limit.

Each large request runs in a child interpreter, so that an abort fails the
test instead of killing pytest. The memory tests limit the child's address
space (RLIMIT_AS, Linux) to what it holds once set up plus a small margin,
so the request fails on its allocation at once instead of computing."""

import itertools
import pathlib
import signal
import subprocess
import sys
import time

import pytest

import jm

ROOT = pathlib.Path(__file__).resolve().parents[2]
CFG = ROOT / "examples" / "limits.toml"
TABLE = ROOT / "examples" / "limb_scan.csv"

# What every child runs first: the package, a step move, and cap(), which
# limits the address space to its present size plus `extra_mb`.
PRELUDE = f"""
import resource, sys, time
import numpy as np
import jm

TABLE, CFG = {str(TABLE)!r}, {str(CFG)!r}
STEP = jm.Move(0.0, 1.0, v_max=0.67, a_max=0.2)

def steps(rows, axes=1):
    \"\"\"The 4.5 s TylerA step in `rows` rows.\"\"\"
    return jm.with_duration("TylerA", 4.5 / rows, [STEP] * axes, 4.5)

def cap(extra_mb):
    with open("/proc/self/status") as f:
        kb = next(int(l.split()[1]) for l in f if l.startswith("VmSize:"))
    limit = kb * 1024 + extra_mb * 2**20
    resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
"""


def child(code, timeout=120):
    """Runs PRELUDE + code in a fresh interpreter; its CompletedProcess."""
    return subprocess.run([sys.executable, "-c", PRELUDE + code], capture_output=True,
                          text=True, timeout=timeout)


def memory_error(setup, call, extra_mb=256):
    """Runs `setup`, limits the address space to its size plus `extra_mb`,
    then `call`, which must raise MemoryError (caught in the child, which
    then exits 0). Returns (the error's message, seconds the call took)."""
    code = f"""
{setup}
cap({extra_mb})
t0 = time.monotonic()
try:
    {call}
    print("returned")
except MemoryError as e:
    print("MemoryError", time.monotonic() - t0, e)
"""
    r = child(code)
    # A signal (SIGABRT) is a negative return code; a PanicException escapes
    # `except MemoryError` and exits 1 with a traceback.
    assert r.returncode == 0, (r.returncode, r.stderr[-2000:])
    assert r.stdout.startswith("MemoryError"), (r.stdout, r.stderr[-2000:])
    _, took, msg = r.stdout.split(" ", 2)
    return msg.strip(), float(took)


def test_eval_of_1e8_points_is_a_memory_error_at_once():
    msg, took = memory_error("t = steps(45); ts = np.zeros(10**8)", "t.eval(ts)")
    assert "allocate" in msg
    assert took < 2.0  # it failed on its allocation, before evaluating


def test_eval_of_1e9_points_on_6_axes_is_a_memory_error():
    # The outputs are 3 arrays of 10^9 x 6 float64 (144 GB in all). The
    # child's limit (16 GB: room for the 8 GB input) only guards the machine
    # should the request not fail by itself.
    code = """
resource.setrlimit(resource.RLIMIT_AS, (16 << 30, 16 << 30))
t = steps(45, axes=6)
ts = np.zeros(10**9)
try:
    t.eval(ts)
    print("returned")
except MemoryError as e:
    print("MemoryError", e)
"""
    r = child(code)
    assert r.returncode == 0, (r.returncode, r.stderr[-2000:])
    assert r.stdout.startswith("MemoryError"), r.stdout


def test_eval_whose_byte_size_overflows_is_a_memory_error():
    # A broadcast array of 2^59 times takes no memory; the outputs would be
    # 2^59 x 6 x 8 bytes, more than an address space: refused before numpy.
    msg, took = memory_error("t = steps(45, axes=6); ts = np.broadcast_to(0.0, (2**59,))",
                             "t.eval(ts)")
    assert msg == "an array of shape [576460752303423488, 6] of float64 is too large to allocate"


def test_table_of_5e7_rows_is_a_memory_error():
    msg, took = memory_error("t = steps(5 * 10**7)", "t.table()")
    assert "allocate" in msg
    assert took < 2.0


def test_print_of_1e7_rows_is_a_memory_error_not_a_panic():
    # The text grows until it cannot: MemoryError once 32 MB more cannot be
    # had (about 2% of the dump), not a PanicException when Python is given
    # the whole text.
    msg, _ = memory_error("t = steps(10**7)", "t.print()", extra_mb=32)
    assert "too large to allocate" in msg


def test_respond_at_1e8_times_is_a_memory_error():
    msg, took = memory_error("t = steps(45); p = jm.sim.Plant(period=1.0); ts = np.zeros(10**8)",
                             "jm.sim.respond(t, p, ts)")
    assert "allocate" in msg
    assert took < 2.0


def test_hirdls_sample_of_2e7_samples_is_a_memory_error():
    span = jm.hirdls.sample(TABLE, CFG, 100.0)["t"][-1]
    rate = 2e7 / span
    msg, took = memory_error("", f"jm.hirdls.sample(TABLE, CFG, {rate!r})")
    assert "allocate" in msg
    assert took < 2.0


def interrupted(setup, call, proxy_call, scale, delay=0.3):
    """Runs `setup`, then `proxy_call` (the same work, `scale` times
    smaller) timed, then `call`, to which the parent sends SIGINT `delay`
    seconds after it starts. Returns (seconds from the call's start to its
    KeyboardInterrupt, the call's estimated full duration)."""
    code = f"""
{setup}
t0 = time.monotonic()
{proxy_call}
estimate = (time.monotonic() - t0) * {scale}
print("start", estimate, flush=True)
t0 = time.monotonic()
try:
    {call}
    print("returned", time.monotonic() - t0)
except KeyboardInterrupt:
    print("KeyboardInterrupt", time.monotonic() - t0)
"""
    p = subprocess.Popen([sys.executable, "-c", PRELUDE + code], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True)
    try:
        line = p.stdout.readline()
        assert line.startswith("start"), (line, p.stderr.read()[-2000:])
        estimate = float(line.split()[1])
        time.sleep(delay)
        p.send_signal(signal.SIGINT)
        out, err = p.communicate(timeout=120)
    finally:
        p.kill()
        p.wait()
    assert p.returncode == 0, (p.returncode, err[-2000:])
    assert out.startswith("KeyboardInterrupt"), (out, err[-2000:])
    return float(out.split()[1]), estimate


def assert_prompt(took, estimate, delay=0.3):
    # The call stopped soon after the signal, well before it would end: of
    # what was left of it when the signal came (its estimated duration less
    # the delay), at most a third ran. (The call was still running then:
    # `interrupted` checked it ended in KeyboardInterrupt, not a return.)
    assert took < delay + (estimate - delay) / 3, (took, estimate, delay)


def test_eval_stops_on_ctrl_c():
    took, estimate = interrupted("t = steps(45, axes=2); ts = np.broadcast_to(1.0, (6 * 10**7,))",
                                 "t.eval(ts)", "t.eval(ts[:3 * 10**6])", 20)
    assert_prompt(took, estimate)


def test_table_stops_on_ctrl_c():
    took, estimate = interrupted("t = steps(5 * 10**7); small = steps(5 * 10**6)",
                                 "t.table()", "small.table()", 10, delay=0.2)
    assert_prompt(took, estimate, delay=0.2)


def test_print_stops_on_ctrl_c():
    took, estimate = interrupted("t = steps(10**7); small = steps(2 * 10**5)",
                                 "t.print()", "small.print()", 50)
    assert_prompt(took, estimate)


def test_respond_stops_on_ctrl_c():
    took, estimate = interrupted(
        "t = steps(45); p = jm.sim.Plant(period=1.0); ts = np.linspace(0.0, 6.0, 10**8)",
        "jm.sim.respond(t, p, ts)", "jm.sim.respond(t, p, ts[:2 * 10**6])", 50)
    assert_prompt(took, estimate)


def test_hirdls_sample_stops_on_ctrl_c():
    span = jm.hirdls.sample(TABLE, CFG, 100.0)["t"][-1]
    took, estimate = interrupted(
        "", f"jm.hirdls.sample(TABLE, CFG, {5e7 / span!r})",
        f"jm.hirdls.sample(TABLE, CFG, {1e6 / span!r})", 50)
    assert_prompt(took, estimate)


def test_a_config_over_4_mib_is_refused_by_size(tmp_path):
    assert jm.hirdls.MAX_CONFIG_BYTES == 4 * 2**20
    big = tmp_path / "big.toml"
    with open(big, "wb") as f:
        f.truncate(4 * 2**20 + 1)  # sparse: written at once
    with pytest.raises(ValueError) as e:
        jm.hirdls.safe(big, state=(0, 0, 0, 0))
    assert str(e.value) == (f"{big}: larger than 4 MiB, "
                            "the limit for this input; refused unread")
    for call in (lambda: jm.hirdls.pretest(TABLE, big), lambda: jm.hirdls.sample(TABLE, big, 10)):
        with pytest.raises(ValueError, match="larger than 4 MiB"):
            call()
    # An endless file is read only up to the limit.
    with pytest.raises(ValueError, match="larger than 4 MiB"):
        jm.hirdls.safe("/dev/zero", state=(0, 0, 0, 0))
    # At the limit the file is read and parsed: its NUL bytes are not TOML.
    with open(big, "r+b") as f:
        f.truncate(4 * 2**20)
    with pytest.raises(ValueError) as e:
        jm.hirdls.safe(big, state=(0, 0, 0, 0))
    assert "larger than" not in str(e.value) and str(e.value).startswith(f"{big}: ")


def test_a_table_over_16_mib_is_refused_by_size(tmp_path):
    assert jm.hirdls.MAX_TABLE_BYTES == 16 * 2**20
    big = tmp_path / "big.csv"
    with open(big, "wb") as f:
        f.truncate(16 * 2**20 + 1)
    with pytest.raises(ValueError) as e:
        jm.hirdls.sample(big, CFG, 10)
    assert str(e.value) == (f"{big}: larger than 16 MiB, "
                            "the limit for this input; refused unread")


def test_moves_are_read_up_to_one_past_the_axis_limit():
    step = jm.Move(0.0, 1.0, 0.67, 0.2)
    shaped = jm.Move(0.0, 1.0, 0.67, 0.2, posicast=(1.0, 0.0))
    # An endless iterable is the too-many-axes error, at once.
    with pytest.raises(jm.JmError) as e:
        jm.fastest("TylerA", 0.1, itertools.repeat(step))
    assert e.value.name == "jmcNAxesError"
    # A Posicast move anywhere in a list gives the Posicast code.
    with pytest.raises(jm.JmError) as e:
        jm.fastest("TylerA", 0.1, [step] * 20 + [shaped])
    assert e.value.name == "jmpNAxesError"
    with pytest.raises(jm.JmError) as e:
        jm.fastest("TylerA", 0.1, (step,) * 7)
    assert e.value.name == "jmcNAxesError"
    # Six moves from a generator are read whole.
    t = jm.fastest("TylerA", 0.1, (step for _ in range(6)))
    assert t.n_axes == 6 and t.duration == pytest.approx(4.5, abs=1e-12)
    with pytest.raises(TypeError):
        jm.fastest("TylerA", 0.1, 5)
    with pytest.raises(TypeError):
        jm.fastest("TylerA", 0.1, [step, 1.0])
