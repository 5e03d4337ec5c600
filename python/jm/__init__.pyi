from typing import Iterable, List, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

from . import hirdls as hirdls
from . import sim as sim

PROFILES: Tuple[str, ...]

class JmError(Exception):
    """A jm error. str(e) says what is wrong with which input, after the C
    code's name: "jmcNegVmaxError: axis 0: v_max must be positive and
    finite, got 0". .field names the input ("dt", "tf", a Move's "p0",
    "v0", "pf", "vf", "af", "v_max", "a_max", its posicast "period" and
    "zeta", "t_total" for with_duration's t, "t" for eval's, "axes" for
    their number), .axis the axis (an index into moves), .value what it
    was; each None where the error is about none. .code, .name and
    .message are what the C library returns for the same request: the code
    number, its C name and the memo's message (jmStrError)."""
    code: int
    name: str
    message: str
    field: Optional[str]
    axis: Optional[int]
    value: Optional[float]

class Move:
    """One axis's move: start, target (pf, vf, af), limits, and optionally a
    Posicast mode (period, zeta) or an input shaper: a Shaper, or a list of
    1 to MAX_MODES of them (convolved: each of their modes is cancelled).

    A shaped axis's command is the move convolved with the shaper's impulses;
    it starts at p0 and ends on the target within v_max and a_max, and its
    errors carry Posicast's codes (jmp...). Raises ValueError for both
    posicast= and shaper=, an empty list or more than MAX_MODES modes,
    TypeError for a shaper= that is not a Shaper or a list of them.

    a0 is the initial acceleration of a move from a measured state: the
    plan starts exactly at (p0, v0, a0), and for the smooth profiles
    (TylerB, TylerC, SvH3, SvH4) its acceleration is continuous from a0 on;
    TylerA and TylerAC step to their constant accelerations at once. None
    is the memo's start: acceleration 0, or for TylerC (and TylerAC) the
    target's af, so for TylerB, SvH3 and SvH4 a0=None and a0=0.0 give the
    same trajectory, bit for bit, while for TylerC a0=0.0 starts from 0
    rather than af. A move with a0 may start outside its limits (|v0| >
    v_max, |a0| > a_max): its plan first brings it inside them. A move
    with a0 and posicast= or shaper= is JmError (jmFailed, axis set)."""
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
        shaper: Union[Shaper, Sequence[Shaper], None] = None,
        a0: Optional[float] = None,
    ) -> None: ...
    p0: float
    pf: float
    v0: float
    vf: float
    af: float
    v_max: float
    a_max: float
    posicast: Optional[Tuple[float, float]]
    #: The axis's shaper (a list given is convolved into one), or None.
    shaper: Optional[Shaper]
    #: The initial acceleration given, or None (the memo's start).
    a0: Optional[float]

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

# Plans evaluated exactly, and the online planner of a control loop.

_Values = Union[float, Sequence[float], npt.NDArray[np.float64]]
_Arrays = Tuple[npt.NDArray[np.float64], npt.NDArray[np.float64], npt.NDArray[np.float64]]

class Plan:
    """A planned motion of every axis (jm.plan): the memo's regions after a
    lead-in from each axis's state, or a Posicast or shaped axis's
    convolution, evaluated exactly at any time; its PVA table is built
    only when asked for."""
    duration: float
    n_axes: int
    dt: float
    profile: str
    def eval(
        self, times: Union[float, npt.ArrayLike]
    ) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.float64], npt.NDArray[np.float64], npt.NDArray[np.float64]]:
        """(p, v, a, j) at each time (a number is one time), each of shape
        (len(times), n_axes): the motion itself, extrapolated before the
        start (at the start's velocity) and after the end (with the target).

        Raises JmError (jmpEvalError, field "t", with .time) for a time that
        is not finite, MemoryError if the arrays cannot be allocated; Ctrl-C
        stops it with KeyboardInterrupt."""
    def table(self) -> Trajectory:
        """The memo's PVA table of the plan: the Trajectory jm.fastest (or
        jm.with_duration) gives for the same request, bit for bit."""

def plan(
    profile: str, dt: float, moves: Iterable[Move], tf: float = 0.0, duration: Optional[float] = None
) -> Plan:
    """The fastest plan of moves (as for fastest), or the plan of total time
    duration (as for with_duration), without its table: planning costs the
    same whatever duration/dt. Raises the JmErrors of fastest and
    with_duration."""

class Online:
    """The online planner of a control loop: each cycle, update takes the
    axes' state and the target now and returns the commanded state one dt
    later, on the fastest plan from that state (acceleration included) to
    the target. It re-plans only when the state or the target leaves the
    current plan (beyond a relative 1e-9): fed back its own output and an
    unchanged target (a moving target moved on at its vf and af), it
    continues the plan exactly. Every plan starts at the state given, so
    the commands are continuous in acceleration for the smooth profiles; a
    state outside the limits is brought inside first.

    v_max and a_max give each axis's limits (1 to 6 axes; a number is one
    axis). Raises JmError for bad limits, dt or axis count (the
    generator's codes), ValueError for v_max and a_max of different
    lengths."""
    def __init__(self, profile: str, dt: float, v_max: _Values, a_max: _Values) -> None: ...
    def update(
        self,
        p: Optional[_Values],
        v: Optional[_Values],
        a: Optional[_Values],
        pf: Optional[_Values],
        vf: Optional[_Values] = None,
        af: Optional[_Values] = None,
    ) -> _Arrays:
        """One cycle: p, v, a the state now, pf, vf, af the target now, each
        n_axes numbers (None is zeros: v=None, a=None is a state at rest).
        Returns (p, v, a) one dt later as new float64 arrays of n_axes.
        The planner keeps its last two results and writes one again in
        place of a new array once nothing else holds it (no variable, view,
        buffer or weak reference): a result counts one reference more than
        a new array (ndarray.resize in place needs refcheck=False), and a
        weak reference to one let go lives until the planner lets it go.

        Raises JmError for a count other than n_axes (jmcNAxesError, naming
        the argument, .value its length), a value that is not finite or
        outside the numeric domain (jmFailed, .field "p0", "v0", "a0" or
        "pf", .axis), a target velocity faster than v_max or not finite
        (jmcVfBigError, .field "vf"); the planner then keeps its plan.
        TypeError for an argument that is not numbers or a 1-D sequence of
        them."""
    @property
    def n_axes(self) -> int: ...
    @property
    def dt(self) -> float: ...
    @property
    def profile(self) -> str: ...
    @property
    def replans(self) -> int:
        """How many times update has planned."""
    @property
    def duration(self) -> float:
        """The current plan's total time (0 before the first update)."""
    @property
    def time(self) -> float:
        """The time on the current plan of the last command."""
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

# Input shapers (jm::shaper). Every error of the library's shaper code
# (a bad period, damping ratio or tolerance, too many modes, an EI design
# that does not exist at the damping) is a ValueError with its message.

#: The design names jm.shaper takes, in the order of jm.shapers.
SHAPERS: Tuple[str, ...]
#: The most modes one shaper may cancel (their impulses multiply).
MAX_MODES: int

class Shaper:
    """An input shaper: impulses at times from 0 with amplitudes summing to 1,
    designed for one mode (jm.shaper) or the convolution of several (s1 * s2:
    it cancels each of their modes; at most MAX_MODES in all).

    For a convolved shaper name, design_period, zeta and vtol are tuples,
    one entry per mode in the order they were convolved."""
    @property
    def name(self) -> Union[str, Tuple[str, ...]]:
        """The design's name (one of SHAPERS)."""
    @property
    def design_period(self) -> Union[float, Tuple[float, ...]]:
        """The undamped period it was designed for (s)."""
    @property
    def zeta(self) -> Union[float, Tuple[float, ...]]:
        """The damping ratio it was designed for."""
    @property
    def vtol(self) -> Union[Optional[float], Tuple[Optional[float], ...]]:
        """The EI family's tolerated vibration at the mode; None for the other designs."""
    @property
    def parts(self) -> List[Shaper]:
        """The single-mode shapers it is the convolution of ([self] for one mode)."""
    @property
    def times(self) -> npt.NDArray[np.float64]:
        """The impulse times (s), from 0."""
    @property
    def amplitudes(self) -> npt.NDArray[np.float64]:
        """The impulse amplitudes, summing to 1."""
    @property
    def duration(self) -> float:
        """The last impulse's time (s): what the shaper adds to a move."""
    @property
    def gain(self) -> float:
        """The sum of the amplitudes' magnitudes (above 1 only for posicast_quarter)."""
    @property
    def centroid(self) -> float:
        """The amplitude-weighted mean impulse time (s)."""
    def residual(self, period: float, zeta: Optional[float] = None) -> float:
        """The vibration a shaped step leaves at the actual mode (undamped
        period, damping ratio), as a fraction of the unshaped step's. zeta
        defaults to the design's (a convolved shaper's modes must share it,
        else give it). Raises ValueError for a period or zeta the designs refuse."""
    def band(
        self, vtol: Optional[float] = None, period: Optional[float] = None, zeta: Optional[float] = None
    ) -> Optional[Tuple[float, float]]:
        """(low, high): the actual/design frequency ratios around 1 within
        which the vibration stays at or below vtol (default the vtol the
        shaper was made with), capped at 10; None where it exceeds vtol at
        the design mode. Relative to the design mode, or to period and zeta
        (a convolved shaper needs period=). Raises ValueError for a bad vtol
        or mode."""
    def sensitivity(
        self, ratios: npt.ArrayLike, period: Optional[float] = None, zeta: Optional[float] = None
    ) -> npt.NDArray[np.float64]:
        """The vibration (as residual) at each actual/design frequency ratio,
        relative to the design mode or to period and zeta (a convolved
        shaper needs period=). Raises ValueError for a ratio that is not
        positive and finite; Ctrl-C stops it with KeyboardInterrupt."""
    def __mul__(self, other: Shaper, /) -> Shaper:
        """The convolution: a shaper cancelling the modes of both. Raises
        ValueError past MAX_MODES modes; TypeError for anything but a Shaper."""
    def __rmul__(self, other: Shaper, /) -> Shaper:
        """other * self, as __mul__."""

def shaper(
    name: str,
    period: Optional[float] = None,
    frequency: Optional[float] = None,
    zeta: float = 0.0,
    vtol: float = 0.05,
) -> Shaper:
    """The shaper name (one of SHAPERS) for the mode of undamped period (s)
    or frequency (Hz; exactly one of them) and damping ratio zeta (0 <= zeta
    < 1; damped designs space their impulses by the damped period). vtol is
    the EI family's tolerated vibration and every shaper's default band
    tolerance. Raises ValueError for both or neither of period and
    frequency, an unknown name (the message lists SHAPERS), or a period,
    zeta, vtol or EI design the library refuses."""
def shapers(
    period: Optional[float] = None,
    frequency: Optional[float] = None,
    zeta: float = 0.0,
    vtol: float = 0.05,
) -> List[Optional[Shaper]]:
    """Every design for the mode, in the order of SHAPERS (the table of `jm
    shapers`); None in the place of an EI design that does not exist at
    this damping. Raises ValueError as shaper does."""
def robust(
    period_range: Sequence[float],
    zeta_range: Optional[Sequence[float]] = None,
    vtol: float = 0.05,
) -> Optional[Tuple[Shaper, float]]:
    """The robust choice (`jm shapers --range`): the shortest shaper of any
    design whose vibration stays within vtol at every period of period_range
    (pmin, pmax) and every damping of zeta_range (zmin, zmax; default
    undamped), its design period anywhere, inside or outside the range.
    (shaper, worst): the shaper and the largest vibration it leaves over the
    ranges (checked at 1001 periods and the dampings' ends and middle); None
    when no design covers them. Raises ValueError for ranges that are not
    0 < pmin < pmax and 0 <= zmin <= zmax < 1, a vtol outside (0, 1), or a
    range that is not two numbers."""
