"""Times the vectorised Trajectory.eval on 10^6 times (the demo's two axes),
to compare with the Rust loop of `cargo bench --bench core -- eval_1e6`
(BENCHMARKS.md). Prints the best of 20 runs in milliseconds."""

import time

import numpy as np

import jm

t = jm.demo()
times = np.linspace(-0.5, 10.4, 1_000_000)
t.eval(times)
best = min(
    (lambda s: (t.eval(times), time.perf_counter() - s)[1])(time.perf_counter()) for _ in range(20)
)
print(f"jm.Trajectory.eval, 10^6 times, 2 axes: {best * 1e3:.2f} ms")
