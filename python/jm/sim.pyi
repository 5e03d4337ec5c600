from typing import Optional, Tuple

import numpy as np
import numpy.typing as npt

from . import Trajectory

class Plant:
    def __init__(
        self,
        period: Optional[float] = None,
        frequency: Optional[float] = None,
        zeta: Optional[float] = None,
        qd: Optional[float] = None,
    ) -> None: ...
    period: float
    zeta: float

def residuals(trajectory: Trajectory, plant: Plant, axis: int = 0, periods_after: float = 5.0) -> dict:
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
    trajectory: Trajectory, plant: Plant, times: npt.NDArray[np.float64], axis: int = 0
) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]:
    """(x, y): the mass and the command of one axis at each time.

    Raises ValueError for a time that is not finite or an axis the trajectory
    does not have, MemoryError if the arrays cannot be allocated; Ctrl-C
    stops it with KeyboardInterrupt."""
