"""HIRDLS scan tables (L. Ames, 1998): the pretest, sampling and safing, as
`jm scan check|sample|safe` computes them. The dicts equal the command
line's --json output.

Bad files or values raise ValueError naming the file or the value; a
configuration file larger than MAX_CONFIG_BYTES (4 MiB), or a scan table larger
than MAX_TABLE_BYTES (16 MiB), is refused unread."""

import json

from ._native import MAX_CONFIG_BYTES, MAX_TABLE_BYTES, hirdls_pretest_json, hirdls_safe_json, hirdls_sample

__all__ = ["pretest", "sample", "safe", "MAX_CONFIG_BYTES", "MAX_TABLE_BYTES"]


def pretest(csv_path, config_path, profile="const"):
    """The pretest report of a scan table (CSV) under a configuration (TOML):
    a dict equal to `jm scan check TABLE --config CONFIG --json`.
    profile: "const", "sine-bell" or "versine"."""
    return json.loads(hirdls_pretest_json(str(csv_path), str(config_path), profile))


def sample(csv_path, config_path, rate, profile="const"):
    """The interpolated motion every 1/rate: a dict of numpy arrays t, az,
    az_rate, az_accel, el, el_rate, el_accel (`jm scan sample`). A rate
    giving more than 10^8 samples is a ValueError; arrays that cannot be
    allocated are a MemoryError; Ctrl-C stops it with KeyboardInterrupt."""
    return hirdls_sample(str(csv_path), str(config_path), float(rate), profile)


def safe(config_path, state=None, table=None, at=None, profile="const"):
    """The safing plan from state=(az, el, az_rate, el_rate), or for a command
    at time `at` during `table`: a dict equal to `jm scan safe --json`."""
    if state is not None:
        state = tuple(float(x) for x in state)
        if len(state) != 4:
            raise ValueError("state: expected (az, el, az_rate, el_rate)")
    table = None if table is None else str(table)
    return json.loads(hirdls_safe_json(str(config_path), state, table, at, profile))
