"""HIRDLS scan tables (L. Ames, 1998): the pretest, sampling and safing, as
`jm scan check|sample|safe` computes them. The dicts equal the command
line's --json output.

Bad files or values raise ValueError naming the file or the value; a
configuration file larger than MAX_CONFIG_BYTES (4 MiB), or a scan table larger
than MAX_TABLE_BYTES (16 MiB), is refused unread. EXAMPLE_CONFIG is the TOML
text of the library's example configuration (a plausible axis in urad and s:
+-50,000 urad of travel, 20,000 urad/s, 200,000 urad/s^2), to try the calls
with."""

import json

from ._native import (
    EXAMPLE_CONFIG,
    MAX_CONFIG_BYTES,
    MAX_TABLE_BYTES,
    hirdls_pretest_json,
    hirdls_safe_json,
    hirdls_sample,
)

__all__ = ["pretest", "sample", "safe", "EXAMPLE_CONFIG", "MAX_CONFIG_BYTES", "MAX_TABLE_BYTES"]


def pretest(csv_path, config_path=None, profile="const", initial=None):
    r"""The pretest report of a scan table (CSV) under a configuration (TOML):
    a dict equal to `jm scan check TABLE --config CONFIG --json`.
    profile: "const", "sine-bell" or "versine".

    Without a configuration (config_path None) it reports the table's motion
    alone: the same dict without what needs one (the "violations" list and
    each axis's "avg_power"). The table's first entry is a move from the
    mirror's start, which the table does not hold: give it as initial,
    (az, el) at rest or (az, el, az_rate, el_rate), or the table starts at
    rest at 0 (the start of a configuration without [initial]), and a
    table that begins elsewhere then reports the jump there as its first
    move. With a configuration its [initial] is the start, and initial
    must be None.

    >>> import pathlib, tempfile
    >>> csv = pathlib.Path(tempfile.mkdtemp()) / "step.csv"
    >>> _ = csv.write_text("dt,az,el,az_rate,el_rate\n0.5,1000,0,0,0\n")
    >>> r = jm.hirdls.pretest(csv)
    >>> r["duration"], r["axes"]["az"]["peak_accel"], r["axes"]["az"]["max_angle"]
    (0.5, 16000.0, 1000.0)
    >>> "violations" in r, sorted(r["axes"]["el"])[:3]
    (False, ['max_angle', 'max_angle_time', 'min_angle'])
    >>> jm.hirdls.pretest(csv, initial=(1000.0, 0.0))["axes"]["az"]["peak_accel"]
    0.0
    """
    config = None if config_path is None else str(config_path)
    start = None
    if initial is not None:
        start = tuple(float(x) for x in initial)
        if len(start) == 2:
            start = start + (0.0, 0.0)
        if len(start) != 4:
            raise ValueError(
                f"initial: give (az, el) or (az, el, az_rate, el_rate), not {len(start)} numbers"
            )
    return json.loads(hirdls_pretest_json(str(csv_path), config, profile, start))


def sample(csv_path, config_path, rate, profile="const"):
    r"""The interpolated motion every 1/rate: a dict of numpy arrays t, az,
    az_rate, az_accel, el, el_rate, el_accel (`jm scan sample`). A rate
    giving more than 10^8 samples is a ValueError; arrays that cannot be
    allocated are a MemoryError; Ctrl-C stops it with KeyboardInterrupt.

    >>> import pathlib, tempfile
    >>> d = pathlib.Path(tempfile.mkdtemp())
    >>> _ = (d / "step.csv").write_text("dt,az,el,az_rate,el_rate\n0.5,1000,0,0,0\n")
    >>> _ = (d / "limits.toml").write_text(jm.hirdls.EXAMPLE_CONFIG)
    >>> m = jm.hirdls.sample(d / "step.csv", d / "limits.toml", rate=4)
    >>> m["t"].tolist(), m["az"].tolist()
    ([0.0, 0.25, 0.5], [0.0, 500.0, 1000.0])
    """
    return hirdls_sample(str(csv_path), str(config_path), float(rate), profile)


def safe(config_path, state=None, table=None, at=None, profile="const"):
    r"""The safing plan from state=(az, el, az_rate, el_rate), or for a command
    at time `at` during `table`: a dict equal to `jm scan safe --json`.
    state is any sequence of four numbers (a tuple, a list, a numpy array).

    >>> import pathlib, tempfile
    >>> cfg = pathlib.Path(tempfile.mkdtemp()) / "limits.toml"
    >>> _ = cfg.write_text(jm.hirdls.EXAMPLE_CONFIG)
    >>> plan = jm.hirdls.safe(cfg, state=[1000.0, 0.0, 0.0, 0.0])
    >>> plan["within_limits"], plan["method"]
    (True, 'memo')
    """
    if state is not None:
        state = tuple(float(x) for x in state)
        if len(state) != 4:
            raise ValueError("state: expected (az, el, az_rate, el_rate)")
    table = None if table is None else str(table)
    return json.loads(hirdls_safe_json(str(config_path), state, table, at, profile))
