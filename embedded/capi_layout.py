"""ctypes mirror of the C API's ``robofish_output`` (generated/c/api/robofish.h), shared by every Python caller of the
host-built C API (tests/_c_api_fixtures.py, embedded/host_libm.py), and the status masks.

The field order and sizes follow the header; ``check_layout`` compares them with the generated function's port
sizes so that a changed interface fails loudly instead of reading garbage.
"""

from __future__ import annotations

import ctypes

from robofish.generated import _spec

ERR_MASK = _spec.ERR_MASK  # robofish.h ROBOFISH_ERR_MASK (derivation/codegen/api_tables.py STATUS)
SATURATED, REF_SLOW, ETA_SINGULAR, GOVERNED = (
    _spec.STATUS[n][0] for n in ("SATURATED", "REF_SLOW", "ETA_SINGULAR", "GOVERNED")
)
OUTPUT_FIELDS = (("tail", 2), ("u", 2), ("v", 2), ("lam_next", 4), ("xi_next", 2), ("eta", 1), ("g", 1))


def output_struct(real: type[ctypes.c_double] | type[ctypes.c_float]) -> type[ctypes.Structure]:
    """The ``robofish_output`` struct for ``real`` (ctypes.c_double or ctypes.c_float)."""

    class Output(ctypes.Structure):
        _fields_ = [(n, real * k if k > 1 else real) for n, k in OUTPUT_FIELDS] + [("status", ctypes.c_int)]

    return Output


def check_layout(sizes: dict[str, int]) -> None:
    """Raise if the generated controller steps' output sizes differ from OUTPUT_FIELDS (sizes by port name)."""
    for name, n in OUTPUT_FIELDS:
        if name in sizes and sizes[name] != n:
            raise RuntimeError(
                f"robofish_output.{name}: the generated code has {sizes[name]} elements, the ctypes mirror {n}"
            )
