"""A minimal TOML writer for the tests (tomllib only reads): the value types a study config can hold."""

from __future__ import annotations

import json
import math


def value(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)
    if isinstance(v, str):
        return json.dumps(v)
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(value(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{" + ", ".join(f"{json.dumps(k)} = {value(x)}" for k, x in v.items()) + "}"
    raise TypeError(type(v))


def dumps(d: dict) -> str:
    """Top-level keys as ``key = value`` (tables inline), keys quoted (typos may hold any character)."""
    return "".join(f"{json.dumps(k)} = {value(v)}\n" for k, v in d.items())
