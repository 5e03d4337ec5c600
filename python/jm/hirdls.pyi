from os import PathLike
from typing import Optional, Tuple, Union

Path = Union[str, PathLike]

MAX_CONFIG_BYTES: int
MAX_TABLE_BYTES: int

def pretest(csv_path: Path, config_path: Path, profile: str = "const") -> dict:
    """The pretest report (jm scan check --json). Raises ValueError for bad
    files or values, among them a configuration over MAX_CONFIG_BYTES."""
def sample(csv_path: Path, config_path: Path, rate: float, profile: str = "const") -> dict:
    """The motion every 1/rate (jm scan sample): a dict of numpy arrays.
    Raises ValueError as pretest does and for a rate giving more than 10^8
    samples, MemoryError if the arrays cannot be allocated; Ctrl-C stops it
    with KeyboardInterrupt."""
def safe(
    config_path: Path,
    state: Optional[Tuple[float, float, float, float]] = None,
    table: Optional[Path] = None,
    at: Optional[float] = None,
    profile: str = "const",
) -> dict:
    """The safing plan (jm scan safe --json). Raises ValueError as pretest does."""
