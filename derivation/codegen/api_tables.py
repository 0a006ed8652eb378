"""Tables of the C API's contract, each written once and rendered into robofish_config.h (C), the generated
``robofish.generated.c_api`` (Python) and the test programs' robofish_test_config.h:

- ``API_VERSION``: version of the stable C API (robofish.h functions, robofish_ctrl/robofish_output layouts,
  the vector orders). Bump the minor number when something is added, the major when something changes.
- ``STATUS``: the status bits (name, bit, message of robofish_status_str, description); ``STATUS_PRIORITY``
  the order in which robofish_status_str picks the bit it describes.
- ``TOLERANCES``: golden-vector tolerances of the host harness, the test firmware, embedded/golden.py and the
  PIL comparison. Per output element err = |c - e| / max(|e|, floor): relative, with an absolute floor (rad for
  the tail, the outputs' units for u, v, lam_next) below which the allowance is tol * floor.
"""

from __future__ import annotations

from dataclasses import dataclass

API_VERSION: tuple[int, int, int] = (1, 0, 0)


@dataclass(frozen=True)
class Status:
    """One status bit of the C API (ROBOFISH_<name>)."""

    name: str
    bit: int
    message: str  # robofish_status_str
    doc: str
    error: bool  # errors: the input was rejected or the result unusable (safe output written)


STATUS: tuple[Status, ...] = (
    Status("SATURATED", 0x0001, "saturated", "tail-beat parameters were clipped to the actuator limits", False),
    Status(
        "REF_SLOW",
        0x0002,
        "reference speed ~ 0 (guarded)",
        "reference speed V_r ~ 0: heading reference held (guarded)",
        False,
    ),
    Status(
        "ETA_SINGULAR",
        0x0004,
        "eta singular (guarded)",
        "eta ~ 0 in the law: guarded division (sign-preserving eps)",
        False,
    ),
    Status(
        "GOVERNED",
        0x0008,
        "desired surge governed (eta near its zero)",
        "the governor scaled the desired surge u_r (g < 1): eta near its zero",
        False,
    ),
    Status("ERR_NULL", 0x0010, "null pointer argument", "a required pointer argument is NULL", True),
    Status("ERR_X", 0x0020, "non-finite state x", "measured state x has a NaN/inf element", True),
    Status("ERR_REF", 0x0040, "non-finite reference", "reference jet has a NaN/inf element", True),
    Status(
        "ERR_DT",
        0x0080,
        "dt non-finite, not positive or above DT_MAX",
        "dt is NaN/inf, <= 0, > ROBOFISH_DT_MAX or max(zeta) * dt > ROBOFISH_ZETA_DT_MAX",
        True,
    ),
    Status(
        "ERR_LAM",
        0x0100,
        "non-finite lambda",
        "lambda or xi in the struct (or lambda passed to reset) is NaN/inf",
        True,
    ),
    Status(
        "ERR_NOT_INIT",
        0x0200,
        "controller not initialised",
        "struct not initialised by a successful init (or its cfg no longer valid)",
        True,
    ),
    Status(
        "ERR_PARAM", 0x0400, "invalid parameter", "init: a parameter is non-finite or violates a physical rule", True
    ),
    Status("ERR_GAIN", 0x0800, "invalid gain", "init: a gain is non-finite or violates its rule", True),
    Status(
        "ERR_CFG",
        0x1000,
        "invalid configuration",
        "init: configuration invalid, or max(zeta) * cfg[dt] too large (cfg rules)",
        True,
    ),
    Status(
        "ERR_WORK",
        0x2000,
        "generated code does not fit the fixed buffers",
        "generated code's sizes do not fit the fixed buffers",
        True,
    ),
    Status("ERR_NUMERIC", 0x4000, "numerical overflow", "finite inputs, but a result overflowed to NaN/inf", True),
    Status(
        "ERR_NOT_BUILT",
        0x8000,
        "integral law / governor not compiled in",
        "the integral law / governor was not compiled in (-DROBOFISH_WITH_INTEGRAL)",
        True,
    ),
)
STATUS_PRIORITY: tuple[str, ...] = (
    "ERR_WORK",
    "ERR_NOT_BUILT",
    "ERR_NULL",
    "ERR_NOT_INIT",
    "ERR_PARAM",
    "ERR_GAIN",
    "ERR_CFG",
    "ERR_X",
    "ERR_REF",
    "ERR_DT",
    "ERR_LAM",
    "ERR_NUMERIC",
    "ETA_SINGULAR",
    "GOVERNED",
    "REF_SLOW",
    "SATURATED",
)
# ERR_NONFINITE: the errors of a non-finite step input (a convenience mask of robofish.h)
NONFINITE: tuple[str, ...] = ("ERR_X", "ERR_REF", "ERR_DT", "ERR_LAM")

TOLERANCES: dict[str, dict[str, float]] = {
    # u, v, lam_next: floor 1e-3 in both precisions (their elements are O(0.01..1); lambda elements that are 0 up to
    # roundoff come out as +-1e-18 on the target, whose newlib libm differs from glibc by an ulp).
    "double": {"tail": 1e-12, "floor_tail": 1e-9, "other": 1e-12, "floor_other": 1e-3},
    # float32 tail floor 1e-3 rad (0.057 deg; allowance 1e-7 rad below it): alpha_0 = v2 / A where v2 comes from a
    # cancellation in the law, so tiny alpha_0 carry float32 errors of ~1e-8 rad absolute (docs/embedded.md).
    "float32": {"tail": 1e-4, "floor_tail": 1e-3, "other": 1e-4, "floor_other": 1e-3},
}
# Not a status bit: golden.py marks a case whose outputs are not determined to float32 precision (float32 checks
# then test the invariants only).
GOLDEN_ILL_CONDITIONED_F32 = 0x10000


def _check() -> None:
    bits = [s.bit for s in STATUS]
    if len(set(bits)) != len(bits) or any(b & (b - 1) for b in bits):
        raise ValueError("status bits must be distinct single bits")
    if sorted(STATUS_PRIORITY) != sorted(s.name for s in STATUS):
        raise ValueError("STATUS_PRIORITY must name every status exactly once")
    if any(s.bit >= GOLDEN_ILL_CONDITIONED_F32 for s in STATUS):
        raise ValueError("GOLDEN_ILL_CONDITIONED_F32 must lie above every status bit")


_check()
FLAG_MASK = sum(s.bit for s in STATUS if not s.error)
ERR_MASK = sum(s.bit for s in STATUS if s.error)
