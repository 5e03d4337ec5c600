"""jm.identify: two modes found from a free decay, the recommendation,
and the errors."""

import math

import numpy as np
import pytest

import jm

MODES = [(45.0, 0.1), (110.0, 0.05)]


def decay(rate=2000.0, span=0.5, noise=0.02, columns=1):
    t = np.arange(int(rate * span)) / rate
    rng = np.random.default_rng(3)
    cols = []
    for c in range(columns):
        y = np.zeros_like(t)
        for (f, z), a in zip(MODES, [1.0, 0.6 + 0.2 * c]):
            w = 2 * math.pi * f
            y += a * np.exp(-z * w * t) * np.cos(w * math.sqrt(1 - z * z) * t + 0.4 * c)
        y += rng.uniform(-1, 1, t.size) * math.sqrt(3) * noise * math.sqrt(np.mean(y * y))
        cols.append(y)
    return t, np.column_stack(cols)


def test_two_modes_of_a_free_decay():
    t, y = decay()
    r = jm.identify(t, y[:, 0])
    assert len(r.modes) == 2
    for m, (f, z) in zip(r.modes, MODES):
        assert abs(m.frequency / f - 1) < 0.01
        assert abs(m.zeta / z - 1) < 0.3
        assert m.period == pytest.approx(1 / m.frequency, rel=1e-12)
        assert m.frequency_sigma >= 0 and m.zeta_sigma >= 0
        assert m.method == "time_domain"
    rec = r.recommended
    assert rec.name == "zv+zv"
    assert len(rec.times) == len(rec.amplitudes)
    assert sum(rec.amplitudes) == pytest.approx(1.0, abs=1e-12)
    assert rec.duration == rec.times[-1]
    assert rec.vibration <= rec.worst <= 0.05
    assert [s.name for s in r.shapers].count(rec.name) >= 1
    assert len(r.frequency) == len(r.power)


def test_columns_of_a_2d_array_and_time_units():
    t, y = decay(columns=2)
    r = jm.identify(t, y)
    # The same record in milliseconds: frequencies per ms.
    r_ms = jm.identify(t * 1000.0, y)
    assert len(r.modes) == len(r_ms.modes) == 2
    for a, b in zip(r.modes, r_ms.modes):
        assert b.frequency * 1000.0 == pytest.approx(a.frequency, rel=1e-9)
        assert b.zeta == pytest.approx(a.zeta, rel=1e-9)


def test_bad_records_raise_value_error():
    t, y = decay()
    with pytest.raises(ValueError, match="at least 16"):
        jm.identify(t[:10], y[:10, 0])
    with pytest.raises(ValueError, match="signal column 0 has 999 samples, the times 1000"):
        jm.identify(t, y[:-1, 0])
    bad = t.copy()
    bad[5] = bad[4]
    with pytest.raises(ValueError, match="time 5 is not after the one before it"):
        jm.identify(bad, y[:, 0])
    bad = y[:, 0].copy()
    bad[7] = float("nan")
    with pytest.raises(ValueError, match="sample 7 is not finite"):
        jm.identify(t, bad)
    with pytest.raises(ValueError, match="1-D or 2-D"):
        jm.identify(t, np.zeros((len(t), 1, 1)))
    with pytest.raises(ValueError, match="input column 3"):
        jm.identify(t, y, input=3)
    with pytest.raises(ValueError, match="from 1 to 4"):
        jm.identify(t, y[:, 0], max_modes=0)
