"""jm: jerk-minimizing trajectories and HIRDLS scan tables.

Python bindings of the jm Rust crate, a port of D. Wells' 1999 NRAO package
(Tyler's three-region profiles TylerA/B/C, von Hoerner's SvH3/SvH4, the
fastest-time search, PVA half-step tables, Smith's Posicast) and of the
HIRDLS scan-table algorithms. Every number comes from the Rust code; this
package only converts.

    >>> import jm
    >>> t = jm.fastest("TylerA", 0.1, [jm.Move(0.0, 1.0, v_max=0.67, a_max=0.2)])
    >>> t.duration
    4.5
    >>> t_, P, V, A = t.table()
    >>> P.shape
    (46, 1)

Input shapers (jm.shaper, jm.shapers, jm.Shaper) cancel resonant modes;
a Move takes one, or a list of them, with shaper=:

    >>> zv = jm.shaper("zv", period=2.0)
    >>> zv.times.tolist(), zv.amplitudes.tolist()
    ([0.0, 1.0], [0.5, 0.5])
"""

from ._native import (
    JmError,
    Move,
    Trajectory,
    demo,
    fastest,
    fastest_time,
    with_duration,
)
# Plans evaluated exactly, and the online planner of a control loop.
from ._native import Online, Plan, plan
# Input shapers.
from ._native import MAX_MODES, SHAPERS, Shaper, robust, shaper, shapers
from . import hirdls, sim

# The modes of a measurement and the recommended shaper.
from ._native import Identification, IdentifiedMode, ShaperChoice, identify

__all__ = [
    "JmError",
    "Move",
    "Trajectory",
    "demo",
    "fastest",
    "fastest_time",
    "with_duration",
    "plan",
    "Plan",
    "Online",
    "to_pandas",
    "hirdls",
    "sim",
    "PROFILES",
    # The identification block.
    "identify",
    "Identification",
    "IdentifiedMode",
    "ShaperChoice",
    # Input shapers.
    "MAX_MODES",
    "SHAPERS",
    "Shaper",
    "robust",
    "shaper",
    "shapers",
]

#: The profile names the functions take.
PROFILES = ("TylerA", "TylerB", "TylerC", "SvH3", "SvH4", "TylerAC")


def to_pandas(trajectory):
    """The table as a pandas DataFrame indexed by t, with columns p_i, v_i, a_i
    per axis (the last row is the end state at T). Needs pandas."""
    import pandas as pd

    t, P, V, A = trajectory.table()
    data = {}
    for i in range(trajectory.n_axes):
        data[f"p_{i}"] = P[:, i]
        data[f"v_{i}"] = V[:, i]
        data[f"a_{i}"] = A[:, i]
    return pd.DataFrame(data, index=pd.Index(t, name="t"))
