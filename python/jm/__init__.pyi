from typing import Iterable, Optional, Tuple

import numpy as np
import numpy.typing as npt

from . import hirdls as hirdls
from . import sim as sim

PROFILES: Tuple[str, ...]

class JmError(Exception):
    """A jm error: the C code number, its C name and the memo's message."""
    code: int
    name: str
    message: str

class Move:
    """One axis's move: start, target (pf, vf, af), limits, optional Posicast (period, zeta)."""
    def __init__(
        self,
        p0: float,
        pf: float,
        v_max: float,
        a_max: float,
        v0: float = 0.0,
        vf: float = 0.0,
        af: float = 0.0,
        posicast: Optional[Tuple[float, float]] = None,
    ) -> None: ...
    p0: float
    pf: float
    v0: float
    vf: float
    af: float
    v_max: float
    a_max: float
    posicast: Optional[Tuple[float, float]]

class Trajectory:
    """A computed trajectory: header and PVA table."""
    duration: float
    n_t: int
    dt: float
    t_first: float
    n_axes: int
    regions: Tuple[float, float, float]
    headers: list
    def table(
        self,
    ) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.float64], npt.NDArray[np.float64], npt.NDArray[np.float64]]:
        """(t, P, V, A): t shape (n_t+1,), the rest (n_t+1, n_axes); the last row is T.

        Raises MemoryError if the arrays cannot be allocated; Ctrl-C stops it
        with KeyboardInterrupt."""
    def eval(
        self, times: npt.NDArray[np.float64]
    ) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.float64], npt.NDArray[np.float64]]:
        """(p, v, a) at each time, each (len(times), n_axes), extrapolated as in C.

        Raises JmError (jmpEvalError, with .time) for a time that is not
        finite, MemoryError if the arrays cannot be allocated; Ctrl-C stops it
        with KeyboardInterrupt."""
    def print(self, label: str = "jm", k_rows: int = 0) -> str:
        """The jmPrintTrajectory text.

        Raises MemoryError if the text cannot be held; Ctrl-C stops it with
        KeyboardInterrupt."""
    def to_pandas(self): ...

def fastest(profile: str, dt: float, moves: Iterable[Move], tf: float = 0.0) -> Trajectory:
    """The fastest trajectory (jmFastest). moves: 1 to 6 Moves (any iterable;
    past the seventh it is not read: too many is JmError jmcNAxesError, or
    jmpNAxesError when a Move of a list or tuple has Posicast parameters)."""
def with_duration(profile: str, dt: float, moves: Iterable[Move], t: float, tf: float = 0.0) -> Trajectory:
    """The trajectory of total time t (jmSpecifyTime); moves as for fastest."""
def fastest_time(profile: str, dt: float, moves: Iterable[Move], tf: float = 0.0) -> float:
    """The fastest total time (jmFastestTime); moves as for fastest."""
def demo() -> Trajectory: ...
def to_pandas(trajectory: Trajectory): ...
