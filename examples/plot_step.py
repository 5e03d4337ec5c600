"""The 1-degree step with TylerA and TylerA + Posicast: position, velocity,
acceleration, and the residual x - y of a 1 s mode (jm's exact simulator).

    python examples/plot_step.py [OUT.png]     (needs jm, numpy, matplotlib)
"""

import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import jm

out = sys.argv[1] if len(sys.argv) > 1 else "step.png"
plant = jm.sim.Plant(period=1.0)
cases = {
    "TylerA": jm.fastest("TylerA", 0.02, [jm.Move(0.0, 1.0, v_max=0.67, a_max=0.2)]),
    "TylerA + Posicast": jm.fastest(
        "TylerA", 0.02, [jm.Move(0.0, 1.0, v_max=0.67, a_max=0.2, posicast=(1.0, 0.0))]
    ),
}
times = np.linspace(-0.5, 8.0, 2000)
fig, ax = plt.subplots(4, 1, sharex=True, figsize=(8, 9))
for name, t in cases.items():
    p, v, a = t.eval(times)
    x, y = jm.sim.respond(t, plant, times)
    ring = jm.sim.residuals(t, plant)["ringing"]
    ax[0].plot(times, p[:, 0], label=f"{name} (T = {t.duration:.2f} s)")
    ax[1].plot(times, v[:, 0])
    ax[2].plot(times, a[:, 0])
    ax[3].plot(times, (x - y) * 3600, label=f"{name}: ringing {ring:.1e} deg")
for a_, label in zip(ax, ["position [deg]", "velocity [deg/s]", "acceleration [deg/s²]", "x - y [arcsec]"]):
    a_.set_ylabel(label)
    a_.grid(alpha=0.3)
ax[0].legend()
ax[3].legend()
ax[3].set_xlabel("time [s]")
fig.suptitle("1-degree step, v_max 0.67, a_max 0.2, dt 20 ms; mode P = 1 s undamped")
fig.tight_layout()
fig.savefig(out, dpi=90)
print(f"wrote {out}")
