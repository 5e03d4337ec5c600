from typing import Optional, Tuple, TypedDict

import numpy as np
import numpy.typing as npt

from . import Trajectory

class Plant:
    """The mode of a spring-mass plant: from period or frequency, and zeta
    or the memo's log decrement qd (default undamped). Immutable: ==
    compares period and zeta, repr is the call that makes it again, and it
    pickles."""
    def __init__(
        self,
        period: Optional[float] = None,
        frequency: Optional[float] = None,
        zeta: Optional[float] = None,
        qd: Optional[float] = None,
    ) -> None: ...
    @property
    def period(self) -> float: ...
    @property
    def zeta(self) -> float: ...
    def __eq__(self, other: object) -> bool: ...
    def __hash__(self) -> int: ...

class Residuals(TypedDict):
    """What residuals returns (a dict, as `jm simulate --json` gives it)."""
    duration: float
    peak_during: float
    peak_after: float
    ringing: float
    offset: float
    periods_after: float
    amplitude: float
    vs_unshaped: Optional[float]

def residuals(trajectory: Trajectory, plant: Plant, axis: int = 0, periods_after: float = 5.0) -> Residuals:
    """The ringing figures of one axis on the plant, as `jm simulate --json`
    gives them: duration, peak_during, peak_after, ringing, offset,
    periods_after, amplitude (the free vibration's envelope at the end, in
    the move's units) and vs_unshaped (that amplitude relative to the same
    move's without its shaper or Posicast: the residual vibration a
    shaper's tolerance bounds; 1 for a plain move; None where the unshaped
    move leaves no vibration). Any trajectory: plain, Posicast or shaped (a Move with
    shaper=, whose design mode it then leaves still: ringing below 1e-9 for
    the zero-vibration designs).

    Raises ValueError for an axis the trajectory does not have or a span
    or figure no double can hold."""
def respond(
    trajectory: Trajectory, plant: Plant, times: npt.ArrayLike, axis: int = 0
) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]:
    """(x, y): the mass and the command of one axis at each time, arrays of
    the times' shape (a number is [number]).

    Raises ValueError for a time that is not finite or an axis the trajectory
    does not have, MemoryError if the arrays cannot be allocated; Ctrl-C
    stops it with KeyboardInterrupt."""
