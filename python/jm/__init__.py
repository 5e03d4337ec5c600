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

Where a call takes several numbers (times, ratios, a Posicast mode, a
range) it takes any sequence or array-like of them: a list, a tuple or a
numpy array; times and ratios of any shape S give results of shape S (eval:
S + (n_axes,)), and a number is one value, as [number].
"""

import dataclasses
import enum
from typing import Union

from ._native import (
    DOMAIN_MAX,
    DOMAIN_MIN,
    JmError,
    Move,
    Trajectory,
    __version__,
    demo,
    fastest,
    fastest_time,
    in_domain,
    out_of_domain,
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
    "__version__",
    "AxisHeader",
    "SearchRule",
    "Sync",
    "DOMAIN_MAX",
    "DOMAIN_MIN",
    "in_domain",
    "out_of_domain",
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


class SearchRule(str, enum.Enum):
    """Which answer the fastest-time search gives where feasibility is not
    monotone in T (moving ends, memo footnote 5): the rule= of jm.fastest,
    jm.fastest_time and jm.plan (the Rust SearchRule). Each member is also
    its value, a str: rule="shortest" is rule=jm.SearchRule.SHORTEST.

    MEMO: the memo's answer wherever its search succeeds (the default, and
    what the C library gives). SHORTEST: the smallest feasible whole
    multiple of dt. LITERAL: the 1999 search trial for trial, its limits
    included (T/dt above about 2^15 is jmcBigKtotalError, a window its
    doubling jumps over jmcKbigFailure).

    >>> coast = [jm.Move(0.0, 0.3, v_max=0.67, a_max=0.2, v0=0.6, vf=0.6)]
    >>> jm.fastest_time("TylerA", 0.1, coast) > 11
    True
    >>> jm.fastest_time("TylerA", 0.1, coast, rule=jm.SearchRule.SHORTEST)
    0.5
    >>> jm.SearchRule("literal") is jm.SearchRule.LITERAL
    True
    """

    MEMO = "memo"
    SHORTEST = "shortest"
    LITERAL = "literal"

    def __str__(self) -> str:
        return self.value


class Sync(str, enum.Enum):
    """How the axes share their time: the sync= of jm.fastest,
    jm.with_duration, jm.fastest_time and jm.plan (the Rust Sync). Each
    member is also its value, a str: sync="phase" is sync=jm.Sync.PHASE.

    TIME: every axis at the slowest axis's T, each with its own
    three-region motion (the memo's Step 13; the default). PHASE: every
    axis on one straight line in joint space, p_i(t) = p0_i + (pf_i -
    p0_i) s(t) for one normalised motion s within every axis's limits,
    where the ends allow it (tf 0, every af 0, no a0, the same mode
    cancelled on every axis, velocities along the move); otherwise as
    TIME. NONE: each axis at its own fastest T, holding its end state
    until the longest ends (with a given total time, as TIME). A
    trajectory's or plan's .sync is the mode used, as a str.

    >>> line = [jm.Move(0.0, 1.0, v_max=0.67, a_max=0.2), jm.Move(0.0, -2.0, v_max=0.67, a_max=0.2)]
    >>> jm.fastest("TylerB", 0.1, line, sync=jm.Sync.PHASE).sync == jm.Sync.PHASE
    True
    >>> jm.Sync("none") is jm.Sync.NONE
    True
    """

    TIME = "time"
    PHASE = "phase"
    NONE = "none"

    def __str__(self) -> str:
        return self.value


@dataclasses.dataclass(frozen=True)
class AxisHeader:
    """One axis's header of a Trajectory (Trajectory.headers): the memo's
    values. slowest: whether this axis set the total time; v0, the initial
    velocity; pf, vf, af, the target at T (a moving target moved on to T);
    x and y, the memo's distance and velocity terms; a1, v2, a3: region 1's
    mean acceleration, region 2's velocity, region 3's mean acceleration;
    peak_jerk, the motion's peak |jerk| in closed form (math.inf for TylerA
    and TylerAC, whose acceleration steps; for a Posicast or shaped axis
    its command's own, found over the pieces of the convolution); duration, this axis's own duration (the trajectory's,
    but with sync "none" the axis's own fastest time).

    A frozen dataclass: its fields cannot be set, == compares them, and
    h["a1"] reads a field by name as the dicts of earlier versions did.

    >>> import dataclasses
    >>> h = jm.fastest("TylerA", 0.1, [jm.Move(0.0, 1.0, v_max=0.67, a_max=0.2)]).headers[0]
    >>> h.slowest, h.pf, round(h.a1, 12), h["v2"] == h.v2
    (True, 1.0, 0.2, True)
    >>> dataclasses.asdict(h)["vf"]
    0.0
    >>> h.peak_jerk, h.duration
    (inf, 4.5)
    """

    slowest: bool
    v0: float
    pf: float
    vf: float
    af: float
    x: float
    y: float
    a1: float
    v2: float
    a3: float
    peak_jerk: float
    duration: float

    def __getitem__(self, key: str) -> Union[bool, float]:
        """The field named key (KeyError for any other name)."""
        if key not in _HEADER_FIELDS:
            raise KeyError(key)
        return getattr(self, key)

    def __repr__(self) -> str:
        fields = ", ".join(f"{f}={getattr(self, f)!r}" for f in _HEADER_FIELDS)
        return f"jm.AxisHeader({fields})"


_HEADER_FIELDS = tuple(f.name for f in dataclasses.fields(AxisHeader))


def to_pandas(trajectory):
    """The table as a pandas DataFrame indexed by t, with columns p_i, v_i, a_i
    per axis (the last row is the end state at T). Needs pandas.

    >>> df = jm.to_pandas(jm.fastest("TylerA", 0.1, [jm.Move(0.0, 1.0, v_max=0.67, a_max=0.2)]))
    >>> list(df.columns), len(df), df.index.name
    (['p_0', 'v_0', 'a_0'], 46, 't')
    """
    import pandas as pd

    t, P, V, A = trajectory.table()
    data = {}
    for i in range(trajectory.n_axes):
        data[f"p_{i}"] = P[:, i]
        data[f"v_{i}"] = V[:, i]
        data[f"a_{i}"] = A[:, i]
    return pd.DataFrame(data, index=pd.Index(t, name="t"))
