"""Times jm.Online.update per control cycle against ruckig.Ruckig.update
(pip install ruckig) on the same 1-axis and 3-axis problems at 1 kHz,
from rest:

- re-planning: the target position changes every cycle (a slow sine about
  the goal), so both planners plan anew each cycle;
- following: the target is fixed, and each cycle feeds back the last
  command, so both continue their plan.

ruckig is given jm's v_max and a_max and, as its jerk limit, the peak jerk
of jm's TylerB plan of the same axis from rest (TylerB has no jerk limit of
its own: its jerk follows from the profile). One cycle is, for jm,
`p, v, a = online.update(p, v, a, target)` (three new numpy arrays), and
for ruckig `otg.update(inp, out)`, `out.pass_to_input(inp)` and reading
`out.new_position` (the command), plus `inp.target_position = target` when
re-planning. The targets are Python lists for both. Prints the best of
REPEATS loops of CYCLES cycles, per cycle.

    python python/benches/online.py
"""

import math
import time

import numpy as np

import jm

try:
    import ruckig
except ImportError:  # pragma: no cover - the comparison needs it
    ruckig = None

DT = 0.001
CYCLES = 6000
REPEATS = 7
PROFILE = "TylerB"

# (p0, pf, v_max, a_max) of each axis.
PROBLEMS = {
    "1 axis": [(0.0, 1.0, 0.67, 0.2)],
    "3 axes": [(0.0, 1.0, 0.67, 0.2), (0.0, -2.0, 0.5, 0.3), (0.5, 0.0, 1.0, 0.1)],
}


def peak_jerk(p0, pf, v_max, a_max):
    """The largest |jerk| of the axis's TylerB plan from rest."""
    plan = jm.plan(PROFILE, DT, [jm.Move(p0, pf, v_max, a_max)])
    j = plan.eval(np.linspace(0.0, plan.duration, 20001))[3]
    return float(np.abs(j).max())


def targets(axes, moving):
    """Each cycle's target positions: the goal, or the goal plus a slow
    sine (1 % of the move, 0.5 Hz) that changes it every cycle."""
    out = []
    for k in range(CYCLES):
        wobble = 0.01 * math.sin(2 * math.pi * 0.5 * k * DT) if moving else 0.0
        out.append([pf + wobble * abs(pf - p0) for (p0, pf, _, _) in axes])
    return out


def time_jm(axes, goal):
    lim_v = [a[2] for a in axes]
    lim_a = [a[3] for a in axes]
    best = math.inf
    for _ in range(REPEATS):
        online = jm.Online(PROFILE, DT, v_max=lim_v, a_max=lim_a)
        p = np.array([a[0] for a in axes])
        v = np.zeros(len(axes))
        a = np.zeros(len(axes))
        update = online.update
        start = time.perf_counter()
        for g in goal:
            p, v, a = update(p, v, a, g)
        best = min(best, time.perf_counter() - start)
    return best / CYCLES, online.replans


def time_ruckig(axes, goal):
    n = len(axes)
    jerks = [peak_jerk(*a) for a in axes]
    best = math.inf
    for _ in range(REPEATS):
        otg = ruckig.Ruckig(n, DT)
        inp = ruckig.InputParameter(n)
        out = ruckig.OutputParameter(n)
        inp.current_position = [a[0] for a in axes]
        inp.current_velocity = [0.0] * n
        inp.current_acceleration = [0.0] * n
        inp.target_position = goal[0]
        inp.target_velocity = [0.0] * n
        inp.target_acceleration = [0.0] * n
        inp.max_velocity = [a[2] for a in axes]
        inp.max_acceleration = [a[3] for a in axes]
        inp.max_jerk = jerks
        moving = goal[0] != goal[-1]
        update, pass_to_input = otg.update, out.pass_to_input
        start = time.perf_counter()
        if moving:
            for g in goal:
                inp.target_position = g
                update(inp, out)
                pass_to_input(inp)
                out.new_position
        else:
            for g in goal:
                update(inp, out)
                pass_to_input(inp)
                out.new_position
        best = min(best, time.perf_counter() - start)
    return best / CYCLES, count_ruckig(axes, goal, jerks)


def count_ruckig(axes, goal, jerks):
    """How many of the cycles ruckig planned anew (out.new_calculation),
    each cycle checked to have succeeded."""
    n = len(axes)
    otg = ruckig.Ruckig(n, DT)
    inp = ruckig.InputParameter(n)
    out = ruckig.OutputParameter(n)
    inp.current_position = [a[0] for a in axes]
    inp.current_velocity = [0.0] * n
    inp.current_acceleration = [0.0] * n
    inp.target_velocity = [0.0] * n
    inp.target_acceleration = [0.0] * n
    inp.max_velocity = [a[2] for a in axes]
    inp.max_acceleration = [a[3] for a in axes]
    inp.max_jerk = jerks
    count = 0
    for g in goal:
        inp.target_position = g
        result = otg.update(inp, out)
        assert result in (ruckig.Result.Working, ruckig.Result.Finished), result
        count += out.new_calculation
        out.pass_to_input(inp)
    return count


def main():
    print(f"{CYCLES} cycles at {1 / DT:.0f} Hz, best of {REPEATS}, {PROFILE}", end="")
    print(f", ruckig {ruckig.__version__}" if ruckig else ", ruckig not installed")
    for name, axes in PROBLEMS.items():
        for mode, moving in (("re-planning", True), ("following", False)):
            goal = targets(axes, moving)
            t_jm, plans = time_jm(axes, goal)
            line = f"{name:6}, {mode:11}: jm {t_jm * 1e9:5.0f} ns ({plans} plans)"
            if ruckig:
                t_rk, plans_rk = time_ruckig(axes, goal)
                line += f"; ruckig {t_rk * 1e9:5.0f} ns ({plans_rk} plans); jm / ruckig {t_jm / t_rk:.2f}"
            print(line)


if __name__ == "__main__":
    main()
