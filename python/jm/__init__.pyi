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

# The modes of a measurement and the recommended shaper.

class IdentifiedMode:
    """A resonant mode: undamped frequency (per unit of the times), period
    1/frequency, damping ratio, their uncertainties (the larger of the fit's
    standard error and its difference from the spectral estimate), and the
    method reported ("spectral", "time_domain" or "frequency_response")."""
    frequency: float
    period: float
    zeta: float
    frequency_sigma: float
    period_sigma: float
    zeta_sigma: float
    method: str

class ShaperChoice:
    """A shaper for the modes: its name ("zv", or "zv+zv" for one per mode),
    the period and damping each design is for, impulse times and amplitudes,
    duration, the vibration left at the identified modes (largest), the
    largest over their uncertainty (worst), and sum|amplitudes| (gain)."""
    name: str
    design_period: list[float]
    zeta: list[float]
    times: list[float]
    amplitudes: list[float]
    duration: float
    vibration: float
    worst: float
    gain: float

class Identification:
    """What identify returns: the modes (lowest frequency first), the
    recommended shaper, every candidate, and the spectrum searched
    (frequency, relative power)."""
    modes: list[IdentifiedMode]
    recommended: ShaperChoice
    shapers: list[ShaperChoice]
    frequency: list[float]
    power: list[float]

def identify(
    t: npt.ArrayLike,
    signal: npt.ArrayLike,
    input: Optional[int] = None,
    max_modes: int = 4,
    vtol: float = 0.05,
) -> Identification:
    """The resonant modes of a record (a free decay from the end of a move,
    or a sweep's response) and the recommended shaper (jm shapers
    --identify). t: sample times, nearly uniform; signal: 1-D, or 2-D with a
    column per signal; input: the column (from 0) that is a sweep's command.
    Raises ValueError for a bad record (too few samples, times not
    increasing, values not finite, sizes that differ, no peak...)."""
