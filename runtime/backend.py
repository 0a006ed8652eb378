"""Access to the generated functions (``robofish.generated``): the only model code the runtime runs.

``fast(name)`` returns the no-validation hot-path callable ``generated.<name>.fast``; ``unpack`` turns its
result into a tuple in the output order of docs/interfaces.md, whether it returns a named object or a tuple.
``.fast`` returns the generated function's internal output buffers, valid only until its next call: callers
copy what they keep.
A missing function raises ``GeneratedCodeMissing`` (run ``make generate``).
"""

from __future__ import annotations

from typing import Callable

import numpy as np

OUTPUTS: dict[str, tuple[str, ...]] = {
    "controller_step": ("tail", "u", "v", "lam_next", "flags"),  # flags = [saturated, ref_slow, eta_singular]
    "backstepping_law": ("v",),
    "tail_inverse": ("tail", "u", "saturated"),
    "tail_map": ("u",),
    "averaged_dynamics": ("xdot",),
    "averaged_dynamics_jacobian": ("A", "B"),
    "averaged_rk4": ("x_next",),
    "resolved_dynamics": ("xdot",),
    "resolved_rk4": ("x_next",),
    "resolved_beat": ("x_end", "x_sub", "x_mean"),
    "resolved_rk4_tip": ("x_next",),
    "resolved_beat_tip": ("x_end", "x_sub", "x_mean"),
    "path_speed_jet": ("ur",),
}


class GeneratedCodeMissing(RuntimeError):
    """The generated function needed is not in ``robofish.generated``."""


def module():
    """The ``robofish.generated`` module."""
    from robofish import generated

    return generated


def function(name: str):
    """The validated generated callable ``name`` (raises GeneratedCodeMissing)."""
    gen = module()
    fn = getattr(gen, name, None)
    if fn is None:
        raise GeneratedCodeMissing(
            f"robofish.generated has no {name!r}; generate the code first (make generate)"
        )
    return fn


def fast(name: str) -> Callable:
    """The no-validation callable ``generated.<name>.fast`` (or the validated one if it has no .fast)."""
    fn = function(name)
    return getattr(fn, "fast", fn)


def unpack(name: str, res) -> tuple:
    """Result of generated ``name`` as a tuple ordered like OUTPUTS[name]."""
    fields = OUTPUTS[name]
    if isinstance(res, (tuple, list)) and not hasattr(res, fields[0]):
        return tuple(res)
    if isinstance(res, dict):
        return tuple(res[f] for f in fields)
    return tuple(getattr(res, f) for f in fields)


def default_params() -> np.ndarray:
    """Table I parameter vector ``p`` (docs/interfaces.md order)."""
    return np.array(module().DEFAULT_PARAMS, dtype=float)


def default_gains() -> np.ndarray:
    """Paper Sec. IV gain vector ``k``."""
    return np.array(module().DEFAULT_GAINS, dtype=float)


def param_names() -> tuple[str, ...]:
    return tuple(module().PARAM_NAMES)


def gain_names() -> tuple[str, ...]:
    return tuple(module().GAIN_NAMES)
