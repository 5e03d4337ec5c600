#!/usr/bin/env python3
"""Compare `jm shapers --identify` with Klipper's shaper calibration on the
same synthesised printer-scale record (docs/identify.md).

The record: the free decay of two modes, 42 Hz zeta 0.1 and 95 Hz zeta 0.06,
sampled at 4 kHz for 1 s, as an acceleration, plus 2% (of its rms) uniform
noise from a seeded generator. jm reads it as CSV; Klipper's calibration
module (not part of this repository: give the folder that holds its
`extras/shaper_calibrate.py` and `extras/shaper_defs.py`) takes the same
samples as the X axis of an accelerometer record, computes its PSD and picks
its shaper as its `calibrate_shaper.py` script does. Both choices are then
scored with jm's residual vibration (Singer & Seering's, as
`jm::shaper::Shaper::residual`) at the true modes.

    python3 docs/identify_klipper.py --klipper DIR --jm target/release/jm
"""

import argparse
import json
import math
import os
import subprocess
import sys
import tempfile

import numpy as np

MODES = [(42.0, 0.1), (95.0, 0.06)]
RATE = 4000.0
SPAN = 1.0


def record():
    t = np.arange(int(RATE * SPAN)) / RATE
    y = np.zeros_like(t)
    for (f, z), (amp, phase) in zip(MODES, [(1.0, 0.3), (0.7, 1.1)]):
        w = 2 * math.pi * f
        y += amp * np.exp(-z * w * t) * np.cos(w * math.sqrt(1 - z * z) * t + phase)
    rms = math.sqrt(float(np.mean(y * y)))
    rng = np.random.default_rng(1)
    y += rng.uniform(-1, 1, t.size) * math.sqrt(3) * 0.02 * rms
    return t, y


def residual(amps, times, f, z):
    """jm's residual vibration of a shaper at a mode (amplitudes summing to 1)."""
    a = np.asarray(amps, float) / np.sum(amps)
    t = np.asarray(times, float) - times[0]
    w = 2 * math.pi * f
    wd = w * math.sqrt(1 - z * z)
    e = a * np.exp(z * w * (t - t[-1]))
    return float(math.hypot(np.sum(e * np.cos(wd * t)), np.sum(e * np.sin(wd * t))))


def at_modes(amps, times):
    return " / ".join(f"{100 * residual(amps, times, f, z):.2f}%" for f, z in MODES)


def run_jm(jm, t, y):
    with tempfile.NamedTemporaryFile("w", suffix=".csv", delete=False) as fh:
        fh.write("time,accel\n")
        for a, b in zip(t, y):
            fh.write(f"{float(a)!r},{float(b)!r}\n")
        path = fh.name
    try:
        out = subprocess.run([jm, "shapers", "--identify", path, "--json"],
                             check=True, capture_output=True, text=True).stdout
    finally:
        os.unlink(path)
    doc = json.loads(out)
    r = doc["recommended"]
    return doc["modes"], r


def run_klipper(folder, t, y):
    sys.path.insert(0, folder)
    import importlib
    sc = importlib.import_module("extras.shaper_calibrate")
    defs = importlib.import_module("extras.shaper_defs")
    cal = sc.ShaperCalibrate(printer=None)
    data = np.column_stack([t, y, np.zeros_like(y), np.zeros_like(y)])
    cd = cal.calc_freq_response("synthetic", data)
    cd.set_numpy(np)
    cd.normalize_to_frequencies()
    # As its calibrate_shaper.py script by default: square corner velocity 5.
    best, _ = cal.find_best_shaper(cd, scv=5.0, max_smoothing=None)
    cfg = defs.get_shaper_cfg(best.name)
    a, times = cfg.init_func(best.freq, defs.DEFAULT_DAMPING_RATIO)
    return best, list(a), list(times), defs.DEFAULT_DAMPING_RATIO


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--klipper", required=True, help="folder holding extras/shaper_calibrate.py")
    p.add_argument("--jm", required=True, help="the jm binary")
    a = p.parse_args()
    t, y = record()
    modes, r = run_jm(a.jm, t, y)
    best, ka, kt, kz = run_klipper(a.klipper, t, y)
    found = ", ".join(f"{m['frequency']:.2f} Hz zeta {m['zeta']:.3f}" for m in modes)
    print("true modes: " + ", ".join(f"{f} Hz zeta {z}" for f, z in MODES))
    print(f"jm identified: {found}")
    print()
    print("| | shaper | designed for | remaining vibration at 42 / 95 Hz | duration |")
    print("|---|---|---|---|---|")
    freqs = " + ".join(f"{1 / p:.2f} Hz" for p in r["design_period"])
    zetas = "/".join(f"{z:.3f}" for z in r["zeta"])
    print(f"| jm | {r['name']} | {freqs}, zeta {zetas} | "
          f"{at_modes(r['amplitudes'], r['times'])} | {1000 * r['duration']:.2f} ms |")
    print(f"| Klipper | {best.name} | {best.freq:.1f} Hz, zeta {kz} | "
          f"{at_modes(ka, kt)} | {1000 * (kt[-1] - kt[0]):.2f} ms |")


if __name__ == "__main__":
    main()
