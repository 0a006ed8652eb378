"""Controllers by name, for the sweeps and the robustness study.

A label is either a study label of ``experiments.CONTROLLER_PRESETS`` (a ``Scenario.controller`` with preset
options: ``pi_tail``, ``backstepping_governed``, ...) or any ``Scenario.controller`` itself (options: none).
A controller added to ``scenario.CONTROLLERS`` (e.g. ``nmpc``) is therefore available here, in ``robofish sweep``
and in ``robofish robustness``, by its name, without a change in these modules.
"""

from __future__ import annotations

from . import scenario


def _presets() -> dict[str, tuple[str, dict]]:
    from .experiments import CONTROLLER_PRESETS

    return CONTROLLER_PRESETS


def labels() -> tuple[str, ...]:
    """Every controller label: the study presets, then the Scenario controllers not among them."""
    presets = _presets()
    return tuple(presets) + tuple(c for c in scenario.CONTROLLERS if c not in presets)


def resolve(label: str) -> tuple[str, dict]:
    """(Scenario.controller, preset options) of ``label``; ValueError listing the labels if unknown."""
    presets = _presets()
    if label in presets:
        kind, opts = presets[label]
        return kind, dict(opts)
    if label in scenario.CONTROLLERS:
        return label, {}
    raise ValueError(f"unknown controller {label!r}; expected one of {list(labels())}")


# The controllers the robustness study compares by default: every backstepping variant, both PI structures and
# any further Scenario controller (NMPC once it is registered there).
def robustness_defaults() -> tuple[str, ...]:
    """Default controller labels of ``robofish robustness``."""
    return labels()
