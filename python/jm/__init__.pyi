import enum
from dataclasses import dataclass
from typing import Any, Iterable, List, Literal, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

from . import hirdls as hirdls
from . import sim as sim

#: The package's version (pyproject.toml's, the extension's crate's).
__version__: str

PROFILES: Tuple[str, ...]

#: A float64 numpy array (of the shape each call says).
_Array = npt.NDArray[np.float64]
#: Times, ratios: a number (one, as [number]) or any array-like of numbers
#: (a list, a tuple, nested ones, a numpy array of any shape).
_Times = npt.ArrayLike
#: A few numbers of fixed count (posicast=(period, zeta), a range): a tuple,
#: a list or a numpy array.
_Numbers = Union[Sequence[float], npt.NDArray[Any]]

class SearchRule(str, enum.Enum):
    """Which answer the fastest-time search gives where feasibility is not
    monotone in T (the Rust SearchRule): MEMO, the memo's (the default and
    the C library's); SHORTEST, the smallest feasible whole multiple of dt;
    LITERAL, the 1999 search trial for trial, its limits included. Each
    member is its value, a str ("memo", "shortest", "literal")."""
    MEMO = "memo"
    SHORTEST = "shortest"
    LITERAL = "literal"

#: rule=: a SearchRule, or its value.
_Rule = Union[SearchRule, Literal["memo", "shortest", "literal"]]

class Sync(str, enum.Enum):
    """How the axes share their time (the Rust Sync): TIME, every axis at
    the slowest one's T (the memo's, the default); PHASE, every axis on one
    straight line in joint space where the ends allow it (else as TIME);
    NONE, each axis at its own fastest T, holding its end state after it
    (with a given total time, as TIME). Each member is its value, a str
    ("time", "phase", "none")."""
    TIME = "time"
    PHASE = "phase"
    NONE = "none"

#: sync=: a Sync, or its value.
_Sync = Union[Sync, Literal["time", "phase", "none"]]
#: The sync mode a trajectory or plan used (.sync): a Sync's value.
_SyncUsed = Literal["time", "phase", "none"]

#: The numeric domain: every input value is 0 or of a magnitude from
#: DOMAIN_MIN to DOMAIN_MAX (1e-100 to 1e100).
DOMAIN_MIN: float
DOMAIN_MAX: float

def in_domain(x: float) -> bool:
    """Whether x is in the numeric domain: 0, or finite with a magnitude
    from DOMAIN_MIN to DOMAIN_MAX."""
def out_of_domain(dt: float, moves: Iterable[Move], tf: float = 0.0) -> Optional[str]:
    """The first input outside the numeric domain, by name ("dt", "tf",
    "axis 1 p0", "axis 0 period", ...), or None: the check every call makes
    first (its JmError names the same input)."""

@dataclass(frozen=True)
class AxisHeader:
    """One axis's header (Trajectory.headers): slowest, whether this axis
    set the total time; v0, the initial velocity; pf, vf, af, the target at
    T; x, y, the memo's distance and velocity terms; a1, v2, a3, region 1's
    mean acceleration, region 2's velocity, region 3's mean acceleration;
    peak_jerk, the peak |jerk| (math.inf for TylerA and TylerAC); duration,
    this axis's own duration (with sync "none", its own fastest time).
    h["a1"] reads a field by name."""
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
    def __getitem__(self, key: str) -> Union[bool, float]: ...

class JmError(Exception):
    """A jm error. str(e) says what is wrong with which input, after the C
    code's name: "jmcNegVmaxError: axis 0: v_max must be positive and
    finite, got 0". .field names the input ("dt", "tf", a Move's "p0",
    "v0", "pf", "vf", "af", "v_max", "a_max", "j_max", its posicast
    "period" and "zeta", "t_total" for with_duration's t, "t" for eval's, "axes" for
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
    #: The time of an evaluation error (jmpEvalError).
    time: float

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
    with a0 and posicast= or shaper= is JmError (jmFailed, axis set).

    j_max (positive, finite) limits the jerk: the fastest whole multiple of
    dt whose peak |jerk| is at most j_max (TylerB, TylerC, SvH3, SvH4,
    shaped and Posicast axes; TylerA and TylerAC refuse it: JmError
    jmlJerkProfileError). p_min and p_max keep the path within [p_min,
    p_max] (ordered, holding p0 and pf, else jmlPosLimitsError; one alone,
    or the other infinite, is a bound on that side only): the
    fastest plan inside them is taken, lengthened where the fastest would
    leave them; none can be is jmlOutsideError (.field "v0": the start
    cannot stop in time; "t_total": a given time leaves them; "pf": a
    moving target outside them; None: no plan within 16384 steps).

    posicast= is any sequence of two numbers (a tuple, a list, a numpy
    array). A Move is an immutable value: == compares every argument (as
    Python compares floats), equal Moves hash alike, repr is the call that
    makes it again (eval(repr(m)) == m after import jm), and it pickles."""
    def __init__(
        self,
        p0: float,
        pf: float,
        v_max: float,
        a_max: float,
        v0: float = 0.0,
        vf: float = 0.0,
        af: float = 0.0,
        posicast: Optional[_Numbers] = None,
        shaper: Union[Shaper, Sequence[Shaper], None] = None,
        a0: Optional[float] = None,
        j_max: Optional[float] = None,
        p_min: Optional[float] = None,
        p_max: Optional[float] = None,
    ) -> None: ...
    @property
    def p0(self) -> float: ...
    @property
    def pf(self) -> float: ...
    @property
    def v0(self) -> float: ...
    @property
    def vf(self) -> float: ...
    @property
    def af(self) -> float: ...
    @property
    def v_max(self) -> float: ...
    @property
    def a_max(self) -> float: ...
    @property
    def posicast(self) -> Optional[Tuple[float, float]]:
        """The Posicast mode (period, zeta), or None."""
    @property
    def shaper(self) -> Optional[Shaper]:
        """The axis's shaper (a list given is convolved into one), or None."""
    @property
    def a0(self) -> Optional[float]:
        """The initial acceleration given, or None (the memo's start)."""
    @property
    def j_max(self) -> Optional[float]:
        """The jerk limit given, or None."""
    @property
    def p_min(self) -> Optional[float]:
        """The lower position limit given, or None (no bound below)."""
    @property
    def p_max(self) -> Optional[float]:
        """The upper position limit given, or None (no bound above)."""
    def __eq__(self, other: object) -> bool: ...
    def __hash__(self) -> int: ...

class Trajectory:
    """A computed trajectory: header and PVA table.

    duration is n_t * dt, one IEEE product (the Rust Trajectory::duration,
    and the T the fastest search solved at): 7 steps of 0.1 are
    0.7000000000000001, as 7 * 0.1 is in binary. The table's times are
    t_first + j * dt, each one product. Immutable: == compares the request
    (profile, dt, moves, tf, rule) and the table; it pickles (made again
    from its request, checked bit for bit against the pickled table) and
    deep-copies."""
    @property
    def duration(self) -> float: ...
    @property
    def n_t(self) -> int: ...
    @property
    def dt(self) -> float: ...
    @property
    def t_first(self) -> float: ...
    @property
    def n_axes(self) -> int: ...
    @property
    def regions(self) -> Tuple[float, float, float]: ...
    @property
    def sync(self) -> _SyncUsed:
        """How the axes shared their time, the mode actually used."""
    @property
    def headers(self) -> List[AxisHeader]:
        """Each axis's header."""
    def table(self) -> Tuple[_Array, _Array, _Array, _Array]:
        """(t, P, V, A): t shape (n_t+1,), the rest (n_t+1, n_axes); the last row is T.

        Raises MemoryError if the arrays cannot be allocated; Ctrl-C stops it
        with KeyboardInterrupt."""
    def eval(self, times: _Times) -> Tuple[_Array, _Array, _Array]:
        """(p, v, a) at each time, extrapolated as in C: times of shape S
        (a number is [number]) give arrays of shape S + (n_axes,).

        Raises JmError (jmpEvalError, with .time) for a time that is not
        finite, TypeError or ValueError for times that are not numbers,
        MemoryError if the arrays cannot be allocated; Ctrl-C stops it with
        KeyboardInterrupt."""
    def print(self, label: str = "jm", k_rows: int = 0) -> str:
        """The jmPrintTrajectory text.

        Raises MemoryError if the text cannot be held; Ctrl-C stops it with
        KeyboardInterrupt."""
    def to_pandas(self) -> Any:
        """The table as a pandas DataFrame (needs pandas)."""
    def __eq__(self, other: object) -> bool: ...
    def __hash__(self) -> int: ...

def fastest(
    profile: str,
    dt: float,
    moves: Iterable[Move],
    tf: float = 0.0,
    rule: _Rule = SearchRule.MEMO,
    sync: _Sync = Sync.TIME,
) -> Trajectory:
    """The fastest trajectory (jmFastest). moves: 1 to 6 Moves (any iterable;
    past the seventh it is not read: too many is JmError jmcNAxesError, or
    jmpNAxesError when a Move of a list or tuple has Posicast parameters).
    rule: the search's answer where feasibility is not monotone in T.
    sync: how the axes share their time (a bad value is a ValueError)."""
def with_duration(
    profile: str,
    dt: float,
    moves: Iterable[Move],
    t: float,
    tf: float = 0.0,
    sync: _Sync = Sync.TIME,
) -> Trajectory:
    """The trajectory of total time t (jmSpecifyTime); moves and sync as
    for fastest ("none" runs as "time": a given time is every axis's)."""
def fastest_time(
    profile: str,
    dt: float,
    moves: Iterable[Move],
    tf: float = 0.0,
    rule: _Rule = SearchRule.MEMO,
    sync: _Sync = Sync.TIME,
) -> float:
    """The fastest total time (jmFastestTime), n * dt; moves, rule and sync as for fastest."""
def demo() -> Trajectory:
    """The memo's demonstration trajectory (two axes, TylerB, dt 0.02, tf 9.9)."""

# Plans evaluated exactly, and the online planner of a control loop.

_Values = Union[float, Sequence[float], npt.NDArray[np.float64]]
_Arrays = Tuple[_Array, _Array, _Array]

class Plan:
    """A planned motion of every axis (jm.plan): the memo's regions after a
    lead-in from each axis's state, or a Posicast or shaped axis's
    convolution, evaluated exactly at any time; its PVA table is built
    only when asked for. Immutable: == compares the request and the plan;
    it pickles (planned again, checked bit for bit) and deep-copies."""
    @property
    def duration(self) -> float:
        """The fastest n * dt, or the duration given (as given)."""
    @property
    def n_axes(self) -> int: ...
    @property
    def dt(self) -> float: ...
    @property
    def profile(self) -> str: ...
    @property
    def sync(self) -> _SyncUsed:
        """How the axes share their time, the mode actually used."""
    @property
    def peak_jerk(self) -> _Array:
        """Each axis's peak |jerk|, shape (n_axes,) (inf for TylerA, TylerAC)."""
    @property
    def position_range(self) -> _Array:
        """Each axis's (lowest, highest) position over [0, T], shape (n_axes, 2)."""
    @property
    def axis_durations(self) -> _Array:
        """Each axis's own duration, shape (n_axes,) (with sync "none", its own fastest time)."""
    def eval(self, times: _Times) -> Tuple[_Array, _Array, _Array, _Array]:
        """(p, v, a, j) at each time: times of shape S (a number is
        [number]) give arrays of shape S + (n_axes,): the motion itself,
        extrapolated before the start (at the start's velocity) and after
        the end (with the target).

        Raises JmError (jmpEvalError, field "t", with .time) for a time that
        is not finite, TypeError or ValueError for times that are not
        numbers, MemoryError if the arrays cannot be allocated; Ctrl-C stops
        it with KeyboardInterrupt."""
    def table(self) -> Trajectory:
        """The memo's PVA table of the plan: the Trajectory jm.fastest (or
        jm.with_duration) gives for the same request, bit for bit."""
    def __eq__(self, other: object) -> bool: ...
    def __hash__(self) -> int: ...

def plan(
    profile: str,
    dt: float,
    moves: Iterable[Move],
    tf: float = 0.0,
    duration: Optional[float] = None,
    rule: _Rule = SearchRule.MEMO,
    sync: _Sync = Sync.TIME,
) -> Plan:
    """The fastest plan of moves (as for fastest, rule and sync too), or the plan of
    total time duration (as for with_duration), without its table: planning
    costs the same whatever duration/dt. Raises the JmErrors of fastest and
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
    @property
    def carried(self) -> list[float]:
        """How long the current plan carries on, on each axis, the region of
        its shape that the previous plan was in (to a whole step), before
        its own regions start: 0 where it planned from the state alone."""
def to_pandas(trajectory: Trajectory) -> Any:
    """The table as a pandas DataFrame indexed by t, columns p_i, v_i, a_i
    per axis (needs pandas)."""

# The modes of a measurement and the recommended shaper.

class IdentifiedMode:
    """A resonant mode: undamped frequency (per unit of the times), period
    1/frequency, damping ratio, their uncertainties (the larger of the fit's
    standard error and its difference from the spectral estimate), and the
    method reported ("spectral", "time_domain" or "frequency_response")."""
    @property
    def frequency(self) -> float: ...
    @property
    def period(self) -> float: ...
    @property
    def zeta(self) -> float: ...
    @property
    def frequency_sigma(self) -> float: ...
    @property
    def period_sigma(self) -> float: ...
    @property
    def zeta_sigma(self) -> float: ...
    @property
    def method(self) -> str: ...

class ShaperChoice:
    """A shaper for the modes: its name ("zv", or "zv+zv" for one per mode),
    the period and damping each design is for, impulse times and amplitudes,
    duration, the vibration left at the identified modes (largest), the
    largest over their uncertainty (worst), and sum|amplitudes| (gain)."""
    @property
    def name(self) -> str: ...
    @property
    def design_period(self) -> List[float]: ...
    @property
    def zeta(self) -> List[float]: ...
    @property
    def times(self) -> List[float]: ...
    @property
    def amplitudes(self) -> List[float]: ...
    @property
    def duration(self) -> float: ...
    @property
    def vibration(self) -> float: ...
    @property
    def worst(self) -> float: ...
    @property
    def gain(self) -> float: ...

class Identification:
    """What identify returns: the modes (lowest frequency first), the
    recommended shaper, every candidate, and the spectrum searched
    (frequency, relative power)."""
    @property
    def modes(self) -> List[IdentifiedMode]: ...
    @property
    def recommended(self) -> ShaperChoice: ...
    @property
    def shapers(self) -> List[ShaperChoice]: ...
    @property
    def frequency(self) -> List[float]: ...
    @property
    def power(self) -> List[float]: ...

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
    one entry per mode in the order they were convolved. Immutable: ==
    compares the designs, modes and tolerances in order, equal shapers hash
    alike, repr is the call that makes it again, and it pickles."""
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
        self, ratios: _Times, period: Optional[float] = None, zeta: Optional[float] = None
    ) -> _Array:
        """The vibration (as residual) at each actual/design frequency ratio
        (an array of the ratios' shape; a number is [number]), relative to the design mode or to period and zeta (a convolved
        shaper needs period=). Raises ValueError for a ratio that is not
        positive and finite; Ctrl-C stops it with KeyboardInterrupt."""
    def __mul__(self, other: Shaper, /) -> Shaper:
        """The convolution: a shaper cancelling the modes of both. Raises
        ValueError past MAX_MODES modes; TypeError for anything but a Shaper."""
    def __rmul__(self, other: Shaper, /) -> Shaper:
        """other * self, as __mul__."""
    def __eq__(self, other: object) -> bool: ...
    def __hash__(self) -> int: ...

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
    period_range: _Numbers,
    zeta_range: Optional[_Numbers] = None,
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
