from os import PathLike
from typing import Any, Dict, Optional, Sequence, Union

import numpy as np
import numpy.typing as npt

Path = Union[str, "PathLike[str]"]

MAX_CONFIG_BYTES: int
MAX_TABLE_BYTES: int
#: The TOML text of the library's example configuration.
EXAMPLE_CONFIG: str

def pretest(
    csv_path: Path,
    config_path: Optional[Path] = None,
    profile: str = "const",
    initial: Optional[Union[Sequence[float], npt.NDArray[Any]]] = None,
) -> Dict[str, Any]:
    """The pretest report (jm scan check --json). Without a configuration,
    the table's motion alone: the report without "violations" and each
    axis's "avg_power", from initial, (az, el) at rest or (az, el, az_rate,
    el_rate), or at rest at 0 when it is None. With a configuration its
    [initial] is the start and initial must be None. Raises ValueError for
    bad files or values, among them a configuration over MAX_CONFIG_BYTES."""
def sample(csv_path: Path, config_path: Path, rate: float, profile: str = "const") -> Dict[str, npt.NDArray[np.float64]]:
    """The motion every 1/rate (jm scan sample): a dict of numpy arrays.
    Raises ValueError as pretest does and for a rate giving more than 10^8
    samples, MemoryError if the arrays cannot be allocated; Ctrl-C stops it
    with KeyboardInterrupt."""
def safe(
    config_path: Path,
    state: Optional[Union[Sequence[float], npt.NDArray[Any]]] = None,
    table: Optional[Path] = None,
    at: Optional[float] = None,
    profile: str = "const",
) -> Dict[str, Any]:
    """The safing plan (jm scan safe --json). Raises ValueError as pretest does."""
