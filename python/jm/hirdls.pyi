from os import PathLike
from typing import Optional, Tuple, Union

Path = Union[str, PathLike]

def pretest(csv_path: Path, config_path: Path, profile: str = "const") -> dict: ...
def sample(csv_path: Path, config_path: Path, rate: float, profile: str = "const") -> dict: ...
def safe(
    config_path: Path,
    state: Optional[Tuple[float, float, float, float]] = None,
    table: Optional[Path] = None,
    at: Optional[float] = None,
    profile: str = "const",
) -> dict: ...
